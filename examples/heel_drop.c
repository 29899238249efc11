/* heel_drop.c - the core at work: a prosthetic foot falls onto the ground heel first.

   A rigid foot (1 kg, 0.01 kg m^2 about its centre of mass) has a heel and a toe circle of
   2 cm radius, 6 cm below its centre of mass, 6 cm behind and 12 cm ahead of it. It starts
   at rest vertically, pitched 5 deg toe-up, with its heel 2 cm above the ground and moving
   forward at 0.5 m/s. The ground is Hunt-Crossley (walkmech.h) with regularised Coulomb
   friction; the foot is integrated by the core RK4 at 0.1 ms, and event location stops the
   integrator exactly where a circle touches down or lifts off, so that no step straddles a
   contact's kink. The foot rocks onto its toe and settles; at rest the heel carries
   m g 0.12/0.18 and sinks to (F/k)^(1/n), which the summary compares.

   Usage: heel_drop [out.csv]   (CSV of t, x, z, theta, penetrations, normal and friction forces)
   Ends with summary lines `name = value unit`. All parameters are ours (illustrative). */
#include <math.h>
#include <stdio.h>

#include "walkmech.h"
#include "cli.h"

static double simulated_s; /* the simulated time of every run, s (the summary's last line) */

typedef struct foot_model {
    wm_real mass, inertia, g;   /* kg, kg m^2, m/s^2 */
    wm_circle_t heel, toe;      /* contact circles in the foot frame (origin at the CoM) */
    wm_hunt_crossley_t ground;  /* normal law */
    wm_real mu, v_eps;          /* friction coefficient, regularisation width (m/s) */
} foot_model;

/* State y = (x, z, theta, vx, vz, omega) of the centre of mass. */
static wm_circle_contact circle_contact(const wm_circle_t *c, const wm_real *y)
{
    return wm_contact_circle(c, wm_vec2_make(y[0], y[1]), y[2], wm_vec2_make(y[3], y[4]), y[5],
                             WM_R(0.0));
}

/* Normal and friction force of one circle; adds its force and moment about the CoM. */
static wm_real circle_load(const foot_model *m, const wm_circle_t *circle, const wm_real *y,
                           wm_vec2 *force, wm_real *moment, wm_real *penetration)
{
    wm_circle_contact c = circle_contact(circle, y);
    wm_real fn = wm_contact_hunt_crossley(&m->ground, c.d, c.d_dot).f;
    wm_vec2 f = wm_vec2_make(wm_contact_friction(m->mu, m->v_eps, fn, c.v_point.x).f, fn);
    *force = wm_vec2_add(*force, f);
    *moment += wm_vec2_cross(wm_vec2_sub(c.point, wm_vec2_make(y[0], y[1])), f); /* r x F */
    *penetration = c.d;
    return fn;
}

static wm_status foot_rhs(wm_real t, const wm_real *y, wm_real *dy, void *ctx)
{
    const foot_model *m = (const foot_model *)ctx;
    wm_vec2 f = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    wm_real moment = WM_R(0.0), d;
    (void)t;
    (void)circle_load(m, &m->heel, y, &f, &moment, &d);
    (void)circle_load(m, &m->toe, y, &f, &moment, &d);
    dy[0] = y[3];
    dy[1] = y[4];
    dy[2] = y[5];
    dy[3] = f.x / m->mass; /* Newton */
    dy[4] = f.z / m->mass - m->g;
    dy[5] = moment / m->inertia; /* Euler */
    return WM_OK;
}

/* The set of touching circles changes where one penetration changes sign, and so does their
   product (unless both change within one step). */
static wm_real contact_guard(wm_real t, const wm_real *y, void *ctx)
{
    const foot_model *m = (const foot_model *)ctx;
    (void)t;
    return circle_contact(&m->heel, y).d * circle_contact(&m->toe, y).d;
}

static double energy(const foot_model *m, const wm_real *y)
{
    return 0.5 * (double)m->mass * ((double)y[3] * (double)y[3] + (double)y[4] * (double)y[4]) +
           0.5 * (double)m->inertia * (double)y[5] * (double)y[5] +
           (double)m->mass * (double)m->g * (double)y[1];
}

static const char usage[] =
    "usage: heel_drop [out.csv]\n  a foot dropped on the ground; out.csv: t, x, z, theta, penetrations, normal and friction forces\n";

