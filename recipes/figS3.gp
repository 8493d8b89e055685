# recipes/figS3.gp - Figure S3 (recipes/figS3.mk says what and why).
#   gnuplot -e "fmt='png'; out='figS3.png'; datadir='data/figS3'; refdir='data'; \
#               snap_ab='2 2.4'; dt2_ab='2 2.4'; v_min = 5e-4; q_min = 0.2; T_min = 0.01; \
#               dev_frac = 0.5; kT1_min = 1e-5" recipes/figS3.gp
# (the usage lines quote the cuts of src/analysis/thresholds.h; make passes them)
# Rows: (a) the last frames, n = 0..3 across, one row per snapshot activity;
# (b-d) q, k_T1, <v> against ab per n, Fig. 3 (neighbour average) in black;
# (e) the n = 0 shear numbers, Fig. 5's dashed; (f, g) C_Q(R) per n.
fig_w = 17.0
fig_h = 21.0
load 'recipes/style.gp'
if (!exists("v_min") || !exists("q_min") || !exists("T_min") || !exists("dev_frac") || !exists("kT1_min")) {
    exit error "figS3.gp: give v_min, q_min, T_min, dev_frac, kT1_min (recipes/common.mk passes those of src/analysis/thresholds.h)"
}

sweep = datadir . '/sweep.tsv'
ref3 = refdir . '/fig3/sweep.tsv'
ref5 = refdir . '/fig5/summary.tsv'
shear = datadir . '/shear_summary.tsv'
nsnap = words(snap_ab)
cells(n, k) = sprintf("%s/snapshot_n%d_ab%s.tsv", datadir, n, word(snap_ab, k))
cent(n, k) = sprintf("%s/centroids_n%d_ab%s.tsv", datadir, n, word(snap_ab, k))
corr(n, k, dt) = sprintf("%s/corr_n%d_ab%s_dt%s.tsv", datadir, n, word(snap_ab, k), dt)
has_dt2(k) = strstrt(" " . dt2_ab . " ", " " . word(snap_ab, k) . " ") > 0
ncol(n) = n == 0 ? c_red : n == 1 ? c_orange : n == 2 ? c_blue : c_purple
# floor of the logarithmic axes, below the k_T1 of one T1 in the window (as
# Fig. 3): a tissue at rest (k_T1 = 0, <v> ~ 1e-19) is drawn just above it
floor = 1e-8
fl(x) = x > floor ? x : 1.8 * floor
# a row of the sweep: seed 1 at step dt and radius n (only n = 0 has other
# seeds, and they serve the shear; the grid's rows for one n and step are
# contiguous, so the NaN of the other rows only breaks the line between them)
pick(n, dt, y) = (column("align_n") == n && abs(column("dt") - dt) < 1e-9 && column("seed") == 1 \
    && column("run_ok") == 1) ? y : NaN
ok3(y) = column("run_ok") == 1 ? y : NaN

L = real(system(sprintf("sed -n 's/^#.* box \\([0-9.eE+-]*\\) x .*/\\1/p' '%s' | head -n 1", cells(0, 1))))
if (!(L > 0)) { exit error "figS3.gp: no box size in the header of " . cells(0, 1) }
stick = 0.4
lw_edge = L > 20 ? 0.04 : 0.15
lw_stick = L > 20 ? 0.25 : 0.6

set multiplot

