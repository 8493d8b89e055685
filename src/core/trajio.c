#include "trajio.h"

#include <hdf5.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_SERIES 32

struct traj_writer {
    hid_t file;
    int N, V;
    hsize_t nframes, nrows;
    hid_t d_time, d_box, d_vert, d_cells, d_Q, d_t1;
    hid_t d_vel, d_vel2;     /* /frames/velocity, velocity_2step, or -1: a file without */
    int nseries;
    hid_t d_series[MAX_SERIES];
    int *cellbuf;
    double *vbuf, *qbuf;
};

struct traj_reader {
    hid_t file;
    int F, N, V, K;
    int has_vel;             /* /frames/velocity exists (format 1.2) */
    int *cellbuf;
    double *vbuf, *qbuf;
};

static void quiet_hdf5(void)
{
    /* errors are reported once, by us, with the file name */
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

/* String attributes are variable-length UTF-8 (format 1.1), which h5py
 * reads as str (a fixed-length string comes back as bytes). */
static hid_t vlen_utf8(void)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    return t;
}

static int attr_string(hid_t obj, const char *name, const char *value)
{
    hid_t t = vlen_utf8();
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
    herr_t e = a < 0 ? -1 : H5Awrite(a, t, &value);
    if (a >= 0) H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
    return e < 0 ? -1 : 0;
}

/* A one-dimensional attribute of n strings (the column names). */
static int attr_strings(hid_t obj, const char *name, int n, const char *const *values)
{
    hid_t t = vlen_utf8();
    hsize_t dim = (hsize_t)n;
    hid_t s = H5Screate_simple(1, &dim, NULL);
    hid_t a = H5Acreate2(obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
    herr_t e = a < 0 ? -1 : H5Awrite(a, t, values);
    if (a >= 0) H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
    return e < 0 ? -1 : 0;
}

/* A scalar attribute stored as ftype, written from memory of type mtype. */
static int attr_scalar(hid_t obj, const char *name, hid_t ftype, hid_t mtype, const void *v)
{
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(obj, name, ftype, s, H5P_DEFAULT, H5P_DEFAULT);
    herr_t e = a < 0 ? -1 : H5Awrite(a, mtype, v);
    if (a >= 0) H5Aclose(a);
    H5Sclose(s);
    return e < 0 ? -1 : 0;
}

static int attr_double(hid_t obj, const char *name, double v)
{
    return attr_scalar(obj, name, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, &v);
}

static int attr_long(hid_t obj, const char *name, long long v)
{
    return attr_scalar(obj, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, &v);
}

/* An extensible dataset [0, d1, d2] (rank 1..3) of type t. */
static hid_t make_ext(hid_t grp, const char *name, hid_t t, int rank, hsize_t d1, hsize_t d2,
                      hsize_t chunk0)
{
    hsize_t dims[3] = {0, d1, d2}, maxd[3] = {H5S_UNLIMITED, d1, d2};
    hsize_t chunk[3] = {chunk0, d1, d2};
    hid_t s = H5Screate_simple(rank, dims, maxd);
    hid_t pl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(pl, rank, chunk);
    H5Pset_obj_track_times(pl, 0);
    if (rank > 1) {
        H5Pset_shuffle(pl);
        H5Pset_deflate(pl, 1);
    }
    hid_t d = H5Dcreate2(grp, name, t, s, H5P_DEFAULT, pl, H5P_DEFAULT);
    H5Pclose(pl);
    H5Sclose(s);
    return d;
}

/* ---- what each dataset means (written as its attributes; docs/FORMAT.md
 * is the same table for readers) ---- */

#define TRAJ_UNIT_LENGTH "sqrt(A0)"
#define TRAJ_UNIT_TIME "nu/(Ka A0)"

typedef struct {
    const char *name, *units, *dims, *description;
    int ncol;
    const char *cols[3];
} traj_meta_t;

static const traj_meta_t frames_meta[] = {
    {"time", TRAJ_UNIT_TIME, "frame", "time of each frame", 0, {NULL}},
    {"box", TRAJ_UNIT_LENGTH " (Lx, Ly); 1 (gamma)", "frame, column",
     "periodic box [0,Lx) x [0,Ly) and its Lees-Edwards strain gamma: a point crossing the top "
     "edge (y -> y - Ly) moves by -gamma*Ly in x",
     3, {"Lx", "Ly", "gamma"}},
    {"vertices", TRAJ_UNIT_LENGTH, "frame, vertex, column",
     "vertex positions, wrapped into the box; edges are minimum-image vectors "
     "(Lees-Edwards shift included)",
     2, {"x", "y"}},
    {"cell_vertices", "1 (vertex index)", "frame, cell, slot",
     "vertices of each cell counter-clockwise, as 0-based row indices of /frames/vertices", 0,
     {NULL}},
    {"Q", "1", "frame, cell, column",
     "nematic tensor of each cell, Q = [[Qxx, Qxy], [Qxy, -Qxx]]; q_J = sqrt(2 (Qxx^2 + Qxy^2)), "
     "director angle atan2(Qxy, Qxx)/2",
     2, {"Qxx", "Qxy"}},
    {"t1_count", "1 (count)", "frame", "T1 transitions since t = 0 (cumulative over restarts)",
     0, {NULL}},
    {"velocity", TRAJ_UNIT_LENGTH " Ka A0/nu", "frame, cell, column",
     "velocity of each cell's area centroid at the frame's state, dR_J/dt = sum_i "
     "(dR_J/dr_i) f_i/nu (overdamped vertex velocities f_i/nu, differentiated exactly, no "
     "finite difference); NaN for an extruded cell",
     2, {"vx", "vy"}},
    {"velocity_2step", TRAJ_UNIT_LENGTH " Ka A0/nu", "frame, cell, column",
     "mean of the cell velocities (as /frames/velocity) of the frame's state and of the next "
     "step's, i.e. the centroid's motion over the two Euler steps from the frame, to O(dt^2); "
     "the last frame of a run pairs its state with the step before instead, a run of one "
     "frame has the state's own; NaN for an extruded cell",
     2, {"vx", "vy"}},
};
#define TRAJ_PADDING_RULE                                                                      \
    "each row lists its vertices first and is padded with -1 to the width K of the dataset "   \
    "(any K; vmsim writes K = 16); a row of only -1 is a cell extruded by a T2, which keeps its " \
    "index"

static const traj_meta_t series_meta[] = {
    {"time", TRAJ_UNIT_TIME, "row", "simulation time of the row", 0, {NULL}},
    {"q", "1", "row", "<q_J> over live cells, q_J = sqrt(Tr Q_J^2)", 0, {NULL}},
    {"s", "1", "row", "<s_J> over live cells, s_J = sqrt(2 Tr S_J^2), S_J the shape tensor",
     0, {NULL}},
    {"energy", "Ka A0^2", "row", "total elastic energy E of the tissue", 0, {NULL}},
    {"tension", "Ka A0^(3/2)", "row", "<T_e> over the edges of live cells", 0, {NULL}},
    {"dev_sigma_el", "Ka A0", "row",
     "<|dev sigma_el_J|> over live cells, |X| = sqrt(Tr X^2)", 0, {NULL}},
    {"sigma_xy", "Ka A0", "row",
     "<sigma_el_xy + alpha Qxy> over live cells (total shear stress)", 0, {NULL}},
    {"shape_index", TRAJ_UNIT_LENGTH, "row", "<P_J> over live cells (shape index for A0 = 1)",
     0, {NULL}},
    {"gamma", "1", "row", "Lees-Edwards strain of the box", 0, {NULL}},
    {"t1_count", "1 (count)", "row", "T1 transitions since t = 0", 0, {NULL}},
    {"fmax", "Ka A0^(3/2)", "row", "largest vertex force (nu times the largest speed)", 0,
     {NULL}},
    {"t2_count", "1 (count)", "row", "T2 extrusions since the start of this run", 0, {NULL}},
    {"cells", "1 (count)", "row", "cells not extruded", 0, {NULL}},
};

static int write_meta(hid_t d, const traj_meta_t *tab, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (strcmp(tab[i].name, name) == 0) {
            int e = attr_string(d, "units", tab[i].units);
            e |= attr_string(d, "dimensions", tab[i].dims);
            e |= attr_string(d, "description", tab[i].description);
            if (tab[i].ncol) e |= attr_strings(d, "columns", tab[i].ncol, tab[i].cols);
            return e;
        }
    /* a column this table does not know: say where its meaning is */
    return attr_string(d, "description", "see the header of the program that wrote the file");
}

/* Append one record (rank-1 slab of shape [1, d1, d2]) at index n. */
static int append(hid_t d, hid_t memt, int rank, hsize_t n, hsize_t d1, hsize_t d2,
                  const void *buf)
{
    hsize_t newd[3] = {n + 1, d1, d2}, start[3] = {n, 0, 0}, cnt[3] = {1, d1, d2};
    if (H5Dset_extent(d, newd) < 0) return -1;
    hid_t fs = H5Dget_space(d);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, cnt, NULL);
    hid_t ms = H5Screate_simple(rank, cnt, NULL);
    herr_t e = H5Dwrite(d, memt, ms, fs, H5P_DEFAULT, buf);
    H5Sclose(ms);
    H5Sclose(fs);
    return e < 0 ? -1 : 0;
}

