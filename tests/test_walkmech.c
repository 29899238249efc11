/* Tests of walkmech.h: the RK4 stepper and event location against closed forms, and every
   force law at hand-computed points, with its derivatives against central differences. */
#include <string.h>

#include "../walkmech.h"
#include "check.h"

/* ---- models for the stepper ---- */

/* Harmonic oscillator x'' = -(k/m) x as y = (x, v). ctx: omega^2. */
static wm_status rhs_oscillator(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    wm_real w2 = *(const wm_real *)ctx;
    (void)t;
    dy[0] = y[1];
    dy[1] = -w2 * y[0];
    return WM_OK;
}

/* Ball in free fall, y = (z, vz). */
static wm_status rhs_fall(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[1];
    dy[1] = WM_R(-9.81);
    return WM_OK;
}

static wm_status rhs_constant(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    dy[0] = WM_R(1.0);
    return WM_OK;
}

static wm_status rhs_fails(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)y;
    (void)ctx;
    dy[0] = WM_R(0.0);
    return t > WM_R(0.5) ? WM_ESINGULAR : WM_OK;
}

static wm_real guard_first(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)ctx;
    return y[0];
}

static wm_real guard_time_one(wm_real t, const wm_real *y, void *ctx)
{
    (void)y;
    (void)ctx;
    return t - WM_R(1.0);
}

static wm_real guard_positive(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    return WM_R(1.0);
}

typedef struct observer_log {
    int calls, stop_after;
    wm_real times[16];
} observer_log;
static observer_log g_log;

static int observe_log(wm_real t, const wm_real *y, void *ctx)
{
    (void)y;
    (void)ctx;
    if (g_log.calls < 16) g_log.times[g_log.calls] = t;
    ++g_log.calls;
    return g_log.stop_after > 0 && g_log.calls >= g_log.stop_after;
}

/* Error norm of the oscillator (omega = 1, x(0) = 1, v(0) = 0) at t_end with step h. */
static double oscillator_error(wm_real h, wm_real t_end)
{
    wm_real w2 = WM_R(1.0), y[2] = {WM_R(1.0), WM_R(0.0)}, work[WM_RK4_WORK_LEN(2)];
    wm_rk4 s = wm_rk4_make(2, rhs_oscillator, NULL, work);
    double ex, ev;
    s.ctx = &w2;
    if (wm_rk4_integrate(&s, WM_R(0.0), t_end, h, y, NULL, NULL, WM_R(0.0), NULL) != WM_OK)
        return 1e30;
    ex = (double)y[0] - cos((double)t_end); /* closed form x = cos t, v = -sin t */
    ev = (double)y[1] + sin((double)t_end);
    return sqrt(ex * ex + ev * ev);
}

static void test_rk4(void)
{
    wm_real w2, y[2], work[WM_RK4_WORK_LEN(2)], tend;
    wm_rk4 s = wm_rk4_make(2, rhs_oscillator, NULL, work);
    double e1, e2, energy0, energy1;
    int i;
    s.ctx = &w2;

    SECTION("rk4 oscillator accuracy");
    /* relative error at t = 10 s with h = 1e-3 (|state| = 1) */
    CHECK(oscillator_error(WM_R(1e-3), WM_R(10.0)) < TOL(1e-9, 2e-4));
    /* fourth order: halving h divides the global error by 2^4 = 16 (h large enough that
       truncation, not rounding, dominates) */
    e1 = oscillator_error(TOL(WM_R(0.1), WM_R(0.4)), WM_R(10.0));
    e2 = oscillator_error(TOL(WM_R(0.05), WM_R(0.2)), WM_R(10.0));
    CHECK(e1 / e2 >= 15.0 && e1 / e2 <= 17.0);

    SECTION("rk4 energy");
    /* m = 2 kg, k = 50 N/m: omega = 5 rad/s. RK4's amplitude factor per step on the
       oscillator is 1 - (omega h)^6 / 144, so energy drifts by (omega h)^6 / 72 = 2.2e-16 a
       step with h = 1e-3: 2.2e-12 over 1e4 steps, far below the 1e-8 asked. */
    w2 = WM_R(25.0);
    y[0] = WM_R(0.1);
    y[1] = WM_R(0.0);
    energy0 = 0.5 * 50.0 * 0.01;
    {
        int all_ok = 1;
        for (i = 0; i < 10000; ++i) all_ok &= wm_rk4_step(&s, WM_R(0.0), WM_R(1e-3), y, y) == WM_OK;
        CHECK(all_ok);
    }
    energy1 = 0.5 * 2.0 * (double)y[1] * (double)y[1] + 0.5 * 50.0 * (double)y[0] * (double)y[0];
    CHECK_REL(energy1, energy0, TOL(1e-8, 1e-4));

    SECTION("rk4 event: zero of cos t");
    w2 = WM_R(1.0);
    y[0] = WM_R(1.0);
    y[1] = WM_R(0.0);
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(3.0), WM_R(1e-3), y, NULL, guard_first,
                                  TOL(WM_R(1e-13), WM_R(1e-6)), &tend),
                 WM_EVENT);
    CHECK_NEAR(tend, 1.5707963267948966, TOL(1e-10, 2e-6));
    CHECK_NEAR(y[1], -1.0, TOL(1e-10, 1e-5));
    /* the same from wm_rk4_locate on the step that holds the root */
    {
        wm_real y0[2], yev[2], tev;
        y0[0] = wm_cos(WM_R(1.5));
        y0[1] = -wm_sin(WM_R(1.5));
        CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(1.5), WM_R(0.1), y0, guard_first,
                                   TOL(WM_R(1e-13), WM_R(1e-6)), &tev, yev),
                     WM_OK);
        /* with h = 0.1 the RK4 state is off by about h^5/120 = 1e-7 (dense output of one
           step), which moves the root by as much */
        CHECK_NEAR(tev, 1.5707963267948966, TOL(2e-7, 2e-6));
        CHECK(yev[0] <= WM_R(0.0)); /* the far side of the crossing */
        CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.1), y0, guard_positive, WM_R(1e-9),
                                   &tev, yev),
                     WM_ENOBRACKET);
    }

    SECTION("rk4 events: several guards");
    {
        /* guards cos t (zero at pi/2) and t - 1: the second fires first, at t = 1; then the
           first, at pi/2; which tells them apart */
        const wm_guard_fn both[2] = {guard_first, guard_time_one};
        int which = -7;
        w2 = WM_R(1.0);
        y[0] = WM_R(1.0);
        y[1] = WM_R(0.0);
        CHECK_EQ_INT(wm_rk4_integrate_guards(&s, WM_R(0.0), WM_R(3.0), WM_R(1e-2), y, NULL, both, 2,
                                             TOL(WM_R(1e-12), WM_R(1e-6)), &tend, &which),
                     WM_EVENT);
        CHECK_EQ_INT(which, 1);
        CHECK_NEAR(tend, 1.0, TOL(1e-12, 2e-6));
        CHECK_NEAR(y[0], cos(1.0), TOL(1e-9, 1e-5));
        CHECK_EQ_INT(wm_rk4_integrate_guards(&s, tend, WM_R(3.0), WM_R(1e-2), y, NULL, both, 2,
                                             TOL(WM_R(1e-12), WM_R(1e-6)), &tend, &which),
                     WM_EVENT);
        CHECK_EQ_INT(which, 0);
        CHECK_NEAR(tend, 1.5707963267948966, TOL(1e-9, 2e-6));
        CHECK_EQ_INT(wm_rk4_integrate_guards(&s, tend, WM_R(3.0), WM_R(1e-2), y, NULL, both,
                                             WM_RK4_MAX_GUARDS + 1, WM_R(1e-9), &tend, &which),
                     WM_EINVAL); /* more than WM_RK4_MAX_GUARDS */
    }

    SECTION("rk4 event: bouncing ball");
    {
        /* dropped from 1 m: t1 = sqrt(2 z0 / g) = 0.45152364098573; the bounce with
           restitution e = 0.8 leaves at e sqrt(2 g z0) and lands again after 2 e sqrt(2 z0/g) */
        wm_real b[2] = {WM_R(1.0), WM_R(0.0)}, t_hit;
        wm_rk4 fall = wm_rk4_make(2, rhs_fall, NULL, work);
        const double t1 = sqrt(2.0 / 9.81), v1 = sqrt(2.0 * 9.81);
        CHECK_EQ_INT(wm_rk4_integrate(&fall, WM_R(0.0), WM_R(2.0), WM_R(0.01), b, NULL,
                                      guard_first, TOL(WM_R(1e-12), WM_R(1e-6)), &t_hit),
                     WM_EVENT);
        CHECK_NEAR(t_hit, t1, TOL(1e-9, 2e-6));
        CHECK_NEAR(b[1], -v1, TOL(1e-8, 1e-4));
        b[0] = WM_R(0.0); /* the guard is zero here: it must not fire again at the start */
        b[1] = WM_R(0.8) * -b[1];
        CHECK_EQ_INT(wm_rk4_integrate(&fall, t_hit, WM_R(3.0), WM_R(0.01), b, NULL,
                                      guard_first, TOL(WM_R(1e-12), WM_R(1e-6)), &t_hit),
                     WM_EVENT);
        CHECK_NEAR(t_hit, t1 + 2.0 * 0.8 * t1, TOL(1e-9, 4e-6));
    }

    SECTION("rk4 integrate: observer and last step");
    {
        wm_real c[1] = {WM_R(0.0)}, work1[WM_RK4_WORK_LEN(1)];
        wm_rk4 one = wm_rk4_make(1, rhs_constant, NULL, work1);
        g_log.calls = 0;
        g_log.stop_after = 0;
        /* h = 0.3 does not divide 1: steps end at 0.3, 0.6, 0.9 and exactly 1 */
        CHECK_EQ_INT(wm_rk4_integrate(&one, WM_R(0.0), WM_R(1.0), WM_R(0.3), c, observe_log,
                                      NULL, WM_R(0.0), &tend),
                     WM_OK);
        CHECK_EQ_INT(g_log.calls, 5);
        CHECK_NEAR(g_log.times[3], 0.9, TOL(1e-15, 1e-6));
        CHECK(g_log.times[4] == WM_R(1.0));
        CHECK(tend == WM_R(1.0));
        CHECK_NEAR(c[0], 1.0, TOL(1e-15, 1e-6)); /* y' = 1 is integrated exactly */
        /* the observer stops the run on its 3rd call: after the 2nd step */
        c[0] = WM_R(0.0);
        g_log.calls = 0;
        g_log.stop_after = 3;
        CHECK_EQ_INT(wm_rk4_integrate(&one, WM_R(0.0), WM_R(1.0), WM_R(0.25), c, observe_log,
                                      NULL, WM_R(0.0), &tend),
                     WM_STOPPED);
        CHECK_NEAR(tend, 0.5, 1e-6);
        CHECK_NEAR(c[0], 0.5, 1e-6);
        /* the rhs's error is passed on */
        one.rhs = rhs_fails;
        CHECK_EQ_INT(wm_rk4_integrate(&one, WM_R(0.0), WM_R(1.0), WM_R(0.25), c, NULL, NULL,
                                      WM_R(0.0), &tend),
                     WM_ESINGULAR);
    }

    SECTION("rk4 bad arguments");
    {
        wm_real z[2] = {WM_R(0.0), WM_R(0.0)}, out[2], nan_ = (wm_real)NAN;
        wm_rk4 bad = s;
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.0), z, out), WM_EDOMAIN);
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(-1e-3), z, out), WM_EDOMAIN);
        CHECK_EQ_INT(wm_rk4_step(NULL, WM_R(0.0), WM_R(1e-3), z, out), WM_EINVAL);
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(1e-3), NULL, out), WM_EINVAL);
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(1e-3), z, NULL), WM_EINVAL);
        bad.n = 0;
        CHECK_EQ_INT(wm_rk4_step(&bad, WM_R(0.0), WM_R(1e-3), z, out), WM_EINVAL);
        bad = s;
        bad.work = NULL;
        CHECK_EQ_INT(wm_rk4_step(&bad, WM_R(0.0), WM_R(1e-3), z, out), WM_EINVAL);
        z[1] = nan_;
        CHECK(!(nan_ == nan_));
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(1e-3), z, out), WM_ENONFINITE);
        CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(1.0), WM_R(1e-3), z, NULL, NULL,
                                      WM_R(0.0), NULL),
                     WM_ENONFINITE);
        z[1] = WM_R(0.0);
        CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(1.0), WM_R(0.0), WM_R(1e-3), z, NULL, NULL,
                                      WM_R(0.0), NULL),
                     WM_EDOMAIN);
        CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(1.0), WM_R(1e-3), z, NULL,
                                      guard_first, WM_R(0.0), NULL),
                     WM_EDOMAIN); /* a guard needs a tolerance > 0 */
        CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(1e6), WM_R(1e-6), z, NULL, NULL,
                                      WM_R(0.0), NULL),
                     WM_EDOMAIN); /* 1e12 steps: refused rather than run for hours */
        CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.1), z, guard_first, WM_R(0.0), &tend,
                                   out),
                     WM_EDOMAIN);
        CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.1), z, NULL, WM_R(1e-6), &tend, out),
                     WM_EINVAL);
    }
}

