/* Tests of the linearly implicit stepper ROS2 (walkmech.h, wm_ros2_make): its order by step
   halving against a closed-form solution, its stability function at a point by hand, L-stability
   on a very stiff decay, a stiff linear system where RK4 at the same step blows up and ROS2
   follows the exact solution, the Jacobian by differences against the analytic one, events
   through the shared guard interface, its statuses, and Timmers's stance-flexion test of the
   3R60 (App. B-2, its stiff hydraulic element) at 1 ms against RK4 at 10 us; the WalkMECH
   leg's Jacobian assembled from the laws' partials against central differences of its
   generalised forces (Q = M qdd + h) and powers, and ROS2's order 2 with it on the leg. */
#include <float.h>
#include <string.h>

#include "../bodies.h"
#include "check.h"

#define GAMMA 1.7071067811865475 /* 1 + 1/sqrt(2), Verwer et al. 1999 */

/* y' = -2 y + sin t, y(0) = 1: y(t) = 1.2 e^(-2t) + (2 sin t - cos t) / 5 */
static wm_status forced(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)ctx;
    dy[0] = -WM_R(2.0) * y[0] + wm_sin(t);
    return WM_OK;
}
static wm_status forced_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)y;
    (void)ctx;
    J[0] = -WM_R(2.0);
    dfdt[0] = wm_cos(t);
    return WM_OK;
}
static double forced_exact(double t) { return 1.2 * exp(-2.0 * t) + (2.0 * sin(t) - cos(t)) / 5.0; }

static double forced_error(wm_jac_fn jac, wm_real h)
{
    wm_real y[1] = {WM_R(1.0)}, work[WM_ROS2_WORK_LEN(1)], t_end;
    const wm_rk4 s = wm_ros2_make(1, forced, jac, NULL, work);
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(1.0), h, y, NULL, NULL, WM_R(0.0), &t_end), WM_OK);
    return fabs((double)y[0] - forced_exact(1.0));
}

/* a stiff linear system: eigenvalues -1 and -1e4 on the directions (1, 1) and (1, -1) */
#define L1 (-1.0)
#define L2 (-1e4)
static wm_status stiff(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const wm_real a = WM_R(0.5 * (L1 + L2)), b = WM_R(0.5 * (L1 - L2));
    (void)t;
    (void)ctx;
    dy[0] = a * y[0] + b * y[1];
    dy[1] = b * y[0] + a * y[1];
    return WM_OK;
}
static wm_status stiff_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    J[0] = J[3] = WM_R(0.5 * (L1 + L2));
    J[1] = J[2] = WM_R(0.5 * (L1 - L2));
    dfdt[0] = dfdt[1] = WM_R(0.0);
    return WM_OK;
}

/* y' = lambda y, lambda in ctx; its Jacobian */
static wm_status decay(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    dy[0] = *(const wm_real *)ctx * y[0];
    return WM_OK;
}
static wm_status decay_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)t;
    (void)y;
    J[0] = *(const wm_real *)ctx;
    dfdt[0] = WM_R(0.0);
    return WM_OK;
}
static wm_status nan_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    J[0] = WM_R(NAN);
    dfdt[0] = WM_R(0.0);
    return WM_OK;
}
static wm_status failing_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)t;
    (void)y;
    (void)J;
    (void)dfdt;
    (void)ctx;
    return WM_ERANGE;
}

/* Van der Pol, mu = 1: y0' = y1, y1' = (1 - y0^2) y1 - y0 */
static wm_status vdp(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[1];
    dy[1] = (WM_R(1.0) - y[0] * y[0]) * y[1] - y[0];
    return WM_OK;
}
static wm_status vdp_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)t;
    (void)ctx;
    J[0] = WM_R(0.0);
    J[1] = WM_R(1.0);
    J[2] = -WM_R(2.0) * y[0] * y[1] - WM_R(1.0);
    J[3] = WM_R(1.0) - y[0] * y[0];
    dfdt[0] = dfdt[1] = WM_R(0.0);
    return WM_OK;
}

/* a falling ball: z' = v, v' = -9.81; the guard is z */
static wm_status ball(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[1];
    dy[1] = -WM_R(9.81);
    return WM_OK;
}
static wm_real ground(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)ctx;
    return y[0];
}

/* y' = J y with J = (I - M) / gamma for the M below, so that at h = 1 the iteration matrix
   I - gamma h J is M, whose LU needs a row swap at the first and at the second column */
static const double M3[9] = {1, 2, 3, 4, 1, 6, 2, 8, 1};
static wm_status pivoting(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    int i, j;
    (void)t;
    (void)ctx;
    for (i = 0; i < 3; ++i) {
        dy[i] = WM_R(0.0);
        for (j = 0; j < 3; ++j) dy[i] += (wm_real)(((i == j) - M3[3 * i + j]) / GAMMA) * y[j];
    }
    return WM_OK;
}
static wm_status pivoting_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    int i;
    (void)t;
    (void)y;
    (void)ctx;
    for (i = 0; i < 9; ++i) J[i] = (wm_real)(((i % 4 == 0) - M3[i]) / GAMMA);
    dfdt[0] = dfdt[1] = dfdt[2] = WM_R(0.0);
    return WM_OK;
}
/* x = M3^-1 b by Cramer's rule (an independent route to the solve) */
static double det3(const double *a)
{
    return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
           a[2] * (a[3] * a[7] - a[4] * a[6]);
}
static void cramer3(const double *b, double *x)
{
    int c, r;
    for (c = 0; c < 3; ++c) {
        double a[9];
        for (r = 0; r < 9; ++r) a[r] = M3[r];
        for (r = 0; r < 3; ++r) a[3 * r + c] = b[r];
        x[c] = det3(a) / det3(M3);
    }
}

static void test_pivoting(void)
{
    wm_real y[3] = {WM_R(1.0), WM_R(-0.5), WM_R(0.25)}, work[WM_ROS2_WORK_LEN(3)];
    const wm_rk4 s = wm_ros2_make(3, pivoting, pivoting_jac, NULL, work);
    double r[3], u[3], v[3], Jy[3];
    int i, j;
    SECTION("ROS2: a step through an LU with row swaps, against Cramer's rule");
    /* one step at h = 1 of a linear system: y1 = M^-1 M^-1 (I + (1 - 2 gamma) J) y0 */
    for (i = 0; i < 3; ++i) {
        Jy[i] = 0.0;
        for (j = 0; j < 3; ++j) Jy[i] += ((i == j) - M3[3 * i + j]) / GAMMA * (double)y[j];
        r[i] = (double)y[i] + (1.0 - 2.0 * GAMMA) * Jy[i];
    }
    cramer3(r, u);
    cramer3(u, v);
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(1.0), y, y), WM_OK);
    for (i = 0; i < 3; ++i) CHECK_NEAR(y[i], v[i], TOL(1e-12, 1e-5));
}

/* A deliberately wrong Jacobian (half the true one, and no time derivative): ROS2 is a
   W-method, second order with any matrix (Verwer et al. 1999), which the WalkMECH leg's
   assembled Jacobian (no inertial terms) relies on. */
static wm_status forced_wrong_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    J[0] = -WM_R(1.0);
    dfdt[0] = WM_R(0.0);
    return WM_OK;
}

/* The embedded error estimate: one step of the forced problem from (0.5, 1); the first stage
   alone is the linearly implicit Euler step y0 + K1, K1 = (h f + gamma h^2 f_t) / (1 + 2 gamma h)
   (W = 1 - gamma h J, J = -2), by hand here; the estimate is |y_new - (y0 + K1)|, O(h^2). */
