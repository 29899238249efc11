/* bench.c - the calls that `make bench` measures: `bench NAME COUNT` runs NAME's loop COUNT
   times. The bench is chosen once (no per-iteration dispatch) and every input varies from call
   to call, so each branch and each exponential the law has runs. make bench runs it under
   valgrind's callgrind at two counts and reports the difference per call (instructions:
   repeatable, unlike timings), and times it for ns/call. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef WM_BENCH_GSL /* make bench's GSL peer (Debian's libgsl-dev), double only */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#endif

#include "../bodies.h"

static volatile double sink;
static double final_state[2]; /* the swing leg's last state: `bench NAME COUNT print` shows it */

/* a cheap varying input in [0, 1) (a Weyl sequence: no libm, no table) */
static wm_real vary(long i) { return WM_CAST(wm_real, (WM_CAST(unsigned long, i) * 2654435761UL) % 1000003UL) / WM_R(1000003.0); }

static double b_damper(long n)
{
    const wm_coulomb_viscous_t cv = wm_r3r60_swing_element(0).damp;
    wm_real acc = WM_R(0.0);
    long i;
    for (i = 0; i < n; ++i) acc += wm_damper_coulomb_viscous(&cv, WM_R(0.2) * vary(i) - WM_R(0.1)).f;
    return (double)acc;
}

static double b_contact(long n)
{
    const wm_hunt_crossley_t hc = {WM_R(2e6), WM_R(1.5), WM_R(1e6)};
    wm_real acc = WM_R(0.0);
    long i;
    for (i = 0; i < n; ++i) acc += wm_contact_hunt_crossley(&hc, WM_R(0.01) * vary(i) - WM_R(0.002), vary(i + 7) - WM_R(0.5)).f;
    return (double)acc;
}

static double b_atk(long n)
{
    const wm_atk_t at = wm_atk_default(WM_ATK_SPRING_11KN);
    wm_stiction_state st = {WM_SLIP, WM_R(0.0)};
    wm_real acc = WM_R(0.0);
    long i;
    for (i = 0; i < n; ++i) acc += wm_atk_torque(&at, &st, vary(i), WM_R(4.0) * vary(i + 3) - WM_R(2.0), WM_R(0.0)).tau;
    return (double)acc;
}

static double b_muscle(long n)
{
    const wm_muscle_shape_t sh = wm_muscle_shape_default();
    const wm_muscle_t *sol = wm_muscle_params(WM_MUSCLE_SOL);
    wm_real acc = WM_R(0.0);
    long i;
    for (i = 0; i < n; ++i) {
        /* fibre 0.7 .. 1.3 l_opt, tendon slack to 5 % strain, activation 0.01 .. 1: f_l's
           exponential, both f_v branches and the tendon run */
        wm_muscle_rate r;
        const wm_real l_ce = sol->l_opt * (WM_R(0.7) + WM_R(0.6) * vary(i));
        (void)wm_muscle_derivative(sol, &sh, l_ce + sol->l_slack * (WM_R(1.0) + WM_R(0.05) * vary(i + 1)), l_ce,
                                   WM_R(0.01) + vary(i + 2), &r);
        acc += r.l_ce_dot;
    }
    return (double)acc;
}

static double b_cmg(long n)
{
    const wm_cmg_t cmg = wm_cmg_default();
    const wm_cmg_gains_t g = wm_cmg_gains_default();
    wm_cmg_pi_state pis = {WM_R(0.0)};
    wm_real acc = WM_R(0.0);
    long i;
    for (i = 0; i < n; ++i)
        acc += wm_cmg_controller_step(&cmg, &g, &pis, (wm_cmg_mode)(i % 2), cmg.gamma0 + vary(i), vary(i + 1),
                                      wm_vec3_make(WM_R(0.0), vary(i + 2), WM_R(0.1)), NULL, WM_R(1e-3));
    return (double)acc;
}

