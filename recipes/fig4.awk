# recipes/fig4.awk - the numbers of Fig. 4 the report quotes (paper/src/fig4.md).
#
#   awk -v from=FROM -v v_min=VM_V_MIN -f recipes/fig4.awk activity.tsv series_N<N1>_ab<ab>_dt<dt>.tsv ... | sort
# (one key and value a line, in no particular order: the recipe sorts them)
#
# Inputs: activity.tsv (recipes/fig4_row.sh, the N4 sweep, one row per ab and
# dt) and the N1 series (recipes/fig4_series.sh; ab and dt from the file
# name).  Keys, for each dt D present (prefix fig4_dtD_):
#   n1_abX_Ndp_pl, _Ndp          time mean of N_dp over the window (t >= from),
#                                plaquette and paper methods, N1 run at ab = X
#   n1_abX_Ndp_pl_is2            fraction of the window's frames with N_dp = 2 (plaquette)
#   n1_abX_unbalanced            fraction with net_charge != 0 (paper method)
#   n1_abX_v                     time mean of <v>
#   n4_rows                      N4 rows (ab values) with data
#   n4_ab_lo, n4_ab_hi           their smallest and largest ab
#   n4_v_lo, n4_v_hi, n4_Ndp_pl_lo, n4_Ndp_pl_hi   <v>, N_dp (plaquette) there
#   n4_v_rises, n4_Ndp_pl_rises  fraction of consecutive ab steps where it grows
#   n4_lv_max_ab, n4_lv_max      ab of the largest l_v and that l_v
#   n4_lv_falls_above_max        fraction of the steps above it where l_v falls
#   n4_unbalanced                mean over the rows of the fraction of frames
#                                whose paper-method net charge is not 0
#   n4_Cv, n4_Cv_disp            mean over the rows of <C_v> over R in [2, 4], from
#                                the saved velocities and from the displacements
#                                over the frame interval (columns Cv, Cv_disp)
#   n4_lv_disp_diff              largest |l_v - l_v_disp| over the rows
#   n4_lv_lo, n4_lv_hi           l_v at the smallest and the largest ab
#   n4_Ndp_pl_min, n4_Ndp_pl_min_ab   the smallest N_dp (plaquette) and its ab
#   n4_Ndp_pl_max, n4_Ndp_pl_max_ab   the largest and its ab
#   n4_Ndp_min, n4_Ndp_max       range over the rows of N_dp by the paper's algorithm
#   n4_Cv1_min, n4_Cv1_max       range over the rows of C_v at R = 1 (saved velocities)
#   n4_Cv1_disp_min, n4_Cv1_disp_max  the same from the displacements
#   n4_disp_cut                  rows whose displacement speed is below 5e-4, where
#                                the paper's rule sets <C_v> to 0 (Cv_disp = 0)
#   n4_Cv_disp_moving            mean of Cv_disp over the other rows
# and, with no dt prefix, where both steps have N4 rows (fig4_n4_...):
#   n4_ab_both_lo, n4_ab_both_hi the smallest and largest ab with a row at both
#   n4_{v,Ndp_pl,lv}_ratio_{lo,hi}   the dt = 0.01 value over the dt = 0.02 one there
# A key without data is "n/a".
function out(k, v) { printf "fig4_%s\t%s\n", k, v }
function g(x) { return sprintf("%.3g", x) }
# LO, HI: the range of a[d, 1..m] over its numbers ("" when all are nan)
function range(a, d, m,    k) {
    LO = HI = ""
    for (k = 1; k <= m; k++) if (a[d, k] != "nan") {
        if (LO == "" || a[d, k] + 0 < LO) LO = a[d, k] + 0
        if (HI == "" || a[d, k] + 0 > HI) HI = a[d, k] + 0
    }
}
function out_range(key, a, d, m) {
    range(a, d, m); out(key "_min", LO == "" ? "n/a" : g(LO)); out(key "_max", HI == "" ? "n/a" : g(HI))
}
BEGIN { FS = "\t"
        if (v_min == "") { print "fig4.awk: give -v v_min= (VM_V_MIN, src/analysis/thresholds.h)" > "/dev/stderr"; exit 2 }
        v_min += 0 }
