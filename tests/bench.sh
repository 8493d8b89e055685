#!/bin/bash
# make bench: speed of the step loop.  Never part of `make check`.
#
# Workloads (every active one is the figure model: P0 = -0.5, m = -1,
# alpha = beta = -sqrt(2.4), t2_area = 0.001, frames and series off):
#   (a) N = 1000, 1e5 steps, 1 thread          the paper-scale unit of work
#   (b) passive N = 1000, Ka = Kp = 1, P0 = 3.8, 1e4 steps, 1 thread
#   (c) N = 1e4 and 1e5, 1 thread              scaling with N (memory locality)
#   (d) N = 1e4, 2 threads                     the threads= key
# Each time is the median of BENCH_REPS pairs of runs (default 3); ns/vertex-step
# divides by V = 2N.  A run's time per step is that of its step loop
# alone: the difference between a run of STEPS steps and one of STEPS/5
# from the same tissue, divided by the difference in steps, so that what
# a run pays once (the first and last frames, the series rows, the first
# touch of the step's tables) cancels; at N = 1e5 that is about 0.5 s, a
# tenth of the 500 steps' time.  The last column is the long run's own
# average (the whole loop's time over its steps), the measure of the
# tables up to 6cabcf6's.  The tissues for (c, d) are relaxed only loosely
# (relax_ftol = 0.01): the speed of a step does not depend on it.
# Prints one table, then the peak memory of N = 1e5 while building the
# tissue and while stepping (GNU time's maximum resident set size), and
# one core's memory bandwidth (BENCH_STREAM: tests/bench/stream.c, which
# make bench builds) and the cost of a load whose page translation the TLB
# does not hold, over spans of 4 to 64 MB (BENCH_PAGES: tests/bench/pages.c),
# and what two threads pay to share data (BENCH_CORES: tests/bench/cores.c),
# and each core's speed before and after the table (core_speeds below).
# The relaxed tissues (building the N = 1e5 one takes most of the bench's
# time) and their build's peak memory are kept in BENCH_CACHE (default
# build/bench-cache), under the binary's checksum, so that running the bench
# again on the same build only steps; BENCH_CACHE=off builds them afresh.
set -eu
BIN=${1:-bin}
REPS=${BENCH_REPS:-3}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
CACHE=${BENCH_CACHE:-build/bench-cache}
if [ "$CACHE" = off ]; then
    TIS=$T
else
    # one build's tissues at a time: another build's are dropped
    KEY=$(sha256sum "$BIN/vmsim" | cut -c1-16)
    TIS=$CACHE/$KEY
    mkdir -p "$TIS"
    find "$CACHE" -mindepth 1 -maxdepth 1 ! -name "$KEY" -exec rm -rf {} +
fi
. "$(dirname "$0")/bench/common.sh"   # MODEL, loop_time, median, simd_auto
TIME=/usr/bin/time
[ -x $TIME ] || TIME=

# relaxed tissue of N cells (loosely relaxed above N = 1000)
tissue() {
    local N=$1 extra=""
    [ "$N" -gt 1000 ] && extra="relax_ftol=0.01"
    [ -f $TIS/relaxed$N.h5 ] && return
    ${TIME:+$TIME -f %M -o $TIS/mem_build$N} \
        $BIN/vmsim N=$N seed=1 t_end=0 $extra out=$TIS/building$N.h5 quiet=1
    mv $TIS/building$N.h5 $TIS/relaxed$N.h5
}

# row NAME N THREADS STEPS ARGS...: median us/step of the step loop over REPS runs
row() {
    local name=$1 N=$2 th=$3 steps=$4; shift 4
    tissue $N
    local tend
    tend=$(awk -v s=$steps 'BEGIN { print s * 0.02 }')
    local tshort long short
    tshort=$(awk -v s=$steps 'BEGIN { print s / 5 * 0.02 }')
    for r in $(seq $REPS); do
        ${TIME:+$TIME -f %M -o $T/mem_run$N} $BIN/vmsim init=$TIS/relaxed$N.h5 "$@" threads=$th \
            t_end=$tend out=$T/run.h5 2>$T/log || { cat $T/log >&2; exit 1; }
        $BIN/vmsim init=$TIS/relaxed$N.h5 "$@" threads=$th \
            t_end=$tshort out=$T/run.h5 2>$T/log_short || { cat $T/log_short >&2; exit 1; }
        # the loop's time per step, then the long run's own average over
        # its whole loop (the measure up to 6cabcf6's table), kept beside it
        long=$(loop_time $T/log)
        short=$(loop_time $T/log_short)
        echo "$long $short" |
            awk '{ printf "%.9g %.9g\n", 1e6 * ($2 - $4) / ($1 - $3), 1e6 * $2 / $1 }'
    done >$T/times
    local whole
    whole=$(awk '{ print $2 }' $T/times | median)
    awk '{ print $1 }' $T/times | median | awk -v n="$name" -v N=$N -v th=$th -v w=$whole '
        { printf "%-30s %7d %7d %12.2f %14.2f %18.2f\n", n, N, th, $1, 1e3 * $1 / (2 * N), w }'
}

