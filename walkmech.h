/* walkmech.h - the core of walkmech: physics of transfemoral prostheses, header-only C99.

   walkmech 0.1.0, MIT license (see LICENSE at the end of this file and in the repository).

   WHAT IT IS
   Pure functions for the force laws and the integrator that every walkmech model stands on:
   configuration (real type, math wrappers, linkage), status codes, planar geometry, a
   fixed-step RK4 stepper with zero-crossing event location, spring / damper / friction /
   contact laws with their partial derivatives, a PD torque law, and the WalkMECH device
   elements. The modules prosthesis.h, muscle.h and cmg.h include this file; bodies.h, the
   whole bodies that combine the modules, includes those three. Three floors, no arrow up:
   core (walkmech.h), modules (prosthesis.h, muscle.h, cmg.h), whole bodies (bodies.h).

   CONFIGURATION (define before the first #include)
     WM_FLOAT            wm_real is float (default double). Literals go through WM_R(x).
     WM_API              linkage of every function (default: static inline). The shared-object
                         build defines it empty in one translation unit.
     WM_DECLARATIONS_ONLY  declarations only (WM_API becomes extern, no implementation): for
                         the translation units of a program that links one compiled copy of
                         the library (a static or shared library built with WM_API defined
                         empty, e.g. `make shared`). Define it the same way for every header.
                         A program and a library of different precisions do not link (the
                         precision guard below names the missing precision).
     WM_RK4_LOCATE_MAX_ITER   bound on the iterations of event location (200)
     wm_sin, wm_cos, wm_tan, wm_asin, wm_acos, wm_atan2, wm_sqrt, wm_exp, wm_log, wm_pow,
     wm_fabs, wm_floor, wm_fmod, wm_tanh, wm_isfinite
                         math wrappers; define any of them to substitute your own (e.g. a
                         CMSIS-DSP sine). WM_NO_MATH_H skips <math.h> when all are defined.

   CONVENTIONS (used by every walkmech header)
     Units       SI and radians: m, s, kg, N, N m, rad, rad/s. Degrees appear only in examples.
     Plane       sagittal x-z plane: x forward (direction of walking), z up. Planar angles are
                 counter-clockwise positive as drawn with x to the right and z up (the same
                 sense as Winter's absolute segment angles). Gravity is -z.
     Joints      one joint-angle convention in every header: hip FLEXION, knee FLEXION and
                 ankle DORSIFLEXION positive (Winter's, the clinical one), each joint's torque
                 positive in the same sense. Where a source prints another (Timmers App. A-1
                 and Geyer & Herr 2010: hip extension and ankle plantarflexion positive), its
                 numbers are converted once, where the parameter is defined.
     Axial       an axial element (spring, damper, friction pair) has a length or coordinate x,
     elements    x' > 0 when it lengthens (extension). Its force F is TENSION-POSITIVE: F > 0
                 pulls its two ends together; the force on the coordinate is -F. The power the
                 element absorbs is F x'; a passive law has F x' >= 0. Rotational elements are
                 the same with angle q and torque.
     Contact     the normal force is >= 0 and pushes the body out of the ground; penetration
                 d > 0 when the body is inside the ground, d' > 0 while it goes deeper.
     Derivatives each law returns wm_force {f, df_dx, df_dv}: the value and its partial
                 derivatives with respect to the law's displacement and velocity arguments
                 (zero where the law does not depend on one), for implicit integrators and
                 gradient-based design optimisation. At a kink the one-sided derivative of the
                 branch that holds is returned.
     Status      functions that can meet bad input return wm_status (a NULL pointer among
                 their arguments is WM_EINVAL); force laws that cannot fail on finite input
                 return their value and document their domain, which includes a parameter
                 struct that exists: a law is not handed NULL (as memcpy is not), its *_check()
                 is what guards the struct's values. Every
                 parameter struct has *_check(), which rejects NaN and +-Inf in every field
                 (unused array entries too) and every value outside the model's domain.
     Promise     finite input that passes the checks never yields NaN. A status-returning
                 function either fails with an error or returns finite outputs (a finite
                 input whose result overflows gives WM_ERANGE). The value-returning laws are
                 finite for parameters and arguments of physical size (|x| <= 1e6 in SI
                 units, the range the fuzzers draw from); beyond it they may overflow to
                 +-Inf, and up to |x| <= 1e12 (both builds) they do not return NaN where a
                 check passed. Nearer the largest real (|x| ~ 1e300) a law may form Inf - Inf:
                 a status-returning function answers such input with an error, a law does not
                 promise it.
                 On any error an output array or the integrator's state is left as it was or
                 zeroed, as each function says; the RK4 functions leave y at its last good
                 state.
     Purity      no malloc, no static mutable data, no I/O, no errno; state that evolves lives
                 in caller-owned structs. Reentrant, bounded stack.

   API OVERVIEW
     wm_status_str                      text of a status code
     wm_clamp                           the one clamp
     wm_vec2_*, wm_vec3_make            planar vectors (rotate, add, point velocity); 3-D vector
     wm_time_*                          compensated time: a clock that does not drift in float
     wm_rk4_make, wm_rk4_step,          fixed-step RK4, locating a guard's zero inside a step,
     wm_rk4_locate, wm_rk4_integrate,   integrating an interval with an observer and one or
     wm_rk4_integrate_guards,           several event guards (sampled inside the step when
     wm_rk4_advance                     guard_samples > 1), advancing a wm_time clock
     wm_ros2_make                       the same functions with the L-stable linearly implicit
                                        Rosenbrock method ROS2 (stiff models, long steps)
     wm_ros2_make_mechanical            ROS2 with a mechanical model's positions eliminated
                                        from its linear algebra ((n - nq) x (n - nq) factor)
     wm_ros2_error, wm_ros2_refresh     its embedded error estimate, for a step controller; a
                                        fresh Jacobian when one serves several steps
     wm_integrate_controlled,           error-controlled steps for either method (RK4 with an
     wm_step_control_*                  embedded third-order pair), events inside steps
     wm_spring_*                        linear (free length, preload, tension/compression only),
                                        torsional, progressive N-stage (printed and continuous)
     wm_damper_*                        linear, asymmetric, Coulomb + viscous (Timmers B-1)
     wm_friction_*                      regularised Coulomb, viscous, Stribeck, stick/slip step,
                                        Fourier-series angle profile (Toronto MHSc 5.2.2),
                                        wm_fourier_fit
     wm_mb_*                            planar multibody: a tree of up to 16 bodies on a fixed,
                                        prescribed or floating base; kinematics once, mass matrix,
                                        bias, Jacobians, generalised forces and their Jacobians,
                                        energy, inverse and forward dynamics
     wm_contact_*                       Hunt-Crossley, WalkMECH eq 11-12 law, Coulomb friction,
                                        a ground contact's force partials, circle-on-ground
                                        geometry (Unal eqs 1-10)
     wm_pd_torque                       PD tracking torque (Toronto MHSc eq 4)
     wm_dc_motor_*, wm_gear_*,          actuators (Haider sec 5's drives): DC motor with its
     wm_ballscrew_*                     armature circuit, gearbox and ballscrew with direction-
                                        dependent efficiency, gear backlash
     wm_pi_*, wm_servo_*                PI with anti-windup; position-velocity-current cascade
                                        with feed-forward, its bandwidth design, discrete and
                                        continuous forms
     *_default, *_check                 every parameter struct: a default with its source stated,
                                        a check that rejects NaN in every field
     wm_walkmech_*                      WalkMECH's C2, C3, CL, slider logic and heel/toe
                                        contact (Unal sec III); the leg is in bodies.h

   EXAMPLE
     #define WM_FLOAT
     #include "walkmech.h"
     wm_spring_t s = { WM_R(20000.0), WM_R(0.1), WM_R(0.0), WM_SPRING_COMPRESSION_ONLY };
     wm_force f = wm_spring_linear(&s, WM_R(0.098));    // f.f = -40 N: compressed, pushes out

   SOURCES named in comments (full citations in docs/sources.md)
     Unal     R. Unal, F. Klijstra, B. Burkink, S. M. Behrens, E. E. G. Hekman, S. Stramigioli,
              H. F. J. M. Koopman, R. Carloni, "Modeling of WalkMECH: a Fully-Passive
              Energy-Efficient Transfemoral Prosthesis Prototype", University of Twente
     Haider   S. M. J. Haider, A. M. Takhakh, M. Al-Waily, "Designing a 3D virtual test platform
              for evaluating prosthetic knee joint performance during the walking cycle", Open
              Engineering 12 (2022), doi:10.1515/eng-2022-0017
     Toronto MHSc  "Design and Validation of a Transfemoral Amputee Walking Model with Passive
              Prosthesis Swing Phase Control", MHSc thesis, University of Toronto
     Timmers  N. Timmers, "Simulating gait with the 3R60 knee prosthesis and a control moment
              gyroscope", MSc thesis, Delft University of Technology
     reading N  item N of docs/readings.md: how the library reads a formula or number that a
              source prints garbled, inconsistently or not at all
   Other papers are cited in place by authors and year. Identifiers with "seed004" name
   Timmers' tables (the library's first name for the four documents was "seeds").
*/
#ifndef WALKMECH_H
#define WALKMECH_H

#define WM_VERSION_MAJOR 0
#define WM_VERSION_MINOR 1
#define WM_VERSION_PATCH 0
#define WM_VERSION_STRING "0.1.0"

#include <stddef.h>

/* ---------------------------------------------------------------------------------------------
   Configuration
   ------------------------------------------------------------------------------------------- */
#ifndef WM_API
#ifdef WM_DECLARATIONS_ONLY
#define WM_API extern
#else
#define WM_API static inline
#define WM_API_DEFAULT_ 1 /* the header-only use: no library symbols */
#endif
#endif

#ifdef WM_FLOAT
typedef float wm_real;
#define WM_REAL_EPSILON 1.1920929e-7f
#else
typedef double wm_real;
#define WM_REAL_EPSILON 2.220446049250313e-16
#endif

/* The precision guard. A compiled copy of the library (WM_API defined) defines a symbol that
   names its precision, and a program built with WM_DECLARATIONS_ONLY refers to the symbol of
   its own: linking a float program against a double library, or the reverse, fails at link
   time with "undefined reference to wm_library_precision_is_float" (or _double) instead of
   running with every wm_real argument misread. The reference needs GCC's or Clang's `used`;
   the definition is weak there, so any number of translation units may carry it. */
#ifdef WM_FLOAT
#define WM_PRECISION_GUARD_ wm_library_precision_is_float
#else
#define WM_PRECISION_GUARD_ wm_library_precision_is_double
#endif
#if !defined(WM_API_DEFAULT_)
extern const int WM_PRECISION_GUARD_;
#endif
#if defined(WM_DECLARATIONS_ONLY)
#if defined(__GNUC__) || defined(__clang__)
__attribute__((used)) static const int *const wm_precision_guard_ref_ = &WM_PRECISION_GUARD_;
#endif
#elif !defined(WM_API_DEFAULT_)
#ifdef __cplusplus
#define WM_GUARD_LINKAGE_ extern /* a const is internal in C++ without it */
#else
#define WM_GUARD_LINKAGE_
#endif
#if defined(__GNUC__) || defined(__clang__)
__attribute__((weak, visibility("default"))) WM_GUARD_LINKAGE_ const int WM_PRECISION_GUARD_ = 1;
#else
WM_GUARD_LINKAGE_ const int WM_PRECISION_GUARD_ = 1;
#endif
#endif

/* Casts. In C++ they are static_cast (clean under -Wold-style-cast), and a literal goes
   through a constexpr conversion so that WM_R(0.5) in the double build is no useless cast. */
#ifdef __cplusplus
#define WM_CAST(T, x) (static_cast<T>(x))
static inline constexpr wm_real wm_real_of_(long double x) { return static_cast<wm_real>(x); }
/* A literal in the build's precision: WM_R(0.5) is 0.5f in the float build. */
#define WM_R(x) (wm_real_of_(x))
#else
#define WM_CAST(T, x) ((T)(x))
#define WM_R(x) ((wm_real)(x))
#endif

#define WM_PI WM_R(3.14159265358979323846)
#define WM_DEG WM_R(0.0174532925199432957692) /* rad per degree */

#ifndef WM_NO_MATH_H
#include <math.h>
#endif

#ifdef WM_FLOAT
#define WM_MATH_(name) name##f
#else
#define WM_MATH_(name) name
#endif
#ifndef wm_sin
#define wm_sin WM_MATH_(sin)
#endif
#ifndef wm_cos
#define wm_cos WM_MATH_(cos)
#endif
#ifndef wm_tan
#define wm_tan WM_MATH_(tan)
#endif
#ifndef wm_asin
#define wm_asin WM_MATH_(asin)
#endif
#ifndef wm_acos
#define wm_acos WM_MATH_(acos)
#endif
#ifndef wm_atan2
#define wm_atan2 WM_MATH_(atan2)
#endif
#ifndef wm_sqrt
#define wm_sqrt WM_MATH_(sqrt)
#endif
#ifndef wm_exp
#define wm_exp WM_MATH_(exp)
#endif
#ifndef wm_log
#define wm_log WM_MATH_(log)
#endif
#ifndef wm_pow
#define wm_pow WM_MATH_(pow)
#endif
#ifndef wm_fabs
#define wm_fabs WM_MATH_(fabs)
#endif
#ifndef wm_floor
#define wm_floor WM_MATH_(floor)
#endif
#ifndef wm_fmod
#define wm_fmod WM_MATH_(fmod)
#endif
#ifndef wm_tanh
#define wm_tanh WM_MATH_(tanh)
#endif
#ifndef wm_isfinite
#define wm_isfinite(x) isfinite(x)
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------
   Status codes. Zero is success, positive values are information (the call did its work and
   reports how it ended), negative values are errors (outputs are unspecified unless stated).
   ------------------------------------------------------------------------------------------- */
typedef enum wm_status {
    WM_OK = 0,
    WM_STOPPED = 1,        /* an observer asked to stop an integration */
    WM_EVENT = 2,          /* an integration stopped at a guard's zero crossing */
    WM_EINVAL = -1,        /* NULL pointer, zero size, or an argument of the wrong kind */
    WM_EDOMAIN = -2,       /* an argument outside the model's domain (h <= 0, k < 0, ...) */
    WM_ENONFINITE = -3,    /* NaN or Inf in the input, or produced by a callback */
    WM_ESINGULAR = -4,     /* a matrix or a denominator is singular */
    WM_ENOBRACKET = -5,    /* the guard does not change sign over the step */
    WM_ENOCONVERGE = -6,   /* an iteration did not reach its tolerance in its bounded count */
    WM_ERANGE = -7         /* finite input whose result is not representable (overflow) */
} wm_status;

WM_API const char *wm_status_str(wm_status s);

/* Value of a law and its partial derivatives (see CONVENTIONS). */
typedef struct wm_force {
    wm_real f;     /* force (N), torque (N m) or the law's value */
    wm_real df_dx; /* d f / d displacement (N/m, N m/rad) */
    wm_real df_dv; /* d f / d velocity (N s/m, N m s/rad) */
} wm_force;

/* x limited to [lo, hi] (lo <= hi); NaN stays NaN. The one clamp of the library. */
WM_API wm_real wm_clamp(wm_real x, wm_real lo, wm_real hi);

/* ---------------------------------------------------------------------------------------------
   Planar geometry (x forward, z up, angles counter-clockwise)
   ------------------------------------------------------------------------------------------- */
typedef struct wm_vec2 {
    wm_real x, z;
} wm_vec2;

/* A 3-D vector (segment distances in prosthesis.h, CMG torques in cmg.h). */
typedef struct wm_vec3 {
    wm_real x, y, z;
} wm_vec3;
WM_API wm_vec3 wm_vec3_make(wm_real x, wm_real y, wm_real z);
WM_API wm_vec3 wm_vec3_add(wm_vec3 a, wm_vec3 b);
WM_API wm_vec3 wm_vec3_sub(wm_vec3 a, wm_vec3 b);
WM_API wm_vec3 wm_vec3_scale(wm_vec3 a, wm_real s);
WM_API wm_vec3 wm_vec3_axpy(wm_vec3 a, wm_real t, wm_vec3 e); /* a + t e */
WM_API wm_real wm_vec3_dot(wm_vec3 a, wm_vec3 b);
WM_API wm_vec3 wm_vec3_cross(wm_vec3 a, wm_vec3 b);
WM_API wm_real wm_vec3_norm(wm_vec3 a);

WM_API wm_vec2 wm_vec2_make(wm_real x, wm_real z);
WM_API wm_vec2 wm_vec2_add(wm_vec2 a, wm_vec2 b);
WM_API wm_vec2 wm_vec2_sub(wm_vec2 a, wm_vec2 b);
WM_API wm_vec2 wm_vec2_scale(wm_vec2 a, wm_real s);
WM_API wm_real wm_vec2_dot(wm_vec2 a, wm_vec2 b);
WM_API wm_real wm_vec2_cross(wm_vec2 a, wm_vec2 b); /* a.x b.z - a.z b.x */
WM_API wm_real wm_vec2_norm(wm_vec2 a);
/* v rotated counter-clockwise by angle theta (rad). */
WM_API wm_vec2 wm_vec2_rotate(wm_vec2 v, wm_real theta);
/* v turned +90 degrees, (-v.z, v.x): d/dtheta of R(theta) u is perp(R(theta) u). */
WM_API wm_vec2 wm_vec2_perp(wm_vec2 v);
/* Velocity of a body point at offset r from a reference point moving with v and spinning at
   omega (rad/s, counter-clockwise): v + omega x r = (v.x - omega r.z, v.z + omega r.x). */
WM_API wm_vec2 wm_vec2_point_velocity(wm_vec2 v, wm_real omega, wm_vec2 r);

/* ---------------------------------------------------------------------------------------------
   Time that does not drift

   A float clock that adds h = 1 ms each step stops moving after about 9 hours (t + h rounds to
   t once h is below half the spacing of floats at t). A wm_time is a compensated pair: its
   value is hi + lo, where lo holds what hi's precision cannot (Knuth's TwoSum, an error-free
   transformation), so a sum of N steps stays exact to about N roundings of lo, not of hi. The
   value given to a right-hand side is still one wm_real (hi + lo rounded): its resolution is
   the build's at that magnitude (4 ms at 10 h in float), but it never drifts or stalls.
   ------------------------------------------------------------------------------------------- */
typedef struct wm_time {
    wm_real hi, lo;    /* value hi + lo, |lo| <= half an ulp of hi */
} wm_time;
WM_API wm_time wm_time_make(wm_real t);
/* t + dt, compensated. */
WM_API wm_time wm_time_add(wm_time t, wm_real dt);
/* The value hi + lo in the build's precision. */
WM_API wm_real wm_time_value(wm_time t);
/* a - b, accurate even when both are large and close. */
WM_API wm_real wm_time_diff(wm_time a, wm_time b);

/* ---------------------------------------------------------------------------------------------
   RK4 stepper with event location

   The model is y' = rhs(t, y, ctx) of dimension n. The right-hand side returns WM_OK or an
   error status, which the stepper passes on. The caller owns every array: `work` holds
   WM_RK4_WORK_LEN(n) reals and is scratch (its content between calls means nothing).
   One `ctx` serves the right-hand side, the guard and the observer: they describe one model.

   Events. A guard is sampled at the ends of each step, and at guard_samples - 1 equally spaced
   instants inside it when guard_samples > 1 (each sample costs one RK4 step from the step's
   start: the fixed-step dense output). An event is a sign change between two consecutive
   samples; it is then located inside that sample interval. What this guarantees:
     - the first sample interval whose ends differ in sign is found, so the event reported is
       the first crossing whenever successive roots of the guard lie more than h/guard_samples
       apart; choose guard_samples >= h G / g_min for a guard whose rate is bounded by G and
       that must move by g_min between roots (for a guard of frequency f: > 2 f h);
     - two crossings inside one sample interval cancel and are not seen; an odd number inside
       one interval reports one of them (the located root), not necessarily the first;
     - a guard that only touches zero (a double root) never changes sign and is not an event:
       build guards from distinct factors (see the WalkMECH slider guard in bodies.h);
     - the located time is within event_tol of the root, or at the resolution of the time
       offset inside the step when event_tol is finer than that (float builds).
   ------------------------------------------------------------------------------------------- */
typedef wm_status (*wm_rhs_fn)(wm_real t, const wm_real *y, wm_real *dydt, void *ctx);
/* A guard is a scalar function of the state; an event is the instant it crosses zero. */
typedef wm_real (*wm_guard_fn)(wm_real t, const wm_real *y, void *ctx);
/* An observer sees each accepted state; returning non-zero stops the integration. */
typedef int (*wm_observer_fn)(wm_real t, const wm_real *y, void *ctx);

#define WM_RK4_WORK_LEN(n) (8u * WM_CAST(size_t, n))
/* Bound on the iterations of event location (bisection steps interleave regula falsi, so the
   bracket halves at least every second iteration: 200 reach any precision). */
#ifndef WM_RK4_LOCATE_MAX_ITER
#define WM_RK4_LOCATE_MAX_ITER 200
#endif
/* Bound on the steps of one integration call (a guard against h far too small: a call of more
   steps returns WM_EDOMAIN at once instead of running for hours). */
#define WM_RK4_MAX_STEPS 100000000L
/* Bound on guard_samples. */
#define WM_RK4_MAX_GUARD_SAMPLES 1024
/* A last step shorter than this fraction of h is merged into the step before it. */
#define WM_RK4_MERGE_FRACTION WM_R(1e-3)

/* The Jacobian of the right-hand side at (t, y): J[i n + j] = d f_i / d y_j (row-major, n x n)
   and dfdt[i] = d f_i / d t (zero for an autonomous system). */
typedef wm_status (*wm_jac_fn)(wm_real t, const wm_real *y, wm_real *J, wm_real *dfdt, void *ctx);

/* The fixed-step methods of the core; the solver record below runs either, and every
   wm_rk4_* function (step, locate, integrate, guards, advance) takes both. */
typedef enum wm_step_method {
    WM_METHOD_RK4 = 0, /* classic explicit RK4 (Kutta 1901): order 4, 4 evaluations a step */
    WM_METHOD_ROS2 = 1 /* the linearly implicit Rosenbrock method ROS2 (see wm_ros2_make) */
} wm_step_method;

typedef struct wm_rk4 {
    size_t n;          /* state dimension, > 0 */
    wm_rhs_fn rhs;     /* right-hand side, not NULL */
    void *ctx;         /* passed to rhs, jac, guard and observer; may be NULL */
    wm_real *work;     /* WM_RK4_WORK_LEN(n) (WM_ROS2_WORK_LEN(n) for ROS2) reals, caller-owned */
    int guard_samples; /* guard samples per step, 1 .. WM_RK4_MAX_GUARD_SAMPLES (0 reads as 1) */
    wm_step_method method; /* WM_METHOD_RK4 from wm_rk4_make, WM_METHOD_ROS2 from wm_ros2_make */
    wm_jac_fn jac;     /* ROS2: the Jacobian; NULL: forward differences (n + 1 evaluations) */
    int jac_reuse;     /* ROS2: steps that one Jacobian and its factorised iteration matrix serve
                          while the step size stays the same (1, and 0, read as 1: every step;
                          wm_ros2_refresh forces a new one) */
    /* internal, set by wm_ros2_make: its step, reached through this pointer so that a program
       that only uses RK4 does not link it */
    wm_status (*ros2_step_)(const struct wm_rk4 *s, wm_time t, wm_real h, const wm_real *y,
                            wm_real *y_out, wm_real *work);
    /* ROS2 on a mechanical model (wm_ros2_make_mechanical): the first nq states are positions
       whose derivatives are the states from q_rate on (0 and 0: no such structure) */
    size_t nq, q_rate;
} wm_rk4;

/* A solver for dimension n, right-hand side rhs, context ctx, workspace work; guard_samples 1. */
WM_API wm_rk4 wm_rk4_make(size_t n, wm_rhs_fn rhs, void *ctx, wm_real *work);

/* ROS2 (Verwer, Spee, Blom & Hundsdorfer 1999, SIAM J. Sci. Comput. 20(4), 1456-1480): a
   two-stage linearly implicit Rosenbrock method of order 2, L-stable (gamma = 1 + 1/sqrt 2; the
   stability function R(z) = (1 + (1 - 2 gamma) z) / (1 - gamma z)^2 tends to 0 as z -> -inf),
   so a stiff component (regularised friction, a hydraulic damper, a contact) decays in one step
   instead of limiting the step as it does RK4's. Each step evaluates the right-hand side twice,
   the Jacobian once (jac, or n + 1 forward differences when jac is NULL: steps of
   sqrt(epsilon) max(|y_j|, 1)), and factorises I - gamma h J by LU with partial pivoting
   (WM_ESINGULAR when a pivot is zero or the factor is not finite). Non-autonomous systems use
   the time derivative dfdt, which keeps the order 2. The workspace is caller-owned. */
#define WM_ROS2_WORK_LEN(n) (9u * WM_CAST(size_t, n) + WM_CAST(size_t, n) * WM_CAST(size_t, n) + 4u)
WM_API wm_rk4 wm_ros2_make(size_t n, wm_rhs_fn rhs, wm_jac_fn jac, void *ctx, wm_real *work);
/* ROS2 for a mechanical model, whose first nq states are positions q with q' = y[q_rate ..
   q_rate + nq - 1] (their rates, a block of the state after the positions: q_rate >= nq; any
   other states, first-order ones such as a massless slider or an energy integral, anywhere
   else). The Jacobian's first nq rows are then [0 I 0], and I - gamma h J reduces by
   elimination (k_q = r_q + gamma h k_rates) to the matrix of the other n - nq states,
   I - gamma h J_uu - (gamma h)^2 J_uq on the rates' columns, factorised in place of the n x n
   one: the same step to rounding at (n - nq)^3 / n^3 of the factorisation's cost (an 18-state
   biped factorises 9 x 9). The positions' rows of jac's J are not read: the model promises the
   structure (a right-hand side that breaks it gets a wrong step, not an error). Arguments that
   cannot hold it (nq = 0, q_rate < nq or q_rate + nq > n) give a solver of n = 0, which every
   call refuses with WM_EINVAL. The workspace holds one more n x n (the Jacobian, kept while
   its factor serves). */
