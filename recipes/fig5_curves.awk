# recipes/fig5_curves.awk - Fig. 5(a): the stress-strain curves of each
# activity pooled over its seeds, increment by increment.
#
#   awk -f recipes/fig5_curves.awk ab=0.6 s1.tsv ab=0.6 s2.tsv ab=1.4 s1.tsv ...
#
# Input: `vmanalyze rheology RUN` curves (columns increment gamma ... sigma_xy
# sigma_smooth ...), each preceded by the ab=X assignment of its activity.
# Output, per activity in the order given, one row per increment that every
# seed reached: alpha_beta gamma sigma_mean sigma_lo sigma_hi smooth_mean seeds
# (lo, hi: the seeds' min and max; smooth_mean: the mean of the running means),
# a blank line between activities (gnuplot: index or a break in the line).
BEGIN { FS = OFS = "\t" }
FNR == 1 { file++; hdr = 0; if (!(ab in seen)) { seen[ab] = 1; abs[++na] = ab }; nf[ab]++ }
/^#/ { next }
!hdr { for (i = 1; i <= NF; i++) c[$i] = i; hdr = 1; next }
{
    k = $c["increment"]; s = $c["sigma_xy"] + 0
    key = ab SUBSEP k
    if (!(key in n)) { n[key] = 0; lo[key] = s; hi[key] = s; g[key] = $c["gamma"] }
    n[key]++; sum[key] += s; ssum[key] += $c["sigma_smooth"]
    if (s < lo[key]) lo[key] = s
    if (s > hi[key]) hi[key] = s
    if (k + 0 > kmax[ab] + 0) kmax[ab] = k
}
END {
    print "alpha_beta", "gamma", "sigma_mean", "sigma_lo", "sigma_hi", "smooth_mean", "seeds"
    for (a = 1; a <= na; a++) {
        ab = abs[a]
        if (a > 1) print ""
        for (k = 0; k <= kmax[ab]; k++) {
            key = ab SUBSEP k
            if (n[key] != nf[ab]) continue
            printf "%s\t%.10g\t%.10g\t%.10g\t%.10g\t%.10g\t%d\n", ab, g[key], sum[key] / n[key], lo[key], hi[key], ssum[key] / n[key], n[key]
        }
    }
}
