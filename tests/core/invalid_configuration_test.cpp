// The invalid-configuration table of docs/reliability.md, walked through every
// controller's configure(): float and double ADRC, PIDF (order 1 and 2, from
// an ADRC design and from raw gains) and exact PID, and the Q15 ADRC, PIDF
// and exact PID through design_q15_adrc / design_q15_pidf /
// design_q15_pidf_exact. Each row must be refused with its status
// by every controller it applies to, by configure() and, where they take the
// same input, by retune() and set_limits(); a refused call must leave the
// running controller unchanged, byte for byte. The row ids must be exactly
// those of the table in docs/reliability.md.
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "adrc/adrc.h"
#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc/tick_loop.hpp"
#include "plant.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::OutputLimits;
using adrc::PidfGains;
using adrc::PidfOptions;
using adrc::Q15Scaling;
using adrc::ReferencePath;
using adrc::Status;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Everything a configuration is made of; each row changes one thing of the
/// nominal one (the paper's designs, h = 1 ms, |u| <= 6, Y = 2, U = 8).
struct Config {
  AdrcDesign design;
  double h = 1e-3;
  OutputLimits<double> limits{-6.0, 6.0};
  bool raw_gains = false;  ///< PIDF from `gains` instead of `design`
  PidfGains gains;
  ReferencePath path = ReferencePath::kSetpointWeight;
  adrc::ReferencePathGains reference{};
  Q15Scaling scaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}};
  double tracking_time_s = 0.0;  ///< the PIDFs' anti-windup tracking time (0: the default)
};

Config nominal(int order) {
  Config c;
  c.design = order == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                        : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  c.gains = adrc::pidf_equivalent(c.design);
  return c;
}

// The controller families a row applies to.
enum Family : unsigned {
  kAdrcFloat = 1U << 0U,
  kAdrcDouble = 1U << 1U,
  kPidfFloat = 1U << 2U,
  kPidfDouble = 1U << 3U,
  kQ15Adrc = 1U << 4U,
  kQ15Pidf = 1U << 5U,
  kPidfExactFloat = 1U << 6U,
  kPidfExactDouble = 1U << 7U,
  kQ15PidfExact = 1U << 8U,
};
constexpr unsigned kFloatDouble =
    kAdrcFloat | kAdrcDouble | kPidfFloat | kPidfDouble | kPidfExactFloat | kPidfExactDouble;
constexpr unsigned kQ15All = kQ15Adrc | kQ15Pidf | kQ15PidfExact;
constexpr unsigned kAll = kFloatDouble | kQ15All;
constexpr unsigned kPidfs = kPidfFloat | kPidfDouble | kQ15Pidf;

/// What a row is about decides which calls besides configure() must refuse it.
enum class Kind { kDesign, kLimits, kGains, kScale, kMade, kRetune };

struct Row {
  const char* id;
  const char* what;
  Kind kind;
  unsigned families;
  Status expected;
  std::function<void(Config&, int order)> change;
  int only_order = 0;                   ///< 1 or 2: the row applies to that order only
  std::vector<std::pair<unsigned, Status>> per_family{};  ///< another status for some families
  bool retune_too = true;               ///< false where retune() does not take the changed input
};

void set_h_for(Config& c, double wc_h) {
  const double wc = (c.design.order == 1 ? 4.0 : 6.0) / c.design.settling_time_s;
  c.h = wc_h / wc;
}

