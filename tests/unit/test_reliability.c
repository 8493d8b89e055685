/* test_reliability.c - regression tests of issue 10's defects that need a
 * damaged trajectory: each damage is made with the HDF5 API on a copy of a
 * small vmsim run, and the programs (BIN, default bin) must refuse it with
 * exit 2 (bad input), never crash, never exit 0 or 3.
 *   2  a model attribute stored as an array (overflowed a stack buffer)
 *   4  /frames/t1_count shorter than the frames (read uninitialised memory)
 *   7  vmsim init= of a bad file (accepted, or exit 3 "at step 0")
 *   8  analysis of a bad geometry (inf/NaN box, zero areas, tangled, halved box)
 *   9  a file declaring N + 2^32 cells; corr dr=1e-9; vmsim N=10^7 beyond memory
 * The command-line and file-system defects are in tests/cli/reliability.sh. */
#define _POSIX_C_SOURCE 200809L

#include "runprog.h"
#include "testlib.h"

#include <hdf5.h>
#include <stdlib.h>

#define S(x) ((char *)(size_t)(x))

static char dir[512], base[600], bad[600];
static char vmsim[600], vman[600];
static int F, N, V;

/* Read /frames/<name> whole as doubles (caller frees); dims into d. */
static double *read_all(hid_t f, const char *name, hsize_t *d, int *rank, size_t *n)
{
    hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
    hid_t sp = H5Dget_space(ds);
    *rank = H5Sget_simple_extent_ndims(sp);
    H5Sget_simple_extent_dims(sp, d, NULL);
    *n = 1;
    for (int i = 0; i < *rank; i++) *n *= (size_t)d[i];
    double *b = malloc(sizeof(double) * *n);
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, b);
    H5Sclose(sp);
    H5Dclose(ds);
    return b;
}

static void write_all(hid_t f, const char *name, const double *b)
{
    hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, b);
    H5Dclose(ds);
}

/* Replace /frames/<name> by a dataset of the given shape, filled cyclically
 * from the old values; chunked and left unwritten when huge. */
static void reshape(hid_t f, const char *name, int rank, const hsize_t *nd, int huge)
{
    hsize_t d[3];
    int r;
    size_t n;
    double *old = read_all(f, name, d, &r, &n);
    H5Ldelete(f, name, H5P_DEFAULT);
    hid_t sp = H5Screate_simple(rank, nd, NULL);
    hid_t pl = H5Pcreate(H5P_DATASET_CREATE);
    hsize_t ch[3] = {1, 1, 1};
    if (huge) H5Pset_chunk(pl, rank, ch);
    hid_t ds = H5Dcreate2(f, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, pl, H5P_DEFAULT);
    if (!huge) {
        size_t m = 1;
        for (int i = 0; i < rank; i++) m *= (size_t)nd[i];
        double *b = malloc(sizeof(double) * m);
        for (size_t i = 0; i < m; i++) b[i] = old[i % n];
        H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, b);
        free(b);
    }
    H5Dclose(ds);
    H5Pclose(pl);
    H5Sclose(sp);
    free(old);
}

static void array_attr(hid_t f, const char *name, hsize_t n)
{
    H5Adelete(f, name);
    double v[100];
    for (int i = 0; i < 100; i++) v[i] = 4.0 + i;
    hid_t sp = H5Screate_simple(1, &n, NULL);
    hid_t a = H5Acreate2(f, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, v);
    H5Aclose(a);
    H5Sclose(sp);
}

typedef enum {
    ATTR_P0_100, ATTR_KA_3, T1_SHORT, TIME_NAN_LAST, CELLS_EMPTY, Q_RANK3_WIDE, BOX_WIDE,
    VERTEX_NAN, Q_NAN, CLOCKWISE, BOX_INF, GAMMA_NAN, ZERO_AREA, TANGLED, BOX_HALVED, HUGE_N
} damage_t;
static const char *const damage_name[] = {
    "P0 array of 100", "Ka array of 3", "t1_count shorter", "last time NaN", "every cell empty",
    "Q [F,N,3]", "box [F,4]", "NaN vertex", "NaN Q", "clockwise cells", "infinite box side",
    "NaN strain", "zero-area cells", "tangled vertices", "halved box", "N + 2^32 cells"};

