/* Tests of the library's promises under bad input (issue "Reliability"): every check function
   rejects NaN and +-Inf in every field and each out-of-domain value, status-returning functions
   answer NULL with WM_EINVAL, and the defects once found by an adversarial run stay fixed. The
   expected values are hand calculations written out here, closed forms, or published numbers
   (OpenSim's published-fit test of the Umberger model). */
#include <limits.h>
#include <stddef.h>
#include <string.h>

#include "../cmg.h"
#include "../muscle.h"
#include "../bodies.h"
#include "check.h"

/* ---- generic field poking ---- */
typedef wm_status (*check_fn)(const void *p);
#define ADAPT(name, type, fn) \
    static wm_status name(const void *p) { return fn((const type *)p); }
ADAPT(ck_spring, wm_spring_t, wm_spring_check)
ADAPT(ck_progressive, wm_progressive_t, wm_progressive_check)
ADAPT(ck_cv, wm_coulomb_viscous_t, wm_coulomb_viscous_check)
ADAPT(ck_stribeck, wm_stribeck_t, wm_stribeck_check)
ADAPT(ck_stiction, wm_stiction_t, wm_stiction_check)
ADAPT(ck_fourier, wm_fourier_t, wm_fourier_check)
ADAPT(ck_hc, wm_hunt_crossley_t, wm_hunt_crossley_check)
ADAPT(ck_circle, wm_circle_t, wm_circle_check)
ADAPT(ck_pd, wm_pd_t, wm_pd_check)
ADAPT(ck_motor, wm_dc_motor_t, wm_dc_motor_check)
ADAPT(ck_gear, wm_gear_t, wm_gear_check)
ADAPT(ck_screw, wm_ballscrew_t, wm_ballscrew_check)
ADAPT(ck_pi, wm_pi_t, wm_pi_check)
ADAPT(ck_servo, wm_servo_t, wm_servo_check)
ADAPT(ck_reflex, wm_reflex_t, wm_reflex_check)
ADAPT(ck_walkmech, wm_walkmech_t, wm_walkmech_check)
ADAPT(ck_leg, wm_leg_t, wm_leg_check)
ADAPT(ck_limit, wm_limit_t, wm_limit_check)
ADAPT(ck_r3r60_el, wm_r3r60_element_t, wm_r3r60_element_check)
ADAPT(ck_r3r60, wm_r3r60_t, wm_r3r60_check)
ADAPT(ck_atk, wm_atk_t, wm_atk_check)
ADAPT(ck_weights, wm_gait_cost_weights, wm_gait_cost_weights_check)
ADAPT(ck_body, wm_body_t, wm_body_check)
ADAPT(ck_wleg, wm_walkmech_leg_t, wm_walkmech_leg_check)
ADAPT(ck_shape, wm_muscle_shape_t, wm_muscle_shape_check)
ADAPT(ck_muscle, wm_muscle_t, wm_muscle_check)
ADAPT(ck_geometry, wm_muscle_geometry_t, wm_muscle_geometry_check)
ADAPT(ck_metabolic, wm_metabolic_t, wm_metabolic_check)
ADAPT(ck_cmg, wm_cmg_t, wm_cmg_check)
ADAPT(ck_gains, wm_cmg_gains_t, wm_cmg_gains_check)
ADAPT(ck_trip, wm_trip_t, wm_trip_check)
ADAPT(ck_biquad, wm_biquad_t, wm_biquad_check)

/* Storage for a copy of any parameter struct, aligned for every field. */
typedef union {
    wm_real r[1024];
    long l;
    void *p;
} store_t;

/* Every wm_real-sized slot of the struct except those that hold an int (offsets in ints[]) is
   a real field: NaN, +Inf and -Inf there must each give WM_ENONFINITE. */
static void nonfinite_every_field(const char *name, const void *valid, size_t size,
                                  const size_t *ints, int n_ints, check_fn check)
{
    static store_t buf;
    const wm_real bad[3] = {WM_R(NAN), WM_R(INFINITY), WM_R(-INFINITY)};
    size_t off;
    int i, b, fields = 0, caught = 0;
    SECTION(name);
    CHECK(size <= sizeof buf);
    memcpy(&buf, valid, size);
    CHECK_EQ_INT(check(&buf), WM_OK);
    for (off = 0; off + sizeof(wm_real) <= size; off += sizeof(wm_real)) {
        int is_int = 0;
        for (i = 0; i < n_ints; ++i) is_int |= ints[i] >= off && ints[i] < off + sizeof(wm_real);
        if (is_int) continue;
        ++fields;
        for (b = 0; b < 3; ++b) {
            wm_status st;
            memcpy(&buf, valid, size);
            memcpy((unsigned char *)&buf + off, &bad[b], sizeof(wm_real));
            st = check(&buf);
            if (st == WM_ENONFINITE) ++caught;
            else printf("     %s: slot at byte %u with %g gives %d\n", name, (unsigned)off,
                        (double)bad[b], (int)st);
        }
    }
    CHECK(fields > 0);
    CHECK_EQ_INT(caught, 3 * fields);
    CHECK_EQ_INT(check(NULL), WM_EINVAL);
}

/* One spoiled field at a time: a real (is_int 0) or an int (is_int 1) set to value gives
   `expect`. */
typedef struct {
    size_t off;
    double value;
    int is_int;
    wm_status expect;
} spoil_t;

static void spoil_fields(const char *name, const void *valid, size_t size, const spoil_t *sp,
                         int n, check_fn check)
{
    static store_t buf;
    int i;
    SECTION(name);
    for (i = 0; i < n; ++i) {
        wm_status st;
        memcpy(&buf, valid, size);
        if (sp[i].is_int) {
            int v = (int)sp[i].value;
            memcpy((unsigned char *)&buf + sp[i].off, &v, sizeof v);
        } else {
            wm_real v = (wm_real)sp[i].value;
            memcpy((unsigned char *)&buf + sp[i].off, &v, sizeof v);
        }
        st = check(&buf);
        if (st != sp[i].expect)
            printf("     %s: spoil %d (byte %u = %g) gives %d, expected %d\n", name, i,
                   (unsigned)sp[i].off, sp[i].value, (int)st, (int)sp[i].expect);
        CHECK_EQ_INT(st, sp[i].expect);
    }
}

/* a build-dependent real literal */
#define RTOL(d, f) ((wm_real)TOL(d, f))
#define NINTS(a) ((int)(sizeof(a) / sizeof(a[0])))
#define OFF(T, f) offsetof(T, f)
#define R_(T, f, v) {offsetof(T, f), (v), 0, WM_EDOMAIN}
#define I_(T, f, v) {offsetof(T, f), (v), 1, WM_EDOMAIN}

