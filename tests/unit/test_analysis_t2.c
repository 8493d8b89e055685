/* Analysis of trajectories with T2 extrusions: extruded cells (nv = 0,
 * NaN centroid, Q = 0 as vmsim writes it) must count in no mean, move in
 * no velocity, mark no defect candidate and draw no polygon.
 *
 * The trajectory is built here, independently of synth.c: a random tissue
 * in which two far-apart cells are shrunk to triangles by T1 flips; frame
 * 0 has both, cell A is extruded between frames 0 and 1, cell B between
 * frames 2 and 3; every frame is the tissue translated rigidly by v t. */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "coarse.h"
#include "correlations.h"
#include "defects.h"
#include "frames.h"
#include "observables.h"
#include "snapshot.h"
#include "t1rate.h"
#include "trajio.h"
#include "velocity.h"
#include "voronoi.h"

#include <stdlib.h>
#include <unistd.h>

static char err[512];
static char dir[256];
static char path[512];

#define NF 6
static const double VX = 0.37, VY = -0.21;
static int cellA = -1, cellB = -1;   /* extruded after frame 0, after frame 2 */
static int N0;

/* Shrink cell c of m to a triangle by flipping the edges of its list. */
static int make_triangle(mesh_t *m, int c)
{
    for (int guard = 0; m->nv[c] > 3 && guard < MESH_KMAX; guard++) {
        int a = m->cv[c * MESH_KMAX], b = m->cv[c * MESH_KMAX + 1];
        if (mesh_t1_flip(m, a, b, 0.015, NULL) != 0) return -1;
    }
    return m->nv[c] == 3 && mesh_check(m, 1e-9, err, sizeof err) == 0 ? 0 : -1;
}

static int shares_vertex_ring(const mesh_t *m, int c, int d)
{
    /* d shares a vertex with c or with a cell that shares one with c */
    for (int j = 0; j < m->nv[c]; j++) {
        int v = m->cv[c * MESH_KMAX + j];
        for (int k = 0; k < 3; k++) {
            int e = m->vc[3 * v + k];
            if (e == d) return 1;
            for (int i = 0; i < m->nv[e]; i++) {
                int u = m->cv[e * MESH_KMAX + i];
                for (int q = 0; q < 3; q++)
                    if (m->vc[3 * u + q] == d) return 1;
            }
        }
    }
    return 0;
}

static void set_q(int N, double *Qxx, double *Qxy)
{
    for (int c = 0; c < N; c++) {
        Qxx[c] = 0.35 * sin(1.3 * c);
        Qxy[c] = 0.25 * cos(0.7 * c + 0.4);
    }
}

