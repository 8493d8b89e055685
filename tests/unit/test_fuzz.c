/* test_fuzz.c - a seeded mutational fuzzer over trajectories and command lines.
 *
 * From one small valid run (made by vmsim), each input is either a copy of
 * the trajectory with one structured mutation (an element set to NaN, inf,
 * 0, a huge or random value; a dataset reshaped, shortened, given a huge
 * extent, retyped or deleted; a root attribute made an array, a string, NaN
 * or deleted; the file truncated) fed to a vmanalyze command or to
 * vmsim init=, or a random command line of vmsim, vmanalyze, vmmeanfield or
 * vmtsvcmp (random keys, typos, duplicates, bad numbers).  Each program
 * runs as a child with a time limit.
 *
 * Pass: no crash (a signal, or a sanitizer's exit code), no hang, and exit
 * 2 (never 0) for every input that is invalid whatever the command:
 * unknown or duplicate keys, malformed numbers, and the trajectory
 * mutations that no valid file can have (non-finite positions, box, time or
 * Q, wrong shapes, missing frame datasets, a truncated file).
 *
 * Environment: BIN (programs, default bin), FUZZ_BUDGET (inputs, default
 * 300, about 15 s on 2 cores, each input being a process start; 150 under
 * SAN=1), FUZZ_SEED (default 1).  Under `make check SAN=1` the programs are
 * the sanitizer build; `make fuzz` runs a long budget there. */
#define _POSIX_C_SOURCE 200809L

#include "runprog.h"
#include "testlib.h"

#include <errno.h>
#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* a string literal where exec wants char * */
#define S(x) ((char *)(size_t)(x))
#define SAN_EXIT 86 /* ASAN_OPTIONS/UBSAN_OPTIONS exitcode: a sanitizer report */

static const char *bin = "bin";
static char dir[512], base[600], work[600], scratch[600];
static double base_tlast;
static unsigned long long rs = 88172645463325252ULL;
static char last_mutation[160] = "none";  /* what mutate() did, for the report */

static unsigned long long rnd(void)
{
    rs ^= rs << 13;
    rs ^= rs >> 7;
    rs ^= rs << 17;
    return rs;
}
static int rndi(int n) { return (int)(rnd() % (unsigned long long)n); }

/* ---- trajectory mutations (on work) ---- */

static const char *const frame_sets[] = {"/frames/time", "/frames/box", "/frames/vertices",
                                         "/frames/cell_vertices", "/frames/Q", "/frames/t1_count"};
#define NSETS 6
static const char *const attrs[] = {"Ka", "A0", "Kp", "P0", "alpha", "beta", "dt", "program",
                                    "align", "t2_area"};
#define NATTRS 10

static int dims_of(hid_t d, hsize_t *dims)
{
    hid_t s = H5Dget_space(d);
    int r = H5Sget_simple_extent_ndims(s);
    H5Sget_simple_extent_dims(s, dims, NULL);
    H5Sclose(s);
    return r;
}

/* Set one random element of dataset set to v.  Returns whether this makes
 * the file invalid for sure. */
static int mut_poke(hid_t f, int set, double v)
{
    hid_t d = H5Dopen2(f, frame_sets[set], H5P_DEFAULT);
    hsize_t dims[3] = {1, 1, 1}, start[3], cnt[3] = {1, 1, 1};
    int r = dims_of(d, dims);
    for (int i = 0; i < r; i++) start[i] = (hsize_t)rndi((int)dims[i]);
    /* frames are validated when they are read; every command reads the last
     * (the times are all checked when the file is opened) */
    if (set != 0) start[0] = dims[0] - 1;
    hid_t fs = H5Dget_space(d);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, cnt, NULL);
    hid_t ms = H5Screate_simple(r, cnt, NULL);
    long long iv = isfinite(v) ? (long long)fmax(fmin(v, 4e18), -4e18) : -7;
    if (set == 3 || set == 5) {
        H5Dwrite(d, H5T_NATIVE_LLONG, ms, fs, H5P_DEFAULT, &iv);
    } else {
        H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, &v);
    }
    H5Sclose(ms);
    H5Sclose(fs);
    H5Dclose(d);
    /* non-finite positions, box, time or Q: no valid file has them */
    if (!isfinite(v) && set != 3 && set != 5) return 1;
    if (set == 1 && start[1] < 2 && !(v > 0)) return 1;   /* Lx or Ly not positive */
    if (set == 5 && iv < 0) return 1;                      /* a negative T1 count */
    return 0;
}

