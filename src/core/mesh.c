#include "mesh.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

mesh_t *mesh_alloc(int N, int V)
{
    mesh_t *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    m->N = N;
    m->V = V;
    m->x = malloc(sizeof(double) * (size_t)V);
    m->y = malloc(sizeof(double) * (size_t)V);
    m->vn = malloc(sizeof(int) * 3 * (size_t)V);
    m->vc = malloc(sizeof(int) * 3 * (size_t)V);
    m->cv = malloc(sizeof(int) * MESH_KMAX * (size_t)N);
    m->nv = calloc((size_t)N, sizeof(int));
    if (!m->x || !m->y || !m->vn || !m->vc || !m->cv || !m->nv) {
        mesh_free(m);
        return NULL;
    }
    for (int i = 0; i < 3 * V; i++) m->vn[i] = m->vc[i] = -1;
    for (int i = 0; i < MESH_KMAX * N; i++) m->cv[i] = -1;
    m->box = box_make(1.0, 1.0, 0.0);
    return m;
}

void mesh_free(mesh_t *m)
{
    if (!m) return;
    free(m->x);
    free(m->y);
    free(m->vn);
    free(m->vc);
    free(m->cv);
    free(m->nv);
    free(m);
}

void mesh_copy(mesh_t *dst, const mesh_t *src)
{
    dst->box = src->box;
    memcpy(dst->x, src->x, sizeof(double) * (size_t)src->V);
    memcpy(dst->y, src->y, sizeof(double) * (size_t)src->V);
    memcpy(dst->vn, src->vn, sizeof(int) * 3 * (size_t)src->V);
    memcpy(dst->vc, src->vc, sizeof(int) * 3 * (size_t)src->V);
    memcpy(dst->cv, src->cv, sizeof(int) * MESH_KMAX * (size_t)src->N);
    memcpy(dst->nv, src->nv, sizeof(int) * (size_t)src->N);
}

int mesh_cell_slot(const mesh_t *m, int c, int v)
{
    const int *l = m->cv + (size_t)c * MESH_KMAX;
    for (int j = 0; j < m->nv[c]; j++)
        if (l[j] == v) return j;
    return -1;
}

/* Vertex v's view from its three incidences e[3q..3q+2] = (cell, the
 * vertex after v in it, the one before), the first at k = 0, chained CCW:
 * the cell after c is the one whose "next" is c's "prev".  0, or -1 with a
 * message when they do not close up around v. */
static int vertex_chain(mesh_t *m, int v, const int *e, char *err, int errlen)
{
    int cur = 0;
    for (int k = 0; k < 3; k++) {
        m->vc[3 * v + k] = e[3 * cur];
        m->vn[3 * v + k] = e[3 * cur + 1];
        int want = e[3 * cur + 2], nxt = -1;
        for (int q = 0; q < 3; q++)
            if (e[3 * q + 1] == want) nxt = q;
        if (nxt < 0) break;
        cur = nxt;
        if (k == 2 && cur == 0) return 0;
    }
    snprintf(err, (size_t)errlen, "vertex %d: its cells do not close up around it", v);
    return -1;
}

/* Vertex u's view made again from the lists of its three cells, as
 * mesh_build_vertex_view makes it: the incidences in ascending cell order
 * (so k = 0 is the lowest-numbered cell).  0, or -1 with a message. */
static int vertex_view_from_cells(mesh_t *m, int u, const int cells[3], char *err, int errlen)
{
    int c3[3] = {cells[0], cells[1], cells[2]}, e[9];
    for (int i = 1; i < 3; i++)
        for (int j = i; j > 0 && c3[j] < c3[j - 1]; j--) {
            int t = c3[j];
            c3[j] = c3[j - 1];
            c3[j - 1] = t;
        }
    for (int i = 0; i < 3; i++) {
        int c = c3[i], j = c < 0 || (i > 0 && c == c3[i - 1]) ? -1 : mesh_cell_slot(m, c, u);
        if (j < 0) {
            snprintf(err, (size_t)errlen, "vertex %d is not in three distinct cells", u);
            return -1;
        }
        const int *l = m->cv + (size_t)c * MESH_KMAX;
        int n = m->nv[c];
        e[3 * i] = c;
        e[3 * i + 1] = l[(j + 1) % n];
        e[3 * i + 2] = l[(j + n - 1) % n];
    }
    return vertex_chain(m, u, e, err, errlen);
}

