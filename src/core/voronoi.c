#include "voronoi.h"

#include <gsl/gsl_rng.h>
#include <libqhull_r/qhull_ra.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    int p[3];        /* original point index of each corner */
    int ox[3], oy[3];/* image offset of each corner */
} tri_t;

/* lexicographic order of corners (index, ox, oy) */
static int corner_less(const tri_t *t, int i, int j)
{
    if (t->p[i] != t->p[j]) return t->p[i] < t->p[j];
    if (t->ox[i] != t->ox[j]) return t->ox[i] < t->ox[j];
    return t->oy[i] < t->oy[j];
}

typedef struct {
    double ang;
    int v;
} angv_t;

static int angv_cmp(const void *a, const void *b)
{
    double x = ((const angv_t *)a)->ang, y = ((const angv_t *)b)->ang;
    return (x > y) - (x < y);
}

mesh_t *voronoi_periodic(double Lx, double Ly, int n, const double *px, const double *py,
                         char *err, int errlen)
{
    /* tiny systems have long Delaunay edges: replicate further */
    int R = n < 64 ? 2 : 1, side = 2 * R + 1;
    int np = n * side * side;
    double *pts = malloc(sizeof(double) * 2 * (size_t)np);
    tri_t *tris = NULL;
    double *ccx = NULL, *ccy = NULL;
    angv_t *ring = NULL;
    int *ringn = NULL;
    mesh_t *m = NULL;
    int ntri = 0, cap = 2 * n + 8, ok = 0;
    qhT qh_qh;
    qhT *qh = &qh_qh;

    if (!pts) {
        snprintf(err, (size_t)errlen, "out of memory");
        return NULL;
    }
    for (int iy = -R, q = 0; iy <= R; iy++)
        for (int ix = -R; ix <= R; ix++)
            for (int i = 0; i < n; i++, q++) {
                pts[2 * q] = px[i] + ix * Lx;
                pts[2 * q + 1] = py[i] + iy * Ly;
            }
    tris = malloc(sizeof(tri_t) * (size_t)cap);
    ccx = malloc(sizeof(double) * (size_t)cap);
    ccy = malloc(sizeof(double) * (size_t)cap);
    if (!tris || !ccx || !ccy) {
        snprintf(err, (size_t)errlen, "out of memory");
        goto done;
    }

    qh_zero(qh, stderr);
    char flags[] = "qhull d Qt Qbb Qz";
    int exitcode = qh_new_qhull(qh, 2, np, pts, False, flags, NULL, stderr);
    if (exitcode) {
        snprintf(err, (size_t)errlen, "qhull failed (code %d)", exitcode);
        goto freeqh;
    }
    facetT *facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
        if (facet->upperdelaunay) continue;
        tri_t t;
        double cx[3], cy[3];
        int k = 0;
        FOREACHvertex_(facet->vertices) {
            int id = qh_pointid(qh, vertex->point);
            if (k < 3) {
                int img = id / n;
                t.p[k] = id % n;
                t.ox[k] = img % side - R;
                t.oy[k] = img / side - R;
                cx[k] = pts[2 * id];
                cy[k] = pts[2 * id + 1];
            }
            k++;
        }
        if (k != 3) {
            snprintf(err, (size_t)errlen, "qhull returned a facet with %d vertices", k);
            goto freeqh;
        }
        int lo = 0;
        for (int i = 1; i < 3; i++)
            if (corner_less(&t, i, lo)) lo = i;
        if (t.ox[lo] != 0 || t.oy[lo] != 0) continue;
        /* orient CCW */
        double cr = (cx[1] - cx[0]) * (cy[2] - cy[0]) - (cy[1] - cy[0]) * (cx[2] - cx[0]);
        if (cr < 0) {
            tri_t s = t;
            double sx = cx[1], sy = cy[1];
            t.p[1] = s.p[2]; t.ox[1] = s.ox[2]; t.oy[1] = s.oy[2];
            t.p[2] = s.p[1]; t.ox[2] = s.ox[1]; t.oy[2] = s.oy[1];
            cx[1] = cx[2]; cy[1] = cy[2];
            cx[2] = sx; cy[2] = sy;
        }
        /* circumcentre relative to corner 0 */
        double bx = cx[1] - cx[0], by = cy[1] - cy[0];
        double gx = cx[2] - cx[0], gy = cy[2] - cy[0];
        double d = 2.0 * (bx * gy - by * gx);
        if (!(fabs(d) > 0.0)) {
            snprintf(err, (size_t)errlen, "degenerate Delaunay triangle");
            goto freeqh;
        }
        double b2 = bx * bx + by * by, g2 = gx * gx + gy * gy;
        double ux = (gy * b2 - by * g2) / d, uy = (bx * g2 - gx * b2) / d;
        if (ntri == cap) {
            snprintf(err, (size_t)errlen,
                     "more than %d Delaunay triangles for %d points: not a torus triangulation",
                     cap, n);
            goto freeqh;
        }
        tris[ntri] = t;
        ccx[ntri] = cx[0] + ux;
        ccy[ntri] = cy[0] + uy;
        ntri++;
    }
    if (ntri != 2 * n) {
        snprintf(err, (size_t)errlen, "%d Delaunay triangles for %d points, expected %d", ntri,
                 n, 2 * n);
        goto freeqh;
    }

    m = mesh_alloc(n, ntri);
    ring = malloc(sizeof(angv_t) * (size_t)n * MESH_KMAX);
    ringn = calloc((size_t)n, sizeof(int));
    if (!m || !ring || !ringn) {
        snprintf(err, (size_t)errlen, "out of memory");
        goto freeqh;
    }
    m->box = box_make(Lx, Ly, 0.0);
    for (int v = 0; v < ntri; v++) {
        for (int k = 0; k < 3; k++) {
            int c = tris[v].p[k];
            if (ringn[c] == MESH_KMAX) {
                snprintf(err, (size_t)errlen, "Voronoi cell %d has more than %d sides", c,
                         MESH_KMAX);
                goto freeqh;
            }
            double gxk = px[c] + tris[v].ox[k] * Lx, gyk = py[c] + tris[v].oy[k] * Ly;
            angv_t *e = ring + (size_t)c * MESH_KMAX + ringn[c]++;
            e->ang = atan2(ccy[v] - gyk, ccx[v] - gxk);
            e->v = v;
        }
        m->x[v] = ccx[v];
        m->y[v] = ccy[v];
        box_wrap(&m->box, &m->x[v], &m->y[v]);
    }
    for (int c = 0; c < n; c++) {
        angv_t *r = ring + (size_t)c * MESH_KMAX;
        qsort(r, (size_t)ringn[c], sizeof *r, angv_cmp);
        m->nv[c] = ringn[c];
        for (int j = 0; j < ringn[c]; j++) m->cv[(size_t)c * MESH_KMAX + j] = r[j].v;
    }
    /* Geometry is computed from minimum-image edges: in a box of only a few
     * cells some Voronoi edge can be longer than half the box, and then the
     * tissue cannot be represented.  Say so instead of going on. */
    char why[200];
    if (mesh_build_vertex_view(m, why, sizeof why) != 0 ||
        mesh_check(m, 1e-9, why, sizeof why) != 0) {
        snprintf(err, (size_t)errlen,
                 "the Voronoi tissue of %d cells is too small for minimum-image geometry "
                 "(%s); use more cells (N >= 20 works for every seed tried)", n, why);
        goto freeqh;
    }
    ok = 1;