/* ---- every check function: NaN/Inf in every field, each domain bound ---- */
static void test_checks_core(void)
{
    {
        wm_spring_t p = {WM_R(1e3), WM_R(0.1), WM_R(0.0), WM_SPRING_BIDIRECTIONAL};
        const size_t ints[] = {OFF(wm_spring_t, mode)};
        const spoil_t sp[] = {R_(wm_spring_t, k, -1.0), I_(wm_spring_t, mode, 7)};
        nonfinite_every_field("spring", &p, sizeof p, ints, 1, ck_spring);
        spoil_fields("spring", &p, sizeof p, sp, NINTS(sp), ck_spring);
    }
    {
        wm_walkmech_t w = wm_walkmech_default();
        const size_t ints[] = {OFF(wm_progressive_t, n_stages)};
        const spoil_t sp[] = {
            I_(wm_progressive_t, n_stages, 0), I_(wm_progressive_t, n_stages, 5),
            R_(wm_progressive_t, k_low, -1.0), R_(wm_progressive_t, k[0], -1.0),
            R_(wm_progressive_t, k[2], -1.0),
            R_(wm_progressive_t, s[1], 0.0), /* s[1] == s[0]: not increasing */
            R_(wm_progressive_t, s[2], 0.005)};
        nonfinite_every_field("progressive", &w.c2, sizeof w.c2, ints, 1, ck_progressive);
        spoil_fields("progressive", &w.c2, sizeof w.c2, sp, NINTS(sp), ck_progressive);
    }
    {
        wm_coulomb_viscous_t p = wm_r3r60_swing_element(0).damp;
        const size_t ints[] = {OFF(wm_coulomb_viscous_t, passive_clamp)};
        const spoil_t sp[] = {R_(wm_coulomb_viscous_t, a_comp, -1.0),
                              R_(wm_coulomb_viscous_t, a_ext, -1.0),
                              R_(wm_coulomb_viscous_t, v_eps, 0.0)};
        nonfinite_every_field("coulomb_viscous", &p, sizeof p, ints, 1, ck_cv);
        spoil_fields("coulomb_viscous", &p, sizeof p, sp, NINTS(sp), ck_cv);
    }
    {
        wm_stribeck_t p = {WM_R(1.0), WM_R(1.5), WM_R(0.01), WM_R(0.1), WM_R(1e-3)};
        const spoil_t sp[] = {R_(wm_stribeck_t, f_c, -1.0), R_(wm_stribeck_t, f_s, 0.5),
                              R_(wm_stribeck_t, v_s, 0.0), R_(wm_stribeck_t, c, -1.0),
                              R_(wm_stribeck_t, v_eps, 0.0)};
        nonfinite_every_field("stribeck", &p, sizeof p, NULL, 0, ck_stribeck);
        spoil_fields("stribeck", &p, sizeof p, sp, NINTS(sp), ck_stribeck);
    }
    {
        wm_stiction_t p = {WM_R(0.25), WM_R(0.2), WM_R(0.0), WM_R(1e-3)};
        const spoil_t sp[] = {R_(wm_stiction_t, f_kinetic, -1.0),
                              R_(wm_stiction_t, f_static, 0.1), R_(wm_stiction_t, c, -1.0),
                              R_(wm_stiction_t, v_stick, -1.0)};
        nonfinite_every_field("stiction", &p, sizeof p, NULL, 0, ck_stiction);
        spoil_fields("stiction", &p, sizeof p, sp, NINTS(sp), ck_stiction);
    }
    {
        wm_fourier_t p = wm_atk_default(WM_ATK_SPRING_8KN).profile;
        const size_t ints[] = {OFF(wm_fourier_t, n)};
        const spoil_t sp[] = {I_(wm_fourier_t, n, -1), I_(wm_fourier_t, n, 9)};
        nonfinite_every_field("fourier", &p, sizeof p, ints, 1, ck_fourier);
        spoil_fields("fourier", &p, sizeof p, sp, NINTS(sp), ck_fourier);
    }
    {
        wm_hunt_crossley_t p = {WM_R(2e6), WM_R(1.5), WM_R(1e6)};
        const spoil_t sp[] = {R_(wm_hunt_crossley_t, k, -1.0), R_(wm_hunt_crossley_t, n, 0.5),
                              R_(wm_hunt_crossley_t, lambda, -1.0)};
        nonfinite_every_field("hunt_crossley", &p, sizeof p, NULL, 0, ck_hc);
        spoil_fields("hunt_crossley", &p, sizeof p, sp, NINTS(sp), ck_hc);
    }
    {
        wm_circle_t p = {{WM_R(-0.05), WM_R(-0.08)}, WM_R(0.02)};
        const spoil_t sp[] = {R_(wm_circle_t, r, 0.0)};
        nonfinite_every_field("circle", &p, sizeof p, NULL, 0, ck_circle);
        spoil_fields("circle", &p, sizeof p, sp, NINTS(sp), ck_circle);
    }
    {
        wm_pd_t p = {WM_R(600.0), WM_R(40.0), WM_R(0.0)};
        const spoil_t sp[] = {R_(wm_pd_t, kp, -1.0), R_(wm_pd_t, kd, -1.0),
                              R_(wm_pd_t, tau_max, -1.0)};
        nonfinite_every_field("pd", &p, sizeof p, NULL, 0, ck_pd);
        spoil_fields("pd", &p, sizeof p, sp, NINTS(sp), ck_pd);
    }
    {
        wm_dc_motor_t p = wm_dc_motor_default();
        const spoil_t sp[] = {
            R_(wm_dc_motor_t, resistance, 0.0),   R_(wm_dc_motor_t, inductance, 0.0),
            R_(wm_dc_motor_t, ke, 0.0),           R_(wm_dc_motor_t, kt, -1.0),
            R_(wm_dc_motor_t, rotor_inertia, -1e-6), R_(wm_dc_motor_t, viscous, -1.0),
            R_(wm_dc_motor_t, coulomb, -1.0),     R_(wm_dc_motor_t, speed_eps, 0.0),
            R_(wm_dc_motor_t, v_supply, 0.0)};
        nonfinite_every_field("dc_motor", &p, sizeof p, NULL, 0, ck_motor);
        spoil_fields("dc_motor", &p, sizeof p, sp, NINTS(sp), ck_motor);
    }
    {
        wm_gear_t p = wm_gear_default();
        const spoil_t sp[] = {
            R_(wm_gear_t, ratio, 0.0),          R_(wm_gear_t, eff_forward, 0.0),
            R_(wm_gear_t, eff_forward, 1.01),   R_(wm_gear_t, eff_backward, 0.0),
            R_(wm_gear_t, eff_backward, 1.5),   R_(wm_gear_t, speed_eps, 0.0),
            R_(wm_gear_t, backlash, -0.01),     R_(wm_gear_t, stiffness, -1.0),
            R_(wm_gear_t, damping, -1.0)};
        nonfinite_every_field("gear", &p, sizeof p, NULL, 0, ck_gear);
        spoil_fields("gear", &p, sizeof p, sp, NINTS(sp), ck_gear);
    }
    {
        wm_ballscrew_t p = wm_ballscrew_default();
        const spoil_t sp[] = {
            R_(wm_ballscrew_t, lead, 0.0),          R_(wm_ballscrew_t, eff_forward, 0.0),
            R_(wm_ballscrew_t, eff_forward, 2.0),   R_(wm_ballscrew_t, eff_backward, -0.5),
            R_(wm_ballscrew_t, eff_backward, 1.1),  R_(wm_ballscrew_t, speed_eps, 0.0),
            R_(wm_ballscrew_t, screw_inertia, -1.0), R_(wm_ballscrew_t, carriage_mass, -1.0)};
        nonfinite_every_field("ballscrew", &p, sizeof p, NULL, 0, ck_screw);
        spoil_fields("ballscrew", &p, sizeof p, sp, NINTS(sp), ck_screw);
    }
    {
        wm_pi_t p = {WM_R(2.0), WM_R(10.0), WM_R(5.0)};
        const spoil_t sp[] = {R_(wm_pi_t, kp, -1.0), R_(wm_pi_t, ki, -1.0), R_(wm_pi_t, limit, -1.0)};
        nonfinite_every_field("pi", &p, sizeof p, NULL, 0, ck_pi);
        spoil_fields("pi", &p, sizeof p, sp, NINTS(sp), ck_pi);
    }
    {
        wm_platform_t pl = wm_platform_default();
        wm_servo_t p = pl.thigh_servo;
        const spoil_t sp[] = {
            R_(wm_servo_t, kp_position, -1.0), R_(wm_servo_t, velocity.kp, -1.0),
            R_(wm_servo_t, velocity.limit, -1.0), R_(wm_servo_t, current.ki, -1.0),
            R_(wm_servo_t, ke_ratio, -1.0)};
        nonfinite_every_field("servo", &p, sizeof p, NULL, 0, ck_servo);
        spoil_fields("servo", &p, sizeof p, sp, NINTS(sp), ck_servo);
    }
    {
        wm_reflex_t p = wm_reflex_default();
        const spoil_t sp[] = {R_(wm_reflex_t, s0, -0.1), R_(wm_reflex_t, s0_vas, -0.1),
                              R_(wm_reflex_t, s0_bal, -0.1), R_(wm_reflex_t, delay_long, -0.01),
                              R_(wm_reflex_t, delay_mid, -0.01), R_(wm_reflex_t, delay_short, -0.01),
                              I_(wm_reflex_t, trailing_mix, 2), I_(wm_reflex_t, lean_at_takeoff, 2)};
        const size_t ints[] = {OFF(wm_reflex_t, trailing_mix), OFF(wm_reflex_t, lean_at_takeoff)};
        nonfinite_every_field("reflex", &p, sizeof p, ints, 2, ck_reflex);
        spoil_fields("reflex", &p, sizeof p, sp, NINTS(sp), ck_reflex);
    }
    {
        wm_walkmech_t p = wm_walkmech_default();
        const size_t ints[] = {OFF(wm_walkmech_t, c2.n_stages), OFF(wm_walkmech_t, c2_printed),
                               OFF(wm_walkmech_t, contact_printed), OFF(wm_walkmech_t, cl_by_clock)};
        const spoil_t sp[] = {
            I_(wm_walkmech_t, c2.n_stages, 0),        R_(wm_walkmech_t, ground_hc.n, 0.5),
            R_(wm_walkmech_t, heel.r, 0.0),           R_(wm_walkmech_t, toe.r, 0.0),
            R_(wm_walkmech_t, c3_k, -1.0),            R_(wm_walkmech_t, c3_lever, 0.0),
            R_(wm_walkmech_t, cl_k, -1.0),            R_(wm_walkmech_t, cl_on, -0.1),
            R_(wm_walkmech_t, cl_off, 1.1),           R_(wm_walkmech_t, cl_on, 0.7),
            R_(wm_walkmech_t, ground_mu, -1.0),       R_(wm_walkmech_t, slider_back_outer, -0.04),
            R_(wm_walkmech_t, slider_front_inner, -0.05), R_(wm_walkmech_t, slider_front_outer, 0.02),
            R_(wm_walkmech_t, ground_k, -1.0),        R_(wm_walkmech_t, ground_l, -1.0),
            R_(wm_walkmech_t, ground_mu_coulomb, -1.0), R_(wm_walkmech_t, ground_v_eps, 0.0)};
        nonfinite_every_field("walkmech", &p, sizeof p, ints, NINTS(ints), ck_walkmech);
        spoil_fields("walkmech", &p, sizeof p, sp, NINTS(sp), ck_walkmech);
    }
}

static void test_checks_prosthesis(void)
{
    const wm_walkmech_leg_t wl = wm_walkmech_leg_default();
    {
        const size_t ints[] = {OFF(wm_leg_t, n)};
        const spoil_t sp[] = {I_(wm_leg_t, n, 0), I_(wm_leg_t, n, 5),
                              R_(wm_leg_t, seg[1].mass, 0.0), R_(wm_leg_t, seg[2].inertia, -1.0)};
        nonfinite_every_field("leg", &wl.leg, sizeof wl.leg, ints, 1, ck_leg);
        spoil_fields("leg", &wl.leg, sizeof wl.leg, sp, NINTS(sp), ck_leg);
    }
    {
        wm_limit_t p = wm_limit_preset_get(WM_LIMIT_SEED004_ANKLE);
        const size_t ints[] = {OFF(wm_limit_t, has_lo), OFF(wm_limit_t, has_hi)};
        const spoil_t sp[] = {R_(wm_limit_t, k, -1.0), R_(wm_limit_t, c, -1.0),
                              R_(wm_limit_t, lo, 1.0)};
        nonfinite_every_field("limit", &p, sizeof p, ints, 2, ck_limit);
        spoil_fields("limit", &p, sizeof p, sp, NINTS(sp), ck_limit);
    }
    {
        wm_r3r60_element_t p = wm_r3r60_stance_element(1);
        const size_t ints[] = {OFF(wm_r3r60_element_t, damp.passive_clamp)};
        const spoil_t sp[] = {R_(wm_r3r60_element_t, k, -1.0), R_(wm_r3r60_element_t, x0, 0.0),
                              R_(wm_r3r60_element_t, damp.v_eps, 0.0)};
        nonfinite_every_field("r3r60_element", &p, sizeof p, ints, 1, ck_r3r60_el);
        spoil_fields("r3r60_element", &p, sizeof p, sp, NINTS(sp), ck_r3r60_el);
    }
    {
        wm_r3r60_t p = wm_r3r60_default(0);
        const size_t ints[] = {OFF(wm_r3r60_t, stance.damp.passive_clamp),
                               OFF(wm_r3r60_t, swing.damp.passive_clamp)};
        const spoil_t sp[] = {R_(wm_r3r60_t, stance.k, -1.0), R_(wm_r3r60_t, swing.x0, 0.0),
                              R_(wm_r3r60_t, friction, -1.0)};
        nonfinite_every_field("r3r60", &p, sizeof p, ints, 2, ck_r3r60);
        spoil_fields("r3r60", &p, sizeof p, sp, NINTS(sp), ck_r3r60);
    }
    {
        wm_atk_t p = wm_atk_default(WM_ATK_SPRING_11KN);
        const size_t ints[] = {OFF(wm_atk_t, profile.n), OFF(wm_atk_t, assist.mode)};
        const spoil_t sp[] = {I_(wm_atk_t, profile.n, 9), R_(wm_atk_t, uniform.c, -1.0),
                              R_(wm_atk_t, assist.k, -1.0), R_(wm_atk_t, profile_v_eps, 0.0),
                              R_(wm_atk_t, assist.x0, 0.0), /* issue 9: x0 <= 0 */
                              R_(wm_atk_t, assist.x0, -0.01)};
        nonfinite_every_field("atk", &p, sizeof p, ints, 2, ck_atk);
        spoil_fields("atk", &p, sizeof p, sp, NINTS(sp), ck_atk);
    }
    {
        wm_gait_cost_weights p = {WM_R(1.0), WM_R(2.0), WM_R(0.1), WM_R(10.0), WM_R(0.5)};
        const spoil_t sp[] = {R_(wm_gait_cost_weights, alpha, -1.0),
                              R_(wm_gait_cost_weights, beta, -1.0),
                              R_(wm_gait_cost_weights, gamma, -1.0),
                              R_(wm_gait_cost_weights, delta, -1.0),
                              R_(wm_gait_cost_weights, epsilon, -1.0)};
        nonfinite_every_field("gait_cost_weights", &p, sizeof p, NULL, 0, ck_weights);
        spoil_fields("gait_cost_weights", &p, sizeof p, sp, NINTS(sp), ck_weights);
    }
    {
        wm_body_t p = {WM_R(3.0), WM_R(0.05), WM_R(0.2)};
        const spoil_t sp[] = {R_(wm_body_t, mass, -1.0), R_(wm_body_t, inertia, -1.0)};
        nonfinite_every_field("body", &p, sizeof p, NULL, 0, ck_body);
        spoil_fields("body", &p, sizeof p, sp, NINTS(sp), ck_body);
    }
    {
        const size_t ints[] = {
            OFF(wm_walkmech_leg_t, dev.c2.n_stages), OFF(wm_walkmech_leg_t, dev.c2_printed),
            OFF(wm_walkmech_leg_t, dev.contact_printed), OFF(wm_walkmech_leg_t, dev.cl_by_clock),
            OFF(wm_walkmech_leg_t, leg.n),
            OFF(wm_walkmech_leg_t, knee_stop.has_lo), OFF(wm_walkmech_leg_t, knee_stop.has_hi),
            OFF(wm_walkmech_leg_t, ankle_stop.has_lo), OFF(wm_walkmech_leg_t, ankle_stop.has_hi)};
        const spoil_t sp[] = {
            R_(wm_walkmech_leg_t, dev.cl_k, -1.0), R_(wm_walkmech_leg_t, leg.seg[0].mass, 0.0),
            R_(wm_walkmech_leg_t, knee_stop.k, -1.0), R_(wm_walkmech_leg_t, ankle_stop.c, -1.0),
            R_(wm_walkmech_leg_t, hip_pd.kp, -1.0), I_(wm_walkmech_leg_t, leg.n, 2),
            R_(wm_walkmech_leg_t, m_hip, -1.0), R_(wm_walkmech_leg_t, c2_rest, 0.0),
            R_(wm_walkmech_leg_t, rail_damping, 0.0), R_(wm_walkmech_leg_t, rail_stop_k, -1.0),
            R_(wm_walkmech_leg_t, stride_period, 0.0), R_(wm_walkmech_leg_t, sound_kz, -1.0),
            R_(wm_walkmech_leg_t, sound_cz, -1.0), R_(wm_walkmech_leg_t, sound_cx, -1.0)};
        /* issue 9: c2_top.x, c2_top.z and ground_z were not checked; the slots cover them */
        nonfinite_every_field("walkmech_leg", &wl, sizeof wl, ints, NINTS(ints), ck_wleg);
        spoil_fields("walkmech_leg", &wl, sizeof wl, sp, NINTS(sp), ck_wleg);
    }
}