static void test_error_estimate(void)
{
    wm_real work[WM_ROS2_WORK_LEN(1)], rk[WM_RK4_WORK_LEN(1)];
    const wm_rk4 s = wm_ros2_make(1, forced, forced_jac, NULL, work);
    const wm_rk4 r = wm_rk4_make(1, forced, NULL, rk);
    double e[3];
    int i;
    SECTION("ROS2: the embedded error estimate (K2 - K1) / 2 by hand, O(h^2)");
    for (i = 0; i < 3; ++i) {
        const double h = 0.01 / (double)(1 << i), t0 = 0.5, y0 = 1.0;
        const double k1 = (h * (-2.0 * y0 + sin(t0)) + GAMMA * h * h * cos(t0)) / (1.0 + 2.0 * GAMMA * h);
        wm_real y[1] = {(wm_real)y0};
        CHECK_EQ_INT(wm_rk4_step(&s, (wm_real)t0, (wm_real)h, y, y), WM_OK);
        e[i] = (double)wm_ros2_error(&s, y, WM_R(1.0), WM_R(0.0));
        CHECK_NEAR(e[i], fabs((double)y[0] - (y0 + k1)), TOL(1e-12, 1e-5));
        /* scaled by atol + rtol |y|: rtol alone divides by |y_new| */
        CHECK_NEAR(wm_ros2_error(&s, y, WM_R(0.0), WM_R(1.0)), e[i] / fabs((double)y[0]), TOL(1e-12, 1e-5));
    }
    CHECK(e[0] / e[1] > 3.5 && e[0] / e[1] < 4.5);
    CHECK(e[1] / e[2] > 3.5 && e[1] / e[2] < 4.5);
    {
        wm_real y[1] = {WM_R(1.0)};
        CHECK_NEAR(wm_ros2_error(&r, y, WM_R(1.0), WM_R(0.0)), -1.0, 0.0); /* not ROS2 */
        CHECK_NEAR(wm_ros2_error(&s, y, WM_R(0.0), WM_R(0.0)), -1.0, 0.0);
        CHECK_NEAR(wm_ros2_error(&s, y, WM_R(-1.0), WM_R(1.0)), -1.0, 0.0);
        CHECK_NEAR(wm_ros2_error(&s, NULL, WM_R(1.0), WM_R(0.0)), -1.0, 0.0);
        CHECK_NEAR(wm_ros2_error(NULL, y, WM_R(1.0), WM_R(0.0)), -1.0, 0.0);
        CHECK_NEAR(wm_ros2_error(&s, y, WM_R(1.0), WM_R(-1.0)), -1.0, 0.0); /* rtol < 0 */
        /* atol + rtol overflows; then a tolerance so small the estimate's square overflows */
        CHECK_NEAR(wm_ros2_error(&s, y, ((wm_real)TOL(1e308, 3e38)), ((wm_real)TOL(1e308, 3e38))), -1.0, 0.0);
        y[0] = WM_R(1e6);
        CHECK_NEAR(wm_ros2_error(&s, y, ((wm_real)TOL(1e-300, 1e-40)), WM_R(0.0)), -1.0, 0.0);
        wm_ros2_refresh(&r); /* not ROS2, and NULL: nothing to refresh, no crash */
        wm_ros2_refresh(NULL);
    }
}

static void test_order(void)
{
    double e[3], f[3], w[3];
    int i;
    SECTION("ROS2: second order by step halving (analytic and difference Jacobians)");
    for (i = 0; i < 3; ++i) {
        /* steps where the error's leading term dominates (ROS2's error constant is large: at
           h = 0.1 the ratio is still 3.3) */
        const wm_real h = WM_R(0.02) / (wm_real)(1 << i);
        e[i] = forced_error(forced_jac, h);
        f[i] = forced_error(NULL, h);
        w[i] = forced_error(forced_wrong_jac, h);
    }
    CHECK(w[0] / w[1] > 3.6 && w[0] / w[1] < 4.4); /* a W-method */
    CHECK(w[1] / w[2] > 3.6 && w[1] / w[2] < 4.4);
    /* halving the step quarters the error of a second-order method */
    CHECK(e[0] / e[1] > 3.6 && e[0] / e[1] < 4.4);
    CHECK(e[1] / e[2] > 3.6 && e[1] / e[2] < 4.4);
    CHECK(e[2] < 1e-4);
#ifndef WM_FLOAT /* sqrt(FLT_EPSILON)-sized differences perturb the Jacobian by 1e-4 */
    CHECK(f[0] / f[1] > 3.6 && f[0] / f[1] < 4.4);
    CHECK(f[1] / f[2] > 3.6 && f[1] / f[2] < 4.4);
#endif
    CHECK_NEAR(f[2], e[2], TOL(1e-7, 1e-3));
}

/* A Jacobian that serves several steps (jac_reuse): the order stays 2 (a W-method), the
   Jacobian is evaluated once per jac_reuse steps of the same size, a constant Jacobian gives
   the same steps bitwise, wm_ros2_refresh and a step of another size form a new one. */
static int jac_calls;
static wm_status counted_forced_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    ++jac_calls;
    return forced_jac(t, y, J, dfdt, ctx);
}

static void test_jac_reuse(void)
{
    wm_real work[WM_ROS2_WORK_LEN(2)], work2[WM_ROS2_WORK_LEN(2)], y[2], z[2], t_end;
    double e[3];
    int i;
    SECTION("ROS2: a Jacobian serving several steps (jac_reuse, wm_ros2_refresh)");
    for (i = 0; i < 3; ++i) {
        wm_real y1[1] = {WM_R(1.0)};
        wm_rk4 s = wm_ros2_make(1, forced, counted_forced_jac, NULL, work);
        const wm_real h = WM_R(0.02) / (wm_real)(1 << i);
        s.jac_reuse = 4;
        jac_calls = 0;
        CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(1.0), h, y1, NULL, NULL, WM_R(0.0), &t_end), WM_OK);
        e[i] = fabs((double)y1[0] - forced_exact(1.0));
        /* 50 << i steps, a Jacobian every 4 (the integrator's last step may be shorter: one more) */
        CHECK(jac_calls >= ((50 << i) + 3) / 4 && jac_calls <= ((50 << i) + 3) / 4 + 1);
    }
    CHECK(e[0] / e[1] > 3.6 && e[0] / e[1] < 4.4);
    CHECK(e[1] / e[2] > 3.6 && e[1] / e[2] < 4.4);
    CHECK(e[2] < 1e-4);
    /* the stiff linear system: J constant, f_t = 0, so reuse changes nothing, bitwise */
    {
        wm_rk4 a = wm_ros2_make(2, stiff, stiff_jac, NULL, work), b = wm_ros2_make(2, stiff, stiff_jac, NULL, work2);
        b.jac_reuse = 10;
        y[0] = z[0] = WM_R(1.0);
        y[1] = z[1] = WM_R(0.0);
        for (i = 0; i < 37; ++i)
            if (wm_rk4_step(&a, WM_R(0.01) * (wm_real)i, WM_R(0.01), y, y) != WM_OK ||
                wm_rk4_step(&b, WM_R(0.01) * (wm_real)i, WM_R(0.01), z, z) != WM_OK)
                break;
        CHECK_EQ_INT(i, 37);
        CHECK(!memcmp(y, z, sizeof y));
    }
    /* refresh, and a step of another size, form a new Jacobian */
    {
        wm_real y1[1] = {WM_R(1.0)};
        wm_rk4 s = wm_ros2_make(1, forced, counted_forced_jac, NULL, work);
        s.jac_reuse = 100;
        jac_calls = 0;
        for (i = 0; i < 5; ++i)
            if (wm_rk4_step(&s, WM_R(0.01) * (wm_real)i, WM_R(0.01), y1, y1) != WM_OK) break;
        CHECK_EQ_INT(i, 5);
        CHECK_EQ_INT(jac_calls, 1);
        wm_ros2_refresh(&s);
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.05), WM_R(0.01), y1, y1), WM_OK);
        CHECK_EQ_INT(jac_calls, 2);
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.06), WM_R(0.005), y1, y1), WM_OK);
        CHECK_EQ_INT(jac_calls, 3);
        /* within 30 % of the matrix's own step (CVODE's rule): the factor serves */
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.065), WM_R(0.00575), y1, y1), WM_OK);
        CHECK_EQ_INT(jac_calls, 3);
        CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.07), WM_R(0.0068), y1, y1), WM_OK); /* 36 % longer */
        CHECK_EQ_INT(jac_calls, 4);
        wm_ros2_refresh(NULL); /* ignored */
    }
}

/* A mechanical model with a first-order state between its positions and rates: positions x1,
   x2, a slider z that follows x1 through a stiff first-order law, the rates v1, v2 (q_rate 3),
   forced in time. */
static wm_status mech_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)ctx;
    dy[0] = y[3];
    dy[1] = y[4];
    dy[2] = WM_R(-2000.0) * (y[2] - y[0]);
    dy[3] = WM_R(-400.0) * y[0] - WM_R(30.0) * y[3] + WM_R(900.0) * (y[1] - y[0]) + WM_R(50.0) * y[2];
    dy[4] = WM_R(-900.0) * (y[1] - y[0]) - WM_R(200.0) * y[4] + wm_sin(WM_R(5.0) * t);
    return WM_OK;
}
static wm_status mech_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    int i;
    (void)y;
    (void)ctx;
    for (i = 0; i < 25; ++i) J[i] = WM_R(0.0);
    J[0 * 5 + 3] = J[1 * 5 + 4] = WM_R(1.0);
    J[2 * 5 + 2] = WM_R(-2000.0);
    J[2 * 5 + 0] = WM_R(2000.0);
    J[3 * 5 + 0] = WM_R(-1300.0);
    J[3 * 5 + 1] = WM_R(900.0);
    J[3 * 5 + 2] = WM_R(50.0);
    J[3 * 5 + 3] = WM_R(-30.0);
    J[4 * 5 + 0] = WM_R(900.0);
    J[4 * 5 + 1] = WM_R(-900.0);
    J[4 * 5 + 4] = WM_R(-200.0);
    for (i = 0; i < 5; ++i) dfdt[i] = WM_R(0.0);
    dfdt[4] = WM_R(5.0) * wm_cos(WM_R(5.0) * t);
    return WM_OK;
}

static wm_real mech_gh; /* the singular case's gamma h */
static wm_status sing_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[1];
    dy[1] = y[1] / mech_gh;
    return WM_OK;
}
static wm_status sing_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    J[0] = J[2] = WM_R(0.0);
    J[1] = WM_R(1.0);
    J[3] = WM_R(1.0) / mech_gh;
    dfdt[0] = dfdt[1] = WM_R(0.0);
    return WM_OK;
}