/* The out-of-memory exit of traj_create and traj_reopen: free the
 * half-made writer (no file is open yet), say so, NULL. */
static traj_writer_t *writer_oom(traj_writer_t *w, char *err, int errlen)
{
    snprintf(err, (size_t)errlen, "out of memory");
    if (w) {
        free(w->cellbuf);
        free(w->vbuf);
        free(w->qbuf);
        free(w);
    }
    return NULL;
}

traj_writer_t *traj_create(const char *path, const params_t *p, const traj_provenance_t *prov,
                           int N, int V, int nseries, const char *const *series_names,
                           char *err, int errlen)
{
    quiet_hdf5();
    if (nseries > MAX_SERIES) {
        snprintf(err, (size_t)errlen, "too many series columns");
        return NULL;
    }
    traj_writer_t *w = calloc(1, sizeof *w);
    if (!w) goto oom;
    w->N = N;
    w->V = V;
    w->d_vel = w->d_vel2 = -1;
    w->cellbuf = malloc(sizeof(int) * (size_t)N * MESH_KMAX);
    w->vbuf = malloc(sizeof(double) * 2 * (size_t)V);
    w->qbuf = malloc(sizeof(double) * 2 * (size_t)N);
    if (!w->cellbuf || !w->vbuf || !w->qbuf) goto oom;
    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    w->file = H5Fcreate(path, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
    H5Pclose(fcpl);
    if (w->file < 0) {
        snprintf(err, (size_t)errlen, "cannot create %s", path);
        free(w->cellbuf);
        free(w->vbuf);
        free(w->qbuf);
        free(w);
        return NULL;
    }
    int e = 0;
    for (const param_info_t *q = params_table; q->key; q++) {
        double v;
        char buf[PARAMS_PATH_MAX + 16];
        if (q->type == PT_INT || q->type == PT_LONG || q->type == PT_ULONG) {
            params_numeric(p, q->key, &v);
            e |= attr_long(w->file, q->key, (long long)v);
        } else if (params_numeric(p, q->key, &v)) {
            e |= attr_double(w->file, q->key, v);
        } else {
            params_format(p, q->key, buf, sizeof buf);
            e |= attr_string(w->file, q->key, buf);
        }
    }
    char stamp[32];
    time_t now = time(NULL);
    strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
    e |= attr_long(w->file, "format", TRAJ_FORMAT);
    e |= attr_long(w->file, "format_minor", TRAJ_FORMAT_MINOR);
    e |= attr_string(w->file, "program", prov->program);
    e |= attr_string(w->file, "version", prov->version);
    e |= attr_string(w->file, "git_commit", prov->git_commit);
    e |= attr_string(w->file, "command_line", prov->command_line);
    e |= attr_string(w->file, "created_utc", stamp);

    hid_t gpl = H5Pcreate(H5P_GROUP_CREATE);
    H5Pset_obj_track_times(gpl, 0);
    hid_t gf = H5Gcreate2(w->file, "frames", H5P_DEFAULT, gpl, H5P_DEFAULT);
    hid_t gs = H5Gcreate2(w->file, "series", H5P_DEFAULT, gpl, H5P_DEFAULT);
    H5Pclose(gpl);
    w->d_time = make_ext(gf, "time", H5T_IEEE_F64LE, 1, 0, 0, 64);
    w->d_box = make_ext(gf, "box", H5T_IEEE_F64LE, 2, 3, 0, 64);
    w->d_vert = make_ext(gf, "vertices", H5T_IEEE_F64LE, 3, (hsize_t)V, 2, 1);
    w->d_cells = make_ext(gf, "cell_vertices", H5T_STD_I32LE, 3, (hsize_t)N, MESH_KMAX, 1);
    w->d_Q = make_ext(gf, "Q", H5T_IEEE_F64LE, 3, (hsize_t)N, 2, 1);
    w->d_t1 = make_ext(gf, "t1_count", H5T_STD_I64LE, 1, 0, 0, 64);
    int nmeta = (int)(sizeof frames_meta / sizeof frames_meta[0]);
    hid_t dfr[6] = {w->d_time, w->d_box, w->d_vert, w->d_cells, w->d_Q, w->d_t1};
    const char *nfr[6] = {"time", "box", "vertices", "cell_vertices", "Q", "t1_count"};
    for (int i = 0; i < 6; i++)
        if (dfr[i] >= 0) e |= write_meta(dfr[i], frames_meta, nmeta, nfr[i]);
    if (w->d_cells >= 0) {
        e |= attr_string(w->d_cells, "padding", TRAJ_PADDING_RULE);
        e |= attr_scalar(w->d_cells, "pad_value", H5T_STD_I32LE, H5T_NATIVE_INT,
                         &(int){-1});
    }
    w->nseries = nseries;
    for (int i = 0; i < nseries; i++) {
        w->d_series[i] = make_ext(gs, series_names[i], H5T_IEEE_F64LE, 1, 0, 0, 256);
        e |= w->d_series[i] < 0;
        if (w->d_series[i] >= 0)
            e |= write_meta(w->d_series[i], series_meta,
                            (int)(sizeof series_meta / sizeof series_meta[0]), series_names[i]);
    }
    e |= attr_string(gf, "description",
                     "one record per frame along the first axis of every dataset");
    e |= attr_string(gs, "description",
                     "time series of tissue-wide observables, one dataset per column, "
                     "rows aligned with /series/time");
    H5Gclose(gf);
    H5Gclose(gs);
    if (e || w->d_time < 0 || w->d_box < 0 || w->d_vert < 0 || w->d_cells < 0 || w->d_Q < 0 ||
        w->d_t1 < 0) {
        snprintf(err, (size_t)errlen, "cannot write the layout of %s", path);
        traj_close(w, err, 0);
        return NULL;
    }
    return w;
oom:
    return writer_oom(w, err, errlen);
}

int traj_enable_velocity(traj_writer_t *w, char *err, int errlen)
{
    if (w->d_vel >= 0) return 0;
    if (w->nframes > 0) {
        snprintf(err, (size_t)errlen, "velocities must be enabled before the first frame");
        return -1;
    }
    int nmeta = (int)(sizeof frames_meta / sizeof frames_meta[0]);
    hid_t gf = H5Gopen2(w->file, "/frames", H5P_DEFAULT);
    if (gf >= 0) {
        w->d_vel = make_ext(gf, "velocity", H5T_IEEE_F64LE, 3, (hsize_t)w->N, 2, 1);
        w->d_vel2 = make_ext(gf, "velocity_2step", H5T_IEEE_F64LE, 3, (hsize_t)w->N, 2, 1);
        H5Gclose(gf);
    }
    if (w->d_vel < 0 || w->d_vel2 < 0 || write_meta(w->d_vel, frames_meta, nmeta, "velocity") ||
        write_meta(w->d_vel2, frames_meta, nmeta, "velocity_2step")) {
        snprintf(err, (size_t)errlen, "cannot create /frames/velocity");
        return -1;
    }
    return 0;
}

int traj_writer_has_velocity(const traj_writer_t *w) { return w->d_vel >= 0; }

int traj_write_frame(traj_writer_t *w, const mesh_t *m, const double *Qxx, const double *Qxy,
                     double time, long long t1_count, char *err, int errlen)
{
    return traj_write_frame_v(w, m, Qxx, Qxy, NULL, NULL, time, t1_count, err, errlen);
}

/* Record n of dataset d [F, N, 2] from vx, vy (interleaved in buf [2N]). */
static int write_pairs(hid_t d, hsize_t n, int N, const double *vx, const double *vy,
                       double *buf, int extend)
{
    for (int c = 0; c < N; c++) {
        buf[2 * c] = vx[c];
        buf[2 * c + 1] = vy[c];
    }
    if (extend) return append(d, H5T_NATIVE_DOUBLE, 3, n, (hsize_t)N, 2, buf);
    hsize_t start[3] = {n, 0, 0}, cnt[3] = {1, (hsize_t)N, 2};
    hid_t fs = H5Dget_space(d);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, cnt, NULL);
    hid_t ms = H5Screate_simple(3, cnt, NULL);
    herr_t e = H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, buf);
    H5Sclose(ms);
    H5Sclose(fs);
    return e < 0 ? -1 : 0;
}

