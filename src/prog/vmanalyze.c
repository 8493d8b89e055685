/* vmanalyze - measurements on vmsim trajectories, as gnuplot-ready TSV.
 *
 *   bin/vmanalyze COMMAND FILE.h5 [key=value ...]
 *   bin/vmanalyze --help | COMMAND --help
 *
 * Commands: obs, velocity, t1rate, corr, defects, field, snapshot, edges,
 * vtk, summary, rheology (and
 * synth, which writes a synthetic trajectory with known answers).  Each
 * writes TSV to stdout: '#' comment lines (the command, units), one header
 * line naming every column, then rows.  The whole output is produced
 * before any of it is written, so a failing command writes nothing.
 * Exit status: 0 ok, 2 bad input (one line on stderr naming the key or
 * dataset), 1 any other failure.
 *
 * The measurements themselves are the analysis library (src/analysis/);
 * this file parses keys, runs the library over the frames and prints. */
#define _POSIX_C_SOURCE 200809L /* isatty, for the progress line */
#include "analysis.h"
#include "mesh_simple.h"
#include "obsdef.h"
#include "thresholds.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "version.h"

#define ERRLEN 512
#define MAXKV 64

typedef struct {
    const char *key, *def, *help;
} key_t_;

typedef struct {
    const char *file;
    int n;
    const char *key[MAXKV], *val[MAXKV];
    int argc;
    char **argv;
} args_t;

typedef struct cmd cmd_t;
struct cmd {
    const char *name, *summary;
    const key_t_ *keys;
    const char *columns;   /* for --help */
    const char *notes;     /* for --help */
    int (*run)(const args_t *a, FILE *out, char *err, int errlen);
};

/* ---- key access ---------------------------------------------------- */

static const char *raw(const args_t *a, const char *key)
{
    for (int i = 0; i < a->n; i++)
        if (strcmp(a->key[i], key) == 0) return a->val[i];
    return NULL;
}

/* A number: *has = 0 when the key is absent (v keeps the default). */
static int get_double(const args_t *a, const char *key, double def, int *has, double *v, char *err,
                      int errlen)
{
    const char *s = raw(a, key);
    if (has) *has = s != NULL;
    *v = def;
    if (!s) return AN_OK;
    char *end;
    errno = 0;
    double d = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(d)) {
        snprintf(err, (size_t)errlen, "%s: '%s' is not a finite number", key, s);
        return AN_EINPUT;
    }
    *v = d;
    return AN_OK;
}

static int get_long(const args_t *a, const char *key, long def, long lo, long hi, long *v,
                    char *err, int errlen)
{
    const char *s = raw(a, key);
    *v = def;
    if (!s) return AN_OK;
    char *end;
    errno = 0;
    long d = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE) {
        snprintf(err, (size_t)errlen, "%s: '%s' is not an integer", key, s);
        return AN_EINPUT;
    }
    if (d < lo || d > hi) {
        snprintf(err, (size_t)errlen, "%s: %ld is out of range [%ld, %ld]", key, d, lo, hi);
        return AN_EINPUT;
    }
    *v = d;
    return AN_OK;
}

static int get_int(const args_t *a, const char *key, int def, int lo, int hi, int *v, char *err,
                   int errlen)
{
    long l;
    int rc = get_long(a, key, def, lo, hi, &l, err, errlen);
    *v = (int)l;
    return rc;
}

static int get_positive(const args_t *a, const char *key, double def, double *v, char *err,
                        int errlen)
{
    int rc = get_double(a, key, def, NULL, v, err, errlen);
    if (!rc && !(*v > 0)) {
        snprintf(err, (size_t)errlen, "%s: must be positive", key);
        return AN_EINPUT;
    }
    return rc;
}

/* ---- output helpers ------------------------------------------------ */

/* Provenance: the command, this program's commit, and the input's origin. */
static void print_command(const args_t *a, const frames_t *f, FILE *out)
{
    fprintf(out, "# vmanalyze");
    for (int i = 1; i < a->argc; i++) fprintf(out, " %s", a->argv[i]);
    fprintf(out, "  (git_commit %s)\n", VM_GIT_COMMIT);
    char buf[512];
    frames_provenance(f, buf, sizeof buf);
    fprintf(out, "# input: %s\n", buf);
}

static void pr(FILE *out, double v, int last)
{
    fprintf(out, "%.10g%c", v, last ? '\n' : '\t');
}

/* Progress with an ETA on stderr for long loops, only on a terminal and
 * only once a loop has run for two seconds; done = total clears the line. */
static void progress(const char *what, int done, int total)
{
    static time_t start;
    static int shown;
    if (done == 0) {
        start = time(NULL);
        shown = 0;
        return;
    }
    if (!isatty(STDERR_FILENO)) return;
    double el = difftime(time(NULL), start);
    if (done >= total) {
        if (shown) fprintf(stderr, "\r%60s\r", "");
        return;
    }
    if (el < 2.0) return;
    shown = 1;
    fprintf(stderr, "\r%s: frame %d of %d, about %.0f s left   ", what, done, total,
            el / done * (total - done));
}

/* velocities=auto|2step|state|frames (frames.h) applied to an opened file. */
static int velocity_source(const args_t *a, frames_t *f, char *err, int errlen)
{
    int s, rc;
    if ((rc = frames_parse_velocity_source(raw(a, "velocities"), &s, err, errlen))) return rc;
    return frames_velocity_source(f, s, err, errlen);
}

/* What the velocities of f are, for a comment line. */
static const char *velocity_note(const frames_t *f)
{
    if (!f->vel_saved)
        return "frame differences (the file has no /frames/velocity, or velocities=frames)";
    return f->vel_which == TRAJ_V_STATE
               ? "saved, state (/frames/velocity: dR_J/dt of each cell's centroid at the frame's "
                 "state)"
               : "saved, two-step mean (/frames/velocity_2step: dR_J/dt of each cell's centroid "
                 "over the two steps from the frame)";
}

/* Open the file and find the window's frames. */
static int open_window(const args_t *a, unsigned need, frames_t **f, int *k0, int *k1, char *err,
                       int errlen)
{
    double from, to;
    int hf, ht, rc;
    if ((rc = get_double(a, "from", 0, &hf, &from, err, errlen)) ||
        (rc = get_double(a, "to", 0, &ht, &to, err, errlen)))
        return rc;
    if ((rc = frames_open(a->file, need, f, err, errlen))) return rc;
    if ((rc = frames_window(*f, hf, from, ht, to, k0, k1, err, errlen))) {
        frames_close(*f);
        *f = NULL;
    }
    return rc;
}

/* ---- obs ----------------------------------------------------------- */

static const key_t_ obs_keys[] = {
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {"mean", "0", "1: one row of window means with block standard errors"},
    {"blocks", "10", "number of contiguous blocks for the standard errors (mean=1)"},
    {NULL, NULL, NULL},
};

#define NOBS 7
/* the columns of obs, in this order (names and meanings: obsdef.h) */
static const int obs_ids[NOBS] = {OBSDEF_Q,       OBSDEF_S,            OBSDEF_SHAPE_INDEX,
                                  OBSDEF_TENSION, OBSDEF_DEV_SIGMA_EL, OBSDEF_SIGMA_XY,
                                  OBSDEF_ENERGY};

static void obs_values(const obs_t *o, double *v)
{
    v[0] = o->q;
    v[1] = o->s;
    v[2] = o->shape_index;
    v[3] = o->tension;
    v[4] = o->dev_sigma_el;
    v[5] = o->sigma_xy;
    v[6] = o->energy;
}

static int run_obs(const args_t *a, FILE *out, char *err, int errlen)
{
    int mean, blocks, k0, k1, rc;
    frames_t *f = NULL;
    if ((rc = get_int(a, "mean", 0, 0, 1, &mean, err, errlen)) ||
        (rc = get_int(a, "blocks", 10, 1, 1000000, &blocks, err, errlen)))
        return rc;
    if ((rc = open_window(a, FRAMES_NEED_T1, &f, &k0, &k1, err, errlen))) return rc;
    mech_params_t mp;
    double alpha;
    obs_ws_t *w = NULL;
    double *series = NULL;
    int nf = k1 - k0 + 1;
    if ((rc = frames_params(f, &mp, &alpha, err, errlen))) goto done;
    w = obs_ws_alloc(f->N, f->V);
    series = malloc(sizeof(double) * (NOBS + 1) * (size_t)nf);
    if (!w || !series) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    print_command(a, f, out);
    fprintf(out, "# lengths in sqrt(A0), stresses in Ka A0, energy in Ka A0^2 (sum over cells), "
                 "time in nu/(Ka A0)\n");
    if (!mean) {
        fprintf(out, "time\tgamma");
        for (int i = 0; i < NOBS; i++) fprintf(out, "\t%s", obsdef_table[obs_ids[i]].name);
        fprintf(out, "\tt1_count\tcells\n");
    }
    for (int k = k0; k <= k1; k++) {
        obs_t o;
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        char e2[256];
        if ((rc = obs_compute(w, f->m, f->Qxx, f->Qxy, &mp, alpha, &o, e2, sizeof e2))) {
            snprintf(err, (size_t)errlen, "frame %d: %s", k, e2);
            goto done;
        }
        double *v = series + (size_t)(NOBS + 1) * (k - k0);
        obs_values(&o, v);
        v[NOBS] = o.cells;
        if (!mean) {
            pr(out, f->t, 0);
            pr(out, o.gamma, 0);
            for (int i = 0; i < NOBS; i++) pr(out, v[i], 0);
            fprintf(out, "%lld\t%d\n", f->t1[k], o.cells);
        }
    }
    if (mean) {
        double *x = malloc(sizeof(double) * (size_t)nf);
        if (!x) {
            snprintf(err, (size_t)errlen, "out of memory");
            rc = AN_EFAIL;
            goto done;
        }
        int used = 0;
        double m[NOBS + 1], se[NOBS + 1];
        for (int i = 0; i < NOBS + 1; i++) {
            for (int k = 0; k < nf; k++) x[k] = series[(size_t)(NOBS + 1) * k + i];
            stats_block_mean(x, nf, blocks, &m[i], &se[i], &used);
        }
        free(x);
        fprintf(out, "# means over the window; *_se: standard error from the scatter of %d "
                     "contiguous block means (NaN for one block)\n",
                used);
        fprintf(out, "from\tto\tframes\tblocks");
        for (int i = 0; i < NOBS; i++)
            fprintf(out, "\t%s\t%s_se", obsdef_table[obs_ids[i]].name, obsdef_table[obs_ids[i]].name);
        fprintf(out, "\tcells\tcells_se\n");
        fprintf(out, "%.10g\t%.10g\t%d\t%d", f->time[k0], f->time[k1], nf, used);
        for (int i = 0; i < NOBS + 1; i++) fprintf(out, "\t%.10g\t%.10g", m[i], se[i]);
        fprintf(out, "\n");
    }
    rc = AN_OK;
done:
    free(series);
    obs_ws_free(w);
    frames_close(f);
    return rc;
}

