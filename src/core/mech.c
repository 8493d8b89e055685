#include "mech.h"

#include <math.h>
#include <stdlib.h>

mech_ws_t *mech_ws_alloc(int N, int V)
{
    mech_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    size_t ns = (size_t)N * MESH_KMAX, ne = 3 * (size_t)V / 2 + 1;
    w->N = N;
    w->V = V;
    w->threads = 1;
    w->simd = simd_best();
    w->area = malloc(sizeof(double) * (size_t)N);
    w->perim = malloc(sizeof(double) * (size_t)N);
    w->nb = malloc(sizeof(int) * ns);
    w->sidx = malloc(sizeof(int) * ns);
    w->ssg = malloc(sizeof(double) * ns);
    w->eu = malloc(sizeof(int) * ne);
    w->ev = malloc(sizeof(int) * ne);
    w->ecl = malloc(sizeof(int) * ne);
    w->ecr = malloc(sizeof(int) * ne);
    w->ex = malloc(sizeof(double) * ne);
    w->ey = malloc(sizeof(double) * ne);
    w->el = malloc(sizeof(double) * ne);
    w->ei = malloc(sizeof(double) * ne);
    w->fe = malloc(sizeof(double) * 4 * ne);
    w->te = malloc(sizeof(double) * 3 * ne);
    w->hm = malloc(sizeof(double) * 3 * (size_t)N);
    w->tp = malloc(sizeof(double) * (size_t)N);
    w->vedge = malloc(sizeof(int) * 3 * (size_t)V);
    w->ejl = malloc(sizeof(int) * ne);
    w->eperm = malloc(sizeof(int) * ne);
    w->etmp = malloc(sizeof(int) * ne);
    w->vst = calloc((size_t)V, sizeof(unsigned));
    w->est = calloc(ne, sizeof(unsigned));
    w->cst = calloc((size_t)N, sizeof(unsigned));
    w->wl = malloc(sizeof(int) * (size_t)V);
    w->xl = malloc(sizeof(int) * (size_t)V);
    w->fl = malloc(sizeof(int) * ne);
    w->cl = malloc(sizeof(int) * (size_t)N);
    if (!w->area || !w->perim || !w->nb || !w->sidx || !w->ssg || !w->eu || !w->ev || !w->ecl ||
        !w->ecr || !w->ex || !w->ey || !w->el || !w->ei || !w->fe || !w->te || !w->hm ||
        !w->tp || !w->vedge || !w->ejl || !w->eperm || !w->etmp || !w->vst || !w->est ||
        !w->cst || !w->wl || !w->xl || !w->fl || !w->cl) {
        mech_ws_free(w);
        return NULL;
    }
    return w;
}

void mech_ws_free(mech_ws_t *w)
{
    if (!w) return;
    free(w->area);
    free(w->perim);
    free(w->nb);
    free(w->sidx);
    free(w->ssg);
    free(w->eu);
    free(w->ev);
    free(w->ecl);
    free(w->ecr);
    free(w->ex);
    free(w->ey);
    free(w->el);
    free(w->ei);
    free(w->fe);
    free(w->te);
    free(w->hm);
    free(w->tp);
    free(w->vedge);
    free(w->ejl);
    free(w->eperm);
    free(w->etmp);
    free(w->vst);
    free(w->est);
    free(w->cst);
    free(w->wl);
    free(w->xl);
    free(w->fl);
    free(w->cl);
    free(w);
}

static void number_edges_by_share(const mesh_t *m, mech_ws_t *w);

