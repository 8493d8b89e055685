#include "correlations.h"

#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__GNUC__) && defined(__x86_64__)
#define CORR_AVX2 1 /* four-lane twins of the pair loop, chosen at run time */
#include <immintrin.h>
#endif

#define NACC 4      /* interleaved histograms: consecutive pairs rarely wait on one another */
#define NCHUNK 64   /* most work units of a frame (independent of the thread count) */
#define RUN 256     /* partners whose bins are computed in one pass */
/* A histogram bin: sum v.v, sum (Q:Q)/2, the pair count (exact in a double
 * up to 2^53 pairs), padding (so that the first two are one aligned pair).
 * Bin nbins collects the pairs beyond rmax, so that the loops need no branch. */
#define HW 4

struct corr_ws {
    int N, nbins;
    double dr, rmax;
    int threads;    /* corr_set_threads (default 1) */
    double *part;   /* [NCHUNK][nbins + 1][HW]: each work unit's sums */
    double *tot;    /* [nbins + 1][HW]: their sum in unit order */
    double *scr;    /* [threads][NACC][nbins + 1][HW]: one scratch per thread */
    int scr_threads;
    double *X, *Y;  /* [N] positions in block order */
    double *P1, *P2;    /* [4N] (vx, Qxx, 1, 0) and (vy, Qxy, 0, 0) in block order */
    int avx2;           /* use the AVX2 twins (corr_use_avx2) */
    int *blk;       /* [N] block of each cell */
    int *start;     /* [nblk + 1] */
    int nblk_cap;
    int *cand;      /* [threads][cand_cap]: blocks B near a block A (near_blocks) */
    size_t cand_cap;
    int cand_threads;
    /* the bin of a squared distance without a sqrt (see build_bin_table) */
    double *thr;    /* [nbins + 2]: thr[k], k = 1..nbins, smallest r^2 of bin >= k;
                       thr[nbins + 1] = inf */
    int *tab;       /* [ntab]: thresholds at or below the first r^2 of each cell */
    double *nxt;    /* [ntab]: the next threshold */
    int ntab;       /* 0: no table, bin from sqrt */
    int tshift;     /* cell = (bits of clamped r^2 >> tshift) - tbase */
    long long tbase;
    double r2lo, r2hi;  /* the clamp */
};

static int build_bin_table(corr_ws_t *w);

corr_ws_t *corr_ws_alloc(int N, double dr, double rmax)
{
    if (!(dr > 0) || !(rmax >= dr) || N < 1) return NULL;
    corr_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->N = N;
    w->dr = dr;
    w->nbins = (int)floor(rmax / dr + 1e-9);
    w->rmax = w->nbins * dr;
    w->threads = 1;
    corr_use_avx2(w, 1);
    size_t h = (size_t)HW * (size_t)(w->nbins + 1);
    w->part = malloc(sizeof(double) * NCHUNK * h);
    w->tot = malloc(sizeof(double) * h);
    w->X = malloc(sizeof(double) * (size_t)N);
    w->Y = malloc(sizeof(double) * (size_t)N);
    w->P1 = malloc(sizeof(double) * 4 * (size_t)N);
    w->P2 = malloc(sizeof(double) * 4 * (size_t)N);
    w->blk = malloc(sizeof(int) * (size_t)N);
    if (!w->part || !w->tot || !w->X || !w->Y || !w->P1 || !w->P2 || !w->blk ||
        build_bin_table(w)) {
        corr_ws_free(w);
        return NULL;
    }
    return w;
}

void corr_ws_free(corr_ws_t *w)
{
    if (!w) return;
    free(w->part);
    free(w->tot);
    free(w->scr);
    free(w->X);
    free(w->Y);
    free(w->P1);
    free(w->P2);
    free(w->blk);
    free(w->start);
    free(w->cand);
    free(w->thr);
    free(w->tab);
    free(w->nxt);
    free(w);
}

int corr_nbins(const corr_ws_t *w) { return w->nbins; }

