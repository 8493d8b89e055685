# recipes/fig3_sweep.awk - one row of data/fig3/sweep.tsv from the analyses
# of one run (recipes/fig3.mk runs it once per activity ab).
#
#   awk -v ab=AB -v header=1 -f recipes/fig3_sweep.awk \
#       obs.tsv velocity.tsv t1rate.tsv t1series.tsv last.tsv
#
# Inputs, in this order (bin/vmanalyze output, '#' lines skipped):
#   1. obs RUN from=T1 mean=1          window means and block standard errors
#   2. velocity RUN from=T1 tau=TAU    <v>, v_se (standard error over origins)
#   3. t1rate RUN from=T1              N_T1, k_T1 over the whole window
#   4. t1rate RUN from=T1 series=1     one row per frame interval; k_T1_se is
#                                      the standard error of the k_T1 of
#                                      NBLOCKS (default 10) contiguous blocks of
#                                      these intervals, as obs does for its means
#   5. obs RUN from=T_END              the last frame: cells_end, the live
#                                      cells left after T2 extrusions
# header=1 prints the column header first.  A run that failed numerically
# (recipes/runs.mk leaves RUN.failed instead of RUN) gets a row of NaN with
# run_ok = 0:
#   awk -v ab=AB -v failed=1 -v header=0 -f recipes/fig3_sweep.awk /dev/null
# Output columns (units: lengths in sqrt(A0), times in nu/(Ka A0), stresses
# in Ka A0; alpha = beta = -sqrt(ab)):
#   ab alpha run_ok q q_se s s_se shape_index shape_index_se tension tension_se
#   dev_sigma_el dev_sigma_el_se energy energy_se cells cells_se cells_end
#   v v_se N_T1 k_T1 k_T1_se from to tau N
# cells: live cells averaged over the window (N minus the cells extruded by
# T2); N: the live cells k_T1 is normalised by (their window mean)
BEGIN {
    FS = "\t"; OFS = "\t"
    if (nblocks == "") nblocks = 10
    nobs = split("q s shape_index tension dev_sigma_el energy cells", obs, " ")
}
function fail(msg) { print "fig3_sweep.awk: " msg > "/dev/stderr"; err = 1; exit 1 }
function need(name, file) { if (!((file SUBSEP name) in col)) fail(FILENAME ": no column " name) }
FNR == 1 { nfile++; hdr = 0 }
/^#/ || /^$/ { next }
!hdr { for (i = 1; i <= NF; i++) col[nfile, $i] = i; hdr = 1; next }
nfile == 1 { for (k = 1; k <= nobs; k++) { need(obs[k], 1); need(obs[k] "_se", 1)
                 m[obs[k]] = $col[1, obs[k]]; m[obs[k] "_se"] = $col[1, obs[k] "_se"] }
             need("from", 1); need("to", 1); from = $col[1, "from"]; to = $col[1, "to"]; nrow[1]++; next }
nfile == 2 { need("v", 2); need("v_se", 2); need("tau", 2)
             v = $col[2, "v"]; v_se = $col[2, "v_se"]; tau = $col[2, "tau"]; nrow[2]++; next }
nfile == 3 { need("N_T1", 3); need("k_T1", 3); need("N", 3)
             nt1 = $col[3, "N_T1"]; kt1 = $col[3, "k_T1"]; N = $col[3, "N"]; nrow[3]++; next }
nfile == 4 { need("t_start", 4); need("t_end", 4); need("N_T1", 4)
             ni++; ts[ni] = $col[4, "t_start"]; te[ni] = $col[4, "t_end"]; cnt[ni] = $col[4, "N_T1"]; next }
nfile == 5 { need("cells", 5); cells_end = $col[5, "cells"]; nrow[5]++; next }
END {
    if (err) exit 1
    if (header) print "ab", "alpha", "run_ok", "q", "q_se", "s", "s_se", "shape_index", "shape_index_se", \
        "tension", "tension_se", "dev_sigma_el", "dev_sigma_el_se", "energy", "energy_se", \
        "cells", "cells_se", "cells_end", "v", "v_se", "N_T1", "k_T1", "k_T1_se", "from", "to", "tau", "N"
    if (failed) {
        printf "%s\t%.10g\t0", ab, -sqrt(ab)
        for (k = 1; k <= 24; k++) printf "\tnan"
        printf "\n"
        exit 0
    }
    if (nfile != 5) fail("expected 5 input files, got " nfile)
    if (nrow[5] != 1) fail("input 5: expected one data row (the last frame), got " nrow[5] + 0)
    for (f = 1; f <= 3; f++) if (nrow[f] != 1) fail("input " f ": expected one data row, got " nrow[f] + 0)
    if (ni < nblocks) fail("only " ni " frame intervals for " nblocks " blocks")
    # block k holds intervals lo..hi (contiguous, sizes differing by at most one)
    sum = 0
    for (k = 0; k < nblocks; k++) {
        lo = int(k * ni / nblocks) + 1; hi = int((k + 1) * ni / nblocks)
        c = 0; for (i = lo; i <= hi; i++) c += cnt[i]
        kb[k] = c / ((te[hi] - ts[lo]) * N); sum += kb[k]
    }
    mean = sum / nblocks; var = 0
    for (k = 0; k < nblocks; k++) var += (kb[k] - mean) ^ 2
    kt1_se = sqrt(var / (nblocks - 1) / nblocks)
    printf "%s\t%.10g\t1", ab, -sqrt(ab)
    for (k = 1; k <= nobs; k++) printf "\t%s\t%s", m[obs[k]], m[obs[k] "_se"]
    printf "\t%s\t%s\t%s\t%s\t%s\t%.10g\t%s\t%s\t%s\t%s\n", cells_end, v, v_se, nt1, kt1, kt1_se, from, to, tau, N
}