/* wm_ros2_make_mechanical: the reduced factorisation gives the full one's steps to rounding,
   with the Jacobian given or by differences, with jac_reuse, at steps far beyond RK4's; its
   refusals. */
static void test_mechanical(void)
{
    static wm_real wf[WM_ROS2_WORK_LEN(5)], wm[WM_ROS2_MECH_WORK_LEN(5)];
    wm_real a[5], b[5];
    double worst[3] = {0.0, 0.0, 0.0}, size = 0.0;
    int i, k, pass;
    SECTION("ROS2 on a mechanical model: the positions eliminated, the same steps");
    for (pass = 0; pass < 3; ++pass) { /* analytic, differences, a Jacobian for 3 steps */
        wm_rk4 full = wm_ros2_make(5, mech_rhs, pass == 1 ? NULL : mech_jac, NULL, wf);
        wm_rk4 mech = wm_ros2_make_mechanical(5, 2, 3, mech_rhs, pass == 1 ? NULL : mech_jac, NULL, wm);
        full.jac_reuse = mech.jac_reuse = pass == 2 ? 3 : 1;
        for (k = 0; k < 5; ++k) a[k] = b[k] = WM_R(0.0);
        a[0] = b[0] = WM_R(0.1);
        for (i = 0; i < 200; ++i) { /* 10 ms steps: h |lambda| = 20 on the slider */
            const wm_status s1 = wm_rk4_step(&full, WM_R(0.01) * (wm_real)i, WM_R(0.01), a, a);
            const wm_status s2 = wm_rk4_step(&mech, WM_R(0.01) * (wm_real)i, WM_R(0.01), b, b);
            if (s1 != WM_OK || s2 != WM_OK) break;
            for (k = 0; k < 5; ++k) {
                if (fabs((double)(a[k] - b[k])) > worst[pass]) worst[pass] = fabs((double)(a[k] - b[k]));
                if (fabs((double)a[k]) > size) size = fabs((double)a[k]);
            }
        }
        CHECK_EQ_INT(i, 200);
    }
    CHECK(size > 1e-3);                            /* the forcing keeps it moving */
    /* rounding: the eliminated system is exact where the Jacobian is; by differences the full
       matrix's position rows carry the differences' sqrt(eps) errors, which the reduced one
       does not read */
    CHECK(worst[0] <= TOL(1e-12, 2e-5) * size);
    CHECK(worst[2] <= TOL(1e-12, 2e-5) * size);
    CHECK(worst[1] <= TOL(1e-8, 1e-3) * size);
    /* error-controlled with a Jacobian serving 6 steps: the kept Jacobian factorised again
       where the step size moves more than 30 %, without a new Jacobian; the result as the
       full matrix's run within the tolerances */
    {
        static wm_real sc[WM_STEP_CONTROL_WORK_LEN(5)];
        wm_rk4 full = wm_ros2_make(5, mech_rhs, mech_jac, NULL, wf);
        wm_rk4 mech = wm_ros2_make_mechanical(5, 2, 3, mech_rhs, mech_jac, NULL, wm);
        wm_step_control c = wm_step_control_default();
        wm_step_stats sf, sm;
        wm_time t = wm_time_make(WM_R(0.0));
        wm_real h = WM_R(1e-4);
        c.atol = c.rtol = WM_R(1e-5);
        c.h_max = WM_R(0.05);
        mech.jac_reuse = 6;
        for (k = 0; k < 5; ++k) a[k] = b[k] = WM_R(0.0);
        a[0] = b[0] = WM_R(0.1);
        CHECK_EQ_INT(wm_integrate_controlled(&full, &t, WM_R(2.0), &h, a, &c, NULL, 0, WM_R(0.0), NULL, &sf, sc), WM_OK);
        t = wm_time_make(WM_R(0.0));
        h = WM_R(1e-4);
        CHECK_EQ_INT(wm_integrate_controlled(&mech, &t, WM_R(2.0), &h, b, &c, NULL, 0, WM_R(0.0), NULL, &sm, sc), WM_OK);
        printf("     mechanical, controlled: %ld steps, %ld Jacobians (full, no reuse: %ld steps, %ld); %ld "
               "factorisations\n", sm.accepted + sm.rejected, sm.jacobians, sf.accepted + sf.rejected, sf.jacobians,
               sm.factorisations);
        CHECK(sm.jacobians * 2 < sm.accepted + sm.rejected);
        CHECK(sm.factorisations > sm.jacobians);
        for (k = 0; k < 5; ++k) CHECK_NEAR(b[k], a[k], TOL(2e-4, 2e-3) * (1.0 + fabs((double)a[k])));
    }
    /* refusals: no positions, rates before them, rates past the state */
    {
        const wm_rk4 r0 = wm_ros2_make_mechanical(5, 0, 3, mech_rhs, mech_jac, NULL, wm);
        const wm_rk4 r1 = wm_ros2_make_mechanical(5, 2, 1, mech_rhs, mech_jac, NULL, wm);
        const wm_rk4 r2 = wm_ros2_make_mechanical(5, 2, 4, mech_rhs, mech_jac, NULL, wm);
        wm_rk4 r3 = wm_ros2_make_mechanical(5, 2, 3, mech_rhs, mech_jac, NULL, wm);
        CHECK_EQ_INT(wm_rk4_step(&r0, WM_R(0.0), WM_R(0.01), a, b), WM_EINVAL);
        CHECK_EQ_INT(wm_rk4_step(&r1, WM_R(0.0), WM_R(0.01), a, b), WM_EINVAL);
        CHECK_EQ_INT(wm_rk4_step(&r2, WM_R(0.0), WM_R(0.01), a, b), WM_EINVAL);
        r3.q_rate = 9; /* a solver changed by hand after its making */
        CHECK_EQ_INT(wm_rk4_step(&r3, WM_R(0.0), WM_R(0.01), a, b), WM_EINVAL);
        r3.q_rate = 1; /* the rates before the positions' end */
        CHECK_EQ_INT(wm_rk4_step(&r3, WM_R(0.0), WM_R(0.01), a, b), WM_EINVAL);
        r3.nq = 7; /* more positions than states (n - nq would wrap) */
        r3.q_rate = 8;
        CHECK_EQ_INT(wm_rk4_step(&r3, WM_R(0.0), WM_R(0.01), a, b), WM_EINVAL);
    }
    /* a singular reduced matrix: x' = v, v' = v / (gamma h), so that 1 - gamma h J_vv is 0 (at
       a step where gamma h times its reciprocal rounds to exactly 1) */
    {
        wm_real y2[2] = {WM_R(1.0), WM_R(0.0)}, h = WM_R(0.01);
        int found = 0;
        for (i = 0; i < 100 && !found; ++i) {
            h = WM_R(0.01) + WM_R(1e-4) * (wm_real)i;
            mech_gh = WM_R(1.7071067811865475) * h;
            found = WM_R(1.0) - mech_gh * (WM_R(1.0) / mech_gh) == WM_R(0.0);
        }
        CHECK(found);
        {
            const wm_rk4 sing = wm_ros2_make_mechanical(2, 1, 1, sing_rhs, sing_jac, NULL, wm);
            wm_rk4 kept = sing;
            CHECK_EQ_INT(wm_rk4_step(&sing, WM_R(0.0), h, y2, y2), WM_ESINGULAR);
            /* the same matrix reached by factorising a kept Jacobian again: a step of 2 h
               (1 - 2 = -1: regular), then one of h (more than 30 % off: factorised anew) */
            kept.jac_reuse = 3;
            wm_ros2_refresh(&kept);
            y2[0] = WM_R(1.0);
            y2[1] = WM_R(0.0);
            CHECK_EQ_INT(wm_rk4_step(&kept, WM_R(0.0), WM_R(2.0) * h, y2, y2), WM_OK);
            CHECK_EQ_INT(wm_rk4_step(&kept, WM_R(2.0) * h, h, y2, y2), WM_ESINGULAR);
        }
        {   /* the driver refuses a refused solver (n = 0) */
            static wm_real sc2[WM_STEP_CONTROL_WORK_LEN(5)];
            const wm_rk4 none = wm_ros2_make_mechanical(5, 0, 3, mech_rhs, mech_jac, NULL, wm);
            wm_step_control c = wm_step_control_default();
            wm_time tt = wm_time_make(WM_R(0.0));
            wm_real hh = WM_R(0.01);
            wm_step_stats st;
            CHECK_EQ_INT(wm_integrate_controlled(&none, &tt, WM_R(1.0), &hh, a, &c, NULL, 0, WM_R(0.0), NULL, &st, sc2),
                         WM_EINVAL);
            CHECK(st.jacobians == 0 && st.accepted == 0);
        }
    }
}