void mech_update_topology(const mesh_t *m, mech_ws_t *w)
{
    const int K = MESH_KMAX;
    for (int c = 0; c < m->N; c++) {
        const int *l = m->cv + (size_t)c * K;
        int n = m->nv[c];
        for (int j = 0; j < n; j++) {
            int v = l[j], nx = l[j + 1 < n ? j + 1 : 0], across = -1;
            for (int k = 0; k < 3; k++)
                if (m->vn[3 * v + k] == nx) across = m->vc[3 * v + (k + 2) % 3];
            w->nb[(size_t)c * K + j] = across;
        }
    }
    /* Each undirected edge once, first numbered in the order of the cell
     * lists (renumbered by thread share below when threads > 1): created at
     * the slot where it runs from the lower vertex index to the higher, its
     * reverse slot found by vertex pair (two cells of a small box may share
     * more than one edge). */
    int E = 0;
    for (int v = 0; v < 3 * m->V; v++) w->vedge[v] = -1;
    for (int c = 0; c < m->N; c++) {
        const int *l = m->cv + (size_t)c * K;
        int n = m->nv[c];
        for (int j = 0; j < n; j++) {
            int u = l[j], v = l[j + 1 < n ? j + 1 : 0];
            if (u > v) continue;
            int d = w->nb[(size_t)c * K + j];
            w->eu[E] = u;
            w->ev[E] = v;
            w->ecl[E] = c;
            w->ecr[E] = c;  /* stays so only in a broken mesh (mesh_check): no reads out of range */
            w->ejl[E] = j;
            w->sidx[(size_t)c * K + j] = E;
            w->ssg[(size_t)c * K + j] = 1.0;
            if (d >= 0) {
                const int *ld = m->cv + (size_t)d * K;
                int nd = m->nv[d];
                for (int k = 0; k < nd; k++)
                    if (ld[k] == v && ld[k + 1 < nd ? k + 1 : 0] == u) {
                        w->ecr[E] = d;
                        w->sidx[(size_t)d * K + k] = E;
                        w->ssg[(size_t)d * K + k] = -1.0;
                    }
            }
            /* a vertex's edges in the order they were numbered */
            for (int end = 0; end < 2; end++) {
                int *ve = w->vedge + 3 * (end ? v : u);
                int k = ve[0] < 0 ? 0 : ve[1] < 0 ? 1 : 2;
                ve[k] = 2 * E + end;
            }
            E++;
        }
    }
    w->E = E;
    number_edges_by_share(m, w);
    w->topology_ready = 1;
}

/* Where the full rebuild creates edge e: its canonical rank. */
static int edge_key(const mech_ws_t *w, int e) { return w->ecl[e] * MESH_KMAX + w->ejl[e]; }

/* Add entry o (2e + end) to vertex v's first free one; -1 if none is free. */
static int vedge_add(int *ve, int o)
{
    for (int k = 0; k < 3; k++)
        if (ve[k] < 0) {
            ve[k] = o;
            return 0;
        }
    return -1;
}

/* The edge of cell c's slot u -> v among u's entries, or -1. */
static int slot_edge(const mech_ws_t *w, int c, int u, int v)
{
    const int *ve = w->vedge + 3 * u;
    for (int k = 0; k < 3; k++) {
        if (ve[k] < 0) continue;
        int e = ve[k] >> 1;
        if (u < v ? (w->eu[e] == u && w->ev[e] == v && w->ecl[e] == c)
                  : (w->eu[e] == v && w->ev[e] == u && w->ecr[e] == c))
            return e;
    }
    return -1;
}

/* Vertex v's entries in canonical order (ascending edge_key); -1 if one
 * is missing. */
static int vedge_sort(mech_ws_t *w, int v)
{
    int *ve = w->vedge + 3 * v;
    for (int k = 0; k < 3; k++)
        if (ve[k] < 0) return -1;
    for (int i = 1; i < 3; i++)
        for (int j = i; j > 0 && edge_key(w, ve[j] >> 1) < edge_key(w, ve[j - 1] >> 1); j--) {
            int t = ve[j];
            ve[j] = ve[j - 1];
            ve[j - 1] = t;
        }
    return 0;
}

static unsigned next_tag(mech_ws_t *w)
{
    if (++w->tag == 0) {  /* wrapped around: forget old stamps */
        for (int v = 0; v < w->V; v++) w->vst[v] = 0;
        for (int e = 0; e < 3 * w->V / 2 + 1; e++) w->est[e] = 0;
        for (int c = 0; c < w->N; c++) w->cst[c] = 0;
        w->tag = 1;
    }
    return w->tag;
}

/* Edge g renamed f (f free): the slots and vertex entries that name it. */
static void edge_move(const mesh_t *m, mech_ws_t *w, int g, int f)
{
    const int K = MESH_KMAX;
    w->eu[f] = w->eu[g];
    w->ev[f] = w->ev[g];
    w->ecl[f] = w->ecl[g];
    w->ecr[f] = w->ecr[g];
    w->ejl[f] = w->ejl[g];
    w->sidx[(size_t)w->ecl[g] * K + w->ejl[g]] = f;
    int d = w->ecr[g];
    for (int k = 0; k < m->nv[d]; k++)
        if (w->sidx[(size_t)d * K + k] == g && w->ssg[(size_t)d * K + k] < 0.0)
            w->sidx[(size_t)d * K + k] = f;
    for (int end = 0; end < 2; end++) {
        int *ve = w->vedge + 3 * (end ? w->ev[g] : w->eu[g]);
        for (int k = 0; k < 3; k++)
            if (ve[k] == 2 * g + end) ve[k] = 2 * f + end;
    }
}

