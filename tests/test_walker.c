/* Tests of the reflex walker (bodies.h): Geyer's attachments in the library's angles
   (the lengths and arms his files give, converted by hand), his torque r(phi) F, his stops'
   law, Timmers eq 3 by hand, the parameter vector's round trip, a rerun that is bitwise the
   same, and the checks; the CMG case study: a leg's points against the multibody's, the
   obstacle's faces by hand, the CMG's torque conserving the angular momentum it exchanges
   with the body, the walk controller neutral in the plane, the new fields' checks; standing:
   the reflexes alone fall, with the standing-balance reflex the shipped gains stand 5 s. */
#include "../examples/walker_params.h"
#include "check.h"

#include <stdlib.h>
#include <string.h>

static wm_walker_work work_a, work_b;
static wm_walker_result res_a, res_b;

#ifndef WM_FLOAT /* the shipped WalkMECH set walks in double only (test_walkmech_walker) */
/* The prosthetic (right) foot's contact runs at the observer's rate, for the count of its toe
   drags: a run shorter than 0.1 s with 0.1 s or more without contact on both sides. */
typedef struct drag_count {
    int in, n;
    double run_start, prev_end, start[64];
    int pending; /* a short run that ended after a long enough gap: a drag once the next gap is long */
    double pending_start, pending_end;
} drag_count;

static void drag_close(drag_count *d, wm_real t)
{
    if (d->pending && (double)t - d->pending_end >= 0.1 && d->n < 64) d->start[d->n++] = d->pending_start;
    d->pending = 0;
}

static void drag_observer(void *ctx, wm_real t, const wm_real *y, const wm_biped_out *o,
                          const wm_real stim[2][WM_WALKER_MUSCLES])
{
    drag_count *d = (drag_count *)ctx;
    const int on = o->contacts[0] > 0;
    (void)y;
    (void)stim;
    if (on && !d->in) {
        if (d->pending) drag_close(d, t); /* the gap after a short run: long enough or not */
        d->in = 1;
        d->run_start = (double)t;
    } else if (!on && d->in) {
        d->in = 0;
        if ((double)t - d->run_start < 0.1 && d->prev_end >= 0.0 && d->run_start - d->prev_end >= 0.1) {
            d->pending = 1;
            d->pending_start = d->run_start;
            d->pending_end = (double)t;
        }
        d->prev_end = (double)t;
    }
}
#endif

/* Geyer's published walker (wm_walker_default fills in place). */
static wm_walker_t published(void)
{
    wm_walker_t w;
    CHECK_EQ_INT(wm_walker_default(&w), WM_OK);
    return w;
}

/* Timmers's amputee on the published walker. */
static wm_walker_t amputee(void)
{
    wm_walker_t w = published();
    CHECK_EQ_INT(wm_walker_amputee(&w), WM_OK);
    return w;
}

static void test_geometry(void)
{
    const wm_walker_t w = published();
    wm_real phi[3] = {WM_R(0.0), WM_R(0.0), WM_R(0.0)}, arm[3], l0, l1;
    SECTION("walker geometry (Geyer's attachments)");
    CHECK_EQ_INT(wm_walker_check(&w), WM_OK);
    /* the library's angles: hip flexion, knee flexion, ankle dorsiflexion (Geyer's ankle
       90 - phi, knee and hip 180 - phi in degrees). SOL at Geyer's phi_ref (80 deg: 10 deg of
       dorsiflexion) has l_MTU = l_opt + l_slack */
    phi[WM_JOINT_ANKLE] = WM_R(10.0) * WM_DEG;
    l0 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_SOL], &w.geometry[0][WM_REFLEX_SOL], phi, arm);
    CHECK_NEAR(l0, 0.04 + 0.26, TOL(1e-12, 1e-6));
    /* at phi_max (110 deg: 20 deg of plantarflexion) the arm is r0 rho = 0.05 * 0.5 towards
       plantarflexion (-0.025 m in the dorsiflexion sense), and the length is l_opt + l_slack
       - rho r0 (sin 0 - sin(-30 deg)) = 0.3 - 0.0125 */
    phi[WM_JOINT_ANKLE] = WM_R(-20.0) * WM_DEG;
    l1 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_SOL], &w.geometry[0][WM_REFLEX_SOL], phi, arm);
    CHECK_NEAR(arm[WM_JOINT_ANKLE], -0.025, TOL(1e-12, 1e-6));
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
    /* the hip: GLU (phi_ref 150 deg: 30 deg of flexion) shortens by rho r0 per rad of
       extension (0.5 * 0.1) */
    phi[WM_JOINT_KNEE] = WM_R(0.0);
    phi[WM_JOINT_HIP] = WM_R(30.0) * WM_DEG;
    l0 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_GLU], &w.geometry[0][WM_REFLEX_GLU], phi, arm);
    phi[WM_JOINT_HIP] = WM_R(20.0) * WM_DEG;
    l1 = wm_muscle_mtu_length(&w.muscle[0][WM_REFLEX_GLU], &w.geometry[0][WM_REFLEX_GLU], phi, arm);
    CHECK_NEAR(l0, 0.11 + 0.13, TOL(1e-12, 1e-6));
    CHECK_NEAR(l1 - l0, -0.05 * 10.0 * 0.017453292519943295, TOL(1e-12, 1e-6));
}

static void test_torque_and_stops(void)
{
    wm_walker_t w = published();
    wm_real phi[3] = {WM_R(30.0) * WM_DEG, WM_R(0.0), WM_R(0.0)}, tau[3]; /* 30 deg of hip flexion */
    wm_muscle_rate r;
    SECTION("walker torque r F and Geyer's stops");
    /* GLU with its CE 1 cm short of l_MTU - l_slack: the tendon 1 cm over its slack length,
       F = F_max (0.01 / 0.13 / 0.04)^2; Geyer's hip torque is r0 F = 0.1 F of extension (-0.1 F
       in the flexion sense) */
    CHECK_EQ_INT(wm_walker_muscle_(&w, 0, WM_REFLEX_GLU, phi, WM_R(0.10), WM_R(0.5), &r, tau), WM_OK);
    CHECK_NEAR(r.f_mtu, 1500.0 * (0.01 / 0.13 / 0.04) * (0.01 / 0.13 / 0.04), TOL(1e-9, 0.5));
    CHECK_NEAR(tau[WM_JOINT_HIP], -0.1 * (double)r.f_mtu, TOL(1e-9, 1e-3));
    w.geyer_torque = 0; /* energy-consistent: rho r0 F */
    CHECK_EQ_INT(wm_walker_muscle_(&w, 0, WM_REFLEX_GLU, phi, WM_R(0.10), WM_R(0.5), &r, tau), WM_OK);
    CHECK_NEAR(tau[WM_JOINT_HIP], -0.05 * (double)r.f_mtu, TOL(1e-9, 1e-3));
    w.geyer_torque = 1;
    /* the knee 2 deg past its 5 deg stop, closing at 3 deg/s: 0.3 N m/deg * 2 deg * (1 + 3) */
    CHECK_NEAR(wm_walker_stop_torque_(&w, 1, WM_R(3.0) * WM_DEG, WM_R(-3.0) * WM_DEG),
               0.3 * 2.0 * 4.0, TOL(1e-9, 1e-4));
    /* opening faster than 1 deg/s: no torque (the law never pulls) */
    CHECK_NEAR(wm_walker_stop_torque_(&w, 1, WM_R(3.0) * WM_DEG, WM_R(2.0) * WM_DEG), 0.0, 0.0);
    /* the ankle 1 deg past 20 deg of dorsiflexion, still: -0.3 N m (towards plantarflexion) */
    CHECK_NEAR(wm_walker_stop_torque_(&w, 2, WM_R(21.0) * WM_DEG, WM_R(0.0)), -0.3, TOL(1e-9, 1e-4));
    CHECK_NEAR(wm_walker_stop_torque_(&w, 2, WM_R(0.0), WM_R(5.0)), 0.0, 0.0);
}

