/* Defect detection: the winding number, planted +-1/2 pairs found where
 * and as they were planted by both methods (plain and sheared boxes,
 * moving tissue, a rotated field, finer grids), none in a uniform field;
 * a shallow -1/2 core that the paper's rule misses and the plaquette rule
 * finds; plaquette charges balancing on random fields; the coarse-
 * graining against a direct sum, and its binned form bit for bit. */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "coarse.h"
#include "defects.h"
#include "frames.h"
#include "geom.h"
#include "synth.h"

#include <stdlib.h>
#include <unistd.h>

#define PI 3.14159265358979323846

static char err[512];
static char dir[256];

static void winding_numbers(void)
{
    /* a director field theta = s * phi sampled on a ring, s = +-1/2, 0, 1 */
    double s[5] = {0.5, -0.5, 0.0, 1.0, -1.0};
    for (int t = 0; t < 5; t++)
        for (int rot = 0; rot < 4; rot++) {
            double th[8];
            for (int n = 0; n < 8; n++) {
                double a = s[t] * (2 * PI * n / 8) + 0.7 * rot;
                th[n] = 0.5 * atan2(sin(2 * a), cos(2 * a)); /* into (-pi/2, pi/2] */
            }
            CHECK_CLOSE(defects_winding(th), s[t], 1e-12);
        }
    /* a jump larger than pi/2 between neighbours is corrected by pi */
    double th[8] = {1.5, -1.5, -1.5, -1.5, -1.5, -1.5, -1.5, -1.5};
    CHECK(fabs(defects_winding(th)) < 1e-12, "0.14 rad apart across the branch cut");
}

static void coarse_graining_is_a_weighted_mean(void)
{
    /* four cells around a point, one beyond rcut; periodic images count */
    box_t b = box_make(10, 10, 0.0);
    double cx[5] = {0.2, 9.9, 0.5, 9.7, 5.0}, cy[5] = {0.3, 0.1, 9.6, 9.8, 5.0};
    double a[5] = {1, 2, 3, 4, 100}, bv[5] = {0, 1, 0, 1, 100};
    cg_kernel_t k = {0.8, 2.4};
    double A, B;
    double sw = cg_point(&k, &b, 5, cx, cy, a, bv, 0.0, 0.0, &A, &B);
    double w[4], sa = 0, sb = 0, s = 0;
    for (int i = 0; i < 4; i++) {
        double dx = cx[i] > 5 ? cx[i] - 10 : cx[i], dy = cy[i] > 5 ? cy[i] - 10 : cy[i];
        w[i] = exp(-(dx * dx + dy * dy) / (2 * 0.64));
        s += w[i];
        sa += w[i] * a[i];
        sb += w[i] * bv[i];
    }
    CHECK_CLOSE(sw, s, 1e-14);
    CHECK_CLOSE(A, sa / s, 1e-14);
    CHECK_CLOSE(B, sb / s, 1e-14);
    CHECK(cg_point(&k, &b, 1, cx + 4, cy + 4, a + 4, bv + 4, 0.0, 0.0, &A, &B) == 0 && A == 0,
          "no cell in range");
    int i, j;
    cg_element(&b, 25, 20, 9.99, 0.0, &i, &j);
    CHECK(i == 24 && j == 0, "element %d %d", i, j);
    cg_element(&b, 25, 20, 4.0, 5.01, &i, &j);
    CHECK(i == 10 && j == 10, "element %d %d", i, j);
}

/* small deterministic generator for the test's own inputs */
static double urand(unsigned long long *st)
{
    *st ^= *st << 13;
    *st ^= *st >> 7;
    *st ^= *st << 17;
    return (double)(*st >> 11) / 9007199254740992.0;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* The binned sums are cg_point's, bit for bit: random centroids (some
 * NaN: extruded; some exactly on bin edges and on the box edge) in plain,
 * sheared and small boxes, queried at random points, at points on bin
 * edges and on the grid; values with NaNs (cells without a velocity). */
