#!/bin/sh
# recipes/sweep_adopt.sh - may a run made without an .args file (before the
# sweep template, or with its .args deleted) stand for these arguments?
#
#   sh recipes/sweep_adopt.sh RUN.h5 ARGS_FILE
#
# Exit 0 when RUN.h5 is a finished vmsim trajectory whose root attributes
# (every parameter, params.h) equal every key=value of ARGS_FILE: numbers
# compared as numbers (the attributes read with full precision), text as
# text (inject_nan_step, a testing key vmsim does not record, only at its
# default -1).  recipes/sweep.mk then dates the new .args file back to the run, so
# that hours of existing runs are not simulated again; any difference (or
# an unreadable file) exits 1 and the run is made afresh.
set -u
run=$1 args=$2
[ -f "$run" ] && [ -f "$args" ] || exit 1
h5dump -A -m %.17g "$run" 2>/dev/null | awk -v args="$args" '
    /^ *ATTRIBUTE "/ { name = $2; gsub(/"/, "", name); next }
    /^ *\(0\): / && name != "" { v = $0; sub(/^ *\(0\): /, "", v); gsub(/^"|"$/, "", v); attr[name] = v; name = "" }
    function num(x) { return x ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
    END {
        if (attr["program"] != "vmsim") exit 1
        while ((getline line < args) > 0) {
            eq = index(line, "="); if (eq < 2) exit 1
            k = substr(line, 1, eq - 1); v = substr(line, eq + 1)
            # the one key vmsim does not record (testing only): at its default
            if (k == "inject_nan_step" && !(k in attr) && v == -1) continue
            if (!(k in attr)) exit 1
            if (num(v) && num(attr[k])) { if (v + 0 != attr[k] + 0) exit 1 }
            else if (v != attr[k]) exit 1
        }
        exit 0
    }'
