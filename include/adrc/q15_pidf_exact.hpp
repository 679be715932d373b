// adrc/q15_pidf_exact.hpp: the exact discrete PI/PID of adrc/pidf_exact.hpp
// in Q15 arithmetic, with the scaling and overflow behaviour of
// adrc/q15_controllers.hpp: states in the state format (yf = yf/Y,
// yf' = yf'/(Y sigma)), the integrator, the feed v and the command in the
// command format raw / 2^(30 - command_exp) of U (v in 64 bits); every
// product is mul_exact(), every state's new value is summed exactly in 64
// bits and saturated once when stored (setting saturated()); the limited
// command minus u_ff (before its rounding to Q15) is what v sees, as the
// ADRC's observer does.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <cstdint>

#include "adrc/fixed_point.hpp"
#include "adrc/mode.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/units.hpp"

namespace adrc {

template <int Order>
struct Q15PidfExactCoefficients {
  // The filter needs 31-bit coefficients: with 15 bits the order-2 loop at
  // h = 0.1 ms deviated 2.5 LSB of y from the double one (0.7 LSB with these).
  std::array<std::array<WideCoefficient, Order>, Order> af{};  ///< (Af - I) in the scaled states
  std::array<WideCoefficient, Order> bf{};  ///< y input
  std::array<WideCoefficient, Order> gf{};  ///< v input (command format to state format)
  Coefficient ki_h{};   ///< ki h Y / (U 2^command_exp), on yf
  Coefficient gi{};     ///< gi (command format to command format)
  Coefficient kp{};     ///< kp Y / (U 2^command_exp)
  Coefficient kd{};     ///< kd sigma Y / (U 2^command_exp) (order 2)
  Coefficient kr{};     ///< KP Y / (b0 U 2^command_exp)
  Coefficient preset{}; ///< c1 Y / (b0 U 2^command_exp): manual preset of I
  Coefficient inv_dc{}; ///< 1 / dc: manual preset of yf
  WideCoefficient dc{};          ///< dc, the observer's DC gain (yf = x1 / dc): apply() rescales yf
  WideCoefficient inv_dc_wide{}; ///< 1 / dc in 31 bits, for the same rescaling
  std::uint8_t sigma_exp = 0;
  std::uint8_t command_exp = 0;
  Q15Limits limits{};
};

/// Designs the Q15 exact discrete PID of an ADRC design (docs/fixed-point.md).
template <int Order>
[[nodiscard]] constexpr Q15Design<Q15PidfExactCoefficients<Order>> design_q15_pidf_exact(
    const AdrcDesign& design, Seconds sample_period, const Q15Scaling& scaling,
    const OutputLimits<double>& limits = {}) {
  Q15Design<Q15PidfExactCoefficients<Order>> out;
  Status st = validate_for_order(design, sample_period, Order);
  if (st == Status::kOk) st = validate(scaling);
  if (st != Status::kOk) { out.status = st; return out; }
  const double h = sample_period.value();
  const double yu = scaling.y_full_scale / scaling.u_full_scale;
  const ExactDiscretePid<Order> e = exact_discrete_pid<Order>(design, h);
  auto& c = out.coefficients;
  // The command terms hold kr r, kp yf, kd yf' and the integrator (|kp| + |kr| + 1
  // full scales of U for |yf| up to 1.25) within +-1 of the +-2 range.
  const double need = (internal::cabs(e.kp) * 1.25 + internal::cabs(e.kr) + 1.0) * yu;
  const int command_exp = internal::ceil_log2(need);
  if (command_exp > 13) { out.status = Status::kQ15StateOverflow; return out; }
  c.command_exp = static_cast<std::uint8_t>(command_exp);
  st = internal::make_q15_limits(limits, scaling.u_full_scale, h, kStateFracBits - command_exp, c.limits);
  if (st != Status::kOk) { out.status = st; return out; }
  const double cs = internal::pow2(-command_exp);
  // The derivative channel peaks near 0.8 wo per unit step of y: scale it.
  const int sigma_exp = Order == 2 ? internal::ceil_log2(adrc_gains(design).wo_rad_s) : 0;
  c.sigma_exp = static_cast<std::uint8_t>(sigma_exp);
  const double sigma = internal::pow2(sigma_exp);
  // State i is scaled by s_i = 1 (yf) or sigma (yf'): entry (i, j) of Af
  // becomes af_ij s_j / s_i; the v feed converts command to state format.
  const std::array<double, 2> s{1.0, sigma};
  for (unsigned i = 0; i < static_cast<unsigned>(Order); ++i) {
    for (unsigned j = 0; j < static_cast<unsigned>(Order); ++j) {
      c.af[i][j] = internal::checked_wide_coefficient((e.af[i][j] - (i == j ? 1.0 : 0.0)) * s[j] / s[i], st);
    }
    c.bf[i] = internal::checked_wide_coefficient(e.bf[i] / s[i], st);
    c.gf[i] = internal::checked_wide_coefficient(e.gf[i] / (yu * s[i] * cs), st);
  }
  c.ki_h = internal::checked_coefficient(e.ki_h * yu * cs, st);
  c.gi = internal::checked_coefficient(e.gi, st);
  c.kp = internal::checked_coefficient(e.kp * yu * cs, st);
  if constexpr (Order == 2) c.kd = internal::checked_coefficient(e.kd * sigma * yu * cs, st);
  c.kr = internal::checked_coefficient(e.kr * yu * cs, st);
  c.preset = internal::checked_coefficient(e.c[0] / e.b0 * yu * cs, st);
  c.inv_dc = internal::checked_coefficient(1.0 / e.dc, st);
  c.dc = internal::checked_wide_coefficient(e.dc, st);
  c.inv_dc_wide = internal::checked_wide_coefficient(1.0 / e.dc, st);
  if (st == Status::kOk && adrc_gains(design).wo_rad_s * h < kQ15MinObserverStep) st = Status::kQ15SampleRateTooHigh;
  out.status = st;
  return out;
}

namespace internal {

/// What a Q15PidfExact can run without undefined behaviour (the rules of
/// check_coefficients() in adrc/q15_controllers.hpp, with the wide filter
/// coefficients).
template <int Order>
constexpr Status check_coefficients(const Q15PidfExactCoefficients<Order>& c) {
  bool ok = coefficient_in_format(c.ki_h) && coefficient_in_format(c.gi) && coefficient_in_format(c.kp) &&
            coefficient_in_format(c.kd) && coefficient_in_format(c.kr) && coefficient_in_format(c.preset) &&
            coefficient_in_format(c.inv_dc) && coefficient_in_format(c.dc) && coefficient_in_format(c.inv_dc_wide);
  for (unsigned i = 0; i < static_cast<unsigned>(Order); ++i) {
    ok = ok && coefficient_in_format(c.bf[i]) && coefficient_in_format(c.gf[i]);
    for (unsigned j = 0; j < static_cast<unsigned>(Order); ++j) ok = ok && coefficient_in_format(c.af[i][j]);
  }
  if (!ok) return Status::kQ15CoefficientOverflow;
  if (c.command_exp > 13) return Status::kQ15StateOverflow;
  return limits_in_format(c.limits, kStateFracBits - c.command_exp) ? Status::kOk : Status::kInvalidLimits;
}

}  // namespace internal

/// Q15 exact discrete PID; same calling rules as the other Q15 controllers.
///
/// Feed-forward: u_ff is added before limiting and the feed is
/// v = u_applied - u_ff - fb (the command the law is responsible for, as the
/// Q15 ADRC's observer sees it), so the two stay equal with u_ff.
///
/// Saturation report: saturated() is a sticky flag, set when a state (yf,
/// yf', the integrator) saturated to its int32 range, or v (64 bits) to
/// +-2^kFeedBits, in a tick or in set_applied_command(); the command limits acting, or the unlimited
/// command exceeding the command format before it is limited, do not set
/// it. clear_saturation() clears it; configure() too.
template <int Order>
class Q15PidfExact {
  static_assert(Order == 1 || Order == 2, "order must be 1 or 2");

