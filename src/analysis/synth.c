#include "synth.h"

#include "anerr.h"
#include "trajio.h"
#include "voronoi.h"

#include <gsl/gsl_rng.h>
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SYN_PI 3.14159265358979323846

void synth_defaults(synth_t *s)
{
    memset(s, 0, sizeof *s);
    s->N = 100;
    s->seed = 1;
    s->frames = 3;
    s->t0 = 0.0;
    s->dt = 1.0;
    s->qmode = SYNTH_Q_UNIFORM;
    s->q0 = 0.5;
    s->p1x = s->p1y = s->p2x = s->p2y = -1.0;
    s->core = 1.0;
    params_defaults(&s->params);
}

static void set_q(double q, double theta, double *qxx, double *qxy)
{
    *qxx = q / sqrt(2.0) * cos(2.0 * theta);
    *qxy = q / sqrt(2.0) * sin(2.0 * theta);
}

/* Q of every cell from its centroid in mesh m (t = 0). */
static void make_q(const synth_t *s, const mesh_t *m, double *Qxx, double *Qxy)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, s->seed + 1000003UL);
    double Lx = m->box.Lx, Ly = m->box.Ly;
    double p1x = s->p1x >= 0 ? s->p1x : 0.3 * Lx, p1y = s->p1y >= 0 ? s->p1y : 0.5 * Ly;
    double p2x = s->p2x >= 0 ? s->p2x : 0.7 * Lx, p2y = s->p2y >= 0 ? s->p2y : 0.5 * Ly;
    for (int c = 0; c < m->N; c++) {
        double x, y;
        mesh_cell_centroid(m, c, &x, &y);
        switch (s->qmode) {
        case SYNTH_Q_UNIFORM: set_q(s->q0, s->theta0, &Qxx[c], &Qxy[c]); break;
        case SYNTH_Q_RANDOM: set_q(s->q0, SYN_PI * gsl_rng_uniform(r), &Qxx[c], &Qxy[c]); break;
        case SYNTH_Q_DEFECTS: {
            double a1 = atan2(y - p1y, x - p1x), a2 = atan2(y - p2y, x - p2x);
            double d1 = hypot(x - p1x, y - p1y), d2 = hypot(x - p2x, y - p2y);
            double d = d1 < d2 ? d1 : d2;
            double q = s->q0 * (d < s->core ? d / s->core : 1.0);
            set_q(q, s->theta0 + 0.5 * (a1 - a2), &Qxx[c], &Qxy[c]);
            break;
        }
        }
    }
    gsl_rng_free(r);
}

/* Up to n T1 flips on m, no cell touched twice; returns how many. */
static int flips(mesh_t *m, gsl_rng *r, int n, unsigned char *touched)
{
    char err[200];
    memset(touched, 0, (size_t)m->N);
    int done = 0;
    for (int tries = 0; done < n && tries < 100 * n + 100; tries++) {
        int a = (int)gsl_rng_uniform_int(r, (unsigned long)m->V);
        int b = m->vn[3 * a + (int)gsl_rng_uniform_int(r, 3)];
        if (b < 0) continue;  /* a vertex freed by a T2 */
        mesh_t1_cells_t t;
        if (mesh_t1_cells(m, a, b, &t) != 0) continue;
        int cells[4] = {t.c_lose_a, t.c_lose_b, t.c_gain_a, t.c_gain_b}, busy = 0;
        for (int i = 0; i < 4; i++) busy |= touched[cells[i]];
        if (busy) continue;
        double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
        box_min_image(&m->box, &dx, &dy);
        mesh_t1_undo_t u;
        if (mesh_t1_flip(m, a, b, 0.5 * sqrt(dx * dx + dy * dy), &u) != 0) continue;
        if (mesh_check(m, 1e-9, err, sizeof err) != 0) {
            mesh_t1_undo(m, &u);
            continue;
        }
        for (int i = 0; i < 4; i++) touched[cells[i]] = 1;
        done++;
    }
    return done;
}

