#!/bin/bash
# The report filler (recipes/fill.awk) from the outside: @@key@@ takes the
# value as written, @@key:FMT@@ formats it with printf's %FMT, an unknown
# key or a key defined twice is an error (no report with a missing number).
# Prints "PASS: name" / "FAIL: name" lines.
set -u
cd "$(dirname "$0")/../.."
T=$(mktemp -d "${TMPDIR:-/tmp}/vmfill.XXXXXX")
trap 'rm -rf "$T"' EXIT
pass() { echo "PASS: fill.sh:$1"; }
fail() { echo "FAIL: fill.sh:$1${2:+: $2}"; }
check() { local name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }
printf '# values\nkey\tvalue\nG0\t0.141499\nn\t3\nneg\t-0.0117782\n' > "$T/v.tsv"
printf 'G0 = @@G0@@ (@@G0:.3g@@), @@n@@ seeds, @@neg:.2f@@ and @@G0:.1e@@\n' > "$T/a.md"
out=$(awk -f recipes/fill.awk "$T/v.tsv" "$T/a.md" 2>&1)
check verbatim_and_formats test "$out" = "G0 = 0.141499 (0.141), 3 seeds, -0.01 and 1.4e-01"
printf 'no such @@missing:.3g@@\n' > "$T/b.md"
if awk -f recipes/fill.awk "$T/v.tsv" "$T/b.md" >/dev/null 2>"$T/err"; then fail unknown_key "exit 0"
else check unknown_key_message grep -q 'no value for @@missing@@' "$T/err"; fi
printf 'key\tvalue\nG0\t1\n' > "$T/w.tsv"
if awk -f recipes/fill.awk "$T/v.tsv" "$T/w.tsv" "$T/a.md" >/dev/null 2>&1; then fail twice "exit 0"
else pass twice; fi
