# recipes/figS1.awk - Fig. S1's maps, crossings and report numbers (recipes/figS1.mk).
#
#   awk -v part=map -f recipes/figS1.awk b.tsv       the grid with each point's box
#   awk -v part=sp -v v_min=5e-4 -f recipes/figS1.awk b.tsv
#   awk -v part=summary -v q_min=0.2 -v v_min=5e-4 -f recipes/figS1.awk pan=a a.tsv pan=b b.tsv pan=c c.tsv
#
# Input: sweep TSVs of recipes/sweep.mk (grid columns ab, or alpha beta;
# run_ok; q, v, k_T1, ...).  Rows with run_ok != 1 are left out.
# map: abs_alpha abs_beta a_lo a_hi b_lo b_hi alpha_beta q v k_T1, each point
#   filling the box halfway to its neighbours (the outer ones as far out as in).
# sp: abs_beta abs_alpha, the soft-to-plastic crossings: between successive
#   |alpha| of one beta row, both nematic (q >= q_min), one plastic (<v> >=
#   v_min and k_T1 >= kT1_min) and one not, where log <v> crosses log v_min
#   (linear interpolation in log v against |alpha|).
# summary: key value rows figS1_...:
#   a_n, a_failed (run_ok = 0 or a NaN), a_q_min (over ab > 0), a_q_ab0 (at
#     ab = 0), a_soft_n (ab > 0, nematic, not plastic), a_plastic_ab_min (the
#     smallest ab of a plastic point: q >= q_min, <v> >= v_min, k_T1 >=
#     kT1_min), a_v_max;
#   b_n, b_IN_wrong (points on the wrong side of q = q_min: q >= q_min with
#     alpha beta < 1, or q < q_min with alpha beta > 1), b_IN_cross_min/_max
#     (alpha beta where q crosses q_min along each beta row);
#   c_n, c_q_min (m = +1: over every point), c_plastic_n, b_plastic_n,
#     b_failed, c_failed.
function die(m) { print "figS1.awk: " m > "/dev/stderr"; err = 1; exit 1 }
function abs(x) { return x < 0 ? -x : x }
function g(x) { return sprintf("%.4g", x) }
BEGIN { FS = OFS = "\t" }
FNR == 1 { hdr = 0; file++ }
/^#/ || $0 == "" { next }
!hdr { delete c; for (i = 1; i <= NF; i++) c[$i] = i; hdr = 1
       if (part != "summary" && !("alpha" in c && "beta" in c)) die(FILENAME ": no alpha and beta columns")
       next }
