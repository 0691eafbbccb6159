// SPDX-License-Identifier: BSD-3-Clause
#include "semihost.h"

#include <stdint.h>

enum { kSysWrite0 = 0x04, kSysExit = 0x18 };
enum { kAppExit = 0x20026, kRunTimeError = 0x20023 };

static int semihost_call(int op, const void* arg) {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void semihost_write0(const char* s) {
  semihost_call(kSysWrite0, s);
}

void semihost_exit(int status) {
  /* 32-bit SYS_EXIT takes the reason itself; qemu exits 0 for
     ApplicationExit and 1 otherwise. */
  semihost_call(kSysExit, (const void*)(uintptr_t)(status == 0 ? kAppExit : kRunTimeError));
  for (;;) {
  }
}
