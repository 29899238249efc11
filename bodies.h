/* bodies.h - walkmech's whole bodies: the models that put the modules together.

   Part of walkmech 0.1.0 (MIT license, see walkmech.h). Configure as for walkmech.h (WM_FLOAT,
   WM_API, math wrappers) before including. This is the top floor of the library: it includes
   prosthesis.h, muscle.h and cmg.h (and so walkmech.h), and no module includes it. Pure like
   the modules: no heap, no global state, no I/O (parameter files and CSV stay in examples/).

   WHAT IT HOLDS
     - Haider's test platform as built (Haider, Takhakh & Al-Waily 2022, secs 3-5): the thigh
       and hip of a planar leg driven by DC motors through a gearhead and a ballscrew under
       servo control, any knee of the interface, the stance load under the foot;
     - the seven-segment biped of the Toronto MHSc thesis (ch 6; its Table 6-1's segments, or
       Timmers Table A-1's):
       a floating HAT and two legs of thigh, shank and foot on the core's multibody, PD torque
       generators, soft joint limits, any knee on the right leg, foot contact that sticks,
       external loads;
     - the sagittal WalkMECH leg (Unal et al.): the walkmech.h elements on the floating-hip
       chain as the paper describes the device (the stance knee straight in hyperextension, CL
       engaged by the device's own state), with its guards, energy books, assembled Jacobian,
       parameters by name and the sound leg as an optional regulator of the hip;
     - Geyer & Herr 2010's muscle-reflex walker on the biped (seven muscles a leg, the reflex
       laws at 1 kHz), Timmers's transfemoral amputee with the 3R60 or with WalkMECH, his CMG
       in the prosthetic shank with its trip detector, an obstacle, a run with gait events and
       Timmers eq 3's cost.

   CONVENTIONS
     Those of walkmech.h and prosthesis.h: x forward, z up, angles counter-clockwise; the biped's
     generalised coordinates are absolute segment angles from the downward vertical, its
     generators' senses hip flexion, knee flexion and ankle dorsiflexion.

   CONTENTS (declarations, in this order; the implementation follows in the same order)
     1. The actuated test platform       wm_platform_* (Haider's rig: two DC motors, gearhead,
                                         ballscrew, servo cascades, stance load; sec 5's three
                                         conditions)
     2. The seven-segment biped          wm_biped_* (floating HAT, two legs, PD generators,
                                         soft limits, any knee, foot contact that sticks,
                                         external loads)
     3. The WalkMECH leg                 wm_walkmech_leg_* (its parameters by name, the sound
                                         leg's regulator)
     4. The muscle-reflex walker         wm_walker_* (Geyer & Herr 2010; Timmers's amputee,
                                         3R60 and CMG; WalkMECH on the amputee,
                                         wm_walker_use_walkmech)

   EXAMPLE
     static wm_walker_t w;                     // large: keep it off a small stack
     static wm_walker_work work;
     static wm_walker_result res;
     wm_walker_default(&w);                    // Geyer's published model
     wm_walker_run(&w, NULL, WM_R(5.0), &work, &res, NULL, NULL);
     // res.t_end, res.distance, res.n_td[leg], res.td[leg][i], ...
*/
#ifndef WM_BODIES_H
#define WM_BODIES_H

#include "prosthesis.h"
#include "muscle.h"
#include "cmg.h"

#ifdef __cplusplus
extern "C" {
#endif

/* =============================================================================================
   The actuated test platform (Haider secs 3-5, as built)
   =========================================================================================== */
/* Haider's platform as a lab builds it: a carriage rides a vertical ballscrew turned by one DC
   motor (the hip's height), a second DC motor on the carriage swings the thigh through a
   gearhead (the thigh's angle), the passive knee (any wm_knee_t) lets the shank follow, and the
   stance load is a vertical force under the foot whose action presses the carriage down (sec
   5(a): the body weight above, the treadmill's reaction below). Each axis has a servo cascade
   (wm_servo_t) on its reference, with the current of the model's inverse dynamics (eq 15) as
   feed-forward. Sec 5's three conditions:
     WM_PLATFORM_FORCE         the motors' voltages come from the servos and the motors, the
                               transmissions and the mechanism are simulated together; the
                               stance load acts (the platform running);
     WM_PLATFORM_DISPLACEMENT  the thigh and the hip follow their references exactly and the
                               motors' currents and voltages are solved from the inverse
                               dynamics (what the drives must give); no stance load;
     WM_PLATFORM_MIXED         as DISPLACEMENT, with the stance load.
   The state (WM_PLATFORM_STATES reals, indexed by wm_platform_index) holds the mechanism
   (carriage height, thigh and shank absolute angles, their rates), the motor currents, the
   servo integrals, and four energy integrals whose books close (see wm_platform_out). In the
   DISPLACEMENT and MIXED conditions the currents and integrals are unused and the thigh and
   hip entries follow their references.
   Our modelling choices: the rotors' and the screw's inertias are reflected onto the thigh
   (J_rotor N^2) and the carriage (J (2 pi / lead)^2) and pass through the transmissions'
   efficiencies with the rest of the torque; the hip motor turns the screw directly; the load
   line is vertical, `lever` in front of the knee axis at the height of the shank's distal end
   (the platform's foot); the solved voltage of DISPLACEMENT and MIXED omits L di/dt (the
   armature's time constant, 0.3 ms for the default motor, is far below the gait's). */
typedef enum wm_platform_condition {
    WM_PLATFORM_FORCE = 0,
    WM_PLATFORM_DISPLACEMENT = 1,
    WM_PLATFORM_MIXED = 2
} wm_platform_condition;

typedef enum wm_platform_index {
    WM_PLATFORM_HIP_Z = 0,        /* carriage (hip) height, m */
    WM_PLATFORM_THIGH,            /* thigh's absolute angle, rad */
    WM_PLATFORM_SHANK,            /* shank's absolute angle, rad */
    WM_PLATFORM_HIP_Z_RATE,
    WM_PLATFORM_THIGH_RATE,
    WM_PLATFORM_SHANK_RATE,
    WM_PLATFORM_I_THIGH,          /* thigh motor current, A */
    WM_PLATFORM_I_HIP,            /* hip (screw) motor current, A */
    WM_PLATFORM_THIGH_VEL_INT,    /* the servos' integrals (wm_servo_state) */
    WM_PLATFORM_THIGH_CUR_INT,
    WM_PLATFORM_HIP_VEL_INT,
    WM_PLATFORM_HIP_CUR_INT,
    WM_PLATFORM_E_ELECTRIC,       /* electrical energy drawn by both motors, J */
    WM_PLATFORM_E_LOSS,           /* copper, motor friction and transmission losses, J */
    WM_PLATFORM_E_LOAD,           /* work of the stance load on the mechanism, J */
    WM_PLATFORM_E_KNEE,           /* energy absorbed by the knee (its springs, dampers, stops), J */
    WM_PLATFORM_STATES
} wm_platform_index;

/* The stance load at time t: the vertical force under the foot (N, >= 0) and the lever of its
   line in front of the knee axis (m, > 0: in front, extending the knee). */
typedef void (*wm_platform_load_fn)(void *ctx, wm_real t, wm_real *force, wm_real *lever);

typedef struct wm_platform_t {
    wm_leg_t leg;                 /* n = 2: seg[0] the thigh (with its socket), seg[1] shank + foot */
    wm_fourier_t thigh_ref;       /* the thigh's reference angle (rad) of time (s) */
    wm_fourier_t hip_ref;         /* the hip's reference height (m) of time */
    wm_dc_motor_t thigh_motor;    /* on the carriage, through thigh_gear */
    wm_gear_t thigh_gear;         /* its backlash fields are not used here */
    wm_dc_motor_t hip_motor;      /* turns the screw directly */
    wm_ballscrew_t screw;
    wm_servo_t thigh_servo, hip_servo;
    int feed_forward;             /* != 0: the inverse dynamics' current feeds both servos */
    wm_platform_condition condition;
    wm_platform_load_fn load;     /* NULL: none */
    void *load_ctx;
} wm_platform_t;

/* A simulation: the model, the knee on it (kept apart as in wm_swing_sim) and its state. */
typedef struct wm_platform_sim {
    const wm_platform_t *model;
    const wm_knee_t *knee;
    wm_knee_state knee_state;
} wm_platform_sim;

typedef struct wm_platform_out {
    wm_real hip_z, hip_z_rate, hip_z_ref;         /* m, m/s, m */
    wm_real thigh, thigh_rate, thigh_ref;         /* rad, rad/s, rad */
    wm_real kappa, kappa_rate;                    /* knee flexion, rad, rad/s */
    wm_real tau_knee;                             /* the knee's torque (flexion sense), N m */
    wm_real tau_rest;                             /* the rest of the model's torque on the knee */
    wm_real load_force;                           /* the stance load acting, N */
    wm_vec2 load_point;                           /* where it acts (world), m */
    wm_real tau_thigh;                            /* the gearhead's output torque on the thigh */
    wm_real f_screw;                              /* the screw's force on the carriage, N */
    wm_real v_thigh, i_thigh, v_hip, i_hip;       /* the motors' terminal voltages and currents */
    wm_real i_thigh_ff, i_hip_ff;                 /* the inverse dynamics' currents (eq 15), A */
    wm_real p_thigh, p_hip;                       /* each motor's electrical power, W */
    wm_real p_loss, p_load, p_knee;               /* the rates of the energy integrals, W */
    /* the books: E_ELECTRIC = change of (e_mechanical + e_magnetic) + E_LOSS - E_LOAD + E_KNEE */
    wm_real e_mechanical;  /* kinetic and gravitational energy of the mechanism, rotors in, J */
    wm_real e_magnetic;    /* L i^2 / 2 of both motors (0 when the currents are solved), J */
} wm_platform_out;

/* Timmers Table A-1's intact thigh and shank (wm_leg_default) on the default motors (maxon
   RE 40), gearhead (1:160) and ballscrew (5 mm lead); references: the thigh at 0, the hip at
   0.9 m (add harmonics); servos by wm_platform_design_servos at bandwidths 2 pi 300, 2 pi 30
   and 2 pi 5 rad/s with current limits of 20 A (thigh) and 10 A (hip) (our choices: a
   decade between the current and velocity loops, the RE 40's short-term peak current);
   feed-forward on; the FORCE condition; no load. */
WM_API wm_platform_t wm_platform_default(void);
WM_API wm_status wm_platform_check(const wm_platform_t *m);
/* Both servos by wm_servo_design for the model's inertias: the thigh's with the leg straight
   about the hip plus the reflected rotor, the carriage's with the leg's mass and the reflected
   rotor and screw (the inertias a tuning engineer would measure on the rig). */
WM_API wm_status wm_platform_design_servos(wm_platform_t *m, wm_real bw_current,
                                           wm_real bw_velocity, wm_real bw_position,
                                           wm_real i_max_thigh, wm_real i_max_hip);
/* y at time t: the thigh and hip on their references, the shank in line with the thigh (knee
   straight), the currents at their feed-forward values, the integrals at 0. */
WM_API wm_status wm_platform_init(const wm_platform_sim *s, wm_real t, wm_real *y);
/* dy (may be NULL) and out (may be NULL) at (t, y). WM_EINVAL (NULL s, model, knee or y),
   WM_EDOMAIN (a leg of other than two segments), WM_ENONFINITE, WM_ERANGE, WM_ESINGULAR. */
WM_API wm_status wm_platform_eval(const wm_platform_sim *s, wm_real t, const wm_real *y,
                                  wm_real *dy, wm_platform_out *out);
/* The right-hand side for the steppers: ctx is a wm_platform_sim. */
WM_API wm_status wm_platform_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx);
/* Advances the knee's discrete state to (t, y). */
WM_API void wm_platform_update(wm_platform_sim *s, wm_real t, const wm_real *y);
/* RK4 from *t to t_goal in steps of at most h, stopping and restarting at the knee's stops as
   wm_swing_leg_advance does. work: WM_RK4_WORK_LEN(WM_PLATFORM_STATES) reals. Statuses as
   wm_swing_leg_advance's. */
WM_API wm_status wm_platform_advance(wm_platform_sim *s, wm_real *t, wm_real t_goal, wm_real h,
                                     wm_real *y, wm_real *work);

/* =============================================================================================
   The seven-segment biped (Toronto MHSc ch 6; Table 6-1's or Timmers Table A-1's segments)
   =========================================================================================== */
/* A planar biped of seven rigid segments on the core's multibody: the head-arms-trunk (HAT)
   floating (its frame's origin at the hips: x, z and its angle, upright at 0), and two legs of
   thigh, shank and foot hanging from the hips (index 0 the right leg, the prosthetic side of an
   amputee model; 1 the left). q = (x, z, theta_HAT, thigh_R, shank_R, foot_R, thigh_L, shank_L,
   foot_L), absolute angles as everywhere in the library; y = (q, qd).
   Seven torque generators (Toronto MHSc eq 4) act on the generator coordinates:
     hip flexion = theta_thigh - theta_HAT, knee flexion = theta_thigh - theta_shank, ankle
     dorsiflexion = theta_foot - theta_shank for each leg, and the HAT's absolute angle (the
     seventh generator, a torque on the HAT from outside, as the thesis's model has);
   each generator's torque is PD tracking of a reference (wm_biped_tracking; eq 4) plus a
   constant (wm_biped_sim.tau), and soft limits (wm_limit_t) may act on the six joints. Any knee
   of the interface can sit on the right knee (its torque, flexion sense, is added; its
   stiction gets the rest torque: the accelerations are affine in it).
   Foot-ground contact at up to WM_BIPED_CONTACTS points per foot (the thesis uses five): the
   library's Hunt-Crossley normal law on flat ground (z = 0), and a friction that holds a
   standing foot without creep: each point in contact sticks to an anchor through a spring and
   damper (k_tangent, c_tangent), its force limited to mu N; the anchor is a discrete state that
   wm_biped_update moves when the limit is reached (sliding) and sets at touchdown, so while a
   foot sticks it does not drift at all (between touchdown and the next update the point has
   regularised Coulomb friction, mu N sgn_eps(v)). Or Geyer & Herr 2010's two-state law
   (friction WM_BIPED_FRICTION_GEYER, his nms_model_MechInit): a point lands sliding,
   F_t = -mu N sgn(v); it sticks when |v| < v_stick, its anchor x0 where it is, and then
   F_t = -k_tangent dx (1 + sgn(dx) v / v_relax), dx = x - x0; it slides again when
   |F_t| > mu_stick N.
   The prosthetic knee's second joint (stance_joint 1: the 3R60's stance flexion, Timmers App. B):
   a revolute joint at the right thigh's distal point between the thigh and a knee chassis
   (its own segment), on which the shank turns about the knee's axis at the chassis's distal
   point. Its coordinate q[9] = sigma, the stance
   flexion (theta_thigh_R - theta_chassis, the one relative coordinate of q; 0 and unmoving when
   stance_joint is 0), is resisted by the sim's knee (wm_knee_stance_torque) and stance_stop;
   the knee of the interface acts on the knee's own flexion kappa = knee_R - sigma, and the
   right knee's generator (its tracking and limit) on the whole flexion knee_R = theta_thigh_R -
   theta_shank_R. The multibody frames of the parts: wm_biped_frame. */
#define WM_BIPED_CONTACTS 5
#define WM_BIPED_DOF 10
#define WM_BIPED_STATES 20
#define WM_BIPED_STANCE 9 /* q's index of the stance flexion sigma */
typedef enum wm_biped_generator {
    WM_BIPED_HIP_R = 0, WM_BIPED_KNEE_R, WM_BIPED_ANKLE_R,
    WM_BIPED_HIP_L, WM_BIPED_KNEE_L, WM_BIPED_ANKLE_L,
    WM_BIPED_HAT,           /* the HAT's absolute angle */
    WM_BIPED_GENERATORS
} wm_biped_generator;

/* The anchored law's spring (N/m) and damper (N s/m) of wm_biped_default (our assumptions). */
#define WM_BIPED_K_TANGENT WM_R(8e4)
#define WM_BIPED_C_TANGENT WM_R(600.0)
/* The tangential law at the feet's contact points. */
typedef enum wm_biped_friction {
    WM_BIPED_FRICTION_ANCHOR = 0, /* the anchored spring-damper limited to mu N (our law) */
    WM_BIPED_FRICTION_GEYER       /* Geyer & Herr 2010's slide / stick states */
} wm_biped_friction;

typedef struct wm_biped_t {
    wm_segment_t hat;                   /* frame at the hips; com above (com.z > 0) */
    wm_segment_t thigh[2], shank[2], foot[2]; /* [0] right, [1] left */
    int n_contacts;                     /* contact points per foot, 1 .. WM_BIPED_CONTACTS */
    wm_vec2 contact[WM_BIPED_CONTACTS]; /* in the foot's frame (both feet) */
    wm_hunt_crossley_t ground;          /* the normal law of each point */
    wm_real mu;                         /* friction limit, >= 0 */
    wm_real k_tangent, c_tangent;       /* the anchor's spring (N/m, > 0) and damper (N s/m, >= 0) */
    wm_real v_eps;                      /* the Coulomb width before an anchor is set, m/s,
                                           >= WM_WIDTH_MIN */
    wm_biped_friction friction;         /* the tangential law (WM_BIPED_FRICTION_ANCHOR) */
    wm_real mu_stick;                   /* Geyer's law: stick -> slide above mu_stick N, >= 0 */
    wm_real v_stick;                    /* Geyer's law: slide -> stick below this |v|, m/s, > 0 */
    wm_real v_relax;                    /* Geyer's law: the stick spring's relaxation speed, m/s, > 0 */
    wm_limit_t limit[WM_BIPED_GENERATORS - 1]; /* soft limits of the six joints (none by default) */
    int stance_joint;                   /* 1: the right knee's second joint (see above); 0 none */
    wm_segment_t chassis;               /* its body (stance_joint 1): mass >= 0, inertia > 0, com
                                           in its frame (origin on the stance joint's axis), distal
                                           the knee's axis */
    wm_limit_t stance_stop;             /* the stops on sigma (stance_joint 1) */
    wm_real gravity;                    /* m/s^2 */
    /* the ground: flat at z = 0 (terrain NULL), or Timmers's rough terrain (wm_terrain_rough's
       tiles: terrain_n heights after terrain_flat m of flat ground, tiles of terrain_tile m;
       wm_terrain_height), the normal still vertical */
    const wm_real *terrain;
    int terrain_n;
    wm_real terrain_flat, terrain_tile;
} wm_biped_t;

/* Eq 4's generators: a reference of time for each coordinate (rad) and its gains (kp = kd = 0:
   that generator off). */
typedef struct wm_biped_tracking {
    wm_fourier_t ref[WM_BIPED_GENERATORS];
    wm_pd_t pd[WM_BIPED_GENERATORS];
} wm_biped_tracking;

/* A prescribed path of the hips (Toronto MHSc sec 7.1, the hip-position-controlled model: the
   hips' horizontal and vertical position driven by Fourier fits of a measured hip marker):
   x(t) = x0 + vx t + x(t) and z(t) = z(t), m, in the sim's time. */
typedef struct wm_biped_hip_path {
    wm_real x0, vx;                     /* m, m/s */
    wm_fourier_t x, z;                  /* of time (s), m */
} wm_biped_hip_path;

/* The contacts' discrete state: each point's anchor (world x, m) while it sticks. */
typedef struct wm_biped_contact_state {
    wm_real anchor[2][WM_BIPED_CONTACTS];
    int anchored[2][WM_BIPED_CONTACTS];
} wm_biped_contact_state;

/* The parts of a leg, for wm_biped_frame. */
typedef enum wm_biped_part {
    WM_BIPED_THIGH = 0, WM_BIPED_SHANK, WM_BIPED_FOOT,
    WM_BIPED_CHASSIS        /* the right knee's chassis (stance_joint 1 only) */
} wm_biped_part;

/* Scratch for one evaluation (caller-owned, its content between calls means nothing). Its
   multibody's coordinates are in the tree's order (the chassis's absolute angle after the
   right thigh's where it has one), not q's. */
typedef struct wm_biped_work {
    wm_mb_body_t body[7];
    wm_mb_t mb;
    wm_mb_frame kin[WM_MB_FRAMES(7)];
    wm_real q[WM_BIPED_DOF], qd[WM_BIPED_DOF]; /* y's positions and rates in the tree's order */
    wm_real qdd_y[WM_BIPED_DOF];               /* the last evaluation's accelerations, q's order */
    wm_real Q[WM_BIPED_DOF], qdd[WM_BIPED_DOF], qdd_unit[WM_BIPED_DOF];
    wm_real fd[WM_MB_FD_WORK_LEN(WM_BIPED_DOF)];
    wm_real Q_hold[WM_BIPED_DOF], Q_hold_unit[WM_BIPED_DOF]; /* a hip path's holding forces */
} wm_biped_work;

typedef struct wm_biped_sim {
    const wm_biped_t *model;
    const wm_biped_tracking *tracking;  /* NULL: no PD generators */
    const wm_real *tau;                 /* NULL, or WM_BIPED_GENERATORS constant torques */
    const wm_knee_t *knee;              /* NULL, or a knee of the interface on the right knee */
    const wm_biped_hip_path *hip_path;  /* NULL: the hips free; else x and z follow it (their
                                           accelerations prescribed: start y on it) */
    wm_knee_state knee_state;
    wm_biped_contact_state contact;     /* wm_biped_contact_init, then wm_biped_update */
    wm_biped_work *work;                /* caller-owned scratch, not NULL */
} wm_biped_sim;

typedef struct wm_biped_out {
    wm_real joint[WM_BIPED_GENERATORS], joint_rate[WM_BIPED_GENERATORS]; /* generator coordinates */
    wm_real tau[WM_BIPED_GENERATORS];   /* generator torques applied (limits and knee included) */
    wm_real tau_knee, tau_rest;         /* the interface knee's torque and the rest torque on it */
    wm_real knee, knee_rate;            /* the interface knee's flexion kappa and its rate (the
                                           right knee's coordinate less sigma) */
    wm_real stance, stance_rate;        /* sigma and its rate (0 without a stance joint) */
    wm_real tau_stance;                 /* the torque on sigma (stance element and stops), flexion
                                           sense, N m */
    wm_vec2 grf[2];                     /* the ground's force on each foot, N */
    wm_real cop_x[2];                   /* its centre of pressure (the ankle's x when unloaded) */
    int contacts[2];                    /* points in contact */
    wm_real mass;                       /* kg */
    wm_vec2 com, com_velocity;          /* the whole body's */
    wm_real energy;                     /* kinetic and gravitational, J */
    wm_real p_generators;               /* power of the generators, limits and knee into the body */
    wm_real p_ground;                   /* power of the ground's forces into the body, W */
    wm_real p_external;                 /* power of the external loads (wm_biped_eval_loaded) and
                                           of the drive that holds the hips on a hip path, W */
    wm_vec2 hip_drive;                  /* that drive's force on the hips, N (0 without a path) */
} wm_biped_out;

/* External loads on the biped (a push, an obstacle, a device on a segment): a callback that
   adds generalised forces to Q (WM_BIPED_DOF) with wm_mb_add_point_force and
   wm_mb_add_frame_torque on the biped's tree `mb` at the kinematics `kin` (frames: 0 the HAT,
   the parts' wm_biped_frame; Q in the tree's order, see wm_biped_work), and the power of its forces
   into the body to *power (which comes in at 0). A status other than WM_OK ends the
   evaluation with it. */
typedef wm_status (*wm_biped_load_fn)(void *ctx, const wm_mb_t *mb, const wm_mb_frame *kin,
                                      wm_real t, const wm_real *y, wm_real *Q, wm_real *power);

/* Timmers Table A-1's able-bodied segments (wm_segment_seed004: HAT, intact thighs, shanks and
   feet; 80 kg), five contact points along each sole from the heel (-0.04 m) to the ball
   (0.16 m); the library's Hunt-Crossley ground (wm_hunt_crossley_default); mu = 0.8,
   k_tangent = 8e4 N/m, c_tangent = 600 N s/m, v_eps = 0.01 m/s (our assumptions: Geyer &
   Herr 2010's sliding friction 0.8; a stiff, nearly critically damped anchor for a foot);
   the anchored law, Geyer's law's own constants as his file has them (mu_stick 0.9, v_stick
   0.01 m/s, v_relax 0.03 m/s);
   no joint limits; no stance joint, its chassis the 3R60's middle links (Timmers Table B-2's
   rigid sets 6-7, 9-10 and 11-12, between the socket's set 1-4 and the shank's 13-16: our
   reading of the topology; 0.2316 kg, their inertias about their own centres summed, 1.58e-4
   kg m^2, the centre on the axis: their places are not printed) and stops on sigma at 0 and
   15 deg (the 3R60's stance flexion range, about 15 deg: Timmers sec IV; 5000 N m/rad and
   2 N m s/rad, our assumption: about critical on the chassis); gravity 9.81 m/s^2; flat
   ground. */
WM_API wm_biped_t wm_biped_default(void);
/* The Toronto MHSc thesis's own biped (Table 6-1: its amputee subject's segment lengths and
   masses, the prosthetic shank and foot on the right): HAT 0.59 m / 59.38 kg, thighs 0.44 m /
   8.75 kg, shanks 0.42 m / 4.07 kg (left, intact) and 0.407 m / 0.7646 kg (right: knee,
   pylon and dynamic foot), feet 0.25 m long and 0.094 m high, 1.27 kg (left) and 0.98 kg
   (right: shell and shoe). The thesis takes the intact segments' centres of mass and inertias
   from Dempster (as Winter 2009 Table 4.1 gives them: derived here) and the prosthetic ones
   from SolidWorks models it does not print: those get Dempster's ratios too (our assumption).
   Five contact points along each sole, from the heel, 0.05 m behind the ankle (our
   assumption: the thesis does not place the ankle), to the toe; the rest (ground, friction,
   limits, gravity) as wm_biped_default. */
WM_API wm_biped_t wm_biped_toronto(void);
WM_API wm_status wm_biped_check(const wm_biped_t *m);
/* The multibody frame of a part of leg 0 (right) or 1 (left) in the biped's kinematics (0 is
   the HAT's); -1 for NULL, a leg or part out of range, or the chassis of a model without it. */
WM_API int wm_biped_frame(const wm_biped_t *m, int leg, wm_biped_part part);
/* Fills *t with the defaults (in place: the struct is 1.2 KB in double): every reference 0
   (with w = 2 pi, a 1 s stride when harmonics are added), every gain 0. WM_EINVAL for NULL. */
WM_API wm_status wm_biped_tracking_default(wm_biped_tracking *t);
WM_API wm_status wm_biped_tracking_check(const wm_biped_tracking *t);
/* No anchors (every point free). */
WM_API wm_biped_contact_state wm_biped_contact_init(void);
/* The hips held still at x = 0, 0.9 m up (every series zero but z's constant; w = 2 pi: a 1 s
   stride when harmonics are added). */
WM_API wm_biped_hip_path wm_biped_hip_path_default(void);
/* WM_OK for a path of finite numbers and valid series; WM_EINVAL (NULL), WM_ENONFINITE,
   wm_fourier_check's statuses. */
WM_API wm_status wm_biped_hip_path_check(const wm_biped_hip_path *p);
/* The path's hip position at t; v and a (may be NULL) its velocity and acceleration. */
WM_API wm_vec2 wm_biped_hip_path_eval(const wm_biped_hip_path *p, wm_real t, wm_vec2 *v, wm_vec2 *a);
/* y standing still: every angle 0 (legs straight, feet flat, HAT upright), the hips at x and at
   the height where the lowest contact point of either foot touches z = 0 (the shorter leg's
   sole above the ground). */
WM_API wm_status wm_biped_stand(const wm_biped_t *m, wm_real x, wm_real *y);
/* y posed from the generator coordinates coord[7] and their rates rate[7] (hip flexion, knee
   flexion, ankle dorsiflexion of each leg, the HAT's angle): the absolute angles, the hips at
   x and at the height where the lowest contact point of either foot touches z = 0 (plus
   lift), and the hips' velocity such that the stance leg's ankle (0 right, 1 left) is still.
   WM_EINVAL (NULL), WM_EDOMAIN (stance not 0 or 1, a model that fails its check),
   WM_ENONFINITE. */
WM_API wm_status wm_biped_pose(const wm_biped_t *m, const wm_real *coord, const wm_real *rate,
                               int stance, wm_real x, wm_real lift, wm_real *y);
/* dy (may be NULL) and out (may be NULL) at (t, y). WM_EINVAL (NULL s, model, work or y),
   WM_ENONFINITE, WM_ERANGE, WM_ESINGULAR. */
WM_API wm_status wm_biped_eval(const wm_biped_sim *s, wm_real t, const wm_real *y, wm_real *dy,
                               wm_biped_out *out);
/* wm_biped_eval with external loads: load(load_ctx, ...) adds its generalised forces after the
   generators and the ground (load NULL: wm_biped_eval). Also WM_ERANGE for a non-finite load. */
WM_API wm_status wm_biped_eval_loaded(const wm_biped_sim *s, wm_biped_load_fn load, void *load_ctx,
                                      wm_real t, const wm_real *y, wm_real *dy, wm_biped_out *out);
WM_API wm_status wm_biped_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx);
/* Advances the discrete state to (t, y): the anchors (set at touchdown, moved to the friction
   limit while sliding, cleared at lift-off) and the knee's state. Once per accepted step or
   control period. */
WM_API void wm_biped_update(wm_biped_sim *s, wm_real t, const wm_real *y);
/* wm_biped_update that also gives the outputs its evaluation at (t, y) made (out may be NULL;
   all zero when the evaluation fails). */
WM_API void wm_biped_update_out(wm_biped_sim *s, wm_real t, const wm_real *y, wm_biped_out *out);
/* A tracking problem for an optimiser (Toronto MHSc sec 6: the generators' gains found by
   forward-dynamic optimisation of eq 5): the biped runs from y0 for `duration` (RK4 at h, the
   discrete state updated every 1 ms) and the cost is eq 5's sum averaged over n_samples
   uniform instants of the run, against the references (target NULL) or a recorded trajectory
   (target: n_samples rows of WM_BIPED_GENERATORS coordinates, row i at (i + 1) duration /
   n_samples). A run that fails (a status, or the hips below half their standing height)
   costs 1000 plus the share of the run not completed, so an optimiser sees a slope to
   follow. */
typedef struct wm_biped_problem {
    const wm_biped_t *model;
    const wm_knee_t *knee;              /* NULL, or the knee on the right leg */
    wm_biped_tracking tracking;         /* the references, and the gains the parameters replace */
    wm_real y0[WM_BIPED_STATES];
    wm_real duration;                   /* s, > 0, at most WM_RK4_MAX_STEPS steps of h */
    wm_real h;                          /* RK4 step, s, > 0, at most 1 ms */
    int n_samples;                      /* >= 1 */
    const wm_real *target;              /* NULL: the references */
    wm_real range[WM_BIPED_GENERATORS]; /* eq 5's ranges, rad; 0 leaves a coordinate out */
    unsigned free_gains;                /* bit g set: generator g's kp and kd are parameters */
    const wm_biped_hip_path *hip_path;  /* NULL: the hips free; else driven on it (the run starts
                                           with y0's hip position and rates replaced by the
                                           path's at t = 0) */
    int ros2;                           /* the stepper: 0 RK4 at h; 1 ROS2 at h on the positions
                                           and rates (wm_ros2_make_mechanical), its Jacobian by
                                           differences kept for jac_reuse steps and formed again
                                           at every change of the contacts' state (a stiff ground
                                           at steps RK4 cannot take: docs/readings.md) */
    int jac_reuse;                      /* ROS2: steps a Jacobian serves, 0..1000 (0 reads as 1) */
} wm_biped_problem;

/* The scratch of one run (caller-owned, about 3.5 KB in double: keep it off a small stack). */
typedef struct wm_biped_run_work {
    wm_biped_work eval;
    wm_biped_tracking tracking;
    wm_biped_sim sim;
    wm_real rk[WM_RK4_WORK_LEN(WM_BIPED_STATES)];
    wm_real ros2[WM_ROS2_MECH_WORK_LEN(WM_BIPED_STATES)]; /* ROS2's (ros2 1) */
    wm_real y[WM_BIPED_STATES];
} wm_biped_run_work;

/* The number of parameters of p (2 per free generator), or -1 for NULL. */
WM_API int wm_biped_problem_size(const wm_biped_problem *p);
/* The cost of parameters params[0 .. n - 1] (for each free generator in order: kp, kd; a
   negative or non-finite one is a failed run), the flat entry point an optimiser calls.
   record (may be NULL) receives the coordinates at each sample (n_samples rows of
   WM_BIPED_GENERATORS: a target for another run). Returns -1 for NULL arguments, a problem
   that fails its checks or n other than wm_biped_problem_size(p). */
WM_API wm_real wm_biped_problem_cost(const wm_biped_problem *p, const wm_real *params, int n,
                                     wm_biped_run_work *work, wm_real *record);
/* wm_biped_problem_cost that also records the generator coordinates' rates (rad/s) at each
   sample into record_rates (may be NULL; n_samples rows of WM_BIPED_GENERATORS, as record):
   the angular velocities that the thesis's Tables 7-1 and 7-2 compare. */
WM_API wm_real wm_biped_problem_run(const wm_biped_problem *p, const wm_real *params, int n,
                                    wm_biped_run_work *work, wm_real *record, wm_real *record_rates);

/* =============================================================================================
   The WalkMECH leg (Unal sec III): thigh, shank and foot on a floating hip
   =========================================================================================== */
/* The hip (joint 0: X, Z, Ry) carries the rest of the body; its pitch is the thigh angle, which
   a PD torque tracks (sec III-F); the sound leg's ground reaction acts at the hip (an input).
   The knee and ankle are passive: C2 from a point on the thigh (joint 3) to the slider on the
   foot (joint 5), C3 at the ankle, CL between knee and ankle, soft stops, heel and toe on the
   ground (walkmech.h elements). The slider is massless: it moves along its rail at the speed
   its rail friction lets the C2 force push it, and stops at the bounds of its mode.
   Geometry and masses are OUR ASSUMPTIONS (the paper prints none). */
enum {
    WM_WL_X = 0, WM_WL_Z, WM_WL_THIGH, WM_WL_SHANK, WM_WL_FOOT, WM_WL_SLIDER,
    WM_WL_VX, WM_WL_VZ, WM_WL_W_THIGH, WM_WL_W_SHANK, WM_WL_W_FOOT,
    WM_WL_WORK_HIP, WM_WL_WORK_SOUND, WM_WL_WORK_GROUND, WM_WL_WORK_OTHER,
    WM_WL_N /* state size: positions, slider, velocities, then four work integrals (J) */
};
/* The generalised coordinates of the floating chain, as its dynamics order them (the hip's
   x and z, then the thigh, shank and foot angles): the rows of Q, M and the accelerations. */
enum { WM_WL_Q_X = 0, WM_WL_Q_Z, WM_WL_Q_THIGH, WM_WL_Q_SHANK, WM_WL_Q_FOOT, WM_WL_NQ };

typedef struct wm_walkmech_leg_t {
    wm_walkmech_t dev;         /* the device elements */
    wm_leg_t leg;              /* thigh, shank, foot (foot frame: origin at the ankle) */
    wm_real m_hip;             /* rest of the body, kg */
    wm_vec2 c2_top;            /* C2's upper point (joint 3) in the thigh frame, m */
    wm_real rail_z;            /* height of the slider's rail in the foot frame, m */
    wm_real c2_rest;           /* C2 length at zero extension, m */
    wm_real rail_damping;      /* slider rail friction, N s/m */
    wm_real rail_stop_k;       /* stiffness of the slider's bounds, N/m */
    wm_limit_t knee_stop, ankle_stop;
    wm_pd_t hip_pd;            /* thigh-angle tracking (sec III-F) */
    wm_real stride_period;     /* s: the stride phase that times CL with dev.cl_by_clock (0 at heel strike) */
    wm_real ground_z;          /* m */
    /* The sound leg as a regulator (OUR DEPARTURE, 0 in the paper's configuration, whose sound
       leg is its subject's measured force alone): while the input's vertical force bears a
       share s = min(f_z / (body weight), 1) of the body, it adds
         s (sound_kz (z_ref - z) + sound_cz (vz_ref - z'), sound_cx (vx_ref - x'))
       at the hip, the total vertical force kept >= 0 (a leg pushes), towards the sim's hip path
       (wm_walkmech_sim.hip_path) or, without one, the constant height sound_z_ref (vz_ref 0)
       and speed sound_vx_ref. A measured force drives the model consistently for the stride it
       was measured on; another subject's (Winter's) lifts or drops the body a few cm a stride,
       which ends a walk of many strides. */
    wm_real sound_kz, sound_cz;  /* N/m, N s/m, >= 0 */
    wm_real sound_z_ref;         /* the hip height it holds, m */
    wm_real sound_cx;            /* N s/m, >= 0 */
    wm_real sound_vx_ref;        /* the forward speed it holds, m/s */
} wm_walkmech_leg_t;

typedef struct wm_walkmech_leg_mode {
    wm_walkmech_cl_state cl;
    wm_walkmech_slider_mode slider;
} wm_walkmech_leg_mode;
/* The mode of a leg at rest: the linkage released and disarmed, no slider latch (the first
   wm_walkmech_leg_update_mode sets it from the state). */
WM_API wm_walkmech_leg_mode wm_walkmech_leg_mode_init(void);

/* Inputs at time t: the thigh angle to track, its rate, and the sound leg's ground reaction. */
typedef void (*wm_walkmech_input_fn)(void *ctx, wm_real t, wm_real *thigh, wm_real *thigh_rate,
                                     wm_vec2 *f_sound);
/* The hip's path at time t that the sound leg's regulator holds (wm_walkmech_leg_t.sound_*):
   its height, vertical rate and forward speed (m, m/s). */
typedef void (*wm_walkmech_hip_path_fn)(void *ctx, wm_real t, wm_real *z, wm_real *vz, wm_real *vx);

/* Everything the right-hand side needs: the model, its discrete mode, the inputs, and an optional
   knee of the knee interface (section 5) acting at the knee beside the device's own elements
   (CL and the hyperextension stop): a 3R60 swing damper, the All-Terrain knee, a spring knee, a
   user law. Its torque's power goes to the "other" work integral; a sticking knee holds what
   the rest of the leg applies (tau_rest of the out record). This is the ctx of
   wm_walkmech_leg_rhs and of the guards. */
