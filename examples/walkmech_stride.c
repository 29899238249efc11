/* walkmech_stride.c - the WalkMECH prosthesis (Unal et al. 2010) on Winter's hip motion: one
   stride in the paper's configuration, then a walk of many strides.

   The sagittal WalkMECH leg of bodies.h (thigh, shank, foot on a floating hip carrying the
   rest of a 75 kg body) walks from heel strike: the thigh tracks Winter's (1991)
   natural-cadence hip angle through the PD hip torque of Unal sec III-F, the sound leg's
   ground reaction (Winter's, half a stride later, times the body mass) acts at the hip, and
   the knee and ankle are passive, driven by the three storage elements C2, C3 and CL, the
   slider and heel/toe contact with the ground. The device is as the paper describes it: the
   stance knee held straight in hyperextension (its stop, and the knee's axis set behind the
   load line), CL engaged by the device's own state between heel-off and toe-off
   (wm_walkmech_cl_trigger), the slider released by the ankle's angle; its constants are our
   assumptions (the paper prints none), found by examples/python/walkmech_search.py so that it
   does those things (docs/readings.md, "WalkMECH as the paper describes it"). The core RK4
   (20 us: the regularised friction is stiff) stops at every contact change, linkage
   engagement or release, slider bound and latch change, and stop; the model's mode is updated
   there. A check run with the contact damping set to zero closes the energy books: the work of
   all forces minus the change of mechanical energy.

   1. The paper's configuration, one stride with the sound leg's force open-loop (the paper
   drives its model with its subject's own, consistent measurements; Winter's force lifts or
   drops the body a few cm a stride): angles against Winter, torques, powers, the push-off
   share from storage, the books. The same stride then runs with the core's linearly implicit
   ROS2 at 1 ms on the leg's Jacobian assembled from the laws' partials
   (wm_walkmech_leg_jacobian), and the `ros2_*` lines compare it with the RK4 run: the hip,
   knee and ankle angles on the 2 % grid (RMS), the push-off share from storage, the peak stored
   energy, its own energy books, and its real-time factor (CPU time of that run);
   `ros2_fd_realtime_factor` is the same run with the Jacobian by differences. The
   `ros2_swing_*` lines rerun it at 0.2 ms from 60 % of the stride. The `ros2_err_*` lines run
   the core's error-controlled driver (wm_integrate_controlled: ROS2's embedded error estimate,
   at most 1 ms, a step taken again shorter when its error passes the tolerance, the events
   located inside the steps, a Jacobian serving up to 4 steps), with no knowledge of the gait:
   on this device, whose foot rests on its plantarflexion stop in early stance (a stiff loop of
   stop, heel and toe), it is the route that keeps RK4's accuracy.

   2. The walk (--strides N, default 10): the same device with the sound leg regulating the hip
   on Winter's path (wm_walkmech_leg_t.sound_*, our departure: the body's centre of mass moved
   by both legs' ground forces of Winter's walker), a line per stride (heel strike to heel
   strike: heel-off, toe-off, the stance knee's largest flexion, the swing knee's, toe contacts
   in swing, the energy flow A1, A2, A3 and G of Unal Fig 2, the push-off share from storage,
   the stride's books), the spread over strides, and each element's energy stored and returned.

   Our assumptions: the stride lasts 1.1 s and the walk starts at 1.28 m/s (4.6 km/h, Unal
   sec IV-A); the geometry and the masses are bodies.h's and walkmech.h's documented defaults.

   Usage: walkmech_stride [out.csv] [--strides N] [--params FILE] [--cost] [--list]
   (out.csv: the paper stride's angles, torques, powers, stored energies against Winter;
   out_walk.csv the walk's every 5 ms; out_view.csv the stride's frames for the view)
   Ends with summary lines `name = value unit`. */
#include <stdio.h>
#include <time.h>

#include <math.h>

#include "bodies.h"
#include "winter.h"
#include "cli.h"
#include "walker_params.h"

#define ERR_ATOL 1e-4 /* the error-controlled run's tolerances: m, rad, m/s, rad/s, J */
#define ERR_RTOL 1e-3

static double simulated_s; /* the simulated time of every run, s (the summary's last line) */
/* run()'s mode 4: another integrator, from *clock to t_goal or to an event (WM_EVENT, *clock at
   it): the peer bench of tests/peers/cvode_stride.c sets it; the example does not use it */
typedef wm_status (*external_step_fn)(void *ctx, wm_time *clock, wm_real t_goal, wm_real *y,
                                      wm_walkmech_sim *sim);
static external_step_fn external_step;
static void *external_ctx;
static FILE *view;         /* the stride's frames for examples/view/view.py (out_view.csv) */
static FILE *walk_csv;     /* every stride of a run, 5 ms rows (out_walk.csv) */
static int walking;        /* 1: run() walks until its strides end at heel strikes (the walk) */

/* One frame of the device for the view: the hip, knee, ankle, the heel's and toe's lowest
   points, C2's two ends (its top on the thigh, the slider on the foot's rail), the ground's
   force at its centre of pressure on the ground. */
static void view_row(const wm_walkmech_leg_t *m, double t, double pct, const wm_real *y,
                     const wm_walkmech_leg_out *o)
{
    wm_hip_t hip;
    wm_vec2 p[8], cop;
    const wm_real *q = y + WM_WL_THIGH;
    const wm_vec2 down_h = wm_vec2_make(WM_R(0.0), -m->dev.heel.r), down_t = wm_vec2_make(WM_R(0.0), -m->dev.toe.r);
    int i;
    hip.p = wm_vec2_make(y[WM_WL_X], y[WM_WL_Z]);
    hip.v = hip.a = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    p[0] = hip.p;
    p[1] = wm_leg_joint(&m->leg, &hip, q, 1);
    p[2] = wm_leg_joint(&m->leg, &hip, q, 2);
    /* the circles' centres r above their attachments in the foot frame (wm_contact_circle) */
    p[3] = wm_vec2_add(wm_leg_point(&m->leg, &hip, q, NULL, 2, wm_vec2_sub(m->dev.heel.attach, down_h), NULL), down_h);
    p[4] = wm_vec2_add(wm_leg_point(&m->leg, &hip, q, NULL, 2, wm_vec2_sub(m->dev.toe.attach, down_t), NULL), down_t);
    p[5] = wm_leg_point(&m->leg, &hip, q, NULL, 0, m->c2_top, NULL);
    p[6] = wm_leg_point(&m->leg, &hip, q, NULL, 2, wm_vec2_make(y[WM_WL_SLIDER], m->rail_z), NULL);
    /* the moment about the ankle M = (x - ankle.x) Fz - (ground_z - ankle.z) Fx at the CoP x */
    cop = p[2];
    if (o->ground.force.z > WM_R(1.0))
        cop = wm_vec2_make(p[2].x + (o->ground.moment + (m->ground_z - p[2].z) * o->ground.force.x) / o->ground.force.z,
                           m->ground_z);
    p[7] = cop;
    fprintf(view, "%.4f,%.2f", t, pct);
    for (i = 0; i < 8; ++i) fprintf(view, ",%.4f,%.4f", (double)p[i].x, (double)p[i].z);
    fprintf(view, ",%.2f,%.2f,%.3f,%.3f,%.3f\n", (double)o->ground.force.x, (double)o->ground.force.z,
            (double)(y[WM_WL_THIGH] / WM_DEG), (double)(o->knee / WM_DEG), (double)(o->ankle / WM_DEG));
}

