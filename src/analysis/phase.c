/* phase.c - states and lines of the phase diagram (contract in phase.h). */
#include "phase.h"

#include "thresholds.h"

#include <math.h>

void phase_rules_default(phase_rules_t *r)
{
    r->q_min = VM_Q_MIN;
    r->v_min = VM_V_MIN;
    r->T_min = VM_T_MIN;
    r->dev_frac = VM_DEV_FRAC;
}

phase_state_t phase_classify(const phase_point_t *p, const phase_rules_t *r)
{
    if (!p->ok || isnan(p->q) || isnan(p->v) || isnan(p->T) || isnan(p->dev)) return PHASE_NONE;
    if (p->T < r->T_min) return PHASE_GAS;
    if (p->q < r->q_min) return p->v >= r->v_min ? PHASE_ISO_FLOW : PHASE_ISO_SOLID;
    if (isnan(p->dev_ref)) return PHASE_NONE;
    if (p->dev < r->dev_frac * p->dev_ref) return PHASE_LIQUID;
    return p->v >= r->v_min ? PHASE_PLASTIC_SOLID : PHASE_SOFT_SOLID;
}

const char *phase_state_name(phase_state_t s)
{
    switch (s) {
    case PHASE_ISO_SOLID: return "iso_solid";
    case PHASE_SOFT_SOLID: return "soft_solid";
    case PHASE_PLASTIC_SOLID: return "plastic_solid";
    case PHASE_LIQUID: return "liquid";
    case PHASE_GAS: return "gas";
    case PHASE_ISO_FLOW: return "iso_flowing";
    case PHASE_NONE: break;
    }
    return "none";
}

const char *phase_line_name(phase_line_t l)
{
    static const char *const names[PHASE_NLINES] = {"IN", "SP", "L", "G"};
    return (l >= 0 && l < PHASE_NLINES) ? names[l] : "?";
}

double phase_interp(double x0, double y0, double x1, double y1, double y)
{
    if (y1 == y0) return 0.5 * (x0 + x1);
    return x0 + (y - y0) * (x1 - x0) / (y1 - y0);
}

static const phase_point_t *at(const phase_grid_t *g, int ip, int iab)
{
    return &g->pt[iab * g->nP0 + ip];
}

/* v on a log scale; a tissue at rest may have v = 0 */
static double log_speed(double v)
{
    return log10(v > 1e-30 ? v : 1e-30);
}

static int is_nematic_solid(phase_state_t s)
{
    return s == PHASE_SOFT_SOLID || s == PHASE_PLASTIC_SOLID;
}

/* the crossing between two neighbouring points a (lower) and b (upper) of
 * line l, along the axis x (ab for IN and SP, P0 for L and G); 1 if found */
static int crossing(phase_line_t l, const phase_rules_t *r, const phase_point_t *a, const phase_point_t *b,
                    double xa, double xb, double *x)
{
    phase_state_t sa, sb;
    if (!a->ok || !b->ok) return 0;
    sa = phase_classify(a, r);
    sb = phase_classify(b, r);
    switch (l) {
    case PHASE_LINE_IN:
        if (isnan(a->q) || isnan(b->q) || !(a->q < r->q_min && b->q >= r->q_min)) return 0;
        *x = phase_interp(xa, a->q, xb, b->q, r->q_min);
        return 1;
    case PHASE_LINE_SP:
        if (!(sa == PHASE_SOFT_SOLID && sb == PHASE_PLASTIC_SOLID)) return 0;
        *x = phase_interp(xa, log_speed(a->v), xb, log_speed(b->v), log10(r->v_min));
        return 1;
    case PHASE_LINE_L:
        if (!(is_nematic_solid(sa) && sb == PHASE_LIQUID)) return 0;
        *x = phase_interp(xa, a->dev / a->dev_ref, xb, b->dev / b->dev_ref, r->dev_frac);
        return 1;
    case PHASE_LINE_G:
        if (isnan(a->T) || isnan(b->T) || !(a->T >= r->T_min && b->T < r->T_min)) return 0;
        *x = phase_interp(xa, a->T, xb, b->T, r->T_min);
        return 1;
    case PHASE_NLINES: break;
    }
    return 0;
}