/* Write the trajectory; 0 on success. */
static int build(void)
{
    mesh_t *m = voronoi_random(200, 6, err, sizeof err);
    if (!m) return -1;
    N0 = m->N;
    mesh_t *save = mesh_alloc(m->N, m->V);
    mesh_copy(save, m);
    if (make_triangle(m, 0) != 0) return -1;
    cellA = 0;
    for (int c = 1; c < m->N && cellB < 0; c++) {
        if (shares_vertex_ring(m, cellA, c)) continue;
        mesh_copy(save, m);
        mesh_t *probe = mesh_alloc(m->N, m->V);
        int ok = make_triangle(m, c) == 0;
        if (ok) {
            mesh_copy(probe, m);
            ok = mesh_t2_collapse(probe, cellA, NULL, err, sizeof err) == 0 &&
                 mesh_t2_collapse(probe, c, NULL, err, sizeof err) == 0 &&
                 mesh_check(probe, 1e-9, err, sizeof err) == 0;
        }
        mesh_free(probe);
        if (ok) cellB = c;
        else mesh_copy(m, save);
    }
    mesh_free(save);
    if (cellB < 0) return -1;
    int N = m->N, V = m->V;
    double *Qxx = malloc(sizeof(double) * N), *Qxy = malloc(sizeof(double) * N);
    set_q(N, Qxx, Qxy);
    params_t p;
    params_defaults(&p);
    p.N = N;
    traj_provenance_t prov = {"test_analysis_t2", "1", "unknown", "test_analysis_t2"};
    traj_writer_t *w = traj_create(path, &p, &prov, N, V, 0, NULL, err, sizeof err);
    mesh_t *fr = mesh_alloc(N, V);
    int rc = w ? 0 : -1;
    for (int k = 0; k < NF && rc == 0; k++) {
        if (k == 1) {
            rc |= mesh_t2_collapse(m, cellA, NULL, err, sizeof err);
            Qxx[cellA] = Qxy[cellA] = 0.0;
        }
        if (k == 3) {
            rc |= mesh_t2_collapse(m, cellB, NULL, err, sizeof err);
            Qxx[cellB] = Qxy[cellB] = 0.0;
        }
        double t = 1.0 * k;
        mesh_copy(fr, m);
        for (int v = 0; v < V; v++) {
            fr->x[v] += VX * t;
            fr->y[v] += VY * t;
            box_wrap(&fr->box, &fr->x[v], &fr->y[v]);
        }
        /* t1_count: 3 per interval, for the rate's normalisation */
        if (rc == 0) rc = traj_write_frame(w, fr, Qxx, Qxy, t, 3LL * k, err, sizeof err);
    }
    if (w && traj_close(w, err, sizeof err) != 0) rc = -1;
    mesh_free(fr);
    mesh_free(m);
    free(Qxx);
    free(Qxy);
    return rc;
}

static int alive_in_frame(int c, int k)
{
    if (c == cellA) return k == 0;
    if (c == cellB) return k <= 2;
    return 1;
}

static void frames_see_live_cells(void)
{
    frames_t *f;
    CHECK(frames_open(path, FRAMES_NEED_T1, &f, err, sizeof err) == AN_OK, "%s", err);
    if (!f) return;
    CHECK(f->N == N0 && f->F == NF, "N %d F %d", f->N, f->F);
    for (int k = 0; k < NF; k++) {
        CHECK(frames_load(f, k, err, sizeof err) == AN_OK, "frame %d: %s", k, err);
        int want = N0 - (k >= 1) - (k >= 3);
        CHECK(f->alive == want, "frame %d: %d alive, expected %d", k, f->alive, want);
        for (int c = 0; c < f->N; c++) {
            int al = alive_in_frame(c, k);
            CHECK(FRAMES_ALIVE(f, c) == al, "frame %d cell %d alive %d", k, c, al);
            CHECK(al ? isfinite(f->cx[c]) && isfinite(f->cy[c]) : isnan(f->cx[c]) && isnan(f->cy[c]),
                  "frame %d cell %d centroid (%g, %g)", k, c, f->cx[c], f->cy[c]);
        }
    }
    frames_close(f);
}