typedef struct inputs {
    wm_fourier_t thigh;          /* of time, rad */
    wm_fourier_t hip_z, hip_vx;  /* the hip's path the sound leg's regulator holds (m, m/s) */
    wm_profile_t fz, fx;         /* the sound leg's GRF (N), periodic, of time */
    wm_real knots[51], fz_n[51], fx_n[51];
    double mass, period;
} inputs;

static void input_fn(void *ctx, wm_real t, wm_real *thigh, wm_real *rate, wm_vec2 *f_sound)
{
    const inputs *in = (const inputs *)ctx;
    const wm_real later = t + (wm_real)(0.5 * in->period); /* the other leg: half a stride on */
    *thigh = wm_fourier_eval(&in->thigh, t, rate, NULL);
    *f_sound = wm_vec2_make(wm_profile_eval(&in->fx, later, NULL, NULL),
                            wm_profile_eval(&in->fz, later, NULL, NULL));
}

/* One stride of the device, heel strike to heel strike, in its three phases as Unal sec II
   names them: stance (heel strike to heel-off: the linkage engages), push-off (heel-off to
   toe-off: it releases), swing (toe-off to the next heel strike: the heel's touchdown). */
enum { PHASE_STANCE, PHASE_PUSHOFF, PHASE_SWING };
#define MAX_STRIDES 64
typedef struct stride_stats {
    double t_strike, t_heel_off, t_toe_off;  /* s */
    double stance_knee_max;                  /* deg: flexion, heel strike to heel-off */
    double swing_knee_max, ankle_min, ankle_max; /* deg */
    int swing_toe_contacts;                  /* toe touchdowns between toe-off and heel strike */
    /* the energy flow of Unal Fig 2 / Fig 12 (J): A3 the ankle's absorption in stance, G its
       generation in push-off, A1 the knee's absorption in push-off, A2 its absorption in swing */
    double a1, a2, a3, g;
    double stored[3], returned[3];           /* C2, C3, CL: energy taken in and given back (J) */
    double cl_lost;                          /* what CL held at its release, lost (J) */
    double knee_stance_exchange;             /* the knee's |power| over stance, J (Fig 12: none) */
    double knee_stance_torque, stance_s;     /* its torque's integral over stance (N m s), stance (s) */
    double ankle_power_max;                  /* W over the stride */
    double pushoff_from_storage;             /* what the three gave back in push-off (J) */
    double e_start, work_start, released_start, book_error; /* the stride's books (J) */
} stride_stats;

/* The hip's path of Winter's walker: the body's centre of mass moved by both legs' ground
   forces (his, a half stride apart), a'' = (F(t) + F(t + T/2)) / m - g, integrated twice in
   height (about its mean) and once in speed (about the walk's 1.28 m/s). */
static void hip_path_fn(void *ctx, wm_real t, wm_real *z, wm_real *vz, wm_real *vx)
{
    const inputs *in = (const inputs *)ctx;
    *z = wm_fourier_eval(&in->hip_z, t, vz, NULL);
    *vx = wm_fourier_eval(&in->hip_vx, t, NULL, NULL);
}

typedef struct run_stats {
    stride_stats stride[MAX_STRIDES];
    int n_strides;        /* strides completed (a heel strike ended them) */
    double balance_error, released, e0, e1, work;
    double knee_max, ankle_min, ankle_max, pushoff_work, pushoff_from_storage, stored_peak;
    wm_real grid_thigh[51], grid_knee[51], grid_ankle[51]; /* last stride, deg, 2 % steps */
    int events, ok, grid_n;
    long steps, rejected; /* the error-controlled run's accepted and rejected steps */
    long jacobians;       /* ... and the Jacobians it formed */
} run_stats;

/* Runs `strides` strides with the core's RK4 (ros2 = 0) or ROS2 at step h (1: its Jacobian by
   differences, 2: assembled, 3: assembled and error-controlled up to h), or h_swing from 60 %
   of each stride on (h_swing > 0: the swing,
   which the stride's fixed period times, as it times CL); writes the last one to csv when
   given. */
