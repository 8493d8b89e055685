/* powerfit.c - power-law fit on logarithms with GSL (contract in powerfit.h). */
#include "powerfit.h"

#include <gsl/gsl_fit.h>
#include <math.h>
#include <stdlib.h>

int powerfit(const double *x, const double *y, int n, powerfit_t *fit)
{
    double *lx, *ly, c0, c1, cov00, cov01, cov11, sumsq;
    int i, m = 0, distinct = 0;
    fit->p = fit->p_se = fit->A = fit->lnA_se = fit->rms = NAN;
    fit->n = 0;
    lx = malloc(2 * (size_t)(n > 0 ? n : 1) * sizeof *lx);
    if (!lx) return -1;
    ly = lx + (n > 0 ? n : 1);
    for (i = 0; i < n; i++) {
        if (!(x[i] > 0) || !(y[i] > 0) || isinf(x[i]) || isinf(y[i])) continue;
        lx[m] = log(x[i]);
        ly[m] = log(y[i]);
        if (m > 0 && lx[m] != lx[0]) distinct = 1;
        m++;
    }
    fit->n = m;
    if (m < 2 || !distinct) {
        free(lx);
        return -1;
    }
    gsl_fit_linear(lx, 1, ly, 1, (size_t)m, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    (void)cov01;
    fit->p = c1;
    fit->A = exp(c0);
    fit->rms = sqrt(sumsq / m);
    /* with two points the line is exact and GSL's variance is 0/0 */
    fit->p_se = m > 2 ? sqrt(cov11) : NAN;
    fit->lnA_se = m > 2 ? sqrt(cov00) : NAN;
    free(lx);
    return 0;
}
