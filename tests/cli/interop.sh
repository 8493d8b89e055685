#!/bin/bash
# Opening the data elsewhere: versions, help that matches the code, a
# repository that points nowhere outside itself, VTK files that VTK's own
# reader loads (python3-vtk9), and examples/read_trajectory.py (numpy +
# h5py).  The Python checks say "SKIP: ..." when their modules are missing.
# Prints "PASS: name" / "FAIL: name" lines.  Environment: BIN (default bin),
# PYTHON (default: Debian's /usr/bin/python3, where python3-vtk9 and
# python3-h5py install, else python3 on PATH).
set -u
cd "$(dirname "$0")/../.."
BIN=${BIN:-bin}
A="$BIN/vmanalyze"
if [ -z "${PYTHON:-}" ]; then
    if [ -x /usr/bin/python3 ]; then PYTHON=/usr/bin/python3; else PYTHON=$(command -v python3 || echo python3); fi
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

pass() { echo "PASS: interop.sh:$1"; }
fail() { echo "FAIL: interop.sh:$1${2:+: $2}"; }
skip() { echo "SKIP: interop.sh:$1: $2"; }

# --version: the version and the commit
for p in vmsim vmanalyze; do
    out=$("$BIN/$p" --version 2>&1); rc=$?
    [ $rc -eq 0 ] && echo "$out" | grep -Eq "^$p [0-9]+\.[0-9]+ \(git commit [0-9a-f]{7,}|^$p [0-9]+\.[0-9]+ \(git commit unknown" &&
        pass "${p}_version" || fail "${p}_version" "rc=$rc '$out'"
done

# --help says what the code does: relax_ftol is the two-step mean force
"$BIN/vmsim" --help | grep relax_ftol | grep -q "two-step mean" && pass help_relax_ftol ||
    fail help_relax_ftol "vmsim --help does not describe the two-step mean"

# no tracked file points outside the repository
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    hits=$(git ls-files -z | xargs -0 grep -lE '\.\./shared|/work/|DESIGN\.md' -- 2>/dev/null |
           grep -v '^tests/cli/interop.sh$')
    [ -z "$hits" ] && pass self_contained || fail self_contained "outside references in: $hits"
    for f in docs/FORMAT.md docs/MODEL.md docs/TUTORIAL.md LICENSE CITATION.cff; do
        [ -s "$f" ] || { fail docs_present "$f missing"; continue; }
    done
    [ -s docs/FORMAT.md ] && [ -s docs/MODEL.md ] && [ -s docs/TUTORIAL.md ] && [ -s LICENSE ] &&
        [ -s CITATION.cff ] && pass docs_present
else
    skip self_contained "not a git checkout"
fi

# the trajectories the checks use: a sheared synthetic tissue, one with T2
# extrusions, and a short vmsim run
"$A" synth "$T/le.h5" N=60 seed=4 gamma=0.3 frames=3 q=random vx=0.1 >/dev/null &&
"$A" synth "$T/t2.h5" N=60 seed=5 t2=3 frames=3 q=random >/dev/null &&
"$BIN/vmsim" N=40 seed=2 alpha=-1.4 beta=-1.4 t_end=1 frame_every=0.5 out="$T/run.h5" quiet=1 ||
    { fail inputs "could not make the test trajectories"; exit 0; }

