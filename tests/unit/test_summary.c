/* vmanalyze summary (summary.h) on synthetic trajectories with known
 * answers, and the one table of observables (obsdef.h): the /series row of
 * the simulator and the analysis' recomputation agree on every shared
 * observable, at A0 != 1 too, where the shape index is P / sqrt(A0). */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "frames.h"
#include "obsdef.h"
#include "observables.h"
#include "sim.h"
#include "summary.h"
#include "synth.h"
#include "trajio.h"
#include "voronoi.h"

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

/* The value of column name in row (NaN and a failed check when absent). */
static double col(const summary_row_t *r, const char *name)
{
    for (int i = 0; i < r->n; i++)
        if (strcmp(r->name[i], name) == 0) return r->value[i];
    CHECK(0, "no column %s", name);
    return NAN;
}

/* Rigid translation with uniform Q: <v> = |(vx, vy)|, every frame
 * observable constant; then the same with a fixed number of T1 flips per
 * frame interval: k_T1 = t1_per_frame / (dt N) in every block. */
static void known_answers_on_a_moving_tissue(void)
{
    synth_t s;
    synth_defaults(&s);
    s.N = 60;
    s.frames = 21;
    s.dt = 2.0;
    s.vx = 0.03;
    s.vy = -0.04;
    s.q0 = 0.4;
    const char *p = tmp_path("moving.h5");
    CHECK(synth_write(p, &s, err, sizeof err) == AN_OK, "%s", err);
    summary_opts_t o;
    summary_defaults(&o);
    o.has_from = 1;
    o.from = 10.0;  /* frames 5 .. 20: 16 frames, 15 intervals */
    o.has_tau = 1;
    o.tau = 4.0;
    summary_row_t r;
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_OK, "%s", err);
    CHECK(col(&r, "from") == 10.0 && col(&r, "to") == 40.0, "window %g %g", col(&r, "from"),
          col(&r, "to"));
    CHECK(col(&r, "frames") == 16 && col(&r, "blocks") == 10, "frames %g blocks %g",
          col(&r, "frames"), col(&r, "blocks"));
    CHECK_CLOSE(col(&r, "v"), 0.05, 1e-9);
    CHECK(fabs(col(&r, "v_se")) < 1e-12, "v_se %g", col(&r, "v_se"));
    CHECK(col(&r, "tau") == 4.0 && col(&r, "n_t0") == 10, "tau %g n_t0 %g", col(&r, "tau"),
          col(&r, "n_t0"));
    CHECK(col(&r, "N_T1") == 0 && col(&r, "k_T1") == 0, "N_T1 %g", col(&r, "N_T1"));
    CHECK(col(&r, "N") == 60 && col(&r, "cells_end") == 60 && col(&r, "N_T2") == 0,
          "N %g cells_end %g N_T2 %g", col(&r, "N"), col(&r, "cells_end"), col(&r, "N_T2"));
    CHECK_CLOSE(col(&r, "q"), 0.4, 1e-12);
    CHECK(col(&r, "q_se") < 1e-15, "q_se %g", col(&r, "q_se"));
    /* a rigid motion changes no shape: every frame observable is constant */
    CHECK(col(&r, "energy_se") < 1e-9 * col(&r, "energy"), "energy_se %g", col(&r, "energy_se"));
    /* synthetic files have no /series: its averages are NaN, not made up */
    CHECK(isnan(col(&r, "fmax")) && isnan(col(&r, "gamma_se")), "fmax %g", col(&r, "fmax"));
    s.t1_per_frame = 3;
    CHECK(synth_write(p, &s, err, sizeof err) == AN_OK, "%s", err);
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_OK, "%s", err);
    CHECK(col(&r, "N_T1") == 45, "N_T1 %g", col(&r, "N_T1"));
    CHECK_CLOSE(col(&r, "k_T1"), 3.0 / (2.0 * 60), 1e-12);
    CHECK(fabs(col(&r, "k_T1_se")) < 1e-15, "k_T1_se %g", col(&r, "k_T1_se"));
    /* a window of one frame, and a lag that is not whole frames, are errors */
    o.from = 40.0;
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_EINPUT && strstr(err, "from"),
          "one frame: '%s'", err);
    o.from = 10.0;
    o.tau = 3.0;
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_EINPUT && strstr(err, "tau"),
          "tau: '%s'", err);
    remove(p);
}

/* A static tissue whose /frames/t1_count and /series are chosen here: the
 * block error of k_T1 and the /series window means from their definitions. */
