/* obsdef.h - the tissue-scale observables: one table of names, meanings,
 * units and definitions, and the one function that computes them.
 *
 * Everything that names or computes a tissue observable uses this table:
 * vmsim's /series (its column names and order, sim.c), vmanalyze obs and
 * vmanalyze summary (their column names, recomputed from the frames) and
 * their --help.  obsdef_tissue is the single definition of the averages,
 * called by both sim_observe and the analysis (obs_compute), so /series
 * and vmanalyze obs cannot disagree.
 *
 * The table's order is the order of the /series columns (the row that
 * sim_observe fills).  `where` says which observables vmanalyze can
 * recompute from a stored frame (OBSDEF_FRAME) and which are /series
 * columns (OBSDEF_SERIES); time, t1_count, fmax and t2_count are kept by
 * the simulator only, or read from /frames by other commands.
 *
 * Means are over the live cells of the state (T2: an extruded cell, nv = 0,
 * counts in none), tension over the edges of live cells.  Units: lengths
 * sqrt(A0), time nu/(Ka A0), stresses Ka A0, energy Ka A0^2. */
#ifndef VM_OBSDEF_H
#define VM_OBSDEF_H

#include "mech.h"

#define OBSDEF_FRAME 1u   /* recomputed from a frame (vmanalyze obs, summary) */
#define OBSDEF_SERIES 2u  /* a column of /series */

/* X(ID, name, meaning, units, how it is computed, where) */
#define OBSDEF_TABLE(X)                                                                        \
    X(TIME, "time", "simulation time", "nu/(Ka A0)", "t0 + k dt", OBSDEF_SERIES)               \
    X(Q, "q", "mean nematic magnitude", "1",                                                   \
      "<q_J> over live cells, q_J = sqrt(Tr Q_J^2) = sqrt(2 (Qxx^2 + Qxy^2))",                 \
      OBSDEF_FRAME | OBSDEF_SERIES)                                                            \
    X(S, "s", "mean cell shape anisotropy", "1",                                               \
      "<s_J> over live cells, s_J = sqrt(2 Tr S_J^2), S_J the shape tensor (Eq. 8)",           \
      OBSDEF_FRAME | OBSDEF_SERIES)                                                            \
    X(ENERGY, "energy", "mechanical energy", "Ka A0^2",                                        \
      "E (Eq. 1), the sum over live cells of Ka/2 (A - A0)^2 + Kp/2 (P - P0)^2",               \
      OBSDEF_FRAME | OBSDEF_SERIES)                                                            \
    X(TENSION, "tension", "mean edge tension", "Ka A0^(3/2)",                                  \
      "<T_e> over the edges of live cells, T_e = Kp (P_I + P_J - 2 P0) (Eq. 7)",               \
      OBSDEF_FRAME | OBSDEF_SERIES)                                                            \
    X(DEV_SIGMA_EL, "dev_sigma_el", "mean deviatoric elastic stress", "Ka A0",                 \
      "<|dev sigma_el_J|> over live cells, |X| = sqrt(Tr X^2)", OBSDEF_FRAME | OBSDEF_SERIES) \
    X(SIGMA_XY, "sigma_xy", "mean total shear stress", "Ka A0",                                \
      "<sigma_el_xy + alpha Qxy> over live cells", OBSDEF_FRAME | OBSDEF_SERIES)               \
    X(SHAPE_INDEX, "shape_index", "observed shape index", "1",                                 \
      "<P_J> / sqrt(A0) over live cells", OBSDEF_FRAME | OBSDEF_SERIES)                        \
    X(GAMMA, "gamma", "Lees-Edwards strain", "1", "the box's shear strain",                    \
      OBSDEF_SERIES)                                                                           \
    X(T1_COUNT, "t1_count", "T1 transitions", "1",                                             \
      "cumulative count since t = 0 (continued runs included)", OBSDEF_SERIES)                 \
    X(FMAX, "fmax", "largest vertex force", "Ka A0^(3/2)", "max_i |f_i| of the state",         \
      OBSDEF_SERIES)                                                                           \
    X(T2_COUNT, "t2_count", "T2 extrusions", "1", "cumulative count since this run started",   \
      OBSDEF_SERIES)                                                                           \
    X(CELLS, "cells", "live cells", "1", "cells not extruded by a T2",                         \
      OBSDEF_FRAME | OBSDEF_SERIES)

#define OBSDEF_ENUM_(id, name, meaning, units, how, where) OBSDEF_##id,
enum { OBSDEF_TABLE(OBSDEF_ENUM_) OBSDEF_COUNT };
#undef OBSDEF_ENUM_

typedef struct {
    const char *name, *meaning, *units, *how;
    unsigned where;
} obsdef_t;

extern const obsdef_t obsdef_table[OBSDEF_COUNT];

/* Index of the observable called name, or -1. */
int obsdef_index(const char *name);

/* The averages of one state into v[OBSDEF_Q .. OBSDEF_SHAPE_INDEX] and
 * v[OBSDEF_CELLS] (the others are not touched): mesh m with the geometry of
 * w (mech_geometry done), the elastic stress of every cell (sxx, sxy, syy),
 * nematic Q, parameters p and activity alpha.  Returns the number of live
 * cells; with none, the averages are NaN. */
int obsdef_tissue(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p, double alpha,
                  const double *sxx, const double *sxy, const double *syy, const double *Qxx,
                  const double *Qxy, double *v);

#endif
