// fuzz_c_api: the C API (include/adrc/adrc.h, src/adrc_c.cpp compiled into
// the target with the fuzzer's instrumentation) under random sequences of
// calls on one of its 12 controller types: init (design or raw gains),
// design, init_from_set and apply (of the last set, a zeroed one, one with
// another layout tag, NULL), set_limits (engineering limits, raw Q15 limits,
// NULL), manual and automatic, preset (PIDF), set_applied_command, step and
// step_ff with arbitrary inputs (NaN and infinities for float), a NULL in
// every pointer a call takes. The model of the contract, checked after
// every call:
// - a call that returns a status other than ADRC_STATUS_OK changes neither
//   the controller nor the set (byte for byte);
// - NULL is refused with ADRC_STATUS_NULL_POINTER, an anti-windup mode
//   outside the enum with ADRC_STATUS_INVALID_ANTI_WINDUP;
// - every command is finite and within the magnitude limits in force (the
//   model's copy of the last accepted limits; Q15: to 1 LSB of their
//   rounding), and moves by at most one rate step per automatic tick;
// - a publication through the type's mailbox (adrc/mailbox.h: a set, a
//   manual or automatic request) changes nothing until take(), which
//   installs it whole: the limits in force become the published set's;
// - a sample outside the measurement range holds the last command.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "adrc/adrc.h"
#include "adrc/mailbox.h"
#include "fuzz_common.hpp"

