# tests/bench/common.sh - what tests/bench.sh, tests/bench_pad.sh and
# tests/bench_instructions.sh share
# (sourced): the figure model of the active workloads, reading a run's
# loop time from vmsim's summary line, the level simd=auto takes, and the
# median.

# the figure model in the plastic regime: P0 = -0.5, m = -1,
# alpha = beta = -sqrt(2.4), t2_area = 0.001, frames and series off
AB=$(awk 'BEGIN { printf "%.17g", -sqrt(2.4) }')
MODEL="alpha=$AB beta=$AB P0=-0.5 m=-1 t2_area=0.001 frame_every=1e9 series_every=1e9"

# "STEPS SECONDS" of one run's loop, from vmsim's summary line "K steps
# in S s (U us/step": K and K U / 1e6 (finer than the rounded S); fails
# when the line is missing
loop_time() {
    awk '/ steps in / { for (i = 1; i <= NF; i++) if ($i == "steps" && $(i+1) == "in") { k = $(i-1); u = $(i+4) } }
         END { sub(/^\(/, "", u); if (k > 0) printf "%d %.9g\n", k, 1e-6 * k * u; else exit 1 }' "$1" ||
        { echo "bench: no summary line in $1:" >&2; cat "$1" >&2; exit 1; }
}

# the level simd=auto takes for the vmsim command "$@" (vmsim --version)
simd_auto() { "$@" --version 2>/dev/null | sed -n 's/.*simd=auto is \([a-z0-9]*\).*/\1/p'; }

# the median of the numbers on standard input, one a line
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]) }'; }
