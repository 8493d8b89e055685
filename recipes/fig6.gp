# recipes/fig6.gp - Figure 6 (recipes/fig6.mk says what and why).
#   gnuplot -e "fmt='png'; out='fig6.png'; datadir='data/fig6'" recipes/fig6.gp
# Rows 1 and 2: maps (a-e) at dt = 0.02 and dt = 0.01, each grid point a
# cell reaching halfway to its neighbours, with the boundaries of
# bin/vmphase: IN dotted, SP dashed, P0^L solid, P0^G dash-dotted, triple
# points IN-L (square) and IN-G (triangle); on the dt = 0.02 maps also the
# melting line of the second reading (dev_ref from the dt = 0.01 grid; thin,
# orange, dashed; not in the preview).  Row 3: (f) C_v(R) at P0 = 2,
# l_v against ab - 1 with the power-law fit; (g) the cut at ab = 1.875.
#   preview=1: a partial sweep (make fig6-preview): rows 1 and 2 from the
#   points made, row 3 a note, or with row3=1 (the sweep's stage 3 made)
#   panels (f) and (g) from the points made
if (!exists("preview")) preview = 0
if (!exists("row3")) row3 = 0
fig_w = 18.0
fig_h = 17.0
load 'recipes/style.gp'

L(k) = k == 1 ? "" : "_dt0.01"
DT(k) = k == 1 ? "0.02" : "0.01"
st(k) = datadir . '/states' . L(k) . '.tsv'
ln(k) = datadir . '/lines' . L(k) . '.tsv'
tp(k) = datadir . '/triple' . L(k) . '.tsv'
# the second reading of P0^L at dt = 0.02 (recipes/fig6.mk, F6_REF2)
ref2 = !preview
ln2(k) = (k == 1 && ref2) ? datadir . '/lines_ref0.01.tsv' : ln(k)
isline2(k, s) = k == 1 && ref2 && strcol("line") eq s
# <v> on a log scale, with a floor for tissues at rest
vfloor = 1e-7
lv10(v) = log10(v > vfloor ? v : vfloor)
val(m) = m == 1 ? column("q") : m == 2 ? lv10(column("v")) : m == 3 ? column("Cv") : \
         m == 4 ? column("T") : column("dev_sigma")
ttl(m) = m == 1 ? "q" : m == 2 ? "log_{10} ⟨v⟩" : m == 3 ? "⟨C_v⟩_{R∈[2,4]}" : m == 4 ? "⟨T⟩" : "⟨|dev σ_{el}|⟩"
cbr(m) = m == 1 ? "[0:1]" : m == 2 ? "[-7:-1]" : m == 3 ? "[0:*]" : "[0:*]"
isline(s) = strcol("line") eq s

stats st(1) using "P0_lo" nooutput
xlo = STATS_min
stats st(1) using "P0_hi" nooutput
xhi = STATS_max
stats st(1) using "ab_lo" nooutput
ylo = STATS_min
stats st(1) using "ab_hi" nooutput
yhi = STATS_max

set multiplot
set style fill solid 1.0 noborder
mw = 0.16
mh = 0.27
do for [k = 1:2] {
    do for [m = 1:5] {
        x0 = 0.01 + (m - 1) * 0.193
        y0 = 1.0 - k * 0.31
        set lmargin at screen x0 + 0.035
        set rmargin at screen x0 + 0.15
        set bmargin at screen y0 + 0.05
        set tmargin at screen y0 + 0.265
        set xrange [xlo:xhi]
        set yrange [ylo:yhi]
        set xtics 2 font ",7"
        set mxtics 2
        set ytics 1 font ",7"
        set xlabel "P_0" offset 0, 0.8 font ",7"
        if (m == 1) { set ylabel sprintf("αβ  (dt = %s)", DT(k)) offset 1.0, 0 font ",7"; set format y "%g" } else { unset ylabel; set format y "" }
        set title ttl(m) font ",8" offset 0, -0.6
        eval "set cbrange " . cbr(m)
        set colorbox user origin x0 + 0.155, y0 + 0.06 size 0.008, 0.19
        set cbtics font ",5" scale 0.4
        if (k == 1) { eval panel_at(sprintf("(%c)", 96 + m), 0.01 + (m - 1) * 0.193, 0.995) } else { unset label 99 }
        plot st(k) using "P0":"alpha_beta":"P0_lo":"P0_hi":"ab_lo":"ab_hi":(val(m)) with boxxy fc palette, \
             ln(k) using (isline("IN") ? $2 : NaN):3 with lines lc rgb "white" lw 1.2 dt 3, \
             ln(k) using (isline("SP") ? $2 : NaN):3 with lines lc rgb "white" lw 1.2 dt 2, \
             ln(k) using (isline("L") ? $2 : NaN):3 with lines lc rgb "white" lw 1.0, \
             ln(k) using (isline("G") ? $2 : NaN):3 with lines lc rgb "white" lw 1.2 dt 4, \
             ln2(k) using (isline2(k, "L") ? $2 : NaN):3 with lines lc rgb c_orange lw 0.9 dt 2, \
             tp(k) using (strcol("name") eq "IN_L" ? $2 : NaN):3 with points pt 5 ps 0.8 lc rgb c_orange, \
             tp(k) using (strcol("name") eq "IN_G" ? $2 : NaN):3 with points pt 9 ps 0.9 lc rgb c_purple
    }
}
unset colorbox
unset title
unset lmargin; unset rmargin; unset bmargin; unset tmargin
set format y "%g"

