# recipes/fig5.gp - Figure 5 (recipes/fig5.mk says what and why).
#   gnuplot -e "fmt='png'; out='fig5.png'; datadir='data/fig5'" recipes/fig5.gp
# (a) <sigma_xy> against strain for several ab, mean over the seeds with their
# min-max band; (b) G0, gamma_c, sigma_max, sigma_py against ab (dt = 0.02,
# filled; the dt = 0.01 check, open); (c-e) the snapshot tissues under shear.
fig_w = 17.0
fig_h = 15.0
load 'recipes/style.gp'

curves = datadir . '/curves.tsv'
summary = datadir . '/summary.tsv'
checks = datadir . '/checks.tsv'
# the snapshot activities: the files that exist, in order
snap_files = system(sprintf("ls '%s'/snapshot_ab*.tsv | sort -t b -k 2 -g", datadir))
nsnap = words(snap_files)
if (nsnap < 1) { exit error "fig5.gp: no snapshot_ab*.tsv in " . datadir }
cells(k) = word(snap_files, k)
cent(k) = system(sprintf("echo '%s' | sed 's/snapshot_/centroids_/'", cells(k)))
snap_ab(k) = system(sprintf("basename '%s' .tsv | sed 's/snapshot_ab//'", cells(k)))
hdr(k, re) = real(system(sprintf("sed -n 's/^#.* %s \\([0-9.eE+-]*\\).*/\\1/p' '%s' | head -n 1", re, cells(k))))
name(ab) = ab < 1 ? "isotropic solid" : ab < 2 ? "soft nematic solid" : "plastic nematic solid"
# the main set (dt, Delta gamma) of summary.tsv, from its provenance line
main_dt = real(system(sprintf("sed -n 's/^# Fig. 5(b).* at dt = \\([0-9.]*\\) and Delta gamma = \\([0-9.]*\\);.*/\\1/p' '%s'", summary)))
main_dg = real(system(sprintf("sed -n 's/^# Fig. 5(b).* at dt = \\([0-9.]*\\) and Delta gamma = \\([0-9.]*\\);.*/\\2/p' '%s'", summary)))

set multiplot

# ---------------------------------------------------------------- (a)
set origin 0.0, 0.52
set size 0.5, 0.47
set lmargin 8; set rmargin 2; set tmargin 1.5; set bmargin 3
eval panel_at("(a)", 0.01, 0.985)
set xlabel "strain {/Symbol g}" offset 0, 0.3
set ylabel "<{/Symbol s}_{xy}>"
set xrange [0:*]
set key top left Left reverse samplen 1.5 spacing 0.9 font ",7" width -2
stats curves using "alpha_beta" name "AB" nooutput
ablist = system(sprintf("awk -F'\\t' '!/^#/ && $1 != \"alpha_beta\" && NF { if (!s[$1]++) printf \"%%s \", $1 }' '%s'", curves))
nab = words(ablist)
lc(i) = i % 8 + 1
sel(a, v) = column("alpha_beta") == a ? v : NaN
set style fill transparent solid 0.2 noborder
set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead ls 9
plot for [i = 1:nab] curves using "gamma":(sel(real(word(ablist, i)), column("sigma_lo"))):(sel(real(word(ablist, i)), column("sigma_hi"))) \
         with filledcurves ls lc(i) notitle, \
     for [i = 1:nab] curves using "gamma":(sel(real(word(ablist, i)), column("sigma_mean"))) \
         with lines ls lc(i) title sprintf("{/Symbol ab} = %s", word(ablist, i))
unset arrow 1
set style fill solid 1.0 noborder

