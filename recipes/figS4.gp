# recipes/figS4.gp - Figure S4: the tissues of Fig. 5(c-e) shaded by each
# cell's total shear stress sigma_xy (elastic plus active), on a diverging
# palette centred on 0, symmetric over the 99th percentile of |sigma_xy| over
# the cells of the three (a few cells beyond it are drawn at the end colour:
# one extreme cell would otherwise wash out the rest).
#   gnuplot -e "fmt='png'; out='figS4.png'; datadir='data/figS4'" recipes/figS4.gp
fig_w = 17.0
fig_h = 7.0
load 'recipes/style.gp'

snap_files = system(sprintf("ls '%s'/snapshot_ab*.tsv | sort -t b -k 2 -g", datadir))
nsnap = words(snap_files)
if (nsnap < 1) { exit error "figS4.gp: no snapshot_ab*.tsv in " . datadir }
cells(k) = word(snap_files, k)
snap_ab(k) = system(sprintf("basename '%s' .tsv | sed 's/snapshot_ab//'", cells(k)))
hdr(k, re) = real(system(sprintf("sed -n 's/^#.* %s \\([0-9.eE+-]*\\).*/\\1/p' '%s' | head -n 1", re, cells(k))))
name(ab) = ab < 1 ? "isotropic solid" : ab < 2 ? "soft nematic solid" : "plastic nematic solid"
L = hdr(1, "box")
if (!(L > 0)) { exit error "figS4.gp: no box size in the header of " . cells(1) }
# the palette's half-range: figS4_p99 of values.tsv (recipes/figS4_values.awk)
smax = real(system(sprintf("awk -F'\t' '$1 == \"figS4_p99\" { print $2 }' '%s/values.tsv'", datadir)))
if (!(smax > 0)) { smax = 1 }
# blue - white - red, white at 0
set palette defined (-1 "#2166AC", -0.5 "#67A9CF", 0 "#F7F7F7", 0.5 "#EF8A62", 1 "#B2182B")
set cbrange [-smax:smax]
set cbtics out scale 0.5
lw_edge = L > 20 ? 0.05 : 0.15

set multiplot
unset key
set size ratio -1
unset xtics; unset ytics
set border 15 lw 0.6
set style fill solid 1.0 noborder
set lmargin 1; set rmargin 1; set tmargin 2; set bmargin 1
w = 0.29
# what the snapshots share: the strain, the step, the seed
set label 97 sprintf("strain {/Symbol g} = %g, dt = %g, seed 1", hdr(1, "gamma"), hdr(1, "dt =")) \
    at screen 0.45, screen 0.9 center font ",8"
do for [k = 1:nsnap] {
    g = hdr(k, "gamma")
    set xrange [-0.5*L:1.5*L]
    set yrange [0:L]
    set origin 0.015 + (k - 1) * w, 0.0
    set size w, 1.0
    eval panel_at(sprintf("(%c)", 96 + k), 0.015 + (k - 1) * w, 0.97)
    set title sprintf("{/Symbol ab} = %s\n%s", snap_ab(k), name(real(snap_ab(k)))) font ",8" offset 0, -0.8
    if (k < nsnap) { unset colorbox } else {
        set colorbox user origin 0.88, 0.2 size 0.015, 0.6
        set cbtics out scale 0.5 font ",7"
        set cblabel "{/Symbol s}_{xy}" offset -0.5, 0
    }
    plot for [i = -2:2] for [j = -1:1] cells(k) using ($2 + i*L + j*g*L):($3 + j*L):"sigma_xy" \
             with filledcurves closed fillcolor palette, \
         for [i = -2:2] for [j = -1:1] cells(k) using ($2 + i*L + j*g*L):($3 + j*L) \
             with lines lc rgb "#303030" lw lw_edge
    unset label 99
}
unset multiplot