static void test_cost_and_params(void)
{
    wm_walker_t w = published(), v;
    wm_real p[WM_WALKER_PARAMS_MAX], q[WM_WALKER_PARAMS_MAX]; /* wm_walker_params_count(w) of them used */
    int i, same = 1;
    SECTION("walker cost (Timmers eq 3) and parameters");
    memset(&res_a, 0, sizeof res_a);
    res_a.metabolic = WM_R(1000.0);
    res_a.distance = WM_R(10.0);
    res_a.t_end = WM_R(10.0);
    res_a.speed = WM_R(1.0);
    res_a.stop_torque = WM_R(5.0);
    /* 1000 / (80 kg 10 m) + 100 |1.0 - 1.2| + 0.01 * 5 + 1e5 (20 / 10 - 1) */
    CHECK_NEAR(wm_walker_cost(&w, &res_a, WM_R(20.0), 0), 1.25 + 20.0 + 0.05 + 1e5, TOL(1e-9, 0.02));
    /* by distance: 1e5 (1.2 * 20 / 10 - 1) */
    CHECK_NEAR(wm_walker_cost(&w, &res_a, WM_R(20.0), 1), 1.25 + 20.0 + 0.05 + 1.4e5, TOL(1e-9, 0.02));
    res_a.status = WM_ENONFINITE;
    CHECK(wm_walker_cost(&w, &res_a, WM_R(20.0), 0) > WM_R(1e6));
    /* the flat vector round trip, and names */
    wm_walker_params_get(&w, p);
    CHECK_NEAR(p[1], 1.2, TOL(1e-15, 1e-7)); /* g_sol */
    CHECK_NEAR(p[23], 1.3, TOL(1e-15, 1e-7)); /* speed */
    for (i = 0; i < WM_WALKER_PARAMS; ++i) p[i] += WM_R(0.001) * WM_CAST(wm_real, i);
    v = w;
    wm_walker_params_set(&v, p);
    wm_walker_params_get(&v, q);
    for (i = 0; i < WM_WALKER_PARAMS; ++i) same = same && !memcmp(&p[i], &q[i], sizeof p[i]);
    CHECK(same);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "k_lean", WM_R(2.5)), 1);
    CHECK_NEAR(v.reflex[1].k_lean, 2.5, 0.0);
    CHECK_NEAR(v.reflex[0].k_lean, 2.5, 0.0); /* able-bodied: both legs */
    /* the model's options by name: Geyer's configuration, then set and read back */
    CHECK_NEAR(w.h, 2e-5, TOL(1e-18, 1e-10));
    CHECK_EQ_INT(w.load_grf, 0);
    CHECK_EQ_INT(w.reflex[0].trailing_mix * w.reflex[1].trailing_mix, 1);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "h", WM_R(5e-5)), 1);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "load_grf", WM_R(1.0)), 1);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "trailing_mix", WM_R(0.0)), 1);
    CHECK_NEAR(wm_walker_option_get(&v, 0), 5e-5, TOL(1e-18, 1e-10));
    CHECK_NEAR(wm_walker_option_get(&v, 1), 1.0, 0.0);
    CHECK_NEAR(wm_walker_option_get(&v, 2), 0.0, 0.0);
    CHECK_EQ_INT(v.reflex[0].trailing_mix, 0);
    CHECK(!strcmp(wm_walker_option_name(1), "load_grf") && !strcmp(wm_walker_option_name(10), "?"));
    CHECK(!strcmp(wm_walker_option_name(6), "ros2") && !strcmp(wm_walker_option_name(7), "jac_reuse"));
    CHECK_NEAR(wm_walker_option_get(&v, 3), 0.0, 0.0); /* Geyer's TransportDelay start */
    CHECK_NEAR(wm_walker_option_get(&v, 4), 0.0, 0.0); /* and his translating start */
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "seeded_delays", WM_R(1.0)), 1);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "rolling_start", WM_R(1.0)), 1);
    CHECK_NEAR(wm_walker_option_get(&v, 3) + wm_walker_option_get(&v, 4), 2.0, 0.0);
    /* Geyer's two-state friction on a spring of BW per 10 cm; the anchored stick and back */
    CHECK_NEAR(wm_walker_option_get(&v, 5), 0.0, 0.0);
    CHECK_EQ_INT(v.body.friction, WM_BIPED_FRICTION_GEYER);
    CHECK_NEAR(v.body.k_tangent, 80.0 * 9.81 / 0.1, TOL(1e-9, 1e-2));
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "anchored_stick", WM_R(1.0)), 1);
    CHECK_EQ_INT(v.body.friction, WM_BIPED_FRICTION_ANCHOR);
    CHECK_NEAR(v.body.k_tangent, 8e4, 0.0);
    CHECK_NEAR(wm_walker_option_get(&v, 5), 1.0, 0.0);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "anchored_stick", WM_R(0.0)), 1);
    CHECK_NEAR(v.body.k_tangent, 80.0 * 9.81 / 0.1, TOL(1e-9, 1e-2));
    /* the stepper: RK4 in Geyer's configuration; ROS2 by name, its reuse a rounded count */
    CHECK_NEAR(wm_walker_option_get(&v, 6), 0.0, 0.0);
    CHECK_NEAR(wm_walker_option_get(&v, 7), 16.0, 0.0);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "ros2", WM_R(1.0)), 1);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "jac_reuse", WM_R(7.6)), 1);
    CHECK_EQ_INT(v.ros2, 1);
    CHECK_EQ_INT(v.jac_reuse, 8);
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "jac_reuse", WM_R(NAN)), 1);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "jac_reuse", WM_R(1e6)), 1);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "jac_reuse", WM_R(1000.0)), 1);
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);
    v.ros2 = 2;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v.ros2 = 0;
    /* the swing HFL's lean: the current one (Timmers's block), or held from take-off */
    CHECK_NEAR(wm_walker_option_get(&v, 8), 0.0, 0.0);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "lean_at_takeoff", WM_R(1.0)), 1);
    CHECK_EQ_INT(v.reflex[0].lean_at_takeoff + v.reflex[1].lean_at_takeoff, 2);
    CHECK_NEAR(wm_walker_option_get(&v, 8), 1.0, 0.0);
    v.reflex[0].lean_at_takeoff = 2;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v.reflex[0].lean_at_takeoff = 0;
    CHECK_NEAR(wm_walker_option_get(NULL, 0), 0.0, 0.0);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "hh", WM_R(1.0)), 0);
    v.load_grf = 2;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v.load_grf = 1;
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "k_lea", WM_R(2.5)), 0);
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "k_leann", WM_R(2.5)), 0);
    /* checks: NaN in the pose, a step longer than the control period */
    v = w;
    v.pose.swing[1] = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.h = WM_R(0.002);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.stop_lo[1] = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.stop_lambda = WM_R(INFINITY);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.stop_k = WM_R(-1.0);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.fly_height = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.fly_height = v.fall_height;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.muscle[1][WM_REFLEX_VAS].l_opt = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.reflex[0].kp = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(1.0), &work_a, &res_a, NULL, NULL), WM_ENONFINITE);
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(-1.0), &work_a, &res_a, NULL, NULL), WM_EDOMAIN);
}

static void test_rerun(void)
{
    const wm_walker_t w = published();
    SECTION("walker rerun bitwise");
    /* Geyer's published set from its initial pose: the first step, twice */
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(0.5), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(0.5), &work_b, &res_b, NULL, NULL), WM_OK);
    CHECK(!memcmp(res_a.y, res_b.y, sizeof res_a.y));
    CHECK(!memcmp(&res_a.metabolic, &res_b.metabolic, sizeof res_a.metabolic));
    CHECK_EQ_INT(res_a.fell, 0);
    /* the stance leg carries the body forward: the hips travel 0.4-0.8 m in 0.5 s (1.3 m/s at
       the start) and the right (swing) foot lands once */
    CHECK(res_a.distance > WM_R(0.4) && res_a.distance < WM_R(0.8));
    CHECK_EQ_INT(res_a.n_td[0], 1);
    CHECK(res_a.metabolic > WM_R(0.0));
}

/* The run in pieces (wm_walker_begin, wm_walker_advance): the same run bitwise, and a copied
   work a checkpoint that goes on as its original. */