# vmanalyze vtk: files, listing, errors
"$A" vtk "$T/run.h5" out="$T/vtk" >"$T/list" 2>"$T/err"; rc=$?
nvtp=$(ls "$T"/vtk/run_*.vtp 2>/dev/null | wc -l)
[ $rc -eq 0 ] && [ "$nvtp" -eq 3 ] && [ -s "$T/vtk/run.pvd" ] && ! ls "$T"/vtk/*.tmp >/dev/null 2>&1 &&
    [ "$(grep -c 'vtp' "$T/list")" -eq 3 ] && pass vtk_files || fail vtk_files "rc=$rc, $nvtp files $(cat "$T/err")"
"$A" vtk "$T/run.h5" >"$T/out" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -q "out" "$T/err" && [ ! -s "$T/out" ] && pass vtk_needs_out ||
    fail vtk_needs_out "rc=$rc"
"$A" vtk "$T/run.h5" out="$T/v2" every=0 >"$T/out" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -q "every" "$T/err" && pass vtk_bad_every || fail vtk_bad_every "rc=$rc"
: >"$T/afile"
"$A" vtk "$T/run.h5" out="$T/afile" >"$T/out" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -q "not a directory" "$T/err" && pass vtk_out_not_dir || fail vtk_out_not_dir "rc=$rc"
"$A" vtk "$T/run.h5" out="$T/one" frame=-1 >/dev/null 2>&1 &&
    [ "$(ls "$T"/one/*.vtp | wc -l)" -eq 1 ] && grep -q 'run_000002.vtp' "$T/one/run.pvd" &&
    pass vtk_one_frame || fail vtk_one_frame

# VTK's own reader: one polygon per live cell, areas and q as ours
if "$PYTHON" -c 'import vtkmodules.vtkIOXML' 2>/dev/null; then
    for r in le t2 run; do
        "$A" vtk "$T/$r.h5" out="$T/vtk_$r" >/dev/null 2>"$T/err" || { fail "vtk_$r" "$(cat "$T/err")"; continue; }
        mkdir -p "$T/snap_$r"
        for k in 0 1 2; do "$A" snapshot "$T/$r.h5" frame=$k cols=area >"$T/snap_$r/snap_$k.tsv"; done
        "$PYTHON" tests/py/vtk_check.py "$T/vtk_$r" "$r" "$T/snap_$r" 2>&1 | sed "s/^\(PASS\|FAIL\): /\1: interop.sh:/"
    done
else
    skip vtk_paraview_reader "python3-vtk9 is not installed (apt-get install python3-vtk9)"
fi

# examples/read_trajectory.py: polygons unwrapped, q_J, a picture
if "$PYTHON" -c 'import h5py, numpy' 2>/dev/null; then
    for r in le t2 run; do
        "$A" snapshot "$T/$r.h5" frame=-1 cols=area >"$T/$r.snap"
        "$PYTHON" examples/read_trajectory.py "$T/$r.h5" frame=-1 svg="$T/$r.svg" tsv="$T/$r.tsv" \
            >"$T/$r.pyout" 2>&1 || { fail "example_$r" "$(tail -3 "$T/$r.pyout")"; continue; }
        # every live cell's area and q as vmanalyze's, polygons in the svg
        awk -F'\t' 'FNR == 1 { f++ } /^#/ || NF == 0 { next }
            f == 1 && !h1 { for (i = 1; i <= NF; i++) c1[$i] = i; h1 = 1; next }
            f == 2 && !h2 { for (i = 1; i <= NF; i++) c2[$i] = i; h2 = 1; next }
            f == 1 { a[$c1["cell"]] = $c1["area"]; q[$c1["cell"]] = $c1["q"]; n1++ }
            f == 2 && !($c2["cell"] in seen) { seen[$c2["cell"]] = 1; n2++
                c = $c2["cell"]; if (!(c in a)) { bad++; next }
                d = a[c] - $c2["area"]; if (d < 0) d = -d; if (d > 1e-8) bad++
                d = q[c] - $c2["q"]; if (d < 0) d = -d; if (d > 1e-8) bad++ }
            END { exit !(n1 == n2 && n1 > 0 && bad == 0) }' "$T/$r.tsv" "$T/$r.snap" &&
            [ "$(grep -c '<polygon' "$T/$r.svg")" -eq "$(awk -F'\t' '/^#/ || NF == 0 { next } !h { h = 1; next } { n++ } END { print n }' "$T/$r.tsv")" ] &&
            pass "example_read_trajectory_$r" || fail "example_read_trajectory_$r" "areas, q or polygons differ"
    done
else
    skip example_read_trajectory "python3-h5py is not installed (apt-get install python3-h5py)"
fi

# make movie on a three-frame run: an MP4 that ffprobe reads, one video
# frame per trajectory frame.  (The SCALE=quick videos S1-S4 take a minute
# or more each on a loaded machine and are not part of make check.)
if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null && command -v gnuplot >/dev/null; then
    make --no-print-directory -s movie BIN="$BIN" RUN="$T/run.h5" MOVIE="$T/mv/run.mp4" >"$T/mlog" 2>&1; rc=$?
    nfr=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames \
          -of default=nw=1:nk=1 "$T/mv/run.mp4" 2>/dev/null)
    [ $rc -eq 0 ] && [ "$nfr" = 3 ] && [ ! -e "$T/mv/run.mp4.frames" ] && grep -q "3 of 3 frames" "$T/mlog" &&
        pass make_movie || fail make_movie "rc=$rc, $nfr frames; $(tail -2 "$T/mlog")"
    make --no-print-directory -s movie BIN="$BIN" >"$T/out" 2>&1; rc=$?
    [ $rc -ne 0 ] && grep -q "usage: make movie" "$T/out" && pass make_movie_usage || fail make_movie_usage "rc=$rc"
else
    skip make_movie "ffmpeg, ffprobe or gnuplot is not installed (sh recipes/deps.sh)"
fi

# make help lists every phony target of the Makefile and the recipes
help=$(make --no-print-directory -s help 2>&1)
missing=
for t in $(sed -n 's/^\.PHONY: *//p' Makefile recipes/*.mk); do
    case $t in
        vm-force | print-figures | print-run-dir | print-dtconv-runs | vm-sweep-check) continue ;;  # internal
        '$(VM_SLURM_GOALS)') continue ;;                           # RUNNER=slurm: the goals given
        '$(1)-'*)                                                  # a sweep's, by name
            echo "$help" | grep -q "NAME-${t#'$(1)-'}" && continue ;;
        fig[0-9]*-data) echo "$help" | grep -q "figN-data" && continue ;;
        *-data) echo "$help" | grep -q "${t}" && continue ;;
        videoS[1-4]) echo "$help" | grep -q "videoS1 .. videoS4" && continue ;;
    esac
    echo "$help" | grep -qE "make ([^ ]*, )?(\[?)$t(\]?)([ ,:]|$)" || missing="$missing $t"
done
[ -z "$missing" ] && pass make_help_complete || fail make_help_complete "not in make help:$missing"
