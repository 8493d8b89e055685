#!/bin/bash
# recipes/movie_frame.sh - render frame K of one or more runs as one PNG.
#
#   recipes/movie_frame.sh BIN PANELS K NFRAMES QMAX OUT.png
#
# PANELS is a file with one line per panel: RUN.h5 <TAB> label.  Panel i
# shows frame K of its run (vmanalyze snapshot: cells as whole polygons
# coloured by q_J on the fixed scale [0, QMAX], directors as sticks of
# length proportional to q_J, as in the figures; recipes/movie.gp), side by
# side, with the frame time.  Writes OUT.png.tmp and renames it, then
# prints a progress line (frames done of NFRAMES) on stderr.
set -eu
BIN=$1 PANELS=$2 K=$3 NF=$4 QMAX=$5 OUT=$6
d=$(mktemp -d "${TMPDIR:-/tmp}/vm_frame.XXXXXX")
trap 'rm -rf "$d"' EXIT
i=0
{
    printf 'qmax = %s\n' "$QMAX"
    while IFS=$'\t' read -r run label; do
        [ -n "$run" ] || continue
        i=$((i + 1))
        "$BIN/vmanalyze" snapshot "$run" frame="$K" >"$d/cells_$i.tsv"
        "$BIN/vmanalyze" snapshot "$run" frame="$K" centroids=1 >"$d/cent_$i.tsv"
        # the cells that stick out of the box, and their centroids: only
        # these are drawn again in the periodic images (recipes/movie.gp)
        awk -F'\t' -v ids="$d/ids_$i" '
            function flush() {
                if (n && out) { for (j = 1; j <= n; j++) print blk[j]; print ""; print id > ids }
                n = 0; out = 0
            }
            /^# frame/ { s = $0; sub(/.*box /, "", s); split(s, a, " "); Lx = a[1]; Ly = a[3] + 0; next }
            /^#/ { next }
            !h { print; h = 1; next }
            NF == 0 { flush(); next }
            { blk[++n] = $0; id = $1; if ($2 < 0 || $2 >= Lx || $3 < 0 || $3 >= Ly) out = 1 }
            END { flush(); close(ids) }' "$d/cells_$i.tsv" >"$d/edge_$i.tsv"
        touch "$d/ids_$i"
        awk -F'\t' 'FNR == NR { ok[$1] = 1; next } /^#/ { next } !h { print; h = 1; next } $1 in ok' \
            "$d/ids_$i" "$d/cent_$i.tsv" >"$d/edgecent_$i.tsv"
        # "# frame k, t = T, box Lx x Ly, gamma G; ..."
        sed -n 's/^# frame [0-9]*, t = \([^,]*\), box \([^ ]*\) x \([^,]*\), gamma \([^;]*\);.*/t_\1 \2 \3 \4/p' \
            "$d/cells_$i.tsv" | head -1 |
            awk -v i=$i -v lab="$label" '{ sub(/^t_/, ""); printf "t%d = %s; Lx%d = %s; Ly%d = %s; gam%d = %s; label%d = \"%s\"\n", i, $1, i, $2, i, $3, i, $4, i, lab }'
    done <"$PANELS"
    printf 'npanel = %d\n' "$i"
} >"$d/vars.gp"
TZ=UTC gnuplot -e "fmt='png'; out='$OUT.tmp'; datadir='$d'" recipes/movie.gp
mv "$OUT.tmp" "$OUT"
done_n=$(find "$(dirname "$OUT")" -maxdepth 1 -name "f*.png" 2>/dev/null | wc -l)
printf "\r%s: %d of %d frames rendered " "$(basename "$(dirname "$OUT")" .frames)" "$done_n" "$NF" >&2
[ "$done_n" -lt "$NF" ] || printf '\n' >&2