/* The state of one local update: its stamp and the lengths of the
 * workspace's scratch lists (mech.h): W = wl[0..nw) the vertices of the
 * changed cells, then wl[nw..nw+nd) the vertices T2s removed; X = xl[0..nx)
 * the vertices outside that lost an edge; fl[0..nf) the freed edge ids, of
 * which the first `used` are taken again; cl[0..nc) the cells to re-slot. */
typedef struct {
    unsigned tag;
    int nw, nd, nx, nf, used, nc;
} local_t;

/* W: every vertex of the changed cells.  All whose neighbours or cells
 * changed are among them, and the edges that changed are theirs, except
 * the edges of the vertices a T2 removed (local_free_edges finds those). */
static int local_collect(const mesh_t *m, mech_ws_t *w, const int *cells, int ncells, local_t *L)
{
    for (int i = 0; i < ncells; i++) {
        int c = cells[i];
        if (m->nv[c] == 0) continue;  /* extruded: its vertices are its neighbours' */
        if (m->nv[c] < 3) return -1;
        for (int j = 0; j < m->nv[c]; j++) {
            int v = m->cv[(size_t)c * MESH_KMAX + j];
            if (w->vst[v] != L->tag) {
                w->vst[v] = L->tag;
                w->wl[L->nw++] = v;
            }
        }
    }
    return 0;
}

/* Free the old edges of W (ids to reuse), and the entries that name them
 * at their far ends outside W (the vertices X).  A far end that a T2
 * removed (vn = -1) had all its neighbours in W or removed too, so it is
 * met here: it joins the list after W and its edges are freed as well. */
static int local_free_edges(const mesh_t *m, mech_ws_t *w, local_t *L)
{
    for (int i = 0; i < L->nw + L->nd; i++) {
        int *ve = w->vedge + 3 * w->wl[i];
        for (int k = 0; k < 3; k++) {
            int o = ve[k];
            if (o < 0) return -1;
            ve[k] = -1;
            int e = o >> 1;
            if (w->est[e] == L->tag) continue;
            w->est[e] = L->tag;
            w->fl[L->nf++] = e;
            int far = (o & 1) ? w->eu[e] : w->ev[e];
            if (w->vst[far] == L->tag) continue;
            if (m->vn[3 * far] < 0) {  /* removed by a T2 */
                w->vst[far] = L->tag;
                w->wl[L->nw + L->nd++] = far;
                continue;
            }
            int *vf = w->vedge + 3 * far;
            if (vf[0] >= 0 && vf[1] >= 0 && vf[2] >= 0) w->xl[L->nx++] = far;
            for (int q = 0; q < 3; q++)
                if (vf[q] >= 0 && vf[q] >> 1 == e) vf[q] = -1;
        }
    }
    return 0;
}

/* The new edges of W, from the vertex view, under the freed ids. */
static int local_make_edges(const mesh_t *m, mech_ws_t *w, local_t *L)
{
    for (int i = 0; i < L->nw; i++) {
        int u = w->wl[i];
        for (int k = 0; k < 3; k++) {
            int x = m->vn[3 * u + k];
            if (x < 0) return -1;
            if (w->vst[x] == L->tag && x < u) continue;  /* made from x */
            if (L->used == L->nf) return -1;
            int e = w->fl[L->used++];
            /* the cell after u->x in the vertex view runs u -> x */
            int left = m->vc[3 * u + k], right = m->vc[3 * u + (k + 2) % 3];
            w->eu[e] = u < x ? u : x;
            w->ev[e] = u < x ? x : u;
            w->ecl[e] = u < x ? left : right;
            w->ecr[e] = u < x ? right : left;
            w->ejl[e] = -1;
            if (vedge_add(w->vedge + 3 * u, 2 * e + (u > x)) != 0 ||
                vedge_add(w->vedge + 3 * x, 2 * e + (x > u)) != 0)
                return -1;
        }
    }
    /* a T1 keeps the number of edges; a T2 removes two vertices and three
     * edges */
    return 2 * (L->nf - L->used) == 3 * L->nd ? 0 : -1;
}

