/* Tests of the actuators (walkmech.h: DC motor, gearbox, ballscrew, PI, servo cascade) and of
   the actuated test platform (prosthesis.h, wm_platform_*). The expected values are closed
   forms written out here: the motor's steady speed and stall torque, its electrical time
   constant, the transmissions' power balance with their efficiencies, the step responses the
   servo design promises (a first-order current loop at its bandwidth; the velocity loop's two
   poles), the discrete PI by hand, the platform's energy books (electrical energy in =
   mechanical energy change + losses - load work + knee work) in its three conditions, and the
   DISPLACEMENT condition's drives against the FORCE condition's at a perfect track. */
#include <string.h>

#include "../bodies.h"
#include "check.h"

/* ---- a motor on a flywheel: y = (i, omega), voltage fixed ---- */
typedef struct motor_rig {
    wm_dc_motor_t m;
    wm_real v, inertia, locked;
} motor_rig;

static wm_status motor_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const motor_rig *r = (const motor_rig *)ctx;
    const wm_dc_motor_out o = wm_dc_motor_eval(&r->m, r->v, y[0], y[1]);
    (void)t;
    dy[0] = o.di_dt;
    dy[1] = r->locked ? WM_R(0.0) : o.torque / r->inertia;
    return WM_OK;
}

static void test_motor(void)
{
    motor_rig r;
    wm_real y[2], work[WM_RK4_WORK_LEN(2)];
    wm_rk4 s;
    wm_dc_motor_out o;
    double tau_e, w_ss;
    SECTION("dc motor");
    r.m = wm_dc_motor_default();
    CHECK_EQ_INT(wm_dc_motor_check(&r.m), WM_OK);
    /* the datasheet's no-load current times kt is the friction torque we set */
    CHECK_NEAR(r.m.coulomb, 0.0603 * 0.0686, 1e-9);
    r.v = WM_R(24.0);
    r.inertia = r.m.rotor_inertia + WM_R(1e-4);
    r.locked = 0;
    /* no-load speed: kt i = b w + tau_c with i = (V - ke w) / R, so
       w = (kt V / R - tau_c) / (kt ke / R + b); without friction V / ke */
    r.m.coulomb = WM_R(0.0);
    s = wm_rk4_make(2, motor_rhs, &r, work);
    y[0] = y[1] = WM_R(0.0);
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(2.0), WM_R(1e-5), y, NULL, NULL, WM_R(1e-9), NULL), WM_OK);
    /* (float: 2e5 RK4 steps accumulate rounding to about 1e-4) */
    CHECK_REL(y[1], 24.0 / 0.0603, TOL(1e-6, 5e-4));
    CHECK_NEAR(y[0], 0.0, TOL(1e-6, 1e-2));
    r.m.coulomb = WM_R(0.0603) * WM_R(0.0686);
    r.m.viscous = WM_R(2e-6);
    y[0] = y[1] = WM_R(0.0);
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), WM_R(2.0), WM_R(1e-5), y, NULL, NULL, WM_R(1e-9), NULL), WM_OK);
    /* sgn_eps(w) at w ~ 395 rad/s, eps 1: 1 - 3e-6, within the tolerance */
    w_ss = (0.0603 * 24.0 / 1.13 - 0.0603 * 0.0686) / (0.0603 * 0.0603 / 1.13 + 2e-6);
    CHECK_REL(y[1], w_ss, TOL(1e-5, 5e-4));
    /* stall: the locked rotor's current settles at V / R and the torque is kt V / R */
    r.m.viscous = WM_R(0.0);
    r.locked = 1;
    tau_e = 0.33e-3 / 1.13; /* L / R */
    y[0] = y[1] = WM_R(0.0);
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), (wm_real)tau_e, WM_R(1e-7), y, NULL, NULL, WM_R(1e-12), NULL), WM_OK);
    /* i(t) = V / R (1 - e^(-t R / L)): 63.2 % at one time constant */
    CHECK_REL(y[0], 24.0 / 1.13 * (1.0 - exp(-1.0)), TOL(1e-7, 1e-5));
    CHECK_EQ_INT(wm_rk4_integrate(&s, (wm_real)tau_e, (wm_real)(20.0 * tau_e), WM_R(1e-7), y, NULL, NULL, WM_R(1e-12), NULL), WM_OK);
    CHECK_REL(y[0], 24.0 / 1.13, TOL(1e-7, 5e-4));
    o = wm_dc_motor_eval(&r.m, WM_R(24.0), WM_R(24.0 / 1.13), WM_R(0.0));
    CHECK_NEAR(o.di_dt, 0.0, TOL(1e-9, 1e-2));
    CHECK_REL(o.torque, 0.0603 * 24.0 / 1.13, TOL(1e-12, 1e-6)); /* stall torque, no friction at rest */
    /* the power books at any state: v i = R i^2 + L i di/dt + torque w + friction power */
    r.m = wm_dc_motor_default();
    r.m.viscous = WM_R(3e-6);
    o = wm_dc_motor_eval(&r.m, WM_R(17.0), WM_R(3.2), WM_R(150.0));
    CHECK_REL(o.p_electric, o.p_copper + r.m.inductance * WM_R(3.2) * o.di_dt + o.p_shaft + o.p_friction,
              TOL(1e-12, 1e-5));
    CHECK((double)o.p_friction >= 0.0);
    /* the supply limit: 100 V is 48 V, and the voltage no longer moves di/dt */
    o = wm_dc_motor_eval(&r.m, WM_R(100.0), WM_R(0.0), WM_R(0.0));
    CHECK_NEAR(o.voltage, 48.0, 0.0);
    CHECK_NEAR(o.ddi_dv, 0.0, 0.0);
    CHECK_REL(wm_dc_motor_eval(&r.m, WM_R(-7.0), WM_R(0.0), WM_R(0.0)).ddi_dv, 1.0 / 0.33e-3, TOL(1e-12, 1e-6));
    /* partials against central differences */
    {
        const wm_real i0 = WM_R(2.0), w0 = WM_R(40.0), v0 = WM_R(12.0), h = WM_R(TOL(1e-5, 1e-2));
        o = wm_dc_motor_eval(&r.m, v0, i0, w0);
        CHECK_NEAR((wm_dc_motor_eval(&r.m, v0, i0 + h, w0).di_dt - wm_dc_motor_eval(&r.m, v0, i0 - h, w0).di_dt) / (2 * h), o.ddi_di, TOL(1e-3, 20.0));
        CHECK_NEAR((wm_dc_motor_eval(&r.m, v0, i0, w0 + h).di_dt - wm_dc_motor_eval(&r.m, v0, i0, w0 - h).di_dt) / (2 * h), o.ddi_domega, TOL(1e-3, 2.0));
        CHECK_NEAR((wm_dc_motor_eval(&r.m, v0, i0, w0 + h).torque - wm_dc_motor_eval(&r.m, v0, i0, w0 - h).torque) / (2 * h), o.dtorque_domega, TOL(1e-8, 1e-4));
        CHECK_NEAR(o.dtorque_di, 0.0603, 1e-9);
    }
    /* bad parameters */
    r.m.inductance = WM_R(0.0);
    CHECK_EQ_INT(wm_dc_motor_check(&r.m), WM_EDOMAIN);
    r.m.inductance = WM_R(NAN);
    CHECK_EQ_INT(wm_dc_motor_check(&r.m), WM_ENONFINITE);
    CHECK_EQ_INT(wm_dc_motor_check(NULL), WM_EINVAL);
}