 public:
  static constexpr int kOrder = Order;
  using Coefficients = Q15PidfExactCoefficients<Order>;

  /// design_q15_pidf_exact() for this order (constexpr), as the other controllers' design().
  [[nodiscard]] static constexpr Q15Design<Coefficients> design(const AdrcDesign& design, Seconds sample_period,
                                                                const Q15Scaling& scaling,
                                                                const OutputLimits<double>& limits = {}) {
    return design_q15_pidf_exact<Order>(design, sample_period, scaling, limits);
  }

  /// Takes a design from design_q15_pidf_exact() (or a set made by hand in
  /// the same formats); anything else is refused with its status and nothing
  /// changes. Resets the state and the saturation flag.
  [[nodiscard]] constexpr Status configure(const Q15Design<Coefficients>& design) {
    const Status status = check(design);
    if (status != Status::kOk) return status;
    c_ = design.coefficients;
    yf_ = {};
    integral_ = 0;
    u_applied_ = internal::clamp_command(0, c_.limits);  // inside the limits from the start, as the float controllers
    v_ = 0;
    r_last_ = 0;
    mode_ = Mode::kAutomatic;
    resume_ = false;
    saturated_ = false;
    return Status::kOk;
  }

  /// New coefficients while running, O(1), integer arithmetic only: the
  /// filter states are rescaled to the new DC gain of the observer's
  /// estimate (yf = x1 / dc: x1 is kept) and yf' to the new sigma, the
  /// command terms are carried over to a new command format, the
  /// integrator absorbs the change of the command at the last reference
  /// (bumpless in a transient as in steady state, to the integrator's
  /// rounding: below 1 LSB of u), and the feed v follows (v = u_a - u_ff -
  /// feedback). The set's limits replace the old ones. On an error nothing
  /// changes.
  [[nodiscard]] constexpr Status apply(const Q15Design<Coefficients>& design) {
    const Status status = check(design);
    if (status != Status::kOk) return status;
    install(design.coefficients, design.coefficients.limits);
    return Status::kOk;
  }