freeqh:
    {
        int curlong, totlong;
        qh_freeqhull(qh, !qh_ALL);
        qh_memfreeshort(qh, &curlong, &totlong);
    }
done:
    free(pts);
    free(tris);
    free(ccx);
    free(ccy);
    free(ring);
    free(ringn);
    if (!ok) {
        mesh_free(m);
        return NULL;
    }
    if (mesh_renumber_vertices_by_cells(m) != 0) {
        snprintf(err, (size_t)errlen, "out of memory");
        mesh_free(m);
        return NULL;
    }
    return m;
}

/* Index of cell (x, y) along the Hilbert curve filling a 2^order square
 * (the classic rotate-and-reflect walk). */
static unsigned long long hilbert_index(unsigned order, unsigned x, unsigned y)
{
    unsigned long long d = 0;
    for (unsigned s = 1u << (order - 1); s > 0; s >>= 1) {
        unsigned rx = (x & s) > 0, ry = (y & s) > 0;
        d += (unsigned long long)s * s * ((3 * rx) ^ ry);
        if (ry == 0) {  /* rotate the quadrant */
            if (rx == 1) {
                x = s - 1 - (x & (s - 1));
                y = s - 1 - (y & (s - 1));
            }
            unsigned t = x;
            x = y;
            y = t;
        }
        x &= s - 1;
        y &= s - 1;
    }
    return d;
}