static void test_checks_muscle_cmg(void)
{
    {
        wm_muscle_shape_t p = wm_muscle_shape_default();
        const spoil_t sp[] = {
            R_(wm_muscle_shape_t, w, 0.0),        R_(wm_muscle_shape_t, w, 1.0),
            R_(wm_muscle_shape_t, c, 0.0),        R_(wm_muscle_shape_t, N, 1.0),
            R_(wm_muscle_shape_t, K, 0.0),        R_(wm_muscle_shape_t, eps_ref, 0.0),
            R_(wm_muscle_shape_t, tau_act, 0.0),  R_(wm_muscle_shape_t, tau_deact, 0.0),
            R_(wm_muscle_shape_t, s_min, -0.1),   R_(wm_muscle_shape_t, s_min, 1.1),
            R_(wm_muscle_shape_t, a_min, 0.0),    R_(wm_muscle_shape_t, a_min, 1.1),
            /* the ranges in which the curves stay finite (found by fuzzing: K = 4.9e-324) */
            R_(wm_muscle_shape_t, w, 1e-4),       R_(wm_muscle_shape_t, c, -1e4),
            R_(wm_muscle_shape_t, N, 101.0),      R_(wm_muscle_shape_t, K, 1e-4),
            R_(wm_muscle_shape_t, K, 1e4),        R_(wm_muscle_shape_t, eps_ref, 1e-5),
            R_(wm_muscle_shape_t, eps_ref, 2.0),  R_(wm_muscle_shape_t, tau_act, 1e-5),
            R_(wm_muscle_shape_t, tau_deact, 1e-5), R_(wm_muscle_shape_t, tau_act, 11.0),
            R_(wm_muscle_shape_t, tau_deact, 11.0)};
        nonfinite_every_field("muscle_shape", &p, sizeof p, NULL, 0, ck_shape);
        spoil_fields("muscle_shape", &p, sizeof p, sp, NINTS(sp), ck_shape);
    }
    {
        wm_muscle_t p = *wm_muscle_params(WM_MUSCLE_SOL);
        const spoil_t sp[] = {R_(wm_muscle_t, f_max, 0.0), R_(wm_muscle_t, v_max, 0.0),
                              R_(wm_muscle_t, l_opt, 0.0), R_(wm_muscle_t, l_slack, 0.0),
                              R_(wm_muscle_t, ft_pct, -1.0), R_(wm_muscle_t, ft_pct, 101.0)};
        nonfinite_every_field("muscle", &p, sizeof p, NULL, 0, ck_muscle);
        spoil_fields("muscle", &p, sizeof p, sp, NINTS(sp), ck_muscle);
    }
    {
        /* GAS spans knee (variable) and ankle (variable); HAM has two constant arms */
        wm_muscle_geometry_t gas = *wm_muscle_geometry(WM_MUSCLE_GAS);
        wm_muscle_geometry_t ham = *wm_muscle_geometry(WM_MUSCLE_HAM);
        const size_t ints[] = {OFF(wm_muscle_geometry_t, joint[0].kind),
                               OFF(wm_muscle_geometry_t, joint[0].d),
                               OFF(wm_muscle_geometry_t, joint[1].kind),
                               OFF(wm_muscle_geometry_t, joint[1].d),
                               OFF(wm_muscle_geometry_t, joint[2].kind),
                               OFF(wm_muscle_geometry_t, joint[2].d)};
        const spoil_t sp_gas[] = {
            I_(wm_muscle_geometry_t, joint[1].d, 0),      R_(wm_muscle_geometry_t, joint[1].rho, 0.0),
            R_(wm_muscle_geometry_t, joint[1].r_max, 0.0), R_(wm_muscle_geometry_t, joint[1].r_min, 0.0),
            R_(wm_muscle_geometry_t, joint[1].r_min, 0.06), /* r_min > r_max */
            R_(wm_muscle_geometry_t, joint[2].phi_min, -0.1745), /* span below 1e-3 rad */
            I_(wm_muscle_geometry_t, joint[1].kind, 7)};
        const spoil_t sp_ham[] = {R_(wm_muscle_geometry_t, joint[0].r0, 0.0)};
        /* a joint the muscle does not span is not read: NaN there is allowed; every slot of a
           spanned joint is covered */
        wm_muscle_geometry_t g3 = gas;
        g3.joint[0] = gas.joint[1];
        nonfinite_every_field("geometry", &g3, sizeof g3, ints, NINTS(ints), ck_geometry);
        spoil_fields("geometry gas", &gas, sizeof gas, sp_gas, NINTS(sp_gas), ck_geometry);
        spoil_fields("geometry ham", &ham, sizeof ham, sp_ham, NINTS(sp_ham), ck_geometry);
    }
    {
        wm_metabolic_t p = wm_metabolic_default();
        const spoil_t sp[] = {R_(wm_metabolic_t, aerobic_factor, 0.0),
                              R_(wm_metabolic_t, max_st_shortening, -1.0),
                              R_(wm_metabolic_t, min_heat_rate, -1.0)};
        nonfinite_every_field("metabolic", &p, sizeof p, NULL, 0, ck_metabolic);
        spoil_fields("metabolic", &p, sizeof p, sp, NINTS(sp), ck_metabolic);
    }
    {
        wm_cmg_t p = wm_cmg_default();
        const spoil_t sp[] = {R_(wm_cmg_t, mass, 0.0), R_(wm_cmg_t, radius, 0.0),
                              R_(wm_cmg_t, thickness, -1.0), R_(wm_cmg_t, tau_max, 0.0),
                              R_(wm_cmg_t, rate_max, 0.0)};
        nonfinite_every_field("cmg", &p, sizeof p, NULL, 0, ck_cmg);
        spoil_fields("cmg", &p, sizeof p, sp, NINTS(sp), ck_cmg);
    }
    {
        wm_cmg_gains_t p = wm_cmg_gains_default();
        const spoil_t sp[] = {
            R_(wm_cmg_gains_t, kp, -1.0),   R_(wm_cmg_gains_t, ki, -1.0),
            R_(wm_cmg_gains_t, kp0, -1.0),  R_(wm_cmg_gains_t, kd0, -1.0),
            R_(wm_cmg_gains_t, kps, -1.0),  R_(wm_cmg_gains_t, kpe, -1.0), /* issue 9 */
            R_(wm_cmg_gains_t, kpa, -1.0),  R_(wm_cmg_gains_t, kpad, -1.0),
            R_(wm_cmg_gains_t, leg_clearance, 0.0), R_(wm_cmg_gains_t, delta_alpha, -0.1),
            R_(wm_cmg_gains_t, alpha_dot_max, 0.0), R_(wm_cmg_gains_t, cos_min, 0.0),
            R_(wm_cmg_gains_t, cos_min, 1.1)};
        nonfinite_every_field("cmg_gains", &p, sizeof p, NULL, 0, ck_gains);
        spoil_fields("cmg_gains", &p, sizeof p, sp, NINTS(sp), ck_gains);
    }
    {
        wm_trip_t p = wm_trip_default();
        const spoil_t sp[] = {R_(wm_trip_t, threshold, 0.0), R_(wm_trip_t, f_highpass, 90.0),
                              R_(wm_trip_t, fs, 100.0), /* low-pass 80 Hz above fs/2 */
                              R_(wm_trip_t, f_highpass, 0.0)};
        nonfinite_every_field("trip", &p, sizeof p, NULL, 0, ck_trip);
        spoil_fields("trip", &p, sizeof p, sp, NINTS(sp), ck_trip);
    }
    {
        wm_biquad_t p;
        const spoil_t sp[] = {R_(wm_biquad_t, a2, 1.0), R_(wm_biquad_t, a2, -1.5),
                              R_(wm_biquad_t, a1, 2.5)};
        CHECK_EQ_INT(wm_biquad_lowpass(WM_R(80.0), WM_R(1000.0), &p), WM_OK);
        nonfinite_every_field("biquad", &p, sizeof p, NULL, 0, ck_biquad);
        spoil_fields("biquad", &p, sizeof p, sp, NINTS(sp), ck_biquad);
        /* both designs are stable: poles inside the unit circle */
        CHECK_EQ_INT(wm_biquad_highpass(WM_R(10.0), WM_R(1000.0), &p), WM_OK);
        CHECK_EQ_INT(wm_biquad_check(&p), WM_OK);
    }
}

