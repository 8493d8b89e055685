/* test_cellvel.c - the cell centroid velocity (cellvel.h) against
 * independent routes: a central finite difference of mesh_cell_centroid
 * along random vertex velocities (error O(eps^2)), a rigid motion (exact),
 * and across the periodic and Lees-Edwards boundaries. */
#include "cellvel.h"
#include "testlib.h"
#include "voronoi.h"

#include <stdlib.h>

/* (R(r + eps u) - R(r - eps u)) / (2 eps) for cell c, minimum image */
static void fd_velocity(const mesh_t *m0, mesh_t *w, int c, const double *ux, const double *uy,
                        double eps, double *vx, double *vy)
{
    double xp, yp, xm, ym;
    mesh_copy(w, m0);
    for (int v = 0; v < m0->V; v++) {
        w->x[v] = m0->x[v] + eps * ux[v];
        w->y[v] = m0->y[v] + eps * uy[v];
        box_wrap(&w->box, &w->x[v], &w->y[v]);
    }
    mesh_cell_centroid(w, c, &xp, &yp);
    for (int v = 0; v < m0->V; v++) {
        w->x[v] = m0->x[v] - eps * ux[v];
        w->y[v] = m0->y[v] - eps * uy[v];
        box_wrap(&w->box, &w->x[v], &w->y[v]);
    }
    mesh_cell_centroid(w, c, &xm, &ym);
    double dx = xp - xm, dy = yp - ym;
    box_min_image(&w->box, &dx, &dy);
    *vx = dx / (2 * eps);
    *vy = dy / (2 * eps);
}

/* random vertex velocities of size ~1 on a random tissue (sheared when
 * gamma != 0, so that cells cross the Lees-Edwards edge) */
static void check_tissue(double gamma)
{
    char err[256];
    mesh_t *m = voronoi_random(60, 7, err, sizeof err);
    CHECK(m != NULL, "%s", err);
    if (!m) return;
    if (gamma != 0.0) box_shear_affine(&m->box, gamma, m->x, m->y, m->V);
    mesh_t *w = mesh_alloc(m->N, m->V);
    double *ux = malloc(sizeof(double) * (size_t)m->V), *uy = malloc(sizeof(double) * (size_t)m->V);
    double *vx = malloc(sizeof(double) * (size_t)m->N), *vy = malloc(sizeof(double) * (size_t)m->N);
    srand(11);
    for (int v = 0; v < m->V; v++) {
        ux[v] = 2.0 * rand() / RAND_MAX - 1.0;
        uy[v] = 2.0 * rand() / RAND_MAX - 1.0;
    }
    cellvel_all(m, ux, uy, 0.5, vx, vy);
    double worst = 0.0;
    for (int c = 0; c < m->N; c++) {
        double ax, ay, fx, fy;
        cellvel_centroid(m, c, ux, uy, &ax, &ay);
        CHECK(ax * 0.5 == vx[c] && ay * 0.5 == vy[c], "cell %d: cellvel_all scales by 0.5", c);
        fd_velocity(m, w, c, ux, uy, 1e-5, &fx, &fy);
        double d = fmax(fabs(ax - fx), fabs(ay - fy));
        if (d > worst) worst = d;
    }
    CHECK(worst < 1e-8, "gamma %g: largest difference to the finite difference %g", gamma, worst);
    /* a rigid motion moves every centroid with it */
    for (int v = 0; v < m->V; v++) {
        ux[v] = 0.3;
        uy[v] = -1.7;
    }
    cellvel_all(m, ux, uy, 1.0, vx, vy);
    for (int c = 0; c < m->N; c++) {
        CHECK_CLOSE(vx[c], 0.3, 1e-12);
        CHECK_CLOSE(vy[c], -1.7, 1e-12);
    }
    free(ux);
    free(uy);
    free(vx);
    free(vy);
    mesh_free(w);
    mesh_free(m);
}

static void finite_difference_torus(void) { check_tissue(0.0); }
static void finite_difference_lees_edwards(void) { check_tissue(0.37); }

/* a square of side 2 whose right side moves right at speed 1: the area
 * grows at rate 2, the centroid moves at 1/2 (closed form) */
static void closed_form_square(void)
{
    /* a single-cell view: the square (0,0) (2,0) (2,2) (0,2), CCW */
    double x[4] = {0, 2, 2, 0}, y[4] = {0, 0, 2, 2}, ux[4] = {0, 1, 1, 0}, uy[4] = {0};
    int cv[MESH_KMAX], nv = 4;
    for (int j = 0; j < MESH_KMAX; j++) cv[j] = j < 4 ? j : -1;
    mesh_t sq = {0};
    sq.N = 1;
    sq.V = 4;
    sq.box = box_make(10.0, 10.0, 0.0);
    sq.x = x;
    sq.y = y;
    sq.cv = cv;
    sq.nv = &nv;
    double vx, vy;
    cellvel_centroid(&sq, 0, ux, uy, &vx, &vy);
    CHECK_CLOSE(vx, 0.5, 1e-15);
    CHECK_CLOSE(vy, 0.0, 1e-15);
    nv = 0;  /* extruded */
    cellvel_centroid(&sq, 0, ux, uy, &vx, &vy);
    CHECK(isnan(vx) && isnan(vy), "an extruded cell has no velocity");
}

int main(void)
{
    RUN(finite_difference_torus);
    RUN(finite_difference_lees_edwards);
    RUN(closed_form_square);
    TESTS_DONE();
}