static double b_trip(long n)
{
    const wm_trip_t trip = wm_trip_default();
    wm_trip_filters tf;
    wm_trip_state ts;
    long i, acc = 0;
    (void)wm_trip_init(&trip, &tf, &ts);
    for (i = 0; i < n; ++i) acc += wm_trip_step(&trip, &tf, &ts, WM_R(100.0) * vary(i), vary(i + 1));
    return (double)acc + (double)ts.magnitude;
}

static wm_leg_t leg3_(void)
{
    wm_leg_t leg;
    int i;
    memset(&leg, 0, sizeof leg);
    leg.n = 3;
    leg.gravity = WM_R(9.81);
    for (i = 0; i < 3; ++i) {
        leg.seg[i].mass = WM_R(2.0);
        leg.seg[i].inertia = WM_R(0.05);
        leg.seg[i].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
        leg.seg[i].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.4));
    }
    return leg;
}

static double b_leg3(long n)
{
    const wm_leg_t leg = leg3_();
    wm_hip_t hip;
    wm_real acc = WM_R(0.0);
    long i;
    hip.p = hip.v = hip.a = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    for (i = 0; i < n; ++i) {
        const wm_real u = vary(i);
        wm_real q[3] = {u, WM_R(0.5) * u, -u}, qd[3] = {u, u, u}, Q[3] = {u, u, u}, qdd[3] = {0};
        (void)wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd, NULL);
        acc += qdd[2];
    }
    return (double)acc;
}

static wm_status osc(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[1];
    dy[1] = -y[0];
    return WM_OK;
}

static double b_rk4(long n)
{
    wm_real y[2] = {WM_R(1.0), WM_R(0.0)}, work[WM_RK4_WORK_LEN(2)];
    const wm_rk4 s = wm_rk4_make(2, osc, NULL, work);
    long i;
    for (i = 0; i < n; ++i) (void)wm_rk4_step(&s, WM_R(0.0), WM_R(1e-3), y, y);
    return (double)y[0];
}

/* ---- the 2-segment swing leg (thigh prescribed by the hip's motion, shank free), one second
   of simulated time at dt = 5e-4 per call: the generic multibody against a hand-written
   right-hand side of the same equations ---- */
typedef struct {
    wm_leg_t leg;
    wm_mb_body_t body[2]; /* the same leg as a multibody, built once */
    wm_mb_t mb;
} swing_ctx;

static void hip_thigh_(wm_real t, wm_hip_t *hip, wm_real *th, wm_real *thd, wm_real *thdd)
{
    const wm_real w = WM_R(2.0) * WM_PI; /* 1 Hz: a stride */
    /* the hip surges and bobs twice a stride (the surge breaks the fore-aft mirror symmetry, so
       that a peer with the opposite angle sense would disagree) */
    const wm_real s2 = wm_sin(WM_R(2.0) * w * t), c2 = wm_cos(WM_R(2.0) * w * t);
    hip->p = wm_vec2_make(WM_R(1.2) * t + WM_R(0.01) * s2, WM_R(0.9) + WM_R(0.02) * s2);
    hip->v = wm_vec2_make(WM_R(1.2) + WM_R(0.02) * w * c2, WM_R(0.04) * w * c2);
    hip->a = wm_vec2_make(-WM_R(0.04) * w * w * s2, -WM_R(0.08) * w * w * s2);
    *th = WM_R(0.4) * wm_sin(w * t);
    *thd = WM_R(0.4) * w * wm_cos(w * t);
    *thdd = -WM_R(0.4) * w * w * wm_sin(w * t);
}

static wm_status swing_generic(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const swing_ctx *c = (const swing_ctx *)ctx;
    wm_hip_t hip;
    wm_real q[2], qd[2], qdd[2], Q[2] = {WM_R(0.0), WM_R(0.0)};
    const int presc[2] = {1, 0};
    wm_status st;
    hip_thigh_(t, &hip, &q[0], &qd[0], &qdd[0]);
    q[1] = y[0];
    qd[1] = y[1];
    qdd[1] = WM_R(0.0);
    st = wm_leg_forward_dynamics(&c->leg, &hip, q, qd, Q, presc, qdd, NULL);
    dy[0] = y[1];
    dy[1] = qdd[1];
    return st;
}