static run_stats run(const wm_walkmech_leg_t *m, inputs *in, int strides, FILE *csv,
                     const winter_table *w, int ros2, wm_real h, wm_real h_swing)
{
    run_stats r;
    wm_walkmech_sim sim;
    static wm_real work[WM_ROS2_MECH_WORK_LEN(WM_WL_N)];
    wm_real y[WM_WL_N], t = WM_R(0.0), rate;
    wm_time clock = wm_time_make(WM_R(0.0));
    const wm_guard_fn *guards;
    const int n_guards = wm_walkmech_leg_guards(&guards);
    /* the paper's stride: its 1.1 s; a walk: until `strides` strides have ended at a heel strike,
       at most half a stride longer than the input's periods (a late heel strike ends its stride) */
    const wm_real T = (wm_real)in->period, t_stop = T * ((wm_real)strides + (walking ? WM_R(0.5) : WM_R(0.0)));
    wm_rk4 s;
    wm_walkmech_leg_out o;
    double next_out = (double)(T * (wm_real)(strides - 1)), next_walk_row = 0.0;
    wm_real h_try = h; /* the error-controlled run's next step */
    int i, phase = PHASE_STANCE, toe_was_on = 0, heel_was_on = 1;
    double storage_el_prev[3] = {0.0, 0.0, 0.0};
    stride_stats *cur;
    r.ok = 0;
    r.n_strides = 0;
    memset(r.stride, 0, sizeof r.stride);
    r.events = 0;
    r.steps = r.rejected = r.jacobians = 0;
    r.released = 0.0;
    r.knee_max = -1e9;
    r.ankle_min = 1e9;
    r.ankle_max = -1e9;
    r.pushoff_work = r.pushoff_from_storage = r.stored_peak = 0.0;
    r.grid_n = 0;
    sim.model = m;
    sim.input = input_fn;
    sim.input_ctx = in;
    sim.knee = NULL; /* the device's knee alone */
    sim.knee_state = wm_knee_state_init();
    sim.mode = wm_walkmech_leg_mode_init();
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    /* heel strike: Winter's thigh, knee straight, ankle neutral, heel on the ground */
    y[WM_WL_THIGH] = wm_fourier_eval(&in->thigh, WM_R(0.0), &rate, NULL);
    y[WM_WL_SHANK] = y[WM_WL_FOOT] = y[WM_WL_THIGH];
    y[WM_WL_W_THIGH] = y[WM_WL_W_SHANK] = y[WM_WL_W_FOOT] = rate;
    y[WM_WL_SLIDER] = m->dev.slider_back_inner;
    y[WM_WL_VX] = WM_R(1.28);
    {
        wm_walkmech_leg_out o0;
        (void)wm_walkmech_leg_eval(&sim, WM_R(0.0), y, NULL, &o0);
        y[WM_WL_Z] = o0.ground.heel_d - WM_R(0.001); /* the heel 1 mm into the ground: it lands */
    }
    /* the regulated sound leg holds Winter's hip path, its height at heel strike where the
       leg's geometry puts the hip */
    sim.hip_path = hip_path_fn;
    in->hip_z.a0 += y[WM_WL_Z] - wm_fourier_eval(&in->hip_z, WM_R(0.0), NULL, NULL);
    r.released += (double)wm_walkmech_leg_update_mode(&sim, t, y);
    r.e0 = (double)wm_walkmech_leg_energy(&sim, y);
    cur = &r.stride[0];
    cur->e_start = r.e0;
    if (wm_walkmech_leg_eval(&sim, t, y, NULL, &o) == WM_OK) {
        storage_el_prev[0] = (double)o.c2_energy;
        storage_el_prev[1] = (double)o.c3_energy;
        storage_el_prev[2] = (double)o.cl_energy;
    }
    cur->stance_knee_max = cur->swing_knee_max = cur->ankle_max = -1e9;
    cur->ankle_min = 1e9;
    /* ROS2 with the assembled Jacobian factorises the reduced 10 x 10 system of the model's
       positions eliminated (wm_ros2_make_mechanical: the same steps to rounding) */
    s = ros2 >= 2 ? wm_ros2_make_mechanical(WM_WL_N, WM_WL_NQ, WM_WL_VX, wm_walkmech_leg_rhs,
                                            wm_walkmech_leg_jacobian, &sim, work)
        : ros2 ? wm_ros2_make(WM_WL_N, wm_walkmech_leg_rhs, NULL, &sim, work)
               : wm_rk4_make(WM_WL_N, wm_walkmech_leg_rhs, &sim, work);
    /* error-controlled: a Jacobian serves up to 4 steps (a lagged one that fails the error
       test is refreshed by the driver's rejection; at fixed steps it would not be) */
    if (ros2 == 3) s.jac_reuse = 4;
    while (t < t_stop && !(walking && r.n_strides >= strides)) {
        /* one step per call, on a compensated clock: it does not drift however long the run */
        int which;
        const wm_real hs = (h_swing > WM_R(0.0) && fmod((double)t, (double)T) >= 0.6 * (double)T) ? h_swing : h;
        wm_status st;
        double storage, ph, dt, released_now;
        if (ros2 == 4) { /* another integrator (tests/peers/cvode_stride.c): to t + h, or an event */
            st = external_step(external_ctx, &clock, t_stop - t < h ? t_stop : t + h, y, &sim);
            if (st < 0) return r;
        } else if (ros2 == 3) { /* error-controlled: the core's driver, up to h of the stride at a call
                            (so that the books below see each stretch), its events located */
            static wm_real scratch[WM_STEP_CONTROL_WORK_LEN(WM_WL_N)];
            wm_step_control ctl = wm_step_control_default();
            wm_step_stats ss;
            ctl.atol = WM_R(ERR_ATOL);
            ctl.rtol = WM_R(ERR_RTOL);
            ctl.h_min = WM_R(1e-8); /* at the heel's and the stops' kinks the error wants 1e-6 s */
            ctl.h_max = h;
            st = wm_integrate_controlled(&s, &clock, t_stop - t < h ? t_stop : t + h, &h_try, y, &ctl, guards, n_guards,
                                         WM_R(1e-9), &which, &ss, scratch);
            if (st < 0) return r;
            r.steps += ss.accepted;
            r.rejected += ss.rejected;
            r.jacobians += ss.jacobians;
        } else {
            st = wm_rk4_advance(&s, &clock, t_stop - t < hs ? t_stop - t : hs, hs, y, NULL,
                                guards, n_guards, WM_R(1e-9), &which);
            if (st < 0) return r;
        }
        dt = (double)(wm_time_value(clock) - t);
        simulated_s += dt;
        t = wm_time_value(clock);
        released_now = 0.0;
        if (st == WM_EVENT) {
            ++r.events;
            released_now = (double)wm_walkmech_leg_update_mode(&sim, t, y);
            r.released += released_now;
        }
        if (wm_walkmech_leg_eval(&sim, t, y, NULL, &o) != WM_OK) return r;
        if ((double)y[WM_WL_Z] < 0.3) return r; /* fell */
        storage = (double)(o.c2_energy + o.c3_energy + o.cl_energy);
        {
            /* the stride's phases from the device's own state (the linkage and the contacts) */
            const double p_knee = (double)((o.tau_knee + o.tau_knee_added) * o.knee_rate);
            const double p_ank = (double)(o.tau_ankle * o.ankle_rate);
            const double el[3] = {(double)o.c2_energy, (double)o.c3_energy, (double)o.cl_energy};
            const int heel_on = o.ground.heel_d > WM_R(0.0), toe_on = o.ground.toe_d > WM_R(0.0);
            const double knee_deg = (double)(o.knee / WM_DEG), ankle_deg = (double)(o.ankle / WM_DEG);
            int e;
            if (phase == PHASE_STANCE && sim.mode.cl.engaged) {
                phase = PHASE_PUSHOFF;
                cur->t_heel_off = (double)t;
            } else if (phase == PHASE_PUSHOFF && !sim.mode.cl.engaged) {
                phase = PHASE_SWING;
                cur->t_toe_off = (double)t;
            } else if (phase == PHASE_SWING) {
                if (toe_on && !toe_was_on && !heel_on) ++cur->swing_toe_contacts;
                if (heel_on && !heel_was_on) { /* heel strike: the stride ends */
                    const double e_now = (double)wm_walkmech_leg_energy(&sim, y);
                    const double w_now = (double)(y[WM_WL_WORK_HIP] + y[WM_WL_WORK_SOUND] +
                                                  y[WM_WL_WORK_GROUND] + y[WM_WL_WORK_OTHER]);
                    cur->book_error = (w_now - cur->work_start) - (r.released - cur->released_start) -
                                      (e_now - cur->e_start);
                    if (++r.n_strides < MAX_STRIDES) {
                        cur = &r.stride[r.n_strides];
                        cur->t_strike = (double)t;
                        cur->e_start = e_now;
                        cur->work_start = w_now;
                        cur->released_start = r.released;
                        cur->stance_knee_max = cur->swing_knee_max = cur->ankle_max = -1e9;
                        cur->ankle_min = 1e9;
                    }
                    phase = PHASE_STANCE;
                }
            }
            toe_was_on = toe_on;
            heel_was_on = heel_on;
            if (phase == PHASE_STANCE && knee_deg > cur->stance_knee_max) cur->stance_knee_max = knee_deg;
            if (phase == PHASE_SWING && knee_deg > cur->swing_knee_max) cur->swing_knee_max = knee_deg;
            if (ankle_deg < cur->ankle_min) cur->ankle_min = ankle_deg;
            if (ankle_deg > cur->ankle_max) cur->ankle_max = ankle_deg;
            if (p_ank > cur->ankle_power_max) cur->ankle_power_max = p_ank;
            if (phase == PHASE_STANCE) {
                cur->knee_stance_exchange += fabs(p_knee) * dt;
                cur->knee_stance_torque += (double)(o.tau_knee + o.tau_knee_added) * dt;
                cur->stance_s += dt;
            }
            if (phase == PHASE_STANCE && p_ank < 0.0) cur->a3 -= p_ank * dt;
            if (phase == PHASE_PUSHOFF && p_ank > 0.0) cur->g += p_ank * dt;
            if (phase == PHASE_PUSHOFF && p_knee < 0.0) cur->a1 -= p_knee * dt;
            if (phase == PHASE_SWING && p_knee < 0.0) cur->a2 -= p_knee * dt;
            cur->cl_lost += released_now;
            for (e = 0; e < 3; ++e) {
                /* CL's release drops its energy to zero: a loss, not a return */
                const double de = el[e] - storage_el_prev[e] + (e == 2 ? released_now : 0.0);
                if (de > 0.0) cur->stored[e] += de;
                else cur->returned[e] -= de;
                if (phase == PHASE_PUSHOFF && de < 0.0) cur->pushoff_from_storage -= de;
                storage_el_prev[e] = el[e];
            }
        }
        ph = fmod((double)t, (double)T) / (double)T;
        if ((double)t >= (double)(T * (wm_real)(strides - 1))) {
            /* the last stride: extremes, push-off (ankle power > 0 from 40 % to 70 %) */
            if ((double)(o.knee / WM_DEG) > r.knee_max) r.knee_max = (double)(o.knee / WM_DEG);
            if ((double)(o.ankle / WM_DEG) < r.ankle_min) r.ankle_min = (double)(o.ankle / WM_DEG);
            if ((double)(o.ankle / WM_DEG) > r.ankle_max) r.ankle_max = (double)(o.ankle / WM_DEG);
            if (storage > r.stored_peak) r.stored_peak = storage;
            while (r.grid_n <= 50 && ph * 50.0 + 1e-9 >= (double)r.grid_n) {
                r.grid_thigh[r.grid_n] = y[WM_WL_THIGH] / WM_DEG;
                r.grid_knee[r.grid_n] = o.knee / WM_DEG;
                r.grid_ankle[r.grid_n] = o.ankle / WM_DEG;
                ++r.grid_n;
            }
            if (csv && (double)t >= next_out) {
                int k = (int)(ph * 50.0 + 0.5);
                if (k > 50) k = 50;
                fprintf(csv, "%.4f,%.1f,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f,%.1f,%.1f\n",
                        (double)t, 100.0 * ph, (double)(y[WM_WL_THIGH] / WM_DEG), (double)(o.knee / WM_DEG),
                        (double)(o.ankle / WM_DEG), w->v[k][W91_HIP], w->v[k][W91_KNEE], w->v[k][W91_ANKLE],
                        (double)o.tau_knee, (double)o.tau_ankle, (double)(o.tau_knee * o.knee_rate),
                        (double)(o.tau_ankle * o.ankle_rate), (double)o.c2_energy, (double)o.c3_energy,
                        (double)o.cl_energy, (double)y[WM_WL_SLIDER], (double)o.ground.heel_n,
                        (double)o.ground.toe_n);
                if (view) view_row(m, (double)t, 100.0 * ph, y, &o);
                next_out += 0.005;
            }
        }
        if (walk_csv && (double)t >= next_walk_row) {
            fprintf(walk_csv, "%.4f,%d,%.2f,%d,%.3f,%.3f,%.3f,%.4f,%.1f,%.1f,%.2f,%.2f,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f\n",
                    (double)t, r.n_strides + 1, 100.0 * ((double)t - cur->t_strike) / (double)T, phase,
                    (double)(y[WM_WL_THIGH] / WM_DEG), (double)(o.knee / WM_DEG), (double)(o.ankle / WM_DEG),
                    (double)y[WM_WL_Z], (double)o.ground.heel_n, (double)o.ground.toe_n, (double)o.tau_knee,
                    (double)o.tau_ankle, (double)(o.tau_knee * o.knee_rate), (double)(o.tau_ankle * o.ankle_rate),
                    (double)o.c2_energy, (double)o.c3_energy, (double)o.cl_energy, (double)y[WM_WL_SLIDER]);
            next_walk_row += 0.005;
        }
    }
    /* the last stride's push-off: what the storage elements gave back over the ankle's
       generation, heel-off to toe-off (the device's own events) */
    r.pushoff_work = r.stride[r.n_strides < MAX_STRIDES ? r.n_strides : MAX_STRIDES - 1].g;
    r.pushoff_from_storage = r.stride[r.n_strides < MAX_STRIDES ? r.n_strides : MAX_STRIDES - 1].pushoff_from_storage;
    if (walking && r.n_strides > 0) { /* a walk: its last completed stride */
        r.pushoff_work = r.stride[(r.n_strides < MAX_STRIDES ? r.n_strides : MAX_STRIDES) - 1].g;
        r.pushoff_from_storage = r.stride[(r.n_strides < MAX_STRIDES ? r.n_strides : MAX_STRIDES) - 1].pushoff_from_storage;
    }
    r.e1 = (double)wm_walkmech_leg_energy(&sim, y);
    r.work = (double)(y[WM_WL_WORK_HIP] + y[WM_WL_WORK_SOUND] + y[WM_WL_WORK_GROUND] + y[WM_WL_WORK_OTHER]);
    r.balance_error = r.work - r.released - (r.e1 - r.e0);
    r.ok = 1;
    return r;
}

