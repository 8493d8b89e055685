#!/bin/sh
# recipes/fig6_cv.sh - velocity correlations of several runs, for Fig. 6(f),
# Fig. S5(c) and Table I (recipes/fig6.mk).
#
#   sh recipes/fig6_cv.sh curves  VMANALYZE FROM KEY LABEL=RUN ...
#   sh recipes/fig6_cv.sh lengths VMANALYZE FROM KEY LABEL=RUN ...
#
# curves:  columns KEY R C_v C_Q pairs: vmanalyze corr RUN from=FROM for each
#          run, a blank line after each (one gnuplot line per run)
# lengths: columns KEY v Cv l_v l_Q frames: vmanalyze corr RUN from=FROM
#          summary=1 (l_v = first zero of C_v, NaN when C_v stays positive)
# KEY names the label column (ab or P0).  A run that failed numerically
# (RUN.failed instead of RUN) is listed as a '#' line and left out.
set -e
mode=$1 vma=$2 from=$3 key=$4
shift 4
case $mode in
    curves) echo "$key	R	C_v	C_Q	pairs" ;;
    lengths) echo "$key	v	Cv	l_v	l_Q	frames" ;;
    *) echo "fig6_cv.sh: mode curves or lengths, not '$mode'" >&2; exit 2 ;;
esac
for lr in "$@"; do
    label=${lr%%=*} run=${lr#*=}
    if [ ! -f "$run" ] && [ -f "$run.failed" ]; then
        echo "# $key = $label: run failed numerically ($run.failed), left out"
        continue
    fi
    if [ $mode = curves ]; then
        out=$("$vma" corr "$run" from="$from") || exit 1
        printf '%s\n' "$out" | awk -F'\t' -v l="$label" '/^#/ || !h { h = h || !/^#/; next } { print l "\t" $0 }'
        echo
    else
        out=$("$vma" corr "$run" from="$from" summary=1) || exit 1
        printf '%s\n' "$out" |
            awk -F'\t' -v l="$label" '/^#/ || !h { h = h || !/^#/; next } { print l "\t" $4 "\t" $5 "\t" $6 "\t" $7 "\t" $3 }'
    fi
done