static void test_transmissions(void)
{
    wm_gear_t g = wm_gear_default();
    wm_ballscrew_t b = wm_ballscrew_default();
    wm_force f, inv;
    const double ratio = 2.0 * 3.14159265358979323846 / 0.005; /* rad per m */
    SECTION("gear");
    CHECK_EQ_INT(wm_gear_check(&g), WM_OK);
    /* the direction blend at the default width: eta = mid + half sgn_eps(omega), with
       sgn_eps(2) = 2 / sqrt(4 + 1e-4) for speed_eps = 0.01 */
    CHECK_REL(wm_gear_output_torque(&g, WM_R(1.0), WM_R(2.0)).f,
              160.0 * (0.5 * (0.70 + 1.0 / 0.60) + 0.5 * (0.70 - 1.0 / 0.60) * 2.0 / sqrt(4.0 + 1e-4)),
              TOL(1e-12, 1e-6));
    g.speed_eps = WM_R(1e-6); /* a sharp blend: the limits' closed forms to 1e-12 */
    /* the motor drives (torque and speed of one sign, far beyond speed_eps): N eta_f */
    f = wm_gear_output_torque(&g, WM_R(1.0), WM_R(2.0));
    CHECK_REL(f.f, 160.0 * 0.70, TOL(1e-8, 1e-5));
    /* the load drives (speed against the torque): N / eta_b */
    f = wm_gear_output_torque(&g, WM_R(1.0), WM_R(-2.0));
    CHECK_REL(f.f, 160.0 / 0.60, TOL(1e-8, 1e-5));
    f = wm_gear_output_torque(&g, WM_R(-1.0), WM_R(-2.0)); /* driving again, other direction */
    CHECK_REL(f.f, -160.0 * 0.70, TOL(1e-8, 1e-5));
    /* power: out / in = eta_f driving; in / out = eta_b back-driven */
    CHECK_REL((double)wm_gear_output_torque(&g, WM_R(0.5), WM_R(3.0)).f * 3.0 / (0.5 * 160.0 * 3.0), 0.70, TOL(1e-8, 1e-5));
    CHECK_REL((0.5 * 160.0 * 3.0) / ((double)wm_gear_output_torque(&g, WM_R(0.5), WM_R(-3.0)).f * 3.0), 0.60, TOL(1e-8, 1e-5));
    g.speed_eps = WM_R(0.01);
    /* continuous through the reversal: halfway between at zero speed */
    CHECK_REL(wm_gear_output_torque(&g, WM_R(1.0), WM_R(0.0)).f, 0.5 * 160.0 * (0.70 + 1.0 / 0.60), TOL(1e-12, 1e-6));
    /* the inverse round trip, and the partials */
    inv = wm_gear_input_torque(&g, WM_R(37.0), WM_R(0.004));
    CHECK_REL(wm_gear_output_torque(&g, inv.f, WM_R(0.004)).f, 37.0, TOL(1e-12, 1e-5));
    f = wm_gear_output_torque(&g, WM_R(0.8), WM_R(0.004));
    CHECK_DERIV(wm_gear_output_torque(&g, x, WM_R(0.004)).f, x, WM_R(0.8), WM_R(TOL(1e-6, 1e-2)), f.df_dx, TOL(1e-6, 1e-2));
    CHECK_DERIV(wm_gear_output_torque(&g, WM_R(0.8), x).f, x, WM_R(0.004), WM_R(TOL(1e-7, 1e-4)), f.df_dv, TOL(1e-3, 5.0));
    CHECK_DERIV(wm_gear_input_torque(&g, WM_R(37.0), x).f, x, WM_R(0.004), WM_R(TOL(1e-7, 1e-4)), inv.df_dv, TOL(1e-5, 1e-1));
    CHECK_REL(inv.df_dx * wm_gear_output_torque(&g, inv.f, WM_R(0.004)).df_dx, 1.0, TOL(1e-12, 1e-5));
    /* backlash: nothing inside the play, the stiffness beyond it, continuous at its edges */
    g.backlash = WM_R(0.02);
    CHECK_NEAR(wm_gear_backlash_torque(&g, WM_R(0.009), WM_R(5.0)).f, 0.0, 0.0);
    CHECK_NEAR(wm_gear_backlash_torque(&g, WM_R(-0.0099), WM_R(-5.0)).f, 0.0, 0.0);
    CHECK_REL(wm_gear_backlash_torque(&g, WM_R(0.015), WM_R(0.0)).f, 2e4 * 0.005, TOL(1e-9, 1e-4));
    CHECK_REL(wm_gear_backlash_torque(&g, WM_R(-0.015), WM_R(0.1)).f, -2e4 * 0.005 + 20.0 * 0.1, TOL(1e-9, 1e-4));
    CHECK_NEAR(wm_gear_backlash_torque(&g, WM_R(0.0100001), WM_R(0.0)).f, 0.0, TOL(1e-2, 2e-2));
    g.eff_backward = WM_R(1.5);
    CHECK_EQ_INT(wm_gear_check(&g), WM_EDOMAIN);

    SECTION("ballscrew");
    CHECK_EQ_INT(wm_ballscrew_check(&b), WM_OK);
    CHECK_REL(wm_ballscrew_ratio(&b), ratio, TOL(1e-12, 1e-6));
    b.speed_eps = WM_R(1e-7); /* a sharp blend, as for the gear */
    /* 1 N m on a 5 mm lead at 90 %: 2 pi / 0.005 * 0.9 = 1130.97 N */
    CHECK_REL(wm_ballscrew_force(&b, WM_R(1.0), WM_R(0.1)).f, ratio * 0.9, TOL(1e-8, 1e-5));
    /* the power balance: driving, F v = eta_f tau omega; back-driven, tau omega = eta_b F v */
    {
        const double tau = 0.3, v = 0.2, omega = ratio * v;
        const double F = (double)wm_ballscrew_force(&b, WM_R(0.3), WM_R(0.2)).f;
        const double Fb = (double)wm_ballscrew_force(&b, WM_R(0.3), WM_R(-0.2)).f;
        CHECK_REL(F * v, 0.90 * tau * omega, TOL(1e-8, 1e-5));
        CHECK_REL(tau * omega, 0.80 * Fb * v, TOL(1e-8, 1e-5));
        /* the screw torque that holds 200 N while the load lowers (back-driven) */
        CHECK_REL(wm_ballscrew_torque(&b, WM_R(200.0), WM_R(-0.2)).f, 200.0 * 0.80 / ratio, TOL(1e-8, 1e-5));
        CHECK_REL(wm_ballscrew_torque(&b, WM_R(200.0), WM_R(0.2)).f, 200.0 / (0.90 * ratio), TOL(1e-8, 1e-5));
    }
    b.lead = WM_R(0.0);
    CHECK_EQ_INT(wm_ballscrew_check(&b), WM_EDOMAIN);
    b.lead = WM_R(INFINITY);
    CHECK_EQ_INT(wm_ballscrew_check(&b), WM_ENONFINITE);
}

