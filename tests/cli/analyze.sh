#!/bin/bash
# bin/vmanalyze from the outside: known answers on synthetic trajectories
# (written by `vmanalyze synth`), output format, and the error contract
# (exit 2, one line on stderr naming the key or dataset, nothing on stdout).
# Prints "PASS: name" / "FAIL: name" lines.  Environment: BIN (default bin).
set -u
BIN=${BIN:-bin}
A="$BIN/vmanalyze"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

pass() { echo "PASS: analyze.sh:$1"; }
fail() { echo "FAIL: analyze.sh:$1${2:+: $2}"; }

# column NAME of the first data row (after '#' lines and the header)
col() { # file name [row]
    awk -F'\t' -v c="$2" -v r="${3:-1}" '
        /^#/ || NF == 0 { next }
        !h { for (i = 1; i <= NF; i++) if ($i == c) k = i; h = 1; next }
        ++n == r { print $k; exit }' "$1"
}
close() { # a b tol
    awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'
}

# An invocation that must fail with status 2, a one-line message on stderr
# containing WORD, and an empty stdout.
bad() { # name word args...
    local name=$1 word=$2; shift 2
    "$A" "$@" >"$T/out" 2>"$T/err"
    local rc=$?
    if [ $rc -ne 2 ]; then fail "$name" "exit $rc, want 2"; return; fi
    if [ -s "$T/out" ]; then fail "$name" "stdout not empty"; return; fi
    if [ "$(wc -l <"$T/err")" -ne 1 ]; then fail "$name" "stderr: $(cat "$T/err")"; return; fi
    if ! grep -qF -- "$word" "$T/err"; then fail "$name" "stderr lacks '$word': $(cat "$T/err")"; return; fi
    pass "$name"
}

if [ ! -x "$A" ]; then fail "vmanalyze built" "$A missing"; exit 0; fi

# ---- help ----
if "$A" --help >"$T/h" 2>&1 && grep -q corr "$T/h"; then pass help; else fail help; fi
for c in obs velocity t1rate corr defects field snapshot synth; do
    if "$A" $c --help >"$T/h" && grep -q '^keys' "$T/h" && grep -q '^columns' "$T/h"; then
        pass "help_$c"
    else fail "help_$c"; fi
done
"$A" obs --help | grep -q 'blocks *10' && pass help_defaults || fail help_defaults

# ---- fixtures ----
"$A" synth "$T/hex.h5" hex_cols=6 hex_rows=4 frames=3 q0=0.3 theta0=0.4 alpha=-1.5 \
    || fail synth_hex
"$A" synth "$T/move.h5" N=400 frames=21 dt=0.5 vx=3.1 vy=-4.3 gamma=0.35 q0=0.4 \
    || fail synth_move
"$A" synth "$T/t1.h5" N=300 frames=6 dt=2 t1_per_frame=5 || fail synth_t1
"$A" synth "$T/def.h5" N=900 frames=2 q=defects q0=0.6 core=4 p1x=9 p1y=14 p2x=21 p2y=16 \
    || fail synth_defects

# ---- obs: hexagonal closed forms ----
"$A" obs "$T/hex.h5" >"$T/o" || fail obs_runs
P=$(col "$T/o" shape_index)
close "$P" 3.7224194364 1e-8 && pass obs_hex_shape_index || fail obs_hex_shape_index "$P"
close "$(col "$T/o" s)" 0 1e-12 && pass obs_hex_s || fail obs_hex_s
# T = Kp (2P - 2P0) = 0.1 (2 * 3.7224194364 + 1)
close "$(col "$T/o" tension)" 0.84448388728 1e-9 && pass obs_hex_tension || fail obs_hex_tension
close "$(col "$T/o" dev_sigma_el)" 0 1e-12 && pass obs_hex_dev || fail obs_hex_dev
# sigma_xy = alpha Qxy = -1.5 * 0.3/sqrt2 sin 0.8
close "$(col "$T/o" sigma_xy)" -0.228268 1e-5 && pass obs_hex_sigma_xy || fail obs_hex_sigma_xy
[ "$(grep -vc '^#' "$T/o")" -eq 4 ] && pass obs_rows || fail obs_rows
grep -v '^#' "$T/o" | head -1 | grep -q '^time	gamma	q	s	shape_index	tension	dev_sigma_el	sigma_xy	energy	t1_count	cells$' \
    && pass obs_header || fail obs_header
