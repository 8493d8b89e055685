#include "summary.h"

#include "mesh_simple.h"

#include "anerr.h"
#include "correlations.h"
#include "frames.h"
#include "obsdef.h"
#include "observables.h"
#include "stats.h"
#include "t1rate.h"
#include "thresholds.h"
#include "velocity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void summary_defaults(summary_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->blocks = 10;
    o->n_t0 = 10;
    o->cv_every = 1;
    o->dr = 1.0;
    o->Rlo = 2.0;
    o->Rhi = 4.0;
    o->vmin = VM_V_MIN;
}

static int oom(char *err, int errlen)
{
    snprintf(err, (size_t)errlen, "out of memory");
    return AN_EFAIL;
}

static void put(summary_row_t *r, const char *name, double v)
{
    if (r->n >= SUMMARY_MAXCOL) return;  /* cannot happen: the columns are fixed */
    r->name[r->n] = name;
    r->value[r->n] = v;
    r->n++;
}

/* Names X_se for the observables of obsdef.h (static storage for the row). */
static char se_names[OBSDEF_COUNT][40];

static const char *se_name(int id)
{
    snprintf(se_names[id], sizeof se_names[id], "%s_se", obsdef_table[id].name);
    return se_names[id];
}

/* Frame observables: window means and block standard errors. */
static int frame_means(frames_t *f, int k0, int k1, const summary_opts_t *o, summary_row_t *r,
                       int *alive, char *err, int errlen)
{
    int nf = k1 - k0 + 1, rc, used = 0, twisted = 0, twisted_frames = 0;
    mech_params_t mp;
    double alpha;
    if ((rc = frames_params(f, &mp, &alpha, err, errlen))) return rc;
    obs_ws_t *w = obs_ws_alloc(f->N, f->V);
    double *x = malloc(sizeof(double) * (size_t)nf * OBSDEF_COUNT);
    double *col = malloc(sizeof(double) * (size_t)nf);
    if (!w || !x || !col) {
        rc = oom(err, errlen);
        goto done;
    }
    for (int k = k0; k <= k1; k++) {
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        obs_t ob;
        char e2[256];
        if ((rc = obs_compute(w, f->m, f->Qxx, f->Qxy, &mp, alpha, &ob, e2, sizeof e2))) {
            snprintf(err, (size_t)errlen, "frame %d: %s", k, e2);
            goto done;
        }
        double *v = x + (size_t)(k - k0) * OBSDEF_COUNT;
        v[OBSDEF_Q] = ob.q;
        v[OBSDEF_S] = ob.s;
        v[OBSDEF_ENERGY] = ob.energy;
        v[OBSDEF_TENSION] = ob.tension;
        v[OBSDEF_DEV_SIGMA_EL] = ob.dev_sigma_el;
        v[OBSDEF_SIGMA_XY] = ob.sigma_xy;
        v[OBSDEF_SHAPE_INDEX] = ob.shape_index;
        v[OBSDEF_CELLS] = ob.cells;
        alive[k - k0] = ob.cells;
        /* self-intersecting ("bow-tie") cells: valid areas, wrong shapes */
        int first, nt = mesh_count_twisted(f->m, &first);
        twisted += nt;
        twisted_frames += nt > 0;
    }
    put(r, "from", f->time[k0]);
    put(r, "to", f->time[k1]);
    put(r, "frames", nf);
    put(r, "twisted", twisted);
    put(r, "twisted_frames", twisted_frames);
    int at_blocks = r->n;
    put(r, "blocks", 0);
    for (int id = 0; id < OBSDEF_COUNT; id++) {
        if (!(obsdef_table[id].where & OBSDEF_FRAME)) continue;
        double m, se;
        for (int k = 0; k < nf; k++) col[k] = x[(size_t)k * OBSDEF_COUNT + id];
        stats_block_mean(col, nf, o->blocks, &m, &se, &used);
        put(r, obsdef_table[id].name, m);
        put(r, se_name(id), se);
    }
    r->value[at_blocks] = used;
    rc = AN_OK;
done:
    free(col);
    free(x);
    obs_ws_free(w);
    return rc;
}

/* k_T1 and its block standard error over the frame intervals. */
static int t1_rate(const frames_t *f, int k0, int k1, const int *alive, int blocks,
                   summary_row_t *r, char *err, int errlen)
{
    for (int k = k0 + 1; k <= k1; k++)
        if (f->t1[k] < f->t1[k - 1]) {
            snprintf(err, (size_t)errlen, "/frames/t1_count: decreases at frame %d", k);
            return AN_EINPUT;
        }
    double Nm = 0.0;
    for (int k = k0; k <= k1; k++) Nm += alive[k - k0];
    Nm /= k1 - k0 + 1;
    long long n = f->t1[k1] - f->t1[k0];
    int ni = k1 - k0, nb = blocks < ni ? blocks : ni;
    double se = NAN;
    if (nb >= 2) {
        double *kb = malloc(sizeof(double) * (size_t)nb), sum = 0.0, var = 0.0;
        if (!kb) return oom(err, errlen);
        for (int b = 0; b < nb; b++) {
            int lo = (int)((long)b * ni / nb), hi = (int)((long)(b + 1) * ni / nb);
            long long c = f->t1[k0 + hi] - f->t1[k0 + lo];
            kb[b] = (double)c / ((f->time[k0 + hi] - f->time[k0 + lo]) * Nm);
            sum += kb[b];
        }
        double mean = sum / nb;
        for (int b = 0; b < nb; b++) var += (kb[b] - mean) * (kb[b] - mean);
        se = sqrt(var / (nb - 1) / nb);
        free(kb);
    }
    put(r, "N_T1", (double)n);
    put(r, "k_T1", t1rate_rate(n, f->time[k1] - f->time[k0], Nm));
    put(r, "k_T1_se", se);
    put(r, "N", Nm);
    return AN_OK;
}