int main(int argc, char **argv)
{
    foot_model m;
    wm_real y[6], work[WM_RK4_WORK_LEN(6)], t = WM_R(0.0), t_end;
    wm_rk4 solver;
    const wm_real h = WM_R(1e-4), t_stop = WM_R(1.5);
    const wm_real drop = WM_R(0.02);
    double t_down = -1.0, t_up = -1.0, vz_down = 0.0, peak_fn = 0.0, max_d = 0.0;
    double e0, e1, next_print = 0.0, d_heel = 0.0, f_heel_static, d_heel_static;
    int events = 0;
    FILE *csv = cli_open_out(cli_output_arg(argc, argv, usage));
    wm_status st = WM_OK;

    m.mass = WM_R(1.0);
    m.inertia = WM_R(0.01);
    m.g = WM_R(9.81);
    /* heel circle centre at (-0.06, -0.04) */
    m.heel = (wm_circle_t){.attach = {.x = WM_R(-0.06), .z = WM_R(-0.06)}, .r = WM_R(0.02)};
    m.toe = (wm_circle_t){.attach = {.x = WM_R(0.12), .z = WM_R(-0.06)}, .r = WM_R(0.02)};
    m.ground = (wm_hunt_crossley_t){
        .k = WM_R(1e6), /* N/m^1.5: about 4 mm of sole compression at 1 m/s */
        .n = WM_R(1.5), /* Hertz */
        /* N s/m^2.5: Lankarani & Nikravesh 3 k (1 - e^2) / (4 v) for e = 0.3 at 0.6 m/s */
        .lambda = WM_R(1.1e6)};
    m.mu = WM_R(0.8);
    m.v_eps = WM_R(0.05); /* wide enough that friction is not stiff at h = 0.1 ms */
    if (wm_hunt_crossley_check(&m.ground) != WM_OK) return 1;

    /* pitched toe-up by 5 deg, the heel's lowest point is 2 cm above the ground */
    y[0] = WM_R(0.0);
    y[2] = WM_R(5.0) * WM_DEG;
    y[1] = WM_R(0.0);
    y[1] = drop - circle_contact(&m.heel, y).point.z;
    y[3] = WM_R(0.5);
    y[4] = WM_R(0.0);
    y[5] = WM_R(0.0);
    solver = wm_rk4_make(6, foot_rhs, &m, work);
    e0 = energy(&m, y);
    if (csv)
        fprintf(csv, "t_s,x_m,z_m,theta_rad,heel_penetration_m,toe_penetration_m,heel_normal_N,"
                     "toe_normal_N,friction_N\n");
    printf("%8s %9s %9s %9s %8s %8s %9s %9s\n", "t (s)", "z (m)", "vz (m/s)", "th (deg)",
           "dh (mm)", "dt (mm)", "Fh (N)", "Ft (N)");
    while (t < t_stop) {
        wm_vec2 f = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        wm_real moment = WM_R(0.0), dh, dt, fh, ftoe;
        st = wm_rk4_integrate(&solver, t, t + h, h, y, NULL, contact_guard, WM_R(1e-10), &t_end);
        if (st < 0) break;
        simulated_s += (double)(t_end - t);
        t = t_end;
        fh = circle_load(&m, &m.heel, y, &f, &moment, &dh);
        ftoe = circle_load(&m, &m.toe, y, &f, &moment, &dt);
        d_heel = (double)dh;
        if (st == WM_EVENT) {
            ++events;
            if (t_down < 0.0) {
                t_down = (double)t;
                vz_down = (double)y[4];
            } else if (t_up < 0.0 && dh <= WM_R(0.0)) {
                t_up = (double)t;
            }
        }
        if ((double)f.z > peak_fn) peak_fn = (double)f.z;
        if ((double)dh > max_d) max_d = (double)dh;
        if ((double)dt > max_d) max_d = (double)dt;
        if (csv)
            fprintf(csv, "%.6f,%.6f,%.6f,%.6f,%.6e,%.6e,%.4f,%.4f,%.4f\n", (double)t,
                    (double)y[0], (double)y[1], (double)y[2], (double)dh, (double)dt, (double)fh,
                    (double)ftoe, (double)f.x);
        if ((double)t >= next_print || (st == WM_EVENT && events <= 6)) {
            printf("%8.4f %9.5f %9.4f %9.3f %8.3f %8.3f %9.2f %9.2f%s\n", (double)t,
                   (double)y[1], (double)y[4], (double)(y[2] / WM_DEG), 1e3 * (double)dh,
                   1e3 * (double)dt, (double)fh, (double)ftoe,
                   st == WM_EVENT ? "  <- contact change" : "");
            if ((double)t >= next_print) next_print += 0.05;
        }
    }
    cli_close_out(csv, argv[1]);
    if (st < 0) {
        printf("integration failed: %s\n", wm_status_str(st));
        return 1;
    }
    e1 = energy(&m, y);
    /* at rest the moments about the CoM balance: F_heel 0.06 = F_toe 0.12 */
    f_heel_static = 9.81 * 0.12 / 0.18;
    d_heel_static = pow(f_heel_static / (double)m.ground.k, 1.0 / (double)m.ground.n);
    printf("touchdown_time_s = %.6f s\n", t_down);
    printf("touchdown_time_closed_form_s = %.6f s\n", sqrt(2.0 * (double)drop / 9.81));
    printf("touchdown_speed_m_per_s = %.4f m/s\n", -vz_down);
    printf("first_heel_contact_ms = %.3f ms\n", 1e3 * (t_up - t_down));
    printf("contact_events = %d\n", events);
    printf("peak_normal_force_N = %.1f N\n", peak_fn);
    printf("max_penetration_mm = %.3f mm\n", 1e3 * max_d);
    printf("rest_heel_penetration_mm = %.4f mm\n", 1e3 * d_heel);
    printf("rest_heel_penetration_closed_form_mm = %.4f mm\n", 1e3 * d_heel_static);
    printf("energy_dissipated_J = %.4f J\n", e0 - e1);
    printf("simulated_s = %.4f s\n", simulated_s);
    return 0;
}
