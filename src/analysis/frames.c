#include "frames.h"

#include <errno.h>
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Shape of dataset name: its rank (<= 3) into dims, 0 when absent, -1 when
 * it is not a simple dataset of rank 1..3. */
static int shape_of(hid_t file, const char *name, hsize_t dims[3])
{
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return 0;
    hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    if (d < 0) return -1;
    hid_t s = H5Dget_space(d);
    int r = H5Sget_simple_extent_ndims(s);
    if (r < 1 || r > 3) r = -1;
    else H5Sget_simple_extent_dims(s, dims, NULL);
    H5Sclose(s);
    H5Dclose(d);
    return r;
}

static void fmt_dims(char *buf, size_t n, int rank, const hsize_t *d)
{
    int o = snprintf(buf, n, "[");
    for (int i = 0; i < rank && o > 0 && (size_t)o < n; i++)
        o += snprintf(buf + o, n - (size_t)o, "%s%llu", i ? "," : "", (unsigned long long)d[i]);
    if (o > 0 && (size_t)o < n) snprintf(buf + o, n - (size_t)o, "]");
}

/* Check one dataset against an expected rank and the dimensions that are
 * known (0 = take it from the file, then stored back). */
static int expect(hid_t file, const char *name, int rank, hsize_t want[3], const char *meaning,
                  char *err, int errlen)
{
    hsize_t d[3] = {0, 0, 0};
    int r = shape_of(file, name, d);
    if (r == 0) {
        snprintf(err, (size_t)errlen, "%s: missing (%s)", name, meaning);
        return AN_EINPUT;
    }
    int ok = r == rank;
    for (int i = 0; ok && i < rank; i++)
        if (want[i] && d[i] != want[i]) ok = 0;
    if (!ok) {
        char got[64] = "?", exp[64];
        if (r > 0) fmt_dims(got, sizeof got, r, d);
        int o = snprintf(exp, sizeof exp, "[");
        for (int i = 0; i < rank; i++)
            o += want[i] ? snprintf(exp + o, sizeof exp - (size_t)o, "%s%llu", i ? "," : "",
                                    (unsigned long long)want[i])
                         : snprintf(exp + o, sizeof exp - (size_t)o, "%s*", i ? "," : "");
        snprintf(exp + o, sizeof exp - (size_t)o, "]");
        snprintf(err, (size_t)errlen, "%s: shape %s, expected %s (%s)", name, got, exp, meaning);
        return AN_EINPUT;
    }
    for (int i = 0; i < rank; i++) want[i] = d[i];
    return AN_OK;
}

