# recipes/fig3.awk - the numbers of Fig. 3 the report quotes, from the
# activity sweep (data/fig3/sweep.tsv, made by the sweep template, recipes/sweep.mk).
#
#   awk -v v_thr=5e-4 -v kT1_thr=1e-5 [-v prefix=fig3c_] -f recipes/fig3.awk sweep.tsv > summary.tsv
#   (keys prefixed fig3_ by default)
#
# Thresholds (used by the *_above / *_below keys; the recipes pass VM_V_MIN and
# VM_KT1_MIN from src/analysis/thresholds.h):
#   v_thr   = 5e-4   the paper's own "negligible cell motion" cut (Appendix D,
#                    where <C_v> is set to 0 below it): over tau = 100 a cell
#                    moves 0.05 cell diameters
#   kT1_thr = 1e-5   one T1 per cell every 1e5 time units; over the paper's
#                    window (2e4, N = 1000) that is 200 T1s.  Sustained flow
#                    at <v> = v_thr needs a strain rate of order v_thr / L with
#                    L ~ 10-30 the flow's size, i.e. k_T1 of order 1e-5 (each T1
#                    relaxes a strain of order one of its cell)
# Keys (all prefixed fig3_):
#   rows, N, from, to, tau           grid size, cells at t = 0 (the N= of the
#                                    '# run parameters' line), window, lag of <v>
#   v_thr, kT1_thr                   the thresholds above
#   max_q_below1, _ab                largest q over ab < 1 and where
#   abX_q, _q_se, _s, _s_se, _v, _v_se, _kT1, _NT1, _tension, _dev_sigma_el,
#   _extruded                        the row at ab = X for X in `at` below
#                                    (extruded: N - cells_end, cells removed by T2;
#                                    "n/a" where the grid has no such row, as for
#                                    2, 2.2 and 2.8 at SCALE=quick)
#   max_extruded, _ab; first_ab_extruded   most cells removed by T2 in one run,
#                                    and the smallest ab with any ("none")
#   soft_max_v, _ab; soft_max_kT1, _ab, _NT1     max over 1 < ab < 2
#   soft_rows, soft_rows_v_above, soft_rows_kT1_above
#   plastic_min_v, _ab; plastic_min_kT1, _ab, _NT1   min over ab >= 2.2
#   plastic_rows, plastic_rows_v_below, plastic_rows_kT1_below
#   first_ab_v_above, first_ab_kT1_above   smallest ab with <v> > v_thr (k_T1 >
#                                    kT1_thr) such that every larger ab is above too
#   q_rises_above1, s_rises_above1   1 if q (s) increases from each grid point
#                                    with ab >= 1 to the next
#   notmade_runs                     the ab of runs not made yet (run_ok = -1 in a
#                                    partial sweep), "none" if none; left out like
#                                    failed runs
#   failed_runs                      the ab of runs that failed numerically
#                                    (run_ok = 0), "none" if none; their rows
#                                    are left out of every key above, and an
#                                    abX_* key of such a row reads "failed"
BEGIN {
    FS = "\t"; OFS = "\t"
    if (v_thr == "" || kT1_thr == "") { print "fig3.awk: give -v v_thr= and -v kT1_thr=" > "/dev/stderr"; err = 1; exit 2 }
    v_thr += 0; kT1_thr += 0
    if (prefix == "") prefix = "fig3_"
    at = "0.6 1.2 1.6 2 2.2 2.4 2.8 3"
    nat = split(at, xs, " ")
}
function fail(msg) { print "fig3.awk: " msg > "/dev/stderr"; err = 1; exit 1 }
function g(x) { return (x == 0) ? "0" : sprintf("%.2g", x) }
function f3(x) { return sprintf("%.3f", x) }
/^# run parameters/ { if (match($0, / N=[0-9]+/)) N0 = substr($0, RSTART + 3, RLENGTH - 3) + 0 }
/^#/ || /^$/ { next }
!header {
    for (i = 1; i <= NF; i++) col[$i] = i
    split("ab run_ok q q_se s s_se v v_se k_T1 N_T1 tension dev_sigma_el cells_end from to tau N", need, " ")
    if (N0 == "") fail(FILENAME ": no N= in the '# run parameters' line")
    for (k in need) if (!(need[k] in col)) fail(FILENAME ": no column " need[k])
    header = 1; next
}
$col["run_ok"] == -1 {   # a partial sweep (recipes/sweep.mk): not made yet
    notmade = notmade (notmade == "" ? "" : " ") $col["ab"]
    fab[$col["ab"] + 0] = 1
    next
}
$col["run_ok"] != 1 {
    failed = failed (failed == "" ? "" : " ") $col["ab"]
    fab[$col["ab"] + 0] = 1
    next
}
{
    n++
    for (c in col) d[n, c] = $col[c]
    ab[n] = $col["ab"] + 0
    if (n > 1 && ab[n] <= ab[n - 1]) fail("ab not increasing at row " n)
}
END {
    if (err) exit 1
    if (n < 2) fail("fewer than two rows")
    print "key", "value"
    print prefix "rows", n
    print prefix "failed_runs", (failed == "" ? "none" : failed)
    print prefix "notmade_runs", (notmade == "" ? "none" : notmade)
    print prefix "N", N0; print prefix "from", d[1, "from"]; print prefix "to", d[1, "to"]
    print prefix "tau", d[1, "tau"]
    print prefix "v_thr", v_thr; print prefix "kT1_thr", kT1_thr

    mq = -1
    for (i = 1; i <= n; i++) if (ab[i] < 1 && d[i, "q"] + 0 > mq) { mq = d[i, "q"] + 0; mqab = d[i, "ab"] }
    if (mq < 0) fail("no row with ab < 1")
    print prefix "max_q_below1", f3(mq); print prefix "max_q_below1_ab", mqab

    for (k = 1; k <= nat; k++) {
        r = 0
        for (i = 1; i <= n; i++) if (ab[i] == xs[k] + 0) r = i
        p = prefix "ab" xs[k]
        if (!r && (xs[k] + 0) in fab) {
            split("q q_se s s_se v v_se kT1 NT1 tension dev_sigma_el extruded", fkeys, " ")
            for (j = 1; j <= 11; j++) print p "_" fkeys[j], "failed"
            continue
        }
        if (!r) {
            split("q q_se s s_se v v_se kT1 NT1 tension dev_sigma_el extruded", fkeys, " ")
            for (j = 1; j <= 11; j++) print p "_" fkeys[j], "n/a"
            continue
        }
        print p "_q", f3(d[r, "q"]); print p "_q_se", g(d[r, "q_se"])
        print p "_s", f3(d[r, "s"]); print p "_s_se", g(d[r, "s_se"])
        print p "_v", g(d[r, "v"]); print p "_v_se", g(d[r, "v_se"])
        print p "_kT1", g(d[r, "k_T1"]); print p "_NT1", d[r, "N_T1"]
        print p "_tension", f3(d[r, "tension"]); print p "_dev_sigma_el", f3(d[r, "dev_sigma_el"])
        print p "_extruded", N0 - d[r, "cells_end"]
    }
    mx = 0; mxab = "none"; fx = "none"
    for (i = 1; i <= n; i++) {
        x = N0 - d[i, "cells_end"]
        if (x > 0 && fx == "none") fx = d[i, "ab"]
        if (x > mx) { mx = x; mxab = d[i, "ab"] }
    }
    print prefix "max_extruded", mx; print prefix "max_extruded_ab", mxab; print prefix "first_ab_extruded", fx

    # soft nematic solid, 1 < ab < 2: maxima; plastic, ab >= 2.2: minima
    sv = -1; sk = -1; ns = 0; nsv = 0; nsk = 0
    pv = -1; pk = -1; np = 0; npv = 0; npk = 0
    for (i = 1; i <= n; i++) {
        v = d[i, "v"] + 0; kk = d[i, "k_T1"] + 0
        if (ab[i] > 1 && ab[i] < 2) {
            ns++; nsv += (v > v_thr); nsk += (kk > kT1_thr)
            if (v > sv) { sv = v; svab = d[i, "ab"] }
            if (kk > sk) { sk = kk; skab = d[i, "ab"]; skn = d[i, "N_T1"] }
        }
        if (ab[i] >= 2.2 - 1e-9) {
            np++; npv += (v <= v_thr); npk += (kk <= kT1_thr)
            if (pv < 0 || v < pv) { pv = v; pvab = d[i, "ab"] }
            if (pk < 0 || kk < pk) { pk = kk; pkab = d[i, "ab"]; pkn = d[i, "N_T1"] }
        }
    }
    if (!ns) fail("no row with 1 < ab < 2")
    if (!np) fail("no row with ab >= 2.2")
    print prefix "soft_rows", ns; print prefix "soft_rows_v_above", nsv; print prefix "soft_rows_kT1_above", nsk
    print prefix "soft_max_v", g(sv); print prefix "soft_max_v_ab", svab
    print prefix "soft_max_kT1", g(sk); print prefix "soft_max_kT1_ab", skab; print prefix "soft_max_kT1_NT1", skn
    print prefix "plastic_rows", np; print prefix "plastic_rows_v_below", npv; print prefix "plastic_rows_kT1_below", npk
    print prefix "plastic_min_v", g(pv); print prefix "plastic_min_v_ab", pvab
    print prefix "plastic_min_kT1", g(pk); print prefix "plastic_min_kT1_ab", pkab; print prefix "plastic_min_kT1_NT1", pkn

    # onset: the smallest ab from which every grid point is above the threshold
    fv = "none"; fk = "none"
    for (i = n; i >= 1 && d[i, "v"] + 0 > v_thr; i--) fv = d[i, "ab"]
    for (i = n; i >= 1 && d[i, "k_T1"] + 0 > kT1_thr; i--) fk = d[i, "ab"]
    print prefix "first_ab_v_above", fv; print prefix "first_ab_kT1_above", fk

    rq = 1; rs = 1
    for (i = 1; i < n; i++) if (ab[i] >= 1) {
        if (d[i + 1, "q"] + 0 <= d[i, "q"] + 0) rq = 0
        if (d[i + 1, "s"] + 0 <= d[i, "s"] + 0) rs = 0
    }
    print prefix "q_rises_above1", rq; print prefix "s_rises_above1", rs
}
