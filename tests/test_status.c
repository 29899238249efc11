/* Every documented status of the status-returning functions, and the optional outputs and
   clamps of the value-returning ones: each call below passes one bad argument (a NULL, a NaN,
   an out-of-range count, an overflow) and asserts the code its header documents, or exercises
   one documented branch (a NULL optional output, a held end value, a wrapped phase). */
#include <limits.h>
#include <string.h>

#include "../cmg.h"
#include "../muscle.h"
#include "../bodies.h"
#include "check.h"

#define NaN WM_R(NAN)
#define Inf WM_R(INFINITY)
#define HUGE_R ((wm_real)TOL(1.7e308, 3.4e38))

/* ---- walkmech.h: status text, RK4 ---- */
typedef struct {
    int calls, fail_at; /* the right-hand side fails on call fail_at (1-based) */
    int observed;       /* the observer's calls */
} rhs_ctx;

static wm_status rhs_decay(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    rhs_ctx *c = (rhs_ctx *)ctx;
    (void)t;
    dy[0] = -y[0];
    if (c && ++c->calls == c->fail_at) return WM_ESINGULAR;
    return WM_OK;
}
static wm_real guard_y_half(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)ctx;
    return y[0] - WM_R(0.5);
}
static wm_real guard_nan_after(wm_real t, const wm_real *y, void *ctx)
{
    (void)y;
    (void)ctx;
    return t > WM_R(0.05) ? NaN : WM_R(1.0);
}
static wm_real guard_nan_mid(wm_real t, const wm_real *y, void *ctx)
{
    (void)ctx;
    /* crosses at the step's end but is NaN inside it: the locator reports the NaN */
    return t > WM_R(0.09) ? y[0] - WM_R(2.0) : (t > WM_R(0.0) ? NaN : WM_R(1.0));
}
static wm_real guard_step(wm_real t, const wm_real *y, void *ctx)
{
    (void)y;
    (void)ctx;
    /* a jump just after the step start: bisection needs ~830 halvings to reach it in double,
       more than WM_RK4_LOCATE_MAX_ITER allows at a tolerance of 1e-300 */
    return t < (wm_real)TOL(1e-250, 1e-37) ? WM_R(1.0) : WM_R(-1.0);
}
static wm_real guard_nan(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    return NaN;
}
static int observe_stop_first(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    return 1;
}
static int observe_count(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)y;
    ++((rhs_ctx *)ctx)->observed;
    return 0;
}

static void test_rk4_statuses(void)
{
    wm_real y[1] = {WM_R(1.0)}, yo[1], work[WM_RK4_WORK_LEN(1)], te, ye[1];
    wm_guard_fn g1[1] = {guard_y_half}, gnull[1] = {NULL}, gnan[1] = {guard_nan_after};
    rhs_ctx c = {0, 0, 0};
    wm_rk4 s = wm_rk4_make(1, rhs_decay, NULL, work), bad;
    wm_time t = wm_time_make(WM_R(0.0));
    int k, which;
    SECTION("status text");
    for (k = -7; k <= 2; ++k) CHECK(strcmp(wm_status_str((wm_status)k), "unknown status") != 0);
    CHECK(strcmp(wm_status_str((wm_status)99), "unknown status") == 0);

    SECTION("wm_rk4_step statuses");
    bad = s;
    bad.work = NULL;
    CHECK_EQ_INT(wm_rk4_step(&bad, WM_R(0.0), WM_R(0.1), y, yo), WM_EINVAL);
    bad = s;
    bad.rhs = NULL;
    CHECK_EQ_INT(wm_rk4_step(&bad, WM_R(0.0), WM_R(0.1), y, yo), WM_EINVAL);
    bad = s;
    bad.n = 0;
    CHECK_EQ_INT(wm_rk4_step(&bad, WM_R(0.0), WM_R(0.1), y, yo), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_step(NULL, WM_R(0.0), WM_R(0.1), y, yo), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.1), NULL, yo), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.1), y, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), Inf, y, yo), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(-0.1), y, yo), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_step(&s, NaN, WM_R(0.1), y, yo), WM_ENONFINITE);
    yo[0] = NaN;
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.1), yo, yo), WM_ENONFINITE);
    /* the right-hand side's own error at each of the four stages is passed on */
    s.ctx = &c;
    for (k = 1; k <= 4; ++k) {
        c.calls = 0;
        c.fail_at = k;
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.1), y, yo), WM_ESINGULAR);
    }
    c.fail_at = 0;

    SECTION("wm_rk4_locate statuses");
    CHECK_EQ_INT(wm_rk4_locate(NULL, WM_R(0.0), WM_R(1.0), y, guard_y_half, WM_R(1e-9), &te, ye), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, NULL, WM_R(1e-9), &te, ye), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, guard_y_half, WM_R(1e-9), NULL, ye), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, guard_y_half, WM_R(1e-9), &te, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), NaN, y, guard_y_half, WM_R(1e-9), &te, ye), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.0), y, guard_y_half, WM_R(1e-9), &te, ye), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, guard_y_half, NaN, &te, ye), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, guard_y_half, WM_R(0.0), &te, ye), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_locate(&s, Inf, WM_R(1.0), y, guard_y_half, WM_R(1e-9), &te, ye), WM_ENONFINITE);
    yo[0] = NaN;
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), yo, guard_y_half, WM_R(1e-9), &te, ye), WM_ENONFINITE);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.1), y, guard_y_half, WM_R(1e-9), &te, ye), WM_ENOBRACKET);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.1), y, guard_nan_after, WM_R(1e-9), &te, ye), WM_ENONFINITE);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.1), y, guard_nan_mid, WM_R(1e-9), &te, ye), WM_ENONFINITE);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.1), y, guard_nan, WM_R(1e-9), &te, ye), WM_ENONFINITE);
    c.calls = 0;
    c.fail_at = 1;
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, guard_y_half, WM_R(1e-9), &te, ye), WM_ESINGULAR);
    c.calls = 0;
    c.fail_at = 6; /* the first trial step inside the bracket */
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, guard_y_half, WM_R(1e-9), &te, ye), WM_ESINGULAR);
    c.fail_at = 0;
    /* the root of exp(-t) = 0.5 is ln 2 */
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, guard_y_half, WM_R(1e-9), &te, ye), WM_OK);
    CHECK_NEAR(te, 0.6931471805599453, 5e-3); /* RK4 at h = 0.69: y off by tau^5/120 ~ 1.3e-3 */
    /* a jump just after the step's start is located to the resolution of the offset */
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(1.0), y, guard_step, (wm_real)TOL(1e-300, 1e-44), &te, ye), WM_OK);
    CHECK_NEAR(te, TOL(1e-250, 1e-37), TOL(1e-256, 1e-43));

    SECTION("wm_rk4_advance and integrate statuses");
    CHECK_EQ_INT(wm_rk4_advance(&s, NULL, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, NULL, -1, WM_R(0.0), &which), WM_EINVAL);
    CHECK_EQ_INT(which, -1);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 9, WM_R(0.0), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 1, WM_R(0.0), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, gnull, 1, WM_R(1e-9), NULL), WM_EINVAL);
    s.guard_samples = -1;
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_EDOMAIN);
    s.guard_samples = 1;
    t.lo = NaN;
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_ENONFINITE);
    t = wm_time_make(Inf);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_ENONFINITE);
    t = wm_time_make(WM_R(0.0));
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, NaN, WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_ENONFINITE);
    yo[0] = NaN;
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), yo, NULL, NULL, 0, WM_R(0.0), NULL), WM_ENONFINITE);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), Inf, y, NULL, NULL, 0, WM_R(0.0), NULL), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.0), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(0.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, g1, 1, NaN, NULL), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, g1, 1, WM_R(0.0), NULL), WM_EDOMAIN);
    /* more than WM_RK4_MAX_STEPS steps in one call: refused at once */
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(1e-9), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_EDOMAIN);
    CHECK_NEAR(wm_time_value(t), 0.0, 0.0); /* untouched by any refused call */
    /* the observer stops at the start, the guard is NaN at the start or later */
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, observe_stop_first, NULL, 0, WM_R(0.0), NULL),
                 WM_STOPPED);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, gnan, 1, WM_R(1e-9), NULL), WM_ENONFINITE);
    t = wm_time_make(WM_R(1.0));
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, gnan, 1, WM_R(1e-9), NULL), WM_ENONFINITE);
    t = wm_time_make(WM_R(0.0));
    /* a right-hand side that fails in the second step, and in the event's final state */
    c.calls = 0;
    c.fail_at = 5;
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_ESINGULAR);
    CHECK_NEAR(wm_time_value(t), 0.1, TOL(1e-15, 1e-7)); /* the last good step */
    CHECK_NEAR(y[0], exp(-0.1), TOL(1e-6, 1e-6));
    t = wm_time_make(WM_R(0.0));
    y[0] = WM_R(1.0);
    c.observed = 0;
    c.fail_at = 0;
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(2.0), WM_R(0.1), y, observe_count, g1, 1, WM_R(1e-9), &which), WM_EVENT);
    CHECK_EQ_INT(which, 0);
    CHECK_NEAR(wm_time_value(t), 0.6931471805599453, TOL(1e-6, 1e-5)); /* RK4's error at h = 0.1 */
    /* the observer saw the start, six steps and the event */
    CHECK_EQ_INT(c.observed, 8);
    /* a remainder below the merge fraction is merged into the last step: 10 steps, not 11 */
    t = wm_time_make(WM_R(0.0));
    y[0] = WM_R(1.0);
    c.observed = 0;
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1.00001), WM_R(0.1), y, observe_count, NULL, 0, WM_R(0.0), NULL), WM_OK);
    CHECK_EQ_INT(c.observed, 11);
    CHECK_NEAR(wm_time_value(t), 1.00001, TOL(1e-15, 1e-6));
    /* integrate_guards: NULL, non-finite and empty intervals */
    CHECK_EQ_INT(wm_rk4_integrate_guards(NULL, NaN, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), &te, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_integrate_guards(&s, NaN, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), &te, NULL), WM_ENONFINITE);
    CHECK_EQ_INT(wm_rk4_integrate_guards(&s, WM_R(0.0), Inf, WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), &te, NULL), WM_ENONFINITE);
    CHECK_EQ_INT(wm_rk4_integrate_guards(&s, WM_R(0.0), WM_R(1.0), WM_R(0.1), NULL, NULL, NULL, 0, WM_R(0.0), &te, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_integrate_guards(&s, WM_R(1.0), WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), &te, NULL), WM_EDOMAIN);
    CHECK_EQ_INT(wm_rk4_integrate_guards(NULL, WM_R(1.0), WM_R(0.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL, &which), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(1.0), WM_R(0.1), y, NULL, NULL, WM_R(0.0), &te), WM_OK);
    CHECK_NEAR(te, 1.0, 0.0);
    CHECK_EQ_INT(wm_rk4_integrate(&s, NaN, WM_R(1.0), WM_R(0.1), NULL, NULL, NULL, WM_R(0.0), &te), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(1.0), WM_R(0.0), WM_R(0.1), NULL, NULL, NULL, WM_R(0.0), &te), WM_EINVAL);
    CHECK_EQ_INT(wm_rk4_advance(NULL, &t, WM_R(1.0), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_EINVAL);
    /* a duration shorter than h: one step of that length */
    t = wm_time_make(WM_R(0.0));
    y[0] = WM_R(1.0);
    CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(1e-5), WM_R(0.1), y, NULL, NULL, 0, WM_R(0.0), NULL), WM_OK);
    CHECK_NEAR(wm_time_value(t), 1e-5, TOL(1e-20, 1e-12));
    CHECK_NEAR(y[0], exp(-1e-5), TOL(1e-15, 1e-7));
    {
        /* the right-hand side failing while an event is located, and in the event's final
           state: count the calls of a clean run, then fail at the last step's first stage */
        int total;
        t = wm_time_make(WM_R(0.0));
        y[0] = WM_R(1.0);
        c.calls = 0;
        c.fail_at = 0;
        CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(2.0), WM_R(0.1), y, NULL, g1, 1, WM_R(1e-9), NULL), WM_EVENT);
        total = c.calls;
        t = wm_time_make(WM_R(0.0));
        y[0] = WM_R(1.0);
        c.calls = 0;
        c.fail_at = total - 3; /* the four calls of the winner's final state */
        CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(2.0), WM_R(0.1), y, NULL, g1, 1, WM_R(1e-9), NULL), WM_ESINGULAR);
        t = wm_time_make(WM_R(0.0));
        y[0] = WM_R(1.0);
        c.calls = 0;
        c.fail_at = 7 * 4 + 1 + 4; /* the first trial step inside the crossing's step */
        CHECK_EQ_INT(wm_rk4_advance(&s, &t, WM_R(2.0), WM_R(0.1), y, NULL, g1, 1, WM_R(1e-9), NULL), WM_ESINGULAR);
        c.fail_at = 0;
    }
}

