# recipes/dtconv.gp - the time-step study (recipes/timestep.mk says what and why).
#   gnuplot -e "fmt='png'; out='dtconv.png'; datadir='data/dtconv'" recipes/dtconv.gp
#
# (a) k_T1(t), (b) <v>(t) for each ab (colour) and dt (line type);
# (c) q and (d) k_T1 in the window against ab for each dt, with the raised
#     T1 lengths at dt = 0.02 and the equal weights at dt = 0.01;
# (e) edge-length histograms in the window (ab = first of edge_ab) with the
#     T1 threshold and the critical lengths l_c of dt = 0.02 and 0.01;
# (f) l_c against dt (bin/vmstability), measured and T dt / nu.
fig_w = 17.0
fig_h = 17.0
load 'recipes/style.gp'

summary = datadir . '/summary.tsv'
stab = datadir . '/stability.tsv'
abs = system(sprintf("awk -F'\\t' '!/^#/ && h && !s[$1]++ { printf \"%%s \", $1 } !/^#/ { h = 1 }' '%s'", summary))
nab = words(abs)
edge_ab = word(abs, 2)
series(ab, l) = sprintf("%s/series_ab%s_%s.tsv", datadir, ab, l)
edges(ab, l) = sprintf("%s/edges_ab%s_%s.tsv", datadir, ab, l)
dts = "dt0.02 dt0.01 dt0.005"
dtval(k) = k == 1 ? "0.02" : k == 2 ? "0.01" : "0.005"
# colour by activity, dash by step
abcol(k) = k == 1 ? c_sky : k == 2 ? c_green : k == 3 ? c_orange : k == 4 ? c_red : c_purple
dtdash(k) = k == 1 ? 1 : k == 2 ? 2 : 3
floor = 1e-7
lf(x) = (x > floor) ? x : floor
# l_c at P0 = -0.5 for dt = 0.02 and 0.01, for the guides of (e)
lc02 = real(system(sprintf("awk -F'\\t' '$1 == -0.5 && $2 == 0.02 { print $4 }' '%s'", stab)))
lc01 = real(system(sprintf("awk -F'\\t' '$1 == -0.5 && $2 == 0.01 { print $4 }' '%s'", stab)))

set multiplot layout 3, 2 margins 0.11, 0.97, 0.08, 0.96 spacing 0.15, 0.1

# ---------------------------------------------------------------- (a)
eval panel("(a)")
set logscale y
set format y "10^{%T}"
set xlabel "t"
stats series(word(abs, 1), "dt0.02") using 1 nooutput
set xtics 0, (STATS_max > 4000 ? 10000 : 250)
set ylabel "k_{T1}(t)"
set yrange [floor:*]
set key top right font ",7" maxrows 5
plot for [k = 1:nab] for [d = 1:3] series(word(abs, k), word(dts, d)) using 1:(lf($2)) \
         with lines lc rgb abcol(k) dt dtdash(d) lw 1 \
         title (d == 1 ? sprintf("{/Symbol ab} = %s", word(abs, k)) : "")
# ---------------------------------------------------------------- (b)
eval panel("(b)")
set ylabel "<v>(t)"
unset key
set key bottom right font ",7"
plot for [d = 1:3] series(word(abs, 1), word(dts, d)) using 1:(1/0) with lines lc rgb c_black dt dtdash(d) \
         title sprintf("dt = %s", dtval(d)), \
     for [k = 1:nab] for [d = 1:3] series(word(abs, k), word(dts, d)) using 1:(lf($3)) \
         with lines lc rgb abcol(k) dt dtdash(d) lw 1
unset logscale y
set format y "%g"
set yrange [*:*]

