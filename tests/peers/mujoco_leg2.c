/* mujoco_leg2.c - make bench's MuJoCo peer: the 2-segment swing leg of tests/bench.c
   (`swing_leg2_*`) in MuJoCo 2.2 (Debian's libmujoco-dev), stepped by mj_step with MuJoCo's own
   RK4 at the same dt, 5e-4 s, for one simulated second per run.

   The hip's x and z and the thigh angle are joints whose motion is prescribed: a control
   callback, called by mj_step at every RK4 stage after the mass matrix and the bias are known,
   applies the generalised forces that give those joints the prescribed accelerations
   (partitioned equations of motion, the same split the library's forward dynamics makes); the
   knee is free. MuJoCo's hinges are relative: the shank's absolute angle is thigh + knee. The
   axis 0 -1 0 makes a positive angle counter-clockwise in the x-z plane, as the library's (the
   hip's surge makes the motion lopsided fore and aft, so the other sense would not agree).

   usage: mujoco_leg2 swing_leg2_mujoco_1s RUNS [print]   (print: the final shank angle, rate) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mujoco/mujoco.h>

static const char *xml =
    "<mujoco model='leg2'>"
    " <compiler angle='radian'/>"
    " <option timestep='0.0005' integrator='RK4' gravity='0 0 -9.81'>"
    "  <flag contact='disable'/>"
    " </option>"
    " <worldbody>"
    "  <body name='thigh'>"
    "   <joint name='hip_x' type='slide' axis='1 0 0'/>"
    "   <joint name='hip_z' type='slide' axis='0 0 1'/>"
    "   <joint name='thigh' type='hinge' axis='0 -1 0'/>"
    "   <inertial pos='0 0 -0.2' mass='2' diaginertia='0.05 0.05 0.05'/>"
    "   <body name='shank' pos='0 0 -0.4'>"
    "    <joint name='knee' type='hinge' axis='0 -1 0'/>"
    "    <inertial pos='0 0 -0.2' mass='2' diaginertia='0.05 0.05 0.05'/>"
    "   </body>"
    "  </body>"
    " </worldbody>"
    "</mujoco>";

#define W (2.0 * 3.14159265358979323846) /* 1 Hz: a stride, as in tests/bench.c */

/* the prescribed accelerations of hip_x, hip_z and the thigh (tests/bench.c, hip_thigh_) */
static void prescribed_acc(double t, double *a)
{
    a[0] = -0.04 * W * W * sin(2.0 * W * t);
    a[1] = -0.08 * W * W * sin(2.0 * W * t);
    a[2] = -0.4 * W * W * sin(W * t);
}

static void control(const mjModel *m, mjData *d)
{
    double M[16], a[4], c[4];
    int i, j;
    mj_fullM(m, M, d->qM);
    for (i = 0; i < 4; ++i) c[i] = d->qfrc_bias[i];
    prescribed_acc(d->time, a);
    /* the free knee: M33 a3 = -c3 - sum_p M3p a_p (no force on it) */
    a[3] = -c[3];
    for (j = 0; j < 3; ++j) a[3] -= M[12 + j] * a[j];
    a[3] /= M[15];
    /* the prescribed joints: tau_p = sum_j M_pj a_j + c_p */
    for (i = 0; i < 3; ++i) {
        d->qfrc_applied[i] = c[i];
        for (j = 0; j < 4; ++j) d->qfrc_applied[i] += M[4 * i + j] * a[j];
    }
    d->qfrc_applied[3] = 0.0;
}

int main(int argc, char **argv)
{
    char err[1000] = "";
    const char *path = "build/bench/mujoco_leg2.xml";
    long runs = argc > 2 ? atol(argv[2]) : 1, r;
    int k;
    FILE *f;
    mjModel *m;
    mjData *d;
    if (argc > 1 && strcmp(argv[1], "swing_leg2_mujoco_1s") != 0) {
        fprintf(stderr, "unknown bench %s\n", argv[1]);
        return 2;
    }
    f = fopen(path, "w");
    if (!f || fputs(xml, f) < 0 || fclose(f) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    m = mj_loadXML(path, NULL, err, sizeof err);
    if (!m) {
        fprintf(stderr, "mj_loadXML: %s\n", err);
        return 1;
    }
    d = mj_makeData(m);
    mjcb_control = control;
    for (r = 0; r < runs; ++r) {
        mj_resetData(m, d);
        /* the library's start: shank at 0.1 rad absolute and at rest; hip and thigh as prescribed */
        d->qpos[0] = 0.0;
        d->qpos[1] = 0.9;
        d->qpos[2] = 0.0;
        d->qpos[3] = 0.1;
        d->qvel[0] = 1.2 + 0.02 * W;
        d->qvel[1] = 0.04 * W;
        d->qvel[2] = 0.4 * W;
        d->qvel[3] = -0.4 * W;
        for (k = 0; k < 2000; ++k) mj_step(m, d);
    }
    if (argc > 3 && !strcmp(argv[3], "print"))
        printf("%.17g %.17g %.9g\n", d->qpos[2] + d->qpos[3], d->qvel[2] + d->qvel[3], d->time);
    mj_deleteData(d);
    mj_deleteModel(m);
    return 0;
}
