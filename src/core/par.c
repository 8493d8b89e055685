/* par.c - the state of par.h's spin barrier. */
#define _POSIX_C_SOURCE 200809L
#include "par.h"

#include <sched.h>

par_barrier_t par_barrier_;

void par_yield(void) { sched_yield(); }
