/* Core/Inc/main.h: as CubeMX generates it (the parts this example uses). */
#ifndef MAIN_H
#define MAIN_H

#include "stm32f4xx_hal.h"

#ifdef __cplusplus
extern "C" {
#endif

void Error_Handler(void);

#ifdef __cplusplus
}
#endif

#endif
