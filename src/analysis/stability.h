/* stability.h - the forward-Euler stability of a short edge (time-step study).
 *
 * The Euler step r' = r + (dt/nu) f(r) amplifies a small perturbation d by
 * I - (dt/nu) H, with H the Hessian of the energy (Eq. 1); it is unstable
 * when the largest eigenvalue of H exceeds 2 nu / dt.  An edge of length l
 * under tension T has a rotation mode (its two ends moving apart, normal to
 * it) of stiffness 2 T / l: the perimeters grow by (2d)^2 / (2 l) to second
 * order.  So edges shorter than about
 *
 *   l_c = T dt / nu
 *
 * swing instead of relaxing, with period two.  This module measures l_c on
 * a regular hexagonal tissue with one edge shortened to l (its midpoint and
 * direction kept): H by central differences of the forces (mech.h), its
 * largest eigenvalue by GSL's symmetric eigensolver, and the l at which
 * (dt/nu) lambda_max = 2 by bisection.  Passive tissue (no Q). */
#ifndef VM_STABILITY_H
#define VM_STABILITY_H

#include "mech.h"

typedef struct {
    double l_c;        /* measured critical edge length */
    double tension;    /* T = Kp (P_c + P_d - 2 P0) of the short edge at l = l_c */
    double estimate;   /* T dt / nu */
    double lambda_rot; /* 2 T / l_c, the rotation-mode stiffness the estimate uses */
} stab_result_t;

/* Largest eigenvalue of the energy's Hessian for the hexagonal tissue of
 * ncol x nrow cells of area A0 (voronoi_hexagonal) with edge 0 of cell 0
 * shortened to length l; *tension gets that edge's tension.  0, or -1
 * with err. */
int stab_lambda_max(const mech_params_t *p, int ncol, int nrow, double l, double *lambda,
                    double *tension, char *err, int errlen);

/* The critical length for step dt and friction nu (bisection on l in
 * [1e-4, 0.5] to a relative 1e-6).  0, or -1 with err (also when the
 * tissue is stable or unstable over the whole bracket). */
int stab_critical_length(const mech_params_t *p, double dt, double nu, stab_result_t *r,
                         char *err, int errlen);

#endif
