/* biped_swing.c - the Toronto MHSc thesis's swing on its own biped, from optimised gains.

   The C side of examples/python/biped_experiment.py: it reads the parameters that the Python
   run's CMA-ES found (the seven generators' gains per cadence and the All-Terrain knee's
   settings: per cadence with the spring inside the thesis's 8-14 kN/m, per cadence free, and
   one for all three) and runs the thesis's swing phase of the right leg (Winter's 1991 toe-off
   to heel contact, the left foot standing) on the thesis's Table 6-1 biped (wm_biped_toronto:
   the prosthetic shank and foot on the right) at Winter's slow, natural and fast cadence:
   every joint driven (the joints' RMSE, beside the thesis's Table 6-3: below 0.3 deg), then
   the All-Terrain knee in place of the right knee's generator, as it comes (11 kN/m; every
   joint's angle and angular-velocity RMSE), tuned, and at the one setting. Winter's cadences
   are paired with the thesis's speed of the nearest cadence it prints (Table 4-4, its amputee:
   84.3, 106.8, 126.5 steps/min at 1, 1.5, 2 m/s), so the knee's RMSE stands beside Table
   7-1's 2.85, 8.75, 37 deg and 37.64, 67.32, 171.73 deg/s (the references are Winter's, the
   thesis's its subject's).
   The references, the start and the cost are the library's (wm_fourier_fit and
   wm_fourier_shift, wm_gait_toe_offs, wm_biped_pose, wm_biped_problem_cost), as in the Python
   run, so the two agree to rounding.

   Usage: biped_swing [out.csv [gains.txt]]   (gains: default data/biped_gains.txt, a run of
   biped_experiment.py kept with the data, its header says which; out.csv: the knee over each
   swing, the reference, the five runs and the hips-driven one)
   Ends with summary lines `name = value unit`. */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "bodies.h"
#include "winter.h"
#include "cli.h"
#include "view.h"

#define N_SAMPLES 40
static const char *names[3] = {"slow", "natural", "fast"};
static const double cadences[3] = {87.0, 105.0, 123.0}; /* steps/min (our assumption) */
/* the thesis's speed at the nearest cadence (Table 4-4, amputee: 84.27, 106.82, 126.45
   steps/min) and its knee's RMSE there, angle (deg) and angular velocity (deg/s) (Table 7-1) */
static const char *paired[3] = {"1 m/s", "1.5 m/s", "2 m/s"};
static const double paired_cadence[3] = {84.27, 106.82, 126.45};
static const double paper_knee[3] = {2.85, 8.75, 37.00}, paper_knee_rate[3] = {37.64, 67.32, 171.73};
/* Table 7-2 (the hips driven): the knee's RMSE, angle and angular velocity, at the same speeds */
static const double paper_hip_knee[3] = {4.56, 11.73, 41.36}, paper_hip_knee_rate[3] = {40.65, 87.92, 165.23};
static const char *joint_names[6] = {"hip_R", "knee_R", "ankle_R", "hip_L", "knee_L", "ankle_L"};
static double simulated_s;

typedef struct params {
    double kp[3][7], kd[3][7], hip_kp[3][7], hip_kd[3][7], friction[3], assist[3], free_friction[3],
        free_assist[3], friction_all, assist_all;
} params;
#define N_PARAMS (3 * 32 + 2)

