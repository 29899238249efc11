/* Tests of prosthesis.h: leg dynamics against identities (inverse then forward dynamics, energy
   conservation, a locked knee's pendulum period, Jacobians by finite differences), the knees at
   hand-computed points from the sources' tables, and every metric on hand-made series. */
#include "../bodies.h"
#include "check.h"
#include "winter_natural.h"

#include <float.h>
#include <string.h>

/* A three-segment leg of our own numbers (thigh, shank, foot with a forward COM). */
static wm_leg_t test_leg(int n)
{
    wm_leg_t leg;
    leg.n = n;
    leg.gravity = WM_R(9.81);
    leg.seg[0].mass = WM_R(8.5);
    leg.seg[0].inertia = WM_R(0.15);
    leg.seg[0].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
    leg.seg[0].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.46));
    leg.seg[1].mass = WM_R(3.5);
    leg.seg[1].inertia = WM_R(0.05);
    leg.seg[1].com = wm_vec2_make(WM_R(0.01), WM_R(-0.2));
    leg.seg[1].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.46));
    leg.seg[2].mass = WM_R(1.25);
    leg.seg[2].inertia = WM_R(0.005);
    leg.seg[2].com = wm_vec2_make(WM_R(0.06), WM_R(-0.04));
    leg.seg[2].distal = wm_vec2_make(WM_R(0.16), WM_R(-0.06));
    leg.seg[3].mass = WM_R(0.2);
    leg.seg[3].inertia = WM_R(0.0002);
    leg.seg[3].com = wm_vec2_make(WM_R(0.02), WM_R(0.0));
    leg.seg[3].distal = wm_vec2_make(WM_R(0.04), WM_R(0.0));
    return leg;
}

static wm_hip_t hip_at(wm_real x, wm_real z, wm_real ax, wm_real az)
{
    wm_hip_t h;
    h.p = wm_vec2_make(x, z);
    h.v = wm_vec2_make(WM_R(1.2), WM_R(-0.1));
    h.a = wm_vec2_make(ax, az);
    return h;
}

/* Horizontal momentum and total energy of a floating leg, state (x, z, theta..; rates). */
static double floating_momentum_x(const wm_leg_t *leg, wm_real m_hip, const wm_real *st)
{
    wm_hip_t hip;
    double p = (double)m_hip * (double)st[5];
    int i;
    hip.p = wm_vec2_make(st[0], st[1]);
    hip.v = wm_vec2_make(st[5], st[6]);
    hip.a = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    for (i = 0; i < leg->n; ++i) {
        wm_vec2 v;
        (void)wm_leg_point(leg, &hip, st + 2, st + 7, i, leg->seg[i].com, &v);
        p += (double)leg->seg[i].mass * (double)v.x;
    }
    return p;
}

static double floating_energy(const wm_leg_t *leg, wm_real m_hip, const wm_real *st)
{
    wm_hip_t hip;
    hip.p = wm_vec2_make(st[0], st[1]);
    hip.v = wm_vec2_make(st[5], st[6]);
    hip.a = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    return (double)wm_leg_energy(leg, &hip, st + 2, st + 7) +
           0.5 * (double)m_hip * ((double)st[5] * (double)st[5] + (double)st[6] * (double)st[6]) +
           (double)m_hip * (double)leg->gravity * (double)st[1];
}

