/* mujoco_biped.c - make bench's MuJoCo peer of the seven-segment biped (tests/bench.c,
   `biped_rk4_step`): wm_biped_default() set down from wm_biped_stand's pose and standing on PD
   generators (kp 3000 N m/rad, kd 100 N m s/rad on all seven, every reference 0), in MuJoCo 2.2
   (Debian's libmujoco-dev 2.2.2) with MuJoCo's own soft contact, beside the library in one
   process (the library is header-only: bodies.h with -I.).

   The MuJoCo model is written from the library's wm_biped_t at run time (so no segment's mass,
   length, centre of mass, inertia or contact point is copied here): the HAT floats on a slide
   x, a slide z and a hinge (its pitch, absolute), the thighs hang from it on hinges at the
   hips, the shanks from the thighs, the feet from the shanks. MuJoCo's hinges are relative:
   thigh = HAT + hip, shank = thigh + knee, foot = shank + ankle, and the axis 0 -1 0 makes a
   positive angle counter-clockwise in the x-z plane, as the library's (tests/peers/
   mujoco_leg2.c). Each hinge's relative angle is the library's generator coordinate up to
   sign (hip flexion = thigh - HAT, ankle dorsiflexion = foot - shank, the HAT's absolute
   angle; knee flexion = thigh - shank = -knee hinge), and each generator's torque acts on its
   coordinate as a joint torque does (the knee's flexion torque turns the shank clockwise), so
   the library's PD torques, with references 0, are qfrc = -kp q - kd qd on every hinge in
   MuJoCo's coordinates. They are the hinges' stiffness and damping (MuJoCo's passive forces,
   springref 0): the same forces as a control callback's qfrc_applied (under RK4 the two give
   the same trajectory, bit for bit over 2 s at 0.1 ms), but MuJoCo's Euler integrates joint
   damping implicitly, and with the PD in qfrc_applied, explicit, Euler at 2 ms diverges at
   0.05 s (`accuracy` shows it; kd h / I = 100 * 2e-3 / 0.0055 for a foot about its ankle, far
   above 2).

   The ground is MuJoCo's: a plane, and at each of the library's ten contact points a sphere of
   5 mm radius whose bottom is the point (our choice: small, so a foot tilted 0.1 rad has its
   sphere's bottom within 0.03 mm of the point's height; here the feet tilt less than 0.012
   rad), MuJoCo's default soft contact (solref 0.02 1, solimp 0.9 0.95 0.001 0.5 2,
   pyramidal cone, condim 3, Newton solver) with the library's friction coefficient m.mu
   (0.8); the spheres collide with the plane only (the two feet overlap in the plane). This is
   not the library's law (per-point Hunt-Crossley, k 2e6 N/m^1.5, lambda 2e6 N s/m^2.5, and an
   anchored stick spring of 8e4 N/m, wm_biped_default): the two bodies stand at different
   sinkages and sway differently, and the accuracy lines report the difference as it is, with
   MuJoCo's own integration error (against MuJoCo at RK4 10 us) beside it, and once more with
   MuJoCo's contact softened to the library's standing sinkage (solref 0.036 1).

   Contenders (one simulated second per run from the stand, the model built before the runs):
     biped_mujoco_euler_2ms   MuJoCo's defaults: semi-implicit Euler at 2 ms
     biped_mujoco_rk4_100us   MuJoCo's RK4 at 0.1 ms
     biped_library_rk4_100us  the library as tests/bench.c's b_biped_step: wm_rk4 at 0.1 ms,
                              wm_biped_update every 10 steps
     biped_library_ros2_2ms   the library on the core's ROS2 at 2 ms (wm_ros2_make_mechanical,
                              its Jacobian by differences kept 8 steps and formed again when a
                              contact's stick state changes), wm_biped_update every step
   usage (from the repository's root: the model is written to build/bench/mujoco_biped.xml):
     mujoco_biped NAME RUNS   RUNS simulated seconds of NAME, nothing printed (make bench counts
                              instructions as the difference of two RUNS under callgrind)
     mujoco_biped time ROUNDS CPU time per simulated second (clock(), the model build
                              excluded): ROUNDS rounds, each running every contender once in
                              turn, the least of each contender's ROUNDS
     mujoco_biped accuracy    2 s of each and of the references (the library and MuJoCo at RK4
                              10 us): the RMS of the seven generator coordinates' difference
                              from the library's reference over 2 s (every 2 ms; MuJoCo's also
                              from MuJoCo's), the hip height and HAT pitch at 1 s and 2 s, the
                              standing height (the mean hip height over 1-2 s), MuJoCo with the
                              library's sinkage, the PD explicit at Euler 2 ms; about 17 s
   Build (make bench does): gcc -std=c99 -O2 -I. tests/peers/mujoco_biped.c -lmujoco -lm */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <mujoco/mujoco.h>

