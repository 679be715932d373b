// adrc/pidf_exact.hpp: the exact discrete PI equivalent of the order-1
// discrete ADRC ("pidf-exact"): a PI with a first-order measurement filter
// and a backward-rectangle integrator whose response to y, to r and, with
// limits active, to the applied command equals the ADRC's to rounding.
//
//   yf(k) = p yf(k-1) + (1 - p) y(k) + gf v(k-1)
//   I(k)  = I(k-1) - kid h yf(k) + gi v(k-1)
//   u(k)  = kr r(k) - kpd yf(k) + I(k) (+ u_ff),   u_a(k) = limits(u(k))
//   v(k)  = u_a(k) (- u_ff(k)) + kpd yf(k) - I(k)   (= kr r(k) while no limit acts)
//
// with p = beta^2 (1 - KP h), kpd, kid of docs/theory.md section 9, kr = KP/b0,
// gf = b0 h beta^2 (1 - p) / (1 - beta^2), gi = (1 - beta) / (1 + beta).
// v feeds the reference and the applied command into both states; with
// gf = gi = 0 and I fed ki h r instead, this is the set-point-weight PI.
// Derivation (sympy): sim/experiments/exact_discrete_pidf.py.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>

#include "adrc/anti_windup.hpp"
#include "adrc/internal/float_controller.hpp"
#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"
#include "adrc/units.hpp"

