/* check.h - walkmech's own test harness: a handful of CHECK macros and a closing line
   "N passed, M failed" (exit status non-zero on failure). Values are compared in double so
   that the float build of the library is measured, not the harness. */
#ifndef WM_CHECK_H
#define WM_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_passed_, check_failed_;
static const char *check_section_ = "";

/* Tolerance that fits the build: TOL(double_build, float_build). */
#ifdef WM_FLOAT
#define TOL(d, f) (f)
#else
#define TOL(d, f) (d)
#endif

static inline void check_report_(int ok, const char *what, const char *file, int line)
{
    if (ok) {
        ++check_passed_;
        return;
    }
    ++check_failed_;
    printf("FAIL %s:%d [%s] %s\n", file, line, check_section_, what);
}

static inline void check_near_(double a, double b, double tol, const char *ea, const char *eb,
                        const char *file, int line)
{
    int ok = isfinite(a) && isfinite(b) && fabs(a - b) <= tol;
    check_report_(ok, "near", file, line);
    if (!ok) printf("     %s = %.17g\n     %s = %.17g\n     |diff| = %.3g > tol %.3g\n", ea, a,
                    eb, b, fabs(a - b), tol);
}

static inline void check_rel_(double a, double b, double rel, const char *ea, const char *eb,
                       const char *file, int line)
{
    double scale = fabs(b) > 0.0 ? fabs(b) : 1.0;
    int ok = isfinite(a) && isfinite(b) && fabs(a - b) <= rel * scale;
    check_report_(ok, "relative", file, line);
    if (!ok) printf("     %s = %.17g\n     %s = %.17g\n     rel diff = %.3g > %.3g\n", ea, a, eb,
                    b, fabs(a - b) / scale, rel);
}

#define SECTION(name) (check_section_ = (name))
#define CHECK(cond) check_report_(!!(cond), #cond, __FILE__, __LINE__)
#define CHECK_NEAR(a, b, tol) \
    check_near_((double)(a), (double)(b), (double)(tol), #a, #b, __FILE__, __LINE__)
#define CHECK_REL(a, b, rel) \
    check_rel_((double)(a), (double)(b), (double)(rel), #a, #b, __FILE__, __LINE__)
#define CHECK_EQ_INT(a, b) check_report_((long)(a) == (long)(b), #a " == " #b, __FILE__, __LINE__)

/* d(EXPR)/d(VAR) at AT by central difference with step H, against DERIV within TOL
   (absolute, scaled by max(1, |DERIV|)). EXPR is written in terms of the variable VAR. */
#define CHECK_DERIV(EXPR, VAR, AT, H, DERIV, TOL_)                                            \
    do {                                                                                      \
        wm_real VAR, check_fp_, check_fm_;                                                    \
        double check_d_ = (double)(DERIV), check_fd_;                                         \
        VAR = (AT) + (H);                                                                     \
        check_fp_ = (EXPR);                                                                   \
        VAR = (AT) - (H);                                                                     \
        check_fm_ = (EXPR);                                                                   \
        check_fd_ = ((double)check_fp_ - (double)check_fm_) / (2.0 * (double)(H));             \
        check_near_(check_fd_, check_d_, (double)(TOL_) * (fabs(check_d_) > 1.0 ? fabs(check_d_) : 1.0), \
                    "finite difference of " #EXPR, #DERIV, __FILE__, __LINE__);               \
    } while (0)

static inline int check_summary_(void)
{
    printf("%d passed, %d failed\n", check_passed_, check_failed_);
    return check_failed_ ? 1 : 0;
}
#define CHECK_DONE() check_summary_()

#endif
