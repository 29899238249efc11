/* muscle.h - walkmech module: the Geyer Hill-type muscle-tendon unit (MTU), activation
   dynamics, moment arms and MTU length, the Umberger metabolic rate, the muscle tables of
   Timmers Appendix C, and Geyer & Herr 2010's reflex control with its transport delays.

   Part of walkmech 0.1.0 (MIT license, see walkmech.h). Configure as for walkmech.h (WM_FLOAT,
   WM_API, math wrappers) before including; this module includes walkmech.h and no other module.

   THE MODEL (Timmers App. C-1: Geyer, Seyfarth & Blickhan 2003; Geyer & Herr 2010; Song &
   Geyer 2015), as docs/readings.md ("The muscle model", readings 4 and 5) corrects the
   garbled lines:
     contractile element (CE) in series with a tendon (SE), a parallel element (PE) and a
     buffer element (BE) that keeps the CE from collapsing. Normalised units:
       l = l_CE / l_opt                 CE length
       e = (l_SE - l_slack) / l_slack   tendon strain
       v = v_CE / (v_max l_opt)         CE velocity, v_max > 0 in l_opt/s, v < 0 shortening
     f_l(l)  = exp(c |(l - 1)/w|^3)                            force-length (Timmers C-3)
     f_v(v)  = (1 + v)/(1 - K v)                    v < 0      force-velocity (Timmers C-4,
             = N + (N - 1)(v - 1)/(7.56 K v + 1)    v >= 0       v_max as a positive magnitude)
     f_PE(l) = ((l - 1)/w)^2 for l > 1                        parallel element
     f_BE(l) = ((l - (1 - w))/(w/2))^2 for l < 1 - w          buffer element (Geyer 2003)
     f_SE(e) = (e / eps_ref)^2 for e > 0                      tendon
     F_SE = F_max (f_v (a f_l + f_PE) - f_BE),  F_MTU = F_SE   force balance (Timmers C-1, C-2)
   The state of a muscle is l_CE (and its activation a): given l_MTU, l_CE and a the balance is
   solved for f_v, inverted exactly for v, and l_CE' = v v_max l_opt.

   CONVENTIONS
     Lengths in m, forces in N, velocities in m/s (v_CE > 0 lengthening), angles in rad.
     Joint angles are the library's (walkmech.h): hip FLEXION, knee FLEXION and ankle
     DORSIFLEXION positive, the senses of prosthesis.h's knees, the biped's generators and
     Winter's data; HAB and HAD's hip angle is abduction (a frontal-plane angle, positive
     outward). Timmers prints Table C-2 in App. A-1's convention (hip extension and ankle
     plantarflexion positive): wm_muscle_geometry converts its hip and ankle rows once, at
     their definition. A moment arm here is -d l_MTU / d phi: the torque the MTU force applies
     to the joint in the +phi sense is arm * F_MTU (virtual work). Geyer's models apply r F without the factor
     rho that the length change carries; ours is the energy-consistent torque.

   ROBUSTNESS (our documented guards)
     - the activation in the force balance is at least shape.a_min (0.01, as Geyer's models),
       and the balance's denominator a f_l + f_PE is at least WM_MUSCLE_MIN_DENOM, so that
       l_CE' stays finite at zero activation far from l_opt;
     - beyond f_v = N the inverse of the printed curve runs towards its asymptote
       N + (N - 1)/(7.56 K), where v grows without bound. The inverse used is exact up to N
       and continues beyond it on the tangent at N: v = 1 + (f - N)(1 + 7.56 K)/(N - 1),
       continuous with a continuous slope (Geyer's Simulink library uses a different
       continuation, v = 0.01 (f - N) + 1, per docs/readings.md).

   API
     wm_muscle_shape_default, wm_muscle_shape_check   shared constants w, c, N, K, eps_ref, tau
     wm_muscle_fl, _fv, _fv_inverse, _fpe, _fbe, _fse  normalised curves with derivatives
     wm_muscle_derivative                              l_CE' and the MTU force
     wm_muscle_equilibrium                             static l_CE for l_MTU and a (v_CE = 0)
     wm_muscle_activation_rate                         a' = (s - a)/tau
     wm_muscle_arm_length, wm_muscle_mtu_length,       MTU length and moment arms from joint
     wm_muscle_joint_torques                           angles; torques from the MTU force
     wm_muscle_params, wm_muscle_geometry, wm_muscle_name   Timmers Tables C-2 and C-3
     wm_muscle_mass, wm_muscle_metabolic_rate, wm_muscle_metabolic_total   Umberger 2010
     wm_delay_*                                        pure transport delays (ring buffers)
     wm_reflex_*                                       Geyer & Herr 2010's reflex control of a
                                                       leg's seven muscles

   EXAMPLE
     wm_muscle_shape_t sh = wm_muscle_shape_default();
     const wm_muscle_t *sol = wm_muscle_params(WM_MUSCLE_SOL);
     wm_real l_ce, l_mtu = sol->l_opt + sol->l_slack * WM_R(1.04);
     wm_muscle_equilibrium(sol, &sh, l_mtu, WM_R(1.0), &l_ce);   // l_ce = l_opt: F = F_max
*/
#ifndef WM_MUSCLE_H
#define WM_MUSCLE_H

#include "walkmech.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Floor of the force balance's denominator a f_l + f_PE (our guard, see ROBUSTNESS). */
#define WM_MUSCLE_MIN_DENOM WM_R(1e-9)
/* Bisection steps of wm_muscle_equilibrium (halves the bracket each: far below 1e-15). */
#ifndef WM_MUSCLE_EQ_MAX_ITER
#define WM_MUSCLE_EQ_MAX_ITER 200
#endif
/* Joint angles are clamped to +-WM_MUSCLE_ANGLE_LIMIT rad before the geometry is evaluated (a
   documented clamp: no joint turns 16 times around, and the cosine arm stays finite). */
#define WM_MUSCLE_ANGLE_LIMIT WM_R(100.0)
/* Least |phi_min - phi_max| of a variable moment arm, rad (closer angles make its shape
   factor s unbounded). */
#define WM_MUSCLE_MIN_ARM_SPAN WM_R(1e-3)

/* Shared constants of the Geyer model, with the ranges wm_muscle_shape_check accepts. */
typedef struct wm_muscle_shape_t {
    wm_real w;          /* width of f_l, in l_opt (0.56), [1e-3, 1) */
    wm_real c;          /* ln(0.05): f_l(1 +- w) = 0.05, [-1e3, 0) */
    wm_real N;          /* eccentric force enhancement (1.5), (1, 100] */
    wm_real K;          /* curvature of f_v (5), [1e-3, 1e3] */
    wm_real eps_ref;    /* tendon strain at F_max (0.04), [1e-4, 1] */
    wm_real tau_act;    /* activation time constant, s (0.01), [1e-4, 10] */
    wm_real tau_deact;  /* deactivation time constant, s (0.01; Geyer uses one tau), [1e-4, 10] */
    wm_real s_min;      /* lower clip of the stimulation (0.01) */
    wm_real a_min;      /* least activation in the force balance (0.01) */
} wm_muscle_shape_t;

/* The constants of the muscle model (docs/readings.md; Timmers Table C-1 text, eps_ref printed
   there; w, c, N, K and tau from Geyer & Herr 2010 and Timmers' parameter files). */
WM_API wm_muscle_shape_t wm_muscle_shape_default(void);
WM_API wm_status wm_muscle_shape_check(const wm_muscle_shape_t *s);

/* One muscle's physiological parameters (Timmers Table C-3). */
typedef struct wm_muscle_t {
    wm_real f_max;      /* maximum isometric force, N, > 0 */
    wm_real v_max;      /* maximum shortening velocity, l_opt/s, > 0 */
    wm_real l_opt;      /* optimal CE length, m, > 0 */
    wm_real l_slack;    /* tendon slack length, m, > 0 */
    wm_real ft_pct;     /* fast-twitch fibres, %, 0..100 */
} wm_muscle_t;

WM_API wm_status wm_muscle_check(const wm_muscle_t *m);

/* ---- normalised curves; each returns the value and (if d != NULL) its derivative ---- */
WM_API wm_real wm_muscle_fl(const wm_muscle_shape_t *s, wm_real l, wm_real *d);
WM_API wm_real wm_muscle_fv(const wm_muscle_shape_t *s, wm_real v, wm_real *d);
/* Inverse of f_v for f >= 0 (f < 0 is read as 0, giving v = -1), with the continuation
   beyond N of ROBUSTNESS; *d = dv/df. */
WM_API wm_real wm_muscle_fv_inverse(const wm_muscle_shape_t *s, wm_real f, wm_real *d);
WM_API wm_real wm_muscle_fpe(const wm_muscle_shape_t *s, wm_real l, wm_real *d);
WM_API wm_real wm_muscle_fbe(const wm_muscle_shape_t *s, wm_real l, wm_real *d);
WM_API wm_real wm_muscle_fse(const wm_muscle_shape_t *s, wm_real e, wm_real *d);

/* ---- MTU dynamics ---- */
typedef struct wm_muscle_rate {
    wm_real l_ce_dot;   /* CE velocity, m/s (> 0 lengthening) */
    wm_real f_mtu;      /* MTU (= tendon) force, N, >= 0 */
    wm_real f_ce;       /* active CE force F_max a f_l f_v, N */
    wm_real v;          /* normalised CE velocity */
    wm_real f_l, f_v;   /* curve values at this state */
    wm_real l;          /* normalised CE length */
} wm_muscle_rate;

