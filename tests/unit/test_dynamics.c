/* The nematic equation, neighbourhoods, the T1 pass and the integrator. */
#include "testlib.h"
#include "topocmp.h"

#include "sim.h"
#include "voronoi.h"

#include <stdlib.h>
#include <string.h>

static char err[256];

/* Eq. 5 under a uniform imposed stress: Q -> lambda D with
 * 2 |D|^2 lambda^3 - m lambda + beta = 0 ... solved here by bisection. */
static double fixed_point_lambda(double m, double beta, double D2)
{
    /* g(l) = (m - 2 l^2 D2) l - beta, decreasing for m < 0 */
    double lo = -100, hi = 100;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        double g = (m - 2 * mid * mid * D2) * mid - beta;
        if (g > 0) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

static void q_equation_fixed_point_under_uniform_stress(void)
{
    int N = 5;
    nematic_ws_t *w = nematic_ws_alloc(N);
    /* neighbourhoods: every cell sees all cells (uniform stress anyway) */
    for (int c = 0; c < N; c++) {
        w->start[c] = c * N;
        w->end[c] = (c + 1) * N;
    }
    for (int c = 0; c < N * N; c++) w->list[c] = c % N;
    double sxx[5], sxy[5], syy[5], qx[5] = {0}, qy[5] = {0}, dx[5], dy[5], area[5];
    for (int c = 0; c < N; c++) {
        sxx[c] = 1.7;
        syy[c] = 0.9;
        sxy[c] = -0.25;
        area[c] = 1.0 + c; /* weights must not matter for a uniform stress */
        qx[c] = 0.01 * c;
    }
    double m = -1.0, beta = -1.5, tau = 2.0;
    double Dxx = 0.5 * (1.7 - 0.9), Dxy = -0.25, D2 = 2 * (Dxx * Dxx + Dxy * Dxy);
    double lam = fixed_point_lambda(m, beta, D2);
    for (int pass = 0; pass < 2; pass++) {
        for (int c = 0; c < N; c++) qx[c] = qy[c] = 0.01 * c;
        for (int k = 0; k < 40000; k++) {
            nematic_rhs(w, pass ? area : NULL, m, beta, tau, qx, qy, sxx, sxy, syy, dx, dy);
            for (int c = 0; c < N; c++) {
                qx[c] += 0.01 * dx[c];
                qy[c] += 0.01 * dy[c];
            }
        }
        for (int c = 0; c < N; c++) {
            CHECK_CLOSE(qx[c], lam * Dxx, 1e-10);
            CHECK_CLOSE(qy[c], lam * Dxy, 1e-10);
        }
        /* the residual of Eq. 5 itself */
        nematic_rhs(w, pass ? area : NULL, m, beta, tau, qx, qy, sxx, sxy, syy, dx, dy);
        CHECK(fabs(dx[0]) < 1e-12 && fabs(dy[0]) < 1e-12, "dQ/dt = (%g, %g)", dx[0], dy[0]);
    }
    CHECK(lam > 0, "beta < 0 must align Q with the stress, lambda = %g", lam);
    /* m = +1 without stress: 2 Tr Q^2 = m, so q = sqrt(1/2) */
    for (int c = 0; c < N; c++) {
        sxx[c] = syy[c] = sxy[c] = 0;
        qx[c] = 0.1;
        qy[c] = 0.05;
    }
    for (int k = 0; k < 20000; k++) {
        nematic_rhs(w, NULL, 1.0, -1.0, 1.0, qx, qy, sxx, sxy, syy, dx, dy);
        for (int c = 0; c < N; c++) {
            qx[c] += 0.01 * dx[c];
            qy[c] += 0.01 * dy[c];
        }
    }
    CHECK_CLOSE(sqrt(2 * (qx[0] * qx[0] + qy[0] * qy[0])), sqrt(0.5), 1e-10);
    nematic_ws_free(w);
}

static void neighbourhoods_of_a_hexagonal_tissue(void)
{
    mesh_t *m = voronoi_hexagonal(8, 8, 1.0, err, sizeof err);
    if (!m) return;
    mech_ws_t *mw = mech_ws_alloc(m->N, m->V);
    nematic_ws_t *w = nematic_ws_alloc(m->N);
    mech_update_topology(m, mw);
    CHECK(nematic_neighbourhood_edges(w, m, mw) == 0, "edges");
    for (int c = 0; c < m->N; c++) {
        CHECK(w->end[c] - w->start[c] == 7, "cell %d: %d in its edge neighbourhood", c,
              w->end[c] - w->start[c]);
        CHECK(w->list[w->start[c]] == c, "neighbourhood does not start with the cell");
    }
    int expect[4] = {1, 7, 19, 37};
    for (int n = 0; n <= 3; n++) {
        CHECK(nematic_neighbourhood_radius(w, m, n * R0_HEX) == 0, "radius");
        for (int c = 0; c < m->N; c++)
            CHECK(w->end[c] - w->start[c] == expect[n], "n=%d cell %d: %d cells", n, c,
                  w->end[c] - w->start[c]);
    }
    /* under Lees-Edwards strain the disk neighbourhoods are still the same
     * cells: the shear moves whole rows of the lattice */
    box_shear_affine(&m->box, 0.37, m->x, m->y, m->V);
    nematic_neighbourhood_radius(w, m, 1.0);
    for (int c = 0; c < m->N; c++) {
        double cnt = w->end[c] - w->start[c];
        CHECK(cnt >= 3 && cnt <= 7, "sheared, cell %d: %g cells within 1.0", c, cnt);
    }
    nematic_ws_free(w);
    mech_ws_free(mw);
    mesh_free(m);
}

/* The radius search (bins, the one-shift minimum image, the branch-free
 * unsheared loop) finds exactly the cells a brute-force search finds with
 * the exact minimum image (box_min_image_far): on a random tissue, for
 * radii from one to three cell sizes and up to half the box, in an
 * unsheared box and under strains that shift the top row by up to two box
 * widths, with an extruded cell; each neighbourhood its cell first, then
 * each other cell once. */
static void radius_neighbourhoods_match_brute_force(void)
{
    mesh_t *m = voronoi_random(300, 8, err, sizeof err);
    if (!m) return;
    int c3 = -1;  /* extrude one triangle, if the tissue has one */
    for (int c = 0; c < m->N && c3 < 0; c++)
        if (m->nv[c] == 3 && mesh_t2_collapse(m, c, NULL, err, sizeof err) == 0) c3 = c;
    nematic_ws_t *w = nematic_ws_alloc(m->N);
    char *in = malloc((size_t)m->N);
    double radii[] = {1.0, 2.15, 3.2, 5.9, 8.6}, strains[] = {0.0, 0.37, 1.45};
    int bad = 0, members = 0;
    for (int si = 0; si < 3; si++) {
        if (strains[si] > 0.0) box_shear_affine(&m->box, strains[si], m->x, m->y, m->V);
        for (int ri = 0; ri < 5; ri++) {
            double r = radii[ri];
            CHECK(nematic_neighbourhood_radius(w, m, r) == 0, "radius %g", r);
            for (int c = 0; c < m->N; c++) {
                memset(in, 0, (size_t)m->N);
                int n = w->end[c] - w->start[c], want = 1;
                bad += n < 1 || w->list[w->start[c]] != c;
                for (int q = w->start[c] + 1; q < w->end[c]; q++) bad += in[w->list[q]]++ != 0;
                if (m->nv[c] == 0) {
                    bad += n != 1;
                    continue;
                }
                for (int d = 0; d < m->N; d++) {
                    if (d == c || m->nv[d] == 0) continue;
                    double dx = w->cx[d] - w->cx[c], dy = w->cy[d] - w->cy[c];
                    box_min_image_far(&m->box, &dx, &dy);
                    int near = dx * dx + dy * dy <= r * r;
                    want += near;
                    bad += near != in[d];
                }
                bad += n != want;
                members += n - 1;
            }
        }
    }
    CHECK(c3 >= 0, "no cell extruded: the test does not exercise it");
    CHECK(bad == 0, "%d neighbourhood entries unlike the brute-force search's", bad);
    CHECK(members > 100000, "only %d neighbours found", members);
    free(in);
    nematic_ws_free(w);
    mesh_free(m);
}

static double total_energy(mesh_t *m, const mech_params_t *p)
{
    double e = 0;
    for (int c = 0; c < m->N; c++) e += t1_cell_energy(m, p, c);
    return e;
}

static void t1_pass_lowers_energy_and_keeps_invariants(void)
{
    /* the raw Voronoi tissue has many short edges; a generous threshold
     * makes many candidates */
    mesh_t *m = voronoi_random(400, 21, err, sizeof err);
    if (!m) return;
    t1_ws_t *w = t1_ws_alloc(m->V);
    mech_params_t p = {1.0, 1.0, 0.1, -0.5};
    double e0 = total_energy(m, &p);
    int flips = t1_pass(w, m, &p, 0.08, 0.09);
    double e1 = total_energy(m, &p);
    CHECK(flips > 0, "no flips");
    CHECK(w->refused_energy > 0, "no candidate was refused: the energy test is not exercised");
    CHECK(e1 < e0, "energy went from %.12g to %.12g", e0, e1);
    CHECK(mesh_check(m, 1e-9, err, sizeof err) == 0, "%s", err);
    /* a second pass with the same threshold only lowers it further */
    t1_pass(w, m, &p, 0.08, 0.09);
    CHECK(total_energy(m, &p) <= e1, "second pass raised the energy");
    CHECK(mesh_check(m, 1e-9, err, sizeof err) == 0, "%s", err);
    for (int c = 0; c < m->N; c++) CHECK(m->nv[c] >= 3, "cell %d has %d sides", c, m->nv[c]);
    t1_ws_free(w);
    mesh_free(m);
}

static void each_accepted_flip_lowers_energy(void)
{
    mesh_t *m = voronoi_random(200, 5, err, sizeof err);
    if (!m) return;
    mech_params_t p = {1.0, 1.0, 0.1, -0.5};
    int accepted = 0;
    /* flip edge by edge with a threshold of 0.1, comparing energies here */
    for (int a = 0; a < m->V; a++)
        for (int k = 0; k < 3; k++) {
            int b = m->vn[3 * a + k];
            double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
            box_min_image(&m->box, &dx, &dy);
            if (b < a || hypot(dx, dy) > 0.1) continue;
            t1_ws_t *w = t1_ws_alloc(m->V);
            mesh_t *copy = mesh_alloc(m->N, m->V);
            mesh_copy(copy, m);
            double e0 = total_energy(m, &p);
            int f = t1_pass(w, copy, &p, 0.1, 0.11);
            if (f >= 1) {
                CHECK(total_energy(copy, &p) < e0, "a pass of %d flips raised the energy", f);
                accepted++;
            }
            mesh_free(copy);
            t1_ws_free(w);
        }
    CHECK(accepted > 0, "no accepted flip");
    mesh_free(m);
}

static void long_active_run_keeps_invariants(void)
{
    params_t p;
    params_defaults(&p);
    p.N = 150;
    p.alpha = p.beta = -sqrt(2.6);
    p.init_lloyd = 2;
    mesh_t *m = voronoi_random_lloyd(p.N, 3, 2, err, sizeof err);
    if (!m) return;
    sim_t *s = sim_create(&p, m, NULL, NULL, 0.0, 0);
    long rs;
    CHECK(sim_relax(s, 1e-6, 5000, &rs, err, sizeof err) == 0, "relax: %s", err);
    int rc = 0;
    for (int k = 0; k < 6000 && rc == 0; k++) {
        rc = sim_step(s, err, sizeof err);
        if (k % 1000 == 999) {
            int ok = mesh_check(s->m, 1e-9, err, sizeof err);
            CHECK(ok == 0, "step %d: %s", k, err);
            if (ok) break;
        }
    }
    CHECK(rc == 0, "%s", err);
    CHECK(sim_t1_count(s) > 0, "no T1 in 6000 active steps at alpha beta = 2.6");
    double row[SIM_NSERIES];
    sim_observe(s, row, err, sizeof err);
    CHECK(row[1] > 0.3, "no nematic order after t = 120 at alpha beta = 2.6: q = %g", row[1]);
    sim_free(s);
}

/* the filtered T1 pass of the step loop makes exactly the full scan's
 * flips, with its candidate scan on one thread or split between two */
static void filtered_t1_pass_matches(int threads)
{
    params_t p;
    params_defaults(&p);
    p.N = 200;
    p.threads = threads;
    p.alpha = p.beta = -sqrt(2.8);
    mesh_t *m1 = voronoi_random(p.N, 8, err, sizeof err);
    mesh_t *m2 = voronoi_random(p.N, 8, err, sizeof err);
    if (!m1 || !m2) return;
    /* from the raw Voronoi tissue: its relaxation makes many T1s */
    sim_t *s = sim_create(&p, m1, NULL, NULL, 0.0, 0);
    mesh_copy(m2, s->m);
    /* m2 follows the same dynamics with the full scan after every step */
    t1_ws_t *tw = t1_ws_alloc(m2->V);
    long long flips_full = 0;
    int same = 1;
    for (int k = 0; k < 3000 && same; k++) {
        if (sim_compute(s, err, sizeof err) != 0) break;
        /* advance m2 by the same forces, then the full scan */
        double h = p.dt / p.nu;
        for (int v = 0; v < m2->V; v++) {
            m2->x[v] += h * s->fx[v];
            m2->y[v] += h * s->fy[v];
            box_wrap(&m2->box, &m2->x[v], &m2->y[v]);
        }
        flips_full += t1_pass(tw, m2, &s->mp, p.t1_threshold, p.t1_new_len);
        if (sim_advance(s, err, sizeof err) != 0) break;
        same = memcmp(m2->x, s->m->x, sizeof(double) * m2->V) == 0 &&
               memcmp(m2->y, s->m->y, sizeof(double) * m2->V) == 0 &&
               memcmp(m2->cv, s->m->cv, sizeof(int) * MESH_KMAX * m2->N) == 0;
    }
    CHECK(same, "filtered and full T1 passes diverged");
    CHECK(flips_full > 10, "only %lld flips: the comparison is weak", flips_full);
    CHECK(flips_full == s->tw->flips, "full scan %lld flips, filtered %lld", flips_full,
          s->tw->flips);
    t1_ws_free(tw);
    mesh_free(m2);
    sim_free(s);
}
static void filtered_t1_pass_equals_full_scan(void) { filtered_t1_pass_matches(1); }
static void filtered_t1_pass_equals_full_scan_2_threads(void) { filtered_t1_pass_matches(2); }

/* the same pass, step by step on two copies of the moved tissue, in a run
 * with T2s (the workspace's edges renumbered by the local updates) and
 * Lees-Edwards shear: the same flips, the same refused tries (the full
 * scan tries every edge shorter than the threshold), the same mesh.  The
 * copies are dropped; the run itself keeps the model's threshold. */
static void filtered_t1_pass_tries_as_full_scan(int threads)
{
    params_t p;
    params_defaults(&p);
    p.N = 400;
    p.threads = threads;
    p.alpha = p.beta = -sqrt(3.0);
    p.t2_area = 3e-3;
    mesh_t *m0 = voronoi_random(p.N, 11, err, sizeof err);
    if (!m0) return;
    sim_t *s = sim_create(&p, m0, NULL, NULL, 0.0, 0);
    mesh_t *ma = mesh_alloc(s->m->N, s->m->V), *mb = mesh_alloc(s->m->N, s->m->V);
    t1_ws_t *wa = t1_ws_alloc(s->m->V), *wb = t1_ws_alloc(s->m->V);
    if (!ma || !mb || !wa || !wb) return;
    wa->threads = threads;
    double h = p.dt / p.nu;
    int same = 1, k;
    long long flips = 0;
    for (k = 0; k < 800 && same; k++) {
        if (k % 100 == 50) sim_shear(s, 0.05);
        if (sim_compute(s, err, sizeof err) != 0) break;
        mesh_copy(ma, s->m);
        for (int v = 0; v < ma->V; v++) {
            ma->x[v] += h * s->fx[v];
            ma->y[v] += h * s->fy[v];
            box_wrap(&ma->box, &ma->x[v], &ma->y[v]);
        }
        mesh_copy(mb, ma);
        /* the step loop's slack (sim_advance) */
        double slack = 2.0 * h * sqrt(s->mw->f2max) * (1.0 + 1e-9) + 1e-12;
        /* a threshold 25 times the model's, so that every step tries many
         * edges, those across the sheared boundary among them */
        int fa = t1_pass_near(wa, ma, s->mw, &s->mp, 0.25, slack, 0.3);
        int fb = t1_pass(wb, mb, &s->mp, 0.25, 0.3);
        flips += fb;
        same = fa == fb && wa->refused_energy == wb->refused_energy &&
               wa->refused_topology == wb->refused_topology &&
               memcmp(ma->x, mb->x, sizeof(double) * ma->V) == 0 &&
               memcmp(ma->y, mb->y, sizeof(double) * ma->V) == 0 &&
               memcmp(ma->vn, mb->vn, sizeof(int) * 3 * ma->V) == 0 &&
               memcmp(ma->vc, mb->vc, sizeof(int) * 3 * ma->V) == 0 &&
               memcmp(ma->nv, mb->nv, sizeof(int) * ma->N) == 0 &&
               memcmp(ma->cv, mb->cv, sizeof(int) * MESH_KMAX * ma->N) == 0;
        if (sim_advance(s, err, sizeof err) != 0) break;
    }
    CHECK(same, "step %d: filtered pass %lld flips, %lld + %lld refused; full scan %lld, %lld + %lld",
          k - 1, wa->flips, wa->refused_energy, wa->refused_topology, wb->flips, wb->refused_energy,
          wb->refused_topology);
    if (same) {
        CHECK(k == 800, "stopped at step %d: %s", k, err);
        CHECK(flips > 1000 && wb->refused_energy > 1000,
              "only %lld flips and %lld refused tries: the comparison is weak", flips,
              wb->refused_energy);
        CHECK(s->t2_count > 0, "no T2 in the run: the renumbered edges are not exercised");
        CHECK(s->m->box.gamma > 0.2, "sheared only to %g", s->m->box.gamma);
    }
    t1_ws_free(wa);
    t1_ws_free(wb);
    mesh_free(ma);
    mesh_free(mb);
    sim_free(s);
}
static void filtered_t1_pass_tries_as_full_scan_1_thread(void)
{
    filtered_t1_pass_tries_as_full_scan(1);
}
static void filtered_t1_pass_tries_as_full_scan_2_threads(void)
{
    filtered_t1_pass_tries_as_full_scan(2);
}

/* quasi-static Lees-Edwards shear of a passive tissue: invariants hold,
 * the strain accumulates, and the tissue resists with sigma_xy > 0 */
static void shear_protocol_keeps_invariants(void)
{
    params_t p;
    params_defaults(&p);
    p.N = 100;
    mesh_t *m = voronoi_random(p.N, 4, err, sizeof err);
    if (!m) return;
    sim_t *s = sim_create(&p, m, NULL, NULL, 0.0, 0);
    CHECK(sim_relax(s, 1e-6, 5000, NULL, err, sizeof err) == 0, "%s", err);
    double row[SIM_NSERIES], sxy0;
    sim_observe(s, row, err, sizeof err);
    sxy0 = row[6];
    for (int inc = 0; inc < 20; inc++) {
        sim_shear(s, 0.01);
        for (int k = 0; k < 250; k++)
            if (sim_step(s, err, sizeof err) != 0) break;
        int ok = mesh_check(s->m, 1e-9, err, sizeof err);
        CHECK(ok == 0, "after strain %g: %s", s->m->box.gamma, err);
        if (ok) break;
    }
    sim_observe(s, row, err, sizeof err);
    CHECK_CLOSE(row[8], 0.2, 1e-12);
    CHECK(row[6] - sxy0 > 0.01, "a passive solid sheared by 0.2 carries sigma_xy %g (was %g)",
          row[6], sxy0);
    sim_free(s);
}

/* at alpha beta = 3 cells collapse; with T2 on they are extruded instead,
 * the run goes on and the invariants hold */
static void t2_keeps_a_collapsing_tissue_going(void)
{
    params_t p;
    params_defaults(&p);
    p.N = 400;
    p.alpha = p.beta = -sqrt(3.0);
    p.t2_area = 1e-3;
    mesh_t *m = voronoi_random(p.N, 5, err, sizeof err);
    if (!m) return;
    sim_t *s = sim_create(&p, m, NULL, NULL, 0.0, 0);
    CHECK(sim_relax(s, 1e-6, 5000, NULL, err, sizeof err) == 0, "%s", err);
    int rc = 0;
    for (int k = 0; k < 20000 && rc == 0; k++) rc = sim_step(s, err, sizeof err);
    CHECK(rc == 0, "%s", err);
    CHECK(s->t2_count > 0, "no extrusion: the test does not exercise T2");
    CHECK(mesh_check(s->m, 1e-9, err, sizeof err) == 0, "%s", err);
    double row[SIM_NSERIES];
    sim_observe(s, row, err, sizeof err);
    CHECK(row[12] == p.N - s->t2_count, "cells %g, extrusions %lld", row[12], s->t2_count);
    CHECK(isfinite(row[1]) && isfinite(row[3]), "q %g, energy %g", row[1], row[3]);
    sim_free(s);
}

/* The step keeps its topology tables and edge neighbourhoods up to date
 * around each step's T1s and T2s (sim.c hands mech_update_topology_local
 * every changed cell): after every step they equal the full rebuilds', and
 * no local update fell back to a rebuild.  A large t2_area extrudes cells
 * often (74 T2s and about 100 T1s in 5000 steps of this seed). */
static void step_topology_matches_full_rebuild(void)
{
    params_t p;
    params_defaults(&p);
    p.N = 400;
    p.alpha = p.beta = -sqrt(3.0);
    p.t2_area = 0.5;
    mesh_t *m = voronoi_random(p.N, 5, err, sizeof err);
    if (!m) return;
    sim_t *s = sim_create(&p, m, NULL, NULL, 0.0, 0);
    mech_ws_t *full = mech_ws_alloc(m->N, m->V);
    nematic_ws_t *nfull = nematic_ws_alloc(m->N);
    mesh_t *scratch = mesh_alloc(m->N, m->V);
    int rc = 0, bad_steps = 0, steps = 0;
    long long t1_before = sim_t1_count(s);
    for (; steps < 5000 && rc == 0 && mesh_count_alive(s->m) > p.N / 2; steps++) {
        rc = sim_step(s, err, sizeof err);
        mech_update_topology(s->m, full);
        if (nematic_neighbourhood_edges(nfull, s->m, full) != 0) break;
        int bad = tables_differ(s->m, s->mw, full) + neighbourhoods_differ(p.N, s->nw, nfull) +
                  mesh_views_differ(s->m, scratch);
        bad_steps += bad != 0;
    }
    CHECK(rc == 0, "%s", err);
    CHECK(s->t2_count >= 50 && sim_t1_count(s) - t1_before >= 50, "only %lld T2s and %lld T1s in %d steps",
          s->t2_count, sim_t1_count(s) - t1_before, steps);
    CHECK(bad_steps == 0, "%d of %d steps left tables unlike the full rebuild", bad_steps, steps);
    CHECK(s->mw->local_fallbacks == 0, "%lld local updates fell back to the full rebuild",
          s->mw->local_fallbacks);
    mesh_free(scratch);
    nematic_ws_free(nfull);
    mech_ws_free(full);
    sim_free(s);
}

/* The tissue relaxed from seed S by FIRE (fire = 1) or Euler (0); its
 * steps in *steps, its energy in *energy.  NULL on failure. */
static sim_t *relaxed(int N, unsigned long seed, int fire, long *steps, double *energy)
{
    params_t p;
    params_defaults(&p);
    p.N = N;
    p.relax_method = fire ? RELAX_FIRE : RELAX_EULER;
    mesh_t *m = voronoi_random_lloyd(p.N, seed, 0, err, sizeof err);
    if (!m) return NULL;
    sim_t *s = sim_create(&p, m, NULL, NULL, 0.0, 0);
    if (sim_relax(s, 1e-6, 20000, steps, err, sizeof err) != 0) {
        CHECK(0, "relax (fire = %d): %s", fire, err);
        sim_free(s);
        return NULL;
    }
    CHECK(sim_compute(s, err, sizeof err) == 0, "%s", err);
    *energy = mech_energy(s->mw, &s->mp);
    return s;
}

/* FIRE ends at a minimum of the energy (Eq. 1): every vertex force below
 * ftol, and moving one vertex by eps in any direction raises the energy
 * (by about eps^2, far above the eps * ftol a residual force allows); and
 * it gets there in far fewer steps than the overdamped dynamics, to a
 * minimum no higher than theirs (within 0.1 %): inertia may carry it past
 * shallow barriers into a lower one (seed 4: 0.25 % lower). */
static void fire_relaxation_ends_at_a_minimum(void)
{
    long se = 0, sf = 0;
    double ee = 0.0, ef = 0.0;
    sim_t *s = relaxed(300, 4, 1, &sf, &ef), *e = relaxed(300, 4, 0, &se, &ee);
    if (!s || !e) {
        sim_free(s);
        sim_free(e);
        return;
    }
    double f2 = 0.0;
    for (int v = 0; v < s->m->V; v++)
        if (s->fx[v] * s->fx[v] + s->fy[v] * s->fy[v] > f2) f2 = s->fx[v] * s->fx[v] + s->fy[v] * s->fy[v];
    CHECK(sqrt(f2) < 1e-6, "largest force %g", sqrt(f2));
    const double eps = 1e-4;
    int raised = 0, tried = 0;
    for (int v = 0; v < s->m->V; v += 37)
        for (int d = 0; d < 4; d++) {
            double dx = eps * cos(1.5707963267948966 * d + 0.3), dy = eps * sin(1.5707963267948966 * d + 0.3);
            s->m->x[v] += dx;
            s->m->y[v] += dy;
            mech_geometry(s->m, s->mw);
            double e1 = mech_energy(s->mw, &s->mp);
            s->m->x[v] -= dx;
            s->m->y[v] -= dy;
            tried++;
            raised += e1 > ef + 1e-6 * eps;
        }
    CHECK(raised == tried, "the energy rose for %d of %d displacements", raised, tried);
    CHECK(sf * 5 < se, "FIRE %ld steps, Euler %ld", sf, se);
    CHECK(ef < ee + 1e-3 * fabs(ee), "energies %.10g (FIRE) and %.10g (Euler)", ef, ee);
    sim_free(s);
    sim_free(e);
}

static void nan_is_reported_with_step_and_cell(void)
{
    params_t p;
    params_defaults(&p);
    p.N = 50;
    p.inject_nan_step = 3;
    mesh_t *m = voronoi_random(50, 1, err, sizeof err);
    if (!m) return;
    sim_t *s = sim_create(&p, m, NULL, NULL, 0.0, 0);
    int rc = 0, k;
    for (k = 0; k < 10 && rc == 0; k++) rc = sim_step(s, err, sizeof err);
    CHECK(rc == SIM_ENUMERIC, "rc = %d", rc);
    CHECK(strstr(err, "step 3") && strstr(err, "cell"), "message: %s", err);
    sim_free(s);
}

/* The run's simd key reaches the edge kernel: each level the processor
 * runs as given, auto as the widest (the kernels' bits: test_mech.c) */
static void simd_key_reaches_the_workspace(void)
{
    params_t p;
    params_defaults(&p);
    p.N = 40;
    CHECK(p.simd == SIMD_AUTO, "the default simd is %s, not auto", simd_name((simd_level_t)p.simd));
    for (int level = SIMD_AUTO; level <= simd_best(); level++) {
        mesh_t *m = voronoi_random(p.N, 2, err, sizeof err);
        if (!m) return;
        p.simd = level;
        sim_t *s = sim_create(&p, m, NULL, NULL, 0.0, 0);
        CHECK(s != NULL, "sim_create");
        if (!s) return;
        simd_level_t want = level == SIMD_AUTO ? simd_best() : (simd_level_t)level;
        CHECK(s->mw->simd == want, "simd=%s: the workspace has %s", simd_name((simd_level_t)level),
              simd_name(s->mw->simd));
        sim_free(s);
    }
}

int main(void)
{
    RUN(q_equation_fixed_point_under_uniform_stress);
    RUN(neighbourhoods_of_a_hexagonal_tissue);
    RUN(t1_pass_lowers_energy_and_keeps_invariants);
    RUN(each_accepted_flip_lowers_energy);
    RUN(long_active_run_keeps_invariants);
    RUN(filtered_t1_pass_equals_full_scan);
    RUN(filtered_t1_pass_equals_full_scan_2_threads);
    RUN(filtered_t1_pass_tries_as_full_scan_1_thread);
    RUN(filtered_t1_pass_tries_as_full_scan_2_threads);
    RUN(shear_protocol_keeps_invariants);
    RUN(radius_neighbourhoods_match_brute_force);
    RUN(t2_keeps_a_collapsing_tissue_going);
    RUN(step_topology_matches_full_rebuild);
    RUN(fire_relaxation_ends_at_a_minimum);
    RUN(nan_is_reported_with_step_and_cell);
    RUN(simd_key_reaches_the_workspace);
    TESTS_DONE();
}
