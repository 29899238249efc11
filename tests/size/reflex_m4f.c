/* Both legs' Geyer-Herr reflex controllers (muscle.h) on the Cortex-M4F for 1000 samples,
   stance and swing alternating, timed by SysTick under `qemu-system-arm -icount shift=0`: QEMU
   then advances its clock 1 ns an instruction and the mps2-an386's SysTick counts at 25 MHz,
   so instructions = ticks x 40 (tests/bench.sh calibrates the 40 with a loop of known length).
   The instruction count is the proxy for cycles. */
#include <stdio.h>
#include <stdint.h>
#include <string.h>
#include "../../muscle.h"
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
static wm_reflex_state s[2];
int main(void)
{
    const wm_reflex_t r = wm_reflex_default();
    wm_reflex_in in[2];
    wm_real stim[7], sum = 0;
    int k, leg, m, n = 1000;
    uint32_t t0, t1;
    memset(in, 0, sizeof in);
    for (leg = 0; leg < 2; ++leg) {
        for (m = 0; m < 7; ++m) { in[leg].force[m] = WM_R(0.3); in[leg].length[m] = WM_R(0.9); }
        in[leg].load = WM_R(0.8);
        wm_reflex_init(&r, WM_R(0.001), &in[leg], &s[leg]);
    }
    SYST_RVR = 0xFFFFFFu; SYST_CVR = 0; SYST_CSR = 5u; /* processor clock, no interrupt */
    t0 = SYST_CVR;
    for (k = 0; k < n; ++k)
        for (leg = 0; leg < 2; ++leg) {
            in[leg].contact = ((k / 500) + leg) % 2 == 0;
            in[leg].contact_contra = !in[leg].contact;
            in[leg].trunk = WM_R(0.1) + WM_R(1e-4) * (wm_real)(k % 100);
            wm_reflex_step(&r, &s[leg], &in[leg], stim);
            sum += stim[6];
        }
    t1 = SYST_CVR;
    printf("ticks %lu sum %g\n", (unsigned long)((t0 - t1) & 0xFFFFFFu), (double)sum);
    return 0;
}
