/* nematic.h - the cell nematic field Q and its alignment to elastic stress.
 *
 *   tau_q dQ_J/dt = [m - 2 Tr Q_J^2] Q_J - beta < dev sigma_el >_{N_J}   (Eq. 5)
 *
 * Q_J = [[Qxx, Qxy], [Qxy, -Qxx]], so Tr Q^2 = 2 (Qxx^2 + Qxy^2).  The
 * neighbourhood N_J is either J with the cells sharing an edge with it
 * (each distinct cell once, equal weights), or every cell whose centroid
 * lies within a radius of J's centroid (Appendix B; radius 0 is J alone).
 * Neighbourhood J is list[start[J] .. end[J]-1], J itself first.  Edge
 * neighbourhoods have a fixed room of MESH_KMAX + 1 per cell, so that a
 * T1 updates its cells' lists in place. */
#ifndef VM_NEMATIC_H
#define VM_NEMATIC_H

#include "mech.h"

typedef struct {
    int N;
    int *start, *end, *list;  /* neighbourhoods [N], [N], [cap] */
    int cap;             /* capacity of list */
    double *cx, *cy;     /* centroids (radius mode) */
    /* bins for the radius search: the cells of bin h are bin_cells[bin_start[h] ..
     * bin_start[h+1]-1] in ascending order, their centroids beside them in bcx, bcy */
    int *bin_start, *bin_cells, *bin_of, ncx, ncy;
    double *bcx, *bcy;
    double *wdxx, *wdxy; /* [N] weighted deviatoric stress of each cell (nematic_rhs) */
    int threads;         /* OpenMP threads for nematic_rhs (1: serial) */
} nematic_ws_t;

nematic_ws_t *nematic_ws_alloc(int N);
void nematic_ws_free(nematic_ws_t *w);

/* Edge neighbourhoods from the workspace's cells-across-edges (mech_ws_t.nb,
 * see mech_update_topology).  Returns 0 or -1 when out of memory. */
int nematic_neighbourhood_edges(nematic_ws_t *w, const mesh_t *m, const mech_ws_t *mw);

/* The edge neighbourhoods of the ncells cells in cells[] (repeats
 * allowed) made again after T1s or T2s changed them (an extruded cell's
 * is the cell alone), the others kept; the same
 * lists as nematic_neighbourhood_edges.  The workspace must hold edge
 * neighbourhoods (from that function) and mw the new topology. */
void nematic_neighbourhood_edges_cells(nematic_ws_t *w, const mesh_t *m, const mech_ws_t *mw,
                                       const int *cells, int ncells);

/* Disk neighbourhoods of the given radius around the cell centroids;
 * depends on positions, so it is recomputed every step.  0 or -1 (memory). */
int nematic_neighbourhood_radius(nematic_ws_t *w, const mesh_t *m, double radius);

/* Right-hand side of Eq. 5 for every cell: given Q and the elastic stress
 * (sxx, sxy, syy), dQxx, dQxy = dQ/dt.  The neighbourhood mean of the
 * deviatoric stress is weighted by the cell areas `area` if not NULL
 * (sum_K A_K sigma_K / sum_K A_K: the stress of the neighbourhood as one
 * body, which a shrinking cell's 1/A-divergent stress cannot dominate),
 * else equally. */
void nematic_rhs(nematic_ws_t *w, const double *area, double m_coef, double beta,
                 double tau_q,
                 const double *Qxx, const double *Qxy, const double *sxx, const double *sxy,
                 const double *syy, double *dQxx, double *dQxy);

/* nematic_rhs for a team already running (as mech_geometry_team,
 * mech.h): every thread calls it; the stresses must be synced before. */
void nematic_rhs_team(nematic_ws_t *w, const double *area, double m_coef, double beta,
                      double tau_q, const double *Qxx, const double *Qxy, const double *sxx,
                      const double *sxy, const double *syy, double *dQxx, double *dQxy);

#endif
