/* The forward-Euler instability of short edges (src/analysis/stability.h):
 * the measured critical length against the closed form T dt / nu, its
 * scaling with dt, and the rotation mode's stiffness 2 T / l measured
 * directly from the forces (no Hessian, no eigensolver). */
#include "stability.h"
#include "testlib.h"
#include "voronoi.h"

#include <stdlib.h>

static char err[256];

static void critical_length_is_T_dt_over_nu(void)
{
    const double P0s[] = {-0.5, 1.0, 2.0}, dts[] = {0.005, 0.01, 0.02, 0.04};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) {
            mech_params_t p = {1.0, 1.0, 0.1, P0s[i]};
            stab_result_t r;
            CHECK(stab_critical_length(&p, dts[j], 1.0, &r, err, sizeof err) == 0, "%s", err);
            /* the neglected stiffness of the other modes is O(1) against 2T/l */
            CHECK(fabs(r.l_c / r.estimate - 1.0) < 0.05, "P0 %g dt %g: l_c %g, T dt/nu %g",
                  P0s[i], dts[j], r.l_c, r.estimate);
        }
}

static void critical_length_scales_with_dt_and_nu(void)
{
    mech_params_t p = {1.0, 1.0, 0.1, -0.5};
    stab_result_t a, b, c;
    CHECK(stab_critical_length(&p, 0.01, 1.0, &a, err, sizeof err) == 0, "%s", err);
    CHECK(stab_critical_length(&p, 0.02, 1.0, &b, err, sizeof err) == 0, "%s", err);
    CHECK(stab_critical_length(&p, 0.04, 2.0, &c, err, sizeof err) == 0, "%s", err);
    CHECK(fabs(b.l_c / a.l_c - 2.0) < 0.03, "l_c(0.02) / l_c(0.01) = %g", b.l_c / a.l_c);
    /* only dt / nu enters */
    CHECK(fabs(c.l_c / b.l_c - 1.0) < 1e-4, "l_c(dt 0.04, nu 2) / l_c(0.02, 1) = %g", c.l_c / b.l_c);
    /* the paper's numbers: at dt = 0.02 the T1 threshold (0.01) and the new
     * edge (0.015) lie inside the unstable band, at dt = 0.01 neither */
    CHECK(b.l_c > 0.015 && a.l_c < 0.01, "l_c(0.02) = %g, l_c(0.01) = %g", b.l_c, a.l_c);
}

/* -(d f / d eps) . v for the rotation mode v of edge a-b (its ends moved
 * apart along the edge normal), by central differences of the forces */
static double rotation_stiffness(const mech_params_t *p, double l, double *T)
{
    mesh_t *m = voronoi_hexagonal(6, 4, 1.0, err, sizeof err);
    mech_ws_t *w = mech_ws_alloc(m->N, m->V);
    double *f = malloc(sizeof(double) * 4 * (size_t)m->V);
    int a = m->cv[0], b = m->cv[1], V = m->V;
    double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
    box_min_image(&m->box, &dx, &dy);
    double len = sqrt(dx * dx + dy * dy), ux = dx / len, uy = dy / len, nx = -uy, ny = ux;
    double cx = m->x[a] + 0.5 * dx, cy = m->y[a] + 0.5 * dy;
    m->x[a] = cx - 0.5 * l * ux;
    m->y[a] = cy - 0.5 * l * uy;
    m->x[b] = cx + 0.5 * l * ux;
    m->y[b] = cy + 0.5 * l * uy;
    double xa = m->x[a], ya = m->y[a], xb = m->x[b], yb = m->y[b], eps = 1e-7 * l, k = 0.0;
    for (int s = 0; s < 2; s++) {
        double e = s ? -eps : eps;
        m->x[a] = xa + e * nx;
        m->y[a] = ya + e * ny;
        m->x[b] = xb - e * nx;
        m->y[b] = yb - e * ny;
        mech_geometry(m, w);
        mech_forces(m, w, p, 0.0, NULL, NULL, f + 2 * s * V, f + (2 * s + 1) * V);
    }
    /* v = (n at a, -n at b) / sqrt 2 */
    double dfa = (f[a] - f[2 * V + a]) * nx + (f[V + a] - f[3 * V + a]) * ny;
    double dfb = (f[b] - f[2 * V + b]) * nx + (f[V + b] - f[3 * V + b]) * ny;
    k = -(dfa - dfb) / (2.0 * eps) / 2.0;
    m->x[a] = xa;
    m->y[a] = ya;
    m->x[b] = xb;
    m->y[b] = yb;
    mech_geometry(m, w);
    for (int e = 0; e < w->E; e++)
        if ((w->eu[e] == a && w->ev[e] == b) || (w->eu[e] == b && w->ev[e] == a))
            *T = p->Kp * (w->perim[w->ecl[e]] + w->perim[w->ecr[e]] - 2.0 * p->P0);
    free(f);
    mech_ws_free(w);
    mesh_free(m);
    return k;
}

static void rotation_mode_stiffness_is_2T_over_l(void)
{
    mech_params_t p = {1.0, 1.0, 0.1, -0.5};
    const double ls[] = {0.005, 0.01, 0.02, 0.05};
    for (int i = 0; i < 4; i++) {
        double T = NAN, k = rotation_stiffness(&p, ls[i], &T);
        /* 2T/l plus the O(1) stiffness of the cells' areas and perimeters */
        CHECK(fabs(k * ls[i] / (2.0 * T) - 1.0) < 0.03 + 0.5 * ls[i], "l %g: k %g, 2T/l %g",
              ls[i], k, 2.0 * T / ls[i]);
    }
}

int main(void)
{
    RUN(critical_length_is_T_dt_over_nu);
    RUN(critical_length_scales_with_dt_and_nu);
    RUN(rotation_mode_stiffness_is_2T_over_l);
    TESTS_DONE();
}