int traj_set_velocity_2step(traj_writer_t *w, const double *vx, const double *vy, char *err,
                            int errlen)
{
    if (w->d_vel2 < 0) return 0;
    if (w->nframes == 0 ||
        write_pairs(w->d_vel2, w->nframes - 1, w->N, vx, vy, w->qbuf, 0) != 0) {
        snprintf(err, (size_t)errlen, "cannot write /frames/velocity_2step of frame %llu",
                 (unsigned long long)w->nframes);
        return -1;
    }
    return 0;
}

int traj_write_frame_v(traj_writer_t *w, const mesh_t *m, const double *Qxx, const double *Qxy,
                       const double *vx, const double *vy, double time, long long t1_count,
                       char *err, int errlen)
{
    if (w->d_vel >= 0 && (!vx || !vy)) {
        snprintf(err, (size_t)errlen, "frame %llu: the file holds velocities but none were given",
                 (unsigned long long)w->nframes);
        return -1;
    }
    for (int v = 0; v < w->V; v++) {
        w->vbuf[2 * v] = m->x[v];
        w->vbuf[2 * v + 1] = m->y[v];
    }
    for (int c = 0; c < w->N; c++) {
        w->qbuf[2 * c] = Qxx[c];
        w->qbuf[2 * c + 1] = Qxy[c];
    }
    memcpy(w->cellbuf, m->cv, sizeof(int) * (size_t)w->N * MESH_KMAX);
    double box[3] = {m->box.Lx, m->box.Ly, m->box.gamma};
    hsize_t n = w->nframes;
    int e = 0;
    e |= append(w->d_time, H5T_NATIVE_DOUBLE, 1, n, 0, 0, &time);
    e |= append(w->d_box, H5T_NATIVE_DOUBLE, 2, n, 3, 0, box);
    e |= append(w->d_vert, H5T_NATIVE_DOUBLE, 3, n, (hsize_t)w->V, 2, w->vbuf);
    e |= append(w->d_cells, H5T_NATIVE_INT, 3, n, (hsize_t)w->N, MESH_KMAX, w->cellbuf);
    e |= append(w->d_Q, H5T_NATIVE_DOUBLE, 3, n, (hsize_t)w->N, 2, w->qbuf);
    e |= append(w->d_t1, H5T_NATIVE_LLONG, 1, n, 0, 0, &t1_count);
    if (w->d_vel >= 0) {  /* the Q buffer is free again; velocity_2step starts as velocity */
        e |= write_pairs(w->d_vel, n, w->N, vx, vy, w->qbuf, 1);
        e |= write_pairs(w->d_vel2, n, w->N, vx, vy, w->qbuf, 1);
    }
    if (e) {
        snprintf(err, (size_t)errlen, "cannot write frame %llu (disk full?)",
                 (unsigned long long)n);
        return -1;
    }
    w->nframes++;
    return 0;
}