int corr_cores(void)
{
#ifdef _OPENMP
    return omp_get_num_procs();
#else
    return 1;
#endif
}

int corr_use_avx2(corr_ws_t *w, int on)
{
#ifdef CORR_AVX2
    __builtin_cpu_init();
    w->avx2 = on && __builtin_cpu_supports("avx2");
#else
    (void)on;
    w->avx2 = 0;
#endif
    return w->avx2;
}

void corr_set_threads(corr_ws_t *w, int threads)
{
    w->threads = threads >= 1 ? threads : corr_cores();
}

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

/* The binning rule: bin k holds (k dr, (k+1) dr], i.e. k = ceil(t) - 1
 * with t = r * (1/dr) and r = sqrt(r^2); everything outside [0, nb) (r >
 * rmax, and r = 0, which gives -1) goes to the overflow bin nb. */
static int bin_sqrt(double r2, double inv, int nb)
{
    double t = sqrt(r2) * inv;
    t = t < nb + 1.0 ? t : nb + 1.0; /* same bin; the conversion cannot overflow */
    int k = (int)t;                  /* t >= 0: truncation is floor, and (double)k <= t */
    k -= t <= (double)k;             /* t an integer: the bin below */
    return (unsigned)k < (unsigned)nb ? k : nb;
}

/* The same rule without the sqrt, which dominated the pair loop.  For
 * r^2 > 0, bin_sqrt is a non-decreasing function of r^2 (sqrt, the product
 * and ceil are monotonic), so it is the number of thresholds T_k (k = 1..nb,
 * T_k the smallest double r^2 with bin_sqrt >= k, found by bisection on the
 * bit patterns, which positive doubles order as their values) at or below
 * r^2.  A table over r^2 clamped to [lo, hi] (lo < T_1 and hi >= T_nb, so
 * that the clamp keeps the bin) in cells read off the bit pattern (the
 * exponent and the top m bits of the mantissa, so a cell's bounds are
 * exact) holds for each cell the count of thresholds at or below its
 * first double, tab[g], and the next threshold, nxt[g]; m is the smallest
 * for which no cell holds two thresholds, so
 *   bin = tab[g] + (r^2 >= nxt[g])   (r^2 = 0: overflow),
 * the same integer as bin_sqrt for every r^2.  About 2 log2(2 nb) 2^m
 * cells, 2^m ~ 2 nb; with more than 2^22, bin_sqrt is used. */
static int build_bin_table(corr_ws_t *w)
{
    int nb = w->nbins;
    double inv = 1.0 / w->dr;
    w->thr = malloc(sizeof(double) * (size_t)(nb + 2));
    if (!w->thr) return -1;
    unsigned long long tb[2];
    for (int k = 1; k <= nb; k++) {
        double r2 = (k + 1.0) * w->dr;
        r2 = 4.0 * r2 * r2; /* bin >= k + 1 */
        unsigned long long lo = 1, hi;
        memcpy(&hi, &r2, sizeof hi);
        while (hi - lo > 1) {
            unsigned long long mid = lo + (hi - lo) / 2;
            double m;
            memcpy(&m, &mid, sizeof m);
            if (bin_sqrt(m, inv, nb) >= k) hi = mid;
            else lo = mid;
        }
        memcpy(&w->thr[k], &hi, sizeof hi);
    }
    w->thr[0] = 0.0;
    w->thr[nb + 1] = INFINITY;
    w->r2lo = 0.5 * w->thr[1];
    w->r2hi = 2.0 * w->thr[nb];
    memcpy(&tb[0], &w->r2lo, sizeof tb[0]);
    memcpy(&tb[1], &w->r2hi, sizeof tb[1]);
    for (int m = 1; m <= 30; m++) {
        int sh = 52 - m;
        unsigned long long base = tb[0] >> sh, top = tb[1] >> sh;
        if (top - base + 1 > (1ull << 22)) return 0; /* no table: bin_sqrt */
        int n = (int)(top - base + 1), ok = 1, k = 0;
        int *tab = malloc(sizeof(int) * (size_t)n);
        double *nxt = malloc(sizeof(double) * (size_t)n);
        if (!tab || !nxt) {
            free(tab);
            free(nxt);
            return -1;
        }
        for (int g = 0; g < n && ok; g++) {
            unsigned long long first = (base + (unsigned long long)g) << sh, last = first +
                                       ((1ull << sh) - 1);
            double f, l;
            memcpy(&f, &first, sizeof f);
            memcpy(&l, &last, sizeof l);
            while (k < nb && w->thr[k + 1] <= f) k++;
            tab[g] = k;
            nxt[g] = w->thr[k + 1];
            ok = !(k + 2 <= nb && w->thr[k + 2] <= l); /* a second threshold in the cell */
        }
        if (ok) {
            w->tab = tab;
            w->nxt = nxt;
            w->ntab = n;
            w->tshift = sh;
            w->tbase = (long long)base;
            return 0;
        }
        free(tab);
        free(nxt);
    }
    return 0;
}

