#include "nematic.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

nematic_ws_t *nematic_ws_alloc(int N)
{
    nematic_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->N = N;
    w->cap = 8 * N;
    w->start = malloc(sizeof(int) * (size_t)(N + 1));
    w->list = malloc(sizeof(int) * (size_t)w->cap);
    w->cx = malloc(sizeof(double) * (size_t)N);
    w->cy = malloc(sizeof(double) * (size_t)N);
    w->cell_next = malloc(sizeof(int) * (size_t)N);
    if (!w->start || !w->list || !w->cx || !w->cy || !w->cell_next) {
        nematic_ws_free(w);
        return NULL;
    }
    return w;
}

void nematic_ws_free(nematic_ws_t *w)
{
    if (!w) return;
    free(w->start);
    free(w->list);
    free(w->cx);
    free(w->cy);
    free(w->cell_head);
    free(w->cell_next);
    free(w);
}

static int ensure_cap(nematic_ws_t *w, int need)
{
    if (need <= w->cap) return 0;
    int cap = w->cap;
    while (cap < need) cap *= 2;
    int *l = realloc(w->list, sizeof(int) * (size_t)cap);
    if (!l) return -1;
    w->list = l;
    w->cap = cap;
    return 0;
}

int nematic_neighbourhood_edges(nematic_ws_t *w, const mesh_t *m, const mech_ws_t *mw)
{
    int at = 0;
    if (ensure_cap(w, m->N * (MESH_KMAX + 1)) != 0) return -1;
    for (int c = 0; c < m->N; c++) {
        w->start[c] = at;
        w->list[at++] = c;
        const int *nb = mw->nb + (size_t)c * MESH_KMAX;
        for (int j = 0; j < m->nv[c]; j++) {
            int d = nb[j], dup = 0;
            /* two cells may share more than one edge: count each once */
            for (int q = w->start[c]; q < at; q++)
                if (w->list[q] == d) dup = 1;
            if (!dup) w->list[at++] = d;
        }
    }
    w->start[m->N] = at;
    return 0;
}

int nematic_neighbourhood_radius(nematic_ws_t *w, const mesh_t *m, double radius)
{
    int N = m->N;
    for (int c = 0; c < N; c++) mesh_cell_centroid(m, c, &w->cx[c], &w->cy[c]);
    /* extruded cells (NaN centroid) belong to no neighbourhood but their own */
    if (radius <= 0.0) {
        if (ensure_cap(w, N) != 0) return -1;
        for (int c = 0; c < N; c++) {
            w->start[c] = c;
            w->list[c] = c;
        }
        w->start[N] = N;
        return 0;
    }
    /* bins at least radius wide; the Lees-Edwards shift makes the bin row
     * across the top boundary misaligned, so scan the whole row range there
     * with the exact minimum-image distance (bins are only a filter) */
    const box_t *b = &m->box;
    int ncx = (int)(b->Lx / radius), ncy = (int)(b->Ly / radius);
    if (ncx < 1) ncx = 1;
    if (ncy < 1) ncy = 1;
    if (ncx * ncy != w->ncx * w->ncy || !w->cell_head) {
        free(w->cell_head);
        w->cell_head = malloc(sizeof(int) * (size_t)(ncx * ncy));
        if (!w->cell_head) return -1;
    }
    w->ncx = ncx;
    w->ncy = ncy;
    for (int i = 0; i < ncx * ncy; i++) w->cell_head[i] = -1;
    for (int c = N - 1; c >= 0; c--) {
        if (m->nv[c] == 0) continue;
        int ix = (int)(w->cx[c] / b->Lx * ncx), iy = (int)(w->cy[c] / b->Ly * ncy);
        if (ix >= ncx) ix = ncx - 1;
        if (iy >= ncy) iy = ncy - 1;
        int h = iy * ncx + ix;
        w->cell_next[c] = w->cell_head[h];
        w->cell_head[h] = c;
    }
    double r2 = radius * radius;
    int at = 0;
    for (int c = 0; c < N; c++) {
        w->start[c] = at;
        if (ensure_cap(w, at + N) != 0) return -1;
        w->list[at++] = c;
        if (m->nv[c] == 0) continue;
        int ix = (int)(w->cx[c] / b->Lx * ncx), iy = (int)(w->cy[c] / b->Ly * ncy);
        if (ix >= ncx) ix = ncx - 1;
        if (iy >= ncy) iy = ncy - 1;
        int ylo = ncy < 3 ? 0 : iy - 1, yhi = ncy < 3 ? ncy - 1 : iy + 1;
        for (int jy = ylo; jy <= yhi; jy++) {
            int wy = (jy + ncy) % ncy;
            int crosses = (jy < 0 || jy >= ncy) && b->shift != 0.0;
            int xlo = (ncx < 3 || crosses) ? 0 : ix - 1;
            int xhi = (ncx < 3 || crosses) ? ncx - 1 : ix + 1;
            for (int jx = xlo; jx <= xhi; jx++) {
                int wx = (jx + ncx) % ncx;
                for (int d = w->cell_head[wy * ncx + wx]; d >= 0; d = w->cell_next[d]) {
                    if (d == c) continue;
                    double dx = w->cx[d] - w->cx[c], dy = w->cy[d] - w->cy[c];
                    box_min_image_far(b, &dx, &dy);
                    if (dx * dx + dy * dy <= r2) w->list[at++] = d;
                }
            }
        }
        /* small grids visit a bin more than once: drop repeats */
        if (ncx < 3 || ncy < 3) {
            int keep = w->start[c] + 1;
            for (int q = w->start[c] + 1; q < at; q++) {
                int dup = 0;
                for (int r = w->start[c]; r < keep; r++)
                    if (w->list[r] == w->list[q]) dup = 1;
                if (!dup) w->list[keep++] = w->list[q];
            }
            at = keep;
        }
    }
    w->start[N] = at;
    return 0;
}

void nematic_rhs(const nematic_ws_t *w, const double *area, double m_coef, double beta,
                 double tau_q,
                 const double *Qxx, const double *Qxy, const double *sxx, const double *sxy,
                 const double *syy, double *dQxx, double *dQxy)
{
    double inv_tau = 1.0 / tau_q;
    for (int c = 0; c < w->N; c++) {
        double axx = 0.0, axy = 0.0;
        if (beta != 0.0 && area) {
            double wsum = 0.0;
            for (int q = w->start[c]; q < w->start[c + 1]; q++) {
                int d = w->list[q];
                axx += area[d] * 0.5 * (sxx[d] - syy[d]);
                axy += area[d] * sxy[d];
                wsum += area[d];
            }
            if (wsum > 0.0) {  /* zero only for an extruded cell, alone */
                axx /= wsum;
                axy /= wsum;
            }
        } else if (beta != 0.0) {
            for (int q = w->start[c]; q < w->start[c + 1]; q++) {
                int d = w->list[q];
                axx += 0.5 * (sxx[d] - syy[d]);
                axy += sxy[d];
            }
            double inv = 1.0 / (double)(w->start[c + 1] - w->start[c]);
            axx *= inv;
            axy *= inv;
        }
        double trq2 = 2.0 * (Qxx[c] * Qxx[c] + Qxy[c] * Qxy[c]);
        double g = m_coef - 2.0 * trq2;
        dQxx[c] = (g * Qxx[c] - beta * axx) * inv_tau;
        dQxy[c] = (g * Qxy[c] - beta * axy) * inv_tau;
    }
}
