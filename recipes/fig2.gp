# recipes/fig2.gp - Figure 2 (recipes/fig2.mk says what and why).
#   gnuplot -e "fmt='png'; out='fig2.png'; datadir='data/fig2'" recipes/fig2.gp
fig_w = 16.0
fig_h = 12.5
load 'recipes/style.gp'

f_m1 = datadir . '/meanfield_m-1.tsv'
f_p1 = datadir . '/meanfield_m+1.tsv'

# the drawn stretch of panel (b): the m = -1 solution at ab = 2
ab_b = 2.0
stats f_m1 using (abs(column("ab") - ab_b) < 1e-9 ? column("lambda_x") : NaN) name "LX" nooutput
stats f_m1 using (abs(column("ab") - ab_b) < 1e-9 ? column("q") : NaN) name "QB" nooutput
lx_b = LX_max
ly_b = 1.0 / lx_b
q_b = QB_max

a = sqrt(2.0 / (3.0 * sqrt(3.0)))   # side of the regular hexagon of area 1
deg = pi / 180.0

# "set object N polygon" for the hexagon of side a centred at (cx, cy),
# stretched by (sx, sy); vertices at 0, 60, ..., 300 degrees (two edges along x)
hexcmd(n, cx, cy, sx, sy, style) = sprintf("set object %d polygon from %g,%g to %g,%g to %g,%g to %g,%g to %g,%g to %g,%g to %g,%g %s", \
    n, cx + sx*a*cos(0*deg), cy + sy*a*sin(0*deg), cx + sx*a*cos(60*deg), cy + sy*a*sin(60*deg), \
    cx + sx*a*cos(120*deg), cy + sy*a*sin(120*deg), cx + sx*a*cos(180*deg), cy + sy*a*sin(180*deg), \
    cx + sx*a*cos(240*deg), cy + sy*a*sin(240*deg), cx + sx*a*cos(300*deg), cy + sy*a*sin(300*deg), \
    cx + sx*a*cos(0*deg), cy + sy*a*sin(0*deg), style)

set multiplot layout 2, 2

# ---------------------------------------------------------------- (a)
# Active force on the vertices of cell J, f_k = -sigma_J . dA_J/dr_k with
# sigma_J = alpha q / sqrt2 diag(1, -1), alpha < 0 (extensile), the six
# neighbours without active stress.  dA/dr_k = 1/2 (y_{k+1} - y_{k-1}, x_{k-1} - x_{k+1}).
eval panel_at("(a)", 0.01, 0.975)
unset border; unset tics; unset key
set size ratio -1
set xrange [-1.75:1.75]
set yrange [-1.6:1.6]
do for [k = 0:5] {
    eval hexcmd(10 + k, sqrt(3.0)*a*cos((30 + 60*k)*deg), sqrt(3.0)*a*sin((30 + 60*k)*deg), 1, 1, \
                "fs empty border lc rgb c_grey lw 0.8 back")
}
eval hexcmd(16, 0, 0, 1, 1, sprintf("fs solid 0.12 border lc rgb '%s' lw 1.2 fc rgb '%s' back", c_black, c_green))
fscale = 0.55
do for [k = 0:5] {
    xk = a*cos(60*k*deg); yk = a*sin(60*k*deg)
    dAx = 0.5*(a*sin(60*(k + 1)*deg) - a*sin(60*(k - 1)*deg))
    dAy = 0.5*(a*cos(60*(k - 1)*deg) - a*cos(60*(k + 1)*deg))
    set arrow (20 + k) from xk, yk rto fscale*dAx, -fscale*dAy head filled size screen 0.012, 25 lc rgb c_green lw 1.5 front
}
set arrow 30 from -0.3*a, 0 to 0.3*a, 0 nohead lc rgb c_green lw 4 front
# the normal of edge e1 (vertices 0 and 1), from J to its neighbour I
xm = 0.5*a*(1 + cos(60*deg)); ym = 0.5*a*sin(60*deg)
set arrow 31 from xm, ym rto 0.32*cos(30*deg), 0.32*sin(30*deg) head filled size screen 0.010, 25 lc rgb c_black lw 1 front
set label 32 "n_{e_1}" at xm + 0.36*cos(30*deg) + 0.02, ym + 0.36*sin(30*deg) - 0.02 font ",8" front
set label 33 "e_1" at xm - 0.28, ym - 0.02 font ",8" front
set label 34 "J" at -0.06, -0.22 font ",9" front
set label 35 "I" at sqrt(3.0)*a*cos(30*deg) + 0.05, sqrt(3.0)*a*sin(30*deg) + 0.28 font ",9" front
set label 36 "f^{act}" at a + 0.12, -0.2 tc rgb c_green font ",8" front
plot NaN notitle
unset object; unset arrow; unset label