/* Replace dataset set by one of another shape (or a huge unwritten extent,
 * or another type), filled from the old values.  Invalid for sure. */
static int mut_reshape(hid_t f, int set)
{
    hid_t d = H5Dopen2(f, frame_sets[set], H5P_DEFAULT);
    hsize_t dims[4] = {1, 1, 1, 1};
    int r = dims_of(d, dims);
    size_t n = 1;
    for (int i = 0; i < r; i++) n *= (size_t)dims[i];
    double *old = malloc(sizeof(double) * (n + 1));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, old);
    H5Dclose(d);
    H5Ldelete(f, frame_sets[set], H5P_DEFAULT);
    int kind = rndi(6), nr = r;
    hsize_t nd[4] = {dims[0], dims[1], dims[2], 2};
    hid_t type = H5T_NATIVE_DOUBLE;
    int huge = 0;
    switch (kind) {
    case 0: nd[0] = dims[0] > 1 ? dims[0] - 1 : 2; break;           /* fewer or more frames */
    case 1: nd[r > 1 ? 1 : 0] += 1 + (hsize_t)rndi(3); break;        /* another size */
    case 2: nr = r < 3 ? r + 1 : r - 1; break;                       /* another rank */
    case 3: nd[r - 1] = r > 1 && dims[r - 1] > 1 ? dims[r - 1] - 1 : dims[r - 1] + 1; break;
    case 4: huge = 1; nd[r > 1 ? 1 : 0] += 4294967296ULL; break;     /* 2^32 more */
    default: type = H5T_NATIVE_CHAR; nd[0] = dims[0] + 1; break;     /* another type, size */
    }
    hid_t sp = H5Screate_simple(nr, nd, NULL);
    hid_t pl = H5Pcreate(H5P_DATASET_CREATE);
    if (huge) {
        hsize_t ch[4] = {1, 1, 1, 1};
        H5Pset_chunk(pl, nr, ch);
    }
    hid_t nd_ = H5Dcreate2(f, frame_sets[set], type, sp, H5P_DEFAULT, pl, H5P_DEFAULT);
    if (!huge) {
        size_t m = 1;
        for (int i = 0; i < nr; i++) m *= (size_t)nd[i];
        double *buf = malloc(sizeof(double) * m);
        for (size_t i = 0; i < m; i++) buf[i] = old[i % n];
        H5Dwrite(nd_, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
        free(buf);
    }
    H5Dclose(nd_);
    H5Pclose(pl);
    H5Sclose(sp);
    free(old);
    /* an int8 copy of the same shape would be a lossy but valid file */
    return kind != 5 || set < 5;
}

/* A root attribute made an array, a string, NaN, or deleted. */
static void mut_attr(hid_t f, const char *name)
{
    if (H5Aexists(f, name) > 0) H5Adelete(f, name);
    int kind = rndi(4);
    if (kind == 3) return; /* deleted */
    hid_t sp, a;
    if (kind == 0) {
        hsize_t n = 1 + (hsize_t)rndi(200);
        double v[200];
        for (int i = 0; i < 200; i++) v[i] = 1.0 + i;
        sp = H5Screate_simple(1, &n, NULL);
        a = H5Acreate2(f, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, H5T_NATIVE_DOUBLE, v);
    } else if (kind == 1) {
        hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, 6);
        sp = H5Screate(H5S_SCALAR);
        a = H5Acreate2(f, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, t, "bogus");
        H5Tclose(t);
    } else {
        double v = kind == 2 && rndi(2) ? NAN : -INFINITY;
        sp = H5Screate(H5S_SCALAR);
        a = H5Acreate2(f, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
    }
    H5Aclose(a);
    H5Sclose(sp);
}

