/* reflex_walker.c - Geyer & Herr 2010's muscle-reflex walker on the library's biped (Timmers's
   healthy model, Tables II-III at 1.2 m/s), from parameters kept in the repository.

   The walker (bodies.h wm_walker_*) is the seven-segment biped with seven Geyer muscles a leg
   and the library's reflex controller at 1 kHz. It walks from the parameters in
   data/walker_params.txt (CMA-ES from Geyer's published set with the gait-quality term:
   examples/python/reflex_optimize.py writes them; its header says how), or from the published
   set itself (--published).
   Prints a line per simulated second, then the gait beside Timmers's healthy model M_H at
   1.2 m/s (Tables II and III; the first four steps left out, as Timmers does).

   --amputee: Timmers's transfemoral amputee with the 3R60 on both its joints
   (data/amputee_params.txt; data/amputee_switch_params.txt is the set found on its one-joint
   reduction, which that file names: ebs_switch 1); --cmg: with
   his CMG (data/amputee_cmg_params.txt); --cmg-inactive: the same walker with the CMG's mass and
   inertia in the shank but no gyroscope (Timmers's "inactive CMG", Tables II-III's C_I); --walkmech: the amputee with WalkMECH in place of the
   3R60 (wm_walker_use_walkmech of the WalkMECH leg's device; data/amputee_walkmech_params.txt),
   which adds the push-off share from storage beside Unal et al.'s 76 %.

   Usage: reflex_walker [out.csv] [--amputee | --cmg | --cmg-inactive | --walkmech]
                        [--published | --published-table1]
                        [--params FILE] [--duration S] [--terrain K]
                        (K: 0 flat, 1-3 Timmers's rough terrains; --published: Geyer & Herr
                        2010's model and gains as Geyer's files have them, --published-table1 the
                        paper's Table 1 gains as SCONE quotes them; --params FILE: parameters and
                        model options by name over the published set; by default the shipped
                        data/ file of the walker when no --published flag is given)
          reflex_walker --cmg --trip T [--trip-phase P] [--trip-clear D] [--trip-scan]
                        [--fall-gains FILE] [--fall-serve] [--gamma0 DEG] [--trip-feet B]
                        [--trip-threshold A] [--y-right] [out.csv]
                        the CMG case study (Timmers sec II-E): an obstacle trips the intact
                        leg at P (0.7) of its first swing after T s, its top D (0.03 m) over
                        the ball then; the run with the walk controller only, then with the
                        fall controller after the detection (out.csv: the gimbal, torques,
                        |dH|, ground forces); --trip-scan: 6 strides x 4 phases, recoveries
                        with Timmers's printed fall gains and with those of --fall-gains FILE
                        ("name value" lines: kps kpe kpa kpad alpha_ref_t leg_clearance
                        delta_alpha alpha_dot_max); --fall-serve: the fall-gain search's server
                        on that scan (8 gains a line on stdin, "cost recovered trips" out:
                        examples/python/fall_search.py); --gamma0: the gimbal's neutral
                        angle (Timmers: -70 deg); --trip-feet: the feet the scan's box stops
                        (bit 0 the prosthetic, bit 1 the intact; 3); --y-right: the shank's y axis to the right
                        (tau_AP's other sense)
          reflex_walker --list [--published]          the parameters, "name value" a line
          reflex_walker --cost S [--amputee | --walkmech] [--by-distance] [--terrains N] [--params FILE]
                        the optimiser's server:
                        reads parameter vectors (WM_WALKER_PARAMS numbers a line, on stdin),
                        answers each with the cost of an S-second run (Timmers eq 3, or its
                        variant by distance), the walked time and the distance
   Ends with summary lines `name = value unit`. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>

#include "walker_params.h"
#include "winter.h"
#include "cli.h"
#include "view.h"

static wm_walker_work work;
static wm_walker_result result;

/* Terrain k of Timmers's four (sec II-F): 0 flat, 1-3 rough (wm_terrain_rough, seed k: 1 cm,
   a height a metre after the first 10 m flat), on the walker's body. */
#define TERRAIN_TILES 64
static wm_real terrain[4][TERRAIN_TILES];
static void set_terrain(wm_walker_t *w, int k)
{
    if (k <= 0) {
        w->body.terrain = NULL;
        return;
    }
    (void)wm_terrain_rough((unsigned long)k, TERRAIN_TILES, WM_R(0.01), terrain[k]);
    w->body.terrain = terrain[k];
    w->body.terrain_n = TERRAIN_TILES;
    w->body.terrain_flat = WM_R(10.0);
    w->body.terrain_tile = WM_R(1.0);
}

/* The --cost server: one line of parameters in, "cost walked_s distance_m" out; with
   n_terrains > 1 the cost is the mean over Timmers's terrains 0 .. n_terrains - 1 and the walked
   time and distance the least. */
static int serve_costs(const wm_walker_t *base, double duration, int by_distance, int n_terrains)
{
    char line[4096];
    while (fgets(line, sizeof line, stdin)) {
        wm_walker_t w = *base;
        wm_real p[WM_WALKER_PARAMS_MAX];
        const int n = wm_walker_params_count(base);
        char *s = line, *end;
        int i;
        for (i = 0; i < n; ++i, s = end) {
            p[i] = (wm_real)strtod(s, &end);
            if (end == s) break;
        }
        if (i < n) {
            printf("nan 0\n");
        } else {
            wm_walker_params_set(&w, p);
            if (wm_walker_check(&w) != WM_OK) {
                printf("%.17g 0 0\n", 1e7);
            } else {
                double cost = 0.0, walked = 1e300, dist = 1e300;
                int k;
                for (k = 0; k < n_terrains; ++k) {
                    set_terrain(&w, k);
                    (void)wm_walker_run(&w, NULL, (wm_real)duration, &work, &result, NULL, NULL);
                    cost += (double)wm_walker_cost(&w, &result, (wm_real)duration, by_distance) / n_terrains;
                    if ((double)result.t_end < walked) walked = (double)result.t_end;
                    if ((double)result.distance < dist) dist = (double)result.distance;
                }
                printf("%.17g %.6f %.6f\n", cost, walked, dist);
            }
        }
        fflush(stdout);
    }
    return 0;
}

typedef struct log_ctx {
    FILE *csv, *view; /* the CSV, and its _view.csv for examples/view/view.py */
    int n;
    double peak[2]; /* each foot's largest vertical force since the last CSV row, BW */
} log_ctx;

/* Every control sample of each leg, for the stride averages: hip, knee, ankle (deg), the ground
   force (N/kg, forward and vertical), the ankle's rate, the seven stimulations. */
#define LOG_MAX 60000
#define LOG_COLS (6 + WM_WALKER_MUSCLES)
static double log_t[LOG_MAX], log_x[2][LOG_COLS][LOG_MAX];
static int log_n;

