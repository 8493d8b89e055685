#include "coarse.h"

#include "geom.h"

#include <math.h>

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

void cg_grid(const cg_kernel_t *k, const box_t *b, int N, const double *cx, const double *cy,
             const double *a, const double *bv, int nx, int ny, double *A, double *B)
{
    double hx = b->Lx / nx, hy = b->Ly / ny;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++)
            cg_point(k, b, N, cx, cy, a, bv, (i + 0.5) * hx, (j + 0.5) * hy, &A[j * nx + i],
                     &B[j * nx + i]);
}

void cg_element(const box_t *b, int nx, int ny, double x, double y, int *i, int *j)
{
    int ii = (int)floor(x / b->Lx * nx), jj = (int)floor(y / b->Ly * ny);
    *i = ii < 0 ? 0 : ii >= nx ? nx - 1 : ii;
    *j = jj < 0 ? 0 : jj >= ny ? ny - 1 : jj;
}