#define WM_ROS2_MECH_WORK_LEN(n) (WM_ROS2_WORK_LEN(n) + WM_CAST(size_t, n) * WM_CAST(size_t, n))
WM_API wm_rk4 wm_ros2_make_mechanical(size_t n, size_t nq, size_t q_rate, wm_rhs_fn rhs, wm_jac_fn jac,
                                      void *ctx, wm_real *work);
/* With jac_reuse = k > 1 a Jacobian (and the factor of I - gamma h J) serves up to k steps:
   ROS2 is a W-method, second order with any matrix in place of the Jacobian (Verwer et al.
   1999), so a lagged one keeps the order, and so does a factor formed at another step h_f
   (I - gamma h_f J is I - gamma h A with A = (h_f / h) J). Its stability is that of the lagged
   matrix, so the factor serves while h stays within WM_ROS2_REUSE_DH of h_f (CVODE's rule
   for its Newton matrix, dgmax 0.3: Hindmarsh et al. 2005, ACM TOMS 31(3)); beyond it the
   matrix is formed anew (the mechanical variant, whose Jacobian is kept apart, factorises it
   again without a new Jacobian while the k steps last). Refresh it (wm_ros2_refresh) when the
   model's discrete state changes, as at a contact event, and after a rejected step (as
   wm_integrate_controlled does). A NULL or non-ROS2 solver is ignored. */
#define WM_ROS2_REUSE_DH WM_R(0.3)
WM_API void wm_ros2_refresh(const wm_rk4 *s);
/* ROS2's embedded error estimate for a step controller: after a ROS2 step (the last one the
   solver took through wm_rk4_step, _integrate, _integrate_guards or _advance; at an event, the
   step to the event), the distance of its first stage alone, the linearly implicit Euler
   solution y + K1 (first order), from the step's y_new = y + (K1 + K2) / 2: (K2 - K1) / 2, an
   O(h^2) estimate of the local error (Verwer et al. 1999, sec 2). Returned as the
   root-mean-square over the components of e_i / (atol + rtol |y_new_i|): a controller accepts
   a step with err <= 1 and scales h by about 0.9 err^(-1/2). -1 for a solver that is not ROS2
   or NULL arguments, atol or rtol negative or both 0; meaningless before the solver's first
   step. */
WM_API wm_real wm_ros2_error(const wm_rk4 *s, const wm_real *y_new, wm_real atol, wm_real rtol);

/* One classic RK4 step of size h > 0 from (t, y) into y_out. y_out may be y: the new state is
   formed in the workspace and copied out only when it is finite, so on any error y_out is
   untouched. WM_EINVAL (NULL, n == 0), WM_EDOMAIN (h <= 0 or not finite), WM_ENONFINITE (t or y
   not finite, or the step produced a non-finite state), or the rhs's own error. */
WM_API wm_status wm_rk4_step(const wm_rk4 *s, wm_real t, wm_real h, const wm_real *y,
                             wm_real *y_out);

/* Locate the zero of guard g inside the step from (t, y) of size h. The guard must change
   sign between g(t, y) and g(t + h, y_h), else WM_ENOBRACKET. The state at an instant
   t + tau inside the step is the RK4 step of size tau from (t, y) (the fixed-step dense
   output); the root is found by the Illinois variant of regula falsi, safeguarded by
   bisection, until the bracket is no wider than tol > 0, cannot shrink further in the build's
   precision, or the guard is exactly zero. On WM_OK, *t_event and y_event hold the bracket's
   end on the far side of the crossing (the guard there has left the sign it had at t, or is
   zero). The guard is not sampled inside the step (see Events above). */
WM_API wm_status wm_rk4_locate(const wm_rk4 *s, wm_real t, wm_real h, const wm_real *y,
                               wm_guard_fn g, wm_real tol, wm_real *t_event, wm_real *y_event);

/* Integrate from t0 to t1 > t0 with steps of h (the last step is shortened to land on t1),
   updating y in place. `observe` (may be NULL) sees the initial state and every step's end.
   `guard` (may be NULL) ends the run at its first zero crossing, located to event_tol: a guard
   that is exactly zero at the start does not count as crossing there. On return *t_end (may
   be NULL) is the time y belongs to. Returns WM_OK at t1, WM_STOPPED when the observer asked,
   WM_EVENT at a crossing, or an error as wm_rk4_step (y then holds the last good state).
   Every step but the last is exactly h long, however large t0 is; for a run of many calls
   (one per control period) use wm_rk4_advance, whose clock does not drift. */
WM_API wm_status wm_rk4_integrate(const wm_rk4 *s, wm_real t0, wm_real t1, wm_real h,
                                  wm_real *y, wm_observer_fn observe, wm_guard_fn guard,
                                  wm_real event_tol, wm_real *t_end);

/* As wm_rk4_integrate with up to WM_RK4_MAX_GUARDS guards (guards may be NULL when
   n_guards == 0): the run ends at the earliest crossing of any of them, and *which (may be
   NULL) tells its index (-1 when no guard fired). A hybrid model keeps one guard per switch
   (heel contact, toe contact, linkage engagement, slider bound, ...). */
#define WM_RK4_MAX_GUARDS 16
WM_API wm_status wm_rk4_integrate_guards(const wm_rk4 *s, wm_real t0, wm_real t1, wm_real h,
                                         wm_real *y, wm_observer_fn observe,
                                         const wm_guard_fn *guards, int n_guards,
                                         wm_real event_tol, wm_real *t_end, int *which);

/* As wm_rk4_integrate_guards over `duration` > 0 from the clock *t, which is advanced to the
   time y belongs to on return (the end, the event, or the last good step). The clock is a
   compensated wm_time: a firmware loop that calls this once per period keeps exact time over
   days of operation in the float build. */
WM_API wm_status wm_rk4_advance(const wm_rk4 *s, wm_time *t, wm_real duration, wm_real h,
                                wm_real *y, wm_observer_fn observe, const wm_guard_fn *guards,
                                int n_guards, wm_real event_tol, int *which);

/* Error control, for both steppers: steps whose size follows the local error.
   Each trial step's error is estimated by the method's embedded pair: ROS2's
   (wm_ros2_error: (K2 - K1) / 2, O(h^2)), and for RK4 the third-order solution of the same
   four stages and one more evaluation at the step's end, y* = y + h (k1 + 2 k2 + 2 k3 +
   f(t + h, y_new)) / 6 (weights 1/6 1/3 1/3 0 1/6 satisfy the four third-order conditions,
   Butcher 2016, Numerical Methods for ODEs, sec 31), so y_new - y* = h (k4 - f(t + h, y_new)) / 6,
   O(h^4). The error norm is the root-mean-square of e_i / (atol + rtol |y_new_i|); a step with
   err <= 1 is accepted, else taken again shorter. The next size is h 0.9 err^(-1/p) (p = 2 for
   ROS2, 4 for RK4; Hairer, Norsett & Wanner 1993, Solving ODEs I, sec II.4), within 0.2 .. 5
   times h and h_min .. h_max; a growth under 1.5 times is not taken, so that ROS2's Jacobian
   and factor keep serving (jac_reuse) while the size holds, and a rejected ROS2 step refreshes
   them (CVODE's rule: Hindmarsh et al. 2005, ACM TOMS 31(3), sec 2.1). A trial the right-hand
   side refuses or that overflows (WM_ENONFINITE, WM_ERANGE, WM_ESINGULAR) counts as rejected
   and is retried at a quarter of its size. Guards are located as wm_rk4_advance does, inside
   the accepted step (which is taken again with location when a guard changes sign over it, or
   always with guard_samples > 1). */
typedef struct wm_step_control {
    wm_real atol, rtol;   /* error weights atol + rtol |y_i|: each >= 0 and finite, not both 0 */
    wm_real h_min, h_max; /* the step's bounds, s: 0 < h_min <= h_max, finite */
    long max_steps;       /* trial steps per call (accepted and rejected), 1 .. WM_RK4_MAX_STEPS */
} wm_step_control;
typedef struct wm_step_stats {
    long accepted, rejected; /* trial steps of the call */
    long jacobians;          /* ROS2: Jacobians formed in the call (by jac or by differences) */
    long factorisations;     /* ROS2: iteration matrices factorised (one a Jacobian, and more
                                where a kept Jacobian serves a new step size) */
    wm_real err_last;        /* the last accepted step's error norm (<= 1) */
} wm_step_stats;
#define WM_STEP_CONTROL_WORK_LEN(n) (2u * WM_CAST(size_t, n)) /* the caller's scratch */
/* atol 1e-6, rtol 1e-6 (our choice, CVODE's usual order), h_min 1e-9 s, h_max 0.01 s (our
   choice: under a 100 Hz controller's period), max_steps 1,000,000. */
WM_API wm_step_control wm_step_control_default(void);
WM_API wm_status wm_step_control_check(const wm_step_control *c); /* EINVAL, ENONFINITE, EDOMAIN */
/* Integrates from the clock *t to t_end > *t with error-controlled steps starting at *h (the
   proposed first size, clamped into h_min .. h_max; on return the size proposed for the next
   call), updating y, *t and *stats (may be NULL). scratch: WM_STEP_CONTROL_WORK_LEN(n) reals.
   Returns WM_OK at t_end, WM_EVENT at a guard's crossing (*which its index, -1 otherwise),
   WM_ENOCONVERGE when a step of h_min still has an error above 1, the step's own status when
   its evaluation still fails at h_min (y and *t at the last accepted step, both), WM_ERANGE when max_steps trials do not reach
   t_end (y and *t where they got), the argument statuses of wm_rk4_advance and
   wm_step_control_check, WM_EINVAL for a NULL h or scratch. */
WM_API wm_status wm_integrate_controlled(const wm_rk4 *s, wm_time *t, wm_real t_end, wm_real *h,
                                         wm_real *y, const wm_step_control *c,
                                         const wm_guard_fn *guards, int n_guards, wm_real event_tol,
                                         int *which, wm_step_stats *stats, wm_real *scratch);

/* ---------------------------------------------------------------------------------------------
   Planar multibody: a tree of rigid bodies on a fixed, prescribed or floating base

   Coordinates are ABSOLUTE body angles theta_i, counter-clockwise from the downward vertical
   (Haider eqs 1-4, Winter's segment angles): a point at `local` in body i's frame sits at
   o_i + R(theta_i) local, where o_i is body i's joint and R the planar rotation; a body's frame
   coincides with the world's when theta_i = 0, so a segment hanging straight down has its
   distal joint at (0, -L). Relative joint angles (MuJoCo's, OpenSim's hinges) are
   theta_i - theta_parent: wm_mb_relative / wm_mb_absolute convert. In MuJoCo (x forward, z up)
   that is a hinge about axis 0 -1 0; a hinge about +y turns the other way (negate).
   The base (frame 0) is
     WM_MB_FIXED       at the origin, angle 0;
     WM_MB_PRESCRIBED  moving as wm_mb_base_motion says (position, velocity, acceleration, angle,
                       rate, angular acceleration): a test platform's hip, a pelvis;
     WM_MB_FLOATING    free: coordinates x, z (its origin) and its angle come first in q, and
                       it carries mass (a trunk, or a thigh with the body's mass at the hip).
   q holds [x, z, theta_base] (floating only), then theta_0 .. theta_{n-1}; nq = n (+ 3).
   A joint torque tau_i acts counter-clockwise on body i and clockwise on its parent.

   Every array is the caller's: the bodies (parents before children), the kinematics record
   (one wm_mb_frame per frame: the base, then each body), M (nq x nq, row-major), h, Q and the
   forward dynamics' workspace. wm_mb_kinematics fills the record in one pass, with one sine
   and one cosine per body (and one pair for a base that turns); every other function reads it.
   ------------------------------------------------------------------------------------------- */
#define WM_MB_MAX_BODIES 16
#define WM_MB_MAX_DOF (WM_MB_MAX_BODIES + 3)

typedef enum wm_mb_base_kind { WM_MB_FIXED = 0, WM_MB_PRESCRIBED = 1, WM_MB_FLOATING = 2 } wm_mb_base_kind;

typedef struct wm_mb_body_t {
    int parent;       /* -1: the base; else an earlier body (parent < this body's index) */
    wm_vec2 joint;    /* the revolute joint in the parent's frame (the base's for -1), m */
    wm_real mass;     /* kg, > 0 */
    wm_real inertia;  /* about the centre of mass, kg m^2, >= 0 */
    wm_vec2 com;      /* centre of mass in the body frame (origin at its joint), m */
} wm_mb_body_t;

typedef struct wm_mb_t {
    int n;                        /* bodies, 1 .. WM_MB_MAX_BODIES (0 for a lone floating base) */
    const wm_mb_body_t *body;     /* n bodies, caller-owned */
    wm_mb_base_kind base;
    wm_real base_mass;            /* floating base: kg, > 0 (ignored otherwise) */
    wm_real base_inertia;         /* floating base: about its centre of mass, kg m^2, >= 0 */
    wm_vec2 base_com;             /* floating base: centre of mass in the base frame, m */
    wm_real gravity;              /* m/s^2, along -z (9.81) */
} wm_mb_t;

/* The prescribed base at one instant. */
typedef struct wm_mb_base_motion {
    wm_vec2 p, v, a;              /* origin position (m), velocity (m/s), acceleration (m/s^2) */
    wm_real theta, omega, alpha;  /* angle (rad), rate (rad/s), angular acceleration (rad/s^2) */
} wm_mb_base_motion;

/* The kinematics of one frame (index 0 the base, i + 1 body i). */
typedef struct wm_mb_frame {
    wm_real c, s;                 /* cos and sin of the frame's absolute angle */
    wm_real w;                    /* its angular velocity, rad/s */
    wm_vec2 o, v;                 /* its origin (the joint) and the origin's velocity */
} wm_mb_frame;
#define WM_MB_FRAMES(n) ((n) + 1)

/* An empty tree on a fixed base with Earth's gravity (9.81 m/s^2): set body and n (and base). */
WM_API wm_mb_t wm_mb_default(void);
WM_API wm_status wm_mb_check(const wm_mb_t *m);
/* Coordinates and the index in q of frame f's angle (-1 for a base that is not floating). */
WM_API int wm_mb_dof(const wm_mb_t *m);
WM_API int wm_mb_angle_index(const wm_mb_t *m, int frame);
/* Fills kin[0 .. n] from q and qd (nq each; qd may be NULL: zero rates) and, for a prescribed
   base, its motion (may be NULL for the other kinds). WM_EINVAL, WM_EDOMAIN (a model that fails
   wm_mb_check), WM_ENONFINITE (a NaN or Inf input). */
WM_API wm_status wm_mb_kinematics(const wm_mb_t *m, const wm_mb_base_motion *base,
                                  const wm_real *q, const wm_real *qd, wm_mb_frame *kin);
/* World position of `local` in frame f (0 the base, i + 1 body i); *v (may be NULL) its
   velocity. A negative f gives zeros (f past the record's n + 1 frames is the caller's). */
WM_API wm_vec2 wm_mb_point(const wm_mb_frame *kin, int frame, wm_vec2 local, wm_vec2 *v);
/* Jacobian of that point: J[k] = d point / d q_k for the nq coordinates (zeros for a frame
   outside 0 .. n; nothing written for a model whose structure wm_mb_check refuses). */
WM_API void wm_mb_point_jacobian(const wm_mb_t *m, const wm_mb_frame *kin, int frame,
                                 wm_vec2 local, wm_vec2 *J);
/* Mass matrix M (nq x nq, row-major) and bias h (Coriolis and centrifugal, gravity and the
   prescribed base's acceleration): M qdd + h = Q. A model whose structure wm_mb_check
   refuses (a body count, base kind or parent out of range) writes nothing; so for the other
   void functions here, and wm_mb_energy gives 0. */
WM_API void wm_mb_mass_matrix(const wm_mb_t *m, const wm_mb_frame *kin, wm_real *M);
WM_API void wm_mb_bias(const wm_mb_t *m, const wm_mb_base_motion *base, const wm_mb_frame *kin,
                       wm_real *h);
/* Generalised forces, added to Q: a joint torque at body i's joint, a pure torque on frame f,
   a force F (world, N) at `local` in frame f. A body or frame out of range adds nothing. */
WM_API void wm_mb_add_joint_torque(const wm_mb_t *m, int body, wm_real tau, wm_real *Q);
WM_API void wm_mb_add_frame_torque(const wm_mb_t *m, int frame, wm_real tau, wm_real *Q);
WM_API void wm_mb_add_point_force(const wm_mb_t *m, const wm_mb_frame *kin, int frame,
                                  wm_vec2 local, wm_vec2 F, wm_real *Q);
/* The partial derivatives of those generalised forces, for an implicit stepper's Jacobian,
   added to K = dQ/dq and C = dQ/dqd (nq x nq, row-major):
   - a force F(p, v) (world, N) at `local` in frame f, Q = J^T F, from the law's partials with
     respect to the point's position and velocity (dF_dp, dF_dv: 2 x 2 row-major, world axes;
     either may be NULL for zero): K += J^T dF_dp J + J^T dF_dv dv/dq + (dJ^T/dq) F (the last,
     geometric, term needs F itself), C += J^T dF_dv J;
   - a joint torque tau(phi, phi') at body i's joint, phi = theta_i - theta_parent (the relative
     angle; the base's for a root body): K += B dtau_dphi B^T and C += B dtau_dphidot B^T with
     B the joint's +1 / -1 pattern of wm_mb_add_joint_torque. A knee law in the flexion sense,
     kappa = theta_thigh - theta_shank = -phi, applied as -tau_knee, gives dtau_dphi =
     d tau_knee / d kappa and dtau_dphidot = d tau_knee / d kappa'. */
WM_API void wm_mb_point_force_jacobian(const wm_mb_t *m, const wm_mb_frame *kin, int frame,
                                       wm_vec2 local, wm_vec2 F, const wm_real *dF_dp,
                                       const wm_real *dF_dv, wm_real *K, wm_real *C);
WM_API void wm_mb_joint_torque_jacobian(const wm_mb_t *m, int body, wm_real dtau_dphi,
                                        wm_real dtau_dphidot, wm_real *K, wm_real *C);
/* Kinetic and gravitational energy (J, potential zero at z = 0). */
WM_API wm_real wm_mb_energy(const wm_mb_t *m, const wm_mb_frame *kin);
/* Q = M qdd + h. WM_ERANGE when it overflows. */
WM_API wm_status wm_mb_inverse_dynamics(const wm_mb_t *m, const wm_mb_base_motion *base,
                                        const wm_mb_frame *kin, const wm_real *qdd, wm_real *Q);
/* Forward dynamics with any coordinates prescribed (prescribed[k] != 0; prescribed may be NULL):
   their qdd[k] is given, the others are solved from M qdd = Q - h by Cholesky. Q_out (may be
   NULL) gets the generalised forces that hold the prescribed coordinates on their path (the
   free ones as given). work holds WM_MB_FD_WORK_LEN(nq) reals. WM_ESINGULAR (the free block of
   M is not positive definite), WM_ENONFINITE (NaN in Q or a prescribed qdd), WM_ERANGE. */
#define WM_MB_FD_WORK_LEN(nq) (2u * WM_CAST(size_t, nq) * WM_CAST(size_t, nq) + 3u * WM_CAST(size_t, nq))
WM_API wm_status wm_mb_forward_dynamics(const wm_mb_t *m, const wm_mb_base_motion *base,
                                        const wm_mb_frame *kin, const wm_real *Q,
                                        const int *prescribed, wm_real *qdd, wm_real *Q_out,
                                        wm_real *work);
/* Relative joint angles (body angle minus its parent's; the base's angle for a root body, 0 for
   a fixed base) from absolute ones, and back. base_angle is the base's angle. */
WM_API void wm_mb_relative(const wm_mb_t *m, wm_real base_angle, const wm_real *absolute,
                           wm_real *relative);
WM_API void wm_mb_absolute(const wm_mb_t *m, wm_real base_angle, const wm_real *relative,
                           wm_real *absolute);

/* ---------------------------------------------------------------------------------------------
   Springs (tension-positive: f > 0 when stretched, see CONVENTIONS)
   ------------------------------------------------------------------------------------------- */
typedef enum wm_spring_mode {
    WM_SPRING_BIDIRECTIONAL = 0,   /* pushes and pulls */
    WM_SPRING_TENSION_ONLY = 1,    /* a cable: f = max(0, linear law) */
    WM_SPRING_COMPRESSION_ONLY = 2 /* a bumper: f = min(0, linear law) */
} wm_spring_mode;

typedef struct wm_spring_t {
    wm_real k;        /* stiffness, N/m (N m/rad for torsion), >= 0 */
    wm_real x0;       /* free length, m (rad) */
    wm_real preload;  /* force at the free length, N (N m); tension-positive */
    wm_spring_mode mode;
} wm_spring_t;

/* Bidirectional, k = 0, no preload, free length 0: the neutral spring, to fill in. */
WM_API wm_spring_t wm_spring_default(void);
WM_API wm_status wm_spring_check(const wm_spring_t *p);
/* f = preload + k (x - x0), then cut to the sign the mode allows (Hooke). */
WM_API wm_force wm_spring_linear(const wm_spring_t *p, wm_real x);
/* Torsion spring: tau = k (q - q0), bidirectional, no preload (Hooke). */
WM_API wm_force wm_spring_torsional(wm_real k, wm_real q0, wm_real q);

/* Multi-stage progressive spring (Unal sec III-B, the WalkMECH coupling element C2).
   Stage 0 acts from the start with stiffness k[0] about the free length x0; stage i >= 1
   adds k[i] beyond its threshold s[i] (s[1] < s[2] < ...); below s[0] (Unal: x < 0) the
   stiffness is k_low. s[0] is the lower threshold. */
#define WM_PROGRESSIVE_MAX_STAGES 4
typedef struct wm_progressive_t {
    int n_stages;                          /* 1 .. WM_PROGRESSIVE_MAX_STAGES */
    wm_real x0;                            /* free ("zero") length, m */
    wm_real k_low;                         /* stiffness below s[0], N/m (Unal k0) */
    wm_real k[WM_PROGRESSIVE_MAX_STAGES];  /* stage stiffnesses, N/m (Unal k1, k2, k3), >= 0 */
    wm_real s[WM_PROGRESSIVE_MAX_STAGES];  /* thresholds, m: s[0] lower bound (Unal 0), then
                                              the engagement points of stages 1.. (Unal s1, s2) */
} wm_progressive_t;

/* Unal sec III-B's C2 as printed: k0 5, k1 10, k2 20, k3 40 kN/m, thresholds 0, 10, 20 mm,
   zero length 0. */
WM_API wm_progressive_t wm_progressive_default(void);
WM_API wm_status wm_progressive_check(const wm_progressive_t *p);
/* As printed in Unal sec III-B: in the band s[j] < x <= s[j+1] the force is
   (k[0] + ... + k[j]) (x - x0); below s[0] it is k_low (x - x0). It jumps at every threshold
   unless x0 lies there (reading 1): kept to reproduce the paper's model. */
WM_API wm_force wm_spring_progressive_printed(const wm_progressive_t *p, wm_real x);
/* Continuous reading (reading 1): each stage engages from its own threshold,
   f = k[0] (x - x0) + sum_{i>=1} k[i] (x - s[i])+ + (k_low - k[0]) min(x - s[0], 0).
   Equal to the printed law in its first band; continuous everywhere. */
WM_API wm_force wm_spring_progressive(const wm_progressive_t *p, wm_real x);

/* ---------------------------------------------------------------------------------------------
   Dampers (tension-positive: f > 0 resists lengthening)
   ------------------------------------------------------------------------------------------- */
/* f = c v (viscous). */
WM_API wm_force wm_damper_linear(wm_real c, wm_real v);
/* f = c_ext v while lengthening (v > 0), c_comp v while shortening. */
WM_API wm_force wm_damper_asymmetric(wm_real c_comp, wm_real c_ext, wm_real v);

/* Smooth sign used by every Coulomb-type law: sgn_eps(v) = v / sqrt(v^2 + v_eps^2).
   |sgn_eps| < 1; it reaches 0.707 at |v| = v_eps and 0.995 at 10 v_eps; slope 1/v_eps at 0.
   A square root, no exponential: cheap on a Cortex-M4F (hardware VSQRT). v_eps > 0. */
WM_API wm_real wm_sign_smooth(wm_real v, wm_real v_eps, wm_real *d_dv);
/* The narrowest width a check admits for a parameter struct's regularisation (m/s, rad/s):
   the slope 1/v_eps at 0 stays finite in float (1e12) times any force of physical size, and
   a zero force times it stays 0 (a denormal width would give Inf, and 0 Inf = NaN). */
#define WM_WIDTH_MIN WM_R(1e-12)

/* Coulomb + viscous damping, Timmers Table B-1: c(v) = a / |v| + b, that is
   f = a sgn(v) + b v, with its own (a, b) for compression (v < 0) and extension (v > 0).
   sgn is regularised over v_eps (wm_sign_smooth). A negative b (the 3R60 swing element,
   link 8) makes the force fall with speed and reverse above |v| = a / |b|: the law as printed
   then injects energy (reading 3). passive_clamp != 0 sets f = 0 wherever f v < 0. */
