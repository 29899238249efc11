/* atknee_swing.c - the swing phase of the All-Terrain knee (Toronto MHSc) at three cadences.

   Toronto MHSc drives a biped model's thigh with reference kinematics and lets the prosthetic knee
   swing passively under its variable-friction controller and extension assist (ch 5-7). Here
   the thigh follows Winter's (1991) ensemble hip angle at slow, natural and fast cadence
   (data/winter1991_*_2pct.csv; the pelvis taken as upright, so thigh angle = hip flexion),
   fitted with an 8-harmonic Fourier series as Toronto MHSc fits its hip paths; the hip point is
   fixed. The swing starts at toe-off, found where Winter's vertical ground reaction force
   falls to 0.5 N/kg, with Winter's knee angle and rate there, and runs to the next heel contact.
   The knee is the prosthesis.h All-Terrain knee with the 11 kN/m extension-assist spring
   (Table 5-1), its variable-friction profile, its uniform stiction (updated once a step, as a
   discrete friction controller would be: wm_swing_leg_update), and the Timmers Table A-2
   extension limit (1 deg), all in the library's swing leg (wm_swing_leg_*); the core RK4
   integrates with event location at the limit.

   Our assumptions: the cadences 87, 105 and 123 steps/min are those usually quoted for
   Winter's slow, natural and fast groups (the data files carry no time); the shank-foot is
   Toronto MHSc Table 6-1's prosthetic shank (0.7646 kg, 0.407 m) and foot (0.98 kg), the shank a
   uniform rod, the foot a 0.25 x 0.094 m box with its centre 0.44 m below the knee; thigh 0.44 m.

   Usage: atknee_swing [out.csv]   Ends with summary lines `name = value unit`. */
#include <stdio.h>

#include "prosthesis.h"
#include "winter.h"
#include "cli.h"

static double simulated_s; /* the simulated time of every run, s (the summary's last line) */

typedef struct swing_result {
    double rmse, peak, peak_ref, toe_off_pct;
    int ok;
} swing_result;

static swing_result run_cadence(const char *name, const char *path, double cadence, FILE *csv)
{
    static winter_table w;
    swing_result res;
    wm_swing_leg_t p = wm_swing_leg_default();
    wm_knee_t ak;
    wm_swing_sim sim;
    wm_real hip[50], knee[50], fz[51], knee_rate, y[2], work[WM_RK4_WORK_LEN(2)], t;
    wm_fourier_t knee_fit;
    wm_body_t parts[2], shank;
    const wm_real period = (wm_real)(120.0 / cadence), h = WM_R(1e-4);
    int to_idx[4], i, n_to;
    double se = 0.0;
    int n_se = 0;
    res.ok = 0;
    res.peak = -1e9;
    res.peak_ref = -1e9;
    if (winter_load_rows(path, &w, 51, W91_COLS) != 0) return res;
    for (i = 0; i < 51; ++i) {
        if (i < 50) {
            hip[i] = (wm_real)(w.v[i][W91_HIP] * 0.017453292519943295);
            knee[i] = (wm_real)(w.v[i][W91_KNEE] * 0.017453292519943295);
        }
        fz[i] = (wm_real)w.v[i][W91_GRF_Z];
    }
    n_to = wm_gait_toe_offs(fz, 51, WM_R(0.5), to_idx, 4);
    if (n_to < 1) return res;
    res.toe_off_pct = 2.0 * to_idx[0];

    p.leg.seg[0] = (wm_segment_t){/* Table 6-1; prescribed */
                                  .mass = WM_R(8.75), .inertia = WM_R(0.15),
                                  .com = {.x = WM_R(0.0), .z = WM_R(-0.19)},
                                  .distal = {.x = WM_R(0.0), .z = WM_R(-0.44)}};
    /* shank: uniform rod of 0.407 m */
    parts[0] = (wm_body_t){.mass = WM_R(0.7646),
                           .inertia = WM_R(0.7646) * WM_R(0.407) * WM_R(0.407) / WM_R(12.0),
                           .d = WM_R(0.2035)};
    /* foot: 0.25 x 0.094 m box */
    parts[1] = (wm_body_t){.mass = WM_R(0.98),
                           .inertia = WM_R(0.98) * (WM_R(0.0625) + WM_R(0.008836)) / WM_R(12.0),
                           .d = WM_R(0.44)};
    shank = wm_pendulum_combine(parts, 2);
    p.leg.seg[1].mass = shank.mass;
    p.leg.seg[1].com = wm_vec2_make(WM_R(0.0), -shank.d);
    p.leg.seg[1].inertia = shank.inertia - shank.mass * shank.d * shank.d;
    p.leg.seg[1].distal = wm_vec2_make(WM_R(0.0), WM_R(-0.407));
    if (wm_leg_check(&p.leg) != WM_OK) return res;
    if (wm_fourier_fit(hip, 50, period, 8, &p.thigh) != WM_OK ||
        wm_fourier_fit(knee, 50, period, 8, &knee_fit) != WM_OK)
        return res;
    p.hip_z.n = 0; /* a fixed hip */
    p.hip_z.a0 = WM_R(0.9);
    ak = wm_knee_default(WM_KNEE_ATK);
    ak.atk = wm_atk_default(WM_ATK_SPRING_11KN);
    ak.stop = wm_limit_preset_get(WM_LIMIT_SEED004_KNEE_FLEXION);
    ak.stop.k = WM_R(1000.0); /* a firm extension stop, our assumption */
    ak.stop.c = WM_R(5.0);
    if (wm_swing_leg_check(&p) != WM_OK || wm_knee_check(&ak) != WM_OK) return res;
    sim.model = &p;
    sim.knee = &ak;
    sim.knee_state = wm_knee_state_init();

    t = period * (wm_real)to_idx[0] / WM_R(50.0);
    {
        wm_real thd, th = wm_fourier_eval(&p.thigh, t, &thd, NULL);
        wm_real kap = wm_fourier_eval(&knee_fit, t, &knee_rate, NULL);
        y[0] = th - kap; /* shank = thigh - knee flexion */
        y[1] = thd - knee_rate;
    }
    for (i = to_idx[0]; i <= 50; ++i) {
        const wm_real goal = period * (wm_real)i / WM_R(50.0);
        wm_swing_out o;
        wm_real kappa;
        double ref = w.v[i][W91_KNEE];
        while (t < goal - WM_R(1e-12)) {
            wm_real step_goal = t + h < goal ? t + h : goal;
            const wm_real t0 = t;
            if (wm_swing_leg_advance(&sim, &t, step_goal, h, y, work) != WM_OK) return res;
            simulated_s += (double)(t - t0);
            wm_swing_leg_update(&sim, t, y); /* the stiction mode follows the end of the step */
        }
        if (wm_swing_leg_eval(&sim, t, y, NULL, &o) != WM_OK) return res;
        kappa = o.kappa;
        if (csv)
            fprintf(csv, "%s,%d,%.4f,%.3f,%.3f\n", name, 2 * i, (double)t,
                    (double)(kappa / WM_DEG), ref);
        se += ((double)(kappa / WM_DEG) - ref) * ((double)(kappa / WM_DEG) - ref);
        ++n_se;
        if ((double)(kappa / WM_DEG) > res.peak) res.peak = (double)(kappa / WM_DEG);
        if (ref > res.peak_ref) res.peak_ref = ref;
    }
    res.rmse = sqrt(se / n_se);
    res.ok = 1;
    return res;
}

