/* testlib.h - the smallest test harness that still says what failed.
 *
 * CHECK(cond, fmt, ...) records one check; a failing one prints where and
 * why.  TEST_CASE(name) { ... } groups checks; each case prints one line
 * "PASS: file:name" or "FAIL: file:name", which tests/run.sh counts. */
#ifndef VM_TESTLIB_H
#define VM_TESTLIB_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int tl_case_failed, tl_cases_failed, tl_cases_run;
static const char *tl_case_name;

#define CHECK(cond, ...)                                                        \
    do {                                                                        \
        if (!(cond)) {                                                          \
            tl_case_failed = 1;                                                 \
            fprintf(stdout, "  %s:%d: check failed: %s: ", __FILE__, __LINE__,  \
                    #cond);                                                     \
            fprintf(stdout, __VA_ARGS__);                                       \
            fprintf(stdout, "\n");                                              \
        }                                                                       \
    } while (0)

/* |a - b| <= tol * max(1, |b|) */
#define CHECK_CLOSE(a, b, tol)                                                  \
    do {                                                                        \
        double tl_a_ = (a), tl_b_ = (b);                                        \
        double tl_s_ = fabs(tl_b_) > 1.0 ? fabs(tl_b_) : 1.0;                   \
        CHECK(fabs(tl_a_ - tl_b_) <= (tol) * tl_s_, "%s = %.17g, %s = %.17g",    \
              #a, tl_a_, #b, tl_b_);                                            \
    } while (0)

#define RUN(fn)                                                                 \
    do {                                                                        \
        tl_case_failed = 0;                                                     \
        tl_case_name = #fn;                                                     \
        fn();                                                                   \
        tl_cases_run++;                                                         \
        if (tl_case_failed) tl_cases_failed++;                                  \
        printf("%s: %s:%s\n", tl_case_failed ? "FAIL" : "PASS", __FILE__,       \
               tl_case_name);                                                   \
        fflush(stdout);                                                         \
    } while (0)

#define TESTS_DONE() return tl_cases_failed ? 1 : 0

#endif
