#include "t1rate.h"

#include <stdlib.h>

t1rate_contacts_t *t1rate_contacts_alloc(int N)
{
    t1rate_contacts_t *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->N = N;
    c->nbr = malloc(sizeof(int) * (size_t)N * MESH_KMAX);
    c->nn = malloc(sizeof(int) * (size_t)N);
    if (!c->nbr || !c->nn) {
        t1rate_contacts_free(c);
        return NULL;
    }
    return c;
}

void t1rate_contacts_free(t1rate_contacts_t *c)
{
    if (!c) return;
    free(c->nbr);
    free(c->nn);
    free(c);
}

void t1rate_contacts(t1rate_contacts_t *c, const mesh_t *m, mech_ws_t *w)
{
    mech_update_topology(m, w);
    for (int a = 0; a < m->N; a++) {
        int *l = c->nbr + (size_t)a * MESH_KMAX, n = 0;
        const int *nb = w->nb + (size_t)a * MESH_KMAX;
        for (int j = 0; j < m->nv[a]; j++) {
            int b = nb[j];
            if (b < 0 || m->nv[b] == 0) continue;  /* no cell across (never for a tissue) */
            /* insertion into the sorted list, skipping repeats */
            int p = n;
            while (p > 0 && l[p - 1] > b) p--;
            if (p > 0 && l[p - 1] == b) continue;
            for (int q = n; q > p; q--) l[q] = l[q - 1];
            l[p] = b;
            n++;
        }
        c->nn[a] = n;
    }
}

long t1rate_new_contacts(const t1rate_contacts_t *before, const t1rate_contacts_t *after)
{
    long count = 0;
    for (int a = 0; a < after->N; a++) {
        const int *la = after->nbr + (size_t)a * MESH_KMAX;
        const int *lb = before->nbr + (size_t)a * MESH_KMAX;
        int na = after->nn[a], nb = before->nn[a], q = 0;
        /* an extruded cell has no contacts (nn = 0): it makes none, and a
         * T2 joins only cells that touched already */
        for (int p = 0; p < na; p++) {
            int b = la[p];
            if (b <= a) continue;
            while (q < nb && lb[q] < b) q++;
            if (q >= nb || lb[q] != b) count++;
        }
    }
    return count;
}

double t1rate_rate(long long n_t1, double tau, double N) { return (double)n_t1 / (tau * N); }