"$A" obs "$T/hex.h5" mean=1 >"$T/om" || fail obs_mean_runs
close "$(col "$T/om" q)" 0.3 1e-12 && [ "$(col "$T/om" frames)" = 3 ] && [ "$(col "$T/om" q_se)" = 0 ] \
    && pass obs_mean || fail obs_mean "$(cat "$T/om")"
"$A" obs "$T/hex.h5" from=1 to=2 >"$T/o" && [ "$(grep -vc '^#' "$T/o")" -eq 3 ] \
    && pass obs_window || fail obs_window

# ---- velocity: rigid motion through the Lees-Edwards boundary ----
V=5.3009433122  # |(3.1, -4.3)|
"$A" velocity "$T/move.h5" >"$T/v" && close "$(col "$T/v" v)" $V 1e-8 \
    && pass velocity_exact || fail velocity_exact "$(col "$T/v" v)"
"$A" velocity "$T/move.h5" tau=5 n_t0=4 >"$T/v" && close "$(col "$T/v" v)" $V 1e-8 \
    && [ "$(col "$T/v" n_t0)" = 4 ] && close "$(col "$T/v" tau)" 5 1e-12 \
    && pass velocity_tau || fail velocity_tau "$(cat "$T/v")"
"$A" velocity "$T/move.h5" tau=2 series=1 >"$T/v" && [ "$(grep -vc '^#' "$T/v")" -eq 18 ] \
    && close "$(col "$T/v" v 17)" $V 1e-8 && pass velocity_series || fail velocity_series
bad velocity_tau_not_multiple "tau" velocity "$T/move.h5" tau=0.7
bad velocity_tau_too_long "tau" velocity "$T/move.h5" tau=50

# ---- t1rate ----
"$A" t1rate "$T/t1.h5" >"$T/t" || fail t1rate_runs
# 25 T1s in tau = 10 among 300 cells
[ "$(col "$T/t" N_T1)" = 25 ] && close "$(col "$T/t" k_T1)" 0.008333333333 1e-12 \
    && [ "$(col "$T/t" new_contacts)" = 25 ] && pass t1rate_known || fail t1rate_known "$(cat "$T/t")"
"$A" t1rate "$T/t1.h5" series=1 from=2 >"$T/t" && [ "$(grep -vc '^#' "$T/t")" -eq 5 ] \
    && [ "$(col "$T/t" N_T1 4)" = 5 ] && pass t1rate_series || fail t1rate_series
bad t1rate_one_frame "from" t1rate "$T/t1.h5" from=4 to=4

# ---- corr ----
"$A" corr "$T/move.h5" >"$T/c" || fail corr_runs
awk -F'\t' '/^#/||/^R/{next} { if ($2 - 1 > 1e-9 || 1 - $2 > 1e-9 || $3 - 1 > 1e-9 || 1 - $3 > 1e-9) bad = 1; n++ }
    END { exit bad || n != 10 }' "$T/c" && pass corr_rigid_uniform || fail corr_rigid_uniform
"$A" corr "$T/move.h5" summary=1 >"$T/c" && close "$(col "$T/c" Cv_mean)" 1 1e-9 \
    && [ "$(col "$T/c" l_v)" = nan ] && close "$(col "$T/c" v)" $V 1e-8 \
    && pass corr_summary || fail corr_summary "$(cat "$T/c")"
"$A" corr "$T/hex.h5" summary=1 >"$T/c" && [ "$(col "$T/c" Cv_mean)" = 0 ] \
    && pass corr_still_tissue || fail corr_still_tissue "$(cat "$T/c")"
