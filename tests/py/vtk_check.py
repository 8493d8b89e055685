"""Check vmanalyze vtk output with VTK's own reader (python3-vtk9).

usage: vtk_check.py DIR BASE SNAPDIR
  DIR/BASE.pvd and the .vtp files it lists, written by vmanalyze vtk;
  SNAPDIR/snap_K.tsv: vmanalyze snapshot frame=K cols=area for each frame K.
Checks, per frame: the .pvd time equals the file's TimeValue; one polygon
per live cell (the snapshot's cells); every polygon's area from its VTK
points (shoelace, computed here) equals the area array and the snapshot's
area; q and cell ids equal the snapshot's; the polygon areas add up to the
box area when no cell is extruded.  Prints PASS/FAIL lines."""
import math
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

d, base, snapdir = sys.argv[1:4]
failed = []


def check(cond, what):
    if not cond:
        failed.append(what)


def snapshot(path):
    """cell -> (q, area) and the box area from a snapshot TSV."""
    cells, header, box = {}, None, None
    for line in open(path):
        if line.startswith("# frame"):
            parts = line.split("box ")[1].split(",")[0].split(" x ")
            box = float(parts[0]) * float(parts[1])
        if line.startswith("#") or not line.strip():
            continue
        f = line.rstrip("\n").split("\t")
        if header is None:
            header = f
            continue
        row = dict(zip(header, f))
        cells[int(row["cell"])] = (float(row["q"]), float(row["area"]))
    return cells, box


tree = ET.parse(os.path.join(d, base + ".pvd"))
sets = tree.getroot().find("Collection").findall("DataSet")
check(len(sets) > 0, "the .pvd lists no file")
for ds in sets:
    fname = ds.get("file")
    k = int(fname.rsplit("_", 1)[1].split(".")[0])
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(d, fname))
    r.Update()
    p = r.GetOutput()
    t = p.GetFieldData().GetArray("TimeValue").GetValue(0)
    check(abs(t - float(ds.get("timestep"))) <= 1e-12 * max(1, abs(t)), f"{fname}: time")
    ref, box = snapshot(os.path.join(snapdir, f"snap_{k}.tsv"))
    n = p.GetNumberOfCells()
    check(n == len(ref), f"{fname}: {n} polygons, {len(ref)} live cells")
    cd = p.GetCellData()
    ids, q, area = cd.GetArray("cell"), cd.GetArray("q"), cd.GetArray("area")
    check(cd.GetArray("director").GetNumberOfComponents() == 3, f"{fname}: director")
    total = 0.0
    for i in range(n):
        cell = p.GetCell(i)
        pts = [cell.GetPoints().GetPoint(j) for j in range(cell.GetNumberOfPoints())]
        a = 0.0
        for j in range(len(pts)):
            x0, y0, _ = pts[j]
            x1, y1, _ = pts[(j + 1) % len(pts)]
            a += x0 * y1 - x1 * y0
        a *= 0.5
        total += a
        c = int(ids.GetValue(i))
        if c not in ref:
            check(False, f"{fname}: cell {c} is not live")
            continue
        qr, ar = ref[c]
        check(abs(a - ar) <= 1e-8 * max(1, ar), f"{fname}: cell {c} polygon area {a} vs {ar}")
        check(abs(area.GetValue(i) - ar) <= 1e-8 * max(1, ar), f"{fname}: cell {c} area array")
        check(abs(q.GetValue(i) - qr) <= 1e-8, f"{fname}: cell {c} q {q.GetValue(i)} vs {qr}")
    if n == len(ref) and box is not None and len(ref) == max(ref) + 1:
        check(abs(total - box) <= 1e-8 * box, f"{fname}: areas sum to {total}, box {box}")
    print(f"  {fname}: {n} polygons, t = {t:g}")

if failed:
    for f in failed[:10]:
        print("  " + f)
    print(f"FAIL: vtk_paraview_reader_{base}")
else:
    print(f"PASS: vtk_paraview_reader_{base}")
