#!/bin/bash
# make bench: speed of the step loop, one core.
#  (a) the paper's model in the plastic regime: N=1000, P0=-0.5,
#      alpha=beta=-sqrt(2.4), m=-1, 1e5 steps from the relaxed tissue
#  (b) a passive workload: N=1000, Ka=1, Kp=1, P0=3.8, alpha=beta=0, 1e4 steps
# Prints microseconds per step and nanoseconds per vertex-step (V = 2N).
set -eu
BIN=${1:-bin}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
N=1000
STEPS_A=${BENCH_STEPS_A:-100000}
STEPS_B=${BENCH_STEPS_B:-10000}
$BIN/vmsim N=$N seed=1 t_end=0 out=$T/relaxed.h5 quiet=1
a=$(awk 'BEGIN { printf "%.17g", -sqrt(2.4) }')
report() {
    local name=$1 steps=$2 log=$3
    awk -v name="$name" -v steps="$steps" -v V=$((2 * N)) '
        /us\/step/ { for (i = 1; i <= NF; i++) if ($i == "steps" && $(i+1) == "in") secs = $(i+2) }
        END { us = 1e6 * secs / steps; printf "%-44s %9.2f us/step %8.2f ns/vertex-step\n", name, us, 1e3 * us / V }' "$log"
}
$BIN/vmsim init=$T/relaxed.h5 alpha=$a beta=$a t_end=$(awk "BEGIN{print $STEPS_A*0.02}") \
    frame_every=1e9 series_every=1e9 out=$T/a.h5 2>$T/a.log
report "(a) active, ab=2.4, N=$N, $STEPS_A steps" $STEPS_A $T/a.log
$BIN/vmsim init=$T/relaxed.h5 Ka=1 Kp=1 P0=3.8 alpha=0 beta=0 t_end=$(awk "BEGIN{print $STEPS_B*0.02}") \
    frame_every=1e9 series_every=1e9 out=$T/b.h5 2>$T/b.log
report "(b) passive, P0=3.8 Kp=1, N=$N, $STEPS_B steps" $STEPS_B $T/b.log
grep -h "T1s" $T/a.log $T/b.log | sed 's/^/   /'
