/* par.h: the shares cut at given points cover the range once, and the
 * spin barrier of PAR_SYNC orders a team's writes (with more threads than
 * the machine has cores too, where it must yield). */
#define _POSIX_C_SOURCE 200809L   /* sysconf */
#include "testlib.h"

#include "par.h"

#include <stdlib.h>
#include <unistd.h>

/* Every index of 0..n-1 in exactly one thread's share of a team, for
 * cuts made for that many threads (one of them beyond n, as removals
 * leave it, clamped) and for cuts made for more threads than the team
 * has (the last thread takes the rest). */
static void cut_shares(int team, const int *split, const int *want_lo, const int *want_hi)
{
#ifdef _OPENMP
    const int n = 1000;
    int *seen = calloc((size_t)n, sizeof(int)), lo_of[8], hi_of[8], got = 0;
#pragma omp parallel num_threads(team)
    {
        int lo, hi, t = omp_get_thread_num();
        par_share_at(n, split, &lo, &hi);
        lo_of[t] = lo;
        hi_of[t] = hi;
        for (int i = lo; i < hi; i++) {
#pragma omp atomic
            seen[i]++;
        }
#pragma omp atomic
        got++;
    }
    CHECK(got == team, "team of %d threads asked for %d", got, team);
    int bad = 0, wrong = 0;
    for (int i = 0; i < n; i++) bad += seen[i] != 1;
    for (int t = 0; t < got && t < team; t++) wrong += lo_of[t] != want_lo[t] || hi_of[t] != want_hi[t];
    CHECK(bad == 0, "%d indices in no share or in two", bad);
    CHECK(wrong == 0, "%d of %d shares not as cut (first [%d,%d), last [%d,%d))", wrong, team,
          lo_of[0], hi_of[0], lo_of[team - 1], hi_of[team - 1]);
    free(seen);
#else
    (void)team;
    (void)split;
    (void)want_lo;
    (void)want_hi;
#endif
}

static void cut_shares_cover_the_range_once(void)
{
    int split3[4] = {0, 100, 1100, 1100};
    int lo3[3] = {0, 100, 1000}, hi3[3] = {100, 1000, 1000};
    cut_shares(3, split3, lo3, hi3);
    int split_for3[4] = {0, 100, 900, 1000};   /* cut for 3, run by 2 */
    int lo2[2] = {0, 100}, hi2[2] = {100, 1000};
    cut_shares(2, split_for3, lo2, hi2);
}

/* Rounds of: each thread writes its slot, PAR_SYNC, each reads every
 * slot, PAR_SYNC, in a PAR_REGION.  A barrier that let a thread through
 * early would show a slot of the round before (or after).  A team larger
 * than the processors must yield. */
static void spin_barrier_orders_writes(int nth, int rounds)
{
#ifdef _OPENMP
    int slot[8] = {0}, wrong[8] = {0}, team = 0;
    long yields = par_yield_count();
    PAR_REGION(nth, {
        int t = omp_get_thread_num(), T = omp_get_num_threads();
        if (t == 0) team = T;
        for (int r = 1; r <= rounds; r++) {
            __atomic_store_n(&slot[t], r * 8 + t, __ATOMIC_RELAXED);
            PAR_SYNC(nth);
            for (int k = 0; k < T; k++)
                wrong[t] += __atomic_load_n(&slot[k], __ATOMIC_RELAXED) != r * 8 + k;
            PAR_SYNC(nth);
        }
    });
    yields = par_yield_count() - yields;
    int bad = 0;
    for (int t = 0; t < 8; t++) bad += wrong[t];
    CHECK(team == nth, "team of %d threads asked for %d", team, nth);
    CHECK(bad == 0, "%d of %d reads saw another round's slot", bad, team * team * rounds);
    long procs = sysconf(_SC_NPROCESSORS_ONLN);
    if (nth > procs) CHECK(yields > 0, "%d threads on %ld processors never yielded", nth, procs);
#else
    (void)nth;
    (void)rounds;
#endif
}
static void spin_barrier_orders_writes_2_threads(void) { spin_barrier_orders_writes(2, 20000); }
/* four threads on the two cores of the CI machine: the waiting ones yield */
static void spin_barrier_orders_writes_4_threads(void) { spin_barrier_orders_writes(4, 300); }

int main(void)
{
    RUN(cut_shares_cover_the_range_once);
    RUN(spin_barrier_orders_writes_2_threads);
    RUN(spin_barrier_orders_writes_4_threads);
    TESTS_DONE();
}
