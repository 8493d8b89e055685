#include "box.h"
#include <math.h>

box_t box_make(double Lx, double Ly, double gamma)
{
    box_t b;
    b.Lx = Lx;
    b.Ly = Ly;
    box_set_gamma(&b, gamma);
    return b;
}

void box_set_gamma(box_t *b, double gamma)
{
    double s = gamma * b->Ly;
    b->gamma = gamma;
    /* The Lees-Edwards image is periodic in the shift with period Lx. */
    b->shift = s - b->Lx * floor(s / b->Lx + 0.5);
}

void box_min_image_far(const box_t *b, double *dx, double *dy)
{
    double ny = floor(*dy / b->Ly + 0.5);
    *dy -= ny * b->Ly;
    *dx -= ny * b->shift;
    *dx -= b->Lx * floor(*dx / b->Lx + 0.5);
}

void box_wrap_far(const box_t *b, double *x, double *y)
{
    double ny = floor(*y / b->Ly);
    *y -= ny * b->Ly;
    *x -= ny * b->shift;
    *x -= b->Lx * floor(*x / b->Lx);
    /* floor() of a tiny negative ratio can give exactly L after the
     * subtraction: keep the half-open interval. */
    if (*y >= b->Ly) *y -= b->Ly;
    if (*x >= b->Lx) *x -= b->Lx;
}

void box_shear_affine(box_t *b, double dgamma, double *x, double *y, int n)
{
    for (int i = 0; i < n; i++) x[i] += dgamma * y[i];
    box_set_gamma(b, b->gamma + dgamma);
    for (int i = 0; i < n; i++) box_wrap(b, &x[i], &y[i]);
}