/* ---- velocity ------------------------------------------------------ */

static const key_t_ velocity_keys[] = {
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {"tau", "one frame interval", "lag tau; must be a whole number of frame intervals"},
    {"n_t0", "10", "number of evenly spaced origins t0 in [from, to - tau]"},
    {"series", "0", "1: <v> over cells for every origin frame instead of the window mean"},
    {"velocities", "auto", "auto, 2step, state or frames: which velocities (see below)"},
    {NULL, NULL, NULL},
};

static int run_velocity(const args_t *a, FILE *out, char *err, int errlen)
{
    int n_t0, series, k0, k1, L, rc, htau;
    double tau;
    frames_t *f = NULL;
    if ((rc = get_int(a, "n_t0", 10, 1, 1000000, &n_t0, err, errlen)) ||
        (rc = get_int(a, "series", 0, 0, 1, &series, err, errlen)) ||
        (rc = get_double(a, "tau", 0, &htau, &tau, err, errlen)))
        return rc;
    if (htau && !(tau > 0)) {
        snprintf(err, (size_t)errlen, "tau: must be positive");
        return AN_EINPUT;
    }
    if ((rc = open_window(a, 0, &f, &k0, &k1, err, errlen))) return rc;
    double *v = NULL;
    int *o = NULL, *nc = NULL;
    if ((rc = velocity_source(a, f, err, errlen)) ||
        (rc = vel_window_lag(f, k0, k1, htau, tau, &L, err, errlen)))
        goto done;
    int nmax = series ? k1 - k0 + 1 : n_t0;
    o = malloc(sizeof(int) * (size_t)nmax);
    v = malloc(sizeof(double) * (size_t)nmax);
    nc = malloc(sizeof(int) * (size_t)nmax);
    if (!o || !v || !nc) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    int n = vel_origins(k0, k1, L, nmax, o);
    double taum;
    if ((rc = vel_mean_speed_cells(f, n, o, L, v, nc, &taum, err, errlen))) goto done;
    double ncm = 0.0;
    for (int i = 0; i < n; i++) ncm += nc[i];
    ncm /= n;
    print_command(a, f, out);
    fprintf(out, "# velocities: %s\n", velocity_note(f));
    if (f->vel_saved)
        fprintf(out, "# <v> = <|v_J(t0)|> over live cells J (and origins t0), the instantaneous "
                     "speed (tau = 0: no lag); lengths in sqrt(A0), time in nu/(Ka A0)\n");
    else {
        fprintf(out, "# <v> = <|R_J(t0 + tau) - R_J(t0)| / tau> over cells J (and origins t0), "
                     "R_J the unwrapped centroid; lengths in sqrt(A0), time in nu/(Ka A0)\n");
        fprintf(out, "# cells: only those alive at both t0 and t0 + tau (N: their number, mean "
                     "over the origins)\n");
    }
    if (series) {
        fprintf(out, "t0\ttau\tv\tN\n");
        for (int i = 0; i < n; i++) {
            pr(out, f->time[o[i]], 0);
            pr(out, f->time[o[i] + L] - f->time[o[i]], 0);
            pr(out, v[i], 0);
            fprintf(out, "%d\n", nc[i]);
        }
    } else {
        double m, se;
        stats_mean_se(v, n, &m, &se);
        fprintf(out, "# v_se: standard error over the origins (NaN for one origin)\n");
        fprintf(out, "from\tto\ttau\tn_t0\tN\tv\tv_se\n");
        fprintf(out, "%.10g\t%.10g\t%.10g\t%d\t%.10g\t%.10g\t%.10g\n", f->time[k0], f->time[k1],
                taum, n, ncm, m, se);
    }
    rc = AN_OK;
done:
    free(o);
    free(v);
    free(nc);
    frames_close(f);
    return rc;
}

/* ---- t1rate -------------------------------------------------------- */

static const key_t_ t1rate_keys[] = {
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {"series", "0", "1: one row per pair of consecutive frames"},
    {NULL, NULL, NULL},
};

static int run_t1rate(const args_t *a, FILE *out, char *err, int errlen)
{
    int series, k0, k1, rc;
    frames_t *f = NULL;
    if ((rc = get_int(a, "series", 0, 0, 1, &series, err, errlen))) return rc;
    if ((rc = open_window(a, FRAMES_NEED_T1, &f, &k0, &k1, err, errlen))) return rc;
    mech_ws_t *mw = NULL;
    t1rate_contacts_t *ca = NULL, *cb = NULL;
    long *fresh = NULL;
    int *alive = NULL;
    if (k1 <= k0) {
        snprintf(err, (size_t)errlen, "from: the window holds one frame; a rate needs two");
        rc = AN_EINPUT;
        goto done;
    }
    mw = mech_ws_alloc(f->N, f->V);
    ca = t1rate_contacts_alloc(f->N);
    cb = t1rate_contacts_alloc(f->N);
    fresh = calloc((size_t)(k1 - k0 + 1), sizeof(long));
    alive = calloc((size_t)(k1 - k0 + 1), sizeof(int));
    if (!mw || !ca || !cb || !fresh || !alive) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    long total = 0;
    for (int k = k0; k <= k1; k++) {
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        t1rate_contacts(cb, f->m, mw);
        alive[k - k0] = f->alive;
        if (k > k0) {
            fresh[k - k0] = t1rate_new_contacts(ca, cb);
            total += fresh[k - k0];
        }
        t1rate_contacts_t *t = ca;
        ca = cb;
        cb = t;
    }
    for (int k = k0 + 1; k <= k1; k++)
        if (f->t1[k] < f->t1[k - 1]) {
            snprintf(err, (size_t)errlen, "/frames/t1_count: decreases at frame %d", k);
            rc = AN_EINPUT;
            goto done;
        }
    print_command(a, f, out);
    fprintf(out, "# k_T1 = N_T1 / (tau N), N_T1 from /frames/t1_count; new_contacts: cell pairs "
                 "sharing an edge at the end of an interval but not at its start (one per T1); "
                 "time in nu/(Ka A0)\n");
    fprintf(out, "# N: live (not extruded) cells, the mean over the frames of the window (of "
                 "the interval's two frames for series=1)\n");
    if (series) {
        fprintf(out, "t_start\tt_end\tN_T1\tk_T1\tnew_contacts\tN\n");
        for (int k = k0 + 1; k <= k1; k++) {
            long long n = f->t1[k] - f->t1[k - 1];
            double tau = f->time[k] - f->time[k - 1];
            double Nm = 0.5 * (alive[k - k0 - 1] + alive[k - k0]);
            fprintf(out, "%.10g\t%.10g\t%lld\t%.10g\t%ld\t%.10g\n", f->time[k - 1], f->time[k], n,
                    t1rate_rate(n, tau, Nm), fresh[k - k0], Nm);
        }
    } else {
        long long n = f->t1[k1] - f->t1[k0];
        double tau = f->time[k1] - f->time[k0], Nm = 0.0;
        for (int k = k0; k <= k1; k++) Nm += alive[k - k0];
        Nm /= k1 - k0 + 1;
        fprintf(out, "from\tto\ttau\tN\tN_T1\tk_T1\tnew_contacts\n");
        fprintf(out, "%.10g\t%.10g\t%.10g\t%.10g\t%lld\t%.10g\t%ld\n", f->time[k0], f->time[k1],
                tau, Nm, n, t1rate_rate(n, tau, Nm), total);
    }
    rc = AN_OK;
done:
    free(fresh);
    free(alive);
    t1rate_contacts_free(ca);
    t1rate_contacts_free(cb);
    mech_ws_free(mw);
    frames_close(f);
    return rc;
}

/* ---- corr ---------------------------------------------------------- */

static const key_t_ corr_keys[] = {
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {"every", "1", "use every n-th frame of the window"},
    {"dr", "1", "bin width dR"},
    {"rmax", "half the shorter box side", "largest distance (rounded down to whole bins)"},
    {"Rlo", "2", "<C_v> averages the bins labelled R in [Rlo, Rhi]"},
    {"Rhi", "4", "upper end of that range"},
    {"vmin", VM_STR(VM_V_MIN), "<C_v> is set to 0 when <v> is below this"},
    {"summary", "0", "1: one row (<v>, <C_v>, l_v, l_Q) instead of the table C(R)"},
    {"threads", "1", "threads for the pair sums (0: every core); output identical for any"},
    {"velocities", "auto", "auto, 2step, state or frames: which velocities (see below)"},
    {NULL, NULL, NULL},
};

