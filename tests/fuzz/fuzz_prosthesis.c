/* fuzz_prosthesis.c - libFuzzer harness of prosthesis.h: the leg dynamics (prescribed and
   floating hip) on decoded legs, limits, the 3R60 and All-Terrain knees, motion profiles,
   Fourier fits, every gait metric, pendulum, segment distance and terrain. See fuzz.h for the
   decoding and what is asserted. */
#include "../../prosthesis.h"
#include "fuzz.h"

#define FZ_MAXN 48

static void fz_leg(fz_t *f, wm_leg_t *leg)
{
    int i;
    memset(leg, 0, sizeof *leg);
    leg->n = fz_int(f, 0, WM_LEG_MAX_SEGMENTS + 1);
    leg->gravity = fz_real(f);
    for (i = 0; i < WM_LEG_MAX_SEGMENTS; ++i) {
        leg->seg[i].mass = fz_real(f);
        leg->seg[i].inertia = fz_real(f);
        leg->seg[i].com = wm_vec2_make(fz_real(f), fz_real(f));
        leg->seg[i].distal = wm_vec2_make(fz_real(f), fz_real(f));
    }
}

static void fuzz_leg(fz_t *f)
{
    wm_leg_t leg;
    wm_hip_t hip;
    wm_real q[WM_LEG_MAX_SEGMENTS], qd[WM_LEG_MAX_SEGMENTS], Q[WM_LEG_MAX_SEGMENTS + 2];
    wm_real qdd[WM_LEG_MAX_SEGMENTS + 2], Qo[WM_LEG_MAX_SEGMENTS], M[36], h[6], tau[4];
    wm_vec2 J[WM_LEG_MAX_SEGMENTS], v, p;
    int presc[WM_LEG_MAX_SEGMENTS], i, n, s;
    wm_status st;
    fz_leg(f, &leg);
    hip.p = wm_vec2_make(fz_real(f), fz_real(f));
    hip.v = wm_vec2_make(fz_real(f), fz_real(f));
    hip.a = wm_vec2_make(fz_real(f), fz_real(f));
    for (i = 0; i < WM_LEG_MAX_SEGMENTS; ++i) {
        q[i] = fz_range(f, -7.0, 7.0);
        qd[i] = fz_real(f);
        qdd[i] = fz_real(f);
        tau[i] = fz_real(f);
        presc[i] = fz_int(f, 0, 1);
    }
    for (i = 0; i < WM_LEG_MAX_SEGMENTS + 2; ++i) Q[i] = fz_real(f);
    s = fz_int(f, -1, WM_LEG_MAX_SEGMENTS);
    /* status functions: any decoded leg, checked or not */
    st = wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, presc, qdd, Qo);
    if (st == WM_OK)
        for (i = 0; i < leg.n; ++i) FZ_MUST(fz_finite(qdd[i]) && fz_finite(Qo[i]));
    st = wm_leg_inverse_dynamics(&leg, &hip, q, qd, qdd, Qo);
    if (st == WM_OK)
        for (i = 0; i < leg.n; ++i) FZ_MUST(fz_finite(Qo[i]));
    if (fz_int(f, 0, 1)) {
        st = wm_leg_floating_forward_dynamics(&leg, fz_real(f), q, qd, Q, qdd);
        if (st == WM_OK)
            for (i = 0; i < leg.n + 2; ++i) FZ_MUST(fz_finite(qdd[i]));
    }
    if (fz_int(f, 0, 1)) { /* a Winter segment into the leg: checked or untouched */
        wm_segment_t g = leg.seg[0];
        st = wm_segment_winter((wm_winter_segment)fz_int(f, -1, 3), fz_real(f), fz_real(f), &g);
        if (st == WM_OK) {
            FZ_MUST(fz_finite(g.mass + g.inertia + g.com.z + g.distal.z) && g.mass > WM_R(0.0));
            leg.seg[0] = g;
        }
    }
    if (wm_leg_check(&leg) != WM_OK) return;
    n = leg.n;
    p = wm_leg_point(&leg, &hip, q, qd, s, wm_vec2_make(fz_real(f), fz_real(f)), &v);
    FZ_FINITE_IF_PHYSICAL(f, p.x + p.z + v.x + v.z);
    p = wm_leg_joint(&leg, &hip, q, s + 1);
    FZ_FINITE_IF_PHYSICAL(f, p.x + p.z);
    wm_leg_point_jacobian(&leg, q, s, wm_vec2_make(fz_real(f), fz_real(f)), J);
    wm_leg_mass_matrix(&leg, q, M);
    wm_leg_bias(&leg, &hip, q, qd, h);
    for (i = 0; i < n; ++i) Q[i] = 0;
    wm_leg_add_joint_torques(&leg, tau, Q);
    wm_leg_add_point_force(&leg, q, s, wm_vec2_make(fz_real(f), fz_real(f)),
                           wm_vec2_make(fz_real(f), fz_real(f)), Q);
    for (i = 0; i < n; ++i) FZ_FINITE_IF_PHYSICAL(f, M[i * n + i] + h[i] + Q[i] + J[i].x + J[i].z);
    FZ_FINITE_IF_PHYSICAL(f, wm_leg_energy(&leg, &hip, q, qd));
    FZ_FINITE_IF_PHYSICAL(f, wm_leg_knee_flexion(q));
    wm_leg_floating_mass_matrix(&leg, fz_pos(f), q, M);
    wm_leg_floating_bias(&leg, fz_pos(f), q, qd, h);
    for (i = 0; i < n + 2; ++i) FZ_FINITE_IF_PHYSICAL(f, M[i * (n + 2) + i] + h[i]);
    for (i = 0; i < n + 2; ++i) Q[i] = 0;
    wm_leg_floating_add_point_force(&leg, q, s, wm_vec2_make(fz_real(f), fz_real(f)),
                                    wm_vec2_make(fz_real(f), fz_real(f)), Q);
    for (i = 0; i < n + 2; ++i) FZ_FINITE_IF_PHYSICAL(f, Q[i]);
}

