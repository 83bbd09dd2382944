/* One closed loop in loop.h's run loop, for tests/test_shapes.py: built with generated/exo_shapes.h (the steps
 * specialised for every closed loop's shape, as exogen._native builds them) or without it (-DNO_SHAPES: the
 * sizes read at run time). Defines: LOOP (the closed loop), CONSTS (its constants function), PARAMS (its model's record type), KERNELS (its
 * header), N_OUT (the recorded outputs), ANGLES {its angle states}, N_ANGLES.
 * usage: EXE RECORD_FILE H STEPS K_ON X_1..X_n: prints the state after STEPS steps (%.17g, one line). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef NO_SHAPES
#include "exo_shapes.h"
#endif
#include "loop.h"
#include KERNELS

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define MAX_N 64
#define MAX_CONSTS 1024

int main(int argc, char **argv)
{
    static const int angles[N_ANGLES] = ANGLES;
    static double work[5 * MAX_N + N_OUT + 11 * EXO_MAX_JOINTS + MAX_CONSTS], trig[6 * EXO_MAX_ANGLES + 6 * EXO_MAX_JOINTS];
    PARAMS p;
    FILE *f = argc > 5 ? fopen(argv[1], "rb") : NULL;
    if (f == NULL || fread(&p, sizeof p, 1, f) != 1)
        return 2;
    fclose(f);
    const int n = argc - 5, joints = (int)(sizeof p.ref_amp / sizeof p.ref_amp[0]);
    double x[MAX_N];
    if (n > MAX_N)
        return 2;
    for (int i = 0; i < n; ++i)
        x[i] = strtod(argv[5 + i], NULL);
    exo_reference ref = {0};
    ref.kind = EXO_REF_SINE;
    ref.joints = joints;
    ref.amp = p.ref_amp;
    ref.freq = p.ref_freq;
    ref.offset = p.ref_offset;
    exo_system s = {0};
    s.f = LOOP;
    s.consts = CONSTS;
    s.n_consts = s.consts(NULL, NULL);
    s.ref = &ref;
    s.p = &p;
    s.n = n;
    s.n_out = N_OUT;
    s.n_angles = N_ANGLES;
    memcpy(s.angles, angles, sizeof angles);
    s.h = strtod(argv[2], NULL);
    s.k_on = strtol(argv[4], NULL, 10);
    const long steps = strtol(argv[3], NULL, 10);
    if (s.n_consts > MAX_CONSTS)
        return 2;
    exo_trig_start(&s, 0, x, trig, work);
    if (exo_advance(&s, x, 0, steps, steps, NULL, NULL, NULL, work, trig) != steps)
        return 1;
    for (int i = 0; i < n; ++i)
        printf("%.17g%s", x[i], i + 1 < n ? " " : "\n");
    return 0;
}
