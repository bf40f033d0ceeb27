/**
 * @file rw_semihost.h
 * @brief ARM semihosting (debug console and exit) for target test images
 *        under QEMU or a debug probe.  Target-only; never linked into the
 *        ECU firmware image.  Blocking (the debugger services each call).
 */
#ifndef RW_SEMIHOST_H
#define RW_SEMIHOST_H

/** Write a NUL-terminated string to the host console (SYS_WRITE0). */
void rw_semihost_write0(const char *s);

/** End the program (SYS_EXIT): status 0 -> host exit code 0, else 1. Does not return. */
void rw_semihost_exit(int status);

#endif
