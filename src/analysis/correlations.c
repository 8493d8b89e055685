#include "correlations.h"

#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NACC 4   /* interleaved histograms: consecutive pairs rarely wait on one another */

struct corr_ws {
    int N, nbins;
    double dr, rmax;
    double *acc;    /* [NACC][3][nbins]: sum v.v, sum Q:Q/2, count */
    double *d;      /* [N][6] x, y, vx, vy, Qxx, Qxy in block order */
    int *blk;       /* [N] block of each cell */
    int *start;     /* [nblk + 1] */
    int nblk_cap;
};

corr_ws_t *corr_ws_alloc(int N, double dr, double rmax)
{
    if (!(dr > 0) || !(rmax >= dr) || N < 1) return NULL;
    corr_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->N = N;
    w->dr = dr;
    w->nbins = (int)floor(rmax / dr + 1e-9);
    w->rmax = w->nbins * dr;
    w->acc = malloc(sizeof(double) * NACC * 3 * (size_t)w->nbins);
    w->d = malloc(sizeof(double) * 6 * (size_t)N);
    w->blk = malloc(sizeof(int) * (size_t)N);
    if (!w->acc || !w->d || !w->blk) {
        corr_ws_free(w);
        return NULL;
    }
    return w;
}

void corr_ws_free(corr_ws_t *w)
{
    if (!w) return;
    free(w->acc);
    free(w->d);
    free(w->blk);
    free(w->start);
    free(w);
}

int corr_nbins(const corr_ws_t *w) { return w->nbins; }

/* Smallest squared distance between rectangles a and b over the nine
 * Lees-Edwards images of b that a minimum image can use. */
static double rect_gap2(const box_t *b, double ax0, double ay0, double ax1, double ay1,
                        double bx0, double by0, double bx1, double by1)
{
    double best = INFINITY;
    for (int ny = -1; ny <= 1; ny++)
        for (int nx = -1; nx <= 1; nx++) {
            double ox = ny * b->shift + nx * b->Lx, oy = ny * b->Ly;
            double gx = fmax(0.0, fmax(bx0 + ox - ax1, ax0 - (bx1 + ox)));
            double gy = fmax(0.0, fmax(by0 + oy - ay1, ay0 - (by1 + oy)));
            double g2 = gx * gx + gy * gy;
            if (g2 < best) best = g2;
        }
    return best;
}

/* All pairs (i in [i0, i1), j in [j0, j1), j > i when same) into acc. */
static void pairs(const corr_ws_t *w, const box_t *b, int i0, int i1, int j0, int j1, int same,
                  double *acc)
{
    const double *d = w->d;
    const double r2max = w->rmax * w->rmax, inv = 1.0 / w->dr;
    const int nb = w->nbins;
    for (int i = i0; i < i1; i++) {
        const double *p = d + 6 * (size_t)i;
        double xi = p[0], yi = p[1], vxi = p[2], vyi = p[3], qxi = p[4], qyi = p[5];
        for (int j = same ? i + 1 : j0; j < j1; j++) {
            const double *q = d + 6 * (size_t)j;
            double dx = q[0] - xi, dy = q[1] - yi;
            geom_min_image_wrapped(b, &dx, &dy);
            double r2 = dx * dx + dy * dy;
            if (r2 > r2max || r2 == 0.0) continue;
            /* bin (k dr, (k+1) dr]: k = ceil(r/dr) - 1 */
            double t = sqrt(r2) * inv;
            int k = (int)t;
            k -= ((double)k == t);
            if (k >= nb) k = nb - 1;
            double *a = acc + (size_t)(j & (NACC - 1)) * 3 * nb;
            a[k] += vxi * q[2] + vyi * q[3];
            a[nb + k] += qxi * q[4] + qyi * q[5];
            a[2 * nb + k] += 1.0;
        }
    }
}

