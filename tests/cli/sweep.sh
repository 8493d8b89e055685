#!/bin/bash
# The sweep template (recipes/sweep.mk) and vmanalyze summary from the
# outside, on the small sweep of tests/cli/sweep_test.mk (4 runs of 30
# cells, a few seconds in all):
#   - one run per point, rows in grid order, .args files;
#   - a second make does nothing; a changed key reruns exactly the runs it
#     affects; a new point simulates and analyses one run;
#   - a numerical failure (exit 3) is a row of nan with run_ok = 0, the
#     sweep finishes, and is not retried until its arguments change;
#   - a committed TSV is not remade from missing runs; FORCE=1 remakes it;
#   - an interrupted run (exit 4, checkpoint OUT.ckpt) is resumed by the
#     next make, unless its arguments changed (a stand-in for vmsim that
#     keeps the contract: first call writes OUT.ckpt and exits 4);
#   - summary's numbers are those of obs mean=1, velocity and t1rate.
# Prints "PASS: name" / "FAIL: name" lines.  Environment: BIN (default bin).
set -u
cd "$(dirname "$0")/../.."
BIN=${BIN:-bin}
T=$(mktemp -d "${TMPDIR:-/tmp}/vmsweep.XXXXXX")
trap 'rm -rf "$T"' EXIT
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
pass() { echo "PASS: sweep.sh:$1"; }
fail() { echo "FAIL: sweep.sh:$1${2:+: $2}"; }
check() { local name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }
mk() { make --no-print-directory -s -f Makefile -f tests/cli/sweep_test.mk BIN="$BIN" \
           SCALE=quick DATA_DIR="$T/data" RUN_DIR="$T/runs" "$@"; }
