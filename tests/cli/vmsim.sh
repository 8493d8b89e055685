#!/bin/bash
# Command-line contract of vmsim: help, bad input (exit 2, one line naming the
# key, no output left), numerical failure (exit 3), determinism, restarts.
set -u
BIN=${BIN:-bin}
VMSIM=$BIN/vmsim
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

pass() { echo "PASS: vmsim.sh:$1"; }
fail() { echo "FAIL: vmsim.sh:$1: $2"; }

# --help lists every key
out=$($VMSIM --help); rc=$?
missing=""
for k in N Ka A0 Kp P0 alpha beta m tau_q nu dt t1_threshold seed align t_end frame_every \
         series_every out init quiet; do
    grep -q "^  $k " <<<"$out" || missing="$missing $k"
done
[ $rc -eq 0 ] && [ -z "$missing" ] && pass help || fail help "rc=$rc, missing keys:$missing"

# a small relaxed tissue reused below
$VMSIM N=64 t_end=0 out=$T/relaxed.h5 quiet=1 2>$T/err
[ $? -eq 0 ] && [ -f $T/relaxed.h5 ] && pass relax || fail relax "$(cat $T/err)"

# bad input: exit 2, one line on stderr naming the key, nothing at out
bad() {
    local name=$1 key=$2; shift 2
    rm -f $T/bad.h5 $T/bad.h5.tmp
    $VMSIM out=$T/bad.h5 quiet=1 t_end=1 "$@" 2>$T/err >/dev/null
    local rc=$? lines
    lines=$(wc -l <$T/err)
    if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && grep -q "$key" $T/err && [ ! -e $T/bad.h5 ] &&
        [ ! -e $T/bad.h5.tmp ]; then
        pass "bad_$name"
    else
        fail "bad_$name" "rc=$rc lines=$lines stderr='$(cat $T/err)'"
    fi
}
bad unknown_key colour colour=red
bad malformed_number alpha alpha=1.2.3
bad non_finite_inf alpha alpha=inf
bad non_finite_nan beta beta=nan
bad empty_number Kp Kp=
bad N_too_small N N=1
bad N_not_integer N N=10.5
bad dt_zero dt dt=0
bad dt_negative dt dt=-0.01
bad not_key_value "expected key=value" justaword
bad align align align=sideways
bad missing_init init init=$T/nonexistent.h5
echo "not hdf5" >$T/text.h5
bad init_not_hdf5 init init=$T/text.h5
h5copy -i $T/relaxed.h5 -o $T/foreign.h5 -s /series -d /series 2>/dev/null
bad init_foreign init init=$T/foreign.h5
bad init_N_mismatch N init=$T/relaxed.h5 N=65
bad t_end_negative t_end init=$T/relaxed.h5 t_end=-1

# an unwritable output
rm -rf $T/ro; mkdir $T/ro
$VMSIM init=$T/relaxed.h5 t_end=0.1 out=$T/nodir/x.h5 quiet=1 2>$T/err; rc=$?
[ $rc -eq 2 ] && grep -q "^vmsim: out" $T/err && [ ! -e $T/nodir/x.h5 ] && pass bad_unwritable_out ||
    fail bad_unwritable_out "rc=$rc $(cat $T/err)"

# an injected NaN (a hidden testing key): exit 3 naming step and cell,
# nothing at out, the frames before it kept as nan.failed.h5, marked failed
$VMSIM init=$T/relaxed.h5 t_end=1 frame_every=0.1 inject_nan_step=7 out=$T/nan.h5 quiet=1 2>$T/err; rc=$?
if [ $rc -eq 3 ] && grep -q "step 7" $T/err && grep -q "cell" $T/err && [ ! -e $T/nan.h5 ] &&
    [ ! -e $T/nan.h5.tmp ]; then pass nan_exits_3; else fail nan_exits_3 "rc=$rc $(cat $T/err)"; fi
