/* reflex_walker.c - Geyer & Herr 2010's muscle-reflex walker on the library's biped (Timmers's
   healthy model, Tables II-III at 1.2 m/s), from parameters kept in the repository.

   The walker (examples/walker.h) is the seven-segment biped with seven Geyer muscles a leg
   and the library's reflex controller at 1 kHz. It walks from the parameters in
   data/walker_params.txt (CMA-ES from Geyer's published set: examples/python/reflex_optimize.py
   writes them; its header says how), or from the published set itself (--published).
   Prints a line per simulated second, then the gait beside Timmers's healthy model M_H at
   1.2 m/s (Tables II and III; the first four steps left out, as Timmers does).

   Usage: reflex_walker [out.csv] [--params FILE | --published] [--duration S]
          reflex_walker --list [--published]          the parameters, "name value" a line
          reflex_walker --cost S [--by-distance] [--params FILE]   the optimiser's server:
                        reads parameter vectors (WALKER_PARAMS numbers a line, on stdin),
                        answers each with the cost of an S-second run (Timmers eq 3, or its
                        variant by distance), the walked time and the distance
   Ends with summary lines `name = value unit`. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "walker.h"

static walker_work work;
static walker_result result;

/* "name value" lines (walkmech.optimize.write_parameters); the number of names set, or -1 */
static int read_params(const char *path, walker_t *w)
{
    char line[256], name[64];
    double v;
    int found = 0;
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || sscanf(line, "%63s %lf", name, &v) != 2) continue;
        found += walker_param_set_named(w, name, (wm_real)v);
    }
    fclose(f);
    return found;
}

/* The --cost server: one line of parameters in, "cost walked_s" out. */
static int serve_costs(const walker_t *base, double duration, int by_distance)
{
    char line[4096];
    while (fgets(line, sizeof line, stdin)) {
        walker_t w = *base;
        wm_real p[WALKER_PARAMS];
        char *s = line, *end;
        int i;
        for (i = 0; i < WALKER_PARAMS; ++i, s = end) {
            p[i] = (wm_real)strtod(s, &end);
            if (end == s) break;
        }
        if (i < WALKER_PARAMS) {
            printf("nan 0\n");
        } else {
            walker_params_set(&w, p);
            if (walker_check(&w) != WM_OK) {
                printf("%.17g 0\n", 1e7);
            } else {
                (void)walker_run(&w, NULL, (wm_real)duration, &work, &result, NULL, NULL);
                printf("%.17g %.6f %.6f\n", (double)walker_cost(&w, &result, (wm_real)duration, by_distance),
                       (double)result.t_end, (double)result.distance);
            }
        }
        fflush(stdout);
    }
    return 0;
}

typedef struct log_ctx {
    FILE *csv;
    int n;
} log_ctx;

static void observe(void *ctx, wm_real t, const wm_real *y, const wm_biped_out *o,
                    const wm_real stim[2][WALKER_MUSCLES])
{
    log_ctx *c = (log_ctx *)ctx;
    int i;
    if (c->n % 1000 == 0 && c->n > 0)
        printf("t %5.1f s  hips x %6.2f m  z %.3f m  trunk %5.1f deg\n", (double)t, (double)y[0],
               (double)y[1], (double)(-y[2] / WM_DEG));
    if (c->csv && c->n % 5 == 0) {
        fprintf(c->csv, "%.4f,%.5f,%.5f,%.3f", (double)t, (double)y[0], (double)y[1],
                (double)(-y[2] / WM_DEG));
        for (i = 0; i < 6; ++i) fprintf(c->csv, ",%.3f", (double)(o->joint[i] / WM_DEG));
        for (i = 0; i < 2; ++i)
            fprintf(c->csv, ",%.2f,%.2f", (double)o->grf[i].x, (double)o->grf[i].z);
        for (i = 0; i < 2 * WALKER_MUSCLES; ++i)
            fprintf(c->csv, ",%.4f", (double)stim[i / WALKER_MUSCLES][i % WALKER_MUSCLES]);
        for (i = 0; i < 6; ++i) {
            const wm_vec2 p = wm_mb_point(work.eval.kin, i + 1, wm_vec2_make(0, 0), NULL);
            fprintf(c->csv, ",%.4f,%.4f", (double)p.x, (double)p.z);
        }
        fprintf(c->csv, "\n");
    }
    ++c->n;
}

