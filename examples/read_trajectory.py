#!/usr/bin/env python3
"""Read one frame of a vmsim trajectory with numpy and h5py alone.

    python3 examples/read_trajectory.py RUN.h5 [frame=K] [svg=OUT.svg] [tsv=OUT.tsv]

Loads frame K (default -1, the last), rebuilds every cell as a whole
polygon across the periodic and Lees-Edwards boundaries, computes its area,
centroid and q_J = sqrt(2 (Qxx^2 + Qxy^2)), prints a summary, and writes

  OUT.svg   the cells coloured by q_J, with the director of each cell as a
            stick of length proportional to q_J (any browser shows it);
  OUT.tsv   one row per live cell: cell, cx, cy, area, q, theta.

The file layout is docs/FORMAT.md; every dataset also describes itself:
    f["frames/box"].attrs["columns"]  ->  ['Lx', 'Ly', 'gamma']
This script is meant to be read and copied: each step is one function.
"""
import math
import sys

import h5py
import numpy as np

KNOWN_MAJOR = 1  # the trajectory format this script understands (1.x)


def open_run(path):
    f = h5py.File(path, "r")
    major = int(f.attrs.get("format", 1))
    if major > KNOWN_MAJOR:
        sys.exit(f"{path}: trajectory format {major} is newer than this script reads "
                 f"({KNOWN_MAJOR}.x)")
    return f


def load_frame(f, k):
    """Box (Lx, Ly, gamma), wrapped vertices [V,2], cell lists [N,K] (-1
    padded, any K), Q [N,2] and the time of frame k."""
    fr = f["frames"]
    Lx, Ly, gamma = fr["box"][k]
    return (Lx, Ly, gamma), fr["vertices"][k], fr["cell_vertices"][k], fr["Q"][k], fr["time"][k]


def min_image(d, box):
    """Minimum image of displacements d [...,2] in a Lees-Edwards box: a
    step across the top edge (dy -> dy - Ly) shifts x by -gamma*Ly."""
    Lx, Ly, gamma = box
    d = np.array(d, dtype=float)
    shift = gamma * Ly - Lx * math.floor(gamma * Ly / Lx + 0.5)  # in [-Lx/2, Lx/2)
    up = d[..., 1] > 0.5 * Ly
    down = d[..., 1] < -0.5 * Ly
    d[..., 1] -= Ly * up - Ly * down
    d[..., 0] -= shift * up - shift * down
    d[..., 0] -= Lx * np.round(d[..., 0] / Lx)
    return d


def wrap(p, box):
    """A point into [0,Lx) x [0,Ly), crossing y with the Lees-Edwards shift."""
    Lx, Ly, gamma = box
    x, y = p
    n = math.floor(y / Ly)
    y -= n * Ly
    x -= n * gamma * Ly
    return np.array([x % Lx, y])


def polygon(verts, row, box):
    """The cell's vertices as one whole polygon: each vertex placed at the
    minimum image of its edge from the previous one, then the polygon moved
    so that its centroid lies in the box.  None for an extruded cell."""
    ids = row[row >= 0]
    if len(ids) == 0:
        return None
    p = verts[ids]
    steps = min_image(np.diff(p, axis=0), box)
    poly = np.vstack([p[0], p[0] + np.cumsum(steps, axis=0)])
    c = centroid(poly)
    return poly + (wrap(c, box) - c)


def area(poly):
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)


def centroid(poly):
    x, y = poly[:, 0], poly[:, 1]
    cross = x * np.roll(y, -1) - np.roll(x, -1) * y
    a = 0.5 * np.sum(cross)
    return np.array([np.sum((x + np.roll(x, -1)) * cross), np.sum((y + np.roll(y, -1)) * cross)]) / (6 * a)


def colour(t):
    """A viridis-like colour for t in [0, 1] (the figures' palette)."""
    stops = ["#440154", "#414487", "#2A788E", "#22A884", "#7AD151", "#FDE725"]
    rgb = [tuple(int(s[i:i + 2], 16) for i in (1, 3, 5)) for s in stops]
    t = min(max(t, 0.0), 1.0) * (len(rgb) - 1)
    i = min(int(t), len(rgb) - 2)
    u = t - i
    return "#%02x%02x%02x" % tuple(round((1 - u) * a + u * b) for a, b in zip(rgb[i], rgb[i + 1]))


def write_svg(path, cells, box, t, qmax):
    Lx, Ly, _ = box
    s = 600.0 / max(Lx, Ly)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{Lx * s + 20:.0f}" '
           f'height="{Ly * s + 40:.0f}" viewBox="-10 -30 {Lx * s + 20:.1f} {Ly * s + 40:.1f}">',
           f'<text x="0" y="-10" font-family="sans-serif" font-size="14">t = {t:g}, '
           f'cells coloured by q_J (0 to {qmax:.3g}), sticks: directors</text>',
           f'<rect x="0" y="0" width="{Lx * s:.1f}" height="{Ly * s:.1f}" fill="none" stroke="#999"/>']
    for c in cells:
        pts = " ".join(f"{x * s:.2f},{(Ly - y) * s:.2f}" for x, y in c["poly"])
        out.append(f'<polygon points="{pts}" fill="{colour(c["q"] / qmax)}" stroke="#202020" '
                   f'stroke-width="0.5"/>')
    for c in cells:
        half = 0.45 * c["q"] / qmax
        dx, dy = half * math.cos(c["theta"]), half * math.sin(c["theta"])
        (x, y) = c["centroid"]
        out.append(f'<line x1="{(x - dx) * s:.2f}" y1="{(Ly - y + dy) * s:.2f}" '
                   f'x2="{(x + dx) * s:.2f}" y2="{(Ly - y - dy) * s:.2f}" stroke="white" '
                   f'stroke-width="1.5"/>')
    out.append("</svg>")
    with open(path, "w") as o:
        o.write("\n".join(out) + "\n")


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) >= 2 else 2
    opts = dict(a.split("=", 1) for a in argv[2:])
    f = open_run(argv[1])
    k = int(opts.get("frame", -1))
    box, verts, lists, Q, t = load_frame(f, k)
    cells = []
    for c, row in enumerate(lists):
        poly = polygon(verts, row, box)
        if poly is None:
            continue  # extruded by a T2: keeps its index, has no polygon
        qxx, qxy = Q[c]
        cells.append({"cell": c, "poly": poly, "area": area(poly), "centroid": wrap(centroid(poly), box),
                      "q": math.sqrt(2 * (qxx * qxx + qxy * qxy)),
                      "theta": 0.5 * math.atan2(qxy, qxx)})
    q = np.array([c["q"] for c in cells])
    a = np.array([c["area"] for c in cells])
    print(f"{argv[1]}: frame {k}, t = {t:g}, box {box[0]:g} x {box[1]:g}, gamma {box[2]:g}; "
          f"{len(cells)} live cells of {len(lists)}; <q_J> = {q.mean():.4g}; "
          f"areas {a.min():.4g}..{a.max():.4g}, sum {a.sum():.6g} (box {box[0] * box[1]:.6g})")
    if "tsv" in opts:
        with open(opts["tsv"], "w") as o:
            o.write("cell\tcx\tcy\tarea\tq\ttheta\n")
            for c in cells:
                o.write("%d\t%.10g\t%.10g\t%.10g\t%.10g\t%.10g\n" % (c["cell"], *c["centroid"], c["area"],
                                                                  c["q"], c["theta"]))
    if "svg" in opts:
        write_svg(opts["svg"], cells, box, t, max(q.max(), 1e-12))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