/* ---- walkmech.h: laws' optional outputs and clamps ---- */
static void test_law_edges(void)
{
    wm_walkmech_t w = wm_walkmech_default();
    wm_stiction_t st = {WM_R(1.0), WM_R(0.8), WM_R(0.1), WM_R(0.01)};
    wm_stiction_state ss;
    wm_hunt_crossley_t hc = {WM_R(1e5), WM_R(1.5), WM_R(1e5)};
    wm_pd_t pd = {WM_R(100.0), WM_R(10.0), WM_R(5.0)};
    wm_progressive_t c = w.c2;
    wm_force f;
    SECTION("laws: optional outputs, clamps and saturation");
    CHECK_NEAR(wm_sign_smooth(WM_R(0.0), WM_R(0.0), NULL), 0.0, 0.0); /* the sign at 0 */
    {
        wm_real d = WM_R(1.0);
        CHECK_NEAR(wm_sign_smooth(WM_R(0.0), WM_R(0.0), &d), 0.0, 0.0);
        CHECK_NEAR(d, 0.0, 0.0);
        /* the printed WalkMECH law with a negative damping: a pull is cut to zero */
        CHECK_NEAR(wm_contact_walkmech_normal(WM_R(1e5), WM_R(-1e6), WM_R(-1e-3), WM_R(1.0)).f, 0.0, 0.0);
    }
    CHECK_NEAR(wm_walkmech_c3(&w, WM_R(-0.01), NULL).f, 0.0, 0.0);   /* C3 slack, no energy out */
    CHECK_NEAR(wm_walkmech_c3(&w, WM_R(0.01), NULL).f, 1000.0, TOL(1e-9, 1e-3)); /* k4 x */
    /* Karnopp: slipping at v = 0.005 (inside the stick window) with a holding force sticks */
    ss.mode = WM_SLIP;
    ss.v_prev = WM_R(0.2);
    f = wm_friction_stiction(&st, &ss, WM_R(0.005), WM_R(0.5));
    CHECK_EQ_INT(ss.mode, WM_STICK);
    CHECK_NEAR(f.f, 0.5, 0.0);
    /* slipping fast with a holding force keeps slipping */
    ss.mode = WM_SLIP;
    ss.v_prev = WM_R(0.2);
    f = wm_friction_stiction(&st, &ss, WM_R(0.3), WM_R(0.5));
    CHECK_EQ_INT(ss.mode, WM_SLIP);
    CHECK_NEAR(f.f, 0.8 + 0.1 * 0.3, TOL(1e-12, 1e-6));
    /* Hunt-Crossley separating fast: the force would pull, so it is zero */
    f = wm_contact_hunt_crossley(&hc, WM_R(1e-3), WM_R(-20.0));
    CHECK_NEAR(f.f, 0.0, 0.0);
    /* PD saturating at tau_max = 5 N m both ways, and without a limit */
    CHECK_NEAR(wm_pd_torque(&pd, WM_R(1.0), WM_R(0.0), WM_R(0.0), WM_R(0.0)).f, 5.0, 0.0);
    CHECK_NEAR(wm_pd_torque(&pd, WM_R(-1.0), WM_R(0.0), WM_R(0.0), WM_R(0.0)).f, -5.0, 0.0);
    CHECK_NEAR(wm_pd_torque(&pd, WM_R(0.01), WM_R(0.0), WM_R(0.0), WM_R(0.0)).f, 1.0, TOL(1e-12, 1e-6));
    pd.tau_max = WM_R(0.0);
    CHECK_NEAR(wm_pd_torque(&pd, WM_R(1.0), WM_R(0.0), WM_R(0.0), WM_R(0.0)).f, 100.0, 0.0);
    /* an unchecked stage count below 1 reads as one stage */
    c.n_stages = -3;
    CHECK_NEAR(wm_spring_progressive(&c, WM_R(0.05)).f, 10e3 * 0.05, TOL(1e-9, 1e-3));
    CHECK_NEAR(wm_clamp(NaN, WM_R(0.0), WM_R(1.0)) != wm_clamp(NaN, WM_R(0.0), WM_R(1.0)), 1.0, 0.0);
}

