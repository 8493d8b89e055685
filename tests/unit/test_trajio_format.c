/* The trajectory format as other tools see it (docs/FORMAT.md): every
 * dataset carries its attributes as variable-length UTF-8 strings, the
 * reader takes any pad width K of /frames/cell_vertices, refuses a cell
 * with more sides than MESH_KMAX and a file of a newer major format.
 *
 * The foreign files are made here with the HDF5 library directly (not
 * with trajio's writer): a vmsim-style file is rewritten with another K,
 * or with a newer format attribute. */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "frames.h"
#include "trajio.h"
#include "voronoi.h"

#include <hdf5.h>
#include <stdlib.h>
#include <unistd.h>

#define NF 2
static char err[512];
static char dir[256], path[512];
static mesh_t *m0;
static double Qxx[64], Qxy[64];

static void write_original(void)
{
    params_t p;
    params_defaults(&p);
    m0 = voronoi_random(40, 7, err, sizeof err);
    CHECK(m0 != NULL, "voronoi: %s", err);
    if (!m0) return;
    for (int c = 0; c < m0->N; c++) {
        Qxx[c] = 0.01 * c;
        Qxy[c] = -0.02 * c;
    }
    traj_provenance_t prov = {"vmsim", "test", "none", "test_trajio_format"};
    const char *names[3] = {"time", "q", "unknown_column"};
    traj_writer_t *w = traj_create(path, &p, &prov, m0->N, m0->V, 3, names, err, sizeof err);
    CHECK(w != NULL, "create: %s", err);
    if (!w) return;
    double row[3] = {0, 0.5, 1};
    for (int k = 0; k < NF; k++) {
        CHECK(traj_write_frame(w, m0, Qxx, Qxy, k, k, err, sizeof err) == 0, "%s", err);
        CHECK(traj_write_series(w, row, err, sizeof err) == 0, "%s", err);
    }
    CHECK(traj_close(w, err, sizeof err) == 0, "%s", err);
}

/* The string attribute name of object obj in file f: variable-length
 * UTF-8, its value into buf.  0 or -1. */
static int vlen_attr(hid_t f, const char *obj, const char *name, char *buf, size_t n)
{
    if (H5Aexists_by_name(f, obj, name, H5P_DEFAULT) <= 0) return -1;
    hid_t a = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    int ok = H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) > 0 &&
             H5Tget_cset(t) == H5T_CSET_UTF8;
    int rc = -1;
    if (ok) {
        hid_t s = H5Aget_space(a);
        hssize_t np = H5Sget_simple_extent_npoints(s);
        char **v = calloc((size_t)np, sizeof *v);
        if (v && H5Aread(a, t, v) >= 0) {
            buf[0] = '\0';
            for (hssize_t i = 0; i < np; i++) {
                size_t o = strlen(buf);
                snprintf(buf + o, n - o, "%s%s", i ? "," : "", v[i]);
                H5free_memory(v[i]);
            }
            rc = 0;
        }
        free(v);
        H5Sclose(s);
    }
    H5Tclose(t);
    H5Aclose(a);
    return rc;
}