static void observe(void *ctx, wm_real t, const wm_real *y, const wm_biped_out *o,
                    const wm_real stim[2][WM_WALKER_MUSCLES])
{
    log_ctx *c = (log_ctx *)ctx;
    int i;
    for (i = 0; i < 2; ++i) /* the steps' peak (wm_walker_work.grf_peak) */
        if ((double)work.grf_peak[i] > c->peak[i]) c->peak[i] = (double)work.grf_peak[i];
    if (c->n % 1000 == 0 && c->n > 0)
        printf("t %5.1f s  hips x %6.2f m  z %.3f m  trunk %5.1f deg\n", (double)t, (double)y[0],
               (double)y[1], (double)(-y[2] / WM_DEG));
    if (log_n < LOG_MAX) {
        int leg;
        log_t[log_n] = (double)t;
        for (leg = 0; leg < 2; ++leg) {
            for (i = 0; i < 3; ++i) log_x[leg][i][log_n] = (double)(o->joint[3 * leg + i] / WM_DEG);
            log_x[leg][3][log_n] = (double)(o->grf[leg].x / o->mass);
            log_x[leg][4][log_n] = (double)(o->grf[leg].z / o->mass);
            log_x[leg][5][log_n] = (double)(o->joint_rate[3 * leg + 2]);
            for (i = 0; i < WM_WALKER_MUSCLES; ++i) log_x[leg][6 + i][log_n] = (double)stim[leg][i];
        }
        ++log_n;
    }
    if (c->csv && c->n % 5 == 0) {
        /* the HAT's top, the hips, and each leg's knee, ankle, heel and ball, for a stick figure */
        const wm_vec2 top = wm_mb_point(work.eval.kin, 0, wm_vec2_make(WM_R(0.0), WM_R(0.8)), NULL);
        fprintf(c->csv, "%.4f,%.5f,%.5f,%.3f", (double)t, (double)y[0], (double)y[1],
                (double)(-y[2] / WM_DEG));
        for (i = 0; i < 6; ++i) fprintf(c->csv, ",%.3f", (double)(o->joint[i] / WM_DEG));
        for (i = 0; i < 2; ++i)
            fprintf(c->csv, ",%.2f,%.2f", (double)o->grf[i].x, (double)o->grf[i].z);
        for (i = 0; i < 2 * WM_WALKER_MUSCLES; ++i)
            fprintf(c->csv, ",%.4f", (double)stim[i / WM_WALKER_MUSCLES][i % WM_WALKER_MUSCLES]);
        fprintf(c->csv, ",%.4f,%.4f", (double)top.x, (double)top.z);
        for (i = 0; i < 2; ++i) {
            const wm_vec2 knee = wm_mb_point(work.eval.kin, 3 * i + 2, wm_vec2_make(0, 0), NULL);
            const wm_vec2 ankle = wm_mb_point(work.eval.kin, 3 * i + 3, wm_vec2_make(0, 0), NULL);
            const wm_vec2 heel = wm_mb_point(work.eval.kin, 3 * i + 3, work.model->body.contact[0], NULL);
            const wm_vec2 ball = wm_mb_point(work.eval.kin, 3 * i + 3, work.model->body.contact[1], NULL);
            fprintf(c->csv, ",%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", (double)knee.x,
                    (double)knee.z, (double)ankle.x, (double)ankle.z, (double)heel.x,
                    (double)heel.z, (double)ball.x, (double)ball.z);
        }
        fprintf(c->csv, ",%.4f,%.4f,%.3f\n", c->peak[0], c->peak[1], (double)(o->stance / WM_DEG));
        c->peak[0] = c->peak[1] = 0.0;
        view_biped_row(c->view, (double)t, work.eval.kin, &work.model->body, o);
    }
    ++c->n;
}

/* Each leg's strides from its third touchdown on (its own heel strike to heel strike), each
   resampled onto 0..100 % in 2 % steps (wm_gait_resample) and averaged: "<out>_stride.csv",
   the right leg's columns, then the left's. Returns the right leg's strides averaged. */
static int stride_average(const wm_walker_result *r, const char *out)
{
    static wm_real t[LOG_MAX], x[LOG_MAX];
    static double mean[2][LOG_COLS][51];
    wm_real one[51];
    int s, c, k, leg, n[2] = {0, 0}, i0, i1;
    FILE *f;
    memset(mean, 0, sizeof mean);
    for (leg = 0; leg < 2; ++leg)
        for (s = 2; s + 1 < r->n_td[leg]; ++s) {
            const double t0 = (double)r->td[leg][s], t1 = (double)r->td[leg][s + 1];
            for (i0 = 0; i0 < log_n && log_t[i0] < t0 - 0.01; ++i0) {}
            for (i1 = i0; i1 < log_n && log_t[i1] <= t1 + 0.01; ++i1) {}
            if (i1 - i0 < 8 || i1 >= log_n) break;
            for (c = 0; c < LOG_COLS; ++c) {
                for (k = i0; k < i1; ++k) t[k - i0] = (wm_real)log_t[k], x[k - i0] = (wm_real)log_x[leg][c][k];
                if (wm_gait_resample(t, x, i1 - i0, (wm_real)t0, (wm_real)t1, one, 51) != WM_OK) break;
                for (k = 0; k < 51; ++k) mean[leg][c][k] += (double)one[k];
            }
            if (c < LOG_COLS) break;
            ++n[leg];
        }
    if (!n[0] || !n[1] || !(f = sibling_out(out, "_stride"))) return n[0];
    fprintf(f, "# each leg's strides from its third touchdown, averaged (%d right, %d left)\n", n[0], n[1]);
    fprintf(f, "pct");
    for (leg = 0; leg < 2; ++leg) {
        const char *l = leg ? "L" : "R";
        fprintf(f, ",hip_deg_%s,knee_deg_%s,ankle_deg_%s,grf_forward_%s,grf_vertical_%s,ankle_rate_%s",
                l, l, l, l, l, l);
        for (c = 0; c < WM_WALKER_MUSCLES; ++c) fprintf(f, ",stim_%s_%s", wm_walker_muscle_name(c), l);
    }
    fprintf(f, "\n");
    for (k = 0; k < 51; ++k) {
        fprintf(f, "%d", 2 * k);
        for (leg = 0; leg < 2; ++leg)
            for (c = 0; c < LOG_COLS; ++c) fprintf(f, ",%.5f", mean[leg][c][k] / n[leg]);
        fprintf(f, "\n");
    }
    cli_close_out(f, "the _stride.csv beside the output");
    { /* each leg's stride-averaged hip, knee and ankle against Winter's natural cadence (one
         convention: flexion and dorsiflexion positive in both) */
        static winter_table wt;
        static const int col[3] = {W91_HIP, W91_KNEE, W91_ANKLE};
        static const char *const joint[3] = {"hip", "knee", "ankle"};
        if (winter_load_rows("data/winter1991_natural_2pct.csv", &wt, 51, W91_COLS) == 0)
            for (leg = 0; leg < 2; ++leg)
                for (c = 0; c < 3; ++c) {
                    double e2 = 0.0;
                    for (k = 0; k < 51; ++k) {
                        const double d = mean[leg][c][k] / n[leg] - wt.v[k][col[c]];
                        e2 += d * d;
                    }
                    printf("rms_vs_winter_natural_%s_deg_%s = %.2f deg\n", joint[c], leg ? "L" : "R",
                           sqrt(e2 / 51.0));
                }
    }
    return n[0];
}

