/* test_mesh_simple.c - the simple-polygon test of mesh_simple.h against
 * polygons whose answer is known by construction. */
#include "mesh_simple.h"
#include "testlib.h"
#include "voronoi.h"

#include <stdlib.h>

/* A mesh of one cell with the n given corners, in a box much larger. */
static mesh_t *polygon(int n, const double *xy)
{
    mesh_t *m = mesh_alloc(1, n);
    m->box = box_make(100.0, 100.0, 0.0);
    for (int j = 0; j < n; j++) {
        m->x[j] = 50.0 + xy[2 * j];
        m->y[j] = 50.0 + xy[2 * j + 1];
        m->cv[j] = j;
    }
    m->nv[0] = n;
    return m;
}

static void known_polygons(void)
{
    const double square[] = {0, 0, 1, 0, 1, 1, 0, 1};
    const double bowtie[] = {0, 0, 1, 1, 1, 0, 0, 1};            /* edges 0-1 and 2-3 cross */
    const double concave[] = {0, 0, 2, 0, 2, 2, 1, 0.5, 0, 2};    /* an arrow: simple */
    const double hex_twist[] = {0, 0, 1, 0, 1.5, 0.8, 0.2, -0.3, 0.5, 1.5, -0.5, 0.8};
    const double touching[] = {0, 0, 2, 0, 1, 1, 2, 2, 0, 2, 1, 0}; /* vertex 5 on edge 0-1 */
    const double tri[] = {0, 0, 1, 0, 0, 1};
    struct { const double *xy; int n, simple; const char *name; } cases[] = {
        {square, 4, 1, "square"},      {bowtie, 4, 0, "bow-tie"},
        {concave, 5, 1, "concave"},    {hex_twist, 6, 0, "twisted hexagon"},
        {touching, 6, 0, "touching"},  {tri, 3, 1, "triangle"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        mesh_t *m = polygon(cases[i].n, cases[i].xy);
        CHECK(mesh_cell_is_simple(m, 0) == cases[i].simple, "%s: got %d", cases[i].name,
              mesh_cell_is_simple(m, 0));
        int first;
        CHECK(mesh_count_twisted(m, &first) == !cases[i].simple && first == (cases[i].simple ? -1 : 0),
              "%s: count", cases[i].name);
        mesh_free(m);
    }
    /* across the periodic boundary: the square shifted onto the box corner */
    mesh_t *m = polygon(4, square);
    for (int j = 0; j < 4; j++) {
        m->x[j] = m->x[j] - 50.5 + (m->x[j] < 50.5 ? 100.0 : 0.0);
        m->y[j] = m->y[j] - 50.5 + (m->y[j] < 50.5 ? 100.0 : 0.0);
    }
    CHECK(mesh_cell_is_simple(m, 0) == 1, "wrapped square");
    mesh_free(m);
}

static void voronoi_tissue_is_simple(void)
{
    char err[256];
    mesh_t *m = voronoi_random_lloyd(100, 3, 0, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    int first;
    CHECK(mesh_count_twisted(m, &first) == 0, "Voronoi cell %d twisted", first);
    mesh_free(m);
}

int main(void)
{
    RUN(known_polygons);
    RUN(voronoi_tissue_is_simple);
    TESTS_DONE();
}