/* The slots of every cell at a vertex of W that touch W. */
static int local_slots(const mesh_t *m, mech_ws_t *w, local_t *L)
{
    const int K = MESH_KMAX;
    for (int i = 0; i < L->nw; i++)
        for (int k = 0; k < 3; k++) {
            int c = m->vc[3 * w->wl[i] + k];
            if (w->cst[c] != L->tag) {
                w->cst[c] = L->tag;
                w->cl[L->nc++] = c;
            }
        }
    for (int i = 0; i < L->nc; i++) {
        int c = w->cl[i], n = m->nv[c];
        const int *l = m->cv + (size_t)c * K;
        for (int j = 0; j < n; j++) {
            int u = l[j], v = l[j + 1 < n ? j + 1 : 0];
            if (w->vst[u] != L->tag && w->vst[v] != L->tag) continue;
            int e = slot_edge(w, c, u, v);
            if (e < 0) return -1;
            w->sidx[(size_t)c * K + j] = e;
            w->ssg[(size_t)c * K + j] = u < v ? 1.0 : -1.0;
            w->nb[(size_t)c * K + j] = u < v ? w->ecr[e] : w->ecl[e];
            if (u < v) w->ejl[e] = j;
        }
    }
    for (int i = 0; i < L->used; i++)
        if (w->ejl[w->fl[i]] < 0) return -1;
    return 0;
}

/* Ids left free (the T2s' edges): the edges numbered last move into those
 * below the new count, so that 0..E-1 stay the edges (numbering is free,
 * see mech_update_topology). */
static void local_compact(const mesh_t *m, mech_ws_t *w, const local_t *L)
{
    int E = w->E - (L->nf - L->used), g = w->E;
    for (int i = L->used; i < L->nf; i++) w->ejl[w->fl[i]] = -2;
    for (int i = L->used; i < L->nf; i++) {
        int f = w->fl[i];
        if (f >= E) continue;
        do g--; while (w->ejl[g] == -2);  /* the highest id still in use */
        edge_move(m, w, g, f);
    }
    w->E = E;
}

/* The local update proper; -1 where the change was not T1s and T2s. */
static int update_local(const mesh_t *m, mech_ws_t *w, const int *cells, int ncells)
{
    local_t L = {next_tag(w), 0, 0, 0, 0, 0, 0};
    if (local_collect(m, w, cells, ncells, &L) != 0 || local_free_edges(m, w, &L) != 0 ||
        local_make_edges(m, w, &L) != 0 || local_slots(m, w, &L) != 0)
        return -1;
    for (int i = 0; i < L.nw; i++)
        if (vedge_sort(w, w->wl[i]) != 0) return -1;
    for (int i = 0; i < L.nx; i++)
        if (vedge_sort(w, w->xl[i]) != 0) return -1;
    local_compact(m, w, &L);
    return 0;
}

int mech_update_topology_local(const mesh_t *m, mech_ws_t *w, const int *cells, int ncells)
{
    if (w->topology_ready && update_local(m, w, cells, ncells) == 0) return 0;
    mech_update_topology(m, w);
    w->local_fallbacks++;
    return 1;
}

/* The cuts of the edges' shares for the edge stages (PAR_STAGE_AT): the
 * ones mech_update_topology numbered the edges by, if it did so for this
 * thread count; NULL (equal shares) otherwise. */
static const int *edge_cuts(const mech_ws_t *w)
{
    return w->threads > 1 && w->esplit_n == w->threads ? w->esplit : NULL;
}

/* The kernels below loop over a range [lo, hi) of edges, cells or
 * vertices (par.h), take scalars by value and arrays as restrict
 * pointers, so that each is one tight loop. */

/* Edges' minimum-image vectors, lengths and inverse lengths.  One body,
 * compiled once for each vector level (simd.h) by the kernels below.  Its
 * branches (the minimum image's shifts, the zero length) become selects
 * and the loop vectorises only because the build assumes no floating-point
 * traps (-fno-trapping-math, Makefile), which nothing here reads; the
 * sqrt and the division, which take most of the loop's time on one lane,
 * then run four or eight at a time. */
#ifdef __GNUC__
#define MECH_BODY static inline __attribute__((always_inline))
#else
#define MECH_BODY static inline
#endif
#define EDGES_GEOMETRY_PARAMS int lo, int hi, box_t b, const double *restrict x, \
    const double *restrict y, const int *restrict eu, const int *restrict ev, \
    double *restrict ex, double *restrict ey, double *restrict el, double *restrict ei
