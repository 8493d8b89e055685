# recipes/figS6.gp - Figure S6, sketches (recipes/figS6.mk says what and why).
#   gnuplot -e "fmt='png'; out='figS6.png'; datadir='data/figS6'" recipes/figS6.gp
# (a) periodic boundaries: two shear bands of opposite strain, mirror
# directors, two +-1/2 defect pairs where they meet; (b) free boundaries:
# one uniform shear, one director.
fig_w = 14.0
fig_h = 7.0
load 'recipes/style.gp'
f(p) = datadir . '/texture_' . p . '.tsv'
is(k) = strcol("kind") eq k
set multiplot
unset border; unset xtics; unset ytics; unset key
set size ratio -1
set xrange [-0.45:1.45]
set yrange [-0.32:1.15]
do for [k = 1:2] {
    p = k == 1 ? "periodic" : "free"
    set origin (k - 1) * 0.5, 0.0
    set size 0.5, 1.0
    eval panel_at(k == 1 ? "(a) periodic" : "(b) free", 0.01 + (k - 1) * 0.5, 0.97)
    if (k == 1) {
        set label 1 "+γ" at 1.2, 0.12 center; set label 2 "-γ" at 1.2, 0.5 center; set label 3 "+γ" at 1.2, 0.88 center
        set label 4 "mean strain 0: two shear bands," at 0.5, -0.17 center font ",7"
        set label 5 "defect pairs: +1/2 circles, -1/2 squares" at 0.5, -0.26 center font ",7"
    } else {
        unset label 1; unset label 2; unset label 3
        set label 4 "one uniform shear: elongation finite" at 0.5, -0.17 center font ",7"
        set label 5 "(soft solid) or growing (plastic solid)" at 0.5, -0.26 center font ",7"
        set arrow 1 from 0.55, 1.07 to 0.95, 1.07 lw 1.2 lc rgb c_black
        set arrow 2 from 0.45, -0.04 to 0.05, -0.04 lw 1.2 lc rgb c_black
    }
    plot f(p) using (is("line") ? $2 : NaN):3:($4 - $2):($5 - $3) with vectors nohead lc rgb c_grey lw 0.8, \
         f(p) using (is("box") ? $2 : NaN):3:($4 - $2):($5 - $3) with vectors nohead lc rgb c_black lw 1.5, \
         f(p) using (is("director") ? $2 : NaN):3:($4 - $2):($5 - $3) with vectors nohead lc rgb c_red lw 2.0, \
         f(p) using (is("plus") ? $2 : NaN):3 with points pt 7 ps 1.8 lc rgb c_blue, \
         f(p) using (is("minus") ? $2 : NaN):3 with points pt 5 ps 1.5 lc rgb c_orange
    unset arrow 1; unset arrow 2
}
unset multiplot
