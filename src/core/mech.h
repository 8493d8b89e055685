/* mech.h - vertex-model mechanics: geometry, energy, forces, stresses.
 *
 *   E = 1/2 sum_J [ Ka (A_J - A0)^2 + Kp (P_J - P0)^2 ]                 (Eq. 1)
 *   f_i = -dE/dr_i + f_i^act,  f_i^act = - sum_J sigma_J^act . dA_J/dr_i (Eq. 3)
 *   sigma_J^el = Ka (A_J - A0) I + 1/(2 A_J) sum_{e in J} T_e l_e (x) l_e / l_e
 *   T_e = Kp (P_I + P_J - 2 P0)                                       (Eqs. 6-7)
 *
 * Forces by edge.  Summing Eq. 3 and -dE/dr over the two cells c (left,
 * whose CCW list runs u -> v) and d (right) of an edge e = r_v - r_u gives
 * its whole contribution to its two end vertices:
 *
 *   f_u += -1/2 (M_c - M_d) R e + T_e e/|e|,   f_v += -1/2 (M_c - M_d) R e - T_e e/|e|,
 *
 * with M_J = Ka (A_J - A0) I + alpha Q_J (pressure plus active stress),
 * R (x, y) = (y, -x) and T_e = Kp (P_c - P0) + Kp (P_d - P0) the tension of
 * Eq. 7.  So each edge is visited once per step: its vector, length and
 * inverse length, its force on both ends and its tension tensor
 * T_e e (x) e / |e|, which both cells' stresses (Eq. 6) sum.  A uniform
 * stress (M_c = M_d) gives no force, manifestly.  tests/unit/test_mech.c
 * checks the forces against finite differences of E and against the
 * per-cell form -sum_J sigma_J . dA_J/dr.
 *
 * Extruded cells (nv = 0, see mesh.h) have zero area, perimeter, force
 * and stress, and no energy.
 *
 * Layout: edge arrays (each undirected edge once) and per-cell slot
 * tables (slot j of cell c is the edge from cv[c][j] to cv[c][j+1]) that
 * name the edge and its direction.  Every loop is a pure map over edges,
 * cells or vertices that gathers in a fixed order (no scatter), so the
 * result does not depend on how the loops are split between threads. */
#ifndef VM_MECH_H
#define VM_MECH_H

#include "mesh.h"
#include "par.h"
#include "simd.h"

typedef struct {
    double Ka, A0, Kp, P0;
} mech_params_t;

typedef struct {
    int N, V;
    int threads;            /* OpenMP threads for the step kernels (1: serial) */
    simd_level_t simd;      /* vector level of the edge geometry kernel (simd.h):
                               mech_ws_alloc sets simd_best(); one the processor
                               does not run acts as simd_best(); same bits */
    double *area, *perim;   /* [N] */
    int *nb;                /* [N*MESH_KMAX] cell across each slot's edge */
    int *sidx;              /* [N*MESH_KMAX] the slot's edge */
    double *ssg;            /* [N*MESH_KMAX] +1 if the slot runs eu -> ev, -1 if ev -> eu */
    /* undirected edges: E of them, edge e runs from vertex eu[e] to ev[e]
     * (eu < ev) in the list of cell ecl[e], and back in that of ecr[e] */
    int E;
    int *eu, *ev, *ecl, *ecr;
    double *ex, *ey, *el, *ei;   /* [E] minimum-image vector r_ev - r_eu, length, 1/length (0 at length 0) */
    double *fe;             /* [4E] force on eu (x, y) then on ev (x, y) from the edge */
    double *te;             /* [3E] tension tensor T e (x) e / |e|: xx, xy, yy */
    double *hm;             /* [3N] half of M_J = Ka (A - A0) I + alpha Q: xx, xy, yy */
    double *tp;             /* [N] Kp (P_J - P0) */
    int *vedge;             /* [3V] 2e + end (end 0: v = eu[e], 1: v = ev[e]); -1: no cell */
    int *ejl;               /* [E] the slot of edge e in cell ecl[e] (where it runs eu -> ev) */
    double f2max;           /* largest |f|^2 of the forces mech_force_stress last computed */
    double f2part[PAR_MAX_THREADS];   /* the same per thread */
    /* thread t's edges are [esplit[t], esplit[t+1]) (the last share ends at
     * E), numbered so by the last full rebuild (mech_update_topology) for
     * esplit_n = threads > 1 shares, so that the edges each share has in
     * common with another sit together (mech.c); 0: not numbered so (the
     * stages then split the edges equally) */
    int esplit[PAR_MAX_THREADS + 1], esplit_n;
    int *eperm, *etmp;      /* [E] scratch of that numbering */
    int topology_ready;     /* mech_update_topology ran for the current mesh */
    long long local_fallbacks;   /* mech_update_topology_local calls that rebuilt everything */
    /* scratch of mech_update_topology_local: stamps and lists, no allocation per step */
    unsigned tag, *vst, *est, *cst;   /* [V], [E], [N] */
    int *wl, *xl, *fl, *cl;           /* [V], [V], [E], [N] */
} mech_ws_t;

mech_ws_t *mech_ws_alloc(int N, int V);
void mech_ws_free(mech_ws_t *w);