static int mean_speed(frames_t *f, int k0, int k1, const summary_opts_t *o, summary_row_t *r,
                      char *err, int errlen)
{
    int L, rc;
    if ((rc = vel_window_lag(f, k0, k1, o->has_tau, o->tau, &L, err, errlen))) return rc;
    int *orig = malloc(sizeof(int) * (size_t)o->n_t0);
    double *v = malloc(sizeof(double) * (size_t)o->n_t0);
    if (!orig || !v) {
        free(orig);
        free(v);
        return oom(err, errlen);
    }
    int n = vel_origins(k0, k1, L, o->n_t0, orig);
    double taum, m, se;
    rc = vel_mean_speed_cells(f, n, orig, L, v, NULL, &taum, err, errlen);
    if (!rc) {
        stats_mean_se(v, n, &m, &se);
        put(r, "v", m);
        put(r, "v_se", se);
        put(r, "tau", taum);
        put(r, "n_t0", n);
    }
    free(orig);
    free(v);
    return rc;
}

/* Series-only state averages over the /series rows in [t0, t1]. */
static int series_means(frames_t *f, double t0, double t1, int blocks, summary_row_t *r,
                        char *err, int errlen)
{
    long S = traj_series_length(f->r, "time");
    double *t = S > 0 ? malloc(sizeof(double) * (size_t)S) : NULL;
    double *y = S > 0 ? malloc(sizeof(double) * (size_t)S) : NULL;
    double tol = 1e-9 * (fabs(t1) + 1.0);
    int rc = AN_OK;
    if (S > 0 && (!t || !y)) {
        rc = oom(err, errlen);
        goto done;
    }
    if (S > 0 && (rc = traj_read_series(f->r, "time", t, err, errlen))) goto done;
    long a = 0, b = S - 1;
    while (a < S && t[a] < t0 - tol) a++;
    while (b >= 0 && t[b] > t1 + tol) b--;
    for (int id = 0; id < OBSDEF_COUNT; id++) {
        if (obsdef_table[id].where != OBSDEF_SERIES || id == OBSDEF_TIME ||
            id == OBSDEF_T1_COUNT || id == OBSDEF_T2_COUNT)
            continue;  /* only state averages; counts are N_T1, N_T2 */
        double m = NAN, se = NAN;
        if (S > 0 && a <= b && traj_series_length(f->r, obsdef_table[id].name) == S) {
            if ((rc = traj_read_series(f->r, obsdef_table[id].name, y, err, errlen))) goto done;
            stats_block_mean(y + a, (int)(b - a + 1), blocks, &m, &se, NULL);
        }
        put(r, obsdef_table[id].name, m);
        put(r, se_name(id), se);
    }
done:
    free(t);
    free(y);
    return rc;
}

static int mean_cv(frames_t *f, int k0, int k1, const summary_opts_t *o, summary_row_t *r,
                   char *err, int errlen)
{
    int rc;
    if ((rc = frames_load(f, k0, err, errlen))) return rc;
    double half = 0.5 * fmin(f->m->box.Lx, f->m->box.Ly);
    double rmax = floor(half / o->dr + 1e-9) * o->dr;
    vel_ws_t *vw = vel_ws_alloc(f->N);
    corr_ws_t *cw = rmax >= o->dr ? corr_ws_alloc(f->N, o->dr, rmax) : NULL;
    double *cv = NULL, *sv = NULL;
    int *nv = NULL;
    if (!cw) {
        snprintf(err, (size_t)errlen, "cv: the box (%g) is too small for bins of %g", 2 * half,
                 o->dr);
        rc = AN_EINPUT;
        goto done;
    }
    int nb = corr_nbins(cw);
    cv = malloc(sizeof(double) * (size_t)nb);
    sv = calloc((size_t)nb, sizeof(double));
    nv = calloc((size_t)nb, sizeof(int));
    if (!vw || !cv || !sv || !nv) {
        rc = oom(err, errlen);
        goto done;
    }
    int nframes = 0;
    double vsum = 0.0;
    for (int k = k0; k <= k1; k += o->cv_every) {
        if ((rc = vel_frame(vw, f, k, err, errlen))) goto done;
        int crc = corr_frame(cw, &vw->box, vw->cx, vw->cy, vw->vx, vw->vy, NULL, NULL, cv, NULL,
                             NULL);
        if (crc) {
            rc = crc == -2 ? oom(err, errlen) : AN_EINPUT;
            if (crc != -2) snprintf(err, (size_t)errlen, "cv: bins exceed half the box at frame %d", k);
            goto done;
        }
        for (int b = 0; b < nb; b++)
            if (!isnan(cv[b])) sv[b] += cv[b], nv[b]++;
        double s = 0.0;
        int nc = 0;
        for (int c = 0; c < f->N; c++) {
            double sp = sqrt(vw->vx[c] * vw->vx[c] + vw->vy[c] * vw->vy[c]);
            if (isnan(sp)) continue;  /* extruded in this frame or the next */
            s += sp;
            nc++;
        }
        vsum += nc ? s / nc : 0.0;
        nframes++;
    }
    for (int b = 0; b < nb; b++) cv[b] = nv[b] ? sv[b] / nv[b] : NAN;
    put(r, "Cv", vsum / nframes < o->vmin ? 0.0 : corr_mean_range(cv, nb, o->dr, o->Rlo, o->Rhi));
    rc = AN_OK;
done:
    free(cv);
    free(sv);
    free(nv);
    corr_ws_free(cw);
    vel_ws_free(vw);
    return rc;
}

