/* Tests of the reflex walker (examples/walker.h): Geyer's attachments in the library's angles
   (the lengths and arms his files give, converted by hand), his torque r(phi) F, his stops'
   law, Timmers eq 3 by hand, the parameter vector's round trip, a rerun that is bitwise the
   same, and the checks. */
#include "../examples/walker.h"
#include "check.h"

#include <string.h>

static walker_work work_a, work_b;
static walker_result res_a, res_b;

static void test_geometry(void)
{
    const walker_t w = walker_default();
    wm_real phi[3] = {WM_R(0.0), WM_R(0.0), WM_R(0.0)}, arm[3], l0, l1;
    SECTION("walker geometry (Geyer's attachments)");
    CHECK_EQ_INT(walker_check(&w), WM_OK);
    /* SOL at Geyer's phi_ref (80 deg: 10 deg of dorsiflexion) has l_MTU = l_opt + l_slack */
    phi[WM_JOINT_ANKLE] = WM_R(-10.0) * WM_DEG;
    l0 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_SOL], &w.geometry[0][WM_REFLEX_SOL], phi, arm);
    CHECK_NEAR(l0, 0.04 + 0.26, TOL(1e-12, 1e-6));
    /* at phi_max (110 deg: 20 deg of plantarflexion) the arm is r0 rho = 0.05 * 0.5, and the
       length is l_opt + l_slack - rho r0 (sin 0 - sin(-30 deg)) = 0.3 - 0.0125 */
    phi[WM_JOINT_ANKLE] = WM_R(20.0) * WM_DEG;
    l1 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_SOL], &w.geometry[0][WM_REFLEX_SOL], phi, arm);
    CHECK_NEAR(arm[WM_JOINT_ANKLE], 0.025, TOL(1e-12, 1e-6));
    CHECK_NEAR(l1, 0.3 - 0.5 * 0.05 * 0.5, TOL(1e-12, 1e-6));
    /* Geyer's pitfall check: SOL lengthens in dorsiflexion, VAS in flexion */
    CHECK(l1 < l0);
    phi[WM_JOINT_ANKLE] = WM_R(0.0);
    phi[WM_JOINT_KNEE] = WM_R(55.0) * WM_DEG; /* VAS's phi_ref (125 deg) */
    l0 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_VAS], &w.geometry[0][WM_REFLEX_VAS], phi, arm);
    CHECK_NEAR(l0, 0.08 + 0.23, TOL(1e-12, 1e-6));
    phi[WM_JOINT_KNEE] = WM_R(65.0) * WM_DEG;
    l1 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_VAS], &w.geometry[0][WM_REFLEX_VAS], phi, arm);
    /* rho r0 (sin(65 - 15 deg) - sin(55 - 15 deg)) = 0.7 * 0.06 * (0.766044 - 0.642788) */
    CHECK_NEAR(l1 - l0, 0.7 * 0.06 * (0.76604444311897801 - 0.64278760968653925), TOL(1e-12, 1e-6));
    /* the hip: GLU shortens by rho r0 per rad of extension (0.5 * 0.1) */
    phi[WM_JOINT_KNEE] = WM_R(0.0);
    phi[WM_JOINT_HIP] = WM_R(-30.0) * WM_DEG;
    l0 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_GLU], &w.geometry[0][WM_REFLEX_GLU], phi, arm);
    phi[WM_JOINT_HIP] = WM_R(-20.0) * WM_DEG;
    l1 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_GLU], &w.geometry[0][WM_REFLEX_GLU], phi, arm);
    CHECK_NEAR(l0, 0.11 + 0.13, TOL(1e-12, 1e-6));
    CHECK_NEAR(l1 - l0, -0.05 * 10.0 * 0.017453292519943295, TOL(1e-12, 1e-6));
}

