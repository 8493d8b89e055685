/* rheology.h on synthetic stress-strain curves with known answers: a linear
 * solid (G0, sigma_py exact), a peak then a plateau (gamma_c at the peak,
 * G0, sigma_py, peak = 1), a soft solid that stays at 0 and rises into a
 * noisy plateau (gamma_c at the plateau's onset, gamma_half mid-rise,
 * peak = 0), a broad maximum lower than the noise above its shoulder
 * (gamma_c at the shoulder, well before the peak), the same answers at
 * half the strain increment, the rows that end an increment, and the
 * refusals. */
#include "testlib.h"

#include "anerr.h"
#include "rheology.h"

#include <stdlib.h>

#define NMAX 2000
static double g[NMAX], s[NMAX], work[NMAX];
static char err[256];
static const rheo_opts_t opts = {0.05, 0.025, 2.5, 3.0, 2.0};

/* the strains 0, dg, ..., 3 accumulated as vmsim does (rounding included) */
static int strains(double dg)
{
    int n = 0;
    double x = 0.0;
    while (x <= 3.0 + 1e-9 && n < NMAX) {
        g[n++] = x;
        x += dg;
    }
    return n;
}

static double peaked(double x)
{
    if (x <= 0.3) return x;                          /* G0 = 1 up to the peak 0.3 */
    if (x <= 0.6) return 0.3 - (x - 0.3) / 3.0;      /* down to 0.2 at 0.6 */
    return 0.2;
}

static double soft(double x)
{
    double base = x < 0.8 ? 0.0 : x < 1.2 ? 0.5 * (x - 0.8) : 0.2;
    /* a deterministic wiggle on the plateau, amplitude 0.01 */
    return base + (x >= 1.2 ? 0.01 * sin(6.283185307179586 * x / 0.07) : 0.0);
}

/* Rises with slope 1 to 0.3 at 0.3, creeps up to 0.305 at 1.0, falls to a
 * plateau 0.2 with a wiggle of amplitude 0.02 (the noise) from 1.5 on. */
static double broad(double x)
{
    if (x <= 0.3) return x;
    if (x <= 1.0) return 0.3 + 0.005 * (x - 0.3) / 0.7;
    if (x <= 1.5) return 0.305 - 0.105 * (x - 1.0) / 0.5;
    return 0.2 + 0.02 * sin(6.283185307179586 * x / 0.2);
}

static void linear_solid(void)
{
    int n = strains(0.01);
    for (int i = 0; i < n; i++) s[i] = 0.2 + 0.5 * g[i];
    rheo_result_t r;
    CHECK(rheo_measure(g, s, n, &opts, work, &r, err, sizeof err) == AN_OK, "%s", err);
    CHECK_CLOSE(r.G0, 0.5, 1e-9);
    CHECK_CLOSE(r.G0_intercept, 0.2, 1e-9);
    CHECK(r.G0_points == 6, "G0 over 0 .. 0.05: %d points", r.G0_points);
    CHECK(r.n == 301, "n = %d", r.n);
    CHECK(r.py_points == 51, "2.5 .. 3: %d points", r.py_points);
    CHECK_CLOSE(r.sigma_py, 0.2 + 0.5 * 2.75, 1e-9);
    CHECK_CLOSE(r.sigma0, 0.2, 1e-12);
}

static void peak_then_plateau_at(double dg)
{
    int n = strains(dg);
    for (int i = 0; i < n; i++) s[i] = peaked(g[i]);
    rheo_result_t r;
    CHECK(rheo_measure(g, s, n, &opts, work, &r, err, sizeof err) == AN_OK, "%s", err);
    CHECK_CLOSE(r.G0, 1.0, 1e-9);
    CHECK_CLOSE(r.sigma_py, 0.2, 1e-12);
    CHECK(r.noise < 1e-12, "noise %g on a flat plateau", r.noise);
    /* the running mean of half-width h over a tent rising with slope 1 and
     * falling with slope 1/3 peaks where both window ends are level:
     * x - h = 0.3 - (x + h - 0.3) / 3, x = 0.3 + h / 2 (to within a grid step) */
    double xs = 0.3 + opts.smooth / 2;
    CHECK(fabs(r.gamma_c - xs) <= dg + 1e-9, "gamma_c = %g, smoothed peak at %g (dg %g)", r.gamma_c,
          xs, dg);
    CHECK(fabs(r.gamma_peak - xs) <= dg + 1e-9, "gamma_peak = %g", r.gamma_peak);
    /* the running mean over +-0.025 of the apex lowers it by at most 0.025 */
    CHECK(r.sigma_max <= 0.3 && r.sigma_max > 0.29, "sigma_max = %g", r.sigma_max);
    CHECK(r.peak == 1, "a peak above the plateau");
    CHECK(fabs(r.gamma_half - 0.15) <= 0.011, "gamma_half = %g", r.gamma_half);
}

