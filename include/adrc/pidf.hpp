// adrc/pidf.hpp: PI (order 1) and PID (order 2) with set-point weight and a
// low-pass on the measurement, the structure that linear ADRC is equivalent
// to, in floating point:
//   u = kp (b r - yf) + ki int(r - yf) dt - kd yf' (+ u_ff)
// Discretisation (docs/controllers.md): exact ZOH of the measurement filter in
// the current form (yf answers y(k) in the same tick), trapezoidal integrator
// I(k) = I(k-1) + ki h (e(k) + e(k-1)) / 2 with e = r - yf, yf' taken from the
// filter's own state (order 2). Converges to the continuous controller as h -> 0.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <cstdint>
#include <type_traits>

#include "adrc/discretization.hpp"
#include "adrc/internal/float_controller.hpp"
#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"

namespace adrc {

/// What the integrator does when the command is limited.
enum class AntiWindup : std::uint8_t {
  kTracking,  ///< the integrator tracks the applied command: I += u_applied - u
  kNone,      ///< no protection (for comparisons only)
};

/// How the reference enters (order 1 only offers kExact).
enum class ReferencePath : std::uint8_t {
  kSetpointWeight,  ///< kp (b r - yf): the paper's PIDF
  kExact,           ///< Cr(s) = (kpr + ki/s + kdr s)/(Tf s + 1): ADRC's exact reference response
};

/// Options of a PIDF beyond its gains.
template <typename T>
struct PidfOptions {
  OutputLimits<T> limits{};
  AntiWindup anti_windup = AntiWindup::kTracking;
  ReferencePath reference_path = ReferencePath::kSetpointWeight;
  ReferencePathGains reference_gains{};  ///< used with ReferencePath::kExact
};

/// Checks raw PIDF gains: all finite, b >= 0, kp, ki, kd of one sign (all
/// >= 0 for a direct-acting loop, all <= 0 for a reverse-acting one, b0 < 0:
/// a cooling loop, an inverted actuator), Tf > 0, and for order 2 d > 0 and
/// 1/Tf^2 finite.
[[nodiscard]] constexpr Status validate(const PidfGains& g, int order) {
  using internal::is_finite;
  if (order != 1 && order != 2) return Status::kInvalidOrder;
  if (!is_finite(g.kp) || !is_finite(g.ki) || !is_finite(g.kd) || !is_finite(g.b) || g.b < 0.0) {
    return Status::kInvalidGain;
  }
  const bool any_positive = g.kp > 0.0 || g.ki > 0.0 || g.kd > 0.0;
  const bool any_negative = g.kp < 0.0 || g.ki < 0.0 || g.kd < 0.0;
  if (any_positive && any_negative) return Status::kMixedGainSigns;
  if (!is_finite(g.tf_s) || g.tf_s <= 0.0) return Status::kInvalidFilter;
  if (order == 2 && (!is_finite(g.d) || g.d <= 0.0)) return Status::kInvalidFilter;
  // The second-order filter's 1/Tf^2 must be finite (Tf below about 1e-154 s is not).
  if (order == 2 && (!(g.tf_s * g.tf_s > 0.0) || !is_finite(1.0 / (g.tf_s * g.tf_s)))) return Status::kInvalidFilter;
  return Status::kOk;
}

namespace internal {

/// What Pidf::step() reads besides the gate, in load order (one load_block
/// with the gate on a Cortex-M4F): the filter and integrator states and the
/// coefficients of the set-point-weight path. The filtered measurement is
/// held as its deviation d = yf - y(k) from the last measurement and the
/// integrator is summed with compensation (docs/controllers.md, "Keeping the
/// digits"), so that fast sample rates do not round the small per-tick
/// increments away.
template <typename T, int Order>
struct PidfBlock;

/// Order 2's other coefficients (the end of its block).
template <typename T>
struct PidfRest {
  T ad11m1 = T(0);  ///< filter: Ad[1][1] - 1 (near 0: keeps its digits)
  T kih = T(0);
  T kpb1 = T(0);
  T kp = T(0);
  T kd = T(0);
};

template <typename T>
struct PidfBlock<T, 1> {
  T d = T(0);                  ///< yf - y(k): the filtered measurement as a deviation
  T y_prev = T(0);             ///< y(k)
  T e_prev = T(0);             ///< integrated error of the last tick (trapezoid)
  Compensated<T> integral{};   ///< ki int(e), units of u
  T fb = T(0);                 ///< filter: 1 - exp(-h/Tf) (from expm1): d = g - fb g, g = d + y(k-1) - y(k)
  T kih = T(0);                ///< ki h / 2
  T kpb1 = T(0);               ///< kp (b - 1): u = kpb1 r + kp e + I, e = r - yf
  T kp = T(0);
};

template <typename T>
struct PidfBlock<T, 2> {
  Compensated<T> d{};          ///< yf - y(k), summed with compensation (its own pole is at 1 - Bd0, near 1)
  T y_prev = T(0);
  T dyf = T(0);                ///< yf' (a decaying state: plain sums keep it within the targets)
  T e_prev = T(0);
  Compensated<T> integral{};
  T bd0 = T(0);                ///< filter: Bd[0], Bd[1], Ad[0][1]
  T bd1 = T(0);
  T ad01 = T(0);
  PidfRest<T> rest{};
};

}  // namespace internal

/// Discrete PIDF. T is float or double; Order is 1 (PI, first-order filter)
/// or 2 (PID, second-order filter). Same calling rules as Adrc.
template <typename T, int Order>
class Pidf : public internal::FloatController<Pidf<T, Order>, T, internal::PidfBlock<T, Order>> {
  static_assert(Order == 1 || Order == 2, "PIDF order must be 1 or 2");
  using Base = internal::FloatController<Pidf<T, Order>, T, internal::PidfBlock<T, Order>>;
  friend Base;
  static constexpr bool kChecksItsInputs = true;  // see internal::FloatController
  using Base::out_;
  using Base::fast_;
  using Block = internal::PidfBlock<T, Order>;