static wm_walker_work work_c;
static void test_advance(void)
{
    const wm_walker_t w = published();
    wm_walker_t v = w;
    wm_walker_result r;
    SECTION("walker run in pieces, checkpoints");
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(0.8), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_EQ_INT(wm_walker_begin(&w, NULL, &work_b), WM_OK);
    CHECK_EQ_INT(wm_walker_advance(&w, &work_b, WM_R(0.0), &res_b, NULL, NULL), WM_OK);
    CHECK(res_b.t_end == WM_R(0.0) && res_b.distance == WM_R(0.0));
    CHECK_EQ_INT(wm_walker_advance(&w, &work_b, WM_R(0.3), &res_b, NULL, NULL), WM_OK);
    CHECK_NEAR((double)res_b.t_end, 0.3, 1e-4);
    work_c = work_b; /* the checkpoint at 0.3 s */
    CHECK_EQ_INT(wm_walker_advance(&w, &work_b, WM_R(0.3), &res_b, NULL, NULL), WM_OK); /* there already */
    CHECK_NEAR((double)res_b.t_end, 0.3, 1e-4);
    CHECK_EQ_INT(wm_walker_advance(&w, &work_b, WM_R(0.8), &res_b, NULL, NULL), WM_OK);
    CHECK(!memcmp(res_a.y, res_b.y, sizeof res_a.y));
    CHECK(res_a.t_end == res_b.t_end && res_a.metabolic == res_b.metabolic && res_a.stop_torque == res_b.stop_torque);
    CHECK(res_a.n_td[0] == res_b.n_td[0] && res_a.td[0][0] == res_b.td[0][0]);
    CHECK_EQ_INT(wm_walker_advance(&w, &work_c, WM_R(0.8), &r, NULL, NULL), WM_OK);
    CHECK(!memcmp(res_a.y, r.y, sizeof r.y) && r.metabolic == res_a.metabolic);
    /* refusals: another structure, a bad goal, a work never begun; the result so far kept */
    v.h = WM_R(5e-5);
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EDOMAIN);
    CHECK(r.t_end == res_b.t_end);
    v = w;
    v.knee_kind = WM_WALKER_KNEE_3R60;
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EDOMAIN);
    v = w;
    v.h = WM_R(1e-5);
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EDOMAIN);
    v = w;
    v.control_dt = WM_R(2e-3);
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EDOMAIN);
    v.control_dt = WM_R(5e-4);
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EDOMAIN);
    v = w;
    v.cmg.on = 1;
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EDOMAIN);
    v = w;
    v.walkmech.on = 1;
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EDOMAIN);
    v = w;
    v.ros2 = 1;
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EDOMAIN);
    /* a goal behind the run (or before its start) is reached already */
    CHECK_EQ_INT(wm_walker_advance(&w, &work_b, WM_R(-1.0), &r, NULL, NULL), WM_OK);
    CHECK(r.t_end == res_b.t_end);
    v = w;
    v.reflex[0].kp = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_advance(&v, &work_b, WM_R(1.0), &r, NULL, NULL), WM_ENONFINITE);
    CHECK_EQ_INT(wm_walker_begin(&v, NULL, &work_c), WM_ENONFINITE);
    CHECK_EQ_INT(wm_walker_advance(&w, &work_c, WM_R(1.0), &r, NULL, NULL), WM_EINVAL); /* not begun */
    CHECK_EQ_INT(wm_walker_advance(&w, &work_b, WM_R(NAN), &r, NULL, NULL), WM_EDOMAIN);
    CHECK_EQ_INT(wm_walker_advance(&w, &work_b, WM_R(1e30), &r, NULL, NULL), WM_ERANGE);
    CHECK_EQ_INT(wm_walker_advance(NULL, &work_b, WM_R(1.0), &r, NULL, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_walker_begin(&w, NULL, NULL), WM_EINVAL);
    /* a run that fell stays ended: with fall_height above the hips the walker "falls" at the
       first sample, and an advance after it changes nothing */
    v = w;
    v.fall_height = WM_R(1.2);
    CHECK_EQ_INT(wm_walker_begin(&v, NULL, &work_c), WM_OK);
    CHECK_EQ_INT(wm_walker_advance(&v, &work_c, WM_R(1.0), &r, NULL, NULL), WM_OK);
    CHECK_EQ_INT(r.fell, 1);
    {
        const wm_real t_fell = r.t_end;
        CHECK_EQ_INT(wm_walker_advance(&v, &work_c, WM_R(2.0), &r, NULL, NULL), WM_OK);
        CHECK(r.fell && r.t_end == t_fell);
    }
    /* Timmers eq 3 with Table I's fall weights: the gait's cost plus epsilon 15 times Delta H
       (a finished run: the other terms alike) */
    res_b.dh_max = WM_R(0.25);
    CHECK_NEAR((double)wm_walker_fall_cost(&w, &res_b, WM_R(0.8)),
               (double)wm_walker_cost(&w, &res_b, WM_R(0.8), 0) + 15.0 * 0.25, TOL(1e-9, 1e-4));
    CHECK(wm_walker_fall_cost(NULL, &res_b, WM_R(0.8)) == WM_R(1e30));
}

/* The joint angles at each control sample of a run (its observer). */
#define ROS2_SAMPLES 2001
typedef struct angles_rec {
    int n;
    wm_real q[ROS2_SAMPLES][6];
} angles_rec;
static angles_rec rec_rk4, rec_ros2;
static void record_angles(void *ctx, wm_real t, const wm_real *y, const wm_biped_out *o,
                          const wm_real stim[2][WM_WALKER_MUSCLES])
{
    angles_rec *r = (angles_rec *)ctx;
    int j;
    (void)t, (void)y, (void)stim;
    if (r->n >= ROS2_SAMPLES) return;
    for (j = 0; j < 6; ++j) r->q[r->n][j] = o->joint[j];
    ++r->n;
}

static void test_ros2(void)
{
    wm_walker_t w = published(), v = published();
    double sq = 0.0, rms_deg;
    int i, j, n;
    SECTION("walker on ROS2 at 0.2 ms beside RK4 at 20 us (the published set, 2 s)");
    v.ros2 = 1;
    v.h = WM_R(2e-4);
    rec_rk4.n = rec_ros2.n = 0;
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(2.0), &work_a, &res_a, record_angles, &rec_rk4), WM_OK);
    CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(2.0), &work_b, &res_b, record_angles, &rec_ros2), WM_OK);
    /* the same outcome: no fall, the same touchdowns each within 5 ms, the same distance within
       1 %, and the six joint angles over the 2 s within 0.5 deg RMS (the criterion of a faithful
       stepper that we hold the whole bodies to; measured 0.04 deg: docs/readings.md) */
    CHECK_EQ_INT(res_a.fell + res_b.fell, 0);
    CHECK_EQ_INT(res_a.n_td[0], res_b.n_td[0]);
    CHECK_EQ_INT(res_a.n_td[1], res_b.n_td[1]);
    for (j = 0; j < 2; ++j)
        for (i = 0; i < res_a.n_td[j] && i < res_b.n_td[j]; ++i)
            CHECK((double)wm_fabs(res_a.td[j][i] - res_b.td[j][i]) <= TOL(0.005, 0.01));
    CHECK(wm_fabs(res_b.distance / res_a.distance - WM_R(1.0)) < WM_R(0.01));
    n = rec_rk4.n < rec_ros2.n ? rec_rk4.n : rec_ros2.n;
    CHECK(n >= 1990);
    for (i = 0; i < n; ++i)
        for (j = 0; j < 6; ++j) {
            const double d = (double)(rec_rk4.q[i][j] - rec_ros2.q[i][j]);
            sq += d * d;
        }
    rms_deg = sqrt(sq / (6.0 * (double)(n > 0 ? n : 1))) * 180.0 / 3.14159265358979;
    printf("     joint angles RMS %.3f deg over %d samples; distance %.4f / %.4f m\n", rms_deg, n,
           (double)res_b.distance, (double)res_a.distance);
    /* in float the Jacobian's differences step sqrt(eps) = 3e-4 of each state, and the touchdowns
       and angles agree less (measured: 0.52 deg, a touchdown 6 ms apart) */
    CHECK(rms_deg < TOL(0.5, 1.0));
}

/* The prosthetic knee's stance flexion sigma and whole flexion at the observer's 1 kHz, for
   the two-joint amputee's books to be counted again (test_two_joint_amputee). */
#define TRACE_MAX 8192
typedef struct knee_trace {
    int n;
    double t[TRACE_MAX], sigma[TRACE_MAX], knee[TRACE_MAX];
} knee_trace;
static knee_trace trace;
static void knee_observer(void *ctx, wm_real t, const wm_real *y, const wm_biped_out *o,
                          const wm_real stim[2][WM_WALKER_MUSCLES])
{
    knee_trace *k = (knee_trace *)ctx;
    (void)y;
    (void)stim;
    if (k->n >= TRACE_MAX) return;
    k->t[k->n] = (double)t;
    k->sigma[k->n] = (double)o->stance;
    k->knee[k->n++] = (double)o->joint[1];
}

