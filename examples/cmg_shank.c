/* cmg_shank.c - Timmers's CMG in a swinging prosthetic shank: walk control, a trip, and the
   fall-prevention torque.

   The prosthetic shank-foot of Timmers Table A-1 (shank 0.2 kg at 0.2 m, foot 0.55 kg at
   0.46 m below the knee) carries the 1 kg CMG 0.05 m below the shank's centre of mass, and
   swings about the knee (about the shank frame's y axis) from 25 deg. (a) The walk controller
   in its swing mode tracks gamma' = -w_z (= 0 in a planar swing) with the D-7 feed-forward, so
   the parasitic AP torque on the shank stays small. (b) At 1.0 s a synthetic trip, a 4000 m/s^2
   half-sine of 5 ms, reaches the shank accelerometer (AP), which also sees the swing's own
   tangential acceleration at the CMG. The trip detector (10-80 Hz band-pass, 2000 m/s^2, 1 kHz)
   fires, and for 0.5 s the fall-prevention controller (D-11..D-13) commands the gimbal rate
   through the PI; then walk control resumes.

   The gimbal loop is integrated continuously (RK4, 10 us) as in Timmers' Simulink model:
   with k_p = 20 N m s/rad on the flywheel's 6.0e-4 kg m^2 a 1 kHz discrete PI would be
   unstable (see cmg.h). The CMG's contribution to the swing inertia is taken at gamma0.
   Inputs of D-11 that Timmers leaves to his gait model are ours: the leg angle is the shank's
   angle, the target 20 deg, the leg length 0.95 m, the other leg in stance.

   Usage: cmg_shank [out.csv]   (t, gamma, gamma', tau_GM, tau_AP, |dH|: Timmers Fig 6)
   Ends with summary lines `name = value unit`. */
#include <stdio.h>

#include "cmg.h"
#include "prosthesis.h"
#include "cli.h"

static double simulated_s; /* the simulated time of every run, s (the summary's last line) */

typedef struct shank {
    wm_cmg_t cmg;
    wm_cmg_gains_t gains;
    wm_real inertia, mgd; /* about the knee: I (kg m^2) and m g d (N m) */
    wm_cmg_mode mode;
    wm_cmg_fall_in fall;
    wm_real trip_t0, trip_amp, trip_len; /* the synthetic trip */
} shank;

typedef struct shank_out {
    wm_real tau_gm, phi_acc;
    wm_vec3 tau_shank;
} shank_out;

/* y = (phi, phi', gamma, gamma', PI integral) */
static void shank_eval(const shank *p, const wm_real *y, wm_real *dy, shank_out *o)
{
    const wm_vec3 w = wm_vec3_make(WM_R(0.0), y[1], WM_R(0.0));
    const wm_real ff = wm_cmg_feedforward(&p->cmg, y[2], w); /* D-7 */
    wm_cmg_pi_state s;
    wm_cmg_fall_in in = p->fall;
    s.integral = y[4];
    in.alpha = y[0];
    in.alpha_dot = y[1];
    o->tau_gm = wm_cmg_controller_torque(&p->cmg, &p->gains, &s, p->mode, y[2], y[3], w, &in, &dy[4]);
    o->tau_shank = wm_cmg_reaction(&p->cmg, y[2], y[3], w, o->tau_gm, NULL); /* D-6 */
    o->phi_acc = (-p->mgd * wm_sin(y[0]) + o->tau_shank.y) / p->inertia;
    dy[0] = y[1];
    dy[1] = o->phi_acc;
    dy[2] = y[3];
    /* the gimbal: I_gg gamma'' = tau_GM - I_ss Omega (w_y cos gamma - w_x sin gamma) */
    dy[3] = (o->tau_gm - ff) / wm_cmg_inertia_tt(&p->cmg);
}

static wm_status shank_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    shank_out o;
    (void)t;
    shank_eval((const shank *)ctx, y, dy, &o);
    return WM_OK;
}

static const char usage[] =
    "usage: cmg_shank [out.csv]\n  the CMG on the prosthetic shank (Timmers Fig 6); out.csv: t, gamma, gamma', tau_GM, tau_AP, |dH|\n";