typedef struct wm_coulomb_viscous_t {
    wm_real a_comp;   /* Coulomb level in compression, N, >= 0 */
    wm_real b_comp;   /* viscous coefficient in compression, N s/m (may be negative) */
    wm_real a_ext;    /* Coulomb level in extension, N, >= 0 */
    wm_real b_ext;    /* viscous coefficient in extension, N s/m (may be negative) */
    wm_real v_eps;    /* sign regularisation width, m/s, >= WM_WIDTH_MIN */
    int passive_clamp; /* 0: as printed; non-zero: never inject energy */
} wm_coulomb_viscous_t;

/* No force (a = b = 0, to fill in), v_eps 1e-5 m/s (the 3R60 elements' width, our choice),
   as printed (no clamp). */
WM_API wm_coulomb_viscous_t wm_coulomb_viscous_default(void);
WM_API wm_status wm_coulomb_viscous_check(const wm_coulomb_viscous_t *p);
WM_API wm_force wm_damper_coulomb_viscous(const wm_coulomb_viscous_t *p, wm_real v);

/* ---------------------------------------------------------------------------------------------
   Friction (tension-positive: f has the sign of v and resists it; the force on the body is -f)
   ------------------------------------------------------------------------------------------- */
/* Regularised Coulomb friction f = f_c sgn_eps(v) (see wm_sign_smooth). */
WM_API wm_force wm_friction_coulomb(wm_real f_c, wm_real v_eps, wm_real v);
/* Viscous friction f = c v: the linear damper under its friction name. */
WM_API wm_force wm_friction_viscous(wm_real c, wm_real v);

/* Stribeck friction (Armstrong-Helouvry 1991; Olsson et al. 1998, Eur. J. Control 4):
   f = (f_c + (f_s - f_c) exp(-(v/v_s)^2)) sgn_eps(v) + c v. */
typedef struct wm_stribeck_t {
    wm_real f_c;      /* Coulomb (kinetic) level, N, >= 0 */
    wm_real f_s;      /* static (breakaway) level, N, >= f_c */
    wm_real v_s;      /* Stribeck velocity, m/s, > 0 */
    wm_real c;        /* viscous coefficient, N s/m, >= 0 */
    wm_real v_eps;    /* sign regularisation width, m/s, >= WM_WIDTH_MIN */
} wm_stribeck_t;

/* No force (f_c = f_s = c = 0, to fill in); v_s 0.01 m/s and v_eps 1e-4 m/s are OUR
   ASSUMPTIONS (Stribeck velocities of lubricated contacts run 1e-3 .. 1e-2 m/s). */
WM_API wm_stribeck_t wm_stribeck_default(void);
WM_API wm_status wm_stribeck_check(const wm_stribeck_t *p);
WM_API wm_force wm_friction_stribeck(const wm_stribeck_t *p, wm_real v);

/* Stick/slip (stiction) friction as a pure step function, the switching model of Karnopp
   (1985, ASME J. Dyn. Sys. Meas. Control 107) as Simulink's and Toronto MHSc's stiction actuator
   use it: the mode lives in a caller-owned state.
     STICK: the friction balances the applied force, f = f_applied, while |f_applied| <=
            f_static; beyond it the joint breaks away: SLIP with f = f_kinetic sgn(f_applied).
     SLIP:  f = f_kinetic sgn(v) + c v. When the velocity reaches the stick window
            (|v| <= v_stick, or its sign changed since the last step) and |f_applied| <=
            f_static, the joint sticks.
   f_applied is the net force the rest of the model applies to the joint in the +v sense
   (without this friction). In STICK the caller holds the joint (v = 0, no acceleration);
   df_dv is c in SLIP and 0 in STICK, df_dx is 0. */
typedef enum wm_stiction_mode { WM_SLIP = 0, WM_STICK = 1 } wm_stiction_mode;

typedef struct wm_stiction_t {
    wm_real f_static;   /* breakaway force, N (N m), >= f_kinetic */
    wm_real f_kinetic;  /* Coulomb level while slipping, N (N m), >= 0 */
    wm_real c;          /* viscous coefficient while slipping, N s/m, >= 0 */
    wm_real v_stick;    /* stick window, m/s (rad/s), >= 0 */
} wm_stiction_t;

typedef struct wm_stiction_state {
    wm_stiction_mode mode;
    wm_real v_prev;     /* velocity at the previous step (for the sign-change test) */
} wm_stiction_state;

/* The All-Terrain knee's uniform friction (OUR ILLUSTRATIVE CHOICE, Toronto MHSc prints none):
   0.25 N m static, 0.2 N m kinetic, no viscous part, stick window 1e-3 rad/s. */
WM_API wm_stiction_t wm_stiction_default(void);
WM_API wm_status wm_stiction_check(const wm_stiction_t *p);
/* Updates *st and returns the friction; st is in/out, nothing else is touched. */
WM_API wm_force wm_friction_stiction(const wm_stiction_t *p, wm_stiction_state *st, wm_real v,
                                     wm_real f_applied);

/* Fourier series in an angle or a time, Toronto MHSc sec 5.2.2 (the variable-friction profile of
   the All-Terrain knee) and sec 6 (hip paths), in Matlab's fourierN form:
     f(q) = a0 + sum_{k=1..n} (a[k-1] cos(k w q) + b[k-1] sin(k w q)).
   Evaluated with one sine and one cosine and the angle-addition recurrence. */
#define WM_FOURIER_MAX_TERMS 8
typedef struct wm_fourier_t {
    int n;                              /* harmonics, 0 .. WM_FOURIER_MAX_TERMS */
    wm_real a0;                         /* constant term */
    wm_real w;                          /* fundamental frequency, rad per unit of q */
    wm_real a[WM_FOURIER_MAX_TERMS];    /* cosine coefficients */
    wm_real b[WM_FOURIER_MAX_TERMS];    /* sine coefficients */
} wm_fourier_t;

/* The zero series: n = 0, a0 = 0, w = 1, every coefficient 0. */
WM_API wm_fourier_t wm_fourier_default(void);
WM_API wm_status wm_fourier_check(const wm_fourier_t *p);
/* Returns f(q); *d1 = f'(q) and *d2 = f''(q) when not NULL. */
WM_API wm_real wm_fourier_eval(const wm_fourier_t *p, wm_real q, wm_real *d1, wm_real *d2);
/* The series shifted by dq: g(q) = f(q + dq) (each harmonic's phase moved; the same n and w).
   A non-finite dq gives f unchanged. */
WM_API wm_fourier_t wm_fourier_shift(const wm_fourier_t *p, wm_real dq);
/* The profile as a law of angle: f = f(q), df_dx = f'(q), df_dv = 0. */
WM_API wm_force wm_friction_fourier(const wm_fourier_t *p, wm_real q);
/* Fourier series of n_terms harmonics fitted to n uniform samples y[0..n-1] spanning one period
   (sample i at time i * period / n; the sample at one full period is not repeated). For such
   samples the discrete Fourier sums are the least-squares fit (Toronto MHSc fits hip paths with a
   Fourier series). Needs n > 2 n_terms. The result is in time: w = 2 pi / period. */
WM_API wm_status wm_fourier_fit(const wm_real *y, int n, wm_real period, int n_terms,
                                wm_fourier_t *out);

/* ---------------------------------------------------------------------------------------------
   Contact (normal force >= 0 out of the ground; d > 0 penetration, d' > 0 going deeper)
   ------------------------------------------------------------------------------------------- */
/* Hunt & Crossley (1975, ASME J. Appl. Mech. 42): f = k d^n + lambda d^n d', zero when
   separated (d <= 0) and never negative (a fast separation cannot pull). df_dx is with
   respect to d, df_dv with respect to d'. */
typedef struct wm_hunt_crossley_t {
    wm_real k;        /* stiffness, N/m^n, >= 0 */
    wm_real n;        /* exponent, >= 1 (1.5 for Hertzian contact) */
    wm_real lambda;   /* damping, N s/m^(n+1), >= 0; Hunt-Crossley's alpha (s/m) is
                         lambda / (1.5 k), and Lankarani & Nikravesh (1990) give
                         lambda = 3 k (1 - e^2) / (4 v_impact) for a restitution e */
} wm_hunt_crossley_t;

/* The WalkMECH leg's ground (OUR ASSUMPTION): k = 2e6 N/m^1.5, n = 1.5 (Hertz), lambda =
   2e6 N s/m^2.5 (Lankarani-Nikravesh: a restitution of about 0.5 at 0.6 m/s). */
WM_API wm_hunt_crossley_t wm_hunt_crossley_default(void);
WM_API wm_status wm_hunt_crossley_check(const wm_hunt_crossley_t *p);
WM_API wm_force wm_contact_hunt_crossley(const wm_hunt_crossley_t *p, wm_real d, wm_real d_dot);

/* Regularised Coulomb tangential friction of a contact: f_t = -mu f_n sgn_eps(v_t), the
   force on the body along the ground (opposes the slip velocity v_t). df_dx is with respect
   to f_n, df_dv with respect to v_t. */
WM_API wm_force wm_contact_friction(wm_real mu, wm_real v_eps, wm_real f_n, wm_real v_t);
/* A flat-ground contact's force F = (f_t, f_n) on the body and its partials with respect to
   the contact point's position and velocity (2 x 2 row-major, world x, z; for
   wm_mb_point_force_jacobian), from the laws' own: `normal` of the penetration d = ground_z -
   p.z and its rate -v.z (wm_contact_hunt_crossley's output), `friction` of v_t = v.x and f_n
   (wm_contact_friction's). The chain rule: dF_z/dp_z = -normal.df_dx, dF_z/dv_z =
   -normal.df_dv, dF_x/dv_x = friction.df_dv, and f_t follows f_n through friction.df_dx. */
WM_API wm_vec2 wm_contact_force_partials(wm_force normal, wm_force friction, wm_real *dF_dp,
                                         wm_real *dF_dv);

/* Sagittal circle-on-ground geometry of Unal eqs 1-10: a heel or toe profile is a circle
   of radius r whose centre sits r along the local +z axis of an attachment point fixed in a
   body (eq 2). Given the body's reference point, angle and velocities, it returns the contact
   point (the circle's point closest to flat ground at height ground_z, eqs 3-7), the
   penetration, and the velocity of the body's material point there. For flat ground the
   normalisation of eq 5 is exact; its epsilon only guards a zero normal and is not needed. */
typedef struct wm_circle_t {
    wm_vec2 attach;   /* attachment point in the body frame, m (Unal: H_heel in H_p2) */
    wm_real r;        /* radius, m, > 0 */
} wm_circle_t;

typedef struct wm_circle_contact {
    wm_vec2 center;   /* circle centre, world frame, m */
    wm_vec2 point;    /* contact point on the circle, world frame, m */
    wm_real d;        /* penetration ground_z - point.z, m (> 0 inside the ground) */
    wm_real d_dot;    /* rate of penetration, m/s (-v_point.z) */
    wm_vec2 v_point;  /* velocity of the body's material point at the contact point, m/s */
    wm_real dz;       /* Unal eq 10: point.z - ground_z = -d */
} wm_circle_contact;

/* The WalkMECH foot's heel (OUR ASSUMPTION): r = 2 cm, attached 5 cm behind and 8 cm below the
   ankle. */
WM_API wm_circle_t wm_circle_default(void);
WM_API wm_status wm_circle_check(const wm_circle_t *c);
/* origin, theta: the body frame's position (m) and angle (rad, counter-clockwise);
   v, omega: its velocity (m/s) and angular velocity (rad/s). */
WM_API wm_circle_contact wm_contact_circle(const wm_circle_t *c, wm_vec2 origin, wm_real theta,
                                           wm_vec2 v, wm_real omega, wm_real ground_z);

/* WalkMECH's normal law as printed, Unal eq 11, in the paper's variables: dz = the
   contact point's height over the ground (eq 10, negative in contact) and vz = the heel's
   vertical velocity (eq 9, z up):
     f = -k dz + l vz  if vz >= 0,   f = -k dz  if vz < 0,   f = 0 if f < 0 or dz >= 0.
   Read with z up, the damping acts while the heel rises (restitution) and adds force then, so
   the law as printed can inject energy (reading 2); wm_contact_hunt_crossley is the
   standard alternative. df_dx is with respect to dz, df_dv with respect to vz. */
WM_API wm_force wm_contact_walkmech_normal(wm_real k, wm_real l, wm_real dz, wm_real vz);
/* Unal eq 12 tangential force as printed: f_t = mu vx dz in contact (dz < 0), else 0:
   a viscous drag proportional to the penetration (opposes vx for mu > 0). df_dx is with
   respect to dz, df_dv with respect to vx. */
WM_API wm_force wm_contact_walkmech_friction(wm_real mu, wm_real dz, wm_real vx);

/* ---------------------------------------------------------------------------------------------
   PD torque law (Toronto MHSc eq 4): tau = K (q_ref - q) + C (q_ref' - q'), the ideal torque
   generator that tracks reference kinematics; optional symmetric saturation.
   ------------------------------------------------------------------------------------------- */
typedef struct wm_pd_t {
    wm_real kp;       /* K, N m/rad, >= 0 */
    wm_real kd;       /* C, N m s/rad, >= 0 */
    wm_real tau_max;  /* |tau| limit, N m, > 0; 0 means no limit */
} wm_pd_t;

/* The WalkMECH leg's hip tracking (OUR ASSUMPTION): K = 600 N m/rad, C = 40 N m s/rad, no
   saturation. */
WM_API wm_pd_t wm_pd_default(void);
WM_API wm_status wm_pd_check(const wm_pd_t *p);
/* The torque applied to the joint (drives q towards q_ref); df_dx = d tau/d q,
   df_dv = d tau/d q' (zero while saturated). */
WM_API wm_force wm_pd_torque(const wm_pd_t *p, wm_real q_ref, wm_real qd_ref, wm_real q,
                             wm_real qd);

/* ---------------------------------------------------------------------------------------------
   Actuators: a DC motor, a gearbox, a ballscrew, a PI law and a position-velocity-current
   servo cascade (Haider sec 5: the platform's thigh turns through a gearbox and its hip
   rides a ballscrew carriage, each driven by a rotary motor through "a motor circuit model";
   the paper prints none of their equations, so these are the standard ones: the
   armature-controlled DC motor and the cascade of motion control, as in Franklin, Powell &
   Emami-Naeini, Feedback Control of Dynamic Systems).
   ------------------------------------------------------------------------------------------- */
/* The armature-controlled DC motor:
     L di/dt = v - R i - ke omega                 (the armature circuit)
     tau = kt i - (b omega + tau_c sgn_eps(omega)) (the shaft torque before the rotor's inertia)
   with the terminal voltage limited to +-v_supply. In SI units ke and kt are one constant
   (V s/rad = N m/A); the energy books (v i = R i^2 + d(L i^2 / 2)/dt + tau omega + friction
   power) close exactly when they are equal. */
typedef struct wm_dc_motor_t {
    wm_real resistance;     /* terminal resistance R, ohm, > 0 */
    wm_real inductance;     /* terminal inductance L, H, >= 1e-9 (1 nH, below any winding:
                               di/dt = (v - R i - ke omega) / L stays finite in float) */
    wm_real ke;             /* back-EMF constant, V s/rad, > 0 */
    wm_real kt;             /* torque constant, N m/A, > 0 */
    wm_real rotor_inertia;  /* kg m^2, >= 0 (the caller adds it to the load, times ratio^2) */
    wm_real viscous;        /* bearing and brush viscous friction b, N m s/rad, >= 0 */
    wm_real coulomb;        /* brush friction tau_c, N m, >= 0 */
    wm_real speed_eps;      /* regularisation width of the friction's sign, rad/s, >= WM_WIDTH_MIN */
    wm_real v_supply;       /* the largest |terminal voltage|, V, > 0 */
} wm_dc_motor_t;

/* One evaluation of the motor at terminal voltage v, current i and shaft speed omega. */
typedef struct wm_dc_motor_out {
    wm_real voltage;        /* v after the supply limit, V */
    wm_real di_dt;          /* A/s */
    wm_real ddi_di, ddi_domega, ddi_dv; /* its partials (ddi_dv = 0 where the supply limits) */
    wm_real torque;         /* kt i - friction, N m */
    wm_real dtorque_di, dtorque_domega;
    wm_real p_electric;     /* v i, W */
    wm_real p_copper;       /* R i^2 */
    wm_real p_friction;     /* friction torque times omega, >= 0 */
    wm_real p_shaft;        /* torque omega */
} wm_dc_motor_out;

/* maxon RE 40 (40 mm, graphite brushes, 150 W) with its 48 V winding, from the maxon
   catalogue's datasheet: R = 1.13 ohm, L = 0.33 mH, kt = 60.3 mN m/A, rotor 137 g cm^2,
   supply 48 V (printed); ke = kt (derived: one constant in SI; the printed speed constant,
   158 rpm/V, gives 60.4 mV s/rad); the brush friction tau_c = kt times the printed no-load
   current 68.6 mA = 4.14 mN m, no viscous part (derived: our split of the no-load loss);
   speed_eps = 1 rad/s (our choice). */
WM_API wm_dc_motor_t wm_dc_motor_default(void);
WM_API wm_status wm_dc_motor_check(const wm_dc_motor_t *m);
WM_API wm_dc_motor_out wm_dc_motor_eval(const wm_dc_motor_t *m, wm_real v, wm_real i,
                                        wm_real omega);

/* A gearbox of ratio N (motor turns per output turn) whose efficiency depends on which way the
   power flows: tau_out = N eta_f tau_in while the motor drives the load (tau_in and omega_out
   of one sign), N tau_in / eta_b while the load drives the motor, blended smoothly over
   |omega_out| < speed_eps (wm_sign_smooth) so the law has no jump where the load reverses.
   An optional backlash: a play of `backlash` rad at the output, outside which the gear's
   compliance (stiffness, damping) carries the torque; a model that keeps the motor-side angle
   as its own coordinate uses wm_gear_backlash_torque between the two sides.
   The checks bound a transmission's ratio (the ballscrew's 2 pi / lead too) and efficiencies
   so that the law and its inverse stay finite: ratio / eta_b and 1 / (ratio eta_f)^2 (the
   inverse's speed partial) are representable in float, and no 0 / 0 or Inf - Inf arises. */
#define WM_TRANSMISSION_RATIO_MIN WM_R(1e-6)
#define WM_TRANSMISSION_RATIO_MAX WM_R(1e6)
#define WM_EFFICIENCY_MIN WM_R(1e-3)
typedef struct wm_gear_t {
    wm_real ratio;          /* N, 1e-6 .. 1e6 (WM_TRANSMISSION_RATIO_MIN, _MAX) */
    wm_real eff_forward;    /* eta_f, the motor driving, [WM_EFFICIENCY_MIN, 1] */
    wm_real eff_backward;   /* eta_b, the load driving, [WM_EFFICIENCY_MIN, 1] */
    wm_real speed_eps;      /* output speed width of the direction blend, rad/s, >= WM_WIDTH_MIN */
    wm_real backlash;       /* total play at the output, rad, >= 0 (0: none) */
    wm_real stiffness;      /* torsional stiffness outside the play, N m/rad, >= 0 */
    wm_real damping;        /* torsional damping outside the play, N m s/rad, >= 0 */
} wm_gear_t;

/* A three-stage planetary gearhead of ratio 160 (OUR ASSUMPTION for the platform's thigh
   drive: the 150 N m a stance load asks at the hip from the RE 40's 1.2 N m); eta_f = 0.70
   (the figure catalogues print for three stages), eta_b = 0.60 (our assumption: catalogues
   print no backward value), speed_eps 0.01 rad/s (our choice), no backlash; stiffness
   2e4 N m/rad and damping 20 N m s/rad for a user who sets a play (our assumption). */
WM_API wm_gear_t wm_gear_default(void);
WM_API wm_status wm_gear_check(const wm_gear_t *g);
/* tau_out from the input (motor) torque at output speed omega_out; df_dx = d tau_out /
   d tau_in, df_dv = d tau_out / d omega_out. */
WM_API wm_force wm_gear_output_torque(const wm_gear_t *g, wm_real tau_in, wm_real omega_out);
/* The inverse: the input torque that gives tau_out (inverse dynamics, a feed-forward);
   df_dx = d tau_in / d tau_out, df_dv = d tau_in / d omega_out. */
WM_API wm_force wm_gear_input_torque(const wm_gear_t *g, wm_real tau_out, wm_real omega_out);
/* The torque through the play at twist = theta_in / N - theta_out (rad at the output) and its
   rate: 0 inside |twist| <= backlash / 2, stiffness (twist -+ backlash / 2) + damping rate
   outside (tension-positive: it drives the output when > 0). df_dx, df_dv its partials. */
WM_API wm_force wm_gear_backlash_torque(const wm_gear_t *g, wm_real twist, wm_real twist_rate);

/* A ballscrew: a screw of lead p (m per turn) driving a carriage, F = (2 pi / p) eta tau with
   the direction-dependent efficiency of the gearbox (eta_f driving, 1 / eta_b back-driven,
   blended over |v| < speed_eps). The screw's inertia reflects to the carriage as
   screw_inertia (2 pi / p)^2 (with the motor's rotor inertia, if coupled directly). */
typedef struct wm_ballscrew_t {
    wm_real lead;           /* m per screw turn, with 2 pi / lead within the transmission
                               ratio's bounds: 6.3e-6 .. 6.3e6 m */
    wm_real eff_forward;    /* the screw driving, [WM_EFFICIENCY_MIN, 1] */
    wm_real eff_backward;   /* the load back-driving, [WM_EFFICIENCY_MIN, 1] */
    wm_real speed_eps;      /* carriage speed width of the direction blend, m/s, >= WM_WIDTH_MIN */
    wm_real screw_inertia;  /* kg m^2, >= 0 */
    wm_real carriage_mass;  /* kg, >= 0 */
} wm_ballscrew_t;

/* A rolled ballscrew of 16 mm diameter and 5 mm lead (the common SFU1605 class), 0.5 m long:
   screw inertia 2.5e-5 kg m^2 (derived: a solid steel rod, 7850 kg/m^3); eta_f = 0.90 and
   eta_b = 0.80 (typical catalogue values for rolled ballscrews, our assumption); carriage
   8 kg (our assumption: the slide with the thigh motor and gearhead); speed_eps 1 mm/s
   (our choice). */
WM_API wm_ballscrew_t wm_ballscrew_default(void);
WM_API wm_status wm_ballscrew_check(const wm_ballscrew_t *b);
/* Screw radians per metre of carriage travel, 2 pi / lead (the ballscrew's ratio). */
WM_API wm_real wm_ballscrew_ratio(const wm_ballscrew_t *b);
/* The carriage force from the screw torque at carriage speed v; df_dx = dF/dtau, df_dv = dF/dv. */
WM_API wm_force wm_ballscrew_force(const wm_ballscrew_t *b, wm_real tau_screw, wm_real v);
/* The inverse: the screw torque for a carriage force (df_dx = dtau/dF, df_dv = dtau/dv). */
WM_API wm_force wm_ballscrew_torque(const wm_ballscrew_t *b, wm_real force, wm_real v);

/* A PI law with output limit and conditional integration (no wind-up):
     u = clamp(ff + kp e + ki integral, -limit, limit)     (limit 0: none)
   the integral of e holds while u is saturated and e would push it further. */
typedef struct wm_pi_t {
    wm_real kp;             /* >= 0 */
    wm_real ki;             /* >= 0, per second */
    wm_real limit;          /* |u| limit, > 0; 0 means no limit */
} wm_pi_t;
typedef struct wm_pi_state {
    wm_real integral;       /* of the error */
} wm_pi_state;

/* kp = 1, ki = 0, no limit (a proportional unit gain, to fill in). */
WM_API wm_pi_t wm_pi_default(void);
WM_API wm_status wm_pi_check(const wm_pi_t *p);
WM_API wm_real wm_pi_output(const wm_pi_t *p, const wm_pi_state *s, wm_real error, wm_real ff);
/* d(integral)/dt for the continuous form: the error, or 0 while winding up. */
WM_API wm_real wm_pi_integrand(const wm_pi_t *p, const wm_pi_state *s, wm_real error,
                               wm_real ff);
/* The discrete form for a control loop: the output for this sample, then the integral
   advanced by dt (forward Euler). A non-finite input returns 0 and leaves the integral as it
   was; a non-finite stored integral restarts from 0. */
WM_API wm_real wm_pi_step(const wm_pi_t *p, wm_pi_state *s, wm_real error, wm_real ff,
                          wm_real dt);

/* A position-velocity-current cascade for one axis of a DC motor drive (q: the load's
   coordinate, rad or m):
     qd_ref' = qd_ref + kp_position (q_ref - q)               position: P with feed-forward
     i_ref   = velocity PI of (qd_ref' - qd) + i_ff            limited to the drive's current
     v       = current PI of (i_ref - i) + ke ratio qd          limited to the supply voltage
   i_ff is the current a model's inverse dynamics asks (Haider eq 15's torque through the
   transmission, divided by the torque per ampere): the feed-forward that leaves the loops
   only the model's error to correct. ratio converts the load's speed to the motor's (the gear
   ratio, or wm_ballscrew_ratio times the screw's gear): the back-EMF feed-forward. */