static void test_amputee(void)
{
    wm_walker_t w = amputee(), v;
    wm_real p[WM_WALKER_PARAMS_MAX];
    int i, n = 0;
    SECTION("walker amputee");
    CHECK_EQ_INT(wm_walker_check(&w), WM_OK);
    CHECK_EQ_INT(wm_walker_params_count(&w), 44);
    for (i = 0; i < WM_WALKER_MUSCLES; ++i) n += w.present[0][i];
    CHECK_EQ_INT(n, 3); /* HAM, GLU, HFL on the residual hip */
    CHECK(w.present[0][WM_REFLEX_HFL] && !w.present[0][WM_REFLEX_VAS]);
    CHECK_NEAR(w.muscle[0][WM_REFLEX_GLU].f_max, 900.0, 0.0); /* Timmers Table C-3 */
    /* the 3R60's two joints and its one-joint switch: the option, the stance joint they set,
       the knee kinds that admit a stance joint and the switch's refusals */
    CHECK_EQ_INT(w.knee_kind, WM_WALKER_KNEE_3R60);
    CHECK_EQ_INT(w.body.stance_joint, 1);
    CHECK_NEAR(wm_walker_option_get(&w, 9), 0.0, 0.0);
    CHECK(!strcmp(wm_walker_option_name(9), "ebs_switch"));
    CHECK_NEAR(wm_walker_option_get(&w, WM_WALKER_OPTIONS), 0.0, 0.0);
    v = w;
    CHECK_EQ_INT(wm_walker_3r60_switch(&v, 1), WM_OK);
    CHECK_EQ_INT(v.knee_kind, WM_WALKER_KNEE_3R60_SWITCH);
    CHECK_EQ_INT(v.body.stance_joint, 0);
    CHECK_NEAR(v.body.shank[0].distal.x, 0.0, 0.0); /* the pylon straight under the one joint */
    CHECK_NEAR(wm_walker_option_get(&v, 9), 1.0, 0.0);
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);
    v.body.stance_joint = 1; /* a stance joint beside the one-joint switch */
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    CHECK_EQ_INT(wm_walker_3r60_switch(&v, 0), WM_OK);
    CHECK_NEAR(v.body.shank[0].distal.x, 0.04, TOL(1e-15, 1e-7)); /* WM_WALKER_KNEE_BEHIND again */
    v.body.stance_joint = 0; /* the two-joint 3R60 without its stance joint */
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.knee_kind = WM_WALKER_KNEE_INTERFACE; /* the 3R60 as a user's knee: a stance joint allowed */
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);
    CHECK_EQ_INT(wm_walker_3r60_switch(&v, 1), WM_EDOMAIN); /* no switch on a knee of the interface */
    v.body.stance_joint = 0;
    CHECK_EQ_INT(wm_walker_check(&v), WM_OK);
    v.knee = wm_knee_default(WM_KNEE_SPRING);
    CHECK_EQ_INT(wm_walker_3r60_switch(&v, 0), WM_EDOMAIN); /* no 3R60 */
    CHECK_EQ_INT(wm_walker_3r60_switch(NULL, 0), WM_EINVAL);
    /* the prosthetic hip's own gains: p_kp moves the right leg's, not the left's */
    CHECK_EQ_INT(wm_walker_param_set_named(&w, "p_kp", WM_R(3.0)), 1);
    CHECK_NEAR(w.reflex[0].kp, 3.0, 0.0);
    CHECK_NEAR(w.reflex[1].kp, 1.91, TOL(1e-15, 1e-6));
    wm_walker_params_get(&w, p);
    CHECK_NEAR(p[31], 3.0, 0.0);
    /* Geyer's stick spring is his 80 kg model's BW per 10 cm: naming the option that is already
       in force (anchored_stick 0) leaves the amputee's lighter body with it, a round trip */
    CHECK_NEAR(w.body.k_tangent, 80.0 * 9.81 / 0.1, TOL(1e-9, 1e-2));
    v = w;
    CHECK_EQ_INT(wm_walker_param_set_named(&v, "anchored_stick", WM_R(0.0)), 1);
    CHECK(!memcmp(&v.body.k_tangent, &w.body.k_tangent, sizeof w.body.k_tangent));
    /* an intact gain set by name reaches the prosthetic leg's unused laws too */
    CHECK_EQ_INT(wm_walker_param_set_named(&w, "g_sol", WM_R(1.5)), 1);
    CHECK_NEAR(w.reflex[0].g_sol, 1.5, 0.0);
    CHECK_NEAR(w.reflex[0].kp, 3.0, 0.0);
    /* the absent muscles stay still and exert nothing; the run is finite */
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(0.3), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_NEAR(res_a.y[WM_WALKER_ACT + WM_REFLEX_VAS], 0.01, TOL(1e-15, 1e-7));
    for (i = 0; i < WM_WALKER_STATES; ++i) CHECK(wm_isfinite(res_a.y[i]));
    v = w;
    v.ankle_k[0] = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.ankle_c[0] = WM_R(-1.0);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
}

/* The body's angular momentum about its centre of mass in the biped's angle sense (about -y),
   from the segments' centres of mass (wm_walker_leg_point) and rates. */
static double body_momentum(const wm_walker_t *w, const wm_real *y)
{
    const wm_real *qd = y + WM_BIPED_DOF;
    wm_vec2 p[8], v[8];
    double m[8], I[8], om[8], M = 0.0, cx = 0.0, cz = 0.0, vx = 0.0, vz = 0.0, L = 0.0;
    const wm_real c = wm_cos(y[2]), s = wm_sin(y[2]);
    const wm_vec2 r = wm_vec2_make(c * w->body.hat.com.x - s * w->body.hat.com.z,
                                   s * w->body.hat.com.x + c * w->body.hat.com.z);
    int i, leg, seg;
    p[0] = wm_vec2_add(wm_vec2_make(y[0], y[1]), r);
    v[0] = wm_vec2_add(wm_vec2_make(qd[0], qd[1]), wm_vec2_scale(wm_vec2_perp(r), qd[2]));
    m[0] = (double)w->body.hat.mass;
    I[0] = (double)w->body.hat.inertia;
    om[0] = (double)qd[2];
    for (leg = 0; leg < 2; ++leg)
        for (seg = 0; seg < 3; ++seg) {
            const wm_segment_t *g = seg == 0 ? &w->body.thigh[leg] : seg == 1 ? &w->body.shank[leg] : &w->body.foot[leg];
            i = 1 + 3 * leg + seg;
            p[i] = wm_walker_leg_point(w, y, NULL, leg, seg, g->com, &v[i], NULL);
            m[i] = (double)g->mass;
            I[i] = (double)g->inertia;
            om[i] = (double)qd[3 + 3 * leg + seg];
        }
    /* the 3R60's chassis (its centre on the stance joint's axis, the right thigh's distal
       point), turning at the thigh's rate less sigma's */
    CHECK(w->body.chassis.com.x == 0 && w->body.chassis.com.z == 0);
    p[7] = wm_walker_leg_point(w, y, NULL, 0, 0, w->body.thigh[0].distal, &v[7], NULL);
    m[7] = w->body.stance_joint ? (double)w->body.chassis.mass : 0.0;
    I[7] = w->body.stance_joint ? (double)w->body.chassis.inertia : 0.0;
    om[7] = (double)qd[3] - (double)qd[WM_BIPED_STANCE];
    for (i = 0; i < 8; ++i) {
        M += m[i];
        cx += m[i] * (double)p[i].x;
        cz += m[i] * (double)p[i].z;
        vx += m[i] * (double)v[i].x;
        vz += m[i] * (double)v[i].z;
    }
    cx /= M;
    cz /= M;
    vx /= M;
    vz /= M;
    for (i = 0; i < 8; ++i) /* (p - c) x m (v - v_c) + I w, counterclockwise in the x-z view */
        L += m[i] * (((double)p[i].x - cx) * ((double)v[i].z - vz) - ((double)p[i].z - cz) * ((double)v[i].x - vx)) +
             I[i] * om[i];
    return L;
}

