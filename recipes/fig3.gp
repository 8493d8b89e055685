# recipes/fig3.gp - Figure 3 (recipes/fig3.mk says what and why).
#   gnuplot -e "fmt='png'; out='fig3.png'; datadir='data/fig3'; v_min = 5e-4; q_min = 0.2; T_min = 0.01; dev_frac = 0.5; kT1_min = 1e-5" recipes/fig3.gp
fig_w = 16.0
fig_h = 12.0
load 'recipes/style.gp'
if (!exists("v_min") || !exists("q_min") || !exists("T_min") || !exists("dev_frac") || !exists("kT1_min")) {
    exit error "fig3.gp: give v_min, q_min, T_min, dev_frac, kT1_min (recipes/common.mk passes those of src/analysis/thresholds.h)"
}

sweep = datadir . '/sweep.tsv'
snap_ab = "0.6 1.6 2.4"
cells(k) = sprintf("%s/snapshot_ab%s.tsv", datadir, word(snap_ab, k))
cent(k) = sprintf("%s/centroids_ab%s.tsv", datadir, word(snap_ab, k))
name(k) = k == 1 ? "isotropic solid" : k == 2 ? "soft nematic solid" : "plastic nematic solid"

# thresholds of recipes/fig3.awk, drawn as guides in (b)
v_thr = v_min
kT1_thr = kT1_min
# floor of the logarithmic right axis: values at or below it (k_T1 = 0, a
# tissue at rest with <v> ~ 1e-19) are drawn as open down-triangles just
# above it, <v> a little left and k_T1 a little right of the grid point
floor = 1e-8
floor_y = 1.8 * floor
floor_dx = 0.03

# box side, from the snapshot's header comment "# frame K, t = T, box LX x LY, ..."
# (extruded cells, T2, are not listed, so the cell count does not give it)
L = real(system(sprintf("sed -n 's/^#.* box \\([0-9.eE+-]*\\) x .*/\\1/p' '%s' | head -n 1", cells(1))))
if (!(L > 0)) { exit error "fig3.gp: no box size in the header of " . cells(1) }
qmax = 1.0                     # colour range of q_J, the same in the three snapshots
stick = 0.4                    # director stick: half-length stick * q_J (in sqrt(A0))
# line widths shrink with the box so that N = 1000 cells stay readable
lw_edge = L > 20 ? 0.05 : 0.15
lw_stick = L > 20 ? 0.3 : 0.6

set multiplot

# ---------------------------------------------------------------- (a)
# three square maps side by side in the top 45% of the page, one colour bar
eval panel_at("(a)", 0.01, 0.975)
unset key
set size ratio -1
set xrange [0:L]
set yrange [0:L]
unset xtics; unset ytics
set border 15 lw 0.6
set cbrange [0:qmax]
set palette maxcolors 0
set style fill solid 1.0 noborder
w = 0.29
do for [k = 1:3] {
    set origin 0.015 + (k - 1) * w, 0.53
    set size w, 0.44
    set title sprintf("{/Symbol ab} = %s\n%s", word(snap_ab, k), name(k)) font ",8" offset 0, -0.8
    if (k < 3) { unset colorbox } else {
        set colorbox user origin 0.895, 0.58 size 0.015, 0.33
        set cbtics 0.25 out scale 0.5 font ",7"
        set cblabel "q_J" offset -0.5, 0
    }
    # each cell is drawn whole around its centroid (which lies in the box), so
    # the periodic images one box away fill the margins; the plot clips them
    plot for [i = -1:1] for [j = -1:1] cells(k) using ($2 + i*L):($3 + j*L):4 \
             with filledcurves closed fillcolor palette, \
         for [i = -1:1] for [j = -1:1] cells(k) using ($2 + i*L):($3 + j*L) \
             with lines lc rgb "#303030" lw lw_edge, \
         for [i = -1:1] for [j = -1:1] cent(k) \
             using ($2 + i*L - stick*$4*cos($5)):($3 + j*L - stick*$4*sin($5)):(2*stick*$4*cos($5)):(2*stick*$4*sin($5)) \
             with vectors nohead lc rgb "white" lw lw_stick
    unset label 99
}
unset title
unset colorbox

# ---------------------------------------------------------------- (b)
set origin 0.0, 0.0
set size 1.0, 0.53
set lmargin 9; set rmargin 10; set tmargin 1.5; set bmargin 3.2
eval panel_at("(b)", 0.01, 0.52)
set size noratio
set border 11 lw 0.8
set xrange [-0.05:3.05]
set yrange [0:1]
set xtics 0.5 nomirror out
set ytics 0.2 nomirror out
set mxtics 2
set xlabel "activity {/Symbol ab}" offset 0, 0.3
set ylabel "q, s"
set y2range [floor:0.1]
set logscale y2
set y2tics nomirror out format "10^{%L}"
set my2tics 10
set y2label "<v>, k_{T1}"
set key at graph 0.02, graph 0.9 left top Left reverse samplen 1.5 spacing 0.9 font ",7" width -2 opaque
# regime guides at ab = 1 and ab = 2, and the thresholds on the right axis
set arrow 1 from 1, graph 0 to 1, graph 1 nohead ls 9
set arrow 2 from 2, graph 0 to 2, graph 1 nohead ls 9
set arrow 3 from graph 0, second v_thr to graph 1, second v_thr nohead lc rgb c_v lw 0.6 dt 3
set arrow 4 from graph 0, second kT1_thr to graph 1, second kT1_thr nohead lc rgb c_kT1 lw 0.6 dt 3
set label 5 "isotropic" at 0.5, graph 0.97 center font ",7" tc rgb c_grey
set label 6 "soft" at 1.5, graph 0.97 center font ",7" tc rgb c_grey
set label 7 "plastic" at 2.5, graph 0.97 center font ",7" tc rgb c_grey
up(v, e) = v + e
lo(v, e) = (v - e > floor) ? v - e : floor
abv(v) = v > floor ? v : NaN
atfloor(v) = v > floor ? NaN : floor_y
# runs that failed numerically (run_ok = 0, NaN rows) are marked by a cross
stats sweep using "run_ok" name "OK" nooutput
failed_title = OK_min < 1 ? "run failed" : ""
plot sweep using "ab":"q":"q_se" with yerrorlines ls 1 title "q", \
     sweep using "ab":"s":"s_se" with yerrorlines ls 2 title "s", \
     sweep using "ab":(abv(column("v"))):(lo(column("v"), column("v_se"))):(up(column("v"), column("v_se"))) \
         axes x1y2 with yerrorlines ls 3 title "<v>", \
     sweep using "ab":(abv(column("k_T1"))):(lo(column("k_T1"), column("k_T1_se"))):(up(column("k_T1"), column("k_T1_se"))) \
         axes x1y2 with yerrorlines ls 4 title "k_{T1}", \
     sweep using (column("ab") - floor_dx):(atfloor(column("v"))) axes x1y2 with points lc rgb c_v pt 10 ps 1.0 notitle, \
     sweep using (column("ab") + floor_dx):(atfloor(column("k_T1"))) axes x1y2 with points lc rgb c_kT1 pt 10 ps 1.0 notitle, \
     NaN with points lc rgb c_grey pt 10 ps 1.0 title sprintf("{/=7 <v>, k_{T1} < 10^{%d}}", int(log10(floor))), \
     sweep using "ab":(column("run_ok") < 1 ? 0.5 : NaN) with points lc rgb c_black pt 2 ps 1.0 title failed_title

unset multiplot
