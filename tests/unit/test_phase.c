/* test_phase.c - phase-diagram states and lines on synthetic grids whose
 * boundaries are known in closed form, and the power-law fit on synthetic
 * power laws (src/analysis/phase.h, powerfit.h). */
#include "phase.h"
#include "powerfit.h"
#include "testlib.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <stdlib.h>

#define NP 11
#define NA 13

/* A synthetic diagram with straight boundaries, every field linear (or
 * log-linear for v) on each side, so that interpolation is exact:
 *   q   = 0.1 + 0.4 (ab - 1)                 IN at ab = 1.25 for every P0
 *   T   = 0.25 (3.8 - P0)                    G at P0 = 3.8 - T_min / 0.25 = 3.76
 *   dev_ref(P0) = 0.2 (the passive value)
 *   dev = 0.2 (1 - 0.5 (P0 - Pm(ab)))        dev / dev_ref = 0.5 at P0 = Pm + 1
 *         with Pm(ab) = 0.5 + 0.5 ab: the L line is P0 = 1.5 + 0.5 ab
 *   v   = 5e-4 10^(2 (ab - 2 - 0.1 P0))     SP at ab = 2 + 0.1 P0 */
static double P0v[NP], abv[NA];
static phase_point_t pts[NP * NA];

static void make_grid(phase_grid_t *g)
{
    int i, j;
    for (i = 0; i < NP; i++) P0v[i] = -0.5 + 0.5 * i;       /* -0.5 .. 4.5 */
    for (j = 0; j < NA; j++) abv[j] = 0.25 * j;             /* 0 .. 3 */
    for (j = 0; j < NA; j++)
        for (i = 0; i < NP; i++) {
            phase_point_t *p = &pts[j * NP + i];
            double P0 = P0v[i], ab = abv[j];
            p->P0 = P0;
            p->ab = ab;
            p->q = 0.1 + 0.4 * (ab - 1);
            p->T = 0.25 * (3.8 - P0);
            p->dev_ref = 0.2;
            p->dev = 0.2 * (1 - 0.5 * (P0 - (0.5 + 0.5 * ab)));
            p->v = 5e-4 * pow(10, 2 * (ab - 2 - 0.1 * P0));
            p->ok = 1;
        }
    g->nP0 = NP;
    g->nab = NA;
    g->P0 = P0v;
    g->ab = abv;
    g->pt = pts;
}

static void test_classify_rules(void)
{
    phase_rules_t r;
    phase_point_t p = {1, 2, 0.5, 1e-3, 0.5, 0.3, 0.2, 1};
    phase_rules_default(&r);
    CHECK(r.q_min == 0.2 && r.v_min == 5e-4 && r.T_min == 0.01 && r.dev_frac == 0.5, "defaults (the paper's cuts, src/analysis/thresholds.h)");
    CHECK(phase_classify(&p, &r) == PHASE_PLASTIC_SOLID, "flowing, stressed, nematic");
    p.v = 1e-4;
    CHECK(phase_classify(&p, &r) == PHASE_SOFT_SOLID, "at rest");
    p.dev = 0.09;
    CHECK(phase_classify(&p, &r) == PHASE_LIQUID, "stress below half the passive");
    p.q = 0.1;
    CHECK(phase_classify(&p, &r) == PHASE_ISO_SOLID, "no order");
    p.v = 1e-3;
    CHECK(phase_classify(&p, &r) == PHASE_ISO_FLOW, "no order, flowing: not one of the five");
    CHECK(!strcmp(phase_state_name(PHASE_ISO_FLOW), "iso_flowing"), "its name");
    p.v = 1e-4;
    p.T = 0.005;
    CHECK(phase_classify(&p, &r) == PHASE_GAS, "no tension, whatever else");
    p.T = 0.5;
    p.q = 0.5;
    p.dev_ref = NAN;
    CHECK(phase_classify(&p, &r) == PHASE_NONE, "nematic without a reference stress: undecided");
    p.ok = 0;
    CHECK(phase_classify(&p, &r) == PHASE_NONE, "no data");
    CHECK(!strcmp(phase_state_name(PHASE_LIQUID), "liquid") && !strcmp(phase_line_name(PHASE_LINE_G), "G"), "names");
}