/* the generic multibody itself: kinematics once, forward dynamics with the thigh prescribed */
static wm_status swing_mb(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const swing_ctx *c = (const swing_ctx *)ctx;
    wm_hip_t hip;
    wm_mb_base_motion bm;
    wm_mb_frame kin[WM_MB_FRAMES(2)];
    wm_real q[2], qd[2], qdd[2], Q[2] = {WM_R(0.0), WM_R(0.0)}, work[WM_MB_FD_WORK_LEN(2)];
    const int presc[2] = {1, 0};
    wm_status st;
    hip_thigh_(t, &hip, &q[0], &qd[0], &qdd[0]);
    q[1] = y[0];
    qd[1] = y[1];
    qdd[1] = WM_R(0.0);
    bm.p = hip.p;
    bm.v = hip.v;
    bm.a = hip.a;
    bm.theta = bm.omega = bm.alpha = WM_R(0.0);
    st = wm_mb_kinematics(&c->mb, &bm, q, qd, kin);
    if (st == WM_OK) st = wm_mb_forward_dynamics(&c->mb, &bm, kin, Q, presc, qdd, NULL, work);
    dy[0] = y[1];
    dy[1] = qdd[1];
    return st;
}

static wm_status swing_hand(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    /* the shank's equation with the thigh prescribed, written out: with r2 the shank's COM
       offset, d1 the knee in the thigh frame, m2 (r2 . (a_knee + g)) terms in closed form */
    const swing_ctx *c = (const swing_ctx *)ctx;
    const wm_segment_t *s1 = &c->leg.seg[0], *s2 = &c->leg.seg[1];
    wm_hip_t hip;
    wm_real th, thd, thdd;
    wm_vec2 d1, r2, ak, pr;
    hip_thigh_(t, &hip, &th, &thd, &thdd);
    (void)s1;
    d1 = wm_vec2_rotate(c->leg.seg[0].distal, th);
    r2 = wm_vec2_rotate(s2->com, y[0]);
    /* knee acceleration: hip + thdd perp(d1) - thd^2 d1, plus gravity (+z) */
    ak = wm_vec2_add(hip.a, wm_vec2_sub(wm_vec2_scale(wm_vec2_perp(d1), thdd), wm_vec2_scale(d1, thd * thd)));
    ak.z += c->leg.gravity;
    pr = wm_vec2_perp(r2);
    dy[0] = y[1];
    dy[1] = -s2->mass * wm_vec2_dot(pr, ak) / (s2->inertia + s2->mass * wm_vec2_dot(r2, r2));
    return WM_OK;
}

static void swing_ctx_init_(swing_ctx *c)
{
    int i;
    memset(c, 0, sizeof *c);
    c->leg = leg3_();
    c->leg.n = 2;
    for (i = 0; i < 2; ++i) {
        c->body[i].parent = i - 1;
        c->body[i].joint = i ? c->leg.seg[0].distal : wm_vec2_make(WM_R(0.0), WM_R(0.0));
        c->body[i].mass = c->leg.seg[i].mass;
        c->body[i].inertia = c->leg.seg[i].inertia;
        c->body[i].com = c->leg.seg[i].com;
    }
    c->mb.n = 2;
    c->mb.body = c->body;
    c->mb.base = WM_MB_PRESCRIBED;
    c->mb.gravity = c->leg.gravity;
}

static double b_swing(long n, wm_rhs_fn f)
{
    swing_ctx c;
    wm_real y[2], work[WM_RK4_WORK_LEN(2)], t_end;
    wm_rk4 s;
    long k;
    double acc = 0.0;
    swing_ctx_init_(&c);
    s = wm_rk4_make(2, f, &c, work);
    for (k = 0; k < n; ++k) {
        y[0] = WM_R(0.1);
        y[1] = WM_R(0.0);
        (void)wm_rk4_integrate(&s, WM_R(0.0), WM_R(1.0), WM_R(5e-4), y, NULL, NULL, WM_R(0.0), &t_end);
        acc += (double)y[0];
    }
    final_state[0] = (double)y[0];
    final_state[1] = (double)y[1];
    return acc;
}
static double b_swing_generic(long n) { return b_swing(n, swing_generic); }
static double b_swing_hand(long n) { return b_swing(n, swing_hand); }
static double b_swing_mb(long n) { return b_swing(n, swing_mb); }