/* the knee interface: any kind, decoded parameters, a run of torque and update calls */
static wm_force fz_user_knee_(void *ctx, wm_real kappa, wm_real kappa_dot)
{
    wm_force r;
    (void)ctx;
    r.f = -kappa - kappa_dot;
    r.df_dx = r.df_dv = (wm_real)-1.0;
    return r;
}

static void fuzz_knee_interface(fz_t *f)
{
    wm_knee_t k = wm_knee_default((wm_knee_kind)fz_int(f, -1, 4));
    wm_knee_state s = wm_knee_state_init();
    int i;
    if (fz_int(f, 0, 1)) {
        k.spring.spring.k = fz_real(f);
        k.spring.damping = fz_real(f);
        k.spring.top = wm_vec2_make(fz_real(f), fz_real(f));
        k.spring.friction = fz_real(f);
        k.stop.k = fz_real(f);
        k.atk.uniform.f_static = fz_real(f);
        k.atk.uniform.f_kinetic = fz_real(f);
    }
    if (k.kind == WM_KNEE_USER && fz_int(f, 0, 1)) k.user = fz_user_knee_;
    if (wm_knee_check(&k) != WM_OK) return;
    for (i = 0; i < 8; ++i) {
        const wm_real kap = fz_range(f, -3, 3), kd = fz_real(f), rest = fz_real(f);
        const wm_force t = wm_knee_torque(&k, &s, kap, kd, rest);
        FZ_FINITE_IF_PHYSICAL(f, t.f + t.df_dx + t.df_dv);
        {   /* the affine closure: the law at acc0 / per_torque (a positive per_torque: a mass) */
            const wm_real acc0 = fz_real(f), per = fz_pos(f);
            wm_real r2 = WM_R(0.0);
            const wm_real ta = wm_knee_torque_affine(&k, &s, kap, kd, acc0, per, &r2);
            if (fz_finite(acc0 / per)) FZ_MUST(ta == wm_knee_torque(&k, &s, kap, kd, acc0 / per).f || ta != ta);
            /* per_torque 0 (a massless knee; fz_pos gives 0 unflagged) is documented to give a
               non-finite rest torque; only a positive one promises a finite torque */
            if (per == 0) FZ_MUST(!fz_finite(r2));
            else if (fz_finite(acc0 / per)) FZ_FINITE_IF_PHYSICAL(f, ta);
        }
        wm_knee_update(&k, &s, kap, kd, rest);
        FZ_MUST(s.stiction.mode == WM_SLIP || s.stiction.mode == WM_STICK);
        {
            /* the second joint: a finite law where the kind has one, exactly zero where not */
            const wm_force u = wm_knee_stance_torque(&k, fz_range(f, -1, 1), kd);
            if (wm_knee_stance_joints(&k)) FZ_FINITE_IF_PHYSICAL(f, u.f + u.df_dx + u.df_dv);
            else FZ_MUST(u.f == 0 && u.df_dx == 0 && u.df_dv == 0);
        }
    }
}

