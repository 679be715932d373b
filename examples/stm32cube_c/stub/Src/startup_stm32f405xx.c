/* stub/Src/startup_stm32f405xx.c: a stand-in for CubeMX's
 * startup_stm32f405xx.s: the vector table (initial stack, reset, TIM6),
 * .data copied, .bss zeroed, the FPU enabled, main() called. */
#include <stdint.h>

extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];
int main(void);
void Reset_Handler(void);
void Default_Handler(void);
void TIM6_DAC_IRQHandler(void);

void Reset_Handler(void) {
  uint32_t* src = _sidata;
  uint32_t* dst;
  for (dst = _sdata; dst < _edata;) *dst++ = *src++;
  for (dst = _sbss; dst < _ebss;) *dst++ = 0;
  *(volatile uint32_t*)0xE000ED88UL |= 0xFUL << 20; /* SCB->CPACR: CP10, CP11 full access */
  (void)main();
  for (;;) {
  }
}

void Default_Handler(void) {
  for (;;) {
  }
}

/* 16 system exceptions, then the STM32F405's interrupts up to TIM6_DAC (54). */
typedef void (*vector)(void);
__attribute__((section(".isr_vector"), used)) static const vector vectors[16 + 55] = {
    [0] = (vector)(uintptr_t)_estack,
    [1] = Reset_Handler,
    [2] = Default_Handler, /* NMI */
    [3] = Default_Handler, /* HardFault */
    [16 + 54] = TIM6_DAC_IRQHandler,
};
