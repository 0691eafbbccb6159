// SPDX-License-Identifier: BSD-3-Clause
/* Reset and fault handling for the bare-metal test images. The vector table's
   first word is the initial stack pointer, the second the reset handler. */
#include <stdint.h>

#include "semihost.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
int main(void);

void Reset_Handler(void);
void Fault_Handler(void);

__attribute__((noinline)) static void start(void) {
  const uint32_t* src = &_sidata;
  for (uint32_t* dst = &_sdata; dst < &_edata;)
    *dst++ = *src++;
  for (uint32_t* dst = &_sbss; dst < &_ebss;)
    *dst++ = 0;
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f)
    (*f)();
  semihost_exit(main());
}

void Reset_Handler(void) {
  /* Enable the FPU (CP10, CP11 full access) before any float instruction. */
  *(volatile uint32_t*)0xE000ED88u |= 0xFu << 20;
  __asm volatile("dsb\n isb" ::: "memory");
  start();
}

void Fault_Handler(void) {
  semihost_write0("fault\n");
  semihost_exit(3);
}

__attribute__((section(".isr_vector"), used)) void (*const g_vectors[16])(void) = {
    (void (*)(void))(&_estack),
    Reset_Handler,
    Fault_Handler,
    Fault_Handler,
    Fault_Handler,
    Fault_Handler,
    Fault_Handler,
    0,
    0,
    0,
    0,
    Fault_Handler,
    Fault_Handler,
    0,
    Fault_Handler,
    Fault_Handler,
};
