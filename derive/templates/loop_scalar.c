/* The closed loops, scalar: their bodies (${LOOPS}) with the macros below, one state per call
 * (derive/templates/loop_scalar.c). A read of argument a is EXO_A(i); the record's values are read from
 * the loop's constants pc (${PREFIX}constants, the kernel's params); a delayed angle is the caller's qdel[k],
 * without qdel its Taylor form (eq. 7-8). Included twice: the ideal loops (EXO_X 0), their extended twins. */
#define EXO_LOOP(name) EXO_HOT void EXO_FN(name)(double t, const double * state, const void * params, \
    int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
#define EXO_BEGIN const double *pc = (const double *)params; \
    (void)t; (void)dist_on; (void)trig; (void)ref; (void)qdel; (void)out;
#define EXO_END
#define EXO_CARRY(i, s, c)
#define EXO_BIG(fits)
#define EXO_STATE(i) state[i]
#define EXO_REF(i) ref[i]
#define EXO_TRIG(i) trig[i]
#define EXO_PC(i) pc[i]
#define EXO_T t
#define EXO_DIST_ON dist_on
#define EXO_DX(i) dx[i]
#define EXO_QDEL(k, taylor) (qdel ? qdel[k] : (taylor))

#define EXO_X 0
#define EXO_FN(name) ${PREFIX}##name
#include "${LOOPS}"
#undef EXO_X
#undef EXO_FN
#define EXO_X 1
#define EXO_FN(name) ${PREFIX}##name##_x
#include "${LOOPS}"