const std::vector<Row>& table() {
  static const std::vector<Row> rows = {
      // The ADRC design (docs/theory.md): order, settling time, g, b0, h.
      {"D01", "order 0", Kind::kDesign, kAll, Status::kInvalidOrder, [](Config& c, int) { c.design.order = 0; }},
      {"D02", "order 3", Kind::kDesign, kAll, Status::kInvalidOrder, [](Config& c, int) { c.design.order = 3; }},
      {"D03", "the other order than the controller's", Kind::kDesign, kAll, Status::kOrderMismatch,
       [](Config& c, int n) { c.design.order = 3 - n; }},
      {"D04", "settling time 0", Kind::kDesign, kAll, Status::kInvalidSettlingTime,
       [](Config& c, int) { c.design.settling_time_s = 0.0; }},
      {"D05", "settling time < 0", Kind::kDesign, kAll, Status::kInvalidSettlingTime,
       [](Config& c, int) { c.design.settling_time_s = -1.0; }},
      {"D06", "settling time NaN", Kind::kDesign, kAll, Status::kInvalidSettlingTime,
       [](Config& c, int) { c.design.settling_time_s = kNaN; }},
      {"D07", "settling time +inf", Kind::kDesign, kAll, Status::kInvalidSettlingTime,
       [](Config& c, int) { c.design.settling_time_s = kInf; }},
      {"D08", "settling time so small that wc^2 overflows (1e-200 s)", Kind::kDesign, kAll,
       Status::kInvalidSettlingTime, [](Config& c, int) { c.design.settling_time_s = 1e-200; }},
      {"D09", "g 0", Kind::kDesign, kAll, Status::kInvalidObserverFactor,
       [](Config& c, int) { c.design.observer_factor = 0.0; }},
      {"D10", "g < 0", Kind::kDesign, kAll, Status::kInvalidObserverFactor,
       [](Config& c, int) { c.design.observer_factor = -10.0; }},
      {"D11", "g NaN", Kind::kDesign, kAll, Status::kInvalidObserverFactor,
       [](Config& c, int) { c.design.observer_factor = kNaN; }},
      {"D12", "g +inf", Kind::kDesign, kAll, Status::kInvalidObserverFactor,
       [](Config& c, int) { c.design.observer_factor = kInf; }},
      {"D13", "g so large that wo^3 overflows (1e120)", Kind::kDesign, kAll, Status::kInvalidObserverFactor,
       [](Config& c, int) { c.design.observer_factor = 1e120; }},
      {"D14", "b0 0", Kind::kDesign, kAll, Status::kInvalidB0, [](Config& c, int) { c.design.b0 = 0.0; }},
      {"D15", "b0 NaN", Kind::kDesign, kAll, Status::kInvalidB0, [](Config& c, int) { c.design.b0 = kNaN; }},
      {"D16", "b0 +inf", Kind::kDesign, kAll, Status::kInvalidB0, [](Config& c, int) { c.design.b0 = kInf; }},
      {"D17", "b0 -inf", Kind::kDesign, kAll, Status::kInvalidB0, [](Config& c, int) { c.design.b0 = -kInf; }},
      {"D18", "b0 so small that 1/b0 overflows (1e-310)", Kind::kDesign, kAll, Status::kInvalidB0,
       [](Config& c, int) { c.design.b0 = 1e-310; }},
      {"D19", "h 0", Kind::kDesign, kAll, Status::kInvalidSamplePeriod, [](Config& c, int) { c.h = 0.0; }},
      {"D20", "h < 0", Kind::kDesign, kAll, Status::kInvalidSamplePeriod, [](Config& c, int) { c.h = -1e-3; }},
      {"D21", "h NaN", Kind::kDesign, kAll, Status::kInvalidSamplePeriod, [](Config& c, int) { c.h = kNaN; }},
      {"D22", "h +inf", Kind::kDesign, kAll, Status::kInvalidSamplePeriod, [](Config& c, int) { c.h = kInf; }},
      {"D23", "h too large: wc h above 1 (order 1) or 0.75 (order 2), wo h below 10", Kind::kDesign, kAll,
       Status::kSamplePeriodTooLarge,
       [](Config& c, int n) {
         c.design.observer_factor = 1.0;
         set_h_for(c, n == 1 ? 1.2 : 0.8);
       }},
      {"D24", "h too large: wo h above 10, wc h within its bound", Kind::kDesign, kAll,
       Status::kSamplePeriodTooLarge,
       [](Config& c, int) {
         c.design.observer_factor = 100.0;
         set_h_for(c, 0.2);
       }},
      {"D25", "h within the old bound but without the margins (the paper's designs: order 1 at h = 0.25 s, order 2 at 0.5 s; the margin bounds are 0.063 s and 0.248 s)",
       Kind::kDesign, kAll, Status::kSamplePeriodTooLarge, [](Config& c, int n) { c.h = n == 1 ? 0.25 : 0.5; }},
      // The float controllers: a valid design whose coefficients float cannot hold.
      {"F01", "a coefficient beyond float's range (b0 = 1e-39: 1/b0 > 3.4e38)", Kind::kDesign,
       kAdrcFloat | kPidfFloat | kPidfExactFloat, Status::kCoefficientOverflow,
       [](Config& c, int) { c.design.b0 = 1e-39; }},
      {"F02", "h rounds to 0 in float (1e-50 s)", Kind::kDesign, kAdrcFloat | kPidfFloat | kPidfExactFloat,
       Status::kCoefficientOverflow, [](Config& c, int) { c.h = 1e-50; }},
      // Output limits (limits.hpp), for every controller and set_limits().
      {"L01", "u_min = u_max", Kind::kLimits, kAll, Status::kInvalidLimits,
       [](Config& c, int) { c.limits = {1.0, 1.0}; }},
      {"L02", "u_min > u_max", Kind::kLimits, kAll, Status::kInvalidLimits,
       [](Config& c, int) { c.limits = {2.0, -2.0}; }},
      {"L03", "u_min NaN", Kind::kLimits, kAll, Status::kInvalidLimits,
       [](Config& c, int) { c.limits.u_min = kNaN; }},
      {"L04", "u_max NaN", Kind::kLimits, kAll, Status::kInvalidLimits,
       [](Config& c, int) { c.limits.u_max = kNaN; }},
      {"L05", "u_min +inf", Kind::kLimits, kAll, Status::kInvalidLimits,
       [](Config& c, int) { c.limits = {kInf, kInf}; }},
      {"L06", "u_max -inf", Kind::kLimits, kAll, Status::kInvalidLimits,
       [](Config& c, int) { c.limits = {-kInf, -kInf}; }},
      {"L07", "rate limit 0", Kind::kLimits, kAll, Status::kInvalidRateLimit,
       [](Config& c, int) { c.limits.rate_per_s = 0.0; }},
      {"L08", "rate limit < 0", Kind::kLimits, kAll, Status::kInvalidRateLimit,
       [](Config& c, int) { c.limits.rate_per_s = -1.0; }},
      {"L09", "rate limit NaN", Kind::kLimits, kAll, Status::kInvalidRateLimit,
       [](Config& c, int) { c.limits.rate_per_s = kNaN; }},
      {"L10", "rate limit -inf", Kind::kLimits, kAll, Status::kInvalidRateLimit,
       [](Config& c, int) { c.limits.rate_per_s = -kInf; }},
      // Raw PIDF gains (pidf.hpp): the float/double PIDF and design_q15_pidf.
      {"G01", "kp < 0 with ki, kd >= 0", Kind::kGains, kPidfs, Status::kMixedGainSigns,
       [](Config& c, int) { c.gains.kp = -1.0; }},
      {"G02", "ki < 0 with kp, kd >= 0", Kind::kGains, kPidfs, Status::kMixedGainSigns,
       [](Config& c, int) { c.gains.ki = -1.0; }},
      {"G03", "kd < 0 with kp, ki >= 0 (order 2)", Kind::kGains, kPidfs, Status::kMixedGainSigns,
       [](Config& c, int) { c.gains.kd = -1.0; }, 2},
      {"G04", "b < 0", Kind::kGains, kPidfs, Status::kInvalidGain, [](Config& c, int) { c.gains.b = -0.5; }},
      {"G05", "kp NaN", Kind::kGains, kPidfs, Status::kInvalidGain, [](Config& c, int) { c.gains.kp = kNaN; }},
      {"G06", "ki +inf", Kind::kGains, kPidfs, Status::kInvalidGain, [](Config& c, int) { c.gains.ki = kInf; }},
      {"G07", "kd NaN", Kind::kGains, kPidfs, Status::kInvalidGain, [](Config& c, int) { c.gains.kd = kNaN; }},
      {"G08", "b +inf", Kind::kGains, kPidfs, Status::kInvalidGain, [](Config& c, int) { c.gains.b = kInf; }},
      {"G09", "Tf 0", Kind::kGains, kPidfs, Status::kInvalidFilter, [](Config& c, int) { c.gains.tf_s = 0.0; }},
      {"G10", "Tf < 0", Kind::kGains, kPidfs, Status::kInvalidFilter, [](Config& c, int) { c.gains.tf_s = -1.0; }},
      {"G11", "Tf NaN", Kind::kGains, kPidfs, Status::kInvalidFilter, [](Config& c, int) { c.gains.tf_s = kNaN; }},
      {"G12", "Tf +inf", Kind::kGains, kPidfs, Status::kInvalidFilter, [](Config& c, int) { c.gains.tf_s = kInf; }},
      {"G13", "damping d 0 (order 2)", Kind::kGains, kPidfs, Status::kInvalidFilter,
       [](Config& c, int) { c.gains.d = 0.0; }, 2},
      {"G14", "damping d NaN (order 2)", Kind::kGains, kPidfs, Status::kInvalidFilter,
       [](Config& c, int) { c.gains.d = kNaN; }, 2},
      {"G15", "Tf so small that 1/Tf^2 overflows (1e-200 s, order 2)", Kind::kGains, kPidfs, Status::kInvalidFilter,
       [](Config& c, int) { c.gains.tf_s = 1e-200; }, 2},
      {"G16", "h 0 with raw gains", Kind::kGains, kPidfs, Status::kInvalidSamplePeriod,
       [](Config& c, int) { c.h = 0.0; }},
      {"G17", "h NaN with raw gains", Kind::kGains, kPidfs, Status::kInvalidSamplePeriod,
       [](Config& c, int) { c.h = kNaN; }},
      {"G18", "exact reference path with order 2", Kind::kGains, kPidfFloat | kPidfDouble,
       Status::kExactReferenceNeedsOrder1,
       [](Config& c, int) { c.path = ReferencePath::kExact; }, 2, {}, false},
      {"G19", "exact reference path with a NaN reference gain", Kind::kGains, kPidfFloat | kPidfDouble,
       Status::kInvalidGain,
       [](Config& c, int) {
         c.path = ReferencePath::kExact;
         c.reference = {kNaN, 0.0};
       },
       1, {}, false},
      {"G21", "raw gains whose product kp b overflows double (1e200 * 1e200)", Kind::kGains, kPidfs,
       Status::kCoefficientOverflow,
       [](Config& c, int) {
         c.gains.kp = 1e200;
         c.gains.b = 1e200;
       },
       0, {{kQ15Pidf, Status::kQ15StateOverflow}}},
      {"G22", "anti-windup tracking time shorter than h (0.5 ms at h = 1 ms)", Kind::kDesign, kPidfs,
       Status::kInvalidTrackingTime, [](Config& c, int) { c.tracking_time_s = 0.5e-3; }, 0, {}, false},  // retune keeps the time in force
      {"G23", "anti-windup tracking time NaN", Kind::kGains, kPidfs, Status::kInvalidTrackingTime,
       [](Config& c, int) { c.tracking_time_s = std::numeric_limits<double>::quiet_NaN(); }, 0, {}, false},
      {"G24", "anti-windup tracking time negative", Kind::kGains, kPidfs, Status::kInvalidTrackingTime,
       [](Config& c, int) { c.tracking_time_s = -1.0; }, 0, {}, false},
      // Q15 scaling and formats (q15_design.hpp, docs/fixed-point.md).
      {"S01", "Y 0", Kind::kScale, kQ15All, Status::kInvalidScale,
       [](Config& c, int) { c.scaling.y_full_scale = 0.0; }},
      {"S02", "Y < 0", Kind::kScale, kQ15All, Status::kInvalidScale,
       [](Config& c, int) { c.scaling.y_full_scale = -2.0; }},
      {"S03", "Y NaN", Kind::kScale, kQ15All, Status::kInvalidScale,
       [](Config& c, int) { c.scaling.y_full_scale = kNaN; }},
      {"S04", "Y +inf", Kind::kScale, kQ15All, Status::kInvalidScale,
       [](Config& c, int) { c.scaling.y_full_scale = kInf; }},
      {"S05", "U 0", Kind::kScale, kQ15All, Status::kInvalidScale,
       [](Config& c, int) { c.scaling.u_full_scale = 0.0; }},
      {"S06", "U NaN", Kind::kScale, kQ15All, Status::kInvalidScale,
       [](Config& c, int) { c.scaling.u_full_scale = kNaN; }},
      {"S07", "a finite limit outside +-1 full scale (u_max = 1.5 U)", Kind::kScale, kQ15All,
       Status::kLimitBeyondFullScale, [](Config& c, int) { c.limits.u_max = 12.0; }},
      {"S08", "u_min and u_max the same Q15 value (0 and 1e-6 U)", Kind::kScale, kQ15All,
       Status::kInvalidLimits, [](Config& c, int) { c.limits = {0.0, 8e-6}; }},
      {"S09", "a rate limit below one unit of the command format per tick", Kind::kScale, kQ15All,
       Status::kRateLimitTooSmall, [](Config& c, int) { c.limits.rate_per_s = 1e-9; }},
      {"S10",
       "a coefficient >= 32767 (Y/U = 1e-9: b0 h U / Y = 1e6, also the exact PID's wide gf; PIDF: ki h Y / (2 U) "
       "underflows)",
       Kind::kScale, kQ15All, Status::kQ15CoefficientOverflow,
       [](Config& c, int) { c.scaling = {adrc::YFullScale{1e-5}, adrc::UFullScale{1e4}}; },
       0, {{kQ15Pidf, Status::kQ15CoefficientUnderflow}}},
      {"S11", "h = 1e-12 s, where gains underflow their format: the floor's status, the cause", Kind::kScale,
       kQ15All, Status::kQ15SampleRateTooHigh, [](Config& c, int) { c.h = 1e-12; }},
      {"S12", "a state that could overflow: a command format beyond 14 bits (Y/U = 1e3)",
       Kind::kScale, kQ15All, Status::kQ15StateOverflow,
       [](Config& c, int) {
         c.scaling = {adrc::YFullScale{1e3}, adrc::UFullScale{1.0}};
         c.limits = {};
       }},
      {"S13", "a finite limit whose ratio to U overflows (u_max = DBL_MAX, U = 0.5)", Kind::kScale, kQ15All,
       Status::kLimitBeyondFullScale,
       [](Config& c, int) {
         c.scaling.u_full_scale = 0.5;
         c.limits = {-kInf, std::numeric_limits<double>::max()};
       }},
      {"S14", "wo h below the Q15 floor of 1e-3 (order 1: h = 20 us, wo h = 8e-4; order 2: h = 60 us, 7.2e-4)",
       Kind::kScale, kQ15All, Status::kQ15SampleRateTooHigh,
       [](Config& c, int order) { c.h = order == 1 ? 2e-5 : 6e-5; }},
      {"S15", "raw PIDF gains with h / Tf below 2e-3 (h = 1e-5 s against Tf = 11.9 ms / 79 ms)", Kind::kGains,
       kQ15Pidf, Status::kQ15SampleRateTooHigh,
       [](Config& c, int) {
         c.raw_gains = true;
         c.h = 1e-5;
       }},
      // Q15 coefficient sets made by hand (not by the design functions).
      {"M01", "a gain shift above 32 (below the gains' format)", Kind::kMade, kQ15All,
       Status::kQ15CoefficientOverflow, nullptr},
      {"M02", "a mantissa of -32768", Kind::kMade, kQ15All, Status::kQ15CoefficientOverflow, nullptr},
      {"M03", "a command_exp outside 2 .. 14", Kind::kMade, kQ15All, Status::kQ15StateOverflow, nullptr},
      {"M04", "limits with u_min >= u_max", Kind::kMade, kQ15All, Status::kInvalidLimits, nullptr},
      {"M05", "a PIDF anti-windup mode outside AntiWindup (7)", Kind::kMade, kQ15Pidf, Status::kInvalidAntiWindup,
       nullptr},
      {"M06", "a gain of 1/4 or more (shift 16)", Kind::kMade, kQ15All, Status::kQ15CoefficientOverflow, nullptr},
      // Signs no design gives, on which the step's headroom relies.
      {"M07", "an ADRC observer gain l1 below 0", Kind::kMade, kQ15Adrc | kQ15PidfExact,
       Status::kQ15CoefficientOverflow, nullptr},
      {"M08", "an order-1 PIDF filter gain fb below 0", Kind::kMade, kQ15Pidf, Status::kQ15CoefficientOverflow,
       nullptr, 1},
      {"M09", "an order-2 PIDF filter gain a11m1 above 0", Kind::kMade, kQ15Pidf, Status::kQ15CoefficientOverflow,
       nullptr, 2},
      // Re-tuning a running controller (configure() takes these; retune() must not).
      {"R01", "raw-gain retune of a Pidf on the exact reference path", Kind::kRetune, kPidfFloat | kPidfDouble,
       Status::kReferenceGainsRequired, [](Config& c, int) { c.path = ReferencePath::kExact; }, 1},
  };
  return rows;
}