/* A ROS2 run q (its check run qc) against the RK4 reference r: `<prefix>_` summary lines, the
   angles on the 2 % grid of the stride (RMS), push-off share, peak storage, the books. */
static void compare(const char *prefix, const run_stats *q, const run_stats *qc, const run_stats *r,
                    double cpu_s, double period)
{
    double dh = 0.0, dk = 0.0, da = 0.0;
    const int n = q->grid_n < r->grid_n ? q->grid_n : r->grid_n;
    int i;
    for (i = 0; i < n; ++i) {
        dh += pow((double)(q->grid_thigh[i] - r->grid_thigh[i]), 2.0);
        dk += pow((double)(q->grid_knee[i] - r->grid_knee[i]), 2.0);
        da += pow((double)(q->grid_ankle[i] - r->grid_ankle[i]), 2.0);
    }
    printf("%s_events = %d\n", prefix, q->events);
    printf("%s_realtime_factor = %.0f (one stride, CPU time of this run)\n", prefix,
           cpu_s > 0.0 ? period / cpu_s : 0.0);
    printf("%s_rms_vs_rk4_hip_deg = %.3f deg (goal 0.5)\n", prefix, sqrt(dh / n));
    printf("%s_rms_vs_rk4_knee_deg = %.3f deg (goal 0.5)\n", prefix, sqrt(dk / n));
    printf("%s_rms_vs_rk4_ankle_deg = %.3f deg (goal 0.5)\n", prefix, sqrt(da / n));
    printf("%s_pushoff_from_storage_pct = %.1f %% (RK4 %.1f %%)\n", prefix,
           q->pushoff_work > 0.0 ? 100.0 * q->pushoff_from_storage / q->pushoff_work : 0.0,
           100.0 * r->pushoff_from_storage / r->pushoff_work);
    printf("%s_stored_energy_peak_J = %.3f J (RK4 %.3f J)\n", prefix, q->stored_peak, r->stored_peak);
    printf("%s_energy_balance_error_J = %.3e J (goal 0.05)\n", prefix, qc->balance_error);
}