/* Each leg's means over its stances from the fifth step on (Timmers sec II-G leaves out the
   first four): stance, swing, double stance (from this leg's touchdown), step time, step
   length, peak ankle power, braking, propelling and vertical impulses. NAN where too few. */
#define GAIT_N 9
static void gait_summary(const wm_walker_result *r, double out[2][GAIT_N])
{
    const int skip = 2; /* strides a leg: four steps */
    int leg, i, k;
    for (leg = 0; leg < 2; ++leg) {
        wm_gait_timing g;
        double sum[GAIT_N] = {0};
        int n = 0;
        const int o = 1 - leg;
        for (k = 0; k < GAIT_N; ++k) out[leg][k] = NAN;
        if (r->n_td[leg] > skip + 1 &&
            wm_gait_timing_compute(r->td[leg] + skip, r->n_td[leg] - skip, r->lo[leg],
                                   r->n_lo[leg], r->td[o], r->n_td[o], r->lo[o], r->n_lo[o],
                                   &g) == WM_OK && g.strides > 0) {
            out[leg][0] = (double)g.stance;
            out[leg][1] = (double)g.swing;
            out[leg][2] = (double)g.double_stance;
            out[leg][3] = (double)g.step;
        }
        for (i = skip; i < r->n_td[leg] - 1 && i < r->n_lo[leg]; ++i, ++n) {
            const double v[5] = {(double)wm_gait_step_length(r->td_heel[leg][i], r->td_other_heel[leg][i]),
                                 (double)r->pa_max[leg][i], (double)r->px_b[leg][i],
                                 (double)r->px_p[leg][i], (double)r->pz[leg][i]};
            for (k = 0; k < 5; ++k) sum[4 + k] += v[k];
        }
        for (k = 4; k < GAIT_N && n > 0; ++k) out[leg][k] = sum[k] / n;
    }
}

static const char *const gait_name[GAIT_N] = {
    "stance_s", "swing_s", "double_stance_s", "step_time_s", "step_length_m", "peak_ankle_power",
    "braking_impulse", "propelling_impulse", "vertical_impulse"};
static const char *const gait_unit[GAIT_N] = {"s", "s", "s", "s", "m", "W/kg", "N s/kg",
                                              "N s/kg", "N s/kg"};
/* Timmers Tables II-III at 1.2 m/s: the healthy model M_H (both sides averaged), and the
   amputee's intact (I) and prosthetic (P) sides (the double stance: IP, then PI; its ASI is
   Timmers's of IP against PI); NAN: not printed */
static const double timmers_h[GAIT_N] = {0.65, 0.47, 0.09, 0.56, 0.68, 1.06, -0.27, 0.28, 5.50};
static const double timmers_i[GAIT_N] = {0.69, 0.38, 0.08, 0.46, 0.59, 2.91, -0.47, 0.45, 6.23};
static const double timmers_p[GAIT_N] = {0.52, 0.55, 0.06, 0.61, 0.72, NAN, -0.15, 0.21, 4.27};
static const double timmers_asi[GAIT_N] = {28.86, -37.81, 27.16, -28.97, -20.92, NAN, 101.92,
                                           73.17, 37.42};

static void cell(double v, int width)
{
    if (isfinite(v)) printf(" %*.3f", width, v);
    else printf(" %*s", width, "-");
}

static void summary(const char *name, double v, const char *unit)
{
    if (isfinite(v)) printf("%s = %.4f %s\n", name, v, unit);
}

/* ASI (Timmers eq 4) of the left (intact) and right (prosthetic) values, %; NAN without both */
static double asi(double left, double right)
{
    wm_real a;
    if (!isfinite(left) || !isfinite(right)) return NAN;
    return wm_gait_asi((wm_real)left, (wm_real)right, &a) == WM_OK ? (double)a : (double)NAN;
}

static void print_gait(const wm_walker_t *w, double g[2][GAIT_N])
{
    int k;
    if (!w->amputee) {
        printf("\n%-20s %10s %12s\n", "gait (1.2 m/s)", "ours", "Timmers M_H");
        for (k = 0; k < GAIT_N; ++k) {
            const double both = isfinite(g[0][k]) && isfinite(g[1][k]) ? 0.5 * (g[0][k] + g[1][k]) : NAN;
            printf("%-20s", gait_name[k]);
            cell(both, 10);
            cell(timmers_h[k], 12);
            printf("\n");
        }
        for (k = 0; k < GAIT_N; ++k)
            summary(gait_name[k], isfinite(g[0][k]) && isfinite(g[1][k]) ? 0.5 * (g[0][k] + g[1][k]) : NAN,
                    gait_unit[k]);
        return;
    }
    printf("\n%-20s %9s %9s %9s %9s %9s %9s\n", "gait (1.2 m/s)", "intact", "prosth.", "ASI %",
           "Timmers I", "P", "ASI %");
    /* the double stance as Timmers tabulates it: IP (from the intact leg onto the prosthesis:
       from the prosthetic foot's touchdown) in the intact column, PI in the prosthetic one */
    for (k = 0; k < GAIT_N; ++k) {
        const double a = k == 2 ? g[0][k] : g[1][k], b = k == 2 ? g[1][k] : g[0][k];
        printf("%-20s", k == 2 ? "double_stance IP/PI" : gait_name[k]);
        cell(a, 9);
        cell(b, 9);
        cell(asi(a, b), 9);
        cell(timmers_i[k], 9);
        cell(timmers_p[k], 9);
        cell(timmers_asi[k], 9);
        printf("\n");
    }
    for (k = 0; k < GAIT_N; ++k) {
        char name[64];
        const double a = k == 2 ? g[0][k] : g[1][k], b = k == 2 ? g[1][k] : g[0][k];
        sprintf(name, "%s_%s", k == 2 ? "ip" : "intact", gait_name[k]);
        summary(name, a, gait_unit[k]);
        sprintf(name, "%s_%s", k == 2 ? "pi" : "prosthetic", gait_name[k]);
        summary(name, b, gait_unit[k]);
        sprintf(name, "asi_%s", gait_name[k]);
        summary(name, asi(a, b), "%");
    }
}

/* ---- the CMG case study (Timmers sec II-E): a trip of the intact leg in late swing ---- */
#define TRIP_MAX 40000
static double trip_t[TRIP_MAX], trip_ball[2][TRIP_MAX];
static double trip_simulated; /* the simulated time of every run of the study, s */
static int trip_n;

typedef struct trip_ctx {
    FILE *csv, *view; /* the CSV, and its _view.csv for examples/view/view.py */
    int n;
    const wm_walker_work *k; /* the run's work */
} trip_ctx;

