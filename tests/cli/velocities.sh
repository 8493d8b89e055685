#!/bin/bash
# Saved cell velocities (trajectory format 1.2) from the outside: vmsim
# writes dR_J/dt of every cell's centroid at each frame's state
# (/frames/velocity), which agrees with the finite difference of the
# centroids over one step of a tiny run to O(dt), and the mean of that and
# the next step's (/frames/velocity_2step; the last frame: the step before);
# vmanalyze velocity, corr, field, snapshot and summary use the two-step
# means when present (and say so), fall back to frame differences on a file
# without them (an older format), and refuse velocities=2step there; <v> and
# C_v(R) from the saved velocities equal an independent numpy computation
# from the file.
# Prints "PASS: name" / "FAIL: name" lines.  Environment: BIN (default bin),
# PYTHON (default /usr/bin/python3 when present).
set -u
BIN=${BIN:-bin}
S="$BIN/vmsim"
A="$BIN/vmanalyze"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
if [ -z "${PYTHON:-}" ]; then
    if [ -x /usr/bin/python3 ]; then PYTHON=/usr/bin/python3; else PYTHON=$(command -v python3 || echo python3); fi
fi

pass() { echo "PASS: velocities.sh:$1"; }
fail() { echo "FAIL: velocities.sh:$1${2:+: $2}"; }
skip() { echo "SKIP: velocities.sh:$1: $2"; }

# an active tissue with nematic order (so that cells move), N = 30
$S N=30 seed=3 alpha=-1.55 beta=-1.55 t_end=40 frame_every=20 quiet=1 out="$T/pre.h5" ||
    { fail setup "vmsim"; exit 0; }

# ---- one step: the saved velocity against (R(t + dt) - R(t)) / dt -----
# The largest difference over the cells, for a step dt continued from pre.h5.
fd_diff() { # dt -> "maxdiff maxspeed"
    $S init="$T/pre.h5" dt="$1" t_end="$(awk -v d="$1" 'BEGIN { printf "%.10g", 40 + 2 * d }')" \
        frame_every="$1" quiet=1 out="$T/one.h5" || return 1
    "$A" snapshot "$T/one.h5" frame=0 centroids=1 cols=vx,vy velocities=state >"$T/s" &&
    "$A" snapshot "$T/one.h5" frame=0 centroids=1 cols=vx,vy velocities=frames >"$T/f" || return 1
    paste <(grep -v '^#' "$T/s") <(grep -v '^#' "$T/f") | awk 'NR > 1 {
        d = sqrt(($6 - $13)^2 + ($7 - $14)^2); s = sqrt($6^2 + $7^2)
        if (d > md) md = d; if (s > ms) ms = s } END { printf "%.6g %.6g\n", md, ms }'
}
if a=$(fd_diff 0.0005) && b=$(fd_diff 0.00025); then
    # first order: the difference is O(dt) (halves with dt) and small
    if awk -v a="$a" -v b="$b" 'BEGIN { split(a, x, " "); split(b, y, " ")
            r = x[1] / y[1]; exit !(x[2] > 1e-2 && x[1] < 1e-3 * x[2] && r > 1.8 && r < 2.2) }'; then
        pass one_step_finite_difference
    else fail one_step_finite_difference "dt 5e-4: $a, dt 2.5e-4: $b (max diff, max speed)"; fi
else fail one_step_finite_difference "vmsim or snapshot failed"; fi

# ---- the two-step mean: frame 0 against (R(2 dt) - R(0)) / (2 dt) from the
# frame differences of frames 0 and 1, the last frame exactly the mean of
# the states of the last two frames --------------------------------------
$S init="$T/pre.h5" dt=0.0005 t_end=40.0015 frame_every=0.0005 quiet=1 out="$T/two.h5" &&
for spec in "0 2step" "0 frames" "1 frames" "-1 2step" "-1 state" "-2 state"; do
    set -- $spec
    "$A" snapshot "$T/two.h5" frame=$1 centroids=1 cols=vx,vy velocities=$2 | grep -v '^#' >"$T/sn.$1.$2" || exit 1
done || fail two_step "snapshots failed"
paste "$T/sn.0.2step" "$T/sn.0.frames" "$T/sn.1.frames" | awk 'NR > 1 {
    mx = ($13 + $20) / 2; my = ($14 + $21) / 2; d = sqrt(($6 - mx)^2 + ($7 - my)^2)
    if (d > md) md = d; s = sqrt($6^2 + $7^2); if (s > ms) ms = s }
    END { exit !(ms > 1e-2 && md < 1e-3 * ms) }' && pass two_step_mean ||
    fail two_step_mean "frame 0's velocity_2step is not (R(2dt) - R(0)) / 2dt"