# a failed run, or a row whose q, v or k_T1 is NaN (mawk compares "nan" as a
# number), is counted and left out
$(c["run_ok"]) != 1 || $(c["q"]) == "nan" || $(c["v"]) == "nan" || $(c["k_T1"]) == "nan" {
    if (part == "summary") failed[pan]++
    next
}
part == "map" || part == "sp" {
    a = abs($(c["alpha"])) + 0; b = abs($(c["beta"])) + 0
    if (!(a in seenA)) { seenA[a]; A[++na] = a }
    if (!(b in seenB)) { seenB[b]; B[++nb] = b }
    Q[a, b] = $(c["q"]) + 0; V[a, b] = $(c["v"]) + 0; K[a, b] = $(c["k_T1"]) + 0; has[a, b] = 1
    next
}
part == "summary" {
    p = pan; n[p]++; q = $(c["q"]) + 0; v = $(c["v"]) + 0; kt = $(c["k_T1"]) + 0
    plastic = q >= q_min && v >= v_min && kt >= kT1_min
    ab = p == "a" ? $(c["ab"]) + 0 : $(c["alpha"]) * $(c["beta"])
    if (p == "a") {
        if (ab == 0) qab0 = q
        else { if (aqmin == "" || q < aqmin) aqmin = q; if (q >= q_min && !plastic) asoft++ }
        if (plastic && (apl == "" || ab < apl)) apl = ab
        if (avmax == "" || v > avmax) avmax = v
    } else {
        if (plastic) npl[p]++
        if (p == "b" && ((q >= q_min && ab < 1) || (q < q_min && ab > 1))) wrong++
        if (p == "c" && (cqmin == "" || q < cqmin)) cqmin = q
        if (p == "b") { a = abs($(c["alpha"])) + 0; b = abs($(c["beta"])) + 0
            if (!(a in sA)) { sA[a]; SA[++nsa] = a }; if (!(b in sB)) { sB[b]; SB[++nsb] = b }
            BQ[a, b] = q; bhas[a, b] = 1 }
    }
    next
}
function sortv(X, n,    i, j, t) { for (i = 2; i <= n; i++) { t = X[i]; for (j = i - 1; j >= 1 && X[j] > t; j--) X[j + 1] = X[j]; X[j + 1] = t } }
function lo(X, n, i) { return i == 1 ? X[1] - (X[2] - X[1]) / 2 : (X[i - 1] + X[i]) / 2 }
function hi(X, n, i) { return i == n ? X[n] + (X[n] - X[n - 1]) / 2 : (X[i] + X[i + 1]) / 2 }
function lg(x) { return log(x > 1e-300 ? x : 1e-300) }
END {
    if (err) exit 1
    if (part == "map") {
        sortv(A, na); sortv(B, nb)
        if (na < 2 || nb < 2) die("the grid needs two values of |alpha| and of |beta|")
        print "abs_alpha", "abs_beta", "a_lo", "a_hi", "b_lo", "b_hi", "alpha_beta", "q", "v", "k_T1"
        for (j = 1; j <= nb; j++) for (i = 1; i <= na; i++) if (has[A[i], B[j]])
            print A[i], B[j], lo(A, na, i), hi(A, na, i), lo(B, nb, j), hi(B, nb, j), A[i] * B[j], Q[A[i], B[j]], V[A[i], B[j]], K[A[i], B[j]]
    } else if (part == "sp") {
        sortv(A, na); sortv(B, nb)
        print "abs_beta", "abs_alpha"
        for (j = 1; j <= nb; j++) for (i = 1; i < na; i++) {
            a0 = A[i]; a1 = A[i + 1]; b = B[j]
            if (!has[a0, b] || !has[a1, b] || Q[a0, b] < q_min || Q[a1, b] < q_min) continue
            if (pl(a0, b) == pl(a1, b)) continue
            y0 = lg(V[a0, b]) - lg(v_min); y1 = lg(V[a1, b]) - lg(v_min)
            if (y0 != y1) print b, g(a0 + (a1 - a0) * y0 / (y0 - y1))
        }
    } else {
        out("a_failed", failed["a"] + 0); out("b_failed", failed["b"] + 0); out("c_failed", failed["c"] + 0)
        out("a_n", n["a"] + 0); out("a_q_ab0", qab0 == "" ? "nan" : g(qab0)); out("a_q_min", aqmin == "" ? "nan" : g(aqmin))
        out("a_soft_n", asoft + 0); out("a_plastic_ab_min", apl == "" ? "nan" : g(apl)); out("a_v_max", avmax == "" ? "nan" : g(avmax))
        out("b_n", n["b"] + 0); out("b_IN_wrong", wrong + 0); out("b_plastic_n", npl["b"] + 0)
        out("c_n", n["c"] + 0); out("c_q_min", cqmin == "" ? "nan" : g(cqmin)); out("c_plastic_n", npl["c"] + 0)
        # q = q_min crossings along each beta row (m = -1), as alpha beta
        sortv(SA, nsa); sortv(SB, nsb); cmin = cmax = ""
        for (j = 1; j <= nsb; j++) for (i = 1; i < nsa; i++) {
            a0 = SA[i]; a1 = SA[i + 1]; b = SB[j]
            if (!bhas[a0, b] || !bhas[a1, b]) continue
            y0 = BQ[a0, b] - q_min; y1 = BQ[a1, b] - q_min
            if (y0 < 0 && y1 >= 0) { x = (a0 + (a1 - a0) * y0 / (y0 - y1)) * b
                if (cmin == "" || x < cmin) cmin = x; if (cmax == "" || x > cmax) cmax = x }
        }
        out("b_IN_cross_min", cmin == "" ? "nan" : g(cmin)); out("b_IN_cross_max", cmax == "" ? "nan" : g(cmax))
    }
}
function out(k, v) { print "figS1_" k, v }
function pl(a, b) { return V[a, b] >= v_min && K[a, b] >= kT1_min }
