# recipes/fill.awk - build the report: fill @@key@@ placeholders in Markdown
# templates with values from key/value TSVs.
#
#   awk -f recipes/fill.awk values1.tsv values2.tsv ... part1.md part2.md ... > report.md
#
# Files ending in .tsv give values ('#' lines and the "key value" header are
# skipped; a later file may not redefine a key); the others are templates,
# printed in order with their placeholders replaced.  An unknown placeholder
# is an error, so the report never shows a stale or missing number.
# @@key:FMT@@ prints a numeric value with printf's %FMT (e.g. @@x:.3g@@).
function fail(msg) { print "fill.awk: " msg > "/dev/stderr"; err = 1; exit 1 }
BEGIN { FS = "\t" }
FILENAME ~ /\.tsv$/ {
    if ($0 ~ /^#/ || $0 == "" || ($1 == "key" && $2 == "value")) next
    if ($1 in val) fail(FILENAME ": key " $1 " defined twice")
    val[$1] = $2
    next
}
FNR == 1 && ntemplates++ > 0 { print "" }
{
    line = $0; out = ""
    while (match(line, /@@[^@]+@@/)) {
        key = substr(line, RSTART + 2, RLENGTH - 4); fmt = ""
        if ((k = index(key, ":")) > 0) { fmt = "%" substr(key, k + 1); key = substr(key, 1, k - 1) }
        if (!(key in val)) fail(FILENAME ":" FNR ": no value for @@" key "@@")
        out = out substr(line, 1, RSTART - 1) (fmt == "" ? val[key] : sprintf(fmt, val[key]))
        line = substr(line, RSTART + RLENGTH)
    }
    print out line
}
END { if (err) exit 1 }