static void test_pi(void)
{
    wm_pi_t p = wm_pi_default();
    wm_pi_state s = {WM_R(0.0)};
    SECTION("pi");
    p.kp = WM_R(2.0);
    p.ki = WM_R(10.0);
    p.limit = WM_R(5.0);
    CHECK_EQ_INT(wm_pi_check(&p), WM_OK);
    /* u = ff + kp e + ki I: 0.5 + 2 * 1 + 10 * 0 = 2.5, then I = 0.01 after dt = 0.01 */
    CHECK_NEAR(wm_pi_step(&p, &s, WM_R(1.0), WM_R(0.5), WM_R(0.01)), 2.5, TOL(1e-15, 1e-6));
    CHECK_NEAR(s.integral, 0.01, TOL(1e-15, 1e-8));
    CHECK_NEAR(wm_pi_output(&p, &s, WM_R(1.0), WM_R(0.5)), 2.6, TOL(1e-14, 1e-6));
    /* saturated and pushing further: the output is the limit and the integral holds */
    CHECK_NEAR(wm_pi_step(&p, &s, WM_R(10.0), WM_R(0.0), WM_R(0.01)), 5.0, 0.0);
    CHECK_NEAR(s.integral, 0.01, TOL(1e-15, 1e-8));
    /* saturated but the error pulls back: it integrates */
    s.integral = WM_R(1.0);
    CHECK_NEAR(wm_pi_integrand(&p, &s, WM_R(-0.1), WM_R(0.0)), -0.1, TOL(1e-15, 1e-7));
    /* a NaN error: no output, the state unchanged; a spoiled state restarts */
    CHECK_NEAR(wm_pi_step(&p, &s, WM_R(NAN), WM_R(0.0), WM_R(0.01)), 0.0, 0.0);
    CHECK_NEAR(s.integral, 1.0, 0.0);
    s.integral = WM_R(INFINITY);
    CHECK_NEAR(wm_pi_step(&p, &s, WM_R(1.0), WM_R(0.0), WM_R(0.01)), 2.0, TOL(1e-15, 1e-6));
    p.ki = WM_R(-1.0);
    CHECK_EQ_INT(wm_pi_check(&p), WM_EDOMAIN);
}