/* Means over the stances from the fifth step on (Timmers sec II-G leaves out the first four). */
static void gait_summary(const walker_result *r, double out[9])
{
    const int skip = 2; /* strides a leg: four steps */
    double sum[9] = {0};
    int n[9] = {0}, leg, i, k;
    for (leg = 0; leg < 2; ++leg) {
        wm_gait_timing g;
        const int o = 1 - leg;
        if (r->n_td[leg] > skip + 1 &&
            wm_gait_timing_compute(r->td[leg] + skip, r->n_td[leg] - skip, r->lo[leg],
                                   r->n_lo[leg], r->td[o], r->n_td[o], r->lo[o], r->n_lo[o],
                                   &g) == WM_OK && g.strides > 0) {
            sum[0] += g.stance, ++n[0];
            sum[1] += g.swing, ++n[1];
            sum[2] += g.double_stance, ++n[2];
            sum[3] += g.step, ++n[3];
        }
        for (i = skip; i < r->n_td[leg] - 1 && i < r->n_lo[leg]; ++i) {
            const double v[5] = {wm_gait_step_length(r->td_heel[leg][i], r->td_other_heel[leg][i]),
                                 r->pa_max[leg][i], r->px_b[leg][i], r->px_p[leg][i], r->pz[leg][i]};
            for (k = 0; k < 5; ++k) sum[4 + k] += v[k], ++n[4 + k];
        }
    }
    for (k = 0; k < 9; ++k) out[k] = n[k] ? sum[k] / n[k] : NAN;
}