/* The state derivative of one MTU: from l_MTU (m), l_CE (m, > 0) and activation a (clipped
   to [a_min, 1]) to l_CE' and the forces. WM_EINVAL (NULL), WM_ENONFINITE, WM_EDOMAIN
   (l_CE <= 0), WM_ERANGE (a strain or force that overflows, e.g. a tendon slack length of
   1e-300 m); the outputs are zero on any error. */
WM_API wm_status wm_muscle_derivative(const wm_muscle_t *m, const wm_muscle_shape_t *s,
                                      wm_real l_mtu, wm_real l_ce, wm_real a,
                                      wm_muscle_rate *out);

/* The partials of one MTU's state derivative with respect to its inputs, for an implicit
   stepper's Jacobian: l_CE' and F_MTU of l_MTU, l_CE and a. At a kink of a curve (the tendon's
   slack, the buffer's and the parallel element's edges, the force-velocity branches) the
   branch that holds gives them; where a is clipped or the denominator is floored, the clipped
   input's partial is 0. */
typedef struct wm_muscle_partials {
    wm_real dlce_dot_dlmtu, dlce_dot_dlce, dlce_dot_da; /* 1/s, 1/s, m/s */
    wm_real df_dlmtu, df_dlce, df_da;                   /* N/m, N/m, N */
} wm_muscle_partials;
/* wm_muscle_derivative's rates (out) and their partials (d), from the curves' own derivatives
   (the chain rule through f_v = (f_SE + f_BE) / (a f_l + f_PE) and its inverse). Statuses as
   wm_muscle_derivative's (WM_ERANGE also for a partial that overflows); zero outputs on error. */
WM_API wm_status wm_muscle_derivative_partials(const wm_muscle_t *m, const wm_muscle_shape_t *s,
                                               wm_real l_mtu, wm_real l_ce, wm_real a, wm_muscle_rate *out,
                                               wm_muscle_partials *d);

/* Static equilibrium: the l_CE at which the force balance holds with v_CE = 0 (f_v = 1) for
   this l_MTU and activation, by bisection over a bracket that always holds a sign change:
   from l_CE -> 0 (the buffer element and a stretched tendon push) to the larger of tendon
   slack and the buffer's edge (1 - w) l_opt (the CE pulls). Needs l_MTU > l_slack
   (else WM_EDOMAIN: a slack MTU has no unique l_CE). */
WM_API wm_status wm_muscle_equilibrium(const wm_muscle_t *m, const wm_muscle_shape_t *s,
                                       wm_real l_mtu, wm_real a, wm_real *l_ce);

/* Activation dynamics (Timmers C-5): a' = (s - a)/tau, s clipped to [s_min, 1]; tau is
   tau_act while s > a and tau_deact otherwise. */
WM_API wm_real wm_muscle_activation_rate(const wm_muscle_shape_t *sh, wm_real a, wm_real s);

/* ---- geometry (Timmers Table C-2; docs/readings.md, "The muscle model") ---- */
typedef enum wm_arm_kind {
    WM_ARM_NONE = 0,      /* the muscle does not span this joint */
    WM_ARM_CONSTANT = 1,  /* r = r0 */
    WM_ARM_VARIABLE = 2   /* r(phi) = r_max cos(s (phi - phi_max)), s from r(phi_min) = r_min */
} wm_arm_kind;

typedef struct wm_muscle_arm_t {
    wm_arm_kind kind;
    wm_real r0;          /* constant moment arm, m */
    wm_real r_max;       /* variable arm at phi_max, m */
    wm_real r_min;       /* variable arm at phi_min, m */
    wm_real phi_max;     /* rad */
    wm_real phi_min;     /* rad */
    wm_real phi_ref;     /* angle at which l_MTU = l_opt + l_slack, rad */
    wm_real rho;         /* length-change factor (Timmers prints percent: 70 -> 0.70) */
    int d;               /* +1: the MTU lengthens as phi grows; -1: it shortens */
} wm_muscle_arm_t;

#define WM_MUSCLE_JOINTS 3 /* hip, knee, ankle */
enum { WM_JOINT_HIP = 0, WM_JOINT_KNEE = 1, WM_JOINT_ANKLE = 2 };

typedef struct wm_muscle_geometry_t {
    wm_muscle_arm_t joint[WM_MUSCLE_JOINTS]; /* HAB and HAD span the hip in abduction */
} wm_muscle_geometry_t;

/* Length change of the MTU over one joint from phi_ref (m); *arm = -d(dl)/d(phi) (m). */
WM_API wm_real wm_muscle_arm_length(const wm_muscle_arm_t *j, wm_real phi, wm_real *arm);
/* d(arm)/d(phi) of wm_muscle_arm_length's arm (1/rad times m): the moment-arm chain's second
   link for a Jacobian (the torque arm F_MTU has the partial d(arm)/d(phi) F_MTU + arm dF/dphi).
   0 for a constant arm, a joint not spanned, and an angle beyond the clamp. */
WM_API wm_real wm_muscle_arm_rate(const wm_muscle_arm_t *j, wm_real phi);
/* l_MTU = l_slack + l_opt + sum of the joints' length changes; arm[i] (may be NULL) gets each
   joint's moment arm (0 for joints the muscle does not span). */
WM_API wm_real wm_muscle_mtu_length(const wm_muscle_t *m, const wm_muscle_geometry_t *g,
                                    const wm_real phi[WM_MUSCLE_JOINTS],
                                    wm_real arm[WM_MUSCLE_JOINTS]);
/* tau[i] = arm[i] F_MTU: the torques the MTU applies to the joints (+phi sense). */
WM_API void wm_muscle_joint_torques(const wm_real arm[WM_MUSCLE_JOINTS], wm_real f_mtu,
                                    wm_real tau[WM_MUSCLE_JOINTS]);
WM_API wm_status wm_muscle_geometry_check(const wm_muscle_geometry_t *g);

/* ---- Timmers tables ---- */
typedef enum wm_muscle_id {
    /* healthy leg */
    WM_MUSCLE_HAB = 0, WM_MUSCLE_HAD, WM_MUSCLE_HFL, WM_MUSCLE_GLU, WM_MUSCLE_HAM,
    WM_MUSCLE_RF, WM_MUSCLE_VAS, WM_MUSCLE_BFSH, WM_MUSCLE_GAS, WM_MUSCLE_SOL, WM_MUSCLE_TA,
    /* amputated leg: hip muscles only; HAM and RF become mono-articular (Timmers II-B) */
    WM_MUSCLE_AMP_HAB, WM_MUSCLE_AMP_HAD, WM_MUSCLE_AMP_HFL, WM_MUSCLE_AMP_GLU,
    WM_MUSCLE_AMP_HAM, WM_MUSCLE_AMP_RF,
    WM_MUSCLE_COUNT
} wm_muscle_id;

/* Table C-3 (F_max, v_max, l_opt, l_slack, FT); NULL for an id out of range. */
WM_API const wm_muscle_t *wm_muscle_params(wm_muscle_id id);
/* Table C-2 attachments (with our sign d per joint, from each muscle's action); the amputated
   muscles keep their hip attachment only. NULL for an id out of range. */
WM_API const wm_muscle_geometry_t *wm_muscle_geometry(wm_muscle_id id);
WM_API const char *wm_muscle_name(wm_muscle_id id);

/* ---- metabolic rate (Timmers C-6..C-13; Umberger et al. 2003, Umberger 2010) ---- */
typedef struct wm_metabolic {
    wm_real h_am;   /* activation and maintenance heat rate, W */
    wm_real h_sl;   /* shortening / lengthening heat rate, W */
    wm_real w_ce;   /* positive mechanical work rate of the CE, W */
    wm_real total;  /* sum, W, >= 0 */
} wm_metabolic;

/* The model's options. OpenSim's Umberger2010MuscleMetabolicsProbe, which the default follows,
   caps the slow-twitch shortening heat rate at 100 W/kg (it binds beyond v_CE = -0.4 v_max
   for v_max = 12 l_opt/s) and holds the heat rate (activation-maintenance + shortening) of each
   muscle at 1 W/kg or more (Umberger et al. 2003, p. 104). Timmers C-10 prints neither. */
typedef struct wm_metabolic_t {
    wm_real aerobic_factor;     /* S: 1.5 for aerobic conditions (Umberger 2003), 1 anaerobic */
    wm_real max_st_shortening;  /* cap of the slow-twitch shortening heat rate, W/kg, >= 0;
                                   0 means no cap (Timmers C-10 as printed) */
    wm_real min_heat_rate;      /* floor of the heat rate per muscle, W/kg, >= 0 (0: none) */
} wm_metabolic_t;
/* The probe's defaults: S = 1.5, cap 100 W/kg, floor 1 W/kg. */
WM_API wm_metabolic_t wm_metabolic_default(void);
/* Timmers C-6..C-13 as printed: S = 1.5, no cap, no floor. */
WM_API wm_metabolic_t wm_metabolic_seed(void);
WM_API wm_status wm_metabolic_check(const wm_metabolic_t *o);

/* Muscle mass from F_max and l_opt: F_max / 0.25 MPa * 1059.7 kg/m^3 * l_opt (kg). */
WM_API wm_real wm_muscle_mass(const wm_muscle_t *m);
/* The rates for excitation u, activation a and a state from wm_muscle_derivative, with the
   default options (OpenSim's probe). The effective activation is A = u if u > a, else
   (u + a)/2; the fast-twitch fibres' v_max is the muscle's v_max and the slow ones'
   v_max / 2.5 (as the probe). The floor of the heat rate, when it binds, raises total above
   h_am + h_sl + w_ce. */
WM_API wm_metabolic wm_muscle_metabolic_rate(const wm_muscle_t *m, wm_real u, wm_real a,
                                             const wm_muscle_rate *r);
