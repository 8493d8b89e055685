# recipes/fig5_values.awk - the Fig. 5 numbers the report quotes, as key value
# lines (recipes/fill.awk), from data/fig5/checks.tsv (recipes/fig5.awk).
#
#   awk -v dt=0.02 -v dt2=0.01 -v dgamma=0.01 -v half=0.005 -f recipes/fig5_values.awk checks.tsv
#
# Keys: fig5_<set>ab<AB>_<X> and _<X>_se for X in G0 gamma_c sigma_max sigma_py
# gamma_half gamma_peak, and fig5_<set>ab<AB>_seeds, _peaks, _failed, where <set> is
# empty for (dt, dgamma), "dt2_" for (dt2, dgamma) and "half_" for (dt, half);
# fig5_groups and fig5_failed (runs failed numerically, all sets);
# fig5_ratio_ab<AB>_sigma_max and _sigma_py: the (dt, dgamma) value over the
# (dt2, dgamma) one, at every ab that has both (how much the step matters).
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
    if (set != "half_") { ab = $c["alpha_beta"]; smax[set, ab] = $c["sigma_max"]; spy[set, ab] = $c["sigma_py"]
                         if (!(ab in seen)) { seen[ab] = 1; order[++nab] = ab } }
}
function ratio(a, b) { return (b + 0 != 0 && a != "nan" && b != "nan") ? sprintf("%.3g", a / b) : "nan" }
END {
    print "fig5_groups", groups + 0; print "fig5_failed", failed + 0
    for (i = 1; i <= nab; i++)
        if (("", ab = order[i]) in smax && ("dt2_", ab) in smax) {
            print "fig5_ratio_ab" ab "_sigma_max", ratio(smax["", ab], smax["dt2_", ab])
            print "fig5_ratio_ab" ab "_sigma_py", ratio(spy["", ab], spy["dt2_", ab])
        }
}