/* ---- prosthesis.h ---- */
static wm_leg_t leg2(void)
{
    wm_leg_t leg;
    memset(&leg, 0, sizeof leg);
    leg.n = 2;
    leg.gravity = WM_R(9.81);
    leg.seg[0].mass = WM_R(8.0);
    leg.seg[0].inertia = WM_R(0.15);
    leg.seg[0].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
    leg.seg[0].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.45));
    leg.seg[1].mass = WM_R(3.5);
    leg.seg[1].inertia = WM_R(0.05);
    leg.seg[1].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
    leg.seg[1].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.45));
    return leg;
}

static void test_leg_statuses(void)
{
    wm_leg_t leg = leg2(), bad;
    wm_hip_t hip, hn;
    wm_real q[2] = {WM_R(0.3), WM_R(0.1)}, qd[2] = {WM_R(1.0), WM_R(-1.0)}, qdd[4] = {0}, Q[4] = {0};
    wm_real qn[2], Qo[4], big[2] = {HUGE_R, HUGE_R};
    wm_vec2 J[WM_LEG_MAX_SEGMENTS];
    const int presc[2] = {1, 0};
    int i;
    hip.p = wm_vec2_make(WM_R(0.0), WM_R(1.0));
    hip.v = hip.a = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    SECTION("leg dynamics statuses");
    CHECK_EQ_INT(wm_leg_inverse_dynamics(NULL, &hip, q, qd, qdd, Q), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, NULL, q, qd, qdd, Q), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, &hip, NULL, qd, qdd, Q), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, &hip, q, NULL, qdd, Q), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, &hip, q, qd, NULL, Q), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, &hip, q, qd, qdd, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_forward_dynamics(NULL, &hip, q, qd, Q, NULL, qdd, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, NULL, q, qd, Q, NULL, qdd, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, NULL, qd, Q, NULL, qdd, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, NULL, Q, NULL, qdd, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, NULL, NULL, qdd, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, NULL, NULL), WM_EINVAL);
    bad = leg;
    bad.n = 0;
    CHECK_EQ_INT(wm_leg_inverse_dynamics(&bad, &hip, q, qd, qdd, Q), WM_EDOMAIN);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&bad, &hip, q, qd, Q, NULL, qdd, NULL), WM_EDOMAIN);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&bad, WM_R(50.0), q, qd, Q, qdd), WM_EDOMAIN);
    bad.n = 5;
    CHECK_EQ_INT(wm_leg_inverse_dynamics(&bad, &hip, q, qd, qdd, Q), WM_EDOMAIN);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&bad, &hip, q, qd, Q, NULL, qdd, NULL), WM_EDOMAIN);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&bad, WM_R(50.0), q, qd, Q, qdd), WM_EDOMAIN);
    /* each hip field and each coordinate NaN */
    for (i = 0; i < 6; ++i) {
        hn = hip;
        ((wm_real *)&hn)[i] = NaN;
        CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, &hn, q, qd, qdd, Q), WM_ENONFINITE);
    }
    qn[0] = q[0];
    qn[1] = NaN;
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, qn, qd, Q, NULL, qdd, NULL), WM_ENONFINITE);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qn, Q, NULL, qdd, NULL), WM_ENONFINITE);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, WM_R(50.0), qn, qd, Q, qdd), WM_ENONFINITE);
    Q[1] = NaN;
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd, NULL), WM_ENONFINITE);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, WM_R(50.0), q, qd, Q, qdd), WM_ENONFINITE);
    Q[1] = WM_R(0.0);
    qdd[0] = NaN; /* a prescribed acceleration */
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, presc, qdd, Qo), WM_ENONFINITE);
    qdd[0] = WM_R(0.0);
    /* finite rates so large that the results overflow */
    CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, &hip, q, big, qdd, Qo), WM_ERANGE);
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, big, Q, NULL, qdd, NULL), WM_ERANGE);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, WM_R(50.0), q, big, Q, qdd), WM_ERANGE);
    /* a prescribed coordinate whose acceleration is huge: the holding force overflows */
    qdd[0] = HUGE_R;
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, presc, qdd, Qo), WM_ERANGE);
    qdd[0] = WM_R(0.0);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(NULL, WM_R(50.0), q, qd, Q, qdd), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, WM_R(-1.0), q, qd, Q, qdd), WM_EDOMAIN);
    bad = leg;
    bad.seg[1].mass = bad.seg[1].inertia = WM_R(0.0);
    bad.seg[1].com = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&bad, WM_R(0.0), q, qd, Q, qdd), WM_ESINGULAR);
    /* the same massless shank as the one free coordinate under a prescribed thigh */
    CHECK_EQ_INT(wm_leg_forward_dynamics(&bad, &hip, q, qd, Q, presc, qdd, NULL), WM_ESINGULAR);
    /* both coordinates prescribed with huge accelerations: no free block, the holding forces
       overflow */
    {
        const int both[2] = {1, 1};
        wm_real qh[2];
        qh[0] = qh[1] = HUGE_R;
        CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, both, qh, Qo), WM_ERANGE);
    }
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd, Qo), WM_OK);
    CHECK_NEAR(Qo[0] + Qo[1], (double)Q[0] + (double)Q[1], 0.0); /* all free: returned as given */
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, WM_R(50.0), NULL, qd, Q, qdd), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, WM_R(50.0), q, NULL, Q, qdd), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, WM_R(50.0), q, qd, NULL, qdd), WM_EINVAL);
    CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, WM_R(50.0), q, qd, Q, NULL), WM_EINVAL);
    /* with the thigh prescribed, the free block solves for the shank alone */
    CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, presc, qdd, Qo), WM_OK);
    CHECK_NEAR(Qo[1], 0.0, 0.0); /* the free coordinate's generalised force is returned as given */
    SECTION("leg kinematics at unchecked indices");
    {
        wm_vec2 v, pt = wm_leg_point(&leg, &hip, q, qd, -1, wm_vec2_make(WM_R(1.0), WM_R(1.0)), &v);
        wm_real Qf[6] = {0};
        CHECK_NEAR(pt.x - hip.p.x + pt.z - hip.p.z + v.x - hip.v.x, 0.0, 0.0); /* the hip itself */
        pt = wm_leg_point(&leg, &hip, q, NULL, -1, wm_vec2_make(WM_R(1.0), WM_R(1.0)), NULL);
        CHECK_NEAR(pt.x - hip.p.x, 0.0, 0.0);
        wm_leg_point_jacobian(&leg, q, -1, wm_vec2_make(WM_R(0.0), WM_R(0.0)), J);
        CHECK_NEAR(J[0].x + J[0].z, 0.0, 0.0);
        wm_leg_add_point_force(&leg, q, -1, wm_vec2_make(WM_R(0.0), WM_R(0.0)), wm_vec2_make(WM_R(1.0), WM_R(0.0)), Qf);
        CHECK_NEAR(Qf[0], 0.0, 0.0);
        /* the floating leg's force at a segment index below and past the chain */
        wm_leg_floating_add_point_force(&leg, q, -3, wm_vec2_make(WM_R(0.0), WM_R(0.0)), wm_vec2_make(WM_R(1.0), WM_R(2.0)), Qf);
        CHECK_NEAR(Qf[0], 1.0, 0.0);
        CHECK_NEAR(Qf[1], 2.0, 0.0);
        wm_leg_floating_add_point_force(&leg, q, 9, wm_vec2_make(WM_R(0.0), WM_R(0.0)), wm_vec2_make(WM_R(1.0), WM_R(2.0)), Qf);
        CHECK_NEAR(Qf[0], 2.0, 0.0);
        bad = leg;
        bad.n = 0; /* nothing to push on, nothing to move */
        wm_leg_floating_add_point_force(&bad, q, 0, wm_vec2_make(WM_R(0.0), WM_R(0.0)), wm_vec2_make(WM_R(1.0), WM_R(2.0)), Qf);
        CHECK_NEAR(Qf[0], 2.0, 0.0);
        wm_leg_point_jacobian(&bad, q, 0, wm_vec2_make(WM_R(0.0), WM_R(0.0)), J);
        wm_leg_add_point_force(&bad, q, 0, wm_vec2_make(WM_R(0.0), WM_R(0.0)), wm_vec2_make(WM_R(1.0), WM_R(0.0)), Qf);
        {
            wm_real M1[9];
            wm_leg_floating_mass_matrix(&bad, WM_R(0.0), q, M1); /* a massless lone hip */
            CHECK_NEAR(M1[0] + M1[4], 0.0, 0.0);
            wm_leg_floating_mass_matrix(&bad, WM_R(5.0), q, M1);
            CHECK_NEAR(M1[0], 5.0, 0.0);
        }
    }
    bad = leg;
    bad.n = -2;
    CHECK_NEAR(wm_leg_energy(&bad, &hip, q, qd), 0.0, 0.0); /* no segment */
    wm_leg_point_jacobian(&leg, q, 5, wm_vec2_make(WM_R(0.0), WM_R(0.0)), J);
    CHECK_NEAR(J[2].x + J[2].z + J[3].x, 0.0, 0.0);
    for (i = 0; i < 4; ++i) Q[i] = WM_R(0.0);
    wm_leg_add_point_force(&leg, q, 7, wm_vec2_make(WM_R(0.0), WM_R(0.0)), wm_vec2_make(WM_R(1.0), WM_R(0.0)), Q);
    CHECK_NEAR(Q[2], 0.0, 0.0);
    {
        wm_real dl;
        /* coincident points: zero length and no moment arm */
        CHECK_NEAR(wm_two_point_length(wm_vec2_make(WM_R(0.0), WM_R(0.0)), wm_vec2_make(WM_R(0.0), WM_R(0.0)),
                                       WM_R(0.3), &dl), 0.0, 0.0);
        CHECK_NEAR(dl, 0.0, 0.0);
        CHECK_NEAR(wm_two_point_length(wm_vec2_make(WM_R(0.0), WM_R(0.0)), wm_vec2_make(WM_R(3.0), WM_R(4.0)),
                                       WM_R(0.3), NULL), 5.0, TOL(1e-15, 1e-6));
    }
}