#include "bodies.h"

#define N_SAMPLES 1000      /* the accuracy runs' samples: 2 s every 2 ms (the Euler step) */
#define KP 3000.0           /* tests/bench.c b_biped_step's gains, every generator */
#define KD 100.0
#define SPHERE_R 0.005      /* the contact spheres' radius, m (our choice, see above) */

typedef enum { MJ_EULER_2MS = 0, MJ_RK4_100US, LIB_RK4_100US, LIB_ROS2_2MS, N_CONTENDERS } contender;
static const char *const names[N_CONTENDERS] = {"biped_mujoco_euler_2ms", "biped_mujoco_rk4_100us",
                                               "biped_library_rk4_100us", "biped_library_ros2_2ms"};

/* ---- the library's side ---- */
static wm_biped_t lib_model;
static wm_biped_tracking lib_tracking;
static wm_biped_work lib_work;
static wm_real lib_rk_work[WM_RK4_WORK_LEN(WM_BIPED_STATES)];
static wm_real lib_ros2_work[WM_ROS2_MECH_WORK_LEN(WM_BIPED_STATES)];
static int lib_ros2; /* lib_run's stepper: 0 RK4, 1 ROS2 (the Jacobian kept 8 steps) */

static void lib_setup(wm_biped_sim *sim, wm_real *y)
{
    int g;
    (void)wm_biped_tracking_default(&lib_tracking); /* every reference 0 */
    for (g = 0; g < WM_BIPED_GENERATORS; ++g) {
        lib_tracking.pd[g].kp = WM_R(KP);
        lib_tracking.pd[g].kd = WM_R(KD);
    }
    sim->model = &lib_model;
    sim->tracking = &lib_tracking;
    sim->tau = NULL;
    sim->knee = NULL;
    sim->hip_path = NULL;
    sim->knee_state = wm_knee_state_init();
    sim->contact = wm_biped_contact_init();
    sim->work = &lib_work;
    (void)wm_biped_stand(&lib_model, WM_R(0.0), y);
}

/* Runs the library from the stand for `steps` steps of h, the discrete state updated every
   `per` steps (1 ms: as b_biped_step); every `every` steps (0: never) records the generator
   coordinates into rec (7 a row) and the hip height into z_rec. Returns 0, or 1 on a failed step. */
static int lib_run(long steps, wm_real h, long per, long every, double *rec, double *z_rec)
{
    wm_biped_sim sim;
    wm_real y[WM_BIPED_STATES];
    wm_rk4 s;
    long k;
    int g;
    lib_setup(&sim, y);
    if (lib_ros2) {
        s = wm_ros2_make_mechanical(WM_BIPED_STATES, WM_BIPED_DOF, WM_BIPED_DOF, wm_biped_rhs, NULL, &sim, lib_ros2_work);
        s.jac_reuse = 8;
    } else {
        s = wm_rk4_make(WM_BIPED_STATES, wm_biped_rhs, &sim, lib_rk_work);
    }
    for (k = 0; k < steps; ++k) {
        if (wm_rk4_step(&s, h * (wm_real)k, h, y, y) != WM_OK) return 1;
        if (k % per == per - 1) {
            const wm_biped_contact_state before = sim.contact;
            wm_biped_update(&sim, h * (wm_real)(k + 1), y);
            if (memcmp(before.anchored, sim.contact.anchored, sizeof before.anchored)) wm_ros2_refresh(&s);
        }
        if (every && (k + 1) % every == 0) {
            const long i = (k + 1) / every - 1;
            wm_biped_out o;
            if (wm_biped_eval(&sim, h * (wm_real)(k + 1), y, NULL, &o) != WM_OK) return 1;
            for (g = 0; g < WM_BIPED_GENERATORS; ++g) rec[7 * i + g] = (double)o.joint[g];
            z_rec[i] = (double)y[1];
        }
    }
    return 0;
}

