# recipes/fig4.gp - Figure 4 (recipes/fig4.mk says what and why).
#   gnuplot -e "fmt='pdf'; out='fig4.pdf'; datadir='data/fig4'; dt='0.02'" \
#           -e "n1='1000'; n4='4000'; tsnap='400 16000'; tend='40000'; from='20000'" \
#           -e "ab1='0.8 1.6 2.4'; ab4='2 2.1 ...'; abf='2.1 2.4'; absnap='2.4'" recipes/fig4.gp
# A panel whose data does not exist yet (paper scale before the runs) is
# drawn empty with "pending: make fig4-runs".
fig_w = 17.0
fig_h = 17.0
load 'recipes/style.gp'

have_file(f) = int(system(sprintf("test -s '%s' && echo 1 || echo 0", f)))
series(n, ab) = sprintf("%s/series_N%s_ab%s_dt%s.tsv", datadir, n, ab, dt)
corr(n, ab) = sprintf("%s/corr_N%s_ab%s_dt%s.tsv", datadir, n, ab, dt)
field(n, ab, t) = sprintf("%s/field_N%s_ab%s_dt%s_t%s.tsv", datadir, n, ab, dt, t)
defects(n, ab, t) = sprintf("%s/defects_N%s_ab%s_dt%s_t%s.tsv", datadir, n, ab, dt, t)
activity = datadir . "/activity.tsv"
pending_label(s) = sprintf("set label 98 \"%s pending\\n(make fig4-runs)\" at graph 0.5, graph 0.5 center front font ',7' tc rgb c_grey", s)
# one colour per activity of (b, c)
tcol(k) = k == 1 ? c_green : k == 2 ? c_orange : c_blue
tname(k) = k == 1 ? "isotropic" : k == 2 ? "soft" : "plastic"

set multiplot
set label 97 sprintf("dt = %s", dt) at screen 0.995, screen 0.012 right font ",7" tc rgb c_grey

# A nematic field with its defects (and, when arrows = 1, its velocity):
# sticks of length proportional to q centred on the grid points, +1/2 red
# circles, -1/2 blue triangles (filled: plaquette method, the figure's
# count; open: the paper's algorithm), velocity arrows scaled so that the
# largest is 0.9 grid spacings.
field_panel(f, d, ttl, arrows) = sprintf("fld = '%s'; dfc = '%s'; ttl = '%s'; arrows = %d; runs = 'fig4-runs'; load 'recipes/fig4_field.gp'", f, d, ttl, arrows)

# ---------------------------------------------------------------- (a)
w_a = 0.245
do for [k = 1:2] {
    t = word(tsnap, k)
    set origin 0.005 + (k - 1) * w_a, 0.725
    set size w_a, 0.27
    if (k == 1) { eval panel_at("(a)", 0.01, 0.985) }
    eval field_panel(field(n1, absnap, t), defects(n1, absnap, t), sprintf("t = %s", t), 1)
    unset label 99
}

# ---------------------------------------------------------------- (b), (c)
set size noratio
unset xrange; unset yrange
set autoscale
set border 3
set xtics auto nomirror out; set ytics auto nomirror out
set lmargin 7; set rmargin 2.5; set tmargin 1; set bmargin 2.5
set xlabel "t" offset 0, 0.4
set format x "%.0s%c"
set xtics 1e4
set origin 0.0, 0.40
set size 0.5, 0.32
eval panel("(b)")
set ylabel "<v>" offset 1, 0
set logscale y
set ytics 100
set format y "10^{%T}"
set key bottom left font ",7" samplen 1.5 spacing 0.9
have = 0
do for [k = 1:3] { have = have + have_file(series(n1, word(ab1, k))) }
if (have == 0) { eval pending_label("(b)"); set xrange [0:1]; set yrange [1e-4:1]; plot NaN notitle } else {
    plot for [k = 1:3] for [i = 1:have_file(series(n1, word(ab1, k)))] series(n1, word(ab1, k)) \
        using "time":(column("v") > 0 ? column("v") : NaN) with lines lc rgb tcol(k) lw 0.8 \
        title sprintf("{/Symbol ab} = %s (%s)", word(ab1, k), tname(k))
}
unset label 98
unset logscale y
set format y "%g"
set ytics auto
set origin 0.5, 0.40
set size 0.5, 0.32
eval panel("(c)")
set ylabel "N_{dp}" offset -0.5, 0
# room above the curves for the key: the largest N_dp of the three series, times 1.7
ndp_max = 0
do for [k = 1:3] {
    if (have_file(series(n1, word(ab1, k)))) {
        stats series(n1, word(ab1, k)) using "N_dp_pl" name "ND" nooutput
        if (ND_max > ndp_max) { ndp_max = ND_max }
        stats series(n1, word(ab1, k)) using "N_dp" name "ND" nooutput
        if (ND_max > ndp_max) { ndp_max = ND_max }
    }
}
set yrange [-0.2:(ndp_max > 0 ? 1.7 * ndp_max : 4)]
set key inside top right noopaque font ",7" samplen 1.5 spacing 0.9
# solid: the plaquette count; dotted: the paper's algorithm
if (have == 0) { eval pending_label("(c)"); set xrange [0:1]; set yrange [0:4]; plot NaN notitle } else {
    plot for [k = 1:3] for [i = 1:have_file(series(n1, word(ab1, k)))] series(n1, word(ab1, k)) \
            using "time":(column("N_dp_pl") + 0.06 * (k - 2)) with steps lc rgb tcol(k) lw 0.8 \
            title sprintf("{/Symbol ab} = %s", word(ab1, k)), \
         for [k = 1:3] for [i = 1:have_file(series(n1, word(ab1, k)))] series(n1, word(ab1, k)) \
            using "time":(column("N_dp") + 0.06 * (k - 2)) with steps lc rgb tcol(k) lw 0.5 dt 3 notitle, \
         NaN with lines lc rgb c_grey lw 0.5 dt 3 title "paper method"
}
unset label 98
unset yrange
set format x "%g"; set xtics autofreq