int corr_frame(corr_ws_t *w, const box_t *b, const double *x, const double *y,
               const double *vx, const double *vy, const double *Qxx, const double *Qxy,
               double *cv, double *cq, double *npairs)
{
    int N = w->N, nb = w->nbins;
    if (w->rmax > 0.5 * fmin(b->Lx, b->Ly) * (1.0 + 1e-12)) return -1;
    /* blocks of side ~ max(1, rmax/6) */
    double bs = fmax(1.0, w->rmax / 6.0);
    int nbx = (int)(b->Lx / bs), nby = (int)(b->Ly / bs);
    if (nbx < 1) nbx = 1;
    if (nby < 1) nby = 1;
    if (nbx > 256) nbx = 256;
    if (nby > 256) nby = 256;
    int nblk = nbx * nby;
    if (nblk + 1 > w->nblk_cap) {
        int *s = realloc(w->start, sizeof(int) * (size_t)(nblk + 1));
        if (!s) return -2;
        w->start = s;
        w->nblk_cap = nblk + 1;
    }
    double wx = b->Lx / nbx, wy = b->Ly / nby;
    memset(w->start, 0, sizeof(int) * (size_t)(nblk + 1));
    for (int c = 0; c < N; c++) {
        int bx = (int)(x[c] / wx), by = (int)(y[c] / wy);
        bx = bx < 0 ? 0 : bx >= nbx ? nbx - 1 : bx;
        by = by < 0 ? 0 : by >= nby ? nby - 1 : by;
        w->blk[c] = by * nbx + bx;
        w->start[w->blk[c] + 1]++;
    }
    for (int k = 0; k < nblk; k++) w->start[k + 1] += w->start[k];
    /* counting sort, stable in cell order (deterministic) */
    for (int c = 0; c < N; c++) {
        int slot = w->start[w->blk[c]]++;
        double *p = w->d + 6 * (size_t)slot;
        p[0] = x[c];
        p[1] = y[c];
        p[2] = vx ? vx[c] : 0.0;
        p[3] = vy ? vy[c] : 0.0;
        p[4] = Qxx ? Qxx[c] : 0.0;
        p[5] = Qxy ? Qxy[c] : 0.0;
    }
    for (int k = nblk; k > 0; k--) w->start[k] = w->start[k - 1];
    w->start[0] = 0;

    memset(w->acc, 0, sizeof(double) * NACC * 3 * (size_t)nb);
    double r2max = w->rmax * w->rmax;
    for (int A = 0; A < nblk; A++) {
        double ax0 = (A % nbx) * wx, ay0 = (A / nbx) * wy;
        for (int B = A; B < nblk; B++) {
            if (w->start[A] == w->start[A + 1] || w->start[B] == w->start[B + 1]) continue;
            if (B != A) {
                double bx0 = (B % nbx) * wx, by0 = (B / nbx) * wy;
                if (rect_gap2(b, ax0, ay0, ax0 + wx, ay0 + wy, bx0, by0, bx0 + wx, by0 + wy) >
                    r2max)
                    continue;
            }
            pairs(w, b, w->start[A], w->start[A + 1], w->start[B], w->start[B + 1], A == B,
                  w->acc);
        }
    }
    /* normalisations */
    double nv = 0.0, nq = 0.0;
    for (int c = 0; c < N; c++) {
        const double *p = w->d + 6 * (size_t)c;
        nv += p[2] * p[2] + p[3] * p[3];
        nq += p[4] * p[4] + p[5] * p[5];
    }
    nv /= N;
    nq /= N;
    for (int k = 0; k < nb; k++) {
        double sv = 0.0, sq = 0.0, n = 0.0;
        for (int a = 0; a < NACC; a++) {
            const double *h = w->acc + (size_t)a * 3 * nb;
            sv += h[k];
            sq += h[nb + k];
            n += h[2 * nb + k];
        }
        if (npairs) npairs[k] = n;
        if (cv && vx && vy) cv[k] = n > 0 && nv > 0 ? sv / n / nv : NAN;
        if (cq && Qxx && Qxy) cq[k] = n > 0 && nq > 0 ? sq / n / nq : NAN;
    }
    return 0;
}

double corr_mean_range(const double *c, int nbins, double dr, double Rlo, double Rhi)
{
    double s = 0.0;
    int n = 0;
    for (int k = 0; k < nbins; k++) {
        double R = (k + 1) * dr;
        if (R < Rlo - 1e-9 * dr || R > Rhi + 1e-9 * dr || isnan(c[k])) continue;
        s += c[k];
        n++;
    }
    return n ? s / n : NAN;
}

double corr_first_zero(const double *c, int nbins, double dr)
{
    double Rp = 0.0, cp = 1.0;
    for (int k = 0; k < nbins; k++) {
        if (isnan(c[k])) continue;
        double R = (k + 1) * dr;
        if (c[k] <= 0.0) return Rp + cp / (cp - c[k]) * (R - Rp);
        Rp = R;
        cp = c[k];
    }
    return NAN;
}