static wm_real fz_load_(void *ctx, wm_real t, wm_real kappa, wm_real kappa_dot)
{
    (void)t;
    return *(const wm_real *)ctx * kappa + kappa_dot;
}

static void fuzz_swing_leg(fz_t *f)
{
    wm_real load_gain = WM_R(0.0);
    wm_swing_leg_t m = wm_swing_leg_default();
    wm_knee_t mk;
    wm_swing_sim sim;
    wm_swing_out o;
    wm_real y[2], dy[2];
    int i;
    mk = wm_knee_default((wm_knee_kind)fz_int(f, 0, 2));
    if (fz_int(f, 0, 1)) {
        m.leg.seg[1].mass = fz_real(f);
        m.leg.seg[1].inertia = fz_real(f);
        m.thigh.n = fz_int(f, -1, WM_FOURIER_MAX_TERMS + 1);
        m.thigh.a[0] = fz_real(f);
        m.thigh.w = fz_real(f);
        m.hip_z.n = fz_int(f, 0, 1);
        m.hip_z.b[0] = fz_real(f);
        mk.stop.k = fz_real(f);
        if (fz_int(f, 0, 1)) {
            load_gain = fz_real(f);
            m.load = fz_load_;
            m.load_ctx = &load_gain;
        }
    }
    sim.model = &m;
    sim.knee = &mk;
    sim.knee_state = wm_knee_state_init();
    if (wm_swing_leg_check(&m) != WM_OK || wm_knee_check(&mk) != WM_OK) return;
    for (i = 0; i < 4; ++i) {
        const wm_real t = fz_range(f, 0.0, 2.0);
        wm_status st;
        y[0] = fz_range(f, -1.0, 3.0);
        y[1] = fz_real(f);
        st = wm_swing_leg_rhs(t, y, dy, &sim);
        if (st == WM_OK) FZ_FINITE_IF_PHYSICAL(f, dy[0] + dy[1]);
        st = wm_swing_leg_eval(&sim, t, y, NULL, &o);
        if (st == WM_OK) FZ_FINITE_IF_PHYSICAL(f, o.tau_knee + o.kappa_rate + wm_leg_knee_flexion_rate(y));
        wm_swing_leg_update(&sim, t, y);
        FZ_MUST(sim.knee_state.stiction.mode == WM_SLIP || sim.knee_state.stiction.mode == WM_STICK);
    }
    if (fz_int(f, 0, 1)) { /* a short advance: ends at the goal or with an error, never hangs */
        wm_real work[WM_RK4_WORK_LEN(2)], t = fz_range(f, 0.0, 1.0);
        const wm_real goal = t + fz_range(f, 0.0, 0.05);
        const wm_status st = wm_swing_leg_advance(&sim, &t, goal, fz_range(f, 1e-4, 1e-2), y, work);
        FZ_MUST(st != WM_OK || t >= goal);
    }
}