"$A" corr "$T/move.h5" rmax=5 dr=0.5 every=5 >"$T/c" && [ "$(grep -vc '^#' "$T/c")" -eq 11 ] \
    && grep -q 'averaged over 5 frames' "$T/c" && pass corr_keys || fail corr_keys
bad corr_rmax "rmax" corr "$T/move.h5" rmax=15
# threads: the same output (after the command line) bit for bit
"$A" synth "$T/rnd.h5" N=900 frames=3 q=random gamma=0.2 t1_per_frame=20 || fail synth_rnd
"$A" corr "$T/rnd.h5" threads=1 | tail -n +2 >"$T/c1" && "$A" corr "$T/rnd.h5" threads=2 \
    | tail -n +2 >"$T/c2" && "$A" corr "$T/rnd.h5" threads=0 rmax=6 | tail -n +2 >"$T/c3" \
    && "$A" corr "$T/rnd.h5" threads=3 rmax=6 | tail -n +2 >"$T/c4" && cmp -s "$T/c1" "$T/c2" \
    && cmp -s "$T/c3" "$T/c4" && [ "$(grep -vc '^#' "$T/c1")" -eq 16 ] \
    && pass corr_threads_identical || fail corr_threads_identical
bad corr_threads "threads" corr "$T/move.h5" threads=-1

# ---- defects ----
"$A" defects "$T/def.h5" >"$T/d" && [ "$(col "$T/d" N_plus)" = 1 ] && [ "$(col "$T/d" N_minus)" = 1 ] \
    && [ "$(col "$T/d" N_dp)" = 1 ] && [ "$(grep -vc '^#' "$T/d")" -eq 3 ] \
    && pass defects_counts || fail defects_counts "$(cat "$T/d")"
"$A" defects "$T/def.h5" list=1 frame=-1 >"$T/d" || fail defects_list_runs
awk -F'\t' '/^#/||/^time/{next} $4 == 0.5 && ($2-9)^2 + ($3-14)^2 < 4 {p++}
    $4 == -0.5 && ($2-21)^2 + ($3-16)^2 < 4 {m++} END {exit !(p == 1 && m == 1 && NR > 0)}' "$T/d" \
    && pass defects_positions || fail defects_positions "$(cat "$T/d")"
"$A" defects "$T/hex.h5" >"$T/d" && [ "$(col "$T/d" N_dp)" = 0 ] && pass defects_none || fail defects_none
bad defects_frame_and_window "frame" defects "$T/def.h5" frame=0 from=0
"$A" defects "$T/def.h5" method=plaquette >"$T/d" && [ "$(col "$T/d" N_plus 2)" = 1 ] \
    && [ "$(col "$T/d" N_minus 2)" = 1 ] && [ "$(col "$T/d" net_charge 2)" = 0 ] \
    && grep -q '^# method plaquette' "$T/d" && pass defects_plaquette || fail defects_plaquette "$(cat "$T/d")"
# random directors: the plaquette charges balance in every frame; net_charge is (N+ - N-)/2
"$A" defects "$T/rnd.h5" method=plaquette >"$T/d" && awk -F'\t' '/^#/||/^time/{next}
    {n++; if ($5 != 0 || $2 != $3 || $2 == 0) bad = 1} END {exit bad || n != 3}' "$T/d" \
    && "$A" defects "$T/rnd.h5" qth=0.6 >"$T/d" && awk -F'\t' '/^#/||/^time/{next}
    {n++; if ($5 != ($2 - $3) / 2) bad = 1} END {exit bad || n != 3}' "$T/d" \
    && pass defects_net_charge || fail defects_net_charge "$(cat "$T/d")"
bad defects_method "method" defects "$T/def.h5" method=neutral

