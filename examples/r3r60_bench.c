/* r3r60_bench.c - the two bench tests of Timmers App. B-2 on the 3R60 reduced knee.

   (a) Release test: the shank connection is locked (vertical, below the knee) and the upper
       part is released from 60 deg of flexion; gravity pulls it over as an inverted pendulum,
       the swing element (Table B-1 link 8) pushes it back and damps it.
   (b) Stance-flexion test: with the shank locked, F = 700 sin(pi t / 1.5 s) N (eq B-2) pushes
       down on the thigh connection for 1.5 s; its line passes behind the stance pivot and
       flexes the stance linkage against the stance element (link 5). Followed to 3 s.
   Both use prosthesis.h's wm_r3r60_knee and the core RK4 (1 us and 10 us steps: the
   regularised Coulomb terms are stiff); (b) runs again with the core's linearly implicit ROS2
   at 1 ms, compared with the RK4 run at every millisecond. The release test runs twice: with the elements as
   printed, where the swing element's negative extension damping (b = -8808.5 N s/m) feeds
   energy in once the piston passes a/|b| = 17 mm/s and the motion runs away (reading 3:
   the fit covers 5-200 mm/min only), and with the opt-in passivity clamp. An extension stop
   at 0 deg (prosthesis.h soft limit, 500 N m/rad, our assumption) ends the knee's travel.

   Our assumptions (Timmers prints link data, not the topology): the moving upper part is
   Table B-2's link 2 (253.3 g, 25.96e-5 kg m^2) at link 1's 88.5 mm from the axis; the load
   line of (b) passes 10 mm behind the stance pivot; the element geometry is wm_r3r60_default's.

   Usage: r3r60_bench [out.csv]   Ends with summary lines `name = value unit`. */
#include <stdio.h>

#include "prosthesis.h"
#include "cli.h"

static double simulated_s; /* the simulated time of every run, s (the summary's last line) */

typedef struct bench {
    wm_r3r60_t knee;
    wm_limit_t stop;              /* the knee's extension stop */
    wm_real mass, r_com, inertia; /* upper part about the pivot: m, COM distance, I about COM */
    wm_real lever;                /* load line behind the stance pivot, m */
    int stance_test;              /* 0: release (kappa), 1: stance flexion (sigma) */
} bench;

static wm_real load(wm_real t) /* Timmers eq B-2 */
{
    return t < WM_R(1.5) ? WM_R(700.0) * wm_sin(WM_PI * t / WM_R(1.5)) : WM_R(0.0);
}

/* y = (angle, rate) of kappa (release) or sigma (stance flexion) */
static wm_status bench_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const bench *b = (const bench *)ctx;
    const wm_real I = b->inertia + b->mass * b->r_com * b->r_com;
    wm_r3r60_out o = b->stance_test ? wm_r3r60_knee(&b->knee, WM_R(0.0), WM_R(0.0), y[0], y[1])
                                    : wm_r3r60_knee(&b->knee, y[0], y[1], WM_R(0.0), WM_R(0.0));
    wm_real tau = b->stance_test ? o.tau_stance + load(t) * b->lever
                                 : o.tau_knee + wm_limit_torque(&b->stop, y[0], y[1]).f;
    tau += b->mass * WM_R(9.81) * b->r_com * wm_sin(y[0]); /* the upper part tips over */
    dy[0] = y[1];
    dy[1] = tau / I;
    return WM_OK;
}

typedef struct release_result {
    double final_deg, settled_s, diverged_s, swing_min_len;
} release_result;

/* The release test from 60 deg for 1.5 s; diverged_s < 0 unless the angle left -10..180 deg. */
static release_result release(bench *b, int passive_clamp, FILE *csv)
{
    release_result r;
    wm_real y[2], work[WM_RK4_WORK_LEN(2)];
    wm_rk4 s;
    long k;
    s = wm_rk4_make(2, bench_rhs, b, work);
    b->knee = wm_r3r60_default(passive_clamp);
    b->stance_test = 0;
    y[0] = WM_R(60.0) * WM_DEG;
    y[1] = WM_R(0.0);
    r.settled_s = r.diverged_s = -1.0;
    r.swing_min_len = 1.0;
    for (k = 0; k < 1500000; ++k) {
        const wm_real h = WM_R(1e-6), t = h * (wm_real)k;
        if (wm_rk4_step(&s, t, h, y, y) != WM_OK || y[0] < WM_R(-10.0) * WM_DEG ||
            y[0] > WM_R(180.0) * WM_DEG) {
            r.diverged_s = (double)t;
            break;
        }
        simulated_s += (double)h;
        if (k % 1000 == 999) {
            wm_r3r60_out o = wm_r3r60_knee(&b->knee, y[0], y[1], WM_R(0.0), WM_R(0.0));
            if (csv)
                fprintf(csv, "release_%s,%.4f,%.4f,%.4f,%.4f,%.3f\n", passive_clamp ? "clamped" : "printed",
                        (double)(t + h), (double)(y[0] / WM_DEG), 1e3 * (double)o.x_swing,
                        1e3 * (double)o.x_stance, (double)o.f_swing);
            if ((double)o.x_swing < r.swing_min_len) r.swing_min_len = (double)o.x_swing;
            if (wm_fabs(y[1]) >= WM_R(1e-3)) r.settled_s = -1.0;
            else if (r.settled_s < 0.0 && k > 10000) r.settled_s = (double)(t + h);
        }
    }
    r.final_deg = (double)(y[0] / WM_DEG);
    return r;
}