/* ---- defect 1: a stopped flywheel ---- */
static void test_cmg_stopped_flywheel(void)
{
    wm_cmg_t c = wm_cmg_default();
    wm_cmg_gains_t g = wm_cmg_gains_default();
    wm_cmg_pi_state s = {WM_R(0.0)};
    wm_cmg_fall_in in;
    wm_vec3 w = wm_vec3_make(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    wm_real u, gd = WM_R(0.5), dt = WM_R(1e-3);
    int i, finite = 1;
    SECTION("CMG with a stopped flywheel");
    c.omega = WM_R(0.0); /* spinning up: a valid state */
    CHECK_EQ_INT(wm_cmg_check(&c), WM_OK);
    /* D-13 would divide by I_ss Omega cos gamma = 0: only the walk term -w_z is left */
    CHECK_NEAR(wm_cmg_fall_rate_ref(&c, &g, WM_R(0.0), WM_R(-1.2), WM_R(0.0)), 0.0, 0.0);
    CHECK_NEAR(wm_cmg_fall_rate_ref(&c, &g, WM_R(3.0), WM_R(-1.2), WM_R(0.3)), -0.3, TOL(1e-15, 1e-7));
    /* FALL with alpha == alpha_ref_t, alpha_dot == 0: tau_APr = 0, rate reference 0, so the PI
       gives k_p (0 - gamma') = 20 * -0.5 = -10 N m (no feed-forward: H = 0) */
    in.alpha = g.alpha_ref_t;
    in.alpha_dot = WM_R(0.0);
    in.alpha_ref = WM_R(0.2);
    in.leg_length = WM_R(0.9);
    in.contra_stance = 0;
    in.stance = 0;
    u = wm_cmg_controller_step(&c, &g, &s, WM_CMG_FALL, WM_R(-1.2), gd, w, &in, dt);
    CHECK_NEAR(u, -10.0, TOL(1e-12, 1e-5));
    CHECK_NEAR(s.integral, -0.5e-3, TOL(1e-15, 1e-9)); /* dt (0 - 0.5) */
    for (i = 0; i < 100; ++i) {
        u = wm_cmg_controller_step(&c, &g, &s, WM_CMG_WALK_SWING, WM_R(-1.2), gd, w, NULL, dt);
        finite &= wm_isfinite(u) && wm_isfinite(s.integral);
    }
    c.omega = WM_R(2100.0); /* spun up again */
    u = wm_cmg_controller_step(&c, &g, &s, WM_CMG_FALL, WM_R(-1.2), gd, w, &in, dt);
    CHECK(finite && wm_isfinite(u) && wm_isfinite(s.integral));
    /* a NaN rate (sensor glitch) gives no torque and keeps the integral; a spoiled integral
       restarts from zero */
    s.integral = WM_R(0.25);
    CHECK_NEAR(wm_cmg_pi_step(&c, &g, &s, WM_R(1.0), WM_R(NAN), WM_R(0.0), dt), 0.0, 0.0);
    CHECK_NEAR(s.integral, 0.25, 0.0);
    s.integral = WM_R(NAN);
    u = wm_cmg_pi_step(&c, &g, &s, WM_R(0.5), WM_R(0.0), WM_R(0.0), dt);
    CHECK_NEAR(u, 10.0, TOL(1e-12, 1e-5)); /* k_p * 0.5, from a zeroed integral */
    CHECK_NEAR(s.integral, 0.5e-3, TOL(1e-15, 1e-9));
}

/* ---- defect 2: a variable moment arm with r_min == r_max ---- */
static void test_equal_arms(void)
{
    const wm_muscle_arm_t j = {WM_ARM_VARIABLE, WM_R(0.0), WM_R(0.05), WM_R(0.05), WM_R(0.3),
                               WM_R(1.2), WM_R(0.5), WM_R(0.7), -1};
    wm_muscle_geometry_t g;
    wm_muscle_t m = *wm_muscle_params(WM_MUSCLE_VAS);
    wm_real arm, phi[3] = {WM_R(0.0), WM_R(0.9), WM_R(0.0)}, arms[3];
    SECTION("variable arm with r_min == r_max");
    g.joint[0] = g.joint[2] = j;
    g.joint[0].kind = g.joint[2].kind = WM_ARM_NONE;
    g.joint[1] = j;
    CHECK_EQ_INT(wm_muscle_geometry_check(&g), WM_OK);
    /* the cosine arm with s = acos(1)/(...) = 0 is the constant arm r_max:
       dl = d rho r (phi - phi_ref) = -1 * 0.7 * 0.05 * (0.9 - 0.5) = -0.014 m, arm = 0.035 m */
    CHECK_NEAR(wm_muscle_arm_length(&j, WM_R(0.9), &arm), -0.014, TOL(1e-15, 1e-8));
    CHECK_NEAR(arm, 0.035, TOL(1e-15, 1e-8));
    CHECK_NEAR(wm_muscle_mtu_length(&m, &g, phi, arms), (double)m.l_slack + (double)m.l_opt - 0.014, TOL(1e-15, 1e-7));
    CHECK_NEAR(arms[1], 0.035, TOL(1e-15, 1e-8));
    /* and angles far outside any joint's range are clamped, never NaN */
    CHECK(wm_isfinite(wm_muscle_arm_length(&g.joint[1], WM_R(1e30), &arm)) && wm_isfinite(arm));
}

/* ---- defect 3 (rest): the periodic profile that does not close ---- */
static void test_periodic_profile(void)
{
    const wm_real t[3] = {WM_R(0.0), WM_R(0.5), WM_R(1.0)}, y[3] = {WM_R(1.0), WM_R(2.0), WM_R(1.5)};
    wm_profile_t p;
    SECTION("periodic profile must close");
    p.t = t;
    p.y = y;
    p.n = 3;
    p.mode = WM_PROFILE_CATMULL_ROM;
    p.periodic = 1;
    CHECK_EQ_INT(wm_profile_check(&p), WM_EDOMAIN); /* y[2] = 1.5 != y[0] = 1 */
    p.periodic = 0;
    CHECK_EQ_INT(wm_profile_check(&p), WM_OK);
}

/* ---- defect 4: float event location finer than float spacing (the README's example) ---- */
static wm_status rhs_fall(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[1];
    dy[1] = WM_R(-9.81);
    return WM_OK;
}
static wm_real guard_height(wm_real t, const wm_real *y, void *ctx)
{
    (void)t;
    (void)ctx;
    return y[0];
}

static void test_event_tolerance(void)
{
    wm_real y[2] = {WM_R(1.0), WM_R(0.0)}, work[WM_RK4_WORK_LEN(2)], t_hit = WM_R(0.0), ye[2];
    wm_rk4 s = wm_rk4_make(2, rhs_fall, NULL, work);
    wm_status st;
    SECTION("event tolerance finer than the build's spacing");
    st = wm_rk4_integrate(&s, WM_R(0.0), WM_R(2.0), WM_R(0.01), y, NULL, guard_height, WM_R(1e-12),
                          &t_hit);
    CHECK_EQ_INT(st, WM_EVENT);
    CHECK_NEAR(t_hit, 0.45152364098573, TOL(1e-11, 1e-6)); /* sqrt(2 / 9.81) */
    /* wm_rk4_locate alone, the step holding the root */
    y[0] = WM_R(1.0);
    y[1] = WM_R(0.0);
    CHECK_EQ_INT(wm_rk4_locate(&s, WM_R(0.0), WM_R(0.5), y, guard_height, WM_R(1e-30), &t_hit, ye),
                 WM_OK);
    CHECK_NEAR(t_hit, 0.45152364098573, TOL(1e-11, 1e-6));
}

/* ---- defect 5: time that does not drift ---- */
static wm_status rhs_one(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    dy[0] = WM_R(1.0);
    return WM_OK;
}

typedef struct {
    wm_real prev, dmin, dmax;
    long steps;
} incr_t;

static int observe_increments(wm_real t, const wm_real *y, void *ctx)
{
    incr_t *c = (incr_t *)ctx;
    (void)t;
    if (c->steps > 0) {
        wm_real d = y[0] - c->prev;
        if (c->steps == 1 || d < c->dmin) c->dmin = d;
        if (c->steps == 1 || d > c->dmax) c->dmax = d;
    }
    c->prev = y[0];
    ++c->steps;
    return 0;
}

typedef struct {
    wm_real last_t;
    int monotone;
} clock_ctx;

static wm_status rhs_clock(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    clock_ctx *c = (clock_ctx *)ctx;
    (void)y;
    if (t < c->last_t) c->monotone = 0;
    c->last_t = t;
    dy[0] = WM_R(1.0);
    return WM_OK;
}

static void test_time(void)
{
    wm_real y[1], work[WM_RK4_WORK_LEN(1)], t_end;
    incr_t inc;
    long i, n, bad = 0;
    wm_time t;
    clock_ctx cc;
    wm_rk4 s;
    SECTION("steps keep their length far from t = 0");
    /* from t = 600 s with h = 1e-5 s: in float, 600 + 1e-5 rounds to 600 (spacing 6.1e-5), so
       steps computed as t0 + k h had zero length or 6 h; with y' = 1 each step must add h */
    inc.prev = inc.dmin = inc.dmax = WM_R(0.0);
    inc.steps = 0;
    s = wm_rk4_make(1, rhs_one, &inc, work);
    y[0] = WM_R(0.0);
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(600.0), WM_R(600.01), WM_R(1e-5), y, observe_increments,
                                  NULL, WM_R(0.0), &t_end),
                 WM_OK);
    CHECK(inc.steps >= 1001);
    CHECK_REL(inc.dmax, 1e-5, 1e-3);
    /* every step is h except the last, which lands on t1 (at least the merge fraction of h) */
    CHECK((double)inc.dmin >= 1e-5 * 1e-3 * 0.999);
    /* 1001 float additions of 1e-5 to y: rounding of y itself, 4e-8 in float */
    CHECK_NEAR(y[0], (double)(WM_R(600.01) - WM_R(600.0)), TOL(1e-12, 1e-7));

    SECTION("one step per call from t = 512 s (the stride's pattern) with a wm_time clock");
    t = wm_time_make(WM_R(512.0));
    y[0] = WM_R(0.0);
    s = wm_rk4_make(1, rhs_one, NULL, work);
    for (i = 0; i < 1000; ++i)
        if (wm_rk4_advance(&s, &t, WM_R(2e-5), WM_R(2e-5), y, NULL, NULL, 0, WM_R(0.0), NULL) != WM_OK)
            ++bad;
    CHECK_EQ_INT(bad, 0);
    CHECK_NEAR((double)t.hi + (double)t.lo, 512.0 + 1000.0 * (double)WM_R(2e-5), 1e-9);
    CHECK_NEAR(y[0], 0.02, TOL(1e-12, 1e-6));

    SECTION("a 1 kHz loop past 10 h of simulated time");
    /* 36,000,001 calls of h = 1 ms: in float, t + 1e-3 == t once t passes 2^15 s (9.1 h), so a
       plain float clock stalls; the compensated clock keeps counting. Each call must integrate
       exactly one step (y' = 1 from y = 0 gives y = h), the times the right-hand side sees never
       run backwards, and the clock ends at N h. */
    n = 36000001L;
    t = wm_time_make(WM_R(0.0));
    cc.last_t = WM_R(0.0);
    cc.monotone = 1;
    s = wm_rk4_make(1, rhs_clock, &cc, work);
    bad = 0;
    for (i = 0; i < n; ++i) {
        y[0] = WM_R(0.0);
        if (wm_rk4_advance(&s, &t, WM_R(1e-3), WM_R(1e-3), y, NULL, NULL, 0, WM_R(0.0), NULL) !=
                WM_OK ||
            fabs((double)y[0] - (double)WM_R(1e-3)) > 1e-6 * (double)WM_R(1e-3))
            ++bad;
    }
    CHECK_EQ_INT(bad, 0);
    CHECK(cc.monotone);
    /* the exact sum of n float steps is n * fl(1e-3); the pair holds it to the roundings of
       its low part: 9 us after 36e6 float additions (2.5e-10 relative), 0 in double */
    CHECK_NEAR((double)t.hi + (double)t.lo, (double)n * (double)WM_R(1e-3), TOL(1e-9, 5e-5));
    CHECK_NEAR(wm_time_value(t), (double)n * (double)WM_R(1e-3), TOL(1e-9, 4e-3));
    CHECK((double)wm_time_value(t) > 36000.0 - 0.01);
    CHECK_NEAR(wm_time_diff(t, wm_time_make(WM_R(36000.0))), (double)n * (double)WM_R(1e-3) - 36000.0,
               TOL(1e-9, 5e-5));
}

