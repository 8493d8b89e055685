/* trajio.h - the HDF5 trajectory: writing it during a run, reading it back.
 *
 * Schema (format 1.1; a stable interface, docs/FORMAT.md is its reference):
 *   /                      attributes: every parameter by its key (params.h),
 *                          format (major), format_minor, program, version,
 *                          git_commit, command_line, created_utc
 *   /frames/time           float64 [F]
 *   /frames/box            float64 [F,3]   Lx, Ly, gamma
 *   /frames/vertices       float64 [F,V,2] wrapped vertex positions
 *   /frames/cell_vertices  int32   [F,N,K] CCW vertex lists padded with -1;
 *                                          vmsim writes K = MESH_KMAX, the
 *                                          reader takes any K
 *   /frames/Q              float64 [F,N,2] Qxx, Qxy
 *   /frames/t1_count       int64   [F]     T1 transitions since t = 0
 *   /frames/velocity       float64 [F,N,2] vx, vy of each cell's centroid at
 *                                          the frame's state (cellvel.h)
 *   /frames/velocity_2step float64 [F,N,2] the mean of that and the next
 *                                          step's (the last frame: the
 *                                          previous step's); both optional
 *                                          (format 1.2, present together;
 *                                          vmsim writes them), NaN for an
 *                                          extruded cell
 *   /series/<name>         float64 [S]     one dataset per column
 *
 * Every dataset carries string attributes units, dimensions, description
 * (and columns, padding, pad_value where they apply); string attributes
 * are variable-length UTF-8.  Datasets are chunked and extended frame by
 * frame, with object time stamps off, so identical runs give identical
 * datasets.
 *
 * Versions: format is the major version; a reader refuses a file of a
 * newer major version (a change readers cannot ignore), and reads every
 * minor version of its own (minor versions only add).  1.0 had no dataset
 * attributes and fixed-length ASCII strings; both are read.  1.2 added
 * /frames/velocity; files without it are read, and readers say so
 * (traj_has_velocity) so that the analysis falls back to frame
 * differences. */
#ifndef VM_TRAJIO_H
#define VM_TRAJIO_H

#include "mesh.h"
#include "params.h"

#define TRAJ_FORMAT 1        /* major */
#define TRAJ_FORMAT_MINOR 2  /* 1: dataset attributes, UTF-8 strings; 2: /frames/velocity */

typedef struct traj_writer traj_writer_t;
typedef struct traj_reader traj_reader_t;

/* Provenance written as root attributes next to the parameters. */
typedef struct {
    const char *program, *version, *git_commit, *command_line;
} traj_provenance_t;

/* Create path (truncating) with the root attributes and empty datasets for
 * frames of N cells and V vertices, and the named series columns.  NULL
 * with err on failure. */
traj_writer_t *traj_create(const char *path, const params_t *p, const traj_provenance_t *prov,
                           int N, int V, int nseries, const char *const *series_names,
                           char *err, int errlen);
int traj_write_frame(traj_writer_t *w, const mesh_t *m, const double *Qxx, const double *Qxy,
                     double time, long long t1_count, char *err, int errlen);
/* Velocities: traj_enable_velocity (before the first frame) adds
 * /frames/velocity and /frames/velocity_2step; every frame is then written
 * by traj_write_frame_v with the cells' velocities vx, vy [N] of its state
 * (traj_write_frame, which gives none, fails on such a file), which also
 * become its velocity_2step until traj_set_velocity_2step replaces that
 * record of the last frame written.  A writer without the datasets (not
 * enabled, or a file continued by traj_reopen that has none) ignores the
 * velocities, so a file never holds them for only some of its frames. */
int traj_enable_velocity(traj_writer_t *w, char *err, int errlen);
int traj_writer_has_velocity(const traj_writer_t *w);
int traj_write_frame_v(traj_writer_t *w, const mesh_t *m, const double *Qxx, const double *Qxy,
                       const double *vx, const double *vy, double time, long long t1_count,
                       char *err, int errlen);
int traj_set_velocity_2step(traj_writer_t *w, const double *vx, const double *vy, char *err,
                            int errlen);
