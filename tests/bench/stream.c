/* stream.c - the memory bandwidth of one core, to read make bench by.
 *
 *   build/opt/tests/bench_stream [MB]
 *
 * Times the triad a[i] = b[i] + s c[i] over three arrays of MB megabytes
 * each (default 256, far beyond any cache) and prints the best of 10
 * passes as GB/s, counting 4 streams of 8 bytes per element (two reads,
 * the write and the read that allocates the written line), as the step
 * loop's own arrays are read and written.  A step that must bring W bytes
 * of its tables from memory takes at least W / (that bandwidth): with the
 * stepping memory make bench prints for N = 1e5, a lower bound to read
 * its N = 1e5 row by (tests/bench.sh; README, "Tests and speed"). */
#define _DEFAULT_SOURCE
#include "bench.h"

#include <stdio.h>

int main(int argc, char **argv)
{
    double mb = argc > 1 ? atof(argv[1]) : 256.0;
    size_t n = (size_t)(mb * 1e6 / sizeof(double));
    if (argc > 2 || !(mb >= 1.0) || n == 0) {
        fprintf(stderr, "usage: bench_stream [MB >= 1]\n");
        return 2;
    }
    double *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b), *c = malloc(n * sizeof *c);
    if (!a || !b || !c) {
        fprintf(stderr, "bench_stream: out of memory\n");
        return 1;
    }
    for (size_t i = 0; i < n; i++) {
        a[i] = 0.0;
        b[i] = 1.0;
        c[i] = 2.0;
    }
    double best = 1e30, s = 3.0;
    for (int r = 0; r < 10; r++) {
        double t0 = now();
        for (size_t i = 0; i < n; i++) a[i] = b[i] + s * c[i];
        double t = now() - t0;
        if (t < best) best = t;
        s = a[n / 2] * 1e-3;   /* keeps the passes from being merged */
    }
    printf("%.1f\n", 4.0 * 8.0 * (double)n / best * 1e-9);
    free(a);
    free(b);
    free(c);
    return 0;
}