static void test_leg_dynamics(void)
{
    int n, trial, k, j;
    SECTION("leg: inverse then forward dynamics");
    {
        /* random states: forward dynamics of the inverse-dynamics forces returns qdd */
        wm_rng r = wm_rng_seed(12345);
        double worst = 0.0, worst_p = 0.0;
        int all_ok = 1;
        for (n = 1; n <= 4; ++n)
            for (trial = 0; trial < 25; ++trial) {
                wm_leg_t leg = test_leg(n);
                wm_hip_t hip = hip_at(WM_R(0.3), WM_R(0.9), WM_R(2.0) * wm_rng_uniform(&r) - WM_R(1.0),
                                      WM_R(4.0) * wm_rng_uniform(&r) - WM_R(2.0));
                wm_real q[4], qd[4], qdd[4], Q[4], qdd2[4], Q2[4];
                int presc[4] = {1, 0, 0, 0};
                for (k = 0; k < 4; ++k) {
                    q[k] = WM_R(2.0) * wm_rng_uniform(&r) - WM_R(1.0);
                    qd[k] = WM_R(6.0) * wm_rng_uniform(&r) - WM_R(3.0);
                    qdd[k] = WM_R(40.0) * wm_rng_uniform(&r) - WM_R(20.0);
                }
                all_ok &= wm_leg_inverse_dynamics(&leg, &hip, q, qd, qdd, Q) == WM_OK;
                all_ok &= wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd2, NULL) == WM_OK;
                for (k = 0; k < n; ++k) {
                    double e = fabs((double)(qdd2[k] - qdd[k]));
                    if (e > worst) worst = e;
                }
                /* prescribing the thigh: the others follow, the thigh's force is recovered */
                for (k = 0; k < 4; ++k) qdd2[k] = k == 0 ? qdd[0] : WM_R(0.0);
                for (k = 0; k < 4; ++k) Q2[k] = k == 0 ? WM_R(0.0) : Q[k];
                all_ok &= wm_leg_forward_dynamics(&leg, &hip, q, qd, Q2, presc, qdd2, Q2) == WM_OK;
                for (k = 0; k < n; ++k) {
                    double e = fabs((double)(qdd2[k] - qdd[k]));
                    if (e > worst_p) worst_p = e;
                }
                if (n == 1) continue;
                if (fabs((double)(Q2[0] - Q[0])) > TOL(1e-9, 2e-2)) worst_p = 1.0;
            }
        CHECK(all_ok);
        CHECK(worst < TOL(1e-9, 5e-3));
        CHECK(worst_p < TOL(1e-9, 5e-3));
    }

    SECTION("leg: Haider two-link closed form");
    {
        /* two uniform links, hip fixed, at rest: M11 = m1 r1^2 + I1 + m2 L1^2,
           M12 = m2 L1 r2 cos(t1 - t2), M22 = m2 r2^2 + I2; gravity h = (m1 r1 + m2 L1) g sin t1,
           m2 r2 g sin t2 (Haider eqs 1-15 worked by hand) */
        wm_leg_t leg = test_leg(2);
        wm_hip_t hip = hip_at(WM_R(0.0), WM_R(0.0), WM_R(0.0), WM_R(0.0));
        wm_real q[2] = {WM_R(0.4), WM_R(-0.3)}, qd[2] = {WM_R(0.0), WM_R(0.0)}, M[4], h[2];
        leg.seg[1].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
        wm_leg_mass_matrix(&leg, q, M);
        wm_leg_bias(&leg, &hip, q, qd, h);
        CHECK_NEAR(M[0], 8.5 * 0.04 + 0.15 + 3.5 * 0.2116, TOL(1e-12, 1e-5));
        CHECK_NEAR(M[1], 3.5 * 0.46 * 0.2 * cos(0.7), TOL(1e-12, 1e-5));
        CHECK_NEAR(M[2], M[1], 0.0);
        CHECK_NEAR(M[3], 3.5 * 0.04 + 0.05, TOL(1e-12, 1e-5));
        CHECK_NEAR(h[0], (8.5 * 0.2 + 3.5 * 0.46) * 9.81 * sin(0.4), TOL(1e-11, 1e-4));
        CHECK_NEAR(h[1], 3.5 * 0.2 * 9.81 * sin(-0.3), TOL(1e-11, 1e-4));
        /* moving: centrifugal coupling m2 L1 r2 sin(t1 - t2) qd2^2 on the thigh */
        qd[1] = WM_R(2.0);
        wm_leg_bias(&leg, &hip, q, qd, h);
        CHECK_NEAR(h[0], (8.5 * 0.2 + 3.5 * 0.46) * 9.81 * sin(0.4) + 3.5 * 0.46 * 0.2 * sin(0.7) * 4.0,
                   TOL(1e-11, 1e-4));
        /* joint torques: Q = (tau1 - tau2, tau2) (eq 13) */
        {
            wm_real tau[2] = {WM_R(5.0), WM_R(2.0)}, Q[2] = {WM_R(0.0), WM_R(0.0)};
            wm_leg_add_joint_torques(&leg, tau, Q);
            CHECK_NEAR(Q[0], 3.0, 0.0);
            CHECK_NEAR(Q[1], 2.0, 0.0);
        }
    }

    SECTION("leg: Jacobians against finite differences");
    {
        wm_leg_t leg = test_leg(4);
        wm_hip_t hip = hip_at(WM_R(0.1), WM_R(1.0), WM_R(0.0), WM_R(0.0));
        wm_real q[4] = {WM_R(0.3), WM_R(-0.4), WM_R(1.2), WM_R(0.2)};
        wm_vec2 J[4], local = wm_vec2_make(WM_R(0.03), WM_R(-0.02));
        int ok = 1;
        for (j = 0; j < 4; ++j) {
            wm_leg_point_jacobian(&leg, q, j, local, J);
            for (k = 0; k < 4; ++k) {
                const wm_real hstep = TOL(WM_R(1e-6), WM_R(1e-3));
                wm_real qq[4] = {q[0], q[1], q[2], q[3]};
                wm_vec2 pp, pm;
                qq[k] += hstep;
                pp = wm_leg_point(&leg, &hip, qq, NULL, j, local, NULL);
                qq[k] -= WM_R(2.0) * hstep;
                pm = wm_leg_point(&leg, &hip, qq, NULL, j, local, NULL);
                if (fabs((double)(pp.x - pm.x) / (2.0 * (double)hstep) - (double)J[k].x) > TOL(1e-8, 2e-3) ||
                    fabs((double)(pp.z - pm.z) / (2.0 * (double)hstep) - (double)J[k].z) > TOL(1e-8, 2e-3))
                    ok = 0;
            }
        }
        CHECK(ok);
        /* a point force's generalised force is J^T F: a 10 N push at the ankle along +x on a
           hanging leg gives Q = (10 * 0.46, 10 * 0.46) for theta = 0 */
        {
            wm_real q0[2] = {WM_R(0.0), WM_R(0.0)}, Q[2] = {WM_R(0.0), WM_R(0.0)};
            wm_leg_t l2 = test_leg(2);
            wm_leg_add_point_force(&l2, q0, 1, l2.seg[1].distal, wm_vec2_make(WM_R(10.0), WM_R(0.0)), Q);
            CHECK_NEAR(Q[0], 4.6, TOL(1e-12, 1e-5));
            CHECK_NEAR(Q[1], 4.6, TOL(1e-12, 1e-5));
        }
    }

    SECTION("leg: energy conservation over 10 s");
    {
        /* fixed hip, no damping: total energy constant (RK4 error ~ h^4) */
        wm_leg_t leg = test_leg(3);
        wm_hip_t hip = hip_at(WM_R(0.0), WM_R(1.0), WM_R(0.0), WM_R(0.0));
        wm_real y[6] = {WM_R(0.5), WM_R(-0.2), WM_R(1.4), WM_R(0.0), WM_R(1.0), WM_R(-1.0)};
        wm_real dy[6], y1[6], k1[6], k2[6], k3[6], k4[6], Q[3] = {WM_R(0.0), WM_R(0.0), WM_R(0.0)};
        const wm_real h = WM_R(1e-3);
        double e0, e1;
        int step, i, ok = 1;
        hip.v = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        e0 = (double)wm_leg_energy(&leg, &hip, y, y + 3);
        for (step = 0; step < 10000; ++step) {
            /* RK4 by hand on (q, qd) so that the test does not lean on wm_rk4 */
            wm_real *ks[4] = {k1, k2, k3, k4};
            const wm_real c[4] = {WM_R(0.0), WM_R(0.5), WM_R(0.5), WM_R(1.0)};
            int s;
            for (s = 0; s < 4; ++s) {
                for (i = 0; i < 6; ++i) y1[i] = y[i] + (s ? c[s] * h * ks[s - 1][i] : WM_R(0.0));
                ok &= wm_leg_forward_dynamics(&leg, &hip, y1, y1 + 3, Q, NULL, dy + 3, NULL) == WM_OK;
                for (i = 0; i < 3; ++i) dy[i] = y1[3 + i];
                for (i = 0; i < 6; ++i) ks[s][i] = dy[i];
            }
            for (i = 0; i < 6; ++i)
                y[i] += h / WM_R(6.0) * (k1[i] + WM_R(2.0) * (k2[i] + k3[i]) + k4[i]);
        }
        e1 = (double)wm_leg_energy(&leg, &hip, y, y + 3);
        CHECK(ok);
        CHECK_REL(e1, e0, TOL(1e-6, 2e-3));
    }

    SECTION("leg: locked knee swings as a compound pendulum");
    {
        /* thigh + shank held straight by a stiff knee spring (1e5 N m/rad): the small-angle
           period is 2 pi sqrt(I_O / (m g d)) with, by the parallel-axis theorem,
           I_O = 0.15 + 8.5 0.2^2 + 0.05 + 3.5 (0.46 + 0.2)^2 = 2.0646 kg m^2 (shank COM on the
           axis) and m d = 8.5 0.2 + 3.5 0.66 = 4.01 kg m: T = 1.43947 s */
        wm_leg_t leg = test_leg(2);
        wm_hip_t hip = hip_at(WM_R(0.0), WM_R(0.0), WM_R(0.0), WM_R(0.0));
        wm_real q[2] = {WM_R(0.02), WM_R(0.02)}, qd[2] = {WM_R(0.0), WM_R(0.0)}, qdd[2];
        const double T = 2.0 * 3.14159265358979 * sqrt(2.0646 / (4.01 * 9.81));
        const wm_real h = WM_R(2e-5);
        double t = 0.0, first = -1.0, last = -1.0;
        int crossings = 0, step;
        hip.v = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        leg.seg[1].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
        for (step = 0; step < 400000 && crossings < 5; ++step) {
            /* semi-implicit Euler is enough for a period measurement */
            wm_real tau[2], Q[2] = {WM_R(0.0), WM_R(0.0)}, kap = wm_leg_knee_flexion(q);
            wm_real prev = q[0];
            tau[0] = WM_R(0.0);
            tau[1] = WM_R(1e5) * kap + WM_R(50.0) * (qd[0] - qd[1]); /* knee torque on shank */
            wm_leg_add_joint_torques(&leg, tau, Q);
            (void)wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd, NULL);
            qd[0] += h * qdd[0];
            qd[1] += h * qdd[1];
            q[0] += h * qd[0];
            q[1] += h * qd[1];
            t += (double)h;
            if (prev > WM_R(0.0) && q[0] <= WM_R(0.0)) {
                if (first < 0.0) first = t;
                last = t;
                ++crossings;
            }
        }
        CHECK_EQ_INT(crossings, 5);
        CHECK_REL((last - first) / 4.0, T, 2e-3); /* descending crossings: one per period */
    }

    SECTION("leg: thigh driven by a PD hip torque (Unal III-F, Toronto MHSc eq 4)");
    {
        /* a two-segment leg on a fixed hip, its thigh tracking 0.3 rad by PD (K 400, C 40):
           after 3 s the thigh sits at the reference minus the static gravity error, which is
           the gravity torque of the hanging leg at that angle over K (solved here by
           iterating theta = ref - G(theta)/K) */
        wm_leg_t leg = test_leg(2);
        wm_hip_t hip = hip_at(WM_R(0.0), WM_R(0.0), WM_R(0.0), WM_R(0.0));
        wm_pd_t pd = {WM_R(400.0), WM_R(40.0), WM_R(0.0)};
        wm_real q[2] = {WM_R(0.0), WM_R(0.0)}, qd[2] = {WM_R(0.0), WM_R(0.0)}, qdd[2];
        double th = 0.3;
        int step, it;
        hip.v = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        leg.seg[1].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
        for (step = 0; step < 30000; ++step) { /* semi-implicit Euler, 0.1 ms, shank damped */
            wm_real tau[2], Q[2] = {WM_R(0.0), WM_R(0.0)};
            tau[0] = wm_pd_torque(&pd, WM_R(0.3), WM_R(0.0), q[0], qd[0]).f;
            tau[1] = WM_R(-2.0) * (qd[1] - qd[0]); /* a little knee damping settles the shank */
            wm_leg_add_joint_torques(&leg, tau, Q);
            (void)wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd, NULL);
            qd[0] += WM_R(1e-4) * qdd[0];
            qd[1] += WM_R(1e-4) * qdd[1];
            q[0] += WM_R(1e-4) * qd[0];
            q[1] += WM_R(1e-4) * qd[1];
        }
        /* at rest the shank hangs vertically (theta2 = 0): thigh gravity torque
           (8.5 0.2 + 3.5 0.46) 9.81 sin(theta) balances 400 (0.3 - theta) */
        for (it = 0; it < 100; ++it) th = 0.3 - (8.5 * 0.2 + 3.5 * 0.46) * 9.81 * sin(th) / 400.0;
        CHECK_NEAR(q[0], th, TOL(1e-6, 1e-4));
        CHECK_NEAR(q[1], 0.0, TOL(1e-6, 1e-4));
    }

    SECTION("leg: floating hip");
    {
        /* (1) the floating solution satisfies the prescribed-hip equations with its own hip
           acceleration, and the hip's own equation of motion */
        wm_leg_t leg = test_leg(3);
        const wm_real m_hip = WM_R(60.0);
        wm_real q[3] = {WM_R(0.4), WM_R(0.1), WM_R(1.3)}, qd[3] = {WM_R(1.5), WM_R(-2.0), WM_R(0.7)};
        wm_real Q[5] = {WM_R(30.0), WM_R(500.0), WM_R(0.0), WM_R(0.0), WM_R(0.0)}, acc[5], Qleg[3];
        wm_real tau[3] = {WM_R(20.0), WM_R(-5.0), WM_R(2.0)};
        wm_hip_t hip = hip_at(WM_R(0.0), WM_R(1.0), WM_R(0.0), WM_R(0.0));
        wm_vec2 grf = wm_vec2_make(WM_R(-40.0), WM_R(300.0));
        double px0, px1, e0, e1;
        int step, i, ok = 1;
        wm_leg_add_joint_torques(&leg, tau, Q + 2);
        wm_leg_floating_add_point_force(&leg, q, 2, leg.seg[2].distal, grf, Q);
        CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, m_hip, q, qd, Q, acc), WM_OK);
        hip.a = wm_vec2_make(acc[0], acc[1]);
        CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, &hip, q, qd, acc + 2, Qleg), WM_OK);
        for (i = 0; i < 3; ++i) CHECK_NEAR(Qleg[i], Q[2 + i], TOL(1e-9, 2e-2));
        {
            /* Newton for the whole body: the sum over all masses of m a equals the external
               forces (30, 500 at the hip; the GRF at the foot) plus the weight */
            double fx = 0.0, fz = 0.0, m_all = 60.0;
            for (i = 0; i < 3; ++i) {
                wm_vec2 J[4];
                wm_real qdd[3] = {acc[2], acc[3], acc[4]};
                double ax = (double)acc[0], az = (double)acc[1];
                int j;
                wm_leg_point_jacobian(&leg, q, i, leg.seg[i].com, J);
                for (j = 0; j <= i; ++j) {
                    wm_vec2 r = wm_vec2_rotate(j < i ? leg.seg[j].distal : leg.seg[i].com, q[j]);
                    ax += (double)(J[j].x * qdd[j]) - (double)(r.x * qd[j] * qd[j]);
                    az += (double)(J[j].z * qdd[j]) - (double)(r.z * qd[j] * qd[j]);
                }
                fx += (double)leg.seg[i].mass * ax;
                fz += (double)leg.seg[i].mass * az;
                m_all += (double)leg.seg[i].mass;
            }
            fx += 60.0 * (double)acc[0];
            fz += 60.0 * (double)acc[1];
            CHECK_NEAR(fx, 30.0 - 40.0, TOL(1e-9, 1e-2));
            CHECK_NEAR(fz, 500.0 + 300.0 - 9.81 * m_all, TOL(1e-9, 2e-2));
        }
        /* (2) free fall at rest: the hip falls at g and nothing turns */
        qd[0] = qd[1] = qd[2] = WM_R(0.0);
        for (i = 0; i < 5; ++i) Q[i] = WM_R(0.0);
        CHECK_EQ_INT(wm_leg_floating_forward_dynamics(&leg, m_hip, q, qd, Q, acc), WM_OK);
        CHECK_NEAR(acc[1], -9.81, TOL(1e-12, 1e-5));
        CHECK_NEAR(acc[0], 0.0, TOL(1e-12, 1e-5));
        CHECK_NEAR(acc[3], 0.0, TOL(1e-12, 1e-5));
        /* (3) no external force but gravity, no torques: horizontal momentum and energy are
           conserved over 2 s (RK4 by hand at 1 ms) */
        {
            /* state st = (x, z, theta1..3, then their rates) */
            wm_real pos[5], vel[5], k1[10], k2[10], k3[10], k4[10], tmp[10], st[10];
            wm_real *ks[4] = {k1, k2, k3, k4};
            const wm_real c[4] = {WM_R(0.0), WM_R(0.5), WM_R(0.5), WM_R(1.0)}, h = WM_R(1e-3);
            pos[0] = WM_R(0.0); pos[1] = WM_R(1.0); pos[2] = WM_R(0.4); pos[3] = WM_R(0.1); pos[4] = WM_R(1.3);
            vel[0] = WM_R(0.5); vel[1] = WM_R(0.2); vel[2] = WM_R(3.0); vel[3] = WM_R(-2.0); vel[4] = WM_R(1.0);
            for (i = 0; i < 5; ++i) {
                st[i] = pos[i];
                st[5 + i] = vel[i];
            }
            px0 = floating_momentum_x(&leg, m_hip, st);
            e0 = floating_energy(&leg, m_hip, st);
            for (step = 0; step < 2000; ++step) {
                int s2;
                for (s2 = 0; s2 < 4; ++s2) {
                    wm_real Qz[5] = {WM_R(0.0), WM_R(0.0), WM_R(0.0), WM_R(0.0), WM_R(0.0)}, a[5];
                    for (i = 0; i < 10; ++i) tmp[i] = st[i] + (s2 ? c[s2] * h * ks[s2 - 1][i] : WM_R(0.0));
                    ok &= wm_leg_floating_forward_dynamics(&leg, m_hip, tmp + 2, tmp + 7, Qz, a) == WM_OK;
                    for (i = 0; i < 5; ++i) {
                        ks[s2][i] = tmp[5 + i];
                        ks[s2][5 + i] = a[i];
                    }
                }
                for (i = 0; i < 10; ++i)
                    st[i] += h / WM_R(6.0) * (k1[i] + WM_R(2.0) * (k2[i] + k3[i]) + k4[i]);
            }
            px1 = floating_momentum_x(&leg, m_hip, st);
            e1 = floating_energy(&leg, m_hip, st);
            CHECK(ok);
            CHECK_NEAR(px1, px0, TOL(1e-9, 1e-3));
            CHECK_REL(e1, e0, TOL(1e-8, 1e-4));
        }
    }

    SECTION("leg: bad input");
    {
        wm_leg_t leg = test_leg(2);
        wm_hip_t hip = hip_at(WM_R(0.0), WM_R(0.0), WM_R(0.0), WM_R(0.0));
        wm_real q[2] = {WM_R(0.0), (wm_real)NAN}, qd[2] = {WM_R(0.0), WM_R(0.0)}, qdd[2], Q[2];
        CHECK_EQ_INT(wm_leg_check(&leg), WM_OK);
        CHECK_EQ_INT(wm_leg_inverse_dynamics(&leg, &hip, q, qd, qd, Q), WM_ENONFINITE);
        q[1] = WM_R(0.0);
        leg.seg[1].mass = WM_R(0.0);
        CHECK_EQ_INT(wm_leg_check(&leg), WM_EDOMAIN);
        leg.seg[1].inertia = WM_R(0.0);
        leg.seg[1].com = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        Q[0] = Q[1] = WM_R(0.0);
        /* a massless, inertia-free shank: the free block of M is singular */
        CHECK_EQ_INT(wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd, NULL), WM_ESINGULAR);
        leg.n = 5;
        CHECK_EQ_INT(wm_leg_check(&leg), WM_EDOMAIN);
    }
}

