#include "coarse.h"

#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double cg_point(const cg_kernel_t *k, const box_t *b, int N, const double *cx, const double *cy,
                const double *a, const double *bv, double X, double Y, double *A, double *B)
{
    double rc2 = k->rcut * k->rcut, h = -0.5 / (k->lw * k->lw);
    double sw = 0.0, sa = 0.0, sb = 0.0;
    for (int c = 0; c < N; c++) {
        double dx = cx[c] - X, dy = cy[c] - Y;
        geom_min_image_wrapped(b, &dx, &dy);
        double r2 = dx * dx + dy * dy;
        /* also false for NaN: extruded cells (no centroid) are left out */
        if (!(r2 < rc2)) continue;
        if (isnan(a[c]) || isnan(bv[c])) continue;  /* no value (e.g. no velocity) */
        double wt = exp(h * r2);
        sw += wt;
        sa += wt * a[c];
        sb += wt * bv[c];
    }
    *A = sw > 0 ? sa / sw : 0.0;
    *B = sw > 0 ? sb / sw : 0.0;
    return sw;
}

struct cg_bins {
    cg_kernel_t k;
    box_t b;
    int N;
    const double *cx, *cy;
    int all;            /* fewer than 3 bins along an axis: visit every cell */
    int nbx, nby;
    double bx, by;      /* bin sides */
    int *start;         /* [nbx nby + 1] */
    int *cell;          /* [N] cell indices, bin by bin, increasing within a bin */
    int *hit;           /* [N] scratch: the cells of one point that pass */
    double *hr2;        /* [N] and their r^2 */
    int capN, capB;
};

cg_bins_t *cg_bins_alloc(void) { return calloc(1, sizeof(cg_bins_t)); }

void cg_bins_free(cg_bins_t *g)
{
    if (!g) return;
    free(g->start);
    free(g->cell);
    free(g->hit);
    free(g->hr2);
    free(g);
}

/* Bins along a side of length L: as many as fit with side > rcut (plus a
 * relative margin that covers the rounding of positions and of L / n),
 * at most 512. */
static int bins_along(double L, double rcut)
{
    double n = floor(L / (rcut * (1.0 + 1e-9) + 1e-12));
    return n < 1 ? 1 : n > 512 ? 512 : (int)n;
}

static int bin_index(double v, double side, int n)
{
    int i = (int)floor(v / side);
    return i < 0 ? 0 : i >= n ? n - 1 : i;
}

int cg_bins_build(cg_bins_t *g, const cg_kernel_t *k, const box_t *b, int N, const double *cx,
                  const double *cy)
{
    g->k = *k;
    g->b = *b;
    g->N = N;
    g->cx = cx;
    g->cy = cy;
    g->nbx = bins_along(b->Lx, k->rcut);
    g->nby = bins_along(b->Ly, k->rcut);
    g->all = g->nbx < 3 || g->nby < 3;
    if (g->all) return 0;
    g->bx = b->Lx / g->nbx;
    g->by = b->Ly / g->nby;
    int nb = g->nbx * g->nby;
    if (N > g->capN) {
        int *c = realloc(g->cell, sizeof(int) * (size_t)N);
        if (c) g->cell = c;
        int *h = realloc(g->hit, sizeof(int) * (size_t)N);
        if (h) g->hit = h;
        double *r = realloc(g->hr2, sizeof(double) * (size_t)N);
        if (r) g->hr2 = r;
        if (!c || !h || !r) return -1;
        g->capN = N;
    }
    if (nb + 1 > g->capB) {
        int *s = realloc(g->start, sizeof(int) * (size_t)(nb + 1));
        if (!s) return -1;
        g->start = s;
        g->capB = nb + 1;
    }
    memset(g->start, 0, sizeof(int) * (size_t)(nb + 1));
    for (int c = 0; c < N; c++)
        if (!isnan(cx[c]) && !isnan(cy[c]))
            g->start[bin_index(cy[c], g->by, g->nby) * g->nbx + bin_index(cx[c], g->bx, g->nbx) +
                     1]++;
    for (int q = 0; q < nb; q++) g->start[q + 1] += g->start[q];
    /* counting sort in cell order: each bin lists its cells increasingly */
    for (int c = 0; c < N; c++)
        if (!isnan(cx[c]) && !isnan(cy[c]))
            g->cell[g->start[bin_index(cy[c], g->by, g->nby) * g->nbx +
                             bin_index(cx[c], g->bx, g->nbx)]++] = c;
    for (int q = nb; q > 0; q--) g->start[q] = g->start[q - 1];
    g->start[0] = 0;
    return 0;
}

