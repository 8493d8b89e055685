# recipes/fig3c_overlay.awk - Fig. 3 at two time steps, seeds pooled.
#
#   awk -f recipes/fig3c_overlay.awk dt=0.02 fig3/sweep.tsv [dt=0.02 fig3s/sweep.tsv] dt=0.01 fig3c/sweep.tsv
#
# Each sweep TSV (recipes/sweep.mk) is read with the dt assigned before it.
# One row per (dt, ab): the number of seeds that ran (run_ok = 1), and for q,
# s, v and k_T1 their mean over the seeds with the smallest and largest seed
# value (lo, hi).  Rows in the order dt (as given), then ab ascending.
BEGIN { FS = "\t"; OFS = "\t"; nobs = split("q s v k_T1", obs, " ") }
FNR == 1 { hdr = 0 }
/^#/ || /^$/ { next }
!hdr { delete col; for (i = 1; i <= NF; i++) col[$i] = i; hdr = 1; next }
$col["run_ok"] == 1 {
    ab = $col["ab"] + 0; key = dt SUBSEP ab
    if (!(dt in dtseen)) { dtseen[dt] = 1; dts[++ndt] = dt }
    if (!(key in n)) { abs[dt, ++nab[dt]] = ab }
    n[key]++
    for (k = 1; k <= nobs; k++) {
        x = $col[obs[k]] + 0; o = obs[k]
        sum[key, o] += x
        if (n[key] == 1 || x < lo[key, o]) lo[key, o] = x
        if (n[key] == 1 || x > hi[key, o]) hi[key, o] = x
    }
}
END {
    printf "dt\tab\tseeds"
    for (k = 1; k <= nobs; k++) printf "\t%s\t%s_lo\t%s_hi", obs[k], obs[k], obs[k]
    print ""
    for (d = 1; d <= ndt; d++) {
        dt = dts[d]; m = nab[dt]
        for (i = 1; i <= m; i++) a[i] = abs[dt, i]
        for (i = 2; i <= m; i++) for (j = i; j > 1 && a[j] < a[j - 1]; j--) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
        for (i = 1; i <= m; i++) {
            key = dt SUBSEP a[i]
            printf "%s\t%s\t%d", dt, a[i], n[key]
            for (k = 1; k <= nobs; k++) { o = obs[k]; printf "\t%.6g\t%.6g\t%.6g", sum[key, o] / n[key], lo[key, o], hi[key, o] }
            print ""
        }
    }
}