int traj_write_series(traj_writer_t *w, const double *row, char *err, int errlen)
{
    for (int i = 0; i < w->nseries; i++)
        if (append(w->d_series[i], H5T_NATIVE_DOUBLE, 1, w->nrows, 0, 0, &row[i]) < 0) {
            snprintf(err, (size_t)errlen, "cannot write series row %llu",
                     (unsigned long long)w->nrows);
            return -1;
        }
    w->nrows++;
    return 0;
}

int traj_close(traj_writer_t *w, char *err, int errlen)
{
    herr_t e = 0;
    hid_t ds[6] = {w->d_time, w->d_box, w->d_vert, w->d_cells, w->d_Q, w->d_t1};
    for (int i = 0; i < 6; i++)
        if (ds[i] > 0) e |= H5Dclose(ds[i]);
    if (w->d_vel > 0) e |= H5Dclose(w->d_vel);
    if (w->d_vel2 > 0) e |= H5Dclose(w->d_vel2);
    for (int i = 0; i < w->nseries; i++)
        if (w->d_series[i] > 0) e |= H5Dclose(w->d_series[i]);
    if (w->file > 0) e |= H5Fclose(w->file);
    free(w->cellbuf);
    free(w->vbuf);
    free(w->qbuf);
    free(w);
    if (e < 0 && errlen > 0) {
        snprintf(err, (size_t)errlen, "cannot finish writing the file");
        return -1;
    }
    return e < 0 ? -1 : 0;
}

/* ---- reading ---- */

static int dims_of(hid_t file, const char *name, hsize_t *dims, int maxrank)
{
    hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    if (d < 0) return -1;
    hid_t s = H5Dget_space(d);
    int r = H5Sget_simple_extent_ndims(s);
    if (r > maxrank) r = -1;
    else H5Sget_simple_extent_dims(s, dims, NULL);
    H5Sclose(s);
    H5Dclose(d);
    return r;
}

/* Largest sizes a reader accepts: vmsim's own limit on N, and the vertex
 * count of a torus tessellation of that many cells (V = 2N). */
#define READ_N_MAX 10000000ULL
#define READ_V_MAX (2ULL * READ_N_MAX)

