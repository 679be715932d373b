/* stub/include/hardware/pwm.h: stand-in for the pico-sdk header (see pico/stdlib.h). */
#ifndef HARDWARE_PWM_H_STUB
#define HARDWARE_PWM_H_STUB
#include <stdbool.h>
#include <stdint.h>
#ifdef __cplusplus
extern "C" {
#endif
unsigned pwm_gpio_to_slice_num(unsigned gpio);
void pwm_set_wrap(unsigned slice_num, uint16_t wrap);
void pwm_set_enabled(unsigned slice_num, bool enabled);
void pwm_set_gpio_level(unsigned gpio, uint16_t level);
#ifdef __cplusplus
}
#endif
#endif