static void test_stability(void)
{
    wm_real y[2], yr[2], work[WM_ROS2_WORK_LEN(2)], wr[WM_RK4_WORK_LEN(2)], t_end, lam, y1[1];
    const wm_rk4 ros = wm_ros2_make(2, stiff, stiff_jac, NULL, work), rk = wm_rk4_make(2, stiff, NULL, wr);
    wm_rk4 one;
    wm_status st;
    double z, R;
    SECTION("ROS2: its stability function by hand, L-stability, a stiff system RK4 cannot step");
    /* R(z) = (1 + (1 - 2 gamma) z) / (1 - gamma z)^2 at z = h lambda = -2 */
    lam = -WM_R(2.0);
    one = wm_ros2_make(1, decay, decay_jac, &lam, work);
    y1[0] = WM_R(1.0);
    CHECK_EQ_INT(wm_rk4_step(&one, WM_R(0.0), WM_R(1.0), y1, y1), WM_OK);
    z = -2.0;
    R = (1.0 + (1.0 - 2.0 * GAMMA) * z) / ((1.0 - GAMMA * z) * (1.0 - GAMMA * z));
    CHECK_NEAR(y1[0], R, TOL(1e-15, 1e-6));
    /* z = -1e8: R -> (1 - 2 gamma) / (gamma^2 z) = 8.2e-9, the decay in one step */
    lam = -WM_R(1e8);
    y1[0] = WM_R(1.0);
    CHECK_EQ_INT(wm_rk4_step(&one, WM_R(0.0), WM_R(1.0), y1, y1), WM_OK);
    CHECK(fabs((double)y1[0]) < 1e-8);
    CHECK_NEAR(y1[0], (1.0 - 2.0 * GAMMA) / (GAMMA * GAMMA * -1e8), TOL(1e-12, 1e-7)); /* float: 1 + K ~ 6e-8 */
    /* the stiff system at h = 0.01 (h lambda2 = -100): RK4's |R| ~ 4e6 per step blows up; ROS2
       damps the fast mode and follows the slow one, y = e^(-t) (1, 1) / 2 + e^(-1e4 t) (1, -1) / 2 */
    y[0] = yr[0] = WM_R(1.0);
    y[1] = yr[1] = WM_R(0.0);
    CHECK_EQ_INT(wm_rk4_integrate(&ros, WM_R(0.0), WM_R(1.0), WM_R(0.01), y, NULL, NULL, WM_R(0.0), &t_end), WM_OK);
    CHECK_NEAR(y[0], 0.5 * exp(-1.0), TOL(1e-4, 1e-4));
    CHECK_NEAR(y[1], 0.5 * exp(-1.0), TOL(1e-4, 1e-4));
    st = wm_rk4_integrate(&rk, WM_R(0.0), WM_R(1.0), WM_R(0.01), yr, NULL, NULL, WM_R(0.0), &t_end);
    CHECK(st == WM_ENONFINITE || fabs((double)yr[1]) > 1e10);
}

static void test_jacobian_and_events(void)
{
    wm_real ya[2] = {WM_R(2.0), WM_R(0.0)}, yf[2] = {WM_R(2.0), WM_R(0.0)}, w1[WM_ROS2_WORK_LEN(2)],
            w2[WM_ROS2_WORK_LEN(2)], t_end, yb[2] = {WM_R(1.0), WM_R(0.0)};
    const wm_rk4 a = wm_ros2_make(2, vdp, vdp_jac, NULL, w1), f = wm_ros2_make(2, vdp, NULL, NULL, w2);
    const wm_rk4 b = wm_ros2_make(2, ball, NULL, NULL, w1);
    int which = -2;
    SECTION("ROS2: differences against the analytic Jacobian (Van der Pol), an event");
    CHECK_EQ_INT(wm_rk4_integrate(&a, WM_R(0.0), WM_R(2.0), WM_R(1e-3), ya, NULL, NULL, WM_R(0.0), &t_end), WM_OK);
    CHECK_EQ_INT(wm_rk4_integrate(&f, WM_R(0.0), WM_R(2.0), WM_R(1e-3), yf, NULL, NULL, WM_R(0.0), &t_end), WM_OK);
    CHECK_NEAR(yf[0], ya[0], TOL(1e-8, 2e-3));
    CHECK_NEAR(yf[1], ya[1], TOL(1e-8, 2e-3));
    /* the ball's path is a parabola, which ROS2 integrates exactly: it lands at sqrt(2 / 9.81) */
    CHECK_EQ_INT(wm_rk4_integrate_guards(&b, WM_R(0.0), WM_R(2.0), WM_R(0.01), yb, NULL,
                                         (const wm_guard_fn[]){ground}, 1, TOL(WM_R(1e-10), WM_R(1e-5)),
                                         &t_end, &which),
                 WM_EVENT);
    CHECK_EQ_INT(which, 0);
    CHECK_NEAR(t_end, sqrt(2.0 / 9.81), TOL(1e-9, 2e-5));
    CHECK_NEAR(yb[1], -sqrt(2.0 * 9.81), TOL(1e-8, 1e-4));
}

/* y' = -y that fails (WM_ERANGE) at its fail_at-th call, or returns a NaN rate there */
typedef struct {
    int calls, fail_at, how; /* how: 0 an error, 1 a NaN rate */
} failing_t;
static wm_status failing_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    failing_t *c = (failing_t *)ctx;
    (void)t;
    dy[0] = -y[0];
    if (++c->calls != c->fail_at) return WM_OK;
    if (c->how == 0) return WM_ERANGE;
    dy[0] = WM_R(NAN);
    return WM_OK;
}
static wm_status ft_nan_jac(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    J[0] = -WM_R(1.0);
    dfdt[0] = WM_R(NAN);
    return WM_OK;
}

static void test_statuses(void)
{
    wm_real y[1] = {WM_R(1.0)}, work[WM_ROS2_WORK_LEN(1)], lam, c, Jv;
    wm_rk4 s;
    int k;
    SECTION("ROS2: statuses (singular iteration matrix, non-finite Jacobian, a failing callback)");
#ifndef WM_FLOAT /* in float no J near 1 / (gamma h) makes the product round to exactly 1 */
    /* W = 1 - gamma h J is exactly zero for J = 1 / (gamma h) (nudged until the product rounds to
       1 in this precision) */
    c = WM_R(GAMMA) * WM_R(0.5);
    Jv = WM_R(1.0) / c;
    for (k = 0; k < 8 && !wm_exactly_(c * Jv, WM_R(1.0)); ++k)
        Jv = nextafter(Jv, c * Jv < WM_R(1.0) ? DBL_MAX : WM_R(0.0));
    CHECK(wm_exactly_(c * Jv, WM_R(1.0)));
    lam = Jv;
    s = wm_ros2_make(1, decay, decay_jac, &lam, work);
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.5), y, y), WM_ESINGULAR);
#else
    (void)c;
    (void)Jv;
    (void)k;
    s = wm_ros2_make(1, decay, decay_jac, &lam, work);
#endif
    /* an overflowing iteration matrix is singular too (not finite) */
    lam = TOL(DBL_MAX, FLT_MAX); /* gamma h J = 3.4 DBL_MAX at h = 2 */
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(2.0), y, y), WM_ESINGULAR);
    s.jac = nan_jac;
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.5), y, y), WM_ENONFINITE);
    s.jac = failing_jac;
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.5), y, y), WM_ERANGE);
    s.method = WM_CAST(wm_step_method, 7);
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.5), y, y), WM_EINVAL);
    s = wm_rk4_make(1, decay, &lam, work); /* ROS2 asked of a record wm_ros2_make did not make */
    s.method = WM_METHOD_ROS2;
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(0.5), y, y), WM_EINVAL);
    CHECK_NEAR(y[0], 1.0, 0.0); /* untouched by every failure */
    {
        /* a right-hand side that fails at each of a step's evaluations in turn: with differences,
           call 1 is f(t, y), 2 the Jacobian's column, 3 its time derivative, 4 the second stage */
        failing_t c;
        wm_rk4 r = wm_ros2_make(1, failing_rhs, NULL, &c, work);
        for (k = 1; k <= 4; ++k) {
            c.calls = 0;
            c.fail_at = k;
            c.how = 0;
            CHECK_EQ_INT(wm_rk4_step(&r, WM_R(0.0), WM_R(0.1), y, y), WM_ERANGE);
        }
        c.calls = 0; /* a NaN second-stage rate: the new state is not finite */
        c.fail_at = 4;
        c.how = 1;
        CHECK_EQ_INT(wm_rk4_step(&r, WM_R(0.0), WM_R(0.1), y, y), WM_ENONFINITE);
        r.jac = ft_nan_jac; /* a NaN time derivative */
        c.calls = 0;
        c.fail_at = 0;
        CHECK_EQ_INT(wm_rk4_step(&r, WM_R(0.0), WM_R(0.1), y, y), WM_ENONFINITE);
        CHECK_NEAR(y[0], 1.0, 0.0);
    }
}

/* Timmers App. B-2 (b), as examples/r3r60_bench.c: the 3R60's upper part (Table B-2 link 2:
   253.3 g, 25.96e-5 kg m^2 at 88.5 mm) on the stance pivot, F = 700 sin(pi t / 1.5 s) N for
   1.5 s on a line 10 mm behind the pivot, against the stance element through the knee
   interface; y = (sigma, sigma') */
