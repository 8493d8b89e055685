/* pages.c - what a load costs when its page's address translation is
 * not at hand, to read make bench's large-N rows by.
 *
 *   build/opt/tests/bench_pages
 *
 * A chain of dependent loads visits one cache line in each of P pages of
 * 4 KB, in a random cyclic order.  Beside it, the control: the same chain
 * through P lines packed side by side (P x 64 bytes, at most 1 MB here),
 * which costs what the caches cost and nothing for translation, since
 * its pages are few.  What the spread chain costs beyond the control is
 * the translation: nothing while the TLB holds the P pages; beyond that
 * a share of the loads (1 - reach / span, in random order) each pay a
 * page walk.  Printed for spans of 4, 16, 32 and 64 MB, and the 64 MB
 * one again with transparent huge pages requested (madvise), with how
 * much of it the kernel gave as huge pages (the plain buffer is kept in
 * small pages by MADV_NOHUGEPAGE).  Where the guest's huge pages bring
 * the 64 MB chain back to the control, they widen the TLB's reach; where
 * they do not, something below the guest (the host's own paging) keeps
 * it small.  The line's place in its page is a hash of the page's number
 * that does not follow its low bits, so that the lines also spread over
 * the cache's sets inside a huge page. */
#define _DEFAULT_SOURCE
#include "bench.h"

#include <stdio.h>

#define PAGE BENCH_PAGE
#define LINE BENCH_LINE
#define MAX_PAGES 16384   /* 64 MB of pages, 1 MB of lines */

/* The line visited in page i (spread) or the i-th line (packed). */
static char *line_of(char *buf, size_t i, int spread)
{
    return spread ? page_line(buf, i) : buf + i * LINE;
}

/* ns per load of a random cycle through p lines of buf. */
static double chase(char *buf, size_t p, int spread, size_t *perm)
{
    for (size_t i = 0; i < p; i++) perm[i] = i;
    for (size_t i = p - 1; i > 0; i--) {
        size_t j = (size_t)(next_random() % (i + 1)), t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    for (size_t i = 0; i < p; i++) {
        char *to = line_of(buf, perm[(i + 1) % p], spread);
        memcpy(line_of(buf, perm[i], spread), &to, sizeof to);
    }
    char *at = line_of(buf, perm[0], spread);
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

static char *pages(int huge) { return bench_buffer((size_t)MAX_PAGES * PAGE, huge, 1); }

static void print_huge(void)
{
    long kb = huge_kb();
    if (kb < 0)
        printf("unknown");
    else
        printf("%ld MB", kb / 1024);
}

int main(void)
{
    size_t *perm = malloc(sizeof *perm * MAX_PAGES);
    char *small = pages(0);
    if (!perm || !small) {
        fprintf(stderr, "bench_pages: out of memory\n");
        return 1;
    }
    printf("a load per 4 KB page in random order (the same lines packed): ");
    for (size_t mb = 4; mb <= 64; mb *= 2) {
        if (mb == 8) continue;
        size_t p = (mb << 20) / PAGE;
        double spread = chase(small, p, 1, perm), packed = chase(small, p, 0, perm);
        printf("%zu MB %.1f (%.1f) ns, ", mb, spread, packed);
    }
    printf("in huge pages ");
    print_huge();
    free(small);
    char *huge = pages(1);
    if (!huge) {
        fprintf(stderr, "bench_pages: out of memory\n");
        return 1;
    }
    double t = chase(huge, MAX_PAGES, 1, perm);
    printf("; 64 MB with huge pages requested %.1f ns (", t);
    print_huge();
    printf(" of them granted)\n");
    free(huge);
    free(perm);
    return 0;
}
