/* A firmware-like translation unit: the hot-path calls a prosthesis controller makes at 1 kHz,
   each behind an external function so that `make size` can measure them on Cortex-M4F and
   `make cross` can compile them for freestanding RISC-V (no libc: math wrappers given as
   compiler builtins, which is how a user substitutes their own). */
#ifdef WM_PROBE_FREESTANDING
#define WM_NO_MATH_H
#define wm_sin __builtin_sinf
#define wm_cos __builtin_cosf
#define wm_tan __builtin_tanf
#define wm_asin __builtin_asinf
#define wm_acos __builtin_acosf
#define wm_atan2 __builtin_atan2f
#define wm_sqrt __builtin_sqrtf
#define wm_exp __builtin_expf
#define wm_log __builtin_logf
#define wm_pow __builtin_powf
#define wm_fabs __builtin_fabsf
#define wm_floor __builtin_floorf
#define wm_fmod __builtin_fmodf
#define wm_tanh __builtin_tanhf
#define wm_isfinite(x) __builtin_isfinite(x)
#endif
#include "../walkmech.h"
#include "../cmg.h"
#include "../muscle.h"
#include "../prosthesis.h"

wm_force probe_damper(const wm_coulomb_viscous_t *p, wm_real v);
wm_force probe_damper(const wm_coulomb_viscous_t *p, wm_real v)
{
    return wm_damper_coulomb_viscous(p, v);
}

wm_force probe_contact(const wm_hunt_crossley_t *p, wm_real d, wm_real dd);
wm_force probe_contact(const wm_hunt_crossley_t *p, wm_real d, wm_real dd)
{
    return wm_contact_hunt_crossley(p, d, dd);
}

wm_force probe_stiction(const wm_stiction_t *p, wm_stiction_state *s, wm_real v, wm_real f);
wm_force probe_stiction(const wm_stiction_t *p, wm_stiction_state *s, wm_real v, wm_real f)
{
    return wm_friction_stiction(p, s, v, f);
}

wm_real probe_fourier(const wm_fourier_t *p, wm_real q);
wm_real probe_fourier(const wm_fourier_t *p, wm_real q) { return wm_fourier_eval(p, q, NULL, NULL); }

wm_force probe_pd(const wm_pd_t *p, wm_real qr, wm_real qdr, wm_real q, wm_real qd);
wm_force probe_pd(const wm_pd_t *p, wm_real qr, wm_real qdr, wm_real q, wm_real qd)
{
    return wm_pd_torque(p, qr, qdr, q, qd);
}

wm_status probe_rk4(const wm_rk4 *s, wm_real t, wm_real h, const wm_real *y, wm_real *out);
wm_status probe_rk4(const wm_rk4 *s, wm_real t, wm_real h, const wm_real *y, wm_real *out)
{
    return wm_rk4_step(s, t, h, y, out);
}

wm_status probe_muscle(const wm_muscle_t *m, const wm_muscle_shape_t *s, wm_real l_mtu, wm_real l_ce,
                       wm_real a, wm_muscle_rate *out);
wm_status probe_muscle(const wm_muscle_t *m, const wm_muscle_shape_t *s, wm_real l_mtu, wm_real l_ce,
                       wm_real a, wm_muscle_rate *out)
{
    return wm_muscle_derivative(m, s, l_mtu, l_ce, a, out);
}

wm_real probe_cmg(const wm_cmg_t *c, const wm_cmg_gains_t *g, wm_cmg_pi_state *s, wm_real gamma,
                  wm_real rate, wm_vec3 w);
wm_real probe_cmg(const wm_cmg_t *c, const wm_cmg_gains_t *g, wm_cmg_pi_state *s, wm_real gamma,
                  wm_real rate, wm_vec3 w)
{
    return wm_cmg_controller_step(c, g, s, WM_CMG_WALK_SWING, gamma, rate, w, NULL, WM_R(1e-3));
}

int probe_trip(const wm_trip_t *p, const wm_trip_filters *f, wm_trip_state *s, wm_real ap, wm_real ml);
int probe_trip(const wm_trip_t *p, const wm_trip_filters *f, wm_trip_state *s, wm_real ap, wm_real ml)
{
    return wm_trip_step(p, f, s, ap, ml);
}

wm_real probe_atk(const wm_atk_t *p, wm_stiction_state *st, wm_real k, wm_real kd, wm_real tau);
wm_real probe_atk(const wm_atk_t *p, wm_stiction_state *st, wm_real k, wm_real kd, wm_real tau)
{
    return wm_atk_torque(p, st, k, kd, tau).tau;
}

wm_real probe_r3r60(const wm_r3r60_t *p, wm_real k, wm_real kd);
wm_real probe_r3r60(const wm_r3r60_t *p, wm_real k, wm_real kd)
{
    return wm_r3r60_knee(p, k, kd, WM_R(0.0), WM_R(0.0)).tau_knee;
}