/* The left ball's path (to place the obstacle) and, with a CSV, the gimbal each sample. */
static void trip_observe(void *ctx, wm_real t, const wm_real *y, const wm_biped_out *o,
                         const wm_real stim[2][WM_WALKER_MUSCLES])
{
    trip_ctx *c = (trip_ctx *)ctx;
    const wm_walker_work *k = c->k;
    const wm_walker_gimbal *g = &k->gimbal;
    const wm_vec2 ball = wm_mb_point(k->eval.kin, 6, k->model->body.contact[1], NULL);
    (void)stim;
    if (trip_n < TRIP_MAX) {
        trip_t[trip_n] = (double)t;
        trip_ball[0][trip_n] = (double)ball.x;
        trip_ball[1][trip_n] = (double)ball.z;
        ++trip_n;
    }
    if (c->csv) {
        const double H = (double)(wm_cmg_inertia_ss(&k->model->cmg.cmg) * k->model->cmg.cmg.omega);
        fprintf(c->csv, "%.4f,%.5f,%.5f,%.3f,%.5f,%.4f,%.4f,%.4f,%d,%.2f,%.2f,%.2f,%.2f,%.1f,%.5f,%.1f\n",
                (double)t, (double)y[0], (double)y[1], (double)(-y[2] / WM_DEG), (double)(g->gamma / WM_DEG),
                (double)g->gamma_dot, (double)g->tau_gm, (double)g->tau_ap, (int)g->mode,
                (double)o->grf[0].z, (double)o->grf[1].z, (double)o->grf[0].x, (double)o->grf[1].x,
                (double)g->trip.magnitude,
                g->trip.detected ? 2.0 * H * fabs(sin(0.5 * (double)(g->gamma - g->gamma_detect))) : 0.0,
                (double)k->obstacle_force);
    }
    if (c->view && c->n % 5 == 0) view_biped_row(c->view, (double)t, k->eval.kin, &k->model->body, o);
    ++c->n;
}

/* The gait events of a run, at the end of its view CSV. */
static void view_run_events(FILE *f, const wm_walker_result *r)
{
    view_events(f, "touchdown", "R", r->td[0], r->n_td[0]);
    view_events(f, "touchdown", "L", r->td[1], r->n_td[1]);
    view_events(f, "toe-off", "R", r->lo[0], r->n_lo[0]);
    view_events(f, "toe-off", "L", r->lo[1], r->n_lo[1]);
}

/* One run with the obstacle (fall control on or off); prints its line; 1 if it walked on. */
static int trip_run(const wm_walker_t *base, double duration, int fall_control, const char *csv_path,
                    const char *label)
{
    wm_walker_t w = *base;
    trip_ctx c = {NULL, NULL, 0, &work};
    w.cmg.fall_control = fall_control;
    if ((c.csv = cli_open_out(csv_path)) != NULL)
        fprintf(c.csv, "t,x,z,trunk_deg,gamma_deg,gamma_dot,tau_gm,tau_ap,mode,fz_R,fz_L,fx_R,fx_L,"
                       "trip_mag,dH,obstacle_N\n");
    if ((c.view = sibling_out(csv_path, "_view")) != NULL) {
        view_biped_header(c.view, "reflex walker: the amputee with the CMG, tripped (fall control on)",
                          &w.body, "R", 1);
        fprintf(c.view, "# obstacle: %.4f %.4f %.4f\n", (double)w.obstacle.x, (double)w.obstacle.width,
                (double)w.obstacle.height);
    }
    trip_n = 0;
    (void)wm_walker_run(&w, NULL, (wm_real)duration, &work, &result, trip_observe, &c);
    cli_close_out(c.csv, csv_path);
    view_run_events(c.view, &result);
    cli_close_out(c.view, "the _view.csv beside the output");
    trip_simulated += (double)result.t_end;
    printf("  %-22s collision %6.3f s  detected %6.3f s  %s at %6.3f s (hips at %.3f m, trunk %.0f deg)  "
           "|tau_AP| %5.2f N m  |dH| %5.3f N m s  |tau_GM| %5.2f N m\n",
           label, (double)result.t_collision, (double)result.t_detect, result.fell ? "fell   " : "walking",
           (double)result.t_end, (double)result.y[0], (double)(-result.y[2] / WM_DEG),
           (double)result.ap_fall_peak, (double)result.dh_max, (double)result.gm_peak);
    return !result.fell && result.status == WM_OK;
}

/* Places the obstacle where the left (intact) foot's ball is at `phase` of its first swing
   after t_trip, trip_clear higher than the ball then (from a run without it: 3 cm, the ball
   strikes its front face; a negative one clips its top edge); 0 if that swing is not in the
   run. */
static double trip_clear = 0.03; /* the box's top over the ball's height then, m (--trip-clear) */

static int place_obstacle(wm_walker_t *w, double t_trip, double phase)
{
    wm_walker_t probe = *w;
    trip_ctx c = {NULL, NULL, 0, &work};
    int i, n;
    probe.obstacle.height = WM_R(0.0);
    trip_n = 0;
    (void)wm_walker_run(&probe, NULL, (wm_real)(t_trip + 3.0), &work, &result, trip_observe, &c);
    trip_simulated += (double)result.t_end;
    for (n = 0; n < result.n_lo[1] && (double)result.lo[1][n] < t_trip; ++n) {}
    for (i = 0; i < result.n_td[1] && result.td[1][i] <= (n < result.n_lo[1] ? result.lo[1][n] : 1e9); ++i) {}
    if (n >= result.n_lo[1] || i >= result.n_td[1]) return 0;
    {
        const double t_c = (double)result.lo[1][n] + phase * (double)(result.td[1][i] - result.lo[1][n]);
        int k = 0;
        while (k + 1 < trip_n && trip_t[k] < t_c) ++k;
        w->obstacle.x = (wm_real)trip_ball[0][k];
        w->obstacle.height = (wm_real)(trip_ball[1][k] + trip_clear);
        w->obstacle.width = WM_R(0.1);
        w->obstacle.feet = 3;
        printf("obstacle: a box %.0f cm high, front at x = %.3f m (the intact ball at %.0f %% of the "
               "swing from %.3f s, at %.3f s)\n", (double)w->obstacle.height * 100.0, (double)w->obstacle.x,
               phase * 100.0, (double)result.lo[1][n], t_c);
    }
    return 1;
}

/* ---- the trip scan on checkpoints (wm_walker_begin / wm_walker_advance) ----
   A scan's trips are swings x phases: the intact foot's TRIP_SWINGS swings from its first
   lift-off after t_from, the box's face where the ball is at each phase of a swing
   (place_obstacle's rule), and a trip recovered when the walker still walks TRIP_AFTER s after
   the ball reaches the box. One run without the box gives the swings and the ball's path; the
   run is then checkpointed TRIP_LEAD s before each trip's contact, where nothing has touched the
   box yet, and each trip continues from its checkpoint with the box in place: the run that had
   the box from the start (the same to the printed digits: measured on the shipped set's 24
   trips), at a seventh of the cost, so that a fall-gain search evaluates every trip for every
   candidate. */
