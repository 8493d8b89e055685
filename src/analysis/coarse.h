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

/* The same on the nx x ny grid: A, B [nx ny] (through the bins below).
 * Returns 0, or -1 when out of memory. */
int cg_grid(const cg_kernel_t *k, const box_t *b, int N, const double *cx, const double *cy,
            const double *a, const double *bv, int nx, int ny, double *A, double *B);

/* Cell bins, so that a point's sum visits the cells of 3 x 3 bins instead
 * of all N: the box is cut into nbx x nby bins of side at least rcut (a
 * little more, for rounding), and every centroid within rcut of a point
 * (through any Lees-Edwards image) lies in the point's bin or one of its 8
 * neighbours, the rows across the top or bottom taken at the x shifted by
 * the image's offset.  cg_point_binned then applies cg_point's own test
 * (the same minimum image, r < rcut) to those cells and sums the ones that
 * pass in increasing cell index, exactly as cg_point does, so the result
 * is bit for bit cg_point's.  With fewer than 3 bins along an axis (a box
 * under 3 rcut) every cell is visited.  The cost of a point is that of the
 * ~ 9 (rcut + margin)^2 cells around it, so a grid of fixed spacing costs
 * O(N) instead of O(N^2). */
typedef struct cg_bins cg_bins_t;

cg_bins_t *cg_bins_alloc(void);
void cg_bins_free(cg_bins_t *g);
/* Sort the live centroids (NaN: left out) into bins for kernel k and box b.
 * The bins keep pointers to cx, cy, which must outlive their use.
 * Returns 0, or -1 when out of memory. */
int cg_bins_build(cg_bins_t *g, const cg_kernel_t *k, const box_t *b, int N, const double *cx,
                  const double *cy);
/* cg_point over the binned cells (the k, b and centroids of the build). */
double cg_point_binned(cg_bins_t *g, const double *a, const double *bv, double X, double Y,
                       double *A, double *B);
/* cg_grid over the binned cells. */
void cg_grid_binned(cg_bins_t *g, const double *a, const double *bv, int nx, int ny, double *A,
                    double *B);

/* Grid element holding the point (x, y) (inside the box). */
void cg_element(const box_t *b, int nx, int ny, double x, double y, int *i, int *j);

#endif