/* ---- defect 6: tiny positive parameters ---- */
static void test_tiny_parameters(void)
{
    const wm_real tiny = RTOL(4.9e-324, 1.4e-45); /* the smallest denormal of the build */
    wm_body_t b = {WM_R(3.0), tiny, WM_R(0.2)};
    wm_real omega = WM_R(1.0), cot = WM_R(1.0), y[8], hs[2], to[2];
    wm_fourier_t f;
    wm_stribeck_t sp = {WM_R(1.0), WM_R(1.5), RTOL(1e-160, 1e-38), WM_R(0.1), WM_R(1e-3)};
    wm_muscle_t m = *wm_muscle_params(WM_MUSCLE_SOL);
    wm_muscle_shape_t sh = wm_muscle_shape_default();
    wm_muscle_rate r;
    wm_gait_timing tm;
    wm_force fr;
    int i;
    SECTION("tiny parameters give a status, never Inf with WM_OK");
    CHECK_EQ_INT(wm_body_check(&b), WM_OK);
    CHECK_EQ_INT(wm_pendulum_frequency(&b, WM_R(9.81), &omega), WM_ERANGE);
    CHECK_NEAR(omega, 0.0, 0.0);
    CHECK_EQ_INT(wm_gait_cost_of_transport(WM_R(100.0), tiny, WM_R(10.0), WM_R(0.0), &cot), WM_ERANGE);
    for (i = 0; i < 8; ++i) y[i] = WM_R(i);
    CHECK_EQ_INT(wm_fourier_fit(y, 8, tiny, 2, &f), WM_ERANGE);
    CHECK_EQ_INT(wm_stribeck_check(&sp), WM_OK);
    fr = wm_friction_stribeck(&sp, sp.v_s); /* u = 1: the steepest part of the curve */
    CHECK(!isnan((double)fr.f) && !isnan((double)fr.df_dv));
    fr = wm_friction_stribeck(&sp, WM_R(1.0)); /* u = 1e160: the exponential underflows */
    CHECK(wm_isfinite(fr.f) && wm_isfinite(fr.df_dv));
    CHECK_NEAR(fr.f, 1.0 * (1.0 / sqrt(1.0 + 1e-6)) + 0.1, TOL(1e-12, 1e-6)); /* f_c sgn + c v */
    m.l_slack = RTOL(1e-300, 1e-37);
    CHECK_EQ_INT(wm_muscle_check(&m), WM_OK);
    CHECK_EQ_INT(wm_muscle_derivative(&m, &sh, WM_R(0.1), WM_R(0.04), WM_R(0.5), &r), WM_ERANGE);
    CHECK_NEAR(r.f_mtu, 0.0, 0.0);
    hs[0] = RTOL(-1e308, -3e38);
    hs[1] = RTOL(1e308, 3e38);
    to[0] = WM_R(0.0);
    to[1] = hs[1];
    CHECK_EQ_INT(wm_gait_timing_compute(hs, 2, to, 2, NULL, 0, NULL, 0, &tm), WM_ERANGE);
}

/* ---- defect 7: NULL pointers and unchecked counts ---- */
static void wl_input(void *ctx, wm_real t, wm_real *thigh, wm_real *rate, wm_vec2 *f)
{
    (void)ctx;
    (void)t;
    *thigh = WM_R(0.2);
    *rate = WM_R(0.0);
    *f = wm_vec2_make(WM_R(0.0), WM_R(600.0));
}

static void test_null_and_counts(void)
{
    wm_walkmech_leg_t m = wm_walkmech_leg_default();
    wm_walkmech_sim sim;
    wm_real y[WM_WL_N], dy[WM_WL_N], x[4] = {WM_R(1.0), WM_R(3.0), WM_R(2.0), WM_R(0.5)};
    int i;
    SECTION("WalkMECH leg evaluation with NULL and a bad segment count");
    memset(&sim, 0, sizeof sim);
    for (i = 0; i < WM_WL_N; ++i) y[i] = WM_R(0.0);
    y[WM_WL_Z] = WM_R(0.95);
    sim.model = &m;
    sim.input = wl_input;
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_OK);
    CHECK_EQ_INT(wm_walkmech_leg_eval(NULL, WM_R(0.0), y, dy, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), NULL, dy, NULL), WM_EINVAL);
    CHECK_EQ_INT(wm_walkmech_leg_rhs(WM_R(0.0), y, dy, NULL), WM_EINVAL);
    sim.input = NULL;
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_EINVAL);
    sim.input = wl_input;
    sim.model = NULL;
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_EINVAL);
    sim.model = NULL; /* the energy and the mode switch of a sim without its model: 0 */
    CHECK_NEAR(wm_walkmech_leg_energy(&sim, y), 0.0, 0.0);
    CHECK_NEAR(wm_walkmech_leg_update_mode(&sim, WM_R(0.0), y), 0.0, 0.0);
    CHECK_NEAR(wm_walkmech_leg_energy(NULL, y), 0.0, 0.0);
    sim.model = &m;
    CHECK(wm_walkmech_leg_energy(&sim, y) != 0); /* with it: the leg's (gravity at least) */
    m.leg.n = 4; /* the state has room for three segments */
    CHECK_EQ_INT(wm_walkmech_leg_eval(&sim, WM_R(0.0), y, dy, NULL), WM_EDOMAIN);
    m.leg.n = 3;
    SECTION("index ranges that end at INT_MAX or are empty");
    CHECK_NEAR(wm_gait_peak(x, 0, 3), 3.0, 0.0);
    CHECK_NEAR(wm_gait_peak(x, 2, 1), 0.0, 0.0);  /* empty range: 0 */
    CHECK_NEAR(wm_gait_peak(NULL, 0, 3), 0.0, 0.0);
    CHECK_EQ_INT(wm_gait_zeni_heel_strike(x, x + 0, 1, 1), 1);
    CHECK_EQ_INT(wm_gait_zeni_toe_off(x, NULL, 0, 3), -1);
    {
        /* an unchecked count past the arrays is clamped by the law, not followed */
        wm_fourier_t f = wm_atk_default(WM_ATK_SPRING_8KN).profile;
        wm_progressive_t c = wm_walkmech_default().c2;
        wm_leg_t leg = m.leg;
        wm_hip_t hip;
        wm_real d1, d2, v8, q[4] = {WM_R(0.1), WM_R(0.0), WM_R(0.2), WM_R(0.0)};
        f.n = WM_FOURIER_MAX_TERMS;
        v8 = wm_fourier_eval(&f, WM_R(0.3), &d1, &d2);
        f.n = INT_MAX;
        CHECK_NEAR(wm_fourier_eval(&f, WM_R(0.3), &d1, &d2), v8, 0.0);
        c.n_stages = INT_MAX;
        CHECK(wm_isfinite(wm_spring_progressive(&c, WM_R(0.05)).f));
        CHECK(wm_isfinite(wm_spring_progressive_printed(&c, WM_R(0.05)).f));
        hip.p = hip.v = hip.a = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        leg.n = INT_MAX;
        CHECK(wm_isfinite(wm_leg_point(&leg, &hip, q, NULL, INT_MAX, hip.p, NULL).z));
    }
}

/* ---- defect 8: the trip detector after a glitch ---- */
static void test_trip_glitch(void)
{
    wm_trip_t p = wm_trip_default();
    wm_trip_filters f;
    wm_trip_state s;
    int i, fired = 0, fired_at = -1;
    SECTION("one NaN sample does not disable the trip detector");
    CHECK_EQ_INT(wm_trip_init(&p, &f, &s), WM_OK);
    CHECK_EQ_INT(wm_trip_step(&p, &f, &s, WM_R(NAN), WM_R(0.0)), 0);
    CHECK_EQ_INT(wm_trip_step(&p, &f, &s, WM_R(0.0), WM_R(INFINITY)), 0);
    CHECK_EQ_INT(s.rejected, 2);
    CHECK(wm_isfinite(s.hp[0].z1) && wm_isfinite(s.lp[1].z2));
    for (i = 0; i < 600; ++i) {
        wm_real a = i == 500 ? WM_R(1e5) : WM_R(0.0); /* the spike 500 samples later */
        if (wm_trip_step(&p, &f, &s, a, WM_R(0.0))) {
            ++fired;
            fired_at = i;
        }
    }
    CHECK_EQ_INT(fired, 1);
    CHECK(fired_at >= 500 && fired_at <= 502);
    SECTION("a finite spike that overflows the filters restarts them");
    CHECK_EQ_INT(wm_trip_init(&p, &f, &s), WM_OK);
    CHECK_EQ_INT(wm_trip_step(&p, &f, &s, RTOL(1.7e308, 3.4e38), RTOL(-1.7e308, -3.4e38)), 1);
    for (i = 0; i < 10; ++i) (void)wm_trip_step(&p, &f, &s, RTOL(1.7e308, 3.4e38), WM_R(0.0));
    CHECK(s.rejected >= 1); /* the filters overflowed and restarted */
    (void)wm_trip_step(&p, &f, &s, WM_R(0.0), WM_R(0.0));
    CHECK(wm_isfinite(s.magnitude) && wm_isfinite(s.hp[0].z1) && wm_isfinite(s.lp[0].z1));
}

/* ---- defect 9: events that a step hides ---- */
static wm_status rhs_zero(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)y;
    (void)ctx;
    dy[0] = WM_R(0.0);
    return WM_OK;
}
static wm_real g_freq_;
static wm_real guard_cos(wm_real t, const wm_real *y, void *ctx)
{
    (void)y;
    (void)ctx;
    return wm_cos(WM_R(2.0) * WM_PI * g_freq_ * t); /* roots at (2k + 1) / (4 f) */
}

static void test_hidden_events(void)
{
    const double freqs[3] = {10.0, 50.0, 1000.0};
    wm_real y[1] = {WM_R(0.0)}, work[WM_RK4_WORK_LEN(1)], t_hit;
    wm_guard_fn g[1] = {guard_cos};
    int k, which;
    SECTION("guards sampled inside the step find the first of several crossings");
    for (k = 0; k < 3; ++k) {
        wm_rk4 s = wm_rk4_make(1, rhs_zero, NULL, work);
        wm_status st;
        g_freq_ = (wm_real)freqs[k];
        /* 10 Hz: two roots in the step [0, 0.1] (0.025, 0.075), which cancel at its ends */
        st = wm_rk4_integrate_guards(&s, WM_R(0.0), WM_R(0.1), WM_R(0.1), y, NULL, g, 1, WM_R(1e-9),
                                     &t_hit, &which);
        if (k == 0) CHECK_EQ_INT(st, WM_OK); /* the documented limit of end-point sampling */
        /* roots 1/(2f) apart: samples closer than that (here 4 per half period) see the first */
        s.guard_samples = (int)(0.1 * 2.0 * freqs[k] * 4.0);
        y[0] = WM_R(0.0);
        st = wm_rk4_integrate_guards(&s, WM_R(0.0), WM_R(0.1), WM_R(0.1), y, NULL, g, 1, WM_R(1e-9),
                                     &t_hit, &which);
        CHECK_EQ_INT(st, WM_EVENT);
        CHECK_EQ_INT(which, 0);
        CHECK_NEAR(t_hit, 0.25 / freqs[k], TOL(1e-8, 1e-6));
    }
    {
        wm_rk4 s = wm_rk4_make(1, rhs_zero, NULL, work);
        s.guard_samples = WM_RK4_MAX_GUARD_SAMPLES + 1;
        CHECK_EQ_INT(wm_rk4_integrate_guards(&s, WM_R(0.0), WM_R(0.1), WM_R(0.1), y, NULL, g, 1,
                                             WM_R(1e-9), &t_hit, &which),
                     WM_EDOMAIN);
    }
    SECTION("the WalkMECH slider guard changes sign at a latched bound");
    {
        wm_walkmech_leg_t m = wm_walkmech_leg_default();
        wm_walkmech_sim sim;
        const wm_guard_fn *guards;
        wm_real ys[WM_WL_N], gl, gh;
        int n = wm_walkmech_leg_guards(&guards), i;
        CHECK_EQ_INT(n, 9);
        memset(&sim, 0, sizeof sim);
        sim.model = &m;
        sim.input = wl_input;
        sim.mode.slider.back_inner = 1; /* the back latch: the front bound is back_inner */
        for (i = 0; i < WM_WL_N; ++i) ys[i] = WM_R(0.0);
        ys[WM_WL_SLIDER] = m.dev.slider_back_inner - WM_R(1e-3);
        gl = guards[4](WM_R(0.0), ys, &sim);
        ys[WM_WL_SLIDER] = m.dev.slider_back_inner + WM_R(1e-3);
        gh = guards[4](WM_R(0.0), ys, &sim);
        CHECK(gl * gh < WM_R(0.0)); /* a simple root: (u - bi)^2 once made it touch zero only */
        /* the ankle guard with a stop at 0 (C3's onset there too) */
        m.ankle_stop.lo = WM_R(0.0);
        ys[WM_WL_FOOT] = WM_R(-1e-3);
        gl = guards[3](WM_R(0.0), ys, &sim);
        ys[WM_WL_FOOT] = WM_R(1e-3);
        gh = guards[3](WM_R(0.0), ys, &sim);
        CHECK(gl * gh < WM_R(0.0));
    }
}