int mesh_build_vertex_view(mesh_t *m, char *err, int errlen)
{
    /* Per vertex, collect (cell, next, prev) for each of its three cells,
     * then chain them: the cell after c (CCW around v) is the one whose
     * "next" is c's "prev". */
    int V = m->V;
    int *cnt = calloc((size_t)V, sizeof(int));
    int *inc = malloc(sizeof(int) * 9 * (size_t)V); /* cell, next, prev */
    int rc = 0;
    if (!cnt || !inc) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = -1;
        goto done;
    }
    for (int c = 0; c < m->N; c++) {
        const int *l = m->cv + (size_t)c * MESH_KMAX;
        int n = m->nv[c];
        if (n == 0) continue;  /* extruded (T2) */
        if (n < 3 || n > MESH_KMAX) {
            snprintf(err, (size_t)errlen, "cell %d has %d sides", c, n);
            rc = -1;
            goto done;
        }
        for (int j = 0; j < n; j++) {
            int v = l[j];
            if (v < 0 || v >= V) {
                snprintf(err, (size_t)errlen, "cell %d lists vertex %d, out of range", c, v);
                rc = -1;
                goto done;
            }
            if (cnt[v] == 3) {
                snprintf(err, (size_t)errlen, "vertex %d is in more than three cells", v);
                rc = -1;
                goto done;
            }
            int *e = inc + 9 * (size_t)v + 3 * cnt[v]++;
            e[0] = c;
            e[1] = l[(j + 1) % n];
            e[2] = l[(j + n - 1) % n];
        }
    }
    for (int v = 0; v < V; v++) {
        if (cnt[v] == 0) {  /* removed by a T2 */
            m->vn[3 * v] = m->vn[3 * v + 1] = m->vn[3 * v + 2] = -1;
            m->vc[3 * v] = m->vc[3 * v + 1] = m->vc[3 * v + 2] = -1;
            continue;
        }
        if (cnt[v] != 3) {
            snprintf(err, (size_t)errlen, "vertex %d is in %d cells, not 3", v, cnt[v]);
            rc = -1;
            goto done;
        }
        if (vertex_chain(m, v, inc + 9 * (size_t)v, err, errlen) != 0) {
            rc = -1;
            goto done;
        }
    }
done:
    free(cnt);
    free(inc);
    return rc;
}

void mesh_cell_area_perimeter(const mesh_t *m, int c, double *area, double *perim)
{
    const int *l = m->cv + (size_t)c * MESH_KMAX;
    int n = m->nv[c];
    double px = 0.0, py = 0.0, a2 = 0.0, per = 0.0;
    for (int j = 0; j < n; j++) {
        int u = l[j], v = l[(j + 1) % n];
        double dx = m->x[v] - m->x[u], dy = m->y[v] - m->y[u];
        box_min_image(&m->box, &dx, &dy);
        a2 += px * dy - py * dx;
        px += dx;
        py += dy;
        per += sqrt(dx * dx + dy * dy);
    }
    *area = 0.5 * a2;
    *perim = per;
}

