# recipes/figS5.gp - Figure S5 (recipes/fig6.mk): maps of s and <P> over P0
# and ab at dt = 0.02 and 0.01 with the boundaries of Fig. 6; (c) C_v(R) at
# ab = 2 for several P0.
#   gnuplot -e "fmt='png'; out='figS5.png'; datadir='data/fig6'" recipes/figS5.gp
fig_w = 17.0
fig_h = 11.0
load 'recipes/style.gp'
L(k) = k == 1 ? "" : "_dt0.01"
DT(k) = k == 1 ? "0.02" : "0.01"
st(k) = datadir . '/states' . L(k) . '.tsv'
ln(k) = datadir . '/lines' . L(k) . '.tsv'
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
do for [m = 1:2] {
    do for [k = 1:2] {
        # explicit margins: automatic ones leave the maps a fraction of their panel
        x0 = (m - 1) * 0.33
        y0 = 1.0 - k * 0.5
        set lmargin at screen x0 + 0.085
        set rmargin at screen x0 + 0.245
        set bmargin at screen y0 + 0.11
        set tmargin at screen y0 + 0.43
        set colorbox user origin x0 + 0.255, y0 + 0.11 size 0.01, 0.32
        if (k == 1) { eval panel_at(m == 1 ? "(a)" : "(b)", (m - 1) * 0.33 + 0.01, 0.99) } else { unset label 99 }
        set xrange [xlo:xhi]
        set yrange [ylo:yhi]
        set xtics 1 font ",7"
        set ytics 0.5 font ",7"
        set xlabel "P_0" offset 0, 0.6
        if (m == 1) { set ylabel sprintf("αβ  (dt = %s)", DT(k)) offset 1.5, 0 } else { unset ylabel }
        set title (m == 1 ? "s" : "⟨P⟩") font ",8" offset 0, -0.6
        set cbrange [*:*]
        set cbtics font ",6"
        plot st(k) using "P0":"alpha_beta":"P0_lo":"P0_hi":"ab_lo":"ab_hi":(m == 1 ? column("s") : column("P")) \
                 with boxxy fc palette, \
             ln(k) using (isline("IN") ? $2 : NaN):3 with lines lc rgb "white" lw 1.2 dt 3, \
             '' using (isline("SP") ? $2 : NaN):3 with lines lc rgb "white" lw 1.2 dt 2, \
             '' using (isline("L") ? $2 : NaN):3 with lines lc rgb "white" lw 1.0, \
             '' using (isline("G") ? $2 : NaN):3 with lines lc rgb "white" lw 1.2 dt 4
    }
}
unset title
set lmargin at screen 0.775
set rmargin at screen 0.9
set bmargin at screen 0.12
set tmargin at screen 0.92
set colorbox user origin 0.915, 0.12 size 0.01, 0.8
eval panel_at("(c)", 0.67, 0.99)
set xrange [0:*]
set yrange [*:1]
set xtics 4 font ",7"
set mxtics 2
set ytics auto font ",7"
set xlabel "R" offset 0, 0.5
set ylabel "C_v(R), αβ = 2" offset 1.5, 0
set cbrange [*:*]
set cblabel "P_0" offset -0.5, 0
set key at graph 0.97, graph 0.97 right top samplen 2 font ",6"
plot datadir . '/../figS5/cvab2.tsv' using "R":"C_v":"P0" with lines lc palette lw 1.0 title "dt = 0.02", \
     datadir . '/../figS5/cvab2_dt0.01.tsv' using "R":"C_v":"P0" with lines lc palette lw 1.0 dt 2 title "dt = 0.01", \
     0 with lines ls 9
unset multiplot
