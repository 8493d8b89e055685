#!/bin/bash
# Regression tests of issue 10's command-line and file-system defects (the
# damaged-trajectory ones are in tests/unit/test_reliability.c):
#   1 out= that would destroy data (= init, an existing directory)
#   3 a full disk (a small tmpfs; needs root and mount, skipped otherwise)
#   5 huge times (t_end, frame_every, series_every, shear_every = 1e300)
#   6 a restart with shear keeps the phase of the shear clock
#  10 a key given twice (vmsim, vmmeanfield, vmtsvcmp), "did you mean"
#  11 vmtsvcmp's error path with more than 256 columns does not leak
#  12 vmanalyze check scans every frame for twisted cells
# and init= taking the model from its file (issue 9).
set -u
BIN=${BIN:-bin}
VMSIM=$BIN/vmsim
T=$(mktemp -d)
MNT=""
cleanup() {
    [ -n "$MNT" ] && umount "$MNT" 2>/dev/null
    rm -rf "$T"
}
trap cleanup EXIT

pass() { echo "PASS: reliability.sh:$1"; }
fail() { echo "FAIL: reliability.sh:$1: $2"; }
# expect NAME STATUS GREP cmd...: the status, and stderr matching GREP
expect() {
    local name=$1 want=$2 pat=$3; shift 3
    timeout 60 "$@" >/dev/null 2>$T/err; local rc=$?
    if [ $rc -eq "$want" ] && grep -q -- "$pat" $T/err; then pass "$name"; else
        fail "$name" "exit $rc (want $want), stderr: $(head -c 300 $T/err)"; fi
}

$VMSIM N=36 t_end=0 out=$T/relaxed.h5 quiet=1 || { fail setup "no relaxed tissue"; exit 0; }
$VMSIM init=$T/relaxed.h5 alpha=-1.6 beta=-1.6 t_end=1 out=$T/x.h5 quiet=1

# 1: out = init is refused and the file is untouched; out = a directory is
# refused before anything is simulated (a long run would take minutes)
cp $T/x.h5 $T/x.copy
expect out_is_init 2 "is the init file" $VMSIM init=$T/x.h5 t_end=2 out=$T/x.h5 quiet=1
cmp -s $T/x.h5 $T/x.copy && pass out_is_init_untouched || fail out_is_init_untouched "x.h5 changed"
ln -s $T/x.h5 $T/link.h5
expect out_is_init_by_link 2 "is the init file" $VMSIM init=$T/link.h5 t_end=2 out=$T/x.h5 quiet=1
mkdir $T/adir
start=$(date +%s)
expect out_is_directory 2 "not a regular file" $VMSIM N=400 t_end=200 out=$T/adir quiet=1
[ -d $T/adir ] && [ $(( $(date +%s) - start )) -lt 5 ] && pass out_directory_kept_at_once ||
    fail out_directory_kept_at_once "directory gone or the run was simulated"

# 5: clocks whose step count overflows are refused, naming the key
for key in t_end frame_every series_every shear_every checkpoint_every; do
    expect "huge_$key" 2 "$key" $VMSIM init=$T/relaxed.h5 $key=1e300 out=$T/h.h5 quiet=1
done
[ ! -e $T/h.h5 ] && pass huge_nothing_written || fail huge_nothing_written "h.h5 exists"

# 6: restart at t = 2.5 with shear_every=1: the strain at t = 4 is that of
# the uninterrupted run (shears at t = 0, 1, 2, 3), and so is every frame
SH="alpha=-1.6 beta=-1.6 shear_dgamma=0.01 shear_every=1 frame_every=0.5 quiet=1"
$VMSIM init=$T/relaxed.h5 $SH t_end=4 out=$T/sfull.h5
$VMSIM init=$T/relaxed.h5 $SH t_end=2.5 out=$T/shalf.h5
$VMSIM init=$T/shalf.h5 t_end=4 out=$T/srest.h5 quiet=1
g_full=$(h5dump -d /frames/box -s "8,2" -c "1,1" $T/sfull.h5 | grep "(8,2)" | awk '{print $2}')
g_rest=$(h5dump -d /frames/box -s "3,2" -c "1,1" $T/srest.h5 | grep "(3,2)" | awk '{print $2}')
dump_last() { h5dump -y -m %.17g -d "$2" -s "$3" -c "$4" "$1" | sed -n '/DATA {/,/}/p'; }
dump_last $T/sfull.h5 /frames/vertices "8,0,0" "1,72,2" >$T/v1
dump_last $T/srest.h5 /frames/vertices "3,0,0" "1,72,2" >$T/v2
[ "$g_full" = "0.04" ] && [ "$g_rest" = "0.04" ] && [ -s $T/v1 ] && cmp -s $T/v1 $T/v2 &&
    pass restart_keeps_shear_phase || fail restart_keeps_shear_phase "gamma full $g_full, restarted $g_rest"
# (the restart above gave no alpha, beta or shear keys: they came from the file)
h5dump -a /alpha $T/srest.h5 | grep -q "(0): -1.6" && h5dump -a /shear_dgamma $T/srest.h5 | grep -q "(0): 0.01" &&
    pass init_inherits_model || fail init_inherits_model "alpha or shear_dgamma not taken from init"
