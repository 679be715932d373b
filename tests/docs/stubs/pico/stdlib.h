/* tests/docs/stubs/pico/stdlib.h: the pico-sdk names docs/boards.md's
 * snippet uses, declared only (compile test of the docs). Not the SDK. */
#pragma once
#include <stdbool.h>
#include <stdint.h>

typedef struct repeating_timer repeating_timer_t;
typedef bool (*repeating_timer_callback_t)(repeating_timer_t* rt);
struct repeating_timer { int64_t delay_us; repeating_timer_callback_t callback; void* user_data; };
#ifdef __cplusplus
extern "C" {
#endif
bool add_repeating_timer_us(int64_t delay_us, repeating_timer_callback_t callback, void* user_data,
                            repeating_timer_t* out);
#ifdef __cplusplus
}
#endif