paste "$T/sn.-1.2step" "$T/sn.-1.state" "$T/sn.-2.state" | awk 'NR > 1 {
    d = ($6 - ($13 + $20) / 2)^2 + ($7 - ($14 + $21) / 2)^2; if (d > md) md = d }  # %.10g: 1e-9 apart
    END { exit !(md < 1e-18) }' && pass two_step_last_frame ||
    fail two_step_last_frame "the last frame's velocity_2step is not the mean of the last two states"

# ---- which velocities the commands use ---------------------------------
$S init="$T/pre.h5" t_end=100 frame_every=10 quiet=1 out="$T/run.h5" || { fail setup "run"; exit 0; }
ok=1
for c in "corr" "field" "velocity"; do
    "$A" $c "$T/run.h5" >"$T/o" 2>"$T/e" && grep -q '^# velocities: saved, two-step' "$T/o" || { ok=0; echo "  $c: $(head -c 300 "$T/e")"; }
    "$A" $c "$T/run.h5" velocities=frames >"$T/o" 2>/dev/null && grep -q '^# velocities: frame differences' "$T/o" || { ok=0; echo "  $c velocities=frames"; }
done
[ $ok = 1 ] && pass commands_say_which || fail commands_say_which

# <v> with saved velocities is the instantaneous speed (tau = 0), the same
# in summary and velocity; a frame-difference <v> over 10 time units is not it
"$A" velocity "$T/run.h5" from=50 >"$T/v" && "$A" summary "$T/run.h5" from=50 tau=10 >"$T/sum" &&
    "$A" velocity "$T/run.h5" from=50 velocities=frames >"$T/vf" || fail summary_v "commands failed"
vcol() { awk -F'\t' -v c="$2" '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i == c) k = i; h = 1; next } { print $k; exit }' "$1"; }
if [ "$(vcol "$T/v" v)" = "$(vcol "$T/sum" v)" ] && [ "$(vcol "$T/sum" tau)" = 0 ] &&
   [ "$(vcol "$T/v" v)" != "$(vcol "$T/vf" v)" ]; then pass summary_v_saved
else fail summary_v_saved "velocity $(vcol "$T/v" v), summary $(vcol "$T/sum" v) tau $(vcol "$T/sum" tau), frames $(vcol "$T/vf" v)"; fi

# ---- a file without velocities (format <= 1.1) -------------------------
"$A" synth "$T/old.h5" N=30 frames=3 vx=0.01 >/dev/null 2>&1 || fail setup "synth"
"$A" corr "$T/old.h5" >"$T/o" && grep -q '^# velocities: frame differences' "$T/o" &&
    pass old_file_frame_differences || fail old_file_frame_differences
"$A" corr "$T/old.h5" velocities=2step >"$T/o" 2>"$T/e"; rc=$?
[ $rc = 2 ] && [ ! -s "$T/o" ] && grep -q 'velocities:' "$T/e" && pass saved_refused_without ||
    fail saved_refused_without "exit $rc: $(cat "$T/e")"
"$A" corr "$T/run.h5" velocities=sometimes >/dev/null 2>"$T/e"; rc=$?
[ $rc = 2 ] && grep -q 'velocities:' "$T/e" && pass bad_source_refused || fail bad_source_refused "exit $rc"

# ---- independent route: numpy from the file itself -----------------------
if "$PYTHON" -c 'import h5py, numpy' 2>/dev/null; then
    # the run without its velocities reads as an older file: frame differences
    cp "$T/run.h5" "$T/strip.h5"
    "$PYTHON" -c 'import h5py, sys; f = h5py.File(sys.argv[1], "r+"); del f["frames/velocity"]; del f["frames/velocity_2step"]' "$T/strip.h5"
    "$A" corr "$T/strip.h5" | grep -v '^# vmanalyze\|^# input' >"$T/c1"
    "$A" corr "$T/run.h5" velocities=frames | grep -v '^# vmanalyze\|^# input' >"$T/c2"
    cmp -s "$T/c1" "$T/c2" && pass stripped_file_is_old_file || fail stripped_file_is_old_file
    "$A" velocity "$T/run.h5" series=1 >"$T/vs" && "$A" corr "$T/run.h5" from=50 >"$T/cr" || fail numpy "commands failed"
    if out=$("$PYTHON" - "$T/run.h5" "$T/vs" "$T/cr" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
V = f["frames/velocity_2step"][...]      # [F, N, 2]
t = f["frames/time"][...]
speed = np.sqrt((V ** 2).sum(axis=2)).mean(axis=1)
rows = [l.split("\t") for l in open(sys.argv[2]) if not l.startswith("#")]
h = rows[0]; got = np.array([float(r[h.index("v")]) for r in rows[1:]])
assert len(got) == len(t), ("series rows", len(got), len(t))
assert np.allclose(got, speed, rtol=1e-9, atol=0), ("<v>(t)", got, speed)
# C_v(R), bins (R - 1, R], per frame normalised by <v.v>, then the frame mean
box = f["frames/box"][...]; cv = f["frames/cell_vertices"]; X = f["frames/vertices"]
def centroids(k):
    Lx, Ly, g = box[k]; xs = X[k]; out = []
    for row in cv[k]:
        l = [i for i in row if i >= 0]
        p = xs[l] - xs[l[0]]
        p = p - np.round(p / [Lx, Ly]) * [Lx, Ly]          # gamma = 0 here
        q = np.roll(p, -1, axis=0); cr = p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]
        c = xs[l[0]] + ((p + q) * cr[:, None]).sum(axis=0) / (3 * cr.sum())
        out.append(c % [Lx, Ly])
    return np.array(out)
