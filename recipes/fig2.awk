# recipes/fig2.awk - the numbers of Fig. 2 the report quotes, from the
# mean-field tables (bin/vmmeanfield output, one file per m).
#
#   awk -f recipes/fig2.awk meanfield_m-1.tsv meanfield_m+1.tsv > summary.tsv
#
# Keys (M is the file's m, written "m-1" or "m+1"):
#   M_rows                  grid points
#   M_last_isotropic_ab     largest ab with q = 0 ("none" if there is none)
#   M_first_nematic_ab      smallest ab with q > 0
#   M_max_dev_2q2           max |2 q^2 - (ab + m)| over the rows with q > 0
#   M_shape_order_mismatch  rows where (s > 0) differs from (q > 0 and ab > 0)
#   M_s_nondecreasing       1 if s never falls as ab grows
#   M_abX_q, _s, _lambda_x  values at ab = X for the X in the "at" lists below
BEGIN {
    FS = "\t"; OFS = "\t"
    at["m-1"] = "1.5 2 2.5 3"
    at["m+1"] = "0 1 2 3"
    nf = 0
}
function fail(msg) { print "fig2.awk: " msg > "/dev/stderr"; err = 1; exit 1 }
FNR == 1 { nf++; m = ""; header = 0; split("", col) }
/^# parameters:/ {
    if (match($0, /m=[-+0-9.eE]+/)) m = substr($0, RSTART + 2, RLENGTH - 2) + 0
    next
}
/^#/ { next }
!header {
    for (i = 1; i <= NF; i++) col[$i] = i
    if (!("ab" in col) || !("q" in col) || !("s" in col) || !("lambda_x" in col)) {
        fail(FILENAME ": missing columns")
    }
    if (m == "") fail(FILENAME ": no m in '# parameters:'")
    M = (m < 0 ? "m" m : "m+" m)
    order[nf] = M; mval[M] = m
    rows[M] = 0; lastiso[M] = "none"; firstnem[M] = "none"; maxdev[M] = 0
    mismatch[M] = 0; nondec[M] = 1; prevs[M] = -1
    header = 1
    next
}
{
    ab = $col["ab"] + 0; q = $col["q"] + 0; s = $col["s"] + 0; lx = $col["lambda_x"] + 0
    rows[M]++
    if (q == 0) lastiso[M] = $col["ab"]
    else if (firstnem[M] == "none") firstnem[M] = $col["ab"]
    if (q > 0) { d = 2 * q * q - (ab + m); if (d < 0) d = -d; if (d > maxdev[M]) maxdev[M] = d }
    if ((s > 0) != (q > 0 && ab > 0)) mismatch[M]++
    if (s < prevs[M]) nondec[M] = 0
    prevs[M] = s
    n = split(at[M], xs, " ")
    for (k = 1; k <= n; k++) {
        d = ab - xs[k]; if (d < 0) d = -d
        if (d < 1e-9) {
            val[M "_ab" xs[k] "_q"] = sprintf("%.4f", q)
            val[M "_ab" xs[k] "_s"] = sprintf("%.4f", s)
            val[M "_ab" xs[k] "_lambda_x"] = sprintf("%.4f", lx)
        }
    }
}
END {
    if (err) exit 1
    print "key", "value"
    for (f = 1; f <= nf; f++) {
        M = order[f]
        print M "_rows", rows[M]
        print M "_last_isotropic_ab", lastiso[M]
        print M "_first_nematic_ab", firstnem[M]
        print M "_max_dev_2q2", sprintf("%.1e", maxdev[M])
        print M "_shape_order_mismatch", mismatch[M]
        print M "_s_nondecreasing", nondec[M]
        n = split(at[M], xs, " ")
        for (k = 1; k <= n; k++) {
            key = M "_ab" xs[k]
            if (!((key "_q") in val)) fail("no row at ab = " xs[k] " for " M)
            print key "_q", val[key "_q"]
            print key "_s", val[key "_s"]
            print key "_lambda_x", val[key "_lambda_x"]
        }
    }
}
