/* Tests of the whole bodies' error paths (bodies.h): every status that the platform's, the
   WalkMECH leg's and the walker's evaluations and runs can return (the biped's are in
   test_biped.c), reached from
   outside where an input can reach it (a model the evaluation does not check, a state whose
   rates overflow in a step, a callback that answers NaN, a reference that is NaN) and the
   books that only unusual runs write (a fall, a flight, a trunk that tips, an observer, the
   CMG's detector on the ground, a fall controller that ends). Each expected status is the
   one the function's comment promises; each number is the model's own by hand. */
#include "../examples/walker_params.h"
#include "check.h"

#include <string.h>

#ifdef WM_FLOAT
#define BIG_RATE WM_R(1e15)    /* its square (1e30) is finite, a step's acceleration is not */
#define OVERFLOW_SPEED WM_R(3e38)
#define TINY WM_R(1e-38)
#else
#define BIG_RATE WM_R(1e120)
#define OVERFLOW_SPEED WM_R(1.7e308)
#define TINY WM_R(1e-306)
#endif

static wm_walker_work work;
static wm_walker_result res;

/* ---- the platform ---- */
static void nan_load(void *ctx, wm_real t, wm_real *force, wm_real *lever)
{
    (void)t;
    *force = *WM_CAST(const int *, ctx) ? WM_R(NAN) : WM_R(100.0);
    *lever = *WM_CAST(const int *, ctx) ? WM_R(0.0) : WM_R(NAN);
}

static void test_platform(void)
{
    wm_platform_t m = wm_platform_default();
    wm_platform_sim s;
    wm_knee_t knee = wm_knee_default(WM_KNEE_SPRING);
    wm_real y[WM_PLATFORM_STATES];
    int which;
    SECTION("platform: the statuses of its evaluation and servo design");
    s.model = &m;
    s.knee = &knee;
    s.knee_state = wm_knee_state_init();
    m.condition = WM_PLATFORM_MIXED;
    CHECK_EQ_INT(wm_platform_init(&s, WM_R(0.0), y), WM_OK);
    CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_OK);
    /* a load that answers NaN (its force, then its lever): WM_ERANGE */
    m.load = nan_load;
    for (which = 0; which < 2; ++which) {
        m.load_ctx = &which;
        CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_ERANGE);
    }
    m.load = NULL;
    /* a reference that is NaN where the mechanism follows it (DISPLACEMENT): its kinematics
       refuse it (the evaluation does not check the model: wm_platform_check does) */
    m.condition = WM_PLATFORM_DISPLACEMENT;
    m.thigh_ref.a0 = WM_R(NAN);
    CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_ENONFINITE);
    m.thigh_ref.a0 = WM_R(0.0);
    /* a leg without mass or inertia: the feed-forward's mass matrix (the shank alone free) is
       singular */
    m.leg.seg[1].mass = m.leg.seg[1].inertia = WM_R(0.0);
    CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_ESINGULAR);
    m = wm_platform_default();
    /* FORCE: a massless thigh of no length on a massless carriage leaves the feed-forward's
       solve (the shank free) regular and the mechanism's (hip, thigh, shank free) singular */
    m.condition = WM_PLATFORM_FORCE;
    CHECK_EQ_INT(wm_platform_init(&s, WM_R(0.0), y), WM_OK);
    m.leg.seg[0].mass = m.leg.seg[0].inertia = WM_R(0.0);
    m.leg.seg[0].distal = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    m.leg.seg[0].com = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    m.thigh_motor.rotor_inertia = WM_R(0.0);
    CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_ESINGULAR);
    m = wm_platform_default();
    /* rates that overflow the outputs: WM_ERANGE, not a NaN */
    m.condition = WM_PLATFORM_MIXED;
    CHECK_EQ_INT(wm_platform_init(&s, WM_R(0.0), y), WM_OK);
    y[WM_PLATFORM_SHANK_RATE] = BIG_RATE * BIG_RATE;
    CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_ERANGE);
    /* the servo design: a leg of three valid segments (WM_EDOMAIN: the platform's is two),
       a ball screw its check refuses */
    m = wm_platform_default();
    m.leg.seg[2] = m.leg.seg[1];
    m.leg.n = 3;
    CHECK_EQ_INT(wm_leg_check(&m.leg), WM_OK);
    CHECK_EQ_INT(wm_platform_design_servos(&m, WM_R(1500.0), WM_R(150.0), WM_R(15.0), WM_R(5.0), WM_R(5.0)),
                 WM_EDOMAIN);
    m = wm_platform_default();
    m.screw.lead = WM_R(NAN);
    CHECK(wm_platform_design_servos(&m, WM_R(1500.0), WM_R(150.0), WM_R(15.0), WM_R(5.0), WM_R(5.0)) ==
          wm_ballscrew_check(&m.screw));
    CHECK(wm_ballscrew_check(&m.screw) != WM_OK);
}

