/* muscle_curves.c - the Geyer muscle model's curves (Timmers Figs C-2..C-4) and an isometric
   stimulation step of the soleus (SOL, Table C-3).

   Part 1 writes the normalised curves: force-length f_l, parallel and buffer elements over
   l_CE/l_opt in [0, 2] (Fig C-2), the tendon over strain [0, 0.08] (Fig C-3), and
   force-velocity over v_CE/v_max in [-1, 1] (Fig C-4).
   Part 2 holds SOL's MTU at l_opt + 1.04 l_slack (the length at which a fully active muscle at
   l_opt carries F_max), starts it in static equilibrium at the minimum stimulation, steps the
   stimulation to 1 from 0.1 s to 0.6 s and integrates activation and l_CE with the core RK4.
   At rest the stretched parallel element already carries a few hundred newtons; rise and
   relaxation times are measured over the span from that resting force to the peak.

   Usage: muscle_curves [out.csv]   (long format: series, x, y)
   Ends with summary lines `name = value unit`. */
#include <stdio.h>

#include "muscle.h"
#include "cli.h"

static double simulated_s; /* the simulated time of every run, s (the summary's last line) */

typedef struct isometric {
    const wm_muscle_t *m;
    wm_muscle_shape_t shape;
    wm_real l_mtu, t_on, t_off;
} isometric;

static wm_real stimulation(const isometric *p, wm_real t)
{
    return (t >= p->t_on && t < p->t_off) ? WM_R(1.0) : p->shape.s_min;
}

/* y = (a, l_CE) */
static wm_status isometric_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const isometric *p = (const isometric *)ctx;
    wm_muscle_rate r;
    wm_status st = wm_muscle_derivative(p->m, &p->shape, p->l_mtu, y[1], y[0], &r);
    if (st != WM_OK) return st;
    dy[0] = wm_muscle_activation_rate(&p->shape, y[0], stimulation(p, t));
    dy[1] = r.l_ce_dot;
    return WM_OK;
}

static const char usage[] =
    "usage: muscle_curves [out.csv]\n  the Hill muscle's curves; out.csv: long format (series, x, y)\n";

int main(int argc, char **argv)
{
    FILE *csv = cli_open_out(cli_output_arg(argc, argv, usage));
    isometric p;
    wm_real y[2], work[WM_RK4_WORK_LEN(2)];
    wm_rk4 solver;
    const wm_real h = WM_R(1e-4);
    static double force[10000];
    double peak = 0.0, t90 = -1.0, t10 = -1.0, f_rest, f_end = 0.0;
    int i;

    p.m = wm_muscle_params(WM_MUSCLE_SOL);
    p.shape = wm_muscle_shape_default();
    if (csv) fprintf(csv, "series,x,y\n");
    for (i = 0; i <= 200 && csv; ++i) {
        wm_real l = WM_R(0.01) * (wm_real)i, e = WM_R(0.0004) * (wm_real)i;
        wm_real v = WM_R(-1.0) + WM_R(0.01) * (wm_real)i;
        fprintf(csv, "f_l,%.4f,%.6f\n", (double)l, (double)wm_muscle_fl(&p.shape, l, NULL));
        fprintf(csv, "f_pe,%.4f,%.6f\n", (double)l, (double)wm_muscle_fpe(&p.shape, l, NULL));
        fprintf(csv, "f_be,%.4f,%.6f\n", (double)l, (double)wm_muscle_fbe(&p.shape, l, NULL));
        fprintf(csv, "f_se,%.4f,%.6f\n", (double)e, (double)wm_muscle_fse(&p.shape, e, NULL));
        fprintf(csv, "f_v,%.4f,%.6f\n", (double)v, (double)wm_muscle_fv(&p.shape, v, NULL));
    }

    p.l_mtu = p.m->l_opt + p.m->l_slack * (WM_R(1.0) + p.shape.eps_ref);
    p.t_on = WM_R(0.1);
    p.t_off = WM_R(0.6);
    y[0] = p.shape.s_min;
    if (wm_muscle_equilibrium(p.m, &p.shape, p.l_mtu, y[0], &y[1]) != WM_OK) return 1;
    solver = wm_rk4_make(2, isometric_rhs, &p, work);
    {
        wm_muscle_rate r;
        (void)wm_muscle_derivative(p.m, &p.shape, p.l_mtu, y[1], y[0], &r);
        f_rest = (double)r.f_mtu;
    }
    printf("%7s %8s %10s %10s\n", "t (s)", "a", "l_CE (cm)", "F (N)");
    for (i = 0; i < 10000; ++i) {
        wm_real t = h * (wm_real)i;
        wm_muscle_rate r;
        if (wm_rk4_step(&solver, t, h, y, y) != WM_OK) {
            printf("integration failed at t = %g s\n", (double)t);
            return 1;
        }
        simulated_s += (double)h;
        t += h;
        (void)wm_muscle_derivative(p.m, &p.shape, p.l_mtu, y[1], y[0], &r);
        f_end = force[i] = (double)r.f_mtu;
        if (f_end > peak) peak = f_end;
        if (csv && i % 10 == 9) {
            fprintf(csv, "sol_force_N,%.4f,%.3f\n", (double)t, f_end);
            fprintf(csv, "sol_activation,%.4f,%.5f\n", (double)t, (double)y[0]);
            fprintf(csv, "sol_lce_m,%.4f,%.6f\n", (double)t, (double)y[1]);
        }
        if (i % 500 == 499)
            printf("%7.3f %8.4f %10.4f %10.1f\n", (double)t, (double)y[0], 100.0 * (double)y[1],
                   f_end);
    }
    /* rise and relaxation times over the span from the resting force to the peak */
    for (i = 0; i < 10000; ++i) {
        double t = (double)h * (i + 1);
        if (t90 < 0.0 && force[i] >= f_rest + 0.9 * (peak - f_rest)) t90 = t - (double)p.t_on;
        if (t >= (double)p.t_off && t10 < 0.0 && force[i] <= f_rest + 0.1 * (peak - f_rest))
            t10 = t - (double)p.t_off;
    }
    cli_close_out(csv, argv[1]);
    printf("sol_rest_force_N = %.2f N\n", f_rest);
    printf("sol_peak_force_N = %.1f N\n", peak);
    printf("sol_f_max_N = %.1f N\n", (double)p.m->f_max);
    printf("sol_rise_time_90pct_ms = %.1f ms\n", 1e3 * t90);
    printf("sol_relaxation_time_90pct_ms = %.1f ms\n", 1e3 * t10);
    printf("sol_final_force_N = %.2f N\n", f_end);
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
