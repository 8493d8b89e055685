/* Correlation functions: the block-pair search against a brute-force
 * double loop (rmax = L/2 and well below, sheared boxes), the sqrt-free
 * binning against the rule, the same bits for any thread count and with
 * or without AVX2, and known answers (rigid translation, uniform and
 * random Q). */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "correlations.h"
#include "frames.h"
#include "geom.h"
#include "synth.h"
#include "velocity.h"

#include <gsl/gsl_rng.h>
#include <stdlib.h>
#include <unistd.h>

static char err[512];
static char dir[256];

/* Brute force: every pair, minimum image by box_min_image_far. */
static void brute(const box_t *b, int N, const double *x, const double *y, const double *vx,
                  const double *vy, const double *qx, const double *qy, double dr, int nb,
                  double *cv, double *cq, double *np)
{
    double *sv = calloc((size_t)nb, sizeof(double)), *sq = calloc((size_t)nb, sizeof(double));
    for (int k = 0; k < nb; k++) np[k] = 0;
    for (int i = 0; i < N; i++)
        for (int j = i + 1; j < N; j++) {
            double dx = x[j] - x[i], dy = y[j] - y[i];
            box_min_image_far(b, &dx, &dy);
            double r = sqrt(dx * dx + dy * dy);
            int k = (int)ceil(r / dr) - 1;
            if (k < 0 || k >= nb) continue;
            sv[k] += vx[i] * vx[j] + vy[i] * vy[j];
            sq[k] += qx[i] * qx[j] + qy[i] * qy[j];
            np[k] += 1;
        }
    double nv = 0, nq = 0;
    for (int i = 0; i < N; i++) {
        nv += vx[i] * vx[i] + vy[i] * vy[i];
        nq += qx[i] * qx[i] + qy[i] * qy[i];
    }
    for (int k = 0; k < nb; k++) {
        cv[k] = np[k] > 0 ? sv[k] / np[k] / (nv / N) : NAN;
        cq[k] = np[k] > 0 ? sq[k] / np[k] / (nq / N) : NAN;
    }
    free(sv);
    free(sq);
}