static void test_knees(void)
{
    SECTION("3R60 elements (Timmers Table B-1)");
    {
        wm_r3r60_element_t st = wm_r3r60_stance_element(0), sw = wm_r3r60_swing_element(0);
        wm_r3r60_t knee = wm_r3r60_default(0);
        wm_r3r60_out o;
        CHECK_EQ_INT(wm_r3r60_element_check(&st), WM_OK);
        CHECK_EQ_INT(wm_r3r60_check(&knee), WM_OK);
        /* stance element compressed 1 mm, compressing at 2 mm/s (120 mm/min, in the fit range):
           130e3 (-0.001) - 2.1443 - 885.0653 * 0.002 = -130 - 2.1443 - 1.7701 = -133.9144 N */
        CHECK_NEAR(wm_r3r60_element_force(&st, WM_R(0.08825), WM_R(-0.002)).f, -133.9144,
                   TOL(2e-3, 2e-2));
        /* swing element stretched 0.5 mm, extending at 1 mm/s:
           18.75e3 * 0.0005 + 146.3288 - 8.8085 = 9.375 + 137.5203 = 146.8953 N */
        CHECK_NEAR(wm_r3r60_element_force(&sw, WM_R(0.0901), WM_R(0.001)).f, 146.8953,
                   TOL(2e-2, 5e-2));
        CHECK_NEAR(wm_r3r60_element_force(&sw, WM_R(0.0901), WM_R(0.001)).df_dx, 18750.0, 0.0);
        /* knee straight and still: both elements at slack, no torque */
        o = wm_r3r60_knee(&knee, WM_R(0.0), WM_R(0.0), WM_R(0.0), WM_R(0.0));
        CHECK_NEAR(o.x_swing, 0.0896, TOL(1e-12, 1e-7));
        CHECK_NEAR(o.x_stance, 0.08925, TOL(1e-12, 1e-7));
        CHECK_NEAR(o.tau_knee, 0.0, 1e-9);
        /* flexing at 1 rad/s from straight: the swing element compresses at 15 mm/s (moment arm
           15 mm); knee torque = -F dl/dkappa - friction: F = -213.5932 s - 4927.5 (-0.015)
           with s ~ -1 -> -139.68 N; tau = -(-139.68)(-0.015) - 0.13465 = -2.2299 N m */
        o = wm_r3r60_knee(&knee, WM_R(0.0), WM_R(1.0), WM_R(0.0), WM_R(0.0));
        CHECK_NEAR(o.xd_swing, -0.015, TOL(1e-12, 1e-7));
        CHECK_NEAR(o.f_swing, -213.5932 + 4927.5 * 0.015, TOL(1e-4, 1e-2));
        CHECK_NEAR(o.tau_knee, -(213.5932 - 4927.5 * 0.015) * 0.015 - 0.00235 / 0.017453292519943295,
                   TOL(1e-5, 1e-3));
        /* passive reading of the swing element: above 0.0433 m/s the printed law pushes */
        CHECK(wm_r3r60_element_force(&sw, WM_R(0.0896), WM_R(-0.1)).f > WM_R(0.0));
        sw = wm_r3r60_swing_element(1);
        CHECK_NEAR(wm_r3r60_element_force(&sw, WM_R(0.0896), WM_R(-0.1)).f, 0.0, 0.0);
        /* element length derivative is the moment arm by finite difference */
        {
            wm_real dl;
            (void)wm_two_point_length(knee.swing_top, knee.swing_bottom, WM_R(0.6), &dl);
            CHECK_DERIV(wm_two_point_length(knee.swing_top, knee.swing_bottom, k, NULL), k, WM_R(0.6),
                        WM_R(1e-4), dl, TOL(1e-8, 1e-3));
        }
    }

    SECTION("All-Terrain knee (Toronto MHSc ch 5)");
    {
        wm_atk_t at = wm_atk_default(WM_ATK_SPRING_11KN);
        wm_stiction_state st = {WM_SLIP, WM_R(0.0)};
        wm_atk_out o;
        wm_real l0, dl;
        CHECK_EQ_INT(wm_atk_check(&at), WM_OK);
        CHECK_NEAR(wm_atk_default(WM_ATK_SPRING_8KN).assist.k, 8000.0, 0.0);
        CHECK_NEAR(wm_atk_default(WM_ATK_SPRING_14KN).assist.k, 14000.0, 0.0);
        /* profile at 0: 0.3 - 0.1 + 0.02 = 0.22 N m; flexing fast it resists: about -0.22 */
        o = wm_atk_torque(&at, &st, WM_R(0.0), WM_R(5.0), WM_R(0.0));
        CHECK_NEAR(o.tau_profile, -0.22 * 5.0 / sqrt(25.0 + 0.0025), TOL(1e-9, 1e-5));
        CHECK_NEAR(o.tau_uniform, -0.2, TOL(1e-12, 1e-6)); /* slipping: kinetic level */
        /* assist at full extension: stretched 2 mm beyond its free length: F = 11000 * 0.002 =
           22 N, moment arm from the geometry: top (0.012, 0.01), bottom (0, -0.06) */
        l0 = wm_two_point_length(at.assist_top, at.assist_bottom, WM_R(0.0), &dl);
        CHECK_NEAR(l0, sqrt(0.012 * 0.012 + 0.07 * 0.07), TOL(1e-12, 1e-7));
        /* dl/dkappa = d . perp(top) / l = (0.012, 0.07) . (-0.01, 0.012) / l */
        CHECK_NEAR(dl, (0.012 * -0.01 + 0.07 * 0.012) / sqrt(0.012 * 0.012 + 0.07 * 0.07), TOL(1e-12, 1e-7));
        CHECK_NEAR(o.tau_assist, -22.0 * (double)dl, TOL(1e-10, 1e-5));
        CHECK(o.tau_assist < WM_R(0.0)); /* it extends the knee */
        /* continuity of the torque in the angle (the profile and the spring are smooth) */
        {
            wm_stiction_state s1 = {WM_SLIP, WM_R(1.0)}, s2 = {WM_SLIP, WM_R(1.0)};
            wm_real a = WM_R(0.7), e = WM_R(1e-6);
            wm_atk_out o1 = wm_atk_torque(&at, &s1, a - e, WM_R(1.0), WM_R(0.0));
            wm_atk_out o2 = wm_atk_torque(&at, &s2, a + e, WM_R(1.0), WM_R(0.0));
            CHECK_NEAR(o1.tau, o2.tau, TOL(1e-5, 1e-4)); /* slope ~1 N m/rad over 2e-6 rad */
        }
        /* at rest with a small applied torque the stiction holds: uniform friction balances it */
        st.mode = WM_STICK;
        st.v_prev = WM_R(0.0);
        o = wm_atk_torque(&at, &st, WM_R(0.5), WM_R(0.0), WM_R(0.1));
        CHECK_NEAR(o.tau, 0.0 - 0.1, TOL(1e-12, 1e-6)); /* everything on the knee cancels */
        at.profile_v_eps = WM_R(0.0);
        CHECK_EQ_INT(wm_atk_check(&at), WM_EDOMAIN);
    }

    SECTION("soft joint limits");
    {
        wm_limit_t lim = wm_limit_preset_get(WM_LIMIT_TEST_PLATFORM_KNEE);
        wm_force f;
        CHECK_EQ_INT(wm_limit_check(&lim), WM_OK);
        CHECK_NEAR(lim.hi, 70.0 * 0.017453292519943295, TOL(1e-15, 1e-7));
        CHECK_NEAR(wm_limit_torque(&lim, WM_R(0.5), WM_R(3.0)).f, 0.0, 0.0); /* inside */
        /* 0.1 rad past 70 deg moving further at 1 rad/s: -100 0.1 - 2 1 = -12 N m */
        f = wm_limit_torque(&lim, lim.hi + WM_R(0.1), WM_R(1.0));
        CHECK_NEAR(f.f, -12.0, TOL(1e-12, 1e-5));
        CHECK_NEAR(f.df_dx, -100.0, 0.0);
        /* leaving fast: the damping would pull it in; the torque is held at zero instead */
        CHECK_NEAR(wm_limit_torque(&lim, lim.hi + WM_R(0.01), WM_R(-5.0)).f, 0.0, 0.0);
        /* below 0: pushes up */
        CHECK_NEAR(wm_limit_torque(&lim, WM_R(-0.05), WM_R(0.0)).f, 5.0, TOL(1e-12, 1e-5));
        lim = wm_limit_preset_get(WM_LIMIT_SEED004_KNEE_FLEXION);
        CHECK(!lim.has_hi && lim.has_lo);
        CHECK_NEAR(lim.lo, 0.017453292519943295, TOL(1e-15, 1e-8));
        lim = wm_limit_preset_get(WM_LIMIT_SEED004_ANKLE);
        CHECK_NEAR(lim.lo, -40.0 * 0.017453292519943295, TOL(1e-14, 1e-6));
        lim.lo = lim.hi + WM_R(1.0);
        CHECK_EQ_INT(wm_limit_check(&lim), WM_EDOMAIN);
    }
}