int mesh_check(const mesh_t *m, double rel_tol, char *err, int errlen)
{
    int V = m->V;
    int *cnt = calloc((size_t)V, sizeof(int));
    if (!cnt) {
        snprintf(err, (size_t)errlen, "out of memory");
        return -1;
    }
    int rc = 0;
    double total = 0.0;
    for (int c = 0; c < m->N && rc == 0; c++) {
        const int *l = m->cv + (size_t)c * MESH_KMAX;
        int n = m->nv[c];
        if (n != 0 && (n < 3 || n > MESH_KMAX)) {
            snprintf(err, (size_t)errlen, "cell %d has %d sides", c, n);
            rc = -1;
            break;
        }
        for (int j = n; j < MESH_KMAX; j++)
            if (l[j] != -1) {
                snprintf(err, (size_t)errlen, "cell %d: padding slot %d is %d, not -1", c, j, l[j]);
                rc = -1;
            }
        for (int j = 0; j < n && rc == 0; j++) {
            int v = l[j], w = l[(j + 1) % n];
            cnt[v]++;
            for (int q = j + 1; q < n; q++)
                if (l[q] == v) {
                    snprintf(err, (size_t)errlen, "cell %d lists vertex %d twice", c, v);
                    rc = -1;
                }
            if (rc) break;
            /* vertex view: c is vc[3v+k] exactly where vn[3v+k] == w */
            int k, hits = 0;
            for (k = 0; k < 3; k++)
                if (m->vc[3 * v + k] == c && m->vn[3 * v + k] == w) hits++;
            if (hits != 1) {
                snprintf(err, (size_t)errlen,
                         "cell %d: edge %d->%d not matched by the vertex view", c, v, w);
                rc = -1;
                break;
            }
            /* the reverse edge w->v belongs to exactly one other cell:
             * the one before c around w, i.e. the cell whose next after w is v */
            hits = 0;
            for (k = 0; k < 3; k++)
                if (m->vn[3 * w + k] == v) hits++;
            if (hits != 1) {
                snprintf(err, (size_t)errlen, "edge %d-%d: vertex %d lists %d %d times",
                         v, w, w, v, hits);
                rc = -1;
                break;
            }
            /* each vertex's neighbour list must name it back */
            hits = 0;
            for (k = 0; k < 3; k++)
                if (m->vn[3 * v + k] == w) hits++;
            if (hits != 1) {
                snprintf(err, (size_t)errlen, "edge %d-%d appears %d times at %d", v, w, hits, v);
                rc = -1;
                break;
            }
        }
        if (rc) break;
        if (n == 0) continue;  /* extruded: no area */
        double a, per;
        mesh_cell_area_perimeter(m, c, &a, &per);
        if (!(a > 0.0)) {
            snprintf(err, (size_t)errlen, "cell %d has area %g (not CCW or inverted)", c, a);
            rc = -1;
            break;
        }
        total += a;
    }
    for (int v = 0; v < V && rc == 0; v++) {
        if (cnt[v] == 0 && m->vn[3 * v] == -1 && m->vn[3 * v + 1] == -1 &&
            m->vn[3 * v + 2] == -1)
            continue;  /* removed by a T2 */
        if (cnt[v] != 3) {
            snprintf(err, (size_t)errlen, "vertex %d is in %d cells, not 3", v, cnt[v]);
            rc = -1;
        }
        for (int k = 0; k < 3 && rc == 0; k++) {
            int w = m->vn[3 * v + k];
            if (w < 0 || w >= V || w == v) {
                snprintf(err, (size_t)errlen, "vertex %d has neighbour %d", v, w);
                rc = -1;
            }
        }
        for (int k = 0; k < 3 && rc == 0; k++)
            if (!isfinite(m->x[v]) || !isfinite(m->y[v]) || m->x[v] < 0 || m->y[v] < 0 ||
                m->x[v] >= m->box.Lx || m->y[v] >= m->box.Ly) {
                snprintf(err, (size_t)errlen, "vertex %d at (%g, %g) is outside the box", v,
                         m->x[v], m->y[v]);
                rc = -1;
            }
    }
    if (rc == 0) {
        double boxa = m->box.Lx * m->box.Ly;
        if (fabs(total - boxa) > rel_tol * boxa) {
            snprintf(err, (size_t)errlen, "cell areas sum to %.15g, box area %.15g", total, boxa);
            rc = -1;
        }
    }
    free(cnt);
    return rc;
}

static int slot_of(const int *three, int v)
{
    for (int k = 0; k < 3; k++)
        if (three[k] == v) return k;
    return -1;
}

/* Neighbour names around edge a-b, with a's list rotated so that b comes
 * first (see mesh_t1_flip for the picture). */
typedef struct {
    int n1, n2, m1, m2;
} t1_ring_t;

static int t1_ring(const mesh_t *m, int a, int b, mesh_t1_cells_t *t, t1_ring_t *r)
{
    int k = slot_of(m->vn + 3 * a, b), j = slot_of(m->vn + 3 * b, a);
    if (k < 0 || j < 0) return -1;
    r->n1 = m->vn[3 * a + (k + 1) % 3];
    r->n2 = m->vn[3 * a + (k + 2) % 3];
    r->m1 = m->vn[3 * b + (j + 1) % 3];
    r->m2 = m->vn[3 * b + (j + 2) % 3];
    t->a = a;
    t->b = b;
    t->c_lose_b = m->vc[3 * a + k];           /* left of a->b: ..n1, a, b, m2.. */
    t->c_gain_b = m->vc[3 * a + (k + 1) % 3]; /* behind a: ..n2, a, n1.. */
    t->c_lose_a = m->vc[3 * a + (k + 2) % 3]; /* right of a->b: ..m1, b, a, n2.. */
    t->c_gain_a = m->vc[3 * b + (j + 1) % 3]; /* beyond b: ..m2, b, m1.. */
    return 0;
}