int traj_write_series(traj_writer_t *w, const double *row, char *err, int errlen);
/* Flush and close; returns 0 or -1 with err.  w is freed either way. */
int traj_close(traj_writer_t *w, char *err, int errlen);

/* Reading.  traj_open refuses (NULL with err) a file whose /frames are
 * missing or of the wrong rank or shape, that declares more than 10^7
 * cells (sizes are checked before they are narrowed to int), whose
 * /frames/t1_count (optional) does not have one row per frame, whose
 * frame times are not finite and strictly increasing, or whose format
 * attribute is a newer major version than TRAJ_FORMAT; traj_read_frame
 * refuses a cell with more vertices than MESH_KMAX (the simulator's limit). */
traj_reader_t *traj_open(const char *path, char *err, int errlen);
void traj_reader_close(traj_reader_t *r);
int traj_nframes(const traj_reader_t *r);
int traj_ncells(const traj_reader_t *r);
int traj_nvertices(const traj_reader_t *r);
/* Frame k (negative: from the end, -1 the last) into a mesh allocated by
 * the caller with traj_ncells/traj_nvertices; rebuilds the vertex view.
 * Qxx, Qxy may be NULL.  0; TRAJ_EREAD when the file cannot be read;
 * TRAJ_EBADFRAME when what it holds is not a valid tissue, err says which:
 * no such frame, wrong size, a box not finite and positive, cell lists that
 * do not tessellate, every cell extruded, a vertex of a cell or a Q not
 * finite, a cell not CCW with positive area, areas not summing to the box
 * area (relative 1e-6).  Self-intersecting cells of positive area pass
 * (mesh_simple.h finds them). */
enum { TRAJ_EREAD = -1, TRAJ_EBADFRAME = -2 };
int traj_read_frame(traj_reader_t *r, int k, mesh_t *m, double *Qxx, double *Qxy,
                    double *time, long long *t1_count, char *err, int errlen);
/* 1 when the file has the velocities (traj_open checks both datasets to
 * be [F, N, 2], and refuses a file with only one); traj_read_velocity
 * reads frame k's (negative: from the end) of TRAJ_V_STATE
 * (/frames/velocity) or TRAJ_V_2STEP (/frames/velocity_2step) into vx, vy
 * [N] (NaN for extruded cells).  0, TRAJ_EREAD, or TRAJ_EBADFRAME (no such
 * frame, or no velocities). */
enum { TRAJ_V_STATE = 0, TRAJ_V_2STEP = 1 };
int traj_has_velocity(const traj_reader_t *r);
int traj_read_velocity(traj_reader_t *r, int k, int which, double *vx, double *vy, char *err,
                       int errlen);
/* All frame times [nframes] (caller's buffer). */
int traj_read_times(traj_reader_t *r, double *times, char *err, int errlen);
/* A root attribute: numeric (0 on success) or string; -1 when absent, of
 * another type, or not a single value (an array). */
int traj_attr_double(traj_reader_t *r, const char *name, double *v);
int traj_attr_string(traj_reader_t *r, const char *name, char *buf, int buflen);
/* 1 when the root attribute exists (whatever it holds). */
int traj_attr_exists(traj_reader_t *r, const char *name);
/* Length of /series/<name> (or -1 when absent) and its values. */
long traj_series_length(traj_reader_t *r, const char *name);
int traj_read_series(traj_reader_t *r, const char *name, double *buf, char *err, int errlen);

/* Continuing a file (checkpoints, vmsim.c).  traj_reopen opens a file
 * made by traj_create and closed cleanly, for appending frames and series
 * rows after the ones it holds (with velocities when it has them); NULL with err when its layout is not that
 * of traj_create with these sizes and series.  traj_nframes_written and
 * traj_nrows_written count what the file holds. */
traj_writer_t *traj_reopen(const char *path, int N, int V, int nseries,
                           const char *const *series_names, char *err, int errlen);
long traj_nframes_written(const traj_writer_t *w);
long traj_nrows_written(const traj_writer_t *w);
/* Set a root attribute of the file being written (replacing it). */
int traj_set_attr_string(traj_writer_t *w, const char *name, const char *value);
int traj_set_attr_long(traj_writer_t *w, const char *name, long long value);

#endif