# ---------------------------------------------------------------- (a)
unset key
set size ratio -1
set xrange [0:L]
set yrange [0:L]
unset xtics; unset ytics
set border 15 lw 0.5
set cbrange [0:1]
set palette maxcolors 0
set style fill solid 1.0 noborder
w = 0.205
hrow = 0.43 / nsnap
do for [k = 1:nsnap] {
    do for [n = 0:3] {
        set origin 0.04 + n * w, 0.985 - k * hrow
        set size w, hrow
        if (n == 0 && k == 1) { eval panel_at("(a)", 0.01, 0.985) }
        set title sprintf("n = %d, {/Symbol ab} = %s", n, word(snap_ab, k)) font ",7" offset 0, -0.9
        if (n < 3 || k > 1) { unset colorbox } else {
            set colorbox user origin 0.885, 0.985 - nsnap * hrow + 0.04 size 0.012, nsnap * hrow - 0.08
            set cbtics 0.25 out scale 0.5 font ",7"
            set cblabel "q_J" offset -0.5, 0
        }
        plot for [i = -1:1] for [j = -1:1] cells(n, k) using ($2 + i*L):($3 + j*L):4 \
                 with filledcurves closed fillcolor palette, \
             for [i = -1:1] for [j = -1:1] cells(n, k) using ($2 + i*L):($3 + j*L) \
                 with lines lc rgb "#303030" lw lw_edge, \
             for [i = -1:1] for [j = -1:1] cent(n, k) \
                 using ($2 + i*L - stick*$4*cos($5)):($3 + j*L - stick*$4*sin($5)):(2*stick*$4*cos($5)):(2*stick*$4*sin($5)) \
                 with vectors nohead lc rgb "white" lw lw_stick
    }
}
unset title
unset colorbox
set size noratio
set border 3 lw 0.8
set xtics nomirror out font ",7"
set ytics nomirror out font ",7"
set autoscale xy

# ---------------------------------------------------------------- (b-d)
hb = 0.255
yb = 0.985 - 0.43 - hb - 0.01
pw = 0.33
set xrange [-0.1:*]
set xlabel "αβ" offset 0, 0.7 font ",7"
set key top left font ",6" samplen 1.5 spacing 0.9
do for [p = 1:3] {
    set origin (p - 1) * pw, yb
    set size pw, hb
    eval panel_at(p == 1 ? "(b)" : p == 2 ? "(c)" : "(d)", (p - 1) * pw + 0.01, yb + hb - 0.01)
    if (p == 1) {
        set ylabel "q" offset 1.5, 0 font ",7"
        unset logscale y; set yrange [0:*]; set format y "%g"
        plot for [n = 0:3] sweep using (pick(n, 0.02, column("ab"))):(column("q")) with linespoints lc rgb ncol(n) pt 7 ps 0.45 lw 1.1 title sprintf("n = %d", n), \
             ref3 using "ab":(ok3(column("q"))) with lines lc rgb c_black dt 2 lw 1 title "neighbours (Fig. 3)"
    }
    if (p == 2) {
        set ylabel "k_{T1}" offset 1.5, 0 font ",7"
        set logscale y; set yrange [floor:*]; set format y "10^{%T}"
        plot for [n = 0:3] sweep using (pick(n, 0.02, column("ab"))):(fl(column("k_T1"))) with linespoints lc rgb ncol(n) pt 7 ps 0.45 lw 1.1 notitle, \
             ref3 using "ab":(ok3(fl(column("k_T1")))) with lines lc rgb c_black dt 2 lw 1 notitle
    }
    if (p == 3) {
        set ylabel "⟨v⟩" offset 1.5, 0 font ",7"
        set logscale y; set yrange [floor:*]; set format y "10^{%T}"
        plot for [n = 0:3] sweep using (pick(n, 0.02, column("ab"))):(fl(column("v"))) with linespoints lc rgb ncol(n) pt 7 ps 0.45 lw 1.1 notitle, \
             for [n = 0:3] sweep using (pick(n, 0.01, column("ab"))):(fl(column("v"))) with points lc rgb ncol(n) pt 6 ps 0.7 notitle, \
             ref3 using "ab":(ok3(fl(column("v")))) with lines lc rgb c_black dt 2 lw 1 notitle, \
             v_min with lines lc rgb c_grey dt 3 lw 0.8 notitle
        set label 91 "open: dt = 0.01" at graph 0.04, 0.94 left font ",6"
        replot
        unset label 91
    }
    unset label 99
}
unset logscale y
set format y "%g"

