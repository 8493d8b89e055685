#!/bin/bash
# Run every test: unit-test programs, CLI tests, the figure regression gate.
# Each prints lines "PASS: name" / "FAIL: name"; this script counts them and
# ends with "N passed, N failed".  A program that crashes counts as a failure.
# Environment: BIN (programs), BUILD (test programs), CHECK_FIGURES=0 to skip
# the figure gate.
set -u
cd "$(dirname "$0")/.."
BIN=${BIN:-bin}
BUILD=${BUILD:-build/opt}
export BIN BUILD
log=$(mktemp)
trap 'rm -f "$log"' EXIT
crashed=0

run_one() {
    local name=$1; shift
    local out rc
    out=$("$@" 2>&1); rc=$?
    printf '%s\n' "$out" | tee -a "$log" | grep -v '^PASS' || true
    if [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q '^FAIL'; then
        echo "FAIL: $name exited with status $rc" | tee -a "$log"
    fi
}

# a unit test that hangs (a broken barrier, say) fails instead of holding CI
for t in "$BUILD"/tests/test_*; do
    [ -x "$t" ] || continue
    run_one "$(basename "$t")" timeout 900 "$t"
done
for t in tests/cli/*.sh; do
    [ -f "$t" ] || continue
    run_one "$(basename "$t")" bash "$t"
done
if [ "${CHECK_FIGURES:-1}" != 0 ] && [ -f tests/figures.sh ]; then
    run_one figures.sh bash tests/figures.sh
fi
pass=$(grep -c '^PASS' "$log")
fail=$(grep -c '^FAIL' "$log")
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