int mesh_t1_cells(const mesh_t *m, int a, int b, mesh_t1_cells_t *t)
{
    t1_ring_t r;
    if (t1_ring(m, a, b, t, &r) != 0) return -1;
    int c[4] = {t->c_lose_b, t->c_lose_a, t->c_gain_b, t->c_gain_a};
    for (int i = 0; i < 4; i++)
        for (int q = i + 1; q < 4; q++)
            if (c[i] == c[q]) return 1;
    int v[6] = {a, b, r.n1, r.n2, r.m1, r.m2};
    for (int i = 0; i < 6; i++)
        for (int q = i + 1; q < 6; q++)
            if (v[i] == v[q]) return 1;
    if (m->nv[t->c_lose_a] <= 3 || m->nv[t->c_lose_b] <= 3) return 1;
    if (m->nv[t->c_gain_a] >= MESH_KMAX || m->nv[t->c_gain_b] >= MESH_KMAX) return 1;
    return 0;
}

static void cell_remove(mesh_t *m, int c, int v)
{
    int *l = m->cv + (size_t)c * MESH_KMAX;
    int j = mesh_cell_slot(m, c, v), n = m->nv[c];
    memmove(l + j, l + j + 1, sizeof(int) * (size_t)(n - j - 1));
    l[n - 1] = -1;
    m->nv[c] = n - 1;
}

/* Insert v into cell c just before vertex before. */
static void cell_insert_before(mesh_t *m, int c, int v, int before)
{
    int *l = m->cv + (size_t)c * MESH_KMAX;
    int j = mesh_cell_slot(m, c, before), n = m->nv[c];
    memmove(l + j + 1, l + j, sizeof(int) * (size_t)(n - j));
    l[j] = v;
    m->nv[c] = n + 1;
}

static void set3(int *dst, int p, int q, int r)
{
    dst[0] = p;
    dst[1] = q;
    dst[2] = r;
}

int mesh_t1_flip(mesh_t *m, int a, int b, double new_len, mesh_t1_undo_t *undo)
{
    /*          n1          m2                 n1     m2
     *            \  c0    /                    \ c0 /
     *       c1    a ---- b    d1     ->    c1    a     d1
     *            /  c2    \                      |
     *          n2          m1                    b
     *                                           / c2 \
     *                                         n2      m1
     * c0 = c_lose_b, c2 = c_lose_a, c1 = c_gain_b, d1 = c_gain_a. */
    mesh_t1_cells_t t;
    t1_ring_t r;
    int ok = mesh_t1_cells(m, a, b, &t);
    if (ok != 0) return ok;
    t1_ring(m, a, b, &t, &r);

    if (undo) {
        int vv[6] = {a, b, r.n1, r.n2, r.m1, r.m2};
        int cc[4] = {t.c_lose_b, t.c_lose_a, t.c_gain_b, t.c_gain_a};
        undo->nvert = 6;
        undo->ncell = 4;
        for (int i = 0; i < 6; i++) {
            undo->vert[i] = vv[i];
            memcpy(undo->vn[i], m->vn + 3 * vv[i], sizeof undo->vn[i]);
            memcpy(undo->vc[i], m->vc + 3 * vv[i], sizeof undo->vc[i]);
        }
        for (int i = 0; i < 4; i++) {
            undo->cell[i] = cc[i];
            undo->nv[i] = m->nv[cc[i]];
            memcpy(undo->cv[i], m->cv + (size_t)cc[i] * MESH_KMAX, sizeof undo->cv[i]);
        }
        undo->xa = m->x[a];
        undo->ya = m->y[a];
        undo->xb = m->x[b];
        undo->yb = m->y[b];
    }

    /* geometry: rotate the edge by +90 degrees about its midpoint */
    double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
    box_min_image(&m->box, &dx, &dy);
    double len = sqrt(dx * dx + dy * dy);
    double ux, uy;
    if (len > 0.0) {
        ux = dx / len;
        uy = dy / len;
    } else {
        ux = 1.0;
        uy = 0.0;
    }
    double mx = m->x[a] + 0.5 * dx, my = m->y[a] + 0.5 * dy;
    double h = 0.5 * new_len;
    m->x[a] = mx - uy * h;
    m->y[a] = my + ux * h;
    m->x[b] = mx + uy * h;
    m->y[b] = my - ux * h;
    box_wrap(&m->box, &m->x[a], &m->y[a]);
    box_wrap(&m->box, &m->x[b], &m->y[b]);

    /* vertex view */
    set3(m->vn + 3 * a, b, r.m2, r.n1);
    set3(m->vc + 3 * a, t.c_gain_a, t.c_lose_b, t.c_gain_b);
    set3(m->vn + 3 * b, a, r.n2, r.m1);
    set3(m->vc + 3 * b, t.c_gain_b, t.c_lose_a, t.c_gain_a);
    m->vn[3 * r.n2 + slot_of(m->vn + 3 * r.n2, a)] = b;
    m->vn[3 * r.m2 + slot_of(m->vn + 3 * r.m2, b)] = a;

    /* cell view */
    cell_remove(m, t.c_lose_b, b);
    cell_remove(m, t.c_lose_a, a);
    cell_insert_before(m, t.c_gain_b, b, a);
    cell_insert_before(m, t.c_gain_a, a, b);
    return 0;
}

