/* pages.c - what a load costs when its page's address translation is
 * not at hand, to read make bench's large-N rows by.
 *
 *   build/opt/tests/bench_pages
 *
 * A chain of dependent loads visits one cache line in each of P pages of
 * 4 KB, in a random cyclic order (the line's place in its page staggered,
 * so that the P lines do not crowd a few cache sets).  The P lines take
 * P x 64 bytes, at most 1 MB here, which the caches hold, so what grows
 * with the span P x 4 KB is the cost of translating the addresses: flat
 * while the TLB holds the P pages, then a page walk per load.  Printed
 * for spans of 4, 16, 32 and 64 MB, and the 64 MB one again with
 * transparent huge pages requested (madvise), with how much of it the
 * kernel gave as huge pages: where the host backs the guest's memory by
 * small pages, the guest's huge pages do not widen the TLB's reach.  The
 * step's tables at N = 1e5 span about 144 MB (make bench's stepping
 * memory) and are read in several passes a step. */
#define _DEFAULT_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

#define PAGE 4096
#define LINE 64
#define MAX_PAGES 16384   /* 64 MB of pages, 1 MB of lines */

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static unsigned long rng = 88172645463325252UL;

static unsigned long next_random(void)   /* xorshift64 */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

/* The line visited in page i. */
static char *line_of(char *buf, size_t i) { return buf + i * PAGE + (i % (PAGE / LINE)) * LINE; }

/* ns per load of a random cycle through one line of each of the first
 * p pages of buf. */
static double chase(char *buf, size_t p, size_t *perm)
{
    for (size_t i = 0; i < p; i++) perm[i] = i;
    for (size_t i = p - 1; i > 0; i--) {
        size_t j = (size_t)(next_random() % (i + 1)), t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    for (size_t i = 0; i < p; i++)
        memcpy(line_of(buf, perm[i]), &(char *){line_of(buf, perm[(i + 1) % p])}, sizeof(char *));
    char *at = line_of(buf, perm[0]);
    size_t n = 4000000;
    for (size_t k = 0; k < p; k++) memcpy(&at, at, sizeof at);   /* warm the lines */
    double t0 = now();
    for (size_t k = 0; k < n; k++) memcpy(&at, at, sizeof at);
    double t = now() - t0;
    if (at == NULL) puts("");   /* keeps the chain from being dropped */
    return t / (double)n * 1e9;
}

/* Huge pages (AnonHugePages of this process) in kB, or -1. */
static long huge_kb(void)
{
    FILE *f = fopen("/proc/self/smaps_rollup", "r");
    char l[256];
    long kb = -1;
    while (f && fgets(l, sizeof l, f))
        if (strncmp(l, "AnonHugePages:", 14) == 0) kb = atol(l + 14);
    if (f) fclose(f);
    return kb;
}

static char *pages(int huge)
{
    void *p = NULL;
    size_t bytes = (size_t)MAX_PAGES * PAGE;
    if (posix_memalign(&p, (size_t)2 << 20, bytes) != 0) return NULL;
#ifdef MADV_HUGEPAGE
    if (huge) madvise(p, bytes, MADV_HUGEPAGE);
#else
    (void)huge;
#endif
    memset(p, 1, bytes);
    return p;
}

int main(void)
{
    size_t *perm = malloc(sizeof *perm * MAX_PAGES);
    char *small = pages(0);
    if (!perm || !small) {
        fprintf(stderr, "bench_pages: out of memory\n");
        return 1;
    }
    printf("a load per 4 KB page, random order: ");
    for (size_t mb = 4; mb <= 64; mb *= 2) {
        if (mb == 8) continue;
        printf("%zu MB %.1f ns, ", mb, chase(small, mb << 20 >> 12, perm));
    }
    free(small);
    char *huge = pages(1);
    if (!huge) {
        fprintf(stderr, "bench_pages: out of memory\n");
        return 1;
    }
    double t = chase(huge, MAX_PAGES, perm);
    printf("64 MB with huge pages requested %.1f ns (%ld MB of them granted)\n", t,
           huge_kb() / 1024);
    free(huge);
    free(perm);
    return 0;
}
