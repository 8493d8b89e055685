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
# Prints "PASS: name" / "FAIL: name" lines.  Environment: BIN (default bin)
# and SAN (from tests/run.sh).
set -u
cd "$(dirname "$0")/../.."
BIN=${BIN:-bin}
T=$(mktemp -d "${TMPDIR:-/tmp}/vmsweep.XXXXXX")
trap '[ -n "${KEEP_T:-}" ] || rm -rf "$T"' EXIT
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
pass() { echo "PASS: sweep.sh:$1"; }
fail() { echo "FAIL: sweep.sh:$1${2:+: $2}"; }
check() { local name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }
# SAN, not BIN: the Makefile derives BIN (and how to build it) from SAN
mk() { make --no-print-directory -s -f Makefile -f tests/cli/sweep_test.mk SAN="${SAN:-}" \
           SCALE=quick DATA_DIR="$T/data" RUN_DIR="$T/runs" "$@"; }
R=$T/runs/swt
TSV=$T/data/swt/sweep.tsv
# column NAME of the TSV, one value per data row
col() { awk -F'\t' -v c="$1" '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i == c) k = i; h = 1; next }
        { print $k }' "${2:-$TSV}" | tr '\n' ' '; }
changed() { find "$R" -newer "$T/marker" -name '*.h5' -printf '%f ' | tr ' ' '\n' | sort | tr '\n' ' '; }
mark() { sleep 0.05; touch "$T/marker"; sleep 0.05; }

# ---- a sweep from nothing
if mk -j2 swt-data swt-count >"$T/log" 2>&1; then pass make; else fail make "$(tail -5 "$T/log")"; exit 0; fi
check grid_order test "$(col ab) / $(col seed)" = "0.5 0.5 2 2  / 1 2 1 2 "
check all_ok test "$(col run_ok)" = "1 1 1 1 "
check args_file grep -qx 'alpha=-0.70710678118654757' "$R/ab0.5_s2.h5.args"
check args_init grep -qx "init=$T/runs/relaxed_N30_s2.h5" "$R/ab0.5_s2.h5.args"
check spec_line grep -q '^# sweep spec: [0-9]' "$TSV"

# ---- nothing to do
mark
mk -j2 swt-data >"$T/log" 2>&1
check second_make_idle test -z "$(cat "$T/log")$(find "$T/runs" "$T/data" -newer "$T/marker" -type f)" -a \
    "$(cat "$T/data/swt/count.txt")" = 5

# ---- a run without its .args file is kept when its attributes match
mark
rm "$R/ab0.5_s1.h5.args"
mk -j2 swt-runs swt-data >"$T/log" 2>&1
check adopted_when_equal test -z "$(changed)" -a -f "$R/ab0.5_s1.h5.args" -a \
    "$(grep -c 'kept (made with these arguments)' "$T/log")" = 1
rm "$R/ab2_s2.h5.args"

# ---- a changed key reruns exactly the runs it affects (ab2_s2 with no .args)
mark
mk -j2 swt-data SWT_T2=5 >"$T/log" 2>&1
check changed_key_reruns_two test "$(changed)" = "ab0.5_s2.h5 ab2_s2.h5 "
check changed_key_in_tsv test "$(col t_end)" = "6 5 6 5 "
check changed_key_rows test "$(find "$R" -newer "$T/marker" -name '*.row' | wc -l)" = 2

# ---- a new point: one run, one analysis
mark
mk -j2 swt-data swt-count SWT_T2=5 SWT_EXTRA=ab=1,seed=1,t_end=6,inject_nan_step=-1 >"$T/log" 2>&1
check new_point_one_run test "$(changed)" = "ab1_s1.h5 "
check new_point_row test "$(col ab)" = "0.5 0.5 2 2 1 "
check data_from_tsv_follows test "$(cat "$T/data/swt/count.txt")" = 6

# ---- a numerical failure is recorded, and the sweep goes on
mark
if mk -j2 swt-data SWT_T2=5 SWT_NAN=30 >"$T/log" 2>&1; then pass failure_not_fatal
else fail failure_not_fatal "$(tail -3 "$T/log")"; fi
check failure_marker test -f "$R/ab2_s1.h5.failed" -a ! -f "$R/ab2_s1.h5"
check failure_row test "$(col run_ok) / $(col q | cut -d' ' -f3)" = "1 1 0 1  / nan"
check failure_noted grep -q '^# failed run .*ab2_s1' "$TSV"
mark
mk -j2 swt-runs swt-data SWT_T2=5 SWT_NAN=30 >"$T/log" 2>&1
check failure_not_retried test -z "$(changed)"
mk -j2 swt-data SWT_T2=5 >"$T/log" 2>&1
check failure_retried_on_change test -f "$R/ab2_s1.h5" -a ! -f "$R/ab2_s1.h5.failed" -a "$(col run_ok)" = "1 1 1 1 "

# ---- the progress line: on a terminal only
check no_progress_off_terminal test -z "$(grep 'running, ETA' "$T/log")"
if command -v script >/dev/null; then
    script -qec "make --no-print-directory -s -f Makefile -f tests/cli/sweep_test.mk SAN='${SAN:-}' \
        SCALE=quick DATA_DIR='$T/data' RUN_DIR='$T/runs' swt-data SWT_T2=4.5" /dev/null >"$T/tty" 2>&1
    check progress_on_terminal grep -Eq '^swt: run 2/2 done, 0 running, ETA [0-9]+s' "$T/tty"
    mk -j2 swt-data SWT_T2=5 >"$T/log" 2>&1
fi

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

# ---- kept rows (swt_KEEP_DIR): the sweep resumes from its committed rows alone
K=$T/keep; KR=$K/runs/swt; KD=$K/data/swt/runs; KT=$K/data/swt/sweep.tsv
mkk() { mk DATA_DIR="$K/data" RUN_DIR="$K/runs" SWT_KEEP="$KD" SWT_COLUMNS='q v k_T1' "$@"; }
kchanged() { find "$KR" -newer "$T/marker" -name '*.h5' -printf '%f ' 2>/dev/null | tr ' ' '\n' | sort | tr '\n' ' '; }
if mkk -j2 swt-data SWT_T2=3 >"$T/log" 2>&1; then pass kept_make; else fail kept_make "$(tail -5 "$T/log")"; fi
check kept_rows test "$(ls "$KD"/*.row 2>/dev/null | wc -l)" = 4 -a "$(grep -l '^# sweep run: ab2_s1|' "$KD"/*.row | wc -l)" = 1
check kept_columns test "$(grep -v '^#' "$KT" | head -1 | cut -f5-)" = "$(printf 'inject_nan_step\trun_ok\tq\tv\tk_T1')"
check kept_same_numbers test "$(col q "$KT") $(col v "$KT")" = "$(col q) $(col v)"
cp "$KT" "$T/kept.before"
rm -rf "$K/runs"; rm "$KT"; mark
mkk -j2 swt-runs swt-data SWT_T2=3 >"$T/log" 2>&1
check kept_rows_stand_for_runs test ! -d "$KR" -a -f "$KT"
check kept_same_tsv diff <(grep -v '^#' "$T/kept.before") <(grep -v '^#' "$KT")
mark
mkk -j2 swt-data SWT_T2=4 >"$T/log" 2>&1
check kept_changed_key_reruns_two test "$(kchanged)" = "ab0.5_s2.h5 ab2_s2.h5 " -a "$(col t_end "$KT")" = "6 4 6 4 "
rm "$KD/ab0.5_s1.row"; mark
mkk -j2 swt-runs SWT_T2=4 >"$T/log" 2>&1
check kept_missing_row_one_run test "$(kchanged)" = "ab0.5_s1.h5 " -a "$(ls "$KD"/*.row | wc -l)" = 4
rm -rf "$K/runs"; mark
mkk -j2 swt-partial SWT_T2=4 SWT_EXTRA=ab=1,seed=1,t_end=6,inject_nan_step=-1 >"$T/log" 2>&1
check kept_partial test "$(col run_ok "$KT")" = "1 1 1 1 -1 " -a ! -d "$KR"
mkk -j2 swt-data SWT_T2=4 SWT_NAN=30 >"$T/log" 2>&1
check kept_failure_row test "$(col run_ok "$KT")" = "1 1 0 1 " -a "$(grep -c '^# failed: ' "$KD/ab2_s1.row")" = 1
rm -rf "$K/runs"; mark
mkk -j2 swt-runs swt-data SWT_T2=4 SWT_NAN=30 >"$T/log" 2>&1
check kept_failure_not_retried test ! -d "$KR" -a "$(col run_ok "$KT")" = "1 1 0 1 "
hdr() { grep -v '^#' "$KT" | head -1 | cut -f7-; }
mark
mkk -j2 swt-data SWT_T2=4 SWT_NAN=30 SWT_COLUMNS='q v' >"$T/log" 2>&1
check kept_columns_change_remakes test "$(hdr)" = "$(printf 'q\tv')" -a "$(grep -c '; q v$' "$KD"/*.row | grep -c ':1$')" = 4
mark
mkk -j2 swt-data SWT_T2=4 SWT_NAN=30 >"$T/log" 2>&1
check kept_columns_from_runs_here test -z "$(kchanged)" -a "$(hdr)" = "$(printf 'q\tv\tk_T1')" -a \
    "$(col run_ok "$KT")" = "1 1 0 1 "
rm -rf "$K/runs"
mkk -j2 swt-partial SWT_T2=5 SWT_NAN=30 >"$T/log" 2>&1
check kept_partial_stale_not_made test ! -d "$KR" -a "$(col run_ok "$KT")" = "1 -1 0 -1 "

# ---- a kept row is written when its run ends, not on make's next pass: a
# make stopped by a later run (here a bad key, vmsim exit 2; in a session,
# its end) keeps the rows of the runs it finished.  Under -j2 make comes
# back to a goal's rows only after it has started the goal's last run, so
# without this most of the four rows below are lost (1-2 are made).
K2=$T/keep2
# everything but the runs first (tissues, .args), so that -j2 starts the
# runs in grid order and the bad one last
mk -k swt-runs DATA_DIR="$K2/data" RUN_DIR="$K2/runs" SWT_KEEP="$K2/rows" SWT_COLUMNS='q v' \
    SWT_EXTRA=ab=3,seed=1,t_end=6,inject_nan_step=bad RUNNER=list VM_RUN_LIST="$T/list" >/dev/null 2>&1
mk -j2 swt-runs DATA_DIR="$K2/data" RUN_DIR="$K2/runs" SWT_KEEP="$K2/rows" SWT_COLUMNS='q v' \
    SWT_EXTRA=ab=3,seed=1,t_end=6,inject_nan_step=bad >"$T/log" 2>&1
st=$?
check kept_row_when_run_ends test $st -ne 0 -a "$(ls "$K2/rows"/*.row 2>/dev/null | wc -l)" = 4 -a \
    "$(grep -c "not an integer" "$T/log")" = 1
# ... and the rows are those of the separate rule (the kept sweep above)
check kept_row_same_numbers test "$(cat "$K2"/rows/ab*_s*.row | grep -v '^#' | grep -v '^ab' | cut -f5- | md5sum)" = \
    "$(mkk -j2 swt-rows SWT_T2=6 SWT_NAN=-1 SWT_COLUMNS='q v' >/dev/null 2>&1; cat "$KD"/ab*_s*.row | grep -v '^#' | grep -v '^ab' | cut -f5- | md5sum)"

# ---- the three ways of declaring a grid give the same runs; bad ones fail
X=recipes/sweep_expand.awk
printf '# a grid\nab\tseed\n0.5\t1\n0.5\t2\n2\t1\n2\t2\n' >"$T/grid.tsv"
a=$(awk -v sweep=t -v axes='ab=0.5,2 seed=1,2' -v fixed='N=30 init=relaxed' -f $X </dev/null)
g=$(awk -v sweep=t -v grid='ab=0.5,seed=1 ab=0.5,seed=2 ab=2,seed=1 ab=2,seed=2' -v fixed='N=30 init=relaxed' -f $X </dev/null)
f=$(awk -v sweep=t -v fixed='N=30 init=relaxed' -f $X "$T/grid.tsv")
check grid_forms_agree test -n "$a" -a "$a" = "$g" -a "$a" = "$f"
badgrid() { # name word awk-args...
    local name=$1 word=$2; shift 2
    if awk -v sweep=t "$@" -f $X </dev/null >/dev/null 2>"$T/err"; then fail "$name" "accepted"
    elif grep -q "$word" "$T/err"; then pass "$name"; else fail "$name" "$(cat "$T/err")"; fi
}
badgrid bad_grid_keys 'other keys' -v grid='ab=1,seed=1 ab=2'
badgrid bad_grid_duplicate 'two points' -v grid='ab=1 ab=1'
badgrid bad_grid_ab_alpha 'one or the other' -v grid='ab=1' -v fixed='alpha=-1'
badgrid bad_grid_init 'needs N' -v grid='ab=1' -v fixed='init=relaxed'
badgrid bad_grid_out 'template' -v grid='ab=1' -v fixed='out=x.h5'
badgrid bad_grid_two_forms 'exactly one' -v grid='ab=1' -v axes='ab=1'
mk swt-data swt_GRID='ab=1,seed=1 ab=2' >"$T/log" 2>&1
check bad_grid_stops_make test $? -ne 0 -a "$(grep -c 'sweep swt' "$T/log")" -ge 1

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
