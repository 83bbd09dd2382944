# cython: language_level=3
"""What this CPU runs, for exogen.models.lanes: x86 features by __builtin_cpu_supports, and the lane targets built.

Compiled with portable flags, so it loads on any CPU. BUILT: the lane
targets this build compiled (exo_built.h, written by setup.py), in
exogen.models.lanes.TARGETS' order (docs/install.md, CPU dispatch).
"""

cdef extern from *:
    """
    #include <string.h>
    #include "exo_built.h"
    /* 1 if the CPU, and the OS for the vector registers' state, supports feature `name`; 0 if not (always 0
     * off x86 or without GCC's builtins); -1 for a name this probe does not know. */
    static int exo_cpu_supports(const char *name) {
        static const char *const known[] = {"avx2", "fma", "avx512f", "avx512dq", "avx512cd", "avx512bw",
                                            "avx512vl"};
        int k = -1;
        for (int i = 0; i < (int)(sizeof known / sizeof known[0]); ++i)
            if (strcmp(name, known[i]) == 0) k = i;
        if (k < 0) return -1;
    #if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
        __builtin_cpu_init();
        switch (k) {   /* __builtin_cpu_supports takes a literal only */
        case 0: return __builtin_cpu_supports("avx2") != 0;
        case 1: return __builtin_cpu_supports("fma") != 0;
        case 2: return __builtin_cpu_supports("avx512f") != 0;
        case 3: return __builtin_cpu_supports("avx512dq") != 0;
        case 4: return __builtin_cpu_supports("avx512cd") != 0;
        case 5: return __builtin_cpu_supports("avx512bw") != 0;
        default: return __builtin_cpu_supports("avx512vl") != 0;
        }
    #else
        return 0;
    #endif
    }
    """
    int exo_cpu_supports(const char *name)
    const char *EXO_BUILT

BUILT = tuple(EXO_BUILT.decode().split())


def supports(str feature) -> bool:
    """Whether this CPU (and OS) runs x86 feature `feature` (avx2, fma, avx512f/dq/cd/bw/vl)."""
    cdef bytes b = feature.encode()
    cdef int r = exo_cpu_supports(b)
    if r < 0:
        raise ValueError(f"unknown CPU feature {feature!r}: not one of exogen.models.lanes.TARGETS' features")
    return r == 1
