/* vmtsvcmp - compare a figure's TSV with its reference, column by column.
 *
 *   bin/vmtsvcmp ref=data/reference/quick/fig2/x.tsv new=/tmp/x.tsv tol.q=1e-3 tol.v=0:0.05
 *
 * The regression gate (tests/figures.sh) uses it.  Lines starting with '#'
 * (provenance: commit, date, command) are ignored.  The first other line is
 * the header and must be identical.  Then row by row, field by field: two
 * numbers a (reference) and b (new) agree when |b - a| <= abs + rel |a|
 * (NaN agrees with NaN, inf with the same inf); anything else must match as
 * text; blank lines (gnuplot block separators) must match blank lines.
 * Tolerances: tol=ABS[:REL] for every column (default 0, i.e. exact), and
 * tol.NAME=ABS[:REL] for column NAME.
 * Exit 0 when the files agree, 1 when they differ (the first differences and
 * each column's largest deviation are printed to stdout), 2 on bad
 * arguments or an unreadable file (one line on stderr). */
#include "params.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_COLS 256
#define MAX_TOLS 64
#define MAX_SHOWN 5

typedef struct {
    char **line;
    long n;
} lines_t;

typedef struct {
    char name[128];
    double abs, rel;
    int used;
} tol_t;

static void free_lines(lines_t *L)
{
    long i;
    for (i = 0; i < L->n; i++) free(L->line[i]);
    free(L->line);
    L->line = NULL;
    L->n = 0;
}

/* Read the non-comment lines of a file (trailing newline and CR removed). */
static int read_lines(const char *path, lines_t *L)
{
    FILE *f = fopen(path, "r");
    char buf[4096];
    char *cur = NULL;
    size_t len = 0;
    long cap = 0;
    L->line = NULL;
    L->n = 0;
    if (!f) return -1;
    while (fgets(buf, sizeof buf, f)) {
        size_t bl = strlen(buf);
        char *tmp = realloc(cur, len + bl + 1);
        if (!tmp) {
            free(cur);
            fclose(f);
            return -1;
        }
        cur = tmp;
        memcpy(cur + len, buf, bl + 1);
        len += bl;
        if (len == 0 || cur[len - 1] != '\n') {
            if (!feof(f)) continue;   /* a line longer than buf */
        }
        while (len > 0 && (cur[len - 1] == '\n' || cur[len - 1] == '\r')) cur[--len] = '\0';
        if (cur[0] == '#') {
            len = 0;
            continue;
        }
        if (L->n == cap) {
            char **t2;
            cap = cap ? 2 * cap : 256;
            t2 = realloc(L->line, (size_t)cap * sizeof *t2);
            if (!t2) {
                free(cur);
                fclose(f);
                return -1;
            }
            L->line = t2;
        }
        L->line[L->n++] = cur;
        cur = NULL;
        len = 0;
    }
    free(cur);
    if (ferror(f)) {
        fclose(f);
        return -1;
    }
    fclose(f);
    return 0;
}

/* Split s in place at tabs; returns the number of fields (at most max). */
static int split_tabs(char *s, char **field, int max)
{
    int n = 0;
    field[n++] = s;
    for (; *s; s++) {
        if (*s == '\t') {
            *s = '\0';
            if (n == max) return -1;
            field[n++] = s + 1;
        }
    }
    return n;
}

static int parse_number(const char *s, double *v)
{
    char *end;
    if (*s == '\0') return 0;
    errno = 0;
    *v = strtod(s, &end);
    return *end == '\0';
}

static int parse_tol(const char *s, double *a, double *r)
{
    char *end;
    errno = 0;
    *a = strtod(s, &end);
    *r = 0.0;
    if (end == s || !(*a >= 0.0) || !isfinite(*a)) return -1;
    if (*end == ':') {
        const char *s2 = end + 1;
        *r = strtod(s2, &end);
        if (end == s2 || !(*r >= 0.0) || !isfinite(*r)) return -1;
    }
    return *end == '\0' ? 0 : -1;
}