/* Live-cell means computed here from the mesh alone. */
static void obs_equals_live_cell_means(void)
{
    frames_t *f;
    CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    if (!f) return;
    mech_params_t mp;
    double alpha;
    CHECK(frames_params(f, &mp, &alpha, err, sizeof err) == AN_OK, "%s", err);
    obs_ws_t *w = obs_ws_alloc(f->N, f->V);
    double *A = malloc(sizeof(double) * f->N), *P = malloc(sizeof(double) * f->N);
    for (int k = 0; k < NF; k++) {
        CHECK(frames_load(f, k, err, sizeof err) == AN_OK, "%s", err);
        const mesh_t *m = f->m;
        obs_t o;
        CHECK(obs_compute(w, m, f->Qxx, f->Qxy, &mp, alpha, &o, err, sizeof err) == AN_OK, "%s",
              err);
        int n = 0;
        double q = 0, s = 0, per = 0, e = 0, tsum = 0, dev = 0, sxy = 0;
        long nedge = 0;
        for (int c = 0; c < m->N; c++) {
            A[c] = P[c] = 0.0;
            if (!alive_in_frame(c, k)) continue;
            mesh_cell_area_perimeter(m, c, &A[c], &P[c]);
        }
        for (int c = 0; c < m->N; c++) {
            if (!alive_in_frame(c, k)) continue;
            n++;
            q += sqrt(2.0 * (f->Qxx[c] * f->Qxx[c] + f->Qxy[c] * f->Qxy[c]));
            per += P[c];
            e += 0.5 * (mp.Ka * (A[c] - mp.A0) * (A[c] - mp.A0) +
                        mp.Kp * (P[c] - mp.P0) * (P[c] - mp.P0));
            double axx = 0, axy = 0, ayy = 0;
            int nv = m->nv[c];
            for (int j = 0; j < nv; j++) {
                int a = m->cv[c * MESH_KMAX + j], b = m->cv[c * MESH_KMAX + (j + 1) % nv];
                double ex = m->x[b] - m->x[a], ey = m->y[b] - m->y[a];
                box_min_image(&m->box, &ex, &ey);
                double l = sqrt(ex * ex + ey * ey);
                axx += ex * ex / l;
                axy += ex * ey / l;
                ayy += ey * ey / l;
                /* the cell across edge a -> b: the one whose list has b -> a */
                int across = -1;
                for (int d = 0; d < m->N && across < 0; d++)
                    if (d != c && mesh_cell_slot(m, d, a) >= 0) {
                        int sb = mesh_cell_slot(m, d, b);
                        if (sb >= 0 && m->cv[d * MESH_KMAX + (sb + 1) % m->nv[d]] == a) across = d;
                    }
                CHECK(across >= 0 && alive_in_frame(across, k), "frame %d cell %d edge %d: %d", k,
                      c, j, across);
                if (across >= 0) tsum += mp.Kp * (P[c] + P[across] - 2.0 * mp.P0);
                nedge++;
            }
            double Sxx = 0.5 * (axx - ayy) / P[c], Sxy = axy / P[c];
            s += 2.0 * sqrt(Sxx * Sxx + Sxy * Sxy);
            dev += obs_cell_value(w, m, f->Qxx, f->Qxy, alpha, obs_cell_index("dev_sigma"), c);
            sxy += obs_cell_value(w, m, f->Qxx, f->Qxy, alpha, obs_cell_index("sigma_xy"), c);
        }
        CHECK(o.cells == n && n == f->alive, "frame %d: cells %d, counted %d", k, o.cells, n);
        CHECK_CLOSE(o.q, q / n, 1e-12);
        CHECK_CLOSE(o.s, s / n, 1e-12);
        CHECK_CLOSE(o.shape_index, per / n / sqrt(mp.A0), 1e-12);
        CHECK_CLOSE(o.energy, e, 1e-10);
        CHECK_CLOSE(o.tension, tsum / nedge, 1e-12);
        CHECK_CLOSE(o.dev_sigma_el, dev / n, 1e-12);
        CHECK_CLOSE(o.sigma_xy, sxy / n, 1e-12);
        CHECK(isfinite(o.dev_sigma_el) && isfinite(o.sigma_xy), "frame %d: not finite", k);
        /* per-cell values of an extruded cell are NaN, never 0 in a mean */
        if (k >= 1)
            CHECK(isnan(obs_cell_value(w, m, f->Qxx, f->Qxy, alpha, obs_cell_index("q"), cellA)),
                  "extruded cell has a q");
    }
    free(A);
    free(P);
    obs_ws_free(w);
    frames_close(f);
}

