#!/bin/sh
# recipes/dtconv_series.sh - k_T1(t) and <v>(t) of one run, in blocks.
#
#   sh recipes/dtconv_series.sh VMANALYZE RUN TAU BLOCK
#
# Rows t k_T1 v N_T1: for consecutive blocks of BLOCK frame intervals, the
# block's centre time, its T1 rate per cell and unit time (vmanalyze t1rate
# series=1, summed over the block), and the mean over the block's origins
# of <v> with lag TAU (vmanalyze velocity series=1).  A failed run (no RUN):
# a comment line and no rows.
set -eu
A=$1 RUN=$2 TAU=$3 BLOCK=$4
echo "# k_T1(t), <v>(t) of $RUN in blocks of $BLOCK frame intervals; <v>: lag tau = $TAU (recipes/dtconv_series.sh)"
if [ ! -f "$RUN" ]; then
    if [ -f "$RUN.failed" ]; then echo "# the run failed numerically: no rows"; else echo "# the run was not made yet: no rows"; fi
    printf 't\tk_T1\tv\tN_T1\n'; exit 0
fi
t1=$(mktemp); vv=$(mktemp)
trap 'rm -f "$t1" "$vv"' EXIT
"$A" t1rate "$RUN" series=1 > "$t1"
"$A" velocity "$RUN" tau="$TAU" series=1 velocities=frames > "$vv"
awk -v B="$BLOCK" -v tau="$TAU" '
    FNR == 1 { f++ }
    /^#/ { next }
    f == 1 && !h1 { for (i = 1; i <= NF; i++) c1[$i] = i; h1 = 1; next }
    f == 2 && !h2 { for (i = 1; i <= NF; i++) c2[$i] = i; h2 = 1; next }
    f == 1 { k = int(n1 / B); n1++; if (!(k in ts)) ts[k] = $c1["t_start"]; te[k] = $c1["t_end"]
             nt[k] += $c1["N_T1"]; nc[k] += $c1["N"] * ($c1["t_end"] - $c1["t_start"]); nb = k + 1; next }
    f == 2 { t0 = $c2["t0"]; for (k = 0; k < nb; k++) if (t0 >= ts[k] && t0 < te[k]) { vs[k] += $c2["v"]; vn[k]++ } }
    END { print "t\tk_T1\tv\tN_T1"
          for (k = 0; k < nb; k++) printf "%g\t%.6g\t%s\t%d\n", 0.5 * (ts[k] + te[k]), nt[k] / nc[k],
              vn[k] ? sprintf("%.6g", vs[k] / vn[k]) : "nan", nt[k] }' "$t1" "$vv"