/* Table cell of r^2 (any r^2 >= 0). */
static inline int cell_of(const corr_ws_t *w, double r2)
{
    double c = r2 < w->r2lo ? w->r2lo : r2 > w->r2hi ? w->r2hi : r2;
    unsigned long long u;
    memcpy(&u, &c, sizeof u);
    return (int)((long long)(u >> w->tshift) - w->tbase);
}

int corr_bin(const corr_ws_t *w, double r2)
{
    if (!w->ntab) return bin_sqrt(r2, 1.0 / w->dr, w->nbins);
    int g = cell_of(w, r2);
    int b = w->tab[g] + (r2 >= w->nxt[g]);
    return r2 > 0.0 ? b : w->nbins;
}

/* The squared distance a pair is binned by: r^2 = 0 (only for coincident
 * centroids) is replaced by r2hi, whose bin is the overflow, so that the
 * table needs no test for it. */
static inline double binned_r2(const corr_ws_t *w, double r2) { return r2 > 0.0 ? r2 : w->r2hi; }

/* r^2 (as binned_r2) and table cells of the run of partners j = 0..n-1
 * (positions Xj, Yj) of one cell at (xi, yi): the minimum image of each
 * difference when mi (geom_min_image_wrapped, lane by lane with the same
 * IEEE operations), else the plain difference.  Two lanes at a time with
 * SSE2; run_r2_avx2 is the four-lane twin. */
static void run_r2_tail(const corr_ws_t *w, const box_t *b, int mi, const double *Xj,
                        const double *Yj, double xi, double yi, int t, int n, double *r2, int *gc)
{
    for (; t < n; t++) {
        double dx = Xj[t] - xi, dy = Yj[t] - yi;
        if (mi) geom_min_image_wrapped(b, &dx, &dy);
        r2[t] = binned_r2(w, dx * dx + dy * dy);
        gc[t] = cell_of(w, r2[t]);
    }
}

#ifdef __SSE2__
static inline __m128d sel(__m128d m, __m128d a, __m128d b)
{
    return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b));
}
#endif