/* ---- the servo on a motor and an inertia: y = (q, qd, i, velocity integral, current
   integral); `locked` holds the rotor (the current loop alone) ---- */
typedef struct servo_rig {
    wm_dc_motor_t m;
    wm_servo_t c;
    wm_real inertia, torque_per_amp, ratio, q_ref, qd_ref, i_ff;
    int locked;
} servo_rig;

static wm_status servo_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const servo_rig *r = (const servo_rig *)ctx;
    wm_servo_in in;
    wm_servo_state s;
    wm_servo_out o;
    wm_dc_motor_out mo;
    (void)t;
    in.q_ref = r->q_ref;
    in.qd_ref = r->qd_ref;
    in.i_ff = r->i_ff;
    in.q = y[0];
    in.qd = y[1];
    in.i = y[2];
    s.velocity.integral = y[3];
    s.current.integral = y[4];
    o = wm_servo_eval(&r->c, &s, &in);
    mo = wm_dc_motor_eval(&r->m, o.voltage, y[2], r->ratio * y[1]);
    dy[0] = y[1];
    dy[1] = r->locked ? WM_R(0.0) : r->torque_per_amp * y[2] / r->inertia;
    dy[2] = mo.di_dt;
    dy[3] = o.d_velocity_integral;
    dy[4] = o.d_current_integral;
    return WM_OK;
}