/* The inputs of Winter's (1991) natural stride: his hip angle's fit for the thigh, his vertical
   and forward ground force (times the body's mass) for the sound leg. 0 on success. */
static int setup_inputs(inputs *in, const wm_walkmech_leg_t *m, const winter_table *w)
{
    wm_real hip[50];
    int i;
    in->mass = 75.0;
    in->period = (double)m->stride_period;
    for (i = 0; i < 51; ++i) {
        in->knots[i] = m->stride_period * (wm_real)i / WM_R(50.0);
        in->fz_n[i] = (wm_real)(in->mass * w->v[i][W91_GRF_Z]);
        in->fx_n[i] = (wm_real)(in->mass * w->v[i][W91_GRF_X]);
        if (i < 50) hip[i] = (wm_real)(w->v[i][W91_HIP] * 0.017453292519943295);
    }
    in->fz.t = in->fx.t = in->knots;
    in->fz.y = in->fz_n;
    in->fx.y = in->fx_n;
    in->fz.n = in->fx.n = 51;
    in->fz.mode = in->fx.mode = WM_PROFILE_LINEAR;
    in->fz.periodic = in->fx.periodic = 1;
    {
        /* the body's accelerations from both legs' forces (Winter's per kg), then their
           integrals term by term: z = sum -(a_k cos + b_k sin) / (k w)^2, vx = sum (a_k sin - b_k cos) / (k w) */
        wm_real az[50], ax[50];
        int k;
        for (i = 0; i < 50; ++i) {
            az[i] = (wm_real)(w->v[i][W91_GRF_Z] + w->v[(i + 25) % 50][W91_GRF_Z] - 9.81);
            ax[i] = (wm_real)(w->v[i][W91_GRF_X] + w->v[(i + 25) % 50][W91_GRF_X]);
        }
        if (wm_fourier_fit(az, 50, m->stride_period, 8, &in->hip_z) != WM_OK ||
            wm_fourier_fit(ax, 50, m->stride_period, 8, &in->hip_vx) != WM_OK)
            return 1;
        for (k = 0; k < in->hip_z.n; ++k) {
            const wm_real kw = (wm_real)(k + 1) * in->hip_z.w, a = in->hip_z.a[k], b = in->hip_z.b[k];
            in->hip_z.a[k] = -a / (kw * kw);
            in->hip_z.b[k] = -b / (kw * kw);
            {
                const wm_real ax_k = in->hip_vx.a[k], bx_k = in->hip_vx.b[k];
                in->hip_vx.a[k] = -bx_k / kw;
                in->hip_vx.b[k] = ax_k / kw;
            }
        }
        in->hip_z.a0 = WM_R(0.0); /* the height about its mean: the caller sets the mean */
        in->hip_vx.a0 = WM_R(1.28); /* Unal sec IV-A: 4.6 km/h */
    }
    return wm_fourier_fit(hip, 50, m->stride_period, 8, &in->thigh) != WM_OK;
}

static const char usage[] =
    "usage: walkmech_stride [out.csv] [--strides N] [--params FILE] [--cost] [--list]\n"
    "  the WalkMECH prosthesis (Unal et al. 2010) on Winter's hip motion: one stride in the paper's\n"
    "  configuration (the sound leg's force open-loop), then N strides (default 10, 0: none) with the\n"
    "  sound leg regulating the hip on Winter's path\n"
    "  --params FILE  leg and device parameters by name, \"name value\" lines (wm_walkmech_leg_param_name)\n"
    "  --cost         the N strides alone, and their search cost (examples/python/walkmech_search.py)\n"
    "  --list         the walk's parameters as a --params file (name value lines) and exit\n"
    "  out.csv: the paper stride's angles, torques, powers, stored energies; out_walk.csv: the N strides\n";

/* The sound leg's regulator of the walk of many strides (wm_walkmech_leg_t.sound_*: OUR
   DEPARTURE from the paper's open-loop force, which Winter's force, not the subject's own, cannot
   drive for more than one stride): gains found with the device's parameters by
   examples/python/walkmech_search.py; a --params file may set them. */
#define WALK_SOUND_KZ 4519.0 /* N/m */
#define WALK_SOUND_CZ 227.7  /* N s/m */
#define WALK_SOUND_CX 150.0   /* N s/m */

/* Winter's energy flow of Unal Fig 2 (J for a 75 kg body): his knee and ankle powers (W/kg)
   over his phases, stance 0-40 % (heel-off about 40 %), push-off 40-62 % (toe-off at 62 %),
   swing 62-100 % (our reading of Fig 2's instants). */
static void winter_energy_flow(const winter_table *w, double period, double mass, double *a1,
                               double *a2, double *a3, double *g)
{
    int i;
    *a1 = *a2 = *a3 = *g = 0.0;
    for (i = 0; i < 50; ++i) {
        const double dt = period / 50.0, pct = 2.0 * i + 1.0;
        const double pk = 0.5 * (w->v[i][W91_KNEE_POWER] + w->v[i + 1][W91_KNEE_POWER]) * mass;
        const double pa = 0.5 * (w->v[i][W91_ANKLE_POWER] + w->v[i + 1][W91_ANKLE_POWER]) * mass;
        if (pct < 40.0 && pa < 0.0) *a3 -= pa * dt;
        if (pct >= 40.0 && pct < 62.0 && pa > 0.0) *g += pa * dt;
        if (pct >= 40.0 && pct < 62.0 && pk < 0.0) *a1 -= pk * dt;
        if (pct >= 62.0 && pk < 0.0) *a2 -= pk * dt;
    }
}

static double winter_knee_peak(const winter_table *w)
{
    double p = -1e9;
    int i;
    for (i = 0; i <= 50; ++i)
        if (w->v[i][W91_KNEE] > p) p = w->v[i][W91_KNEE];
    return p;
}

/* The search cost of a walk of n strides: 100 for each stride not completed, and for each
   completed one 10 times the squared excess of its stance knee over 2 deg (the goal), the
   squares of its heel strike's lateness (in 30 ms) and of its swing knee's distance from
   Winter's peak (in 10 deg), and 50 for each toe contact in its swing (the goal: none). */
