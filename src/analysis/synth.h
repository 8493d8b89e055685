/* synth.h - synthetic trajectories with known answers.
 *
 * Written through the core's trajectory writer (trajio.h), so they have
 * exactly vmsim's layout; the analysis cannot tell them from a run.  Used
 * by the unit and CLI tests, and by anyone who wants to check the
 * analysis (or their own scripts) against answers known in closed form:
 *
 *  - the tissue: a random periodic Voronoi tissue of N cells in a square
 *    box of side sqrt(N) (voronoi_random), or a regular hexagonal tissue of
 *    hex_cols x hex_rows unit-area hexagons (voronoi_hexagonal);
 *  - optionally sheared affinely by gamma (the box gets Lees-Edwards
 *    strain gamma);
 *  - moved rigidly with velocity (vx, vy): frame k is the tissue displaced
 *    by (vx, vy) t_k and wrapped into the box, t_k = t0 + k dt;
 *  - Q per cell, fixed in time and set from the cell's centroid at t = 0:
 *      uniform   magnitude q0, director angle theta0 (Qxx + i Qxy =
 *                q0/sqrt2 exp(2 i theta0), so that q_J = q0);
 *      random    magnitude q0, angle uniform in [0, pi) (GSL mt19937, seed);
 *      defects   a +1/2 defect at p1 and a -1/2 defect at p2:
 *                theta = theta0 + (phi_1 - phi_2)/2, phi_i the polar angle
 *                around p_i (plain, not minimum-image, displacements in the
 *                box), and q = q0 min(1, d/core), d the distance to the
 *                nearer core; the defects move with the tissue;
 *  - t1_per_frame real T1 flips (mesh_t1_flip, new edge half as long as
 *    the old) between consecutive frames, on edges whose four cells no
 *    other flip of the same interval touches, so /frames/t1_count and the
 *    contact count of t1rate.h must both see exactly that many;
 *  - t2 cells extruded (T2, mesh_t2_collapse) between frames 0 and 1: the
 *    first t2 cells in index order that are far enough apart are shrunk
 *    to triangles by T1 flips on their edges before frame 0 (the initial
 *    tissue: not counted in t1_count), then extruded, their Q set to 0, as
 *    vmsim does; frames 1, 2, ... have N - t2 live cells (and move rigidly
 *    like the others);
 *  - drop: after writing, delete the link /frames/NAME (a leading '/'
 *    names any link) or the root attribute NAME, to make malformed files. */
#ifndef VM_SYNTH_H
#define VM_SYNTH_H

#include "params.h"

typedef enum { SYNTH_Q_UNIFORM = 0, SYNTH_Q_RANDOM = 1, SYNTH_Q_DEFECTS = 2 } synth_q_t;

typedef struct {
    int N;                    /* random tissue (hex_cols = 0) */
    unsigned long seed;       /* tissue, random Q and flips */
    int hex_cols, hex_rows;   /* > 0: hexagonal tissue (hex_cols even) */
    double gamma;
    int frames;
    double t0, dt;
    double vx, vy;
    synth_q_t qmode;
    double q0, theta0;
    double p1x, p1y, p2x, p2y, core;
    int t1_per_frame;
    int t2;                   /* cells extruded between frames 0 and 1 */
    char drop[128];
    params_t params;          /* written as the root attributes (N is set here) */
    const char *git_commit;   /* provenance attributes (NULL: "unknown") */
    const char *command_line;
} synth_t;

/* N 100, seed 1, 3 frames at t = 0, 1, 2, no motion, uniform Q with
 * q0 0.5, theta0 0, defects at (0.3 L, 0.5 L) and (0.7 L, 0.5 L) with
 * core 1 when L is known (p1x < 0 means "use these"), no flips,
 * params_defaults. */
void synth_defaults(synth_t *s);

/* Write the trajectory.  AN_OK, AN_EINPUT (bad settings, err names the
 * key) or AN_EFAIL. */
int synth_write(const char *path, const synth_t *s, char *err, int errlen);

#endif
