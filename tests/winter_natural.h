#ifndef WM_TESTS_WINTER_NATURAL_H
#define WM_TESTS_WINTER_NATURAL_H
/* Winter (1991) natural-cadence ensemble (n = 19), 0..100 % stride in 2 % steps: hip angle
   (deg) and vertical and forward ground reaction force (N/kg), copied from
   data/winter1991_natural_2pct.csv, which gives the provenance: D. A. Winter, The Biomechanics
   and Motor Control of Human Gait, 2nd ed., as transcribed in Plot_figures/winterdata.xlsx of
   github.com/nathantim/amputee_gait_simulation (commit d707f81). */
static const wm_real winter_hip_deg[51] = {
    WM_R(19.33), WM_R(18.92), WM_R(18.45), WM_R(17.94), WM_R(17.3), WM_R(16.4), WM_R(15.18),
    WM_R(13.67), WM_R(11.97), WM_R(10.21), WM_R(8.48), WM_R(6.74), WM_R(4.94), WM_R(3.13),
    WM_R(1.42), WM_R(-0.13), WM_R(-1.54), WM_R(-2.87), WM_R(-4.12), WM_R(-5.3), WM_R(-6.4),
    WM_R(-7.43), WM_R(-8.39), WM_R(-9.27), WM_R(-10.02), WM_R(-10.61), WM_R(-10.95),
    WM_R(-10.91), WM_R(-10.31), WM_R(-9), WM_R(-6.95), WM_R(-4.25), WM_R(-1.05), WM_R(2.42),
    WM_R(5.93), WM_R(9.22), WM_R(12.11), WM_R(14.55), WM_R(16.53), WM_R(18.13), WM_R(19.45),
    WM_R(20.54), WM_R(21.38), WM_R(21.84), WM_R(21.87), WM_R(21.5), WM_R(20.84), WM_R(20.09),
    WM_R(19.5), WM_R(19.18), WM_R(19.01)};
static const wm_real winter_grf_z[51] = {
    WM_R(0.64), WM_R(2.92), WM_R(5.35), WM_R(7.31), WM_R(8.69), WM_R(9.76), WM_R(10.51),
    WM_R(10.82), WM_R(10.57), WM_R(9.95), WM_R(9.14), WM_R(8.31), WM_R(7.7), WM_R(7.29),
    WM_R(7.1), WM_R(7.07), WM_R(7.19), WM_R(7.45), WM_R(7.84), WM_R(8.37), WM_R(8.97),
    WM_R(9.61), WM_R(10.2), WM_R(10.62), WM_R(10.63), WM_R(10.13), WM_R(8.97), WM_R(6.92),
    WM_R(4.55), WM_R(2.42), WM_R(1.03), WM_R(0.33), WM_R(0.06), WM_R(0), WM_R(0), WM_R(0),
    WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0),
    WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0)};
static const wm_real winter_grf_x[51] = {
    WM_R(0.03), WM_R(-0.16), WM_R(-0.82), WM_R(-1.42), WM_R(-1.75), WM_R(-1.92), WM_R(-1.9),
    WM_R(-1.76), WM_R(-1.52), WM_R(-1.28), WM_R(-1.06), WM_R(-0.86), WM_R(-0.69), WM_R(-0.55),
    WM_R(-0.42), WM_R(-0.31), WM_R(-0.2), WM_R(-0.07), WM_R(0.08), WM_R(0.28), WM_R(0.52),
    WM_R(0.79), WM_R(1.11), WM_R(1.44), WM_R(1.77), WM_R(2.05), WM_R(2.19), WM_R(2.02),
    WM_R(1.5), WM_R(0.81), WM_R(0.29), WM_R(0.07), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0),
    WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0), WM_R(0),
    WM_R(0), WM_R(0), WM_R(0), WM_R(0)};
#endif