/* A parameter's slot by name (NULL for an unknown name). */
static double *param_slot(params *p, const char *name)
{
    char want[64];
    int c, g;
    if (!strcmp(name, "all_atk_friction_scale")) return &p->friction_all;
    if (!strcmp(name, "all_atk_assist_N_per_m")) return &p->assist_all;
    for (c = 0; c < 3; ++c) {
        for (g = 0; g < 7; ++g) {
            sprintf(want, "%s_kp_%d", names[c], g);
            if (!strcmp(name, want)) return &p->kp[c][g];
            sprintf(want, "%s_kd_%d", names[c], g);
            if (!strcmp(name, want)) return &p->kd[c][g];
            sprintf(want, "%s_hip_kp_%d", names[c], g);
            if (!strcmp(name, want)) return &p->hip_kp[c][g];
            sprintf(want, "%s_hip_kd_%d", names[c], g);
            if (!strcmp(name, want)) return &p->hip_kd[c][g];
        }
        sprintf(want, "%s_atk_friction_scale", names[c]);
        if (!strcmp(name, want)) return &p->friction[c];
        sprintf(want, "%s_atk_assist_N_per_m", names[c]);
        if (!strcmp(name, want)) return &p->assist[c];
        sprintf(want, "%s_atk_free_friction_scale", names[c]);
        if (!strcmp(name, want)) return &p->free_friction[c];
        sprintf(want, "%s_atk_free_assist_N_per_m", names[c]);
        if (!strcmp(name, want)) return &p->free_assist[c];
    }
    return NULL;
}

/* "name value" lines (walkmech.optimize.write_parameters) and '#' comments; every one of the
   3 x 32 + 2 parameters exactly once. 0 on success; otherwise 1 after a message naming the file and,
   for a bad line, the line. */
static int read_params(const char *path, params *p)
{
    char line[256], name[64], rest[2];
    double v, *slot;
    int found = 0, n_line = 0;
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "cannot open %s (run examples/python/biped_experiment.py)\n", path);
        return 1;
    }
    { /* every slot NaN: a second line of one name is found as a duplicate */
        double *d = (double *)p;
        size_t i;
        for (i = 0; i < sizeof *p / sizeof *d; ++i) d[i] = NAN;
    }
    while (fgets(line, sizeof line, f)) {
        int fields;
        ++n_line;
        if (line[0] == '#' || strspn(line, " \t\r\n") == strlen(line)) continue;
        fields = sscanf(line, "%63s %lf %1s", name, &v, rest);
        if (fields != 2 || !isfinite(v)) {
            fprintf(stderr, "%s:%d: not a 'name value' line\n", path, n_line);
            fclose(f);
            return 1;
        }
        if (!(slot = param_slot(p, name))) {
            fprintf(stderr, "%s:%d: unknown parameter '%s'\n", path, n_line, name);
            fclose(f);
            return 1;
        }
        if (!isnan(*slot)) {
            fprintf(stderr, "%s:%d: '%s' given twice\n", path, n_line, name);
            fclose(f);
            return 1;
        }
        *slot = v;
        ++found;
    }
    fclose(f);
    if (found != N_PARAMS) {
        fprintf(stderr, "%s: %d parameter lines, %d needed (each once)\n", path, found, N_PARAMS);
        return 1;
    }
    return 0;
}

/* One cadence's problem: references in the problem's time (0 at the right toe-off), the
   start, eq 5's ranges. */
