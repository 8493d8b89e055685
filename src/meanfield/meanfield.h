/* meanfield.h - the mean-field ground state of Appendix A (Fig. 2c,d).
 *
 * The tissue is a lattice of identical regular hexagons, each with two edges
 * along x ("flat top"), side a fixed by the area (3 sqrt3 / 2) a^2 = A0.  The
 * lattice is stretched affinely, (x, y) -> (lambda_x x, lambda_y y), and every
 * cell carries the same nematic tensor Q = q/sqrt2 diag(1, -1), so that
 * q = |Q| = sqrt(Tr Q^2) and q > 0 means Q points along x.
 *
 * Geometry of the stretched hexagon (L = sqrt(lambda_x^2 + 3 lambda_y^2)):
 *
 *   A    = lambda_x lambda_y A0
 *   P    = a (2 lambda_x + 2 L)          two edges of length a lambda_x, four of a L / 2
 *   S    = Sxx diag(1, -1),  Sxx = lambda_x / L - 1/2        (shape tensor, Eq. 8)
 *   s    = sqrt(2 Tr S^2) = 2 |Sxx|
 *
 * Every edge has tension T = 2 Kp (P - P0), so the total stress of a cell
 * (elastic, Eq. 6, plus active alpha Q) is
 *
 *   sigma = [Ka (A - A0) + Kp P (P - P0) / (2A)] I  +  Kp P (P - P0) / A * S  +  alpha Q.
 *
 * WHAT IS SOLVED.  The paper asks for sigma = 0 together with dQ/dt = 0.
 * Taken literally this has no isotropic solution at P0 = -0.5: with P0 below
 * the hexagon's perimeter every edge is under tension, the isotropic part
 * Kp P (P - P0)/(2A) > 0 can only be cancelled by A < A0, and a free tissue
 * with these tensions shrinks (the isotropic equation has no root with A > 0
 * for Ka = 1, Kp = 0.1, P0 = -0.5).  The simulations do not see this because
 * the periodic box fixes the mean cell area.  We therefore do what the box
 * does: hold the area at A0,
 *
 *   lambda_y = 1 / lambda_x,          A = A0,
 *
 * (the box carries the isotropic stress sigma_iso = Kp P (P - P0) / (2 A0))
 * and impose the two remaining conditions:
 *
 *   (i)  deviatoric stress vanishes:   Kp P (P - P0) / A0 * Sxx + alpha q / sqrt2 = 0
 *   (ii) dQ/dt = 0 (Eq. A3):           (m - 2 q^2) q / sqrt2 - beta Kp P (P - P0) / A0 * Sxx = 0
 *
 * Substituting (i) into (ii): q [m - 2 q^2 + alpha beta] = 0, so either
 *
 *   nematic branch:    2 q^2 = alpha beta + m          (exists when alpha beta + m > 0)
 *   isotropic branch:  q = 0, Sxx = 0, lambda_x = 1, s = 0.
 *
 * The nematic branch is the stable one where it exists (the pitchfork of
 * Fig. 2c at alpha beta = -m); mf_solve returns it there and the isotropic
 * branch elsewhere.  With q known, (i) is one equation for lambda_x; it is
 * solved with GSL's Brent bracketing root finder.  Ka does not enter (A = A0);
 * it is kept in the parameters for the record.
 *
 * Which root.  The residual F(lambda_x) = Kp P (P - P0)/A0 Sxx + alpha q/sqrt2
 * equals alpha q / sqrt2 at lambda_x = 1.  If alpha q < 0 (extensile activity
 * along x, the paper's alpha = beta < 0) the cell must lengthen along x and
 * the root is searched on lambda_x > 1; if alpha q > 0 on lambda_x < 1.  The
 * search walks outward from 1 in steps of a factor 1.02 and returns the first
 * sign change, i.e. the smallest stretch that balances the active stress.
 * For P0 < P_hex = 6 a (= 3.72 at A0 = 1) P rises with |ln lambda_x|, P - P0 > 0,
 * F is monotonic on each side and the root is unique.
 *
 * Errors are returned as codes (MF_E*), never by exiting; the GSL error
 * handler is switched off during the solve and restored afterwards (so
 * mf_solve is not thread-safe).  mf_strerror names a code. */
#ifndef VM_MEANFIELD_H
#define VM_MEANFIELD_H

typedef struct {
    double Ka, Kp, P0, A0;   /* mechanics (Eq. 1); Ka does not enter, A = A0 */
    double m, alpha, beta;   /* nematic dynamics (Eq. 5) and activity (Eq. 4) */
} mf_params_t;

typedef enum { MF_ISOTROPIC = 0, MF_NEMATIC = 1 } mf_branch_t;

typedef struct {
    mf_branch_t branch;
    double q;          /* |Q|, >= 0 */
    double s;          /* 2 |Sxx| */
    double Sxx;        /* signed: > 0 elongated along x */
    double lambda_x, lambda_y;
    double P;          /* cell perimeter */
    double sigma_iso;  /* isotropic total stress carried by the box: Kp P (P - P0) / (2 A0) */
    double residual;   /* F(lambda_x) at the returned root */
    int iterations;    /* Brent iterations (0 when no solve was needed) */
} mf_state_t;

enum {
    MF_OK = 0,
    MF_EINVAL = 1,     /* a parameter is not finite, A0 <= 0 or Kp < 0 */
    MF_ENOBRACKET = 2, /* no sign change of F for lambda_x in [1/MF_LAMBDA_MAX, MF_LAMBDA_MAX] */
    MF_ENOCONV = 3,    /* Brent did not reach the tolerance in MF_MAX_ITER iterations */
    MF_EGSL = 4        /* GSL reported an error (e.g. a non-finite function value) */
};

#define MF_LAMBDA_MAX 100.0
#define MF_MAX_ITER 200
#define MF_XTOL_REL 1e-14   /* relative tolerance on lambda_x */

/* Defaults used by the paper: Ka = 1, Kp = 0.1, P0 = -0.5, A0 = 1, m = -1,
 * alpha = beta = 0. */
void mf_params_default(mf_params_t *p);

/* Side of the regular hexagon of area A0: a = sqrt(2 A0 / (3 sqrt3)). */
double mf_hex_side(double A0);

/* Perimeter, area and Sxx of the hexagon of area A0 stretched by
 * (lambda_x, lambda_y); any of the outputs may be NULL. */
void mf_hex_geometry(double A0, double lambda_x, double lambda_y,
                     double *P, double *A, double *Sxx);

/* q of the stable branch: sqrt((alpha beta + m) / 2) if alpha beta + m > 0, else 0. */
double mf_q(const mf_params_t *p);

/* F(lambda_x) = Kp P (P - P0) / A0 * Sxx + alpha q / sqrt2 at lambda_y = 1/lambda_x:
 * the xx component of the deviatoric total stress. */
double mf_shear_residual(const mf_params_t *p, double q, double lambda_x);

/* Solve for the ground state (see above).  Returns MF_OK and fills st, or an
 * error code (st then holds q and the branch, lambda_x = s = NaN). */
int mf_solve(const mf_params_t *p, mf_state_t *st);

/* A one-line description of an error code. */
const char *mf_strerror(int code);

#endif
