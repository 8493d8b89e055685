/* mesh.h - topology and vertex positions of a periodic tissue.
 *
 * Every vertex is three-fold.  Two equivalent descriptions are kept in
 * step (cellGPU-style structure of arrays, so force loops stay flat):
 *
 *   vertex view:  vn[3v+k]  the k-th neighbouring vertex of v, counter-
 *                           clockwise (CCW) around v;
 *                 vc[3v+k]  the cell lying between the edges v->vn[3v+k]
 *                           and v->vn[3v+k+1 mod 3].
 *   cell view:    cv[c*MESH_KMAX + j], j < nv[c]: the vertices of cell c,
 *                 CCW; slots j >= nv[c] hold -1.
 *
 * The two agree through one rule: if c = vc[3v+k], the vertex after v in
 * c's CCW list is vn[3v+k].  mesh_check verifies all of this.
 *
 * A cell removed by a T2 (mesh_t2_collapse) keeps its index with nv = 0 and
 * an all -1 list; the two vertices it frees keep theirs with vn = vc = -1.
 *
 * Positions are stored wrapped into the box; geometry always uses
 * minimum-image edge vectors (box.h). */
#ifndef VM_MESH_H
#define VM_MESH_H

#include "box.h"

#define MESH_KMAX 16   /* most sides a cell may have; a T1 that would exceed
                          it is refused (never seen below P0 = 4.5) */

typedef struct {
    int N;          /* cells */
    int V;          /* vertices; 2N on a torus */
    box_t box;
    double *x, *y;  /* [V] */
    int *vn;        /* [3V] */
    int *vc;        /* [3V] */
    int *cv;        /* [N*MESH_KMAX] */
    int *nv;        /* [N] */
} mesh_t;

/* Allocate a mesh with N cells and V vertices, all lists empty (-1).
 * Returns NULL when out of memory. */
mesh_t *mesh_alloc(int N, int V);
void mesh_free(mesh_t *m);
/* Deep copy of src into dst (same N and V). */
void mesh_copy(mesh_t *dst, const mesh_t *src);

/* Derive the vertex view (vn, vc) from the cell view (cv, nv).
 * Returns 0, or -1 with a message in err when the cell lists do not form
 * a three-fold tessellation. */
int mesh_build_vertex_view(mesh_t *m, char *err, int errlen);

/* Check every invariant: each vertex in exactly three cells, vertex and
 * cell views consistent, each directed edge in exactly one cell and its
 * reverse in another, every cell CCW with positive area, areas summing to
 * the box area within rel_tol.  Returns 0, or -1 with a message. */
int mesh_check(const mesh_t *m, double rel_tol, char *err, int errlen);

/* Position of vertex v in cell c's list, or -1. */
int mesh_cell_slot(const mesh_t *m, int c, int v);

/* The four cells of a T1 on edge a-b (see mesh_t1_flip). */
typedef struct {
    int a, b;
    int c_lose_b, c_lose_a;   /* cells sharing the edge, each losing one vertex */
    int c_gain_b, c_gain_a;   /* cells at either end, gaining the new edge */
} mesh_t1_cells_t;

/* Find the cells a T1 on edge a-b would touch and whether it is allowed:
 * returns 0 if allowed, 1 if refused (a cell would drop below three sides
 * or exceed MESH_KMAX, or the four cells are not distinct, as happens only
 * in tiny boxes), -1 if a and b are not neighbours. */
int mesh_t1_cells(const mesh_t *m, int a, int b, mesh_t1_cells_t *t);

/* The four cells of t, the cells whose lists a T1 changes, into out. */
static inline void mesh_t1_cells_list(const mesh_t1_cells_t *t, int out[4])
{
    out[0] = t->c_lose_a;
    out[1] = t->c_lose_b;
    out[2] = t->c_gain_a;
    out[3] = t->c_gain_b;
}

/* What a T1 changed, so that it can be taken back exactly. */
typedef struct {
    int nvert, ncell;
    int vert[6], cell[4];
    double xa, ya, xb, yb;
    int vn[6][3], vc[6][3];
    int nv[4], cv[4][MESH_KMAX];
} mesh_t1_undo_t;

/* Perform the T1 on edge a-b: the edge is replaced by one of length
 * new_len through the old midpoint and perpendicular to it (the old edge
 * rotated by +90 degrees), so that the two cells that shared it no longer
 * touch and the two end cells become neighbours.  Returns as
 * mesh_t1_cells; nothing changes unless it returns 0.  If undo is not
 * NULL it receives what mesh_t1_undo needs to restore the mesh bit for bit. */
int mesh_t1_flip(mesh_t *m, int a, int b, double new_len, mesh_t1_undo_t *undo);
void mesh_t1_undo(mesh_t *m, const mesh_t1_undo_t *undo);

/* Area and perimeter of one cell from its minimum-image edges, straight
 * from the mesh (mech.h has the batched version for the step loop). */
void mesh_cell_area_perimeter(const mesh_t *m, int c, double *area, double *perim);

/* T2 (extrusion) of the three-sided cell c: its three vertices merge into
 * one at its centroid, its three neighbours lose one side each, and c
 * becomes an extruded cell: nv[c] = 0, its list all -1.  Two vertices are
 * left in no cell ("dead": vn = vc = -1, position frozen).  Cell and vertex
 * indices of everything else are unchanged, so N and V stay fixed and
 * trajectories keep their shape.  The vertex view is made again around
 * the three neighbours only (O(1), as mesh_build_vertex_view would make
 * it there).  If neighbours is not NULL, it receives the three cells
 * that lost a side (with c, the cells whose lists changed).  Returns 0, 1 if refused (c is not a triangle, or a
 * neighbour has only three sides, or the neighbours are not distinct), -1
 * with err if the result is not a tessellation there. */
int mesh_t2_collapse(mesh_t *m, int c, int *neighbours, char *err, int errlen);

/* Renumber the vertices in the order of their first appearance in the
 * cell lists (cell 0's first, then cell 1's new ones, ...), so that the
 * vertices of neighbouring cells sit close in memory when the cells do.
 * Geometry and topology are unchanged (CCW orders kept).  0, or -1 when
 * out of memory (the mesh is then unchanged). */
int mesh_renumber_vertices_by_cells(mesh_t *m);

/* Number of cells not extruded. */
int mesh_count_alive(const mesh_t *m);

/* Area-weighted centroid of cell c, wrapped into the box (NaN for an
 * extruded cell). */
void mesh_cell_centroid(const mesh_t *m, int c, double *cx, double *cy);

#endif
