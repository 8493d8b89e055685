/* stats.h - means and standard errors of correlated time series.
 *
 * Successive frames of a run are correlated, so the naive standard error
 * sigma/sqrt(n) of a window mean is too small.  stats_block_mean cuts the
 * n samples into nb contiguous blocks of (nearly) equal length (block b
 * holds samples [b n / nb, (b + 1) n / nb)), and estimates the standard
 * error of the mean from the scatter of the block means m_b:
 *
 *     se = sqrt( sum_b (m_b - <m>)^2 / (nb (nb - 1)) ).
 *
 * This is honest when each block is longer than the correlation time; the
 * caller chooses nb (vmanalyze: blocks=10).  With fewer samples than
 * blocks every sample is its own block; with one block se is NaN. */
#ifndef VM_STATS_H
#define VM_STATS_H

/* Mean of x[0..n-1] (n >= 1) and its block standard error; *nb_used (may
 * be NULL) receives the number of blocks actually used. */
void stats_block_mean(const double *x, int n, int nb, double *mean, double *se, int *nb_used);

/* Mean and standard error sigma/sqrt(n) of independent samples (n >= 1;
 * se is NaN for n = 1). */
void stats_mean_se(const double *x, int n, double *mean, double *se);

#endif