static int setup(int c, const wm_biped_t *m, wm_biped_problem *p)
{
    static winter_table w;
    static const char *paths[3] = {"data/winter1991_slow_2pct.csv", "data/winter1991_natural_2pct.csv",
                                   "data/winter1991_fast_2pct.csv"};
    static const int cols[3] = {W91_HIP, W91_KNEE, W91_ANKLE};
    const wm_real period = (wm_real)(120.0 / cadences[c]);
    wm_real fz[51], coord[7], rate[7], t0;
    int idx[4], leg, j, i, g;
    if (winter_load_rows(paths[c], &w, 51, W91_COLS) != 0) return 1;
    for (i = 0; i < 51; ++i) fz[i] = (wm_real)w.v[i][W91_GRF_Z];
    if (wm_gait_toe_offs(fz, 51, WM_R(0.5), idx, 4) < 1) return 1;
    t0 = period * (wm_real)idx[0] / WM_R(50.0);
    memset(p, 0, sizeof *p);
    p->model = m;
    if (wm_biped_tracking_default(&p->tracking) != WM_OK) return 1;
    for (leg = 0; leg < 2; ++leg)
        for (j = 0; j < 3; ++j) { /* the left leg half a stride (25 samples) later */
            wm_real y[50], lo = WM_R(1e9), hi = WM_R(-1e9), d;
            wm_fourier_t f;
            for (i = 0; i < 50; ++i) y[i] = (wm_real)(w.v[(i + 50 - 25 * leg) % 50][cols[j]] * 0.017453292519943295);
            if (wm_fourier_fit(y, 50, period, 8, &f) != WM_OK) return 1;
            g = 3 * leg + j;
            p->tracking.ref[g] = wm_fourier_shift(&f, t0);
            coord[g] = wm_fourier_eval(&p->tracking.ref[g], WM_R(0.0), &rate[g], NULL);
            for (i = 0; i <= 40; ++i) {
                d = wm_fourier_eval(&p->tracking.ref[g], (period - t0) * (wm_real)i / WM_R(40.0), NULL, NULL);
                if (d < lo) lo = d;
                if (d > hi) hi = d;
            }
            p->range[g] = hi - lo > WM_R(1e-3) ? hi - lo : WM_R(1e-3);
        }
    p->tracking.ref[6].w = WM_R(2.0) * WM_PI / period; /* the HAT upright */
    coord[6] = rate[6] = WM_R(0.0);
    p->range[6] = WM_R(0.2);
    if (wm_biped_pose(m, coord, rate, 1, WM_R(0.0), WM_R(1e-3), p->y0) != WM_OK) return 1;
    p->duration = period - t0;
    p->h = WM_R(2.5e-5); /* RK4: wm_biped_toronto's damped ground converges from 3e-5 s down */
    p->n_samples = N_SAMPLES;
    return 0;
}

/* The hips' path of the hip-position-controlled run (Toronto MHSc sec 7.1): Winter's (2009,
   App. A) measured hip motion over one stride from right heel contact (frames 28-96): z the
   greater trochanter's height, x the HAT's forward velocity integrated (its mean as vx, the rest
   a displacement); the stride's time scaled to the cadence's period, its length kept (our
   assumption), shifted to the problem's time and started where the pose puts the hips. As
   examples/python/biped_experiment.py's hip_path. */
static int hip_path(int c, const wm_biped_problem *p, wm_biped_hip_path *hp)
{
    static winter_table w;
    enum { FIRST = 27, N = 69, GTR = 6, VX = 7 }; /* rows of frames 28 .. 96; hip_marker_y, hat_vx */
    const double t_w = 69.0 / 69.9;               /* the stride's duration, s */
    const wm_real period = (wm_real)(120.0 / cadences[c]);
    wm_real z[N], x[N], t0;
    double v_mean = 0.0, d = 0.0, d_mean = 0.0;
    int i;
    if (winter_load("data/winter2009_appA_frames.csv", &w) != 0 || w.rows < FIRST + N) return 1;
    for (i = 0; i < N; ++i) v_mean += w.v[FIRST + i][VX] / N;
    for (i = 0; i < N; ++i) { /* the displacement from the mean progression, trapezoid rule */
        if (i > 0) d += (0.5 * (w.v[FIRST + i][VX] + w.v[FIRST + i - 1][VX]) - v_mean) * (t_w / N);
        x[i] = (wm_real)d;
        d_mean += d / N;
        z[i] = (wm_real)w.v[FIRST + i][GTR];
    }
    for (i = 0; i < N; ++i) x[i] -= (wm_real)d_mean;
    if (wm_fourier_fit(x, N, period, 8, &hp->x) != WM_OK || wm_fourier_fit(z, N, period, 8, &hp->z) != WM_OK)
        return 1;
    /* the problem's time 0: the reference's toe-off, p->duration before the stride's end */
    t0 = period - p->duration;
    hp->x = wm_fourier_shift(&hp->x, t0);
    hp->z = wm_fourier_shift(&hp->z, t0);
    hp->z.a0 += p->y0[1] - wm_fourier_eval(&hp->z, WM_R(0.0), NULL, NULL);
    hp->x0 = p->y0[0] - wm_fourier_eval(&hp->x, WM_R(0.0), NULL, NULL);
    hp->vx = (wm_real)(v_mean * t_w) / period;
    return wm_biped_hip_path_check(hp) != WM_OK;
}

