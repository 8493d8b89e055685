#include "stats.h"

#include <math.h>

void stats_mean_se(const double *x, int n, double *mean, double *se)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += x[i];
    double m = s / n, v = 0.0;
    for (int i = 0; i < n; i++) v += (x[i] - m) * (x[i] - m);
    *mean = m;
    *se = n > 1 ? sqrt(v / ((double)n * (n - 1))) : NAN;
}

void stats_block_mean(const double *x, int n, int nb, double *mean, double *se, int *nb_used)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += x[i];
    *mean = s / n;
    if (nb > n) nb = n;
    if (nb < 1) nb = 1;
    if (nb_used) *nb_used = nb;
    if (nb < 2) {
        *se = NAN;
        return;
    }
    double mb = 0.0, m2 = 0.0;
    /* block means, then their scatter (two passes for accuracy) */
    for (int b = 0; b < nb; b++) {
        long i0 = (long)b * n / nb, i1 = (long)(b + 1) * n / nb;
        double bs = 0.0;
        for (long i = i0; i < i1; i++) bs += x[i];
        mb += bs / (double)(i1 - i0);
    }
    mb /= nb;
    for (int b = 0; b < nb; b++) {
        long i0 = (long)b * n / nb, i1 = (long)(b + 1) * n / nb;
        double bs = 0.0;
        for (long i = i0; i < i1; i++) bs += x[i];
        double d = bs / (double)(i1 - i0) - mb;
        m2 += d * d;
    }
    *se = sqrt(m2 / ((double)nb * (nb - 1)));
}