/* The same with the options o (e.g. wm_metabolic_seed() for the seed's variant). */
WM_API wm_metabolic wm_muscle_metabolic_rate_with(const wm_metabolic_t *o, const wm_muscle_t *m,
                                                  wm_real u, wm_real a, const wm_muscle_rate *r);
/* Sum of n muscles' rates. */
WM_API wm_metabolic wm_muscle_metabolic_total(const wm_metabolic *rates, size_t n);

/* ---- reflex control (Geyer & Herr 2010) ----
   The muscle-reflex controller of Geyer & Herr 2010 (IEEE TNSRE 18(3)) for one leg's seven
   muscles, as pure functions with caller-owned state, sampled at a fixed period dt (a
   controller's: 1 kHz, say). Sensors reach the spinal laws through pure transport delays
   (ring buffers, linearly interpolated): 20 ms for SOL, TA and GAS (the long loop), 10 ms for
   VAS and the knee (medium), 5 ms for HAM, GLU, HFL, the trunk and the leg load (short).
   Stance (the foot in contact):
     SOL = S0 + G_SOL F_SOL;  TA = S0 + G_TA [l_TA - loff_TA]+ - G_SOLTA F_SOL;  GAS = S0 + G_GAS F_GAS
     VAS = S0_VAS + G_VAS F_VAS - k_phi (phi_off - kappa), the last while the knee extends
           (kappa' < 0) with less flexion kappa than phi_off (the over-extension inhibition)
     trunk balance: P+ = [kp (theta - theta_ref) + kd theta']+, P- = [-(kp (theta - theta_ref)
           + kd theta')]+, E = clip01((S0_BAL + P+) load), F = clip01((S0_BAL + P-) load)
     HAM = S0 + E;  GLU = S0 + K_GLU E - dS DS;  HFL = F + dS DS
   (DS: this leg is the trailing one of a double support: both feet down, the other touched
   down while this one stood; feet that land at the same sample leave neither trailing; with
   trailing_mix the trailing leg's stimulations are lambda S_stance + (1 - lambda) S_swing,
   lambda = clip01(load): the Geyer-lab library's "Stimulation Mixing"); swing:
     HFL = S0 + G_HFL [l_HFL - loff_HFL]+ - G_HAMHFL [l_HAM - loff_HAM]+ + k_lean (theta - theta_ref)
     HAM = S0 + G_HAM F_HAM;  GLU = S0 + G_GLU F_GLU;  TA = S0 + G_TA [l_TA - loff_TA]+;
     SOL = GAS = VAS = S0
   Forces are F_MTU / F_max, lengths l_CE / l_opt, kappa the knee's flexion (the library's
   convention), theta the trunk's pitch (+ forward lean: in the swing HFL law the current
   one, as Timmers's "Swing Phase G&H" block and SCONE's GH2010 controller have it, or with
   lean_at_takeoff its value at this leg's take-off, held through the swing: our reading of
   Geyer's file); every stimulation is clipped to
   [0.01, 1]. Where the published implementations differ (docs/readings.md) the defaults say
   whose value they take. */
#ifndef WM_DELAY_MAX_SAMPLES
#define WM_DELAY_MAX_SAMPLES 64 /* 20 ms at 3 kHz */
#endif
typedef struct wm_delay_t {
    wm_real buf[WM_DELAY_MAX_SAMPLES];
    int n;          /* whole samples of the delay */
    wm_real frac;   /* and a fraction of one more, [0, 1) */
    int head;       /* the newest sample */
} wm_delay_t;
/* A delay of `delay` s at the sample period dt (delay / dt at most WM_DELAY_MAX_SAMPLES - 2;
   0 passes the input through), every past sample `initial`. WM_EINVAL, WM_ENONFINITE,
   WM_EDOMAIN (dt <= 0, delay < 0 or too long). */
WM_API wm_status wm_delay_init(wm_delay_t *d, wm_real delay, wm_real dt, wm_real initial);
/* Pushes this sample's x and returns x(t - delay), interpolated between the two samples
   around it: finite for any finite samples (two of opposite signs near the largest real are
   blended without forming their overflowing difference). */
WM_API wm_real wm_delay_push(wm_delay_t *d, wm_real x);

typedef enum wm_reflex_muscle {
    WM_REFLEX_SOL = 0, WM_REFLEX_TA, WM_REFLEX_GAS, WM_REFLEX_VAS, WM_REFLEX_HAM, WM_REFLEX_GLU,
    WM_REFLEX_HFL, WM_REFLEX_MUSCLES
} wm_reflex_muscle;

typedef struct wm_reflex_t {
    wm_real s0;                          /* pre-stimulation S0 */
    wm_real g_sol, g_solta, g_ta, loff_ta, g_gas;
    wm_real g_vas, s0_vas, k_phi, phi_off; /* phi_off: knee flexion, rad */
    wm_real kp, kd, s0_bal, theta_ref;   /* trunk balance: 1/rad, s, -, rad */
    wm_real k_glu, delta_s;              /* GLU's share of E; the double-support shift */
    wm_real g_hfl, loff_hfl, g_hamhfl, loff_ham, k_lean;
    wm_real g_ham, g_glu;                /* swing force feedback */
    wm_real delay_long, delay_mid, delay_short; /* s */
    int lean_at_takeoff;                 /* the swing hip flexor's lean term: 0 the current lean
                                            (Timmers's "Swing Phase G&H" block, SCONE's GH2010);
                                            1 the lean at this leg's take-off, held through the
                                            swing (our reading of Geyer's nms_model_ControlInit,
                                            "balance offset shift (Delta Theta at take-off)",
                                            GainDeltaTheta 2 %/deg = 1.146/rad, as a stimulation
                                            offset; his Simulink model is not public) */
    int trailing_mix;                    /* 1: the trailing leg of a double support gets
                                            lambda S_stance + (1 - lambda) S_swing, lambda its
                                            load clipped to [0, 1] (the Geyer-lab Simulink
                                            library's "Stimulation Mixing": Thatte's
                                            NeuroMuscularLibrary, Timmers); 0: stance laws only */
} wm_reflex_t;

/* One leg's sensors at one sample, undelayed. */
typedef struct wm_reflex_in {
    wm_real force[WM_REFLEX_MUSCLES];    /* F_MTU / F_max */
    wm_real length[WM_REFLEX_MUSCLES];   /* l_CE / l_opt */
    wm_real knee, knee_rate;             /* flexion, rad, rad/s */
    wm_real trunk, trunk_rate;           /* pitch from vertical, + forward lean, rad, rad/s */
    wm_real load;                        /* leg load relative to the HAT's weight, >= 0 (Geyer's
                                            thigh pressure sheet; not clipped at 1: the balance
                                            products are, as in the Geyer-lab library) */
    int contact, contact_contra;         /* this foot and the other on the ground */
} wm_reflex_in;

/* The delays and the double-support memory (about 13 x WM_DELAY_MAX_SAMPLES reals). */
typedef struct wm_reflex_state {
    wm_delay_t f_sol, f_gas, f_vas, f_ham, f_glu, l_ta, l_hfl, l_ham;
    wm_delay_t knee, knee_rate, trunk, trunk_rate, load;
    int was_down, contra_was_down, trailing;
    wm_real lean_takeoff;                /* the delayed trunk lean at the last stance sample, rad */
} wm_reflex_state;

/* Geyer's published parameter files for Geyer & Herr 2010 (nms_model_ControlInit.m): S0 0.01,
   G_SOL 1.2, G_SOLTA 0.4, G_TA 1.1, loff_TA 0.72, G_GAS 1.1, G_VAS 1.2, S0_VAS 0.08, k_phi 2,
   phi_off 10 deg of flexion, kp 1.91/rad, kd 0.2 s, S0_BAL 0.05, theta_ref 6 deg, dS 0.25,
   G_HFL 0.5, loff_HFL 0.65, G_HAMHFL 4, loff_HAM 0.85, G_HAM 0.65, G_GLU 0.5 (printed there);
   K_GLU 1 (the file has no such factor; Thatte's and Timmers' 0.7 is theirs); k_lean 1.15
   (the file's GainDeltaTheta = 2/100 180/pi = 1.146, the paper's Table 1 as SCONE quotes it) on
   the current lean (lean_at_takeoff 0, Timmers's and SCONE's form); delays 20, 10 and 5 ms; the trailing leg's mixing on (trailing_mix 1: the
   Geyer-lab Simulink library's "Stimulation Mixing", Thatte's and Timmers's models; Geyer's
   files hold parameters only). Expect to re-optimise them for another body. */
WM_API wm_reflex_t wm_reflex_default(void);
/* The paper's Table 1 set as SCONE's GH2010 controller (ControllerGH2010.scone) quotes it, where
   it differs from Geyer's file (wm_reflex_default): G_SOLTA 0.3, loff_TA 0.71, G_VAS 1.15,
   S0_VAS 0.09, kd 0.25 s, theta_ref 0.105 rad, G_HFL 0.35, loff_HFL 0.60, G_GLU 0.4 (swing);
   the rest as wm_reflex_default. */
WM_API wm_reflex_t wm_reflex_table1(void);
WM_API wm_status wm_reflex_check(const wm_reflex_t *r);
/* The state for sample period dt, every delay seeded with the initial sensors (no start-up
   transient; initial NULL: every delay starts at 0 and gives 0 until t = its delay, as
   Simulink's TransportDelay in Geyer's models does) and no double support remembered.
   WM_EINVAL (NULL r or s), and statuses as wm_delay_init's. */
WM_API wm_status wm_reflex_init(const wm_reflex_t *r, wm_real dt, const wm_reflex_in *initial,
                                wm_reflex_state *s);
