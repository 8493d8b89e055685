#include "t1.h"

#include <stdlib.h>

t1_ws_t *t1_ws_alloc(int V)
{
    t1_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->V = V;
    w->stamp = calloc((size_t)V, sizeof(unsigned));
    w->mark = calloc((size_t)V, sizeof(unsigned));
    w->changed = malloc(sizeof(int) * T1_CHANGED_ROOM(V));
    w->cand = malloc(sizeof(int) * (3 * (size_t)V / 2 + 1));   /* E = 3V/2 edges */
    w->visit = malloc(sizeof(int) * ((size_t)V + 1));
    w->threads = 1;
    if (!w->stamp || !w->mark || !w->changed || !w->cand || !w->visit) {
        free(w->stamp);
        free(w->mark);
        free(w->changed);
        free(w->cand);
        free(w->visit);
        free(w);
        return NULL;
    }
    return w;
}

void t1_ws_free(t1_ws_t *w)
{
    if (!w) return;
    free(w->stamp);
    free(w->mark);
    free(w->changed);
    free(w->cand);
    free(w->visit);
    free(w);
}

double t1_cell_energy(const mesh_t *m, const mech_params_t *p, int c)
{
    double a, per;
    mesh_cell_area_perimeter(m, c, &a, &per);
    return mech_cell_energy(p, a, per);
}

static double four_cell_energy(const mesh_t *m, const mech_params_t *p, const mesh_t1_cells_t *t)
{
    return t1_cell_energy(m, p, t->c_lose_a) + t1_cell_energy(m, p, t->c_lose_b) +
           t1_cell_energy(m, p, t->c_gain_a) + t1_cell_energy(m, p, t->c_gain_b);
}

/* Try the T1 on edge a-b if it is shorter than the threshold; 1 if flipped. */
static int try_edge(t1_ws_t *w, mesh_t *m, const mech_params_t *p, int a, int b, double th2,
                    double new_len)
{
    double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
    box_min_image(&m->box, &dx, &dy);
    if (!(dx * dx + dy * dy < th2)) return 0;
    mesh_t1_cells_t t;
    if (mesh_t1_cells(m, a, b, &t) != 0) {
        w->refused_topology++;
        return 0;
    }
    double e0 = four_cell_energy(m, p, &t);
    mesh_t1_undo_t u;
    mesh_t1_flip(m, a, b, new_len, &u);
    double e1 = four_cell_energy(m, p, &t);
    if (e1 < e0) {
        w->stamp[a] = w->stamp[b] = w->pass;
        mesh_t1_cells_list(&t, w->changed + w->nchanged);
        w->nchanged += 4;
        return 1;
    }
    mesh_t1_undo(m, &u);
    w->refused_energy++;
    return 0;
}

static unsigned next_pass(t1_ws_t *w)
{
    w->nchanged = 0;
    if (++w->pass == 0) {  /* wrapped around: forget old stamps */
        for (int v = 0; v < w->V; v++) w->stamp[v] = w->mark[v] = 0;
        w->pass = 1;
    }
    return w->pass;
}

/* The full scan's visit of vertex a: its neighbours b > a by increasing
 * index (so the order does not depend on where a's CCW list starts, which
 * differs after a restart), stopping at the first flip.  1 if flipped. */
static int visit_vertex(t1_ws_t *w, mesh_t *m, const mech_params_t *p, int a, double th2,
                        double new_len)
{
    int nb[3] = {m->vn[3 * a], m->vn[3 * a + 1], m->vn[3 * a + 2]};
    for (int i = 1; i < 3; i++)
        for (int j = i; j > 0 && nb[j] < nb[j - 1]; j--) {
            int tmp = nb[j];
            nb[j] = nb[j - 1];
            nb[j - 1] = tmp;
        }
    for (int k = 0; k < 3; k++) {
        int b = nb[k];
        if (b < a || w->stamp[b] == w->pass) continue;
        if (try_edge(w, m, p, a, b, th2, new_len)) return 1;
    }
    return 0;
}

/* The lower ends of the edges lo..hi-1 that are now shorter than the
 * threshold (th2 its square), into out[lo], out[lo + 1], ...; *at = lo and
 * *n = how many.  Only the edges whose length el in the geometry before
 * the move was below bound can be, so the rest (el >= bound) are skipped;
 * a NaN el is not, and its edge is tested too.  The length now is tested
 * exactly as try_edge tests it.  The workspace's edges run from the lower
 * vertex index to the higher. */