static const double specials[] = {NAN, INFINITY, -INFINITY, 0.0, -1.0, 1e300, -1e300, 1e-300,
                                  0.5, 3.0, 2147483648.0, -2147483649.0};

/* One mutated copy of base at work.  Returns 1 when invalid for sure. */
static int mutate(void)
{
    copy(base, work);
    int what = rndi(10);
    snprintf(last_mutation, sizeof last_mutation, "kind %d", what);
    if (what == 9) { /* truncated */
        struct stat st;
        stat(work, &st);
        if (truncate(work, (off_t)(st.st_size * (0.1 + 0.8 * (double)rndi(1000) / 1000))) != 0)
            return 0;
        return 1;
    }
    hid_t f = H5Fopen(work, H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0) return 0;
    int invalid = 0, set = rndi(NSETS);
    if (what < 4) {
        double v = specials[rndi(12)];
        if (rndi(3) == 0) v = (double)rndi(60) - 10.0 + (double)rndi(1000) / 1000.0;
        invalid = mut_poke(f, set, v);
        snprintf(last_mutation, sizeof last_mutation, "%s element := %g", frame_sets[set], v);
    } else if (what < 6) {
        invalid = mut_reshape(f, set);
        snprintf(last_mutation, sizeof last_mutation, "%s reshaped", frame_sets[set]);
        if (set == 5) invalid = 0;  /* the optional T1 counts: shape errors are bad for some */
    } else if (what < 8) {
        const char *an = attrs[rndi(NATTRS)];
        mut_attr(f, an);
        snprintf(last_mutation, sizeof last_mutation, "attribute %s", an);
    } else {
        const char *gone = rndi(4) ? frame_sets[set] : "/frames";
        H5Ldelete(f, gone, H5P_DEFAULT);
        snprintf(last_mutation, sizeof last_mutation, "%s deleted", gone);
        invalid = set != 5;
    }
    H5Fclose(f);
    return invalid;
}

/* ---- command lines ---- */

static const char *const values[] = {"0", "-1", "1", "0.5", "2", "nan", "inf", "-inf", "1e300",
                                     "-1e300", "", "abc", "1.2.3", "2147483648", "-2147483649",
                                     "99999999999999999999999", "0x10", "1e-300", "neighbours",
                                     "radius:3", "radius:11", "equal", "3e-2", "-0"};
#define NVALUES 24
static const char *const sim_keys[] = {"Ka", "A0", "Kp", "P0", "alpha", "beta", "m", "tau_q", "nu",
                                       "align", "align_weight", "dt", "t1_threshold",
                                       "t1_new_len", "t2_area", "seed", "shear_dgamma",
                                       "shear_every", "frame_every", "series_every",
                                       "checkpoint_every", "N", "quiet", "relax_ftol"};
#define NSIMKEYS 24
static const char *const an_cmds[] = {"obs", "check", "snapshot", "velocity", "t1rate", "corr",
                                      "defects", "field"};
#define NCMDS 8
static const char *const an_keys[] = {"from", "to", "frame", "tau", "dr", "rmax", "nx", "ny",
                                      "every", "blocks", "mean", "series", "n_t0", "vmin", "lw",
                                      "rcut", "qth", "cols", "Rlo", "Rhi", "centroids"};
#define NANKEYS 21
static const char *const mf_keys[] = {"m", "ab_min", "ab_max", "ab_step", "n", "Kp", "P0", "Ka", "A0"};

static char argbuf[20][160];
static char *args[20];

/* Append a random extra argument; returns 1 if it makes the line invalid
 * for sure (an unknown key, a duplicate of known, a malformed pair). */
