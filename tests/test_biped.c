/* Tests of the seven-segment biped (bodies.h, wm_biped_*): a standing biped on flat ground
   settles and then stays put (no creep of its sticking feet), the ground carries exactly its
   weight, shared equally by symmetry; in flight (no contact) the centre of mass falls at g and
   keeps its horizontal speed, and the energy books close (the change of kinetic plus
   gravitational energy is the generators' and the ground's work); with contact and a knee of
   the interface the books close too; external loads (a push and a couple) move the centre of
   mass by the momentum theorem and their power closes the books; eq 5's tracking cost by hand;
   the statuses; Geyer & Herr 2010's two-state friction law by hand. */
#include "../bodies.h"
#include "check.h"

#include <string.h>

static wm_biped_tracking tracking;
static wm_biped_work scratch;
static double quad_dt = 1e-4; /* run's quadrature sub-period */

static wm_biped_sim make_sim(const wm_biped_t *m, const wm_biped_tracking *tr)
{
    wm_biped_sim s;
    s.model = m;
    s.tracking = tr;
    s.tau = NULL;
    s.knee = NULL;
    s.hip_path = NULL;
    s.knee_state = wm_knee_state_init();
    s.contact = wm_biped_contact_init();
    s.work = &scratch;
    return s;
}

/* Integrates from t0 to t1 in 1 ms periods (RK4 at h, the discrete state updated each period),
   adding up the generators' and the ground's work by the trapezoid rule on the periods. */
static int run(wm_biped_sim *s, wm_real *y, double t0, double t1, double h, double *work_in)
{
    static wm_real rk[WM_RK4_WORK_LEN(WM_BIPED_STATES)];
    const wm_rk4 r = wm_rk4_make(WM_BIPED_STATES, wm_biped_rhs, s, rk);
    wm_biped_out o;
    double t = t0, p0;
    if (wm_biped_eval(s, (wm_real)t, y, NULL, &o) != WM_OK) return 0;
    p0 = (double)(o.p_generators + o.p_ground);
    const long n = (long)((t1 - t0) / quad_dt + 0.5), per_ms = (long)(1e-3 / quad_dt + 0.5);
    long i;
    for (i = 1; i <= n; ++i) { /* fine sub-periods (0.1 ms) for the books' quadrature */
        const double t_next = t0 + quad_dt * (double)i;
        const wm_status st = wm_rk4_integrate(&r, (wm_real)t, (wm_real)t_next, (wm_real)h, y, NULL,
                                               NULL, WM_R(1e-9), NULL);
        if (st != WM_OK) {
            printf("     integrate: status %d at t = %g\n", (int)st, t);
            return 0;
        }
        if (wm_biped_eval(s, (wm_real)t_next, y, NULL, &o) != WM_OK) return 0;
        if (work_in) *work_in += 0.5 * (p0 + (double)(o.p_generators + o.p_ground)) * (t_next - t);
        p0 = (double)(o.p_generators + o.p_ground);
        t = t_next;
        if (i % per_ms == 0) wm_biped_update(s, (wm_real)t, y); /* the discrete state each 1 ms */
    }
    return 1;
}

static void test_standing(void)
{
    wm_biped_t m = wm_biped_default();
    wm_biped_sim s;
    wm_biped_out o;
    wm_real y[WM_BIPED_STATES];
    double x_settled;
    int g;
    SECTION("biped standing");
    CHECK_EQ_INT(wm_biped_check(&m), WM_OK);
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) { /* hold every joint and the HAT at 0 */
        tracking.pd[g].kp = WM_R(3000.0);
        tracking.pd[g].kd = WM_R(100.0);
    }
    CHECK_EQ_INT(wm_biped_tracking_check(&tracking), WM_OK);
    s = make_sim(&m, &tracking);
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    CHECK_NEAR(y[1], 0.92, TOL(1e-12, 1e-6)); /* thigh 0.46 + shank 0.46, the sole at the ankle */
    y[1] += WM_R(0.002);                        /* let it drop 2 mm onto the ground */
    /* the posture settles (the body leans onto its ankles' and the HAT's springs with a time
       constant of about 1.5 s; the anchored soles do not move) */
    CHECK(run(&s, y, 0.0, 6.0, 2e-4, NULL));
    x_settled = (double)y[0];
    CHECK(run(&s, y, 6.0, 16.0, 2e-4, NULL));
    /* 10 s later: no creep (the anchors hold; a regularised friction would slide) */
    CHECK_NEAR(y[0], x_settled, 1e-3);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(16.0), y, NULL, &o), WM_OK);
    /* the ground carries the weight, 80 kg g, each foot half by symmetry */
    CHECK_REL(o.mass, 80.0, TOL(1e-12, 1e-6));
    CHECK_REL(o.grf[0].z + o.grf[1].z, 80.0 * 9.81, TOL(1e-6, 1e-4));
    CHECK_REL(o.grf[0].z, o.grf[1].z, TOL(1e-9, 1e-4));
    CHECK_NEAR(o.grf[0].x + o.grf[1].x, 0.0, TOL(1e-3, 1e-2));
    CHECK(o.contacts[0] == 5 && o.contacts[1] == 5);
    /* at rest the moments balance about the origin: x_cop W = x_com W - tau_HAT (the HAT's
       generator is a torque from outside; the feet's friction acts at z = 0) */
    CHECK_NEAR(0.5 * (double)(o.cop_x[0] + o.cop_x[1]),
               (double)o.com.x - (double)o.tau[WM_BIPED_HAT] / (80.0 * 9.81), TOL(1e-4, 1e-3));
    CHECK(fabs((double)o.tau[WM_BIPED_HAT]) > 1.0); /* it does hold the lean */
    CHECK_NEAR(o.com_velocity.x, 0.0, TOL(1e-5, 1e-4));
}

static void test_terrain(void)
{
    wm_biped_t m = wm_biped_default();
    wm_biped_sim s;
    wm_biped_out o, flat;
    wm_real y[WM_BIPED_STATES], y_flat[WM_BIPED_STATES];
    const wm_real tiles[2] = {WM_R(0.01), WM_R(-0.005)};
    int g;
    SECTION("biped on a terrain tile");
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        tracking.pd[g].kp = WM_R(3000.0);
        tracking.pd[g].kd = WM_R(100.0);
    }
    /* flat, then on a tile 1 cm up (the flat part ends 10 m behind: x = 0 is on tile 0) */
    s = make_sim(&m, &tracking);
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y_flat), WM_OK);
    CHECK(run(&s, y_flat, 0.0, 1.0, 2e-4, NULL));
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(1.0), y_flat, NULL, &flat), WM_OK);
    m.terrain = tiles;
    m.terrain_n = 2;
    m.terrain_flat = WM_R(-10.5);
    m.terrain_tile = WM_R(11.0);
    CHECK_EQ_INT(wm_biped_check(&m), WM_OK);
    s = make_sim(&m, &tracking);
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] += WM_R(0.01);
    CHECK(run(&s, y, 0.0, 1.0, 2e-4, NULL));
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(1.0), y, NULL, &o), WM_OK);
    /* the same stance 1 cm higher, the same load */
    CHECK_NEAR(y[1], (double)y_flat[1] + 0.01, TOL(1e-6, 1e-4));
    CHECK_REL(o.grf[0].z + o.grf[1].z, (double)(flat.grf[0].z + flat.grf[1].z), TOL(1e-6, 2e-3));
    m.terrain_tile = WM_R(0.0);
    CHECK_EQ_INT(wm_biped_check(&m), WM_EDOMAIN);
    m.terrain_tile = WM_R(1.0);
    m.terrain_n = 0;
    CHECK_EQ_INT(wm_biped_check(&m), WM_EDOMAIN);
}