static void run_r2(const corr_ws_t *w, const box_t *b, int mi, const double *Xj,
                   const double *Yj, double xi, double yi, int n, double *r2, int *gc)
{
    int t = 0;
#ifdef __SSE2__
    const __m128d vxi = _mm_set1_pd(xi), vyi = _mm_set1_pd(yi), one = _mm_set1_pd(1.0);
    const __m128d hx = _mm_set1_pd(0.5 * b->Lx), hy = _mm_set1_pd(0.5 * b->Ly);
    const __m128d mhx = _mm_set1_pd(-(0.5 * b->Lx)), mhy = _mm_set1_pd(-(0.5 * b->Ly));
    const __m128d Lx = _mm_set1_pd(b->Lx), Ly = _mm_set1_pd(b->Ly), sh = _mm_set1_pd(b->shift);
    const __m128d lo = _mm_set1_pd(w->r2lo), hi = _mm_set1_pd(w->r2hi), zero = _mm_setzero_pd();
    const __m128i base = _mm_set1_epi64x(w->tbase), tsh = _mm_cvtsi32_si128(w->tshift);
    for (; t + 2 <= n; t += 2) {
        __m128d dx = _mm_sub_pd(_mm_loadu_pd(Xj + t), vxi);
        __m128d dy = _mm_sub_pd(_mm_loadu_pd(Yj + t), vyi);
        if (mi) {
            __m128d ny = _mm_sub_pd(_mm_and_pd(_mm_cmpgt_pd(dy, hy), one),
                                    _mm_and_pd(_mm_cmplt_pd(dy, mhy), one));
            dy = _mm_sub_pd(dy, _mm_mul_pd(ny, Ly));
            dx = _mm_sub_pd(dx, _mm_mul_pd(ny, sh));
            __m128d nx = _mm_sub_pd(_mm_and_pd(_mm_cmpgt_pd(dx, hx), one),
                                    _mm_and_pd(_mm_cmplt_pd(dx, mhx), one));
            dx = _mm_sub_pd(dx, _mm_mul_pd(nx, Lx));
        }
        __m128d d2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
        d2 = sel(_mm_cmpgt_pd(d2, zero), d2, hi);
        _mm_storeu_pd(r2 + t, d2);
        __m128i u = _mm_castpd_si128(_mm_min_pd(_mm_max_pd(d2, lo), hi));
        u = _mm_sub_epi64(_mm_srl_epi64(u, tsh), base);
        _mm_storel_epi64((__m128i *)(void *)(gc + t), _mm_shuffle_epi32(u, _MM_SHUFFLE(2, 0, 2, 0)));
    }
#endif
    run_r2_tail(w, b, mi, Xj, Yj, xi, yi, t, n, r2, gc);
}

/* Bin offset (HW * bin) of a run's pair t from its table cell. */
static inline int pair_bin(const int *tab, const double *nxt, const double *r2, const int *gc,
                           int t)
{
    return HW * (tab[gc[t]] + (r2[t] >= nxt[gc[t]]));
}

/* Add the run's pairs to the histogram copies hc (pair t to copy t mod
 * NACC, so that consecutive pairs in one bin do not wait on each other):
 * v.v = vxi vxj + vyi vyj and Q:Q/2 = Qxxi Qxxj + Qxyi Qxyj side by side
 * in two lanes (the same IEEE operations as the scalar form), then the
 * count.  P1, P2: the run's (vx, Qxx, 1, 0) and (vy, Qxy, 0, 0). */
static void add_run(double *const *hc, const double *ci, const double *P1,
                    const double *P2, const int *tab, const double *nxt, const double *r2,
                    const int *gc, int n)
{
#ifdef __SSE2__
    const __m128d c1 = _mm_loadu_pd(ci), c2 = _mm_loadu_pd(ci + 4);
#define ADD_PAIR(a, t)                                                                 \
    do {                                                                               \
        double *p_ = (a) + pair_bin(tab, nxt, r2, gc, t);                              \
        __m128d d_ = _mm_add_pd(_mm_mul_pd(c1, _mm_loadu_pd(P1 + 4 * (t))),            \
                                _mm_mul_pd(c2, _mm_loadu_pd(P2 + 4 * (t))));           \
        _mm_storeu_pd(p_, _mm_add_pd(_mm_loadu_pd(p_), d_));                           \
        p_[2] += 1.0;                                                                  \
    } while (0)
#else
#define ADD_PAIR(a, t)                                                                 \
    do {                                                                               \
        double *p_ = (a) + pair_bin(tab, nxt, r2, gc, t);                              \
        p_[0] += ci[0] * P1[4 * (t)] + ci[4] * P2[4 * (t)];                            \
        p_[1] += ci[1] * P1[4 * (t) + 1] + ci[5] * P2[4 * (t) + 1];                    \
        p_[2] += 1.0;                                                                  \
    } while (0)
#endif
    int t = 0;
    for (; t + NACC <= n; t += NACC)
        for (int c = 0; c < NACC; c++) ADD_PAIR(hc[c], t + c);
    for (; t < n; t++) ADD_PAIR(hc[t & (NACC - 1)], t);
#undef ADD_PAIR
}

