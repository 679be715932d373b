/* stub/pico_stub.c: empty bodies for the stand-in pico-sdk headers, so that
 * the example links. Not the SDK: add_repeating_timer_us only records its
 * callback. */
#include "hardware/adc.h"
#include "hardware/gpio.h"
#include "hardware/pwm.h"
#include "pico/stdlib.h"

bool stdio_init_all(void) { return true; }
bool add_repeating_timer_us(int64_t delay_us, repeating_timer_callback_t callback, void* user_data,
                            repeating_timer_t* out) {
  out->delay_us = delay_us;
  out->callback = callback;
  out->user_data = user_data;
  return true;
}
void adc_init(void) {}
void adc_gpio_init(unsigned gpio) { (void)gpio; }
void adc_select_input(unsigned input) { (void)input; }
uint16_t adc_read(void) { return 2048; }
void gpio_set_function(unsigned gpio, enum gpio_function fn) { (void)gpio; (void)fn; }
unsigned pwm_gpio_to_slice_num(unsigned gpio) { return (gpio >> 1) & 7u; }
void pwm_set_wrap(unsigned slice_num, uint16_t wrap) { (void)slice_num; (void)wrap; }
void pwm_set_enabled(unsigned slice_num, bool enabled) { (void)slice_num; (void)enabled; }
void pwm_set_gpio_level(unsigned gpio, uint16_t level) { (void)gpio; (void)level; }