/* One sample: pushes the sensors through the delays, then stim[7] (indexed by
   wm_reflex_muscle) from the delayed values. A NULL argument is WM_EINVAL; a non-finite
   sensor gives WM_ENONFINITE, S0 on every muscle, and leaves the state as it was; finite
   sensors so large that a law overflows (a gain times 1e308: Inf - Inf) give WM_ERANGE and S0
   on every muscle (the sample is in the delays). */
WM_API wm_status wm_reflex_step(const wm_reflex_t *r, wm_reflex_state *s, const wm_reflex_in *in,
                                wm_real *stim);

#ifndef WM_DECLARATIONS_ONLY
/* =============================================================================================
   Implementation
   =========================================================================================== */

WM_API wm_muscle_shape_t wm_muscle_shape_default(void)
{
    wm_muscle_shape_t s;
    s.w = WM_R(0.56);
    s.c = WM_R(-2.995732273553991); /* ln(0.05) */
    s.N = WM_R(1.5);
    s.K = WM_R(5.0);
    s.eps_ref = WM_R(0.04);
    s.tau_act = WM_R(0.01);
    s.tau_deact = WM_R(0.01);
    s.s_min = WM_R(0.01);
    s.a_min = WM_R(0.01);
    return s;
}

WM_API wm_status wm_muscle_shape_check(const wm_muscle_shape_t *s)
{
    if (!s) return WM_EINVAL;
    if (!wm_isfinite(s->w) || !wm_isfinite(s->c) || !wm_isfinite(s->N) || !wm_isfinite(s->K) ||
        !wm_isfinite(s->eps_ref) || !wm_isfinite(s->tau_act) || !wm_isfinite(s->tau_deact) ||
        !wm_isfinite(s->s_min) || !wm_isfinite(s->a_min))
        return WM_ENONFINITE;
    /* the ranges in which the curves stay finite at any normalised argument of physical size
       (a curvature of 1e-300 or a reference strain of a denormal would overflow them): far
       wider than any published Hill-type model's constants */
    if (!(s->w >= WM_R(1e-3)) || s->w >= WM_R(1.0) || !(s->c >= WM_R(-1e3)) || s->c >= WM_R(0.0) ||
        s->N <= WM_R(1.0) || s->N > WM_R(100.0) || !(s->K >= WM_R(1e-3)) || s->K > WM_R(1e3) ||
        !(s->eps_ref >= WM_R(1e-4)) || s->eps_ref > WM_R(1.0) || !(s->tau_act >= WM_R(1e-4)) ||
        !(s->tau_deact >= WM_R(1e-4)) || s->tau_act > WM_R(10.0) || s->tau_deact > WM_R(10.0) ||
        s->s_min < WM_R(0.0) || s->s_min > WM_R(1.0) || s->a_min <= WM_R(0.0) || s->a_min > WM_R(1.0))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_status wm_muscle_check(const wm_muscle_t *m)
{
    if (!m) return WM_EINVAL;
    if (!wm_isfinite(m->f_max) || !wm_isfinite(m->v_max) || !wm_isfinite(m->l_opt) ||
        !wm_isfinite(m->l_slack) || !wm_isfinite(m->ft_pct))
        return WM_ENONFINITE;
    if (m->f_max <= WM_R(0.0) || m->v_max <= WM_R(0.0) || m->l_opt <= WM_R(0.0) ||
        m->l_slack <= WM_R(0.0) || m->ft_pct < WM_R(0.0) || m->ft_pct > WM_R(100.0))
        return WM_EDOMAIN;
    return WM_OK;
}

static inline void wm_set_(wm_real *p, wm_real v)
{
    if (p) *p = v;
}

WM_API wm_real wm_muscle_fl(const wm_muscle_shape_t *s, wm_real l, wm_real *d)
{
    wm_real u = (l - WM_R(1.0)) / s->w, au = wm_fabs(u);
    wm_real f = wm_exp(s->c * au * au * au); /* Timmers eq C-3 */
    wm_set_(d, f * s->c * WM_R(3.0) * au * u / s->w);
    return f;
}

WM_API wm_real wm_muscle_fv(const wm_muscle_shape_t *s, wm_real v, wm_real *d)
{
    if (v < WM_R(0.0)) {
        wm_real q = WM_R(1.0) - s->K * v; /* Timmers eq C-4, concentric (reading 4) */
        wm_set_(d, (WM_R(1.0) + s->K) / (q * q));
        return (WM_R(1.0) + v) / q;
    } else {
        wm_real q = WM_R(7.56) * s->K * v + WM_R(1.0); /* eccentric branch */
        wm_set_(d, (s->N - WM_R(1.0)) * (WM_R(1.0) + WM_R(7.56) * s->K) / (q * q));
        return s->N + (s->N - WM_R(1.0)) * (v - WM_R(1.0)) / q;
    }
}

WM_API wm_real wm_muscle_fv_inverse(const wm_muscle_shape_t *s, wm_real f, wm_real *d)
{
    const wm_real k7 = WM_R(7.56) * s->K, n1 = s->N - WM_R(1.0);
    if (f < WM_R(0.0)) f = WM_R(0.0);
    if (f <= WM_R(1.0)) { /* exact inverse of (1 + v)/(1 - K v) */
        wm_real q = WM_R(1.0) + s->K * f;
        wm_set_(d, (WM_R(1.0) + s->K) / (q * q));
        return (f - WM_R(1.0)) / q;
    }
    if (f <= s->N) { /* exact inverse of the eccentric branch: t = (f - N)/(N - 1) */
        wm_real t = (f - s->N) / n1, q = WM_R(1.0) - k7 * t;
        wm_set_(d, (WM_R(1.0) + k7) / (q * q * n1));
        return (WM_R(1.0) + t) / q;
    }
    /* beyond N: the tangent at (N, v = 1), slope (1 + 7.56 K)/(N - 1) (our continuation) */
    wm_set_(d, (WM_R(1.0) + k7) / n1);
    return WM_R(1.0) + (f - s->N) * (WM_R(1.0) + k7) / n1;
}

WM_API wm_real wm_muscle_fpe(const wm_muscle_shape_t *s, wm_real l, wm_real *d)
{
    wm_real u = (l - WM_R(1.0)) / s->w; /* Timmers eq C-2, F_PE */
    if (u <= WM_R(0.0)) {
        wm_set_(d, WM_R(0.0));
        return WM_R(0.0);
    }
    wm_set_(d, WM_R(2.0) * u / s->w);
    return u * u;
}

WM_API wm_real wm_muscle_fbe(const wm_muscle_shape_t *s, wm_real l, wm_real *d)
{
    wm_real h = WM_R(0.5) * s->w, u = (l - (WM_R(1.0) - s->w)) / h; /* Geyer et al. 2003 */
    if (u >= WM_R(0.0)) {
        wm_set_(d, WM_R(0.0));
        return WM_R(0.0);
    }
    wm_set_(d, WM_R(2.0) * u / h);
    return u * u;
}

WM_API wm_real wm_muscle_fse(const wm_muscle_shape_t *s, wm_real e, wm_real *d)
{
    wm_real u = e / s->eps_ref; /* Timmers eq C-2, F_SE */
    if (u <= WM_R(0.0)) {
        wm_set_(d, WM_R(0.0));
        return WM_R(0.0);
    }
    wm_set_(d, WM_R(2.0) * u / s->eps_ref);
    return u * u;
}

WM_API wm_status wm_muscle_derivative(const wm_muscle_t *m, const wm_muscle_shape_t *s,
                                      wm_real l_mtu, wm_real l_ce, wm_real a,
                                      wm_muscle_rate *out)
{
    wm_real l, e, fse, fbe, fpe, fl, denom, fv, v, a_eff;
    wm_muscle_rate r;
    if (!m || !s || !out) return WM_EINVAL;
    out->l_ce_dot = out->f_mtu = out->f_ce = out->v = out->f_l = out->f_v = out->l = WM_R(0.0);
    if (!wm_isfinite(l_mtu) || !wm_isfinite(l_ce) || !wm_isfinite(a)) return WM_ENONFINITE;
    if (!(l_ce > WM_R(0.0))) return WM_EDOMAIN;
    a_eff = wm_clamp(a, s->a_min, WM_R(1.0));
    l = l_ce / m->l_opt;
    e = (l_mtu - l_ce - m->l_slack) / m->l_slack;
    fse = wm_muscle_fse(s, e, NULL);
    fbe = wm_muscle_fbe(s, l, NULL);
    fpe = wm_muscle_fpe(s, l, NULL);
    fl = wm_muscle_fl(s, l, NULL);
    /* the muscle model (docs/readings.md): F_SE = F_max (f_v (a f_l + f_PE) - f_BE), for f_v */
    denom = a_eff * fl + fpe;
    if (denom < WM_MUSCLE_MIN_DENOM) denom = WM_MUSCLE_MIN_DENOM;
    fv = (fse + fbe) / denom;
    v = wm_muscle_fv_inverse(s, fv, NULL);
    r.l_ce_dot = v * m->v_max * m->l_opt;
    r.f_mtu = m->f_max * fse;
    r.f_ce = m->f_max * a_eff * fl * fv;
    r.v = v;
    r.f_l = fl;
    r.f_v = fv;
    r.l = l;
    if (!wm_isfinite(r.l_ce_dot + r.f_mtu + r.f_ce + r.v + r.l)) return WM_ERANGE; /* any of them */
    *out = r;
    return WM_OK;
}

/* The partials apart from the rates, so that a program that needs the rates alone (a firmware
   loop) does not carry them: the chain rule of wm_muscle_derivative's balance. */
WM_API wm_status wm_muscle_derivative_partials(const wm_muscle_t *m, const wm_muscle_shape_t *s,
                                               wm_real l_mtu, wm_real l_ce, wm_real a, wm_muscle_rate *out,
                                               wm_muscle_partials *d)
{
    wm_real l, e, fl, fpe, denom, a_eff, dfse, dfbe, dfpe, dfl, dv, k;
    wm_status st;
    int floored, clipped;
    if (!d) return WM_EINVAL;
    d->dlce_dot_dlmtu = d->dlce_dot_dlce = d->dlce_dot_da = d->df_dlmtu = d->df_dlce = d->df_da = WM_R(0.0);
    if ((st = wm_muscle_derivative(m, s, l_mtu, l_ce, a, out)) != WM_OK) return st;
    a_eff = wm_clamp(a, s->a_min, WM_R(1.0));
    l = l_ce / m->l_opt;
    e = (l_mtu - l_ce - m->l_slack) / m->l_slack; /* e and l as the rates' */
    (void)wm_muscle_fse(s, e, &dfse);
    (void)wm_muscle_fbe(s, l, &dfbe);
    fpe = wm_muscle_fpe(s, l, &dfpe);
    fl = wm_muscle_fl(s, l, &dfl);
    denom = a_eff * fl + fpe;
    floored = denom < WM_MUSCLE_MIN_DENOM; /* the floor and the clip: constant inputs there */
    clipped = !(a > s->a_min && a < WM_R(1.0));
    if (floored) denom = WM_MUSCLE_MIN_DENOM;
    (void)wm_muscle_fv_inverse(s, out->f_v, &dv);
    /* through f_v = (f_SE + f_BE) / denom, e = (l_MTU - l_CE - l_slack) / l_slack, l = l_CE / l_opt */
    k = dv * m->v_max * m->l_opt / denom; /* d l_CE' / d f_v, over denom */
    d->dlce_dot_dlmtu = k * dfse / m->l_slack;
    d->dlce_dot_dlce = k * ((-dfse / m->l_slack + dfbe / m->l_opt) -
                            out->f_v * (floored ? WM_R(0.0) : (a_eff * dfl + dfpe) / m->l_opt));
    d->dlce_dot_da = -k * out->f_v * (floored || clipped ? WM_R(0.0) : fl);
    d->df_dlmtu = m->f_max * dfse / m->l_slack;
    d->df_dlce = -d->df_dlmtu;
    d->df_da = WM_R(0.0); /* the tendon's force follows the lengths alone */
    if (!wm_isfinite(d->dlce_dot_dlmtu + d->dlce_dot_dlce + d->dlce_dot_da + d->df_dlmtu)) {
        d->dlce_dot_dlmtu = d->dlce_dot_dlce = d->dlce_dot_da = d->df_dlmtu = d->df_dlce = WM_R(0.0);
        out->l_ce_dot = out->f_mtu = out->f_ce = out->v = out->f_l = out->f_v = out->l = WM_R(0.0);
        return WM_ERANGE;
    }
    return WM_OK;
}

/* Force balance at v = 0 in units of F_max: f_SE + f_BE - (a f_l + f_PE). */
static inline wm_real wm_muscle_balance_(const wm_muscle_t *m, const wm_muscle_shape_t *s,
                                         wm_real l_mtu, wm_real l_ce, wm_real a)
{
    wm_real l = l_ce / m->l_opt, e = (l_mtu - l_ce - m->l_slack) / m->l_slack;
    return wm_muscle_fse(s, e, NULL) + wm_muscle_fbe(s, l, NULL) -
           (a * wm_muscle_fl(s, l, NULL) + wm_muscle_fpe(s, l, NULL));
}

WM_API wm_status wm_muscle_equilibrium(const wm_muscle_t *m, const wm_muscle_shape_t *s,
                                       wm_real l_mtu, wm_real a, wm_real *l_ce)
{
    wm_real lo, hi, a_eff;
    int i;
    if (!m || !s || !l_ce) return WM_EINVAL;
    if (!wm_isfinite(l_mtu) || !wm_isfinite(a)) return WM_ENONFINITE;
    if (!(l_mtu > m->l_slack)) return WM_EDOMAIN;
    a_eff = wm_clamp(a, s->a_min, WM_R(1.0));
    /* at l_CE -> 0 the balance is >= f_BE(0) > 0; at hi the tendon is slack and no buffer acts */
    lo = WM_R(0.0);
    hi = l_mtu - m->l_slack;
    if (hi < (WM_R(1.0) - s->w) * m->l_opt) hi = (WM_R(1.0) - s->w) * m->l_opt;
    for (i = 0; i < WM_MUSCLE_EQ_MAX_ITER; ++i) {
        wm_real mid = WM_R(0.5) * (lo + hi);
        if (!(mid > lo && mid < hi)) break; /* the bracket is down to adjacent numbers */
        if (wm_muscle_balance_(m, s, l_mtu, mid, a_eff) > WM_R(0.0))
            lo = mid;
        else
            hi = mid;
    }
    *l_ce = WM_R(0.5) * (lo + hi);
    return WM_OK;
}

WM_API wm_real wm_muscle_activation_rate(const wm_muscle_shape_t *sh, wm_real a, wm_real s)
{
    wm_real sc = wm_clamp(s, sh->s_min, WM_R(1.0));
    return (sc - a) / (sc > a ? sh->tau_act : sh->tau_deact); /* Timmers eq C-5 */
}

/* sin(s x) / s, continuous through s = 0 (where it is x): the length of a cosine arm whose
   r_min equals r_max is that of a constant arm. */
static inline wm_real wm_sin_over_(wm_real s, wm_real x)
{
    const wm_real sx = s * x;
    if (wm_fabs(sx) < WM_R(1e-4)) return x * (WM_R(1.0) - sx * sx / WM_R(6.0)); /* Taylor */
    return wm_sin(sx) / s;
}

WM_API wm_real wm_muscle_arm_length(const wm_muscle_arm_t *j, wm_real phi, wm_real *arm)
{
    const wm_real sign = WM_R(j->d > 0 ? 1.0 : -1.0);
    phi = wm_clamp(phi, -WM_MUSCLE_ANGLE_LIMIT, WM_MUSCLE_ANGLE_LIMIT);
    if (j->kind == WM_ARM_CONSTANT) {
        wm_set_(arm, -sign * j->rho * j->r0);
        return sign * j->rho * j->r0 * (phi - j->phi_ref); /* Geyer & Herr 2010 */
    }
    if (j->kind == WM_ARM_VARIABLE) {
        /* Song & Geyer 2015: r(phi) = r_max cos(s (phi - phi_max)), r(phi_min) = r_min */
        wm_real sc = wm_acos(wm_clamp(j->r_min / j->r_max, WM_R(-1.0), WM_R(1.0))) /
                     (j->phi_min - j->phi_max);
        wm_real r = j->r_max * wm_cos(sc * (phi - j->phi_max));
        wm_set_(arm, -sign * j->rho * r);
        return sign * j->rho * j->r_max *
               (wm_sin_over_(sc, phi - j->phi_max) - wm_sin_over_(sc, j->phi_ref - j->phi_max));
    }
    wm_set_(arm, WM_R(0.0));
    return WM_R(0.0);
}

WM_API wm_real wm_muscle_arm_rate(const wm_muscle_arm_t *j, wm_real phi)
{
    const wm_real sign = WM_R(j->d > 0 ? 1.0 : -1.0);
    wm_real sc;
    if (j->kind != WM_ARM_VARIABLE || !(wm_fabs(phi) < WM_MUSCLE_ANGLE_LIMIT)) return WM_R(0.0);
    /* arm = -sign rho r_max cos(sc (phi - phi_max)) (wm_muscle_arm_length), differentiated */
    sc = wm_acos(wm_clamp(j->r_min / j->r_max, WM_R(-1.0), WM_R(1.0))) / (j->phi_min - j->phi_max);
    return sign * j->rho * j->r_max * sc * wm_sin(sc * (phi - j->phi_max));
}

WM_API wm_real wm_muscle_mtu_length(const wm_muscle_t *m, const wm_muscle_geometry_t *g,
                                    const wm_real phi[WM_MUSCLE_JOINTS],
                                    wm_real arm[WM_MUSCLE_JOINTS])
{
    /* the muscle model (docs/readings.md): l_MTU = l_slack + l_opt + sum dl */
    wm_real l = m->l_slack + m->l_opt;
    int i;
    for (i = 0; i < WM_MUSCLE_JOINTS; ++i)
        l += wm_muscle_arm_length(&g->joint[i], phi[i], arm ? &arm[i] : NULL);
    return l;
}

WM_API void wm_muscle_joint_torques(const wm_real arm[WM_MUSCLE_JOINTS], wm_real f_mtu,
                                    wm_real tau[WM_MUSCLE_JOINTS])
{
    int i;
    for (i = 0; i < WM_MUSCLE_JOINTS; ++i) tau[i] = arm[i] * f_mtu; /* virtual work */
}

WM_API wm_status wm_muscle_geometry_check(const wm_muscle_geometry_t *g)
{
    int i;
    if (!g) return WM_EINVAL;
    for (i = 0; i < WM_MUSCLE_JOINTS; ++i) {
        const wm_muscle_arm_t *j = &g->joint[i];
        if (!wm_isfinite(j->r0) || !wm_isfinite(j->r_max) || !wm_isfinite(j->r_min) ||
            !wm_isfinite(j->phi_max) || !wm_isfinite(j->phi_min) || !wm_isfinite(j->phi_ref) ||
            !wm_isfinite(j->rho))
            return WM_ENONFINITE; /* at a joint the muscle does not span too */
        if (j->kind == WM_ARM_NONE) continue;
        if ((j->d != 1 && j->d != -1) || j->rho <= WM_R(0.0)) return WM_EDOMAIN;
        if (j->kind == WM_ARM_CONSTANT && j->r0 <= WM_R(0.0)) return WM_EDOMAIN;
        if (j->kind == WM_ARM_VARIABLE &&
            (!(j->r_max > WM_R(0.0)) || !(j->r_min > WM_R(0.0)) || j->r_min > j->r_max ||
             !(wm_fabs(j->phi_min - j->phi_max) >= WM_MUSCLE_MIN_ARM_SPAN)))
            return WM_EDOMAIN;
        if (j->kind != WM_ARM_CONSTANT && j->kind != WM_ARM_VARIABLE) return WM_EDOMAIN;
    }
    return WM_OK;
}

/* ---- tables ---- */
/* Timmers Table C-3: F_max (kN), v_max (l_opt/s), l_opt (cm), l_slack (cm), FT (%) */
#define WM_MTU_(fmax_kn, vmax, lopt_cm, lslack_cm, ft) \
    { WM_R(fmax_kn * 1000.0), WM_R(vmax), WM_R(lopt_cm * 0.01), WM_R(lslack_cm * 0.01), WM_R(ft) }

WM_API const wm_muscle_t *wm_muscle_params(wm_muscle_id id)
{
    static const wm_muscle_t table[WM_MUSCLE_COUNT] = {
        WM_MTU_(3.0, 12, 9, 7, 85),        /* HAB */
        WM_MTU_(4.5, 12, 10, 18, 58),      /* HAD */
        WM_MTU_(2.0, 12, 11, 10, 50.8),    /* HFL */
        WM_MTU_(1.5, 12, 11, 13, 47.6),    /* GLU */
        WM_MTU_(3.0, 12, 10, 31, 65.6),    /* HAM */
        WM_MTU_(1.2, 12, 8, 35, 62.2),     /* RF */
        WM_MTU_(6.0, 12, 8, 23, 56.3),     /* VAS */
        WM_MTU_(0.35, 12, 12, 10, 33.1),   /* BFSH */
        WM_MTU_(1.5, 12, 5, 40, 49),       /* GAS */
        WM_MTU_(4.0, 6, 4, 26, 11),        /* SOL */
        WM_MTU_(0.8, 12, 6, 24, 26.6),     /* TA */
        WM_MTU_(2.4, 12, 9, 7, 85),        /* amputated HAB */
        WM_MTU_(2.7, 12, 10, 18, 58),      /* amputated HAD */
        WM_MTU_(1.3, 12, 11, 10, 50.8),    /* amputated HFL */
        WM_MTU_(0.9, 12, 11, 13, 47.6),    /* amputated GLU */
        WM_MTU_(1.8, 12, 7.58, 23.5, 65.6),/* amputated HAM */
        WM_MTU_(0.78, 12, 6.06, 26.53, 62.2) /* amputated RF */
    };
    return WM_CAST(unsigned, id) < WM_CAST(unsigned, WM_MUSCLE_COUNT) ? &table[id] : NULL;
}
#undef WM_MTU_

/* Timmers Table C-2, cm and deg as printed; rho printed in percent. d: our signs. The table
   prints its angles in App. A-1's convention (hip extension, knee flexion, ankle plantarflexion
   positive); the library's (walkmech.h: hip flexion, knee flexion, ankle dorsiflexion) turns
   the hip and the ankle the other way, so their rows are converted here, once: every angle
   negated and with it the sign d (the length and the arm as functions of the joint are the
   same). The knee and the frontal-plane HAB and HAD (abduction positive) keep theirs. */
#define WM_ARM0_ { WM_ARM_NONE, 0, 0, 0, 0, 0, 0, 0, 0 }
#define WM_ARMC_(r0_cm, ref_deg, rho_pct, d) \
    { WM_ARM_CONSTANT, WM_R(r0_cm * 0.01), 0, 0, 0, 0, WM_R(ref_deg * 0.017453292519943295), \
      WM_R(rho_pct * 0.01), d }
#define WM_ARMV_(rmax_cm, rmin_cm, max_deg, min_deg, ref_deg, rho_pct, d)                     \
    { WM_ARM_VARIABLE, 0, WM_R(rmax_cm * 0.01), WM_R(rmin_cm * 0.01),                         \
      WM_R(max_deg * 0.017453292519943295), WM_R(min_deg * 0.017453292519943295),             \
      WM_R(ref_deg * 0.017453292519943295), WM_R(rho_pct * 0.01), d }
/* a sagittal hip row and an ankle row as printed (App. A-1), in the library's convention */
#define WM_HIPC_(r0_cm, ref_deg, rho_pct, d) WM_ARMC_(r0_cm, -(ref_deg), rho_pct, -(d))
#define WM_ANKLEV_(rmax_cm, rmin_cm, max_deg, min_deg, ref_deg, rho_pct, d) \
    WM_ARMV_(rmax_cm, rmin_cm, -(max_deg), -(min_deg), -(ref_deg), rho_pct, -(d))

WM_API const wm_muscle_geometry_t *wm_muscle_geometry(wm_muscle_id id)
{
    /* Signs d from each muscle's action in the App. A-1 convention the rows are printed in
       (hip extension, hip abduction, knee flexion, ankle plantarflexion positive): an extensor
       of the hip, a flexor of the knee, an abductor or a plantarflexor shortens as its angle
       grows (-1). WM_HIPC_ and WM_ANKLEV_ convert to the library's convention. */
    static const wm_muscle_geometry_t table[WM_MUSCLE_COUNT] = {
        {{WM_ARMC_(6, 10, 70, -1), WM_ARM0_, WM_ARM0_}},             /* HAB (hip abduction) */
        {{WM_ARMC_(3, 15, 100, +1), WM_ARM0_, WM_ARM0_}},            /* HAD (hip abduction) */
        {{WM_HIPC_(8, -20, 50, +1), WM_ARM0_, WM_ARM0_}},            /* HFL */
        {{WM_HIPC_(8, -60, 50, -1), WM_ARM0_, WM_ARM0_}},            /* GLU */
        {{WM_HIPC_(8, -30, 50, -1), WM_ARMC_(5, 0, 50, -1), WM_ARM0_}}, /* HAM */
        {{WM_HIPC_(8, -10, 30, +1), WM_ARMV_(6, 4, 15, 135, 55, 50, +1), WM_ARM0_}}, /* RF */
        {{WM_ARM0_, WM_ARMV_(6, 4, 15, 135, 60, 60, +1), WM_ARM0_}}, /* VAS */
        {{WM_ARM0_, WM_ARMC_(4, 20, 70, -1), WM_ARM0_}},             /* BFSH */
        {{WM_ARM0_, WM_ARMV_(5, 2, 40, 135, 15, 70, -1), WM_ANKLEV_(6, 2, 10, 90, -10, 70, -1)}},
                                                                     /* GAS */
        {{WM_ARM0_, WM_ARM0_, WM_ANKLEV_(6, 2, 10, 90, 0, 50, -1)}},   /* SOL */
        {{WM_ARM0_, WM_ARM0_, WM_ANKLEV_(4, 1, -10, 90, 20, 70, +1)}}, /* TA */
        {{WM_ARMC_(6, 10, 70, -1), WM_ARM0_, WM_ARM0_}},             /* amputated HAB */
        {{WM_ARMC_(3, 15, 100, +1), WM_ARM0_, WM_ARM0_}},            /* amputated HAD */
        {{WM_HIPC_(8, -20, 50, +1), WM_ARM0_, WM_ARM0_}},            /* amputated HFL */
        {{WM_HIPC_(8, -60, 50, -1), WM_ARM0_, WM_ARM0_}},            /* amputated GLU */
        {{WM_HIPC_(8, -30, 50, -1), WM_ARM0_, WM_ARM0_}},            /* amputated HAM */
        {{WM_HIPC_(8, -10, 30, +1), WM_ARM0_, WM_ARM0_}}             /* amputated RF */
    };
    return WM_CAST(unsigned, id) < WM_CAST(unsigned, WM_MUSCLE_COUNT) ? &table[id] : NULL;
}
#undef WM_ARM0_
#undef WM_ARMC_
#undef WM_ARMV_
#undef WM_HIPC_
#undef WM_ANKLEV_

WM_API const char *wm_muscle_name(wm_muscle_id id)
{
    static const char *const names[WM_MUSCLE_COUNT] = {
        "HAB", "HAD", "HFL", "GLU", "HAM", "RF", "VAS", "BFSH", "GAS", "SOL", "TA",
        "HAB_amp", "HAD_amp", "HFL_amp", "GLU_amp", "HAM_amp", "RF_amp"};
    return WM_CAST(unsigned, id) < WM_CAST(unsigned, WM_MUSCLE_COUNT) ? names[id] : "?";
}

/* ---- metabolics ---- */
WM_API wm_real wm_muscle_mass(const wm_muscle_t *m)
{
    /* specific tension 0.25 MPa, density 1059.7 kg/m^3 (Umberger et al. 2003; docs/readings.md) */
    return m->f_max / WM_R(0.25e6) * WM_R(1059.7) * m->l_opt;
}

WM_API wm_metabolic_t wm_metabolic_default(void)
{
    wm_metabolic_t o;
    o.aerobic_factor = WM_R(1.5);     /* Umberger et al. 2003; Timmers C-13 */
    o.max_st_shortening = WM_R(100.0); /* Umberger2010MuscleMetabolicsProbe */
    o.min_heat_rate = WM_R(1.0);      /* Umberger et al. 2003 p. 104; the probe's default */
    return o;
}

WM_API wm_metabolic_t wm_metabolic_seed(void)
{
    wm_metabolic_t o = wm_metabolic_default();
    o.max_st_shortening = WM_R(0.0); /* Timmers C-10 prints no cap */
    o.min_heat_rate = WM_R(0.0);     /* nor a floor */
    return o;
}

WM_API wm_status wm_metabolic_check(const wm_metabolic_t *o)
{
    if (!o) return WM_EINVAL;
    if (!wm_isfinite(o->aerobic_factor) || !wm_isfinite(o->max_st_shortening) ||
        !wm_isfinite(o->min_heat_rate))
        return WM_ENONFINITE;
    if (!(o->aerobic_factor > WM_R(0.0)) || o->max_st_shortening < WM_R(0.0) ||
        o->min_heat_rate < WM_R(0.0))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_metabolic wm_muscle_metabolic_rate_with(const wm_metabolic_t *o, const wm_muscle_t *m,
                                                  wm_real u, wm_real a, const wm_muscle_rate *r)
{
    const wm_real S = o->aerobic_factor;              /* aerobic scaling, Timmers C-13 */
    const wm_real f_ft = m->ft_pct / WM_R(100.0);
    const wm_real v_max_ft = m->v_max, v_max_st = m->v_max / WM_R(2.5); /* Timmers C-12 note */
    const wm_real alpha_st = WM_R(100.0) / v_max_st;  /* Timmers C-11: 4 * 25 W/kg */
    const wm_real alpha_ft = WM_R(153.0) / v_max_ft;  /* Timmers C-12 */
    const wm_real alpha_l = WM_R(0.3) * alpha_st;     /* Timmers C-13 */
    const wm_real h_am = WM_R(1.28) * m->ft_pct + WM_R(25.0); /* Timmers C-8, FT in % (Umberger) */
    const wm_real mass = wm_muscle_mass(m);
    const wm_real v_bar = r->v * m->v_max;            /* v_CE / l_opt, l_opt/s */
    const wm_real v_ce = v_bar * m->l_opt;
    const wm_real uc = wm_clamp(u, WM_R(0.0), WM_R(1.0)), ac = wm_clamp(a, WM_R(0.0), WM_R(1.0));
    const wm_real A = uc > ac ? uc : WM_R(0.5) * (uc + ac);
    /* beyond l_opt the heat rates scale with the isometric force F_iso = f_l (Timmers C-13) */
    const int stretched = r->l > WM_R(1.0);
    const wm_real am_scale = stretched ? WM_R(0.4) + WM_R(0.6) * r->f_l : WM_R(1.0);
    const wm_real sl_scale = stretched ? r->f_l : WM_R(1.0);
    wm_real am, sl, w, st, heat;
    wm_metabolic out;
    am = S * wm_pow(A, WM_R(0.6)) * h_am * am_scale; /* Timmers C-13, A_AM = A^0.6 */
    if (v_bar <= WM_R(0.0)) { /* shortening heat, seed C-10, A_S = A^2 */
        st = -alpha_st * v_bar; /* slow-twitch part, capped as the probe does */
        if (o->max_st_shortening > WM_R(0.0) && st > o->max_st_shortening) st = o->max_st_shortening;
        sl = (st * (WM_R(1.0) - f_ft) - alpha_ft * v_bar * f_ft) * A * A * S;
    } else { /* lengthening heat */
        sl = alpha_l * v_bar * A * S;
    }
    sl *= sl_scale;
    w = -r->f_ce * v_ce / mass; /* seed C-9: only positive CE work */
    if (w < WM_R(0.0)) w = WM_R(0.0);
    heat = am + sl;
    if (heat < o->min_heat_rate) heat = o->min_heat_rate; /* Umberger 2003 p. 104 */
    out.h_am = am * mass;
    out.h_sl = sl * mass;
    out.w_ce = w * mass;
    out.total = (heat + w) * mass;
    return out;
}

WM_API wm_metabolic wm_muscle_metabolic_rate(const wm_muscle_t *m, wm_real u, wm_real a,
                                             const wm_muscle_rate *r)
{
    const wm_metabolic_t o = wm_metabolic_default();
    return wm_muscle_metabolic_rate_with(&o, m, u, a, r);
}

WM_API wm_metabolic wm_muscle_metabolic_total(const wm_metabolic *rates, size_t n)
{
    wm_metabolic t;
    size_t i;
    t.h_am = t.h_sl = t.w_ce = t.total = WM_R(0.0);
    for (i = 0; rates && i < n; ++i) {
        t.h_am += rates[i].h_am;
        t.h_sl += rates[i].h_sl;
        t.w_ce += rates[i].w_ce;
        t.total += rates[i].total;
    }
    return t;
}

/* ---- reflex control ---- */
WM_API wm_status wm_delay_init(wm_delay_t *d, wm_real delay, wm_real dt, wm_real initial)
{
    wm_real samples;
    int i;
    if (!d) return WM_EINVAL;
    if (!wm_isfinite(delay) || !wm_isfinite(dt) || !wm_isfinite(initial)) return WM_ENONFINITE;
    if (!(dt > WM_R(0.0)) || delay < WM_R(0.0)) return WM_EDOMAIN;
    samples = delay / dt;
    if (!(samples <= WM_CAST(wm_real, WM_DELAY_MAX_SAMPLES - 2))) return WM_EDOMAIN;
    d->n = WM_CAST(int, samples);
    d->frac = samples - WM_CAST(wm_real, d->n);
    /* a whole number of samples to within 1e-4 of one (float's rounding of delay / dt) */
    if (d->frac < WM_R(1e-4)) d->frac = WM_R(0.0);
    if (d->frac > WM_R(1.0) - WM_R(1e-4)) {
        ++d->n;
        d->frac = WM_R(0.0);
    }
    for (i = 0; i < WM_DELAY_MAX_SAMPLES; ++i) d->buf[i] = initial;
    d->head = 0;
    return WM_OK;
}

WM_API wm_real wm_delay_push(wm_delay_t *d, wm_real x)
{
    wm_real diff;
    int a, b;
    d->head = (d->head + 1) % WM_DELAY_MAX_SAMPLES;
    d->buf[d->head] = x;
    a = (d->head - d->n + WM_DELAY_MAX_SAMPLES) % WM_DELAY_MAX_SAMPLES; /* n samples back */
    b = (a - 1 + WM_DELAY_MAX_SAMPLES) % WM_DELAY_MAX_SAMPLES;         /* one more */
    diff = d->buf[b] - d->buf[a];
    /* the difference overflows only for samples of opposite signs, whose convex blend cannot */
    if (!wm_isfinite(diff) && wm_isfinite(d->buf[a]) && wm_isfinite(d->buf[b]))
        return (WM_R(1.0) - d->frac) * d->buf[a] + d->frac * d->buf[b];
    return d->buf[a] + d->frac * diff;
}

WM_API wm_reflex_t wm_reflex_default(void)
{
    wm_reflex_t r;
    r.s0 = WM_R(0.01);
    r.g_sol = WM_R(1.2);
    r.g_solta = WM_R(0.4);
    r.g_ta = WM_R(1.1);
    r.loff_ta = WM_R(0.72);
    r.g_gas = WM_R(1.1);
    r.g_vas = WM_R(1.2);
    r.s0_vas = WM_R(0.08);
    r.k_phi = WM_R(2.0);
    r.phi_off = WM_R(10.0) * WM_DEG;
    r.kp = WM_R(1.91);
    r.kd = WM_R(0.2);
    r.s0_bal = WM_R(0.05);
    r.theta_ref = WM_R(6.0) * WM_DEG;
    r.k_glu = WM_R(1.0);
    r.delta_s = WM_R(0.25);
    r.g_hfl = WM_R(0.5);
    r.loff_hfl = WM_R(0.65);
    r.g_hamhfl = WM_R(4.0);
    r.loff_ham = WM_R(0.85);
    r.k_lean = WM_R(1.15);
    r.g_ham = WM_R(0.65);
    r.g_glu = WM_R(0.5);
    r.delay_long = WM_R(0.02);
    r.delay_mid = WM_R(0.01);
    r.delay_short = WM_R(0.005);
    r.lean_at_takeoff = 0;
    r.trailing_mix = 1;
    return r;
}

WM_API wm_reflex_t wm_reflex_table1(void)
{
    wm_reflex_t r = wm_reflex_default();
    r.g_solta = WM_R(0.3); /* SCONE's ControllerGH2010.scone, quoting Geyer & Herr 2010 Table 1 */
    r.loff_ta = WM_R(0.71);
    r.g_vas = WM_R(1.15);
    r.s0_vas = WM_R(0.09);
    r.kd = WM_R(0.25);
    r.theta_ref = WM_R(0.105);
    r.g_hfl = WM_R(0.35);
    r.loff_hfl = WM_R(0.60);
    r.g_glu = WM_R(0.4);
    return r;
}

WM_API wm_status wm_reflex_check(const wm_reflex_t *r)
{
    size_t i;
    if (!r) return WM_EINVAL;
    {
        const wm_real v[] = {r->s0,       r->g_sol,     r->g_solta,    r->g_ta,      r->loff_ta,
                             r->g_gas,    r->g_vas,     r->s0_vas,     r->k_phi,     r->phi_off,
                             r->kp,       r->kd,        r->s0_bal,     r->theta_ref, r->k_glu,
                             r->delta_s,  r->g_hfl,     r->loff_hfl,   r->g_hamhfl,  r->loff_ham,
                             r->k_lean,   r->g_ham,     r->g_glu,      r->delay_long, r->delay_mid,
                             r->delay_short};
        for (i = 0; i < sizeof v / sizeof v[0]; ++i)
            if (!wm_isfinite(v[i])) return WM_ENONFINITE;
    }
    if (r->trailing_mix != 0 && r->trailing_mix != 1) return WM_EDOMAIN;
    if (r->lean_at_takeoff != 0 && r->lean_at_takeoff != 1) return WM_EDOMAIN;
    if (r->s0 < WM_R(0.0) || r->s0_vas < WM_R(0.0) || r->s0_bal < WM_R(0.0) ||
        r->delay_long < WM_R(0.0) || r->delay_mid < WM_R(0.0) || r->delay_short < WM_R(0.0))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_status wm_reflex_init(const wm_reflex_t *r, wm_real dt, const wm_reflex_in *initial,
                                wm_reflex_state *s)
{
    wm_reflex_in zero; /* TransportDelay's start: every sensor 0 until t = its delay */
    const wm_reflex_in *in = initial;
    wm_status st;
    int k;
    if (!r || !s) return WM_EINVAL;
    if (!in) {
        for (k = 0; k < WM_REFLEX_MUSCLES; ++k) zero.force[k] = zero.length[k] = WM_R(0.0);
        zero.knee = zero.knee_rate = zero.trunk = zero.trunk_rate = zero.load = WM_R(0.0);
        zero.contact = zero.contact_contra = 0;
        in = &zero;
    }
    if ((st = wm_reflex_check(r)) != WM_OK) return st;
    if ((st = wm_delay_init(&s->f_sol, r->delay_long, dt, in->force[WM_REFLEX_SOL])) != WM_OK ||
        (st = wm_delay_init(&s->f_gas, r->delay_long, dt, in->force[WM_REFLEX_GAS])) != WM_OK ||
        (st = wm_delay_init(&s->l_ta, r->delay_long, dt, in->length[WM_REFLEX_TA])) != WM_OK ||
        (st = wm_delay_init(&s->f_vas, r->delay_mid, dt, in->force[WM_REFLEX_VAS])) != WM_OK ||
        (st = wm_delay_init(&s->knee, r->delay_mid, dt, in->knee)) != WM_OK ||
        (st = wm_delay_init(&s->knee_rate, r->delay_mid, dt, in->knee_rate)) != WM_OK ||
        (st = wm_delay_init(&s->f_ham, r->delay_short, dt, in->force[WM_REFLEX_HAM])) != WM_OK ||
        (st = wm_delay_init(&s->f_glu, r->delay_short, dt, in->force[WM_REFLEX_GLU])) != WM_OK ||
        (st = wm_delay_init(&s->l_hfl, r->delay_short, dt, in->length[WM_REFLEX_HFL])) != WM_OK ||
        (st = wm_delay_init(&s->l_ham, r->delay_short, dt, in->length[WM_REFLEX_HAM])) != WM_OK ||
        (st = wm_delay_init(&s->trunk, r->delay_short, dt, in->trunk)) != WM_OK ||
        (st = wm_delay_init(&s->trunk_rate, r->delay_short, dt, in->trunk_rate)) != WM_OK ||
        (st = wm_delay_init(&s->load, r->delay_short, dt, in->load)) != WM_OK)
        return st;
    s->was_down = in->contact != 0;
    s->contra_was_down = in->contact_contra != 0;
    s->trailing = 0;
    s->lean_takeoff = in->trunk; /* a leg that starts in swing: the delay's start value (our reading) */
    return WM_OK;
}

static inline wm_real wm_pos_(wm_real x) { return x > WM_R(0.0) ? x : WM_R(0.0); }
static inline wm_real wm_clip01_(wm_real x) { return wm_clamp(x, WM_R(0.0), WM_R(1.0)); }

WM_API wm_status wm_reflex_step(const wm_reflex_t *r, wm_reflex_state *s, const wm_reflex_in *in,
                                wm_real *stim)
{
    wm_real f_sol, f_gas, f_vas, f_ham, f_glu, l_ta, l_hfl, l_ham, kn, kn_rate, th, th_rate, load;
    wm_real st[WM_REFLEX_MUSCLES], sw[WM_REFLEX_MUSCLES];
    int k, ds, mix;
    if (!r || !s || !in || !stim) return WM_EINVAL;
    for (k = 0; k < WM_REFLEX_MUSCLES; ++k) stim[k] = r->s0;
    for (k = 0; k < WM_REFLEX_MUSCLES; ++k)
        if (!wm_isfinite(in->force[k]) || !wm_isfinite(in->length[k])) return WM_ENONFINITE;
    if (!wm_isfinite(in->knee) || !wm_isfinite(in->knee_rate) || !wm_isfinite(in->trunk) ||
        !wm_isfinite(in->trunk_rate) || !wm_isfinite(in->load))
        return WM_ENONFINITE;
    f_sol = wm_delay_push(&s->f_sol, in->force[WM_REFLEX_SOL]); /* the long loop */
    f_gas = wm_delay_push(&s->f_gas, in->force[WM_REFLEX_GAS]);
    l_ta = wm_delay_push(&s->l_ta, in->length[WM_REFLEX_TA]);
    f_vas = wm_delay_push(&s->f_vas, in->force[WM_REFLEX_VAS]); /* the medium loop */
    kn = wm_delay_push(&s->knee, in->knee);
    kn_rate = wm_delay_push(&s->knee_rate, in->knee_rate);
    f_ham = wm_delay_push(&s->f_ham, in->force[WM_REFLEX_HAM]); /* the short loop */
    f_glu = wm_delay_push(&s->f_glu, in->force[WM_REFLEX_GLU]);
    l_hfl = wm_delay_push(&s->l_hfl, in->length[WM_REFLEX_HFL]);
    l_ham = wm_delay_push(&s->l_ham, in->length[WM_REFLEX_HAM]);
    th = wm_delay_push(&s->trunk, in->trunk);
    th_rate = wm_delay_push(&s->trunk_rate, in->trunk_rate);
    load = wm_pos_(wm_delay_push(&s->load, in->load)); /* >= 0; the products are clipped */
    /* double support: both down; this leg trails when the other touched down last */
    ds = in->contact && in->contact_contra;
    if (!ds) s->trailing = 0;
    else if (!s->contra_was_down && s->was_down) s->trailing = 1; /* feet landing together: neither */
    s->was_down = in->contact != 0;
    s->contra_was_down = in->contact_contra != 0;
    mix = in->contact && s->trailing && r->trailing_mix; /* both laws only for the mixing */
    if (in->contact) s->lean_takeoff = th; /* held from the take-off on */
    if (in->contact) { /* stance (Geyer & Herr 2010) */
        const wm_real pd = r->kp * (th - r->theta_ref) + r->kd * th_rate;
        const wm_real e = wm_clip01_((r->s0_bal + wm_pos_(pd)) * load);
        const wm_real fl = wm_clip01_((r->s0_bal + wm_pos_(-pd)) * load);
        const wm_real shift = s->trailing ? r->delta_s : WM_R(0.0);
        st[WM_REFLEX_SOL] = r->s0 + r->g_sol * f_sol;
        st[WM_REFLEX_TA] = r->s0 + r->g_ta * wm_pos_(l_ta - r->loff_ta) - r->g_solta * f_sol;
        st[WM_REFLEX_GAS] = r->s0 + r->g_gas * f_gas;
        st[WM_REFLEX_VAS] = r->s0_vas + r->g_vas * f_vas;
        if (kn < r->phi_off && kn_rate < WM_R(0.0)) /* over-extension inhibition */
            st[WM_REFLEX_VAS] -= r->k_phi * (r->phi_off - kn);
        st[WM_REFLEX_HAM] = r->s0 + e;
        st[WM_REFLEX_GLU] = r->s0 + r->k_glu * e - shift;
        st[WM_REFLEX_HFL] = fl + shift;
    }
    if (!in->contact || mix) { /* swing */
        for (k = 0; k < WM_REFLEX_MUSCLES; ++k) sw[k] = r->s0;
        sw[WM_REFLEX_TA] = r->s0 + r->g_ta * wm_pos_(l_ta - r->loff_ta);
        sw[WM_REFLEX_HFL] = r->s0 + r->g_hfl * wm_pos_(l_hfl - r->loff_hfl) -
                            r->g_hamhfl * wm_pos_(l_ham - r->loff_ham) +
                            r->k_lean * ((r->lean_at_takeoff ? s->lean_takeoff : th) - r->theta_ref);
        sw[WM_REFLEX_HAM] = r->s0 + r->g_ham * f_ham;
        sw[WM_REFLEX_GLU] = r->s0 + r->g_glu * f_glu;
    }
    if (mix) { /* the Geyer-lab library's mixing */
        const wm_real lambda = wm_clip01_(load);
        for (k = 0; k < WM_REFLEX_MUSCLES; ++k)
            stim[k] = lambda * wm_clamp(st[k], WM_R(0.01), WM_R(1.0)) +
                      (WM_R(1.0) - lambda) * wm_clamp(sw[k], WM_R(0.01), WM_R(1.0));
    } else {
        for (k = 0; k < WM_REFLEX_MUSCLES; ++k) stim[k] = in->contact ? st[k] : sw[k];
    }
    for (k = 0; k < WM_REFLEX_MUSCLES; ++k) stim[k] = wm_clamp(stim[k], WM_R(0.01), WM_R(1.0));
    for (k = 0; k < WM_REFLEX_MUSCLES; ++k) /* the clamp keeps a NaN */
        if (!wm_isfinite(stim[k])) {
            for (k = 0; k < WM_REFLEX_MUSCLES; ++k) stim[k] = r->s0;
            return WM_ERANGE;
        }
    return WM_OK;
}

#endif /* WM_DECLARATIONS_ONLY */

#ifdef __cplusplus
}
#endif

#endif /* WM_MUSCLE_H */