/* RMSE (deg, or deg/s for rates) of generator g over a run's record of coordinates (or of
   their rates: rate 1) against its reference (or the reference's derivative) */
static double rmse_of(const wm_biped_problem *p, const wm_real *record, int g, int rate)
{
    wm_real ref[N_SAMPLES], sim[N_SAMPLES], d;
    wm_error_stats e;
    int i;
    for (i = 0; i < N_SAMPLES; ++i) {
        ref[i] = wm_fourier_eval(&p->tracking.ref[g], p->duration * (wm_real)(i + 1) / (wm_real)N_SAMPLES, &d, NULL);
        if (rate) ref[i] = d;
        sim[i] = record[i * WM_BIPED_GENERATORS + g];
    }
    (void)wm_gait_error(ref, sim, N_SAMPLES, &e);
    return (double)e.rmse / 0.017453292519943295;
}

static double rmse(const wm_biped_problem *p, const wm_real *record, int g) { return rmse_of(p, record, g, 0); }

/* The natural cadence's all-driven swing again, step by step, drawn every 40 ms as a stick
   figure (the HAT, both legs from hip to toe: blocks of rows for gnuplot) into `stick`, and
   every 5 ms into `view` (examples/view/view.py's page and filmstrip). */
static int stick_figure(const wm_biped_problem *p, FILE *stick, FILE *view)
{
    static wm_biped_work w;
    static wm_real rk[WM_RK4_WORK_LEN(WM_BIPED_STATES)];
    wm_biped_sim s;
    wm_real y[WM_BIPED_STATES], t = WM_R(0.0);
    wm_rk4 r;
    int k, leg, i;
    memset(&s, 0, sizeof s);
    s.model = p->model;
    s.tracking = &p->tracking;
    s.knee_state = wm_knee_state_init();
    s.contact = wm_biped_contact_init();
    s.work = &w;
    for (k = 0; k < WM_BIPED_STATES; ++k) y[k] = p->y0[k];
    r = wm_rk4_make(WM_BIPED_STATES, wm_biped_rhs, &s, rk);
    view_biped_header(view, "Toronto biped: the all-driven swing at Winter's natural cadence "
                            "(the prosthetic leg on the right)", p->model, "R", 0);
    for (k = 0; ; ++k) {
        if (k % 5 == 0 && view) { /* every 5 ms: the view's frame */
            wm_biped_out o;
            if (wm_biped_eval(&s, t, y, NULL, &o) != WM_OK) return 1;
            view_biped_row(view, (double)t, w.kin, p->model, &o);
        }
        if (k % 40 == 0) { /* every 40 ms: the figure from the kinematics of an evaluation */
            wm_biped_out o;
            if (wm_biped_eval(&s, t, y, NULL, &o) != WM_OK) return 1;
            for (leg = 0; leg < 2; ++leg) {
                const wm_vec2 top = wm_mb_point(w.kin, 0, p->model->hat.distal, NULL);
                const wm_vec2 pts[5] = {top, w.kin[0].o, w.kin[3 * leg + 2].o, w.kin[3 * leg + 3].o,
                                        wm_mb_point(w.kin, 3 * leg + 3, p->model->contact[4], NULL)};
                for (i = 0; i < 5; ++i)
                    fprintf(stick, "%.4f,%d,%.4f,%.4f\n", (double)t, leg, (double)pts[i].x, (double)pts[i].z);
                fprintf(stick, "\n");
            }
        }
        if (t >= p->duration - WM_R(1e-9)) break;
        {
            const wm_real t1 = t + WM_R(1e-3) < p->duration ? t + WM_R(1e-3) : p->duration;
            if (wm_rk4_integrate(&r, t, t1, p->h, y, NULL, NULL, WM_R(1e-9), NULL) != WM_OK) return 1;
            t = t1;
            wm_biped_update(&s, t, y);
        }
    }
    if (view) { /* the run starts at the right toe-off and ends at its heel strike: its stride
                   began period - duration before the run */
        const double period = 120.0 / cadences[1];
        fprintf(view, "# events: touchdown R %.4f %.4f\n# events: toe-off R 0\n",
                (double)p->duration - period, (double)p->duration);
    }
    return 0;
}