static void test_servo(void)
{
    servo_rig r;
    wm_real y[5], work[WM_RK4_WORK_LEN(5)];
    wm_rk4 s;
    const double wc = 2.0 * 3.14159265358979323846 * 500.0, wv = wc / 20.0, wp = wv / 5.0;
    double a, p1, p2, t;
    int k;
    SECTION("servo design");
    memset(&r, 0, sizeof r);
    r.m = wm_dc_motor_default();
    r.m.coulomb = WM_R(0.0); /* a friction-free motor, for the closed forms */
    r.ratio = WM_R(100.0);
    r.torque_per_amp = WM_R(0.0603 * 100.0);
    r.inertia = WM_R(0.5);
    CHECK_EQ_INT(wm_servo_design(&r.m, r.ratio, r.torque_per_amp, r.inertia, (wm_real)wc, (wm_real)wv,
                                 (wm_real)wp, WM_R(50.0), &r.c), WM_OK);
    /* the rules by hand */
    CHECK_REL(r.c.current.kp, 0.33e-3 * wc, TOL(1e-12, 1e-6));
    CHECK_REL(r.c.current.ki, 1.13 * wc, TOL(1e-12, 1e-6));
    CHECK_REL(r.c.velocity.kp, 0.5 * wv / (0.0603 * 100.0), TOL(1e-12, 1e-6));
    CHECK_REL(r.c.velocity.ki, (double)r.c.velocity.kp * wv / 5.0, TOL(1e-12, 1e-6));
    CHECK_REL(r.c.ke_ratio, 0.0603 * 100.0, TOL(1e-12, 1e-6));
    CHECK_NEAR(r.c.current.limit, 48.0, 0.0);
    CHECK_EQ_INT(wm_servo_design(&r.m, r.ratio, r.torque_per_amp, r.inertia, (wm_real)wv, (wm_real)wv,
                                 (wm_real)wp, WM_R(50.0), &r.c), WM_EDOMAIN);
    {   /* no current to give: refused, the design left as it was */
        wm_servo_t before = r.c;
        CHECK_EQ_INT(wm_servo_design(&r.m, r.ratio, r.torque_per_amp, r.inertia, (wm_real)wc, (wm_real)wv,
                                     (wm_real)wp, WM_R(0.0), &r.c), WM_EDOMAIN);
        CHECK(!memcmp(&before, &r.c, sizeof before));
    }
    CHECK_EQ_INT(wm_servo_check(&r.c), WM_OK);

    SECTION("servo current loop step");
    /* the rotor locked, at the reference: the velocity PI gives i_ff, the current loop alone
       answers a 2 A step as 2 (1 - e^(-wc t)) (its zero cancels the armature's pole) */
    r.locked = 1;
    r.i_ff = WM_R(2.0);
    s = wm_rk4_make(5, servo_rhs, &r, work);
    for (k = 0; k < 5; ++k) y[k] = WM_R(0.0);
    t = 0.0;
    CHECK_EQ_INT(wm_rk4_integrate(&s, WM_R(0.0), (wm_real)(1.0 / wc), WM_R(2e-7), y, NULL, NULL, WM_R(1e-12), NULL), WM_OK);
    CHECK_REL(y[2], 2.0 * (1.0 - exp(-1.0)), TOL(1e-6, 1e-4));
    CHECK_EQ_INT(wm_rk4_integrate(&s, (wm_real)(1.0 / wc), (wm_real)(3.0 / wc), WM_R(2e-7), y, NULL, NULL, WM_R(1e-12), NULL), WM_OK);
    CHECK_REL(y[2], 2.0 * (1.0 - exp(-3.0)), TOL(1e-6, 1e-4));

    SECTION("servo velocity loop step");
    /* free, a 1 rad/s velocity step (position gain off): with an ideal current loop the
       velocity loop is wv (s + a) / (s^2 + wv s + a wv), a = wv / 5, poles p = wv (-1 +- sqrt(1 -
       4 a / wv)) / 2; its step response is 1 + r1 e^(p1 t) + r2 e^(p2 t) with the residues
       r_k = wv (p_k + a) / (p_k (p_k - p_other)). The current loop's lag (wc = 20 wv) moves it
       by about wv / wc: 5 % of the step. */
    r.locked = 0;
    r.i_ff = WM_R(0.0);
    r.c.kp_position = WM_R(0.0);
    r.qd_ref = WM_R(1.0);
    a = wv / 5.0;
    p1 = wv * (-1.0 + sqrt(1.0 - 4.0 * a / wv)) / 2.0;
    p2 = wv * (-1.0 - sqrt(1.0 - 4.0 * a / wv)) / 2.0;
    for (k = 0; k < 5; ++k) y[k] = WM_R(0.0);
    s = wm_rk4_make(5, servo_rhs, &r, work);
    t = 0.0;
    for (k = 1; k <= 4; ++k) {
        const double t1 = k / wv;
        const double ideal = 1.0 + wv * (p1 + a) / (p1 * (p1 - p2)) * exp(p1 * t1) +
                             wv * (p2 + a) / (p2 * (p2 - p1)) * exp(p2 * t1);
        CHECK_EQ_INT(wm_rk4_integrate(&s, (wm_real)t, (wm_real)t1, WM_R(1e-6), y, NULL, NULL, WM_R(1e-12), NULL), WM_OK);
        CHECK_NEAR(y[1], ideal, 0.05);
        t = t1;
    }
    /* and it settles on the reference */
    CHECK_EQ_INT(wm_rk4_integrate(&s, (wm_real)t, (wm_real)(t + 60.0 / wv), WM_R(1e-6), y, NULL, NULL, WM_R(1e-12), NULL), WM_OK);
    CHECK_NEAR(y[1], 1.0, TOL(1e-4, 1e-3));

    SECTION("servo discrete = continuous");
    {
        wm_servo_in in;
        wm_servo_state st = {{WM_R(0.0)}, {WM_R(0.0)}};
        wm_servo_out o1, o2;
        in.q_ref = WM_R(0.1);
        in.qd_ref = WM_R(0.0);
        in.i_ff = WM_R(0.3);
        in.q = WM_R(0.0);
        in.qd = WM_R(0.2);
        in.i = WM_R(0.1);
        o1 = wm_servo_eval(&r.c, &st, &in);
        o2 = wm_servo_step(&r.c, &st, &in, WM_R(1e-3));
        CHECK_NEAR(o1.voltage, o2.voltage, 0.0);
        CHECK_NEAR(st.velocity.integral, 1e-3 * (double)o1.d_velocity_integral, TOL(1e-15, 1e-9));
        in.qd = WM_R(NAN);
        o2 = wm_servo_step(&r.c, &st, &in, WM_R(1e-3));
        CHECK_NEAR(o2.voltage, 0.0, 0.0);
        CHECK_NEAR(st.velocity.integral, 1e-3 * (double)o1.d_velocity_integral, TOL(1e-15, 1e-9));
        /* a state whose integrals are NaN (a corrupted controller): each restarts from 0,
           and the step is the fresh controller's */
        in.qd = WM_R(0.2);
        st.velocity.integral = WM_R(NAN);
        st.current.integral = WM_R(INFINITY);
        o2 = wm_servo_step(&r.c, &st, &in, WM_R(1e-3));
        CHECK_NEAR(o2.voltage, o1.voltage, 0.0);
        CHECK_NEAR(st.velocity.integral, 1e-3 * (double)o1.d_velocity_integral, TOL(1e-15, 1e-9));
        CHECK_NEAR(st.current.integral, 1e-3 * (double)o1.d_current_integral, TOL(1e-15, 1e-9));
    }
}

