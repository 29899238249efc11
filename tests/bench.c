/* bench.c - the hot-path calls that `make bench` measures: `bench NAME COUNT` calls NAME COUNT
   times on varying input. make bench runs it under valgrind's callgrind at two counts and
   reports the difference per call (instructions: repeatable, unlike timings). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../cmg.h"
#include "../muscle.h"
#include "../prosthesis.h"

static volatile double sink;

static wm_status osc(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[1];
    dy[1] = -y[0];
    return WM_OK;
}

int main(int argc, char **argv)
{
    const char *name = argc > 1 ? argv[1] : "";
    long n = argc > 2 ? atol(argv[2]) : 1000, i;
    wm_real acc = WM_R(0.0);
    wm_coulomb_viscous_t cv = wm_r3r60_swing_element(0).damp;
    wm_hunt_crossley_t hc = {WM_R(2e6), WM_R(1.5), WM_R(1e6)};
    wm_muscle_shape_t sh = wm_muscle_shape_default();
    const wm_muscle_t *sol = wm_muscle_params(WM_MUSCLE_SOL);
    wm_leg_t leg;
    wm_cmg_t cmg = wm_cmg_default();
    wm_cmg_gains_t g = wm_cmg_gains_default();
    wm_cmg_pi_state pis = {WM_R(0.0)};
    wm_atk_t at = wm_atk_default(WM_ATK_SPRING_11KN);
    wm_stiction_state st = {WM_SLIP, WM_R(0.0)};
    wm_trip_t trip = wm_trip_default();
    wm_trip_filters tf;
    wm_trip_state ts;
    wm_real y[2] = {WM_R(1.0), WM_R(0.0)}, work[WM_RK4_WORK_LEN(2)];
    wm_rk4 s = wm_rk4_make(2, osc, NULL, work);
    leg.n = 3;
    leg.gravity = WM_R(9.81);
    for (i = 0; i < 3; ++i) {
        leg.seg[i].mass = WM_R(2.0);
        leg.seg[i].inertia = WM_R(0.05);
        leg.seg[i].com = wm_vec2_make(WM_R(0.0), WM_R(-0.2));
        leg.seg[i].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.4));
    }
    (void)wm_trip_init(&trip, &tf, &ts);
    for (i = 0; i < n; ++i) {
        const wm_real u = WM_R(1e-3) * (wm_real)(i % 1000);
        if (!strcmp(name, "damper_3r60")) acc += wm_damper_coulomb_viscous(&cv, u - WM_R(0.5)).f;
        else if (!strcmp(name, "hunt_crossley")) acc += wm_contact_hunt_crossley(&hc, WM_R(0.01) * u, u).f;
        else if (!strcmp(name, "atk_knee")) acc += wm_atk_torque(&at, &st, u, WM_R(2.0) * u - WM_R(1.0), WM_R(0.0)).tau;
        else if (!strcmp(name, "muscle_derivative")) {
            wm_muscle_rate r;
            (void)wm_muscle_derivative(sol, &sh, WM_R(0.3) + WM_R(0.01) * u, WM_R(0.04), WM_R(0.5), &r);
            acc += r.l_ce_dot;
        } else if (!strcmp(name, "cmg_controller")) {
            acc += wm_cmg_controller_step(&cmg, &g, &pis, WM_CMG_WALK_SWING, cmg.gamma0, u,
                                          wm_vec3_make(WM_R(0.0), u, WM_R(0.1)), NULL, WM_R(1e-3));
        } else if (!strcmp(name, "trip_step")) acc += (wm_real)wm_trip_step(&trip, &tf, &ts, WM_R(100.0) * u, u);
        else if (!strcmp(name, "leg3_forward")) {
            wm_real q[3] = {u, WM_R(0.5) * u, -u}, qd[3] = {u, u, u}, Q[3] = {u, u, u}, qdd[3] = {0};
            wm_hip_t hip;
            hip.p = hip.v = hip.a = wm_vec2_make(WM_R(0.0), WM_R(0.0));
            (void)wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd, NULL);
            acc += qdd[2];
        } else if (!strcmp(name, "rk4_step_osc")) {
            (void)wm_rk4_step(&s, u, WM_R(1e-3), y, y);
            acc += y[0];
        } else {
            fprintf(stderr, "unknown bench %s\n", name);
            return 2;
        }
    }
    sink = (double)acc;
    return 0;
}
