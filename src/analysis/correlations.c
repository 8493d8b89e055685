#include "correlations.h"

#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NACC 4   /* interleaved histograms: consecutive pairs rarely wait on one another */

struct corr_ws {
    int N, nbins;
    double dr, rmax;
    double *acc;    /* [NACC][nbins + 1][2]: sum v.v, sum (Q:Q)/2; bin nbins collects
                       the pairs beyond rmax (so that the loop needs no branch) */
    long long *cnt; /* [NACC][nbins + 1]: pairs */
    double *X, *Y, *VX, *VY, *QX, *QY;   /* [N] in block order */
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
    w->acc = malloc(sizeof(double) * NACC * 2 * (size_t)(w->nbins + 1));
    w->cnt = malloc(sizeof(long long) * NACC * (size_t)(w->nbins + 1));
    double **arr[6] = {&w->X, &w->Y, &w->VX, &w->VY, &w->QX, &w->QY};
    int ok = w->acc != NULL && w->cnt != NULL;
    for (int i = 0; i < 6; i++) ok &= (*arr[i] = malloc(sizeof(double) * (size_t)N)) != NULL;
    w->blk = malloc(sizeof(int) * (size_t)N);
    if (!ok || !w->blk) {
        corr_ws_free(w);
        return NULL;
    }
    return w;
}

void corr_ws_free(corr_ws_t *w)
{
    if (!w) return;
    free(w->acc);
    free(w->cnt);
    free(w->X);
    free(w->Y);
    free(w->VX);
    free(w->VY);
    free(w->QX);
    free(w->QY);
    free(w->blk);
    free(w->start);
    free(w);
}

int corr_nbins(const corr_ws_t *w) { return w->nbins; }

/* The images of rectangle b (offsets ox, oy: b's points are used as
 * p + (ox, oy)) that come within sqrt(r2max) of rectangle a, among the
 * nine a minimum image can use.  Returns their number (0..9). */
static int near_images(const box_t *b, double ax0, double ay0, double ax1, double ay1,
                       double bx0, double by0, double bx1, double by1, double r2max, double *ox,
                       double *oy)
{
    int n = 0;
    for (int ny = -1; ny <= 1; ny++)
        for (int nx = -1; nx <= 1; nx++) {
            double sx = ny * b->shift + nx * b->Lx, sy = ny * b->Ly;
            double gx = fmax(0.0, fmax(bx0 + sx - ax1, ax0 - (bx1 + sx)));
            double gy = fmax(0.0, fmax(by0 + sy - ay1, ay0 - (by1 + sy)));
            if (gx * gx + gy * gy <= r2max) {
                ox[n] = sx;
                oy[n] = sy;
                n++;
            }
        }
    return n;
}

/* Bin of a pair at distance r, as t = r/dr: bin k holds (k dr, (k+1) dr],
 * i.e. k = ceil(t) - 1; everything outside [0, nb) (r > rmax, and r = 0,
 * which gives -1) goes to the overflow bin nb.  Branch-free: an
 * unpredictable branch would cost more than the rest of the pair. */
static inline int bin_of(double t, int nb)
{
    int k = (int)t;      /* t >= 0: truncation is floor, and (double)k <= t */
    k -= t <= (double)k; /* t an integer: the bin below */
    return (unsigned)k < (unsigned)nb ? k : nb;
}

/* Pairs (i in [i0, i1), j in [j0, j1), j > i when same) into the
 * histograms.  With fixed = 1 every pair uses the offset (ox, oy), valid
 * when that is the only image of block B within rmax of block A (a pair
 * within rmax is then within it only through that image, which is
 * therefore its minimum image); else each pair takes its own minimum
 * image.  NACC interleaved histograms (pair j goes to copy j mod NACC),
 * so that consecutive pairs in one bin do not wait on each other. */
static void pairs(corr_ws_t *w, const box_t *b, int i0, int i1, int j0, int j1, int same,
                  int fixed, double ox, double oy)
{
    const double *X = w->X, *Y = w->Y, *VX = w->VX, *VY = w->VY, *QX = w->QX, *QY = w->QY;
    const double inv = 1.0 / w->dr;
    const int nb = w->nbins, stride = 2 * (nb + 1);
    double *acc = w->acc;
    long long *cnt = w->cnt;
    for (int i = i0; i < i1; i++) {
        double xi = X[i] - ox, yi = Y[i] - oy, vxi = VX[i], vyi = VY[i], qxi = QX[i], qyi = QY[i];
        int j = same ? i + 1 : j0;
        /* the same body twice, so that the test of fixed stays out of the loop */
#define PAIR_BODY                                                              \
    int k = bin_of(sqrt(dx * dx + dy * dy) * inv, nb);                         \
    double *a = acc + (size_t)(j & (NACC - 1)) * stride + 2 * k;               \
    a[0] += vxi * VX[j] + vyi * VY[j];                                         \
    a[1] += qxi * QX[j] + qyi * QY[j];                                         \
    cnt[(size_t)(j & (NACC - 1)) * (nb + 1) + k]++;
        if (fixed)
            for (; j < j1; j++) {
                double dx = X[j] - xi, dy = Y[j] - yi;
                PAIR_BODY
            }
        else
            for (; j < j1; j++) {
                double dx = X[j] - X[i], dy = Y[j] - Y[i];
                geom_min_image_wrapped(b, &dx, &dy);
                PAIR_BODY
            }
#undef PAIR_BODY
    }
}

/* A cell takes part: its position is known (not extruded) and, with
 * need_v, its velocity too (alive in both frames of the difference). */
