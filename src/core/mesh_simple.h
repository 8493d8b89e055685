/* mesh_simple.h - twisted ("bow-tie") cells: polygons that cross themselves.
 *
 * mesh_check (mesh.h) verifies topology, orientation and the tiling of the
 * box by signed areas; a cell whose boundary crosses itself can still have
 * a positive area and pass.  The dynamics can make such cells (a short edge
 * swinging with period two next to a T1), so they are found here and
 * reported (vmanalyze check), not refused when a file is read.
 *
 * A cell is simple when no two of its edges that do not share a vertex
 * intersect or touch, the polygon being laid out from its first vertex by
 * minimum-image edge vectors (box.h). */
#ifndef VM_MESH_SIMPLE_H
#define VM_MESH_SIMPLE_H

#include "mesh.h"

/* 1 when cell c is a simple polygon (extruded cells count as simple),
 * 0 when two of its non-adjacent edges meet. */
int mesh_cell_is_simple(const mesh_t *m, int c);

/* Number of cells that are not simple; *first (if not NULL) is the lowest
 * such cell, or -1. */
int mesh_count_twisted(const mesh_t *m, int *first);

#endif