static void test_flight(void)
{
    wm_biped_t m = wm_biped_default();
    wm_biped_sim s;
    wm_biped_out o0, o1;
    wm_real y[WM_BIPED_STATES];
    double work_in = 0.0;
    int g;
    SECTION("biped in flight");
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    for (g = 0; g < WM_BIPED_HAT; ++g) { /* internal springs and dampers pulling to offsets */
        tracking.pd[g].kp = WM_R(200.0);
        tracking.pd[g].kd = WM_R(2.0);
        tracking.ref[g].a0 = WM_R(0.3) * (g % 2 ? WM_R(1.0) : WM_R(-1.0));
    }
    s = make_sim(&m, &tracking);
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] += WM_R(2.0);                          /* 2 m up: no contact for the 0.5 s */
    y[WM_BIPED_DOF + 0] = WM_R(1.2);            /* moving forward at 1.2 m/s */
    y[WM_BIPED_DOF + 1] = WM_R(0.5);            /* and up at 0.5 m/s */
    y[WM_BIPED_DOF + 2] = WM_R(0.4);            /* the HAT turning */
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o0), WM_OK);
    CHECK(run(&s, y, 0.0, 0.5, 1e-4, &work_in));
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.5), y, NULL, &o1), WM_OK);
    CHECK(o1.contacts[0] == 0 && o1.contacts[1] == 0);
    /* the centre of mass: horizontal speed kept, vertical speed down by g t (internal forces
       cannot move it) */
    CHECK_NEAR(o1.com_velocity.x, o0.com_velocity.x, TOL(1e-7, 1e-4));
    CHECK_NEAR(o1.com_velocity.z, (double)o0.com_velocity.z - 9.81 * 0.5, TOL(1e-7, 1e-4));
    CHECK_NEAR(o1.com.x, (double)o0.com.x + 0.5 * (double)o0.com_velocity.x, TOL(1e-7, 1e-4));
    /* the books: energy change = the generators' work (no ground) */
    CHECK_NEAR((double)(o1.energy - o0.energy), work_in, TOL(2e-3, 5e-2)); /* the trapezoid's error */
    CHECK(fabs(work_in) > 1.0); /* the springs and dampers did work */
}

/* External loads: a constant push F on the HAT's centre of mass and a couple M on the right
   shank (the load callback), with the walker's springs. */
typedef struct push_load {
    wm_vec2 F;
    wm_real M;
    wm_status answer; /* what the callback returns */
    int nan;          /* 1: it writes a NaN */
} push_load;

static wm_status push_fn(void *ctx, const wm_mb_t *mb, const wm_mb_frame *kin, wm_real t,
                         const wm_real *y, wm_real *Q, wm_real *power)
{
    const push_load *p = (const push_load *)ctx;
    wm_vec2 v;
    (void)t;
    (void)y;
    (void)wm_mb_point(kin, 0, mb->base_com, &v);
    wm_mb_add_point_force(mb, kin, 0, mb->base_com, p->F, Q);
    wm_mb_add_frame_torque(mb, 2, p->M, Q); /* frame 2: the right shank */
    *power += p->F.x * v.x + p->F.z * v.z + p->M * kin[2].w;
    if (p->nan) Q[0] = (wm_real)NAN;
    return p->answer;
}

typedef struct loaded_sim {
    wm_biped_sim sim;
    push_load load;
} loaded_sim;

static wm_status loaded_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    loaded_sim *l = (loaded_sim *)ctx;
    return wm_biped_eval_loaded(&l->sim, push_fn, &l->load, t, y, dy, NULL);
}

static void test_external_loads(void)
{
    static wm_real rk[WM_RK4_WORK_LEN(WM_BIPED_STATES)];
    wm_biped_t m = wm_biped_default();
    loaded_sim l;
    wm_biped_out o0, o1, o;
    wm_real y[WM_BIPED_STATES], dy[WM_BIPED_STATES];
    wm_rk4 r;
    double work_in = 0.0, p0;
    int g, i, ok;
    const double T = 0.4, h = 1e-4;
    SECTION("biped external loads");
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    for (g = 0; g < WM_BIPED_HAT; ++g) {
        tracking.pd[g].kp = WM_R(200.0);
        tracking.pd[g].kd = WM_R(2.0);
    }
    l.sim = make_sim(&m, &tracking);
    l.load.F = wm_vec2_make(WM_R(60.0), WM_R(100.0));
    l.load.M = WM_R(5.0);
    l.load.answer = WM_OK;
    l.load.nan = 0;
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] += WM_R(2.0); /* in flight throughout */
    y[WM_BIPED_DOF + 0] = WM_R(1.0);
    CHECK_EQ_INT(wm_biped_eval_loaded(&l.sim, push_fn, &l.load, WM_R(0.0), y, NULL, &o0), WM_OK);
    /* no load: wm_biped_eval's answer, p_external 0 */
    CHECK_EQ_INT(wm_biped_eval_loaded(&l.sim, NULL, NULL, WM_R(0.0), y, NULL, &o), WM_OK);
    CHECK(o.p_external == WM_R(0.0));
    r = wm_rk4_make(WM_BIPED_STATES, loaded_rhs, &l, rk);
    p0 = (double)(o0.p_generators + o0.p_external);
    for (i = 1, ok = 1; i <= (int)(T / h + 0.5) && ok; ++i) {
        ok = wm_rk4_step(&r, (wm_real)(h * (i - 1)), (wm_real)h, y, y) == WM_OK &&
             wm_biped_eval_loaded(&l.sim, push_fn, &l.load, (wm_real)(h * i), y, NULL, &o1) == WM_OK &&
             o1.contacts[0] == 0 && o1.contacts[1] == 0;
        work_in += 0.5 * (p0 + (double)(o1.p_generators + o1.p_external)) * h;
        p0 = (double)(o1.p_generators + o1.p_external);
    }
    CHECK(ok); /* every step taken, in flight throughout */
    /* the momentum theorem: m dv/dt = F + m g (the couple and the internal forces add none) */
    CHECK_NEAR(o1.com_velocity.x, (double)o0.com_velocity.x + 60.0 / (double)o0.mass * T, TOL(1e-7, 1e-4));
    CHECK_NEAR(o1.com_velocity.z, (double)o0.com_velocity.z + (100.0 / (double)o0.mass - 9.81) * T,
               TOL(1e-7, 1e-4));
    /* the books: the energy's change is the generators' and the loads' work */
    CHECK_NEAR((double)(o1.energy - o0.energy), work_in, TOL(2e-3, 5e-2));
    CHECK(fabs(work_in) > 5.0);
    /* a failing load's status comes back; a non-finite load is WM_ERANGE */
    l.load.answer = WM_EDOMAIN;
    CHECK_EQ_INT(wm_biped_eval_loaded(&l.sim, push_fn, &l.load, WM_R(0.0), y, dy, NULL), WM_EDOMAIN);
    l.load.answer = WM_OK;
    l.load.nan = 1;
    CHECK_EQ_INT(wm_biped_eval_loaded(&l.sim, push_fn, &l.load, WM_R(0.0), y, dy, NULL), WM_ERANGE);
    CHECK_EQ_INT(wm_biped_eval_loaded(NULL, push_fn, &l.load, WM_R(0.0), y, dy, NULL), WM_EINVAL);
}

static void test_books_with_ground_and_knee(void)
{
    wm_biped_t m = wm_biped_default();
    wm_biped_sim s;
    wm_biped_out o0, o1;
    wm_knee_t knee = wm_knee_default(WM_KNEE_SPRING);
    wm_real y[WM_BIPED_STATES];
    double work_in = 0.0;
    int g;
    SECTION("biped books with ground and knee");
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        tracking.pd[g].kp = WM_R(3000.0);
        tracking.pd[g].kd = WM_R(100.0);
    }
    tracking.pd[WM_BIPED_KNEE_R].kp = tracking.pd[WM_BIPED_KNEE_R].kd = WM_R(0.0); /* the knee's */
    s = make_sim(&m, &tracking);
    s.knee = &knee;
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] += WM_R(0.01); /* a 1 cm drop: impact, sticking, a knee that gives */
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o0), WM_OK);
    CHECK(run(&s, y, 0.0, 0.6, 5e-5, &work_in));
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.6), y, NULL, &o1), WM_OK);
    CHECK(o1.contacts[0] > 0 && o1.contacts[1] > 0);
    /* the passive knee stands on its extension stop (Haider's 0 deg), which holds it */
    CHECK((double)o1.joint[WM_BIPED_KNEE_R] < 0.0 && (double)o1.tau_knee > 0.0);
    /* the ground's and generators' work is the change of energy, to the quadrature's error */
    CHECK_NEAR((double)(o1.energy - o0.energy), work_in, TOL(2e-3, 0.5));
}

