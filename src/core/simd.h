/* simd.h - which vector instructions the step's vectorised kernels use.
 *
 * A kernel may be compiled more than once from one C body: for the build's
 * baseline (SSE2 on x86-64) and, on x86-64 with GCC, for x86-64-v3 (AVX2)
 * and x86-64-v4 (AVX-512).  Every variant performs the same IEEE operations
 * on each element in the same order (no FMA contraction: -ffp-contract=off;
 * no reassociation; the loops are element-wise maps), so they give the same
 * bits, which tests/unit/test_mech.c and tests/cli/vmsim.sh check; the
 * wider ones only run faster (docs/PERFORMANCE.md, session 16).
 *
 * The level is the run's `simd=` key: auto (the widest this processor
 * runs), base, avx2 or avx512. */
#ifndef VM_SIMD_H
#define VM_SIMD_H

typedef enum {
    SIMD_AUTO = -1,
    SIMD_BASE = 0,
    SIMD_AVX2 = 1,
    SIMD_AVX512 = 2,
    SIMD_LEVELS          /* how many levels there are (auto aside) */
} simd_level_t;

/* The widest level this processor and build run (SIMD_BASE off x86-64). */
simd_level_t simd_best(void);

/* 1 when this processor and build run level (SIMD_AUTO: always). */
int simd_available(simd_level_t level);

/* The level that runs for a requested one: itself when the processor runs
 * it, else (SIMD_AUTO, or one it does not run) simd_best(). */
simd_level_t simd_effective(simd_level_t level);

/* The key's text of a level ("auto", "base", "avx2", "avx512"; "?" for a
 * value that is none), and back: 0, or -1 for a text that names none. */
const char *simd_name(simd_level_t level);
int simd_parse(const char *text, simd_level_t *level);

/* Whether this build compiles the x86-64 variants: GCC 12 or later (the
 * first to know the level names "x86-64-v3" and "-v4" in the target
 * attribute and __builtin_cpu_supports; clang, which also defines
 * __GNUC__, does not know them in the latter) on x86-64. */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12 && defined(__x86_64__)
#define SIMD_X86 1
#define SIMD_TARGET_AVX2 __attribute__((target("arch=x86-64-v3")))
#define SIMD_TARGET_AVX512 __attribute__((target("arch=x86-64-v4")))
#else
#define SIMD_X86 0
#endif

#endif