h5dump -a /failed $T/nan.failed.h5 2>/dev/null | grep -q "(0): 1" &&
    h5dump -a /failure $T/nan.failed.h5 2>/dev/null | grep -q "step 7" &&
    h5dump -d /frames/time $T/nan.failed.h5 2>/dev/null | grep -q "(0): 0, 0.1$" &&
    grep -q "nan.failed.h5" $T/err && pass nan_keeps_failed_trajectory ||
    fail nan_keeps_failed_trajectory "no marked nan.failed.h5 with the frame before step 7"
$VMSIM --help | grep -q inject && fail hook_not_in_help "inject_nan_step in --help" || pass hook_not_in_help
h5dump -a /inject_nan_step $T/nan.failed.h5 >/dev/null 2>&1 && fail hook_not_in_file "written as an attribute" ||
    pass hook_not_in_file

# the schema: every dataset of docs/FORMAT.md, with the right shapes
$VMSIM init=$T/relaxed.h5 alpha=-1.5 beta=-1.5 t_end=2 frame_every=0.5 out=$T/a.h5 quiet=1
h5dump -H $T/a.h5 >$T/h 2>&1
ok=1
for pat in 'DATASET "time"' 'DATASET "box"' 'DATASET "vertices"' 'DATASET "cell_vertices"' \
           'DATASET "Q"' 'DATASET "t1_count"' '( 5, 128, 2 )' '( 5, 64, 16 )' '( 5, 64, 2 )' \
           '( 5, 3 )' 'ATTRIBUTE "git_commit"' 'ATTRIBUTE "command_line"' 'ATTRIBUTE "created_utc"' \
           'ATTRIBUTE "alpha"' 'ATTRIBUTE "t1_threshold"' 'ATTRIBUTE "format"'; do
    grep -qF "$pat" $T/h || { ok=0; echo "  missing: $pat"; }
done
for s in time q s energy tension dev_sigma_el sigma_xy t1_count; do
    h5dump -d /series/$s $T/a.h5 >/dev/null 2>&1 || { ok=0; echo "  missing /series/$s"; }
done
[ $ok -eq 1 ] && pass schema || fail schema "see above"

# determinism: same seed, same datasets; another seed, another tissue
$VMSIM N=64 seed=5 alpha=-1.5 beta=-1.5 t_end=1 out=$T/d1.h5 quiet=1
$VMSIM N=64 seed=5 alpha=-1.5 beta=-1.5 t_end=1 out=$T/d2.h5 quiet=1
$VMSIM N=64 seed=6 alpha=-1.5 beta=-1.5 t_end=1 out=$T/d3.h5 quiet=1
h5diff $T/d1.h5 $T/d2.h5 /frames /frames >/dev/null && h5diff $T/d1.h5 $T/d2.h5 /series /series >/dev/null &&
    pass same_seed_identical || fail same_seed_identical "datasets differ"
h5diff -q $T/d1.h5 $T/d3.h5 /frames/vertices /frames/vertices >/dev/null 2>&1 &&
    fail other_seed_differs "seed 5 and 6 gave the same vertices" || pass other_seed_differs

# threads: the trajectory is the same bit for bit for 1, 2 and 3 threads
# (pure maps, par.h), in an active run with T1s and T2s (a large t2_area,
# so that the T2 pass's per-thread candidate lists are used)
RUN_TH="N=200 seed=3 alpha=-2.2 beta=-2.2 t2_area=0.02 t_end=40 frame_every=10 series_every=1"
$VMSIM $RUN_TH threads=1 out=$T/th1.h5 quiet=1
ok=1
for th in 2 3; do
    $VMSIM $RUN_TH threads=$th out=$T/th$th.h5 quiet=1 || ok=0
    h5diff $T/th1.h5 $T/th$th.h5 /frames /frames >/dev/null &&
        h5diff $T/th1.h5 $T/th$th.h5 /series /series >/dev/null || ok=0
