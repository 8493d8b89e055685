/* par.h - how the step loop uses threads.
 *
 * Every parallel loop of the simulator is a pure map: iteration i writes
 * only the outputs of element i (an edge, a cell or a vertex) from inputs
 * nobody writes in the loop, so the result is bit-identical for every
 * thread count and schedule.  Sums over elements (energies, observables)
 * stay serial, in index order; a maximum may be taken per thread (into
 * an array indexed by par_thread) and then over the threads, since it
 * does not depend on the order.
 *
 * PAR_RANGE(nth, n, lo, hi, call): run `call` once per thread on its
 * contiguous share [lo, hi) of 0..n-1 (lo and hi are declared by the macro;
 * a kernel loops over its range itself, so the compiler sees one plain
 * loop).  With nth == 1 no OpenMP runtime call is made at all: its
 * fork/join would cost several per cent of a small step.  The pragma
 * names the variable `nth` literally, so the first argument must be an int
 * variable called nth.
 *
 * PAR_REGION(nth, body) runs several such loops in one parallel region,
 * so that the step pays one fork and join for them instead of one each
 * (about 3 us on the 2-core VM, against 0.2 us for PAR_SYNC's spin
 * barrier): inside the body, PAR_STAGE(nth, n, lo, hi, call) is one loop
 * on the thread's share and PAR_SYNC(nth) waits until every thread has
 * done the loops before it (a loop that reads what another wrote must
 * follow one).  Every
 * thread must meet the same stages and syncs, so any condition around
 * them may read only what all threads share.  Serial (nth == 1) the body
 * runs once with the whole range, again without a runtime call.
 *
 * PAR_STAGE_AT takes the shares' cuts instead of equal counts (the
 * edges, which mech.c numbers by share). */
#ifndef VM_PAR_H
#define VM_PAR_H

#include <stddef.h>

#ifdef _OPENMP
#include <omp.h>
#endif

/* A step kernel (the loop a PAR_STAGE runs) stays a function of its own,
 * in a section of its own (.text.vmstep), which src/core/kernels.ld links
 * first and page-aligned.  Its code then does not depend on which team
 * function calls it and how those are inlined, and its place in the
 * cache lines depends only on the kernels' own code: where the linker put
 * the kernels moved the step by up to 15 % (docs/PERFORMANCE.md, session
 * 14), so any change elsewhere in the program could. */
#ifdef __GNUC__
#define PAR_KERNEL __attribute__((noinline, section(".text.vmstep")))
#else
#define PAR_KERNEL
#endif

#define PAR_MAX_THREADS 256   /* the threads= key's bound */