#define EDGES_GEOMETRY_ARGS lo, hi, b, x, y, eu, ev, ex, ey, el, ei
MECH_BODY void edges_geometry_body(EDGES_GEOMETRY_PARAMS)
{
    for (int e = lo; e < hi; e++) {
        int u = eu[e], v = ev[e];
        double dx = x[v] - x[u], dy = y[v] - y[u];
        box_min_image(&b, &dx, &dy);
        double len = sqrt(dx * dx + dy * dy);
        ex[e] = dx;
        ey[e] = dy;
        el[e] = len;
        /* an edge of zero length (its two vertices coincide, which a
         * floppy tissue, P0 beyond the rigidity transition, reaches: no T1
         * lowers its zero energy) has no direction: its tension pulls
         * neither end, instead of inf * 0 = NaN */
        ei[e] = len > 0.0 ? 1.0 / len : 0.0;
    }
}
typedef void edges_geometry_fn(EDGES_GEOMETRY_PARAMS);
PAR_KERNEL static void edges_geometry_base(EDGES_GEOMETRY_PARAMS)
{
    edges_geometry_body(EDGES_GEOMETRY_ARGS);
}
#if SIMD_X86
PAR_KERNEL SIMD_TARGET_AVX2 static void edges_geometry_avx2(EDGES_GEOMETRY_PARAMS)
{
    edges_geometry_body(EDGES_GEOMETRY_ARGS);
}
PAR_KERNEL SIMD_TARGET_AVX512 static void edges_geometry_avx512(EDGES_GEOMETRY_PARAMS)
{
    edges_geometry_body(EDGES_GEOMETRY_ARGS);
}
#endif

/* The edge geometry kernel of a vector level; a level the processor does
 * not run (or SIMD_AUTO) takes the widest it does, so that no caller can
 * reach an illegal instruction. */
static edges_geometry_fn *edges_geometry_at(simd_level_t level)
{
    level = simd_effective(level);
#if SIMD_X86
    if (level == SIMD_AVX512) return edges_geometry_avx512;
    if (level == SIMD_AVX2) return edges_geometry_avx2;
#endif
    return edges_geometry_base;
}

mech_kernel_id_t mech_edges_geometry_kernel(simd_level_t level)
{
    return (mech_kernel_id_t)edges_geometry_at(level);
}

/* Cells' areas and perimeters from their edges: the shoelace on positions
 * relative to the first vertex, each edge taken in the cell's direction
 * (the reverse one negated, which is exact).  Extruded cells: zero. */
PAR_KERNEL static void cells_area_perim(int lo, int hi, const int *restrict nv, const int *restrict sidx,
                             const double *restrict ssg, const double *restrict ex,
                             const double *restrict ey, const double *restrict el,
                             double *restrict area, double *restrict perim)
{
    for (int c = lo; c < hi; c++) {
        const int *si = sidx + (size_t)c * MESH_KMAX;
        const double *sg = ssg + (size_t)c * MESH_KMAX;
        int n = nv[c];
        double px = 0.0, py = 0.0, a2 = 0.0, per = 0.0;
        for (int j = 0; j < n; j++) {
            int e = si[j];
            double dx = sg[j] * ex[e], dy = sg[j] * ey[e];
            a2 += px * dy - py * dx;
            px += dx;
            py += dy;
            per += el[e];
        }
        area[c] = 0.5 * a2;
        perim[c] = per;
    }
}

/* Whether a cell that is not extruded (perimeter not zero, which a NaN
 * is not) has no positive area; branch-free, so that it vectorises. */
PAR_KERNEL static int cells_any_inverted(int lo, int hi, const double *restrict area,
                              const double *restrict perim)
{
    double n = 0.0;
    for (int c = lo; c < hi; c++) n += !(perim[c] == 0.0) & !(area[c] > 0.0) ? 1.0 : 0.0;
    return n > 0.0;
}

void mech_geometry_team(const mesh_t *m, mech_ws_t *w, int *flag)
{
    const box_t b = m->box;
    const double *x = m->x, *y = m->y;
    const int *eu = w->eu, *ev = w->ev, *nv = m->nv, *sidx = w->sidx;
    const double *ssg = w->ssg;
    double *ex = w->ex, *ey = w->ey, *el = w->el, *ei = w->ei;
    double *area = w->area, *perim = w->perim;
    int nth = w->threads, N = m->N, E = w->E;
    const int *esplit = edge_cuts(w);
    edges_geometry_fn *edges_geometry = edges_geometry_at(w->simd);
    /* the check in each thread's own share: a serial pass would pull the
     * other core's half of the areas across every step */
    PAR_STAGE_AT(nth, E, esplit, lo, hi, edges_geometry(lo, hi, b, x, y, eu, ev, ex, ey, el, ei));
    PAR_SYNC(nth);
    PAR_STAGE(nth, N, lo, hi, cells_area_perim(lo, hi, nv, sidx, ssg, ex, ey, el, area, perim);
              flag[par_thread()] = cells_any_inverted(lo, hi, area, perim));
}