void mesh_t1_undo(mesh_t *m, const mesh_t1_undo_t *u)
{
    for (int i = 0; i < u->nvert; i++) {
        memcpy(m->vn + 3 * u->vert[i], u->vn[i], sizeof u->vn[i]);
        memcpy(m->vc + 3 * u->vert[i], u->vc[i], sizeof u->vc[i]);
    }
    for (int i = 0; i < u->ncell; i++) {
        m->nv[u->cell[i]] = u->nv[i];
        memcpy(m->cv + (size_t)u->cell[i] * MESH_KMAX, u->cv[i], sizeof u->cv[i]);
    }
    int a = u->vert[0], b = u->vert[1];
    m->x[a] = u->xa;
    m->y[a] = u->ya;
    m->x[b] = u->xb;
    m->y[b] = u->yb;
}

void mesh_cell_centroid(const mesh_t *m, int c, double *cx, double *cy)
{
    const int *l = m->cv + (size_t)c * MESH_KMAX;
    int n = m->nv[c];
    if (n == 0) {  /* extruded cell: no position */
        *cx = *cy = NAN;
        return;
    }
    /* polygon centroid of the positions unwrapped relative to vertex 0 */
    double px = 0.0, py = 0.0, a2 = 0.0, sx = 0.0, sy = 0.0;
    for (int j = 0; j < n; j++) {
        int u = l[j], v = l[(j + 1) % n];
        double dx = m->x[v] - m->x[u], dy = m->y[v] - m->y[u];
        box_min_image(&m->box, &dx, &dy);
        double qx = px + dx, qy = py + dy, cr = px * qy - qx * py;
        a2 += cr;
        sx += (px + qx) * cr;
        sy += (py + qy) * cr;
        px = qx;
        py = qy;
    }
    double x = m->x[l[0]], y = m->y[l[0]];
    if (a2 != 0.0) {
        x += sx / (3.0 * a2);
        y += sy / (3.0 * a2);
    }
    box_wrap(&m->box, &x, &y);
    *cx = x;
    *cy = y;
}

int mesh_count_alive(const mesh_t *m)
{
    int n = 0;
    for (int c = 0; c < m->N; c++) n += m->nv[c] > 0;
    return n;
}

/* Replace vertex `from` by `to` in cell c and drop the repeat this makes. */
static void cell_merge_vertex(mesh_t *m, int c, int from, int to)
{
    int *l = m->cv + (size_t)c * MESH_KMAX;
    int n = m->nv[c], k = 0;
    for (int j = 0; j < n; j++)
        if (l[j] == from) l[j] = to;
    int out[MESH_KMAX];
    for (int j = 0; j < n; j++)
        if (l[j] != l[(j + n - 1) % n]) out[k++] = l[j];
    for (int j = 0; j < MESH_KMAX; j++) l[j] = j < k ? out[j] : -1;
    m->nv[c] = k;
}