FNR == 1 { file++; h = 0; isact = FILENAME ~ /activity/
    if (!isact) { ab = FILENAME; sub(/.*_ab/, "", ab); sub(/_dt.*/, "", ab)
                  dt = FILENAME; sub(/.*_dt/, "", dt); sub(/\.tsv$/, "", dt); dts[dt] = 1 } }
/^#/ { next }
!h { delete c; for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
isact {
    d = $c["dt"]; dts[d] = 1
    if ($c["frames"] + 0 == 0) next
    k = ++nr[d]; rab[d, k] = $c["ab"] + 0; rv[d, k] = $c["v"]; rn[d, k] = $c["Ndp_pl"]
    at[d, $c["ab"] + 0] = k
    rc1[d, k] = ("Cv1" in c) ? $c["Cv1"] : "nan"; rc1d[d, k] = ("Cv1_disp" in c) ? $c["Cv1_disp"] : "nan"
    rvd[d, k] = ("v_disp" in c) ? $c["v_disp"] : "nan"
    rnp[d, k] = $c["Ndp"]
    rl[d, k] = $c["l_v"]; ru[d, k] = $c["unbalanced"]
    rc[d, k] = $c["Cv"]; rcd[d, k] = ("Cv_disp" in c) ? $c["Cv_disp"] : "nan"; rld[d, k] = ("l_v_disp" in c) ? $c["l_v_disp"] : "nan"
    next
}
$c["time"] >= from - 1e-9 {
    key = dt SUBSEP ab; seen[key] = 1; abs1[dt, ab] = 1
    n[key]++; npl[key] += $c["N_dp_pl"]; npa[key] += $c["N_dp"]; is2[key] += $c["N_dp_pl"] == 2
    unb[key] += $c["net_charge"] != 0; sv[key] += $c["v"]
}
END {
    for (d in dts) {
        p = "dt" d "_"
        for (key in seen) {
            split(key, kk, SUBSEP); if (kk[1] != d) continue
            q = p "n1_ab" kk[2] "_"
            out(q "Ndp_pl", g(npl[key] / n[key])); out(q "Ndp", g(npa[key] / n[key]))
            out(q "Ndp_pl_is2", g(is2[key] / n[key])); out(q "unbalanced", g(unb[key] / n[key]))
            out(q "v", g(sv[key] / n[key]))
        }
        m = nr[d] + 0; out(p "n4_rows", m)
        if (m == 0) { out(p "n4_ab_lo", "n/a"); out(p "n4_ab_hi", "n/a"); continue }
        # rows are in sweep order (ab increasing)
        out(p "n4_ab_lo", rab[d, 1]); out(p "n4_ab_hi", rab[d, m])
        out(p "n4_v_lo", g(rv[d, 1])); out(p "n4_v_hi", g(rv[d, m]))
        out(p "n4_Ndp_pl_lo", g(rn[d, 1])); out(p "n4_Ndp_pl_hi", g(rn[d, m]))
        up = 0; un = 0; best = 1; su = 0
        for (k = 1; k <= m; k++) {
            su += ru[d, k]
            if (k > 1) { up += rv[d, k] > rv[d, k - 1]; un += rn[d, k] > rn[d, k - 1] }
            if (rl[d, k] != "nan" && (rl[d, best] == "nan" || rl[d, k] + 0 > rl[d, best] + 0)) best = k
        }
        out(p "n4_v_rises", m > 1 ? g(up / (m - 1)) : "n/a"); out(p "n4_Ndp_pl_rises", m > 1 ? g(un / (m - 1)) : "n/a")
        out(p "n4_unbalanced", g(su / m))
        sc = 0; scd = 0; ncd = 0; dmax = -1
        for (k = 1; k <= m; k++) {
            sc += rc[d, k]
            if (rcd[d, k] != "nan") { scd += rcd[d, k]; ncd++ }
            if (rl[d, k] != "nan" && rld[d, k] != "nan") { x = rl[d, k] - rld[d, k]; if (x < 0) x = -x; if (x > dmax) dmax = x }
        }
        out(p "n4_Cv", g(sc / m)); out(p "n4_Cv_disp", ncd ? g(scd / ncd) : "n/a")
        out(p "n4_lv_disp_diff", dmax >= 0 ? g(dmax) : "n/a")
        nmin = nmax = 1; ncut = 0; smv = 0; nmv = 0
        for (k = 1; k <= m; k++) {
            if (rn[d, k] + 0 < rn[d, nmin] + 0) nmin = k
            if (rn[d, k] + 0 > rn[d, nmax] + 0) nmax = k
            if (rvd[d, k] != "nan" && rcd[d, k] != "nan") { if (rvd[d, k] + 0 < v_min) ncut++; else { smv += rcd[d, k]; nmv++ } }
        }
        out(p "n4_Ndp_pl_min", g(rn[d, nmin])); out(p "n4_Ndp_pl_min_ab", rab[d, nmin])
        out(p "n4_Ndp_pl_max", g(rn[d, nmax])); out(p "n4_Ndp_pl_max_ab", rab[d, nmax])
        out_range(p "n4_Ndp", rnp, d, m)
        out_range(p "n4_Cv1", rc1, d, m); out_range(p "n4_Cv1_disp", rc1d, d, m)
        out(p "n4_disp_cut", ncut); out(p "n4_Cv_disp_moving", nmv ? g(smv / nmv) : "n/a")
        out(p "n4_lv_lo", rl[d, 1] == "nan" ? "none" : g(rl[d, 1]))
        out(p "n4_lv_hi", rl[d, m] == "nan" ? "none" : g(rl[d, m]))
        if (rl[d, best] == "nan") { out(p "n4_lv_max_ab", "n/a"); out(p "n4_lv_max", "n/a"); out(p "n4_lv_falls_above_max", "n/a"); continue }
        out(p "n4_lv_max_ab", rab[d, best]); out(p "n4_lv_max", g(rl[d, best]))
        f = 0; nf = 0
        for (k = best + 1; k <= m; k++) if (rl[d, k] != "nan" && rl[d, k - 1] != "nan") { nf++; f += rl[d, k] + 0 < rl[d, k - 1] + 0 }
        out(p "n4_lv_falls_above_max", nf ? g(f / nf) : "n/a")
    }
    # the two steps side by side, at the smallest and largest ab both have
    lo = ""; hi = ""
    for (k = 1; k <= nr["0.02"] + 0; k++) if (("0.01", rab["0.02", k]) in at) { if (lo == "") lo = k; hi = k }
    if (lo == "") { out("n4_ab_both_lo", "n/a"); out("n4_ab_both_hi", "n/a") }
    else {
        out("n4_ab_both_lo", rab["0.02", lo]); out("n4_ab_both_hi", rab["0.02", hi])
        split("lo hi", w, " "); ks[1] = lo; ks[2] = hi
        for (i = 1; i <= 2; i++) {
            a2 = ks[i]; a1 = at["0.01", rab["0.02", a2]]
            out("n4_v_ratio_" w[i], g(rv["0.01", a1] / rv["0.02", a2]))
            out("n4_Ndp_pl_ratio_" w[i], g(rn["0.01", a1] / rn["0.02", a2]))
            out("n4_lv_ratio_" w[i], (rl["0.01", a1] == "nan" || rl["0.02", a2] == "nan") ? "n/a" : g(rl["0.01", a1] / rl["0.02", a2]))
        }
    }
}