static void test_pose(void)
{
    const wm_biped_t m = wm_biped_default();
    wm_biped_sim s = make_sim(&m, NULL);
    const wm_real coord[WM_BIPED_GENERATORS] = {WM_R(0.3), WM_R(0.6), WM_R(-0.2), WM_R(-0.1),
                                                WM_R(0.1), WM_R(0.05), WM_R(0.02)};
    const wm_real rate[WM_BIPED_GENERATORS] = {WM_R(2.0), WM_R(-3.0), WM_R(1.0), WM_R(-1.5),
                                               WM_R(0.5), WM_R(0.8), WM_R(0.1)};
    wm_real y[WM_BIPED_STATES], ys[WM_BIPED_STATES], zero[WM_BIPED_GENERATORS];
    wm_biped_out o;
    int g, k, leg;
    double low = 1e9;
    SECTION("biped pose");
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) zero[g] = WM_R(0.0);
    /* all zero: the standing pose */
    CHECK_EQ_INT(wm_biped_pose(&m, zero, zero, 1, WM_R(0.4), WM_R(0.0), y), WM_OK);
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.4), ys), WM_OK);
    for (k = 0; k < WM_BIPED_STATES; ++k) CHECK_NEAR(y[k], ys[k], TOL(1e-15, 1e-6));
    /* a swing pose: the coordinates come back from the state, the stance (left) ankle is
       still, and the lowest sole point sits at the lift */
    CHECK_EQ_INT(wm_biped_pose(&m, coord, rate, 1, WM_R(0.0), WM_R(0.001), y), WM_OK);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        CHECK_NEAR(o.joint[g], coord[g], TOL(1e-15, 1e-6));
        CHECK_NEAR(o.joint_rate[g], rate[g], TOL(1e-14, 1e-5));
    }
    CHECK_NEAR(scratch.kin[6].v.x, 0.0, TOL(1e-13, 1e-5)); /* the left foot's frame: the ankle */
    CHECK_NEAR(scratch.kin[6].v.z, 0.0, TOL(1e-13, 1e-5));
    for (leg = 0; leg < 2; ++leg)
        for (k = 0; k < m.n_contacts; ++k) {
            const wm_vec2 p = wm_mb_point(scratch.kin, 3 * leg + 3, m.contact[k], NULL);
            if ((double)p.z < low) low = (double)p.z;
        }
    CHECK_NEAR(low, 0.001, TOL(1e-13, 1e-6));
    CHECK_EQ_INT(wm_biped_pose(&m, coord, rate, 2, WM_R(0.0), WM_R(0.0), y), WM_EDOMAIN);
    CHECK_EQ_INT(wm_biped_pose(NULL, coord, rate, 0, WM_R(0.0), WM_R(0.0), y), WM_EINVAL);
}

static void test_cost_and_statuses(void)
{
    const wm_real ref[3] = {WM_R(0.1), WM_R(0.5), WM_R(-0.2)}, cur[3] = {WM_R(0.0), WM_R(0.5), WM_R(0.0)};
    const wm_real range[3] = {WM_R(1.0), WM_R(2.0), WM_R(0.5)}, bad[3] = {WM_R(1.0), WM_R(0.0), WM_R(1.0)};
    wm_biped_t m = wm_biped_default();
    wm_biped_sim s = make_sim(&m, NULL);
    wm_real y[WM_BIPED_STATES];
    SECTION("biped cost and statuses");
    /* (0.1 / 1)^2 + 0 + (-0.2 / 0.5)^2 = 0.01 + 0.16 */
    CHECK_NEAR(wm_gait_tracking_cost(ref, cur, range, 3), 0.17, TOL(1e-15, 1e-6));
    CHECK_NEAR(wm_gait_tracking_cost(ref, cur, bad, 3), -1.0, 0.0);
    CHECK_NEAR(wm_gait_tracking_cost(NULL, cur, range, 3), -1.0, 0.0);
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    CHECK_EQ_INT(wm_biped_eval(NULL, WM_R(0.0), y, NULL, NULL), WM_EINVAL);
    s.work = NULL;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, NULL), WM_EINVAL);
    s.work = &scratch;
    y[5] = WM_R(NAN);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, NULL), WM_ENONFINITE);
    m.mu = WM_R(-0.1);
    CHECK_EQ_INT(wm_biped_check(&m), WM_EDOMAIN);
    m.mu = WM_R(NAN);
    CHECK_EQ_INT(wm_biped_check(&m), WM_ENONFINITE);
    m = wm_biped_default();
    m.n_contacts = 0;
    CHECK_EQ_INT(wm_biped_check(&m), WM_EDOMAIN);
    m = wm_biped_default();
    m.foot[1].mass = WM_R(0.0);
    CHECK_EQ_INT(wm_biped_check(&m), WM_EDOMAIN);
    m = wm_biped_default();
    m.hat.com.z = WM_R(INFINITY);
    CHECK_EQ_INT(wm_biped_check(&m), WM_ENONFINITE);
    CHECK_EQ_INT(wm_biped_tracking_default(NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    tracking.pd[3].kd = WM_R(-1.0);
    CHECK_EQ_INT(wm_biped_tracking_check(&tracking), WM_EDOMAIN);
}

/* The flat cost an optimiser calls (wm_biped_problem_cost): standing under PD generators held
   at 0 for 0.2 s. Identities: a run that tracks its own recording costs exactly 0, and the
   recording with other gains costs more; every refused problem answers -1, a controller its
   check refuses 1001, a run that falls 1000 + the share it did not run. */
static wm_biped_run_work problem_work;
static wm_real problem_record[20 * WM_BIPED_GENERATORS];
/* A problem of standing 0.2 s on PD gains 300 / 30, every coordinate on zero references,
   the left hip's kp and kd the parameters. */
static void problem_init(wm_biped_problem *p, const wm_biped_t *m)
{
    int g;
    memset(p, 0, sizeof *p);
    p->model = m;
    CHECK_EQ_INT(wm_biped_tracking_default(&p->tracking), WM_OK);
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        p->tracking.pd[g].kp = WM_R(300.0);
        p->tracking.pd[g].kd = WM_R(30.0);
        p->range[g] = WM_R(1.0);
    }
    CHECK_EQ_INT(wm_biped_stand(m, WM_R(0.0), p->y0), WM_OK);
    p->duration = WM_R(0.2);
    p->h = WM_R(1e-4);
    p->n_samples = 20;
    p->free_gains = 1u << 3;
}

/* wm_biped_problem_run's rates: the same run and cost as wm_biped_problem_cost, and each
   recorded rate the central difference of the recorded coordinates (the left hip swung by a
   2 Hz, 0.3 rad reference in flight, 0.5 m above the ground, so that nothing jerks: the
   difference's error, omega^2 dt^2 / 6 of the rate at 10 ms, is under 0.3 %). */
static void test_problem_rates(void)
{
    static wm_biped_problem p;
    static wm_real rates[100 * WM_BIPED_GENERATORS], coords[100 * WM_BIPED_GENERATORS],
        coords_cost[100 * WM_BIPED_GENERATORS];
    const wm_biped_t m = wm_biped_default();
    wm_real params[2] = {WM_R(400.0), WM_R(40.0)};
    double c0, c1, worst = 0.0, peak = 0.0;
    int i, g;
    SECTION("biped problem: the recorded rates are the coordinates' derivatives");
    problem_init(&p, &m);
    p.tracking.ref[WM_BIPED_HIP_L].w = WM_R(2.0) * WM_PI * WM_R(2.0);
    p.tracking.ref[WM_BIPED_HIP_L].n = 1;
    p.tracking.ref[WM_BIPED_HIP_L].b[0] = WM_R(0.3);
    p.y0[1] += WM_R(0.5);
    p.n_samples = 100; /* every 2 ms */
    c0 = (double)wm_biped_problem_cost(&p, params, 2, &problem_work, coords_cost);
    c1 = (double)wm_biped_problem_run(&p, params, 2, &problem_work, coords, rates);
    CHECK_NEAR(c1, c0, 0.0);
    CHECK(memcmp(coords, coords_cost, sizeof coords) == 0);
    for (i = 5; i + 1 < 100; ++i) /* after the servos' start (10 ms), which jerks */
        for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
            const double fd = (double)(coords[(i + 1) * WM_BIPED_GENERATORS + g] -
                                       coords[(i - 1) * WM_BIPED_GENERATORS + g]) / 0.004;
            const double r = (double)rates[i * WM_BIPED_GENERATORS + g];
            if (fabs(fd - r) > worst) worst = fabs(fd - r);
            if (g == WM_BIPED_HIP_L && fabs(r) > peak) peak = fabs(r);
        }
    CHECK(peak > 2.0); /* the servo lags the reference's 0.3 x 4 pi = 3.8 rad/s */
    CHECK(worst < 0.002 * peak);
    CHECK_NEAR(wm_biped_problem_run(&p, params, 2, &problem_work, NULL, NULL), c0, 0.0);
}

