/* Mesh, box and Voronoi invariants; the T1 flip as a topological move. */
#include "testlib.h"
#include "topocmp.h"

#include "mesh.h"
#include "voronoi.h"

#include <stdlib.h>

static char err[256];

static void random_tissue_is_valid(void)
{
    int sizes[] = {20, 21, 50, 1000};
    for (int i = 0; i < 4; i++) {
        int N = sizes[i];
        mesh_t *m = voronoi_random(N, 7, err, sizeof err);
        CHECK(m != NULL, "N=%d: %s", N, err);
        if (!m) continue;
        CHECK(m->V == 2 * N, "N=%d: V=%d", N, m->V);
        int rc = mesh_check(m, 1e-9, err, sizeof err);
        CHECK(rc == 0, "N=%d: %s", N, err);
        int sides = 0;
        for (int c = 0; c < N; c++) sides += m->nv[c];
        CHECK(sides == 6 * N, "N=%d: mean number of sides %g, a torus needs 6", N,
              (double)sides / N);
        mesh_free(m);
    }
}

/* voronoi_random's numbering for two threads (voronoi.h): in each half of
 * the cells, those that share a vertex with the other half come where the
 * halves meet, and the vertices are numbered in the order the cells first
 * name them. */
static void random_tissue_halves_meet(void)
{
    int sizes[] = {21, 1000, 4000, 1000}, lloyd[] = {0, 0, 0, 3};
    for (int i = 0; i < 4; i++) {
        int N = sizes[i], H = (N + 1) / 2;
        mesh_t *m = voronoi_random_lloyd(N, 1, lloyd[i], err, sizeof err);
        CHECK(m != NULL, "N=%d: %s", N, err);
        if (!m) continue;
        CHECK(mesh_check(m, 1e-9, err, sizeof err) == 0, "N=%d: %s", N, err);
        /* a cell touches the other half if one of its vertices' cells is there */
        int first = N, last = -1, count = 0;
        for (int c = 0; c < N; c++) {
            int touches = 0;
            for (int j = 0; j < m->nv[c]; j++) {
                int v = m->cv[(size_t)c * MESH_KMAX + j];
                for (int k = 0; k < 3; k++) touches |= (m->vc[3 * v + k] >= H) != (c >= H);
            }
            if (!touches) continue;
            count++;
            if (c < first) first = c;
            last = c;
        }
        CHECK(count > 0 && last - first + 1 == count && first < H && last >= H,
              "N=%d: %d cells touch the other half, from %d to %d (halves at %d)", N, count,
              first, last, H);
        int next = 0, order_ok = 1;
        for (int c = 0; c < N && order_ok; c++)
            for (int j = 0; j < m->nv[c]; j++) {
                int v = m->cv[(size_t)c * MESH_KMAX + j];
                if (v > next) order_ok = 0;
                if (v == next) next++;
            }
        CHECK(order_ok && next == m->V, "N=%d: vertices not numbered by the cells", N);
        mesh_free(m);
    }
}

static void tiny_box_fails_cleanly(void)
{
    /* two or three cells: some edge exceeds half the box; an error, no crash */
    int fails = 0;
    for (unsigned long s = 1; s <= 5; s++) {
        mesh_t *m = voronoi_random(2, s, err, sizeof err);
        if (!m) fails++;
        CHECK(!m || mesh_check(m, 1e-9, err, sizeof err) == 0, "returned an invalid mesh");
        mesh_free(m);
    }
    CHECK(fails > 0 && strstr(err, "too small") != NULL, "N=2 gave no clear error: %s", err);
}

static void seeds_differ(void)
{
    mesh_t *a = voronoi_random(100, 1, err, sizeof err);
    mesh_t *b = voronoi_random(100, 1, err, sizeof err);
    mesh_t *c = voronoi_random(100, 2, err, sizeof err);
    CHECK(a && b && c, "%s", err);
    if (!a || !b || !c) return;
    CHECK(memcmp(a->x, b->x, sizeof(double) * 200) == 0, "same seed, different vertices");
    CHECK(memcmp(a->cv, b->cv, sizeof(int) * 100 * MESH_KMAX) == 0, "same seed, different cells");
    CHECK(memcmp(a->x, c->x, sizeof(double) * 200) != 0, "another seed, same tissue");
    mesh_free(a);
    mesh_free(b);
    mesh_free(c);
}