typedef struct wm_walkmech_sim {
    const wm_walkmech_leg_t *model;
    wm_walkmech_leg_mode mode;
    wm_walkmech_input_fn input;
    void *input_ctx;
    const wm_knee_t *knee;      /* NULL: the device's knee alone */
    wm_knee_state knee_state;   /* wm_knee_state_init(); wm_walkmech_leg_update_mode advances it */
    wm_walkmech_hip_path_fn hip_path; /* NULL: the model's constant sound_z_ref and sound_vx_ref;
                                         called with input_ctx */
} wm_walkmech_sim;

typedef struct wm_walkmech_leg_out {
    wm_real knee, knee_rate, ankle, ankle_rate; /* flexion / dorsiflexion, rad, rad/s */
    wm_real tau_knee, tau_ankle;  /* device torques, knee-flexion / dorsiflexion sense, N m */
    wm_real tau_knee_added;       /* the sim's knee (0 without one), knee-flexion sense, N m */
    wm_real tau_rest;             /* with a sim knee: the flexion torque of the rest of the leg
                                     (the knee torque -tau_rest holds the knee still), N m */
    wm_real tau_hip;              /* PD torque on the thigh, N m */
    wm_real c2_x, c2_force;       /* C2 extension (m) and force (N) */
    wm_real c2_energy, c3_energy, cl_energy; /* J */
    wm_real slider_u_rate;        /* m/s */
    wm_walkmech_contact ground;
    wm_vec2 f_sound;
    wm_real power_hip, power_sound, power_other; /* W (ground power is ground.power) */
} wm_walkmech_leg_out;

WM_API wm_walkmech_leg_t wm_walkmech_leg_default(void);
WM_API wm_status wm_walkmech_leg_check(const wm_walkmech_leg_t *m);
/* C2's length at rest by the default's rule (knee straight, foot flat, the slider at the back
   latch), m (the default's c2_rest is it less C2's extension at rest). 0 for NULL. */
WM_API wm_real wm_walkmech_leg_c2_rest_length(const wm_walkmech_leg_t *m);
/* The model's real parameters by name, for parameter files and searches (SI units, angles in
   rad): the knee's alignment (knee_alignment: the ankle ahead of the knee's axis in the shank
   frame, m), the stops, C2's geometry and law, C3, CL, the slider's bounds and release angle,
   the ground, the hip's PD and the sound leg's regulator; wm_walkmech_leg_param_name lists
   them. set_named also takes the flags "cl_by_clock", "c2_printed" and "contact_printed" (1 for
   any value but 0). Setting changes no other field (c2_rest stays as set: see
   wm_walkmech_leg_c2_rest_length); call wm_walkmech_leg_check after. */
#define WM_WALKMECH_LEG_PARAMS 44
WM_API const char *wm_walkmech_leg_param_name(int i); /* "?" out of range */
WM_API wm_real wm_walkmech_leg_param_get(const wm_walkmech_leg_t *m, int i); /* 0 for NULL or out of range */
/* 1 when set, 0 for NULL, an unknown name or an index out of range. */
WM_API int wm_walkmech_leg_param_set(wm_walkmech_leg_t *m, int i, wm_real v);
WM_API int wm_walkmech_leg_param_set_named(wm_walkmech_leg_t *m, const char *name, wm_real v);
/* State derivative and diagnostics at (t, y); dy or out may be NULL. WM_EINVAL (NULL s, y,
   s->model or s->input), WM_EDOMAIN (a leg of other than 3 segments), WM_ENONFINITE (a NaN or
   Inf state), WM_ERANGE (a result overflows: states or parameters far beyond a leg's),
   WM_ESINGULAR (the mass matrix). The model is not checked here: call wm_walkmech_leg_check
   once before integrating. */
WM_API wm_status wm_walkmech_leg_eval(const wm_walkmech_sim *s, wm_real t, const wm_real *y,
                                      wm_real *dy, wm_walkmech_leg_out *out);
WM_API wm_status wm_walkmech_leg_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx);
/* The Jacobian of wm_walkmech_leg_rhs for the linearly implicit stepper (a wm_jac_fn, ctx the
   sim: wm_ros2_make(WM_WL_N, wm_walkmech_leg_rhs, wm_walkmech_leg_jacobian, &sim, work)),
   assembled from the laws' own partials: the ground's normal and friction laws at heel and
   toe, C2 between its two points and the slider's rail, C3, CL, the stops, the hip's PD and the
   sim knee's df_dx and df_dv, through the point Jacobians (K = dQ/dq, C = dQ/dqd), and the
   accelerations' rows M^-1 K, M^-1 C. Left out: the inertial terms (dM/dq qdd and the bias's
   derivatives) and the sim knee's rest-torque coupling; the work integrals' rows are the
   powers' partials. ROS2 keeps its order 2 with any
   matrix in place of the exact Jacobian (a W-method, Verwer, Spee, Blom & Hundsdorfer 1999),
   and the stiff terms are all in. dfdt (may be NULL) gets the inputs' time derivative (the hip
   reference and the sound leg's force, by a central difference of the input). WM_EINVAL,
   WM_ENONFINITE, WM_ESINGULAR (the mass matrix), as wm_walkmech_leg_eval. */
WM_API wm_status wm_walkmech_leg_jacobian(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt,
                                          void *ctx);
/* The model's guards for wm_rk4_integrate_guards (heel, toe, knee stop, ankle stops, slider
   bounds, CL's trigger (the ankle at neutral) or window, release angle, C2 tension, the sim
   knee's stops); returns their number. */
WM_API int wm_walkmech_leg_guards(const wm_guard_fn **guards);
/* Sets the discrete mode from the state at t (CL by its trigger, wm_walkmech_cl_trigger on the
   heel's and toe's contact and the ankle, or in its clock window; slider latches, the
   sim knee's state by wm_knee_update); returns the energy the switch releases (J, a CL
   release), to be booked as a loss (0 without a sim, its model or the state). */
WM_API wm_real wm_walkmech_leg_update_mode(wm_walkmech_sim *s, wm_real t, const wm_real *y);
/* Mechanical energy: kinetic + gravitational + C2 + C3 + CL (J). Its change over a run equals
   the four work integrals of the state minus the booked releases (with the continuous C2 law:
   the printed one jumps at its thresholds and has no potential); 0 without a sim, its model or
   the state. */
WM_API wm_real wm_walkmech_leg_energy(const wm_walkmech_sim *s, const wm_real *y);

/* =============================================================================================
   The muscle-reflex walker (Geyer & Herr 2010; Timmers's amputee, 3R60 and CMG)
   =========================================================================================== */
/* THE MODEL (Geyer & Herr 2010, IEEE TNSRE 18(3); their published files, docs/readings.md
   "The reflex walker"):
     body      wm_biped_t with Geyer's segments (80 kg: HAT 53.5, thighs 8.5, shanks 3.5,
               feet 1.25 kg; 0.5 m thigh and shank, the ankle on the heel-ball line 0.16 m
               behind the ball) and his two contact points a foot, heel and ball;
     ground    his normal law F = k d (1 + d'/0.03 m/s), k = BW / 1 cm, which is the library's
               Hunt-Crossley law with n = 1 and lambda = k / (0.03 m/s); sliding friction 0.8;
               the biped's anchored stick (our stiffer stand-in for his two-state law);
     muscles   seven a leg (SOL, TA, GAS, VAS, HAM, GLU, HFL; wm_reflex_muscle order) with
               Geyer's F_max, v_max, l_opt, l_slack and attachments, the library's Hill model
               (muscle.h), torque r(phi) F as Geyer applies it (geyer_torque = 1) or the
               energy-consistent rho r F (0);
     limits    soft stops at Geyer's limits (knee 5 deg of flexion, ankle -40..20 deg of
               dorsiflexion, hip 50 deg of extension), his law tau = c dphi (1 + dphi'/w_max);
     control   wm_reflex_step for each leg at control_dt (1 kHz), the stimulations held over
               the control period, stance = the foot in contact, leg load = Geyer's thigh
               pressure sheet relative to the HAT's weight (load_grf 0: the ground's force less
               the weight of the leg below the sheet), the trailing leg's stimulations mixed by
               its load (wm_reflex_t.trailing_mix, the Geyer-lab Simulink library's);
     steps     RK4 at 20 us (h; Geyer's stiff ground law needs h under about 50 us).
   y = (biped q, qd: 20; l_CE[leg][muscle]: 14; a[leg][muscle]: 14; WalkMECH's slider: 1), leg 0
   right, 1 left.
   Limits: Geyer's walking controller has no standing balance: set down on both feet the
   walker does not stand. wm_walker_stand_t adds one (our addition, off by default). */
#define WM_WALKER_MUSCLES WM_REFLEX_MUSCLES
#define WM_WALKER_LCE WM_BIPED_STATES                        /* first l_CE in y */
#define WM_WALKER_ACT (WM_BIPED_STATES + 2 * WM_WALKER_MUSCLES) /* first activation in y */
#define WM_WALKER_SLIDER (WM_BIPED_STATES + 4 * WM_WALKER_MUSCLES) /* WalkMECH's slider, m (0, still,
                                                                   without it) */
#define WM_WALKER_STATES (WM_WALKER_SLIDER + 1)
#define WM_WALKER_MAX_EVENTS 128 /* touchdowns (and lift-offs) a leg recorded */
#define WM_WALKER_DEBOUNCE 40    /* control samples a contact change must last to be a gait event */

/* The prosthetic knee on the right leg (wm_walker_t.knee_kind). */
typedef enum wm_walker_knee_kind {
    WM_WALKER_KNEE_INTACT = 0,  /* no prosthesis: the right knee is the muscles' */
    WM_WALKER_KNEE_3R60,        /* wm_walker_t.knee is a 3R60 (WM_KNEE_3R60) with both its joints
                                   (Timmers App. B; wm_walker_amputee): its swing element and
                                   friction on the knee's joint, its stance element on the
                                   biped's stance joint (body.stance_joint 1) */
    WM_WALKER_KNEE_INTERFACE,   /* wm_walker_t.knee acts as it is (any knee of the interface) */
    WM_WALKER_KNEE_WALKMECH,    /* the WalkMECH leg (wm_walker_t.walkmech, wm_walker_use_walkmech) */
    WM_WALKER_KNEE_3R60_SWITCH  /* a departure: the 3R60 reduced to one joint that the walker
                                   switches between the stance and swing elements
                                   (wm_walker_3r60_switch; docs/readings.md) */
} wm_walker_knee_kind;

/* WalkMECH as the amputee's prosthetic leg (wm_walker_use_walkmech: Unal et al. 2010's device
   on Timmers's amputee, our combination, which neither paper simulates): its knee the device's
   hyperextension stop and CL's knee torque; its ankle C3, CL's ankle torque and the device's
   stop; C2 from a point of the residual thigh to the slider on the foot's rail, the slider a
   state of the walker (y[WM_WALKER_SLIDER]) moving at the rate its rail's friction lets C2 and
   the rail's bounds push it (the WalkMECH leg's law). CL's trigger (wm_walkmech_cl_trigger)
   reads the prosthetic foot's heel and ball contact points; the walker has no stride clock, so
   dev.cl_by_clock must be 0. The device's stops are its own structure: eq 3's stop term does
   not charge them (as it does not the 3R60's). */
typedef struct wm_walker_walkmech_t {
    int on;                 /* 1: the right leg is WalkMECH (knee_kind WM_WALKER_KNEE_WALKMECH) */
    wm_walkmech_t dev;      /* C2, C3, CL and the slider's bounds (its contact laws unused: the
                               walker's ground acts on the foot) */
    wm_vec2 c2_top;         /* C2's upper point in the thigh frame, m */
    wm_real rail_z;         /* the slider's rail in the foot frame (origin at the ankle), m */
    wm_real c2_rest;        /* C2's length at zero extension, m, > 0 */
    wm_real rail_damping;   /* the rail's friction, N s/m, > 0 */
    wm_real rail_stop_k;    /* the stiffness of the slider's bounds, N/m, >= 0 */
    wm_limit_t knee_stop, ankle_stop; /* knee flexion, ankle dorsiflexion, rad */
} wm_walker_walkmech_t;

/* The initial pose (Geyer's nms_model_MechInit: the left leg in stance). */
typedef struct wm_walker_pose_t {
    wm_real speed;                 /* the hips' forward speed, m/s (1.3) */
    wm_real stance[3], swing[3];   /* hip flexion, knee flexion, ankle dorsiflexion, rad */
    wm_real trunk;                 /* the HAT's forward lean, rad */
} wm_walker_pose_t;

/* Timmers's CMG in the prosthetic shank (sec II-E, App. D; wm_walker_add_cmg) and its trip
   detector on the intact shank. */
typedef struct wm_walker_cmg_t {
    int on;                /* 0: no CMG */
    wm_cmg_t cmg;          /* the flywheel, its gimbal motor and mounting (wm_cmg_default) */
    wm_cmg_gains_t gains;  /* D-8..D-13 (wm_cmg_gains_default) */
    wm_trip_t trip;        /* the detector on the intact shank's accelerometer; its threshold
                              is this walker's (wm_walker_add_cmg) */
    int fall_control;      /* 1: a detected trip hands the gimbal to the fall controller */
    wm_real fall_time;     /* s the fall controller acts after a detection (0.5: Timmers Fig 6b,
                              active 7.4 .. 7.9 s) */
    int substeps;          /* the gimbal's RK4 steps within each walker step (10) */
    int y_right;           /* the shank frame's y axis: 0 to the left (x forward, z up: our
                              reading), 1 to the right (the text does not fix it; it flips
                              the sense of tau_AP and of D-11's leg angle) */
} wm_walker_cmg_t;

/* A standing-balance reflex for SOL and TA (our addition: Geyer & Herr 2010's controller is a
   walking controller with none): the "ankle strategy" of quiet standing (Winter 1995, "Human
   balance and posture control during standing and walking", Gait & Posture 3), a delayed PD on
   the centre of mass's horizontal offset from each ankle, u = kp (x_com - x_ankle - x0) +
   kd v_com; SOL gets max(u, 0) and TA max(-u, 0) on top of their reflexes. kp 0: off (walking
   never uses it). */
typedef struct wm_walker_stand_t {
    wm_real kp;     /* stimulation per m (20, our choice) */
    wm_real kd;     /* per m/s (8, our choice) */
    wm_real x0;     /* the offset held, m (0.03: the centre of mass a little ahead of the ankle) */
    wm_real delay;  /* s (0.02: Geyer's long loop of the ankle muscles) */
} wm_walker_stand_t;

/* A box on the ground that the feet's contact points collide with (height 0: none): its
   faces push a point out through the nearest one with the ground's normal law and its
   sliding friction. */
typedef struct wm_walker_obstacle_t {
    wm_real x, width, height; /* from x to x + width, m, from the ground up */
    int feet;                 /* bit 0 the right (prosthetic) foot, bit 1 the left */
} wm_walker_obstacle_t;

typedef struct wm_walker_t {
    wm_biped_t body;
    wm_muscle_t muscle[2][WM_WALKER_MUSCLES];          /* [leg][wm_reflex_muscle] */
    wm_muscle_geometry_t geometry[2][WM_WALKER_MUSCLES];
    int present[2][WM_WALKER_MUSCLES];                 /* 0: no such muscle (an amputated leg) */
    wm_muscle_shape_t shape;
    wm_metabolic_t metabolic;
    wm_reflex_t reflex[2];         /* each leg's (the same for an able-bodied walker) */
    wm_walker_knee_kind knee_kind; /* the right knee: intact (default) or prosthetic */
    wm_knee_t knee;                /* the prosthetic knee (a 3R60 by default, checked always) */
    wm_real ankle_k[2], ankle_c[2]; /* a passive ankle-foot's spring (N m/rad) and damper
                                      (N m s/rad) about dorsiflexion 0 (0: none) */
    int amputee;                   /* 1: the right leg is prosthetic (wm_walker_amputee) */
    wm_walker_pose_t pose;
    wm_real stop_lo[3], stop_hi[3]; /* joint stops: hip flexion, knee flexion, ankle
                                      dorsiflexion, rad (the generators' senses) */
    wm_real stop_k, stop_lambda;   /* the stops' law: N m/rad, N m s/rad^2 */
    int geyer_torque;              /* 1: r F (Geyer's models); 0: rho r F (energy-consistent) */
    int seeded_delays;             /* the reflexes' delays at the start: 0 Simulink's TransportDelay
                                      (0 until t = delay, Geyer's models); 1 seeded with the
                                      initial sensors (our departure) */
    int rolling_start;             /* the initial velocities: 0 Geyer's (every segment moving
                                      forward at pose.speed, no joint turning); 1 the stance leg
                                      turning about its still ankle (our departure) */
    int load_grf;                  /* the leg-load sensor: 0 Geyer's thigh pressure sheet (the
                                      published configuration); 1 the foot's vertical ground
                                      force over the HAT's weight, clipped to 1 (our departure,
                                      which the shipped optimised sets were found with) */
    wm_real control_dt;            /* s (1 ms) */
    wm_real h;                     /* the step, s (RK4's, or ROS2's with ros2 1) */
    int ros2;                      /* the stepper: 0 RK4 at h (Geyer's configuration: his
                                      ground needs h under about 50 us); 1 the core's linearly
                                      implicit ROS2 at h on the model's positions and rates
                                      (wm_ros2_make_mechanical), its Jacobian by differences,
                                      kept for jac_reuse steps and formed again at every change
                                      of a contact point's state or of the 3R60's element (our
                                      departure, for searches: at 0.2 ms the published gait
                                      within 0.5 % of RK4's at 20 us in speed, about 5x as fast;
                                      docs/readings.md) */
    int jac_reuse;                 /* ROS2: steps one Jacobian serves, 1..1000 (16) */
    wm_real fall_height;           /* the run ends when the hips drop below this, m */
    wm_real fly_height;            /* or rise above this (a launched walker), m */
    wm_real v_ref;                 /* target speed of the cost, m/s */
    wm_walker_stand_t stand;          /* the standing-balance reflex (off by default: kp 0) */
    wm_walker_cmg_t cmg;              /* the CMG case study (off by default) */
    wm_walker_obstacle_t obstacle;    /* none by default */
    wm_walker_walkmech_t walkmech;    /* WalkMECH on the prosthetic side (off by default) */
} wm_walker_t;

/* What a run reports. */
typedef struct wm_walker_result {
    wm_status status;              /* WM_OK, or the status that stopped the run */
    int fell;                      /* the hips left [fall_height, fly_height] or the trunk
                                      tipped over 1 rad */
    wm_real t_end;                 /* s simulated */
    wm_real distance;              /* the hips' forward travel, m */
    wm_real speed;                 /* distance / t_end, m/s */
    wm_real metabolic;             /* J (Umberger, all 14 muscles) */
    wm_real stop_torque;           /* integral of |limit torques|, N m s */
    wm_real peak_force_bw;         /* the largest vertical ground force of one foot, in BW, at
                                      every step (the integrator's resolution) */
    /* the gait's quality, over the strides after the first four touchdowns (the whole run
       when there are fewer): means of each control sample, each lift-off, each swing */
    wm_real trunk_lean_mean;       /* the HAT's forward lean, rad */
    wm_real toe_off_ankle;         /* the ankle at lift-off (dorsiflexion, rad: < 0 plantarflexed) */
    wm_real swing_knee_peak;       /* each swing's largest knee flexion, rad */
    wm_real stance_ankle_work;     /* each stance's positive ankle work (push-off), J */
    wm_real stance_peak_force_mean; /* each stance's largest vertical force of its foot, in BW
                                      (at every step), averaged over the stances */
    wm_real stance_peak_force_max; /* and the largest of them: the per-stride peak, BW */
    int quality_samples, quality_toe_offs, quality_swings; /* what the means are over */
    /* the prosthetic (right) knee, over the same strides: each stance's largest stance
       flexion sigma (0 without the stance joint) and each swing's largest knee flexion, rad */
    wm_real prosthetic_stance_flexion, prosthetic_swing_flexion;
    int prosthetic_stances, prosthetic_swings;
    int n_td[2], n_lo[2];          /* touchdowns and lift-offs of each leg */
    wm_real td[2][WM_WALKER_MAX_EVENTS], lo[2][WM_WALKER_MAX_EVENTS]; /* their times, s */
    wm_real td_heel[2][WM_WALKER_MAX_EVENTS];       /* the heel's x at touchdown, m */
    wm_real td_other_heel[2][WM_WALKER_MAX_EVENTS]; /* and the other foot's heel then, m */
    wm_real pa_max[2][WM_WALKER_MAX_EVENTS];  /* peak ankle power of each stance, W/kg */
    wm_real px_b[2][WM_WALKER_MAX_EVENTS], px_p[2][WM_WALKER_MAX_EVENTS], pz[2][WM_WALKER_MAX_EVENTS];
                                   /* each stance's braking, propelling and vertical impulses,
                                      N s/kg (Timmers Table III) */
    wm_real y[WM_WALKER_STATES];      /* the final state */
    /* the CMG case study (times -1 when the event did not happen) */
    wm_real t_collision;           /* the first contact with the obstacle, s */
    wm_real t_detect;              /* the trip detector's detection, s */
    wm_real ap_walk_peak;          /* |tau_AP| on the shank while walking (before a detection) */
    wm_real ap_fall_peak;          /* |tau_AP| while the fall controller acts, N m */
    wm_real gm_peak;               /* |tau_GM|, N m */
    wm_real dh_max;                /* max |H(t) - H(t_detect)| while the fall controller acts,
                                      N m s (Timmers eq 3's Delta H, in the shank's frame) */
    wm_real trip_peak_walk;        /* the detector's filtered magnitude in the intact leg's
                                      swings before the collision (walking's own), m/s^2 */
    wm_real trip_peak;             /* and its peak in swing over the run */
    /* WalkMECH (walkmech.on), over the push-offs (heel-off to toe-off: CL engaged) that end
       after the first four touchdowns: means a push-off */
    wm_real walkmech_pushoff_g;    /* the prosthetic ankle's positive work, J (Unal Fig 2's G) */
    wm_real walkmech_from_storage; /* what C2, C3 and CL gave back meanwhile, J */
    wm_real walkmech_cl_lost;      /* what CL held at its release, J */
    wm_real walkmech_stance_knee_max; /* the prosthetic knee's largest flexion from touchdown to
                                      heel-off over those stances, rad */
    int walkmech_pushoffs;
    int walkmech_swing_contacts;   /* the prosthetic foot's contacts between toe-off (CL's
                                      release) and heel strike (the heel arming CL), in the
                                      swings that end after the first four touchdowns: the foot
                                      scuffing the ground (Unal et al.: it clears it), however
                                      long (the gait's events take this foot's stance from the
                                      trigger too: a drag is no touchdown); contacts within
                                      50 ms of each other count once, a landing's bounces not
                                      at all */
    int walkmech_swings;           /* those swings (toe-off to heel strike) */
} wm_walker_result;


/* The gimbal (integrated beside the body: wm_walker_gimbal_step_) and its controller's inputs. */
typedef struct wm_walker_gimbal {
    wm_real gamma, gamma_dot, integral; /* gimbal angle (rad), rate (rad/s), the PI's integral */
    wm_cmg_mode mode;                   /* the controller's mode this control period */
    wm_cmg_fall_in fall;                /* D-11's inputs this control period */
    wm_real omega_y;                    /* the prosthetic shank's rate about y this step, rad/s */
    wm_real tau_gm;                     /* the gimbal motor's torque, N m */
    wm_real tau_ap, tau_ml;             /* D-6's AP torque on the shank (its mean over the step)
                                           and its ML torque (out of the plane), N m */
    wm_trip_filters filters;
    wm_trip_state trip;
    wm_real fall_until;                 /* the fall controller acts until this time, s */
    wm_real gamma_detect;               /* the gimbal angle at the detection, rad */
} wm_walker_gimbal;

/* The 3R60 switch of WM_WALKER_KNEE_3R60_SWITCH (in the run's work: the model stays const). */
typedef struct wm_walker_3r60 {
    const wm_knee_t *r3r60;   /* the model's 3R60 */
    int loaded;               /* the foot on the ground: the stance element acts */
} wm_walker_3r60;

/* The run's books between control samples (internal: wm_walker_advance's; a contact change
   that lasts WM_WALKER_DEBOUNCE samples is an event, dated to its first sample). */
typedef struct wm_walker_books {
    int down[2], run[2];
    wm_real pa_max[2], imp[2][3];
    wm_real ankle_at_change[2]; /* the ankle at the first sample of a contact change */
    wm_real knee_peak[2];       /* the swing's largest knee flexion so far */
    wm_real sigma_peak;         /* the prosthetic stance's largest stance flexion so far */
    wm_real ankle_work[2];      /* the stance's positive ankle work so far, J */
    wm_real force_peak[2];      /* the stance's largest vertical force so far, BW */
    /* WalkMECH's push-off so far (wm_walker_walkmech_books_) */
    wm_real wm_g, wm_from, wm_lost, wm_knee, wm_storage;
    int wm_swing;       /* the prosthetic leg between toe-off and heel strike */
    int wm_touch;       /* its foot touches the ground there: 1 a scuff, 2 the stance's contact
                           (at toe-off, or its bounce) */
    int wm_last;        /* the kind of the last contact that ended (0: none yet) */
    int wm_pending;     /* the swing's contacts that ended, bounces merged */
    wm_real wm_since_end; /* s since the last of them ended */
} wm_walker_books;

/* Scratch and state of one run (about 80 KB in double: keep it off a small stack). A run begun
   by wm_walker_begin lives in it whole, so a copy of it (a plain struct copy) is a checkpoint
   from which wm_walker_advance continues as the original would. */
typedef struct wm_walker_work {
    wm_biped_work eval;
    wm_biped_sim sim;
    wm_reflex_state reflex[2];
    wm_real tau[WM_BIPED_GENERATORS];  /* muscles and stops, the generators' senses */
    wm_real stop[WM_BIPED_GENERATORS]; /* the stops' share */
    wm_muscle_rate rate[2][WM_WALKER_MUSCLES]; /* each muscle's at the last evaluation */
    wm_real stim[2][WM_WALKER_MUSCLES];
    wm_real rk[WM_RK4_WORK_LEN(WM_WALKER_STATES)];
    wm_real ros2[WM_ROS2_MECH_WORK_LEN(WM_WALKER_STATES)]; /* ROS2's (ros2 1) */
    wm_real y[WM_WALKER_STATES];       /* the state of the run */
    wm_biped_out out;                  /* the biped's outputs at the last control sample */
    wm_biped_out step_out;             /* and at the last RK4 step */
    wm_real grf_peak[2];               /* each foot's largest vertical force over the steps of
                                          the control period before the last sample, BW */
    wm_reflex_in in[2];                /* each leg's sensors then */
    wm_knee_t knee;                    /* the knee the biped sees (the 3R60's switch wraps it) */
    wm_walker_3r60 r3r60;              /* the 3R60 switch's state */
    const wm_walker_t *model;
    wm_walker_gimbal gimbal;              /* the CMG's gimbal, controller and trip detector */
    wm_delay_t stand_delay[2];         /* each leg's standing-balance signal */
    wm_real obstacle_force;            /* |force| of the obstacle at the last evaluation, N */
    wm_walkmech_leg_mode walkmech_mode; /* WalkMECH's CL and slider latches */
    wm_real slider_rate;               /* its slider's rate at the last evaluation, m/s */
    /* the run's own state (wm_walker_begin, wm_walker_advance) */
    long magic;                        /* WM_WALKER_BEGUN once begun */
    wm_rk4 stepper;                    /* RK4 or ROS2 (its ctx and work rebound at each advance) */
    wm_walker_books books;
    wm_walker_result acc;              /* the result's sums so far (means not yet taken) */
    unsigned long discrete;            /* the discrete state ROS2's Jacobian was formed in */
    long taken, samples;               /* steps and control samples so far */
    int steps_per_control, ended;      /* ended: the walker fell or a status stopped the run */
    wm_real x0, mass, dtc;             /* the hips' start, the walker's mass, the control period */
    /* the model's structure the run began with (an advance refuses another) */
    wm_real h, control_dt;
    int knee_kind, cmg_on, walkmech_on, ros2_on;
} wm_walker_work;
/* The run's observer: called once per control period with the time, the state, the biped's
   outputs and the stimulations (2 x 7); may be NULL. */
typedef void (*wm_walker_observer)(void *ctx, wm_real t, const wm_real *y, const wm_biped_out *o,
                                   const wm_real stim[2][WM_WALKER_MUSCLES]);

/* "SOL", "TA", "GAS", "VAS", "HAM", "GLU", "HFL" (wm_reflex_muscle order); "?" out of range. */
WM_API const char *wm_walker_muscle_name(int i);
/* Geyer & Herr 2010's walker with Geyer's published parameters (nms_model_MechInit and
   wm_reflex_default's ControlInit gains), filled in place (the struct is large). WM_EINVAL
   for NULL. */
WM_API wm_status wm_walker_default(wm_walker_t *w);
/* Every field, whether in use or not (the knee, the CMG, the obstacle, the standing reflex).
   WM_EINVAL (NULL), WM_ENONFINITE, WM_EDOMAIN (among them: a reflex or standing delay longer
   than its delay line holds at control_dt, WM_DELAY_MAX_SAMPLES - 2 samples); and the
   biped's, muscles', reflexes' and knee's own checks' statuses. */
WM_API wm_status wm_walker_check(const wm_walker_t *w);
/* The transfemoral amputee of Timmers's model: the right leg prosthetic with the 3R60 and
   both its joints (WM_WALKER_KNEE_3R60), a passive foot, the residual hip's three muscles.
   WM_EINVAL (NULL). */
WM_API wm_status wm_walker_amputee(wm_walker_t *w);
/* A departure for a walker with the 3R60 (knee_kind WM_WALKER_KNEE_3R60 or _SWITCH): on 1, the
   3R60 reduced to the biped's one knee joint, switched between its stance and swing elements
   (WM_WALKER_KNEE_3R60_SWITCH, the model the amputee sets of 2026-12-13 to 12-20 were found
   on; docs/readings.md "The 3R60's two joints"); on 0, both joints again. The option
   "ebs_switch" of a parameter file. WM_EINVAL (NULL), WM_EDOMAIN (no 3R60). */
WM_API wm_status wm_walker_3r60_switch(wm_walker_t *w, int on);
/* Makes an amputee walker's prosthetic leg WalkMECH (wm_walker_walkmech_t) from the WalkMECH
   leg `leg` (wm_walkmech_leg_default, or a set found for it): its device elements, stops and
   rail; its shank's and foot's masses and inertias; its knee's alignment (the ankle ahead of
   the knee's axis by the leg's shank's distal x); C2's upper point at the same place relative
   to the knee, and its rest length with the same extension at rest (knee straight, foot flat,
   the slider at the back latch) on the walker's shank. The passive ankle spring goes (C3 and
   the stop are the ankle's). WM_EINVAL (NULL), WM_EDOMAIN (not an amputee walker, one with the
   CMG, which rides on the 3R60's shank; a leg whose shank does not hang down), the leg's
   check. */
WM_API wm_status wm_walker_use_walkmech(wm_walker_t *w, const wm_walkmech_leg_t *leg);
/* Timmers's CMG in the prosthetic shank (its mass and inertia join the shank; cmg.on = 1).
   WM_EINVAL (NULL), the CMG's check, WM_ENONFINITE / WM_EDOMAIN (a shank that is not a body). */
WM_API wm_status wm_walker_add_cmg(wm_walker_t *w);

/* The optimised parameters as a flat vector: the left leg's 23 reflex gains and offsets (not
   the delays; an able-bodied walker's right leg shares them), the 8 of the initial pose, and
   for an amputee the prosthetic leg's 13 hip-law gains (p_*). */
#define WM_WALKER_GAINS 23     /* a leg's reflex gains and offsets */
#define WM_WALKER_PARAMS 31    /* an able-bodied walker's parameters: the gains and the pose */
#define WM_WALKER_HIP_GAINS 13 /* the prosthetic leg's hip laws (trunk balance, swing hip) */
#define WM_WALKER_PARAMS_MAX (WM_WALKER_PARAMS + WM_WALKER_HIP_GAINS)
/* WM_WALKER_PARAMS, WM_WALKER_PARAMS_MAX for an amputee, 0 for NULL. */
WM_API int wm_walker_params_count(const wm_walker_t *w);
/* Parameter i's name ("g_sol", ..., "p_g_glu"); "?" out of range. */
WM_API const char *wm_walker_param_name(int i);
/* p[0 .. count - 1] from w / into w (set copies the left leg's gains to the right leg, then an
   amputee's p_* over its hip laws; it does not check: call wm_walker_check). The count, 0
   for NULL. */
WM_API int wm_walker_params_get(const wm_walker_t *w, wm_real *p);
WM_API int wm_walker_params_set(wm_walker_t *w, const wm_real *p);
/* Sets one parameter, or one of the model's options, by name: 1, or 0 if the name is unknown
   (or not one of this walker's). The options are not in the vector (wm_walker_option_*). */
WM_API int wm_walker_param_set_named(wm_walker_t *w, const char *name, wm_real v);
/* The model's options that a parameter file may set by name beside the parameters: "h" (the
   step, s, in [1e-6, control_dt]: wm_walker_check), "load_grf", "trailing_mix" (both legs' wm_reflex_t.trailing_mix),
   "seeded_delays", "rolling_start", "anchored_stick", "ros2", "lean_at_takeoff" (both legs'
   wm_reflex_t.lean_at_takeoff) (flags: 1 for any value but 0;
   anchored_stick 1 puts the biped's anchored law with its default spring and damper in place
   of Geyer's two-state law, 0 puts his back), "jac_reuse" (ROS2's Jacobian reuse, a count:
   the value rounded, NaN and values outside 1..1000 left for wm_walker_check to refuse as
   0). Geyer's configuration (wm_walker_default) is h 2e-5, load_grf 0, trailing_mix 1,
   seeded_delays 0, rolling_start 0, anchored_stick 0, ros2 0 (jac_reuse 16, unused),
   lean_at_takeoff 0; "ebs_switch" (wm_walker_3r60_switch: 1 the one-joint 3R60, 0 both joints;
   on a walker without the 3R60 it does nothing); the shipped optimised sets name the options
   they were found with. */
#define WM_WALKER_OPTIONS 10
WM_API const char *wm_walker_option_name(int i); /* "?" out of range */
WM_API wm_real wm_walker_option_get(const wm_walker_t *w, int i); /* 0 for NULL or out of range */
/* The body's mass, kg (0 for NULL). */
WM_API wm_real wm_walker_mass(const wm_walker_t *w);
/* A point of leg `leg` (0 right, 1 left)'s segment `seg` (0 thigh, 1 shank, 2 foot) at `local`
   in its frame, from the state y: world position, velocity (*v) and acceleration (*a, from the
   accelerations qdd, which may be NULL); v and a may be NULL. Zeros for a NULL or an index out
   of range. */
WM_API wm_vec2 wm_walker_leg_point(const wm_walker_t *w, const wm_real *y, const wm_real *qdd,
                                   int leg, int seg, wm_vec2 local, wm_vec2 *v, wm_vec2 *a);
/* The initial state y[WM_WALKER_STATES] from the pose: the left leg in stance, its ankle
   still, each CE at the length its tendon is slack (Geyer's l_CE(0) = l_MTU(0) - l_slack),
   activations a_min. WM_EINVAL, the check's status. */
WM_API wm_status wm_walker_init(const wm_walker_t *w, wm_real *y);
/* One run of `duration` s from the model's initial state (y0 NULL) or y0: RK4 at h, the
   contact and knee states updated every step, the controller every control_dt; the gait
   events and the metrics of each stance in *res. Ends early when the walker falls (res->fell)
   or a status stops it (res->status, also returned). WM_EINVAL (NULL w, k or res), the
   check's status, WM_EDOMAIN (a negative or non-finite duration), WM_ERANGE (over 1e9 control
   samples), WM_ENONFINITE (a non-finite y0). k is the caller's scratch (about 80 KB in double). */
WM_API wm_status wm_walker_run(const wm_walker_t *w, const wm_real *y0, wm_real duration,
                               wm_walker_work *k, wm_walker_result *res, wm_walker_observer obs,
                               void *obs_ctx);
/* The same run in pieces: wm_walker_begin starts it in k (from the model's initial state, y0
   NULL, or y0; statuses as wm_walker_run's), wm_walker_advance continues it to t_goal s (the
   control samples before t_goal; nothing when it is already there) and writes the result so
   far to *res, as wm_walker_run would at that duration; begin then advance to T gives
   wm_walker_run's run of T, bitwise, in any number of advances. A copy of k (a struct copy) is
   a checkpoint: advanced, it goes on as k would, so a study branches one run many times (a
   trip scan: the obstacle set after a checkpoint before it is touched gives the run that had it
   from the start). The model of an advance may differ from the begin's in its numbers (gains,
   the obstacle, the CMG's controller) but not in its structure: WM_EDOMAIN for another h,
   control_dt, knee_kind, cmg.on, walkmech.on or ros2, or a non-finite t_goal (the result so far
   in *res); WM_EINVAL for a NULL or a k that wm_walker_begin did not begin; the check's
   status. A run that fell or stopped on a status stays ended: its advances return its result
   and status. */
#define WM_WALKER_BEGUN 0x57414C4BL /* "WALK": the work's mark of a begun run */
WM_API wm_status wm_walker_begin(const wm_walker_t *w, const wm_real *y0, wm_walker_work *k);
WM_API wm_status wm_walker_advance(const wm_walker_t *w, wm_walker_work *k, wm_real t_goal,
                                   wm_walker_result *res, wm_walker_observer obs, void *obs_ctx);
/* Timmers eq 3 of a run (wm_gait_cost with Table I's weights); by_distance != 0 measures the
   share not walked by distance. Finite for every input (1e30 for a NULL). */
WM_API wm_real wm_walker_cost(const wm_walker_t *w, const wm_walker_result *r, wm_real duration,
                              int by_distance);
/* Timmers eq 3 with Table I's fall-prevention weights (epsilon 15 on the run's Delta H,
   r->dh_max): the cost his fall-gain search minimised, of a run of `duration` s (a trip's, to
   its end); as wm_walker_cost otherwise (by time). */
WM_API wm_real wm_walker_fall_cost(const wm_walker_t *w, const wm_walker_result *r, wm_real duration);

#ifndef WM_DECLARATIONS_ONLY
/* =============================================================================================
   Implementation
   =========================================================================================== */
/* n bytes at p set to 0 (a result or scratch struct cleared without <string.h>). */
static inline void wm_bodies_zero_(void *p, size_t n)
{
    unsigned char *b = WM_CAST(unsigned char *, p);
    size_t i;
    for (i = 0; i < n; ++i) b[i] = 0;
}

/* ---- the actuated test platform ---- */
/* Fills *m with the defaults (in place: the struct is large, and this keeps the frames of
   wm_platform_default under 1 KiB even at -O0). */