traj_reader_t *traj_open(const char *path, char *err, int errlen)
{
    quiet_hdf5();
    htri_t ish5 = H5Fis_hdf5(path);
    if (ish5 <= 0) {
        snprintf(err, (size_t)errlen, "%s: %s", path,
                 ish5 < 0 ? "cannot open" : "not an HDF5 file");
        return NULL;
    }
    traj_reader_t *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(err, (size_t)errlen, "out of memory");
        return NULL;
    }
    r->file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (r->file < 0) {
        snprintf(err, (size_t)errlen, "%s: cannot open", path);
        free(r);
        return NULL;
    }
    hsize_t dv[3], dc[3], dq[3], dt[3], db[3], d1[3];
    if (H5Lexists(r->file, "/frames", H5P_DEFAULT) <= 0 ||
        dims_of(r->file, "/frames/vertices", dv, 3) != 3 ||
        dims_of(r->file, "/frames/cell_vertices", dc, 3) != 3 ||
        dims_of(r->file, "/frames/Q", dq, 3) != 3 || dims_of(r->file, "/frames/time", dt, 1) != 1 ||
        dims_of(r->file, "/frames/box", db, 2) != 2 || dc[0] != dv[0] || dt[0] != dv[0] ||
        dq[0] != dv[0] || dq[1] != dc[1] || dq[2] != 2 || db[0] != dv[0] || db[1] != 3 ||
        dc[2] < 1 || dv[2] != 2) {
        snprintf(err, (size_t)errlen, "%s: not a vmsim trajectory (missing or malformed /frames)",
                 path);
        traj_reader_close(r);
        return NULL;
    }
    /* sizes are checked before they are narrowed to int */
    if (dc[1] < 1 || dc[1] > READ_N_MAX || dv[1] < 3 || dv[1] > READ_V_MAX ||
        dt[0] > (hsize_t)INT_MAX) {
        snprintf(err, (size_t)errlen,
                 "%s: /frames declares %llu frames, %llu cells and %llu vertices (at most %llu "
                 "cells, %llu vertices)",
                 path, (unsigned long long)dt[0], (unsigned long long)dc[1],
                 (unsigned long long)dv[1], READ_N_MAX, READ_V_MAX);
        traj_reader_close(r);
        return NULL;
    }
    /* the T1 counts are optional, but when present they cover every frame */
    if (H5Lexists(r->file, "/frames/t1_count", H5P_DEFAULT) > 0 &&
        (dims_of(r->file, "/frames/t1_count", d1, 1) != 1 || d1[0] != dt[0])) {
        snprintf(err, (size_t)errlen, "%s: /frames/t1_count does not have one row per frame",
                 path);
        traj_reader_close(r);
        return NULL;
    }
    /* the velocities are optional (format 1.2): both datasets or neither,
     * each covering every frame and cell */
    const char *vnames[2] = {"/frames/velocity", "/frames/velocity_2step"};
    int nvel = 0;
    for (int i = 0; i < 2; i++) {
        if (H5Lexists(r->file, vnames[i], H5P_DEFAULT) <= 0) continue;
        hsize_t dvel[3];
        if (dims_of(r->file, vnames[i], dvel, 3) != 3 || dvel[0] != dt[0] ||
            dvel[1] != dc[1] || dvel[2] != 2) {
            snprintf(err, (size_t)errlen, "%s: %s is not of shape [frames, cells, 2]", path,
                     vnames[i]);
            traj_reader_close(r);
            return NULL;
        }
        nvel++;
    }
    if (nvel == 1) {
        snprintf(err, (size_t)errlen,
                 "%s: /frames/velocity and /frames/velocity_2step must be present together", path);
        traj_reader_close(r);
        return NULL;
    }
    r->has_vel = nvel == 2;
    double fmt = 0;
    if (traj_attr_double(r, "format", &fmt) == 0 && fmt > TRAJ_FORMAT) {
        snprintf(err, (size_t)errlen,
                 "%s: trajectory format %g is newer than this program reads (format %d.x); "
                 "use a newer build",
                 path, fmt, TRAJ_FORMAT);
        traj_reader_close(r);
        return NULL;
    }
    r->F = (int)dv[0];
    r->V = (int)dv[1];
    r->N = (int)dc[1];
    r->K = (int)dc[2];
    r->cellbuf = malloc(sizeof(int) * (size_t)r->N * (size_t)r->K);
    r->vbuf = malloc(sizeof(double) * 2 * (size_t)r->V);
    r->qbuf = malloc(sizeof(double) * 2 * (size_t)r->N);
    double *times = malloc(sizeof(double) * ((size_t)r->F + 1));
    if (!r->cellbuf || !r->vbuf || !r->qbuf || !times) {
        snprintf(err, (size_t)errlen, "out of memory");
        free(times);
        traj_reader_close(r);
        return NULL;
    }
    /* frame times: finite and increasing, so "the last frame" means something */
    char e2[128];
    if (r->F > 0 && traj_read_times(r, times, e2, sizeof e2) != 0) {
        snprintf(err, (size_t)errlen, "%s: %s", path, e2);
        free(times);
        traj_reader_close(r);
        return NULL;
    }
    for (int k = 0; k < r->F; k++)
        if (!isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1]))) {
            snprintf(err, (size_t)errlen,
                     "%s: /frames/time is not finite and increasing at frame %d", path, k);
            free(times);
            traj_reader_close(r);
            return NULL;
        }
    free(times);
    return r;
}

void traj_reader_close(traj_reader_t *r)
{
    if (!r) return;
    if (r->file > 0) H5Fclose(r->file);
    free(r->cellbuf);
    free(r->vbuf);
    free(r->qbuf);
    free(r);
}

int traj_nframes(const traj_reader_t *r) { return r->F; }
int traj_ncells(const traj_reader_t *r) { return r->N; }
int traj_nvertices(const traj_reader_t *r) { return r->V; }