typedef struct {
    unsigned long long key;
    int i;
} hkey_t;

static int hkey_cmp(const void *a, const void *b)
{
    const hkey_t *p = a, *q = b;
    if (p->key != q->key) return p->key < q->key ? -1 : 1;
    return (p->i > q->i) - (p->i < q->i);
}

int voronoi_hilbert_order(double L, int n, double *px, double *py)
{
    const unsigned order = 16, side = 1u << order;
    hkey_t *k = malloc(sizeof(hkey_t) * (size_t)n);
    double *tmp = malloc(sizeof(double) * 2 * (size_t)n);
    if (!k || !tmp) {
        free(k);
        free(tmp);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        double fx = px[i] / L * side, fy = py[i] / L * side;
        unsigned gx = fx < 0 ? 0 : fx >= side ? side - 1 : (unsigned)fx;
        unsigned gy = fy < 0 ? 0 : fy >= side ? side - 1 : (unsigned)fy;
        k[i].key = hilbert_index(order, gx, gy);
        k[i].i = i;
    }
    qsort(k, (size_t)n, sizeof *k, hkey_cmp);
    for (int i = 0; i < n; i++) {
        tmp[i] = px[k[i].i];
        tmp[n + i] = py[k[i].i];
    }
    memcpy(px, tmp, sizeof(double) * (size_t)n);
    memcpy(py, tmp + n, sizeof(double) * (size_t)n);
    free(k);
    free(tmp);
    return 0;
}

/* Renumber the cells of m so that, in each half of the numbering (the
 * shares of two threads, par.h: cells [0, H) and [H, N), H = ceil(N/2)),
 * the cells that share a vertex with the other half come where the halves
 * meet: last in the first half, first in the second, each group keeping
 * its order; the vertices are then numbered by the cells again.  The lines
 * of the tables that two threads exchange every step then sit together
 * instead of strewn through each share (docs/PERFORMANCE.md, session 15).
 * Each cell keeps its list (so its geometry, to the bit).  0, or -1 when
 * out of memory. */
