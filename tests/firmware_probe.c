/* A firmware-like translation unit: the hot-path laws a prosthesis controller calls at 1 kHz,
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