typedef struct wm_servo_t {
    wm_real kp_position;    /* 1/s, >= 0 */
    wm_pi_t velocity;       /* A per unit of speed; limit: the drive's current limit, A */
    wm_pi_t current;        /* V per A; limit: the supply voltage, V */
    wm_real ke_ratio;       /* V per unit of load speed: ke times ratio (0: no feed-forward) */
} wm_servo_t;
typedef struct wm_servo_state {
    wm_pi_state velocity, current;
} wm_servo_state;
/* The reference and the measurements of one sample. */
typedef struct wm_servo_in {
    wm_real q_ref, qd_ref;  /* the target and its rate */
    wm_real i_ff;           /* current feed-forward, A (0: none) */
    wm_real q, qd, i;       /* measured position, speed and motor current */
} wm_servo_in;
typedef struct wm_servo_out {
    wm_real qd_target;      /* the velocity loop's reference */
    wm_real i_ref;          /* the current loop's reference, A (limited) */
    wm_real voltage;        /* the drive's output, V (limited) */
    wm_real d_velocity_integral, d_current_integral; /* the continuous form's integrands */
} wm_servo_out;

/* The cascade tuned to bandwidths (rad/s) bw_current > bw_velocity > bw_position > 0 (each at
   least 3 times the next; WM_EDOMAIN otherwise) for motor m driving a load of inertia
   `inertia` (load units, the rotor's reflected inertia included) with `torque_per_amp` (load
   torque or force per ampere: kt ratio eta) and `ratio`, current limit i_max (A, > 0):
     current PI  kp = L bw_current, ki = R bw_current   (cancels the armature's pole: with the
                 back-EMF fed forward the loop is bw_current / (s + bw_current))
     velocity PI kp = inertia bw_velocity / torque_per_amp, ki = kp bw_velocity / 5 (the zero a
                 fifth of the crossover: holds a steady load, little overshoot)
     position    kp_position = bw_position
   (the standard cascade rules; the factor 5 is our choice). */
WM_API wm_status wm_servo_design(const wm_dc_motor_t *m, wm_real ratio, wm_real torque_per_amp,
                                 wm_real inertia, wm_real bw_current, wm_real bw_velocity,
                                 wm_real bw_position, wm_real i_max, wm_servo_t *out);
WM_API wm_status wm_servo_check(const wm_servo_t *c);
/* The cascade's outputs for the present state (the continuous form: its integrands are in the
   output). */
WM_API wm_servo_out wm_servo_eval(const wm_servo_t *c, const wm_servo_state *s,
                                  const wm_servo_in *in);
/* The discrete form: the outputs of this sample, then both integrals advanced by dt. A
   non-finite input gives 0 V and leaves the state alone. */
WM_API wm_servo_out wm_servo_step(const wm_servo_t *c, wm_servo_state *s, const wm_servo_in *in,
                                  wm_real dt);


/* ---------------------------------------------------------------------------------------------
   WalkMECH device elements (Unal sec III; reading 1, 2, 10)

   The paper prints the laws but no number: every default below is OUR ASSUMPTION, chosen to be
   plausible for an adult leg. Coordinates: x_C2 is the telescope extension of C2 (joint 4,
   m; > 0 stretched), x_C3 the ankle spring's deflection (joint 7, m; > 0 with the ankle
   dorsiflexed), the slider position u runs along the foot (m, + towards the toe), the ankle
   angle is dorsiflexion-positive and the knee angle flexion-positive (rad).
   ------------------------------------------------------------------------------------------- */
typedef struct wm_walkmech_t {
    wm_progressive_t c2;         /* coupling spring C2 (joint 3 to the slider): k0..k3, s1, s2 */
    int c2_printed;              /* 1: the printed piecewise law; 0: the continuous law */
    wm_real c3_k, c3_x0;         /* ankle spring C3: k4 (N/m) and zero length (m) */
    wm_real c3_lever;            /* C3 deflection per rad of dorsiflexion, m, > 0 */
    wm_real cl_k;                /* linkage CL stiffness, N m/rad (of ankle deflection) */
    wm_real cl_ratio;            /* ankle plantarflexion per rad of knee flexion it enforces */
    int cl_by_clock;             /* 0: engaged by the device's own state (heel-off to toe-off, the
                                    prototype's design, wm_walkmech_cl_trigger); 1: by the stride
                                    clock's window [cl_on, cl_off) (the paper's "around 44-60 %") */
    wm_real cl_on, cl_off;       /* the clock's window, stride fraction (0.44, 0.60); 0 <= on < off <= 1 */
    wm_real slider_back_outer, slider_back_inner;   /* m; back (heel) bounds */
    wm_real slider_front_inner, slider_front_outer; /* m; front bounds */
    wm_real release_ankle;       /* phi_release_ankle, rad */
    wm_circle_t heel, toe;       /* contact circles in the foot frame (origin at the ankle) */
    int contact_printed;         /* 1: eqs 11-12 as printed; 0: Hunt-Crossley + Coulomb */
    wm_real ground_k, ground_l, ground_mu;   /* eqs 11-12: N/m, N s/m, N s/m^2, all >= 0 */
    wm_hunt_crossley_t ground_hc;            /* the standard alternative */
    wm_real ground_mu_coulomb, ground_v_eps; /* its regularised Coulomb friction (v_eps >= WM_WIDTH_MIN) */
} wm_walkmech_t;

WM_API wm_walkmech_t wm_walkmech_default(void);
WM_API wm_status wm_walkmech_check(const wm_walkmech_t *p);

/* C2 (Unal sec III-B): the progressive law, printed or continuous as p->c2_printed says. */
WM_API wm_force wm_walkmech_c2(const wm_walkmech_t *p, wm_real x);
/* Energy stored in C2 by the continuous law at extension x (J): its integral from x0. */
WM_API wm_real wm_walkmech_c2_energy(const wm_walkmech_t *p, wm_real x);
/* C3 (sec III-B): F = k4 (x - x0) for x > 0, else 0 (printed); energy (J) in *energy. */
WM_API wm_force wm_walkmech_c3(const wm_walkmech_t *p, wm_real x, wm_real *energy);

/* CL (sec III-C): a conditional spring between knee and ankle, engaged between heel-off and
   toe-off. While engaged its deflection is
     delta = ratio (knee - knee_ref) + (ankle - ankle_ref)
   (knee flexion beyond the ankle's plantarflexion loads it; the references are latched at
   engagement): the ankle gets a plantarflexing torque k delta and the knee -ratio k delta. */
typedef struct wm_walkmech_cl_state {
    int engaged;
    wm_real knee_ref, ankle_ref; /* rad, latched at engagement */
    int armed;                   /* the heel has landed since the last release (the trigger's memory) */
} wm_walkmech_cl_state;

/* 1 while the stride phase (0..1, 0 = heel strike of this leg) is inside [cl_on, cl_off). */
WM_API int wm_walkmech_cl_window(const wm_walkmech_t *p, wm_real phase);
/* The linkage's trigger by the device's own state (sec III-C: "activated between heel-off and
   toe-off ... as it is designed on the prototype"): whether it should be engaged, from the
   heel's and the toe's contact (nonzero: on the ground) and the ankle's dorsiflexion (rad). A
   heel on the ground arms it; an armed foot engages at heel-off, when the heel has left the
   ground, the toe is on it and the ankle is dorsiflexed (ankle > 0: C3 loaded by the roll-over,
   which tells late stance's heel-off from a heel that bounces at loading, OUR READING); an
   engaged linkage holds while the toe is on the ground and releases at toe-off, which disarms
   it (a toe that scuffs in swing cannot engage it). Updates s->armed; pass the result to
   wm_walkmech_cl_set. */
WM_API int wm_walkmech_cl_trigger(wm_walkmech_cl_state *s, int heel_on, int toe_on, wm_real ankle);
/* Engages (latching the references) or releases the linkage; returns the energy released by a
   release (J, 0 otherwise), which the mechanism loses. */
WM_API wm_real wm_walkmech_cl_set(const wm_walkmech_t *p, wm_walkmech_cl_state *s, int engage,
                                  wm_real knee, wm_real ankle);
/* Torques (knee-flexion and ankle-DORSIFLEXION sense, N m) and the stored energy (J). */
WM_API wm_real wm_walkmech_cl_torques(const wm_walkmech_t *p, const wm_walkmech_cl_state *s,
                                      wm_real knee, wm_real ankle, wm_real *tau_knee,
                                      wm_real *tau_ankle);

/* Slider of joint 5 (sec III-D). The outer bounds are the ends of its travel (always valid);
   each inner bound holds the slider at its end: the front one (a detent) while the ankle angle
   is below the release angle, the back one (the groove) while the coupling is pulling. Read as
   latches: a slider in the front region [front_inner, front_outer] stays there while the front
   latch holds, one in the back region [back_outer, back_inner] while the back latch holds. */
typedef struct wm_walkmech_slider_mode {
    int front_inner, back_inner; /* which latch holds (at most one: the slider is at one end) */
} wm_walkmech_slider_mode;
/* The latches for slider position u, ankle angle and whether C2 pulls (the truth table). */
WM_API wm_walkmech_slider_mode wm_walkmech_slider_logic(const wm_walkmech_t *p, wm_real ankle,
                                                        int coupling_pulling, wm_real u);
/* The interval the slider may occupy in this mode. */
WM_API void wm_walkmech_slider_bounds(const wm_walkmech_t *p, wm_walkmech_slider_mode m,
                                      wm_real *back, wm_real *front);

/* Heel and toe on the ground (Unal eqs 1-12): both circles of the foot, with the printed
   law (eqs 11-12) or Hunt-Crossley with regularised Coulomb friction. The foot frame has its
   origin at the ankle, angle theta, velocity v and angular velocity omega. */
typedef struct wm_walkmech_contact {
    wm_vec2 force;              /* total ground force on the foot, N */
    wm_real moment;             /* its moment about the ankle, N m (counter-clockwise) */
    wm_real power;              /* power of the ground forces on the foot, W */
    wm_real heel_n, toe_n;      /* normal forces, N */
    wm_real heel_d, toe_d;      /* penetrations, m (> 0 in contact) */
} wm_walkmech_contact;
WM_API wm_walkmech_contact wm_walkmech_foot_contact(const wm_walkmech_t *p, wm_vec2 ankle,
                                                    wm_real theta, wm_vec2 v, wm_real omega,
                                                    wm_real ground_z);

#ifndef WM_DECLARATIONS_ONLY
/* =============================================================================================
   Implementation
   =========================================================================================== */

WM_API const char *wm_status_str(wm_status s)
{
    switch (s) {
    case WM_OK: return "ok";
    case WM_STOPPED: return "stopped by the observer";
    case WM_EVENT: return "stopped at an event";
    case WM_EINVAL: return "invalid argument (NULL pointer or zero size)";
    case WM_EDOMAIN: return "argument outside the domain";
    case WM_ENONFINITE: return "non-finite value";
    case WM_ESINGULAR: return "singular matrix or denominator";
    case WM_ENOBRACKET: return "guard does not change sign over the step";
    case WM_ENOCONVERGE: return "iteration did not converge";
    case WM_ERANGE: return "result out of the representable range";
    }
    return "unknown status";
}

/* Deliberate exact comparisons (a value exactly zero, a guard exactly on its root) all go
   through this one function, so that -Wfloat-equal flags every other == on reals. */
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wfloat-equal"
#endif
static inline int wm_exactly_(wm_real a, wm_real b) { return a == b; }
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

static inline wm_force wm_force_make_(wm_real f, wm_real df_dx, wm_real df_dv)
{
    wm_force r;
    r.f = f;
    r.df_dx = df_dx;
    r.df_dv = df_dv;
    return r;
}

