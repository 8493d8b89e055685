/* par.c - the state of par.h's spin barrier. */
#define _POSIX_C_SOURCE 200809L
#include "par.h"

#include <sched.h>
#include <unistd.h>

par_barrier_t par_barrier_;

static long yields;

/* A pause is about 18 ns on the project's machine: 1e5 of them, some
 * 2 ms (libgomp spins about as long before it sleeps), cover a stage's
 * imbalance and a worker's wake-up at the start of a region (tens of us
 * when libgomp put it to sleep between steps); a thread that waits longer
 * waits for one the system has descheduled. */
#define PAR_SPIN_LIMIT 100000L

long par_spin_rounds(int T)
{
    static long procs;   /* the processors online, once (every thread stores the same) */
    long p = __atomic_load_n(&procs, __ATOMIC_RELAXED);
    if (p == 0) {
        p = sysconf(_SC_NPROCESSORS_ONLN);
        if (p < 1) p = 1;
        __atomic_store_n(&procs, p, __ATOMIC_RELAXED);
    }
    return T <= p ? PAR_SPIN_LIMIT : 0;
}

void par_yield(void)
{
    __atomic_add_fetch(&yields, 1, __ATOMIC_RELAXED);
    sched_yield();
}

long par_yield_count(void) { return __atomic_load_n(&yields, __ATOMIC_RELAXED); }
