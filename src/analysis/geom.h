/* geom.h - small geometric helpers for the analysis hot loops.
 *
 * geom_min_image_wrapped(b, &dx, &dy): minimum image of the displacement
 * between two points that are both wrapped into the box (so |dx| < Lx,
 * |dy| < Ly).  Same convention as box_min_image_far (y first, carrying
 * the Lees-Edwards shift, then x), without floor(), so that pair loops
 * stay branch-free; tests/unit/test_analysis_geom.c checks the two agree. */
#ifndef VM_GEOM_H
#define VM_GEOM_H

#include "box.h"

static inline void geom_min_image_wrapped(const box_t *b, double *dx, double *dy)
{
    double hy = 0.5 * b->Ly, hx = 0.5 * b->Lx;
    double ny = (double)((*dy > hy) - (*dy < -hy));
    *dy -= ny * b->Ly;
    *dx -= ny * b->shift;
    /* |shift| <= Lx/2, so now |dx| < 1.5 Lx and one period is enough */
    double nx = (double)((*dx > hx) - (*dx < -hx));
    *dx -= nx * b->Lx;
}

#endif