static void test_cmg(void)
{
    wm_walker_t w = amputee(), v;
    wm_walker_books books;
    wm_real y[WM_WALKER_STATES], y1[WM_WALKER_STATES], dy[WM_WALKER_STATES];
    wm_biped_out o;
    wm_vec2 p, vel, acc, pm, vm, F;
    double H, L0, L1, dsin, m0;
    const double k = 80.0 * 9.81 / 0.01; /* the ground's k: BW per cm */
    int i, leg, seg;
    SECTION("walker CMG case study");
    m0 = (double)wm_walker_mass(&w);
    CHECK_EQ_INT(wm_walker_add_cmg(&w), WM_OK);
    CHECK_EQ_INT(wm_walker_check(&w), WM_OK);
    /* the CMG's 1 kg joins the prosthetic shank, 0.05 m below its centre of mass */
    CHECK_NEAR(wm_walker_mass(&w), m0 + 1.0, TOL(1e-12, 1e-5));
    CHECK_NEAR(w.body.shank[0].com.z, (0.2 * -0.25 + 1.0 * -0.30) / 1.2, TOL(1e-12, 1e-6));
    /* a leg's points against the multibody's (position, velocity) and, for the acceleration,
       the velocity's central difference along the state's own rates */
    CHECK_EQ_INT(wm_walker_init(&w, y), WM_OK);
    for (i = 0; i < WM_WALKER_STATES; ++i) work_a.y[i] = y[i];
    CHECK_EQ_INT(wm_walker_start_(&w, &work_a, &books, &res_a), WM_OK); /* the run's own setup */
    for (i = 0; i < 2 * WM_WALKER_MUSCLES; ++i) work_a.stim[i / WM_WALKER_MUSCLES][i % WM_WALKER_MUSCLES] = WM_R(0.1);
    y[WM_BIPED_DOF + 4] += WM_R(2.0); /* the prosthetic shank turning */
    y[WM_BIPED_DOF + 7] -= WM_R(3.0);
    CHECK_EQ_INT(wm_walker_eval_(&work_a, WM_R(0.0), y, dy, &o), WM_OK);
    for (leg = 0; leg < 2; ++leg)
        for (seg = 0; seg < 3; ++seg) {
            const wm_vec2 at = wm_vec2_make(WM_R(0.03), WM_R(-0.1));
            double e = 1e-6;
            wm_vec2 va, vb;
            p = wm_walker_leg_point(&w, y, work_a.eval.qdd_y, leg, seg, at, &vel, &acc);
            pm = wm_mb_point(work_a.eval.kin, wm_biped_frame(&w.body, leg, (wm_biped_part)seg), at, &vm);
            CHECK_NEAR(p.x, pm.x, TOL(1e-12, 1e-5));
            CHECK_NEAR(p.z, pm.z, TOL(1e-12, 1e-5));
            CHECK_NEAR(vel.x, vm.x, TOL(1e-12, 1e-5));
            CHECK_NEAR(vel.z, vm.z, TOL(1e-12, 1e-5));
            for (i = 0; i < WM_WALKER_STATES; ++i) y1[i] = y[i] + (wm_real)e * dy[i];
            (void)wm_walker_leg_point(&w, y1, NULL, leg, seg, at, &va, NULL);
            for (i = 0; i < WM_WALKER_STATES; ++i) y1[i] = y[i] - (wm_real)e * dy[i];
            (void)wm_walker_leg_point(&w, y1, NULL, leg, seg, at, &vb, NULL);
            if (sizeof(wm_real) == sizeof(double)) {
                CHECK_NEAR(acc.x, ((double)va.x - (double)vb.x) / (2 * e), 1e-4 * (1 + fabs((double)acc.x)));
                CHECK_NEAR(acc.z, ((double)va.z - (double)vb.z) / (2 * e), 1e-4 * (1 + fabs((double)acc.z)));
            }
        }
    /* the obstacle's faces by hand (at rest: the normal law's k d) */
    v = w;
    v.obstacle.x = WM_R(1.0);
    v.obstacle.width = WM_R(0.1);
    v.obstacle.height = WM_R(0.1);
    CHECK(wm_walker_obstacle_force_(&v, wm_vec2_make(WM_R(1.005), WM_R(0.05)), wm_vec2_make(0, 0), &F));
    CHECK_NEAR(F.x, -k * 0.005, TOL(1e-9, 1e-2));
    CHECK_NEAR(F.z, 0.0, TOL(1e-9, 1e-3));
    CHECK(wm_walker_obstacle_force_(&v, wm_vec2_make(WM_R(1.05), WM_R(0.098)), wm_vec2_make(0, 0), &F));
    CHECK_NEAR(F.z, k * 0.002, TOL(1e-9, 1e-2));
    CHECK(wm_walker_obstacle_force_(&v, wm_vec2_make(WM_R(1.097), WM_R(0.05)), wm_vec2_make(0, 0), &F));
    CHECK_NEAR(F.x, k * 0.003, TOL(1e-9, 1e-2));
    /* moving down the front face at 1 m/s: sliding friction mu N up the face */
    CHECK(wm_walker_obstacle_force_(&v, wm_vec2_make(WM_R(1.005), WM_R(0.05)), wm_vec2_make(0, -1), &F));
    CHECK_NEAR(F.z, -0.8 * (double)F.x, 1e-4 * fabs((double)F.x)); /* regularised over v_eps = 0.01 m/s */
    CHECK(!wm_walker_obstacle_force_(&v, wm_vec2_make(WM_R(0.99), WM_R(0.05)), wm_vec2_make(0, 0), &F));
    CHECK(!wm_walker_obstacle_force_(&v, wm_vec2_make(WM_R(1.05), WM_R(0.11)), wm_vec2_make(0, 0), &F));
    /* the CMG's torque on the body: in flight (no ground, gravity no torque about the centre
       of mass, muscles and stops internal) the body's angular momentum changes exactly as the
       flywheel's y momentum H sin gamma does (Timmers D-6: tau_s = -dH/dt); the fall
       controller turns the gimbal (a detector that fires at once) */
    v = w;
    v.cmg.trip.threshold = WM_R(1e-9);
    v.cmg.fall_time = WM_R(1.0);
    v.fly_height = WM_R(10.0);
    /* the chassis on the knee's axis: its fast modes (1e5-3e5 1/s, under-resolved at 20 us)
       then turn it about its own centre and move no momentum (test_biped has the offset) */
    v.body.chassis.distal.x = v.body.shank[0].distal.x = v.body.shank[0].com.x = WM_R(0.0);
    CHECK_EQ_INT(wm_walker_init(&v, y), WM_OK);
    y[1] += WM_R(3.0);
    y[WM_BIPED_DOF + 3] += WM_R(3.0); /* the prosthetic leg swinging forward: D-11's rate term */
    L0 = body_momentum(&v, y);
    CHECK_EQ_INT(wm_walker_run(&v, y, WM_R(0.3), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK((double)res_a.t_detect >= 0.0 && (double)res_a.t_detect < 0.01);
    L1 = body_momentum(&v, res_a.y);
    H = (double)(wm_cmg_inertia_ss(&v.cmg.cmg) * v.cmg.cmg.omega);
    CHECK_NEAR(H, 0.75 * 1.0 * 0.04 * 0.04 * 2100.0, TOL(1e-9, 1e-6) * H); /* D-1: 3/4 m r^2 Omega */
    dsin = H * (sin((double)work_a.gimbal.gamma) - sin((double)v.cmg.cmg.gamma0));
    /* the gimbal turned to -90 deg, all of H along -y: the whole exchange one way,
       H (1 - sin 70 deg) = 0.152 N m s */
    CHECK_NEAR(dsin, -H * (1.0 - sin(70.0 * 3.14159265358979323846 / 180.0)), TOL(1e-3, 1e-2));
    CHECK_NEAR(L1 - L0, dsin, TOL(1e-6, 2e-3) * fabs(dsin));
    CHECK((double)res_a.ap_fall_peak > 1.0 && (double)res_a.ap_fall_peak <= H * 20.0); /* within H gamma'_max */
    CHECK((double)res_a.dh_max > 0.0 && (double)res_a.dh_max <= 2.0 * H);
    /* the shank's y axis to the right: the flywheel's y momentum counts the other way on the
       body's (about -y), -H sin gamma */
    v.cmg.y_right = 1;
    CHECK_EQ_INT(wm_walker_run(&v, y, WM_R(0.3), &work_a, &res_a, NULL, NULL), WM_OK);
    dsin = H * (sin((double)work_a.gimbal.gamma) - sin((double)v.cmg.cmg.gamma0));
    CHECK(fabs(dsin) > 0.1);
    CHECK_NEAR(body_momentum(&v, res_a.y) - L0, -dsin, TOL(1e-6, 2e-3) * fabs(dsin));
    v.cmg.y_right = 0;
    /* the walk controller alone is neutral in the plane: D-8's swing reference -w_z is 0 and
       D-7's feed-forward cancels the gyroscopic load, so gamma stays at gamma0 and tau_AP at 0
       (unless the motor saturates: |tau_GM| < tau_max here) */
    v.cmg.fall_control = 0;
    CHECK_EQ_INT(wm_walker_run(&v, y, WM_R(0.3), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK(res_a.gm_peak < v.cmg.cmg.tau_max && (double)res_a.gm_peak > 0.0);
    CHECK_NEAR(res_a.ap_walk_peak, 0.0, 0.0);
    CHECK_NEAR(body_momentum(&v, res_a.y), L0, TOL(1e-6, 2e-3) * (1.0 + fabs(L0)));
    /* the checks of the new fields */
    v = w;
    v.cmg.fall_time = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.obstacle.x = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.obstacle.feet = 4;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.cmg.y_right = 2;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.cmg.substeps = 0;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.cmg.cmg.omega = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = published();
    v.cmg.on = 1; /* a CMG needs the prosthetic shank */
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
}

/* An obstacle in the feet's path (a box 5 cm long and 6 cm high, 0.25 m ahead): the collision
   is found, and the obstacle acts only on contact: up to just before the collision the run is
   bitwise the run without it, a box that no foot may touch (feet 0) changes nothing, and the
   collision changes the run after it. */
static void test_obstacle(void)
{
    wm_walker_t w = amputee(), v;
    wm_real t_col;
    int i, same = 1;
    SECTION("walker: an obstacle acts from the collision on, and only then");
    w.h = WM_R(2e-5); /* the 3R60's chassis needs steps under about 40 us with RK4 */
    w.obstacle.x = WM_R(0.25);
    w.obstacle.width = WM_R(0.05);
    w.obstacle.height = WM_R(0.06);
    w.obstacle.feet = 3;
    CHECK_EQ_INT(wm_walker_check(&w), WM_OK);
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(0.6), &work_a, &res_a, NULL, NULL), WM_OK);
    t_col = res_a.t_collision;
    CHECK((double)t_col > 0.0 && (double)t_col < 0.6);
    if (!((double)t_col > 0.05)) return;
    v = w;
    v.obstacle.feet = 0; /* no foot may touch it */
    CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(0.6), &work_b, &res_b, NULL, NULL), WM_OK);
    CHECK_NEAR(res_b.t_collision, -1.0, 0.0);
    for (i = 0; i < WM_WALKER_STATES; ++i) same &= res_a.y[i] == res_b.y[i];
    CHECK(!same); /* the collision changed the run */
    CHECK_EQ_INT(wm_walker_run(&w, NULL, t_col - WM_R(0.01), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_EQ_INT(wm_walker_run(&v, NULL, t_col - WM_R(0.01), &work_b, &res_b, NULL, NULL), WM_OK);
    CHECK(!memcmp(res_a.y, res_b.y, sizeof res_a.y)); /* before it: bitwise the free run */
}

/* Standing: Geyer & Herr 2010's reflexes alone do not stand (a walking controller), with the
   standing-balance reflex (wm_walker_stand_t, our addition) the shipped gains stand. Both feet
   together, knees 6 deg flexed, at rest. */
static void test_standing(void)
{
    wm_walker_t w = published();
    int i, n;
    SECTION("walker standing");
    n = walker_params_read("tests/data/walker_standing_params.txt", &w);
    if (n < 0) { /* the emulated Cortex-M4F has no file system */
        printf("     tests/data/walker_standing_params.txt not readable here: the standing test runs on the host builds\n");
        return;
    }
    CHECK_EQ_INT(n, WM_WALKER_PARAMS + 6); /* its 31 parameters and the 6 options it was found with */
    CHECK_NEAR(w.h, 1e-4, TOL(1e-18, 1e-10));
    CHECK_EQ_INT(w.load_grf, 1);
    CHECK_EQ_INT(w.reflex[0].trailing_mix + w.reflex[1].trailing_mix, 0);
    w.pose.speed = WM_R(0.0);
    w.pose.trunk = WM_R(0.0);
    for (i = 0; i < 3; ++i) w.pose.stance[i] = w.pose.swing[i] = WM_R(3.0) * WM_DEG;
    w.pose.stance[1] = w.pose.swing[1] = WM_R(6.0) * WM_DEG;
    /* the reflexes alone: down within 5 s */
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(5.0), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_EQ_INT(res_a.fell, 1);
    CHECK((double)res_a.t_end < 5.0);
    /* with the balance reflex: 5 s up, the hips within 5 cm of where they stood, no step */
    w.stand.kp = WM_R(20.0);
    CHECK_EQ_INT(wm_walker_check(&w), WM_OK);
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(5.0), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_EQ_INT(res_a.fell, 0);
    CHECK_NEAR(res_a.t_end, 5.0, TOL(1e-9, 1e-4));
    CHECK(fabs((double)res_a.distance) < 0.05);
    CHECK((double)res_a.y[1] > 0.95);
    CHECK_EQ_INT(res_a.n_td[0] + res_a.n_td[1], 2); /* the two feet's first contact only */
    CHECK_EQ_INT(res_a.n_lo[0] + res_a.n_lo[1], 0);
    w.stand.delay = WM_R(1.0); /* beyond the delay line */
    CHECK_EQ_INT(wm_walker_check(&w), WM_EDOMAIN);
    w.stand.delay = WM_R(0.02);
    w.stand.kd = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&w), WM_ENONFINITE);
}