static wm_status stance_flexion(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const wm_knee_t *k = (const wm_knee_t *)ctx;
    const wm_real m = WM_R(0.2533), r = WM_R(0.0885), I = WM_R(25.96e-5) + m * r * r;
    const wm_real load = t < WM_R(1.5) ? WM_R(700.0) * wm_sin(WM_PI * t / WM_R(1.5)) : WM_R(0.0);
    dy[0] = y[1];
    dy[1] = (wm_knee_stance_torque(k, y[0], y[1]).f + load * WM_R(0.01) +
             m * WM_R(9.81) * r * wm_sin(y[0])) / I;
    return WM_OK;
}

static void test_3r60_stance(void)
{
    const wm_knee_t knee = wm_knee_default(WM_KNEE_3R60);
    wm_real yr[2] = {WM_R(0.0), WM_R(0.0)}, yi[2] = {WM_R(0.0), WM_R(0.0)}, w1[WM_RK4_WORK_LEN(2)],
            w2[WM_ROS2_WORK_LEN(2)], t_end, peak = WM_R(0.0);
    const wm_rk4 rk = wm_rk4_make(2, stance_flexion, (void *)&knee, w1);
    const wm_rk4 ros = wm_ros2_make(2, stance_flexion, NULL, (void *)&knee, w2);
    double worst = 0.0;
    int k;
    SECTION("ROS2: the 3R60's stance flexion under load at 1 ms, within 0.2 deg of RK4 at 10 us");
    for (k = 0; k < 1500; ++k) { /* the loaded 1.5 s, compared at every millisecond */
        const wm_real t0 = WM_R(1e-3) * (wm_real)k, t1 = WM_R(1e-3) * (wm_real)(k + 1);
        if (wm_rk4_integrate(&rk, t0, t1, WM_R(1e-5), yr, NULL, NULL, WM_R(0.0), &t_end) != WM_OK ||
            wm_rk4_step(&ros, t0, WM_R(1e-3), yi, yi) != WM_OK)
            break;
        if (fabs((double)(yi[0] - yr[0])) > worst) worst = fabs((double)(yi[0] - yr[0]));
        if (yr[0] > peak) peak = yr[0];
    }
    CHECK_EQ_INT(k, 1500);
    CHECK(worst / 0.017453292519943295 < 0.2);
    CHECK(peak / WM_DEG > WM_R(10.0)); /* it does flex: 14.4 deg in the example */
}

/* ---- the WalkMECH leg's assembled Jacobian ---- */
static void wl_test_input(void *ctx, wm_real t, wm_real *thigh, wm_real *rate, wm_vec2 *f)
{
    const wm_real w = WM_R(2.0) * WM_PI / WM_R(1.1);
    (void)ctx;
    *thigh = WM_R(0.3) * wm_sin(w * t);
    *rate = WM_R(0.3) * w * wm_cos(w * t);
    *f = wm_vec2_make(WM_R(20.0) * wm_cos(w * t), WM_R(400.0) + WM_R(100.0) * wm_sin(w * t));
}

/* A hip path for the sound leg's regulator: a height and speed that move with time. */
static void wl_test_hip_path(void *ctx, wm_real t, wm_real *z, wm_real *vz, wm_real *vx)
{
    (void)ctx;
    *z = WM_R(0.9) + WM_R(0.02) * wm_sin(WM_R(11.4) * t);
    *vz = WM_R(0.02) * WM_R(11.4) * wm_cos(WM_R(11.4) * t);
    *vx = WM_R(1.3) - WM_R(0.1) * wm_cos(WM_R(11.4) * t);
}

/* The generalised forces Q = M qdd + h at y (the leg's own multibody). */
static void wl_forces(const wm_walkmech_sim *s, wm_real t, const wm_real *y, double *Q, double *dy_out)
{
    wm_wl_kin_ k;
    wm_real dy[WM_WL_N], M[WM_WL_NQ * WM_WL_NQ], h[WM_WL_NQ];
    int i, j;
    (void)wm_walkmech_leg_eval(s, t, y, dy, NULL);
    wm_wl_kinematics_(s->model, y, &k);
    wm_mb_mass_matrix(&k.mb, k.f, M);
    wm_mb_bias(&k.mb, NULL, k.f, h);
    for (i = 0; i < WM_WL_NQ; ++i) {
        Q[i] = (double)h[i];
        for (j = 0; j < WM_WL_NQ; ++j) Q[i] += (double)M[i * WM_WL_NQ + j] * (double)dy[WM_WL_VX + j];
    }
    for (i = 0; i < WM_WL_N; ++i) dy_out[i] = (double)dy[i];
}

static void wl_state(const wm_walkmech_leg_t *m, wm_walkmech_sim *sim, wm_real *y, int toe)
{
    wm_walkmech_leg_out o;
    int i;
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    y[WM_WL_THIGH] = WM_R(0.25);
    y[WM_WL_SHANK] = WM_R(0.15);
    y[WM_WL_FOOT] = toe ? WM_R(-0.25) : WM_R(0.2);
    y[WM_WL_SLIDER] = m->dev.slider_front_outer + WM_R(0.002); /* in the rail's stop */
    y[WM_WL_VX] = WM_R(1.2);
    y[WM_WL_VZ] = WM_R(-0.3);
    y[WM_WL_W_THIGH] = WM_R(0.5);
    y[WM_WL_W_SHANK] = WM_R(-1.0);
    y[WM_WL_W_FOOT] = WM_R(2.0);
    if (wm_walkmech_leg_eval(sim, WM_R(0.2), y, NULL, &o) != WM_OK) return;
    y[WM_WL_Z] = (toe ? o.ground.toe_d : o.ground.heel_d) - WM_R(0.003); /* 3 mm into the ground */
}

