# recipes/figS3.awk - the numbers of Fig. S3 the report quotes (paper/src/figS3.md).
#
#   awk -v dt=0.02 -v q_min=0.2 -v v_min=5e-4 -v kT1_min=1e-5 -f recipes/figS3.awk \
#       part=sweep sweep.tsv part=shear shear_summary.tsv part=ref3 fig3/sweep.tsv \
#       part=ref5 fig5/summary.tsv corr=n0_ab2_dt0.02 corr_n0_ab2_dt0.02.tsv ... | sort
#
# Inputs: the steady-state sweep (columns align_n ab dt seed run_ok q k_T1 v
# v_se cells_end), the n = 0 shear numbers per ab (recipes/fig5.awk: alpha_beta
# G0 gamma_c gamma_half rigid), Fig. 3's sweep (the neighbour average: ab
# run_ok q), Fig. 5's summary (the same columns as the shear numbers), and
# the C_Q files named by corr= (vmanalyze corr: R C_v C_Q pairs, then
# '# v = ..; ..; l_Q = X').
# Only seed 1 enters the steady-state keys: n >= 1 is run for seed 1 alone
# (seeds 2 and 3 of n = 0 are there for the shear average), so every
# comparison across n is one run against one run.
# States, as Fig. 3 and S1: nematic if q >= q_min; plastic if also <v> >= v_min
# and k_T1 >= kT1_min.
# Keys (prefix figS3_):
#   rows, failed_runs, notmade_runs      steady states of seed 1, and those not usable
#   nN_abX_dtD_q, _kT1, _v, _cells       each run of seed 1 (_cells: live cells at
#                                        the end, of the initial N; q is the mean of the
#                                        cells' q_J: local order, not long-range)
#   nN_abX_dtD_lQ, _CQfar                where a corr file is given: the first zero
#                                        of C_Q (nan when C_Q stays positive out to
#                                        half the box), and the mean of C_Q over the
#                                        outer half of its range (R > R_max / 2):
#                                        long-range order keeps it clearly above 0
#   CQfar_nge1_min_abX_dtD               the smallest _CQfar over n = 1..3 (is the
#                                        order system-wide for every n >= 1)
#   lQ_rises_abX_dtD                     1 if l_Q does not fall from n = 1 to 2 to 3
#                                        (nan counts as longer than any finite l_Q),
#                                        0 if it does, nan without all three
#   q_spread_n123_max, _ab               largest spread (max - min) of q over n = 1..3
#                                        at one ab > 1 (dt), and where
#   q_dev_ref_n123_max, _ab              largest |q(n) - q_ref| over n = 1..3, ab > 1,
#                                        q_ref from Fig. 3 at the same ab
#   kT1_ratio_n123_max, _ab              largest max/min of k_T1 over n = 1..3 at one
#                                        ab > 1 with all three above 0 (dt)
#   v_incr_D_of                          at step D: the activities where the runs of
#                                        n = 1..3 are all plastic
#   v_incr_D_n, v_incr_D_sig             of those, where <v> rises strictly from n = 1
#                                        to 2 to 3, and where each rise exceeds the
#                                        two standard errors combined (sqrt(se1^2 + se2^2))
#   v_incr0_D_n                          where it also rises from n = 0 (plastic too)
#   shear_n0_gamma_c_min, _max, _n       gamma_c of n = 0 over the rigid activities
#                                        1 < ab < 2 (the soft solid's range)
#   shear_ref_gamma_c_min, _max, _n      the same from Fig. 5 (neighbour average)
#   shear_n0_gamma_half_min, _max, _n    gamma_half (the midpoint of the stress's
#   shear_ref_gamma_half_min, _max, _n   rise) over the same activities, n = 0 and
#                                        Fig. 5
#   shear_G0_ratio_min, _max, _n         G0 of n = 0 over Fig. 5's G0 at the activities
#                                        where both are rigid, 1 < ab < 2
#   shear_n0_rigid_abs                   the activities where n = 0 keeps a yield stress
function fail(msg) { print "figS3.awk: " msg > "/dev/stderr"; err = 1; exit 2 }
function g(x) { return x == "nan" || x == "" ? "nan" : (x == 0) ? "0" : sprintf("%.3g", x) }
function out(k, v) { print "figS3_" k "\t" v }
function num(x) { return x != "nan" && x != "" && x == x + 0 }
function plastic(k) { return (k in Q) && Q[k] + 0 >= q_min && V[k] + 0 >= v_min && K[k] + 0 >= kT1_min }
# l_Q with "never crosses 0 within half the box" as the longest
function lq(st) { return !(st in lQ) ? "" : num(lQ[st]) ? lQ[st] + 0 : 1e300 }
function rises(k1, k2) { return V[k2] - V[k1] > sqrt(VS[k1] ^ 2 + VS[k2] ^ 2) }
# the range of the values of NAME (rn: how many), and its three keys
function widen(name, x) {
    rn[name]++
    if (!(name in rlo) || x < rlo[name]) rlo[name] = x
    if (!(name in rhi) || x > rhi[name]) rhi[name] = x
}
function out_range(name) {
    out(name "_n", rn[name] + 0)
    out(name "_min", (name in rlo) ? g(rlo[name]) : "nan")
    out(name "_max", (name in rhi) ? g(rhi[name]) : "nan")
}
BEGIN {
    FS = OFS = "\t"
    if (dt == "" || q_min == "" || v_min == "" || kT1_min == "") fail("give -v dt= q_min= v_min= kT1_min=")
    q_min += 0; v_min += 0; kT1_min += 0
}
# corr= names the next file; the assignment is read before that file's first line
FNR == 1 { h = 0; ch = 0; delete c; if (corr != "") { cstem = corr; corr = "" } else cstem = "" }
cstem != "" {
    if ($0 ~ /^# v = .*l_Q = /) { x = $0; sub(/.*l_Q = /, "", x); lQ[cstem] = x }
    else if (!/^#/ && !ch) { for (i = 1; i <= NF; i++) cc[$i] = i; ch = 1 }
    else if (!/^#/) { nb[cstem]++; cR[cstem, nb[cstem]] = $cc["R"]; cQ[cstem, nb[cstem]] = $cc["C_Q"] }
    next
}
/^#/ { next }
!h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1
     if (part == "sweep") need = "align_n ab dt seed run_ok q k_T1 v v_se cells_end"
     else if (part == "shear" || part == "ref5") need = "alpha_beta G0 gamma_c gamma_half rigid"
     else if (part == "ref3") need = "ab run_ok q"
     else fail("unknown part '" part "'")
     n = split(need, nd, " ")
     for (i = 1; i <= n; i++) if (!(nd[i] in c)) fail(FILENAME ": no column " nd[i])
     next }
part == "sweep" {
    if ($c["seed"] != 1) next
    k = $c["align_n"] SUBSEP ($c["ab"] + 0) SUBSEP ($c["dt"] + 0)
    rows++
    if ($c["run_ok"] == -1) { notmade = notmade " n" $c["align_n"] "_ab" $c["ab"] "_dt" $c["dt"]; next }
    if ($c["run_ok"] != 1 || !num($c["q"])) { failed = failed " n" $c["align_n"] "_ab" $c["ab"] "_dt" $c["dt"]; next }
    Q[k] = $c["q"]; K[k] = $c["k_T1"]; V[k] = $c["v"] + 0; VS[k] = num($c["v_se"]) ? $c["v_se"] + 0 : 0
    CE[k] = $c["cells_end"]
    abs[$c["ab"] + 0] = 1; dts[$c["dt"] + 0] = 1
    next
}
part == "ref3" { if ($c["run_ok"] == 1) Qref[$c["ab"] + 0] = $c["q"]; next }
part == "shear" || part == "ref5" {
    a = $c["alpha_beta"] + 0
    if (part == "shear" && $c["rigid"] == 1) rigid_abs = rigid_abs (rigid_abs == "" ? "" : " ") $c["alpha_beta"]
    # the soft solid of Fig. 3/5 lies between the I-N point (1) and the onset
    # of flow (~2); only where the tissue keeps a yield stress
    p = part == "shear" ? "n0" : "ref"
    soft = $c["rigid"] == 1 && a > 1 && a < 2
    if (soft && num($c["gamma_c"])) widen("shear_" p "_gamma_c", $c["gamma_c"] + 0)
    if (soft && num($c["gamma_half"])) widen("shear_" p "_gamma_half", $c["gamma_half"] + 0)
    if (soft && num($c["G0"])) G0[p, a] = $c["G0"] + 0
    next
}
END {
    if (err) exit 2
    out("rows", rows + 0)
    out("failed_runs", failed == "" ? "none" : substr(failed, 2))
    out("notmade_runs", notmade == "" ? "none" : substr(notmade, 2))
    for (k in Q) {
        split(k, f, SUBSEP)
        st = "n" f[1] "_ab" f[2] "_dt" f[3]
        out(st "_q", g(Q[k])); out(st "_kT1", g(K[k])); out(st "_v", g(V[k])); out(st "_cells", CE[k])
        if (st in lQ) out(st "_lQ", g(lQ[st]))
        if (st in nb) {
            rmax = cR[st, nb[st]] + 0; sum = 0; m = 0
            for (i = 1; i <= nb[st]; i++) if (cR[st, i] + 0 > rmax / 2 && num(cQ[st, i])) { sum += cQ[st, i]; m++ }
            CF[st] = m ? sum / m : "nan"
            out(st "_CQfar", g(CF[st]))
        }
    }
    # the correlation of Q across n at each activity and step that has corr files
    for (k in Q) {
        split(k, f, SUBSEP)
        if (f[1] != 1) continue
        tail = "_ab" f[2] "_dt" f[3]
        if (!(("n1" tail) in CF)) continue
        mn = ""; all = 1
        for (n = 1; n <= 3; n++) { st = "n" n tail
            if (!(st in CF) || !num(CF[st])) { all = 0; continue }
            if (mn == "" || CF[st] + 0 < mn) mn = CF[st] + 0 }
        out("CQfar_nge1_min" tail, all ? g(mn) : "nan")
        l1 = lq("n1" tail); l2 = lq("n2" tail); l3 = lq("n3" tail)
        out("lQ_rises" tail, (l1 == "" || l2 == "" || l3 == "") ? "nan" : (l1 <= l2 && l2 <= l3) ? 1 : 0)
    }
    # n = 1..3 against each other and against the neighbour average, above the
    # I-N point (alpha beta = 1): below it q is near zero at every n
    sp = -1; dv = -1; kr = -1
    for (a in abs) {
        if (a + 0 <= 1) continue
        lo = hi = ""; klo = khi = ""; all = 1
        for (n = 1; n <= 3; n++) {
            k = n SUBSEP a SUBSEP (dt + 0)
            if (!(k in Q)) { all = 0; continue }
            q = Q[k] + 0
            if (lo == "" || q < lo) lo = q
            if (hi == "" || q > hi) hi = q
            if ((a + 0) in Qref) { d = q - Qref[a + 0]; if (d < 0) d = -d; if (d > dv) { dv = d; dva = a } }
            kk = K[k] + 0
            if (kk <= 0) all = 0
            if (klo == "" || kk < klo) klo = kk
            if (khi == "" || kk > khi) khi = kk
        }
        if (lo != "" && hi - lo > sp) { sp = hi - lo; spa = a }
        if (all && klo > 0 && khi / klo > kr) { kr = khi / klo; kra = a }
    }
    out("q_spread_n123_max", sp >= 0 ? g(sp) : "nan"); out("q_spread_n123_ab", sp >= 0 ? spa : "nan")
    out("q_dev_ref_n123_max", dv >= 0 ? g(dv) : "nan"); out("q_dev_ref_n123_ab", dv >= 0 ? dva : "nan")
    out("kT1_ratio_n123_max", kr >= 0 ? g(kr) : "nan"); out("kT1_ratio_n123_ab", kr >= 0 ? kra : "nan")
    # <v> against n where the tissue is a plastic solid at every n >= 1
    for (d in dts) {
        ni = 0; nsig = 0; ni0 = 0; nof = 0
        for (a in abs) {
            k1 = 1 SUBSEP a SUBSEP d; k2 = 2 SUBSEP a SUBSEP d; k3 = 3 SUBSEP a SUBSEP d; k0 = 0 SUBSEP a SUBSEP d
            if (!plastic(k1) || !plastic(k2) || !plastic(k3)) continue
            nof++
            inc = V[k1] < V[k2] && V[k2] < V[k3]
            ni += inc
            nsig += rises(k1, k2) && rises(k2, k3)
            ni0 += inc && plastic(k0) && V[k0] < V[k1]
        }
        out("v_incr_" d "_n", ni); out("v_incr_" d "_sig", nsig); out("v_incr_" d "_of", nof); out("v_incr0_" d "_n", ni0)
    }
    out_range("shear_n0_gamma_c"); out_range("shear_ref_gamma_c")
    out_range("shear_n0_gamma_half"); out_range("shear_ref_gamma_half")
    out("shear_n0_rigid_abs", rigid_abs == "" ? "none" : rigid_abs)
    for (gk in G0) {
        split(gk, ga, SUBSEP)
        if (ga[1] == "n0" && (("ref", ga[2]) in G0) && G0["ref", ga[2]] != 0)
            widen("shear_G0_ratio", G0[gk] / G0["ref", ga[2]])
    }
    out_range("shear_G0_ratio")
}