static void test_dataset_attributes(void)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    CHECK(f >= 0, "open %s", path);
    if (f < 0) return;
    const char *ds[] = {"/frames/time", "/frames/box", "/frames/vertices",
                        "/frames/cell_vertices", "/frames/Q", "/frames/t1_count",
                        "/series/time", "/series/q"};
    char buf[1024];
    for (size_t i = 0; i < sizeof ds / sizeof ds[0]; i++) {
        CHECK(vlen_attr(f, ds[i], "units", buf, sizeof buf) == 0 && buf[0], "%s: units", ds[i]);
        CHECK(vlen_attr(f, ds[i], "description", buf, sizeof buf) == 0 && buf[0],
              "%s: description", ds[i]);
        CHECK(vlen_attr(f, ds[i], "dimensions", buf, sizeof buf) == 0 && buf[0],
              "%s: dimensions", ds[i]);
    }
    CHECK(vlen_attr(f, "/frames/box", "columns", buf, sizeof buf) == 0 &&
              !strcmp(buf, "Lx,Ly,gamma"),
          "box columns '%s'", buf);
    CHECK(vlen_attr(f, "/frames/Q", "columns", buf, sizeof buf) == 0 && !strcmp(buf, "Qxx,Qxy"),
          "Q columns '%s'", buf);
    CHECK(vlen_attr(f, "/frames/vertices", "columns", buf, sizeof buf) == 0 && !strcmp(buf, "x,y"),
          "vertices columns '%s'", buf);
    CHECK(vlen_attr(f, "/frames/cell_vertices", "padding", buf, sizeof buf) == 0 &&
              strstr(buf, "-1"),
          "padding '%s'", buf);
    int pad = 0;
    hid_t a = H5Aopen_by_name(f, "/frames/cell_vertices", "pad_value", H5P_DEFAULT, H5P_DEFAULT);
    CHECK(a >= 0 && H5Aread(a, H5T_NATIVE_INT, &pad) >= 0 && pad == -1, "pad_value %d", pad);
    if (a >= 0) H5Aclose(a);
    CHECK(vlen_attr(f, "/series/unknown_column", "description", buf, sizeof buf) == 0,
          "a column without a table entry still has a description");
    CHECK(vlen_attr(f, "/", "program", buf, sizeof buf) == 0 && !strcmp(buf, "vmsim"),
          "root program '%s'", buf);
    long long major = 0, minor = -1;
    a = H5Aopen_by_name(f, "/", "format", H5P_DEFAULT, H5P_DEFAULT);
    CHECK(a >= 0 && H5Aread(a, H5T_NATIVE_LLONG, &major) >= 0 && major == TRAJ_FORMAT, "format");
    if (a >= 0) H5Aclose(a);
    a = H5Aopen_by_name(f, "/", "format_minor", H5P_DEFAULT, H5P_DEFAULT);
    CHECK(a >= 0 && H5Aread(a, H5T_NATIVE_LLONG, &minor) >= 0 && minor == TRAJ_FORMAT_MINOR,
          "format_minor");
    if (a >= 0) H5Aclose(a);
    H5Fclose(f);

    /* and trajio's own reader gets the strings back */
    traj_reader_t *r = traj_open(path, err, sizeof err);
    CHECK(r != NULL, "%s", err);
    if (!r) return;
    CHECK(traj_attr_string(r, "program", buf, sizeof buf) == 0 && !strcmp(buf, "vmsim"),
          "traj_attr_string program '%s'", buf);
    CHECK(traj_attr_string(r, "command_line", buf, sizeof buf) == 0 &&
              !strcmp(buf, "test_trajio_format"),
          "command_line '%s'", buf);
    traj_reader_close(r);
}

/* Copy path to out with /frames/cell_vertices rewritten at width K (rows
 * padded with -1; with extra > 0 cell 0 gets `extra` made-up vertices
 * after its own) and the format attribute set to fmt. */
