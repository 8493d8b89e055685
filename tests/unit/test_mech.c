/* Mechanics against independent routes: finite differences of the energy,
 * Eq. 3's edge form of the active force, the closed-form stress of a
 * stretched hexagonal tissue (Appendix A). */
#include "testlib.h"
#include "topocmp.h"

#include "mech.h"
#include "par.h"
#include "voronoi.h"

#include <math.h>
#include <stdlib.h>

static char err[256];

static double energy_of(mesh_t *m, mech_ws_t *w, const mech_params_t *p)
{
    mech_geometry(m, w);
    return mech_energy(w, p);
}

static void passive_forces_match_finite_differences(void)
{
    mesh_t *m = voronoi_random(60, 9, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    mech_ws_t *w = mech_ws_alloc(m->N, m->V);
    double *fx = malloc(sizeof(double) * m->V), *fy = malloc(sizeof(double) * m->V);
    mech_params_t p = {1.0, 1.0, 0.1, -0.5};
    /* also a floppy-regime parameter set, where tensions change sign */
    mech_params_t p2 = {1.3, 0.9, 0.7, 4.1};
    const mech_params_t *ps[2] = {&p, &p2};
    for (int s = 0; s < 2; s++) {
        mech_geometry(m, w);
        mech_forces(m, w, ps[s], 0.0, NULL, NULL, fx, fy);
        double h = 1e-6, worst = 0.0, fscale = 0.0;
        for (int v = 0; v < m->V; v++) {
            double f = hypot(fx[v], fy[v]);
            if (f > fscale) fscale = f;
        }
        for (int v = 0; v < m->V; v++) {
            double x0 = m->x[v], y0 = m->y[v];
            m->x[v] = x0 + h;
            double ep = energy_of(m, w, ps[s]);
            m->x[v] = x0 - h;
            double em = energy_of(m, w, ps[s]);
            m->x[v] = x0;
            m->y[v] = y0 + h;
            double eq = energy_of(m, w, ps[s]);
            m->y[v] = y0 - h;
            double en = energy_of(m, w, ps[s]);
            m->y[v] = y0;
            double gx = -(ep - em) / (2 * h), gy = -(eq - en) / (2 * h);
            double d = hypot(gx - fx[v], gy - fy[v]);
            if (d > worst) worst = d;
        }
        CHECK(fscale > 0.1, "forces too small for a meaningful test: %g", fscale);
        CHECK(worst / fscale < 1e-6, "parameter set %d: force vs -dE/dr relative error %g", s,
              worst / fscale);
    }
    free(fx);
    free(fy);
    mech_ws_free(w);
    mesh_free(m);
}

static void uniform_active_stress_exerts_no_force(void)
{
    mesh_t *m = voronoi_random(80, 2, err, sizeof err);
    if (!m) return;
    mech_ws_t *w = mech_ws_alloc(m->N, m->V);
    double *fx = malloc(sizeof(double) * m->V), *fy = malloc(sizeof(double) * m->V);
    double *qx = malloc(sizeof(double) * m->N), *qy = malloc(sizeof(double) * m->N);
    for (int c = 0; c < m->N; c++) {
        qx[c] = 0.31;
        qy[c] = -0.17;
    }
    mech_params_t p = {0.0, 1.0, 0.0, 0.0}; /* no passive forces */
    mech_geometry(m, w);
    mech_forces(m, w, &p, -1.7, qx, qy, fx, fy);
    double worst = 0;
    for (int v = 0; v < m->V; v++)
        if (hypot(fx[v], fy[v]) > worst) worst = hypot(fx[v], fy[v]);
    CHECK(worst < 1e-13, "uniform active stress gives force %g", worst);
    free(fx);
    free(fy);
    free(qx);
    free(qy);
    mech_ws_free(w);
    mesh_free(m);
}

/* Eq. 3: f_i = -1/2 sum_e l_e (sigma_J - sigma_I) . n_e, n_e from J to I */
static void active_force_equals_edge_form(void)
{
    mesh_t *m = voronoi_random(80, 3, err, sizeof err);
    if (!m) return;
    mech_ws_t *w = mech_ws_alloc(m->N, m->V);
    double *fx = malloc(sizeof(double) * m->V), *fy = malloc(sizeof(double) * m->V);
    double *qx = malloc(sizeof(double) * m->N), *qy = malloc(sizeof(double) * m->N);
    for (int c = 0; c < m->N; c++) {
        qx[c] = sin(1.3 * c + 0.2);
        qy[c] = cos(0.7 * c * c + 1.0);
    }
    double alpha = -1.3;
    mech_params_t p = {0.0, 1.0, 0.0, 0.0};
    mech_geometry(m, w);
    mech_forces(m, w, &p, alpha, qx, qy, fx, fy);
    double worst = 0, scale = 0;
    for (int i = 0; i < m->V; i++) {
        double gx = 0, gy = 0;
        for (int k = 0; k < 3; k++) {
            int j = m->vn[3 * i + k];
            int J = m->vc[3 * i + k];           /* left of i -> j */
            int I = m->vc[3 * i + (k + 2) % 3]; /* right of i -> j */
            double dx = m->x[j] - m->x[i], dy = m->y[j] - m->y[i];
            box_min_image(&m->box, &dx, &dy);
            /* l_e n_e = (dy, -dx): the right-hand normal, from J to I */
            double sxx = alpha * (qx[J] - qx[I]), sxy = alpha * (qy[J] - qy[I]);
            double syy = -sxx;
            gx += -0.5 * (sxx * dy + sxy * (-dx));
            gy += -0.5 * (sxy * dy + syy * (-dx));
        }
        double d = hypot(gx - fx[i], gy - fy[i]);
        if (d > worst) worst = d;
        if (hypot(gx, gy) > scale) scale = hypot(gx, gy);
    }
    CHECK(scale > 0.1, "active forces too small to test: %g", scale);
    CHECK(worst < 1e-12 * (1 + scale), "edge form and cell form differ by %g", worst);
    free(fx);
    free(fy);
    free(qx);
    free(qy);
    mech_ws_free(w);
    mesh_free(m);
}

static void stretch(mesh_t *m, double lx, double ly)
{
    m->box = box_make(m->box.Lx * lx, m->box.Ly * ly, 0.0);
    for (int v = 0; v < m->V; v++) {
        m->x[v] *= lx;
        m->y[v] *= ly;
    }
}

static void hexagon_stress_matches_closed_form(void)
{
    double lams[3] = {1.0, 1.1, 0.87};
    for (int t = 0; t < 3; t++) {
        mesh_t *m = voronoi_hexagonal(6, 4, 1.0, err, sizeof err);
        CHECK(m != NULL, "%s", err);
        if (!m) return;
        double lx = lams[t], ly = 1.0 / lams[t];
        stretch(m, lx, ly);
        mech_ws_t *w = mech_ws_alloc(m->N, m->V);
        double *sxx = malloc(sizeof(double) * m->N), *sxy = malloc(sizeof(double) * m->N),
               *syy = malloc(sizeof(double) * m->N);
        mech_params_t p = {1.0, 0.9, 0.1, -0.5}; /* A0 != A: a pressure term too */
        mech_update_topology(m, w);
        mech_geometry(m, w);
        mech_elastic_stress(m, w, &p, sxx, sxy, syy);
        double a = sqrt(2.0 / (3.0 * sqrt(3.0))); /* side of the unit hexagon */
        double R = sqrt(lx * lx + 3 * ly * ly);
        double P = a * (2 * lx + 2 * R), A = 1.0;
        double Sxx = lx / R - 0.5;
        double iso = p.Ka * (A - p.A0) + p.Kp * P * (P - p.P0) / (2 * A);
        double aniso = p.Kp * P * (P - p.P0) / A;
        for (int c = 0; c < m->N; c++) {
            CHECK_CLOSE(w->perim[c], P, 1e-12);
            CHECK_CLOSE(sxx[c], iso + aniso * Sxx, 1e-12);
            CHECK_CLOSE(syy[c], iso - aniso * Sxx, 1e-12);
            CHECK(fabs(sxy[c]) < 1e-12, "sxy = %g", sxy[c]);
            double Sx, Sy;
            mech_shape_tensor(w, c, m->nv[c], &Sx, &Sy);
            CHECK_CLOSE(Sx, Sxx, 1e-12);
            CHECK(fabs(Sy) < 1e-12, "Sxy = %g", Sy);
        }
        /* every edge carries T = 2 Kp (P - P0) */
        CHECK_CLOSE(mech_mean_tension(m, w, &p), 2 * p.Kp * (P - p.P0), 1e-12);
        free(sxx);
        free(sxy);
        free(syy);
        mech_ws_free(w);
        mesh_free(m);
    }
}

static void energy_is_sum_over_cells(void)
{
    mesh_t *m = voronoi_hexagonal(4, 4, 1.2, err, sizeof err);
    if (!m) return;
    mech_ws_t *w = mech_ws_alloc(m->N, m->V);
    mech_params_t p = {2.0, 1.0, 0.3, 1.0};
    mech_geometry(m, w);
    double P = sqrt(8 * sqrt(3.0) * 1.2);
    double e1 = 0.5 * (2.0 * 0.2 * 0.2 + 0.3 * (P - 1.0) * (P - 1.0));
    CHECK_CLOSE(mech_energy(w, &p), 16 * e1, 1e-12);
    mech_ws_free(w);
    mesh_free(m);
}

static unsigned long lcg(unsigned long *s)
{
    *s = *s * 6364136223846793005UL + 1442695040888963407UL;
    return *s >> 33;
}

/* Cell c reduced to a triangle by T1s on its first edge (whatever the
 * energy, as the T2 pass does) and extruded; the cells changed go to
 * cells[*n].  1 if extruded. */
static int reduce_and_extrude(mesh_t *m, int c, int *cells, int *n)
{
    while (m->nv[c] > 3) {
        const int *l = m->cv + (size_t)c * MESH_KMAX;
        mesh_t1_cells_t t;
        if (mesh_t1_cells(m, l[0], l[1], &t) != 0 || mesh_t1_flip(m, l[0], l[1], 0.015, NULL) != 0)
            return 0;
        mesh_t1_cells_list(&t, cells + *n);
        *n += 4;
    }
    if (mesh_t2_collapse(m, c, cells + *n + 1, err, sizeof err) != 0) return 0;
    cells[*n] = c;
    *n += 4;
    return 1;
}

/* After random T1s (several a round, often next to each other) and, if
 * with_t2, T2s (a random cell reduced to a triangle and extruded, some
 * rounds two, beside T1s), the local update must give the full rebuild's
 * tables up to the numbering of the edges, and so the same forces and
 * mean tension to the last bit. */
static void local_update_rounds(int with_t2, int threads)
{
    mesh_t *m = voronoi_random(with_t2 ? 400 : 150, 4, err, sizeof err);
    if (!m) return;
    mech_ws_t *a = mech_ws_alloc(m->N, m->V), *b = mech_ws_alloc(m->N, m->V);
    a->threads = threads;  /* its edges numbered by share, its kernels split */
    mesh_t *scratch = mesh_alloc(m->N, m->V);
    mech_params_t p = {1.0, 1.0, 0.1, -0.5};
    double *fa = malloc(sizeof(double) * 4 * (size_t)m->V), *fb = fa + 2 * m->V;
    double *qx = malloc(sizeof(double) * 2 * (size_t)m->N), *qy = qx + m->N;
    unsigned long seed = 7;
    for (int c = 0; c < m->N; c++) {
        qx[c] = 0.001 * (double)(lcg(&seed) % 200) - 0.1;
        qy[c] = 0.001 * (double)(lcg(&seed) % 200) - 0.1;
    }
    mech_update_topology(m, a);
    int cells[4 * 8 + 2 * 4 * MESH_KMAX], bad_tables = 0, bad_bits = 0, fallbacks = 0;
    int flips = 0, t2s = 0, E0 = a->E, bad_mesh = 0, bad_cuts = 0;
    for (int round = 0; round < 400; round++) {
        int n = 0, want = 1 + (int)(lcg(&seed) % 8);
        for (int tries = 0; tries < 50 && n < 4 * want; tries++) {
            int u = (int)(lcg(&seed) % (unsigned long)m->V), v = m->vn[3 * u + lcg(&seed) % 3];
            mesh_t1_cells_t t;
            if (v < 0 || mesh_t1_cells(m, u, v, &t) != 0 ||
                mesh_t1_flip(m, u, v, 0.015, NULL) != 0)
                continue;
            cells[n++] = t.c_lose_a;
            cells[n++] = t.c_lose_b;
            cells[n++] = t.c_gain_a;
            cells[n++] = t.c_gain_b;
            flips++;
        }
        for (int k = 0; with_t2 && round % 3 == 0 && k < 1 + round % 2; k++) {
            int c = (int)(lcg(&seed) % (unsigned long)m->N);
            if (m->nv[c] > 0 && m->nv[c] <= 6) t2s += reduce_and_extrude(m, c, cells, &n);
        }
        /* the T2s' local update of the vertex view is the rebuild's */
        if (mesh_views_differ(m, scratch) != 0) bad_mesh++;
        fallbacks += mech_update_topology_local(m, a, cells, n);
        mech_update_topology(m, b);
        bad_tables += tables_differ(m, a, b);
        if (threads > 1) {  /* the cuts of the rebuild still cut 0..E-1 into shares */
            bad_cuts += a->esplit_n != threads || a->esplit[0] != 0;
            for (int t = 0; t < threads; t++) bad_cuts += a->esplit[t] > a->esplit[t + 1];
        }
        mech_geometry(m, a);
        mech_geometry(m, b);
        mech_forces(m, a, &p, -1.3, qx, qy, fa, fa + m->V);
        mech_forces(m, b, &p, -1.3, qx, qy, fb, fb + m->V);
        for (int v = 0; v < 2 * m->V; v++)
            if (fa[v] != fb[v]) bad_bits++;
        if (mech_mean_tension(m, a, &p) != mech_mean_tension(m, b, &p)) bad_bits++;
    }
    CHECK(flips > 1000, "only %d flips", flips);
    if (with_t2) {
        CHECK(t2s > 60, "only %d T2s", t2s);
        CHECK(a->E == E0 - 3 * t2s, "%d edges after %d T2s, from %d", a->E, t2s, E0);
    }
    CHECK(bad_mesh == 0, "%d rounds left vertex views unlike the rebuild's", bad_mesh);
    CHECK(fallbacks == 0, "%d local updates fell back to the full rebuild", fallbacks);
    CHECK(bad_tables == 0, "%d table entries differ from the full rebuild", bad_tables);
    CHECK(bad_bits == 0, "%d forces or tensions differ in bits", bad_bits);
    CHECK(bad_cuts == 0, "%d rounds left the edge cuts unordered", bad_cuts);

    /* the edge ids are 0..E-1, each made at exactly one slot */
    int *seen = calloc((size_t)a->E, sizeof(int)), dup = 0, made = 0;
    for (int c = 0; c < m->N; c++)
        for (int j = 0; j < m->nv[c]; j++)
            if (a->ssg[(size_t)c * MESH_KMAX + j] > 0.0) {
                dup += seen[a->sidx[(size_t)c * MESH_KMAX + j]]++ != 0;
                made++;
            }
    CHECK(dup == 0 && made == a->E, "%d edge ids used twice, %d made of %d", dup, made, a->E);
    free(seen);
    free(fa);
    free(qx);
    mech_ws_free(a);
    mech_ws_free(b);
    mesh_free(scratch);
    mesh_free(m);
}

static void local_topology_update_matches_full_rebuild(void) { local_update_rounds(0, 1); }
static void local_topology_update_after_t2_matches_full_rebuild(void) { local_update_rounds(1, 1); }
static void local_topology_update_2_threads_matches_full_rebuild(void) { local_update_rounds(0, 2); }
static void local_topology_update_after_t2_2_threads_matches_full_rebuild(void)
{
    local_update_rounds(1, 2);
}

/* With threads > 1 the full rebuild numbers the edges by thread share
 * (mech.c): share t's edges [esplit[t], esplit[t+1]) are those its cells
 * create, those that read a lower share's vertex or cell first and those
 * that read a higher share's last; the tables are the one-thread
 * rebuild's up to that numbering, and the forces and stresses, computed
 * on 2 and 3 threads, its bits. */
static void edges_numbered_by_share(void)
{
    mesh_t *m = voronoi_random(500, 3, err, sizeof err);
    if (!m) return;
    mech_params_t p = {1.0, 1.0, 0.1, -0.5};
    mech_ws_t *one = mech_ws_alloc(m->N, m->V);
    double *f = malloc(sizeof(double) * (4 * (size_t)m->V + 6 * (size_t)m->N));
    double *qx = malloc(sizeof(double) * 2 * (size_t)m->N), *qy = qx + m->N;
    unsigned long seed = 3;
    for (int c = 0; c < m->N; c++) {
        qx[c] = 0.001 * (double)(lcg(&seed) % 200) - 0.1;
        qy[c] = 0.001 * (double)(lcg(&seed) % 200) - 0.1;
    }
    double *f1 = f, *f2 = f + 2 * m->V, *s1 = f + 4 * m->V, *s2 = s1 + 3 * m->N;
    mech_geometry(m, one);
    mech_force_stress(m, one, &p, -1.3, qx, qy, f1, f1 + m->V, s1, s1 + m->N, s1 + 2 * m->N);
    for (int nth = 2; nth <= 3; nth++) {
        mech_ws_t *w = mech_ws_alloc(m->N, m->V);
        w->threads = nth;
        mech_update_topology(m, w);
        int order = 0, owner = 0, boundary = 0, bits = 0;
        CHECK(w->esplit[0] == 0 && w->esplit[nth] == w->E, "%d threads: cuts %d .. %d of %d",
              nth, w->esplit[0], w->esplit[nth], w->E);
        for (int t = 0; t < nth; t++) {
            int last = -1;
            for (int e = w->esplit[t]; e < w->esplit[t + 1]; e++) {
                int ref[3] = {par_owner(m->N, nth, w->ecr[e]), par_owner(m->V, nth, w->eu[e]),
                              par_owner(m->V, nth, w->ev[e])};
                int lo = 0, hi = 0;
                for (int k = 0; k < 3; k++) {
                    lo |= ref[k] < t;
                    hi |= ref[k] > t;
                }
                int cls = lo ? 0 : hi ? 2 : 1;
                owner += par_owner(m->N, nth, w->ecl[e]) != t;
                order += cls < last;
                boundary += cls != 1;
                last = cls;
            }
        }
        CHECK(owner == 0, "%d threads: %d edges in a share their creating cell is not in", nth,
              owner);
        CHECK(order == 0, "%d threads: %d edges out of their share's order", nth, order);
        /* a thin rim for the two shares the tissue's numbering was made for
         * (voronoi.h); three shares cut its rims of the two halves too */
        CHECK(boundary > 0 && boundary < w->E / (nth == 2 ? 4 : 2),
              "%d threads: %d of %d edges on share edges", nth, boundary, w->E);
        CHECK(tables_differ(m, w, one) == 0, "%d threads: tables unlike the one-thread rebuild's",
              nth);
        mech_geometry(m, w);
        mech_force_stress(m, w, &p, -1.3, qx, qy, f2, f2 + m->V, s2, s2 + m->N, s2 + 2 * m->N);
        for (int k = 0; k < 2 * m->V; k++) bits += f1[k] != f2[k];
        for (int k = 0; k < 3 * m->N; k++) bits += s1[k] != s2[k];
        bits += mech_mean_tension(m, w, &p) != mech_mean_tension(m, one, &p);
        CHECK(bits == 0, "%d threads: %d forces, stresses or the mean tension differ in bits", nth,
              bits);
        mech_ws_free(w);
    }
    free(f);
    free(qx);
    mech_ws_free(one);
    mesh_free(m);
}

/* The edges a T2 drops can hold the highest ids (the full rebuild numbers
 * edges in cell order, so the last cells' edges come last): extruding the
 * last cells right after a rebuild must still leave 0..E-1 the edges. */
static void t2_of_the_last_cells_compacts_the_edge_ids(void)
{
    mesh_t *m = voronoi_random(150, 5, err, sizeof err);
    if (!m) return;
    mech_ws_t *a = mech_ws_alloc(m->N, m->V), *b = mech_ws_alloc(m->N, m->V);
    int cells[2 * 4 * MESH_KMAX], t2s = 0, fallbacks = 0, bad = 0;
    for (int c = m->N - 1; c >= m->N - 12; c--) {
        mech_update_topology(m, a);
        int n = 0, top = a->E;
        if (!reduce_and_extrude(m, c, cells, &n)) continue;
        t2s++;
        fallbacks += mech_update_topology_local(m, a, cells, n);
        mech_update_topology(m, b);
        bad += tables_differ(m, a, b) + (a->E != top - 3);
    }
    CHECK(t2s >= 6, "only %d of the last cells extruded", t2s);
    CHECK(fallbacks == 0, "%d fell back to the full rebuild", fallbacks);
    CHECK(bad == 0, "%d table entries differ from the full rebuild", bad);
    mech_ws_free(a);
    mech_ws_free(b);
    mesh_free(m);
}

/* A zero-length edge (its two vertices coincide: floppy tissues beyond the
 * rigidity transition reach it, and no T1 lowers its energy) has no
 * direction.  Its tension must not give NaN (inf * 0); the forces stay
 * finite and still equal -dE/dr wherever the energy is differentiable:
 * every vertex off the edge, and the two ends moved together. */
static void zero_length_edge_forces_finite(void)
{
    mesh_t *m = voronoi_random(60, 9, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    mech_ws_t *w = mech_ws_alloc(m->N, m->V);
    double *fx = malloc(sizeof(double) * m->V), *fy = malloc(sizeof(double) * m->V);
    mech_params_t p = {1.3, 0.9, 0.7, 4.1};
    mech_geometry(m, w);
    int u = w->eu[0], v = w->ev[0];
    m->x[v] = m->x[u];
    m->y[v] = m->y[u];
    mech_geometry(m, w);
    CHECK(w->el[0] == 0.0 && w->ei[0] == 0.0, "edge 0: length %g, 1/length %g", w->el[0], w->ei[0]);
    mech_forces(m, w, &p, 0.0, NULL, NULL, fx, fy);
    int finite = 1;
    for (int k = 0; k < m->V; k++) finite &= isfinite(fx[k]) && isfinite(fy[k]);
    CHECK(finite, "a force is not finite");
    double h = 1e-6, worst = 0.0, fscale = 0.0;
    for (int k = 0; k < m->V; k++)
        if (hypot(fx[k], fy[k]) > fscale) fscale = hypot(fx[k], fy[k]);
    for (int k = 0; k < m->V; k++) {
        if (k == v) continue;
        /* vertex k alone, or (k = u) both ends of the zero edge together */
        double *px[2] = {&m->x[k], &m->x[v]}, *py[2] = {&m->y[k], &m->y[v]};
        int n = k == u ? 2 : 1;
        double g[2];
        for (int d = 0; d < 2; d++) {
            double e[2];
            for (int sgn = 0; sgn < 2; sgn++) {
                for (int i = 0; i < n; i++) *(d ? py[i] : px[i]) += sgn ? -h : h;
                e[sgn] = energy_of(m, w, &p);
                for (int i = 0; i < n; i++) *(d ? py[i] : px[i]) -= sgn ? -h : h;
            }
            g[d] = -(e[0] - e[1]) / (2 * h);
        }
        double fxk = fx[k] + (n == 2 ? fx[v] : 0.0), fyk = fy[k] + (n == 2 ? fy[v] : 0.0);
        double dd = hypot(g[0] - fxk, g[1] - fyk);
        if (dd > worst) worst = dd;
    }
    CHECK(worst / fscale < 1e-6, "force vs -dE/dr relative error %g", worst / fscale);
    free(fx);
    free(fy);
    mech_ws_free(w);
    mesh_free(m);
}

/* The edge geometry kernel's vector variants (simd.h) against the baseline,
 * bit for bit, on a sheared random tissue whose edges cross every side of
 * the box (each shift of the minimum image taken), with a zero-length edge
 * and a vertex at NaN, through both threads' shares. */
static void edge_geometry_same_bits_every_simd_level(void)
{
    mesh_t *m = voronoi_random(400, 5, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    box_set_gamma(&m->box, 0.3);
    mech_ws_t *w = mech_ws_alloc(m->N, m->V);
    w->threads = 2;
    w->simd = SIMD_BASE;
    mech_geometry(m, w);
    int u = w->eu[0], v = w->ev[0];
    m->x[v] = m->x[u];
    m->y[v] = m->y[u];
    int far = w->eu[w->E / 2];
    m->x[far] = NAN;
    /* every branch of the minimum image: raw vectors beyond half the box */
    int shifts[4] = {0, 0, 0, 0};
    for (int e = 0; e < w->E; e++) {
        double dx = m->x[w->ev[e]] - m->x[w->eu[e]], dy = m->y[w->ev[e]] - m->y[w->eu[e]];
        shifts[0] += dy > 0.5 * m->box.Ly;
        shifts[1] += dy < -0.5 * m->box.Ly;
        shifts[2] += dx > 0.5 * m->box.Lx;
        shifts[3] += dx < -0.5 * m->box.Lx;
    }
    CHECK(shifts[0] && shifts[1] && shifts[2] && shifts[3],
          "not every side crossed: %d %d %d %d", shifts[0], shifts[1], shifts[2], shifts[3]);
    size_t bytes = sizeof(double) * (size_t)w->E;
    double *ref = malloc(4 * bytes);
    mech_geometry(m, w);
    CHECK(w->el[0] == 0.0 && w->ei[0] == 0.0, "zero edge: %g %g", w->el[0], w->ei[0]);
    memcpy(ref, w->ex, bytes);
    memcpy(ref + w->E, w->ey, bytes);
    memcpy(ref + 2 * w->E, w->el, bytes);
    memcpy(ref + 3 * w->E, w->ei, bytes);
    char seen[64] = "base";
    simd_level_t best = simd_best();
    /* each level has its own kernel, and one the processor does not run
     * takes the widest it does */
    for (int a = SIMD_BASE; a <= best; a++)
        for (int b = SIMD_BASE; b < a; b++)
            CHECK(mech_edges_geometry_kernel((simd_level_t)a) !=
                      mech_edges_geometry_kernel((simd_level_t)b),
                  "%s and %s run the same kernel", simd_name((simd_level_t)a),
                  simd_name((simd_level_t)b));
    for (int a = best + 1; a < SIMD_LEVELS; a++)
        CHECK(mech_edges_geometry_kernel((simd_level_t)a) == mech_edges_geometry_kernel(best),
              "%s, which this processor does not run, is not %s", simd_name((simd_level_t)a),
              simd_name(best));
    CHECK(mech_edges_geometry_kernel(SIMD_AUTO) == mech_edges_geometry_kernel(best),
          "auto is not %s", simd_name(best));
    for (int level = SIMD_BASE + 1; level <= best; level++) {
        strcat(strcat(seen, " "), simd_name((simd_level_t)level));
        w->simd = (simd_level_t)level;
        memset(w->ex, 0xff, bytes);
        memset(w->ey, 0xff, bytes);
        memset(w->el, 0xff, bytes);
        memset(w->ei, 0xff, bytes);
        mech_geometry(m, w);
        const double *got[4] = {w->ex, w->ey, w->el, w->ei};
        for (int k = 0; k < 4; k++)
            CHECK(memcmp(got[k], ref + (size_t)k * w->E, bytes) == 0, "%s: array %d differs",
                  simd_name((simd_level_t)level), k);
    }
    if (best == SIMD_BASE)
        printf("SKIP: %s:%s: this processor (or build) runs no vector level beyond base\n",
               __FILE__, __func__);
    else
        printf("  simd levels compared (those this processor runs): %s\n", seen);
    free(ref);
    mech_ws_free(w);
    mesh_free(m);
}

int main(void)
{
    RUN(passive_forces_match_finite_differences);
    RUN(uniform_active_stress_exerts_no_force);
    RUN(active_force_equals_edge_form);
    RUN(hexagon_stress_matches_closed_form);
    RUN(energy_is_sum_over_cells);
    RUN(local_topology_update_matches_full_rebuild);
    RUN(local_topology_update_after_t2_matches_full_rebuild);
    RUN(local_topology_update_2_threads_matches_full_rebuild);
    RUN(local_topology_update_after_t2_2_threads_matches_full_rebuild);
    RUN(edges_numbered_by_share);
    RUN(t2_of_the_last_cells_compacts_the_edge_ids);
    RUN(zero_length_edge_forces_finite);
    RUN(edge_geometry_same_bits_every_simd_level);
    TESTS_DONE();
}