static void wm_platform_default_into_(wm_platform_t *m)
{
    m->leg = wm_leg_default(); /* Timmers Table A-1's intact thigh and shank */
    m->thigh_ref = wm_fourier_default();
    m->hip_ref = wm_fourier_default();
    m->hip_ref.a0 = WM_R(0.9);
    m->thigh_ref.w = m->hip_ref.w = WM_R(2.0) * WM_PI; /* a 1 s stride when harmonics are added */
    m->thigh_motor = wm_dc_motor_default();
    m->hip_motor = wm_dc_motor_default();
    m->thigh_gear = wm_gear_default();
    m->screw = wm_ballscrew_default();
    m->feed_forward = 1;
    m->condition = WM_PLATFORM_FORCE;
    m->load = NULL;
    m->load_ctx = NULL;
    (void)wm_platform_design_servos(m, WM_R(2.0) * WM_PI * WM_R(300.0),
                                    WM_R(2.0) * WM_PI * WM_R(30.0), WM_R(2.0) * WM_PI * WM_R(5.0),
                                    WM_R(20.0), WM_R(10.0));
}

WM_API wm_platform_t wm_platform_default(void)
{
    wm_platform_t m;
    wm_platform_default_into_(&m);
    return m;
}

WM_API wm_status wm_platform_check(const wm_platform_t *m)
{
    wm_status st;
    if (!m) return WM_EINVAL;
    if ((st = wm_leg_check(&m->leg)) != WM_OK || (st = wm_fourier_check(&m->thigh_ref)) != WM_OK ||
        (st = wm_fourier_check(&m->hip_ref)) != WM_OK ||
        (st = wm_dc_motor_check(&m->thigh_motor)) != WM_OK ||
        (st = wm_gear_check(&m->thigh_gear)) != WM_OK ||
        (st = wm_dc_motor_check(&m->hip_motor)) != WM_OK ||
        (st = wm_ballscrew_check(&m->screw)) != WM_OK ||
        (st = wm_servo_check(&m->thigh_servo)) != WM_OK ||
        (st = wm_servo_check(&m->hip_servo)) != WM_OK)
        return st;
    if (WM_CAST(unsigned, m->condition) > WM_CAST(unsigned, WM_PLATFORM_MIXED)) return WM_EDOMAIN;
    return m->leg.n == 2 ? WM_OK : WM_EDOMAIN;
}

/* The rotor's and screw's inertia reflected onto the carriage, kg. */
static inline wm_real wm_platform_reflected_mass_(const wm_platform_t *m)
{
    const wm_real r = wm_ballscrew_ratio(&m->screw);
    return (m->hip_motor.rotor_inertia + m->screw.screw_inertia) * r * r;
}

static inline wm_real wm_platform_reflected_inertia_(const wm_platform_t *m)
{
    return m->thigh_motor.rotor_inertia * m->thigh_gear.ratio * m->thigh_gear.ratio;
}

WM_API wm_status wm_platform_design_servos(wm_platform_t *m, wm_real bw_current,
                                           wm_real bw_velocity, wm_real bw_position,
                                           wm_real i_max_thigh, wm_real i_max_hip)
{
    const wm_segment_t *a, *b;
    wm_real j_thigh, m_hip, l, dz;
    wm_status st;
    if (!m) return WM_EINVAL;
    if ((st = wm_leg_check(&m->leg)) != WM_OK) return st;
    if (m->leg.n != 2) return WM_EDOMAIN;
    if ((st = wm_gear_check(&m->thigh_gear)) != WM_OK || (st = wm_ballscrew_check(&m->screw)) != WM_OK)
        return st;
    a = &m->leg.seg[0];
    b = &m->leg.seg[1];
    /* the straight leg about the hip (parallel axes), then the reflected rotor */
    l = a->distal.z + b->com.z;
    dz = a->distal.x + b->com.x;
    j_thigh = a->inertia + a->mass * (a->com.x * a->com.x + a->com.z * a->com.z) + b->inertia +
              b->mass * (l * l + dz * dz) + wm_platform_reflected_inertia_(m);
    m_hip = m->screw.carriage_mass + a->mass + b->mass + wm_platform_reflected_mass_(m);
    if ((st = wm_servo_design(&m->thigh_motor, m->thigh_gear.ratio,
                              m->thigh_motor.kt * m->thigh_gear.ratio * m->thigh_gear.eff_forward,
                              j_thigh, bw_current, bw_velocity, bw_position, i_max_thigh,
                              &m->thigh_servo)) != WM_OK)
        return st;
    return wm_servo_design(&m->hip_motor, wm_ballscrew_ratio(&m->screw),
                           m->hip_motor.kt * wm_ballscrew_ratio(&m->screw) * m->screw.eff_forward,
                           m_hip, bw_current, bw_velocity, bw_position, i_max_hip, &m->hip_servo);
}

/* The motor current that gives the transmission's input torque tau_in at motor speed omega:
   (tau_in + friction) / kt. */
static inline wm_real wm_platform_current_for_(const wm_dc_motor_t *mo, wm_real tau_in,
                                               wm_real omega)
{
    return (tau_in - wm_dc_motor_eval(mo, WM_R(0.0), WM_R(0.0), omega).torque) / mo->kt;
}

/* The platform's mechanism at one instant: the multibody (the carriage floating on z, its x
   and angle held) with the rotors reflected, its kinematics and the applied forces so far. */
typedef struct wm_platform_frame_ {
    wm_mb_body_t body[2];
    wm_mb_t mb;
    wm_mb_frame kin[WM_MB_FRAMES(2)];
    wm_real q[5], qd[5], Q[5];          /* (x, z, base angle, thigh, shank) */
    wm_real thigh_rate_ref, thigh_acc_ref, hip_rate_ref, hip_acc_ref;
    wm_real omega_thigh, omega_hip;     /* the motors' speeds, rad/s */
    wm_real m_refl;                     /* the reflected mass on the carriage, kg */
} wm_platform_frame_;

static const int wm_platform_held_[5] = {1, 0, 1, 0, 0};    /* FORCE: the motors drive */
static const int wm_platform_on_ref_[5] = {1, 1, 1, 1, 0};  /* the thigh and hip on references */

static wm_status wm_platform_frame_make_(const wm_platform_t *m, wm_real t, const wm_real *y,
                                         int driven, wm_platform_frame_ *f, wm_platform_out *o)
{
    int k;
    o->thigh_ref = wm_fourier_eval(&m->thigh_ref, t, &f->thigh_rate_ref, &f->thigh_acc_ref);
    o->hip_z_ref = wm_fourier_eval(&m->hip_ref, t, &f->hip_rate_ref, &f->hip_acc_ref);
    f->q[0] = f->q[2] = f->qd[0] = f->qd[2] = WM_R(0.0);
    f->q[1] = driven ? y[WM_PLATFORM_HIP_Z] : o->hip_z_ref;
    f->qd[1] = driven ? y[WM_PLATFORM_HIP_Z_RATE] : f->hip_rate_ref;
    f->q[3] = driven ? y[WM_PLATFORM_THIGH] : o->thigh_ref;
    f->qd[3] = driven ? y[WM_PLATFORM_THIGH_RATE] : f->thigh_rate_ref;
    f->q[4] = y[WM_PLATFORM_SHANK];
    f->qd[4] = y[WM_PLATFORM_SHANK_RATE];
    wm_leg_chain_(&m->leg, WM_MB_FLOATING, f->body, 2, &f->mb);
    f->body[0].inertia += wm_platform_reflected_inertia_(m);
    f->m_refl = wm_platform_reflected_mass_(m);
    f->mb.base_mass = m->screw.carriage_mass + f->m_refl;
    o->hip_z = f->q[1];
    o->hip_z_rate = f->qd[1];
    o->thigh = f->q[3];
    o->thigh_rate = f->qd[3];
    o->kappa = f->q[3] - f->q[4];
    o->kappa_rate = f->qd[3] - f->qd[4];
    f->omega_thigh = m->thigh_gear.ratio * f->qd[3];
    f->omega_hip = wm_ballscrew_ratio(&m->screw) * f->qd[1];
    for (k = 0; k < 5; ++k) f->Q[k] = WM_R(0.0);
    f->Q[1] += f->m_refl * f->mb.gravity; /* the reflected inertia has no weight */
    return wm_mb_kinematics(&f->mb, NULL, f->q, f->qd, f->kin);
}

/* The stance load: up under the foot, its action down on the carriage (Haider sec 5(a)). */
static wm_status wm_platform_load_(const wm_platform_t *m, wm_real t, wm_platform_frame_ *f,
                                   wm_platform_out *o)
{
    wm_real lever = WM_R(0.0);
    const wm_mb_frame *sh = &f->kin[2];
    wm_vec2 foot, local, v, d;
    o->load_force = o->p_load = WM_R(0.0);
    o->load_point = sh->o;
    if (!m->load || m->condition == WM_PLATFORM_DISPLACEMENT) return WM_OK;
    foot = wm_mb_point(f->kin, 2, m->leg.seg[1].distal, NULL);
    m->load(m->load_ctx, t, &o->load_force, &lever);
    if (!wm_isfinite(o->load_force) || !wm_isfinite(lever)) return WM_ERANGE;
    o->load_point = wm_vec2_make(sh->o.x + lever, foot.z);
    d = wm_vec2_make(o->load_point.x - sh->o.x, o->load_point.z - sh->o.z);
    local = wm_vec2_make(sh->c * d.x + sh->s * d.z, -sh->s * d.x + sh->c * d.z); /* shank frame */
    (void)wm_mb_point(f->kin, 2, local, &v);
    wm_mb_add_point_force(&f->mb, f->kin, 2, local, wm_vec2_make(WM_R(0.0), o->load_force), f->Q);
    f->Q[1] -= o->load_force;
    o->p_load = o->load_force * (v.z - f->qd[1]);
    return WM_OK;
}

/* The feed-forward currents: what the drives must give for the references' accelerations
   (Haider eq 15), the knee's torque taken at a rest torque of 0 (exact but for a sticking
   All-Terrain knee, whose stiction torque the loops then correct). */
static wm_status wm_platform_feed_forward_(const wm_platform_sim *s, wm_platform_frame_ *f,
                                           wm_platform_out *o)
{
    const wm_platform_t *m = s->model;
    wm_real Q[5], qdd[5], Q_out[5], tau_in, tau_screw;
    const wm_real tau_k0 = wm_knee_torque(s->knee, &s->knee_state, o->kappa, o->kappa_rate,
                                          WM_R(0.0)).f;
    wm_status st;
    int k;
    for (k = 0; k < 5; ++k) {
        Q[k] = f->Q[k];
        qdd[k] = WM_R(0.0);
    }
    wm_mb_add_joint_torque(&f->mb, 1, -tau_k0, Q); /* flexion turns the shank clockwise */
    qdd[1] = f->hip_acc_ref;
    qdd[3] = f->thigh_acc_ref;
    if ((st = wm_leg_mb_fd_(&f->mb, NULL, f->kin, Q, wm_platform_on_ref_, qdd, Q_out)) != WM_OK)
        return st;
    /* Q_out is the whole generalised force of the motion: the drives give its excess */
    tau_in = wm_gear_input_torque(&m->thigh_gear, Q_out[3] - Q[3], f->qd[3]).f;
    tau_screw = wm_ballscrew_torque(&m->screw, Q_out[1] - Q[1], f->qd[1]).f;
    o->i_thigh_ff = wm_platform_current_for_(&m->thigh_motor, tau_in, f->omega_thigh);
    o->i_hip_ff = wm_platform_current_for_(&m->hip_motor, tau_screw, f->omega_hip);
    return WM_OK;
}

/* FORCE: the servos, the motors and the transmissions drive the mechanism. */
static void wm_platform_drives_(const wm_platform_t *m, const wm_real *y, wm_platform_frame_ *f,
                                wm_platform_out *o, wm_real *dy)
{
    wm_servo_in in;
    wm_servo_state ss;
    wm_servo_out so[2];
    wm_dc_motor_out mo[2];
    in.q_ref = o->thigh_ref;
    in.qd_ref = f->thigh_rate_ref;
    in.i_ff = m->feed_forward ? o->i_thigh_ff : WM_R(0.0);
    in.q = f->q[3];
    in.qd = f->qd[3];
    in.i = o->i_thigh = y[WM_PLATFORM_I_THIGH];
    ss.velocity.integral = y[WM_PLATFORM_THIGH_VEL_INT];
    ss.current.integral = y[WM_PLATFORM_THIGH_CUR_INT];
    so[0] = wm_servo_eval(&m->thigh_servo, &ss, &in);
    in.q_ref = o->hip_z_ref;
    in.qd_ref = f->hip_rate_ref;
    in.i_ff = m->feed_forward ? o->i_hip_ff : WM_R(0.0);
    in.q = f->q[1];
    in.qd = f->qd[1];
    in.i = o->i_hip = y[WM_PLATFORM_I_HIP];
    ss.velocity.integral = y[WM_PLATFORM_HIP_VEL_INT];
    ss.current.integral = y[WM_PLATFORM_HIP_CUR_INT];
    so[1] = wm_servo_eval(&m->hip_servo, &ss, &in);
    mo[0] = wm_dc_motor_eval(&m->thigh_motor, so[0].voltage, o->i_thigh, f->omega_thigh);
    mo[1] = wm_dc_motor_eval(&m->hip_motor, so[1].voltage, o->i_hip, f->omega_hip);
    o->tau_thigh = wm_gear_output_torque(&m->thigh_gear, mo[0].torque, f->qd[3]).f;
    o->f_screw = wm_ballscrew_force(&m->screw, mo[1].torque, f->qd[1]).f;
    o->v_thigh = mo[0].voltage;
    o->v_hip = mo[1].voltage;
    o->p_thigh = mo[0].p_electric;
    o->p_hip = mo[1].p_electric;
    /* the motors' copper and friction, the transmissions' loss (shaft power in minus out) */
    o->p_loss = mo[0].p_copper + mo[0].p_friction + mo[0].p_shaft - o->tau_thigh * f->qd[3] +
                mo[1].p_copper + mo[1].p_friction + mo[1].p_shaft - o->f_screw * f->qd[1];
    o->e_magnetic = WM_R(0.5) * (m->thigh_motor.inductance * o->i_thigh * o->i_thigh +
                                 m->hip_motor.inductance * o->i_hip * o->i_hip);
    if (dy) {
        dy[WM_PLATFORM_I_THIGH] = mo[0].di_dt;
        dy[WM_PLATFORM_I_HIP] = mo[1].di_dt;
        dy[WM_PLATFORM_THIGH_VEL_INT] = so[0].d_velocity_integral;
        dy[WM_PLATFORM_THIGH_CUR_INT] = so[0].d_current_integral;
        dy[WM_PLATFORM_HIP_VEL_INT] = so[1].d_velocity_integral;
        dy[WM_PLATFORM_HIP_CUR_INT] = so[1].d_current_integral;
    }
    wm_mb_add_joint_torque(&f->mb, 0, o->tau_thigh, f->Q);
    f->Q[1] += o->f_screw;
}

/* The mechanism without the knee's torque, then with a unit flexion torque: accelerations and
   holding forces are affine in it, which gives the rest torque a sticking knee holds; then the
   knee's torque and the accelerations (qdd) and holding forces (hold) with it. */
static wm_status wm_platform_knee_(const wm_platform_sim *s, wm_platform_frame_ *f,
                                   const int *presc, wm_real *qdd, wm_real *hold,
                                   wm_platform_out *o)
{
    wm_real qdd_unit[5], hold_unit[5], a0, a1;
    wm_status st;
    int k;
    qdd[1] = f->hip_acc_ref; /* used where prescribed */
    qdd[3] = f->thigh_acc_ref;
    qdd[0] = qdd[2] = qdd[4] = WM_R(0.0);
    if ((st = wm_leg_mb_fd_(&f->mb, NULL, f->kin, f->Q, presc, qdd, hold)) != WM_OK) return st;
    for (k = 0; k < 5; ++k) {
        qdd_unit[k] = qdd[k];
        hold[k] -= f->Q[k]; /* the holding forces: the excess over the applied ones */
    }
    wm_mb_add_joint_torque(&f->mb, 1, WM_R(-1.0), f->Q);
    /* the same mass matrix and a finite force: it cannot fail where the first solve did not
       (an overflow shows in the outputs, which wm_platform_eval refuses) */
    (void)wm_leg_mb_fd_(&f->mb, NULL, f->kin, f->Q, presc, qdd_unit, hold_unit);
    for (k = 0; k < 5; ++k) {
        qdd_unit[k] -= qdd[k];
        hold_unit[k] -= f->Q[k] + hold[k];
    }
    a0 = qdd[3] - qdd[4];           /* flexion acceleration without the knee */
    a1 = qdd_unit[3] - qdd_unit[4]; /* ... per N m of knee torque, > 0 */
    if (!(a1 > WM_R(0.0))) return WM_ESINGULAR;
    o->tau_knee = wm_knee_torque_affine(s->knee, &s->knee_state, o->kappa, o->kappa_rate, a0, a1, &o->tau_rest);
    for (k = 0; k < 5; ++k) {
        qdd[k] += presc[k] ? WM_R(0.0) : o->tau_knee * qdd_unit[k];
        hold[k] += o->tau_knee * hold_unit[k];
    }
    o->p_knee = -o->tau_knee * o->kappa_rate; /* absorbed: the knee resists the flexion rate */
    return WM_OK;
}

/* DISPLACEMENT and MIXED: the drives give what the references ask; currents and voltages
   solved (v = R i + ke omega: L di/dt omitted, see the declaration). */
static void wm_platform_solved_drives_(const wm_platform_t *m, const wm_platform_frame_ *f,
                                       const wm_real *hold, wm_platform_out *o)
{
    const wm_dc_motor_t *mt = &m->thigh_motor, *mh = &m->hip_motor;
    o->tau_thigh = hold[3];
    o->f_screw = hold[1];
    o->i_thigh = wm_platform_current_for_(
        mt, wm_gear_input_torque(&m->thigh_gear, o->tau_thigh, f->qd[3]).f, f->omega_thigh);
    o->i_hip = wm_platform_current_for_(
        mh, wm_ballscrew_torque(&m->screw, o->f_screw, f->qd[1]).f, f->omega_hip);
    o->v_thigh = mt->resistance * o->i_thigh + mt->ke * f->omega_thigh;
    o->v_hip = mh->resistance * o->i_hip + mh->ke * f->omega_hip;
    o->p_thigh = o->v_thigh * o->i_thigh;
    o->p_hip = o->v_hip * o->i_hip;
    /* all the electrical power that does not reach the mechanism is lost: copper, friction,
       the transmissions (and (ke - kt) i omega where the two constants differ) */
    o->p_loss = o->p_thigh - o->tau_thigh * f->qd[3] + o->p_hip - o->f_screw * f->qd[1];
    o->e_magnetic = WM_R(0.0);
}

WM_API wm_status wm_platform_eval(const wm_platform_sim *s, wm_real t, const wm_real *y,
                                  wm_real *dy, wm_platform_out *out)
{
    const wm_platform_t *m;
    wm_platform_frame_ f;
    wm_real qdd[5], hold[5];
    wm_platform_out o;
    wm_status st;
    int driven, k;
    if (!s || !s->model || !s->knee || !y) return WM_EINVAL;
    m = s->model;
    if (m->leg.n != 2) return WM_EDOMAIN;
    if (!wm_isfinite(t)) return WM_ENONFINITE;
    for (k = 0; k < WM_PLATFORM_STATES; ++k)
        if (!wm_isfinite(y[k])) return WM_ENONFINITE;
    driven = m->condition == WM_PLATFORM_FORCE;
    if ((st = wm_platform_frame_make_(m, t, y, driven, &f, &o)) != WM_OK ||
        (st = wm_platform_load_(m, t, &f, &o)) != WM_OK ||
        (st = wm_platform_feed_forward_(s, &f, &o)) != WM_OK)
        return st;
    if (driven) wm_platform_drives_(m, y, &f, &o, dy);
    if ((st = wm_platform_knee_(s, &f, driven ? wm_platform_held_ : wm_platform_on_ref_, qdd, hold,
                                &o)) != WM_OK)
        return st;
    if (!driven) {
        wm_platform_solved_drives_(m, &f, hold, &o);
        if (dy)
            for (k = WM_PLATFORM_I_THIGH; k <= WM_PLATFORM_HIP_CUR_INT; ++k) dy[k] = WM_R(0.0);
    }
    o.e_mechanical = wm_mb_energy(&f.mb, f.kin) - f.m_refl * f.mb.gravity * f.q[1];
    /* finite input whose outputs overflow (one test: an Inf or NaN makes the sum non-finite) */
    if (!wm_isfinite(o.tau_knee + qdd[1] + qdd[3] + qdd[4] + o.p_loss + o.e_mechanical + o.v_thigh +
                     o.v_hip))
        return WM_ERANGE;
    if (out) *out = o;
    if (dy) {
        dy[WM_PLATFORM_HIP_Z] = f.qd[1];
        dy[WM_PLATFORM_THIGH] = f.qd[3];
        dy[WM_PLATFORM_SHANK] = f.qd[4];
        dy[WM_PLATFORM_HIP_Z_RATE] = qdd[1];
        dy[WM_PLATFORM_THIGH_RATE] = qdd[3];
        dy[WM_PLATFORM_SHANK_RATE] = qdd[4];
        dy[WM_PLATFORM_E_ELECTRIC] = o.p_thigh + o.p_hip;
        dy[WM_PLATFORM_E_LOSS] = o.p_loss;
        dy[WM_PLATFORM_E_LOAD] = o.p_load;
        dy[WM_PLATFORM_E_KNEE] = o.p_knee;
    }
    return WM_OK;
}

WM_API wm_status wm_platform_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    return wm_platform_eval(WM_CAST(const wm_platform_sim *, ctx), t, y, dy, NULL);
}

WM_API wm_status wm_platform_init(const wm_platform_sim *s, wm_real t, wm_real *y)
{
    wm_platform_out o;
    wm_real thd, hzd;
    wm_status st;
    int k;
    if (!s || !s->model || !y) return WM_EINVAL;
    if (!wm_isfinite(t)) return WM_ENONFINITE;
    for (k = 0; k < WM_PLATFORM_STATES; ++k) y[k] = WM_R(0.0);
    y[WM_PLATFORM_THIGH] = y[WM_PLATFORM_SHANK] = wm_fourier_eval(&s->model->thigh_ref, t, &thd, NULL);
    y[WM_PLATFORM_THIGH_RATE] = y[WM_PLATFORM_SHANK_RATE] = thd;
    y[WM_PLATFORM_HIP_Z] = wm_fourier_eval(&s->model->hip_ref, t, &hzd, NULL);
    y[WM_PLATFORM_HIP_Z_RATE] = hzd;
    if ((st = wm_platform_eval(s, t, y, NULL, &o)) != WM_OK) return st;
    y[WM_PLATFORM_I_THIGH] = o.i_thigh_ff;
    y[WM_PLATFORM_I_HIP] = o.i_hip_ff;
    return WM_OK;
}

WM_API void wm_platform_update(wm_platform_sim *s, wm_real t, const wm_real *y)
{
    wm_platform_out o;
    if (!s || wm_platform_eval(s, t, y, NULL, &o) != WM_OK) return;
    wm_knee_update(s->knee, &s->knee_state, o.kappa, o.kappa_rate, o.tau_rest);
}

/* changes sign where the knee enters or leaves its stops' range (ctx: the wm_platform_sim) */
static wm_real wm_platform_stop_guard_(wm_real t, const wm_real *y, void *ctx)
{
    const wm_platform_sim *s = WM_CAST(const wm_platform_sim *, ctx);
    const wm_real thigh = s->model->condition == WM_PLATFORM_FORCE
                              ? y[WM_PLATFORM_THIGH]
                              : wm_fourier_eval(&s->model->thigh_ref, t, NULL, NULL);
    return wm_knee_stop_guard_(&s->knee->stop, thigh - y[WM_PLATFORM_SHANK]);
}

WM_API wm_status wm_platform_advance(wm_platform_sim *s, wm_real *t, wm_real t_goal, wm_real h,
                                     wm_real *y, wm_real *work)
{
    wm_rk4 r;
    if (!s || !s->model || !s->knee || !t || !y || !work) return WM_EINVAL;
    if (!wm_isfinite(*t) || !wm_isfinite(t_goal)) return WM_ENONFINITE;
    if (!wm_isfinite(h) || !(h > WM_R(0.0))) return WM_EDOMAIN;
    r = wm_rk4_make(WM_PLATFORM_STATES, wm_platform_rhs, s, work);
    return wm_advance_restarting_(&r, t, t_goal, h, y, wm_platform_stop_guard_);
}

/* ---- the seven-segment biped ---- */
/* wm_biped_default's model, in place (wm_biped_toronto builds on it without a second copy:
   the struct is near 1 KB in double, the stack budget of a function at -O0). */
static void wm_biped_default_into_(wm_biped_t *p)
{
    int i;
    (void)wm_segment_seed004(WM_SEED004_HAT, &p->hat);
    for (i = 0; i < 2; ++i) {
        (void)wm_segment_seed004(WM_SEED004_THIGH_INTACT, &p->thigh[i]);
        (void)wm_segment_seed004(WM_SEED004_SHANK_INTACT, &p->shank[i]);
        (void)wm_segment_seed004(WM_SEED004_FOOT_INTACT, &p->foot[i]);
    }
    p->n_contacts = WM_BIPED_CONTACTS;
    for (i = 0; i < WM_BIPED_CONTACTS; ++i) /* heel (-0.04 m) to ball (0.16 m) on the sole */
        p->contact[i] = wm_vec2_make(WM_R(-0.04) + WM_R(0.05) * WM_CAST(wm_real, i), WM_R(0.0));
    p->ground = wm_hunt_crossley_default();
    p->mu = WM_R(0.8);
    p->k_tangent = WM_BIPED_K_TANGENT;
    p->c_tangent = WM_BIPED_C_TANGENT;
    p->v_eps = WM_R(0.01);
    p->friction = WM_BIPED_FRICTION_ANCHOR;
    p->mu_stick = WM_R(0.9);  /* Geyer's nms_model_MechInit */
    p->v_stick = WM_R(0.01);
    p->v_relax = WM_R(0.03);
    for (i = 0; i < WM_BIPED_GENERATORS - 1; ++i) {
        p->limit[i] = wm_limit_preset_get(WM_LIMIT_SEED004_ANKLE);
        p->limit[i].has_lo = p->limit[i].has_hi = 0;
    }
    p->stance_joint = 0;
    p->chassis.mass = WM_R(0.1238) + WM_R(0.0495) + WM_R(0.0583);    /* Table B-2 */
    p->chassis.inertia = WM_R(1.18e-4) + WM_R(4.13e-6) + WM_R(3.59e-5); /* Table B-2 */
    p->chassis.com = p->chassis.distal = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    p->stance_stop.has_lo = p->stance_stop.has_hi = 1;
    p->stance_stop.lo = WM_R(0.0);
    p->stance_stop.hi = WM_R(15.0) * WM_DEG;
    p->stance_stop.k = WM_R(5000.0);
    p->stance_stop.c = WM_R(2.0);
    p->gravity = WM_R(9.81);
    p->terrain = NULL;
    p->terrain_n = 0;
    p->terrain_flat = WM_R(0.0);
    p->terrain_tile = WM_R(1.0);
}

WM_API wm_biped_t wm_biped_default(void)
{
    wm_biped_t m;
    wm_biped_default_into_(&m);
    return m;
}

/* The knee's axis relative to the thigh's distal point in the chassis's frame: the chassis's
   distal point on the right leg of a model with the stance joint, else none. */
static inline wm_vec2 wm_biped_knee_offset_(const wm_biped_t *m, int leg)
{
    return leg == 0 && m->stance_joint == 1 ? m->chassis.distal : wm_vec2_make(WM_R(0.0), WM_R(0.0));
}

/* A segment of length len and mass m hanging from its proximal joint (up < 0: the HAT, which
   stands on the hips), with Dempster's centre of mass (com_ratio of the length from the
   proximal joint) and radius of gyration about it (rg_ratio of the length) (Winter 2009
   Table 4.1). */
static void wm_biped_dempster_(wm_segment_t *s, wm_real len, wm_real m, wm_real com_ratio, wm_real rg_ratio,
                               int up)
{
    const wm_real sign = up ? WM_R(1.0) : WM_R(-1.0), rg = rg_ratio * len;
    s->mass = m;
    s->inertia = m * rg * rg; /* I = m (rg L)^2 */
    s->com = wm_vec2_make(WM_R(0.0), sign * com_ratio * len);
    s->distal = wm_vec2_make(WM_R(0.0), sign * len);
}

WM_API wm_biped_t wm_biped_toronto(void)
{
    /* Toronto MHSc Table 6-1 (printed); [0] right (prosthetic), [1] left (intact) */
    static const wm_real shank_len[2] = {WM_R(0.407), WM_R(0.42)}, shank_m[2] = {WM_R(0.7646), WM_R(4.07)};
    static const wm_real foot_m[2] = {WM_R(0.98), WM_R(1.27)};
    const wm_real foot_len = WM_R(0.25), ankle_h = WM_R(0.094), heel = WM_R(0.05); /* heel: ours */
    /* Dempster's foot (Winter 2009 Table 4.1): ankle to the second metatarsal head, the centre
       of mass half way, radius of gyration 0.475 of that; the head taken at 0.8 of the foot's
       length from the heel (our assumption) */
    const wm_vec2 mt2 = wm_vec2_make(WM_R(0.8) * foot_len - heel, -ankle_h);
    const wm_real foot_rg = WM_R(0.475) * wm_vec2_norm(mt2);
    wm_biped_t m;
    int leg, i;
    wm_biped_default_into_(&m);
    wm_biped_dempster_(&m.hat, WM_R(0.59), WM_R(59.38), WM_R(0.626), WM_R(0.496), 1); /* HAT: GTR to SJC */
    for (leg = 0; leg < 2; ++leg) {
        wm_biped_dempster_(&m.thigh[leg], WM_R(0.44), WM_R(8.75), WM_R(0.433), WM_R(0.323), 0);
        wm_biped_dempster_(&m.shank[leg], shank_len[leg], shank_m[leg], WM_R(0.433), WM_R(0.302), 0);
        m.foot[leg].mass = foot_m[leg];
        m.foot[leg].inertia = foot_m[leg] * foot_rg * foot_rg;
        m.foot[leg].com = wm_vec2_scale(mt2, WM_R(0.5));
        m.foot[leg].distal = wm_vec2_make(foot_len - heel, -ankle_h); /* the toe */
    }
    /* the normal law damped as Geyer & Herr 2010's ground (F = k d^n (1 + d'/0.03 m/s): his
       relaxation speed, our choice; the thesis prints no contact law's numbers): with the
       library's default damping (restitution 0.5) the standing leg rings at about 14 Hz */
    m.ground.lambda = m.ground.k / WM_R(0.03);
    for (i = 0; i < WM_BIPED_CONTACTS; ++i) /* heel to toe on the sole, evenly */
        m.contact[i] = wm_vec2_make(-heel + foot_len * WM_CAST(wm_real, i) / WM_CAST(wm_real, WM_BIPED_CONTACTS - 1),
                                     -ankle_h);
    return m;
}

WM_API wm_status wm_biped_check(const wm_biped_t *m)
{
    wm_status st;
    int i;
    if (!m) return WM_EINVAL;
    for (i = 0; i < 7; ++i) { /* the seven segments, as a leg of one checks them */
        const wm_segment_t *seg[7] = {&m->hat,      &m->thigh[0], &m->thigh[1], &m->shank[0],
                                      &m->shank[1], &m->foot[0],  &m->foot[1]};
        wm_leg_t one = wm_leg_default();
        one.n = 1;
        one.seg[0] = *seg[i];
        one.gravity = m->gravity;
        if ((st = wm_leg_check(&one)) != WM_OK) return st;
    }
    if ((st = wm_hunt_crossley_check(&m->ground)) != WM_OK) return st;
    for (i = 0; i < WM_BIPED_GENERATORS - 1; ++i)
        if ((st = wm_limit_check(&m->limit[i])) != WM_OK) return st;
    /* the stance joint's parts, checked whether it is on or not */
    if ((st = wm_limit_check(&m->stance_stop)) != WM_OK) return st;
    if (!wm_isfinite(m->chassis.mass) || !wm_isfinite(m->chassis.inertia) || !wm_isfinite(m->chassis.com.x) ||
        !wm_isfinite(m->chassis.com.z) || !wm_isfinite(m->chassis.distal.x) || !wm_isfinite(m->chassis.distal.z))
        return WM_ENONFINITE;
    if (m->stance_joint != 0 && m->stance_joint != 1) return WM_EDOMAIN;
    if (m->stance_joint && (m->chassis.mass < WM_R(0.0) || !(m->chassis.inertia > WM_R(0.0))))
        return WM_EDOMAIN; /* its inertia is the chassis's own row of the mass matrix */
    for (i = 0; i < WM_BIPED_CONTACTS; ++i)
        if (!wm_isfinite(m->contact[i].x) || !wm_isfinite(m->contact[i].z)) return WM_ENONFINITE;
    if (!wm_isfinite(m->mu) || !wm_isfinite(m->k_tangent) || !wm_isfinite(m->c_tangent) ||
        !wm_isfinite(m->v_eps) || !wm_isfinite(m->mu_stick) || !wm_isfinite(m->v_stick) ||
        !wm_isfinite(m->v_relax))
        return WM_ENONFINITE;
    if (WM_CAST(unsigned, m->friction) > WM_CAST(unsigned, WM_BIPED_FRICTION_GEYER) || m->mu_stick < WM_R(0.0) ||
        !(m->v_stick > WM_R(0.0)) || !(m->v_relax > WM_R(0.0)))
        return WM_EDOMAIN;
    if (m->n_contacts < 1 || m->n_contacts > WM_BIPED_CONTACTS || m->mu < WM_R(0.0) ||
        !(m->k_tangent > WM_R(0.0)) || m->c_tangent < WM_R(0.0) || !(m->v_eps >= WM_WIDTH_MIN))
        return WM_EDOMAIN;
    if (!wm_isfinite(m->terrain_flat) || !wm_isfinite(m->terrain_tile)) return WM_ENONFINITE;
    if (m->terrain) { /* its domain only where it is used */
        if (m->terrain_n < 1 || !(m->terrain_tile > WM_R(0.0))) return WM_EDOMAIN;
        for (i = 0; i < m->terrain_n; ++i)
            if (!wm_isfinite(m->terrain[i])) return WM_ENONFINITE;
    }
    return WM_OK;
}

WM_API wm_status wm_biped_tracking_default(wm_biped_tracking *t)
{
    int i;
    if (!t) return WM_EINVAL;
    for (i = 0; i < WM_BIPED_GENERATORS; ++i) {
        t->ref[i] = wm_fourier_default();
        t->ref[i].w = WM_R(2.0) * WM_PI;
        t->pd[i].kp = t->pd[i].kd = t->pd[i].tau_max = WM_R(0.0);
    }
    return WM_OK;
}

WM_API wm_status wm_biped_tracking_check(const wm_biped_tracking *t)
{
    wm_status st;
    int i;
    if (!t) return WM_EINVAL;
    for (i = 0; i < WM_BIPED_GENERATORS; ++i)
        if ((st = wm_fourier_check(&t->ref[i])) != WM_OK || (st = wm_pd_check(&t->pd[i])) != WM_OK)
            return st;
    return WM_OK;
}

WM_API wm_biped_contact_state wm_biped_contact_init(void)
{
    wm_biped_contact_state c;
    int f, k;
    for (f = 0; f < 2; ++f)
        for (k = 0; k < WM_BIPED_CONTACTS; ++k) {
            c.anchor[f][k] = WM_R(0.0);
            c.anchored[f][k] = 0;
        }
    return c;
}

WM_API wm_biped_hip_path wm_biped_hip_path_default(void)
{
    wm_biped_hip_path p;
    p.x0 = p.vx = WM_R(0.0);
    p.x = wm_fourier_default();
    p.z = wm_fourier_default();
    p.x.w = p.z.w = WM_R(2.0) * WM_PI;
    p.z.a0 = WM_R(0.9);
    return p;
}

WM_API wm_status wm_biped_hip_path_check(const wm_biped_hip_path *p)
{
    wm_status st;
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->x0) || !wm_isfinite(p->vx)) return WM_ENONFINITE;
    if ((st = wm_fourier_check(&p->x)) != WM_OK) return st;
    return wm_fourier_check(&p->z);
}

WM_API wm_vec2 wm_biped_hip_path_eval(const wm_biped_hip_path *p, wm_real t, wm_vec2 *v, wm_vec2 *a)
{
    wm_real dx, ddx, dz, ddz;
    const wm_real x = wm_fourier_eval(&p->x, t, &dx, &ddx), z = wm_fourier_eval(&p->z, t, &dz, &ddz);
    if (v) *v = wm_vec2_make(p->vx + dx, dz); /* Toronto MHSc sec 7.1: the hips on their fit */
    if (a) *a = wm_vec2_make(ddx, ddz);
    return wm_vec2_make(p->x0 + p->vx * t + x, z);
}

WM_API wm_status wm_biped_stand(const wm_biped_t *m, wm_real x, wm_real *y)
{
    wm_status st;
    int k;
    if (!m || !y) return WM_EINVAL;
    if ((st = wm_biped_check(m)) != WM_OK) return st;
    if (!wm_isfinite(x)) return WM_ENONFINITE;
    for (k = 0; k < WM_BIPED_STATES; ++k) y[k] = WM_R(0.0);
    y[0] = x;
    /* the longer leg's hip-to-sole drop with every angle 0: its lowest contact point on z = 0 */
    for (k = 0; k < 2 * m->n_contacts; ++k) {
        const int leg = k / m->n_contacts;
        const wm_real drop = -(m->thigh[leg].distal.z + wm_biped_knee_offset_(m, leg).z + m->shank[leg].distal.z +
                               m->contact[k % m->n_contacts].z);
        if (k == 0 || drop > y[1]) y[1] = drop;
    }
    return WM_OK;
}

