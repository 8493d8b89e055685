/* Analysis library: reading frames and windows, observables with closed
 * forms on the hexagonal tissue, block statistics, velocities across the
 * periodic and Lees-Edwards boundaries, T1 counts, snapshot polygons. */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "frames.h"
#include "geom.h"
#include "observables.h"
#include "snapshot.h"
#include "stats.h"
#include "synth.h"
#include "t1rate.h"
#include "velocity.h"

#include "coarse.h"
#include "correlations.h"
#include "defects.h"

#include <gsl/gsl_rng.h>
#include <hdf5.h>
#include <stdlib.h>
#include <unistd.h>

static char err[512];
static char dir[256];

static const char *tmp_path(const char *name)
{
    static char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return p;
}

/* Write a synthetic trajectory; returns its path (static buffer). */
static const char *write_synth(const char *name, const synth_t *s)
{
    const char *p = tmp_path(name);
    int rc = synth_write(p, s, err, sizeof err);
    CHECK(rc == AN_OK, "synth_write %s: %s", name, err);
    return p;
}

/* ---- frames ---- */

static void missing_datasets_are_named(void)
{
    const char *ds[] = {"time", "box", "vertices", "cell_vertices", "Q"};
    for (int i = 0; i < 5; i++) {
        synth_t s;
        synth_defaults(&s);
        s.N = 30;
        snprintf(s.drop, sizeof s.drop, "%s", ds[i]);
        const char *p = write_synth("drop.h5", &s);
        frames_t *f;
        int rc = frames_open(p, 0, &f, err, sizeof err);
        char want[64];
        snprintf(want, sizeof want, "/frames/%s: missing", ds[i]);
        CHECK(rc == AN_EINPUT && strstr(err, want), "%s: rc %d, '%s'", ds[i], rc, err);
        remove(p);
    }
    /* t1_count only when asked for */
    synth_t s;
    synth_defaults(&s);
    s.N = 30;
    snprintf(s.drop, sizeof s.drop, "t1_count");
    const char *p = write_synth("drop.h5", &s);
    frames_t *f = NULL;
    CHECK(frames_open(p, 0, &f, err, sizeof err) == AN_OK && f && !f->t1, "%s", err);
    frames_close(f);
    int rc = frames_open(p, FRAMES_NEED_T1, &f, err, sizeof err);
    CHECK(rc == AN_EINPUT && strstr(err, "/frames/t1_count: missing"), "rc %d '%s'", rc, err);
    remove(p);
    rc = frames_open(tmp_path("nonexistent.h5"), 0, &f, err, sizeof err);
    CHECK(rc == AN_EINPUT && strstr(err, "nonexistent.h5"), "rc %d '%s'", rc, err);
    /* a missing parameter attribute */
    snprintf(s.drop, sizeof s.drop, "Kp");
    p = write_synth("drop.h5", &s);
    CHECK(frames_open(p, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    mech_params_t mp;
    double alpha;
    rc = frames_params(f, &mp, &alpha, err, sizeof err);
    CHECK(rc == AN_EINPUT && strstr(err, "attribute Kp"), "rc %d '%s'", rc, err);
    frames_close(f);
    remove(p);
}

static void windows_and_frame_indices(void)
{
    synth_t s;
    synth_defaults(&s);
    s.N = 30;
    s.frames = 11;
    s.t0 = 100.0;
    s.dt = 10.0;
    const char *p = write_synth("win.h5", &s);
    frames_t *f;
    CHECK(frames_open(p, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    int k0 = -1, k1 = -1;
    CHECK(frames_window(f, 0, 0, 0, 0, &k0, &k1, err, sizeof err) == AN_OK && k0 == 0 && k1 == 10,
          "whole run: %d %d", k0, k1);
    CHECK(frames_window(f, 1, 125, 1, 160, &k0, &k1, err, sizeof err) == AN_OK && k0 == 3 &&
              k1 == 6,
          "[125,160]: %d %d", k0, k1);
    CHECK(frames_window(f, 1, 130, 1, 130, &k0, &k1, err, sizeof err) == AN_OK && k0 == 3 &&
              k1 == 3,
          "one frame: %d %d", k0, k1);
    int rc = frames_window(f, 1, 500, 0, 0, &k0, &k1, err, sizeof err);
    CHECK(rc == AN_EINPUT && strncmp(err, "from:", 5) == 0, "from past the end: '%s'", err);
    rc = frames_window(f, 0, 0, 1, 50, &k0, &k1, err, sizeof err);
    CHECK(rc == AN_EINPUT && strncmp(err, "to:", 3) == 0, "to before the start: '%s'", err);
    rc = frames_window(f, 1, 160, 1, 120, &k0, &k1, err, sizeof err);
    CHECK(rc == AN_EINPUT && strncmp(err, "to:", 3) == 0, "reversed: '%s'", err);
    rc = frames_window(f, 1, 121, 1, 129, &k0, &k1, err, sizeof err);
    CHECK(rc == AN_EINPUT, "no frame inside: '%s'", err);
    int k;
    CHECK(frames_index(f, -1, &k, err, sizeof err) == AN_OK && k == 10, "-1 -> %d", k);
    CHECK(frames_index(f, 0, &k, err, sizeof err) == AN_OK && k == 0, "0 -> %d", k);
    CHECK(frames_index(f, -11, &k, err, sizeof err) == AN_OK && k == 0, "-11 -> %d", k);
    CHECK(frames_index(f, 11, &k, err, sizeof err) == AN_EINPUT && strncmp(err, "frame:", 6) == 0,
          "11: '%s'", err);
    CHECK(frames_index(f, -12, &k, err, sizeof err) == AN_EINPUT, "-12");
    CHECK(frames_load(f, 4, err, sizeof err) == AN_OK && f->k == 4 && f->t == 140.0,
          "load 4: %s", err);
    frames_close(f);
    remove(p);
}

/* ---- observables ---- */

static void hexagonal_closed_forms(void)
{
    /* unit hexagons: P = sqrt(8 sqrt 3); every cell alike, isotropic */
    double A0s[2] = {1.0, 0.8};
    for (int t = 0; t < 2; t++) {
        synth_t s;
        synth_defaults(&s);
        s.hex_cols = 6;
        s.hex_rows = 4;
        s.frames = 1;
        s.q0 = 0.3;
        s.theta0 = 0.4;
        s.params.A0 = A0s[t];
        s.params.Kp = 0.1;
        s.params.Ka = 1.0;
        s.params.P0 = -0.5;
        s.params.alpha = -1.5;
        const char *p = write_synth("hex.h5", &s);
        frames_t *f;
        CHECK(frames_open(p, FRAMES_NEED_T1, &f, err, sizeof err) == AN_OK, "%s", err);
        CHECK(frames_load(f, 0, err, sizeof err) == AN_OK, "%s", err);
        mech_params_t mp;
        double alpha;
        CHECK(frames_params(f, &mp, &alpha, err, sizeof err) == AN_OK, "%s", err);
        CHECK(mp.A0 == A0s[t] && alpha == -1.5, "attributes read back");
        obs_ws_t *w = obs_ws_alloc(f->N, f->V);
        obs_t o;
        CHECK(obs_compute(w, f->m, f->Qxx, f->Qxy, &mp, alpha, &o, err, sizeof err) == AN_OK,
              "%s", err);
        double P = sqrt(8.0 * sqrt(3.0)), A = 1.0, T = mp.Kp * (2.0 * P - 2.0 * mp.P0);
        double Qxy = 0.3 / sqrt(2.0) * sin(0.8);
        CHECK_CLOSE(o.shape_index, P / sqrt(A0s[t]), 1e-12);
        CHECK_CLOSE(o.shape_index * sqrt(A0s[t]), 3.7224194364, 1e-9);
        CHECK(fabs(o.s) < 1e-12, "s = %g", o.s);
        CHECK_CLOSE(o.q, 0.3, 1e-12);
        CHECK_CLOSE(o.tension, T, 1e-12);
        CHECK(fabs(o.dev_sigma_el) < 1e-12, "dev sigma = %g", o.dev_sigma_el);
        CHECK_CLOSE(o.sigma_xy, alpha * Qxy, 1e-12);
        double E = 0.5 * f->N * (mp.Ka * (A - mp.A0) * (A - mp.A0) + mp.Kp * (P - mp.P0) * (P - mp.P0));
        CHECK_CLOSE(o.energy, E, 1e-12);
        /* sigma_el = Ka (A - A0) I + T P / (4 A) I for every cell */
        double iso = mp.Ka * (A - mp.A0) + T * P / (4.0 * A);
        int ip = obs_cell_index("pressure"), ia = obs_cell_index("area"),
            ish = obs_cell_index("shape_index"), isides = obs_cell_index("sides");
        CHECK(ip >= 0 && ia >= 0 && ish >= 0 && obs_cell_index("nonsense") == -1, "names");
        for (int c = 0; c < f->N; c++) {
            CHECK_CLOSE(w->sxx[c], iso, 1e-12);
            CHECK_CLOSE(w->syy[c], iso, 1e-12);
            CHECK(fabs(w->sxy[c]) < 1e-12, "sxy[%d] = %g", c, w->sxy[c]);
            CHECK_CLOSE(obs_cell_value(w, f->m, f->Qxx, f->Qxy, alpha, ip, c), -iso, 1e-12);
            CHECK_CLOSE(obs_cell_value(w, f->m, f->Qxx, f->Qxy, alpha, ia, c), 1.0, 1e-12);
            CHECK_CLOSE(obs_cell_value(w, f->m, f->Qxx, f->Qxy, alpha, ish, c), P, 1e-12);
            CHECK(obs_cell_value(w, f->m, f->Qxx, f->Qxy, alpha, isides, c) == 6.0, "sides");
        }
        obs_ws_free(w);
        frames_close(f);
        remove(p);
    }
}

static void observables_match_per_cell_values(void)
{
    /* a random sheared tissue: the tissue means are the means of the
     * per-cell quantities, and the director angle reproduces Q */
    synth_t s;
    synth_defaults(&s);
    s.N = 200;
    s.gamma = 0.25;
    s.frames = 1;
    s.qmode = SYNTH_Q_RANDOM;
    s.params.alpha = -0.7;
    const char *p = write_synth("rnd.h5", &s);
    frames_t *f;
    CHECK(frames_open(p, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    CHECK(frames_load(f, 0, err, sizeof err) == AN_OK, "%s", err);
    CHECK_CLOSE(f->m->box.gamma, 0.25, 1e-15);
    mech_params_t mp;
    double alpha;
    frames_params(f, &mp, &alpha, err, sizeof err);
    obs_ws_t *w = obs_ws_alloc(f->N, f->V);
    obs_t o;
    CHECK(obs_compute(w, f->m, f->Qxx, f->Qxy, &mp, alpha, &o, err, sizeof err) == AN_OK, "%s",
          err);
    CHECK_CLOSE(o.gamma, 0.25, 1e-15);
    const char *names[4] = {"q", "s", "dev_sigma", "sigma_xy"};
    double want[4] = {o.q, o.s, o.dev_sigma_el, o.sigma_xy}, area = 0;
    for (int i = 0; i < 4; i++) {
        int q = obs_cell_index(names[i]);
        double m = 0;
        for (int c = 0; c < f->N; c++) m += obs_cell_value(w, f->m, f->Qxx, f->Qxy, alpha, q, c);
        CHECK_CLOSE(m / f->N, want[i], 1e-12);
    }
    CHECK(o.s > 0.05, "a sheared random tissue is anisotropic: s = %g", o.s);
    for (int c = 0; c < f->N; c++) {
        double th = obs_cell_value(w, f->m, f->Qxx, f->Qxy, alpha, obs_cell_index("theta"), c);
        double q = obs_cell_value(w, f->m, f->Qxx, f->Qxy, alpha, obs_cell_index("q"), c);
        CHECK(th > -1.5707963267948966 - 1e-15 && th <= 1.5707963267948966 + 1e-15, "theta %g", th);
        CHECK_CLOSE(q / sqrt(2.0) * cos(2 * th), f->Qxx[c], 1e-12);
        CHECK_CLOSE(q / sqrt(2.0) * sin(2 * th), f->Qxy[c], 1e-12);
        area += w->mw->area[c];
    }
    CHECK_CLOSE(area, f->m->box.Lx * f->m->box.Ly, 1e-10);
    obs_ws_free(w);
    frames_close(f);
    remove(p);
}

static void block_statistics(void)
{
    double x[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}, m, se;
    int nb;
    stats_block_mean(x, 12, 3, &m, &se, &nb);
    /* blocks 1-4, 5-8, 9-12: means 2.5, 6.5, 10.5; sd of means 4 */
    CHECK_CLOSE(m, 6.5, 1e-15);
    CHECK(nb == 3, "nb %d", nb);
    CHECK_CLOSE(se, 4.0 / sqrt(3.0), 1e-14);
    stats_block_mean(x, 12, 100, &m, &se, &nb);
    CHECK(nb == 12, "capped at n: %d", nb);
    stats_mean_se(x, 12, &m, &se);
    CHECK_CLOSE(se, sqrt(13.0 / 12.0), 1e-14);
    stats_block_mean(x, 1, 10, &m, &se, &nb);
    CHECK(nb == 1 && isnan(se) && m == 1.0, "one sample");
    /* unequal blocks: 7 samples in 3 blocks of 2, 2, 3 */
    double y[7] = {0, 0, 1, 1, 2, 2, 2};
    stats_block_mean(y, 7, 3, &m, &se, &nb);
    CHECK_CLOSE(m, 8.0 / 7.0, 1e-15);
    CHECK_CLOSE(se, 1.0 / sqrt(3.0), 1e-14);
}

/* ---- velocities ---- */

static void min_image_agrees_with_core(void)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    double gammas[4] = {0.0, 0.3, -0.45, 1.7};
    for (int g = 0; g < 4; g++) {
        box_t b = box_make(7.0, 5.0, gammas[g]);
        for (int i = 0; i < 20000; i++) {
            double x1 = 7.0 * gsl_rng_uniform(r), y1 = 5.0 * gsl_rng_uniform(r);
            double x2 = 7.0 * gsl_rng_uniform(r), y2 = 5.0 * gsl_rng_uniform(r);
            double dx = x2 - x1, dy = y2 - y1, ex = dx, ey = dy;
            geom_min_image_wrapped(&b, &dx, &dy);
            box_min_image_far(&b, &ex, &ey);
            CHECK(fabs(dx - ex) < 1e-12 && fabs(dy - ey) < 1e-12,
                  "gamma %g: (%g,%g) vs (%g,%g)", gammas[g], dx, dy, ex, ey);
            if (fabs(dx - ex) > 1e-12) break;
        }
    }
    gsl_rng_free(r);
}

static void translation_across_boundaries(void)
{
    /* a rigidly moving tissue crossing the periodic boundary many times,
     * plain and Lees-Edwards: unwrapped displacements and <v> exact */
    double gam[2] = {0.0, 0.35};
    for (int g = 0; g < 2; g++) {
        synth_t s;
        synth_defaults(&s);
        s.N = 100;
        s.gamma = gam[g];
        s.frames = 21;
        s.dt = 0.5;
        s.vx = 3.1;
        s.vy = -4.3; /* 2.15 box heights over the run */
        const char *p = write_synth("move.h5", &s);
        frames_t *f;
        CHECK(frames_open(p, 0, &f, err, sizeof err) == AN_OK, "%s", err);
        int N = f->N, nf = f->F;
        double *ux = malloc(sizeof(double) * (size_t)N * nf), *uy = malloc(sizeof(double) * (size_t)N * nf);
        CHECK(vel_unwrap(f, 0, nf - 1, ux, uy, err, sizeof err) == AN_OK, "%s", err);
        double worst = 0;
        for (int k = 0; k < nf; k++)
            for (int c = 0; c < N; c++) {
                double ex = ux[c] + s.vx * k * s.dt - ux[(size_t)k * N + c];
                double ey = uy[c] + s.vy * k * s.dt - uy[(size_t)k * N + c];
                worst = fmax(worst, fmax(fabs(ex), fabs(ey)));
            }
        CHECK(worst < 1e-9, "gamma %g: unwrapped positions off by %g", gam[g], worst);
        int o[10];
        int n = vel_origins(0, nf - 1, 4, 10, o);
        CHECK(n == 10 && o[0] == 0 && o[9] == 16, "origins: n %d, last %d", n, o[n - 1]);
        for (int i = 1; i < n; i++) CHECK(o[i] > o[i - 1], "origins increase");
        double v[21], taum;
        CHECK(vel_mean_speed(f, n, o, 4, v, &taum, err, sizeof err) == AN_OK, "%s", err);
        double speed = hypot(s.vx, s.vy);
        for (int i = 0; i < n; i++) CHECK_CLOSE(v[i], speed, 1e-10);
        CHECK_CLOSE(taum, 2.0, 1e-12);
        /* every frame an origin: snapshots are recycled (lag + 1 of them) */
        int oa[21];
        int na = vel_origins(0, nf - 1, 3, 21, oa);
        CHECK(na == 18, "all origins: %d", na);
        CHECK(vel_mean_speed(f, na, oa, 3, v, &taum, err, sizeof err) == AN_OK, "%s", err);
        for (int i = 0; i < na; i++) CHECK_CLOSE(v[i], speed, 1e-10);
        CHECK_CLOSE(taum, 1.5, 1e-12);
        /* instantaneous velocities, forward and (last frame) backward */
        vel_ws_t *w = vel_ws_alloc(N);
        int ks[4] = {0, 1, 2, nf - 1};
        for (int i = 0; i < 4; i++) {
            CHECK(vel_frame(w, f, ks[i], err, sizeof err) == AN_OK, "%s", err);
            CHECK(w->t == ks[i] * s.dt, "frame time");
            for (int c = 0; c < N; c++) {
                CHECK(fabs(w->vx[c] - s.vx) < 1e-9 && fabs(w->vy[c] - s.vy) < 1e-9,
                      "frame %d cell %d: v = (%g, %g)", ks[i], c, w->vx[c], w->vy[c]);
                if (fabs(w->vx[c] - s.vx) > 1e-9) break;
            }
        }
        /* the centroids handed back are those of the frame asked for */
        CHECK(frames_load(f, nf - 1, err, sizeof err) == AN_OK, "%s", err);
        CHECK(memcmp(f->cx, w->cx, sizeof(double) * (size_t)N) == 0, "centroids of frame");
        vel_ws_free(w);
        free(ux);
        free(uy);
        frames_close(f);
        remove(p);
    }
    CHECK(vel_origins(0, 3, 4, 10, NULL) == 0, "lag longer than the window");
    int o[10];
    CHECK(vel_origins(5, 9, 2, 10, o) == 3 && o[0] == 5 && o[2] == 7, "all origins when few");
    CHECK(vel_origins(5, 9, 2, 1, o) == 1 && o[0] == 5, "one origin");
}

/* ---- T1 counts ---- */

static void known_number_of_t1s(void)
{
    synth_t s;
    synth_defaults(&s);
    s.N = 300;
    s.frames = 5;
    s.dt = 2.0;
    s.t1_per_frame = 6;
    s.vx = 0.7; /* moving, so that contacts are found through the box edge too */
    const char *p = write_synth("t1.h5", &s);
    frames_t *f;
    CHECK(frames_open(p, FRAMES_NEED_T1, &f, err, sizeof err) == AN_OK, "%s", err);
    CHECK(f->t1[0] == 0 && f->t1[4] == 24, "t1_count %lld .. %lld", f->t1[0], f->t1[4]);
    double k = t1rate_rate(f->t1[4] - f->t1[0], f->time[4] - f->time[0], f->N);
    CHECK_CLOSE(k, 24.0 / (8.0 * 300.0), 1e-15);
    mech_ws_t *mw = mech_ws_alloc(f->N, f->V);
    t1rate_contacts_t *a = t1rate_contacts_alloc(f->N), *b = t1rate_contacts_alloc(f->N);
    long total = 0;
    for (int i = 0; i < f->F; i++) {
        CHECK(frames_load(f, i, err, sizeof err) == AN_OK, "%s", err);
        t1rate_contacts(b, f->m, mw);
        if (i > 0) {
            long n = t1rate_new_contacts(a, b);
            CHECK(n == f->t1[i] - f->t1[i - 1], "frame %d: %ld new contacts, %lld T1s", i, n,
                  f->t1[i] - f->t1[i - 1]);
            CHECK(t1rate_new_contacts(b, b) == 0, "nothing new against itself");
            total += n;
        }
        t1rate_contacts_t *t = a;
        a = b;
        b = t;
    }
    CHECK(total == 24, "total %ld", total);
    /* the contact lists are symmetric and sorted */
    for (int c = 0; c < a->N; c++)
        for (int j = 0; j < a->nn[c]; j++) {
            int d = a->nbr[c * MESH_KMAX + j], found = 0;
            if (j) CHECK(a->nbr[c * MESH_KMAX + j - 1] < d, "sorted");
            for (int i = 0; i < a->nn[d]; i++) found |= a->nbr[d * MESH_KMAX + i] == c;
            CHECK(found, "contact %d-%d one-sided", c, d);
        }
    t1rate_contacts_free(a);
    t1rate_contacts_free(b);
    mech_ws_free(mw);
    frames_close(f);
    remove(p);
}

/* ---- snapshots ---- */

static void polygons_are_whole(void)
{
    synth_t s;
    synth_defaults(&s);
    s.N = 150;
    s.gamma = 0.2;
    s.frames = 1;
    const char *p = write_synth("snap.h5", &s);
    frames_t *f;
    CHECK(frames_open(p, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    CHECK(frames_load(f, 0, err, sizeof err) == AN_OK, "%s", err);
    mech_ws_t *mw = mech_ws_alloc(f->N, f->V);
    mech_geometry(f->m, mw);
    double px[MESH_KMAX], py[MESH_KMAX], Lx = f->m->box.Lx, Ly = f->m->box.Ly;
    int outside = 0;
    for (int c = 0; c < f->N; c++) {
        int n = snap_polygon(f->m, c, f->cx[c], f->cy[c], px, py);
        CHECK(n == f->m->nv[c], "n");
        /* plain shoelace on the returned coordinates: no minimum image */
        double a2 = 0, sx = 0, sy = 0;
        for (int j = 0; j < n; j++) {
            int k = (j + 1) % n;
            double cr = px[j] * py[k] - px[k] * py[j];
            a2 += cr;
            sx += (px[j] + px[k]) * cr;
            sy += (py[j] + py[k]) * cr;
        }
        CHECK_CLOSE(0.5 * a2, mw->area[c], 1e-9);
        CHECK_CLOSE(sx / (3 * a2), f->cx[c], 1e-9);
        CHECK_CLOSE(sy / (3 * a2), f->cy[c], 1e-9);
        CHECK(f->cx[c] >= 0 && f->cx[c] < Lx && f->cy[c] >= 0 && f->cy[c] < Ly, "centroid in box");
        for (int j = 0; j < n; j++) outside |= px[j] < 0 || px[j] > Lx || py[j] < 0 || py[j] > Ly;
    }
    CHECK(outside, "some cell should stick out of the box");
    mech_ws_free(mw);
    frames_close(f);
    remove(p);
}


/* ---- fuzzed frames ---- */

/* Overwrite one element of /frames/<name> (frame 0) in place. */
static void poke(const char *path, const char *name, int is_int, hsize_t i, hsize_t j, double v)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    char full[64];
    snprintf(full, sizeof full, "/frames/%s", name);
    hid_t d = H5Dopen2(f, full, H5P_DEFAULT);
    hsize_t start[3] = {0, i, j}, cnt[3] = {1, 1, 1};
    hid_t fs = H5Dget_space(d);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, cnt, NULL);
    hid_t ms = H5Screate_simple(3, cnt, NULL);
    int iv = (int)v;
    H5Dwrite(d, is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT,
             is_int ? (const void *)&iv : (const void *)&v);
    H5Sclose(ms);
    H5Sclose(fs);
    H5Dclose(d);
    H5Fclose(f);
}

static void corrupt_frames_fail_cleanly(void)
{
    /* random damage to the cell lists, positions and Q: every analysis
     * either works or says AN_EINPUT; never a crash (run under SAN=1) */
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    int ok = 0, refused = 0;
    for (int it = 0; it < 60; it++) {
        synth_t s;
        synth_defaults(&s);
        s.N = 40;
        s.frames = 2;
        s.seed = (unsigned long)it + 1;
        s.qmode = SYNTH_Q_RANDOM;
        const char *p = write_synth("fuzz.h5", &s);
        int V = 80, N = 40;
        for (int hit = 0; hit < 1 + it % 3; hit++) {
            int kind = (int)gsl_rng_uniform_int(r, 5);
            hsize_t c = gsl_rng_uniform_int(r, (unsigned long)N), j = gsl_rng_uniform_int(r, 7);
            if (kind == 0) poke(p, "cell_vertices", 1, c, j, (double)gsl_rng_uniform_int(r, (unsigned long)V + 4) - 2);
            else if (kind == 1) poke(p, "cell_vertices", 1, c, j, -1);
            else if (kind == 2) poke(p, "vertices", 0, gsl_rng_uniform_int(r, (unsigned long)V), j % 2, 1e6 * (gsl_rng_uniform(r) - 0.5));
            else if (kind == 3) poke(p, "vertices", 0, gsl_rng_uniform_int(r, (unsigned long)V), j % 2, NAN);
            else poke(p, "Q", 0, c, j % 2, it % 2 ? INFINITY : 1e3);
        }
        frames_t *f;
        CHECK(frames_open(p, 0, &f, err, sizeof err) == AN_OK, "%s", err);
        int rc = frames_load(f, 0, err, sizeof err);
        CHECK(rc == AN_OK || rc == AN_EINPUT, "frames_load rc %d", rc);
        if (rc == AN_OK) {
            mech_params_t mp;
            double alpha;
            frames_params(f, &mp, &alpha, err, sizeof err);
            obs_ws_t *w = obs_ws_alloc(f->N, f->V);
            obs_t o;
            int r2 = obs_compute(w, f->m, f->Qxx, f->Qxy, &mp, alpha, &o, err, sizeof err);
            CHECK(r2 == AN_OK || r2 == AN_EINPUT, "obs rc %d", r2);
            for (int c = 0; c < f->N; c++) {
                CHECK(f->cx[c] >= 0 && f->cx[c] < f->m->box.Lx && f->cy[c] >= 0 &&
                          f->cy[c] < f->m->box.Ly,
                      "centroid %d outside the box", c);
                double px[MESH_KMAX], py[MESH_KMAX];
                snap_polygon(f->m, c, f->cx[c], f->cy[c], px, py);
            }
            defects_params_t dp;
            defects_params_default(&dp);
            dp.nx = dp.ny = 8;
            defects_ws_t *dw = defects_ws_alloc(8, 8);
            const defect_t *d;
            int np, nm;
            defects_find(dw, &dp, &f->m->box, f->N, f->cx, f->cy, f->Qxx, f->Qxy, &d, &np, &nm);
            corr_ws_t *cw = corr_ws_alloc(f->N, 1.0, 3.0);
            double cv[3], cq[3];
            corr_frame(cw, &f->m->box, f->cx, f->cy, f->cx, f->cy, f->Qxx, f->Qxy, cv, cq, NULL);
            t1rate_contacts_t *ct = t1rate_contacts_alloc(f->N);
            t1rate_contacts(ct, f->m, w->mw);
            t1rate_contacts_free(ct);
            corr_ws_free(cw);
            defects_ws_free(dw);
            obs_ws_free(w);
            ok++;
        } else {
            refused++;
        }
        frames_close(f);
        remove(p);
    }
    /* most damage breaks the tiling, which the reader refuses (trajio.h);
     * large finite Q and harmless list damage still load and are analysed */
    CHECK(refused > 10 && ok > 2, "fuzz: %d analysed, %d refused", ok, refused);
    gsl_rng_free(r);
}

int main(void)
{
    const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(dir, sizeof dir, "%s/test_analysis.XXXXXX", base);
    if (!mkdtemp(dir)) {
        printf("FAIL: test_analysis: cannot make a temporary directory\n");
        return 1;
    }
    RUN(missing_datasets_are_named);
    RUN(windows_and_frame_indices);
    RUN(hexagonal_closed_forms);
    RUN(observables_match_per_cell_values);
    RUN(block_statistics);
    RUN(min_image_agrees_with_core);
    RUN(translation_across_boundaries);
    RUN(known_number_of_t1s);
    RUN(polygons_are_whole);
    RUN(corrupt_frames_fail_cleanly);
    rmdir(dir);
    TESTS_DONE();
}