/* ---- defect 10: the float uniform never returns 1 ---- */
static void test_rng_top(void)
{
    wm_rng r;
    wm_real u;
    SECTION("wm_rng_uniform stays inside (0, 1) at the generator's largest output");
    r.state = 1584200935ul; /* its xorshift32 successor is 0xFFFFFFFF, the largest output */
    u = wm_rng_uniform(&r);
    CHECK_EQ_INT(r.state == 0xFFFFFFFFul, 1);
    CHECK(u < WM_R(1.0) && u > WM_R(0.0));
    CHECK_NEAR(u, TOL(1.0 - 0.5 / 16777216.0, 1.0 - 0.5 / 8388608.0), 0.0);
}

/* ---- defect 11: an RK4 step in place keeps the state on failure ---- */
static wm_status rhs_huge(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[0] * RTOL(1e300, 1e38);
    return WM_OK;
}

static void test_step_in_place(void)
{
    wm_real y[1] = {WM_R(1e10)}, work[WM_RK4_WORK_LEN(1)];
    wm_rk4 s = wm_rk4_make(1, rhs_huge, NULL, work);
    SECTION("wm_rk4_step in place keeps the state when the step overflows");
    CHECK_EQ_INT(wm_rk4_step(&s, WM_R(0.0), WM_R(1.0), y, y), WM_ENONFINITE);
    CHECK_NEAR(y[0], 1e10, 0.0);
}

/* ---- defect 12: Umberger's model against OpenSim's published-fit test ---- */
/* OpenSim's testMuscleMetabolicsProbes compares its Umberger2010 probe with polynomials fitted
   to Umberger et al. (2003) Fig. 1 (total energy rate, W/kg, at full activation and l_opt,
   S = 1), within 1 W/kg, for a soleus (F_max 3127 N, l_opt 0.055 m, A_rel 0.18, B_rel 2.16 so
   v_max = 12 l_opt/s, 80 % slow fibres, mass 0.805 kg) and a rectus femoris (1118 N, 0.084 m,
   0.36, 4.32, 35 % slow, 0.4275 kg). The force at v = v_CE/v_max is the Umberger muscle's
   A_rel (1 + v)/(A_rel - v). The polynomials are copied here as published data. */
static double umb_fit_sol(double v)
{
    if (v >= -0.4)
        return ((((-54693.72433 * v - 73876.93352) * v - 41460.1508) * v - 13203.6807) * v -
                2682.925993) * v + 51.39363659;
    return ((-187.6077328 * v - 553.9650747) * v - 194.9721769) * v + 332.9105995;
}
static double umb_fit_rf(double v)
{
    if (v >= -0.4)
        return (((-10181.27442 * v - 13652.40864) * v - 8368.687834) * v - 2747.369194) * v +
               109.028979;
    return ((-404.1161485 * v - 1267.967225) * v - 744.3435788) * v + 362.7505521;
}

static double umb_rate(const wm_metabolic_t *o, double fmax, double lopt, double arel,
                       double brel, double slow, double mass, double v)
{
    wm_muscle_t m;
    wm_muscle_rate r;
    wm_metabolic e;
    double force = arel * (1.0 + v) / (arel - v);
    m.f_max = (wm_real)fmax;
    m.v_max = (wm_real)(brel / arel);
    m.l_opt = (wm_real)lopt;
    m.l_slack = WM_R(0.1);
    m.ft_pct = (wm_real)(100.0 * (1.0 - slow));
    memset(&r, 0, sizeof r);
    r.v = (wm_real)v;
    r.l = WM_R(1.0);
    r.f_l = WM_R(1.0);
    r.f_ce = (wm_real)(force * fmax);
    e = wm_muscle_metabolic_rate_with(o, &m, WM_R(1.0), WM_R(1.0), &r);
    /* heat per kg of our mass formula, work per kg of the test's provided mass */
    return ((double)e.total - (double)e.w_ce) / (double)wm_muscle_mass(&m) + (double)e.w_ce / mass;
}

static void test_umberger_published(void)
{
    wm_metabolic_t o = wm_metabolic_default(), seed = wm_metabolic_seed();
    double worst = 0.0, seed_gap;
    int i;
    SECTION("Umberger metabolics against OpenSim's published-fit test");
    o.aerobic_factor = seed.aerobic_factor = WM_R(1.0);
    for (i = 0; i <= 20; ++i) {
        double v = -(double)i / 20.0;
        double es = umb_rate(&o, 3127.0, 0.055, 0.18, 2.16, 0.8, 0.805, v) - umb_fit_sol(v);
        double er = umb_rate(&o, 1118.0, 0.084, 0.36, 4.32, 0.35, 0.4275, v) - umb_fit_rf(v);
        if (fabs(es) > worst) worst = fabs(es);
        if (fabs(er) > worst) worst = fabs(er);
    }
    CHECK(worst < 1.0); /* OpenSim's own tolerance; 0.83 W/kg by hand */
    /* Timmers' variant has no cap: at v = -v_max the slow fibres' heat is 100/4.8 * 12 =
       250 W/kg instead of 100, 0.8 * 150 = 120 W/kg more in the soleus */
    seed_gap = umb_rate(&seed, 3127.0, 0.055, 0.18, 2.16, 0.8, 0.805, -1.0) -
               umb_rate(&o, 3127.0, 0.055, 0.18, 2.16, 0.8, 0.805, -1.0);
    CHECK_NEAR(seed_gap, 120.0, TOL(1e-9, 1e-3));
    /* the floor: a nearly silent muscle still liberates 1 W/kg of heat */
    {
        wm_muscle_rate r;
        const wm_muscle_t *m = wm_muscle_params(WM_MUSCLE_SOL);
        wm_metabolic e;
        memset(&r, 0, sizeof r);
        r.l = WM_R(1.0);
        r.f_l = WM_R(1.0);
        e = wm_muscle_metabolic_rate(m, WM_R(0.0), WM_R(0.0), &r);
        CHECK_NEAR(e.total, 1.0 * (double)wm_muscle_mass(m), TOL(1e-12, 1e-6));
        CHECK_NEAR(e.h_am + e.h_sl, 0.0, 0.0);
    }
}

/* ---- promise breaks of the second adversarial run ---- */
/* Family 1: tiny (and huge) positive parameters that pass a check must not give Inf or NaN
   to a law, and where a law cannot be bounded the check refuses them. */
static void test_tiny_parameters_2(void)
{
    const wm_real tiny = RTOL(4.9e-324, 1.4e-45);
    wm_ballscrew_t b = wm_ballscrew_default();
    wm_gear_t g = wm_gear_default();
    wm_dc_motor_t m = wm_dc_motor_default();
    wm_coulomb_viscous_t cv = wm_r3r60_swing_element(0).damp;
    wm_stribeck_t sp = {WM_R(1.0), WM_R(1.5), WM_R(0.01), WM_R(0.1), WM_R(1e-3)};
    wm_atk_t atk = wm_atk_default(WM_ATK_SPRING_8KN);
    wm_walkmech_t wk = wm_walkmech_default();
    wm_biped_t bp = wm_biped_default();
    const wm_real tk[3] = {WM_R(0.0), tiny, WM_R(1.0)}, yk[3] = {WM_R(0.0), WM_R(1.0), WM_R(2.0)};
    wm_profile_t prof = wm_profile_make(tk, yk, 3);
    const wm_real ref[1] = {WM_R(1.0)}, cur[1] = {WM_R(0.0)}, rng[1] = {tiny};
    wm_real yd, ydd;
    SECTION("a transmission's lead, ratio and efficiencies within computable bounds");
    b.lead = tiny; /* 2 pi / lead overflows */
    CHECK_EQ_INT(wm_ballscrew_check(&b), WM_EDOMAIN);
    b.lead = RTOL(1e300, 1e38); /* the ratio underflows */
    CHECK_EQ_INT(wm_ballscrew_check(&b), WM_EDOMAIN);
    b = wm_ballscrew_default();
    b.eff_backward = tiny; /* 1 / eta_b overflows */
    CHECK_EQ_INT(wm_ballscrew_check(&b), WM_EDOMAIN);
    b.eff_backward = WM_R(1e-3); /* the smallest efficiency: every output finite */
    CHECK_EQ_INT(wm_ballscrew_check(&b), WM_OK);
    CHECK(wm_isfinite(wm_ballscrew_force(&b, WM_R(-1e3), WM_R(1.0)).f));
    CHECK(wm_isfinite(wm_ballscrew_torque(&b, WM_R(1e6), WM_R(-1.0)).df_dv));
    g.ratio = tiny; /* the inverse's gain squared underflows: 0 / 0 */
    CHECK_EQ_INT(wm_gear_check(&g), WM_EDOMAIN);
    g.ratio = RTOL(1e300, 1e38);
    CHECK_EQ_INT(wm_gear_check(&g), WM_EDOMAIN);
    g = wm_gear_default();
    g.eff_forward = tiny;
    CHECK_EQ_INT(wm_gear_check(&g), WM_EDOMAIN);
    g.eff_forward = WM_R(1e-3);
    g.ratio = WM_R(1e-6);
    CHECK_EQ_INT(wm_gear_check(&g), WM_OK);
    CHECK(!isnan((double)wm_gear_input_torque(&g, WM_R(1e6), WM_R(1e3)).df_dv));
    SECTION("a motor's inductance and the regularisation widths within computable bounds");
    m.inductance = tiny; /* 1 / L overflows */
    CHECK_EQ_INT(wm_dc_motor_check(&m), WM_EDOMAIN);
    m = wm_dc_motor_default();
    m.speed_eps = tiny; /* the sign's slope 1 / eps overflows */
    CHECK_EQ_INT(wm_dc_motor_check(&m), WM_EDOMAIN);
    m = wm_dc_motor_default();
    m.coulomb = WM_R(0.0);
    m.speed_eps = WM_R(1e-12); /* the smallest width: the friction's slope 0, not 0 * Inf */
    CHECK_EQ_INT(wm_dc_motor_check(&m), WM_OK);
    CHECK_NEAR(wm_dc_motor_eval(&m, WM_R(1.0), WM_R(0.0), WM_R(0.0)).dtorque_domega, 0.0, 0.0);
    cv.v_eps = tiny;
    CHECK_EQ_INT(wm_coulomb_viscous_check(&cv), WM_EDOMAIN);
    sp.v_eps = tiny;
    CHECK_EQ_INT(wm_stribeck_check(&sp), WM_EDOMAIN);
    atk.profile_v_eps = tiny; /* the friction profile's width */
    CHECK_EQ_INT(wm_atk_check(&atk), WM_EDOMAIN);
    wk.ground_v_eps = tiny;
    CHECK_EQ_INT(wm_walkmech_check(&wk), WM_EDOMAIN);
    bp.v_eps = tiny;
    CHECK_EQ_INT(wm_biped_check(&bp), WM_EDOMAIN);
    g = wm_gear_default();
    g.speed_eps = tiny;
    CHECK_EQ_INT(wm_gear_check(&g), WM_EDOMAIN);
    SECTION("keyframes a denormal apart, a cost's tiny range");
    CHECK_EQ_INT(wm_profile_check(&prof), WM_EDOMAIN);
    prof.mode = WM_PROFILE_SMOOTHSTEP;
    CHECK_EQ_INT(wm_profile_check(&prof), WM_EDOMAIN);
    {
        const wm_real t2[2] = {WM_R(0.0), WM_R(1e-12)}; /* a short gap that is fine */
        wm_profile_t p2 = wm_profile_make(t2, yk, 2);
        p2.mode = WM_PROFILE_SMOOTHSTEP;
        CHECK_EQ_INT(wm_profile_check(&p2), WM_OK);
        (void)wm_profile_eval(&p2, WM_R(0.5e-12), &yd, &ydd);
        CHECK(!isnan((double)yd) && !isnan((double)ydd));
    }
    CHECK_NEAR(wm_gait_tracking_cost(ref, cur, rng, 1), -1.0, 0.0);
}