static void test_status(void)
{
    int i, j;
    const wm_status all[] = {WM_OK,      WM_STOPPED,   WM_EVENT,      WM_EINVAL,     WM_EDOMAIN,
                             WM_ENONFINITE, WM_ESINGULAR, WM_ENOBRACKET, WM_ENOCONVERGE};
    SECTION("status strings");
    for (i = 0; i < 9; ++i)
        for (j = i + 1; j < 9; ++j) CHECK(wm_status_str(all[i]) != wm_status_str(all[j]));
    CHECK(wm_status_str((wm_status)99)[0] == 'u');
    CHECK(WM_VERSION_MAJOR == 0 && WM_VERSION_MINOR == 1);
}

static void test_geometry(void)
{
    wm_vec2 v = wm_vec2_rotate(wm_vec2_make(WM_R(1.0), WM_R(0.0)), WM_PI / WM_R(2.0));
    wm_vec2 pv;
    SECTION("planar geometry");
    CHECK_NEAR(v.x, 0.0, TOL(1e-15, 1e-7));
    CHECK_NEAR(v.z, 1.0, TOL(1e-15, 1e-7)); /* +x turned a quarter counter-clockwise is +z */
    /* omega = 2 rad/s, r = (0, -0.5): omega x r = (-omega r.z, omega r.x) = (1, 0) */
    pv = wm_vec2_point_velocity(wm_vec2_make(WM_R(0.0), WM_R(0.0)), WM_R(2.0),
                                wm_vec2_make(WM_R(0.0), WM_R(-0.5)));
    CHECK_NEAR(pv.x, 1.0, 1e-7);
    CHECK_NEAR(pv.z, 0.0, 1e-7);
    CHECK_NEAR(wm_vec2_cross(wm_vec2_make(WM_R(1.0), WM_R(0.0)), wm_vec2_make(WM_R(0.0), WM_R(1.0))),
               1.0, 0.0);
    CHECK_NEAR(wm_vec2_norm(wm_vec2_make(WM_R(3.0), WM_R(4.0))), 5.0, TOL(1e-15, 1e-6));
}