/* ---- MuJoCo's side ---- */
static mjModel *mj_model;
static mjData *mj_data;
static double diverged_at; /* the time of a step whose accelerations were not finite, s */
static const char *solref = "0.02 1"; /* the contacts' solref: MuJoCo's default (MJCF reference) */
static char pd_attr[80]; /* the hinges' stiffness and damping attributes, or none */

/* MuJoCo's warnings unprinted (make bench's output stays clean): peer_run reads its counters */
static void quiet_warning(const char *msg) { (void)msg; }

/* The PD generators in MuJoCo's coordinates (see the top): every hinge toward 0, in
   qfrc_applied (mj_step calls it at every RK4 stage, after the velocities are known); only
   `accuracy`'s explicit variant uses it. */
static void control(const mjModel *m, mjData *d)
{
    int i;
    d->qfrc_applied[0] = d->qfrc_applied[1] = 0.0;
    for (i = 2; i < m->nv; ++i) d->qfrc_applied[i] = -KP * d->qpos[i] - KD * d->qvel[i];
}

/* The generator coordinates (hip flexion, knee flexion, ankle dorsiflexion of each leg, the
   HAT's angle) from MuJoCo's relative hinges (qpos: x, z, pitch, hip_R, knee_R, ankle_R, hip_L,
   knee_L, ankle_L). */
static void peer_coords(const mjData *d, double *c)
{
    int leg;
    for (leg = 0; leg < 2; ++leg) {
        c[3 * leg] = d->qpos[3 + 3 * leg];
        c[3 * leg + 1] = -d->qpos[4 + 3 * leg];
        c[3 * leg + 2] = d->qpos[5 + 3 * leg];
    }
    c[6] = d->qpos[2];
}

static int put(char **p, size_t *left, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsnprintf(*p, *left, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= *left) return 1;
    *p += n;
    *left -= (size_t)n;
    return 0;
}

/* A body of segment s at pos (x, z) in its parent, with its hinge; the contact spheres on a foot. */
static int put_segment(char **p, size_t *left, const char *name, const wm_segment_t *s, wm_vec2 pos, int foot)
{
    int k, e = 0;
    e |= put(p, left, "<body name='%s' pos='%.17g 0 %.17g'><joint name='%s' type='hinge' axis='0 -1 0' %s/>"
             "<inertial pos='%.17g 0 %.17g' mass='%.17g' diaginertia='%.17g %.17g %.17g'/>",
             name, (double)pos.x, (double)pos.z, name, pd_attr, (double)s->com.x, (double)s->com.z, (double)s->mass,
             (double)s->inertia, (double)s->inertia, (double)s->inertia);
    for (k = 0; foot && k < lib_model.n_contacts; ++k) /* the sphere's bottom at the point */
        e |= put(p, left, "<geom type='sphere' size='%.17g' pos='%.17g 0 %.17g' contype='0' conaffinity='1' "
                 "friction='%.17g 0.005 0.0001'/>",
                 SPHERE_R, (double)lib_model.contact[k].x, (double)lib_model.contact[k].z + SPHERE_R,
                 (double)lib_model.mu);
    return e;
}

/* Writes and loads the MuJoCo model of lib_model with the integrator and step given; the PD
   generators as the hinges' stiffness and damping (passive 1) or in the control callback. */