WM_API wm_status wm_biped_pose(const wm_biped_t *m, const wm_real *coord, const wm_real *rate,
                               int stance, wm_real x, wm_real lift, wm_real *y)
{
    wm_status st;
    wm_real low = WM_R(0.0);
    wm_vec2 ankle_v[2];
    int leg, k;
    if (!m || !coord || !rate || !y) return WM_EINVAL;
    if ((st = wm_biped_check(m)) != WM_OK) return st;
    if (stance != 0 && stance != 1) return WM_EDOMAIN;
    for (k = 0; k < WM_BIPED_GENERATORS; ++k)
        if (!wm_isfinite(coord[k]) || !wm_isfinite(rate[k])) return WM_ENONFINITE;
    if (!wm_isfinite(x) || !wm_isfinite(lift)) return WM_ENONFINITE;
    for (k = 0; k < WM_BIPED_STATES; ++k) y[k] = WM_R(0.0);
    y[2] = coord[WM_BIPED_HAT];
    y[WM_BIPED_DOF + 2] = rate[WM_BIPED_HAT];
    for (leg = 0; leg < 2; ++leg) {
        const int th = 3 + 3 * leg, g = 3 * leg;
        /* hip to knee axis (sigma 0: the chassis turns with the thigh) */
        const wm_vec2 upper = wm_vec2_add(m->thigh[leg].distal, wm_biped_knee_offset_(m, leg));
        wm_vec2 ankle, v;
        y[th] = coord[g] + y[2]; /* hip flexion is thigh - HAT */
        y[th + 1] = y[th] - coord[g + 1];
        y[th + 2] = y[th + 1] + coord[g + 2];
        y[WM_BIPED_DOF + th] = rate[g] + rate[WM_BIPED_HAT];
        y[WM_BIPED_DOF + th + 1] = y[WM_BIPED_DOF + th] - rate[g + 1];
        y[WM_BIPED_DOF + th + 2] = y[WM_BIPED_DOF + th + 1] + rate[g + 2];
        /* the ankle relative to the hips, and its velocity with the hips still */
        ankle = wm_vec2_add(wm_vec2_rotate(upper, y[th]), wm_vec2_rotate(m->shank[leg].distal, y[th + 1]));
        v = wm_vec2_add(wm_vec2_scale(wm_vec2_rotate(wm_vec2_make(-upper.z, upper.x), y[th]),
                                      y[WM_BIPED_DOF + th]),
                        wm_vec2_scale(wm_vec2_rotate(wm_vec2_make(-m->shank[leg].distal.z,
                                                                  m->shank[leg].distal.x), y[th + 1]),
                                      y[WM_BIPED_DOF + th + 1]));
        ankle_v[leg] = v;
        for (k = 0; k < m->n_contacts; ++k) {
            const wm_real z = ankle.z + wm_vec2_rotate(m->contact[k], y[th + 2]).z;
            if (z < low) low = z;
        }
    }
    y[0] = x;
    y[1] = lift - low;
    y[WM_BIPED_DOF + 0] = -ankle_v[stance].x;
    y[WM_BIPED_DOF + 1] = -ankle_v[stance].z;
    return WM_OK;
}

/* The body index of a part in the tree (c: the model has the chassis; leg, part in range). */
static inline int wm_biped_body_index_(int c, int leg, int part)
{
    if (part == WM_BIPED_CHASSIS) return 1;
    return leg == 0 ? (part == WM_BIPED_THIGH ? 0 : part + c) : 3 + c + part;
}

WM_API int wm_biped_frame(const wm_biped_t *m, int leg, wm_biped_part part)
{
    if (!m || (leg != 0 && leg != 1) || WM_CAST(unsigned, part) > WM_CAST(unsigned, WM_BIPED_CHASSIS)) return -1;
    if (part == WM_BIPED_CHASSIS && (leg != 0 || m->stance_joint != 1)) return -1;
    return wm_biped_body_index_(m->stance_joint == 1, leg, WM_CAST(int, part)) + 1;
}

/* The biped as a multibody tree in the scratch: the HAT the floating base, bodies thigh_R,
   (chassis_R,) shank_R, foot_R, thigh_L, shank_L, foot_L (parents before children). */
static void wm_biped_tree_(const wm_biped_t *m, wm_biped_work *w)
{
    const int c = m->stance_joint == 1;
    int leg, k;
    for (leg = 0; leg < 2; ++leg) {
        const wm_segment_t *seg[3];
        seg[0] = &m->thigh[leg];
        seg[1] = &m->shank[leg];
        seg[2] = &m->foot[leg];
        for (k = 0; k < 3; ++k) {
            wm_mb_body_t *b = &w->body[wm_biped_body_index_(c, leg, k)];
            b->parent = k == 0 ? -1 : wm_biped_body_index_(c, leg, k) - 1;
            b->joint = k == 0 ? wm_vec2_make(WM_R(0.0), WM_R(0.0)) : seg[k - 1]->distal;
            b->mass = seg[k]->mass;
            b->inertia = seg[k]->inertia;
            b->com = seg[k]->com;
        }
    }
    if (c) { /* the chassis on the right thigh's distal point, the shank on its origin */
        wm_mb_body_t *b = &w->body[1];
        b->parent = 0;
        b->joint = m->thigh[0].distal;
        b->mass = m->chassis.mass;
        b->inertia = m->chassis.inertia;
        b->com = m->chassis.com;
        w->body[2].joint = m->chassis.distal;
    }
    w->mb = wm_mb_default();
    w->mb.n = 6 + c;
    w->mb.body = w->body;
    w->mb.base = WM_MB_FLOATING;
    w->mb.base_mass = m->hat.mass;
    w->mb.base_inertia = m->hat.inertia;
    w->mb.base_com = m->hat.com;
    w->mb.gravity = m->gravity;
}

/* Generator g's coordinate and rate from (q, qd) (see the declaration). */
static inline wm_real wm_biped_coord_(int g, const wm_real *q)
{
    const int leg = g >= WM_BIPED_HIP_L ? 1 : 0, j = g - 3 * leg, th = 3 + 3 * leg;
    if (g == WM_BIPED_HAT) return q[2];
    if (j == 0) return q[th] - q[2];         /* hip flexion */
    if (j == 1) return q[th] - q[th + 1];    /* knee flexion */
    return q[th + 2] - q[th + 1];            /* ankle dorsiflexion */
}

/* y's positions (or rates) q in the tree's order qt (c: the model has the chassis, whose
   absolute angle is theta_thigh_R - sigma), and the tree's accelerations back in q's order. */
static inline void wm_biped_to_tree_(int c, const wm_real *q, wm_real *qt)
{
    int k;
    for (k = 0; k < 4; ++k) qt[k] = q[k];
    if (c) qt[4] = q[3] - q[WM_BIPED_STANCE];
    for (k = 4; k < 9; ++k) qt[k + c] = q[k];
}

static inline void wm_biped_from_tree_(int c, const wm_real *qt, wm_real *q)
{
    int k;
    for (k = 0; k < 4; ++k) q[k] = qt[k];
    for (k = 4; k < 9; ++k) q[k] = qt[k + c];
    q[WM_BIPED_STANCE] = c ? qt[3] - qt[4] : WM_R(0.0);
}

/* Adds generator g's torque tau (its coordinate's positive sense) to Q (tree order, c as above). */
static inline void wm_biped_add_generator_(const wm_mb_t *mb, int c, int g, wm_real tau, wm_real *Q)
{
    const int leg = g >= WM_BIPED_HIP_L ? 1 : 0, j = g - 3 * leg;
    if (g == WM_BIPED_HAT) {
        wm_mb_add_frame_torque(mb, 0, tau, Q);
    } else if (j == 1 && leg == 0 && c) { /* across both joints: on the shank, back on the thigh */
        wm_mb_add_frame_torque(mb, wm_biped_body_index_(c, 0, WM_BIPED_SHANK) + 1, -tau, Q);
        wm_mb_add_frame_torque(mb, wm_biped_body_index_(c, 0, WM_BIPED_THIGH) + 1, tau, Q);
    } else { /* flexion: the shank clockwise; the hip on the thigh, the ankle on the foot */
        wm_mb_add_joint_torque(mb, wm_biped_body_index_(c, leg, j), j == 1 ? -tau : tau, Q);
    }
}

/* Contact point k of foot `leg`: its world position and velocity, penetration and normal force. */
static inline wm_real wm_biped_point_(const wm_biped_t *m, const wm_biped_work *w, int leg, int k,
                                      wm_vec2 *p, wm_vec2 *v)
{
    wm_real ground = WM_R(0.0);
    *p = wm_mb_point(w->kin, wm_biped_body_index_(m->stance_joint == 1, leg, WM_BIPED_FOOT) + 1, m->contact[k], v);
    if (m->terrain)
        ground = wm_terrain_height(m->terrain, m->terrain_n, m->terrain_flat, m->terrain_tile, p->x);
    return wm_contact_hunt_crossley(&m->ground, ground - p->z, -v->z).f;
}

/* Geyer's stick force at a point dx from its anchor moving at v (his nms_model_MechInit). */
static inline wm_real wm_biped_geyer_stick_(const wm_biped_t *m, wm_real dx, wm_real v)
{
    const wm_real sg = dx > WM_R(0.0) ? WM_R(1.0) : dx < WM_R(0.0) ? WM_R(-1.0) : WM_R(0.0);
    return -m->k_tangent * dx * (WM_R(1.0) + sg * v / m->v_relax); /* Geyer & Herr 2010 */
}

/* The tangential force of point (leg, k) under normal force n: the anchor's spring and damper
   limited to mu n, or regularised Coulomb before an anchor is set; Geyer's law: his stick
   spring, or sliding friction mu n against the motion. */
static inline wm_real wm_biped_tangent_(const wm_biped_t *m, const wm_biped_contact_state *c,
                                        int leg, int k, wm_real n, wm_vec2 p, wm_vec2 v)
{
    const wm_real lim = m->mu * n;
    if (m->friction == WM_BIPED_FRICTION_GEYER) {
        if (c->anchored[leg][k]) return wm_biped_geyer_stick_(m, p.x - c->anchor[leg][k], v.x);
        return v.x > WM_R(0.0) ? -lim : v.x < WM_R(0.0) ? lim : WM_R(0.0); /* -mu N sgn(v) */
    }
    if (!c->anchored[leg][k]) return -lim * wm_sign_smooth(v.x, m->v_eps, NULL);
    return wm_clamp(-m->k_tangent * (p.x - c->anchor[leg][k]) - m->c_tangent * v.x, -lim, lim);
}

/* The whole body's mass, centre of mass and its velocity, and energy, from the kinematics. */
static void wm_biped_body_(const wm_biped_work *w, wm_biped_out *o)
{
    int k;
    o->mass = w->mb.base_mass;
    o->com = wm_vec2_scale(wm_mb_point(w->kin, 0, w->mb.base_com, &o->com_velocity), o->mass);
    o->com_velocity = wm_vec2_scale(o->com_velocity, o->mass);
    for (k = 0; k < w->mb.n; ++k) {
        wm_vec2 v, p = wm_mb_point(w->kin, k + 1, w->body[k].com, &v);
        o->com = wm_vec2_add(o->com, wm_vec2_scale(p, w->body[k].mass));
        o->com_velocity = wm_vec2_add(o->com_velocity, wm_vec2_scale(v, w->body[k].mass));
        o->mass += w->body[k].mass;
    }
    o->com = wm_vec2_scale(o->com, WM_R(1.0) / o->mass);
    o->com_velocity = wm_vec2_scale(o->com_velocity, WM_R(1.0) / o->mass);
    o->energy = wm_mb_energy(&w->mb, w->kin);
}

WM_API wm_status wm_biped_eval(const wm_biped_sim *s, wm_real t, const wm_real *y, wm_real *dy,
                               wm_biped_out *out)
{
    return wm_biped_eval_loaded(s, NULL, NULL, t, y, dy, out);
}

WM_API wm_status wm_biped_eval_loaded(const wm_biped_sim *s, wm_biped_load_fn load, void *load_ctx,
                                      wm_real t, const wm_real *y, wm_real *dy, wm_biped_out *out)
{
    const wm_biped_t *m;
    wm_biped_work *w;
    wm_biped_out o;
    wm_real a1, *hold;
    wm_status st;
    int g, leg, k, c, nq, shank, knee_top;
    static const int prescribed_hips[WM_BIPED_DOF] = {1, 1, 0, 0, 0, 0, 0, 0, 0, 0};
    const int *hip;
    if (!s || !s->model || !s->work || !y) return WM_EINVAL;
    m = s->model;
    w = s->work;
    hip = s->hip_path ? prescribed_hips : NULL;
    hold = s->hip_path ? w->Q_hold : NULL;
    /* the structure only (the numbers are wm_biped_check's): no index leaves the arrays */
    if (m->n_contacts < 1 || m->n_contacts > WM_BIPED_CONTACTS) return WM_EDOMAIN;
    if (m->stance_joint != 0 && m->stance_joint != 1) return WM_EDOMAIN;
    if (!wm_isfinite(t)) return WM_ENONFINITE;
    for (k = 0; k < WM_BIPED_STATES; ++k)
        if (!wm_isfinite(y[k])) return WM_ENONFINITE;
    c = m->stance_joint;
    nq = WM_BIPED_DOF - 1 + c; /* the tree's coordinates: the base's 3, a body's 1 (6 or 7 bodies) */
    shank = wm_biped_body_index_(c, 0, WM_BIPED_SHANK); /* the knee's joint: shank on its parent */
    knee_top = 3 + shank - 1;                            /* that parent's angle in the tree */
    wm_biped_tree_(m, w);
    wm_biped_to_tree_(c, y, w->q);
    wm_biped_to_tree_(c, y + WM_BIPED_DOF, w->qd);
    wm_mb_kinematics_raw_(&w->mb, NULL, w->q, w->qd, w->kin); /* a tree of ours, y finite */
    for (k = 0; k < WM_BIPED_DOF; ++k) w->Q[k] = WM_R(0.0);
    /* the generators (eq 4), the constant torques and the joints' soft limits */
    o.p_generators = WM_R(0.0);
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        wm_real tau = s->tau ? s->tau[g] : WM_R(0.0);
        o.joint[g] = wm_biped_coord_(g, y);
        o.joint_rate[g] = wm_biped_coord_(g, y + WM_BIPED_DOF);
        if (s->tracking) {
            wm_real rate_ref;
            const wm_real ref = wm_fourier_eval(&s->tracking->ref[g], t, &rate_ref, NULL);
            tau += wm_pd_torque(&s->tracking->pd[g], ref, rate_ref, o.joint[g], o.joint_rate[g]).f;
        }
        if (g < WM_BIPED_HAT) tau += wm_limit_torque(&m->limit[g], o.joint[g], o.joint_rate[g]).f;
        o.tau[g] = tau;
        wm_biped_add_generator_(&w->mb, c, g, tau, w->Q);
        o.p_generators += tau * o.joint_rate[g];
    }
    /* the stance joint: the knee's stance element and the stops on sigma (Timmers App. B) */
    o.stance = y[WM_BIPED_STANCE];
    o.stance_rate = y[WM_BIPED_DOF + WM_BIPED_STANCE];
    o.knee = o.joint[WM_BIPED_KNEE_R] - o.stance;
    o.knee_rate = o.joint_rate[WM_BIPED_KNEE_R] - o.stance_rate;
    o.tau_stance = WM_R(0.0);
    if (c) {
        o.tau_stance = wm_limit_torque(&m->stance_stop, o.stance, o.stance_rate).f;
        if (s->knee) o.tau_stance += wm_knee_stance_torque(s->knee, o.stance, o.stance_rate).f;
        wm_mb_add_joint_torque(&w->mb, 1, -o.tau_stance, w->Q); /* flexion: the chassis clockwise */
        o.p_generators += o.tau_stance * o.stance_rate;
    }
    /* the ground */
    o.p_ground = WM_R(0.0);
    for (leg = 0; leg < 2; ++leg) {
        wm_real moment = WM_R(0.0);
        o.grf[leg] = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        o.contacts[leg] = 0;
        for (k = 0; k < m->n_contacts; ++k) {
            wm_vec2 p, v, F;
            const wm_real n = wm_biped_point_(m, w, leg, k, &p, &v);
            if (!(n > WM_R(0.0))) continue;
            F = wm_vec2_make(wm_biped_tangent_(m, &s->contact, leg, k, n, p, v), n);
            wm_mb_add_point_force(&w->mb, w->kin, wm_biped_body_index_(c, leg, WM_BIPED_FOOT) + 1,
                                  m->contact[k], F, w->Q);
            o.grf[leg] = wm_vec2_add(o.grf[leg], F);
            moment += n * p.x;
            o.p_ground += F.x * v.x + F.z * v.z;
            ++o.contacts[leg];
        }
        o.cop_x[leg] = o.grf[leg].z > WM_R(0.0) ? moment / o.grf[leg].z
                                                : w->kin[wm_biped_body_index_(c, leg, WM_BIPED_FOOT) + 1].o.x;
    }
    /* the external loads */
    o.p_external = WM_R(0.0);
    if (load && (st = load(load_ctx, &w->mb, w->kin, t, y, w->Q, &o.p_external)) != WM_OK) return st;
    /* finite input whose forces overflow (a huge torque, a terrain step 1e308 deep, a load) */
    for (k = 0; k < WM_BIPED_DOF; ++k)
        if (!wm_isfinite(w->Q[k])) return WM_ERANGE;
    /* the accelerations; with a knee of the interface, again with a unit flexion torque on the
       right knee's own joint (affine in it: the rest torque a sticking knee holds) */
    if (s->hip_path) { /* the hips' x and z on their path (Toronto MHSc sec 7.1) */
        wm_vec2 a;
        (void)wm_biped_hip_path_eval(s->hip_path, t, NULL, &a);
        w->qdd[0] = w->qdd_unit[0] = a.x;
        w->qdd[1] = w->qdd_unit[1] = a.z;
    }
    if ((st = wm_mb_forward_dynamics(&w->mb, NULL, w->kin, w->Q, hip, w->qdd, hold, w->fd)) != WM_OK)
        return st;
    o.tau_knee = o.tau_rest = WM_R(0.0);
    if (s->knee) {
        wm_mb_add_joint_torque(&w->mb, shank, -WM_R(1.0), w->Q); /* flexion: the shank clockwise */
        /* the same mass matrix, factorised above, and a finite force: it cannot fail where the
           first solve did not; a1 = e' M^-1 e > 0 for the unit flexion force e (an underflow
           would show as a non-finite rest torque, refused below) */
        (void)wm_mb_forward_dynamics(&w->mb, NULL, w->kin, w->Q, hip, w->qdd_unit,
                                     hold ? w->Q_hold_unit : NULL, w->fd);
        for (k = 0; k < nq; ++k) w->qdd_unit[k] -= w->qdd[k];
        for (k = 0; hold && k < 2; ++k) w->Q_hold_unit[k] -= w->Q_hold[k];
        a1 = w->qdd_unit[knee_top] - w->qdd_unit[3 + shank];
        o.tau_knee = wm_knee_torque_affine(s->knee, &s->knee_state, o.knee, o.knee_rate,
                                           w->qdd[knee_top] - w->qdd[3 + shank], a1, &o.tau_rest);
        for (k = 0; k < nq; ++k) w->qdd[k] += o.tau_knee * w->qdd_unit[k];
        for (k = 0; hold && k < 2; ++k) w->Q_hold[k] += o.tau_knee * w->Q_hold_unit[k];
        o.tau[WM_BIPED_KNEE_R] += o.tau_knee;
        o.p_generators += o.tau_knee * o.knee_rate;
    }
    /* the drive's power: its holding forces (the prescribed rows of Q_hold less the forces
       applied there) at the hips' velocity */
    o.hip_drive = hold ? wm_vec2_make(w->Q_hold[0] - w->Q[0], w->Q_hold[1] - w->Q[1]) : wm_vec2_make(WM_R(0.0), WM_R(0.0));
    o.p_external += o.hip_drive.x * y[WM_BIPED_DOF] + o.hip_drive.z * y[WM_BIPED_DOF + 1];
    /* the whole body's mass, centre of mass and energy: for an output only (a stepper's
       right-hand side does not need them) */
    o.mass = o.energy = WM_R(0.0);
    if (out) wm_biped_body_(w, &o);
    /* outputs that overflow (one test each: an Inf or NaN makes the sum non-finite) */
    if (!wm_all_finite_(w->qdd, WM_CAST(size_t, nq)) ||
        !wm_isfinite(o.energy + o.p_generators + o.p_ground + o.p_external + o.tau_knee + o.tau_rest +
                     o.tau_stance))
        return WM_ERANGE;
    /* far from the origin the centres of pressure and of mass (sums of force or mass times x)
       can overflow where the dynamics do not */
    if (out && !wm_isfinite(o.cop_x[0] + o.cop_x[1] + o.com.x + o.com.z + o.com_velocity.x +
                            o.com_velocity.z))
        return WM_ERANGE;
    if (out) *out = o;
    wm_biped_from_tree_(c, w->qdd, w->qdd_y); /* sigma stays where it is without the joint */
    if (dy)
        for (k = 0; k < WM_BIPED_DOF; ++k) {
            dy[k] = y[WM_BIPED_DOF + k];
            dy[WM_BIPED_DOF + k] = w->qdd_y[k];
            if (k == WM_BIPED_STANCE && !c) dy[k] = WM_R(0.0);
        }
    return WM_OK;
}

WM_API wm_status wm_biped_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    return wm_biped_eval(WM_CAST(const wm_biped_sim *, ctx), t, y, dy, NULL);
}

WM_API void wm_biped_update(wm_biped_sim *s, wm_real t, const wm_real *y)
{
    wm_biped_update_out(s, t, y, NULL);
}

WM_API void wm_biped_update_out(wm_biped_sim *s, wm_real t, const wm_real *y, wm_biped_out *out)
{
    wm_biped_out o;
    int leg, k;
    if (out) wm_bodies_zero_(out, sizeof *out);
    if (!s || wm_biped_eval(s, t, y, NULL, &o) != WM_OK) return;
    if (out) *out = o;
    for (leg = 0; leg < 2; ++leg)
        for (k = 0; k < s->model->n_contacts; ++k) {
            wm_vec2 p, v;
            const wm_real n = wm_biped_point_(s->model, s->work, leg, k, &p, &v);
            wm_real f, lim;
            if (!(n > WM_R(0.0))) { /* lifted off: free */
                s->contact.anchored[leg][k] = 0;
                continue;
            }
            if (s->model->friction == WM_BIPED_FRICTION_GEYER) { /* his two states */
                if (!s->contact.anchored[leg][k]) {
                    if (wm_fabs(v.x) < s->model->v_stick) { /* slide -> stick where it is */
                        s->contact.anchor[leg][k] = p.x;
                        s->contact.anchored[leg][k] = 1;
                    }
                } else if (wm_fabs(wm_biped_geyer_stick_(s->model, p.x - s->contact.anchor[leg][k], v.x)) >
                           s->model->mu_stick * n) {
                    s->contact.anchored[leg][k] = 0; /* stick -> slide */
                }
                continue;
            }
            if (!s->contact.anchored[leg][k]) { /* touched down: stick where it is */
                s->contact.anchor[leg][k] = p.x;
                s->contact.anchored[leg][k] = 1;
                continue;
            }
            /* sliding: move the anchor until the spring alone holds the friction limit */
            lim = s->model->mu * n;
            f = -s->model->k_tangent * (p.x - s->contact.anchor[leg][k]);
            if (wm_fabs(f) > lim)
                s->contact.anchor[leg][k] = p.x + (f > WM_R(0.0) ? lim : -lim) / s->model->k_tangent;
        }
    if (s->knee) wm_knee_update(s->knee, &s->knee_state, o.knee, o.knee_rate, o.tau_rest);
}

/* Eq 5 at one sample of a run: the coordinates against the references or the target row
   (coordinates with a range of 0 left out). */
static wm_real wm_biped_sample_cost_(const wm_biped_problem *p, wm_real t, const wm_real *y,
                                     int sample, wm_real *record, wm_real *record_rates)
{
    wm_real joint[WM_BIPED_GENERATORS], ref[WM_BIPED_GENERATORS], range[WM_BIPED_GENERATORS];
    int g;
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        const int used = p->range[g] > WM_R(0.0);
        joint[g] = wm_biped_coord_(g, y);
        ref[g] = !used ? joint[g]
                 : p->target ? p->target[sample * WM_BIPED_GENERATORS + g]
                             : wm_fourier_eval(&p->tracking.ref[g], t, NULL, NULL);
        range[g] = used ? p->range[g] : WM_R(1.0);
        if (record) record[sample * WM_BIPED_GENERATORS + g] = joint[g];
        if (record_rates) record_rates[sample * WM_BIPED_GENERATORS + g] = wm_biped_coord_(g, y + WM_BIPED_DOF);
    }
    return wm_gait_tracking_cost(ref, joint, range, WM_BIPED_GENERATORS); /* eq 5 */
}

WM_API int wm_biped_problem_size(const wm_biped_problem *p)
{
    int g, n = 0;
    if (!p) return -1;
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) n += (p->free_gains >> g) & 1u ? 2 : 0;
    return n;
}

WM_API wm_real wm_biped_problem_cost(const wm_biped_problem *p, const wm_real *params, int n,
                                     wm_biped_run_work *work, wm_real *record)
{
    return wm_biped_problem_run(p, params, n, work, record, NULL);
}

WM_API wm_real wm_biped_problem_run(const wm_biped_problem *p, const wm_real *params, int n,
                                    wm_biped_run_work *work, wm_real *record, wm_real *record_rates)
{
    static const wm_real period = WM_R(1e-3); /* the discrete state's update */
    wm_biped_tracking *tr;
    wm_biped_sim *s;
    wm_biped_contact_state before;
    wm_real *y, t = WM_R(0.0), sum = WM_R(0.0), stand;
    wm_rk4 r;
    long steps, k;
    int g, i, sample = 0;
    if (!p || !params || !work || n != wm_biped_problem_size(p) || !p->model) return WM_R(-1.0);
    if (wm_biped_check(p->model) != WM_OK || wm_biped_tracking_check(&p->tracking) != WM_OK ||
        (p->knee && wm_knee_check(p->knee) != WM_OK) ||
        (p->hip_path && wm_biped_hip_path_check(p->hip_path) != WM_OK) || !wm_isfinite(p->duration) ||
        !wm_isfinite(p->h) || !(p->duration > WM_R(0.0)) || !(p->h > WM_R(0.0)) ||
        p->h > period || p->n_samples < 1 || (p->ros2 != 0 && p->ros2 != 1) || p->jac_reuse < 0 ||
        p->jac_reuse > 1000)
        return WM_R(-1.0);
    /* a bounded run, and (h <= period) a period count that converts to a long below */
    if (!(p->duration / p->h <= WM_CAST(wm_real, WM_RK4_MAX_STEPS))) return WM_R(-1.0);
    tr = &work->tracking;
    *tr = p->tracking;
    for (g = 0, i = 0; g < WM_BIPED_GENERATORS; ++g)
        if (((p->free_gains >> g) & 1u) && i + 2 <= n) { /* (n is the size: i + 2 <= n always holds;
                                                             said for the compiler's bounds analysis) */
            tr->pd[g].kp = params[i++];
            tr->pd[g].kd = params[i++];
        }
    if (wm_biped_tracking_check(tr) != WM_OK) return WM_R(1001.0); /* not a controller */
    y = work->y;
    for (k = 0; k < WM_BIPED_STATES; ++k) y[k] = p->y0[k];
    if (p->hip_path) { /* the hips start on their path */
        wm_vec2 v;
        const wm_vec2 x = wm_biped_hip_path_eval(p->hip_path, WM_R(0.0), &v, NULL);
        y[0] = x.x;
        y[1] = x.z;
        y[WM_BIPED_DOF] = v.x;
        y[WM_BIPED_DOF + 1] = v.z;
    }
    s = &work->sim;
    s->model = p->model;
    s->tracking = tr;
    s->tau = NULL;
    s->knee = p->knee;
    s->hip_path = p->hip_path;
    s->knee_state = wm_knee_state_init();
    s->contact = wm_biped_contact_init();
    s->work = &work->eval;
    stand = -(p->model->thigh[0].distal.z + p->model->shank[0].distal.z);
    if (p->ros2) { /* the positions, then their rates, are the state */
        r = wm_ros2_make_mechanical(WM_BIPED_STATES, WM_BIPED_DOF, WM_BIPED_DOF, wm_biped_rhs, NULL, s, work->ros2);
        r.jac_reuse = p->jac_reuse;
    } else {
        r = wm_rk4_make(WM_BIPED_STATES, wm_biped_rhs, s, work->rk);
    }
    steps = WM_CAST(long, p->duration / period + WM_R(0.5));
    if (steps < 1) steps = 1;
    for (k = 1; k <= steps; ++k) {
        const wm_real t1 = p->duration * WM_CAST(wm_real, k) / WM_CAST(wm_real, steps);
        if (wm_rk4_integrate(&r, t, t1, p->h, y, NULL, NULL, WM_R(1e-9), NULL) != WM_OK ||
            !(y[1] > WM_R(0.5) * stand))
            return WM_R(1000.0) + WM_R(1.0) - t / p->duration; /* failed: how far it got */
        t = t1;
        before = s->contact;
        wm_biped_update(s, t, y);
        for (g = 0; g < 2 * WM_BIPED_CONTACTS; ++g) /* a stick or slide began: a new Jacobian */
            if (before.anchored[g / WM_BIPED_CONTACTS][g % WM_BIPED_CONTACTS] !=
                s->contact.anchored[g / WM_BIPED_CONTACTS][g % WM_BIPED_CONTACTS]) {
                wm_ros2_refresh(&r);
                break;
            }
        /* the samples that fall in this period */
        while (sample < p->n_samples &&
               p->duration * WM_CAST(wm_real, sample + 1) / WM_CAST(wm_real, p->n_samples) <=
                   t + WM_R(0.5) * period) {
            sum += wm_biped_sample_cost_(p, t, y, sample, record, record_rates);
            ++sample;
        }
    }
    return sum / WM_CAST(wm_real, p->n_samples);
}

/* ---- the WalkMECH leg ---- */
/* The WalkMECH device's parts on a leg, one place for their numbers (the WalkMECH leg's and
   the walker's WalkMECH take them from here): the elements (walkmech.h's defaults, with the
   constants below), C2's upper point on the thigh (in a 0.44 m thigh's frame) and its
   extension at rest, its rail, the stops. The paper prints none of them: the values marked
   "search" were found by examples/python/walkmech_search.py (CMA-ES, 2026-12-25, rounded to
   the digits here) so that the device does what Unal et al. describe on Winter's hip motion:
   the stance knee straight in hyperextension, no toe contact in swing, ten strides that repeat
   (docs/readings.md, "WalkMECH as the paper describes it"); the others are our assumptions. */
static inline void wm_walkmech_device_default_(wm_walkmech_t *dev, wm_vec2 *c2_top, wm_real *c2_x_rest,
                                               wm_real *rail_z, wm_real *rail_damping, wm_real *rail_stop_k,
                                               wm_limit_t *knee_stop, wm_limit_t *ankle_stop)
{
    wm_walkmech_fill_default_(dev);
    dev->c2.k_low = WM_R(1279.0);              /* search: C2's compression stage (the paper's k0) */
    dev->c2.k[0] = WM_R(5502.0);               /* search: its first tension stage (k1) */
    dev->c3_k = WM_R(109300.0);                /* search: with the 5 cm lever, 273 N m/rad */
    dev->cl_k = WM_R(64.6);                    /* search: N m/rad of ankle deflection */
    dev->release_ankle = WM_R(-13.74) * WM_DEG; /* search: the slider's release angle */
    *c2_top = wm_vec2_make(WM_R(-0.0622), WM_R(-0.3333)); /* search: 6 cm behind, 11 cm above the knee */
    *c2_x_rest = WM_R(-0.00118);               /* search: C2 1.2 mm compressed at rest */
    *rail_z = WM_R(-0.0243);                   /* search: the rail 2.4 cm under the ankle */
    *rail_damping = WM_R(40.9);                /* search: N s/m */
    *rail_stop_k = WM_R(1e5);
    *knee_stop = wm_limit_preset_get(WM_LIMIT_TEST_PLATFORM_KNEE);
    knee_stop->lo = WM_R(-0.9) * WM_DEG;       /* search: the hyperextension stop */
    knee_stop->hi = WM_R(120.0) * WM_DEG;      /* WalkMECH flexes freely */
    knee_stop->k = WM_R(2340.0);               /* search */
    knee_stop->c = WM_R(49.7);                 /* search */
    *ankle_stop = wm_limit_preset_get(WM_LIMIT_SEED004_ANKLE);
    ankle_stop->lo = WM_R(-17.9) * WM_DEG;     /* search: the heel bumper (20 deg dorsiflexion: Table A-2) */
    ankle_stop->k = WM_R(2870.0);              /* search */
    ankle_stop->c = WM_R(1.99);                /* search */
}

/* C2's length at rest (knee straight, foot flat, the slider in its back groove): from its top
   on the thigh to the slider, the rail `below` the hip (thigh, shank and the rail's depth). */
static inline wm_real wm_c2_rest_rule_(wm_vec2 c2_top, wm_real slider_back_inner, wm_real below)
{
    return wm_vec2_norm(wm_vec2_sub(c2_top, wm_vec2_make(slider_back_inner, below)));
}

WM_API wm_walkmech_leg_t wm_walkmech_leg_default(void)
{
    wm_walkmech_leg_t m;
    wm_real c2_x_rest;
    wm_walkmech_device_default_(&m.dev, &m.c2_top, &c2_x_rest, &m.rail_z, &m.rail_damping, &m.rail_stop_k,
                                &m.knee_stop, &m.ankle_stop);
    m.leg.n = 3;
    m.leg.gravity = WM_R(9.81);
    /* residual thigh with socket (Timmers Table A-1: 7.5 kg, 0.15 kg m^2), 0.44 m */
    m.leg.seg[0].mass = WM_R(7.5);
    m.leg.seg[0].inertia = WM_R(0.15);
    m.leg.seg[0].com = wm_vec2_make(WM_R(0.0), WM_R(-0.18));
    m.leg.seg[0].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.44));
    /* prosthetic shank with knee, 1.5 kg, knee to ankle 0.42 m (ours) */
    m.leg.seg[1].mass = WM_R(1.5);
    m.leg.seg[1].inertia = WM_R(0.02);
    m.leg.seg[1].com = wm_vec2_make(WM_R(0.0), WM_R(-0.15));
    m.leg.seg[1].distal = wm_vec2_make(WM_R(0.039), WM_R(-0.42)); /* search: the ankle 3.9 cm ahead of the
                                                                     knee's axis (its alignment) */
    /* foot 1 kg, its COM 5 cm ahead of and 5 cm below the ankle (ours) */
    m.leg.seg[2].mass = WM_R(1.0);
    m.leg.seg[2].inertia = WM_R(0.004);
    m.leg.seg[2].com = wm_vec2_make(WM_R(0.05), WM_R(-0.05));
    m.leg.seg[2].distal = wm_vec2_make(WM_R(0.15), WM_R(-0.08));
    m.leg.seg[3].mass = m.leg.seg[3].inertia = WM_R(0.0); /* unused */
    m.leg.seg[3].com = m.leg.seg[3].distal = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    m.m_hip = WM_R(65.0); /* a 75 kg user */
    m.hip_pd = wm_pd_default();
    m.hip_pd.kp = WM_R(1700.0); /* search: N m/rad */
    m.hip_pd.kd = WM_R(45.3);   /* search: N m s/rad */
    m.stride_period = WM_R(1.1);
    m.ground_z = WM_R(0.0);
    m.sound_kz = m.sound_cz = m.sound_cx = WM_R(0.0); /* the paper's open-loop sound leg */
    m.sound_z_ref = WM_R(0.9);
    m.sound_vx_ref = WM_R(1.28); /* Unal sec IV-A: 4.6 km/h */
    /* at rest (knee straight, foot flat, slider at the back latch) C2 has its rest extension */
    m.c2_rest = wm_walkmech_leg_c2_rest_length(&m) - c2_x_rest;
    return m;
}

WM_API wm_real wm_walkmech_leg_c2_rest_length(const wm_walkmech_leg_t *m)
{
    if (!m) return WM_R(0.0);
    return wm_c2_rest_rule_(m->c2_top, m->dev.slider_back_inner,
                            m->leg.seg[0].distal.z + m->leg.seg[1].distal.z + m->rail_z);
}

static inline int wm_same_name_(const char *a, const char *b)
{
    int k;
    for (k = 0; a[k] && a[k] == b[k]; ++k) {}
    return !a[k] && !b[k];
}

/* The field of parameter i (the order of wm_walkmech_leg_param_name), NULL out of range. */
static wm_real *wm_wl_param_(wm_walkmech_leg_t *m, int i)
{
    wm_walkmech_t *d = &m->dev;
    wm_real *const fields[WM_WALKMECH_LEG_PARAMS] = {
        &m->leg.seg[1].distal.x, &m->knee_stop.lo, &m->knee_stop.k, &m->knee_stop.c,
        &m->ankle_stop.lo, &m->ankle_stop.hi, &m->ankle_stop.k, &m->ankle_stop.c,
        &m->c2_top.x, &m->c2_top.z, &m->rail_z, &m->c2_rest, &m->rail_damping, &m->rail_stop_k,
        &d->c2.k_low, &d->c2.k[0], &d->c2.k[1], &d->c2.k[2], &d->c2.s[1], &d->c2.s[2],
        &d->c3_k, &d->c3_lever, &d->cl_k, &d->cl_ratio, &d->cl_on, &d->cl_off,
        &d->slider_back_outer, &d->slider_back_inner, &d->slider_front_inner,
        &d->slider_front_outer, &d->release_ankle,
        &d->ground_hc.k, &d->ground_hc.lambda, &d->ground_mu_coulomb,
        &m->hip_pd.kp, &m->hip_pd.kd, &m->m_hip, &m->stride_period,
        &m->sound_kz, &m->sound_cz, &m->sound_cx, &m->sound_z_ref, &m->sound_vx_ref, &m->ground_z};
    return i >= 0 && i < WM_WALKMECH_LEG_PARAMS ? fields[i] : NULL;
}

WM_API const char *wm_walkmech_leg_param_name(int i)
{
    static const char *const names[WM_WALKMECH_LEG_PARAMS] = {
        "knee_alignment", "knee_stop_lo", "knee_stop_k", "knee_stop_c",
        "ankle_stop_lo", "ankle_stop_hi", "ankle_stop_k", "ankle_stop_c",
        "c2_top_x", "c2_top_z", "rail_z", "c2_rest", "rail_damping", "rail_stop_k",
        "c2_k_low", "c2_k1", "c2_k2", "c2_k3", "c2_s1", "c2_s2",
        "c3_k", "c3_lever", "cl_k", "cl_ratio", "cl_on", "cl_off",
        "slider_back_outer", "slider_back_inner", "slider_front_inner",
        "slider_front_outer", "release_ankle",
        "ground_k", "ground_lambda", "ground_mu",
        "hip_kp", "hip_kd", "m_hip", "stride_period",
        "sound_kz", "sound_cz", "sound_cx", "sound_z_ref", "sound_vx_ref", "ground_z"};
    return i >= 0 && i < WM_WALKMECH_LEG_PARAMS ? names[i] : "?";
}