static void hexagonal_tissue_is_regular(void)
{
    mesh_t *m = voronoi_hexagonal(6, 4, 1.0, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    CHECK(mesh_check(m, 1e-12, err, sizeof err) == 0, "%s", err);
    double P_hex = sqrt(8.0 * sqrt(3.0));
    for (int c = 0; c < m->N; c++) {
        double a, p;
        mesh_cell_area_perimeter(m, c, &a, &p);
        CHECK(m->nv[c] == 6, "cell %d has %d sides", c, m->nv[c]);
        CHECK_CLOSE(a, 1.0, 1e-12);
        CHECK_CLOSE(p, P_hex, 1e-12);
        /* two edges along x */
        int horizontal = 0;
        for (int j = 0; j < 6; j++) {
            int u = m->cv[c * MESH_KMAX + j], v = m->cv[c * MESH_KMAX + (j + 1) % 6];
            double dx = m->x[v] - m->x[u], dy = m->y[v] - m->y[u];
            box_min_image(&m->box, &dx, &dy);
            if (fabs(dy) < 1e-12) horizontal++;
        }
        CHECK(horizontal == 2, "cell %d has %d edges along x", c, horizontal);
    }
    mesh_free(m);
}

static void affine_lees_edwards_shear_keeps_invariants(void)
{
    mesh_t *m = voronoi_random(200, 3, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    double *a0 = malloc(sizeof(double) * 200), p;
    for (int c = 0; c < 200; c++) mesh_cell_area_perimeter(m, c, &a0[c], &p);
    /* strain up to 3 in steps, crossing the gamma*Ly = Lx periodicity */
    for (int s = 0; s < 30; s++) {
        box_shear_affine(&m->box, 0.1, m->x, m->y, m->V);
        int rc = mesh_check(m, 1e-9, err, sizeof err);
        CHECK(rc == 0, "after strain %g: %s", m->box.gamma, err);
        if (rc) break;
    }
    CHECK_CLOSE(m->box.gamma, 3.0, 1e-12);
    double worst = 0;
    for (int c = 0; c < 200; c++) {
        double a;
        mesh_cell_area_perimeter(m, c, &a, &p);
        if (fabs(a - a0[c]) > worst) worst = fabs(a - a0[c]);
    }
    CHECK(worst < 1e-9, "simple shear changed a cell area by %g", worst);
    free(a0);
    mesh_free(m);
}

/* shear then un-shear: the edge vectors come back to the originals */
static void shear_is_affine_on_edges(void)
{
    mesh_t *m = voronoi_random(100, 5, err, sizeof err);
    if (!m) return;
    int u = m->cv[0], v = m->cv[1];
    double dx0 = m->x[v] - m->x[u], dy0 = m->y[v] - m->y[u];
    box_min_image(&m->box, &dx0, &dy0);
    box_shear_affine(&m->box, 0.37, m->x, m->y, m->V);
    double dx = m->x[v] - m->x[u], dy = m->y[v] - m->y[u];
    box_min_image(&m->box, &dx, &dy);
    CHECK_CLOSE(dx, dx0 + 0.37 * dy0, 1e-12);
    CHECK_CLOSE(dy, dy0, 1e-12);
    mesh_free(m);
}

static void t1_flip_keeps_invariants_and_undoes(void)
{
    mesh_t *m = voronoi_random(300, 11, err, sizeof err);
    mesh_t *orig = mesh_alloc(300, 600);
    if (!m || !orig) return;
    mesh_copy(orig, m);
    int flips = 0, refused = 0;
    for (int a = 0; a < m->V && flips < 200; a += 3) {
        int b = m->vn[3 * a];
        mesh_t1_cells_t t;
        if (mesh_t1_cells(m, a, b, &t) != 0) { refused++; continue; }
        int n_lb = m->nv[t.c_lose_b], n_la = m->nv[t.c_lose_a];
        int n_gb = m->nv[t.c_gain_b], n_ga = m->nv[t.c_gain_a];
        mesh_t1_undo_t u;
        mesh_t *before = mesh_alloc(300, 600);
        mesh_copy(before, m);
        CHECK(mesh_t1_flip(m, a, b, 0.015, &u) == 0, "flip refused after being allowed");
        flips++;
        CHECK(m->nv[t.c_lose_b] == n_lb - 1 && m->nv[t.c_lose_a] == n_la - 1 &&
                  m->nv[t.c_gain_b] == n_gb + 1 && m->nv[t.c_gain_a] == n_ga + 1,
              "side counts did not move by one");
        /* the two cells that shared the edge no longer do; the others now do */
        CHECK(mesh_cell_slot(m, t.c_lose_b, b) < 0 && mesh_cell_slot(m, t.c_lose_a, a) < 0,
              "a losing cell kept its vertex");
        CHECK(mesh_cell_slot(m, t.c_gain_b, b) >= 0 && mesh_cell_slot(m, t.c_gain_a, a) >= 0,
              "a gaining cell did not get the new edge");
        double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
        box_min_image(&m->box, &dx, &dy);
        CHECK_CLOSE(sqrt(dx * dx + dy * dy), 0.015, 1e-9);
        /* topology is exactly what the cell lists imply */
        mesh_t *re = mesh_alloc(300, 600);
        mesh_copy(re, m);
        CHECK(mesh_build_vertex_view(re, err, sizeof err) == 0, "%s", err);
        for (int v = 0; v < m->V; v++) {
            int k0 = 0;
            while (k0 < 3 && re->vn[3 * v + k0] != m->vn[3 * v]) k0++;
            for (int k = 0; k < 3; k++)
                CHECK(k0 < 3 && re->vn[3 * v + (k0 + k) % 3] == m->vn[3 * v + k] &&
                          re->vc[3 * v + (k0 + k) % 3] == m->vc[3 * v + k],
                      "vertex %d: rebuilt vertex view differs", v);
        }
        mesh_free(re);
        if (flips % 2) {
            /* every other flip is taken back: bit-for-bit the old mesh */
            mesh_t1_undo(m, &u);
            CHECK(memcmp(m->x, before->x, sizeof(double) * 600) == 0 &&
                      memcmp(m->vn, before->vn, sizeof(int) * 1800) == 0 &&
                      memcmp(m->vc, before->vc, sizeof(int) * 1800) == 0 &&
                      memcmp(m->cv, before->cv, sizeof(int) * 300 * MESH_KMAX) == 0 &&
                      memcmp(m->nv, before->nv, sizeof(int) * 300) == 0,
                  "undo did not restore the mesh");
        }
        mesh_free(before);
        int rc = mesh_check(m, 1e-9, err, sizeof err);
        CHECK(rc == 0, "after %d flips: %s", flips, err);
        if (rc) break;
    }
    CHECK(flips >= 100, "only %d flips", flips);
    mesh_free(m);
    mesh_free(orig);
}

static void t1_refused_below_three_sides(void)
{
    /* find a cell, shrink it to a triangle by flipping its edges away, and
     * check the next flip that would make it a 2-gon is refused */
    mesh_t *m = voronoi_random(100, 4, err, sizeof err);
    if (!m) return;
    int c = 0, guard = 0;
    while (m->nv[c] > 3 && guard++ < 50) {
        int a = m->cv[c * MESH_KMAX], b = m->cv[c * MESH_KMAX + 1];
        mesh_t1_cells_t t;
        int rc = mesh_t1_cells(m, a, b, &t);
        if (rc != 0) break;
        CHECK(t.c_lose_a == c || t.c_lose_b == c, "edge of cell %d not shared by it", c);
        mesh_t1_flip(m, a, b, 0.015, NULL);
    }
    CHECK(m->nv[c] == 3, "could not shrink cell %d to a triangle (%d sides)", c, m->nv[c]);
    int a = m->cv[c * MESH_KMAX], b = m->cv[c * MESH_KMAX + 1];
    mesh_t1_cells_t t;
    CHECK(mesh_t1_cells(m, a, b, &t) == 1, "flip of a triangle's edge was allowed");
    CHECK(mesh_t1_flip(m, a, b, 0.015, NULL) == 1, "flip of a triangle's edge was performed");
    CHECK(m->nv[c] == 3, "refused flip changed the cell");
    CHECK(mesh_t1_cells(m, 0, 0, &t) == -1, "non-edge accepted");
    mesh_free(m);
}

static void t2_extrudes_a_triangle(void)
{
    mesh_t *m = voronoi_random(200, 6, err, sizeof err);
    if (!m) return;
    /* make a triangle by flipping edges of cell 0 away, as in the T1 test */
    int c = 0, guard = 0;
    while (m->nv[c] > 3 && guard++ < 50) {
        int a = m->cv[c * MESH_KMAX], b = m->cv[c * MESH_KMAX + 1];
        if (mesh_t1_flip(m, a, b, 0.015, NULL) != 0) break;
    }
    CHECK(m->nv[c] == 3, "no triangle (%d sides)", m->nv[c]);
    CHECK(mesh_t2_collapse(m, 1, NULL, err, sizeof err) == (m->nv[1] == 3 ? 0 : 1),
          "a non-triangle was extruded");
    int v[3] = {m->cv[0], m->cv[1], m->cv[2]}, sides = 0, nbr[3], nn[3];
    for (int j = 0; j < 3; j++) {
        for (int k = 0; k < 3; k++)
            if (m->vn[3 * v[j] + k] == v[(j + 1) % 3]) nbr[j] = m->vc[3 * v[j] + (k + 2) % 3];
        nn[j] = m->nv[nbr[j]];
    }
    for (int q = 0; q < m->N; q++) sides += m->nv[q];
    int alive = mesh_count_alive(m);
    int rc = mesh_t2_collapse(m, c, NULL, err, sizeof err);
    CHECK(rc == 0, "T2 refused or failed (%d): %s", rc, err);
    CHECK(m->nv[c] == 0 && m->cv[c * MESH_KMAX] == -1, "the cell is still there");
    CHECK(mesh_count_alive(m) == alive - 1, "alive %d -> %d", alive, mesh_count_alive(m));
    for (int j = 0; j < 3; j++)
        CHECK(m->nv[nbr[j]] == nn[j] - 1, "neighbour %d: %d -> %d sides", nbr[j], nn[j],
              m->nv[nbr[j]]);
    int sides2 = 0, dead = 0;
    for (int q = 0; q < m->N; q++) sides2 += m->nv[q];
    CHECK(sides2 == sides - 6, "side count %d -> %d", sides, sides2);
    for (int w = 0; w < m->V; w++) dead += m->vn[3 * w] == -1;
    CHECK(dead == 2, "%d dead vertices, expected 2", dead);
    CHECK(mesh_check(m, 1e-9, err, sizeof err) == 0, "after T2: %s", err);
    /* a mesh with an extruded cell survives the rebuild of the vertex view,
     * and the T2's own (local) update of the view is the rebuild's: each
     * vertex's CCW list the same up to where it starts (topocmp.h) */
    mesh_t *re = mesh_alloc(m->N, m->V);
    mesh_copy(re, m);
    CHECK(mesh_build_vertex_view(re, err, sizeof err) == 0 && mesh_check(re, 1e-9, err,
          sizeof err) == 0, "rebuilt: %s", err);
    mesh_t *scratch = mesh_alloc(m->N, m->V);
    int views_differ = mesh_views_differ(m, scratch);
    mesh_free(scratch);
    CHECK(views_differ == 0, "%d vertex views differ from the rebuild", views_differ);
    double cx, cy;
    mesh_cell_centroid(m, c, &cx, &cy);
    CHECK(isnan(cx) && isnan(cy), "an extruded cell has a centroid");
    mesh_free(re);
    mesh_free(m);
}

int main(void)
{
    RUN(random_tissue_is_valid);
    RUN(random_tissue_halves_meet);
    RUN(tiny_box_fails_cleanly);
    RUN(seeds_differ);
    RUN(hexagonal_tissue_is_regular);
    RUN(affine_lees_edwards_shear_keeps_invariants);
    RUN(shear_is_affine_on_edges);
    RUN(t1_flip_keeps_invariants_and_undoes);
    RUN(t1_refused_below_three_sides);
    RUN(t2_extrudes_a_triangle);
    TESTS_DONE();
}