static void binned_coarse_graining_is_cg_point(void)
{
    struct {
        double Lx, Ly, gamma, lw, rcut;
        int N;
    } cases[] = {
        {30, 30, 0.0, 0.8, 2.4, 900},   {30, 30, 0.3, 0.8, 2.4, 900},
        {31.7, 20.3, -0.45, 0.8, 2.4, 640}, {25, 25, 0.5, 1.3, 3.9, 600},
        {12, 9, 0.2, 0.8, 2.4, 100},    {6, 6, 0.1, 0.8, 2.4, 36}, /* < 3 bins: every cell */
        {40, 40, 0.37, 0.3, 0.9, 1600},
    };
    unsigned long long st = 88172645463325252ULL;
    cg_bins_t *g = cg_bins_alloc();
    for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
        box_t b = box_make(cases[t].Lx, cases[t].Ly, cases[t].gamma);
        cg_kernel_t k = {cases[t].lw, cases[t].rcut};
        int N = cases[t].N;
        double *cx = malloc(sizeof(double) * N), *cy = malloc(sizeof(double) * N);
        double *a = malloc(sizeof(double) * N), *bv = malloc(sizeof(double) * N);
        for (int c = 0; c < N; c++) {
            cx[c] = urand(&st) * b.Lx;
            cy[c] = urand(&st) * b.Ly;
            if (c % 7 == 3) cx[c] = floor(cx[c] / k.rcut) * k.rcut; /* on a bin edge */
            if (c % 11 == 5) cy[c] = floor(cy[c] / k.rcut) * k.rcut;
            if (c % 53 == 1) cx[c] = 0.0;
            if (c % 59 == 2) cy[c] = nextafter(b.Ly, 0.0);
            a[c] = urand(&st) - 0.5;
            bv[c] = urand(&st) - 0.5;
            if (c % 37 == 9) cx[c] = cy[c] = NAN;  /* extruded */
            if (c % 41 == 7) a[c] = NAN;          /* no value */
        }
        CHECK(cg_bins_build(g, &k, &b, N, cx, cy) == 0, "build");
        int bad = 0, npts = 0;
        for (int q = 0; q < 3000; q++) {
            double X = urand(&st) * b.Lx, Y = urand(&st) * b.Ly;
            if (q % 5 == 1) X = floor(X / k.rcut) * k.rcut;
            if (q % 5 == 2) Y = floor(Y / k.rcut) * k.rcut;
            if (q % 97 == 3) Y = 0.0;
            if (q % 89 == 4) X = nextafter(b.Lx, 0.0);
            double A0, B0, A1, B1;
            double w0 = cg_point(&k, &b, N, cx, cy, a, bv, X, Y, &A0, &B0);
            double w1 = cg_point_binned(g, a, bv, X, Y, &A1, &B1);
            bad += !same_bits(w0, w1) || !same_bits(A0, A1) || !same_bits(B0, B1);
            npts++;
        }
        int nx = 23, ny = 17;
        double *G0 = malloc(sizeof(double) * 2 * nx * ny), *G1 = malloc(sizeof(double) * 2 * nx * ny);
        CHECK(cg_grid(&k, &b, N, cx, cy, a, bv, nx, ny, G1, G1 + nx * ny) == 0, "grid");
        for (int j = 0; j < ny; j++)
            for (int i = 0; i < nx; i++)
                cg_point(&k, &b, N, cx, cy, a, bv, (i + 0.5) * (b.Lx / nx), (j + 0.5) * (b.Ly / ny),
                         &G0[j * nx + i], &G0[nx * ny + j * nx + i]);
        CHECK(memcmp(G0, G1, sizeof(double) * 2 * nx * ny) == 0, "case %zu: grid differs", t);
        CHECK(bad == 0, "case %zu: %d of %d points differ from cg_point", t, bad, npts);
        free(G0);
        free(G1);
        free(cx);
        free(cy);
        free(a);
        free(bv);
    }
    cg_bins_free(g);
}