static void velocity_of_rigid_motion(void)
{
    frames_t *f;
    CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    if (!f) return;
    double vtrue = hypot(VX, VY), v[NF], taum;
    int cells[NF];
    /* intervals without a T2 in them: exact for every live cell */
    int oe[3] = {1, 3, 4};
    CHECK(vel_mean_speed_cells(f, 3, oe, 1, v, cells, &taum, err, sizeof err) == AN_OK, "%s", err);
    CHECK(fabs(v[0] - vtrue) < 1e-12 && fabs(v[1] - vtrue) < 1e-12 && fabs(v[2] - vtrue) < 1e-12,
          "v %.15g %.15g %.15g, expected %.15g", v[0], v[1], v[2], vtrue);
    CHECK(cells[0] == N0 - 1 && cells[1] == N0 - 2 && cells[2] == N0 - 2, "cells %d %d %d",
          cells[0], cells[1], cells[2]);
    /* intervals with a T2: the extruded cell is left out, the rest finite */
    int ot[2] = {0, 2};
    CHECK(vel_mean_speed_cells(f, 2, ot, 1, v, cells, &taum, err, sizeof err) == AN_OK, "%s", err);
    CHECK(cells[0] == N0 - 1 && cells[1] == N0 - 2, "cells %d %d (T2 intervals)", cells[0],
          cells[1]);
    CHECK(isfinite(v[0]) && isfinite(v[1]) && fabs(v[0] - vtrue) < 0.02 * vtrue &&
              fabs(v[1] - vtrue) < 0.02 * vtrue,
          "v %g %g", v[0], v[1]);
    int ol[1] = {0};
    CHECK(vel_mean_speed_cells(f, 1, ol, 5, v, cells, &taum, err, sizeof err) == AN_OK, "%s", err);
    CHECK(cells[0] == N0 - 2 && isfinite(v[0]), "lag 5: cells %d v %g", cells[0], v[0]);
    /* unwrapped: an extruded cell is NaN from its extrusion on, a live one moves by v t */
    double *ux = malloc(sizeof(double) * NF * f->N), *uy = malloc(sizeof(double) * NF * f->N);
    CHECK(vel_unwrap(f, 0, NF - 1, ux, uy, err, sizeof err) == AN_OK, "%s", err);
    int bad = 0;
    for (int k = 0; k < NF; k++)
        for (int c = 0; c < f->N; c++) {
            double x = ux[k * f->N + c], y = uy[k * f->N + c];
            if (alive_in_frame(c, k) != !isnan(x) || isnan(x) != isnan(y)) bad++;
        }
    CHECK(bad == 0, "%d unwrapped positions NaN where alive or finite where extruded", bad);
    /* from frame 3 on every live cell has moved by exactly v dt per frame */
    double worst = 0;
    for (int c = 0; c < f->N; c++) {
        if (c == cellA || c == cellB) continue;
        double ex = ux[5 * f->N + c] - ux[3 * f->N + c] - 2 * VX;
        double ey = uy[5 * f->N + c] - uy[3 * f->N + c] - 2 * VY;
        worst = fmax(worst, hypot(ex, ey));
    }
    CHECK(worst < 1e-12, "unwrapped displacement off by %g", worst);
    free(ux);
    free(uy);
    /* instantaneous velocities: NaN for a cell extruded in either frame */
    vel_ws_t *vw = vel_ws_alloc(f->N);
    for (int k = 0; k < NF; k++) {
        CHECK(vel_frame(vw, f, k, err, sizeof err) == AN_OK, "%s", err);
        int kn = k + 1 < NF ? k + 1 : k - 1;
        for (int c = 0; c < f->N; c++) {
            int have = alive_in_frame(c, k) && alive_in_frame(c, kn);
            CHECK(have == !isnan(vw->vx[c]), "frame %d cell %d: v %g", k, c, vw->vx[c]);
        }
    }
    vel_ws_free(vw);
    frames_close(f);
}