#ifdef CORR_AVX2
/* Four-lane twins of run_r2 and add_run (the same IEEE operations, so the
 * same bits; no FMA), used when the CPU has AVX2.  add_run_avx2 adds
 * (v.v, Q:Q/2, 1, 0) = c1 * P1 + c2 * P2 to a bin in one operation. */
__attribute__((target("avx2"))) static void run_r2_avx2(const corr_ws_t *w, const box_t *b,
                                                        int mi, const double *Xj,
                                                        const double *Yj, double xi, double yi,
                                                        int n, double *r2, int *gc)
{
    int t = 0;
    const __m256d vxi = _mm256_set1_pd(xi), vyi = _mm256_set1_pd(yi), one = _mm256_set1_pd(1.0);
    const __m256d hx = _mm256_set1_pd(0.5 * b->Lx), hy = _mm256_set1_pd(0.5 * b->Ly);
    const __m256d mhx = _mm256_set1_pd(-(0.5 * b->Lx)), mhy = _mm256_set1_pd(-(0.5 * b->Ly));
    const __m256d Lx = _mm256_set1_pd(b->Lx), Ly = _mm256_set1_pd(b->Ly);
    const __m256d sh = _mm256_set1_pd(b->shift), zero = _mm256_setzero_pd();
    const __m256d lo = _mm256_set1_pd(w->r2lo), hi = _mm256_set1_pd(w->r2hi);
    const __m256i base = _mm256_set1_epi64x(w->tbase), low32 = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
    const __m128i tsh = _mm_cvtsi32_si128(w->tshift);
    for (; t + 4 <= n; t += 4) {
        __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(Xj + t), vxi);
        __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(Yj + t), vyi);
        if (mi) {
            __m256d ny = _mm256_sub_pd(_mm256_and_pd(_mm256_cmp_pd(dy, hy, _CMP_GT_OQ), one),
                                       _mm256_and_pd(_mm256_cmp_pd(dy, mhy, _CMP_LT_OQ), one));
            dy = _mm256_sub_pd(dy, _mm256_mul_pd(ny, Ly));
            dx = _mm256_sub_pd(dx, _mm256_mul_pd(ny, sh));
            __m256d nx = _mm256_sub_pd(_mm256_and_pd(_mm256_cmp_pd(dx, hx, _CMP_GT_OQ), one),
                                       _mm256_and_pd(_mm256_cmp_pd(dx, mhx, _CMP_LT_OQ), one));
            dx = _mm256_sub_pd(dx, _mm256_mul_pd(nx, Lx));
        }
        __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
        d2 = _mm256_blendv_pd(hi, d2, _mm256_cmp_pd(d2, zero, _CMP_GT_OQ));
        _mm256_storeu_pd(r2 + t, d2);
        __m256i u = _mm256_castpd_si256(_mm256_min_pd(_mm256_max_pd(d2, lo), hi));
        u = _mm256_sub_epi64(_mm256_srl_epi64(u, tsh), base);
        u = _mm256_permutevar8x32_epi32(u, low32);
        _mm_storeu_si128((__m128i *)(void *)(gc + t), _mm256_castsi256_si128(u));
    }
    run_r2_tail(w, b, mi, Xj, Yj, xi, yi, t, n, r2, gc);
}

