/* phase.h - the five states of the P0 x alpha beta phase diagram and the
 * lines between them, located on a grid of steady-state summaries.
 *
 * A grid point carries the window means of a run: q (nematic order), v
 * (mean cell speed), T (mean edge tension) and dev (mean |dev sigma_el|).
 * It is classified by four threshold rules (phase_rules_t), in this order:
 *
 *   gas                    T < T_min                  (junctional tension vanishes)
 *   isotropic, flowing     q < q_min and v >= v_min   (not one of the paper's five
 *                                                      states: reported as such)
 *   isotropic solid        q < q_min                  (no nematic order, at rest)
 *   nematic liquid         dev < dev_frac * dev_ref   (elastic shear stress relaxed
 *                                                      well below the deep solid's)
 *   plastic nematic solid  v >= v_min                 (it flows)
 *   soft nematic solid     otherwise                  (nematic, stressed, at rest)
 *
 * dev_ref(alpha beta) is <|dev sigma_el|> of the deepest solid at the same
 * activity: the grid's lowest P0 (-0.5, the Fig. 3 tissue), where the
 * tissue holds the shear stress that sustains its nematic order; a liquid
 * is a nematic tissue whose rearrangements relax it.  (The passive tissue
 * at the same P0 is no reference: its residual stress itself vanishes as P0
 * approaches P0^G.)  The defaults (phase_rules_default)
 * and why: q_min = 0.2 (the paper's own cut for a nearly isotropic cell, its
 * Appendix D), v_min = 5e-4 (the paper's "negligible motion"), T_min = 0.01
 * (about 1% of the tension at P0 = -0.5, where T ~ 0.9; in the floppy
 * tissue T is zero up to fluctuations), dev_frac = 0.5 (half the deep
 * solid's stress: clearly relaxed).
 *
 * The lines (phase_line), each located between successive grid points that
 * have data (a point without data is stepped over) by linear interpolation
 * of the quantity that defines it:
 *
 *   IN  isotropic-nematic: per P0, the alpha beta where q first rises through q_min
 *   SP  soft-plastic: per P0, between a soft and a plastic point next to each
 *       other in alpha beta, where log10 v crosses log10 v_min
 *   L   melting P0^L: per alpha beta, between a nematic solid and a liquid
 *       point next to each other in P0 (solid first), where dev / dev_ref
 *       falls through dev_frac
 *   G   P0^G: per alpha beta, where T first falls through T_min as P0 rises
 *
 * and the triple points (phase_cross): where the L line meets the IN line
 * (isotropic solid, nematic solid and liquid) and where the G line meets the
 * IN line (isotropic solid, liquid and gas), each line taken as the polyline
 * through its points; when they do not cross, their end segments are
 * extended and the crossing is flagged as extrapolated.  An extrapolated
 * crossing outside the grid (beyond the P0 or alpha beta range of the
 * points with data) is refused: the runs say nothing about the lines there.
 *
 * Grids are rectangular: nP0 values of P0 and nab of alpha beta, both
 * increasing; a point without a run (or with NaN values) has ok = 0 and
 * never makes a crossing. */
#ifndef VM_PHASE_H
#define VM_PHASE_H

typedef enum {
    PHASE_NONE = 0,          /* no data */
    PHASE_ISO_SOLID,
    PHASE_SOFT_SOLID,
    PHASE_PLASTIC_SOLID,
    PHASE_LIQUID,
    PHASE_GAS,
    PHASE_ISO_FLOW           /* isotropic and flowing: outside the paper's diagram */
} phase_state_t;

typedef struct {
    double q_min, v_min, T_min, dev_frac;
} phase_rules_t;

typedef struct {
    double P0, ab;
    double q, v, T, dev;
    double dev_ref;          /* dev of the deepest solid at this alpha beta (NaN: unknown) */
    int ok;                  /* 1: the point has data */
} phase_point_t;

/* pt[iab * nP0 + ip] is the point (P0[ip], ab[iab]) */
typedef struct {
    int nP0, nab;
    const double *P0, *ab;
    phase_point_t *pt;
} phase_grid_t;

typedef enum { PHASE_LINE_IN = 0, PHASE_LINE_SP, PHASE_LINE_L, PHASE_LINE_G, PHASE_NLINES } phase_line_t;

typedef struct {
    double P0, ab;
} phase_xy_t;

void phase_rules_default(phase_rules_t *r);

/* The state of one point (PHASE_NONE when !ok, or when dev_ref is NaN and
 * the point is nematic with finite tension: liquid or solid undecidable). */
phase_state_t phase_classify(const phase_point_t *p, const phase_rules_t *r);

/* "iso_solid", "soft_solid", "plastic_solid", "liquid", "gas", "iso_flowing", "none" */
const char *phase_state_name(phase_state_t s);
/* "IN", "SP", "L", "G" */
const char *phase_line_name(phase_line_t l);

/* The points of line l on grid g, in grid order (by P0 for IN and SP, by
 * alpha beta for L and G), written to out[0..max-1]; returns their number. */
int phase_line(const phase_grid_t *g, const phase_rules_t *r, phase_line_t l, phase_xy_t *out, int max);

/* Crossing of the polylines a[0..na-1] and b[0..nb-1] (na, nb >= 2).
 * Returns 1 with *x set when they cross (*extrapolated = 0), or when the
 * lines through their end segments cross (*extrapolated = 1; of several such
 * crossings, the one nearest to the ends of both polylines); 0 when there is
 * no crossing (x is NaN). */
int phase_cross(const phase_xy_t *a, int na, const phase_xy_t *b, int nb, phase_xy_t *x, int *extrapolated);

/* 1 when x lies in the box spanned by the grid's points with data (ok = 1;
 * edges included), 0 otherwise (NaN is outside, and so is everything on a
 * grid without data): a row of runs not made yet widens nothing. */
int phase_grid_contains(const phase_grid_t *g, phase_xy_t x);

/* Linear interpolation: the x where the segment (x0, y0)-(x1, y1) reaches y. */
double phase_interp(double x0, double y0, double x1, double y1, double y);

#endif
