/* tests/docs/stubs/main.h: the names of an STM32CubeMX project's main.h
 * (HAL and CMSIS) that docs/boards.md's snippet uses, declared only, so that
 * the snippet compiles as written on the host. Not a HAL. */
#pragma once
#include <stdint.h>

typedef struct { volatile uint32_t CR1; } TIM_TypeDef;
typedef struct { TIM_TypeDef* Instance; } TIM_HandleTypeDef;
typedef struct { volatile uint32_t CTRL; volatile uint32_t CYCCNT; } DWT_Type;
typedef struct { volatile uint32_t DEMCR; } CoreDebug_Type;
typedef enum { HAL_OK = 0, HAL_ERROR = 1 } HAL_StatusTypeDef;

extern TIM_TypeDef* const TIM6;
extern DWT_Type* const DWT;
extern CoreDebug_Type* const CoreDebug;
#define CoreDebug_DEMCR_TRCENA_Msk (1UL << 24)
#define DWT_CTRL_CYCCNTENA_Msk (1UL)

#ifdef __cplusplus
extern "C" {
#endif
HAL_StatusTypeDef HAL_TIM_Base_Start_IT(TIM_HandleTypeDef* htim);
#ifdef __cplusplus
}
#endif
