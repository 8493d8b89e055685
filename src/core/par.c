/* par.c - the state of par.h's spin barrier. */
#define _POSIX_C_SOURCE 200809L
#include "par.h"

#include <sched.h>
#include <unistd.h>

par_barrier_t par_barrier_;

/* A pause is about 18 ns on the project's machine: 4000 of them, some 70 us,
 * are more than a stage's threads wait for each other (a few us) unless
 * one of them is not running. */
#define PAR_SPIN_LIMIT 4000L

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

void par_yield(void) { sched_yield(); }