static const char usage[] =
    "usage: r3r60_bench [out.csv]\n  the 3R60's release on the bench; out.csv: the knee over time\n";

int main(int argc, char **argv)
{
    FILE *csv = cli_open_out(cli_output_arg(argc, argv, usage));
    bench b;
    static double rk4_ms[3001]; /* the RK4 stance angle at every millisecond, deg */
    wm_real y[2], work[WM_ROS2_WORK_LEN(2)];
    wm_rk4 s;
    long k;
    release_result printed, clamped;
    double stance_peak = 0.0, stance_min_len = 1.0, stance_final = 0.0, ros2_max_diff, ros2_peak;
    b.knee = wm_r3r60_default(0);
    b.stop = wm_limit_preset_get(WM_LIMIT_TEST_PLATFORM_KNEE);
    b.stop.has_hi = 0;
    b.stop.k = WM_R(500.0);
    b.stop.c = WM_R(1.0);
    b.mass = WM_R(0.2533);
    b.r_com = WM_R(0.0885);
    b.inertia = WM_R(25.96e-5);
    b.lever = WM_R(0.01);
    if (wm_r3r60_check(&b.knee) != WM_OK) return 1;
    s = wm_rk4_make(2, bench_rhs, &b, work);
    if (csv) fprintf(csv, "test,t_s,angle_deg,x_swing_mm,x_stance_mm,f_element_N\n");

    /* (a) release, as printed and with the passivity clamp */
    printed = release(&b, 0, csv);
    clamped = release(&b, 1, csv);
    b.knee = wm_r3r60_default(0);

    /* (b) stance flexion */
    b.stance_test = 1;
    y[0] = WM_R(0.0);
    y[1] = WM_R(0.0);
    for (k = 0; k < 300000; ++k) {
        const wm_real h = WM_R(1e-5), t = h * (wm_real)k;
        if (wm_rk4_step(&s, t, h, y, y) != WM_OK) return 1;
        simulated_s += (double)h;
        if (k % 100 == 99) {
            wm_r3r60_out o = wm_r3r60_knee(&b.knee, WM_R(0.0), WM_R(0.0), y[0], y[1]);
            if (csv)
                fprintf(csv, "stance,%.4f,%.4f,%.4f,%.4f,%.3f\n", (double)(t + h),
                        (double)(y[0] / WM_DEG), 1e3 * (double)o.x_swing, 1e3 * (double)o.x_stance,
                        (double)o.f_stance);
            rk4_ms[(k + 1) / 100] = (double)(y[0] / WM_DEG);
            if ((double)(y[0] / WM_DEG) > stance_peak) stance_peak = (double)(y[0] / WM_DEG);
            if ((double)o.x_stance < stance_min_len) stance_min_len = (double)o.x_stance;
        }
    }
    stance_final = (double)(y[0] / WM_DEG);
    cli_close_out(csv, argv[1]);
    {
        /* (b) again with the linearly implicit ROS2 at 1 ms (100 times the RK4 step; Jacobian by
           differences), against the RK4 run at every millisecond */
        const wm_rk4 ros = wm_ros2_make(2, bench_rhs, NULL, &b, work);
        y[0] = y[1] = WM_R(0.0);
        ros2_max_diff = ros2_peak = 0.0;
        for (k = 0; k < 3000; ++k) {
            const wm_real h = WM_R(1e-3), t = h * (wm_real)k;
            if (wm_rk4_step(&ros, t, h, y, y) != WM_OK) return 1;
            simulated_s += (double)h;
            if (fabs((double)(y[0] / WM_DEG) - rk4_ms[k + 1]) > ros2_max_diff)
                ros2_max_diff = fabs((double)(y[0] / WM_DEG) - rk4_ms[k + 1]);
            if ((double)(y[0] / WM_DEG) > ros2_peak) ros2_peak = (double)(y[0] / WM_DEG);
        }
    }
    printf("release_initial_deg = 60.00 deg\n");
    printf("release_printed_diverged = %d\n", printed.diverged_s >= 0.0);
    printf("release_printed_diverged_at_s = %.4f s\n", printed.diverged_s);
    printf("release_clamped_final_deg = %.3f deg\n", clamped.final_deg);
    printf("release_clamped_settled_s = %.4f s\n", clamped.settled_s);
    printf("release_clamped_swing_element_min_mm = %.3f mm\n", 1e3 * clamped.swing_min_len);
    printf("stance_peak_flexion_deg = %.2f deg\n", stance_peak);
    printf("stance_element_min_mm = %.3f mm\n", 1e3 * stance_min_len);
    printf("stance_flexion_at_3s_deg = %.3f deg\n", stance_final);
    printf("stance_ros2_step_s = 0.001 s\n");
    printf("stance_ros2_peak_flexion_deg = %.2f deg\n", ros2_peak);
    printf("stance_ros2_max_diff_vs_rk4_deg = %.4f deg (goal 0.2)\n", ros2_max_diff);
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