static void test_torque_and_stops(void)
{
    walker_t w = walker_default();
    wm_real phi[3] = {WM_R(-30.0) * WM_DEG, WM_R(0.0), WM_R(0.0)}, tau[3];
    wm_muscle_rate r;
    SECTION("walker torque r F and Geyer's stops");
    /* GLU with its CE 1 cm short of l_MTU - l_slack: the tendon 1 cm over its slack length,
       F = F_max (0.01 / 0.13 / 0.04)^2; Geyer's hip torque is r0 F = 0.1 F (extension) */
    CHECK_EQ_INT(walker_muscle_(&w, 0, WM_REFLEX_GLU, phi, WM_R(0.10), WM_R(0.5), &r, tau), WM_OK);
    CHECK_NEAR(r.f_mtu, 1500.0 * (0.01 / 0.13 / 0.04) * (0.01 / 0.13 / 0.04), TOL(1e-9, 0.5));
    CHECK_NEAR(tau[WM_JOINT_HIP], 0.1 * (double)r.f_mtu, TOL(1e-9, 1e-3));
    w.geyer_torque = 0; /* energy-consistent: rho r0 F */
    CHECK_EQ_INT(walker_muscle_(&w, 0, WM_REFLEX_GLU, phi, WM_R(0.10), WM_R(0.5), &r, tau), WM_OK);
    CHECK_NEAR(tau[WM_JOINT_HIP], 0.05 * (double)r.f_mtu, TOL(1e-9, 1e-3));
    w.geyer_torque = 1;
    /* the knee 2 deg past its 5 deg stop, closing at 3 deg/s: 0.3 N m/deg * 2 deg * (1 + 3) */
    CHECK_NEAR(walker_stop_torque_(&w, 1, WM_R(3.0) * WM_DEG, WM_R(-3.0) * WM_DEG),
               0.3 * 2.0 * 4.0, TOL(1e-9, 1e-4));
    /* opening faster than 1 deg/s: no torque (the law never pulls) */
    CHECK_NEAR(walker_stop_torque_(&w, 1, WM_R(3.0) * WM_DEG, WM_R(2.0) * WM_DEG), 0.0, 0.0);
    /* the ankle 1 deg past 20 deg of dorsiflexion, still: -0.3 N m (towards plantarflexion) */
    CHECK_NEAR(walker_stop_torque_(&w, 2, WM_R(21.0) * WM_DEG, WM_R(0.0)), -0.3, TOL(1e-9, 1e-4));
    CHECK_NEAR(walker_stop_torque_(&w, 2, WM_R(0.0), WM_R(5.0)), 0.0, 0.0);
}

static void test_cost_and_params(void)
{
    walker_t w = walker_default(), v;
    wm_real p[WALKER_PARAMS], q[WALKER_PARAMS];
    int i, same = 1;
    SECTION("walker cost (Timmers eq 3) and parameters");
    memset(&res_a, 0, sizeof res_a);
    res_a.metabolic = WM_R(1000.0);
    res_a.distance = WM_R(10.0);
    res_a.t_end = WM_R(10.0);
    res_a.speed = WM_R(1.0);
    res_a.stop_torque = WM_R(5.0);
    /* 1000 / (80 kg 10 m) + 100 |1.0 - 1.2| + 0.01 * 5 + 1e5 (20 / 10 - 1) */
    CHECK_NEAR(walker_cost(&w, &res_a, WM_R(20.0), 0), 1.25 + 20.0 + 0.05 + 1e5, TOL(1e-9, 0.02));
    /* by distance: 1e5 (1.2 * 20 / 10 - 1) */
    CHECK_NEAR(walker_cost(&w, &res_a, WM_R(20.0), 1), 1.25 + 20.0 + 0.05 + 1.4e5, TOL(1e-9, 0.02));
    res_a.status = WM_ENONFINITE;
    CHECK(walker_cost(&w, &res_a, WM_R(20.0), 0) > WM_R(1e6));
    /* the flat vector round trip, and names */
    walker_params_get(&w, p);
    CHECK_NEAR(p[1], 1.2, TOL(1e-15, 1e-7)); /* g_sol */
    CHECK_NEAR(p[23], 1.3, TOL(1e-15, 1e-7)); /* speed */
    for (i = 0; i < WALKER_PARAMS; ++i) p[i] += WM_R(0.001) * WM_CAST(wm_real, i);
    v = w;
    walker_params_set(&v, p);
    walker_params_get(&v, q);
    for (i = 0; i < WALKER_PARAMS; ++i) same = same && !memcmp(&p[i], &q[i], sizeof p[i]);
    CHECK(same);
    CHECK_EQ_INT(walker_param_set_named(&v, "k_lean", WM_R(2.5)), 1);
    CHECK_NEAR(v.reflex[1].k_lean, 2.5, 0.0);
    CHECK_NEAR(v.reflex[0].k_lean, 2.5, 0.0); /* able-bodied: both legs */
    CHECK_EQ_INT(walker_param_set_named(&v, "k_lea", WM_R(2.5)), 0);
    CHECK_EQ_INT(walker_param_set_named(&v, "k_leann", WM_R(2.5)), 0);
    /* checks: NaN in the pose, a step longer than the control period */
    v = w;
    v.pose.swing[1] = WM_R(NAN);
    CHECK_EQ_INT(walker_check(&v), WM_ENONFINITE);
    v = w;
    v.h = WM_R(0.002);
    CHECK_EQ_INT(walker_check(&v), WM_EDOMAIN);
    v = w;
    v.stop_lo[1] = WM_R(NAN);
    CHECK_EQ_INT(walker_check(&v), WM_ENONFINITE);
    v = w;
    v.stop_lambda = WM_R(INFINITY);
    CHECK_EQ_INT(walker_check(&v), WM_ENONFINITE);
    v = w;
    v.stop_k = WM_R(-1.0);
    CHECK_EQ_INT(walker_check(&v), WM_EDOMAIN);
    v = w;
    v.fly_height = WM_R(NAN);
    CHECK_EQ_INT(walker_check(&v), WM_ENONFINITE);
    v = w;
    v.fly_height = v.fall_height;
    CHECK_EQ_INT(walker_check(&v), WM_EDOMAIN);
    v = w;
    v.muscle[1][WM_REFLEX_VAS].l_opt = WM_R(NAN);
    CHECK_EQ_INT(walker_check(&v), WM_ENONFINITE);
    v = w;
    v.reflex[0].kp = WM_R(NAN);
    CHECK_EQ_INT(walker_check(&v), WM_ENONFINITE);
    CHECK_EQ_INT(walker_run(&v, NULL, WM_R(1.0), &work_a, &res_a, NULL, NULL), WM_ENONFINITE);
    CHECK_EQ_INT(walker_run(&w, NULL, WM_R(-1.0), &work_a, &res_a, NULL, NULL), WM_EDOMAIN);
}

