#include "defects.h"

#include "geom.h"
#include "thresholds.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEF_PI 3.14159265358979323846

struct defects_ws {
    int nx, ny;
    double *gx, *gy;        /* coarse-grained Qxx, Qxy [nx ny] */
    unsigned char *cand;    /* [nx ny] */
    defect_t *list, *kept;  /* [nx ny] */
    cg_bins_t *bins;        /* the frame's centroids, for the coarse-graining */
};

void defects_params_default(defects_params_t *p)
{
    p->nx = p->ny = 25;
    p->method = DEFECTS_PAPER;
    p->kernel.lw = 0.8;
    p->kernel.rcut = 3.0 * 0.8;
    p->qth = VM_Q_MIN;   /* the paper's q_th: a nearly isotropic cell */
    p->ktol = 0.05;
    p->dmin = 1.5;
}

defects_ws_t *defects_ws_alloc(int nx, int ny)
{
    if (nx < 3 || ny < 3) return NULL;
    defects_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    size_t n = (size_t)nx * ny;
    w->nx = nx;
    w->ny = ny;
    w->gx = malloc(sizeof(double) * n);
    w->gy = malloc(sizeof(double) * n);
    w->cand = malloc(n);
    w->list = malloc(sizeof(defect_t) * n);
    w->kept = malloc(sizeof(defect_t) * n);
    w->bins = cg_bins_alloc();
    if (!w->gx || !w->gy || !w->cand || !w->list || !w->kept || !w->bins) {
        defects_ws_free(w);
        return NULL;
    }
    return w;
}

void defects_ws_free(defects_ws_t *w)
{
    if (!w) return;
    free(w->gx);
    free(w->gy);
    free(w->cand);
    free(w->list);
    free(w->kept);
    cg_bins_free(w->bins);
    free(w);
}

const double *defects_grid_qxx(const defects_ws_t *w) { return w->gx; }
const double *defects_grid_qxy(const defects_ws_t *w) { return w->gy; }

double defects_winding(const double th[8])
{
    const double hp = 0.5 * DEF_PI;
    double s = 0.0;
    for (int n = 0; n < 8; n++) {
        double d = th[(n + 1) % 8] - th[n];
        if (d < -hp) d += DEF_PI;
        else if (d > hp) d -= DEF_PI;
        s += d;
    }
    return s / (2.0 * DEF_PI);
}

static int by_index(const void *pa, const void *pb)
{
    const defect_t *a = pa, *b = pb;
    if (a->j != b->j) return (a->j > b->j) - (a->j < b->j);
    return (a->i > b->i) - (a->i < b->i);
}

/* order for duplicate removal: k nearest +-1/2, then smallest |Q^|, then grid index */
static int by_quality(const void *pa, const void *pb)
{
    const defect_t *a = pa, *b = pb;
    double qa = fabs(fabs(a->k) - 0.5), qb = fabs(fabs(b->k) - 0.5);
    if (qa < qb) return -1;
    if (qa > qb) return 1;
    if (a->amp < b->amp) return -1;
    if (a->amp > b->amp) return 1;
    return by_index(pa, pb);
}

/* Director angle at grid point (i, j) for i, j possibly one beyond the
 * grid: x periodic; beyond the top or bottom of a sheared box the point
 * is not a grid point of the sheared image, and Q^ is evaluated there. */
static double grid_angle(defects_ws_t *w, const defects_params_t *p, const box_t *b,
                         const double *Qxx, const double *Qxy, int ii, int jj)
{
    int nx = p->nx, ny = p->ny;
    double qx, qy;
    if ((jj < 0 || jj >= ny) && b->shift != 0.0) {
        double X = (ii + 0.5) * (b->Lx / nx), Y = (jj + 0.5) * (b->Ly / ny);
        box_wrap(b, &X, &Y);
        cg_point_binned(w->bins, Qxx, Qxy, X, Y, &qx, &qy);
    } else {
        ii = (ii + nx) % nx;
        jj = (jj + ny) % ny;
        qx = w->gx[jj * nx + ii];
        qy = w->gy[jj * nx + ii];
    }
    return 0.5 * atan2(qy, qx);
}

/* Method DEFECTS_PLAQUETTE (defects.h, P2 and P3) on the coarse-grained
 * grid and candidates already in w.  Returns the number of defects in
 * w->kept, in plaquette order. */
