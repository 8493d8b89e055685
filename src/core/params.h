/* params.h - every run parameter, its command-line key, default and meaning.
 *
 * One table (params.c) drives parsing of key=value arguments, --help, and
 * the root attributes of the HDF5 output, so the three never disagree. */
#ifndef VM_PARAMS_H
#define VM_PARAMS_H

#include <stdio.h>

#define PARAMS_PATH_MAX 1024
#define PARAMS_MAX_STEPS 1e15  /* largest step count of any clock (t_end/dt, ...) */
#define R0_HEX 1.075   /* centroid distance of the regular hexagonal tissue (Appendix B) */

typedef enum { ALIGN_NEIGHBOURS = 0, ALIGN_RADIUS = 1 } align_mode_t;
/* Initial relaxation.  Auto keeps forward Euler, which made every committed
 * tissue (N <= 4000), and takes FIRE above, where Euler is too slow (N = 4e4
 * ran out of relax_tmax = 2e4 at relax_ftol = 1e-6; FIRE: 110 s). */
enum { RELAX_EULER = 0, RELAX_FIRE = 1, RELAX_AUTO = -1 };
#define RELAX_AUTO_MAX_N 4000

typedef struct {
    /* model (paper Eqs. 1-7) */
    int N;
    double Ka, A0, Kp, P0;
    double alpha, beta, m, tau_q, nu;
    align_mode_t align;
    int align_n;               /* radius mode: disk of radius align_n * R0_HEX */
    int align_area_weights;    /* 1: neighbourhood mean weighted by cell area */
    /* numerics */
    double dt, t1_threshold, t1_new_len;
    double t2_area;            /* triangles below this area are extruded (0: never) */
    double relax_ftol, relax_tmax;
    double relax_t2_area;      /* T2 threshold during the initial relaxation (0: never) */
    int relax_method;          /* initial relaxation (sim_relax): RELAX_EULER, RELAX_FIRE,
                                  or RELAX_AUTO (Euler up to RELAX_AUTO_MAX_N cells) */
    unsigned long seed;
    int init_lloyd;            /* Lloyd iterations of the initial Voronoi points */
    /* shear protocol (Appendix C) */
    double shear_dgamma, shear_every;
    /* run control and output */
    double t_end, frame_every, series_every;
    double checkpoint_every;   /* time between checkpoints (0: none) */
    char out[PARAMS_PATH_MAX], init[PARAMS_PATH_MAX];
    int quiet;
    int threads;               /* OpenMP threads of the step loop */
    int simd;                  /* vector level of the vectorised kernels (simd.h:
                                  SIMD_AUTO, SIMD_BASE, ...); same bits for each */
    long inject_nan_step;      /* testing hook: poison vertex 0 at this step (-1: never);
                                  a hidden key inject_nan_step=K, not in params_table, so
                                  not in --help nor in the file's attributes */
} params_t;

typedef enum { PT_INT, PT_LONG, PT_ULONG, PT_DOUBLE, PT_STRING, PT_ALIGN, PT_WEIGHT, PT_RELAX, PT_SIMD } param_type_t;

typedef struct {
    const char *key;
    param_type_t type;
    const char *def;           /* default as text */
    const char *help;
} param_info_t;

/* 1 when a key of this type is written and read as text (HDF5 string
 * attribute), 0 when as a number. */
int params_type_is_text(param_type_t type);

/* The table, terminated by a NULL key. */
extern const param_info_t params_table[];

/* Fill p with every default. */
void params_defaults(params_t *p);

/* Set one key from text.  Returns 0, or -1 with one line in err naming the
 * key and what is wrong (unknown key, malformed or non-finite number). */
int params_set(params_t *p, const char *key, const char *value, char *err, int errlen);

/* Parse "key=value" arguments.  Returns 0 or -1 with err: an unknown key
 * (with "did you mean" when one is close), a bad value, or a key given
 * twice. */
int params_parse(params_t *p, int argc, char **argv, char *err, int errlen);

/* 1 when some argument is "key=...". */
int params_given(int argc, char **argv, const char *key);

/* The first key given twice among key=value arguments: 1 with the two
 * argument indices, else 0.  For every program's command line. */
int params_find_duplicate(int argc, char **argv, int *first, int *second);

/* The name in the NULL-terminated list closest to key, if it is a likely
 * typo of it (at most two edits, case ignored), else NULL. */
const char *params_closest(const char *key, const char *const *names);

/* Check ranges and combinations (N >= 2, dt > 0, ...). 0 or -1 with err. */
int params_validate(const params_t *p, char *err, int errlen);

/* The value of key in p as text (for attributes and logs); "align" gives
 * "neighbours" or "radius:n". */
void params_format(const params_t *p, const char *key, char *buf, int buflen);

/* Numeric value of a numeric key (0 for strings); returns 1 if numeric. */
int params_numeric(const params_t *p, const char *key, double *value);

void params_print_help(FILE *f, const char *program, const char *summary);

/* s as a whole finite double (strtod, nothing left over, no overflow):
 * 0 and *v, or -1 (v untouched).  The one number parser of every program. */
int params_parse_double(const char *s, double *v);

#endif