static void test_walkmech_jacobian(void)
{
    static wm_real work[WM_ROS2_WORK_LEN(WM_WL_N)], wrk[WM_RK4_WORK_LEN(WM_WL_N)],
        wmech[WM_ROS2_MECH_WORK_LEN(WM_WL_N)];
    wm_walkmech_leg_t m = wm_walkmech_leg_default();
    wm_walkmech_sim sim;
    wm_wl_kin_ k;
    wm_real y[WM_WL_N], yp[WM_WL_N], J[WM_WL_N * WM_WL_N], Pj[WM_WL_N * WM_WL_N];
    double Qp[WM_WL_NQ], Qm[WM_WL_NQ], dyp[WM_WL_N], dym[WM_WL_N], err[3];
    int c, i, j;
    SECTION("ROS2: the WalkMECH leg's Jacobian from the laws' partials, and order 2 with it");
    sim.model = &m;
    sim.input = wl_test_input;
    sim.input_ctx = NULL;
    sim.knee = NULL;
    sim.knee_state = wm_knee_state_init();
    sim.hip_path = NULL;
    sim.mode = wm_walkmech_leg_mode_init();
    sim.mode.cl.engaged = 1; /* CL engaged: its coupling of knee and ankle */
    sim.mode.cl.knee_ref = WM_R(0.05);
    sim.mode.cl.ankle_ref = WM_R(0.02);
    sim.mode.slider.front_inner = sim.mode.slider.back_inner = 0;
    for (c = 0; c < 3 && sizeof(wm_real) == sizeof(double); ++c) {
        /* c 0: the heel, Hunt-Crossley and Coulomb; 1: the toe with the laws as printed; 2: the
           heel with the sound leg's regulator on a moving hip path (its partials in z, z', x') */
        double worst = 0.0, scale = 0.0, pworst = 0.0, pscale = 0.0;
        m.dev.contact_printed = c == 1;
        m.sound_kz = c == 2 ? WM_R(5000.0) : WM_R(0.0);
        m.sound_cz = c == 2 ? WM_R(800.0) : WM_R(0.0);
        m.sound_cx = c == 2 ? WM_R(300.0) : WM_R(0.0);
        sim.hip_path = c == 2 ? wl_test_hip_path : NULL;
        wl_state(&m, &sim, y, c == 1);
        wm_wl_kinematics_(&m, y, &k);
        wm_wl_force_partials_(&sim, &k, WM_R(0.2), y, Pj);
        CHECK(fabs((double)Pj[WM_WL_PK_ + WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z]) > 1e4); /* the ground is in it */
        for (j = 0; j < WM_WL_N; ++j) {
            const double e = 1e-7 * (fabs((double)y[j]) > 1.0 ? fabs((double)y[j]) : 1.0);
            if (j >= WM_WL_WORK_HIP) continue;
            for (i = 0; i < WM_WL_N; ++i) yp[i] = y[i];
            yp[j] = (wm_real)((double)y[j] + e);
            wl_forces(&sim, WM_R(0.2), yp, Qp, dyp);
            yp[j] = (wm_real)((double)y[j] - e);
            wl_forces(&sim, WM_R(0.2), yp, Qm, dym);
            for (i = 0; i < WM_WL_NQ; ++i) {
                const double fd = (Qp[i] - Qm[i]) / (2.0 * e);
                const double a = j < WM_WL_NQ ? (double)Pj[WM_WL_PK_ + i * WM_WL_NQ + j]
                                 : j == WM_WL_SLIDER ? (double)Pj[WM_WL_PQU_ + i]
                                                     : (double)Pj[WM_WL_PC_ + i * WM_WL_NQ + (j - WM_WL_VX)];
                if (fabs(a - fd) > worst) worst = fabs(a - fd);
                if (fabs(fd) > scale) scale = fabs(fd);
            }
            /* the slider's rate and the four powers */
            {
                const double fd = (dyp[WM_WL_SLIDER] - dym[WM_WL_SLIDER]) / (2.0 * e) * (double)m.rail_damping;
                const double a = j < WM_WL_NQ ? (double)Pj[WM_WL_PDU_ + j] : j == WM_WL_SLIDER ? (double)Pj[WM_WL_PDUU_] : 0.0;
                if (fabs(a - fd) > worst) worst = fabs(a - fd);
            }
            for (i = 0; i < 4; ++i) {
                const double fd = (dyp[WM_WL_WORK_HIP + i] - dym[WM_WL_WORK_HIP + i]) / (2.0 * e);
                if (fabs((double)Pj[(WM_WL_WORK_HIP + i) * WM_WL_N + j] - fd) > pworst) pworst = fabs((double)Pj[(WM_WL_WORK_HIP + i) * WM_WL_N + j] - fd);
                if (fabs(fd) > pscale) pscale = fabs(fd);
            }
        }
        printf("     %s: |K, C, Qu - differences| %.3g of %.3g; powers %.3g of %.3g\n",
               c == 1 ? "toe, printed laws" : c ? "heel, the sound leg's regulator" : "heel, Hunt-Crossley",
               worst, scale, pworst, pscale);
        if (c == 2) { /* the regulator is in K_zz: its stiffness times its share, the input's
                         vertical force over the 75 kg body's weight (by hand) */
            const double share = (400.0 + 100.0 * sin(2.0 * 3.141592653589793 / 1.1 * 0.2)) / (9.81 * 75.0);
            wm_real P0[WM_WL_N * WM_WL_N];
            m.sound_kz = WM_R(0.0);
            wm_wl_force_partials_(&sim, &k, WM_R(0.2), y, P0);
            CHECK_NEAR((double)(P0[WM_WL_PK_ + WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z] -
                                Pj[WM_WL_PK_ + WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z]), 5000.0 * share, 1e-6);
            m.sound_kz = WM_R(5000.0);
            { /* the hip a metre above its path: the leg cannot pull, its vertical force is 0 and
                 so are its partials in z and z' (its forward one stays) */
                wm_real yh[WM_WL_N], Ph[WM_WL_N * WM_WL_N], Ph0[WM_WL_N * WM_WL_N];
                wm_wl_kin_ kh;
                for (i = 0; i < WM_WL_N; ++i) yh[i] = y[i];
                yh[WM_WL_Z] += WM_R(1.0);
                wm_wl_kinematics_(&m, yh, &kh);
                wm_wl_force_partials_(&sim, &kh, WM_R(0.2), yh, Ph);
                m.sound_kz = m.sound_cz = m.sound_cx = WM_R(0.0);
                wm_wl_force_partials_(&sim, &kh, WM_R(0.2), yh, Ph0);
                m.sound_cx = WM_R(300.0);
                CHECK_NEAR((double)(Ph[WM_WL_PK_ + WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z] -
                                    Ph0[WM_WL_PK_ + WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z]), 0.0, 1e-9);
                CHECK_NEAR((double)(Ph[WM_WL_PC_ + WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z] -
                                    Ph0[WM_WL_PC_ + WM_WL_Q_Z * WM_WL_NQ + WM_WL_Q_Z]), 0.0, 1e-9);
                CHECK_NEAR((double)(Ph[WM_WL_PC_ + WM_WL_Q_X * WM_WL_NQ + WM_WL_Q_X] -
                                    Ph0[WM_WL_PC_ + WM_WL_Q_X * WM_WL_NQ + WM_WL_Q_X]), -300.0 * share, 1e-6);
                m.sound_kz = WM_R(5000.0);
                m.sound_cz = WM_R(800.0);
            }
        }
        CHECK(worst < 1e-5 * scale);
        CHECK(pworst < 1e-5 * pscale);
    }
    /* the assembled J on ROS2: a 40 ms stretch of stance at h = 2, 1, 0.5 ms against RK4 at
       5 us, beside ROS2 with the Jacobian by differences: as accurate (the contact's stiff
       friction reduces the order of both: the ratios are 7 and 2) */
    m.dev.contact_printed = 0;
    m.sound_kz = m.sound_cz = m.sound_cx = WM_R(0.0);
    sim.hip_path = NULL;
    {
        const wm_rk4 ros = wm_ros2_make(WM_WL_N, wm_walkmech_leg_rhs, wm_walkmech_leg_jacobian, &sim, work);
        const wm_rk4 rfd = wm_ros2_make(WM_WL_N, wm_walkmech_leg_rhs, NULL, &sim, work);
        const wm_rk4 rk = wm_rk4_make(WM_WL_N, wm_walkmech_leg_rhs, &sim, wrk);
        /* and the same with the positions eliminated (wm_ros2_make_mechanical): its steps */
        const wm_rk4 rme = wm_ros2_make_mechanical(WM_WL_N, WM_WL_NQ, WM_WL_VX, wm_walkmech_leg_rhs,
                                                   wm_walkmech_leg_jacobian, &sim, wmech);
        wm_real ref[WM_WL_N], yf[WM_WL_N], ym[WM_WL_N], t_end;
        double efd[3], mech = 0.0;
        int r;
        wl_state(&m, &sim, y, 0);
        y[WM_WL_SLIDER] = m.dev.slider_front_outer - WM_R(0.005); /* off the stop */
        y[WM_WL_Z] += WM_R(0.002);                                  /* 1 mm in */
        for (i = 0; i < WM_WL_N; ++i) ref[i] = y[i];
        CHECK_EQ_INT(wm_rk4_integrate(&rk, WM_R(0.2), WM_R(0.24), WM_R(5e-6), ref, NULL, NULL, WM_R(0.0), &t_end), WM_OK);
        for (r = 0; r < 3; ++r) {
            const int steps = 20 << r;
            const wm_real h = WM_R(0.04) / (wm_real)steps;
            double e = 0.0, f = 0.0;
            for (i = 0; i < WM_WL_N; ++i) yp[i] = yf[i] = ym[i] = y[i];
            for (i = 0; i < steps; ++i)
                if (wm_rk4_step(&ros, WM_R(0.2) + h * (wm_real)i, h, yp, yp) != WM_OK ||
                    wm_rk4_step(&rfd, WM_R(0.2) + h * (wm_real)i, h, yf, yf) != WM_OK ||
                    wm_rk4_step(&rme, WM_R(0.2) + h * (wm_real)i, h, ym, ym) != WM_OK)
                    break;
            CHECK_EQ_INT(i, steps);
            for (i = WM_WL_THIGH; i <= WM_WL_FOOT; ++i)
                if (fabs((double)(ym[i] - yp[i])) > mech) mech = fabs((double)(ym[i] - yp[i]));
            for (i = WM_WL_THIGH; i <= WM_WL_FOOT; ++i) {
                if (fabs((double)(yp[i] - ref[i])) > e) e = fabs((double)(yp[i] - ref[i]));
                if (fabs((double)(yf[i] - ref[i])) > f) f = fabs((double)(yf[i] - ref[i]));
            }
            err[r] = e;
            efd[r] = f;
        }
        printf("     ROS2, max angle error at h = 2, 1, 0.5 ms: assembled Jacobian %.3g %.3g %.3g rad, "
               "differences %.3g %.3g %.3g rad\n", err[0], err[1], err[2], efd[0], efd[1], efd[2]);
        printf("     ROS2 with the positions eliminated: its angles %.3g rad from the full factor's\n", mech);
        CHECK(mech < TOL(1e-10, 1e-4)); /* rounding, through 140 steps of stiff contact */
        for (r = 0; r < 3; ++r) CHECK(err[r] < 1.25 * efd[r] + 1e-5);
        CHECK(err[0] > err[1] && err[1] > err[2]);
        CHECK(err[2] < 1e-3);
    }
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), NULL, J, NULL, &sim), WM_EINVAL);
    y[0] = WM_R(NAN);
    CHECK_EQ_INT(wm_walkmech_leg_jacobian(WM_R(0.2), y, J, NULL, &sim), WM_ENONFINITE);
}

/* ---- error-controlled steps (wm_integrate_controlled) ---- */
static wm_real nan_guard(wm_real t, const wm_real *y, void *ctx)
{
    (void)y;
    (void)ctx;
    return t > WM_R(0.05) ? WM_R(NAN) : WM_R(1.0);
}
static wm_status always_failing(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    dy[0] = WM_R(0.0);
    return WM_ERANGE;
}

