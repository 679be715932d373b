/* stub/include/hardware/gpio.h: stand-in for the pico-sdk header (see pico/stdlib.h). */
#ifndef HARDWARE_GPIO_H_STUB
#define HARDWARE_GPIO_H_STUB
#ifdef __cplusplus
extern "C" {
#endif
enum gpio_function { GPIO_FUNC_PWM = 4 };
void gpio_set_function(unsigned gpio, enum gpio_function fn);
#ifdef __cplusplus
}
#endif
#endif
