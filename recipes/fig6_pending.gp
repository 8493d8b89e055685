# recipes/fig6_pending.gp - the page drawn for Fig. 6, Fig. 1, Table I or
# Fig. S5 at SCALE=paper before the sweep's data is complete (recipes/fig6.mk).
#   gnuplot -e "fmt='png'; out='x.png'; what='fig6'; sweep='data/fig6/sweep.tsv'" recipes/fig6_pending.gp
fig_w = 12.0
fig_h = 4.0
load 'recipes/style.gp'
unset border; unset xtics; unset ytics
set xrange [0:1]; set yrange [0:1]
set label 1 sprintf("%s: paper-scale data not made yet", what) at 0.5, 0.7 center font ",11"
set label 2 "make -j2 fig6-runs   (make print-fig6-cost: runs and core-hours)" at 0.5, 0.45 center
set label 3 sprintf("then rm %s (if partial) and make %s-data", sweep, what) at 0.5, 0.28 center
plot NaN notitle
