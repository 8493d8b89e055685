#include "params.h"
#include "simd.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

const param_info_t params_table[] = {
    {"N", PT_INT, "1000", "number of cells (box side sqrt(N))"},
    {"Ka", PT_DOUBLE, "1", "area stiffness"},
    {"A0", PT_DOUBLE, "1", "target area"},
    {"Kp", PT_DOUBLE, "0.1", "perimeter stiffness"},
    {"P0", PT_DOUBLE, "-0.5", "target perimeter (target shape index, A0 = 1)"},
    {"alpha", PT_DOUBLE, "0", "active stress alpha Q (alpha < 0: extensile)"},
    {"beta", PT_DOUBLE, "0", "alignment of Q to elastic shear stress (beta < 0: parallel)"},
    {"m", PT_DOUBLE, "-1", "linear coefficient of the Q equation"},
    {"tau_q", PT_DOUBLE, "1", "relaxation time of Q"},
    {"nu", PT_DOUBLE, "1", "vertex friction"},
    {"align", PT_ALIGN, "neighbours",
     "stress average for alignment: neighbours (J and edge neighbours) or radius:n "
     "(centroids within n*1.075, n = 0 is J alone)"},
    {"align_weight", PT_WEIGHT, "area",
     "weights of the neighbourhood stress mean: area (the neighbourhood's own stress, "
     "sum A_K sigma_K / sum A_K) or equal (the plain mean over cells)"},
    {"dt", PT_DOUBLE, "0.02", "time step (forward Euler)"},
    {"t1_threshold", PT_DOUBLE, "0.01", "edges shorter than this are T1 candidates"},
    {"t1_new_len", PT_DOUBLE, "0.015", "length of the edge a T1 creates (> t1_threshold)"},
    {"t2_area", PT_DOUBLE, "0",
     "extrude (T2) a cell whose area falls below this (reduced to a triangle by T1s "
     "first); 0: never, and a cell that collapses is a numerical failure"},
    {"relax_ftol", PT_DOUBLE, "1e-6",
     "initial relaxation ends when the largest two-step mean vertex force, "
     "max_v |f_k + f_k+1|/2, is below this (forward Euler swings short edges with period 2)"},
    {"relax_tmax", PT_DOUBLE, "20000", "give up relaxing after this time (exit 3)"},
    {"relax_method", PT_RELAX, "auto",
     "initial relaxation: euler (the run's own overdamped dynamics), fire (FIRE, an "
     "inertial minimiser, far faster on the slow long-wavelength modes of large tissues; "
     "ends when the largest vertex force is below relax_ftol), or auto: euler up to "
     "N = 4000 (the tissues of the committed figure data), fire above"},
    {"relax_t2_area", PT_DOUBLE, "0.001",
     "during the initial relaxation, extrude (T2) a cell whose area falls below this "
     "(the tiny cells of a random Voronoi tissue collapse under the tension of P0 < 0); "
     "0: never"},
    {"seed", PT_ULONG, "1", "random seed of the initial Voronoi points"},
    {"init_lloyd", PT_INT, "0",
     "Lloyd iterations applied to the random points before the initial relaxation"},
    {"shear_dgamma", PT_DOUBLE, "0", "Lees-Edwards strain added every shear_every (0: no shear)"},
    {"shear_every", PT_DOUBLE, "100", "time between strain increments"},
    {"t_end", PT_DOUBLE, "100", "absolute end time (0: write the relaxed tissue only)"},
    {"frame_every", PT_DOUBLE, "10", "time between frames (dt: every step)"},
    {"series_every", PT_DOUBLE, "1", "time between rows of /series"},
    {"checkpoint_every", PT_DOUBLE, "1000",
     "time between checkpoints OUT.ckpt (0: none); rerunning the same command resumes from it"},
    {"out", PT_STRING, "run.h5",
     "output file (written as OUT.tmp, renamed when complete; see --help's file list)"},
    {"init", PT_STRING, "",
     "continue this vmsim file's run from its last frame (tissue, Q, time, strain); every "
     "model parameter comes from the file unless given here"},
    {"quiet", PT_INT, "0", "1: no progress line on stderr"},
    {"threads", PT_INT, "1",
     "threads of the step loop (OpenMP); the trajectory is bit-identical for every count"},
    {"simd", PT_SIMD, "auto",
     "vector instructions of the vectorised step kernels: auto (the widest this processor "
     "runs), base, avx2 or avx512; the trajectory is bit-identical for every choice"},
    {NULL, PT_INT, NULL, NULL},
};