static void t1_blocks_and_series_means(void)
{
    static const int c[10] = {0, 4, 1, 0, 2, 2, 5, 0, 1, 3};  /* T1s per frame interval */
    const char *p = tmp_path("t1.h5");
    params_t par;
    params_defaults(&par);
    mesh_t *m = voronoi_random(50, 3, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    par.N = m->N;
    traj_provenance_t prov = {"test", "0", "none", "test_summary"};
    traj_writer_t *w = traj_create(p, &par, &prov, m->N, m->V, SIM_NSERIES, sim_series_names,
                                   err, sizeof err);
    CHECK(w != NULL, "%s", err);
    if (!w) return;
    long long n = 0;
    double Q0[200] = {0};
    for (int k = 0; k <= 10; k++) {
        n += k ? c[k - 1] : 0;
        CHECK(traj_write_frame(w, m, Q0, Q0, k, n, err, sizeof err) == 0, "%s", err);
    }
    for (int i = 0; i <= 20; i++) {
        double row[SIM_NSERIES] = {0};
        row[OBSDEF_TIME] = 0.5 * i;
        row[OBSDEF_FMAX] = 0.5 * i;   /* fmax = t */
        row[OBSDEF_GAMMA] = 0.25;
        CHECK(traj_write_series(w, row, err, sizeof err) == 0, "%s", err);
    }
    CHECK(traj_close(w, err, sizeof err) == 0, "%s", err);
    mesh_free(m);

    summary_opts_t o;
    summary_defaults(&o);
    o.blocks = 5;
    summary_row_t r;
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_OK, "%s", err);
    double rate[5], mean = 0.0, var = 0.0;
    for (int b = 0; b < 5; b++) mean += rate[b] = (c[2 * b] + c[2 * b + 1]) / (2.0 * 50);
    mean /= 5;
    for (int b = 0; b < 5; b++) var += (rate[b] - mean) * (rate[b] - mean);
    CHECK(col(&r, "N_T1") == 18, "N_T1 %g", col(&r, "N_T1"));
    CHECK_CLOSE(col(&r, "k_T1"), 18.0 / (10.0 * 50), 1e-12);
    CHECK_CLOSE(col(&r, "k_T1_se"), sqrt(var / 20.0), 1e-12);
    CHECK(col(&r, "k_T1_se") > 0.005, "a real spread: %g", col(&r, "k_T1_se"));
    /* /series rows inside [2, 8]: t = 2, 2.5, ..., 8, mean 5 */
    o.has_from = o.has_to = 1;
    o.from = 2.0;
    o.to = 8.0;
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_OK, "%s", err);
    CHECK_CLOSE(col(&r, "fmax"), 5.0, 1e-12);
    CHECK_CLOSE(col(&r, "gamma"), 0.25, 1e-12);
    CHECK(col(&r, "gamma_se") == 0.0 && col(&r, "fmax_se") > 0.0, "se %g %g",
          col(&r, "gamma_se"), col(&r, "fmax_se"));
    remove(p);
}

/* T2: K cells extruded between frames 0 and 1.  Over frames 0..F-1 the
 * mean live cells is N - K (F - 1) / F, and k_T1's N is that mean. */
static void extrusions_counted(void)
{
    synth_t s;
    synth_defaults(&s);
    s.N = 80;
    s.frames = 5;
    s.t2 = 3;
    s.t1_per_frame = 1;
    const char *p = tmp_path("t2.h5");
    CHECK(synth_write(p, &s, err, sizeof err) == AN_OK, "%s", err);
    summary_opts_t o;
    summary_defaults(&o);
    summary_row_t r;
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_OK, "%s", err);
    double Nm = 80.0 - 3.0 * 4.0 / 5.0;
    CHECK(col(&r, "N_T2") == 3 && col(&r, "cells_end") == 77, "N_T2 %g cells_end %g",
          col(&r, "N_T2"), col(&r, "cells_end"));
    CHECK_CLOSE(col(&r, "N"), Nm, 1e-12);
    CHECK_CLOSE(col(&r, "cells"), Nm, 1e-12);
    CHECK_CLOSE(col(&r, "k_T1"), 4.0 / (4.0 * Nm), 1e-12);
    /* blocks of one interval each, one T1 in each, all normalised by the
     * window's N: equal rates, no error */
    CHECK(fabs(col(&r, "k_T1_se")) < 1e-15, "k_T1_se %g", col(&r, "k_T1_se"));
    /* cells: frame 0 has 80, the others 77: the block error of the mean
     * of 5 samples in 5 blocks is the plain standard error */
    double m = Nm, v = (80 - m) * (80 - m) + 4 * (77 - m) * (77 - m);
    CHECK_CLOSE(col(&r, "cells_se"), sqrt(v / (5.0 * 4.0)), 1e-12);
    remove(p);
}