static int number_halves_meeting(mesh_t *m)
{
    int N = m->N, V = m->V, H = (N + 1) / 2;
    char *touch = calloc((size_t)N, 1);
    int *order = malloc(sizeof(int) * (size_t)N), *inv = malloc(sizeof(int) * (size_t)N);
    int *cv = malloc(sizeof(int) * MESH_KMAX * (size_t)N), *nv = malloc(sizeof(int) * (size_t)N);
    int rc = -1;
    if (!touch || !order || !inv || !cv || !nv) goto out;
    for (int v = 0; v < V; v++) {
        const int *c = m->vc + 3 * v;
        if (c[0] < 0) continue;
        int h = c[0] >= H;
        if ((c[1] >= H) == h && (c[2] >= H) == h) continue;
        touch[c[0]] = touch[c[1]] = touch[c[2]] = 1;
    }
    int k = 0;
    for (int pass = 0; pass < 4; pass++) {  /* inner first half, its rim, the second's rim, inner */
        int lo = pass < 2 ? 0 : H, hi = pass < 2 ? H : N, rim = pass == 1 || pass == 2;
        for (int c = lo; c < hi; c++)
            if (touch[c] == rim) order[k++] = c;
    }
    for (int i = 0; i < N; i++) {
        inv[order[i]] = i;
        nv[i] = m->nv[order[i]];
        memcpy(cv + (size_t)i * MESH_KMAX, m->cv + (size_t)order[i] * MESH_KMAX,
               sizeof(int) * MESH_KMAX);
    }
    memcpy(m->nv, nv, sizeof(int) * (size_t)N);
    memcpy(m->cv, cv, sizeof(int) * MESH_KMAX * (size_t)N);
    for (int i = 0; i < 3 * V; i++)
        if (m->vc[i] >= 0) m->vc[i] = inv[m->vc[i]];
    rc = mesh_renumber_vertices_by_cells(m);
out:
    free(touch);
    free(order);
    free(inv);
    free(cv);
    free(nv);
    return rc;
}

mesh_t *voronoi_random(int N, unsigned long seed, char *err, int errlen)
{
    return voronoi_random_lloyd(N, seed, 0, err, errlen);
}

mesh_t *voronoi_random_lloyd(int N, unsigned long seed, int lloyd, char *err, int errlen)
{
    double L = sqrt((double)N);
    double *p = malloc(sizeof(double) * 2 * (size_t)N);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    mesh_t *m = NULL;
    if (!p || !r) {
        snprintf(err, (size_t)errlen, "out of memory");
    } else {
        gsl_rng_set(r, seed);
        for (int i = 0; i < N; i++) {
            p[i] = L * gsl_rng_uniform(r);
            p[N + i] = L * gsl_rng_uniform(r);
        }
        if (voronoi_hilbert_order(L, N, p, p + N) != 0)
            snprintf(err, (size_t)errlen, "out of memory");
        else
            m = voronoi_periodic(L, L, N, p, p + N, err, errlen);
        /* Lloyd iterations: move each point to its cell's centroid */
        for (int it = 0; it < lloyd && m; it++) {
            for (int i = 0; i < N; i++) mesh_cell_centroid(m, i, &p[i], &p[N + i]);
            mesh_free(m);
            m = voronoi_periodic(L, L, N, p, p + N, err, errlen);
        }
        /* last: a tessellation after it would number the cells by the
         * points again */
        if (m && number_halves_meeting(m) != 0) {
            snprintf(err, (size_t)errlen, "out of memory");
            mesh_free(m);
            m = NULL;
        }
    }
    free(p);
    if (r) gsl_rng_free(r);
    return m;
}

mesh_t *voronoi_hexagonal(int ncol, int nrow, double area, char *err, int errlen)
{
    if (ncol < 2 || ncol % 2 || nrow < 1) {
        snprintf(err, (size_t)errlen, "hexagonal tissue needs an even ncol >= 2 and nrow >= 1");
        return NULL;
    }
    int N = ncol * nrow;
    double a = sqrt(2.0 * area / (3.0 * sqrt(3.0)));
    double h = sqrt(3.0) * a;
    double *p = malloc(sizeof(double) * 2 * (size_t)N);
    if (!p) {
        snprintf(err, (size_t)errlen, "out of memory");
        return NULL;
    }
    /* centres of flat-top hexagons; shifted off the box edges so that no
     * Voronoi vertex falls exactly on a boundary */
    for (int i = 0; i < ncol; i++)
        for (int j = 0; j < nrow; j++) {
            int c = i * nrow + j;
            p[c] = (i + 0.5) * 1.5 * a;
            p[N + c] = (j + 0.25 + (i % 2 ? 0.5 : 0.0)) * h;
        }
    mesh_t *m = voronoi_periodic(ncol * 1.5 * a, nrow * h, N, p, p + N, err, errlen);
    free(p);
    return m;
}