static int run_corr(const args_t *a, FILE *out, char *err, int errlen)
{
    int every, summary, k0, k1, rc, hrmax, threads;
    double dr, rmax, Rlo, Rhi, vmin;
    frames_t *f = NULL;
    if ((rc = get_int(a, "threads", 1, 0, 1024, &threads, err, errlen)) ||
        (rc = get_int(a, "every", 1, 1, 1000000000, &every, err, errlen)) ||
        (rc = get_int(a, "summary", 0, 0, 1, &summary, err, errlen)) ||
        (rc = get_positive(a, "dr", 1.0, &dr, err, errlen)) ||
        (rc = get_double(a, "rmax", 0, &hrmax, &rmax, err, errlen)) ||
        (rc = get_double(a, "Rlo", 2.0, NULL, &Rlo, err, errlen)) ||
        (rc = get_double(a, "Rhi", 4.0, NULL, &Rhi, err, errlen)) ||
        (rc = get_double(a, "vmin", VM_V_MIN, NULL, &vmin, err, errlen)))
        return rc;
    if ((rc = open_window(a, 0, &f, &k0, &k1, err, errlen))) return rc;
    vel_ws_t *vw = NULL;
    corr_ws_t *cw = NULL;
    double *cv = NULL, *cq = NULL, *np = NULL, *sv = NULL, *sq = NULL, *sp = NULL;
    int *nv = NULL, *nq = NULL;
    if ((rc = velocity_source(a, f, err, errlen)) || (rc = frames_load(f, k0, err, errlen)))
        goto done;
    double half = 0.5 * fmin(f->m->box.Lx, f->m->box.Ly);
    if (!hrmax) rmax = floor(half / dr + 1e-9) * dr;
    if (!(rmax >= dr) || rmax > half * (1 + 1e-12)) {
        snprintf(err, (size_t)errlen, "rmax: %g must lie between dr = %g and half the box (%g)",
                 rmax, dr, half);
        rc = AN_EINPUT;
        goto done;
    }
    if (rmax / dr > 1e6) { /* the histograms: refused by name, not as "out of memory" */
        snprintf(err, (size_t)errlen, "dr: %g gives %.3g bins up to rmax = %g; at most 1e6", dr,
                 rmax / dr, rmax);
        rc = AN_EINPUT;
        goto done;
    }
    vw = vel_ws_alloc(f->N);
    cw = corr_ws_alloc(f->N, dr, rmax);
    if (!vw || !cw) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    corr_set_threads(cw, threads);
    int nb = corr_nbins(cw);
    cv = malloc(sizeof(double) * (size_t)nb);
    cq = malloc(sizeof(double) * (size_t)nb);
    np = malloc(sizeof(double) * (size_t)nb);
    sv = calloc((size_t)nb, sizeof(double));
    sq = calloc((size_t)nb, sizeof(double));
    sp = calloc((size_t)nb, sizeof(double));
    nv = calloc((size_t)nb, sizeof(int));
    nq = calloc((size_t)nb, sizeof(int));
    if (!cv || !cq || !np || !sv || !sq || !sp || !nv || !nq) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    int nframes = 0, ntot = (k1 - k0) / every + 1;
    double vsum = 0.0;
    progress("corr", 0, ntot);
    for (int k = k0; k <= k1; k += every) {
        if ((rc = vel_frame(vw, f, k, err, errlen))) goto done;
        int crc = corr_frame(cw, &vw->box, vw->cx, vw->cy, vw->vx, vw->vy, vw->Qxx, vw->Qxy, cv,
                             cq, np);
        if (crc == -2) {
            snprintf(err, (size_t)errlen, "out of memory");
            rc = AN_EFAIL;
            goto done;
        }
        if (crc) {
            snprintf(err, (size_t)errlen, "rmax: %g exceeds half the box at frame %d", rmax, k);
            rc = AN_EINPUT;
            goto done;
        }
        for (int b = 0; b < nb; b++) {
            if (!isnan(cv[b])) sv[b] += cv[b], nv[b]++;
            if (!isnan(cq[b])) sq[b] += cq[b], nq[b]++;
            sp[b] += np[b];
        }
        double s = 0.0;
        int nvc = 0;
        for (int c = 0; c < f->N; c++) {
            double sp2 = sqrt(vw->vx[c] * vw->vx[c] + vw->vy[c] * vw->vy[c]);
            if (isnan(sp2)) continue;  /* extruded in this frame or the next */
            s += sp2;
            nvc++;
        }
        vsum += nvc ? s / nvc : 0.0;
        nframes++;
        progress("corr", nframes, ntot);
    }
    for (int b = 0; b < nb; b++) {
        cv[b] = nv[b] ? sv[b] / nv[b] : NAN;
        cq[b] = nq[b] ? sq[b] / nq[b] : NAN;
        np[b] = sp[b] / nframes;
    }
    double vmean = vsum / nframes;
    double cmean = vmean < vmin ? 0.0 : corr_mean_range(cv, nb, dr, Rlo, Rhi);
    double lv = corr_first_zero(cv, nb, dr), lq = corr_first_zero(cq, nb, dr);
    print_command(a, f, out);
    fprintf(out, "# C(R) over pairs with R - dR < r <= R (minimum-image centroid distance), the "
                 "per-frame C averaged over %d frames; lengths in sqrt(A0)\n",
            nframes);
    fprintf(out, "# velocities: %s\n", velocity_note(f));
    if (summary) {
        fprintf(out, "# v: <|v_J|> over cells and frames; Cv_mean: <C_v> over R in [%g, %g] (0 "
                     "when v < %g); l_v, l_Q: first zero crossings (NaN: none up to rmax)\n",
                Rlo, Rhi, vmin);
        fprintf(out, "from\tto\tframes\tv\tCv_mean\tl_v\tl_Q\n");
        fprintf(out, "%.10g\t%.10g\t%d\t%.10g\t%.10g\t%.10g\t%.10g\n", f->time[k0], f->time[k1],
                nframes, vmean, cmean, lv, lq);
    } else {
        fprintf(out, "R\tC_v\tC_Q\tpairs\n");
        for (int b = 0; b < nb; b++) {
            pr(out, (b + 1) * dr, 0);
            pr(out, cv[b], 0);
            pr(out, cq[b], 0);
            pr(out, np[b], 1);
        }
        fprintf(out, "# v = %.10g; Cv_mean [%g, %g] = %.10g; l_v = %.10g; l_Q = %.10g\n", vmean,
                Rlo, Rhi, cmean, lv, lq);
    }
    rc = AN_OK;
done:
    free(cv);
    free(cq);
    free(np);
    free(sv);
    free(sq);
    free(sp);
    free(nv);
    free(nq);
    corr_ws_free(cw);
    vel_ws_free(vw);
    frames_close(f);
    return rc;
}

/* ---- defects and field --------------------------------------------- */

static const key_t_ defects_keys[] = {
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {"frame", "(window)", "one frame K instead of a window (negative: from the end)"},
    {"nx", "25", "grid points along x"},
    {"ny", "25", "grid points along y"},
    {"lw", "0.8", "Gaussian kernel width"},
    {"rcut", "3 lw", "kernel cutoff radius"},
    {"qth", VM_STR(VM_Q_MIN), "cells with q_J below this mark candidate grid elements"},
    {"ktol", "0.05", "|k -+ 1/2| below this is a +-1/2 defect"},
    {"dmin", "1.5", "same-sign defects closer than this many grid spacings are one"},
    {"list", "0", "1: every defect (time, x, y, charge) instead of counts per frame"},
    {"method", "paper", "paper (candidates, Appendix D) or plaquette (every plaquette; neutral)"},
    {NULL, NULL, NULL},
};

static int grid_keys(const args_t *a, defects_params_t *p, char *err, int errlen)
{
    int rc, hrc;
    defects_params_default(p);
    if ((rc = get_int(a, "nx", 25, 3, 100000, &p->nx, err, errlen)) ||
        (rc = get_int(a, "ny", 25, 3, 100000, &p->ny, err, errlen)) ||
        (rc = get_positive(a, "lw", 0.8, &p->kernel.lw, err, errlen)) ||
        (rc = get_double(a, "rcut", 0, &hrc, &p->kernel.rcut, err, errlen)))
        return rc;
    if (!hrc) p->kernel.rcut = 3.0 * p->kernel.lw;
    if (!(p->kernel.rcut > 0)) {
        snprintf(err, (size_t)errlen, "rcut: must be positive");
        return AN_EINPUT;
    }
    return AN_OK;
}

/* frame=K if given, else the window. */
static int frames_or_window(const args_t *a, unsigned need, frames_t **f, int *k0, int *k1,
                            char *err, int errlen)
{
    if (!raw(a, "frame")) return open_window(a, need, f, k0, k1, err, errlen);
    long K;
    int rc;
    if ((rc = get_long(a, "frame", -1, -2147483647L, 2147483647L, &K, err, errlen))) return rc;
    if (raw(a, "from") || raw(a, "to")) {
        snprintf(err, (size_t)errlen, "frame: give either frame or from/to, not both");
        return AN_EINPUT;
    }
    if ((rc = frames_open(a->file, need, f, err, errlen))) return rc;
    if ((rc = frames_index(*f, K, k0, err, errlen))) {
        frames_close(*f);
        *f = NULL;
        return rc;
    }
    *k1 = *k0;
    return AN_OK;
}

static int run_defects(const args_t *a, FILE *out, char *err, int errlen)
{
    defects_params_t p;
    int list, k0, k1, rc;
    frames_t *f = NULL;
    if ((rc = grid_keys(a, &p, err, errlen)) ||
        (rc = get_double(a, "qth", VM_Q_MIN, NULL, &p.qth, err, errlen)) ||
        (rc = get_positive(a, "ktol", 0.05, &p.ktol, err, errlen)) ||
        (rc = get_double(a, "dmin", 1.5, NULL, &p.dmin, err, errlen)) ||
        (rc = get_int(a, "list", 0, 0, 1, &list, err, errlen)))
        return rc;
    const char *method = raw(a, "method") ? raw(a, "method") : "paper";
    if (!strcmp(method, "paper")) p.method = DEFECTS_PAPER;
    else if (!strcmp(method, "plaquette")) p.method = DEFECTS_PLAQUETTE;
    else {
        snprintf(err, (size_t)errlen, "method: '%s' is not paper or plaquette", method);
        return AN_EINPUT;
    }
    if ((rc = frames_or_window(a, 0, &f, &k0, &k1, err, errlen))) return rc;
    defects_ws_t *w = defects_ws_alloc(p.nx, p.ny);
    if (!w) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    print_command(a, f, out);
    fprintf(out, "# method %s, grid %d x %d, lw %g, rcut %g, qth %g; N_dp = min(N_plus, "
                 "N_minus); net_charge = (N_plus - N_minus)/2 (0 on a torus unless defects are "
                 "missed); lengths in sqrt(A0)\n",
            method, p.nx, p.ny, p.kernel.lw, p.kernel.rcut, p.qth);
    fprintf(out, list ? "time\tx\ty\tcharge\n" : "time\tN_plus\tN_minus\tN_dp\tnet_charge\n");
    progress("defects", 0, k1 - k0 + 1);
    for (int k = k0; k <= k1; k++) {
        progress("defects", k - k0, k1 - k0 + 1);
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        const defect_t *d;
        int np, nm;
        int n = defects_find(w, &p, &f->m->box, f->N, f->cx, f->cy, f->Qxx, f->Qxy, &d, &np, &nm);
        if (n < 0) {
            snprintf(err, (size_t)errlen, "out of memory");
            rc = AN_EFAIL;
            goto done;
        }
        if (list)
            for (int i = 0; i < n; i++) {
                pr(out, f->t, 0);
                pr(out, d[i].x, 0);
                pr(out, d[i].y, 0);
                pr(out, d[i].k, 1);
            }
        else
            fprintf(out, "%.10g\t%d\t%d\t%d\t%.10g\n", f->t, np, nm, np < nm ? np : nm,
                    0.5 * (np - nm));
    }
    progress("defects", k1 - k0 + 1, k1 - k0 + 1);
    rc = AN_OK;
done:
    defects_ws_free(w);
    frames_close(f);
    return rc;
}

static const key_t_ field_keys[] = {
    {"frame", "-1", "frame K (negative: from the end)"},
    {"nx", "25", "grid points along x"},
    {"ny", "25", "grid points along y"},
    {"lw", "0.8", "Gaussian kernel width"},
    {"rcut", "3 lw", "kernel cutoff radius"},
    {"velocities", "auto", "auto, 2step, state or frames: which velocities (see below)"},
    {NULL, NULL, NULL},
};

