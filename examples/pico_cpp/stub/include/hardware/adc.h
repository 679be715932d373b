/* stub/include/hardware/adc.h: stand-in for the pico-sdk header (see pico/stdlib.h). */
#ifndef HARDWARE_ADC_H_STUB
#define HARDWARE_ADC_H_STUB
#include <stdint.h>
#ifdef __cplusplus
extern "C" {
#endif
void adc_init(void);
void adc_gpio_init(unsigned gpio);
void adc_select_input(unsigned input);
uint16_t adc_read(void);
#ifdef __cplusplus
}
#endif
#endif
