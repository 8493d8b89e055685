/* observables.h - tissue-scale observables of one frame, and per-cell
 * quantities for snapshots.
 *
 * Recomputed from the frame itself (vertices, cell lists, Q) with the
 * core's mechanics (mech.h), never from /series:
 *
 *   q             <q_J>,  q_J = sqrt(Tr Q_J^2) = sqrt(2 (Qxx^2 + Qxy^2))
 *   s             <s_J>,  s_J = sqrt(2 Tr S_J^2), S_J the shape tensor (Eq. 8)
 *   shape_index   <P_J> / sqrt(A0), the observed shape index
 *   tension       <T_e> over edges, T_e = Kp (P_I + P_J - 2 P0)  (Eq. 7)
 *   dev_sigma_el  <|dev sigma_el_J|> over cells, |X| = sqrt(Tr X^2)
 *   sigma_xy      <sigma_el_xy + alpha Qxy> over cells (total shear stress)
 *   energy        E (Eq. 1), the sum over cells
 *   gamma         the Lees-Edwards strain of the frame
 *
 *   cells         the number of live (not extruded) cells
 *
 * Averages are plain means over the live cells of the frame (or their
 * edges, for tension); cells extruded by a T2 (nv = 0, mesh.h) count in
 * none of them, exactly as in vmsim's /series (they have no area,
 * perimeter, stress or energy).  The averages are computed by
 * obsdef_tissue (src/core/obsdef.h), the same function that fills vmsim's
 * /series, and carry the names of that one table, so the two agree. */
#ifndef VM_OBSERVABLES_H
#define VM_OBSERVABLES_H

#include "mech.h"

typedef struct {
    double gamma, q, s, shape_index, tension, dev_sigma_el, sigma_xy, energy;
    int cells;   /* live cells, the N of the means */
} obs_t;

/* Workspace: the core's geometry workspace and the elastic stress of
 * every cell, valid after obs_compute. */
typedef struct {
    int N, V;
    mech_ws_t *mw;
    double *sxx, *sxy, *syy;
} obs_ws_t;

obs_ws_t *obs_ws_alloc(int N, int V);
void obs_ws_free(obs_ws_t *w);

/* Geometry, stresses and the observables of mesh m with nematic Q.
 * Returns AN_OK, or AN_EINPUT when a live cell's area is not positive or
 * no cell is alive (err names the cell). */
int obs_compute(obs_ws_t *w, const mesh_t *m, const double *Qxx, const double *Qxy,
                const mech_params_t *p, double alpha, obs_t *o, char *err, int errlen);

/* Per-cell quantities, by name (obs_cell_index), valid after obs_compute:
 *   q, theta (director angle 1/2 atan2(Qxy, Qxx), in (-pi/2, pi/2]), Qxx, Qxy,
 *   area, perimeter, shape_index (P/sqrt(A)), sides,
 *   s (s_J), s_theta (long axis of S_J), sxx, sxy, syy (elastic stress),
 *   dev_sxx ((sxx - syy)/2), dev_sxy (= sxy: the trace does not touch it),
 *   dev_sigma (|dev sigma_el|), pressure
 *   (-(sxx + syy)/2), sigma_xy (total: sxy + alpha Qxy).
 * Every quantity of an extruded cell is NaN. */
extern const char *const obs_cell_names[];
/* Index of a per-cell quantity, or -1 if there is none of that name. */
int obs_cell_index(const char *name);
double obs_cell_value(const obs_ws_t *w, const mesh_t *m, const double *Qxx, const double *Qxy,
                      double alpha, int quantity, int c);

/* Director angle of a traceless symmetric tensor (Xxx, Xxy), in (-pi/2, pi/2]. */
double obs_angle(double xx, double xy);

#endif