# ---- field ----
"$A" field "$T/move.h5" nx=10 ny=8 >"$T/f" || fail field_runs
awk -F'\t' '/^#/||/^x/{next} NF==0 {blank++; next} {n++; if (($7-3.1)^2 + ($8+4.3)^2 > 1e-16) bad=1;
    if (($5-0.4)^2 > 1e-20) bad=1} END {exit !(n == 80 && blank == 7 && !bad)}' "$T/f" \
    && pass field_grid || fail field_grid
"$A" synth "$T/one.h5" N=50 frames=1 || fail synth_one
"$A" field "$T/one.h5" >"$T/f" && [ "$(col "$T/f" vx)" = nan ] && pass field_one_frame || fail field_one_frame

# ---- edges ----
# hexagons: one length, sqrt(2/(3 sqrt 3)) = 0.6204, 3 edges per cell per frame
"$A" edges "$T/hex.h5" bin=0.01 >"$T/e" && [ "$(col "$T/e" count 63)" = 216 ] \
    && [ "$(col "$T/e" density 63)" = 100 ] && [ "$(grep -vc '^#' "$T/e")" -eq 64 ] \
    && grep -q '^# total_edges 216$' "$T/e" && grep -q '^# below_0.01 0$' "$T/e" \
    && grep -q '^# below_0.03 0$' "$T/e" && awk -F'\t' '/^#/||/^l/{next} {s += $2} END {exit s != 216}' "$T/e" \
    && pass edges_hexagons || fail edges_hexagons "$(cat "$T/e")"
"$A" edges "$T/hex.h5" from=1 to=2 >"$T/e" && grep -q '^# total_edges 144$' "$T/e" \
    && grep -q '2 frames' "$T/e" && pass edges_window || fail edges_window
"$A" edges --help | grep -q 'below_0.03' && pass help_edges || fail help_edges
"$A" synth "$T/t2e.h5" N=300 frames=3 t2=3 || fail synth_t2e
"$A" edges "$T/t2e.h5" from=1 to=1 >"$T/e" && grep -q '^# total_edges 891$' "$T/e" \
    && pass edges_t2 || fail edges_t2 "$(grep total "$T/e")"
bad edges_bin "bin" edges "$T/hex.h5" bin=0
bad edges_unknown_key "bogus" edges "$T/hex.h5" bogus=1
bad edges_from_outside "from:" edges "$T/hex.h5" from=100

# ---- T2 extrusions: 3 of 300 cells extruded between frames 0 and 1 ----
# (t = 0, 2, ..., 10; t2.h5 moves rigidly, t2t1.h5 has 4 T1s per interval)
"$A" synth "$T/t2.h5" N=300 frames=6 dt=2 vx=0.3 vy=-0.4 t2=3 q0=0.4 || fail synth_t2
"$A" synth "$T/t2t1.h5" N=300 frames=6 dt=2 t2=3 t1_per_frame=4 || fail synth_t2t1
ok=1
for c in obs velocity t1rate corr defects field snapshot; do
    "$A" $c "$T/t2.h5" >"$T/t2_$c" 2>"$T/err" || { ok=0; fail "t2_${c}_runs" "$(cat "$T/err")"; }
    grep -v '^#' "$T/t2_$c" | grep -qi 'nan' && { ok=0; fail "t2_${c}_finite"; }
done
[ $ok = 1 ] && pass t2_every_command
# obs: live-cell means (q_J = q0 for every live cell; the extruded have Q = 0)
awk -F'\t' '/^#/||/^time/{next} { n++; c[n] = $11; if (($3 - 0.4)^2 > 1e-20) bad = 1 }
    END { exit bad || n != 6 || c[1] != 300 || c[2] != 297 || c[6] != 297 }' "$T/t2_obs" \
    && pass t2_obs_live_cells || fail t2_obs_live_cells "$(cat "$T/t2_obs")"
"$A" obs "$T/t2.h5" mean=1 >"$T/o" && close "$(col "$T/o" cells)" 297.5 1e-9 \
    && close "$(col "$T/o" q)" 0.4 1e-12 && pass t2_obs_mean || fail t2_obs_mean "$(cat "$T/o")"