static wm_real profile_rate(const wm_profile_t *p, wm_real t)
{
    wm_real d;
    (void)wm_profile_eval(p, t, &d, NULL);
    return d;
}

static void test_profiles(void)
{
    static const wm_real kt[4] = {WM_R(0.0), WM_R(0.5), WM_R(1.0), WM_R(2.0)};
    static const wm_real ky[4] = {WM_R(0.0), WM_R(1.0), WM_R(0.0), WM_R(0.0)};
    wm_profile_t p;
    wm_real yd, ydd;
    SECTION("keyframe profiles");
    p.t = kt;
    p.y = ky;
    p.n = 4;
    p.mode = WM_PROFILE_LINEAR;
    p.periodic = 0;
    CHECK_EQ_INT(wm_profile_check(&p), WM_OK);
    CHECK_NEAR(wm_profile_eval(&p, WM_R(0.25), &yd, NULL), 0.5, TOL(1e-15, 1e-7));
    CHECK_NEAR(yd, 2.0, TOL(1e-14, 1e-6));
    CHECK_NEAR(wm_profile_eval(&p, WM_R(5.0), &yd, NULL), 0.0, 0.0); /* holds the end */
    p.mode = WM_PROFILE_SMOOTHSTEP;
    /* smoothstep 3 s^2 - 2 s^3 at s = 0.5 is 0.5; slope 6 s (1 - s)/dt = 1.5/0.5 = 3 */
    CHECK_NEAR(wm_profile_eval(&p, WM_R(0.25), &yd, &ydd), 0.5, TOL(1e-15, 1e-7));
    CHECK_NEAR(yd, 3.0, TOL(1e-13, 1e-5));
    CHECK_NEAR(ydd, 0.0, TOL(1e-12, 1e-4));
    CHECK_NEAR(wm_profile_eval(&p, WM_R(0.5), &yd, NULL), 1.0, TOL(1e-15, 1e-7));
    CHECK_NEAR(yd, 0.0, TOL(1e-13, 1e-5)); /* zero velocity at the keyframe */
    p.mode = WM_PROFILE_CATMULL_ROM;
    /* the slope at keyframe 1 is (0 - 0)/(1 - 0) = 0, at keyframe 2 (0 - 1)/1.5 */
    (void)wm_profile_eval(&p, WM_R(1.0), &yd, NULL);
    CHECK_NEAR(yd, -1.0 / 1.5, TOL(1e-12, 1e-5));
    {
        wm_real d1, d2;
        (void)wm_profile_eval(&p, WM_R(0.7), &d1, &d2);
        CHECK_DERIV(wm_profile_eval(&p, x, NULL, NULL), x, WM_R(0.7), WM_R(1e-5), d1, TOL(1e-7, 1e-2));
        CHECK_DERIV(profile_rate(&p, x), x, WM_R(0.7), WM_R(1e-5), d2, TOL(1e-6, 5e-2));
    }
    /* periodic: one period later the same value and slope */
    p.periodic = 1;
    {
        static const wm_real py[4] = {WM_R(0.0), WM_R(1.0), WM_R(-1.0), WM_R(0.0)};
        wm_real y1, y2, s1, s2;
        p.y = py;
        y1 = wm_profile_eval(&p, WM_R(0.3), &s1, NULL);
        y2 = wm_profile_eval(&p, WM_R(4.3), &s2, NULL);
        CHECK_NEAR(y1, y2, TOL(1e-12, 1e-5));
        CHECK_NEAR(s1, s2, TOL(1e-10, 1e-4));
        y2 = wm_profile_eval(&p, WM_R(-1.7), NULL, NULL);
        CHECK_NEAR(y1, y2, TOL(1e-12, 1e-5));
    }
    {
        static const wm_real bad_t[3] = {WM_R(0.0), WM_R(1.0), WM_R(1.0)};
        p.t = bad_t;
        p.n = 3;
        CHECK_EQ_INT(wm_profile_check(&p), WM_EDOMAIN); /* times must increase */
    }

    SECTION("Fourier fit");
    {
        /* samples of 1 + 0.5 cos(w t) - 0.25 sin(3 w t) over one period are fitted exactly */
        wm_real y[40];
        wm_fourier_t f;
        int i;
        for (i = 0; i < 40; ++i) {
            double ph = 2.0 * 3.14159265358979323846 * i / 40.0;
            y[i] = (wm_real)(1.0 + 0.5 * cos(ph) - 0.25 * sin(3.0 * ph));
        }
        CHECK_EQ_INT(wm_fourier_fit(y, 40, WM_R(0.8), 5, &f), WM_OK);
        CHECK_NEAR(f.a0, 1.0, TOL(1e-14, 1e-6));
        CHECK_NEAR(f.a[0], 0.5, TOL(1e-14, 1e-6));
        CHECK_NEAR(f.b[2], -0.25, TOL(1e-14, 1e-6));
        CHECK_NEAR(f.a[1], 0.0, TOL(1e-14, 1e-6));
        CHECK_NEAR(f.w, 2.0 * 3.14159265358979323846 / 0.8, TOL(1e-12, 1e-5));
        /* the derivative in time: d/dt at t = 0 is -0.25 * 3 w */
        {
            wm_real d1;
            (void)wm_fourier_eval(&f, WM_R(0.0), &d1, NULL);
            CHECK_NEAR(d1, -0.75 * 2.0 * 3.14159265358979323846 / 0.8, TOL(1e-12, 1e-4));
        }
        CHECK_EQ_INT(wm_fourier_fit(y, 10, WM_R(0.8), 5, &f), WM_EDOMAIN); /* n > 2 terms */
    }
}

