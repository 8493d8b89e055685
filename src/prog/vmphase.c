/* vmphase - the phase diagram from a grid of run summaries (Fig. 6, Fig. 1,
 * Table I), and power-law fits.
 *
 *   bin/vmphase states GRID.tsv [ref=REF.tsv] [q_min=.. v_min=.. T_min=.. dev_frac=..]
 *   bin/vmphase lines  GRID.tsv [ref=REF.tsv] [rules]
 *   bin/vmphase triple GRID.tsv [ref=REF.tsv] [rules]
 *   bin/vmphase powerlaw FILE.tsv x=COL y=COL
 *
 * GRID.tsv: '#' lines, a header, one row per grid point, with (at least) the
 * columns P0 alpha_beta q v T dev_sigma (data/fig6/grid.tsv); a column
 * run_ok, when present, marks rows other than 1 as points without data.
 * The rules and the lines are those of src/analysis/phase.h.
 * dev_ref(alpha_beta), the deepest solid's <|dev sigma_el|>, comes from the
 * rows of REF.tsv (default: GRID.tsv itself) at its lowest P0, linearly
 * interpolated in alpha_beta (NaN outside their range), so that a cut or a
 * line (panels f, g) can take it from the full grid.
 *
 *   states    every row of GRID as it is, then: state (1 iso_solid, 2 soft_solid,
 *             3 plastic_solid, 4 liquid, 5 gas, 6 iso_flowing, 0 none) state_name dev_ref dev_ratio
 *             and the cell of the point on a map (P0_lo P0_hi ab_lo ab_hi:
 *             halfway to the neighbouring grid values)
 *   lines     line P0 alpha_beta: the points of the lines IN, SP, L, G in that order
 *   triple    name P0 alpha_beta extrapolated: IN_L (isotropic solid, nematic
 *             solid, liquid) and IN_G (isotropic solid, liquid, gas); extrapolated
 *             is 0 (the lines cross), 1 (their extended end segments cross inside
 *             the grid), "outside" (they cross outside it: P0 and alpha_beta are
 *             NaN, the crossing is on a '#' line) or nan (no crossing)
 *   powerlaw  n p p_se A lnA_se rms x_min x_max: y = A x^p fitted on logs by
 *             gsl_fit_linear (src/analysis/powerfit.h); FILE may be - (stdin)
 *
 * Output: a '#' line naming the rules, the header, the rows.  Exit 0 ok, 2
 * bad input (one line on stderr), 1 other failure; nothing on stdout then. */
#include "params.h"
#include "phase.h"
#include "powerfit.h"
#include "thresholds.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- a TSV table: the header and the rows as text fields */
typedef struct {
    int ncol, nrow;
    char **head;
    char ***cell;     /* cell[r][c] */
    char **line;      /* the row as read */
} table_t;

static void table_free(table_t *t)
{
    int r, c;
    for (c = 0; c < t->ncol; c++) free(t->head[c]);
    for (r = 0; r < t->nrow; r++) {
        for (c = 0; c < t->ncol; c++) free(t->cell[r][c]);
        free(t->cell[r]);
        free(t->line[r]);
    }
    free(t->head);
    free(t->cell);
    free(t->line);
    memset(t, 0, sizeof *t);
}

static char *dup_str(const char *s)
{
    char *d = malloc(strlen(s) + 1);
    if (d) strcpy(d, s);
    return d;
}

/* split s (modified) at tabs into at most max fields; returns their number */
static int split_tabs(char *s, char **f, int max)
{
    int n = 0;
    char *p = s;
    for (;;) {
        char *tab = strchr(p, '\t');
        if (n < max) f[n] = p;
        n++;
        if (!tab) break;
        *tab = '\0';
        p = tab + 1;
    }
    return n;
}

#define MAX_COLS 256
#define MAX_LINE 65536