static void block_search_equals_brute_force(void)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    struct {
        double Lx, Ly, gamma, dr, rmax;
        int N;
    } cases[] = {
        {20, 20, 0.0, 1.0, 10.0, 400},  {20, 20, 0.37, 1.0, 10.0, 400},
        {31, 17, -0.8, 0.5, 8.5, 500},  {30, 30, 0.1, 1.0, 4.0, 900},
        {6, 6, 0.5, 1.0, 3.0, 30},      {50, 40, 0.05, 2.0, 20.0, 1500},
        /* rmax well below L/2: only the blocks near each block are visited,
         * rows across the Lees-Edwards edge at the shifted columns */
        {40, 40, 0.37, 1.0, 5.0, 1600}, {45, 30, -0.45, 0.5, 4.0, 1350},
        {60, 60, 0.5, 1.0, 3.0, 3600},  {60, 48, -0.21, 1.0, 8.0, 2880},
    };
    for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
        int N = cases[t].N;
        box_t b = box_make(cases[t].Lx, cases[t].Ly, cases[t].gamma);
        double *d = malloc(sizeof(double) * 6 * (size_t)N);
        double *x = d, *y = d + N, *vx = d + 2 * N, *vy = d + 3 * N, *qx = d + 4 * N, *qy = d + 5 * N;
        for (int i = 0; i < N; i++) {
            x[i] = b.Lx * gsl_rng_uniform(r);
            y[i] = b.Ly * gsl_rng_uniform(r);
            /* smooth fields, so that the correlations are not all noise */
            vx[i] = cos(0.3 * y[i]) + 0.3 * gsl_rng_uniform(r);
            vy[i] = sin(0.2 * x[i]);
            qx[i] = cos(0.5 * x[i] + 0.1 * y[i]);
            qy[i] = gsl_rng_uniform(r) - 0.5;
        }
        corr_ws_t *w = corr_ws_alloc(N, cases[t].dr, cases[t].rmax);
        int nb = corr_nbins(w);
        CHECK(nb == (int)floor(cases[t].rmax / cases[t].dr + 1e-9), "nbins %d", nb);
        double cv[64], cq[64], np[64], bv[64], bq[64], bp[64];
        CHECK(corr_frame(w, &b, x, y, vx, vy, qx, qy, cv, cq, np) == 0, "corr_frame");
        brute(&b, N, x, y, vx, vy, qx, qy, cases[t].dr, nb, bv, bq, bp);
        for (int k = 0; k < nb; k++) {
            CHECK(np[k] == bp[k], "case %zu bin %d: %g pairs, brute force %g", t, k, np[k], bp[k]);
            if (bp[k] > 0) {
                CHECK_CLOSE(cv[k], bv[k], 1e-10);
                CHECK_CLOSE(cq[k], bq[k], 1e-10);
            }
        }
        /* a C_Q-only call leaves cv alone */
        cv[0] = 42;
        corr_frame(w, &b, x, y, NULL, NULL, qx, qy, cv, cq, NULL);
        CHECK(cv[0] == 42 && fabs(cq[0] - bq[0]) < 1e-10, "Q only");
        corr_ws_free(w);
        free(d);
    }
    /* rmax beyond half the box is refused */
    box_t b = box_make(10, 10, 0);
    corr_ws_t *w = corr_ws_alloc(4, 1.0, 6.0);
    double x[4] = {1, 2, 3, 4}, cv[8];
    CHECK(corr_frame(w, &b, x, x, x, x, x, x, cv, cv, NULL) == -1, "rmax 6 > L/2 = 5");
    corr_ws_free(w);
    gsl_rng_free(r);
}

/* The sqrt-free bin of r^2 (threshold table) is the rule's own
 * ceil(sqrt(r2) * (1/dr)) - 1, computed here the plain way, for r^2 on
 * and next to every bin edge (a few ulps either side) and at random. */
static int rule_bin(double r2, double dr, int nb)
{
    double t = sqrt(r2) * (1.0 / dr);
    double k = ceil(t) - 1.0;
    return k >= 0 && k < nb ? (int)k : nb;
}

static void bin_table_is_the_rule(void)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    double drs[] = {1.0, 0.5, 2.0, 0.3, 0.1, 1.0 / 3.0, 0.7, 0.05, 0.01};
    double rmaxs[] = {50.0, 8.5, 20.0, 15.0, 7.0, 5.0, 33.0, 12.0, 20.0};
    for (size_t c = 0; c < sizeof drs / sizeof drs[0]; c++) {
        corr_ws_t *w = corr_ws_alloc(10, drs[c], rmaxs[c]);
        int nb = corr_nbins(w), bad = 0, n = 0;
        for (int k = 0; k <= nb + 2; k++) {
            double e = k * drs[c], e2 = e * e;
            double probes[4] = {e2, e * e * (1 + 1e-15), (e * (1 + 1e-15)) * (e * (1 + 1e-15)),
                                (k + 0.5) * drs[c] * (k + 0.5) * drs[c]};
            for (int p = 0; p < 4; p++) {
                double v = probes[p];
                for (int u = 0; u < 6; u++) v = nextafter(v, 0.0);
                for (int u = 0; u < 13; u++, v = nextafter(v, INFINITY)) {
                    bad += corr_bin(w, v) != rule_bin(v, drs[c], nb);
                    n++;
                }
            }
        }
        for (int i = 0; i < 20000; i++) {
            double v = gsl_rng_uniform(r) * 1.2 * rmaxs[c];
            v = v * v;
            bad += corr_bin(w, v) != rule_bin(v, drs[c], nb);
            n++;
        }
        CHECK(corr_bin(w, 0.0) == nb, "r = 0 goes to the overflow bin");
        CHECK(corr_bin(w, 1e300) == nb, "far beyond rmax");
        CHECK(bad == 0, "dr %g: %d of %d squared distances binned differently", drs[c], bad, n);
        corr_ws_free(w);
    }
    gsl_rng_free(r);
}

