/* natural_frequency.c - Timmers App. D-1 and D-2-1: the CMG's inertia and the natural
   frequencies of the healthy shank-foot, the prosthetic shank-foot and the prosthetic
   shank-foot with the CMG, from Table A-1 data, by the parallel-axis theorem (prosthesis.h)
   and the CMG model (cmg.h).

   Timmers' D-15 prints the foot at d_f = 0.4 m, but 0.46 m (as in D-16) is what gives its
   I_H = 0.46 kg m^2 (reading 7); the CMG sits 0.05 m below the shank's centre of mass
   (the author's parameter file), at 0.25 m, with its inertia about y at gamma0 = -70 deg.
   Printed in Timmers: 5.22, 4.74 and 5.27 rad/s; I_ss 1.2e-3, I_tt 6.02e-4, I_C,y 0.0011.

   Usage: natural_frequency   Ends with summary lines `name = value unit`. */
#include <stdio.h>

#include "cmg.h"
#include "prosthesis.h"
#include "cli.h"

static double simulated_s; /* the simulated time of every run, s (the summary's last line) */

static double report(const char *name, const wm_body_t *parts, int n)
{
    wm_body_t b = wm_pendulum_combine(parts, n);
    wm_real w = WM_R(0.0);
    if (wm_pendulum_frequency(&b, WM_R(9.81), &w) != WM_OK) return -1.0;
    printf("I_%s_kgm2 = %.5f kg m^2\n", name, (double)b.inertia);
    printf("d_%s_m = %.4f m\n", name, (double)b.d);
    printf("omega_%s = %.4f rad/s\n", name, (double)w);
    return (double)w;
}

static const char usage[] =
    "usage: natural_frequency\n  the prosthetic shank-foot's natural frequency with and without the CMG (Timmers)\n";

int main(int argc, char **argv)
{
    cli_args(argc, argv, usage, 0, NULL);
    wm_cmg_t cmg = wm_cmg_default();
    wm_real I[9];
    /* Table A-1: mass (kg), inertia about y (kg m^2), distance from the knee (m) */
    wm_body_t healthy[2] = {{WM_R(3.5), WM_R(0.05), WM_R(0.2)}, {WM_R(1.25), WM_R(0.005), WM_R(0.46)}};
    wm_body_t prosthetic[3] = {{WM_R(0.2), WM_R(0.002), WM_R(0.2)},
                               {WM_R(0.55), WM_R(0.0016667), WM_R(0.46)},
                               {WM_R(0.0), WM_R(0.0), WM_R(0.0)}};
    wm_cmg_inertia_matrix(&cmg, cmg.gamma0, I);
    prosthetic[2].mass = cmg.mass;
    prosthetic[2].inertia = I[4];
    prosthetic[2].d = prosthetic[0].d + cmg.d_below_com;
    printf("I_ss_kgm2 = %.4e kg m^2\n", (double)wm_cmg_inertia_ss(&cmg));
    printf("I_tt_kgm2 = %.4e kg m^2\n", (double)wm_cmg_inertia_tt(&cmg));
    printf("I_C_gamma0_y_kgm2 = %.4e kg m^2\n", (double)I[4]);
    {
        /* Timmers App. D-2-1's printed frequencies, to their two decimals */
        static const char *names[3] = {"H", "P", "C"};
        static const double printed[3] = {5.22, 4.74, 5.27};
        double w[3];
        int k;
        if ((w[0] = report("H", healthy, 2)) < 0.0 || (w[1] = report("P", prosthetic, 2)) < 0.0 ||
            (w[2] = report("C", prosthetic, 3)) < 0.0)
            return 1;
        for (k = 0; k < 3; ++k) {
            printf("omega_%s_printed = %.2f rad/s\n", names[k], printed[k]);
            printf("omega_%s_reproduced = %d (%.4f against %.2f rad/s)\n", names[k],
                   fabs(w[k] - printed[k]) <= 0.005, w[k], printed[k]);
        }
    }
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
