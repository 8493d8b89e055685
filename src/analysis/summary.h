/* summary.h - the one-row steady-state summary of a run (vmanalyze summary).
 *
 * Over the time window [from, to] of a trajectory (default: the whole run)
 * summary_compute measures, in this order of columns:
 *
 *   from to frames blocks     the window (first and last frame time), its
 *                             frames, the blocks of the standard errors
 *   X X_se                    for every observable X of obsdef.h that is
 *                             recomputed from frames (q s energy tension
 *                             dev_sigma_el sigma_xy shape_index cells), its
 *                             mean over the window's frames and block
 *                             standard error (stats.h), exactly as
 *                             vmanalyze obs mean=1
 *   cells_end N_T2            live cells in the window's last frame; cells
 *                             extruded (T2) during the window
 *   v v_se tau n_t0           <v> (velocity.h) with lag tau (default one
 *                             frame interval) over n_t0 evenly spaced
 *                             origins, v_se the standard error over them;
 *                             with saved velocities (vsource, frames.h)
 *                             the instantaneous speed, and tau = 0
 *   N_T1 k_T1 k_T1_se N       T1s in the window (/frames/t1_count), the rate
 *                             k_T1 = N_T1 / ((to - from) N) (t1rate.h), N the
 *                             mean live cells over the window's frames;
 *                             k_T1_se the standard error of the k_T1 of
 *                             `blocks` contiguous blocks of frame intervals
 *                             (block b: intervals [b n/nb, (b+1) n/nb), its
 *                             rate its T1s over its duration times N)
 *   Y Y_se                    for every /series column Y of obsdef.h that is
 *                             not recomputed from frames and is a state
 *                             average (fmax, gamma): mean and block standard
 *                             error over the /series rows inside the window
 *                             (NaN when the file has no /series)
 *   Cv                        (cv = 1 only) <C_v> over the bins labelled R in
 *                             [Rlo, Rhi] (correlations.h), C_v averaged over
 *                             every cv_every-th frame of the window, 0 when
 *                             the mean speed of those frames is below vmin
 *                             (as vmanalyze corr summary=1)
 *
 * Standard errors are NaN with fewer than two blocks (or origins).  The
 * values are those the separate commands (obs mean=1, velocity, t1rate,
 * corr summary=1) print for the same window: summary runs the same library
 * code once per run, so that a sweep needs one program call per run. */
#ifndef VM_SUMMARY_H
#define VM_SUMMARY_H

#include <stdio.h>

#define SUMMARY_MAXCOL 64

typedef struct {
    int has_from, has_to;
    double from, to;
    int blocks;               /* standard-error blocks (10) */
    int has_tau;              /* 0: tau = one frame interval */
    double tau;
    int n_t0;                 /* origins of <v> (10) */
    int cv;                   /* 1: <C_v> */
    int cv_every;             /* every n-th frame for C_v (1) */
    double dr, Rlo, Rhi, vmin;   /* C_v bins (1) and range (2, 4), speed floor (5e-4) */
    int vsource;              /* where velocities come from: FRAMES_V_AUTO (default), ... */
} summary_opts_t;

/* The defaults above. */
void summary_defaults(summary_opts_t *o);

typedef struct {
    int n;
    const char *name[SUMMARY_MAXCOL];
    double value[SUMMARY_MAXCOL];
    char provenance[512];     /* the input's origin (frames_provenance) */
    int vel_saved;            /* v, Cv from /frames/velocity (1) or frame differences (0) */
} summary_row_t;

/* The summary of the trajectory at path.  AN_OK, or AN_EINPUT (bad file or
 * window: err names the key or dataset) or AN_EFAIL. */
int summary_compute(const char *path, const summary_opts_t *o, summary_row_t *row, char *err,
                    int errlen);

/* window=FROM:TO (either side may be empty) into o's from/to.  AN_EINPUT
 * naming "window" when it is not of that form. */
int summary_parse_window(const char *w, summary_opts_t *o, char *err, int errlen);

/* The row as TSV: a '#' line of units, the header, the values (%.10g). */
void summary_print(FILE *out, const summary_row_t *r);

#endif
