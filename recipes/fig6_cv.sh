#!/bin/sh
# recipes/fig6_cv.sh - velocity correlations of several runs, for Fig. 6(f),
# Fig. S5(c) and Table I (recipes/fig6.mk), from the per-run files that
# recipes/fig6.mk keeps beside the sweep's rows (data/fig6/runs/):
#
#   sh recipes/fig6_cv.sh curves  KEY LABEL=STEM.corr.tsv ...
#   sh recipes/fig6_cv.sh lengths KEY LABEL=STEM.corrsum.tsv ...
#
# curves:  columns KEY R C_v C_Q pairs, from vmanalyze corr RUN from=FROM
#          (STEM.corr.tsv), a blank line after each run (one gnuplot line each)
# lengths: columns KEY v Cv l_v l_Q frames, from vmanalyze corr RUN from=FROM
#          summary=1 (STEM.corrsum.tsv; l_v = first zero of C_v, NaN when
#          C_v stays positive)
# KEY names the label column (ab or P0).  A run that failed numerically has
# a file holding only '# failed: ...': it is listed as a '#' line and left out.
set -e
mode=$1 key=$2
shift 2
case $mode in
    curves) echo "$key	R	C_v	C_Q	pairs" ;;
    lengths) echo "$key	v	Cv	l_v	l_Q	frames" ;;
    *) echo "fig6_cv.sh: mode curves or lengths, not '$mode'" >&2; exit 2 ;;
esac
for lf in "$@"; do
    label=${lf%%=*} f=${lf#*=}
    [ -f "$f" ] || { echo "fig6_cv.sh: $f: no such file" >&2; exit 1; }
    if grep -q '^# failed: ' "$f"; then
        echo "# $key = $label: run failed numerically ($(sed -n 's/^# failed: //p' "$f" | head -1)), left out"
        continue
    fi
    if [ $mode = curves ]; then
        awk -F'\t' -v l="$label" '/^#/ || !h { h = h || !/^#/; next } { print l "\t" $0 }' "$f"
        echo
    else
        awk -F'\t' -v l="$label" '/^#/ || !h { h = h || !/^#/; next } { print l "\t" $4 "\t" $5 "\t" $6 "\t" $7 "\t" $3 }' "$f"
    fi
done