static void test_springs(void)
{
    wm_spring_t sp = {WM_R(1000.0), WM_R(0.2), WM_R(5.0), WM_SPRING_BIDIRECTIONAL};
    wm_progressive_t pr;
    wm_force f;
    SECTION("linear springs");
    f = wm_spring_linear(&sp, WM_R(0.25)); /* 5 + 1000 * 0.05 = 55 N */
    CHECK_NEAR(f.f, 55.0, TOL(1e-12, 1e-4));
    CHECK_NEAR(f.df_dx, 1000.0, 0.0);
    CHECK_NEAR(wm_spring_linear(&sp, WM_R(0.19)).f, -5.0, TOL(1e-12, 1e-4)); /* 5 - 10 */
    sp.mode = WM_SPRING_TENSION_ONLY;
    CHECK_NEAR(wm_spring_linear(&sp, WM_R(0.19)).f, 0.0, 0.0);
    CHECK_NEAR(wm_spring_linear(&sp, WM_R(0.19)).df_dx, 0.0, 0.0);
    CHECK_NEAR(wm_spring_linear(&sp, WM_R(0.199)).f, 4.0, TOL(1e-12, 1e-4)); /* still taut */
    sp.mode = WM_SPRING_COMPRESSION_ONLY;
    CHECK_NEAR(wm_spring_linear(&sp, WM_R(0.25)).f, 0.0, 0.0);
    CHECK_NEAR(wm_spring_linear(&sp, WM_R(0.19)).f, -5.0, TOL(1e-12, 1e-4));
    CHECK_EQ_INT(wm_spring_check(&sp), WM_OK);
    sp.k = WM_R(-1.0);
    CHECK_EQ_INT(wm_spring_check(&sp), WM_EDOMAIN);
    sp.k = WM_R(1.0);
    sp.mode = (wm_spring_mode)7;
    CHECK_EQ_INT(wm_spring_check(&sp), WM_EDOMAIN);
    CHECK_EQ_INT(wm_spring_check(NULL), WM_EINVAL);
    f = wm_spring_torsional(WM_R(2.5), WM_R(0.1), WM_R(0.5)); /* 2.5 * 0.4 = 1 N m */
    CHECK_NEAR(f.f, 1.0, TOL(1e-15, 1e-6));

    SECTION("progressive spring (Unal C2)");
    memset(&pr, 0, sizeof pr); /* unused stages zero: the check reads every entry */
    /* k0 = 5, k1 = 10, k2 = 20, k3 = 40 kN/m; x0 = 0.01, s1 = 0.02, s2 = 0.04 m */
    pr.n_stages = 3;
    pr.x0 = WM_R(0.01);
    pr.k_low = WM_R(5000.0);
    pr.k[0] = WM_R(10000.0);
    pr.k[1] = WM_R(20000.0);
    pr.k[2] = WM_R(40000.0);
    pr.s[0] = WM_R(0.0);
    pr.s[1] = WM_R(0.02);
    pr.s[2] = WM_R(0.04);
    CHECK_EQ_INT(wm_progressive_check(&pr), WM_OK);
    /* as printed: 10k (0.015 - 0.01) = 50; 30k (0.03 - 0.01) = 600; 70k (0.05 - 0.01) = 2800;
       below 0: 5k (-0.01 - 0.01) = -100 */
    CHECK_NEAR(wm_spring_progressive_printed(&pr, WM_R(0.015)).f, 50.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_spring_progressive_printed(&pr, WM_R(0.03)).f, 600.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_spring_progressive_printed(&pr, WM_R(0.05)).f, 2800.0, TOL(1e-9, 2e-3));
    CHECK_NEAR(wm_spring_progressive_printed(&pr, WM_R(-0.01)).f, -100.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_spring_progressive_printed(&pr, WM_R(0.05)).df_dx, 70000.0, 0.0);
    /* the printed law jumps at s1 by k2 (s1 - x0) = 200 N */
    CHECK_NEAR(wm_spring_progressive_printed(&pr, WM_R(0.02) + WM_R(1e-6)).f -
                   wm_spring_progressive_printed(&pr, WM_R(0.02)).f,
               200.0, TOL(0.05, 0.1));
    /* continuous: 10k (0.03 - 0.01) + 20k (0.03 - 0.02) = 400;
       at 0.05: 10k 0.04 + 20k 0.03 + 40k 0.01 = 400 + 600 + 400 = 1400;
       at -0.01: 10k (-0.02) + (5k - 10k)(-0.01) = -200 + 50 = -150 */
    CHECK_NEAR(wm_spring_progressive(&pr, WM_R(0.015)).f, 50.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_spring_progressive(&pr, WM_R(0.03)).f, 400.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_spring_progressive(&pr, WM_R(0.05)).f, 1400.0, TOL(1e-9, 2e-3));
    CHECK_NEAR(wm_spring_progressive(&pr, WM_R(-0.01)).f, -150.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_spring_progressive(&pr, WM_R(-0.01)).df_dx, 5000.0, 0.0);
    {
        /* continuity at every threshold */
        int i;
        for (i = 0; i < 3; ++i) {
            wm_real e = WM_R(1e-8); /* slope <= 70 kN/m: a continuous law moves <= 1.4e-3 N */
            CHECK_NEAR(wm_spring_progressive(&pr, pr.s[i] + e).f,
                       wm_spring_progressive(&pr, pr.s[i] - e).f, TOL(3e-3, 0.05));
        }
        CHECK_DERIV(wm_spring_progressive(&pr, x).f, x, WM_R(0.03), WM_R(1e-4),
                    wm_spring_progressive(&pr, WM_R(0.03)).df_dx, TOL(1e-6, 1e-2));
        CHECK_DERIV(wm_spring_progressive_printed(&pr, x).f, x, WM_R(0.05), WM_R(1e-4),
                    wm_spring_progressive_printed(&pr, WM_R(0.05)).df_dx, TOL(1e-6, 1e-2));
    }
    pr.s[2] = WM_R(0.01);
    CHECK_EQ_INT(wm_progressive_check(&pr), WM_EDOMAIN); /* thresholds must increase */
    pr.s[2] = WM_R(0.04);
    pr.n_stages = 5;
    CHECK_EQ_INT(wm_progressive_check(&pr), WM_EDOMAIN);
}

/* 3R60 hydraulic elements of Timmers Table B-1 (link 5 stance, link 8 swing). */
static wm_coulomb_viscous_t r3r60_element(int swing, int clamp)
{
    wm_coulomb_viscous_t p;
    p.a_comp = swing ? WM_R(213.5932) : WM_R(2.1443);
    p.b_comp = swing ? WM_R(-4927.5) : WM_R(885.0653);
    p.a_ext = swing ? WM_R(146.3288) : WM_R(7.0819);
    p.b_ext = swing ? WM_R(-8808.5) : WM_R(65579.0);
    p.v_eps = WM_R(1e-5);
    p.passive_clamp = clamp;
    return p;
}

static void test_dampers(void)
{
    wm_coulomb_viscous_t st = r3r60_element(0, 0), sw = r3r60_element(1, 0);
    wm_force f;
    int i;
    SECTION("dampers");
    CHECK_NEAR(wm_damper_linear(WM_R(30.0), WM_R(-0.5)).f, -15.0, TOL(1e-14, 1e-5));
    CHECK_NEAR(wm_damper_asymmetric(WM_R(10.0), WM_R(40.0), WM_R(0.5)).f, 20.0, TOL(1e-14, 1e-5));
    CHECK_NEAR(wm_damper_asymmetric(WM_R(10.0), WM_R(40.0), WM_R(-0.5)).f, -5.0, TOL(1e-14, 1e-5));
    CHECK_EQ_INT(wm_coulomb_viscous_check(&st), WM_OK);
    /* stance element compressing at 1 mm/s (inside the fit range 5-200 mm/min? no: 60 mm/min
       is; 1 mm/s = 60 mm/min): f = -2.1443 - 885.0653 * 0.001 = -3.0293653 N, the
       regularisation changes the Coulomb part by a (1 - 1/sqrt(1 + 1e-4)) = 1.1e-4 N */
    f = wm_damper_coulomb_viscous(&st, WM_R(-0.001));
    CHECK_NEAR(f.f, -3.0293653, TOL(2e-4, 3e-4));
    /* extension at 2 mm/s: 7.0819 + 65579 * 0.002 = 138.2399 N */
    CHECK_NEAR(wm_damper_coulomb_viscous(&st, WM_R(0.002)).f, 138.2399, TOL(1e-3, 2e-3));
    /* swing element, compression at 1 mm/s: -213.5932 + 4.9275 = -208.6657 N, of which the
       regularisation (v_eps = 1e-5) takes 213.5932 (1 - 1/sqrt(1.0001)) = 0.01068 N */
    CHECK_NEAR(wm_damper_coulomb_viscous(&sw, WM_R(-0.001)).f, -208.6657 + 0.01068,
               TOL(1e-4, 2e-3));
    /* above a/|b| = 213.5932 / 4927.5 = 0.043347 m/s the printed swing law reverses: at
       -0.1 m/s f = -213.5932 + 492.75 = +279.1568 N while compressing: power f v < 0 */
    f = wm_damper_coulomb_viscous(&sw, WM_R(-0.1));
    CHECK_NEAR(f.f, 279.1568, TOL(1e-2, 2e-2));
    CHECK(f.f * WM_R(-0.1) < WM_R(0.0)); /* the documented exception (reading 3) */
    sw.passive_clamp = 1;
    CHECK_NEAR(wm_damper_coulomb_viscous(&sw, WM_R(-0.1)).f, 0.0, 0.0);
    CHECK_NEAR(wm_damper_coulomb_viscous(&sw, WM_R(-0.001)).f, -208.6657 + 0.01068,
               TOL(1e-4, 2e-3)); /* below the reversal speed the clamp changes nothing */

    SECTION("passive laws absorb power");
    {
        /* the absorbed power f v of each passive law over -1 .. 1 m/s: one flag per law */
        int ok[6] = {1, 1, 1, 1, 1, 1};
        wm_stribeck_t sb = {WM_R(2.0), WM_R(3.0), WM_R(0.01), WM_R(5.0), WM_R(1e-4)};
        for (i = -200; i <= 200; ++i) {
            wm_real v = WM_R(0.005) * (wm_real)i;
            ok[0] &= wm_damper_linear(WM_R(30.0), v).f * v >= WM_R(0.0);
            ok[1] &= wm_damper_asymmetric(WM_R(10.0), WM_R(40.0), v).f * v >= WM_R(0.0);
            ok[2] &= wm_damper_coulomb_viscous(&st, v).f * v >= WM_R(0.0);
            ok[3] &= wm_damper_coulomb_viscous(&sw, v).f * v >= WM_R(0.0); /* clamped */
            ok[4] &= wm_friction_coulomb(WM_R(3.0), WM_R(1e-3), v).f * v >= WM_R(0.0);
            ok[5] &= wm_friction_stribeck(&sb, v).f * v >= WM_R(0.0);
        }
        for (i = 0; i < 6; ++i) CHECK(ok[i]);
    }

    SECTION("damper derivatives");
    sw.passive_clamp = 0;
    CHECK_DERIV(wm_damper_coulomb_viscous(&st, v).f, v, WM_R(-2e-5), WM_R(1e-8),
                wm_damper_coulomb_viscous(&st, WM_R(-2e-5)).df_dv, TOL(1e-5, 3e-2));
    CHECK_DERIV(wm_damper_coulomb_viscous(&sw, v).f, v, WM_R(0.01), WM_R(1e-6),
                wm_damper_coulomb_viscous(&sw, WM_R(0.01)).df_dv, TOL(1e-6, 3e-2));
    CHECK_DERIV(wm_damper_asymmetric(WM_R(10.0), WM_R(40.0), v).f, v, WM_R(-0.3), WM_R(1e-4),
                wm_damper_asymmetric(WM_R(10.0), WM_R(40.0), WM_R(-0.3)).df_dv, TOL(1e-8, 1e-3));
    sw.v_eps = WM_R(0.0);
    CHECK_EQ_INT(wm_coulomb_viscous_check(&sw), WM_EDOMAIN);
    sw.v_eps = WM_R(1e-5);
    sw.a_ext = WM_R(-1.0);
    CHECK_EQ_INT(wm_coulomb_viscous_check(&sw), WM_EDOMAIN);
    /* the smooth sign at its documented points */
    CHECK_NEAR(wm_sign_smooth(WM_R(1e-3), WM_R(1e-3), NULL), 0.70710678, 1e-6);
    CHECK_NEAR(wm_sign_smooth(WM_R(-1e-2), WM_R(1e-3), NULL), -0.99503719, 1e-6);
    CHECK_NEAR(wm_sign_smooth(WM_R(0.0), WM_R(0.0), NULL), 0.0, 0.0); /* defined, not NaN */
}