#ifdef WM_BENCH_GSL
/* GSL's gsl_odeiv2_step_rk4 on the same hand-written right-hand side. GSL's RK4 estimates its
   error by step doubling: one step of h and two of h/2 (11 evaluations a step, counted here),
   and returns the two half steps' result. */
static long gsl_rhs_calls;
static int gsl_swing_rhs(double t, const double *y, double *dy, void *ctx)
{
    ++gsl_rhs_calls;
    return swing_hand(t, y, dy, ctx) == WM_OK ? GSL_SUCCESS : GSL_EBADFUNC;
}

static double b_swing_gsl(long n)
{
    swing_ctx c;
    double y[2], yerr[2], t;
    gsl_odeiv2_system sys;
    gsl_odeiv2_step *st = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk4, 2);
    long k, i;
    double acc = 0.0;
    swing_ctx_init_(&c);
    sys.function = gsl_swing_rhs;
    sys.jacobian = NULL;
    sys.dimension = 2;
    sys.params = &c;
    for (k = 0; k < n; ++k) {
        y[0] = 0.1;
        y[1] = 0.0;
        for (i = 0; i < 2000; ++i) { /* t from the step index, as the library's clock */
            t = 5e-4 * (double)i;
            if (gsl_odeiv2_step_apply(st, t, 5e-4, y, yerr, NULL, NULL, &sys) != GSL_SUCCESS) break;
        }
        acc += y[0];
    }
    gsl_odeiv2_step_free(st);
    final_state[0] = y[0];
    final_state[1] = y[1];
    return acc;
}
#endif

/* one RK4 step of the WalkMECH leg (right-hand side of the stride example's kind) */
static void wl_input(void *ctx, wm_real t, wm_real *thigh, wm_real *rate, wm_vec2 *f)
{
    (void)ctx;
    *thigh = WM_R(0.3) * wm_sin(WM_R(5.7) * t);
    *rate = WM_R(1.71) * wm_cos(WM_R(5.7) * t);
    *f = wm_vec2_make(WM_R(0.0), WM_R(600.0));
}

/* n steps of h of the WalkMECH leg from a standing start, with RK4 (ros2 = 0) or ROS2 (1: its
   Jacobian by differences; 2: the assembled one; 3: the assembled one and the mechanical
   reduction, wm_ros2_make_mechanical, as the stride example's) */
static double walkmech_steps_(long n, int ros2, wm_real h)
{
    static wm_walkmech_leg_t m;
    static wm_real work[WM_ROS2_MECH_WORK_LEN(WM_WL_N)]; /* fits every method */
    wm_walkmech_sim sim;
    wm_real y[WM_WL_N];
    wm_rk4 s;
    long k;
    int i;
    m = wm_walkmech_leg_default();
    memset(&sim, 0, sizeof sim);
    sim.model = &m;
    sim.input = wl_input;
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    y[WM_WL_Z] = WM_R(0.93);
    y[WM_WL_SLIDER] = m.dev.slider_back_inner;
    s = ros2 == 3 ? wm_ros2_make_mechanical(WM_WL_N, WM_WL_NQ, WM_WL_VX, wm_walkmech_leg_rhs,
                                            wm_walkmech_leg_jacobian, &sim, work)
        : ros2 ? wm_ros2_make(WM_WL_N, wm_walkmech_leg_rhs, ros2 == 2 ? wm_walkmech_leg_jacobian : NULL, &sim, work)
               : wm_rk4_make(WM_WL_N, wm_walkmech_leg_rhs, &sim, work);
    for (k = 0; k < n; ++k)
        if (wm_rk4_step(&s, h * (wm_real)k, h, y, y) != WM_OK) break;
    return (double)y[WM_WL_THIGH];
}
static double b_walkmech_step(long n) { return walkmech_steps_(n, 0, WM_R(2e-5)); }
static double b_walkmech_ros2_step(long n) { return walkmech_steps_(n, 1, WM_R(1e-3)); }
static double b_walkmech_ros2_jac_step(long n) { return walkmech_steps_(n, 2, WM_R(1e-3)); }
static double b_walkmech_ros2_mech_step(long n) { return walkmech_steps_(n, 3, WM_R(1e-3)); }