static const param_info_t *find(const char *key)
{
    for (const param_info_t *q = params_table; q->key; q++)
        if (strcmp(q->key, key) == 0) return q;
    return NULL;
}

/* Address of the field behind a key. */
static void *field(params_t *p, const char *key)
{
#define F(name) if (strcmp(key, #name) == 0) return &p->name
    F(N); F(Ka); F(A0); F(Kp); F(P0); F(alpha); F(beta); F(m); F(tau_q); F(nu);
    F(dt); F(t1_threshold); F(t1_new_len); F(t2_area); F(relax_ftol); F(relax_tmax); F(relax_t2_area); F(seed);
    F(shear_dgamma); F(shear_every); F(t_end); F(frame_every); F(series_every);
    F(checkpoint_every); F(out); F(init); F(quiet); F(threads); F(init_lloyd);
#undef F
    if (strcmp(key, "align") == 0) return &p->align;
    if (strcmp(key, "align_weight") == 0) return &p->align_area_weights;
    if (strcmp(key, "relax_method") == 0) return &p->relax_method;
    if (strcmp(key, "simd") == 0) return &p->simd;
    return NULL;
}

void params_defaults(params_t *p)
{
    char err[256];
    memset(p, 0, sizeof *p);
    for (const param_info_t *q = params_table; q->key; q++)
        if (params_set(p, q->key, q->def, err, sizeof err) != 0) {
            /* the table's own defaults must parse */
            fprintf(stderr, "internal error: %s\n", err);
            abort();
        }
    p->inject_nan_step = -1;  /* the hidden testing key (params_set) */
}

int params_parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    double d = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(d)) return -1;
    *v = d;
    return 0;
}

static int parse_long(const char *s, long *v)
{
    char *end;
    errno = 0;
    long d = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE) return -1;
    *v = d;
    return 0;
}

