/* correlations.h - spatial correlation functions of cell velocities and Q.
 *
 * Appendix D, with centroid-to-centroid minimum-image distances r_IJ:
 *
 *   C_v(R) = < v_I . v_J >_{R - dR < r_IJ <= R} / < v_J . v_J >_J
 *   C_Q(R) = < Q_I : Q_J >_{R - dR < r_IJ <= R} / < Q_J : Q_J >_J
 *
 * Q_I : Q_J = Tr(Q_I Q_J) = 2 (Qxx_I Qxx_J + Qxy_I Qxy_J).  Bins k = 0 ..
 * nbins-1 are (k dR, (k+1) dR] and are labelled by their upper edge
 * R_k = (k+1) dR, as in the paper's formula; distinct pairs only (I != J,
 * each unordered pair once, which leaves the ratios unchanged).
 *
 * Extruded cells (T2): a cell with a NaN position takes part in nothing
 * (pairs, normalisations); a live cell with a NaN velocity (extruded
 * before the next frame) takes part in C_Q but not in C_v, whose pairs
 * and normalisation <v.v> are then those of the cells with a velocity
 * (a second pass over the pairs, only for such frames).  npairs counts
 * the pairs of live cells.
 *
 * One frame at a time (corr_frame); averaging over frames is the caller's
 * (vmanalyze averages the per-frame C(R) over the window's frames).
 *
 * Speed: the cells are sorted into a grid of blocks.  A pair of blocks is
 * skipped when no image of one comes within rmax of the other; when rmax
 * is small enough against the box, only the blocks within reach of each
 * block are enumerated at all (rows and columns around it, the rows across
 * the Lees-Edwards edge at the shifted columns), so the cost is ~ N rmax^2,
 * not ~ (number of blocks)^2; when exactly one image does, all its pairs use that one offset
 * (it is their minimum image whenever they are within rmax); otherwise
 * every pair takes its own minimum image.  Every pair is still looked at
 * exactly (no sampling): with rmax = L/2 that is ~ (pi/4) N^2/2 pairs.  The
 * pair loop has no branch: a pair beyond rmax falls into an overflow bin,
 * and the bins of a run of pairs are computed in one vectorised pass.  A
 * pair belongs to bin k when ceil(r/dr) - 1 = k, r/dr computed as
 * r * (1/dr), exact for dr = 1.
 *
 * Threads (OpenMP): the block pairs are cut into at most 64 work units
 * (runs of blocks A with their blocks B >= A), a number that does not
 * depend on the thread count; each unit is summed by one thread in a fixed
 * order into its own histogram, and the units' histograms are added in
 * unit order.  C(R) is therefore the same bit for bit for every thread
 * count.
 *
 * Summaries: corr_mean_range averages C over the bins whose label lies in
 * [Rlo, Rhi] (paper: <C_v> over R in [2, 4], i.e. the bins labelled 2, 3, 4);
 * corr_first_zero is the first zero crossing, linear interpolation between
 * consecutive labelled points, starting from C(0) = 1. */
#ifndef VM_CORRELATIONS_H
#define VM_CORRELATIONS_H

#include "box.h"

typedef struct corr_ws corr_ws_t;

/* Workspace for N cells, bins of width dr up to rmax (nbins = floor(rmax /
 * dr + 1e-9)).  NULL when out of memory or nbins < 1. */
corr_ws_t *corr_ws_alloc(int N, double dr, double rmax);
void corr_ws_free(corr_ws_t *w);
int corr_nbins(const corr_ws_t *w);
/* The bin of a pair at squared distance r2 (0..nbins-1, or nbins: beyond
 * rmax or r2 = 0), exactly ceil(sqrt(r2) * (1/dr)) - 1 as above; computed
 * from a table of thresholds on r2, without the sqrt. */
int corr_bin(const corr_ws_t *w, double r2);
/* Threads for corr_frame: threads >= 1, or 0 for every core (corr_cores).
 * The default is 1. */
void corr_set_threads(corr_ws_t *w, int threads);
/* Cores available (1 without OpenMP). */
int corr_cores(void);
/* The pair loop runs four lanes wide (AVX2) when the CPU has it, else two
 * (SSE2), with the same IEEE operations, so with the same results; on = 0
 * forces the two-lane form (for tests).  Returns whether AVX2 is used. */
int corr_use_avx2(corr_ws_t *w, int on);

/* Correlations of one frame: positions x, y [N] (wrapped into box b),
 * velocities vx, vy and Q (Qxx, Qxy); either pair may be NULL, and then
 * its output is not touched.  cv, cq [nbins] get C_v, C_Q (NaN for an
 * empty bin or a vanishing normalisation); npairs [nbins] (may be NULL)
 * the number of pairs in each bin.  rmax must not exceed half the
 * shorter box side (returns -1 then, -2 when out of memory, else 0). */
int corr_frame(corr_ws_t *w, const box_t *b, const double *x, const double *y,
               const double *vx, const double *vy, const double *Qxx, const double *Qxy,
               double *cv, double *cq, double *npairs);

/* Mean of c over the bins labelled R in [Rlo, Rhi] that are not NaN (NaN
 * when there are none). */
double corr_mean_range(const double *c, int nbins, double dr, double Rlo, double Rhi);

/* First zero crossing of C(R) (NaN bins skipped, C(0) = 1 prepended), or
 * NaN when C stays positive. */
double corr_first_zero(const double *c, int nbins, double dr);

#endif