# ---------------------------------------------------------------- (c)
set xtics autofreq
eval panel("(c)")
set xlabel "{/Symbol a}{/Symbol b}"
set ylabel "q (window mean)"
set xrange [1:3.2]
set yrange [0:1]
set key top left font ",6"
# rows of the summary (its header kept) satisfying the awk condition L
sel(L) = sprintf("< awk -F'\\t' '/^#/ { next } !h { print; h = 1; next } $6 == 1 && %s' '%s'", L, summary)
plot sel("$2 == 0.02 && $3 == \"paper\"") using 1:7:8 with yerrorlines ls 5 title "dt = 0.02", \
     sel("$2 == 0.01 && $3 == \"paper\"") using 1:7:8 with yerrorlines ls 6 title "dt = 0.01", \
     sel("$2 == 0.005 && $3 == \"paper\"") using 1:7:8 with yerrorlines ls 7 title "dt = 0.005", \
     sel("$3 == \"t1_raised\"") using 1:7:8 with yerrorbars ls 5 pt 6 title "dt = 0.02, T1 lengths 0.03/0.045", \
     sel("$3 == \"equal_weights\"") using 1:7:8 with yerrorbars ls 6 pt 4 title "dt = 0.01, equal weights"
# ---------------------------------------------------------------- (d)
eval panel("(d)")
set ylabel "k_{T1} (window)"
set logscale y
set format y "10^{%T}"
set yrange [floor:1]
set key top left font ",6"
plot sel("$2 == 0.02 && $3 == \"paper\"") using 1:(lf($14)) with linespoints ls 5 title "dt = 0.02", \
     sel("$2 == 0.01 && $3 == \"paper\"") using 1:(lf($14)) with linespoints ls 6 title "dt = 0.01", \
     sel("$2 == 0.005 && $3 == \"paper\"") using 1:(lf($14)) with linespoints ls 7 title "dt = 0.005", \
     sel("$3 == \"t1_raised\"") using 1:(lf($14)) with points ls 5 pt 6 ps 1 title "dt = 0.02, raised T1 lengths", \
     sel("$3 == \"equal_weights\"") using 1:(lf($14)) with points ls 6 pt 4 ps 1 title "dt = 0.01, equal weights"
set xrange [*:*]

# ---------------------------------------------------------------- (e)
eval panel("(e)")
set xlabel "edge length l"
set ylabel sprintf("edge-length density, {/Symbol ab} = %s", edge_ab) offset 1, 0
set logscale y
set format y "10^{%T}"
set xrange [0:0.06]
set yrange [1e-3:*]
set arrow 1 from 0.01, graph 0 to 0.01, graph 1 nohead ls 9 lc rgb c_black
set arrow 2 from lc02, graph 0 to lc02, graph 1 nohead ls 9 lc rgb c_red
set arrow 3 from lc01, graph 0 to lc01, graph 1 nohead ls 9 lc rgb c_sky
set label 1 "T1 threshold" at 0.0105, graph 0.95 font ",6"
set label 2 "l_c(0.02)" at lc02 + 0.0005, graph 0.85 font ",6" tc rgb c_red
set label 3 "l_c(0.01)" at lc01 + 0.0005, graph 0.75 font ",6" tc rgb c_sky
set key top right font ",7"
plot edges(edge_ab, "dt0.02") using 1:(lf($3)) with steps ls 5 title "dt = 0.02", \
     edges(edge_ab, "dt0.01") using 1:(lf($3)) with steps ls 6 title "dt = 0.01", \
     edges(edge_ab, "dt0.005") using 1:(lf($3)) with steps ls 7 title "dt = 0.005"
unset arrow; unset label
unset logscale y
set format y "%g"

# ---------------------------------------------------------------- (f)
eval panel("(f)")
set xlabel "dt"
set ylabel "critical edge length l_c" offset 1, 0
set logscale xy
set format x "%g"
set format y "%g"
set xrange [*:*]
set yrange [*:*]
set key bottom right font ",6" maxrows 4
P0s = "-0.5 1 2"
st(p) = sprintf("< awk -F'\\t' '/^#/ { next } !h { print; h = 1; next } $1 == %s' '%s'", p, stab)
plot for [i = 1:3] st(word(P0s, i)) using 2:4 with points ls (4 + i) pt 7 title sprintf("P_0 = %s", word(P0s, i)), \
     for [i = 1:3] st(word(P0s, i)) using 2:5 with lines ls (4 + i) title (i == 1 ? "T dt / {/Symbol n}" : ""), \
     0.01 with lines ls 9 lc rgb c_black title "T1 threshold 0.01", \
     0.015 with lines ls 9 lc rgb c_grey title "new edge 0.015"
unset multiplot