__attribute__((target("avx2"))) static void add_run_avx2(double *const *hc,
                                                         const double *ci, const double *P1,
                                                         const double *P2, const int *tab,
                                                         const double *nxt, const double *r2,
                                                         const int *gc, int n)
{
    const __m256d c1 = _mm256_loadu_pd(ci), c2 = _mm256_loadu_pd(ci + 4);
#define ADD_PAIR(a, t)                                                                 \
    do {                                                                               \
        double *p_ = (a) + pair_bin(tab, nxt, r2, gc, t);                              \
        __m256d d_ = _mm256_add_pd(_mm256_mul_pd(c1, _mm256_loadu_pd(P1 + 4 * (t))),   \
                                   _mm256_mul_pd(c2, _mm256_loadu_pd(P2 + 4 * (t))));  \
        _mm256_storeu_pd(p_, _mm256_add_pd(_mm256_loadu_pd(p_), d_));                  \
    } while (0)
    int t = 0;
    for (; t + NACC <= n; t += NACC)
        for (int c = 0; c < NACC; c++) ADD_PAIR(hc[c], t + c);
    for (; t < n; t++) ADD_PAIR(hc[t & (NACC - 1)], t);
#undef ADD_PAIR
}
#endif

/* Pairs (i in [i0, i1), j in [j0, j1), j > i when same) into the scratch
 * histograms h.  With fixed = 1 every pair uses the offset (ox, oy), valid
 * when that is the only image of block B within rmax of block A (a pair
 * within rmax is then within it only through that image, which is
 * therefore its minimum image); else each pair takes its own minimum
 * image.  For each i, r^2 of a run of up to RUN partners is computed
 * first, several at a time, then the run is binned and added in order. */
static void pairs(const corr_ws_t *w, double *h, const box_t *b, int i0, int i1, int j0, int j1,
                  int same, int fixed, double ox, double oy)
{
    /* locals: the SIMD stores may alias anything, so fields would be reloaded */
    const double *X = w->X, *Y = w->Y, *P1 = w->P1, *P2 = w->P2, *nxt = w->nxt;
    const int *tab = w->tab, avx2 = w->avx2;
    const double inv = 1.0 / w->dr;
    const int nb = w->nbins, tabbed = w->ntab > 0;
    const size_t stride = (size_t)HW * (size_t)(nb + 1);
    double *hc[NACC];
    for (int c = 0; c < NACC; c++) hc[c] = h + (size_t)c * stride;
    double r2[RUN];
    int gc[RUN];
    (void)avx2;
    for (int i = i0; i < i1; i++) {
        /* (vx, Qxx, 1, 0, vy, Qxy, 0, 0) of cell i */
        const double ci[8] = {P1[4 * (size_t)i], P1[4 * (size_t)i + 1], 1.0, 0.0,
                              P2[4 * (size_t)i], P2[4 * (size_t)i + 1], 0.0, 0.0};
        const double xi = fixed ? X[i] - ox : X[i], yi = fixed ? Y[i] - oy : Y[i];
        for (int js = same ? i + 1 : j0; js < j1; js += RUN) {
            const int n = j1 - js < RUN ? j1 - js : RUN;
            const double *p1 = P1 + 4 * (size_t)js, *p2 = P2 + 4 * (size_t)js;
            if (!tabbed) { /* the plain rule, one pair at a time */
                for (int t = 0; t < n; t++) {
                    double dx = X[js + t] - xi, dy = Y[js + t] - yi;
                    if (!fixed) geom_min_image_wrapped(b, &dx, &dy);
                    double *p = hc[t & (NACC - 1)] + HW * bin_sqrt(dx * dx + dy * dy, inv, nb);
                    p[0] += ci[0] * p1[4 * t] + ci[4] * p2[4 * t];
                    p[1] += ci[1] * p1[4 * t + 1] + ci[5] * p2[4 * t + 1];
                    p[2] += 1.0;
                }
                continue;
            }
#ifdef CORR_AVX2
            if (avx2) {
                run_r2_avx2(w, b, !fixed, X + js, Y + js, xi, yi, n, r2, gc);
                add_run_avx2(hc, ci, p1, p2, tab, nxt, r2, gc, n);
                continue;
            }
#endif
            run_r2(w, b, !fixed, X + js, Y + js, xi, yi, n, r2, gc);
            add_run(hc, ci, p1, p2, tab, nxt, r2, gc, n);
        }
    }
}