int params_set(params_t *p, const char *key, const char *value, char *err, int errlen)
{
    if (strcmp(key, "inject_nan_step") == 0) {
        /* the testing hook of sim.h: a hidden key, in no table, help or file */
        long l;
        if (parse_long(value, &l) != 0) {
            snprintf(err, (size_t)errlen, "%s: '%s' is not an integer", key, value);
            return -1;
        }
        p->inject_nan_step = l;
        return 0;
    }
    const param_info_t *q = find(key);
    if (!q) {
        const char *names[64];
        int n = 0;
        for (const param_info_t *t = params_table; t->key && n < 63; t++) names[n++] = t->key;
        names[n] = NULL;
        const char *near = params_closest(key, names);
        if (near)
            snprintf(err, (size_t)errlen, "%s: unknown key, did you mean %s? (see --help)", key,
                     near);
        else
            snprintf(err, (size_t)errlen, "%s: unknown key (see --help)", key);
        return -1;
    }
    void *f = field(p, key);
    double d;
    long l;
    switch (q->type) {
    case PT_DOUBLE:
        if (params_parse_double(value, &d) != 0) {
            snprintf(err, (size_t)errlen, "%s: '%s' is not a finite number", key, value);
            return -1;
        }
        *(double *)f = d;
        return 0;
    case PT_INT:
    case PT_LONG:
    case PT_ULONG:
        if (parse_long(value, &l) != 0 || (q->type == PT_INT && (l < -2147483647L || l > 2147483647L))) {
            snprintf(err, (size_t)errlen, "%s: '%s' is not an integer", key, value);
            return -1;
        }
        if (q->type == PT_ULONG && l < 0) {
            snprintf(err, (size_t)errlen, "%s: '%s' must not be negative", key, value);
            return -1;
        }
        if (q->type == PT_INT) *(int *)f = (int)l;
        else if (q->type == PT_LONG) *(long *)f = l;
        else *(unsigned long *)f = (unsigned long)l;
        return 0;
    case PT_STRING:
        if (strlen(value) >= PARAMS_PATH_MAX) {
            snprintf(err, (size_t)errlen, "%s: value longer than %d characters", key,
                     PARAMS_PATH_MAX - 1);
            return -1;
        }
        strcpy((char *)f, value);
        return 0;
    case PT_ALIGN:
        if (strcmp(value, "neighbours") == 0 || strcmp(value, "neighbors") == 0) {
            p->align = ALIGN_NEIGHBOURS;
            p->align_n = 0;
            return 0;
        }
        if (strncmp(value, "radius:", 7) == 0 && parse_long(value + 7, &l) == 0 && l >= 0 &&
            l <= 10) {
            p->align = ALIGN_RADIUS;
            p->align_n = (int)l;
            return 0;
        }
        snprintf(err, (size_t)errlen, "%s: '%s' is not 'neighbours' or 'radius:n' (n = 0..10)",
                 key, value);
        return -1;
    case PT_WEIGHT:
        if (strcmp(value, "area") == 0 || strcmp(value, "equal") == 0) {
            p->align_area_weights = value[0] == 'a';
            return 0;
        }
        snprintf(err, (size_t)errlen, "%s: '%s' is not 'area' or 'equal'", key, value);
        return -1;
    case PT_RELAX:
        if (strcmp(value, "euler") == 0 || strcmp(value, "fire") == 0 || strcmp(value, "auto") == 0) {
            p->relax_method = value[0] == 'f' ? RELAX_FIRE : value[0] == 'e' ? RELAX_EULER : RELAX_AUTO;
            return 0;
        }
        snprintf(err, (size_t)errlen, "%s: '%s' is not 'euler', 'fire' or 'auto'", key, value);
        return -1;
    case PT_SIMD: {
        simd_level_t level;
        if (simd_parse(value, &level) == 0) {
            p->simd = (int)level;
            return 0;
        }
        snprintf(err, (size_t)errlen, "%s: '%s' is not 'auto', 'base', 'avx2' or 'avx512'", key,
                 value);
        return -1;
    }
    }
    return -1;
}

/* Edit distance (insertions, deletions, substitutions; case ignored) of
 * two short strings, or a large number when they are long. */
static int edit_distance(const char *a, const char *b)
{
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 62 || lb > 62) return 1000;
    int row[64];
    for (int j = 0; j <= lb; j++) row[j] = j;
    for (int i = 1; i <= la; i++) {
        int diag = row[0];
        row[0] = i;
        for (int j = 1; j <= lb; j++) {
            int up = row[j];
            int sub = diag + (tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]));
            int best = up + 1 < row[j - 1] + 1 ? up + 1 : row[j - 1] + 1;
            row[j] = sub < best ? sub : best;
            diag = up;
        }
    }
    return row[lb];
}

const char *params_closest(const char *key, const char *const *names)
{
    const char *best = NULL;
    int bd = 1000, kl = (int)strlen(key);
    /* a typo, not a different word: at most 2 edits, and fewer than the length */
    int limit = kl <= 3 ? 1 : 2;
    for (int i = 0; names[i]; i++) {
        int d = edit_distance(key, names[i]);
        if (d < bd) {
            bd = d;
            best = names[i];
        }
    }
    return bd <= limit && bd < kl ? best : NULL;
}

