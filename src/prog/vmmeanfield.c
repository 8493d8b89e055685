/* vmmeanfield - Appendix A mean field over a range of activities (Fig. 2c,d).
 *
 *   bin/vmmeanfield m=-1 ab_min=0 ab_max=3 ab_step=0.01 > meanfield.tsv
 *
 * For each activity ab = alpha beta on the grid, alpha = beta = -sqrt(ab)
 * (extensile, aligning parallel to stress), it prints the stable mean-field
 * state of src/meanfield/meanfield.h: q, s and the stretch lambda_x at fixed
 * cell area A0.  Output: '#' provenance lines, one header line, then one
 * tab-separated row per ab.  Exit 0 on success, 2 on bad input (one line on
 * stderr naming the key), 3 when the root finder fails (the message names
 * ab); nothing is printed to stdout before the whole table is solved. */
#include "meanfield.h"
#include "params.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *key;
    const char *def;
    const char *help;
} key_info_t;

static const key_info_t keys[] = {
    {"m", "-1", "intrinsic ordering coefficient m of Eq. 5"},
    {"ab_min", "0", "first activity alpha*beta (>= 0; alpha = beta = -sqrt(ab))"},
    {"ab_max", "3", "last activity alpha*beta"},
    {"ab_step", "0.01", "grid step (> 0); ignored when n is given"},
    {"n", "0", "number of grid points from ab_min to ab_max inclusive (0: use ab_step)"},
    {"Kp", "0.1", "perimeter rigidity"},
    {"P0", "-0.5", "target perimeter"},
    {"Ka", "1", "area rigidity (does not enter: the area is held at A0)"},
    {"A0", "1", "target (and held) cell area"},
    {NULL, NULL, NULL}};

enum { K_M, K_ABMIN, K_ABMAX, K_ABSTEP, K_N, K_KP, K_P0, K_KA, K_A0, K_COUNT };

static void usage(FILE *f)
{
    int i;
    fprintf(f,
            "usage: vmmeanfield [key=value ...]\n"
            "Mean-field q, s and lambda_x versus alpha*beta (paper Appendix A, Fig. 2c,d),\n"
            "alpha = beta = -sqrt(ab), cell area held at A0.  Prints a TSV to stdout.\n"
            "  key      default meaning\n");
    for (i = 0; keys[i].key; i++)
        fprintf(f, "  %-8s %-6s %s\n", keys[i].key, keys[i].def, keys[i].help);
}

/* Parse a finite double; 0 on success. */

/* Grid point i: ab_min + i step, computed afresh (no accumulated rounding);
 * with n given, the last point is ab_max exactly. */
static double grid_ab(const double *val, double step, long n, long i)
{
    if (val[K_N] != 0.0 && n > 1 && i == n - 1) return val[K_ABMAX];
    return val[K_ABMIN] + (double)i * step;
}

