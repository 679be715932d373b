// adrc/q15_pidf_exact.hpp: the exact discrete PI/PID of adrc/pidf_exact.hpp
// in Q15 arithmetic, on the engine of adrc/internal/q15_engine.hpp with the
// scaling and overflow behaviour of adrc/q15_controllers.hpp: the filter
// states in the signal format (yf = yf/Y, yf' = yf'/(Y sigma)), in error
// form so that its DC gain is exactly 1; the integrator a wide state of the
// command format (it sums the exact products of its small increments); the
// feed v and the command in the command format. The limited command minus
// u_ff is what v sees, as the ADRC's observer does.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "adrc/fixed_point.hpp"
#include "adrc/internal/q15_engine.hpp"
#include "adrc/mode.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/units.hpp"

namespace adrc {

/// The coefficient set of a Q15 exact discrete PID (docs/fixed-point.md):
/// the ADRC's own set, whose observer and law it runs (the exact discrete
/// PID is the ADRC in other coordinates, docs/theory.md section 9: its
/// recursion in Q15 would feed near-cancelling terms into a slow pole, the
/// ADRC's does not), and the gains that express the state in PID
/// coordinates:
///   yf = x1 / dc, yf' = x2 / dc, I = w - (c1/b0) x1 (- (c2/b0) x2),
///   u = kr r + I - kp yf (- kd yf'),  v = u_applied - u_ff - (u - kr r).
template <int Order>
struct alignas(4) Q15PidfExactCoefficients {
  Q15AdrcCoefficients<Order> adrc{};  ///< the observer and the law that run
  // The PID coordinates (accessors only, not on the step path: any shift 0 .. 62).
  Coefficient inv_dc{};   ///< 1 / dc: yf = x1 / dc
  Coefficient preset1{};  ///< c1 Y/(b0 U) 2^(30 - command_exp - 28): x1's share of I
  Coefficient preset2{};  ///< c2 sigma Y/(b0 U) 2^(2 - command_exp): x2's share of I (order 2)
  Coefficient kp{};       ///< kp Y/U 2^(2 - command_exp), on yf
  Coefficient kd{};       ///< kd sigma Y/U 2^(2 - command_exp), on yf' (order 2)
  std::uint8_t command_exp = kMinCommandExp;  ///< the ADRC's
  Q15Precision precision = Q15Precision::kStandard;  ///< the ADRC's
  Q15Limits limits{};
};


/// Designs the Q15 exact discrete PID of an ADRC design (docs/fixed-point.md).
template <int Order>
[[nodiscard]] constexpr Q15Design<Q15PidfExactCoefficients<Order>> design_q15_pidf_exact(
    const AdrcDesign& design, Seconds sample_period, const Q15Scaling& scaling,
    const OutputLimits<double>& limits = {}) {
  static_assert(Order == 1 || Order == 2, "order must be 1 or 2");
  Q15Design<Q15PidfExactCoefficients<Order>> out;
  const Q15Design<Q15AdrcCoefficients<Order>> a = design_q15_adrc<Order>(design, sample_period, scaling, limits);
  out.status = a.status;
  if (a.status != Status::kOk && a.status != Status::kQ15SampleRateTooHigh) return out;
  auto& c = out.coefficients;
  c.adrc = a.coefficients;
  c.command_exp = a.coefficients.command_exp;
  c.limits = a.coefficients.limits;
  c.precision = a.coefficients.precision;
  const double yu = scaling.y_full_scale / scaling.u_full_scale;
  const ExactDiscretePid<Order> e = exact_discrete_pid<Order>(design, sample_period.value());
  const double down = internal::pow2(2 - c.command_exp);
  c.inv_dc = make_coefficient(1.0 / e.dc);
  c.preset1 = make_coefficient(e.c[0] / e.b0 * yu * down);
  c.kp = make_coefficient(e.kp * yu * down);
  if constexpr (Order == 2) {
    const double sigma = internal::pow2(c.adrc.sigma_exp);
    c.preset2 = make_coefficient(e.c[1] / e.b0 * sigma * yu * down);
    c.kd = make_coefficient(e.kd * sigma * yu * down);
  }
  return out;
}

namespace internal {

/// The Q15 exact discrete PID's law: the ADRC's (its state, tick, limits,
/// presets and apply()), with the PID coordinates of its state read
/// through the gains its formats keep.
template <int Order, Q15Precision Precision = Q15Precision::kStandard>
struct Q15PidfExactLaw : Q15AdrcLaw<Order, Precision> {
  using Adrc = Q15AdrcLaw<Order, Precision>;
  using Coefficients = Q15PidfExactCoefficients<Order>;
  using typename Adrc::Table;
  struct Formats : Adrc::Formats {
    Coefficient inv_dc{}, preset1{}, preset2{}, kp{}, kd{};
  };

