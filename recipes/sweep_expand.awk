# recipes/sweep_expand.awk - the runs of a sweep, from its declaration
# (recipes/sweep.mk calls it once per sweep, at parse time).
#
#   awk -v sweep=NAME -v axes='k=v1,v2 k2=w1,w2' | -v grid='k=v,k2=w k=v,k2=w ...' \
#       [-v fixed='k=v k=v ...'] [-v namekeys='k k2'] -f recipes/sweep_expand.awk [GRID.tsv]
#
# The grid is one of: axes (the Cartesian product, first axis slowest),
# grid (explicit points, each key=value pairs joined by commas), or a TSV
# file (a header line of keys, one point per line; '#' lines skipped).
# Every point is merged with the fixed keys (the point wins), then the
# template's own keys are translated into vmsim arguments:
#   ab=X (or alpha_beta=X)   alpha = beta = -sqrt(X), printed %.17g
#   init=relaxed             init=@RUN_DIR@/relaxed_N<N>_s<seed>.h5, the
#                            relaxed tissue of recipes/runs.mk (N must be
#                            given; seed defaults to 1)
#   init=relaxed_P0          init=@RUN_DIR@/relaxedP0<P0>_N<N>_s<seed>.h5,
#                            the tissue relaxed at the run's own P0 (N and
#                            P0 must be given)
#   align_n=N                align=radius:N, the stress averaged over the disk
#                            of radius N R0 (N a whole number >= 0; Fig. S3)
# Output: one line per run, in grid order, fields separated by '|':
#   stem | grid columns (':') | their values (':') | vmsim arguments...
# stem names the run by the values of namekeys (default: the grid's keys),
# each prefixed by its short name (ab, s for seed, n for align_n, else the key itself),
# joined by '_': ab2.4_dt0.01_s1.  The grid columns are the point's keys
# with their values as written, and alpha after ab.  Errors (a key with an
# empty value, points with different keys, duplicate run names, N missing
# for init=relaxed, ab with alpha or beta, out= or quiet=) go to stderr with
# exit status 1.
function die(msg) { print "sweep " sweep ": " msg > "/dev/stderr"; err = 1; exit 1 }
function short(k) { return (k == "ab" || k == "alpha_beta") ? "ab" : (k == "seed") ? "s" : (k == "align_n") ? "n" : k }
function isab(k) { return k == "ab" || k == "alpha_beta" }
# add the point "k=v,k=v" as point number np
function add_point(p,    n, kv, i, eq, k) {
    np++; nk[np] = 0
    n = split(p, kv, ",")
    for (i = 1; i <= n; i++) {
        eq = index(kv[i], "=")
        if (eq < 2 || eq == length(kv[i])) die("'" kv[i] "' is not key=value (point '" p "')")
        k = substr(kv[i], 1, eq - 1)
        if ((np, k) in val) die("key " k " twice in point '" p "'")
        key[np, ++nk[np]] = k; val[np, k] = substr(kv[i], eq + 1)
    }
}
BEGIN {
    FS = "\t"
    if (sweep == "") sweep = "?"
    ngiven = (axes != "") + (grid != "") + (ARGC > 1)
    if (ngiven != 1) die("give exactly one of NAME_AXES, NAME_GRID or NAME_GRID_TSV")
    if (axes != "") {
        na = split(axes, ax, " ")
        # odometer over the axes, the last one fastest
        for (a = 1; a <= na; a++) {
            eq = index(ax[a], "=")
            if (eq < 2) die("axis '" ax[a] "' is not key=v1,v2,...")
            ak[a] = substr(ax[a], 1, eq - 1); an[a] = split(substr(ax[a], eq + 1), av, ",")
            for (j = 1; j <= an[a]; j++) avals[a, j] = av[j]
            idx[a] = 1
        }
        for (;;) {
            p = ""
            for (a = 1; a <= na; a++) p = p (a > 1 ? "," : "") ak[a] "=" avals[a, idx[a]]
            add_point(p)
            for (a = na; a >= 1 && ++idx[a] > an[a]; a--) idx[a] = 1
            if (a < 1) break
        }
    } else if (grid != "") {
        n = split(grid, pts, " ")
        for (i = 1; i <= n; i++) add_point(pts[i])
    }
}
ARGC > 1 && (/^#/ || /^[ \t]*$/) { next }
ARGC > 1 && !hdr { nh = NF; for (i = 1; i <= NF; i++) h[i] = $i; hdr = 1; next }
ARGC > 1 {
    if (NF != nh) die(FILENAME ":" FNR ": " NF " fields, header has " nh)
    p = ""; for (i = 1; i <= NF; i++) p = p (i > 1 ? "," : "") h[i] "=" $i
    add_point(p)
}
END {
    if (err) exit 1
    if (np < 1) die("the grid has no points")
    for (r = 2; r <= np; r++) {
        same = nk[r] == nk[1]
        for (i = 1; same && i <= nk[1]; i++) same = key[r, i] == key[1, i]
        if (!same) die("point " r " has other keys than point 1 (every point sets the same keys, in the same order)")
    }
    nf = split(fixed, fx, " ")
    for (r = 1; r <= np; r++) {
        # effective keys: fixed ones not in the point, then the point's
        delete eff; ne = 0
        for (i = 1; i <= nf; i++) {
            eq = index(fx[i], "=")
            if (eq < 2) die("fixed argument '" fx[i] "' is not key=value")
            k = substr(fx[i], 1, eq - 1)
            if (!((r, k) in val)) { ek[++ne] = k; eff[k] = substr(fx[i], eq + 1) }
        }
        for (i = 1; i <= nk[r]; i++) { k = key[r, i]; ek[++ne] = k; eff[k] = val[r, k] }
        if (("out" in eff) || ("quiet" in eff)) die("out= and quiet= are the template's (the run's name and quiet=1)")
        if (("align_n" in eff) && ("align" in eff)) die("align_n sets align: give one or the other")
        if ((("ab" in eff) + ("alpha_beta" in eff) > 1) || \
            (("ab" in eff || "alpha_beta" in eff) && ("alpha" in eff || "beta" in eff)))
            die("ab (alpha_beta) sets alpha and beta: give one or the other")
        # the run's name
        stem = ""
        nn = split(namekeys == "" ? "" : namekeys, nkeys, " ")
        if (nn == 0) for (i = 1; i <= nk[r]; i++) nkeys[++nn] = key[r, i]
        for (i = 1; i <= nn; i++) {
            if (!(nkeys[i] in eff)) die("name key " nkeys[i] " is neither in the grid nor fixed")
            stem = stem (i > 1 ? "_" : "") short(nkeys[i]) eff[nkeys[i]]
        }
        if (stem in seen) die("two points make the run " stem " (add a key to NAME_NAME)")
        seen[stem] = 1
        # the row's grid columns
        cols = ""; vals = ""
        for (i = 1; i <= nk[r]; i++) {
            k = key[r, i]
            cols = cols (i > 1 ? ":" : "") k; vals = vals (i > 1 ? ":" : "") val[r, k]
            if (isab(k)) { cols = cols ":alpha"; vals = vals ":" sprintf("%.10g", -sqrt(val[r, k])) }
        }
        # vmsim arguments
        args = ""
        for (i = 1; i <= ne; i++) {
            k = ek[i]; v = eff[k]
            if (isab(k)) {
                if (v !~ /^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$/) die(k "=" v ": not a number >= 0")
                a = sprintf("%.17g", -sqrt(v)); args = args "|alpha=" a "|beta=" a
            } else if (k == "init" && v == "relaxed") {
                if (!("N" in eff)) die("init=relaxed needs N (fixed or in the grid)")
                args = args "|init=@RUN_DIR@/relaxed_N" eff["N"] "_s" ("seed" in eff ? eff["seed"] : 1) ".h5"
            } else if (k == "init" && v == "relaxed_P0") {
                if (!("N" in eff) || !("P0" in eff)) die("init=relaxed_P0 needs N and P0 (fixed or in the grid)")
                args = args "|init=@RUN_DIR@/relaxedP0" eff["P0"] "_N" eff["N"] "_s" ("seed" in eff ? eff["seed"] : 1) ".h5"
            } else if (k == "align_n") {
                if (v !~ /^[0-9]+$/) die("align_n=" v ": not a whole number >= 0")
                args = args "|align=radius:" v
            } else args = args "|" k "=" v
        }
        print stem "|" cols "|" vals args
    }
}