WM_API wm_real wm_walkmech_leg_param_get(const wm_walkmech_leg_t *m, int i)
{
    /* the field table takes a writable model; the copy keeps the caller's const */
    wm_walkmech_leg_t c;
    const wm_real *f;
    if (!m) return WM_R(0.0);
    c = *m;
    f = wm_wl_param_(&c, i);
    return f ? *f : WM_R(0.0);
}

WM_API int wm_walkmech_leg_param_set(wm_walkmech_leg_t *m, int i, wm_real v)
{
    wm_real *f = m ? wm_wl_param_(m, i) : NULL;
    if (!f) return 0;
    *f = v;
    return 1;
}

WM_API int wm_walkmech_leg_param_set_named(wm_walkmech_leg_t *m, const char *name, wm_real v)
{
    int i;
    if (!m || !name) return 0;
    for (i = 0; i < WM_WALKMECH_LEG_PARAMS; ++i)
        if (wm_same_name_(wm_walkmech_leg_param_name(i), name)) return wm_walkmech_leg_param_set(m, i, v);
    if (wm_same_name_("cl_by_clock", name)) m->dev.cl_by_clock = !wm_exactly_(v, WM_R(0.0));
    else if (wm_same_name_("c2_printed", name)) m->dev.c2_printed = !wm_exactly_(v, WM_R(0.0));
    else if (wm_same_name_("contact_printed", name)) m->dev.contact_printed = !wm_exactly_(v, WM_R(0.0));
    else return 0;
    return 1;
}

WM_API wm_walkmech_leg_mode wm_walkmech_leg_mode_init(void)
{
    wm_walkmech_leg_mode md;
    md.cl.engaged = md.cl.armed = 0;
    md.cl.knee_ref = md.cl.ankle_ref = WM_R(0.0);
    md.slider.front_inner = md.slider.back_inner = 0;
    return md;
}

WM_API wm_status wm_walkmech_leg_check(const wm_walkmech_leg_t *m)
{
    wm_status st;
    if (!m) return WM_EINVAL;
    if ((st = wm_walkmech_check(&m->dev)) != WM_OK) return st;
    if ((st = wm_leg_check(&m->leg)) != WM_OK) return st;
    if ((st = wm_limit_check(&m->knee_stop)) != WM_OK) return st;
    if ((st = wm_limit_check(&m->ankle_stop)) != WM_OK) return st;
    if ((st = wm_pd_check(&m->hip_pd)) != WM_OK) return st;
    if (m->leg.n != 3) return WM_EDOMAIN;
    if (!wm_isfinite(m->m_hip) || !wm_isfinite(m->c2_rest) || !wm_isfinite(m->rail_damping) ||
        !wm_isfinite(m->rail_stop_k) || !wm_isfinite(m->stride_period) || !wm_isfinite(m->rail_z) ||
        !wm_isfinite(m->c2_top.x) || !wm_isfinite(m->c2_top.z) || !wm_isfinite(m->ground_z) ||
        !wm_isfinite(m->sound_kz) || !wm_isfinite(m->sound_cz) || !wm_isfinite(m->sound_z_ref) ||
        !wm_isfinite(m->sound_cx) || !wm_isfinite(m->sound_vx_ref))
        return WM_ENONFINITE;
    if (m->m_hip < WM_R(0.0) || !(m->c2_rest > WM_R(0.0)) || !(m->rail_damping > WM_R(0.0)) ||
        m->rail_stop_k < WM_R(0.0) || !(m->stride_period > WM_R(0.0)) || m->sound_kz < WM_R(0.0) ||
        m->sound_cz < WM_R(0.0) || m->sound_cx < WM_R(0.0))
        return WM_EDOMAIN;
    return WM_OK;
}

/* The leg's kinematics, computed once per evaluation: the floating chain of the core's
   multibody (frame 0 the thigh with the body's mass at the hip, 1 the shank, 2 the foot). */
typedef struct wm_wl_kin_ {
    wm_mb_body_t body[2];
    wm_mb_t mb;
    wm_mb_frame f[WM_MB_FRAMES(2)];
} wm_wl_kin_;

static inline void wm_wl_kinematics_(const wm_walkmech_leg_t *m, const wm_real *y, wm_wl_kin_ *k)
{
    wm_leg_floating_kin_(&m->leg, m->m_hip, wm_vec2_make(y[WM_WL_X], y[WM_WL_Z]),
                         wm_vec2_make(y[WM_WL_VX], y[WM_WL_VZ]), y + WM_WL_THIGH, y + WM_WL_W_THIGH,
                         k->body, &k->mb, k->f);
}

/* C2's end points in the world, its length and the slider rail's direction. */
static inline wm_real wm_wl_c2_geometry_(const wm_walkmech_leg_t *m, const wm_wl_kin_ *k,
                                         const wm_real *y, wm_vec2 *top, wm_vec2 *bottom,
                                         wm_vec2 *rail)
{
    *top = wm_mb_point(k->f, 0, m->c2_top, NULL);
    *bottom = wm_mb_point(k->f, 2, wm_vec2_make(y[WM_WL_SLIDER], m->rail_z), NULL);
    *rail = wm_vec2_make(k->f[2].c, k->f[2].s); /* the foot's x axis */
    return wm_vec2_norm(wm_vec2_sub(*top, *bottom));
}

static inline wm_real wm_wl_phase_(const wm_walkmech_leg_t *m, wm_real t)
{
    wm_real ph = wm_fmod(t, m->stride_period) / m->stride_period;
    return ph < WM_R(0.0) ? ph + WM_R(1.0) : ph;
}

/* The ground on the foot, whose frame's origin is the ankle. */
static inline wm_walkmech_contact wm_wl_ground_(const wm_walkmech_leg_t *m, const wm_wl_kin_ *k,
                                                const wm_real *y)
{
    return wm_walkmech_foot_contact(&m->dev, k->f[2].o, y[WM_WL_FOOT], k->f[2].v, y[WM_WL_W_FOOT],
                                    m->ground_z);
}

/* The sound leg's force at the hip: the input f_in plus the regulator's (wm_walkmech_leg_t),
   and its partials in the hip's height and rates (dfz_dz, dfz_dvz, dfx_dvx; may be NULL). */
static inline wm_vec2 wm_wl_sound_(const wm_walkmech_sim *sim, wm_real t, const wm_real *y,
                                   wm_vec2 f_in, wm_real *d)
{
    const wm_walkmech_leg_t *m = sim->model;
    const wm_real weight = m->leg.gravity * (m->m_hip + m->leg.seg[0].mass + m->leg.seg[1].mass +
                                             m->leg.seg[2].mass);
    wm_real share = weight > WM_R(0.0) ? wm_clamp(f_in.z / weight, WM_R(0.0), WM_R(1.0)) : WM_R(0.0);
    wm_vec2 f = f_in;
    wm_real z_ref = m->sound_z_ref, vz_ref = WM_R(0.0), vx_ref = m->sound_vx_ref;
    if (d) d[0] = d[1] = d[2] = WM_R(0.0);
    if (!(share > WM_R(0.0))) return f;
    if (sim->hip_path) sim->hip_path(sim->input_ctx, t, &z_ref, &vz_ref, &vx_ref);
    f.x += share * m->sound_cx * (vx_ref - y[WM_WL_VX]);
    f.z += share * (m->sound_kz * (z_ref - y[WM_WL_Z]) + m->sound_cz * (vz_ref - y[WM_WL_VZ]));
    if (d) {
        d[2] = -share * m->sound_cx;
        if (f.z > WM_R(0.0)) {
            d[0] = -share * m->sound_kz;
            d[1] = -share * m->sound_cz;
        }
    }
    if (f.z < WM_R(0.0)) f.z = WM_R(0.0); /* a leg pushes */
    return f;
}

/* C2's force and extension (and its length, length may be NULL). */
static inline wm_force wm_wl_c2_(const wm_walkmech_leg_t *m, const wm_wl_kin_ *k,
                                 const wm_real *y, wm_real *x, wm_vec2 *dir, wm_vec2 *rail,
                                 wm_real *length)
{
    wm_vec2 top, bottom;
    wm_real len = wm_wl_c2_geometry_(m, k, y, &top, &bottom, rail);
    if (length) *length = len;
    *x = len - m->c2_rest;
    *dir = len > WM_R(0.0) ? wm_vec2_scale(wm_vec2_sub(top, bottom), WM_R(1.0) / len)
                           : wm_vec2_make(WM_R(0.0), WM_R(0.0));
    return wm_walkmech_c2(&m->dev, *x);
}

/* The accelerations (its own frame holds the solver's workspace). */
static inline wm_status wm_wl_accelerations_(const wm_wl_kin_ *k, const wm_real *Q, wm_real *acc)
{
    wm_real work[WM_MB_FD_WORK_LEN(WM_WL_NQ)];
    return wm_mb_forward_dynamics(&k->mb, NULL, k->f, Q, NULL, acc, NULL, work);
}

/* The sim's knee: the accelerations are affine in a knee torque, acc = acc0 + tau du (du the
   response to a unit flexion torque, by a second solve), so the flexion acceleration without
   it gives the rest torque that a sticking knee cancels, and its torque is added to acc. */
static inline wm_status wm_wl_added_knee_(const wm_walkmech_sim *s, const wm_wl_kin_ *kp,
                                          const wm_real *Q, wm_real *acc, wm_walkmech_leg_out *o)
{
    wm_real Qu[WM_WL_NQ], du[WM_WL_NQ], per_torque;
    int i;
    for (i = 0; i < WM_WL_NQ; ++i) Qu[i] = Q[i];
    wm_mb_add_joint_torque(&kp->mb, 0, -WM_R(1.0), Qu); /* a unit flexion torque on the knee */
    /* the mass matrix of acc's solve, which succeeded, and a finite force: it cannot fail;
       per_torque = e' M^-1 e > 0 (an underflow shows as a non-finite rest torque, refused below) */
    (void)wm_wl_accelerations_(kp, Qu, du);
    for (i = 0; i < WM_WL_NQ; ++i) du[i] -= acc[i];
    per_torque = du[WM_WL_Q_THIGH] - du[WM_WL_Q_SHANK]; /* 1 / the knee's effective inertia */
    o->tau_knee_added = wm_knee_torque_affine(s->knee, &s->knee_state, o->knee, o->knee_rate,
                                              acc[WM_WL_Q_THIGH] - acc[WM_WL_Q_SHANK], per_torque, &o->tau_rest);
    for (i = 0; i < WM_WL_NQ; ++i) acc[i] += o->tau_knee_added * du[i];
    o->power_other += o->tau_knee_added * o->knee_rate;
    if (!wm_isfinite(o->tau_rest + o->tau_knee_added + o->power_other) ||
        !wm_all_finite_(acc, WM_CAST(size_t, WM_WL_NQ)))
        return WM_ERANGE;
    return WM_OK;
}

/* The slider's stop at the bounds of its mode, a spring on the rail: the joint-limit law,
   undamped (the rail's own friction is the damping); its force along the rail at u. */
static inline wm_force wm_wl_rail_stop_(const wm_walkmech_sim *s, wm_real u)
{
    wm_limit_t stop;
    stop.has_lo = stop.has_hi = 1;
    wm_walkmech_slider_bounds(&s->model->dev, s->mode.slider, &stop.lo, &stop.hi);
    stop.k = s->model->rail_stop_k;
    stop.c = WM_R(0.0);
    return wm_limit_torque(&stop, u, WM_R(0.0));
}

/* The evaluation proper, on the state's kinematics k (its own frame: the caller's holds k). */
static inline wm_status wm_wl_eval_(const wm_walkmech_sim *s, const wm_wl_kin_ *kp, wm_real t,
                                    const wm_real *y, wm_real *dy, wm_walkmech_leg_out *out)
{
    const wm_walkmech_leg_t *m = s->model;
    const wm_real *q = y + WM_WL_THIGH, *qd = y + WM_WL_W_THIGH;
    wm_real Q[WM_WL_NQ] = {WM_R(0.0)}, acc[WM_WL_NQ];
    wm_real ref, ref_rate, f_along, f_stop, u_rate, cl_k, cl_a, lever;
    wm_vec2 rail, dir;
    wm_hip_t hip;
    wm_force c2, c3, ks, as;
    wm_walkmech_leg_out o;
    wm_status st;
    int i;
    hip.p = wm_vec2_make(y[WM_WL_X], y[WM_WL_Z]);
    hip.v = wm_vec2_make(y[WM_WL_VX], y[WM_WL_VZ]);
    hip.a = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    s->input(s->input_ctx, t, &ref, &ref_rate, &o.f_sound);
    o.f_sound = wm_wl_sound_(s, t, y, o.f_sound, NULL);
    o.knee = q[0] - q[1];
    o.knee_rate = qd[0] - qd[1];
    o.ankle = q[2] - q[1];
    o.ankle_rate = qd[2] - qd[1];
    /* C2 between the thigh point and the slider (Unal sec III-B), tension-positive */
    c2 = wm_wl_c2_(m, kp, y, &o.c2_x, &dir, &rail, NULL);
    o.c2_force = c2.f;
    o.c2_energy = wm_walkmech_c2_energy(&m->dev, o.c2_x);
    wm_mb_add_point_force(&kp->mb, kp->f, 2, wm_vec2_make(y[WM_WL_SLIDER], m->rail_z),
                          wm_vec2_scale(dir, c2.f), Q);
    wm_mb_add_point_force(&kp->mb, kp->f, 0, m->c2_top, wm_vec2_scale(dir, -c2.f), Q);
    /* the massless slider: rail friction balances C2's pull along the rail and the bounds */
    f_along = c2.f * wm_vec2_dot(dir, rail);
    f_stop = wm_wl_rail_stop_(s, y[WM_WL_SLIDER]).f;
    u_rate = (f_along + f_stop) / m->rail_damping;
    o.slider_u_rate = u_rate;
    /* C3 at the ankle (sec III-B): deflection = lever x dorsiflexion */
    lever = m->dev.c3_lever;
    c3 = wm_walkmech_c3(&m->dev, lever * o.ankle, &o.c3_energy);
    /* CL (sec III-C) */
    o.cl_energy = wm_walkmech_cl_torques(&m->dev, &s->mode.cl, o.knee, o.ankle, &cl_k, &cl_a);
    ks = wm_limit_torque(&m->knee_stop, o.knee, o.knee_rate);
    as = wm_limit_torque(&m->ankle_stop, o.ankle, o.ankle_rate);
    o.tau_knee = cl_k + ks.f;
    o.tau_ankle = -c3.f * lever + cl_a + as.f;
    o.tau_hip = wm_pd_torque(&m->hip_pd, ref, ref_rate, q[0], qd[0]).f; /* sec III-F */
    /* the hip torque on the thigh (the pelvis is not in the model), the knee's on the shank and
       back on the thigh, the ankle's on the foot and back on the shank */
    wm_mb_add_frame_torque(&kp->mb, 0, o.tau_hip, Q);
    wm_mb_add_joint_torque(&kp->mb, 0, -o.tau_knee, Q); /* knee flexion turns the shank clockwise */
    wm_mb_add_joint_torque(&kp->mb, 1, o.tau_ankle, Q); /* dorsiflexion turns the foot anticlockwise */
    /* ground at heel and toe (eqs 1-12), the sound leg's reaction at the hip */
    o.ground = wm_wl_ground_(m, kp, y);
    wm_mb_add_point_force(&kp->mb, kp->f, 2, wm_vec2_make(WM_R(0.0), WM_R(0.0)), o.ground.force, Q);
    wm_mb_add_frame_torque(&kp->mb, 2, o.ground.moment, Q); /* about the ankle, on the foot */
    Q[WM_WL_Q_X] += o.f_sound.x;
    Q[WM_WL_Q_Z] += o.f_sound.z;
    o.power_hip = o.tau_hip * qd[0];
    o.power_sound = wm_vec2_dot(o.f_sound, hip.v);
    /* stops' power, and C2's work on the slider (drained by the rail: -f_along u') */
    o.power_other = ks.f * o.knee_rate + as.f * o.ankle_rate - f_along * u_rate;
    o.tau_knee_added = o.tau_rest = WM_R(0.0);
    /* finite states far beyond the leg's (rates of 1e6 rad/s, a stiffness of 1e12) can
       overflow: say so rather than hand back Inf */
    if (!wm_isfinite(o.tau_hip + o.tau_knee + o.tau_ankle + o.c2_force + o.slider_u_rate +
                     o.ground.force.x + o.ground.force.z + o.ground.moment + o.power_hip +
                     o.power_sound + o.power_other + o.ground.power + o.f_sound.x + o.f_sound.z))
        return WM_ERANGE;
    if (!dy && !s->knee) {
        if (out) *out = o;
        return WM_OK;
    }
    if ((st = wm_wl_accelerations_(kp, Q, acc)) != WM_OK) return st;
    if (s->knee && (st = wm_wl_added_knee_(s, kp, Q, acc, &o)) != WM_OK) return st;
    if (out) *out = o;
    if (!dy) return WM_OK;
    for (i = 0; i < WM_WL_NQ; ++i) dy[WM_WL_X + i] = y[WM_WL_VX + i]; /* positions, then rates */
    dy[WM_WL_SLIDER] = u_rate;
    for (i = 0; i < WM_WL_NQ; ++i) dy[WM_WL_VX + i] = acc[i];
    dy[WM_WL_WORK_HIP] = o.power_hip;
    dy[WM_WL_WORK_SOUND] = o.power_sound;
    dy[WM_WL_WORK_GROUND] = o.ground.power;
    dy[WM_WL_WORK_OTHER] = o.power_other;
    /* every entry is finite: the state's rates (checked on entry), the accelerations (the
       dynamics checked them) and the slider rate and powers (checked in o above) */
    return WM_OK;
}

WM_API wm_status wm_walkmech_leg_eval(const wm_walkmech_sim *s, wm_real t, const wm_real *y,
                                      wm_real *dy, wm_walkmech_leg_out *out)
{
    wm_wl_kin_ k;
    int i;
    if (!s || !y || !s->model || !s->input) return WM_EINVAL;
    if (s->model->leg.n != 3) return WM_EDOMAIN; /* the state layout is thigh, shank, foot */
    for (i = 0; i < WM_WL_N; ++i)
        if (!wm_isfinite(y[i])) return WM_ENONFINITE;
    wm_wl_kinematics_(s->model, y, &k); /* once: everything the evaluation needs reads it */
    return wm_wl_eval_(s, &k, t, y, dy, out);
}

WM_API wm_status wm_walkmech_leg_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    return wm_walkmech_leg_eval(WM_CAST(const wm_walkmech_sim *, ctx), t, y, dy, NULL);
}

/* Adds g_i (d tau_i / d c_j) g_j^T over the joint coordinates c = (knee flexion, ankle
   dorsiflexion, thigh angle), g their gradients in q, to K (position partials) or C. */
static inline void wm_wl_joint_partials_(wm_real d[3][3], wm_real *K)
{
    static const wm_real g[3][WM_WL_NQ] = {
        {WM_R(0.0), WM_R(0.0), WM_R(1.0), WM_R(-1.0), WM_R(0.0)},  /* knee: thigh - shank */
        {WM_R(0.0), WM_R(0.0), WM_R(0.0), WM_R(-1.0), WM_R(1.0)},  /* ankle: foot - shank */
        {WM_R(0.0), WM_R(0.0), WM_R(1.0), WM_R(0.0), WM_R(0.0)}};  /* the thigh's angle */
    int i, j, a, b;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            for (a = 2; a < WM_WL_NQ; ++a)
                for (b = 2; b < WM_WL_NQ; ++b) K[a * WM_WL_NQ + b] += g[i][a] * d[i][j] * g[j][b];
}

/* The generalised forces' partials at (t, y) on the kinematics k, written into the caller's
   n x n Jacobian storage J while it is being built: K = dQ/dq (nq x nq) at J + WM_WL_PK_,
   C = dQ/dqd at J + WM_WL_PC_, Qu = dQ/du (the slider) at J + WM_WL_PQU_, the slider's rail
   force's partials du_dq (nq) at J + WM_WL_PDU_ and du_du at J[WM_WL_PDUU_] (its rate times the
   rail's damping), all in J's first rows; and the powers' partials in the state in the work
   integrals' own rows (everything else in those rows zeroed first). */
enum { WM_WL_PK_ = 0, WM_WL_PC_ = WM_WL_NQ * WM_WL_NQ, WM_WL_PQU_ = 2 * WM_WL_NQ * WM_WL_NQ,
       WM_WL_PDU_ = WM_WL_PQU_ + WM_WL_NQ, WM_WL_PDUU_ = WM_WL_PDU_ + WM_WL_NQ };

/* C2 between the thigh point (top) and the slider (bottom), and the slider's rail (into K, C,
   Qu, du and the other power's row of J, as wm_wl_force_partials_). */
static inline void wm_wl_c2_partials_(const wm_walkmech_sim *s, const wm_wl_kin_ *k, const wm_real *y,
                                      wm_real *J)
{
    const int nq = WM_WL_NQ;
    const wm_walkmech_leg_t *m = s->model;
    wm_real *K = J + WM_WL_PK_, *C = J + WM_WL_PC_, *Qu = J + WM_WL_PQU_, *du = J + WM_WL_PDU_;
    wm_real *p_other = J + WM_WL_WORK_OTHER * WM_WL_N;
    wm_real x, len;
    wm_vec2 rail, dir, Jb[WM_WL_NQ], Jt[WM_WL_NQ], fb;
    wm_force c2;
    int i, j;
    /* its force on the bottom
       f_b = F(len) dir, d f_b / d(top - bottom) = S = F' dir dir^T + (F / len)(I - dir dir^T) */
    c2 = wm_wl_c2_(m, k, y, &x, &dir, &rail, &len);
    fb = wm_vec2_scale(dir, c2.f);
    wm_mb_point_jacobian(&k->mb, k->f, 2, wm_vec2_make(y[WM_WL_SLIDER], m->rail_z), Jb);
    wm_mb_point_jacobian(&k->mb, k->f, 0, m->c2_top, Jt);
    {
        wm_real S[4], Sd[2][WM_WL_NQ];
        const wm_real per = len > WM_R(0.0) ? c2.f / len : WM_R(0.0);
        S[0] = c2.df_dx * dir.x * dir.x + per * (WM_R(1.0) - dir.x * dir.x);
        S[1] = S[2] = (c2.df_dx - per) * dir.x * dir.z;
        S[3] = c2.df_dx * dir.z * dir.z + per * (WM_R(1.0) - dir.z * dir.z);
        for (j = 0; j < nq; ++j) { /* S d(top - bottom)/dq_j */
            const wm_vec2 dd = wm_vec2_sub(Jt[j], Jb[j]);
            Sd[0][j] = S[0] * dd.x + S[1] * dd.z;
            Sd[1][j] = S[2] * dd.x + S[3] * dd.z;
        }
        /* Q = (Jb - Jt)^T f_b: K += (Jb - Jt)^T S d(top - bottom)/dq, and the geometric terms
           of both points (their Jacobians turn with the frames) */
        for (i = 0; i < nq; ++i)
            for (j = 0; j < nq; ++j)
                K[i * nq + j] += (Jb[i].x - Jt[i].x) * Sd[0][j] + (Jb[i].z - Jt[i].z) * Sd[1][j];
        wm_mb_point_force_jacobian(&k->mb, k->f, 2, wm_vec2_make(y[WM_WL_SLIDER], m->rail_z), fb, NULL,
                                   NULL, K, C);
        wm_mb_point_force_jacobian(&k->mb, k->f, 0, m->c2_top, wm_vec2_scale(fb, -WM_R(1.0)), NULL, NULL,
                                   K, C);
        /* the slider u moves the bottom along the rail: d(top - bottom)/du = -rail; and the
           bottom's arm about the ankle, d Jb_foot / du = perp(rail) */
        for (i = 0; i < nq; ++i)
            Qu[i] = -((Jb[i].x - Jt[i].x) * (S[0] * rail.x + S[1] * rail.z) +
                      (Jb[i].z - Jt[i].z) * (S[2] * rail.x + S[3] * rail.z));
        Qu[WM_WL_Q_FOOT] += wm_vec2_dot(wm_vec2_perp(rail), fb);
        /* the slider's rate (f_along + f_stop(u)) / c_rail, f_along = rail . f_b */
        {
            const wm_force fs = wm_wl_rail_stop_(s, y[WM_WL_SLIDER]);
            const wm_real along = wm_vec2_dot(fb, rail), along_u =
                -(rail.x * (S[0] * rail.x + S[1] * rail.z) + rail.z * (S[2] * rail.x + S[3] * rail.z));
            J[WM_WL_PDUU_] = along_u + fs.df_dx;
            for (j = 0; j < nq; ++j) du[j] = rail.x * Sd[0][j] + rail.z * Sd[1][j];
            du[WM_WL_Q_FOOT] += wm_vec2_dot(wm_vec2_perp(rail), fb); /* the rail turns with the foot */
            /* the rail drains -along u' = -along (along + f_stop) / c_rail */
            for (j = 0; j < nq; ++j)
                p_other[WM_WL_X + j] -= du[j] * (WM_R(2.0) * along + fs.f) / m->rail_damping;
            p_other[WM_WL_SLIDER] -= (along_u * (WM_R(2.0) * along + fs.f) + along * fs.df_dx) / m->rail_damping;
        }
    }
}

/* One circle of the foot on the ground: its force F = (f_t, f_n) at the circle's lowest point
   is its centre's force plus the couple r f_t on the foot; f_n from the centre's height and
   vertical rate, f_t from f_n and the point's slip v_c.x + r w_foot (into K, C and the ground
   power's row of J, as wm_wl_force_partials_). */
static inline void wm_wl_ground_partials_(const wm_walkmech_leg_t *m, const wm_wl_kin_ *k,
                                          const wm_real *y, const wm_circle_t *circle, wm_real *J)
{
    const int nq = WM_WL_NQ;
    wm_real *K = J + WM_WL_PK_, *C = J + WM_WL_PC_, *p_ground = J + WM_WL_WORK_GROUND * WM_WL_N;
    int i;
    const wm_vec2 center = wm_vec2_make(circle->attach.x, circle->attach.z + circle->r);
    const wm_circle_contact cc = wm_contact_circle(circle, k->f[2].o, y[WM_WL_FOOT], k->f[2].v,
                                                   y[WM_WL_W_FOOT], m->ground_z);
    wm_vec2 Jc[WM_WL_NQ];
    wm_real dFp[4], dFv[4], dft_dw, fn_z, fn_vz, ft_fn, ft_v, ft_z = WM_R(0.0);
    wm_force fn, ft;
    if (!(cc.d > WM_R(0.0))) return;
    if (m->dev.contact_printed) {
        fn = wm_contact_walkmech_normal(m->dev.ground_k, m->dev.ground_l, cc.dz, cc.v_point.z);
        ft = wm_contact_walkmech_friction(m->dev.ground_mu, cc.dz, cc.v_point.x);
        fn_z = fn.df_dx; /* dz = centre z - r - ground */
        fn_vz = fn.df_dv;
        ft_fn = WM_R(0.0);
        ft_z = ft.df_dx;
    } else {
        fn = wm_contact_hunt_crossley(&m->dev.ground_hc, cc.d, cc.d_dot);
        ft = wm_contact_friction(m->dev.ground_mu_coulomb, m->dev.ground_v_eps, fn.f, cc.v_point.x);
        fn_z = -fn.df_dx; /* d = ground - (centre z - r) */
        fn_vz = -fn.df_dv;
        ft_fn = ft.df_dx;
    }
    ft_v = ft.df_dv;
    /* rows (f_t, f_n), columns (x, z) of the centre's position and velocity */
    dFp[0] = WM_R(0.0);
    dFp[1] = ft_z + ft_fn * fn_z;
    dFp[2] = WM_R(0.0);
    dFp[3] = fn_z;
    dFv[0] = ft_v;
    dFv[1] = ft_fn * fn_vz;
    dFv[2] = WM_R(0.0);
    dFv[3] = fn_vz;
    dft_dw = ft_v * circle->r;
    wm_mb_point_force_jacobian(&k->mb, k->f, 2, center, wm_vec2_make(ft.f, fn.f), dFp, dFv, K, C);
    wm_mb_point_jacobian(&k->mb, k->f, 2, center, Jc);
    /* the slip's rate term, the couple r f_t on the foot, and the power f_t v_p.x + f_n v_p.z,
       v_p = v_c + (r w_foot, 0) */
    for (i = 0; i < nq; ++i) {
        /* the centre's velocity turns with the angles: d v_c / d theta_i = w_i perp(Jc_i) */
        const wm_vec2 dv = i >= WM_WL_Q_THIGH ? wm_vec2_scale(wm_vec2_perp(Jc[i]), y[WM_WL_VX + i])
                                              : wm_vec2_make(WM_R(0.0), WM_R(0.0));
        const wm_real dft_q = dFp[1] * Jc[i].z + dFv[0] * dv.x + dFv[1] * dv.z;
        const wm_real dfn_q = dFp[3] * Jc[i].z + dFv[3] * dv.z;
        C[i * nq + WM_WL_Q_FOOT] += Jc[i].x * dft_dw;
        K[WM_WL_Q_FOOT * nq + i] += circle->r * dft_q;
        C[WM_WL_Q_FOOT * nq + i] += circle->r * (dFv[0] * Jc[i].x + dFv[1] * Jc[i].z);
        const wm_real dft_v = dFv[0] * Jc[i].x + dFv[1] * Jc[i].z + (i == WM_WL_Q_FOOT ? dft_dw : WM_R(0.0));
        const wm_real dfn_v = dFv[3] * Jc[i].z;
        const wm_real dvx_v = Jc[i].x + (i == WM_WL_Q_FOOT ? circle->r : WM_R(0.0));
        p_ground[WM_WL_X + i] += cc.v_point.x * dft_q + ft.f * dv.x + cc.v_point.z * dfn_q + fn.f * dv.z;
        p_ground[WM_WL_VX + i] += cc.v_point.x * dft_v + ft.f * dvx_v + cc.v_point.z * dfn_v + fn.f * Jc[i].z;
    }
    C[WM_WL_Q_FOOT * nq + WM_WL_Q_FOOT] += circle->r * dft_dw;
}

static inline void wm_wl_force_partials_(const wm_walkmech_sim *s, const wm_wl_kin_ *k, wm_real t,
                                         const wm_real *y, wm_real *J)
{
    const wm_walkmech_leg_t *m = s->model;
    wm_real *K = J + WM_WL_PK_, *C = J + WM_WL_PC_;
    /* the rows of the four powers' partials */
    wm_real *p_hip = J + WM_WL_WORK_HIP * WM_WL_N, *p_sound = J + WM_WL_WORK_SOUND * WM_WL_N;
    wm_real *p_other = J + WM_WL_WORK_OTHER * WM_WL_N;
    wm_real dk[3][3] = {{WM_R(0.0)}}, dc[3][3] = {{WM_R(0.0)}};
    wm_real ref, ref_rate, knee, knee_rate, ankle, ankle_rate;
    wm_vec2 f_sound;
    int i;
    for (i = 0; i <= WM_WL_PDUU_; ++i) J[i] = WM_R(0.0);
    for (i = 0; i < 4 * WM_WL_N; ++i) p_hip[i] = WM_R(0.0); /* the four rows are consecutive */
    knee = y[WM_WL_THIGH] - y[WM_WL_SHANK];
    knee_rate = y[WM_WL_W_THIGH] - y[WM_WL_W_SHANK];
    ankle = y[WM_WL_FOOT] - y[WM_WL_SHANK];
    ankle_rate = y[WM_WL_W_FOOT] - y[WM_WL_W_SHANK];
    wm_wl_c2_partials_(s, k, y, J);
    /* the joints: C3 (its deflection lever x ankle), CL, the stops, the hip's PD, the sim knee */
    {
        const wm_real lever = m->dev.c3_lever;
        const wm_force c3 = wm_walkmech_c3(&m->dev, lever * ankle, NULL);
        const wm_force ks = wm_limit_torque(&m->knee_stop, knee, knee_rate);
        const wm_force as = wm_limit_torque(&m->ankle_stop, ankle, ankle_rate);
        wm_force pd;
        s->input(s->input_ctx, t, &ref, &ref_rate, &f_sound);
        pd = wm_pd_torque(&m->hip_pd, ref, ref_rate, y[WM_WL_THIGH], y[WM_WL_W_THIGH]);
        dk[0][0] = ks.df_dx;
        dc[0][0] = ks.df_dv;
        dk[1][1] = -lever * lever * c3.df_dx + as.df_dx;
        dc[1][1] = as.df_dv;
        if (s->mode.cl.engaged) { /* tau_k = -r k delta, tau_a = -k delta, delta = r knee + ankle */
            dk[0][0] -= m->dev.cl_ratio * m->dev.cl_ratio * m->dev.cl_k;
            dk[0][1] -= m->dev.cl_ratio * m->dev.cl_k;
            dk[1][0] -= m->dev.cl_ratio * m->dev.cl_k;
            dk[1][1] -= m->dev.cl_k;
        }
        dk[2][2] = pd.df_dx;
        dc[2][2] = pd.df_dv;
        const wm_force kn = s->knee ? wm_knee_torque(s->knee, &s->knee_state, knee, knee_rate, WM_R(0.0))
                                    : wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
        dk[0][0] += kn.df_dx;
        dc[0][0] += kn.df_dv;
        wm_wl_joint_partials_(dk, K);
        wm_wl_joint_partials_(dc, C);
        /* the powers: the hip's tau w_thigh; the stops' (and the sim knee's) tau phi' */
        p_hip[WM_WL_THIGH] = pd.df_dx * y[WM_WL_W_THIGH];
        p_hip[WM_WL_W_THIGH] = pd.f + pd.df_dv * y[WM_WL_W_THIGH];
        {
            const wm_real tk = ks.f + kn.f, tk_x = ks.df_dx + kn.df_dx, tk_v = ks.df_dv + kn.df_dv;
            p_other[WM_WL_THIGH] += tk_x * knee_rate;
            p_other[WM_WL_SHANK] -= tk_x * knee_rate + as.df_dx * ankle_rate;
            p_other[WM_WL_FOOT] += as.df_dx * ankle_rate;
            p_other[WM_WL_W_THIGH] += tk + tk_v * knee_rate;
            p_other[WM_WL_W_SHANK] -= tk + tk_v * knee_rate + as.f + as.df_dv * ankle_rate;
            p_other[WM_WL_W_FOOT] += as.f + as.df_dv * ankle_rate;
        }
    }
    /* the sound leg's force and its power f . v_hip */
    {
        wm_real d[3];
        f_sound = wm_wl_sound_(s, t, y, f_sound, d);
        K[WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z] += d[0];
        C[WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z] += d[1];
        C[WM_WL_Q_X * WM_WL_NQ + WM_WL_Q_X] += d[2];
        p_sound[WM_WL_Z] = d[0] * y[WM_WL_VZ];
        p_sound[WM_WL_VX] = f_sound.x + d[2] * y[WM_WL_VX];
        p_sound[WM_WL_VZ] = f_sound.z + d[1] * y[WM_WL_VZ];
    }
    /* the ground at heel and toe */
    wm_wl_ground_partials_(m, k, y, &m->dev.heel, J);
    wm_wl_ground_partials_(m, k, y, &m->dev.toe, J);
}

WM_API wm_status wm_walkmech_leg_jacobian(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt,
                                          void *ctx)
{
    const wm_walkmech_sim *s = WM_CAST(const wm_walkmech_sim *, ctx);
    const int nq = WM_WL_NQ, n = WM_WL_N;
    const wm_walkmech_leg_t *m;
    wm_wl_kin_ k;
    wm_real M[WM_WL_NQ * WM_WL_NQ], piv[WM_WL_NQ], col[WM_WL_NQ];
    int i, j;
    if (!s || !y || !J || !s->model || !s->input) return WM_EINVAL;
    m = s->model;
    if (m->leg.n != 3) return WM_EDOMAIN;
    for (i = 0; i < n; ++i)
        if (!wm_isfinite(y[i])) return WM_ENONFINITE;
    if (!wm_isfinite(t)) return WM_ENONFINITE;
    wm_wl_kinematics_(m, y, &k);
    /* the partials in J's first rows and the works' rows, then J: the slider's row, the
       accelerations' (M^-1 K, M^-1 C, M^-1 Qu), the positions' */
    wm_wl_force_partials_(s, &k, t, y, J);
    for (i = WM_WL_SLIDER * n; i < WM_WL_WORK_HIP * n; ++i) J[i] = WM_R(0.0);
    for (j = 0; j < nq; ++j) J[WM_WL_SLIDER * n + WM_WL_X + j] = J[WM_WL_PDU_ + j] / m->rail_damping;
    J[WM_WL_SLIDER * n + WM_WL_SLIDER] = J[WM_WL_PDUU_] / m->rail_damping;
    wm_mb_mass_matrix(&k.mb, k.f, M);
    if (wm_lu_factor_(M, WM_CAST(size_t, nq), piv) != WM_OK) return WM_ESINGULAR;
    for (j = 0; j <= 2 * nq; ++j) {
        const int to = j < nq ? WM_WL_X + j : j < 2 * nq ? WM_WL_VX + (j - nq) : WM_WL_SLIDER;
        for (i = 0; i < nq; ++i)
            col[i] = j < nq ? J[WM_WL_PK_ + i * nq + j]
                     : j < 2 * nq ? J[WM_WL_PC_ + i * nq + (j - nq)] : J[WM_WL_PQU_ + i];
        wm_lu_solve_(M, WM_CAST(size_t, nq), piv, col);
        for (i = 0; i < nq; ++i) J[(WM_WL_VX + i) * n + to] = col[i];
    }
    for (i = 0; i < WM_WL_SLIDER * n; ++i) J[i] = WM_R(0.0);
    for (i = 0; i < nq; ++i) J[(WM_WL_X + i) * n + WM_WL_VX + i] = WM_R(1.0);
    if (dfdt) { /* the inputs' time derivative: the hip's reference and the sound leg's force */
        const wm_real dt = WM_R(1e-4);
        wm_real r1, rr1, r0, rr0;

        wm_vec2 f1, f0;
        s->input(s->input_ctx, t + dt, &r1, &rr1, &f1);
        s->input(s->input_ctx, t - dt, &r0, &rr0, &f0);
        for (i = 0; i < n; ++i) dfdt[i] = WM_R(0.0);
        for (i = 0; i < nq; ++i) col[i] = WM_R(0.0);
        col[WM_WL_Q_THIGH] = (wm_pd_torque(&m->hip_pd, r1, rr1, y[WM_WL_THIGH], y[WM_WL_W_THIGH]).f -
                              wm_pd_torque(&m->hip_pd, r0, rr0, y[WM_WL_THIGH], y[WM_WL_W_THIGH]).f) /
                             (WM_R(2.0) * dt);
        f1 = wm_wl_sound_(s, t + dt, y, f1, NULL); /* the regulator moves with the input and the path */
        f0 = wm_wl_sound_(s, t - dt, y, f0, NULL);
        col[WM_WL_Q_X] = (f1.x - f0.x) / (WM_R(2.0) * dt);
        col[WM_WL_Q_Z] = (f1.z - f0.z) / (WM_R(2.0) * dt);
        wm_lu_solve_(M, WM_CAST(size_t, nq), piv, col);
        for (i = 0; i < nq; ++i) dfdt[WM_WL_VX + i] = col[i];
    }
    for (i = 0; i < n * n; ++i)
        if (!wm_isfinite(J[i])) return WM_ERANGE;
    return WM_OK;
}