/* Mark c and every cell sharing a vertex with it. */
static void mark_around(const mesh_t *m, int c, unsigned char *touched)
{
    touched[c] = 1;
    for (int j = 0; j < m->nv[c]; j++) {
        int v = m->cv[(size_t)c * MESH_KMAX + j];
        for (int k = 0; k < 3; k++) touched[m->vc[3 * v + k]] = 1;
    }
}

static int near_touched(const mesh_t *m, int c, const unsigned char *touched)
{
    if (touched[c]) return 1;
    for (int j = 0; j < m->nv[c]; j++) {
        int v = m->cv[(size_t)c * MESH_KMAX + j];
        for (int k = 0; k < 3; k++)
            if (touched[m->vc[3 * v + k]]) return 1;
    }
    return 0;
}

/* Up to n cells of base, in index order and far apart, shrunk to triangles
 * by T1 flips on their edges (base changes: frame 0), and the same mesh
 * with those triangles extruded into after (frames 1, 2, ...).  Their
 * indices into which[]; returns how many, or -1 when out of memory. */
static int make_t2(mesh_t *base, mesh_t *after, int n, int *which, unsigned char *touched)
{
    char err[200];
    int N = base->N, done = 0;
    mesh_t *save = mesh_alloc(N, base->V);
    if (!save) return -1;
    memset(touched, 0, (size_t)N);
    for (int c = 0; c < N && done < n; c++) {
        if (near_touched(base, c, touched)) continue;
        mesh_copy(save, base);
        for (int guard = 0; base->nv[c] > 3 && guard < MESH_KMAX; guard++) {
            const int *l = base->cv + (size_t)c * MESH_KMAX;
            int a = l[0], b = l[1];
            double dx = base->x[b] - base->x[a], dy = base->y[b] - base->y[a];
            box_min_image(&base->box, &dx, &dy);
            if (mesh_t1_flip(base, a, b, 0.2 * sqrt(dx * dx + dy * dy), NULL) != 0) break;
        }
        int ok = base->nv[c] == 3 && mesh_check(base, 1e-9, err, sizeof err) == 0;
        if (ok) {
            mesh_copy(after, base);
            ok = mesh_t2_collapse(after, c, NULL, err, sizeof err) == 0 &&
                 mesh_check(after, 1e-9, err, sizeof err) == 0;
        }
        if (!ok) {
            mesh_copy(base, save);
            continue;
        }
        mark_around(save, c, touched);
        mark_around(base, c, touched);
        which[done++] = c;
    }
    mesh_copy(after, base);
    for (int i = 0; i < done; i++)
        if (mesh_t2_collapse(after, which[i], NULL, err, sizeof err) != 0) done = -1;
    mesh_free(save);
    return done;
}

static int drop_object(const char *path, const char *what, char *err, int errlen)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0) {
        snprintf(err, (size_t)errlen, "%s: cannot reopen to drop %s", path, what);
        return AN_EFAIL;
    }
    char link[256];
    herr_t e;
    if (what[0] == '/') {
        e = H5Ldelete(f, what, H5P_DEFAULT);
    } else {
        snprintf(link, sizeof link, "/frames/%s", what);
        if (H5Lexists(f, link, H5P_DEFAULT) > 0) e = H5Ldelete(f, link, H5P_DEFAULT);
        else e = H5Adelete(f, what);
    }
    H5Fclose(f);
    if (e < 0) {
        snprintf(err, (size_t)errlen, "drop: no dataset /frames/%s or attribute %s", what, what);
        return AN_EINPUT;
    }
    return AN_OK;
}

