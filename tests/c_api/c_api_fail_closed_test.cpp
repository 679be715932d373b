// c_api_fail_closed_test: every status-returning function of the C API, for
// each of the 12 C controller types, refuses what it must with its own
// status and changes nothing when it refuses: the controller and the set
// are compared byte for byte with memcpy copies taken before the call, and
// the controller then steps exactly as its copy does. Over random designs
// (orders 1 and 2, b0 of both signs, h from 1 us to 10 ms, limits off,
// loose and tight). One traits struct per C type, stamped by a macro; one
// typed test suite runs them all.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "adrc/adrc.h"
#include "../core/typed_test_names.hpp"

namespace {

enum class Family { kFloatAdrc, kFloatPidf, kQ15Adrc, kQ15Pidf };

constexpr adrc_q15_scaling kScaling = {2.0, 10.0};  // y: 2 units, u: 10 units full scale

// The functions every type has, by name.
#define ADRC_TEST_COMMON(X, kOrderValue, kExtendedValue)                  \
  using Ctrl = X;                                                         \
  using Set = X##_set;                                                    \
  static constexpr int kOrder = kOrderValue;                              \
  static constexpr bool kExtended = kExtendedValue;                       \
  static constexpr const char* kName = #X;                                \
  static adrc_status init_from_set(Ctrl* c, const Set* s) { return X##_init_from_set(c, s); } \
  static adrc_status apply(Ctrl* c, const Set* s) { return X##_apply(c, s); } \
  static void set_manual(Ctrl* c, Value u) { X##_set_manual(c, u); }      \
  static void set_automatic(Ctrl* c) { X##_set_automatic(c); }           \
  static Value step(Ctrl* c, Value r, Value y) { return X##_step(c, r, y); } \
  static bool limited(const Ctrl* c) { return X##_limited(c); }

// Float: Limits is adrc_limits_f; the PIDF's options are made from it.
#define ADRC_TEST_FLOAT_ADRC(Name, X, order)                                                                    \
  struct Name {                                                                                                 \
    using Value = float;                                                                                        \
    using Limits = adrc_limits_f;                                                                               \
    static constexpr Family kFamily = Family::kFloatAdrc;                                                       \
    ADRC_TEST_COMMON(X, order, false)                                                                           \
    static adrc_status design(Set* s, const adrc_design* d, double h, const Limits* l, int) {                  \
      return X##_design(s, d, h, l);                                                                            \
    }                                                                                                           \
    static adrc_status init(Ctrl* c, const adrc_design* d, double h, const Limits* l, int) {                   \
      return X##_init(c, d, h, l);                                                                              \
    }                                                                                                           \
    static adrc_status set_limits(Ctrl* c, const Limits* l) { return X##_set_limits(c, l); }                   \
  };
#define ADRC_TEST_FLOAT_PIDF(Name, X, order)                                                                    \
  struct Name {                                                                                                 \
    using Value = float;                                                                                        \
    using Limits = adrc_limits_f;                                                                               \
    static constexpr Family kFamily = Family::kFloatPidf;                                                       \
    ADRC_TEST_COMMON(X, order, false)                                                                           \
    static adrc_pidf_options_f options(const Limits& l, int aw) {                                               \
      adrc_pidf_options_f o = adrc_pidf_options_default();                                                      \
      o.limits = l;                                                                                             \
      o.anti_windup = static_cast<adrc_anti_windup>(aw);                                                        \
      return o;                                                                                                 \
    }                                                                                                           \
    static adrc_status design(Set* s, const adrc_design* d, double h, const Limits* l, int aw) {               \
      if (l == nullptr) return X##_design(s, d, h, nullptr);                                                    \
      const adrc_pidf_options_f o = options(*l, aw);                                                            \
      return X##_design(s, d, h, &o);                                                                           \
    }                                                                                                           \
    static adrc_status init(Ctrl* c, const adrc_design* d, double h, const Limits* l, int aw) {                \
      if (l == nullptr) return X##_init(c, d, h, nullptr);                                                      \
      const adrc_pidf_options_f o = options(*l, aw);                                                            \
      return X##_init(c, d, h, &o);                                                                             \
    }                                                                                                           \
    static adrc_status design_gains(Set* s, const adrc_pidf_gains* g, double h, const Limits* l, int aw) {     \
      const adrc_pidf_options_f o = options(*l, aw);                                                            \
      return X##_design_gains(s, g, h, &o);                                                                     \
    }                                                                                                           \
    static adrc_status init_gains(Ctrl* c, const adrc_pidf_gains* g, double h, const Limits* l, int aw) {      \
      const adrc_pidf_options_f o = options(*l, aw);                                                            \
      return X##_init_gains(c, g, h, &o);                                                                       \
    }                                                                                                           \
    static adrc_status set_limits(Ctrl* c, const Limits* l) { return X##_set_limits(c, l); }                   \
  };
// Q15: Limits is adrc_limits_d (engineering units), designed for set_limits.
#define ADRC_TEST_Q15_COMMON(X, Std)                                                                            \
  static adrc_status set_limits(Ctrl* c, const Limits* l) {                                                     \
    if (l == nullptr) return X##_set_limits(c, nullptr);                                                        \
    adrc_q15_limits q;                                                                                          \
    std::memset(&q, 0, sizeof q);                                                                               \
    const adrc_status st = adrc_q15_limits_design(&q, l, &kScaling, h_in_force);                               \
    if (st != ADRC_STATUS_OK) return st;                                                                        \
    return X##_set_limits(c, &q);                                                                               \
  }                                                                                                             \
  static adrc_status set_limits_q15(Ctrl* c, int16_t lo, int16_t hi, uint16_t step) {                          \
    return X##_set_limits_q15(c, lo, hi, step);                                                                 \
  }                                                                                                             \
  static adrc_status set_limits_raw(Ctrl* c, const adrc_q15_limits* q) { return X##_set_limits(c, q); }        \
  static bool set_extended(const Set* s) { return Std##_set_extended(s); }                                     \
  static inline double h_in_force = 1e-3;
#define ADRC_TEST_Q15_ADRC(Name, X, Std, order, extended)                                                       \
  struct Name {                                                                                                 \
    using Value = int16_t;                                                                                      \
    using Limits = adrc_limits_d;                                                                               \
    static constexpr Family kFamily = Family::kQ15Adrc;                                                         \
    ADRC_TEST_COMMON(X, order, extended)                                                                        \
    ADRC_TEST_Q15_COMMON(X, Std)                                                                                \
    static adrc_status design(Set* s, const adrc_design* d, double h, const Limits* l, int) {                  \
      return X##_design(s, d, h, &kScaling, l);                                                                 \
    }                                                                                                           \
    static adrc_status init(Ctrl* c, const adrc_design* d, double h, const Limits* l, int) {                   \
      return X##_init(c, d, h, &kScaling, l);                                                                   \
    }                                                                                                           \
  };
#define ADRC_TEST_Q15_PIDF(Name, X, Std, order, extended)                                                       \
  struct Name {                                                                                                 \
    using Value = int16_t;                                                                                      \
    using Limits = adrc_limits_d;                                                                               \
    static constexpr Family kFamily = Family::kQ15Pidf;                                                         \
    ADRC_TEST_COMMON(X, order, extended)                                                                        \
    ADRC_TEST_Q15_COMMON(X, Std)                                                                                \
    static adrc_status design(Set* s, const adrc_design* d, double h, const Limits* l, int aw) {               \
      return X##_design(s, d, h, &kScaling, l, static_cast<adrc_anti_windup>(aw));                              \
    }                                                                                                           \
    static adrc_status init(Ctrl* c, const adrc_design* d, double h, const Limits* l, int aw) {                \
      return X##_init(c, d, h, &kScaling, l, static_cast<adrc_anti_windup>(aw));                                \
    }                                                                                                           \
    static adrc_status design_gains(Set* s, const adrc_pidf_gains* g, double h, const Limits* l, int aw) {     \
      return X##_design_gains(s, g, h, &kScaling, l, static_cast<adrc_anti_windup>(aw));                        \
    }                                                                                                           \
    static adrc_status init_gains(Ctrl* c, const adrc_pidf_gains* g, double h, const Limits* l, int aw) {      \
      return X##_init_gains(c, g, h, &kScaling, l, static_cast<adrc_anti_windup>(aw));                          \
    }                                                                                                           \
  };

ADRC_TEST_FLOAT_ADRC(Adrc1f, adrc_adrc1f, 1)
ADRC_TEST_FLOAT_ADRC(Adrc2f, adrc_adrc2f, 2)
ADRC_TEST_FLOAT_PIDF(Pidf1f, adrc_pidf1f, 1)
ADRC_TEST_FLOAT_PIDF(Pidf2f, adrc_pidf2f, 2)
ADRC_TEST_Q15_ADRC(Q15Adrc1, adrc_q15adrc1, adrc_q15adrc1, 1, false)
ADRC_TEST_Q15_ADRC(Q15Adrc2, adrc_q15adrc2, adrc_q15adrc2, 2, false)
ADRC_TEST_Q15_PIDF(Q15Pidf1, adrc_q15pidf1, adrc_q15pidf1, 1, false)
ADRC_TEST_Q15_PIDF(Q15Pidf2, adrc_q15pidf2, adrc_q15pidf2, 2, false)
ADRC_TEST_Q15_ADRC(Q15Adrc1x, adrc_q15adrc1x, adrc_q15adrc1, 1, true)
ADRC_TEST_Q15_ADRC(Q15Adrc2x, adrc_q15adrc2x, adrc_q15adrc2, 2, true)
ADRC_TEST_Q15_PIDF(Q15Pidf1x, adrc_q15pidf1x, adrc_q15pidf1, 1, true)
ADRC_TEST_Q15_PIDF(Q15Pidf2x, adrc_q15pidf2x, adrc_q15pidf2, 2, true)

template <typename T>
constexpr bool kQ15 = T::kFamily == Family::kQ15Adrc || T::kFamily == Family::kQ15Pidf;
template <typename T>
constexpr bool kPidf = T::kFamily == Family::kFloatPidf || T::kFamily == Family::kQ15Pidf;

template <typename Limits>
Limits no_limits() {
  if constexpr (std::is_same_v<Limits, adrc_limits_f>) {
    return adrc_limits_f_none();
  } else {
    return adrc_limits_d_none();
  }
}

/// A random design and its sample period, limits off / loose / tight.
struct Draw {
  adrc_design design;
  double h;
  int limits_kind;  // 0 off, 1 loose, 2 tight
};
Draw draw(std::mt19937& rng, int order) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Draw d{};
  d.design.order = order;
  d.design.settling_time_s = 0.05 * std::pow(40.0, unit(rng));  // 0.05 .. 2 s
  d.design.observer_factor = 3.0 + 17.0 * unit(rng);
  const double b0 = 0.5 * std::pow(40.0, unit(rng));
  d.design.b0 = unit(rng) < 0.5 ? b0 : -b0;
  d.h = 1e-6 * std::pow(1e4, unit(rng));  // 1 us .. 10 ms
  d.limits_kind = static_cast<int>(rng() % 3);
  return d;
}
template <typename Limits>
Limits limits_of(int kind, double h) {
  Limits l = no_limits<Limits>();
  using V = decltype(l.u_min);
  if (kind == 1) {
    l.u_min = V(-8);
    l.u_max = V(8);
  } else if (kind == 2) {
    l.u_min = V(-0.4);
    l.u_max = V(0.6);
    l.rate_per_s = V(0.02 * kScaling.u_full_scale / h);  // ~650 LSB of the Q15 command per tick
  }
  return l;
}

template <typename T>
typename T::Value sample(std::mt19937& rng) {
  if constexpr (kQ15<T>) {
    return static_cast<int16_t>(static_cast<int32_t>(rng() % 20001U) - 10000);
  } else {
    return std::uniform_real_distribution<float>(-1.0F, 1.0F)(rng);
  }
}

template <typename T>
class CApiFailClosed : public ::testing::Test {};
using Types = ::testing::Types<Adrc1f, Adrc2f, Pidf1f, Pidf2f, Q15Adrc1, Q15Adrc2, Q15Pidf1, Q15Pidf2, Q15Adrc1x,
                               Q15Adrc2x, Q15Pidf1x, Q15Pidf2x>;
TYPED_TEST_SUITE(CApiFailClosed, Types, adrc::test::TypeIndexNames);

template <typename V>
bool same_bits(V a, V b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// The bytes of `ctrl` and `set` equal those of their copies.
template <typename T>
::testing::AssertionResult unchanged(const typename T::Ctrl& ctrl, const typename T::Ctrl& ctrl_copy,
                                     const typename T::Set& set, const typename T::Set& set_copy) {
  if (std::memcmp(&ctrl, &ctrl_copy, sizeof ctrl) != 0) return ::testing::AssertionFailure() << "the controller changed";
  if (std::memcmp(&set, &set_copy, sizeof set) != 0) return ::testing::AssertionFailure() << "the set changed";
  return ::testing::AssertionSuccess();
}

TYPED_TEST(CApiFailClosed, RefusedCallsChangeNeitherControllerNorSetOverRandomDesigns) {
  using T = TypeParam;
  using Ctrl = typename T::Ctrl;
  using Set = typename T::Set;
  using Limits = typename T::Limits;
  static_assert(kQ15<T> || !T::kExtended, "only the Q15 types have an extended precision");
  std::mt19937 rng(20261224U + static_cast<unsigned>(T::kOrder));
  int running_cases = 0;
  Set set;
  std::memset(&set, 0x5A, sizeof set);  // not a set until a design accepts
  for (int trial = 0; trial < 400; ++trial) {
    const Draw dr = draw(rng, T::kOrder);
    const Limits lim = limits_of<Limits>(dr.limits_kind, dr.h);
    if constexpr (kQ15<T>) T::h_in_force = dr.h;
    // A design: accepted, or refused with the set as it was.
    Set before_design;
    std::memcpy(&before_design, &set, sizeof set);
    const adrc_status designed = T::design(&set, &dr.design, dr.h, &lim, ADRC_ANTI_WINDUP_TRACKING);
    if (designed != ADRC_STATUS_OK) {
      ASSERT_EQ(std::memcmp(&set, &before_design, sizeof set), 0) << T::kName << " refused design wrote the set";
      continue;
    }
    Ctrl ctrl;
    std::memset(&ctrl, 0, sizeof ctrl);
    const adrc_status initialised = T::init_from_set(&ctrl, &set);
    if (initialised != ADRC_STATUS_OK) {
      // A standard Q15 type and a set that needs the extended precision.
      ASSERT_EQ(initialised, ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION) << T::kName;
      if constexpr (kQ15<T>) {
        ASSERT_TRUE(T::set_extended(&set));
      }
      continue;
    }
    ++running_cases;
    typename T::Value r = sample<T>(rng), y = sample<T>(rng);
    for (int k = 0; k < 30; ++k) {
      r = sample<T>(rng);
      y = sample<T>(rng);
      (void)T::step(&ctrl, r, y);
    }
    if (trial % 3 == 0) T::set_manual(&ctrl, sample<T>(rng));
    Ctrl ctrl_copy;
    Set set_copy;
    std::memcpy(&ctrl_copy, &ctrl, sizeof ctrl);
    std::memcpy(&set_copy, &set, sizeof set);
#define EXPECT_REFUSED(call, expected)                                                           \
  do {                                                                                           \
    EXPECT_EQ((call), (expected)) << T::kName << ": " #call;                                     \
    EXPECT_TRUE(unchanged<T>(ctrl, ctrl_copy, set, set_copy)) << T::kName << ": " #call;         \
  } while (0)

    adrc_design bad = dr.design;
    bad.settling_time_s = -1.0;
    adrc_design other_order = dr.design;
    other_order.order = 3 - T::kOrder;
    const Limits none = no_limits<Limits>();
    Limits crossed = none;
    crossed.u_min = 1;
    crossed.u_max = -1;
    Limits nan_rate = none;
    nan_rate.rate_per_s = std::numeric_limits<decltype(nan_rate.rate_per_s)>::quiet_NaN();
    // init on the running controller: every refusal keeps it running as it was.
    EXPECT_REFUSED(T::init(&ctrl, &bad, dr.h, &lim, 0), ADRC_STATUS_INVALID_SETTLING_TIME);
    EXPECT_REFUSED(T::init(&ctrl, &other_order, dr.h, &lim, 0), ADRC_STATUS_ORDER_MISMATCH);
    EXPECT_REFUSED(T::init(&ctrl, &dr.design, -dr.h, &lim, 0), ADRC_STATUS_INVALID_SAMPLE_PERIOD);
    EXPECT_REFUSED(T::init(&ctrl, &dr.design, dr.h, &crossed, 0), ADRC_STATUS_INVALID_LIMITS);
    EXPECT_REFUSED(T::init(&ctrl, &dr.design, dr.h, &nan_rate, 0), ADRC_STATUS_INVALID_RATE_LIMIT);
    EXPECT_REFUSED(T::init(&ctrl, nullptr, dr.h, &lim, 0), ADRC_STATUS_NULL_POINTER);
    EXPECT_REFUSED(T::init(&ctrl, &dr.design, dr.h, nullptr, 0), ADRC_STATUS_NULL_POINTER);
    EXPECT_REFUSED(T::init(nullptr, &dr.design, dr.h, &lim, 0), ADRC_STATUS_NULL_POINTER);
    // init_from_set and apply: no set, another layout's set, NULL.
    Set zeroed, retagged;
    std::memset(&zeroed, 0, sizeof zeroed);
    std::memcpy(&retagged, &set, sizeof set);
    reinterpret_cast<unsigned char*>(&retagged)[3] ^= 0xFFU;  // the layout tag // NOLINT
    EXPECT_REFUSED(T::init_from_set(&ctrl, &zeroed), ADRC_STATUS_NOT_A_SET);
    EXPECT_REFUSED(T::init_from_set(&ctrl, &retagged), ADRC_STATUS_SET_VERSION_MISMATCH);
    EXPECT_REFUSED(T::init_from_set(&ctrl, nullptr), ADRC_STATUS_NULL_POINTER);
    EXPECT_REFUSED(T::init_from_set(nullptr, &set), ADRC_STATUS_NULL_POINTER);
    EXPECT_REFUSED(T::apply(&ctrl, &zeroed), ADRC_STATUS_NOT_A_SET);
    EXPECT_REFUSED(T::apply(&ctrl, &retagged), ADRC_STATUS_SET_VERSION_MISMATCH);
    EXPECT_REFUSED(T::apply(&ctrl, nullptr), ADRC_STATUS_NULL_POINTER);
    EXPECT_REFUSED(T::apply(nullptr, &set), ADRC_STATUS_NULL_POINTER);
    // set_limits: NULL is not "no limits".
    EXPECT_REFUSED(T::set_limits(&ctrl, nullptr), ADRC_STATUS_NULL_POINTER);
    EXPECT_REFUSED(T::set_limits(&ctrl, &crossed), ADRC_STATUS_INVALID_LIMITS);
    EXPECT_REFUSED(T::set_limits(&ctrl, &nan_rate), ADRC_STATUS_INVALID_RATE_LIMIT);
    EXPECT_REFUSED(T::set_limits(nullptr, &lim), ADRC_STATUS_NULL_POINTER);
    if constexpr (kQ15<T>) {
      adrc_q15_limits q;
      std::memset(&q, 0, sizeof q);
      EXPECT_REFUSED(T::set_limits_raw(&ctrl, &q), ADRC_STATUS_NOT_A_SET);
      EXPECT_REFUSED(T::set_limits_q15(&ctrl, 100, 100, 0), ADRC_STATUS_INVALID_LIMITS);
      EXPECT_REFUSED(T::set_limits_q15(&ctrl, 100, -100, 5), ADRC_STATUS_INVALID_LIMITS);
      EXPECT_REFUSED(T::set_limits_q15(nullptr, -100, 100, 5), ADRC_STATUS_NULL_POINTER);
      adrc_q15_limits q_copy;
      std::memcpy(&q_copy, &q, sizeof q);
      EXPECT_EQ(adrc_q15_limits_design(&q, &crossed, &kScaling, dr.h), ADRC_STATUS_INVALID_LIMITS);
      EXPECT_EQ(adrc_q15_limits_design(&q, nullptr, &kScaling, dr.h), ADRC_STATUS_NULL_POINTER);
      EXPECT_EQ(adrc_q15_limits_design(&q, &none, nullptr, dr.h), ADRC_STATUS_NULL_POINTER);
      EXPECT_EQ(std::memcmp(&q, &q_copy, sizeof q), 0) << "a refused adrc_q15_limits_design wrote its output";
      // A standard type given a set that needs the extended precision.
      if constexpr (!T::kExtended) {
        adrc_design fast = dr.design;
        fast.settling_time_s = 0.02;
        Set ext;
        if (T::design(&ext, &fast, 2e-5, &none, 0) == ADRC_STATUS_OK && T::set_extended(&ext)) {
          EXPECT_REFUSED(T::init_from_set(&ctrl, &ext), ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION);
          EXPECT_REFUSED(T::apply(&ctrl, &ext), ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION);
        }
      }
    }
    // design into the accepted set: a refusal writes nothing.
    EXPECT_REFUSED(T::design(&set, &bad, dr.h, &lim, 0), ADRC_STATUS_INVALID_SETTLING_TIME);
    EXPECT_REFUSED(T::design(&set, &other_order, dr.h, &lim, 0), ADRC_STATUS_ORDER_MISMATCH);
    EXPECT_REFUSED(T::design(&set, &dr.design, dr.h, &crossed, 0), ADRC_STATUS_INVALID_LIMITS);
    EXPECT_REFUSED(T::design(&set, nullptr, dr.h, &lim, 0), ADRC_STATUS_NULL_POINTER);
    EXPECT_REFUSED(T::design(&set, &dr.design, dr.h, nullptr, 0), ADRC_STATUS_NULL_POINTER);
    EXPECT_REFUSED(T::design(nullptr, &dr.design, dr.h, &lim, 0), ADRC_STATUS_NULL_POINTER);
    if constexpr (kPidf<T>) {
      // Anti-windup values outside the enum, and mixed gain signs.
      for (const int aw : {3, 7, 42, -1, 258}) {
        EXPECT_REFUSED(T::design(&set, &dr.design, dr.h, &lim, aw), ADRC_STATUS_INVALID_ANTI_WINDUP);
        EXPECT_REFUSED(T::init(&ctrl, &dr.design, dr.h, &lim, aw), ADRC_STATUS_INVALID_ANTI_WINDUP);
      }
      const adrc_pidf_gains mixed = {-1.0, 2.0, 0.0, 0.01, 0.7, 1.0};
      EXPECT_REFUSED(T::design_gains(&set, &mixed, 1e-3, &none, 0), ADRC_STATUS_MIXED_GAIN_SIGNS);
      EXPECT_REFUSED(T::init_gains(&ctrl, &mixed, 1e-3, &none, 0), ADRC_STATUS_MIXED_GAIN_SIGNS);
      const adrc_pidf_gains ok = {1.0, 2.0, 0.0, 0.01, 0.7, 1.0};
      EXPECT_REFUSED(T::design_gains(&set, &ok, 1e-3, &none, 42), ADRC_STATUS_INVALID_ANTI_WINDUP);
      EXPECT_REFUSED(T::init_gains(&ctrl, &ok, 1e-3, &none, 7), ADRC_STATUS_INVALID_ANTI_WINDUP);
    }
#undef EXPECT_REFUSED
    // The controller still runs exactly as its copy.
    for (int k = 0; k < 20; ++k) {
      r = sample<T>(rng);
      y = sample<T>(rng);
      if (k == 5) {
        T::set_automatic(&ctrl);
        T::set_automatic(&ctrl_copy);
      }
      const auto u = T::step(&ctrl, r, y);
      const auto u_copy = T::step(&ctrl_copy, r, y);
      ASSERT_TRUE(same_bits(u, u_copy)) << T::kName << " tick " << k;
    }
  }
  EXPECT_GT(running_cases, 40) << "too few accepted designs: the draw does not exercise " << T::kName;
}

// An accepted init of a running controller replaces it (the contrast case):
// the refusals above are refusals, not calls that never take effect.
TYPED_TEST(CApiFailClosed, AnAcceptedInitReplacesTheRunningController) {
  using T = TypeParam;
  typename T::Ctrl ctrl;
  const typename T::Limits none = no_limits<typename T::Limits>();
  // The C API scenario's design A (standard precision at h = 1 ms).
  const adrc_design d = {T::kOrder, T::kOrder == 1 ? 0.5 : 1.0, 10.0, T::kOrder == 1 ? 5.0 : 1.0};
  const double h = 1e-3;
  ASSERT_EQ(T::init(&ctrl, &d, h, &none, 0), ADRC_STATUS_OK);
  std::mt19937 rng(7U);
  for (int k = 0; k < 50; ++k) (void)T::step(&ctrl, sample<T>(rng), 0);
  typename T::Ctrl copy;
  std::memcpy(&copy, &ctrl, sizeof ctrl);
  ASSERT_EQ(T::init(&ctrl, &d, h, &none, 0), ADRC_STATUS_OK);
  EXPECT_NE(std::memcmp(&ctrl, &copy, sizeof ctrl), 0);
}

// Writes `pattern` over a stretch of the stack below the caller's frame, so
// that the next call's locals start from those bytes.
[[gnu::noinline]] void dirty_stack(unsigned char pattern) {
  volatile unsigned char area[8192];
  for (auto& b : area) b = pattern;
}

// A set is a function of its design alone: designed twice, over storage and
// a stack filled with different bytes, the two sets drive controllers that
// step bit for bit alike (no byte the design left unwritten reaches a
// controller; a set's padding bytes themselves are unspecified, so sets are
// compared by what they do, never with memcmp).
TYPED_TEST(CApiFailClosed, ASetDependsOnItsDesignAlone) {
  using T = TypeParam;
  std::mt19937 rng(20261225U);
  int designed = 0;
  for (int i = 0; i < 150; ++i) {
    const Draw d = draw(rng, T::kOrder);
    const typename T::Limits l = limits_of<typename T::Limits>(d.limits_kind, d.h);
    typename T::Set first;
    typename T::Set second;
    std::memset(&first, 0xA5, sizeof first);
    std::memset(&second, 0x5A, sizeof second);
    dirty_stack(0xA5);
    const adrc_status first_status = T::design(&first, &d.design, d.h, &l, 0);
    dirty_stack(0x5A);
    const adrc_status second_status = T::design(&second, &d.design, d.h, &l, 0);
    ASSERT_EQ(first_status, second_status);
    if (first_status != ADRC_STATUS_OK) continue;
    typename T::Ctrl a;
    typename T::Ctrl b;
    std::memset(&a, 0xA5, sizeof a);
    std::memset(&b, 0x5A, sizeof b);
    const adrc_status init_status = T::init_from_set(&a, &first);
    ASSERT_EQ(T::init_from_set(&b, &second), init_status);
    if (init_status != ADRC_STATUS_OK) continue;  // a standard type's refusal of an extended set
    ++designed;
    for (int k = 0; k < 100; ++k) {
      const typename T::Value r = sample<T>(rng);
      const typename T::Value y = sample<T>(rng);
      const typename T::Value ua = T::step(&a, r, y);
      const typename T::Value ub = T::step(&b, r, y);
      ASSERT_TRUE(same_bits(ua, ub)) << T::kName << " draw " << i << " tick " << k;
    }
  }
  EXPECT_GT(designed, 10) << "too few accepted designs for " << T::kName;
}

}  // namespace