/* A few seconds of walking with the shipped set (its 0.1 ms options): the gait's books. The
   counts follow from the definitions (bodies.h wm_walker_result): the quality means start at the
   4th touchdown, one sample per control period after it; a stance's peak lies between the weight
   it carries on average and the run's peak. */
static void test_walk_books(void)
{
    wm_walker_t w = published();
    int leg, i, n;
    SECTION("walker: three seconds of the shipped gait, its events and quality books");
    n = walker_params_read("data/walker_params.txt", &w);
    if (n < 0) {
        printf("     data/walker_params.txt not readable here: the walk runs on the host builds\n");
        return;
    }
    CHECK_EQ_INT(wm_walker_run(&w, NULL, WM_R(3.0), &work_a, &res_a, NULL, NULL), WM_OK);
    CHECK_EQ_INT(res_a.fell, 0);
    CHECK(res_a.n_td[0] + res_a.n_td[1] >= 5);
    for (leg = 0; leg < 2; ++leg)
        for (i = 1; i < res_a.n_td[leg]; ++i) CHECK(res_a.td[leg][i] > res_a.td[leg][i - 1]);
    {
        /* the 4th touchdown overall, and the control samples from it to the end */
        wm_real t4 = WM_R(1e9), all[2 * WM_WALKER_MAX_EVENTS];
        int m = 0, j, k;
        for (leg = 0; leg < 2; ++leg)
            for (i = 0; i < res_a.n_td[leg]; ++i) all[m++] = res_a.td[leg][i];
        for (j = 0; j < m; ++j) { /* the 4th smallest */
            int below = 0;
            for (k = 0; k < m; ++k) below += all[k] < all[j];
            if (below == 3) t4 = all[j];
        }
        CHECK(t4 < WM_R(3.0));
        /* an event is dated to its first sample and counted WM_WALKER_DEBOUNCE samples later */
        CHECK(abs(res_a.quality_samples - ((int)((3.0 - (double)t4) / (double)w.control_dt + 0.5) -
                                           WM_WALKER_DEBOUNCE)) <= 2);
    }
    CHECK(res_a.quality_toe_offs >= 1 && res_a.quality_swings >= 1);
    CHECK((double)res_a.stance_peak_force_mean >= 0.8);
    CHECK(res_a.stance_peak_force_mean <= res_a.peak_force_bw);
    /* the per-stride peak: the largest stance's, between their mean and the whole run's peak */
    CHECK(res_a.stance_peak_force_max >= res_a.stance_peak_force_mean);
    CHECK(res_a.stance_peak_force_max <= res_a.peak_force_bw);
    CHECK((double)res_a.swing_knee_peak > 0.3 && (double)res_a.swing_knee_peak < 1.6); /* rad */
}

/* WalkMECH as the amputee's prosthetic leg: its set-up by hand (C2's top where the WalkMECH leg
   has it relative to the knee, its rest length on the walker's segments), the checks, C2's pull
   and the slider's rate by hand at a state, the device's trigger on the prosthetic foot, and a
   run that stays finite with the slider on its rail. */