WM_API wm_real wm_clamp(wm_real x, wm_real lo, wm_real hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* ---- planar geometry ---- */
WM_API wm_vec2 wm_vec2_make(wm_real x, wm_real z)
{
    wm_vec2 v;
    v.x = x;
    v.z = z;
    return v;
}
WM_API wm_vec3 wm_vec3_make(wm_real x, wm_real y, wm_real z)
{
    wm_vec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}
WM_API wm_vec3 wm_vec3_add(wm_vec3 a, wm_vec3 b) { return wm_vec3_make(a.x + b.x, a.y + b.y, a.z + b.z); }
WM_API wm_vec3 wm_vec3_sub(wm_vec3 a, wm_vec3 b) { return wm_vec3_make(a.x - b.x, a.y - b.y, a.z - b.z); }
WM_API wm_vec3 wm_vec3_scale(wm_vec3 a, wm_real s) { return wm_vec3_make(a.x * s, a.y * s, a.z * s); }
WM_API wm_vec3 wm_vec3_axpy(wm_vec3 a, wm_real t, wm_vec3 e)
{
    return wm_vec3_make(a.x + t * e.x, a.y + t * e.y, a.z + t * e.z);
}
WM_API wm_real wm_vec3_dot(wm_vec3 a, wm_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
WM_API wm_vec3 wm_vec3_cross(wm_vec3 a, wm_vec3 b)
{
    return wm_vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
WM_API wm_real wm_vec3_norm(wm_vec3 a) { return wm_sqrt(wm_vec3_dot(a, a)); }
WM_API wm_vec2 wm_vec2_add(wm_vec2 a, wm_vec2 b) { return wm_vec2_make(a.x + b.x, a.z + b.z); }
WM_API wm_vec2 wm_vec2_sub(wm_vec2 a, wm_vec2 b) { return wm_vec2_make(a.x - b.x, a.z - b.z); }
WM_API wm_vec2 wm_vec2_scale(wm_vec2 a, wm_real s) { return wm_vec2_make(a.x * s, a.z * s); }
WM_API wm_real wm_vec2_dot(wm_vec2 a, wm_vec2 b) { return a.x * b.x + a.z * b.z; }
WM_API wm_real wm_vec2_cross(wm_vec2 a, wm_vec2 b) { return a.x * b.z - a.z * b.x; }
WM_API wm_real wm_vec2_norm(wm_vec2 a) { return wm_sqrt(a.x * a.x + a.z * a.z); }
WM_API wm_vec2 wm_vec2_rotate(wm_vec2 v, wm_real theta)
{
    wm_real c = wm_cos(theta), s = wm_sin(theta);
    return wm_vec2_make(c * v.x - s * v.z, s * v.x + c * v.z); /* planar rotation matrix */
}
WM_API wm_vec2 wm_vec2_perp(wm_vec2 v) { return wm_vec2_make(-v.z, v.x); }
WM_API wm_vec2 wm_vec2_point_velocity(wm_vec2 v, wm_real omega, wm_vec2 r)
{
    return wm_vec2_make(v.x - omega * r.z, v.z + omega * r.x); /* v + omega e_y' x r */
}

/* ---- compensated time ---- */
/* TwoSum (Knuth, TAOCP vol. 2, 4.2.2): s + e == a + b exactly, s = fl(a + b). */
static inline wm_real wm_two_sum_(wm_real a, wm_real b, wm_real *e)
{
    const wm_real s = a + b, bb = s - a;
    *e = (a - (s - bb)) + (b - bb);
    return s;
}

WM_API wm_time wm_time_make(wm_real t)
{
    wm_time r;
    r.hi = t;
    r.lo = WM_R(0.0);
    return r;
}

WM_API wm_time wm_time_add(wm_time t, wm_real dt)
{
    wm_real e, lo;
    wm_time r;
    r.hi = wm_two_sum_(t.hi, dt, &e);
    lo = t.lo + e;
    r.hi = wm_two_sum_(r.hi, lo, &r.lo); /* renormalise: |lo| <= half an ulp of hi */
    return r;
}

WM_API wm_real wm_time_value(wm_time t) { return t.hi + t.lo; }

WM_API wm_real wm_time_diff(wm_time a, wm_time b) { return (a.hi - b.hi) + (a.lo - b.lo); }

/* ---- RK4 ---- */
static inline int wm_all_finite_(const wm_real *y, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (!wm_isfinite(y[i])) return 0;
    return 1;
}

static inline void wm_copy_(wm_real *dst, const wm_real *src, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) dst[i] = src[i];
}

static inline wm_status wm_rk4_args_(const wm_rk4 *s, const wm_real *y)
{
    if (!s || !s->rhs || !s->work || s->n == 0 || !y || WM_CAST(unsigned, s->method) > 1u)
        return WM_EINVAL;
    if (s->nq > 0 && (s->nq > s->n || s->q_rate < s->nq || s->q_rate > s->n - s->nq)) return WM_EINVAL;
    return WM_OK;
}

/* The step without argument checks; work holds 5 n reals (k1..k4, stage state). The new state
   is formed in the stage buffer and copied to y_out only when finite (y_out may be y). The
   stage times come from the compensated clock, so that the end of one step is exactly the
   start of the next, however large t is. */
static inline wm_status wm_ros2_step_raw_(const wm_rk4 *s, wm_time t, wm_real h,
                                          const wm_real *y, wm_real *y_out, wm_real *work);

static inline wm_status wm_rk4_classic_raw_(const wm_rk4 *s, wm_time t, wm_real h,
                                            const wm_real *y, wm_real *y_out, wm_real *work)
{
    /* Classic RK4 (Kutta 1901): y + h/6 (k1 + 2 k2 + 2 k3 + k4). */
    const size_t n = s->n;
    wm_real *k1 = work, *k2 = work + n, *k3 = work + 2 * n, *k4 = work + 3 * n;
    wm_real *ys = work + 4 * n;
    const wm_real half = WM_R(0.5) * h;
    const wm_real t0 = wm_time_value(t), tm = wm_time_value(wm_time_add(t, half));
    const wm_real t1 = wm_time_value(wm_time_add(t, h));
    wm_status st;
    size_t i;
    if ((st = s->rhs(t0, y, k1, s->ctx)) != WM_OK) return st;
    for (i = 0; i < n; ++i) ys[i] = y[i] + half * k1[i];
    if ((st = s->rhs(tm, ys, k2, s->ctx)) != WM_OK) return st;
    for (i = 0; i < n; ++i) ys[i] = y[i] + half * k2[i];
    if ((st = s->rhs(tm, ys, k3, s->ctx)) != WM_OK) return st;
    for (i = 0; i < n; ++i) ys[i] = y[i] + h * k3[i];
    if ((st = s->rhs(t1, ys, k4, s->ctx)) != WM_OK) return st;
    for (i = 0; i < n; ++i)
        ys[i] = y[i] + (h / WM_R(6.0)) * (k1[i] + WM_R(2.0) * (k2[i] + k3[i]) + k4[i]);
    if (!wm_all_finite_(ys, n)) return WM_ENONFINITE;
    wm_copy_(y_out, ys, n);
    return WM_OK;
}

/* The step of the solver's method: ROS2 through the pointer wm_ros2_make set, else RK4. */
static inline wm_status wm_rk4_step_raw_(const wm_rk4 *s, wm_time t, wm_real h,
                                         const wm_real *y, wm_real *y_out, wm_real *work)
{
    if (s->method == WM_METHOD_ROS2)
        return s->ros2_step_ ? s->ros2_step_(s, t, h, y, y_out, work) : WM_EINVAL;
    return wm_rk4_classic_raw_(s, t, h, y, y_out, work);
}

WM_API wm_rk4 wm_rk4_make(size_t n, wm_rhs_fn rhs, void *ctx, wm_real *work)
{
    wm_rk4 s;
    s.n = n;
    s.rhs = rhs;
    s.ctx = ctx;
    s.work = work;
    s.guard_samples = 1;
    s.method = WM_METHOD_RK4;
    s.jac = NULL;
    s.jac_reuse = 1;
    s.ros2_step_ = NULL;
    s.nq = s.q_rate = 0;
    return s;
}

WM_API wm_rk4 wm_ros2_make(size_t n, wm_rhs_fn rhs, wm_jac_fn jac, void *ctx, wm_real *work)
{
    wm_rk4 s = wm_rk4_make(n, rhs, ctx, work);
    s.method = WM_METHOD_ROS2;
    s.jac = jac;
    s.ros2_step_ = wm_ros2_step_raw_;
    wm_ros2_refresh(&s);
    return s;
}

WM_API wm_rk4 wm_ros2_make_mechanical(size_t n, size_t nq, size_t q_rate, wm_rhs_fn rhs, wm_jac_fn jac,
                                      void *ctx, wm_real *work)
{
    wm_rk4 s = wm_ros2_make(n, rhs, jac, ctx, work);
    if (nq == 0 || nq > n || q_rate < nq || q_rate > n - nq) {
        s.n = 0; /* refused by every call */
        return s;
    }
    s.nq = nq;
    s.q_rate = q_rate;
    return s;
}

WM_API void wm_ros2_refresh(const wm_rk4 *s)
{
    if (!s || !s->work || s->n == 0 || s->method != WM_METHOD_ROS2) return;
    s->work[8 * s->n + s->n * s->n + s->n] = WM_R(0.0);     /* steps the matrix has left */
    s->work[8 * s->n + s->n * s->n + s->n + 1] = WM_R(0.0); /* the step it was formed for */
}

WM_API wm_real wm_ros2_error(const wm_rk4 *s, const wm_real *y_new, wm_real atol, wm_real rtol)
{
    const wm_real *k1, *k2;
    wm_real sum = WM_R(0.0);
    size_t i;
    if (!s || !y_new || !s->work || s->n == 0 || s->method != WM_METHOD_ROS2) return WM_R(-1.0);
    if (!(atol >= WM_R(0.0)) || !(rtol >= WM_R(0.0)) || !(atol + rtol > WM_R(0.0)) ||
        !wm_isfinite(atol + rtol))
        return WM_R(-1.0);
    k1 = s->work + 2 * s->n; /* the stages the step left in the workspace */
    k2 = s->work + 3 * s->n;
    for (i = 0; i < s->n; ++i) {
        const wm_real e = WM_R(0.5) * (k2[i] - k1[i]) / (atol + rtol * wm_fabs(y_new[i]));
        sum += e * e;
    }
    sum = wm_sqrt(sum / WM_CAST(wm_real, s->n));
    return wm_isfinite(sum) ? sum : WM_R(-1.0);
}

/* LU with partial pivoting of the n x n row-major A in place (unit lower L below the diagonal,
   U on and above it; Golub & Van Loan, Matrix Computations, alg. 3.4.1); piv[k] the row swapped
   with row k, stored as a real (exact for any n here). WM_ESINGULAR on a zero pivot. */
static inline wm_status wm_lu_factor_(wm_real *A, size_t n, wm_real *piv)
{
    size_t i, j, k, p;
    for (k = 0; k < n; ++k) {
        wm_real big = wm_fabs(A[k * n + k]);
        p = k;
        for (i = k + 1; i < n; ++i)
            if (wm_fabs(A[i * n + k]) > big) {
                big = wm_fabs(A[i * n + k]);
                p = i;
            }
        piv[k] = WM_CAST(wm_real, p);
        if (!(big > WM_R(0.0)) || !wm_isfinite(big)) return WM_ESINGULAR;
        if (p != k)
            for (j = 0; j < n; ++j) {
                const wm_real tmp = A[k * n + j];
                A[k * n + j] = A[p * n + j];
                A[p * n + j] = tmp;
            }
        for (i = k + 1; i < n; ++i) {
            const wm_real l = A[i * n + k] / A[k * n + k];
            wm_real *row = A + i * n;
            const wm_real *pivot_row = A + k * n;
            row[k] = l;
            if (wm_exactly_(l, WM_R(0.0))) continue; /* a row already clear (sparse Jacobians) */
            for (j = k + 1; j < n; ++j) row[j] -= l * pivot_row[j];
        }
    }
    return WM_OK;
}

/* Solves A x = b with the factor of wm_lu_factor_ (b becomes x). */
static inline void wm_lu_solve_(const wm_real *A, size_t n, const wm_real *piv, wm_real *b)
{
    size_t i, k;
    for (k = 0; k < n; ++k) { /* P b: every swap first (whole rows were swapped, L's too) */
        const size_t p = WM_CAST(size_t, piv[k]);
        const wm_real tmp = b[k];
        b[k] = b[p];
        b[p] = tmp;
    }
    for (k = 0; k < n; ++k) { /* L y = P b */
        const wm_real bk = b[k];
        if (!wm_exactly_(bk, WM_R(0.0)))
            for (i = k + 1; i < n; ++i) b[i] -= A[i * n + k] * bk;
    }
    for (k = n; k-- > 0;) { /* U x = y */
        const wm_real *row = A + k * n;
        wm_real acc = b[k];
        for (i = k + 1; i < n; ++i) acc -= row[i] * b[i];
        b[k] = acc / row[k];
    }
}

/* The Jacobian and the time derivative by forward differences: f0 = f(t, y) given; scratch
   holds 2 n reals. */
static inline wm_status wm_jac_fd_(const wm_rk4 *s, wm_real t, const wm_real *y, const wm_real *f0,
                                   wm_real *J, wm_real *dfdt, wm_real *scratch)
{
    const size_t n = s->n;
    wm_real *yp = scratch, *fp = scratch + n;
#ifdef WM_FLOAT
    const wm_real root_eps = WM_R(3.4526698e-4); /* sqrt(FLT_EPSILON) */
#else
    const wm_real root_eps = WM_R(1.4901161193847656e-8); /* sqrt(DBL_EPSILON) */
#endif
    wm_status st;
    size_t i, j;
    wm_real dt;
    wm_copy_(yp, y, n);
    for (j = 0; j < n; ++j) {
        /* a step that is exactly representable against y_j (dt = (y + d) - y) */
        const wm_real d = root_eps * (wm_fabs(y[j]) > WM_R(1.0) ? wm_fabs(y[j]) : WM_R(1.0));
        yp[j] = y[j] + d;
        dt = yp[j] - y[j];
        if ((st = s->rhs(t, yp, fp, s->ctx)) != WM_OK) return st;
        for (i = 0; i < n; ++i) J[i * n + j] = (fp[i] - f0[i]) / dt;
        yp[j] = y[j];
    }
    dt = root_eps * (wm_fabs(t) > WM_R(1.0) ? wm_fabs(t) : WM_R(1.0));
    dt = (t + dt) - t;
    if ((st = s->rhs(t + dt, y, fp, s->ctx)) != WM_OK) return st;
    for (i = 0; i < n; ++i) dfdt[i] = (fp[i] - f0[i]) / dt;
    return WM_OK;
}

/* One ROS2 step in the form of Hairer & Wanner (Solving ODEs II, sec IV.7, eq 7.4), with
   W = I - gamma h J, b = (1/2, 1/2), alpha21 = 1, gamma21 = -2 gamma:
     W K1 = h f(t, y) + gamma h^2 f_t
     W K2 = h f(t + h, y + K1) - 2 gamma h J K1 - gamma h^2 f_t
     y_new = y + (K1 + K2) / 2
   (Verwer et al.'s k2 is K2 / h - 2 k1). h J K1 = (K1 - r1) / gamma, from W K1 = r1, so J is
   not kept once W is formed. work: f0, f_t, K1, K2, stage state (5 n; the RK4 layout's first
   5 n), then the integrators' 3 n, then W (n^2), the pivots (n), the steps W has left and the
   step it was formed for (jac_reuse). */
/* The mechanical reduction (wm_ros2_make_mechanical): with u the states after the nq positions
   and c the rates' offset in u, S = I - gh J_uu, its rates' columns less gh^2 J_uq, m x m
   (m = n - nq) into W. Eliminating k_q = r_q + gh k_rates from (I - gh J) k = r. */
static inline void wm_ros2_reduce_(const wm_rk4 *s, wm_real gh, const wm_real *J, wm_real *W)
{
    const size_t n = s->n, nq = s->nq, m = n - nq, c0 = s->q_rate - nq;
    size_t i, j;
    for (i = 0; i < m; ++i) {
        const wm_real *row = J + (nq + i) * n;
        for (j = 0; j < m; ++j) W[i * m + j] = (i == j ? WM_R(1.0) : WM_R(0.0)) - gh * row[nq + j];
        for (j = 0; j < nq; ++j) W[i * m + c0 + j] -= gh * gh * row[j];
    }
}

/* Solves (I - gh J) k = r in place (r becomes k): through W's LU, or for a mechanical model
   the reduced system's: u's right side r_u + gh J_uq r_q, then k_q = r_q + gh k_rates. */
static inline void wm_ros2_solve_(const wm_rk4 *s, wm_real gh, const wm_real *J, const wm_real *W,
                                  const wm_real *piv, wm_real *r)
{
    const size_t n = s->n, nq = s->nq;
    size_t i, j;
    if (nq == 0) {
        wm_lu_solve_(W, n, piv, r);
        return;
    }
    for (i = 0; i < n - nq; ++i) {
        const wm_real *row = J + (nq + i) * n;
        wm_real acc = WM_R(0.0);
        for (j = 0; j < nq; ++j) acc += row[j] * r[j];
        r[nq + i] += gh * acc;
    }
    wm_lu_solve_(W, n - nq, piv, r + nq);
    for (j = 0; j < nq; ++j) r[j] += gh * r[s->q_rate + j];
}

/* ROS2's two counters in its workspace (after the matrix, its pivots, the steps it has left and
   the step it was formed for): the Jacobians and the factorisations formed; the mechanical
   variant's kept Jacobian follows them. */
static inline wm_real *wm_ros2_counts_(const wm_rk4 *s) { return s->work + 9 * s->n + s->n * s->n + 2; }

static inline wm_status wm_ros2_step_raw_(const wm_rk4 *s, wm_time t, wm_real h,
                                          const wm_real *y, wm_real *y_out, wm_real *work)
{
    const wm_real gamma = WM_R(1.7071067811865475); /* 1 + 1/sqrt(2) */
    const size_t n = s->n;
    wm_real *f0 = work, *ft = work + n, *k1 = work + 2 * n, *k2 = work + 3 * n, *ys = work + 4 * n;
    wm_real *W = s->work + 8 * n, *piv = W + n * n, *left = piv + n, *h_formed = left + 1;
    const wm_real t0 = wm_time_value(t), t1 = wm_time_value(wm_time_add(t, h));
    wm_status st;
    size_t i;
    wm_real *count = wm_ros2_counts_(s);                 /* Jacobians, factorisations formed */
    wm_real *J = s->nq > 0 ? count + 2 : W; /* mechanical: the Jacobian kept apart */
    const int serving = s->jac_reuse > 1 && *left > WM_R(0.0);
    if ((st = s->rhs(t0, y, f0, s->ctx)) != WM_OK) return st;
    if (serving && wm_fabs(h - *h_formed) <= WM_ROS2_REUSE_DH * *h_formed) {
        *left -= WM_R(1.0); /* the factor (and f_t) of an earlier step: a W-method */
    } else if (serving && s->nq > 0) { /* the kept Jacobian, factorised for this h */
        *left -= WM_R(1.0);
        *h_formed = WM_R(0.0); /* until this one is formed */
        wm_ros2_reduce_(s, gamma * h, J, W);
        if ((st = wm_lu_factor_(W, n - s->nq, piv)) != WM_OK) return st;
        count[1] += WM_R(1.0);
        *h_formed = h;
    } else {
        *left = WM_R(0.0); /* until this one is formed */
        if (s->jac) st = s->jac(t0, y, J, ft, s->ctx);
        else st = wm_jac_fd_(s, t0, y, f0, J, ft, k1); /* k1, k2 as scratch */
        if (st != WM_OK) return st;
        count[0] += WM_R(1.0);
        if (!wm_all_finite_(J, n * n) || !wm_all_finite_(ft, n)) return WM_ENONFINITE;
        if (s->nq > 0) {
            wm_ros2_reduce_(s, gamma * h, J, W);
            if ((st = wm_lu_factor_(W, n - s->nq, piv)) != WM_OK) return st;
        } else {
            const wm_real gh = gamma * h;
            for (i = 0; i < n * n; ++i) W[i] *= -gh;
            for (i = 0; i < n; ++i) W[i * n + i] += WM_R(1.0);
            if ((st = wm_lu_factor_(W, n, piv)) != WM_OK) return st;
        }
        count[1] += WM_R(1.0);
        *left = WM_CAST(wm_real, (s->jac_reuse > 1 ? s->jac_reuse : 1) - 1);
        *h_formed = h;
    }
    for (i = 0; i < n; ++i) k1[i] = h * f0[i] + gamma * h * h * ft[i]; /* r1 */
    wm_copy_(k2, k1, n);                                              /* keep r1 */
    wm_ros2_solve_(s, gamma * *h_formed, J, W, piv, k1); /* the matrix's own gamma h */
    for (i = 0; i < n; ++i) ys[i] = y[i] + k1[i];
    if ((st = s->rhs(t1, ys, f0, s->ctx)) != WM_OK) return st; /* f0 now holds f(t + h, y + K1) */
    for (i = 0; i < n; ++i) k2[i] = h * f0[i] - WM_R(2.0) * (k1[i] - k2[i]) - gamma * h * h * ft[i];
    wm_ros2_solve_(s, gamma * *h_formed, J, W, piv, k2);
    for (i = 0; i < n; ++i) ys[i] = y[i] + WM_R(0.5) * (k1[i] + k2[i]);
    if (!wm_all_finite_(ys, n)) return WM_ENONFINITE;
    wm_copy_(y_out, ys, n);
    return WM_OK;
}

WM_API wm_status wm_rk4_step(const wm_rk4 *s, wm_real t, wm_real h, const wm_real *y,
                             wm_real *y_out)
{
    wm_status st = wm_rk4_args_(s, y);
    if (st != WM_OK || !y_out) return WM_EINVAL;
    if (!wm_isfinite(h) || h <= WM_R(0.0)) return WM_EDOMAIN;
    if (!wm_isfinite(t) || !wm_all_finite_(y, s->n)) return WM_ENONFINITE;
    return wm_rk4_step_raw_(s, wm_time_make(t), h, y, y_out, s->work);
}

static inline int wm_sign_(wm_real x) { return (x > WM_R(0.0)) - (x < WM_R(0.0)); }

/* Locate a crossing inside the sample interval [a, b] (offsets from the step start t) with the
   guard ga at a and gb at b known (opposite signs, or gb exactly zero) and the state at b in
   yb. The state at offset c is the RK4 step of size c from (t, y). work: 5 n for steps + n for
   the trial state. On return y_event / *tau hold the far end of the final bracket. */
static inline wm_status wm_rk4_locate_raw_(const wm_rk4 *s, wm_time t, const wm_real *y,
                                           wm_guard_fn g, wm_real tol, wm_real a, wm_real ga,
                                           wm_real b, wm_real gb, const wm_real *yb,
                                           wm_real *y_event, wm_real *tau)
{
    const size_t n = s->n;
    wm_real *ytrial = s->work + 5 * n;
    wm_real width = b - a;
    int side = 0, iter;
    wm_copy_(y_event, yb, n);
    *tau = b;
    if (wm_exactly_(gb, WM_R(0.0))) return WM_OK;
    for (iter = 0; iter < WM_RK4_LOCATE_MAX_ITER && (b - a) > tol; ++iter) {
        /* Illinois regula falsi (Dowell & Jarratt 1971): halve the weight of a stale end; every
           second iteration that has not halved the bracket bisects (the safeguard) */
        wm_real c = (a * gb - b * ga) / (gb - ga), gc;
        wm_status st;
        if ((iter & 1) && (b - a) > WM_R(0.5) * width) c = WM_R(0.5) * (a + b);
        if (iter & 1) width = b - a;
        if (!(c > a && c < b)) c = WM_R(0.5) * (a + b); /* guards rounding at tiny brackets */
        if (!(c > a && c < b)) break; /* a and b are adjacent numbers: located to resolution */
        st = wm_rk4_step_raw_(s, t, c, y, ytrial, s->work);
        if (st != WM_OK) return st;
        gc = g(wm_time_value(wm_time_add(t, c)), ytrial, s->ctx);
        if (!wm_isfinite(gc)) return WM_ENONFINITE;
        if (wm_sign_(gc) == wm_sign_(ga)) {
            a = c;
            ga = gc;
            if (side == -1) gb *= WM_R(0.5);
            side = -1;
        } else {
            b = c;
            gb = gc;
            wm_copy_(y_event, ytrial, n);
            *tau = c; /* the offset itself: t + c may round to t */
            if (wm_exactly_(gc, WM_R(0.0))) return WM_OK;
            if (side == 1) ga *= WM_R(0.5);
            side = 1;
        }
    }
    return iter < WM_RK4_LOCATE_MAX_ITER || (b - a) <= tol ? WM_OK : WM_ENOCONVERGE;
}

static inline int wm_guard_crossed_(wm_real g0, wm_real g1)
{
    return !wm_exactly_(g0, WM_R(0.0)) &&
           (wm_exactly_(g1, WM_R(0.0)) || wm_sign_(g1) != wm_sign_(g0));
}

WM_API wm_status wm_rk4_locate(const wm_rk4 *s, wm_real t, wm_real h, const wm_real *y,
                               wm_guard_fn g, wm_real tol, wm_real *t_event, wm_real *y_event)
{
    wm_real g0, g1, tau, *y1;
    wm_status st = wm_rk4_args_(s, y);
    if (st != WM_OK || !g || !t_event || !y_event) return WM_EINVAL;
    if (!wm_isfinite(h) || h <= WM_R(0.0) || !wm_isfinite(tol) || tol <= WM_R(0.0))
        return WM_EDOMAIN;
    if (!wm_isfinite(t) || !wm_all_finite_(y, s->n)) return WM_ENONFINITE;
    y1 = s->work + 6 * s->n;
    if ((st = wm_rk4_step_raw_(s, wm_time_make(t), h, y, y1, s->work)) != WM_OK) return st;
    g0 = g(t, y, s->ctx);
    g1 = g(t + h, y1, s->ctx);
    if (!wm_isfinite(g0) || !wm_isfinite(g1)) return WM_ENONFINITE;
    if (!wm_guard_crossed_(g0, g1)) return WM_ENOBRACKET;
    st = wm_rk4_locate_raw_(s, wm_time_make(t), y, g, tol, WM_R(0.0), g0, h, g1, y1, y_event, &tau);
    if (st == WM_OK) *t_event = t + tau;
    return st;
}

/* One step of the integration with the guards sampled inside it: the state at the step's end
   in y1, or the earliest event (*first >= 0, its offset in *tau_first, its state in yev).
   g0[] holds each guard at the step's start and is advanced to its end. */
static inline wm_status wm_rk4_guarded_step_(const wm_rk4 *s, wm_time t, wm_real hk,
                                             const wm_real *y, const wm_guard_fn *guards,
                                             int n_guards, wm_real event_tol, wm_real *g0,
                                             wm_real *y1, wm_real *yev, int *first,
                                             wm_real *tau_first)
{
    const int m = n_guards > 0 && s->guard_samples > 1 ? s->guard_samples : 1;
    wm_real a = WM_R(0.0);
    wm_status st;
    int j, gi;
    *first = -1;
    for (j = 1; j <= m; ++j) {
        const wm_real b = j == m ? hk : hk * WM_CAST(wm_real, j) / WM_CAST(wm_real, m);
        const wm_real tb = wm_time_value(wm_time_add(t, b));
        if ((st = wm_rk4_step_raw_(s, t, b, y, y1, s->work)) != WM_OK) return st;
        for (gi = 0; gi < n_guards; ++gi) {
            wm_real g1 = guards[gi](tb, y1, s->ctx);
            if (!wm_isfinite(g1)) return WM_ENONFINITE;
            if (wm_guard_crossed_(g0[gi], g1)) {
                /* locate this crossing; the earliest of the guards that fired wins */
                wm_real tau;
                st = wm_rk4_locate_raw_(s, t, y, guards[gi], event_tol, a, g0[gi], b, g1,
                                        y1, yev, &tau);
                if (st != WM_OK) return st;
                if (*first < 0 || tau < *tau_first) {
                    *tau_first = tau;
                    *first = gi;
                }
            } else if (!wm_exactly_(g1, WM_R(0.0))) {
                g0[gi] = g1;
            }
        }
        if (*first >= 0) return WM_OK;
        a = b;
    }
    return WM_OK;
}

WM_API wm_status wm_rk4_advance(const wm_rk4 *s, wm_time *t, wm_real duration, wm_real h,
                                wm_real *y, wm_observer_fn observe, const wm_guard_fn *guards,
                                int n_guards, wm_real event_tol, int *which)
{
    const size_t n = s ? s->n : 0;
    wm_real *y1, *yev, g0[WM_RK4_MAX_GUARDS] = {WM_R(0.0)}, q;
    wm_time start;
    long k, steps;
    int gi;
    wm_status st = wm_rk4_args_(s, y);
    if (which) *which = -1;
    if (st != WM_OK || !t || n_guards < 0 || n_guards > WM_RK4_MAX_GUARDS ||
        (n_guards > 0 && !guards))
        return WM_EINVAL;
    for (gi = 0; gi < n_guards; ++gi)
        if (!guards[gi]) return WM_EINVAL;
    if (s->guard_samples < 0 || s->guard_samples > WM_RK4_MAX_GUARD_SAMPLES) return WM_EDOMAIN;
    if (!wm_isfinite(t->hi) || !wm_isfinite(t->lo) || !wm_isfinite(duration) ||
        !wm_all_finite_(y, n))
        return WM_ENONFINITE;
    if (!wm_isfinite(h) || h <= WM_R(0.0) || !(duration > WM_R(0.0))) return WM_EDOMAIN;
    if (n_guards > 0 && (!wm_isfinite(event_tol) || event_tol <= WM_R(0.0))) return WM_EDOMAIN;
    q = duration / h;
    if (!(q <= WM_CAST(wm_real, WM_RK4_MAX_STEPS))) return WM_EDOMAIN;
    steps = WM_CAST(long, q);
    /* one more (shortened) step for a remainder above the merge fraction */
    if (q - WM_CAST(wm_real, steps) > WM_RK4_MERGE_FRACTION || steps < 1) ++steps;
    start = *t;
    y1 = s->work + 6 * n;
    yev = s->work + 7 * n;
    if (observe && observe(wm_time_value(start), y, s->ctx)) return WM_STOPPED;
    for (gi = 0; gi < n_guards; ++gi) {
        g0[gi] = guards[gi](wm_time_value(start), y, s->ctx);
        if (!wm_isfinite(g0[gi])) return WM_ENONFINITE;
    }
    for (k = 1; k <= steps; ++k) {
        /* every step h long; the last one lands on the duration (offsets from the start are
           computed from the step index, never accumulated) */
        const wm_real off = WM_CAST(wm_real, k - 1) * h;
        const wm_real hk = k == steps ? duration - off : h;
        wm_real tau_first = hk;
        int first = -1;
        st = wm_rk4_guarded_step_(s, *t, hk, y, guards, n_guards, event_tol, g0, y1, yev, &first,
                                  &tau_first);
        if (st != WM_OK) return st;
        if (first >= 0) {
            /* the winner's state: the dense output at its instant (yev may hold another's) */
            st = wm_rk4_step_raw_(s, *t, tau_first, y, yev, s->work);
            if (st != WM_OK) return st;
            wm_copy_(y, yev, n);
            *t = wm_time_add(*t, tau_first);
            if (which) *which = first;
            if (observe) (void)observe(wm_time_value(*t), y, s->ctx);
            return WM_EVENT;
        }
        wm_copy_(y, y1, n);
        *t = k == steps ? wm_time_add(start, duration) : wm_time_add(start, off + h);
        if (observe && observe(wm_time_value(*t), y, s->ctx)) return WM_STOPPED;
    }
    return WM_OK;
}

WM_API wm_status wm_rk4_integrate_guards(const wm_rk4 *s, wm_real t0, wm_real t1, wm_real h,
                                         wm_real *y, wm_observer_fn observe,
                                         const wm_guard_fn *guards, int n_guards,
                                         wm_real event_tol, wm_real *t_end, int *which)
{
    wm_time t = wm_time_make(t0);
    wm_status st;
    if (t_end) *t_end = t0;
    if (which) *which = -1;
    if (!wm_isfinite(t0) || !wm_isfinite(t1)) return s && y ? WM_ENONFINITE : WM_EINVAL;
    if (!(t1 > t0)) return s && y ? WM_EDOMAIN : WM_EINVAL;
    st = wm_rk4_advance(s, &t, t1 - t0, h, y, observe, guards, n_guards, event_tol, which);
    if (t_end) *t_end = st == WM_OK ? t1 : wm_time_value(t);
    return st;
}

WM_API wm_status wm_rk4_integrate(const wm_rk4 *s, wm_real t0, wm_real t1, wm_real h,
                                  wm_real *y, wm_observer_fn observe, wm_guard_fn guard,
                                  wm_real event_tol, wm_real *t_end)
{
    return wm_rk4_integrate_guards(s, t0, t1, h, y, observe, guard ? &guard : NULL, guard ? 1 : 0,
                                   event_tol, t_end, NULL);
}

/* ---- error control ---- */
WM_API wm_step_control wm_step_control_default(void)
{
    wm_step_control c;
    c.atol = WM_R(1e-6);
    c.rtol = WM_R(1e-6);
    c.h_min = WM_R(1e-9);
    c.h_max = WM_R(0.01);
    c.max_steps = 1000000L;
    return c;
}

WM_API wm_status wm_step_control_check(const wm_step_control *c)
{
    if (!c) return WM_EINVAL;
    if (!wm_isfinite(c->atol) || !wm_isfinite(c->rtol) || !wm_isfinite(c->h_min) || !wm_isfinite(c->h_max))
        return WM_ENONFINITE;
    if (c->atol < WM_R(0.0) || c->rtol < WM_R(0.0) || !(c->atol + c->rtol > WM_R(0.0)) ||
        !(c->h_min > WM_R(0.0)) || !(c->h_max >= c->h_min) || c->max_steps < 1 ||
        c->max_steps > WM_RK4_MAX_STEPS)
        return WM_EDOMAIN;
    return WM_OK;
}

/* The trial step's error norm by the method's embedded pair (see the declaration); k5 is
   scratch for RK4's evaluation at the step's end. -1 when that evaluation fails. */
static inline wm_real wm_step_error_(const wm_rk4 *s, wm_time t1, wm_real h, const wm_real *y_new,
                                     const wm_step_control *c, wm_real *k5)
{
    const wm_real *k4 = s->work + 3 * s->n;
    wm_real sum = WM_R(0.0);
    size_t i;
    if (s->method == WM_METHOD_ROS2) return wm_ros2_error(s, y_new, c->atol, c->rtol);
    if (s->rhs(wm_time_value(t1), y_new, k5, s->ctx) != WM_OK) return WM_R(-1.0);
    for (i = 0; i < s->n; ++i) {
        const wm_real e = h / WM_R(6.0) * (k4[i] - k5[i]) / (c->atol + c->rtol * wm_fabs(y_new[i]));
        sum += e * e;
    }
    sum = wm_sqrt(sum / WM_CAST(wm_real, s->n));
    return wm_isfinite(sum) ? sum : WM_R(-1.0);
}

static wm_status wm_integrate_controlled_(const wm_rk4 *s, wm_time *t, wm_real t_end, wm_real *h,
                                          wm_real *y, const wm_step_control *c,
                                          const wm_guard_fn *guards, int n_guards, wm_real event_tol,
                                          int *which, wm_step_stats *stats, wm_real *scratch);

WM_API wm_status wm_integrate_controlled(const wm_rk4 *s, wm_time *t, wm_real t_end, wm_real *h,
                                         wm_real *y, const wm_step_control *c,
                                         const wm_guard_fn *guards, int n_guards, wm_real event_tol,
                                         int *which, wm_step_stats *stats, wm_real *scratch)
{
    wm_step_stats local;
    wm_real *count = NULL;
    wm_status st;
    if (!stats) stats = &local;
    /* ROS2's own counters of formed matrices (after its step size), from 0 for this call */
    if (s && s->work && s->n > 0 && s->method == WM_METHOD_ROS2) {
        count = wm_ros2_counts_(s);
        count[0] = count[1] = WM_R(0.0);
    }
    st = wm_integrate_controlled_(s, t, t_end, h, y, c, guards, n_guards, event_tol, which, stats, scratch);
    if (count) {
        stats->jacobians = WM_CAST(long, count[0]);
        stats->factorisations = WM_CAST(long, count[1]);
    }
    return st;
}

static wm_status wm_integrate_controlled_(const wm_rk4 *s, wm_time *t, wm_real t_end, wm_real *h,
                                          wm_real *y, const wm_step_control *c,
                                          const wm_guard_fn *guards, int n_guards, wm_real event_tol,
                                          int *which, wm_step_stats *stats, wm_real *scratch)
{
    wm_real *y_try, hh, p_inv, g_at[WM_RK4_MAX_GUARDS], g_end[WM_RK4_MAX_GUARDS];
    long trials;
    int gi, fresh = 1; /* fresh: g_at is to be evaluated at (*t, y) */
    wm_status st = wm_rk4_args_(s, y);
    if (which) *which = -1;
    stats->accepted = stats->rejected = stats->jacobians = stats->factorisations = 0;
    stats->err_last = WM_R(0.0);
    if (st != WM_OK || !t || !h || !scratch || n_guards < 0 || n_guards > WM_RK4_MAX_GUARDS ||
        (n_guards > 0 && !guards))
        return WM_EINVAL;
    for (gi = 0; gi < n_guards; ++gi)
        if (!guards[gi]) return WM_EINVAL;
    if ((st = wm_step_control_check(c)) != WM_OK) return st;
    if (!wm_isfinite(t->hi + t->lo) || !wm_isfinite(t_end) || !wm_isfinite(*h) || !wm_all_finite_(y, s->n))
        return WM_ENONFINITE;
    if (!(t_end > wm_time_value(*t)) || s->guard_samples < 0 || s->guard_samples > WM_RK4_MAX_GUARD_SAMPLES ||
        (n_guards > 0 && !(event_tol > WM_R(0.0))))
        return WM_EDOMAIN;
    y_try = scratch;
    p_inv = s->method == WM_METHOD_ROS2 ? WM_R(0.5) : WM_R(0.25);
    hh = *h > c->h_max ? c->h_max : *h < c->h_min ? c->h_min : *h;
    for (trials = 0; trials < c->max_steps; ++trials) {
        const wm_real left = t_end - wm_time_value(*t);
        const int last = hh >= left;
        const wm_real step = last ? left : hh;
        const wm_time t1 = last ? wm_time_make(t_end) : wm_time_add(*t, step);
        wm_real err = WM_R(-1.0), fac;
        int crossed = s->guard_samples > 1;
        st = wm_rk4_step_raw_(s, *t, step, y, y_try, s->work);
        if (st == WM_EINVAL) return st;
        if (st == WM_OK) err = wm_step_error_(s, t1, step, y_try, c, scratch + s->n);
        if (!(err >= WM_R(0.0)) || err > WM_R(1.0)) { /* rejected: again, shorter */
            ++stats->rejected;
            if (step <= c->h_min) return st != WM_OK ? st : WM_ENOCONVERGE;
            /* err > 1: 0.9 err^(-1/p) < 0.9; a failed evaluation: a quarter */
            fac = err > WM_R(1.0) ? WM_R(0.9) * wm_pow(err, -p_inv) : WM_R(0.25);
            hh = step * (fac < WM_R(0.2) ? WM_R(0.2) : fac);
            if (hh < c->h_min) hh = c->h_min;
            wm_ros2_refresh(s);
            continue;
        }
        ++stats->accepted;
        stats->err_last = err;
        /* the guards at the step's start are the last accepted step's end values */
        for (gi = 0; gi < n_guards && !crossed; ++gi) {
            if (fresh) g_at[gi] = guards[gi](wm_time_value(*t), y, s->ctx);
            g_end[gi] = guards[gi](wm_time_value(t1), y_try, s->ctx);
            crossed = !wm_isfinite(g_at[gi] + g_end[gi]) || wm_sign_(g_at[gi]) != wm_sign_(g_end[gi]);
        }
        if (crossed) { /* the step again, its events located (wm_rk4_advance's rules) */
            st = wm_rk4_advance(s, t, step, step, y, NULL, guards, n_guards, event_tol, which);
            if (st == WM_EVENT || st < 0) return st;
            fresh = 1;
        } else {
            wm_copy_(y, y_try, s->n);
            *t = t1;
            for (gi = 0; gi < n_guards; ++gi) g_at[gi] = g_end[gi];
            fresh = 0;
        }
        /* the next size: grow only by 1.5 or more (so a Jacobian serves), shrink at once (an
           accepted err <= 1 gives fac >= 0.9) */
        fac = err > WM_R(0.0) ? WM_R(0.9) * wm_pow(err, -p_inv) : WM_R(5.0);
        if (fac > WM_R(5.0)) fac = WM_R(5.0);
        if (!last && (fac >= WM_R(1.5) || fac < WM_R(1.0))) hh = step * fac;
        if (hh > c->h_max) hh = c->h_max;
        if (hh < c->h_min) hh = c->h_min;
        if (last) {
            *h = hh;
            return WM_OK;
        }
    }
    *h = hh;
    return WM_ERANGE;
}

/* ---- planar multibody ---- */
/* Solves A x = b in place (b becomes x) for a symmetric positive definite n x n A by
   Cholesky, A = L L^T (A's lower triangle is overwritten by L). WM_ESINGULAR if A is not
   positive definite. */
static inline wm_status wm_spd_solve_(wm_real *A, int n, wm_real *b)
{
    int i, j, k;
    for (j = 0; j < n; ++j) {
        wm_real d = A[j * n + j];
        for (k = 0; k < j; ++k) d -= A[j * n + k] * A[j * n + k];
        if (!(d > WM_R(0.0))) return WM_ESINGULAR;
        d = wm_sqrt(d);
        A[j * n + j] = d;
        for (i = j + 1; i < n; ++i) {
            wm_real s = A[i * n + j];
            for (k = 0; k < j; ++k) s -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = s / d;
        }
    }
    for (i = 0; i < n; ++i) { /* L y = b */
        for (k = 0; k < i; ++k) b[i] -= A[i * n + k] * b[k];
        b[i] /= A[i * n + i];
    }
    for (i = n - 1; i >= 0; --i) { /* L^T x = y */
        for (k = i + 1; k < n; ++k) b[i] -= A[k * n + i] * b[k];
        b[i] /= A[i * n + i];
    }
    return WM_OK;
}

static inline int wm_mb_off_(const wm_mb_t *m) { return m->base == WM_MB_FLOATING ? 3 : 0; }
/* The structure allows every walk the functions take (the model's numbers are wm_mb_check's):
   1 .. WM_MB_MAX_BODIES bodies (0 under a floating base), a base of a known kind, and each
   body's parent the base or an earlier body, so that a walk to the base ends and no index
   leaves the arrays. */
static inline int wm_mb_tree_ok_(const wm_mb_t *m)
{
    int i;
    if (m->n < (m->base == WM_MB_FLOATING ? 0 : 1) || m->n > WM_MB_MAX_BODIES ||
        (m->base != WM_MB_FIXED && m->base != WM_MB_PRESCRIBED && m->base != WM_MB_FLOATING))
        return 0;
    for (i = 0; i < m->n; ++i)
        if (!m->body || m->body[i].parent < -1 || m->body[i].parent >= i) return 0;
    return 1;
}

/* R(theta_f) l with the frame's stored cosine and sine. */
static inline wm_vec2 wm_mb_rot_(const wm_mb_frame *f, wm_vec2 l)
{
    return wm_vec2_make(f->c * l.x - f->s * l.z, f->s * l.x + f->c * l.z);
}

WM_API wm_status wm_mb_check(const wm_mb_t *m)
{
    int i;
    if (!m || (!m->body && m->n > 0)) return WM_EINVAL;
    if (!wm_mb_tree_ok_(m)) return WM_EDOMAIN;
    if (!wm_isfinite(m->gravity) || !wm_isfinite(m->base_mass) || !wm_isfinite(m->base_inertia) ||
        !wm_isfinite(m->base_com.x) || !wm_isfinite(m->base_com.z))
        return WM_ENONFINITE;
    for (i = 0; i < m->n; ++i) {
        const wm_mb_body_t *b = &m->body[i];
        if (!wm_isfinite(b->joint.x) || !wm_isfinite(b->joint.z) || !wm_isfinite(b->mass) ||
            !wm_isfinite(b->inertia) || !wm_isfinite(b->com.x) || !wm_isfinite(b->com.z))
            return WM_ENONFINITE;
        if (!(b->mass > WM_R(0.0)) || b->inertia < WM_R(0.0)) return WM_EDOMAIN;
    }
    if (m->base == WM_MB_FLOATING && (!(m->base_mass > WM_R(0.0)) || m->base_inertia < WM_R(0.0)))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API int wm_mb_dof(const wm_mb_t *m) { return m->n + wm_mb_off_(m); }

WM_API int wm_mb_angle_index(const wm_mb_t *m, int frame)
{
    if (frame == 0) return m->base == WM_MB_FLOATING ? 2 : -1;
    return frame > 0 && frame <= m->n ? wm_mb_off_(m) + frame - 1 : -1;
}

/* The kinematics pass without checks (the models built on the tree call it directly). */
/* The angle is passed by value: read through q after a store to the frame, it could alias,
   and the compiler could not fuse the two calls into one sincos. */
static inline void wm_mb_sincos_(wm_real angle, wm_mb_frame *f)
{
    f->c = wm_cos(angle);
    f->s = wm_sin(angle);
}

static inline void wm_mb_kinematics_raw_(const wm_mb_t *m, const wm_mb_base_motion *base,
                                         const wm_real *q, const wm_real *qd, wm_mb_frame *kin)
{
    const int off = m->base == WM_MB_FLOATING ? 3 : 0;
    int i;
    if (m->base == WM_MB_FLOATING) {
        kin[0].o = wm_vec2_make(q[0], q[1]);
        kin[0].v = qd ? wm_vec2_make(qd[0], qd[1]) : wm_vec2_make(WM_R(0.0), WM_R(0.0));
        kin[0].w = qd ? qd[2] : WM_R(0.0);
        wm_mb_sincos_(q[2], &kin[0]);
    } else if (m->base == WM_MB_PRESCRIBED) {
        kin[0].o = base->p;
        kin[0].v = base->v;
        kin[0].w = base->omega;
        if (wm_exactly_(base->theta, WM_R(0.0))) { /* a base that does not turn (a hip, a pelvis
                                                       frame): no trigonometry */
            kin[0].c = WM_R(1.0);
            kin[0].s = WM_R(0.0);
        } else {
            wm_mb_sincos_(base->theta, &kin[0]);
        }
    } else {
        kin[0].o = kin[0].v = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        kin[0].w = kin[0].s = WM_R(0.0);
        kin[0].c = WM_R(1.0);
    }
    for (i = 0; i < m->n; ++i) {
        /* Haider eqs 1-8: each joint rides on its parent's frame */
        const wm_mb_frame *pf = &kin[m->body[i].parent + 1];
        wm_mb_frame *f = &kin[i + 1];
        const wm_vec2 r = wm_mb_rot_(pf, m->body[i].joint);
        f->o = wm_vec2_add(pf->o, r);
        f->v = wm_vec2_add(pf->v, wm_vec2_scale(wm_vec2_perp(r), pf->w));
        f->w = qd ? qd[off + i] : WM_R(0.0);
        wm_mb_sincos_(q[off + i], f);
    }
}

WM_API wm_status wm_mb_kinematics(const wm_mb_t *m, const wm_mb_base_motion *base,
                                  const wm_real *q, const wm_real *qd, wm_mb_frame *kin)
{
    int nq;
    if (!m || (!m->body && m->n > 0) || !q || !kin || (m->base == WM_MB_PRESCRIBED && !base))
        return WM_EINVAL;
    if (!wm_mb_tree_ok_(m)) return WM_EDOMAIN;
    nq = wm_mb_dof(m);
    if (!wm_all_finite_(q, WM_CAST(size_t, nq)) || (qd && !wm_all_finite_(qd, WM_CAST(size_t, nq))))
        return WM_ENONFINITE;
    if (m->base == WM_MB_PRESCRIBED &&
        !wm_isfinite(base->p.x + base->p.z + base->v.x + base->v.z + base->a.x + base->a.z +
                     base->theta + base->omega + base->alpha))
        return WM_ENONFINITE;
    wm_mb_kinematics_raw_(m, base, q, qd, kin);
    return WM_OK;
}

WM_API wm_vec2 wm_mb_point(const wm_mb_frame *kin, int frame, wm_vec2 local, wm_vec2 *v)
{
    wm_vec2 r;
    if (frame < 0) {
        r = wm_vec2_make(WM_R(0.0), WM_R(0.0));
        if (v) *v = r;
        return r;
    }
    r = wm_mb_rot_(&kin[frame], local);
    if (v) *v = wm_vec2_add(kin[frame].v, wm_vec2_scale(wm_vec2_perp(r), kin[frame].w));
    return wm_vec2_add(kin[frame].o, r);
}

/* The nonzero columns of a point's Jacobian, walking from its frame to the base: idx[] the
   coordinates, col[] d point/d q; *a0 (may be NULL) the point's acceleration at qdd = 0 (the
   centripetal terms and the prescribed base's motion). Returns the count. */
static inline int wm_mb_path_(const wm_mb_t *m, const wm_mb_base_motion *base,
                              const wm_mb_frame *kin, int frame, wm_vec2 x, int *idx,
                              wm_vec2 *col, wm_vec2 *a0)
{
    const int off = wm_mb_off_(m);
    wm_vec2 acc = wm_vec2_make(WM_R(0.0), WM_R(0.0)), d;
    int L = 0, f = frame;
    while (f > 0) { /* absolute angles: turning body g moves its children without turning them */
        d = wm_vec2_sub(x, kin[f].o);
        idx[L] = off + f - 1;
        col[L++] = wm_vec2_perp(d);
        acc = wm_vec2_sub(acc, wm_vec2_scale(d, kin[f].w * kin[f].w));
        x = kin[f].o;
        f = m->body[f - 1].parent + 1;
    }
    d = wm_vec2_sub(x, kin[0].o);
    if (m->base == WM_MB_FLOATING) {
        idx[L] = 0;
        col[L++] = wm_vec2_make(WM_R(1.0), WM_R(0.0));
        idx[L] = 1;
        col[L++] = wm_vec2_make(WM_R(0.0), WM_R(1.0));
        idx[L] = 2;
        col[L++] = wm_vec2_perp(d);
        acc = wm_vec2_sub(acc, wm_vec2_scale(d, kin[0].w * kin[0].w));
    } else if (m->base == WM_MB_PRESCRIBED && base) {
        acc = wm_vec2_add(acc, wm_vec2_add(base->a, wm_vec2_sub(wm_vec2_scale(wm_vec2_perp(d), base->alpha),
                                                                wm_vec2_scale(d, kin[0].w * kin[0].w))));
    }
    if (a0) *a0 = acc;
    return L;
}

/* The frames that carry mass: every body, and the base when it floats. */
static inline int wm_mb_massive_(const wm_mb_t *m, int frame, wm_real *mass, wm_real *inertia,
                                 wm_vec2 *com)
{
    if (frame == 0) {
        if (m->base != WM_MB_FLOATING) return 0;
        *mass = m->base_mass;
        *inertia = m->base_inertia;
        *com = m->base_com;
        return 1;
    }
    *mass = m->body[frame - 1].mass;
    *inertia = m->body[frame - 1].inertia;
    *com = m->body[frame - 1].com;
    return 1;
}

WM_API void wm_mb_point_jacobian(const wm_mb_t *m, const wm_mb_frame *kin, int frame,
                                 wm_vec2 local, wm_vec2 *J)
{
    int idx[WM_MB_MAX_DOF], k, L;
    wm_vec2 col[WM_MB_MAX_DOF];
    if (!wm_mb_tree_ok_(m)) return;
    for (k = 0; k < wm_mb_dof(m); ++k) J[k] = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    if (frame < 0 || frame > m->n) return;
    L = wm_mb_path_(m, NULL, kin, frame, wm_mb_point(kin, frame, local, NULL), idx, col, NULL);
    for (k = 0; k < L; ++k) J[idx[k]] = col[k];
}

/* M and h in one walk of each body's path (either may be NULL); the rows of the coordinates
   marked in `skip` (may be NULL) are left zero: the forward dynamics of a partly prescribed
   model needs only the free rows. */
static inline void wm_mb_rows_(const wm_mb_t *m, const wm_mb_base_motion *base,
                               const wm_mb_frame *kin, const int *skip, wm_real *M, wm_real *h)
{
    const int nq = wm_mb_dof(m);
    int idx[WM_MB_MAX_DOF], f, a, b, L, ia, r;
    wm_vec2 col[WM_MB_MAX_DOF], com, a0;
    wm_real mass, inertia;
    for (a = 0; M && a < nq * nq; ++a) M[a] = WM_R(0.0);
    for (a = 0; h && a < nq; ++a) h[a] = WM_R(0.0);
    for (f = 0; f <= m->n; ++f) {
        if (!wm_mb_massive_(m, f, &mass, &inertia, &com)) continue;
        L = wm_mb_path_(m, base, kin, f, wm_mb_point(kin, f, com, NULL), idx, col, &a0);
        a0.z += m->gravity;
        for (a = 0; a < L; ++a) {
            r = idx[a];
            if (skip && skip[r]) continue;
            /* kinetic energy 1/2 m |J qd|^2 + 1/2 I w^2 (Haider eqs 9-12) */
            for (b = 0; M && b < L; ++b) M[r * nq + idx[b]] += mass * wm_vec2_dot(col[a], col[b]);
            /* h = sum m J^T (a at qdd = 0 + g z) (Haider eq 12) */
            if (h) h[r] += mass * wm_vec2_dot(col[a], a0);
        }
        ia = wm_mb_angle_index(m, f); /* every massive frame has an angle coordinate */
        if (M && !(skip && skip[ia])) M[ia * nq + ia] += inertia;
    }
}

WM_API void wm_mb_mass_matrix(const wm_mb_t *m, const wm_mb_frame *kin, wm_real *M)
{
    if (wm_mb_tree_ok_(m)) wm_mb_rows_(m, NULL, kin, NULL, M, NULL);
}

WM_API void wm_mb_bias(const wm_mb_t *m, const wm_mb_base_motion *base, const wm_mb_frame *kin,
                       wm_real *h)
{
    if (wm_mb_tree_ok_(m)) wm_mb_rows_(m, base, kin, NULL, NULL, h);
}

WM_API void wm_mb_add_joint_torque(const wm_mb_t *m, int body, wm_real tau, wm_real *Q)
{
    const int off = wm_mb_off_(m);
    int p;
    if (body < 0 || body >= m->n) return;
    p = m->body[body].parent;
    Q[off + body] += tau; /* Haider eq 13: on the body, and back on its parent */
    if (p >= 0) Q[off + p] -= tau;
    else if (m->base == WM_MB_FLOATING) Q[2] -= tau;
}

WM_API void wm_mb_add_frame_torque(const wm_mb_t *m, int frame, wm_real tau, wm_real *Q)
{
    const int ia = wm_mb_angle_index(m, frame);
    if (ia >= 0) Q[ia] += tau;
}

WM_API void wm_mb_add_point_force(const wm_mb_t *m, const wm_mb_frame *kin, int frame,
                                  wm_vec2 local, wm_vec2 F, wm_real *Q)
{
    int idx[WM_MB_MAX_DOF], k, L;
    wm_vec2 col[WM_MB_MAX_DOF];
    if (frame < 0 || frame > m->n || m->n > WM_MB_MAX_BODIES) return; /* on the hot path: the
                                                                       frame, not the tree */
    L = wm_mb_path_(m, NULL, kin, frame, wm_mb_point(kin, frame, local, NULL), idx, col, NULL);
    for (k = 0; k < L; ++k) Q[idx[k]] += wm_vec2_dot(col[k], F); /* J^T F */
}

/* the 2 x 2 row-major A (NULL: zero) times u */
static inline wm_vec2 wm_mat2_mul_(const wm_real *A, wm_vec2 u)
{
    if (!A) return wm_vec2_make(WM_R(0.0), WM_R(0.0));
    return wm_vec2_make(A[0] * u.x + A[1] * u.z, A[2] * u.x + A[3] * u.z);
}

WM_API void wm_mb_point_force_jacobian(const wm_mb_t *m, const wm_mb_frame *kin, int frame,
                                       wm_vec2 local, wm_vec2 F, const wm_real *dF_dp,
                                       const wm_real *dF_dv, wm_real *K, wm_real *C)
{
    int idx[WM_MB_MAX_DOF], turns[WM_MB_MAX_DOF], nq, L, a, b, f, k = 0;
    wm_vec2 col[WM_MB_MAX_DOF], dv, d;
    wm_real w[WM_MB_MAX_DOF];
    if (!m || !kin || !K || !C || frame < 0 || frame > m->n || !wm_mb_tree_ok_(m)) return;
    nq = wm_mb_dof(m);
    L = wm_mb_path_(m, NULL, kin, frame, wm_mb_point(kin, frame, local, NULL), idx, col, NULL);
    /* the rate of each path entry's frame: the bodies deepest first, then the floating base's
       x, z (no turning) and angle */
    for (f = frame; f > 0; f = m->body[f - 1].parent + 1) {
        turns[k] = 1;
        w[k++] = kin[f].w;
    }
    for (; k < L; ++k) {
        turns[k] = idx[k] == 2;
        w[k] = turns[k] ? kin[0].w : WM_R(0.0);
    }
    /* In absolute angles column b is perp(d_b), d_b = -perp(col_b) the segment vector that
       theta_b turns (to the next joint on the path, or to the point): only it moves, so
       d col_b / d q_b = -d_b and dv / d q_b = -w_b d_b, and every other column is constant. */
    for (b = 0; b < L; ++b) {
        /* the translations' columns do not turn: no d for them */
        d = turns[b] ? wm_vec2_scale(wm_vec2_perp(col[b]), -WM_R(1.0))
                     : wm_vec2_make(WM_R(0.0), WM_R(0.0));
        dv = wm_vec2_scale(d, -w[b]);
        for (a = 0; a < L; ++a) {
            const wm_vec2 dF = wm_vec2_add(wm_mat2_mul_(dF_dp, col[b]), wm_mat2_mul_(dF_dv, dv));
            K[idx[a] * nq + idx[b]] += wm_vec2_dot(col[a], dF);
            C[idx[a] * nq + idx[b]] += wm_vec2_dot(col[a], wm_mat2_mul_(dF_dv, col[b]));
        }
        K[idx[b] * nq + idx[b]] -= wm_vec2_dot(d, F); /* the turning of col_b itself */
    }
}

WM_API void wm_mb_joint_torque_jacobian(const wm_mb_t *m, int body, wm_real dtau_dphi,
                                        wm_real dtau_dphidot, wm_real *K, wm_real *C)
{
    int rows[2], n = 0, a, b, nq;
    wm_real sign[2];
    if (!m || !K || !C || body < 0 || body >= m->n || !wm_mb_tree_ok_(m)) return;
    nq = wm_mb_dof(m);
    rows[n] = wm_mb_off_(m) + body; /* phi = theta_i - theta_parent: +1 on the body, -1 on the parent */
    sign[n++] = WM_R(1.0);
    if (m->body[body].parent >= 0 || m->base == WM_MB_FLOATING) {
        rows[n] = m->body[body].parent >= 0 ? wm_mb_off_(m) + m->body[body].parent : 2;
        sign[n++] = -WM_R(1.0);
    }
    for (a = 0; a < n; ++a)
        for (b = 0; b < n; ++b) {
            K[rows[a] * nq + rows[b]] += sign[a] * sign[b] * dtau_dphi;
            C[rows[a] * nq + rows[b]] += sign[a] * sign[b] * dtau_dphidot;
        }
}

WM_API wm_real wm_mb_energy(const wm_mb_t *m, const wm_mb_frame *kin)
{
    wm_real e = WM_R(0.0), mass, inertia;
    wm_vec2 com, v, p;
    int f;
    if (!wm_mb_tree_ok_(m)) return WM_R(0.0);
    for (f = 0; f <= m->n; ++f) {
        if (!wm_mb_massive_(m, f, &mass, &inertia, &com)) continue;
        p = wm_mb_point(kin, f, com, &v); /* Haider eqs 9-10 */
        e += WM_R(0.5) * mass * wm_vec2_dot(v, v) + WM_R(0.5) * inertia * kin[f].w * kin[f].w +
             mass * m->gravity * p.z;
    }
    return e;
}

WM_API wm_status wm_mb_inverse_dynamics(const wm_mb_t *m, const wm_mb_base_motion *base,
                                        const wm_mb_frame *kin, const wm_real *qdd, wm_real *Q)
{
    int idx[WM_MB_MAX_DOF], f, a, L, ia, nq;
    wm_vec2 col[WM_MB_MAX_DOF], com, acc;
    wm_real mass, inertia;
    if (!m || (!m->body && m->n > 0) || !kin || !qdd || !Q) return WM_EINVAL;
    if (!wm_mb_tree_ok_(m)) return WM_EDOMAIN;
    if (m->base == WM_MB_PRESCRIBED && !base) return WM_EINVAL;
    nq = wm_mb_dof(m);
    if (!wm_all_finite_(qdd, WM_CAST(size_t, nq))) return WM_ENONFINITE;
    for (a = 0; a < nq; ++a) Q[a] = WM_R(0.0);
    for (f = 0; f <= m->n; ++f) {
        /* Q = sum m J^T (J qdd + a0 + g z) + I qdd: M qdd + h without forming M (eq 15) */
        if (!wm_mb_massive_(m, f, &mass, &inertia, &com)) continue;
        L = wm_mb_path_(m, base, kin, f, wm_mb_point(kin, f, com, NULL), idx, col, &acc);
        acc.z += m->gravity;
        for (a = 0; a < L; ++a) acc = wm_vec2_add(acc, wm_vec2_scale(col[a], qdd[idx[a]]));
        for (a = 0; a < L; ++a) Q[idx[a]] += mass * wm_vec2_dot(col[a], acc);
        ia = wm_mb_angle_index(m, f);
        Q[ia] += inertia * qdd[ia];
    }
    return wm_all_finite_(Q, WM_CAST(size_t, nq)) ? WM_OK : WM_ERANGE;
}

WM_API wm_status wm_mb_forward_dynamics(const wm_mb_t *m, const wm_mb_base_motion *base,
                                        const wm_mb_frame *kin, const wm_real *Q,
                                        const int *prescribed, wm_real *qdd, wm_real *Q_out,
                                        wm_real *work)
{
    int fr[WM_MB_MAX_DOF], nf = 0, i, j, nq;
    wm_real *M, *L, *h, *b;
    if (!m || (!m->body && m->n > 0) || !kin || !Q || !qdd || !work) return WM_EINVAL;
    if (!wm_mb_tree_ok_(m)) return WM_EDOMAIN;
    if (m->base == WM_MB_PRESCRIBED && !base) return WM_EINVAL;
    nq = wm_mb_dof(m);
    M = work;
    L = M + nq * nq;
    h = L + nq * nq;
    b = h + nq;
    for (i = 0; i < nq; ++i) {
        if (!wm_isfinite(Q[i])) return WM_ENONFINITE;
        if (prescribed && prescribed[i]) {
            if (!wm_isfinite(qdd[i])) return WM_ENONFINITE;
        } else {
            fr[nf++] = i;
        }
    }
    wm_mb_rows_(m, base, kin, Q_out ? NULL : prescribed, M, h); /* the holding forces need all rows */
    /* the free block: M_ff qdd_f = Q_f - h_f - M_fp qdd_p */
    for (i = 0; i < nf; ++i) {
        b[i] = Q[fr[i]] - h[fr[i]];
        for (j = 0; j < nq; ++j)
            if (prescribed && prescribed[j]) b[i] -= M[fr[i] * nq + j] * qdd[j];
        for (j = 0; j < nf; ++j) L[i * nf + j] = M[fr[i] * nq + fr[j]];
    }
    if (nf == 1) { /* one free coordinate (a swing leg): a division, no factorisation */
        if (!(L[0] > WM_R(0.0))) return WM_ESINGULAR;
        b[0] /= L[0];
    } else if (wm_spd_solve_(L, nf, b) != WM_OK) {
        return WM_ESINGULAR;
    }
    for (i = 0; i < nf; ++i) qdd[fr[i]] = b[i];
    if (!wm_all_finite_(qdd, WM_CAST(size_t, nq))) return WM_ERANGE; /* overflow of huge rates */
    if (Q_out) {
        for (i = 0; i < nq; ++i) {
            Q_out[i] = h[i];
            for (j = 0; j < nq; ++j) Q_out[i] += M[i * nq + j] * qdd[j];
            if (!(prescribed && prescribed[i])) Q_out[i] = Q[i];
        }
        if (!wm_all_finite_(Q_out, WM_CAST(size_t, nq))) return WM_ERANGE;
    }
    return WM_OK;
}

WM_API void wm_mb_relative(const wm_mb_t *m, wm_real base_angle, const wm_real *absolute,
                           wm_real *relative)
{
    int i;
    for (i = 0; i < m->n; ++i) {
        const int p = m->body[i].parent;
        relative[i] = absolute[i] - (p >= 0 ? absolute[p] : base_angle);
    }
}

WM_API void wm_mb_absolute(const wm_mb_t *m, wm_real base_angle, const wm_real *relative,
                           wm_real *absolute)
{
    int i;
    for (i = 0; i < m->n; ++i) { /* parents come first */
        const int p = m->body[i].parent;
        absolute[i] = relative[i] + (p >= 0 ? absolute[p] : base_angle);
    }
}

/* ---- springs ---- */
WM_API wm_status wm_spring_check(const wm_spring_t *p)
{
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->x0) || !wm_isfinite(p->preload) || !wm_isfinite(p->k))
        return WM_ENONFINITE;
    if (p->k < WM_R(0.0)) return WM_EDOMAIN;
    if (p->mode != WM_SPRING_BIDIRECTIONAL && p->mode != WM_SPRING_TENSION_ONLY &&
        p->mode != WM_SPRING_COMPRESSION_ONLY)
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_force wm_spring_linear(const wm_spring_t *p, wm_real x)
{
    wm_real f = p->preload + p->k * (x - p->x0); /* Hooke's law with preload */
    if ((p->mode == WM_SPRING_TENSION_ONLY && f < WM_R(0.0)) ||
        (p->mode == WM_SPRING_COMPRESSION_ONLY && f > WM_R(0.0)))
        return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    return wm_force_make_(f, p->k, WM_R(0.0));
}

WM_API wm_force wm_spring_torsional(wm_real k, wm_real q0, wm_real q)
{
    return wm_force_make_(k * (q - q0), k, WM_R(0.0)); /* Hooke's law in rotation */
}

WM_API wm_status wm_progressive_check(const wm_progressive_t *p)
{
    int i;
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->x0) || !wm_isfinite(p->k_low)) return WM_ENONFINITE;
    for (i = 0; i < WM_PROGRESSIVE_MAX_STAGES; ++i) /* every entry, the unused ones too */
        if (!wm_isfinite(p->k[i]) || !wm_isfinite(p->s[i])) return WM_ENONFINITE;
    if (p->n_stages < 1 || p->n_stages > WM_PROGRESSIVE_MAX_STAGES) return WM_EDOMAIN;
    if (p->k_low < WM_R(0.0)) return WM_EDOMAIN;
    for (i = 0; i < p->n_stages; ++i) {
        if (p->k[i] < WM_R(0.0)) return WM_EDOMAIN;
        if (i > 0 && !(p->s[i] > p->s[i - 1])) return WM_EDOMAIN;
    }
    return WM_OK;
}

