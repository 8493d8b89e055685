#!/bin/bash
# bin/vmtsvcmp, the comparator of the figure regression gate.
set -u
BIN=${BIN:-bin}
C=$BIN/vmtsvcmp
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
ok() { if eval "$2"; then echo "PASS: vmtsvcmp.sh:$1"; else echo "FAIL: vmtsvcmp.sh:$1"; fi; }

printf '# made: monday\nx\ty\tname\n1\t0.5\ta\n2\tnan\tb\n\n3\t1e-3\tc\n' >"$t/ref.tsv"
printf '# made: tuesday, another commit\n# more provenance\nx\ty\tname\n1\t0.5\ta\n2\tnan\tb\n\n3\t1e-3\tc\n' >"$t/same.tsv"
printf 'x\ty\tname\n1\t0.5001\ta\n2\tnan\tb\n\n3\t1e-3\tc\n' >"$t/near.tsv"
printf 'x\ty\tname\n1\t0.5\ta\n2\tnan\tB\n\n3\t1e-3\tc\n' >"$t/text.tsv"
printf 'x\tz\tname\n1\t0.5\ta\n2\tnan\tb\n\n3\t1e-3\tc\n' >"$t/header.tsv"
printf 'x\ty\tname\n1\t0.5\ta\n2\tnan\tb\n' >"$t/short.tsv"
printf 'x\ty\tname\n1\t0.5\ta\n2\t0\tb\n\n3\t1e-3\tc\n' >"$t/nan.tsv"

run() { "$C" "$@" >"$t/o" 2>"$t/e"; echo $?; }
ok identical_ignoring_comments "[ \$(run ref=$t/ref.tsv new=$t/same.tsv) -eq 0 ]"
ok exact_by_default "[ \$(run ref=$t/ref.tsv new=$t/near.tsv) -eq 1 ] && grep -q 'column y' $t/o"
ok column_tolerance "[ \$(run ref=$t/ref.tsv new=$t/near.tsv tol.y=2e-4) -eq 0 ]"
ok relative_tolerance "[ \$(run ref=$t/ref.tsv new=$t/near.tsv tol.y=0:1e-3) -eq 0 ] && [ \$(run ref=$t/ref.tsv new=$t/near.tsv tol.y=0:1e-4) -eq 1 ]"
ok global_tolerance "[ \$(run ref=$t/ref.tsv new=$t/near.tsv tol=1e-3) -eq 0 ]"
ok text_field "[ \$(run ref=$t/ref.tsv new=$t/text.tsv tol=1) -eq 1 ] && grep -q 'column name' $t/o"
ok header "[ \$(run ref=$t/ref.tsv new=$t/header.tsv) -eq 1 ] && grep -q 'header' $t/o"
ok row_count "[ \$(run ref=$t/ref.tsv new=$t/short.tsv) -eq 1 ]"
ok nan_only_matches_nan "[ \$(run ref=$t/ref.tsv new=$t/nan.tsv tol=10) -eq 1 ]"
ok unknown_column "[ \$(run ref=$t/ref.tsv new=$t/same.tsv tol.w=1) -eq 2 ] && grep -q 'tol.w' $t/e"
ok bad_tolerance "[ \$(run ref=$t/ref.tsv new=$t/same.tsv tol.y=-1) -eq 2 ]"
ok missing_file "[ \$(run ref=$t/ref.tsv new=$t/none.tsv) -eq 2 ] && grep -q '^vmtsvcmp: new:' $t/e"
