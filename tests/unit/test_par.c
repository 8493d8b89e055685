/* par.h: the shares cut at given points cover the range once, and the
 * spin barrier of PAR_SYNC orders a team's writes (with more threads than
 * the machine has cores too, where it must yield). */
#include "testlib.h"

#include "par.h"

#include <stdlib.h>

/* Every index of 0..n-1 in exactly one thread's share, the shares in
 * thread order, each starting at its cut (clamped to n). */
static void cut_shares_cover_the_range_once(void)
{
#ifdef _OPENMP
    const int n = 1000;
    int split[4] = {0, 100, 900, 1200};  /* the last cut beyond n, as removals leave it */
    int *seen = calloc((size_t)n, sizeof(int)), lo_of[3] = {-1, -1, -1}, hi_of[3] = {-1, -1, -1};
    int got = 0;
#pragma omp parallel num_threads(3)
    {
        int lo, hi, t = omp_get_thread_num();
        par_share_at(n, split, &lo, &hi);
        lo_of[t] = lo;
        hi_of[t] = hi;
        for (int i = lo; i < hi; i++) seen[i]++;
#pragma omp atomic
        got += omp_get_num_threads();
    }
    if (got != 9) {  /* a smaller team: the check needs three threads */
        CHECK(got == 9, "team of %d threads asked for 3", got);
        free(seen);
        return;
    }
    int bad = 0;
    for (int i = 0; i < n; i++) bad += seen[i] != 1;
    CHECK(bad == 0, "%d indices in no share or in two", bad);
    CHECK(lo_of[0] == 0 && hi_of[0] == 100 && lo_of[1] == 100 && hi_of[1] == 900 &&
              lo_of[2] == 900 && hi_of[2] == n,
          "shares [%d,%d) [%d,%d) [%d,%d)", lo_of[0], hi_of[0], lo_of[1], hi_of[1], lo_of[2],
          hi_of[2]);
    free(seen);
#endif
}

/* Rounds of: each thread writes its slot, PAR_SYNC, each reads every
 * slot, PAR_SYNC.  A barrier that let a thread through early would show a
 * slot of the round before (or after). */
static void spin_barrier_orders_writes(int nth, int rounds)
{
#ifdef _OPENMP
    int slot[8] = {0}, wrong[8] = {0}, team = 0;
#pragma omp parallel num_threads(nth)
    {
        int t = omp_get_thread_num(), T = omp_get_num_threads();
        if (t == 0) team = T;
        for (int r = 1; r <= rounds; r++) {
            __atomic_store_n(&slot[t], r * 8 + t, __ATOMIC_RELAXED);
            PAR_SYNC(nth);
            for (int k = 0; k < T; k++)
                wrong[t] += __atomic_load_n(&slot[k], __ATOMIC_RELAXED) != r * 8 + k;
            PAR_SYNC(nth);
        }
    }
    int bad = 0;
    for (int t = 0; t < 8; t++) bad += wrong[t];
    CHECK(team == nth, "team of %d threads asked for %d", team, nth);
    CHECK(bad == 0, "%d of %d reads saw another round's slot", bad, team * team * rounds);
#else
    (void)nth;
    (void)rounds;
#endif
}
static void spin_barrier_orders_writes_2_threads(void) { spin_barrier_orders_writes(2, 20000); }
/* four threads on the two cores of the CI machine: the waiting ones must yield */
static void spin_barrier_orders_writes_4_threads(void) { spin_barrier_orders_writes(4, 300); }

int main(void)
{
    RUN(cut_shares_cover_the_range_once);
    RUN(spin_barrier_orders_writes_2_threads);
    RUN(spin_barrier_orders_writes_4_threads);
    TESTS_DONE();
}
