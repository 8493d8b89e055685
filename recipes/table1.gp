# recipes/table1.gp - Table I as a chart (recipes/fig6.mk): at each state's
# representative point, <T>, <|dev sigma_el|> / dev_ref and l_v, at dt = 0.02
# (filled) and 0.01 (open), with the thresholds that make "finite" and
# "vanishing" (dotted).  The table itself: data/table1/table1.tsv and the report.
#   gnuplot -e "fmt='png'; out='table1.png'; datadir='data/fig6'; v_min = 5e-4; q_min = 0.2; T_min = 0.01; dev_frac = 0.5; kT1_min = 1e-5" recipes/table1.gp
fig_w = 17.0
fig_h = 7.0
load 'recipes/style.gp'
if (!exists("v_min") || !exists("q_min") || !exists("T_min") || !exists("dev_frac") || !exists("kT1_min")) {
    exit error "table1.gp: give v_min, q_min, T_min, dev_frac, kT1_min (recipes/common.mk passes those of src/analysis/thresholds.h)"
}
t1 = datadir . '/../table1/table1.tsv'
sname(k) = k == 1 ? "iso. solid" : k == 2 ? "soft solid" : k == 3 ? "plastic solid" : k == 4 ? "liquid" : "gas"
# row r of the table: state (r + 1) / 2, dt 0.02 for odd r
xpos(r) = int((r + 1) / 2) + (int(r) % 2 ? -0.18 : 0.18)
floor = 1e-6
fl(x) = x > floor ? x : floor
set xtics ("iso. solid" 1, "soft solid" 2, "plastic solid" 3, "liquid" 4, "gas" 5) font ",6" rotate by -35
set xrange [0.4:5.6]
set style fill solid 0.8 border lc rgb c_black
set boxwidth 0.32
set multiplot layout 1, 3
set logscale y
set yrange [floor:2]
set format y "10^{%T}"
set title sprintf("⟨T⟩\n(finite: ≥ %g)", T_min) font ",8"
plot t1 using (xpos($0 + 1)):(fl(column("T"))):(int($0) % 2 ? 0xFFFFFF : 0x0072B2) with boxes lc rgb variable, \
     T_min with lines ls 9
set title sprintf("⟨|dev σ_{el}|⟩ / dev_{ref}\n(finite: ≥ %g)", dev_frac) font ",8"
plot t1 using (xpos($0 + 1)):(fl(column("dev_ratio"))):(int($0) % 2 ? 0xFFFFFF : 0xD55E00) with boxes lc rgb variable, \
     dev_frac with lines ls 9
unset logscale y
set format y "%g"
set yrange [0:*]
set title sprintf("l_v where it flows\n(⟨v⟩ ≥ %g)", v_min) font ",8"
set key top left font ",6"
plot t1 using (xpos($0 + 1)):(column("l_v")):(int($0) % 2 ? 0xFFFFFF : 0x009E73) with boxes lc rgb variable, \
     NaN with boxes lc rgb 0x009E73 title "dt = 0.02", NaN with boxes lc rgb 0xFFFFFF title "dt = 0.01"
unset multiplot