# ---------------------------------------------------------------- (d)
do for [k = 1:2] {
    ab = word(abf, k)
    set origin 0.505 + (k - 1) * w_a, 0.725
    set size w_a, 0.27
    if (k == 1) { eval panel_at("(d)", 0.51, 0.985) }
    eval field_panel(field(n4, ab, tend), defects(n4, ab, tend), sprintf("{/Symbol ab} = %s", ab), 0)
    unset label 99
}

# ---------------------------------------------------------------- (e), (f)
set size noratio
unset xrange; unset yrange
set autoscale
set border 3
set xtics auto nomirror out; set ytics auto nomirror out
set lmargin 8; set rmargin 1; set tmargin 1.5; set bmargin 3
set xlabel "{/Symbol ab}" offset 0, 0.4
set xtics 0.5
# rows of this dt in activity.tsv (a partial sweep may have none yet)
have_act = have_file(activity) ? int(system(sprintf("awk -F'\t' -v dt=%s '!/^#/ && h && $2 + 0 == dt + 0 { n++ } !/^#/ { h = 1 } END { print n + 0 }' '%s'", dt, activity))) > 0 : 0
# rows of this dt only
sel(x) = strcol("dt") eq dt ? x : NaN
set origin 0.0, 0.0
set size 0.3, 0.38
eval panel("(e)")
set ylabel "<v>" offset 1, 0
set xrange [1.95:3.05]
set autoscale y
if (!have_act) { eval pending_label("(e)"); set yrange [0:1]; plot NaN notitle } else {
    plot activity using (sel(column("ab"))):"v":"v_sd" with yerrorlines ls 3 notitle
}
unset label 98
set origin 0.3, 0.0
set size 0.3, 0.38
eval panel("(f)")
set ylabel "N_{dp}" offset 0, 0
set autoscale y
set offsets 0, 0, graph 0.25, 0   # room at the top for the key
set key inside top left font ",7" samplen 1.5 noopaque
if (!have_act) { eval pending_label("(f)"); set yrange [0:4]; plot NaN notitle } else {
    plot activity using (sel(column("ab")) - 0.01):"Ndp_pl":"Ndp_pl_sd" with yerrorlines ls 5 title "plaquette", \
         activity using (sel(column("ab")) + 0.01):"Ndp" with linespoints ls 6 dt 3 pt 6 title "paper"
}
set offsets 0, 0, 0, 0
unset label 98

# ---------------------------------------------------------------- (g)
set origin 0.6, 0.0
set size 0.4, 0.38
eval panel("(g)")
unset xrange
set xlabel "R" offset 0, 0.4
set xtics auto
set ylabel "C_v(R)" offset 1, 0
set xrange [0:*]
# the key in the room below the curves, the inset above them
set yrange [-0.7:1.05]
set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead ls 9
set key inside bottom right noopaque font ",6" samplen 1 spacing 0.8 maxrows 4 title "{/Symbol ab}"
set cbrange [2:3]
unset colorbox
nab = words(ab4)
abcol(k) = nab > 1 ? 2 + (k - 1.0) / (nab - 1) : 2
have_c = 0
do for [k = 1:nab] { have_c = have_c + have_file(corr(n4, word(ab4, k))) }
if (have_c == 0) { eval pending_label("(g)"); set xrange [0:1]; plot NaN notitle } else {
    plot for [k = 1:nab] for [i = 1:have_file(corr(n4, word(ab4, k)))] corr(n4, word(ab4, k)) \
        using "R":"C_v":(abcol(k)) with linespoints lc palette pt 7 ps 0.3 lw 0.8 title word(ab4, k)
}
unset label 98
unset label 99
unset arrow 1
unset key
# inset: l_v against ab
set origin 0.78, 0.17
set size 0.21, 0.19
set xrange [1.95:3.05]
set autoscale y
set xlabel "{/Symbol ab}" font ",7" offset 0, 0.6
set ylabel "l_v" font ",7" offset 0.5, 0
set xtics 0.5 font ",6"; set ytics font ",6"
set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb "white" fs solid noborder
if (!have_act) { set yrange [0:1]; plot NaN notitle } else {
    # about three labelled tics whatever the range of l_v
    stats activity using (sel(column("l_v"))) name "LV" nooutput
    stats activity using (sel(column("l_v_disp"))) name "LD" nooutput
    lv_lo = LV_min < LD_min ? LV_min : LD_min
    lv_hi = LV_max > LD_max ? LV_max : LD_max
    # about four labelled tics: steps of 1, 2 or 5 times a power of 10
    lv_p = lv_hi > lv_lo ? 10 ** floor(log10(lv_hi - lv_lo)) : 1
    lv_r = lv_hi > lv_lo ? (lv_hi - lv_lo) / lv_p : 1
    lv_step = lv_r < 2 ? lv_p / 2 : lv_r < 5 ? lv_p : 2 * lv_p
    if (!(lv_step > 0)) { lv_step = 1 }
    set ytics lv_step font ",6"
    # filled: the saved velocities; open, dashed: displacements over the frame interval
    plot activity using (sel(column("ab"))):"l_v" with linespoints ls 7 notitle, \
         activity using (sel(column("ab"))):"l_v_disp" with linespoints ls 7 pt 6 dt 2 notitle
}

unset multiplot
