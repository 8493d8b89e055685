#!/bin/bash
# CLI contract of bin/vmmeanfield: --help, exit codes, the table's shape.
set -u
BIN=${BIN:-bin}
P=$BIN/vmmeanfield
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
ok() { if eval "$2"; then echo "PASS: vmmeanfield.sh:$1"; else echo "FAIL: vmmeanfield.sh:$1"; fi; }

"$P" --help >"$t/help" 2>&1; rc=$?
ok help "[ $rc -eq 0 ] && grep -q ab_step '$t/help' && grep -q 'P0 *-0.5' '$t/help'"

"$P" bogus=1 >"$t/out" 2>"$t/err"; rc=$?
ok bad_key "[ $rc -eq 2 ] && [ \$(wc -l <'$t/err') -eq 1 ] && grep -q '^vmmeanfield: bogus:' '$t/err' && [ ! -s '$t/out' ]"

"$P" m=1x >"$t/out" 2>"$t/err"; rc=$?
ok bad_number "[ $rc -eq 2 ] && [ \$(wc -l <'$t/err') -eq 1 ] && grep -q '^vmmeanfield: m:' '$t/err' && [ ! -s '$t/out' ]"

"$P" ab_min=-1 >"$t/out" 2>"$t/err"; rc=$?
ok negative_ab "[ $rc -eq 2 ] && grep -q 'ab_min' '$t/err'"

"$P" ab_step=0 >"$t/out" 2>"$t/err"; rc=$?
ok zero_step "[ $rc -eq 2 ] && grep -q 'ab_step' '$t/err'"

"$P" n=2.5 >"$t/out" 2>"$t/err"; rc=$?
ok bad_n "[ $rc -eq 2 ] && grep -q '^vmmeanfield: n:' '$t/err'"

# a free-standing (Kp = 0) tissue cannot balance the active stress: exit 3, nothing on stdout
"$P" Kp=0 ab_min=2 ab_max=2 >"$t/out" 2>"$t/err"; rc=$?
ok numerics_fail "[ $rc -eq 3 ] && grep -q 'ab=2' '$t/err' && [ ! -s '$t/out' ]"

"$P" m=-1 ab_step=0.1 >"$t/out" 2>"$t/err"; rc=$?
ok table "[ $rc -eq 0 ] && [ ! -s '$t/err' ] \
    && [ \"\$(grep -v '^#' '$t/out' | head -1)\" = \"\$(printf 'ab\talpha\tbeta\tq\ts\tlambda_x')\" ] \
    && [ \$(grep -vc '^#' '$t/out') -eq 32 ] && grep -q '^# parameters: m=-1 ' '$t/out'"
ok grid_ends "grep -v '^#' '$t/out' | sed -n '2p;\$p' | cut -f1 | tr '\n' ' ' | grep -qx '0 3 '"
# q column: 0 through ab = 1, then sqrt((ab - 1)/2)
ok q_column "grep -v '^#' '$t/out' | awk -F'\t' 'NR > 1 { e = (\$1 <= 1) ? \$4 : \$4 - sqrt((\$1 - 1) / 2); if (e < 0) e = -e; if (e > 1e-11) bad++ } END { exit bad > 0 }'"

"$P" n=4 ab_min=1 ab_max=2 >"$t/out" 2>&1; rc=$?
ok n_points "[ $rc -eq 0 ] && [ \"\$(grep -v '^#' '$t/out' | cut -f1 | tail -n +2 | tr '\n' ' ')\" = '1 1.33333333333 1.66666666667 2 ' ]"
