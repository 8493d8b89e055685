#!/bin/sh
# recipes/dtconv_row.sh - one row of data/dtconv/summary.tsv.
#
#   sh recipes/dtconv_row.sh VMANALYZE RUN AB DT VARIANT FROM TAU
#   sh recipes/dtconv_row.sh --header         the header line alone
#
# RUN is a vmsim trajectory; when it is missing the row is NaN with
# run_ok = 0 if RUN.failed says it failed numerically, and run_ok = -1 if
# the run was not made yet (a partial study, see recipes/timestep.mk).  VARIANT names the point: paper
# (the paper's T1 lengths, area weights), t1_raised, equal_weights.
# Columns: alpha_beta dt variant t1_threshold align_weight run_ok, then from
# `vmanalyze summary RUN from=FROM tau=TAU`: q q_se s s_se v v_se N_T1 k_T1
# k_T1_se cells_end, and t2_count (extrusions over the whole run: N_T2 of
# `summary from=0`), t2_rate (t2_count per unit time).
set -eu
COLS="q q_se s s_se v v_se N_T1 k_T1 k_T1_se cells_end"
if [ "${1:-}" = --header ]; then
    printf 'alpha_beta\tdt\tvariant\tt1_threshold\talign_weight\trun_ok'
    for c in $COLS t2_count t2_rate; do printf '\t%s' $c; done; echo
    exit 0
fi
A=$1 RUN=$2 AB=$3 DT=$4 VAR=$5 FROM=$6 TAU=$7
case $VAR in
    t1_raised) th=0.03 wt=area ;;
    equal_weights) th=0.01 wt=equal ;;
    *) th=0.01 wt=area ;;
esac
if [ ! -f "$RUN" ]; then
    ok=-1; [ -f "$RUN.failed" ] && ok=0
    printf '%s\t%s\t%s\t%s\t%s\t%s' "$AB" "$DT" "$VAR" $th $wt $ok
    for c in $COLS t2_count t2_rate; do printf '\tnan'; done; echo
    exit 0
fi
# pick columns by name from a summary row
pick() { awk -v cols="$2" '/^#/ { next } !h { for (i = 1; i <= NF; i++) col[$i] = i; h = 1; next }
    { n = split(cols, c, " "); for (k = 1; k <= n; k++) printf "%s%s", (k > 1 ? "\t" : ""), $col[c[k]]; print "" }' "$1"; }
t=$(mktemp)
trap 'rm -f "$t"' EXIT
"$A" summary "$RUN" from="$FROM" tau="$TAU" velocities=frames > "$t"
w=$(pick "$t" "$COLS")
"$A" summary "$RUN" from=0 tau="$TAU" velocities=frames > "$t"
all=$(pick "$t" "N_T2 from to")
printf '%s\t%s\t%s\t%s\t%s\t1\t%s\t' "$AB" "$DT" "$VAR" $th $wt "$w"
echo "$all" | awk '{ printf "%s\t%.6g\n", $1, $1 / ($3 - $2) }'
