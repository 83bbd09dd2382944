/* Minimal start-up for QEMU's mps2-an386 (Cortex-M4F): vector table, .data and .bss, the FPU on,
 * main, then the exit code through ARM semihosting (SYS_EXIT). Output: semihosting SYS_WRITE0. */
#include <stdint.h>

#include "semihost.h"

extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];
int main(void);
void reset_handler(void);
void fault_handler(void);

__attribute__((section(".vectors"), used))
static const uintptr_t vectors[16] = {
    (uintptr_t)_estack, (uintptr_t)reset_handler, (uintptr_t)fault_handler, (uintptr_t)fault_handler,
    (uintptr_t)fault_handler, (uintptr_t)fault_handler, (uintptr_t)fault_handler,
};

int semihost(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void semihost_exit(int code)
{
    /* ADP_Stopped_ApplicationExit: QEMU exits 0; ADP_Stopped_RunTimeErrorUnknown: 1 */
    semihost(0x18, (const void *)(uintptr_t)(code == 0 ? 0x20026u : 0x20023u));
    for (;;) {
    }
}

void fault_handler(void)
{
    semihost(0x04, "fault\n");
    semihost_exit(3);
}

void reset_handler(void)
{
    /* the linker's section bounds: sizes in words, so that no two symbols' addresses are compared */
    const uintptr_t n_data = ((uintptr_t)_edata - (uintptr_t)_sdata) / sizeof(uint32_t);
    const uintptr_t n_bss = ((uintptr_t)_ebss - (uintptr_t)_sbss) / sizeof(uint32_t);
    uintptr_t i;
    for (i = 0; i < n_data; ++i) {
        _sdata[i] = _sidata[i];
    }
    for (i = 0; i < n_bss; ++i) {
        _sbss[i] = 0;
    }
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;   /* CPACR: CP10, CP11 full access (the FPU) */
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    semihost_exit(main());
}