/* bad = base with one damage (in every frame where it is per frame). */
static void damage(damage_t what)
{
    copy(base, bad);
    hid_t f = H5Fopen(bad, H5F_ACC_RDWR, H5P_DEFAULT);
    hsize_t d[3];
    int r;
    size_t n;
    double *b;
    switch (what) {
    case ATTR_P0_100: array_attr(f, "P0", 100); break;
    case ATTR_KA_3: array_attr(f, "Ka", 3); break;
    case T1_SHORT: {
        hsize_t nd[1] = {(hsize_t)F - 1};
        reshape(f, "/frames/t1_count", 1, nd, 0);
        break;
    }
    case TIME_NAN_LAST:
        b = read_all(f, "/frames/time", d, &r, &n);
        b[F - 1] = NAN;
        write_all(f, "/frames/time", b);
        free(b);
        break;
    case CELLS_EMPTY:
        b = read_all(f, "/frames/cell_vertices", d, &r, &n);
        for (size_t i = 0; i < n; i++) b[i] = -1;
        write_all(f, "/frames/cell_vertices", b);
        free(b);
        break;
    case Q_RANK3_WIDE: {
        hsize_t nd[3] = {(hsize_t)F, (hsize_t)N, 3};
        reshape(f, "/frames/Q", 3, nd, 0);
        break;
    }
    case BOX_WIDE: {
        hsize_t nd[2] = {(hsize_t)F, 4};
        reshape(f, "/frames/box", 2, nd, 0);
        break;
    }
    case VERTEX_NAN:
    case ZERO_AREA:
    case TANGLED:
        b = read_all(f, "/frames/vertices", d, &r, &n);
        for (int k = 0; k < F; k++) {
            double *x = b + (size_t)k * 2 * (size_t)V;
            if (what == VERTEX_NAN) x[2 * 3] = NAN;
            else if (what == ZERO_AREA)
                for (int v = 0; v < 2 * V; v++) x[v] = 1.0;
            else
                for (int v = 0; v + 1 < V; v += 2) { /* swap pairs of vertices */
                    double tx = x[2 * v], ty = x[2 * v + 1];
                    x[2 * v] = x[2 * v + 2];
                    x[2 * v + 1] = x[2 * v + 3];
                    x[2 * v + 2] = tx;
                    x[2 * v + 3] = ty;
                }
        }
        write_all(f, "/frames/vertices", b);
        free(b);
        break;
    case Q_NAN:
        b = read_all(f, "/frames/Q", d, &r, &n);
        for (int k = 0; k < F; k++) b[(size_t)k * 2 * (size_t)N + 1] = NAN;
        write_all(f, "/frames/Q", b);
        free(b);
        break;
    case CLOCKWISE:
        b = read_all(f, "/frames/cell_vertices", d, &r, &n);
        for (int k = 0; k < F; k++)
            for (int c = 0; c < N; c++) {
                double *l = b + ((size_t)k * (size_t)N + (size_t)c) * 16;
                int m = 0;
                while (m < 16 && l[m] >= 0) m++;
                for (int j = 0; j < m / 2; j++) {
                    double t = l[j];
                    l[j] = l[m - 1 - j];
                    l[m - 1 - j] = t;
                }
            }
        write_all(f, "/frames/cell_vertices", b);
        free(b);
        break;
    case BOX_INF:
    case GAMMA_NAN:
    case BOX_HALVED:
        b = read_all(f, "/frames/box", d, &r, &n);
        for (int k = 0; k < F; k++) {
            double *bx = b + 3 * k;
            if (what == BOX_INF) bx[0] = INFINITY;
            else if (what == GAMMA_NAN) bx[2] = NAN;
            else bx[0] *= 0.5, bx[1] *= 0.5;
        }
        write_all(f, "/frames/box", b);
        free(b);
        break;
    case HUGE_N: {
        hsize_t nc[3] = {(hsize_t)F, (hsize_t)N + 4294967296ULL, 16};
        hsize_t nq[3] = {(hsize_t)F, (hsize_t)N + 4294967296ULL, 2};
        reshape(f, "/frames/cell_vertices", 3, nc, 1);
        reshape(f, "/frames/Q", 3, nq, 1);
        break;
    }
    }
    H5Fclose(f);
}

/* Run `vmanalyze cmd bad [extra]` and check it refuses with 2. */
static void refuses(const char *cmd, damage_t what, const char *extra)
{
    char *argv[] = {vman, S(cmd), bad, S(extra), NULL};
    int rc = run(argv);
    CHECK(rc == 2, "vmanalyze %s on '%s': exit %d, expected 2", cmd, damage_name[what], rc);
}

static void sim_refuses(damage_t what)
{
    char ia[700], oa[700];
    snprintf(ia, sizeof ia, "init=%s", bad);
    snprintf(oa, sizeof oa, "out=%s/cont.h5", dir);
    char *argv[] = {vmsim, ia, S("t_end=1"), oa, S("quiet=1"), NULL};
    int rc = run(argv);
    CHECK(rc == 2, "vmsim init= '%s': exit %d, expected 2", damage_name[what], rc);
}

