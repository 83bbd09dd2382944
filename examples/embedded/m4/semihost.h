/* ARM semihosting (bkpt 0xab) for the QEMU runs: SYS_WRITE0 = 0x04 prints a string, SYS_EXIT = 0x18. */
#ifndef M4_SEMIHOST_H
#define M4_SEMIHOST_H

int semihost(int op, const void *arg);
void semihost_exit(int code);

#endif