/* 1 when reference a and new b agree within abs + rel |a|. */
static int numbers_agree(double a, double b, double tabs, double trel, double *dev)
{
    if (isnan(a) || isnan(b)) {
        *dev = (isnan(a) && isnan(b)) ? 0.0 : INFINITY;
        return isnan(a) && isnan(b);
    }
    if (isinf(a) || isinf(b)) {
        *dev = a == b ? 0.0 : INFINITY;
        return a == b;
    }
    *dev = fabs(b - a);
    return *dev <= tabs + trel * fabs(a);
}

int main(int argc, char **argv)
{
    const char *ref = NULL, *neu = NULL;
    tol_t tols[MAX_TOLS];
    int ntol = 0, a, c, ncol, nbad = 0;
    double def_abs = 0.0, def_rel = 0.0;
    double col_abs[MAX_COLS], col_rel[MAX_COLS], col_max[MAX_COLS];
    long col_bad[MAX_COLS];
    char *hr[MAX_COLS], *hn[MAX_COLS];
    lines_t R, Nw;
    long i;

    for (a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--help") == 0) {
            printf("usage: vmtsvcmp ref=FILE new=FILE [tol=ABS[:REL]] [tol.COLUMN=ABS[:REL]] ...\n"
                   "Compare two TSVs ('#' lines ignored, header must match): numbers agree\n"
                   "when |new - ref| <= ABS + REL |ref|; default tolerance 0 (exact).\n"
                   "Exit 0 agree, 1 differ, 2 bad input.\n");
            return 0;
        }
        if (strncmp(argv[a], "ref=", 4) == 0) {
            ref = argv[a] + 4;
        } else if (strncmp(argv[a], "new=", 4) == 0) {
            neu = argv[a] + 4;
        } else if (strncmp(argv[a], "tol=", 4) == 0) {
            if (parse_tol(argv[a] + 4, &def_abs, &def_rel) != 0) {
                fprintf(stderr, "vmtsvcmp: tol: '%s' is not ABS[:REL] with ABS, REL >= 0\n",
                        argv[a] + 4);
                return 2;
            }
        } else if (strncmp(argv[a], "tol.", 4) == 0 && strchr(argv[a], '=')) {
            const char *eq = strchr(argv[a], '=');
            size_t kl = (size_t)(eq - argv[a] - 4);
            if (ntol == MAX_TOLS || kl == 0 || kl >= sizeof tols[0].name) {
                fprintf(stderr, "vmtsvcmp: %.*s: bad or too many column tolerances\n",
                        (int)(eq - argv[a]), argv[a]);
                return 2;
            }
            memcpy(tols[ntol].name, argv[a] + 4, kl);
            tols[ntol].name[kl] = '\0';
            tols[ntol].used = 0;
            if (parse_tol(eq + 1, &tols[ntol].abs, &tols[ntol].rel) != 0) {
                fprintf(stderr, "vmtsvcmp: tol.%s: '%s' is not ABS[:REL] with ABS, REL >= 0\n",
                        tols[ntol].name, eq + 1);
                return 2;
            }
            ntol++;
        } else {
            static const char *const names[] = {"ref", "new", "tol", NULL};
            char key[64];
            const char *eq = strchr(argv[a], '='), *near;
            size_t kl = eq ? (size_t)(eq - argv[a]) : strlen(argv[a]);
            snprintf(key, sizeof key, "%.*s", (int)(kl < 63 ? kl : 63), argv[a]);
            near = params_closest(key, names);
            if (near)
                fprintf(stderr, "vmtsvcmp: argument '%s': unknown key, did you mean %s? (see --help)\n",
                        argv[a], near);
            else
                fprintf(stderr, "vmtsvcmp: argument '%s': unknown key (see --help)\n", argv[a]);
            return 2;
        }
    }
    {
        int d1, d2;
        if (params_find_duplicate(argc - 1, argv + 1, &d1, &d2)) {
            fprintf(stderr, "vmtsvcmp: %.*s: given twice ('%s' and '%s'); give it once\n",
                    (int)(strchr(argv[d1 + 1], '=') - argv[d1 + 1]), argv[d1 + 1], argv[d1 + 1],
                    argv[d2 + 1]);
            return 2;
        }
    }
    if (!ref || !neu) {
        fprintf(stderr, "vmtsvcmp: %s: missing (ref=FILE new=FILE)\n", ref ? "new" : "ref");
        return 2;
    }
    if (read_lines(ref, &R) != 0) {
        fprintf(stderr, "vmtsvcmp: ref: cannot read %s\n", ref);
        return 2;
    }
    if (read_lines(neu, &Nw) != 0) {
        fprintf(stderr, "vmtsvcmp: new: cannot read %s\n", neu);
        free_lines(&R);
        return 2;
    }
    if (R.n == 0) {
        fprintf(stderr, "vmtsvcmp: ref: %s has no header line\n", ref);
        free_lines(&R);
        free_lines(&Nw);
        return 2;
    }

    ncol = split_tabs(R.line[0], hr, MAX_COLS);
    if (ncol < 0) {
        fprintf(stderr, "vmtsvcmp: ref: more than %d columns\n", MAX_COLS);
        free_lines(&R);
        free_lines(&Nw);
        return 2;
    }
    if (Nw.n == 0 || split_tabs(Nw.line[0], hn, MAX_COLS) != ncol) {
        printf("  header differs: %s has %s columns than %s\n", neu,
               Nw.n == 0 ? "no" : "a different number of", ref);
        free_lines(&R);
        free_lines(&Nw);
        return 1;
    }
    for (c = 0; c < ncol; c++) {
        int t;
        if (strcmp(hr[c], hn[c]) != 0) {
            printf("  header differs at column %d: ref '%s', new '%s'\n", c + 1, hr[c], hn[c]);
            free_lines(&R);
            free_lines(&Nw);
            return 1;
        }
        col_abs[c] = def_abs;
        col_rel[c] = def_rel;
        col_max[c] = 0.0;
        col_bad[c] = 0;
        for (t = 0; t < ntol; t++)
            if (strcmp(tols[t].name, hr[c]) == 0) {
                col_abs[c] = tols[t].abs;
                col_rel[c] = tols[t].rel;
                tols[t].used = 1;
            }
    }
    for (a = 0; a < ntol; a++)
        if (!tols[a].used) {
            fprintf(stderr, "vmtsvcmp: tol.%s: no such column in %s\n", tols[a].name, ref);
            free_lines(&R);
            free_lines(&Nw);
            return 2;
        }

    if (R.n != Nw.n) {
        printf("  %ld data lines in %s, %ld in reference %s\n", Nw.n - 1, neu, R.n - 1, ref);
        nbad++;
    }
    for (i = 1; i < R.n && i < Nw.n; i++) {
        char *fr[MAX_COLS], *fn[MAX_COLS];
        int nr, nn;
        if (R.line[i][0] == '\0' || Nw.line[i][0] == '\0') {
            if (R.line[i][0] != Nw.line[i][0]) {
                if (nbad++ < MAX_SHOWN) printf("  data line %ld: blank in one file only\n", i);
            }
            continue;
        }
        nr = split_tabs(R.line[i], fr, MAX_COLS);
        nn = split_tabs(Nw.line[i], fn, MAX_COLS);
        if (nr != ncol || nn != ncol) {
            if (nbad++ < MAX_SHOWN)
                printf("  data line %ld: %d fields (ref %d, header %d)\n", i, nn, nr, ncol);
            continue;
        }
        for (c = 0; c < ncol; c++) {
            double x, y, dev;
            int ok;
            if (parse_number(fr[c], &x) && parse_number(fn[c], &y)) {
                ok = numbers_agree(x, y, col_abs[c], col_rel[c], &dev);
                if (dev > col_max[c]) col_max[c] = dev;
            } else {
                ok = strcmp(fr[c], fn[c]) == 0;
                if (!ok) col_max[c] = INFINITY;
            }
            if (!ok) {
                col_bad[c]++;
                if (nbad++ < MAX_SHOWN)
                    printf("  data line %ld, column %s: ref %s, new %s (tolerance %g + %g|ref|)\n",
                           i, hr[c], fr[c], fn[c], col_abs[c], col_rel[c]);
            }
        }
    }
    if (nbad) {
        printf("  %d difference(s); per column: largest |new - ref| (tolerance), rows outside\n",
               nbad);
        for (c = 0; c < ncol; c++)
            printf("    %-16s %-12.4g (%g + %g|ref|) %ld\n", hr[c], col_max[c], col_abs[c],
                   col_rel[c], col_bad[c]);
    }
    free_lines(&R);
    free_lines(&Nw);
    return nbad ? 1 : 0;
}
