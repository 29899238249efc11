/* fuzz_bodies.c - libFuzzer harness of bodies.h: the WalkMECH leg, Haider's test platform,
   the seven-segment biped and the reflex walker with decoded fields and states. See fuzz.h for
   the decoding and what is asserted. */
#include "../../bodies.h"
#include "fuzz.h"

static void wl_input(void *ctx, wm_real t, wm_real *thigh, wm_real *rate, wm_vec2 *fs)
{
    const wm_real *u = (const wm_real *)ctx;
    (void)t;
    *thigh = u[0];
    *rate = u[1];
    *fs = wm_vec2_make(u[2], u[3]);
}

static void fuzz_walkmech_leg(fz_t *f)
{
    wm_walkmech_leg_t m = wm_walkmech_leg_default();
    wm_walkmech_sim sim;
    wm_walkmech_leg_out o;
    wm_knee_t knee;
    const wm_guard_fn *guards;
    wm_real y[WM_WL_N], dy[WM_WL_N], u[4], *fields[] = {&m.m_hip, &m.c2_top.x, &m.c2_top.z,
        &m.rail_z, &m.c2_rest, &m.rail_damping, &m.rail_stop_k, &m.stride_period, &m.ground_z,
        &m.hip_pd.kp, &m.hip_pd.kd, &m.knee_stop.k, &m.ankle_stop.lo, &m.dev.c3_k, &m.dev.cl_k,
        &m.dev.ground_hc.k, &m.leg.seg[1].mass, &m.leg.seg[2].com.x};
    unsigned i, mask = fz_u16(f);
    int n, k;
    wm_status st;
    for (i = 0; i < sizeof fields / sizeof fields[0]; ++i)
        if (mask & (1u << (i % 16))) *fields[i] = fz_real(f);
    m.dev.contact_printed = fz_int(f, 0, 1);
    m.dev.c2_printed = fz_int(f, 0, 1);
    m.dev.cl_by_clock = fz_int(f, 0, 1);
    if (fz_int(f, 0, 1)) { /* a parameter by name or index, any value; the regulator on */
        const int i_p = fz_int(f, -1, WM_WALKMECH_LEG_PARAMS);
        const wm_real v = fz_real(f);
        const int set = wm_walkmech_leg_param_set(&m, i_p, v);
        const wm_real got = wm_walkmech_leg_param_get(&m, i_p);
        FZ_MUST(set == (i_p >= 0 && i_p < WM_WALKMECH_LEG_PARAMS));
        FZ_MUST(set ? (got == v || (got != got && v != v)) : got == WM_R(0.0)); /* read back as set */
        FZ_MUST(wm_walkmech_leg_param_set_named(&m, wm_walkmech_leg_param_name(fz_int(f, -1, WM_WALKMECH_LEG_PARAMS)),
                                                fz_real(f)) <= 1);
        m.sound_kz = fz_range(f, 0, 1e4);
        m.sound_cz = fz_range(f, 0, 2e3);
        m.sound_cx = fz_range(f, 0, 500);
    }
    {   /* the linkage's trigger on any contacts and ankle: a flag, and the armed memory kept a flag */
        wm_walkmech_cl_state cl = {0, WM_R(0.0), WM_R(0.0), 0};
        cl.engaged = fz_int(f, 0, 1);
        cl.armed = fz_int(f, 0, 1);
        k = wm_walkmech_cl_trigger(&cl, fz_int(f, 0, 1), fz_int(f, 0, 1), fz_real(f));
        FZ_MUST((k == 0 || k == 1) && (cl.armed == 0 || cl.armed == 1));
    }
    if (fz_int(f, 0, 7) == 0) m.leg.n = fz_int(f, -1, 5);
    memset(&sim, 0, sizeof sim);
    sim.model = &m;
    sim.input = wl_input;
    sim.input_ctx = u;
    sim.mode = wm_walkmech_leg_mode_init();
    sim.mode.cl.armed = fz_int(f, 0, 1);
    sim.mode.slider.back_inner = fz_int(f, 0, 1);
    sim.mode.slider.front_inner = !sim.mode.slider.back_inner && fz_int(f, 0, 1);
    sim.mode.cl.engaged = fz_int(f, 0, 1);
    for (i = 0; i < 4; ++i) u[i] = fz_real(f);
    for (i = 0; i < WM_WL_N; ++i) y[i] = fz_range(f, -1.0, 1.0);
    for (k = 0; k < 4; ++k) y[WM_WL_VX + k] = fz_real(f);
    y[WM_WL_Z] = fz_range(f, 0.7, 1.0);
    if (fz_int(f, 0, 1)) { /* a knee of the interface beside the device's, stuck or slipping */
        knee = wm_knee_default(WM_CAST(wm_knee_kind, fz_int(f, 0, 2)));
        sim.knee = &knee;
        sim.knee_state.stiction.mode = fz_int(f, 0, 1) ? WM_STICK : WM_SLIP;
    }
    /* the evaluation answers any model with a status; a checked one gives finite results */
    st = wm_walkmech_leg_eval(&sim, fz_real(f), y, dy, &o);
    if (st == WM_OK)
        for (i = 0; i < WM_WL_N; ++i) FZ_MUST(fz_finite(dy[i]));
    if (wm_walkmech_leg_check(&m) != WM_OK) return;
    n = wm_walkmech_leg_guards(&guards);
    for (k = 0; k < n; ++k) FZ_FINITE_IF_PHYSICAL(f, guards[k](fz_range(f, 0, 5), y, &sim));
    FZ_FINITE_IF_PHYSICAL(f, wm_walkmech_leg_update_mode(&sim, fz_range(f, 0, 5), y));
    FZ_FINITE_IF_PHYSICAL(f, wm_walkmech_leg_energy(&sim, y));
    FZ_MUST(wm_walkmech_leg_rhs(fz_range(f, 0, 5), y, dy, &sim) <= WM_OK);
}