int mech_geometry_inverted(const mesh_t *m, const mech_ws_t *w, const int *flag)
{
    if (!par_any_flag(flag, w->threads)) return -1;
    for (int c = 0; c < m->N; c++)
        if (m->nv[c] > 0 && !(w->area[c] > 0.0)) return c;
    return -1;
}

int mech_geometry(const mesh_t *m, mech_ws_t *w)
{
    if (!w->topology_ready) mech_update_topology(m, w);
    int nth = w->threads, flag[PAR_MAX_THREADS];
    for (int t = 0; t < nth; t++) flag[t] = 0;  /* a smaller team leaves some unset */
    PAR_REGION(nth, mech_geometry_team(m, w, flag));
    return mech_geometry_inverted(m, w, flag);
}

double mech_energy(const mech_ws_t *w, const mech_params_t *p)
{
    double e = 0.0;
    for (int c = 0; c < w->N; c++) {
        if (w->perim[c] == 0.0) continue;  /* extruded */
        e += mech_cell_energy(p, w->area[c], w->perim[c]);
    }
    return e;
}

/* Cells' coefficients: half of M_c = Ka (A - A0) I + alpha Q_c (Qxx NULL:
 * no active stress), and tp_c = Kp (P - P0) = dE_c/dP. */
PAR_KERNEL static void cells_coefficients(int lo, int hi, const double *restrict area,
                               const double *restrict perim, mech_params_t p, double alpha,
                               const double *restrict Qxx, const double *restrict Qxy,
                               double *restrict hm, double *restrict tp)
{
    for (int c = lo; c < hi; c++) {
        double pa = p.Ka * (area[c] - p.A0), mxx = pa, myy = pa, mxy = 0.0;
        if (Qxx) {
            mxx += alpha * Qxx[c];
            myy -= alpha * Qxx[c];
            mxy = alpha * Qxy[c];
        }
        hm[3 * c] = 0.5 * mxx;
        hm[3 * c + 1] = 0.5 * mxy;
        hm[3 * c + 2] = 0.5 * myy;
        tp[c] = p.Kp * (perim[c] - p.P0);
    }
}

/* Edges' forces on their two ends (mech.h), if fe, and their tension
 * tensors T e (x) e / |e|, if te. */
PAR_KERNEL static void edges_force_stress(int lo, int hi, const int *restrict ecl, const int *restrict ecr,
                               const double *restrict ex, const double *restrict ey,
                               const double *restrict ei, const double *restrict hm,
                               const double *restrict tp, double *restrict fe,
                               double *restrict te)
{
    for (int e = lo; e < hi; e++) {
        int c = ecl[e], d = ecr[e];
        double dx = ex[e], dy = ey[e];
        /* T_e / |e|, T_e = Kp (P_c - P0) + Kp (P_d - P0) (Eq. 7) */
        double s = (tp[c] + tp[d]) * ei[e];
        if (fe) {
            /* 1/2 (M_c - M_d) R e, R (x, y) = (y, -x) */
            double hxx = hm[3 * c] - hm[3 * d], hxy = hm[3 * c + 1] - hm[3 * d + 1];
            double hyy = hm[3 * c + 2] - hm[3 * d + 2];
            double ax = hxx * dy - hxy * dx, ay = hxy * dy - hyy * dx;
            double tx = s * dx, ty = s * dy;
            fe[4 * e] = tx - ax;
            fe[4 * e + 1] = ty - ay;
            fe[4 * e + 2] = -tx - ax;
            fe[4 * e + 3] = -ty - ay;
        }
        if (te) {
            te[3 * e] = s * dx * dx;
            te[3 * e + 1] = s * dx * dy;
            te[3 * e + 2] = s * dy * dy;
        }
    }
}

/* Vertices' forces: their edges' contributions in canonical order
 * (ascending edge_key, the order in which vedge lists them; mech.h). */
PAR_KERNEL static void vertices_force(int lo, int hi, const int *restrict vedge, const double *restrict fe,
                           double *restrict fx, double *restrict fy, double *restrict f2max)
{
    double big = 0.0;
    for (int v = lo; v < hi; v++) {
        int o0 = vedge[3 * v], o1 = vedge[3 * v + 1], o2 = vedge[3 * v + 2];
        if (o0 < 0) {  /* a vertex freed by a T2 */
            fx[v] = fy[v] = 0.0;
            continue;
        }
        double gx = fe[2 * o0] + fe[2 * o1] + fe[2 * o2];
        double gy = fe[2 * o0 + 1] + fe[2 * o1 + 1] + fe[2 * o2 + 1];
        fx[v] = gx;
        fy[v] = gy;
        double f2 = gx * gx + gy * gy;
        if (f2 > big) big = f2;
    }
    *f2max = big;
}