if (preview && !row3) {
    # how many points of each grid are made (stats obeys the ranges: reset them)
    set xrange [*:*]; set yrange [*:*]
    stats st(1) using (strcol("state_name") eq "none" ? 0 : 1) nooutput
    n1 = int(STATS_sum); N1 = int(STATS_records)
    stats st(2) using (strcol("state_name") eq "none" ? 0 : 1) nooutput
    n2 = int(STATS_sum); N2 = int(STATS_records)
    set origin 0.0, 0.0
    set size 1.0, 0.36
    unset border; unset xtics; unset ytics; unset xlabel; unset ylabel; unset key
    set xrange [0:1]; set yrange [0:1]
    set label 97 sprintf("Preview of a partial sweep: the grid points made so far, %d at dt = 0.02 and %d at dt = 0.01", n1, n2) at graph 0.5, 0.75 center font ",7"
    set label 96 "(a hole in the map: a point not made yet; make print-fig6-cost lists the stages)" at graph 0.5, 0.62 center font ",7"
    set label 98 "Panels (f) and (g) are drawn when the sweep is complete (make fig6)." at graph 0.5, 0.5 center font ",7"
    plot 2 notitle
    unset multiplot
    exit
}
# ---------------------------------------------------------------- (f)
set origin 0.0, 0.0
set size 0.31, 0.36
eval panel_at("(f)", 0.01, 0.37)
set xrange [0:*]
set yrange [*:1]
set xtics 4 font ",7"
set ytics auto font ",7"
set xlabel "R" offset 0, 0.5
set ylabel "C_v(R), P_0 = 2" offset 1.5, 0
set cbrange [*:*]
set colorbox user origin 0.315, 0.08 size 0.008, 0.22
# the colour bar's name above it (at its side it would run into the next panel)
set label 95 "αβ" at screen 0.319, 0.315 center font ",7"
set key top right font ",6"
plot datadir . '/cvP02.tsv' using "R":"C_v":"ab" with lines lc palette lw 1.0 title "dt = 0.02", \
     datadir . '/cvP02_dt0.01.tsv' using "R":"C_v":"ab" with lines lc palette lw 1.0 dt 2 title "dt = 0.01", \
     0 with lines ls 9
unset colorbox
unset label 95

set origin 0.37, 0.0
set size 0.28, 0.36
unset label 99
set logscale xy
set xrange [*:*]
set yrange [*:*]
set xlabel "αβ - 1" offset 0, 0.5
set ylabel "l_v (first zero of C_v)" offset 1.5, 0
set key at graph 0.33, graph 0.97 left top Left reverse samplen 1 spacing 0.8 font ",5"
fit(x, k) = 0
# the fitted laws, read from lvfit*.tsv (n p p_se A ...)
getfit(k, c) = real(system(sprintf("awk -F'\\t' '/^#/ { next } !h { h = 1; next } { print $%d }' '%s/lvfit%s.tsv'", c, datadir, L(k))))
p1 = getfit(1, 2); A1 = getfit(1, 4); p2 = getfit(2, 2); A2 = getfit(2, 4)
s1 = getfit(1, 3); s2 = getfit(2, 3)
law(x, A, p) = (A == A && p == p) ? A * x**p : NaN
liquid(y) = strcol("state_name") eq "liquid" ? y : NaN
other(y) = strcol("state_name") eq "liquid" ? NaN : y
plot datadir . '/lvP02.tsv' using "ab_minus_1":(liquid(column("l_v"))) with points ls 3 title "liquid, dt 0.02", \
     datadir . '/lvP02.tsv' using "ab_minus_1":(other(column("l_v"))) with points ls 3 pt 6 title "other", \
     datadir . '/lvP02_dt0.01.tsv' using "ab_minus_1":(liquid(column("l_v"))) with points ls 5 title "liquid, dt 0.01", \
     datadir . '/lvP02_dt0.01.tsv' using "ab_minus_1":(other(column("l_v"))) with points ls 5 pt 8 notitle, \
     law(x, A1, p1) with lines ls 3 dt 2 title sprintf("p = %.2f ± %.2f", p1, s1), \
     law(x, A2, p2) with lines ls 5 dt 2 title sprintf("p = %.2f ± %.2f", p2, s2)
unset logscale

# ---------------------------------------------------------------- (g)
cut(k) = datadir . '/cut_states' . L(k) . '.tsv'
set origin 0.64, 0.0
set size 0.36, 0.30
eval panel_at("(g)", 0.64, 0.335)
set xrange [*:*]
set yrange [0:*]
set xlabel "P_0  (αβ = 1.875)" offset 0, 0.5
set ylabel "" 
set y2range [1e-7:1]
set logscale y2
set y2tics font ",6"
set format y2 "10^{%T}"
set y2label "⟨v⟩" offset -1.5, 0
set key at screen 0.995, screen 0.335 right top horizontal maxrows 2 width -2 font ",6" samplen 1 spacing 0.9
plot cut(1) using "P0":"q" with linespoints ls 1 title "q", \
     cut(1) using "P0":"T" with linespoints ls 7 pt 4 title "⟨T⟩", \
     cut(1) using "P0":"dev_sigma" with linespoints ls 5 title "⟨|dev σ|⟩", \
     cut(1) using "P0":"Cv" with linespoints ls 6 title "⟨C_v⟩", \
     cut(1) using "P0":(column("P") - 3) with linespoints ls 2 title "⟨P⟩ - 3", \
     cut(1) using "P0":(column("v") > vfloor ? column("v") : vfloor) axes x1y2 with linespoints ls 3 title "⟨v⟩", \
     cut(2) using "P0":"q" with lines ls 1 dt 2 notitle, \
     cut(2) using "P0":"dev_sigma" with lines ls 5 dt 2 notitle, \
     cut(2) using "P0":(column("v") > vfloor ? column("v") : vfloor) axes x1y2 with lines ls 3 dt 2 notitle
unset multiplot