# velocity: exact after the extrusion, the extruded cells left out
"$A" velocity "$T/t2.h5" from=2 >"$T/v" && close "$(col "$T/v" v)" 0.5 1e-10 \
    && [ "$(col "$T/v" N)" = 297 ] && pass t2_velocity_exact || fail t2_velocity_exact "$(cat "$T/v")"
"$A" velocity "$T/t2.h5" tau=2 series=1 >"$T/v" && [ "$(col "$T/v" N 1)" = 297 ] \
    && close "$(col "$T/v" v 2)" 0.5 1e-10 && pass t2_velocity_series || fail t2_velocity_series "$(cat "$T/v")"
# t1rate: N = mean live cells over the 6 frames = 297.5; 20 T1s in tau = 10
"$A" t1rate "$T/t2t1.h5" >"$T/t2_t1rate" || fail t2_t1rate_runs
[ "$(col "$T/t2_t1rate" N_T1)" = 20 ] && close "$(col "$T/t2_t1rate" N)" 297.5 1e-9 \
    && close "$(col "$T/t2_t1rate" k_T1)" "$(awk 'BEGIN { printf "%.12g", 20 / (10 * 297.5) }')" 1e-12 \
    && [ "$(col "$T/t2_t1rate" new_contacts)" = 20 ] \
    && pass t2_t1rate_normalisation || fail t2_t1rate_normalisation "$(cat "$T/t2_t1rate")"
"$A" t1rate "$T/t2t1.h5" series=1 >"$T/t" && close "$(col "$T/t" N 1)" 298.5 1e-9 \
    && close "$(col "$T/t" N 2)" 297 1e-9 && pass t2_t1rate_series || fail t2_t1rate_series "$(cat "$T/t")"
# snapshot: no polygon and no centroid row for an extruded cell
"$A" snapshot "$T/t2.h5" frame=0 centroids=1 >"$T/s0" && "$A" snapshot "$T/t2.h5" centroids=1 >"$T/s" \
    && [ "$(grep -v '^#' "$T/s0" | grep -vc '^cell')" = 300 ] \
    && [ "$(grep -v '^#' "$T/s" | grep -vc '^cell')" = 297 ] \
    && pass t2_snapshot_centroids || fail t2_snapshot_centroids
awk -F'\t' '/^#/||/^cell/{next} NF==0 { blocks++; next } { cells[$1] = 1 }
    END { for (c in cells) k++; exit k != 297 || blocks != 296 }' "$T/t2_snapshot" \
    && pass t2_snapshot_polygons || fail t2_snapshot_polygons
# corr: rigid after the extrusion, C_v = 1
"$A" corr "$T/t2.h5" from=2 summary=1 >"$T/c" && close "$(col "$T/c" Cv_mean)" 1 1e-9 \
    && close "$(col "$T/c" v)" 0.5 1e-10 && pass t2_corr || fail t2_corr "$(cat "$T/c")"
bad synth_t2_too_many "t2" synth "$T/t2x.h5" N=20 t2=15

# ---- snapshot ----
"$A" snapshot "$T/move.h5" frame=3 cols=area,sides,dev_sigma,vx,speed >"$T/s" || fail snapshot_runs
grep -q '^cell	x	y	q	theta	area	sides	dev_sigma	vx	speed$' "$T/s" && pass snapshot_header || fail snapshot_header
# every block is a closed polygon (last row = first row) of sides + 1 rows
awk -F'\t' '/^#/||/^cell/{next} NF==0 { if (n != s + 1 || fx != lx || fy != ly) bad=1; n=0; next }
    { if (!n) { fx=$2; fy=$3; s=$7 } lx=$2; ly=$3; n++; cells[$1]=1 }
    END { if (n != s + 1 || fx != lx || fy != ly) bad=1; for (c in cells) k++; exit bad || k != 400 }' "$T/s" \
    && pass snapshot_closed || fail snapshot_closed