namespace adrc {

/// Gains of the exact discrete PI of an order-1 design at sample period h.
struct ExactDiscretePi {
  double p = 0.0;    ///< filter pole beta^2 (1 - KP h)
  double kpd = 0.0;  ///< proportional gain on yf
  double kid = 0.0;  ///< integral gain, per second
  double kr = 0.0;   ///< reference feedthrough KP / b0
  double gf = 0.0;   ///< feed of v into the filter state
  double gi = 0.0;   ///< feed of v into the integrator
  double t11 = 0.0;  ///< yf = t11 xh1 (map from the ADRC's observer state)
  double t21 = 0.0;  ///< I = t21 xh1 - xh2 / b0
};

/// The exact discrete PI (formulas.md-style closed forms, checked against
/// the ADRC in tests/runtime/pidf_exact_test.cpp). Order-1 designs only.
[[nodiscard]] constexpr ExactDiscretePi exact_discrete_pi(const AdrcDesign& design, double sample_period_s) {
  const double h = sample_period_s, b0 = design.b0;
  const double kp = adrc_gains(design).k_p;
  const DiscreteObserver obs = discrete_observer(design, h);
  const double beta = obs.beta;
  const double one_minus_beta = -internal::cexpm1(-adrc_gains(design).wo_rad_s * h);
  const double one_minus_beta2 = one_minus_beta * (1.0 + beta);
  ExactDiscretePi e;
  e.p = beta * beta * (1.0 - kp * h);
  const double one_minus_p = one_minus_beta2 + beta * beta * kp * h;
  e.kpd = one_minus_beta * (one_minus_beta + 2.0 * beta * kp * h) / (b0 * h * one_minus_p);
  e.kid = kp * one_minus_beta * one_minus_beta / (b0 * h * one_minus_p);
  e.kr = kp / b0;
  e.gf = b0 * h * beta * beta * one_minus_p / one_minus_beta2;
  e.gi = one_minus_beta / (1.0 + beta);
  e.t11 = one_minus_p / one_minus_beta2;
  e.t21 = one_minus_beta * (1.0 - kp * h) / (b0 * h * (1.0 + beta));
  return e;
}

/// The exact discrete PID of either order (docs/theory.md section 9): the
/// ADRC's own closed-loop dynamics in PID coordinates. The first Order rows
/// of the ADRC's closed-loop state matrix do not involve the disturbance
/// estimate, so the estimates [y, (y')] scaled to unit DC gain are a discrete
/// measurement filter of order 1 or 2 (one numerator zero for order 2); the
/// disturbance estimate, shifted by c^T [y, (y')], is a backward-rectangle
/// integrator of yf.
///   yfv(k) = Af yfv(k-1) + bf y(k) + gf v(k-1)     yfv = [yf, (yf')]
///   I(k)   = I(k-1) - ki h yf(k) + gi v(k-1)
///   u(k)   = kr r(k) - kp yf(k) (- kd yf'(k)) + I(k),  v(k) = u_a(k) - u(k) + kr r(k)
/// (u(k) without feed-forward: v sees u_a(k) - u_ff(k))
template <int Order>
struct ExactDiscretePid {
  std::array<std::array<double, Order>, Order> af{};  ///< filter state matrix
  std::array<double, Order> bf{};   ///< measurement input (unit DC gain from y to yf)
  std::array<double, Order> gf{};   ///< feed of v into the filter states
  double ki_h = 0.0;                ///< ki h
  double gi = 0.0;                  ///< feed of v into the integrator
  double kp = 0.0;                  ///< on yf
  double kd = 0.0;                  ///< on yf' (order 2), seconds
  double kr = 0.0;                  ///< reference feedthrough KP / b0
  double dc = 1.0;                  ///< DC gain of the observer's y estimate (yf = xh1 / dc)
  std::array<double, Order> c{};    ///< I = -(xh_last + c^T xh_1..n) / b0
  double b0 = 1.0;
};

namespace internal {

/// Solves the small linear system a x = b (n <= 3) by Gaussian elimination
/// with partial pivoting; constexpr.
template <int N>
constexpr std::array<double, N> solve(std::array<std::array<double, N>, N> a, std::array<double, N> b) {
  for (int col = 0; col < N; ++col) {
    int pivot = col;
    for (int r = col + 1; r < N; ++r) {
      if (cabs(a[static_cast<unsigned>(r)][static_cast<unsigned>(col)]) >
          cabs(a[static_cast<unsigned>(pivot)][static_cast<unsigned>(col)])) pivot = r;
    }
    const auto uc = static_cast<unsigned>(col), up = static_cast<unsigned>(pivot);
    auto row = a[uc]; a[uc] = a[up]; a[up] = row;
    const double t = b[uc]; b[uc] = b[up]; b[up] = t;
    for (int r = col + 1; r < N; ++r) {
      const auto ur = static_cast<unsigned>(r);
      const double f = a[ur][uc] / a[uc][uc];
      for (int k = col; k < N; ++k) a[ur][static_cast<unsigned>(k)] -= f * a[uc][static_cast<unsigned>(k)];
      b[ur] -= f * b[uc];
    }
  }
  std::array<double, N> x{};
  for (int r = N - 1; r >= 0; --r) {
    const auto ur = static_cast<unsigned>(r);
    double sum = b[ur];
    for (int k = r + 1; k < N; ++k) sum -= a[ur][static_cast<unsigned>(k)] * x[static_cast<unsigned>(k)];
    x[ur] = sum / a[ur][ur];
  }
  return x;
}

}  // namespace internal

/// Computes the exact discrete PID of a design (order 1 or 2) at sample period h.
template <int Order>
[[nodiscard]] constexpr ExactDiscretePid<Order> exact_discrete_pid(const AdrcDesign& design, double sample_period_s) {
  constexpr int n = Order + 1;  // observer states
  const double h = sample_period_s, b0 = design.b0;
  const AdrcGains g = adrc_gains(design);
  const DiscreteObserver obs = discrete_observer(design, h);
  // Phi, Gam of the integrator chain; K of the control law.
  std::array<std::array<double, n>, n> phi{};
  std::array<double, n> input_vector{}, k{}, l{};
  for (int i = 0; i < n; ++i) phi[static_cast<unsigned>(i)][static_cast<unsigned>(i)] = 1.0;
  if constexpr (Order == 1) {
    phi[0][1] = h;
    input_vector = {b0 * h, 0.0};
    k = {g.k_p / b0, 1.0 / b0};
  } else {
    phi[0][1] = h; phi[0][2] = h * h / 2.0; phi[1][2] = h;
    input_vector = {b0 * h * h / 2.0, b0 * h, 0.0};
    k = {g.k_p / b0, g.k_d / b0, 1.0 / b0};
  }
  for (int i = 0; i < n; ++i) l[static_cast<unsigned>(i)] = obs.observer_gains[static_cast<unsigned>(i)];
  // M = (I - L C) Phi, N = (I - L C) Gam, Acl = M - N K.
  std::array<std::array<double, n>, n> acl{};
  std::array<double, n> nv{};
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<unsigned>(i);
    nv[ui] = input_vector[ui] - l[ui] * input_vector[0];
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<unsigned>(j);
      acl[ui][uj] = phi[ui][uj] - l[ui] * phi[0][uj];
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      acl[static_cast<unsigned>(i)][static_cast<unsigned>(j)] -= nv[static_cast<unsigned>(i)] * k[static_cast<unsigned>(j)];
  ExactDiscretePid<Order> e;
  e.b0 = b0;
  e.kr = g.k_p / b0;
  // DC gain of xh1 from y through the filter block: solve (I - Af) x = L_f.
  std::array<std::array<double, Order>, Order> i_minus_af{};
  std::array<double, Order> lf{};
  for (int i = 0; i < Order; ++i) {
    const auto ui = static_cast<unsigned>(i);
    lf[ui] = l[ui];
    for (int j = 0; j < Order; ++j) {
      const auto uj = static_cast<unsigned>(j);
      e.af[ui][uj] = acl[ui][uj];
      i_minus_af[ui][uj] = (i == j ? 1.0 : 0.0) - acl[ui][uj];
    }
  }
  e.dc = internal::solve<Order>(i_minus_af, lf)[0];
  for (int i = 0; i < Order; ++i) {
    const auto ui = static_cast<unsigned>(i);
    e.bf[ui] = l[ui] / e.dc;
    e.gf[ui] = nv[ui] / e.dc;
  }
  // Integrator: find c and kappa with a3 + (Af - I)^T c = kappa Af^T e1 and L3 + c . Lf = kappa L1.
  std::array<std::array<double, Order + 1>, Order + 1> sys{};
  std::array<double, Order + 1> rhs{};
  const auto last = static_cast<unsigned>(Order);
  for (int j = 0; j < Order; ++j) {  // component j of the row-vector equation
    const auto uj = static_cast<unsigned>(j);
    for (int i = 0; i < Order; ++i) {
      const auto ui = static_cast<unsigned>(i);
      sys[uj][ui] = acl[ui][uj] - (i == j ? 1.0 : 0.0);
    }
    sys[uj][last] = -acl[0][uj];
    rhs[uj] = -acl[last][uj];
  }
  for (int i = 0; i < Order; ++i) sys[last][static_cast<unsigned>(i)] = l[static_cast<unsigned>(i)];
  sys[last][last] = -l[0];
  rhs[last] = -l[last];
  const std::array<double, Order + 1> sol = internal::solve<Order + 1>(sys, rhs);
  const double kappa = sol[last];
  double c_dot_n = 0.0;
  for (int i = 0; i < Order; ++i) {
    e.c[static_cast<unsigned>(i)] = sol[static_cast<unsigned>(i)];
    c_dot_n += sol[static_cast<unsigned>(i)] * nv[static_cast<unsigned>(i)];
  }
  e.ki_h = kappa * e.dc / b0;
  e.gi = -(nv[last] + c_dot_n - kappa * nv[0]) / b0;
  e.kp = (g.k_p - e.c[0]) * e.dc / b0;
  if constexpr (Order == 2) e.kd = (g.k_d - e.c[1]) * e.dc / b0;
  return e;
}

/// A float (or double) exact PIDF's coefficient set, from
/// PidfExact<T, Order>::design(): what configure() and apply() install
/// (constexpr). Trivially copyable; not meant to be edited.
template <typename T, int Order>
struct PidfExactCoefficients {
  std::array<std::array<T, Order>, Order> af{};  ///< Af - I
  std::array<T, Order> bf_residual{};            ///< bf + (Af - I)[.][0]: 0 for order 1
  std::array<T, Order> gf{};
  T ki_h = T(0);
  T gi = T(0);
  T kp = T(0);
  T kd = T(0);
  T kr = T(0);
  T preset_i = T(0);  ///< c1 / b0
  T dc = T(1);        ///< DC gain of the observer's y estimate: yf = x1 / dc, yf' = x2 / dc
  T inv_dc = T(1);
  AntiWindup anti_windup = AntiWindup::kTracking;
  T feed_scale = T(1);        ///< kTracking: adrc_tracking_time_s / Tt, on the limits' correction of the feed
  T tracking_time_s = T(0);   ///< Tt as configured (0: the ADRC's own)
  T sample_period_s = T(0);
  TickLimits<T> limits{};
};

/// The exact discrete PID as a runtime controller (float or double), order 1
/// (PI, first-order filter) or 2 (PID, second-order filter with one zero);
/// same calling rules as Adrc. Its states are the PID's filtered measurement
/// (and its derivative) and integrator, not the observer's.
template <typename T, int Order>
class PidfExact : public internal::FloatController<PidfExact<T, Order>, T> {
  static_assert(Order == 1 || Order == 2, "order must be 1 or 2");
  using Base = internal::FloatController<PidfExact<T, Order>, T>;
  friend Base;
  static constexpr bool kChecksItsInputs = false;  // see internal::FloatController
  using Base::out_;

