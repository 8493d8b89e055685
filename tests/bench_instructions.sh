#!/bin/bash
# make bench-instructions: instructions per vertex-step of bench workload (a),
# counted by valgrind's callgrind (exact and repeatable on a busy machine,
# unlike times).  Never part of `make check`.
#
# (a) is the figure model at N = 1000, alpha beta = 2.4 (tests/bench.sh);
# the count is that of 1000 steps minus that of a 0-step run from the same
# relaxed tissue (start-up and output), divided by 1000 steps x V = 2000.
# Prints the count and where it goes (callgrind_annotate, top functions).
set -eu
BIN=${1:-bin}
command -v valgrind >/dev/null || { echo "bench_instructions: valgrind is not installed" >&2; exit 2; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
AB=$(awk 'BEGIN { printf "%.17g", -sqrt(2.4) }')
MODEL="alpha=$AB beta=$AB P0=-0.5 m=-1 t2_area=0.001 frame_every=1e9 series_every=1e9"
$BIN/vmsim N=1000 seed=1 t_end=0 out=$T/relaxed.h5 quiet=1
count() {  # count STEPS: instructions of a run of STEPS steps
    valgrind --tool=callgrind --callgrind-out-file=$T/cg.$1 $BIN/vmsim init=$T/relaxed.h5 $MODEL \
        t_end=$(awk -v s=$1 'BEGIN { print s * 0.02 }') out=$T/run.h5 quiet=1 2>&1 |
        awk '/Collected/ { print $4 }'
}
n1=$(count 1000)
n0=$(count 0)
awk -v a=$n1 -v b=$n0 'BEGIN { printf "(a) N = 1000, 1000 steps: %.4g instructions, %.1f per vertex-step\n", a - b, (a - b) / 2e6 }'
callgrind_annotate $T/cg.1000 2>/dev/null | awk '/file:function/ { f = 1; next } f && NF && !/^-/ && n++ < 10'