/* The problem on ROS2 (wm_biped_problem.ros2): the Toronto biped on its damped ground (RK4
   needs 25-30 us on it), standing while its left hip swings a 1 Hz, 0.4 rad reference, 0.5 s;
   ROS2 at 1 ms (its Jacobian kept 4 steps) against RK4 at 25 us: the coordinates' RMS over the
   samples under 0.05 deg (measured 0.0009 deg in double), the costs within 1 %; and its
   refusals. */
static void test_problem_ros2(void)
{
    static wm_biped_problem p;
    static wm_real rk4[50 * WM_BIPED_GENERATORS], ros2[50 * WM_BIPED_GENERATORS];
    const wm_biped_t m = wm_biped_toronto();
    wm_real params[2] = {WM_R(400.0), WM_R(40.0)};
    double ca, cb, sq = 0.0, rms_deg;
    int i;
    SECTION("biped problem on ROS2 at 1 ms beside RK4 at 25 us");
    problem_init(&p, &m);
    p.tracking.ref[WM_BIPED_HIP_L].w = WM_R(2.0) * WM_PI;
    p.tracking.ref[WM_BIPED_HIP_L].n = 1;
    p.tracking.ref[WM_BIPED_HIP_L].b[0] = WM_R(0.4);
    p.duration = WM_R(0.5);
    p.n_samples = 50;
    p.h = WM_R(2.5e-5);
    ca = (double)wm_biped_problem_cost(&p, params, 2, &problem_work, rk4);
    p.ros2 = 1;
    p.h = WM_R(1e-3);
    p.jac_reuse = 4;
    cb = (double)wm_biped_problem_cost(&p, params, 2, &problem_work, ros2);
    for (i = 0; i < 50 * WM_BIPED_GENERATORS; ++i) {
        const double d = (double)(rk4[i] - ros2[i]);
        sq += d * d;
    }
    rms_deg = sqrt(sq / (50.0 * WM_BIPED_GENERATORS)) * 180.0 / 3.14159265358979;
    printf("     coordinates RMS %.4f deg; cost %.6f / %.6f\n", rms_deg, cb, ca);
    CHECK(ca > 0.0 && ca < 1.0);
    CHECK(rms_deg < 0.05);
    CHECK(fabs(cb / ca - 1.0) < 0.01);
    p.ros2 = 2;
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), -1.0, 0.0);
    p.ros2 = 1;
    p.jac_reuse = 1001;
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), -1.0, 0.0);
    p.jac_reuse = -1;
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), -1.0, 0.0);
}

/* The biped standing, its hips where and as fast as the path has them at t = 0. */
static void stand_on_path(const wm_biped_t *m, const wm_biped_hip_path *hp, wm_real *y)
{
    wm_vec2 v;
    const wm_vec2 x = wm_biped_hip_path_eval(hp, WM_R(0.0), &v, NULL);
    CHECK_EQ_INT(wm_biped_stand(m, WM_R(0.0), y), WM_OK);
    y[0] = x.x;
    y[1] = x.z;
    y[WM_BIPED_DOF] = v.x;
    y[WM_BIPED_DOF + 1] = v.z;
}

/* A hip path (Toronto MHSc sec 7.1): its evaluation by hand; the biped held on it in the air
   follows it (the prescribed coordinates integrate its accelerations), the drive carries the
   body's weight when the path stands still, and the books close with the drive's power. */