int params_find_duplicate(int argc, char **argv, int *first, int *second)
{
    for (int i = 0; i < argc; i++) {
        const char *ei = strchr(argv[i], '=');
        size_t li = ei ? (size_t)(ei - argv[i]) : strlen(argv[i]);
        for (int j = i + 1; j < argc; j++) {
            const char *ej = strchr(argv[j], '=');
            size_t lj = ej ? (size_t)(ej - argv[j]) : strlen(argv[j]);
            if (ei && ej && li == lj && strncmp(argv[i], argv[j], li) == 0) {
                *first = i;
                *second = j;
                return 1;
            }
        }
    }
    return 0;
}

int params_given(int argc, char **argv, const char *key)
{
    size_t kl = strlen(key);
    for (int i = 0; i < argc; i++)
        if (strncmp(argv[i], key, kl) == 0 && argv[i][kl] == '=') return 1;
    return 0;
}

int params_parse(params_t *p, int argc, char **argv, char *err, int errlen)
{
    for (int i = 0; i < argc; i++) {
        const char *eq = strchr(argv[i], '=');
        if (!eq || eq == argv[i]) {
            snprintf(err, (size_t)errlen, "%s: expected key=value", argv[i]);
            return -1;
        }
        char key[64];
        size_t kl = (size_t)(eq - argv[i]);
        if (kl >= sizeof key) {
            snprintf(err, (size_t)errlen, "%.40s...: unknown key", argv[i]);
            return -1;
        }
        memcpy(key, argv[i], kl);
        key[kl] = '\0';
        if (params_set(p, key, eq + 1, err, errlen) != 0) return -1;
    }
    int a, b;
    if (params_find_duplicate(argc, argv, &a, &b)) {
        int kl = (int)(strchr(argv[a], '=') - argv[a]);
        snprintf(err, (size_t)errlen, "%.*s: given twice ('%s' and '%s'); give it once", kl,
                 argv[a], argv[a], argv[b]);
        return -1;
    }
    return 0;
}

int params_validate(const params_t *p, char *err, int errlen)
{
#define BAD(key, ...) do { snprintf(err, (size_t)errlen, key ": " __VA_ARGS__); return -1; } while (0)
    if (p->N < 2) BAD("N", "must be at least 2 (got %d)", p->N);
    if (p->N > 10000000) BAD("N", "at most 10^7");
    if (!(p->dt > 0)) BAD("dt", "must be positive");
    if (!(p->Ka >= 0)) BAD("Ka", "must not be negative");
    if (!(p->Kp >= 0)) BAD("Kp", "must not be negative");
    if (!(p->A0 > 0)) BAD("A0", "must be positive");
    if (!(p->nu > 0)) BAD("nu", "must be positive");
    if (!(p->tau_q > 0)) BAD("tau_q", "must be positive");
    if (!(p->t1_threshold >= 0)) BAD("t1_threshold", "must not be negative");
    if (!(p->t1_new_len > p->t1_threshold)) BAD("t1_new_len", "must exceed t1_threshold");
    if (!(p->t2_area >= 0)) BAD("t2_area", "must not be negative");
    if (!(p->relax_ftol > 0)) BAD("relax_ftol", "must be positive");
    if (!(p->relax_tmax >= 0)) BAD("relax_tmax", "must not be negative");
    if (!(p->relax_t2_area >= 0)) BAD("relax_t2_area", "must not be negative");
    if (!(p->t_end >= 0)) BAD("t_end", "must not be negative");
    if (!(p->frame_every > 0)) BAD("frame_every", "must be positive");
    if (!(p->series_every > 0)) BAD("series_every", "must be positive");
    if (!(p->shear_every > 0)) BAD("shear_every", "must be positive");
    if (!(p->checkpoint_every >= 0)) BAD("checkpoint_every", "must not be negative (0: none)");
    /* every clock of the run counts steps in a long: keep them far from
     * overflow (and from the 2^53 where t0 + k dt stops being exact) */
    const char *clocks[5] = {"t_end", "frame_every", "series_every", "shear_every",
                             "checkpoint_every"};
    const double tv[5] = {p->t_end, p->frame_every, p->series_every, p->shear_every,
                          p->checkpoint_every};
    for (int i = 0; i < 5; i++)
        if (!(tv[i] / p->dt <= PARAMS_MAX_STEPS)) {
            snprintf(err, (size_t)errlen, "%s: %g is %.3g steps of dt = %g; at most %.0e",
                     clocks[i], tv[i], tv[i] / p->dt, p->dt, PARAMS_MAX_STEPS);
            return -1;
        }
    if (p->out[0] == '\0') BAD("out", "must name a file");
    if (p->quiet != 0 && p->quiet != 1) BAD("quiet", "must be 0 or 1");
    if (p->init_lloyd < 0 || p->init_lloyd > 1000) BAD("init_lloyd", "must be 0..1000");
    if (p->threads < 1 || p->threads > 256) BAD("threads", "must be 1..256");
    if (!simd_available((simd_level_t)p->simd))
        BAD("simd", "this processor (or build) does not run %s; the widest it runs is %s",
            simd_name((simd_level_t)p->simd), simd_name(simd_best()));
#undef BAD
    return 0;
}

