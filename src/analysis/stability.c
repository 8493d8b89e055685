#include "stability.h"

#include "voronoi.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { STAB_NCOL = 6, STAB_NROW = 4 };

/* Shorten edge a-b to length l about its midpoint, along its direction. */
static void shorten_edge(mesh_t *m, int a, int b, double l)
{
    double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
    box_min_image(&m->box, &dx, &dy);
    double len = sqrt(dx * dx + dy * dy), cx = m->x[a] + 0.5 * dx, cy = m->y[a] + 0.5 * dy;
    double ux = dx / len, uy = dy / len;
    m->x[a] = cx - 0.5 * l * ux;
    m->y[a] = cy - 0.5 * l * uy;
    m->x[b] = cx + 0.5 * l * ux;
    m->y[b] = cy + 0.5 * l * uy;
    box_wrap(&m->box, &m->x[a], &m->y[a]);
    box_wrap(&m->box, &m->x[b], &m->y[b]);
}

int stab_lambda_max(const mech_params_t *p, int ncol, int nrow, double l, double *lambda,
                    double *tension, char *err, int errlen)
{
    mesh_t *m = voronoi_hexagonal(ncol, nrow, p->A0, err, errlen);
    if (!m) return -1;
    int V = m->V, n = 2 * V, rc = -1;
    mech_ws_t *w = mech_ws_alloc(m->N, V);
    double *fx = malloc(sizeof(double) * 4 * (size_t)V), *fy = fx ? fx + V : NULL;
    double *gx = fx ? fx + 2 * V : NULL, *gy = fx ? fx + 3 * V : NULL;
    gsl_matrix *H = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_vector *ev = gsl_vector_alloc((size_t)n);
    gsl_eigen_symm_workspace *ew = gsl_eigen_symm_alloc((size_t)n);
    if (!w || !fx || !H || !ev || !ew) {
        snprintf(err, (size_t)errlen, "out of memory");
        goto done;
    }
    int a = m->cv[0], b = m->cv[1];
    shorten_edge(m, a, b, l);
    mech_update_topology(m, w);
    if (mech_geometry(m, w) >= 0) {
        snprintf(err, (size_t)errlen, "edge length %g inverts a cell", l);
        goto done;
    }
    /* the short edge's tension, Eq. 7: cells on its two sides */
    for (int e = 0; e < w->E; e++)
        if ((w->eu[e] == a && w->ev[e] == b) || (w->eu[e] == b && w->ev[e] == a))
            *tension = p->Kp * (w->perim[w->ecl[e]] + w->perim[w->ecr[e]] - 2.0 * p->P0);
    /* H_ij = -d f_i / d r_j by central differences; step small against l */
    double h = 1e-6 * (l < 1.0 ? l : 1.0);
    for (int j = 0; j < n; j++) {
        double *r = j < V ? &m->x[j] : &m->y[j - V], r0 = *r;
        *r = r0 + h;
        mech_geometry(m, w);
        mech_forces(m, w, p, 0.0, NULL, NULL, fx, fy);
        *r = r0 - h;
        mech_geometry(m, w);
        mech_forces(m, w, p, 0.0, NULL, NULL, gx, gy);
        *r = r0;
        for (int i = 0; i < V; i++) {
            gsl_matrix_set(H, (size_t)i, (size_t)j, -(fx[i] - gx[i]) / (2.0 * h));
            gsl_matrix_set(H, (size_t)(V + i), (size_t)j, -(fy[i] - gy[i]) / (2.0 * h));
        }
    }
    /* symmetric up to the differencing error */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < i; j++) {
            double s = 0.5 * (gsl_matrix_get(H, (size_t)i, (size_t)j) +
                              gsl_matrix_get(H, (size_t)j, (size_t)i));
            gsl_matrix_set(H, (size_t)i, (size_t)j, s);
            gsl_matrix_set(H, (size_t)j, (size_t)i, s);
        }
    gsl_eigen_symm(H, ev, ew);
    *lambda = gsl_vector_max(ev);
    rc = 0;
done:
    if (ew) gsl_eigen_symm_free(ew);
    if (ev) gsl_vector_free(ev);
    if (H) gsl_matrix_free(H);
    free(fx);
    mech_ws_free(w);
    mesh_free(m);
    return rc;
}

int stab_critical_length(const mech_params_t *p, double dt, double nu, stab_result_t *r,
                         char *err, int errlen)
{
    /* g(l) = (dt/nu) lambda_max(l) - 2 falls with l: positive below l_c */
    double lo = 1e-4, hi = 0.5, lam = NAN, T = NAN;
    if (stab_lambda_max(p, STAB_NCOL, STAB_NROW, lo, &lam, &T, err, errlen)) return -1;
    if (!(dt / nu * lam > 2.0)) {
        snprintf(err, (size_t)errlen, "stable even at edge length %g (dt = %g)", lo, dt);
        return -1;
    }
    if (stab_lambda_max(p, STAB_NCOL, STAB_NROW, hi, &lam, &T, err, errlen)) return -1;
    if (dt / nu * lam > 2.0) {
        snprintf(err, (size_t)errlen, "unstable even at edge length %g (dt = %g)", hi, dt);
        return -1;
    }
    while (hi - lo > 1e-6 * hi) {
        double mid = 0.5 * (lo + hi);
        if (stab_lambda_max(p, STAB_NCOL, STAB_NROW, mid, &lam, &T, err, errlen)) return -1;
        if (dt / nu * lam > 2.0)
            lo = mid;
        else
            hi = mid;
    }
    double l = 0.5 * (lo + hi);
    if (stab_lambda_max(p, STAB_NCOL, STAB_NROW, l, &lam, &T, err, errlen)) return -1;
    r->l_c = l;
    r->tension = T;
    r->estimate = T * dt / nu;
    r->lambda_rot = 2.0 * T / l;
    return 0;
}
