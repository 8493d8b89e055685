/* meanfield.c - Appendix A mean field; see meanfield.h for what is solved. */
#include "meanfield.h"

#include <math.h>
#include <stddef.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#define MF_SQRT2 1.41421356237309504880
#define MF_SQRT3 1.73205080756887729353
#define MF_SCAN_FACTOR 1.02

void mf_params_default(mf_params_t *p)
{
    p->Ka = 1.0;
    p->Kp = 0.1;
    p->P0 = -0.5;
    p->A0 = 1.0;
    p->m = -1.0;
    p->alpha = 0.0;
    p->beta = 0.0;
}

double mf_hex_side(double A0)
{
    return sqrt(2.0 * A0 / (3.0 * MF_SQRT3));
}

void mf_hex_geometry(double A0, double lambda_x, double lambda_y,
                     double *P, double *A, double *Sxx)
{
    double a = mf_hex_side(A0);
    double L = sqrt(lambda_x * lambda_x + 3.0 * lambda_y * lambda_y);
    if (P) *P = a * (2.0 * lambda_x + 2.0 * L);
    if (A) *A = lambda_x * lambda_y * A0;
    if (Sxx) *Sxx = lambda_x / L - 0.5;
}

double mf_q(const mf_params_t *p)
{
    double d = p->alpha * p->beta + p->m;
    return d > 0.0 ? sqrt(0.5 * d) : 0.0;
}

double mf_shear_residual(const mf_params_t *p, double q, double lambda_x)
{
    double P, Sxx;
    mf_hex_geometry(p->A0, lambda_x, 1.0 / lambda_x, &P, NULL, &Sxx);
    return p->Kp * P * (P - p->P0) / p->A0 * Sxx + p->alpha * q / MF_SQRT2;
}

typedef struct {
    const mf_params_t *p;
    double q;
} mf_fn_args_t;

static double mf_fn(double x, void *vargs)
{
    const mf_fn_args_t *args = vargs;
    return mf_shear_residual(args->p, args->q, x);
}

static int mf_params_ok(const mf_params_t *p)
{
    return isfinite(p->Ka) && isfinite(p->Kp) && isfinite(p->P0) && isfinite(p->A0) &&
           isfinite(p->m) && isfinite(p->alpha) && isfinite(p->beta) && p->A0 > 0.0 &&
           p->Kp >= 0.0;
}

/* Fill st from lambda_x (geometry and derived numbers). */
static void mf_fill(const mf_params_t *p, mf_state_t *st, double lx)
{
    double P, Sxx;
    mf_hex_geometry(p->A0, lx, 1.0 / lx, &P, NULL, &Sxx);
    st->lambda_x = lx;
    st->lambda_y = 1.0 / lx;
    st->P = P;
    st->Sxx = Sxx;
    st->s = 2.0 * fabs(Sxx);
    st->sigma_iso = p->Kp * P * (P - p->P0) / (2.0 * p->A0);
    st->residual = mf_shear_residual(p, st->q, lx);
}

/* Brent on [lo, hi], where F changes sign. */
static int mf_brent(const mf_params_t *p, double q, double lo, double hi, double *root,
                    int *iterations)
{
    mf_fn_args_t args;
    gsl_function F;
    gsl_root_fsolver *s;
    int status, iter = 0, rc = MF_ENOCONV;

    args.p = p;
    args.q = q;
    F.function = mf_fn;
    F.params = &args;
    s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return MF_EGSL;
    if (gsl_root_fsolver_set(s, &F, lo, hi) != GSL_SUCCESS) {
        gsl_root_fsolver_free(s);
        return MF_EGSL;
    }
    while (iter < MF_MAX_ITER) {
        iter++;
        status = gsl_root_fsolver_iterate(s);
        if (status != GSL_SUCCESS) {
            rc = MF_EGSL;
            break;
        }
        lo = gsl_root_fsolver_x_lower(s);
        hi = gsl_root_fsolver_x_upper(s);
        if (gsl_root_test_interval(lo, hi, 0.0, MF_XTOL_REL) == GSL_SUCCESS) {
            rc = MF_OK;
            break;
        }
    }
    *root = gsl_root_fsolver_root(s);
    *iterations = iter;
    gsl_root_fsolver_free(s);
    return rc;
}

int mf_solve(const mf_params_t *p, mf_state_t *st)
{
    gsl_error_handler_t *old;
    double target, lo, hi, flo, fhi, root = NAN;
    int rc, up;

    st->branch = MF_ISOTROPIC;
    st->q = 0.0;
    st->s = st->Sxx = st->lambda_x = st->lambda_y = st->P = NAN;
    st->sigma_iso = st->residual = NAN;
    st->iterations = 0;
    if (!mf_params_ok(p)) return MF_EINVAL;

    st->q = mf_q(p);
    st->branch = st->q > 0.0 ? MF_NEMATIC : MF_ISOTROPIC;
    target = p->alpha * st->q / MF_SQRT2;   /* F(1) */
    if (target == 0.0) {                    /* Sxx = 0 balances: the regular hexagon */
        mf_fill(p, st, 1.0);
        return MF_OK;
    }

    /* Walk outward from lambda_x = 1 to the first sign change. */
    up = target < 0.0;
    lo = 1.0;
    flo = target;
    for (;;) {
        hi = up ? lo * MF_SCAN_FACTOR : lo / MF_SCAN_FACTOR;
        if (hi > MF_LAMBDA_MAX || hi < 1.0 / MF_LAMBDA_MAX) return MF_ENOBRACKET;
        fhi = mf_shear_residual(p, st->q, hi);
        if (!isfinite(fhi)) return MF_EGSL;
        if (fhi == 0.0) {
            mf_fill(p, st, hi);
            return MF_OK;
        }
        if ((fhi > 0.0) != (flo > 0.0)) break;
        lo = hi;
        flo = fhi;
    }

    old = gsl_set_error_handler_off();
    rc = up ? mf_brent(p, st->q, lo, hi, &root, &st->iterations)
            : mf_brent(p, st->q, hi, lo, &root, &st->iterations);
    gsl_set_error_handler(old);
    if (rc != MF_OK) return rc;
    mf_fill(p, st, root);
    return MF_OK;
}

const char *mf_strerror(int code)
{
    switch (code) {
    case MF_OK: return "success";
    case MF_EINVAL: return "invalid parameters (non-finite value, A0 <= 0 or Kp < 0)";
    case MF_ENOBRACKET: return "no stretch 1/100 <= lambda_x <= 100 balances the active stress";
    case MF_ENOCONV: return "root finder did not converge";
    case MF_EGSL: return "GSL error in the root finder (non-finite residual)";
    default: return "unknown error";
    }
}
