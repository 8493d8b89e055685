# recipes/figS1.gp - Figure S1 (recipes/figS1.mk says what and why).
#   gnuplot -e "fmt='png'; out='figS1.png'; datadir='data/figS1'; v_min = 5e-4; q_min = 0.2; T_min = 0.01; dev_frac = 0.5; kT1_min = 1e-5" recipes/figS1.gp
# Row 1: (a) m = +1 against ab.  Rows 2 and 3: (b) m = -1, (c) m = +1, maps
# of q, log10 <v> and log10 k_T1 over |alpha| x |beta|; white dashed: the
# mean-field I-N line alpha beta = -m (m = -1 only); white dots: where
# <v> crosses 5e-4 along each beta row (sp_*.tsv).
fig_w = 16.0
fig_h = 16.0
load 'recipes/style.gp'
if (!exists("v_min") || !exists("q_min") || !exists("T_min") || !exists("dev_frac") || !exists("kT1_min")) {
    exit error "figS1.gp: give v_min, q_min, T_min, dev_frac, kT1_min (recipes/common.mk passes those of src/analysis/thresholds.h)"
}

v_thr = v_min
floor = 1e-8
lg(x) = log10(x > floor ? x : floor)
set multiplot

# ---------------------------------------------------------------- (a)
set origin 0.0, 0.66
set size 1.0, 0.33
eval panel_at("(a)  m = +1", 0.01, 0.985)
set xlabel "αβ  (α = β = -√(αβ))" offset 0, 0.5
set ylabel "q, s"
set y2label "⟨v⟩, k_{T1}"
set xrange [*:*]
set yrange [0:*]
set logscale y2
set y2range [floor:1]
set format y2 "10^{%T}"
set ytics nomirror
set y2tics
set key top left font ",7"
a = datadir . '/a.tsv'
ok(y) = column("run_ok") == 1 ? y : NaN
plot a using "ab":(ok(column("q"))) with linespoints ls 1 title "q", \
     a using "ab":(ok(column("s"))) with linespoints ls 2 title "s", \
     a using "ab":(ok(column("v") > floor ? column("v") : 1.8 * floor)) axes x1y2 with linespoints ls 3 title "⟨v⟩", \
     a using "ab":(ok(column("k_T1") > floor ? column("k_T1") : 1.8 * floor)) axes x1y2 with linespoints ls 7 pt 4 title "k_{T1}", \
     v_thr axes x1y2 with lines ls 9 dt 3 notitle
unset logscale y2; unset y2tics; unset y2label; unset format; set ytics mirror

# ---------------------------------------------------------------- (b, c)
map(k) = datadir . (k == 1 ? '/map_b.tsv' : '/map_c.tsv')
sp(k) = datadir . (k == 1 ? '/sp_b.tsv' : '/sp_c.tsv')
val(m) = m == 1 ? column("q") : m == 2 ? lg(column("v")) : lg(column("k_T1"))
ttl(m) = m == 1 ? "q" : m == 2 ? "log_{10} ⟨v⟩" : "log_{10} k_{T1}"
cbr(m) = m == 1 ? "[0:*]" : m == 2 ? "[-8:-1]" : "[-8:-2]"
# (stats obeys the ranges set for (a): reset them)
set xrange [*:*]; set yrange [*:*]
stats map(1) using "a_lo" nooutput
xlo = STATS_min
stats map(1) using "a_hi" nooutput
xhi = STATS_max
stats map(1) using "b_lo" nooutput
ylo = STATS_min
stats map(1) using "b_hi" nooutput
yhi = STATS_max
set style fill solid 1.0 noborder
unset key
do for [k = 1:2] {
    do for [m = 1:3] {
        x0 = 0.02 + (m - 1) * 0.325
        y0 = 0.66 - k * 0.33
        set lmargin at screen x0 + 0.05
        set rmargin at screen x0 + 0.25
        set bmargin at screen y0 + 0.05
        set tmargin at screen y0 + 0.28
        set xrange [xlo:xhi]
        set yrange [ylo:yhi]
        set xtics auto font ",7"
        set ytics auto font ",7"
        set xlabel "|α|" offset 0, 0.8 font ",7"
        if (m == 1) { set ylabel "|β|" offset 2.5, 0 font ",7"; eval panel_at(k == 1 ? "(b) m=-1" : "(c) m=+1", 0.005, y0 + 0.31) } else { unset ylabel }
        set title ttl(m) font ",8" offset 0, -0.6
        eval "set cbrange " . cbr(m)
        set colorbox user origin x0 + 0.255, y0 + 0.06 size 0.01, 0.2
        set cbtics font ",6"
        plot map(k) using "abs_alpha":"abs_beta":"a_lo":"a_hi":"b_lo":"b_hi":(val(m)) with boxxy fc palette, \
             (k == 1 ? 1.0 / x : NaN) with lines lc rgb "white" lw 1.5 dt 2, \
             sp(k) using "abs_alpha":"abs_beta" with points pt 7 ps 0.5 lc rgb "white"
    }
}
unset multiplot