/* ---- the actuated platform: a decoded condition, references and state; eval answers with a
   status, a checked model gives finite derivatives ---- */
static void platform_load(void *ctx, wm_real t, wm_real *force, wm_real *lever)
{
    const wm_real *l = (const wm_real *)ctx;
    (void)t;
    *force = l[0];
    *lever = l[1];
}

static void fuzz_platform(fz_t *f)
{
    wm_platform_t m = wm_platform_default();
    wm_knee_t knee = wm_knee_default(WM_CAST(wm_knee_kind, fz_int(f, 0, 2)));
    wm_platform_sim sim;
    wm_platform_out o;
    wm_real y[WM_PLATFORM_STATES], dy[WM_PLATFORM_STATES], load[2], work[WM_RK4_WORK_LEN(WM_PLATFORM_STATES)];
    wm_real t;
    wm_status st;
    int i;
    m.condition = WM_CAST(wm_platform_condition, fz_int(f, 0, 3));
    m.feed_forward = fz_int(f, 0, 1);
    m.thigh_ref.n = 1;
    m.thigh_ref.b[0] = fz_range(f, -0.5, 0.5);
    m.hip_ref.n = 1;
    m.hip_ref.a[0] = fz_range(f, -0.05, 0.05);
    if (fz_int(f, 0, 1)) {
        load[0] = fz_real(f);
        load[1] = fz_real(f);
        m.load = platform_load;
        m.load_ctx = load;
    }
    if (fz_int(f, 0, 1))
        FZ_MUST(wm_platform_design_servos(&m, fz_real(f), fz_real(f), fz_real(f), fz_real(f),
                                          fz_real(f)) <= WM_OK);
    sim.model = &m;
    sim.knee = &knee;
    sim.knee_state = wm_knee_state_init();
    if (wm_platform_check(&m) != WM_OK) {
        FZ_MUST(wm_platform_init(&sim, WM_R(0.0), y) <= WM_OK);
        return;
    }
    if (wm_platform_init(&sim, fz_range(f, 0, 2), y) != WM_OK) return;
    for (i = 0; i < WM_PLATFORM_STATES; ++i)
        if (fz_int(f, 0, 3) == 0) y[i] = fz_real(f);
    st = wm_platform_eval(&sim, fz_range(f, 0, 2), y, dy, &o);
    if (st == WM_OK)
        for (i = 0; i < WM_PLATFORM_STATES; ++i) FZ_MUST(fz_finite(dy[i]));
    FZ_MUST(wm_platform_rhs(fz_range(f, 0, 2), y, dy, &sim) <= WM_OK);
    wm_platform_update(&sim, fz_range(f, 0, 2), y);
    t = WM_R(0.0);
    if (fz_int(f, 0, 3) == 0) {
        st = wm_platform_advance(&sim, &t, WM_R(0.002), fz_range(f, 1e-5, 1e-3), y, work);
        if (st == WM_OK)
            for (i = 0; i < WM_PLATFORM_STATES; ++i) FZ_MUST(fz_finite(y[i]));
    }
}

/* ---- the biped: a decoded model, generators and state; eval answers with a status, a
   checked model gives finite derivatives ---- */
