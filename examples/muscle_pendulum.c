/* muscle_pendulum.c - a shank-foot swinging about the knee, driven by two muscles.

   The healthy shank and foot of Timmers Table A-1 (3.5 kg and 1.25 kg, centres of mass 0.2 m
   and 0.46 m below the knee, own inertias 0.05 and 0.005 kg m^2; D-15, D-16 with the 0.46 m of
   reading 7) hang from a fixed, vertical thigh. The knee is driven by the vasti (VAS,
   extensor) and the short head of biceps femoris (BFSH, flexor) with their Table C-2 moment
   arms and Table C-3 parameters, each a Geyer muscle with activation dynamics. A stimulation
   pattern of our own (BFSH 1.0 for 0.25 s, a pause, VAS 0.3 for 0.25 s, repeating each second)
   swings the leg; a stiff, damped soft stop keeps the knee from hyperextending. Both muscles
   start in static equilibrium. The core RK4 integrates angle, angular velocity, both CE
   lengths, both activations and the metabolic energy (Umberger, muscle.h).

   Usage: muscle_pendulum [out.csv]   Ends with summary lines `name = value unit`. */
#include <stdio.h>

#include "muscle.h"
#include "cli.h"

static double simulated_s; /* the simulated time of every run, s (the summary's last line) */

typedef struct pendulum {
    wm_muscle_shape_t shape;
    const wm_muscle_t *m[2];
    const wm_muscle_geometry_t *g[2];
    wm_real mass, inertia, d_com, gravity; /* shank-foot about the knee */
    wm_spring_t stop;                      /* knee stop at 0 rad (compression-only) */
    wm_real stop_damping;
} pendulum;

enum { VAS = 0, BFSH = 1 };

static wm_real stimulation(int which, wm_real t)
{
    wm_real phase = t - wm_floor(t); /* 1 s cycle */
    if (which == BFSH) return phase < WM_R(0.25) ? WM_R(1.0) : WM_R(0.01);
    return (phase >= WM_R(0.35) && phase < WM_R(0.6)) ? WM_R(0.3) : WM_R(0.01);
}

/* MTU length and knee moment arm of one muscle at knee flexion phi. */
static wm_real knee_mtu(const pendulum *p, int i, wm_real phi, wm_real *arm)
{
    wm_real angles[3], arms[3];
    angles[WM_JOINT_HIP] = p->g[i]->joint[WM_JOINT_HIP].phi_ref;
    angles[WM_JOINT_KNEE] = phi;
    angles[WM_JOINT_ANKLE] = p->g[i]->joint[WM_JOINT_ANKLE].phi_ref;
    {
        wm_real l = wm_muscle_mtu_length(p->m[i], p->g[i], angles, arms);
        *arm = arms[WM_JOINT_KNEE];
        return l;
    }
}

typedef struct pendulum_out {
    wm_real tau_muscle, tau_stop;
    wm_muscle_rate r[2];
    wm_metabolic e[2];
} pendulum_out;

/* y = (phi, phi', l_CE VAS, l_CE BFSH, a VAS, a BFSH, metabolic energy) */
static wm_status pendulum_eval(const pendulum *p, wm_real t, const wm_real *y, wm_real *dy,
                               pendulum_out *o)
{
    int i;
    wm_real tau_g, tau_damp;
    o->tau_muscle = WM_R(0.0);
    for (i = 0; i < 2; ++i) {
        wm_real arm, l_mtu = knee_mtu(p, i, y[0], &arm);
        wm_status st = wm_muscle_derivative(p->m[i], &p->shape, l_mtu, y[2 + i], y[4 + i], &o->r[i]);
        if (st != WM_OK) return st;
        o->tau_muscle += arm * o->r[i].f_mtu; /* muscle.h: tau = arm F_MTU */
        o->e[i] = wm_muscle_metabolic_rate(p->m[i], stimulation(i, t), y[4 + i], &o->r[i]);
        dy[2 + i] = o->r[i].l_ce_dot;
        dy[4 + i] = wm_muscle_activation_rate(&p->shape, y[4 + i], stimulation(i, t));
    }
    /* stop: the compression-only spring resists phi < 0, damping only while penetrating */
    tau_damp = y[0] < WM_R(0.0) ? p->stop_damping * y[1] : WM_R(0.0);
    o->tau_stop = -(wm_spring_linear(&p->stop, y[0]).f + tau_damp);
    tau_g = -p->mass * p->gravity * p->d_com * wm_sin(y[0]); /* the thigh is vertical */
    dy[0] = y[1];
    dy[1] = (o->tau_muscle + o->tau_stop + tau_g) / p->inertia;
    dy[6] = o->e[0].total + o->e[1].total;
    return WM_OK;
}

static wm_status pendulum_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    pendulum_out o;
    return pendulum_eval((const pendulum *)ctx, t, y, dy, &o);
}

static const char usage[] =
    "usage: muscle_pendulum [out.csv]\n  a knee pendulum driven by VAS and BFSH; out.csv: the swing over time\n";

