#!/bin/bash
# CLI contract of bin/vmphase and the phase-diagram recipe's helpers: exit
# codes, a synthetic grid whose lines are known in closed form (the same
# diagram as tests/unit/test_phase.c, here through the TSV reader and the
# dev_ref taken from the grid's lowest P0), the power-law fit, and the
# sweep template's init=relaxed_P0.
set -u
BIN=${BIN:-bin}
P=$BIN/vmphase
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
ok() { if eval "$2"; then echo "PASS: vmphase.sh:$1"; else echo "FAIL: vmphase.sh:$1"; fi; }

"$P" --help >"$t/help" 2>&1; rc=$?
ok help "[ $rc -eq 0 ] && grep -q dev_frac '$t/help' && grep -q powerlaw '$t/help'"
"$P" >"$t/out" 2>"$t/err"; rc=$?
ok no_args "[ $rc -eq 2 ] && [ ! -s '$t/out' ]"

# the synthetic diagram: q = 0.1 + 0.4 (ab - 1), T = 0.25 (3.8 - P0),
# dev = D(ab) (1 - 0.5 (P0 + 0.5)) / (1 + 0) with D(ab) = 0.2 + 0.1 ab the
# value at P0 = -0.5 (dev_ref): dev / dev_ref = 0.5 at P0 = 0.5 for every ab;
# v = 5e-4 10^(2 (ab - 2)): SP at ab = 2 in the solid columns P0 = -0.5, 0, 0.5
awk 'BEGIN { OFS = "\t"; print "# synthetic"; print "P0", "alpha_beta", "run_ok", "q", "v", "T", "dev_sigma"
  for (j = 0; j <= 12; j++) for (i = 0; i <= 10; i++) { P0 = -0.5 + 0.5 * i; ab = 0.25 * j
    print P0, ab, 1, 0.1 + 0.4 * (ab - 1), 5e-4 * 10 ^ (2 * (ab - 2)), 0.25 * (3.8 - P0), (0.2 + 0.1 * ab) * (1 - 0.5 * (P0 + 0.5)) } }' > "$t/grid.tsv"
"$P" lines "$t/grid.tsv" >"$t/lines" 2>"$t/err"; rc=$?
ok lines_run "[ $rc -eq 0 ] && [ ! -s '$t/err' ]"
ok lines_IN "awk -F'\t' '\$1 == \"IN\" { n++; if (\$3 != 1.25) bad = 1 } END { exit !(n == 11 && !bad) }' '$t/lines'"
ok lines_G "awk -F'\t' '\$1 == \"G\" { n++; if (\$2 != 3.76) bad = 1 } END { exit !(n == 13 && !bad) }' '$t/lines'"
ok lines_L "awk -F'\t' '\$1 == \"L\" { n++; if (\$2 != 0.5) bad = 1 } END { exit !(n == 8 && !bad) }' '$t/lines'"
ok lines_SP "awk -F'\t' '\$1 == \"SP\" { n++; if (\$3 != 2) bad = 1 } END { exit !(n == 3 && !bad) }' '$t/lines'"
"$P" triple "$t/grid.tsv" >"$t/triple" 2>&1
ok triple "awk -F'\t' '\$1 == \"IN_L\" && \$2 == 0.5 && \$3 == 1.25 { a = 1 } \$1 == \"IN_G\" && \$2 == 3.76 && \$3 == 1.25 { b = 1 } END { exit !(a && b) }' '$t/triple'"
# extended end segments: G only where ab <= 1 (T large above), so the G line
# ends below IN (ab = 1.25) and its end segment is extended to meet it,
# inside the grid
awk -F'\t' 'BEGIN { OFS = "\t" } /^#/ || $1 == "P0" { print; next } { if ($2 > 1) $6 = 1; print }' "$t/grid.tsv" > "$t/gshort.tsv"
"$P" triple "$t/gshort.tsv" >"$t/triple2" 2>&1
ok triple_extrapolated_inside "awk -F'\t' '\$1 == \"IN_G\" && \$2 == 3.76 && \$3 == 1.25 && \$4 == 1 { f = 1 } END { exit !f }' '$t/triple2'"
# IN rising with P0 (q = 0.1 + 0.4 (ab - 1 - 0.5 P0): ab = 1.25 + 0.5 P0) leaves
# the grid (ab <= 3) at P0 = 3.5, before G (3.76): the extended IN meets G at
# ab = 3.13, above the grid, and is refused
awk -F'\t' 'BEGIN { OFS = "\t" } /^#/ || $1 == "P0" { print; next } { $4 = 0.1 + 0.4 * ($2 - 1 - 0.5 * $1); print }' "$t/grid.tsv" > "$t/inslant.tsv"
"$P" triple "$t/inslant.tsv" >"$t/triple3" 2>&1; rc=$?
ok triple_outside_refused "[ $rc -eq 0 ] && awk -F'\t' '\$1 == \"IN_G\" && \$2 == \"nan\" && \$3 == \"nan\" && \$4 == \"outside\" { f = 1 } /^# IN_G: .*outside the grid/ { c = 1 } END { exit !(f && c) }' '$t/triple3'"
"$P" states "$t/grid.tsv" >"$t/states" 2>&1
ok states_rows "[ \$(grep -vc '^#' '$t/states') -eq 144 ]"
ok states_names "awk -F'\t' '!/^#/ && \$1 == 2 && \$2 == 2.5 { s = \$9 } END { exit s != \"liquid\" }' '$t/states'"
ok states_gas "awk -F'\t' '!/^#/ && \$1 == 4 && \$2 == 1 { s = \$9 } END { exit s != \"gas\" }' '$t/states'"
# a cut (one row of the grid) takes dev_ref from the full grid
awk -F'\t' '/^#/ || NR == 2 || $2 == 2.5' "$t/grid.tsv" > "$t/cut.tsv"
"$P" lines "$t/cut.tsv" ref="$t/grid.tsv" >"$t/cutl" 2>&1
ok cut_ref "awk -F'\t' '\$1 == \"L\" && \$2 == 0.5 { f = 1 } END { exit !f }' '$t/cutl'"