 public:
  static constexpr int kOrder = Order;
  using Coefficients = PidfExactCoefficients<T, Order>;

  /// Designs the coefficient set for sample period h and the limits, in
  /// double (constexpr). Status as configure() would return it.
  /// anti_windup: kTracking (the default) tracks like the ADRC, with its
  /// own time unless tracking_time (>= h) sets another; kClamping and
  /// kNone feed the unlimited command back instead (docs/controllers.md).
  [[nodiscard]] static constexpr Designed<Coefficients> design(const AdrcDesign& design, Seconds sample_period,
                                                               const OutputLimits<T>& limits = {},
                                                               AntiWindup anti_windup = AntiWindup::kTracking,
                                                               Seconds tracking_time = Seconds{0.0}) {
    const double sample_period_s = sample_period.value();
    const double tracking_time_s = tracking_time.value();
    Designed<Coefficients> out;
    out.status = validate_for_order(design, sample_period, Order);
    if (out.status != Status::kOk) return out;
    const Designed<TickLimits<T>> lim = design_tick_limits(limits, sample_period_s);
    out.status = lim.status;
    if (out.status != Status::kOk) return out;
    if (!(internal::is_finite(tracking_time_s) && tracking_time_s >= 0.0 &&
          (tracking_time_s == 0.0 || tracking_time_s >= sample_period_s))) {
      out.status = Status::kInvalidTrackingTime;
      return out;
    }
    const ExactDiscretePid<Order> e = exact_discrete_pid<Order>(design, sample_period_s);
    if (!fits(e, sample_period_s)) {
      out.status = Status::kCoefficientOverflow;
      return out;
    }
    auto& c = out.coefficients;
    for (unsigned i = 0; i < Order; ++i) {
      // bf y = -(Af - I)_i0 (yf - y) + (bf + (Af - I)_i0) y: the residual is 0 for order 1.
      c.bf_residual[i] = static_cast<T>(e.bf[i] + (e.af[i][0] - (i == 0 ? 1.0 : 0.0)));
      c.gf[i] = static_cast<T>(e.gf[i]);
      for (unsigned j = 0; j < Order; ++j) c.af[i][j] = static_cast<T>(e.af[i][j] - (i == j ? 1.0 : 0.0));
    }
    c.ki_h = static_cast<T>(e.ki_h);
    c.gi = static_cast<T>(e.gi);
    c.kp = static_cast<T>(e.kp);
    c.kd = static_cast<T>(e.kd);
    c.kr = static_cast<T>(e.kr);
    c.preset_i = static_cast<T>(e.c[0] / e.b0);
    c.dc = static_cast<T>(e.dc);
    c.inv_dc = static_cast<T>(1.0 / e.dc);
    c.anti_windup = anti_windup;
    const double feed_scale = tracking_time_s == 0.0 ? 1.0 : adrc_tracking_time_s(design) / tracking_time_s;
    if (!internal::is_finite(static_cast<double>(static_cast<T>(feed_scale)))) {
      out.status = Status::kCoefficientOverflow;  // a design far outside any practical range (wo about 0)
      return out;
    }
    c.feed_scale = static_cast<T>(feed_scale);
    c.tracking_time_s = static_cast<T>(tracking_time_s);
    c.sample_period_s = static_cast<T>(sample_period_s);
    c.limits = lim.coefficients;
    return out;
  }

