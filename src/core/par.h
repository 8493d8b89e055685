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
 * (about 3 us on the 2-core VM, against 1 us for a barrier): inside the
 * body, PAR_STAGE(nth, n, lo, hi, call) is one loop on the thread's share
 * and PAR_SYNC(nth) waits until every thread has done the loops before
 * it (a loop that reads what another wrote must follow one).  Every
 * thread must meet the same stages and syncs, so any condition around
 * them may read only what all threads share.  Serial (nth == 1) the body
 * runs once with the whole range, again without a runtime call. */
#ifndef VM_PAR_H
#define VM_PAR_H

#ifdef _OPENMP
#include <omp.h>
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

#define PAR_STAGE(nth, n, lo, hi, ...)                                            \
    do {                                                                          \
        int lo = 0, hi = (n);                                                     \
        if ((nth) > 1) par_share(hi, &lo, &hi);                                   \
        __VA_ARGS__;                                                              \
    } while (0)

#define PAR_SYNC(nth)                                                             \
    do {                                                                          \
        if ((nth) > 1) {                                                          \
            _Pragma("omp barrier")                                                \
        }                                                                         \
    } while (0)

#endif