static void test_metrics(void)
{
    int i;
    SECTION("MAE, RMSE, SI, ASI");
    {
        /* e = ref - sim = (1, -1, 2, -2): MAE 1.5, RMSE sqrt(10/4), max 2, min -2 */
        const wm_real ref[4] = {WM_R(1.0), WM_R(2.0), WM_R(3.0), WM_R(4.0)};
        const wm_real sim[4] = {WM_R(0.0), WM_R(3.0), WM_R(1.0), WM_R(6.0)};
        wm_error_stats e;
        wm_real v;
        CHECK_EQ_INT(wm_gait_error(ref, sim, 4, &e), WM_OK);
        CHECK_NEAR(e.mae, 1.5, TOL(1e-15, 1e-7));
        CHECK_NEAR(e.rmse, sqrt(2.5), TOL(1e-15, 1e-6));
        CHECK_NEAR(e.max, 2.0, 0.0);
        CHECK_NEAR(e.min, -2.0, 0.0);
        CHECK_EQ_INT(wm_gait_error(ref, sim, 0, &e), WM_EDOMAIN);
        /* L = 0.6, R = 0.4: SI = |0.2| / 0.5 * 100 = 40 %; ASI = +40 %; swapped, ASI = -40 % */
        CHECK_EQ_INT(wm_gait_si(WM_R(0.4), WM_R(0.6), &v), WM_OK);
        CHECK_NEAR(v, 40.0, TOL(1e-12, 1e-4));
        CHECK_EQ_INT(wm_gait_asi(WM_R(0.6), WM_R(0.4), &v), WM_OK);
        CHECK_NEAR(v, 40.0, TOL(1e-12, 1e-4));
        CHECK_EQ_INT(wm_gait_asi(WM_R(0.4), WM_R(0.6), &v), WM_OK);
        CHECK_NEAR(v, -40.0, TOL(1e-12, 1e-4));
        CHECK_EQ_INT(wm_gait_si(WM_R(1.0), WM_R(-1.0), &v), WM_ESINGULAR);
    }

    SECTION("stride resampling");
    {
        /* a sinusoid sampled at 1 kHz over 1.23 s, resampled from 0.1 s to 1.087 s onto the 2 %
           grid: each point within 1e-6 of the exact value */
        static wm_real t[1231], x[1231];
        wm_real out[51];
        double worst = 0.0;
        for (i = 0; i < 1231; ++i) {
            t[i] = WM_R(0.001) * (wm_real)i;
            x[i] = (wm_real)sin(2.0 * 3.14159265358979323846 * 1.013 * (double)t[i]);
        }
        CHECK_EQ_INT(wm_gait_resample(t, x, 1231, WM_R(0.1), WM_R(1.087), out, 51), WM_OK);
        for (i = 0; i < 51; ++i) {
            double ti = (double)(WM_R(0.1) + (WM_R(1.087) - WM_R(0.1)) * (wm_real)i / WM_R(50.0));
            double e = fabs((double)out[i] - sin(2.0 * 3.14159265358979323846 * 1.013 * ti));
            if (e > worst) worst = e;
        }
        CHECK(worst < TOL(1e-6, 2e-6));
        CHECK_EQ_INT(wm_gait_resample(t, x, 1231, WM_R(0.1), WM_R(2.0), out, 51), WM_EDOMAIN);
    }

    SECTION("events: heel strikes, toe-offs, Zeni, cadence");
    {
        /* a force that is on for 6 samples and off for 4, four times */
        wm_real fz[40], marker[10], sacrum[10], hs_t[3] = {WM_R(0.2), WM_R(1.3), WM_R(2.4)}, cad;
        int hs[8], to[8], nh, nt;
        for (i = 0; i < 40; ++i) fz[i] = (i % 10) >= 1 && (i % 10) <= 6 ? WM_R(600.0) : WM_R(0.0);
        nh = wm_gait_heel_strikes(fz, 40, WM_R(20.0), hs, 8);
        nt = wm_gait_toe_offs(fz, 40, WM_R(20.0), to, 8);
        CHECK_EQ_INT(nh, 4);
        CHECK_EQ_INT(hs[0], 1);
        CHECK_EQ_INT(hs[3], 31);
        CHECK_EQ_INT(nt, 4);
        CHECK_EQ_INT(to[0], 7);
        for (i = 0; i < 10; ++i) {
            marker[i] = WM_R(0.1) * (wm_real)i - WM_R(0.3) * (wm_real)(i == 6);
            sacrum[i] = WM_R(0.1) * (wm_real)i + WM_R(0.2) * (wm_real)(i == 2);
        }
        CHECK_EQ_INT(wm_gait_zeni_toe_off(marker, sacrum, 0, 9), 6);   /* -0.3 at 6 */
        CHECK_EQ_INT(wm_gait_zeni_heel_strike(marker, sacrum, 3, 9), 3); /* ties: the first */
        /* strides of 1.1 s: 120 / 1.1 = 109.09 steps/min */
        CHECK_EQ_INT(wm_gait_cadence(hs_t, 3, &cad), WM_OK);
        CHECK_NEAR(cad, 120.0 / 1.1, TOL(1e-10, 1e-3));
    }

    SECTION("cyclogram");
    {
        /* the unit square traversed counter-clockwise: area 1, perimeter 4; a circle sampled
           at 400 points: area pi r^2 to the polygon's (n/2) sin(2 pi/n) r^2 */
        const wm_real hx[4] = {WM_R(0.0), WM_R(1.0), WM_R(1.0), WM_R(0.0)};
        const wm_real ky[4] = {WM_R(0.0), WM_R(0.0), WM_R(1.0), WM_R(1.0)};
        static wm_real cx[400], cy[400];
        wm_cyclogram c;
        CHECK_EQ_INT(wm_gait_cyclogram(hx, ky, 4, &c), WM_OK);
        CHECK_NEAR(c.area, 1.0, TOL(1e-15, 1e-7));
        CHECK_NEAR(c.perimeter, 4.0, TOL(1e-15, 1e-6));
        for (i = 0; i < 400; ++i) {
            cx[i] = (wm_real)(0.5 * cos(2.0 * 3.14159265358979323846 * i / 400.0));
            cy[i] = (wm_real)(0.5 * sin(2.0 * 3.14159265358979323846 * i / 400.0));
        }
        CHECK_EQ_INT(wm_gait_cyclogram(cx, cy, 400, &c), WM_OK);
        CHECK_NEAR(c.area, 200.0 * sin(2.0 * 3.14159265358979323846 / 400.0) * 0.25, TOL(1e-12, 1e-5));
    }

    SECTION("gait timing, impulses, cost of transport");
    {
        /* right HS 0, 1.1, 2.2; TO 0.66, 1.76; left HS 0.55, 1.65; left TO 0.11, 1.21:
           stance 0.66, swing 0.44, stride 1.1, step 0.55, double stance 0.11 */
        const wm_real hs[3] = {WM_R(0.0), WM_R(1.1), WM_R(2.2)}, to[2] = {WM_R(0.66), WM_R(1.76)};
        const wm_real ohs[2] = {WM_R(0.55), WM_R(1.65)}, oto[2] = {WM_R(0.11), WM_R(1.21)};
        wm_gait_timing g;
        wm_real t[11], fx[11], fz[11], cot, j;
        wm_impulses imp;
        wm_gait_cost_weights w = {WM_R(1.0), WM_R(2.0), WM_R(0.5), WM_R(3.0), WM_R(0.0)};
        wm_gait_cost_terms ct;
        CHECK_EQ_INT(wm_gait_timing_compute(hs, 3, to, 2, ohs, 2, oto, 2, &g), WM_OK);
        CHECK_EQ_INT(g.strides, 2);
        CHECK_NEAR(g.stance, 0.66, TOL(1e-12, 1e-6));
        CHECK_NEAR(g.swing, 0.44, TOL(1e-12, 1e-6));
        CHECK_NEAR(g.stride, 1.1, TOL(1e-12, 1e-6));
        CHECK_NEAR(g.step, 0.55, TOL(1e-12, 1e-6));
        CHECK_NEAR(g.double_stance, 0.11, TOL(1e-12, 1e-6));
        /* heel at 1.35 m landing with the other heel at 0.62 m: a 0.73 m step */
        CHECK_NEAR(wm_gait_step_length(WM_R(1.35), WM_R(0.62)), 0.73, TOL(1e-15, 1e-6));
        /* fx from -100 to +100 N linearly over 1 s, fz 700 N, body 70 kg: braking
           -100 * 0.5 / 2 / 70 = -0.357143, propelling +0.357143, vertical 10 N s/kg */
        for (i = 0; i <= 10; ++i) {
            t[i] = WM_R(0.1) * (wm_real)i;
            fx[i] = WM_R(-100.0) + WM_R(20.0) * (wm_real)i;
            fz[i] = WM_R(700.0);
        }
        CHECK_EQ_INT(wm_gait_impulses(t, fx, fz, 0, 10, WM_R(70.0), &imp), WM_OK);
        CHECK_NEAR(imp.braking, -25.0 / 70.0, TOL(1e-12, 1e-5));
        CHECK_NEAR(imp.propelling, 25.0 / 70.0, TOL(1e-12, 1e-5));
        CHECK_NEAR(imp.vertical, 10.0, TOL(1e-12, 1e-5));
        CHECK_NEAR(wm_gait_peak(fx, 0, 10), 100.0, TOL(1e-12, 1e-4));
        /* 2800 J over 10 m by 70 kg: 4 J/(kg m) */
        CHECK_EQ_INT(wm_gait_cost_of_transport(WM_R(2800.0), WM_R(70.0), WM_R(6.0), WM_R(8.0), &cot), WM_OK);
        CHECK_NEAR(cot, 4.0, TOL(1e-12, 1e-5));
        CHECK_EQ_INT(wm_gait_cost_of_transport(WM_R(1.0), WM_R(70.0), WM_R(0.0), WM_R(0.0), &cot),
                     WM_ESINGULAR);
        /* J = 1 * 4 + 2 * |1.1 - 1.2| + 0.5 * 10 + 3 * (20/10 - 1) = 4 + 0.2 + 5 + 3 = 12.2 */
        ct.cot = WM_R(4.0);
        ct.v_avg = WM_R(1.1);
        ct.v_ref = WM_R(1.2);
        ct.stop_torque_sum = WM_R(10.0);
        ct.t_sim = WM_R(20.0);
        ct.t_end = WM_R(10.0);
        ct.dh_max = WM_R(7.0);
        CHECK_EQ_INT(wm_gait_cost(&w, &ct, &j), WM_OK);
        CHECK_NEAR(j, 12.2, TOL(1e-12, 1e-5));
    }

    SECTION("natural frequencies (Timmers D-14..D-23)");
    {
        /* Table A-1 data; the foot at 0.46 m (reading 7); CMG 1 kg at 0.25 m with
           I_C,gamma0,y = sin^2(70) 1.2e-3 + cos^2(70) 6.02e-4 */
        const wm_body_t healthy[2] = {{WM_R(3.5), WM_R(0.05), WM_R(0.2)}, {WM_R(1.25), WM_R(0.005), WM_R(0.46)}};
        const wm_body_t prosthetic[3] = {{WM_R(0.2), WM_R(0.002), WM_R(0.2)},
                                         {WM_R(0.55), WM_R(0.0016667), WM_R(0.46)},
                                         {WM_R(1.0), WM_R(0.0), WM_R(0.25)}};
        const double s70 = sin(70.0 * 0.017453292519943295), c70 = cos(70.0 * 0.017453292519943295);
        wm_body_t b;
        wm_body_t with_cmg[3];
        wm_real w;
        b = wm_pendulum_combine(healthy, 2);
        CHECK_NEAR(b.inertia, 0.4595, TOL(1e-12, 1e-6));     /* D-15 (0.46 printed) */
        CHECK_NEAR(b.d, 1.275 / 4.75, TOL(1e-12, 1e-6));     /* D-16 (0.27 printed) */
        CHECK_EQ_INT(wm_pendulum_frequency(&b, WM_R(9.81), &w), WM_OK);
        CHECK_NEAR(w, 5.22, 0.005);                          /* D-17 */
        b = wm_pendulum_combine(prosthetic, 2);
        CHECK_EQ_INT(wm_pendulum_frequency(&b, WM_R(9.81), &w), WM_OK);
        CHECK_NEAR(w, 4.74, 0.005);                          /* D-20 */
        with_cmg[0] = prosthetic[0];
        with_cmg[1] = prosthetic[1];
        with_cmg[2] = prosthetic[2];
        with_cmg[2].inertia = (wm_real)(s70 * s70 * 1.2e-3 + c70 * c70 * 6.02e-4);
        b = wm_pendulum_combine(with_cmg, 3);
        CHECK_EQ_INT(wm_pendulum_frequency(&b, WM_R(9.81), &w), WM_OK);
        CHECK_NEAR(w, 5.27, 0.005);                          /* D-23 */
        CHECK_NEAR(b.d, (0.04 + 0.253 + 0.25) / 1.75, TOL(1e-12, 1e-6)); /* D-22 */
        b.inertia = WM_R(0.0);
        CHECK_EQ_INT(wm_pendulum_frequency(&b, WM_R(9.81), &w), WM_EDOMAIN);
        CHECK_EQ_INT(wm_body_check(&healthy[0]), WM_OK);
        b.mass = WM_R(-1.0);
        CHECK_EQ_INT(wm_body_check(&b), WM_EDOMAIN);
    }

    SECTION("segment distance (Timmers E-1..E-8)");
    {
        wm_vec3 a1 = {WM_R(0.0), WM_R(0.0), WM_R(0.0)}, a2 = {WM_R(1.0), WM_R(0.0), WM_R(0.0)};
        wm_vec3 b1 = {WM_R(0.5), WM_R(-1.0), WM_R(0.3)}, b2 = {WM_R(0.5), WM_R(1.0), WM_R(0.3)};
        wm_vec3 c1, c2;
        /* crossing skew segments 0.3 apart, closest at (0.5, 0, 0) and (0.5, 0, 0.3) */
        CHECK_NEAR(wm_segment_distance(a1, a2, b1, b2, &c1, &c2), 0.3, TOL(1e-14, 1e-6));
        CHECK_NEAR(c1.x, 0.5, TOL(1e-14, 1e-6));
        CHECK_NEAR(c2.z, 0.3, TOL(1e-14, 1e-6));
        /* the other segment moved beyond a2: the closest point clamps to the end (1, 0, 0) and
           the distance is |(2, 0, 0.3) - (1, 0, 0)| = sqrt(1.09) */
        b1.x = b2.x = WM_R(2.0);
        CHECK_NEAR(wm_segment_distance(a1, a2, b1, b2, NULL, NULL), sqrt(1.09), TOL(1e-14, 1e-6));
        /* parallel segments 0.2 apart with overlap */
        b1 = wm_vec3_make(WM_R(0.5), WM_R(0.2), WM_R(0.0));
        b2 = wm_vec3_make(WM_R(3.0), WM_R(0.2), WM_R(0.0));
        CHECK_NEAR(wm_segment_distance(a1, a2, b1, b2, NULL, NULL), 0.2, TOL(1e-14, 1e-6));
        /* parallel, end to end: (1, 0, 0) to (1.5, 0, 0) */
        b1 = wm_vec3_make(WM_R(1.5), WM_R(0.0), WM_R(0.0));
        b2 = wm_vec3_make(WM_R(2.5), WM_R(0.0), WM_R(0.0));
        CHECK_NEAR(wm_segment_distance(a1, a2, b1, b2, NULL, NULL), 0.5, TOL(1e-14, 1e-6));
    }

    SECTION("rough terrain (Timmers E-2)");
    {
        wm_real h1[50], h2[50], mx = WM_R(0.0);
        wm_rng r = wm_rng_seed(1);
        /* xorshift32 (13, 17, 5) from 1: 270369, then 67634689 (hand-stepped) */
        CHECK_EQ_INT((long)wm_rng_next(&r), 270369L);
        CHECK_EQ_INT((long)wm_rng_next(&r), 67634689L);
        CHECK_EQ_INT(wm_terrain_rough(42, 50, WM_R(0.01), h1), WM_OK);
        CHECK_EQ_INT(wm_terrain_rough(42, 50, WM_R(0.01), h2), WM_OK);
        for (i = 0; i < 50; ++i) {
            CHECK(h1[i] == h2[i]);
            if (wm_fabs(h1[i]) > mx) mx = wm_fabs(h1[i]);
        }
        CHECK_NEAR(mx, 0.01, TOL(1e-15, 1e-8)); /* scaled: the largest departure is 1 cm */
        CHECK_NEAR(wm_terrain_height(h1, 50, WM_R(10.0), WM_R(1.0), WM_R(5.0)), 0.0, 0.0);
        CHECK_NEAR(wm_terrain_height(h1, 50, WM_R(10.0), WM_R(1.0), WM_R(12.5)), h1[2], 0.0);
        CHECK_NEAR(wm_terrain_height(h1, 50, WM_R(10.0), WM_R(1.0), WM_R(70.0)), 0.0, 0.0);
    }
}