# ---------------------------------------------------------------- (e-g)
ye = 0.0
he = yb - 0.01
pw = 0.25
set xtics 1
# (e1) moduli and stresses, (e2) gamma_c and gamma_half, n = 0 (solid) against Fig. 5 (dashed)
set origin 0.0, ye
set size pw, he
eval panel_at("(e)", 0.01, ye + he - 0.01)
set title "n = 0 (dashed: Fig. 5)" font ",7" offset 0, -0.6
set ylabel "G_0, σ_{max}, σ_{py}" offset 1.5, 0 font ",7"
set yrange [0:*]
set key top right font ",6" samplen 1 spacing 0.9 width -2
plot shear using "alpha_beta":"G0" with linespoints lc rgb c_blue pt 7 ps 0.45 title "G_0", \
     shear using "alpha_beta":"sigma_max" with linespoints lc rgb c_red pt 5 ps 0.45 title "σ_{max}", \
     shear using "alpha_beta":"sigma_py" with linespoints lc rgb c_green pt 9 ps 0.5 title "σ_{py}", \
     ref5 using "alpha_beta":"G0" with lines lc rgb c_blue dt 2 lw 0.8 notitle, \
     ref5 using "alpha_beta":"sigma_max" with lines lc rgb c_red dt 2 lw 0.8 notitle, \
     ref5 using "alpha_beta":"sigma_py" with lines lc rgb c_green dt 2 lw 0.8 notitle
unset label 99
set origin pw, ye
unset title
set ylabel "γ_c, γ_{half}" offset 1.5, 0 font ",7"
set key top left
# gamma_c and gamma_half only where the tissue keeps a yield stress (rigid = 1; nan, one
# seed, is drawn); the strain runs to 3
rig(y) = strcol("rigid") eq "0" ? NaN : y
set yrange [0:3.1]
plot shear using "alpha_beta":(rig(column("gamma_c"))) with linespoints lc rgb c_black pt 7 ps 0.45 title "γ_c", \
     ref5 using "alpha_beta":(rig(column("gamma_c"))) with linespoints lc rgb c_grey dt 2 pt 6 ps 0.45 notitle, \
     shear using "alpha_beta":(rig(column("gamma_half"))) with linespoints lc rgb c_blue pt 5 ps 0.45 title "γ_{half}", \
     ref5 using "alpha_beta":(rig(column("gamma_half"))) with linespoints lc rgb c_blue dt 2 pt 4 ps 0.45 notitle
# (f, g) C_Q(R) per n; dashed: dt = 0.01
set xrange [0:*]
r_step = L > 20 ? 8 : 2
set xtics r_step
# headroom above C_Q(0) = 1 for the key
set yrange [*:1.6]
set xlabel "R" offset 0, 0.7 font ",7"
set ylabel "C_Q" offset 1.5, 0 font ",7"
do for [k = 1:nsnap] {
    set origin (1 + k) * pw, ye
    set size pw, he
    eval panel_at(k == 1 ? "(f)" : "(g)", (1 + k) * pw + 0.01, ye + he - 0.01)
    set title sprintf("{/Symbol ab} = %s", word(snap_ab, k)) font ",7" offset 0, -0.6
    set key top right font ",6" samplen 1 spacing 0.9 width -2
    if (has_dt2(k)) {
        set label 92 "dashed:\ndt = 0.01" at graph 0.98, 0.4 right font ",6"
        plot for [n = 0:3] corr(n, k, "0.02") using "R":"C_Q" with lines lc rgb ncol(n) lw 1.1 title sprintf("n = %d", n), \
             for [n = 0:3] corr(n, k, "0.01") using "R":"C_Q" with lines lc rgb ncol(n) dt 2 lw 0.8 notitle, \
             0 with lines lc rgb c_grey dt 3 lw 0.6 notitle
    } else {
        plot for [n = 0:3] corr(n, k, "0.02") using "R":"C_Q" with lines lc rgb ncol(n) lw 1.1 title sprintf("n = %d", n), \
             0 with lines lc rgb c_grey dt 3 lw 0.6 notitle
    }
    unset label 99
    unset label 92
}
unset multiplot