static const char usage[] =
    "usage: atknee_swing [out.csv]\n  the All-Terrain knee's swing at Winter's three cadences; out.csv: the knee over each swing\n";

int main(int argc, char **argv)
{
    static const char *names[3] = {"slow", "natural", "fast"};
    static const char *paths[3] = {"data/winter1991_slow_2pct.csv", "data/winter1991_natural_2pct.csv",
                                   "data/winter1991_fast_2pct.csv"};
    static const double cadence[3] = {87.0, 105.0, 123.0};
    swing_result r[3];
    FILE *csv = cli_open_out(cli_output_arg(argc, argv, usage));
    int i;
    if (csv) fprintf(csv, "cadence,pct_stride,t_s,knee_deg,winter_knee_deg\n");
    for (i = 0; i < 3; ++i) {
        r[i] = run_cadence(names[i], paths[i], cadence[i], csv);
        if (!r[i].ok) {
            printf("%s: simulation failed\n", names[i]);
            return 1;
        }
    }
    cli_close_out(csv, argv[1]);
    printf("%8s %10s %12s %14s %10s\n", "cadence", "toe-off %", "peak (deg)", "Winter (deg)",
           "RMSE (deg)");
    for (i = 0; i < 3; ++i)
        printf("%8s %10.0f %12.2f %14.2f %10.2f\n", names[i], r[i].toe_off_pct, r[i].peak,
               r[i].peak_ref, r[i].rmse);
    for (i = 0; i < 3; ++i) {
        printf("rmse_knee_%s_deg = %.3f deg\n", names[i], r[i].rmse);
        printf("peak_flexion_%s_deg = %.2f deg\n", names[i], r[i].peak);
    }
    printf("paper_rmse_comparable = 0 (Toronto MHSc Table 7-1's knee RMSE of 1.42, 2.85, 8.75 "
           "and 37 deg at 0.5, 1, 1.5 and 2 m/s come from its whole tracking biped; this is the "
           "swing phase alone on Winter's thigh at his three cadences)\n");
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