int main(int argc, char **argv)
{
    FILE *csv = cli_open_out(cli_output_arg(argc, argv, usage));
    shank p;
    wm_trip_t trip = wm_trip_default();
    wm_trip_filters filt;
    wm_trip_state ts;
    wm_real y[5], dy[5], work[WM_RK4_WORK_LEN(5)], I[9];
    wm_body_t parts[3], all;
    wm_vec3 h_trip = wm_vec3_make(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    wm_rk4 s;
    const wm_real h = WM_R(1e-5);
    const long steps = 200000, per_sample = 100; /* 2 s; the detector runs at 1 kHz */
    double t_detect = -1.0, swing_ap_max = 0.0, fall_ap_max = 0.0, dh_max = 0.0, gm_max = 0.0;
    double gamma_min = 1e9, gamma_max = -1e9, rate_max = 0.0;
    long k;

    p.cmg = wm_cmg_default();
    p.gains = wm_cmg_gains_default();
    wm_cmg_inertia_matrix(&p.cmg, p.cmg.gamma0, I);
    /* Table A-1 and D-18: the prosthetic shank, the foot, the CMG */
    parts[0] = (wm_body_t){.mass = WM_R(0.2), .inertia = WM_R(0.002), .d = WM_R(0.2)};
    parts[1] = (wm_body_t){.mass = WM_R(0.55), .inertia = WM_R(0.0016667), .d = WM_R(0.46)};
    parts[2] = (wm_body_t){.mass = p.cmg.mass, .inertia = I[4], .d = WM_R(0.2) + p.cmg.d_below_com};
    all = wm_pendulum_combine(parts, 3);
    p.inertia = all.inertia;
    p.mgd = all.mass * WM_R(9.81) * all.d;
    p.mode = WM_CMG_WALK_SWING;
    p.fall.alpha_ref = WM_R(20.0) * WM_DEG;
    p.fall.leg_length = WM_R(0.95);
    p.fall.contra_stance = 1;
    p.fall.stance = 0;
    p.trip_t0 = WM_R(1.0);
    p.trip_amp = WM_R(4000.0);
    p.trip_len = WM_R(0.005);
    if (wm_cmg_check(&p.cmg) != WM_OK || wm_trip_init(&trip, &filt, &ts) != WM_OK) return 1;

    y[0] = WM_R(25.0) * WM_DEG;
    y[1] = WM_R(0.0);
    y[2] = p.cmg.gamma0;
    y[3] = WM_R(0.0);
    y[4] = WM_R(0.0);
    s = wm_rk4_make(5, shank_rhs, &p, work);
    if (csv) fprintf(csv, "t_s,phi_deg,gamma_deg,gamma_dot_rad_s,tau_gm_Nm,tau_ap_Nm,tau_ml_Nm,dH_Nms,mode\n");
    for (k = 0; k <= steps; ++k) {
        const wm_real t = h * (wm_real)k;
        shank_out o;
        shank_eval(&p, y, dy, &o);
        if (k % per_sample == 0) {
            /* accelerometer at the CMG: the swing's tangential acceleration plus the trip */
            wm_real a_ap = (WM_R(0.2) + p.cmg.d_below_com) * o.phi_acc, tt = t - p.trip_t0;
            wm_vec3 hn = wm_cmg_momentum(&p.cmg, y[2]);
            double dh;
            if (tt >= WM_R(0.0) && tt < p.trip_len) a_ap += p.trip_amp * wm_sin(WM_PI * tt / p.trip_len);
            if (wm_trip_step(&trip, &filt, &ts, a_ap, WM_R(0.0))) {
                t_detect = (double)t;
                p.mode = WM_CMG_FALL;
                h_trip = hn;
            }
            if (p.mode == WM_CMG_FALL && (double)t >= t_detect + 0.5) p.mode = WM_CMG_WALK_SWING;
            dh = t_detect < 0.0 ? 0.0
                                : sqrt((double)((hn.x - h_trip.x) * (hn.x - h_trip.x) +
                                                (hn.y - h_trip.y) * (hn.y - h_trip.y)));
            if (t_detect < 0.0 && fabs((double)o.tau_shank.y) > swing_ap_max)
                swing_ap_max = fabs((double)o.tau_shank.y);
            if (p.mode == WM_CMG_FALL) {
                if (fabs((double)o.tau_shank.y) > fall_ap_max) fall_ap_max = fabs((double)o.tau_shank.y);
                if (dh > dh_max) dh_max = dh;
            }
            if (fabs((double)o.tau_gm) > gm_max) gm_max = fabs((double)o.tau_gm);
            if ((double)y[2] < gamma_min) gamma_min = (double)y[2];
            if ((double)y[2] > gamma_max) gamma_max = (double)y[2];
            if (fabs((double)y[3]) > rate_max) rate_max = fabs((double)y[3]);
            if (csv)
                fprintf(csv, "%.3f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,%.6f,%d\n", (double)t,
                        (double)(y[0] / WM_DEG), (double)(y[2] / WM_DEG), (double)y[3],
                        (double)o.tau_gm, (double)o.tau_shank.y, (double)o.tau_shank.x, dh,
                        (int)p.mode);
        }
        if (k < steps && wm_rk4_step(&s, t, h, y, y) != WM_OK) {
            printf("integration failed at t = %g s\n", (double)t);
            return 1;
        }
        if (k < steps) simulated_s += (double)h;
    }
    cli_close_out(csv, argv[1]);
    printf("natural_frequency_rad_s = %.3f rad/s\n", sqrt((double)(p.mgd / p.inertia)));
    printf("swing_parasitic_tau_ap_max_Nm = %.5f N m\n", swing_ap_max);
    printf("trip_detected_at_s = %.3f s\n", t_detect);
    printf("trip_detection_delay_ms = %.1f ms\n", 1e3 * (t_detect - (double)p.trip_t0));
    printf("peak_tau_ap_Nm = %.3f N m\n", fall_ap_max);
    printf("peak_tau_gm_Nm = %.3f N m\n", gm_max);
    printf("peak_gimbal_rate_rad_s = %.3f rad/s\n", rate_max);
    printf("gamma_range_deg = %.2f deg\n", (gamma_max - gamma_min) / (double)WM_DEG);
    printf("max_exchanged_momentum_Nms = %.4f N m s\n", dh_max);
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
