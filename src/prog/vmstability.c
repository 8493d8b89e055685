/* vmstability - the critical edge length of the forward-Euler step.
 *
 *   bin/vmstability [P0=-0.5,1,2] [dt=0.005,0.01,0.02,0.04] [Kp=0.1] [Ka=1] [nu=1]
 *
 * For every P0 and dt of the lists, the length l_c below which an edge of
 * a regular hexagonal tissue (area A0 = 1) makes the Euler step unstable,
 * measured from the largest eigenvalue of the energy's Hessian, beside the
 * closed-form estimate T dt / nu (src/analysis/stability.h).  TSV on
 * stdout: '#' lines, a header, one row per (P0, dt).  Exit 0 ok, 2 bad
 * input (one line naming the key), 3 when a measurement fails. */
#include "stability.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LIST_MAX 32

/* Parse a comma-separated list of finite numbers; count or -1. */
static int parse_list(const char *s, double *v)
{
    int n = 0;
    const char *q = s;
    while (*q) {
        char *end;
        errno = 0;
        double x = strtod(q, &end);
        if (end == q || errno == ERANGE || !isfinite(x) || n == LIST_MAX) return -1;
        v[n++] = x;
        if (*end == ',') end++;
        else if (*end != '\0') return -1;
        q = end;
    }
    return n;
}

int main(int argc, char **argv)
{
    const char *keys[] = {"P0", "dt", "Kp", "Ka", "nu"};
    const char *vals[] = {"-0.5,1,2", "0.005,0.01,0.02,0.04", "0.1", "1", "1"};
    int seen[5] = {0};
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            printf("usage: vmstability [P0=LIST] [dt=LIST] [Kp=X] [Ka=X] [nu=X]\n"
                   "Critical edge length of the forward-Euler step on a hexagonal tissue:\n"
                   "measured l_c (largest Hessian eigenvalue = 2 nu/dt) and the estimate T dt/nu.\n"
                   "Defaults: P0=%s dt=%s Kp=%s Ka=%s nu=%s\n",
                   vals[0], vals[1], vals[2], vals[3], vals[4]);
            return 0;
        }
        const char *eq = strchr(argv[i], '=');
        int k = -1;
        for (int j = 0; eq && j < 5; j++)
            if (strlen(keys[j]) == (size_t)(eq - argv[i]) && strncmp(argv[i], keys[j], (size_t)(eq - argv[i])) == 0)
                k = j;
        if (k < 0) {
            fprintf(stderr, "vmstability: unknown argument '%s' (keys: P0 dt Kp Ka nu)\n", argv[i]);
            return 2;
        }
        if (seen[k]++) {
            fprintf(stderr, "vmstability: %s given twice\n", keys[k]);
            return 2;
        }
        vals[k] = eq + 1;
    }
    double P0[LIST_MAX], dt[LIST_MAX], one[LIST_MAX];
    int nP = parse_list(vals[0], P0), nd = parse_list(vals[1], dt);
    if (nP < 1) { fprintf(stderr, "vmstability: P0: expected a list of numbers\n"); return 2; }
    if (nd < 1) { fprintf(stderr, "vmstability: dt: expected a list of numbers\n"); return 2; }
    for (int i = 0; i < nd; i++)
        if (!(dt[i] > 0)) { fprintf(stderr, "vmstability: dt: must be positive\n"); return 2; }
    mech_params_t p = {1.0, 1.0, 0.1, 0.0};
    double nu = 1.0;
    for (int k = 2; k < 5; k++) {
        if (parse_list(vals[k], one) != 1 || !(one[0] > 0)) {
            fprintf(stderr, "vmstability: %s: expected one positive number\n", keys[k]);
            return 2;
        }
        if (k == 2) p.Kp = one[0];
        if (k == 3) p.Ka = one[0];
        if (k == 4) nu = one[0];
    }
    /* measure everything before printing anything */
    stab_result_t *r = malloc(sizeof *r * (size_t)(nP * nd));
    if (!r) { fprintf(stderr, "vmstability: out of memory\n"); return 1; }
    char err[256];
    for (int i = 0; i < nP; i++)
        for (int j = 0; j < nd; j++) {
            p.P0 = P0[i];
            if (stab_critical_length(&p, dt[j], nu, &r[i * nd + j], err, sizeof err) != 0) {
                fprintf(stderr, "vmstability: P0 = %g, dt = %g: %s\n", P0[i], dt[j], err);
                free(r);
                return 3;
            }
        }
    printf("# critical edge length of the forward-Euler step (src/analysis/stability.h):\n"
           "# hexagonal tissue of 6 x 4 cells, A0 = 1, Ka = %g, Kp = %g, nu = %g, no activity;\n"
           "# l_c: largest eigenvalue of the Hessian of E = 2 nu / dt; estimate = T dt / nu,\n"
           "# T = Kp (P_c + P_d - 2 P0) the short edge's tension at l_c\n", p.Ka, p.Kp, nu);
    printf("P0\tdt\tT\tl_c\testimate\tratio\n");
    for (int i = 0; i < nP; i++)
        for (int j = 0; j < nd; j++) {
            const stab_result_t *q = &r[i * nd + j];
            printf("%g\t%g\t%.6f\t%.6f\t%.6f\t%.4f\n", P0[i], dt[j], q->tension, q->l_c,
                   q->estimate, q->l_c / q->estimate);
        }
    free(r);
    return 0;
}