/* n RK4 steps of 0.1 ms of the seven-segment biped standing on its PD generators (both feet
   on the ground, five contact points each), the discrete state updated every 10 steps */
static double b_biped_step(long n)
{
    static wm_biped_tracking tr;
    static wm_biped_work w;
    static wm_real work[WM_RK4_WORK_LEN(WM_BIPED_STATES)];
    const wm_biped_t m = wm_biped_default();
    wm_biped_sim sim;
    wm_real y[WM_BIPED_STATES];
    wm_rk4 s;
    long k;
    int g;
    (void)wm_biped_tracking_default(&tr);
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        tr.pd[g].kp = WM_R(3000.0);
        tr.pd[g].kd = WM_R(100.0);
    }
    sim.model = &m;
    sim.tracking = &tr;
    sim.tau = NULL;
    sim.knee = NULL;
    sim.hip_path = NULL;
    sim.knee_state = wm_knee_state_init();
    sim.contact = wm_biped_contact_init();
    sim.work = &w;
    (void)wm_biped_stand(&m, WM_R(0.0), y);
    s = wm_rk4_make(WM_BIPED_STATES, wm_biped_rhs, &sim, work);
    for (k = 0; k < n; ++k) {
        if (wm_rk4_step(&s, WM_R(1e-4) * (wm_real)k, WM_R(1e-4), y, y) != WM_OK) break;
        if (k % 10 == 9) wm_biped_update(&sim, WM_R(1e-4) * (wm_real)(k + 1), y);
    }
    return (double)y[0];
}

/* n RK4 steps of 50 us of the actuated test platform (FORCE: servos, motors, gearhead, screw) */
static double b_platform_step(long n)
{
    static wm_platform_t m;
    static wm_real work[WM_RK4_WORK_LEN(WM_PLATFORM_STATES)];
    const wm_knee_t knee = wm_knee_default(WM_KNEE_SPRING);
    wm_platform_sim sim;
    wm_real y[WM_PLATFORM_STATES];
    wm_rk4 s;
    long k;
    m = wm_platform_default();
    m.thigh_ref.n = 1;
    m.thigh_ref.b[0] = WM_R(0.3);
    sim.model = &m;
    sim.knee = &knee;
    sim.knee_state = wm_knee_state_init();
    (void)wm_platform_init(&sim, WM_R(0.0), y);
    s = wm_rk4_make(WM_PLATFORM_STATES, wm_platform_rhs, &sim, work);
    for (k = 0; k < n; ++k)
        if (wm_rk4_step(&s, WM_R(5e-5) * (wm_real)k, WM_R(5e-5), y, y) != WM_OK) break;
    return (double)y[WM_PLATFORM_THIGH];
}

/* n samples of Geyer & Herr 2010's reflex controller for one leg (13 delay lines, stance and
   swing alternating every 0.5 s) */
static double b_reflex_step(long n)
{
    static wm_reflex_state s;
    const wm_reflex_t r = wm_reflex_default();
    wm_reflex_in in;
    wm_real stim[WM_REFLEX_MUSCLES], sum = WM_R(0.0);
    long k;
    int m;
    memset(&in, 0, sizeof in);
    for (m = 0; m < WM_REFLEX_MUSCLES; ++m) {
        in.force[m] = WM_R(0.3);
        in.length[m] = WM_R(0.9);
    }
    in.load = WM_R(0.8);
    (void)wm_reflex_init(&r, WM_R(0.001), &in, &s);
    for (k = 0; k < n; ++k) {
        in.contact = (k / 500) % 2 == 0;
        in.trunk = WM_R(0.1) + WM_R(1e-4) * (wm_real)(k % 100);
        (void)wm_reflex_step(&r, &s, &in, stim);
        sum += stim[WM_REFLEX_HFL];
    }
    return (double)sum;
}

