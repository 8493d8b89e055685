#!/bin/bash
# Checkpoints (vmsim.c): a run killed with SIGKILL at random moments, or
# stopped by SIGTERM/SIGINT (exit 4, OUT.ckpt written), is resumed by rerunning
# the same command, and the finished datasets are bit-identical (h5diff) to
# those of an uninterrupted run; a checkpoint of another command is not used.
set -u
BIN=${BIN:-bin}
VMSIM=$BIN/vmsim
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
RANDOM=20261214  # the kill moments vary with the machine's speed, not the seed

pass() { echo "PASS: checkpoint.sh:$1"; }
fail() { echo "FAIL: checkpoint.sh:$1: $2"; }
same() { h5diff "$1" "$2" /frames /frames >/dev/null 2>&1 && h5diff "$1" "$2" /series /series >/dev/null 2>&1; }

$VMSIM N=64 t_end=0 out=$T/relaxed.h5 quiet=1 || { fail setup "no relaxed tissue"; exit 0; }
# with shear, so that the shear clock is resumed as well
ARGS="init=$T/relaxed.h5 alpha=-1.6 beta=-1.6 shear_dgamma=0.001 shear_every=1 t_end=300 frame_every=5 checkpoint_every=10 quiet=1"
t0=$(date +%s.%N)
$VMSIM $ARGS out=$T/ref.h5 || { fail setup "reference run failed"; exit 0; }
t1=$(date +%s.%N)
# the random kill moments are spread over the run's own duration
dur_ms=$(awk -v a="$t0" -v b="$t1" 'BEGIN { d = (b - a) * 1000; print (d < 50 ? 50 : int(d)) }')

# SIGKILL at random moments, six times (or until the run completes), then
# the same command once more without a kill
kills=0 resumed=0 rc=1
for try in $(seq 1 7); do
    [ -f $T/k.h5.ckpt ] && resumed=$((resumed + 1))
    $VMSIM $ARGS out=$T/k.h5 2>>$T/k.err &
    pid=$!
    if [ $try -lt 7 ]; then
        sleep "$(awk -v r=$RANDOM -v d=$dur_ms 'BEGIN { printf "%.3f", (0.05 + 0.4 * r / 32767) * d / 1000 }')"
        if kill -9 $pid 2>/dev/null; then kills=$((kills + 1)); fi
    fi
    { wait $pid; } 2>/dev/null; rc=$?
    [ $rc -eq 0 ] && break
    [ $rc -eq 137 ] || { fail kill9_resumes "a killed run exited $rc: $(tail -1 $T/k.err)"; break; }
done
if [ $rc -eq 0 ] && [ $kills -ge 2 ] && [ $resumed -ge 1 ] && same $T/ref.h5 $T/k.h5 &&
    [ ! -e $T/k.h5.ckpt ] && [ ! -e $T/k.h5.tmp ]; then
    pass kill9_resumes_bit_identical
else
    fail kill9_resumes_bit_identical "rc=$rc kills=$kills resumed=$resumed; $(tail -2 $T/k.err)"
fi
echo "  checkpoint.sh: $kills kills with SIGKILL, $resumed resumes, run of $dur_ms ms"

# Start "vmsim ARGS" and send signal SIG part way through; when the machine
# was faster than expected and the run ended first, try again earlier.
interrupt() {
    local sig=$1 out=$2; shift 2
    local frac
    for frac in 0.4 0.2 0.1 0.05; do
        rm -f "$out" "$out.ckpt"
        $VMSIM "$@" out="$out" 2>$T/s.err &
        local pid=$!
        sleep "$(awk -v d=$dur_ms -v f=$frac 'BEGIN { printf "%.3f", f * d / 1000 }')"
        kill -$sig $pid 2>/dev/null
        wait $pid; rc=$?
        [ $rc -ne 0 ] && return
    done
}

# SIGTERM and SIGINT: exit 4 with a checkpoint, rerun resumes
for sig in TERM INT; do
    interrupt $sig $T/s.h5 $ARGS
    if [ $rc -eq 4 ] && [ -f $T/s.h5.ckpt ] && [ ! -e $T/s.h5 ] && grep -q "rerun the same command" $T/s.err; then
        $VMSIM $ARGS out=$T/s.h5 2>$T/s.err; rc2=$?
        [ $rc2 -eq 0 ] && same $T/ref.h5 $T/s.h5 && [ ! -e $T/s.h5.ckpt ] && pass "sig${sig}_exit4_resumes_bit_identical" ||
            fail "sig${sig}_exit4_resumes_bit_identical" "rerun rc=$rc2 $(cat $T/s.err)"
    elif [ $rc -eq 0 ]; then
        fail "sig${sig}_exit4_resumes_bit_identical" "the run ended before the signal"
    else
        fail "sig${sig}_exit4_resumes_bit_identical" "rc=$rc $(cat $T/s.err)"
    fi
done

# a checkpoint of another command is not resumed (and the run is right)
interrupt TERM $T/o.h5 $ARGS
$VMSIM ${ARGS/alpha=-1.6/alpha=-1.5} out=$T/o.h5 2>$T/o.err; rc2=$?
$VMSIM ${ARGS/alpha=-1.6/alpha=-1.5} out=$T/o_ref.h5 2>/dev/null
[ $rc -eq 4 ] && [ $rc2 -eq 0 ] && grep -q "not a checkpoint of this command (parameter differs: alpha)" $T/o.err &&
    same $T/o.h5 $T/o_ref.h5 && pass other_command_starts_afresh ||
    fail other_command_starts_afresh "rc=$rc rc2=$rc2 $(cat $T/o.err)"

# checkpoint_every=0: no periodic checkpoint, but SIGTERM still writes one
interrupt TERM $T/z.h5 ${ARGS/checkpoint_every=10/checkpoint_every=0}
$VMSIM ${ARGS/checkpoint_every=10/checkpoint_every=0} out=$T/z.h5 2>/dev/null; rc2=$?
[ $rc -eq 4 ] && [ $rc2 -eq 0 ] && same $T/ref.h5 $T/z.h5 && pass no_periodic_checkpoint_still_resumes ||
    fail no_periodic_checkpoint_still_resumes "rc=$rc rc2=$rc2"
