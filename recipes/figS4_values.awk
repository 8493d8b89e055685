# recipes/figS4_values.awk - the Fig. S4 numbers the report quotes, as key
# value lines (recipes/fill.awk), from the snapshot TSVs (vmanalyze snapshot
# cols=sigma_xy: one polygon per cell, its rows carrying the cell's sigma_xy).
#
#   awk -f recipes/figS4_values.awk data/figS4/snapshot_ab*.tsv
#
# Keys, per file (ab from its name): figS4_ab<AB>_cells, _mean (mean over
# cells of sigma_xy), _pos (fraction of cells with sigma_xy > 0), _p99 (99th
# percentile of |sigma_xy|); figS4_p99 over the cells of all files (the
# half-range of the figure's palette, recipes/figS4.gp).
function pct(a, n, f,    k) { k = int(f * n); if (k < 1) k = 1; return a[k] }
function isort(a, n,    i, j, t) { for (i = 2; i <= n; i++) { t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t } }
function flush(    m, i) {
    if (!ab) return
    isort(v, n)
    printf "figS4_ab%s_cells\t%d\nfigS4_ab%s_mean\t%.3g\nfigS4_ab%s_pos\t%.3g\nfigS4_ab%s_p99\t%.3g\n", ab, n, ab, sum / n, ab, pos / n, ab, pct(v, n, 0.99)
    delete v; n = 0; sum = 0; pos = 0
}
BEGIN { FS = OFS = "\t"; print "key", "value" }
FNR == 1 { flush(); ab = FILENAME; sub(/.*snapshot_ab/, "", ab); sub(/\.tsv$/, "", ab); last = ""; c = 0 }
/^#/ || NF < 2 { next }
$1 == "cell" { for (i = 1; i <= NF; i++) if ($i == "sigma_xy") c = i; next }
c && $1 != last {
    last = $1; x = $c + 0; a = x < 0 ? -x : x
    v[++n] = a; all[++na] = a; sum += x; pos += x > 0
}
END { flush(); isort(all, na); printf "figS4_p99\t%.3g\n", pct(all, na, 0.99) }
