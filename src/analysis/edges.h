/* edges.h - edge lengths of a tissue, and their histogram over frames.
 *
 * An edge is a pair of neighbouring vertices (the vertex view of mesh.h),
 * taken once: from the lower vertex index to the higher.  Its length is
 * the minimum-image distance of its two vertices, computed as the T1 test
 * does (box_min_image, then sqrt(dx^2 + dy^2)).  The two vertices a T2
 * frees belong to no cell and have no edges.  A torus of N live cells has
 * 3N edges.
 *
 * The histogram: bins of width w, bin k holding the lengths l with
 * floor(l / w) = k, from 0 up to the longest edge seen (the bins are added
 * as longer edges arrive); it also counts the edges shorter than two fixed
 * lengths (EDGES_SHORT: 0.01, vmsim's default t1_threshold, and 0.03, the
 * raised threshold of the time-step study). */
#ifndef VM_EDGES_H
#define VM_EDGES_H

#include "mesh.h"

/* Lengths of the edges of m into len (room for 3 V / 2); returns their
 * number. */
int edges_lengths(const mesh_t *m, double *len);

#define EDGES_NSHORT 2
extern const double EDGES_SHORT[EDGES_NSHORT];   /* 0.01, 0.03 */

typedef struct {
    double width;                 /* bin width */
    int nbins;                    /* bins so far */
    long long *count;             /* [nbins] */
    long long total;              /* edges counted (each once per frame) */
    long long below[EDGES_NSHORT];/* of which shorter than EDGES_SHORT[i] */
    int cap;
} edges_hist_t;

/* Empty histogram with bins of width w > 0.  0, or -1 when out of memory. */
int edges_hist_init(edges_hist_t *h, double w);
void edges_hist_free(edges_hist_t *h);
/* Add n lengths.  0, or -1 when out of memory (a length too long to bin, or
 * not finite, is an error too: -2). */
int edges_hist_add(edges_hist_t *h, const double *len, int n);

#endif
