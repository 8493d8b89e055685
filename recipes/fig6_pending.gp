# recipes/fig6_pending.gp - the page drawn for Fig. 6, Fig. 1, Table I or
# Fig. S5 (recipes/fig6.mk), or Fig. S1 (recipes/figS1.mk), at SCALE=paper
# before the sweep's data is complete.
#   gnuplot -e "fmt='png'; out='x.png'; what='fig6'; sweep='data/fig6/sweep.tsv'" recipes/fig6_pending.gp
fig_w = 15.0
fig_h = 4.0
load 'recipes/style.gp'
unset border; unset xtics; unset ytics
set xrange [0:1]; set yrange [0:1]
set label 1 sprintf("%s: paper-scale data not made yet", what) at 0.5, 0.7 center font ",11"
# runs, then: another figure's runs target and last step (Fig. S1)
if (!exists("runs")) runs = "fig6-runs"
if (!exists("then")) then = sprintf("then rm %s (if partial) and make %s-data", sweep, what)
set label 2 sprintf("make -j2 -k %s   (make print-%s-cost: runs and core-hours)", runs, runs[1:strlen(runs) - 5]) at 0.5, 0.45 center
set label 3 then at 0.5, 0.28 center
plot NaN notitle