static void test_lines_known(void)
{
    phase_grid_t g;
    phase_rules_t r;
    phase_xy_t out[64];
    int n, k, i;
    make_grid(&g);
    phase_rules_default(&r);
    n = phase_line(&g, &r, PHASE_LINE_IN, out, 64);
    CHECK(n == NP, "IN: one point per P0 (%d)", n);
    for (k = 0; k < n; k++) CHECK_CLOSE(out[k].ab, 1.25, 1e-12);
    n = phase_line(&g, &r, PHASE_LINE_G, out, 64);
    CHECK(n == NA, "G: one point per ab (%d)", n);
    for (k = 0; k < n; k++) CHECK_CLOSE(out[k].P0, 3.76, 1e-12);
    /* L: P0 = 1.5 + 0.5 ab in every nematic row (ab >= 1.25), all of them
     * below G (3.76): rows 1.25 .. 3 */
    n = phase_line(&g, &r, PHASE_LINE_L, out, 64);
    for (k = 0; k < n; k++) CHECK_CLOSE(out[k].P0, 1.5 + 0.5 * out[k].ab, 1e-12);
    CHECK(n == 8 && out[0].ab == 1.25 && out[n - 1].ab == 3, "L rows 1.25..2.5 (n %d, first %g)", n,
          n ? out[0].ab : NAN);
    /* SP: ab = 2 + 0.1 P0, only in the columns where both sides are solids:
     * P0 below L at that ab, i.e. P0 < 1.5 + 0.5 ab */
    n = phase_line(&g, &r, PHASE_LINE_SP, out, 64);
    CHECK(n > 3, "SP found in %d columns", n);
    for (k = 0; k < n; k++) {
        CHECK_CLOSE(out[k].ab, 2 + 0.1 * out[k].P0, 1e-9);
        CHECK(out[k].P0 < 1.5 + 0.5 * out[k].ab, "SP point (%g, %g) inside the solid", out[k].P0, out[k].ab);
    }
    /* a missing point: the crossing is taken between the points that have
     * data on either side of it (exact here: q is linear) */
    for (i = 0; i < NP * NA; i++)
        if (pts[i].ab == 1.25 && pts[i].P0 == 1) pts[i].ok = 0;
    n = phase_line(&g, &r, PHASE_LINE_IN, out, 64);
    CHECK(n == NP, "IN with a hole: still one point per P0 (%d)", n);
    for (k = 0; k < n; k++)
        CHECK_CLOSE(out[k].ab, 1.25, 1e-12);
}

static void test_cross(void)
{
    phase_xy_t a[3] = {{0, 0}, {1, 1}, {2, 2}}, b[2] = {{0, 2}, {2, 0}}, x;
    phase_xy_t c[2] = {{3, 0}, {3, 1}}, d[2] = {{5, 5}, {6, 5}};
    int ex, i;
    CHECK(phase_cross(a, 3, b, 2, &x, &ex) == 1 && !ex, "interior crossing");
    CHECK_CLOSE(x.P0, 1, 1e-12);
    CHECK_CLOSE(x.ab, 1, 1e-12);
    /* a vertical segment at P0 = 3 below the diagonal's end: both extended */
    CHECK(phase_cross(a, 3, c, 2, &x, &ex) == 1 && ex, "extrapolated crossing");
    CHECK_CLOSE(x.P0, 3, 1e-12);
    CHECK_CLOSE(x.ab, 3, 1e-12);
    /* parallel lines never cross */
    {
        phase_xy_t e[2] = {{0, 1}, {1, 2}};
        CHECK(phase_cross(a, 2, e, 2, &x, &ex) == 0 && isnan(x.P0), "parallel");
    }
    /* the synthetic diagram's triple points: IN (ab = 1.25) meets L
     * (P0 = 1.5 + 0.5 ab) at P0 = 2.125, and G (3.76) at P0 = 3.76 */
    {
        phase_grid_t g;
        phase_rules_t r;
        phase_xy_t in[64], l[64], gg[64];
        int nin, nl, ng;
        make_grid(&g);
        phase_rules_default(&r);
        nin = phase_line(&g, &r, PHASE_LINE_IN, in, 64);
        nl = phase_line(&g, &r, PHASE_LINE_L, l, 64);
        ng = phase_line(&g, &r, PHASE_LINE_G, gg, 64);
        CHECK(phase_cross(in, nin, l, nl, &x, &ex) == 1, "IN meets L");
        CHECK_CLOSE(x.P0, 2.125, 1e-9);
        CHECK_CLOSE(x.ab, 1.25, 1e-9);
        CHECK(phase_cross(in, nin, gg, ng, &x, &ex) == 1 && !ex, "IN meets G inside the grid");
        CHECK_CLOSE(x.P0, 3.76, 1e-9);
        CHECK_CLOSE(x.ab, 1.25, 1e-9);
        CHECK(phase_grid_contains(&g, x), "the crossing is in the grid's box");
        {   /* the box's corners are in, a step beyond any edge and NaN are out */
            phase_xy_t lo = {g.P0[0], g.ab[0]}, hi = {g.P0[g.nP0 - 1], g.ab[g.nab - 1]};
            phase_xy_t o1 = {hi.P0 + 1e-9, 1}, o2 = {1, lo.ab - 1e-9}, o3 = {NAN, 1};
            CHECK(phase_grid_contains(&g, lo) && phase_grid_contains(&g, hi), "box corners");
            CHECK(!phase_grid_contains(&g, o1) && !phase_grid_contains(&g, o2) && !phase_grid_contains(&g, o3),
                  "outside the box");
            /* the box is that of the points with data: without the top row
             * of activities (runs not made), its corner is outside */
            for (i = 0; i < g.nP0; i++) g.pt[(g.nab - 1) * g.nP0 + i].ok = 0;
            CHECK(!phase_grid_contains(&g, hi), "a row without data widens nothing");
            for (i = 0; i < g.nP0; i++) g.pt[(g.nab - 1) * g.nP0 + i].ok = 1;
        }
    }
    CHECK(phase_cross(a, 3, d, 2, &x, &ex) == 1 && ex && fabs(x.P0 - 5) < 1e-12, "far extension (%g)", x.P0);
    CHECK_CLOSE(phase_interp(0, 0, 2, 4, 1), 0.5, 1e-15);
}

