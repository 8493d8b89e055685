# recipes/fig3c.gp - Fig. 3(b) at dt = 0.02 and dt = 0.01 (recipes/timestep.mk).
#   gnuplot -e "fmt='png'; out='fig3c.png'; datadir='data/fig3c'; v_min = 5e-4; q_min = 0.2; T_min = 0.01; dev_frac = 0.5; kT1_min = 1e-5" recipes/fig3c.gp
# (a) q and s, (b) <v> and k_T1 (logarithmic) against ab: filled symbols and
# solid lines dt = 0.01, open symbols and dashed lines dt = 0.02; where
# several seeds ran, the mean with the seeds' range as error bars.
fig_w = 17.0
fig_h = 8.5
load 'recipes/style.gp'
if (!exists("v_min") || !exists("q_min") || !exists("T_min") || !exists("dev_frac") || !exists("kT1_min")) {
    exit error "fig3c.gp: give v_min, q_min, T_min, dev_frac, kT1_min (recipes/common.mk passes those of src/analysis/thresholds.h)"
}

ov = datadir . '/overlay.tsv'
sel(d) = sprintf("< awk -F'\\t' '/^#/ { next } !h { print; h = 1; next } $1 == %s' '%s'", d, ov)
floor = 1e-8
lf(x) = (x > floor) ? x : floor
v_thr = v_min
kT1_thr = kT1_min

set multiplot layout 1, 2 margins 0.1, 0.98, 0.16, 0.9 spacing 0.13, 0
eval panel("(a)")
set xlabel "{/Symbol a}{/Symbol b}"
set ylabel "q, s (window mean)"
set xrange [-0.1:3.1]
set yrange [0:1]
set key top left font ",7"
plot sel("0.01") using 2:4:5:6 with yerrorlines ls 1 title "q, dt = 0.01", \
     sel("0.02") using 2:4:5:6 with yerrorlines ls 1 dt 2 pt 6 title "q, dt = 0.02", \
     sel("0.01") using 2:7:8:9 with yerrorlines ls 2 title "s, dt = 0.01", \
     sel("0.02") using 2:7:8:9 with yerrorlines ls 2 dt 2 pt 4 title "s, dt = 0.02"
eval panel("(b)")
set ylabel "<v>, k_{T1} (window)"
set logscale y
set format y "10^{%T}"
set yrange [floor:1]
set key top left font ",7" maxrows 4
set arrow 1 from graph 0, first v_thr to graph 1, first v_thr nohead ls 9 lc rgb c_v
set arrow 2 from graph 0, first kT1_thr to graph 1, first kT1_thr nohead ls 9 lc rgb c_kT1
plot sel("0.01") using 2:(lf($10)):(lf($11)):(lf($12)) with yerrorlines ls 3 title "<v>, dt = 0.01", \
     sel("0.02") using 2:(lf($10)):(lf($11)):(lf($12)) with yerrorlines ls 3 dt 2 pt 6 title "<v>, dt = 0.02", \
     sel("0.01") using 2:(lf($13)):(lf($14)):(lf($15)) with yerrorlines ls 4 title "k_{T1}, dt = 0.01", \
     sel("0.02") using 2:(lf($13)):(lf($14)):(lf($15)) with yerrorlines ls 4 dt 2 pt 4 title "k_{T1}, dt = 0.02"
unset multiplot
