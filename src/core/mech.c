#include "mech.h"

#include <math.h>
#include <stdlib.h>

mech_ws_t *mech_ws_alloc(int N, int V)
{
    mech_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    size_t ns = (size_t)N * MESH_KMAX;
    w->N = N;
    w->V = V;
    w->area = malloc(sizeof(double) * (size_t)N);
    w->perim = malloc(sizeof(double) * (size_t)N);
    w->ex = malloc(sizeof(double) * ns);
    w->ey = malloc(sizeof(double) * ns);
    w->el = malloc(sizeof(double) * ns);
    w->nb = malloc(sizeof(int) * ns);
    if (!w->area || !w->perim || !w->ex || !w->ey || !w->el || !w->nb) {
        mech_ws_free(w);
        return NULL;
    }
    return w;
}

void mech_ws_free(mech_ws_t *w)
{
    if (!w) return;
    free(w->area);
    free(w->perim);
    free(w->ex);
    free(w->ey);
    free(w->el);
    free(w->nb);
    free(w);
}

void mech_update_topology(const mesh_t *m, mech_ws_t *w)
{
    for (int c = 0; c < m->N; c++) {
        const int *l = m->cv + (size_t)c * MESH_KMAX;
        int n = m->nv[c];
        for (int j = 0; j < n; j++) {
            int v = l[j], nx = l[j + 1 < n ? j + 1 : 0], across = -1;
            for (int k = 0; k < 3; k++)
                if (m->vn[3 * v + k] == nx) across = m->vc[3 * v + (k + 2) % 3];
            w->nb[(size_t)c * MESH_KMAX + j] = across;
        }
    }
}

int mech_geometry(const mesh_t *m, mech_ws_t *w)
{
    int bad = -1;
    const double *x = m->x, *y = m->y;
    for (int c = 0; c < m->N; c++) {
        const int *l = m->cv + (size_t)c * MESH_KMAX;
        double *ex = w->ex + (size_t)c * MESH_KMAX, *ey = w->ey + (size_t)c * MESH_KMAX;
        double *el = w->el + (size_t)c * MESH_KMAX;
        int n = m->nv[c];
        if (n == 0) {  /* extruded */
            w->area[c] = w->perim[c] = 0.0;
            continue;
        }
        double px = 0.0, py = 0.0, a2 = 0.0, per = 0.0;
        int u = l[0];
        for (int j = 0; j < n; j++) {
            int v = l[j + 1 < n ? j + 1 : 0];
            double dx = x[v] - x[u], dy = y[v] - y[u];
            box_min_image(&m->box, &dx, &dy);
            double len = sqrt(dx * dx + dy * dy);
            ex[j] = dx;
            ey[j] = dy;
            el[j] = len;
            /* shoelace on positions relative to the first vertex */
            a2 += px * dy - py * dx;
            px += dx;
            py += dy;
            per += len;
            u = v;
        }
        w->area[c] = 0.5 * a2;
        w->perim[c] = per;
        if (bad < 0 && !(w->area[c] > 0.0)) bad = c;
    }
    return bad;
}

double mech_energy(const mech_ws_t *w, const mech_params_t *p)
{
    double e = 0.0;
    for (int c = 0; c < w->N; c++) {
        if (w->perim[c] == 0.0) continue;  /* extruded */
        double da = w->area[c] - p->A0, dp = w->perim[c] - p->P0;
        e += p->Ka * da * da + p->Kp * dp * dp;
    }
    return 0.5 * e;
}

