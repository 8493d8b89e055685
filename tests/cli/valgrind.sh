#!/bin/bash
# A short active run under valgrind: no invalid access, no leak.  The
# sanitizer build (SAN=1) cannot run under valgrind; there the same run is
# checked by ASan and LeakSanitizer themselves, so the check is counted in
# both builds.
set -u
BIN=${BIN:-bin}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
run=("$BIN/vmsim" N=100 alpha=-1.5 beta=-1.5 t_end=2 out=$T/v.h5 quiet=1)
if [ "${SAN:-}" = 1 ]; then
    "${run[@]}" >$T/log 2>&1
    rc=$?
    clean() { [ $rc -eq 0 ] && ! grep -qE "Sanitizer|runtime error" $T/log; }
    what="ERROR|Sanitizer|runtime error"
else
    valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=9 \
        "${run[@]}" >$T/log 2>&1
    rc=$?
    clean() { [ $rc -eq 0 ] && grep -q "ERROR SUMMARY: 0 errors" $T/log; }
    what="ERROR SUMMARY|lost:|Invalid"
fi
if clean; then
    echo "PASS: valgrind.sh:vmsim_short_run_clean"
else
    echo "FAIL: valgrind.sh:vmsim_short_run_clean: rc=$rc"
    grep -E "$what" $T/log | head -20 | sed 's/^/  /'
fi