close "$(col "$T/s" speed)" $V 1e-8 && pass snapshot_velocity || fail snapshot_velocity
"$A" snapshot "$T/move.h5" centroids=1 >"$T/s" && [ "$(grep -vc '^#' "$T/s")" -eq 401 ] \
    && pass snapshot_centroids || fail snapshot_centroids
bad snapshot_cols "cols" snapshot "$T/move.h5" cols=area,nonsense

# ---- error contract ----
for d in time box vertices cell_vertices Q; do
    "$A" synth "$T/drop_$d.h5" N=30 drop=$d || fail "synth_drop_$d"
done
"$A" synth "$T/drop_t1.h5" N=30 drop=t1_count || fail synth_drop_t1
"$A" synth "$T/drop_Kp.h5" N=30 drop=Kp || fail synth_drop_Kp
for c in obs velocity t1rate corr defects field snapshot; do
    bad "${c}_missing_Q" "/frames/Q: missing" $c "$T/drop_Q.h5"
    bad "${c}_no_file" "no-such.h5" $c "$T/no-such.h5"
    bad "${c}_unknown_key" "bogus" $c "$T/hex.h5" bogus=1
done
for d in time box vertices cell_vertices; do
    bad "obs_missing_$d" "/frames/$d: missing" obs "$T/drop_$d.h5"
done
bad obs_missing_t1 "/frames/t1_count" obs "$T/drop_t1.h5"
bad t1rate_missing_t1 "/frames/t1_count" t1rate "$T/drop_t1.h5"
"$A" velocity "$T/drop_t1.h5" >/dev/null && pass velocity_without_t1 || fail velocity_without_t1
bad obs_missing_attribute "attribute Kp" obs "$T/drop_Kp.h5"
for c in obs velocity t1rate corr defects; do
    bad "${c}_from_outside" "from:" $c "$T/hex.h5" from=100
    bad "${c}_to_outside" "to:" $c "$T/hex.h5" to=-1
done
bad obs_from_not_number "from" obs "$T/hex.h5" from=abc
bad obs_mean_bad "mean" obs "$T/hex.h5" mean=2
bad field_frame_range "frame" field "$T/hex.h5" frame=7
bad snapshot_frame_range "frame" snapshot "$T/hex.h5" frame=-4
bad defects_nx "nx" defects "$T/hex.h5" nx=2
bad not_key_value "not key=value" obs "$T/hex.h5" junk
bad unknown_command "unknown command" frobnicate "$T/hex.h5"
bad no_file_given "FILE" obs
bad corr_one_frame_file "two frames" corr "$T/one.h5"
printf 'not hdf5\n' >"$T/text.h5"
bad obs_not_hdf5 "not an HDF5 file" obs "$T/text.h5"
# summary's twisted count equals vmanalyze check's over the same window: a
# plastic run at dt = 0.02 (where short edges swing and cells twist)
T2D=$(mktemp -d)
$BIN/vmsim N=200 seed=1 alpha=-1.7 beta=-1.7 t2_area=0.001 t_end=1000 frame_every=5 series_every=10 \
    out=$T2D/tw.h5 quiet=1 2>/dev/null
ctot=$($BIN/vmanalyze check $T2D/tw.h5 from=100 2>/dev/null | sed -n 's/^# total: \([0-9]*\) twisted cells in \([0-9]*\) of.*/\1 \2/p')
stot=$($BIN/vmanalyze summary $T2D/tw.h5 from=100 2>/dev/null | awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next } { print $c["twisted"], $c["twisted_frames"] }')
if [ -n "$ctot" ] && [ "${ctot%% *}" -gt 0 ] && [ "$ctot" = "$stot" ]; then
    echo "PASS: analyze.sh:summary_twisted_equals_check ($ctot)"
else
    echo "FAIL: analyze.sh:summary_twisted_equals_check: check '$ctot', summary '$stot'"
fi
rm -rf "$T2D"

exit 0