static void defect2_array_attributes(void)
{
    damage(ATTR_P0_100);
    refuses("obs", ATTR_P0_100, NULL);
    refuses("snapshot", ATTR_P0_100, "cols=pressure");  /* a column that needs the model */
    sim_refuses(ATTR_P0_100);
    damage(ATTR_KA_3);
    refuses("obs", ATTR_KA_3, NULL);
}

static void defect4_short_t1_count(void)
{
    damage(T1_SHORT);
    refuses("obs", T1_SHORT, NULL);
    refuses("t1rate", T1_SHORT, NULL);
    sim_refuses(T1_SHORT);
}

static void defect7_bad_init_files(void)
{
    const damage_t ds[] = {TIME_NAN_LAST, CELLS_EMPTY, Q_RANK3_WIDE, BOX_WIDE, VERTEX_NAN,
                           Q_NAN, CLOCKWISE, BOX_INF};
    for (size_t i = 0; i < sizeof ds / sizeof ds[0]; i++) {
        damage(ds[i]);
        sim_refuses(ds[i]);
    }
}

static void defect8_analysis_geometry(void)
{
    const damage_t ds[] = {BOX_INF, GAMMA_NAN, ZERO_AREA, TANGLED, BOX_HALVED};
    const char *const cmds[] = {"velocity", "t1rate", "corr", "defects", "field", "obs", "check"};
    for (size_t i = 0; i < sizeof ds / sizeof ds[0]; i++) {
        damage(ds[i]);
        for (size_t c = 0; c < sizeof cmds / sizeof cmds[0]; c++) refuses(cmds[c], ds[i], NULL);
    }
}

static void defect9_sizes(void)
{
    damage(HUGE_N);
    refuses("obs", HUGE_N, NULL);
    sim_refuses(HUGE_N);
    /* corr dr=1e-9: refused by name, not "out of memory" (exit 1) */
    copy(base, bad);
    char *argv[] = {vman, S("corr"), bad, S("dr=1e-9"), NULL};
    int rc = run(argv);
    CHECK(rc == 2, "corr dr=1e-9: exit %d, expected 2", rc);
    /* N = 10^7 needs more memory than this machine has (if it has less
     * than about 60 GB): refused at once */
    double mem = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGESIZE);
    if (mem < 5.0e10) {
        char oa[700];
        snprintf(oa, sizeof oa, "out=%s/huge.h5", dir);
        char *big[] = {vmsim, S("N=10000000"), S("t_end=0"), oa, S("quiet=1"), NULL};
        double t0 = now();
        rc = run(big);
        CHECK(rc == 2 && now() - t0 < 5.0, "vmsim N=10^7: exit %d after %.1f s", rc, now() - t0);
    } else {
        printf("  (vmsim N=10^7 not tried: this machine has %.0f GB)\n", mem / 1e9);
    }
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    const char *b = getenv("BIN") && getenv("BIN")[0] ? getenv("BIN") : "bin";
    const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(dir, sizeof dir, "%s/test_reliability.XXXXXX", tmp);
    if (!mkdtemp(dir)) {
        printf("FAIL: test_reliability: cannot make a temporary directory\n");
        return 1;
    }
    snprintf(vmsim, sizeof vmsim, "%s/vmsim", b);
    snprintf(vman, sizeof vman, "%s/vmanalyze", b);
    snprintf(base, sizeof base, "%s/base.h5", dir);
    snprintf(bad, sizeof bad, "%s/bad.h5", dir);
    char relaxed[600], o1[700], o2[700], o3[700];
    snprintf(relaxed, sizeof relaxed, "%s/relaxed.h5", dir);
    snprintf(o1, sizeof o1, "out=%s", relaxed);
    snprintf(o2, sizeof o2, "init=%s", relaxed);
    snprintf(o3, sizeof o3, "out=%s", base);
    char *mk1[] = {vmsim, S("N=25"), S("t_end=0"), o1, S("quiet=1"), NULL};
    char *mk2[] = {vmsim, o2, S("alpha=-1.6"), S("beta=-1.6"), S("t_end=1"),
                   S("frame_every=0.2"), o3, S("quiet=1"), NULL};
    if (run(mk1) != 0 || run(mk2) != 0) {
        printf("FAIL: test_reliability: cannot make the base run with %s\n", vmsim);
        return 1;
    }
    F = 6;
    N = 25;
    V = 50;
    RUN(defect2_array_attributes);
    RUN(defect4_short_t1_count);
    RUN(defect7_bad_init_files);
    RUN(defect8_analysis_geometry);
    RUN(defect9_sizes);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) printf("  cannot remove %s\n", dir);
    TESTS_DONE();
}