static void test_hip_path(void)
{
    wm_biped_t m = wm_biped_default();
    wm_biped_hip_path hp;
    int ok = 1;
    wm_biped_sim s;
    wm_biped_out o;
    wm_real y[WM_BIPED_STATES];
    wm_vec2 x, v, a;
    double e0, work = 0.0;
    int g;
    SECTION("biped: the hips driven on a path");
    hp = wm_biped_hip_path_default();
    CHECK_EQ_INT(wm_biped_hip_path_check(&hp), WM_OK);
    x = wm_biped_hip_path_eval(&hp, WM_R(0.3), &v, &a); /* held still 0.9 m up */
    CHECK(x.x == 0 && x.z == WM_R(0.9) && v.x == 0 && v.z == 0 && a.x == 0 && a.z == 0);
    hp.x0 = WM_R(0.5);
    hp.vx = WM_R(1.2);
    hp.x.n = hp.z.n = 1;
    hp.x.b[0] = WM_R(0.02);
    hp.z.a0 = WM_R(1.5);
    hp.z.a[0] = WM_R(0.03);
    CHECK_EQ_INT(wm_biped_hip_path_check(&hp), WM_OK);
    /* at t = 0.1 s: x = 0.5 + 0.12 + 0.02 sin(0.2 pi), x' = 1.2 + 0.04 pi cos(0.2 pi),
       z = 1.5 + 0.03 cos(0.2 pi), z'' = -0.03 (2 pi)^2 cos(0.2 pi) */
    x = wm_biped_hip_path_eval(&hp, WM_R(0.1), &v, &a);
    CHECK_NEAR(x.x, 0.62 + 0.02 * sin(0.2 * 3.14159265358979324), TOL(1e-12, 1e-6));
    CHECK_NEAR(v.x, 1.2 + 0.04 * 3.14159265358979324 * cos(0.2 * 3.14159265358979324), TOL(1e-12, 1e-5));
    CHECK_NEAR(x.z, 1.5 + 0.03 * cos(0.2 * 3.14159265358979324), TOL(1e-12, 1e-6));
    CHECK_NEAR(a.z, -0.03 * 4.0 * 3.14159265358979324 * 3.14159265358979324 * cos(0.2 * 3.14159265358979324), TOL(1e-10, 1e-4));
    CHECK_EQ_INT(wm_biped_hip_path_check(NULL), WM_EINVAL);
    hp.vx = WM_R(NAN);
    CHECK_EQ_INT(wm_biped_hip_path_check(&hp), WM_ENONFINITE);
    hp.vx = WM_R(1.2);
    hp.z.n = -1;
    CHECK(wm_biped_hip_path_check(&hp) != WM_OK);
    hp.z.n = 1;
    /* held still 1.5 m up, every joint held straight, the feet's centres of mass under the
       ankles (nothing turns): the drive carries 80 kg g */
    m.foot[0].com.x = m.foot[1].com.x = WM_R(0.0);
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        tracking.pd[g].kp = WM_R(3000.0);
        tracking.pd[g].kd = WM_R(100.0);
    }
    s = make_sim(&m, &tracking);
    {
        wm_biped_hip_path still = hp;
        still.vx = WM_R(0.0);
        still.x.n = still.z.n = 0;
        s.hip_path = &still;
        CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.5), y), WM_OK);
        y[1] = WM_R(1.5);
        CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
        CHECK_REL(o.hip_drive.z, 80.0 * 9.81, TOL(1e-9, 1e-5));
        CHECK_NEAR(o.hip_drive.x, 0.0, TOL(1e-9, 1e-3));
        CHECK_NEAR(o.contacts[0] + o.contacts[1], 0, 0);
    }
    m = wm_biped_default();
    /* on the moving path for 1 s, starting on it, a leg swinging: the hips on the path, and the
       books: the change of energy is the generators' and the drive's work */
    s.hip_path = &hp;
    tracking.ref[WM_BIPED_HIP_R].n = 1;
    tracking.ref[WM_BIPED_HIP_R].b[0] = WM_R(0.4);
    stand_on_path(&m, &hp, y);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
    e0 = (double)o.energy;
    {
        static wm_real rk[WM_RK4_WORK_LEN(WM_BIPED_STATES)];
        const wm_rk4 r = wm_rk4_make(WM_BIPED_STATES, wm_biped_rhs, &s, rk);
        double t = 0.0, p0 = (double)(o.p_generators + o.p_external);
        int i;
        for (i = 1; i <= 2000; ++i) { /* 0.5 ms periods, the trapezoid rule on the power */
            ok &= wm_rk4_integrate(&r, (wm_real)t, (wm_real)(t + 5e-4), WM_R(1e-4), y, NULL, NULL,
                                   WM_R(1e-9), NULL) == WM_OK;
            t += 5e-4;
            ok &= wm_biped_eval(&s, (wm_real)t, y, NULL, &o) == WM_OK;
            work += 0.5 * (p0 + (double)(o.p_generators + o.p_external)) * 5e-4;
            p0 = (double)(o.p_generators + o.p_external);
        }
        CHECK(ok);
        x = wm_biped_hip_path_eval(&hp, (wm_real)t, NULL, NULL);
        CHECK_NEAR(y[0], x.x, TOL(1e-9, 1e-4));
        CHECK_NEAR(y[1], x.z, TOL(1e-9, 1e-4));
        CHECK(fabs((double)o.hip_drive.z - 80.0 * 9.81) > 10.0); /* the path's acceleration */
        /* the trapezoid rule's error on 0.5 ms periods */
        CHECK_NEAR((double)o.energy - e0, work, TOL(2e-3 * fabs(work) + 1e-3, 0.05 * fabs(work) + 0.5));
    }
    /* again with a knee of the interface on the right knee (its generator off): the unit
       response holds the hips on the path too, and the books close with the knee's power */
    {
        static wm_real rk[WM_RK4_WORK_LEN(WM_BIPED_STATES)];
        const wm_knee_t knee = wm_knee_default(WM_KNEE_SPRING);
        const wm_rk4 r = wm_rk4_make(WM_BIPED_STATES, wm_biped_rhs, &s, rk);
        double t = 0.0, p0;
        int i;
        tracking.pd[WM_BIPED_KNEE_R].kp = tracking.pd[WM_BIPED_KNEE_R].kd = WM_R(0.0);
        s.knee = &knee;
        stand_on_path(&m, &hp, y);
        y[3] = WM_R(0.3); /* the right thigh forward: the knee flexes under the shank's weight */
        CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
        e0 = (double)o.energy;
        work = 0.0;
        p0 = (double)(o.p_generators + o.p_external);
        for (i = 1; i <= 1000; ++i) {
            ok &= wm_rk4_integrate(&r, (wm_real)t, (wm_real)(t + 5e-4), WM_R(1e-4), y, NULL, NULL, WM_R(1e-9),
                                   NULL) == WM_OK;
            t += 5e-4;
            wm_biped_update(&s, (wm_real)t, y);
            ok &= wm_biped_eval(&s, (wm_real)t, y, NULL, &o) == WM_OK;
            work += 0.5 * (p0 + (double)(o.p_generators + o.p_external)) * 5e-4;
            p0 = (double)(o.p_generators + o.p_external);
        }
        CHECK(ok);
        CHECK(fabs((double)o.tau_knee) > 0.1); /* the knee did act */
        x = wm_biped_hip_path_eval(&hp, (wm_real)t, NULL, NULL);
        CHECK_NEAR(y[0], x.x, TOL(1e-9, 1e-4));
        CHECK_NEAR(y[1], x.z, TOL(1e-9, 1e-4));
        CHECK_NEAR((double)o.energy - e0, work, TOL(2e-3 * fabs(work) + 1e-3, 0.05 * fabs(work) + 0.5));
        s.knee = NULL;
    }
    /* a tuning problem on a path: the run starts on it and ends on it; a bad path is refused */
    {
        static wm_biped_problem p;
        static wm_biped_run_work w;
        wm_biped_hip_path still = wm_biped_hip_path_default();
        wm_real params[2] = {WM_R(300.0), WM_R(30.0)};
        problem_init(&p, &m);
        still.z.a0 = p.y0[1] + WM_R(0.01); /* held 1 cm above standing: the feet hang */
        p.hip_path = &still;
        CHECK((double)wm_biped_problem_cost(&p, params, 2, &w, NULL) >= 0.0);
        CHECK_NEAR(w.y[1], still.z.a0, TOL(1e-9, 1e-5));
        CHECK_NEAR(w.y[0], 0.0, TOL(1e-9, 1e-5));
        still.vx = WM_R(INFINITY);
        CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &w, NULL), -1.0, 0.0);
        still.vx = WM_R(0.0);
        still.x.n = WM_FOURIER_MAX_TERMS + 1; /* the x series fails its check */
        CHECK(wm_biped_hip_path_check(&still) != WM_OK);
        still.x.n = 0;
        still.x0 = WM_R(NAN);
        CHECK_EQ_INT(wm_biped_hip_path_check(&still), WM_ENONFINITE);
    }
}

static void test_problem(void)
{
    static wm_biped_problem p;
    const wm_biped_t m = wm_biped_default();
    const wm_knee_t bad_knee = wm_knee_default((wm_knee_kind)99);
    wm_real params[2] = {WM_R(400.0), WM_R(40.0)}, other[2] = {WM_R(100.0), WM_R(5.0)};
    double c;
    int g;
    SECTION("biped problem: the cost of a run against its own recording, and its refusals");
    problem_init(&p, &m);
    CHECK_EQ_INT(wm_biped_problem_size(&p), 2);
    CHECK_EQ_INT(wm_biped_problem_size(NULL), -1);
    c = (double)wm_biped_problem_cost(&p, params, 2, &problem_work, problem_record);
    CHECK(c >= 0.0 && c < 0.01); /* standing near the zero references */
    p.target = problem_record;
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), 0.0, 0.0);
    CHECK((double)wm_biped_problem_cost(&p, other, 2, &problem_work, NULL) > 0.0);
    p.target = NULL;
    CHECK_NEAR(wm_biped_problem_cost(NULL, params, 2, &problem_work, NULL), -1.0, 0.0);
    CHECK_NEAR(wm_biped_problem_cost(&p, NULL, 2, &problem_work, NULL), -1.0, 0.0);
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, NULL, NULL), -1.0, 0.0);
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 4, &problem_work, NULL), -1.0, 0.0);
    p.duration = WM_R(NAN);
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), -1.0, 0.0);
    p.duration = WM_R(0.2);
    p.h = WM_R(2e-3); /* over the 1 ms discrete period */
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), -1.0, 0.0);
    p.h = WM_R(1e-4);
    p.n_samples = 0;
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), -1.0, 0.0);
    p.n_samples = 20;
    p.knee = &bad_knee;
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), -1.0, 0.0);
    p.knee = NULL;
    params[0] = WM_R(-1.0); /* a negative gain: not a controller */
    CHECK_NEAR(wm_biped_problem_cost(&p, params, 2, &problem_work, NULL), 1001.0, 0.0);
    params[0] = WM_R(400.0);
    /* no generators at all: the biped folds and falls; the cost says how far it got */
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) p.tracking.pd[g].kp = p.tracking.pd[g].kd = WM_R(0.0);
    p.duration = WM_R(3.0);
    params[0] = params[1] = WM_R(0.0);
    c = (double)wm_biped_problem_cost(&p, params, 2, &problem_work, NULL);
    CHECK(c > 1000.0 && c < 1001.0);
}

#ifdef WM_FLOAT
#define BIG_RATE WM_R(1e15)    /* its square (1e30) is finite, a step's acceleration is not */
#define OVERFLOW_X WM_R(3e38)
#define HIGH WM_R(1e36)        /* 80 kg g HIGH overflows */
#else
#define BIG_RATE WM_R(1e120)
#define OVERFLOW_X WM_R(1.7e308)
#define HIGH WM_R(1e306)
#endif

/* The error paths of the evaluation and of the tuning problem, reached from outside: a model
   the evaluation does not check, rates and heights whose outputs overflow (WM_ERANGE, never a
   NaN), each refusal of the problem and a first step that cannot be taken. */