void params_format(const params_t *p, const char *key, char *buf, int buflen)
{
    const param_info_t *q = find(key);
    void *f = field((params_t *)(size_t)p, key);  /* read only */
    if (!q) {
        buf[0] = '\0';
        return;
    }
    switch (q->type) {
    case PT_DOUBLE: snprintf(buf, (size_t)buflen, "%.17g", *(double *)f); break;
    case PT_INT: snprintf(buf, (size_t)buflen, "%d", *(int *)f); break;
    case PT_LONG: snprintf(buf, (size_t)buflen, "%ld", *(long *)f); break;
    case PT_ULONG: snprintf(buf, (size_t)buflen, "%lu", *(unsigned long *)f); break;
    case PT_STRING: snprintf(buf, (size_t)buflen, "%s", (const char *)f); break;
    case PT_ALIGN:
        if (p->align == ALIGN_NEIGHBOURS) snprintf(buf, (size_t)buflen, "neighbours");
        else snprintf(buf, (size_t)buflen, "radius:%d", p->align_n);
        break;
    case PT_WEIGHT: snprintf(buf, (size_t)buflen, p->align_area_weights ? "area" : "equal"); break;
    case PT_RELAX:
        snprintf(buf, (size_t)buflen, "%s",
                 p->relax_method == RELAX_FIRE ? "fire" : p->relax_method == RELAX_EULER ? "euler" : "auto");
        break;
    case PT_SIMD: snprintf(buf, (size_t)buflen, "%s", simd_name((simd_level_t)p->simd)); break;
    }
}

int params_type_is_text(param_type_t type)
{
    return !(type == PT_INT || type == PT_LONG || type == PT_ULONG || type == PT_DOUBLE);
}

int params_numeric(const params_t *p, const char *key, double *value)
{
    const param_info_t *q = find(key);
    void *f = field((params_t *)(size_t)p, key);
    if (!q) return 0;
    switch (q->type) {
    case PT_DOUBLE: *value = *(double *)f; return 1;
    case PT_INT: *value = *(int *)f; return 1;
    case PT_LONG: *value = (double)*(long *)f; return 1;
    case PT_ULONG: *value = (double)*(unsigned long *)f; return 1;
    default: *value = 0; return 0;
    }
}

void params_print_help(FILE *f, const char *program, const char *summary)
{
    fprintf(f, "usage: %s key=value ...\n%s\n\nkeys (default):\n", program, summary);
    for (const param_info_t *q = params_table; q->key; q++)
        fprintf(f, "  %-16s %-12s %s\n", q->key, q->def[0] ? q->def : "''", q->help);
}