#define TRIP_SWINGS 6
#define TRIP_PHASES 4
#define TRIP_N (TRIP_SWINGS * TRIP_PHASES)
#define TRIP_LEAD 0.1  /* s before the contact: the ball 5-10 cm behind the box's face */
#define TRIP_AFTER 3.0 /* s after the contact that a recovered walker walks on (the falls come
                          0.6-1.4 s after it) */
static const double trip_phases[TRIP_PHASES] = {0.6, 0.7, 0.8, 0.9};
static wm_walker_work trip_base, trip_check[TRIP_N], trip_branch;
static wm_walker_obstacle_t trip_box[TRIP_N];
static double trip_end[TRIP_N];
static int trip_count;
static int trip_feet = 3; /* the feet the box stops (bit 0 the prosthetic, bit 1 the intact: --trip-feet) */

/* The scan's trips from t_from: trip_count checkpoints and boxes; 0 if none could be placed. */
static int trip_prepare(const wm_walker_t *w, double t_from)
{
    wm_walker_t probe = *w;
    wm_walker_result r;
    trip_ctx c = {NULL, NULL, 0, &trip_base};
    int k, j, n0;
    probe.obstacle.height = WM_R(0.0);
    trip_n = 0;
    (void)wm_walker_begin(&probe, NULL, &trip_base);
    (void)wm_walker_advance(&probe, &trip_base, (wm_real)(t_from + 1.3 * TRIP_SWINGS + 3.0), &result,
                            trip_observe, &c);
    trip_simulated += (double)result.t_end;
    (void)wm_walker_begin(&probe, NULL, &trip_base);
    trip_count = 0;
    for (n0 = 0; n0 < result.n_lo[1] && (double)result.lo[1][n0] < t_from; ++n0) {}
    for (k = 0; k < TRIP_SWINGS; ++k) {
        const int n = n0 + k;
        int i;
        if (n >= result.n_lo[1]) break;
        for (i = 0; i < result.n_td[1] && result.td[1][i] <= result.lo[1][n]; ++i) {}
        if (i >= result.n_td[1]) break;
        for (j = 0; j < TRIP_PHASES; ++j) {
            const double t_c = (double)result.lo[1][n] + trip_phases[j] * (double)(result.td[1][i] - result.lo[1][n]);
            wm_walker_obstacle_t *box = &trip_box[trip_count];
            int s = 0;
            while (s + 1 < trip_n && trip_t[s] < t_c) ++s;
            *box = w->obstacle;
            box->x = (wm_real)trip_ball[0][s];
            box->height = (wm_real)(trip_ball[1][s] + trip_clear);
            box->width = WM_R(0.1);
            box->feet = trip_feet;
            if ((double)trip_base.taken * (double)w->h > t_c - TRIP_LEAD) /* trips out of order */
                (void)wm_walker_begin(&probe, NULL, &trip_base);
            (void)wm_walker_advance(&probe, &trip_base, (wm_real)(t_c - TRIP_LEAD), &r, NULL, NULL);
            trip_simulated += (double)r.t_end;
            trip_check[trip_count] = trip_base;
            trip_end[trip_count] = t_c + TRIP_AFTER;
            ++trip_count;
        }
    }
    return trip_count;
}

/* Trip k from its checkpoint with the gains g (fall control on or off): 1 if it walked on to
   the trip's end; the run's result in `result`. */
static int trip_branch_run(const wm_walker_t *w, int k, const wm_cmg_gains_t *g, int fall_control)
{
    wm_walker_t v = *w;
    v.obstacle = trip_box[k];
    v.cmg.gains = *g;
    v.cmg.fall_control = fall_control;
    trip_branch = trip_check[k];
    (void)wm_walker_advance(&v, &trip_branch, (wm_real)trip_end[k], &result, NULL, NULL);
    trip_simulated += (double)result.t_end - (double)trip_check[k].taken * (double)w->h;
    return !result.fell && result.status == WM_OK;
}

/* The fall gains a search moves (Timmers's D-11 gains, and our threshold and rate limit). */
#define FALL_GAINS 8
static const char *const fall_gain_names[FALL_GAINS] = {"kps", "kpe", "kpa", "kpad", "alpha_ref_t",
                                                        "leg_clearance", "delta_alpha", "alpha_dot_max"};
static wm_real *fall_gain_(wm_cmg_gains_t *g, int i)
{
    wm_real *f[FALL_GAINS];
    f[0] = &g->kps, f[1] = &g->kpe, f[2] = &g->kpa, f[3] = &g->kpad, f[4] = &g->alpha_ref_t;
    f[5] = &g->leg_clearance, f[6] = &g->delta_alpha, f[7] = &g->alpha_dot_max;
    return f[i];
}
static int fall_gains_set_(void *obj, const char *name, double v)
{
    int i;
    for (i = 0; i < FALL_GAINS; ++i)
        if (!strcmp(name, fall_gain_names[i])) {
            *fall_gain_((wm_cmg_gains_t *)obj, i) = (wm_real)v;
            return 1;
        }
    return 0;
}

/* The scan with gains g: recoveries (fall control on), and the mean of eq 3 with its Delta H
   term over the trips (Timmers's fall-prevention weights: wm_walker_fall_cost). */
static int trip_scan_gains(const wm_walker_t *w, const wm_cmg_gains_t *g, double *cost, int verbose)
{
    int k, rec = 0;
    *cost = 0.0;
    for (k = 0; k < trip_count; ++k) {
        const int ok = trip_branch_run(w, k, g, 1);
        rec += ok;
        *cost += (double)wm_walker_fall_cost(w, &result, (wm_real)trip_end[k]) / trip_count;
        if (verbose)
            printf("  trip %2d: box %2.0f cm at x = %.3f m  collision %6.3f s  %s at %6.3f s  |dH| %5.3f N m s\n",
                   k, (double)trip_box[k].height * 100.0, (double)trip_box[k].x, (double)result.t_collision,
                   ok ? "walking" : "fell   ", (double)result.t_end, (double)result.dh_max);
    }
    return rec;
}

/* --fall-serve: one line of FALL_GAINS gains in, "cost recovered trips" out. */
static int serve_fall_costs(const wm_walker_t *w)
{
    char line[4096];
    while (fgets(line, sizeof line, stdin)) {
        wm_cmg_gains_t g = w->cmg.gains;
        char *s = line, *end;
        int i;
        for (i = 0; i < FALL_GAINS; ++i, s = end) {
            *fall_gain_(&g, i) = (wm_real)strtod(s, &end);
            if (end == s) break;
        }
        if (i < FALL_GAINS) printf("nan 0 %d\n", trip_count);
        else if (wm_cmg_gains_check(&g) != WM_OK) printf("%.17g 0 %d\n", 1e7, trip_count);
        else {
            double cost;
            const int rec = trip_scan_gains(w, &g, &cost, 0);
            printf("%.17g %d %d\n", cost, rec, trip_count);
        }
        fflush(stdout);
    }
    return 0;
}

