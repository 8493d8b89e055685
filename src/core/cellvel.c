#include "cellvel.h"

#include <math.h>
#include <stddef.h>

/* The centroid velocity of cell c, vertex v moving with scale (ux[v], uy[v]). */
static void centroid_velocity(const mesh_t *m, int c, const double *ux, const double *uy,
                              double scale, double *vx, double *vy)
{
    const int *l = m->cv + (size_t)c * MESH_KMAX;
    int n = m->nv[c];
    if (n == 0) {
        *vx = *vy = NAN;
        return;
    }
    /* mesh_cell_centroid's sums (p, q consecutive vertices relative to
     * vertex 0) and their derivatives along the motion (dp = u - u_0) */
    int v0 = l[0];
    double px = 0.0, py = 0.0, dpx = 0.0, dpy = 0.0;
    double a2 = 0.0, sx = 0.0, sy = 0.0, da2 = 0.0, dsx = 0.0, dsy = 0.0;
    for (int j = 0; j < n; j++) {
        int u = l[j], v = l[(j + 1) % n];
        double dx = m->x[v] - m->x[u], dy = m->y[v] - m->y[u];
        box_min_image(&m->box, &dx, &dy);
        double qx = px + dx, qy = py + dy;
        double dqx = scale * (ux[v] - ux[v0]), dqy = scale * (uy[v] - uy[v0]);
        double cr = px * qy - qx * py;
        double dcr = dpx * qy + px * dqy - dqx * py - qx * dpy;
        a2 += cr;
        da2 += dcr;
        sx += (px + qx) * cr;
        sy += (py + qy) * cr;
        dsx += (dpx + dqx) * cr + (px + qx) * dcr;
        dsy += (dpy + dqy) * cr + (py + qy) * dcr;
        px = qx;
        py = qy;
        dpx = dqx;
        dpy = dqy;
    }
    /* R = r_0 + s / (3 a2):  dR = u_0 + (ds a2 - s da2) / (3 a2^2) */
    *vx = scale * ux[v0];
    *vy = scale * uy[v0];
    if (a2 != 0.0) {
        *vx += (dsx * a2 - sx * da2) / (3.0 * a2 * a2);
        *vy += (dsy * a2 - sy * da2) / (3.0 * a2 * a2);
    }
}

void cellvel_centroid(const mesh_t *m, int c, const double *ux, const double *uy, double *vx,
                      double *vy)
{
    centroid_velocity(m, c, ux, uy, 1.0, vx, vy);
}

void cellvel_all(const mesh_t *m, const double *fx, const double *fy, double scale, double *vx,
                 double *vy)
{
    for (int c = 0; c < m->N; c++) centroid_velocity(m, c, fx, fy, scale, &vx[c], &vy[c]);
}
