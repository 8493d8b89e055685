#!/bin/sh
# recipes/sweep_progress.sh - the progress line of a sweep on a terminal
# (recipes/sweep.mk calls it when a run starts and ends, only when make's
# stderr is a terminal):
#
#   sh recipes/sweep_progress.sh start|done STATE_DIR SWEEP TODO RUN
#
# STATE_DIR (RUN_DIR/.progress/<pid of make>) holds, per sweep, the start
# time and one file per run started or done by this make; TODO is the
# number of runs the sweep had to make when make started.  Prints
#   SWEEP: run 5/169 done, 2 running, ETA 1h10m
# to stderr, the ETA from this make's own pace (runs done per second since
# its first run started, which counts the parallel jobs).  State
# directories of makes that are no longer running are removed.
set -u
what=$1 dir=$2 sweep=$3 todo=$4 run=$5
d=$dir/$sweep
if [ ! -d "$d" ]; then
    for old in "${dir%/*}"/*; do
        [ -d "$old" ] || continue
        pid=${old##*/}
        kill -0 "$pid" 2>/dev/null || rm -rf "$old"
    done
    mkdir -p "$d"
    date +%s > "$d/t0"
fi
now=$(date +%s)
case $what in
    start) : > "$d/start.$run" ;;
    done) : > "$d/done.$run" ;;
esac
started=$(ls "$d" | grep -c '^start\.')
done_=$(ls "$d" | grep -c '^done\.')
running=$((started - done_))
total=$todo
[ "$started" -gt "$total" ] && total=$started
t0=$(cat "$d/t0")
eta=?
if [ "$done_" -gt 0 ]; then
    s=$(( (now - t0) * (total - done_) / done_ ))
    if [ $s -ge 3600 ]; then eta="$((s / 3600))h$(( (s % 3600) / 60 ))m"
    elif [ $s -ge 60 ]; then eta="$((s / 60))m$((s % 60))s"
    else eta="${s}s"; fi
fi
echo "$sweep: run $done_/$total done, $running running, ETA $eta" >&2