# each core's speed, before the table and after it: 5000 steps of (a)
# pinned to the core, us/step of the whole loop.  On the project's virtual
# machine the host at times takes one core for minutes (2026-12-22: core 0
# ran (a) at 50-55 us/step against core 1's 32, then both at 32), and the
# guest sees no steal time, so this is how a table learns that its rows
# may not compare
core_speeds() {
    command -v taskset >/dev/null || return 0
    tissue 1000
    local c
    for c in $(seq 0 $(( $(nproc) - 1 ))); do
        taskset -c $c $BIN/vmsim init=$TIS/relaxed1000.h5 $MODEL t_end=100 out=$T/core.h5 \
            2>$T/log_core || { cat $T/log_core >&2; exit 1; }
        loop_time $T/log_core | awk '{ printf " %.2f", 1e6 * $2 / $1 }'
    done
}
speeds_before=$(core_speeds)
printf "%-30s %7s %7s %12s %14s %18s\n" workload N threads us/step ns/vertex-step "whole-loop us/step"
row "(a) active ab=2.4" 1000 1 100000 $MODEL
row "(b) passive P0=3.8 Kp=1" 1000 1 10000 Ka=1 Kp=1 P0=3.8 alpha=0 beta=0 \
    frame_every=1e9 series_every=1e9
row "(c) active ab=2.4" 10000 1 5000 $MODEL
row "(c) active ab=2.4" 100000 1 500 $MODEL
row "(d) active ab=2.4" 10000 2 5000 $MODEL
if [ -n "$TIME" ] && [ -s $TIS/mem_build100000 ]; then
    echo "peak memory N=100000: building the tissue $(( $(cat $TIS/mem_build100000) / 1024 )) MB," \
         "stepping $(( $(cat $T/mem_run100000) / 1024 )) MB"
else
    echo "peak memory: not measured (GNU time, package 'time', measures it; a tissue kept in" \
         "$CACHE from a run without it needs BENCH_CACHE=off)"
fi
# one core's memory bandwidth: at N = 1e5 the step's tables (most of the
# stepping memory above) are far larger than the caches, and each step
# streams them at least once, so (stepping memory) / (bandwidth) bounds
# a step from below there
if [ -n "${BENCH_STREAM:-}" ] && [ -x "$BENCH_STREAM" ]; then
    echo "memory bandwidth, one core (triad, 3 x 256 MB arrays, best of 10): $($BENCH_STREAM) GB/s"
fi
# the cost of a load whose page translation the TLB does not hold: on the
# project's machine its reach (about 16 MB) holds the step's tables of N =
# 1e4 (about 7 MB), not those of 1e5 (about 70 MB)
if [ -n "${BENCH_PAGES:-}" ] && [ -x "$BENCH_PAGES" ]; then
    echo "page translation (tests/bench/pages.c): $($BENCH_PAGES)"
fi
# what the two threads of (d) pay to share one tissue: each line of the
# other thread's share that a stage reads, and each system call (libgomp's
# fork and join of each parallel region make one; the barriers spin)
if [ -n "${BENCH_CORES:-}" ] && [ -x "$BENCH_CORES" ]; then
    echo "two cores (tests/bench/cores.c): $($BENCH_CORES)"
fi
speeds_after=$(core_speeds)
if [ -n "$speeds_before" ]; then
    echo "each core's speed (5000 steps of (a) pinned to it, us/step; core 0 first): before the table$speeds_before, after it$speeds_after"
    echo "$speeds_before $speeds_after" | awk '{ lo = hi = $1; for (i = 2; i <= NF; i++) { if ($i < lo) lo = $i; if ($i > hi) hi = $i }
        if (hi > 1.15 * lo) printf "warning: the cores ran at speeds %.2fx apart: the host took one of them for a while (the guest sees no steal time); rows of this table may not compare with other tables\n", hi / lo }'
fi
simd=$(simd_auto "$BIN/vmsim")
echo "machine: $(nproc) cores, $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo), load $(cut -d' ' -f1-3 /proc/loadavg), simd=auto is ${simd:-?}"
