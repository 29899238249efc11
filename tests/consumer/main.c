/* A consumer of the installed or embedded library: one knee torque and one RK4 step. Prints
   "consumer ok" and exits 0 when the answers are the hand values. */
#include <stdio.h>

#include "prosthesis.h"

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
    printf("consumer ok\n");
    return 0;
}