  /// design() + configure(set). On an error nothing changes.
  [[nodiscard]] constexpr Status configure(const AdrcDesign& design, Seconds sample_period,
                                           const OutputLimits<T>& limits = {},
                                           AntiWindup anti_windup = AntiWindup::kTracking,
                                           Seconds tracking_time = Seconds{0.0}) {
    return configure(PidfExact::design(design, sample_period, limits, anti_windup, tracking_time));
  }

  /// Installs a coefficient set and resets the state. On an error (the set's
  /// status) nothing changes.
  [[nodiscard]] constexpr Status configure(const Designed<Coefficients>& set) {
    if (set.status != Status::kOk) return set.status;
    c_ = set.coefficients;
    this->reset_output(c_.limits, c_.sample_period_s);
    yf0_ = {};
    yf1_ = {};
    integral_ = {};
    v_ = T(0);
    r_last_ = T(0);
    return Status::kOk;
  }

  /// Installs a new coefficient set at run time without a jump of the
  /// command, in O(1) and without double arithmetic, as Adrc::apply() does
  /// in the observer's coordinates: the filter states, which are the
  /// estimate of y (and y') over the design's DC gain, are rescaled to the
  /// new one, the integrator absorbs the change of the command at the last
  /// reference and the current states (less u_ff), and the feed v follows.
  /// The set's limits and sample period replace the old ones; the mode is
  /// kept. On an error (the set's status) nothing changes.
  [[nodiscard]] constexpr Status apply(const Designed<Coefficients>& set) {
    if (set.status != Status::kOk) return set.status;
    const T law_old = c_.kr * r_last_ + feedback();
    const T kr_old = c_.kr;
    const T rescale = c_.dc / set.coefficients.dc;  // exactly 1 for the same DC gain
    c_ = set.coefficients;
    this->install_output(c_.limits, c_.sample_period_s);
    yf0_ = {yf0_.value * rescale, yf0_.error * rescale};
    yf1_ = {yf1_.value * rescale, yf1_.error * rescale};
    integral_ = internal::compensated_add(integral_, law_old - (c_.kr * r_last_ + feedback()));
    v_ += (c_.kr - kr_old) * r_last_;  // v = u_a - u_ff - feedback: the feedback moved by (kr_old - kr) r
    return Status::kOk;
  }

