/* vtk.h - frames of a trajectory as VTK files, for ParaView, VisIt, OVITO.
 *
 * vtk_export writes, for each selected frame k of the run, one VTK XML
 * PolyData file DIR/BASE_KKKKKK.vtp (BASE the run's file name without
 * .h5) and one ParaView collection DIR/BASE.pvd listing them with their
 * times, so that ParaView opens the whole run as a time series.
 *
 * Each live cell is one polygon (extruded cells are left out), with its
 * vertices placed whole around the centroid (snap_polygon: unwrapped
 * across the periodic and Lees-Edwards boundaries), z = 0.  The polygons
 * share no points, so a cell's own values never blend into a neighbour's.
 * Cell data, in this order:
 *   cell       Int32    the cell's index in the trajectory
 *   q          Float64  q_J = sqrt(2 (Qxx^2 + Qxy^2))
 *   director   Float64  3 components: (cos theta, sin theta, 0), theta =
 *                       atan2(Qxy, Qxx)/2 (a unit vector; scale by q)
 *   Qxx, Qxy, area, perimeter, shape_index, sides   Float64
 *   sxx, sxy, syy   Float64  elastic stress (only when the file holds
 *                       the model parameters Ka, A0, Kp, P0, alpha)
 *   velocity   Float64  3 components: (vx, vy, 0) of the centroid, the
 *                       difference to the next frame (the previous one for
 *                       the last; velocity.h); NaN for a cell extruded in
 *                       between; absent when the file has one frame
 * Field data: TimeValue (the frame time; ParaView shows it), frame.
 * Arrays are inline binary (base64, UInt64 headers), so NaN survives and
 * values are exact doubles.
 *
 * Every file is written as NAME.tmp and renamed.  The per-frame summary
 * (frame, time, file, cells) goes to out as TSV. */
#ifndef VM_VTK_H
#define VM_VTK_H

#include "frames.h"

#include <stdio.h>

/* Frames k0..k1 (inclusive) of f, every `every`-th, into directory dir
 * (created if missing; one level).  path is the run's file name (for
 * BASE).  progress, if not NULL, is called after each frame with
 * (done, total).  AN_OK, AN_EINPUT (a bad frame, dir not creatable) or
 * AN_EFAIL with err. */
int vtk_export(frames_t *f, const char *path, const char *dir, int k0, int k1, int every,
               FILE *out, void (*progress)(int done, int total), char *err, int errlen);

/* Base64 of n bytes into dst (4 ceil(n/3) characters and a NUL). */
void vtk_base64(const unsigned char *src, size_t n, char *dst);

#endif