static int by_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

/* The blocks B >= A that may have an image within rmax of block A, in
 * increasing order, into list (room for nblk); returns their number, or -1
 * when the reach covers the whole box (then every B >= A is a candidate).
 * A superset of those near_images accepts: the rows within ry = ceil(rmax /
 * wy) + 1 of A's (each through one vertical image n, since 2 ry + 1 < nby),
 * and in each the columns within ceil(rmax / wx) + 1 of A's column moved by
 * -n shift / wx, the x offset of that image.  So the pairs visited, and
 * their order, are those of the scan over every B >= A. */
static int near_blocks(const box_t *b, int A, int nbx, int nby, double wx, double wy,
                       double rmax, int *list)
{
    int ry = (int)ceil(rmax / wy) + 1, rx = (int)ceil(rmax / wx) + 1;
    if (2 * ry + 1 >= nby || 2 * rx + 3 >= nbx) return -1;
    int ia = A % nbx, ja = A / nbx, n = 0;
    for (int dj = -ry; dj <= ry; dj++) {
        int jj = ja + dj, img = 0;
        if (jj < 0) jj += nby, img = -1;
        else if (jj >= nby) jj -= nby, img = 1;
        double c0 = ia - img * b->shift / wx;
        int i0 = (int)floor(c0) - rx - 1, i1 = (int)ceil(c0) + rx + 1;
        for (int ii = i0; ii <= i1; ii++) {
            int B = jj * nbx + ((ii % nbx) + nbx) % nbx;
            if (B >= A) list[n++] = B;
        }
    }
    qsort(list, (size_t)n, sizeof(int), by_int);
    int u = 0;
    for (int k = 0; k < n; k++)
        if (u == 0 || list[k] != list[u - 1]) list[u++] = list[k];
    return u;
}

/* A cell takes part: its position is known (not extruded) and, with
 * need_v, its velocity too (alive in both frames of the difference). */
static inline int takes_part(int c, const double *x, const double *y, const double *vx,
                             const double *vy, int need_v)
{
    if (isnan(x[c]) || isnan(y[c])) return 0;
    return !need_v || (isfinite(vx[c]) && isfinite(vy[c]));
}

/* Per-thread scratch for the current thread count and nblk blocks.  0, or -2. */
static int ensure_scratch(corr_ws_t *w, int nblk)
{
    if (!w->scr || w->scr_threads < w->threads) {
        size_t n = (size_t)w->threads * NACC * HW * (size_t)(w->nbins + 1);
        double *s = realloc(w->scr, sizeof(double) * n);
        if (!s) return -2;
        w->scr = s;
        w->scr_threads = w->threads;
    }
    if (!w->cand || w->cand_threads < w->threads || w->cand_cap < (size_t)nblk) {
        int *c = realloc(w->cand, sizeof(int) * (size_t)w->threads * (size_t)nblk);
        if (!c) return -2;
        w->cand = c;
        w->cand_cap = (size_t)nblk;
        w->cand_threads = w->threads;
    }
    return 0;
}

/* Sort the cells that take part into blocks and fill the histograms
 * (w->tot).  The work is cut into at most NCHUNK units, runs of
 * consecutive blocks A (each with its pairs of blocks B >= A); a thread
 * takes whole units, sums a unit's pairs in its scratch in a fixed order,
 * and stores the unit's histogram; the units are then added in unit
 * order.  Nothing depends on which thread did what, so the result is the
 * same bit for bit for every thread count.  Returns 0, or -2 when out of
 * memory. */