static int extra(int *na, const char *const *keys, int nkeys, const char *known)
{
    char *b = argbuf[*na];
    int kind = rndi(10), invalid = 0;
    if (kind == 0) {
        snprintf(b, 160, "%sx=1", keys[rndi(nkeys)]);  /* a typo: unknown */
        invalid = 1;
    } else if (kind == 1 && known) {
        snprintf(b, 160, "%s", known);                  /* a duplicate */
        invalid = 1;
    } else if (kind == 2) {
        snprintf(b, 160, "%s", rndi(2) ? "novalue" : "=3");
        invalid = 1;
    } else {
        snprintf(b, 160, "%s=%s", keys[rndi(nkeys)], values[rndi(NVALUES)]);
    }
    args[(*na)++] = b;
    return invalid;
}

/* ---- the campaign ---- */

typedef struct {
    long inputs, crashes, hangs, accepted, refused, failed1;
} tally_t;

static void judge(tally_t *t, int rc, int invalid, char *const argv[])
{
    t->inputs++;
    const char *what = NULL;
    if (rc == EXIT_HANG) { t->hangs++; what = "hang"; }
    else if (rc < 0 || rc >= 128 || rc == SAN_EXIT) { t->crashes++; what = "crash"; }
    else if (invalid && rc == 0) { t->accepted++; what = "exit 0 on an invalid input"; }
    else if (rc == 2) t->refused++;
    else if (rc == 1) t->failed1++;
    if (what && t->crashes + t->hangs + t->accepted <= 8) {
        printf("  fuzz: %s (status %d):", what, rc);
        for (int i = 0; argv[i]; i++) printf(" '%s'", argv[i]);
        printf("\n");
        if (invalid || rc < 0) {
            /* keep the input for a look */
            char keep[700];
            snprintf(keep, sizeof keep, "%s.%ld", work, t->inputs);
            copy(work, keep);
            printf("  fuzz: input kept as %s (mutation: %s)\n", keep, last_mutation);
        }
    }
}

