/* vmsim - simulate the nematic vertex model and write an HDF5 trajectory.
 *
 * Files, for out=OUT:
 *   OUT            the finished run; a file at OUT is always complete
 *   OUT.tmp        the run being written (renamed to OUT when complete)
 *   OUT.ckpt       the latest checkpoint: the trajectory so far plus the
 *                  exact state (checkpoint.h), written every
 *                  checkpoint_every and on SIGTERM/SIGINT/SIGHUP, atomically
 *                  (OUT.ckpt.tmp, fsync, rename); removed when the run
 *                  finishes.  Rerunning the same command resumes from it,
 *                  and the finished datasets are bit-identical to those of
 *                  an uninterrupted run.
 *   FAILED         OUT with ".h5" replaced by ".failed.h5" (OUT.failed.h5
 *                  when OUT does not end in .h5): after a numerical failure,
 *                  the frames up to the last good one, root attributes
 *                  failed = 1 and failure = the message.
 * Exit status (VMSIM_EXIT_*): 0 success; 1 other failure (I/O, memory:
 * OUT.tmp removed, OUT.ckpt kept); 2 bad input (nothing written, nothing
 * changed); 3 numerical failure (FAILED kept); 4 interrupted by a signal
 * (OUT.ckpt written: rerun the same command to resume). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, isatty, fsync, sigaction */

#include "cellvel.h"
#include "checkpoint.h"
#include "params.h"
#include "simd.h"
#include "sim.h"
#include "trajio.h"
#include "version.h"
#include "voronoi.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>


enum {
    VMSIM_EXIT_OK = 0,
    VMSIM_EXIT_FAIL = 1,
    VMSIM_EXIT_INPUT = 2,
    VMSIM_EXIT_NUMERIC = 3,
    VMSIM_EXIT_INTERRUPTED = 4
};

#define NAME_MAX_LEN (PARAMS_PATH_MAX + 16)
static char tmp_path[NAME_MAX_LEN];   /* OUT.tmp, while it may be partial */
static volatile sig_atomic_t got_signal = 0, in_loop = 0;