static void test_knee_profile_edges(void)
{
    wm_limit_t lim;
    wm_atk_t atk = wm_atk_default((wm_atk_spring)7); /* out of range: the middle spring */
    wm_stiction_state st = {WM_SLIP, WM_R(0.0)};
    const wm_real kt[3] = {WM_R(0.0), WM_R(1.0), WM_R(2.0)}, ky[3] = {WM_R(0.0), WM_R(1.0), WM_R(0.0)};
    wm_real yd = WM_R(1.0), ydd = WM_R(1.0), v;
    wm_profile_t p;
    int k;
    SECTION("limits, presets, knees");
    lim = wm_limit_preset_get((wm_limit_preset)42);
    CHECK(!lim.has_lo && !lim.has_hi);
    CHECK_NEAR(wm_limit_torque(&lim, WM_R(9.0), WM_R(0.0)).f, 0.0, 0.0);
    for (k = 0; k <= 4; ++k) {
        lim = wm_limit_preset_get((wm_limit_preset)k);
        CHECK_EQ_INT(wm_limit_check(&lim), WM_OK);
    }
    lim = wm_limit_preset_get(WM_LIMIT_SEED004_ANKLE);
    lim.has_hi = 0; /* only the lower stop is there */
    CHECK_NEAR(wm_limit_torque(&lim, WM_R(1.0), WM_R(0.0)).f, 0.0, 0.0);
    lim.has_lo = 0;
    lim.has_hi = 1;
    CHECK_NEAR(wm_limit_torque(&lim, WM_R(-1.0), WM_R(0.0)).f, 0.0, 0.0);
    CHECK_NEAR(atk.assist.k, 11e3, 0.0);
    /* only a lower stop: lo above hi is no contradiction then */
    lim = wm_limit_preset_get(WM_LIMIT_SEED004_KNEE_FLEXION);
    lim.hi = WM_R(-1.0);
    CHECK_EQ_INT(wm_limit_check(&lim), WM_OK);
    lim.has_lo = 0; /* and only an upper one */
    lim.has_hi = 1;
    CHECK_EQ_INT(wm_limit_check(&lim), WM_OK);
    atk.profile.a0 = WM_R(-1.0); /* a profile below zero is read as no friction */
    CHECK_NEAR(wm_atk_torque(&atk, &st, WM_R(0.5), WM_R(1.0), WM_R(0.0)).tau_profile, 0.0, 0.0);
    SECTION("profiles: statuses and held ends");
    p.t = kt;
    p.y = ky;
    p.n = 3;
    p.mode = WM_PROFILE_CATMULL_ROM;
    p.periodic = 0;
    CHECK_EQ_INT(wm_profile_check(NULL), WM_EINVAL);
    p.t = NULL;
    CHECK_EQ_INT(wm_profile_check(&p), WM_EINVAL);
    p.t = kt;
    p.y = NULL;
    CHECK_EQ_INT(wm_profile_check(&p), WM_EINVAL);
    p.y = ky;
    p.mode = WM_PROFILE_SMOOTHSTEP;
    CHECK_EQ_INT(wm_profile_check(&p), WM_OK);
    p.mode = (wm_profile_mode)9;
    CHECK_EQ_INT(wm_profile_check(&p), WM_EDOMAIN);
    p.mode = WM_PROFILE_CATMULL_ROM;
    {
        const wm_real tn[3] = {WM_R(0.0), NaN, WM_R(2.0)}, far[2] = {-HUGE_R, HUGE_R};
        const wm_real yn[3] = {WM_R(0.0), Inf, WM_R(0.0)};
        p.t = tn;
        CHECK_EQ_INT(wm_profile_check(&p), WM_ENONFINITE);
        p.t = kt;
        p.y = yn;
        CHECK_EQ_INT(wm_profile_check(&p), WM_ENONFINITE);
        p.y = ky;
        p.periodic = 1; /* closes: y[2] == y[0] */
        CHECK_EQ_INT(wm_profile_check(&p), WM_OK);
        p.periodic = 0;
        p.t = far; /* a span that overflows */
        p.n = 2;
        CHECK_EQ_INT(wm_profile_check(&p), WM_ERANGE);
        p.t = kt;
        p.n = 3;
    }
    /* the open ends hold their values, rates zero, without optional outputs too */
    CHECK_NEAR(wm_profile_eval(&p, WM_R(-1.0), &yd, &ydd), 0.0, 0.0);
    CHECK_NEAR(yd + ydd, 0.0, 0.0);
    CHECK_NEAR(wm_profile_eval(&p, WM_R(5.0), NULL, NULL), 0.0, 0.0);
    /* Catmull-Rom's one-sided end slope at the last keyframe: (0 - 1)/1 */
    /* on [1, 2]: slopes 0 at 1 (centred) and -1 at 2, so at s = 1/2 the Hermite basis gives
       0.5 y0 + 0.125 m0 + 0.5 y1 - 0.125 m1 = 0.5 + 0.125 = 0.625 */
    v = wm_profile_eval(&p, WM_R(1.5), &yd, NULL);
    CHECK_NEAR(v, 0.625, TOL(1e-12, 1e-6));
    p.mode = WM_PROFILE_LINEAR;
    CHECK_NEAR(wm_profile_eval(&p, WM_R(0.5), NULL, &ydd), 0.5, TOL(1e-15, 1e-7));
    CHECK_NEAR(ydd, 0.0, 0.0);
    /* periodic: a time just below one period past the end wraps into the first segment */
    p.periodic = 1;
    CHECK_NEAR(wm_profile_eval(&p, WM_R(-2.0), NULL, NULL), 0.0, TOL(1e-12, 1e-6));
    CHECK_NEAR(wm_profile_eval(&p, WM_R(2.0), NULL, NULL), 0.0, TOL(1e-12, 1e-6));
    CHECK_NEAR(wm_profile_eval(&p, WM_R(3.0), NULL, NULL), 1.0, TOL(1e-12, 1e-6));
    {
        /* just below the first keyframe of a shifted period: wrapped, it rounds onto the last
           keyframe, which is read as the first (the same value) */
        const wm_real t3[3] = {WM_R(0.1), WM_R(1.1), WM_R(2.1)};
        p.t = t3;
        CHECK_NEAR(wm_profile_eval(&p, TOL(nextafter(0.1, 0.0), nextafterf(0.1f, 0.0f)), NULL, NULL), 0.0,
                   TOL(1e-12, 1e-6));
        p.t = kt;
    }
}