Status expected_for(const Row& row, Family f) {
  for (const auto& [family, status] : row.per_family) {
    if (family == f) return status;
  }
  return row.expected;
}

/// The object's bytes: a refused call must not change any of them.
template <typename C>
std::array<unsigned char, sizeof(C)> bytes_of(const C& c) {
  static_assert(std::is_trivially_copyable_v<C>);
  std::array<unsigned char, sizeof(C)> b{};
  std::memcpy(b.data(), &c, sizeof(C));
  return b;
}

template <typename T>
OutputLimits<T> limits_as(const OutputLimits<double>& l) {
  OutputLimits<T> out{static_cast<T>(l.u_min), static_cast<T>(l.u_max)};
  out.rate_per_s = static_cast<T>(l.rate_per_s);
  return out;
}

/// Runs a controller for 200 ticks on the paper's plant, so that its state is not the initial one.
template <typename Step>
void run_a_while(int order, Step&& step) {
  adrc::test::Plant p(order, 1.0, 1.0, 1.0, 1e-3);
  for (int k = 0; k < 200; ++k) p.advance(step(p.y()));
}

template <typename T, int N>
void check_adrc(const Row& row, const Config& cfg, Family f) {
  const Status want = expected_for(row, f);
  adrc::Adrc<T, N> c;
  ASSERT_EQ(c.configure(nominal(N).design, adrc::Seconds{1e-3}, limits_as<T>(nominal(N).limits)), Status::kOk);
  run_a_while(N, [&](double y) { return static_cast<double>(c.step(T(1), static_cast<T>(y))); });
  const auto before = bytes_of(c);
  EXPECT_EQ(c.configure(cfg.design, adrc::Seconds{cfg.h}, limits_as<T>(cfg.limits)), want) << "configure";
  EXPECT_EQ(bytes_of(c), before) << "configure changed a refused controller";
  if (row.kind == Kind::kDesign && row.retune_too) {
    EXPECT_EQ(c.retune(cfg.design, adrc::Seconds{cfg.h}), want) << "retune";
    EXPECT_EQ(bytes_of(c), before) << "retune changed the controller";
  }
  if (row.kind == Kind::kLimits) {
    EXPECT_EQ(c.set_limits(limits_as<T>(cfg.limits)), want) << "set_limits";
    EXPECT_EQ(bytes_of(c), before) << "set_limits changed the controller";
  }
}