/* WalkMECH leg inputs from Winter's natural-cadence ensemble: the thigh tracks a Fourier fit
   of the hip angle over a 1.1 s stride, the sound leg's GRF (75 kg) is the ensemble's, half a
   stride later (periodic linear profiles). */
typedef struct wl_inputs_t {
    wm_fourier_t thigh;
    wm_profile_t fz, fx;
    wm_real t_knots[51], fz_n[51], fx_n[51];
} wl_inputs_t;

static void wl_inputs(void *ctx, wm_real t, wm_real *thigh, wm_real *rate, wm_vec2 *f)
{
    const wl_inputs_t *in = (const wl_inputs_t *)ctx;
    const wm_real later = t + WM_R(0.55);
    *thigh = wm_fourier_eval(&in->thigh, t, rate, NULL);
    *f = wm_vec2_make(wm_profile_eval(&in->fx, later, NULL, NULL), wm_profile_eval(&in->fz, later, NULL, NULL));
}

static void wl_inputs_init(wl_inputs_t *in)
{
    wm_real hip[50];
    int i;
    for (i = 0; i < 51; ++i) {
        in->t_knots[i] = WM_R(1.1) * (wm_real)i / WM_R(50.0);
        in->fz_n[i] = WM_R(75.0) * winter_grf_z[i];
        in->fx_n[i] = WM_R(75.0) * winter_grf_x[i];
        if (i < 50) hip[i] = winter_hip_deg[i] * WM_DEG;
    }
    (void)wm_fourier_fit(hip, 50, WM_R(1.1), 8, &in->thigh);
    in->fz.t = in->fx.t = in->t_knots;
    in->fz.y = in->fz_n;
    in->fx.y = in->fx_n;
    in->fz.n = in->fx.n = 51;
    in->fz.mode = in->fx.mode = WM_PROFILE_LINEAR;
    in->fz.periodic = in->fx.periodic = 1;
}

/* One 1.1 s stride of the WalkMECH leg m on Winter's inputs with RK4 at h, the mode updated at
   every event: its books' error (the work of all forces less the booked releases less the
   change of mechanical energy, J), with what the run saw. */
typedef struct wl_stride_run {
    double book_error;
    int ok, finite, contact_seen, events;
    wm_real z_end;
} wl_stride_run;

static wl_stride_run wl_stride(const wm_walkmech_leg_t *m, wl_inputs_t *inputs, wm_real h)
{
    wl_stride_run r;
    wm_walkmech_sim sim;
    wm_real y[WM_WL_N], work[WM_RK4_WORK_LEN(WM_WL_N)], t = WM_R(0.0), t_end;
    const wm_guard_fn *guards;
    const int ng = wm_walkmech_leg_guards(&guards);
    const wm_real t_stop = WM_R(1.1);
    wm_walkmech_leg_out o;
    wm_rk4 s;
    double e0, e1, released = 0.0, work_sum;
    int i;
    r.ok = r.finite = 1;
    r.contact_seen = r.events = 0;
    memset(&sim, 0, sizeof sim); /* no sim knee */
    sim.model = m;
    sim.input = wl_inputs;
    sim.input_ctx = inputs;
    sim.mode = wm_walkmech_leg_mode_init();
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    y[WM_WL_THIGH] = wm_fourier_eval(&inputs->thigh, WM_R(0.0), &y[WM_WL_W_THIGH], NULL);
    y[WM_WL_SHANK] = y[WM_WL_FOOT] = y[WM_WL_THIGH]; /* heel strike: knee straight */
    y[WM_WL_W_SHANK] = y[WM_WL_W_FOOT] = y[WM_WL_W_THIGH];
    y[WM_WL_SLIDER] = m->dev.slider_back_inner;
    y[WM_WL_VX] = WM_R(1.28);
    (void)wm_walkmech_leg_eval(&sim, WM_R(0.0), y, NULL, &o);
    y[WM_WL_Z] = o.ground.heel_d - WM_R(0.001);
    released += (double)wm_walkmech_leg_update_mode(&sim, t, y);
    e0 = (double)wm_walkmech_leg_energy(&sim, y);
    s = wm_rk4_make(WM_WL_N, wm_walkmech_leg_rhs, &sim, work);
    while (t < t_stop && r.ok) {
        int which;
        wm_status st = wm_rk4_integrate_guards(&s, t, t + h < t_stop ? t + h : t_stop, h, y, NULL,
                                               guards, ng, WM_R(1e-9), &t_end, &which);
        if (st < 0) r.ok = 0;
        t = t_end;
        if (st == WM_EVENT) {
            ++r.events;
            released += (double)wm_walkmech_leg_update_mode(&sim, t, y);
        }
        for (i = 0; i < WM_WL_N; ++i) r.finite &= wm_isfinite(y[i]) != 0;
        (void)wm_walkmech_leg_eval(&sim, t, y, NULL, &o);
        r.contact_seen |= o.ground.heel_n > WM_R(0.0);
    }
    e1 = (double)wm_walkmech_leg_energy(&sim, y);
    work_sum = (double)(y[WM_WL_WORK_HIP] + y[WM_WL_WORK_SOUND] + y[WM_WL_WORK_GROUND] +
                        y[WM_WL_WORK_OTHER]);
    r.book_error = work_sum - released - (e1 - e0);
    r.z_end = y[WM_WL_Z];
    return r;
}

static void test_walkmech_leg(void)
{
    wm_walkmech_leg_t m = wm_walkmech_leg_default();
    static wl_inputs_t inputs;
    const wm_guard_fn *guards;
    const int ng = wm_walkmech_leg_guards(&guards);
    const wm_real h = TOL(WM_R(2e-5), WM_R(5e-5));
    wl_stride_run r;
    SECTION("WalkMECH leg: a 1.1 s stride without contact damping, books closed");
    m.dev.ground_hc.lambda = WM_R(0.0); /* no contact damping (friction stays: it is booked) */
    CHECK_EQ_INT(wm_walkmech_leg_check(&m), WM_OK);
    CHECK_EQ_INT(ng, 9);
    wl_inputs_init(&inputs);
    r = wl_stride(&m, &inputs, h);
    CHECK(r.ok);
    CHECK(r.finite);
    CHECK(r.contact_seen);
    CHECK(r.events > 2);
    CHECK(r.z_end > WM_R(0.6)); /* still standing */
    /* the work of all forces less the booked releases equals the change of mechanical energy:
       in double to RK4's truncation, which halving the step cuts by at least 3 (measured 4.3:
       second order, the laws' kinks that no guard marks, the stops' velocity terms and the
       friction's, cost RK4 its fourth across them); in float to the work integrals' rounding,
       22,000 steps each adding to some 160 J, whose half ulp is 9.5e-6 J: 0.21 J at most */
    if (sizeof(wm_real) == sizeof(double)) {
        const wl_stride_run half = wl_stride(&m, &inputs, h / WM_R(2.0));
        printf("     books at h %.0e: %.3g J, at h / 2: %.3g J\n", (double)h, r.book_error, half.book_error);
        CHECK(fabs(r.book_error) < 1e-4);
        CHECK(fabs(half.book_error) < fabs(r.book_error) / 3.0);
    } else {
        CHECK(fabs(r.book_error) < 22000 * 160.0 * pow(2.0, -24.0));
    }
}