static double walk_cost(const run_stats *r, int n, double period, double winter_knee_peak)
{
    double cost = 100.0 * (double)(n - r->n_strides);
    int k;
    for (k = 0; k < r->n_strides && k < MAX_STRIDES; ++k) {
        const stride_stats *q = &r->stride[k];
        const double ex = q->stance_knee_max - 2.0, sw = (q->swing_knee_max - winter_knee_peak) / 10.0;
        const double late = (k + 1 < MAX_STRIDES ? r->stride[k + 1].t_strike : 0.0) - (double)(k + 1) * period;
        if (ex > 0.0) cost += 10.0 * ex * ex;
        cost += 50.0 * (double)q->swing_toe_contacts + sw * sw + (late / 0.03) * (late / 0.03);
    }
    return cost;
}

static double sd_of(const double *x, int n, double *mean)
{
    double m = 0.0, v = 0.0;
    int i;
    for (i = 0; i < n; ++i) m += x[i];
    m = n > 0 ? m / n : 0.0;
    for (i = 0; i < n; ++i) v += (x[i] - m) * (x[i] - m);
    if (mean) *mean = m;
    return n > 1 ? sqrt(v / (n - 1)) : 0.0;
}

/* The walk's report: a line per stride, the summary lines, the energy flow beside Winter's. */
static void report_walk(const run_stats *r, int n, double period, const winter_table *w, double cpu_s)
{
    double skm[MAX_STRIDES], swk[MAX_STRIDES], amin[MAX_STRIDES], st[MAX_STRIDES], share[MAX_STRIDES];
    double mean[5], sd[5], worst_book = 0.0, stance_max = -1e9, stance_max_later = -1e9, flow[4] = {0, 0, 0, 0}, wa1, wa2, wa3, wg;
    double el_stored[3] = {0, 0, 0}, el_returned[3] = {0, 0, 0}, lost = 0.0, g_sum = 0.0, from_sum = 0.0;
    double exchange = 0.0, torque_int = 0.0, stance_time = 0.0;
    int k, toe = 0, m = r->n_strides < MAX_STRIDES ? r->n_strides : MAX_STRIDES, e;
    static const char *const el_name[3] = {"c2", "c3", "cl"};
    printf("walk: %d strides on Winter's hip motion, the sound leg regulating the hip on Winter's path\n", n);
    printf("%6s %8s %8s %8s %8s %8s %8s %6s %6s %6s %6s %6s %7s %9s\n", "stride", "strike_s", "heeloff_s",
           "toeoff_s", "stanceK", "swingK", "ankleMin", "toe", "A1_J", "A2_J", "A3_J", "G_J", "store%", "book_J");
    for (k = 0; k < m; ++k) {
        const stride_stats *q = &r->stride[k];
        const double T = k + 1 < MAX_STRIDES && k + 1 <= r->n_strides ? r->stride[k + 1].t_strike - q->t_strike : period;
        skm[k] = q->stance_knee_max;
        swk[k] = q->swing_knee_max;
        amin[k] = q->ankle_min;
        st[k] = T;
        share[k] = q->g > 0.0 ? 100.0 * q->pushoff_from_storage / q->g : 0.0;
        toe += q->swing_toe_contacts;
        if (q->stance_knee_max > stance_max) stance_max = q->stance_knee_max;
        if (k > 0 && q->stance_knee_max > stance_max_later) stance_max_later = q->stance_knee_max;
        if (fabs(q->book_error) > worst_book) worst_book = fabs(q->book_error);
        printf("%6d %8.3f %8.3f %8.3f %8.2f %8.2f %8.2f %6d %6.2f %6.2f %6.2f %6.2f %7.1f %9.2e\n", k + 1, q->t_strike,
               q->t_heel_off, q->t_toe_off, q->stance_knee_max, q->swing_knee_max, q->ankle_min,
               q->swing_toe_contacts, q->a1, q->a2, q->a3, q->g, share[k], q->book_error);
        /* the flow and the elements' books, the first stride (from the initial state) left out */
        if (k > 0 || m == 1) {
            flow[0] += q->a1;
            flow[1] += q->a2;
            flow[2] += q->a3;
            flow[3] += q->g;
            for (e = 0; e < 3; ++e) {
                el_stored[e] += q->stored[e];
                el_returned[e] += q->returned[e];
            }
            lost += q->cl_lost;
            exchange += q->knee_stance_exchange;
            torque_int += q->knee_stance_torque;
            stance_time += q->stance_s;
            g_sum += q->g;
            from_sum += q->pushoff_from_storage;
        }
    }
    sd[0] = sd_of(skm, m, &mean[0]);
    sd[1] = sd_of(swk, m, &mean[1]);
    sd[2] = sd_of(amin, m, &mean[2]);
    sd[3] = sd_of(st, m, &mean[3]);
    sd[4] = sd_of(share, m, &mean[4]);
    winter_energy_flow(w, period, 75.0, &wa1, &wa2, &wa3, &wg);
    printf("strides = %d (of %d asked: heel strike to heel strike)\n", r->n_strides, n);
    printf("stance_knee_flexion_max_deg = %.2f deg (goal 2: heel strike to heel-off, every stride)\n", m > 0 ? stance_max : 0.0);
    printf("stance_knee_flexion_max_after_first_deg = %.2f deg (the same from the 2nd stride: the first starts from the "
           "initial state)\n", m > 1 ? stance_max_later : 0.0);
    printf("swing_toe_contacts = %d (toe touchdowns between toe-off and heel strike, all strides)\n", toe);
    printf("stride_time_s = %.4f s (sd %.4f; the hip input's period %.2f)\n", mean[3], sd[3], period);
    printf("stride_spread_stance_knee_deg = %.3f deg (sd over strides; mean %.2f)\n", sd[0], mean[0]);
    printf("stride_spread_swing_knee_deg = %.3f deg (sd; mean %.2f, Winter's peak %.1f)\n", sd[1], mean[1],
           winter_knee_peak(w));
    printf("stride_spread_ankle_min_deg = %.3f deg (sd; mean %.2f)\n", sd[2], mean[2]);
    printf("stride_spread_pushoff_from_storage_pct = %.3f %% (sd; mean %.1f)\n", sd[4], mean[4]);
    if (m > 1 || m == 1) {
        const int nf = m > 1 ? m - 1 : 1;
        printf("walk_A1_J = %.2f J (knee absorption in push-off, a stride; Winter %.2f)\n", flow[0] / nf, wa1);
        printf("walk_A2_J = %.2f J (knee absorption in swing; Winter %.2f)\n", flow[1] / nf, wa2);
        printf("walk_A3_J = %.2f J (ankle absorption in stance; Winter %.2f)\n", flow[2] / nf, wa3);
        printf("walk_G_J = %.2f J (ankle generation in push-off; Winter %.2f)\n", flow[3] / nf, wg);
        printf("walk_absorbed_over_generated = %.2f (A1 + A2 + A3 over G; Winter %.2f: Unal sec II, \"almost a complete balance\")\n",
               flow[3] > 0.0 ? (flow[0] + flow[1] + flow[2]) / flow[3] : 0.0, wg > 0.0 ? (wa1 + wa2 + wa3) / wg : 0.0);
        for (e = 0; e < 3; ++e)
            printf("walk_%s_stored_J = %.2f J (a stride; returned %.2f)\n", el_name[e], el_stored[e] / nf, el_returned[e] / nf);
        printf("walk_cl_lost_J = %.3f J (held by CL at its release, a stride)\n", lost / nf);
        printf("walk_knee_stance_exchange_J = %.3f J (the knee's |power| over stance, a stride; Unal Fig 12: none)\n",
               exchange / nf);
        printf("walk_knee_stance_torque_Nm = %.1f N m (its mean over stance, flexion-positive: the hyperextension "
               "stop's; Unal Fig 11: positive)\n", stance_time > 0.0 ? torque_int / stance_time : 0.0);
        if (m > 0) {
        /* the last stride's peak ankle power beside Winter's (his 2 % samples, our 75 kg) */
        double wa = -1e9;
        for (k = 0; k <= 50; ++k)
            if (w->v[k][W91_ANKLE_POWER] > wa) wa = w->v[k][W91_ANKLE_POWER];
        printf("walk_ankle_power_peak_W_per_kg = %.2f W/kg (the last stride's; Winter %.2f)\n",
               r->stride[m - 1].ankle_power_max / 75.0, wa);
    }
    printf("walk_pushoff_from_storage_pct = %.1f %% (what C2, C3 and CL gave back in push-off over G; paper 76 %%)\n",
               g_sum > 0.0 ? 100.0 * from_sum / g_sum : 0.0);
    }
    printf("walk_energy_books_max_J = %.2e J (the worst stride's work minus losses minus energy change; goal 0.05)\n", worst_book);
    printf("walk_realtime_factor = %.0f (RK4 at 20 us, CPU time)\n", cpu_s > 0.0 ? (double)n * period / cpu_s : 0.0);
}

