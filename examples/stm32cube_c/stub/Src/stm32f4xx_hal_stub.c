/* stub/Src/stm32f4xx_hal_stub.c: empty bodies for the stand-in HAL
 * (stub/Inc/stm32f4xx_hal.h), so that the example links. Not a HAL. */
#include "stm32f4xx_hal.h"

HAL_StatusTypeDef HAL_Init(void) { return HAL_OK; }
HAL_StatusTypeDef HAL_ADC_Init(ADC_HandleTypeDef* hadc) { return hadc != 0 ? HAL_OK : HAL_ERROR; }
HAL_StatusTypeDef HAL_ADC_Start(ADC_HandleTypeDef* hadc) { return hadc != 0 ? HAL_OK : HAL_ERROR; }
HAL_StatusTypeDef HAL_ADC_PollForConversion(ADC_HandleTypeDef* hadc, uint32_t timeout_ms) {
  (void)timeout_ms;
  return hadc != 0 ? HAL_OK : HAL_ERROR;
}
uint32_t HAL_ADC_GetValue(ADC_HandleTypeDef* hadc) { return hadc->Instance->DR; }
HAL_StatusTypeDef HAL_TIM_Base_Init(TIM_HandleTypeDef* htim) { return htim != 0 ? HAL_OK : HAL_ERROR; }
HAL_StatusTypeDef HAL_TIM_Base_Start_IT(TIM_HandleTypeDef* htim) { return htim != 0 ? HAL_OK : HAL_ERROR; }
HAL_StatusTypeDef HAL_TIM_PWM_Init(TIM_HandleTypeDef* htim) { return htim != 0 ? HAL_OK : HAL_ERROR; }
HAL_StatusTypeDef HAL_TIM_PWM_Start(TIM_HandleTypeDef* htim, uint32_t channel) {
  (void)channel;
  return htim != 0 ? HAL_OK : HAL_ERROR;
}

/* The HAL's TIM6 interrupt handler calls the application's callback. */
static TIM_HandleTypeDef* const tim6_handle_unused = 0;
void TIM6_DAC_IRQHandler(void);
void TIM6_DAC_IRQHandler(void) {
  extern TIM_HandleTypeDef htim6;
  (void)tim6_handle_unused;
  HAL_TIM_PeriodElapsedCallback(&htim6);
}