static void test_friction(void)
{
    wm_stribeck_t sb = {WM_R(2.0), WM_R(3.0), WM_R(0.01), WM_R(5.0), WM_R(1e-6)};
    wm_fourier_t fo;
    int k;
    SECTION("Coulomb and Stribeck friction");
    CHECK_NEAR(wm_friction_coulomb(WM_R(3.0), WM_R(1e-3), WM_R(1.0)).f, 3.0, 2e-6);
    CHECK_NEAR(wm_friction_coulomb(WM_R(3.0), WM_R(1e-3), WM_R(0.0)).f, 0.0, 0.0);
    CHECK_NEAR(wm_friction_coulomb(WM_R(3.0), WM_R(1e-3), WM_R(0.0)).df_dv, 3000.0, TOL(1e-9, 0.01));
    CHECK_NEAR(wm_friction_viscous(WM_R(2.0), WM_R(0.25)).f, 0.5, 1e-7);
    /* at v = v_s: 2 + 1/e + 5 * 0.01 = 2.417879; far above: f_c + c v */
    CHECK_NEAR(wm_friction_stribeck(&sb, WM_R(0.01)).f, 2.0 + exp(-1.0) + 0.05, TOL(1e-6, 1e-5));
    CHECK_NEAR(wm_friction_stribeck(&sb, WM_R(-1.0)).f, -7.0, TOL(1e-6, 1e-5));
    CHECK_NEAR(wm_friction_stribeck(&sb, WM_R(1e-4)).f, 3.0, TOL(1e-3, 1e-3)); /* breakaway */
    CHECK_DERIV(wm_friction_stribeck(&sb, v).f, v, WM_R(0.007), WM_R(1e-6),
                wm_friction_stribeck(&sb, WM_R(0.007)).df_dv, TOL(1e-5, 2e-2));
    CHECK_EQ_INT(wm_stribeck_check(&sb), WM_OK);
    sb.f_s = WM_R(1.0);
    CHECK_EQ_INT(wm_stribeck_check(&sb), WM_EDOMAIN); /* static below kinetic */

    SECTION("stick/slip");
    {
        /* A 2 kg block, f_static 10 N, f_kinetic 6 N, pushed by a force rising 20 N/s from 0:
           it sticks until the push passes 10 N at t = 0.5 s. Then the push is removed at
           t = 1 s: the block, moving at v(1), decelerates at 6/2 = 3 m/s^2 and sticks again
           at t = 1 + v(1)/3. Between 0.5 and 1 s: a = (20 t - 6)/2, so
           v(1) = [5 t^2 - 3 t] from 0.5 to 1 = (5 - 3) - (1.25 - 1.5) = 2.25 m/s;
           it stops at t = 1.75 s. Explicit Euler at 1 kHz, so within a few ms. */
        wm_stiction_t p = {WM_R(10.0), WM_R(6.0), WM_R(0.0), WM_R(1e-4)};
        wm_stiction_state s0 = {WM_STICK, WM_R(0.0)};
        wm_real v = WM_R(0.0), t_break = WM_R(-1.0), t_stop = WM_R(-1.0), v1 = WM_R(0.0);
        int i, holds = 1;
        CHECK_EQ_INT(wm_stiction_check(&p), WM_OK);
        for (i = 0; i < 3000; ++i) {
            wm_real t = WM_R(1e-3) * (wm_real)i;
            wm_real push = t < WM_R(1.0) ? WM_R(20.0) * t : WM_R(0.0);
            wm_stiction_mode before = s0.mode;
            wm_force f = wm_friction_stiction(&p, &s0, v, push);
            if (s0.mode == WM_STICK) {
                holds &= f.f == push; /* holds: net force zero */
                v = WM_R(0.0);
            } else {
                v += WM_R(1e-3) * (push - f.f) / WM_R(2.0);
            }
            if (before == WM_STICK && s0.mode == WM_SLIP && t_break < WM_R(0.0)) t_break = t;
            if (before == WM_SLIP && s0.mode == WM_STICK && t_stop < WM_R(0.0)) t_stop = t;
            if (i == 1000) v1 = v;
        }
        CHECK(holds);
        CHECK_NEAR(t_break, 0.5, 2e-3);
        CHECK_NEAR(v1, 2.25, 0.02);
        CHECK_NEAR(t_stop, 1.75, 5e-3);
        CHECK(s0.mode == WM_STICK);
        p.f_static = WM_R(5.0);
        CHECK_EQ_INT(wm_stiction_check(&p), WM_EDOMAIN);
    }

    SECTION("Fourier profile");
    memset(&fo, 0, sizeof fo); /* unused terms zero: the check reads every entry */
    fo.n = 3;
    fo.a0 = WM_R(0.4);
    fo.w = WM_R(2.7);
    for (k = 0; k < 3; ++k) {
        fo.a[k] = WM_R(0.1) * (wm_real)(k + 1);
        fo.b[k] = WM_R(-0.05) * (wm_real)(k + 2);
    }
    CHECK_EQ_INT(wm_fourier_check(&fo), WM_OK);
    {
        /* against the series summed term by term with the library's own cos/sin calls
           replaced by libm in double */
        double q = 0.83, ref = 0.4, d1ref = 0.0, d2ref = 0.0;
        wm_real d1, d2, val;
        for (k = 1; k <= 3; ++k) {
            double a = 0.1 * k, b = -0.05 * (k + 1), kw = k * 2.7;
            ref += a * cos(kw * q) + b * sin(kw * q);
            d1ref += kw * (-a * sin(kw * q) + b * cos(kw * q));
            d2ref += -kw * kw * (a * cos(kw * q) + b * sin(kw * q));
        }
        val = wm_fourier_eval(&fo, WM_R(0.83), &d1, &d2);
        CHECK_NEAR(val, ref, TOL(1e-14, 1e-6));
        CHECK_NEAR(d1, d1ref, TOL(1e-13, 1e-5));
        CHECK_NEAR(d2, d2ref, TOL(1e-12, 1e-4));
        CHECK_DERIV(wm_friction_fourier(&fo, q).f, q, WM_R(0.83), WM_R(1e-4),
                    wm_friction_fourier(&fo, WM_R(0.83)).df_dx, TOL(1e-6, 1e-2));
    }
    fo.n = 9;
    CHECK_EQ_INT(wm_fourier_check(&fo), WM_EDOMAIN);
}