static void test_metric_statuses(void)
{
    wm_real a[6] = {WM_R(1.0), WM_R(2.0), WM_R(3.0), WM_R(2.0), WM_R(1.0), WM_R(0.0)};
    wm_real b[6] = {WM_R(0.0)}, t[6], out[6], r;
    wm_fourier_t fo;
    wm_error_stats es;
    wm_cyclogram cy;
    wm_gait_timing tm;
    wm_impulses im;
    wm_gait_cost_weights w = {WM_R(1.0), WM_R(1.0), WM_R(1.0), WM_R(1.0), WM_R(1.0)};
    wm_gait_cost_terms c = {WM_R(1.0), WM_R(1.2), WM_R(1.2), WM_R(0.0), WM_R(10.0), WM_R(10.0), WM_R(0.0)};
    int i, idx[4];
    for (i = 0; i < 6; ++i) t[i] = WM_R(0.1) * (wm_real)i;
    SECTION("Fourier fit statuses");
    CHECK_EQ_INT(wm_fourier_fit(NULL, 6, WM_R(1.0), 2, &fo), WM_EINVAL);
    CHECK_EQ_INT(wm_fourier_fit(a, 6, WM_R(1.0), 2, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_fourier_fit(a, 6, WM_R(1.0), -1, &fo), WM_EDOMAIN);
    CHECK_EQ_INT(wm_fourier_fit(a, 6, WM_R(1.0), 9, &fo), WM_EDOMAIN);
    CHECK_EQ_INT(wm_fourier_fit(a, 4, WM_R(1.0), 2, &fo), WM_EDOMAIN);
    CHECK_EQ_INT(wm_fourier_fit(a, 6, NaN, 2, &fo), WM_EDOMAIN);
    CHECK_EQ_INT(wm_fourier_fit(a, 6, WM_R(-1.0), 2, &fo), WM_EDOMAIN);
    b[3] = NaN;
    CHECK_EQ_INT(wm_fourier_fit(b, 6, WM_R(1.0), 2, &fo), WM_ENONFINITE);
    b[3] = WM_R(0.0);
    for (i = 0; i < 6; ++i) b[i] = HUGE_R; /* the sums overflow */
    CHECK_EQ_INT(wm_fourier_fit(b, 6, WM_R(1.0), 2, &fo), WM_ERANGE);
    for (i = 0; i < 6; ++i) b[i] = WM_R(0.0);
    /* the Nyquist harmonic of 6 samples (k = 3): the cosine sum counts once */
    for (i = 0; i < 6; ++i) b[i] = (i % 2) ? WM_R(-1.0) : WM_R(1.0);
    CHECK_EQ_INT(wm_fourier_fit(b, 7 - 1, WM_R(1.0), 2, &fo), WM_OK);
    CHECK_NEAR(fo.a0, 0.0, TOL(1e-15, 1e-7));
    SECTION("gait metric statuses");
    CHECK_EQ_INT(wm_gait_error(NULL, a, 6, &es), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_error(a, NULL, 6, &es), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_error(a, a, 6, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_error(a, a, 0, &es), WM_EDOMAIN);
    b[0] = NaN;
    CHECK_EQ_INT(wm_gait_error(a, b, 6, &es), WM_ENONFINITE);
    b[0] = HUGE_R; /* e^2 overflows */
    CHECK_EQ_INT(wm_gait_error(a, b, 6, &es), WM_ERANGE);
    b[0] = (wm_real)TOL(1e200, 1e30); /* e^2 overflows, the mean |e| does not */
    CHECK_EQ_INT(wm_gait_error(a, b, 6, &es), WM_ERANGE);
    b[0] = b[1] = -HUGE_R; /* the sum of |e| overflows too */
    CHECK_EQ_INT(wm_gait_error(a, b, 6, &es), WM_ERANGE);
    b[0] = b[1] = WM_R(0.0);
    CHECK_EQ_INT(wm_gait_si(WM_R(1.0), WM_R(2.0), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_si(NaN, WM_R(2.0), &r), WM_ENONFINITE);
    CHECK_EQ_INT(wm_gait_asi(WM_R(1.0), Inf, &r), WM_ENONFINITE);
    CHECK_EQ_INT(wm_gait_asi(WM_R(1.0), WM_R(-1.0), &r), WM_ESINGULAR);
    CHECK_EQ_INT(wm_gait_si(HUGE_R, -HUGE_R * WM_R(0.5), &r), WM_ERANGE);
    CHECK_EQ_INT(wm_gait_resample(t, a, 6, WM_R(0.0), WM_R(0.5), NULL, 6), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_resample(t, a, 1, WM_R(0.0), WM_R(0.5), out, 6), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_resample(t, a, 6, WM_R(0.0), WM_R(0.5), out, 1), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_resample(t, a, 6, NaN, WM_R(0.5), out, 6), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_resample(t, a, 6, WM_R(0.0), Inf, out, 6), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_resample(t, a, 6, WM_R(0.3), WM_R(0.2), out, 6), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_resample(t, a, 6, WM_R(-0.1), WM_R(0.2), out, 6), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_resample(t, a, 6, WM_R(0.0), WM_R(0.6), out, 6), WM_EDOMAIN);
    {
        wm_real tt[3] = {WM_R(0.0), WM_R(1e-300 > 0 ? 1.0 : 1.0), WM_R(2.0)}, yy[3] = {WM_R(0.0), HUGE_R, -HUGE_R};
        CHECK_EQ_INT(wm_gait_resample(tt, yy, 3, WM_R(0.0), WM_R(2.0), out, 6), WM_ERANGE);
    }
    CHECK_EQ_INT(wm_gait_heel_strikes(NULL, 6, WM_R(0.5), idx, 4), 0);
    CHECK_EQ_INT(wm_gait_toe_offs(a, 6, WM_R(1.5), NULL, 4), 0);
    CHECK_EQ_INT(wm_gait_heel_strikes(a, 6, WM_R(1.5), idx, 0), 0); /* no room */
    CHECK_EQ_INT(wm_gait_zeni_toe_off(NULL, a, 0, 3), -1);
    CHECK_EQ_INT(wm_gait_zeni_toe_off(a, a, -1, 3), -1);
    CHECK_EQ_INT(wm_gait_zeni_toe_off(a, a, 3, 2), -1);
    CHECK_NEAR(wm_gait_peak(a, -1, 3), 0.0, 0.0);
    CHECK_EQ_INT(wm_gait_cadence(NULL, 3, &r), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_cadence(t, 3, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_cadence(t, 1, &r), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_cadence(a + 4, 2, &r), WM_EDOMAIN); /* times that go back */
    {
        wm_real tb[2] = {NaN, WM_R(1.0)}, td[2] = {WM_R(0.0), (wm_real)TOL(4.9e-324, 1.4e-45)};
        CHECK_EQ_INT(wm_gait_cadence(tb, 2, &r), WM_ENONFINITE);
        CHECK_EQ_INT(wm_gait_cadence(td, 2, &r), WM_ERANGE);
    }
    CHECK_EQ_INT(wm_gait_cyclogram(NULL, a, 6, &cy), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_cyclogram(a, NULL, 6, &cy), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_cyclogram(a, a, 6, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_cyclogram(a, a, 2, &cy), WM_EDOMAIN);
    b[0] = NaN;
    CHECK_EQ_INT(wm_gait_cyclogram(a, b, 6, &cy), WM_ENONFINITE);
    b[0] = WM_R(0.0);
    {
        /* a finite area with an overflowing perimeter */
        const wm_real hx[3] = {HUGE_R, -HUGE_R, WM_R(0.0)}, kz[3] = {WM_R(0.0), WM_R(0.0), WM_R(0.0)};
        CHECK_EQ_INT(wm_gait_cyclogram(hx, kz, 3, &cy), WM_ENONFINITE);
    }
    {
        /* two strides of one leg, the other leg half a stride later */
        wm_real hs[3] = {WM_R(0.0), WM_R(1.0), WM_R(2.0)}, to[3] = {WM_R(0.6), WM_R(1.6), WM_R(2.6)};
        wm_real ohs[3] = {WM_R(0.5), WM_R(1.5), WM_R(2.5)}, oto[3] = {WM_R(0.1), WM_R(1.1), WM_R(2.1)};
        wm_real late[3] = {WM_R(5.0), WM_R(6.0), WM_R(7.0)};
        CHECK_EQ_INT(wm_gait_timing_compute(NULL, 3, to, 3, ohs, 3, oto, 3, &tm), WM_EINVAL);
        CHECK_EQ_INT(wm_gait_timing_compute(hs, 3, NULL, 3, ohs, 3, oto, 3, &tm), WM_EINVAL);
        CHECK_EQ_INT(wm_gait_timing_compute(hs, 3, to, 3, ohs, 3, oto, 3, NULL), WM_EINVAL);
        CHECK_EQ_INT(wm_gait_timing_compute(hs, 1, to, 3, ohs, 3, oto, 3, &tm), WM_EDOMAIN);
        CHECK_EQ_INT(wm_gait_timing_compute(hs, 3, late, 3, ohs, 3, oto, 3, &tm), WM_EDOMAIN);
        CHECK_EQ_INT(wm_gait_timing_compute(hs, 3, to, 3, late, 3, late, 3, &tm), WM_OK);
        CHECK_NEAR(tm.step, 0.0, 0.0); /* no other heel strike inside a stride */
        CHECK_NEAR(tm.double_stance, 0.0, 0.0);
        CHECK_EQ_INT(wm_gait_timing_compute(hs, 3, to, 3, NULL, 3, NULL, 3, &tm), WM_OK);
        CHECK_NEAR(tm.stance, 0.6, TOL(1e-15, 1e-7));
        {
            wm_real early[1] = {WM_R(-1.0)}; /* no toe-off after any heel strike */
            CHECK_EQ_INT(wm_gait_timing_compute(hs, 3, early, 1, ohs, 3, oto, 3, &tm), WM_EDOMAIN);
        }
        CHECK_EQ_INT(wm_gait_timing_compute(hs, 3, to, 3, ohs, 3, oto, 3, &tm), WM_OK);
        CHECK_NEAR(tm.step, 0.5, TOL(1e-15, 1e-7));
        CHECK_NEAR(tm.double_stance, 0.1, TOL(1e-15, 1e-7));
    }
    CHECK_EQ_INT(wm_gait_impulses(NULL, a, a, 0, 5, WM_R(70.0), &im), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_impulses(t, NULL, a, 0, 5, WM_R(70.0), &im), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_impulses(t, a, NULL, 0, 5, WM_R(70.0), &im), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_impulses(t, a, a, 0, 5, WM_R(70.0), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_impulses(t, a, a, -1, 5, WM_R(70.0), &im), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_impulses(t, a, a, 3, 3, WM_R(70.0), &im), WM_EDOMAIN);
    CHECK_EQ_INT(wm_gait_impulses(t, a, a, 0, 5, WM_R(0.0), &im), WM_EDOMAIN);
    b[2] = NaN;
    CHECK_EQ_INT(wm_gait_impulses(t, a, b, 0, 5, WM_R(70.0), &im), WM_ENONFINITE);
    CHECK_EQ_INT(wm_gait_impulses(t, b, a, 0, 5, WM_R(70.0), &im), WM_ENONFINITE); /* NaN in fx */
    CHECK_EQ_INT(wm_gait_impulses(b, a, a, 0, 5, WM_R(70.0), &im), WM_ENONFINITE); /* and in t */
    {
        wm_real fh[6];
        for (i = 0; i < 6; ++i) fh[i] = HUGE_R; /* each trapezoid's sum overflows */
        CHECK_EQ_INT(wm_gait_impulses(t, fh, a, 0, 5, WM_R(70.0), &im), WM_ERANGE);
    }
    b[2] = WM_R(0.0);
    CHECK_EQ_INT(wm_gait_cost_of_transport(WM_R(1.0), WM_R(1.0), WM_R(1.0), WM_R(0.0), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_cost_of_transport(NaN, WM_R(1.0), WM_R(1.0), WM_R(0.0), &r), WM_ENONFINITE);
    CHECK_EQ_INT(wm_gait_cost_of_transport(WM_R(1.0), Inf, WM_R(1.0), WM_R(0.0), &r), WM_ENONFINITE);
    CHECK_EQ_INT(wm_gait_cost_of_transport(WM_R(1.0), WM_R(1.0), NaN, WM_R(0.0), &r), WM_ENONFINITE);
    CHECK_EQ_INT(wm_gait_cost_of_transport(WM_R(1.0), WM_R(1.0), WM_R(0.0), WM_R(0.0), &r), WM_ESINGULAR);
    CHECK_EQ_INT(wm_gait_cost_of_transport(WM_R(1.0), WM_R(0.0), WM_R(1.0), WM_R(0.0), &r), WM_ESINGULAR);
    CHECK_EQ_INT(wm_gait_cost(&w, &c, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_cost(&w, NULL, &r), WM_EINVAL);
    CHECK_EQ_INT(wm_gait_cost(NULL, &c, &r), WM_EINVAL);
    for (i = 0; i < 7; ++i) {
        wm_gait_cost_terms cn = c;
        ((wm_real *)&cn)[i] = NaN;
        CHECK_EQ_INT(wm_gait_cost(&w, &cn, &r), WM_ENONFINITE);
    }
    c.t_end = WM_R(0.0);
    CHECK_EQ_INT(wm_gait_cost(&w, &c, &r), WM_ESINGULAR);
    c.t_end = WM_R(10.0);
    c.cot = HUGE_R;
    c.stop_torque_sum = HUGE_R;
    CHECK_EQ_INT(wm_gait_cost(&w, &c, &r), WM_ERANGE);
}

static void test_misc_statuses(void)
{
    wm_body_t b = {WM_R(3.0), WM_R(0.05), WM_R(0.2)}, z;
    wm_real w, h[3];
    wm_rng r;
    wm_vec3 c1, c2, o = wm_vec3_make(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    SECTION("pendulum, segment distance, terrain");
    CHECK_EQ_INT(wm_pendulum_frequency(NULL, WM_R(9.81), &w), WM_EINVAL);
    CHECK_EQ_INT(wm_pendulum_frequency(&b, WM_R(9.81), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_pendulum_frequency(&b, NaN, &w), WM_ENONFINITE);
    z = b;
    z.mass = NaN;
    CHECK_EQ_INT(wm_pendulum_frequency(&z, WM_R(9.81), &w), WM_ENONFINITE);
    z = b;
    z.inertia = NaN;
    CHECK_EQ_INT(wm_pendulum_frequency(&z, WM_R(9.81), &w), WM_ENONFINITE);
    z = b;
    z.d = Inf;
    CHECK_EQ_INT(wm_pendulum_frequency(&z, WM_R(9.81), &w), WM_ENONFINITE);
    z = b;
    z.inertia = WM_R(0.0);
    CHECK_EQ_INT(wm_pendulum_frequency(&z, WM_R(9.81), &w), WM_EDOMAIN);
    CHECK_EQ_INT(wm_pendulum_frequency(&b, WM_R(-9.81), &w), WM_EDOMAIN); /* hangs above its pivot */
    z = wm_pendulum_combine(NULL, 3);
    CHECK_NEAR(z.mass + z.d + z.inertia, 0.0, 0.0);
    /* parallel segments, each end nearest in turn */
    CHECK_NEAR(wm_segment_distance(wm_vec3_make(WM_R(0.0), WM_R(0.0), WM_R(0.0)), wm_vec3_make(WM_R(1.0), WM_R(0.0), WM_R(0.0)),
                                   wm_vec3_make(WM_R(3.0), WM_R(1.0), WM_R(0.0)), wm_vec3_make(WM_R(2.0), WM_R(1.0), WM_R(0.0)), &c1, &c2),
               sqrt(2.0), TOL(1e-15, 1e-6));
    CHECK_NEAR(wm_segment_distance(wm_vec3_make(WM_R(2.0), WM_R(0.0), WM_R(0.0)), wm_vec3_make(WM_R(-1.0), WM_R(0.0), WM_R(0.0)),
                                   wm_vec3_make(WM_R(3.0), WM_R(1.0), WM_R(0.0)), wm_vec3_make(WM_R(2.5), WM_R(1.0), WM_R(0.0)), NULL, NULL),
               sqrt(1.25), TOL(1e-15, 1e-6)); /* (2, 0, 0) to (2.5, 1, 0) */
    /* parallel with the second segment inside the first's span: its end points are nearest */
    CHECK_NEAR(wm_segment_distance(o, wm_vec3_make(WM_R(10.0), WM_R(0.0), WM_R(0.0)), wm_vec3_make(WM_R(4.0), WM_R(1.0), WM_R(0.0)),
                                   wm_vec3_make(WM_R(5.0), WM_R(1.0), WM_R(0.0)), &c1, &c2),
               1.0, TOL(1e-15, 1e-6));
    CHECK_NEAR(c1.x, 4.0, TOL(1e-15, 1e-6));
    /* degenerate segments (points) */
    CHECK_NEAR(wm_segment_distance(o, o, wm_vec3_make(WM_R(0.0), WM_R(3.0), WM_R(4.0)), wm_vec3_make(WM_R(0.0), WM_R(3.0), WM_R(4.0)), NULL, NULL),
               5.0, TOL(1e-15, 1e-6));
    r = wm_rng_seed(0);
    CHECK_EQ_INT(r.state == 0x9E3779B9ul, 1);
    CHECK_EQ_INT(wm_terrain_rough(1, 3, WM_R(0.01), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_terrain_rough(1, 0, WM_R(0.01), h), WM_EDOMAIN);
    CHECK_EQ_INT(wm_terrain_rough(1, 3, NaN, h), WM_EDOMAIN);
    CHECK_EQ_INT(wm_terrain_rough(1, 3, WM_R(-0.01), h), WM_EDOMAIN);
    CHECK_EQ_INT(wm_terrain_rough(1, 3, WM_R(0.0), h), WM_OK); /* flat */
    CHECK_NEAR(h[0] + h[1] + h[2], 0.0, 0.0);
    CHECK_NEAR(wm_terrain_height(NULL, 3, WM_R(10.0), WM_R(1.0), WM_R(11.0)), 0.0, 0.0);
    CHECK_NEAR(wm_terrain_height(h, 0, WM_R(10.0), WM_R(1.0), WM_R(11.0)), 0.0, 0.0);
    CHECK_NEAR(wm_terrain_height(h, 3, WM_R(10.0), WM_R(0.0), WM_R(11.0)), 0.0, 0.0);
    CHECK_NEAR(wm_terrain_height(h, 3, WM_R(10.0), WM_R(1.0), WM_R(14.0)), 0.0, 0.0); /* past the tiles */
}

static void wl_input(void *ctx, wm_real t, wm_real *thigh, wm_real *rate, wm_vec2 *f)
{
    const wm_real *u = (const wm_real *)ctx;
    (void)t;
    *thigh = u[0];
    *rate = u[1];
    *f = wm_vec2_make(u[2], u[3]);
}

static void test_walkmech_leg_statuses(void)
{
    wm_walkmech_leg_t m = wm_walkmech_leg_default();
    wm_walkmech_sim sim;
    wm_walkmech_leg_out o;
    wm_real y[WM_WL_N], dy[WM_WL_N], u[4] = {WM_R(0.2), WM_R(0.0), WM_R(0.0), WM_R(600.0)};
    int i;
    SECTION("WalkMECH leg evaluation statuses");
    memset(&sim, 0, sizeof sim);
    sim.model = &m;
    sim.input = wl_input;
    sim.input_ctx = u;
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    y[WM_WL_Z] = WM_R(0.95);
    y[WM_WL_SLIDER] = WM_R(0.2); /* past the front bound: the rail stop pushes back */
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, NULL, &o), WM_OK);
    CHECK(o.slider_u_rate < WM_R(0.0));
    y[WM_WL_SLIDER] = WM_R(-0.2); /* past the back bound */
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, NULL, &o), WM_OK);
    CHECK(o.slider_u_rate > WM_R(0.0));
    y[WM_WL_SLIDER] = WM_R(0.0);
    y[WM_WL_VX] = NaN;
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_ENONFINITE);
    y[WM_WL_VX] = HUGE_R; /* a finite hip speed whose power against the sound leg overflows */
    u[2] = WM_R(2.0);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, &o), WM_ERANGE);
    y[WM_WL_VX] = WM_R(0.0);
    /* a finite hip torque times a finite thigh rate that overflows (found by fuzzing) */
    y[WM_WL_W_THIGH] = (wm_real)TOL(1e160, 1e20);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_ERANGE);
    y[WM_WL_W_THIGH] = WM_R(0.0);
    u[3] = HUGE_R * WM_R(0.9); /* the sound leg's force: finite, and so is every torque */
    u[2] = HUGE_R * WM_R(0.9);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_ERANGE);
    u[2] = WM_R(0.0);
    u[3] = WM_R(600.0);
    m.m_hip = WM_R(0.0);
    m.leg.seg[0].mass = m.leg.seg[0].inertia = WM_R(0.0);
    m.leg.seg[1].mass = m.leg.seg[1].inertia = WM_R(0.0);
    m.leg.seg[2].mass = m.leg.seg[2].inertia = WM_R(0.0);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_ESINGULAR);
    m = wm_walkmech_leg_default();
    m.dev.cl_by_clock = 1; /* the clock's window */
    /* the stride phase of a negative time wraps into [0, 1): the CL guard is finite there */
    {
        const wm_guard_fn *g;
        CHECK_EQ_INT(wm_walkmech_leg_guards(NULL), 9);
        (void)wm_walkmech_leg_guards(&g);
        CHECK(wm_isfinite(g[5](WM_R(-0.3), y, &sim)));
        CHECK_NEAR(g[5](WM_R(-0.3), y, &sim), (0.8 / 1.1 * 0 + (1.1 - 0.3) / 1.1 - 0.44) * (0.60 - (1.1 - 0.3) / 1.1),
                   TOL(1e-12, 1e-6));
        /* the device's own trigger: the guard is the ankle's dorsiflexion, foot less shank */
        m.dev.cl_by_clock = 0;
        CHECK_NEAR(g[5](WM_R(-0.3), y, &sim), (double)(y[WM_WL_FOOT] - y[WM_WL_SHANK]), 0.0);
    }
    {
        /* C2 with its two ends on one point: no direction, no force along it */
        wm_walkmech_leg_t k = wm_walkmech_leg_default();
        /* the same sums in the same order as the model's kinematics, with the hip at 0 */
        k.leg.seg[1].distal.x = WM_R(0.0); /* no alignment: the slider under the knee */
        k.c2_top = wm_vec2_make(WM_R(-0.05), WM_R(-0.44) + WM_R(-0.42) + k.rail_z);
        y[WM_WL_SLIDER] = WM_R(-0.05);
        y[WM_WL_Z] = WM_R(0.0);
        sim.model = &k;
        CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, &o), WM_OK);
        CHECK_NEAR(o.c2_x, -k.c2_rest, TOL(1e-12, 1e-6));
        y[WM_WL_Z] = WM_R(0.95);
        sim.model = &m;
    }
    {
        /* masses of 1e-300 kg: finite forces give accelerations that overflow */
        wm_walkmech_leg_t k = wm_walkmech_leg_default();
        const wm_real tiny = (wm_real)TOL(1e-310, 1e-41);
        k.m_hip = tiny;
        for (i = 0; i < 3; ++i) {
            k.leg.seg[i].mass = tiny;
            k.leg.seg[i].inertia = tiny;
        }
        sim.model = &k;
        CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_ERANGE);
        sim.model = &m;
    }
}

