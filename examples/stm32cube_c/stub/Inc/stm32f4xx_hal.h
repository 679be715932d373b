/* stub/Inc/stm32f4xx_hal.h: a stand-in for the STM32F4 HAL header, with only
 * the names Core/Src/main.c uses, so that the example builds without the
 * STM32Cube package. Not a HAL: the functions (stub/Src) do nothing. */
#ifndef STM32F4XX_HAL_H
#define STM32F4XX_HAL_H

#include <stdint.h>

typedef enum { HAL_OK = 0, HAL_ERROR = 1, HAL_BUSY = 2, HAL_TIMEOUT = 3 } HAL_StatusTypeDef;

typedef struct { volatile uint32_t CR1, CR2, SMCR, DIER, SR, EGR, CCMR1, CCMR2, CCER, CNT, PSC, ARR, RCR, CCR1; } TIM_TypeDef;
typedef struct { volatile uint32_t SR, CR1, CR2, SMPR1, SMPR2, JOFR[4], HTR, LTR, SQR1, SQR2, SQR3, JSQR, JDR[4], DR; } ADC_TypeDef;

typedef struct { uint32_t Prescaler; uint32_t Period; } TIM_Base_InitTypeDef;
typedef struct { TIM_TypeDef* Instance; TIM_Base_InitTypeDef Init; } TIM_HandleTypeDef;
typedef struct { ADC_TypeDef* Instance; } ADC_HandleTypeDef;

#define TIM3 ((TIM_TypeDef*)0x40000400UL)
#define TIM6 ((TIM_TypeDef*)0x40001000UL)
#define ADC1 ((ADC_TypeDef*)0x40012000UL)
#define TIM_CHANNEL_1 0x00000000U
#define __HAL_TIM_SET_COMPARE(handle, channel, compare) ((void)(channel), (handle)->Instance->CCR1 = (compare))

#ifdef __cplusplus
extern "C" {
#endif
HAL_StatusTypeDef HAL_Init(void);
HAL_StatusTypeDef HAL_ADC_Init(ADC_HandleTypeDef* hadc);
HAL_StatusTypeDef HAL_ADC_Start(ADC_HandleTypeDef* hadc);
HAL_StatusTypeDef HAL_ADC_PollForConversion(ADC_HandleTypeDef* hadc, uint32_t timeout_ms);
uint32_t HAL_ADC_GetValue(ADC_HandleTypeDef* hadc);
HAL_StatusTypeDef HAL_TIM_Base_Init(TIM_HandleTypeDef* htim);
HAL_StatusTypeDef HAL_TIM_Base_Start_IT(TIM_HandleTypeDef* htim);
HAL_StatusTypeDef HAL_TIM_PWM_Init(TIM_HandleTypeDef* htim);
HAL_StatusTypeDef HAL_TIM_PWM_Start(TIM_HandleTypeDef* htim, uint32_t channel);
void HAL_TIM_PeriodElapsedCallback(TIM_HandleTypeDef* htim);
#ifdef __cplusplus
}
#endif

static inline void __disable_irq(void) { __asm__ volatile("cpsid i" ::: "memory"); }

#endif
