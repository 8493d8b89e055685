/* mech.h - vertex-model mechanics: geometry, energy, forces, stresses.
 *
 *   E = 1/2 sum_J [ Ka (A_J - A0)^2 + Kp (P_J - P0)^2 ]                 (Eq. 1)
 *   f_i = -dE/dr_i + f_i^act,  f_i^act = - sum_J sigma_J^act . dA_J/dr_i (Eq. 3)
 *   sigma_J^el = Ka (A_J - A0) I + 1/(2 A_J) sum_{e in J} T_e l_e (x) l_e / l_e
 *   T_e = Kp (P_I + P_J - 2 P0)                                       (Eqs. 6-7)
 *
 * The active force is written with dA_J/dr_i: it is Eq. 3's edge form
 * (each edge's traction split equally between its end vertices) summed by
 * cell instead of by edge, and it makes the zero force of a uniform stress
 * manifest (sum_J dA_J/dr_i = 0).  tests/unit/test_mech.c checks both forms.
 *
 * Extruded cells (nv = 0, see mesh.h) have zero area, perimeter, force
 * and stress, and no energy.
 *
 * All per-cell work goes through a workspace of flat per-slot arrays
 * (slot j of cell c is the edge from cv[c][j] to cv[c][j+1]). */
#ifndef VM_MECH_H
#define VM_MECH_H

#include "mesh.h"

typedef struct {
    double Ka, A0, Kp, P0;
} mech_params_t;

typedef struct {
    int N, V;
    double *area, *perim;   /* [N] */
    double *ex, *ey, *el;   /* [N*MESH_KMAX] minimum-image edge vectors, lengths */
    int *nb;                /* [N*MESH_KMAX] cell across each edge (mech_update_topology) */
} mech_ws_t;

mech_ws_t *mech_ws_alloc(int N, int V);
void mech_ws_free(mech_ws_t *w);

/* Cells across each edge; call after any topology change. */
void mech_update_topology(const mesh_t *m, mech_ws_t *w);

/* Areas, perimeters and edge vectors.  Returns -1, or the first cell whose
 * area is not positive (or not finite). */
int mech_geometry(const mesh_t *m, mech_ws_t *w);

/* Energy (Eq. 1) from the geometry in w. */
double mech_energy(const mech_ws_t *w, const mech_params_t *p);

/* Forces on every vertex from the geometry in w:
 *   f = -dE/dr - sum_J (alpha Q_J) . dA_J/dr.
 * Qxx, Qxy may be NULL (no active stress) or alpha may be 0. */
void mech_forces(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p, double alpha,
                 const double *Qxx, const double *Qxy, double *fx, double *fy);

/* Elastic stress of every cell (Eq. 6), symmetric: sxx, sxy, syy [N].
 * Needs mech_update_topology. */
void mech_elastic_stress(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p,
                         double *sxx, double *sxy, double *syy);

/* Mean edge tension <T_e> over edges, each edge counted once. */
double mech_mean_tension(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p);

/* Shape tensor S_J = (1/P) sum l (x) l / l - I/2 (Eq. 8): traceless, so
 * returned as (Sxx, Sxy). */
void mech_shape_tensor(const mech_ws_t *w, int c, int nsides, double *Sxx, double *Sxy);

#endif
