/* cores.c - what two threads pay to share a step's tables, to read make
 * bench's two-thread row by.
 *
 *   build/opt/tests/bench_cores
 *
 * 1. A cache line the other core has just written.  Thread A writes a
 *    chain of pointers through L lines strewn over 4 MB (so that each
 *    line is modified in A's cache), the two meet at a spin barrier, and
 *    thread B follows the chain: each load waits for the one before, so
 *    the time per line is the latency of fetching a line from the other
 *    core.  B then follows it again, from its own cache: the control.
 *    A thread of the step pays this for every line of another thread's
 *    share its gathers read, and the owner pays again to write the line
 *    the next step (docs/PERFORMANCE.md, 2026-12-22, session 14).
 * 2. A system call.  The time of getppid() alone, and what one chain of
 *    dependent loads through one line in each of 512 pages (2 MB, kept in
 *    small pages) costs more when a system call comes just before it than
 *    when none does: where a system call empties the TLB (page-table
 *    isolation without PCID), every page of the chain needs a page walk
 *    again.  libgomp's fork and join each make one (a futex); the step's
 *    barriers spin (par.h).
 * The threads are not pinned: with one processor, or the other core busy,
 * the first number is not the other core's (it says so with one). */
#define _DEFAULT_SOURCE
#include "bench.h"

#include <pthread.h>
#include <stdio.h>
#include <unistd.h>

#define LINE BENCH_LINE
#define SPAN (4u << 20)
#define NLINES 256
#define ROUNDS 2000
#define CHAIN_PAGES 512

static char *buf;
static size_t line_at[NLINES];   /* byte offsets of the chain's lines, in chain order */
static int gen;                   /* the barrier's generation */
static int arrived;
static double remote_s, local_s;

/* two threads, spinning (the bench is one file; par.h's is the step's) */
static void barrier(void)
{
    int g = __atomic_load_n(&gen, __ATOMIC_ACQUIRE);
    if (__atomic_add_fetch(&arrived, 1, __ATOMIC_ACQ_REL) == 2) {
        __atomic_store_n(&arrived, 0, __ATOMIC_RELAXED);
        __atomic_store_n(&gen, g + 1, __ATOMIC_RELEASE);
        return;
    }
    while (__atomic_load_n(&gen, __ATOMIC_ACQUIRE) == g) {
    }
}

static char *follow(char *at)
{
    for (int k = 0; k < NLINES; k++) memcpy(&at, at, sizeof at);
    return at;
}

static void *writer(void *arg)
{
    (void)arg;
    for (int r = 0; r < ROUNDS; r++) {
        for (int k = 0; k < NLINES; k++) {
            char *to = buf + line_at[(k + 1) % NLINES];
            memcpy(buf + line_at[k], &to, sizeof to);
        }
        barrier();   /* the chain is written */
        barrier();   /* the reader is done */
    }
    return NULL;
}

static void *reader(void *arg)
{
    (void)arg;
    char *at = buf + line_at[0];
    for (int r = 0; r < ROUNDS; r++) {
        barrier();
        double t0 = now();
        at = follow(at);
        double t1 = now();
        at = follow(at);
        double t2 = now();
        remote_s += t1 - t0;
        local_s += t2 - t1;
        barrier();
    }
    if (at == NULL) puts("");   /* keeps the chain from being dropped */
    return NULL;
}

/* Link the pages into one dependent chain through one line of each, in
 * random order; returns its start. */
static char *page_chain(char *pages)
{
    size_t perm[CHAIN_PAGES];
    for (size_t i = 0; i < CHAIN_PAGES; i++) perm[i] = i;
    for (size_t i = CHAIN_PAGES - 1; i > 0; i--) {
        size_t j = (size_t)(next_random() % (i + 1)), t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    char *line[CHAIN_PAGES];
    for (size_t i = 0; i < CHAIN_PAGES; i++)
        line[i] = page_line(pages, perm[i]);
    for (size_t i = 0; i < CHAIN_PAGES; i++) memcpy(line[i], &line[(i + 1) % CHAIN_PAGES], sizeof(char *));
    return line[0];
}

/* ns per page of the chain from at, each pass after a system call or not */
static double follow_pages(char *at, int syscall_first)
{
    double t = 0.0;
    for (int r = 0; r < 400; r++) {
        if (syscall_first) (void)getppid();
        double t0 = now();
        for (int k = 0; k < CHAIN_PAGES; k++) memcpy(&at, at, sizeof at);
        t += now() - t0;
    }
    if (at == NULL) puts("");
    return t / 400.0 / CHAIN_PAGES * 1e9;
}

int main(void)
{
    /* in small pages, so that the page chain's TLB reach is that of 4 KB pages */
    buf = bench_buffer(SPAN, 0, 0);
    char *pages = bench_buffer((size_t)CHAIN_PAGES * BENCH_PAGE, 0, 0);
    if (!buf || !pages) {
        fprintf(stderr, "bench_cores: out of memory\n");
        return 1;
    }
    /* NLINES distinct lines of the span, in random order */
    for (int k = 0; k < NLINES; k++) {
        size_t off;
        int dup;
        do {
            off = (size_t)(next_random() % (SPAN / LINE)) * LINE;
            dup = 0;
            for (int q = 0; q < k; q++) dup |= line_at[q] == off;
        } while (dup);
        line_at[k] = off;
    }
    /* system calls first, on one thread, through one chain both ways */
    double t0 = now();
    for (int k = 0; k < 100000; k++) (void)getppid();
    double sc_us = (now() - t0) / 100000 * 1e6;
    char *chain = page_chain(pages);
    double quiet = follow_pages(chain, 0), after = follow_pages(chain, 1);
    pthread_t a, b;
    if (pthread_create(&a, NULL, writer, NULL) != 0 || pthread_create(&b, NULL, reader, NULL) != 0) {
        fprintf(stderr, "bench_cores: cannot start threads\n");
        return 1;
    }
    pthread_join(a, NULL);
    pthread_join(b, NULL);
    double n = (double)ROUNDS * NLINES;
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    printf("a line the other core wrote %.0f ns (from its own cache %.1f ns)%s; "
           "a system call %.2f us, and after it %.1f ns more per page "
           "(%d pages: %.1f against %.1f ns)\n",
           remote_s / n * 1e9, local_s / n * 1e9, cpus < 2 ? " [one processor: not another core]" : "",
           sc_us, after - quiet, CHAIN_PAGES, after, quiet);
    free(buf);
    free(pages);
    return 0;
}
