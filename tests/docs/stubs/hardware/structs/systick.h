/* tests/docs/stubs/hardware/structs/systick.h: the pico-sdk SysTick register
 * block docs/boards.md's snippet uses, declared only. Not the SDK. */
#pragma once
#include <stdint.h>

typedef struct { volatile uint32_t csr; volatile uint32_t rvr; volatile uint32_t cvr; volatile uint32_t calib; } systick_hw_t;
extern systick_hw_t* const systick_hw;
