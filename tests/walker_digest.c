/* walker_digest.c - the reflex walker's final state after a run, as exact hex, for the
   reproducibility check of tests/run.sh: the same source built at -O0 and at -O2 (and rerun)
   must print the same digits (Timmers found his gait numerically sensitive across computers;
   ours is bitwise the same across optimisation levels and reruns). Runs the parameters of
   data/walker_params.txt (or Geyer's published set if the file is absent) for argv[1] s. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../examples/walker.h"

static walker_work work;
static walker_result result;

int main(int argc, char **argv)
{
    walker_t w = walker_default();
    char line[256], name[64];
    double v, seconds = argc > 1 ? atof(argv[1]) : 2.0;
    FILE *f = fopen("data/walker_params.txt", "r");
    unsigned long long h = 1469598103934665603ull; /* FNV-1a over the state's bytes */
    size_t i;
    if (f) {
        while (fgets(line, sizeof line, f))
            if (line[0] != '#' && sscanf(line, "%63s %lf", name, &v) == 2)
                (void)walker_param_set_named(&w, name, v);
        fclose(f);
    }
    (void)walker_run(&w, NULL, seconds, &work, &result, NULL, NULL);
    for (i = 0; i < sizeof result.y; ++i) {
        h ^= ((const unsigned char *)result.y)[i];
        h *= 1099511628211ull;
    }
    printf("%016llx t %a x %a metabolic %a\n", h, result.t_end, result.y[0], result.metabolic);
    return 0;
}