/* The stage count the laws use: n_stages clamped to [1, WM_PROGRESSIVE_MAX_STAGES] (an
   unchecked struct never indexes past its arrays; wm_progressive_check reports it). */
static inline int wm_stages_(const wm_progressive_t *p)
{
    return p->n_stages < 1 ? 1 : (p->n_stages > WM_PROGRESSIVE_MAX_STAGES ? WM_PROGRESSIVE_MAX_STAGES
                                                                          : p->n_stages);
}

WM_API wm_force wm_spring_progressive_printed(const wm_progressive_t *p, wm_real x)
{
    wm_real k = p->k[0];
    int i;
    if (x < p->s[0]) return wm_force_make_(p->k_low * (x - p->x0), p->k_low, WM_R(0.0));
    for (i = 1; i < wm_stages_(p) && x > p->s[i]; ++i) k += p->k[i]; /* Unal sec III-B */
    return wm_force_make_(k * (x - p->x0), k, WM_R(0.0));
}

WM_API wm_force wm_spring_progressive(const wm_progressive_t *p, wm_real x)
{
    wm_real f = p->k[0] * (x - p->x0), k = p->k[0]; /* reading 1, continuous law */
    int i;
    for (i = 1; i < wm_stages_(p); ++i) {
        if (x > p->s[i]) {
            f += p->k[i] * (x - p->s[i]);
            k += p->k[i];
        }
    }
    if (x < p->s[0]) {
        f += (p->k_low - p->k[0]) * (x - p->s[0]);
        k += p->k_low - p->k[0];
    }
    return wm_force_make_(f, k, WM_R(0.0));
}

