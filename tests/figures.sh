#!/bin/bash
# The figure regression gate (run by tests/run.sh, i.e. `make check`).
#
# For every figure a recipe registers (FIGURES += figN in recipes/figN.mk):
#   1. `make figN-data SCALE=quick DATA_DIR=<scratch>/data RUN_DIR=<scratch>/runs`:
#      the figure's data computed afresh, simulations included, in a scratch
#      directory (committed data/ is untouched).  Fresh runs are the point:
#      runs depend on bin/vmsim order-only, so cached ones would hide a change
#      in the simulator.  GATE_RUN_DIR=data/runs/quick reuses cached runs
#      instead (faster while working on analysis or plots; not a real check);
#   2. each reference file data/reference/quick/figN/*.tsv is compared with
#      its new counterpart by bin/vmtsvcmp, with the tolerances the recipe
#      declares in figN_TOL (unlisted columns exact); '#' provenance lines are
#      ignored.  A new file with no reference, or a reference with no new file,
#      fails;
#   3. `make figN SCALE=quick` into the scratch directory, so a broken plot
#      script fails too.
# Prints "PASS: figures:figN/FILE" / "FAIL: ..." lines, with details indented.
# A figure without a reference directory fails (make update-reference).
#
# Environment: BIN, SAN (from tests/run.sh), GATE_JOBS (make -j, default 2),
# GATE_FIGS (only these figures), GATE_RUN_DIR (see 1), GATE_KEEP=1 (keep the
# scratch directory).
set -u
cd "$(dirname "$0")/.."
BIN=${BIN:-bin}
SAN=${SAN:-}
# a sub-make of its own: not the parent's jobserver, flags or command-line variables
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
mk() { make --no-print-directory -s SAN="$SAN" "$@"; }

scratch=$(mktemp -d "${TMPDIR:-/tmp}/vmgate.XXXXXX")
if [ "${GATE_KEEP:-0}" = 1 ]; then
    echo "  figures.sh: scratch directory kept: $scratch"
else
    trap 'rm -rf "$scratch"' EXIT
fi

if ! figs=$(mk print-figures 2>"$scratch/print.log"); then
    echo "FAIL: figures: make print-figures failed"
    sed 's/^/  /' "$scratch/print.log"
    exit 1
fi
figs=${GATE_FIGS:-$figs}
if [ -z "$figs" ]; then
    echo "FAIL: figures: no figure recipes registered (FIGURES is empty)"
    exit 1
fi

if ! mk "$BIN/vmtsvcmp" >"$scratch/build.log" 2>&1; then
    echo "FAIL: figures: cannot build $BIN/vmtsvcmp"
    sed 's/^/  /' "$scratch/build.log" | tail -20
    exit 1
fi

for f in $figs; do
    ref=data/reference/quick/$f
    new=$scratch/data/$f
    if [ ! -d "$ref" ]; then
        echo "FAIL: figures:$f: no reference data in $ref (run: make update-reference FIGS=$f)"
        continue
    fi
    t0=$(date +%s)
    if ! mk -j"${GATE_JOBS:-2}" "$f-data" SCALE=quick DATA_DIR="$scratch/data" \
            RUN_DIR="${GATE_RUN_DIR:-$scratch/runs}" >"$scratch/$f.log" 2>&1; then
        echo "FAIL: figures:$f: make $f-data SCALE=quick failed"
        sed 's/^/  /' "$scratch/$f.log" | tail -20
        continue
    fi
    t1=$(date +%s)
    tol=$(mk "print-tol-$f")
    for r in "$ref"/*.tsv; do
        [ -e "$r" ] || { echo "FAIL: figures:$f: $ref holds no .tsv"; break; }
        name=$(basename "$r")
        if [ ! -f "$new/$name" ]; then
            echo "FAIL: figures:$f/$name: not produced by make $f-data"
            continue
        fi
        # shellcheck disable=SC2086  # tol is a list of tol.COL=... words
        if out=$("$BIN/vmtsvcmp" ref="$r" new="$new/$name" $tol 2>&1); then
            echo "PASS: figures:$f/$name"
        else
            echo "FAIL: figures:$f/$name differs from $r${tol:+ (tolerances: $tol)}"
            printf '%s\n' "$out"
        fi
    done
    for n in "$new"/*.tsv; do
        [ -e "$n" ] || continue
        [ -f "$ref/$(basename "$n")" ] ||
            echo "FAIL: figures:$f/$(basename "$n"): no reference (run: make update-reference FIGS=$f)"
    done
    if mk "$f" SCALE=quick DATA_DIR="$scratch/data" FIG_DIR="$scratch/figures" \
            RUN_DIR="${GATE_RUN_DIR:-$scratch/runs}" \
            >"$scratch/$f.plot.log" 2>&1 &&
       [ -s "$scratch/figures/$f.pdf" ] && [ -s "$scratch/figures/$f.png" ]; then
        echo "PASS: figures:$f plots (data $((t1 - t0)) s)"
    else
        echo "FAIL: figures:$f: make $f SCALE=quick did not produce the PDF and PNG"
        sed 's/^/  /' "$scratch/$f.plot.log" | tail -20
    fi
done
exit 0