/* power laws: exact, and with known log-normal noise */
static void test_powerfit(void)
{
    double x[40], y[40], sum = 0, sum2 = 0;
    powerfit_t f;
    int i, rep, within = 0;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    for (i = 0; i < 8; i++) {
        x[i] = 0.1 * pow(1.5, i);
        y[i] = 2.5 * pow(x[i], -0.5);
    }
    CHECK(powerfit(x, y, 8, &f) == 0 && f.n == 8, "fit");
    CHECK_CLOSE(f.p, -0.5, 1e-12);
    CHECK_CLOSE(f.A, 2.5, 1e-12);
    CHECK(f.p_se < 1e-12 && f.rms < 1e-12, "exact law: no error (%g)", f.p_se);
    /* skipped points: x <= 0, y <= 0, NaN */
    x[8] = 0;
    y[8] = 1;
    x[9] = 1;
    y[9] = -1;
    x[10] = NAN;
    y[10] = 1;
    CHECK(powerfit(x, y, 11, &f) == 0 && f.n == 8, "bad points skipped (n %d)", f.n);
    CHECK_CLOSE(f.p, -0.5, 1e-12);
    /* two points: exact line, no error estimate */
    CHECK(powerfit(x, y, 2, &f) == 0 && isnan(f.p_se), "two points");
    CHECK(powerfit(x, y, 1, &f) == -1 && isnan(f.p), "one point fails");
    /* noise: ln y = ln A + p ln x + N(0, s); the independent estimate of the
     * slope's error is s / sqrt(sum (ln x - mean)^2).  Over 200 repetitions
     * the fitted p lies within 2 p_se of the truth about 95% of the time and
     * p_se scatters about that value. */
    {
        double s = 0.05, mx = 0, sxx = 0, expect;
        int n = 20;
        for (i = 0; i < n; i++) x[i] = 0.1 + 0.1 * i;
        for (i = 0; i < n; i++) mx += log(x[i]) / n;
        for (i = 0; i < n; i++) sxx += (log(x[i]) - mx) * (log(x[i]) - mx);
        expect = s / sqrt(sxx);
        gsl_rng_set(rng, 7);
        for (rep = 0; rep < 200; rep++) {
            for (i = 0; i < n; i++) y[i] = 0.8 * pow(x[i], -0.5) * exp(gsl_ran_gaussian(rng, s));
            powerfit(x, y, n, &f);
            if (fabs(f.p + 0.5) < 2 * f.p_se) within++;
            sum += f.p_se;
            sum2 += f.p;
        }
        CHECK(within >= 180 && within <= 199, "coverage of 2 p_se: %d of 200", within);
        CHECK(fabs(sum / 200 / expect - 1) < 0.05, "mean p_se %g vs %g", sum / 200, expect);
        CHECK(fabs(sum2 / 200 + 0.5) < 3 * expect / sqrt(200.0), "unbiased: mean p %g", sum2 / 200);
    }
    gsl_rng_free(rng);
}

int main(void)
{
    RUN(test_classify_rules);
    RUN(test_lines_known);
    RUN(test_cross);
    RUN(test_powerfit);
    TESTS_DONE();
}