 public:
  static constexpr int kOrder = Order;

  /// From raw gains. On an error nothing changes.
  [[nodiscard]] constexpr Status configure(const PidfGains& gains, double sample_period_s,
                                           const PidfOptions<T>& options = {}) {
    Status status = validate(gains, Order);
    if (status == Status::kOk && (!internal::is_finite(sample_period_s) || sample_period_s <= 0.0)) {
      status = Status::kInvalidSamplePeriod;
    }
    if (status == Status::kOk) status = validate(options.limits);
    if (status == Status::kOk && Order == 2 && options.reference_path == ReferencePath::kExact) {
      status = Status::kExactReferenceNeedsOrder1;
    }
    if (status == Status::kOk && options.reference_path == ReferencePath::kExact &&
        !(internal::is_finite(options.reference_gains.kpr) && internal::is_finite(options.reference_gains.kdr))) {
      status = Status::kInvalidGain;
    }
    if (status == Status::kOk) status = check_coefficients(gains, sample_period_s, options);
    if (status != Status::kOk) return status;
    set_coefficients(gains, sample_period_s, options);
    this->reset_output(options.limits, sample_period_s);
    anti_windup_ = options.anti_windup;
    commit({});
    fast_.blk.integral = {};
    rd_ = T(0);
    r_prev_ = T(0);
    fast_.blk.e_prev = T(0);
    set_resume(false);
    return Status::kOk;
  }

  /// From an ADRC design through the paper's equivalence formulas.
  [[nodiscard]] constexpr Status configure(const AdrcDesign& design, double sample_period_s,
                                           PidfOptions<T> options = {}) {
    const Status status = validate_for_order(design, sample_period_s, Order);
    if (status != Status::kOk) return status;
    if (options.reference_path == ReferencePath::kExact) options.reference_gains = exact_reference_path(design);
    return configure(pidf_equivalent(design), sample_period_s, options);
  }

  /// New gains at run time; the integrator absorbs the change of the
  /// proportional and derivative terms at the last reference and filter
  /// state, so the command does not jump
  /// (in steady state the next command equals the last one). The limits and
  /// the anti-windup mode are kept. A controller on the exact reference path
  /// needs the reference gains that belong to the new gains: it is refused
  /// with kReferenceGainsRequired (re-tune it from its AdrcDesign).
  /// On an error nothing changes.
  [[nodiscard]] constexpr Status retune(const PidfGains& gains, double sample_period_s) {
    if (exact_reference_) return Status::kReferenceGainsRequired;
    return retune_with(gains, sample_period_s, {});
  }

  /// New design at run time, through the paper's equivalence formulas (and,
  /// on the exact reference path, its reference gains); bumpless as above.
  [[nodiscard]] constexpr Status retune(const AdrcDesign& design, double sample_period_s) {
    const Status status = validate_for_order(design, sample_period_s, Order);
    if (status != Status::kOk) return status;
    const ReferencePathGains reference = exact_reference_ ? exact_reference_path(design) : ReferencePathGains{};
    return retune_with(pidf_equivalent(design), sample_period_s, reference);
  }

