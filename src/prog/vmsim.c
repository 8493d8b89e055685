/* vmsim - simulate the nematic vertex model and write an HDF5 trajectory.
 *
 * Exit status: 0 success, 2 bad input, 1 other failure, 3 numerical
 * failure.  The output is written as OUT.tmp and renamed to OUT only when
 * complete, so a file at OUT is always a finished run. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, isatty */

#include "params.h"
#include "sim.h"
#include "trajio.h"
#include "voronoi.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifndef VM_GIT_COMMIT
#define VM_GIT_COMMIT "unknown"
#endif
#define VM_VERSION "0.1"

static char tmp_path[PARAMS_PATH_MAX + 8];

static void on_signal(int sig)
{
    /* a killed run leaves no file that looks finished, nor a stale temp */
    if (tmp_path[0]) unlink(tmp_path);
    signal(sig, SIG_DFL);
    raise(sig);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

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
    traj_writer_t *w;
    sim_t *s;
} run_t;

static int finish(run_t *r, int code, const char *msg)
{
    char err[64];
    if (r->w) traj_close(r->w, err, 0);
    if (code != 0 && tmp_path[0]) unlink(tmp_path);
    if (r->s) sim_free(r->s);
    else mesh_free(r->m);
    free(r->Q0);
    free(r->cmdline);
    if (msg) fprintf(stderr, "vmsim: %s\n", msg);
    return code;
}