int main(int argc, char **argv)
{
    static winter_table w;
    static inputs in;
    wm_walkmech_leg_t m = wm_walkmech_leg_default(), walk, check;
    static run_stats r, rc, q, qc, qa, qac, qe, qec, wr;
    int i, strides = 10, cost_only = 0, list = 0;
    double ros2_cpu_s, ros2_fd_cpu_s, ros2_air_cpu_s, ros2_err_cpu_s, walk_cpu_s;
    const char *csv_path = NULL, *params = NULL;
    FILE *csv;
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            printf("%s", usage);
            return 0;
        } else if (!strcmp(argv[i], "--strides")) {
            const double v = cli_number_arg(argc, argv, i++, usage);
            if (!(v >= 0.0 && v <= MAX_STRIDES - 1 && v == floor(v))) {
                fprintf(stderr, "walkmech_stride: --strides takes a whole number in 0..%d\n%s", MAX_STRIDES - 1, usage);
                return 2;
            }
            strides = (int)v;
        } else if (!strcmp(argv[i], "--params") && i + 1 < argc) params = argv[++i];
        else if (!strcmp(argv[i], "--cost")) cost_only = 1;
        else if (!strcmp(argv[i], "--list")) list = 1;
        else if (argv[i][0] == '-' || csv_path) { /* an unknown option, or a second file name */
            fprintf(stderr, "walkmech_stride: %s '%s'\n%s", argv[i][0] == '-' ? "unknown option" : "unexpected argument",
                    argv[i], usage);
            return 2;
        } else csv_path = argv[i];
    }
    if (winter_load_rows("data/winter1991_natural_2pct.csv", &w, 51, W91_COLS) != 0) return 1;
    /* the walk's regulator, then the file (which may set it), then the paper's configuration:
       the same device with the sound leg's force open-loop */
    m.sound_kz = WM_R(WALK_SOUND_KZ);
    m.sound_cz = WM_R(WALK_SOUND_CZ);
    m.sound_cx = WM_R(WALK_SOUND_CX);
    if (params && walkmech_leg_params_read(params, &m) < 0) return 1;
    if (wm_walkmech_leg_check(&m) != WM_OK) {
        fprintf(stderr, "%s: the parameters fail wm_walkmech_leg_check (status %d)\n", params ? params : "the defaults",
                (int)wm_walkmech_leg_check(&m));
        return 1;
    }
    walk = m;
    if (list) {
        for (i = 0; i < WM_WALKMECH_LEG_PARAMS; ++i)
            printf("%s %.17g\n", wm_walkmech_leg_param_name(i), (double)wm_walkmech_leg_param_get(&walk, i));
        return 0;
    }
    m.sound_kz = m.sound_cz = m.sound_cx = WM_R(0.0);
    if (setup_inputs(&in, &m, &w) != 0) return 1;
    if (cost_only) {
        walking = 1;
        wr = run(&walk, &in, strides, NULL, &w, 0, WM_R(2e-5), WM_R(0.0));
        printf("strides = %d\n", wr.n_strides);
        printf("search_cost = %.6f\n", walk_cost(&wr, strides, (double)walk.stride_period, winter_knee_peak(&w)));
        return 0;
    }
    csv = cli_open_out(csv_path);
    if (csv)
        fprintf(csv, "t_s,pct_stride,thigh_deg,knee_deg,ankle_deg,winter_hip_deg,winter_knee_deg,"
                     "winter_ankle_deg,tau_knee_Nm,tau_ankle_Nm,p_knee_W,p_ankle_W,E_C2_J,E_C3_J,E_CL_J,"
                     "slider_m,heel_N,toe_N\n");
    if ((view = sibling_out(csv_path, "_view")) != NULL) {
        fprintf(view, "# walkmech view\n# title: WalkMECH (Unal et al. 2010): one stride on Winter's hip motion, RK4 at 20 us\n"
                      "# points: hip knee ankle heel toe c2_top slider\n"
                      "# segments: hip-knee knee-ankle ankle-heel heel-toe toe-ankle c2_top-slider\n"
                      "# prosthetic: knee ankle heel toe c2_top slider\n# prosthetic_side: R\n"
                      "# centre: hip\n# weight: %.3f\n# forces: ground@cop\n# joints: hip_R knee_R ankle_R\n",
                (double)(m.leg.gravity * (m.m_hip + m.leg.seg[0].mass + m.leg.seg[1].mass + m.leg.seg[2].mass)));
        fprintf(view, "t,pct_stride,hip_x,hip_z,knee_x,knee_z,ankle_x,ankle_z,heel_x,heel_z,toe_x,toe_z,"
                      "c2_top_x,c2_top_z,slider_x,slider_z,cop_x,cop_z,Fground_x,Fground_z,hip_R,knee_R,ankle_R\n");
    }
    r = run(&m, &in, 1, csv, &w, 0, WM_R(2e-5), WM_R(0.0));
    cli_close_out(csv, csv_path);
    cli_close_out(view, "the _view.csv beside the output");
    view = NULL;
    check = m;
    check.dev.ground_hc.lambda = WM_R(0.0); /* the check run: no contact damping */
    rc = run(&check, &in, 1, NULL, &w, 0, WM_R(2e-5), WM_R(0.0));
    /* the same stride with the linearly implicit ROS2 at 1 ms (the assembled Jacobian),
       against the RK4 run at 20 us as the reference, each with its check run (its own books);
       then with 0.2 ms in the swing (from 60 % of the stride: the ankle's stops' impacts, which
       1 ms damps); then 1 ms with the Jacobian by differences, for its time */
    {
        clock_t c0 = clock();
        q = run(&m, &in, 1, NULL, &w, 2, WM_R(1e-3), WM_R(0.0));
        ros2_cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
        qc = run(&check, &in, 1, NULL, &w, 2, WM_R(1e-3), WM_R(0.0));
        c0 = clock();
        qa = run(&m, &in, 1, NULL, &w, 2, WM_R(1e-3), WM_R(2e-4));
        ros2_air_cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
        qac = run(&check, &in, 1, NULL, &w, 2, WM_R(1e-3), WM_R(2e-4));
        c0 = clock();
        qe = run(&m, &in, 1, NULL, &w, 3, WM_R(1e-3), WM_R(0.0));
        ros2_err_cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
        qec = run(&check, &in, 1, NULL, &w, 3, WM_R(1e-3), WM_R(0.0));
        c0 = clock();
        (void)run(&m, &in, 1, NULL, &w, 1, WM_R(1e-3), WM_R(0.0));
        ros2_fd_cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
    }
    if (!r.ok || !rc.ok || !q.ok || !qc.ok || !qa.ok || !qac.ok) {
        printf("the stride simulation failed (fell or diverged: RK4 %d %d, ROS2 %d %d, ROS2 swing %d %d)\n", r.ok, rc.ok, q.ok, qc.ok, qa.ok, qac.ok);
        return 1;
    }
    {
        /* against Winter's natural-cadence angles on the 2 % grid (the last point, 100 %, is
           the next heel strike: the grid stops at 98 %) */
        wm_real wt[50] = {0}, wk[50] = {0}, wa[50] = {0};
        wm_error_stats et, ek, ea;
        int n = r.grid_n < 50 ? r.grid_n : 50;
        for (i = 0; i < n; ++i) {
            wt[i] = (wm_real)w.v[i][W91_HIP];
            wk[i] = (wm_real)w.v[i][W91_KNEE];
            wa[i] = (wm_real)w.v[i][W91_ANKLE];
        }
        (void)wm_gait_error(wt, r.grid_thigh, n, &et);
        (void)wm_gait_error(wk, r.grid_knee, n, &ek);
        (void)wm_gait_error(wa, r.grid_ankle, n, &ea);
        printf("%6s %8s %8s %8s %8s %8s %8s\n", "%", "hip", "Winter", "knee", "Winter", "ankle", "Winter");
        for (i = 0; i < n; i += 5)
            printf("%6d %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f\n", 2 * i, (double)r.grid_thigh[i],
                   (double)wt[i], (double)r.grid_knee[i], (double)wk[i], (double)r.grid_ankle[i],
                   (double)wa[i]);
        printf("mae_hip_vs_winter_deg = %.2f deg\n", (double)et.mae);
        printf("mae_knee_vs_winter_deg = %.2f deg\n", (double)ek.mae);
        printf("mae_ankle_vs_winter_deg = %.2f deg\n", (double)ea.mae);
    }
    printf("paper_strides = 1 (the paper's configuration: one stride, the sound leg's force open-loop)\n");
    printf("events = %d\n", r.events);
    printf("knee_max_flexion_deg = %.2f deg\n", r.knee_max);
    printf("ankle_min_deg = %.2f deg\n", r.ankle_min);
    printf("ankle_max_deg = %.2f deg\n", r.ankle_max);
    printf("stored_energy_peak_J = %.3f J\n", r.stored_peak);
    printf("pushoff_ankle_work_J = %.3f J\n", r.pushoff_work);
    printf("pushoff_released_storage_J = %.3f J\n", r.pushoff_from_storage);
    printf("pushoff_from_storage_pct = %.1f %%\n",
           r.pushoff_work > 0.0 ? 100.0 * r.pushoff_from_storage / r.pushoff_work : 0.0);
    printf("paper_pushoff_from_storage_pct = 76 %%\n");
    printf("paper_pushoff_from_storage_reproduced = %d (%.1f against 76 %%: %+.1f points; the "
           "element constants and geometry are our assumptions, the paper prints none)\n",
           fabs(100.0 * r.pushoff_from_storage / r.pushoff_work - 76.0) < 2.0,
           100.0 * r.pushoff_from_storage / r.pushoff_work,
           100.0 * r.pushoff_from_storage / r.pushoff_work - 76.0);
    printf("energy_balance_error_J = %.3e J\n", rc.balance_error);
    printf("energy_balance_error_with_damping_J = %.3e J\n", r.balance_error);
    printf("ros2_step_s = 0.001 s\n");
    compare("ros2", &q, &qc, &r, ros2_cpu_s, (double)m.stride_period);
    printf("ros2_fd_realtime_factor = %.0f (the Jacobian by differences)\n",
           ros2_fd_cpu_s > 0.0 ? (double)m.stride_period / ros2_fd_cpu_s : 0.0);
    printf("ros2_swing_step_s = 0.0002 s (from 60 %% of the stride; 0.001 s before)\n");
    compare("ros2_swing", &qa, &qac, &r, ros2_air_cpu_s, (double)m.stride_period);
    printf("ros2_err_step_s = %.6f s (the mean; at most 0.001 s)\n", (double)m.stride_period / (double)qe.steps);
    printf("ros2_err_steps = %ld (%ld rejected; atol %g, rtol %g; wm_integrate_controlled)\n", qe.steps, qe.rejected,
           ERR_ATOL, ERR_RTOL);
    printf("ros2_err_jacobians = %ld\n", qe.jacobians);
    compare("ros2_err", &qe, &qec, &r, ros2_err_cpu_s, (double)m.stride_period);
    if (strides > 0) {
        /* the walk of many strides: the regulated sound leg; every stride to out_walk.csv */
        clock_t c0;
        if ((walk_csv = sibling_out(csv_path, "_walk")) != NULL)
            fprintf(walk_csv, "t_s,stride,pct_stride,phase,thigh_deg,knee_deg,ankle_deg,hip_z_m,heel_N,toe_N,tau_knee_Nm,tau_ankle_Nm,"
                              "p_knee_W,p_ankle_W,E_C2_J,E_C3_J,E_CL_J,slider_m\n");
        c0 = clock();
        walking = 1;
        wr = run(&walk, &in, strides, NULL, &w, 0, WM_R(2e-5), WM_R(0.0));
        walking = 0;
        walk_cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
        cli_close_out(walk_csv, "the _walk.csv beside the output");
        walk_csv = NULL;
        report_walk(&wr, strides, (double)walk.stride_period, &w, walk_cpu_s);
    }
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