int mesh_t2_collapse(mesh_t *m, int c, int *neighbours, char *err, int errlen)
{
    if (m->nv[c] != 3) return 1;
    int *l = m->cv + (size_t)c * MESH_KMAX;
    int v[3] = {l[0], l[1], l[2]}, nb[3];
    /* the cell across edge v[j] -> v[j+1] */
    for (int j = 0; j < 3; j++) {
        int a = v[j], b = v[(j + 1) % 3];
        nb[j] = -1;
        for (int k = 0; k < 3; k++)
            if (m->vn[3 * a + k] == b) nb[j] = m->vc[3 * a + (k + 2) % 3];
    }
    if (nb[0] < 0 || nb[0] == nb[1] || nb[1] == nb[2] || nb[0] == nb[2] || nb[0] == c ||
        nb[1] == c || nb[2] == c)
        return 1;
    for (int j = 0; j < 3; j++)
        if (m->nv[nb[j]] <= 3) return 1;  /* a neighbour would drop below three sides */
    double cx, cy;
    mesh_cell_centroid(m, c, &cx, &cy);
    for (int j = 0; j < 3; j++) {
        cell_merge_vertex(m, nb[j], v[1], v[0]);
        cell_merge_vertex(m, nb[j], v[2], v[0]);
    }
    for (int j = 0; j < MESH_KMAX; j++) l[j] = -1;
    m->nv[c] = 0;
    m->x[v[0]] = cx;
    m->y[v[0]] = cy;
    /* the dead vertices keep their last position, out of every cell */
    for (int j = 1; j < 3; j++)
        for (int k = 0; k < 3; k++) m->vn[3 * v[j] + k] = m->vc[3 * v[j] + k] = -1;
    /* Only the vertices of the three neighbours can have changed: v[0]
     * now lies in the three of them, and the others keep their cells (a
     * neighbour of v[1] or v[2] now points to v[0] instead).  So the view
     * is made again there alone, as the full rebuild would make it. */
    for (int j = 0; j < 3; j++) {
        const int *lj = m->cv + (size_t)nb[j] * MESH_KMAX;
        for (int q = 0; q < m->nv[nb[j]]; q++) {
            int u = lj[q], done = 0;
            for (int i = 0; i < j; i++) done |= mesh_cell_slot(m, nb[i], u) >= 0;
            if (done) continue;
            int cells[3] = {nb[0], nb[1], nb[2]};
            if (u != v[0])
                for (int k = 0; k < 3; k++) cells[k] = m->vc[3 * u + k];
            if (vertex_view_from_cells(m, u, cells, err, errlen) != 0) return -1;
        }
    }
    if (neighbours)
        for (int j = 0; j < 3; j++) neighbours[j] = nb[j];
    return 0;
}

int mesh_renumber_vertices_by_cells(mesh_t *m)
{
    int V = m->V, next = 0;
    int *perm = malloc(sizeof(int) * (size_t)V);     /* old -> new */
    int *iv = malloc(sizeof(int) * 6 * (size_t)V);   /* new vn, vc */
    double *xy = malloc(sizeof(double) * 2 * (size_t)V);
    if (!perm || !iv || !xy) {
        free(perm);
        free(iv);
        free(xy);
        return -1;
    }
    for (int v = 0; v < V; v++) perm[v] = -1;
    for (int c = 0; c < m->N; c++)
        for (int j = 0; j < m->nv[c]; j++) {
            int v = m->cv[(size_t)c * MESH_KMAX + j];
            if (perm[v] < 0) perm[v] = next++;
        }
    for (int v = 0; v < V; v++)  /* vertices in no cell keep their relative order, last */
        if (perm[v] < 0) perm[v] = next++;
    for (int v = 0; v < V; v++) {
        int w = perm[v];
        xy[w] = m->x[v];
        xy[V + w] = m->y[v];
        for (int k = 0; k < 3; k++) {
            int nb = m->vn[3 * v + k];
            iv[3 * w + k] = nb < 0 ? -1 : perm[nb];
            iv[3 * V + 3 * w + k] = m->vc[3 * v + k];
        }
    }
    memcpy(m->x, xy, sizeof(double) * (size_t)V);
    memcpy(m->y, xy + V, sizeof(double) * (size_t)V);
    memcpy(m->vn, iv, sizeof(int) * 3 * (size_t)V);
    memcpy(m->vc, iv + 3 * V, sizeof(int) * 3 * (size_t)V);
    for (int c = 0; c < m->N; c++)
        for (int j = 0; j < m->nv[c]; j++) {
            int *slot = m->cv + (size_t)c * MESH_KMAX + j;
            *slot = perm[*slot];
        }
    free(perm);
    free(iv);
    free(xy);
    return 0;
}