static wm_biped_problem problem;
static void test_error_paths(void)
{
    wm_biped_t m = wm_biped_default();
    const wm_knee_t knee = wm_knee_default(WM_KNEE_SPRING);
    wm_biped_sim s = make_sim(&m, NULL);
    wm_biped_out o;
    wm_real y[WM_BIPED_STATES], dy[WM_BIPED_STATES], params[2] = {WM_R(300.0), WM_R(30.0)};
    double c;
    SECTION("biped: the statuses of its evaluation and of its tuning problem");
    s.knee = &knee;
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] -= WM_R(0.002); /* 2 mm into the ground */
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_OK);
    CHECK(o.tau_rest == o.tau_rest && o.contacts[0] > 0);
    /* a foot without mass or inertia (the evaluation checks the structure, not the numbers):
       the mass matrix is singular */
    m.foot[0].mass = m.foot[0].inertia = WM_R(0.0);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_ESINGULAR);
    m = wm_biped_default();
    /* rates that overflow the accelerations, the energy and the powers */
    y[WM_BIPED_DOF + 4] = BIG_RATE * BIG_RATE;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_ERANGE);
    y[WM_BIPED_DOF + 4] = WM_R(0.0);
    /* far from the origin the centres of pressure and of mass overflow where the dynamics do
       not: WM_ERANGE with outputs asked for, the right-hand side alone still computes */
    CHECK_EQ_INT(wm_biped_stand(&m, OVERFLOW_X / WM_R(4.0), y), WM_OK);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_ERANGE);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, NULL), WM_OK);
    /* high above the ground the potential energy m g z overflows where nothing else does */
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] = HIGH;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, NULL), WM_OK);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_ERANGE);
    /* a rough terrain with a NaN height */
    {
        const wm_real heights[2] = {WM_R(0.01), WM_R(NAN)};
        m.terrain = heights;
        m.terrain_n = 2;
        m.terrain_tile = WM_R(0.1);
        CHECK_EQ_INT(wm_biped_check(&m), WM_ENONFINITE);
        m = wm_biped_default();
    }

    /* the tuning problem: each refusal -1, a run that cannot be integrated 1001 */
    problem_init(&problem, &m);
    problem.range[2] = WM_R(0.0); /* the right ankle left out */
    problem.duration = WM_R(0.05);
    problem.n_samples = 5;
    c = (double)wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL);
    CHECK(c >= 0.0 && c < 0.01);
    problem.knee = &knee; /* a knee of the interface on the right leg: a cost as well */
    c = (double)wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL);
    CHECK(c >= 0.0 && c < 1000.0);
    problem.knee = NULL;
    m.hat.mass = WM_R(NAN);
    CHECK_NEAR(wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL), -1.0, 0.0);
    m = wm_biped_default();
    problem.tracking.pd[0].kp = WM_R(NAN);
    CHECK_NEAR(wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL), -1.0, 0.0);
    problem.tracking.pd[0].kp = WM_R(300.0);
    problem.h = WM_R(NAN);
    CHECK_NEAR(wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL), -1.0, 0.0);
    problem.h = WM_R(0.0);
    CHECK_NEAR(wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL), -1.0, 0.0);
    problem.h = WM_R(1e-4);
    problem.duration = WM_R(0.0);
    CHECK_NEAR(wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL), -1.0, 0.0);
    /* shorter than half a discrete period: one period, every sample in it */
    problem.duration = WM_R(2e-4);
    c = (double)wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL);
    CHECK(c >= 0.0 && c < 0.01);
    problem.duration = WM_R(0.05);
    /* an initial state whose rates overflow the first step: the run fails at t = 0 */
    problem.y0[WM_BIPED_DOF + 4] = BIG_RATE;
    CHECK_NEAR(wm_biped_problem_cost(&problem, params, 2, &problem_work, NULL), 1001.0, 0.0);
}

/* Geyer & Herr 2010's two-state tangential law (WM_BIPED_FRICTION_GEYER) by hand: the body
   standing 2 mm into the ground, every point loaded; a point sticking 1 mm ahead of its anchor
   pulls back with k dx (1 + sgn(dx) v / 0.03 m/s); a sliding point with mu N against its
   motion; the update's transitions at v_stick and at mu_stick N. */
static void test_geyer_friction(void)
{
    wm_biped_t m = wm_biped_default();
    wm_biped_sim s;
    wm_biped_out o;
    wm_real y[WM_BIPED_STATES];
    const double k = 80.0 * 9.81 / 0.1; /* Geyer's stick spring: BW per 10 cm */
    int leg, c;
    SECTION("biped Geyer's friction law");
    m.friction = WM_BIPED_FRICTION_GEYER;
    m.k_tangent = WM_R(80.0 * 9.81 / 0.1);
    CHECK_EQ_INT(wm_biped_check(&m), WM_OK);
    s = make_sim(&m, NULL);
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] -= WM_R(0.002);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
    CHECK(o.contacts[0] == 5 && o.contacts[1] == 5);
    /* landed: sliding, and still: sgn(0) = 0, no tangential force */
    CHECK_NEAR(o.grf[0].x, 0.0, 0.0);
    /* moving forward at 0.05 m/s (every point): -0.8 N each, -0.8 of the foot's load */
    y[WM_BIPED_DOF] = WM_R(0.05);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
    CHECK_NEAR(o.grf[0].x, -0.8 * (double)o.grf[0].z, TOL(1e-9, 1e-3));
    /* faster than v_stick: the update leaves the points sliding */
    wm_biped_update(&s, WM_R(0.0), y);
    CHECK_EQ_INT(s.contact.anchored[0][0] + s.contact.anchored[1][4], 0);
    /* at 0.005 m/s (under v_stick) they stick where they are */
    y[WM_BIPED_DOF] = WM_R(0.005);
    wm_biped_update(&s, WM_R(0.0), y);
    CHECK_EQ_INT(s.contact.anchored[0][0] + s.contact.anchored[1][4], 2);
    /* 1 mm ahead of the anchors, moving on at 0.003 m/s: k 0.001 (1 + 0.003 / 0.03) each */
    for (leg = 0; leg < 2; ++leg)
        for (c = 0; c < 5; ++c) s.contact.anchor[leg][c] -= WM_R(0.001);
    y[WM_BIPED_DOF] = WM_R(0.003);
    {
        wm_biped_contact_state held = s.contact;
        CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
        CHECK_NEAR(o.grf[0].x, -5.0 * k * 0.001 * 1.1, TOL(1e-6, 2e-3));
        /* 1 mm behind them, moving forward: the relaxation term opposes, 1 - 0.1 */
        for (leg = 0; leg < 2; ++leg)
            for (c = 0; c < 5; ++c) s.contact.anchor[leg][c] = held.anchor[leg][c] + WM_R(0.002);
        CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
        CHECK_NEAR(o.grf[0].x, 5.0 * k * 0.001 * 0.9, TOL(1e-6, 2e-3));
        /* 1 m from the anchor: k > mu_stick N, the update lets it slide */
        s.contact.anchor[0][2] = held.anchor[0][2] - WM_R(1.0);
        wm_biped_update(&s, WM_R(0.0), y);
        CHECK_EQ_INT(s.contact.anchored[0][2], 0);
        CHECK_EQ_INT(s.contact.anchored[0][1], 1);
    }
    /* lifted: free */
    y[1] += WM_R(0.01);
    wm_biped_update(&s, WM_R(0.0), y);
    CHECK_EQ_INT(s.contact.anchored[0][1] + s.contact.anchored[1][1], 0);
    /* the checks of the law's fields */
    m.mu_stick = WM_R(NAN);
    CHECK_EQ_INT(wm_biped_check(&m), WM_ENONFINITE);
    m.mu_stick = WM_R(-0.1);
    CHECK_EQ_INT(wm_biped_check(&m), WM_EDOMAIN);
    m.mu_stick = WM_R(0.9);
    m.v_relax = WM_R(0.0);
    CHECK_EQ_INT(wm_biped_check(&m), WM_EDOMAIN);
    m.v_relax = WM_R(0.03);
    m.v_stick = WM_R(INFINITY);
    CHECK_EQ_INT(wm_biped_check(&m), WM_ENONFINITE);
    m.v_stick = WM_R(0.01);
    m.friction = WM_CAST(wm_biped_friction, 2);
    CHECK_EQ_INT(wm_biped_check(&m), WM_EDOMAIN);
}

