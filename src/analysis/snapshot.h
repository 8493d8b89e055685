/* snapshot.h - cells as whole polygons, for drawing.
 *
 * Vertices are stored wrapped, so a cell cut by the box edge has vertices
 * on both sides.  snap_polygon places every vertex at the minimum image
 * relative to the cell's (wrapped) centroid: the polygon comes out whole,
 * on the side of the box edge where its centroid lies, and may stick out
 * of the box by less than a cell diameter.  (A cell is far smaller than
 * half the box, so the minimum image is the right one.)  An extruded
 * cell (T2, nv = 0) has no polygon: snap_polygon returns 0. */
#ifndef VM_SNAPSHOT_H
#define VM_SNAPSHOT_H

#include "mesh.h"

/* Vertices of cell c, counter-clockwise, into px, py [MESH_KMAX] around
 * the centroid (cx, cy); returns their number. */
int snap_polygon(const mesh_t *m, int c, double cx, double cy, double *px, double *py);

#endif