/* a user knee of constant torque (ctx: the torque) */
static wm_force const_knee_(void *ctx, wm_real kappa, wm_real kappa_dot)
{
    wm_force f;
    (void)kappa;
    (void)kappa_dot;
    f.f = *(const wm_real *)ctx;
    f.df_dx = f.df_dv = WM_R(0.0);
    return f;
}

/* the stride's start (heel strike, knee straight) mid-swing-like: a flexed knee, off the ground */
static void wl_knee_state_(const wm_walkmech_leg_t *m, wm_real *y)
{
    int i;
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    y[WM_WL_Z] = WM_R(1.2); /* the foot clear of the ground */
    y[WM_WL_THIGH] = WM_R(0.3);
    y[WM_WL_SHANK] = WM_R(-0.2);
    y[WM_WL_FOOT] = WM_R(-0.1);
    y[WM_WL_VX] = WM_R(1.2);
    y[WM_WL_W_THIGH] = WM_R(1.5);
    y[WM_WL_W_SHANK] = WM_R(-2.0);
    y[WM_WL_SLIDER] = m->dev.slider_back_inner;
}

static void test_walkmech_leg_knee(void)
{
    wm_walkmech_leg_t m = wm_walkmech_leg_default();
    static wl_inputs_t inputs;
    wm_walkmech_sim sim;
    wm_knee_t user = wm_knee_default(WM_KNEE_USER), atk = wm_knee_default(WM_KNEE_ATK);
    wm_real tau = WM_R(0.0), y[WM_WL_N], dy0[WM_WL_N], dy[WM_WL_N], M[25], Mda[5], da[5];
    const wm_guard_fn *guards;
    wm_walkmech_leg_out o;
    int i, j, same = 1;
    SECTION("WalkMECH leg with a knee of the knee interface");
    memset(&sim, 0, sizeof sim);
    wl_inputs_init(&inputs);
    sim.model = &m;
    sim.input = wl_inputs;
    sim.input_ctx = &inputs;
    sim.knee_state = wm_knee_state_init();
    wl_knee_state_(&m, y);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.3), y, dy0, NULL), WM_OK);
    /* a knee of zero torque changes nothing, to the last bit */
    user.user = const_knee_;
    user.user_ctx = &tau;
    user.stop.has_lo = user.stop.has_hi = 0;
    sim.knee = &user;
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.3), y, dy, &o), WM_OK);
    for (i = 0; i < WM_WL_N; ++i) same &= wm_exactly_(dy[i], dy0[i]);
    CHECK(same);
    CHECK_NEAR(o.tau_knee_added, 0.0, 0.0);
    /* a 10 N m flexion torque: M (a - a0) is the torque's generalised force, +10 on the thigh and
       -10 on the shank (knee flexion turns the shank back against the thigh), by the floating
       leg's mass matrix, a second route to M */
    tau = WM_R(10.0);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.3), y, dy, &o), WM_OK);
    CHECK_NEAR(o.tau_knee_added, 10.0, 0.0);
    for (i = 0; i < 5; ++i) da[i] = dy[WM_WL_VX + i] - dy0[WM_WL_VX + i];
    wm_leg_floating_mass_matrix(&m.leg, m.m_hip, y + WM_WL_THIGH, M);
    for (i = 0; i < 5; ++i) {
        Mda[i] = WM_R(0.0);
        for (j = 0; j < 5; ++j) Mda[i] += M[5 * i + j] * da[j];
    }
    CHECK_NEAR(Mda[0], 0.0, TOL(1e-9, 2e-3));
    CHECK_NEAR(Mda[1], 0.0, TOL(1e-9, 2e-3));
    CHECK_NEAR(Mda[2], 10.0, TOL(1e-9, 2e-3));
    CHECK_NEAR(Mda[3], -10.0, TOL(1e-9, 2e-3));
    CHECK_NEAR(Mda[4], 0.0, TOL(1e-9, 2e-3));
    /* its power is booked as "other" work */
    CHECK_NEAR(dy[WM_WL_WORK_OTHER] - dy0[WM_WL_WORK_OTHER], 10.0 * (1.5 - -2.0), TOL(1e-9, 1e-4));
    /* the rest torque: the knee torque -tau_rest stops the flexion acceleration */
    tau = -o.tau_rest;
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.3), y, dy, &o), WM_OK);
    CHECK_NEAR(dy[WM_WL_W_THIGH] - dy[WM_WL_W_SHANK], 0.0, TOL(1e-9, 1e-3));
    /* a stuck All-Terrain knee holds the knee: no flexion acceleration; the update releases it
       when the rate is not zero (Karnopp: stuck only at rest) */
    sim.knee = &atk;
    sim.knee_state.stiction.mode = WM_STICK;
    y[WM_WL_W_SHANK] = y[WM_WL_W_THIGH]; /* knee at rest */
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.3), y, dy, &o), WM_OK);
    CHECK_NEAR(dy[WM_WL_W_THIGH] - dy[WM_WL_W_SHANK], 0.0, TOL(1e-9, 1e-3));
    CHECK_NEAR(o.tau_knee_added, -o.tau_rest, TOL(1e-9, 1e-3));
    CHECK(o.tau_rest < WM_R(0.0) || o.tau_rest > WM_R(0.0)); /* something to hold */
    y[WM_WL_W_SHANK] = WM_R(-2.0);
    (void)wm_walkmech_leg_update_mode(&sim, WM_R(0.3), y);
    CHECK_EQ_INT(sim.knee_state.stiction.mode, WM_SLIP);
    /* the ninth guard crosses zero at the sim knee's stops (ATK default: 0 and 70 deg) */
    CHECK_EQ_INT(wm_walkmech_leg_guards(&guards), 9);
    y[WM_WL_THIGH] = WM_R(0.3);
    y[WM_WL_SHANK] = WM_R(0.3) - WM_R(0.5) * atk.stop.hi;
    CHECK(guards[8](WM_R(0.0), y, &sim) < WM_R(0.0)); /* inside the range */
    y[WM_WL_SHANK] = WM_R(0.3) - WM_R(1.5) * atk.stop.hi;
    CHECK(guards[8](WM_R(0.0), y, &sim) > WM_R(0.0)); /* past the upper stop */
    sim.knee = &user; /* a knee without stops: never crosses either */
    CHECK_NEAR(guards[8](WM_R(0.0), y, &sim), 1.0, 0.0);
    sim.knee = NULL;
    CHECK_NEAR(guards[8](WM_R(0.0), y, &sim), 1.0, 0.0); /* no knee: never crosses */
    /* diagnostics alone, with and without a knee (the knee's torque needs the accelerations) */
    wl_knee_state_(&m, y);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.3), y, NULL, NULL), WM_OK);
    sim.knee = &user;
    tau = WM_R(3.0);
    o.tau_knee_added = WM_R(0.0);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.3), y, NULL, &o), WM_OK);
    CHECK_NEAR(o.tau_knee_added, 3.0, 0.0);
    /* a knee torque that overflows the accelerations: WM_ERANGE, not Inf */
#ifdef WM_FLOAT
    tau = FLT_MAX;
#else
    tau = DBL_MAX;
#endif
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.3), y, dy, &o), WM_ERANGE);
    /* a state the evaluation refuses leaves the knee's mode alone */
    sim.knee = &atk;
    sim.knee_state.stiction.mode = WM_STICK;
    y[WM_WL_W_SHANK] = WM_R(NAN);
    (void)wm_walkmech_leg_update_mode(&sim, WM_R(0.3), y);
    CHECK_EQ_INT(sim.knee_state.stiction.mode, WM_STICK);
}

/* The WalkMECH leg's parameters by name, its rest length of C2 by hand, and the sound leg's
   regulator's force by hand. */