  /// apply() with the limits in force kept (converted to the set's command
  /// format), as the float controllers' retune(). kRateLimitTooSmall,
  /// nothing changed, when the rate limit in force rounds to no step there.
  [[nodiscard]] constexpr Status retune(const Q15Design<Coefficients>& design) {
    Status status = check(design);
    if (status != Status::kOk) return status;
    Q15Limits kept{};
    status = internal::convert_limits(c_.limits, c_.command_exp - design.coefficients.command_exp, kept);
    if (status != Status::kOk) return status;
    install(design.coefficients, kept);
    return Status::kOk;
  }

  /// New limits while running, from design_q15_limits() (state format),
  /// converted to the command format in O(1), as Q15Pidf::set_limits().
  [[nodiscard]] constexpr Status set_limits(const Designed<Q15Limits>& limits) {
    return internal::limits_for_format(limits, c_.command_exp, c_.limits);
  }
  /// The limits in force (command format).
  [[nodiscard]] constexpr Q15Limits limits() const { return c_.limits; }

  /// One tick. Scaling and overflow behaviour: every product is exact
  /// (mul_exact(), rounded to nearest, ties up); each state's new value is
  /// summed in 64 bits and saturated once (saturate_report(): sets
  /// saturated()); the command kr r + I - kp yf - kd yf' + u_ff is summed
  /// exactly in 64 bits, saturated to int32 and limited.
  constexpr Q15 step(Q15 r, Q15 y, Q15 u_ff = Q15{}) {
    const std::int32_t sy = q15_to_state(y.raw());
    bool sat = false;
    r_last_ = r.raw();
    if (mode_ == Mode::kManual) {
      // set_applied_command() may have reported a value outside the limits
      // since set_manual(): the output obeys the limits in force.
      u_applied_ = internal::clamp_command(u_applied_, c_.limits);
      yf_[0] = internal::saturate_report(mul_exact(c_.inv_dc, sy), sat);
      if constexpr (Order == 2) yf_[1] = 0;
      integral_ = internal::saturate_report(u_applied_ - mul_exact(c_.preset, sy), sat);
      v_ = saturate_v(u_applied_ - feedback(), sat);
      saturated_ = saturated_ || sat;
      return applied_command();
    }
    // yfv += (Af - I) yfv + bf y + gf v, all from the previous values
    // (element-wise: no memcpy of an array on the Cortex-M0+).
    const std::int32_t yf0 = yf_[0];
    const std::int32_t yf1 = Order == 2 ? yf_[Order - 1] : 0;
    for (unsigned i = 0; i < static_cast<unsigned>(Order); ++i) {
      std::int64_t d = (i == 0 ? yf0 : yf1) + mul_exact(c_.bf[i], sy) + mul_exact(c_.gf[i], v_);
      d += mul_exact(c_.af[i][0], yf0);
      if constexpr (Order == 2) d += mul_exact(c_.af[i][Order - 1], yf1);
      yf_[i] = internal::saturate_report(d, sat);
    }
    integral_ = internal::saturate_report(integral_ + mul_exact(c_.gi, v_) - mul_exact(c_.ki_h, yf_[0]), sat);
    const std::int32_t ff = to_command(u_ff.raw());
    const std::int64_t reference = mul_exact(c_.kr, q15_to_state(r.raw()));
    if (__builtin_expect(resume_ ? 1 : 0, 0) != 0) {
      // The first automatic tick after manual mode: the integrator is preset
      // so that the command (with this tick's u_ff) equals the applied one.
      integral_ = internal::saturate_report(
          static_cast<std::int64_t>(integral_) + (static_cast<std::int64_t>(u_applied_) - ff) - (reference + feedback()), sat);
      resume_ = false;
    }
    const std::int64_t fb = feedback();
    const std::int64_t u = reference + fb + ff;
    u_applied_ = internal::limit_command_wide(u, u_applied_, c_.limits);
    v_ = saturate_v(u_applied_ - ff - fb, sat);
    saturated_ = saturated_ || sat;
    return applied_command();
  }