int phase_line(const phase_grid_t *g, const phase_rules_t *r, phase_line_t l, phase_xy_t *out, int max)
{
    int n = 0, i, j, prev;
    double x;
    if (l == PHASE_LINE_IN || l == PHASE_LINE_SP) {
        /* along alpha beta, one crossing per P0, between successive points with data */
        for (i = 0; i < g->nP0; i++)
            for (j = 0, prev = -1; j < g->nab; j++) {
                if (!at(g, i, j)->ok) continue;
                if (prev >= 0 && crossing(l, r, at(g, i, prev), at(g, i, j), g->ab[prev], g->ab[j], &x)) {
                    if (n < max) {
                        out[n].P0 = g->P0[i];
                        out[n].ab = x;
                    }
                    n++;
                    break;
                }
                prev = j;
            }
    } else {
        /* along P0, one crossing per alpha beta */
        for (j = 0; j < g->nab; j++)
            for (i = 0, prev = -1; i < g->nP0; i++) {
                if (!at(g, i, j)->ok) continue;
                if (prev >= 0 && crossing(l, r, at(g, prev, j), at(g, i, j), g->P0[prev], g->P0[i], &x)) {
                    if (n < max) {
                        out[n].P0 = x;
                        out[n].ab = g->ab[j];
                    }
                    n++;
                    break;
                }
                prev = i;
            }
    }
    return n < max ? n : max;
}

/* how far outside [0, 1] the parameter t lies, in units of the segment */
static double overshoot(double t)
{
    return t < 0 ? -t : t > 1 ? t - 1 : 0;
}

int phase_grid_contains(const phase_grid_t *g, phase_xy_t x)
{
    int ip, ia, any = 0;
    double p0 = HUGE_VAL, p1 = -HUGE_VAL, a0 = HUGE_VAL, a1 = -HUGE_VAL;
    for (ia = 0; ia < g->nab; ia++)
        for (ip = 0; ip < g->nP0; ip++) {
            if (!g->pt[ia * g->nP0 + ip].ok) continue;
            any = 1;
            if (g->P0[ip] < p0) p0 = g->P0[ip];
            if (g->P0[ip] > p1) p1 = g->P0[ip];
            if (g->ab[ia] < a0) a0 = g->ab[ia];
            if (g->ab[ia] > a1) a1 = g->ab[ia];
        }
    return any && x.P0 >= p0 && x.P0 <= p1 && x.ab >= a0 && x.ab <= a1;
}

int phase_cross(const phase_xy_t *a, int na, const phase_xy_t *b, int nb, phase_xy_t *x, int *extrapolated)
{
    int i, j, found = 0;
    double best = HUGE_VAL;
    x->P0 = x->ab = NAN;
    *extrapolated = 0;
    if (na < 2 || nb < 2) return 0;
    for (i = 0; i + 1 < na; i++)
        for (j = 0; j + 1 < nb; j++) {
            double dax = a[i + 1].P0 - a[i].P0, day = a[i + 1].ab - a[i].ab;
            double dbx = b[j + 1].P0 - b[j].P0, dby = b[j + 1].ab - b[j].ab;
            double ex = b[j].P0 - a[i].P0, ey = b[j].ab - a[i].ab;
            double det = dax * (-dby) - day * (-dbx);
            double t, u, cost;
            if (det == 0) continue;   /* parallel segments */
            t = (ex * (-dby) - ey * (-dbx)) / det;
            u = (dax * ey - day * ex) / det;
            /* only the end segments may be extended, and only outward */
            if ((t < 0 && i > 0) || (t > 1 && i + 2 < na)) continue;
            if ((u < 0 && j > 0) || (u > 1 && j + 2 < nb)) continue;
            cost = overshoot(t) * hypot(dax, day) + overshoot(u) * hypot(dbx, dby);
            if (cost < best) {
                best = cost;
                x->P0 = a[i].P0 + t * dax;
                x->ab = a[i].ab + t * day;
                found = 1;
            }
        }
    if (found) *extrapolated = best > 0;
    return found;
}
