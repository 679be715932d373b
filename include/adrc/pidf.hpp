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

#include "adrc/anti_windup.hpp"
#include "adrc/discretization.hpp"
#include "adrc/internal/float_controller.hpp"
#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"
#include "adrc/units.hpp"

namespace adrc {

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
  /// kTracking's time Tt, >= h; 0 s: the default, adrc_tracking_time_s()
  /// from an ADRC design (the PIDF then saturates like the ADRC),
  /// default_tracking_time_s() from raw gains. A Seconds, as every duration
  /// of a configuration: `options.tracking_time_s = 50_ms`.
  Seconds tracking_time_s{};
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

/// The coefficients step() multiplies with, in the order it loads them: the
/// end of the controller's block (internal::PidfBlock), so that apply()
/// installs them with one struct copy. Order 1 (fb is the filter's
/// 1 - exp(-h / Tf)):
template <typename T, int Order>
struct PidfLaw;
template <typename T>
struct PidfLaw<T, 1> {
  T fb = T(0);            ///< filter: 1 - exp(-h / Tf) (from expm1): d = g - fb g, g = d + y(k-1) - y(k)
  T ki_h_half = T(0);     ///< ki h / 2 (trapezoid)
  T kp_b_minus_1 = T(0);  ///< kp (b - 1): u = kp_b_minus_1 r + kp e + I, e = r - yf
  T kp = T(0);
};
/// Order 2: the second-order filter's Bd[0], Bd[1], Ad[0][1] and
/// Ad[1][1] - 1, then the gains and kd.
template <typename T>
struct PidfLaw<T, 2> {
  T bd0 = T(0);
  T bd1 = T(0);
  T ad01 = T(0);
  T ad11_minus_1 = T(0);  ///< Ad[1][1] - 1 (near 0: keeps its digits)
  T ki_h_half = T(0);
  T kp_b_minus_1 = T(0);
  T kp = T(0);
  T kd = T(0);
};

/// Order 2's filter on a ramp, for apply() (all 0 for order 1, and where T
/// cannot hold them: apply() then keeps the filter's state as it is).
template <typename T>
struct PidfRampLag {
  T lag = T(0);        ///< R = (Ad[1][1] - 1) / Bd[1], the filter's lag on a ramp
  T slope = T(0);      ///< K = Ad[0][1] - Bd[0] R (yf' = s h / K on a ramp)
  T inv_slope = T(0);  ///< 1 / K
};

/// What only the general path reads: the reference path with its gains and
/// the anti-windup (one struct: apply() installs it with one copy).
template <typename T>
struct PidfPaths {
  T kpr = T(0);  ///< exact reference path (order 1): kpr, kdr, kdr / Tf
  T kdr = T(0);
  T kdr_tf = T(0);
  T track = T(1);            ///< kTracking: h / Tt, the share of u_applied - u the integrator takes per tick
  T tracking_time_s = T(0);  ///< Tt as configured (0: the default, re-derived by re-tuning)
  ReferencePath reference_path = ReferencePath::kSetpointWeight;
  AntiWindup anti_windup = AntiWindup::kTracking;
  /// Derived by design() from the limits and the reference path: whether
  /// every tick takes the general path (a rate limit, the exact reference
  /// path). One of the reasons a set is not to be edited by hand.
  std::uint8_t general_path = 0;
};

/// A float (or double) PIDF's coefficient set, from Pidf<T, Order>::design():
/// what configure() and apply() install, computed in double once (constexpr).
/// Trivially copyable; not meant to be edited (apply() trusts a set whose
/// status is kOk). Each part is a copy of what the controller holds.
template <typename T, int Order>
struct PidfCoefficients {
  PidfLaw<T, Order> law{};
  T sample_period_s = T(0);
  TickLimits<T> limits{};
  PidfRampLag<T> ramp{};  ///< order 2
  PidfPaths<T> paths{};
};

namespace internal {

/// What Pidf::step() reads besides the gate, in load order (one load_block
/// with the gate on a Cortex-M4F): the filter and integrator states, then the
/// law (PidfLaw). The filtered measurement is
/// held as its deviation d = yf - y(k) from the last measurement and the
/// integrator is summed with compensation (docs/controllers.md, "Keeping the
/// digits"), so that fast sample rates do not round the small per-tick
/// increments away.
template <typename T, int Order>
struct PidfBlock;

template <typename T>
struct PidfBlock<T, 1> {
  T d = T(0);                  ///< yf - y(k): the filtered measurement as a deviation
  T y_prev = T(0);             ///< y(k)
  T e_prev = T(0);             ///< integrated error of the last tick (trapezoid)
  Compensated<T> integral{};   ///< ki int(e), units of u
  PidfLaw<T, 1> law{};
};

template <typename T>
struct PidfBlock<T, 2> {
  Compensated<T> d{};          ///< yf - y(k), summed with compensation (its own pole is at 1 - Bd0, near 1)
  T y_prev = T(0);
  T dyf = T(0);                ///< yf' (a decaying state: plain sums keep it within the targets)
  T e_prev = T(0);
  Compensated<T> integral{};
  PidfLaw<T, 2> law{};
};

/// Order 2's PidfRampLag in force (apply()); nothing for order 1 (an empty
/// base: no bytes).
template <typename T, int Order>
struct PidfRamp {};
template <typename T>
struct PidfRamp<T, 2> {
  PidfRampLag<T> ramp_{};
};

}  // namespace internal

/// Discrete PIDF. T is float or double; Order is 1 (PI, first-order filter)
/// or 2 (PID, second-order filter). Same calling rules as Adrc.
template <typename T, int Order>
class Pidf : public internal::FloatController<Pidf<T, Order>, T, internal::PidfBlock<T, Order>>,
             private internal::PidfRamp<T, Order> {
  static_assert(Order == 1 || Order == 2, "PIDF order must be 1 or 2");
  using Base = internal::FloatController<Pidf<T, Order>, T, internal::PidfBlock<T, Order>>;
  friend Base;
  static constexpr bool kChecksItsInputs = true;  // see internal::FloatController
  using Base::out_;
  using Base::fast_;
  using Block = internal::PidfBlock<T, Order>;

 public:
  static constexpr int kOrder = Order;

  using Coefficients = PidfCoefficients<T, Order>;

  /// Designs the coefficient set from raw gains for sample period h, in
  /// double (constexpr). Status as configure() would return it.
  [[nodiscard]] static constexpr Designed<Coefficients> design(const PidfGains& gains, Seconds sample_period,
                                                               const PidfOptions<T>& options = {}) {
    return design_with(gains, sample_period.value(), options, default_tracking_time_s(gains, Order));
  }

  /// The same from an ADRC design through the paper's equivalence formulas
  /// (and, on the exact reference path, its reference gains).
  [[nodiscard]] static constexpr Designed<Coefficients> design(const AdrcDesign& design, Seconds sample_period,
                                                               PidfOptions<T> options = {}) {
    Designed<Coefficients> out;
    out.status = validate_for_order(design, sample_period, Order, Family::kPidf);  // its own bound (docs/theory.md)
    if (out.status != Status::kOk) return out;
    if (options.reference_path == ReferencePath::kExact) options.reference_gains = exact_reference_path(design);
    return design_with(pidf_equivalent(design), sample_period.value(), options, adrc_tracking_time_s(design));
  }

 private:
  /// design() with `default_tt` as the tracking time where the options say 0.
  [[nodiscard]] static constexpr Designed<Coefficients> design_with(const PidfGains& gains, double sample_period_s,
                                                                    const PidfOptions<T>& options, double default_tt) {
    Designed<Coefficients> out;
    Status status = validate(gains, Order);
    if (status == Status::kOk && (!internal::is_finite(sample_period_s) || sample_period_s <= 0.0)) {
      status = Status::kInvalidSamplePeriod;
    }
    const Designed<TickLimits<T>> lim = design_tick_limits(options.limits, sample_period_s);
    if (status == Status::kOk) status = lim.status;
    if (status == Status::kOk && Order == 2 && options.reference_path == ReferencePath::kExact) {
      status = Status::kExactReferenceNeedsOrder1;
    }
    if (status == Status::kOk && options.reference_path == ReferencePath::kExact &&
        !(internal::is_finite(options.reference_gains.kpr) && internal::is_finite(options.reference_gains.kdr))) {
      status = Status::kInvalidGain;
    }
    // The default is never shorter than h (at wo h > 2 the ADRC's own would
    // be); an infinite one (a design far outside any practical range) tracks nothing.
    const double user_tt = options.tracking_time_s.value();
    if (status == Status::kOk &&
        !(internal::is_finite(user_tt) && user_tt >= 0.0 && (user_tt == 0.0 || user_tt >= sample_period_s))) {
      status = Status::kInvalidTrackingTime;
    }
    const double tt = user_tt != 0.0 ? user_tt : (default_tt == 0.0 ? 0.0 : internal::cmax(default_tt, sample_period_s));
    out.status = status;
    if (status != Status::kOk) return out;
    out.coefficients = coefficients_for(gains, sample_period_s, options);
    out.coefficients.paths.track = tt == 0.0 ? T(1) : (internal::is_finite(tt) ? static_cast<T>(sample_period_s / tt) : T(0));
    out.coefficients.paths.tracking_time_s = static_cast<T>(user_tt);
    out.coefficients.limits = lim.coefficients;
    out.coefficients.paths.general_path =
        Base::standing_reasons(lim.coefficients, out.coefficients.paths.reference_path == ReferencePath::kExact);
    if (!fits(out.coefficients, gains.kd)) out.status = Status::kCoefficientOverflow;
    return out;
  }


 public:
  /// From raw gains: design() + configure(set). On an error nothing changes.
  [[nodiscard]] constexpr Status configure(const PidfGains& gains, Seconds sample_period,
                                           const PidfOptions<T>& options = {}) {
    return configure(Pidf::design(gains, sample_period, options));
  }

  /// From an ADRC design through the paper's equivalence formulas.
  [[nodiscard]] constexpr Status configure(const AdrcDesign& design, Seconds sample_period,
                                           const PidfOptions<T>& options = {}) {
    return configure(Pidf::design(design, sample_period, options));
  }

  /// Installs a coefficient set and resets the state (start-up: a set
  /// designed at compile time). On an error (the set's status) nothing changes.
  [[nodiscard]] constexpr Status configure(const Designed<Coefficients>& set) {
    if (set.status != Status::kOk) return set.status;
    install(set.coefficients);
    this->reset_output(set.coefficients.limits, set.coefficients.sample_period_s);
    commit({});
    fast_.blk.integral = {};
    rd_ = T(0);
    r_prev_ = T(0);
    fast_.blk.e_prev = T(0);
    this->set_derived_slow(exact_reference());
    return Status::kOk;
  }

  /// Installs a new coefficient set at run time, in O(1) and without double
  /// arithmetic: the integrator absorbs the change of the proportional and
  /// derivative terms at the last reference and filter state, so the
  /// command does not jump (in steady state the next command equals the
  /// last one). The set's limits, anti-windup mode, reference path and
  /// sample period replace the old ones; the mode is kept. On an error (the
  /// set's status) nothing changes.
  [[nodiscard]] constexpr Status apply(const Designed<Coefficients>& set) {
    if (set.status != Status::kOk) return set.status;
    const Coefficients& c = set.coefficients;
    const T r_last = last_reference();
    const T p_old = last_proportional() - derivative();
    if constexpr (Order == 2) carry_filter_over(c);
    const bool exact = Order == 1 && c.paths.reference_path == ReferencePath::kExact;
    // rd_ is 0 whenever the exact path is not in force (the filtered
    // reference starts at r when it comes into force), r_prev_ is kept only
    // while it is.
    if (exact_reference() && !exact) rd_ = T(0);
    if (exact) r_prev_ = r_last;
    const T p_new = proportional_for(c.law, c.paths, exact, r_last, fast_.blk.e_prev) - derivative_for(c.law);
    // A plain sum: one rounding per apply() (the compensation is for the
    // per-tick increments), and exactly nothing for the same law.
    fast_.blk.integral.value += p_old - p_new;
    // The parameters last, each part one copy.
    install(c);
    this->install_output(c.limits, c.sample_period_s, c.paths.general_path);
    return Status::kOk;
  }

  /// New gains at run time, bumpless as apply(); the limits and the
  /// anti-windup mode are kept. A controller on the exact reference path
  /// needs the reference gains that belong to the new gains: it is refused
  /// with kReferenceGainsRequired (re-tune it from its AdrcDesign).
  /// On an error nothing changes.
  [[nodiscard]] constexpr Status retune(const PidfGains& gains, Seconds sample_period) {
    if (exact_reference()) return Status::kReferenceGainsRequired;
    return apply(Pidf::design(gains, sample_period, options_in_force()));
  }

  /// New design at run time, through the paper's equivalence formulas (and,
  /// on the exact reference path, its reference gains); bumpless as apply().
  [[nodiscard]] constexpr Status retune(const AdrcDesign& design, Seconds sample_period) {
    return apply(Pidf::design(design, sample_period, options_in_force()));
  }

  /// The coefficient set in force (apply() of it changes nothing).
  [[nodiscard]] constexpr Coefficients coefficients() const {
    Coefficients c;
    c.law = fast_.blk.law;
    if constexpr (Order == 2) c.ramp = this->ramp_;
    c.paths = paths_;
    c.sample_period_s = this->sample_period_s();
    c.limits = this->tick_limits();
    return c;
  }

 private:
  /// The options of the configuration in force (re-tuning keeps them).
  [[nodiscard]] constexpr PidfOptions<T> options_in_force() const {
    PidfOptions<T> options;
    options.limits = this->limits();
    options.anti_windup = paths_.anti_windup;
    options.tracking_time_s = Seconds{static_cast<double>(paths_.tracking_time_s)};
    options.reference_path = exact_reference() ? ReferencePath::kExact : ReferencePath::kSetpointWeight;
    return options;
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
          internal::compensated_add(b.integral, b.law.ki_h_half * (error + b.e_prev));
      T u = (b.law.kp_b_minus_1 * r + b.law.kp * error) + integral_next.value;
      if constexpr (Order == 2) u -= b.law.kd * f.dyf;
      if constexpr (kFeedForward) u += u_ff;
      if (Base::inside_gate(u, gated)) {  // then limit_command(u) is u and tracking adds nothing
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
    if (this->measurement_rejected(y)) return this->reject();  // before anything changes
    const Filtered f = filtered(fast_.blk, y);
    if constexpr (kFeedForward) {
      if (!internal::finite_samples(r, y, u_ff)) return this->reject();
    } else {
      if (!internal::finite_samples(r, y)) return this->reject();
    }
    // What an overflow of T restores (below): the state before this tick
    // (the states only: the law is not changed here).
    const auto saved_d = fast_.blk.d;
    const T saved_y_prev = fast_.blk.y_prev;
    const T saved_e_prev = fast_.blk.e_prev;
    const internal::Compensated<T> saved_integral = fast_.blk.integral;
    T saved_dyf = T(0);
    if constexpr (Order == 2) saved_dyf = fast_.blk.dyf;
    const T saved_rd = rd_;
    const T saved_r_prev = r_prev_;
    const bool saved_resuming = this->resuming();
    commit(f);
    const T r_prev = r_prev_;
    r_prev_ = r;
    if (this->manual()) {
      (void)this->manual_command();
      rd_ = T(0);
      fast_.blk.e_prev = (r - y) - deviation();
      this->track(y);
      return out_.u_applied;
    }
    T error = (r - y) - deviation();
    if (exact_reference()) {
      // The filtered reference as its deviation rd = rf - r, as the measurement's.
      if constexpr (Order == 1) {
        const T g = rd_ + (r_prev - r);
        rd_ = g - fast_.blk.law.fb * g;
      }
      error = (r - y) + (rd_ - deviation());
    }
    const T di = fast_.blk.law.ki_h_half * (error + fast_.blk.e_prev);
    fast_.blk.e_prev = error;
    if (this->resuming()) {  // first automatic tick after manual: continue from the manual command
      T target = out_.u_applied;
      if constexpr (kFeedForward) target -= u_ff;
      fast_.blk.integral = {target - proportional(r, error) + derivative() - di, T(0)};
      this->set_resuming(false);
    }
    const internal::Compensated<T> before_di = fast_.blk.integral;
    add_to_integral(di);
    T u = proportional(r, error) + fast_.blk.integral.value - derivative();
    if constexpr (kFeedForward) u += u_ff;
    if (!internal::finite_sample(u)) {
      // Finite inputs so large that T overflowed (y = 3e38): the state
      // before this tick back, the command held; the filter never restarts
      // from such a sample.
      fast_.blk.d = saved_d;
      fast_.blk.y_prev = saved_y_prev;
      fast_.blk.e_prev = saved_e_prev;
      fast_.blk.integral = saved_integral;
      if constexpr (Order == 2) fast_.blk.dyf = saved_dyf;
      rd_ = saved_rd;
      r_prev_ = saved_r_prev;
      this->set_resuming(saved_resuming);
      return this->hold();
    }
    const T u_lim = this->limit_command(u);
    if (paths_.anti_windup == AntiWindup::kTracking) {
      add_to_integral(paths_.track * (u_lim - u));
    } else if (paths_.anti_windup == AntiWindup::kClamping && ((u_lim < u && di > T(0)) || (u_lim > u && di < T(0)))) {
      fast_.blk.integral = before_di;  // this tick's integration would push the command further into the limit
    }
    return u_lim;
  }

 public:

  /// Bumpless preset: the next automatic tick's command is u (magnitude-
  /// limited, u_ff included) whatever its r and y, as on the return from
  /// manual mode (the integrator is preset on that tick). The mode is kept:
  /// in manual mode the return to automatic continues from u. A NaN or
  /// infinite u raises fault() and changes nothing else. O(1), float only;
  /// not concurrently with step().
  constexpr void preset(T u) { this->preset_command(u); }

  /// The command really applied last tick (external limit); with tracking
  /// anti-windup the integrator follows it.
  constexpr void set_applied_command(T u_applied) {
    const T before = out_.u_applied;
    if (this->accept_applied(u_applied) && paths_.anti_windup == AntiWindup::kTracking) {
      add_to_integral(paths_.track * (u_applied - before));
    }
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
  /// False (kCoefficientOverflow) when a coefficient is not finite in T or
  /// h rounds to 0 in T (gains or sample periods far outside any practical
  /// range, e.g. kp (b - 1) > 3.4e38 or h < 1.4e-45 s in float).
  static constexpr bool fits(const Coefficients& c, double kd) {
    using internal::finite_sample;
    const PidfLaw<T, Order>& l = c.law;
    bool ok = finite_sample(c.sample_period_s) && c.sample_period_s > T(0);
    // kd must be finite in T for order 1 as well, which does not hold it.
    for (T v : {static_cast<T>(kd), l.ki_h_half, l.kp_b_minus_1, l.kp, c.paths.kpr, c.paths.kdr, c.paths.kdr_tf}) {
      ok = ok && finite_sample(v);
    }
    if constexpr (Order == 1) {
      ok = ok && finite_sample(l.fb);
    } else {
      for (T v : {l.bd0, l.bd1, l.ad01, l.ad11_minus_1}) ok = ok && finite_sample(v);
    }
    return ok;
  }

  /// The coefficients of validated gains, in double, rounded once to T.
  static constexpr Coefficients coefficients_for(const PidfGains& g, double h, const PidfOptions<T>& options) {
    Coefficients c;
    PidfLaw<T, Order>& l = c.law;
    l.kp = static_cast<T>(g.kp);
    l.kp_b_minus_1 = static_cast<T>(g.kp * (g.b - 1.0));
    l.ki_h_half = static_cast<T>(g.ki * h / 2.0);
    c.paths.reference_path = Order == 1 ? options.reference_path : ReferencePath::kSetpointWeight;
    c.paths.anti_windup = options.anti_windup;
    c.paths.kpr = static_cast<T>(options.reference_gains.kpr);
    c.paths.kdr_tf = static_cast<T>(options.reference_gains.kdr / g.tf_s);
    c.paths.kdr = static_cast<T>(options.reference_gains.kdr);
    c.sample_period_s = static_cast<T>(h);
    if constexpr (Order == 1) {
      l.fb = static_cast<T>(discretize_first_order(g.tf_s, h).b);
    } else {
      l.kd = static_cast<T>(g.kd);
      const SecondOrderFilter f = discretize_second_order(g.tf_s, g.d, h);
      l.ad01 = static_cast<T>(f.ad[0][1]);
      l.ad11_minus_1 = static_cast<T>(f.ad[1][1] - 1.0);
      l.bd0 = static_cast<T>(f.bd[0]);
      l.bd1 = static_cast<T>(f.bd[1]);
      // For apply() only: left 0 (apply() then keeps the filter's state as
      // it is) where T cannot hold them, rather than refusing the design.
      const double lag = (f.ad[1][1] - 1.0) / f.bd[1];
      const double slope = f.ad[0][1] - f.bd[0] * lag;
      const PidfRampLag<T> ramp{static_cast<T>(lag), static_cast<T>(slope), static_cast<T>(1.0 / slope)};
      if (internal::finite_sample(ramp.lag) && internal::finite_sample(ramp.slope) &&
          internal::finite_sample(ramp.inv_slope) && ramp.slope != T(0) && ramp.inv_slope != T(0)) {
        c.ramp = ramp;
      }
    }
    return c;
  }

  /// The set's law, ramp lag and paths, one struct copy each (the limits:
  /// install_output()).
  constexpr void install(const Coefficients& c) {
    internal::copy_block(fast_.blk.law, c.law);
    if constexpr (Order == 2) internal::copy_block(this->ramp_, c.ramp);
    internal::copy_block(paths_, c.paths);
  }  // the gate follows exact_reference() in install_output() or configure()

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
      return {g - b.law.fb * g, y, T(0)};
    } else {
      const T dy = b.y_prev - y;
      const T g = b.d.value + dy;
      return {internal::compensated_add(b.d, (dy - b.law.bd0 * g) + b.law.ad01 * b.dyf), y,
              b.dyf + (b.law.ad11_minus_1 * b.dyf - b.law.bd1 * g)};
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

  /// Order 2: the filter's lag carried over to the new filter. A ramp
  /// y(k) = y0 + s h k holds the discrete filter at its fixed point
  /// yf' = s h / K, yf - y = s h + R yf', with R = (Ad11 - 1) / Bd1 (about
  /// -2 d Tf: the filter's lag) and K = Ad01 - Bd0 R (exact for the
  /// discrete filter in deviation form). The slope is read from yf' with
  /// the old filter's K, and yf', yf - y are moved to the new filter's fixed
  /// point for it; what differs from a ramp (the transient) is kept.
  /// Without it the new filter started from the old one's lag: after a
  /// switch in a transient the order-2 PIDF's command moved by up to 0.16 per
  /// tick for tens of ticks, eight times its motion before (the
  /// gain-scheduling target test); with it 0.007, as before the switch, and
  /// on a ramp a re-tuned controller moves as one that ran the new design
  /// all along (`PidfRetune.*`, 1e-10 in double). Nothing changes in steady
  /// state (yf' = 0) or for the same filter. The set carries R, K and 1 / K
  /// (computed in double by design()), so apply() multiplies only. Q15Pidf
  /// does the same in its formats.
  constexpr void carry_filter_over(const Coefficients& c) {
    auto& b = fast_.blk;
    const PidfRampLag<T>& ramp = this->ramp_;  // the filter in force
    // K_old / K_new; 0 where either set has no ramp (not configured yet, or
    // not representable: the state is kept as it is).
    const T ratio = ramp.slope * c.ramp.inv_slope;
    if (ratio == T(0)) return;
    if (ramp.lag == c.ramp.lag && ramp.slope == c.ramp.slope) return;  // the same filter: exactly nothing to do
    const T dyf_new = b.dyf * ratio;  // s h = yf' K_old
    const T shift = c.ramp.lag * dyf_new - ramp.lag * b.dyf;
    b.d.value += shift;  // a plain sum: one rounding per apply(), the compensation kept for the ticks
    b.dyf = dyf_new;
    b.e_prev -= shift;  // r - yf: the last reference stays e(k) + yf(k) (last_reference())
  }

  /// The integrator's sum, compensated.
  constexpr void add_to_integral(T d) { fast_.blk.integral = internal::compensated_add(fast_.blk.integral, d); }

  /// kd yf' (order 2; nothing to compute for order 1), with the law in force or `law`.
  [[nodiscard]] constexpr T derivative() const { return derivative_for(fast_.blk.law); }
  [[nodiscard]] constexpr T derivative_for(const PidfLaw<T, Order>& law) const {
    if constexpr (Order == 2) return law.kd * fast_.blk.dyf;
    return T(0);
  }

  /// The non-integrating part of the command apart from the D term, at the
  /// state of the last tick: r is that tick's reference and error its r - yf
  /// (with the filtered reference on the exact path, which uses neither r - yf nor b).
  /// With the law and paths in force, or with `law` and `paths` (apply()).
  [[nodiscard]] constexpr T proportional(T r, T error) const {
    return proportional_for(fast_.blk.law, paths_, exact_reference(), r, error);
  }
  [[nodiscard]] constexpr T proportional_for(const PidfLaw<T, Order>& law, const PidfPaths<T>& paths, bool exact,
                                             T r, T error) const {
    if (exact) {
      const T yf = fast_.blk.y_prev + deviation();
      return paths.kpr * (r + rd_) - law.kp * yf - paths.kdr_tf * rd_;
    }
    return law.kp_b_minus_1 * r + law.kp * error;
  }
  /// proportional() of the last tick (re-tuning). The fast path keeps no
  /// reference: on the set-point-weight path it is e(k) + yf(k), to the rounding of r.
  [[nodiscard]] constexpr T last_proportional() const { return proportional(last_reference(), fast_.blk.e_prev); }
  /// The reference of the last tick.
  [[nodiscard]] constexpr T last_reference() const {
    if (exact_reference()) return r_prev_;
    return (fast_.blk.e_prev + deviation()) + fast_.blk.y_prev;
  }

  T rd_ = T(0);        // filtered reference less r (order 1, exact reference path; 0 on the other)
  T r_prev_ = T(0);    // reference of the last tick (exact reference path; the fast path does not keep it)
  PidfPaths<T> paths_{};  // the reference path with its gains and the anti-windup in force

  /// The exact reference path is in force (order 1 only).
  [[nodiscard]] constexpr bool exact_reference() const {
    if constexpr (Order == 1) return paths_.reference_path == ReferencePath::kExact;
    return false;
  }
};

using Pidf1f = Pidf<float, 1>;
using Pidf2f = Pidf<float, 2>;
using Pidf1d = Pidf<double, 1>;
using Pidf2d = Pidf<double, 2>;

}  // namespace adrc