static int plaquettes(defects_ws_t *w, const defects_params_t *p, const box_t *b,
                      const double *Qxx, const double *Qxy, int *nplus, int *nminus)
{
    const double hp = 0.5 * DEF_PI;
    int nx = p->nx, ny = p->ny, n = 0, np = 0, nm = 0;
    double hx = b->Lx / nx, hy = b->Ly / ny;
    static const int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            double th[4];
            for (int c = 0; c < 4; c++) th[c] = grid_angle(w, p, b, Qxx, Qxy, i + ci[c], j + cj[c]);
            int m = 0;
            for (int c = 0; c < 4; c++) {
                double d = th[(c + 1) % 4] - th[c];
                m += (d < -hp) - (d > hp);
            }
            if (m == 0) continue;
            /* the core: a candidate corner first, then the smallest |Q^| */
            int best = -1, bcand = 0;
            double bamp = 0.0;
            for (int c = 0; c < 4; c++) {
                int ii = (i + ci[c]) % nx, jj = (j + cj[c]) % ny;
                int cand = w->cand[jj * nx + ii];
                double gx = w->gx[jj * nx + ii], gy = w->gy[jj * nx + ii];
                double amp = sqrt(2.0 * (gx * gx + gy * gy));
                if (best < 0 || cand > bcand || (cand == bcand && amp < bamp)) {
                    best = c;
                    bcand = cand;
                    bamp = amp;
                }
            }
            defect_t *d = &w->kept[n++];
            d->i = (i + ci[best]) % nx;
            d->j = (j + cj[best]) % ny;
            d->x = (d->i + 0.5) * hx;
            d->y = (d->j + 0.5) * hy;
            d->k = 0.5 * m;
            d->amp = bamp;
            if (m > 0) np += m;
            else nm -= m;
        }
    *nplus = np;
    *nminus = nm;
    return n;
}

int defects_find(defects_ws_t *w, const defects_params_t *p, const box_t *b, int N,
                 const double *cx, const double *cy, const double *Qxx, const double *Qxy,
                 const defect_t **out, int *nplus, int *nminus)
{
    int nx = p->nx, ny = p->ny;
    if (nx != w->nx || ny != w->ny) return -1;
    double hx = b->Lx / nx, hy = b->Ly / ny;
    if (cg_bins_build(w->bins, &p->kernel, b, N, cx, cy)) return -1;
    cg_grid_binned(w->bins, Qxx, Qxy, nx, ny, w->gx, w->gy);
    memset(w->cand, 0, (size_t)nx * ny);
    double qth2 = p->qth * p->qth;
    for (int c = 0; c < N; c++)
        if (!isnan(cx[c]) && !isnan(cy[c]) &&  /* extruded cells mark nothing */
            2.0 * (Qxx[c] * Qxx[c] + Qxy[c] * Qxy[c]) < qth2) {
            int i, j;
            cg_element(b, nx, ny, cx[c], cy[c], &i, &j);
            w->cand[j * nx + i] = 1;
        }
    if (p->method == DEFECTS_PLAQUETTE) {
        int n = plaquettes(w, p, b, Qxx, Qxy, nplus, nminus);
        *out = w->kept;
        return n;
    }
    static const int di[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    static const int dj[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    int n = 0;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            if (!w->cand[j * nx + i]) continue;
            double th[8];
            for (int r = 0; r < 8; r++) th[r] = grid_angle(w, p, b, Qxx, Qxy, i + di[r], j + dj[r]);
            double k = defects_winding(th);
            if (fabs(k - 0.5) < p->ktol || fabs(k + 0.5) < p->ktol) {
                defect_t *d = &w->list[n++];
                d->x = (i + 0.5) * hx;
                d->y = (j + 0.5) * hy;
                d->k = k;
                d->i = i;
                d->j = j;
                double gx = w->gx[j * nx + i], gy = w->gy[j * nx + i];
                d->amp = sqrt(2.0 * (gx * gx + gy * gy));
            }
        }
    qsort(w->list, (size_t)n, sizeof(defect_t), by_quality);
    int nk = 0, np = 0, nm = 0;
    double dmin2 = p->dmin * p->dmin;
    for (int a = 0; a < n; a++) {
        const defect_t *d = &w->list[a];
        int dup = 0;
        for (int e = 0; e < nk && !dup; e++) {
            const defect_t *o = &w->kept[e];
            if ((o->k > 0) != (d->k > 0)) continue;
            double dx = d->x - o->x, dy = d->y - o->y;
            geom_min_image_wrapped(b, &dx, &dy);
            dx /= hx;
            dy /= hy;
            if (dx * dx + dy * dy < dmin2) dup = 1;
        }
        if (dup) continue;
        w->kept[nk++] = *d;
        if (d->k > 0) np++;
        else nm++;
    }
    qsort(w->kept, (size_t)nk, sizeof(defect_t), by_index);
    *out = w->kept;
    *nplus = np;
    *nminus = nm;
    return nk;
}