 private:
  [[nodiscard]] constexpr Status retune_with(const PidfGains& gains, double sample_period_s,
                                             const ReferencePathGains& reference) {
    Status status = validate(gains, Order);
    if (status == Status::kOk && (!internal::is_finite(sample_period_s) || sample_period_s <= 0.0)) {
      status = Status::kInvalidSamplePeriod;
    }
    PidfOptions<T> options;
    options.reference_path = exact_reference_ ? ReferencePath::kExact : ReferencePath::kSetpointWeight;
    options.reference_gains = reference;
    if (status == Status::kOk) status = check_coefficients(gains, sample_period_s, options);
    if (status != Status::kOk) return status;
    const T p_old = last_proportional() - derivative();
    set_coefficients(gains, sample_period_s, options);
    this->change_sample_period(sample_period_s);
    add_to_integral(p_old - (last_proportional() - derivative()));
    return Status::kOk;
  }

  /// One tick (Base::step; see Adrc::step for the contract). The fast path
  /// (Base) stores nothing unless its command passes the gate, which a NaN or
  /// infinite input cannot: each reaches the command through products and
  /// sums (0 times NaN or infinity is NaN). The general path checks the inputs
  /// before it changes anything.
  template <bool kFeedForward>
  constexpr T step_impl(T r, T y, T u_ff) {
    // The fast path (Base) on one load of each block; its filter output is
    // the general path's too.
    const auto& gated = this->load_gated();
    const auto& b = gated.blk;
    const Filtered f = filtered(b, y);
    {
      // kp (b r - yf) as kp (b - 1) r + kp e: e keeps the digits of r - yf
      // (r - y and the deviation), and yf itself is not needed.
      const T error = (r - y) - deviation_of(f);
      const internal::Compensated<T> integral_next =
          internal::compensated_add(b.integral, kih_of(b) * (error + b.e_prev));
      T u = (kpb1_of(b) * r + kp_of(b) * error) + integral_next.value;
      if constexpr (Order == 2) u -= b.rest.kd * f.dyf;
      if constexpr (kFeedForward) u += u_ff;
      if (Base::inside_gate(u, gated)) {  // then apply(u) is u and tracking adds nothing
        commit(f);
        fast_.blk.e_prev = error;
        fast_.blk.integral.value = integral_next.value;
        fast_.blk.integral.error = integral_next.error;
        out_.u_applied = u;
        return u;
      }
    }
    return step_general<kFeedForward>(r, y, u_ff);
  }

  /// The general path, out of line (the fast path then needs no saved
  /// registers). It filters again from the untouched state: the same values.
  template <bool kFeedForward>
  [[gnu::noinline]] constexpr T step_general(T r, T y, T u_ff) {
    const Filtered f = filtered(fast_.blk, y);
    if constexpr (kFeedForward) {
      if (!internal::finite_samples(r, y, u_ff)) return this->reject();
    } else {
      if (!internal::finite_samples(r, y)) return this->reject();
    }
    commit(f);
    const T r_prev = r_prev_;
    r_prev_ = r;
    if (this->manual()) {
      (void)this->manual_command();
      rd_ = T(0);
      fast_.blk.e_prev = (r - y) - deviation();
      set_resume(true);
      return out_.u_applied;
    }
    T error = (r - y) - deviation();
    if (exact_reference_) {
      // The filtered reference as its deviation rd = rf - r, as the measurement's.
      if constexpr (Order == 1) {
        const T g = rd_ + (r_prev - r);
        rd_ = g - fast_.blk.fb * g;
      }
      error = (r - y) + (rd_ - deviation());
    }
    const T di = kih_of(fast_.blk) * (error + fast_.blk.e_prev);
    fast_.blk.e_prev = error;
    if (resume_) {  // first automatic tick after manual: continue from the manual command
      fast_.blk.integral = {out_.u_applied - proportional(r, error) + derivative() - di, T(0)};
      set_resume(false);
    }
    add_to_integral(di);
    T u = proportional(r, error) + fast_.blk.integral.value - derivative();
    if constexpr (kFeedForward) u += u_ff;
    if (!internal::finite_sample(u)) {
      // T overflowed: hold the command, restart the filter from y and continue
      // from the held command as after manual mode.
      commit({{}, y, T(0)});
      rd_ = T(0);
      fast_.blk.e_prev = r - y;
      set_resume(true);
      return this->hold();
    }
    const T u_lim = this->apply(u);
    if (anti_windup_ == AntiWindup::kTracking) add_to_integral(u_lim - u);
    return u_lim;
  }

 public:

