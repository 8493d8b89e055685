# recipes/fig6_select.awk - the rows of one grid (or cut, or line) of the
# phase-diagram sweep, in grid order, with the column names of Fig. 6.
#
#   awk -v dt=0.02 -v P0list='-0.5 0 ...' -v ablist='0 0.25 ...' \
#       -f recipes/fig6_select.awk data/fig6/sweep.tsv
#
# Input: the sweep's TSV (recipes/sweep.mk; grid columns P0 ab alpha dt,
# run_ok, the vmanalyze summary columns of fig6_COLUMNS).  Output: a header
# and one row per (alpha_beta, P0) of the lists, alpha_beta slowest, each
# list in the order given; every point must be in the sweep (exit 1 if not).
# made_only=1 (a preview of a partial sweep): only the values of P0 and of
# ab that have a run made (run_ok 0 or 1) at this dt, so that the grid of
# the points made is drawn without the gaps of the points still to make
# (all of them when none is made).
# Columns (vmanalyze summary name in brackets where it differs):
#   P0 alpha_beta [ab] dt run_ok q q_se s s_se v v_se Cv T [tension] T_se
#   dev_sigma [dev_sigma_el] dev_sigma_se P [shape_index] P_se k_T1 k_T1_se
#   t2_count [N_T2: extrusions in the window] N_T1 twisted
# '#' lines of the input are passed through (provenance of the runs).
# keep the n values of list L that are in set S, in order; the new count
function keep(L, n, S,    i, k) { k = 0; for (i = 1; i <= n; i++) if ((L[i] + 0) in S) L[++k] = L[i]; return k }
function die(m) { print "fig6_select.awk: " m > "/dev/stderr"; err = 1; exit 1 }
BEGIN {
    FS = OFS = "\t"
    nout = split("P0 alpha_beta dt run_ok q q_se s s_se v v_se Cv T T_se dev_sigma dev_sigma_se P P_se k_T1 k_T1_se t2_count N_T1 twisted", out, " ")
    split("P0 ab dt run_ok q q_se s s_se v v_se Cv tension tension_se dev_sigma_el dev_sigma_el_se shape_index shape_index_se k_T1 k_T1_se N_T2 N_T1 twisted", src, " ")
}
/^#/ { if ($0 ~ /^# (vmsim git commit|failed run|runs? not made)/) print; next }
!h { for (i = 1; i <= NF; i++) col[$i] = i
     for (j = 1; j <= nout; j++) if (!(src[j] in col)) die("no column " src[j] " in " FILENAME)
     h = 1; next }
($(col["dt"]) + 0 == dt + 0) { row[$(col["P0"]) + 0, $(col["ab"]) + 0] = $0
    if ($(col["run_ok"]) != -1) { madeP[$(col["P0"]) + 0]; madeA[$(col["ab"]) + 0]; nmade++ } }
END {
    if (err) exit 1
    s = out[1]; for (j = 2; j <= nout; j++) s = s OFS out[j]; print s
    np = split(P0list, P, " "); na = split(ablist, A, " ")
    if (made_only && nmade) { np = keep(P, np, madeP); na = keep(A, na, madeA) }
    for (a = 1; a <= na; a++) for (p = 1; p <= np; p++) {
        k = (P[p] + 0) SUBSEP (A[a] + 0)
        if (!(k in row)) die("no run at P0 = " P[p] ", alpha_beta = " A[a] ", dt = " dt " in the sweep")
        split(row[k], f, "\t")
        s = f[col[src[1]]]; for (j = 2; j <= nout; j++) s = s OFS f[col[src[j]]]; print s
    }
}
