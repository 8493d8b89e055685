/* voronoi.h - the periodic Voronoi tessellation of a point set.
 *
 * Built on Qhull's Delaunay triangulation (libqhull_r): it is robust to
 * near-degenerate input, which hand-written incremental Delaunay code
 * rarely is.  The points are replicated over the neighbouring periodic
 * images, triangulated once, and each periodic triangle is kept exactly
 * once: in the copy where its lexicographically smallest corner (point
 * index, image offset) lies in the central image.  This is an integer
 * rule, so no triangle is lost or doubled by rounding at the box edge.
 * The circumcentres are the Voronoi vertices; each cell's vertices are
 * ordered by angle around its generator (Voronoi cells are convex and
 * contain it), which gives the CCW cell lists. */
#ifndef VM_VORONOI_H
#define VM_VORONOI_H

#include "mesh.h"

/* Tessellate n points (px, py inside [0,Lx) x [0,Ly), no shear) into a
 * mesh of n cells and 2n vertices; cell J is the Voronoi cell of point J,
 * and the vertices are numbered in the order of their first appearance in
 * the cell lists (mesh_renumber_vertices_by_cells).  Returns NULL with a
 * message in err on failure. */
mesh_t *voronoi_periodic(double Lx, double Ly, int n, const double *px, const double *py,
                         char *err, int errlen);

/* The paper's initial tissue before relaxation: N points uniform in a
 * square box of side sqrt(N) (GSL mt19937 seeded with seed, x then y for
 * each point), numbered along a Hilbert curve (voronoi_hilbert_order), so
 * that cells and vertices close in space are close in memory, then
 * tessellated.  Then, in each half of the cells' numbering (the shares of
 * two threads), the cells that share a vertex with the other half are
 * moved to where the halves meet (the end of the first half, the start of
 * the second), in their Hilbert order, and the vertices are numbered by
 * the cells again: the two threads then exchange few lines of the tables. */
mesh_t *voronoi_random(int N, unsigned long seed, char *err, int errlen);
/* The same with lloyd Lloyd iterations (each point moved to the centroid
 * of its cell and the tissue rebuilt) before the cells of the halves are
 * moved: fewer tiny cells. */
mesh_t *voronoi_random_lloyd(int N, unsigned long seed, int lloyd, char *err, int errlen);

/* Reorder n points (px, py in [0,L) x [0,L)) along a Hilbert curve on a
 * 2^16 x 2^16 grid (ties by the original index: deterministic).  0, or -1
 * when out of memory (points unchanged). */
int voronoi_hilbert_order(double L, int n, double *px, double *py);

/* A regular tissue of ncol x nrow hexagons of the given area, two edges of
 * each along x ("flat top"); ncol must be even.  Box: ncol * 3a/2 by
 * nrow * sqrt(3) a, with a the side, so the tissue is force-free. */
mesh_t *voronoi_hexagonal(int ncol, int nrow, double area, char *err, int errlen);

#endif
