/* box.h - the periodic simulation box with a Lees-Edwards strain.
 *
 * The box is [0, Lx) x [0, Ly).  Crossing the top boundary (y -> y - Ly)
 * shifts x by -gamma*Ly, so the image of a point r across the top is
 * r + (gamma*Ly, Ly).  With gamma = 0 this is the ordinary torus.
 *
 * Every geometric quantity of the tissue is computed from minimum-image
 * edge vectors, so vertex positions may be stored wrapped; an edge must
 * be shorter than half the box for its minimum image to be itself. */
#ifndef VM_BOX_H
#define VM_BOX_H

typedef struct {
    double Lx, Ly;   /* side lengths */
    double gamma;    /* Lees-Edwards strain (total, as applied) */
    double shift;    /* gamma*Ly reduced into [-Lx/2, Lx/2): the x offset of
                        the top image; derived, set by box_set */
} box_t;

/* A box of sides Lx, Ly at strain gamma. */
box_t box_make(double Lx, double Ly, double gamma);
/* Change the strain, keeping shift consistent. */
void box_set_gamma(box_t *b, double gamma);

/* Minimum image of the displacement (dx, dy), in place. */
static inline void box_min_image(const box_t *b, double *dx, double *dy)
{
    /* Edges are short, so one conditional shift per axis is enough in the
     * hot path; box_min_image_far handles arbitrary displacements. */
    if (*dy > 0.5 * b->Ly) { *dy -= b->Ly; *dx -= b->shift; }
    else if (*dy < -0.5 * b->Ly) { *dy += b->Ly; *dx += b->shift; }
    if (*dx > 0.5 * b->Lx) *dx -= b->Lx;
    else if (*dx < -0.5 * b->Lx) *dx += b->Lx;
}

/* Minimum image for a displacement of any size (a few box lengths). */
void box_min_image_far(const box_t *b, double *dx, double *dy);

/* The same for the displacement between two points wrapped into the box
 * (|dx| < Lx, |dy| < Ly), at the cost of box_min_image: one conditional
 * shift per axis, box_min_image_far's rule only where a sheared box's y
 * crossing pushed dx beyond 1.5 Lx.  It gives box_min_image_far's vector
 * bit for bit wherever that vector is not within rounding of half the box
 * in a component; where the two differ, both are about half a box long
 * (so a search within a radius below a third of the box finds the same
 * points with either). */
static inline void box_min_image_near(const box_t *b, double *dx, double *dy)
{
    if (*dy > 0.5 * b->Ly) { *dy -= b->Ly; *dx -= b->shift; }
    else if (*dy < -0.5 * b->Ly) { *dy += b->Ly; *dx += b->shift; }
    if (*dx > 1.5 * b->Lx || *dx < -1.5 * b->Lx) box_min_image_far(b, dx, dy);
    else if (*dx > 0.5 * b->Lx) *dx -= b->Lx;
    else if (*dx < -0.5 * b->Lx) *dx += b->Lx;
}

/* Map a point into [0,Lx) x [0,Ly), crossing the y boundary with the
 * Lees-Edwards shift.  Works for any distance outside the box. */
void box_wrap_far(const box_t *b, double *x, double *y);
static inline void box_wrap(const box_t *b, double *x, double *y)
{
    /* nearly every vertex stays inside during a step */
    if (*x >= 0.0 && *x < b->Lx && *y >= 0.0 && *y < b->Ly) return;
    box_wrap_far(b, x, y);
}

/* Affine simple shear by dgamma of a set of wrapped points: x += dgamma*y,
 * gamma += dgamma, then re-wrap.  Preserves every minimum-image edge
 * vector up to the affine map (x, y) -> (x + dgamma*y, y). */
void box_shear_affine(box_t *b, double dgamma, double *x, double *y, int n);

#endif
