/* stub/crt0.c: a stand-in for the pico-sdk's crt0 and boot stage: the vector
 * table, .data copied, .bss zeroed, static constructors, main(). */
#include <stdint.h>

extern uint32_t __etext[], __data_start__[], __data_end__[], __bss_start__[], __bss_end__[], __StackTop[];
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
int main(void);
void reset_handler(void);
void isr_default(void);

void reset_handler(void) {
  uint32_t* src = __etext;
  uint32_t* dst;
  void (**ctor)(void);
  for (dst = __data_start__; dst < __data_end__;) *dst++ = *src++;
  for (dst = __bss_start__; dst < __bss_end__;) *dst++ = 0;
  for (ctor = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  (void)main();
  for (;;) {
  }
}

void isr_default(void) {
  for (;;) {
  }
}

typedef void (*vector)(void);
__attribute__((section(".vectors"), used)) static const vector vectors[16] = {
    (vector)(uintptr_t)__StackTop, reset_handler, isr_default, isr_default,
};