/* ---- dampers ---- */
WM_API wm_force wm_damper_linear(wm_real c, wm_real v)
{
    return wm_force_make_(c * v, WM_R(0.0), c); /* viscous damper */
}

WM_API wm_force wm_damper_asymmetric(wm_real c_comp, wm_real c_ext, wm_real v)
{
    wm_real c = v > WM_R(0.0) ? c_ext : c_comp;
    return wm_force_make_(c * v, WM_R(0.0), c);
}

WM_API wm_real wm_sign_smooth(wm_real v, wm_real v_eps, wm_real *d_dv)
{
    /* v / sqrt(v^2 + eps^2), with the root as a hypotenuse scaled by the larger of |v| and
       eps so that no square overflows or underflows; derivative eps^2 / (v^2 + eps^2)^(3/2) */
    const wm_real av = wm_fabs(v), ae = wm_fabs(v_eps), big = av > ae ? av : ae;
    wm_real hyp, ratio;
    if (!(big > WM_R(0.0))) { /* v == 0 with v_eps == 0: the sign function's value at 0 */
        if (d_dv) *d_dv = WM_R(0.0);
        return WM_R(0.0);
    }
    hyp = big * wm_sqrt((av / big) * (av / big) + (ae / big) * (ae / big));
    ratio = ae / hyp;
    if (d_dv) *d_dv = ratio * ratio / hyp;
    return v / hyp;
}

WM_API wm_status wm_coulomb_viscous_check(const wm_coulomb_viscous_t *p)
{
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->a_comp) || !wm_isfinite(p->b_comp) || !wm_isfinite(p->a_ext) ||
        !wm_isfinite(p->b_ext) || !wm_isfinite(p->v_eps))
        return WM_ENONFINITE;
    if (p->a_comp < WM_R(0.0) || p->a_ext < WM_R(0.0) || !(p->v_eps >= WM_WIDTH_MIN))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_force wm_damper_coulomb_viscous(const wm_coulomb_viscous_t *p, wm_real v)
{
    int ext = v > WM_R(0.0);
    wm_real a = ext ? p->a_ext : p->a_comp, b = ext ? p->b_ext : p->b_comp, ds;
    wm_real s = wm_sign_smooth(v, p->v_eps, &ds);
    wm_real f = a * s + b * v; /* Timmers Table B-1: c = a/|v| + b, so F = a sgn v + b v */
    if (p->passive_clamp && f * v < WM_R(0.0)) return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    return wm_force_make_(f, WM_R(0.0), a * ds + b);
}

/* ---- friction ---- */
WM_API wm_force wm_friction_coulomb(wm_real f_c, wm_real v_eps, wm_real v)
{
    wm_real ds, s = wm_sign_smooth(v, v_eps, &ds); /* Coulomb, regularised */
    return wm_force_make_(f_c * s, WM_R(0.0), f_c * ds);
}

WM_API wm_force wm_friction_viscous(wm_real c, wm_real v) { return wm_damper_linear(c, v); }

WM_API wm_status wm_stribeck_check(const wm_stribeck_t *p)
{
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->f_c) || !wm_isfinite(p->f_s) || !wm_isfinite(p->v_s) ||
        !wm_isfinite(p->c) || !wm_isfinite(p->v_eps))
        return WM_ENONFINITE;
    if (p->f_c < WM_R(0.0) || p->f_s < p->f_c || p->v_s <= WM_R(0.0) || p->c < WM_R(0.0) ||
        !(p->v_eps >= WM_WIDTH_MIN))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_force wm_friction_stribeck(const wm_stribeck_t *p, wm_real v)
{
    wm_real u = v / p->v_s, e = wm_exp(-u * u), ds;
    wm_real s = wm_sign_smooth(v, p->v_eps, &ds);
    wm_real level = p->f_c + (p->f_s - p->f_c) * e; /* Stribeck curve (Olsson et al. 1998) */
    /* d level/dv; zero once the exponential has underflowed (u/v_s may then be huge) */
    wm_real dlevel = e > WM_R(0.0) ? (p->f_s - p->f_c) * e * (WM_R(-2.0) * u / p->v_s) : WM_R(0.0);
    return wm_force_make_(level * s + p->c * v, WM_R(0.0), dlevel * s + level * ds + p->c);
}

WM_API wm_status wm_stiction_check(const wm_stiction_t *p)
{
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->f_static) || !wm_isfinite(p->f_kinetic) || !wm_isfinite(p->c) ||
        !wm_isfinite(p->v_stick))
        return WM_ENONFINITE;
    if (p->f_kinetic < WM_R(0.0) || p->f_static < p->f_kinetic || p->c < WM_R(0.0) ||
        p->v_stick < WM_R(0.0))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_force wm_friction_stiction(const wm_stiction_t *p, wm_stiction_state *st, wm_real v,
                                     wm_real f_applied)
{
    /* Karnopp (1985) switching friction */
    const int holds = wm_fabs(f_applied) <= p->f_static;
    const int crossed = wm_sign_(v) != wm_sign_(st->v_prev) && !wm_exactly_(st->v_prev, WM_R(0.0));
    wm_force r;
    if (st->mode == WM_SLIP && holds && (wm_fabs(v) <= p->v_stick || crossed))
        st->mode = WM_STICK;
    else if (st->mode == WM_STICK && !holds)
        st->mode = WM_SLIP;
    st->v_prev = v;
    if (st->mode == WM_STICK) return wm_force_make_(f_applied, WM_R(0.0), WM_R(0.0));
    /* slipping: the sign of v, or at v == 0 of the force that breaks the joint away */
    r.f = WM_R(wm_sign_(!wm_exactly_(v, WM_R(0.0)) ? v : f_applied)) * p->f_kinetic + p->c * v;
    r.df_dx = WM_R(0.0);
    r.df_dv = p->c;
    return r;
}

WM_API wm_status wm_fourier_check(const wm_fourier_t *p)
{
    int k;
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->a0) || !wm_isfinite(p->w)) return WM_ENONFINITE;
    for (k = 0; k < WM_FOURIER_MAX_TERMS; ++k) /* every entry, the unused ones too */
        if (!wm_isfinite(p->a[k]) || !wm_isfinite(p->b[k])) return WM_ENONFINITE;
    if (p->n < 0 || p->n > WM_FOURIER_MAX_TERMS) return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_real wm_fourier_eval(const wm_fourier_t *p, wm_real q, wm_real *d1, wm_real *d2)
{
    const wm_real c1 = wm_cos(p->w * q), s1 = wm_sin(p->w * q);
    wm_real ck = c1, sk = s1, f = p->a0, f1 = WM_R(0.0), f2 = WM_R(0.0);
    const int n = p->n < WM_FOURIER_MAX_TERMS ? p->n : WM_FOURIER_MAX_TERMS; /* clamped */
    int k;
    for (k = 1; k <= n; ++k) {
        const wm_real kw = WM_CAST(wm_real, k) * p->w;
        const wm_real a = p->a[k - 1], b = p->b[k - 1];
        wm_real cn;
        f += a * ck + b * sk;                   /* Toronto MHSc sec 5.2.2, Fourier series */
        f1 += kw * (b * ck - a * sk);           /* d/dq */
        f2 -= kw * kw * (a * ck + b * sk);      /* d2/dq2 */
        cn = ck * c1 - sk * s1;                 /* cos((k+1) wq) by angle addition */
        sk = sk * c1 + ck * s1;                 /* sin((k+1) wq) */
        ck = cn;
    }
    if (d1) *d1 = f1;
    if (d2) *d2 = f2;
    return f;
}

WM_API wm_force wm_friction_fourier(const wm_fourier_t *p, wm_real q)
{
    wm_real d1, f = wm_fourier_eval(p, q, &d1, NULL);
    return wm_force_make_(f, d1, WM_R(0.0));
}

WM_API wm_fourier_t wm_fourier_shift(const wm_fourier_t *p, wm_real dq)
{
    wm_fourier_t g = *p;
    int k;
    if (!wm_isfinite(dq)) return g;
    for (k = 0; k < p->n && k < WM_FOURIER_MAX_TERMS; ++k) {
        /* a cos(k w (q + dq)) + b sin(k w (q + dq)) = a' cos(k w q) + b' sin(k w q) */
        const wm_real ph = WM_CAST(wm_real, k + 1) * p->w * dq, c = wm_cos(ph), s = wm_sin(ph);
        g.a[k] = p->a[k] * c + p->b[k] * s;
        g.b[k] = p->b[k] * c - p->a[k] * s;
    }
    return g;
}

WM_API wm_status wm_fourier_fit(const wm_real *y, int n, wm_real period, int n_terms,
                                wm_fourier_t *out)
{
    int i, k;
    if (!y || !out) return WM_EINVAL;
    if (n_terms < 0 || n_terms > WM_FOURIER_MAX_TERMS || n <= 2 * n_terms) return WM_EDOMAIN;
    if (!wm_isfinite(period) || !(period > WM_R(0.0))) return WM_EDOMAIN;
    out->n = n_terms;
    out->w = WM_R(2.0) * WM_PI / period;
    if (!wm_isfinite(out->w)) return WM_ERANGE; /* a period too short to represent 2 pi / T */
    out->a0 = WM_R(0.0);
    for (k = 0; k < WM_FOURIER_MAX_TERMS; ++k) out->a[k] = out->b[k] = WM_R(0.0);
    for (i = 0; i < n; ++i) {
        if (!wm_isfinite(y[i])) return WM_ENONFINITE;
        out->a0 += y[i];
    }
    out->a0 /= WM_CAST(wm_real, n);
    for (k = 1; k <= n_terms; ++k) {
        /* discrete Fourier sums: a_k = 2/n sum y cos(2 pi k i / n), b_k likewise with sin */
        wm_real a = WM_R(0.0), b = WM_R(0.0);
        for (i = 0; i < n; ++i) {
            wm_real ph = WM_R(2.0) * WM_PI * WM_CAST(wm_real, WM_CAST(long, k) * i % n) / WM_CAST(wm_real, n);
            a += y[i] * wm_cos(ph);
            b += y[i] * wm_sin(ph);
        }
        /* n > 2 n_terms keeps every harmonic below Nyquist, where the factor is 2/n */
        out->a[k - 1] = WM_R(2.0) * a / WM_CAST(wm_real, n);
        out->b[k - 1] = WM_R(2.0) * b / WM_CAST(wm_real, n);
    }
    /* samples near the largest real overflow the sums */
    return wm_fourier_check(out) == WM_OK ? WM_OK : WM_ERANGE;
}

/* ---- contact ---- */
WM_API wm_status wm_hunt_crossley_check(const wm_hunt_crossley_t *p)
{
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->k) || !wm_isfinite(p->n) || !wm_isfinite(p->lambda))
        return WM_ENONFINITE;
    if (p->k < WM_R(0.0) || p->n < WM_R(1.0) || p->lambda < WM_R(0.0)) return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_force wm_contact_hunt_crossley(const wm_hunt_crossley_t *p, wm_real d, wm_real d_dot)
{
    wm_real dn1, dn, f;
    if (!(d > WM_R(0.0))) return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    dn1 = wm_pow(d, p->n - WM_R(1.0));
    dn = dn1 * d;
    f = dn * (p->k + p->lambda * d_dot); /* Hunt & Crossley 1975 */
    if (f <= WM_R(0.0)) return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    return wm_force_make_(f, p->n * dn1 * (p->k + p->lambda * d_dot), p->lambda * dn);
}

WM_API wm_force wm_contact_friction(wm_real mu, wm_real v_eps, wm_real f_n, wm_real v_t)
{
    wm_real ds, s = wm_sign_smooth(v_t, v_eps, &ds); /* Coulomb's law, regularised */
    return wm_force_make_(-mu * f_n * s, -mu * s, -mu * f_n * ds);
}

WM_API wm_vec2 wm_contact_force_partials(wm_force normal, wm_force friction, wm_real *dF_dp,
                                         wm_real *dF_dv)
{
    const wm_real dn_dpz = -normal.df_dx, dn_dvz = -normal.df_dv; /* d = ground - p.z */
    if (dF_dp) { /* rows: F_x = f_t, F_z = f_n; columns: x, z */
        dF_dp[0] = WM_R(0.0);
        dF_dp[1] = friction.df_dx * dn_dpz;
        dF_dp[2] = WM_R(0.0);
        dF_dp[3] = dn_dpz;
    }
    if (dF_dv) {
        dF_dv[0] = friction.df_dv;
        dF_dv[1] = friction.df_dx * dn_dvz;
        dF_dv[2] = WM_R(0.0);
        dF_dv[3] = dn_dvz;
    }
    return wm_vec2_make(friction.f, normal.f);
}

WM_API wm_status wm_circle_check(const wm_circle_t *c)
{
    if (!c) return WM_EINVAL;
    if (!wm_isfinite(c->attach.x) || !wm_isfinite(c->attach.z) || !wm_isfinite(c->r))
        return WM_ENONFINITE;
    return c->r > WM_R(0.0) ? WM_OK : WM_EDOMAIN;
}

WM_API wm_circle_contact wm_contact_circle(const wm_circle_t *c, wm_vec2 origin, wm_real theta,
                                           wm_vec2 v, wm_real omega, wm_real ground_z)
{
    wm_circle_contact out;
    /* Unal eqs 1-2: the centre is r along the attachment frame's local z */
    wm_vec2 local_center = wm_vec2_make(c->attach.x, c->attach.z + c->r);
    wm_vec2 r_center = wm_vec2_rotate(local_center, theta);
    wm_vec2 r_point;
    out.center = wm_vec2_add(origin, r_center);
    /* Unal eqs 3-7: the closest point lies r against the ground normal (0, 1) */
    out.point = wm_vec2_make(out.center.x, out.center.z - c->r);
    out.dz = out.point.z - ground_z; /* Unal eq 10 */
    out.d = -out.dz;
    r_point = wm_vec2_sub(out.point, origin);
    out.v_point = wm_vec2_point_velocity(v, omega, r_point); /* Unal eq 9 at the point */
    out.d_dot = -out.v_point.z;
    return out;
}

WM_API wm_force wm_contact_walkmech_normal(wm_real k, wm_real l, wm_real dz, wm_real vz)
{
    const int damped = vz >= WM_R(0.0);
    wm_real f;
    if (!(dz < WM_R(0.0))) return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    f = -k * dz + (damped ? l * vz : WM_R(0.0)); /* Unal eq 11 as printed */
    if (f < WM_R(0.0)) return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    return wm_force_make_(f, -k, damped ? l : WM_R(0.0));
}

WM_API wm_force wm_contact_walkmech_friction(wm_real mu, wm_real dz, wm_real vx)
{
    if (!(dz < WM_R(0.0))) return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    return wm_force_make_(mu * vx * dz, mu * vx, mu * dz); /* Unal eq 12 as printed */
}

/* ---- PD torque ---- */
WM_API wm_status wm_pd_check(const wm_pd_t *p)
{
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->kp) || !wm_isfinite(p->kd) || !wm_isfinite(p->tau_max))
        return WM_ENONFINITE;
    if (p->kp < WM_R(0.0) || p->kd < WM_R(0.0) || p->tau_max < WM_R(0.0)) return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_force wm_pd_torque(const wm_pd_t *p, wm_real q_ref, wm_real qd_ref, wm_real q,
                             wm_real qd)
{
    wm_real tau = p->kp * (q_ref - q) + p->kd * (qd_ref - qd); /* Toronto MHSc eq 4 */
    if (p->tau_max > WM_R(0.0) && wm_fabs(tau) > p->tau_max)
        return wm_force_make_(tau > WM_R(0.0) ? p->tau_max : -p->tau_max, WM_R(0.0), WM_R(0.0));
    return wm_force_make_(tau, -p->kp, -p->kd);
}

/* ---- actuators ---- */
WM_API wm_status wm_dc_motor_check(const wm_dc_motor_t *m)
{
    if (!m) return WM_EINVAL;
    if (!wm_isfinite(m->resistance) || !wm_isfinite(m->inductance) || !wm_isfinite(m->ke) ||
        !wm_isfinite(m->kt) || !wm_isfinite(m->rotor_inertia) || !wm_isfinite(m->viscous) ||
        !wm_isfinite(m->coulomb) || !wm_isfinite(m->speed_eps) || !wm_isfinite(m->v_supply))
        return WM_ENONFINITE;
    if (!(m->resistance > WM_R(0.0)) || !(m->inductance >= WM_R(1e-9)) || !(m->ke > WM_R(0.0)) ||
        !(m->kt > WM_R(0.0)) || m->rotor_inertia < WM_R(0.0) || m->viscous < WM_R(0.0) ||
        m->coulomb < WM_R(0.0) || !(m->speed_eps >= WM_WIDTH_MIN) || !(m->v_supply > WM_R(0.0)))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_dc_motor_out wm_dc_motor_eval(const wm_dc_motor_t *m, wm_real v, wm_real i,
                                        wm_real omega)
{
    wm_dc_motor_out o;
    wm_real dsgn, friction;
    const int limited = !(wm_fabs(v) < m->v_supply);
    o.voltage = wm_clamp(v, -m->v_supply, m->v_supply);
    /* L di/dt = v - R i - ke omega: the armature circuit */
    o.di_dt = (o.voltage - m->resistance * i - m->ke * omega) / m->inductance;
    o.ddi_di = -m->resistance / m->inductance;
    o.ddi_domega = -m->ke / m->inductance;
    o.ddi_dv = limited ? WM_R(0.0) : WM_R(1.0) / m->inductance;
    /* the friction of bearings and brushes: viscous plus regularised Coulomb */
    friction = m->viscous * omega + m->coulomb * wm_sign_smooth(omega, m->speed_eps, &dsgn);
    o.torque = m->kt * i - friction;
    o.dtorque_di = m->kt;
    o.dtorque_domega = -(m->viscous + m->coulomb * dsgn);
    o.p_electric = o.voltage * i;
    o.p_copper = m->resistance * i * i;
    o.p_friction = friction * omega;
    o.p_shaft = o.torque * omega;
    return o;
}

/* The transmission law of the gearbox and the ballscrew: out = ratio eta in, with eta = eta_f
   while the input drives (in and speed of one sign) and 1 / eta_b while the output drives,
   blended by the smooth sign of the speed in the input's direction. */
static wm_force wm_transmission_(wm_real ratio, wm_real eff_f, wm_real eff_b, wm_real eps,
                                 wm_real in, wm_real speed)
{
    const wm_real dir = in < WM_R(0.0) ? WM_R(-1.0) : WM_R(1.0);
    const wm_real mid = WM_R(0.5) * (eff_f + WM_R(1.0) / eff_b);
    const wm_real half = WM_R(0.5) * (eff_f - WM_R(1.0) / eff_b);
    wm_real ds, s = wm_sign_smooth(dir * speed, eps, &ds);
    const wm_real eta = mid + half * s;
    return wm_force_make_(ratio * eta * in, ratio * eta, ratio * wm_fabs(in) * half * ds);
}

/* Its inverse: in = out / (ratio eta), the same eta (the input's sign is the output's). */
static wm_force wm_transmission_inverse_(wm_real ratio, wm_real eff_f, wm_real eff_b, wm_real eps,
                                         wm_real out, wm_real speed)
{
    const wm_real sign = out < WM_R(0.0) ? WM_R(-1.0) : WM_R(1.0);
    const wm_force unit = wm_transmission_(ratio, eff_f, eff_b, eps, sign, speed);
    const wm_real gain = wm_fabs(unit.df_dx); /* ratio eta > 0, unless it underflowed */
    if (!(gain > WM_R(0.0))) return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0));
    /* d(out / g)/d speed = -out g' / g^2, with g' = |unit.df_dv| signed as unit.df_dv */
    return wm_force_make_(out / gain, WM_R(1.0) / gain, -wm_fabs(out) * unit.df_dv / (gain * gain));
}

/* The transmission's own parameters, finite (the ballscrew's ratio is derived from its lead):
   a ratio and efficiencies within the bounds the law computes in, a width >= WM_WIDTH_MIN. */