/* 0 ok, 2 bad input, 1 memory */
static int table_read(const char *path, table_t *t, char *err, int errlen)
{
    FILE *f = strcmp(path, "-") ? fopen(path, "r") : stdin;
    static char buf[MAX_LINE], copy[MAX_LINE];
    char *fld[MAX_COLS];
    int cap = 0, lineno = 0, rc = 0;
    memset(t, 0, sizeof *t);
    if (!f) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return 2;
    }
    while (fgets(buf, sizeof buf, f)) {
        size_t len = strlen(buf);
        int n, c;
        lineno++;
        while (len > 0 && (buf[len - 1] == '\n' || buf[len - 1] == '\r')) buf[--len] = '\0';
        if (buf[0] == '#' || len == 0) continue;
        strcpy(copy, buf);
        n = split_tabs(buf, fld, MAX_COLS);
        if (n > MAX_COLS) {
            snprintf(err, errlen, "%s:%d: more than %d columns", path, lineno, MAX_COLS);
            rc = 2;
            break;
        }
        if (!t->head) {
            t->ncol = n;
            if (!(t->head = calloc((size_t)n, sizeof *t->head))) { rc = 1; break; }
            for (c = 0; c < n; c++)
                if (!(t->head[c] = dup_str(fld[c]))) { rc = 1; break; }
            if (rc) break;
            continue;
        }
        if (n != t->ncol) {
            snprintf(err, errlen, "%s:%d: %d fields, the header has %d", path, lineno, n, t->ncol);
            rc = 2;
            break;
        }
        if (t->nrow == cap) {
            int nc = cap ? 2 * cap : 64;
            char ***cc = realloc(t->cell, (size_t)nc * sizeof *cc);
            char **ll;
            if (!cc) { rc = 1; break; }
            t->cell = cc;
            ll = realloc(t->line, (size_t)nc * sizeof *ll);
            if (!ll) { rc = 1; break; }
            t->line = ll;
            cap = nc;
        }
        t->cell[t->nrow] = calloc((size_t)n, sizeof **t->cell);
        t->line[t->nrow] = dup_str(copy);
        if (!t->cell[t->nrow] || !t->line[t->nrow]) {
            free(t->cell[t->nrow]);
            free(t->line[t->nrow]);
            rc = 1;
            break;
        }
        for (c = 0; c < n; c++) t->cell[t->nrow][c] = dup_str(fld[c]);
        t->nrow++;
        for (c = 0; c < n; c++)
            if (!t->cell[t->nrow - 1][c]) rc = 1;
        if (rc) break;
    }
    if (f != stdin) fclose(f);
    if (rc == 1) snprintf(err, errlen, "%s: out of memory", path);
    if (!rc && !t->head) {
        snprintf(err, errlen, "%s: no header line", path);
        rc = 2;
    }
    if (rc) table_free(t);
    return rc;
}

static int table_col(const table_t *t, const char *name)
{
    int c;
    for (c = 0; c < t->ncol; c++)
        if (!strcmp(t->head[c], name)) return c;
    return -1;
}

/* a number, or NaN for text such as "nan" or "-" */
static double num(const char *s)
{
    char *end;
    double v = strtod(s, &end);
    return (end == s || *end) ? NAN : v;
}

/* ---- keys */

static void usage(FILE *f)
{
    fprintf(f,
            "usage: vmphase states|lines|triple GRID.tsv [ref=REF.tsv] [q_min=" VM_STR(VM_Q_MIN) " v_min=" VM_STR(VM_V_MIN) " T_min=" VM_STR(VM_T_MIN) " dev_frac=" VM_STR(VM_DEV_FRAC) "]\n"
            "       vmphase powerlaw FILE.tsv x=COL y=COL\n"
            "\n"
            "The states and lines of the P0 x alpha beta phase diagram from a grid of run\n"
            "summaries (columns P0 alpha_beta q v T dev_sigma, optional run_ok), and power-law\n"
            "fits y = A x^p on logarithms (GSL gsl_fit_linear).\n"
            "\n"
            "rules (src/analysis/phase.h), in this order:\n"
            "  gas            T < T_min\n"
            "  iso_flowing    q < q_min and v >= v_min (not one of the paper's five states)\n"
            "  iso_solid      q < q_min\n"
            "  liquid         dev_sigma < dev_frac * dev_ref  (dev_ref: dev_sigma at the lowest P0 of REF.tsv\n"
            "                 (default GRID.tsv), same alpha_beta, linear in alpha_beta)\n"
            "  plastic_solid  v >= v_min\n"
            "  soft_solid     otherwise\n"
            "lines: IN (per P0, where q rises through q_min), SP (per P0, soft to plastic, log v\n"
            "through v_min), L (per alpha_beta, nematic solid to liquid, dev_sigma/dev_ref through\n"
            "dev_frac), G (per alpha_beta, T falls through T_min); triple: IN_L and IN_G, the\n"
            "crossings of those polylines (end segments extended if need be: extrapolated = 1;\n"
            "a crossing of the extended lines outside the grid is refused: extrapolated = outside).\n"
            "\n"
            "states:   the rows of GRID, then state state_name dev_ref dev_ratio P0_lo P0_hi ab_lo ab_hi\n"
            "lines:    line P0 alpha_beta\n"
            "triple:   name P0 alpha_beta extrapolated\n"
            "powerlaw: n p p_se A lnA_se rms x_min x_max (points with x or y <= 0 or NaN skipped)\n"
            "Exit 0 ok, 2 bad input, 1 other failure.\n");
}