/* A fuzzed external load: a force at a point of a frame and a couple on another. */
typedef struct fz_load {
    int frame, couple_frame;
    wm_vec2 at, F;
    wm_real M;
} fz_load;

static wm_status fz_load_fn(void *ctx, const wm_mb_t *mb, const wm_mb_frame *kin, wm_real t,
                            const wm_real *y, wm_real *Q, wm_real *power)
{
    const fz_load *l = WM_CAST(const fz_load *, ctx);
    wm_vec2 v;
    (void)t;
    (void)y;
    (void)wm_mb_point(kin, l->frame, l->at, &v);
    wm_mb_add_point_force(mb, kin, l->frame, l->at, l->F, Q);
    wm_mb_add_frame_torque(mb, l->couple_frame, l->M, Q);
    *power += l->F.x * v.x + l->F.z * v.z + l->M * kin[l->couple_frame].w;
    return WM_OK;
}

static void fuzz_biped(fz_t *f)
{
    static wm_biped_tracking tr;
    static wm_biped_work w;
    wm_biped_t m = wm_biped_default();
    wm_knee_t knee = wm_knee_default(WM_CAST(wm_knee_kind, fz_int(f, 0, 2)));
    wm_biped_sim s;
    wm_biped_out o;
    wm_real y[WM_BIPED_STATES], dy[WM_BIPED_STATES], tau[WM_BIPED_GENERATORS], ref[3], cur[3], range[3];
    wm_status st;
    int i;
    if (fz_int(f, 0, 1)) {
        m.mu = fz_real(f);
        m.k_tangent = fz_real(f);
        m.c_tangent = fz_real(f);
        m.v_eps = fz_real(f);
        m.n_contacts = fz_int(f, -1, 6);
        m.friction = WM_CAST(wm_biped_friction, fz_int(f, 0, 2));
        m.mu_stick = fz_real(f);
        m.v_stick = fz_real(f);
        m.v_relax = fz_real(f);
        m.foot[fz_int(f, 0, 1)].mass = fz_real(f);
        m.ground.k = fz_real(f);
    }
    if (fz_int(f, 0, 1)) { /* the prosthetic knee's stance joint and its chassis */
        m.stance_joint = fz_int(f, -1, 2);
        m.chassis.mass = fz_real(f);
        m.chassis.inertia = fz_real(f);
        m.chassis.distal = wm_vec2_make(fz_range(f, -0.05, 0.05), fz_range(f, -0.05, 0.05));
        m.stance_stop.k = fz_real(f);
    }
    i = wm_biped_frame(fz_int(f, 0, 1) ? &m : NULL, fz_int(f, -1, 2), WM_CAST(wm_biped_part, fz_int(f, -1, 4)));
    FZ_MUST(i >= -1 && i <= 7);
    if (fz_int(f, 0, 3) == 0) { /* rough ground */
        static wm_real tiles[4];
        for (i = 0; i < 4; ++i) tiles[i] = fz_range(f, -0.02, 0.02);
        m.terrain = tiles;
        m.terrain_n = fz_int(f, 0, 4);
        m.terrain_flat = fz_real(f);
        m.terrain_tile = fz_real(f);
    }
    FZ_MUST(wm_biped_tracking_default(&tr) == WM_OK);
    for (i = 0; i < WM_BIPED_GENERATORS; ++i) {
        tr.pd[i].kp = fz_range(f, 0, 5000);
        tr.pd[i].kd = fz_range(f, 0, 200);
        tr.ref[i].a0 = fz_range(f, -1, 1);
        tau[i] = fz_real(f);
    }
    FZ_MUST(wm_biped_tracking_check(&tr) == WM_OK);
    s.model = &m;
    s.tracking = fz_int(f, 0, 1) ? &tr : NULL;
    s.tau = fz_int(f, 0, 1) ? tau : NULL;
    s.knee = fz_int(f, 0, 1) ? &knee : NULL;
    s.hip_path = NULL;
    s.knee_state = wm_knee_state_init();
    s.contact = wm_biped_contact_init();
    s.work = &w;
    if (wm_biped_check(&m) != WM_OK) {
        FZ_MUST(wm_biped_stand(&m, WM_R(0.0), y) != WM_OK);
        return;
    }
    FZ_MUST(wm_biped_stand(&m, fz_range(f, -1, 1), y) == WM_OK);
    for (i = 0; i < WM_BIPED_STATES; ++i)
        if (fz_int(f, 0, 3) == 0) y[i] += fz_real(f);
    st = wm_biped_eval(&s, fz_range(f, 0, 2), y, dy, &o);
    if (st == WM_OK)
        for (i = 0; i < WM_BIPED_STATES; ++i) FZ_MUST(fz_finite(dy[i]));
    FZ_MUST(wm_biped_rhs(fz_range(f, 0, 2), y, dy, &s) <= WM_OK);
    {
        fz_load l;
        l.frame = fz_int(f, 0, 7);
        l.couple_frame = fz_int(f, 0, 7);
        l.at = wm_vec2_make(fz_real(f), fz_real(f));
        l.F = wm_vec2_make(fz_real(f), fz_real(f));
        l.M = fz_real(f);
        st = wm_biped_eval_loaded(&s, fz_int(f, 0, 1) ? fz_load_fn : NULL, &l, fz_range(f, 0, 2), y, dy, &o);
        if (st == WM_OK) {
            for (i = 0; i < WM_BIPED_STATES; ++i) FZ_MUST(fz_finite(dy[i]));
            FZ_MUST(fz_finite(o.p_external));
        }
    }
    wm_biped_update(&s, fz_range(f, 0, 2), y);
    for (i = 0; i < 3; ++i) {
        ref[i] = fz_real(f);
        cur[i] = fz_real(f);
        range[i] = fz_real(f);
    }
    FZ_FINITE_IF_PHYSICAL(f, wm_gait_tracking_cost(ref, cur, range, fz_int(f, -1, 3)));
}


