/* test_meanfield.c - the Appendix A mean field (src/meanfield).
 *
 * The independent route: a hexagon built here from its six vertices,
 * stretched, and measured with shoelace / edge-sum code that shares nothing
 * with the library's closed forms; its elastic stress is Eq. 6 summed edge by
 * edge, and the stretch that balances the active stress is found by plain
 * bisection. */
#include "meanfield.h"
#include "testlib.h"

#include <float.h>

#define PI 3.14159265358979323846

typedef struct {
    double x[6], y[6];
} hexagon_t;

/* Regular hexagon with two edges along x (vertices at 0, 60, ..., 300
 * degrees) of area A0, or with two edges along y when pointy != 0, then
 * stretched by (lx, ly). */
static hexagon_t make_hexagon(double A0, double lx, double ly, int pointy)
{
    hexagon_t h;
    double area1 = 0.0, r;
    int k;
    for (k = 0; k < 6; k++) {
        double t = PI / 3.0 * k + (pointy ? PI / 6.0 : 0.0);
        h.x[k] = cos(t);
        h.y[k] = sin(t);
    }
    for (k = 0; k < 6; k++) {
        int j = (k + 1) % 6;
        area1 += 0.5 * (h.x[k] * h.y[j] - h.x[j] * h.y[k]);
    }
    r = sqrt(A0 / area1);
    for (k = 0; k < 6; k++) {
        h.x[k] *= r * lx;
        h.y[k] *= r * ly;
    }
    return h;
}

typedef struct {
    double A, P, Sxx, Sxy, Syy;
    double txx, txy, tyy;   /* sum over edges of l (x) l / l */
} hexmeas_t;

static hexmeas_t measure(const hexagon_t *h)
{
    hexmeas_t m;
    int k;
    memset(&m, 0, sizeof m);
    for (k = 0; k < 6; k++) {
        int j = (k + 1) % 6;
        double ex = h->x[j] - h->x[k], ey = h->y[j] - h->y[k];
        double l = sqrt(ex * ex + ey * ey);
        m.A += 0.5 * (h->x[k] * h->y[j] - h->x[j] * h->y[k]);
        m.P += l;
        m.txx += ex * ex / l;
        m.txy += ex * ey / l;
        m.tyy += ey * ey / l;
    }
    m.Sxx = m.txx / m.P - 0.5;
    m.Sxy = m.txy / m.P;
    m.Syy = m.tyy / m.P - 0.5;
    return m;
}

/* Eq. 6 for a cell in a lattice of identical cells: T_e = Kp (2P - 2P0). */
static void elastic_stress(const hexmeas_t *m, double Ka, double A0, double Kp, double P0,
                           double *sxx, double *sxy, double *syy)
{
    double T = Kp * (2.0 * m->P - 2.0 * P0);
    *sxx = Ka * (m->A - A0) + T * m->txx / (2.0 * m->A);
    *sxy = T * m->txy / (2.0 * m->A);
    *syy = Ka * (m->A - A0) + T * m->tyy / (2.0 * m->A);
}

/* xx component of the deviatoric total stress at stretch lx (area kept). */
static double dev_total_xx(const mf_params_t *p, double q, double lx)
{
    hexagon_t h = make_hexagon(p->A0, lx, 1.0 / lx, 0);
    hexmeas_t m = measure(&h);
    double sxx, sxy, syy;
    elastic_stress(&m, p->Ka, p->A0, p->Kp, p->P0, &sxx, &sxy, &syy);
    return 0.5 * (sxx - syy) + p->alpha * q / sqrt(2.0);
}