typedef struct {
    int n, np, nm;
    double x[16], y[16], k[16];
} found_t;

static found_t detect(const char *path, int frame, const defects_params_t *p)
{
    found_t r;
    memset(&r, 0, sizeof r);
    frames_t *f;
    CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    CHECK(frames_load(f, frame, err, sizeof err) == AN_OK, "%s", err);
    defects_ws_t *w = defects_ws_alloc(p->nx, p->ny);
    const defect_t *d;
    r.n = defects_find(w, p, &f->m->box, f->N, f->cx, f->cy, f->Qxx, f->Qxy, &d, &r.np, &r.nm);
    for (int i = 0; i < r.n && i < 16; i++) {
        r.x[i] = d[i].x;
        r.y[i] = d[i].y;
        r.k[i] = d[i].k;
    }
    defects_ws_free(w);
    frames_close(f);
    return r;
}

/* Is there a defect of charge k within tol of (x, y) (minimum image)? */
static int has(const found_t *r, const box_t *b, double x, double y, double k, double tol)
{
    for (int i = 0; i < r->n; i++) {
        double dx = r->x[i] - x, dy = r->y[i] - y;
        box_min_image_far(b, &dx, &dy);
        if (fabs(r->k[i] - k) < 1e-9 && hypot(dx, dy) < tol) return 1;
    }
    return 0;
}

static void planted_defects(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/d.h5", dir);
    struct {
        double gamma, vx, vy, theta0;
        int nx;
        unsigned long seed;
    } cases[] = {
        {0.0, 0.0, 0.0, 0.0, 25, 1},  {0.0, 0.0, 0.0, 1.2, 25, 2},  {0.0, 0.0, 0.0, -0.4, 40, 3},
        {0.3, 0.0, 0.0, 0.0, 25, 4},  {0.0, 6.3, 4.1, 0.5, 25, 5},  {-0.2, 3.0, -9.0, 2.0, 30, 6},
    };
    for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
        synth_t s;
        synth_defaults(&s);
        s.N = 900; /* box 30 x 30 */
        s.seed = cases[t].seed;
        s.gamma = cases[t].gamma;
        s.vx = cases[t].vx;
        s.vy = cases[t].vy;
        s.frames = 3;
        s.dt = 1.0;
        s.qmode = SYNTH_Q_DEFECTS;
        s.q0 = 0.6;
        s.theta0 = cases[t].theta0;
        s.p1x = 9.0;
        s.p1y = 14.0;
        s.p2x = 21.0;
        s.p2y = 16.0;
        s.core = 4.0; /* q < qth within 4/3 of a core: a few cells */
        CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
        defects_params_t p;
        defects_params_default(&p);
        p.nx = p.ny = cases[t].nx;
        for (int run = 0; run < 4; run++) {
            /* frames 0 and 2 with each method */
            int k = 2 * (run % 2);
            p.method = run < 2 ? DEFECTS_PAPER : DEFECTS_PLAQUETTE;
            found_t r = detect(path, k, &p);
            box_t b = box_make(30.0, 30.0, s.gamma);
            double tm = k * s.dt, h = 30.0 / p.nx;
            /* planted in the (sheared) tissue at t0, then moving with it */
            double x1 = s.p1x + s.vx * tm, y1 = s.p1y + s.vy * tm;
            double x2 = s.p2x + s.vx * tm, y2 = s.p2y + s.vy * tm;
            box_wrap(&b, &x1, &y1);
            box_wrap(&b, &x2, &y2);
            CHECK(r.n == 2 && r.np == 1 && r.nm == 1,
                  "case %zu frame %d method %d: %d defects (+%d, -%d)", t, k, p.method, r.n, r.np,
                  r.nm);
            /* within one and a half grid spacings of the planted core */
            CHECK(has(&r, &b, x1, y1, 0.5, 1.5 * h * sqrt(2.0)),
                  "case %zu frame %d: no +1/2 near (%g, %g)", t, k, x1, y1);
            CHECK(has(&r, &b, x2, y2, -0.5, 1.5 * h * sqrt(2.0)),
                  "case %zu frame %d: no -1/2 near (%g, %g)", t, k, x2, y2);
            if (r.n != 2)
                for (int i = 0; i < r.n; i++) printf("    (%g, %g) %g\n", r.x[i], r.y[i], r.k[i]);
        }
    }
    /* rotating the field by a constant angle changes nothing */
    defects_params_t p;
    defects_params_default(&p);
    found_t ref = {0};
    for (int rot = 0; rot < 4; rot++) {
        synth_t s;
        synth_defaults(&s);
        s.N = 900;
        s.frames = 1;
        s.qmode = SYNTH_Q_DEFECTS;
        s.q0 = 0.6;
        s.theta0 = 0.45 * rot;
        s.core = 4.0; /* q < qth within 4/3 of a core: a few cells */
        CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
        found_t r = detect(path, 0, &p);
        if (rot == 0) ref = r;
        CHECK(r.n == ref.n && r.n == 2, "rotation %d: %d defects, unrotated %d", rot, r.n, ref.n);
        /* the same defects; among the equally good grid points of one core
         * the choice may differ by rounding, so positions within dmin */
        box_t b = box_make(30.0, 30.0, 0.0);
        for (int i = 0; i < ref.n; i++)
            CHECK(has(&r, &b, ref.x[i], ref.y[i], ref.k[i], 1.5 * 1.2 * sqrt(2.0)),
                  "rotation %d: defect %d moved", rot, i);
    }
    remove(path);
}