static double run(wm_biped_problem *p, wm_biped_run_work *w, wm_real *record, wm_real *rates)
{
    const wm_real none = WM_R(0.0);
    const double c = (double)wm_biped_problem_run(p, &none, 0, w, record, rates);
    simulated_s += (double)p->duration;
    return c;
}

static const char usage[] =
    "usage: biped_swing [out.csv [gains.txt]]\n"
    "  the Toronto MHSc biped (Table 6-1) swinging the All-Terrain knee at Winter's three\n"
    "  cadences; gains.txt: the servo gains and knee settings (default data/biped_gains.txt);\n"
    "  beside out.csv: out_joints.csv, out_stick.csv, out_view.csv (examples/view/view.py)\n";

#define RUNS 5 /* all driven, ATK 11 kN/m, tuned 8-14 kN/m, tuned free, one setting */

int main(int argc, char **argv)
{
    static wm_biped_problem p;
    static wm_biped_run_work w;
    static wm_real record[N_SAMPLES * WM_BIPED_GENERATORS], rates[N_SAMPLES * WM_BIPED_GENERATORS];
    const char *pos[2];
    static wm_real knee_rec[RUNS + 1][N_SAMPLES]; /* and the hips-driven run's */
    /* beside the output: <out>_joints.csv (every joint against its reference), <out>_stick.csv */
    FILE *csv, *joints_csv, *stick, *view;
    const char *path;
    int i, r;
    clock_t wall = clock();
    const wm_biped_t m = wm_biped_toronto();
    wm_knee_t knee = wm_knee_default(WM_KNEE_ATK);
    const wm_atk_t atk = wm_atk_default(WM_ATK_SPRING_11KN);
    static params prm;
    double joints[3], k_run[RUNS][3], angle_rmse[3][6], rate_rmse[3][6], hip_knee[3], hip_knee_rate[3],
        hip_joints[3];
    static wm_biped_hip_path hp;
    int c, g;
    cli_args(argc, argv, usage, 2, pos);
    path = pos[1] ? pos[1] : "data/biped_gains.txt";
    csv = cli_open_out(pos[0]);
    joints_csv = sibling_out(pos[0], "_joints");
    stick = sibling_out(pos[0], "_stick");
    view = sibling_out(pos[0], "_view");
    if (joints_csv) fprintf(joints_csv, "cadence,t_s,joint,ref_deg,sim_deg\n");
    if (csv)
        fprintf(csv, "cadence,t_s,knee_ref_deg,knee_driven_deg,knee_atk_deg,knee_atk_tuned_deg,"
                     "knee_atk_tuned_free_deg,knee_atk_one_setting_deg,knee_atk_hips_driven_deg\n");
    if (read_params(path, &prm) != 0) return 1;
    for (c = 0; c < 3; ++c) {
        if (setup(c, &m, &p) != 0) return 1;
        for (g = 0; g < 7; ++g) {
            p.tracking.pd[g].kp = (wm_real)prm.kp[c][g];
            p.tracking.pd[g].kd = (wm_real)prm.kd[c][g];
        }
        if (run(&p, &w, record, NULL) < 0.0) return 1;
        for (i = 0; i < N_SAMPLES; ++i) knee_rec[0][i] = record[i * WM_BIPED_GENERATORS + 1];
        for (g = 0; joints_csv && g < 6; ++g)
            for (i = 0; i < N_SAMPLES; ++i) {
                const wm_real t = p.duration * (wm_real)(i + 1) / (wm_real)N_SAMPLES;
                fprintf(joints_csv, "%s,%.4f,%d,%.3f,%.3f\n", names[c], (double)t, g,
                        (double)wm_fourier_eval(&p.tracking.ref[g], t, NULL, NULL) / 0.017453292519943295,
                        (double)record[i * WM_BIPED_GENERATORS + g] / 0.017453292519943295);
            }
        if (stick && c == 1 && stick_figure(&p, stick, view) != 0) return 1;
        joints[c] = 0.0;
        for (g = 0; g < 6; ++g)
            if (rmse(&p, record, g) > joints[c]) joints[c] = rmse(&p, record, g);
        k_run[0][c] = rmse(&p, record, WM_BIPED_KNEE_R);
        /* the All-Terrain knee in place of the right knee's generator: as it comes (Table 7-1's
           run: every joint's angle and angular velocity), tuned in the thesis's springs, tuned
           free, at one setting */
        p.tracking.pd[WM_BIPED_KNEE_R].kp = p.tracking.pd[WM_BIPED_KNEE_R].kd = WM_R(0.0);
        p.knee = &knee;
        for (r = 1; r < RUNS; ++r) {
            const double fr[RUNS] = {0.0, 1.0, prm.friction[c], prm.free_friction[c], prm.friction_all};
            const double as[RUNS] = {0.0, (double)atk.assist.k, prm.assist[c], prm.free_assist[c], prm.assist_all};
            knee.atk = wm_atk_tuned(&atk, (wm_real)fr[r], (wm_real)as[r]);
            if (run(&p, &w, record, rates) < 0.0) return 1;
            for (i = 0; i < N_SAMPLES; ++i) knee_rec[r][i] = record[i * WM_BIPED_GENERATORS + 1];
            k_run[r][c] = rmse(&p, record, WM_BIPED_KNEE_R);
            for (g = 0; r == 1 && g < 6; ++g) {
                angle_rmse[c][g] = rmse_of(&p, record, g, 0);
                rate_rmse[c][g] = rmse_of(&p, rates, g, 1);
            }
        }
        /* the hip-position-controlled model (sec 7.1, Table 7-2): the hips driven, its own gains,
           every joint driven (its joints' RMSE) and then the knee at 11 kN/m */
        if (hip_path(c, &p, &hp) != 0) return 1;
        p.hip_path = &hp;
        p.knee = NULL;
        for (g = 0; g < 7; ++g) {
            p.tracking.pd[g].kp = (wm_real)prm.hip_kp[c][g];
            p.tracking.pd[g].kd = (wm_real)prm.hip_kd[c][g];
        }
        if (run(&p, &w, record, NULL) < 0.0) return 1;
        hip_joints[c] = 0.0;
        for (g = 0; g < 6; ++g)
            if (rmse(&p, record, g) > hip_joints[c]) hip_joints[c] = rmse(&p, record, g);
        p.tracking.pd[WM_BIPED_KNEE_R].kp = p.tracking.pd[WM_BIPED_KNEE_R].kd = WM_R(0.0);
        p.knee = &knee;
        knee.atk = atk;
        if (run(&p, &w, record, rates) < 0.0) return 1;
        hip_knee[c] = rmse_of(&p, record, WM_BIPED_KNEE_R, 0);
        for (i = 0; i < N_SAMPLES; ++i) knee_rec[RUNS][i] = record[i * WM_BIPED_GENERATORS + 1];
        hip_knee_rate[c] = rmse_of(&p, rates, WM_BIPED_KNEE_R, 1);
        p.hip_path = NULL;
        p.knee = NULL;
        for (i = 0; csv && i < N_SAMPLES; ++i) {
            const wm_real t = p.duration * (wm_real)(i + 1) / (wm_real)N_SAMPLES;
            fprintf(csv, "%s,%.4f,%.3f", names[c], (double)t,
                    (double)wm_fourier_eval(&p.tracking.ref[1], t, NULL, NULL) / 0.017453292519943295);
            for (r = 0; r <= RUNS; ++r) fprintf(csv, ",%.3f", (double)knee_rec[r][i] / 0.017453292519943295);
            fprintf(csv, "\n");
        }
    }
    cli_close_out(csv, pos[0]);
    cli_close_out(joints_csv, "the _joints.csv beside it");
    cli_close_out(stick, "the _stick.csv beside it");
    cli_close_out(view, "the _view.csv beside it");
    printf("Toronto MHSc Table 6-1 biped; knee RMSE (deg) beside Table 7-1 at the thesis's nearest cadence\n");
    printf("%8s %16s %12s %13s %11s %12s %22s\n", "cadence", "joints RMSE max", "ATK 11 kN/m",
           "tuned 8-14kN", "tuned free", "one setting", "thesis (Table 7-1)");
    for (c = 0; c < 3; ++c)
        printf("%4s %3.0f %16.3f %12.2f %13.2f %11.2f %12.2f %8s, %5.1f: %6.2f\n", names[c], cadences[c],
               joints[c], k_run[1][c], k_run[2][c], k_run[3][c], k_run[4][c], paired[c], paired_cadence[c],
               paper_knee[c]);
    printf("the All-Terrain knee at 11 kN/m (Table 7-1's run): RMSE of each joint, angle deg / angular velocity deg/s\n");
    printf("%8s", "cadence");
    for (g = 0; g < 6; ++g) printf(" %15s", joint_names[g]);
    printf(" %17s\n", "Table 7-1 knee");
    for (c = 0; c < 3; ++c) {
        printf("%8s", names[c]);
        for (g = 0; g < 6; ++g) printf(" %6.2f / %6.1f", angle_rmse[c][g], rate_rmse[c][g]);
        printf(" %6.2f / %6.2f\n", paper_knee[c], paper_knee_rate[c]);
    }
    printf("the hips driven on Winter's (2009) measured hip motion (sec 7.1), the knee at 11 kN/m: knee RMSE "
           "angle deg / angular velocity deg/s\n%8s %16s %18s %18s %18s\n", "cadence", "joints driven max", "hips driven",
           "hips free", "thesis (Table 7-2)");
    for (c = 0; c < 3; ++c)
        printf("%8s %16.3f %8.2f / %7.1f %8.2f / %7.1f %8.2f / %7.2f\n", names[c], hip_joints[c], hip_knee[c],
               hip_knee_rate[c], k_run[1][c], rate_rmse[c][1], paper_hip_knee[c], paper_hip_knee_rate[c]);
    printf("Table 6-3: every joint driven below 0.3 deg\n");
    for (c = 0; c < 3; ++c) printf("joints_rmse_max_deg_%s = %.3f deg\n", names[c], joints[c]);
    for (c = 0; c < 3; ++c) printf("knee_rmse_deg_%s = %.2f deg (thesis %s: %.2f)\n", names[c], k_run[1][c], paired[c], paper_knee[c]);
    for (c = 0; c < 3; ++c)
        printf("knee_rate_rmse_deg_s_%s = %.1f deg/s (thesis %s: %.2f)\n", names[c], rate_rmse[c][1], paired[c],
               paper_knee_rate[c]);
    for (c = 0; c < 3; ++c)
        printf("knee_rmse_tuned_deg_%s = %.2f deg (spring %.0f N/m, inside 8-14 kN/m)\n", names[c], k_run[2][c],
               prm.assist[c]);
    for (c = 0; c < 3; ++c)
        printf("knee_rmse_tuned_free_deg_%s = %.2f deg (spring %.0f N/m)\n", names[c], k_run[3][c], prm.free_assist[c]);
    for (c = 0; c < 3; ++c) printf("knee_rmse_one_setting_deg_%s = %.2f deg\n", names[c], k_run[4][c]);
    for (c = 0; c < 3; ++c)
        printf("knee_rmse_hips_driven_deg_%s = %.2f deg (thesis %s: %.2f)\nknee_rate_rmse_hips_driven_deg_s_%s = "
               "%.1f deg/s (thesis %s: %.2f)\njoints_rmse_max_hips_driven_deg_%s = %.3f deg\n",
               names[c], hip_knee[c], paired[c], paper_hip_knee[c], names[c], hip_knee_rate[c], paired[c],
               paper_hip_knee_rate[c], names[c], hip_joints[c]);
    for (c = 0; c < 3; ++c)
        for (g = 0; g < 6; ++g)
            printf("joint_rmse_deg_%s_%s = %.2f deg\njoint_rate_rmse_deg_s_%s_%s = %.1f deg/s\n", names[c],
                   joint_names[g], angle_rmse[c][g], names[c], joint_names[g], rate_rmse[c][g]);
    for (c = 0; c < 3; ++c)
        printf("knee_rmse_within_thesis_%s = %d (tuned inside 8-14 kN/m at or below %.2f deg)\n", names[c],
               k_run[2][c] <= paper_knee[c], paper_knee[c]);
    printf("paper_joints_rmse_reproduced = %d (every joint below Table 6-3's 0.3 deg)\n",
           joints[0] < 0.3 && joints[1] < 0.3 && joints[2] < 0.3);
    printf("walked_strides = 0 (the thesis's model and this one run the swing phase of one leg, "
           "toe-off to heel contact, not whole strides)\n");
    printf("realtime_factor = %.1f (every run at RK4 0.025 ms, all included)\n",
           simulated_s / ((double)(clock() - wall) / CLOCKS_PER_SEC));
    { /* Table 7-1's run at the natural cadence again on ROS2 at 1 ms (wm_biped_problem.ros2) */
        static wm_real rk4_rec[N_SAMPLES * WM_BIPED_GENERATORS];
        double sq = 0.0, cpu_rk4, cpu_ros2;
        clock_t t0;
        if (setup(1, &m, &p) != 0) return 1;
        for (g = 0; g < 7; ++g) {
            p.tracking.pd[g].kp = (wm_real)prm.kp[1][g];
            p.tracking.pd[g].kd = (wm_real)prm.kd[1][g];
        }
        p.tracking.pd[WM_BIPED_KNEE_R].kp = p.tracking.pd[WM_BIPED_KNEE_R].kd = WM_R(0.0);
        knee.atk = wm_atk_tuned(&atk, WM_R(1.0), atk.assist.k);
        p.knee = &knee;
        t0 = clock();
        if (run(&p, &w, rk4_rec, NULL) < 0.0) return 1;
        cpu_rk4 = (double)(clock() - t0) / CLOCKS_PER_SEC;
        p.ros2 = 1;
        p.h = WM_R(1e-3);
        p.jac_reuse = 4;
        t0 = clock();
        if (run(&p, &w, record, NULL) < 0.0) return 1;
        cpu_ros2 = (double)(clock() - t0) / CLOCKS_PER_SEC;
        for (i = 0; i < N_SAMPLES; ++i)
            for (g = 0; g < 6; ++g) {
                const double d = (double)(record[i * WM_BIPED_GENERATORS + g] - rk4_rec[i * WM_BIPED_GENERATORS + g]);
                sq += d * d;
            }
        printf("ros2_rms_vs_rk4_deg = %.4f deg (Table 7-1's run, natural cadence: ROS2 at 1 ms, its Jacobian "
               "by differences kept 4 steps, beside RK4 at 0.025 ms; six joints)\n",
               sqrt(sq / (6.0 * N_SAMPLES)) / 0.017453292519943295);
        printf("ros2_speedup_vs_rk4 = %.0f (CPU time of the two runs)\n",
               cpu_ros2 > 0.0 ? cpu_rk4 / cpu_ros2 : 0.0);
    }
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