/* The amputee on both of the 3R60's joints (data/amputee_params.txt, searched in both
   precisions): its books' stance and swing flexion of the prosthetic knee counted again from
   the observer's 1 kHz trace over the stances and swings the run's own events bound (those
   that end after the fourth touchdown, as the books take them); sigma within its stops'
   reach; and on the one-joint switch (data/amputee_switch_params.txt) no stance flexion at
   all. Host builds (the emulated Cortex-M4F cannot read the files). */
static void test_two_joint_amputee(void)
{
    static wm_walker_t v;
    SECTION("walker amputee on both of the 3R60's joints: its books counted again");
    v = amputee();
    if (walker_params_read("data/amputee_params.txt", &v) > 0) {
        double t4 = 1e9, sum_s = 0.0, sum_k = 0.0, lo_min = 1e9, hi_max = -1e9;
        int i0 = 0, i1 = 0, n, j, ns = 0, nk = 0;
        CHECK_EQ_INT(v.body.stance_joint, 1);
        CHECK_EQ_INT(v.knee_kind, WM_WALKER_KNEE_3R60);
        memset(&trace, 0, sizeof trace);
        CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(8.0), &work_a, &res_a, knee_observer, &trace), WM_OK);
        CHECK(!res_a.fell);
        for (n = 0; n < 4 && (i0 < res_a.n_td[0] || i1 < res_a.n_td[1]); ++n) /* the 4th touchdown */
            t4 = (i1 >= res_a.n_td[1] || (i0 < res_a.n_td[0] && res_a.td[0][i0] < res_a.td[1][i1]))
                     ? (double)res_a.td[0][i0++] : (double)res_a.td[1][i1++];
        /* a stance: a touchdown to the next lift-off; a swing: a lift-off to the next touchdown */
        for (i0 = 0; i0 < res_a.n_td[0]; ++i0) {
            const double a = (double)res_a.td[0][i0];
            double b = -1.0, peak = 0.0;
            for (i1 = 0; i1 < res_a.n_lo[0]; ++i1)
                if ((double)res_a.lo[0][i1] > a) { b = (double)res_a.lo[0][i1]; break; }
            if (b < 0.0 || b <= t4) continue;
            for (j = 0; j < trace.n; ++j)
                if (trace.t[j] >= a && trace.t[j] <= b && trace.sigma[j] > peak) peak = trace.sigma[j];
            sum_s += peak;
            ++ns;
        }
        for (i1 = 0; i1 < res_a.n_lo[0]; ++i1) {
            const double a = (double)res_a.lo[0][i1];
            double b = -1.0, peak = -1e30;
            for (i0 = 0; i0 < res_a.n_td[0]; ++i0)
                if ((double)res_a.td[0][i0] > a) { b = (double)res_a.td[0][i0]; break; }
            if (b < 0.0 || b <= t4) continue;
            for (j = 0; j < trace.n; ++j)
                if (trace.t[j] >= a && trace.t[j] <= b && trace.knee[j] > peak) peak = trace.knee[j];
            sum_k += peak;
            ++nk;
        }
        for (j = 0; j < trace.n; ++j) {
            if (trace.sigma[j] < lo_min) lo_min = trace.sigma[j];
            if (trace.sigma[j] > hi_max) hi_max = trace.sigma[j];
        }
        CHECK(ns >= 3 && nk >= 3);
        CHECK_EQ_INT(res_a.prosthetic_stances, ns);
        CHECK_EQ_INT(res_a.prosthetic_swings, nk);
        /* the books sample at each control period as the observer does; their windows start a
           debounce later (sigma is near 0 there): the same peaks within 0.1 deg */
        if (ns > 0) CHECK_NEAR(res_a.prosthetic_stance_flexion, sum_s / ns, 0.1 * (double)WM_DEG);
        if (nk > 0) CHECK_NEAR(res_a.prosthetic_swing_flexion, sum_k / nk, 0.1 * (double)WM_DEG);
        /* a stance flexes the EBS (Blumentritt et al. 1997: up to 15 deg) ... */
        CHECK((double)res_a.prosthetic_stance_flexion > 5.0 * (double)WM_DEG);
        /* ... and the stops at 0 and 15 deg (5000 N m/rad) hold sigma within 3 deg of them: 260
           N m past either, more than the leg's whole moment at 3 BW on a 10 cm arm */
        CHECK(lo_min > -3.0 * (double)WM_DEG && hi_max < 18.0 * (double)WM_DEG);
        printf("     two joints: stance flexion %.2f deg (%d stances), swing %.2f deg (%d), sigma %.2f..%.2f deg\n",
               (double)res_a.prosthetic_stance_flexion / (double)WM_DEG, ns,
               (double)res_a.prosthetic_swing_flexion / (double)WM_DEG, nk, lo_min / (double)WM_DEG,
               hi_max / (double)WM_DEG);
    } else {
        printf("     data/amputee_params.txt not readable here: the walk runs on the host builds\n");
    }
#ifndef WM_FLOAT /* the one-joint set falls in float at 3.4 s (README), within its first strides */
    v = amputee();
    if (walker_params_read("data/amputee_switch_params.txt", &v) > 0) {
        CHECK_EQ_INT(v.knee_kind, WM_WALKER_KNEE_3R60_SWITCH);
        CHECK_EQ_INT(v.body.stance_joint, 0);
        CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(4.0), &work_a, &res_a, NULL, NULL), WM_OK);
        CHECK(res_a.prosthetic_stances >= 1);
        CHECK_NEAR(res_a.prosthetic_stance_flexion, 0.0, 0.0);
        CHECK((double)res_a.prosthetic_swing_flexion > 0.0);
    }
#endif
}

