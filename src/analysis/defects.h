/* defects.h - topological defects of the cell nematic field (Appendix D).
 *
 * The algorithm, step by step:
 *  1. Coarse-grain Q on the nx x ny grid (coarse.h: Gaussian, width lw,
 *     cutoff 3 lw, minimum-image distances).
 *  2. Candidate elements: grid elements holding the centroid of at least
 *     one cell with q_J < qth (the cell's own q, not the coarse-grained one).
 *  3. For each candidate element, the winding number around its grid point
 *     from the 8 surrounding grid points, taken counter-clockwise
 *     (E, NE, N, NW, W, SW, S, SE; periodic):
 *        theta = 1/2 atan2(Q^xy, Q^xx),
 *        k = 1/(2 pi) sum_n (theta_{n+1} - theta_n + a_n),   theta_9 = theta_1,
 *     a_n = 0 if |dtheta| <= pi/2, +pi if dtheta < -pi/2, -pi if dtheta > pi/2.
 *     With a Lees-Edwards strain, a ring point beyond the top or bottom
 *     edge is not a grid point of the sheared image; Q^ is then evaluated
 *     at that point itself.
 *  4. Candidates with |k - 1/2| < ktol are +1/2 defects, |k + 1/2| < ktol
 *     -1/2 defects (ktol = 0.05).
 *  5. Duplicates: of two defects of the same sign closer than dmin grid
 *     spacings (distance in units of the grid spacing along each axis,
 *     minimum image; dmin = 1.5, so the 8 neighbours of an element are
 *     within it), only the one with k closer to +-1/2 is kept.  Done
 *     greedily: defects sorted by |k -+ 1/2|, then (because k is a
 *     half-integer up to rounding, so that ties are the rule) by the
 *     coarse-grained amplitude |Q^| at the point, smallest first (the
 *     point nearest the core), then by grid index; each is kept unless a
 *     kept defect of its sign lies within dmin.
 * A defect's position is its grid point.
 *
 * That is the paper's rule (method DEFECTS_PAPER, the default).  Its
 * counts need not balance: a core whose cells all have q_J >= qth marks no
 * candidate and is missed, although on a torus the charges must add up to
 * zero.  Method DEFECTS_PLAQUETTE counts every defect the coarse-grained
 * field has, at grid resolution:
 *  P1. Q^ on the grid as in step 1 (and the candidates as in step 2).
 *  P2. The charge of every plaquette, the square of grid points (i, j),
 *      (i+1, j), (i+1, j+1), (i, j+1) taken counter-clockwise, from the
 *      same rule as step 3 on its 4 steps: with the raw steps summing to
 *      zero around a closed loop, the winding is exactly
 *        k = (#(steps < -pi/2) - #(steps > pi/2)) / 2,
 *      an integer count, so no tolerance enters.  k = +-1/2 is a defect
 *      of that sign (k = +-1, four steps of exactly pi/2, counts twice).
 *  P3. Its position: the plaquette's corner whose element is a candidate
 *      (step 2), and among several (or none) the one with the smallest
 *      |Q^| (nearest the core), then the first counter-clockwise from
 *      (i, j); the candidates' rule only locates cores here, it decides
 *      nothing about their existence.  No duplicates are removed: every
 *      plaquette is its own defect, so nothing is counted twice.
 * Every grid step belongs to two plaquettes, once in each direction, and
 * the rule is antisymmetric, so on a box without strain the charges of
 * all plaquettes add up to exactly zero: N_plus = N_minus, always.  With a
 * Lees-Edwards strain the top row's plaquettes close through the
 * off-grid points of step 3, and the sum is zero whenever the field is
 * resolved by the grid along that row.  Spurious pairs of opposite sign
 * (in neighbouring plaquettes, where |Q^| is small) count in both N_plus
 * and N_minus.
 *
 * Extruded cells (T2; NaN centroid, and Q = 0 in vmsim's files) take part
 * in neither step 1 (coarse.h) nor step 2: only a live cell with q_J < qth
 * marks a candidate. */
#ifndef VM_DEFECTS_H
#define VM_DEFECTS_H

#include "box.h"
#include "coarse.h"

typedef enum { DEFECTS_PAPER = 0, DEFECTS_PLAQUETTE = 1 } defects_method_t;

typedef struct {
    int nx, ny;
    defects_method_t method; /* DEFECTS_PAPER */
    cg_kernel_t kernel;   /* lw = 0.8, rcut = 3 lw */
    double qth;           /* 0.2 */
    double ktol;          /* 0.05 */
    double dmin;          /* 1.5 grid spacings */
} defects_params_t;

/* The paper's method and values: 25 x 25, lw 0.8, rcut 2.4, qth 0.2, ktol
 * 0.05, dmin 1.5 (ktol and dmin are not used by DEFECTS_PLAQUETTE). */
void defects_params_default(defects_params_t *p);

typedef struct {
    double x, y;     /* grid point */
    double k;        /* winding number (+-1/2 up to rounding) */
    double amp;      /* |Q^| there, sqrt(Tr Q^2) */
    int i, j;        /* grid element */
} defect_t;

typedef struct defects_ws defects_ws_t;

defects_ws_t *defects_ws_alloc(int nx, int ny);
void defects_ws_free(defects_ws_t *w);

/* Find the defects of one frame: centroids cx, cy and Q of N cells.
 * Returns the number of defects (their list in *out, owned by w, valid
 * until the next call), or -1 when out of memory or the grid size does
 * not match the workspace. *nplus, *nminus count the two signs (a charge
 * +-1 plaquette counts twice), so the net charge is (nplus - nminus) / 2. */
int defects_find(defects_ws_t *w, const defects_params_t *p, const box_t *b, int N,
                 const double *cx, const double *cy, const double *Qxx, const double *Qxy,
                 const defect_t **out, int *nplus, int *nminus);

/* Winding number of the 8 angles th[0..7] taken in order (step 3). */
double defects_winding(const double th[8]);

/* The coarse-grained field of the last defects_find: Qxx^, Qxy^ [nx ny]. */
const double *defects_grid_qxx(const defects_ws_t *w);
const double *defects_grid_qxy(const defects_ws_t *w);

#endif