static void fuzz_knees(fz_t *f)
{
    const int which = fz_int(f, 0, 5);
    if (which == 5) {
        fuzz_swing_leg(f);
        return;
    }
    if (which == 4) {
        fuzz_knee_interface(f);
        return;
    }
    wm_real x = fz_range(f, -3.0, 3.0), v = fz_real(f), d;
    if (which == 0) {
        wm_limit_t p = wm_limit_preset_get((wm_limit_preset)fz_int(f, -1, 6));
        wm_force r;
        p.has_lo = fz_int(f, 0, 1);
        p.has_hi = fz_int(f, 0, 1);
        if (fz_int(f, 0, 1)) {
            p.lo = fz_real(f);
            p.hi = fz_real(f);
            p.k = fz_real(f);
            p.c = fz_real(f);
        }
        if (wm_limit_check(&p) != WM_OK) return;
        r = wm_limit_torque(&p, x, v);
        FZ_FINITE_IF_PHYSICAL(f, r.f + r.df_dx + r.df_dv);
    } else if (which == 1) {
        wm_r3r60_t p = wm_r3r60_default(fz_int(f, 0, 1));
        wm_r3r60_out o;
        wm_r3r60_element_t e = fz_int(f, 0, 1) ? wm_r3r60_stance_element(1) : wm_r3r60_swing_element(0);
        e.k = fz_real(f);
        e.x0 = fz_real(f);
        if (wm_r3r60_element_check(&e) == WM_OK) {
            wm_force r = wm_r3r60_element_force(&e, fz_real(f), fz_real(f));
            FZ_FINITE_IF_PHYSICAL(f, r.f + r.df_dx + r.df_dv);
        }
        if (fz_int(f, 0, 1)) {
            p.stance.k = fz_real(f);
            p.stance.x0 = fz_real(f);
            p.swing.damp.b_ext = fz_real(f);
            p.swing.damp.v_eps = fz_real(f);
            p.swing_top = wm_vec2_make(fz_real(f), fz_real(f));
            p.stance_bottom = wm_vec2_make(fz_real(f), fz_real(f));
            p.friction = fz_real(f);
        }
        if (wm_r3r60_check(&p) != WM_OK) return;
        o = wm_r3r60_knee(&p, x, v, fz_range(f, -1.0, 1.0), fz_real(f));
        FZ_FINITE_IF_PHYSICAL(f, o.tau_knee + o.tau_stance + o.f_swing + o.f_stance);
        FZ_FINITE_IF_PHYSICAL(f, wm_r3r60_element_force(&p.swing, fz_real(f), v).f);
    } else if (which == 2) {
        wm_atk_t p = wm_atk_default((wm_atk_spring)fz_int(f, -1, 3));
        wm_stiction_state st;
        wm_atk_out o;
        int k;
        if (fz_int(f, 0, 1)) {
            p.profile.a0 = fz_real(f);
            p.profile.w = fz_range(f, -10.0, 10.0);
            p.profile_v_eps = fz_real(f);
            p.uniform.f_static = fz_real(f);
            p.uniform.f_kinetic = fz_real(f);
            p.assist.k = fz_real(f);
            p.assist.x0 = fz_real(f);
            p.assist_top = wm_vec2_make(fz_real(f), fz_real(f));
        }
        if (wm_atk_check(&p) != WM_OK) return;
        st.mode = fz_int(f, 0, 1) ? WM_STICK : WM_SLIP;
        st.v_prev = fz_real(f);
        for (k = 0; k < 4; ++k) {
            o = wm_atk_torque(&p, &st, fz_range(f, -3.0, 3.0), fz_real(f), fz_real(f));
            FZ_FINITE_IF_PHYSICAL(f, o.tau + o.spring_length);
        }
    } else {
        FZ_FINITE_IF_PHYSICAL(f, wm_two_point_length(wm_vec2_make(fz_real(f), fz_real(f)),
                                                     wm_vec2_make(fz_real(f), fz_real(f)), x, &d));
        FZ_FINITE_IF_PHYSICAL(f, d);
        FZ_FINITE_IF_PHYSICAL(f, wm_axial_torque(fz_real(f), d));
    }
}