# ---------------------------------------------------------------- (b)
# The uniform stretch (x, y) -> (lambda_x x, lambda_y y), drawn at the m = -1
# solution for ab = 2: regular hexagon dashed, stretched tissue solid.
eval panel_at("(b)", 0.51, 0.975)
set xrange [-2.1:2.1]
set yrange [-1.5:1.5]
do for [k = 0:5] {
    eval hexcmd(10 + k, lx_b*sqrt(3.0)*a*cos((30 + 60*k)*deg), ly_b*sqrt(3.0)*a*sin((30 + 60*k)*deg), \
                lx_b, ly_b, "fs empty border lc rgb c_grey lw 0.8 back")
}
eval hexcmd(16, 0, 0, lx_b, ly_b, sprintf("fs solid 0.12 border lc rgb '%s' lw 1.2 fc rgb '%s' back", c_black, c_green))
eval hexcmd(17, 0, 0, 1, 1, "fs empty border lc rgb c_black lw 0.8 dt 2 front")
do for [k = 0:6] {
    cx = (k == 6) ? 0 : lx_b*sqrt(3.0)*a*cos((30 + 60*k)*deg)
    cy = (k == 6) ? 0 : ly_b*sqrt(3.0)*a*sin((30 + 60*k)*deg)
    set arrow (20 + k) from cx - 0.25*q_b, cy to cx + 0.25*q_b, cy nohead lc rgb c_green lw 3 front
}
set arrow 30 from a*1.02, 0 to lx_b*a*1.02, 0 head filled size screen 0.010, 25 lc rgb c_black lw 1 front
set arrow 31 from -a*1.02, 0 to -lx_b*a*1.02, 0 head filled size screen 0.010, 25 lc rgb c_black lw 1 front
set arrow 34 from -0.2, 0.98*a*sin(60*deg) to -0.2, 1.04*ly_b*a*sin(60*deg) head filled size screen 0.008, 25 lc rgb c_black lw 1 front
set label 32 "{/Symbol l}_x" at lx_b*a + 0.08, 0.12 font ",9" front
set label 35 "{/Symbol l}_y" at -0.62, 0.75*a front font ",9"
set label 33 sprintf("{/Symbol ab} = %g, m = -1: {/Symbol l}_x = %.2f, q = %.2f", ab_b, lx_b, q_b) \
    at graph 0.5, graph 0.0 center font ",7"
plot NaN notitle
unset object; unset arrow; unset label

# ---------------------------------------------------------------- (c), (d)
set border 3 lw 0.8
set size noratio
set xrange [0:3]
set yrange [0:1.5]
set xtics 0.5 nomirror out
set ytics 0.5 nomirror out
set xlabel "activity {/Symbol ab}"
set ylabel "q, s"
set key top left
unset label

eval panel_at("(c)", 0.01, 0.48)
set label 2 "m = -1" at graph 0.97, graph 0.08 right
set arrow 3 from 1, graph 0 to 1, graph 1 nohead ls 9
set label 4 "{/Symbol ab} = -m" at 1.05, graph 0.55 left font ",7" tc rgb c_grey
plot f_m1 using "ab":"q" with lines ls 1 title "q", \
     '' using "ab":"s" with lines ls 2 title "s"
unset arrow; unset label

eval panel_at("(d)", 0.51, 0.48)
set label 2 "m = +1" at graph 0.97, graph 0.08 right
plot f_p1 using "ab":"q" with lines ls 1 title "q", \
     '' using "ab":"s" with lines ls 2 title "s"

unset multiplot