/* Guards: each changes sign where a law switches branch or a mode must be re-evaluated. */

/* prod (u - r_i) over the distinct roots r_i: a guard with a simple root at each of them
   (a repeated root would touch zero without changing sign, and no event would fire). */
static inline wm_real wm_wl_distinct_product_(wm_real u, const wm_real *roots, int n)
{
    wm_real p = WM_R(1.0);
    int i, j;
    for (i = 0; i < n; ++i) {
        int repeated = 0;
        for (j = 0; j < i; ++j) repeated |= wm_exactly_(roots[j], roots[i]);
        if (!repeated) p *= u - roots[i];
    }
    return p;
}
/* The ground of a guard's state (the heel and toe guards need only this). */
static inline wm_walkmech_contact wm_wl_ground_at_(const wm_walkmech_leg_t *m, const wm_real *y)
{
    wm_wl_kin_ k;
    wm_wl_kinematics_(m, y, &k);
    return wm_wl_ground_(m, &k, y);
}
/* C2's force in a state (the tension guard and the mode update need only this). */
static inline wm_force wm_wl_c2_at_(const wm_walkmech_leg_t *m, const wm_real *y, wm_real *x)
{
    wm_wl_kin_ k;
    wm_vec2 dir, rail;
    wm_wl_kinematics_(m, y, &k);
    return wm_wl_c2_(m, &k, y, x, &dir, &rail, NULL);
}
static inline wm_real wm_wl_g_heel_(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    return wm_wl_ground_at_((WM_CAST(const wm_walkmech_sim *, ctx))->model, y).heel_d;
}
static inline wm_real wm_wl_g_toe_(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    return wm_wl_ground_at_((WM_CAST(const wm_walkmech_sim *, ctx))->model, y).toe_d;
}
static inline wm_real wm_wl_g_knee_(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)ctx;
    return y[WM_WL_THIGH] - y[WM_WL_SHANK]; /* the hyperextension stop at 0 */
}
static inline wm_real wm_wl_g_ankle_(wm_real t, const wm_real *y, void *ctx)
{
    const wm_limit_t *a = &WM_CAST(const wm_walkmech_sim *, ctx)->model->ankle_stop;
    const wm_real roots[3] = {a->lo, a->hi, WM_R(0.0)}; /* the stops, and C3's onset */
    (void)t;
    return wm_wl_distinct_product_(y[WM_WL_FOOT] - y[WM_WL_SHANK], roots, 3);
}
static inline wm_real wm_wl_g_slider_(wm_real t, const wm_real *y, void *ctx)
{
    const wm_walkmech_sim *s = WM_CAST(const wm_walkmech_sim *, ctx);
    wm_real roots[4];
    (void)t;
    /* the bounds of the mode and the latch regions' edges; a latched bound coincides with an
       edge, and a repeated factor would make a double root that never changes sign */
    wm_walkmech_slider_bounds(&s->model->dev, s->mode.slider, &roots[0], &roots[1]);
    roots[2] = s->model->dev.slider_back_inner;
    roots[3] = s->model->dev.slider_front_inner;
    return wm_wl_distinct_product_(y[WM_WL_SLIDER], roots, 4);
}
static inline wm_real wm_wl_g_cl_(wm_real t, const wm_real *y, void *ctx)
{
    const wm_walkmech_leg_t *m = (WM_CAST(const wm_walkmech_sim *, ctx))->model;
    wm_real ph;
    /* the device's trigger: the heel's and toe's guards see the contacts, this one the ankle
       passing neutral (wm_walkmech_cl_trigger) */
    if (!m->dev.cl_by_clock) return y[WM_WL_FOOT] - y[WM_WL_SHANK];
    ph = wm_wl_phase_(m, t);
    return (ph - m->dev.cl_on) * (m->dev.cl_off - ph);
}
static inline wm_real wm_wl_g_release_(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    return y[WM_WL_FOOT] - y[WM_WL_SHANK] - (WM_CAST(const wm_walkmech_sim *, ctx))->model->dev.release_ankle;
}
static inline wm_real wm_wl_g_pull_(wm_real t, const wm_real *y, void *ctx)
{
    wm_real x;
    (void)t;
    return wm_wl_c2_at_((WM_CAST(const wm_walkmech_sim *, ctx))->model, y, &x).f;
}

static inline wm_real wm_wl_g_added_knee_(wm_real t, const wm_real *y, void *ctx)
{
    const wm_knee_t *k = (WM_CAST(const wm_walkmech_sim *, ctx))->knee;
    wm_real roots[2];
    int n = 0;
    (void)t;
    if (!k) return WM_R(1.0); /* no sim knee: never crosses */
    if (k->stop.has_lo) roots[n++] = k->stop.lo;
    if (k->stop.has_hi) roots[n++] = k->stop.hi;
    return wm_wl_distinct_product_(y[WM_WL_THIGH] - y[WM_WL_SHANK], roots, n);
}

WM_API int wm_walkmech_leg_guards(const wm_guard_fn **guards)
{
    static const wm_guard_fn list[9] = {wm_wl_g_heel_,  wm_wl_g_toe_,    wm_wl_g_knee_,
                                        wm_wl_g_ankle_, wm_wl_g_slider_, wm_wl_g_cl_,
                                        wm_wl_g_release_, wm_wl_g_pull_, wm_wl_g_added_knee_};
    if (guards) *guards = list;
    return 9;
}

WM_API wm_real wm_walkmech_leg_update_mode(wm_walkmech_sim *s, wm_real t, const wm_real *y)
{
    const wm_walkmech_leg_t *m = s && y ? s->model : NULL;
    wm_real knee, ankle, released, x;
    int pulling, engage;
    if (!m) return WM_R(0.0); /* no sim, model or state: nothing to switch */
    knee = y[WM_WL_THIGH] - y[WM_WL_SHANK];
    ankle = y[WM_WL_FOOT] - y[WM_WL_SHANK];
    pulling = wm_wl_c2_at_(m, y, &x).f > WM_R(0.0);
    if (m->dev.cl_by_clock) {
        engage = wm_walkmech_cl_window(&m->dev, wm_wl_phase_(m, t));
    } else {
        const wm_walkmech_contact g = wm_wl_ground_at_(m, y);
        engage = wm_walkmech_cl_trigger(&s->mode.cl, g.heel_d > WM_R(0.0), g.toe_d > WM_R(0.0), ankle);
    }
    released = wm_walkmech_cl_set(&m->dev, &s->mode.cl, engage, knee, ankle);
    s->mode.slider = wm_walkmech_slider_logic(&m->dev, ankle, pulling, y[WM_WL_SLIDER]);
    if (s->knee) {
        wm_real dy[WM_WL_N];
        wm_walkmech_leg_out o;
        if (wm_walkmech_leg_eval(s, t, y, dy, &o) == WM_OK)
            wm_knee_update(s->knee, &s->knee_state, o.knee, o.knee_rate, o.tau_rest);
    }
    return released;
}

WM_API wm_real wm_walkmech_leg_energy(const wm_walkmech_sim *s, const wm_real *y)
{
    const wm_walkmech_leg_t *m = s && y ? s->model : NULL;
    wm_vec2 dir, rail;
    wm_real c3_energy, x, knee, ankle;
    wm_wl_kin_ k;
    if (!m) return WM_R(0.0); /* no sim, model or state */
    knee = y[WM_WL_THIGH] - y[WM_WL_SHANK];
    ankle = y[WM_WL_FOOT] - y[WM_WL_SHANK];
    wm_wl_kinematics_(m, y, &k);
    (void)wm_walkmech_c3(&m->dev, m->dev.c3_lever * ankle, &c3_energy);
    (void)wm_wl_c2_(m, &k, y, &x, &dir, &rail, NULL);
    /* the multibody's energy holds the hip's mass (folded into the thigh's frame) */
    return wm_mb_energy(&k.mb, k.f) + wm_walkmech_c2_energy(&m->dev, x) + c3_energy +
           wm_walkmech_cl_torques(&m->dev, &s->mode.cl, knee, ankle, NULL, NULL);
}


/* ---- the muscle-reflex walker ---- */
WM_API const char *wm_walker_muscle_name(int i)
{
    static const char *const names[WM_WALKER_MUSCLES] = {"SOL", "TA", "GAS", "VAS", "HAM", "GLU", "HFL"};
    return i >= 0 && i < WM_WALKER_MUSCLES ? names[i] : "?";
}

/* ---- the published model ---- */
WM_API wm_status wm_walker_default(wm_walker_t *w)
{
    /* Geyer's nms_model_MechInit (docs/readings.md): F_max N, v_max l_opt/s, l_opt m, l_slack m;
       the fast-twitch share for Umberger's model from Timmers Table C-3 (the same muscles). */
    static const wm_real mtu[WM_WALKER_MUSCLES][5] = {
        {WM_R(4000.0), WM_R(6.0), WM_R(0.04), WM_R(0.26), WM_R(11.0)},    /* SOL */
        {WM_R(800.0), WM_R(12.0), WM_R(0.06), WM_R(0.24), WM_R(26.6)},  /* TA */
        {WM_R(1500.0), WM_R(12.0), WM_R(0.05), WM_R(0.40), WM_R(49.0)},   /* GAS */
        {WM_R(6000.0), WM_R(12.0), WM_R(0.08), WM_R(0.23), WM_R(56.3)}, /* VAS */
        {WM_R(3000.0), WM_R(12.0), WM_R(0.10), WM_R(0.31), WM_R(65.6)}, /* HAM */
        {WM_R(1500.0), WM_R(12.0), WM_R(0.11), WM_R(0.13), WM_R(47.6)}, /* GLU */
        {WM_R(2000.0), WM_R(12.0), WM_R(0.11), WM_R(0.10), WM_R(50.8)}  /* HFL */
    };
    wm_real bw;
    int i, leg;
    if (!w) return WM_EINVAL;
    w->body = wm_biped_default();
    /* Geyer's segments (nms_model_MechInit), inertias about the centre of mass */
    w->body.hat.mass = WM_R(53.5);
    w->body.hat.inertia = WM_R(3.0);
    w->body.hat.com = wm_vec2_make(WM_R(0.0), WM_R(0.35));
    w->body.hat.distal = wm_vec2_make(WM_R(0.0), WM_R(0.8));
    for (leg = 0; leg < 2; ++leg) {
        w->body.thigh[leg].mass = WM_R(8.5);
        w->body.thigh[leg].inertia = WM_R(0.15);
        w->body.thigh[leg].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
        w->body.thigh[leg].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.5));
        w->body.shank[leg].mass = WM_R(3.5);
        w->body.shank[leg].inertia = WM_R(0.05);
        w->body.shank[leg].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
        w->body.shank[leg].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.5));
        w->body.foot[leg].mass = WM_R(1.25);
        w->body.foot[leg].inertia = WM_R(0.005);
        w->body.foot[leg].com = wm_vec2_make(WM_R(0.02), WM_R(0.0)); /* 0.14 m from the ball */
        w->body.foot[leg].distal = wm_vec2_make(WM_R(0.16), WM_R(0.0));
    }
    w->body.n_contacts = 2;
    w->body.contact[0] = wm_vec2_make(WM_R(-0.04), WM_R(0.0)); /* heel */
    w->body.contact[1] = wm_vec2_make(WM_R(0.16), WM_R(0.0));  /* ball */
    bw = WM_R(80.0) * w->body.gravity;
    w->body.ground.k = bw / WM_R(0.01);                /* Geyer: BW per cm */
    w->body.ground.n = WM_R(1.0);
    w->body.ground.lambda = w->body.ground.k / WM_R(0.03); /* Geyer: (1 + d'/0.03 m/s) */
    w->body.mu = WM_R(0.8);
    /* his two-state tangential law: slide at 0.8 N, stick below 0.01 m/s on a spring of BW per
       10 cm relaxing at 0.03 m/s, slide again above 0.9 N (nms_model_MechInit) */
    w->body.friction = WM_BIPED_FRICTION_GEYER;
    w->body.k_tangent = bw / WM_R(0.1);
    /* Geyer's soft stops (his "overextension joint limit": tau = c dphi (1 + dphi'/w_max),
       c = 0.3 N m/deg, w_max = 1 deg/s) at his limits: knee 5 deg of flexion, ankle -40 .. 20
       deg of dorsiflexion (70 .. 130 deg), hip 50 deg of extension (230 deg). The law is
       Hunt-Crossley's with n = 1 on the penetration: wm_walker_stop_torque_. The biped's own
       limits stay off. */
    w->stop_k = WM_R(0.3) / WM_DEG;
    w->stop_lambda = w->stop_k / WM_DEG; /* c / w_max */
    w->stop_lo[0] = WM_R(-50.0) * WM_DEG;
    w->stop_hi[0] = WM_R(1e3);
    w->stop_lo[1] = WM_R(5.0) * WM_DEG;
    w->stop_hi[1] = WM_R(1e3);
    w->stop_lo[2] = WM_R(-40.0) * WM_DEG;
    w->stop_hi[2] = WM_R(20.0) * WM_DEG;
    for (i = 0; i < WM_WALKER_MUSCLES; ++i) {
        w->muscle[0][i].f_max = mtu[i][0];
        w->muscle[0][i].v_max = mtu[i][1];
        w->muscle[0][i].l_opt = mtu[i][2];
        w->muscle[0][i].l_slack = mtu[i][3];
        w->muscle[0][i].ft_pct = mtu[i][4];
        /* every joint unspanned (WM_ARM_NONE is 0), its fields 0: the check reads them all */
        wm_bodies_zero_(&w->geometry[0][i], sizeof w->geometry[0][i]);
        w->present[0][i] = w->present[1][i] = 1;
    }
    {
        /* Geyer's attachments as his nms_model_MechInit prints them: r0 (m), phi_max and
           phi_ref in his internal angles (deg: ankle 90 neutral, knee and hip 180 straight,
           each growing in plantarflexion, extension and extension), rho, and his sign s (the
           length l = l_opt + l_slack + s rho r0 [sin(phi - phi_max) - sin(phi_ref - phi_max)],
           or s rho r0 (phi - phi_ref) at the hip's constant arms; facts in docs/readings.md).
           Converted once to the library's angles (walkmech.h: hip flexion, knee flexion, ankle
           dorsiflexion): phi = c - phi_Geyer with c = 90 deg at the ankle and 180 deg at the
           knee and hip, so sin(phi_Geyer - phi_max) turns sign and d = -s. His arm
           r0 cos(phi - phi_max) is the library's variable arm with r_min = r0 cos 1 at
           phi_min = phi_max - 1 rad (its shape factor -1: the cosine is even). */
        static const struct { int m, j, variable; wm_real r0, max_deg, ref_deg, rho; int s; } a[] = {
            {WM_REFLEX_SOL, WM_JOINT_ANKLE, 1, WM_R(0.05), WM_R(110.0), WM_R(80.0), WM_R(0.5), -1},
            {WM_REFLEX_TA, WM_JOINT_ANKLE, 1, WM_R(0.04), WM_R(80.0), WM_R(110.0), WM_R(0.7), +1},
            {WM_REFLEX_GAS, WM_JOINT_ANKLE, 1, WM_R(0.05), WM_R(110.0), WM_R(80.0), WM_R(0.7), -1},
            {WM_REFLEX_GAS, WM_JOINT_KNEE, 1, WM_R(0.05), WM_R(140.0), WM_R(165.0), WM_R(0.7), +1},
            {WM_REFLEX_VAS, WM_JOINT_KNEE, 1, WM_R(0.06), WM_R(165.0), WM_R(125.0), WM_R(0.7), -1},
            {WM_REFLEX_HAM, WM_JOINT_KNEE, 1, WM_R(0.05), WM_R(180.0), WM_R(180.0), WM_R(0.7), +1},
            {WM_REFLEX_HAM, WM_JOINT_HIP, 0, WM_R(0.08), WM_R(180.0), WM_R(155.0), WM_R(0.7), -1},
            {WM_REFLEX_GLU, WM_JOINT_HIP, 0, WM_R(0.10), WM_R(180.0), WM_R(150.0), WM_R(0.5), -1},
            {WM_REFLEX_HFL, WM_JOINT_HIP, 0, WM_R(0.10), WM_R(180.0), WM_R(180.0), WM_R(0.5), +1}};
        for (i = 0; i < WM_CAST(int, sizeof a / sizeof a[0]); ++i) {
            wm_muscle_arm_t *j = &w->geometry[0][a[i].m].joint[a[i].j];
            const wm_real c = a[i].j == WM_JOINT_ANKLE ? WM_R(90.0) : WM_R(180.0);
            j->kind = a[i].variable ? WM_ARM_VARIABLE : WM_ARM_CONSTANT;
            j->r0 = a[i].r0;
            j->r_max = a[i].r0;
            j->r_min = a[i].r0 * wm_cos(WM_R(1.0));
            j->phi_max = (c - a[i].max_deg) * WM_DEG;
            j->phi_min = j->phi_max - WM_R(1.0);
            j->phi_ref = (c - a[i].ref_deg) * WM_DEG;
            j->rho = a[i].rho;
            j->d = -a[i].s;
        }
    }
    w->shape = wm_muscle_shape_default();
    w->metabolic = wm_metabolic_default();
    for (i = 0; i < WM_WALKER_MUSCLES; ++i) { /* the left leg as the right */
        w->muscle[1][i] = w->muscle[0][i];
        w->geometry[1][i] = w->geometry[0][i];
    }
    w->reflex[0] = w->reflex[1] = wm_reflex_default();
    w->knee_kind = WM_WALKER_KNEE_INTACT;
    w->knee = wm_knee_default(WM_KNEE_3R60);
    w->knee.stop.has_lo = w->knee.stop.has_hi = 0; /* the stops are the walker's switch's */
    w->ankle_k[0] = w->ankle_k[1] = w->ankle_c[0] = w->ankle_c[1] = WM_R(0.0);
    w->amputee = 0;
    /* nms_model_MechInit: 1.3 m/s; stance leg hip 175, knee 175, ankle 85 deg (5 deg of hip
       flexion, 5 of knee flexion, 5 of dorsiflexion); swing leg 140, 175, 90 deg */
    w->pose.speed = WM_R(1.3);
    w->pose.stance[0] = WM_R(5.0) * WM_DEG;
    w->pose.stance[1] = WM_R(5.0) * WM_DEG;
    w->pose.stance[2] = WM_R(5.0) * WM_DEG;
    w->pose.swing[0] = WM_R(40.0) * WM_DEG;
    w->pose.swing[1] = WM_R(5.0) * WM_DEG;
    w->pose.swing[2] = WM_R(0.0);
    w->pose.trunk = WM_R(0.0);
    w->geyer_torque = 1;
    w->control_dt = WM_R(0.001);
    /* RK4 at 20 us: Geyer's ground law F = k d (1 + d'/0.03 m/s) damps a contact point with
       c = k d / 0.03 m/s (9.4 kN s/m at a ball's 3.6 mm), and on the foot's small effective
       mass at the ball (about 0.2 kg) that is a pole near -5e4 1/s: RK4 is stable only for h
       below about 50 us. At 0.1 ms the stance foot chattered on and off the ground every
       millisecond; from 30 us down the runs agree (docs/readings.md) */
    w->h = WM_R(2e-5);
    w->ros2 = 0;                   /* RK4 (Geyer's configuration) */
    w->jac_reuse = 16;             /* our choice: measured, docs/readings.md */
    w->load_grf = 0;
    w->seeded_delays = 0;
    w->rolling_start = 0;
    w->fall_height = WM_R(0.6);
    w->fly_height = WM_R(1.3);
    w->v_ref = WM_R(1.2);
    w->stand.kp = WM_R(0.0);
    w->stand.kd = WM_R(8.0);
    w->stand.x0 = WM_R(0.03);
    w->stand.delay = WM_R(0.02);
    w->cmg.on = 0;
    w->cmg.cmg = wm_cmg_default();
    w->cmg.gains = wm_cmg_gains_default();
    w->cmg.trip = wm_trip_default();
    w->cmg.fall_control = 1;
    w->cmg.fall_time = WM_R(0.5);
    w->cmg.substeps = 10;
    w->cmg.y_right = 0;
    w->obstacle.x = w->obstacle.width = w->obstacle.height = WM_R(0.0);
    w->obstacle.feet = 3;
    { /* WalkMECH off, its fields the device's defaults (checked whether on or not); C2 at rest
         on the walker's right thigh and shank: wm_walker_use_walkmech sets them for a leg */
        wm_walker_walkmech_t *d = &w->walkmech;
        wm_real c2_x_rest;
        d->on = 0;
        wm_walkmech_device_default_(&d->dev, &d->c2_top, &c2_x_rest, &d->rail_z, &d->rail_damping, &d->rail_stop_k,
                                    &d->knee_stop, &d->ankle_stop);
        d->c2_top.z += w->body.thigh[0].distal.z + WM_R(0.44); /* the same height above the knee */
        d->c2_rest = wm_c2_rest_rule_(d->c2_top, d->dev.slider_back_inner,
                                      w->body.thigh[0].distal.z + w->body.shank[0].distal.z + d->rail_z) - c2_x_rest;
    }
    return WM_OK;
}

WM_API wm_status wm_walker_use_walkmech(wm_walker_t *w, const wm_walkmech_leg_t *leg)
{
    wm_walker_walkmech_t *d;
    wm_status st;
    wm_real rest_leg, rest_walker;
    if (!w || !leg) return WM_EINVAL;
    if (!w->amputee || w->cmg.on) return WM_EDOMAIN; /* the CMG is the 3R60 shank's */
    if ((st = wm_walkmech_leg_check(leg)) != WM_OK) return st;
    if (!(leg->leg.seg[1].distal.z < WM_R(0.0))) return WM_EDOMAIN; /* a shank that hangs down */
    d = &w->walkmech;
    d->on = 1;
    d->dev = leg->dev;
    d->dev.cl_by_clock = 0; /* the walker has no stride clock: the device's own trigger */
    d->rail_z = leg->rail_z;
    d->rail_damping = leg->rail_damping;
    d->rail_stop_k = leg->rail_stop_k;
    d->knee_stop = leg->knee_stop;
    d->ankle_stop = leg->ankle_stop;
    /* the device's segments below the knee, on the walker's shank length; its alignment */
    w->body.shank[0].mass = leg->leg.seg[1].mass;
    w->body.shank[0].inertia = leg->leg.seg[1].inertia;
    w->body.shank[0].com = wm_vec2_make(leg->leg.seg[1].com.x,
                                        leg->leg.seg[1].com.z * w->body.shank[0].distal.z / leg->leg.seg[1].distal.z);
    w->body.shank[0].distal.x = leg->leg.seg[1].distal.x;
    w->body.foot[0].mass = leg->leg.seg[2].mass;
    w->body.foot[0].inertia = leg->leg.seg[2].inertia;
    /* C2's top where it is relative to the knee; its rest length with the leg's extension at
       rest, on the walker's thigh and shank */
    d->c2_top = wm_vec2_add(wm_vec2_sub(leg->c2_top, leg->leg.seg[0].distal), w->body.thigh[0].distal);
    rest_leg = wm_walkmech_leg_c2_rest_length(leg);
    rest_walker = wm_c2_rest_rule_(d->c2_top, d->dev.slider_back_inner,
                                   w->body.thigh[0].distal.z + w->body.shank[0].distal.z + d->rail_z);
    d->c2_rest = leg->c2_rest - rest_leg + rest_walker;
    w->knee_kind = WM_WALKER_KNEE_WALKMECH;
    w->body.stance_joint = 0; /* the device's knee is one joint */
    w->ankle_k[0] = w->ankle_c[0] = WM_R(0.0); /* C3 and the device's stop are the ankle's */
    return WM_OK;
}

/* The 3R60's one-joint reduction (WM_WALKER_KNEE_3R60_SWITCH, a departure). The real knee
   flexes in stance about a second joint (sigma, its EBS: at most about 15 deg, resisted by the
   stance element, Timmers App. B) while its polycentric geometry keeps the knee joint extended;
   on the biped's one knee joint the walker switches: from a touchdown with the knee within
   the stance-flexion range until the foot lifts (`loaded`, set by wm_walker_run each control
   sample; a foot that lands with the knee flexed further buckles it) the knee's flexion is the
   stance flexion (wm_knee_stance_torque, the stance element) with a stop at 15 deg; in swing it is
   the knee's (wm_knee_torque, the swing element and friction). Both with stiff stops at 0 and
   140 deg (5000 N m/rad, 50 N m s/rad: our assumption; the library's default knee stop is the
   test platform's soft 0-70 deg limit). A user knee of the interface (WM_KNEE_USER). */
#define WM_WALKER_EBS_MAX (WM_R(15.0) * WM_DEG) /* the 3R60's stance flexion range (our reading) */

static inline wm_force wm_walker_3r60_torque_(void *ctx, wm_real kappa, wm_real kappa_dot)
{
    const wm_walker_3r60 *p = WM_CAST(const wm_walker_3r60 *, ctx);
    const wm_knee_state none = wm_knee_state_init();
    wm_force f;
    if (!p->loaded) return wm_knee_torque(p->r3r60, &none, kappa, kappa_dot, WM_R(0.0));
    f = wm_knee_stance_torque(p->r3r60, kappa, kappa_dot);
    if (kappa > WM_WALKER_EBS_MAX) { /* the end of the stance flexion */
        const wm_real stop = -WM_R(5000.0) * (kappa - WM_WALKER_EBS_MAX) - WM_R(50.0) * kappa_dot;
        if (stop < WM_R(0.0)) {
            f.f += stop;
            f.df_dx -= WM_R(5000.0);
            f.df_dv -= WM_R(50.0);
        }
    }
    return f;
}

/* The knee the biped sees for WM_WALKER_KNEE_3R60_SWITCH: a user knee of the interface over the
   model's 3R60 and the run's switch state p. */
static inline wm_knee_t wm_walker_knee_3r60_(wm_walker_3r60 *p)
{
    wm_knee_t k = wm_knee_default(WM_KNEE_USER);
    k.user = wm_walker_3r60_torque_;
    k.user_ctx = p;
    k.stop.has_lo = k.stop.has_hi = 1; /* our assumption: stiff stops at 0 and 140 deg */
    k.stop.lo = WM_R(0.0);
    k.stop.hi = WM_R(140.0) * WM_DEG;
    k.stop.k = WM_R(5000.0);
    k.stop.c = WM_R(50.0);
    return k;
}

/* The transfemoral amputee of Timmers's model on this body: the right leg prosthetic, its
   thigh the residual limb with the socket (Timmers Table A-1: 7.5 kg, 0.15 kg m^2; the knee
   axis kept 0.5 m below the hip, our assumption), the shank a pylon (0.2 kg, 0.002 kg m^2)
   carrying the 3R60 with both its joints (WM_WALKER_KNEE_3R60, Timmers App. B: the biped's
   stance joint on, its chassis wm_biped_default's, the stance element on sigma; the swing
   element and friction on the knee's joint with stiff stops at 0 and 140 deg, 5000 N m/rad
   and 50 N m s/rad, our assumption; set knee_kind to WM_WALKER_KNEE_INTERFACE, stance_joint
   to 0 and knee to any other knee), a prosthetic foot
   (0.55 kg) on a passive ankle of 400 N m/rad and 2 N m s/rad (our assumption: a stiff
   SACH-like foot); the residual hip keeps Timmers Table C-3's amputated-side HFL, GLU and HAM
   (mono-articular) with their Table C-2 attachments (his HAB and HAD act out of the plane,
   his mono-articular RF is left out with the vasti it replaces), the other four muscles
   gone. Its hip laws have their own gains (the p_* parameters), starting from the intact
   leg's. */
/* m: derived from Ottobock's static alignment of transfemoral prostheses (the load line about
   40 mm ahead of the knee's axis in standing: instructions for use of the 3R15 and 1E91 knees,
   L.A.S.A.R. Posture), the load line taken through the stance joint and the ankle; the 3R60's
   own linkage is not printed (docs/readings.md "The 3R60's two joints") */
#define WM_WALKER_KNEE_BEHIND WM_R(0.04)
WM_API wm_status wm_walker_amputee(wm_walker_t *w)
{
    static const wm_muscle_id amp[3] = {WM_MUSCLE_AMP_HAM, WM_MUSCLE_AMP_GLU, WM_MUSCLE_AMP_HFL};
    static const int slot[3] = {WM_REFLEX_HAM, WM_REFLEX_GLU, WM_REFLEX_HFL};
    int i;
    if (!w) return WM_EINVAL;
    w->body.thigh[0].mass = WM_R(7.5);
    w->body.thigh[0].inertia = WM_R(0.15);
    w->body.thigh[0].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
    w->body.shank[0].mass = WM_R(0.2);
    w->body.shank[0].inertia = WM_R(0.002);
    w->body.shank[0].com = wm_vec2_make(WM_R(0.0), WM_R(-0.25));
    /* the knee's axis 40 mm behind the stance joint's and the pylon leaning forward under it,
       the ankle under the stance joint: a knee aligned behind the load line, stable under
       load as the 3R60's polycentric linkage makes it (the linkage's geometry is not printed:
       the alignment rule above stands in for it) */
    w->body.chassis.distal = wm_vec2_make(-WM_WALKER_KNEE_BEHIND, WM_R(0.0));
    w->body.shank[0].distal = wm_vec2_make(WM_WALKER_KNEE_BEHIND, w->body.shank[0].distal.z);
    w->body.shank[0].com.x = WM_R(0.5) * WM_WALKER_KNEE_BEHIND;
    w->body.foot[0].mass = WM_R(0.55);
    w->body.foot[0].inertia = WM_R(0.0016667);
    for (i = 0; i < WM_WALKER_MUSCLES; ++i) w->present[0][i] = 0;
    for (i = 0; i < 3; ++i) {
        w->muscle[0][slot[i]] = *wm_muscle_params(amp[i]);
        w->geometry[0][slot[i]] = *wm_muscle_geometry(amp[i]);
        w->present[0][slot[i]] = 1;
    }
    w->knee = wm_knee_default(WM_KNEE_3R60);
    w->knee_kind = WM_WALKER_KNEE_3R60;
    (void)wm_walker_3r60_switch(w, 0);
    w->ankle_k[0] = WM_R(400.0);
    w->ankle_c[0] = WM_R(2.0);
    w->amputee = 1;
    return WM_OK;
}

WM_API wm_status wm_walker_3r60_switch(wm_walker_t *w, int on)
{
    if (!w) return WM_EINVAL;
    if (w->knee.kind != WM_KNEE_3R60 ||
        (w->knee_kind != WM_WALKER_KNEE_3R60 && w->knee_kind != WM_WALKER_KNEE_3R60_SWITCH))
        return WM_EDOMAIN;
    w->knee_kind = on ? WM_WALKER_KNEE_3R60_SWITCH : WM_WALKER_KNEE_3R60;
    w->body.stance_joint = on ? 0 : 1;
    /* the one joint has no offset: the pylon straight under the knee, as the sets found on
       the switch had it */
    w->body.shank[0].distal.x = on ? WM_R(0.0) : -w->body.chassis.distal.x;
    w->body.shank[0].com.x = WM_R(0.5) * w->body.shank[0].distal.x;
    /* the switch's own stops, or the knee joint's: at 0 and 140 deg (our assumption) */
    w->knee.stop.has_lo = w->knee.stop.has_hi = on ? 0 : 1;
    w->knee.stop.lo = WM_R(0.0);
    w->knee.stop.hi = WM_R(140.0) * WM_DEG;
    w->knee.stop.k = WM_R(5000.0);
    w->knee.stop.c = WM_R(50.0);
    return WM_OK;
}

/* The CMG in the prosthetic shank (Timmers sec II-E: 1 kg, 80 mm, 2100 rad/s, 0.05 m below
   the shank's centre of mass): its mass and its inertia about the lateral axis at gamma0
   (D-4: I_ss sin^2 gamma0 + I_tt cos^2 gamma0, as cmg_shank.c) join the prosthetic shank
   (the CMG's mass and inertia, D-1 and D-4). The gimbal is integrated beside the body (10 RK4
   steps a walker step: its rate loop's pole, -k_p / I_gg = -3.3e4 1/s, and the stance loop's,
   -k_d0 / I_gg = -6.6e4 1/s, need steps under 42 us), with the shank's rate held over each
   walker step, and the body gets the mean AP torque of the step (the y momentum the flywheel
   gave up: exact). The trip detector, armed while the intact foot is off the ground,
   has a threshold of 50 m/s^2 (our choice, measured on this walker: docs/readings.md;
   Timmers's parameter file has 2000 for his model).
   Only for an amputee walker (wm_walker_check). */
WM_API wm_status wm_walker_add_cmg(wm_walker_t *w)
{
    wm_segment_t *sh;
    wm_real I[9], m1, m2, z1, z2, z;
    wm_status st;
    if (!w) return WM_EINVAL;
    if ((st = wm_cmg_check(&w->cmg.cmg)) != WM_OK) return st;
    sh = &w->body.shank[0];
    m1 = sh->mass;
    z1 = sh->com.z;
    if (!wm_isfinite(m1) || !wm_isfinite(z1) || !wm_isfinite(sh->inertia)) return WM_ENONFINITE;
    if (!(m1 > WM_R(0.0))) return WM_EDOMAIN;
    w->cmg.on = 1;
    w->cmg.trip.threshold = WM_R(50.0);
    m2 = w->cmg.cmg.mass;
    z2 = z1 - w->cmg.cmg.d_below_com;
    wm_cmg_inertia_matrix(&w->cmg.cmg, w->cmg.cmg.gamma0, I);
    z = (m1 * z1 + m2 * z2) / (m1 + m2);
    sh->inertia += m1 * (z1 - z) * (z1 - z) + m2 * (z2 - z) * (z2 - z) + I[4]; /* parallel axes */
    sh->mass = m1 + m2;
    sh->com.z = z;
    return WM_OK;
}

/* A delay line holds `delay` at the sample time dt (wm_delay_init's own test). */
static inline int wm_walker_delay_fits_(wm_real delay, wm_real dt)
{
    return delay / dt <= WM_CAST(wm_real, WM_DELAY_MAX_SAMPLES - 2);
}