static void test_rerun(void)
{
    const walker_t w = walker_default();
    SECTION("walker rerun bitwise");
    /* Geyer's published set from its initial pose: the first step, twice */
    CHECK_EQ_INT(walker_run(&w, NULL, WM_R(0.5), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_EQ_INT(walker_run(&w, NULL, WM_R(0.5), &work_b, &res_b, NULL, NULL), WM_OK);
    CHECK(!memcmp(res_a.y, res_b.y, sizeof res_a.y));
    CHECK(!memcmp(&res_a.metabolic, &res_b.metabolic, sizeof res_a.metabolic));
    CHECK_EQ_INT(res_a.fell, 0);
    /* the stance leg carries the body forward: the hips travel 0.4-0.8 m in 0.5 s (1.3 m/s at
       the start) and the right (swing) foot lands once */
    CHECK(res_a.distance > WM_R(0.4) && res_a.distance < WM_R(0.8));
    CHECK_EQ_INT(res_a.n_td[0], 1);
    CHECK(res_a.metabolic > WM_R(0.0));
}

static void test_amputee(void)
{
    static wm_knee_t knee;
    static walker_3r60_t r3r60;
    walker_t w = walker_default(), v;
    wm_real p[WALKER_PARAMS_MAX];
    int i, n = 0;
    SECTION("walker amputee");
    knee = walker_knee_3r60(&r3r60);
    walker_amputee(&w, &knee, &r3r60);
    CHECK_EQ_INT(walker_check(&w), WM_OK);
    CHECK_EQ_INT(walker_params_count(&w), 44);
    for (i = 0; i < WALKER_MUSCLES; ++i) n += w.present[0][i];
    CHECK_EQ_INT(n, 3); /* HAM, GLU, HFL on the residual hip */
    CHECK(w.present[0][WM_REFLEX_HFL] && !w.present[0][WM_REFLEX_VAS]);
    CHECK_NEAR(w.muscle[0][WM_REFLEX_GLU].f_max, 900.0, 0.0); /* Timmers Table C-3 */
    /* the prosthetic hip's own gains: p_kp moves the right leg's, not the left's */
    CHECK_EQ_INT(walker_param_set_named(&w, "p_kp", WM_R(3.0)), 1);
    CHECK_NEAR(w.reflex[0].kp, 3.0, 0.0);
    CHECK_NEAR(w.reflex[1].kp, 1.91, TOL(1e-15, 1e-6));
    walker_params_get(&w, p);
    CHECK_NEAR(p[31], 3.0, 0.0);
    /* an intact gain set by name reaches the prosthetic leg's unused laws too */
    CHECK_EQ_INT(walker_param_set_named(&w, "g_sol", WM_R(1.5)), 1);
    CHECK_NEAR(w.reflex[0].g_sol, 1.5, 0.0);
    CHECK_NEAR(w.reflex[0].kp, 3.0, 0.0);
    /* the absent muscles stay still and exert nothing; the run is finite */
    CHECK_EQ_INT(walker_run(&w, NULL, WM_R(0.3), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_NEAR(res_a.y[WALKER_ACT + WM_REFLEX_VAS], 0.01, TOL(1e-15, 1e-7));
    for (i = 0; i < WALKER_STATES; ++i) CHECK(wm_isfinite(res_a.y[i]));
    v = w;
    v.ankle_k[0] = WM_R(NAN);
    CHECK_EQ_INT(walker_check(&v), WM_ENONFINITE);
    v = w;
    v.ankle_c[0] = WM_R(-1.0);
    CHECK_EQ_INT(walker_check(&v), WM_EDOMAIN);
}

int main(void)
{
    test_geometry();
    test_torque_and_stops();
    test_cost_and_params();
    test_rerun();
    test_amputee();
    return CHECK_DONE();
}