static void test_contact(void)
{
    wm_hunt_crossley_t hc = {WM_R(1e5), WM_R(1.5), WM_R(0.5)};
    wm_circle_t heel;
    wm_circle_contact cc;
    int i, j;
    SECTION("Hunt-Crossley");
    CHECK_EQ_INT(wm_hunt_crossley_check(&hc), WM_OK);
    /* d = 4 mm: d^1.5 = 0.004 sqrt(0.004) = 2.5298221e-4; f = d^1.5 (1e5 + 0.5 * 0.2) */
    CHECK_NEAR(wm_contact_hunt_crossley(&hc, WM_R(0.004), WM_R(0.2)).f, 2.5298221e-4 * 100000.1,
               TOL(1e-5, 1e-3));
    CHECK_NEAR(wm_contact_hunt_crossley(&hc, WM_R(-0.001), WM_R(5.0)).f, 0.0, 0.0);
    CHECK_NEAR(wm_contact_hunt_crossley(&hc, WM_R(0.0), WM_R(5.0)).f, 0.0, 0.0);
    {
        /* over penetrations -5 .. 15 mm and rates -2e6 .. 2e6 m/s: never negative, zero apart */
        int never_negative = 1, zero_apart = 1;
        for (i = 0; i <= 20; ++i)
            for (j = -20; j <= 20; ++j) {
                wm_real d = WM_R(0.001) * (wm_real)(i - 5), dd = WM_R(1e5) * (wm_real)j;
                wm_force f = wm_contact_hunt_crossley(&hc, d, dd);
                never_negative &= f.f >= WM_R(0.0) && wm_isfinite(f.f);
                if (d <= WM_R(0.0)) zero_apart &= f.f == WM_R(0.0);
            }
        CHECK(never_negative);
        CHECK(zero_apart);
    }
    CHECK_DERIV(wm_contact_hunt_crossley(&hc, x, WM_R(0.3)).f, x, WM_R(0.003), WM_R(1e-6),
                wm_contact_hunt_crossley(&hc, WM_R(0.003), WM_R(0.3)).df_dx, TOL(1e-6, 1e-2));
    CHECK_DERIV(wm_contact_hunt_crossley(&hc, WM_R(0.003), v).f, v, WM_R(0.3), WM_R(1e-3),
                wm_contact_hunt_crossley(&hc, WM_R(0.003), WM_R(0.3)).df_dv, TOL(1e-6, 1e-2));
    hc.n = WM_R(0.5);
    CHECK_EQ_INT(wm_hunt_crossley_check(&hc), WM_EDOMAIN);

    SECTION("contact friction");
    /* mu = 0.8, f_n = 500 N, sliding forward at 1 m/s: -400 N (regularisation 1e-4 m/s) */
    CHECK_NEAR(wm_contact_friction(WM_R(0.8), WM_R(1e-4), WM_R(500.0), WM_R(1.0)).f, -400.0,
               TOL(1e-5, 1e-3));
    CHECK_DERIV(wm_contact_friction(WM_R(0.8), WM_R(1e-2), WM_R(500.0), v).f, v, WM_R(0.004),
                WM_R(1e-5), wm_contact_friction(WM_R(0.8), WM_R(1e-2), WM_R(500.0), WM_R(0.004)).df_dv,
                TOL(1e-6, 1e-2));
    CHECK_DERIV(wm_contact_friction(WM_R(0.8), WM_R(1e-2), x, WM_R(0.004)).f, x, WM_R(500.0),
                WM_R(1.0), wm_contact_friction(WM_R(0.8), WM_R(1e-2), WM_R(500.0), WM_R(0.004)).df_dx,
                TOL(1e-8, 1e-3));

    SECTION("circle on ground (Unal eqs 1-10)");
    /* heel attached at the body origin (0.1, 0.05), body tilted 30 deg, r = 3 cm: the centre
       is R(30 deg) (0, 0.03) = (-0.015, 0.025981) from the origin; the contact point is r
       below the centre: (0.085, 0.045981); ground at 0.05 m: d = 0.004019 m */
    heel.attach = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    heel.r = WM_R(0.03);
    cc = wm_contact_circle(&heel, wm_vec2_make(WM_R(0.1), WM_R(0.05)), WM_R(30.0) * WM_DEG,
                           wm_vec2_make(WM_R(0.0), WM_R(0.0)), WM_R(0.0), WM_R(0.05));
    CHECK_NEAR(cc.center.x, 0.085, TOL(1e-12, 1e-6));
    CHECK_NEAR(cc.center.z, 0.05 + 0.03 * sqrt(3.0) / 2.0, TOL(1e-12, 1e-6));
    CHECK_NEAR(cc.point.x, 0.085, TOL(1e-12, 1e-6));
    CHECK_NEAR(cc.d, 0.03 - 0.03 * sqrt(3.0) / 2.0, TOL(1e-12, 1e-6));
    CHECK_NEAR(cc.dz, -cc.d, 0.0);
    /* above the ground: negative penetration, so no Hunt-Crossley force */
    cc = wm_contact_circle(&heel, wm_vec2_make(WM_R(0.1), WM_R(0.2)), WM_R(0.0),
                           wm_vec2_make(WM_R(0.0), WM_R(0.0)), WM_R(0.0), WM_R(0.0));
    CHECK_NEAR(cc.d, -0.2, TOL(1e-15, 1e-7));
    hc.n = WM_R(1.5);
    CHECK(wm_contact_hunt_crossley(&hc, cc.d, WM_R(-1.0)).f == WM_R(0.0));
    /* roll-over: turning the body about its origin moves the contact point to
       x = origin.x - r sin(theta): dx/dtheta = -r cos(theta) */
    CHECK_DERIV(wm_contact_circle(&heel, wm_vec2_make(WM_R(0.0), WM_R(0.0)), q,
                                  wm_vec2_make(WM_R(0.0), WM_R(0.0)), WM_R(0.0), WM_R(0.0)).point.x,
                q, WM_R(0.4), WM_R(1e-4), -0.03 * cos(0.4), TOL(1e-8, 1e-3));
    /* rolling without slip: centre moving at 1 m/s, omega = -v/r (clockwise): the material
       point at the contact is at rest */
    heel.attach = wm_vec2_make(WM_R(0.0), WM_R(-0.03)); /* body origin at the centre */
    cc = wm_contact_circle(&heel, wm_vec2_make(WM_R(0.0), WM_R(0.03)), WM_R(0.7),
                           wm_vec2_make(WM_R(1.0), WM_R(0.0)), WM_R(-1.0) / WM_R(0.03), WM_R(0.0));
    CHECK_NEAR(cc.v_point.x, 0.0, TOL(1e-12, 1e-5));
    CHECK_NEAR(cc.v_point.z, 0.0, TOL(1e-12, 1e-5));
    CHECK_NEAR(cc.point.x, 0.0, TOL(1e-12, 1e-6));
    /* an offset heel on a body rotating at 2 rad/s about its origin: the material point at
       the contact (0.4, -0.1) from the origin moves at omega x r = (0.2, 0.8) */
    heel.attach = wm_vec2_make(WM_R(0.4), WM_R(-0.13));
    cc = wm_contact_circle(&heel, wm_vec2_make(WM_R(0.0), WM_R(0.0)), WM_R(0.0),
                           wm_vec2_make(WM_R(0.0), WM_R(0.0)), WM_R(2.0), WM_R(-0.095));
    CHECK_NEAR(cc.point.x, 0.4, TOL(1e-12, 1e-6));
    CHECK_NEAR(cc.point.z, -0.13, TOL(1e-12, 1e-6));
    CHECK_NEAR(cc.v_point.x, 0.26, TOL(1e-12, 1e-6)); /* -omega r.z = 2 * 0.13 */
    CHECK_NEAR(cc.v_point.z, 0.8, TOL(1e-12, 1e-6));
    CHECK_NEAR(cc.d_dot, -0.8, TOL(1e-12, 1e-6));
    CHECK_NEAR(cc.d, 0.035, TOL(1e-12, 1e-6));

    heel.r = WM_R(0.0);
    CHECK_EQ_INT(wm_circle_check(&heel), WM_EDOMAIN);
    heel.r = WM_R(0.02);
    CHECK_EQ_INT(wm_circle_check(&heel), WM_OK);

    SECTION("WalkMECH contact law as printed (Unal eqs 11-12)");
    /* k = 1e5 N/m, l = 1e3 N s/m, dz = -1 cm: spring 1000 N; rising at 0.1 m/s adds 100 N */
    CHECK_NEAR(wm_contact_walkmech_normal(WM_R(1e5), WM_R(1e3), WM_R(-0.01), WM_R(-0.1)).f,
               1000.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_contact_walkmech_normal(WM_R(1e5), WM_R(1e3), WM_R(-0.01), WM_R(0.1)).f,
               1100.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_contact_walkmech_normal(WM_R(1e5), WM_R(1e3), WM_R(0.01), WM_R(0.1)).f, 0.0,
               0.0);
    CHECK_NEAR(wm_contact_walkmech_normal(WM_R(1e5), WM_R(1e3), WM_R(-0.01), WM_R(0.1)).df_dx,
               -1e5, 0.0);
    /* mu vx dz = 0.5 * 0.2 * -0.01 = -0.001 N */
    CHECK_NEAR(wm_contact_walkmech_friction(WM_R(0.5), WM_R(-0.01), WM_R(0.2)).f, -0.001,
               TOL(1e-15, 1e-8));
    CHECK_NEAR(wm_contact_walkmech_friction(WM_R(0.5), WM_R(0.01), WM_R(0.2)).f, 0.0, 0.0);
}