template <typename T, int N>
void check_pidf(const Row& row, const Config& cfg, Family f) {
  const Status want = expected_for(row, f);
  adrc::Pidf<T, N> c;
  PidfOptions<T> nominal_options;
  nominal_options.limits = limits_as<T>(nominal(N).limits);
  ASSERT_EQ(c.configure(nominal(N).design, adrc::Seconds{1e-3}, nominal_options), Status::kOk);
  run_a_while(N, [&](double y) { return static_cast<double>(c.step(T(1), static_cast<T>(y))); });
  if (row.kind == Kind::kRetune) {  // running on the row's path, then re-tuned from raw gains
    PidfOptions<T> running = nominal_options;
    running.reference_path = cfg.path;
    ASSERT_EQ(c.configure(cfg.design, adrc::Seconds{cfg.h}, running), Status::kOk);
    run_a_while(N, [&](double y) { return static_cast<double>(c.step(T(1), static_cast<T>(y))); });
    const auto running_bytes = bytes_of(c);
    EXPECT_EQ(c.retune(cfg.gains, adrc::Seconds{cfg.h}), want) << "retune";
    EXPECT_EQ(bytes_of(c), running_bytes) << "retune changed the controller";
    return;
  }
  const auto before = bytes_of(c);
  PidfOptions<T> options;
  options.limits = limits_as<T>(cfg.limits);
  options.reference_path = cfg.path;
  options.reference_gains = cfg.reference;
  options.tracking_time_s = adrc::Seconds{cfg.tracking_time_s};
  const Status got = row.kind == Kind::kGains ? c.configure(cfg.gains, adrc::Seconds{cfg.h}, options)
                                              : c.configure(cfg.design, adrc::Seconds{cfg.h}, options);
  EXPECT_EQ(got, want) << "configure";
  EXPECT_EQ(bytes_of(c), before) << "configure changed a refused controller";
  if (row.kind == Kind::kGains && row.retune_too) {
    EXPECT_EQ(c.retune(cfg.gains, adrc::Seconds{cfg.h}), want) << "retune";
    EXPECT_EQ(bytes_of(c), before) << "retune changed the controller";
  }
  if (row.kind == Kind::kDesign && row.retune_too) {
    EXPECT_EQ(c.retune(cfg.design, adrc::Seconds{cfg.h}), want) << "retune from a design";
    EXPECT_EQ(bytes_of(c), before) << "retune changed the controller";
  }
  if (row.kind == Kind::kLimits) {
    EXPECT_EQ(c.set_limits(limits_as<T>(cfg.limits)), want) << "set_limits";
    EXPECT_EQ(bytes_of(c), before) << "set_limits changed the controller";
  }
}

template <typename T, int N>
void check_pidf_exact(const Row& row, const Config& cfg, Family f) {
  const Status want = expected_for(row, f);
  adrc::PidfExact<T, N> c;
  ASSERT_EQ(c.configure(nominal(N).design, adrc::Seconds{1e-3}, limits_as<T>(nominal(N).limits)), Status::kOk);
  run_a_while(N, [&](double y) { return static_cast<double>(c.step(T(1), static_cast<T>(y))); });
  const auto before = bytes_of(c);
  EXPECT_EQ(c.configure(cfg.design, adrc::Seconds{cfg.h}, limits_as<T>(cfg.limits)), want) << "configure";
  EXPECT_EQ(bytes_of(c), before) << "configure changed a refused controller";
  if (row.kind == Kind::kLimits) {
    EXPECT_EQ(c.set_limits(limits_as<T>(cfg.limits)), want) << "set_limits";
    EXPECT_EQ(bytes_of(c), before) << "set_limits changed the controller";
  }
}

template <typename C>
constexpr bool kIsAdrcCoefficients =
    std::is_same_v<C, adrc::Q15AdrcCoefficients<1>> || std::is_same_v<C, adrc::Q15AdrcCoefficients<2>>;
template <typename C>
constexpr bool kIsExactCoefficients =
    std::is_same_v<C, adrc::Q15PidfExactCoefficients<1>> || std::is_same_v<C, adrc::Q15PidfExactCoefficients<2>>;

/// A hand-made coefficient set breaking the rule of an M row (valid otherwise).
template <typename Coefficients>
adrc::Q15Design<Coefficients> made_design(const Row& row, Coefficients c) {
  const std::string id = row.id;
  adrc::Coefficient& k = [&c]() -> adrc::Coefficient& {
    if constexpr (kIsAdrcCoefficients<Coefficients>) {
      return c.kr;
    } else if constexpr (kIsExactCoefficients<Coefficients>) {
      return c.adrc.kr;
    } else {
      return c.kp;
    }
  }();
  if (id == "M01") k.shift = 33;
  if (id == "M02") k.mantissa = INT16_MIN;
  if (id == "M03") {
    c.command_exp = 15;
    if constexpr (kIsExactCoefficients<Coefficients>) c.adrc.command_exp = 15;
  }
  if (id == "M04") {
    c.limits.u_min = c.limits.u_max;
    if constexpr (kIsExactCoefficients<Coefficients>) c.adrc.limits = c.limits;
  }
  if (id == "M05") {
    if constexpr (std::is_same_v<Coefficients, adrc::Q15PidfCoefficients<1>> ||
                  std::is_same_v<Coefficients, adrc::Q15PidfCoefficients<2>>) {
      c.anti_windup = static_cast<adrc::AntiWindup>(7);
    }
  }
  if (id == "M06") k.shift = 16;
  if constexpr (kIsAdrcCoefficients<Coefficients>) {
    if (id == "M07") c.l1.mantissa = static_cast<std::int16_t>(-c.l1.mantissa);
  } else if constexpr (kIsExactCoefficients<Coefficients>) {
    if (id == "M07") c.adrc.l1.mantissa = static_cast<std::int16_t>(-c.adrc.l1.mantissa);
  } else {
    if (id == "M08") c.fb.mantissa = static_cast<std::int16_t>(-c.fb.mantissa);
    if constexpr (std::is_same_v<Coefficients, adrc::Q15PidfCoefficients<2>>) {
      if (id == "M09") c.a11m1.mantissa = static_cast<std::int16_t>(-c.a11m1.mantissa);
    }
  }
  return {Status::kOk, c};
}

template <int N>
void check_q15_adrc(const Row& row, const Config& cfg, Family f) {
  const Status want = expected_for(row, f);
  const auto start =
      adrc::design_q15_adrc<N>(nominal(N).design, adrc::Seconds{1e-3}, nominal(N).scaling, nominal(N).limits);
  adrc::Q15Adrc<N> c;
  ASSERT_EQ(c.configure(start), Status::kOk);
  const double ys = nominal(N).scaling.y_full_scale, us = nominal(N).scaling.u_full_scale;
  run_a_while(N, [&](double y) {
    return c.step(adrc::Q15::from_double(1.0 / ys), adrc::Q15::from_double(y / ys)).to_double() * us;
  });
  const auto before = bytes_of(c);
  const auto design = row.kind == Kind::kMade
                          ? made_design(row, start.coefficients)
                          : adrc::design_q15_adrc<N>(cfg.design, adrc::Seconds{cfg.h}, cfg.scaling, cfg.limits);
  if (row.kind != Kind::kMade) {
    EXPECT_EQ(design.status, want) << "design_q15_adrc";
  }
  EXPECT_EQ(c.configure(design), want) << "configure";
  EXPECT_EQ(bytes_of(c), before) << "configure changed a refused controller";
  EXPECT_EQ(c.retune(design), want) << "retune";
  EXPECT_EQ(bytes_of(c), before) << "retune changed the controller";
}