/* The calling thread's number in the current team (0 outside one). */
static inline int par_thread(void)
{
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

/* This thread's share [*lo, *hi) of 0..n-1 in the current team. */
static inline void par_share(int n, int *lo, int *hi)
{
#ifdef _OPENMP
    int t = omp_get_thread_num(), T = omp_get_num_threads();
#else
    int t = 0, T = 1;
#endif
    long chunk = ((long)n + T - 1) / T, a = chunk * t, b = a + chunk;
    *lo = (int)(a < n ? a : n);
    *hi = (int)(b < n ? b : n);
}

/* The share among T threads (as par_share) that element i of 0..n-1 is in. */
static inline int par_owner(int n, int T, int i)
{
    long chunk = ((long)n + T - 1) / T;
    return (int)(i / chunk);
}

/* This thread's share [*lo, *hi) of 0..n-1 in the current team, cut at
 * split[0..T] (the last share ends at n; a cut beyond n, which removals
 * leave, is clamped), or equal shares if split is NULL. */
static inline void par_share_at(int n, const int *split, int *lo, int *hi)
{
    if (!split) {
        par_share(n, lo, hi);
        return;
    }
#ifdef _OPENMP
    int t = omp_get_thread_num(), T = omp_get_num_threads();
#else
    int t = 0, T = 1;
#endif
    int a = split[t], b = t + 1 < T ? split[t + 1] : n;
    *lo = a < n ? a : n;
    *hi = b < n ? b : n;
}

/* Whether any of the first nth per-thread flags of a parallel loop is set
 * (the caller clears all nth first: a smaller team leaves some unset). */
static inline int par_any_flag(const int *flag, int nth)
{
    int any = 0;
    for (int t = 0; t < nth; t++) any |= flag[t];
    return any;
}

#define PAR_RANGE(nth, n, lo, hi, ...)                                            \
    do {                                                                          \
        int par_n_ = (n);                                                         \
        if ((nth) > 1) {                                                          \
            _Pragma("omp parallel num_threads(nth)")                              \
            {                                                                     \
                int lo, hi;                                                       \
                par_share(par_n_, &lo, &hi);                                      \
                __VA_ARGS__;                                                      \
            }                                                                     \
        } else {                                                                  \
            int lo = 0, hi = par_n_;                                              \
            __VA_ARGS__;                                                          \
        }                                                                         \
    } while (0)

#define PAR_REGION(nth, ...)                                                      \
    do {                                                                          \
        if ((nth) > 1) {                                                          \
            _Pragma("omp parallel num_threads(nth)")                              \
            {                                                                     \
                __VA_ARGS__;                                                      \
            }                                                                     \
        } else {                                                                  \
            __VA_ARGS__;                                                          \
        }                                                                         \
    } while (0)

/* PAR_STAGE on the shares cut at split (par_share_at; NULL: equal shares). */
#define PAR_STAGE_AT(nth, n, split, lo, hi, ...)                                  \
    do {                                                                          \
        int lo = 0, hi = (n);                                                     \
        if ((nth) > 1) par_share_at(hi, (split), &lo, &hi);                       \
        __VA_ARGS__;                                                              \
    } while (0)
#define PAR_STAGE(nth, n, lo, hi, ...) PAR_STAGE_AT(nth, n, NULL, lo, hi, __VA_ARGS__)

/* The barrier of PAR_SYNC.  libgomp's ends every barrier with a futex
 * system call, and on the 2-core VM a system call costs about 1 us and,
 * worse, leaves the translation buffer empty (likely page-table isolation
 * without PCID), so that the stage after it refills it page by page
 * (docs/PERFORMANCE.md).  This one spins on a generation count (0.19 us
 * for two threads here, session 13) for par_spin_rounds(T) rounds (about
 * 2 ms), then yields the core at each round: a thread that waits that
 * long waits for one the system has descheduled.  A team larger than the
 * processors yields at once.  There is one such barrier (par.c), so one
 * team may sync at a time: no PAR_SYNC in a region nested in another's
 * thread, nor in two simulations stepped on two threads of one process
 * (a barrier per region, found through a threadprivate pointer, moved the
 * step's kernels in the binary and cost one thread 5 %: docs/PERFORMANCE.md,
 * session 14). */
typedef struct {
    unsigned count, gen;
} par_barrier_t;
extern par_barrier_t par_barrier_;
long par_spin_rounds(int T);
void par_yield(void);
long par_yield_count(void);   /* the yields so far (for tests) */

static inline void par_spin_sync(void)
{
#ifdef _OPENMP
    int T = omp_get_num_threads();  /* the team may be smaller than asked */
#else
    int T = 1;
#endif
    if (T <= 1) return;
    par_barrier_t *b = &par_barrier_;
    unsigned g = __atomic_load_n(&b->gen, __ATOMIC_ACQUIRE);
    if (__atomic_add_fetch(&b->count, 1u, __ATOMIC_ACQ_REL) == (unsigned)T) {
        __atomic_store_n(&b->count, 0u, __ATOMIC_RELAXED);
        __atomic_store_n(&b->gen, g + 1u, __ATOMIC_RELEASE);
        return;
    }
    long spin = par_spin_rounds(T);
    for (long k = 0; __atomic_load_n(&b->gen, __ATOMIC_ACQUIRE) == g; k++) {
        if (k >= spin) par_yield();
#if defined(__x86_64__) || defined(__i386__)
        else __builtin_ia32_pause();   /* elsewhere the loop spins bare */
#endif
    }
}

#define PAR_SYNC(nth)                                                             \
    do {                                                                          \
        if ((nth) > 1) par_spin_sync();                                           \
    } while (0)

#endif