WM_API wm_status wm_walker_check(const wm_walker_t *w)
{
    wm_status st;
    int i;
    if (!w) return WM_EINVAL;
    if ((st = wm_biped_check(&w->body)) != WM_OK) return st;
    if ((st = wm_muscle_shape_check(&w->shape)) != WM_OK) return st;
    if ((st = wm_metabolic_check(&w->metabolic)) != WM_OK) return st;
    for (i = 0; i < 2 * WM_WALKER_MUSCLES; ++i) { /* an absent muscle's too (it keeps the intact one's) */
        const int leg = i / WM_WALKER_MUSCLES, m = i % WM_WALKER_MUSCLES;
        if ((st = wm_muscle_check(&w->muscle[leg][m])) != WM_OK) return st;
        if ((st = wm_muscle_geometry_check(&w->geometry[leg][m])) != WM_OK) return st;
    }
    for (i = 0; i < 2; ++i) {
        if ((st = wm_reflex_check(&w->reflex[i])) != WM_OK) return st;
        if (!wm_isfinite(w->ankle_k[i]) || !wm_isfinite(w->ankle_c[i])) return WM_ENONFINITE;
        if (w->ankle_k[i] < WM_R(0.0) || w->ankle_c[i] < WM_R(0.0)) return WM_EDOMAIN;
    }
    if (WM_CAST(unsigned, w->knee_kind) > WM_CAST(unsigned, WM_WALKER_KNEE_3R60_SWITCH)) return WM_EDOMAIN;
    /* WalkMECH, checked whether on or not */
    if ((st = wm_walkmech_check(&w->walkmech.dev)) != WM_OK) return st;
    if ((st = wm_limit_check(&w->walkmech.knee_stop)) != WM_OK) return st;
    if ((st = wm_limit_check(&w->walkmech.ankle_stop)) != WM_OK) return st;
    if (!wm_isfinite(w->walkmech.c2_top.x) || !wm_isfinite(w->walkmech.c2_top.z) ||
        !wm_isfinite(w->walkmech.rail_z) || !wm_isfinite(w->walkmech.c2_rest) ||
        !wm_isfinite(w->walkmech.rail_damping) || !wm_isfinite(w->walkmech.rail_stop_k))
        return WM_ENONFINITE;
    if (!(w->walkmech.c2_rest > WM_R(0.0)) || !(w->walkmech.rail_damping > WM_R(0.0)) ||
        w->walkmech.rail_stop_k < WM_R(0.0) || (w->walkmech.on != 0 && w->walkmech.on != 1) ||
        (w->walkmech.on != (w->knee_kind == WM_WALKER_KNEE_WALKMECH)) ||
        (w->walkmech.on && (!w->amputee || w->cmg.on || w->walkmech.dev.cl_by_clock)))
        return WM_EDOMAIN;
    if ((st = wm_knee_check(&w->knee)) != WM_OK) return st;
    if ((w->load_grf != 0 && w->load_grf != 1) || (w->geyer_torque != 0 && w->geyer_torque != 1) ||
        (w->seeded_delays != 0 && w->seeded_delays != 1) || (w->rolling_start != 0 && w->rolling_start != 1) ||
        (w->ros2 != 0 && w->ros2 != 1) || w->jac_reuse < 1 || w->jac_reuse > 1000)
        return WM_EDOMAIN;
    if ((w->knee_kind == WM_WALKER_KNEE_3R60 || w->knee_kind == WM_WALKER_KNEE_3R60_SWITCH) &&
        w->knee.kind != WM_KNEE_3R60)
        return WM_EDOMAIN;
    /* the stance joint is the two-joint 3R60's, or a knee of the interface's */
    if (w->body.stance_joint != (w->knee_kind == WM_WALKER_KNEE_3R60) &&
        !(w->knee_kind == WM_WALKER_KNEE_INTERFACE && w->body.stance_joint == 1))
        return WM_EDOMAIN;
    if (!wm_isfinite(w->pose.speed) || !wm_isfinite(w->pose.trunk) || !wm_isfinite(w->control_dt) ||
        !wm_isfinite(w->h) || !wm_isfinite(w->fall_height) || !wm_isfinite(w->fly_height) ||
        !wm_isfinite(w->v_ref))
        return WM_ENONFINITE;
    for (i = 0; i < 3; ++i)
        if (!wm_isfinite(w->pose.stance[i]) || !wm_isfinite(w->pose.swing[i]) ||
            !wm_isfinite(w->stop_lo[i]) || !wm_isfinite(w->stop_hi[i]))
            return WM_ENONFINITE;
    if (!wm_isfinite(w->stop_k) || !wm_isfinite(w->stop_lambda)) return WM_ENONFINITE;
    if (w->stop_k < WM_R(0.0) || w->stop_lambda < WM_R(0.0) || !(w->fly_height > w->fall_height))
        return WM_EDOMAIN;
    if (!(w->h >= WM_R(1e-6)) || !(w->control_dt >= w->h) || w->control_dt > WM_R(0.002))
        return WM_EDOMAIN;
    if (!wm_isfinite(w->stand.kp) || !wm_isfinite(w->stand.kd) || !wm_isfinite(w->stand.x0) ||
        !wm_isfinite(w->stand.delay))
        return WM_ENONFINITE;
    if (w->stand.kp < WM_R(0.0) || w->stand.kd < WM_R(0.0) || w->stand.delay < WM_R(0.0) ||
        !wm_walker_delay_fits_(w->stand.delay, w->control_dt))
        return WM_EDOMAIN;
    for (i = 0; i < 2; ++i) /* the reflexes' delay lines hold their delays at control_dt */
        if (!wm_walker_delay_fits_(w->reflex[i].delay_long, w->control_dt) ||
            !wm_walker_delay_fits_(w->reflex[i].delay_mid, w->control_dt) ||
            !wm_walker_delay_fits_(w->reflex[i].delay_short, w->control_dt))
            return WM_EDOMAIN;
    /* the CMG and the obstacle, checked whether on or not */
    if ((st = wm_cmg_check(&w->cmg.cmg)) != WM_OK || (st = wm_cmg_gains_check(&w->cmg.gains)) != WM_OK ||
        (st = wm_trip_check(&w->cmg.trip)) != WM_OK)
        return st;
    if (!wm_isfinite(w->cmg.fall_time) || !wm_isfinite(w->obstacle.x) || !wm_isfinite(w->obstacle.width) ||
        !wm_isfinite(w->obstacle.height))
        return WM_ENONFINITE;
    if (w->cmg.fall_time < WM_R(0.0) || w->cmg.substeps < 1 || w->cmg.substeps > 1000 ||
        (w->cmg.y_right != 0 && w->cmg.y_right != 1) ||
        w->obstacle.width < WM_R(0.0) || w->obstacle.height < WM_R(0.0) || w->obstacle.feet < 0 ||
        w->obstacle.feet > 3 || (w->cmg.on && !w->amputee))
        return WM_EDOMAIN;
    if (w->cmg.on && wm_fabs(w->cmg.trip.fs * w->control_dt - WM_R(1.0)) > WM_R(1e-3))
        return WM_EDOMAIN; /* the detector samples at the controller's rate */
    return WM_OK;
}

WM_API int wm_walker_params_count(const wm_walker_t *w)
{
    return !w ? 0 : w->amputee ? WM_WALKER_PARAMS_MAX : WM_WALKER_PARAMS;
}

/* Parameter i's place in the walker: the left leg's reflex (the shared gains), the pose, the
   right leg's hip laws (an amputee's p_*). */
#define WM_WALKER_AT_(f) offsetof(wm_walker_t, f)
static inline size_t wm_walker_param_offset_(int i)
{
    static const size_t off[WM_WALKER_PARAMS_MAX] = {
        WM_WALKER_AT_(reflex[1].s0), WM_WALKER_AT_(reflex[1].g_sol), WM_WALKER_AT_(reflex[1].g_solta),
        WM_WALKER_AT_(reflex[1].g_ta), WM_WALKER_AT_(reflex[1].loff_ta), WM_WALKER_AT_(reflex[1].g_gas),
        WM_WALKER_AT_(reflex[1].g_vas), WM_WALKER_AT_(reflex[1].s0_vas), WM_WALKER_AT_(reflex[1].k_phi),
        WM_WALKER_AT_(reflex[1].phi_off), WM_WALKER_AT_(reflex[1].kp), WM_WALKER_AT_(reflex[1].kd),
        WM_WALKER_AT_(reflex[1].s0_bal), WM_WALKER_AT_(reflex[1].theta_ref), WM_WALKER_AT_(reflex[1].k_glu),
        WM_WALKER_AT_(reflex[1].delta_s), WM_WALKER_AT_(reflex[1].g_hfl), WM_WALKER_AT_(reflex[1].loff_hfl),
        WM_WALKER_AT_(reflex[1].g_hamhfl), WM_WALKER_AT_(reflex[1].loff_ham), WM_WALKER_AT_(reflex[1].k_lean),
        WM_WALKER_AT_(reflex[1].g_ham), WM_WALKER_AT_(reflex[1].g_glu),
        WM_WALKER_AT_(pose.speed), WM_WALKER_AT_(pose.stance[0]), WM_WALKER_AT_(pose.stance[1]),
        WM_WALKER_AT_(pose.stance[2]), WM_WALKER_AT_(pose.swing[0]), WM_WALKER_AT_(pose.swing[1]),
        WM_WALKER_AT_(pose.swing[2]), WM_WALKER_AT_(pose.trunk),
        WM_WALKER_AT_(reflex[0].kp), WM_WALKER_AT_(reflex[0].kd), WM_WALKER_AT_(reflex[0].s0_bal),
        WM_WALKER_AT_(reflex[0].theta_ref), WM_WALKER_AT_(reflex[0].k_glu), WM_WALKER_AT_(reflex[0].delta_s),
        WM_WALKER_AT_(reflex[0].g_hfl), WM_WALKER_AT_(reflex[0].loff_hfl), WM_WALKER_AT_(reflex[0].g_hamhfl),
        WM_WALKER_AT_(reflex[0].loff_ham), WM_WALKER_AT_(reflex[0].k_lean), WM_WALKER_AT_(reflex[0].g_ham),
        WM_WALKER_AT_(reflex[0].g_glu)};
    return off[i];
}
#undef WM_WALKER_AT_

/* i in [0, wm_walker_params_count(w)) */
static inline wm_real *wm_walker_param_(wm_walker_t *w, int i)
{
    return WM_CAST(wm_real *, WM_CAST(void *, WM_CAST(char *, WM_CAST(void *, w)) + wm_walker_param_offset_(i)));
}

static inline wm_real wm_walker_param_value_(const wm_walker_t *w, int i)
{
    return *WM_CAST(const wm_real *, WM_CAST(const void *, WM_CAST(const char *, WM_CAST(const void *, w)) +
                                                           wm_walker_param_offset_(i)));
}

WM_API const char *wm_walker_param_name(int i)
{
    static const char *const names[WM_WALKER_PARAMS_MAX] = {
        "s0", "g_sol", "g_solta", "g_ta", "loff_ta", "g_gas", "g_vas", "s0_vas", "k_phi",
        "phi_off", "kp", "kd", "s0_bal", "theta_ref", "k_glu", "delta_s", "g_hfl", "loff_hfl",
        "g_hamhfl", "loff_ham", "k_lean", "g_ham", "g_glu", "speed", "stance_hip", "stance_knee",
        "stance_ankle", "swing_hip", "swing_knee", "swing_ankle", "trunk",
        "p_kp", "p_kd", "p_s0_bal", "p_theta_ref", "p_k_glu", "p_delta_s", "p_g_hfl",
        "p_loff_hfl", "p_g_hamhfl", "p_loff_ham", "p_k_lean", "p_g_ham", "p_g_glu"};
    return i >= 0 && i < WM_WALKER_PARAMS_MAX ? names[i] : "?";
}

WM_API int wm_walker_params_get(const wm_walker_t *w, wm_real *p)
{
    const int n = wm_walker_params_count(w);
    int i;
    if (!p) return 0;
    for (i = 0; i < n; ++i) p[i] = wm_walker_param_value_(w, i);
    return n;
}

WM_API int wm_walker_params_set(wm_walker_t *w, const wm_real *p)
{
    const int n = wm_walker_params_count(w);
    int i;
    if (!p) return 0;
    for (i = 0; i < WM_WALKER_PARAMS && i < n; ++i) *wm_walker_param_(w, i) = p[i];
    if (n) w->reflex[0] = w->reflex[1]; /* the right leg takes the left leg's gains, */
    for (i = WM_WALKER_PARAMS; i < n; ++i) /* an amputee's its own hip laws */
        *wm_walker_param_(w, i) = p[i];
    return n;
}

/* An option's flag from a file's number: 1 for any value but 0 (NaN included). */
static inline int wm_walker_flag_(wm_real v) { return !(v > WM_R(-0.5) && v < WM_R(0.5)); }


WM_API const char *wm_walker_option_name(int i)
{
    static const char *const names[WM_WALKER_OPTIONS] = {"h", "load_grf", "trailing_mix", "seeded_delays",
                                                         "rolling_start", "anchored_stick", "ros2",
                                                         "jac_reuse", "lean_at_takeoff", "ebs_switch"};
    return i >= 0 && i < WM_WALKER_OPTIONS ? names[i] : "?";
}

WM_API wm_real wm_walker_option_get(const wm_walker_t *w, int i)
{
    if (!w) return WM_R(0.0);
    switch (i) {
    case 0: return w->h;
    case 1: return WM_CAST(wm_real, w->load_grf);
    case 2: return WM_CAST(wm_real, w->reflex[1].trailing_mix);
    case 3: return WM_CAST(wm_real, w->seeded_delays);
    case 4: return WM_CAST(wm_real, w->rolling_start);
    case 5: return w->body.friction == WM_BIPED_FRICTION_ANCHOR ? WM_R(1.0) : WM_R(0.0);
    case 6: return WM_CAST(wm_real, w->ros2);
    case 7: return WM_CAST(wm_real, w->jac_reuse);
    case 8: return WM_CAST(wm_real, w->reflex[1].lean_at_takeoff);
    case 9: return w->knee_kind == WM_WALKER_KNEE_3R60_SWITCH ? WM_R(1.0) : WM_R(0.0);
    default: return WM_R(0.0);
    }
}

WM_API int wm_walker_param_set_named(wm_walker_t *w, const char *name, wm_real v)
{
    wm_real p[WM_WALKER_PARAMS_MAX];
    int i;
    if (!w || !name) return 0;
    for (i = 0; i < wm_walker_params_count(w); ++i) {
        if (wm_same_name_(wm_walker_param_name(i), name)) {
            wm_walker_params_get(w, p);
            p[i] = v;
            wm_walker_params_set(w, p);
            return 1;
        }
    }
    /* the options: a flag is 1 for any v other than 0 (NaN included: the check sees it in h) */
    if (wm_same_name_("h", name)) w->h = v;
    else if (wm_same_name_("load_grf", name)) w->load_grf = wm_walker_flag_(v);
    else if (wm_same_name_("trailing_mix", name))
        w->reflex[0].trailing_mix = w->reflex[1].trailing_mix = wm_walker_flag_(v);
    else if (wm_same_name_("seeded_delays", name)) w->seeded_delays = wm_walker_flag_(v);
    else if (wm_same_name_("rolling_start", name)) w->rolling_start = wm_walker_flag_(v);
    else if (wm_same_name_("ros2", name)) w->ros2 = wm_walker_flag_(v);
    else if (wm_same_name_("lean_at_takeoff", name))
        w->reflex[0].lean_at_takeoff = w->reflex[1].lean_at_takeoff = wm_walker_flag_(v);
    else if (wm_same_name_("ebs_switch", name))
        (void)wm_walker_3r60_switch(w, wm_walker_flag_(v)); /* nothing without the 3R60 */
    else if (wm_same_name_("jac_reuse", name))
        w->jac_reuse = v >= WM_R(0.5) && v < WM_R(1000.5) ? WM_CAST(int, v + WM_R(0.5)) : 0;
    else if (wm_same_name_("anchored_stick", name)) {
        const int on = wm_walker_flag_(v);
        w->body.friction = on ? WM_BIPED_FRICTION_ANCHOR : WM_BIPED_FRICTION_GEYER;
        /* Geyer's BW per 10 cm, his 80 kg model's BW as wm_walker_default has it (an amputee's
           lighter body keeps it: the option undoes only itself) */
        w->body.k_tangent = on ? WM_BIPED_K_TANGENT : WM_R(80.0) * w->body.gravity / WM_R(0.1);
        w->body.c_tangent = WM_BIPED_C_TANGENT;
    }
    else return 0;
    return 1;
}

static inline wm_real wm_walker_fmax_(wm_real a, wm_real b) { return a > b ? a : b; }

/* The body's mass, kg. */
WM_API wm_real wm_walker_mass(const wm_walker_t *w)
{
    const wm_biped_t *b;
    if (!w) return WM_R(0.0);
    b = &w->body;
    return b->hat.mass + b->thigh[0].mass + b->shank[0].mass + b->foot[0].mass + b->thigh[1].mass +
           b->shank[1].mass + b->foot[1].mass + (b->stance_joint == 1 ? b->chassis.mass : WM_R(0.0));
}

/* ---- the dynamics ---- */

/* The leg's joint angles (the library's: hip flexion, knee flexion, ankle dorsiflexion, the
   biped's generator coordinates) and their rates. */
static inline void wm_walker_angles_(const wm_real *y, int leg, wm_real phi[3], wm_real rate[3])
{
    const wm_real *q = y, *qd = y + WM_BIPED_DOF;
    const int th = 3 + 3 * leg;
    phi[WM_JOINT_HIP] = q[th] - q[2];
    phi[WM_JOINT_KNEE] = q[th] - q[th + 1];
    phi[WM_JOINT_ANKLE] = q[th + 2] - q[th + 1];
    rate[WM_JOINT_HIP] = qd[th] - qd[2];
    rate[WM_JOINT_KNEE] = qd[th] - qd[th + 1];
    rate[WM_JOINT_ANKLE] = qd[th + 2] - qd[th + 1];
}

/* Muscle i of a leg at angles phi: its rate and its torques on the three joints (the
   joints' senses, which are the generators'). */
static inline wm_status wm_walker_muscle_(const wm_walker_t *w, int leg, int i, const wm_real phi[3],
                                       wm_real l_ce, wm_real a, wm_muscle_rate *r, wm_real tau[3])
{
    wm_real arm[3];
    const wm_muscle_t *m = &w->muscle[leg][i];
    const wm_muscle_geometry_t *geo = &w->geometry[leg][i];
    wm_real l_mtu;
    wm_status st;
    int j;
    if (!w->present[leg][i]) { /* an amputated muscle: no force, a still state */
        wm_bodies_zero_(r, sizeof *r);
        tau[0] = tau[1] = tau[2] = WM_R(0.0);
        return WM_OK;
    }
    l_mtu = wm_muscle_mtu_length(m, geo, phi, arm);
    st = wm_muscle_derivative(m, &w->shape, l_mtu, l_ce, a, r);
    for (j = 0; j < 3; ++j) {
        const wm_muscle_arm_t *g = &geo->joint[j];
        /* Geyer applies r(phi) F: the library's arm carries the length factor rho */
        const wm_real arm_j = (w->geyer_torque && g->kind != WM_ARM_NONE) ? arm[j] / g->rho : arm[j];
        tau[j] = arm_j * r->f_mtu;
    }
    return st;
}

/* The stop torque on a generator coordinate q (rate qd) past [lo, hi]: Geyer's law. */
static inline wm_real wm_walker_stop_torque_(const wm_walker_t *w, int j, wm_real q, wm_real qd)
{
    wm_hunt_crossley_t law;
    law.k = w->stop_k;
    law.n = WM_R(1.0);
    law.lambda = w->stop_lambda;
    if (q < w->stop_lo[j]) return wm_contact_hunt_crossley(&law, w->stop_lo[j] - q, -qd).f;
    if (q > w->stop_hi[j]) return -wm_contact_hunt_crossley(&law, q - w->stop_hi[j], qd).f;
    return WM_R(0.0);
}

/* A point of leg `leg`'s segment `seg` (0 thigh, 1 shank, 2 foot) at `local` in its frame:
   world position, velocity (v) and acceleration (a, from qdd; may be NULL), chaining the
   biped's absolute angles from the hips. */
WM_API wm_vec2 wm_walker_leg_point(const wm_walker_t *w, const wm_real *y, const wm_real *qdd,
                                       int leg, int seg, wm_vec2 local, wm_vec2 *v, wm_vec2 *a)
{
    const wm_segment_t *chain[3];
    const wm_real *q = y, *qd;
    wm_vec2 p, vel, acc, arm[4];
    wm_real ang[4], om[4], al[4];
    int i, n;
    if (!w || !y || leg < 0 || leg > 1 || seg < 0 || seg > 2) { /* nothing: zeros */
        p = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        if (v) *v = p;
        if (a) *a = p;
        return p;
    }
    qd = y + WM_BIPED_DOF;
    p = wm_vec2_make(q[0], q[1]);
    vel = wm_vec2_make(qd[0], qd[1]);
    chain[0] = &w->body.thigh[leg];
    chain[1] = &w->body.shank[leg];
    chain[2] = &w->body.foot[leg];
    acc = qdd ? wm_vec2_make(qdd[0], qdd[1]) : wm_vec2_make(WM_R(0.0), WM_R(0.0));
    /* the links from the hips: thigh, the chassis where the model has one (at theta_thigh -
       sigma), shank, foot, each as far as seg, ending at `local` */
    n = 0;
    for (i = 0; i <= seg; ++i) {
        const int j = 3 + 3 * leg + i;
        ang[n] = q[j];
        om[n] = qd[j];
        al[n] = qdd ? qdd[j] : WM_R(0.0);
        arm[n++] = i < seg ? chain[i]->distal : local;
        if (i == 0 && seg > 0 && leg == 0 && w->body.stance_joint == 1) {
            ang[n] = q[j] - q[WM_BIPED_STANCE];
            om[n] = qd[j] - qd[WM_BIPED_STANCE];
            al[n] = qdd ? qdd[j] - qdd[WM_BIPED_STANCE] : WM_R(0.0);
            arm[n++] = w->body.chassis.distal;
        }
    }
    for (i = 0; i < n; ++i) {
        const wm_real c = wm_cos(ang[i]), s = wm_sin(ang[i]);
        const wm_vec2 r = wm_vec2_make(c * arm[i].x - s * arm[i].z, s * arm[i].x + c * arm[i].z);
        p = wm_vec2_add(p, r);
        vel = wm_vec2_add(vel, wm_vec2_scale(wm_vec2_perp(r), om[i]));
        if (qdd) /* alpha x r - w^2 r */
            acc = wm_vec2_add(acc, wm_vec2_sub(wm_vec2_scale(wm_vec2_perp(r), al[i]),
                                               wm_vec2_scale(r, om[i] * om[i])));
    }
    if (v) *v = vel;
    if (a) *a = acc;
    return p;
}

/* The obstacle's force on a point at p moving at v (*F): pushed out of the box through its
   nearest face (front, top or back) by the ground's normal law, with sliding friction mu N
   along the face (regularised as the biped's, v_eps). 0 (and no force) outside the box. */
static inline int wm_walker_obstacle_force_(const wm_walker_t *w, wm_vec2 p, wm_vec2 v, wm_vec2 *F)
{
    const wm_walker_obstacle_t *b = &w->obstacle;
    const wm_real front = p.x - b->x, back = b->x + b->width - p.x, top = b->height - p.z;
    wm_real n;
    if (!(b->height > WM_R(0.0)) || front <= WM_R(0.0) || back <= WM_R(0.0) || top <= WM_R(0.0))
        return 0;
    if (top <= front && top <= back) { /* on the top: up, friction along x */
        n = wm_contact_hunt_crossley(&w->body.ground, top, -v.z).f;
        *F = wm_vec2_make(-w->body.mu * n * wm_sign_smooth(v.x, w->body.v_eps, NULL), n);
    } else if (front <= back) { /* the front face: backward, friction along z */
        n = wm_contact_hunt_crossley(&w->body.ground, front, v.x).f;
        *F = wm_vec2_make(-n, -w->body.mu * n * wm_sign_smooth(v.z, w->body.v_eps, NULL));
    } else { /* the back face: forward */
        n = wm_contact_hunt_crossley(&w->body.ground, back, -v.x).f;
        *F = wm_vec2_make(n, -w->body.mu * n * wm_sign_smooth(v.z, w->body.v_eps, NULL));
    }
    return 1;
}

/* WalkMECH's C2 on the walker at the kinematics kin (the prosthetic leg is leg 0: thigh frame 1,
   foot frame 3), the slider at u: its force (tension-positive), extension x, the unit vector
   from its bottom (the slider) to its top, the rail's direction, both points and their
   velocities (the WalkMECH leg's law, Unal sec III-B). */
static inline wm_force wm_walker_c2_(const wm_walker_t *w, const wm_mb_frame *kin, wm_real u, wm_real *x,
                                     wm_vec2 *dir, wm_vec2 *rail, wm_vec2 *top, wm_vec2 *bottom, wm_vec2 *v_top,
                                     wm_vec2 *v_bottom)
{
    const wm_walker_walkmech_t *d = &w->walkmech;
    wm_real len;
    const int thigh = wm_biped_frame(&w->body, 0, WM_BIPED_THIGH), foot = wm_biped_frame(&w->body, 0, WM_BIPED_FOOT);
    *top = wm_mb_point(kin, thigh, d->c2_top, v_top);
    *bottom = wm_mb_point(kin, foot, wm_vec2_make(u, d->rail_z), v_bottom);
    *rail = wm_vec2_make(kin[foot].c, kin[foot].s); /* the foot's x axis */
    len = wm_vec2_norm(wm_vec2_sub(*top, *bottom));
    *x = len - d->c2_rest;
    *dir = len > WM_R(0.0) ? wm_vec2_scale(wm_vec2_sub(*top, *bottom), WM_R(1.0) / len)
                           : wm_vec2_make(WM_R(0.0), WM_R(0.0));
    return wm_walkmech_c2(&d->dev, *x);
}

/* The slider's rate: rail friction balances C2's pull along the rail and the bounds of the
   slider's mode (the WalkMECH leg's law). */
static inline wm_real wm_walker_slider_rate_(const wm_walker_t *w, const wm_walkmech_slider_mode *mode,
                                             wm_real f_along, wm_real u)
{
    wm_limit_t stop;
    stop.has_lo = stop.has_hi = 1;
    wm_walkmech_slider_bounds(&w->walkmech.dev, *mode, &stop.lo, &stop.hi);
    stop.k = w->walkmech.rail_stop_k;
    stop.c = WM_R(0.0);
    return (f_along + wm_limit_torque(&stop, u, WM_R(0.0)).f) / w->walkmech.rail_damping;
}

/* The energy WalkMECH's three elements hold at the walker's kinematics kin and state y (J). */
static inline wm_real wm_walker_walkmech_storage_(const wm_walker_work *k, const wm_mb_frame *kin, const wm_real *y)
{
    const wm_walker_walkmech_t *d = &k->model->walkmech;
    wm_real phi[3], rate[3], x, e3;
    wm_vec2 dir, rail, top, bottom, vt, vb;
    wm_walker_angles_(y, 0, phi, rate);
    (void)wm_walker_c2_(k->model, kin, y[WM_WALKER_SLIDER], &x, &dir, &rail, &top, &bottom, &vt, &vb);
    (void)wm_walkmech_c3(&d->dev, d->dev.c3_lever * phi[WM_JOINT_ANKLE], &e3);
    return wm_walkmech_c2_energy(&d->dev, x) + e3 +
           wm_walkmech_cl_torques(&d->dev, &k->walkmech_mode.cl, phi[WM_JOINT_KNEE], phi[WM_JOINT_ANKLE], NULL, NULL);
}

/* The external loads of the biped: the CMG's AP torque on the prosthetic shank (frame 2; a
   torque about the shank's y axis, to the left, turns it against the biped's angle: -tau_AP;
   +tau_AP with y_right) and the obstacle on the feet's contact points. */
static inline wm_status wm_walker_load_(void *ctx, const wm_mb_t *mb, const wm_mb_frame *kin, wm_real t,
                                     const wm_real *y, wm_real *Q, wm_real *power)
{
    wm_walker_work *k = WM_CAST(wm_walker_work *, ctx);
    const wm_walker_t *w = k->model;
    int leg, c;
    (void)t;
    (void)y;
    if (w->cmg.on) {
        const wm_real on_angle = w->cmg.y_right ? k->gimbal.tau_ap : -k->gimbal.tau_ap;
        const int shank = wm_biped_frame(&w->body, 0, WM_BIPED_SHANK);
        wm_mb_add_frame_torque(mb, shank, on_angle, Q);
        *power += on_angle * kin[shank].w;
    }
    if (w->walkmech.on) { /* C2 between the thigh and the slider; the slider's rate */
        wm_real x;
        wm_vec2 dir, rail, top, bottom, vt, vb;
        const wm_force c2 = wm_walker_c2_(w, kin, y[WM_WALKER_SLIDER], &x, &dir, &rail, &top, &bottom, &vt, &vb);
        const wm_vec2 fb = wm_vec2_scale(dir, c2.f); /* on the slider; its opposite on the thigh */
        const wm_real f_along = wm_vec2_dot(fb, rail);
        wm_mb_add_point_force(mb, kin, wm_biped_frame(&w->body, 0, WM_BIPED_FOOT),
                              wm_vec2_make(y[WM_WALKER_SLIDER], w->walkmech.rail_z), fb, Q);
        wm_mb_add_point_force(mb, kin, wm_biped_frame(&w->body, 0, WM_BIPED_THIGH), w->walkmech.c2_top,
                              wm_vec2_scale(fb, -WM_R(1.0)), Q);
        k->slider_rate = wm_walker_slider_rate_(w, &k->walkmech_mode.slider, f_along, y[WM_WALKER_SLIDER]);
        /* its power into the body; the slider's motion along the rail is the rail's to drain */
        *power += wm_vec2_dot(fb, vb) - wm_vec2_dot(fb, vt);
    }
    k->obstacle_force = WM_R(0.0);
    if (!(w->obstacle.height > WM_R(0.0))) return WM_OK;
    for (leg = 0; leg < 2; ++leg) {
        if (!(w->obstacle.feet & (1 << leg))) continue;
        const int foot = wm_biped_frame(&w->body, leg, WM_BIPED_FOOT);
        for (c = 0; c < w->body.n_contacts; ++c) {
            wm_vec2 v, F;
            const wm_vec2 p = wm_mb_point(kin, foot, w->body.contact[c], &v);
            if (!wm_walker_obstacle_force_(w, p, v, &F)) continue;
            wm_mb_add_point_force(mb, kin, foot, w->body.contact[c], F, Q);
            *power += F.x * v.x + F.z * v.z;
            k->obstacle_force += wm_sqrt(F.x * F.x + F.z * F.z);
        }
    }
    return WM_OK;
}

/* The gimbal's rates (gamma, gamma', the PI's integral) in the controller's mode, the shank's
   rate held: I_gg gamma'' = tau_GM - I_ss Omega w_y cos gamma (cmg.h), tau_GM the D-7
   feed-forward plus D-8's walk terms (stance: the PD to gamma0; swing: the PI to gamma' =
   -w_z = 0 in the plane) or D-12's fall term, within +-tau_max. */
typedef struct wm_walker_gimbal_ctx {
    const wm_walker_t *w;
    const wm_walker_gimbal *g;
} wm_walker_gimbal_ctx;

static inline wm_real wm_walker_gimbal_rate_(const wm_walker_t *w, const wm_walker_gimbal *g, const wm_real *s,
                                          wm_real *ds)
{
    const wm_cmg_t *c = &w->cmg.cmg;
    const wm_vec3 om = wm_vec3_make(WM_R(0.0), g->omega_y, WM_R(0.0));
    wm_cmg_pi_state pi;
    wm_real u;
    pi.integral = s[2];
    u = wm_cmg_controller_torque(c, &w->cmg.gains, &pi, g->mode, s[0], s[1], om, &g->fall, &ds[2]);
    ds[0] = s[1];
    ds[1] = (u - wm_cmg_feedforward(c, s[0], om)) / wm_cmg_inertia_tt(c);
    return u;
}

static inline wm_status wm_walker_gimbal_rhs_(wm_real t, const wm_real *s, wm_real *ds, void *ctx)
{
    const wm_walker_gimbal_ctx *c = WM_CAST(const wm_walker_gimbal_ctx *, ctx);
    (void)t;
    (void)wm_walker_gimbal_rate_(c->w, c->g, s, ds);
    return WM_OK;
}

/* The gimbal over one walker step of h from the state y: its substeps with the prosthetic
   shank's rate about y held (-theta'_shank: the biped's angles turn about -y; +theta'_shank
   with y_right), then the step's
   mean AP torque -(H_y(end) - H_y(start)) / h, H_y = I_ss Omega sin gamma (D-6's
   -I_ss Omega gamma' cos gamma, integrated). */
static inline wm_status wm_walker_gimbal_step_(wm_walker_work *k, const wm_real *y, wm_real h)
{
    const wm_walker_t *w = k->model;
    wm_walker_gimbal *g = &k->gimbal;
    wm_walker_gimbal_ctx ctx;
    wm_real s[3], ds[3], rk[WM_RK4_WORK_LEN(3)];
    const wm_real hs = h / WM_CAST(wm_real, w->cmg.substeps);
    const wm_real H = wm_cmg_inertia_ss(&w->cmg.cmg) * w->cmg.cmg.omega, sin0 = wm_sin(g->gamma);
    wm_rk4 r;
    wm_status st = WM_OK;
    int i;
    ctx.w = w;
    ctx.g = g;
    g->omega_y = w->cmg.y_right ? y[WM_BIPED_DOF + 4] : -y[WM_BIPED_DOF + 4];
    r = wm_rk4_make(3, wm_walker_gimbal_rhs_, &ctx, rk);
    s[0] = g->gamma;
    s[1] = g->gamma_dot;
    s[2] = g->integral;
    for (i = 0; i < w->cmg.substeps && st == WM_OK; ++i) st = wm_rk4_step(&r, WM_R(0.0), hs, s, s);
    if (st != WM_OK) return st;
    g->tau_ap = -H * (wm_sin(s[0]) - sin0) / h;
    g->gamma = s[0];
    g->gamma_dot = s[1];
    g->integral = s[2];
    g->tau_gm = wm_walker_gimbal_rate_(w, g, s, ds);
    g->tau_ml = H * s[1] * wm_sin(s[0]); /* D-6's x component: out of the plane */
    return wm_isfinite(g->tau_ap) && wm_isfinite(g->tau_gm) ? WM_OK : WM_ERANGE;
}

/* The right-hand side: the muscles' torques on the biped, the biped, the muscles' states. */
/* One evaluation at (t, y): each muscle's rate (kept in k->rate for the sensors), the muscles'
   and the stops' torques on the biped, dy, and the biped's outputs (out may be NULL). */
static inline wm_status wm_walker_eval_(wm_walker_work *k, wm_real t, const wm_real *y, wm_real *dy,
                                     wm_biped_out *out)
{
    const wm_walker_t *w = k->model;
    int leg, i, j;
    for (j = 0; j < WM_BIPED_GENERATORS; ++j) k->tau[j] = WM_R(0.0);
    for (leg = 0; leg < 2; ++leg) {
        wm_real phi[3], rate[3], tj[3] = {WM_R(0.0), WM_R(0.0), WM_R(0.0)};
        wm_walker_angles_(y, leg, phi, rate);
        for (i = 0; i < WM_WALKER_MUSCLES; ++i) {
            wm_muscle_rate r;
            wm_real tm[3];
            const int s = leg * WM_WALKER_MUSCLES + i;
            wm_status st = wm_walker_muscle_(w, leg, i, phi, y[WM_WALKER_LCE + s], y[WM_WALKER_ACT + s], &r, tm);
            if (st != WM_OK) return st;
            k->rate[leg][i] = r;
            for (j = 0; j < 3; ++j) tj[j] += tm[j];
            dy[WM_WALKER_LCE + s] = r.l_ce_dot;
            dy[WM_WALKER_ACT + s] = w->present[leg][i] ? wm_muscle_activation_rate(&w->shape, y[WM_WALKER_ACT + s],
                                                                                k->stim[leg][i])
                                                    : WM_R(0.0);
        }
        /* the muscles' torques are the generators' (one convention: hip flexion, knee flexion,
           ankle dorsiflexion) */
        k->tau[3 * leg + 0] = tj[WM_JOINT_HIP];
        k->tau[3 * leg + 1] = tj[WM_JOINT_KNEE];
        k->tau[3 * leg + 2] = tj[WM_JOINT_ANKLE];
        k->stop[3 * leg + 0] = wm_walker_stop_torque_(w, 0, phi[WM_JOINT_HIP], rate[WM_JOINT_HIP]);
        k->stop[3 * leg + 1] = (leg == 0 && w->knee_kind != WM_WALKER_KNEE_INTACT) ? WM_R(0.0) /* the prosthetic knee's own stops */
                                                       : wm_walker_stop_torque_(w, 1, phi[WM_JOINT_KNEE],
                                                                             rate[WM_JOINT_KNEE]);
        k->stop[3 * leg + 2] = wm_walker_stop_torque_(w, 2, phi[WM_JOINT_ANKLE], rate[WM_JOINT_ANKLE]);
        if (leg == 0 && w->walkmech.on) { /* the device's stops, C3 and CL (Unal sec III-B, III-C) */
            const wm_walker_walkmech_t *d = &w->walkmech;
            const wm_force c3 = wm_walkmech_c3(&d->dev, d->dev.c3_lever * phi[WM_JOINT_ANKLE], NULL);
            wm_real cl_k, cl_a;
            (void)wm_walkmech_cl_torques(&d->dev, &k->walkmech_mode.cl, phi[WM_JOINT_KNEE], phi[WM_JOINT_ANKLE],
                                         &cl_k, &cl_a);
            k->stop[2] = WM_R(0.0); /* the device's own, not charged (wm_walker_walkmech_t) */
            k->tau[1] += cl_k + wm_limit_torque(&d->knee_stop, phi[WM_JOINT_KNEE], rate[WM_JOINT_KNEE]).f;
            k->tau[2] += -c3.f * d->dev.c3_lever + cl_a +
                         wm_limit_torque(&d->ankle_stop, phi[WM_JOINT_ANKLE], rate[WM_JOINT_ANKLE]).f;
        }
        for (j = 0; j < 3; ++j) k->tau[3 * leg + j] += k->stop[3 * leg + j];
        /* a passive ankle-foot: spring and damper about dorsiflexion 0 */
        k->tau[3 * leg + 2] -= w->ankle_k[leg] * phi[WM_JOINT_ANKLE] + w->ankle_c[leg] * rate[WM_JOINT_ANKLE];
    }
    dy[WM_WALKER_SLIDER] = WM_R(0.0);
    k->slider_rate = WM_R(0.0);
    {
        const wm_status st = wm_biped_eval_loaded(
            &k->sim, (w->cmg.on || w->obstacle.height > WM_R(0.0) || w->walkmech.on) ? wm_walker_load_ : NULL, k, t, y,
            dy, out);
        dy[WM_WALKER_SLIDER] = k->slider_rate;
        return st;
    }
}

/* The right-hand side for the stepper. */
static inline wm_status wm_walker_rhs_(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    return wm_walker_eval_(WM_CAST(wm_walker_work *, ctx), t, y, dy, NULL);
}

/* The sensors of leg `leg` for the reflex controller, and the muscles' metabolic rate (W). */
/* The sensors from the evaluation wm_walker_eval_ made at (t, y) (its muscle rates k->rate and
   the biped's outputs o). */
static inline wm_real wm_walker_sensors_(const wm_walker_work *k, const wm_real *y, const wm_biped_out *o,
                                      const wm_real stim[WM_WALKER_MUSCLES], int leg, wm_reflex_in *in)
{
    const wm_walker_t *w = k->model;
    wm_real phi[3], rate[3], e = WM_R(0.0);
    int i;
    wm_walker_angles_(y, leg, phi, rate);
    for (i = 0; i < WM_WALKER_MUSCLES; ++i) {
        const int s = leg * WM_WALKER_MUSCLES + i;
        if (!w->present[leg][i]) {
            in->force[i] = WM_R(0.0);
            in->length[i] = WM_R(1.0);
            continue;
        }
        in->force[i] = k->rate[leg][i].f_mtu / w->muscle[leg][i].f_max;
        in->length[i] = y[WM_WALKER_LCE + s] / w->muscle[leg][i].l_opt;
        e += wm_muscle_metabolic_rate_with(&w->metabolic, &w->muscle[leg][i], stim[i],
                                           y[WM_WALKER_ACT + s], &k->rate[leg][i]).total;
    }
    in->knee = phi[WM_JOINT_KNEE];
    in->knee_rate = rate[WM_JOINT_KNEE];
    in->trunk = -y[2]; /* forward lean: the HAT turned clockwise */
    in->trunk_rate = -y[WM_BIPED_DOF + 2];
    if (w->load_grf) { /* our departure: the foot's vertical force over the HAT's weight */
        in->load = wm_clamp(o->grf[leg].z / (w->body.hat.mass * w->body.gravity), WM_R(0.0), WM_R(1.0));
    } else { /* Geyer's thigh pressure sheet at 4/5 of the thigh up from the knee, relative to the
                HAT's weight (MechInit: k = m_HAT g / DeltaThRef): the ground's force less the
                weight of the leg below the sheet (the foot, the shank and 4/5 of the thigh:
                mass uniform along it, our assumption); static, the sheet's own spring-damper
                dynamics and the leg's inertia left out (docs/readings.md) */
        const wm_real below = w->body.foot[leg].mass + w->body.shank[leg].mass +
                              WM_R(0.8) * w->body.thigh[leg].mass;
        const wm_real carried = o->grf[leg].z - below * w->body.gravity;
        in->load = o->contacts[leg] > 0 && carried > WM_R(0.0)
                       ? carried / (w->body.hat.mass * w->body.gravity) : WM_R(0.0);
    }
    in->contact = o->contacts[leg] > 0;
    in->contact_contra = o->contacts[1 - leg] > 0;
    return e;
}

