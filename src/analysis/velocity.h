/* velocity.h - cell velocities and the mean cell speed <v>.
 *
 * Two sources (frames.h, frames_velocity_source): a file of format >= 1.2
 * saves each cell's instantaneous centroid velocity dR_J/dt at every frame
 * (/frames/velocity, cellvel.h); by default (velocities=auto in vmanalyze)
 * every velocity below is then that saved one, exactly, and <v> is the
 * instantaneous speed.  A file without them (older formats, foreign
 * files), or FRAMES_V_FRAMES, uses the frame differences described next,
 * which are dR/dt only when frames are close in time.
 *
 * Rule with saved velocities (f->vel_saved):
 *   v_J(t_k) = the saved velocity of frame k (any number of frames, one
 *              included; an extruded cell has none);
 *   <v> = < |v_J(t0)| > over cells J and origins t0: lag L = 0
 *         (vel_window_lag), tau ignored, tau_mean reported as 0; the
 *         origins are n_t0 frames evenly spaced over the whole window.
 *
 * Frame differences (f->vel_saved = 0):
 * Positions are the cell centroids R_J (frames.h).  A displacement between
 * two frames a (earlier) and b (later) is the minimum image, in the box of
 * frame b, of R_J(b) - R_J(a) (geom.h).  This is the true displacement
 * only if no cell moves half a box or more between the two frames:
 * frames must be close enough in time for that (vmsim's default, a frame
 * every 10 time units, moves cells far less than a cell diameter).
 * Across a Lees-Edwards boundary the image carries the shift gamma Ly, so
 * a cell leaving through the top and entering at the bottom moves
 * continuously.  When the strain changes between the two frames (a shear
 * step, Appendix C), the affine displacement dgamma * y it imposes is
 * part of the measured displacement.
 *
 * Unwrapped trajectories (vel_unwrap) add up the displacements between
 * consecutive frames, so they follow a cell across any number of boundary
 * crossings.
 *
 * Mean speed (Appendix D):
 *   <v> = < |R_J(t0 + tau) - R_J(t0)| / tau >  over cells J and origins t0,
 * with R_J unwrapped.  tau is a whole number L of frame intervals; the
 * n_t0 origins are the frames k0 + round(i (k1 - L - k0) / (n_t0 - 1)),
 * i = 0 .. n_t0-1 (all of them when fewer are available).
 *
 * Instantaneous velocities (for C_v and the coarse-grained velocity field):
 *   v_J(t_k) = [R_J(t_{k+1}) - R_J(t_k)] / (t_{k+1} - t_k),
 * the forward difference to the next frame of the file, or the backward
 * difference from the previous one for the file's last frame.
 *
 * Extruded cells (T2, frames.h) have NaN centroids, so every displacement,
 * unwrapped position and velocity of a cell that is extruded in either
 * frame is NaN (a T2 is final: an unwrapped trajectory stays NaN from the
 * first frame where the cell is gone).  <v> averages over the cells alive
 * at both t0 and t0 + tau only (a cell extruded in between is left out);
 * a velocity v_J(t_k) exists only for cells alive in both frames used. */
#ifndef VM_VELOCITY_H
#define VM_VELOCITY_H

#include "frames.h"

/* Displacements (dx, dy)[N] of n centroids from (xa, ya) to (xb, yb), all
 * wrapped into the box, minimum image in box b; NaN where either end is. */
void vel_displacement(const box_t *b, int n, const double *xa, const double *ya,
                      const double *xb, const double *yb, double *dx, double *dy);

/* Unwrapped centroids of frames k0..k1: ux, uy [(k1 - k0 + 1) * N], frame
 * k0 + i at offset i*N; frame k0 is the wrapped centroids themselves.
 * Leaves frame k1 loaded.  AN_OK or an error with err. */
int vel_unwrap(frames_t *f, int k0, int k1, double *ux, double *uy, char *err, int errlen);

/* Mean speed over the n origins o[i] (increasing) with a lag of L frames:
 * v[i] = < |R_J(o_i + L) - R_J(o_i)| > / (t(o_i + L) - t(o_i)) over cells J,
 * R_J unwrapped; *tau_mean is the mean of the t(o_i + L) - t(o_i).  Reads
 * frames o[0] .. o[n-1] + L once, keeping min(n, L + 1) snapshots of the
 * unwrapped centroids, so memory does not grow with the run. */
int vel_mean_speed(frames_t *f, int n, const int *o, int L, double *v, double *tau_mean,
                   char *err, int errlen);
/* The same, and cells[i] (if not NULL) the number of cells in the mean
 * v[i] (alive at o_i and o_i + L); v[i] is NaN when there are none.
 * L = 0 (saved velocities only, AN_EINPUT otherwise): v[i] = <|v_J(o_i)|>
 * over the live cells, *tau_mean = 0. */
int vel_mean_speed_cells(frames_t *f, int n, const int *o, int L, double *v, int *cells,
                         double *tau_mean, char *err, int errlen);

/* The n_t0 origins of the window k0..k1 for lag L (see above) into o
 * [n_t0]; returns how many there are (0 when L > k1 - k0).  L = 0 (saved
 * velocities) spreads them over the whole window. */
int vel_origins(int k0, int k1, int L, int n_t0, int *o);
/* The lag of <v>: 0 with saved velocities (instantaneous speed; tau is not
 * used), else vel_lag_frames. */
int vel_window_lag(const frames_t *f, int k0, int k1, int has_tau, double tau, int *L,
                   char *err, int errlen);

/* The lag L in frames for a lag tau over the window k0..k1 (its mean frame
 * interval); has_tau = 0 means one frame interval.  AN_EINPUT naming "tau"
 * when tau is not a whole number of frame intervals (to 1%) or longer than
 * the window, naming "from" when the window holds a single frame. */
int vel_lag_frames(const frames_t *f, int k0, int k1, int has_tau, double tau, int *L, char *err,
                   int errlen);

/* Instantaneous velocities, one frame at a time, loading each frame once
 * when called for k, k+1, k+2, ... */
typedef struct {
    int N;
    int ka, kb;              /* frames held: a (the one asked for), b (its neighbour) */
    box_t boxa, boxb;
    double ta, tb;
    double *cxa, *cya, *Qxxa, *Qxya, *cxb, *cyb, *Qxxb, *Qxyb;
    /* results of vel_frame for frame ka */
    double *cx, *cy, *Qxx, *Qxy;   /* point into the a buffers */
    double *vx, *vy;
    box_t box;
    double t;
} vel_ws_t;

vel_ws_t *vel_ws_alloc(int N);
void vel_ws_free(vel_ws_t *w);

/* Fill w->cx, cy, Qxx, Qxy, box, t with frame k and w->vx, vy with its
 * velocities: the saved ones when f->vel_saved, else the frame
 * differences above, which need at least two frames in the file
 * (AN_EINPUT otherwise).  The frame left loaded in f is unspecified. */
int vel_frame(vel_ws_t *w, frames_t *f, int k, char *err, int errlen);

#endif