static int run_field(const args_t *a, FILE *out, char *err, int errlen)
{
    defects_params_t p;
    long K;
    int k, rc;
    frames_t *f = NULL;
    if ((rc = grid_keys(a, &p, err, errlen)) ||
        (rc = get_long(a, "frame", -1, -2147483647L, 2147483647L, &K, err, errlen)))
        return rc;
    if ((rc = frames_open(a->file, 0, &f, err, errlen))) return rc;
    vel_ws_t *vw = NULL;
    size_t ng = (size_t)p.nx * p.ny;
    double *gq = malloc(sizeof(double) * 4 * ng);
    if ((rc = frames_index(f, K, &k, err, errlen)) || (rc = velocity_source(a, f, err, errlen)))
        goto done;
    vw = vel_ws_alloc(f->N);
    if (!vw || !gq) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    const double *cx, *cy, *Qxx, *Qxy;
    box_t box;
    double t;
    int have_v = f->vel_saved || f->F >= 2;
    if (have_v) {
        if ((rc = vel_frame(vw, f, k, err, errlen))) goto done;
        cx = vw->cx, cy = vw->cy, Qxx = vw->Qxx, Qxy = vw->Qxy, box = vw->box, t = vw->t;
    } else {
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        cx = f->cx, cy = f->cy, Qxx = f->Qxx, Qxy = f->Qxy, box = f->m->box, t = f->t;
    }
    double *gx = gq, *gy = gq + ng, *gvx = gq + 2 * ng, *gvy = gq + 3 * ng;
    if (cg_grid(&p.kernel, &box, f->N, cx, cy, Qxx, Qxy, p.nx, p.ny, gx, gy) ||
        (have_v && cg_grid(&p.kernel, &box, f->N, cx, cy, vw->vx, vw->vy, p.nx, p.ny, gvx, gvy))) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    print_command(a, f, out);
    fprintf(out, "# frame %d, t = %.10g; Gaussian coarse-graining (lw %g, rcut %g) on a %d x %d "
                 "grid; q = sqrt(Tr Q^2), theta = director angle (rad); a blank line ends each "
                 "grid row\n",
            k, t, p.kernel.lw, p.kernel.rcut, p.nx, p.ny);
    fprintf(out, "# velocities: %s\n", have_v ? velocity_note(f) : "none (one frame)");
    fprintf(out, "x\ty\tQxx\tQxy\tq\ttheta\tvx\tvy\n");
    for (int j = 0; j < p.ny; j++) {
        for (int i = 0; i < p.nx; i++) {
            size_t g = (size_t)j * p.nx + i;
            pr(out, (i + 0.5) * box.Lx / p.nx, 0);
            pr(out, (j + 0.5) * box.Ly / p.ny, 0);
            pr(out, gx[g], 0);
            pr(out, gy[g], 0);
            pr(out, sqrt(2.0 * (gx[g] * gx[g] + gy[g] * gy[g])), 0);
            pr(out, obs_angle(gx[g], gy[g]), 0);
            pr(out, have_v ? gvx[g] : NAN, 0);
            pr(out, have_v ? gvy[g] : NAN, 1);
        }
        if (j + 1 < p.ny) fprintf(out, "\n");
    }
    rc = AN_OK;
done:
    free(gq);
    vel_ws_free(vw);
    frames_close(f);
    return rc;
}

/* ---- snapshot ------------------------------------------------------ */

static const key_t_ snapshot_keys[] = {
    {"frame", "-1", "frame K (negative: from the end)"},
    {"cols", "", "extra per-cell columns, comma-separated (see below)"},
    {"centroids", "0", "1: one row per cell at its centroid instead of polygons"},
    {"velocities", "auto", "auto, 2step, state or frames: which velocities (see below)"},
    {NULL, NULL, NULL},
};

#define MAXCOLS 32
enum { COL_VX = 1000, COL_VY, COL_SPEED };

static int parse_cols(const char *s, int *idx, const char **names, int *n, int *need_v,
                      int *need_p, char *err, int errlen)
{
    *n = 0;
    *need_v = *need_p = 0;
    static char buf[1024];
    snprintf(buf, sizeof buf, "%s", s);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        if (*n >= MAXCOLS) {
            snprintf(err, (size_t)errlen, "cols: more than %d columns", MAXCOLS);
            return AN_EINPUT;
        }
        int q = obs_cell_index(tok);
        if (q < 0) {
            if (strcmp(tok, "vx") == 0) q = COL_VX;
            else if (strcmp(tok, "vy") == 0) q = COL_VY;
            else if (strcmp(tok, "speed") == 0) q = COL_SPEED;
            else {
                snprintf(err, (size_t)errlen, "cols: unknown quantity '%s' (see vmanalyze snapshot "
                                              "--help)",
                         tok);
                return AN_EINPUT;
            }
            *need_v = 1;
        }
        const char *stress[] = {"sxx",       "sxy",      "syy",     "dev_sxx",
                                "dev_sxy",   "dev_sigma", "pressure", "sigma_xy"};
        for (int i = 0; i < 8; i++)
            if (strcmp(tok, stress[i]) == 0) *need_p = 1;
        idx[*n] = q;
        names[*n] = tok;
        (*n)++;
    }
    return AN_OK;
}

static int run_snapshot(const args_t *a, FILE *out, char *err, int errlen)
{
    long K;
    int k, rc, centroids, idx[MAXCOLS], ncol, need_v, need_p;
    const char *names[MAXCOLS];
    const char *cols = raw(a, "cols") ? raw(a, "cols") : "";
    frames_t *f = NULL;
    if ((rc = get_long(a, "frame", -1, -2147483647L, 2147483647L, &K, err, errlen)) ||
        (rc = get_int(a, "centroids", 0, 0, 1, &centroids, err, errlen)) ||
        (rc = parse_cols(cols, idx, names, &ncol, &need_v, &need_p, err, errlen)))
        return rc;
    if ((rc = frames_open(a->file, 0, &f, err, errlen))) return rc;
    vel_ws_t *vw = NULL;
    obs_ws_t *ow = NULL;
    mech_params_t mp = {1.0, 1.0, 0.1, 0.0};
    double alpha = 0.0;
    if ((rc = frames_index(f, K, &k, err, errlen)) || (rc = velocity_source(a, f, err, errlen)))
        goto done;
    if (frames_params(f, &mp, &alpha, err, errlen) != AN_OK) {
        if (need_p) {
            rc = AN_EINPUT;
            goto done;
        }
        mp = (mech_params_t){1.0, 1.0, 0.1, 0.0};
        alpha = 0.0;
    }
    ow = obs_ws_alloc(f->N, f->V);
    vw = vel_ws_alloc(f->N);
    if (!ow || !vw) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    if (need_v && (rc = vel_frame(vw, f, k, err, errlen))) goto done;
    /* the frame itself last, so that f holds it */
    if ((rc = frames_load(f, k, err, errlen))) goto done;
    obs_t o;
    char e2[256];
    if ((rc = obs_compute(ow, f->m, f->Qxx, f->Qxy, &mp, alpha, &o, e2, sizeof e2))) {
        snprintf(err, (size_t)errlen, "frame %d: %s", k, e2);
        goto done;
    }
    print_command(a, f, out);
    fprintf(out, "# frame %d, t = %.10g, box %.10g x %.10g, gamma %.10g; theta: director angle "
                 "(rad); lengths in sqrt(A0)\n",
            k, f->t, f->m->box.Lx, f->m->box.Ly, f->m->box.gamma);
    if (!centroids)
        fprintf(out, "# each cell a closed polygon (first vertex repeated), blank line between "
                     "cells, drawn whole around its centroid (which is in the box): gnuplot "
                     "'with filledcurves closed fillcolor palette'\n");
    fprintf(out, "cell\tx\ty\tq\ttheta");
    for (int i = 0; i < ncol; i++) fprintf(out, "\t%s", names[i]);
    fprintf(out, "\n");
    int iq = obs_cell_index("q"), ith = obs_cell_index("theta");
    double px[MESH_KMAX + 1], py[MESH_KMAX + 1], val[MAXCOLS + 2];
    int shown = 0;
    for (int c = 0; c < f->N; c++) {
        if (!FRAMES_ALIVE(f, c)) continue;  /* extruded: nothing to draw */
        val[0] = obs_cell_value(ow, f->m, f->Qxx, f->Qxy, alpha, iq, c);
        val[1] = obs_cell_value(ow, f->m, f->Qxx, f->Qxy, alpha, ith, c);
        for (int i = 0; i < ncol; i++) {
            double vx = need_v ? vw->vx[c] : 0, vy = need_v ? vw->vy[c] : 0;
            val[2 + i] = idx[i] == COL_VX      ? vx
                         : idx[i] == COL_VY    ? vy
                         : idx[i] == COL_SPEED ? sqrt(vx * vx + vy * vy)
                                               : obs_cell_value(ow, f->m, f->Qxx, f->Qxy, alpha,
                                                                idx[i], c);
        }
        int n;
        if (centroids) {
            px[0] = f->cx[c];
            py[0] = f->cy[c];
            n = 1;
        } else {
            n = snap_polygon(f->m, c, f->cx[c], f->cy[c], px, py);
            px[n] = px[0];
            py[n] = py[0];
            n++;
            if (shown) fprintf(out, "\n");
        }
        shown++;
        for (int j = 0; j < n; j++) {
            fprintf(out, "%d\t%.10g\t%.10g", c, px[j], py[j]);
            for (int i = 0; i < ncol + 2; i++) fprintf(out, "\t%.10g", val[i]);
            fprintf(out, "\n");
        }
    }
    rc = AN_OK;
done:
    obs_ws_free(ow);
    vel_ws_free(vw);
    frames_close(f);
    return rc;
}

/* ---- rheology: the stress-strain curve of a shear run (rheology.h) -- */

static const key_t_ rheology_keys[] = {
    {"source", "series", "series: /series rows (every series_every); frames: recomputed from frames"},
    {"g0_to", "0.05", "G0: least-squares slope over 0 <= gamma <= g0_to"},
    {"smooth", "0.025", "half-width in strain of the running mean (sigma_max, gamma_c)"},
    {"py_from", "2.5", "post-yield window: from this strain"},
    {"py_to", "3", "to this strain"},
    {"near", "2", "gamma_c: first strain within near * noise of sigma_max"},
    {"summary", "0", "1: one row of the numbers instead of the curve"},
    {NULL, NULL, NULL},
};

/* The sampled rows of a shear run: time, strain, total shear stress, q, s
 * and T1 count, from /series or recomputed from every frame. */
typedef struct {
    long S;
    double *t, *g, *sxy, *q, *s, *t1;
} rheo_rows_t;

static void rheo_rows_free(rheo_rows_t *r)
{
    free(r->t);
    free(r->g);
    free(r->sxy);
    free(r->q);
    free(r->s);
    free(r->t1);
}

static int rheo_rows_alloc(rheo_rows_t *r, long S, char *err, int errlen)
{
    size_t b = sizeof(double) * (size_t)(S > 0 ? S : 1);
    r->S = S;
    r->t = malloc(b), r->g = malloc(b), r->sxy = malloc(b);
    r->q = malloc(b), r->s = malloc(b), r->t1 = malloc(b);
    if (!r->t || !r->g || !r->sxy || !r->q || !r->s || !r->t1) {
        snprintf(err, (size_t)errlen, "out of memory");
        return AN_EFAIL;
    }
    return AN_OK;
}

