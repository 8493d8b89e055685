# recipes/fig6_values.awk - the numbers the report quotes for the paper's
# claims about the phase diagram, at one time step (recipes/fig6.mk).
#
#   awk -v dt=0.02 -v P0G=3.81 -f recipes/fig6_values.awk part=states states.tsv \
#       part=lines lines.tsv part=triple triple.tsv part=cut cut_states.tsv \
#       part=cutlines cut_lines.tsv part=fit lvfit.tsv
#
# Output: key value rows, keys fig6_<dt>_... (dt0.02, dt0.01), or
# fig6<tag>_<dt>_... with -v tag=TAG (the preview of a partial sweep: tag
# preview, the parts states, lines, triple, and cut, cutlines, fit once the
# sweep's stage 3 is made):
#   n_STATE           grid points in each state (none: no data; iso_flowing:
#                     isotropic and flowing, not one of the paper's five)
#   IN_min/max/mean   alpha beta of the I-N line over the P0 < P0G columns, IN_n
#   G_min/max/mean    P0^G over the alpha beta rows, G_n
#   T_max_above_G     largest <T> of a point with P0 > P0G
#   L_min/max         P0^L over its rows (L_n); SP_n
#   triple_IN_L_P0/_ab/_extrapolated, triple_IN_G_...
#   liquid_dev_ratio_max, liquid_T_min   over the liquid points
#   gas_q_max, gas_twisted_max   over the gas points (twisted: self-intersecting
#                     cells summed over the window's frames)
#   isoflow_P0_min    the smallest P0 of an isotropic, flowing point
#   P_liquid, P_nematic_solid   mean <P> of the liquid and nematic-solid points
#                     with alpha beta > 1 and P0 < P0G
#   cut_P0L, cut_P0G  on the cut (panel g); cut_P_liquid, cut_P_solid
#   lv_p, lv_p_se, lv_n   the fitted exponent of l_v against ab - 1 (panel f)
# nan where a quantity does not exist in the data.
BEGIN { FS = "\t"; pre = "fig6" tag "_dt" dt "_" }
FNR == 1 { hdr = 0 }
/^#/ || $0 == "" { next }
!hdr { delete c; for (i = 1; i <= NF; i++) c[$i] = i; hdr = 1; next }
part == "states" {
    s = $(c["state_name"]); n[s]++; P0 = $(c["P0"]) + 0; ab = $(c["alpha_beta"]) + 0
    if (P0 > P0G && $(c["T"]) != "nan" && (tmax == "" || $(c["T"]) + 0 > tmax)) tmax = $(c["T"]) + 0
    if (s == "liquid") {
        r = $(c["dev_ratio"]) + 0; if (rmax == "" || r > rmax) rmax = r
        T = $(c["T"]) + 0; if (tmin == "" || T < tmin) tmin = T
    }
    if (s == "gas") { q = $(c["q"]) + 0; if (gq == "" || q > gq) gq = q; tw = $(c["twisted"]) + 0; if (gtw == "" || tw > gtw) gtw = tw }
    if (s == "iso_flowing") acc("isoflow_P0", P0)
    if (ab > 1 && P0 < P0G && s == "liquid") { pl += $(c["P"]); npl++ }
    if (ab > 1 && P0 < P0G && (s == "soft_solid" || s == "plastic_solid")) { ps += $(c["P"]); nps++ }
    next
}
part == "lines" {
    L = $(c["line"]); P0 = $(c["P0"]) + 0; ab = $(c["alpha_beta"]) + 0
    if (L == "IN" && P0 < P0G) acc("IN", ab)
    if (L == "G") acc("G", P0)
    if (L == "L") acc("L", P0)
    if (L == "SP") acc("SP", ab)
    next
}
part == "triple" { t = $(c["name"]); out("triple_" t "_P0", $(c["P0"])); out("triple_" t "_ab", $(c["alpha_beta"]))
         out("triple_" t "_extrapolated", $(c["extrapolated"])); next }
part == "cut" {
    s = $(c["state_name"])
    if (s == "liquid") { cpl += $(c["P"]); ncpl++ }
    if (s == "soft_solid" || s == "plastic_solid") { cps += $(c["P"]); ncps++ }
    next
}
part == "cutlines" { if ($(c["line"]) == "L") cutL = $(c["P0"]); if ($(c["line"]) == "G") cutG = $(c["P0"]); next }
part == "fit" { out("lv_p", $(c["p"])); out("lv_p_se", $(c["p_se"])); out("lv_n", $(c["n"])); next }
function acc(k, x) { N[k]++; S[k] += x; if (!(k in MIN) || x < MIN[k]) MIN[k] = x; if (!(k in MAX) || x > MAX[k]) MAX[k] = x }
function out(k, v) { printf "%s%s\t%s\n", pre, k, v }
function g(x) { return sprintf("%.4g", x) }
END {
    ns = split("iso_solid soft_solid plastic_solid liquid gas iso_flowing none", S5, " ")
    for (i = 1; i <= ns; i++) out("n_" S5[i], n[S5[i]] + 0)
    nk = split("IN G L SP", K, " ")
    for (i = 1; i <= nk; i++) {
        k = K[i]; out(k "_n", N[k] + 0)
        if (k != "SP") {
            out(k "_min", N[k] ? g(MIN[k]) : "nan"); out(k "_max", N[k] ? g(MAX[k]) : "nan")
            out(k "_mean", N[k] ? g(S[k] / N[k]) : "nan")
        }
    }
    out("T_max_above_G", tmax == "" ? "nan" : g(tmax))
    out("liquid_dev_ratio_max", rmax == "" ? "nan" : g(rmax))
    out("liquid_T_min", tmin == "" ? "nan" : g(tmin))
    out("gas_q_max", gq == "" ? "nan" : g(gq)); out("gas_twisted_max", gtw == "" ? "nan" : gtw)
    out("isoflow_P0_min", "isoflow_P0" in MIN ? MIN["isoflow_P0"] : "nan")
    out("P_liquid", npl ? g(pl / npl) : "nan"); out("P_nematic_solid", nps ? g(ps / nps) : "nan")
    out("cut_P0L", cutL == "" ? "nan" : cutL); out("cut_P0G", cutG == "" ? "nan" : cutG)
    out("cut_P_liquid", ncpl ? g(cpl / ncpl) : "nan"); out("cut_P_solid", ncps ? g(cps / ncps) : "nan")
}