double cg_point_binned(cg_bins_t *g, const double *a, const double *bv, double X, double Y,
                       double *A, double *B)
{
    const box_t *b = &g->b;
    if (g->all) return cg_point(&g->k, b, g->N, g->cx, g->cy, a, bv, X, Y, A, B);
    double rc2 = g->k.rcut * g->k.rcut, h = -0.5 / (g->k.lw * g->k.lw);
    const double *cx = g->cx, *cy = g->cy;
    int nhit = 0, jq = bin_index(Y, g->by, g->nby);
    for (int dj = -1; dj <= 1; dj++) {
        int jj = jq + dj, n = 0;  /* n: the image row (y + n Ly) that comes near Y */
        if (jj < 0) jj += g->nby, n = -1;
        else if (jj >= g->nby) jj -= g->nby, n = 1;
        /* that image of a cell is at x + n shift: look around X - n shift */
        double Xc = X - n * b->shift;
        Xc -= floor(Xc / b->Lx) * b->Lx;
        int iq = bin_index(Xc, g->bx, g->nbx);
        for (int di = -1; di <= 1; di++) {
            int ii = (iq + di + g->nbx) % g->nbx;
            int q = jj * g->nbx + ii;
            for (int s = g->start[q]; s < g->start[q + 1]; s++) {
                int c = g->cell[s];
                /* cg_point's test, operation for operation */
                double dx = cx[c] - X, dy = cy[c] - Y;
                geom_min_image_wrapped(b, &dx, &dy);
                double r2 = dx * dx + dy * dy;
                if (!(r2 < rc2)) continue;
                if (isnan(a[c]) || isnan(bv[c])) continue;
                /* insertion in increasing cell index: cg_point's order of summation */
                int p = nhit++;
                while (p > 0 && g->hit[p - 1] > c) {
                    g->hit[p] = g->hit[p - 1];
                    g->hr2[p] = g->hr2[p - 1];
                    p--;
                }
                g->hit[p] = c;
                g->hr2[p] = r2;
            }
        }
    }
    double sw = 0.0, sa = 0.0, sb = 0.0;
    for (int p = 0; p < nhit; p++) {
        int c = g->hit[p];
        double wt = exp(h * g->hr2[p]);
        sw += wt;
        sa += wt * a[c];
        sb += wt * bv[c];
    }
    *A = sw > 0 ? sa / sw : 0.0;
    *B = sw > 0 ? sb / sw : 0.0;
    return sw;
}

void cg_grid_binned(cg_bins_t *g, const double *a, const double *bv, int nx, int ny, double *A,
                    double *B)
{
    double hx = g->b.Lx / nx, hy = g->b.Ly / ny;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++)
            cg_point_binned(g, a, bv, (i + 0.5) * hx, (j + 0.5) * hy, &A[j * nx + i],
                            &B[j * nx + i]);
}

int cg_grid(const cg_kernel_t *k, const box_t *b, int N, const double *cx, const double *cy,
            const double *a, const double *bv, int nx, int ny, double *A, double *B)
{
    cg_bins_t *g = cg_bins_alloc();
    if (!g || cg_bins_build(g, k, b, N, cx, cy)) {
        cg_bins_free(g);
        return -1;
    }
    cg_grid_binned(g, a, bv, nx, ny, A, B);
    cg_bins_free(g);
    return 0;
}

void cg_element(const box_t *b, int nx, int ny, double x, double y, int *i, int *j)
{
    int ii = (int)floor(x / b->Lx * nx), jj = (int)floor(y / b->Ly * ny);
    *i = ii < 0 ? 0 : ii >= nx ? nx - 1 : ii;
    *j = jj < 0 ? 0 : jj >= ny ? ny - 1 : jj;
}
