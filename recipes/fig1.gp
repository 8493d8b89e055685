# recipes/fig1.gp - Figure 1 (recipes/fig6.mk says what and why).
#   gnuplot -e "fmt='png'; out='fig1.png'; datadir='data/fig6'; v_min = 5e-4; q_min = 0.2; T_min = 0.01; dev_frac = 0.5; kT1_min = 1e-5" recipes/fig1.gp
# (a) the feedback loop as a schematic; (b) the states of bin/vmphase over
# P0 and ab at dt = 0.02 and 0.01 with the boundaries and the representative
# points (stars, labelled); (c) the last frame at each representative point
# (dt = 0.02): cells shaded by q_J, arrows the coarse-grained velocity
# (longest arrow one grid spacing; its speed is printed).
fig_w = 18.0
fig_h = 14.0
load 'recipes/style.gp'
if (!exists("v_min") || !exists("q_min") || !exists("T_min") || !exists("dev_frac") || !exists("kT1_min")) {
    exit error "fig1.gp: give v_min, q_min, T_min, dev_frac, kT1_min (recipes/common.mk passes those of src/analysis/thresholds.h)"
}

states = "iso_solid soft_solid plastic_solid liquid gas"
sname(k) = k == 1 ? "isotropic solid" : k == 2 ? "soft nematic solid" : k == 3 ? "plastic nematic solid" : \
           k == 4 ? "nematic liquid" : "gas"
sshort(k) = k == 1 ? "iso. solid" : k == 2 ? "soft solid" : k == 3 ? "plastic solid" : k == 4 ? "liquid" : \
            k == 5 ? "gas" : "iso., flowing (not in paper)"
# state colours (0: no data, white)
scol(s) = s == 1 ? 0x999999 : s == 2 ? 0x56B4E9 : s == 3 ? 0x0072B2 : s == 4 ? 0xE69F00 : s == 5 ? 0xF0E442 : \
          s == 6 ? 0xCC79A7 : 0xFFFFFF
L(k) = k == 1 ? "" : "_dt0.01"
DT(k) = k == 1 ? "0.02" : "0.01"
snap(j) = sprintf("%s/../fig1/snap_%s.tsv", datadir, word(states, j))
field(j) = sprintf("%s/../fig1/field_%s.tsv", datadir, word(states, j))
# the state our rules give at representative point j (dt = 0.02), named in
# (c) where it is not the one the point was chosen for
ourst(j) = system(sprintf("awk -F'\\t' -v P=%.17g -v A=%.17g '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next } $c[\"P0\"] == P && $c[\"alpha_beta\"] == A { print $c[\"state_name\"] }' '%s/states.tsv'", repP0(j), repab(j), datadir))
ournote(j) = (ourst(j) eq word(states, j) || ourst(j) eq "") ? "" : sprintf("\n(ours: %s)", ourst(j) eq "iso_flowing" ? "iso., flowing" : ourst(j))
# a representative run that failed numerically leaves '# failed: ...' files
# (recipes/fig6.mk): no point in (b), a note in (c)
failed(j) = int(system(sprintf("grep -c '^# failed' '%s' || true", snap(j))))
# the representative point of state j, from its snapshot's first line "(P0 = X; ab = Y; dt = ..)"
repP0(j) = real(system(sprintf("sed -n '1s/.*P0 = \\([-0-9.eE+]*\\);.*/\\1/p' '%s'", snap(j))))
repab(j) = real(system(sprintf("sed -n '1s/.*; ab = \\([-0-9.eE+]*\\);.*/\\1/p' '%s'", snap(j))))
isline(s) = strcol("line") eq s
# the states whose representative run did not fail
okj = ""
do for [j = 1:5] { if (!failed(j)) { okj = okj . sprintf(" %d", j) } }

set multiplot

# ---------------------------------------------------------------- (a)
eval panel_at("(a)", 0.01, 0.98)
set origin 0.0, 0.55
set size 0.33, 0.41
# no margins: the schematic fills its panel, so the boxes hold their text
set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
unset border; unset xtics; unset ytics; unset key
set xrange [0:10]
set yrange [0:10]
set object 1 rect from 0.2, 6.4 to 4.6, 9.0 fc rgb "#E8F4FA" fs solid border lc rgb c_black lw 0.8
set object 2 rect from 5.4, 6.4 to 9.8, 9.0 fc rgb "#FDF1DC" fs solid border lc rgb c_black lw 0.8
set object 3 rect from 2.4, 0.6 to 7.6, 3.2 fc rgb "#E6F5EF" fs solid border lc rgb c_black lw 0.8
set label 1 "cell nematic Q_J" at 2.4, 8.1 center font ",6"
set label 2 "(cytoskeleton)" at 2.4, 7.2 center font ",6"
set label 3 "active stress" at 7.6, 8.1 center font ",6"
set label 4 "σ^{act} = α Q_J" at 7.6, 7.2 center font ",6"
set label 5 "cell deformation:" at 5.0, 2.4 center font ",6"
set label 6 "elastic shear stress" at 5.0, 1.4 center font ",6"
set arrow 1 from 4.7, 7.7 to 5.3, 7.7 head filled size 0.3, 20 lw 1.0 lc rgb c_black
set arrow 2 from 7.6, 6.3 to 6.4, 3.3 head filled size 0.3, 20 lw 1.0 lc rgb c_black
set arrow 3 from 3.6, 3.3 to 2.4, 6.3 head filled size 0.3, 20 lw 1.0 lc rgb c_black
set label 7 "α: drives" at 7.4, 4.8 left font ",6"
set label 8 "β: aligns" at 0.1, 5.2 left font ",6"
set label 9 "Q_J to it" at 0.1, 4.4 left font ",6"
set label 10 "feedback loop; effective activity αβ" at 5.0, 9.7 center font ",7"
plot NaN
unset object 1; unset object 2; unset object 3
do for [i = 1:10] { unset label i }
unset arrow 1; unset arrow 2; unset arrow 3
unset lmargin; unset rmargin; unset tmargin; unset bmargin
set border 15 lw 0.8