ks = [k for k in range(len(t)) if t[k] >= 50 - 1e-9]
nb = int(np.floor(0.5 * min(box[0][0], box[0][1]) + 1e-9))
acc = np.zeros(nb)
for k in ks:
    Lx, Ly, g = box[k]; c = centroids(k); v = V[k]
    d = c[:, None, :] - c[None, :, :]; d -= np.round(d / [Lx, Ly]) * [Lx, Ly]
    r = np.sqrt((d ** 2).sum(axis=2)); i, j = np.triu_indices(len(c), 1)
    b = np.ceil(r[i, j]) - 1; dot = (v[i] * v[j]).sum(axis=1); norm = (v * v).sum(axis=1).mean()
    acc += np.array([dot[b == m].mean() / norm for m in range(nb)])
want = acc / len(ks)
rows = [l.split("\t") for l in open(sys.argv[3]) if not l.startswith("#")]
h = rows[0]; got = np.array([float(r[h.index("C_v")]) for r in rows[1:]])
assert np.allclose(got, want, rtol=1e-8, atol=1e-12), ("C_v", got, want)
PY
    ); then pass numpy_v_and_Cv; else fail numpy_v_and_Cv "$out"; fi
else
    skip numpy_v_and_Cv "python3-h5py is not installed"
fi
# ---- a live cell extruded in the step after a frame has no two-step mean
# (vmsim stores NaN): the analysis takes its one-step (state) velocity, and
# a cell with no finite velocity at all is still refused ------------------
if "$PYTHON" -c 'import h5py' 2>/dev/null; then
    cp "$T/pre.h5" "$T/nan.h5"
    # poison DATASET: cell 5 of frame 1 of /frames/DATASET in nan.h5 becomes NaN
    poison() {
        "$PYTHON" - "$T/nan.h5" "frames/$1" <<'PYEOF'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r+")
d = f[sys.argv[2]]
a = d[1]; a[5] = np.nan; d[1] = a
f.close()
PYEOF
    }
    poison velocity_2step
    "$A" snapshot "$T/nan.h5" frame=1 centroids=1 cols=vx,vy velocities=2step 2>"$T/e" | grep -v '^#' >"$T/nan.s" &&
    "$A" snapshot "$T/pre.h5" frame=1 centroids=1 cols=vx,vy velocities=state | grep -v '^#' >"$T/st.s" &&
    "$A" snapshot "$T/pre.h5" frame=1 centroids=1 cols=vx,vy velocities=2step | grep -v '^#' >"$T/two.s"
    if [ -s "$T/nan.s" ] && paste "$T/nan.s" "$T/st.s" "$T/two.s" | awk 'NR > 1 { c = $1
            if (c == 5) { if ($6 != $13 || $7 != $14) bad++ } else if ($6 != $20 || $7 != $21) bad++ }
            END { exit bad > 0 }'; then pass nan_two_step_takes_state
    else fail nan_two_step_takes_state "$(cat "$T/e")"; fi
    poison velocity
    if "$A" snapshot "$T/nan.h5" frame=1 cols=vx,vy velocities=2step >/dev/null 2>"$T/e"; then
        fail nan_both_refused "exit 0"
    else grep -q 'cell 5 is not finite' "$T/e" && pass nan_both_refused || fail nan_both_refused "$(cat "$T/e")"; fi
else
    skip nan_two_step_takes_state "python3-h5py is not installed"
fi
# ---- a run of no steps (how a relaxed tissue is made: t_end=0): its one
# frame has no step before or after, so its two-step velocity is its own
# velocity (it once read memory that nothing had written) ----------------
if $S N=30 seed=3 t_end=0 quiet=1 out="$T/zero.h5" &&
    "$A" snapshot "$T/zero.h5" frame=0 centroids=1 cols=vx,vy velocities=2step | grep -v '^#' >"$T/z.two" &&
    "$A" snapshot "$T/zero.h5" frame=0 centroids=1 cols=vx,vy velocities=state | grep -v '^#' >"$T/z.state" &&
    [ -s "$T/z.two" ] && cmp -s "$T/z.two" "$T/z.state"; then
    pass zero_steps_two_step_is_state
else fail zero_steps_two_step_is_state "$(diff "$T/z.two" "$T/z.state" 2>&1 | head -3)"; fi
exit 0