/* C(R) is the same bit for bit for 1, 2, 3 and 5 threads, and with the
 * two-lane (SSE2) form of the pair loop instead of AVX2: random
 * positions in plain and sheared boxes, rmax = L/2 and less, some cells
 * extruded (NaN position) and some without a velocity (NaN). */
static void threads_give_identical_results(void)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    struct {
        double L, gamma, dr, rmax;
        int N;
    } cases[] = {{40, 0.0, 1.0, 20.0, 1600}, {30, 0.31, 0.5, 15.0, 900}, {45, -0.2, 1.0, 6.0, 2000}};
    for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
        int N = cases[t].N;
        box_t b = box_make(cases[t].L, cases[t].L, cases[t].gamma);
        double *d = malloc(sizeof(double) * 6 * (size_t)N);
        double *x = d, *y = d + N, *vx = d + 2 * N, *vy = d + 3 * N, *qx = d + 4 * N, *qy = d + 5 * N;
        for (int i = 0; i < N; i++) {
            x[i] = b.Lx * gsl_rng_uniform(r);
            y[i] = b.Ly * gsl_rng_uniform(r);
            vx[i] = gsl_rng_uniform(r) - 0.5;
            vy[i] = gsl_rng_uniform(r) - 0.5;
            qx[i] = gsl_rng_uniform(r) - 0.5;
            qy[i] = gsl_rng_uniform(r) - 0.5;
            if (i % 97 == 5) x[i] = y[i] = NAN;
            if (i % 89 == 7) vx[i] = vy[i] = NAN;
        }
        double ref[3][64], out[3][64];
        memset(ref, 0, sizeof ref);
        memset(out, 0, sizeof out);
        int nb = 0;
        int threads[5] = {1, 2, 3, 5, 2};
        for (int h = 0; h < 5; h++) {
            corr_ws_t *w = corr_ws_alloc(N, cases[t].dr, cases[t].rmax);
            corr_set_threads(w, threads[h]);
            if (h == 4) corr_use_avx2(w, 0); /* the two-lane form: the same bits */
            nb = corr_nbins(w);
            double(*o)[64] = h ? out : ref;
            CHECK(corr_frame(w, &b, x, y, vx, vy, qx, qy, o[0], o[1], o[2]) == 0, "corr_frame");
            if (h) CHECK(memcmp(ref, out, sizeof ref) == 0, "case %zu: %d threads%s differ from 1",
                         t, threads[h], h == 4 ? " without AVX2" : "");
            corr_ws_free(w);
        }
        double pairs = 0;
        for (int k = 0; k < nb; k++) pairs += ref[2][k];
        CHECK(pairs > 0 && !isnan(ref[0][nb - 1]), "case %zu: %g pairs", t, pairs);
        free(d);
    }
    gsl_rng_free(r);
}

static void summaries(void)
{
    double c[6] = {0.8, 0.6, 0.2, -0.2, -0.1, 0.3};
    /* labels 1..6; [2,4] -> bins 2, 3, 4 */
    CHECK_CLOSE(corr_mean_range(c, 6, 1.0, 2.0, 4.0), (0.6 + 0.2 - 0.2) / 3, 1e-15);
    CHECK_CLOSE(corr_first_zero(c, 6, 1.0), 3.5, 1e-15);
    double d[3] = {-0.5, 0.2, 0.1};
    CHECK_CLOSE(corr_first_zero(d, 3, 1.0), 1.0 / 1.5, 1e-15); /* from C(0) = 1 */
    double e[4] = {0.9, NAN, 0.5, 0.4};
    CHECK(isnan(corr_first_zero(e, 4, 1.0)), "no crossing");
    CHECK_CLOSE(corr_mean_range(e, 4, 1.0, 2.0, 4.0), 0.45, 1e-15);
    double g[4] = {0.9, NAN, -0.3, 0.4};
    CHECK_CLOSE(corr_first_zero(g, 4, 1.0), 1.0 + 0.9 / 1.2 * 2.0, 1e-15);
    CHECK_CLOSE(corr_first_zero(c, 6, 0.5), 1.75, 1e-15);
}

