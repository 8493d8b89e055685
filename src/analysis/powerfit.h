/* powerfit.h - fit of a power law y = A x^p to points (x_i, y_i).
 *
 * Least squares on the logarithms, ln y = ln A + p ln x, by GSL's
 * gsl_fit_linear (unweighted: every point counts the same on the log
 * scale).  The standard error of p is GSL's, sqrt(cov11), whose residual
 * variance is estimated from the scatter about the fit (sum of squared
 * residuals / (n - 2)), so it needs n >= 3 to be finite.  Points with
 * x <= 0, y <= 0 or a NaN are skipped (and not counted in n). */
#ifndef VM_POWERFIT_H
#define VM_POWERFIT_H

typedef struct {
    double p, p_se;          /* exponent and its standard error */
    double A, lnA_se;        /* prefactor and the standard error of ln A */
    double rms;              /* root mean square residual of ln y */
    int n;                   /* points used */
} powerfit_t;

/* Returns 0 on success, -1 with fewer than two usable points or when all
 * usable x are equal (fit fields NaN, n set). */
int powerfit(const double *x, const double *y, int n, powerfit_t *fit);

#endif
