// SPDX-License-Identifier: BSD-3-Clause
/* ARM semihosting (BKPT 0xAB on M-profile), as qemu -semihosting serves it. */
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

void semihost_write0(const char* s);
/* Ends the qemu run: status 0 is a normal exit, anything else an error. */
void semihost_exit(int status) __attribute__((noreturn));

#ifdef __cplusplus
}
#endif