static int read_all(hid_t file, const char *name, hid_t memt, void *buf)
{
    hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    herr_t e = d < 0 ? -1 : H5Dread(d, memt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    if (d >= 0) H5Dclose(d);
    return e < 0 ? -1 : 0;
}

/* Validate the layout and read the per-frame scalars. */
static int check_layout(const char *path, unsigned need, frames_t *f, char *err, int errlen)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    FILE *probe = fopen(path, "rb");
    if (!probe) {
        snprintf(err, (size_t)errlen, "%s: %s", path, strerror(errno));
        return AN_EINPUT;
    }
    fclose(probe);
    if (H5Fis_hdf5(path) <= 0) {
        snprintf(err, (size_t)errlen, "%s: not an HDF5 file", path);
        return AN_EINPUT;
    }
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) {
        snprintf(err, (size_t)errlen, "%s: cannot open", path);
        return AN_EINPUT;
    }
    int rc = AN_OK;
    if (H5Lexists(file, "/frames", H5P_DEFAULT) <= 0) {
        snprintf(err, (size_t)errlen, "/frames: missing (not a vmsim trajectory)");
        rc = AN_EINPUT;
        goto done;
    }
    hsize_t dt[3] = {0}, db[3] = {0, 3}, dv[3] = {0, 0, 2}, dc[3] = {0, 0, 0},
            dq[3] = {0, 0, 2}, d1[3] = {0};
    if ((rc = expect(file, "/frames/time", 1, dt, "frame times", err, errlen))) goto done;
    if (dt[0] == 0) {
        snprintf(err, (size_t)errlen, "/frames/time: the file has no frames");
        rc = AN_EINPUT;
        goto done;
    }
    db[0] = dv[0] = dc[0] = dq[0] = d1[0] = dt[0];
    if ((rc = expect(file, "/frames/box", 2, db, "Lx, Ly, gamma per frame", err, errlen)) ||
        (rc = expect(file, "/frames/vertices", 3, dv, "vertex positions", err, errlen)) ||
        (rc = expect(file, "/frames/cell_vertices", 3, dc, "cell vertex lists", err, errlen)))
        goto done;
    dq[1] = dc[1];
    if ((rc = expect(file, "/frames/Q", 3, dq, "Qxx, Qxy per cell", err, errlen))) goto done;
    f->F = (int)dt[0];
    f->N = (int)dc[1];
    f->V = (int)dv[1];
    if (f->N < 1 || f->V < 3) {
        snprintf(err, (size_t)errlen, "/frames/cell_vertices: no cells");
        rc = AN_EINPUT;
        goto done;
    }
    f->time = malloc(sizeof(double) * (size_t)f->F);
    if (!f->time) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    if (read_all(file, "/frames/time", H5T_NATIVE_DOUBLE, f->time) < 0) {
        snprintf(err, (size_t)errlen, "/frames/time: cannot read");
        rc = AN_EFAIL;
        goto done;
    }
    for (int k = 0; k < f->F; k++)
        if (!isfinite(f->time[k]) || (k > 0 && !(f->time[k] > f->time[k - 1]))) {
            snprintf(err, (size_t)errlen, "/frames/time: not finite and increasing at frame %d",
                     k);
            rc = AN_EINPUT;
            goto done;
        }
    hsize_t t1dims[3];  /* not d1: that holds the shape the rows must have */
    int has_t1 = shape_of(file, "/frames/t1_count", t1dims) != 0;
    if ((need & FRAMES_NEED_T1) || has_t1) {
        int r1 = expect(file, "/frames/t1_count", 1, d1, "T1 count per frame", err, errlen);
        if (r1 && (need & FRAMES_NEED_T1)) {
            rc = r1;
            goto done;
        }
        if (!r1) {
            f->t1 = malloc(sizeof(long long) * (size_t)f->F);
            if (!f->t1) {
                snprintf(err, (size_t)errlen, "out of memory");
                rc = AN_EFAIL;
                goto done;
            }
            if (read_all(file, "/frames/t1_count", H5T_NATIVE_LLONG, f->t1) < 0) {
                snprintf(err, (size_t)errlen, "/frames/t1_count: cannot read");
                rc = AN_EFAIL;
                goto done;
            }
        }
    }
done:
    H5Fclose(file);
    return rc;
}

int frames_open(const char *path, unsigned need, frames_t **out, char *err, int errlen)
{
    *out = NULL;
    frames_t *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, (size_t)errlen, "out of memory");
        return AN_EFAIL;
    }
    f->k = -1;
    int rc = check_layout(path, need, f, err, errlen);
    if (rc) {
        frames_close(f);
        return rc;
    }
    f->r = traj_open(path, err, errlen);
    if (!f->r) {
        frames_close(f);
        return AN_EINPUT;
    }
    f->m = mesh_alloc(f->N, f->V);
    f->Qxx = malloc(sizeof(double) * (size_t)f->N);
    f->Qxy = malloc(sizeof(double) * (size_t)f->N);
    f->cx = malloc(sizeof(double) * (size_t)f->N);
    f->cy = malloc(sizeof(double) * (size_t)f->N);
    f->has_vel = traj_has_velocity(f->r);
    f->vel_saved = f->has_vel;
    f->vel_which = TRAJ_V_2STEP;
    if (f->has_vel) {
        f->vx = malloc(sizeof(double) * (size_t)f->N);
        f->vy = malloc(sizeof(double) * (size_t)f->N);
    }
    if (!f->m || !f->Qxx || !f->Qxy || !f->cx || !f->cy || (f->has_vel && (!f->vx || !f->vy))) {
        snprintf(err, (size_t)errlen, "out of memory");
        frames_close(f);
        return AN_EFAIL;
    }
    *out = f;
    return AN_OK;
}

void frames_close(frames_t *f)
{
    if (!f) return;
    if (f->r) traj_reader_close(f->r);
    if (f->m) mesh_free(f->m);
    free(f->time);
    free(f->t1);
    free(f->Qxx);
    free(f->Qxy);
    free(f->cx);
    free(f->cy);
    free(f->vx);
    free(f->svx);
    free(f->svy);
    free(f->vy);
    free(f);
}