/* ---- the WalkMECH leg's Jacobian ---- */
static void wl_input(void *ctx, wm_real t, wm_real *thigh, wm_real *rate, wm_vec2 *f)
{
    (void)ctx;
    *thigh = WM_R(0.3) * wm_sin(WM_R(5.0) * t);
    *rate = WM_R(1.5) * wm_cos(WM_R(5.0) * t);
    *f = wm_vec2_make(WM_R(20.0), WM_R(400.0) + WM_R(100.0) * wm_sin(WM_R(5.0) * t));
}

static void test_walkmech_jacobian(void)
{
    static wm_real J[WM_WL_N * WM_WL_N], dfdt[WM_WL_N];
    wm_walkmech_leg_t m = wm_walkmech_leg_default();
    const wm_knee_t knee = wm_knee_default(WM_KNEE_SPRING);
    wm_walkmech_sim sim;
    wm_real y[WM_WL_N];
    int i;
    SECTION("WalkMECH leg: the statuses of its Jacobian, its modes and a sim knee");
    memset(&sim, 0, sizeof sim);
    sim.model = &m;
    sim.input = wl_input;
    sim.knee = &knee;
    sim.knee_state = wm_knee_state_init();
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    y[WM_WL_THIGH] = WM_R(0.25);
    y[WM_WL_SHANK] = WM_R(0.15);
    y[WM_WL_FOOT] = WM_R(0.2);
    y[WM_WL_Z] = WM_R(0.9);
    y[WM_WL_SLIDER] = m.dev.slider_front_outer + WM_R(0.002);
    y[WM_WL_W_THIGH] = WM_R(0.5);
    /* CL disengaged, a sim knee, the inputs' time derivative: every entry finite */
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, J, dfdt, &sim), WM_OK);
    {
        int finite = 1;
        for (i = 0; i < WM_WL_N * WM_WL_N; ++i) finite &= J[i] == J[i];
        CHECK(finite);
    }
    /* d(hip PD)/dt of the reference 0.3 sin 5t at t = 0.2 enters the thigh's acceleration */
    CHECK(dfdt[WM_WL_W_THIGH] != WM_R(0.0));
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, NULL, NULL, &sim), WM_EINVAL);
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, J, NULL, NULL), WM_EINVAL);
    sim.input = NULL;
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, J, NULL, &sim), WM_EINVAL);
    sim.input = wl_input;
    sim.model = NULL;
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, J, NULL, &sim), WM_EINVAL);
    sim.model = &m;
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(NAN), y, J, NULL, &sim), WM_ENONFINITE);
    m.leg.n = 2;
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, J, NULL, &sim), WM_EDOMAIN);
    m = wm_walkmech_leg_default();
    /* a foot without mass or inertia: the mass matrix is singular */
    m.leg.seg[2].mass = m.leg.seg[2].inertia = WM_R(0.0);
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, J, NULL, &sim), WM_ESINGULAR);
    m = wm_walkmech_leg_default();
    /* rates whose partials overflow */
    y[WM_WL_W_SHANK] = BIG_RATE * BIG_RATE;
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.2), y, NULL, NULL), WM_ERANGE);
    y[WM_WL_W_SHANK] = WM_R(0.0);
    /* a rail without friction (the evaluation does not check the model): the slider's row
       of partials / damping overflows */
    m.rail_damping = TINY;
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, J, NULL, &sim), WM_ERANGE);
}