/* Mean C over the frames of a file, as vmanalyze does. */
static void file_corr(const char *path, double *cv, double *cq, int *nb)
{
    frames_t *f;
    CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    CHECK(frames_load(f, 0, err, sizeof err) == AN_OK, "%s", err);
    double rmax = floor(0.5 * fmin(f->m->box.Lx, f->m->box.Ly));
    corr_ws_t *w = corr_ws_alloc(f->N, 1.0, rmax);
    vel_ws_t *vw = vel_ws_alloc(f->N);
    *nb = corr_nbins(w);
    double a[64], b[64];
    for (int k = 0; k < *nb; k++) cv[k] = cq[k] = 0;
    for (int i = 0; i < f->F; i++) {
        CHECK(vel_frame(vw, f, i, err, sizeof err) == AN_OK, "%s", err);
        CHECK(corr_frame(w, &vw->box, vw->cx, vw->cy, vw->vx, vw->vy, vw->Qxx, vw->Qxy, a, b,
                         NULL) == 0,
              "corr_frame");
        for (int k = 0; k < *nb; k++) {
            cv[k] += a[k] / f->F;
            cq[k] += b[k] / f->F;
        }
    }
    vel_ws_free(vw);
    corr_ws_free(w);
    frames_close(f);
}

static void known_answers(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/c.h5", dir);
    double cv[64], cq[64];
    int nb;
    /* rigid translation across the Lees-Edwards boundary, uniform Q */
    synth_t s;
    synth_defaults(&s);
    s.N = 400;
    s.gamma = 0.3;
    s.frames = 4;
    s.vx = -2.5;
    s.vy = 7.0;
    s.q0 = 0.4;
    s.theta0 = 1.1;
    CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
    file_corr(path, cv, cq, &nb);
    CHECK(nb == 10, "nb %d", nb);
    for (int k = 0; k < nb; k++) {
        CHECK_CLOSE(cv[k], 1.0, 1e-10);
        CHECK_CLOSE(cq[k], 1.0, 1e-12);
    }
    /* independent random Q: C_Q ~ 0 beyond the first bin; a Voronoi
     * tissue has no centroid pairs closer than ~0.3 */
    double worst = 0;
    for (unsigned long seed = 1; seed <= 3; seed++) {
        s.qmode = SYNTH_Q_RANDOM;
        s.seed = seed;
        s.N = 900;
        s.frames = 2;
        CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
        file_corr(path, cv, cq, &nb);
        for (int k = 1; k < nb; k++) worst = fmax(worst, fabs(cq[k]));
        CHECK(fabs(cq[0]) < 0.15, "seed %lu: first bin %g", seed, cq[0]);
    }
    CHECK(worst < 0.06, "random Q: |C_Q| up to %g beyond the first bin", worst);
    remove(path);
}

int main(void)
{
    const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(dir, sizeof dir, "%s/test_analysis_corr.XXXXXX", base);
    if (!mkdtemp(dir)) {
        printf("FAIL: test_analysis_corr: cannot make a temporary directory\n");
        return 1;
    }
    RUN(block_search_equals_brute_force);
    RUN(bin_table_is_the_rule);
    RUN(threads_give_identical_results);
    RUN(summaries);
    RUN(known_answers);
    rmdir(dir);
    TESTS_DONE();
}
