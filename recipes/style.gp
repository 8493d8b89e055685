# recipes/style.gp - the one look of every figure: terminal, fonts, sizes,
# colours, line styles, palette.  A figure script sets
#
#   fig_w, fig_h   size in cm (defaults: one column of the paper, 8.6 x 6.5)
#
# and then `load 'recipes/style.gp'`.  The recipe (recipes/common.mk, vm_plot)
# passes on the command line
#
#   fmt      'pdf' (pdfcairo, vector) or 'png' (pngcairo, png_dpi pixels per inch)
#   out      the output file
#   datadir  where the figure's TSVs are
#
# Colours are Okabe-Ito (safe for colour-blind readers); the observables keep
# one colour in every figure, as in the paper: q green, s orange, <v> blue,
# k_T1 purple.  Maps use a viridis-like palette.

if (!exists("fmt")) fmt = "pdf"
if (!exists("out")) out = "plot." . fmt
if (!exists("datadir")) datadir = "data"
if (!exists("fig_w")) fig_w = 8.6
if (!exists("fig_h")) fig_h = 6.5

font_name = "DejaVu Sans"
font_size = 8
png_dpi = 200
cm_per_inch = 2.54

if (fmt eq "pdf") {
    # pdfcairo's default fontscale is 0.5; ask for the true point size
    set terminal pdfcairo enhanced color font sprintf("%s,%g", font_name, font_size) \
        size fig_w cm, fig_h cm fontscale 1.0 linewidth 1.5 rounded dashlength 1.5
} else {
    if (fmt eq "png") {
        # pngcairo draws a point of font, and a line of width 1, one pixel
        # wide; pdfcairo (at fontscale 1) one point: scale both to png_dpi
        png_scale = png_dpi / 72.0
        set terminal pngcairo enhanced color font sprintf("%s,%g", font_name, font_size) \
            size int(fig_w / cm_per_inch * png_dpi), int(fig_h / cm_per_inch * png_dpi) \
            fontscale png_scale linewidth 1.5 * png_scale rounded dashlength 1.5
    } else {
        exit error sprintf("style.gp: fmt must be 'pdf' or 'png', not '%s'", fmt)
    }
}
set output out

# Okabe-Ito colours, by name and by role
c_black = "#000000"; c_orange = "#E69F00"; c_sky = "#56B4E9"; c_green = "#009E73"
c_yellow = "#F0E442"; c_blue = "#0072B2"; c_red = "#D55E00"; c_purple = "#CC79A7"
c_grey = "#999999"
c_q = c_green; c_s = c_orange; c_v = c_blue; c_kT1 = c_purple

# line styles 1-4: the observables (points: circle, square, circle, square)
set style line 1 lc rgb c_q   lw 1.2 pt 7 ps 0.6
set style line 2 lc rgb c_s   lw 1.2 pt 5 ps 0.6
set style line 3 lc rgb c_v   lw 1.2 pt 7 ps 0.6
set style line 4 lc rgb c_kT1 lw 1.2 pt 5 ps 0.6
# 5-8: further series (several activities, sizes, ...)
set style line 5 lc rgb c_red    lw 1.2 pt 9 ps 0.6
set style line 6 lc rgb c_sky    lw 1.2 pt 11 ps 0.6
set style line 7 lc rgb c_black  lw 1.2 pt 13 ps 0.6
set style line 8 lc rgb c_yellow lw 1.2 pt 15 ps 0.6
# 9: guides (thresholds, unstable branches), 10: schematic outlines
set style line 9  lc rgb c_grey  lw 0.8 dt 2
set style line 10 lc rgb c_black lw 0.8

# viridis-like palette for maps
set palette defined (0 "#440154", 1 "#414487", 2 "#2A788E", 3 "#22A884", 4 "#7AD151", 5 "#FDE725")

set border lw 0.8
set tics nomirror out scale 0.6
set mxtics 2
set mytics 2
set key noautotitle
set key top left Left reverse samplen 2 spacing 1.1 nobox
set datafile separator "\t"
set datafile commentschars "#"
set datafile columnheaders

# panel label at the top left of the current plot: eval panel("(a)"); or at
# a point of the page (for plots with "set size ratio"): eval panel_at("(a)", 0.01, 0.98)
panel(s) = sprintf("set label 99 '%s' at graph -0.2, graph 1.1 font ',%g' front", s, font_size + 2)
panel_at(s, x, y) = sprintf("set label 99 '%s' at screen %g, screen %g left font ',%g' front", s, x, y, font_size + 2)