static int rheo_rows_series(frames_t *f, rheo_rows_t *r, char *err, int errlen)
{
    const char *names[6] = {"time", "gamma", "sigma_xy", "q", "s", "t1_count"};
    long S = traj_series_length(f->r, "time");
    if (S < 1) {
        snprintf(err, (size_t)errlen, "/series: missing or empty (source=frames recomputes the "
                                      "stress from the frames)");
        return AN_EINPUT;
    }
    int rc = rheo_rows_alloc(r, S, err, errlen);
    if (rc) return rc;
    double *dst[6] = {r->t, r->g, r->sxy, r->q, r->s, r->t1};
    for (int i = 0; i < 6; i++) {
        if (traj_series_length(f->r, names[i]) != S) {
            snprintf(err, (size_t)errlen, "/series/%s: missing or not as long as /series/time",
                     names[i]);
            return AN_EINPUT;
        }
        if ((rc = traj_read_series(f->r, names[i], dst[i], err, errlen))) return rc;
    }
    for (long i = 1; i < S; i++)
        if (!(r->t[i] > r->t[i - 1])) {
            snprintf(err, (size_t)errlen, "/series/time: not increasing at row %ld", i);
            return AN_EINPUT;
        }
    return AN_OK;
}

static int rheo_rows_frames(frames_t *f, rheo_rows_t *r, char *err, int errlen)
{
    mech_params_t mp;
    double alpha;
    int rc;
    if ((rc = frames_params(f, &mp, &alpha, err, errlen))) return rc;
    if ((rc = rheo_rows_alloc(r, f->F, err, errlen))) return rc;
    obs_ws_t *w = obs_ws_alloc(f->N, f->V);
    if (!w) {
        snprintf(err, (size_t)errlen, "out of memory");
        return AN_EFAIL;
    }
    progress("rheology", 0, f->F);
    for (int k = 0; k < f->F && !rc; k++) {
        obs_t o;
        char e2[256];
        if ((rc = frames_load(f, k, err, errlen))) break;
        if ((rc = obs_compute(w, f->m, f->Qxx, f->Qxy, &mp, alpha, &o, e2, sizeof e2))) {
            snprintf(err, (size_t)errlen, "frame %d: %s", k, e2);
            break;
        }
        r->t[k] = f->t;
        r->g[k] = o.gamma;
        r->sxy[k] = o.sigma_xy;
        r->q[k] = o.q;
        r->s[k] = o.s;
        r->t1[k] = f->t1 ? (double)f->t1[k] : NAN;
        progress("rheology", k + 1, f->F);
    }
    obs_ws_free(w);
    return rc;
}

/* a root attribute that must be a finite number */
static int attr_number(frames_t *f, const char *name, double *v, char *err, int errlen)
{
    if (traj_attr_double(f->r, name, v) != 0 || !isfinite(*v)) {
        snprintf(err, (size_t)errlen, "attribute %s: missing or not a number", name);
        return AN_EINPUT;
    }
    return AN_OK;
}

static int run_rheology(const args_t *a, FILE *out, char *err, int errlen)
{
    rheo_opts_t o;
    int summary, rc, from_frames;
    const char *source = raw(a, "source") ? raw(a, "source") : "series";
    if ((rc = get_positive(a, "g0_to", 0.05, &o.g0_to, err, errlen)) ||
        (rc = get_double(a, "smooth", 0.025, NULL, &o.smooth, err, errlen)) ||
        (rc = get_double(a, "py_from", 2.5, NULL, &o.py_from, err, errlen)) ||
        (rc = get_double(a, "py_to", 3.0, NULL, &o.py_to, err, errlen)) ||
        (rc = get_double(a, "near", 2.0, NULL, &o.near, err, errlen)) ||
        (rc = get_int(a, "summary", 0, 0, 1, &summary, err, errlen)))
        return rc;
    if (strcmp(source, "series") && strcmp(source, "frames")) {
        snprintf(err, (size_t)errlen, "source: '%s' is neither series nor frames", source);
        return AN_EINPUT;
    }
    if (o.smooth < 0 || o.near < 0 || !(o.py_to > o.py_from)) {
        snprintf(err, (size_t)errlen, "%s", o.smooth < 0 ? "smooth: must be >= 0"
                                            : o.near < 0 ? "near: must be >= 0"
                                                         : "py_to: must exceed py_from");
        return AN_EINPUT;
    }
    from_frames = !strcmp(source, "frames");
    frames_t *f = NULL;
    rheo_rows_t rows = {0, NULL, NULL, NULL, NULL, NULL, NULL};
    long *idx = NULL;
    double *cg = NULL, *cs = NULL, *sm = NULL;
    double dgamma, every, sample;
    if ((rc = frames_open(a->file, from_frames ? FRAMES_NEED_T1 : 0, &f, err, errlen))) return rc;
    if ((rc = attr_number(f, "shear_dgamma", &dgamma, err, errlen)) ||
        (rc = attr_number(f, "shear_every", &every, err, errlen)) ||
        (rc = attr_number(f, from_frames ? "frame_every" : "series_every", &sample, err, errlen)))
        goto done;
    if (dgamma == 0.0) {
        snprintf(err, (size_t)errlen, "attribute shear_dgamma: 0, not a shear run");
        rc = AN_EINPUT;
        goto done;
    }
    {
        /* the last sample of an increment is its end only if the samples
         * fall on the increments' times */
        double ratio = every / sample;
        if (!(sample > 0) || fabs(ratio - floor(ratio + 0.5)) > 1e-9 * ratio || ratio < 0.5) {
            snprintf(err, (size_t)errlen,
                     "attribute %s: %g does not divide shear_every = %g, so no sample falls on "
                     "the end of an increment",
                     from_frames ? "frame_every" : "series_every", sample, every);
            rc = AN_EINPUT;
            goto done;
        }
    }
    if ((rc = from_frames ? rheo_rows_frames(f, &rows, err, errlen)
                          : rheo_rows_series(f, &rows, err, errlen)))
        goto done;
    idx = malloc(sizeof(long) * (size_t)rows.S);
    cg = malloc(sizeof(double) * (size_t)rows.S);
    cs = malloc(sizeof(double) * (size_t)rows.S);
    sm = malloc(sizeof(double) * (size_t)rows.S);
    if (!idx || !cg || !cs || !sm) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    int n = rheo_increment_ends(rows.t, rows.g, rows.S, every, idx);
    for (int i = 0; i < n; i++) {
        cg[i] = rows.g[idx[i]];
        cs[i] = rows.sxy[idx[i]];
    }
    rheo_result_t r;
    if ((rc = rheo_measure(cg, cs, n, &o, sm, &r, err, errlen))) goto done;
    print_command(a, f, out);
    fprintf(out, "# shear run: dgamma %.10g every %.10g; the state at the end of each increment "
                 "(the last %s sample of each strain), sigma_xy = <sigma_el_xy + alpha Qxy> over "
                 "live cells (obsdef.h), stresses in Ka A0\n",
            dgamma, every, source);
    fprintf(out, "# G0: slope over gamma in [0, %g]; sigma_s: running mean over |dgamma| <= %g; "
                 "sigma_py: mean over gamma in [%g, %g]; gamma_c: first strain with sigma_s >= "
                 "sigma_max - %g noise (vmanalyze rheology --help)\n",
            o.g0_to, o.smooth, o.py_from, o.py_to, o.near);
    if (summary) {
        fprintf(out, "G0\tG0_intercept\tG0_points\tgamma_c\tgamma_half\tgamma_peak\tpeak\t"
                     "sigma_max\tsigma_py\tsigma_py_sd\tnoise\tsigma0\tpoints\tgamma_end\t"
                     "dgamma\tshear_every\n");
        double v[16] = {r.G0,         r.G0_intercept, r.G0_points, r.gamma_c,
                        r.gamma_half, r.gamma_peak,   r.peak,      r.sigma_max,
                        r.sigma_py,   r.sigma_py_sd,  r.noise,     r.sigma0,
                        r.n,          cg[n - 1],      dgamma,      every};
        for (int i = 0; i < 16; i++) pr(out, v[i], i == 15);
    } else {
        fprintf(out, "increment\tgamma\ttime\tsigma_xy\tsigma_smooth\tq\ts\tt1_count\n");
        for (int i = 0; i < n; i++) {
            long j = idx[i];
            fprintf(out, "%d\t", i);
            pr(out, cg[i], 0);
            pr(out, rows.t[j], 0);
            pr(out, cs[i], 0);
            pr(out, sm[i], 0);
            pr(out, rows.q[j], 0);
            pr(out, rows.s[j], 0);
            pr(out, rows.t1[j], 1);
        }
    }
    rc = AN_OK;
done:
    free(idx);
    free(cg);
    free(cs);
    free(sm);
    rheo_rows_free(&rows);
    frames_close(f);
    return rc;
}

/* ---- edges --------------------------------------------------------- */

static const key_t_ edges_keys[] = {
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {"bin", "0.005", "bin width"},
    {NULL, NULL, NULL},
};

static int run_edges(const args_t *a, FILE *out, char *err, int errlen)
{
    double bin;
    int k0, k1, rc;
    frames_t *f = NULL;
    if ((rc = get_positive(a, "bin", 0.005, &bin, err, errlen))) return rc;
    if ((rc = open_window(a, 0, &f, &k0, &k1, err, errlen))) return rc;
    edges_hist_t h;
    double *len = malloc(sizeof(double) * (3 * (size_t)f->V / 2 + 1));
    if (edges_hist_init(&h, bin) || !len) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    progress("edges", 0, k1 - k0 + 1);
    for (int k = k0; k <= k1; k++) {
        progress("edges", k - k0, k1 - k0 + 1);
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        int hr = edges_hist_add(&h, len, edges_lengths(f->m, len));
        if (hr) {
            snprintf(err, (size_t)errlen, hr == -1 ? "out of memory"
                                                   : "bin: %g is too fine for the edges of frame %d",
                     bin, k);
            rc = hr == -1 ? AN_EFAIL : AN_EINPUT;
            goto done;
        }
    }
    progress("edges", k1 - k0 + 1, k1 - k0 + 1);
    print_command(a, f, out);
    fprintf(out, "# edge lengths (minimum-image distance of the two vertices), each edge once per "
                 "frame, %d frames, t in [%.10g, %.10g]; bins [l - bin/2, l + bin/2) labelled by "
                 "their centre l; density = count / (total_edges bin); lengths in sqrt(A0)\n",
            k1 - k0 + 1, f->time[k0], f->time[k1]);
    fprintf(out, "# total_edges %lld\n", h.total);
    for (int s = 0; s < EDGES_NSHORT; s++)
        fprintf(out, "# below_%g %lld\n", EDGES_SHORT[s], h.below[s]);
    fprintf(out, "l\tcount\tdensity\n");
    for (int b = 0; b < h.nbins; b++) {
        pr(out, (b + 0.5) * bin, 0);
        fprintf(out, "%lld\t", h.count[b]);
        pr(out, h.total ? (double)h.count[b] / ((double)h.total * bin) : 0.0, 1);
    }
    rc = AN_OK;
done:
    free(len);
    edges_hist_free(&h);
    frames_close(f);
    return rc;
}

