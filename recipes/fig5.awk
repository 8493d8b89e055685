# recipes/fig5.awk - Fig. 5(b): the shear numbers of each activity, averaged
# over the seeds, from the sweep of shear runs (data/fig5/sweep.tsv: one row
# per run, vmanalyze rheology summary=1 behind the grid columns).
#
#   awk -v dt=0.02 -v dgamma=0.01 -f recipes/fig5.awk sweep.tsv   one row per ab of that set
#   awk -f recipes/fig5.awk sweep.tsv                             every (dt, dgamma, ab) group
#
# Columns: [dt dgamma] alpha_beta, then for X in G0 gamma_c sigma_max sigma_py
# gamma_half gamma_peak (the strain of sigma_max): X X_se (mean over the seeds whose run finished, run_ok = 1, and
# its standard error sd / sqrt(n); nan for one seed); peaks: seeds whose curve
# has a stress overshoot (rheology peak = 1); seeds: runs averaged; failed:
# runs that failed numerically (run_ok = 0; their rows hold nan); not_made:
# runs not made yet (run_ok = -1, rows of a partial sweep, make fig5-partial);
# rigid: 1 if the tissue keeps a yield stress, sigma_py more than twice its
# standard error above 0, else 0 (nan for one seed).  Where rigid = 0 the
# stress wanders about 0 and gamma_c has no meaning (the figure omits it).
# Groups appear in the order of their first row.
BEGIN { FS = OFS = "\t"; nq = split("G0 gamma_c sigma_max sigma_py gamma_half gamma_peak", Q, " ") }
/^#/ { next }
!h {
    for (i = 1; i <= NF; i++) c[$i] = i
    need = "ab dt shear_dgamma run_ok peak G0 gamma_c sigma_max sigma_py gamma_half gamma_peak"
    n = split(need, nd, " ")
    for (i = 1; i <= n; i++) if (!(nd[i] in c)) { print "fig5.awk: no column " nd[i] > "/dev/stderr"; exit 2 }
    h = 1; next
}
{
    if (dt != "" && ($c["dt"] + 0 != dt + 0 || $c["shear_dgamma"] + 0 != dgamma + 0)) next
    g = $c["dt"] SUBSEP $c["shear_dgamma"] SUBSEP $c["ab"]
    if (!(g in seen)) { seen[g] = 1; order[++ng] = g }
    if ($c["run_ok"] == -1) { not_made[g]++; next }
    if ($c["run_ok"] != 1) { failed[g]++; next }
    k = ++n_ok[g]
    peaks[g] += $c["peak"]
    for (q = 1; q <= nq; q++) val[g, q, k] = $c[Q[q]]
}
END {
    if (!h) { print "fig5.awk: no header" > "/dev/stderr"; exit 2 }
    hdr = (dt == "" ? "dt" OFS "dgamma" OFS : "") "alpha_beta"
    for (q = 1; q <= nq; q++) hdr = hdr OFS Q[q] OFS Q[q] "_se"
    print hdr, "peaks", "seeds", "failed", "not_made", "rigid"
    for (i = 1; i <= ng; i++) {
        g = order[i]; split(g, p, SUBSEP); n = n_ok[g] + 0
        line = (dt == "" ? p[1] OFS p[2] OFS : "") p[3]
        rigid = "nan"
        for (q = 1; q <= nq; q++) {
            m = 0; for (k = 1; k <= n; k++) m += val[g, q, k]
            if (n > 0) m /= n
            v = 0; for (k = 1; k <= n; k++) v += (val[g, q, k] - m) ^ 2
            se = n > 1 ? sqrt(v / (n - 1) / n) : 0
            line = line OFS (n > 0 ? sprintf("%.6g", m) : "nan") OFS (n > 1 ? sprintf("%.6g", se) : "nan")
            if (Q[q] == "sigma_py" && n > 1) rigid = m > 2 * se ? 1 : 0
        }
        print line, peaks[g] + 0, n, failed[g] + 0, not_made[g] + 0, rigid
    }
}
