# recipes/figS6.awk - the geometry of the Fig. S6 sketches (recipes/figS6.mk):
# a tissue's nematic texture under (a) periodic and (b) free boundaries.
#
#   awk -v part=periodic -v gamma=0.35 -f recipes/figS6.awk
#
# A unit box of material lines x = x0 (x0 = 0.1 ... 0.9), deformed by a shear
# displacement u_x(y):
#   periodic: u_x = gamma * w(y), w a triangle wave of period 1 and zero mean
#             (slope +1 for y < 1/4 and y > 3/4, -1 between), because with
#             periodic boundaries the mean strain must vanish: two shear
#             bands of opposite strain +-gamma, meeting at y = 1/4 and 3/4;
#   free:     u_x = gamma * (y - 1/2), one uniform shear.
# The director of each band is the stretch axis of its simple shear
# F = [[1, s], [0, 1]], s = +-gamma: the major axis of B = F F^T =
# [[1 + s^2, s], [s, 1]], at angle phi = atan2(2 s, s^2) / 2 from the x axis
# (+-45 degrees as s -> 0), so the two periodic bands have mirror directors.  The sketch marks where they meet
# the two pairs of +-1/2 defects that the paper's text puts there (their
# positions along the interfaces are schematic).
# Output columns: kind x1 y1 x2 y2 (kind: box, line, director, plus, minus;
# a point has x2 = x1, y2 = y1), a blank line after each polyline.
function w(y) { return y < 0.25 ? y : (y < 0.75 ? 0.5 - y : y - 1) }
function u(y) { return part == "periodic" ? gamma * w(y) : gamma * (y - 0.5) }
function slope(y) { return part == "periodic" ? (y < 0.25 || y >= 0.75 ? gamma : -gamma) : gamma }
function seg(k, a, b, c, d) { printf "%s\t%.6g\t%.6g\t%.6g\t%.6g\n", k, a, b, c, d }
BEGIN {
    if (part != "periodic" && part != "free") { print "figS6.awk: part periodic or free" > "/dev/stderr"; exit 2 }
    OFS = "\t"; print "kind", "x1", "y1", "x2", "y2"
    # the box: its left and right edges are material lines too
    nb = split(part == "periodic" ? "0 0.25 0.75 1" : "0 1", Y, " ")
    for (side = 0; side <= 1; side++) {
        for (i = 1; i < nb; i++) seg("box", side + u(Y[i]), Y[i], side + u(Y[i + 1]), Y[i + 1])
        print ""
    }
    seg("box", u(0), 0, 1 + u(0), 0); seg("box", u(1), 1, 1 + u(1), 1); print ""
    for (x0 = 0.1; x0 < 0.95; x0 += 0.1) {
        for (i = 1; i < nb; i++) seg("line", x0 + u(Y[i]), Y[i], x0 + u(Y[i + 1]), Y[i + 1])
        print ""
    }
    # the director on a lattice, half-length h, at the deformed positions
    h = 0.035
    for (y = 0.0625; y < 1; y += 0.125) for (x0 = 0.05; x0 < 1; x0 += 0.1) {
        s = slope(y); phi = atan2(2 * s, s * s) / 2; x = x0 + u(y)
        seg("director", x - h * cos(phi), y - h * sin(phi), x + h * cos(phi), y + h * sin(phi))
    }
    print ""
    if (part == "periodic") {
        seg("plus", 0.25 + u(0.25), 0.25, 0.25 + u(0.25), 0.25); seg("minus", 0.75 + u(0.25), 0.25, 0.75 + u(0.25), 0.25)
        seg("minus", 0.25 + u(0.75), 0.75, 0.25 + u(0.75), 0.75); seg("plus", 0.75 + u(0.75), 0.75, 0.75 + u(0.75), 0.75)
    }
}
