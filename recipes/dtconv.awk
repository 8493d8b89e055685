# recipes/dtconv.awk - the numbers of the time-step study the report quotes.
#
#   awk -f recipes/dtconv.awk summary.tsv stability.tsv edges_*.tsv > values.tsv
#
# Keys (all prefixed dtc_), "n/a" where the point is missing or failed:
#   abX_LABEL_q, _s, _v, _kT1, _NT1, _t2, _t2rate   the summary row at ab = X for
#       LABEL = dt0.02, dt0.01, dt0.005 (the paper's model at that step),
#       raised (dt = 0.02, T1 lengths 0.03 / 0.045), equal (dt = 0.01, equal weights)
#   abX_kT1ratio_01_02      k_T1(dt = 0.01) / k_T1(dt = 0.02)
#   abX_kT1ratio_005_01     k_T1(dt = 0.005) / k_T1(dt = 0.01)
#   lc_dtY, T_dtY, lcratio_dtY    l_c, tension and l_c / (T dt / nu) at P0 = -0.5
#   lcratio_max             the largest |l_c / (T dt / nu) - 1| over the table
#   edges_abX_LABEL_below01, _below03, _total, _frac01, _frac03   edge counts
#       below 0.01 and 0.03 in the window (vmanalyze edges)
BEGIN { FS = "\t"; OFS = "\t"; print "key", "value" }
function lab(dt, var) {
    if (var == "t1_raised") return "raised"
    if (var == "equal_weights") return "equal"
    return "dt" dt
}
function put(k, v) { print "dtc_" k, v }
function g(x) { return (x == "" || x == "nan") ? "n/a" : sprintf("%.3g", x) }
FNR == 1 { nfile++; hdr = 0; if (FILENAME ~ /edges_ab/) { split(FILENAME, a, "edges_ab"); ename = a[2]; sub(/\.tsv$/, "", ename) } }
/^#/ {
    if (FILENAME ~ /edges_ab/ && $0 ~ /^# (total_edges|below_)/) {
        split($0, w, " "); key = w[2]; sub(/^below_0\./, "below", key); ecount[ename, key] = w[3]
    }
    next
}
!hdr { for (i = 1; i <= NF; i++) col[nfile, $i] = i; hdr = 1; next }
nfile == 1 {
    ab = $col[1, "alpha_beta"]; L = lab($col[1, "dt"], $col[1, "variant"]); ok = $col[1, "run_ok"]
    pts[ab, L] = 1; abs[ab] = 1
    q[ab, L] = ok ? $col[1, "q"] : ""; s[ab, L] = ok ? $col[1, "s"] : ""; v[ab, L] = ok ? $col[1, "v"] : ""
    k[ab, L] = ok ? $col[1, "k_T1"] : ""; n[ab, L] = ok ? $col[1, "N_T1"] : ""
    t2[ab, L] = ok ? $col[1, "t2_count"] : ""; t2r[ab, L] = ok ? $col[1, "t2_rate"] : ""
    next
}
nfile == 2 {
    if ($col[2, "P0"] == -0.5) {
        d = $col[2, "dt"]; put("lc_dt" d, sprintf("%.4f", $col[2, "l_c"])); put("T_dt" d, sprintf("%.3f", $col[2, "T"]))
        put("lcratio_dt" d, sprintf("%.3f", $col[2, "ratio"]))
    }
    r = $col[2, "ratio"] - 1; if (r < 0) r = -r; if (r > rmax) rmax = r
    next
}
END {
    put("lcratio_max", sprintf("%.3f", rmax))
    nl = split("dt0.02 dt0.01 dt0.005 raised equal", labels, " ")
    for (ab in abs) {
        for (i = 1; i <= nl; i++) {
            L = labels[i]; p = "ab" ab "_" L "_"
            if (!((ab, L) in pts)) continue
            put(p "q", g(q[ab, L])); put(p "s", g(s[ab, L])); put(p "v", g(v[ab, L]))
            put(p "kT1", g(k[ab, L])); put(p "NT1", n[ab, L] == "" ? "n/a" : n[ab, L])
            put(p "t2", t2[ab, L] == "" ? "n/a" : t2[ab, L]); put(p "t2rate", g(t2r[ab, L]))
        }
        k2 = k[ab, "dt0.02"]; k1 = k[ab, "dt0.01"]; k5 = k[ab, "dt0.005"]
        put("ab" ab "_kT1ratio_01_02", (k2 > 0 && k1 != "") ? sprintf("%.3g", k1 / k2) : "n/a")
        put("ab" ab "_kT1ratio_005_01", (k1 > 0 && k5 != "") ? sprintf("%.3g", k5 / k1) : "n/a")
    }
    for (key in ecount) {
        split(key, kk, SUBSEP); e = kk[1]
        if (kk[2] == "total_edges") {
            tot = ecount[e, "total_edges"]; put("edges_ab" e "_total", tot)
            put("edges_ab" e "_below01", ecount[e, "below01"]); put("edges_ab" e "_below03", ecount[e, "below03"])
            put("edges_ab" e "_frac01", tot > 0 ? sprintf("%.2g", ecount[e, "below01"] / tot) : "n/a")
            put("edges_ab" e "_frac03", tot > 0 ? sprintf("%.2g", ecount[e, "below03"] / tot) : "n/a")
        }
    }
}