/* ---- the walker ---- */
static int observed;
static void count_samples(void *ctx, wm_real t, const wm_real *y, const wm_biped_out *o,
                          const wm_real (*stim)[WM_WALKER_MUSCLES])
{
    (void)ctx;
    (void)t;
    (void)y;
    (void)o;
    (void)stim;
    ++observed;
}

static wm_walker_t walker(void)
{
    wm_walker_t w;
    CHECK_EQ_INT(wm_walker_default(&w), WM_OK);
    return w;
}

static void test_walker_model(void)
{
    wm_walker_t w = walker(), v;
    wm_real y[WM_WALKER_STATES];
    wm_walker_3r60 sw;
    wm_force f, g;
    SECTION("walker: the model's statuses, options and the 3R60's end of stance flexion");
    /* a thigh that points up makes the leg's length negative: no pose hangs from the hips */
    v = w;
    v.body.thigh[1].distal.z = WM_R(0.6);
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);
    CHECK_EQ_INT(wm_walker_init(&v, y), WM_EDOMAIN);
    CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(0.1), &work, &res, NULL, NULL), WM_EDOMAIN);
    CHECK_EQ_INT(res.status, WM_EDOMAIN);
    /* a rolling start whose rate (speed / leg length) overflows */
    v = w;
    v.rolling_start = 1;
    v.pose.speed = OVERFLOW_SPEED;
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);
    v.body.thigh[1].distal.z = WM_R(-0.3); /* a leg of 0.8 m: the rate over the largest real */
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);
    CHECK_EQ_INT(wm_walker_init(&v, y), WM_ENONFINITE);
    /* the 3R60 kind needs the 3R60 */
    v = w;
    CHECK_EQ_INT(wm_walker_amputee(&v), WM_OK);
    v.knee = wm_knee_default(WM_KNEE_SPRING);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    /* the CMG: on a shank that is not a body; a detector that does not sample at the
       controller's rate */
    v = w;
    CHECK_EQ_INT(wm_walker_amputee(&v), WM_OK);
    v.body.shank[0].com.z = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_add_cmg(&v), WM_ENONFINITE);
    v.body.shank[0].com.z = WM_R(-0.2);
    v.body.shank[0].inertia = WM_R(INFINITY);
    CHECK_EQ_INT(wm_walker_add_cmg(&v), WM_ENONFINITE);
    v.body.shank[0].inertia = WM_R(0.1);
    v.body.shank[0].mass = WM_R(0.0);
    CHECK_EQ_INT(wm_walker_add_cmg(&v), WM_EDOMAIN);
    v.body.shank[0].mass = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_add_cmg(&v), WM_ENONFINITE);
    v = w;
    CHECK_EQ_INT(wm_walker_amputee(&v), WM_OK);
    CHECK_EQ_INT(wm_walker_add_cmg(&v), WM_OK);
    v.cmg.trip.fs = WM_R(2.0) / v.control_dt;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    /* a flag set by name: 1 for any value but 0 (about 0: |v| < 0.5), NaN included */
    v = w;
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "load_grf", WM_R(0.7)), 1);
    CHECK_EQ_INT(v.load_grf, 1);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "load_grf", WM_R(0.3)), 1);
    CHECK_EQ_INT(v.load_grf, 0);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "load_grf", WM_R(-0.7)), 1);
    CHECK_EQ_INT(v.load_grf, 1);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "load_grf", WM_R(NAN)), 1);
    CHECK_EQ_INT(v.load_grf, 1);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, NULL, WM_R(1.0)), 0);
    CHECK_EQ_INT(wm_walker_param_set_named(NULL, "load_grf", WM_R(1.0)), 0);
    /* a leg point asked of no leg: zeros in all three */
    {
        wm_vec2 pv, pa;
        const wm_vec2 p = wm_walker_leg_point(&w, NULL, NULL, 0, 0, wm_vec2_make(0, 0), &pv, &pa);
        CHECK(p.x == WM_R(0.0) && pv.z == WM_R(0.0) && pa.x == WM_R(0.0));
        CHECK(wm_walker_leg_point(&w, NULL, NULL, 0, 0, wm_vec2_make(1, 1), NULL, NULL).z == WM_R(0.0));
    }
    /* an obstacle of no height acts on no point, even one inside its footprint */
    {
        wm_vec2 F = wm_vec2_make(WM_R(7.0), WM_R(7.0));
        v = w;
        v.obstacle.x = WM_R(1.0);
        v.obstacle.width = WM_R(0.1);
        v.obstacle.height = WM_R(0.0);
        CHECK(!wm_walker_obstacle_force_(&v, wm_vec2_make(WM_R(1.05), WM_R(-0.01)), wm_vec2_make(0, 0), &F));
        CHECK(F.x == WM_R(7.0)); /* untouched */
    }
    /* a reflex delay its line cannot hold at control_dt (62 samples of 0.1 ms: 6.2 ms) is the
       check's refusal, not the run's */
    v = w;
    v.control_dt = WM_R(1e-4);
    v.stand.delay = WM_R(0.005);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN); /* Geyer's 20 ms long delay */
    v.reflex[0].delay_long = v.reflex[1].delay_long = WM_R(0.006);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN); /* the 10 ms mid delay */
    v.reflex[0].delay_mid = v.reflex[1].delay_mid = WM_R(0.006);
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);      /* the 5 ms short delay fits */
    v.reflex[1].delay_short = WM_R(0.0065);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    /* the 3R60 loaded past the stance flexion's end: its stop adds -5000 (kappa - max)
       - 50 kappa' while it pushes back, nothing once the knee returns faster than that */
    v = w;
    CHECK_EQ_INT(wm_walker_amputee(&v), WM_OK);
    sw.r3r60 = &v.knee;
    sw.loaded = 1;
    f = wm_knee_stance_torque(&v.knee, WM_WALKER_EBS_MAX + WM_R(0.01), WM_R(0.1));
    g = wm_walker_3r60_torque_(&sw, WM_WALKER_EBS_MAX + WM_R(0.01), WM_R(0.1));
    CHECK_NEAR(g.f - f.f, -5000.0 * 0.01 - 50.0 * 0.1, TOL(1e-9, 1e-3));
    CHECK_NEAR(g.df_dx - f.df_dx, -5000.0, TOL(1e-9, 1e-3));
    CHECK_NEAR(g.df_dv - f.df_dv, -50.0, TOL(1e-9, 1e-4));
    f = wm_knee_stance_torque(&v.knee, WM_WALKER_EBS_MAX + WM_R(0.01), WM_R(-2.0));
    g = wm_walker_3r60_torque_(&sw, WM_WALKER_EBS_MAX + WM_R(0.01), WM_R(-2.0));
    CHECK_NEAR(g.f, f.f, 0.0); /* -50 + 100 > 0: the stop does not pull */
}

