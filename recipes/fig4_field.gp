# recipes/fig4_field.gp - one nematic-field panel of Figs. 4 and S2, loaded
# by their scripts with
#   fld     the field TSV (vmanalyze field: x y Qxx Qxy q theta vx vy)
#   dfc     the defects TSV (method time x y charge; recipes/fig4.mk)
#   ttl     the panel's title
#   arrows  1: draw the coarse-grained velocity as arrows
#   runs    the make target that makes the missing run (for "pending")
# in the current origin and size.  Sticks: length 0.9 grid spacings times
# q / q_max, centred on the grid points; defects: +1/2 red circles, -1/2
# blue triangles, filled for the plaquette method (the figures' count),
# open for the paper's algorithm; arrows scaled so that the longest is 0.9
# grid spacings.  A missing field file leaves the panel "pending".
set size ratio -1
unset xtics; unset ytics; unset xlabel; unset ylabel
set border 15 lw 0.6
set title ttl font ",7" offset 0, -0.6
set lmargin 1; set rmargin 1; set tmargin 1.5; set bmargin 0.5
unset key
if (!have_file(fld)) {
    set xrange [0:1]; set yrange [0:1]
    set label 98 sprintf("pending\n(make %s)", runs) at graph 0.5, graph 0.5 center front font ",7" tc rgb c_grey
    plot NaN notitle
    unset label 98
} else {
    stats fld using "x" name "FX" nooutput
    stats fld using "q" name "FQ" nooutput
    Lf = FX_min + FX_max
    nxf = int(Lf / (2 * FX_min) + 0.5)
    hf = Lf / nxf
    sq = 0.45 * hf / (FQ_max > 0 ? FQ_max : 1)
    set xrange [0:Lf]; set yrange [0:Lf]
    vmax = 0
    if (arrows) {
        stats fld using (sqrt(column("vx")**2 + column("vy")**2)) name "FV" nooutput
        vmax = FV_max
    }
    sv = vmax > 0 ? 0.9 * hf / vmax : 0
    # a defect class without defects, and the arrows when there are none,
    # get no plot clause at all: gnuplot warns about every data clause
    # without a valid point
    ndef(m, s) = int(system(sprintf('awk -F ''\t'' -v m=%s -v s=%d ''$1 == m && $5 * s > 0 { n++ } END { print n + 0 }'' ''%s''', m, s, dfc)))
    isd(m, s) = (strcol("method") eq m && column("charge") * s > 0) ? 1 : NaN
    plot fld using ($1 - sq*$5*cos($6)):($2 - sq*$5*sin($6)):(2*sq*$5*cos($6)):(2*sq*$5*sin($6)) \
             with vectors nohead lc rgb c_red lw 0.7, \
         for [i = 1:(arrows && vmax > 0 ? 1 : 0)] fld using 1:2:(sv*$7):(sv*$8) \
             with vectors head size hf*0.25,20 filled lc rgb c_blue lw 0.6, \
         for [i = 1:(ndef("plaquette", 1) > 0)] dfc using (isd("plaquette", 1) * column("x")):"y" \
             with points pt 7 ps 1.1 lc rgb "#B00000", \
         for [i = 1:(ndef("plaquette", -1) > 0)] dfc using (isd("plaquette", -1) * column("x")):"y" \
             with points pt 9 ps 1.2 lc rgb "#003090", \
         for [i = 1:(ndef("paper", 1) > 0)] dfc using (isd("paper", 1) * column("x")):"y" \
             with points pt 6 ps 1.8 lc rgb "#B00000", \
         for [i = 1:(ndef("paper", -1) > 0)] dfc using (isd("paper", -1) * column("x")):"y" \
             with points pt 8 ps 1.9 lc rgb "#003090"
}
unset title
set size noratio
