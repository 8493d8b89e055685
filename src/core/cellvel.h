/* cellvel.h - the velocity of a cell's centre from its vertices' velocities.
 *
 * The centre of a cell is its area centroid R_J (mesh_cell_centroid, the
 * centre the paper's Appendix D uses for positions, C_v and the coarse-
 * grained fields).  Its velocity is the exact time derivative of that
 * centroid when every vertex i moves with velocity u_i:
 *
 *   dR_J/dt = sum_i (dR_J/dr_i) u_i,
 *
 * computed by differentiating the shoelace centroid formula (positions
 * unwrapped around the cell's first vertex, minimum-image edges, as
 * mesh_cell_centroid) along u: no finite difference, no time step.  In
 * the overdamped dynamics u_i = f_i / nu at the state (sim.h), so this is
 * the velocity of the centroid at that instant; one Euler step moves the
 * centroid by dt dR_J/dt + O(dt^2) (tests/unit/test_cellvel.c checks
 * both against finite differences).  A rigid motion u_i = u gives u; an
 * extruded cell (nv = 0) gives NaN. */
#ifndef VM_CELLVEL_H
#define VM_CELLVEL_H

#include "mesh.h"

/* Velocity (*vx, *vy) of the centroid of cell c when vertex v moves with
 * (ux[v], uy[v]). */
void cellvel_centroid(const mesh_t *m, int c, const double *ux, const double *uy, double *vx,
                      double *vy);

/* The same for every cell: vx, vy [N]; the vertex velocities are
 * scale * (fx, fy) (scale = 1/nu for forces). */
void cellvel_all(const mesh_t *m, const double *fx, const double *fy, double scale, double *vx,
                 double *vy);

#endif
