/* bench.h - what make bench's probes (the programs of tests/bench/)
 * share: a clock, a random sequence, a 2 MB-aligned buffer in small or
 * huge pages, and the line a chain visits in each 4 KB page.  Include it
 * after defining _DEFAULT_SOURCE (madvise, posix_memalign). */
#ifndef VM_BENCH_H
#define VM_BENCH_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

#define BENCH_PAGE 4096
#define BENCH_LINE 64
#define BENCH_HUGE_PAGE (2u << 20)   /* buffers' alignment, so that huge pages may back them */

static inline double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static uint64_t bench_rng = 88172645463325252u;

static inline uint64_t next_random(void)   /* xorshift64 */
{
    bench_rng ^= bench_rng << 13;
    bench_rng ^= bench_rng >> 7;
    bench_rng ^= bench_rng << 17;
    return bench_rng;
}

/* bytes aligned to 2 MB, filled with byte fill, in huge pages if asked
 * (MADV_HUGEPAGE) and else kept in small ones (MADV_NOHUGEPAGE, so that
 * where THP is "always" a chain through it still sees 4 KB pages); NULL
 * if out of memory */
static inline char *bench_buffer(size_t bytes, int huge, int fill)
{
    void *p = NULL;
    if (posix_memalign(&p, BENCH_HUGE_PAGE, bytes) != 0) return NULL;
#if defined(MADV_HUGEPAGE) && defined(MADV_NOHUGEPAGE)
    madvise(p, bytes, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
#else
    (void)huge;
#endif
    memset(p, fill, bytes);
    return p;
}

/* The line a chain visits in page i of buf: at a hash of i that does not
 * follow its low bits, so that the lines spread over the cache's sets
 * inside a huge page too. */
static inline char *page_line(char *buf, size_t i)
{
    size_t h = (i * 2654435761u >> 8) % (BENCH_PAGE / BENCH_LINE);
    return buf + i * BENCH_PAGE + h * BENCH_LINE;
}

#endif