/* y' = -y from 0 to 5 at tolerance tol (atol, rtol 0): the error at 5 and the steps taken */
static double controlled_decay(int ros2, double tol, long *steps)
{
    static wm_real work[WM_ROS2_WORK_LEN(1)], scratch[WM_STEP_CONTROL_WORK_LEN(1)];
    wm_real lambda = WM_R(-1.0), y[1] = {WM_R(1.0)}, h = WM_R(0.01);
    const wm_rk4 s = ros2 ? wm_ros2_make(1, decay, decay_jac, &lambda, work) : wm_rk4_make(1, decay, &lambda, work);
    wm_step_control c = wm_step_control_default();
    wm_step_stats st;
    wm_time t = wm_time_make(WM_R(0.0));
    c.atol = (wm_real)tol;
    c.rtol = WM_R(0.0);
    c.h_max = WM_R(1.0);
    CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(5.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_OK);
    CHECK_NEAR(wm_time_value(t), 5.0, 0.0);
    CHECK(st.err_last <= WM_R(1.0));
    *steps = st.accepted;
    return fabs((double)y[0] - exp(-5.0));
}

static void test_controlled(void)
{
    static wm_real work[WM_ROS2_WORK_LEN(2)], scratch[WM_STEP_CONTROL_WORK_LEN(2)];
    wm_step_control c = wm_step_control_default();
    wm_step_stats st;
    wm_time t;
    wm_real y[2], h, lambda = WM_R(-1.0);
    long n_lo, n_hi;
    double e_lo, e_hi;
    int which;
    SECTION("error control: RK4's embedded pair by hand, tolerance and step counts, stiffness, events, statuses");
    /* RK4's estimate on y' = lambda y, one step of z = h lambda = -0.1 from y = 1, by hand:
       k4 - f(y_new) = lambda (z^3 / 4 - z^3 / 6 - z^4 / 24), so the error is
       (z / 6)(z^3 / 12 - z^4 / 24) = 1.4583e-6; weighted by atol 1e-6 (rtol 0): 1.4583 -> one
       rejection, then accepted at a smaller step */
    {
        wm_real y1[1] = {WM_R(1.0)}, w1[WM_RK4_WORK_LEN(1)], sc[WM_STEP_CONTROL_WORK_LEN(1)];
        const wm_rk4 s = wm_rk4_make(1, decay, &lambda, w1);
        const double z = -0.1, est = (z / 6.0) * (z * z * z / 12.0 - z * z * z * z / 24.0);
        CHECK_NEAR(est, 1.4583333e-6, 1e-12);
        c.atol = WM_R(1e-6);
        c.rtol = WM_R(0.0);
        c.h_min = c.h_max = WM_R(0.1); /* one step of 0.1 only: its error stays above 1 */
        t = wm_time_make(WM_R(0.0));
        h = WM_R(0.1);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(0.1), &h, y1, &c, NULL, 0, WM_R(0.0), NULL, &st, sc),
                     WM_ENOCONVERGE);
        CHECK_EQ_INT(st.rejected, 1);
        CHECK_NEAR(y1[0], 1.0, 0.0); /* the state kept */
        c.atol = WM_R(2e-6); /* est / 2e-6 = 0.729: accepted, its norm reported */
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(0.1), &h, y1, &c, NULL, 0, WM_R(0.0), NULL, &st, sc), WM_OK);
        CHECK_NEAR(st.err_last, est / 2e-6, TOL(1e-6, 1e-2));
        CHECK_NEAR(y1[0], 1.0 - 0.1 + 0.005 - 0.1 * 0.1 * 0.1 / 6.0 + 1e-4 / 24.0, TOL(1e-15, 1e-7));
        /* on from 0.1: the same error norm asks 0.9 * 0.729^(-1/4) = 0.974 of the step, below
           h_min: held at h_min, two more steps of 0.1 */
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(0.3), &h, y1, &c, NULL, 0, WM_R(0.0), NULL, &st, sc), WM_OK);
        if (sizeof(wm_real) == sizeof(double)) CHECK_EQ_INT(st.accepted, 2); /* float: a remainder step too */
        CHECK_NEAR(h, c.h_min, 0.0);
    }
    /* the error follows the tolerance, and the step count its 1/p power (p = 4 for RK4,
       2 for ROS2): a tolerance 10^4 tighter takes 10 times (RK4) and 100 times (ROS2) the
       steps, within 30 % */
    if (sizeof(wm_real) == sizeof(double)) {
        e_lo = controlled_decay(0, 1e-5, &n_lo);
        e_hi = controlled_decay(0, 1e-9, &n_hi);
        printf("     RK4 on y' = -y to t = 5: tol 1e-5: %ld steps, error %.2g; tol 1e-9: %ld steps, error %.2g\n",
               n_lo, e_lo, n_hi, e_hi);
        CHECK(e_lo < 1e-5 && e_hi < 1e-9);
        CHECK((double)n_hi / (double)n_lo > 10.0 / 1.3 && (double)n_hi / (double)n_lo < 10.0 * 1.3);
        e_lo = controlled_decay(1, 1e-4, &n_lo);
        e_hi = controlled_decay(1, 1e-8, &n_hi);
        printf("     ROS2 on y' = -y to t = 5: tol 1e-4: %ld steps, error %.2g; tol 1e-8: %ld steps, error %.2g\n",
               n_lo, e_lo, n_hi, e_hi);
        CHECK(e_lo < 10.0 * 1e-4 && e_hi < 10.0 * 1e-8);
        CHECK((double)n_hi / (double)n_lo > 100.0 / 1.3 && (double)n_hi / (double)n_lo < 100.0 * 1.3);
    }
    /* stiffness: the eigenvalues -1 and -1e4 from (1, 0) to t = 2: ROS2 steps the slow mode
       once the fast one has decayed; RK4 stays under its stability bound 2.8e-4 s */
    {
        const wm_rk4 r = wm_ros2_make(2, stiff, stiff_jac, NULL, work), k = wm_rk4_make(2, stiff, NULL, work);
        long ros2_steps;
        const double exact0 = 0.5 * (exp(L1 * 2.0) + exp(L2 * 2.0));
        c = wm_step_control_default();
        c.atol = c.rtol = WM_R(1e-4);
        c.h_max = WM_R(1.0);
        t = wm_time_make(WM_R(0.0));
        y[0] = WM_R(1.0);
        y[1] = WM_R(0.0);
        h = WM_R(1e-6);
        CHECK_EQ_INT(wm_integrate_controlled(&r, &t, WM_R(2.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_OK);
        ros2_steps = st.accepted;
        CHECK_NEAR(y[0], exact0, TOL(1e-3, 2e-3));
        /* one Jacobian and one factor a trial step, without reuse */
        CHECK(st.jacobians == st.accepted + st.rejected && st.factorisations == st.jacobians);
        {   /* a Jacobian serving up to 8 steps (while h stays within 30 % of its own, else
               anew; refreshed at each rejection): far fewer, the same accuracy */
            wm_rk4 r8 = r;
            wm_step_stats s8;
            r8.jac_reuse = 8;
            t = wm_time_make(WM_R(0.0));
            y[0] = WM_R(1.0);
            y[1] = WM_R(0.0);
            h = WM_R(1e-6);
            CHECK_EQ_INT(wm_integrate_controlled(&r8, &t, WM_R(2.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &s8, scratch),
                         WM_OK);
            printf("     stiff pair, ROS2 at 1e-4: %ld + %ld steps, %ld Jacobians; with jac_reuse 8: %ld + %ld steps, "
                   "%ld Jacobians, %ld factorisations\n", st.accepted, st.rejected, st.jacobians, s8.accepted,
                   s8.rejected, s8.jacobians, s8.factorisations);
            CHECK_NEAR(y[0], exact0, TOL(1e-3, 2e-3));
            CHECK(s8.jacobians * 2 < s8.accepted + s8.rejected);
            CHECK(s8.factorisations == s8.jacobians); /* the plain variant forms both together */
        }
        t = wm_time_make(WM_R(0.0));
        y[0] = WM_R(1.0);
        y[1] = WM_R(0.0);
        h = WM_R(1e-6);
        CHECK_EQ_INT(wm_integrate_controlled(&k, &t, WM_R(2.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_OK);
        printf("     stiff (-1, -1e4) to t = 2: ROS2 %ld steps, RK4 %ld steps (%ld rejected)\n", ros2_steps,
               st.accepted, st.rejected);
        CHECK_NEAR(y[0], exact0, TOL(1e-4, 1e-3));
        CHECK(st.jacobians == 0 && st.factorisations == 0); /* RK4 forms none */
        CHECK(st.accepted > 2.0 / 2.8e-4 * 0.9); /* RK4 held by stability, not accuracy */
        CHECK(ros2_steps * 20 < st.accepted);
    }
    /* an event inside a step: the ball from 1 m lands at sqrt(2 / 9.81) s */
    {
        const wm_rk4 s = wm_rk4_make(2, ball, NULL, work);
        const wm_guard_fn g[1] = {ground};
        c = wm_step_control_default();
        c.h_max = WM_R(1.0);
        t = wm_time_make(WM_R(0.0));
        y[0] = WM_R(1.0);
        y[1] = WM_R(0.0);
        h = WM_R(0.1);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(5.0), &h, y, &c, g, 1, WM_R(1e-9), &which, &st, scratch),
                     WM_EVENT);
        CHECK_EQ_INT(which, 0);
        CHECK_NEAR(wm_time_value(t), sqrt(2.0 / 9.81), TOL(1e-8, 1e-5));
        CHECK((double)y[0] <= 0.0 && (double)y[0] > -1e-6);
    }
    /* statuses */
    {
        const wm_rk4 s = wm_rk4_make(1, decay, &lambda, work), bad = wm_rk4_make(1, always_failing, NULL, work);
        wm_step_control v;
        wm_real *fields[4];
        int f;
        c = wm_step_control_default();
        CHECK_EQ_INT(wm_step_control_check(&c), WM_OK);
        CHECK_EQ_INT(wm_step_control_check(NULL), WM_EINVAL);
        fields[0] = &v.atol;
        fields[1] = &v.rtol;
        fields[2] = &v.h_min;
        fields[3] = &v.h_max;
        for (f = 0; f < 4; ++f) {
            v = c;
            *fields[f] = WM_R(NAN);
            CHECK_EQ_INT(wm_step_control_check(&v), WM_ENONFINITE);
            v = c;
            *fields[f] = -WM_R(1.0);
            CHECK_EQ_INT(wm_step_control_check(&v), WM_EDOMAIN);
        }
        v = c;
        v.atol = v.rtol = WM_R(0.0);
        CHECK_EQ_INT(wm_step_control_check(&v), WM_EDOMAIN);
        v = c;
        v.h_max = v.h_min / WM_R(2.0);
        CHECK_EQ_INT(wm_step_control_check(&v), WM_EDOMAIN);
        v = c;
        v.max_steps = 0;
        CHECK_EQ_INT(wm_step_control_check(&v), WM_EDOMAIN);
        v.max_steps = WM_RK4_MAX_STEPS + 1;
        CHECK_EQ_INT(wm_step_control_check(&v), WM_EDOMAIN);
        t = wm_time_make(WM_R(0.0));
        y[0] = WM_R(1.0);
        h = WM_R(0.01);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), NULL, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_EINVAL);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, NULL), WM_EINVAL);
        CHECK_EQ_INT(wm_integrate_controlled(&s, NULL, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_EINVAL);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, NULL, 1, WM_R(0.0), NULL, NULL, scratch), WM_EINVAL);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, NULL, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_EINVAL);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(0.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_EDOMAIN);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(NAN), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_ENONFINITE);
        {
            const wm_guard_fn g[1] = {ground};
            CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, g, 1, WM_R(0.0), NULL, NULL, scratch), WM_EDOMAIN);
        }
        /* too few trials: WM_ERANGE where it got, short of the end */
        c.max_steps = 3;
        c.h_max = WM_R(0.01);
        CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_ERANGE);
        CHECK_EQ_INT(st.accepted + st.rejected, 3);
        CHECK((double)wm_time_value(t) > 0.0 && (double)wm_time_value(t) < 0.05);
        /* arguments: a NULL guard, guard counts and samples out of range, non-finite clock,
           step and state, a ROS2 solver without its step */
        {
            const wm_guard_fn g2[2] = {ground, NULL};
            wm_rk4 r2 = s;
            wm_time tn = wm_time_make(WM_R(INFINITY));
            c = wm_step_control_default();
            t = wm_time_make(WM_R(0.0));
            y[0] = WM_R(1.0);
            h = WM_R(0.01);
            CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, g2, 2, WM_R(1e-9), NULL, NULL, scratch), WM_EINVAL);
            CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, g2, -1, WM_R(1e-9), NULL, NULL, scratch), WM_EINVAL);
            CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, g2, WM_RK4_MAX_GUARDS + 1, WM_R(1e-9), NULL, NULL, scratch), WM_EINVAL);
            CHECK_EQ_INT(wm_integrate_controlled(NULL, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_EINVAL);
            CHECK_EQ_INT(wm_integrate_controlled(&s, &tn, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_ENONFINITE);
            h = WM_R(NAN);
            CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_ENONFINITE);
            h = WM_R(0.01);
            y[0] = WM_R(NAN);
            CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_ENONFINITE);
            y[0] = WM_R(1.0);
            r2.guard_samples = WM_RK4_MAX_GUARD_SAMPLES + 1;
            CHECK_EQ_INT(wm_integrate_controlled(&r2, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_EDOMAIN);
            r2.guard_samples = -1;
            CHECK_EQ_INT(wm_integrate_controlled(&r2, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_EDOMAIN);
            r2 = s;
            r2.method = WM_METHOD_ROS2; /* by hand, without wm_ros2_make's step */
            CHECK_EQ_INT(wm_integrate_controlled(&r2, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, NULL, scratch), WM_EINVAL);
            /* a first step above h_max or below h_min is clamped into the bounds */
            c.h_min = WM_R(1e-3);
            c.h_max = WM_R(0.02);
            h = WM_R(5.0);
            CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(0.5), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_OK);
            CHECK((double)h <= 0.02 && (double)h >= 1e-3);
            h = WM_R(1e-12);
            CHECK_EQ_INT(wm_integrate_controlled(&s, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_OK);
            CHECK_NEAR(y[0], exp(-1.0), TOL(1e-6, 1e-4));
        }
        /* RK4's end evaluation failing or NaN (the 5th call): the trial rejected, retried */
        {
            failing_t fc;
            int how;
            const wm_rk4 fr = wm_rk4_make(1, failing_rhs, &fc, work);
            for (how = 0; how < 2; ++how) {
                fc.calls = 0;
                fc.fail_at = 5;
                fc.how = how;
                c = wm_step_control_default();
                t = wm_time_make(WM_R(0.0));
                y[0] = WM_R(1.0);
                h = WM_R(0.01);
                CHECK_EQ_INT(wm_integrate_controlled(&fr, &t, WM_R(0.1), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_OK);
                CHECK_EQ_INT(st.rejected, 1);
                CHECK_NEAR(y[0], exp(-0.1), TOL(1e-8, 1e-5));
            }
        }
        /* the step after a rejection: 0.9 err^(-1/4) kept within 0.2 .. 0.9 of the trial (a
           huge error shrinks by 5, one just above 1 by 0.9) */
        {
            wm_real big = WM_R(-40.0);
            const wm_rk4 sb = wm_rk4_make(1, decay, &big, work);
            c = wm_step_control_default();
            c.h_max = WM_R(1.0);
            c.atol = WM_R(1e-12); /* rtol 1e-6 sets the weight: errors of about 1e-7 */
            t = wm_time_make(WM_R(0.0));
            y[0] = WM_R(1.0);
            h = WM_R(1.0); /* z = -40: the estimate is enormous */
            CHECK_EQ_INT(wm_integrate_controlled(&sb, &t, WM_R(0.01), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_OK);
            CHECK(st.rejected >= 1);
            CHECK_NEAR(y[0], exp(-0.4), TOL(1e-6, 1e-5));
        }
        /* guards: sampled inside steps (guard_samples 2: every accepted step taken again with
           location, none firing here), a guard that turns NaN (refused by the location) */
        {
            wm_rk4 sg = wm_rk4_make(2, ball, NULL, work);
            const wm_guard_fn g[1] = {ground}, gn[1] = {nan_guard};
            c = wm_step_control_default();
            c.h_max = WM_R(0.1);
            sg.guard_samples = 2;
            t = wm_time_make(WM_R(0.0));
            y[0] = WM_R(10.0);
            y[1] = WM_R(0.0);
            h = WM_R(0.1);
            CHECK_EQ_INT(wm_integrate_controlled(&sg, &t, WM_R(0.5), &h, y, &c, g, 1, WM_R(1e-9), &which, &st, scratch), WM_OK);
            CHECK_EQ_INT(which, -1);
            CHECK_NEAR(y[0], 10.0 - 0.5 * 9.81 * 0.25, TOL(1e-9, 1e-4));
            sg.guard_samples = 1;
            t = wm_time_make(WM_R(0.0));
            CHECK(wm_integrate_controlled(&sg, &t, WM_R(0.5), &h, y, &c, gn, 1, WM_R(1e-9), &which, &st, scratch) < 0);
        }
        /* a right-hand side that always refuses: retried down to h_min, then its status */
        c = wm_step_control_default();
        t = wm_time_make(WM_R(0.0));
        CHECK_EQ_INT(wm_integrate_controlled(&bad, &t, WM_R(1.0), &h, y, &c, NULL, 0, WM_R(0.0), NULL, &st, scratch), WM_ERANGE);
        CHECK(st.rejected > 1 && st.accepted == 0);
        CHECK_NEAR(wm_time_value(t), 0.0, 0.0);
    }
}

int main(void)
{
    test_pivoting();
    test_order();
    test_error_estimate();
    test_jac_reuse();
    test_mechanical();
    test_stability();
    test_jacobian_and_events();
    test_statuses();
    test_3r60_stance();
    test_walkmech_jacobian();
    test_controlled();
    return CHECK_DONE();
}
