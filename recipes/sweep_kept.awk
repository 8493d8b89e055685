# recipes/sweep_kept.awk - the kept rows of a sweep that no longer stand for
# their runs (recipes/sweep.mk, "Kept rows").
#
#   awk -f recipes/sweep_expand.awk ... | awk -v dir=KEEP_DIR -v tail=' ; summary KEYS ; COLUMNS' -f recipes/sweep_kept.awk
#
# Input: the expanded runs, one line each (stem|cols|values|args...).
# Prints the stem of every run whose row dir/STEM.row exists but was made
# for other arguments or analysis: its '# sweep run:' line is not
# "# sweep run: LINE" tail, or it has none.  Rows that do not exist are not
# printed (make sees those itself).
{
    stem = $0; sub(/\|.*/, "", stem)
    f = dir "/" stem ".row"; want = "# sweep run: " $0 tail
    exists = 0; found = 0
    while ((rc = (getline l < f)) > 0) {
        exists = 1
        if (index(l, "# sweep run: ") == 1) { found = (l == want); break }
    }
    close(f)
    if (exists && !found) print stem
}