int main(int argc, char **argv)
{
    walker_t w = walker_default();
    const char *csv_path = NULL, *params = "data/walker_params.txt";
    double duration = 20.0, cost_duration = 0.0, gait[9], wall, mass;
    int i, published = 0, list = 0, by_distance = 0;
    log_ctx lc = {NULL, 0};
    clock_t c0;
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--params") && i + 1 < argc) params = argv[++i];
        else if (!strcmp(argv[i], "--published")) published = 1;
        else if (!strcmp(argv[i], "--list")) list = 1;
        else if (!strcmp(argv[i], "--by-distance")) by_distance = 1;
        else if (!strcmp(argv[i], "--duration") && i + 1 < argc) duration = atof(argv[++i]);
        else if (!strcmp(argv[i], "--cost") && i + 1 < argc) cost_duration = atof(argv[++i]);
        else csv_path = argv[i];
    }
    if (!published) {
        const int n = read_params(params, &w);
        if (n < 0 && cost_duration <= 0.0) {
            fprintf(stderr, "cannot open %s (run from the repository's top folder, or pass "
                            "--published)\n", params);
            return 1;
        }
        if (cost_duration <= 0.0 && !list) printf("parameters: %s (%d of %d set)\n", params, n, WALKER_PARAMS);
    } else if (!list && cost_duration <= 0.0) {
        printf("parameters: Geyer's published set (wm_reflex_default, nms_model_MechInit)\n");
    }
    if (cost_duration > 0.0) return serve_costs(&w, cost_duration, by_distance);
    if (list) {
        wm_real p[WALKER_PARAMS];
        walker_params_get(&w, p);
        for (i = 0; i < WALKER_PARAMS; ++i) printf("%s %.17g\n", walker_param_name(i), (double)p[i]);
        return 0;
    }
    if (csv_path) {
        lc.csv = fopen(csv_path, "w");
        if (lc.csv) {
            fprintf(lc.csv, "t,x,z,trunk_deg,hip_R,knee_R,ankle_R,hip_L,knee_L,ankle_L,"
                            "fx_R,fz_R,fx_L,fz_L");
            for (i = 0; i < 2 * WALKER_MUSCLES; ++i)
                fprintf(lc.csv, ",stim_%s_%s", i < WALKER_MUSCLES ? "R" : "L",
                        walker_muscle_name(i % WALKER_MUSCLES));
            fprintf(lc.csv, ",thigh_R_x,thigh_R_z,shank_R_x,shank_R_z,foot_R_x,foot_R_z,"
                            "thigh_L_x,thigh_L_z,shank_L_x,shank_L_z,foot_L_x,foot_L_z\n");
        }
    }
    c0 = clock();
    (void)walker_run(&w, NULL, (wm_real)duration, &work, &result, observe, &lc);
    wall = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (lc.csv) fclose(lc.csv);
    gait_summary(&result, gait);
    mass = (double)(w.body.hat.mass + 2 * (w.body.thigh[0].mass + w.body.shank[0].mass +
                                           w.body.foot[0].mass));
    printf("\n%s after %.2f s (%d and %d steps), status %d\n",
           result.fell ? "fell" : "walking", (double)result.t_end, result.n_td[0], result.n_td[1],
           (int)result.status);
    printf("\n%-22s %10s %14s\n", "gait (1.2 m/s)", "ours", "Timmers M_H");
    printf("%-22s %10.3f %14s\n", "speed m/s", (double)result.speed, "1.2 (target)");
    printf("%-22s %10.3f %14.2f\n", "stance s", gait[0], 0.65);
    printf("%-22s %10.3f %14.2f\n", "swing s", gait[1], 0.47);
    printf("%-22s %10.3f %14.2f\n", "double stance s", gait[2], 0.09);
    printf("%-22s %10.3f %14.2f\n", "step time s", gait[3], 0.56);
    printf("%-22s %10.3f %14.2f\n", "step length m", gait[4], 0.68);
    printf("%-22s %10.3f %14.2f\n", "peak ankle power W/kg", gait[5], 1.06);
    printf("%-22s %10.3f %14.2f\n", "braking N s/kg", gait[6], -0.27);
    printf("%-22s %10.3f %14.2f\n", "propelling N s/kg", gait[7], 0.28);
    printf("%-22s %10.3f %14.2f\n", "vertical N s/kg", gait[8], 5.50);
    printf("\nwalked_s = %.3f s\n", (double)result.t_end);
    printf("fell = %d\n", result.fell);
    printf("distance_m = %.3f m\n", (double)result.distance);
    printf("speed = %.4f m/s\n", (double)result.speed);
    printf("steps = %d\n", result.n_td[0] + result.n_td[1]);
    printf("stance_s = %.4f s\n", gait[0]);
    printf("swing_s = %.4f s\n", gait[1]);
    printf("double_stance_s = %.4f s\n", gait[2]);
    printf("step_time_s = %.4f s\n", gait[3]);
    printf("step_length_m = %.4f m\n", gait[4]);
    printf("peak_ankle_power = %.4f W/kg\n", gait[5]);
    printf("braking_impulse = %.4f N s/kg\n", gait[6]);
    printf("propelling_impulse = %.4f N s/kg\n", gait[7]);
    printf("vertical_impulse = %.4f N s/kg\n", gait[8]);
    printf("metabolic_J = %.1f J\n", (double)result.metabolic);
    printf("cost_of_transport = %.4f J/(kg m)\n",
           result.distance > 0 ? (double)result.metabolic / (mass * (double)result.distance) : NAN);
    printf("cost_eq3 = %.6g\n", (double)walker_cost(&w, &result, (wm_real)duration, 0));
    printf("peak_grf_bw = %.3f BW\n", (double)result.peak_force_bw);
    printf("realtime_factor = %.1f\n", wall > 0 ? (double)result.t_end / wall : 0.0);
    return 0;
}