static void broad_maximum_at(double dg)
{
    int n = strains(dg);
    for (int i = 0; i < n; i++) s[i] = broad(g[i]);
    rheo_result_t r;
    CHECK(rheo_measure(g, s, n, &opts, work, &r, err, sizeof err) == AN_OK, "%s", err);
    /* the wiggle survives the running mean (its period 0.2 is 4 windows) */
    CHECK(r.noise > 0.01 && r.noise < 0.02, "noise %g", r.noise);
    CHECK(fabs(r.gamma_peak - 1.0) <= 0.025 + dg, "gamma_peak = %g", r.gamma_peak);
    /* on the slope-1 rise the running mean is the curve itself, so the
     * first strain within 2 noise of sigma_max is sigma_max - 2 noise */
    double shoulder = r.sigma_max - 2.0 * r.noise;
    CHECK(shoulder < 0.3, "the level %g is on the rise", shoulder);
    CHECK(fabs(r.gamma_c - shoulder) <= dg + 1e-9, "gamma_c = %g, expected %g (dg %g)", r.gamma_c,
          shoulder, dg);
    CHECK(r.gamma_c < r.gamma_peak - 0.5, "gamma_c %g well before the peak %g", r.gamma_c,
          r.gamma_peak);
}

static void broad_maximum(void)
{
    broad_maximum_at(0.01);
    broad_maximum_at(0.005);
}

static void peak_then_plateau(void)
{
    peak_then_plateau_at(0.01);
    peak_then_plateau_at(0.005);  /* every window is in strain: the same answers */
}

static void soft_solid_at(double dg)
{
    int n = strains(dg);
    for (int i = 0; i < n; i++) s[i] = soft(g[i]);
    rheo_result_t r;
    CHECK(rheo_measure(g, s, n, &opts, work, &r, err, sizeof err) == AN_OK, "%s", err);
    CHECK(fabs(r.G0) < 1e-12, "G0 = %g in the soft range", r.G0);
    CHECK(fabs(r.sigma_py - 0.2) < 0.003, "sigma_py = %g", r.sigma_py);
    CHECK(r.noise > 0 && r.noise < 0.01, "noise = %g", r.noise);
    CHECK(fabs(r.gamma_c - 1.2) <= 0.05, "gamma_c = %g, the plateau starts at 1.2 (dg %g)",
          r.gamma_c, dg);
    CHECK(r.peak == 0, "no peak above the plateau");
    CHECK(fabs(r.gamma_half - 1.0) <= 0.03, "gamma_half = %g, mid-rise at 1.0", r.gamma_half);
}

static void soft_solid(void)
{
    soft_solid_at(0.01);
    soft_solid_at(0.005);
}

/* rows every 10 time units, an increment every 100 from t = 1000: the
 * state at 1000 (gamma 0), then the last row of each strain; a final
 * increment cut short is dropped */
static void increment_ends(void)
{
    double t[64], gm[64];
    long idx[64];
    long S = 0;
    double x = 0.0;
    for (int k = 0; k <= 30; k++) {        /* rows at 1000, 1010, ..., 1300 */
        t[S] = 1000.0 + 10.0 * k;
        gm[S] = x;
        S++;
        if (k % 10 == 0) x += 0.01;        /* raised right after the row at 1000, 1100, ... */
    }
    int n = rheo_increment_ends(t, gm, S, 100.0, idx);
    CHECK(n == 4, "n = %d (0 at 1000, 0.01 at 1100, 0.02 at 1200, 0.03 at 1300)", n);
    long want[4] = {0, 10, 20, 30};
    for (int i = 0; i < n && i < 4; i++) CHECK(idx[i] == want[i], "idx[%d] = %ld", i, idx[i]);
    /* cut the run at 1250: the increment from 1200 is not complete */
    n = rheo_increment_ends(t, gm, 26, 100.0, idx);
    CHECK(n == 3 && idx[2] == 20, "cut short: n = %d", n);
    /* no shear at all: one point, the first state */
    for (int i = 0; i < 10; i++) gm[i] = 0.0;
    n = rheo_increment_ends(t, gm, 10, 100.0, idx);
    CHECK(n == 1 && idx[0] == 9, "unsheared: n = %d", n);
}

static void refusals(void)
{
    rheo_result_t r;
    CHECK(rheo_measure(g, s, 0, &opts, work, &r, err, sizeof err) == AN_EINPUT, "n = 0");
    double gg[3] = {0, 0.02, 0.01}, ss[3] = {0, 0, 0};
    CHECK(rheo_measure(gg, ss, 3, &opts, work, &r, err, sizeof err) == AN_EINPUT,
          "decreasing strain");
    double gn[2] = {0, 0.01}, sn[2] = {0, NAN};
    CHECK(rheo_measure(gn, sn, 2, &opts, work, &r, err, sizeof err) == AN_EINPUT, "NaN stress");
    rheo_opts_t bad = opts;
    bad.py_to = bad.py_from;
    CHECK(rheo_measure(gn, ss, 2, &bad, work, &r, err, sizeof err) == AN_EINPUT, "empty window");
}

int main(void)
{
    RUN(linear_solid);
    RUN(peak_then_plateau);
    RUN(soft_solid);
    RUN(broad_maximum);
    RUN(increment_ends);
    RUN(refusals);
    TESTS_DONE();
}