static wm_status wm_transmission_check_(wm_real ratio, wm_real eff_f, wm_real eff_b, wm_real eps)
{
    if (!(ratio >= WM_TRANSMISSION_RATIO_MIN) || ratio > WM_TRANSMISSION_RATIO_MAX ||
        !(eff_f >= WM_EFFICIENCY_MIN) || eff_f > WM_R(1.0) || !(eff_b >= WM_EFFICIENCY_MIN) ||
        eff_b > WM_R(1.0) || !(eps >= WM_WIDTH_MIN))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_status wm_gear_check(const wm_gear_t *g)
{
    wm_status st;
    if (!g) return WM_EINVAL;
    if (!wm_isfinite(g->backlash) || !wm_isfinite(g->stiffness) || !wm_isfinite(g->damping) ||
        !wm_isfinite(g->ratio) || !wm_isfinite(g->eff_forward) || !wm_isfinite(g->eff_backward) ||
        !wm_isfinite(g->speed_eps))
        return WM_ENONFINITE;
    if ((st = wm_transmission_check_(g->ratio, g->eff_forward, g->eff_backward, g->speed_eps)) !=
        WM_OK)
        return st;
    if (g->backlash < WM_R(0.0) || g->stiffness < WM_R(0.0) || g->damping < WM_R(0.0))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_force wm_gear_output_torque(const wm_gear_t *g, wm_real tau_in, wm_real omega_out)
{
    return wm_transmission_(g->ratio, g->eff_forward, g->eff_backward, g->speed_eps, tau_in,
                            omega_out);
}

WM_API wm_force wm_gear_input_torque(const wm_gear_t *g, wm_real tau_out, wm_real omega_out)
{
    return wm_transmission_inverse_(g->ratio, g->eff_forward, g->eff_backward, g->speed_eps,
                                    tau_out, omega_out);
}

WM_API wm_force wm_gear_backlash_torque(const wm_gear_t *g, wm_real twist, wm_real twist_rate)
{
    const wm_real half = WM_R(0.5) * g->backlash;
    if (twist > half) /* in contact on the driving flank */
        return wm_force_make_(g->stiffness * (twist - half) + g->damping * twist_rate, g->stiffness,
                              g->damping);
    if (twist < -half)
        return wm_force_make_(g->stiffness * (twist + half) + g->damping * twist_rate, g->stiffness,
                              g->damping);
    return wm_force_make_(WM_R(0.0), WM_R(0.0), WM_R(0.0)); /* inside the play */
}

WM_API wm_status wm_ballscrew_check(const wm_ballscrew_t *b)
{
    wm_status st;
    if (!b) return WM_EINVAL;
    if (!wm_isfinite(b->screw_inertia) || !wm_isfinite(b->carriage_mass) || !wm_isfinite(b->lead) ||
        !wm_isfinite(b->eff_forward) || !wm_isfinite(b->eff_backward) || !wm_isfinite(b->speed_eps))
        return WM_ENONFINITE;
    if (!(b->lead > WM_R(0.0))) return WM_EDOMAIN;
    /* the ratio the laws use, 2 pi / lead, is the one bounded */
    if ((st = wm_transmission_check_(wm_ballscrew_ratio(b), b->eff_forward, b->eff_backward,
                                     b->speed_eps)) != WM_OK)
        return st;
    if (b->screw_inertia < WM_R(0.0) || b->carriage_mass < WM_R(0.0)) return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_real wm_ballscrew_ratio(const wm_ballscrew_t *b)
{
    return WM_R(2.0) * WM_PI / b->lead;
}

WM_API wm_force wm_ballscrew_force(const wm_ballscrew_t *b, wm_real tau_screw, wm_real v)
{
    return wm_transmission_(wm_ballscrew_ratio(b), b->eff_forward, b->eff_backward, b->speed_eps,
                            tau_screw, v);
}

WM_API wm_force wm_ballscrew_torque(const wm_ballscrew_t *b, wm_real force, wm_real v)
{
    return wm_transmission_inverse_(wm_ballscrew_ratio(b), b->eff_forward, b->eff_backward,
                                    b->speed_eps, force, v);
}

/* ---- PI and the servo cascade ---- */
WM_API wm_status wm_pi_check(const wm_pi_t *p)
{
    if (!p) return WM_EINVAL;
    if (!wm_isfinite(p->kp) || !wm_isfinite(p->ki) || !wm_isfinite(p->limit)) return WM_ENONFINITE;
    if (p->kp < WM_R(0.0) || p->ki < WM_R(0.0) || p->limit < WM_R(0.0)) return WM_EDOMAIN;
    return WM_OK;
}

static wm_real wm_pi_raw_(const wm_pi_t *p, const wm_pi_state *s, wm_real error, wm_real ff)
{
    return ff + p->kp * error + p->ki * s->integral;
}

WM_API wm_real wm_pi_output(const wm_pi_t *p, const wm_pi_state *s, wm_real error, wm_real ff)
{
    const wm_real u = wm_pi_raw_(p, s, error, ff);
    return p->limit > WM_R(0.0) ? wm_clamp(u, -p->limit, p->limit) : u;
}

WM_API wm_real wm_pi_integrand(const wm_pi_t *p, const wm_pi_state *s, wm_real error,
                               wm_real ff)
{
    const wm_real u = wm_pi_raw_(p, s, error, ff);
    /* conditional integration: hold while saturated and the error drives further out */
    if (p->limit > WM_R(0.0) &&
        ((u > p->limit && error > WM_R(0.0)) || (u < -p->limit && error < WM_R(0.0))))
        return WM_R(0.0);
    return error;
}

WM_API wm_real wm_pi_step(const wm_pi_t *p, wm_pi_state *s, wm_real error, wm_real ff,
                          wm_real dt)
{
    wm_real u, di;
    if (!wm_isfinite(s->integral)) s->integral = WM_R(0.0); /* a spoiled state restarts */
    /* a non-finite input is a glitch even where the limit would clamp its output */
    if (!wm_isfinite(error) || !wm_isfinite(ff) || !wm_isfinite(dt)) return WM_R(0.0);
    u = wm_pi_output(p, s, error, ff);
    di = dt * wm_pi_integrand(p, s, error, ff);
    /* a non-finite input (a sensor glitch) gives no output and leaves the integral alone */
    if (!wm_isfinite(u) || !wm_isfinite(di)) return WM_R(0.0);
    s->integral += di;
    return u;
}

WM_API wm_status wm_servo_check(const wm_servo_t *c)
{
    wm_status st;
    if (!c) return WM_EINVAL;
    if (!wm_isfinite(c->kp_position) || !wm_isfinite(c->ke_ratio)) return WM_ENONFINITE;
    if ((st = wm_pi_check(&c->velocity)) != WM_OK || (st = wm_pi_check(&c->current)) != WM_OK)
        return st;
    if (c->kp_position < WM_R(0.0) || c->ke_ratio < WM_R(0.0)) return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_status wm_servo_design(const wm_dc_motor_t *m, wm_real ratio, wm_real torque_per_amp,
                                 wm_real inertia, wm_real bw_current, wm_real bw_velocity,
                                 wm_real bw_position, wm_real i_max, wm_servo_t *out)
{
    wm_status st;
    wm_servo_t c;
    if (!m || !out) return WM_EINVAL;
    if ((st = wm_dc_motor_check(m)) != WM_OK) return st;
    if (!wm_isfinite(ratio) || !wm_isfinite(torque_per_amp) || !wm_isfinite(inertia) ||
        !wm_isfinite(bw_current) || !wm_isfinite(bw_velocity) || !wm_isfinite(bw_position) ||
        !wm_isfinite(i_max))
        return WM_ENONFINITE;
    if (!(ratio > WM_R(0.0)) || !(torque_per_amp > WM_R(0.0)) || !(inertia > WM_R(0.0)) ||
        !(bw_position > WM_R(0.0)) || !(bw_velocity >= WM_R(3.0) * bw_position) ||
        !(bw_current >= WM_R(3.0) * bw_velocity) || !(i_max > WM_R(0.0)))
        return WM_EDOMAIN;
    c.current.kp = m->inductance * bw_current; /* pole-zero cancellation of R + L s */
    c.current.ki = m->resistance * bw_current; /* the PI's zero at R / L */
    c.current.limit = m->v_supply;
    c.velocity.kp = inertia * bw_velocity / torque_per_amp; /* crossover at bw_velocity */
    c.velocity.ki = c.velocity.kp * bw_velocity / WM_R(5.0); /* its zero at bw_velocity / 5 */
    c.velocity.limit = i_max;
    c.kp_position = bw_position;
    c.ke_ratio = m->ke * ratio;
    if ((st = wm_servo_check(&c)) != WM_OK) return WM_ERANGE;
    *out = c;
    return WM_OK;
}

WM_API wm_servo_out wm_servo_eval(const wm_servo_t *c, const wm_servo_state *s,
                                  const wm_servo_in *in)
{
    wm_servo_out o;
    wm_real e;
    o.qd_target = in->qd_ref + c->kp_position * (in->q_ref - in->q); /* position: P + rate */
    e = o.qd_target - in->qd;
    o.i_ref = wm_pi_output(&c->velocity, &s->velocity, e, in->i_ff);
    o.d_velocity_integral = wm_pi_integrand(&c->velocity, &s->velocity, e, in->i_ff);
    e = o.i_ref - in->i;
    o.voltage = wm_pi_output(&c->current, &s->current, e, c->ke_ratio * in->qd); /* + back-EMF */
    o.d_current_integral = wm_pi_integrand(&c->current, &s->current, e, c->ke_ratio * in->qd);
    return o;
}

WM_API wm_servo_out wm_servo_step(const wm_servo_t *c, wm_servo_state *s, const wm_servo_in *in,
                                  wm_real dt)
{
    wm_servo_out o;
    /* a non-finite input is a glitch even where the limits would clamp the outputs */
    const int glitch = !wm_isfinite(in->q_ref) || !wm_isfinite(in->qd_ref) ||
                       !wm_isfinite(in->i_ff) || !wm_isfinite(in->q) || !wm_isfinite(in->qd) ||
                       !wm_isfinite(in->i) || !wm_isfinite(dt);
    if (!wm_isfinite(s->velocity.integral)) s->velocity.integral = WM_R(0.0);
    if (!wm_isfinite(s->current.integral)) s->current.integral = WM_R(0.0);
    o = wm_servo_eval(c, s, in);
    if (glitch || !wm_isfinite(o.voltage) || !wm_isfinite(o.d_velocity_integral) ||
        !wm_isfinite(o.d_current_integral)) {
        o.qd_target = o.i_ref = o.voltage = WM_R(0.0); /* a glitch never reaches the motor */
        o.d_velocity_integral = o.d_current_integral = WM_R(0.0);
        return o;
    }
    s->velocity.integral += dt * o.d_velocity_integral;
    s->current.integral += dt * o.d_current_integral;
    return o;
}


/* ---- WalkMECH ---- */
/* Fills *p with the defaults (the leg's default builds its device in place with it, which keeps
   that function's frame under 1 KiB even at -O0). */
/* ---- parameter defaults (their sources are in the declarations) ---- */
WM_API wm_dc_motor_t wm_dc_motor_default(void)
{
    wm_dc_motor_t m;
    m.resistance = WM_R(1.13);        /* maxon RE 40, 48 V winding */
    m.inductance = WM_R(0.33e-3);
    m.kt = WM_R(0.0603);
    m.ke = m.kt;
    m.rotor_inertia = WM_R(137e-7);   /* 137 g cm^2 */
    m.viscous = WM_R(0.0);
    m.coulomb = WM_R(0.0603) * WM_R(0.0686); /* kt times the no-load current */
    m.speed_eps = WM_R(1.0);
    m.v_supply = WM_R(48.0);
    return m;
}

WM_API wm_gear_t wm_gear_default(void)
{
    wm_gear_t g;
    g.ratio = WM_R(160.0);
    g.eff_forward = WM_R(0.70);
    g.eff_backward = WM_R(0.60);
    g.speed_eps = WM_R(0.01);
    g.backlash = WM_R(0.0);
    g.stiffness = WM_R(2e4);
    g.damping = WM_R(20.0);
    return g;
}

WM_API wm_ballscrew_t wm_ballscrew_default(void)
{
    wm_ballscrew_t b;
    b.lead = WM_R(0.005);
    b.eff_forward = WM_R(0.90);
    b.eff_backward = WM_R(0.80);
    b.speed_eps = WM_R(0.001);
    b.screw_inertia = WM_R(2.525e-5); /* 1/2 m r^2, m = pi r^2 0.5 m 7850 kg/m^3, r = 8 mm */
    b.carriage_mass = WM_R(8.0);
    return b;
}

WM_API wm_pi_t wm_pi_default(void)
{
    wm_pi_t p;
    p.kp = WM_R(1.0);
    p.ki = WM_R(0.0);
    p.limit = WM_R(0.0);
    return p;
}

WM_API wm_mb_t wm_mb_default(void)
{
    wm_mb_t m;
    m.n = 0;
    m.body = NULL;
    m.base = WM_MB_FIXED;
    m.base_mass = m.base_inertia = WM_R(0.0);
    m.base_com = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    m.gravity = WM_R(9.81);
    return m;
}

WM_API wm_spring_t wm_spring_default(void)
{
    wm_spring_t p;
    p.k = p.x0 = p.preload = WM_R(0.0);
    p.mode = WM_SPRING_BIDIRECTIONAL;
    return p;
}

WM_API wm_progressive_t wm_progressive_default(void)
{
    wm_progressive_t p;
    int i;
    p.n_stages = 3; /* Unal sec III-B */
    p.x0 = WM_R(0.0);
    p.k_low = WM_R(5e3);
    for (i = 0; i < WM_PROGRESSIVE_MAX_STAGES; ++i) p.k[i] = p.s[i] = WM_R(0.0);
    p.k[0] = WM_R(10e3);
    p.k[1] = WM_R(20e3);
    p.k[2] = WM_R(40e3);
    p.s[1] = WM_R(0.01);
    p.s[2] = WM_R(0.02);
    return p;
}

WM_API wm_coulomb_viscous_t wm_coulomb_viscous_default(void)
{
    wm_coulomb_viscous_t p;
    p.a_comp = p.b_comp = p.a_ext = p.b_ext = WM_R(0.0);
    p.v_eps = WM_R(1e-5);
    p.passive_clamp = 0;
    return p;
}

WM_API wm_stribeck_t wm_stribeck_default(void)
{
    wm_stribeck_t p;
    p.f_c = p.f_s = p.c = WM_R(0.0);
    p.v_s = WM_R(0.01);
    p.v_eps = WM_R(1e-4);
    return p;
}

WM_API wm_stiction_t wm_stiction_default(void)
{
    wm_stiction_t p;
    p.f_static = WM_R(0.25);
    p.f_kinetic = WM_R(0.2);
    p.c = WM_R(0.0);
    p.v_stick = WM_R(1e-3);
    return p;
}

WM_API wm_fourier_t wm_fourier_default(void)
{
    wm_fourier_t p;
    int k;
    p.n = 0;
    p.a0 = WM_R(0.0);
    p.w = WM_R(1.0);
    for (k = 0; k < WM_FOURIER_MAX_TERMS; ++k) p.a[k] = p.b[k] = WM_R(0.0);
    return p;
}

WM_API wm_hunt_crossley_t wm_hunt_crossley_default(void)
{
    wm_hunt_crossley_t p;
    p.k = WM_R(2e6);
    p.n = WM_R(1.5);
    p.lambda = WM_R(2e6);
    return p;
}

WM_API wm_circle_t wm_circle_default(void)
{
    wm_circle_t c;
    c.attach = wm_vec2_make(WM_R(-0.05), WM_R(-0.08));
    c.r = WM_R(0.02);
    return c;
}

WM_API wm_pd_t wm_pd_default(void)
{
    wm_pd_t p;
    p.kp = WM_R(600.0);
    p.kd = WM_R(40.0);
    p.tau_max = WM_R(0.0);
    return p;
}

static inline void wm_walkmech_fill_default_(wm_walkmech_t *p_)
{
#define p (*p_)
    p.c2 = wm_progressive_default(); /* Unal sec III-B */
    p.c2_printed = 0;
    p.c3_k = WM_R(100e3);   /* with a 5 cm lever: 250 N m/rad, about a human ankle's in stance */
    p.c3_x0 = WM_R(0.0);
    p.c3_lever = WM_R(0.05);
    p.cl_k = WM_R(200.0);
    p.cl_ratio = WM_R(1.0);
    p.cl_by_clock = 0;      /* Unal sec III-C: heel-off to toe-off, as the prototype is built */
    p.cl_on = WM_R(0.44);   /* Unal sec III-C: about 44-60 % of the stride */
    p.cl_off = WM_R(0.60);
    p.slider_back_outer = WM_R(-0.06);
    p.slider_back_inner = WM_R(-0.05);
    p.slider_front_inner = WM_R(0.03);
    p.slider_front_outer = WM_R(0.05);
    p.release_ankle = WM_R(0.0);
    p.heel = wm_circle_default(); /* heel 5 cm behind, 8 cm below */
    p.toe.attach = wm_vec2_make(WM_R(0.15), WM_R(-0.08));
    p.toe.r = WM_R(0.015);
    p.contact_printed = 0;
    p.ground_k = WM_R(1e5);
    p.ground_l = WM_R(500.0);
    p.ground_mu = WM_R(500.0);
    p.ground_hc = wm_hunt_crossley_default(); /* Lankarani-Nikravesh: e ~ 0.5 at 0.6 m/s */
    p.ground_mu_coulomb = WM_R(0.8);
    p.ground_v_eps = WM_R(0.05);
#undef p
}

WM_API wm_walkmech_t wm_walkmech_default(void)
{
    wm_walkmech_t p;
    wm_walkmech_fill_default_(&p);
    return p;
}

WM_API wm_status wm_walkmech_check(const wm_walkmech_t *p)
{
    wm_status st;
    if (!p) return WM_EINVAL;
    if ((st = wm_progressive_check(&p->c2)) != WM_OK) return st;
    if ((st = wm_hunt_crossley_check(&p->ground_hc)) != WM_OK) return st;
    if ((st = wm_circle_check(&p->heel)) != WM_OK) return st;
    if ((st = wm_circle_check(&p->toe)) != WM_OK) return st;
    if (!wm_isfinite(p->c3_k) || !wm_isfinite(p->c3_x0) || !wm_isfinite(p->c3_lever) ||
        !wm_isfinite(p->cl_k) || !wm_isfinite(p->cl_ratio) || !wm_isfinite(p->cl_on) ||
        !wm_isfinite(p->cl_off) || !wm_isfinite(p->slider_back_outer) ||
        !wm_isfinite(p->slider_back_inner) || !wm_isfinite(p->slider_front_inner) ||
        !wm_isfinite(p->slider_front_outer) || !wm_isfinite(p->release_ankle) ||
        !wm_isfinite(p->ground_k) ||
        !wm_isfinite(p->ground_l) || !wm_isfinite(p->ground_mu) ||
        !wm_isfinite(p->ground_mu_coulomb) || !wm_isfinite(p->ground_v_eps))
        return WM_ENONFINITE;
    if (p->c3_k < WM_R(0.0) || !(p->c3_lever > WM_R(0.0)) || p->cl_k < WM_R(0.0) ||
        p->cl_on < WM_R(0.0) || p->cl_off > WM_R(1.0) || !(p->cl_on < p->cl_off) ||
        p->ground_mu < WM_R(0.0) ||
        !(p->slider_back_outer <= p->slider_back_inner) ||
        !(p->slider_back_inner < p->slider_front_inner) ||
        !(p->slider_front_inner <= p->slider_front_outer) || p->ground_k < WM_R(0.0) || p->ground_l < WM_R(0.0) ||
        p->ground_mu_coulomb < WM_R(0.0) || !(p->ground_v_eps >= WM_WIDTH_MIN))
        return WM_EDOMAIN;
    return WM_OK;
}

WM_API wm_force wm_walkmech_c2(const wm_walkmech_t *p, wm_real x)
{
    return p->c2_printed ? wm_spring_progressive_printed(&p->c2, x) : wm_spring_progressive(&p->c2, x);
}

static inline wm_real wm_half_sq_pos_(wm_real u) { return u > WM_R(0.0) ? WM_R(0.5) * u * u : WM_R(0.0); }

WM_API wm_real wm_walkmech_c2_energy(const wm_walkmech_t *p, wm_real x)
{
    /* the integral from x0 of the continuous law (reading 1), term by term */
    const wm_progressive_t *c = &p->c2;
    wm_real e = WM_R(0.5) * c->k[0] * (x - c->x0) * (x - c->x0);
    int i;
    for (i = 1; i < wm_stages_(c); ++i)
        e += c->k[i] * (wm_half_sq_pos_(x - c->s[i]) - wm_half_sq_pos_(c->x0 - c->s[i]));
    e += (c->k_low - c->k[0]) * (wm_half_sq_pos_(c->s[0] - x) - wm_half_sq_pos_(c->s[0] - c->x0));
    return e;
}

WM_API wm_force wm_walkmech_c3(const wm_walkmech_t *p, wm_real x, wm_real *energy)
{
    wm_force f;
    f.df_dv = WM_R(0.0);
    if (!(x > WM_R(0.0))) { /* Unal sec III-B: F_C3 = k4 (x - x0), x > 0 */
        f.f = f.df_dx = WM_R(0.0);
        if (energy) *energy = WM_R(0.0);
        return f;
    }
    f.f = p->c3_k * (x - p->c3_x0);
    f.df_dx = p->c3_k;
    /* from x = 0 (where the law starts) to x */
    if (energy) *energy = WM_R(0.5) * p->c3_k * ((x - p->c3_x0) * (x - p->c3_x0) - p->c3_x0 * p->c3_x0);
    return f;
}

WM_API int wm_walkmech_cl_window(const wm_walkmech_t *p, wm_real phase)
{
    return phase >= p->cl_on && phase < p->cl_off; /* Unal sec III-C */
}

WM_API int wm_walkmech_cl_trigger(wm_walkmech_cl_state *s, int heel_on, int toe_on, wm_real ankle)
{
    int engage; /* Unal sec III-C: between heel-off and toe-off (our reading of the trigger) */
    if (!s) return 0;
    if (heel_on) s->armed = 1;
    engage = s->engaged ? toe_on != 0 : (s->armed && !heel_on && toe_on && ankle > WM_R(0.0));
    if (s->engaged && !engage) s->armed = 0; /* toe-off */
    return engage;
}

WM_API wm_real wm_walkmech_cl_torques(const wm_walkmech_t *p, const wm_walkmech_cl_state *s,
                                      wm_real knee, wm_real ankle, wm_real *tau_knee,
                                      wm_real *tau_ankle)
{
    wm_real delta;
    if (!s->engaged) {
        if (tau_knee) *tau_knee = WM_R(0.0);
        if (tau_ankle) *tau_ankle = WM_R(0.0);
        return WM_R(0.0);
    }
    delta = p->cl_ratio * (knee - s->knee_ref) + (ankle - s->ankle_ref); /* conditional spring */
    if (tau_knee) *tau_knee = -p->cl_ratio * p->cl_k * delta;
    if (tau_ankle) *tau_ankle = -p->cl_k * delta; /* plantarflexing when delta > 0 */
    return WM_R(0.5) * p->cl_k * delta * delta;
}

WM_API wm_real wm_walkmech_cl_set(const wm_walkmech_t *p, wm_walkmech_cl_state *s, int engage,
                                  wm_real knee, wm_real ankle)
{
    wm_real released = WM_R(0.0);
    if (engage && !s->engaged) {
        s->knee_ref = knee;
        s->ankle_ref = ankle;
    } else if (!engage && s->engaged) {
        released = wm_walkmech_cl_torques(p, s, knee, ankle, NULL, NULL);
    }
    s->engaged = engage != 0;
    return released;
}

WM_API wm_walkmech_slider_mode wm_walkmech_slider_logic(const wm_walkmech_t *p, wm_real ankle,
                                                        int coupling_pulling, wm_real u)
{
    wm_walkmech_slider_mode m; /* Unal sec III-D */
    m.back_inner = coupling_pulling && u <= p->slider_back_inner;
    m.front_inner = !m.back_inner && ankle < p->release_ankle && u >= p->slider_front_inner;
    return m;
}

WM_API void wm_walkmech_slider_bounds(const wm_walkmech_t *p, wm_walkmech_slider_mode m,
                                      wm_real *back, wm_real *front)
{
    *back = m.front_inner ? p->slider_front_inner : p->slider_back_outer;
    *front = m.back_inner ? p->slider_back_inner : p->slider_front_outer;
}

WM_API wm_walkmech_contact wm_walkmech_foot_contact(const wm_walkmech_t *p, wm_vec2 ankle,
                                                    wm_real theta, wm_vec2 v, wm_real omega,
                                                    wm_real ground_z)
{
    wm_walkmech_contact out;
    const wm_circle_t *circles[2];
    int i;
    circles[0] = &p->heel;
    circles[1] = &p->toe;
    out.force = wm_vec2_make(WM_R(0.0), WM_R(0.0));
    out.moment = out.power = WM_R(0.0);
    for (i = 0; i < 2; ++i) {
        wm_circle_contact c = wm_contact_circle(circles[i], ankle, theta, v, omega, ground_z);
        wm_real fn, ft;
        wm_vec2 f;
        if (p->contact_printed) { /* Unal eqs 11-12, vz the point's vertical velocity */
            fn = wm_contact_walkmech_normal(p->ground_k, p->ground_l, c.dz, c.v_point.z).f;
            ft = wm_contact_walkmech_friction(p->ground_mu, c.dz, c.v_point.x).f;
        } else {
            fn = wm_contact_hunt_crossley(&p->ground_hc, c.d, c.d_dot).f;
            ft = wm_contact_friction(p->ground_mu_coulomb, p->ground_v_eps, fn, c.v_point.x).f;
        }
        f = wm_vec2_make(ft, fn);
        out.force = wm_vec2_add(out.force, f);
        out.moment += wm_vec2_cross(wm_vec2_sub(c.point, ankle), f);
        out.power += wm_vec2_dot(f, c.v_point);
        if (i == 0) {
            out.heel_n = fn;
            out.heel_d = c.d;
        } else {
            out.toe_n = fn;
            out.toe_d = c.d;
        }
    }
    return out;
}

#endif /* WM_DECLARATIONS_ONLY */

#ifdef __cplusplus
}
#endif

#endif /* WALKMECH_H */

/*
   LICENSE (MIT)
   Copyright (c) 2026 the walkmech authors
   Permission is hereby granted, free of charge, to any person obtaining a copy of this software
   and associated documentation files (the "Software"), to deal in the Software without
   restriction, including without limitation the rights to use, copy, modify, merge, publish,
   distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the
   Software is furnished to do so, subject to the following conditions: The above copyright
   notice and this permission notice shall be included in all copies or substantial portions of
   the Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
   IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A
   PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE
   LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR
   OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS
   IN THE SOFTWARE.
*/