  /// Changes the design at run time, bumpless as apply(); the limits and the
  /// mode are kept. On an error nothing changes.
  [[nodiscard]] constexpr Status retune(const AdrcDesign& design, Seconds sample_period) {
    return apply(PidfExact::design(design, sample_period, this->limits(), c_.anti_windup,
                                   Seconds{static_cast<double>(c_.tracking_time_s)}));
  }

  /// The coefficient set in force.
  [[nodiscard]] constexpr Coefficients coefficients() const { return c_; }

 private:
  /// One tick after the input check (Base::step; see Adrc::step for the contract).
  template <bool kFeedForward>
  constexpr T step_impl(T r, T y, T u_ff) {
    const T saved_r_last = r_last_;  // what an overflow of T restores (below), with the filter and integrator
    r_last_ = r;
    if (this->manual()) {
      (void)this->manual_command();
      preset_from(y);
      this->track(y);
      return out_.u_applied;
    }
    // yfv += (Af - I) yfv + bf y + gf v, all from the previous values, with
    // (Af - I)_i0 yf + bf_i y formed as (Af - I)_i0 (yf - y) + residual_i y:
    // yf - y is exact from the compensated sum, so fast sample rates keep
    // their digits (docs/controllers.md, "Keeping the digits").
    const internal::Compensated<T> saved_yf0 = yf0_;
    const internal::Compensated<T> saved_yf1 = yf1_;
    const internal::Compensated<T> saved_integral = integral_;
    const bool saved_resuming = this->resuming();
    const T g = (yf0_.value - y) - yf0_.error;
    T d0 = c_.af[0][0] * g + c_.gf[0] * v_;
    if constexpr (Order == 2) {
      d0 += c_.af[0][1] * yf1_.value + c_.bf_residual[0] * y;
      yf1_ = internal::compensated_add(
          yf1_, ((c_.af[1][0] * g + c_.af[1][1] * yf1_.value) + c_.bf_residual[1] * y) + c_.gf[1] * v_);
    }
    yf0_ = internal::compensated_add(yf0_, d0);
    const internal::Compensated<T> before_di = integral_;
    const T di = c_.gi * v_ - c_.ki_h * yf0_.value;
    integral_ = internal::compensated_add(integral_, di);
    T fb = feedback();
    bool resumed = false;
    if (this->resuming()) {
      // The first automatic tick after manual mode (or a held command): the
      // integrator is preset so that the command continues from the applied
      // one, whatever r and y (u_ff included), as the ADRC's disturbance estimate.
      T target = out_.u_applied;
      if constexpr (kFeedForward) target -= u_ff;
      integral_ = {integral_.value + (target - (c_.kr * r + fb)), T(0)};
      fb = feedback();
      this->set_resuming(false);
      resumed = true;
    }
    T u = c_.kr * r + fb;
    if constexpr (kFeedForward) u += u_ff;
    if (!internal::finite_sample(u)) {
      // Finite inputs so large that T overflowed (y = 3e38): the state
      // before this tick back, the command held; the filter never restarts
      // from such a sample.
      yf0_ = saved_yf0;
      yf1_ = saved_yf1;
      integral_ = saved_integral;
      r_last_ = saved_r_last;
      this->set_resuming(saved_resuming);
      const T before = out_.u_applied;
      (void)this->hold();
      if (c_.anti_windup == AntiWindup::kTracking) v_ += c_.feed_scale * (out_.u_applied - before);
      return out_.u_applied;
    }
    const T u_a = this->limit_command(u);
    // v sees the applied command less u_ff, as the ADRC's observer does:
    // u_a - u_ff - fb, formed as kr r + (u_a - u) so that it is kr r to the
    // last bit while no limit acts (not a difference of two commands, which
    // would round at the command's magnitude).
    v_ = c_.kr * r;
    if (c_.anti_windup == AntiWindup::kTracking) {
      v_ += c_.feed_scale * (u_a - u);
    } else if (c_.anti_windup == AntiWindup::kClamping && !resumed &&
               ((u_a < u && di > T(0)) || (u_a > u && di < T(0)))) {
      integral_ = before_di;  // this tick's integration would push the command further into the limit
    }
    return u_a;
  }