/* ---- synth --------------------------------------------------------- */

static const key_t_ synth_keys[] = {
    {"N", "100", "cells of the random Voronoi tissue (box side sqrt(N))"},
    {"seed", "1", "seed of the tissue, of random Q and of the flips"},
    {"hex_cols", "0", "> 0: a regular tissue of hex_cols x hex_rows unit hexagons (even cols)"},
    {"hex_rows", "0", "rows of hexagons (>= 2)"},
    {"gamma", "0", "affine shear of the tissue, and Lees-Edwards strain of the box"},
    {"frames", "3", "number of frames"},
    {"t0", "0", "time of the first frame"},
    {"dt", "1", "time between frames"},
    {"vx", "0", "rigid translation velocity"},
    {"vy", "0", "(y component)"},
    {"q", "uniform", "Q field: uniform, random (angles), defects (+1/2 at p1, -1/2 at p2)"},
    {"q0", "0.5", "magnitude q_J = sqrt(Tr Q^2)"},
    {"theta0", "0", "director angle (uniform), global rotation (defects)"},
    {"p1x", "0.3 Lx", "position of the +1/2 defect at t0"},
    {"p1y", "0.5 Ly", "(y)"},
    {"p2x", "0.7 Lx", "position of the -1/2 defect at t0"},
    {"p2y", "0.5 Ly", "(y)"},
    {"core", "1", "q = q0 d / core within core of a defect"},
    {"t1_per_frame", "0", "T1 flips between consecutive frames"},
    {"t2", "0", "cells extruded (T2) between frames 0 and 1"},
    {"drop", "", "delete /frames/NAME (or the root attribute NAME) after writing"},
    {"(model)", "", "any vmsim parameter (alpha, Ka, A0, Kp, P0, ...) for the root attributes"},
    {NULL, NULL, NULL},
};

static int run_synth(const args_t *a, FILE *out, char *err, int errlen)
{
    synth_t s;
    int rc;
    long seed;
    synth_defaults(&s);
    const char *own[] = {"N",   "seed", "hex_cols", "hex_rows", "gamma", "frames", "t0",
                         "dt",  "vx",   "vy",       "q",        "q0",    "theta0", "p1x",
                         "p1y", "p2x",  "p2y",      "core",     "t1_per_frame", "drop", "t2"};
    for (int i = 0; i < a->n; i++) {
        int mine = 0;
        for (size_t j = 0; j < sizeof own / sizeof own[0]; j++) mine |= !strcmp(own[j], a->key[i]);
        if (!mine && params_set(&s.params, a->key[i], a->val[i], err, errlen) != 0)
            return AN_EINPUT;
    }
    if ((rc = get_int(a, "N", 100, 3, 100000000, &s.N, err, errlen)) ||
        (rc = get_long(a, "seed", 1, 0, 2147483647L, &seed, err, errlen)) ||
        (rc = get_int(a, "hex_cols", 0, 0, 100000, &s.hex_cols, err, errlen)) ||
        (rc = get_int(a, "hex_rows", 0, 0, 100000, &s.hex_rows, err, errlen)) ||
        (rc = get_double(a, "gamma", 0, NULL, &s.gamma, err, errlen)) ||
        (rc = get_int(a, "frames", 3, 1, 100000000, &s.frames, err, errlen)) ||
        (rc = get_double(a, "t0", 0, NULL, &s.t0, err, errlen)) ||
        (rc = get_positive(a, "dt", 1, &s.dt, err, errlen)) ||
        (rc = get_double(a, "vx", 0, NULL, &s.vx, err, errlen)) ||
        (rc = get_double(a, "vy", 0, NULL, &s.vy, err, errlen)) ||
        (rc = get_double(a, "q0", 0.5, NULL, &s.q0, err, errlen)) ||
        (rc = get_double(a, "theta0", 0, NULL, &s.theta0, err, errlen)) ||
        (rc = get_double(a, "p1x", -1, NULL, &s.p1x, err, errlen)) ||
        (rc = get_double(a, "p1y", -1, NULL, &s.p1y, err, errlen)) ||
        (rc = get_double(a, "p2x", -1, NULL, &s.p2x, err, errlen)) ||
        (rc = get_double(a, "p2y", -1, NULL, &s.p2y, err, errlen)) ||
        (rc = get_positive(a, "core", 1, &s.core, err, errlen)) ||
        (rc = get_int(a, "t1_per_frame", 0, 0, 1000000, &s.t1_per_frame, err, errlen)) ||
        (rc = get_int(a, "t2", 0, 0, 100000000, &s.t2, err, errlen)))
        return rc;
    s.seed = (unsigned long)seed;
    const char *q = raw(a, "q");
    if (q) {
        if (!strcmp(q, "uniform")) s.qmode = SYNTH_Q_UNIFORM;
        else if (!strcmp(q, "random")) s.qmode = SYNTH_Q_RANDOM;
        else if (!strcmp(q, "defects")) s.qmode = SYNTH_Q_DEFECTS;
        else {
            snprintf(err, (size_t)errlen, "q: '%s' is not uniform, random or defects", q);
            return AN_EINPUT;
        }
    }
    if (s.hex_cols > 0 && (s.hex_cols % 2 || s.hex_rows < 2)) {
        snprintf(err, (size_t)errlen, "hex_cols: needs an even number and hex_rows >= 2");
        return AN_EINPUT;
    }
    if (raw(a, "drop")) snprintf(s.drop, sizeof s.drop, "%s", raw(a, "drop"));
    static char cl[4096];
    int o = 0;
    for (int i = 0; i < a->argc && o < (int)sizeof cl; i++)
        o += snprintf(cl + o, sizeof cl - (size_t)o, "%s%s", i ? " " : "", a->argv[i]);
    s.git_commit = VM_GIT_COMMIT;
    s.command_line = cl;
    if ((rc = synth_write(a->file, &s, err, errlen))) return rc;
    (void)out;
    return AN_OK;
}

/* ---- check: twisted cells in every frame --------------------------- */

static const key_t_ check_keys[] = {
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {NULL, NULL, NULL},
};

static int run_check(const args_t *a, FILE *out, char *err, int errlen)
{
    int k0, k1, rc;
    frames_t *f = NULL;
    if ((rc = open_window(a, 0, &f, &k0, &k1, err, errlen))) return rc;
    long total = 0;
    int frames_bad = 0;
    print_command(a, f, out);
    fprintf(out, "# every frame is a valid tissue (trajio.h); twisted = cells whose boundary "
                 "crosses itself (mesh_simple.h)\n");
    fprintf(out, "frame\ttime\tcells\ttwisted\tfirst_twisted\n");
    for (int k = k0; k <= k1; k++) {
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        int first, n = mesh_count_twisted(f->m, &first);
        total += n;
        frames_bad += n > 0;
        fprintf(out, "%d\t%.10g\t%d\t%d\t%d\n", k, f->t, f->alive, n, first);
    }
    fprintf(out, "# total: %ld twisted cells in %d of %d frames\n", total, frames_bad,
            k1 - k0 + 1);
done:
    frames_close(f);
    return rc;
}

/* ---- vtk ------------------------------------------------------------ */

static const key_t_ vtk_keys[] = {
    {"out", "", "directory for the .vtp files and the .pvd (required; created if missing)"},
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {"frame", "(window)", "one frame K instead of a window (negative: from the end)"},
    {"every", "1", "write every n-th frame of the window"},
    {"velocities", "auto", "auto, 2step, state or frames: which velocities (see below)"},
    {NULL, NULL, NULL},
};

static void vtk_progress(int done, int total) { progress("vtk", done, total); }

static int run_vtk(const args_t *a, FILE *out, char *err, int errlen)
{
    int every, k0, k1, rc;
    frames_t *f = NULL;
    const char *dir = raw(a, "out");
    if (!dir || !dir[0]) {
        snprintf(err, (size_t)errlen, "out: missing (out=DIR, where the files go)");
        return AN_EINPUT;
    }
    if ((rc = get_int(a, "every", 1, 1, 2147483647, &every, err, errlen))) return rc;
    if ((rc = frames_or_window(a, 0, &f, &k0, &k1, err, errlen))) return rc;
    if ((rc = velocity_source(a, f, err, errlen))) {
        frames_close(f);
        return rc;
    }
    print_command(a, f, out);
    progress("vtk", 0, (k1 - k0) / every + 1);
    rc = vtk_export(f, a->file, dir, k0, k1, every, out, vtk_progress, err, errlen);
    frames_close(f);
    return rc;
}

/* ---- summary (src/analysis/summary.h) ------------------------------- */

static const key_t_ summary_keys[] = {
    {"from", "first frame", "start of the time window"},
    {"to", "last frame", "end of the time window"},
    {"window", "", "FROM:TO, the same window in one key (either side may be empty)"},
    {"blocks", "10", "contiguous blocks for the standard errors"},
    {"tau", "one frame interval", "lag of <v>; a whole number of frame intervals"},
    {"n_t0", "10", "evenly spaced origins of <v>"},
    {"cv", "0", "1: also <C_v> over R in [Rlo, Rhi] (column Cv)"},
    {"cv_every", "1", "C_v from every n-th frame of the window"},
    {"dr", "1", "C_v bin width"},
    {"Rlo", "2", "C_v range, lower end"},
    {"Rhi", "4", "C_v range, upper end"},
    {"vmin", VM_STR(VM_V_MIN), "Cv is 0 when <v> is below this"},
    {"velocities", "auto", "auto, 2step, state or frames: which velocities (see below)"},
    {NULL, NULL, NULL},
};