# ---------------------------------------------------------------- (b)
set origin 0.5, 0.52
set size 0.5, 0.47
set lmargin 8; set rmargin 7
eval panel_at("(b)", 0.5, 0.985)
set xlabel "activity {/Symbol ab}"
set ylabel "G_0, {/Symbol s}_{max}, {/Symbol s}_{py}"
set y2label "{/Symbol g}_c" offset -1.5, 0
set xrange [-0.1:*]
set yrange [-0.3:0.6]
set y2range [0:2.5]
set ytics nomirror
set y2tics nomirror out
set key tmargin center horizontal Left reverse samplen 1 spacing 0.9 font ",7" width -4 maxrows 2 maxcols 3
set tmargin 4
set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead ls 9
set arrow 2 from 1, graph 0 to 1, graph 1 nohead ls 9
set arrow 3 from 2, graph 0 to 2, graph 1 nohead ls 9
other(v) = (column("dt") != main_dt && column("dgamma") == main_dg) ? v : NaN
# gamma_c only where the tissue keeps a yield stress (column rigid, fig5.awk)
rig(v) = column("rigid") == 0 ? NaN : v
plot summary using "alpha_beta":"G0":"G0_se" with yerrorlines ls 7 dt 2 title "G_0", \
     summary using "alpha_beta":"sigma_max":"sigma_max_se" with yerrorlines ls 1 dt 3 title "{/Symbol s}_{max}", \
     summary using "alpha_beta":"sigma_py":"sigma_py_se" with yerrorlines ls 2 dt 4 title "{/Symbol s}_{py}", \
     summary using "alpha_beta":(rig(column("gamma_c"))):"gamma_c_se" axes x1y2 with yerrorlines ls 3 title "{/Symbol g}_c", \
     checks using "alpha_beta":(other(column("G0"))):"G0_se" with yerrorbars lc rgb c_black pt 6 ps 0.8 title sprintf("dt = %g", 0.01), \
     checks using "alpha_beta":(other(column("sigma_max"))):"sigma_max_se" with yerrorbars lc rgb c_q pt 6 ps 0.8 notitle, \
     checks using "alpha_beta":(other(column("sigma_py"))):"sigma_py_se" with yerrorbars lc rgb c_s pt 4 ps 0.8 notitle, \
     checks using "alpha_beta":(other(rig(column("gamma_c")))):"gamma_c_se" axes x1y2 with yerrorbars lc rgb c_v pt 6 ps 0.8 notitle
unset arrow 1; unset arrow 2; unset arrow 3
unset y2tics; unset y2label

# ---------------------------------------------------------------- (c-e)
L = hdr(1, "box")
if (!(L > 0)) { exit error "fig5.gp: no box size in the header of " . cells(1) }
qmax = 1.0
stick = 0.4
lw_edge = L > 20 ? 0.05 : 0.15
lw_stick = L > 20 ? 0.3 : 0.6
unset key
set size ratio -1
unset xtics; unset ytics; unset xlabel; unset ylabel
set border 15 lw 0.6
set cbrange [0:qmax]
set palette maxcolors 0
set lmargin 1; set rmargin 1; set tmargin 2; set bmargin 1
w = 0.28
# what the snapshots share: the strain, the step, the seed
set label 97 sprintf("strain {/Symbol g} = %g, dt = %g, seed 1", hdr(1, "gamma"), hdr(1, "dt =")) \
    at screen 0.45, screen 0.47 center font ",8"
do for [k = 1:nsnap] {
    g = hdr(k, "gamma")
    # the sheared box: a cell at (x, y) has images at (x + i L + j gamma L, y + j L)
    set xrange [-0.5*L:1.5*L]
    set yrange [0:L]
    set origin 0.015 + (k - 1) * w, 0.0
    set size w, 0.5
    eval panel_at(sprintf("(%c)", 98 + k), 0.015 + (k - 1) * w, 0.5)
    set title sprintf("{/Symbol ab} = %s\n%s", snap_ab(k), name(real(snap_ab(k)))) font ",8" offset 0, -0.8
    if (k < nsnap) { unset colorbox } else {
        set colorbox user origin 0.88, 0.08 size 0.015, 0.33
        set cbtics 0.25 out scale 0.5 font ",7"
        set cblabel "q_J" offset -0.5, 0
    }
    plot for [i = -2:2] for [j = -1:1] cells(k) using ($2 + i*L + j*g*L):($3 + j*L):4 \
             with filledcurves closed fillcolor palette, \
         for [i = -2:2] for [j = -1:1] cells(k) using ($2 + i*L + j*g*L):($3 + j*L) \
             with lines lc rgb "#303030" lw lw_edge, \
         for [i = -2:2] for [j = -1:1] cent(k) \
             using ($2 + i*L + j*g*L - stick*$4*cos($5)):($3 + j*L - stick*$4*sin($5)):(2*stick*$4*cos($5)):(2*stick*$4*sin($5)) \
             with vectors nohead lc rgb "white" lw lw_stick, \
         '+' using (0):(0):(L):(0) every ::0::0 with vectors nohead lc rgb c_black lw 0.8
    unset label 99
}
unset multiplot
