#!/bin/bash
# make bench-pad: where the step kernels should sit (src/core/kernels.ld).
#
# The kernels' section starts at a page; KERNEL_PAD bytes before the first
# kernel shift them all.  Which shift runs fastest is found by measuring,
# not by a rule: on the project's machine the time of bench (a) moves by up
# to 15 % with the kernels' offset within the 64-byte lines, periodic in
# 64 bytes (docs/PERFORMANCE.md, sessions 14 and 15).  So after a change to
# any kernel (it moves the ones linked after it), run this and set the
# Makefile's KERNEL_PAD to the fastest row; the change of KERNEL_PAD and
# the table go in the commit.
#
# Method: the program is linked once per pad (0, 16, 32, 48: the period)
# into a scratch directory, with the objects of the build.  Each is timed
# on bench (a)'s workload (the figure model, N = 1000, one thread, pinned
# to one core when taskset exists): the marginal time of a step, a run of
# LONG steps minus one of LONG/10 from the same relaxed tissue, so that
# what a run pays once cancels.  The pads take turns, REPS rounds
# (BENCH_PAD_REPS, default 5), so that the machine's drift between hours
# falls on all of them alike; each row is the median over the rounds.
#
# Usage (from the Makefile): tests/bench_pad.sh BIN LINK...  where LINK is
# the link command without its pad and output (the script appends
# -Wl,--defsym=KERNEL_PAD=P -o FILE).
set -eu
BIN=$1; shift
REPS=${BENCH_PAD_REPS:-5}
LONG=20000
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
PADS="0 16 32 48"
for p in $PADS; do "$@" -Wl,--defsym=KERNEL_PAD=$p -o $T/vmsim$p; done
. "$(dirname "$0")/bench/common.sh"   # MODEL (bench (a)'s), loop_time, median
PIN=""
command -v taskset >/dev/null && PIN="taskset -c 0"
$BIN/vmsim N=1000 seed=1 t_end=0 out=$T/relaxed.h5 quiet=1

# the step loop's seconds of one run of S steps
loop_s() {
    $PIN "$1" init=$T/relaxed.h5 $MODEL t_end=$(awk -v s=$2 'BEGIN { print s * 0.02 }') \
        out=$T/run.h5 2>$T/log || { cat $T/log >&2; exit 1; }
    local t
    t=$(loop_time $T/log) || exit 1
    echo "${t#* }"
}
for r in $(seq $REPS); do
    for p in $PADS; do
        long=$(loop_s $T/vmsim$p $LONG)
        short=$(loop_s $T/vmsim$p $((LONG / 10)))
        echo "$p $(awk -v a=$long -v b=$short -v n=$LONG 'BEGIN { printf "%.4f", 1e6 * (a - b) / (0.9 * n) }')"
    done
done >$T/times
printf "%-10s %12s %14s   %s\n" KERNEL_PAD us/step ns/vertex-step "every round"
for p in $PADS; do
    all=$(awk -v p=$p '$1 == p { print $2 }' $T/times | sort -g | awk '{ printf " %.2f", $1 }')
    m=$(awk -v p=$p '$1 == p { print $2 }' $T/times | median)
    awk -v p=$p -v m=$m -v all="$all" 'BEGIN { printf "%-10s %12.2f %14.2f  %s\n", p, m, 1e3 * m / 2000, all }'
done
# the kernels' section and its first function, at pad 0
sec=$(readelf -SW $T/vmsim0 | awk '$2 == ".text.vmstep" { print $4; exit }')
first=$(nm $T/vmsim0 | awk -v a="$sec" '$1 == a && $2 ~ /^[tT]$/ { print $3; exit }')
echo "kernels' section at 0x${sec#"${sec%%[!0]*}"} (pad 0), first kernel: ${first:-none}"