/* ---- the reflex walker: decoded fields of the model (its check catches what it must), the
   amputee, the CMG and the obstacle; a run of a few control samples answers with a status and
   finite results, the parameter vector and the cost are finite ---- */
static void fuzz_walker(fz_t *f)
{
    static wm_walker_t m;
    static wm_walker_work k;
    static wm_walker_result r;
    wm_real p[WM_WALKER_PARAMS_MAX], y[WM_WALKER_STATES], *fields[] = {&m.pose.speed, &m.pose.trunk,
        &m.pose.stance[0], &m.pose.swing[1], &m.stop_k, &m.stop_lambda, &m.h, &m.control_dt,
        &m.fall_height, &m.fly_height, &m.v_ref, &m.ankle_k[0], &m.ankle_c[1], &m.stand.kp,
        &m.stand.delay, &m.obstacle.x, &m.obstacle.height, &m.cmg.fall_time,
        &m.reflex[1].g_sol, &m.reflex[0].kp, &m.muscle[1][3].f_max, &m.body.hat.mass};
    unsigned i, mask = fz_u16(f);
    wm_status st;
    FZ_MUST(wm_walker_default(&m) == WM_OK);
    if (fz_int(f, 0, 1)) FZ_MUST(wm_walker_amputee(&m) == WM_OK);
    if (fz_int(f, 0, 3) == 0) (void)wm_walker_add_cmg(&m);
    if (fz_int(f, 0, 3) == 0) {
        m.obstacle.x = fz_range(f, 0, 1);
        m.obstacle.width = fz_range(f, 0, 0.2);
        m.obstacle.height = fz_range(f, 0, 0.2);
    }
    if (fz_int(f, 0, 3) == 0) m.stand.kp = fz_range(f, 0, 50);
    if (fz_int(f, 0, 3) == 0) { /* WalkMECH in place of the 3R60, its fields spoiled at times */
        const wm_walkmech_leg_t leg = wm_walkmech_leg_default();
        const wm_status su = wm_walker_use_walkmech(&m, &leg);
        FZ_MUST(su == (m.amputee && !m.cmg.on ? WM_OK : WM_EDOMAIN));
        if (fz_int(f, 0, 3) == 0) m.walkmech.c2_rest = fz_real(f);
        if (fz_int(f, 0, 3) == 0) m.walkmech.rail_damping = fz_real(f);
        if (fz_int(f, 0, 3) == 0) m.walkmech.dev.c3_k = fz_real(f);
        if (fz_int(f, 0, 7) == 0) m.walkmech.on = fz_int(f, -1, 2);
    }
    if (fz_int(f, 0, 3) == 0) { /* the 3R60's one-joint departure, or both joints */
        const wm_status sw = wm_walker_3r60_switch(fz_int(f, 0, 1) ? &m : NULL, fz_int(f, 0, 1));
        FZ_MUST(sw == WM_OK || sw == WM_EINVAL || sw == WM_EDOMAIN);
    }
    if (fz_int(f, 0, 3) == 0) m.knee_kind = WM_CAST(wm_walker_knee_kind, fz_int(f, -1, 5));
    if (fz_int(f, 0, 7) == 0) m.body.stance_joint = fz_int(f, -1, 2);
    if (fz_int(f, 0, 1)) /* a model option by name, any value */
        (void)wm_walker_param_set_named(&m, wm_walker_option_name(fz_int(f, -1, WM_WALKER_OPTIONS)), fz_real(f));
    if (fz_int(f, 0, 1))
        for (i = 0; i < sizeof fields / sizeof fields[0]; ++i)
            if (mask & (1u << (i % 16))) *fields[i] = fz_real(f);
    m.geyer_torque = fz_int(f, 0, 1);
    FZ_MUST(wm_walker_params_get(&m, p) == wm_walker_params_count(&m));
    for (i = 0; i < (unsigned)wm_walker_params_count(&m); ++i) FZ_MUST(fz_finite(p[i]) || f->special);
    (void)wm_walker_param_set_named(&m, wm_walker_param_name(fz_int(f, -1, WM_WALKER_PARAMS_MAX)), fz_real(f));
    st = wm_walker_check(&m);
    if (st != WM_OK) { /* a model the check refuses is refused by every entry point */
        FZ_MUST(wm_walker_init(&m, y) == st);
        FZ_MUST(wm_walker_run(&m, NULL, WM_R(0.001), &k, &r, NULL, NULL) == st);
        FZ_MUST(wm_walker_begin(&m, NULL, &k) == st);
        FZ_MUST(wm_walker_advance(&m, &k, WM_R(0.001), &r, NULL, NULL) == WM_EINVAL); /* not begun */
        FZ_MUST(fz_finite(wm_walker_cost(&m, &r, WM_R(1.0), fz_int(f, 0, 1))));
        FZ_MUST(fz_finite(wm_walker_fall_cost(&m, &r, WM_R(1.0))));
        return;
    }
    FZ_MUST(wm_walker_init(&m, y) == WM_OK);
    for (i = 0; i < WM_WALKER_STATES; ++i) FZ_MUST(fz_finite(y[i]));
    if (fz_int(f, 0, 1)) /* a disturbed start */
        for (i = 0; i < WM_WALKER_STATES; ++i)
            if (fz_int(f, 0, 7) == 0) y[i] += fz_range(f, -0.5, 0.5);
    st = wm_walker_run(&m, y, fz_range(f, 0, 0.002), &k, &r, NULL, NULL);
    FZ_MUST(st <= WM_OK && st == r.status);
    if (st == WM_OK)
        for (i = 0; i < WM_WALKER_STATES; ++i) FZ_MUST(fz_finite(r.y[i]));
    FZ_MUST(fz_finite(wm_walker_cost(&m, &r, fz_range(f, 0, 20), fz_int(f, 0, 1))));
    FZ_MUST(fz_finite(wm_walker_fall_cost(&m, &r, fz_range(f, 0, 20))));
    /* the same run in two advances to any goal: the run's status, and a second advance to a
       goal already reached changes nothing */
    if (wm_walker_begin(&m, y, &k) == WM_OK) {
        wm_walker_result r2;
        const wm_real goal = fz_range(f, -0.01, 0.002); /* a few samples: a long goal is a long run */
        wm_status s1;
        FZ_MUST(wm_walker_advance(&m, &k, WM_R(NAN), &r2, NULL, NULL) == WM_EDOMAIN);
        FZ_MUST(wm_walker_advance(&m, &k, WM_R(1e30), &r2, NULL, NULL) == WM_ERANGE);
        s1 = wm_walker_advance(&m, &k, goal, &r2, NULL, NULL);
        FZ_MUST(s1 <= WM_OK && s1 == r2.status);
        if (s1 == WM_OK && !r2.fell) {
            const wm_real t_end = r2.t_end;
            FZ_MUST(wm_walker_advance(&m, &k, goal, &r2, NULL, NULL) == WM_OK && r2.t_end == t_end);
        }
    }
    {
        wm_vec2 v, a, q = wm_walker_leg_point(&m, r.y, NULL, fz_int(f, -1, 2), fz_int(f, -1, 3),
                                              wm_vec2_make(fz_range(f, -0.1, 0.1), fz_range(f, -0.5, 0)), &v, &a);
        FZ_MUST((fz_finite(q.x) && fz_finite(q.z) && fz_finite(v.x)) || st != WM_OK);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_t f = fz_begin(data, size);
    switch (fz_int(&f, 0, 3)) {
    case 0: fuzz_walkmech_leg(&f); break;
    case 1: fuzz_platform(&f); break;
    case 2: fuzz_biped(&f); break;
    default: fuzz_walker(&f); break;
    }
    return 0;
}