done
t1s=$(h5dump -d /series/t1_count -s 40 -c 1 $T/th1.h5 2>/dev/null | sed -n 's/^ *(40): //p')
t2s=$(h5dump -d /series/t2_count -s 40 -c 1 $T/th1.h5 2>/dev/null | sed -n 's/^ *(40): //p')
[ $ok -eq 1 ] && [ "${t1s%.*}" -gt 0 ] 2>/dev/null && [ "${t2s%.*}" -gt 0 ] 2>/dev/null &&
    pass threads_bit_identical ||
    fail threads_bit_identical "threads=2 or 3 differs from threads=1 (or no T1 or T2 happened: '$t1s', '$t2s')"

# simd: the same bits for every vector level of the vectorised kernels
# (simd.h) that this processor runs, each with two threads, against the
# baseline on one; a level it does not run is refused (exit 2) and skipped
$VMSIM $RUN_TH threads=1 simd=base out=$T/sb.h5 quiet=1
ok=1 ran=base
for level in avx2 avx512 auto; do
    $VMSIM $RUN_TH threads=2 simd=$level out=$T/s$level.h5 quiet=1 2>$T/err; rc=$?
    if [ $rc -eq 2 ] && grep -q "does not run" $T/err; then
        echo "SKIP: vmsim.sh:simd_bit_identical: this processor does not run simd=$level"
        continue
    fi
    ran="$ran $level"
    [ $rc -eq 0 ] && h5diff $T/sb.h5 $T/s$level.h5 /frames /frames >/dev/null &&
        h5diff $T/sb.h5 $T/s$level.h5 /series /series >/dev/null || ok=0
done
h5diff $T/sb.h5 $T/th1.h5 /frames /frames >/dev/null || ok=0
[ $ok -eq 1 ] && pass simd_bit_identical || fail simd_bit_identical "simd levels $ran differ"
bad simd_unknown simd simd=avx9

# t_end before the time of the init file
bad t_end_before_init t_end init=$T/a.h5 t_end=1

# a run continued from its own last frame equals the uninterrupted run
$VMSIM init=$T/relaxed.h5 alpha=-1.6 beta=-1.6 t_end=4 frame_every=2 out=$T/full.h5 quiet=1
$VMSIM init=$T/relaxed.h5 alpha=-1.6 beta=-1.6 t_end=2 frame_every=2 out=$T/half.h5 quiet=1
$VMSIM init=$T/half.h5 alpha=-1.6 beta=-1.6 t_end=4 frame_every=2 out=$T/rest.h5 quiet=1
dumpdata() { h5dump -y -m %.17g -d "$2" -s "$3" -c "$4" "$1" | sed -n '/DATA {/,/}/p'; }
dumpdata $T/full.h5 /frames/vertices "2,0,0" "1,128,2" >$T/v1
dumpdata $T/rest.h5 /frames/vertices "1,0,0" "1,128,2" >$T/v2
dumpdata $T/full.h5 /frames/Q "2,0,0" "1,64,2" >>$T/v1
dumpdata $T/rest.h5 /frames/Q "1,0,0" "1,64,2" >>$T/v2
h5dump -d /frames/time $T/rest.h5 | grep -q "2, 4" && [ -s $T/v1 ] && cmp -s $T/v1 $T/v2 && pass restart_continues_exactly ||
    fail restart_continues_exactly "continued run differs from the uninterrupted one"

# t_end=0 writes the relaxed tissue alone: one frame at t = 0
h5dump -d /frames/time $T/relaxed.h5 | grep -q "( 1 )" && pass t_end_zero_one_frame ||
    fail t_end_zero_one_frame "not a single frame"

# progress: nothing on stderr but the summary when not a terminal
$VMSIM init=$T/relaxed.h5 t_end=1 out=$T/p.h5 2>$T/err
[ "$(wc -l <$T/err)" -eq 1 ] && grep -q "us/step" $T/err && pass summary_line ||
    fail summary_line "stderr: $(cat $T/err)"
$VMSIM init=$T/relaxed.h5 t_end=1 out=$T/p.h5 quiet=1 2>$T/err
[ ! -s $T/err ] && pass quiet_is_quiet || fail quiet_is_quiet "stderr: $(cat $T/err)"