/* ---- the platform ---- */
static void stance_load(void *ctx, wm_real t, wm_real *force, wm_real *lever)
{
    const wm_real u = wm_fmod(t, WM_R(1.0));
    (void)ctx;
    *force = u < WM_R(0.6) ? WM_R(600.0) * wm_sin(WM_PI * u / WM_R(0.6)) : WM_R(0.0);
    *lever = WM_R(0.03) - WM_R(0.05) * u;
}

/* 1 s of the platform on a 1 Hz thigh swing and hip bob; returns the books' residual (J) and
   the largest thigh tracking error (rad). */
static double run_platform(wm_platform_t *m, double *thigh_err, double *books_scale)
{
    wm_knee_t knee = wm_knee_default(WM_KNEE_SPRING);
    wm_platform_sim s;
    wm_platform_out o0, o;
    static wm_real work[WM_RK4_WORK_LEN(WM_PLATFORM_STATES)];
    wm_real y[WM_PLATFORM_STATES], t = WM_R(0.0);
    int i;
    *thigh_err = 0.0;
    s.model = m;
    s.knee = &knee;
    s.knee_state = wm_knee_state_init();
    if (wm_platform_init(&s, t, y) != WM_OK || wm_platform_eval(&s, t, y, NULL, &o0) != WM_OK)
        return 1e9;
    for (i = 0; i < 200; ++i) {
        if (wm_platform_advance(&s, &t, WM_R(0.005) * (wm_real)(i + 1), WM_R(5e-5), y, work) != WM_OK)
            return 1e9;
        wm_platform_update(&s, t, y);
        if (wm_platform_eval(&s, t, y, NULL, &o) != WM_OK) return 1e9;
        if (fabs((double)(o.thigh - o.thigh_ref)) > *thigh_err) *thigh_err = fabs((double)(o.thigh - o.thigh_ref));
    }
    *books_scale = (double)y[WM_PLATFORM_E_ELECTRIC];
    return (double)(y[WM_PLATFORM_E_ELECTRIC] - ((o.e_mechanical - o0.e_mechanical) + (o.e_magnetic - o0.e_magnetic) +
                                                 y[WM_PLATFORM_E_LOSS] - y[WM_PLATFORM_E_LOAD] + y[WM_PLATFORM_E_KNEE]));
}