/* The thesis's Table 6-1 biped: its printed lengths and masses, Dempster's ratios by hand. */
static void test_toronto(void)
{
    const wm_biped_t m = wm_biped_toronto();
    wm_biped_sim s;
    wm_biped_out o;
    wm_real y[WM_BIPED_STATES];
    SECTION("biped: Toronto MHSc Table 6-1");
    CHECK_EQ_INT(wm_biped_check(&m), WM_OK);
    /* Table 6-1: 59.38 + 2 x 8.75 + 4.07 + 0.7646 + 1.27 + 0.98 = 83.9646 kg */
    CHECK_REL(m.hat.mass + m.thigh[0].mass + m.thigh[1].mass + m.shank[0].mass + m.shank[1].mass +
                  m.foot[0].mass + m.foot[1].mass, 83.9646, TOL(1e-12, 1e-6));
    CHECK_NEAR(m.hat.distal.z, 0.59, TOL(1e-12, 1e-6));
    CHECK_NEAR(m.hat.com.z, 0.626 * 0.59, TOL(1e-12, 1e-6));                 /* 0.369 m */
    CHECK_REL(m.hat.inertia, 59.38 * (0.496 * 0.59) * (0.496 * 0.59), TOL(1e-12, 1e-6)); /* 5.085 */
    CHECK_REL(m.thigh[1].inertia, 8.75 * (0.323 * 0.44) * (0.323 * 0.44), TOL(1e-12, 1e-6));
    CHECK_NEAR(m.shank[0].distal.z, -0.407, TOL(1e-12, 1e-6));              /* the prosthetic */
    CHECK_NEAR(m.shank[1].distal.z, -0.42, TOL(1e-12, 1e-6));
    CHECK_NEAR(m.shank[0].com.z, -0.433 * 0.407, TOL(1e-12, 1e-6));
    CHECK_REL(m.shank[0].inertia, 0.7646 * (0.302 * 0.407) * (0.302 * 0.407), TOL(1e-12, 1e-6));
    /* the foot: ankle to the second metatarsal head (0.15, -0.094), the centre of mass half way,
       radius of gyration 0.475 x 0.17702 m */
    CHECK_NEAR(m.foot[1].com.x, 0.075, TOL(1e-12, 1e-6));
    CHECK_NEAR(m.foot[1].com.z, -0.047, TOL(1e-12, 1e-6));
    CHECK_REL(m.foot[0].inertia, 0.98 * 0.475 * 0.475 * (0.15 * 0.15 + 0.094 * 0.094), TOL(1e-12, 1e-6));
    CHECK_NEAR(m.contact[0].x, -0.05, TOL(1e-12, 1e-6));                    /* heel */
    CHECK_NEAR(m.contact[WM_BIPED_CONTACTS - 1].x, 0.20, TOL(1e-12, 1e-6)); /* toe: 0.25 m on */
    CHECK_NEAR(m.contact[2].z, -0.094, TOL(1e-12, 1e-6));
    /* standing: the longer left leg on the ground (0.44 + 0.42 + 0.094 = 0.954 m), the right
       sole 13 mm above it, no right contact */
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    CHECK_NEAR(y[1], 0.954, TOL(1e-12, 1e-6));
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    s = make_sim(&m, &tracking);
    y[1] -= WM_R(0.001); /* 1 mm into the ground: the left sole touches, the right is 12 mm up */
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
    CHECK_REL(o.mass, 83.9646, TOL(1e-12, 1e-6));
    CHECK(o.contacts[0] == 0 && o.contacts[1] == WM_BIPED_CONTACTS);
}

/* The prosthetic knee's second joint (stance_joint 1, the 3R60's stance flexion sigma): the
   frames of the tree with the chassis; the chassis's own balance by hand (its centre on both
   axes, the joints' forces pass through it and gravity has no arm: I_ch theta_ch'' = tau_knee -
   tau_stance, the knee's flexion torque turning it forward and the stance torque back); the
   stance torque the knee's stance element plus the stops; the books and the momentum theorem
   in flight with the joint and a 3R60; a pose with the knee's axis off the stance joint's
   keeps the stance ankle still; without the joint sigma does not move; the checks. */