/* ---- the grid of a table */
typedef struct {
    double *P0, *ab;
    phase_point_t *pt;
    int *row_of;        /* grid index -> table row (-1: none) */
    int *idx_of_row;    /* table row -> grid index */
    phase_grid_t g;
} grid_t;

static void grid_free(grid_t *G)
{
    free(G->P0);
    free(G->ab);
    free(G->pt);
    free(G->row_of);
    free(G->idx_of_row);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* the distinct values of v[0..n-1], sorted, into out; returns their number */
static int distinct(const double *v, int n, double *out)
{
    int i, m = 0;
    memcpy(out, v, (size_t)n * sizeof *v);
    qsort(out, (size_t)n, sizeof *out, cmp_double);
    for (i = 0; i < n; i++)
        if (m == 0 || out[i] != out[m - 1]) out[m++] = out[i];
    return m;
}

static int find_value(const double *v, int n, double x)
{
    int i;
    for (i = 0; i < n; i++)
        if (v[i] == x) return i;
    return -1;
}

/* dev_ref(alpha_beta) from the rows of ref at its lowest P0; NaN outside
 * their alpha_beta range */
typedef struct {
    int n;
    double *ab, *dev;
} devref_t;

static int devref_make(const table_t *t, const char *path, devref_t *d, char *err, int errlen)
{
    int cP0 = table_col(t, "P0"), cab = table_col(t, "alpha_beta"), cd = table_col(t, "dev_sigma");
    int cok = table_col(t, "run_ok"), r, i, j;
    double P0min = HUGE_VAL;
    d->n = 0;
    d->ab = d->dev = NULL;
    if (cP0 < 0 || cab < 0 || cd < 0) {
        snprintf(err, errlen, "%s: needs columns P0 alpha_beta dev_sigma", path);
        return 2;
    }
    d->ab = malloc((size_t)(t->nrow + 1) * sizeof *d->ab);
    d->dev = malloc((size_t)(t->nrow + 1) * sizeof *d->dev);
    if (!d->ab || !d->dev) {
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    for (r = 0; r < t->nrow; r++)
        if (num(t->cell[r][cP0]) < P0min) P0min = num(t->cell[r][cP0]);
    for (r = 0; r < t->nrow; r++) {
        double ab = num(t->cell[r][cab]), dv = num(t->cell[r][cd]);
        if (num(t->cell[r][cP0]) != P0min || isnan(ab) || isnan(dv)) continue;
        if (cok >= 0 && num(t->cell[r][cok]) != 1) continue;
        d->ab[d->n] = ab;
        d->dev[d->n] = dv;
        d->n++;
    }
    /* sort by alpha_beta (insertion: a few dozen rows) */
    for (i = 1; i < d->n; i++)
        for (j = i; j > 0 && d->ab[j - 1] > d->ab[j]; j--) {
            double a = d->ab[j], b = d->dev[j];
            d->ab[j] = d->ab[j - 1];
            d->dev[j] = d->dev[j - 1];
            d->ab[j - 1] = a;
            d->dev[j - 1] = b;
        }
    return 0;
}

static double devref_at(const devref_t *d, double ab)
{
    int i;
    for (i = 0; i < d->n; i++) {
        if (d->ab[i] == ab) return d->dev[i];
        if (i > 0 && d->ab[i - 1] < ab && ab < d->ab[i])
            return d->dev[i - 1] + (ab - d->ab[i - 1]) * (d->dev[i] - d->dev[i - 1]) / (d->ab[i] - d->ab[i - 1]);
    }
    return NAN;
}

static int grid_make(const table_t *t, const char *path, const devref_t *d, grid_t *G, char *err, int errlen)
{
    static const char *const need[] = {"P0", "alpha_beta", "q", "v", "T", "dev_sigma"};
    int col[6], cok = table_col(t, "run_ok"), r, k, n;
    double *tmp;
    memset(G, 0, sizeof *G);
    for (k = 0; k < 6; k++)
        if ((col[k] = table_col(t, need[k])) < 0) {
            snprintf(err, errlen, "%s: no column %s (needs P0 alpha_beta q v T dev_sigma)", path, need[k]);
            return 2;
        }
    if (t->nrow < 1) {
        snprintf(err, errlen, "%s: no rows", path);
        return 2;
    }
    tmp = malloc((size_t)t->nrow * sizeof *tmp);
    G->P0 = malloc((size_t)t->nrow * sizeof *G->P0);
    G->ab = malloc((size_t)t->nrow * sizeof *G->ab);
    G->idx_of_row = malloc((size_t)t->nrow * sizeof *G->idx_of_row);
    if (!tmp || !G->P0 || !G->ab || !G->idx_of_row) {
        free(tmp);
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    for (r = 0; r < t->nrow; r++) {
        tmp[r] = num(t->cell[r][col[0]]);
        if (isnan(tmp[r]) || isnan(num(t->cell[r][col[1]]))) {
            free(tmp);
            snprintf(err, errlen, "%s: row %d: P0 and alpha_beta must be numbers", path, r + 1);
            return 2;
        }
    }
    G->g.nP0 = distinct(tmp, t->nrow, G->P0);
    for (r = 0; r < t->nrow; r++) tmp[r] = num(t->cell[r][col[1]]);
    G->g.nab = distinct(tmp, t->nrow, G->ab);
    free(tmp);
    n = G->g.nP0 * G->g.nab;
    G->pt = calloc((size_t)n, sizeof *G->pt);
    G->row_of = malloc((size_t)n * sizeof *G->row_of);
    if (!G->pt || !G->row_of) {
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    for (k = 0; k < n; k++) {
        int ip = k % G->g.nP0, iab = k / G->g.nP0;
        G->row_of[k] = -1;
        G->pt[k].P0 = G->P0[ip];
        G->pt[k].ab = G->ab[iab];
        G->pt[k].q = G->pt[k].v = G->pt[k].T = G->pt[k].dev = NAN;
        G->pt[k].dev_ref = devref_at(d, G->ab[iab]);
    }
    for (r = 0; r < t->nrow; r++) {
        double P0 = num(t->cell[r][col[0]]), ab = num(t->cell[r][col[1]]);
        int i = find_value(G->P0, G->g.nP0, P0) + G->g.nP0 * find_value(G->ab, G->g.nab, ab);
        phase_point_t *p = &G->pt[i];
        if (G->row_of[i] >= 0) {
            snprintf(err, errlen, "%s: the point P0 = %g, alpha_beta = %g appears twice", path, P0, ab);
            return 2;
        }
        G->row_of[i] = r;
        G->idx_of_row[r] = i;
        p->q = num(t->cell[r][col[2]]);
        p->v = num(t->cell[r][col[3]]);
        p->T = num(t->cell[r][col[4]]);
        p->dev = num(t->cell[r][col[5]]);
        p->ok = !(cok >= 0 && num(t->cell[r][cok]) != 1) && !isnan(p->q) && !isnan(p->v) && !isnan(p->T) &&
                !isnan(p->dev);
    }
    G->g.P0 = G->P0;
    G->g.ab = G->ab;
    G->g.pt = G->pt;
    return 0;
}

/* halfway to the neighbours of v[i] (half a step beyond the ends; +-0 for one value) */
static void cell_edges(const double *v, int n, int i, double *lo, double *hi)
{
    double left = i > 0 ? v[i] - v[i - 1] : (n > 1 ? v[1] - v[0] : 0);
    double right = i + 1 < n ? v[i + 1] - v[i] : (n > 1 ? v[n - 1] - v[n - 2] : 0);
    *lo = v[i] - 0.5 * left;
    *hi = v[i] + 0.5 * right;
}

static void print_rules(const char *cmd, const phase_rules_t *R, const char *ref)
{
    printf("# vmphase %s: q_min=%g v_min=%g T_min=%g dev_frac=%g; dev_ref from the lowest-P0 rows of %s\n",
           cmd, R->q_min, R->v_min, R->T_min, R->dev_frac, ref);
}

static int cmd_powerlaw(int argc, char **argv)
{
    const char *xname = NULL, *yname = NULL;
    char err[512];
    table_t t;
    int i, cx, cy, rc;
    double *x, *y, xmin = HUGE_VAL, xmax = -HUGE_VAL;
    powerfit_t fit;
    for (i = 3; i < argc; i++) {
        if (!strncmp(argv[i], "x=", 2)) xname = argv[i] + 2;
        else if (!strncmp(argv[i], "y=", 2)) yname = argv[i] + 2;
        else {
            fprintf(stderr, "vmphase powerlaw: unknown argument '%s' (keys: x=COL y=COL)\n", argv[i]);
            return 2;
        }
    }
    if (!xname || !yname) {
        fprintf(stderr, "vmphase powerlaw: give x=COL and y=COL\n");
        return 2;
    }
    if ((rc = table_read(argv[2], &t, err, sizeof err))) {
        fprintf(stderr, "vmphase: %s\n", err);
        return rc;
    }
    cx = table_col(&t, xname);
    cy = table_col(&t, yname);
    if (cx < 0 || cy < 0) {
        fprintf(stderr, "vmphase powerlaw: %s: no column %s\n", argv[2], cx < 0 ? xname : yname);
        table_free(&t);
        return 2;
    }
    x = malloc((size_t)(t.nrow + 1) * sizeof *x);
    y = malloc((size_t)(t.nrow + 1) * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        table_free(&t);
        fprintf(stderr, "vmphase: out of memory\n");
        return 1;
    }
    for (i = 0; i < t.nrow; i++) {
        x[i] = num(t.cell[i][cx]);
        y[i] = num(t.cell[i][cy]);
        if (x[i] > 0 && y[i] > 0 && isfinite(x[i]) && isfinite(y[i])) {
            if (x[i] < xmin) xmin = x[i];
            if (x[i] > xmax) xmax = x[i];
        }
    }
    powerfit(x, y, t.nrow, &fit);
    if (fit.n == 0) xmin = xmax = NAN;
    printf("# vmphase powerlaw: %s = A %s^p, least squares on logarithms (gsl_fit_linear); p_se = sqrt(cov11)\n",
           yname, xname);
    printf("n\tp\tp_se\tA\tlnA_se\trms\tx_min\tx_max\n");
    printf("%d\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n", fit.n, fit.p, fit.p_se, fit.A, fit.lnA_se, fit.rms,
           xmin, xmax);
    free(x);
    free(y);
    table_free(&t);
    return 0;
}

int main(int argc, char **argv)
{
    const char *cmd, *path, *refpath = NULL;
    phase_rules_t R;
    table_t t, tref;
    devref_t d = {0, NULL, NULL};
    grid_t G;
    char err[512];
    int i, rc;
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        usage(stdout);
        return 0;
    }
    if (argc < 3) {
        usage(stderr);
        return 2;
    }
    cmd = argv[1];
    path = argv[2];
    if (!strcmp(cmd, "powerlaw")) return cmd_powerlaw(argc, argv);
    if (strcmp(cmd, "states") && strcmp(cmd, "lines") && strcmp(cmd, "triple")) {
        fprintf(stderr, "vmphase: unknown command '%s' (states, lines, triple, powerlaw)\n", cmd);
        return 2;
    }
    phase_rules_default(&R);
    for (i = 3; i < argc; i++) {
        const char *eq = strchr(argv[i], '=');
        double *target = NULL;
        if (eq && !strncmp(argv[i], "ref=", 4)) {
            refpath = eq + 1;
            continue;
        }
        if (eq && (size_t)(eq - argv[i]) == 5 && !strncmp(argv[i], "q_min", 5)) target = &R.q_min;
        else if (eq && (size_t)(eq - argv[i]) == 5 && !strncmp(argv[i], "v_min", 5)) target = &R.v_min;
        else if (eq && (size_t)(eq - argv[i]) == 5 && !strncmp(argv[i], "T_min", 5)) target = &R.T_min;
        else if (eq && (size_t)(eq - argv[i]) == 8 && !strncmp(argv[i], "dev_frac", 8)) target = &R.dev_frac;
        if (!target) {
            fprintf(stderr, "vmphase %s: unknown argument '%s' (keys: ref q_min v_min T_min dev_frac)\n", cmd, argv[i]);
            return 2;
        }
        if (params_parse_double(eq + 1, target) || *target < 0) {
            fprintf(stderr, "vmphase %s: %s: not a number >= 0\n", cmd, argv[i]);
            return 2;
        }
    }
    if ((rc = table_read(path, &t, err, sizeof err))) {
        fprintf(stderr, "vmphase: %s\n", err);
        return rc;
    }
    if (refpath) {
        if ((rc = table_read(refpath, &tref, err, sizeof err))) {
            fprintf(stderr, "vmphase: %s\n", err);
            table_free(&t);
            return rc;
        }
        rc = devref_make(&tref, refpath, &d, err, sizeof err);
        table_free(&tref);
    } else {
        rc = devref_make(&t, path, &d, err, sizeof err);
    }
    memset(&G, 0, sizeof G);
    if (!rc) rc = grid_make(&t, path, &d, &G, err, sizeof err);
    if (rc) {
        fprintf(stderr, "vmphase: %s\n", err);
        grid_free(&G);
        free(d.ab);
        free(d.dev);
        table_free(&t);
        return rc;
    }
    if (!strcmp(cmd, "states")) {
        int c;
        print_rules(cmd, &R, refpath ? refpath : path);
        for (c = 0; c < t.ncol; c++) printf("%s\t", t.head[c]);
        printf("state\tstate_name\tdev_ref\tdev_ratio\tP0_lo\tP0_hi\tab_lo\tab_hi\n");
        for (i = 0; i < t.nrow; i++) {
            int k = G.idx_of_row[i], ip = k % G.g.nP0, iab = k / G.g.nP0;
            const phase_point_t *p = &G.pt[k];
            phase_state_t s = phase_classify(p, &R);
            double x0, x1, y0, y1;
            cell_edges(G.P0, G.g.nP0, ip, &x0, &x1);
            cell_edges(G.ab, G.g.nab, iab, &y0, &y1);
            printf("%s\t%d\t%s\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n", t.line[i], (int)s, phase_state_name(s),
                   p->dev_ref, p->ok ? p->dev / p->dev_ref : NAN, x0, x1, y0, y1);
        }
    } else {
        int nmax = G.g.nP0 + G.g.nab + 2, l, n[PHASE_NLINES];
        phase_xy_t *pts = malloc((size_t)(PHASE_NLINES * nmax) * sizeof *pts);
        if (!pts) {
            fprintf(stderr, "vmphase: out of memory\n");
            rc = 1;
        } else {
            for (l = 0; l < PHASE_NLINES; l++) n[l] = phase_line(&G.g, &R, (phase_line_t)l, pts + l * nmax, nmax);
            print_rules(cmd, &R, refpath ? refpath : path);
            if (!strcmp(cmd, "lines")) {
                printf("line\tP0\talpha_beta\n");
                for (l = 0; l < PHASE_NLINES; l++)
                    for (i = 0; i < n[l]; i++)
                        printf("%s\t%.6g\t%.6g\n", phase_line_name((phase_line_t)l), pts[l * nmax + i].P0,
                               pts[l * nmax + i].ab);
            } else {
                static const phase_line_t other[2] = {PHASE_LINE_L, PHASE_LINE_G};
                static const char *const name[2] = {"IN_L", "IN_G"};
                printf("name\tP0\talpha_beta\textrapolated\n");
                for (i = 0; i < 2; i++) {
                    phase_xy_t x;
                    int ex = 0;
                    int found = phase_cross(pts + PHASE_LINE_IN * nmax, n[PHASE_LINE_IN], pts + other[i] * nmax,
                                            n[other[i]], &x, &ex);
                    if (found && ex && !phase_grid_contains(&G.g, x)) {
                        /* the extended end segments meet where no run was made */
                        printf("# %s: the extended lines cross at (%.6g, %.6g), outside the grid: not a result\n",
                               name[i], x.P0, x.ab);
                        printf("%s\tnan\tnan\toutside\n", name[i]);
                        continue;
                    }
                    printf("%s\t%.6g\t%.6g\t%s\n", name[i], x.P0, x.ab, found ? (ex ? "1" : "0") : "nan");
                }
            }
            free(pts);
        }
    }
    grid_free(&G);
    free(d.ab);
    free(d.dev);
    table_free(&t);
    return rc;
}
