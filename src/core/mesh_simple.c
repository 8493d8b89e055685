#include "mesh_simple.h"

#include <stddef.h>

/* Sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear. */
static int orient(const double *a, const double *b, const double *c)
{
    double d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return (d > 0) - (d < 0);
}

/* q on the segment a-b, given that the three are collinear. */
static int on_segment(const double *a, const double *b, const double *q)
{
    return q[0] >= (a[0] < b[0] ? a[0] : b[0]) && q[0] <= (a[0] > b[0] ? a[0] : b[0]) &&
           q[1] >= (a[1] < b[1] ? a[1] : b[1]) && q[1] <= (a[1] > b[1] ? a[1] : b[1]);
}

/* Segments p1-p2 and p3-p4 intersect or touch. */
static int segments_meet(const double *p1, const double *p2, const double *p3, const double *p4)
{
    int o1 = orient(p1, p2, p3), o2 = orient(p1, p2, p4);
    int o3 = orient(p3, p4, p1), o4 = orient(p3, p4, p2);
    if (o1 * o2 < 0 && o3 * o4 < 0) return 1;  /* a proper crossing */
    /* touching: an end point on the other segment */
    return (o1 == 0 && on_segment(p1, p2, p3)) || (o2 == 0 && on_segment(p1, p2, p4)) ||
           (o3 == 0 && on_segment(p3, p4, p1)) || (o4 == 0 && on_segment(p3, p4, p2));
}

int mesh_cell_is_simple(const mesh_t *m, int c)
{
    int n = m->nv[c];
    if (n < 4) return 1;  /* a triangle cannot cross itself; 0: extruded */
    const int *l = m->cv + (size_t)c * MESH_KMAX;
    double p[MESH_KMAX][2];
    p[0][0] = p[0][1] = 0.0;
    for (int j = 1; j < n; j++) {
        double dx = m->x[l[j]] - m->x[l[j - 1]], dy = m->y[l[j]] - m->y[l[j - 1]];
        box_min_image(&m->box, &dx, &dy);
        p[j][0] = p[j - 1][0] + dx;
        p[j][1] = p[j - 1][1] + dy;
    }
    for (int i = 0; i < n; i++)
        for (int j = i + 2; j < n; j++) {
            if (i == 0 && j == n - 1) continue;  /* adjacent through vertex 0 */
            if (segments_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return 0;
        }
    return 1;
}

int mesh_count_twisted(const mesh_t *m, int *first)
{
    int count = 0;
    if (first) *first = -1;
    for (int c = 0; c < m->N; c++)
        if (!mesh_cell_is_simple(m, c)) {
            if (first && count == 0) *first = c;
            count++;
        }
    return count;
}