static void fuzz(void)
{
    const char *b = getenv("BIN");
    if (b && b[0]) bin = b;
    /* the sanitizer build starts each program several times slower */
    const char *san = getenv("SAN");
    long budget = getenv("FUZZ_BUDGET") ? atol(getenv("FUZZ_BUDGET"))
                  : san && !strcmp(san, "1") ? 150 : 300;
    unsigned long long seed = getenv("FUZZ_SEED") ? strtoull(getenv("FUZZ_SEED"), NULL, 10) : 1;
    rs ^= seed * 0x9E3779B97F4A7C15ULL;
    if (!rs) rs = 1;
    setenv("ASAN_OPTIONS", "exitcode=86:abort_on_error=0", 1);
    setenv("UBSAN_OPTIONS", "exitcode=86:print_stacktrace=1", 1);
    char vmsim[600], vman[600], vmmf[600], vmtc[600], relaxed[600], o1[700], o2[700], o3[700];
    snprintf(vmsim, sizeof vmsim, "%s/vmsim", bin);
    snprintf(vman, sizeof vman, "%s/vmanalyze", bin);
    snprintf(vmmf, sizeof vmmf, "%s/vmmeanfield", bin);
    snprintf(vmtc, sizeof vmtc, "%s/vmtsvcmp", bin);
    snprintf(relaxed, sizeof relaxed, "%s/relaxed.h5", dir);
    snprintf(base, sizeof base, "%s/base.h5", dir);
    snprintf(work, sizeof work, "%s/work.h5", dir);
    snprintf(scratch, sizeof scratch, "%s/out.h5", dir);
    snprintf(o1, sizeof o1, "out=%s", relaxed);
    snprintf(o2, sizeof o2, "init=%s", relaxed);
    snprintf(o3, sizeof o3, "out=%s", base);
    char *mk1[] = {vmsim, S("N=16"), S("t_end=0"), o1, S("quiet=1"), NULL};
    char *mk2[] = {vmsim, o2, S("alpha=-1.6"), S("beta=-1.6"), S("t_end=0.6"),
                   S("frame_every=0.2"), o3, S("quiet=1"), NULL};
    int r1 = run(mk1), r2 = r1 == 0 ? run(mk2) : -1;
    CHECK(r1 == 0 && r2 == 0, "cannot make the base run (%d, %d)", r1, r2);
    if (r1 || r2) return;
    base_tlast = 0.6;

    tally_t t = {0, 0, 0, 0, 0, 0};
    double t0 = now();
    char fa[700], oa[700], ia[700], tend[64];
    snprintf(fa, sizeof fa, "%s", work);
    snprintf(oa, sizeof oa, "out=%s", scratch);
    snprintf(ia, sizeof ia, "init=%s", work);
    snprintf(tend, sizeof tend, "t_end=%g", base_tlast + 0.06);
    while (t.inputs < budget) {
        int mode = rndi(10), na = 0, invalid = 0;
        if (mode < 6) { /* a mutated trajectory */
            invalid = mutate();
            if (rndi(4) == 0) {
                args[na++] = vmsim;
                args[na++] = ia;
                args[na++] = tend;
                args[na++] = oa;
                args[na++] = S("quiet=1");
            } else {
                args[na++] = vman;
                args[na++] = S(an_cmds[rndi(NCMDS)]);
                args[na++] = fa;
            }
        } else { /* a command line */
            copy(base, work);
            int prog = rndi(4), n_extra = 1 + rndi(3);
            if (prog == 0) {
                args[na++] = vmsim;
                args[na++] = ia;
                args[na++] = tend;
                args[na++] = oa;
                args[na++] = S("quiet=1");
                for (int i = 0; i < n_extra; i++) invalid |= extra(&na, sim_keys, NSIMKEYS, tend);
            } else if (prog == 1) {
                args[na++] = vman;
                args[na++] = S(an_cmds[rndi(NCMDS)]);
                args[na++] = fa;
                for (int i = 0; i < n_extra; i++) invalid |= extra(&na, an_keys, NANKEYS, NULL);
                /* the same key twice */
                if (rndi(4) == 0 && na > 3 && strchr(args[na - 1], '=') && args[na - 1][0] != '=') {
                    args[na] = args[na - 1];
                    na++;
                    invalid = 1;
                }
            } else if (prog == 2) {
                args[na++] = vmmf;
                args[na++] = S("m=-1");
                for (int i = 0; i < n_extra; i++) invalid |= extra(&na, mf_keys, 9, "m=-1");
            } else {
                static char ra[700], nw[700];
                snprintf(ra, sizeof ra, "ref=%s", "tests/unit/testlib.h");
                snprintf(nw, sizeof nw, "new=%s", "tests/unit/testlib.h");
                static const char *const tk[] = {"tol", "tol.q", "ref", "new"};
                args[na++] = vmtc;
                args[na++] = ra;
                args[na++] = nw;
                for (int i = 0; i < n_extra; i++) invalid |= extra(&na, tk, 4, ra);
            }
        }
        args[na] = NULL;
        int rc = run(args);
        judge(&t, rc, invalid, args);
        unlink(scratch);
    }
    double el = now() - t0;
    printf("  fuzz: budget %ld inputs (seed %llu, %s): %ld crashes, %ld hangs, %ld exit 0 on "
           "an invalid input; %ld refused with 2, %ld exit 1; %.1f s\n",
           budget, seed, bin, t.crashes, t.hangs, t.accepted, t.refused, t.failed1, el);
    CHECK(t.crashes == 0 && t.hangs == 0 && t.accepted == 0,
          "%ld crashes, %ld hangs, %ld invalid inputs accepted", t.crashes, t.hangs, t.accepted);
    CHECK(t.refused > budget / 4, "only %ld of %ld refused: is the fuzzer reaching the programs?",
          t.refused, budget);
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(dir, sizeof dir, "%s/test_fuzz.XXXXXX", tmp);
    if (!mkdtemp(dir)) {
        printf("FAIL: test_fuzz: cannot make a temporary directory\n");
        return 1;
    }
    RUN(fuzz);
    if (!tl_cases_failed) {
        char cmd[700];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        if (system(cmd) != 0) printf("  cannot remove %s\n", dir);
    } else {
        printf("  fuzz: inputs kept in %s\n", dir);
    }
    TESTS_DONE();
}