expect init_prints_overrides 0 "overridden on the command line: alpha=-1.5 (file -1.6)" \
    $VMSIM init=$T/shalf.h5 alpha=-1.5 t_end=3 out=$T/ov.h5

# 10: a key given twice is refused everywhere; a typo gets a suggestion
expect dup_vmsim 2 "alpha: given twice" $VMSIM alpha=1 alpha=2 out=$T/d.h5
expect dup_vmmeanfield 2 "m: given twice" $BIN/vmmeanfield m=-1 m=-2
printf 'a\tb\n1\t2\n' >$T/t.tsv
expect dup_vmtsvcmp 2 "ref: given twice" $BIN/vmtsvcmp ref=$T/t.tsv ref=$T/t.tsv new=$T/t.tsv
expect dup_vmtsvcmp_tol 2 "tol.a: given twice" $BIN/vmtsvcmp ref=$T/t.tsv new=$T/t.tsv tol.a=1 tol.a=2
expect typo_vmsim 2 "did you mean alpha" $VMSIM alpah=1 out=$T/d.h5
expect typo_vmmeanfield 2 "did you mean ab_max" $BIN/vmmeanfield ab_mx=1
expect typo_vmtsvcmp 2 "did you mean ref" $BIN/vmtsvcmp reff=$T/t.tsv new=$T/t.tsv
expect typo_vmanalyze 2 "did you mean rmax" $BIN/vmanalyze corr $T/x.h5 rmx=1

# 11: more than 256 columns: exit 2 and everything freed (valgrind)
awk 'BEGIN { for (i = 1; i <= 300; i++) printf "c%d%s", i, i < 300 ? "\t" : "\n"; print "1" }' >$T/wide.tsv
if [ "${SAN:-}" = 1 ]; then  # LeakSanitizer watches this build itself
    $BIN/vmtsvcmp ref=$T/wide.tsv new=$T/wide.tsv >/dev/null 2>$T/vg; rc=$?
    [ $rc -eq 2 ] && pass wide_tsv_no_leak || fail wide_tsv_no_leak "exit $rc: $(head -5 $T/vg)"
elif command -v valgrind >/dev/null; then
    valgrind -q --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=9 \
        $BIN/vmtsvcmp ref=$T/wide.tsv new=$T/wide.tsv >/dev/null 2>$T/vg; rc=$?
    [ $rc -eq 2 ] && pass wide_tsv_no_leak || fail wide_tsv_no_leak "exit $rc: $(head -5 $T/vg)"
else
    echo "  reliability.sh: valgrind missing, wide_tsv_no_leak not run"
fi

# 12: check reads every frame: one row each, and a total
$BIN/vmanalyze check $T/x.h5 >$T/check.tsv 2>$T/err; rc=$?
nf=$(h5dump -H $T/x.h5 | grep -A2 'DATASET "time"' | grep -o '( [0-9]* )' | head -1 | tr -d '( )')
rows=$(grep -vc '^#\|^frame' $T/check.tsv)
[ $rc -eq 0 ] && [ "$rows" = "$nf" ] && grep -q "^# total: 0 twisted cells" $T/check.tsv &&
    pass check_scans_every_frame || fail check_scans_every_frame "rc=$rc rows=$rows frames=$nf"

# 3: a full disk: exit 1 with a message, no crash, no partial OUT; a
# checkpoint written before the disk filled is kept for the rerun
if [ "$(id -u)" = 0 ] && mkdir -p $T/mnt && mount -t tmpfs -o size=400k tmpfs $T/mnt 2>/dev/null; then
    MNT=$T/mnt
    $VMSIM init=$T/relaxed.h5 alpha=-1.6 beta=-1.6 t_end=400 frame_every=0.02 out=$MNT/full.h5 \
        quiet=1 2>$T/err; rc=$?
    [ $rc -eq 1 ] && grep -q "disk full" $T/err && [ ! -e $MNT/full.h5 ] && [ ! -e $MNT/full.h5.tmp ] &&
        pass disk_full_exit1 || fail disk_full_exit1 "exit $rc: $(cat $T/err)"
    rm -f $MNT/*
    $VMSIM init=$T/relaxed.h5 alpha=-1.6 beta=-1.6 t_end=400 frame_every=0.1 checkpoint_every=1 \
        out=$MNT/ck.h5 quiet=1 2>$T/err; rc=$?
    [ $rc -eq 1 ] && grep -q "checkpoint $MNT/ck.h5.ckpt kept" $T/err && [ -f $MNT/ck.h5.ckpt ] &&
        [ ! -e $MNT/ck.h5.tmp ] && [ ! -e $MNT/ck.h5.ckpt.tmp ] && pass disk_full_keeps_checkpoint ||
        fail disk_full_keeps_checkpoint "exit $rc: $(cat $T/err); $(ls $MNT)"
    umount $MNT && MNT=""
else
    echo "  reliability.sh: not root or no tmpfs mount: the disk-full tests are skipped"
fi
