/* t1.h - the T1 pass: neighbour exchange on short edges.
 *
 * After each step every edge shorter than the threshold is a candidate.
 * A candidate is flipped (mesh_t1_flip: rotated by 90 degrees about its
 * midpoint, new length new_len) only if that lowers the energy (Eq. 1) and
 * leaves every cell with at least three sides.  Edges are visited in
 * vertex order (a vertex's neighbours by increasing index), and a vertex takes part in at most one T1 per pass, so the
 * pass is deterministic and never flips an edge it has just made. */
#ifndef VM_T1_H
#define VM_T1_H

#include "mech.h"
#include "par.h"

/* Room for the cells a pass changes: a vertex flips at most once a pass,
 * so there are at most V/2 flips of four cells each. */
#define T1_CHANGED_ROOM(V) (2 * (size_t)(V) + 4)

typedef struct {
    int V;
    unsigned *stamp;   /* pass number in which a vertex last flipped */
    unsigned pass;
    long long flips, refused_topology, refused_energy;
    unsigned *mark;    /* pass in which a vertex was the lower end of a short edge
                          (t1_pass_near) */
    int threads;       /* threads of t1_pass_near's scan (1: serial) */
    int *cand;         /* [3V/2 + 1] the lower ends of its short edges: thread t's
                          ncand[t] from cand_lo[t], */
    int ncand[PAR_MAX_THREADS], cand_lo[PAR_MAX_THREADS];   /* the start of its edge range */
    int *visit;        /* [V + 1] the marked vertices of the pass, each once */
    int *changed;      /* [T1_CHANGED_ROOM(V)] the cells the last pass's flips changed,
                          four a flip (repeats) */
    int nchanged;
} t1_ws_t;

t1_ws_t *t1_ws_alloc(int V);
void t1_ws_free(t1_ws_t *w);

/* One pass over all edges; returns the number of flips. */
int t1_pass(t1_ws_t *w, mesh_t *m, const mech_params_t *p, double threshold, double new_len);

/* The same pass, visiting only the lower ends of the edges that are short
 * now: of the edges whose length in the workspace geometry mw (the state
 * before the vertices last moved) is below threshold + slack, where slack
 * bounds how much any edge can have grown or shrunk since (twice the
 * largest vertex displacement), those now shorter than the threshold (each
 * thread tests its share of the edges).  Gives exactly the flips and the
 * refused tries of t1_pass, at a fraction of the cost. */
int t1_pass_near(t1_ws_t *w, mesh_t *m, const mech_ws_t *mw, const mech_params_t *p,
                 double threshold, double slack, double new_len);

/* t1_pass_near in its three parts, for a caller that runs the scan in a
 * parallel region of its own (as mech_geometry_team, mech.h):
 * t1_scan_clear before the team, t1_scan_team by every thread of it (each
 * scans its share of the edges), t1_pass_scanned after it. */
void t1_scan_clear(t1_ws_t *w);
void t1_scan_team(t1_ws_t *w, const mesh_t *m, const mech_ws_t *mw, double threshold,
                  double slack);
int t1_pass_scanned(t1_ws_t *w, mesh_t *m, const mech_params_t *p, double threshold,
                    double new_len);

/* Energy of cell c alone, 1/2 [Ka (A - A0)^2 + Kp (P - P0)^2], from the mesh. */
double t1_cell_energy(const mesh_t *m, const mech_params_t *p, int c);

#endif
