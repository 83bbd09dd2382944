/* Replay a recorded measurement sequence through the float controller on a Cortex-M4F (QEMU), one
 * line per sample: "k status tau_1 ... tau_n" with each torque as the 8 hex digits of its float bits,
 * so the host can compare them with its own float build exactly.
 *
 * replay.h (written by the test, tests/test_embedded_c.py) defines REPLAY_N, REPLAY_K, the
 * controller's parameters replay_params, and the recorded replay_q[k][i] and reference
 * replay_ref[k][0..2][i]; CTRL(x) names the controller's namespace (CTRL(step) -> exo2_f32_controller_step).
 */
#include <stdint.h>
#include <string.h>

#include "replay.h"
#include "semihost.h"

static char *hex(char *at, uint32_t v, int digits)
{
    int i;
    for (i = digits - 1; i >= 0; --i) {
        *at++ = "0123456789abcdef"[(v >> (4 * i)) & 0xFu];
    }
    return at;
}

int main(void)
{
    CTRL(controller) c;
    float tau[REPLAY_N];
    char line[16 + 9 * REPLAY_N];
    long k;
    int i;
    CTRL(controller_init)(&c, &replay_params, replay_q[0]);
    for (k = 0; k < REPLAY_K; ++k) {
        const int st = (int)CTRL(controller_step)(&c, &replay_params, replay_q[k], NULL, replay_ref[k][0],
                                                  replay_ref[k][1], replay_ref[k][2], tau);
        char *at = hex(line, (uint32_t)k, 6);
        *at++ = ' ';
        at = hex(at, (uint32_t)st, 1);
        for (i = 0; i < REPLAY_N; ++i) {
            uint32_t bits;
            memcpy(&bits, &tau[i], sizeof bits);
            *at++ = ' ';
            at = hex(at, bits, 8);
        }
        *at++ = '\n';
        *at = '\0';
        semihost(0x04, line);
    }
    return 0;
}