/* Read record k of a dataset of shape [F, d1, d2]. */
static int read_rec(hid_t file, const char *name, hid_t memt, int rank, hsize_t k, hsize_t d1,
                    hsize_t d2, void *buf)
{
    hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    if (d < 0) return -1;
    hsize_t start[3] = {k, 0, 0}, cnt[3] = {1, d1, d2};
    hid_t fs = H5Dget_space(d);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, cnt, NULL);
    hid_t ms = H5Screate_simple(rank, cnt, NULL);
    herr_t e = H5Dread(d, memt, ms, fs, H5P_DEFAULT, buf);
    H5Sclose(ms);
    H5Sclose(fs);
    H5Dclose(d);
    return e < 0 ? -1 : 0;
}

/* What a frame must be to be a tissue (after its topology has been checked
 * by mesh_build_vertex_view): some cell not extruded, every vertex of a
 * cell and every Q finite, every cell CCW with positive area, and the areas
 * tiling the box.  Twisted (self-intersecting) cells are not refused here:
 * the dynamics can make them (mesh_simple.h finds them). */
static int check_geometry(const mesh_t *m, const double *Qxx, const double *Qxy, char *err,
                          int errlen)
{
    int alive = 0;
    for (int c = 0; c < m->N; c++) alive += m->nv[c] > 0;
    if (alive == 0) {
        snprintf(err, (size_t)errlen, "every cell is extruded (no tissue)");
        return -1;
    }
    for (int v = 0; v < m->V; v++)
        if (m->vn[3 * v] >= 0 && (!isfinite(m->x[v]) || !isfinite(m->y[v]) ||
                                  fabs(m->x[v]) > 1e12 || fabs(m->y[v]) > 1e12)) {
            snprintf(err, (size_t)errlen, "vertex %d is not finite (%g, %g)", v, m->x[v], m->y[v]);
            return -1;
        }
    if (Qxx)
        for (int c = 0; c < m->N; c++)
            if (!isfinite(Qxx[c]) || !isfinite(Qxy[c])) {
                snprintf(err, (size_t)errlen, "Q of cell %d is not finite", c);
                return -1;
            }
    double total = 0.0;
    for (int c = 0; c < m->N; c++) {
        if (m->nv[c] == 0) continue;
        double a, per;
        mesh_cell_area_perimeter(m, c, &a, &per);
        if (!(a > 0.0)) {
            snprintf(err, (size_t)errlen, "cell %d has area %g (clockwise, degenerate or tangled)",
                     c, a);
            return -1;
        }
        total += a;
    }
    double boxa = m->box.Lx * m->box.Ly;
    if (!(fabs(total - boxa) <= 1e-6 * boxa)) {
        snprintf(err, (size_t)errlen,
                 "cell areas sum to %.10g, not the box area %.10g (cells overlap or the box is "
                 "wrong)",
                 total, boxa);
        return -1;
    }
    return 0;
}

int traj_read_frame(traj_reader_t *r, int k, mesh_t *m, double *Qxx, double *Qxy,
                    double *time, long long *t1_count, char *err, int errlen)
{
    if (k < 0) k += r->F;
    if (k < 0 || k >= r->F) {
        snprintf(err, (size_t)errlen, "frame %d does not exist (file has %d)", k, r->F);
        return TRAJ_EBADFRAME;
    }
    if (m->N != r->N || m->V != r->V) {
        snprintf(err, (size_t)errlen, "mesh size does not match the file");
        return TRAJ_EBADFRAME;
    }
    double box[3], t = 0;
    long long t1 = 0;
    hsize_t hk = (hsize_t)k;
    if (read_rec(r->file, "/frames/vertices", H5T_NATIVE_DOUBLE, 3, hk, (hsize_t)r->V, 2,
                 r->vbuf) < 0 ||
        read_rec(r->file, "/frames/cell_vertices", H5T_NATIVE_INT, 3, hk, (hsize_t)r->N,
                 (hsize_t)r->K, r->cellbuf) < 0 ||
        read_rec(r->file, "/frames/box", H5T_NATIVE_DOUBLE, 2, hk, 3, 0, box) < 0 ||
        read_rec(r->file, "/frames/time", H5T_NATIVE_DOUBLE, 1, hk, 0, 0, &t) < 0 ||
        (Qxx && read_rec(r->file, "/frames/Q", H5T_NATIVE_DOUBLE, 3, hk, (hsize_t)r->N, 2,
                         r->qbuf) < 0)) {
        snprintf(err, (size_t)errlen, "cannot read frame %d", k);
        return TRAJ_EREAD;
    }
    /* t1_count is optional for readers of foreign files (traj_open checked
     * that, when present, it has a row for every frame) */
    if (H5Lexists(r->file, "/frames/t1_count", H5P_DEFAULT) > 0) {
        if (read_rec(r->file, "/frames/t1_count", H5T_NATIVE_LLONG, 1, hk, 0, 0, &t1) < 0) {
            snprintf(err, (size_t)errlen, "cannot read frame %d of /frames/t1_count", k);
            return TRAJ_EREAD;
        }
        if (t1 < 0) {
            snprintf(err, (size_t)errlen, "frame %d: negative T1 count %lld", k, t1);
            return TRAJ_EBADFRAME;
        }
    }
    if (!isfinite(t)) {
        snprintf(err, (size_t)errlen, "frame %d: time is not finite", k);
        return TRAJ_EBADFRAME;
    }
    if (!(box[0] > 0) || !(box[1] > 0) || !isfinite(box[0]) || !isfinite(box[1]) ||
        !isfinite(box[2]) || box[0] > 1e12 || box[1] > 1e12 || fabs(box[2]) > 1e12) {
        snprintf(err, (size_t)errlen, "frame %d: bad box (Lx %g, Ly %g, gamma %g)", k, box[0],
                 box[1], box[2]);
        return TRAJ_EBADFRAME;
    }
    m->box = box_make(box[0], box[1], box[2]);
    for (int v = 0; v < r->V; v++) {
        m->x[v] = r->vbuf[2 * v];
        m->y[v] = r->vbuf[2 * v + 1];
    }
    /* rows of any width K: the vertices come first, -1 pads to K */
    for (int c = 0; c < r->N; c++) {
        const int *row = r->cellbuf + (size_t)c * (size_t)r->K;
        int n = 0;
        for (int j = 0; j < r->K; j++)
            if (row[j] >= 0) n = j + 1;
        if (n > MESH_KMAX) {
            snprintf(err, (size_t)errlen,
                     "frame %d: cell %d has %d vertices, more than the %d sides a cell may have "
                     "in this simulator (MESH_KMAX)",
                     k, c, n, MESH_KMAX);
            return TRAJ_EBADFRAME;
        }
        for (int j = 0; j < MESH_KMAX; j++) m->cv[(size_t)c * MESH_KMAX + j] = j < n ? row[j] : -1;
        m->nv[c] = n;
    }
    if (Qxx)
        for (int c = 0; c < r->N; c++) {
            Qxx[c] = r->qbuf[2 * c];
            Qxy[c] = r->qbuf[2 * c + 1];
        }
    if (time) *time = t;
    if (t1_count) *t1_count = t1;
    char e2[200];
    if (mesh_build_vertex_view(m, e2, sizeof e2) != 0 ||
        check_geometry(m, Qxx, Qxy, e2, sizeof e2) != 0) {
        snprintf(err, (size_t)errlen, "frame %d: %s", k, e2);
        return TRAJ_EBADFRAME;
    }
    return 0;
}