template <int N>
void check_q15_pidf(const Row& row, const Config& cfg, Family f) {
  const Status want = expected_for(row, f);
  const auto start =
      adrc::design_q15_pidf<N>(nominal(N).design, adrc::Seconds{1e-3}, nominal(N).scaling, nominal(N).limits);
  adrc::Q15Pidf<N> c;
  ASSERT_EQ(c.configure(start), Status::kOk);
  const double ys = nominal(N).scaling.y_full_scale, us = nominal(N).scaling.u_full_scale;
  run_a_while(N, [&](double y) {
    return c.step(adrc::Q15::from_double(1.0 / ys), adrc::Q15::from_double(y / ys)).to_double() * us;
  });
  const auto before = bytes_of(c);
  adrc::Q15Design<adrc::Q15PidfCoefficients<N>> design;
  if (row.kind == Kind::kMade) {
    design = made_design(row, start.coefficients);
  } else if (row.kind == Kind::kGains) {
    design = adrc::design_q15_pidf<N>(cfg.gains, adrc::Seconds{cfg.h}, cfg.scaling, cfg.limits,
                                      adrc::AntiWindup::kTracking, adrc::Seconds{cfg.tracking_time_s});
  } else {
    design = adrc::design_q15_pidf<N>(cfg.design, adrc::Seconds{cfg.h}, cfg.scaling, cfg.limits,
                                      adrc::AntiWindup::kTracking, adrc::Seconds{cfg.tracking_time_s});
  }
  if (row.kind != Kind::kMade) {
    EXPECT_EQ(design.status, want) << "design_q15_pidf";
  }
  EXPECT_EQ(c.configure(design), want) << "configure";
  EXPECT_EQ(bytes_of(c), before) << "configure changed a refused controller";
  EXPECT_EQ(c.retune(design), want) << "retune";
  EXPECT_EQ(bytes_of(c), before) << "retune changed the controller";
}

template <int N>
void check_q15_pidf_exact(const Row& row, const Config& cfg, Family f) {
  const Status want = expected_for(row, f);
  const auto start =
      adrc::design_q15_pidf_exact<N>(nominal(N).design, adrc::Seconds{1e-3}, nominal(N).scaling, nominal(N).limits);
  adrc::Q15PidfExact<N> c;
  ASSERT_EQ(c.configure(start), Status::kOk);
  const double ys = nominal(N).scaling.y_full_scale, us = nominal(N).scaling.u_full_scale;
  run_a_while(N, [&](double y) {
    return c.step(adrc::Q15::from_double(1.0 / ys), adrc::Q15::from_double(y / ys)).to_double() * us;
  });
  const auto before = bytes_of(c);
  const auto design = row.kind == Kind::kMade
                          ? made_design(row, start.coefficients)
                          : adrc::design_q15_pidf_exact<N>(cfg.design, adrc::Seconds{cfg.h}, cfg.scaling, cfg.limits);
  if (row.kind != Kind::kMade) {
    EXPECT_EQ(design.status, want) << "design_q15_pidf_exact";
  }
  EXPECT_EQ(c.configure(design), want) << "configure";
  EXPECT_EQ(bytes_of(c), before) << "configure changed a refused controller";
}

template <int N>
void walk(const Row& row) {
  if (row.only_order != 0 && row.only_order != N) return;
  Config cfg = nominal(N);
  if (row.kind == Kind::kGains) cfg.raw_gains = true;
  if (row.change) row.change(cfg, N);
  const unsigned f = row.families;
  if ((f & kAdrcFloat) != 0U && row.kind != Kind::kGains) check_adrc<float, N>(row, cfg, kAdrcFloat);
  if ((f & kAdrcDouble) != 0U && row.kind != Kind::kGains) check_adrc<double, N>(row, cfg, kAdrcDouble);
  if ((f & kPidfFloat) != 0U) check_pidf<float, N>(row, cfg, kPidfFloat);
  if ((f & kPidfDouble) != 0U) check_pidf<double, N>(row, cfg, kPidfDouble);
  if ((f & kQ15Adrc) != 0U && row.kind != Kind::kGains) check_q15_adrc<N>(row, cfg, kQ15Adrc);
  if ((f & kQ15Pidf) != 0U) check_q15_pidf<N>(row, cfg, kQ15Pidf);
  if (row.kind == Kind::kGains || row.kind == Kind::kRetune) return;  // the exact PIDs take an ADRC design only
  if ((f & kPidfExactFloat) != 0U) check_pidf_exact<float, N>(row, cfg, kPidfExactFloat);
  if ((f & kPidfExactDouble) != 0U) check_pidf_exact<double, N>(row, cfg, kPidfExactDouble);
  if ((f & kQ15PidfExact) != 0U) check_q15_pidf_exact<N>(row, cfg, kQ15PidfExact);
}

TEST(InvalidConfiguration, EveryRowIsRefusedByEveryControllerAndChangesNothing) {
  for (const Row& row : table()) {
    SCOPED_TRACE(std::string(row.id) + ": " + row.what);
    {
      SCOPED_TRACE("order 1");
      walk<1>(row);
    }
    {
      SCOPED_TRACE("order 2");
      walk<2>(row);
    }
  }
}

TEST(InvalidConfiguration, TheNominalConfigurationIsAccepted) {
  // So that every refusal above is caused by the row's change alone.
  for (int n : {1, 2}) {
    const Config c = nominal(n);
    EXPECT_EQ(adrc::validate(c.design, adrc::Seconds{c.h}), Status::kOk);
    EXPECT_EQ(adrc::validate(c.gains, n), Status::kOk);
    EXPECT_EQ(adrc::validate(c.limits), Status::kOk);
  }
  const auto q15_designs_pass = [](auto order) {
    constexpr int n = decltype(order)::value;
    const Config c = nominal(n);
    EXPECT_EQ(adrc::design_q15_adrc<n>(c.design, adrc::Seconds{1e-3}, c.scaling, c.limits).status, Status::kOk);
    EXPECT_EQ(adrc::design_q15_pidf<n>(c.gains, adrc::Seconds{1e-3}, c.scaling, c.limits).status, Status::kOk);
  };
  q15_designs_pass(std::integral_constant<int, 1>{});
  q15_designs_pass(std::integral_constant<int, 2>{});
}

// The T rows: tick-loop configurations (adrc::validate(TickLoopConfig)) and
// check_sample_period(). Nominal: 168 MHz counter, 1 kHz tick, h = 1 ms.
struct TickRow {
  const char* id;
  const char* what;
  adrc::TickLoopConfig config;
  std::uint32_t counter_hz;
  double h;
  Status expected;
  bool loop_refuses;  ///< validate(config) refuses it (not only check_sample_period)
};

constexpr std::uint32_t kCounterHz = 168'000'000;