static void test_pd(void)
{
    wm_pd_t pd = {WM_R(100.0), WM_R(5.0), WM_R(0.0)};
    wm_force t;
    SECTION("PD torque (Toronto MHSc eq 4)");
    /* 100 (0.5 - 0.2) + 5 (1 - 3) = 30 - 10 = 20 N m */
    t = wm_pd_torque(&pd, WM_R(0.5), WM_R(1.0), WM_R(0.2), WM_R(3.0));
    CHECK_NEAR(t.f, 20.0, TOL(1e-13, 1e-5));
    CHECK_NEAR(t.df_dx, -100.0, 0.0);
    CHECK_NEAR(t.df_dv, -5.0, 0.0);
    pd.tau_max = WM_R(15.0);
    CHECK_NEAR(wm_pd_torque(&pd, WM_R(0.5), WM_R(1.0), WM_R(0.2), WM_R(3.0)).f, 15.0, 0.0);
    CHECK_NEAR(wm_pd_torque(&pd, WM_R(-0.5), WM_R(1.0), WM_R(0.2), WM_R(3.0)).f, -15.0, 0.0);
    CHECK_EQ_INT(wm_pd_check(&pd), WM_OK);
    pd.kd = WM_R(-1.0);
    CHECK_EQ_INT(wm_pd_check(&pd), WM_EDOMAIN);
    CHECK_EQ_INT(wm_pd_check(NULL), WM_EINVAL);
}

static wm_real sign_slope(wm_real v, wm_real eps)
{
    wm_real d;
    (void)wm_sign_smooth(v, eps, &d);
    return d;
}

/* Every remaining law's derivatives against central differences, at points off its kinks. */
static void test_derivatives(void)
{
    wm_spring_t sp = {WM_R(1000.0), WM_R(0.2), WM_R(5.0), WM_SPRING_TENSION_ONLY};
    wm_pd_t pd = {WM_R(100.0), WM_R(5.0), WM_R(0.0)};
    SECTION("derivatives against finite differences");
    CHECK_DERIV(wm_spring_linear(&sp, x).f, x, WM_R(0.23), WM_R(1e-4),
                wm_spring_linear(&sp, WM_R(0.23)).df_dx, TOL(1e-8, 1e-3));
    CHECK_DERIV(wm_spring_torsional(WM_R(2.5), WM_R(0.1), q).f, q, WM_R(0.7), WM_R(1e-3),
                wm_spring_torsional(WM_R(2.5), WM_R(0.1), WM_R(0.7)).df_dx, TOL(1e-8, 1e-3));
    CHECK_DERIV(wm_damper_linear(WM_R(30.0), v).f, v, WM_R(0.2), WM_R(1e-3),
                wm_damper_linear(WM_R(30.0), WM_R(0.2)).df_dv, TOL(1e-8, 1e-3));
    CHECK_DERIV(wm_friction_coulomb(WM_R(3.0), WM_R(0.01), v).f, v, WM_R(0.004), WM_R(1e-5),
                wm_friction_coulomb(WM_R(3.0), WM_R(0.01), WM_R(0.004)).df_dv, TOL(1e-6, 1e-2));
    CHECK_DERIV(wm_sign_smooth(v, WM_R(0.01), NULL), v, WM_R(-0.006), WM_R(1e-5),
                sign_slope(WM_R(-0.006), WM_R(0.01)),
                TOL(1e-6, 1e-2));
    CHECK_DERIV(wm_contact_walkmech_normal(WM_R(1e5), WM_R(1e3), x, WM_R(0.1)).f, x, WM_R(-0.01),
                WM_R(1e-5), wm_contact_walkmech_normal(WM_R(1e5), WM_R(1e3), WM_R(-0.01), WM_R(0.1)).df_dx,
                TOL(1e-6, 1e-2));
    CHECK_DERIV(wm_contact_walkmech_normal(WM_R(1e5), WM_R(1e3), WM_R(-0.01), v).f, v, WM_R(0.1),
                WM_R(1e-4), wm_contact_walkmech_normal(WM_R(1e5), WM_R(1e3), WM_R(-0.01), WM_R(0.1)).df_dv,
                TOL(1e-6, 1e-2));
    CHECK_DERIV(wm_contact_walkmech_friction(WM_R(0.5), x, WM_R(0.2)).f, x, WM_R(-0.01), WM_R(1e-4),
                wm_contact_walkmech_friction(WM_R(0.5), WM_R(-0.01), WM_R(0.2)).df_dx, TOL(1e-8, 1e-3));
    CHECK_DERIV(wm_contact_walkmech_friction(WM_R(0.5), WM_R(-0.01), v).f, v, WM_R(0.2), WM_R(1e-3),
                wm_contact_walkmech_friction(WM_R(0.5), WM_R(-0.01), WM_R(0.2)).df_dv, TOL(1e-8, 1e-3));
    CHECK_DERIV(wm_pd_torque(&pd, WM_R(0.5), WM_R(1.0), q, WM_R(3.0)).f, q, WM_R(0.2), WM_R(1e-3),
                wm_pd_torque(&pd, WM_R(0.5), WM_R(1.0), WM_R(0.2), WM_R(3.0)).df_dx, TOL(1e-8, 1e-3));
    CHECK_DERIV(wm_pd_torque(&pd, WM_R(0.5), WM_R(1.0), WM_R(0.2), v).f, v, WM_R(3.0), WM_R(1e-3),
                wm_pd_torque(&pd, WM_R(0.5), WM_R(1.0), WM_R(0.2), WM_R(3.0)).df_dv, TOL(1e-8, 1e-3));
}