int traj_has_velocity(const traj_reader_t *r) { return r->has_vel; }

int traj_read_velocity(traj_reader_t *r, int k, int which, double *vx, double *vy, char *err,
                       int errlen)
{
    const char *name = which == TRAJ_V_2STEP ? "/frames/velocity_2step" : "/frames/velocity";
    if (k < 0) k += r->F;
    if (!r->has_vel) {
        snprintf(err, (size_t)errlen, "the file holds no /frames/velocity");
        return TRAJ_EBADFRAME;
    }
    if (k < 0 || k >= r->F) {
        snprintf(err, (size_t)errlen, "frame %d does not exist (file has %d)", k, r->F);
        return TRAJ_EBADFRAME;
    }
    if (read_rec(r->file, name, H5T_NATIVE_DOUBLE, 3, (hsize_t)k, (hsize_t)r->N, 2, r->qbuf) < 0) {
        snprintf(err, (size_t)errlen, "cannot read frame %d of %s", k, name);
        return TRAJ_EREAD;
    }
    for (int c = 0; c < r->N; c++) {
        vx[c] = r->qbuf[2 * c];
        vy[c] = r->qbuf[2 * c + 1];
    }
    return 0;
}

int traj_read_times(traj_reader_t *r, double *times, char *err, int errlen)
{
    hid_t d = H5Dopen2(r->file, "/frames/time", H5P_DEFAULT);
    herr_t e = d < 0 ? -1 : H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times);
    if (d >= 0) H5Dclose(d);
    if (e < 0) {
        snprintf(err, (size_t)errlen, "cannot read /frames/time");
        return -1;
    }
    return 0;
}

/* 1 when attribute a holds exactly one element (a scalar, or an array of
 * one): reading anything larger into one value would overrun it. */
static int attr_is_single(hid_t a)
{
    hid_t sp = H5Aget_space(a);
    if (sp < 0) return 0;
    H5S_class_t cl = H5Sget_simple_extent_type(sp);
    hssize_t n = H5Sget_simple_extent_npoints(sp);
    H5Sclose(sp);
    return (cl == H5S_SCALAR || cl == H5S_SIMPLE) && n == 1;
}

int traj_attr_double(traj_reader_t *r, const char *name, double *v)
{
    if (H5Aexists(r->file, name) <= 0) return -1;
    hid_t a = H5Aopen(r->file, name, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Aget_type(a);
    H5T_class_t tc = H5Tget_class(t);
    herr_t e = (tc != H5T_INTEGER && tc != H5T_FLOAT) || !attr_is_single(a)
                   ? -1
                   : H5Aread(a, H5T_NATIVE_DOUBLE, v);
    H5Tclose(t);
    H5Aclose(a);
    return e < 0 ? -1 : 0;
}

int traj_attr_exists(traj_reader_t *r, const char *name)
{
    return H5Aexists(r->file, name) > 0;
}

int traj_attr_string(traj_reader_t *r, const char *name, char *buf, int buflen)
{
    if (H5Aexists(r->file, name) <= 0) return -1;
    hid_t a = H5Aopen(r->file, name, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Aget_type(a);
    int rc = -1;
    if (H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) > 0 && attr_is_single(a)) {
        /* format 1.1: variable-length UTF-8 */
        hid_t mt = H5Tcopy(H5T_C_S1);
        H5Tset_size(mt, H5T_VARIABLE);
        H5Tset_cset(mt, H5Tget_cset(t));
        char *s = NULL;
        if (H5Aread(a, mt, &s) >= 0 && s) {
            snprintf(buf, (size_t)buflen, "%s", s);
            rc = 0;
        }
        if (s) H5free_memory(s);
        H5Tclose(mt);
    } else if (H5Tget_class(t) == H5T_STRING && attr_is_single(a) && H5Tget_size(t) < (1u << 20)) {
        size_t n = H5Tget_size(t);
        char *tmp = malloc(n + 1);
        if (tmp && H5Aread(a, t, tmp) >= 0) {
            tmp[n] = '\0';
            snprintf(buf, (size_t)buflen, "%s", tmp);
            rc = 0;
        }
        free(tmp);
    }
    H5Tclose(t);
    H5Aclose(a);
    return rc;
}

long traj_series_length(traj_reader_t *r, const char *name)
{
    char path[128];
    hsize_t d[1];
    snprintf(path, sizeof path, "/series/%s", name);
    if (H5Lexists(r->file, "/series", H5P_DEFAULT) <= 0 ||
        H5Lexists(r->file, path, H5P_DEFAULT) <= 0)
        return -1;
    if (dims_of(r->file, path, d, 1) != 1) return -1;
    return (long)d[0];
}

int traj_read_series(traj_reader_t *r, const char *name, double *buf, char *err, int errlen)
{
    char path[128];
    snprintf(path, sizeof path, "/series/%s", name);
    hid_t d = H5Lexists(r->file, "/series", H5P_DEFAULT) > 0 &&
                      H5Lexists(r->file, path, H5P_DEFAULT) > 0
                  ? H5Dopen2(r->file, path, H5P_DEFAULT)
                  : -1;
    herr_t e = d < 0 ? -1 : H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    if (d >= 0) H5Dclose(d);
    if (e < 0) {
        snprintf(err, (size_t)errlen, "cannot read %s", path);
        return -1;
    }
    return 0;
}

/* ---- continuing a file ---- */

/* Open dataset name of an existing file when its shape is [n, d1, d2]
 * (rank as given, n free); *n receives its length.  -1 otherwise. */
static hid_t open_ext(hid_t file, const char *name, int rank, hsize_t d1, hsize_t d2, hsize_t *n)
{
    hsize_t dims[3];
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0 || dims_of(file, name, dims, 3) != rank ||
        (rank > 1 && dims[1] != d1) || (rank > 2 && dims[2] != d2))
        return -1;
    *n = dims[0];
    return H5Dopen2(file, name, H5P_DEFAULT);
}