static void t1_contacts_and_rate(void)
{
    frames_t *f;
    CHECK(frames_open(path, FRAMES_NEED_T1, &f, err, sizeof err) == AN_OK, "%s", err);
    if (!f) return;
    mech_ws_t *mw = mech_ws_alloc(f->N, f->V);
    t1rate_contacts_t *a = t1rate_contacts_alloc(f->N), *b = t1rate_contacts_alloc(f->N);
    double nsum = 0;
    for (int k = 0; k < NF; k++) {
        CHECK(frames_load(f, k, err, sizeof err) == AN_OK, "%s", err);
        t1rate_contacts(b, f->m, mw);
        nsum += f->alive;
        if (k == 1) CHECK(b->nn[cellA] == 0, "extruded cell has %d contacts", b->nn[cellA]);
        /* no cell is in contact with an extruded one */
        int bad = 0;
        for (int c = 0; c < f->N; c++)
            for (int j = 0; j < b->nn[c]; j++) bad += !alive_in_frame(b->nbr[c * MESH_KMAX + j], k);
        CHECK(bad == 0, "frame %d: %d contacts with extruded cells", k, bad);
        /* a T2 makes no contact (only the flips that shaped frame 0 did) */
        if (k > 0) CHECK(t1rate_new_contacts(a, b) == 0, "frame %d: new contacts", k);
        t1rate_contacts_t *t = a;
        a = b;
        b = t;
    }
    double Nm = nsum / NF;
    CHECK_CLOSE(Nm, N0 - (5.0 + 3.0) / 6.0, 1e-12);
    CHECK_CLOSE(t1rate_rate(f->t1[NF - 1] - f->t1[0], f->time[NF - 1] - f->time[0], Nm),
                15.0 / (5.0 * Nm), 1e-14);
    t1rate_contacts_free(a);
    t1rate_contacts_free(b);
    mech_ws_free(mw);
    frames_close(f);
}

/* corr, coarse-graining and defects with NaN centroids give exactly what
 * the same call on the live cells alone gives. */
static void corr_and_defects_use_live_cells(void)
{
    frames_t *f;
    CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    if (!f) return;
    int N = f->N;
    vel_ws_t *vw = vel_ws_alloc(N);
    corr_ws_t *cw = corr_ws_alloc(N, 1.0, 6.0);
    int nb = corr_nbins(cw);
    double cv[16], cq[16], np[16], cv2[16], cq2[16], np2[16];
    double *buf = malloc(sizeof(double) * 6 * N);
    double *x = buf, *y = buf + N, *vx = buf + 2 * N, *vy = buf + 3 * N, *qx = buf + 4 * N,
           *qy = buf + 5 * N;
    defects_params_t dp;
    defects_params_default(&dp);
    dp.nx = dp.ny = 10;
    dp.qth = 0.3;   /* the extruded cells' Q = 0 would mark candidates if counted */
    defects_ws_t *dw = defects_ws_alloc(dp.nx, dp.ny);
    for (int k = 0; k < NF; k++) {
        CHECK(vel_frame(vw, f, k, err, sizeof err) == AN_OK, "%s", err);
        CHECK(corr_frame(cw, &vw->box, vw->cx, vw->cy, vw->vx, vw->vy, vw->Qxx, vw->Qxy, cv, cq,
                         np) == 0,
              "corr_frame");
        /* live cells only, for C_Q and the pairs */
        int n = 0;
        for (int c = 0; c < N; c++)
            if (!isnan(vw->cx[c])) {
                x[n] = vw->cx[c], y[n] = vw->cy[c], qx[n] = vw->Qxx[c], qy[n] = vw->Qxy[c];
                n++;
            }
        corr_ws_t *c2 = corr_ws_alloc(n, 1.0, 6.0);
        corr_frame(c2, &vw->box, x, y, NULL, NULL, qx, qy, NULL, cq2, np2);
        corr_ws_free(c2);
        /* cells with a velocity, for C_v */
        int nv = 0;
        for (int c = 0; c < N; c++)
            if (!isnan(vw->vx[c])) {
                x[nv] = vw->cx[c], y[nv] = vw->cy[c], vx[nv] = vw->vx[c], vy[nv] = vw->vy[c];
                nv++;
            }
        c2 = corr_ws_alloc(nv, 1.0, 6.0);
        corr_frame(c2, &vw->box, x, y, vx, vy, NULL, NULL, cv2, NULL, NULL);
        corr_ws_free(c2);
        CHECK(n == N - (k >= 1) - (k >= 3), "frame %d: %d live", k, n);
        for (int b = 0; b < nb; b++) {
            CHECK(isfinite(cv[b]) && isfinite(cq[b]) && np[b] > 0, "frame %d bin %d: %g %g %g", k,
                  b, cv[b], cq[b], np[b]);
            CHECK(cq[b] == cq2[b] && np[b] == np2[b] && cv[b] == cv2[b],
                  "frame %d bin %d: C_Q %.17g vs %.17g, pairs %g vs %g, C_v %.17g vs %.17g", k, b,
                  cq[b], cq2[b], np[b], np2[b], cv[b], cv2[b]);
            /* rigid motion: every velocity is the same, except around a T2
             * (frames 0 and 2: the neighbours of the extruded cell change) */
            CHECK(k == 0 || k == 2 || fabs(cv[b] - 1.0) < 1e-9, "frame %d: C_v(%d) = %.17g", k, b + 1, cv[b]);
        }
        /* defects and the coarse-grained field */
        CHECK(frames_load(f, k, err, sizeof err) == AN_OK, "%s", err);
        const defect_t *d;
        int npl, nmi, npl2, nmi2;
        int nd = defects_find(dw, &dp, &f->m->box, N, f->cx, f->cy, f->Qxx, f->Qxy, &d, &npl, &nmi);
        double *gx = malloc(sizeof(double) * dp.nx * dp.ny), *gy = malloc(sizeof(double) * dp.nx * dp.ny);
        memcpy(gx, defects_grid_qxx(dw), sizeof(double) * dp.nx * dp.ny);
        memcpy(gy, defects_grid_qxy(dw), sizeof(double) * dp.nx * dp.ny);
        n = 0;
        for (int c = 0; c < N; c++)
            if (FRAMES_ALIVE(f, c)) {
                x[n] = f->cx[c], y[n] = f->cy[c], qx[n] = f->Qxx[c], qy[n] = f->Qxy[c];
                n++;
            }
        int nd2 = defects_find(dw, &dp, &f->m->box, n, x, y, qx, qy, &d, &npl2, &nmi2);
        CHECK(nd >= 0 && nd == nd2 && npl == npl2 && nmi == nmi2, "frame %d: defects %d vs %d", k,
              nd, nd2);
        int same = 1, fin = 1;
        for (int g = 0; g < dp.nx * dp.ny; g++) {
            same &= gx[g] == defects_grid_qxx(dw)[g] && gy[g] == defects_grid_qxy(dw)[g];
            fin &= isfinite(gx[g]) && isfinite(gy[g]);
        }
        CHECK(same && fin, "frame %d: coarse-grained Q differs or is not finite", k);
        free(gx);
        free(gy);
    }
    defects_ws_free(dw);
    free(buf);
    corr_ws_free(cw);
    vel_ws_free(vw);
    frames_close(f);
}

