#!/bin/bash
# A short active run under valgrind: no invalid access, no leak.
set -u
BIN=${BIN:-bin}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
if [ "${SAN:-}" = 1 ]; then exit 0; fi   # ASan binaries do not run under valgrind
valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=9 \
    "$BIN/vmsim" N=100 alpha=-1.5 beta=-1.5 t_end=2 out=$T/v.h5 quiet=1 >$T/log 2>&1
rc=$?
if [ $rc -eq 0 ] && grep -q "ERROR SUMMARY: 0 errors" $T/log; then
    echo "PASS: valgrind.sh:vmsim_short_run_clean"
else
    echo "FAIL: valgrind.sh:vmsim_short_run_clean: rc=$rc"
    grep -E "ERROR SUMMARY|lost:|Invalid" $T/log | sed 's/^/  /'
fi