int summary_compute(const char *path, const summary_opts_t *o, summary_row_t *row, char *err,
                    int errlen)
{
    frames_t *f = NULL;
    int k0, k1, rc, *alive = NULL;
    row->n = 0;
    row->provenance[0] = '\0';
    if ((rc = frames_open(path, FRAMES_NEED_T1, &f, err, errlen))) return rc;
    if ((rc = frames_velocity_source(f, o->vsource, err, errlen))) goto done;
    row->vel_saved = f->vel_saved;
    frames_provenance(f, row->provenance, sizeof row->provenance);
    if ((rc = frames_window(f, o->has_from, o->from, o->has_to, o->to, &k0, &k1, err, errlen)))
        goto done;
    if (k1 <= k0) {
        snprintf(err, (size_t)errlen, "from: the window holds one frame; a summary needs two");
        rc = AN_EINPUT;
        goto done;
    }
    alive = malloc(sizeof(int) * (size_t)(k1 - k0 + 1));
    if (!alive) {
        rc = oom(err, errlen);
        goto done;
    }
    if ((rc = frame_means(f, k0, k1, o, row, alive, err, errlen))) goto done;
    put(row, "cells_end", alive[k1 - k0]);
    put(row, "N_T2", alive[0] - alive[k1 - k0]);
    if ((rc = mean_speed(f, k0, k1, o, row, err, errlen)) ||
        (rc = t1_rate(f, k0, k1, alive, o->blocks, row, err, errlen)) ||
        (rc = series_means(f, f->time[k0], f->time[k1], o->blocks, row, err, errlen)))
        goto done;
    if (o->cv && (rc = mean_cv(f, k0, k1, o, row, err, errlen))) goto done;
    rc = AN_OK;
done:
    free(alive);
    frames_close(f);
    return rc;
}

int summary_parse_window(const char *w, summary_opts_t *o, char *err, int errlen)
{
    const char *c = strchr(w, ':');
    char part[2][64];
    if (!c || (size_t)(c - w) >= sizeof part[0] || strlen(c + 1) >= sizeof part[1]) {
        snprintf(err, (size_t)errlen, "window: '%s' is not FROM:TO", w);
        return AN_EINPUT;
    }
    snprintf(part[0], sizeof part[0], "%.*s", (int)(c - w), w);
    snprintf(part[1], sizeof part[1], "%s", c + 1);
    for (int i = 0; i < 2; i++) {
        if (!part[i][0]) continue;
        char *end;
        double d = strtod(part[i], &end);
        if (*end || !isfinite(d)) {
            snprintf(err, (size_t)errlen, "window: '%s' is not a finite number", part[i]);
            return AN_EINPUT;
        }
        if (i == 0) o->has_from = 1, o->from = d;
        else o->has_to = 1, o->to = d;
    }
    return AN_OK;
}

void summary_print(FILE *out, const summary_row_t *r)
{
    fprintf(out, "# steady-state summary over the window (vmanalyze summary --help): X, X_se = "
                 "mean and block standard error; units: lengths sqrt(A0), time nu/(Ka A0), "
                 "stresses Ka A0, energy Ka A0^2, v sqrt(A0) Ka A0/nu, k_T1 per cell per unit "
                 "time\n");
    fprintf(out, "# velocities: %s\n",
            r->vel_saved ? "saved (/frames/velocity): v is the instantaneous <|v_J|> (tau = 0)"
                         : "frame differences: v = <|R_J(t0 + tau) - R_J(t0)|> / tau");
    for (int i = 0; i < r->n; i++) fprintf(out, "%s%c", r->name[i], i + 1 < r->n ? '\t' : '\n');
    for (int i = 0; i < r->n; i++) fprintf(out, "%.10g%c", r->value[i], i + 1 < r->n ? '\t' : '\n');
}
