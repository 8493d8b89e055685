/* topocmp.h - tests' checks of topology kept up to date locally (after
 * T1s and T2s) against the full rebuilds: the vertex view against
 * mesh_build_vertex_view's, the mechanics tables against
 * mech_update_topology's, the edge neighbourhoods against
 * nematic_neighbourhood_edges'. */
#ifndef VM_TOPOCMP_H
#define VM_TOPOCMP_H

#include "mech.h"
#include "mesh.h"
#include "nematic.h"

/* Vertices whose CCW lists (vn, vc) differ from the rebuild's, up to
 * where each list starts (T1s leave starts of their own); -1 if the
 * rebuild fails.  scratch: a mesh of m's size, overwritten. */
static inline int mesh_views_differ(const mesh_t *m, mesh_t *scratch)
{
    char why[128];
    mesh_copy(scratch, m);
    if (mesh_build_vertex_view(scratch, why, sizeof why) != 0) return -1;
    int differ = 0;
    for (int u = 0; u < m->V; u++) {
        int same_some_start = 0;
        for (int r = 0; r < 3; r++) {
            int same = 1;
            for (int k = 0; k < 3; k++)
                same &= m->vn[3 * u + (k + r) % 3] == scratch->vn[3 * u + k] &&
                        m->vc[3 * u + (k + r) % 3] == scratch->vc[3 * u + k];
            same_some_start |= same;
        }
        differ += !same_some_start;
    }
    return differ;
}

/* Edge ea of workspace a and edge eb of b as what they are, not their
 * numbers. */
static inline int same_edge(const mech_ws_t *a, int ea, const mech_ws_t *b, int eb)
{
    return a->eu[ea] == b->eu[eb] && a->ev[ea] == b->ev[eb] && a->ecl[ea] == b->ecl[eb] &&
           a->ecr[ea] == b->ecr[eb] && a->ejl[ea] == b->ejl[eb];
}

/* Entries of a's tables unlike the full rebuild b's, up to the numbering
 * of edges: every id a names must be a live one (below E) and name the
 * same edge as b's. */
static inline int tables_differ(const mesh_t *m, const mech_ws_t *a, const mech_ws_t *b)
{
    int bad = a->E != b->E;
    for (int c = 0; c < m->N; c++)
        for (int j = 0; j < m->nv[c]; j++) {
            size_t q = (size_t)c * MESH_KMAX + j;
            if (a->sidx[q] < 0 || a->sidx[q] >= a->E || !same_edge(a, a->sidx[q], b, b->sidx[q]) ||
                a->ssg[q] != b->ssg[q] || a->nb[q] != b->nb[q])
                bad++;
        }
    for (int v = 0; v < 3 * m->V; v++) {
        int oa = a->vedge[v], ob = b->vedge[v];
        if ((oa < 0) != (ob < 0) ||
            (oa >= 0 && ((oa >> 1) >= a->E || (oa & 1) != (ob & 1) ||
                         !same_edge(a, oa >> 1, b, ob >> 1))))
            bad++;
    }
    return bad;
}

/* Cells whose edge neighbourhoods in a differ from b's. */
static inline int neighbourhoods_differ(int N, const nematic_ws_t *a, const nematic_ws_t *b)
{
    int bad = 0;
    for (int c = 0; c < N; c++) {
        int n = a->end[c] - a->start[c], same = n == b->end[c] - b->start[c];
        for (int k = 0; same && k < n; k++) same = a->list[a->start[c] + k] == b->list[b->start[c] + k];
        bad += !same;
    }
    return bad;
}

#endif