int synth_write(const char *path, const synth_t *s, char *err, int errlen)
{
    if (s->frames < 1) {
        snprintf(err, (size_t)errlen, "frames: %d, need at least 1", s->frames);
        return AN_EINPUT;
    }
    if (!(s->dt > 0)) {
        snprintf(err, (size_t)errlen, "dt: must be positive");
        return AN_EINPUT;
    }
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    char e2[256];
    mesh_t *base = s->hex_cols > 0 ? voronoi_hexagonal(s->hex_cols, s->hex_rows, 1.0, e2, sizeof e2)
                                   : voronoi_random(s->N, s->seed, e2, sizeof e2);
    if (!base) {
        snprintf(err, (size_t)errlen, "%s: %s", s->hex_cols > 0 ? "hex" : "N", e2);
        return AN_EINPUT;
    }
    if (s->gamma != 0.0) box_shear_affine(&base->box, s->gamma, base->x, base->y, base->V);
    int N = base->N, V = base->V, rc = AN_OK, nt2 = 0;
    mesh_t *m = mesh_alloc(N, V), *after = NULL;
    int *gone = NULL;
    double *Qxx = malloc(sizeof(double) * (size_t)N), *Qxy = malloc(sizeof(double) * (size_t)N);
    unsigned char *touched = malloc((size_t)N);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    traj_writer_t *w = NULL;
    if (!m || !Qxx || !Qxy || !touched || !r) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    gsl_rng_set(r, s->seed);
    if (s->t2 > 0) {
        after = mesh_alloc(N, V);
        gone = malloc(sizeof(int) * (size_t)s->t2);
        if (!after || !gone || (nt2 = make_t2(base, after, s->t2, gone, touched)) < 0) {
            snprintf(err, (size_t)errlen, "t2: could not extrude cells");
            rc = AN_EFAIL;
            goto done;
        }
        if (nt2 < s->t2) {
            snprintf(err, (size_t)errlen, "t2: only %d cells of this tissue can be extruded", nt2);
            rc = AN_EINPUT;
            goto done;
        }
    }
    make_q(s, base, Qxx, Qxy);
    params_t p = s->params;
    p.N = N;
    traj_provenance_t prov = {"vmanalyze synth", "1", s->git_commit ? s->git_commit : "unknown",
                              s->command_line ? s->command_line : "vmanalyze synth"};
    w = traj_create(path, &p, &prov, N, V, 0, NULL, e2, sizeof e2);
    if (!w) {
        snprintf(err, (size_t)errlen, "%s", e2);
        rc = AN_EFAIL;
        goto done;
    }
    long long t1 = 0;
    for (int k = 0; k < s->frames; k++) {
        if (k == 1 && nt2 > 0) {  /* the extrusions, as vmsim does them: Q = 0 */
            mesh_copy(base, after);
            for (int i = 0; i < nt2; i++) Qxx[gone[i]] = Qxy[gone[i]] = 0.0;
        }
        if (k > 0 && s->t1_per_frame > 0) t1 += flips(base, r, s->t1_per_frame, touched);
        double t = s->t0 + k * s->dt;
        mesh_copy(m, base);
        for (int v = 0; v < V; v++) {
            m->x[v] += s->vx * (t - s->t0);
            m->y[v] += s->vy * (t - s->t0);
            box_wrap(&m->box, &m->x[v], &m->y[v]);
        }
        if (traj_write_frame(w, m, Qxx, Qxy, t, t1, e2, sizeof e2) != 0) {
            snprintf(err, (size_t)errlen, "%s", e2);
            rc = AN_EFAIL;
            goto done;
        }
    }
    int crc = traj_close(w, e2, sizeof e2);
    w = NULL;
    if (crc != 0) {
        snprintf(err, (size_t)errlen, "%s", e2);
        rc = AN_EFAIL;
        goto done;
    }
    if (s->drop[0]) rc = drop_object(path, s->drop, err, errlen);
done:
    if (w) traj_close(w, e2, 0);
    gsl_rng_free(r);
    free(touched);
    free(Qxx);
    free(Qxy);
    mesh_free(m);
    mesh_free(base);
    if (after) mesh_free(after);
    free(gone);
    return rc;
}