static void on_signal(int sig)
{
    if (in_loop) {
        got_signal = sig;  /* the step loop writes a checkpoint and exits 4 */
        return;
    }
    /* before the first step there is no state worth keeping: a rerun starts
     * (or resumes) exactly as this run did */
    static const char msg[] = "vmsim: interrupted before the first step (rerun the same "
                              "command to start again)\n";
    if (tmp_path[0]) unlink(tmp_path);
    if (write(2, msg, sizeof msg - 1) < 0) _exit(VMSIM_EXIT_INTERRUPTED);
    _exit(VMSIM_EXIT_INTERRUPTED);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* params_validate keeps t/dt below PARAMS_MAX_STEPS, so this cannot overflow */
static long steps_of(double t, double dt) { return (long)llround(t / dt); }

static void progress(long k, long n, double t_start, int final)
{
    double el = now_s() - t_start, rate = el > 0 ? (double)k / el : 0.0;
    double eta = rate > 0 ? (double)(n - k) / rate : 0.0;
    fprintf(stderr, "\rvmsim: %5.1f%%  %8.0f steps/s  ETA %4.0fm%02.0fs ", n ? 100.0 * k / n : 100.0,
            rate, floor(eta / 60), fmod(eta, 60.0));
    if (final) fputc('\n', stderr);
}

/* Resources of a run, released in one place whatever happens. */
typedef struct {
    char *cmdline;
    mesh_t *m;         /* until the simulation owns it */
    double *Q0;
    double *vel;       /* [6N] cell velocities: this step's, the last computed, a mean */
    traj_writer_t *w;
    sim_t *s;
    int hdf5_broken;   /* a write or close failed: HDF5 may crash in its exit handler */
    char ckpt[NAME_MAX_LEN], ckpt_tmp[NAME_MAX_LEN], failed[NAME_MAX_LEN];
} run_t;

static int finish(run_t *r, int code, const char *msg)
{
    char err[64];
    if (r->w && traj_close(r->w, err, 0) != 0) r->hdf5_broken = 1;
    r->w = NULL;
    if (code != 0 && tmp_path[0]) unlink(tmp_path);
    if (code != 0 && r->ckpt_tmp[0]) unlink(r->ckpt_tmp);
    if (r->s) sim_free(r->s);
    else mesh_free(r->m);
    free(r->Q0);
    free(r->vel);
    free(r->cmdline);
    if (msg) fprintf(stderr, "vmsim: %s\n", msg);
    if (code == VMSIM_EXIT_FAIL && r->ckpt[0] && access(r->ckpt, F_OK) == 0)
        fprintf(stderr, "vmsim: checkpoint %s kept: rerun the same command to resume\n", r->ckpt);
    if (r->hdf5_broken) {
        /* after a failed write (a full disk) HDF5's own exit handler retries
         * the flush and can crash: leave without it, everything is closed */
        fflush(stderr);
        _exit(code);
    }
    return code;
}

/* ---- files ---- */

static int fsync_path(const char *path)
{
    int fd = open(path, O_RDONLY);
    if (fd < 0) return -1;
    int e = fsync(fd);
    close(fd);
    return e;
}

/* The directory holding path, synced so that a rename in it is durable. */
static void fsync_dir_of(const char *path)
{
    char dir[NAME_MAX_LEN];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (!slash) snprintf(dir, sizeof dir, ".");
    else if (slash == dir) dir[1] = '\0';
    else *slash = '\0';
    fsync_path(dir); /* best effort: some file systems refuse it on directories */
}

static int copy_file(const char *from, const char *to)
{
    int in = open(from, O_RDONLY), out = -1, rc = -1;
    if (in < 0) return -1;
    out = open(to, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) {
        static char buf[1 << 16];
        ssize_t n;
        rc = 0;
        while ((n = read(in, buf, sizeof buf)) > 0) {
            for (ssize_t o = 0; o < n;) {
                ssize_t wr = write(out, buf + o, (size_t)(n - o));
                if (wr < 0) {
                    if (errno == EINTR) continue;
                    rc = -1;
                    break;
                }
                o += wr;
            }
            if (rc) break;
        }
        if (n < 0) rc = -1;
        if (close(out) != 0) rc = -1;
    }
    close(in);
    return rc;
}

/* The name of the kept trajectory of a failed run. */
static void failed_name(const char *out, char *buf, size_t n)
{
    size_t l = strlen(out);
    if (l > 3 && strcmp(out + l - 3, ".h5") == 0)
        snprintf(buf, n, "%.*s.failed.h5", (int)(l - 3), out);
    else
        snprintf(buf, n, "%s.failed.h5", out);
}

static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

/* ---- parameters of a continued run ---- */

/* Keys a continued run (init=) takes from its file unless given: the model,
 * the numerics and the protocol, everything but how this run starts, ends
 * and is written (threads and simd among those; same_run below lists the
 * keys a checkpoint's run may differ by). */
static int inherited(const char *key)
{
    static const char *const own[] = {"N", "seed", "init_lloyd", "relax_ftol", "relax_tmax",
                                      "relax_t2_area", "relax_method", "t_end", "checkpoint_every",
                                      "threads", "simd", "out", "init", "quiet", NULL};
    for (int i = 0; own[i]; i++)
        if (strcmp(own[i], key) == 0) return 0;
    return 1;
}

/* The value of key stored in the root attributes of r, as text params_set
 * accepts.  0, or -1 when absent or unreadable. */
static int stored_value(traj_reader_t *r, const param_info_t *q, char *buf, int n)
{
    double v;
    if (params_type_is_text(q->type))
        return traj_attr_string(r, q->key, buf, n);
    if (traj_attr_double(r, q->key, &v) != 0) return -1;
    snprintf(buf, (size_t)n, "%.17g", v);
    return 0;
}

/* The shortest decimal text that reads back as v. */
static void shortest(double v, char *buf, int n)
{
    for (int prec = 6; prec <= 17; prec++) {
        snprintf(buf, (size_t)n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) return;
    }
}

/* The argument "key=value" of key (params_given said there is one). */
static const char *given_arg(int argc, char **argv, const char *key)
{
    size_t kl = strlen(key);
    for (int i = 0; i < argc; i++)
        if (strncmp(argv[i], key, kl) == 0 && argv[i][kl] == '=') return argv[i];
    return key;
}

/* Take every inherited parameter not given on the command line from r;
 * report the ones given that differ from the file. */
static int inherit_params(params_t *p, traj_reader_t *r, const char *path, int argc, char **argv,
                          int quiet, char *err, int errlen)
{
    char over[1024] = "";
    size_t ol = 0;
    for (const param_info_t *q = params_table; q->key; q++) {
        if (!inherited(q->key)) continue;
        char val[PARAMS_PATH_MAX], mine[PARAMS_PATH_MAX];
        if (stored_value(r, q, val, sizeof val) != 0) {
            if (traj_attr_exists(r, q->key) && !params_given(argc, argv, q->key)) {
                snprintf(err, (size_t)errlen,
                         "init: %s: attribute %s is not a single value of the right type", path,
                         q->key);
                return -1;
            }
            if (!params_given(argc, argv, q->key) && !quiet)
                fprintf(stderr, "vmsim: init: %s has no attribute %s; using %s\n", path, q->key,
                        q->def[0] ? q->def : "''");
            continue;
        }
        if (params_given(argc, argv, q->key)) {
            params_t fp = *p;
            char e2[256];
            params_format(p, q->key, mine, sizeof mine);
            if (params_set(&fp, q->key, val, e2, sizeof e2) == 0) params_format(&fp, q->key, val, sizeof val);
            if (strcmp(mine, val) != 0 && ol + 64 < sizeof over) {
                double fv;
                if (params_numeric(&fp, q->key, &fv)) shortest(fv, val, sizeof val);
                ol += (size_t)snprintf(over + ol, sizeof over - ol, "%s %s (file %s)",
                                       ol ? "," : "", given_arg(argc, argv, q->key), val);
            }
            continue;
        }
        char e2[512];
        if (params_set(p, q->key, val, e2, sizeof e2) != 0) {
            snprintf(err, (size_t)errlen, "init: %s: attribute %s", path, e2);
            return -1;
        }
    }
    if (ol && !quiet)
        fprintf(stderr, "vmsim: init: parameters from %s, overridden on the command line:%s\n", path,
                over);
    return 0;
}

/* 1 when the checkpoint's run had the parameters of p (all but those that
 * do not change the trajectory); else 0 with the first differing key. */
static int same_run(traj_reader_t *r, const params_t *p, char *key, int keylen)
{
    for (const param_info_t *q = params_table; q->key; q++) {
        /* keys that do not change the trajectory (threads, simd: bit-identical);
         * inherited() above lists those a continued run does not take */
        if (strcmp(q->key, "quiet") == 0 || strcmp(q->key, "checkpoint_every") == 0 ||
            strcmp(q->key, "threads") == 0 || strcmp(q->key, "simd") == 0)
            continue;
        char val[PARAMS_PATH_MAX], mine[PARAMS_PATH_MAX], e2[256];
        params_t fp = *p;
        params_format(p, q->key, mine, sizeof mine);
        if (stored_value(r, q, val, sizeof val) != 0 || params_set(&fp, q->key, val, e2, sizeof e2) != 0) {
            snprintf(key, (size_t)keylen, "%s", q->key);
            return 0;
        }
        params_format(&fp, q->key, val, sizeof val);
        if (strcmp(mine, val) != 0) {
            snprintf(key, (size_t)keylen, "%s", q->key);
            return 0;
        }
    }
    return 1;
}

/* Memory a run of N cells needs, in bytes (measured: about 3 kB per cell
 * for the simulation and its buffers; twice that as a margin). */
static double memory_needed(int N) { return 6.0e3 * (double)N + 64.0e6; }

static double memory_available(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? (double)pages * (double)size : INFINITY;
}

/* ---- checkpoints ---- */

/* Write OUT.ckpt from the closed OUT.tmp and the state of s, then reopen
 * OUT.tmp for the frames to come.  0, or -1 with err (r->w is then NULL). */
static int write_checkpoint(run_t *r, long k, long long t1_start, char *err, int errlen)
{
    ckpt_info_t info = {k, traj_nframes_written(r->w), traj_nrows_written(r->w), t1_start};
    int N = r->s->m->N, V = r->s->m->V;
    char e2[256];
    int rc = traj_close(r->w, e2, sizeof e2);
    r->w = NULL;
    if (rc != 0) {
        r->hdf5_broken = 1;
        snprintf(err, (size_t)errlen, "cannot write %s (disk full?)", tmp_path);
        return -1;
    }
    if (copy_file(tmp_path, r->ckpt_tmp) != 0 || ckpt_write(r->ckpt_tmp, r->s, &info, e2, sizeof e2) != 0 ||
        fsync_path(r->ckpt_tmp) != 0 || rename(r->ckpt_tmp, r->ckpt) != 0) {
        snprintf(err, (size_t)errlen, "cannot write the checkpoint %s (disk full?)", r->ckpt);
        unlink(r->ckpt_tmp);
        return -1;
    }
    fsync_dir_of(r->ckpt);
    r->w = traj_reopen(tmp_path, N, V, SIM_NSERIES, sim_series_names, e2, sizeof e2);
    if (!r->w) {
        snprintf(err, (size_t)errlen, "%s", e2);
        return -1;
    }
    return 0;
}

/* Resume from OUT.ckpt when it belongs to this very run.  1 resumed (r->s,
 * r->w, *k0, *t1_start set), 0 start afresh, -1 failure with err. */
static int try_resume(run_t *r, const params_t *p, long *k0, long long *t1_start, int quiet,
                      char *err, int errlen)
{
    if (access(r->ckpt, F_OK) != 0) return 0;
    char e2[2048], key[64] = "";
    traj_reader_t *tr = traj_open(r->ckpt, e2, sizeof e2);
    int same = tr && same_run(tr, p, key, sizeof key);
    if (tr) traj_reader_close(tr);
    if (!same) {
        /* not lost: it stays until this run's first checkpoint replaces it */
        fprintf(stderr, "vmsim: %s is not a checkpoint of this command (%s%s); starting afresh\n",
                r->ckpt, tr ? "parameter differs: " : "unreadable: ", tr ? key : e2);
        return 0;
    }
    if (copy_file(r->ckpt, tmp_path) != 0 || ckpt_remove_group(tmp_path) != 0) {
        snprintf(err, (size_t)errlen, "cannot copy %.1000s to %.1000s", r->ckpt, tmp_path);
        return -1;
    }
    ckpt_info_t info;
    r->s = ckpt_read(r->ckpt, p, &info, e2, sizeof e2);
    if (!r->s) {
        fprintf(stderr, "vmsim: %s; starting afresh\n", e2);
        unlink(tmp_path);
        return 0;
    }
    r->w = traj_reopen(tmp_path, r->s->m->N, r->s->m->V, SIM_NSERIES, sim_series_names, e2,
                       sizeof e2);
    if (!r->w || traj_nframes_written(r->w) != info.nframes ||
        traj_nrows_written(r->w) != info.nrows) {
        fprintf(stderr, "vmsim: %s: its trajectory does not match its state; starting afresh\n",
                r->ckpt);
        if (r->w) traj_close(r->w, e2, 0);
        r->w = NULL;
        sim_free(r->s);
        r->s = NULL;
        unlink(tmp_path);
        return 0;
    }
    *k0 = info.k;
    *t1_start = info.t1_start;
    if (!quiet)
        fprintf(stderr, "vmsim: resuming from %s at t = %.6g\n", r->ckpt, sim_time(r->s));
    return 1;
}

static void print_help(void)
{
    params_print_help(
        stdout, "vmsim",
        "Simulate the 2D nematic vertex model (Yu, Brauns & Marchetti) and write an HDF5 "
        "trajectory.\nWithout init=, the run starts from a random periodic Voronoi tissue "
        "relaxed with Q = 0 (t = 0);\nwith init=FILE it continues FILE's run from its last frame "
        "(N and, unless given, every\nmodel parameter come from FILE; the keys given that differ "
        "are printed).\n\nFiles (OUT = out=):\n"
        "  OUT            the finished run (only ever complete): frames (tissue, Q, and the\n"
        "                 cells' velocities: /frames/velocity, velocity_2step) and series,\n"
        "                 trajectory format 1.2 (docs/FORMAT.md)\n"
        "  OUT.tmp        the run being written\n"
        "  OUT.ckpt       checkpoint every checkpoint_every and on SIGTERM/SIGINT/SIGHUP;\n"
        "                 rerun the same command to resume (bit-identical result); removed at "
        "the end\n"
        "  X.failed.h5    X = OUT without .h5: after a numerical failure, the frames up to the\n"
        "                 last good one, attributes failed=1 and failure=message\n"
        "Exit: 0 ok, 1 other failure (I/O, memory; OUT.ckpt kept), 2 bad input (nothing "
        "written),\n      3 numerical failure (X.failed.h5 kept), 4 interrupted (OUT.ckpt "
        "written: rerun to resume).");
}

int main(int argc, char **argv)
{
    params_t p;
    char err[2048];
    run_t r;
    memset(&r, 0, sizeof r);
    params_defaults(&p);
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            print_help();
            return 0;
        } else if (strcmp(argv[i], "--version") == 0) {
            printf("vmsim %s (git commit %s, trajectory format %d.%d; simd=auto is %s here)\n",
                   VM_VERSION, VM_GIT_COMMIT, TRAJ_FORMAT, TRAJ_FORMAT_MINOR, simd_name(simd_best()));
            return 0;
        }
    int n_given = params_given(argc - 1, argv + 1, "N");
    if (params_parse(&p, argc - 1, argv + 1, err, sizeof err) != 0)
        return finish(&r, VMSIM_EXIT_INPUT, err);
    /* the command line, for provenance */
    size_t cl = 1;
    for (int i = 0; i < argc; i++) cl += strlen(argv[i]) + 1;
    char *cmdline = r.cmdline = calloc(cl, 1);
    if (!cmdline) return finish(&r, VMSIM_EXIT_FAIL, "out of memory");
    for (int i = 0; i < argc; i++) {
        if (i) strcat(cmdline, " ");
        strcat(cmdline, argv[i]);
    }

    /* a continued run: its file, validated as strictly as for analysis, and
     * its parameters */
    double t0 = 0.0;
    long long t1_0 = 0;
    if (p.init[0]) {
        traj_reader_t *tr = traj_open(p.init, err, sizeof err);
        char prog[64] = "", msg[4096];
        if (!tr) {
            snprintf(msg, sizeof msg, "init: %s", err);
            return finish(&r, VMSIM_EXIT_INPUT, msg);
        }
        if (traj_attr_string(tr, "program", prog, sizeof prog) != 0 || strcmp(prog, "vmsim") != 0 ||
            traj_nframes(tr) < 1) {
            traj_reader_close(tr);
            snprintf(err, sizeof err, "init: %s is not a vmsim trajectory with frames", p.init);
            return finish(&r, VMSIM_EXIT_INPUT, err);
        }
        if (n_given && p.N != traj_ncells(tr)) {
            snprintf(err, sizeof err, "N: %d given but init file has %d cells", p.N,
                     traj_ncells(tr));
            traj_reader_close(tr);
            return finish(&r, VMSIM_EXIT_INPUT, err);
        }
        p.N = traj_ncells(tr);
        r.m = mesh_alloc(p.N, traj_nvertices(tr));
        r.Q0 = malloc(sizeof(double) * 2 * (size_t)p.N);
        if (!r.m || !r.Q0) {
            traj_reader_close(tr);
            return finish(&r, VMSIM_EXIT_FAIL, "out of memory");
        }
        int rc = traj_read_frame(tr, -1, r.m, r.Q0, r.Q0 + p.N, &t0, &t1_0, err, sizeof err);
        if (rc == 0) rc = inherit_params(&p, tr, p.init, argc - 1, argv + 1, p.quiet, msg, sizeof msg);
        else snprintf(msg, sizeof msg, "init: %s: %s", p.init, err);
        traj_reader_close(tr);
        if (rc != 0) return finish(&r, VMSIM_EXIT_INPUT, msg);
    }
    if (params_validate(&p, err, sizeof err) != 0) return finish(&r, VMSIM_EXIT_INPUT, err);
    if (p.init[0] && p.t_end < t0 - 0.5 * p.dt) {
        snprintf(err, sizeof err, "t_end: %g is before the time %g of the init file", p.t_end, t0);
        return finish(&r, VMSIM_EXIT_INPUT, err);
    }
    if (memory_needed(p.N) > memory_available()) {
        snprintf(err, sizeof err, "N: %d cells need about %.1f GB of memory, the machine has %.1f GB",
                 p.N, memory_needed(p.N) / 1e9, memory_available() / 1e9);
        return finish(&r, VMSIM_EXIT_INPUT, err);
    }

    /* the output names, checked before anything is simulated */
    struct stat st;
    snprintf(tmp_path, sizeof tmp_path, "%s.tmp", p.out);
    snprintf(r.ckpt, sizeof r.ckpt, "%s.ckpt", p.out);
    snprintf(r.ckpt_tmp, sizeof r.ckpt_tmp, "%s.ckpt.tmp", p.out);
    failed_name(p.out, r.failed, sizeof r.failed);
    const char *outs[5] = {p.out, tmp_path, r.ckpt, r.ckpt_tmp, r.failed};
    for (int i = 0; i < 5; i++) {
        if (stat(outs[i], &st) == 0 && !S_ISREG(st.st_mode)) {
            snprintf(err, sizeof err, "out: %s exists and is not a regular file", outs[i]);
            tmp_path[0] = r.ckpt_tmp[0] = '\0';
            return finish(&r, VMSIM_EXIT_INPUT, err);
        }
        if (p.init[0] && same_file(p.init, outs[i])) {
            snprintf(err, sizeof err,
                     "out: %s is the init file %s (it would be overwritten); choose another out",
                     outs[i], p.init);
            tmp_path[0] = r.ckpt_tmp[0] = '\0';
            return finish(&r, VMSIM_EXIT_INPUT, err);
        }
    }

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);

    long k0 = 0;
    long long t1_start = t1_0;
    int resumed = try_resume(&r, &p, &k0, &t1_start, p.quiet, err, sizeof err);
    if (resumed < 0) return finish(&r, VMSIM_EXIT_FAIL, err);
    if (resumed) { /* the checkpoint's state replaces the init file's frame */
        mesh_free(r.m);
        r.m = NULL;
    }
    int tty = isatty(2) && !p.quiet;
    double wall0 = now_s();
    if (!resumed) {
        int relax = 0;
        if (!p.init[0]) {
            r.m = voronoi_random_lloyd(p.N, p.seed, p.init_lloyd, err, sizeof err);
            if (!r.m) {
                char msg[4096];
                snprintf(msg, sizeof msg, "N: %s", err);
                return finish(&r, VMSIM_EXIT_INPUT, msg);
            }
            relax = 1;
        }
        traj_provenance_t prov = {"vmsim", VM_VERSION, VM_GIT_COMMIT, cmdline};
        r.w = traj_create(tmp_path, &p, &prov, r.m->N, r.m->V, SIM_NSERIES, sim_series_names, err,
                          sizeof err);
        if (!r.w) {
            tmp_path[0] = '\0';
            snprintf(err, sizeof err, "out: cannot create %s.tmp", p.out);
            return finish(&r, VMSIM_EXIT_INPUT, err);
        }
        /* format 1.2: every frame has the cells' velocities */
        if (traj_enable_velocity(r.w, err, sizeof err) != 0) return finish(&r, VMSIM_EXIT_FAIL, err);
        r.s = sim_create(&p, r.m, r.Q0, r.Q0 ? r.Q0 + p.N : NULL, t0, t1_0);
        if (!r.s) return finish(&r, VMSIM_EXIT_FAIL, "out of memory");
        if (relax) {
            long rsteps;
            if (tty) fprintf(stderr, "vmsim: relaxing the initial tissue...\r");
            if (sim_relax(r.s, p.relax_ftol, p.relax_tmax, &rsteps, err, sizeof err) != 0)
                goto numeric;
            if (!p.quiet)
                fprintf(stderr,
                        "vmsim: initial tissue relaxed in %ld steps (max force %.2g, %lld tiny "
                        "cells extruded)\n",
                        rsteps, r.s->fmax, r.s->t2_count);
        }
    }
    sim_t *s = r.s;
    r.vel = malloc(sizeof(double) * 6 * (size_t)s->m->N);
    if (!r.vel) return finish(&r, VMSIM_EXIT_FAIL, "out of memory");

    /* every clock counts steps from the run's start time; the shear clock
     * counts from t = 0, so a continued run keeps its phase */
    long nsteps = steps_of(p.t_end - s->t0, p.dt);
    if (nsteps < 0) nsteps = 0;
    long fs = steps_of(p.frame_every, p.dt), ss = steps_of(p.series_every, p.dt);
    long shs = steps_of(p.shear_every, p.dt), cks = steps_of(p.checkpoint_every, p.dt);
    long shear_phase = steps_of(s->t0, p.dt);
    if (fs < 1) fs = 1;
    if (ss < 1) ss = 1;
    if (shs < 1) shs = 1;
    if (p.checkpoint_every > 0 && cks < 1) cks = 1;
    int shear = p.shear_dgamma != 0.0;
    double row[SIM_NSERIES], wall_loop = now_s(), last_print = 0.0;
    int rc = 0;
    /* Frame velocities (trajio.h): /frames/velocity is the cells' velocity
     * at the frame's state (vc at step k); /frames/velocity_2step the mean
     * of that and the next step's, which cancels the period-two flicker of
     * the Euler step near its stability limit, written at the top of the
     * next step (before any checkpoint, so a resumed run writes the same),
     * and for the last frame the mean with the step before (vl). */
    int N = s->m->N, pending = 0;
    double *vc = r.vel, *vl = r.vel + 2 * N, *vm = r.vel + 4 * N, nu = s->p.nu;
    /* the steps whose velocities vc and vl hold; none yet (not k0 - 1: a
     * run of no steps from step 0 would take vl's unwritten memory for
     * the step before its one frame) */
    long vc_k = LONG_MIN, vl_k = LONG_MIN;
    in_loop = 1;
    for (long k = k0;; k++) {
        if (pending) {  /* the frame of step k - 1 gets its two-step mean */
            /* the forces of state k (computed again below: sim_compute is a
             * pure function of the state, so this costs one force pass per
             * frame and changes nothing) */
            if ((rc = sim_compute(s, err, sizeof err)) != 0) break;
            cellvel_all(s->m, s->fx, s->fy, 1.0 / nu, vc, vc + N);
            vc_k = k;
            for (int i = 0; i < 2 * N; i++) vm[i] = 0.5 * (vl[i] + vc[i]);
            pending = 0;
            if (traj_set_velocity_2step(r.w, vm, vm + N, err, sizeof err) != 0) {
                rc = 1;
                break;
            }
        }
        if (got_signal || (cks > 0 && k % cks == 0 && k != k0 && k != nsteps)) {
            if (write_checkpoint(&r, k, t1_start, err, sizeof err) != 0) {
                rc = 1;
                break;
            }
            if (got_signal) {
                in_loop = 0;
                snprintf(err, sizeof err,
                         "interrupted by signal %d at t = %.6g; checkpoint %s written: rerun the "
                         "same command to resume",
                         (int)got_signal, sim_time(s), r.ckpt);
                return finish(&r, VMSIM_EXIT_INTERRUPTED, err);
            }
        }
        rc = sim_compute(s, err, sizeof err);
        if (rc) break;
        int frame = k % fs == 0 || k == nsteps;
        if ((frame || k == nsteps - 1) && vc_k != k) {
            /* the state's forces are computed: vertex velocities f/nu, and
             * from them the velocity of each cell's centroid (cellvel.h);
             * a shear step below is not part of it */
            cellvel_all(s->m, s->fx, s->fy, 1.0 / nu, vc, vc + N);
            vc_k = k;
        }
        if (frame) {
            rc = traj_write_frame_v(r.w, s->m, s->Qxx, s->Qxy, vc, vc + N, sim_time(s),
                                    sim_t1_count(s), err, sizeof err) ? 1 : 0;
            if (!rc && k == nsteps && vl_k == k - 1) {
                for (int i = 0; i < 2 * N; i++) vm[i] = 0.5 * (vl[i] + vc[i]);
                rc = traj_set_velocity_2step(r.w, vm, vm + N, err, sizeof err) ? 1 : 0;
            }
            pending = k != nsteps;
            if (rc) break;
        }
        if (k % ss == 0 || k == nsteps) {
            rc = sim_observe(s, row, err, sizeof err);
            if (!rc) rc = traj_write_series(r.w, row, err, sizeof err) ? 1 : 0;
            if (rc) break;
        }
        if (k == nsteps) break;
        if (vc_k == k) {  /* this step's velocities become the last computed */
            double *t = vl;
            vl = vc;
            vc = t;
            vl_k = k;
        }
        if (shear && (shear_phase + k) % shs == 0) {
            /* Appendix C: the strain is raised after the state at this time
             * has been recorded, then the tissue relaxes for shear_every */
            sim_shear(s, p.shear_dgamma);
            rc = sim_compute(s, err, sizeof err);
            if (rc) break;
        }
        rc = sim_advance(s, err, sizeof err);
        if (rc) break;
        if (tty && (k & 255) == 0) {
            double t = now_s();
            if (t - last_print > 0.5) {
                progress(k + 1 - k0, nsteps - k0, wall_loop, 0);
                last_print = t;
            }
        }
    }
    in_loop = 0;
    double wall = now_s() - wall_loop;
    if (tty) progress(rc ? 0 : nsteps - k0, nsteps - k0, wall_loop, 1);
    if (rc == SIM_ENUMERIC) goto numeric;
    if (rc) {
        r.hdf5_broken |= r.w == NULL;
        return finish(&r, VMSIM_EXIT_FAIL, err);
    }
    long long t1 = sim_t1_count(s) - t1_start;
    int crc = traj_close(r.w, err, sizeof err);
    r.w = NULL;
    if (crc != 0 || fsync_path(tmp_path) != 0 || rename(tmp_path, p.out) != 0) {
        r.hdf5_broken |= crc != 0;
        snprintf(err, sizeof err, "out: cannot finish %s (disk full?)", p.out);
        return finish(&r, VMSIM_EXIT_FAIL, err);
    }
    tmp_path[0] = '\0';
    fsync_dir_of(p.out);
    unlink(r.ckpt);  /* after the rename: a kill in between only repeats the tail */
    if (!p.quiet)
        fprintf(stderr, "vmsim: %ld steps in %.2f s (%.2f us/step, total %.2f s), %lld T1s, wrote %s\n",
                nsteps - k0, wall, nsteps > k0 ? 1e6 * wall / (double)(nsteps - k0) : 0.0,
                now_s() - wall0, t1, p.out);
    return finish(&r, VMSIM_EXIT_OK, NULL);

numeric:
    /* keep what was written, marked, under a name that is not OUT */
    {
        char msg[4096];
        int kept = r.w && traj_set_attr_long(r.w, "failed", 1) == 0 &&
                   traj_set_attr_string(r.w, "failure", err) == 0;
        int crc2 = r.w ? traj_close(r.w, msg, sizeof msg) : -1;
        r.w = NULL;
        if (crc2 != 0) r.hdf5_broken = 1;
        kept = kept && crc2 == 0 && rename(tmp_path, r.failed) == 0;
        if (kept) {
            tmp_path[0] = '\0';
            unlink(r.ckpt);  /* resuming would only fail again */
        }
        snprintf(msg, sizeof msg, "%s\nvmsim: %s", err,
                 kept ? "the frames up to the failure are kept in " : "could not keep the frames in ");
        snprintf(msg + strlen(msg), sizeof msg - strlen(msg), "%s", r.failed);
        return finish(&r, VMSIM_EXIT_NUMERIC, msg);
    }
}