int main(int argc, char **argv)
{
    FILE *csv = cli_open_out(cli_output_arg(argc, argv, usage));
    pendulum p;
    wm_real y[7], dy[7], work[WM_RK4_WORK_LEN(7)];
    wm_rk4 solver;
    const wm_real h = WM_R(5e-5), t_end = WM_R(3.0);
    const long steps = 60000;
    double phi_min = 1e9, phi_max = -1e9, tau_min = 0.0, tau_max = 0.0, work_pos = 0.0;
    long k;
    int i;

    p.shape = wm_muscle_shape_default();
    p.m[VAS] = wm_muscle_params(WM_MUSCLE_VAS);
    p.m[BFSH] = wm_muscle_params(WM_MUSCLE_BFSH);
    p.g[VAS] = wm_muscle_geometry(WM_MUSCLE_VAS);
    p.g[BFSH] = wm_muscle_geometry(WM_MUSCLE_BFSH);
    p.mass = WM_R(4.75);
    /* Timmers D-15: 0.05 + 3.5 0.2^2 + 0.005 + 1.25 0.46^2 (errata 7) = 0.4595 kg m^2 */
    p.inertia = WM_R(0.05) + WM_R(3.5) * WM_R(0.04) + WM_R(0.005) + WM_R(1.25) * WM_R(0.2116);
    p.d_com = (WM_R(3.5) * WM_R(0.2) + WM_R(1.25) * WM_R(0.46)) / WM_R(4.75); /* D-16 */
    p.gravity = WM_R(9.81);
    p.stop.k = WM_R(1000.0); /* N m/rad, our assumption (cf. prosthesis.h soft limits) */
    p.stop.x0 = WM_R(0.0);
    p.stop.preload = WM_R(0.0);
    p.stop.mode = WM_SPRING_COMPRESSION_ONLY;
    p.stop_damping = WM_R(5.0);

    y[0] = WM_R(10.0) * WM_DEG;
    y[1] = WM_R(0.0);
    for (i = 0; i < 2; ++i) {
        wm_real arm, l_mtu = knee_mtu(&p, i, y[0], &arm);
        y[4 + i] = p.shape.s_min;
        if (wm_muscle_equilibrium(p.m[i], &p.shape, l_mtu, y[4 + i], &y[2 + i]) != WM_OK) {
            printf("no equilibrium for %s\n", i == VAS ? "VAS" : "BFSH");
            return 1;
        }
    }
    y[6] = WM_R(0.0);
    solver = wm_rk4_make(7, pendulum_rhs, &p, work);
    if (csv) fprintf(csv, "t_s,knee_deg,knee_vel_deg_s,tau_muscle_Nm,F_vas_N,F_bfsh_N,a_vas,a_bfsh,E_met_J\n");
    printf("%6s %9s %10s %9s %9s\n", "t (s)", "knee(deg)", "tau (N m)", "F_VAS", "F_BFSH");
    for (k = 0; k < steps; ++k) {
        wm_real t = h * (wm_real)k;
        pendulum_out o;
        if (wm_rk4_step(&solver, t, h, y, y) != WM_OK) {
            printf("integration failed at t = %g s\n", (double)t);
            return 1;
        }
        simulated_s += (double)h;
        (void)pendulum_eval(&p, t + h, y, dy, &o);
        if ((double)y[0] < phi_min) phi_min = (double)y[0];
        if ((double)y[0] > phi_max) phi_max = (double)y[0];
        if ((double)o.tau_muscle < tau_min) tau_min = (double)o.tau_muscle;
        if ((double)o.tau_muscle > tau_max) tau_max = (double)o.tau_muscle;
        for (i = 0; i < 2; ++i) /* positive CE work: -F_CE v_CE > 0 while shortening */
            if (o.r[i].l_ce_dot < WM_R(0.0))
                work_pos -= (double)h * (double)o.r[i].f_ce * (double)o.r[i].l_ce_dot;
        if (csv && k % 20 == 19)
            fprintf(csv, "%.4f,%.3f,%.2f,%.3f,%.2f,%.2f,%.4f,%.4f,%.4f\n", (double)(t + h),
                    (double)(y[0] / WM_DEG), (double)(y[1] / WM_DEG), (double)o.tau_muscle,
                    (double)o.r[0].f_mtu, (double)o.r[1].f_mtu, (double)y[4], (double)y[5],
                    (double)y[6]);
        if (k % 2000 == 1999)
            printf("%6.2f %9.2f %10.2f %9.1f %9.1f\n", (double)(t + h), (double)(y[0] / WM_DEG),
                   (double)o.tau_muscle, (double)o.r[0].f_mtu, (double)o.r[1].f_mtu);
    }
    cli_close_out(csv, argv[1]);
    printf("knee_min_deg = %.2f deg\n", phi_min / (double)WM_DEG);
    printf("knee_max_deg = %.2f deg\n", phi_max / (double)WM_DEG);
    printf("peak_flexion_torque_Nm = %.2f N m\n", tau_max);
    printf("peak_extension_torque_Nm = %.2f N m\n", -tau_min);
    printf("metabolic_energy_J = %.2f J\n", (double)y[6]);
    printf("positive_ce_work_J = %.3f J\n", work_pos);
    printf("duration_s = %.1f s\n", (double)t_end);
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
