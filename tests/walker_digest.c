/* walker_digest.c - the reflex walker's final state after a run, as exact hex, for the
   reproducibility check of tests/run.sh: the same source built at -O0 and at -O2 (and rerun)
   must print the same digits (Timmers found his gait numerically sensitive across computers;
   ours is bitwise the same across optimisation levels and reruns). Runs the parameters of
   data/walker_params.txt for argv[1] s; with --published after it, Geyer's model, printing the
   walked time and speed (tests/run.sh runs that in the float build), with --walked the shipped
   file's walked time and speed, with --walkmech those of data/amputee_walkmech_params.txt on the
   WalkMECH amputee, with --amputee FILE those of an amputee's set FILE. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../examples/walker_params.h"

static wm_walker_work work;
static wm_walker_result result;

int main(int argc, char **argv)
{
    static wm_walker_t w;
    const double seconds = argc > 1 ? atof(argv[1]) : 2.0;
    unsigned long long h = 1469598103934665603ull; /* FNV-1a over the state's bytes */
    size_t i;
    (void)wm_walker_default(&w);
    if (argc > 2 && !strcmp(argv[2], "--published")) { /* Geyer's model: the walk in this build */
        (void)wm_walker_run(&w, NULL, (wm_real)seconds, &work, &result, NULL, NULL);
        printf("walked_s = %.3f s\nspeed = %.4f m/s\n", (double)result.t_end, (double)result.speed);
        return result.status != WM_OK;
    }
    if (argc > 2 && !strcmp(argv[2], "--walkmech")) { /* the WalkMECH amputee's shipped set */
        const wm_walkmech_leg_t leg = wm_walkmech_leg_default();
        (void)wm_walker_amputee(&w);
        (void)wm_walker_use_walkmech(&w, &leg);
        if (walker_params_read("data/amputee_walkmech_params.txt", &w) < 0) return 1;
        (void)wm_walker_run(&w, NULL, (wm_real)seconds, &work, &result, NULL, NULL);
        printf("walked_s = %.3f s\nspeed = %.4f m/s\n", (double)result.t_end, (double)result.speed);
        return result.status != WM_OK;
    }
    if (argc > 3 && !strcmp(argv[2], "--amputee")) { /* an amputee's set, the file argv[3] */
        (void)wm_walker_amputee(&w);
        if (walker_params_read(argv[3], &w) < 0) return 1;
        (void)wm_walker_run(&w, NULL, (wm_real)seconds, &work, &result, NULL, NULL);
        printf("walked_s = %.3f s\nspeed = %.4f m/s\n", (double)result.t_end, (double)result.speed);
        return result.status != WM_OK;
    }
    if (walker_params_read("data/walker_params.txt", &w) < 0) return 1;
    (void)wm_walker_run(&w, NULL, seconds, &work, &result, NULL, NULL);
    if (argc > 2 && !strcmp(argv[2], "--walked")) {
        printf("walked_s = %.3f s\nspeed = %.4f m/s\n", (double)result.t_end, (double)result.speed);
        return result.status != WM_OK;
    }
    for (i = 0; i < sizeof result.y; ++i) {
        h ^= ((const unsigned char *)result.y)[i];
        h *= 1099511628211ull;
    }
    printf("%016llx t %a x %a metabolic %a\n", h, result.t_end, result.y[0], result.metabolic);
    return 0;
}
