/* stub/include/pico/stdlib.h: a stand-in for the pico-sdk header, with only
 * the names main.cpp uses (the SDK's names and signatures). Not the SDK: the
 * functions (stub/pico_stub.c) do nothing. */
#ifndef PICO_STDLIB_H_STUB
#define PICO_STDLIB_H_STUB

#include <stdbool.h>
#include <stdint.h>

typedef struct repeating_timer repeating_timer_t;
typedef bool (*repeating_timer_callback_t)(repeating_timer_t* rt);
struct repeating_timer {
  int64_t delay_us;
  repeating_timer_callback_t callback;
  void* user_data;
};

#ifdef __cplusplus
extern "C" {
#endif
bool stdio_init_all(void);
bool add_repeating_timer_us(int64_t delay_us, repeating_timer_callback_t callback, void* user_data,
                            repeating_timer_t* out);
static inline void tight_loop_contents(void) {}
#ifdef __cplusplus
}
#endif

#endif