static void test_walkmech_leg_params(void)
{
    wm_walkmech_leg_t m = wm_walkmech_leg_default(), c;
    wm_walkmech_sim sim;
    wm_walkmech_leg_out o;
    wm_real y[WM_WL_N];
    static wl_inputs_t inputs;
    int i, j, distinct = 1, round = 1;
    SECTION("WalkMECH leg: parameters by name, C2's rest length, the sound leg's regulator");
    /* C2 from (-0.0622, -0.3333) on the thigh to the slider at -0.05 on the rail 0.44 + 0.42 +
       0.0243 below the hip: dx 0.0122, dz 0.5510, sqrt(0.0122^2 + 0.5510^2) = 0.5511350 m; the
       default's rest length adds its 1.18 mm of compression at rest */
    CHECK_NEAR(wm_walkmech_leg_c2_rest_length(&m), sqrt(0.0122 * 0.0122 + 0.551 * 0.551), TOL(1e-12, 1e-6));
    CHECK_NEAR(m.c2_rest, sqrt(0.0122 * 0.0122 + 0.551 * 0.551) + 0.00118, TOL(1e-12, 1e-6));
    CHECK_NEAR(wm_walkmech_leg_c2_rest_length(NULL), 0.0, 0.0);
    for (i = 0; i < WM_WALKMECH_LEG_PARAMS; ++i) {
        for (j = 0; j < i; ++j) distinct &= strcmp(wm_walkmech_leg_param_name(i), wm_walkmech_leg_param_name(j)) != 0;
        distinct &= strcmp(wm_walkmech_leg_param_name(i), "?") != 0;
        /* each one alone: set by index, read back, set by name to the old value: the model
           is the default again */
        c = m;
        round &= wm_walkmech_leg_param_set(&c, i, WM_R(0.125)) == 1;
        round &= wm_exactly_(wm_walkmech_leg_param_get(&c, i), WM_R(0.125));
        round &= wm_walkmech_leg_param_set_named(&c, wm_walkmech_leg_param_name(i), wm_walkmech_leg_param_get(&m, i)) == 1;
        round &= memcmp(&c, &m, sizeof m) == 0;
    }
    CHECK(distinct);
    CHECK(round);
    CHECK_NEAR(wm_walkmech_leg_param_get(&m, 0), 0.039, TOL(1e-15, 1e-8)); /* knee_alignment: 3.9 cm */
    CHECK_NEAR(wm_walkmech_leg_param_get(&m, 2), 2340.0, TOL(0.0, 1e-5)); /* knee_stop_k */
    CHECK_EQ_INT(strcmp(wm_walkmech_leg_param_name(WM_WALKMECH_LEG_PARAMS), "?"), 0);
    CHECK_EQ_INT(strcmp(wm_walkmech_leg_param_name(-1), "?"), 0);
    CHECK_NEAR(wm_walkmech_leg_param_get(&m, -1), 0.0, 0.0);
    CHECK_NEAR(wm_walkmech_leg_param_get(NULL, 0), 0.0, 0.0);
    CHECK_EQ_INT(wm_walkmech_leg_param_set(&m, WM_WALKMECH_LEG_PARAMS, WM_R(1.0)), 0);
    CHECK_EQ_INT(wm_walkmech_leg_param_set(NULL, 0, WM_R(1.0)), 0);
    CHECK_EQ_INT(wm_walkmech_leg_param_set_named(&m, "no_such", WM_R(1.0)), 0);
    CHECK_EQ_INT(wm_walkmech_leg_param_set_named(&m, NULL, WM_R(1.0)), 0);
    CHECK_EQ_INT(wm_walkmech_leg_param_set_named(NULL, "c3_k", WM_R(1.0)), 0);
    c = m;
    CHECK_EQ_INT(wm_walkmech_leg_param_set_named(&c, "cl_by_clock", WM_R(2.0)), 1);
    CHECK_EQ_INT(c.dev.cl_by_clock, 1);
    CHECK_EQ_INT(wm_walkmech_leg_param_set_named(&c, "cl_by_clock", WM_R(0.0)), 1);
    CHECK_EQ_INT(c.dev.cl_by_clock, 0);
    CHECK_EQ_INT(wm_walkmech_leg_param_set_named(&c, "c2_printed", WM_R(1.0)), 1);
    CHECK_EQ_INT(wm_walkmech_leg_param_set_named(&c, "contact_printed", WM_R(1.0)), 1);
    CHECK_EQ_INT(c.dev.c2_printed + c.dev.contact_printed, 2);
    CHECK_EQ_INT(wm_walkmech_leg_param_set_named(&c, "c3_k", WM_R(2e5)), 1);
    CHECK_NEAR(c.dev.c3_k, 2e5, TOL(0.0, 1e-5));

    /* the linkage by the stride clock (the option): engaged inside its window at 50 % of the
       stride, whatever the contacts, with its references latched; released outside */
    {
        wm_walkmech_leg_t mc = m;
        wm_walkmech_sim sc;
        wm_real yc[WM_WL_N];
        memset(&sc, 0, sizeof sc);
        mc.dev.cl_by_clock = 1;
        sc.model = &mc;
        wl_inputs_init(&inputs);
        sc.input = wl_inputs;
        sc.input_ctx = &inputs;
        sc.mode = wm_walkmech_leg_mode_init();
        for (i = 0; i < WM_WL_N; ++i) yc[i] = WM_R(0.0);
        yc[WM_WL_Z] = WM_R(2.0); /* in the air */
        yc[WM_WL_THIGH] = WM_R(0.2);
        (void)wm_walkmech_leg_update_mode(&sc, WM_R(0.55), yc);
        CHECK_EQ_INT(sc.mode.cl.engaged, 1);
        CHECK_NEAR(sc.mode.cl.knee_ref, 0.2, TOL(1e-15, 1e-7));
        (void)wm_walkmech_leg_update_mode(&sc, WM_R(0.8), yc);
        CHECK_EQ_INT(sc.mode.cl.engaged, 0);
        mc.dev.cl_by_clock = 0; /* the device's trigger: in the air it never engages */
        (void)wm_walkmech_leg_update_mode(&sc, WM_R(0.55), yc);
        CHECK_EQ_INT(sc.mode.cl.engaged, 0);
    }
    /* the regulator, at 0.8 s (the sound leg at 23 % of its stride, in stance): the input's
       vertical force fz bears a share fz / weight; at a hip 2 cm
       under its reference, falling at 0.1 m/s and 0.2 m/s slower than it, the force adds
       share (4000 0.02 + 500 0.1, 300 0.2) = share (130, 60) N */
    memset(&sim, 0, sizeof sim);
    sim.model = &m;
    wl_inputs_init(&inputs);
    sim.input = wl_inputs;
    sim.input_ctx = &inputs;
    sim.mode = wm_walkmech_leg_mode_init();
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    y[WM_WL_Z] = m.sound_z_ref - WM_R(0.02);
    y[WM_WL_VZ] = WM_R(-0.1);
    y[WM_WL_VX] = m.sound_vx_ref - WM_R(0.2);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.8), y, NULL, &o), WM_OK);
    {
        const wm_vec2 f_in = o.f_sound; /* the regulator off: the input itself */
        const double share = (double)f_in.z / (9.81 * 75.0);
        CHECK(share > 0.05 && share < 1.0);
        m.sound_kz = WM_R(4000.0);
        m.sound_cz = WM_R(500.0);
        m.sound_cx = WM_R(300.0);
        CHECK_EQ_INT(wm_walkmech_leg_check(&m), WM_OK);
        CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.8), y, NULL, &o), WM_OK);
        CHECK_NEAR((double)(o.f_sound.z - f_in.z), share * 130.0, TOL(1e-9, 1e-3));
        CHECK_NEAR((double)(o.f_sound.x - f_in.x), share * 60.0, TOL(1e-9, 1e-3));
        CHECK_NEAR((double)o.power_sound, (double)(o.f_sound.x * y[WM_WL_VX] + o.f_sound.z * y[WM_WL_VZ]), TOL(1e-9, 1e-3));
        /* a hip far above its path: the leg cannot pull, the vertical force is 0 */
        y[WM_WL_Z] = m.sound_z_ref + WM_R(1.0);
        CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.8), y, NULL, &o), WM_OK);
        CHECK_NEAR((double)o.f_sound.z, 0.0, 0.0);
    }
}

/* The parameter defaults and presets of prosthesis.h, with their sources' numbers by hand. */
static void test_prosthesis_defaults(void)
{
    const wm_leg_t leg = wm_leg_default();
    const wm_gait_cost_weights w = wm_gait_cost_weights_default(0), wf = wm_gait_cost_weights_default(1);
    const wm_real t[2] = {WM_R(0.0), WM_R(1.0)}, yk[2] = {WM_R(0.0), WM_R(2.0)};
    const wm_profile_t pr = wm_profile_make(t, yk, 2);
    const wm_gait_cost_terms c = {WM_R(0.5), WM_R(1.1), WM_R(1.2), WM_R(3.0), WM_R(30.0), WM_R(30.0), WM_R(2.0)};
    wm_segment_t sg;
    wm_body_t b;
    wm_real j = WM_R(0.0);
    SECTION("prosthesis defaults: Timmers Table A-1 segments, Table I weights, profiles, bodies");
    CHECK_EQ_INT(wm_segment_seed004(WM_SEED004_THIGH_INTACT, &sg), WM_OK);
    CHECK_NEAR(sg.mass, 8.5, TOL(0.0, 1e-5));
    CHECK_NEAR(sg.inertia, 0.15, TOL(0.0, 1e-5));
    CHECK_NEAR(sg.com.z, -0.433 * 0.46, TOL(1e-15, 1e-7));
    CHECK_NEAR(sg.distal.z, -0.46, TOL(0.0, 1e-5));
    CHECK_EQ_INT(wm_segment_seed004(WM_SEED004_HAT, &sg), WM_OK);
    CHECK_NEAR(sg.mass, 53.5, TOL(0.0, 1e-5));
    CHECK_NEAR(sg.inertia, 2.5, TOL(0.0, 1e-5)); /* about the medio-lateral axis */
    CHECK_NEAR(sg.com.z, 0.35, TOL(0.0, 1e-5));  /* above the hip (Geyer & Herr 2010) */
    CHECK_NEAR(sg.distal.z, 0.8, TOL(0.0, 1e-5));
    CHECK_EQ_INT(wm_segment_seed004(WM_SEED004_SHANK_PROSTHETIC, &sg), WM_OK);
    CHECK_NEAR(sg.mass, 0.2, TOL(0.0, 1e-5));
    CHECK_NEAR(sg.com.z, -0.18, TOL(0.0, 1e-5));
    CHECK_EQ_INT(wm_segment_seed004(WM_SEED004_FOOT_PROSTHETIC, &sg), WM_OK);
    CHECK_NEAR(sg.mass, 0.55, TOL(0.0, 1e-5));
    CHECK_NEAR(sg.com.x, 0.02, TOL(0.0, 1e-5));
    CHECK_NEAR(sg.distal.x, 0.16, TOL(0.0, 1e-5));
    CHECK_EQ_INT(wm_segment_seed004(WM_CAST(wm_seed004_segment, 7), &sg), WM_EDOMAIN);
    CHECK_EQ_INT(wm_segment_seed004(WM_SEED004_HAT, NULL), WM_EINVAL);
    /* the default leg: the intact thigh and shank */
    CHECK_EQ_INT(wm_leg_check(&leg), WM_OK);
    CHECK_EQ_INT(leg.n, 2);
    CHECK_NEAR(leg.seg[1].mass, 3.5, TOL(0.0, 1e-5));
    CHECK_NEAR(leg.seg[1].inertia, 0.05, TOL(0.0, 1e-5));
    /* a segment as a pendulum body: d = 0.433 x 0.46 = 0.19918 m */
    b = wm_body_of_segment(&leg.seg[0]);
    CHECK_EQ_INT(wm_body_check(&b), WM_OK);
    CHECK_NEAR(b.d, 0.19918, TOL(1e-12, 1e-6));
    CHECK_NEAR(b.mass, 8.5, TOL(0.0, 1e-5));
    b = wm_body_of_segment(NULL);
    CHECK_NEAR(b.mass + b.inertia + b.d, 0.0, 0.0);
    /* Table I; J = 1 x 0.5 + 100 x |1.1 - 1.2| + 0.01 x 3 + 1e5 x (30/30 - 1) + 0 = 10.53 */
    CHECK_EQ_INT(wm_gait_cost_weights_check(&w), WM_OK);
    CHECK_NEAR(w.beta, 100.0, TOL(0.0, 1e-5));
    CHECK_NEAR(w.epsilon, 0.0, 0.0);
    CHECK_NEAR(wf.epsilon, 15.0, TOL(0.0, 1e-5));
    CHECK_EQ_INT(wm_gait_cost(&w, &c, &j), WM_OK);
    CHECK_NEAR(j, 10.53, TOL(1e-9, 1e-4));
    /* a linear profile through (0, 0), (1, 2): 1 at 0.5 */
    CHECK_EQ_INT(wm_profile_check(&pr), WM_OK);
    CHECK_NEAR(wm_profile_eval(&pr, WM_R(0.5), NULL, NULL), 1.0, TOL(1e-15, 1e-7));
}

int main(void)
{
    test_leg_dynamics();
    test_knees();
    test_profiles();
    test_metrics();
    test_walkmech_leg();
    test_walkmech_leg_knee();
    test_walkmech_leg_params();
    test_prosthesis_defaults();
    return CHECK_DONE();
}