/* Family 2: a malformed structure answers with a status before any dynamics. */
static wm_biped_work g_bw_;
static void test_malformed_structure(void)
{
    wm_mb_body_t body[2];
    wm_mb_t m = wm_mb_default();
    wm_mb_frame kin[WM_MB_FRAMES(2)];
    wm_real q[2] = {WM_R(0.1), WM_R(0.2)}, qdd[2] = {WM_R(0.0), WM_R(0.0)}, Q[2];
    wm_real work[WM_MB_FD_WORK_LEN(2)];
    wm_biped_t bp = wm_biped_default();
    wm_biped_sim s;
    wm_real y[WM_BIPED_STATES], dy[WM_BIPED_STATES];
    int i;
    SECTION("a multibody body that is its own parent, or a later body's child");
    for (i = 0; i < 2; ++i) {
        body[i].parent = i - 1;
        body[i].joint = wm_vec2_make(WM_R(0.0), i ? WM_R(-0.4) : WM_R(0.0));
        body[i].mass = WM_R(3.0);
        body[i].inertia = WM_R(0.05);
        body[i].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
    }
    m.n = 2;
    m.body = body;
    CHECK_EQ_INT(wm_mb_kinematics(&m, NULL, q, NULL, kin), WM_OK);
    { /* frames out of range (found by tests/python/test_calls.py): zeros, nothing added */
        wm_vec2 J[2], v;
        wm_real Qf[2] = {WM_R(0.0), WM_R(0.0)};
        const wm_vec2 p = wm_mb_point(kin, INT_MIN, wm_vec2_make(WM_R(1.0), WM_R(1.0)), &v);
        CHECK(p.x == 0 && p.z == 0 && v.x == 0 && v.z == 0);
        J[0] = J[1] = wm_vec2_make(WM_R(5.0), WM_R(5.0));
        wm_mb_point_jacobian(&m, kin, -1, wm_vec2_make(WM_R(0.0), WM_R(0.0)), J);
        CHECK(J[0].x == 0 && J[1].z == 0);
        wm_mb_point_jacobian(&m, kin, 3, wm_vec2_make(WM_R(0.0), WM_R(0.0)), J); /* n + 1 */
        CHECK(J[0].x == 0 && J[1].z == 0);
        wm_mb_add_point_force(&m, kin, INT_MIN, wm_vec2_make(0, 0), wm_vec2_make(WM_R(1.0), 0), Qf);
        wm_mb_add_point_force(&m, kin, 3, wm_vec2_make(0, 0), wm_vec2_make(WM_R(1.0), 0), Qf);
        CHECK(Qf[0] == 0 && Qf[1] == 0);
    }
    body[1].parent = 1; /* after the kinematics: the dynamics must not follow it */
    CHECK_EQ_INT(wm_mb_check(&m), WM_EDOMAIN);
    CHECK_EQ_INT(wm_mb_kinematics(&m, NULL, q, NULL, kin), WM_EDOMAIN);
    CHECK_EQ_INT(wm_mb_inverse_dynamics(&m, NULL, kin, qdd, Q), WM_EDOMAIN);
    CHECK_EQ_INT(wm_mb_forward_dynamics(&m, NULL, kin, q, NULL, qdd, NULL, work), WM_EDOMAIN);
    { /* and the void functions of a malformed tree write nothing, its energy is 0 */
        wm_real M[4] = {WM_R(9.0), WM_R(9.0), WM_R(9.0), WM_R(9.0)};
        wm_mb_mass_matrix(&m, kin, M);
        CHECK(M[0] == 9 && M[3] == 9);
        CHECK(wm_mb_energy(&m, kin) == 0);
    }
    body[1].parent = 7; /* out of range */
    CHECK_EQ_INT(wm_mb_inverse_dynamics(&m, NULL, kin, qdd, Q), WM_EDOMAIN);
    CHECK_EQ_INT(wm_mb_forward_dynamics(&m, NULL, kin, q, NULL, qdd, Q, work), WM_EDOMAIN);
    body[1].parent = -2;
    CHECK_EQ_INT(wm_mb_inverse_dynamics(&m, NULL, kin, qdd, Q), WM_EDOMAIN);
    body[1].parent = 0;
    m.base = WM_CAST(wm_mb_base_kind, 9);
    CHECK_EQ_INT(wm_mb_inverse_dynamics(&m, NULL, kin, qdd, Q), WM_EDOMAIN);
    m.base = WM_MB_PRESCRIBED; /* a prescribed base needs its motion */
    CHECK_EQ_INT(wm_mb_inverse_dynamics(&m, NULL, kin, qdd, Q), WM_EINVAL);
    CHECK_EQ_INT(wm_mb_forward_dynamics(&m, NULL, kin, q, NULL, qdd, NULL, work), WM_EINVAL);
    m.base = WM_MB_FIXED;
    CHECK_EQ_INT(wm_mb_inverse_dynamics(&m, NULL, kin, qdd, Q), WM_OK);
    SECTION("a biped with more contact points than its arrays hold");
    memset(&s, 0, sizeof s);
    s.model = &bp;
    s.contact = wm_biped_contact_init();
    s.work = &g_bw_;
    CHECK_EQ_INT(wm_biped_stand(&bp, WM_R(0.0), y), WM_OK);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, NULL), WM_OK);
    bp.n_contacts = WM_BIPED_CONTACTS + 1;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, NULL), WM_EDOMAIN);
    bp.n_contacts = INT_MAX;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, NULL), WM_EDOMAIN);
    wm_biped_update(&s, WM_R(0.0), y); /* does nothing, reads nothing past the arrays */
    bp.n_contacts = 0;
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, NULL), WM_EDOMAIN);
}

/* Families 3 and 5: a huge duration or a tiny step is refused before a float-to-integer
   conversion or a loop of unbounded length. */
static wm_biped_run_work g_brw_;
static wm_walker_work g_ww_;
static void test_huge_durations(void)
{
    wm_swing_leg_t ml = wm_swing_leg_default();
    wm_knee_t kl = wm_knee_default(WM_KNEE_SPRING);
    wm_swing_sim sl;
    wm_platform_t pm = wm_platform_default();
    wm_platform_sim ps;
    wm_biped_t bp = wm_biped_default();
    wm_biped_problem pr;
    wm_walker_t wk;
    wm_walker_result res;
    wm_real ys[2] = {WM_R(0.0), WM_R(0.0)}, ws[WM_RK4_WORK_LEN(2)], t = WM_R(0.0), dummy = WM_R(0.0);
    wm_real yp[WM_PLATFORM_STATES], wp[WM_RK4_WORK_LEN(WM_PLATFORM_STATES)];
    SECTION("advance loops refuse a step that gives more than WM_RK4_MAX_STEPS steps");
    sl.model = &ml;
    sl.knee = &kl;
    sl.knee_state = wm_knee_state_init();
    CHECK_EQ_INT(wm_swing_leg_advance(&sl, &t, WM_R(1.0), WM_R(1e-9), ys, ws), WM_EDOMAIN);
    CHECK_NEAR(t, 0.0, 0.0);
    CHECK_EQ_INT(wm_swing_leg_advance(&sl, &t, RTOL(1e300, 1e38), WM_R(1e-3), ys, ws), WM_EDOMAIN);
    CHECK_EQ_INT(wm_swing_leg_advance(&sl, &t, WM_R(0.01), WM_R(1e-3), ys, ws), WM_OK);
    ps.model = &pm;
    ps.knee = &kl;
    ps.knee_state = wm_knee_state_init();
    t = WM_R(0.0);
    CHECK_EQ_INT(wm_platform_init(&ps, t, yp), WM_OK);
    CHECK_EQ_INT(wm_platform_advance(&ps, &t, WM_R(1.0), WM_R(1e-9), yp, wp), WM_EDOMAIN);
    SECTION("a biped problem of a huge duration or a tiny step is not a problem");
    memset(&pr, 0, sizeof pr);
    pr.model = &bp;
    CHECK_EQ_INT(wm_biped_tracking_default(&pr.tracking), WM_OK);
    CHECK_EQ_INT(wm_biped_stand(&bp, WM_R(0.0), pr.y0), WM_OK);
    pr.n_samples = 1;
    pr.h = WM_R(1e-3);
    pr.duration = RTOL(1e300, 1e38); /* duration / period overflows a long */
    CHECK_NEAR(wm_biped_problem_cost(&pr, &dummy, 0, &g_brw_, NULL), -1.0, 0.0);
    pr.duration = WM_R(1.0);
    pr.h = WM_R(1e-10); /* 1e10 steps */
    CHECK_NEAR(wm_biped_problem_cost(&pr, &dummy, 0, &g_brw_, NULL), -1.0, 0.0);
    SECTION("the walker and the core refuse a huge duration");
    CHECK_EQ_INT(wm_walker_default(&wk), WM_OK);
    CHECK_EQ_INT(wm_walker_run(&wk, NULL, RTOL(1e300, 1e38), &g_ww_, &res, NULL, NULL), WM_ERANGE);
    {
        wm_real y1[1] = {WM_R(0.0)}, wr[WM_RK4_WORK_LEN(1)];
        wm_rk4 r = wm_rk4_make(1, rhs_one, NULL, wr);
        wm_time tt = wm_time_make(WM_R(0.0));
        CHECK_EQ_INT(wm_rk4_advance(&r, &tt, RTOL(1e300, 1e38), WM_R(1e-3), y1, NULL, NULL, 0,
                                    WM_R(1e-9), NULL), WM_EDOMAIN);
    }
}

/* Family 6: an infinite input to the discrete PI and servo gives their documented safe value
   (0, the state left alone), also where the output limit would have clamped it. */