void mech_forces(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p, double alpha,
                 const double *Qxx, const double *Qxy, double *fx, double *fy)
{
    for (int i = 0; i < m->V; i++) fx[i] = fy[i] = 0.0;
    int active = Qxx && Qxy && alpha != 0.0;
    for (int c = 0; c < m->N; c++) {
        const int *l = m->cv + (size_t)c * MESH_KMAX;
        const double *ex = w->ex + (size_t)c * MESH_KMAX, *ey = w->ey + (size_t)c * MESH_KMAX;
        const double *el = w->el + (size_t)c * MESH_KMAX;
        int n = m->nv[c];
        if (n == 0) continue;
        double pa = p->Ka * (w->area[c] - p->A0);
        double tp = p->Kp * (w->perim[c] - p->P0);
        /* M = pressure-like dE/dA plus active stress: f = -M dA/dr - tp dP/dr */
        double mxx = pa, myy = pa, mxy = 0.0;
        if (active) {
            mxx += alpha * Qxx[c];
            myy -= alpha * Qxx[c];
            mxy = alpha * Qxy[c];
        }
        /* unit vectors of the previous edge */
        double pex = ex[n - 1], pey = ey[n - 1], pinv = 1.0 / el[n - 1];
        for (int j = 0; j < n; j++) {
            double nex = ex[j], ney = ey[j], ninv = 1.0 / el[j];
            /* dA/dr_j = 1/2 (e_prev + e_next) rotated by -90 degrees */
            double gax = 0.5 * (pey + ney), gay = -0.5 * (pex + nex);
            /* dP/dr_j = unit(e_prev) - unit(e_next) */
            double gpx = pex * pinv - nex * ninv, gpy = pey * pinv - ney * ninv;
            int v = l[j];
            fx[v] -= mxx * gax + mxy * gay + tp * gpx;
            fy[v] -= mxy * gax + myy * gay + tp * gpy;
            pex = nex;
            pey = ney;
            pinv = ninv;
        }
    }
}

void mech_elastic_stress(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p,
                         double *sxx, double *sxy, double *syy)
{
    for (int c = 0; c < m->N; c++) {
        const double *ex = w->ex + (size_t)c * MESH_KMAX, *ey = w->ey + (size_t)c * MESH_KMAX;
        const double *el = w->el + (size_t)c * MESH_KMAX;
        const int *nb = w->nb + (size_t)c * MESH_KMAX;
        int n = m->nv[c];
        if (n == 0) {
            sxx[c] = sxy[c] = syy[c] = 0.0;
            continue;
        }
        double Pc = w->perim[c], axx = 0.0, axy = 0.0, ayy = 0.0;
        for (int j = 0; j < n; j++) {
            double T = p->Kp * (Pc + w->perim[nb[j]] - 2.0 * p->P0);
            double s = T / el[j];
            axx += s * ex[j] * ex[j];
            axy += s * ex[j] * ey[j];
            ayy += s * ey[j] * ey[j];
        }
        double pa = p->Ka * (w->area[c] - p->A0), h = 0.5 / w->area[c];
        sxx[c] = pa + h * axx;
        sxy[c] = h * axy;
        syy[c] = pa + h * ayy;
    }
}

double mech_mean_tension(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p)
{
    /* every edge is in two cells: summing over all slots counts it twice,
     * and the number of slots is twice the number of edges */
    double sum = 0.0;
    long ns = 0;
    for (int c = 0; c < m->N; c++) {
        const int *nb = w->nb + (size_t)c * MESH_KMAX;
        for (int j = 0; j < m->nv[c]; j++) {
            sum += p->Kp * (w->perim[c] + w->perim[nb[j]] - 2.0 * p->P0);
            ns++;
        }
    }
    return ns ? sum / (double)ns : 0.0;
}

void mech_shape_tensor(const mech_ws_t *w, int c, int nsides, double *Sxx, double *Sxy)
{
    const double *ex = w->ex + (size_t)c * MESH_KMAX, *ey = w->ey + (size_t)c * MESH_KMAX;
    const double *el = w->el + (size_t)c * MESH_KMAX;
    double axx = 0.0, axy = 0.0, ayy = 0.0;
    for (int j = 0; j < nsides; j++) {
        double s = 1.0 / el[j];
        axx += s * ex[j] * ex[j];
        axy += s * ex[j] * ey[j];
        ayy += s * ey[j] * ey[j];
    }
    double ip = 1.0 / w->perim[c];
    /* traceless: (axx + ayy) = P, so Sxx = (axx - ayy) / (2P) */
    *Sxx = 0.5 * (axx - ayy) * ip;
    *Sxy = axy * ip;
}