PAR_KERNEL static void short_edges(int lo, int hi, const double *restrict el, const int *restrict eu,
                        const int *restrict ev, const double *restrict x,
                        const double *restrict y, box_t b, double bound, double th2,
                        int *restrict out, int *at, int *n)
{
    int k = lo;
    for (int e = lo; e < hi; e++) {
        if (el[e] >= bound) continue;
        int u = eu[e], v = ev[e];
        double dx = x[v] - x[u], dy = y[v] - y[u];
        box_min_image(&b, &dx, &dy);
        if (dx * dx + dy * dy < th2) out[k++] = u;
    }
    *at = lo;
    *n = k - lo;
}

static int int_ascending(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

/* Mark the lower end of every edge that is now short.  The full scan
 * tries nothing at an unmarked vertex: until a pass's flips reach them,
 * an edge's two vertices keep their places and the edge its cells (a
 * refused flip is undone bit for bit), and the edges a flip reaches have
 * a vertex that flipped, which the pass tries no more.  So visiting only
 * the marked vertices, in vertex order, gives the same flips and the same
 * refused tries.  Each thread scans its share of the edges (the tables
 * and the vertices its own kernels wrote: a serial scan, or a serial test
 * of every candidate's length, would pull the other core's half of them
 * across every step), listing the short edges from the start of its
 * range; t1_pass_scanned then sets the marks serially. */
void t1_scan_clear(t1_ws_t *w)
{
    for (int t = 0; t < w->threads; t++) w->ncand[t] = 0;  /* a smaller team leaves some unset */
}

void t1_scan_team(t1_ws_t *w, const mesh_t *m, const mech_ws_t *mw, double threshold,
                  double slack)
{
    int nth = w->threads;
    PAR_STAGE(nth, mw->E, lo, hi,
              short_edges(lo, hi, mw->el, mw->eu, mw->ev, m->x, m->y, m->box, threshold + slack,
                          threshold * threshold, w->cand, w->cand_lo + par_thread(),
                          w->ncand + par_thread()));
}

int t1_pass_scanned(t1_ws_t *w, mesh_t *m, const mech_params_t *p, double threshold,
                    double new_len)
{
    double th2 = threshold * threshold;
    unsigned pass = next_pass(w);
    int nth = w->threads, *cand = w->cand, *ncand = w->ncand, *cand_lo = w->cand_lo;
    /* the marked vertices, each once, in the list visit[] */
    int nvisit = 0, *visit = w->visit;
    for (int t = 0; t < nth; t++)
        for (int i = 0; i < ncand[t]; i++) {
            int a = cand[cand_lo[t] + i];
            if (w->mark[a] != pass) {
                w->mark[a] = pass;
                visit[nvisit++] = a;
            }
        }
    if (nvisit == 0) return 0;
    int flips = 0;
    /* in ascending vertex order: the list sorted when it is short (nearly
     * every step), else a scan of the marks (a floppy tissue, a start) */
    if (nvisit <= m->V / 16) {
        qsort(visit, (size_t)nvisit, sizeof *visit, int_ascending);
        for (int i = 0; i < nvisit; i++)
            if (w->stamp[visit[i]] != pass) flips += visit_vertex(w, m, p, visit[i], th2, new_len);
    } else {
        for (int a = 0; a < m->V; a++)
            if (w->mark[a] == pass && w->stamp[a] != pass)
                flips += visit_vertex(w, m, p, a, th2, new_len);
    }
    w->flips += flips;
    return flips;
}

int t1_pass_near(t1_ws_t *w, mesh_t *m, const mech_ws_t *mw, const mech_params_t *p,
                 double threshold, double slack, double new_len)
{
    int nth = w->threads;
    t1_scan_clear(w);
    PAR_REGION(nth, t1_scan_team(w, m, mw, threshold, slack));
    return t1_pass_scanned(w, m, p, threshold, new_len);
}

int t1_pass(t1_ws_t *w, mesh_t *m, const mech_params_t *p, double threshold, double new_len)
{
    double th2 = threshold * threshold;
    int flips = 0;
    unsigned pass = next_pass(w);
    for (int a = 0; a < m->V; a++)
        if (w->stamp[a] != pass) flips += visit_vertex(w, m, p, a, th2, new_len);
    w->flips += flips;
    return flips;
}