 public:

  /// Bumpless preset: the next automatic tick's command is u (magnitude-
  /// limited, u_ff included) whatever its r and y, as on the return from
  /// manual mode. A NaN or infinite u raises fault() and changes nothing else.
  constexpr void preset(T u) { this->preset_command(u); }

  /// The command really applied last tick (external limit).
  constexpr void set_applied_command(T u_applied) {
    const T before = out_.u_applied;
    if (this->accept_applied(u_applied) && c_.anti_windup == AntiWindup::kTracking) {
      v_ += c_.feed_scale * (u_applied - before);
    }
  }
  [[nodiscard]] constexpr T filtered_measurement() const { return yf0_.value; }
  /// The filter's second state yf' (order 2; 0 for order 1).
  [[nodiscard]] constexpr T filtered_derivative() const {
    if constexpr (Order == 2) return yf1_.value;
    return T(0);
  }
  /// The reference of the last tick.
  [[nodiscard]] constexpr T last_reference() const { return r_last_; }
  [[nodiscard]] constexpr T integral() const { return integral_.value; }

 private:
  /// The ADRC's preset [y, (0), -b0 u] in PID coordinates.
  constexpr void preset_from(T y) {
    yf0_ = {y * c_.inv_dc, T(0)};
    yf1_ = {};
    integral_ = {out_.u_applied - c_.preset_i * y, T(0)};
    v_ = out_.u_applied - feedback();
  }

  /// Every coefficient finite in T and h not rounded to 0 (else the design
  /// is refused with kCoefficientOverflow).
  static constexpr bool fits(const ExactDiscretePid<Order>& e, double h) {
    const auto ok = [](double v) { return internal::finite_sample(static_cast<T>(v)); };
    bool all = ok(h) && static_cast<T>(h) > T(0) && ok(e.ki_h) && ok(e.gi) && ok(e.kp) && ok(e.kd) && ok(e.kr) &&
               ok(e.c[0] / e.b0) && ok(1.0 / e.dc);
    for (unsigned i = 0; i < Order; ++i) {
      all = all && ok(e.bf[i]) && ok(e.bf[i] + e.af[i][0] - (i == 0 ? 1.0 : 0.0)) && ok(e.gf[i]);
      for (unsigned j = 0; j < Order; ++j) all = all && ok(e.af[i][j] - (i == j ? 1.0 : 0.0));
    }
    return all;
  }

  /// -kp yf (- kd yf') + I: the command without the reference feedthrough.
  [[nodiscard]] constexpr T feedback() const {
    T fb = integral_.value - c_.kp * yf0_.value;
    if constexpr (Order == 2) fb -= c_.kd * yf1_.value;
    return fb;
  }

  internal::Compensated<T> yf0_{};  // yf, summed with compensation
  internal::Compensated<T> yf1_{};   // yf' (order 2), summed with compensation: its increments are
                                     // small against it at high sample rates (the accuracy map)
  internal::Compensated<T> integral_{};
  T v_ = T(0);  // u_a - (u - kr r) of the last tick
  T r_last_ = T(0);  // the reference of the last tick (bumpless apply)
  Coefficients c_{};
};

template <typename T>
using PidfExact1 = PidfExact<T, 1>;
template <typename T>
using PidfExact2 = PidfExact<T, 2>;
// The naming rule of docs/architecture.md: family, order, arithmetic.
using PidfExact1f = PidfExact<float, 1>;
using PidfExact2f = PidfExact<float, 2>;
using PidfExact1d = PidfExact<double, 1>;
using PidfExact2d = PidfExact<double, 2>;

}  // namespace adrc