const std::vector<TickRow>& tick_table() {
  static const std::vector<TickRow> rows = {
      {"T01", "tick period 0 counts (a tick rate of 0)", adrc::tick_loop_config(kCounterHz, 0), kCounterHz, 1e-3,
       Status::kInvalidTickPeriod, true},
      {"T02", "tick period 1 count", {1}, kCounterHz, 1e-3, Status::kInvalidTickPeriod, true},
      {"T03", "a tick rate above the counter's (period rounds to 0)", adrc::tick_loop_config(1000, 2000), 1000,
       1e-3, Status::kInvalidTickPeriod, true},
      {"T04", "counter mask 0", {168'000, 0}, kCounterHz, 1e-3, Status::kInvalidCounterMask, true},
      {"T05", "counter mask not 2^n - 1 (0x1FFF0)", {168'000, 0x1FFF0}, kCounterHz, 1e-3,
       Status::kInvalidCounterMask, true},
      {"T06", "tick period above half the counter's range (1000 counts, 10-bit counter)", {1000, 0x3FF},
       kCounterHz, 1e-3, Status::kTickPeriodTooLong, true},
      {"T07", "counter frequency 0 Hz", {168'000}, 0, 1e-3, Status::kInvalidCounterFrequency, false},
      {"T08", "h 0, NaN or infinite against the tick", {168'000}, kCounterHz, kNaN, Status::kInvalidSamplePeriod,
       false},
      {"T09", "tick period 2 ms, controllers designed for h = 1 ms", adrc::tick_loop_config(kCounterHz, 500),
       kCounterHz, 1e-3, Status::kTickPeriodMismatch, false},
      {"T10", "tick period rounded down (16 MHz / 3 kHz = 5333 counts) against h = 1/3000 s",
       adrc::tick_loop_config(16'000'000, 3000), 16'000'000, 1.0 / 3000.0, Status::kTickPeriodMismatch, false},
  };
  return rows;
}

struct TickParams {
  int setpoint = 0;
};
struct TickClock {
  std::uint32_t counts = 0;
  std::uint32_t now() const { return counts; }
};
struct TickApp {
  TickClock* clock = nullptr;
  int calls = 0;
  int measure() {
    ++calls;
    return 0;
  }
  int step(const TickParams& p, int y) {
    ++calls;
    clock->counts += 10;
    return p.setpoint - y;
  }
  void actuate(int) { ++calls; }
};

TEST(InvalidConfiguration, EveryTickRowIsRefusedAndALoopWithItNeverRuns) {
  for (const TickRow& row : tick_table()) {
    SCOPED_TRACE(std::string(row.id) + ": " + row.what);
    EXPECT_EQ(adrc::check_sample_period(row.config, row.counter_hz, adrc::Seconds{row.h}), row.expected);
    EXPECT_EQ(adrc::validate(row.config), row.loop_refuses ? row.expected : Status::kOk);
    TickClock clock;
    TickApp app;
    app.clock = &clock;
    adrc::TickLoop<TickParams, TickApp, TickClock> loop(app, clock, row.config, TickParams{});
    EXPECT_EQ(loop.status(), adrc::validate(row.config));
    for (std::uint32_t k = 0; k < 20; ++k) {
      clock.counts = k * 168'000U + (k % 3U) * 977U;  // on time, late, and a miss
      loop.on_tick(clock.counts);
    }
    EXPECT_EQ(app.calls, row.loop_refuses ? 0 : 60);
    EXPECT_EQ(loop.stats().ticks, row.loop_refuses ? 0U : 20U);
  }
  // T08 with the other non-finite and non-positive values of h.
  for (double h : {0.0, -1e-3, kInf, -kInf}) {
    EXPECT_EQ(adrc::check_sample_period(adrc::TickLoopConfig{168'000}, kCounterHz, adrc::Seconds{h}),
              Status::kInvalidSamplePeriod);
  }
}

TEST(InvalidConfiguration, TheNominalTickConfigurationIsAccepted) {
  static_assert(adrc::check_sample_period(adrc::tick_loop_config(kCounterHz, 1000), kCounterHz, adrc::Seconds{1e-3}) ==
                Status::kOk);
  static_assert(adrc::check_sample_period(adrc::tick_loop_config(16'000'000, 1000, 0x00FFFFFF), 16'000'000,
                                          adrc::Seconds{1e-3}) == Status::kOk);
  EXPECT_EQ(adrc::check_sample_period(adrc::tick_loop_config(kCounterHz, 1000), kCounterHz, adrc::Seconds{1e-3}),
            Status::kOk);
}

TEST(InvalidConfiguration, TheTableIsTheOneInDocsReliability) {
  std::ifstream doc(std::string(ADRC_GOLDEN_DIR) + "/../../docs/reliability.md");
  ASSERT_TRUE(doc.good()) << "docs/reliability.md not found";
  std::stringstream text;
  text << doc.rdbuf();
  const std::string s = text.str();
  // Table rows start with "| <letter><digit><digit> |" (no <regex>: GCC 12
  // warns inside it under the sanitizers' optimisation).
  std::set<std::string> in_doc;
  const std::string letters = "DFLGSMRT";
  for (std::size_t at = s.find("\n| "); at != std::string::npos; at = s.find("\n| ", at + 1)) {
    const std::string cell = s.substr(at + 3, 6);
    const auto digit = [&cell](std::size_t i) { return std::isdigit(static_cast<unsigned char>(cell[i])) != 0; };
    if (cell.size() == 6 && letters.find(cell[0]) != std::string::npos && digit(1) && digit(2) &&
        cell.compare(3, 3, " | ") == 0) {
      in_doc.insert(cell.substr(0, 3));
    }
  }
  std::set<std::string> in_test;
  for (const Row& row : table()) in_test.insert(row.id);
  for (const TickRow& row : tick_table()) in_test.insert(row.id);
  EXPECT_EQ(in_doc, in_test);
}


// ---- The C column: the same table through the C API ---------------------------
// Each D, F, L, G, S and M row through the C types it applies to (float
// ADRC and PIDF, the 8 Q15 types), by the design and init functions (and
// set_limits for the L rows) on a running controller: the status must be
// the one of the table's C API column, and nothing may change. The C rows
// (the C API's own refusals) are walked by c_api_fail_closed_test; here
// their ids must match.

/// The C API column of each row: the status for the C types, and another
/// for the Q15 PIDF types where the table names one; `reachable` false for
/// "not in the C API".
struct CColumn {
  bool reachable = false;
  int status = -1;
  int q15_pidf_status = -1;
};

int c_status_value(const std::string& name) {
#define ADRC_TEST_C_NAME(n) {#n, static_cast<int>(n)},
  static const std::vector<std::pair<std::string, int>> names = {
      ADRC_TEST_C_NAME(ADRC_STATUS_OK) ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_ORDER)
      ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_SETTLING_TIME) ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_OBSERVER_FACTOR)
      ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_B0) ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_SAMPLE_PERIOD)
      ADRC_TEST_C_NAME(ADRC_STATUS_SAMPLE_PERIOD_TOO_LARGE) ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_LIMITS)
      ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_RATE_LIMIT) ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_GAIN)
      ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_FILTER) ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_SCALE)
      ADRC_TEST_C_NAME(ADRC_STATUS_Q15_COEFFICIENT_UNDERFLOW) ADRC_TEST_C_NAME(ADRC_STATUS_Q15_COEFFICIENT_OVERFLOW)
      ADRC_TEST_C_NAME(ADRC_STATUS_Q15_STATE_OVERFLOW) ADRC_TEST_C_NAME(ADRC_STATUS_COEFFICIENT_OVERFLOW)
      ADRC_TEST_C_NAME(ADRC_STATUS_ORDER_MISMATCH) ADRC_TEST_C_NAME(ADRC_STATUS_MIXED_GAIN_SIGNS)
      ADRC_TEST_C_NAME(ADRC_STATUS_LIMIT_BEYOND_FULL_SCALE) ADRC_TEST_C_NAME(ADRC_STATUS_RATE_LIMIT_TOO_SMALL)
      ADRC_TEST_C_NAME(ADRC_STATUS_Q15_SAMPLE_RATE_TOO_HIGH) ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_TRACKING_TIME)
      ADRC_TEST_C_NAME(ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION) ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_ANTI_WINDUP)
      ADRC_TEST_C_NAME(ADRC_STATUS_INVALID_DELAY_COMPENSATION)
      ADRC_TEST_C_NAME(ADRC_STATUS_NOT_A_SET) ADRC_TEST_C_NAME(ADRC_STATUS_NULL_POINTER)
      ADRC_TEST_C_NAME(ADRC_STATUS_SET_VERSION_MISMATCH)};
#undef ADRC_TEST_C_NAME
  for (const auto& [n, v] : names) {
    if (n == name) return v;
  }
  return -1;
}

/// The table's rows as id -> C API column (the fifth cell).
std::vector<std::pair<std::string, CColumn>> c_columns_in_doc() {
  std::ifstream doc(std::string(ADRC_GOLDEN_DIR) + "/../../docs/reliability.md");
  std::stringstream text;
  text << doc.rdbuf();
  std::vector<std::pair<std::string, CColumn>> out;
  std::string line;
  while (std::getline(text, line)) {
    if (line.size() < 8 || line.compare(0, 2, "| ") != 0 || line.compare(5, 3, " | ") != 0) continue;
    const std::string id = line.substr(2, 3);
    if (std::string("DFLGSMRTC").find(id[0]) == std::string::npos || !std::isdigit(static_cast<unsigned char>(id[1])))
      continue;
    std::vector<std::string> cells;
    for (std::size_t at = 1; at < line.size();) {
      const std::size_t next = line.find(" | ", at);
      cells.push_back(line.substr(at, next == std::string::npos ? std::string::npos : next - at));
      if (next == std::string::npos) break;
      at = next + 3;
    }
    CColumn c;
    const std::string cell = cells.size() >= 5 ? cells[4] : "";
    const auto status_at = [&cell](std::size_t from) {
      const std::size_t a = cell.find("`ADRC_STATUS_", from);
      if (a == std::string::npos) return std::make_pair(-1, a);
      const std::size_t b = cell.find('`', a + 1);
      return std::make_pair(c_status_value(cell.substr(a + 1, b - a - 1)), b);
    };
    const auto [first, end] = status_at(0);
    c.reachable = first >= 0;
    c.status = first;
    c.q15_pidf_status = first;
    const std::size_t pidf = cell.find("Q15 PIDF: ");
    if (pidf != std::string::npos) c.q15_pidf_status = status_at(pidf).first;
    if (!c.reachable) {
      EXPECT_NE(cell.find("not in the C API"), std::string::npos) << id << ": C API cell \"" << cell << "\"";
    }
    out.emplace_back(id, c);
  }
  return out;
}