  /// The command really applied last tick (external limit); with tracking
  /// anti-windup the integrator follows it.
  constexpr void set_applied_command(T u_applied) {
    const T before = out_.u_applied;
    if (this->accept_applied(u_applied) && anti_windup_ == AntiWindup::kTracking) add_to_integral(u_applied - before);
  }

  // Manual mode (Base::set_manual, set_automatic): step() applies the manual
  // command and keeps filtering y; the first automatic tick presets the
  // integrator so that the command continues from the manual one.

  [[nodiscard]] constexpr T filtered_measurement() const { return fast_.blk.y_prev + deviation(); }
  [[nodiscard]] constexpr T filtered_derivative() const {
    if constexpr (Order == 2) return fast_.blk.dyf;
    return T(0);
  }
  [[nodiscard]] constexpr T integral() const { return fast_.blk.integral.value; }

 private:
  /// kCoefficientOverflow when a coefficient is not finite in T or h rounds
  /// to 0 in T (gains or sample periods far outside any practical range,
  /// e.g. kp (b - 1) > 3.4e38 or h < 1.4e-45 s in float).
  static constexpr Status check_coefficients(const PidfGains& gains, double h, const PidfOptions<T>& options) {
    Pidf probe;
    probe.set_coefficients(gains, h, options);
    using internal::finite_sample;
    bool ok = finite_sample(static_cast<T>(h)) && static_cast<T>(h) > T(0) && finite_sample(probe.kp_of(probe.fast_.blk)) &&
              finite_sample(probe.kpb1_of(probe.fast_.blk)) && finite_sample(probe.kih_of(probe.fast_.blk)) && finite_sample(probe.kd_of(probe.fast_.blk)) &&
              finite_sample(probe.kpr_) && finite_sample(probe.kdr_) && finite_sample(probe.kdr_tf_) &&
              filter_finite(probe.fast_.blk);
    return ok ? Status::kOk : Status::kCoefficientOverflow;
  }

  static constexpr bool filter_finite(const internal::PidfBlock<T, Order>& b) {
    using internal::finite_sample;
    if constexpr (Order == 1) return finite_sample(b.fb);
    else return finite_sample(b.bd0) && finite_sample(b.bd1) && finite_sample(b.ad01) && finite_sample(b.rest.ad11m1);
  }

  constexpr void set_coefficients(const PidfGains& g, double h, const PidfOptions<T>& options) {
    if constexpr (Order == 1) {
      fast_.blk.kp = static_cast<T>(g.kp);
      fast_.blk.kpb1 = static_cast<T>(g.kp * (g.b - 1.0));
    } else {
      fast_.blk.rest.kp = static_cast<T>(g.kp);
      fast_.blk.rest.kpb1 = static_cast<T>(g.kp * (g.b - 1.0));
    }
    if constexpr (Order == 1) fast_.blk.kih = static_cast<T>(g.ki * h / 2.0);
    else fast_.blk.rest.kih = static_cast<T>(g.ki * h / 2.0);
    if constexpr (Order == 2) fast_.blk.rest.kd = static_cast<T>(g.kd);
    exact_reference_ = Order == 1 && options.reference_path == ReferencePath::kExact;
    set_resume(resume_);  // the gate follows exact_reference_
    kpr_ = static_cast<T>(options.reference_gains.kpr);
    kdr_tf_ = static_cast<T>(options.reference_gains.kdr / g.tf_s);
    kdr_ = static_cast<T>(options.reference_gains.kdr);
    if constexpr (Order == 1) {
      fast_.blk.fb = static_cast<T>(discretize_first_order(g.tf_s, h).b);
    } else {
      const SecondOrderFilter f = discretize_second_order(g.tf_s, g.d, h);
      fast_.blk.ad01 = static_cast<T>(f.ad[0][1]);
      fast_.blk.rest.ad11m1 = static_cast<T>(f.ad[1][1] - 1.0);
      fast_.blk.bd0 = static_cast<T>(f.bd[0]);
      fast_.blk.bd1 = static_cast<T>(f.bd[1]);
    }
  }

