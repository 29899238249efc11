/* A consumer of the installed or embedded library: one spring force, one RK4 step and the
   whole-body header's walker (every header of headers.txt reached through bodies.h). Prints
   "consumer ok" and exits 0 when the answers are the hand values. */
#include <stdio.h>

#include "bodies.h"

static wm_status decay(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = -y[0];
    return WM_OK;
}

int main(void)
{
    wm_real y[1] = {1.0}, work[WM_RK4_WORK_LEN(1)];
    const wm_rk4 s = wm_rk4_make(1, decay, NULL, work);
    const wm_spring_t sp = {2000.0, 0.1, 0.0, WM_SPRING_BIDIRECTIONAL};
    wm_real f;
    /* RK4 on y' = -y, h = 0.1: 1 - h + h^2/2 - h^3/6 + h^4/24 = 0.9048375 */
    if (wm_rk4_step(&s, 0.0, 0.1, y, y) != WM_OK || y[0] < 0.904837 || y[0] > 0.904838) return 1;
    f = wm_spring_linear(&sp, 0.15).f; /* 2000 N/m x 5 cm = 100 N */
    if (f < 99.999 || f > 100.001) return 1;
    {
        static wm_walker_t w; /* Geyer's 80 kg walker: 53.5 + 2 (8.5 + 3.5 + 1.25) */
        if (wm_walker_default(&w) != WM_OK || wm_walker_check(&w) != WM_OK) return 1;
        if (wm_walker_mass(&w) < 79.999 || wm_walker_mass(&w) > 80.001) return 1;
    }
    printf("consumer ok\n");
    return 0;
}