/* The case study: the walk controller's parasitic torque over a run without an obstacle, then
   the trip with and without the fall controller; --trip-scan: strides and phases, counting
   the recoveries (with the printed gains, and with --fall-gains' too); --fall-serve: the
   fall-gain search's server on the scan. */
static int trip_study(wm_walker_t *w, double t_trip, double phase, int scan, const char *csv_path,
                      const char *fall_gains, int serve)
{
    const double after = 5.0;
    int with, without;
    if (!w->cmg.on) {
        fprintf(stderr, "--trip needs --cmg\n");
        return 1;
    }
    if (scan || serve) {
        const wm_cmg_gains_t printed = w->cmg.gains;
        wm_cmg_gains_t found = printed;
        double cost;
        int k, rec_printed, rec_without = 0;
        if (fall_gains && params_read(fall_gains, fall_gains_set_, &found, "the fall controller") < 0) return 1;
        if (!trip_prepare(w, t_trip)) {
            fprintf(stderr, "no intact-leg swing after %.2f s\n", t_trip);
            return 1;
        }
        if (serve) return serve_fall_costs(w);
        printf("trip scan: %d swings of the intact leg from %.1f s x %d phases of each (%d trips; recovered: "
               "walking %.0f s after the contact)\n", TRIP_SWINGS, t_trip, TRIP_PHASES, trip_count, TRIP_AFTER);
        printf("with Timmers's printed fall gains:\n");
        rec_printed = trip_scan_gains(w, &printed, &cost, 1);
        for (k = 0; k < trip_count; ++k) rec_without += trip_branch_run(w, k, &printed, 0);
        printf("trips = %d\n", trip_count);
        printf("recovered_printed_gains = %d\n", rec_printed);
        printf("fall_cost_printed_gains = %.4f\n", cost);
        printf("recovered_walk_control_only = %d\n", rec_without);
        if (fall_gains) {
            printf("with the fall gains of %s:\n", fall_gains);
            k = trip_scan_gains(w, &found, &cost, 1);
            printf("recovered_searched_gains = %d\n", k);
            printf("fall_cost_searched_gains = %.4f\n", cost);
        }
        printf("simulated_s = %.1f s\n", trip_simulated);
        return 0;
    }
    if (!place_obstacle(w, t_trip, phase)) {
        fprintf(stderr, "no intact-leg swing after %.2f s\n", t_trip);
        return 1;
    }
    without = trip_run(w, t_trip + after, 0, NULL, "walk control only");
    with = trip_run(w, t_trip + after, 1, csv_path, "with fall control");
    printf("trip_collision_s = %.3f s\n", (double)result.t_collision);
    printf("trip_detected = %d\n", result.t_detect >= 0);
    printf("trip_detection_delay_ms = %.1f ms\n",
           result.t_detect >= 0 ? 1e3 * (double)(result.t_detect - result.t_collision) : -1.0);
    printf("trip_peak_magnitude = %.0f m/s^2\n", (double)result.trip_peak);
    printf("walking_peak_magnitude = %.0f m/s^2\n", (double)result.trip_peak_walk);
    printf("fall_tau_ap_peak = %.3f N m\n", (double)result.ap_fall_peak);
    printf("fall_dH_max = %.4f N m s\n", (double)result.dh_max);
    printf("tau_gm_peak = %.3f N m\n", (double)result.gm_peak);
    printf("recovered_with_fall_control = %d\n", with);
    printf("recovered_walk_control_only = %d\n", without);
    printf("simulated_s = %.3f s\n", trip_simulated);
    return 0;
}

/* The shank-foot of leg `leg` as a pendulum about its knee (Timmers D-14: omega = sqrt(m g d / I),
   I about the knee by the parallel-axis theorem, D-15..D-22), the knee straight and the foot at
   its neutral angle; the prosthetic shank includes the CMG when it carries one (rad/s). */
static double shank_foot_omega(const wm_walker_t *w, int leg)
{
    const wm_segment_t *sh = &w->body.shank[leg], *ft = &w->body.foot[leg];
    const wm_vec2 r_foot = wm_vec2_add(sh->distal, ft->com);
    const double mx = (double)(sh->mass * sh->com.x + ft->mass * r_foot.x);
    const double mz = (double)(sh->mass * sh->com.z + ft->mass * r_foot.z);
    const double I = (double)(sh->inertia + sh->mass * wm_vec2_dot(sh->com, sh->com) + ft->inertia +
                              ft->mass * wm_vec2_dot(r_foot, r_foot));
    return I > 0.0 ? sqrt((double)w->body.gravity * sqrt(mx * mx + mz * mz) / I) : 0.0;
}

static const char usage[] =
    "usage: reflex_walker [out.csv] [--amputee | --cmg | --cmg-inactive | --walkmech]\n"
    "                     [--published | --published-table1]\n"
    "                     [--params FILE] [--duration S] [--terrain K]\n"
    "       reflex_walker --cmg --trip T [--trip-phase P] [--trip-clear D] [--trip-scan]\n"
    "                     [--fall-gains FILE] [--fall-serve] [--gamma0 DEG] [--trip-feet B]\n"
    "                     [--trip-threshold A] [--y-right] [out.csv]\n"
    "       reflex_walker --list [--published]\n"
    "       reflex_walker --cost S [--amputee | --walkmech] [--by-distance] [--terrains N] [--params FILE]\n"
    "(the header of examples/reflex_walker.c says what each does)\n";