/* The standing-balance reflex of leg `leg` at a control sample (wm_walker_stand_t), after
   wm_walker_eval_: the delayed signal added to SOL's and TA's stimulations, within [0, 1]. */
static inline void wm_walker_stand_(wm_walker_work *k, const wm_biped_out *o, int leg)
{
    const wm_walker_stand_t *b = &k->model->stand;
    const wm_real ankle = k->eval.kin[wm_biped_frame(&k->model->body, leg, WM_BIPED_FOOT)].o.x; /* at the ankle */
    const wm_real u = wm_delay_push(&k->stand_delay[leg],
                                    b->kp * (o->com.x - ankle - b->x0) + b->kd * o->com_velocity.x);
    wm_real *stim = k->stim[leg];
    if (u > WM_R(0.0)) stim[WM_REFLEX_SOL] = wm_clamp(stim[WM_REFLEX_SOL] + u, WM_R(0.0), WM_R(1.0));
    else stim[WM_REFLEX_TA] = wm_clamp(stim[WM_REFLEX_TA] - u, WM_R(0.0), WM_R(1.0));
}

/* The CMG's controller at a control sample (Timmers sec II-E, App. D-2), after wm_walker_eval_
   at (t, y): the trip detector on the intact shank's accelerometer (at its centre of mass,
   the specific force along the shank frame's x axis, AP; ML is out of the plane: 0), the
   mode (the fall controller for fall_time after a detection, else the walk controller's
   stance or swing from the prosthetic foot's contact), D-11's inputs, and the run's CMG
   metrics. D-11's inputs are ours where Timmers leaves them to his model: the leg angle
   alpha is the hips-to-ankle line's from the downward vertical, positive with the ankle
   behind (the sense of a torque about y; ahead with y_right), the leg length that line's length, and the target
   alpha_ref the angle that puts the ankle under the extrapolated centre of mass
   x + v / sqrt(g / z) (Hof, Gazendam & Sinke 2005), in place of Yin et al.'s SIMBICON law. */
static inline void wm_walker_cmg_control_(wm_walker_work *k, wm_real t, const wm_real *y, const wm_biped_out *o,
                                       const wm_reflex_in in[2], wm_walker_result *res)
{
    const wm_walker_t *w = k->model;
    wm_walker_gimbal *g = &k->gimbal;
    const wm_real H = wm_cmg_inertia_ss(&w->cmg.cmg) * w->cmg.cmg.omega, th = y[7];
    const wm_vec2 hip = wm_vec2_make(y[0], y[1]), hip_v = wm_vec2_make(y[WM_BIPED_DOF], y[WM_BIPED_DOF + 1]);
    wm_vec2 v, a, ankle, d, dv;
    wm_real u, uz, xcom;
    /* the trip detector */
    (void)wm_walker_leg_point(w, y, k->eval.qdd_y, 1, 1, w->body.shank[1].com, &v, &a);
    if (!g->trip.detected) {
        /* armed while the intact foot is off the ground (a trip is a swing's: our choice, for
           the touchdowns pass any threshold low enough for this walker's trips) */
        const wm_real a_ap = a.x * wm_cos(th) + (a.z + w->body.gravity) * wm_sin(th);
        wm_trip_t armed = w->cmg.trip;
        if (in[1].contact) armed.threshold = WM_R(1e30);
        (void)wm_trip_step(&armed, &g->filters, &g->trip, a_ap, WM_R(0.0));
        if (!in[1].contact && g->trip.magnitude > res->trip_peak) res->trip_peak = g->trip.magnitude;
        if (!in[1].contact && res->t_collision < WM_R(0.0) && g->trip.magnitude > res->trip_peak_walk)
            res->trip_peak_walk = g->trip.magnitude;
        if (g->trip.detected) {
            res->t_detect = t;
            g->gamma_detect = g->gamma;
            if (w->cmg.fall_control) g->fall_until = t + w->cmg.fall_time;
        }
    }
    g->mode = t < g->fall_until ? WM_CMG_FALL : in[0].contact ? WM_CMG_WALK_STANCE : WM_CMG_WALK_SWING;
    /* D-11's inputs */
    ankle = wm_walker_leg_point(w, y, NULL, 0, 1, w->body.shank[0].distal, &v, NULL);
    d = wm_vec2_sub(ankle, hip);
    dv = wm_vec2_sub(v, hip_v);
    u = -d.x;
    uz = -d.z;
    {
        const wm_real sense = w->cmg.y_right ? WM_R(-1.0) : WM_R(1.0); /* about y */
        g->fall.alpha = sense * wm_atan2(u, uz);
        g->fall.alpha_dot = sense * (uz * -dv.x - u * -dv.z) / (u * u + uz * uz);
        g->fall.leg_length = wm_sqrt(u * u + uz * uz);
        xcom = o->com.x + o->com_velocity.x / wm_sqrt(w->body.gravity / wm_walker_fmax_(o->com.z, WM_R(0.1)));
        g->fall.alpha_ref = sense * wm_atan2(-(xcom - hip.x), hip.z);
    }
    g->fall.contra_stance = in[1].contact;
    g->fall.stance = in[0].contact;
    /* the metrics */
    if (wm_fabs(g->tau_gm) > res->gm_peak) res->gm_peak = wm_fabs(g->tau_gm);
    if (g->mode == WM_CMG_FALL) {
        const wm_real dh = WM_R(2.0) * H * wm_fabs(wm_sin(WM_R(0.5) * (g->gamma - g->gamma_detect)));
        if (wm_fabs(g->tau_ap) > res->ap_fall_peak) res->ap_fall_peak = wm_fabs(g->tau_ap);
        if (dh > res->dh_max) res->dh_max = dh;
    } else if (res->t_detect < WM_R(0.0) && wm_fabs(g->tau_ap) > res->ap_walk_peak) {
        res->ap_walk_peak = wm_fabs(g->tau_ap);
    }
}

/* The initial state: the pose (left leg in stance, its ankle still), each CE at the length
   its tendon is slack (Geyer's l_CE(0) = l_MTU(0) - l_slack), activations 0.01. */
WM_API wm_status wm_walker_init(const wm_walker_t *w, wm_real *y)
{
    wm_real coord[WM_BIPED_GENERATORS], rate[WM_BIPED_GENERATORS], leg_length;
    wm_status st;
    int leg, i;
    if (!w || !y) return WM_EINVAL;
    if ((st = wm_walker_check(w)) != WM_OK) return st;
    leg_length = -(w->body.thigh[1].distal.z + w->body.shank[1].distal.z);
    if (!(leg_length > WM_R(0.0))) return WM_EDOMAIN; /* the legs hang down (wm_biped_check) */
    for (i = 0; i < 3; ++i) {
        coord[i] = w->pose.swing[i];     /* right */
        coord[3 + i] = w->pose.stance[i]; /* left */
        rate[i] = rate[3 + i] = WM_R(0.0);
    }
    coord[WM_BIPED_HAT] = -w->pose.trunk;
    rate[WM_BIPED_HAT] = WM_R(0.0);
    if (w->rolling_start) { /* ours: the stance leg turns about its still ankle, its foot flat */
        rate[3] = -w->pose.speed / leg_length;
        rate[5] = w->pose.speed / leg_length;
    }
    if ((st = wm_biped_pose(&w->body, coord, rate, 1, WM_R(0.0), WM_R(0.0), y)) != WM_OK) return st;
    if (!w->rolling_start) { /* Geyer's MechInit: the whole body moving forward at vx0, no joint turning */
        y[WM_BIPED_DOF] = w->pose.speed;
        y[WM_BIPED_DOF + 1] = WM_R(0.0);
    }
    for (leg = 0; leg < 2; ++leg) {
        wm_real phi[3], r[3];
        wm_walker_angles_(y, leg, phi, r);
        for (i = 0; i < WM_WALKER_MUSCLES; ++i) {
            const wm_muscle_t *m = &w->muscle[leg][i];
            const wm_real l_mtu = w->present[leg][i]
                                      ? wm_muscle_mtu_length(m, &w->geometry[leg][i], phi, NULL)
                                      : m->l_opt + m->l_slack;
            const wm_real l_ce = l_mtu - m->l_slack;
            y[WM_WALKER_LCE + leg * WM_WALKER_MUSCLES + i] =
                l_ce > WM_R(0.2) * m->l_opt ? l_ce : WM_R(0.2) * m->l_opt;
            y[WM_WALKER_ACT + leg * WM_WALKER_MUSCLES + i] = w->shape.a_min;
        }
    }
    y[WM_WALKER_SLIDER] = w->walkmech.on ? w->walkmech.dev.slider_back_inner : WM_R(0.0); /* in the groove */
    return WM_OK;
}

/* WalkMECH's discrete mode from the state y at the kinematics of the last evaluation
   (k->eval): CL by its trigger on the prosthetic foot's heel and ball (wm_walkmech_cl_trigger),
   the slider's latches (wm_walkmech_slider_logic); returns the energy CL's release gives up. */
static inline wm_real wm_walker_walkmech_mode_(wm_walker_work *k, const wm_real *y)
{
    const wm_walker_t *w = k->model;
    const wm_walker_walkmech_t *d = &w->walkmech;
    wm_real phi[3], rate[3], released, c2_x;
    wm_vec2 p, v, dir, rail, top, bottom, vt, vb;
    int heel_on, ball_on, engage;
    wm_walker_angles_(y, 0, phi, rate);
    heel_on = wm_biped_point_(&w->body, &k->eval, 0, 0, &p, &v) > WM_R(0.0);
    ball_on = wm_biped_point_(&w->body, &k->eval, 0, w->body.n_contacts - 1, &p, &v) > WM_R(0.0);
    engage = wm_walkmech_cl_trigger(&k->walkmech_mode.cl, heel_on, ball_on, phi[WM_JOINT_ANKLE]);
    released = wm_walkmech_cl_set(&d->dev, &k->walkmech_mode.cl, engage, phi[WM_JOINT_KNEE], phi[WM_JOINT_ANKLE]);
    k->walkmech_mode.slider = wm_walkmech_slider_logic(
        &d->dev, phi[WM_JOINT_ANKLE],
        wm_walker_c2_(w, k->eval.kin, y[WM_WALKER_SLIDER], &c2_x, &dir, &rail, &top, &bottom, &vt, &vb).f > WM_R(0.0),
        y[WM_WALKER_SLIDER]);
    return released;
}


/* Two contacts of a swinging foot closer than this are one (a bounce), s: our choice, longer
   than a landing's bounces (a few ms to about 20 ms on the WalkMECH amputee) */
#define WM_WALKER_BOUNCE_S WM_R(0.05)

static inline void wm_walker_events_(const wm_walker_t *w, const wm_walker_work *k, wm_real t,
                                     wm_real dtc, wm_real mass, wm_walker_books *b,
                                     wm_walker_result *res)
{
    const wm_biped_out *o = &k->out;
    int leg;
    for (leg = 0; leg < 2; ++leg) {
        /* WalkMECH's foot stands from its heel strike to its toe-off as the device's trigger
           has them (CL armed or engaged): a toe dragging in swing, however long, is no stance */
        const int raw = k->in[leg].contact &&
                        (leg != 0 || !w->walkmech.on || k->walkmech_mode.cl.armed || k->walkmech_mode.cl.engaged);
        const wm_real pa = k->tau[3 * leg + 2] * o->joint_rate[3 * leg + 2] / mass;
        const int measured = res->n_td[0] + res->n_td[1] >= 4; /* the gait's quality from the 4th step */
        b->run[leg] = raw != b->down[leg] ? b->run[leg] + 1 : 0;
        if (b->run[leg] == 1) b->ankle_at_change[leg] = o->joint[3 * leg + 2];
        if (!b->down[leg] && o->joint[3 * leg + 1] > b->knee_peak[leg]) b->knee_peak[leg] = o->joint[3 * leg + 1];
        if (leg == 0 && b->down[0] && o->stance > b->sigma_peak) b->sigma_peak = o->stance;
        if (raw && pa > WM_R(0.0)) b->ankle_work[leg] += pa * mass * dtc;
        if (k->grf_peak[leg] > b->force_peak[leg]) b->force_peak[leg] = k->grf_peak[leg];
        if (b->run[leg] >= WM_WALKER_DEBOUNCE) {
            const wm_real t_event = t - WM_CAST(wm_real, b->run[leg] - 1) * dtc;
            b->down[leg] = raw;
            b->run[leg] = 0;
            if (b->down[leg] && measured && res->n_lo[leg] > 0) { /* a swing ended */
                res->swing_knee_peak += b->knee_peak[leg];
                ++res->quality_swings;
                if (leg == 0) {
                    res->prosthetic_swing_flexion += b->knee_peak[0];
                    ++res->prosthetic_swings;
                }
            } else if (!b->down[leg] && measured) { /* a stance ended */
                if (leg == 0) {
                    res->prosthetic_stance_flexion += b->sigma_peak;
                    ++res->prosthetic_stances;
                }
                res->toe_off_ankle += b->ankle_at_change[leg];
                res->stance_ankle_work += b->ankle_work[leg];
                res->stance_peak_force_mean += b->force_peak[leg];
                if (b->force_peak[leg] > res->stance_peak_force_max) res->stance_peak_force_max = b->force_peak[leg];
                ++res->quality_toe_offs;
            }
            if (b->down[leg]) { /* a stance starts */
                b->ankle_work[leg] = WM_R(0.0);
                if (leg == 0) b->sigma_peak = WM_R(0.0);
            } else { /* a swing starts: the next stance's peak counts from here (its impact
                      comes before its debounced touchdown) */
                b->knee_peak[leg] = WM_R(-1e30);
                b->force_peak[leg] = WM_R(0.0);
            }
            if (b->down[leg] && res->n_td[leg] < WM_WALKER_MAX_EVENTS) {
                const int n = res->n_td[leg]++;
                res->td[leg][n] = t_event;
                res->td_heel[leg][n] = wm_mb_point(k->eval.kin, wm_biped_frame(&w->body, leg, WM_BIPED_FOOT),
                                                   w->body.contact[0], NULL).x;
                res->td_other_heel[leg][n] =
                    wm_mb_point(k->eval.kin, wm_biped_frame(&w->body, 1 - leg, WM_BIPED_FOOT),
                                w->body.contact[0], NULL).x;
                b->pa_max[leg] = WM_R(0.0);
                b->imp[leg][0] = b->imp[leg][1] = b->imp[leg][2] = WM_R(0.0);
            } else if (!b->down[leg] && res->n_lo[leg] < WM_WALKER_MAX_EVENTS) {
                const int n = res->n_td[leg] - 1; /* the stance that ends */
                res->lo[leg][res->n_lo[leg]++] = t_event;
                if (n >= 0) {
                    res->pa_max[leg][n] = b->pa_max[leg];
                    res->px_b[leg][n] = b->imp[leg][0];
                    res->px_p[leg][n] = b->imp[leg][1];
                    res->pz[leg][n] = b->imp[leg][2];
                }
            }
        }
        if (raw) {
            if (pa > b->pa_max[leg]) b->pa_max[leg] = pa;
            if (o->grf[leg].x < WM_R(0.0)) b->imp[leg][0] += o->grf[leg].x / mass * dtc;
            else b->imp[leg][1] += o->grf[leg].x / mass * dtc;
            b->imp[leg][2] += o->grf[leg].z / mass * dtc;
        }
    }
}

/* WalkMECH's books over the step that ended at the state k->y (the kinematics of k->eval at it):
   the mode, then in push-off (CL engaged) the ankle's positive work and what the three
   elements gave back (CL's release is a loss, not a return), the stance knee's largest flexion
   before heel-off; at toe-off the push-off's totals to the result (after four touchdowns). */
static inline void wm_walker_walkmech_books_(wm_walker_work *k, wm_walker_books *b, wm_walker_result *res, wm_real h)
{
    const wm_walker_walkmech_t *d = &k->model->walkmech;
    const int was = k->walkmech_mode.cl.engaged;
    const wm_real lost = wm_walker_walkmech_mode_(k, k->y);
    const wm_real e = wm_walker_walkmech_storage_(k, k->eval.kin, k->y);
    const wm_real de = e - b->wm_storage + lost;
    wm_real phi[3], rate[3];
    wm_walker_angles_(k->y, 0, phi, rate);
    if (was) {
        wm_real cl_k, cl_a, p;
        (void)wm_walkmech_cl_torques(&d->dev, &k->walkmech_mode.cl, phi[WM_JOINT_KNEE], phi[WM_JOINT_ANKLE], &cl_k,
                                     &cl_a);
        p = (-wm_walkmech_c3(&d->dev, d->dev.c3_lever * phi[WM_JOINT_ANKLE], NULL).f * d->dev.c3_lever + cl_a +
             wm_limit_torque(&d->ankle_stop, phi[WM_JOINT_ANKLE], rate[WM_JOINT_ANKLE]).f) * rate[WM_JOINT_ANKLE];
        if (p > WM_R(0.0)) b->wm_g += p * h;
        if (de < WM_R(0.0)) b->wm_from -= de;
        b->wm_lost += lost;
        if (!k->walkmech_mode.cl.engaged) { /* toe-off */
            if (res->n_td[0] + res->n_td[1] >= 4) {
                res->walkmech_pushoff_g += b->wm_g;
                res->walkmech_from_storage += b->wm_from;
                res->walkmech_cl_lost += b->wm_lost;
                if (b->wm_knee > res->walkmech_stance_knee_max) res->walkmech_stance_knee_max = b->wm_knee;
                ++res->walkmech_pushoffs;
            }
            b->wm_g = b->wm_from = b->wm_lost = WM_R(0.0);
            b->wm_knee = WM_R(-1e30);
        }
    } else if (k->step_out.contacts[0] > 0 && k->walkmech_mode.cl.armed && phi[WM_JOINT_KNEE] > b->wm_knee) {
        b->wm_knee = phi[WM_JOINT_KNEE]; /* the stance before heel-off */
    }
    /* the swing's contacts, from toe-off (CL's release) to heel strike (the heel arms CL):
       one that ends is pending; one that begins within WM_WALKER_BOUNCE_S of the last one's
       end is its bounce (of the toe-off's contact: the stance's; of a scuff: the same scuff),
       and so is a forefoot's touch that ends within it before the heel strikes (the landing);
       the swing's pending ones count at its heel strike */
    if (was && !k->walkmech_mode.cl.engaged) { /* toe-off: the foot may still touch */
        b->wm_swing = 1;
        b->wm_pending = 0;
        b->wm_touch = k->step_out.contacts[0] > 0 ? 2 : 0;
        b->wm_last = 2; /* a touch within WM_WALKER_BOUNCE_S is the toe-off's bounce */
        b->wm_since_end = WM_R(0.0);
    } else if (!b->wm_swing) {
        /* stance */
    } else if (k->walkmech_mode.cl.armed) { /* heel strike */
        if (!b->wm_touch && b->wm_pending > 0 && b->wm_since_end < WM_WALKER_BOUNCE_S)
            --b->wm_pending; /* (the last contact that ended was then a scuff) */
        if (res->n_td[0] + res->n_td[1] >= 4) {
            res->walkmech_swing_contacts += b->wm_pending;
            ++res->walkmech_swings;
        }
        b->wm_pending = b->wm_touch = b->wm_swing = 0;
    } else if (k->step_out.contacts[0] > 0) {
        if (!b->wm_touch) {
            const int bounce = b->wm_since_end < WM_WALKER_BOUNCE_S; /* wm_last is 1 or 2 here */
            b->wm_touch = bounce ? b->wm_last : 1;
            if (bounce && b->wm_last == 1) --b->wm_pending;
        }
    } else if (b->wm_touch) {
        if (b->wm_touch == 1) ++b->wm_pending;
        b->wm_last = b->wm_touch;
        b->wm_touch = 0;
        b->wm_since_end = WM_R(0.0);
    } else {
        b->wm_since_end += h;
    }
    b->wm_storage = e;
}

/* The run's start: the work's fields, the knee the biped sees, the gimbal, the controller's
   first sample (the delays seeded with the initial sensors). */
static inline wm_status wm_walker_start_(const wm_walker_t *w, wm_walker_work *k, wm_walker_books *b,
                                         wm_walker_result *res)
{
    wm_status st;
    int leg, i;
    k->model = w;
    k->sim.model = &w->body;
    k->sim.tracking = NULL;
    k->sim.tau = k->tau;
    k->r3r60.r3r60 = &w->knee;
    k->r3r60.loaded = 0;
    k->knee = w->knee_kind == WM_WALKER_KNEE_3R60_SWITCH ? wm_walker_knee_3r60_(&k->r3r60) : w->knee;
    k->sim.knee = w->knee_kind == WM_WALKER_KNEE_INTACT || w->knee_kind == WM_WALKER_KNEE_WALKMECH ? NULL : &k->knee;
    k->walkmech_mode = wm_walkmech_leg_mode_init();
    k->slider_rate = WM_R(0.0);
    k->sim.hip_path = NULL;
    k->sim.knee_state = wm_knee_state_init();
    k->sim.contact = wm_biped_contact_init();
    k->sim.work = &k->eval;
    for (i = 0; i < WM_BIPED_GENERATORS; ++i) k->tau[i] = WM_R(0.0);
    res->t_collision = res->t_detect = WM_R(-1.0);
    wm_bodies_zero_(&k->gimbal, sizeof k->gimbal);
    k->gimbal.gamma = k->gimbal.gamma_detect = w->cmg.cmg.gamma0;
    k->gimbal.fall_until = WM_R(-1.0);
    k->obstacle_force = WM_R(0.0);
    k->grf_peak[0] = k->grf_peak[1] = WM_R(0.0);
    if (w->cmg.on) (void)wm_trip_init(&w->cmg.trip, &k->gimbal.filters, &k->gimbal.trip); /* checked */
    if ((st = wm_walker_eval_(k, WM_R(0.0), k->y, k->rk, &k->out)) != WM_OK) return st;
    for (leg = 0; leg < 2; ++leg) {
        for (i = 0; i < WM_WALKER_MUSCLES; ++i) k->stim[leg][i] = w->reflex[leg].s0;
        (void)wm_walker_sensors_(k, k->y, &k->out, k->stim[leg], leg, &k->in[leg]);
        /* wm_walker_check bounded both lines' delays to their capacity at control_dt, and the
           sensors of a finite state are finite: neither can fail */
        (void)wm_reflex_init(&w->reflex[leg], w->control_dt, w->seeded_delays ? &k->in[leg] : NULL,
                             &k->reflex[leg]);
        (void)wm_delay_init(&k->stand_delay[leg], w->stand.delay, w->control_dt, WM_R(0.0));
        b->down[leg] = k->in[leg].contact;
        b->run[leg] = 0;
        b->pa_max[leg] = WM_R(0.0);
        b->imp[leg][0] = b->imp[leg][1] = b->imp[leg][2] = WM_R(0.0);
        b->ankle_at_change[leg] = b->ankle_work[leg] = b->force_peak[leg] = WM_R(0.0);
        b->knee_peak[leg] = WM_R(-1e30);
    }
    b->sigma_peak = WM_R(0.0);
    b->wm_g = b->wm_from = b->wm_lost = b->wm_storage = WM_R(0.0);
    b->wm_knee = WM_R(-1e30);
    b->wm_swing = b->wm_touch = b->wm_last = b->wm_pending = 0;
    b->wm_since_end = WM_R(0.0);
    if (w->walkmech.on) {
        (void)wm_walker_walkmech_mode_(k, k->y);
        b->wm_storage = wm_walker_walkmech_storage_(k, k->eval.kin, k->y);
    }
    return WM_OK;
}

/* The discrete state ROS2's kept Jacobian depends on: each contact point's stick state, the
   points in contact of each foot, the 3R60's element, WalkMECH's linkage and slider latches (a
   change forms a new Jacobian). */
static inline unsigned long wm_walker_discrete_(const wm_walker_work *k, const wm_biped_out *o)
{
    unsigned long sig = WM_CAST(unsigned long, o->contacts[0]) | (WM_CAST(unsigned long, o->contacts[1]) << 4) |
                        (WM_CAST(unsigned long, k->r3r60.loaded != 0) << 8) |
                        (WM_CAST(unsigned long, k->walkmech_mode.cl.engaged != 0) << 29) |
                        (WM_CAST(unsigned long, k->walkmech_mode.slider.front_inner != 0) << 30) |
                        (WM_CAST(unsigned long, k->walkmech_mode.slider.back_inner != 0) << 31);
    int leg, c;
    for (leg = 0; leg < 2; ++leg)
        for (c = 0; c < WM_BIPED_CONTACTS; ++c)
            if (k->sim.contact.anchored[leg][c]) sig |= 1UL << (9 + leg * WM_BIPED_CONTACTS + c);
    return sig;
}

/* The result of the run so far: the sums of k->acc with their means taken. */
static void wm_walker_result_of_(const wm_walker_work *k, wm_walker_result *res)
{
    int i;
    *res = k->acc;
    if (res->quality_samples) res->trunk_lean_mean /= WM_CAST(wm_real, res->quality_samples);
    if (res->quality_toe_offs) {
        res->toe_off_ankle /= WM_CAST(wm_real, res->quality_toe_offs);
        res->stance_ankle_work /= WM_CAST(wm_real, res->quality_toe_offs);
        res->stance_peak_force_mean /= WM_CAST(wm_real, res->quality_toe_offs);
    }
    if (res->quality_swings) res->swing_knee_peak /= WM_CAST(wm_real, res->quality_swings);
    if (res->prosthetic_stances) res->prosthetic_stance_flexion /= WM_CAST(wm_real, res->prosthetic_stances);
    if (res->prosthetic_swings) res->prosthetic_swing_flexion /= WM_CAST(wm_real, res->prosthetic_swings);
    if (res->walkmech_pushoffs) {
        res->walkmech_pushoff_g /= WM_CAST(wm_real, res->walkmech_pushoffs);
        res->walkmech_from_storage /= WM_CAST(wm_real, res->walkmech_pushoffs);
        res->walkmech_cl_lost /= WM_CAST(wm_real, res->walkmech_pushoffs);
    }
    res->t_end = WM_CAST(wm_real, k->taken) * k->h;
    res->distance = k->y[0] - k->x0;
    res->speed = res->t_end > WM_R(0.0) ? res->distance / res->t_end : WM_R(0.0);
    for (i = 0; i < WM_WALKER_STATES; ++i) res->y[i] = k->y[i];
}

/* The work's pointers into itself and to the model (a copied work's point at the original). */
static void wm_walker_bind_(const wm_walker_t *w, wm_walker_work *k)
{
    k->model = w;
    k->sim.model = &w->body;
    k->sim.tau = k->tau;
    k->sim.work = &k->eval;
    k->r3r60.r3r60 = &w->knee;
    k->knee = w->knee_kind == WM_WALKER_KNEE_3R60_SWITCH ? wm_walker_knee_3r60_(&k->r3r60) : w->knee;
    k->sim.knee = w->knee_kind == WM_WALKER_KNEE_INTACT || w->knee_kind == WM_WALKER_KNEE_WALKMECH ? NULL : &k->knee;
    k->stepper.ctx = k;
    k->stepper.work = w->ros2 ? k->ros2 : k->rk;
}

WM_API wm_status wm_walker_begin(const wm_walker_t *w, const wm_real *y0, wm_walker_work *k)
{
    wm_status st;
    int i;
    if (!w || !k) return WM_EINVAL;
    k->magic = 0;
    wm_bodies_zero_(&k->acc, sizeof k->acc);
    if ((st = wm_walker_check(w)) != WM_OK) return k->acc.status = st;
    if (y0) {
        for (i = 0; i < WM_WALKER_STATES; ++i) k->y[i] = y0[i];
        if (!wm_all_finite_(k->y, WM_WALKER_STATES)) return k->acc.status = WM_ENONFINITE;
    } else if ((st = wm_walker_init(w, k->y)) != WM_OK) {
        return k->acc.status = st;
    }
    k->mass = wm_walker_mass(w);
    /* wm_walker_check: h <= control_dt <= 2 ms, so 1 <= steps_per_control <= 2000 */
    k->steps_per_control = WM_CAST(int, w->control_dt / w->h + WM_R(0.5));
    k->dtc = w->h * WM_CAST(wm_real, k->steps_per_control);
    k->h = w->h;
    k->control_dt = w->control_dt;
    k->knee_kind = WM_CAST(int, w->knee_kind);
    k->cmg_on = w->cmg.on;
    k->walkmech_on = w->walkmech.on;
    k->ros2_on = w->ros2;
    if ((st = wm_walker_start_(w, k, &k->books, &k->acc)) != WM_OK) return k->acc.status = st;
    if (w->ros2) { /* the biped's positions, then their rates, lead the state */
        k->stepper = wm_ros2_make_mechanical(WM_WALKER_STATES, WM_BIPED_DOF, WM_BIPED_DOF, wm_walker_rhs_, NULL,
                                             k, k->ros2);
        k->stepper.jac_reuse = w->jac_reuse;
    } else {
        k->stepper = wm_rk4_make(WM_WALKER_STATES, wm_walker_rhs_, k, k->rk);
    }
    k->x0 = k->y[0];
    k->taken = k->samples = 0;
    k->discrete = 0;
    k->ended = 0;
    k->magic = WM_WALKER_BEGUN;
    return WM_OK;
}

WM_API wm_status wm_walker_advance(const wm_walker_t *w, wm_walker_work *k, wm_real t_goal,
                                   wm_walker_result *res, wm_walker_observer obs, void *obs_ctx)
{
    wm_walker_result *acc;
    wm_real t, n_real;
    wm_status st = WM_OK;
    long target;
    int leg, i;
    if (!w || !k || !res) return WM_EINVAL;
    if (k->magic != WM_WALKER_BEGUN) {
        wm_bodies_zero_(res, sizeof *res);
        return res->status = WM_EINVAL;
    }
    acc = &k->acc;
    if (!wm_isfinite(t_goal)) {
        wm_walker_result_of_(k, res);
        return res->status = WM_EDOMAIN;
    }
    if (w->h < k->h || w->h > k->h || w->control_dt < k->control_dt || w->control_dt > k->control_dt ||
        WM_CAST(int, w->knee_kind) != k->knee_kind ||
        w->cmg.on != k->cmg_on || w->walkmech.on != k->walkmech_on || w->ros2 != k->ros2_on) {
        wm_walker_result_of_(k, res); /* another model's structure: the run is not its */
        return res->status = WM_EDOMAIN;
    }
    if ((st = wm_walker_check(w)) != WM_OK) {
        wm_walker_result_of_(k, res);
        return res->status = st;
    }
    n_real = t_goal / k->dtc + WM_R(0.5);
    if (!(n_real < WM_R(1e9))) { /* over 1e9 control samples */
        wm_walker_result_of_(k, res);
        return res->status = WM_ERANGE;
    }
    target = n_real > WM_R(0.0) ? WM_CAST(long, n_real) : 0;
    wm_walker_bind_(w, k);
    t = WM_CAST(wm_real, k->taken) * w->h;
    while (!k->ended && k->samples < target) {
        wm_real p_met = WM_R(0.0);
        /* the controller: sensors at t, stimulations held until the next sample */
        if ((st = wm_walker_eval_(k, t, k->y, k->rk, &k->out)) != WM_OK) break; /* torques, outputs at t */
        for (leg = 0; leg < 2; ++leg) {
            p_met += wm_walker_sensors_(k, k->y, &k->out, k->stim[leg], leg, &k->in[leg]);
            if ((st = wm_reflex_step(&w->reflex[leg], &k->reflex[leg], &k->in[leg], k->stim[leg])) != WM_OK)
                break;
            if (w->stand.kp > WM_R(0.0)) wm_walker_stand_(k, &k->out, leg);
        }
        if (st != WM_OK) break;
        if (k->obstacle_force > WM_R(0.0) && acc->t_collision < WM_R(0.0)) acc->t_collision = t;
        if (w->cmg.on) wm_walker_cmg_control_(k, t, k->y, &k->out, k->in, acc);
        if (obs) obs(obs_ctx, t, k->y, &k->out, WM_CAST(const wm_real(*)[WM_WALKER_MUSCLES], k->stim));
        /* the books of this sample: metabolic energy, stops, gait events, stance metrics */
        acc->metabolic += p_met * k->dtc;
        for (i = 0; i < WM_BIPED_GENERATORS - 1; ++i) acc->stop_torque += wm_fabs(k->stop[i]) * k->dtc;
        wm_walker_events_(w, k, t, k->dtc, k->mass, &k->books, acc);
        if (acc->n_td[0] + acc->n_td[1] >= 4) {
            acc->trunk_lean_mean += k->in[0].trunk;
            ++acc->quality_samples;
        }
        k->grf_peak[0] = k->grf_peak[1] = WM_R(0.0); /* the next control period's */
        if (w->knee_kind == WM_WALKER_KNEE_3R60_SWITCH) { /* the stance element engages at a touchdown near extension */
            if (!k->in[0].contact) k->r3r60.loaded = 0;
            else if (!k->r3r60.loaded && k->in[0].knee <= WM_WALKER_EBS_MAX) k->r3r60.loaded = 1;
        }
        { /* the knee's element switched: a new Jacobian */
            const unsigned long now = wm_walker_discrete_(k, &k->step_out);
            if (now != k->discrete) wm_ros2_refresh(&k->stepper);
            k->discrete = now;
        }
        /* the steps of the control period */
        for (i = 0; i < k->steps_per_control && st == WM_OK; ++i) {
            if (w->cmg.on && (st = wm_walker_gimbal_step_(k, k->y, w->h)) != WM_OK) break;
            st = wm_rk4_step(&k->stepper, t, w->h, k->y, k->y);
            ++k->taken;
            t = WM_CAST(wm_real, k->taken) * w->h; /* by count: no drift in float */
            if (st == WM_OK) { /* the discrete state, and the feet's force at every step */
                unsigned long now;
                wm_biped_update_out(&k->sim, t, k->y, &k->step_out);
                if (w->walkmech.on) wm_walker_walkmech_books_(k, &k->books, acc, w->h);
                if ((now = wm_walker_discrete_(k, &k->step_out)) != k->discrete) wm_ros2_refresh(&k->stepper);
                k->discrete = now;
                for (leg = 0; leg < 2; ++leg) {
                    const wm_real f = k->step_out.grf[leg].z / (k->mass * w->body.gravity);
                    if (f > k->grf_peak[leg]) k->grf_peak[leg] = f;
                    if (f > acc->peak_force_bw) acc->peak_force_bw = f;
                }
            }
        }
        ++k->samples;
        if (st != WM_OK) break;
        if (k->y[1] < w->fall_height || k->y[1] > w->fly_height || wm_fabs(k->y[2]) > WM_R(1.0)) {
            acc->fell = 1;
            break;
        }
    }
    if (st != WM_OK || acc->fell) {
        k->ended = 1;
        if (st != WM_OK) acc->status = st;
    }
    wm_walker_result_of_(k, res);
    return res->status;
}

WM_API wm_status wm_walker_run(const wm_walker_t *w, const wm_real *y0, wm_real duration,
                               wm_walker_work *k, wm_walker_result *res, wm_walker_observer obs,
                               void *obs_ctx)
{
    wm_status st;
    if (!w || !k || !res) return WM_EINVAL;
    wm_bodies_zero_(res, sizeof *res);
    if ((st = wm_walker_check(w)) != WM_OK) return res->status = st;
    if (!wm_isfinite(duration) || duration < WM_R(0.0)) return res->status = WM_EDOMAIN;
    if (!(duration / (w->h * WM_CAST(wm_real, WM_CAST(int, w->control_dt / w->h + WM_R(0.5)))) + WM_R(0.5) <
          WM_R(1e9)))
        return res->status = WM_ERANGE; /* over 1e9 control samples */
    if ((st = wm_walker_begin(w, y0, k)) != WM_OK) return res->status = st;
    return wm_walker_advance(w, k, duration, res, obs, obs_ctx);
}

/* Timmers eq 3 (wm_gait_cost) with Table I's weights (epsilon 0: the CMG term off): the cost
   of transport over the distance walked (at least 1 cm), the speed's distance from v_ref, the
   stop torques, and the share of the run not walked, delta (duration / t_end - 1).
   by_distance != 0 measures that share by distance instead, delta (v_ref duration / distance
   - 1)+ (our variant for a search: a walker that stands still for the whole run then costs as
   much as one that falls at once). A failed run (a status other than WM_OK), a NULL or a
   non-finite term costs 1e5 duration / t_end + 1e6: every run gets a finite cost. */
static wm_real wm_walker_cost_(const wm_walker_t *w, const wm_walker_result *r, wm_real duration,
                               int by_distance, int fall_prevention)
{
    const wm_gait_cost_weights weights = wm_gait_cost_weights_default(fall_prevention);
    wm_gait_cost_terms c;
    wm_real d, t_end, j = WM_R(0.0);
    if (!w || !r || !wm_isfinite(duration) || !(duration >= WM_R(0.0))) return WM_R(1e30);
    d = r->distance > WM_R(0.01) ? r->distance : WM_R(0.01);
    t_end = r->t_end > w->control_dt ? r->t_end : w->control_dt;
    c.cot = r->metabolic / (wm_walker_mass(w) * d); /* eq 3's first term over the distance */
    c.v_avg = r->speed;
    c.v_ref = w->v_ref;
    c.stop_torque_sum = r->stop_torque;
    c.dh_max = fall_prevention ? r->dh_max : WM_R(0.0);
    if (by_distance) { /* delta (t_sim / t_end - 1) = delta max(v_ref T / d - 1, 0) */
        c.t_sim = WM_R(1.0) + wm_walker_fmax_(w->v_ref * duration / d - WM_R(1.0), WM_R(0.0));
        c.t_end = WM_R(1.0);
    } else {
        c.t_sim = duration;
        c.t_end = t_end;
    }
    if (r->status != WM_OK || wm_gait_cost(&weights, &c, &j) != WM_OK)
        j = WM_R(1e5) * duration / t_end + WM_R(1e6);
    return wm_isfinite(j) ? j : WM_R(1e30);
}

WM_API wm_real wm_walker_cost(const wm_walker_t *w, const wm_walker_result *r, wm_real duration,
                              int by_distance)
{
    return wm_walker_cost_(w, r, duration, by_distance, 0);
}

WM_API wm_real wm_walker_fall_cost(const wm_walker_t *w, const wm_walker_result *r, wm_real duration)
{
    return wm_walker_cost_(w, r, duration, 0, 1);
}

#endif /* WM_DECLARATIONS_ONLY */

#ifdef __cplusplus
}
#endif

#endif /* WM_BODIES_H */
