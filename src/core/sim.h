/* sim.h - the state of a run and one forward-Euler step of the model.
 *
 * One step from state k (positions r, nematic Q, both at time t_k):
 *   1. sim_compute: geometry, forces f = -dE/dr + f_act, elastic stress,
 *      dQ/dt (Eq. 5), all from state k;
 *   2. sim_advance: r += dt f / nu and Q += dt dQ/dt together, vertices
 *      wrapped into the box, then the T1 pass (t1.h), then (if t2_area > 0)
 *      the T2 pass: every cell of area below t2_area is extruded
 *      (mesh_t2_collapse), a polygon of more than three sides first reduced
 *      to a triangle by T1s on its shortest edges, with no energy test (these
 *      are part of the extrusion and are not counted as T1s);
 *      t = t0 + (k+1) dt.
 * A numerical failure (a cell of non-positive or non-finite area, a
 * non-finite Q) is returned as SIM_ENUMERIC with the step and the cell in
 * the message.
 *
 * The initial tissue is relaxed by the same dynamics with Q = 0, T1s on
 * and T2s of cells below relax_t2_area, until the two-step mean force is
 * below relax_ftol (sim_relax). */
#ifndef VM_SIM_H
#define VM_SIM_H

#include "nematic.h"
#include "par.h"
#include "params.h"
#include "t1.h"

enum { SIM_OK = 0, SIM_ENUMERIC = 3, SIM_ENOMEM = 1 };

/* Columns of /series, in order (sim_observe fills a row). */
#define SIM_NSERIES 13
extern const char *const sim_series_names[SIM_NSERIES];

#define SIM_T2_CELLS 1024   /* room for the cells of a step's T2 pass: 4 a T2, 4 a
                               reducing T1 (at least 64 T2s of hexagons) */

typedef struct {
    params_t p;
    mech_params_t mp;
    mesh_t *m;
    mech_ws_t *mw;
    nematic_ws_t *nw;
    t1_ws_t *tw;
    double *Qxx, *Qxy, *dQxx, *dQxy;
    double *fx, *fy, *sxx, *sxy, *syy;
    double t0;          /* time of step 0 */
    long step;          /* steps taken since t0 */
    long long t1_base;  /* T1s before t0 (continued runs) */
    long long t2_count; /* extrusions since t0 */
    int computed;       /* forces and stress are those of the current state */
    int stress_fresh;   /* sxx.. hold the current elastic stress */
    double fmax;        /* largest vertex force of the current state */
    int flag[PAR_MAX_THREADS];  /* per-thread flags of the parallel loops */
    int qflag[PAR_MAX_THREADS]; /* the same of the Q update, which shares the move's region */
    int gflag[PAR_MAX_THREADS]; /* the same of the inverted-cell check (sim_compute) */
    /* the T2 filter's candidates (sim_advance): thread t lists its share's
     * from t2cand[t2lo[t]], t2n[t] of them, so that the serial pass visits
     * only those, in index order, instead of every cell */
    int *t2cand;        /* [N] */
    int t2lo[PAR_MAX_THREADS], t2n[PAR_MAX_THREADS];
    /* the cells this step's T2 pass changed (its T1s' four, each T2's cell
     * and neighbours); -1 when more than fit: then everything is rebuilt */
    int t2_cells[SIM_T2_CELLS], nt2_cells;
    int *topo_cells;    /* [T1_CHANGED_ROOM(V) + SIM_T2_CELLS] the T1 pass's and the T2 pass's, joined */
} sim_t;

/* Take ownership of mesh m; Q from Qxx, Qxy (NULL: zero), time t0 and
 * t1_base T1s so far.  NULL when out of memory.  p is taken as
 * params_validate passed it, except that a simd level the processor does
 * not run acts as the widest it does (mech.h). */
sim_t *sim_create(const params_t *p, mesh_t *m, const double *Qxx, const double *Qxy, double t0,
                  long long t1_base);
void sim_free(sim_t *s);

double sim_time(const sim_t *s);
long long sim_t1_count(const sim_t *s);

int sim_compute(sim_t *s, char *err, int errlen);
int sim_advance(sim_t *s, char *err, int errlen);
/* sim_compute then sim_advance. */
int sim_step(sim_t *s, char *err, int errlen);

/* Simple shear of the box and the tissue by dgamma (Appendix C). */
void sim_shear(sim_t *s, double dgamma);

/* Relax with Q = 0 and no activity until the largest two-step mean vertex
 * force is below ftol, at most tmax in time, extruding cells whose area
 * falls below p.relax_t2_area (counted in t2_count); the relaxed state
 * becomes t = 0 (step counter reset, T1 count kept at zero).  Returns
 * SIM_OK, SIM_ENUMERIC, or -1 when tmax ran out. */
int sim_relax(sim_t *s, double ftol, double tmax, long *steps, char *err, int errlen);

/* The series row of the current state (computes it if needed). */
int sim_observe(sim_t *s, double *row, char *err, int errlen);

#endif