static void no_polygon_for_extruded_cells(void)
{
    frames_t *f;
    CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    if (!f) return;
    CHECK(frames_load(f, NF - 1, err, sizeof err) == AN_OK, "%s", err);
    double px[MESH_KMAX], py[MESH_KMAX];
    CHECK(snap_polygon(f->m, cellA, f->cx[cellA], f->cy[cellA], px, py) == 0, "cell A drawn");
    CHECK(snap_polygon(f->m, cellB, f->cx[cellB], f->cy[cellB], px, py) == 0, "cell B drawn");
    frames_close(f);
}

int main(void)
{
    const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(dir, sizeof dir, "%s/test_analysis_t2.XXXXXX", base);
    if (!mkdtemp(dir)) {
        printf("FAIL: test_analysis_t2: cannot make a temporary directory\n");
        return 1;
    }
    snprintf(path, sizeof path, "%s/t2.h5", dir);
    if (build() != 0) {
        printf("FAIL: test_analysis_t2: cannot build the trajectory: %s\n", err);
        return 1;
    }
    RUN(frames_see_live_cells);
    RUN(obs_equals_live_cell_means);
    RUN(velocity_of_rigid_motion);
    RUN(t1_contacts_and_rate);
    RUN(corr_and_defects_use_live_cells);
    RUN(no_polygon_for_extruded_cells);
    remove(path);
    rmdir(dir);
    TESTS_DONE();
}
