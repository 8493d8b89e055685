/* analysis.h - the analysis library at a glance (libvmanalysis.a).
 *
 * It reads only what vmsim writes (the HDF5 frames, docs/FORMAT.md) and
 * recomputes geometry and stresses from each frame with the core's
 * mechanics; it never uses /series.  One module per concern, each with its
 * own header stating its contract, and the module name as prefix:
 *
 *   anerr.h         AN_OK / AN_EFAIL / AN_EINPUT, also vmanalyze's exit status
 *   frames.h        frames_   open and validate a trajectory (datasets named in
 *                             errors), time windows, one frame at a time
 *   observables.h   obs_      q, s, <P>, <T>, <|dev sigma_el|>, sigma_xy, E per
 *                             frame; per-cell quantities by name
 *   stats.h         stats_    window means with block standard errors
 *   velocity.h      vel_      minimum-image displacements, unwrapped centroid
 *                             trajectories, <v>, instantaneous velocities
 *   t1rate.h        t1rate_   k_T1 = N_T1/(tau N); new cell contacts as a check
 *   correlations.h  corr_     C_v(R), C_Q(R) (block search, exact minimum image,
 *                             threads with results independent of their number),
 *                             <C_v> over a range, first zero crossing
 *   coarse.h        cg_       Gaussian coarse-graining on a grid or at a point
 *                             (cell bins: O(N) for a grid of fixed spacing)
 *   defects.h       defects_  the +-1/2 defect detection of Appendix D
 *   snapshot.h      snap_     cells as whole polygons for drawing
 *   vtk.h           vtk_      frames as VTK PolyData files and a ParaView .pvd
 *   edges.h         edges_    edge lengths, their histogram over frames
 *   synth.h         synth_    synthetic trajectories with known answers
 *   summary.h       summary_  the one-row steady-state summary of a run (sweeps)
 *   rheology.h      rheo_     the stress-strain curve of a shear run, G0, gamma_c,
 *                             sigma_max, sigma_py (reads /series, or the frames)
 *   geom.h          geom_     the branch-free minimum image of the pair loops
 *
 * T2 extrusions: an extruded cell (vmsim t2_area; nv = 0, all -1 list)
 * keeps its index, so N never changes; its centroid is NaN (frames.h).
 * Every measurement uses live cells only: means over the live cells of a
 * frame, velocities only for cells alive in both frames, no pairs, no
 * coarse-graining weight, no defect candidate and no polygon for an
 * extruded cell; k_T1 is normalised by the mean number of live cells.
 *
 * Conventions: Q is stored as (Qxx, Qxy), q_J = sqrt(Tr Q^2) =
 * sqrt(2 (Qxx^2 + Qxy^2)); for a traceless symmetric X, |X| = sqrt(Tr X^2);
 * lengths in sqrt(A0), times in nu/(Ka A0).  Functions that can fail return
 * an AN_* code and write one line naming the key or dataset into err. */
#ifndef VM_ANALYSIS_H
#define VM_ANALYSIS_H

#include "anerr.h"
#include "coarse.h"
#include "correlations.h"
#include "defects.h"
#include "edges.h"
#include "frames.h"
#include "geom.h"
#include "observables.h"
#include "rheology.h"
#include "snapshot.h"
#include "stats.h"
#include "summary.h"
#include "synth.h"
#include "t1rate.h"
#include "velocity.h"
#include "vtk.h"

#endif
