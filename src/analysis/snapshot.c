#include "snapshot.h"

#include "geom.h"

#include <stddef.h>

int snap_polygon(const mesh_t *m, int c, double cx, double cy, double *px, double *py)
{
    const int *l = m->cv + (size_t)c * MESH_KMAX;
    int n = m->nv[c];
    for (int j = 0; j < n; j++) {
        double dx = m->x[l[j]] - cx, dy = m->y[l[j]] - cy;
        geom_min_image_wrapped(&m->box, &dx, &dy);
        px[j] = cx + dx;
        py[j] = cy + dy;
    }
    return n;
}
