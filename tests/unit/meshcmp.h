/* meshcmp.h - a test's check of a mesh's vertex view against the one
 * mesh_build_vertex_view derives from the cell lists. */
#ifndef VM_MESHCMP_H
#define VM_MESHCMP_H

#include "mesh.h"

/* Vertices whose CCW lists (vn, vc) differ from the rebuild's, up to
 * where each list starts (T1s leave starts of their own); -1 if the
 * rebuild fails.  scratch: a mesh of m's size, overwritten. */
static int mesh_views_differ(const mesh_t *m, mesh_t *scratch)
{
    char why[128];
    mesh_copy(scratch, m);
    if (mesh_build_vertex_view(scratch, why, sizeof why) != 0) return -1;
    int differ = 0;
    for (int u = 0; u < m->V; u++) {
        int same_some_start = 0;
        for (int r = 0; r < 3; r++) {
            int same = 1;
            for (int k = 0; k < 3; k++)
                same &= m->vn[3 * u + (k + r) % 3] == scratch->vn[3 * u + k] &&
                        m->vc[3 * u + (k + r) % 3] == scratch->vc[3 * u + k];
            same_some_start |= same;
        }
        differ += !same_some_start;
    }
    return differ;
}

#endif
