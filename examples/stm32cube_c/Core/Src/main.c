/* Core/Src/main.c: a CubeMX-style main.c with an ADRC in the timer interrupt.
 *
 * TIM6 interrupts at 1 kHz; its HAL_TIM_PeriodElapsedCallback reads the
 * measurement from ADC1, steps the controller and writes the command to
 * TIM3's PWM compare register. The controller's coefficient set is made at
 * build time (loop_sets.h / loop_sets.cpp, written by
 *   adrc tune --order 1 --tsettle 0.5 --g 10 --b0 5 --h 0.001 --umin 0 --umax 1 \
 *             --emit c --name loop_sets --out-dir Core/Src
 * ): start-up only copies it, so the image links no double-precision code.
 * The code between USER CODE markers is what a user adds to CubeMX's file. */
#include "main.h"

/* USER CODE BEGIN Includes */
#include "adrc/adrc.h"
#include "loop_sets.h"
/* USER CODE END Includes */

ADC_HandleTypeDef hadc1;
TIM_HandleTypeDef htim3;
TIM_HandleTypeDef htim6;

/* USER CODE BEGIN PV */
/* Plant: a first-order process with b0 = 5 (units of y per second per unit
 * of u); the loop settles in 0.5 s; the command is a PWM duty in [0, 1]
 * (the design of loop_sets.h; TIM6 ticks at its LOOP_SETS_SAMPLE_PERIOD_S). */
#define ADC_FULL_SCALE 4095.0f
#define PWM_PERIOD_COUNTS 8399u
static adrc_adrc1f controller;
static volatile float setpoint = 0.5f; /* written by the application, read by the tick */
static volatile uint32_t faults;
/* USER CODE END PV */

void SystemClock_Config(void);
static void MX_ADC1_Init(void);
static void MX_TIM3_Init(void);
static void MX_TIM6_Init(void);

int main(void) {
  HAL_Init();
  SystemClock_Config();
  MX_ADC1_Init();
  MX_TIM3_Init();
  MX_TIM6_Init();

  /* USER CODE BEGIN 2 */
  {
    adrc_adrc1f_set set;
    adrc_status status = loop_sets_adrc1f_set(&set);
    if (status == ADRC_STATUS_OK) status = adrc_adrc1f_init_from_set(&controller, &set);
    if (status != ADRC_STATUS_OK) {
      (void)adrc_status_string(status); /* e.g. log it over a UART */
      Error_Handler();
    }
  }
  if (HAL_TIM_PWM_Start(&htim3, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
  if (HAL_TIM_Base_Start_IT(&htim6) != HAL_OK) Error_Handler();
  /* USER CODE END 2 */

  while (1) {
    /* USER CODE BEGIN WHILE */
    if (adrc_adrc1f_fault(&controller)) { /* a NaN measurement: the command was held */
      ++faults;
      adrc_adrc1f_clear_fault(&controller);
    }
    /* USER CODE END WHILE */
  }
}

/* USER CODE BEGIN 4 */
void HAL_TIM_PeriodElapsedCallback(TIM_HandleTypeDef* htim) {
  if (htim->Instance == TIM6) {
    float y, u;
    HAL_ADC_Start(&hadc1);
    (void)HAL_ADC_PollForConversion(&hadc1, 1);
    y = (float)HAL_ADC_GetValue(&hadc1) / ADC_FULL_SCALE;
    u = adrc_adrc1f_step(&controller, setpoint, y);
    __HAL_TIM_SET_COMPARE(&htim3, TIM_CHANNEL_1, (uint32_t)(u * (float)PWM_PERIOD_COUNTS + 0.5f));
  }
}
/* USER CODE END 4 */

void SystemClock_Config(void) { /* CubeMX: HSE, PLL to 168 MHz */ }

static void MX_ADC1_Init(void) {
  hadc1.Instance = ADC1;
  if (HAL_ADC_Init(&hadc1) != HAL_OK) Error_Handler();
}

static void MX_TIM3_Init(void) {
  htim3.Instance = TIM3;
  htim3.Init.Prescaler = 0;
  htim3.Init.Period = PWM_PERIOD_COUNTS;
  if (HAL_TIM_PWM_Init(&htim3) != HAL_OK) Error_Handler();
}

static void MX_TIM6_Init(void) {
  htim6.Instance = TIM6;
  htim6.Init.Prescaler = 83; /* 84 MHz / 84 = 1 MHz */
  htim6.Init.Period = 999;   /* 1 kHz */
  if (HAL_TIM_Base_Init(&htim6) != HAL_OK) Error_Handler();
}

void Error_Handler(void) {
  __disable_irq();
  while (1) {
  }
}