/* Cells' elastic stress (Eq. 6) from their edges' tension tensors. */
PAR_KERNEL static void cells_stress(int lo, int hi, const int *restrict nv, const int *restrict sidx,
                         const double *restrict area, const double *restrict te, double Ka,
                         double A0, double *restrict sxx, double *restrict sxy,
                         double *restrict syy)
{
    for (int c = lo; c < hi; c++) {
        int n = nv[c];
        if (n == 0) {
            sxx[c] = sxy[c] = syy[c] = 0.0;
            continue;
        }
        const int *si = sidx + (size_t)c * MESH_KMAX;
        double axx = 0.0, axy = 0.0, ayy = 0.0;
        for (int j = 0; j < n; j++) {
            const double *t = te + 3 * si[j];
            axx += t[0];
            axy += t[1];
            ayy += t[2];
        }
        double pa = Ka * (area[c] - A0), h = 0.5 / area[c];
        sxx[c] = pa + h * axx;
        sxy[c] = h * axy;
        syy[c] = pa + h * ayy;
    }
}

void mech_force_stress_team(const mesh_t *m, mech_ws_t *w, const mech_params_t *p, double alpha,
                            const double *Qxx, const double *Qxy, double *fx, double *fy,
                            double *sxx, double *sxy, double *syy)
{
    int nth = w->threads, N = m->N, E = w->E, V = m->V;
    const int *esplit = edge_cuts(w);
    const mech_params_t pp = *p;
    const double *area = w->area, *perim = w->perim;
    const double *qx = Qxx && Qxy && alpha != 0.0 ? Qxx : NULL, *qy = qx ? Qxy : NULL;
    double *hm = w->hm, *tp = w->tp;
    const int *ecl = w->ecl, *ecr = w->ecr, *vedge = w->vedge, *nv = m->nv, *sidx = w->sidx;
    const double *ex = w->ex, *ey = w->ey, *ei = w->ei;
    double *fe = fx ? w->fe : NULL, *te = sxx ? w->te : NULL, *f2part = w->f2part;
    /* the vertices' forces and the cells' stresses read different outputs
     * of the edge loop, so they need no sync between them */
    PAR_STAGE(nth, N, lo, hi, cells_coefficients(lo, hi, area, perim, pp, alpha, qx, qy, hm, tp));
    PAR_SYNC(nth);
    PAR_STAGE_AT(nth, E, esplit, lo, hi, edges_force_stress(lo, hi, ecl, ecr, ex, ey, ei, hm, tp, fe, te));
    PAR_SYNC(nth);
    if (fx) PAR_STAGE(nth, V, lo, hi, vertices_force(lo, hi, vedge, fe, fx, fy, f2part + par_thread()));
    if (sxx) PAR_STAGE(nth, N, lo, hi, cells_stress(lo, hi, nv, sidx, area, te, pp.Ka, pp.A0, sxx, sxy, syy));
}

void mech_force_stress_clear(mech_ws_t *w)
{
    for (int t = 0; t < w->threads; t++) w->f2part[t] = 0.0;  /* a smaller team leaves some unset */
}

double mech_force_stress_f2max(const mech_ws_t *w)
{
    double big = 0.0;
    for (int t = 0; t < w->threads; t++)
        if (w->f2part[t] > big) big = w->f2part[t];
    return big;
}

void mech_force_stress(const mesh_t *m, mech_ws_t *w, const mech_params_t *p, double alpha,
                       const double *Qxx, const double *Qxy, double *fx, double *fy,
                       double *sxx, double *sxy, double *syy)
{
    int nth = w->threads;
    mech_force_stress_clear(w);
    PAR_REGION(nth, mech_force_stress_team(m, w, p, alpha, Qxx, Qxy, fx, fy, sxx, sxy, syy));
    if (fx) w->f2max = mech_force_stress_f2max(w);
}

void mech_forces(const mesh_t *m, mech_ws_t *w, const mech_params_t *p, double alpha,
                 const double *Qxx, const double *Qxy, double *fx, double *fy)
{
    mech_force_stress(m, w, p, alpha, Qxx, Qxy, fx, fy, NULL, NULL, NULL);
}

void mech_elastic_stress(const mesh_t *m, mech_ws_t *w, const mech_params_t *p,
                         double *sxx, double *sxy, double *syy)
{
    mech_force_stress(m, w, p, 0.0, NULL, NULL, NULL, NULL, sxx, sxy, syy);
}

