#include "velocity.h"

#include "geom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void vel_displacement(const box_t *b, int n, const double *xa, const double *ya,
                      const double *xb, const double *yb, double *dx, double *dy)
{
    for (int i = 0; i < n; i++) {
        double ddx = xb[i] - xa[i], ddy = yb[i] - ya[i];
        geom_min_image_wrapped(b, &ddx, &ddy);
        dx[i] = ddx;
        dy[i] = ddy;
    }
}

int vel_unwrap(frames_t *f, int k0, int k1, double *ux, double *uy, char *err, int errlen)
{
    int N = f->N, rc;
    double *px = malloc(sizeof(double) * (size_t)N), *py = malloc(sizeof(double) * (size_t)N);
    double *dx = malloc(sizeof(double) * (size_t)N), *dy = malloc(sizeof(double) * (size_t)N);
    if (!px || !py || !dx || !dy) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    for (int k = k0; k <= k1; k++) {
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        double *x = ux + (size_t)(k - k0) * N, *y = uy + (size_t)(k - k0) * N;
        if (k == k0) {
            memcpy(x, f->cx, sizeof(double) * (size_t)N);
            memcpy(y, f->cy, sizeof(double) * (size_t)N);
        } else {
            vel_displacement(&f->m->box, N, px, py, f->cx, f->cy, dx, dy);
            for (int c = 0; c < N; c++) {
                x[c] = x[c - N] + dx[c];
                y[c] = y[c - N] + dy[c];
            }
        }
        memcpy(px, f->cx, sizeof(double) * (size_t)N);
        memcpy(py, f->cy, sizeof(double) * (size_t)N);
    }
    rc = AN_OK;
done:
    free(px);
    free(py);
    free(dx);
    free(dy);
    return rc;
}

int vel_origins(int k0, int k1, int L, int n_t0, int *o)
{
    int avail = k1 - L - k0 + 1;
    if (L < 1 || avail < 1 || n_t0 < 1) return 0;
    if (avail <= n_t0) {
        for (int i = 0; i < avail; i++) o[i] = k0 + i;
        return avail;
    }
    if (n_t0 == 1) {
        o[0] = k0;
        return 1;
    }
    for (int i = 0; i < n_t0; i++)
        o[i] = k0 + (int)floor((double)i * (avail - 1) / (n_t0 - 1) + 0.5);
    return n_t0;
}

void vel_mean_speed(const frames_t *f, int k0, const double *ux, const double *uy, int n,
                    const int *o, int L, double *v, double *tau_mean)
{
    int N = f->N;
    double ts = 0.0;
    for (int i = 0; i < n; i++) {
        const double *x0 = ux + (size_t)(o[i] - k0) * N, *y0 = uy + (size_t)(o[i] - k0) * N;
        const double *x1 = ux + (size_t)(o[i] + L - k0) * N, *y1 = uy + (size_t)(o[i] + L - k0) * N;
        double tau = f->time[o[i] + L] - f->time[o[i]], s = 0.0;
        for (int c = 0; c < N; c++) {
            double dx = x1[c] - x0[c], dy = y1[c] - y0[c];
            s += sqrt(dx * dx + dy * dy);
        }
        v[i] = s / N / tau;
        ts += tau;
    }
    *tau_mean = n ? ts / n : NAN;
}

vel_ws_t *vel_ws_alloc(int N)
{
    vel_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->N = N;
    w->ka = w->kb = -1;
    double **bufs[10] = {&w->cxa, &w->cya, &w->Qxxa, &w->Qxya, &w->cxb,
                         &w->cyb, &w->Qxxb, &w->Qxyb, &w->vx,  &w->vy};
    for (int i = 0; i < 10; i++) {
        *bufs[i] = malloc(sizeof(double) * (size_t)N);
        if (!*bufs[i]) {
            vel_ws_free(w);
            return NULL;
        }
    }
    return w;
}

void vel_ws_free(vel_ws_t *w)
{
    if (!w) return;
    free(w->cxa);
    free(w->cya);
    free(w->Qxxa);
    free(w->Qxya);
    free(w->cxb);
    free(w->cyb);
    free(w->Qxxb);
    free(w->Qxyb);
    free(w->vx);
    free(w->vy);
    free(w);
}

/* Copy the frame loaded in f into slot a (which = 0) or b (which = 1). */
static void keep(vel_ws_t *w, const frames_t *f, int which)
{
    size_t n = sizeof(double) * (size_t)w->N;
    if (which == 0) {
        memcpy(w->cxa, f->cx, n);
        memcpy(w->cya, f->cy, n);
        memcpy(w->Qxxa, f->Qxx, n);
        memcpy(w->Qxya, f->Qxy, n);
        w->boxa = f->m->box;
        w->ta = f->t;
        w->ka = f->k;
    } else {
        memcpy(w->cxb, f->cx, n);
        memcpy(w->cyb, f->cy, n);
        memcpy(w->Qxxb, f->Qxx, n);
        memcpy(w->Qxyb, f->Qxy, n);
        w->boxb = f->m->box;
        w->tb = f->t;
        w->kb = f->k;
    }
}

static void swap_ab(vel_ws_t *w)
{
    double *t;
#define SW(a, b) (t = a, a = b, b = t)
    SW(w->cxa, w->cxb);
    SW(w->cya, w->cyb);
    SW(w->Qxxa, w->Qxxb);
    SW(w->Qxya, w->Qxyb);
#undef SW
    box_t bt = w->boxa;
    w->boxa = w->boxb;
    w->boxb = bt;
    double tt = w->ta;
    w->ta = w->tb;
    w->tb = tt;
    int kt = w->ka;
    w->ka = w->kb;
    w->kb = kt;
}

int vel_frame(vel_ws_t *w, frames_t *f, int k, char *err, int errlen)
{
    int rc;
    if (f->F < 2) {
        snprintf(err, (size_t)errlen, "/frames: velocities need at least two frames (file has %d)",
                 f->F);
        return AN_EINPUT;
    }
    int kn = k + 1 < f->F ? k + 1 : k - 1;
    if (w->ka != k) {
        if (w->kb == k) swap_ab(w);
        else {
            if ((rc = frames_load(f, k, err, errlen))) return rc;
            keep(w, f, 0);
        }
    }
    if (w->kb != kn) {
        if ((rc = frames_load(f, kn, err, errlen))) return rc;
        keep(w, f, 1);
    }
    int N = w->N;
    if (kn > k) {
        vel_displacement(&w->boxb, N, w->cxa, w->cya, w->cxb, w->cyb, w->vx, w->vy);
    } else {
        vel_displacement(&w->boxa, N, w->cxb, w->cyb, w->cxa, w->cya, w->vx, w->vy);
    }
    double dt = fabs(w->tb - w->ta);
    for (int c = 0; c < N; c++) {
        w->vx[c] /= dt;
        w->vy[c] /= dt;
    }
    w->cx = w->cxa;
    w->cy = w->cya;
    w->Qxx = w->Qxxa;
    w->Qxy = w->Qxya;
    w->box = w->boxa;
    w->t = w->ta;
    return AN_OK;
}
