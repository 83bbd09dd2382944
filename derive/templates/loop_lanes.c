#include <math.h>

#include "${PREFIX}lanes.h"
#include "exo_series.h"

/* Built with -DEXO_OMP_SIMD -fopenmp-simd the lane loops are vectorised; with
 * -DEXO_LIBMVEC (GCC on x86-64 glibc >= 2.35, with -fno-builtin-tanh and -lmvec)
 * tanh is glibc's vector variant. errno is not read. */
#if defined(EXO_LIBMVEC) && defined(__GNUC__)
__attribute__((simd("notinbranch"), const)) double tanh(double);
#endif
#ifdef EXO_OMP_SIMD
#define EXO_SIMD _Pragma("omp simd")
#else
#define EXO_SIMD
#endif

/* The closed loops of the SIMD batch: their bodies (${LOOPS}) with the macros below, EXO_LANES runs side by
 * side, x[i] of lane l at x[i * EXO_LANES + l] (derive/templates/loop_lanes.c). pc: each lane's values of the
 * loop's constants, a row per constant; a delayed angle is its Taylor form (eq. 7-8); no recorded outputs.
 * The angles' sin and cos are carried from the state x_from, where they were sc_from, to state (exo_carry,
 * exo_series.h) and written to sc (unconditionally: a masked vector store is slow on AMD's cores); big[l]
 * is 1 where an increment exceeds EXO_SERIES_MAX or is not finite (the caller then takes libm). Included
 * twice: the ideal loops (EXO_X 0), their extended twins. */
#define EXO_LANES_BODY 1
#define EXO_LOOP(name) void EXO_FN(name)(double t, const double * restrict state, \
    const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, \
    const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, \
    double * restrict big)
#define EXO_BEGIN (void)t; EXO_SIMD for (int l = 0; l < EXO_LANES; ++l) { double *const out = 0; (void)out;
#define EXO_END }
#define EXO_CARRY(i, s, c) double trig_##s, trig_##c; \
    const double carry_##s = state[(i)*EXO_LANES + l] - x_from[(i)*EXO_LANES + l]; \
    exo_carry(carry_##s, sc_from[(s)*EXO_LANES + l], sc_from[(c)*EXO_LANES + l], &trig_##s, &trig_##c); \
    sc[(s)*EXO_LANES + l] = trig_##s; sc[(c)*EXO_LANES + l] = trig_##c;
#define EXO_FIT(s) fabs(carry_##s) <= EXO_SERIES_MAX
#define EXO_BIG(fits) big[l] = (fits) ? 0.0 : 1.0;
#define EXO_STATE(i) state[(i)*EXO_LANES + l]
#define EXO_REF(i) ref[(i)*EXO_LANES + l]
#define EXO_TRIG(i) trig_##i
#define EXO_PC(i) pc[(i)*EXO_LANES + l]
#define EXO_T t
#define EXO_DIST_ON dist_on[l]
#define EXO_DX(i) dx[(i)*EXO_LANES + l]
#define EXO_QDEL(k, taylor) (taylor)

#define EXO_X 0
#define EXO_FN(name) ${PREFIX}lanes_##name
#include "${LOOPS}"
#undef EXO_X
#undef EXO_FN
#define EXO_X 1
#define EXO_FN(name) ${PREFIX}lanes_##name##_x
#include "${LOOPS}"