/* ---- muscle.h ---- */
static void test_muscle_statuses(void)
{
    const wm_muscle_t *m = wm_muscle_params(WM_MUSCLE_VAS);
    wm_muscle_shape_t sh = wm_muscle_shape_default();
    wm_muscle_rate r;
    wm_real l;
    wm_metabolic tot;
    SECTION("muscle statuses");
    CHECK_EQ_INT(wm_muscle_derivative(NULL, &sh, WM_R(0.3), WM_R(0.08), WM_R(0.5), &r), WM_EINVAL);
    CHECK_EQ_INT(wm_muscle_derivative(m, NULL, WM_R(0.3), WM_R(0.08), WM_R(0.5), &r), WM_EINVAL);
    CHECK_EQ_INT(wm_muscle_derivative(m, &sh, WM_R(0.3), WM_R(0.08), WM_R(0.5), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_muscle_derivative(m, &sh, NaN, WM_R(0.08), WM_R(0.5), &r), WM_ENONFINITE);
    CHECK_EQ_INT(wm_muscle_derivative(m, &sh, WM_R(0.3), Inf, WM_R(0.5), &r), WM_ENONFINITE);
    CHECK_EQ_INT(wm_muscle_derivative(m, &sh, WM_R(0.3), WM_R(0.08), NaN, &r), WM_ENONFINITE);
    CHECK_EQ_INT(wm_muscle_derivative(m, &sh, WM_R(0.3), WM_R(0.0), WM_R(0.5), &r), WM_EDOMAIN);
    /* a slack tendon at zero activation far from l_opt: the balance's denominator is floored */
    CHECK_EQ_INT(wm_muscle_derivative(m, &sh, WM_R(0.35), WM_R(0.3), WM_R(0.0), &r), WM_OK);
    CHECK(wm_isfinite(r.l_ce_dot));
    /* a fibre at 1 % of l_opt, inactive: a_min f_l = 0.01 exp(-3 (0.99/0.56)^3) = 6e-10 is below
       the floor 1e-9, which then bounds the shortening speed */
    CHECK_EQ_INT(wm_muscle_derivative(m, &sh, m->l_slack + WM_R(0.0008), WM_R(0.0008), WM_R(0.0), &r), WM_OK);
    CHECK(wm_isfinite(r.l_ce_dot) && r.l < WM_R(0.011));
    {
        /* a stiff, short tendon stretched to 1e300 times its slack length: the force overflows */
        wm_muscle_t s = *m;
        s.l_slack = (wm_real)TOL(1e-290, 1e-30);
        CHECK_EQ_INT(wm_muscle_derivative(&s, &sh, WM_R(1.0), WM_R(0.08), WM_R(0.5), &r), WM_ERANGE);
    }
    CHECK_EQ_INT(wm_muscle_equilibrium(NULL, &sh, WM_R(0.3), WM_R(0.5), &l), WM_EINVAL);
    CHECK_EQ_INT(wm_muscle_equilibrium(m, NULL, WM_R(0.3), WM_R(0.5), &l), WM_EINVAL);
    CHECK_EQ_INT(wm_muscle_equilibrium(m, &sh, WM_R(0.3), WM_R(0.5), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_muscle_equilibrium(m, &sh, NaN, WM_R(0.5), &l), WM_ENONFINITE);
    CHECK_EQ_INT(wm_muscle_equilibrium(m, &sh, WM_R(0.3), Inf, &l), WM_ENONFINITE);
    CHECK_EQ_INT(wm_muscle_equilibrium(m, &sh, WM_R(0.1), WM_R(0.5), &l), WM_EDOMAIN); /* slack */
    CHECK(strcmp(wm_muscle_name((wm_muscle_id)99), "?") == 0);
    CHECK(wm_muscle_params((wm_muscle_id)-1) == NULL);
    tot = wm_muscle_metabolic_total(NULL, 3);
    CHECK_NEAR(tot.total, 0.0, 0.0);
    CHECK_EQ_INT(wm_metabolic_check(NULL), WM_EINVAL);
}

/* ---- cmg.h ---- */
static void test_cmg_statuses(void)
{
    wm_cmg_t c = wm_cmg_default();
    wm_cmg_gains_t g = wm_cmg_gains_default();
    wm_cmg_pi_state s = {WM_R(0.0)};
    wm_cmg_fall_in in;
    wm_biquad_t b;
    wm_trip_t p = wm_trip_default();
    wm_trip_filters f;
    wm_trip_state ts;
    const wm_vec3 w0 = wm_vec3_make(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    SECTION("CMG controller branches");
    /* conditional integration: saturated high with a positive error, low with a negative one */
    CHECK_NEAR(wm_cmg_pi_integrand(&c, &g, &s, WM_R(5.0), WM_R(0.0), WM_R(0.0)), 0.0, 0.0);
    CHECK_NEAR(wm_cmg_pi_integrand(&c, &g, &s, WM_R(-5.0), WM_R(0.0), WM_R(0.0)), 0.0, 0.0);
    CHECK_NEAR(wm_cmg_pi_integrand(&c, &g, &s, WM_R(0.5), WM_R(0.0), WM_R(0.0)), 0.5, 0.0);
    /* saturated (feed-forward +-100 N m), but the error pulls back: it integrates */
    CHECK_NEAR(wm_cmg_pi_integrand(&c, &g, &s, WM_R(0.0), WM_R(1.0), WM_R(100.0)), -1.0, 0.0);
    CHECK_NEAR(wm_cmg_pi_integrand(&c, &g, &s, WM_R(0.0), WM_R(-1.0), WM_R(-100.0)), 1.0, 0.0);
    /* an integral step that overflows (an infinite dt) gives no torque and keeps the state */
    CHECK_NEAR(wm_cmg_pi_step(&c, &g, &s, WM_R(0.5), WM_R(0.0), WM_R(0.0), HUGE_R * WM_R(4.0)), 0.0, 0.0);
    CHECK_NEAR(s.integral, 0.0, 0.0);
    CHECK_NEAR(wm_cmg_pi_step(&c, &g, &s, WM_R(0.5), WM_R(0.0), WM_R(0.0), WM_R(1e-3)), 10.0, TOL(1e-12, 1e-5));
    /* D-11's stop-and-extend branch needs every condition; each one failing in turn falls back */
    in.alpha = WM_R(0.1);
    in.alpha_dot = WM_R(1.0);
    in.alpha_ref = WM_R(0.2);
    in.leg_length = WM_R(0.9);
    in.contra_stance = 1;
    in.stance = 0;
    {
        const wm_real both = wm_cmg_fall_tau_apr(&c, &g, &in, WM_R(0.0), WM_R(0.0));
        wm_cmg_fall_in x = in;
        /* kps (0.2 + 5 deg - 0.1)(1 - 1/3) - kpe (1.7 - 0.9) */
        CHECK_NEAR(both, 2299.0 * (0.1 + 5.0 * 3.14159265358979 / 180.0) * (2.0 / 3.0) - 834.0 * 0.8,
                   TOL(1e-9, 1e-2));
        x.stance = 1;
        CHECK(wm_cmg_fall_tau_apr(&c, &g, &x, WM_R(0.0), WM_R(0.0)) != both);
        x = in;
        x.alpha = WM_R(1.0); /* past the target */
        CHECK(wm_cmg_fall_tau_apr(&c, &g, &x, WM_R(0.0), WM_R(0.0)) != both);
        x = in;
        x.alpha_dot = WM_R(4.0); /* faster than alpha_dot_max */
        CHECK(wm_cmg_fall_tau_apr(&c, &g, &x, WM_R(0.0), WM_R(0.0)) != both);
        x = in;
        x.contra_stance = 0;
        CHECK(wm_cmg_fall_tau_apr(&c, &g, &x, WM_R(0.0), WM_R(0.0)) != both);
        x = in;
        x.leg_length = WM_R(2.0);
        CHECK(wm_cmg_fall_tau_apr(&c, &g, &x, WM_R(0.0), WM_R(0.0)) != both);
    }
    /* cos gamma near zero: held at +-cos_min with its sign */
    CHECK(wm_cmg_fall_rate_ref(&c, &g, WM_R(0.01), WM_R(1.5707), WM_R(0.0)) < WM_R(0.0));
    CHECK(wm_cmg_fall_rate_ref(&c, &g, WM_R(0.01), WM_R(-1.5707), WM_R(0.0)) < WM_R(0.0));
    CHECK(wm_cmg_fall_rate_ref(&c, &g, WM_R(0.01), WM_R(1.5709), WM_R(0.0)) > WM_R(0.0));
    /* FALL without its inputs runs the swing controller; so does an unknown mode */
    s.integral = WM_R(0.0);
    CHECK_NEAR(wm_cmg_controller_step(&c, &g, &s, WM_CMG_FALL, WM_R(0.0), WM_R(0.0), w0, NULL, WM_R(1e-3)), 0.0, 0.0);
    CHECK_NEAR(wm_cmg_controller_step(&c, &g, &s, (wm_cmg_mode)7, WM_R(0.0), WM_R(0.1), w0, NULL, WM_R(1e-3)), -2.0,
               TOL(1e-12, 1e-5));
    /* stance with a NaN gimbal angle: no torque */
    CHECK_NEAR(wm_cmg_controller_step(&c, &g, &s, WM_CMG_WALK_STANCE, NaN, WM_R(0.0), w0, NULL, WM_R(1e-3)), 0.0, 0.0);
    SECTION("biquad and trip statuses");
    CHECK_EQ_INT(wm_biquad_lowpass(WM_R(10.0), WM_R(1000.0), NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_biquad_lowpass(NaN, WM_R(1000.0), &b), WM_ENONFINITE);
    CHECK_EQ_INT(wm_biquad_highpass(WM_R(10.0), Inf, &b), WM_ENONFINITE);
    CHECK_EQ_INT(wm_biquad_lowpass(WM_R(10.0), WM_R(0.0), &b), WM_EDOMAIN);
    CHECK_EQ_INT(wm_biquad_lowpass(WM_R(0.0), WM_R(1000.0), &b), WM_EDOMAIN);
    CHECK_EQ_INT(wm_biquad_lowpass(WM_R(500.0), WM_R(1000.0), &b), WM_EDOMAIN);
    /* a corner so low that the section is degenerate in the build's precision */
    CHECK_EQ_INT(wm_biquad_highpass((wm_real)TOL(1e-300, 1e-30), WM_R(1000.0), &b), WM_ERANGE);
    CHECK_EQ_INT(wm_trip_init(NULL, &f, &ts), WM_EINVAL);
    CHECK_EQ_INT(wm_trip_init(&p, NULL, &ts), WM_EINVAL);
    CHECK_EQ_INT(wm_trip_init(&p, &f, NULL), WM_EINVAL);
    p.f_lowpass = WM_R(600.0);
    CHECK_EQ_INT(wm_trip_init(&p, &f, &ts), WM_EDOMAIN);
}

int main(void)
{
    test_rk4_statuses();
    test_law_edges();
    test_leg_statuses();
    test_knee_profile_edges();
    test_metric_statuses();
    test_misc_statuses();
    test_walkmech_leg_statuses();
    test_muscle_statuses();
    test_cmg_statuses();
    return CHECK_DONE();
}
