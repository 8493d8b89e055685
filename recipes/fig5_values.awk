# recipes/fig5_values.awk - the Fig. 5 numbers the report quotes, as key value
# lines (recipes/fill.awk), from data/fig5/checks.tsv (recipes/fig5.awk).
#
#   awk -v dt=0.02 -v dt2=0.01 -v dgamma=0.01 -v half=0.005 -f recipes/fig5_values.awk checks.tsv
#
# Keys: fig5_<set>ab<AB>_<X> and _<X>_se for X in G0 gamma_c sigma_max sigma_py
# gamma_half, and fig5_<set>ab<AB>_seeds, _peaks, _failed, where <set> is
# empty for (dt, dgamma), "dt2_" for (dt2, dgamma) and "half_" for (dt, half);
# fig5_groups and fig5_failed (runs failed numerically, all sets).
BEGIN { FS = OFS = "\t"; print "key", "value" }
/^#/ { next }
!h { for (i = 1; i <= NF; i++) c[$i] = i; nf = NF; hn = split($0, H, "\t"); h = 1; next }
{
    set = ""
    if ($c["dt"] + 0 == dt + 0 && $c["dgamma"] + 0 == dgamma + 0) set = ""
    else if ($c["dt"] + 0 == dt2 + 0 && $c["dgamma"] + 0 == dgamma + 0) set = "dt2_"
    else if ($c["dt"] + 0 == dt + 0 && $c["dgamma"] + 0 == half + 0) set = "half_"
    else next
    groups++; failed += $c["failed"]
    p = "fig5_" set "ab" $c["alpha_beta"] "_"
    for (i = 4; i <= hn; i++) print p H[i], $i
}
END { print "fig5_groups", groups + 0; print "fig5_failed", failed + 0 }