  constexpr void set_applied_command(Q15 u) {
    const std::int32_t applied = to_command(u.raw());
    v_ = saturate_v(v_ + applied - u_applied_, saturated_);
    u_applied_ = applied;
  }
  /// The first automatic tick after manual mode continues from the manual command.
  constexpr void set_manual(Q15 u) {
    mode_ = Mode::kManual;
    resume_ = true;
    u_applied_ = internal::clamp_command(to_command(u.raw()), c_.limits);
  }
  [[nodiscard]] constexpr Mode mode() const { return mode_; }
  constexpr void set_automatic() { mode_ = Mode::kAutomatic; }
  [[nodiscard]] constexpr Q15 applied_command() const {
    return internal::command_to_q15(u_applied_, kStateFracBits - c_.command_exp);
  }

  /// True when a state saturated since configure() or clear_saturation().
  [[nodiscard]] constexpr bool saturated() const { return saturated_; }
  constexpr void clear_saturation() { saturated_ = false; }

  /// The coefficient set in force.
  [[nodiscard]] constexpr Coefficients coefficients() const { return c_; }
  /// yf (state format: yf / Y).
  [[nodiscard]] constexpr std::int32_t filtered_measurement() const { return yf_[0]; }
  /// yf' / (Y sigma) (order 2; 0 for order 1).
  [[nodiscard]] constexpr std::int32_t filtered_derivative() const {
    if constexpr (Order == 2) return yf_[1];
    return 0;
  }
  /// The integrator (command format).
  [[nodiscard]] constexpr std::int32_t integral() const { return integral_; }
  /// The feed v (command format, 64 bits).
  [[nodiscard]] constexpr std::int64_t feed() const { return v_; }

  /// The range of v: +-2^kFeedBits in the command format (64 bits).
  static constexpr int kFeedBits = 47;