template <typename C>
std::array<unsigned char, sizeof(C)> c_bytes(const C& c) {
  std::array<unsigned char, sizeof(C)> b{};
  std::memcpy(b.data(), &c, sizeof(C));
  return b;
}
adrc_design c_design(const AdrcDesign& d) {
  return {d.order, d.settling_time_s, d.observer_factor, d.b0};
}
adrc_pidf_gains c_gains(const PidfGains& g) { return {g.kp, g.ki, g.kd, g.tf_s, g.d, g.b}; }
adrc_limits_f c_limits_f(const OutputLimits<double>& l) {
  return {static_cast<float>(l.u_min), static_cast<float>(l.u_max), static_cast<float>(l.rate_per_s)};
}
adrc_limits_d c_limits_d(const OutputLimits<double>& l) { return {l.u_min, l.u_max, l.rate_per_s}; }
adrc_q15_scaling c_scaling(const Q15Scaling& s) { return {s.y_full_scale, s.u_full_scale}; }

// The C functions of one type, by name (float ADRC, float PIDF, Q15 ADRC, Q15 PIDF).
#define ADRC_TEST_C_FLOAT_ADRC(Name, X)                                                              \
  struct Name {                                                                                      \
    using Ctrl = X;                                                                                  \
    using Set = X##_set;                                                                             \
    static constexpr Family kFamily = kAdrcFloat;                                                    \
    static constexpr bool kExtended = false;                                                         \
    static constexpr const char* kName = #X;                                                         \
    static adrc_status design(Set* s, const Config& c) {                                             \
      const adrc_design d = c_design(c.design);                                                      \
      const adrc_limits_f l = c_limits_f(c.limits);                                                  \
      return X##_design(s, &d, c.h, &l);                                                             \
    }                                                                                                \
    static adrc_status init(Ctrl* k, const Config& c) {                                              \
      const adrc_design d = c_design(c.design);                                                      \
      const adrc_limits_f l = c_limits_f(c.limits);                                                  \
      return X##_init(k, &d, c.h, &l);                                                               \
    }                                                                                                \
    static adrc_status set_limits(Ctrl* k, const Config& c) {                                        \
      const adrc_limits_f l = c_limits_f(c.limits);                                                  \
      return X##_set_limits(k, &l);                                                                  \
    }                                                                                                \
    static float step(Ctrl* k, double r, double y) {                                                 \
      return X##_step(k, static_cast<float>(r), static_cast<float>(y));                              \
    }                                                                                                \
  };
#define ADRC_TEST_C_FLOAT_PIDF(Name, X)                                                              \
  struct Name {                                                                                      \
    using Ctrl = X;                                                                                  \
    using Set = X##_set;                                                                             \
    static constexpr Family kFamily = kPidfFloat;                                                    \
    static constexpr bool kExtended = false;                                                         \
    static constexpr const char* kName = #X;                                                         \
    static adrc_pidf_options_f options(const Config& c) {                                            \
      adrc_pidf_options_f o = adrc_pidf_options_default();                                           \
      o.limits = c_limits_f(c.limits);                                                               \
      o.tracking_time_s = c.tracking_time_s;                                                         \
      return o;                                                                                      \
    }                                                                                                \
    static adrc_status design(Set* s, const Config& c) {                                             \
      const adrc_pidf_options_f o = options(c);                                                      \
      const adrc_design d = c_design(c.design);                                                      \
      const adrc_pidf_gains g = c_gains(c.gains);                                                    \
      return c.raw_gains ? X##_design_gains(s, &g, c.h, &o) : X##_design(s, &d, c.h, &o);            \
    }                                                                                                \
    static adrc_status init(Ctrl* k, const Config& c) {                                              \
      const adrc_pidf_options_f o = options(c);                                                      \
      const adrc_design d = c_design(c.design);                                                      \
      const adrc_pidf_gains g = c_gains(c.gains);                                                    \
      return c.raw_gains ? X##_init_gains(k, &g, c.h, &o) : X##_init(k, &d, c.h, &o);                \
    }                                                                                                \
    static adrc_status set_limits(Ctrl* k, const Config& c) {                                        \
      const adrc_limits_f l = c_limits_f(c.limits);                                                  \
      return X##_set_limits(k, &l);                                                                  \
    }                                                                                                \
    static float step(Ctrl* k, double r, double y) {                                                 \
      return X##_step(k, static_cast<float>(r), static_cast<float>(y));                              \
    }                                                                                                \
  };
