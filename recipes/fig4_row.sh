#!/bin/sh
# recipes/fig4_row.sh - one row of data/fig4/activity.tsv (Fig. 4(e-g)) from
# a run's series and correlation TSVs (recipes/fig4.mk).
#
#   sh recipes/fig4_row.sh --header
#   sh recipes/fig4_row.sh AB DT N FROM SERIES.tsv CORR.tsv CORRDISP.tsv
#
# Columns:
#   ab dt N                   the run
#   frames                    frames of the series with time >= FROM (the window)
#   v v_sd                    mean and standard deviation of <v>(t) over them
#   Ndp Ndp_sd                N_dp of the paper's algorithm: mean, standard deviation
#   Ndp_pl Ndp_pl_sd          N_dp of the plaquette method: mean, standard deviation
#   net_abs                   mean |net_charge| of the paper's algorithm
#   unbalanced                fraction of the frames with net_charge != 0
#   Ndp_pl_min Ndp_pl_max     range of the plaquette N_dp over the window
#   Ndp_pl_is2                fraction of the window's frames with plaquette N_dp = 2
#   Cv l_v                    <C_v> over R in [2, 4] and the first zero of
#                             C_v (the '# v = ..' line of vmanalyze corr)
#   R_last Cv_last            the largest R of the C_v table (half the box,
#                             rounded down) and C_v there
#   Cv_disp l_v_disp          Cv and l_v of CORRDISP.tsv: C_v of the displacements
#                             over the frame interval (vmanalyze corr velocities=frames);
#                             nan without that file
#   Cv1 Cv1_disp v_disp       C_v in the first bin (R = 1) of CORR.tsv and of
#                             CORRDISP.tsv, and the mean displacement speed of
#                             CORRDISP.tsv (the '# v = ' of its line; Cv_disp is 0
#                             by the paper's rule when it is below 5e-4)
# A failed run (its series has no rows) gives NaN.
if [ "$1" = --header ]; then
    printf 'ab\tdt\tN\tframes\tv\tv_sd\tNdp\tNdp_sd\tNdp_pl\tNdp_pl_sd\tnet_abs\tunbalanced\tNdp_pl_min\tNdp_pl_max\tNdp_pl_is2\tCv\tl_v\tR_last\tCv_last\tCv_disp\tl_v_disp\tCv1\tCv1_disp\tv_disp\n'
    exit 0
fi
AB=$1 DT=$2 N=$3 FROM=$4 S=$5 C=$6 D=$7
awk -F'\t' -v ab="$AB" -v dt="$DT" -v N="$N" -v from="$FROM" '
    function sd(s, s2, n) { return n > 1 ? sqrt((s2 - s * s / n) / (n - 1)) : "nan" }
    FNR == 1 { f++ }
    # the "# v = ..; Cv_mean [2, 4] = X; l_v = Y; .." line of vmanalyze corr into pcv, plv
    function cv_line(line,    n, kv, i) {
        n = split(line, kv, ";")
        pv = kv[1]; sub(/.*= */, "", pv)
        for (i = 1; i <= n; i++) {
            if (kv[i] ~ /Cv_mean/) { sub(/.*= */, "", kv[i]); pcv = kv[i] }
            if (kv[i] ~ /l_v/) { sub(/.*= */, "", kv[i]); plv = kv[i] }
        }
    }
    f == 3 && /^# v = / { cv_line($0); cvd = pcv; lvd = plv; vd = pv; next }
    f == 3 && /^#/ { next }
    f == 3 { if (!h3) { for (i = 1; i <= NF; i++) c3[$i] = i; h3 = 1; next }
             if (cd1 == "") cd1 = $c3["C_v"]; next }
    f == 2 && /^# v = / { cv_line($0); cv = pcv; lv = plv; next }
    /^#/ { next }
    f == 2 { if (!h2) { for (i = 1; i <= NF; i++) c2[$i] = i; h2 = 1; next }
             rl = $c2["R"]; cl = $c2["C_v"]; if (c1 == "") c1 = $c2["C_v"]; next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    $c["time"] >= from - 1e-9 {
        n++; v = $c["v"]; a = $c["N_dp"]; b = $c["N_dp_pl"]; q = $c["net_charge"]
        sv += v; sv2 += v * v; sa += a; sa2 += a * a; sb += b; sb2 += b * b
        sq += q < 0 ? -q : q; un += q != 0; is2 += b == 2
        if (n == 1 || b < bmin) bmin = b; if (n == 1 || b > bmax) bmax = b
    }
    END {
        if (cv == "") cv = "nan"; if (lv == "") lv = "nan"; if (rl == "") rl = cl = "nan"
        if (cvd == "") cvd = "nan"; if (lvd == "") lvd = "nan"
        if (c1 == "") c1 = "nan"; if (cd1 == "") cd1 = "nan"; if (vd == "") vd = "nan"
        if (n == 0) { printf "%s\t%s\t%s\t0\tnan\tnan\tnan\tnan\tnan\tnan\tnan\tnan\tnan\tnan\tnan\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", ab, dt, N, cv, lv, rl, cl, cvd, lvd, c1, cd1, vd; exit }
        printf "%s\t%s\t%s\t%d\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%d\t%d\t%.6g\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", ab, dt, N, n,
            sv / n, sd(sv, sv2, n), sa / n, sd(sa, sa2, n), sb / n, sd(sb, sb2, n), sq / n, un / n, bmin, bmax, is2 / n, cv, lv, rl, cl, cvd, lvd, c1, cd1, vd
    }' "$S" "$C" "${D:-/dev/null}"