static void fuzz_series(fz_t *f)
{
    wm_real a[FZ_MAXN], b[FZ_MAXN], t[FZ_MAXN], out[FZ_MAXN + 1], r, yd, ydd;
    int idx[FZ_MAXN + 1], i, n = fz_int(f, -1, FZ_MAXN), k = fz_int(f, -1, FZ_MAXN + 1), op = fz_int(f, 0, 9);
    wm_real acc = 0;
    wm_status st;
    for (i = 0; i < FZ_MAXN; ++i) {
        a[i] = fz_real(f);
        b[i] = fz_real(f);
        acc += fz_pos(f) + (wm_real)1e-3;
        t[i] = fz_int(f, 0, 15) ? acc : fz_real(f); /* mostly increasing times */
    }
    if (n < 0) n = 0;
    switch (op) {
    case 0: {
        wm_profile_t p;
        p.t = t;
        p.y = a;
        p.n = n;
        p.mode = (wm_profile_mode)fz_int(f, -1, 3);
        p.periodic = fz_int(f, 0, 1);
        if (p.periodic && n > 0) a[n - 1] = a[0];
        if (wm_profile_check(&p) != WM_OK) return;
        r = wm_profile_eval(&p, fz_real(f), &yd, &ydd);
        FZ_FINITE_IF_PHYSICAL(f, r + yd + ydd);
        break;
    }
    case 1: {
        wm_fourier_t fo;
        st = wm_fourier_fit(a, n, fz_real(f), fz_int(f, -1, WM_FOURIER_MAX_TERMS + 1), &fo);
        if (st == WM_OK) FZ_MUST(wm_fourier_check(&fo) == WM_OK);
        break;
    }
    case 2: {
        wm_error_stats e;
        st = wm_gait_error(a, b, n, &e);
        if (st == WM_OK) FZ_MUST(fz_finite(e.mae) && fz_finite(e.rmse) && fz_finite(e.max));
        st = wm_gait_si(a[0], b[0], &r);
        if (st == WM_OK) FZ_MUST(fz_finite(r));
        st = wm_gait_asi(a[1], b[1], &r);
        if (st == WM_OK) FZ_MUST(fz_finite(r));
        break;
    }
    case 3:
        st = wm_gait_resample(t, a, n, fz_real(f), fz_real(f), out, k);
        if (st == WM_OK)
            for (i = 0; i < k; ++i) FZ_MUST(fz_finite(out[i]));
        break;
    case 4: {
        int c = wm_gait_heel_strikes(a, n, fz_real(f), idx, k);
        FZ_MUST(c >= 0 && c <= (k > 0 ? k : 0));
        c = wm_gait_toe_offs(a, n, fz_real(f), idx, k);
        FZ_MUST(c >= 0 && c <= (k > 0 ? k : 0));
        c = wm_gait_zeni_toe_off(a, b, fz_int(f, -1, FZ_MAXN - 1), fz_int(f, -1, FZ_MAXN - 1));
        FZ_MUST(c >= -1 && c < FZ_MAXN);
        c = wm_gait_zeni_heel_strike(a, b, fz_int(f, -1, FZ_MAXN - 1), fz_int(f, -1, FZ_MAXN - 1));
        FZ_MUST(c >= -1 && c < FZ_MAXN);
        FZ_MUST(!isnan((double)wm_gait_peak(a, fz_int(f, -1, FZ_MAXN - 1), fz_int(f, -1, FZ_MAXN - 1))) || f->special);
        break;
    }
    case 5:
        st = wm_gait_cadence(t, n, &r);
        if (st == WM_OK) FZ_MUST(fz_finite(r));
        break;
    case 6: {
        wm_cyclogram c;
        st = wm_gait_cyclogram(a, b, n, &c);
        if (st == WM_OK) FZ_MUST(fz_finite(c.area) && fz_finite(c.perimeter));
        break;
    }
    case 7: {
        wm_gait_timing g;
        int m = fz_int(f, 0, FZ_MAXN / 4);
        st = wm_gait_timing_compute(t, m, t + m, fz_int(f, 0, FZ_MAXN / 4), t + 2 * m,
                                    fz_int(f, 0, FZ_MAXN / 4), fz_int(f, 0, 1) ? t + 3 * m : NULL,
                                    fz_int(f, 0, FZ_MAXN / 4), &g);
        if (st == WM_OK)
            FZ_MUST(fz_finite(g.stance) && fz_finite(g.swing) && fz_finite(g.step) &&
                    fz_finite(g.double_stance) && g.strides > 0);
        break;
    }
    case 8: {
        wm_impulses im;
        st = wm_gait_impulses(t, a, b, fz_int(f, -1, FZ_MAXN - 1), fz_int(f, -1, FZ_MAXN - 1),
                              fz_real(f), &im);
        if (st == WM_OK) FZ_MUST(fz_finite(im.braking + im.propelling + im.vertical));
        break;
    }
    default: {
        wm_gait_cost_weights w;
        wm_gait_cost_terms c;
        w.alpha = fz_real(f);
        w.beta = fz_real(f);
        w.gamma = fz_real(f);
        w.delta = fz_real(f);
        w.epsilon = fz_real(f);
        c.cot = fz_real(f);
        c.v_avg = fz_real(f);
        c.v_ref = fz_real(f);
        c.stop_torque_sum = fz_real(f);
        c.t_sim = fz_real(f);
        c.t_end = fz_real(f);
        c.dh_max = fz_real(f);
        FZ_MUST(wm_gait_cost_weights_check(&w) <= WM_OK);
        st = wm_gait_cost(&w, &c, &r);
        if (st == WM_OK) FZ_MUST(fz_finite(r));
        st = wm_gait_cost_of_transport(fz_real(f), fz_real(f), fz_real(f), fz_real(f), &r);
        if (st == WM_OK) FZ_MUST(fz_finite(r));
        FZ_FINITE_IF_PHYSICAL(f, wm_gait_step_length(a[0], b[0]));
        break;
    }
    }
}