/* <C_v> of a rigid translation: every velocity is the same, C_v = 1. */
static void cv_of_a_rigid_motion(void)
{
    synth_t s;
    synth_defaults(&s);
    s.N = 100;
    s.frames = 4;
    s.vx = 0.02;
    const char *p = tmp_path("cv.h5");
    CHECK(synth_write(p, &s, err, sizeof err) == AN_OK, "%s", err);
    summary_opts_t o;
    summary_defaults(&o);
    o.cv = 1;
    summary_row_t r;
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_OK, "%s", err);
    CHECK_CLOSE(col(&r, "Cv"), 1.0, 1e-9);
    o.vmin = 0.1;  /* the motion is slower than the floor: Cv is set to 0 */
    CHECK(summary_compute(p, &o, &r, err, sizeof err) == AN_OK, "%s", err);
    CHECK(col(&r, "Cv") == 0.0, "Cv %g", col(&r, "Cv"));
    remove(p);
}

/* The table: unique names, the /series columns in its order. */
static void one_table_of_observables(void)
{
    for (int i = 0; i < OBSDEF_COUNT; i++) {
        CHECK(strcmp(sim_series_names[i], obsdef_table[i].name) == 0, "%d: %s vs %s", i,
              sim_series_names[i], obsdef_table[i].name);
        CHECK(obsdef_index(obsdef_table[i].name) == i, "%s not unique", obsdef_table[i].name);
        CHECK(obsdef_table[i].meaning[0] && obsdef_table[i].units[0] && obsdef_table[i].how[0],
              "%s: meaning, units and definition", obsdef_table[i].name);
    }
    CHECK(obsdef_index("nonsense") == -1, "unknown name");
}

/* /series (sim_observe) and vmanalyze's recomputation (obs_compute) on the
 * same state, at A0 = 1.44: unit hexagons have P = sqrt(8 sqrt 3), so the
 * shape index is that over sqrt(A0) = 1.2 (3.10, not 3.72). */
static void series_and_obs_agree_at_A0_not_1(void)
{
    params_t p;
    params_defaults(&p);
    p.A0 = 1.44;
    p.alpha = -1.2;
    mesh_t *m = voronoi_hexagonal(6, 4, 1.0, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    double Qxx[24], Qxy[24];
    for (int c = 0; c < 24; c++) {
        Qxx[c] = 0.2 * cos(0.3 * c);
        Qxy[c] = 0.1 * sin(0.5 * c);
    }
    p.N = m->N;
    sim_t *s = sim_create(&p, m, Qxx, Qxy, 0.0, 0);
    CHECK(s != NULL, "sim_create");
    if (!s) return;
    double row[SIM_NSERIES];
    CHECK(sim_observe(s, row, err, sizeof err) == SIM_OK, "%s", err);
    double P = sqrt(8.0 * sqrt(3.0));
    CHECK_CLOSE(row[OBSDEF_SHAPE_INDEX], P / 1.2, 1e-12);
    obs_ws_t *w = obs_ws_alloc(s->m->N, s->m->V);
    obs_t o;
    CHECK(obs_compute(w, s->m, s->Qxx, s->Qxy, &s->mp, p.alpha, &o, err, sizeof err) == AN_OK,
          "%s", err);
    CHECK(o.shape_index == row[OBSDEF_SHAPE_INDEX], "shape_index %.17g vs %.17g", o.shape_index,
          row[OBSDEF_SHAPE_INDEX]);
    CHECK(o.q == row[OBSDEF_Q] && o.s == row[OBSDEF_S] && o.energy == row[OBSDEF_ENERGY] &&
              o.tension == row[OBSDEF_TENSION] && o.dev_sigma_el == row[OBSDEF_DEV_SIGMA_EL] &&
              o.sigma_xy == row[OBSDEF_SIGMA_XY] && o.cells == row[OBSDEF_CELLS],
          "obs and /series differ");
    obs_ws_free(w);
    sim_free(s);
}

int main(void)
{
    const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(dir, sizeof dir, "%s/test_summary.XXXXXX", base);
    if (!mkdtemp(dir)) {
        printf("FAIL: test_summary: cannot make a temporary directory\n");
        return 1;
    }
    RUN(known_answers_on_a_moving_tissue);
    RUN(t1_blocks_and_series_means);
    RUN(extrusions_counted);
    RUN(cv_of_a_rigid_motion);
    RUN(one_table_of_observables);
    RUN(series_and_obs_agree_at_A0_not_1);
    rmdir(dir);
    TESTS_DONE();
}
