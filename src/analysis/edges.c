#include "edges.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const double EDGES_SHORT[EDGES_NSHORT] = {0.01, 0.03};

int edges_lengths(const mesh_t *m, double *len)
{
    int n = 0;
    for (int a = 0; a < m->V; a++)
        for (int k = 0; k < 3; k++) {
            int b = m->vn[3 * a + k];
            if (b <= a) continue;  /* once per edge; -1: a vertex in no cell */
            double dx = m->x[b] - m->x[a], dy = m->y[b] - m->y[a];
            box_min_image(&m->box, &dx, &dy);
            len[n++] = sqrt(dx * dx + dy * dy);
        }
    return n;
}

int edges_hist_init(edges_hist_t *h, double w)
{
    memset(h, 0, sizeof *h);
    h->width = w;
    h->cap = 64;
    h->count = calloc((size_t)h->cap, sizeof(long long));
    return h->count ? 0 : -1;
}

void edges_hist_free(edges_hist_t *h)
{
    free(h->count);
    h->count = NULL;
}

int edges_hist_add(edges_hist_t *h, const double *len, int n)
{
    for (int e = 0; e < n; e++) {
        double q = floor(len[e] / h->width);
        if (!(q >= 0.0 && q < 1e8)) return -2;  /* not finite, or absurdly long for w */
        int k = (int)q;
        if (k >= h->cap) {
            int cap = h->cap;
            while (cap <= k) cap *= 2;
            long long *c = realloc(h->count, sizeof(long long) * (size_t)cap);
            if (!c) return -1;
            memset(c + h->cap, 0, sizeof(long long) * (size_t)(cap - h->cap));
            h->count = c;
            h->cap = cap;
        }
        if (k >= h->nbins) h->nbins = k + 1;
        h->count[k]++;
        h->total++;
        for (int s = 0; s < EDGES_NSHORT; s++) h->below[s] += len[e] < EDGES_SHORT[s];
    }
    return 0;
}