static void test_infinite_controller_input(void)
{
    const wm_pi_t p = {WM_R(2.0), WM_R(10.0), WM_R(5.0)};
    wm_pi_state s = {WM_R(0.1)};
    wm_platform_t pl = wm_platform_default();
    wm_servo_state ss;
    wm_servo_in in;
    wm_servo_out o;
    const wm_real bad[2] = {WM_R(INFINITY), WM_R(-INFINITY)};
    int b, f;
    SECTION("PI: an infinite error or feed-forward gives 0, not the limit");
    for (b = 0; b < 2; ++b) {
        CHECK_NEAR(wm_pi_step(&p, &s, bad[b], WM_R(0.0), WM_R(1e-3)), 0.0, 0.0);
        CHECK_NEAR(wm_pi_step(&p, &s, WM_R(1.0), bad[b], WM_R(1e-3)), 0.0, 0.0);
        CHECK_NEAR(wm_pi_step(&p, &s, WM_R(1.0), WM_R(0.0), bad[b]), 0.0, 0.0);
        CHECK_NEAR(s.integral, 0.1, TOL(1e-15, 1e-7));
    }
    CHECK_NEAR(wm_pi_step(&p, &s, WM_R(10.0), WM_R(0.0), WM_R(1e-3)), 5.0, 0.0); /* finite: the limit */
    SECTION("servo: any infinite input gives 0 V and leaves the integrals alone");
    for (f = 0; f < 6; ++f)
        for (b = 0; b < 2; ++b) {
            wm_real *field[6];
            in.q_ref = in.qd_ref = in.i_ff = in.q = in.qd = in.i = WM_R(0.0);
            field[0] = &in.q_ref;
            field[1] = &in.qd_ref;
            field[2] = &in.i_ff;
            field[3] = &in.q;
            field[4] = &in.qd;
            field[5] = &in.i;
            *field[f] = bad[b];
            ss.velocity.integral = WM_R(0.25);
            ss.current.integral = WM_R(-0.5);
            o = wm_servo_step(&pl.thigh_servo, &ss, &in, WM_R(1e-3));
            CHECK_NEAR(o.voltage, 0.0, 0.0);
            CHECK_NEAR(o.i_ref, 0.0, 0.0);
            CHECK_NEAR(ss.velocity.integral, 0.25, 0.0);
            CHECK_NEAR(ss.current.integral, -0.5, 0.0);
        }
}

/* Family 4: huge finite inputs give finite outputs or WM_ERANGE, never NaN or Inf with WM_OK. */
static int all_finite_out_(const wm_biped_out *o)
{
    int k, ok = 1;
    for (k = 0; k < WM_BIPED_GENERATORS; ++k)
        ok &= wm_isfinite(o->joint[k]) && wm_isfinite(o->joint_rate[k]) && wm_isfinite(o->tau[k]);
    for (k = 0; k < 2; ++k)
        ok &= wm_isfinite(o->grf[k].x) && wm_isfinite(o->grf[k].z) && wm_isfinite(o->cop_x[k]);
    return ok && wm_isfinite(o->tau_knee) && wm_isfinite(o->tau_rest) && wm_isfinite(o->mass) &&
           wm_isfinite(o->com.x) && wm_isfinite(o->com.z) && wm_isfinite(o->com_velocity.x) &&
           wm_isfinite(o->com_velocity.z) && wm_isfinite(o->energy) &&
           wm_isfinite(o->p_generators) && wm_isfinite(o->p_ground) && wm_isfinite(o->p_external);
}

static void test_huge_inputs(void)
{
    const wm_real big = RTOL(1e308, 3e38);
    wm_delay_t d;
    wm_reflex_t r = wm_reflex_default();
    wm_reflex_state rs;
    wm_reflex_in in;
    wm_real stim[WM_REFLEX_MUSCLES], v = WM_R(0.0), heights[8];
    wm_biped_t bp = wm_biped_default();
    wm_biped_sim s;
    wm_biped_out o;
    wm_real y[WM_BIPED_STATES], dy[WM_BIPED_STATES];
    wm_status st;
    int i, k, ok = 1;
    SECTION("a delay line fed alternately +-huge values interpolates without Inf - Inf");
    CHECK_EQ_INT(wm_delay_init(&d, WM_R(0.0105), WM_R(0.001), WM_R(0.0)), WM_OK);
    CHECK(d.frac > WM_R(0.1)); /* a fractional delay: the interpolation is in use */
    for (i = 0; i < 40; ++i) {
        v = wm_delay_push(&d, i % 2 ? -big : big);
        ok &= wm_isfinite(v);
    }
    CHECK(ok);
    CHECK(wm_fabs(v) <= big);
    SECTION("the reflex controller fed huge sensors: finite stimulations or WM_ERANGE");
    memset(&in, 0, sizeof in);
    CHECK_EQ_INT(wm_reflex_init(&r, WM_R(0.001), NULL, &rs), WM_OK);
    for (i = 0; i < 60; ++i) {
        const wm_real x = i % 2 ? -big : big;
        for (k = 0; k < WM_REFLEX_MUSCLES; ++k) in.force[k] = in.length[k] = x;
        in.knee = in.knee_rate = in.trunk = in.trunk_rate = x;
        in.load = big;
        in.contact = i % 3 != 0;
        in.contact_contra = i % 5 != 0;
        st = wm_reflex_step(&r, &rs, &in, stim);
        for (k = 0; k < WM_REFLEX_MUSCLES; ++k)
            if (st == WM_OK && !wm_isfinite(stim[k])) ok = 0;
        if (st != WM_OK && st != WM_ERANGE) ok = 0;
    }
    CHECK(ok);
    SECTION("a biped far from the origin: finite outputs or WM_ERANGE");
    memset(&s, 0, sizeof s);
    s.model = &bp;
    s.contact = wm_biped_contact_init();
    s.work = &g_bw_;
    CHECK_EQ_INT(wm_biped_stand(&bp, RTOL(1e300, 3e38), y), WM_OK);
    y[1] -= WM_R(0.01); /* the feet 1 cm in the ground: the cop's moment n x is in use */
    st = wm_biped_eval(&s, WM_R(0.0), y, dy, &o);
    CHECK(st == WM_ERANGE || (st == WM_OK && all_finite_out_(&o)));
    CHECK_EQ_INT(wm_biped_stand(&bp, WM_R(1e4), y), WM_OK);
    y[1] -= WM_R(0.01);
    CHECK_EQ_INT(wm_biped_eval(&s, WM_R(0.0), y, dy, &o), WM_OK); /* a long walk is fine */
    CHECK(all_finite_out_(&o));
    SECTION("a rough terrain with a huge change");
    st = wm_terrain_rough(7ul, 8, RTOL(1.7976931348623157e308, 3.4028234e38), heights); /* max_change / m overflows */
    CHECK(st == WM_ERANGE || st == WM_OK);
    for (i = 0; st == WM_OK && i < 8; ++i)
        CHECK(wm_isfinite(heights[i]) && wm_fabs(heights[i]) <= RTOL(1.7976931348623157e308, 3.4028234e38));
    if (st == WM_OK) {
        bp.terrain = heights;
        bp.terrain_n = 8;
        bp.terrain_flat = WM_R(0.0);
        bp.terrain_tile = WM_R(0.5);
        CHECK_EQ_INT(wm_biped_check(&bp), WM_OK);
        CHECK_EQ_INT(wm_biped_stand(&bp, WM_R(1.0), y), WM_OK);
        st = wm_biped_eval(&s, WM_R(0.0), y, dy, &o);
        CHECK(st == WM_ERANGE || (st == WM_OK && all_finite_out_(&o)));
    }
}

/* Family 7: a check rejects NaN in every field, also in the parts the model does not use. */
static void test_unused_parts_checked(void)
{
    wm_knee_t k = wm_knee_default(WM_KNEE_SPRING);
    wm_muscle_geometry_t g = *wm_muscle_geometry(WM_MUSCLE_SOL);
    wm_biped_t bp = wm_biped_default();
    wm_walker_t w;
    int j, none = -1;
    SECTION("a knee's parts of the other kinds");
    CHECK_EQ_INT(wm_knee_check(&k), WM_OK);
    k.atk.profile_v_eps = WM_R(NAN);
    CHECK_EQ_INT(wm_knee_check(&k), WM_ENONFINITE);
    k = wm_knee_default(WM_KNEE_SPRING);
    k.r3r60.friction = WM_R(INFINITY);
    CHECK_EQ_INT(wm_knee_check(&k), WM_ENONFINITE);
    k = wm_knee_default(WM_KNEE_3R60);
    k.spring.damping = WM_R(NAN);
    CHECK_EQ_INT(wm_knee_check(&k), WM_ENONFINITE);
    k = wm_knee_default(WM_KNEE_ATK);
    k.r3r60.swing.damp.v_eps = WM_R(-INFINITY);
    CHECK_EQ_INT(wm_knee_check(&k), WM_ENONFINITE);
    SECTION("a muscle's arm at a joint it does not span");
    CHECK_EQ_INT(wm_muscle_geometry_check(&g), WM_OK);
    for (j = 0; j < WM_MUSCLE_JOINTS; ++j)
        if (g.joint[j].kind == WM_ARM_NONE) none = j;
    CHECK(none >= 0); /* the soleus spans the ankle only */
    if (none >= 0) {
        g.joint[none].r0 = WM_R(NAN);
        CHECK_EQ_INT(wm_muscle_geometry_check(&g), WM_ENONFINITE);
        g.joint[none].r0 = WM_R(0.0);
        g.joint[none].phi_ref = WM_R(INFINITY);
        CHECK_EQ_INT(wm_muscle_geometry_check(&g), WM_ENONFINITE);
    }
    SECTION("a flat biped's terrain fields");
    bp.terrain_tile = WM_R(NAN);
    CHECK_EQ_INT(wm_biped_check(&bp), WM_ENONFINITE);
    bp.terrain_tile = WM_R(1.0);
    bp.terrain_flat = WM_R(-INFINITY);
    CHECK_EQ_INT(wm_biped_check(&bp), WM_ENONFINITE);
    SECTION("an amputee walker's absent muscles");
    CHECK_EQ_INT(wm_walker_default(&w), WM_OK);
    CHECK_EQ_INT(wm_walker_amputee(&w), WM_OK);
    CHECK_EQ_INT(wm_walker_check(&w), WM_OK);
    CHECK_EQ_INT(w.present[0][WM_REFLEX_SOL], 0);
    w.muscle[0][WM_REFLEX_SOL].f_max = WM_R(NAN);
    CHECK_EQ_INT(wm_walker_check(&w), WM_ENONFINITE);
    w.muscle[0][WM_REFLEX_SOL] = w.muscle[1][WM_REFLEX_SOL];
    w.geometry[0][WM_REFLEX_SOL].joint[2].rho = WM_R(INFINITY);
    CHECK_EQ_INT(wm_walker_check(&w), WM_ENONFINITE);
}

int main(void)
{
    test_checks_core();
    test_checks_prosthesis();
    test_checks_muscle_cmg();
    test_cmg_stopped_flywheel();
    test_equal_arms();
    test_periodic_profile();
    test_event_tolerance();
    test_time();
    test_tiny_parameters();
    test_null_and_counts();
    test_trip_glitch();
    test_hidden_events();
    test_rng_top();
    test_step_in_place();
    test_umberger_published();
    test_tiny_parameters_2();
    test_malformed_structure();
    test_huge_durations();
    test_infinite_controller_input();
    test_huge_inputs();
    test_unused_parts_checked();
    return CHECK_DONE();
}