  static constexpr Table table(const Coefficients& c) { return Adrc::table(c.adrc); }
  static constexpr Formats formats(const Coefficients& c) {
    Formats f;
    static_cast<typename Adrc::Formats&>(f) = Adrc::formats(c.adrc);
    f.inv_dc = c.inv_dc;
    f.preset1 = c.preset1;
    f.preset2 = c.preset2;
    f.kp = c.kp;
    f.kd = c.kd;
    return f;
  }
  static constexpr Coefficients coefficients(const Table& t, const Formats& f, const Q15Limits& limits) {
    Coefficients c;
    c.adrc = Adrc::coefficients(t, f, limits);
    c.inv_dc = f.inv_dc;
    c.preset1 = f.preset1;
    c.preset2 = f.preset2;
    c.kp = f.kp;
    c.kd = f.kd;
    c.command_exp = f.command_exp;
    c.precision = Precision;
    c.limits = limits;
    return c;
  }
  static constexpr Status check(const Coefficients& c) {
    if (c.command_exp != c.adrc.command_exp || c.limits != c.adrc.limits || c.precision != c.adrc.precision) {
      return Status::kQ15CoefficientOverflow;
    }
    return Adrc::check(c.adrc);
  }
  template <class G>
  static constexpr void transfer(typename Adrc::State& s, const G& g_old, const Formats& f_old, const G& g_new,
                                 const Formats& f_new, std::int32_t r, std::int32_t ua, std::uint32_t& clamped) {
    Adrc::transfer(s, g_old, f_old, g_new, f_new, r, ua, clamped);
  }

  // The PID coordinates of the ADRC's state (the accessors).
  static constexpr std::int32_t x1(const typename Adrc::State& s) { return Adrc::A::raw(s.x1); }
  static constexpr std::int32_t x2(const typename Adrc::State& s) {
    if constexpr (Order == 2) {
      return Adrc::A::raw(s.x2);
    } else {
      return 0;
    }
  }
  static constexpr std::int32_t yf(const typename Adrc::State& s, const Formats& f) {
    return product_any(x1(s), f.inv_dc);
  }
  static constexpr std::int32_t yd(const typename Adrc::State& s, const Formats& f) {
    return product_any(x2(s), f.inv_dc);
  }
  static constexpr std::int32_t integral(const typename Adrc::State& s, const Formats& f) {
    std::int64_t i = static_cast<std::int64_t>(Adrc::A::raw(s.w)) - product_any(x1(s), f.preset1);
    if constexpr (Order == 2) i -= product_any(x2(s), f.preset2);
    return saturate_i32(i);
  }
  static constexpr std::int32_t feed(const typename Adrc::State& s, const Formats& f) {
    std::int64_t fb = static_cast<std::int64_t>(integral(s, f)) - product_any(yf(s, f), f.kp);
    if constexpr (Order == 2) fb -= product_any(yd(s, f), f.kd);
    return saturate_i32(s.u_model - fb);
  }
};

/// What a Q15 exact PID adds to the engine, in both forms: the ADRC's
/// (preset(), its raw states x1(), x2(), w(), the model command) and its
/// state in PID coordinates (rounded through the coefficients of the PID
/// coordinates: within an LSB of the command format for the integral, of the
/// signal format times 2^-15 relative for yf and yf').
template <class Law, class Source>
class Q15PidfExactInterface : public Q15AdrcInterface<Law, Source> {
  using Engine = Q15Engine<Law, Source>;

 public:
  /// yf = x1 / dc (signal format, raw / 2^28 of Y).
  [[nodiscard]] constexpr std::int32_t filtered_measurement() const { return Law::yf(Engine::state(), Engine::formats()); }
  /// yf' / (Y sigma) = x2 / dc (order 2; 0 for order 1).
  [[nodiscard]] constexpr std::int32_t filtered_derivative() const {
    return Law::yd(Engine::state(), Engine::formats());
  }
  /// The integrator I (command format).
  [[nodiscard]] constexpr std::int32_t integral() const { return Law::integral(Engine::state(), Engine::formats()); }
  /// The feed v = u_applied - u_ff - (I - kp yf - kd yf') (command format).
  [[nodiscard]] constexpr std::int32_t feed() const { return Law::feed(Engine::state(), Engine::formats()); }
};

template <int Order>
struct Q15FamilyOf<Q15PidfExactCoefficients<Order>> {
  template <Q15Precision P, std::size_t /*DelayCapacity: 0*/>
  using LawOf = Q15PidfExactLaw<Order, P>;
  template <class Law, class Source>
  using Interface = Q15PidfExactInterface<Law, Source>;
};

}  // namespace internal

/// Q15 exact discrete PID; same calling rules as the other Q15 controllers.
///
/// Feed-forward: u_ff is added before limiting and the feed is
/// v = u_applied - u_ff - fb (the command the law is responsible for, as the
/// Q15 ADRC's observer sees it), so the two stay equal with u_ff.
template <int Order, Q15Precision Precision = Q15Precision::kStandard>
class Q15PidfExact
    : public internal::Q15PidfExactInterface<internal::Q15PidfExactLaw<Order, Precision>,
                                             internal::Q15RuntimeSet<internal::Q15PidfExactLaw<Order, Precision>>> {
 public:
  static constexpr int kOrder = Order;
  static constexpr Q15Precision kPrecision = Precision;
  using Coefficients = Q15PidfExactCoefficients<Order>;

  /// design_q15_pidf_exact() for this order (constexpr), as the other controllers' design().
  [[nodiscard]] static constexpr Q15Design<Coefficients> design(const AdrcDesign& design, Seconds sample_period,
                                                                const Q15Scaling& scaling,
                                                                const OutputLimits<double>& limits = {}) {
    return design_q15_pidf_exact<Order>(design, sample_period, scaling, limits);
  }
};

using PidfExact1q15 = Q15PidfExact<1>;  // the naming rule of docs/architecture.md
using PidfExact2q15 = Q15PidfExact<2>;

}  // namespace adrc