 private:
  /// v = u_a - u_ff - fb is the reference feedthrough minus what the limits
  /// removed: far outside the command format while a large error is held
  /// at the limits (a full-scale step of y saturated a 32-bit v within 17
  /// ticks). |fb| < 2^31 + 2^47 for any state, so |v| <= 2^kFeedBits is
  /// reached only with coefficient sets no design makes.
  static constexpr std::int64_t saturate_v(std::int64_t v, bool& saturated) {
    return internal::saturate_report_wide(v, kFeedBits, saturated);
  }
  /// A set's status, or its formats' check (internal::check_design() does
  /// not see this header's check_coefficients()).
  static constexpr Status check(const Q15Design<Coefficients>& design) {
    return design.status != Status::kOk ? design.status : internal::check_coefficients(design.coefficients);
  }
  /// apply()'s work: the new coefficients and `limits` (in the set's
  /// command format), bumpless (see apply()).
  constexpr void install(const Coefficients& c, const Q15Limits& limits) {
    using internal::rescale_command_wide;
    const Q15Limits kept = limits;  // `limits` may be c_.limits itself
    const std::int64_t reference_old = reference_term(r_last_);
    const std::int64_t law_old = reference_old + feedback();
    const int d = c_.command_exp - c.command_exp;
    // yf = x1 / dc: x1 = dc_old yf kept, yf = x1 / dc_new (two roundings of
    // 2^-31 relative; order 2 yf' likewise, then to the new sigma).
    for (unsigned i = 0; i < static_cast<unsigned>(Order); ++i) {
      const std::int64_t x = mul_exact(c_.dc, yf_[i]);
      yf_[i] = internal::saturate_report(mul_exact(c.inv_dc_wide, x), saturated_);
    }
    if constexpr (Order == 2) {
      yf_[1] = internal::rescale_state(yf_[1], static_cast<int>(c_.sigma_exp) - static_cast<int>(c.sigma_exp),
                                       saturated_);
    }
    c_ = c;
    c_.limits = kept;
    u_applied_ = internal::saturate_report(rescale_command_wide(u_applied_, d), saturated_);
    const std::int64_t reference_new = reference_term(r_last_);
    const std::int64_t rest = reference_new + (feedback() - integral_);  // the new law without its integrator
    integral_ = internal::saturate_report(rescale_command_wide(law_old, d) - rest, saturated_);
    // v + feedback = u_a - u_ff: the feedback moved by reference_old - reference_new.
    v_ = saturate_v(rescale_command_wide(v_ - reference_old, d) + reference_new, saturated_);
  }
  /// kr r, command format, exact.
  constexpr std::int64_t reference_term(std::int16_t r) const { return mul_exact(c_.kr, q15_to_state(r)); }
  constexpr std::int32_t to_command(std::int16_t u) const {
    return static_cast<std::int32_t>(u) * (std::int32_t{1} << (kStateFracBits - 15 - c_.command_exp));
  }
  /// I - kp yf (- kd yf'): the command without the reference feedthrough, exact in 64 bits.
  constexpr std::int64_t feedback() const {
    std::int64_t fb = integral_ - mul_exact(c_.kp, yf_[0]);
    if constexpr (Order == 2) fb -= mul_exact(c_.kd, yf_[1]);
    return fb;
  }

  std::array<std::int32_t, Order> yf_{};  // [yf, (yf')], state format
  std::int32_t integral_ = 0;             // command format
  std::int64_t v_ = 0;                    // command format, |v| <= 2^kFeedBits
  std::int32_t u_applied_ = 0;            // command format
  std::int16_t r_last_ = 0;               // the last tick's reference (bumpless apply)
  Coefficients c_{};
  Mode mode_ = Mode::kAutomatic;
  bool saturated_ = false;
  bool resume_ = false;  // set by set_manual(): the next automatic tick continues from u_applied
};

using PidfExact1q15 = Q15PidfExact<1>;  // the naming rule of docs/architecture.md
using PidfExact2q15 = Q15PidfExact<2>;

}  // namespace adrc
