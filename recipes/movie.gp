# recipes/movie.gp - one movie frame (recipes/movie_frame.sh): npanel
# tissues side by side, cells coloured by q_J on the fixed scale [0, qmax],
# directors as white sticks of length proportional to q_J (as in
# recipes/demo.gp and Fig. 3a).  datadir holds cells_I.tsv, cent_I.tsv and
# vars.gp (t, Lx, Ly, gamma and label of each panel I, qmax, npanel).
load datadir . '/vars.gp'
panel_cm = 7.0
fig_w = panel_cm * npanel + 2.4
fig_h = panel_cm + 1.8
load 'recipes/style.gp'
set size ratio -1
set cbrange [0:qmax]
set cblabel "q_J"
unset xtics
unset ytics
unset mxtics
unset mytics
unset key
stick = 0.45
set multiplot layout 1, npanel title sprintf("t = %g", t1) font sprintf(",%g", font_size + 2)
do for [i = 1:npanel] {
    Lx = value(sprintf("Lx%d", i)); Ly = value(sprintf("Ly%d", i))
    set xrange [0:Lx]
    set yrange [0:Ly]
    set title value(sprintf("label%d", i)) . (value(sprintf("gam%d", i)) != 0 ? sprintf(", {/Symbol g} = %.2f", value(sprintf("gam%d", i))) : "")
    # equal panels, side by side, leaving 2.4 cm on the right for the
    # colour bar (drawn by the last panel only)
    pw = (1.0 - 2.4 / fig_w) / npanel
    set lmargin at screen (i - 1.0) * pw + 0.03 * pw
    set rmargin at screen i * pw - 0.03 * pw
    set bmargin at screen 0.03
    set tmargin at screen 0.82
    if (i < npanel) { unset colorbox } else { set colorbox }
    cells = datadir . sprintf('/cells_%d.tsv', i)
    cent = datadir . sprintf('/cent_%d.tsv', i)
    edge = datadir . sprintf('/edge_%d.tsv', i)
    edgecent = datadir . sprintf('/edgecent_%d.tsv', i)
    # every cell is drawn whole around its centroid; the cells that stick out
    # of the box (edge) are drawn again in the eight neighbouring periodic
    # images (Lees-Edwards: the images above and below move by -+ gamma Ly),
    # so that the box is filled up to its edges
    sh = value(sprintf("gam%d", i)) * Ly
    sh = sh - Lx * floor(sh / Lx + 0.5)
    plot cells using 2:3:4 with filledcurves closed fillcolor palette fs solid 1.0, \
         for [iy = -1:1] for [ix = -1:1] edge using ($2 + ix*Lx + iy*sh):($3 + iy*Ly):4 \
             with filledcurves closed fillcolor palette fs solid 1.0, \
         cells using 2:3 with lines lc rgb "#8c8c8c" lw 0.3, \
         for [iy = -1:1] for [ix = -1:1] edge using ($2 + ix*Lx + iy*sh):($3 + iy*Ly) \
             with lines lc rgb "#8c8c8c" lw 0.3, \
         cent using ($2 - stick*$4*cos($5)):($3 - stick*$4*sin($5)):(2*stick*$4*cos($5)):(2*stick*$4*sin($5)) \
             with vectors nohead lc rgb "white" lw 1.0, \
         for [iy = -1:1] for [ix = -1:1] edgecent using ($2 + ix*Lx + iy*sh - stick*$4*cos($5)):($3 + iy*Ly - stick*$4*sin($5)):(2*stick*$4*cos($5)):(2*stick*$4*sin($5)) \
             with vectors nohead lc rgb "white" lw 1.0
}
unset multiplot