int main(int argc, char **argv)
{
    params_t p;
    char err[2048];
    run_t r = {NULL, NULL, NULL, NULL, NULL};
    params_defaults(&p);
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            params_print_help(stdout, "vmsim",
                              "Simulate the 2D nematic vertex model (Yu, Brauns & Marchetti) and "
                              "write an HDF5 trajectory.\nWithout init=, the run starts from a "
                              "random periodic Voronoi tissue relaxed with Q = 0 (t = 0);\nwith "
                              "init=FILE it continues from FILE's last frame (N then comes from "
                              "FILE).\nExit: 0 ok, 2 bad input, 1 other failure, 3 numerical "
                              "failure.");
            return 0;
        }
    int n_given = 0;
    for (int i = 1; i < argc; i++)
        if (strncmp(argv[i], "N=", 2) == 0) n_given = 1;
    if (params_parse(&p, argc - 1, argv + 1, err, sizeof err) != 0 ||
        params_validate(&p, err, sizeof err) != 0)
        return finish(&r, 2, err);

    /* the command line, for provenance */
    size_t cl = 1;
    for (int i = 0; i < argc; i++) cl += strlen(argv[i]) + 1;
    char *cmdline = r.cmdline = calloc(cl, 1);
    if (!cmdline) return finish(&r, 1, "out of memory");
    for (int i = 0; i < argc; i++) {
        if (i) strcat(cmdline, " ");
        strcat(cmdline, argv[i]);
    }

    /* the initial state */
    double t0 = 0.0;
    long long t1_0 = 0;
    int relax = 0;
    if (p.init[0]) {
        traj_reader_t *tr = traj_open(p.init, err, sizeof err);
        char prog[64] = "";
        if (!tr) {
            char msg[4096];
            snprintf(msg, sizeof msg, "init: %s", err);
            return finish(&r, 2, msg);
        }
        if (traj_attr_string(tr, "program", prog, sizeof prog) != 0 || strcmp(prog, "vmsim") != 0 ||
            traj_nframes(tr) < 1) {
            traj_reader_close(tr);
            snprintf(err, sizeof err, "init: %s is not a vmsim trajectory with frames", p.init);
            return finish(&r, 2, err);
        }
        if (n_given && p.N != traj_ncells(tr)) {
            snprintf(err, sizeof err, "N: %d given but init file has %d cells", p.N,
                     traj_ncells(tr));
            traj_reader_close(tr);
            return finish(&r, 2, err);
        }
        p.N = traj_ncells(tr);
        r.m = mesh_alloc(p.N, traj_nvertices(tr));
        r.Q0 = malloc(sizeof(double) * 2 * (size_t)p.N);
        if (!r.m || !r.Q0) {
            traj_reader_close(tr);
            return finish(&r, 1, "out of memory");
        }
        if (traj_read_frame(tr, -1, r.m, r.Q0, r.Q0 + p.N, &t0, &t1_0, err, sizeof err) != 0) {
            char msg[4096];
            snprintf(msg, sizeof msg, "init: %s: %s", p.init, err);
            traj_reader_close(tr);
            return finish(&r, 2, msg);
        }
        traj_reader_close(tr);
        if (p.t_end < t0 - 0.5 * p.dt) {
            snprintf(err, sizeof err, "t_end: %g is before the time %g of the init file", p.t_end,
                     t0);
            return finish(&r, 2, err);
        }
    } else {
        r.m = voronoi_random_lloyd(p.N, p.seed, p.init_lloyd, err, sizeof err);
        if (!r.m) {
            char msg[4096];
            snprintf(msg, sizeof msg, "N: %s", err);
            return finish(&r, 2, msg);
        }
        relax = 1;
    }

    /* the output, under a temporary name */
    snprintf(tmp_path, sizeof tmp_path, "%s.tmp", p.out);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    traj_provenance_t prov = {"vmsim", VM_VERSION, VM_GIT_COMMIT, cmdline};
    traj_writer_t *w = r.w = traj_create(tmp_path, &p, &prov, r.m->N, r.m->V, SIM_NSERIES,
                                         sim_series_names, err, sizeof err);
    if (!w) {
        tmp_path[0] = '\0';
        snprintf(err, sizeof err, "out: cannot create %s.tmp", p.out);
        return finish(&r, 2, err);
    }

    sim_t *s = r.s = sim_create(&p, r.m, r.Q0, r.Q0 ? r.Q0 + p.N : NULL, t0, t1_0);
    if (!s) return finish(&r, 1, "out of memory");
    int tty = isatty(2) && !p.quiet;
    double wall0 = now_s();
    int rc = 0;
    if (relax) {
        long rsteps;
        if (tty) fprintf(stderr, "vmsim: relaxing the initial tissue...\r");
        rc = sim_relax(s, p.relax_ftol, p.relax_tmax, &rsteps, err, sizeof err);
        if (rc) return finish(&r, 3, err);
        if (!p.quiet)
            fprintf(stderr,
                    "vmsim: initial tissue relaxed in %ld steps (max force %.2g, %lld tiny cells "
                    "extruded)\n",
                    rsteps, s->fmax, s->t2_count);
    }

    long nsteps = steps_of(p.t_end - t0, p.dt);
    if (nsteps < 0) nsteps = 0;
    long fs = steps_of(p.frame_every, p.dt), ss = steps_of(p.series_every, p.dt);
    long shs = steps_of(p.shear_every, p.dt);
    if (fs < 1) fs = 1;
    if (ss < 1) ss = 1;
    if (shs < 1) shs = 1;
    int shear = p.shear_dgamma != 0.0;
    double row[SIM_NSERIES], wall_loop = now_s(), last_print = 0.0;
    for (long k = 0;; k++) {
        rc = sim_compute(s, err, sizeof err);
        if (rc) break;
        if (k % fs == 0 || k == nsteps) {
            rc = traj_write_frame(w, s->m, s->Qxx, s->Qxy, sim_time(s), sim_t1_count(s), err,
                                  sizeof err) ? 1 : 0;
            if (rc) break;
        }
        if (k % ss == 0 || k == nsteps) {
            rc = sim_observe(s, row, err, sizeof err);
            if (!rc) rc = traj_write_series(w, row, err, sizeof err) ? 1 : 0;
            if (rc) break;
        }
        if (k == nsteps) break;
        if (shear && k % shs == 0) {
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
                progress(k + 1, nsteps, wall_loop, 0);
                last_print = t;
            }
        }
    }
    double wall = now_s() - wall_loop;
    if (tty) progress(rc ? 0 : nsteps, nsteps, wall_loop, 1);
    if (rc) return finish(&r, rc == SIM_ENUMERIC ? 3 : 1, err);
    long long t1 = sim_t1_count(s) - t1_0;
    r.w = NULL;
    if (traj_close(w, err, sizeof err) != 0 || rename(tmp_path, p.out) != 0) {
        snprintf(err, sizeof err, "out: cannot finish %s", p.out);
        return finish(&r, 1, err);
    }
    tmp_path[0] = '\0';
    if (!p.quiet)
        fprintf(stderr, "vmsim: %ld steps in %.2f s (%.2f us/step, total %.2f s), %lld T1s, wrote %s\n",
                nsteps, wall, nsteps ? 1e6 * wall / (double)nsteps : 0.0, now_s() - wall0, t1,
                p.out);
    return finish(&r, 0, NULL);
}