traj_writer_t *traj_reopen(const char *path, int N, int V, int nseries,
                           const char *const *series_names, char *err, int errlen)
{
    quiet_hdf5();
    if (nseries > MAX_SERIES) {
        snprintf(err, (size_t)errlen, "too many series columns");
        return NULL;
    }
    traj_writer_t *w = calloc(1, sizeof *w);
    if (!w) goto oom;
    w->N = N;
    w->V = V;
    w->file = w->d_time = w->d_box = w->d_vert = w->d_cells = w->d_Q = w->d_t1 = -1;
    w->d_vel = w->d_vel2 = -1;
    w->cellbuf = malloc(sizeof(int) * (size_t)N * MESH_KMAX);
    w->vbuf = malloc(sizeof(double) * 2 * (size_t)V);
    w->qbuf = malloc(sizeof(double) * 2 * (size_t)N);
    if (!w->cellbuf || !w->vbuf || !w->qbuf) goto oom;
    w->nseries = nseries;
    for (int i = 0; i < nseries; i++) w->d_series[i] = -1;
    w->file = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    int bad = w->file < 0;
    hsize_t n[6] = {0}, rows = 0;
    if (!bad) {
        w->d_time = open_ext(w->file, "/frames/time", 1, 0, 0, &n[0]);
        w->d_box = open_ext(w->file, "/frames/box", 2, 3, 0, &n[1]);
        w->d_vert = open_ext(w->file, "/frames/vertices", 3, (hsize_t)V, 2, &n[2]);
        w->d_cells = open_ext(w->file, "/frames/cell_vertices", 3, (hsize_t)N, MESH_KMAX, &n[3]);
        w->d_Q = open_ext(w->file, "/frames/Q", 3, (hsize_t)N, 2, &n[4]);
        w->d_t1 = open_ext(w->file, "/frames/t1_count", 1, 0, 0, &n[5]);
        bad = w->d_time < 0 || w->d_box < 0 || w->d_vert < 0 || w->d_cells < 0 || w->d_Q < 0 ||
              w->d_t1 < 0;
        for (int i = 1; i < 6; i++) bad |= n[i] != n[0];
        /* a file made without velocities is continued without them */
        if (!bad && H5Lexists(w->file, "/frames/velocity", H5P_DEFAULT) > 0) {
            hsize_t nv = 0, nv2 = 0;
            w->d_vel = open_ext(w->file, "/frames/velocity", 3, (hsize_t)N, 2, &nv);
            w->d_vel2 = open_ext(w->file, "/frames/velocity_2step", 3, (hsize_t)N, 2, &nv2);
            bad = w->d_vel < 0 || w->d_vel2 < 0 || nv != n[0] || nv2 != n[0];
        }
        for (int i = 0; i < nseries && !bad; i++) {
            char name[128];
            hsize_t r;
            snprintf(name, sizeof name, "/series/%s", series_names[i]);
            w->d_series[i] = open_ext(w->file, name, 1, 0, 0, &r);
            bad = w->d_series[i] < 0 || (i > 0 && r != rows);
            rows = r;
        }
    }
    if (bad) {
        snprintf(err, (size_t)errlen, "%s: cannot be continued (not a complete vmsim trajectory "
                 "of %d cells)", path, N);
        traj_close(w, err, 0);
        return NULL;
    }
    w->nframes = n[0];
    w->nrows = rows;
    return w;
oom:
    return writer_oom(w, err, errlen);
}

long traj_nframes_written(const traj_writer_t *w) { return (long)w->nframes; }
long traj_nrows_written(const traj_writer_t *w) { return (long)w->nrows; }

int traj_set_attr_string(traj_writer_t *w, const char *name, const char *value)
{
    if (H5Aexists(w->file, name) > 0 && H5Adelete(w->file, name) < 0) return -1;
    return attr_string(w->file, name, value);
}

int traj_set_attr_long(traj_writer_t *w, const char *name, long long value)
{
    if (H5Aexists(w->file, name) > 0 && H5Adelete(w->file, name) < 0) return -1;
    return attr_long(w->file, name, value);
}