static void fuzz_misc(fz_t *f)
{
    const int op = fz_int(f, 0, 3);
    if (op == 3) { /* the defaults and presets */
        const wm_leg_t leg = wm_leg_default();
        const wm_gait_cost_weights w = wm_gait_cost_weights_default(fz_int(f, 0, 1));
        wm_real t[FZ_MAXN], y[FZ_MAXN];
        wm_profile_t p;
        wm_segment_t sg;
        wm_body_t b;
        int i, n = fz_int(f, -1, FZ_MAXN);
        FZ_MUST(wm_leg_check(&leg) == WM_OK && wm_gait_cost_weights_check(&w) == WM_OK);
        sg.mass = fz_real(f);
        sg.inertia = fz_real(f);
        sg.com = wm_vec2_make(fz_real(f), fz_real(f));
        sg.distal = wm_vec2_make(fz_real(f), fz_real(f));
        if (wm_segment_seed004(WM_CAST(wm_seed004_segment, fz_int(f, -1, 8)), &sg) == WM_OK)
            FZ_MUST(fz_finite(sg.mass) && sg.mass > 0 && fz_finite(sg.com.z) && fz_finite(sg.distal.x));
        b = wm_body_of_segment(&sg);
        FZ_FINITE_IF_PHYSICAL(f, b.d);
        for (i = 0; i < FZ_MAXN; ++i) {
            t[i] = fz_real(f);
            y[i] = fz_real(f);
        }
        p = wm_profile_make(t, y, n);
        if (wm_profile_check(&p) == WM_OK) FZ_FINITE_IF_PHYSICAL(f, wm_profile_eval(&p, fz_real(f), NULL, NULL));
        return;
    }
    if (op == 0) {
        wm_body_t bodies[4], c;
        wm_real w;
        int i, n = fz_int(f, -1, 4);
        for (i = 0; i < 4; ++i) {
            bodies[i].mass = fz_real(f);
            bodies[i].inertia = fz_real(f);
            bodies[i].d = fz_real(f);
        }
        c = wm_pendulum_combine(bodies, n);
        if (wm_body_check(&c) == WM_OK && wm_pendulum_frequency(&c, fz_real(f), &w) == WM_OK)
            FZ_MUST(fz_finite(w));
    } else if (op == 1) {
        wm_vec3 p[4], c1, c2;
        wm_real d;
        int i;
        for (i = 0; i < 4; ++i) p[i] = wm_vec3_make(fz_real(f), fz_real(f), fz_real(f));
        d = wm_segment_distance(p[0], p[1], p[2], p[3], &c1, &c2);
        FZ_FINITE_IF_PHYSICAL(f, d);
        FZ_MUST(f->special || d >= 0);
    } else {
        wm_real hgt[FZ_MAXN];
        wm_rng r = wm_rng_seed(fz_u16(f) | ((unsigned long)fz_u16(f) << 16));
        int n = fz_int(f, -1, FZ_MAXN), i;
        for (i = 0; i < 8; ++i) {
            wm_real u = wm_rng_uniform(&r);
            FZ_MUST(u > 0 && u < 1);
            FZ_MUST(wm_rng_next(&r) != 0 && r.state <= 0xFFFFFFFFul);
        }
        if (wm_terrain_rough(fz_u16(f), n, fz_real(f), hgt) == WM_OK)
            for (i = 0; i < n; ++i) FZ_MUST(fz_finite(hgt[i]));
        if (n > 0)
            FZ_MUST(!isnan((double)wm_terrain_height(hgt, n, fz_real(f), fz_real(f), fz_real(f))) ||
                    f->special);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_t f = fz_begin(data, size);
    switch (fz_int(&f, 0, 3)) {
    case 0: fuzz_leg(&f); break;
    case 1: fuzz_knees(&f); break;
    case 2: fuzz_series(&f); break;
    default: fuzz_misc(&f); break;
    }
    return 0;
}
