/* coarse.h - Gaussian coarse-graining of per-cell fields (Appendix D).
 *
 *   X^(R) = sum_{|R - R_J| < R_cut} w(R - R_J) X_J / sum_{|R - R_J| < R_cut} w(R - R_J),
 *   w(d) = exp(-|d|^2 / (2 lw^2)) / (sqrt(2 pi) lw),
 *
 * with R_J the cell centroids and |R - R_J| the minimum-image distance
 * (Lees-Edwards box).  The prefactor of w cancels.  A point with no
 * centroid within R_cut gets X^ = 0 (never happens with R_cut = 3 lw and
 * the cell density 1 of the paper's tissues).  Two components are averaged
 * at once: (Qxx, Qxy) or (vx, vy).
 *
 * Only live cells count: a cell with a NaN centroid (extruded by a T2) or
 * a NaN value (a velocity of a cell extruded before the next frame) is
 * left out of both sums.
 *
 * The grid: nx x ny points at the centres of the grid elements,
 * R_ij = ((i + 1/2) Lx/nx, (j + 1/2) Ly/ny), stored row by row (index
 * j nx + i); element (i, j) is [i Lx/nx, (i+1) Lx/nx) x [j Ly/ny, (j+1) Ly/ny). */
#ifndef VM_COARSE_H
#define VM_COARSE_H

#include "box.h"

typedef struct {
    double lw;     /* kernel width */
    double rcut;   /* cutoff radius, 3 lw in the paper */
} cg_kernel_t;

/* Coarse-grained (a, b) at the point (X, Y) (inside the box); returns the
 * sum of the weights (0 when no centroid is within rcut). */
double cg_point(const cg_kernel_t *k, const box_t *b, int N, const double *cx, const double *cy,
                const double *a, const double *bv, double X, double Y, double *A, double *B);

/* The same on the nx x ny grid: A, B [nx ny]. */
void cg_grid(const cg_kernel_t *k, const box_t *b, int N, const double *cx, const double *cy,
             const double *a, const double *bv, int nx, int ny, double *A, double *B);

/* Grid element holding the point (x, y) (inside the box). */
void cg_element(const box_t *b, int nx, int ny, double x, double y, int *i, int *j);

#endif