static void test_walkmech_elements(void)
{
    wm_walkmech_t p = wm_walkmech_default();
    wm_walkmech_cl_state cl = {0, WM_R(0.0), WM_R(0.0), 0};
    wm_walkmech_slider_mode m;
    wm_real e, tk, ta, lo, hi;
    int a, b, c, ok;
    SECTION("WalkMECH C2, C3 (Unal sec III-B)");
    CHECK_EQ_INT(wm_walkmech_check(&p), WM_OK);
    /* continuous C2 (k1 10, k2 20, k3 40 kN/m at 0, 10, 20 mm): at 15 mm 10k 0.015 + 20k 0.005 =
       250 N; at 25 mm 250 + 100 + 20k 0.005... = 10k .025 + 20k .015 + 40k .005 = 250+300+200 */
    CHECK_NEAR(wm_walkmech_c2(&p, WM_R(0.015)).f, 250.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_walkmech_c2(&p, WM_R(0.025)).f, 750.0, TOL(1e-10, 1e-3));
    CHECK_NEAR(wm_walkmech_c2(&p, WM_R(-0.01)).f, -50.0, TOL(1e-10, 1e-3)); /* k0 = 5 kN/m */
    p.c2_printed = 1; /* as printed: (k1 + k2) 0.015 = 450 N */
    CHECK_NEAR(wm_walkmech_c2(&p, WM_R(0.015)).f, 450.0, TOL(1e-10, 1e-3));
    p.c2_printed = 0;
    /* the stored energy is the integral of the continuous law: its derivative is the force;
       by hand at 15 mm: 10k 0.015^2/2 + 20k 0.005^2/2 = 1.125 + 0.25 J */
    CHECK_NEAR(wm_walkmech_c2_energy(&p, WM_R(0.015)), 1.375, TOL(1e-12, 1e-6));
    CHECK_NEAR(wm_walkmech_c2_energy(&p, WM_R(-0.01)), 0.5 * 5000.0 * 1e-4, TOL(1e-12, 1e-7));
    CHECK_DERIV(wm_walkmech_c2_energy(&p, x), x, WM_R(0.027), WM_R(1e-5),
                wm_walkmech_c2(&p, WM_R(0.027)).f, TOL(1e-6, 1e-2));
    CHECK_DERIV(wm_walkmech_c2_energy(&p, x), x, WM_R(-0.004), WM_R(1e-5),
                wm_walkmech_c2(&p, WM_R(-0.004)).f, TOL(1e-6, 1e-2));
    /* C3: 100 kN/m, active for x > 0 only: 1 mm gives 100 N and 0.05 J */
    CHECK_NEAR(wm_walkmech_c3(&p, WM_R(0.001), &e).f, 100.0, TOL(1e-10, 1e-4));
    CHECK_NEAR(e, 0.05, TOL(1e-12, 1e-7));
    CHECK_NEAR(wm_walkmech_c3(&p, WM_R(-0.001), &e).f, 0.0, 0.0);
    CHECK_NEAR(e, 0.0, 0.0);

    SECTION("WalkMECH CL linkage (sec III-C)");
    CHECK(!wm_walkmech_cl_window(&p, WM_R(0.43)));
    CHECK(wm_walkmech_cl_window(&p, WM_R(0.44)));
    CHECK(wm_walkmech_cl_window(&p, WM_R(0.59)));
    CHECK(!wm_walkmech_cl_window(&p, WM_R(0.60)));
    /* disengaged: no torque */
    CHECK_NEAR(wm_walkmech_cl_torques(&p, &cl, WM_R(0.5), WM_R(0.1), &tk, &ta), 0.0, 0.0);
    CHECK_NEAR(tk, 0.0, 0.0);
    /* engaged at knee 0.2, ankle 0.1; then knee 0.3, ankle 0.05: delta = 0.1 - 0.05 = 0.05 rad:
       ankle torque -200 0.05 = -10 N m (plantarflexing), knee -10 N m, energy 0.25 J */
    CHECK_NEAR(wm_walkmech_cl_set(&p, &cl, 1, WM_R(0.2), WM_R(0.1)), 0.0, 0.0);
    e = wm_walkmech_cl_torques(&p, &cl, WM_R(0.3), WM_R(0.05), &tk, &ta);
    CHECK_NEAR(ta, -10.0, TOL(1e-12, 1e-5));
    CHECK_NEAR(tk, -10.0, TOL(1e-12, 1e-5));
    CHECK_NEAR(e, 0.25, TOL(1e-13, 1e-6));
    /* re-engaging does not move the references; releasing returns the stored energy */
    (void)wm_walkmech_cl_set(&p, &cl, 1, WM_R(0.9), WM_R(0.9));
    CHECK_NEAR(cl.knee_ref, 0.2, TOL(1e-15, 1e-7));
    CHECK_NEAR(wm_walkmech_cl_set(&p, &cl, 0, WM_R(0.3), WM_R(0.05)), 0.25, TOL(1e-13, 1e-6));
    CHECK(!cl.engaged);

    SECTION("WalkMECH CL trigger: heel-off to toe-off, by the device's state (sec III-C)");
    {
        /* a stance as the foot goes through it: (heel on, toe on, ankle rad) -> engaged? */
        static const struct { int heel, toe; double ankle; int engaged, armed; } seq[] = {
            {0, 0, 0.0, 0, 0},   /* swing, not armed */
            {0, 1, 0.1, 0, 0},   /* a toe that scuffs in swing: never engages an unarmed foot */
            {1, 0, -0.05, 0, 1}, /* heel strike arms it */
            {1, 1, -0.1, 0, 1},  /* foot flat */
            {0, 1, -0.08, 0, 1}, /* the heel bounces at loading, the ankle plantarflexed: no */
            {1, 1, 0.05, 0, 1},  /* roll-over: C3 loaded */
            {0, 1, 0.2, 1, 1},   /* heel-off, dorsiflexed: engages */
            {1, 1, 0.15, 1, 1},  /* the heel touches again while engaged: it holds */
            {0, 1, -0.1, 1, 1},  /* push-off plantarflexes: it holds while the toe is down */
            {0, 0, -0.3, 0, 0},  /* toe-off releases and disarms */
            {0, 1, 0.1, 0, 0}};  /* a toe scuff in swing after it: nothing */
        wm_walkmech_cl_state st = {0, WM_R(0.0), WM_R(0.0), 0};
        int k, good = 1;
        for (k = 0; k < (int)(sizeof seq / sizeof seq[0]); ++k) {
            const int eng = wm_walkmech_cl_trigger(&st, seq[k].heel, seq[k].toe, (wm_real)seq[k].ankle);
            (void)wm_walkmech_cl_set(&p, &st, eng, WM_R(0.0), (wm_real)seq[k].ankle);
            if (eng != seq[k].engaged || st.armed != seq[k].armed) {
                printf("     step %d: engaged %d armed %d, expected %d %d\n", k, eng, st.armed,
                       seq[k].engaged, seq[k].armed);
                good = 0;
            }
        }
        CHECK(good);
        CHECK_EQ_INT(wm_walkmech_cl_trigger(NULL, 1, 1, WM_R(0.1)), 0);
    }

    SECTION("WalkMECH slider (sec III-D) truth table");
    /* a: ankle below the release angle; b: coupling pulling; c: region (0 back, 1 middle,
       2 front). The back latch holds a pulled slider in the back region; otherwise the front
       latch holds a slider in the front region while the ankle is below the release angle. */
    ok = 1;
    for (a = 0; a < 2; ++a)
        for (b = 0; b < 2; ++b)
            for (c = 0; c < 3; ++c) {
                wm_real ankle = a ? p.release_ankle - WM_R(0.1) : p.release_ankle + WM_R(0.1);
                wm_real u = c == 0 ? WM_R(-0.055) : (c == 1 ? WM_R(0.0) : WM_R(0.04));
                int want_back = b && c == 0, want_front = !want_back && a && c == 2;
                m = wm_walkmech_slider_logic(&p, ankle, b, u);
                ok &= m.back_inner == want_back && m.front_inner == want_front;
            }
    CHECK(ok);
    m.back_inner = 1;
    m.front_inner = 0;
    wm_walkmech_slider_bounds(&p, m, &lo, &hi);
    CHECK_NEAR(lo, -0.06, TOL(0.0, 1e-8)); /* held in the groove: [back outer, back inner] */
    CHECK_NEAR(hi, -0.05, TOL(0.0, 1e-8));
    m.back_inner = 0;
    m.front_inner = 1;
    wm_walkmech_slider_bounds(&p, m, &lo, &hi);
    CHECK_NEAR(lo, 0.03, TOL(0.0, 1e-8));
    CHECK_NEAR(hi, 0.05, TOL(0.0, 1e-8));
    m.front_inner = 0;
    wm_walkmech_slider_bounds(&p, m, &lo, &hi);
    CHECK_NEAR(lo, -0.06, TOL(0.0, 1e-8));
    CHECK_NEAR(hi, 0.05, TOL(0.0, 1e-8));

    SECTION("WalkMECH heel and toe contact (eqs 1-12)");
    {
        /* foot flat with the ankle 0.079 m up: both circles 1 mm deep: Hunt-Crossley
           2e6 0.001^1.5 = 63.246 N each; moment about the ankle from heel (-0.05) and toe
           (+0.15): 63.246 (0.15 - 0.05) = 6.3246 N m */
        wm_walkmech_contact g = wm_walkmech_foot_contact(&p, wm_vec2_make(WM_R(0.0), WM_R(0.079)),
                                                         WM_R(0.0), wm_vec2_make(WM_R(0.0), WM_R(0.0)),
                                                         WM_R(0.0), WM_R(0.0));
        CHECK_NEAR(g.heel_n, 2e6 * pow(0.001, 1.5), TOL(1e-8, 1e-3));
        CHECK_NEAR(g.toe_n, g.heel_n, TOL(1e-9, 1e-3));
        CHECK_NEAR(g.force.z, 2.0 * 2e6 * pow(0.001, 1.5), TOL(1e-8, 2e-3));
        CHECK_NEAR(g.moment, 2e6 * pow(0.001, 1.5) * 0.1, TOL(1e-9, 1e-3));
        CHECK_NEAR(g.power, 0.0, TOL(1e-12, 1e-6));
        /* lifted: no force */
        g = wm_walkmech_foot_contact(&p, wm_vec2_make(WM_R(0.0), WM_R(0.2)), WM_R(0.0),
                                     wm_vec2_make(WM_R(1.0), WM_R(-1.0)), WM_R(0.0), WM_R(0.0));
        CHECK_NEAR(g.force.z, 0.0, 0.0);
        CHECK_NEAR(g.force.x, 0.0, 0.0);
        /* toe up by 10 deg about the ankle: only the heel touches */
        g = wm_walkmech_foot_contact(&p, wm_vec2_make(WM_R(0.0), WM_R(0.085)), WM_R(10.0) * WM_DEG,
                                     wm_vec2_make(WM_R(0.0), WM_R(0.0)), WM_R(0.0), WM_R(0.0));
        CHECK(g.heel_n > WM_R(0.0) && g.toe_n == WM_R(0.0));
        /* the printed law: sliding forward at 1 m/s, 1 mm deep, friction mu v dz = 500 1 (-0.001) */
        p.contact_printed = 1;
        g = wm_walkmech_foot_contact(&p, wm_vec2_make(WM_R(0.0), WM_R(0.079)), WM_R(0.0),
                                     wm_vec2_make(WM_R(1.0), WM_R(0.0)), WM_R(0.0), WM_R(0.0));
        CHECK_NEAR(g.heel_n, 100.0, TOL(1e-8, 1e-3)); /* -k dz = 1e5 0.001 */
        CHECK_NEAR(g.force.x, 2.0 * -0.5, TOL(1e-10, 1e-5));
        p.slider_front_inner = WM_R(-0.1);
        CHECK_EQ_INT(wm_walkmech_check(&p), WM_EDOMAIN);
    }
}