# bad input: exit 2, one line on stderr, nothing on stdout
"$P" states "$t/grid.tsv" q_min=x >"$t/out" 2>"$t/err"; rc=$?
ok bad_number "[ $rc -eq 2 ] && [ \$(wc -l <'$t/err') -eq 1 ] && [ ! -s '$t/out' ]"
"$P" states "$t/grid.tsv" bogus=1 >"$t/out" 2>"$t/err"; rc=$?
ok bad_key "[ $rc -eq 2 ] && grep -q bogus '$t/err' && [ ! -s '$t/out' ]"
cut -f1,2,4 "$t/grid.tsv" > "$t/nocol.tsv"
"$P" states "$t/nocol.tsv" >"$t/out" 2>"$t/err"; rc=$?
ok missing_column "[ $rc -eq 2 ] && grep -q 'column' '$t/err' && [ ! -s '$t/out' ]"
{ cat "$t/grid.tsv"; grep -v '^#' "$t/grid.tsv" | sed -n 2p; } > "$t/dup.tsv"
"$P" lines "$t/dup.tsv" >"$t/out" 2>"$t/err"; rc=$?
ok duplicate_point "[ $rc -eq 2 ] && grep -q twice '$t/err' && [ ! -s '$t/out' ]"
"$P" lines "$t/none.tsv" >"$t/out" 2>"$t/err"; rc=$?
ok missing_file "[ $rc -eq 2 ] && [ ! -s '$t/out' ]"

# power law through stdin: y = 3 x^-0.5 exactly
awk 'BEGIN { OFS = "\t"; print "x", "y"; for (i = 1; i <= 6; i++) { x = 0.2 * i; print x, 3 * x ^ -0.5 } }' |
    "$P" powerlaw - x=x y=y >"$t/fit" 2>&1
ok powerlaw "awk -F'\t' '!/^#/ && \$1 == 6 { if ((\$2 + 0.5)^2 < 1e-20 && (\$4 - 3)^2 < 1e-18) f = 1 } END { exit !f }' '$t/fit'"
"$P" powerlaw "$t/fit" x=nope y=p >"$t/out" 2>"$t/err"; rc=$?
ok powerlaw_bad_column "[ $rc -eq 2 ] && [ ! -s '$t/out' ]"

# the sweep template's init=relaxed_P0: the tissue relaxed at the point's own P0
line=$(awk -v sweep=t -v grid='P0=2,ab=1' -v fixed='N=100 seed=3 init=relaxed_P0' -f recipes/sweep_expand.awk </dev/null)
ok init_relaxed_P0 "printf '%s' '$line' | grep -q '|init=@RUN_DIR@/relaxedP02_N100_s3.h5'"
awk -v sweep=t -v grid='ab=1' -v fixed='N=100 init=relaxed_P0' -f recipes/sweep_expand.awk </dev/null >/dev/null 2>"$t/err"; rc=$?
ok init_relaxed_P0_needs_P0 "[ $rc -ne 0 ] && grep -q 'needs N and P0' '$t/err'"

# the sweep template's align_n=N (Fig. S3): align=radius:N, named nN
line=$(awk -v sweep=t -v axes='align_n=0,3 ab=2' -v fixed='N=100 init=relaxed' -f recipes/sweep_expand.awk </dev/null)
ok align_n "printf '%s\n' '$line' | awk -F'|' '\$1 == \"n3_ab2\" && \$0 ~ /[|]align=radius:3([|]|\$)/ && \$0 !~ /align_n=/ { f = 1 } END { exit !f }'"
awk -v sweep=t -v axes='align_n=1.5' -v fixed='N=100' -f recipes/sweep_expand.awk </dev/null >/dev/null 2>"$t/err"; rc=$?
ok align_n_whole "[ $rc -ne 0 ] && grep -q 'whole number' '$t/err'"
awk -v sweep=t -v axes='align_n=1' -v fixed='N=100 align=neighbours' -f recipes/sweep_expand.awk </dev/null >/dev/null 2>"$t/err"; rc=$?
ok align_n_with_align "[ $rc -ne 0 ] && grep -q 'one or the other' '$t/err'"