int frames_velocity_source(frames_t *f, int source, char *err, int errlen)
{
    if ((source == FRAMES_V_2STEP || source == FRAMES_V_STATE) && !f->has_vel) {
        snprintf(err, (size_t)errlen,
                 "velocities: %s asked for, but the file has no /frames/velocity (made before "
                 "trajectory format 1.2); use velocities=frames",
                 source == FRAMES_V_2STEP ? "2step" : "state");
        return AN_EINPUT;
    }
    f->vel_saved = source == FRAMES_V_FRAMES ? 0 : f->has_vel;
    f->vel_which = source == FRAMES_V_STATE ? TRAJ_V_STATE : TRAJ_V_2STEP;
    f->k = -1;  /* the next load reads the velocities (or not) */
    return AN_OK;
}

int frames_parse_velocity_source(const char *s, int *source, char *err, int errlen)
{
    if (!s || strcmp(s, "auto") == 0) *source = FRAMES_V_AUTO;
    else if (strcmp(s, "2step") == 0) *source = FRAMES_V_2STEP;
    else if (strcmp(s, "state") == 0) *source = FRAMES_V_STATE;
    else if (strcmp(s, "frames") == 0) *source = FRAMES_V_FRAMES;
    else {
        snprintf(err, (size_t)errlen, "velocities: '%s' is not auto, 2step, state or frames", s);
        return AN_EINPUT;
    }
    return AN_OK;
}

/* The state velocities of frame k into f->svx, f->svy (allocated on first
 * use): the fallback of frames_load for cells extruded in the next step. */
static int state_velocity_fallback(frames_t *f, int k, char *err, int errlen)
{
    if (!f->svx) f->svx = malloc(sizeof(double) * (size_t)f->N);
    if (!f->svy) f->svy = malloc(sizeof(double) * (size_t)f->N);
    if (!f->svx || !f->svy) {
        snprintf(err, (size_t)errlen, "out of memory");
        return AN_EFAIL;
    }
    int rrc = traj_read_velocity(f->r, k, TRAJ_V_STATE, f->svx, f->svy, err, errlen);
    if (rrc != 0) return rrc == TRAJ_EREAD ? AN_EFAIL : AN_EINPUT;
    return AN_OK;
}

int frames_load(frames_t *f, int k, char *err, int errlen)
{
    if (k < 0 || k >= f->F) {
        snprintf(err, (size_t)errlen, "frame %d does not exist (the file has %d)", k, f->F);
        return AN_EINPUT;
    }
    if (k == f->k) return AN_OK;
    char e2[256];
    double t;
    f->k = -1;
    int rrc = traj_read_frame(f->r, k, f->m, f->Qxx, f->Qxy, &t, NULL, e2, sizeof e2);
    if (rrc != 0) {
        snprintf(err, (size_t)errlen, "%s", e2);
        /* a mesh that does not close is the file's fault, a read error is not */
        return rrc == TRAJ_EREAD ? AN_EFAIL : AN_EINPUT;
    }
    int alive = 0;
    for (int c = 0; c < f->N; c++) {
        alive += f->m->nv[c] > 0;
        if (f->m->nv[c] != 0 && f->m->nv[c] < 3) {  /* 0: extruded (T2) */
            snprintf(err, (size_t)errlen, "frame %d: cell %d has %d vertices", k, c, f->m->nv[c]);
            return AN_EINPUT;
        }
        if (!isfinite(f->Qxx[c]) || !isfinite(f->Qxy[c])) {
            snprintf(err, (size_t)errlen, "frame %d: Q of cell %d is not finite", k, c);
            return AN_EINPUT;
        }
    }
    if (alive == 0) {
        snprintf(err, (size_t)errlen, "frame %d: every cell is extruded", k);
        return AN_EINPUT;
    }
    for (int v = 0; v < f->V; v++) {
        if (f->m->vn[3 * v] < 0) continue;  /* freed by a T2: in no cell */
        if (!isfinite(f->m->x[v]) || !isfinite(f->m->y[v])) {
            snprintf(err, (size_t)errlen, "frame %d: vertex %d is not finite", k, v);
            return AN_EINPUT;
        }
        /* vmsim stores them wrapped; a foreign file may not */
        box_wrap(&f->m->box, &f->m->x[v], &f->m->y[v]);
    }
    for (int c = 0; c < f->N; c++) mesh_cell_centroid(f->m, c, &f->cx[c], &f->cy[c]);
    if (f->vel_saved) {
        rrc = traj_read_velocity(f->r, k, f->vel_which, f->vx, f->vy, e2, sizeof e2);
        if (rrc != 0) {
            snprintf(err, (size_t)errlen, "%s", e2);
            return rrc == TRAJ_EREAD ? AN_EFAIL : AN_EINPUT;
        }
        int fell_back = 0;
        for (int c = 0; c < f->N; c++) {
            if (f->m->nv[c] == 0) {
                f->vx[c] = f->vy[c] = NAN;  /* extruded: no velocity, whatever is stored */
                continue;
            }
            if (isfinite(f->vx[c]) && isfinite(f->vy[c])) continue;
            /* a cell extruded in the step after the frame has no two-step
             * mean (vmsim stores NaN): take its one-step velocity instead */
            if (f->vel_which == TRAJ_V_2STEP && !fell_back) {
                rrc = state_velocity_fallback(f, k, e2, sizeof e2);
                if (rrc != AN_OK) {
                    snprintf(err, (size_t)errlen, "%s", e2);
                    return rrc;
                }
                fell_back = 1;
            }
            if (fell_back && isfinite(f->svx[c]) && isfinite(f->svy[c])) {
                f->vx[c] = f->svx[c];
                f->vy[c] = f->svy[c];
                continue;
            }
            snprintf(err, (size_t)errlen, "frame %d: /frames/velocity of cell %d is not finite", k,
                     c);
            return AN_EINPUT;
        }
    }
    f->k = k;
    f->t = t;
    f->alive = alive;
    return AN_OK;
}