static int run_summary(const args_t *a, FILE *out, char *err, int errlen)
{
    summary_opts_t o;
    int rc;
    summary_defaults(&o);
    if ((rc = get_double(a, "from", 0, &o.has_from, &o.from, err, errlen)) ||
        (rc = get_double(a, "to", 0, &o.has_to, &o.to, err, errlen)) ||
        (rc = get_int(a, "blocks", 10, 1, 1000, &o.blocks, err, errlen)) ||
        (rc = get_double(a, "tau", 0, &o.has_tau, &o.tau, err, errlen)) ||
        (rc = get_int(a, "n_t0", 10, 1, 1000000, &o.n_t0, err, errlen)) ||
        (rc = get_int(a, "cv", 0, 0, 1, &o.cv, err, errlen)) ||
        (rc = get_int(a, "cv_every", 1, 1, 1000000000, &o.cv_every, err, errlen)) ||
        (rc = get_positive(a, "dr", 1.0, &o.dr, err, errlen)) ||
        (rc = get_double(a, "Rlo", 2.0, NULL, &o.Rlo, err, errlen)) ||
        (rc = get_double(a, "Rhi", 4.0, NULL, &o.Rhi, err, errlen)) ||
        (rc = get_double(a, "vmin", VM_V_MIN, NULL, &o.vmin, err, errlen)) ||
        (rc = frames_parse_velocity_source(raw(a, "velocities"), &o.vsource, err, errlen)))
        return rc;
    if (o.has_tau && !(o.tau > 0)) {
        snprintf(err, (size_t)errlen, "tau: must be positive");
        return AN_EINPUT;
    }
    if (raw(a, "window")) {
        if (o.has_from || o.has_to) {
            snprintf(err, (size_t)errlen, "window: give either window or from/to, not both");
            return AN_EINPUT;
        }
        if ((rc = summary_parse_window(raw(a, "window"), &o, err, errlen))) return rc;
    }
    static summary_row_t row;
    if ((rc = summary_compute(a->file, &o, &row, err, errlen))) return rc;
    fprintf(out, "# vmanalyze");
    for (int i = 1; i < a->argc; i++) fprintf(out, " %s", a->argv[i]);
    fprintf(out, "  (git_commit %s)\n# input: %s\n", VM_GIT_COMMIT, row.provenance);
    summary_print(out, &row);
    return AN_OK;
}

/* ---- table of commands, help, main ---------------------------------- */

/* The velocities= key, for the help of every command that has it. */
#define VELOCITIES_HELP                                                                       \
    "velocities=auto (default): the file's /frames/velocity_2step when it has one\n"          \
    "(format 1.2, vmsim since): each cell's centroid velocity averaged over the two\n"       \
    "Euler steps from the frame, free of the step's period-two flicker; else (an older\n"   \
    "file) frame differences.  2step: that, required; state: /frames/velocity, the\n"       \
    "velocity f/nu of the frame's state itself (at dt = 0.02 dominated by the flicker);\n"  \
    "frames: frame differences always.  A '# velocities:' line says which was used.\n"

static const cmd_t commands[] = {
    {"obs", "per-frame observables (q, s, <P>, <T>, stresses, energy, T1 count), or window "
            "means",
     obs_keys,
     "time gamma q s shape_index tension dev_sigma_el sigma_xy energy t1_count cells\n"
     "  (the observables below); mean=1: from to frames blocks and NAME NAME_se for\n"
     "  each of q .. energy and cells (block standard errors)",
     "Everything is recomputed from the frames (vertices, cell lists, Q) and the model\n"
     "parameters stored as root attributes; /series is not used.  Standard errors:\n"
     "the window's frames are cut into `blocks` contiguous blocks and se is the\n"
     "scatter of the block means / sqrt(blocks), honest when a block is longer than\n"
     "the correlation time.  T2 extrusions: means are over the live cells of each\n"
     "frame (cells), tension over their edges; an extruded cell (empty vertex list)\n"
     "counts nowhere, as in vmsim's /series.",
     run_obs},
    {"velocity", "mean cell speed <v> over cells and origins t0 (unwrapped centroids)",
     velocity_keys, "from to tau n_t0 N v v_se   (series=1: t0 tau v N)",
     VELOCITIES_HELP
     "With saved velocities <v> = <|v_J(t0)|>, the speed of the cells' centroids at\n"
     "n_t0 frames spread over the window (series=1: every frame), tau unused and\n"
     "printed as 0.  With frame differences <v> = <|R_J(t0 + tau) - R_J(t0)|> / tau,\n"
     "the paper's form: R_J are cell centroids unwrapped by adding the minimum-image\n"
     "displacements between consecutive frames (the Lees-Edwards shift included),\n"
     "which is right only if no cell moves half a box between two frames.  A change of strain\n"
     "between frames (shear steps) counts as displacement.  v_se is the scatter\n"
     "over the origins / sqrt(n_t0).  T2 extrusions: only cells alive at both t0\n"
     "and t0 + tau count (a cell extruded in between is left out); N is their\n"
     "number, the mean over the origins (series=1: per origin).",
     run_velocity},
    {"t1rate", "T1 rate k_T1 = N_T1 / (tau N) over the window", t1rate_keys,
     "from to tau N N_T1 k_T1 new_contacts\n"
     "  (series=1: t_start t_end N_T1 k_T1 new_contacts N)",
     "N_T1 = t1_count(to) - t1_count(from) from /frames/t1_count.  new_contacts counts,\n"
     "from the cell lists alone, the cell pairs sharing an edge at the end of each\n"
     "frame interval but not at its start: one per T1 unless a T1 is undone before\n"
     "the next frame.  N is the number of live (not extruded) cells, the mean over\n"
     "the window's frames (series=1: over the interval's two frames), so k_T1 =\n"
     "N_T1 / (tau N) stays a rate per cell when T2s remove cells; extruded cells\n"
     "have no contacts and a T2 makes no new one.",
     run_t1rate},
    {"corr", "velocity and nematic correlation functions C_v(R), C_Q(R)", corr_keys,
     "R C_v C_Q pairs   (then '# v = ..; Cv_mean ..; l_v ..; l_Q ..')\n"
     "  summary=1: from to frames v Cv_mean l_v l_Q",
     "Bins (R - dR, R], labelled R, of minimum-image centroid distances, distinct\n"
     "pairs.  v_J(t_k): the velocity the file saves for frame k (velocities=, below),\n"
     "or the frame difference [R_J(t_k+1) - R_J(t_k)] / (t_k+1 - t_k), minimum image,\n"
     "to the next frame of the file (from the previous one for its last frame): frames\n"
     "must then be close enough that no cell moves half a box between them.\n"
     VELOCITIES_HELP
     "Each frame's C(R)\n"
     "is normalised by that frame's <v.v> (<Q:Q>), then averaged over the frames.\n"
     "Cv_mean is the mean of C_v over the bins labelled Rlo..Rhi (2, 3, 4), 0 when\n"
     "v < vmin; l_v is the first zero crossing of C_v, linear interpolation from\n"
     "C(0) = 1 (NaN if C_v stays positive up to rmax).  T2 extrusions: only live\n"
     "cells count (pairs, <Q:Q>); C_v, <v.v> and v only over the cells alive in\n"
     "both frames of their velocity.  Every pair within rmax is counted exactly\n"
     "(rmax = L/2: all pairs); threads=T shares the pairs of a frame among T\n"
     "threads in a fixed split, so the output is the same bit for bit for any T.",
     run_corr},
    {"defects", "+-1/2 topological defects of the coarse-grained Q field (Appendix D)",
     defects_keys, "time N_plus N_minus N_dp net_charge   (list=1: time x y charge)",
     "1. Q coarse-grained on the nx x ny grid points (element centres) with a\n"
     "   Gaussian of width lw cut at rcut, minimum-image distances;\n"
     "2. candidate elements: those holding the centroid of a cell with q_J < qth;\n"
     "3. winding number k around each candidate from its 8 neighbours (CCW), the\n"
     "   director angle theta = atan2(Qxy, Qxx)/2, steps corrected by -+pi when\n"
     "   larger than pi/2;\n"
     "4. |k -+ 1/2| < ktol: a +-1/2 defect at the grid point;\n"
     "5. same-sign defects closer than dmin grid spacings are one: the k closest\n"
     "   to +-1/2 is kept (ties, the rule as k is a half-integer: smaller |Q^|).\n"
     "N_dp = min(N_plus, N_minus); net_charge = (N_plus - N_minus)/2, which is 0 on\n"
     "a torus unless defects are missed (a core whose cells all have q_J >= qth).\n"
     "method=plaquette: steps 2-5 replaced by the charge of every plaquette (the\n"
     "square of 4 neighbouring grid points, CCW, the same step rule; an exact\n"
     "count of half-turns, no ktol); each charged plaquette is a defect, placed at\n"
     "its corner holding a candidate (step 2), else at its corner of smallest\n"
     "|Q^|; no duplicate removal.  Without strain its charges add up to exactly\n"
     "zero (each grid step is in two plaquettes, once each way), so N_plus =\n"
     "N_minus.  T2 extrusions: extruded cells (no centroid) take part in neither\n"
     "the coarse-graining nor the candidates.",
     run_defects},
    {"field", "coarse-grained Q and velocity on the grid (for sticks and arrows)", field_keys,
     "x y Qxx Qxy q theta vx vy   (a blank line after each grid row)",
     "Grid and kernel as for defects; velocities as for corr: the saved dR_J/dt when\n"
     "the file has them (velocities=auto), else frame differences (NaN with one frame).\n"
     "Sticks: plot with vectors from (x, y) -+ l (cos theta, sin theta)/2.\n"
     "T2 extrusions: only live cells are coarse-grained; for v, only the cells\n"
     "alive in both frames of the difference.",
     run_field},
    {"snapshot", "one frame's cells as whole closed polygons with per-cell values",
     snapshot_keys,
     "cell x y q theta [cols...]\n"
     "  cols: q theta Qxx Qxy area perimeter shape_index sides s s_theta sxx sxy syy\n"
     "        dev_sxx dev_sxy dev_sigma pressure sigma_xy vx vy speed",
     "Each vertex is placed at the minimum image from the cell's centroid, so a cell\n"
     "cut by the box edge is drawn whole on the side of its centroid.  One block per\n"
     "cell, first vertex repeated, blocks separated by a blank line:\n"
     "  plot 'snap.tsv' using 2:3:4 with filledcurves closed fillcolor palette\n"
     "Extruded cells (T2) are skipped: no polygon, no centroid row.  vx, vy, speed\n"
     "as for corr: the saved dR_J/dt when the file has them (velocities=auto), else\n"
     "the difference to the next frame (NaN for a cell extruded before it).",
     run_snapshot},
    {"check", "scan every frame: a valid tissue, and its twisted (self-intersecting) cells",
     check_keys, "frame time cells twisted first_twisted (-1: none)",
     "Each frame is read as every command reads it (refused with exit 2 when it is\n"
     "not a tessellation of the box, trajio.h); then each cell's polygon, laid out\n"
     "by minimum-image edges, is tested for two non-adjacent edges that meet.  A\n"
     "last comment line gives the total.",
     run_check},
    {"vtk", "write frames as VTK PolyData (.vtp, one per frame) and a .pvd for ParaView",
     vtk_keys, "frame time file cells   (one row per file written)",
     "Each live cell is one polygon, whole around its centroid (unwrapped across the\n"
     "periodic and Lees-Edwards boundaries), with cell data: cell (index), q, director\n"
     "(cos theta, sin theta, 0), Qxx, Qxy, area, perimeter, shape_index, sides, sxx,\n"
     "sxy, syy (elastic stress, if the file has the model parameters) and velocity\n"
     "(as for corr: saved when the file has them, else frame differences, NaN for a\n"
     "cell extruded in between and absent with one frame).\n"
     "Files: DIR/BASE_KKKKKK.vtp and DIR/BASE.pvd, BASE the file name without .h5.\n"
     "Open the .pvd in ParaView: the frames become a time series.  docs/FORMAT.md.",
     run_vtk},
    {"summary", "one row: the steady-state summary of a run (means, errors, <v>, k_T1, T2s)",
     summary_keys,
     "from to frames twisted twisted_frames blocks, X X_se for each observable below,\n"
     "  cells_end N_T2,\n"
     "  v v_se tau n_t0, N_T1 k_T1 k_T1_se N, Y Y_se for fmax and gamma (/series),\n"
     "  Cv (cv=1)",
     "One program call per run for a sweep: the same numbers as obs mean=1 (X, X_se),\n"
     "velocity (v, v_se over the n_t0 origins; with saved velocities the instantaneous\n"
     "speed, tau = 0), t1rate (N_T1, k_T1, N = mean live\n"
     "cells) and corr summary=1 (Cv) over the same window.  k_T1_se: standard\n"
     "error of the rates of `blocks` contiguous blocks of frame intervals.\n"
     "cells_end: live cells in the window's last frame; N_T2: cells extruded\n"
     "during the window.  fmax, gamma: means over the /series rows inside the\n"
     "window (NaN without /series).  twisted: self-intersecting cells summed over\n"
     "the window's frames (mesh_simple.h, as vmanalyze check), twisted_frames: the\n"
     "frames that have any.  velocities= as for velocity and corr: v and Cv use the\n"
     "saved dR_J/dt when the file has them, frame differences otherwise.",
     run_summary},
    {"rheology", "the stress-strain curve of a shear run, G0, gamma_c, sigma_max, sigma_py",
     rheology_keys,
     "increment gamma time sigma_xy sigma_smooth q s t1_count   (summary=1: G0 G0_intercept\n"
     "  G0_points gamma_c gamma_half gamma_peak peak sigma_max sigma_py sigma_py_sd noise sigma0\n"
     "  points gamma_end dgamma shear_every)",
     "A shear run (vmsim shear_dgamma, shear_every; Appendix C) raises the strain right\n"
     "after recording the state, so the last sample of each strain is the relaxed\n"
     "state at the end of its increment: one point of the curve (a final increment\n"
     "cut short is dropped).  sigma_xy is the mean total shear stress over live\n"
     "cells (elastic plus active, obsdef.h).  G0: least-squares slope (free\n"
     "intercept) over 0 <= gamma <= g0_to.  sigma_s: running mean of sigma over\n"
     "|gamma' - gamma| <= smooth.  sigma_max = max sigma_s (at gamma_peak).\n"
     "sigma_py: mean of sigma over [py_from, py_to], sigma_py_sd its standard\n"
     "deviation; noise: the standard deviation of sigma_s there.  gamma_c: the first\n"
     "strain with sigma_s >= sigma_max - near noise: the peak's strain where there is\n"
     "a peak, the onset of the plateau where the stress rises into it; peak = 1 when\n"
     "sigma_max - sigma_py > near noise.  gamma_half: the first strain at which sigma_s\n"
     "has risen half-way from sigma_s(0) to sigma_max (src/analysis/rheology.h).",
     run_rheology},
    {"edges", "histogram of edge lengths over the window's frames", edges_keys,
     "l count density   (header: total_edges, below_0.01, below_0.03)",
     "Every edge of every frame in the window counts once (from its lower vertex\n"
     "index to the higher), its length the minimum-image distance of its vertices\n"
     "as the T1 test measures it.  Bin k holds floor(length / bin) = k, from 0 to\n"
     "the longest edge; density integrates to 1.  below_X counts the edges shorter\n"
     "than X = 0.01 (vmsim's default t1_threshold) and 0.03.  T2 extrusions: an\n"
     "extruded cell's two freed vertices have no edges (3 edges per live cell).",
     run_edges},
    {"synth", "write FILE.h5: a synthetic trajectory with known answers (for tests)", synth_keys,
     "(writes FILE, prints nothing)",
     "Frame k is the tissue moved rigidly by (vx, vy) t_k; Q is fixed per cell.\n"
     "Answers known in closed form: <v> = |(vx, vy)|, C_v = 1, C_Q = 1 for uniform Q,\n"
     "the planted defects, k_T1 = t1_per_frame / (dt N), and for hexagons s = 0,\n"
     "<P> = sqrt(8 sqrt 3), <T> = Kp (2 <P> - 2 P0).  t2=K: K cells, shrunk to\n"
     "triangles in frame 0, are extruded between frames 0 and 1 (Q set to 0);\n"
     "the motion is rigid again from frame 1 on.",
     run_synth},
    {NULL, NULL, NULL, NULL, NULL, NULL},
};