R=$T/runs/swt
TSV=$T/data/swt/sweep.tsv
# column NAME of the TSV, one value per data row
col() { awk -F'\t' -v c="$1" '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i == c) k = i; h = 1; next }
        { print $k }' "${2:-$TSV}" | tr '\n' ' '; }
changed() { find "$R" -newer "$T/marker" -name '*.h5' -printf '%f ' | tr ' ' '\n' | sort | tr '\n' ' '; }
mark() { sleep 0.05; touch "$T/marker"; sleep 0.05; }

# ---- a sweep from nothing
if mk -j2 swt-data >"$T/log" 2>&1; then pass make; else fail make "$(tail -5 "$T/log")"; exit 0; fi
check grid_order test "$(col ab) / $(col seed)" = "0.5 0.5 2 2  / 1 2 1 2 "
check all_ok test "$(col run_ok)" = "1 1 1 1 "
check args_file grep -qx 'alpha=-0.70710678118654757' "$R/ab0.5_s2.h5.args"
check args_init grep -qx "init=$T/runs/relaxed_N30_s2.h5" "$R/ab0.5_s2.h5.args"
check spec_line grep -q '^# sweep spec: [0-9]' "$TSV"

# ---- nothing to do
mark
mk -j2 swt-data >"$T/log" 2>&1
check second_make_idle test -z "$(cat "$T/log")$(find "$T/runs" "$T/data" -newer "$T/marker" -type f)"

# ---- a changed key reruns exactly the runs it affects
mark
mk -j2 swt-data SWT_T2=5 >"$T/log" 2>&1
check changed_key_reruns_two test "$(changed)" = "ab0.5_s2.h5 ab2_s2.h5 "
check changed_key_in_tsv test "$(col t_end)" = "6 5 6 5 "
check changed_key_rows test "$(find "$R" -newer "$T/marker" -name '*.row' | wc -l)" = 2

# ---- a new point: one run, one analysis
mark
mk -j2 swt-data SWT_T2=5 SWT_EXTRA=ab=1,seed=1,t_end=6,inject_nan_step=-1 >"$T/log" 2>&1
check new_point_one_run test "$(changed)" = "ab1_s1.h5 "
check new_point_row test "$(col ab)" = "0.5 0.5 2 2 1 "

# ---- a numerical failure is recorded, and the sweep goes on
mark
if mk -j2 swt-data SWT_T2=5 SWT_NAN=30 >"$T/log" 2>&1; then pass failure_not_fatal
else fail failure_not_fatal "$(tail -3 "$T/log")"; fi
check failure_marker test -f "$R/ab2_s1.h5.failed" -a ! -f "$R/ab2_s1.h5"
check failure_row test "$(col run_ok) / $(col q | cut -d' ' -f3)" = "1 1 0 1  / nan"
check failure_noted grep -q '^# failed run .*ab2_s1' "$TSV"
mark
mk -j2 swt-data SWT_T2=5 SWT_NAN=30 >"$T/log" 2>&1
check failure_not_retried test -z "$(changed)"
mk -j2 swt-data SWT_T2=5 >"$T/log" 2>&1
check failure_retried_on_change test -f "$R/ab2_s1.h5" -a ! -f "$R/ab2_s1.h5.failed" -a "$(col run_ok)" = "1 1 1 1 "

# ---- committed data: the TSV stands without its runs; FORCE=1 remakes them
cp "$TSV" "$T/tsv.before"
rm -f "$R"/*.h5
mk -j2 swt-data SWT_T2=5 >"$T/log" 2>&1
check committed_tsv_simulates_nothing test -z "$(ls "$R"/*.h5 2>/dev/null)"
mk -j2 swt-data SWT_T2=5 FORCE=1 >"$T/log" 2>&1
check force_remakes test "$(ls "$R"/*.h5 | wc -l)" = 4
check force_same_data diff <(grep -v '^#' "$T/tsv.before") <(grep -v '^#' "$TSV")

# ---- interrupted runs: resumed by the same command, not across a change
cat >"$T/fakevmsim" <<EOF
#!/bin/sh
# stands in for vmsim's checkpoint contract: no OUT.ckpt -> write it, exit 4
for a; do case \$a in out=*) out=\${a#out=} ;; esac; done
if [ -f "\$out.ckpt" ]; then echo "\$out" >> "$T/resumed"; exec "$PWD/$BIN/vmsim" "\$@"; fi
echo partial > "\$out.ckpt"; echo "vmsim: interrupted" >&2; exit 4
EOF
chmod +x "$T/fakevmsim"
mk swt-data SWT_T2=4 VMSIM="$T/fakevmsim" >"$T/log" 2>&1
check interrupted_stops_make test $? -ne 0
first=$(ls "$R"/*.ckpt 2>/dev/null | head -1)
check interrupted_keeps_ckpt test -n "$first" -a -f "${first%.ckpt}.started"
mk swt-data SWT_T2=3 VMSIM="$T/fakevmsim" >"$T/log" 2>&1
check other_args_not_resumed test ! -s "$T/resumed"
for i in 1 2 3 4 5; do mk swt-data SWT_T2=3 VMSIM="$T/fakevmsim" >"$T/log" 2>&1 && break; done
check resumed_to_the_end test "$(col t_end)" = "6 3 6 3 " -a "$(sort -u "$T/resumed" | wc -l)" = 2
check resumed_cleans_up test -z "$(ls "$R"/*.ckpt "$R"/*.started 2>/dev/null)"

# ---- summary = the separate commands over the same window
A=$BIN/vmanalyze
r=$R/ab2_s2.h5
get() { awk -F'\t' -v c="$2" '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i == c) k = i; h = 1; next } { print $k; exit }' "$1"; }
"$A" summary "$r" from=2 tau=1 >"$T/s" && "$A" obs "$r" from=2 mean=1 >"$T/o" &&
    "$A" velocity "$r" from=2 tau=1 >"$T/v" && "$A" t1rate "$r" from=2 >"$T/t"
ok=1
for c in q q_se s_se shape_index energy_se tension dev_sigma_el sigma_xy cells; do
    [ "$(get "$T/s" $c)" = "$(get "$T/o" $c)" ] || { ok=0; echo "  $c: $(get "$T/s" $c) vs $(get "$T/o" $c)"; }
done
for c in v v_se tau; do [ "$(get "$T/s" $c)" = "$(get "$T/v" $c)" ] || { ok=0; echo "  $c differs"; }; done
for c in N_T1 k_T1 N; do [ "$(get "$T/s" $c)" = "$(get "$T/t" $c)" ] || { ok=0; echo "  $c differs"; }; done
check summary_equals_commands test $ok = 1
"$A" summary "$r" window=1:2.5 >"$T/w"
check summary_window test "$(get "$T/w" from) $(get "$T/w" to)" = "1 2.5"
"$A" summary "$r" window=2 >"$T/out" 2>"$T/err"
check summary_bad_window test $? = 2 -a ! -s "$T/out" -a "$(grep -c window "$T/err")" = 1
"$A" summary "$r" from=2 window=2:3 >"$T/out" 2>"$T/err"
check summary_window_and_from test $? = 2 -a ! -s "$T/out"
"$A" summary --help | grep -q '^  shape_index' && pass summary_help_lists_observables || fail summary_help_lists_observables
exit 0
