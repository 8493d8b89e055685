# recipes/figS2.gp - Figure S2 (recipes/figS2.mk says what and why).
#   gnuplot -e "fmt='pdf'; out='figS2.pdf'; datadir='data/figS2'; fig4dir='data/fig4'; dt='0.02'" \
#           -e "sizes='1000 4000 10000'; n3='10000'; ab='2'; tend='40000'; from='20000'" recipes/figS2.gp
# The largest size has runs of its own (datadir) at dt = 0.02 only; the
# others are Fig. 4's (fig4dir).  A panel without data says so.
fig_w = 17.0
fig_h = 6.5
load 'recipes/style.gp'

have_file(f) = int(system(sprintf("test -s '%s' && echo 1 || echo 0", f)))
dir(n) = n eq n3 ? datadir : fig4dir
series(n) = sprintf("%s/series_N%s_ab%s_dt%s.tsv", dir(n), n, ab, dt)
corr(n) = sprintf("%s/corr_N%s_ab%s_dt%s.tsv", dir(n), n, ab, dt)
corrd(n) = sprintf("%s/corrdisp_N%s_ab%s_dt%s.tsv", dir(n), n, ab, dt)
scol(k) = k == 1 ? c_green : k == 2 ? c_orange : c_blue
missing(n) = (n eq n3 && dt ne "0.02") ? "not run" : "pending"
nmiss = 0
do for [k = 1:3] { nmiss = nmiss + (have_file(series(word(sizes, k))) ? 0 : 1) }

set multiplot
set label 97 sprintf("dt = %s, {/Symbol ab} = %s", dt, ab) at screen 0.995, screen 0.03 right font ",7" tc rgb c_grey
set lmargin 7; set rmargin 1; set tmargin 1.5; set bmargin 3
set border 3

# ---------------------------------------------------------------- (a)
set origin 0.0, 0.0
set size 0.36, 1.0
eval panel("(a)")
set xlabel "t" offset 0, 0.4
set format x "%.0s%c"
set xtics 1e4
set ylabel "N_{dp}" offset 1, 0
set xrange [0:real(tend)]
# the steady state sets the scale (the early coarsening runs off it), with
# room above for the key
ymax = 0
do for [k = 1:3] {
    if (have_file(series(word(sizes, k)))) {
        stats series(word(sizes, k)) using (column("time") >= real(from) ? column("N_dp_pl") : NaN) name "YS" nooutput
        if (YS_max > ymax) { ymax = YS_max }
    }
}
if (nmiss == 3) { set yrange [-0.2:4] } else { set yrange [-0.2:(ymax > 0 ? 2.0 * ymax : 4)] }
set key top right Right noreverse font ",7" samplen 1.5 spacing 0.9
plot for [k = 1:3] for [i = 1:have_file(series(word(sizes, k)))] series(word(sizes, k)) \
        using "time":(column("N_dp_pl") + 0.06 * (k - 2)) with steps lc rgb scol(k) lw 0.8 \
        title sprintf("N = %s", word(sizes, k)), \
     for [k = 1:3] for [i = 1:have_file(series(word(sizes, k)))] series(word(sizes, k)) \
        using "time":(column("N_dp") + 0.06 * (k - 2)) with steps lc rgb scol(k) lw 0.5 dt 3 notitle, \
     NaN with lines lc rgb c_grey lw 0.5 dt 3 title "paper method", \
     for [k = 1:3] NaN with lines lc rgb c_grey lw 0 \
        title ((have_file(series(word(sizes, k))) || missing(word(sizes, k)) eq "not run") ? "" \
               : sprintf("N = %s: %s", word(sizes, k), missing(word(sizes, k))))
unset yrange; unset xrange
set format x "%g"; set xtics autofreq

# ---------------------------------------------------------------- (b)
set origin 0.36, 0.0
set size 0.36, 1.0
eval panel("(b)")
set xlabel "R / L" offset 0, 0.4
set ylabel "C_v" offset 1, 0
set xrange [0:0.5]
set yrange [-0.4:1.05]
set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead ls 9
plot for [k = 1:3] for [i = 1:have_file(corr(word(sizes, k)))] corr(word(sizes, k)) \
        using (column("R") / sqrt(real(word(sizes, k)))):"C_v" with linespoints lc rgb scol(k) pt 7 ps 0.3 lw 0.8 \
        title sprintf("N = %s", word(sizes, k)), \
     for [k = 1:3] for [i = 1:have_file(corrd(word(sizes, k)))] corrd(word(sizes, k)) \
        using (column("R") / sqrt(real(word(sizes, k)))):"C_v" with lines lc rgb scol(k) lw 0.6 dt 2 notitle, \
     NaN with lines lc rgb c_grey lw 0.6 dt 2 title "displacements"
unset arrow 1
unset xrange; unset yrange

# ---------------------------------------------------------------- (c)
set origin 0.72, 0.0
set size 0.28, 1.0
eval panel_at("(c)", 0.725, 0.96)
fld = sprintf("%s/field_N%s_ab%s_dt%s_t%s.tsv", datadir, n3, ab, dt, tend)
dfc = sprintf("%s/defects_N%s_ab%s_dt%s_t%s.tsv", datadir, n3, ab, dt, tend)
if (dt ne "0.02") {
    set xrange [0:1]; set yrange [0:1]; unset xtics; unset ytics; unset xlabel; unset ylabel
    unset border
    set label 98 sprintf("N = %s\nnot run at dt = %s", n3, dt) at graph 0.5, graph 0.5 center font ",7" tc rgb c_grey
    plot NaN notitle
} else {
    ttl = sprintf("N = %s, t = %s", n3, tend)
    arrows = 0
    runs = "figS2-runs"
    load 'recipes/fig4_field.gp'
}
unset multiplot
