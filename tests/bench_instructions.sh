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
. "$(dirname "$0")/bench/common.sh"   # MODEL (bench (a)'s), simd_auto
$BIN/vmsim N=1000 seed=1 t_end=0 out=$T/relaxed.h5 quiet=1
# count STEPS SIMD: instructions of a run of STEPS steps at vector level SIMD
# (simd.h); a run that fails (valgrind cannot run AVX-512) stops the script
count() {
    valgrind --tool=callgrind --callgrind-out-file=$T/cg.$1.$2 $BIN/vmsim init=$T/relaxed.h5 \
        $MODEL simd=$2 t_end=$(awk -v s=$1 'BEGIN { print s * 0.02 }') out=$T/run.h5 quiet=1 \
        >$T/vg 2>&1 || { echo "bench_instructions: vmsim simd=$2 failed under valgrind:" >&2; tail -3 $T/vg >&2; exit 1; }
    awk '/Collected/ { print $4 }' $T/vg
}
# simd=auto is the widest level valgrind's processor reports (AVX2: it runs
# no AVX-512), so the first row counts the vector path; the second the
# baseline
auto=$(simd_auto valgrind $BIN/vmsim)
for simd in auto base; do
    n1=$(count 1000 $simd)
    n0=$(count 0 $simd)
    awk -v a=$n1 -v b=$n0 -v s="$simd" -v w="$auto" 'BEGIN { printf "(a) N = 1000, 1000 steps, simd=%s%s: %.4g instructions, %.1f per vertex-step\n", s, s == "auto" ? " (" w " under valgrind)" : "", a - b, (a - b) / 2e6 }'
done
callgrind_annotate $T/cg.1000.auto 2>/dev/null | awk '/file:function/ { f = 1; next } f && NF && !/^-/ && n++ < 10'
