/* SysTick ticks for 1,000,000 instructions under qemu -icount shift=0 (tests/bench.sh). */
#include <stdio.h>
#include <stdint.h>
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
int main(void)
{
    uint32_t t0, t1;
    register uint32_t n __asm__("r0") = 500000u; /* 2 instructions an iteration: 1,000,000 */
    SYST_RVR = 0xFFFFFFu; SYST_CVR = 0; SYST_CSR = 5u;
    t0 = SYST_CVR;
    __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n));
    t1 = SYST_CVR;
    printf("ticks %lu for 1000000 instructions\n", (unsigned long)((t0 - t1) & 0xFFFFFFu));
    return 0;
}