static inline int takes_part(int c, const double *x, const double *y, const double *vx,
                             const double *vy, int need_v)
{
    if (isnan(x[c]) || isnan(y[c])) return 0;
    return !need_v || (isfinite(vx[c]) && isfinite(vy[c]));
}

/* Sort the cells that take part into blocks and fill the histograms.
 * Returns 0, or -2 when out of memory. */
static int accumulate(corr_ws_t *w, const box_t *b, const double *x, const double *y,
                      const double *vx, const double *vy, const double *Qxx, const double *Qxy,
                      int need_v)
{
    int N = w->N, nb = w->nbins;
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
        if (!takes_part(c, x, y, vx, vy, need_v)) {
            w->blk[c] = -1;
            continue;
        }
        int bx = (int)(x[c] / wx), by = (int)(y[c] / wy);
        bx = bx < 0 ? 0 : bx >= nbx ? nbx - 1 : bx;
        by = by < 0 ? 0 : by >= nby ? nby - 1 : by;
        w->blk[c] = by * nbx + bx;
        w->start[w->blk[c] + 1]++;
    }
    for (int k = 0; k < nblk; k++) w->start[k + 1] += w->start[k];
    /* counting sort, stable in cell order (deterministic) */
    for (int c = 0; c < N; c++) {
        if (w->blk[c] < 0) continue;
        int slot = w->start[w->blk[c]]++;
        w->X[slot] = x[c];
        w->Y[slot] = y[c];
        w->VX[slot] = vx ? vx[c] : 0.0;
        w->VY[slot] = vy ? vy[c] : 0.0;
        w->QX[slot] = Qxx ? Qxx[c] : 0.0;
        w->QY[slot] = Qxy ? Qxy[c] : 0.0;
    }
    for (int k = nblk; k > 0; k--) w->start[k] = w->start[k - 1];
    w->start[0] = 0;

    memset(w->acc, 0, sizeof(double) * NACC * 2 * (size_t)(nb + 1));
    memset(w->cnt, 0, sizeof(long long) * NACC * (size_t)(nb + 1));
    double r2max = w->rmax * w->rmax;
    for (int A = 0; A < nblk; A++) {
        double ax0 = (A % nbx) * wx, ay0 = (A / nbx) * wy;
        if (w->start[A] == w->start[A + 1]) continue;
        for (int B = A; B < nblk; B++) {
            if (w->start[B] == w->start[B + 1]) continue;
            double bx0 = (B % nbx) * wx, by0 = (B / nbx) * wy, ox[9], oy[9];
            int ni = near_images(b, ax0, ay0, ax0 + wx, ay0 + wy, bx0, by0, bx0 + wx, by0 + wy,
                                 r2max, ox, oy);
            if (ni == 0) continue;
            pairs(w, b, w->start[A], w->start[A + 1], w->start[B], w->start[B + 1], A == B,
                  ni == 1, ni == 1 ? ox[0] : 0.0, ni == 1 ? oy[0] : 0.0);
        }
    }
    return 0;
}

/* Bin k of the histograms: sums of v.v, Q:Q/2 and the pair count. */
static void bin_sums(const corr_ws_t *w, int k, double *sv, double *sq, double *n)
{
    int nb = w->nbins;
    double a = 0.0, q = 0.0;
    long long nn = 0;
    for (int h = 0; h < NACC; h++) {
        const double *acc = w->acc + (size_t)h * 2 * (nb + 1);
        a += acc[2 * k];
        q += acc[2 * k + 1];
        nn += w->cnt[(size_t)h * (nb + 1) + k];
    }
    *sv = a;
    *sq = q;
    *n = (double)nn;
}

int corr_frame(corr_ws_t *w, const box_t *b, const double *x, const double *y,
               const double *vx, const double *vy, const double *Qxx, const double *Qxy,
               double *cv, double *cq, double *npairs)
{
    int N = w->N, nb = w->nbins;
    if (w->rmax > 0.5 * fmin(b->Lx, b->Ly) * (1.0 + 1e-12)) return -1;
    int have_v = vx && vy, have_q = Qxx && Qxy;
    /* normalisations, in cell order, over the cells that take part */
    double nv = 0.0, nq = 0.0;
    int nlive = 0, nvok = 0;
    for (int c = 0; c < N; c++) {
        if (!takes_part(c, x, y, vx, vy, 0)) continue;
        nlive++;
        if (have_q) nq += Qxx[c] * Qxx[c] + Qxy[c] * Qxy[c];
        if (have_v && takes_part(c, x, y, vx, vy, 1)) {
            nvok++;
            nv += vx[c] * vx[c] + vy[c] * vy[c];
        }
    }
    nv = nvok ? nv / nvok : 0.0;
    nq = nlive ? nq / nlive : 0.0;
    /* every live cell; when some have no velocity (extruded before the next
     * frame), C_v needs a second pass over those that have one */
    int split = have_v && nvok < nlive;
    if (accumulate(w, b, x, y, split ? NULL : vx, split ? NULL : vy, Qxx, Qxy, 0)) return -2;
    for (int k = 0; k < nb; k++) {
        double sv, sq, n;
        bin_sums(w, k, &sv, &sq, &n);
        if (npairs) npairs[k] = n;
        if (cv && have_v && !split) cv[k] = n > 0 && nv > 0 ? sv / n / nv : NAN;
        if (cq && have_q) cq[k] = n > 0 && nq > 0 ? sq / n / nq : NAN;
    }
    if (split) {
        if (accumulate(w, b, x, y, vx, vy, NULL, NULL, 1)) return -2;
        for (int k = 0; k < nb; k++) {
            double sv, sq, n;
            bin_sums(w, k, &sv, &sq, &n);
            if (cv) cv[k] = n > 0 && nv > 0 ? sv / n / nv : NAN;
        }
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
