/* frames.h - a vmsim trajectory opened for analysis.
 *
 * frames_open checks the /frames datasets one by one (presence, rank,
 * shape) before handing the file to the core reader (trajio.h), so that a
 * malformed file is reported by dataset name: "/frames/Q: missing".  It
 * reads every frame time (and, when present, every T1 count) once.
 * frames_load then reads one frame into the reusable mesh and Q buffers,
 * wraps the vertices into the box (a no-op for vmsim's files, which store
 * them wrapped) and computes the cell centroids (mesh_cell_centroid:
 * area-weighted, wrapped into the box).
 *
 * Extruded cells (T2, mesh.h): a cell whose row of /frames/cell_vertices is
 * all -1 is extruded; it keeps its index (N never changes), its centroid
 * is NaN and it counts in no mean (every command uses live cells only, see
 * their headers); frames_load counts the live ones (alive).  The two
 * vertices a T2 frees are in no cell; their stored positions are ignored.
 * A cell with one or two vertices is still an error.
 *
 * Windows: frames_window selects the frames with from <= t <= to (a
 * relative tolerance of 1e-9 absorbs the rounding of accumulated time
 * steps).  A window must lie inside the run: from before the first frame
 * time or to after the last is an error (AN_EINPUT naming the key), so a
 * recipe never averages silently over less than it asked for.
 *
 * Saved velocities (format 1.2, /frames/velocity and velocity_2step,
 * trajio.h): when the file has them and the source is not FRAMES_V_FRAMES,
 * frames_load also reads each cell's centroid velocity at the frame (vx,
 * vy; vel_saved = 1): by default the two-step mean velocity_2step, the
 * cell's motion over the two Euler steps from the frame (free of the
 * period-two flicker of the Euler step at large dt), or with
 * FRAMES_V_STATE the velocity of the frame's state itself; every velocity
 * of the analysis (velocity.h) is then that dR_J/dt.  A file without them
 * (format 1.0, 1.1, or a foreign file) has vel_saved = 0: velocities are
 * then frame differences (velocity.h).
 *
 * Everything here only reads what vmsim writes (docs/FORMAT.md), with any
 * pad width K of /frames/cell_vertices. */
#ifndef VM_FRAMES_H
#define VM_FRAMES_H

#include "anerr.h"
#include "mech.h"
#include "trajio.h"

/* What a command needs beyond the frames every command reads
 * (time, box, vertices, cell_vertices, Q). */
#define FRAMES_NEED_T1 1u   /* /frames/t1_count */

typedef struct {
    traj_reader_t *r;
    int F, N, V;
    double *time;        /* [F] frame times, strictly increasing */
    long long *t1;       /* [F] T1 counts since t = 0, or NULL if absent */
    /* the loaded frame (frames_load) */
    int k;               /* its index, -1 before the first load */
    double t;            /* its time */
    mesh_t *m;
    double *Qxx, *Qxy;   /* [N] */
    double *cx, *cy;     /* [N] centroids, wrapped into the box (NaN: extruded) */
    int alive;           /* cells not extruded (nv > 0) */
    int has_vel;         /* the file has /frames/velocity */
    int vel_saved;       /* velocities come from it (frames_velocity_source) */
    int vel_which;       /* then which: TRAJ_V_2STEP or TRAJ_V_STATE */
    double *vx, *vy;     /* [N] the loaded frame's saved velocities (vel_saved; NaN: extruded);
                            a live cell whose two-step mean is not finite (extruded in
                            the next step) has its one-step (state) velocity there */
    double *svx, *svy;   /* [N] scratch: the state velocities, read only for that case */
} frames_t;

/* Where velocities come from: FRAMES_V_AUTO (the default of frames_open)
 * the saved two-step means when the file has them, else frame
 * differences; FRAMES_V_2STEP, FRAMES_V_STATE the saved two-step means or
 * state velocities (AN_EINPUT naming "velocities" when the file has none);
 * FRAMES_V_FRAMES frame differences always.  Set before the first
 * frames_load. */
enum { FRAMES_V_AUTO = 0, FRAMES_V_2STEP = 1, FRAMES_V_STATE = 2, FRAMES_V_FRAMES = 3 };
int frames_velocity_source(frames_t *f, int source, char *err, int errlen);
/* "auto", "2step", "state", "frames" into *source; AN_EINPUT naming
 * "velocities". */
int frames_parse_velocity_source(const char *s, int *source, char *err, int errlen);

/* Cell c of the loaded frame is not extruded. */
#define FRAMES_ALIVE(f, c) ((f)->m->nv[c] > 0)

/* Open path.  Returns AN_OK with *out set, or AN_EINPUT (no such file, not
 * HDF5, a dataset missing or malformed, times not increasing) or AN_EFAIL,
 * with one line in err. */
int frames_open(const char *path, unsigned need, frames_t **out, char *err, int errlen);
void frames_close(frames_t *f);

/* Load frame k (0 <= k < F).  AN_OK, or AN_EINPUT for a frame whose cell
 * lists are not a tessellation, AN_EFAIL for a read error. */
int frames_load(frames_t *f, int k, char *err, int errlen);

/* Frames of the window [from, to]: *k0..*k1 inclusive.  has_from/has_to = 0
 * means the run's first/last frame time.  AN_EINPUT naming "from" or "to"
 * when the window is empty, reversed or outside the run. */
int frames_window(const frames_t *f, int has_from, double from, int has_to, double to, int *k0,
                  int *k1, char *err, int errlen);

/* Frame index from a user's frame=K (negative counts from the end, -1 the
 * last).  AN_EINPUT naming "frame" when out of range. */
int frames_index(const frames_t *f, long K, int *k, char *err, int errlen);

/* Where the file came from, for the provenance comment of an output:
 * "program P, git_commit G, created_utc T" from the root attributes
 * ("?" for any that is missing). */
void frames_provenance(const frames_t *f, char *buf, int buflen);

/* Model parameters from the root attributes (Ka, A0, Kp, P0, alpha).
 * AN_EINPUT naming the missing attribute. */
int frames_params(const frames_t *f, mech_params_t *p, double *alpha, char *err, int errlen);

#endif
