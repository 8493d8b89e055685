# recipes/table1.awk - Table I: each state's measured <T>, <|dev sigma_el|>
# and l_v at its representative point, judged finite or vanishing.
#
#   awk -v rep='iso_solid:1.5:0.5 ...' -v T_min=0.01 -v dev_frac=0.5 -v v_min=5e-4 \
#       -f recipes/table1.awk dt=0.02 states.tsv dt=0.01 states_dt0.01.tsv lv=1 lv.tsv
#
# states*.tsv: bin/vmphase states (grid columns, state_name, dev_ref,
# dev_ratio); lv.tsv: dt point v Cv l_v l_Q frames (recipes/fig6.mk).
# Output, one row per state and dt: state dt P0 alpha_beta measured (the
# state our rules give there) q T T_se tension (finite: T >= T_min)
# dev_sigma dev_sigma_se dev_ref dev_ratio stress (finite: dev_ratio >=
# dev_frac) v flow (flows: v >= v_min) l_v (the first zero of C_v; nan
# for a tissue at rest, whose "velocities" are numerical noise).
function die(m) { print "table1.awk: " m > "/dev/stderr"; err = 1; exit 1 }
BEGIN { FS = OFS = "\t"; nr = split(rep, R, " ") }
FNR == 1 { hdr = 0 }
/^#/ || $0 == "" { next }
!hdr { for (i = 1; i <= NF; i++) c[FILENAME, $i] = i; hdr = 1; next }
lv { l[$(c[FILENAME, "dt"]) + 0, $(c[FILENAME, "point"])] = $(c[FILENAME, "l_v"]); next }
{
    k = dt + 0 SUBSEP $(c[FILENAME, "P0"]) + 0 SUBSEP $(c[FILENAME, "alpha_beta"]) + 0
    n = split("q T T_se dev_sigma dev_sigma_se dev_ref dev_ratio v state_name", want, " ")
    for (j = 1; j <= n; j++) {
        if (!((FILENAME, want[j]) in c)) die(FILENAME ": no column " want[j])
        val[k, want[j]] = $(c[FILENAME, want[j]])
    }
    have[k] = 1
}
END {
    if (err) exit 1
    print "state", "dt", "P0", "alpha_beta", "measured", "q", "T", "T_se", "tension", "dev_sigma", "dev_sigma_se", \
          "dev_ref", "dev_ratio", "stress", "v", "flow", "l_v"
    nd = split("0.02 0.01", D, " ")
    for (r = 1; r <= nr; r++) for (d = 1; d <= nd; d++) {
        split(R[r], f, ":")
        k = D[d] + 0 SUBSEP f[2] + 0 SUBSEP f[3] + 0
        if (!(k in have)) die("no grid point P0 = " f[2] ", ab = " f[3] " at dt = " D[d])
        T = val[k, "T"]; ratio = val[k, "dev_ratio"]; v = val[k, "v"]
        lvv = ((D[d] + 0, f[1]) in l) && v != "nan" && v + 0 >= v_min ? l[D[d] + 0, f[1]] : "nan"
        print f[1], D[d], f[2], f[3], val[k, "state_name"], val[k, "q"], T, val[k, "T_se"], \
              (T == "nan" ? "nan" : T + 0 >= T_min ? "finite" : "vanishing"), \
              val[k, "dev_sigma"], val[k, "dev_sigma_se"], val[k, "dev_ref"], ratio, \
              (ratio == "nan" ? "nan" : ratio + 0 >= dev_frac ? "finite" : "vanishing"), \
              v, (v == "nan" ? "nan" : v + 0 >= v_min ? "flows" : "no_flow"), lvv
    }
}
