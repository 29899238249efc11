/* Tests of Geyer & Herr 2010's reflex control (muscle.h, wm_delay_*, wm_reflex_*): the
   transport delay returns its input exactly n samples late (and interpolates a fraction of a
   sample), every stance and swing law by hand from the gains, the delays of the long, medium
   and short loops seen in when a step in a sensor reaches the stimulation, the over-extension
   inhibition, the trunk balance with its load sharing, the double-support shift of the
   trailing leg, the clip to [0.01, 1], and the statuses. */
#include <string.h>

#include "../muscle.h"
#include "check.h"

static wm_reflex_in quiet(void)
{
    wm_reflex_in in;
    memset(&in, 0, sizeof in);
    return in;
}

static void test_delay(void)
{
    wm_delay_t d;
    int i;
    SECTION("delay");
    CHECK_EQ_INT(wm_delay_init(&d, WM_R(0.02), WM_R(0.001), WM_R(-1.0)), WM_OK);
    CHECK_EQ_INT(d.n, 20);
    /* a ramp x_k = k: out_k = k - 20 once the seed (-1) has passed */
    for (i = 1; i <= 60; ++i) {
        const wm_real out = wm_delay_push(&d, (wm_real)i);
        if (i <= 20) CHECK_NEAR(out, -1.0, 0.0);
        else CHECK_NEAR(out, i - 20, 0.0);
    }
    /* 2.5 samples: halfway between x_{k-2} and x_{k-3} */
    CHECK_EQ_INT(wm_delay_init(&d, WM_R(0.0025), WM_R(0.001), WM_R(0.0)), WM_OK);
    for (i = 1; i <= 10; ++i) (void)wm_delay_push(&d, (wm_real)(3 * i));
    CHECK_NEAR(wm_delay_push(&d, WM_R(33.0)), 0.5 * (27.0 + 24.0), TOL(1e-12, 1e-5));
    /* no delay: the input itself */
    CHECK_EQ_INT(wm_delay_init(&d, WM_R(0.0), WM_R(0.001), WM_R(0.0)), WM_OK);
    CHECK_NEAR(wm_delay_push(&d, WM_R(7.0)), 7.0, 0.0);
    CHECK_EQ_INT(wm_delay_init(&d, WM_R(1.0), WM_R(0.001), WM_R(0.0)), WM_EDOMAIN); /* too long */
    CHECK_EQ_INT(wm_delay_init(&d, WM_R(0.01), WM_R(0.0), WM_R(0.0)), WM_EDOMAIN);
    CHECK_EQ_INT(wm_delay_init(&d, WM_R(NAN), WM_R(0.001), WM_R(0.0)), WM_ENONFINITE);
    CHECK_EQ_INT(wm_delay_init(NULL, WM_R(0.01), WM_R(0.001), WM_R(0.0)), WM_EINVAL);
}