int main(int argc, char **argv)
{
    double val[K_COUNT];
    double step;
    long n, i;
    int a, k, rc;
    mf_params_t p;
    mf_state_t *st;

    for (k = 0; k < K_COUNT; k++) params_parse_double(keys[k].def, &val[k]);
    for (a = 1; a < argc; a++) {
        const char *eq = strchr(argv[a], '=');
        size_t klen;
        if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (!eq) {
            fprintf(stderr, "vmmeanfield: argument '%s': expected key=value\n", argv[a]);
            return 2;
        }
        klen = (size_t)(eq - argv[a]);
        for (k = 0; k < K_COUNT; k++)
            if (strlen(keys[k].key) == klen && strncmp(keys[k].key, argv[a], klen) == 0) break;
        if (k == K_COUNT) {
            const char *names[K_COUNT + 1], *near;
            char key[64];
            for (k = 0; k < K_COUNT; k++) names[k] = keys[k].key;
            names[K_COUNT] = NULL;
            snprintf(key, sizeof key, "%.*s", (int)(klen < 63 ? klen : 63), argv[a]);
            near = params_closest(key, names);
            if (near)
                fprintf(stderr, "vmmeanfield: %.*s: unknown key, did you mean %s? (see --help)\n",
                        (int)klen, argv[a], near);
            else
                fprintf(stderr, "vmmeanfield: %.*s: unknown key (see --help)\n", (int)klen,
                        argv[a]);
            return 2;
        }
        if (params_parse_double(eq + 1, &val[k]) != 0) {
            fprintf(stderr, "vmmeanfield: %s: '%s' is not a finite number\n", keys[k].key,
                    eq + 1);
            return 2;
        }
    }

    {
        int d1, d2;
        if (params_find_duplicate(argc - 1, argv + 1, &d1, &d2)) {
            fprintf(stderr, "vmmeanfield: %.*s: given twice ('%s' and '%s'); give it once\n",
                    (int)(strchr(argv[d1 + 1], '=') - argv[d1 + 1]), argv[d1 + 1], argv[d1 + 1],
                    argv[d2 + 1]);
            return 2;
        }
    }
    if (val[K_ABMIN] < 0.0) {
        fprintf(stderr, "vmmeanfield: ab_min: must be >= 0 (alpha = beta = -sqrt(ab))\n");
        return 2;
    }
    if (val[K_ABMAX] < val[K_ABMIN]) {
        fprintf(stderr, "vmmeanfield: ab_max: must be >= ab_min\n");
        return 2;
    }
    if (val[K_A0] <= 0.0) {
        fprintf(stderr, "vmmeanfield: A0: must be > 0\n");
        return 2;
    }
    if (val[K_KP] < 0.0) {
        fprintf(stderr, "vmmeanfield: Kp: must be >= 0\n");
        return 2;
    }
    if (val[K_N] != 0.0) {
        if (val[K_N] < 1.0 || val[K_N] > 1e7 || val[K_N] != floor(val[K_N])) {
            fprintf(stderr, "vmmeanfield: n: must be an integer in [1, 1e7]\n");
            return 2;
        }
        n = (long)val[K_N];
        if (n == 1 && val[K_ABMAX] != val[K_ABMIN]) {
            fprintf(stderr, "vmmeanfield: n: n=1 needs ab_max = ab_min\n");
            return 2;
        }
        step = n > 1 ? (val[K_ABMAX] - val[K_ABMIN]) / (double)(n - 1) : 0.0;
    } else {
        double span = val[K_ABMAX] - val[K_ABMIN];
        step = val[K_ABSTEP];
        if (!(step > 0.0)) {
            fprintf(stderr, "vmmeanfield: ab_step: must be > 0\n");
            return 2;
        }
        if (span / step > 1e7) {
            fprintf(stderr, "vmmeanfield: ab_step: more than 1e7 grid points\n");
            return 2;
        }
        /* the grid ends at ab_max when it is within 1e-9 steps of a grid point */
        n = (long)floor(span / step + 1e-9) + 1;
    }

    mf_params_default(&p);
    p.m = val[K_M];
    p.Kp = val[K_KP];
    p.P0 = val[K_P0];
    p.Ka = val[K_KA];
    p.A0 = val[K_A0];

    st = malloc((size_t)n * sizeof *st);
    if (!st) {
        fprintf(stderr, "vmmeanfield: out of memory for %ld grid points\n", n);
        return 1;
    }
    for (i = 0; i < n; i++) {
        double ab = grid_ab(val, step, n, i);
        p.alpha = p.beta = ab > 0.0 ? -sqrt(ab) : 0.0;
        rc = mf_solve(&p, &st[i]);
        if (rc != MF_OK) {
            fprintf(stderr, "vmmeanfield: ab=%.12g: %s\n", ab, mf_strerror(rc));
            free(st);
            return 3;
        }
    }

    printf("# program: vmmeanfield (paper Appendix A mean field, Fig. 2c,d)\n");
    printf("# parameters: m=%.12g Kp=%.12g P0=%.12g Ka=%.12g A0=%.12g ab_min=%.12g "
           "ab_max=%.12g ab_step=%.12g n=%ld\n",
           p.m, p.Kp, p.P0, p.Ka, p.A0, val[K_ABMIN], val[K_ABMAX], step, n);
    printf("# model: regular hexagon (two edges along x), area held at A0, "
           "alpha = beta = -sqrt(ab), Q = q/sqrt2 diag(1,-1)\n");
    printf("# solved: deviatoric total stress = 0 and dQ/dt = 0; "
           "nematic branch 2 q^2 = ab + m where ab + m > 0, else q = 0\n");
    printf("# columns: ab = alpha*beta; alpha, beta; q = |Q|; s = 2|Sxx| "
           "(cell shape anisotropy); lambda_x (lambda_y = 1/lambda_x); all dimensionless\n");
    printf("ab\talpha\tbeta\tq\ts\tlambda_x\n");
    for (i = 0; i < n; i++) {
        double ab = grid_ab(val, step, n, i);
        double al = ab > 0.0 ? -sqrt(ab) : 0.0;
        printf("%.12g\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\n", ab, al, al, st[i].q, st[i].s,
               st[i].lambda_x);
    }
    free(st);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "vmmeanfield: error writing stdout\n");
        return 1;
    }
    return 0;
}