/* Bisection for dev_total_xx = 0 on [lo, hi]. */
static double bisect_stretch(const mf_params_t *p, double q, double lo, double hi)
{
    double flo = dev_total_xx(p, q, lo);
    int it;
    for (it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi), fm = dev_total_xx(p, q, mid);
        if ((fm > 0.0) == (flo > 0.0)) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

static mf_params_t params_ab(double m, double ab)
{
    mf_params_t p;
    mf_params_default(&p);
    p.m = m;
    p.alpha = p.beta = -sqrt(ab);
    return p;
}

static void test_geometry_matches_vertices(void)
{
    const double lx[] = {0.4, 0.8, 1.0, 1.3, 2.5};
    unsigned i;
    CHECK_CLOSE(mf_hex_side(1.0), 0.6204032394014, 1e-12);
    for (i = 0; i < sizeof lx / sizeof lx[0]; i++) {
        hexagon_t h = make_hexagon(1.0, lx[i], 1.0 / lx[i], 0);
        hexmeas_t m = measure(&h);
        double P, A, Sxx;
        mf_hex_geometry(1.0, lx[i], 1.0 / lx[i], &P, &A, &Sxx);
        CHECK_CLOSE(P, m.P, 1e-13);
        CHECK_CLOSE(A, m.A, 1e-13);
        CHECK_CLOSE(A, 1.0, 1e-13);
        CHECK_CLOSE(Sxx, m.Sxx, 1e-13);
        CHECK_CLOSE(-Sxx, m.Syy, 1e-13);
        CHECK(fabs(m.Sxy) < 1e-14, "Sxy = %g at lambda_x = %g", m.Sxy, lx[i]);
    }
    /* area not held: A = lx ly A0 */
    {
        hexagon_t h = make_hexagon(2.0, 1.5, 0.9, 0);
        hexmeas_t m = measure(&h);
        double P, A, Sxx;
        mf_hex_geometry(2.0, 1.5, 0.9, &P, &A, &Sxx);
        CHECK_CLOSE(P, m.P, 1e-13);
        CHECK_CLOSE(A, m.A, 1e-13);
        CHECK_CLOSE(Sxx, m.Sxx, 1e-13);
    }
    /* the regular hexagon: P = 6a = 2 sqrt(2 sqrt3) at A0 = 1 */
    {
        double P;
        mf_hex_geometry(1.0, 1.0, 1.0, &P, NULL, NULL);
        CHECK_CLOSE(P, 2.0 * sqrt(2.0 * sqrt(3.0)), 1e-14);
    }
}

/* The closed form for S is the flat-top one: a hexagon with two edges along
 * y stretched the same way has a different Sxx (docs/MODEL.md, mean field). */
static void test_orientation_matters(void)
{
    hexagon_t h = make_hexagon(1.0, 1.5, 1.0 / 1.5, 1);
    hexmeas_t m = measure(&h);
    double Sxx;
    mf_hex_geometry(1.0, 1.5, 1.0 / 1.5, NULL, NULL, &Sxx);
    CHECK(fabs(m.Sxx - Sxx) > 1e-3, "pointy-top Sxx %.6f vs flat-top formula %.6f", m.Sxx, Sxx);
}

static void test_nematic_branch_relation(void)
{
    const double ms[] = {-1.0, 1.0};
    unsigned im;
    int i, n = 0;
    for (im = 0; im < 2; im++) {
        for (i = 0; i <= 60; i++) {
            double ab = i / 20.0;
            mf_params_t p = params_ab(ms[im], ab);
            mf_state_t st;
            int rc;
            if (ab + ms[im] <= 0.0) continue;
            rc = mf_solve(&p, &st);
            CHECK(rc == MF_OK, "m=%g ab=%g: %s", ms[im], ab, mf_strerror(rc));
            CHECK(st.branch == MF_NEMATIC, "m=%g ab=%g", ms[im], ab);
            CHECK_CLOSE(2.0 * st.q * st.q, ab + ms[im], 1e-14);
            CHECK(st.s >= 0.0 && st.s < 1.0, "s = %g", st.s);
            CHECK(fabs(st.residual) < 1e-12, "residual %g at m=%g ab=%g", st.residual, ms[im], ab);
            CHECK_CLOSE(st.lambda_x * st.lambda_y, 1.0, 1e-15);
            if (ab > 0.0) CHECK(st.lambda_x > 1.0 && st.Sxx > 0.0, "extensile: lambda_x %g", st.lambda_x);
            n++;
        }
    }
    CHECK(n == 40 + 61, "%d nematic points checked", n);
}

static void test_isotropic_below_threshold(void)
{
    int i;
    for (i = 0; i <= 20; i++) {
        double ab = i / 20.0;   /* up to and including ab = 1 = -m */
        mf_params_t p = params_ab(-1.0, ab);
        mf_state_t st;
        CHECK(mf_solve(&p, &st) == MF_OK, "ab=%g", ab);
        CHECK(st.q == 0.0 && st.s == 0.0 && st.lambda_x == 1.0,
              "ab=%g: q=%g s=%g lambda_x=%g", ab, st.q, st.s, st.lambda_x);
        CHECK(st.branch == MF_ISOTROPIC, "ab=%g", ab);
    }
    /* the threshold moves with m: -m = 2 */
    {
        mf_params_t p = params_ab(-2.0, 1.9);
        mf_state_t st;
        CHECK(mf_solve(&p, &st) == MF_OK && st.q == 0.0, "m=-2 ab=1.9: q=%g", st.q);
        p = params_ab(-2.0, 2.1);
        CHECK(mf_solve(&p, &st) == MF_OK && st.q > 0.2, "m=-2 ab=2.1: q=%g", st.q);
    }
    /* just past the pitchfork q rises like sqrt(ab - 1) */
    {
        mf_params_t p = params_ab(-1.0, 1.0 + 1e-6);
        mf_state_t st;
        CHECK(mf_solve(&p, &st) == MF_OK, "near threshold");
        CHECK_CLOSE(st.q, sqrt(0.5e-6), 1e-12);
        CHECK(st.s > 0.0 && st.s < 1e-3, "s = %g just past threshold", st.s);
    }
}

/* s and lambda_x at points on both branches of m against the vertex route. */
static void test_s_independent_route(void)
{
    const double pts[][2] = {{-1.0, 2.0}, {1.0, 1.5}, {-1.0, 3.0}};
    unsigned i;
    for (i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        double m = pts[i][0], ab = pts[i][1];
        mf_params_t p = params_ab(m, ab);
        mf_state_t st;
        double q = sqrt(0.5 * (ab + m));   /* from dQ/dt = 0 with (i) substituted */
        double lx, s_ref, dqdt, dev;
        hexagon_t h;
        hexmeas_t hm;
        double sxx, sxy, syy;
        CHECK(mf_solve(&p, &st) == MF_OK, "m=%g ab=%g", m, ab);
        lx = bisect_stretch(&p, q, 1.0, 10.0);
        h = make_hexagon(p.A0, lx, 1.0 / lx, 0);
        hm = measure(&h);
        s_ref = sqrt(2.0 * (hm.Sxx * hm.Sxx + 2.0 * hm.Sxy * hm.Sxy + hm.Syy * hm.Syy));
        CHECK_CLOSE(st.lambda_x, lx, 1e-12);
        CHECK_CLOSE(st.s, s_ref, 1e-12);
        /* the library's state satisfies both conditions, measured on the vertices */
        h = make_hexagon(p.A0, st.lambda_x, st.lambda_y, 0);
        hm = measure(&h);
        elastic_stress(&hm, p.Ka, p.A0, p.Kp, p.P0, &sxx, &sxy, &syy);
        dev = 0.5 * (sxx - syy);
        CHECK(fabs(dev + p.alpha * st.q / sqrt(2.0)) < 1e-12, "stress balance %g",
              dev + p.alpha * st.q / sqrt(2.0));
        CHECK(fabs(sxy) < 1e-13, "shear sxy = %g", sxy);
        dqdt = (m - 2.0 * st.q * st.q) * st.q / sqrt(2.0) - p.beta * dev;
        CHECK(fabs(dqdt) < 1e-12, "dQxx/dt = %g", dqdt);
    }
    /* known values (this solver, 2026): m = -1, ab = 2 */
    {
        mf_params_t p = params_ab(-1.0, 2.0);
        mf_state_t st;
        mf_solve(&p, &st);
        CHECK_CLOSE(st.s, 0.6589909626, 1e-9);
        CHECK_CLOSE(st.lambda_x, 1.60387499776, 1e-10);
    }
}

/* Contractile activity with alpha = beta > 0: Q along x, cell along y. */
static void test_contractile(void)
{
    mf_params_t p;
    mf_state_t st;
    double lx;
    mf_params_default(&p);
    p.alpha = p.beta = 1.5;
    CHECK(mf_solve(&p, &st) == MF_OK, "contractile");
    CHECK_CLOSE(2.0 * st.q * st.q, 2.25 - 1.0, 1e-14);
    CHECK(st.lambda_x < 1.0 && st.Sxx < 0.0, "lambda_x = %g, Sxx = %g", st.lambda_x, st.Sxx);
    lx = bisect_stretch(&p, st.q, 0.1, 1.0);
    CHECK_CLOSE(st.lambda_x, lx, 1e-12);
}

/* s rises with activity on the nematic branch (Fig. 2c). */
static void test_s_monotonic(void)
{
    double prev = -1.0;
    int i, ok = 1;
    for (i = 0; i <= 100; i++) {
        mf_params_t p = params_ab(-1.0, 1.0 + 0.02 * i);
        mf_state_t st;
        mf_solve(&p, &st);
        if (!(st.s > prev || (i == 0 && st.s == 0.0))) ok = 0;
        prev = st.s;
    }
    CHECK(ok, "s not increasing on ab in [1, 3]");
}

/* Why the area is held (docs/MODEL.md, mean field): with Ka = 1, Kp = 0.1, P0 = -0.5 the
 * isotropic total stress of a regular hexagon of any area is positive, so
 * "total stress = 0" has no isotropic solution. */
static void test_literal_condition_has_no_isotropic_root(void)
{
    mf_params_t p;
    mf_state_t st;
    double minval = DBL_MAX;
    int i;
    mf_params_default(&p);
    for (i = 1; i <= 5000; i++) {
        double A = 1e-3 * i;
        hexagon_t h = make_hexagon(A, 1.0, 1.0, 0);
        hexmeas_t hm = measure(&h);
        double sxx, sxy, syy;
        elastic_stress(&hm, p.Ka, p.A0, p.Kp, p.P0, &sxx, &sxy, &syy);
        if (sxx < minval) minval = sxx;
    }
    CHECK(minval > 0.05, "min isotropic stress over A in (0,5] = %g", minval);
    CHECK(mf_solve(&p, &st) == MF_OK, "isotropic");
    CHECK(st.sigma_iso > 0.7 && st.sigma_iso < 0.9, "box carries %g", st.sigma_iso);
}

static void test_errors(void)
{
    mf_params_t p;
    mf_state_t st;
    mf_params_default(&p);
    p.A0 = 0.0;
    CHECK(mf_solve(&p, &st) == MF_EINVAL, "A0 = 0");
    CHECK(isnan(st.lambda_x), "lambda_x set on error");
    mf_params_default(&p);
    p.alpha = NAN;
    CHECK(mf_solve(&p, &st) == MF_EINVAL, "alpha = NaN");
    mf_params_default(&p);
    p.Kp = -0.1;
    CHECK(mf_solve(&p, &st) == MF_EINVAL, "Kp < 0");
    /* no perimeter elasticity: nothing resists the active stress */
    mf_params_default(&p);
    p.Kp = 0.0;
    p.alpha = p.beta = -1.5;
    CHECK(mf_solve(&p, &st) == MF_ENOBRACKET, "Kp = 0");
    CHECK(st.q > 0.0 && isnan(st.s), "q kept, s = NaN on error");
    CHECK(strcmp(mf_strerror(MF_EINVAL), mf_strerror(MF_ENOBRACKET)) != 0, "distinct messages");
    CHECK(strcmp(mf_strerror(12345), "unknown error") == 0, "unknown code");
}

int main(void)
{
    RUN(test_geometry_matches_vertices);
    RUN(test_orientation_matters);
    RUN(test_nematic_branch_relation);
    RUN(test_isotropic_below_threshold);
    RUN(test_s_independent_route);
    RUN(test_contractile);
    RUN(test_s_monotonic);
    RUN(test_literal_condition_has_no_isotropic_root);
    RUN(test_errors);
    TESTS_DONE();
}
