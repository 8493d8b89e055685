#include "t1.h"

#include <stdlib.h>

t1_ws_t *t1_ws_alloc(int V)
{
    t1_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->V = V;
    w->stamp = calloc((size_t)V, sizeof(unsigned));
    if (!w->stamp) {
        free(w);
        return NULL;
    }
    return w;
}

void t1_ws_free(t1_ws_t *w)
{
    if (!w) return;
    free(w->stamp);
    free(w);
}

double t1_cell_energy(const mesh_t *m, const mech_params_t *p, int c)
{
    double a, per;
    mesh_cell_area_perimeter(m, c, &a, &per);
    double da = a - p->A0, dp = per - p->P0;
    return 0.5 * (p->Ka * da * da + p->Kp * dp * dp);
}

static double four_cell_energy(const mesh_t *m, const mech_params_t *p, const mesh_t1_cells_t *t)
{
    return t1_cell_energy(m, p, t->c_lose_a) + t1_cell_energy(m, p, t->c_lose_b) +
           t1_cell_energy(m, p, t->c_gain_a) + t1_cell_energy(m, p, t->c_gain_b);
}

int t1_pass(t1_ws_t *w, mesh_t *m, const mech_params_t *p, double threshold, double new_len)
{
    double th2 = threshold * threshold;
    int flips = 0;
    unsigned pass = ++w->pass;
    if (pass == 0) {  /* wrapped around: forget old stamps */
        for (int v = 0; v < w->V; v++) w->stamp[v] = 0;
        pass = w->pass = 1;
    }
    for (int a = 0; a < m->V; a++) {
        if (w->stamp[a] == pass) continue;
        /* neighbours in increasing index, so the order does not depend on
         * where a's CCW list happens to start (it differs after a restart) */
        int nb[3] = {m->vn[3 * a], m->vn[3 * a + 1], m->vn[3 * a + 2]};
        for (int i = 1; i < 3; i++)
            for (int j = i; j > 0 && nb[j] < nb[j - 1]; j--) {
                int tmp = nb[j];
                nb[j] = nb[j - 1];
                nb[j - 1] = tmp;
            }
        for (int k = 0; k < 3; k++) {
            int b = nb[k];
            if (b < a || w->stamp[b] == pass) continue;
            double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
            box_min_image(&m->box, &dx, &dy);
            if (dx * dx + dy * dy >= th2) continue;
            mesh_t1_cells_t t;
            if (mesh_t1_cells(m, a, b, &t) != 0) {
                w->refused_topology++;
                continue;
            }
            double e0 = four_cell_energy(m, p, &t);
            mesh_t1_undo_t u;
            mesh_t1_flip(m, a, b, new_len, &u);
            double e1 = four_cell_energy(m, p, &t);
            if (e1 < e0) {
                w->stamp[a] = w->stamp[b] = pass;
                flips++;
                break;  /* a's neighbour list has changed */
            }
            mesh_t1_undo(m, &u);
            w->refused_energy++;
        }
    }
    w->flips += flips;
    return flips;
}