int main(int argc, char **argv)
{
    static wm_walker_t w;
    const char *csv_path = NULL, *params = NULL;
    double duration = 20.0, cost_duration = 0.0, gait[2][GAIT_N], wall, mass;
    int i, published = 0, table1 = 0, list = 0, by_distance = 0, amputee = 0, cmg = 0, walkmech = 0, strides, n_terrains = 1, terrain_k = 0;
    int trip_scan = 0, fall_serve = 0, cmg_inactive = 0;
    const char *fall_gains = NULL;
    double t_trip = -1.0, trip_phase = 0.7, trip_threshold = -1.0, gamma0_deg = NAN;
    int y_right = 0;
    log_ctx lc = {NULL, NULL, 0, {0.0, 0.0}};
    clock_t c0;
    (void)wm_walker_default(&w);
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            printf("%s", usage);
            return 0;
        } else if (!strcmp(argv[i], "--params") && i + 1 < argc) params = argv[++i];
        else if (!strcmp(argv[i], "--published")) published = 1;
        else if (!strcmp(argv[i], "--published-table1")) table1 = 1;
        else if (!strcmp(argv[i], "--list")) list = 1;
        else if (!strcmp(argv[i], "--by-distance")) by_distance = 1;
        else if (!strcmp(argv[i], "--amputee")) amputee = 1;
        else if (!strcmp(argv[i], "--cmg")) amputee = cmg = 1;
        else if (!strcmp(argv[i], "--cmg-inactive")) amputee = cmg = cmg_inactive = 1;
        else if (!strcmp(argv[i], "--walkmech")) amputee = walkmech = 1;
        else if (!strcmp(argv[i], "--trip")) t_trip = cli_number_arg(argc, argv, i++, usage);
        else if (!strcmp(argv[i], "--trip-phase")) trip_phase = cli_number_arg(argc, argv, i++, usage);
        else if (!strcmp(argv[i], "--trip-scan")) trip_scan = 1;
        else if (!strcmp(argv[i], "--fall-gains") && i + 1 < argc) fall_gains = argv[++i];
        else if (!strcmp(argv[i], "--fall-serve")) fall_serve = 1;
        else if (!strcmp(argv[i], "--trip-feet")) {
            const double b = cli_number_arg(argc, argv, i++, usage);
            if (b != 1.0 && b != 2.0 && b != 3.0) {
                fprintf(stderr, "reflex_walker: --trip-feet takes 1, 2 or 3\n%s", usage);
                return 2;
            }
            trip_feet = (int)b;
        }
        else if (!strcmp(argv[i], "--gamma0")) gamma0_deg = cli_number_arg(argc, argv, i++, usage);
        else if (!strcmp(argv[i], "--trip-threshold")) trip_threshold = cli_number_arg(argc, argv, i++, usage);
        else if (!strcmp(argv[i], "--trip-clear")) trip_clear = cli_number_arg(argc, argv, i++, usage);
        else if (!strcmp(argv[i], "--y-right")) y_right = 1;
        else if (!strcmp(argv[i], "--terrains")) n_terrains = (int)cli_number_arg(argc, argv, i++, usage);
        else if (!strcmp(argv[i], "--terrain")) terrain_k = (int)cli_number_arg(argc, argv, i++, usage);
        else if (!strcmp(argv[i], "--duration")) duration = cli_number_arg(argc, argv, i++, usage);
        else if (!strcmp(argv[i], "--cost")) cost_duration = cli_number_arg(argc, argv, i++, usage);
        else if (argv[i][0] == '-' || csv_path) { /* an unknown option, or a second file name */
            fprintf(stderr, "reflex_walker: %s '%s'\n%s", argv[i][0] == '-' ? "unknown option" : "unexpected argument",
                    argv[i], usage);
            return 2;
        } else csv_path = argv[i];
    }
    if (!(duration > 0.0) || duration > 1e6 || cost_duration < 0.0 || cost_duration > 1e6) {
        fprintf(stderr, "reflex_walker: --duration and --cost take seconds in (0, 1e6]\n%s", usage);
        return 2;
    }
    if (amputee) {
        (void)wm_walker_amputee(&w);
        if (cmg) (void)wm_walker_add_cmg(&w);
        if (cmg_inactive) w.cmg.on = 0; /* its mass and inertia in the shank, no gyroscope */
        if (walkmech) { /* the WalkMECH leg's device (its defaults: docs/readings.md) in place of the 3R60 */
            const wm_walkmech_leg_t leg = wm_walkmech_leg_default();
            (void)wm_walker_use_walkmech(&w, &leg);
        }
        if (cmg && trip_threshold > 0.0) w.cmg.trip.threshold = (wm_real)trip_threshold;
        if (cmg && !isnan(gamma0_deg)) w.cmg.cmg.gamma0 = (wm_real)(gamma0_deg * (double)WM_DEG);
        w.cmg.y_right = y_right;
    }
    if (table1) { /* the paper's Table 1 as SCONE quotes it, in place of Geyer's file */
        w.reflex[0] = w.reflex[1] = wm_reflex_table1();
        published = 1;
    }
    if (!params && !published)
        params = cmg ? "data/amputee_cmg_params.txt" : walkmech ? "data/amputee_walkmech_params.txt"
                 : amputee ? "data/amputee_params.txt" : "data/walker_params.txt";
    if (published && !list && cost_duration <= 0.0 && !fall_serve)
        printf("parameters: Geyer & Herr 2010's published set (%s, nms_model_MechInit)\n",
               table1 ? "the paper's Table 1 as SCONE's GH2010 controller quotes it: wm_reflex_table1"
                      : "Geyer's nms_model_ControlInit: wm_reflex_default");
    if (params) { /* a file over the published set: parameters and model options by name */
        const int n = walker_params_read(params, &w);
        if (n < 0) return 1;
        if (cost_duration <= 0.0 && !list && !fall_serve)
            printf("parameters: %s (%d names set; the walker has %d parameters)\n", params, n,
                   wm_walker_params_count(&w));
    }
    if (cost_duration <= 0.0 && !list && !fall_serve) {
        printf("model options:");
        for (i = 0; i < WM_WALKER_OPTIONS; ++i)
            printf(" %s %g", wm_walker_option_name(i), (double)wm_walker_option_get(&w, i));
        printf("\n");
    }
    if (cost_duration > 0.0) return serve_costs(&w, cost_duration, by_distance, n_terrains);
    if (list) {
        wm_real p[WM_WALKER_PARAMS_MAX];
        wm_walker_params_get(&w, p);
        for (i = 0; i < wm_walker_params_count(&w); ++i) printf("%s %.17g\n", wm_walker_param_name(i), (double)p[i]);
        for (i = 0; i < WM_WALKER_OPTIONS; ++i)
            printf("%s %.17g\n", wm_walker_option_name(i), (double)wm_walker_option_get(&w, i));
        return 0;
    }
    if (t_trip >= 0.0) return trip_study(&w, t_trip, trip_phase, trip_scan, csv_path, fall_gains, fall_serve);
    if (csv_path) {
        lc.csv = cli_open_out(csv_path);
        {
            fprintf(lc.csv, "t,x,z,trunk_deg,hip_R,knee_R,ankle_R,hip_L,knee_L,ankle_L,"
                            "fx_R,fz_R,fx_L,fz_L");
            for (i = 0; i < 2 * WM_WALKER_MUSCLES; ++i)
                fprintf(lc.csv, ",stim_%s_%s", i < WM_WALKER_MUSCLES ? "R" : "L",
                        wm_walker_muscle_name(i % WM_WALKER_MUSCLES));
            fprintf(lc.csv, ",top_x,top_z,knee_R_x,knee_R_z,ankle_R_x,ankle_R_z,heel_R_x,heel_R_z,"
                            "ball_R_x,ball_R_z,knee_L_x,knee_L_z,ankle_L_x,ankle_L_z,heel_L_x,"
                            "heel_L_z,ball_L_x,ball_L_z,fz_peak_R_bw,fz_peak_L_bw,stance_R\n");
        }
    }
    if (terrain_k < 0 || terrain_k > 3 || n_terrains < 1 || n_terrains > 4) {
        fprintf(stderr, "--terrain takes 0..3, --terrains 1..4\n");
        return 1;
    }
    set_terrain(&w, terrain_k);
    if (terrain_k) printf("terrain: rough %d (1 cm, flat for 10 m)\n", terrain_k);
    if ((lc.view = sibling_out(csv_path, "_view")) != NULL) { /* for examples/view/view.py */
        char title[256];
        snprintf(title, sizeof title, "reflex walker%s: %s%s%s", amputee ? ", amputee" : "",
                 params ? params : table1 ? "Geyer & Herr 2010's Table 1 set" : "Geyer's published set",
                 cmg ? ", with the CMG" : "", terrain_k ? ", rough terrain" : "");
        view_biped_header(lc.view, title, &w.body, amputee ? "R" : NULL, cmg);
        if (w.body.terrain) {
            fprintf(lc.view, "# terrain: %.4f %.4f", (double)w.body.terrain_flat, (double)w.body.terrain_tile);
            for (i = 0; i < w.body.terrain_n; ++i) fprintf(lc.view, " %.5f", (double)w.body.terrain[i]);
            fprintf(lc.view, "\n");
        }
    }
    c0 = clock();
    (void)wm_walker_run(&w, NULL, (wm_real)duration, &work, &result, observe, &lc);
    wall = (double)(clock() - c0) / CLOCKS_PER_SEC;
    cli_close_out(lc.csv, csv_path);
    view_run_events(lc.view, &result);
    cli_close_out(lc.view, "the _view.csv beside the output");
    gait_summary(&result, gait);
    strides = csv_path ? stride_average(&result, csv_path) : 0;
    mass = (double)wm_walker_mass(&w);
    printf("\n%s after %.2f s (%d and %d steps), status %d\n",
           result.fell ? "fell" : "walking", (double)result.t_end, result.n_td[0], result.n_td[1],
           (int)result.status);
    printf("walked_s = %.3f s\n", (double)result.t_end);
    printf("fell = %d\n", result.fell);
    printf("distance_m = %.3f m\n", (double)result.distance);
    printf("speed = %.4f m/s\n", (double)result.speed);
    printf("steps = %d\n", result.n_td[0] + result.n_td[1]);
    if (csv_path) printf("strides_averaged = %d\n", strides);
    print_gait(&w, gait);
    printf("metabolic_J = %.1f J\n", (double)result.metabolic);
    if (result.distance > 0)
        printf("cost_of_transport = %.4f J/(kg m)\n",
               (double)result.metabolic / (mass * (double)result.distance));
    printf("cost_eq3 = %.6g\n", (double)wm_walker_cost(&w, &result, (wm_real)duration, 0));
    printf("peak_grf_bw = %.3f BW (at every integrator step; the CSV's fz_peak columns)\n", (double)result.peak_force_bw);
    printf("stance_peak_grf_bw = %.3f BW (each stance's peak, mean of %d stances)\n",
           (double)result.stance_peak_force_mean, result.quality_toe_offs);
    printf("stride_peak_grf_bw = %.3f BW (the largest of those stances' peaks: the per-stride peak)\n",
           (double)result.stance_peak_force_max);
    printf("trunk_lean_mean_deg = %.2f deg (forward, from the 4th step on)\n",
           (double)(result.trunk_lean_mean / WM_DEG));
    printf("toe_off_plantarflexion_deg = %.2f deg (mean of %d lift-offs)\n",
           (double)(-result.toe_off_ankle / WM_DEG), result.quality_toe_offs);
    printf("swing_knee_peak_flexion_deg = %.2f deg (mean of %d swings)\n",
           (double)(result.swing_knee_peak / WM_DEG), result.quality_swings);
    printf("stance_ankle_work_J = %.2f J (positive ankle work a stance)\n", (double)result.stance_ankle_work);
    if (amputee && !walkmech) { /* the 3R60's two flexions (Blumentritt et al. 1997: stance flexion up to 15 deg) */
        if (w.body.stance_joint)
            printf("prosthetic_stance_flexion_deg = %.2f deg (each stance's peak sigma, mean of %d; "
                   "Blumentritt et al. 1997: up to 15)\n",
                   (double)(result.prosthetic_stance_flexion / WM_DEG), result.prosthetic_stances);
        else
            printf("prosthetic_stance_flexion_deg = 0 deg (ebs_switch: the 3R60 on one switched joint)\n");
        printf("prosthetic_swing_flexion_deg = %.2f deg (each swing's peak, mean of %d)\n",
               (double)(result.prosthetic_swing_flexion / WM_DEG), result.prosthetic_swings);
    }
    if (amputee && !walkmech) { /* Timmers D-14..D-23: 5.22 intact, 4.74 prosthetic, 5.27 with the CMG */
        printf("intact_shank_foot_omega = %.3f rad/s (Timmers 5.22)\n", shank_foot_omega(&w, 1));
        printf("prosthetic_shank_foot_omega = %.3f rad/s (Timmers %s)\n", shank_foot_omega(&w, 0),
               cmg ? "5.27 with the CMG" : "4.74");
    }
    if (w.cmg.on) { /* the walk controller alone (no obstacle): its parasitic torque */
        printf("cmg_tau_ap_walk_peak = %.4f N m (planar: D-8's -w_z is 0 and D-7 cancels the rest)\n",
               (double)result.ap_walk_peak);
        printf("cmg_tau_gm_peak = %.3f N m (the feed-forward; limit %.0f)\n", (double)result.gm_peak,
               (double)w.cmg.cmg.tau_max);
        printf("cmg_trip_detections = %d (walking's swing peak %.0f m/s^2, threshold %.0f)\n",
               result.t_detect >= 0, (double)result.trip_peak_walk, (double)w.cmg.trip.threshold);
    }
    if (walkmech) {
        printf("pushoff_from_storage_pct = %.1f %% (what C2, C3 and CL gave back over the ankle's push-off work; "
               "Unal et al. 76 %%; %d push-offs)\n",
               result.walkmech_pushoff_g > 0 ? 100.0 * (double)(result.walkmech_from_storage / result.walkmech_pushoff_g) : 0.0,
               result.walkmech_pushoffs);
        printf("walkmech_pushoff_work_J = %.2f J (the prosthetic ankle's, a push-off)\n", (double)result.walkmech_pushoff_g);
        printf("walkmech_from_storage_J = %.2f J (what C2, C3 and CL gave back while CL was engaged, a push-off)\n",
               (double)result.walkmech_from_storage);
        printf("walkmech_cl_lost_J = %.3f J (CL's energy at its release, a push-off)\n", (double)result.walkmech_cl_lost);
        printf("stance_knee_flexion_max_deg = %.2f deg (the prosthetic knee, touchdown to heel-off)\n",
               (double)(result.walkmech_stance_knee_max / WM_DEG));
        printf("swing_toe_contacts = %d (the prosthetic foot's contacts between toe-off and heel strike, "
               "in %d swings after the first four touchdowns)\n", result.walkmech_swing_contacts,
               result.walkmech_swings);
    }
    printf("realtime_factor = %.1f\n", wall > 0 ? (double)result.t_end / wall : 0.0);
    printf("simulated_s = %.3f s\n", (double)result.t_end);
    return 0;
}