  /// The filter's new state: the deviation d = yf - y(k), y(k), yf'.
  struct Filtered {
    std::conditional_t<Order == 1, T, internal::Compensated<T>> d;
    T y;
    T dyf;
  };
  /// The filter in deviation form: with g = yf(k-1) - y(k) = d + (y(k-1) -
  /// y(k)), the new deviation is g - Bd0 g + Ad01 yf' and yf' += (Ad11 - 1) yf' - Bd1 g
  /// (order 1: d = g - fb g; 1 - Bd0 = Ad00 and -Bd1 = Ad10 as the DC gain is 1). The fixed point [d, yf'] = [0, 0] for a constant y
  /// holds exactly in any precision, so the rounding of the coefficients
  /// cannot bias the filter's DC gain. b is fast_.blk or its loaded copy.
  constexpr Filtered filtered(const Block& b, T y) const {
    if constexpr (Order == 1) {
      const T g = b.d + (b.y_prev - y);
      return {g - b.fb * g, y, T(0)};
    } else {
      const T dy = b.y_prev - y;
      const T g = b.d.value + dy;
      return {internal::compensated_add(b.d, (dy - b.bd0 * g) + b.ad01 * b.dyf), y,
              b.dyf + (b.rest.ad11m1 * b.dyf - b.bd1 * g)};
    }
  }

  constexpr void commit(const Filtered& f) {  // scalar by scalar: stays in registers
    if constexpr (Order == 1) {
      fast_.blk.d = f.d;
    } else {
      fast_.blk.d.value = f.d.value;
      fast_.blk.d.error = f.d.error;
      fast_.blk.dyf = f.dyf;
    }
    fast_.blk.y_prev = f.y;
  }

  /// The filtered measurement less y(k) (without its compensation term).
  [[nodiscard]] static constexpr T deviation_of(const Filtered& f) {
    if constexpr (Order == 1) return f.d;
    else return f.d.value;
  }
  [[nodiscard]] constexpr T deviation() const {
    if constexpr (Order == 1) return fast_.blk.d;
    else return fast_.blk.d.value;
  }

  /// The integrator's sum, compensated.
  constexpr void add_to_integral(T d) { fast_.blk.integral = internal::compensated_add(fast_.blk.integral, d); }

  /// kp (b - 1), ki h / 2, kp and kd: in the block, order 2's in its rest.
  static constexpr T kpb1_of(const Block& b) {
    if constexpr (Order == 1) return b.kpb1;
    else return b.rest.kpb1;
  }
  static constexpr T kih_of(const Block& b) {
    if constexpr (Order == 1) return b.kih;
    else return b.rest.kih;
  }
  static constexpr T kp_of(const Block& b) {
    if constexpr (Order == 1) return b.kp;
    else return b.rest.kp;
  }
  static constexpr T kd_of(const Block& b) {
    if constexpr (Order == 2) return b.rest.kd;
    return T(0);
  }

  /// resume_ and the exact reference path take the general path.
  constexpr void set_resume(bool on) {
    resume_ = on;
    this->set_derived_slow(resume_ || exact_reference_);
  }

  /// kd yf' (order 2; nothing to compute for order 1).
  [[nodiscard]] constexpr T derivative() const {
    if constexpr (Order == 2) return fast_.blk.rest.kd * fast_.blk.dyf;
    return T(0);
  }

  /// The non-integrating part of the command apart from the D term, at the
  /// state of the last tick: r is that tick's reference and error its r - yf
  /// (with the filtered reference on the exact path, which uses neither r - yf nor b).
  [[nodiscard]] constexpr T proportional(T r, T error) const {
    if (exact_reference_) {
      const T yf = fast_.blk.y_prev + deviation();
      return kpr_ * (r + rd_) - kp_of(fast_.blk) * yf - kdr_tf_ * rd_;
    }
    return kpb1_of(fast_.blk) * r + kp_of(fast_.blk) * error;
  }
  /// proportional() of the last tick (re-tuning). The fast path keeps no
  /// reference: on the set-point-weight path it is e(k) + yf(k), to the rounding of r.
  [[nodiscard]] constexpr T last_proportional() const {
    const T e = fast_.blk.e_prev;
    if (exact_reference_) return proportional(r_prev_, e);
    return proportional((e + deviation()) + fast_.blk.y_prev, e);
  }

  T rd_ = T(0);        // filtered reference less r (order 1, exact reference path)
  T r_prev_ = T(0);    // reference of the last tick (exact reference path; the fast path does not keep it)
  T kpr_ = T(0);
  T kdr_ = T(0);
  T kdr_tf_ = T(0);    // kdr / Tf
  AntiWindup anti_windup_ = AntiWindup::kTracking;
  bool exact_reference_ = false;
  bool resume_ = false;  // set by manual mode: preset the integrator on the next automatic tick
};

using Pidf1f = Pidf<float, 1>;
using Pidf2f = Pidf<float, 2>;
using Pidf1d = Pidf<double, 1>;
using Pidf2d = Pidf<double, 2>;

}  // namespace adrc