static void uniform_field_has_none(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/u.h5", dir);
    double q0[2] = {0.5, 0.1}; /* 0.1: every grid element is a candidate */
    for (int i = 0; i < 2; i++)
        for (int g = 0; g < 2; g++) {
            synth_t s;
            synth_defaults(&s);
            s.N = 625;
            s.frames = 1;
            s.q0 = q0[i];
            s.theta0 = 0.3;
            s.gamma = 0.4 * g;
            CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
            defects_params_t p;
            defects_params_default(&p);
            found_t r = detect(path, 0, &p);
            CHECK(r.n == 0, "q0 %g gamma %g: %d defects", q0[i], s.gamma, r.n);
            p.method = DEFECTS_PLAQUETTE;
            r = detect(path, 0, &p);
            CHECK(r.n == 0, "plaquettes, q0 %g gamma %g: %d defects", q0[i], s.gamma, r.n);
        }
    remove(path);
}

/* A planted pair whose -1/2 core is shallow: the cells there keep q_J >=
 * 0.25 > qth (as the issue found for real -1/2 cores), the +1/2 core goes
 * down to q = 0.  The paper's rule finds only the +1/2 (net charge +1/2,
 * which a torus cannot have); the plaquette rule finds both where they
 * were planted. */
static void shallow_minus_core(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/shallow.h5", dir);
    double gammas[2] = {0.0, 0.25};
    for (int g = 0; g < 2; g++) {
        synth_t s;
        synth_defaults(&s);
        s.N = 900;
        s.frames = 1;
        s.gamma = gammas[g];
        CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
        frames_t *f;
        CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
        CHECK(frames_load(f, 0, err, sizeof err) == AN_OK, "%s", err);
        int N = f->N;
        double *qx = malloc(sizeof(double) * N), *qy = malloc(sizeof(double) * N);
        const double p1x = 9, p1y = 14, p2x = 21, p2y = 16, q0 = 0.6, core = 4;
        int shallow_min = 1;
        for (int c = 0; c < N; c++) {
            double d1 = hypot(f->cx[c] - p1x, f->cy[c] - p1y), d2 = hypot(f->cx[c] - p2x, f->cy[c] - p2y);
            double th = 0.5 * (atan2(f->cy[c] - p1y, f->cx[c] - p1x) - atan2(f->cy[c] - p2y, f->cx[c] - p2x));
            double q = d1 < d2 ? q0 * fmin(1.0, d1 / core) : fmax(0.25, q0 * fmin(1.0, d2 / core));
            if (d2 < d1 && q < 0.25) shallow_min = 0;
            qx[c] = q / sqrt(2.0) * cos(2 * th);
            qy[c] = q / sqrt(2.0) * sin(2 * th);
        }
        CHECK(shallow_min, "the -1/2 core's cells keep q >= 0.25");
        defects_params_t p;
        defects_params_default(&p);
        defects_ws_t *w = defects_ws_alloc(p.nx, p.ny);
        const defect_t *d;
        int np, nm;
        int n = defects_find(w, &p, &f->m->box, N, f->cx, f->cy, qx, qy, &d, &np, &nm);
        found_t r;
        memset(&r, 0, sizeof r);
        r.n = n;
        for (int i = 0; i < n && i < 16; i++) r.x[i] = d[i].x, r.y[i] = d[i].y, r.k[i] = d[i].k;
        double tol = 1.5 * 1.2 * sqrt(2.0);
        CHECK(n == 1 && np == 1 && nm == 0 && has(&r, &f->m->box, p1x, p1y, 0.5, tol),
              "gamma %g, paper: %d defects (+%d, -%d), want only the +1/2", gammas[g], n, np, nm);
        p.method = DEFECTS_PLAQUETTE;
        n = defects_find(w, &p, &f->m->box, N, f->cx, f->cy, qx, qy, &d, &np, &nm);
        r.n = n;
        for (int i = 0; i < n && i < 16; i++) r.x[i] = d[i].x, r.y[i] = d[i].y, r.k[i] = d[i].k;
        CHECK(n == 2 && np == 1 && nm == 1 && has(&r, &f->m->box, p1x, p1y, 0.5, tol) &&
                  has(&r, &f->m->box, p2x, p2y, -0.5, tol),
              "gamma %g, plaquette: %d defects (+%d, -%d)", gammas[g], n, np, nm);
        defects_ws_free(w);
        free(qx);
        free(qy);
        frames_close(f);
    }
    remove(path);
}