static void test_platform(void)
{
    wm_platform_t m = wm_platform_default();
    wm_platform_sim s;
    wm_platform_out of, od;
    wm_knee_t knee = wm_knee_default(WM_KNEE_SPRING);
    wm_real y[WM_PLATFORM_STATES];
    double err, scale, books;
    int c;
    SECTION("platform");
    CHECK_EQ_INT(wm_platform_check(&m), WM_OK);
    m.thigh_ref.n = 1;
    m.thigh_ref.a0 = WM_R(0.05);
    m.thigh_ref.b[0] = WM_R(0.3);
    m.hip_ref.n = 1;
    m.hip_ref.a[0] = WM_R(0.02);
    /* the books close in every condition, with and without the stance load */
    for (c = 0; c < 3; ++c) {
        int l;
        for (l = 0; l < 2; ++l) {
            m.condition = (wm_platform_condition)c;
            m.load = l ? stance_load : NULL;
            books = run_platform(&m, &err, &scale);
            CHECK(scale > 10.0);
            CHECK_NEAR(books, 0.0, TOL(1e-4, 0.5) * scale / 100.0);
            if (c != WM_PLATFORM_FORCE) CHECK_NEAR(err, 0.0, 1e-12);
        }
    }
    /* FORCE without load tracks within 0.01 deg (feed-forward on) */
    m.condition = WM_PLATFORM_FORCE;
    m.load = NULL;
    (void)run_platform(&m, &err, &scale);
    CHECK(err < 0.01 * 3.14159265358979323846 / 180.0);
    /* without the feed-forward the loops alone lag more */
    m.feed_forward = 0;
    {
        double err_fb;
        (void)run_platform(&m, &err_fb, &scale);
        CHECK(err_fb > 2.0 * err);
    }
    m.feed_forward = 1;
    /* at a state on the references (knee straight, currents at their feed-forward), FORCE's
       motor currents are DISPLACEMENT's solved ones, and both give the same shank acceleration */
    s.model = &m;
    s.knee = &knee;
    s.knee_state = wm_knee_state_init();
    CHECK_EQ_INT(wm_platform_init(&s, WM_R(0.3), y), WM_OK);
    {
        wm_real dyf[WM_PLATFORM_STATES], dyd[WM_PLATFORM_STATES];
        CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.3), y, dyf, &of), WM_OK);
        m.condition = WM_PLATFORM_DISPLACEMENT;
        CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.3), y, dyd, &od), WM_OK);
        CHECK_REL(of.i_thigh, od.i_thigh, TOL(1e-9, 1e-4));
        CHECK_REL(of.i_hip, od.i_hip, TOL(1e-9, 1e-4));
        CHECK_REL(of.tau_thigh, od.tau_thigh, TOL(1e-6, 1e-3)); /* the velocity PI adds 0 at rest error */
        CHECK_NEAR(dyf[WM_PLATFORM_SHANK_RATE], dyd[WM_PLATFORM_SHANK_RATE], TOL(1e-6, 1e-2));
        /* the carriage holds the leg: the screw's force is the weight of the leg and carriage
           plus their acceleration's share (checked at an instant the hip does not accelerate) */
        CHECK((double)od.f_screw > 0.0);
    }
    m.condition = WM_PLATFORM_DISPLACEMENT;
    m.hip_ref.n = 0;
    m.thigh_ref.n = 0;
    m.thigh_ref.a0 = WM_R(0.0);
    CHECK_EQ_INT(wm_platform_init(&s, WM_R(0.0), y), WM_OK);
    CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, &od), WM_OK);
    /* at rest, hanging straight: the screw carries (carriage + thigh + shank) g */
    CHECK_REL(od.f_screw, (8.0 + (double)(m.leg.seg[0].mass + m.leg.seg[1].mass)) * 9.81, TOL(1e-9, 1e-5));
    CHECK_NEAR(od.tau_thigh, 0.0, TOL(1e-9, 1e-4));
    /* its current: the screw torque back-driven at rest is the blend's midpoint, plus friction 0 */
    CHECK_REL(od.i_hip, (double)od.f_screw / (2.0 * 3.14159265358979323846 / 0.005) /
                            (0.5 * (0.90 + 1.0 / 0.80)) / 0.0603, TOL(1e-9, 1e-4));
    /* statuses */
    CHECK_EQ_INT(wm_platform_eval(NULL, WM_R(0.0), y, NULL, NULL), WM_EINVAL);
    y[WM_PLATFORM_SHANK] = WM_R(NAN);
    CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_ENONFINITE);
    m.leg.n = 3;
    CHECK_EQ_INT(wm_platform_check(&m), WM_EDOMAIN);
    {   /* a leg of three segments is refused by every function that would walk it as two; a
           sim without its knee or state is WM_EINVAL, an infinite time WM_ENONFINITE, h <= 0
           WM_EDOMAIN; the update of a sim that fails its evaluation changes nothing */
        wm_real t = WM_R(0.0), work[WM_RK4_WORK_LEN(WM_PLATFORM_STATES)];
        const wm_knee_t *knee = s.knee;
        const wm_knee_state before = s.knee_state;
        y[WM_PLATFORM_SHANK] = WM_R(0.0);
        CHECK_EQ_INT(wm_platform_design_servos(&m, WM_R(1500.0), WM_R(150.0), WM_R(15.0), WM_R(5.0), WM_R(5.0)),
                     WM_EDOMAIN);
        CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_EDOMAIN);
        CHECK_EQ_INT(wm_platform_init(&s, WM_R(0.0), y), WM_EDOMAIN);
        wm_platform_update(&s, WM_R(0.0), y);
        CHECK(!memcmp(&s.knee_state, &before, sizeof before));
        m.leg.n = 2;
        s.knee = NULL;
        CHECK_EQ_INT(wm_platform_eval(&s, WM_R(0.0), y, NULL, NULL), WM_EINVAL);
        CHECK_EQ_INT(wm_platform_advance(&s, &t, WM_R(0.01), WM_R(1e-4), y, work), WM_EINVAL);
        s.knee = knee;
        CHECK_EQ_INT(wm_platform_eval(&s, WM_R(INFINITY), y, NULL, NULL), WM_ENONFINITE);
        CHECK_EQ_INT(wm_platform_init(&s, WM_R(NAN), y), WM_ENONFINITE);
        CHECK_EQ_INT(wm_platform_init(&s, WM_R(0.0), NULL), WM_EINVAL);
        CHECK_EQ_INT(wm_platform_advance(&s, &t, WM_R(NAN), WM_R(1e-4), y, work), WM_ENONFINITE);
        CHECK_EQ_INT(wm_platform_advance(&s, &t, WM_R(0.01), WM_R(0.0), y, work), WM_EDOMAIN);
        CHECK_EQ_INT(wm_platform_advance(&s, &t, WM_R(0.01), WM_R(1e-4), y, NULL), WM_EINVAL);
        m.thigh_gear.ratio = WM_R(0.0); /* the design needs a transmission its check passes */
        CHECK_EQ_INT(wm_platform_design_servos(&m, WM_R(1500.0), WM_R(150.0), WM_R(15.0), WM_R(5.0), WM_R(5.0)),
                     WM_EDOMAIN);
        m = wm_platform_default();
    }
    m.leg.n = 2;
    m.condition = (wm_platform_condition)7;
    CHECK_EQ_INT(wm_platform_check(&m), WM_EDOMAIN);
}

int main(void)
{
    test_motor();
    test_transmissions();
    test_pi();
    test_servo();
    test_platform();
    return CHECK_DONE();
}
