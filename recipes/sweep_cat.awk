# recipes/sweep_cat.awk - a sweep's TSV from its rows, in grid order
# (recipes/sweep.mk: the rows are RUN.row files, one per run).
#
#   awk -v columns='q q_se v ...' -f recipes/sweep_cat.awk ROW1 ROW2 ...
#
# A row file is '#' comment lines, a header and one line of values: the
# grid columns, run_ok, then (run_ok = 1) the columns of vmanalyze summary.
# A failed run's row has only the grid columns and run_ok = 0, and a
# comment "# failed: MESSAGE"; here it is padded with nan.  Every row must
# have the same grid columns, and every successful row the same header.
# columns: the summary columns to keep, in this order (empty: all of them).
# Output: '#' lines naming the simulator commits and the failed runs, the
# header (grid columns, run_ok, the summary columns) and one line per row.
function die(msg) { print "sweep_cat.awk: " msg > "/dev/stderr"; err = 1; exit 1 }
BEGIN { FS = "\t"; OFS = "\t" }
FNR == 1 { nrow++; state = 0; file[nrow] = FILENAME }
/^# input: / {
    if (match($0, /git_commit [^,]*/)) {
        g = substr($0, RSTART + 11, RLENGTH - 11)
        if (!(g in used)) { order[++ng] = g; used[g] = "" }
        f = FILENAME; sub(/.*\//, "", f); sub(/(\.h5)?\.row$/, "", f)
        used[g] = used[g] (used[g] == "" ? "" : " ") f
    }
    next
}
/^# failed: / { msg[nrow] = substr($0, 11); next }
/^#/ || /^$/ { next }
state == 0 { hdr[nrow] = $0; nh[nrow] = NF; for (i = 1; i <= NF; i++) h[nrow, i] = $i; state = 1; next }
state == 1 { line[nrow] = $0; nv[nrow] = split($0, tmp, "\t"); for (i = 1; i <= nv[nrow]; i++) v[nrow, i] = tmp[i]; state = 2; next }
{ die(FILENAME ": more than one row") }
END {
    if (err) exit 1
    if (nrow < 1) die("no rows")
    full = 0
    for (r = 1; r <= nrow; r++) {
        if (nv[r] != nh[r]) die(file[r] ": " nv[r] " values for " nh[r] " columns")
        for (ok = 1; ok <= nh[r] && h[r, ok] != "run_ok"; ok++) ;
        if (ok > nh[r]) die(file[r] ": no run_ok column")
        if (r == 1) { ngrid = ok - 1; for (i = 1; i <= ngrid; i++) grid[i] = h[r, i] }
        else if (ok - 1 != ngrid) die(file[r] ": other grid columns than " file[1])
        for (i = 1; i <= ngrid; i++) if (h[r, i] != grid[i]) die(file[r] ": grid column " h[r, i] ", not " grid[i])
        isok[r] = v[r, ok] == 1
        if (isok[r] && !full) { full = r }
        if (isok[r] && hdr[r] != hdr[full]) die(file[r] ": other summary columns than " file[full])
        if (!isok[r] && nh[r] != ok) die(file[r] ": a failed run's row has summary columns")
    }
    # the output columns: indices into the full header
    nout = 0
    for (i = 1; i <= ngrid + 1; i++) out[++nout] = i
    if (full) {
        for (i = ngrid + 2; i <= nh[full]; i++) pos[h[full, i]] = i
        if (columns == "") for (i = ngrid + 2; i <= nh[full]; i++) out[++nout] = i
        else {
            nc = split(columns, c, " ")
            for (j = 1; j <= nc; j++) {
                if (!(c[j] in pos)) die("no summary column " c[j] " (the rows have: " hdr[full] ")")
                out[++nout] = pos[c[j]]
            }
        }
    } else if (columns != "") {
        nc = split(columns, c, " ")   # every run failed: the columns are still known
    }
    for (k = 1; k <= ng; k++) printf "# vmsim git commit %s: runs %s\n", order[k], used[order[k]]
    nnot = 0; notmade = ""
    for (r = 1; r <= nrow; r++) if (!isok[r]) { f = file[r]; sub(/.*\//, "", f); sub(/(\.h5)?\.row$/, "", f)
        if (v[r, ngrid + 1] == -1) { nnot++; notmade = notmade " " f }
        else printf "# failed run (row of nan, run_ok = 0): %s: %s\n", f, msg[r] }
    if (nnot) printf "# runs not made yet (rows of nan, run_ok = -1): %d of %d:%s\n", nnot, nrow, notmade
    s = ""
    for (j = 1; j <= nout; j++) s = s (j > 1 ? "\t" : "") (full ? h[full, out[j]] : h[1, out[j]])
    if (!full) for (j = 1; j <= nc; j++) s = s "\t" c[j]
    print s
    for (r = 1; r <= nrow; r++) {
        s = ""
        for (j = 1; j <= nout; j++) s = s (j > 1 ? "\t" : "") (out[j] <= ngrid + 1 ? v[r, out[j]] : isok[r] ? v[r, out[j]] : "nan")
        if (!full) for (j = 1; j <= nc; j++) s = s "\tnan"
        print s
    }
}