static void test_stance(void)
{
    const wm_reflex_t r = wm_reflex_default();
    static wm_reflex_state s;
    wm_reflex_in in = quiet();
    wm_real stim[WM_REFLEX_MUSCLES];
    int k, first_sol = -1, first_vas = -1, first_ham = -1;
    SECTION("reflex stance");
    CHECK_EQ_INT(wm_reflex_check(&r), WM_OK);
    in.contact = 1;
    in.knee = WM_R(0.3); /* flexed: no inhibition */
    in.trunk = r.theta_ref;
    CHECK_EQ_INT(wm_reflex_init(&r, WM_R(0.001), &in, &s), WM_OK);
    /* steps in the SOL and VAS forces and the trunk at t = 0: each reaches its muscle after its
       loop's delay (20, 10, 5 ms at 1 kHz) */
    in.force[WM_REFLEX_SOL] = WM_R(0.5);
    in.force[WM_REFLEX_VAS] = WM_R(0.4);
    in.trunk = r.theta_ref + WM_R(0.1);
    in.load = WM_R(1.0);
    for (k = 0; k < 30; ++k) {
        CHECK_EQ_INT(wm_reflex_step(&r, &s, &in, stim), WM_OK);
        if (first_sol < 0 && stim[WM_REFLEX_SOL] > WM_R(0.02)) first_sol = k;
        if (first_vas < 0 && stim[WM_REFLEX_VAS] > WM_R(0.1)) first_vas = k;
        if (first_ham < 0 && stim[WM_REFLEX_HAM] > WM_R(0.02)) first_ham = k;
    }
    CHECK_EQ_INT(first_sol, 20);
    CHECK_EQ_INT(first_vas, 10);
    CHECK_EQ_INT(first_ham, 5);
    /* the laws, by hand (Geyer's gains) */
    CHECK_NEAR(stim[WM_REFLEX_SOL], 0.01 + 1.2 * 0.5, TOL(1e-12, 1e-6));
    CHECK_NEAR(stim[WM_REFLEX_GAS], 0.01, TOL(1e-12, 1e-6));     /* no GAS force */
    CHECK_NEAR(stim[WM_REFLEX_TA], 0.01, TOL(1e-12, 1e-6));      /* 0.01 - 0.4 * 0.5, clipped */
    CHECK_NEAR(stim[WM_REFLEX_VAS], 0.08 + 1.2 * 0.4, TOL(1e-12, 1e-6));
    /* trunk 0.1 rad past its reference, still, full load: E = 0.05 + 1.91 * 0.1 */
    CHECK_NEAR(stim[WM_REFLEX_HAM], 0.01 + 0.05 + 0.191, TOL(1e-12, 1e-6));
    CHECK_NEAR(stim[WM_REFLEX_GLU], 0.01 + 0.05 + 0.191, TOL(1e-12, 1e-6));
    CHECK_NEAR(stim[WM_REFLEX_HFL], 0.05, TOL(1e-12, 1e-6));     /* S0_BAL, no P- */
    /* half the load, half the balance */
    in.load = WM_R(0.5);
    for (k = 0; k < 10; ++k) (void)wm_reflex_step(&r, &s, &in, stim);
    CHECK_NEAR(stim[WM_REFLEX_HAM], 0.01 + 0.5 * (0.05 + 0.191), TOL(1e-12, 1e-6));
    CHECK_NEAR(stim[WM_REFLEX_HFL], 0.5 * 0.05, TOL(1e-12, 1e-6));
    /* TA's length feedback: l = 0.9 past 0.72 gives 1.1 * 0.18, minus the SOL inhibition */
    in.length[WM_REFLEX_TA] = WM_R(0.9);
    in.force[WM_REFLEX_SOL] = WM_R(0.1);
    for (k = 0; k < 25; ++k) (void)wm_reflex_step(&r, &s, &in, stim);
    CHECK_NEAR(stim[WM_REFLEX_TA], 0.01 + 1.1 * 0.18 - 0.4 * 0.1, TOL(1e-12, 1e-6));
    /* the over-extension inhibition: 4 deg of flexion, extending: minus 2 (10 - 4) deg */
    in.knee = WM_R(4.0) * WM_DEG;
    in.knee_rate = WM_R(-1.0);
    in.force[WM_REFLEX_VAS] = WM_R(0.6);
    for (k = 0; k < 15; ++k) (void)wm_reflex_step(&r, &s, &in, stim);
    CHECK_NEAR(stim[WM_REFLEX_VAS], 0.08 + 1.2 * 0.6 - 2.0 * 6.0 * 0.017453292519943295, TOL(1e-12, 1e-6));
    in.knee_rate = WM_R(1.0); /* flexing: no inhibition */
    for (k = 0; k < 15; ++k) (void)wm_reflex_step(&r, &s, &in, stim);
    CHECK_NEAR(stim[WM_REFLEX_VAS], 0.08 + 1.2 * 0.6, TOL(1e-12, 1e-6));
    /* a force beyond the clip */
    in.force[WM_REFLEX_SOL] = WM_R(5.0);
    for (k = 0; k < 25; ++k) (void)wm_reflex_step(&r, &s, &in, stim);
    CHECK_NEAR(stim[WM_REFLEX_SOL], 1.0, 0.0);
}