static int rewrite(const char *out, int K, int extra, long long fmt)
{
    hid_t src = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t dst = H5Fcreate(out, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (src < 0 || dst < 0) return -1;
    H5Ocopy(src, "/series", dst, "/series", H5P_DEFAULT, H5P_DEFAULT);
    hid_t g = H5Gcreate2(dst, "/frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const char *keep[] = {"time", "box", "vertices", "Q", "t1_count"};
    char name[64];
    for (int i = 0; i < 5; i++) {
        snprintf(name, sizeof name, "/frames/%s", keep[i]);
        H5Ocopy(src, name, dst, name, H5P_DEFAULT, H5P_DEFAULT);
    }
    /* root attributes: the parameters the analysis needs, and the format */
    const char *num[] = {"Ka", "A0", "Kp", "P0", "alpha"};
    for (int i = 0; i < 5; i++) {
        double v;
        hid_t a = H5Aopen(src, num[i], H5P_DEFAULT);
        H5Aread(a, H5T_NATIVE_DOUBLE, &v);
        H5Aclose(a);
        hid_t s = H5Screate(H5S_SCALAR);
        a = H5Acreate2(dst, num[i], H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
        H5Aclose(a);
        H5Sclose(s);
    }
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(dst, "format", H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_LLONG, &fmt);
    H5Aclose(a);
    /* a string as format 1.0 wrote them: fixed-length ASCII */
    hid_t st = H5Tcopy(H5T_C_S1);
    H5Tset_size(st, 6);
    a = H5Acreate2(dst, "program", st, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, st, "vmsim");
    H5Aclose(a);
    H5Tclose(st);
    H5Sclose(s);
    /* cell lists at width K */
    int N = m0->N;
    int *cv16 = malloc(sizeof(int) * NF * (size_t)N * MESH_KMAX);
    int *cvK = malloc(sizeof(int) * NF * (size_t)N * (size_t)K);
    hid_t d = H5Dopen2(src, "/frames/cell_vertices", H5P_DEFAULT);
    H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, cv16);
    H5Dclose(d);
    for (int k = 0; k < NF; k++)
        for (int c = 0; c < N; c++)
            for (int j = 0; j < K; j++) {
                int v = j < MESH_KMAX ? cv16[((size_t)k * N + c) * MESH_KMAX + j] : -1;
                if (c == 0 && extra && j >= m0->nv[0] && j < m0->nv[0] + extra) v = j;
                cvK[((size_t)k * N + c) * K + j] = v;
            }
    hsize_t dims[3] = {NF, (hsize_t)N, (hsize_t)K};
    s = H5Screate_simple(3, dims, NULL);
    d = H5Dcreate2(dst, "/frames/cell_vertices", H5T_STD_I32LE, s, H5P_DEFAULT, H5P_DEFAULT,
                   H5P_DEFAULT);
    herr_t e = H5Dwrite(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, cvK);
    H5Dclose(d);
    H5Sclose(s);
    free(cv16);
    free(cvK);
    H5Gclose(g);
    H5Fclose(src);
    H5Fclose(dst);
    return e < 0 ? -1 : 0;
}

static int max_sides(void)
{
    int n = 0;
    for (int c = 0; c < m0->N; c++)
        if (m0->nv[c] > n) n = m0->nv[c];
    return n;
}

static void test_any_pad_width(void)
{
    int K = max_sides() + 1; /* narrower than vmsim's 16, as another tool might write */
    CHECK(K < MESH_KMAX, "tissue has a cell of %d sides", K - 1);
    char out[600];
    int widths[2] = {K, MESH_KMAX + 8};
    for (int w = 0; w < 2; w++) {
        snprintf(out, sizeof out, "%s/k%d.h5", dir, widths[w]);
        CHECK(rewrite(out, widths[w], 0, TRAJ_FORMAT) == 0, "rewrite K = %d", widths[w]);
        traj_reader_t *r = traj_open(out, err, sizeof err);
        CHECK(r != NULL, "K = %d: %s", widths[w], err);
        if (!r) continue;
        mesh_t *m = mesh_alloc(traj_ncells(r), traj_nvertices(r));
        double qx[64], qy[64], t;
        int rc = traj_read_frame(r, 1, m, qx, qy, &t, NULL, err, sizeof err);
        CHECK(rc == 0, "K = %d: %s", widths[w], err);
        int same = rc == 0;
        for (int c = 0; same && c < m0->N; c++) {
            same &= m->nv[c] == m0->nv[c];
            for (int j = 0; j < MESH_KMAX; j++)
                same &= m->cv[c * MESH_KMAX + j] == m0->cv[c * MESH_KMAX + j];
        }
        CHECK(same, "K = %d: cell lists differ from the original", widths[w]);
        mesh_free(m);
        traj_reader_close(r);
        /* the analysis reader too */
        frames_t *f = NULL;
        rc = frames_open(out, 0, &f, err, sizeof err);
        CHECK(rc == AN_OK, "frames_open K = %d: %s", widths[w], err);
        if (rc == AN_OK) {
            rc = frames_load(f, 0, err, sizeof err);
            CHECK(rc == AN_OK && f->alive == m0->N, "frames_load K = %d: %s", widths[w], err);
            frames_close(f);
        }
    }
}

static void test_too_many_sides(void)
{
    char out[600];
    snprintf(out, sizeof out, "%s/k24.h5", dir);
    int extra = MESH_KMAX + 1 - m0->nv[0];
    CHECK(rewrite(out, MESH_KMAX + 8, extra, TRAJ_FORMAT) == 0, "rewrite");
    traj_reader_t *r = traj_open(out, err, sizeof err);
    CHECK(r != NULL, "%s", err);
    if (!r) return;
    mesh_t *m = mesh_alloc(traj_ncells(r), traj_nvertices(r));
    err[0] = '\0';
    int rc = traj_read_frame(r, 0, m, NULL, NULL, NULL, NULL, err, sizeof err);
    CHECK(rc == TRAJ_EBADFRAME && strstr(err, "cell 0") && strstr(err, "more than") &&
              strstr(err, "MESH_KMAX"),
          "rc %d, err '%s'", rc, err);
    mesh_free(m);
    traj_reader_close(r);
}

static void test_newer_major_refused(void)
{
    char out[600];
    snprintf(out, sizeof out, "%s/f2.h5", dir);
    CHECK(rewrite(out, MESH_KMAX, 0, TRAJ_FORMAT + 1) == 0, "rewrite");
    err[0] = '\0';
    traj_reader_t *r = traj_open(out, err, sizeof err);
    CHECK(r == NULL && strstr(err, "newer"), "err '%s'", err);
    traj_reader_close(r);
    frames_t *f = NULL;
    int rc = frames_open(out, 0, &f, err, sizeof err);
    CHECK(rc == AN_EINPUT && strstr(err, "newer"), "frames_open rc %d err '%s'", rc, err);
    frames_close(f);
    /* a file of our major version without format_minor (1.0) is read */
    snprintf(out, sizeof out, "%s/f1.h5", dir);
    CHECK(rewrite(out, MESH_KMAX, 0, TRAJ_FORMAT) == 0, "rewrite");
    r = traj_open(out, err, sizeof err);
    CHECK(r != NULL, "%s", err);
    char prog[32] = "";
    CHECK(r && traj_attr_string(r, "program", prog, sizeof prog) == 0 && !strcmp(prog, "vmsim"),
          "fixed-length string attribute: '%s'", prog);
    traj_reader_close(r);
}

/* Format 1.2: /frames/velocity and velocity_2step.  A file with them
 * round-trips the velocities (NaN too; velocity_2step starts as the state's
 * and traj_set_velocity_2step replaces the last frame's), refuses a frame
 * written without them, and is continued with them; a file without them
 * (format <= 1.1) reads as having none and is continued without; a velocity
 * dataset of the wrong shape, or one without the other, is refused. */
static void test_velocities(void)
{
    params_t p;
    params_defaults(&p);
    traj_provenance_t prov = {"vmsim", "test", "none", "test_trajio_format"};
    char vpath[600];
    snprintf(vpath, sizeof vpath, "%s/vel.h5", dir);
    int N = m0->N;
    double vx[64], vy[64], rx[64], ry[64];
    for (int c = 0; c < N; c++) {
        vx[c] = 0.5 * c;
        vy[c] = c == 3 ? NAN : -0.25 * c;
    }
    traj_writer_t *w = traj_create(vpath, &p, &prov, N, m0->V, 0, NULL, err, sizeof err);
    CHECK(w && traj_enable_velocity(w, err, sizeof err) == 0, "%s", err);
    if (!w) return;
    CHECK(traj_writer_has_velocity(w), "has velocity");
    CHECK(traj_write_frame(w, m0, Qxx, Qxy, 0, 0, err, sizeof err) != 0,
          "a frame without velocities is refused");
    CHECK(traj_write_frame_v(w, m0, Qxx, Qxy, vx, vy, 0, 0, err, sizeof err) == 0, "%s", err);
    CHECK(traj_set_velocity_2step(w, vy, vx, err, sizeof err) == 0, "%s", err);
    CHECK(traj_enable_velocity(w, err, sizeof err) == 0, "enabling twice is harmless");
    CHECK(traj_close(w, err, sizeof err) == 0, "%s", err);
    w = traj_reopen(vpath, N, m0->V, 0, NULL, err, sizeof err);
    CHECK(w && traj_writer_has_velocity(w), "continued with velocities: %s", err);
    if (w) {
        CHECK(traj_write_frame_v(w, m0, Qxx, Qxy, vy, vx, 1, 0, err, sizeof err) == 0, "%s", err);
        traj_close(w, err, sizeof err);
    }
    traj_reader_t *r = traj_open(vpath, err, sizeof err);
    CHECK(r && traj_has_velocity(r) && traj_nframes(r) == 2, "%s", err);
    if (r) {
        CHECK(traj_read_velocity(r, 0, TRAJ_V_STATE, rx, ry, err, sizeof err) == 0, "%s", err);
        int same = 1;
        for (int c = 0; c < N; c++)
            same &= rx[c] == vx[c] && (c == 3 ? isnan(ry[c]) : ry[c] == vy[c]);
        CHECK(same, "frame 0 velocities round-trip");
        CHECK(traj_read_velocity(r, 0, TRAJ_V_2STEP, rx, ry, err, sizeof err) == 0 &&
                  rx[5] == vy[5] && ry[5] == vx[5] && isnan(rx[3]),
              "frame 0's velocity_2step replaced");
        CHECK(traj_read_velocity(r, -1, TRAJ_V_STATE, rx, ry, err, sizeof err) == 0 &&
                  rx[5] == vy[5],
              "frame 1 (the continued one)");
        CHECK(traj_read_velocity(r, -1, TRAJ_V_2STEP, rx, ry, err, sizeof err) == 0 &&
                  rx[5] == vy[5],
              "frame 1's velocity_2step is its state's until replaced");
        CHECK(traj_read_velocity(r, 2, TRAJ_V_STATE, rx, ry, err, sizeof err) == TRAJ_EBADFRAME,
              "no frame 2");
        traj_reader_close(r);
    }
    /* the original file (no velocities): none read, continued without */
    r = traj_open(path, err, sizeof err);
    CHECK(r && !traj_has_velocity(r), "a file without velocities");
    if (r) {
        CHECK(traj_read_velocity(r, 0, TRAJ_V_2STEP, rx, ry, err, sizeof err) == TRAJ_EBADFRAME,
              "none to read");
        traj_reader_close(r);
    }
    char cpath[600], cmd[1300];
    snprintf(cpath, sizeof cpath, "%s/novel.h5", dir);
    snprintf(cmd, sizeof cmd, "cp %s %s", path, cpath);
    CHECK(system(cmd) == 0, "cp");
    const char *names[3] = {"time", "q", "unknown_column"};
    w = traj_reopen(cpath, N, m0->V, 3, names, err, sizeof err);
    CHECK(w && !traj_writer_has_velocity(w), "continued without velocities: %s", err);
    if (w) {
        double row[3] = {2, 0.5, 1};
        CHECK(traj_write_frame_v(w, m0, Qxx, Qxy, vx, vy, 2, 2, err, sizeof err) == 0 &&
                  traj_write_series(w, row, err, sizeof err) == 0,
              "%s", err);
        traj_close(w, err, sizeof err);
    }
    r = traj_open(cpath, err, sizeof err);
    CHECK(r && !traj_has_velocity(r) && traj_nframes(r) == NF + 1, "still without: %s", err);
    if (r) traj_reader_close(r);
    /* one velocity dataset without the other, then one of the wrong shape:
     * refused by name */
    hid_t f = H5Fopen(vpath, H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "/frames/velocity_2step", H5P_DEFAULT);
    H5Fclose(f);
    r = traj_open(vpath, err, sizeof err);
    CHECK(!r && strstr(err, "together"), "one without the other refused: %s", err);
    if (r) traj_reader_close(r);
    f = H5Fopen(vpath, H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "/frames/velocity", H5P_DEFAULT);
    hsize_t d[3] = {2, (hsize_t)N, 3};
    hid_t sp = H5Screate_simple(3, d, NULL);
    hid_t ds = H5Dcreate2(f, "/frames/velocity", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT);
    H5Dclose(ds);
    ds = H5Dcreate2(f, "/frames/velocity_2step", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT,
                    H5P_DEFAULT);
    H5Dclose(ds);
    H5Sclose(sp);
    H5Fclose(f);
    r = traj_open(vpath, err, sizeof err);
    CHECK(!r && strstr(err, "/frames/velocity"), "wrong shape refused: %s", err);
    if (r) traj_reader_close(r);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/vm_trajfmt_XXXXXX");
    if (!mkdtemp(dir)) return 1;
    snprintf(path, sizeof path, "%s/orig.h5", dir);
    RUN(write_original);
    if (m0) {
        RUN(test_dataset_attributes);
        RUN(test_any_pad_width);
        RUN(test_too_many_sides);
        RUN(test_newer_major_refused);
        RUN(test_velocities);
    }
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) return 1;
    mesh_free(m0);
    TESTS_DONE();
}