static int peer_build(const char *integrator, double dt, int passive)
{
    static char xml[16384];
    static const char *const leg_name[2] = {"R", "L"};
    char *p = xml, err[1000] = "", name[16];
    size_t left = sizeof xml;
    const char *path = "build/bench/mujoco_biped.xml";
    const wm_vec2 origin = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    int leg, e = 0;
    FILE *f;
    if (mj_data) mj_deleteData(mj_data);
    if (mj_model) mj_deleteModel(mj_model);
    mjcb_control = passive ? NULL : control;
    if (passive) (void)snprintf(pd_attr, sizeof pd_attr, "stiffness='%.17g' damping='%.17g'", KP, KD);
    else pd_attr[0] = 0;
    e |= put(&p, &left, "<mujoco model='biped7'><compiler angle='radian' inertiafromgeom='false'/>"
             "<option timestep='%.17g' integrator='%s' gravity='0 0 %.17g'/>"
             "<default><geom solref='%s'/></default><worldbody>"
             "<geom name='ground' type='plane' size='0 0 1'/>"
             "<body name='hat'><joint name='x' type='slide' axis='1 0 0'/><joint name='z' type='slide' axis='0 0 1'/>"
             "<joint name='pitch' type='hinge' axis='0 -1 0' %s/>"
             "<inertial pos='%.17g 0 %.17g' mass='%.17g' diaginertia='%.17g %.17g %.17g'/>",
             dt, integrator, -(double)lib_model.gravity, solref, pd_attr, (double)lib_model.hat.com.x, (double)lib_model.hat.com.z,
             (double)lib_model.hat.mass, (double)lib_model.hat.inertia, (double)lib_model.hat.inertia,
             (double)lib_model.hat.inertia);
    for (leg = 0; leg < 2; ++leg) {
        (void)snprintf(name, sizeof name, "hip_%s", leg_name[leg]);
        e |= put_segment(&p, &left, name, &lib_model.thigh[leg], origin, 0);
        (void)snprintf(name, sizeof name, "knee_%s", leg_name[leg]);
        e |= put_segment(&p, &left, name, &lib_model.shank[leg], lib_model.thigh[leg].distal, 0);
        (void)snprintf(name, sizeof name, "ankle_%s", leg_name[leg]);
        e |= put_segment(&p, &left, name, &lib_model.foot[leg], lib_model.shank[leg].distal, 1);
        e |= put(&p, &left, "</body></body></body>");
    }
    e |= put(&p, &left, "</body></worldbody></mujoco>");
    f = fopen(path, "w");
    if (e || !f || fputs(xml, f) < 0 || fclose(f) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    mj_model = mj_loadXML(path, NULL, err, sizeof err);
    if (!mj_model) {
        fprintf(stderr, "mj_loadXML: %s\n", err);
        return 1;
    }
    mj_data = mj_makeData(mj_model);
    return 0;
}

/* MuJoCo from the library's stand for `steps` steps; records as lib_run every `every` steps. */
static int peer_run(long steps, long every, double *rec, double *z_rec)
{
    wm_real y[WM_BIPED_STATES];
    long k;
    int i;
    mj_resetData(mj_model, mj_data);
    if (wm_biped_stand(&lib_model, WM_R(0.0), y) != WM_OK) return 1; /* every angle, rate 0 */
    mj_data->qpos[0] = (double)y[0];
    mj_data->qpos[1] = (double)y[1];
    for (k = 0; k < steps; ++k) {
        mj_step(mj_model, mj_data);
        if (mj_data->warning[mjWARN_BADQACC].number > 0) { /* MuJoCo reset the state: diverged */
            diverged_at = (double)k * mj_model->opt.timestep;
            return 1;
        }
        if (every && (k + 1) % every == 0) {
            const long s = (k + 1) / every - 1;
            peer_coords(mj_data, rec + 7 * s);
            z_rec[s] = mj_data->qpos[1];
        }
    }
    for (i = 0; i < mj_model->nv; ++i)
        if (!isfinite(mj_data->qpos[i]) || !isfinite(mj_data->qvel[i])) return 1;
    return 0;
}

/* ---- the contenders: one simulated second each ---- */
static int build_for(contender c)
{
    if (c == MJ_EULER_2MS) return peer_build("Euler", 2e-3, 1);
    if (c == MJ_RK4_100US) return peer_build("RK4", 1e-4, 1);
    return 0;
}

static int run_1s(contender c)
{
    if (c == MJ_EULER_2MS) return peer_run(500, 0, NULL, NULL);
    if (c == MJ_RK4_100US) return peer_run(10000, 0, NULL, NULL);
    lib_ros2 = c == LIB_ROS2_2MS;
    if (lib_ros2) return lib_run(500, WM_R(2e-3), 1, 0, NULL, NULL);
    return lib_run(10000, WM_R(1e-4), 10, 0, NULL, NULL);
}

static int time_all(long rounds)
{
    double best[N_CONTENDERS];
    long r;
    int c;
    for (c = 0; c < N_CONTENDERS; ++c) best[c] = 1e30;
    for (r = 0; r < rounds; ++r)
        for (c = 0; c < N_CONTENDERS; ++c) {
            clock_t c0;
            double s;
            if (build_for((contender)c)) return 1;
            c0 = clock();
            if (run_1s((contender)c)) {
                fprintf(stderr, "%s failed\n", names[c]);
                return 1;
            }
            s = (double)(clock() - c0) / CLOCKS_PER_SEC;
            if (s < best[c]) best[c] = s;
        }
    for (c = 0; c < N_CONTENDERS; ++c) printf("%s us_per_simulated_s %.0f\n", names[c], best[c] * 1e6);
    return 0;
}

/* ---- accuracy ---- */
static double rms_diff(const double *a, const double *b)
{
    double s = 0.0;
    int i;
    for (i = 0; i < 7 * N_SAMPLES; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return sqrt(s / (7.0 * N_SAMPLES));
}

static double mean_late(const double *z) /* the mean over the second second */
{
    double s = 0.0;
    int i;
    for (i = N_SAMPLES / 2; i < N_SAMPLES; ++i) s += z[i];
    return s / (N_SAMPLES - N_SAMPLES / 2);
}

/* A run's hip height and HAT pitch at 1 s and 2 s. */
static void at_1s_2s(char *buf, size_t n, const double *rec, const double *z)
{
    const int s1 = N_SAMPLES / 2 - 1, s2 = N_SAMPLES - 1; /* the samples at 1 s and 2 s */
    (void)snprintf(buf, n, "hip z %.6f m at 1 s, %.6f m at 2 s; HAT pitch %.2e rad at 1 s, %.2e rad at 2 s", z[s1],
                   z[s2], rec[7 * s1 + 6], rec[7 * s2 + 6]);
}

/* A contender's summary line: its RMS against the library's reference (and MuJoCo's), and its
   hip height and HAT pitch at 1 s and 2 s. */
static void report(const char *name, const double *rec, const double *z, const double *ref, const double *mj_ref)
{
    char mj[80] = "", at[160];
    if (mj_ref) (void)snprintf(mj, sizeof mj, ", %.1e against MuJoCo at RK4 10 us", rms_diff(rec, mj_ref));
    at_1s_2s(at, sizeof at, rec, z);
    printf("biped_accuracy_%s = %.1e rad (RMS of the 7 generator coordinates against the library at RK4 10 us "
           "over 2 s%s; %s)\n", name, rms_diff(rec, ref), mj, at);
}

static int accuracy(void)
{
    static double ref[7 * N_SAMPLES], ref_z[N_SAMPLES], rec[7 * N_SAMPLES], z[N_SAMPLES];
    static double mj_ref[7 * N_SAMPLES], mj_ref_z[N_SAMPLES];
    static const char *const matched = "0.036 1"; /* see below */
    double rk4_matched, euler_matched, z_matched;
    char at[160];
    wm_real y0[WM_BIPED_STATES];
    if (wm_biped_stand(&lib_model, WM_R(0.0), y0) != WM_OK) return 1;
    /* the references: the library at 10 us (its discrete state every 1 ms, 100 steps, as the
       bench's every 10 steps of 0.1 ms) and MuJoCo at RK4 10 us, the PD and contact as above */
    if (lib_run(200000, WM_R(1e-5), 100, 200, ref, ref_z)) return 1;
    at_1s_2s(at, sizeof at, ref, ref_z);
    printf("biped_reference_library_rk4_10us = %s\n", at);
    if (peer_build("RK4", 1e-5, 1) || peer_run(200000, 200, mj_ref, mj_ref_z)) return 1;
    at_1s_2s(at, sizeof at, mj_ref, mj_ref_z);
    printf("biped_reference_mujoco_rk4_10us = %.1e rad (RMS against the library at RK4 10 us over 2 s: the models' "
           "difference, integration error out; %s)\n", rms_diff(mj_ref, ref), at);
    /* the contenders */
    if (lib_run(20000, WM_R(1e-4), 10, 20, rec, z)) return 1;
    report("library_rk4_100us", rec, z, ref, NULL);
    lib_ros2 = 1;
    if (lib_run(1000, WM_R(2e-3), 1, 1, rec, z)) return 1;
    lib_ros2 = 0;
    report("library_ros2_2ms", rec, z, ref, NULL);
    if (peer_build("RK4", 1e-4, 1) || peer_run(20000, 20, rec, z)) return 1;
    report("mujoco_rk4_100us", rec, z, ref, mj_ref);
    if (peer_build("Euler", 2e-3, 1) || peer_run(1000, 1, rec, z)) return 1;
    report("mujoco_euler_2ms", rec, z, ref, mj_ref);
    printf("biped_standing_hip_z = %.6f m library, %.6f m MuJoCo (the mean over 1-2 s at RK4 10 us; "
           "unloaded %.3f m: the hips stand %.2f mm lower on the library's contact, %.2f mm on MuJoCo's default)\n",
           mean_late(ref_z), mean_late(mj_ref_z), (double)y0[1], 1e3 * ((double)y0[1] - mean_late(ref_z)),
           1e3 * ((double)y0[1] - mean_late(mj_ref_z)));
    /* MuJoCo's contact softened until it stands as deep as the library's: solref's time
       constant 0.036 s in place of 0.02, damping ratio 1 (a scan of 0.03, 0.033, 0.035, 0.036,
       0.037 and 0.04 s, 2026-12, this program: 0.036 puts the mean hip height over 1-2 s within
       0.01 mm of the library's) */
    solref = matched;
    if (peer_build("RK4", 1e-4, 1) || peer_run(20000, 20, rec, z)) return 1;
    rk4_matched = rms_diff(rec, ref);
    z_matched = mean_late(z);
    if (peer_build("Euler", 2e-3, 1) || peer_run(1000, 1, rec, z)) return 1;
    euler_matched = rms_diff(rec, ref);
    printf("biped_accuracy_mujoco_sinkage_matched = %.1e rad at RK4 0.1 ms, %.1e rad at Euler 2 ms (RMS against "
           "the library at RK4 10 us; solref %s: standing %.6f m, the mean over 1-2 s)\n",
           rk4_matched, euler_matched, matched, z_matched);
    solref = "0.02 1";
    /* the PD in qfrc_applied (the control callback) in place of the hinges' stiffness and
       damping: MuJoCo's Euler integrates joint damping implicitly and qfrc_applied explicitly */
    if (peer_build("Euler", 2e-3, 0)) return 1;
    if (peer_run(1000, 1, rec, z))
        printf("biped_mujoco_euler_2ms_pd_in_qfrc_applied = diverged at %.3f s (the PD explicit: kd 100 N m s/rad on a "
               "foot of 0.0055 kg m^2 about its ankle wants h < 2 I / kd = 0.11 ms)\n", diverged_at);
    else report("mujoco_euler_2ms_pd_in_qfrc_applied", rec, z, ref, mj_ref);
    return 0;
}

int main(int argc, char **argv)
{
    const char *what = argc > 1 ? argv[1] : "";
    const long n = argc > 2 ? atol(argv[2]) : 1;
    int c, st = 2;
    lib_model = wm_biped_default();
    mju_user_warning = quiet_warning;
    if (!strcmp(what, "time")) st = time_all(n);
    else if (!strcmp(what, "accuracy")) st = accuracy();
    else
        for (c = 0; c < N_CONTENDERS; ++c)
            if (!strcmp(what, names[c])) {
                long r;
                st = build_for((contender)c);
                for (r = 0; r < n && !st; ++r) st = run_1s((contender)c);
            }
    if (st == 2) fprintf(stderr, "usage: mujoco_biped NAME RUNS | time ROUNDS | accuracy\n");
    if (mj_data) mj_deleteData(mj_data);
    if (mj_model) mj_deleteModel(mj_model);
    return st;
}