#define ADRC_TEST_C_Q15_STEP(X)                                                                      \
  static int16_t step(Ctrl* k, double r, double y) {                                                 \
    return X##_step(k, adrc::Q15::from_double(r / 2.0).raw(), adrc::Q15::from_double(y / 2.0).raw()); \
  }                                                                                                  \
  static adrc_status init_from_set(Ctrl* k, const Set* s) { return X##_init_from_set(k, s); }        \
  static adrc_status apply(Ctrl* k, const Set* s) { return X##_apply(k, s); }
#define ADRC_TEST_C_Q15_ADRC(Name, X, N, Cpp) /* N: 1, 2; 3, 4 for the extended types */                                                        \
  struct Name {                                                                                      \
    static constexpr bool kExtended = N > 2;                                                         \
    static constexpr const char* kName = #X;                                                         \
    using Ctrl = X;                                                                                  \
    using Set = X##_set;                                                                             \
    using CppController = Cpp;                                                                       \
    static constexpr Family kFamily = kQ15Adrc;                                                      \
    static adrc_status design(Set* s, const Config& c) {                                             \
      const adrc_design d = c_design(c.design);                                                      \
      const adrc_limits_d l = c_limits_d(c.limits);                                                  \
      const adrc_q15_scaling q = c_scaling(c.scaling);                                               \
      return X##_design(s, &d, c.h, &q, &l);                                                         \
    }                                                                                                \
    static adrc_status init(Ctrl* k, const Config& c) {                                              \
      const adrc_design d = c_design(c.design);                                                      \
      const adrc_limits_d l = c_limits_d(c.limits);                                                  \
      const adrc_q15_scaling q = c_scaling(c.scaling);                                               \
      return X##_init(k, &d, c.h, &q, &l);                                                           \
    }                                                                                                \
    ADRC_TEST_C_Q15_STEP(X)                                                                          \
  };
#define ADRC_TEST_C_Q15_PIDF(Name, X, N, Cpp)                                                        \
  struct Name {                                                                                      \
    static constexpr bool kExtended = N > 2;                                                         \
    static constexpr const char* kName = #X;                                                         \
    using Ctrl = X;                                                                                  \
    using Set = X##_set;                                                                             \
    using CppController = Cpp;                                                                       \
    static constexpr Family kFamily = kQ15Pidf;                                                      \
    static adrc_status design(Set* s, const Config& c) {                                             \
      const adrc_design d = c_design(c.design);                                                      \
      const adrc_pidf_gains g = c_gains(c.gains);                                                    \
      const adrc_limits_d l = c_limits_d(c.limits);                                                  \
      const adrc_q15_scaling q = c_scaling(c.scaling);                                               \
      return c.raw_gains                                                                             \
                 ? X##_design_gains_tracking(s, &g, c.h, &q, &l, ADRC_ANTI_WINDUP_TRACKING, c.tracking_time_s) \
                 : X##_design_tracking(s, &d, c.h, &q, &l, ADRC_ANTI_WINDUP_TRACKING, c.tracking_time_s);      \
    }                                                                                                \
    static adrc_status init(Ctrl* k, const Config& c) {                                              \
      Set s;                                                                                         \
      const adrc_status st = design(&s, c);                                                          \
      return st != ADRC_STATUS_OK ? st : X##_init_from_set(k, &s);                                   \
    }                                                                                                \
    ADRC_TEST_C_Q15_STEP(X)                                                                          \
  };
ADRC_TEST_C_FLOAT_ADRC(CAdrc1f, adrc_adrc1f)
ADRC_TEST_C_FLOAT_ADRC(CAdrc2f, adrc_adrc2f)
ADRC_TEST_C_FLOAT_PIDF(CPidf1f, adrc_pidf1f)
ADRC_TEST_C_FLOAT_PIDF(CPidf2f, adrc_pidf2f)
ADRC_TEST_C_Q15_ADRC(CQ15Adrc1, adrc_q15adrc1, 1, adrc::Q15Adrc<1>)
ADRC_TEST_C_Q15_ADRC(CQ15Adrc2, adrc_q15adrc2, 2, adrc::Q15Adrc<2>)
ADRC_TEST_C_Q15_ADRC(CQ15Adrc1x, adrc_q15adrc1x, 3, adrc::Q15Adrc<1>)
ADRC_TEST_C_Q15_ADRC(CQ15Adrc2x, adrc_q15adrc2x, 4, adrc::Q15Adrc<2>)
ADRC_TEST_C_Q15_PIDF(CQ15Pidf1, adrc_q15pidf1, 1, adrc::Q15Pidf<1>)
ADRC_TEST_C_Q15_PIDF(CQ15Pidf2, adrc_q15pidf2, 2, adrc::Q15Pidf<2>)
ADRC_TEST_C_Q15_PIDF(CQ15Pidf1x, adrc_q15pidf1x, 3, adrc::Q15Pidf<1>)
ADRC_TEST_C_Q15_PIDF(CQ15Pidf2x, adrc_q15pidf2x, 4, adrc::Q15Pidf<2>)

/// A C set made from a C++ set's bytes, with the C API's marker (a set kept
/// as bytes and edited after its design: the M rows).
template <typename CSet, typename Designed>
CSet c_set_from(const Designed& d) {
  static_assert(sizeof(CSet) >= sizeof(Designed));
  CSet out;
  std::memset(&out, 0, sizeof out);
  std::memcpy(&out, &d, sizeof d);
  const std::array<unsigned char, 3> marker = {0xAD, 0x5C, ADRC_SET_LAYOUT_VERSION};
  std::memcpy(reinterpret_cast<unsigned char*>(&out) + 1, marker.data(), marker.size());  // NOLINT
  return out;
}

template <typename T, int N>
void c_walk_one(const Row& row, const Config& cfg, const CColumn& col) {
  const int want = T::kFamily == kQ15Pidf ? col.q15_pidf_status : col.status;
  typename T::Ctrl c;
  typename T::Set set;
  ASSERT_EQ(T::init(&c, nominal(N)), ADRC_STATUS_OK);
  ASSERT_EQ(T::design(&set, nominal(N)), ADRC_STATUS_OK);
  run_a_while(N, [&](double y) { return static_cast<double>(T::step(&c, 1.0, y)); });
  const auto before = c_bytes(c);
  const auto set_before = c_bytes(set);
  SCOPED_TRACE(T::kName);
  if (row.kind == Kind::kMade) {
    // The C++ table's M rows are of the standard precision (the extended
    // formats take other shifts and exponents).
    if constexpr ((T::kFamily == kQ15Adrc || T::kFamily == kQ15Pidf) && !T::kExtended) {
      using Cpp = typename T::CppController;
      const auto start = Cpp::design(nominal(N).design, adrc::Seconds{1e-3}, nominal(N).scaling, nominal(N).limits);
      const auto made = c_set_from<typename T::Set>(made_design(row, start.coefficients));
      EXPECT_EQ(static_cast<int>(T::init_from_set(&c, &made)), want) << "init_from_set";
      EXPECT_EQ(c_bytes(c), before) << "init_from_set changed a refused controller";
      EXPECT_EQ(static_cast<int>(T::apply(&c, &made)), want) << "apply";
      EXPECT_EQ(c_bytes(c), before) << "apply changed a refused controller";
    }
    return;
  }
  EXPECT_EQ(static_cast<int>(T::design(&set, cfg)), want) << "design";
  EXPECT_EQ(c_bytes(set), set_before) << "a refused design wrote its set";
  EXPECT_EQ(static_cast<int>(T::init(&c, cfg)), want) << "init";
  EXPECT_EQ(c_bytes(c), before) << "a refused init changed the running controller";
  if constexpr (T::kFamily == kAdrcFloat || T::kFamily == kPidfFloat) {
    if (row.kind == Kind::kLimits) {
      EXPECT_EQ(static_cast<int>(T::set_limits(&c, cfg)), want) << "set_limits";
      EXPECT_EQ(c_bytes(c), before) << "set_limits changed the controller";
    }
  }
}

template <int N>
void c_walk(const Row& row, const CColumn& col) {
  if (row.only_order != 0 && row.only_order != N) return;
  Config cfg = nominal(N);
  if (row.kind == Kind::kGains) cfg.raw_gains = true;
  if (row.change) row.change(cfg, N);
  const unsigned f = row.families;
  const bool gains = row.kind == Kind::kGains;
  if ((f & kAdrcFloat) != 0U && !gains) c_walk_one<std::conditional_t<N == 1, CAdrc1f, CAdrc2f>, N>(row, cfg, col);
  if ((f & kPidfFloat) != 0U) c_walk_one<std::conditional_t<N == 1, CPidf1f, CPidf2f>, N>(row, cfg, col);
  if ((f & kQ15Adrc) != 0U && !gains) {
    c_walk_one<std::conditional_t<N == 1, CQ15Adrc1, CQ15Adrc2>, N>(row, cfg, col);
    c_walk_one<std::conditional_t<N == 1, CQ15Adrc1x, CQ15Adrc2x>, N>(row, cfg, col);
  }
  if ((f & kQ15Pidf) != 0U) {
    c_walk_one<std::conditional_t<N == 1, CQ15Pidf1, CQ15Pidf2>, N>(row, cfg, col);
    c_walk_one<std::conditional_t<N == 1, CQ15Pidf1x, CQ15Pidf2x>, N>(row, cfg, col);
  }
}

TEST(InvalidConfiguration, EveryRowReachableFromCIsRefusedThereWithTheCColumnsStatus) {
  const auto columns = c_columns_in_doc();
  std::set<std::string> c_rows_in_doc;
  int walked = 0;
  for (const auto& [id, col] : columns) {
    if (id[0] == 'C') {
      c_rows_in_doc.insert(id);
      EXPECT_TRUE(col.reachable) << id;
      continue;
    }
    const Row* row = nullptr;
    for (const Row& r : table()) {
      if (id == r.id) row = &r;
    }
    if (row == nullptr) continue;  // the T rows: the tick loop (TheTableIsTheOneInDocsReliability checks the ids)
    SCOPED_TRACE(std::string(row->id) + ": " + row->what);
    const bool exact_path_only = row->families == (kPidfFloat | kPidfDouble) && (row->kind == Kind::kRetune ||
                                                                                 std::string(row->id) == "G18" ||
                                                                                 std::string(row->id) == "G19");
    EXPECT_EQ(col.reachable, !exact_path_only) << "the C API column";
    if (!col.reachable) continue;
    c_walk<1>(*row, col);
    c_walk<2>(*row, col);
    ++walked;
  }
  EXPECT_GT(walked, 70);
  // The C API's own rows (walked by c_api_fail_closed_test).
  EXPECT_EQ(c_rows_in_doc, (std::set<std::string>{"C01", "C02", "C03", "C04", "C05"}));
}

}  // namespace