/* The edge list, the slot tables, the cells across each edge and the
 * vertices' edges; call after any topology change (mech_geometry calls it
 * the first time).
 *
 * Canonical order.  Edges are numbered here in the order of the cell
 * lists (edge e is created at slot ejl[e] of cell ecl[e]), then, when
 * w->threads > 1, share by share (esplit), but nothing that the results
 * depend on reads that numbering: each kernel is a map
 * over edges, and the two sums over several edges take them in the order
 * of this numbering without reading it: a vertex's forces in ascending
 * (ecl, ejl), the mean tension over the cells' slots that create edges.
 * So any numbering of the edges gives the same bits, which is what lets
 * mech_update_topology_local reuse edge ids and this function number them
 * by share.  Set w->threads before calling it. */
void mech_update_topology(const mesh_t *m, mech_ws_t *w);

/* The same tables after T1s (mesh_t1_flip) and T2s (mesh_t2_collapse)
 * that changed only the lists of the ncells cells in cells[] (any order,
 * repeats allowed; a T1 changes its four cells, a T2 its cell and the
 * cell's three neighbours), updated around those cells only: O(ncells),
 * not O(N).  The vertices a T2 removed are found from their old edges.
 * The tables must describe the mesh as it was before those changes.
 * Equal to mech_update_topology up to the numbering of edges (a T2's three
 * edges are dropped and the last-numbered edges take their ids, so E
 * shrinks by three), so every result is bit-identical (see above).
 * Returns 0, or 1 when it found the change was not one of T1s and T2s
 * of those cells and rebuilt everything instead.  A list that misses a
 * changed cell is not always detected: the caller must list them all. */
int mech_update_topology_local(const mesh_t *m, mech_ws_t *w, const int *cells, int ncells);

/* Edge vectors, areas and perimeters.  Returns -1, or the first cell whose
 * area is not positive (or not finite). */
int mech_geometry(const mesh_t *m, mech_ws_t *w);

/* Which edge geometry kernel mech_geometry runs at a vector level, as an
 * opaque function pointer (never called through this type): each level the
 * processor runs has its own, which tests/unit/test_mech.c checks. */
typedef void (*mech_kernel_id_t)(void);
mech_kernel_id_t mech_edges_geometry_kernel(simd_level_t level);

/* Forces on every vertex (if fx, fy are not NULL; w->f2max is then the
 * largest |f|^2 over the vertices) and the elastic stress
 * of every cell (Eq. 6, if sxx, sxy, syy are not NULL), from the geometry
 * in w, in one pass over the edges:
 *   f = -dE/dr - sum_J (alpha Q_J) . dA_J/dr.
 * Qxx, Qxy may be NULL (no active stress) or alpha may be 0. */
void mech_force_stress(const mesh_t *m, mech_ws_t *w, const mech_params_t *p, double alpha,
                       const double *Qxx, const double *Qxy, double *fx, double *fy,
                       double *sxx, double *sxy, double *syy);

/* The two functions above split for a caller that runs them, and more,
 * in one parallel region (PAR_REGION, par.h): every thread of the team
 * calls the _team function (or the one thread, serially), and reads what
 * another thread wrote only after a PAR_SYNC.  mech_geometry_team needs
 * the topology tables made (mech_update_topology) and sets
 * flag[par_thread()] if its share has a cell that is not extruded and has
 * no positive area; the caller clears flag[0..threads) before the team,
 * and mech_geometry_inverted, after a sync, returns -1 or the first such
 * cell.  mech_force_stress_team leaves each thread's largest |f|^2 in
 * w->f2part, which mech_force_stress_clear zeroes before the team and
 * mech_force_stress_f2max reduces after a sync. */
void mech_geometry_team(const mesh_t *m, mech_ws_t *w, int *flag);
int mech_geometry_inverted(const mesh_t *m, const mech_ws_t *w, const int *flag);
void mech_force_stress_team(const mesh_t *m, mech_ws_t *w, const mech_params_t *p, double alpha,
                            const double *Qxx, const double *Qxy, double *fx, double *fy,
                            double *sxx, double *sxy, double *syy);
void mech_force_stress_clear(mech_ws_t *w);
double mech_force_stress_f2max(const mech_ws_t *w);

/* Energy of one cell (Eq. 1): the one definition the total energy, the
 * T1 acceptance test and the force tests use. */
static inline double mech_cell_energy(const mech_params_t *p, double area, double perim)
{
    double da = area - p->A0, dp = perim - p->P0;
    return 0.5 * (p->Ka * da * da + p->Kp * dp * dp);
}

/* Energy (Eq. 1) from the geometry in w. */
double mech_energy(const mech_ws_t *w, const mech_params_t *p);

/* mech_force_stress with forces only. */
void mech_forces(const mesh_t *m, mech_ws_t *w, const mech_params_t *p, double alpha,
                 const double *Qxx, const double *Qxy, double *fx, double *fy);

/* mech_force_stress with the elastic stress only (symmetric: sxx, sxy, syy). */
void mech_elastic_stress(const mesh_t *m, mech_ws_t *w, const mech_params_t *p,
                         double *sxx, double *sxy, double *syy);

/* Mean edge tension <T_e> over edges, each edge counted once. */
double mech_mean_tension(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p);

/* Shape tensor S_J = (1/P) sum l (x) l / l - I/2 (Eq. 8): traceless, so
 * returned as (Sxx, Sxy). */
void mech_shape_tensor(const mech_ws_t *w, int c, int nsides, double *Sxx, double *Sxy);

#endif
