#!/bin/bash
# The Fig. 6 sweep taken in part, at SCALE=quick (recipes/fig6.mk): four of
# its runs (P0 = -0.5, 1.5 x ab = 0, 0.5 at dt = 0.02, a few seconds):
#   - their kept rows, and nothing else simulated;
#   - make fig6-partial: the sweep's TSV with those four rows made and
#     run_ok = -1 for every other point, marked partial;
#   - make fig6-preview: the preview grid holds exactly the points made (the
#     dt = 0.01 grid, with none made, all of its points and no state), and
#     the figure is drawn;
#   - the preview is not remade until the sweep's rows change, then it is;
#   - the committed rows alone remake the same partial TSV after the runs
#     are deleted (a new session on another machine);
#   - with the sweep's stage 3 made, the preview adds panels (f) and (g)
#     and the numbers of the cut and the l_v fit.
# Prints "PASS: name" / "FAIL: name" lines.  Environment: BIN, SAN.
set -u
cd "$(dirname "$0")/../.."
T=$(mktemp -d "${TMPDIR:-/tmp}/vmf6p.XXXXXX")
trap '[ -n "${KEEP_T:-}" ] || rm -rf "$T"' EXIT
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
pass() { echo "PASS: fig6_preview.sh:$1"; }
fail() { echo "FAIL: fig6_preview.sh:$1${2:+: $2}"; }
check() { local name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }
mk() { make --no-print-directory -s SAN="${SAN:-}" SCALE=quick DATA_DIR="$T/data" RUN_DIR="$T/runs" FIG_DIR="$T/fig" "$@"; }
D=$T/data/fig6
rows=
for p in -0.5 1.5; do for ab in 0 0.5; do rows="$rows $D/runs/P0${p}_ab${ab}_dt0.02.row"; done; done
if mk -j2 $rows >"$T/log" 2>&1; then pass rows; else fail rows "$(tail -5 "$T/log")"; exit 0; fi
check only_four_runs test "$(ls "$T/runs/fig6"/*.h5 | wc -l)" = 4
mk fig6-partial >"$T/log" 2>&1 || fail partial "$(tail -3 "$T/log")"
ok() { awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i == "run_ok") c = i; h = 1; next } { print $c }' "$1" | sort | uniq -c | awk '{ printf "%s:%s ", $2, $1 }'; }
check partial_rows test "$(ok "$D/sweep.tsv")" = "-1:48 1:4 " -a "$(grep -c '^# partial:' "$D/sweep.tsv")" = 1
mk fig6-preview >"$T/log" 2>&1 || fail preview "$(grep -v warning "$T/log" | tail -3)"
pts() { awk -F'\t' '/^#/ { next } !h { h = 1; next } { printf "%s/%s ", $1, $2 }' "$1"; }
check preview_grid_made_points test "$(pts "$D/preview/grid.tsv")" = "-0.5/0 1.5/0 -0.5/0.5 1.5/0.5 "
check preview_dt001_no_states test "$(grep -v '^#' "$D/preview/states_dt0.01.tsv" | tail -n +2 | wc -l)" = 16 -a \
    -z "$(awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i == "state_name") c = i; h = 1; next } $c != "none"' "$D/preview/states_dt0.01.tsv")"
check preview_figure test -s "$T/fig/fig6_preview.png" -a -s "$T/fig/fig6_preview.pdf"
mk "$D/preview/values.tsv" >"$T/log" 2>&1 || fail preview_values "$(tail -3 "$T/log")"
val() { awk -F'\t' -v k="$1" '$1 == k { print $2 }' "$D/preview/values.tsv"; }
check preview_values test "$(val fig6preview_runs_ok)/$(val fig6preview_runs_total)" = "4/52" -a \
    "$(val fig6preview_dtcmp_n)" = 0 -a "$(val fig6preview_dtcmp_changes)" = none