/* The parameter defaults: each passes its check, with the numbers of its source by hand. */
static void test_defaults(void)
{
    const wm_spring_t sp = wm_spring_default();
    const wm_progressive_t pr = wm_progressive_default();
    const wm_coulomb_viscous_t cv = wm_coulomb_viscous_default();
    const wm_stribeck_t sb = wm_stribeck_default();
    const wm_stiction_t sc = wm_stiction_default();
    const wm_fourier_t fo = wm_fourier_default();
    const wm_hunt_crossley_t hc = wm_hunt_crossley_default();
    const wm_circle_t ci = wm_circle_default();
    const wm_pd_t pd = wm_pd_default();
    const wm_walkmech_t dev = wm_walkmech_default();
    wm_mb_t mb = wm_mb_default();
    wm_mb_body_t body;
    int i, same = 1;
    SECTION("parameter defaults");
    CHECK_EQ_INT(wm_spring_check(&sp), WM_OK);
    CHECK_NEAR(wm_spring_linear(&sp, WM_R(0.3)).f, 0.0, 0.0); /* neutral */
    CHECK_EQ_INT(wm_progressive_check(&pr), WM_OK);
    /* Unal C2 (continuous reading): 10e3 x 0.015 + 20e3 x (0.015 - 0.01) = 250 N; below
       zero k0 = 5e3: 5e3 x -0.01 = -50 N; 0.025: 250 + 100 + 300 + 40e3 x 0.005 = 850 N */
    CHECK_NEAR(wm_spring_progressive(&pr, WM_R(0.015)).f, 250.0, TOL(1e-9, 1e-3));
    CHECK_NEAR(wm_spring_progressive(&pr, -WM_R(0.01)).f, -50.0, TOL(1e-9, 1e-3));
    CHECK_NEAR(wm_spring_progressive(&pr, WM_R(0.025)).f, 10e3 * 0.025 + 20e3 * 0.015 + 40e3 * 0.005,
               TOL(1e-9, 1e-3));
    /* the WalkMECH device's C2 is this one (one place) */
    same &= dev.c2.n_stages == pr.n_stages && wm_exactly_(dev.c2.k_low, pr.k_low);
    for (i = 0; i < WM_PROGRESSIVE_MAX_STAGES; ++i)
        same &= wm_exactly_(dev.c2.k[i], pr.k[i]) && wm_exactly_(dev.c2.s[i], pr.s[i]);
    CHECK(same);
    CHECK_EQ_INT(wm_coulomb_viscous_check(&cv), WM_OK);
    CHECK_NEAR(wm_damper_coulomb_viscous(&cv, WM_R(0.01)).f, 0.0, 0.0);
    CHECK_NEAR(cv.v_eps, 1e-5, TOL(0.0, 1e-12));
    CHECK_EQ_INT(wm_stribeck_check(&sb), WM_OK);
    CHECK_NEAR(wm_friction_stribeck(&sb, WM_R(0.01)).f, 0.0, 0.0);
    CHECK_EQ_INT(wm_stiction_check(&sc), WM_OK);
    CHECK_NEAR(sc.f_static, 0.25, TOL(0.0, 1e-5));
    CHECK_NEAR(sc.f_kinetic, 0.2, TOL(0.0, 1e-5));
    CHECK_EQ_INT(wm_fourier_check(&fo), WM_OK);
    CHECK_NEAR(wm_fourier_eval(&fo, WM_R(1.3), NULL, NULL), 0.0, 0.0);
    CHECK_EQ_INT(wm_hunt_crossley_check(&hc), WM_OK);
    /* 2e6 (1e-3)^1.5 = 63.2456 N at rest */
    CHECK_NEAR(wm_contact_hunt_crossley(&hc, WM_R(1e-3), WM_R(0.0)).f, 63.245553203367585, TOL(1e-9, 1e-3));
    CHECK_NEAR(dev.ground_hc.k, 2e6, TOL(0.0, 1e-5));
    CHECK_EQ_INT(wm_circle_check(&ci), WM_OK);
    CHECK_NEAR(ci.r, 0.02, TOL(0.0, 1e-5));
    CHECK_NEAR(dev.heel.attach.x, -0.05, TOL(0.0, 1e-5));
    CHECK_EQ_INT(wm_pd_check(&pd), WM_OK);
    CHECK_NEAR(wm_pd_torque(&pd, WM_R(0.1), WM_R(0.0), WM_R(0.0), WM_R(0.0)).f, 60.0, TOL(1e-12, 1e-5));
    /* the empty tree needs its bodies; one pendulum body makes it whole */
    CHECK_EQ_INT(wm_mb_check(&mb), WM_EDOMAIN);
    CHECK_NEAR(mb.gravity, 9.81, TOL(0.0, 1e-5));
    memset(&body, 0, sizeof body);
    body.parent = -1;
    body.mass = WM_R(1.0);
    body.com = wm_vec2_make(WM_R(0.0), -WM_R(0.5));
    mb.body = &body;
    mb.n = 1;
    CHECK_EQ_INT(wm_mb_check(&mb), WM_OK);
}

static void test_fourier_shift(void)
{
    wm_fourier_t f = wm_fourier_default(), g;
    SECTION("fourier shift");
    f.n = 2;
    f.a0 = WM_R(0.3);
    f.w = WM_R(2.0);
    f.a[0] = WM_R(0.5);
    f.b[0] = WM_R(-0.2);
    f.a[1] = WM_R(0.1);
    f.b[1] = WM_R(0.7);
    g = wm_fourier_shift(&f, WM_R(0.4));
    /* g(q) = f(q + 0.4), by hand: 0.3 + 0.5 cos 2u - 0.2 sin 2u + 0.1 cos 4u + 0.7 sin 4u */
    {
        int i;
        for (i = 0; i < 5; ++i) {
            const double q = 0.37 * i, u = q + 0.4;
            CHECK_NEAR(wm_fourier_eval(&g, (wm_real)q, NULL, NULL),
                       0.3 + 0.5 * cos(2 * u) - 0.2 * sin(2 * u) + 0.1 * cos(4 * u) + 0.7 * sin(4 * u),
                       TOL(1e-14, 1e-5));
        }
    }
    g = wm_fourier_shift(&f, WM_R(NAN));
    CHECK_NEAR(g.a[1], 0.1, TOL(1e-15, 1e-7));
}

int main(void)
{
    test_fourier_shift();
    test_status();
    test_geometry();
    test_rk4();
    test_springs();
    test_dampers();
    test_friction();
    test_contact();
    test_pd();
    test_derivatives();
    test_walkmech_elements();
    test_defaults();
    return CHECK_DONE();
}
