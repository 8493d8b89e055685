#!/bin/bash
# make check-large: large tissues start.  Not part of `make check` (tens of
# minutes of CPU).  For N = 4e4 with seeds 1-4 and N = 1e5 with seed 1, the
# default initialisation (random Voronoi tissue, relaxation with the tiny
# cells extruded, relax_t2_area = 0.001) must end with exit 0 and a valid tissue
# with no twisted cell (`vmanalyze check`), and 20 active steps of the
# figure model must follow.  Before relax_t2_area, N = 4e4 and 1e5 with seed
# 1 ended in an inverted cell during the relaxation (exit 3).
# Prints "PASS: name" / "FAIL: name" lines and "N passed, N failed".
set -u
cd "$(dirname "$0")/.."
BIN=${BIN:-bin}
T=$(mktemp -d "${TMPDIR:-/tmp}/vmlarge.XXXXXX")
trap 'rm -rf "$T"' EXIT
AB=$(awk 'BEGIN { printf "%.17g", -sqrt(2.4) }')
pass=0; fail=0
ok() { echo "PASS: large.sh:$1"; pass=$((pass + 1)); }
bad() { echo "FAIL: large.sh:$1: $2"; fail=$((fail + 1)); }
start() {  # start N SEED
    local name=N$1_s$2 t0=$SECONDS
    if ! $BIN/vmsim N=$1 seed=$2 t_end=0 out=$T/$name.h5 quiet=1 2>$T/$name.log; then
        bad $name "relaxation failed: $(tail -1 $T/$name.log)"; return
    fi
    if ! $BIN/vmanalyze check $T/$name.h5 >$T/$name.check 2>&1; then
        bad $name "vmanalyze check: $(tail -1 $T/$name.check)"; return
    fi
    if ! grep -q '^# total: 0 twisted cells' $T/$name.check; then
        bad $name "twisted cells: $(tail -1 $T/$name.check)"; return
    fi
    if ! $BIN/vmsim init=$T/$name.h5 alpha=$AB beta=$AB P0=-0.5 m=-1 t2_area=0.001 t_end=0.4 \
         out=$T/${name}_run.h5 quiet=1 2>$T/$name.run.log; then
        bad $name "active steps failed: $(tail -1 $T/$name.run.log)"; return
    fi
    ok "$name ($((SECONDS - t0)) s)"
    rm -f $T/$name.h5 $T/${name}_run.h5
}
for s in 1 2 3 4; do start 40000 $s; done
start 100000 1
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
