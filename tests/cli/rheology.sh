#!/bin/bash
# vmanalyze rheology on a tiny real shear run (N = 64): the curve from
# /series and from the frames agree; both agree with an independent
# computation of <sigma_xy> from the stored vertices in Python (numpy + h5py:
# the Batchelor stress of Eq. 6 with Lees-Edwards minimum images, plus
# alpha Qxy, averaged over cells), and so does snapshot cols=sigma_xy per
# cell; G0 is numpy's least-squares slope; bad input is exit 2.
# Prints "PASS: name" / "FAIL: name" lines ("SKIP" without numpy / h5py).
set -u
cd "$(dirname "$0")/../.."
BIN=${BIN:-bin}
A="$BIN/vmanalyze"
if [ -z "${PYTHON:-}" ]; then
    if [ -x /usr/bin/python3 ]; then PYTHON=/usr/bin/python3; else PYTHON=$(command -v python3 || echo python3); fi
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
pass() { echo "PASS: rheology.sh:$1"; }
fail() { echo "FAIL: rheology.sh:$1${2:+: $2}"; }

a=-0.7745966692414834   # alpha = beta = -sqrt(0.6)
"$BIN/vmsim" N=64 seed=3 t_end=0 out="$T/rel.h5" quiet=1 &&
"$BIN/vmsim" init="$T/rel.h5" alpha=$a beta=$a P0=-0.5 m=-1 t2_area=0.001 t_end=200 \
    frame_every=50 series_every=10 out="$T/ss.h5" quiet=1 &&
"$BIN/vmsim" init="$T/ss.h5" alpha=$a beta=$a P0=-0.5 m=-1 t2_area=0.001 shear_dgamma=0.02 \
    shear_every=10 t_end=600 frame_every=10 series_every=5 out="$T/sh.h5" quiet=1 ||
    { fail run "vmsim failed"; exit 0; }

"$A" rheology "$T/sh.h5" > "$T/series.tsv" && "$A" rheology "$T/sh.h5" source=frames > "$T/frames.tsv" ||
    { fail curve "vmanalyze rheology failed"; exit 0; }
# 40 increments to strain 0.8, and the unsheared state
n=$(grep -vc '^#' "$T/series.tsv")
[ "$n" -eq 42 ] && pass points || fail points "$((n - 1)) points, want 41"
out=$(paste "$T/series.tsv" "$T/frames.tsv" | awk -F'\t' '/^#/ || $1 == "increment" { next }
    { d = $4 - $12; if (d < 0) d = -d; if (d > m) m = d; if ($2 != $10) bad++ }
    END { if (bad || m > 1e-12) { printf "gamma differs %d, max |dsigma| %g", bad, m; exit 1 } }') &&
    pass series_equals_frames || fail series_equals_frames "$out"

if ! "$PYTHON" -c 'import numpy, h5py' 2>/dev/null; then
    echo "SKIP: rheology.sh:independent: numpy or h5py missing"
else
    "$A" snapshot "$T/sh.h5" frame=20 centroids=1 cols=sigma_xy > "$T/snap.tsv"
    "$A" rheology "$T/sh.h5" summary=1 > "$T/summary.tsv"
    out=$("$PYTHON" - "$T/sh.h5" "$T/series.tsv" "$T/snap.tsv" "$T/summary.tsv" <<'PY'
import sys
import h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
at = {k: float(np.asarray(f.attrs[k]).ravel()[0]) for k in ("Ka", "A0", "Kp", "P0", "alpha")}
fr = f["frames"]
def cell_stress(k):
    """sigma_xy of every live cell of frame k, from the vertices alone"""
    Lx, Ly, gam = fr["box"][k]
    X = fr["vertices"][k]; cv = fr["cell_vertices"][k]; Q = fr["Q"][k]
    def mi(d):   # Lees-Edwards minimum image of a separation
        d = d.copy(); s = np.round(d[1] / Ly); d[0] -= s * gam * Ly; d[1] -= s * Ly
        d[0] -= np.round(d[0] / Lx) * Lx; return d
    polys, per, area = {}, {}, {}
    for c, row in enumerate(cv):
        vs = [v for v in row if v >= 0]
        if not vs: continue
        e = [mi(X[vs[(i + 1) % len(vs)]] - X[vs[i]]) for i in range(len(vs))]
        p = np.cumsum([np.zeros(2)] + e[:-1], axis=0)
        area[c] = 0.5 * sum(p[i][0] * p[(i + 1) % len(p)][1] - p[(i + 1) % len(p)][0] * p[i][1] for i in range(len(p)))
        per[c] = sum(np.hypot(*d) for d in e); polys[c] = (vs, e)
    owner = {}
    for c, (vs, e) in polys.items():
        for i in range(len(vs)): owner.setdefault(frozenset((vs[i], vs[(i + 1) % len(vs)])), []).append(c)
    out = {}
    for c, (vs, e) in polys.items():
        A = area[c]; sxy = 0.0
        for i, d in enumerate(e):
            cs = owner[frozenset((vs[i], vs[(i + 1) % len(vs)]))]
            T = at["Kp"] * (sum(per[j] for j in cs) - 2 * at["P0"])  # Eq. 7, both cells
            sxy += T * d[0] * d[1] / np.hypot(*d)
        out[c] = sxy / (2 * A) + at["alpha"] * Q[c][1]   # the pressure term has no xy part
    return out
def table(path):
    rows = [l.rstrip("\n").split("\t") for l in open(path) if not l.startswith("#")]
    h = rows[0]; return [dict(zip(h, map(float, r))) for r in rows[1:]]
curve = table(sys.argv[2]); times = list(fr["time"][:])
worst = 0.0
for pt in curve:
    k = times.index(pt["time"])
    s = cell_stress(k)
    worst = max(worst, abs(np.mean(list(s.values())) - pt["sigma_xy"]))
snap = table(sys.argv[3]); s20 = cell_stress(20)
wcell = max(abs(s20[int(r["cell"])] - r["sigma_xy"]) for r in snap)
g = np.array([p["gamma"] for p in curve]); y = np.array([p["sigma_xy"] for p in curve])
sel = g <= 0.05 + 1e-9
G0 = np.polyfit(g[sel], y[sel], 1)[0]
G0c = table(sys.argv[4])[0]["G0"]
ok = worst < 1e-9 and wcell < 1e-9 and abs(G0 - G0c) < 1e-8 * max(1, abs(G0))
print("mean %.3g cell %.3g G0 %.10g vs %.10g" % (worst, wcell, G0, G0c))
sys.exit(0 if ok else 1)
PY
) && pass independent_stress || fail independent_stress "$out"
fi

# refusals: a run without shear, sampling that misses the increments' ends
"$A" rheology "$T/ss.h5" >/dev/null 2>"$T/e1"; rc=$?
[ $rc -eq 2 ] && grep -q shear_dgamma "$T/e1" && pass not_shear || fail not_shear "rc=$rc $(cat "$T/e1")"
"$BIN/vmsim" init="$T/ss.h5" shear_dgamma=0.02 shear_every=10 t_end=260 series_every=4 \
    out="$T/odd.h5" quiet=1 &&
    { "$A" rheology "$T/odd.h5" >/dev/null 2>"$T/e2"; rc=$?
      [ $rc -eq 2 ] && grep -q series_every "$T/e2" && pass misaligned || fail misaligned "rc=$rc $(cat "$T/e2")"; } ||
    fail misaligned "vmsim failed"
"$A" rheology "$T/sh.h5" source=nowhere >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && pass bad_source || fail bad_source "rc=$rc"
exit 0
