/* fuzz.c - libFuzzer harness (`make fuzz`): drives the laws, the muscle derivative, the leg
   dynamics and the CMG controller with arbitrary finite inputs of physical magnitude (|x| <= 1e6)
   and valid parameters, and aborts on a non-finite result: finite valid input must never give
   NaN or Inf. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../cmg.h"
#include "../muscle.h"
#include "../prosthesis.h"

static double take(const uint8_t **p, size_t *n)
{
    double x = 0.0;
    if (*n >= sizeof x) {
        memcpy(&x, *p, sizeof x);
        *p += sizeof x;
        *n -= sizeof x;
    }
    if (!isfinite(x)) x = 0.0;
    if (x > 1e6) x = 1e6;
    if (x < -1e6) x = -1e6;
    return x;
}

static void must(int ok)
{
    if (!ok) abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const uint8_t *p = data;
    size_t n = size;
    int which;
    double a, b, c, d;
    if (n < 1) return 0;
    which = data[0] % 8;
    ++p;
    --n;
    a = take(&p, &n);
    b = take(&p, &n);
    c = take(&p, &n);
    d = take(&p, &n);
    switch (which) {
    case 0: {
        wm_coulomb_viscous_t cv = wm_r3r60_swing_element((int)(size & 1)).damp;
        wm_force f = wm_damper_coulomb_viscous(&cv, a);
        must(isfinite(f.f) && isfinite(f.df_dv));
        break;
    }
    case 1: {
        wm_hunt_crossley_t hc = {2e6, 1.5, 1e6};
        wm_force f = wm_contact_hunt_crossley(&hc, a * 1e-6, b); /* penetrations up to 1 m */
        must(isfinite(f.f) && f.f >= 0.0 && isfinite(f.df_dx) && isfinite(f.df_dv));
        break;
    }
    case 2: {
        wm_muscle_shape_t sh = wm_muscle_shape_default();
        const wm_muscle_t *m = wm_muscle_params((wm_muscle_id)((size_t)fabs(c) % WM_MUSCLE_COUNT));
        wm_muscle_rate r;
        wm_metabolic e;
        if (wm_muscle_derivative(m, &sh, fabs(a) * 1e-6 + 0.01, fabs(b) * 1e-6 + 1e-4,
                                 fmod(fabs(d), 1.0), &r) == WM_OK) {
            must(isfinite(r.l_ce_dot) && isfinite(r.f_mtu) && isfinite(r.f_ce));
            e = wm_muscle_metabolic_rate(m, fmod(fabs(c), 1.0), fmod(fabs(d), 1.0), &r);
            must(isfinite(e.total) && e.total >= 0.0);
        }
        break;
    }
    case 3: {
        wm_atk_t at = wm_atk_default(WM_ATK_SPRING_11KN);
        wm_stiction_state st = {(size & 2) ? WM_STICK : WM_SLIP, c};
        wm_atk_out o = wm_atk_torque(&at, &st, fmod(a, 10.0), b, c);
        must(isfinite(o.tau));
        break;
    }
    case 4: {
        wm_leg_t leg;
        wm_hip_t hip;
        wm_real q[3] = {a, b, c}, qd[3] = {d * 1e-3, a * 1e-3, b * 1e-3}, Q[3] = {c, d, a}, qdd[3];
        int i;
        leg.n = 3;
        leg.gravity = 9.81;
        for (i = 0; i < 3; ++i) {
            leg.seg[i].mass = 1.0 + i;
            leg.seg[i].inertia = 0.01;
            leg.seg[i].com = wm_vec2_make(0.01 * i, -0.2);
            leg.seg[i].distal = wm_vec2_make(0.0, -0.4);
        }
        hip.p = wm_vec2_make(0.0, 1.0);
        hip.v = wm_vec2_make(1.0, 0.0);
        hip.a = wm_vec2_make(d * 1e-3, c * 1e-3);
        if (wm_leg_forward_dynamics(&leg, &hip, q, qd, Q, NULL, qdd, NULL) == WM_OK)
            for (i = 0; i < 3; ++i) must(isfinite(qdd[i]));
        break;
    }
    case 5: {
        wm_cmg_t cm = wm_cmg_default();
        wm_cmg_gains_t g = wm_cmg_gains_default();
        wm_cmg_pi_state s = {fmod(d, 100.0)};
        wm_cmg_fall_in in = {a, b, c, 0.9, 1, 0};
        wm_real u = wm_cmg_controller_step(&cm, &g, &s, (wm_cmg_mode)(size % 3), fmod(a, 7.0), b,
                                           wm_vec3_make(c, d, a), &in, 1e-3);
        must(isfinite(u) && fabs(u) <= cm.tau_max && isfinite(s.integral));
        break;
    }
    case 6: {
        wm_walkmech_t w = wm_walkmech_default();
        wm_walkmech_contact g;
        w.contact_printed = (int)(size & 1);
        g = wm_walkmech_foot_contact(&w, wm_vec2_make(0.0, a * 1e-6), b, wm_vec2_make(c * 1e-3, d * 1e-3),
                                     a * 1e-3, 0.0);
        must(isfinite(g.force.x) && isfinite(g.force.z) && isfinite(g.moment) && isfinite(g.power));
        must(isfinite(wm_walkmech_c2(&w, a * 1e-6).f) && isfinite(wm_walkmech_c2_energy(&w, a * 1e-6)));
        break;
    }
    default: {
        wm_fourier_t f;
        int k;
        f.n = 8;
        f.a0 = a;
        f.w = fmod(b, 100.0);
        for (k = 0; k < 8; ++k) {
            f.a[k] = c / (k + 1);
            f.b[k] = d / (k + 1);
        }
        {
            wm_real d1, d2, v = wm_fourier_eval(&f, fmod(a, 1e3), &d1, &d2);
            must(isfinite(v) && isfinite(d1) && isfinite(d2));
        }
        break;
    }
    }
    return 0;
}
