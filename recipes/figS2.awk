# recipes/figS2.awk - the numbers of Fig. S2 the report quotes
# (paper/src/figS2.md), from data/figS2/sizes.tsv (recipes/fig4_row.sh rows).
#
#   awk -f recipes/figS2.awk sizes.tsv | sort
#
# Keys, for each row (N = X, dt = D; prefix figS2_dtD_NX_):
#   Ndp_pl, Ndp             time means of N_dp over the window (plaquette, paper)
#   Ndp_pl_is2              fraction of the window's frames with N_dp = 2 (plaquette)
#   Ndp_pl_per1000          Ndp_pl per 1000 cells (a density: the box area is N)
#   unbalanced              fraction of frames whose paper-method net charge is not 0
#   v                       time mean of <v>
#   lv, lv_over_L           first zero of C_v ("none" when C_v stays positive
#                           up to half the box) and it over L = sqrt(N)
#   Cv_last, R_last_over_L  C_v at the largest R of the table (L/2 rounded
#                           down) and that R over L
#   lv_disp, lv_disp_over_L l_v from the displacements over the frame interval
#   Cv1, Cv1_disp           C_v at R = 1 from the saved velocities and from the
#                           displacements ("n/a" where a column is missing)
function out(k, v) { printf "figS2_%s\t%s\n", k, v }
function g(x) { return sprintf("%.3g", x) }
BEGIN { FS = "\t" }
/^#/ { next }
!h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
{
    p = "dt" $c["dt"] "_N" $c["N"] "_"; L = sqrt($c["N"])
    if ($c["frames"] + 0 == 0) { out(p "Ndp_pl", "n/a"); next }
    out(p "Ndp_pl", g($c["Ndp_pl"])); out(p "Ndp", g($c["Ndp"]))
    out(p "Ndp_pl_is2", g($c["Ndp_pl_is2"])); out(p "unbalanced", g($c["unbalanced"]))
    out(p "Ndp_pl_per1000", g(1000 * $c["Ndp_pl"] / $c["N"]))
    out(p "v", g($c["v"]))
    lv = $c["l_v"]
    out(p "lv", lv == "nan" ? "none" : g(lv)); out(p "lv_over_L", lv == "nan" ? "none" : g(lv / L))
    out(p "Cv_last", g($c["Cv_last"])); out(p "R_last_over_L", g($c["R_last"] / L))
    ld = ("l_v_disp" in c) ? $c["l_v_disp"] : "nan"
    out(p "lv_disp", ld == "nan" ? "n/a" : g(ld)); out(p "lv_disp_over_L", ld == "nan" ? "n/a" : g(ld / L))
    out(p "Cv1", ("Cv1" in c) && $c["Cv1"] != "nan" ? g($c["Cv1"]) : "n/a")
    out(p "Cv1_disp", ("Cv1_disp" in c) && $c["Cv1_disp"] != "nan" ? g($c["Cv1_disp"]) : "n/a")
}