static int accumulate(corr_ws_t *w, const box_t *b, const double *x, const double *y,
                      const double *vx, const double *vy, const double *Qxx, const double *Qxy,
                      int need_v)
{
    int N = w->N, nb = w->nbins;
    /* blocks of side ~ max(1, rmax/6); when rmax is below a quarter of the
     * box (only nearby blocks are visited), at least 2, so that a block holds
     * a few cells (at unit density) and the work per block pair stays above
     * its overhead */
    double bs = fmax(1.0, w->rmax / 6.0);
    if (w->rmax < 0.25 * fmin(b->Lx, b->Ly)) bs = fmax(bs, 2.0);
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
    if (ensure_scratch(w, nblk)) return -2;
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
        double *p1 = w->P1 + 4 * (size_t)slot, *p2 = w->P2 + 4 * (size_t)slot;
        p1[0] = vx ? vx[c] : 0.0;
        p1[1] = Qxx ? Qxx[c] : 0.0;
        p1[2] = 1.0;
        p1[3] = 0.0;
        p2[0] = vy ? vy[c] : 0.0;
        p2[1] = Qxy ? Qxy[c] : 0.0;
        p2[2] = p2[3] = 0.0;
    }
    for (int k = nblk; k > 0; k--) w->start[k] = w->start[k - 1];
    w->start[0] = 0;

    const size_t hsz = (size_t)HW * (size_t)(nb + 1);
    const int nunit = nblk < NCHUNK ? nblk : NCHUNK;
    const double r2max = w->rmax * w->rmax;
    const corr_ws_t *cw = w;
#pragma omp parallel for schedule(dynamic, 1) num_threads(w->threads)
    for (int u = 0; u < nunit; u++) {
        int tid = 0;
#ifdef _OPENMP
        tid = omp_get_thread_num();
#endif
        double *h = cw->scr + (size_t)tid * NACC * hsz;
        int *list = cw->cand + (size_t)tid * cw->cand_cap;
        memset(h, 0, sizeof(double) * NACC * hsz);
        /* blocks A of unit u: an even split of 0..nblk-1 */
        int a0 = (int)((long long)u * nblk / nunit), a1 = (int)((long long)(u + 1) * nblk / nunit);
        for (int A = a0; A < a1; A++) {
            if (cw->start[A] == cw->start[A + 1]) continue;
            double ax0 = (A % nbx) * wx, ay0 = (A / nbx) * wy;
            int nl = near_blocks(b, A, nbx, nby, wx, wy, cw->rmax, list);
            for (int l = 0; l < (nl < 0 ? nblk - A : nl); l++) {
                int B = nl < 0 ? A + l : list[l];
                if (cw->start[B] == cw->start[B + 1]) continue;
                double bx0 = (B % nbx) * wx, by0 = (B / nbx) * wy, ox[9], oy[9];
                int ni = near_images(b, ax0, ay0, ax0 + wx, ay0 + wy, bx0, by0, bx0 + wx,
                                     by0 + wy, r2max, ox, oy);
                if (ni == 0) continue;
                pairs(cw, h, b, cw->start[A], cw->start[A + 1], cw->start[B], cw->start[B + 1],
                      A == B, ni == 1, ni == 1 ? ox[0] : 0.0, ni == 1 ? oy[0] : 0.0);
            }
        }
        /* the unit's histogram: its NACC copies added in copy order */
        double *p = cw->part + (size_t)u * hsz;
        for (size_t e = 0; e < hsz; e++) {
            double s = 0.0;
            for (int c = 0; c < NACC; c++) s += h[(size_t)c * hsz + e];
            p[e] = s;
        }
    }
    for (size_t e = 0; e < hsz; e++) {
        double s = 0.0;
        for (int u = 0; u < nunit; u++) s += w->part[(size_t)u * hsz + e];
        w->tot[e] = s;
    }
    return 0;
}

/* Bin k of the histograms: sums of v.v, Q:Q/2 and the pair count. */
static void bin_sums(const corr_ws_t *w, int k, double *sv, double *sq, double *n)
{
    *sv = w->tot[HW * k];
    *sq = w->tot[HW * k + 1];
    *n = w->tot[HW * k + 2];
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