static void test_walker_runs(void)
{
    wm_walker_t w = walker(), v;
    static wm_real y[WM_WALKER_STATES];
    int n, i;
    SECTION("walker: the runs' statuses and books (a fall, a flight, a tipped trunk, an observer, "
            "a run of zero length, a step that overflows, the CMG's detector on the ground)");
    CHECK_EQ_INT(wm_walker_init(&w, y), WM_OK);
    /* zero length: no sample, no time, speed 0 */
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(0.0), &work, &res, NULL, NULL), WM_OK);
    CHECK_NEAR(res.t_end, 0.0, 0.0);
    CHECK_NEAR(res.speed, 0.0, 0.0);
    /* the observer sees every control sample: 20 ms at 1 ms */
    observed = 0;
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(0.02), &work, &res, count_samples, NULL), WM_OK);
    CHECK_EQ_INT(observed, (int)(0.02 / (double)w.control_dt + 0.5));
    /* dropped from 5 cm below the fall height: it has fallen after the first sample */
    for (i = 0; i < WM_WALKER_STATES; ++i) work.y[i] = y[i];
    {
        static wm_real y1[WM_WALKER_STATES];
        for (i = 0; i < WM_WALKER_STATES; ++i) y1[i] = y[i];
        v = w;
        v.fall_height = y[1] + WM_R(0.05);
        CHECK_EQ_INT(wm_walker_run(&v, y1, WM_R(0.1), &work, &res, NULL, NULL), WM_OK);
        CHECK_EQ_INT(res.fell, 1);
        CHECK_NEAR(res.t_end, w.control_dt, 1e-9);
        v = w; /* above the fly height: a flight ends it too */
        v.fly_height = y[1] - WM_R(0.05);
        v.fall_height = v.fly_height - WM_R(0.5);
        CHECK_EQ_INT(wm_walker_run(&v, y1, WM_R(0.1), &work, &res, NULL, NULL), WM_OK);
        CHECK_EQ_INT(res.fell, 1);
        y1[2] = WM_R(1.2); /* the trunk tipped past 1 rad */
        CHECK_EQ_INT(wm_walker_run(&w, y1, WM_R(0.1), &work, &res, NULL, NULL), WM_OK);
        CHECK_EQ_INT(res.fell, 1);
        y1[2] = y[2];
        /* rates that the controller's evaluation can take and the first step cannot */
        y1[WM_BIPED_DOF + 4] = BIG_RATE;
        n = (int)wm_walker_run(&w, y1, WM_R(0.1), &work, &res, NULL, NULL);
        CHECK(n != WM_OK);
        CHECK_EQ_INT(res.status, n);
        CHECK_EQ_INT(res.fell, 0);
        /* ... and rates that its evaluation refuses */
        y1[WM_BIPED_DOF + 4] = BIG_RATE * BIG_RATE;
        n = (int)wm_walker_run(&w, y1, WM_R(0.1), &work, &res, NULL, NULL);
        CHECK_EQ_INT(n, WM_ERANGE);
        CHECK_NEAR(res.t_end, 0.0, 0.0);
    }
    /* the amputee with the CMG on the ground: the detector is disarmed while the intact foot
       is down (no detection from standing), armed in its swing */
    v = w;
    CHECK_EQ_INT(wm_walker_amputee(&v), WM_OK);
    CHECK_EQ_INT(wm_walker_add_cmg(&v), WM_OK);
    CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(0.1), &work, &res, NULL, NULL), WM_OK);
    CHECK((double)res.t_detect < 0.0);
    /* in flight a detector that fires at once: the fall controller acts for fall_time (20 ms),
       then the walk controller again; without the fall controller the walk controller only */
    v.cmg.trip.threshold = WM_R(1e-9);
    v.cmg.fall_time = WM_R(0.02);
    v.fly_height = WM_R(10.0);
    CHECK_EQ_INT(wm_walker_init(&v, y), WM_OK);
    y[1] += WM_R(3.0);
    y[WM_BIPED_DOF + 3] += WM_R(3.0);
    CHECK_EQ_INT(wm_walker_run(&v, y, WM_R(0.06), &work, &res, NULL, NULL), WM_OK);
    CHECK((double)res.t_detect >= 0.0 && (double)res.t_detect < 0.01);
    CHECK_EQ_INT(work.gimbal.mode, WM_CMG_WALK_SWING); /* the prosthetic foot in the air */
    CHECK((double)res.ap_walk_peak == 0.0); /* counted only before a detection */
    v.cmg.fall_control = 0;
    CHECK_EQ_INT(wm_walker_run(&v, y, WM_R(0.02), &work, &res, NULL, NULL), WM_OK);
    CHECK((double)res.t_detect >= 0.0);
    CHECK((double)res.dh_max == 0.0); /* no fall mode */
    /* the gimbal's step from a NaN state: refused, its state kept */
    work.gimbal.gamma = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_gimbal_step_(&work, work.y, v.h), WM_ENONFINITE);
    CHECK(work.gimbal.gamma != work.gimbal.gamma);
}

int main(void)
{
    test_platform();
    test_walkmech_jacobian();
    test_walker_model();
    test_walker_runs();
    (void)walker_params_read;
    return CHECK_DONE();
}