static void test_stance_joint(void)
{
    wm_biped_t m = wm_biped_default(), bad;
    wm_biped_sim s;
    wm_biped_out o, o0, o1;
    wm_knee_t knee = wm_knee_default(WM_KNEE_3R60);
    wm_real y[WM_BIPED_STATES], dy[WM_BIPED_STATES], coord[WM_BIPED_GENERATORS], rate[WM_BIPED_GENERATORS];
    wm_force f;
    wm_vec2 v;
    double work_in = 0.0, sig, lhs, rhs;
    int g;
    SECTION("biped stance joint (the 3R60's two joints)");
    /* the frames: 0 the HAT, then the tree's bodies in order */
    CHECK_EQ_INT(wm_biped_frame(&m, 0, WM_BIPED_THIGH), 1);
    CHECK_EQ_INT(wm_biped_frame(&m, 0, WM_BIPED_FOOT), 3);
    CHECK_EQ_INT(wm_biped_frame(&m, 1, WM_BIPED_THIGH), 4);
    CHECK_EQ_INT(wm_biped_frame(&m, 1, WM_BIPED_FOOT), 6);
    CHECK_EQ_INT(wm_biped_frame(&m, 0, WM_BIPED_CHASSIS), -1);
    m.stance_joint = 1;
    CHECK_EQ_INT(wm_biped_check(&m), WM_OK);
    CHECK_EQ_INT(wm_biped_frame(&m, 0, WM_BIPED_THIGH), 1);
    CHECK_EQ_INT(wm_biped_frame(&m, 0, WM_BIPED_CHASSIS), 2);
    CHECK_EQ_INT(wm_biped_frame(&m, 0, WM_BIPED_SHANK), 3);
    CHECK_EQ_INT(wm_biped_frame(&m, 0, WM_BIPED_FOOT), 4);
    CHECK_EQ_INT(wm_biped_frame(&m, 1, WM_BIPED_SHANK), 6);
    CHECK_EQ_INT(wm_biped_frame(&m, 1, WM_BIPED_CHASSIS), -1);
    CHECK_EQ_INT(wm_biped_frame(&m, 2, WM_BIPED_THIGH), -1);
    CHECK_EQ_INT(wm_biped_frame(&m, 0, (wm_biped_part)4), -1);
    CHECK_EQ_INT(wm_biped_frame(NULL, 0, WM_BIPED_THIGH), -1);
    /* Table B-2's middle links */
    CHECK_NEAR(m.chassis.mass, 0.2316, TOL(1e-12, 1e-6));
    CHECK_NEAR(m.chassis.inertia, 1.5803e-4, TOL(1e-12, 1e-8));
    /* the chassis's balance, at a pose with every rate and sigma in the stance element's range */
    CHECK_EQ_INT(wm_biped_tracking_default(&tracking), WM_OK);
    s = make_sim(&m, &tracking);
    s.knee = &knee;
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] += WM_R(1.0); /* in flight */
    y[3] += WM_R(0.3);
    y[4] += WM_R(0.1);
    y[WM_BIPED_STANCE] = WM_R(0.08);
    for (g = 0; g < WM_BIPED_DOF; ++g) y[WM_BIPED_DOF + g] = WM_R(0.1) * (wm_real)(g % 3) - WM_R(0.1);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_OK);
    CHECK_NEAR(o.stance, 0.08, TOL(0.0, 1e-7));
    CHECK_NEAR(o.knee, (double)(y[3] - y[4]) - 0.08, TOL(1e-15, 1e-6));
    CHECK_NEAR(o.knee_rate, (double)(y[WM_BIPED_DOF + 3] - y[WM_BIPED_DOF + 4] - y[WM_BIPED_DOF + WM_BIPED_STANCE]),
               TOL(1e-15, 1e-6));
    f = wm_knee_stance_torque(&knee, o.stance, o.stance_rate); /* inside the stops: the element only */
    CHECK_NEAR(o.tau_stance, f.f, TOL(1e-12, 1e-5));
    CHECK(fabs((double)o.tau_stance) > 0.1);
    lhs = (double)m.chassis.inertia * ((double)dy[WM_BIPED_DOF + 3] - (double)dy[WM_BIPED_DOF + WM_BIPED_STANCE]);
    rhs = (double)o.tau_knee - (double)o.tau_stance;
    CHECK_NEAR(lhs, rhs, TOL(1e-9, 1e-3) * (1.0 + fabs(rhs)));
    /* past the 15 deg stop: the stop's k and c by hand on top of the element */
    sig = 17.0 * 3.14159265358979323846 / 180.0;
    y[WM_BIPED_STANCE] = (wm_real)sig;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_OK);
    f = wm_knee_stance_torque(&knee, o.stance, o.stance_rate);
    CHECK_NEAR(o.tau_stance, (double)f.f - 5000.0 * (sig - 15.0 * 3.14159265358979323846 / 180.0) -
                                 2.0 * (double)o.stance_rate, TOL(1e-9, 1e-3));
    s.knee = NULL; /* no knee: the stops alone, the knee's joint free */
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_OK);
    CHECK_NEAR(o.tau_stance, -5000.0 * (sig - 15.0 * 3.14159265358979323846 / 180.0) - 2.0 * (double)o.stance_rate,
               TOL(1e-9, 1e-3));
    CHECK_NEAR(o.tau_knee, 0.0, 0.0);
    s.knee = &knee;
    /* in flight with springs at every joint: the centre of mass falls at g, the books close
       (the stance element's and the knee's work in p_generators) */
    for (g = 0; g < WM_BIPED_HAT; ++g) {
        tracking.pd[g].kp = WM_R(100.0);
        tracking.pd[g].kd = WM_R(1.0);
        tracking.ref[g].a0 = WM_R(0.2) * (g % 2 ? WM_R(1.0) : WM_R(-1.0));
    }
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[1] += WM_R(2.0);
    y[WM_BIPED_DOF + 0] = WM_R(1.0);
    y[WM_BIPED_DOF + WM_BIPED_STANCE] = WM_R(1.0); /* the chassis set moving */
    m.chassis.distal = wm_vec2_make(WM_R(-0.02), WM_R(-0.01)); /* the knee's axis off the chassis's */
    m.chassis.com = wm_vec2_make(WM_R(-0.01), WM_R(0.0));
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o0), WM_OK);
    CHECK_NEAR(o0.mass, 80.0 + 0.2316, TOL(1e-12, 1e-4));
    /* RK4 at 2 us: the chassis is light (1.6e-4 kg m^2) and its elements' damping high (the
       stance element's 65579 N s/m, its Coulomb term regularised over 1e-5 m/s), modes of
       1e5-3e5 1/s; at 10 us the books miss by 0.011 J in 5.8 */
    quad_dt = 2e-6;
    CHECK(run(&s, y, 0.0, 0.1, 2e-6, &work_in));
    quad_dt = 1e-4;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.1), y, NULL, &o1), WM_OK);
    CHECK(o1.contacts[0] == 0 && o1.contacts[1] == 0);
    /* (float: 50,000 steps of rounding) */
    CHECK_NEAR(o1.com_velocity.x, o0.com_velocity.x, TOL(1e-7, 1e-3));
    CHECK_NEAR(o1.com_velocity.z, (double)o0.com_velocity.z - 9.81 * 0.1, TOL(1e-7, 1e-3));
    CHECK_NEAR((double)(o1.energy - o0.energy), work_in, TOL(2e-3, 0.1));
    CHECK(fabs(work_in) > 0.5);
    CHECK(fabs((double)o1.stance) > 1e-3); /* sigma moved */
    m.chassis.com = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    /* a pose on the right leg with the knee's axis 2 cm behind the stance joint's: that ankle
       is still (the pose's velocity of the hips undoes the leg's) */
    m.chassis.distal = wm_vec2_make(WM_R(-0.02), WM_R(-0.01));
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        coord[g] = WM_R(0.1) * (wm_real)(g + 1);
        rate[g] = WM_R(0.5) - WM_R(0.2) * (wm_real)g;
    }
    CHECK_EQ_INT(wm_biped_pose(&m, coord, rate, 0, WM_R(0.0), WM_R(0.0), y), WM_OK);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, NULL, &o), WM_OK);
    (void)wm_mb_point(scratch.kin, wm_biped_frame(&m, 0, WM_BIPED_FOOT), wm_vec2_make(0, 0), &v);
    CHECK_NEAR(v.x, 0.0, TOL(1e-12, 1e-5));
    CHECK_NEAR(v.z, 0.0, TOL(1e-12, 1e-5));
    CHECK_NEAR(o.joint[WM_BIPED_KNEE_R], coord[WM_BIPED_KNEE_R], TOL(1e-12, 1e-6));
    /* the lowest point on the ground, the offset counted: the right leg 1 cm the longer
       (Timmers Table A-1's 0.46 m thigh and shank, the soles' points at the ankle's height) */
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    CHECK_NEAR(y[1], 0.46 + 0.01 + 0.46, TOL(1e-12, 1e-6));
    /* without the joint, sigma stays where it is */
    m = wm_biped_default();
    s = make_sim(&m, &tracking);
    CHECK_EQ_INT(wm_biped_stand(&m, WM_R(0.0), y), WM_OK);
    y[WM_BIPED_STANCE] = WM_R(0.3);
    y[WM_BIPED_DOF + WM_BIPED_STANCE] = WM_R(1.0);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_OK);
    CHECK(dy[WM_BIPED_STANCE] == WM_R(0.0) && dy[WM_BIPED_DOF + WM_BIPED_STANCE] == WM_R(0.0));
    CHECK(o.tau_stance == WM_R(0.0));
    /* the checks: the joint's flag, the chassis's inertia where it is used, NaN in each field */
    bad = m;
    bad.stance_joint = 2;
    CHECK_EQ_INT(wm_biped_check(&bad), WM_EDOMAIN);
    s.model = &bad;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_EDOMAIN);
    bad = m;
    bad.chassis.inertia = WM_R(0.0);
    CHECK_EQ_INT(wm_biped_check(&bad), WM_OK); /* unused */
    bad.stance_joint = 1;
    CHECK_EQ_INT(wm_biped_check(&bad), WM_EDOMAIN);
    bad.chassis.inertia = WM_R(1e-4);
    bad.chassis.mass = WM_R(-1.0);
    CHECK_EQ_INT(wm_biped_check(&bad), WM_EDOMAIN);
    for (g = 0; g < 8; ++g) {
        wm_real *field[8];
        bad = m;
        field[0] = &bad.chassis.mass;
        field[1] = &bad.chassis.inertia;
        field[2] = &bad.chassis.com.x;
        field[3] = &bad.chassis.com.z;
        field[4] = &bad.chassis.distal.x;
        field[5] = &bad.chassis.distal.z;
        field[6] = &bad.stance_stop.hi;
        field[7] = &bad.stance_stop.c;
        *field[g] = (wm_real)NAN;
        CHECK(wm_biped_check(&bad) != WM_OK);
    }
    /* the scratch is scratch: a model without the stance joint evaluates the same in a work
       that held a two-joint model's tree (its tenth coordinate's entries left non-finite here;
       a work reused across models once carried them into an overflow) as in a clean one */
    {
        wm_biped_t one = wm_biped_default();
        wm_real dy_clean[WM_BIPED_STATES];
        s = make_sim(&one, &tracking);
        s.knee = &knee;
        CHECK_EQ_INT(wm_biped_stand(&one, WM_R(0.0), y), WM_OK);
        y[WM_BIPED_DOF + 4] = WM_R(0.5); /* a shank swinging: a knee rate for the knee's torque */
        memset(&scratch, 0, sizeof scratch);
        CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy_clean, NULL), WM_OK);
        scratch.qdd[WM_BIPED_DOF - 1] = (wm_real)NAN;
        scratch.qdd_unit[WM_BIPED_DOF - 1] = (wm_real)INFINITY;
        CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, NULL), WM_OK);
        CHECK(memcmp(dy, dy_clean, sizeof dy) == 0);
    }
}

int main(void)
{
    test_toronto();
    test_standing();
    test_terrain();
    test_flight();
    test_external_loads();
    test_books_with_ground_and_knee();
    test_pose();
    test_cost_and_statuses();
    test_geyer_friction();
    test_problem();
    test_problem_rates();
    test_problem_ros2();
    test_hip_path();
    test_error_paths();
    test_stance_joint();
    return CHECK_DONE();
}