static double tol_of(const frames_t *f)
{
    double s = fabs(f->time[0]) > fabs(f->time[f->F - 1]) ? fabs(f->time[0])
                                                           : fabs(f->time[f->F - 1]);
    return 1e-9 * (s > 1.0 ? s : 1.0);
}

int frames_window(const frames_t *f, int has_from, double from, int has_to, double to, int *k0,
                  int *k1, char *err, int errlen)
{
    double t0 = f->time[0], t1 = f->time[f->F - 1], tol = tol_of(f);
    if (!has_from) from = t0;
    if (!has_to) to = t1;
    if (has_from && (from < t0 - tol || from > t1 + tol)) {
        snprintf(err, (size_t)errlen, "from: %g is outside the run (frames from t = %g to %g)",
                 from, t0, t1);
        return AN_EINPUT;
    }
    if (has_to && (to < t0 - tol || to > t1 + tol)) {
        snprintf(err, (size_t)errlen, "to: %g is outside the run (frames from t = %g to %g)", to,
                 t0, t1);
        return AN_EINPUT;
    }
    if (to < from) {
        snprintf(err, (size_t)errlen, "to: %g is before from = %g", to, from);
        return AN_EINPUT;
    }
    int a = 0, b = f->F - 1;
    while (a < f->F && f->time[a] < from - tol) a++;
    while (b >= 0 && f->time[b] > to + tol) b--;
    if (a > b) {
        snprintf(err, (size_t)errlen, "from: no frame between t = %g and %g", from, to);
        return AN_EINPUT;
    }
    *k0 = a;
    *k1 = b;
    return AN_OK;
}

int frames_index(const frames_t *f, long K, int *k, char *err, int errlen)
{
    long kk = K < 0 ? K + f->F : K;
    if (kk < 0 || kk >= f->F) {
        snprintf(err, (size_t)errlen, "frame: %ld is out of range (the file has %d frames)", K,
                 f->F);
        return AN_EINPUT;
    }
    *k = (int)kk;
    return AN_OK;
}

int frames_params(const frames_t *f, mech_params_t *p, double *alpha, char *err, int errlen)
{
    const char *names[5] = {"Ka", "A0", "Kp", "P0", "alpha"};
    double v[5];
    for (int i = 0; i < 5; i++)
        if (traj_attr_double(f->r, names[i], &v[i]) != 0 || !isfinite(v[i])) {
            snprintf(err, (size_t)errlen,
                     "attribute %s: missing or not a number (vmsim writes every parameter as a "
                     "root attribute)",
                     names[i]);
            return AN_EINPUT;
        }
    p->Ka = v[0];
    p->A0 = v[1];
    p->Kp = v[2];
    p->P0 = v[3];
    *alpha = v[4];
    if (!(p->A0 > 0)) {
        snprintf(err, (size_t)errlen, "attribute A0: %g is not positive", p->A0);
        return AN_EINPUT;
    }
    return AN_OK;
}

void frames_provenance(const frames_t *f, char *buf, int buflen)
{
    const char *names[3] = {"program", "git_commit", "created_utc"};
    char v[3][128];
    for (int i = 0; i < 3; i++)
        if (traj_attr_string(f->r, names[i], v[i], sizeof v[i]) != 0) snprintf(v[i], sizeof v[i], "?");
    snprintf(buf, (size_t)buflen, "program %s, git_commit %s, created_utc %s", v[0], v[1], v[2]);
}