static void test_double_support_and_swing(void)
{
    const wm_reflex_t r = wm_reflex_default();
    static wm_reflex_state s;
    wm_reflex_in in = quiet();
    wm_real stim[WM_REFLEX_MUSCLES];
    int k;
    SECTION("reflex double support and swing");
    in.contact = 1;
    in.contact_contra = 0;
    in.load = WM_R(1.0);
    in.trunk = r.theta_ref;
    in.knee = WM_R(0.3);
    CHECK_EQ_INT(wm_reflex_init(&r, WM_R(0.001), &in, &s), WM_OK);
    for (k = 0; k < 10; ++k) (void)wm_reflex_step(&r, &s, &in, stim);
    CHECK_NEAR(stim[WM_REFLEX_HFL], 0.05, TOL(1e-12, 1e-6));
    /* the other foot lands: this leg trails, HFL + 0.25, GLU - 0.25 (clipped at 0.01) */
    in.contact_contra = 1;
    (void)wm_reflex_step(&r, &s, &in, stim);
    CHECK_NEAR(stim[WM_REFLEX_HFL], 0.05 + 0.25, TOL(1e-12, 1e-6));
    CHECK_NEAR(stim[WM_REFLEX_GLU], 0.01, TOL(1e-12, 1e-6)); /* 0.01 + 0.05 - 0.25, clipped */
    /* the leading leg's view: it was down first, so it does not trail */
    {
        static wm_reflex_state lead;
        wm_reflex_in other = in;
        other.contact_contra = 1;
        CHECK_EQ_INT(wm_reflex_init(&r, WM_R(0.001), &other, &lead), WM_OK); /* the other was down */
        (void)wm_reflex_step(&r, &lead, &other, stim);
        CHECK_NEAR(stim[WM_REFLEX_HFL], 0.05, TOL(1e-12, 1e-6));
    }
    /* both feet landing at the same sample (a stand): neither trails, HFL stays 0.05 */
    {
        static wm_reflex_state both;
        wm_reflex_in air = in;
        air.contact = air.contact_contra = 0;
        CHECK_EQ_INT(wm_reflex_init(&r, WM_R(0.001), &air, &both), WM_OK);
        (void)wm_reflex_step(&r, &both, &air, stim);
        air.contact = air.contact_contra = 1;
        for (k = 0; k < 10; ++k) (void)wm_reflex_step(&r, &both, &air, stim);
        CHECK_NEAR(stim[WM_REFLEX_HFL], 0.05, TOL(1e-12, 1e-6));
        CHECK_NEAR(stim[WM_REFLEX_GLU], 0.01 + 0.05, TOL(1e-12, 1e-6));
    }
    /* swing: the hip's length laws and lean, the force feedback of HAM and GLU */
    in.contact = 0;
    in.length[WM_REFLEX_HFL] = WM_R(0.75);
    in.length[WM_REFLEX_HAM] = WM_R(0.86);
    in.force[WM_REFLEX_HAM] = WM_R(0.2);
    in.force[WM_REFLEX_GLU] = WM_R(0.3);
    in.trunk = r.theta_ref + WM_R(0.05);
    for (k = 0; k < 10; ++k) (void)wm_reflex_step(&r, &s, &in, stim);
    CHECK_NEAR(stim[WM_REFLEX_HFL], 0.01 + 0.5 * 0.10 - 4.0 * 0.01 + 1.15 * 0.05, TOL(1e-12, 1e-6));
    CHECK_NEAR(stim[WM_REFLEX_HAM], 0.01 + 0.65 * 0.2, TOL(1e-12, 1e-6));
    CHECK_NEAR(stim[WM_REFLEX_GLU], 0.01 + 0.5 * 0.3, TOL(1e-12, 1e-6));
    CHECK_NEAR(stim[WM_REFLEX_SOL], 0.01, TOL(0.0, 1e-9));
    CHECK_NEAR(stim[WM_REFLEX_VAS], 0.01, TOL(0.0, 1e-9));
    /* without the mixing (trailing_mix 0) a trailing leg half loaded takes its stance laws
       alone: HFL 0.05 x 0.5 + 0.25 (S0_BAL at load 0.5; the shift), where the mixing would
       give 0.5 of it and 0.5 of its swing law */
    {
        wm_reflex_t nomix = wm_reflex_default();
        static wm_reflex_state ns;
        wm_reflex_in t_in = quiet();
        nomix.trailing_mix = 0;
        t_in.contact = 1;
        t_in.load = WM_R(0.5);
        t_in.trunk = r.theta_ref;
        t_in.knee = WM_R(0.3);
        CHECK_EQ_INT(wm_reflex_init(&nomix, WM_R(0.001), &t_in, &ns), WM_OK);
        for (k = 0; k < 10; ++k) (void)wm_reflex_step(&nomix, &ns, &t_in, stim);
        t_in.contact_contra = 1;
        (void)wm_reflex_step(&nomix, &ns, &t_in, stim);
        CHECK_NEAR(stim[WM_REFLEX_HFL], 0.05 * 0.5 + 0.25, TOL(1e-12, 1e-6));
    }
    /* the lean held from take-off (lean_at_takeoff 1): a stance at theta_ref + 0.02, then a
       swing in which the trunk leans 0.05 past theta_ref; the law sees the 0.02 it had when
       the foot left (after the 5 ms delay of the hip loop, 10 samples on) */
    {
        wm_reflex_t held = wm_reflex_default();
        static wm_reflex_state hs;
        wm_reflex_in h_in = in;
        held.lean_at_takeoff = 1;
        CHECK_EQ_INT(wm_reflex_check(&held), WM_OK);
        h_in.contact = 1;
        h_in.trunk = r.theta_ref + WM_R(0.02);
        CHECK_EQ_INT(wm_reflex_init(&held, WM_R(0.001), &h_in, &hs), WM_OK);
        for (k = 0; k < 10; ++k) (void)wm_reflex_step(&held, &hs, &h_in, stim);
        h_in.contact = 0;
        h_in.trunk = r.theta_ref + WM_R(0.05);
        for (k = 0; k < 10; ++k) (void)wm_reflex_step(&held, &hs, &h_in, stim);
        CHECK_NEAR(stim[WM_REFLEX_HFL], 0.01 + 0.5 * 0.10 - 4.0 * 0.01 + 1.15 * 0.02, TOL(1e-12, 1e-6));
        held.lean_at_takeoff = 2;
        CHECK_EQ_INT(wm_reflex_check(&held), WM_EDOMAIN);
    }
    /* statuses: a NaN sensor gives S0 and leaves the state alone */
    {
        const int head = s.f_sol.head;
        in.knee = WM_R(NAN);
        CHECK_EQ_INT(wm_reflex_step(&r, &s, &in, stim), WM_ENONFINITE);
        CHECK_NEAR(stim[WM_REFLEX_HFL], 0.01, TOL(0.0, 1e-9));
        CHECK_EQ_INT(s.f_sol.head, head);
    }
    CHECK_EQ_INT(wm_reflex_step(NULL, &s, &in, stim), WM_EINVAL);
    {
        wm_reflex_t bad = wm_reflex_default();
        bad.kd = WM_R(INFINITY);
        CHECK_EQ_INT(wm_reflex_check(&bad), WM_ENONFINITE);
        bad = wm_reflex_default();
        bad.delay_long = WM_R(-0.01);
        CHECK_EQ_INT(wm_reflex_check(&bad), WM_EDOMAIN);
        bad = wm_reflex_default();
        bad.delay_long = WM_R(1.0); /* 1000 samples: longer than the buffer */
        CHECK_EQ_INT(wm_reflex_init(&bad, WM_R(0.001), &in, &s), WM_EDOMAIN);
        bad = wm_reflex_default();
        bad.g_sol = WM_R(NAN); /* the init checks the reflex first */
        CHECK_EQ_INT(wm_reflex_init(&bad, WM_R(0.001), &in, &s), WM_ENONFINITE);
    }
}

int main(void)
{
    test_delay();
    test_stance();
    test_double_support_and_swing();
    return CHECK_DONE();
}