/* Random directors (many defects, many of them in pairs one grid step
 * apart): the plaquette charges add up to zero on an unsheared torus, for
 * every seed and grid; the paper's counts carry no such guarantee (they
 * are printed for information). */
static void plaquette_charges_balance(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/rnd.h5", dir);
    int grids[3] = {25, 19, 40}, unbalanced = 0;
    for (unsigned long seed = 1; seed <= 4; seed++) {
        synth_t s;
        synth_defaults(&s);
        s.N = 625;
        s.frames = 1;
        s.seed = seed;
        s.qmode = SYNTH_Q_RANDOM;
        s.q0 = 0.15;
        CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
        for (int g = 0; g < 3; g++) {
            defects_params_t p;
            defects_params_default(&p);
            p.nx = grids[g];
            p.ny = grids[(g + 1) % 3];
            found_t r = detect(path, 0, &p);
            unbalanced += r.np != r.nm;
            p.method = DEFECTS_PLAQUETTE;
            found_t q = detect(path, 0, &p);
            CHECK(q.np == q.nm && q.np > 0, "seed %lu grid %d x %d: +%d, -%d", seed, p.nx, p.ny,
                  q.np, q.nm);
        }
    }
    printf("  (paper's rule: %d of 12 random fields unbalanced)\n", unbalanced);
    remove(path);
}

int main(void)
{
    const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(dir, sizeof dir, "%s/test_analysis_defects.XXXXXX", base);
    if (!mkdtemp(dir)) {
        printf("FAIL: test_analysis_defects: cannot make a temporary directory\n");
        return 1;
    }
    RUN(winding_numbers);
    RUN(coarse_graining_is_a_weighted_mean);
    RUN(binned_coarse_graining_is_cg_point);
    RUN(planted_defects);
    RUN(uniform_field_has_none);
    RUN(shallow_minus_core);
    RUN(plaquette_charges_balance);
    rmdir(dir);
    TESTS_DONE();
}
