# recipes/demo.gp - the demo snapshot (recipes/demo.mk): cells coloured by
# q_J, directors as sticks of length proportional to q_J.
fig_w = 10.0
fig_h = 9.0
load 'recipes/style.gp'
cells = datadir . '/cells.tsv'
cent = datadir . '/centroids.tsv'
stats cent using "x" name "X" nooutput
stats cent using "y" name "Y" nooutput
L = sqrt(X_records)
set size ratio -1
set xrange [0:L]
set yrange [0:L]
set xtics 5 out
set ytics 5 out
set cbrange [0:*]
set cblabel "q_J"
set title sprintf("demo: N = %d, {/Symbol ab} = 2.2, t = 400", X_records)
stick = 0.45
plot cells using "x":"y":"q" with filledcurves closed fillcolor palette fs solid 1.0, \
     cells using "x":"y" with lines lc rgb "#202020" lw 0.4, \
     cent using ($2 - stick*$4*cos($5)):($3 - stick*$4*sin($5)):(2*stick*$4*cos($5)):(2*stick*$4*sin($5)) \
         with vectors nohead lc rgb "white" lw 1.2
