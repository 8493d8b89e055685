/* rheology.h - the stress-strain curve of a quasi-static shear run and the
 * numbers of the paper's Fig. 5(b).
 *
 * The shear protocol (Appendix C; vmsim shear_dgamma, shear_every): the
 * Lees-Edwards strain is raised by dgamma every shear_every, right after
 * the state at that time has been recorded, and the tissue relaxes until
 * the next increment.  So in a trajectory sampled every dt_s (shear_every
 * a whole multiple of dt_s) the rows of one strain value form one
 * contiguous run, and the last row of each run is the relaxed state at the
 * end of its increment, which is where the paper records <sigma_xy>.
 * rheo_increment_ends picks those rows; the curve is (gamma_n, sigma_n),
 * n = 0 the unsheared steady state.
 *
 * The numbers, from the curve alone (rheo_measure; every window in strain,
 * so they do not depend on dgamma):
 *   G0          least-squares slope of sigma against gamma over the points
 *               with 0 <= gamma <= g0_to (intercept free: the steady state
 *               may carry a residual stress), the initial shear modulus
 *   smoothed    sigma_s(gamma_n): mean of sigma over the points with
 *               |gamma_m - gamma_n| <= smooth (one-sided at the ends)
 *   sigma_max   max_n sigma_s, the peak stress; gamma_peak where it is
 *   sigma_py    mean of the raw sigma over py_from <= gamma <= py_to, the
 *               post-yield stress; sigma_py_sd their standard deviation
 *   noise       delta: the standard deviation of sigma_s over the same
 *               window (the scatter a smoothed value has on the plateau;
 *               0 when the window has fewer than 2 points)
 *   gamma_c     the first strain at which sigma_s comes within near * delta
 *               of sigma_max: the strain of the peak where the curve has
 *               one (a sharp peak: gamma_c -> gamma_peak), and the onset of
 *               the plateau where the stress rises monotonically into it
 *               (gamma_peak is then anywhere on the plateau, by noise)
 *   peak        1 when sigma_max - sigma_py > near * delta (a stress
 *               overshoot above the plateau), else 0
 *   gamma_half  the first strain at which sigma_s has risen half-way from
 *               sigma_s(0) to sigma_max: the end of the soft (stress-free)
 *               range in a soft solid, about gamma_c / 2 in a linear one
 * A tissue without rigidity (stress fluctuating about 0) still gets every
 * number; sigma_max and sigma_py are then of the order of the noise and
 * gamma_c has no meaning (peak = 0, sigma_py within noise of 0). */
#ifndef VM_RHEOLOGY_H
#define VM_RHEOLOGY_H

typedef struct {
    double g0_to;            /* G0 fit range [0, g0_to] (vmanalyze: 0.05) */
    double smooth;           /* half-width of the running mean in strain (0.025) */
    double py_from, py_to;   /* post-yield window (2.5, 3) */
    double near;             /* gamma_c: within near * noise of the max (2) */
} rheo_opts_t;

typedef struct {
    int n;                   /* points of the curve */
    double G0, G0_intercept;
    int G0_points;           /* points in the fit range (NaN G0 below 2) */
    double sigma0;           /* sigma at the first point */
    double sigma_max, gamma_peak;
    double gamma_c, gamma_half;
    int peak;
    double sigma_py, sigma_py_sd, noise;
    int py_points;           /* points in the post-yield window (NaN below 1) */
} rheo_result_t;

/* The rows that end an increment.  gamma[0..S-1] is the strain of each row
 * in time order, t[] their times; the last row of every run of equal gamma
 * is kept, except the final run when it ends before a full shear_every has
 * passed since the increment that started it (a run cut short).  The first
 * run (the state before any increment) is always kept.  Writes the row
 * indices to idx[] (room for S) and returns their number. */
int rheo_increment_ends(const double *t, const double *gamma, long S, double shear_every,
                        long *idx);

/* sigma_s of the header into out[0..n-1]; g increasing. */
void rheo_smooth(const double *g, const double *s, int n, double half_width, double *out);

/* The numbers of the header for the curve (g[i], s[i]), i < n, g
 * non-decreasing.  AN_OK, or AN_EINPUT (n < 1, a non-finite value, g
 * decreasing, bad options) with one line in err.  work: room for n doubles. */
int rheo_measure(const double *g, const double *s, int n, const rheo_opts_t *o, double *work,
                 rheo_result_t *r, char *err, int errlen);

#endif
