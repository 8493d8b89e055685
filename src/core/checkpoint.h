/* checkpoint.h - the exact state of a run, stored inside a trajectory file.
 *
 * A checkpoint is a vmsim trajectory (trajio.h) holding the frames and
 * series rows written so far, plus a group /checkpoint with everything a
 * run needs to continue bit for bit as if it had never stopped:
 *   datasets  x, y [V]; vn, vc [3V]; cv [N*MESH_KMAX]; nv [N]  (the mesh,
 *             both views, so nothing is rebuilt in another order);
 *             Q [2N] (Qxx then Qxy); box [4] (Lx, Ly, gamma, shift)
 *   attributes  k (loop step of vmsim), step (sim_t.step), t0, time,
 *             t1_count, t1_start (T1s at the start of the run), t2_count,
 *             nframes, nrows (what the trajectory part holds).
 * vmsim writes it to a temporary file and renames it (vmsim.c); this module
 * only adds the group to a file and reads it back. */
#ifndef VM_CHECKPOINT_H
#define VM_CHECKPOINT_H

#include "sim.h"

typedef struct {
    long k;                 /* vmsim's loop counter at the checkpoint */
    long nframes, nrows;    /* frames and series rows written before it */
    long long t1_start;     /* T1 count when the run started */
} ckpt_info_t;

/* Add /checkpoint with the state of s to the (closed) HDF5 file at path.
 * 0, or -1 with err. */
int ckpt_write(const char *path, const sim_t *s, const ckpt_info_t *info, char *err, int errlen);

/* Read the checkpoint of path: a new simulation of parameters p (owning a
 * new mesh) in exactly the stored state, and info.  NULL with err when the
 * group is missing, malformed, or does not hold a valid tissue. */
sim_t *ckpt_read(const char *path, const params_t *p, ckpt_info_t *info, char *err, int errlen);

/* Remove /checkpoint from the file at path (a resumed run's output must
 * hold the trajectory only).  0 or -1. */
int ckpt_remove_group(const char *path);

#endif
