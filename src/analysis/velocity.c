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
        if (isnan(ddx) || isnan(ddy)) {  /* extruded at a or at b */
            dx[i] = dy[i] = NAN;
            continue;
        }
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

int vel_lag_frames(const frames_t *f, int k0, int k1, int has_tau, double tau, int *L, char *err,
                   int errlen)
{
    if (k1 <= k0) {
        snprintf(err, (size_t)errlen, "from: the window holds one frame; a lag needs two");
        return AN_EINPUT;
    }
    double step = (f->time[k1] - f->time[k0]) / (k1 - k0);
    if (!has_tau) {
        *L = 1;
        return AN_OK;
    }
    double l = tau / step;
    long Ll = (long)floor(l + 0.5);
    if (Ll < 1 || fabs(l - (double)Ll) > 0.01) {
        snprintf(err, (size_t)errlen, "tau: %g is not a whole number of frame intervals (%g)",
                 tau, step);
        return AN_EINPUT;
    }
    if (Ll > k1 - k0) {
        snprintf(err, (size_t)errlen, "tau: %g is longer than the window (%g)", tau,
                 f->time[k1] - f->time[k0]);
        return AN_EINPUT;
    }
    *L = (int)Ll;
    return AN_OK;
}

int vel_window_lag(const frames_t *f, int k0, int k1, int has_tau, double tau, int *L,
                   char *err, int errlen)
{
    if (f->vel_saved) {
        *L = 0;
        return AN_OK;
    }
    return vel_lag_frames(f, k0, k1, has_tau, tau, L, err, errlen);
}

int vel_origins(int k0, int k1, int L, int n_t0, int *o)
{
    int avail = k1 - L - k0 + 1;
    if (L < 0 || avail < 1 || n_t0 < 1) return 0;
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

int vel_mean_speed(frames_t *f, int n, const int *o, int L, double *v, double *tau_mean,
                   char *err, int errlen)
{
    return vel_mean_speed_cells(f, n, o, L, v, NULL, tau_mean, err, errlen);
}

int vel_mean_speed_cells(frames_t *f, int n, const int *o, int L, double *v, int *cells,
                         double *tau_mean, char *err, int errlen)
{
    int N = f->N, rc = AN_OK;
    *tau_mean = NAN;
    if (n < 1) return AN_OK;
    if (L == 0) {  /* saved velocities: the instantaneous speed at each origin */
        if (!f->vel_saved) {
            snprintf(err, (size_t)errlen, "tau: a lag of 0 needs saved velocities");
            return AN_EINPUT;
        }
        for (int i = 0; i < n; i++) {
            if ((rc = frames_load(f, o[i], err, errlen))) return rc;
            double sum = 0.0;
            int used = 0;
            for (int c = 0; c < N; c++) {
                double s = sqrt(f->vx[c] * f->vx[c] + f->vy[c] * f->vy[c]);
                if (isnan(s)) continue;  /* extruded */
                sum += s;
                used++;
            }
            v[i] = used ? sum / used : NAN;
            if (cells) cells[i] = used;
        }
        *tau_mean = 0.0;
        return AN_OK;
    }
    int slots = n < L + 1 ? n : L + 1;
    /* unwrapped positions now (ux, uy), the previous wrapped centroids, and
     * one snapshot of (ux, uy) per active origin: origin i in slot i % slots
     * (origin i + slots starts after origin i has ended) */
    size_t nb = sizeof(double) * (size_t)N;
    double *ux = malloc(nb), *uy = malloc(nb), *px = malloc(nb), *py = malloc(nb);
    double *dx = malloc(nb), *dy = malloc(nb);
    double *sx = malloc(nb * (size_t)slots), *sy = malloc(nb * (size_t)slots);
    if (!ux || !uy || !px || !py || !dx || !dy || !sx || !sy) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    int next = 0, first_open = 0;   /* next origin to open, oldest still open */
    double ts = 0.0;
    for (int k = o[0]; k <= o[n - 1] + L; k++) {
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        if (k == o[0]) {
            memcpy(ux, f->cx, nb);
            memcpy(uy, f->cy, nb);
        } else {
            vel_displacement(&f->m->box, N, px, py, f->cx, f->cy, dx, dy);
            for (int c = 0; c < N; c++) {
                ux[c] += dx[c];
                uy[c] += dy[c];
            }
        }
        memcpy(px, f->cx, nb);
        memcpy(py, f->cy, nb);
        if (next < n && o[next] == k) {
            memcpy(sx + (size_t)(next % slots) * N, ux, nb);
            memcpy(sy + (size_t)(next % slots) * N, uy, nb);
            next++;
        }
        while (first_open < next && o[first_open] + L == k) {
            const double *x0 = sx + (size_t)(first_open % slots) * N;
            const double *y0 = sy + (size_t)(first_open % slots) * N;
            double tau = f->time[k] - f->time[o[first_open]], sum = 0.0;
            int used = 0;
            for (int c = 0; c < N; c++) {
                double ex = ux[c] - x0[c], ey = uy[c] - y0[c];
                /* NaN: extruded at the origin or since */
                if (isnan(ex) || isnan(ey)) continue;
                sum += sqrt(ex * ex + ey * ey);
                used++;
            }
            v[first_open] = used ? sum / used / tau : NAN;
            if (cells) cells[first_open] = used;
            ts += tau;
            first_open++;
        }
    }
    *tau_mean = ts / n;
done:
    free(ux);
    free(uy);
    free(px);
    free(py);
    free(dx);
    free(dy);
    free(sx);
    free(sy);
    return rc;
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

/* The workspace's public view (cx, cy, Q, box, t) is frame a. */
static void show_frame_a(vel_ws_t *w)
{
    w->cx = w->cxa;
    w->cy = w->cya;
    w->Qxx = w->Qxxa;
    w->Qxy = w->Qxya;
    w->box = w->boxa;
    w->t = w->ta;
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
    if (f->vel_saved) {  /* the file's own dR_J/dt at frame k */
        if ((rc = frames_load(f, k, err, errlen))) return rc;
        keep(w, f, 0);
        size_t n = sizeof(double) * (size_t)w->N;
        memcpy(w->vx, f->vx, n);
        memcpy(w->vy, f->vy, n);
        w->kb = -1;
        show_frame_a(w);
        return AN_OK;
    }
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
    show_frame_a(w);
    return AN_OK;
}