namespace {

using namespace adrc::fuzz;

constexpr adrc_q15_scaling kScaling = {2.0, 10.0};

enum class Family { kFloatAdrc, kFloatPidf, kQ15Adrc, kQ15Pidf };

#define FUZZ_C_COMMON(X, order)                                                                  \
  using Ctrl = X;                                                                                \
  using Set = X##_set;                                                                           \
  static constexpr int kOrder = order;                                                           \
  static adrc_status init_from_set(Ctrl* c, const Set* s) { return X##_init_from_set(c, s); }    \
  static adrc_status apply(Ctrl* c, const Set* s) { return X##_apply(c, s); }                    \
  static Value step(Ctrl* c, Value r, Value y) { return X##_step(c, r, y); }                     \
  static Value step_ff(Ctrl* c, Value r, Value y, Value f) { return X##_step_ff(c, r, y, f); }   \
  static void set_manual(Ctrl* c, Value u) { X##_set_manual(c, u); }                             \
  static void set_automatic(Ctrl* c) { X##_set_automatic(c); }                                   \
  static void set_applied(Ctrl* c, Value u) { X##_set_applied_command(c, u); }                   \
  static Value applied(const Ctrl* c) { return X##_applied_command(c); }                         \
  static bool limited(const Ctrl* c) { return X##_limited(c); }                                 \
  static bool is_manual(const Ctrl* c) { return X##_is_manual(c); }                             \
  using Mailbox = X##_mailbox;                                                                   \
  static void mailbox_init(Mailbox* m) { X##_mailbox_init(m); }                                  \
  static adrc_status publish_set(Mailbox* m, const Set* s) { return X##_publish_set(m, s); }     \
  static void publish_manual(Mailbox* m, Value u) { X##_publish_manual(m, u); }                  \
  static void publish_automatic(Mailbox* m) { X##_publish_automatic(m); }                        \
  static bool pending(const Mailbox* m) { return X##_publication_pending(m); }                   \
  static bool take(Ctrl* c, Mailbox* m) { return X##_take(c, m); }                               \
  static adrc_status take_status(const Mailbox* m) { return X##_take_status(m); }                \
  static adrc_status set_range(Ctrl* c, Value lo, Value hi) { return X##_set_measurement_range(c, lo, hi); }

#define FUZZ_C_FLOAT_ADRC(Name, X, order)                                                                  \
  struct Name {                                                                                            \
    using Value = float;                                                                                   \
    using Limits = adrc_limits_f;                                                                          \
    static constexpr Family kFamily = Family::kFloatAdrc;                                                  \
    FUZZ_C_COMMON(X, order)                                                                                \
    static adrc_status design(Set* s, const adrc_design* d, double h, const Limits* l, int, double) {     \
      return X##_design(s, d, h, l);                                                                       \
    }                                                                                                      \
    static adrc_status init(Ctrl* c, const adrc_design* d, double h, const Limits* l, int, double) {      \
      return X##_init(c, d, h, l);                                                                         \
    }                                                                                                      \
    static adrc_status set_limits(Ctrl* c, const Limits* l) { return X##_set_limits(c, l); }              \
  };
#define FUZZ_C_FLOAT_PIDF(Name, X, order)                                                                  \
  struct Name {                                                                                            \
    using Value = float;                                                                                   \
    using Limits = adrc_limits_f;                                                                          \
    static constexpr Family kFamily = Family::kFloatPidf;                                                  \
    FUZZ_C_COMMON(X, order)                                                                                \
    static adrc_pidf_options_f options(const Limits& l, int aw, double tt) {                               \
      adrc_pidf_options_f o = adrc_pidf_options_default();                                                 \
      o.limits = l;                                                                                        \
      o.anti_windup = static_cast<adrc_anti_windup>(aw);                                                   \
      o.tracking_time_s = tt;                                                                              \
      return o;                                                                                            \
    }                                                                                                      \
    static adrc_status design(Set* s, const adrc_design* d, double h, const Limits* l, int aw, double tt) { \
      if (l == nullptr) return X##_design(s, d, h, nullptr);                                               \
      const adrc_pidf_options_f o = options(*l, aw, tt);                                                   \
      return X##_design(s, d, h, &o);                                                                      \
    }                                                                                                      \
    static adrc_status init(Ctrl* c, const adrc_design* d, double h, const Limits* l, int aw, double tt) { \
      if (l == nullptr) return X##_init(c, d, h, nullptr);                                                 \
      const adrc_pidf_options_f o = options(*l, aw, tt);                                                   \
      return X##_init(c, d, h, &o);                                                                        \
    }                                                                                                      \
    static adrc_status init_gains(Ctrl* c, const adrc_pidf_gains* g, double h, const Limits* l, int aw,   \
                                  double tt) {                                                             \
      const adrc_pidf_options_f o = options(*l, aw, tt);                                                   \
      return X##_init_gains(c, g, h, &o);                                                                  \
    }                                                                                                      \
    static adrc_status set_limits(Ctrl* c, const Limits* l) { return X##_set_limits(c, l); }              \
    static void preset(Ctrl* c, float u) { X##_preset(c, u); }                                             \
  };
#define FUZZ_C_Q15_COMMON(X)                                                                               \
  static adrc_status set_limits_q15(Ctrl* c, int16_t lo, int16_t hi, uint16_t step) {                     \
    return X##_set_limits_q15(c, lo, hi, step);                                                            \
  }                                                                                                        \
  static adrc_status set_limits_raw(Ctrl* c, const adrc_q15_limits* q) { return X##_set_limits(c, q); }
#define FUZZ_C_Q15_ADRC(Name, X, order)                                                                    \
  struct Name {                                                                                            \
    static constexpr Family kFamily = Family::kQ15Adrc;                                                    \
    using Value = int16_t;                                                                                 \
    using Limits = adrc_limits_d;                                                                          \
    FUZZ_C_COMMON(X, order)                                                                                \
    FUZZ_C_Q15_COMMON(X)                                                                                   \
    static adrc_status design(Set* s, const adrc_design* d, double h, const Limits* l, int, double) {     \
      return X##_design(s, d, h, &kScaling, l);                                                            \
    }                                                                                                      \
    static adrc_status init(Ctrl* c, const adrc_design* d, double h, const Limits* l, int, double) {      \
      return X##_init(c, d, h, &kScaling, l);                                                              \
    }                                                                                                      \
  };
#define FUZZ_C_Q15_PIDF(Name, X, order)                                                                    \
  struct Name {                                                                                            \
    static constexpr Family kFamily = Family::kQ15Pidf;                                                    \
    using Value = int16_t;                                                                                 \
    using Limits = adrc_limits_d;                                                                          \
    FUZZ_C_COMMON(X, order)                                                                                \
    FUZZ_C_Q15_COMMON(X)                                                                                   \
    static adrc_status design(Set* s, const adrc_design* d, double h, const Limits* l, int aw, double tt) { \
      return X##_design_tracking(s, d, h, &kScaling, l, static_cast<adrc_anti_windup>(aw), tt);            \
    }                                                                                                      \
    static adrc_status init(Ctrl* c, const adrc_design* d, double h, const Limits* l, int aw, double) {   \
      return X##_init(c, d, h, &kScaling, l, static_cast<adrc_anti_windup>(aw));                           \
    }                                                                                                      \
    static adrc_status init_gains(Ctrl* c, const adrc_pidf_gains* g, double h, const Limits* l, int aw,   \
                                  double) {                                                                \
      return X##_init_gains(c, g, h, &kScaling, l, static_cast<adrc_anti_windup>(aw));                     \
    }                                                                                                      \
    static void preset(Ctrl* c, int16_t u) { X##_preset(c, u); }                                           \
  };

FUZZ_C_FLOAT_ADRC(Adrc1f, adrc_adrc1f, 1)
FUZZ_C_FLOAT_ADRC(Adrc2f, adrc_adrc2f, 2)
FUZZ_C_FLOAT_PIDF(Pidf1f, adrc_pidf1f, 1)
FUZZ_C_FLOAT_PIDF(Pidf2f, adrc_pidf2f, 2)
FUZZ_C_Q15_ADRC(Q15Adrc1, adrc_q15adrc1, 1)
FUZZ_C_Q15_ADRC(Q15Adrc2, adrc_q15adrc2, 2)
FUZZ_C_Q15_ADRC(Q15Adrc1x, adrc_q15adrc1x, 1)
FUZZ_C_Q15_ADRC(Q15Adrc2x, adrc_q15adrc2x, 2)
FUZZ_C_Q15_PIDF(Q15Pidf1, adrc_q15pidf1, 1)
FUZZ_C_Q15_PIDF(Q15Pidf2, adrc_q15pidf2, 2)
FUZZ_C_Q15_PIDF(Q15Pidf1x, adrc_q15pidf1x, 1)
FUZZ_C_Q15_PIDF(Q15Pidf2x, adrc_q15pidf2x, 2)

template <typename T>
constexpr bool kQ15 = T::kFamily == Family::kQ15Adrc || T::kFamily == Family::kQ15Pidf;
template <typename T>
constexpr bool kPidf = T::kFamily == Family::kFloatPidf || T::kFamily == Family::kQ15Pidf;

/// A double that is mostly sensible and sometimes anything.
double number(FuzzedDataProvider& in, double lo, double hi) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0: return raw_double(in);
    case 1: return special_double(in);
    default: return lo + (hi - lo) * in.ConsumeProbability<double>();
  }
}

/// The limits the model holds: magnitude bounds in the command's units
/// (float; Q15: raw, with one LSB of rounding allowed), and the per-tick
/// rate step (infinite: none; -1: not known exactly, not checked).
struct ModelLimits {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  double step = std::numeric_limits<double>::infinity();
};

template <typename Limits>
Limits fuzz_limits(FuzzedDataProvider& in, double span) {
  Limits l;
  if constexpr (std::is_same_v<Limits, adrc_limits_f>) {
    l = adrc_limits_f_none();
  } else {
    l = adrc_limits_d_none();
  }
  using V = decltype(l.u_min);
  const int kind = in.ConsumeIntegralInRange<int>(0, 3);
  if (kind >= 1) {
    l.u_min = static_cast<V>(-number(in, 0.0, span));
    l.u_max = static_cast<V>(number(in, 0.0, span));
  }
  if (kind >= 2) l.rate_per_s = static_cast<V>(number(in, 0.0, 1e4));
  return l;
}

template <typename T>
ModelLimits model_of(const typename T::Limits& l, double h) {
  ModelLimits m;
  if constexpr (kQ15<T>) {
    m.lo = std::isfinite(l.u_min) ? l.u_min / kScaling.u_full_scale * 32768.0 : -32768.0;
    m.hi = std::isfinite(l.u_max) ? l.u_max / kScaling.u_full_scale * 32768.0 : 32767.0;
    const double step = l.rate_per_s * h / kScaling.u_full_scale * 32768.0;
    m.step = std::isfinite(step) ? (step >= 65535.0 ? std::numeric_limits<double>::infinity() : std::floor(step))
                                 : std::numeric_limits<double>::infinity();
  } else {
    m.lo = static_cast<double>(l.u_min);
    m.hi = static_cast<double>(l.u_max);
    m.step = -1.0;  // the float step is rate h rounded in float: checked with a relative slack below
    const double step = static_cast<double>(l.rate_per_s) * h;
    if (std::isfinite(step)) m.step = step;
    if (!std::isfinite(step)) m.step = std::numeric_limits<double>::infinity();
  }
  return m;
}

template <typename T>
typename T::Value value(FuzzedDataProvider& in) {
  if constexpr (kQ15<T>) {
    return in.ConsumeIntegral<int16_t>();
  } else {
    switch (in.ConsumeIntegralInRange<int>(0, 9)) {
      case 0: return static_cast<float>(raw_double(in));
      case 1: return static_cast<float>(special_double(in));
      default: return static_cast<float>(-2.0 + 4.0 * in.ConsumeProbability<double>());
    }
  }
}

template <typename T>
void run(FuzzedDataProvider& in) {
  using Ctrl = typename T::Ctrl;
  using Set = typename T::Set;
  using Limits = typename T::Limits;
  using V = typename T::Value;
  Ctrl c;
  Set set;
  std::memset(&set, 0, sizeof set);
  const adrc_design nominal = {T::kOrder, T::kOrder == 1 ? 0.5 : 1.0, 10.0, T::kOrder == 1 ? 5.0 : 1.0};
  const double span = kQ15<T> ? kScaling.u_full_scale : 8.0;
  Limits none;
  if constexpr (kQ15<T>) {
    none = adrc_limits_d_none();
  } else {
    none = adrc_limits_f_none();
  }
  ADRC_FUZZ_CHECK(T::init(&c, &nominal, 1e-3, &none, 0, 0.0) == ADRC_STATUS_OK);
  ModelLimits lim = model_of<T>(none, 1e-3);
  ModelLimits set_lim = lim;
  double h = 1e-3, set_h = 1e-3;
  bool rate_valid = false;  // the last call was an automatic step under the same limits
  bool manual = false;
  V u_last = T::applied(&c);
  typename T::Mailbox mailbox;
  T::mailbox_init(&mailbox);
  bool published_set = false;   // a set is pending in the mailbox
  int published_mode = 0;       // 1: manual, 2: automatic pending
  ModelLimits published_lim = lim;
  double published_h = h;
  bool range_on = false;
  double range_lo = 0.0, range_hi = 0.0;

  // A call with a status: refused changes nothing; NULL is its own refusal.
  const auto refused_changes_nothing = [&](adrc_status st, const Ctrl& c_before, const Set& s_before) {
    if (st == ADRC_STATUS_OK) return;
    ADRC_FUZZ_CHECK(std::memcmp(&c, &c_before, sizeof c) == 0);
    ADRC_FUZZ_CHECK(std::memcmp(&set, &s_before, sizeof set) == 0);
  };

  for (int ops = 0; ops < 200 && in.remaining_bytes() > 0; ++ops) {
    Ctrl c_before;
    Set s_before;
    std::memcpy(&c_before, &c, sizeof c);
    std::memcpy(&s_before, &set, sizeof set);
    const int op = in.ConsumeIntegralInRange<int>(0, 17);
    const bool null_arg = in.ConsumeIntegralInRange<int>(0, 15) == 0;
    trace("op", op, null_arg ? 1.0 : 0.0, static_cast<double>(T::kOrder));
    switch (op) {
      case 0:    // init from a design
      case 1: {  // design into the set
        adrc_design d = nominal;
        d.order = in.ConsumeIntegralInRange<int>(0, 7) == 0 ? 3 - T::kOrder : T::kOrder;
        d.settling_time_s = number(in, 0.05, 5.0);
        d.observer_factor = number(in, 2.0, 30.0);
        d.b0 = (in.ConsumeBool() ? 1.0 : -1.0) * number(in, 0.1, 20.0);
        const double hd = number(in, 1e-6, 1e-2);
        const Limits l = fuzz_limits<Limits>(in, span);
        const int aw = in.ConsumeIntegralInRange<int>(0, 7) == 0 ? in.ConsumeIntegral<int>() : in.ConsumeIntegralInRange<int>(0, 2);
        const double tt = in.ConsumeBool() ? 0.0 : number(in, 0.0, 1.0);
        const int which_null = null_arg ? in.ConsumeIntegralInRange<int>(0, 2) : -1;
        adrc_status st;
        if (op == 0) {
          st = T::init(which_null == 0 ? nullptr : &c, which_null == 1 ? nullptr : &d, hd,
                       which_null == 2 ? nullptr : &l, aw, tt);
        } else {
          st = T::design(which_null == 0 ? nullptr : &set, which_null == 1 ? nullptr : &d, hd,
                         which_null == 2 ? nullptr : &l, aw, tt);
        }
        if (which_null >= 0) ADRC_FUZZ_CHECK(st == ADRC_STATUS_NULL_POINTER);
        if (kPidf<T> && which_null < 0 && (aw < 0 || aw > 2)) ADRC_FUZZ_CHECK(st == ADRC_STATUS_INVALID_ANTI_WINDUP);
        refused_changes_nothing(st, c_before, s_before);
        if (st == ADRC_STATUS_OK && op == 0) {
          range_on = false;  // init starts a fresh controller: no measurement range
          lim = model_of<T>(l, hd);
          h = hd;
          manual = false;
          rate_valid = false;
          u_last = T::applied(&c);
        } else if (st == ADRC_STATUS_OK) {
          set_lim = model_of<T>(l, hd);
          set_h = hd;
        }
        break;
      }
      case 2:    // init_from_set
      case 3: {  // apply
        Set other;
        const Set* which = &set;
        const int kind = in.ConsumeIntegralInRange<int>(0, 5);
        if (kind == 1) {
          std::memset(&other, 0, sizeof other);
          which = &other;
        } else if (kind == 2) {
          std::memcpy(&other, &set, sizeof other);
          reinterpret_cast<unsigned char*>(&other)[3] ^= 0x5AU;  // NOLINT: another layout's tag
          which = &other;
        } else if (kind == 3) {
          which = nullptr;
        }
        const adrc_status st = op == 2 ? T::init_from_set(null_arg ? nullptr : &c, which)
                                       : T::apply(null_arg ? nullptr : &c, which);
        if (null_arg || which == nullptr) ADRC_FUZZ_CHECK(st == ADRC_STATUS_NULL_POINTER);
        if (kind == 2 && !null_arg) {
          ADRC_FUZZ_CHECK(st == ADRC_STATUS_SET_VERSION_MISMATCH || st == ADRC_STATUS_NOT_A_SET);
        }
        refused_changes_nothing(st, c_before, s_before);
        if (st == ADRC_STATUS_OK) {
          lim = set_lim;
          h = set_h;
          if (op == 2) {
            manual = false;
            range_on = false;
          }
          rate_valid = false;
          u_last = T::applied(&c);
        }
        break;
      }
      case 4: {  // set_limits
        const Limits l = fuzz_limits<Limits>(in, span);
        adrc_status st;
        if constexpr (kQ15<T>) {
          adrc_q15_limits q;
          std::memset(&q, 0, sizeof q);
          const adrc_status designed = adrc_q15_limits_design(&q, null_arg ? nullptr : &l, &kScaling, h);
          st = T::set_limits_raw(&c, null_arg && in.ConsumeBool() ? nullptr : &q);
          if (designed != ADRC_STATUS_OK) ADRC_FUZZ_CHECK(st != ADRC_STATUS_OK);  // q stayed zeroed: not a set
        } else {
          st = T::set_limits(&c, null_arg ? nullptr : &l);
          if (null_arg) ADRC_FUZZ_CHECK(st == ADRC_STATUS_NULL_POINTER);
        }
        refused_changes_nothing(st, c_before, s_before);
        if (st == ADRC_STATUS_OK) {
          lim = model_of<T>(l, h);
          rate_valid = false;
        }
        break;
      }
      case 5: {  // raw Q15 limits
        if constexpr (kQ15<T>) {
          const auto lo = in.ConsumeIntegral<int16_t>();
          const auto hi = in.ConsumeIntegral<int16_t>();
          const auto step = in.ConsumeIntegral<uint16_t>();
          const adrc_status st = T::set_limits_q15(null_arg ? nullptr : &c, lo, hi, step);
          ADRC_FUZZ_CHECK(st == (null_arg ? ADRC_STATUS_NULL_POINTER
                                          : (lo < hi ? ADRC_STATUS_OK : ADRC_STATUS_INVALID_LIMITS)));
          refused_changes_nothing(st, c_before, s_before);
          if (st == ADRC_STATUS_OK) {
            lim = {static_cast<double>(lo), static_cast<double>(hi),
                   step == 0 ? std::numeric_limits<double>::infinity() : static_cast<double>(step)};
            rate_valid = false;
          }
        }
        break;
      }
      case 6:
        T::set_manual(&c, value<T>(in));
        manual = T::is_manual(&c);  // a NaN manual command raises the fault and keeps the mode
        rate_valid = false;
        break;
      case 7:
        T::set_automatic(&c);
        manual = false;
        rate_valid = false;
        break;
      case 8:
        if constexpr (kPidf<T>) T::preset(&c, value<T>(in));
        rate_valid = false;
        break;
      case 9:
        {
          const V ua = value<T>(in);
          trace("  set_applied", static_cast<double>(ua));
          T::set_applied(&c, ua);
        }
        rate_valid = false;
        break;
      case 14: {  // publish the set (or a zeroed one, or NULL) to the mailbox
        Set zeroed;
        std::memset(&zeroed, 0, sizeof zeroed);
        const int kind = in.ConsumeIntegralInRange<int>(0, 3);
        const Set* which = kind == 1 ? &zeroed : (kind == 2 ? nullptr : &set);
        const adrc_status st = T::publish_set(null_arg ? nullptr : &mailbox, which);
        if (null_arg || which == nullptr) ADRC_FUZZ_CHECK(st == ADRC_STATUS_NULL_POINTER);
        if (kind == 1 && !null_arg) ADRC_FUZZ_CHECK(st == ADRC_STATUS_NOT_A_SET);
        ADRC_FUZZ_CHECK(std::memcmp(&c, &c_before, sizeof c) == 0);  // nothing until take()
        if (st == ADRC_STATUS_OK) {
          published_set = true;
          published_lim = set_lim;
          published_h = set_h;
        }
        ADRC_FUZZ_CHECK(T::pending(&mailbox) == (published_set || published_mode != 0));
        break;
      }
      case 15:  // publish a manual or automatic request
        if (in.ConsumeBool()) {
          T::publish_manual(&mailbox, value<T>(in));
          published_mode = 1;
        } else {
          T::publish_automatic(&mailbox);
          published_mode = 2;
        }
        ADRC_FUZZ_CHECK(std::memcmp(&c, &c_before, sizeof c) == 0);
        ADRC_FUZZ_CHECK(T::pending(&mailbox));
        break;
      case 16: {  // the tick's take
        const bool expected = published_set || published_mode != 0;
        ADRC_FUZZ_CHECK(T::take(&c, &mailbox) == expected);
        if (published_set && T::take_status(&mailbox) == ADRC_STATUS_OK) {
          lim = published_lim;
          h = published_h;
        }
        if (published_mode == 1) manual = T::is_manual(&c);
        if (published_mode == 2) manual = false;
        if (expected) rate_valid = false;
        published_set = false;
        published_mode = 0;
        ADRC_FUZZ_CHECK(!T::pending(&mailbox));
        break;
      }
      case 17: {  // the measurement range
        const V lo = value<T>(in), hi = value<T>(in);
        const adrc_status st = T::set_range(null_arg ? nullptr : &c, lo, hi);
        if (null_arg) ADRC_FUZZ_CHECK(st == ADRC_STATUS_NULL_POINTER);
        refused_changes_nothing(st, c_before, s_before);
        if (st == ADRC_STATUS_OK) {
          range_on = true;
          range_lo = static_cast<double>(lo);
          range_hi = static_cast<double>(hi);
        }
        break;
      }
      default: {  // step, step_ff
        const V r = value<T>(in), y = value<T>(in);
        const double yd = static_cast<double>(y);
        const bool implausible = range_on && !(yd >= range_lo && yd <= range_hi);
        trace("  r, y", static_cast<double>(r), static_cast<double>(y));
        const V u = op % 2 == 0 ? T::step(&c, r, y) : T::step_ff(&c, r, y, value<T>(in));
        const double ud = static_cast<double>(u);
        trace("  step u, u_last", ud, static_cast<double>(u_last), lim.step);
        trace("  limits", lim.lo, lim.hi, h);
        ADRC_FUZZ_CHECK(std::isfinite(ud));
        ADRC_FUZZ_CHECK(ud == static_cast<double>(T::applied(&c)));
        const double slack = kQ15<T> ? 1.0 : 0.0;
        ADRC_FUZZ_CHECK(ud >= lim.lo - slack && ud <= lim.hi + slack);
        if (rate_valid && !manual && std::isfinite(lim.step)) {
          const double du = std::fabs(ud - static_cast<double>(u_last));
          // Float: the step rounded in float, and the command's own rounding (an ulp of each command).
          const double step_slack =
              kQ15<T> ? 0.0 : 1e-6 * lim.step + 2.4e-7 * (std::fabs(ud) + std::fabs(static_cast<double>(u_last))) + 1e-37;
          // From a command inside the limits: the move is within one rate step.
          ADRC_FUZZ_CHECK(du <= lim.step + step_slack || static_cast<double>(u_last) > lim.hi + slack ||
                          static_cast<double>(u_last) < lim.lo - slack);
        }
        // A held sample leaves limited() as it was (as it leaves the state).
        if (manual && !implausible) ADRC_FUZZ_CHECK(!T::limited(&c));
        if (implausible && rate_valid) ADRC_FUZZ_CHECK(ud == static_cast<double>(u_last));  // held
        u_last = u;
        rate_valid = true;
        break;
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 11)) {
    case 0: run<Adrc1f>(in); break;
    case 1: run<Adrc2f>(in); break;
    case 2: run<Pidf1f>(in); break;
    case 3: run<Pidf2f>(in); break;
    case 4: run<Q15Adrc1>(in); break;
    case 5: run<Q15Adrc2>(in); break;
    case 6: run<Q15Adrc1x>(in); break;
    case 7: run<Q15Adrc2x>(in); break;
    case 8: run<Q15Pidf1>(in); break;
    case 9: run<Q15Pidf2>(in); break;
    case 10: run<Q15Pidf1x>(in); break;
    default: run<Q15Pidf2x>(in); break;
  }
  return 0;
}