static void help_all(FILE *o)
{
    fprintf(o, "usage: vmanalyze COMMAND FILE.h5 [key=value ...]\n"
               "       vmanalyze COMMAND --help\n"
               "       vmanalyze --version\n\n"
               "Measurements on a vmsim trajectory, as TSV on stdout ('#' comment lines, one\n"
               "header line, rows).  Time windows: from=T to=T (inside the run); one frame:\n"
               "frame=K (negative counts from the end).  Exit 0 ok, 2 bad input, 1 other\n"
               "failure; on failure nothing is written to stdout.\n\ncommands:\n");
    for (const cmd_t *c = commands; c->name; c++) fprintf(o, "  %-9s %s\n", c->name, c->summary);
}

static void help_cmd(FILE *o, const cmd_t *c)
{
    fprintf(o, "usage: vmanalyze %s FILE.h5 [key=value ...]\n\n%s\n\nkeys (default):\n", c->name,
            c->summary);
    for (const key_t_ *k = c->keys; k->key; k++)
        fprintf(o, "  %-13s %-26s %s\n", k->key, k->def[0] ? k->def : "-", k->help);
    fprintf(o, "\ncolumns:\n  %s\n\n%s\n", c->columns, c->notes);
    if (c->run == run_obs || c->run == run_summary) {
        /* the observables, from the one table (src/core/obsdef.h) */
        fprintf(o, "\nobservables (where: frames = recomputed from the frames, series = /series):\n");
        for (int i = 0; i < OBSDEF_COUNT; i++) {
            const obsdef_t *d = &obsdef_table[i];
            fprintf(o, "  %-13s %s [%s; %s%s%s]\n                %s\n", d->name, d->meaning,
                    d->units, d->where & OBSDEF_FRAME ? "frames" : "",
                    d->where == (OBSDEF_FRAME | OBSDEF_SERIES) ? ", " : "",
                    d->where & OBSDEF_SERIES ? "series" : "", d->how);
        }
    }
}

int main(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        help_all(argc < 2 ? stderr : stdout);
        return argc < 2 ? AN_EINPUT : AN_OK;
    }
    if (!strcmp(argv[1], "--version")) {
        printf("vmanalyze %s (git commit %s, reads trajectory format %d.x)\n", VM_VERSION,
               VM_GIT_COMMIT, TRAJ_FORMAT);
        return AN_OK;
    }
    const cmd_t *cmd = NULL;
    for (const cmd_t *c = commands; c->name; c++)
        if (!strcmp(c->name, argv[1])) cmd = c;
    if (!cmd) {
        fprintf(stderr, "vmanalyze: %s: unknown command (see vmanalyze --help)\n", argv[1]);
        return AN_EINPUT;
    }
    for (int i = 2; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            help_cmd(stdout, cmd);
            return AN_OK;
        }
    if (argc < 3 || strchr(argv[2], '=')) {
        fprintf(stderr, "vmanalyze %s: FILE: missing (usage: vmanalyze %s FILE.h5 [key=value ...])\n",
                cmd->name, cmd->name);
        return AN_EINPUT;
    }
    args_t a = {argv[2], 0, {0}, {0}, argc, argv};
    static char kbuf[MAXKV][128];
    for (int i = 3; i < argc; i++) {
        const char *eq = strchr(argv[i], '=');
        if (!eq || eq == argv[i]) {
            fprintf(stderr, "vmanalyze %s: '%s' is not key=value\n", cmd->name, argv[i]);
            return AN_EINPUT;
        }
        size_t kl = (size_t)(eq - argv[i]);
        if (a.n >= MAXKV || kl >= sizeof kbuf[0]) {
            fprintf(stderr, "vmanalyze %s: too many or too long keys\n", cmd->name);
            return AN_EINPUT;
        }
        memcpy(kbuf[a.n], argv[i], kl);
        kbuf[a.n][kl] = '\0';
        int known = 0;
        for (const key_t_ *k = cmd->keys; k->key; k++) known |= !strcmp(k->key, kbuf[a.n]);
        if (cmd->run == run_synth) known = 1; /* model keys are checked by params_set */
        if (!known) {
            const char *names[64], *near;
            int nn = 0;
            for (const key_t_ *k = cmd->keys; k->key && nn < 63; k++) names[nn++] = k->key;
            names[nn] = NULL;
            near = params_closest(kbuf[a.n], names);
            fprintf(stderr, "vmanalyze %s: %s: unknown key%s%s%s (see vmanalyze %s --help)\n",
                    cmd->name, kbuf[a.n], near ? ", did you mean " : "", near ? near : "",
                    near ? "?" : "", cmd->name);
            return AN_EINPUT;
        }
        for (int j = 0; j < a.n; j++)
            if (!strcmp(a.key[j], kbuf[a.n])) {
                fprintf(stderr, "vmanalyze %s: %s: given twice\n", cmd->name, kbuf[a.n]);
                return AN_EINPUT;
            }
        a.key[a.n] = kbuf[a.n];
        a.val[a.n] = eq + 1;
        a.n++;
    }
    FILE *tmp = tmpfile();
    if (!tmp) {
        fprintf(stderr, "vmanalyze %s: cannot create a temporary file for the output\n",
                cmd->name);
        return AN_EFAIL;
    }
    char err[ERRLEN] = "";
    int rc = cmd->run(&a, tmp, err, sizeof err);
    if (rc == AN_OK && ferror(tmp)) {
        snprintf(err, sizeof err, "cannot write the output (disk full?)");
        rc = AN_EFAIL;
    }
    if (rc != AN_OK) {
        fclose(tmp);
        fprintf(stderr, "vmanalyze %s: %s\n", cmd->name, err[0] ? err : "failed");
        return rc == AN_EINPUT ? AN_EINPUT : AN_EFAIL;
    }
    rewind(tmp);
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, tmp)) > 0)
        if (fwrite(buf, 1, n, stdout) != n) break;
    fclose(tmp);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "vmanalyze %s: cannot write to stdout\n", cmd->name);
        return AN_EFAIL;
    }
    return AN_OK;
}
