/* ARM semihosting over BKPT 0xAB (Thumb, M-profile).  See rw_semihost.h. */
#include "rw_semihost.h"

#include <stdint.h>

#define RW_SH_SYS_WRITE0 0x04u
#define RW_SH_SYS_EXIT 0x18u
#define RW_SH_ADP_APP_EXIT 0x20026u   /* ADP_Stopped_ApplicationExit */
#define RW_SH_ADP_RUNTIME_ERR 0x20023u /* ADP_Stopped_RunTimeErrorUnknown */

static uint32_t rw_semihost_call(uint32_t op, uint32_t arg)
{
    register uint32_t r0 __asm("r0") = op;
    register uint32_t r1 __asm("r1") = arg;
    __asm volatile("bkpt #0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void rw_semihost_write0(const char *s)
{
    (void)rw_semihost_call(RW_SH_SYS_WRITE0, (uint32_t)(uintptr_t)s);
}

void rw_semihost_exit(int status)
{
    /* On AArch32 SYS_EXIT takes the reason code itself in r1. */
    (void)rw_semihost_call(RW_SH_SYS_EXIT, status == 0 ? RW_SH_ADP_APP_EXIT : RW_SH_ADP_RUNTIME_ERR);
    for (;;) {
    }
}