/* n RK4 steps of 20 us of the reflex walker (bodies.h wm_walker_default: Geyer's model, the
   biped, 14 muscles, his contact and stops) from his initial pose, its reflex controller every
   50 steps (1 kHz): wm_walker_run for n / 50 control periods */
static double b_walker_step(long n)
{
    static wm_walker_work w;
    static wm_walker_result r;
    static wm_walker_t m;
    (void)wm_walker_default(&m);
    (void)wm_walker_run(&m, NULL, m.h * (wm_real)n, &w, &r, NULL, NULL);
    return (double)r.y[0];
}

/* n ROS2 steps of 0.2 ms of the same walker (wm_walker_t.ros2 = 1, its Jacobian by differences
   kept for 16 steps and formed again at each contact change), the controller every 5 steps */
static double b_walker_ros2_step(long n)
{
    static wm_walker_work w;
    static wm_walker_result r;
    static wm_walker_t m;
    (void)wm_walker_default(&m);
    m.ros2 = 1;
    m.h = WM_R(2e-4);
    (void)wm_walker_run(&m, NULL, m.h * (wm_real)n, &w, &r, NULL, NULL);
    return (double)r.y[0];
}

typedef struct {
    const char *name;
    double (*fn)(long);
} bench_t;

static const bench_t benches[] = {
    {"damper_3r60", b_damper},   {"hunt_crossley", b_contact},        {"atk_knee", b_atk},
    {"muscle_derivative", b_muscle}, {"cmg_controller", b_cmg},       {"trip_step", b_trip},
    {"leg3_forward", b_leg3},    {"rk4_step_osc", b_rk4},             {"swing_leg2_generic_1s", b_swing_generic},
    {"swing_leg2_multibody_1s", b_swing_mb},
#ifdef WM_BENCH_GSL
    {"swing_leg2_gsl_rk4_1s", b_swing_gsl},
#endif
    {"swing_leg2_handwritten_1s", b_swing_hand}, {"walkmech_rk4_step", b_walkmech_step},
    {"walkmech_ros2_step", b_walkmech_ros2_step}, {"walkmech_ros2_jac_step", b_walkmech_ros2_jac_step},
    {"walkmech_ros2_mech_step", b_walkmech_ros2_mech_step},
    {"biped_rk4_step", b_biped_step},
    {"platform_rk4_step", b_platform_step}, {"reflex_step", b_reflex_step},
    {"walker_rk4_step", b_walker_step}, {"walker_ros2_step", b_walker_ros2_step}};

int main(int argc, char **argv)
{
    const char *name = argc > 1 ? argv[1] : "";
    long n = argc > 2 ? atol(argv[2]) : 1000;
    size_t i;
    for (i = 0; i < sizeof benches / sizeof benches[0]; ++i)
        if (!strcmp(name, benches[i].name)) { /* chosen once, then the loop alone */
            sink = benches[i].fn(n);
            if (argc > 3 && !strcmp(argv[3], "print")) printf("%.17g %.17g\n", final_state[0], final_state[1]);
#ifdef WM_BENCH_GSL
            if (argc > 3 && !strcmp(argv[3], "print") && gsl_rhs_calls)
                printf("gsl_rhs_calls_per_step = %.2f\n", (double)gsl_rhs_calls / (2000.0 * (double)n));
#endif
            return 0;
        }
    if (!strcmp(name, "list")) {
        for (i = 0; i < sizeof benches / sizeof benches[0]; ++i) printf("%s\n", benches[i].name);
        return 0;
    }
    fprintf(stderr, "unknown bench %s\n", name);
    return 2;
}