check preview_idle test -z "$(mk -n fig6-preview 2>&1)"
mk $D/runs/P03_ab0_dt0.02.row fig6-partial >"$T/log" 2>&1 && mk fig6-preview >"$T/log" 2>&1 || fail preview_follows "$(tail -3 "$T/log")"
check preview_follows_sweep test "$(pts "$D/preview/grid.tsv")" = "-0.5/0 1.5/0 3/0 -0.5/0.5 1.5/0.5 3/0.5 "
# a stale row (made for other arguments) whose run is gone: the preview
# (read by make paper) must not simulate it
sed -i 's/^# sweep run: \(.*\)$/# sweep run: \1 (other)/' "$D/runs/P03_ab0_dt0.02.row"
mv "$T/runs/fig6/P03_ab0_dt0.02.h5" "$T/P03.h5"
mk fig6-partial >"$T/log" 2>&1
check stale_row_partial_not_made test "$(ok "$D/sweep.tsv")" = "-1:48 1:4 "
check stale_row_preview_no_run test -z "$(mk -n fig6-preview "$D/preview/values.tsv" 2>&1 | grep vmsim)"
mv "$T/P03.h5" "$T/runs/fig6/P03_ab0_dt0.02.h5"
mk "$D/runs/P03_ab0_dt0.02.row" fig6-partial >"$T/log" 2>&1
cp "$D/sweep.tsv" "$T/partial.before"
rm -rf "$T/runs" "$D/sweep.tsv"
mk fig6-partial >"$T/log" 2>&1 || fail partial_again "$(tail -3 "$T/log")"
check rows_stand_for_runs test ! -d "$T/runs/fig6" -a -n "$(grep -v '^#' "$D/sweep.tsv")"
check same_partial diff <(grep -v '^#' "$T/partial.before") <(grep -v '^#' "$D/sweep.tsv")
# stage 3 made (the cut, the P0 = 2 line, S5(c)): the preview adds panels
# (f) and (g), and the report's numbers of the cut and the l_v fit
check no_row3_before test -z "$(grep '_\(cut\|lv\)_' "$D/preview/values.tsv")"
mk -j2 fig6-runs-3 >"$T/log" 2>&1 || fail stage3 "$(tail -3 "$T/log")"
# a run's velocity correlations are written once, by the run's own recipe
# (then its rule finds them up to date), not again by make's later pass
check per_run_files_once test "$(grep -c 'vmanalyze corr .*/P02_ab1.5_dt0.02.h5 .*summary=1' "$T/log")" = 1 -a \
    -s "$D/runs/P02_ab1.5_dt0.02.corrsum.tsv" -a -z "$(grep -i 'jobserver' "$T/log")"
mk fig6-partial >"$T/log" 2>&1 && mk fig6-preview "$D/preview/values.tsv" >"$T/log" 2>&1 || fail preview_row3 "$(grep -v warning "$T/log" | tail -3)"
keys() { for dt in 0.02 0.01; do for k in cut_P_liquid cut_P_solid cut_P0L lv_n lv_p; do
             [ -n "$(val fig6preview_dt${dt}_$k)" ] || echo "dt$dt:$k"; done; done
         for k in cut lineP02; do [ -n "$(val fig6preview_${k}_dtcmp_n)" ] || echo "$k:dtcmp"; done; }
check preview_row3_values test -z "$(keys)" -a "$(val fig6preview_dt0.02_lv_n)" -ge 2
check preview_row3_files test -s "$D/preview/cut_states_dt0.01.tsv" -a -s "$D/preview/lvfit.tsv" -a -s "$T/fig/fig6_preview.png"
check preview_row3_idle test -z "$(mk -n fig6-preview "$D/preview/values.tsv" 2>&1)"

# fig6_dtcompare.awk on hand-made states: one point the same, one changed,
# one not made at dt = 0.02
printf '# x\nP0\talpha_beta\tstate_name\n1\t2\tliquid\n2\t2\tsoft_solid\n3\t2\tnone\n' >"$T/s02"
printf 'P0\talpha_beta\tstate_name\n1\t2\tliquid\n2\t2\tplastic_solid\n3\t2\tgas\n' >"$T/s01"
check dtcompare_known test "$(awk -v tag=x -f recipes/fig6_dtcompare.awk "$T/s02" "$T/s01" | tr '\n\t' '; ')" = \
    "fig6x_dtcmp_n 2;fig6x_dtcmp_same 1;fig6x_dtcmp_changes 2/2:soft_solid>plastic_solid;fig6x_dtcmp_changed 1;fig6x_dtcmp_to_plastic 1;"
exit 0