static void test_walkmech_walker(void)
{
    static wm_walker_t w, v;
    wm_walkmech_leg_t leg = wm_walkmech_leg_default();
    wm_walker_books books;
    static wm_real y[WM_WALKER_STATES], dy[WM_WALKER_STATES];
    wm_biped_out o;
    int i;
    SECTION("WalkMECH on the walker: set-up, checks, C2 and the slider by hand, a run");
    v = published();
    CHECK_EQ_INT(wm_walker_use_walkmech(&v, &leg), WM_EDOMAIN); /* not an amputee */
    w = amputee();
    CHECK_EQ_INT(wm_walker_use_walkmech(NULL, &leg), WM_EINVAL);
    CHECK_EQ_INT(wm_walker_use_walkmech(&w, NULL), WM_EINVAL);
    leg.leg.n = 2;
    CHECK_EQ_INT(wm_walker_use_walkmech(&w, &leg), WM_EDOMAIN);
    leg = wm_walkmech_leg_default();
    CHECK_EQ_INT(wm_walker_use_walkmech(&w, &leg), WM_OK);
    CHECK_EQ_INT(wm_walker_check(&w), WM_OK);
    CHECK_EQ_INT(w.knee_kind, WM_WALKER_KNEE_WALKMECH);
    CHECK_NEAR(w.ankle_k[0] + w.ankle_c[0], 0.0, 0.0);
    /* the leg's C2 top, (-0.0622, -0.3333) on a 0.44 m thigh, is 0.1067 m above the knee; the
       walker's residual thigh is Geyer's 0.5 m: (-0.0622, -0.3933). At rest (knee straight,
       foot flat, the slider at the back groove, -0.05 m, on the rail 0.0243 m under the ankle)
       the bottom is at (-0.05, -0.5 - 0.5 - 0.0243): C2 sqrt(0.0122^2 + 0.6310^2) long, and its
       rest length 1.18 mm more (the leg's compression at rest) */
    CHECK_NEAR(w.walkmech.c2_top.x, -0.0622, TOL(1e-15, 1e-6));
    CHECK_NEAR(w.walkmech.c2_top.z, -0.3933, TOL(1e-15, 1e-6));
    CHECK_NEAR(w.walkmech.c2_rest, sqrt(0.0122 * 0.0122 + 0.631 * 0.631) + 0.00118, TOL(1e-12, 1e-6));
    CHECK_NEAR(w.body.shank[0].mass, 1.5, TOL(0.0, 1e-6)); /* the device's */
    /* the checks */
    v = w;
    v.walkmech.dev.cl_by_clock = 1; /* no stride clock on the walker */
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.walkmech.on = 0; /* a WalkMECH knee without the device */
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.walkmech.c2_rest = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.walkmech.c2_top.z = WM_R(INFINITY);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = w;
    v.walkmech.rail_damping = WM_R(0.0);
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.walkmech.knee_stop.k = WM_R(-1.0);
    CHECK(wm_walker_check(&v) != WM_OK);
    v = w;
    v.walkmech.dev.c3_k = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&v), WM_ENONFINITE);
    v = amputee();
    v.walkmech.on = 1; /* on without the set-up: the knee is the 3R60's */
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);

    /* C2 and the slider by hand: at the initial state with the slider free on its rail (0 m,
       between the groove and the front detent, no latch), its rate is C2's pull along the rail
       over the rail's friction */
    CHECK_EQ_INT(wm_walker_init(&w, y), WM_OK);
    CHECK_NEAR(y[WM_WALKER_SLIDER], -0.05, TOL(1e-15, 1e-7)); /* it starts in the groove */
    y[WM_WALKER_SLIDER] = WM_R(0.0);
    for (i = 0; i < WM_WALKER_STATES; ++i) work_a.y[i] = y[i];
    CHECK_EQ_INT(wm_walker_start_(&w, &work_a, &books, &res_a), WM_OK);
    work_a.walkmech_mode = wm_walkmech_leg_mode_init();
    CHECK_EQ_INT(wm_walker_eval_(&work_a, WM_R(0.0), y, dy, &o), WM_OK);
    {
        const wm_vec2 top = wm_walker_leg_point(&w, y, NULL, 0, 0, w.walkmech.c2_top, NULL, NULL);
        const wm_vec2 bottom = wm_walker_leg_point(&w, y, NULL, 0, 2, wm_vec2_make(WM_R(0.0), w.walkmech.rail_z), NULL, NULL);
        const double dx = (double)(top.x - bottom.x), dz = (double)(top.z - bottom.z), len = sqrt(dx * dx + dz * dz);
        const double foot = (double)y[5]; /* the right foot's angle: the rail's direction */
        const double f = (double)wm_walkmech_c2(&w.walkmech.dev, (wm_real)(len - (double)w.walkmech.c2_rest)).f;
        const double along = f * (dx * cos(foot) + dz * sin(foot)) / len;
        CHECK(fabs(f) > 1.0); /* C2 is loaded there */
        CHECK_NEAR(dy[WM_WALKER_SLIDER], along / (double)w.walkmech.rail_damping, TOL(1e-9, 1e-3));
    }
    /* the linkage's and the slider's latches are in the discrete state ROS2's Jacobian follows */
    {
        const unsigned long none = wm_walker_discrete_(&work_a, &o);
        work_a.walkmech_mode.slider.back_inner = 1;
        CHECK((wm_walker_discrete_(&work_a, &o) ^ none) == (1UL << 31));
        work_a.walkmech_mode.slider.back_inner = 0;
        work_a.walkmech_mode.cl.engaged = 1;
        CHECK((wm_walker_discrete_(&work_a, &o) ^ none) == (1UL << 29));
        work_a.walkmech_mode.cl.engaged = 0;
    }
    /* without WalkMECH the slider is still */
    v = amputee();
    CHECK_EQ_INT(wm_walker_init(&v, y), WM_OK);
    CHECK_NEAR(y[WM_WALKER_SLIDER], 0.0, 0.0);
    for (i = 0; i < WM_WALKER_STATES; ++i) work_a.y[i] = y[i];
    CHECK_EQ_INT(wm_walker_start_(&v, &work_a, &books, &res_a), WM_OK);
    CHECK_EQ_INT(wm_walker_eval_(&work_a, WM_R(0.0), y, dy, &o), WM_OK);
    CHECK_NEAR(dy[WM_WALKER_SLIDER], 0.0, 0.0);

    /* the set-up's refusals: an amputee with the CMG (it rides on the 3R60's shank), a leg whose
       shank does not hang down; the check's: WalkMECH on an able-bodied walker, or with the CMG */
    v = amputee();
    CHECK_EQ_INT(wm_walker_add_cmg(&v), WM_OK);
    CHECK_EQ_INT(wm_walker_use_walkmech(&v, &leg), WM_EDOMAIN);
    v = amputee();
    leg.leg.seg[1].distal.z = WM_R(0.1);
    CHECK_EQ_INT(wm_walker_use_walkmech(&v, &leg), WM_EDOMAIN);
    leg = wm_walkmech_leg_default();
    v = w;
    v.amputee = 0;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);
    v = w;
    v.cmg.on = 1;
    CHECK_EQ_INT(wm_walker_check(&v), WM_EDOMAIN);

    /* the shipped WalkMECH amputee (data/amputee_walkmech_params.txt) walks its first 4 s: its
       push-offs' books (the ankle's work, what the elements gave back) are those of a push-off.
       The set is a search's in double: in float it falls (at 8.6 s on the host, within 4 s on the
       emulated Cortex-M4F; README), so these run in double */
    v = w;
#ifdef WM_FLOAT
    printf("     data/amputee_walkmech_params.txt: a double search's set (it falls in float: README), not walked here\n");
#else
    if (walker_params_read("data/amputee_walkmech_params.txt", &v) > 0) {
        CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(4.0), &work_a, &res_a, NULL, NULL), WM_OK);
        CHECK(!res_a.fell);
        CHECK(res_a.walkmech_pushoffs >= 1);
        CHECK(res_a.walkmech_pushoff_g > WM_R(1.0) && res_a.walkmech_pushoff_g < WM_R(100.0));
        CHECK(res_a.walkmech_from_storage > WM_R(0.0));
        CHECK(res_a.walkmech_cl_lost >= WM_R(0.0));
        CHECK(res_a.walkmech_stance_knee_max > WM_R(0.0) && res_a.walkmech_stance_knee_max < WM_R(1.5));
        /* its swing contacts against a count made another way: at the observer's 1 kHz, a run
           of the prosthetic foot's contact shorter than 0.1 s with 0.1 s or more without
           contact before and after it (a toe drag in mid-swing; a landing's or a toe-off's
           bounce has a stance within a few ms), from the 4th touchdown on; the two may differ
           by the swing at the boundary. The set drags its toe (README): at least one in 20 s */
        {
            drag_count dc;
            wm_real t4 = WM_R(1e9);
            int n, i0 = 0, i1 = 0;
            memset(&dc, 0, sizeof dc);
            dc.prev_end = -1.0;
            CHECK_EQ_INT(wm_walker_run(&v, NULL, WM_R(20.0), &work_a, &res_a, drag_observer, &dc), WM_OK);
            for (n = 0; n < 4 && (i0 < res_a.n_td[0] || i1 < res_a.n_td[1]); ++n) /* the 4th touchdown */
                t4 = (i1 >= res_a.n_td[1] || (i0 < res_a.n_td[0] && res_a.td[0][i0] < res_a.td[1][i1]))
                         ? res_a.td[0][i0++] : res_a.td[1][i1++];
            drag_close(&dc, WM_R(20.0));
            for (n = 0, i0 = 0; i0 < dc.n; ++i0) n += dc.start[i0] > (double)t4;
            CHECK(res_a.walkmech_swings >= 3);
            CHECK(res_a.walkmech_swing_contacts >= 1);
            CHECK(abs(res_a.walkmech_swing_contacts - n) <= 1);
            printf("     WalkMECH swing contacts in 20 s: %d in %d swings; by the 1 kHz flight-gap count %d\n",
                   res_a.walkmech_swing_contacts, res_a.walkmech_swings, n);
        }
    } else {
        printf("     data/amputee_walkmech_params.txt not readable here: the walk runs on the host builds\n");
    }
#endif

    /* a run of 2 s from Geyer's gains: it ends (it falls, a search finds gains that walk) with a
       finite state, the slider on its rail */
    CHECK(wm_walker_run(&w, NULL, WM_R(2.0), &work_a, &res_a, NULL, NULL) == WM_OK);
    for (i = 0; i < WM_WALKER_STATES; ++i) CHECK(wm_isfinite(res_a.y[i]));
    CHECK(res_a.y[WM_WALKER_SLIDER] >= w.walkmech.dev.slider_back_outer - WM_R(0.005) &&
          res_a.y[WM_WALKER_SLIDER] <= w.walkmech.dev.slider_front_outer + WM_R(0.005));
}

int main(void)
{
    test_geometry();
    test_torque_and_stops();
    test_cost_and_params();
    test_rerun();
    test_advance();
    test_ros2();
    test_amputee();
    test_cmg();
    test_standing();
    test_walk_books();
    test_two_joint_amputee();
    test_walkmech_walker();
    test_obstacle();
    return CHECK_DONE();
}
