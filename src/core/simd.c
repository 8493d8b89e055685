/* simd.c - the processor's vector levels (simd.h). */
#include "simd.h"

#include <string.h>

static const char *const names[SIMD_LEVELS] = {"base", "avx2", "avx512"};

simd_level_t simd_best(void)
{
#if SIMD_X86
    /* the levels' names are those of -march=x86-64-v3 and -v4, which the
     * variants are compiled for; the check includes the OS's support of
     * the wide registers (XSAVE) */
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v4")) return SIMD_AVX512;
    if (__builtin_cpu_supports("x86-64-v3")) return SIMD_AVX2;
#endif
    return SIMD_BASE;
}

int simd_available(simd_level_t level)
{
    return level == SIMD_AUTO || (level >= SIMD_BASE && level <= simd_best());
}

simd_level_t simd_effective(simd_level_t level)
{
    simd_level_t best = simd_best();
    return level == SIMD_AUTO || level > best || level < SIMD_AUTO ? best : level;
}

const char *simd_name(simd_level_t level)
{
    if (level == SIMD_AUTO) return "auto";
    return level >= SIMD_BASE && level < SIMD_LEVELS ? names[level] : "?";
}

int simd_parse(const char *text, simd_level_t *level)
{
    if (strcmp(text, "auto") == 0) {
        *level = SIMD_AUTO;
        return 0;
    }
    for (int i = 0; i < SIMD_LEVELS; i++)
        if (strcmp(text, names[i]) == 0) {
            *level = (simd_level_t)i;
            return 0;
        }
    return -1;
}
