#include "nematic.h"
#include "par.h"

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
    w->end = malloc(sizeof(int) * (size_t)(N + 1));
    w->list = malloc(sizeof(int) * (size_t)w->cap);
    w->cx = malloc(sizeof(double) * (size_t)N);
    w->cy = malloc(sizeof(double) * (size_t)N);
    w->bin_cells = malloc(sizeof(int) * (size_t)N);
    w->bin_of = malloc(sizeof(int) * (size_t)N);
    w->bcx = malloc(sizeof(double) * (size_t)N);
    w->bcy = malloc(sizeof(double) * (size_t)N);
    w->wdxx = malloc(sizeof(double) * (size_t)N);
    w->wdxy = malloc(sizeof(double) * (size_t)N);
    w->threads = 1;
    if (!w->start || !w->end || !w->list || !w->cx || !w->cy || !w->bin_cells || !w->bin_of || !w->bcx ||
        !w->bcy || !w->wdxx || !w->wdxy) {
        nematic_ws_free(w);
        return NULL;
    }
    return w;
}

void nematic_ws_free(nematic_ws_t *w)
{
    if (!w) return;
    free(w->start);
    free(w->end);
    free(w->list);
    free(w->cx);
    free(w->cy);
    free(w->bin_start);
    free(w->bin_cells);
    free(w->bin_of);
    free(w->bcx);
    free(w->bcy);
    free(w->wdxx);
    free(w->wdxy);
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

/* Cell c's edge neighbourhood into its room: c, then the cells across
 * its edges in slot order, each once. */
static void edge_neighbourhood(nematic_ws_t *w, const mesh_t *m, const mech_ws_t *mw, int c)
{
    int at = c * (MESH_KMAX + 1);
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
    w->end[c] = at;
}

int nematic_neighbourhood_edges(nematic_ws_t *w, const mesh_t *m, const mech_ws_t *mw)
{
    if (ensure_cap(w, m->N * (MESH_KMAX + 1)) != 0) return -1;
    for (int c = 0; c < m->N; c++) edge_neighbourhood(w, m, mw, c);
    return 0;
}

void nematic_neighbourhood_edges_cells(nematic_ws_t *w, const mesh_t *m, const mech_ws_t *mw,
                                       const int *cells, int ncells)
{
    for (int i = 0; i < ncells; i++) edge_neighbourhood(w, m, mw, cells[i]);
}

/* The cells that are not extruded sorted into ncx x ncy bins by their
 * centroids (a counting sort, so each bin lists its cells in ascending
 * order), with the centroids copied beside them: the search then reads
 * each bin in a row. */
static void bin_cells(nematic_ws_t *w, const mesh_t *m, int ncx, int ncy)
{
    const box_t *b = &m->box;
    int nb = ncx * ncy, *start = w->bin_start, n_alive = 0;
    for (int h = 0; h <= nb; h++) start[h] = 0;
    for (int c = 0; c < m->N; c++) {
        w->bin_of[c] = -1;
        if (m->nv[c] == 0) continue;
        int ix = (int)(w->cx[c] / b->Lx * ncx), iy = (int)(w->cy[c] / b->Ly * ncy);
        if (ix >= ncx) ix = ncx - 1;
        if (iy >= ncy) iy = ncy - 1;
        w->bin_of[c] = iy * ncx + ix;
        start[w->bin_of[c] + 1]++;
        n_alive++;
    }
    for (int h = 0; h < nb; h++) start[h + 1] += start[h];
    /* fill each bin from its end backwards, highest cell first, which
     * leaves start[h + 1] at bin h's first place */
    for (int c = m->N - 1; c >= 0; c--) {
        int h = w->bin_of[c];
        if (h < 0) continue;
        int p = --start[h + 1];
        w->bin_cells[p] = c;
        w->bcx[p] = w->cx[c];
        w->bcy[p] = w->cy[c];
    }
    /* start[h + 1] now holds bin h's first place: move it to start[h] */
    for (int h = 0; h < nb; h++) start[h] = start[h + 1];
    start[nb] = n_alive;
}

/* The cells of bin places p0..p1-1 other than c within the radius (r2 its
 * square) of (x0, y0), appended to the list at `at`; returns the new end.
 * An unsheared box only: box_min_image_near's vector, by the same
 * operations (a shift by -1, 0 or +1 box lengths, multiplied in, is the
 * same subtraction), without branches, since whether a cell is in is a
 * coin toss that a branch mispredicts. */
static int bin_search_unsheared(nematic_ws_t *w, int c, int p0, int p1, double x0, double y0,
                                double Lx, double Ly, double r2, int at)
{
    const int *restrict cells = w->bin_cells;
    const double *restrict bx = w->bcx, *restrict by = w->bcy;
    int *restrict list = w->list;
    double hx = 0.5 * Lx, hy = 0.5 * Ly;
    for (int p = p0; p < p1; p++) {
        int d = cells[p];
        double dx = bx[p] - x0, dy = by[p] - y0;
        dy -= (double)((dy > hy) - (dy < -hy)) * Ly;
        dx -= (double)((dx > hx) - (dx < -hx)) * Lx;
        list[at] = d;
        at += (dx * dx + dy * dy <= r2) & (d != c);
    }
    return at;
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
            w->end[c] = c + 1;
            w->list[c] = c;
        }
        return 0;
    }
    /* bins at least radius wide; the Lees-Edwards shift makes the bin row
     * across the top boundary misaligned, so scan the whole row range there
     * with the exact minimum-image distance (bins are only a filter) */
    const box_t *b = &m->box;
    int ncx = (int)(b->Lx / radius), ncy = (int)(b->Ly / radius);
    if (ncx < 1) ncx = 1;
    if (ncy < 1) ncy = 1;
    if (ncx * ncy != w->ncx * w->ncy || !w->bin_start) {
        free(w->bin_start);
        w->bin_start = malloc(sizeof(int) * (size_t)(ncx * ncy + 1));
        if (!w->bin_start) return -1;
    }
    w->ncx = ncx;
    w->ncy = ncy;
    bin_cells(w, m, ncx, ncy);
    /* the one-shift minimum image finds the same cells as the exact one
     * while the radius is below a third of the box (box.h), as it is with
     * three bins or more a side */
    int near = ncx >= 3 && ncy >= 3;
    double r2 = radius * radius;
    int at = 0;
    for (int c = 0; c < N; c++) {
        w->start[c] = at;
        if (ensure_cap(w, at + N) != 0) return -1;
        w->list[at++] = c;
        w->end[c] = at;
        if (m->nv[c] == 0) continue;  /* extruded: its own neighbourhood alone */
        int h = w->bin_of[c], ix = h % ncx, iy = h / ncx;
        double x0 = w->cx[c], y0 = w->cy[c];
        int ylo = ncy < 3 ? 0 : iy - 1, yhi = ncy < 3 ? ncy - 1 : iy + 1;
        for (int jy = ylo; jy <= yhi; jy++) {
            int wy = (jy + ncy) % ncy;
            int crosses = (jy < 0 || jy >= ncy) && b->shift != 0.0;
            int xlo = (ncx < 3 || crosses) ? 0 : ix - 1;
            int xhi = (ncx < 3 || crosses) ? ncx - 1 : ix + 1;
            for (int jx = xlo; jx <= xhi; jx++) {
                int wx = (jx + ncx) % ncx, p0 = w->bin_start[wy * ncx + wx];
                int p1 = w->bin_start[wy * ncx + wx + 1];
                if (near && b->shift == 0.0)
                    at = bin_search_unsheared(w, c, p0, p1, x0, y0, b->Lx, b->Ly, r2, at);
                else
                    for (int p = p0; p < p1; p++) {
                        int d = w->bin_cells[p];
                        if (d == c) continue;
                        double dx = w->bcx[p] - x0, dy = w->bcy[p] - y0;
                        if (near) box_min_image_near(b, &dx, &dy);
                        else box_min_image_far(b, &dx, &dy);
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
        w->end[c] = at;
    }
    return 0;
}

/* Cells' deviatoric elastic stress, weighted by their area if area is
 * not NULL: each cell's once, for every neighbourhood that holds it. */
PAR_KERNEL static void cells_weighted_deviator(int lo, int hi, const double *restrict area,
                                    const double *restrict sxx, const double *restrict sxy,
                                    const double *restrict syy, double *restrict wdxx,
                                    double *restrict wdxy)
{
    for (int d = lo; d < hi; d++) {
        if (area) {
            wdxx[d] = area[d] * 0.5 * (sxx[d] - syy[d]);
            wdxy[d] = area[d] * sxy[d];
        } else {
            wdxx[d] = 0.5 * (sxx[d] - syy[d]);
            wdxy[d] = sxy[d];
        }
    }
}

/* Eq. 5's right-hand side for cells lo..hi-1, from the (weighted)
 * deviatoric stresses wdxx, wdxy of their neighbourhoods. */
PAR_KERNEL static void cells_rhs(int lo, int hi, const int *restrict start, const int *restrict end,
                      const int *restrict list,
                      const double *restrict wdxx, const double *restrict wdxy,
                      const double *restrict area, double m_coef, double beta, double inv_tau,
                      const double *restrict Qxx, const double *restrict Qxy,
                      double *restrict dQxx, double *restrict dQxy)
{
    for (int c = lo; c < hi; c++) {
        double axx = 0.0, axy = 0.0;
        int q0 = start[c], q1 = end[c];
        if (beta != 0.0 && area) {
            double wsum = 0.0;
            for (int q = q0; q < q1; q++) {
                int d = list[q];
                axx += wdxx[d];
                axy += wdxy[d];
                wsum += area[d];
            }
            if (wsum > 0.0) {  /* zero only for an extruded cell, alone */
                axx /= wsum;
                axy /= wsum;
            }
        } else if (beta != 0.0) {
            for (int q = q0; q < q1; q++) {
                int d = list[q];
                axx += wdxx[d];
                axy += wdxy[d];
            }
            double inv = 1.0 / (double)(q1 - q0);
            axx *= inv;
            axy *= inv;
        }
        double trq2 = 2.0 * (Qxx[c] * Qxx[c] + Qxy[c] * Qxy[c]);
        double g = m_coef - 2.0 * trq2;
        dQxx[c] = (g * Qxx[c] - beta * axx) * inv_tau;
        dQxy[c] = (g * Qxy[c] - beta * axy) * inv_tau;
    }
}

void nematic_rhs_team(nematic_ws_t *w, const double *area, double m_coef, double beta,
                      double tau_q, const double *Qxx, const double *Qxy, const double *sxx,
                      const double *sxy, const double *syy, double *dQxx, double *dQxy)
{
    double inv_tau = 1.0 / tau_q;
    int N = w->N, nth = w->threads;
    double *wdxx = w->wdxx, *wdxy = w->wdxy;
    const int *start = w->start, *end = w->end, *list = w->list;
    if (beta != 0.0) {
        PAR_STAGE(nth, N, lo, hi, cells_weighted_deviator(lo, hi, area, sxx, sxy, syy, wdxx, wdxy));
        PAR_SYNC(nth);
    }
    PAR_STAGE(nth, N, lo, hi,
              cells_rhs(lo, hi, start, end, list, wdxx, wdxy, area, m_coef, beta, inv_tau, Qxx, Qxy,
                        dQxx, dQxy));
}

void nematic_rhs(nematic_ws_t *w, const double *area, double m_coef, double beta,
                 double tau_q,
                 const double *Qxx, const double *Qxy, const double *sxx, const double *sxy,
                 const double *syy, double *dQxx, double *dQxy)
{
    int nth = w->threads;
    PAR_REGION(nth, nematic_rhs_team(w, area, m_coef, beta, tau_q, Qxx, Qxy, sxx, sxy, syy, dQxx,
                                     dQxy));
}
