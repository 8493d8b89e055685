/* rheology.c - see rheology.h. */
#include "rheology.h"

#include "anerr.h"

#include <math.h>
#include <stdio.h>

/* strains accumulate rounding (300 x 0.01 = 3.000000000000002): window
 * edges are taken with this relative slack */
static double slack(double edge) { return 1e-9 * (fabs(edge) + 1.0); }
static int in_window(double g, double lo, double hi)
{
    return g >= lo - slack(lo) && g <= hi + slack(hi);
}

int rheo_increment_ends(const double *t, const double *gamma, long S, double shear_every,
                        long *idx)
{
    int n = 0;
    long prev_end = -1;  /* last row of the previous run */
    for (long i = 0; i < S; i++) {
        if (i + 1 < S && gamma[i + 1] == gamma[i]) continue;
        /* row i ends a run of equal strain */
        int last = i + 1 == S;
        if (last && prev_end >= 0 &&
            t[i] - t[prev_end] < shear_every - 1e-9 * (fabs(t[i]) + shear_every))
            break;  /* the final increment was cut short */
        idx[n++] = i;
        prev_end = i;
    }
    return n;
}

void rheo_smooth(const double *g, const double *s, int n, double half_width, double *out)
{
    int lo = 0, hi = 0;  /* the window [lo, hi) slides with i (g increasing) */
    for (int i = 0; i < n; i++) {
        while (lo < i && g[lo] < g[i] - half_width - slack(half_width)) lo++;
        if (hi < i + 1) hi = i + 1;
        while (hi < n && g[hi] <= g[i] + half_width + slack(half_width)) hi++;
        double sum = 0.0;
        for (int j = lo; j < hi; j++) sum += s[j];
        out[i] = sum / (hi - lo);
    }
}

/* least-squares line through the points with g in [lo, hi] */
static int fit_line(const double *g, const double *s, int n, double lo, double hi, double *slope,
                    double *icpt)
{
    double sg = 0, ss = 0, m = 0;
    for (int i = 0; i < n; i++)
        if (in_window(g[i], lo, hi)) {
            sg += g[i];
            ss += s[i];
            m++;
        }
    *slope = *icpt = NAN;
    if (m < 2) return (int)m;
    double gm = sg / m, sm = ss / m, sxx = 0, sxy = 0;
    for (int i = 0; i < n; i++)
        if (in_window(g[i], lo, hi)) {
            sxx += (g[i] - gm) * (g[i] - gm);
            sxy += (g[i] - gm) * (s[i] - sm);
        }
    if (sxx > 0) {
        *slope = sxy / sxx;
        *icpt = sm - *slope * gm;
    }
    return (int)m;
}

/* mean and standard deviation of x over the points with g in [lo, hi] */
static int window_mean_sd(const double *g, const double *x, int n, double lo, double hi,
                          double *mean, double *sd)
{
    double sum = 0;
    int m = 0;
    for (int i = 0; i < n; i++)
        if (in_window(g[i], lo, hi)) {
            sum += x[i];
            m++;
        }
    *mean = m ? sum / m : NAN;
    *sd = NAN;
    if (m < 2) return m;
    double v = 0;
    for (int i = 0; i < n; i++)
        if (in_window(g[i], lo, hi)) v += (x[i] - *mean) * (x[i] - *mean);
    *sd = sqrt(v / (m - 1));
    return m;
}

int rheo_measure(const double *g, const double *s, int n, const rheo_opts_t *o, double *work,
                 rheo_result_t *r, char *err, int errlen)
{
    if (n < 1) {
        snprintf(err, (size_t)errlen, "the curve has no points (not a shear run?)");
        return AN_EINPUT;
    }
    if (!(o->g0_to > 0) || !(o->smooth >= 0) || !(o->py_to > o->py_from) || !(o->near >= 0)) {
        snprintf(err, (size_t)errlen,
                 "options: need g0_to > 0, smooth >= 0, py_to > py_from, near >= 0");
        return AN_EINPUT;
    }
    for (int i = 0; i < n; i++) {
        if (!isfinite(g[i]) || !isfinite(s[i])) {
            snprintf(err, (size_t)errlen, "point %d of the curve is not finite", i);
            return AN_EINPUT;
        }
        if (i > 0 && g[i] < g[i - 1]) {
            snprintf(err, (size_t)errlen, "the strain decreases at point %d", i);
            return AN_EINPUT;
        }
    }
    r->n = n;
    r->sigma0 = s[0];
    r->G0_points = fit_line(g, s, n, 0.0, o->g0_to, &r->G0, &r->G0_intercept);

    rheo_smooth(g, s, n, o->smooth, work);
    int imax = 0;
    for (int i = 1; i < n; i++)
        if (work[i] > work[imax]) imax = i;
    r->sigma_max = work[imax];
    r->gamma_peak = g[imax];

    double unused;
    r->py_points = window_mean_sd(g, s, n, o->py_from, o->py_to, &r->sigma_py, &r->sigma_py_sd);
    window_mean_sd(g, work, n, o->py_from, o->py_to, &unused, &r->noise);
    if (!isfinite(r->noise)) r->noise = 0.0;

    double level = r->sigma_max - o->near * r->noise;
    int ic = imax;
    for (int i = 0; i <= imax; i++)
        if (work[i] >= level) {
            ic = i;
            break;
        }
    r->gamma_c = g[ic];
    r->peak = r->py_points > 0 && r->sigma_max - r->sigma_py > o->near * r->noise;

    double half = work[0] + 0.5 * (r->sigma_max - work[0]);
    int ih = imax;
    for (int i = 0; i <= imax; i++)
        if (work[i] >= half) {
            ih = i;
            break;
        }
    r->gamma_half = g[ih];
    return AN_OK;
}
