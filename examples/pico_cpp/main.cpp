// main.cpp: a pico-sdk-style program with a Q15 ADRC in a repeating timer.
//
// Every millisecond the timer callback reads the measurement on ADC0
// (12 bits, 0 .. 3.3 V), steps the controller and sets the PWM level on
// GPIO 15 (the command as a duty in [0, 1]). The coefficient set is computed
// at compile time: the Cortex-M0+ has no FPU, and the firmware then holds no
// double arithmetic; the tick is integer arithmetic only (Q15).
#include <cstdint>

#include "hardware/adc.h"
#include "hardware/gpio.h"
#include "hardware/pwm.h"
#include "pico/stdlib.h"

#include <adrc/q15_controllers.hpp>

namespace {

constexpr unsigned kPwmPin = 15;
constexpr std::uint16_t kPwmWrap = 4095;
// Order 1, settling time 0.5 s, g = 10, b0 = 5 (y in volts per second per
// unit of duty); h = 1 ms; y full scale 3.3 V, u full scale 1 (duty), u in [0, 1].
using namespace adrc::literals;
constexpr auto kSet = adrc::Q15Adrc<1>::design({1, 0.5_s, adrc::ObserverFactor{10}, adrc::InputGain{5}}, 1_ms,
                                               {adrc::YFullScale{3.3}, adrc::UFullScale{1}}, {0.0, 1.0});
static_assert(kSet.status == adrc::Status::kOk, "the design is refused");

adrc::Q15Adrc<1> controller;
volatile std::int16_t setpoint_q15 = adrc::Q15::from_double(1.65 / 3.3).raw();  // 1.65 V

bool on_tick(repeating_timer_t*) {
  // 12-bit ADC to Q15: 0 .. 4095 -> 0 .. 32760.
  const auto y = adrc::Q15::from_raw(static_cast<std::int16_t>(adc_read() << 3));
  const adrc::Q15 u = controller.step(adrc::Q15::from_raw(setpoint_q15), y);
  const auto duty = static_cast<std::uint16_t>((static_cast<std::int32_t>(u.raw()) * kPwmWrap) >> 15);
  pwm_set_gpio_level(kPwmPin, duty);
  return true;  // keep repeating
}

}  // namespace

int main() {
  stdio_init_all();
  adc_init();
  adc_gpio_init(26);
  adc_select_input(0);
  gpio_set_function(kPwmPin, GPIO_FUNC_PWM);
  const unsigned slice = pwm_gpio_to_slice_num(kPwmPin);
  pwm_set_wrap(slice, kPwmWrap);
  pwm_set_enabled(slice, true);

  if (controller.configure(kSet) != adrc::Status::kOk) return 1;
  repeating_timer_t timer;
  // A negative delay: 1 ms from start to start of the callback.
  if (!add_repeating_timer_us(-1000, on_tick, nullptr, &timer)) return 1;
  while (true) tight_loop_contents();
}