double mech_mean_tension(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p)
{
    /* each edge once, at the slot that creates it, in canonical order
     * (mech_update_topology) */
    double sum = 0.0;
    for (int c = 0; c < m->N; c++)
        for (int j = 0; j < m->nv[c]; j++) {
            if (!(w->ssg[(size_t)c * MESH_KMAX + j] > 0.0)) continue;
            int e = w->sidx[(size_t)c * MESH_KMAX + j], cl = w->ecl[e], d = w->ecr[e];
            sum += p->Kp * (w->perim[cl] + w->perim[d] - 2.0 * p->P0);
        }
    return w->E ? sum / (double)w->E : 0.0;
}

void mech_shape_tensor(const mech_ws_t *w, int c, int nsides, double *Sxx, double *Sxy)
{
    const int *si = w->sidx + (size_t)c * MESH_KMAX;
    double axx = 0.0, axy = 0.0, ayy = 0.0;
    for (int j = 0; j < nsides; j++) {
        int e = si[j];
        double s = w->ei[e], dx = w->ex[e], dy = w->ey[e];
        axx += s * dx * dx;
        axy += s * dx * dy;
        ayy += s * dy * dy;
    }
    double ip = 1.0 / w->perim[c];
    /* traceless: (axx + ayy) = P, so Sxx = (axx - ayy) / (2P) */
    *Sxx = 0.5 * (axx - ayy) * ip;
    *Sxy = axy * ip;
}

/* Apply the renumbering eperm (old id -> new) to an edge array. */
static void permute_edges(const mech_ws_t *w, int *a)
{
    for (int e = 0; e < w->E; e++) w->etmp[w->eperm[e]] = a[e];
    for (int e = 0; e < w->E; e++) a[e] = w->etmp[e];
}

/* Where an edge's step work falls among nth shares (par_owner): the
 * share of the cell that creates it (ecl), and within that 0 if it reads a
 * vertex or cell of a lower share, 2 if of a higher one, else 1. */
static int edge_share_key(const mesh_t *m, const mech_ws_t *w, int e, int nth)
{
    int t = par_owner(m->N, nth, w->ecl[e]), lo = 0, hi = 0;
    int ref[3] = {par_owner(m->N, nth, w->ecr[e]), par_owner(m->V, nth, w->eu[e]),
                  par_owner(m->V, nth, w->ev[e])};
    for (int k = 0; k < 3; k++) {
        lo |= ref[k] < t;
        hi |= ref[k] > t;
    }
    return 3 * t + (lo ? 0 : hi ? 2 : 1);
}

/* With threads > 1, renumber the edges share by share (esplit), each
 * share's edges that touch a lower share first and those that touch a
 * higher one last.  A thread then writes, and the next reads across, a
 * few packed cache lines of each edge array where the shares meet instead
 * of lines strewn through the other share's range: on the 2-core VM a line
 * one core wrote costs the other about 120 ns.  The results do not depend
 * on the numbering (see mech.h).  Local updates keep the numbering and the
 * cuts of the last full rebuild: a T1's edges keep their ids, a T2 moves
 * the three last-numbered edges into its holes, which may lie in another
 * share, and the last share shrinks; only the speed drifts, until the next
 * full rebuild. */
static void number_edges_by_share(const mesh_t *m, mech_ws_t *w)
{
    int nth = w->threads, E = w->E;
    w->esplit_n = 0;
    if (nth <= 1) return;
    int count[3 * PAR_MAX_THREADS];
    for (int k = 0; k < 3 * nth; k++) count[k] = 0;
    for (int e = 0; e < E; e++) count[edge_share_key(m, w, e, nth)]++;
    /* stable counting sort: class starts, then each edge's new id */
    int at = 0;
    for (int k = 0; k < 3 * nth; k++) {
        int n = count[k];
        count[k] = at;
        at += n;
        if (k % 3 == 0) w->esplit[k / 3] = count[k];
    }
    w->esplit[nth] = E;
    w->esplit_n = nth;
    for (int e = 0; e < E; e++) w->eperm[e] = count[edge_share_key(m, w, e, nth)]++;
    permute_edges(w, w->eu);
    permute_edges(w, w->ev);
    permute_edges(w, w->ecl);
    permute_edges(w, w->ecr);
    permute_edges(w, w->ejl);
    for (int c = 0; c < m->N; c++)
        for (int j = 0; j < m->nv[c]; j++) {
            int *q = w->sidx + (size_t)c * MESH_KMAX + j;
            *q = w->eperm[*q];
        }
    for (int v = 0; v < 3 * m->V; v++)
        if (w->vedge[v] >= 0) w->vedge[v] = 2 * w->eperm[w->vedge[v] >> 1] + (w->vedge[v] & 1);
}