# ---------------------------------------------------------------- (b)
set style fill solid 1.0 noborder
set xrange [*:*]
set yrange [*:*]
stats datadir . '/states.tsv' using "P0_lo" nooutput
xlo = STATS_min
stats datadir . '/states.tsv' using "P0_hi" nooutput
xhi = STATS_max
stats datadir . '/states.tsv' using "ab_lo" nooutput
ylo = STATS_min
stats datadir . '/states.tsv' using "ab_hi" nooutput
yhi = STATS_max
do for [k = 1:2] {
    set origin 0.34 + (k - 1) * 0.33, 0.55
    set size 0.32, 0.43
    if (k == 1) { eval panel_at("(b)", 0.34, 0.98) } else { unset label 99 }
    set xrange [xlo:xhi]
    set yrange [ylo:yhi]
    set xtics 1 font ",7"
    set ytics 0.5 font ",7"
    set xlabel "P_0" offset 0, 0.6
    set ylabel "αβ" offset 1.5, 0
    set title sprintf("dt = %s", DT(k)) font ",8" offset 0, -0.6
    plot datadir . '/states' . L(k) . '.tsv' using "P0":"alpha_beta":"P0_lo":"P0_hi":"ab_lo":"ab_hi":(scol(column("state"))) \
             with boxxy fc rgb variable, \
         datadir . '/lines' . L(k) . '.tsv' using (isline("IN") ? $2 : NaN):3 with lines lc rgb c_black lw 1.0 dt 3, \
         '' using (isline("SP") ? $2 : NaN):3 with lines lc rgb c_black lw 1.0 dt 2, \
         '' using (isline("L") ? $2 : NaN):3 with lines lc rgb c_black lw 1.0, \
         '' using (isline("G") ? $2 : NaN):3 with lines lc rgb c_black lw 1.0 dt 4, \
         for [w in okj] '+' using (repP0(int(w))):(repab(int(w))) every ::0::0 with points pt 3 ps 1.2 lc rgb c_black, \
         for [w in okj] '+' using (repP0(int(w))):(repab(int(w))):(" " . w) every ::0::0 with labels left font ",7" offset 0.3, 0.3
}
unset title
# the state legend under (b): coloured squares and names, as screen objects
do for [j = 1:6] {
    xj = 0.36 + ((j - 1) % 3) * 0.18
    yj = j <= 3 ? 0.53 : 0.505
    eval sprintf("set object %d rect from screen %g, %g to screen %g, %g fc rgb %d fs solid border lc rgb '#000000' lw 0.5", 20 + j, xj, yj - 0.008, xj + 0.015, yj + 0.008, scol(j))
    eval sprintf("set label %d \"%d %s\" at screen %g, %g left font ',6'", 20 + j, j, sshort(j), xj + 0.02, yj)
}
set border 15 lw 0.6

# ---------------------------------------------------------------- (c)
eval panel_at("(c)", 0.01, 0.48)
unset xlabel; unset ylabel
set size ratio -1
set cbrange [0:1]
set palette maxcolors 0
do for [j = 1:5] {
    if (failed(j)) {
        set origin 0.0 + (j - 1) * 0.185, 0.06
        set size 0.185, 0.38
        unset border; unset xtics; unset ytics; unset colorbox
        set xrange [0:1]; set yrange [0:1]
        set title sprintf("%d %s\n(its run failed numerically)", j, sname(j)) font ",6" offset 0, -0.8
        plot NaN
        set border 15 lw 0.6
    } else {
    Lbox = real(system(sprintf("sed -n 's/^#.* box \\([0-9.eE+-]*\\) x .*/\\1/p' '%s' | head -n 1", snap(j))))
    stats field(j) using (sqrt(column("vx")**2 + column("vy")**2)) nooutput
    vmax = STATS_max
    stats field(j) using "x" nooutput
    dx = STATS_min * 2
    # a tissue at rest (max |v| below the paper's v_min) gets no arrows
    scale = vmax >= v_min ? 0.9 * dx / vmax : 0
    set origin 0.0 + (j - 1) * 0.185, 0.06
    set size 0.185, 0.38
    set xrange [0:Lbox]
    set yrange [0:Lbox]
    unset xtics; unset ytics
    set title sprintf("%d %s%s\nP_0 = %g, αβ = %g\nmax |v| = %.2g%s", j, sname(j), ournote(j), repP0(j), repab(j), vmax, scale > 0 ? "" : "\n(at rest: no arrows)") font ",6" offset 0, -0.8
    if (j == 5) { set colorbox user origin 0.935, 0.12 size 0.01, 0.25; set cbtics 0.5 font ",6"; set cblabel "q_J" font ",6" offset -0.8, 0 } else { unset colorbox }
    plot for [a = -1:1] for [b = -1:1] snap(j) using ($2 + a*Lbox):($3 + b*Lbox):4 with filledcurves closed fillcolor palette, \
         field(j) using "x":"y":(scale > 0 ? scale * column("vx") : NaN):(scale * column("vy")) with vectors head filled size 0.15, 25 lw 0.6 lc rgb c_yellow
    }
}
unset multiplot
