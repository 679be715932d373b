// src/adrc_c.cpp: the C API (include/adrc/adrc.h) over the C++ controllers.
//
// Each opaque C type holds the C++ object itself: an init function
// constructs it in the storage (placement new: no heap) and every other
// function reaches it through std::launder. A coefficient set holds the
// bytes of adrc::Designed<Coefficients> (trivially copyable), plus a marker
// in the padding after the status byte, so that a set no design function
// filled (a zero-initialised one) is refused instead of installing zero
// coefficients. No exceptions, no heap, no static state.
#include "adrc/adrc.h"

#include <array>
#include <cstddef>
#include <cstring>
#include <limits>
#include <new>
#include <string_view>
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/c_set.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/status.hpp"

// The C functions are stamped out per type by macros that paste names
// (X##_step): no template can give a C symbol its name, and a pasted name
// cannot be parenthesised.
// NOLINTBEGIN(cppcoreguidelines-macro-usage, bugprone-macro-parentheses)

namespace {

// ---- The C enums mirror the C++ ones -------------------------------------------
#define ADRC_C_STATUSES(X)                                          \
  X(OK, kOk)                                                        \
  X(INVALID_ORDER, kInvalidOrder)                                   \
  X(INVALID_SETTLING_TIME, kInvalidSettlingTime)                    \
  X(INVALID_OBSERVER_FACTOR, kInvalidObserverFactor)                \
  X(INVALID_B0, kInvalidB0)                                         \
  X(INVALID_SAMPLE_PERIOD, kInvalidSamplePeriod)                    \
  X(SAMPLE_PERIOD_TOO_LARGE, kSamplePeriodTooLarge)                 \
  X(INVALID_LIMITS, kInvalidLimits)                                 \
  X(INVALID_RATE_LIMIT, kInvalidRateLimit)                          \
  X(INVALID_GAIN, kInvalidGain)                                     \
  X(INVALID_FILTER, kInvalidFilter)                                 \
  X(INVALID_SCALE, kInvalidScale)                                   \
  X(Q15_COEFFICIENT_UNDERFLOW, kQ15CoefficientUnderflow)            \
  X(Q15_COEFFICIENT_OVERFLOW, kQ15CoefficientOverflow)              \
  X(Q15_STATE_OVERFLOW, kQ15StateOverflow)                          \
  X(COEFFICIENT_OVERFLOW, kCoefficientOverflow)                     \
  X(ORDER_MISMATCH, kOrderMismatch)                                 \
  X(EXACT_REFERENCE_NEEDS_ORDER1, kExactReferenceNeedsOrder1)       \
  X(MIXED_GAIN_SIGNS, kMixedGainSigns)                              \
  X(REFERENCE_GAINS_REQUIRED, kReferenceGainsRequired)              \
  X(LIMIT_BEYOND_FULL_SCALE, kLimitBeyondFullScale)                 \
  X(RATE_LIMIT_TOO_SMALL, kRateLimitTooSmall)                       \
  X(INVALID_TICK_PERIOD, kInvalidTickPeriod)                        \
  X(INVALID_COUNTER_MASK, kInvalidCounterMask)                      \
  X(TICK_PERIOD_TOO_LONG, kTickPeriodTooLong)                       \
  X(INVALID_COUNTER_FREQUENCY, kInvalidCounterFrequency)            \
  X(TICK_PERIOD_MISMATCH, kTickPeriodMismatch)                      \
  X(Q15_SAMPLE_RATE_TOO_HIGH, kQ15SampleRateTooHigh)                \
  X(INVALID_TRACKING_TIME, kInvalidTrackingTime)                    \
  X(Q15_NEEDS_EXTENDED_PRECISION, kQ15NeedsExtendedPrecision)      \
  X(INVALID_ANTI_WINDUP, kInvalidAntiWindup)                        \
  X(INVALID_DELAY_COMPENSATION, kInvalidDelayCompensation)

#define ADRC_C_CHECK_STATUS(c_name, cpp_name)                                                       \
  static_assert(static_cast<int>(ADRC_STATUS_##c_name) == static_cast<int>(adrc::Status::cpp_name), \
                "adrc.h: ADRC_STATUS_" #c_name " differs from adrc::Status::" #cpp_name);
ADRC_C_STATUSES(ADRC_C_CHECK_STATUS)
#undef ADRC_C_CHECK_STATUS

constexpr bool same_text(std::string_view a, std::string_view b) { return a == b; }
// The last code is the last C++ code: a code appended to adrc::Status (with its
// to_string() text) must be added to adrc.h too.
constexpr int kStatusCount = static_cast<int>(ADRC_STATUS_INVALID_DELAY_COMPENSATION) + 1;
static_assert(same_text(adrc::to_string(static_cast<adrc::Status>(kStatusCount)), "unknown status"),
              "adrc::Status has a code that adrc.h's adrc_status lacks");
static_assert(static_cast<int>(ADRC_STATUS_NOT_A_SET) >= kStatusCount, "ADRC_STATUS_NOT_A_SET clashes");
static_assert(static_cast<int>(ADRC_STATUS_NULL_POINTER) >= kStatusCount, "ADRC_STATUS_NULL_POINTER clashes");
static_assert(static_cast<int>(ADRC_STATUS_SET_VERSION_MISMATCH) >= kStatusCount,
              "ADRC_STATUS_SET_VERSION_MISMATCH clashes");

static_assert(static_cast<int>(ADRC_ANTI_WINDUP_TRACKING) == static_cast<int>(adrc::AntiWindup::kTracking));
static_assert(static_cast<int>(ADRC_ANTI_WINDUP_CLAMPING) == static_cast<int>(adrc::AntiWindup::kClamping));
static_assert(static_cast<int>(ADRC_ANTI_WINDUP_NONE) == static_cast<int>(adrc::AntiWindup::kNone));

// The extended-precision controllers of adrc_q15adrc1x ... adrc_q15pidf2x.
using Q15Adrc1x = adrc::Q15Adrc<1, adrc::Q15Precision::kExtended>;
using Q15Adrc2x = adrc::Q15Adrc<2, adrc::Q15Precision::kExtended>;
using Q15Pidf1x = adrc::Q15Pidf<1, adrc::Q15Precision::kExtended>;
using Q15Pidf2x = adrc::Q15Pidf<2, adrc::Q15Precision::kExtended>;

// The C types and their C++ types, one list per family and arithmetic
// (M(c_type, cpp_type)): every block of checks and C functions below is
// stamped out from these lists, so a type added to them gets all of them.
#define ADRC_C_FLOAT_ADRC_TYPES(M) M(adrc_adrc1f, adrc::Adrc1f) M(adrc_adrc2f, adrc::Adrc2f)
#define ADRC_C_FLOAT_PIDF_TYPES(M) M(adrc_pidf1f, adrc::Pidf1f) M(adrc_pidf2f, adrc::Pidf2f)
#define ADRC_C_Q15_ADRC_TYPES(M)                                                          \
  M(adrc_q15adrc1, adrc::Q15Adrc<1>) M(adrc_q15adrc2, adrc::Q15Adrc<2>) M(adrc_q15adrc1x, Q15Adrc1x) \
  M(adrc_q15adrc2x, Q15Adrc2x)
#define ADRC_C_Q15_PIDF_TYPES(M)                                                          \
  M(adrc_q15pidf1, adrc::Q15Pidf<1>) M(adrc_q15pidf2, adrc::Q15Pidf<2>) M(adrc_q15pidf1x, Q15Pidf1x) \
  M(adrc_q15pidf2x, Q15Pidf2x)
#define ADRC_C_FLOAT_TYPES(M) ADRC_C_FLOAT_ADRC_TYPES(M) ADRC_C_FLOAT_PIDF_TYPES(M)
#define ADRC_C_Q15_TYPES(M) ADRC_C_Q15_ADRC_TYPES(M) ADRC_C_Q15_PIDF_TYPES(M)
#define ADRC_C_TYPES(M) ADRC_C_FLOAT_TYPES(M) ADRC_C_Q15_TYPES(M)
/// The Q15 types of the standard precision: one per Q15 set type (the
/// extended ones take the same sets).
#define ADRC_C_Q15_SET_TYPES(M)                                                           \
  M(adrc_q15adrc1, adrc::Q15Adrc<1>) M(adrc_q15adrc2, adrc::Q15Adrc<2>) M(adrc_q15pidf1, adrc::Q15Pidf<1>) \
  M(adrc_q15pidf2, adrc::Q15Pidf<2>)

// ---- Storage: exactly the C++ objects ----------------------------------------------
// The storage holds the object: at least its size (the Q15 objects are
// smaller on the Cortex-M0+, whose gains take 3 bytes instead of 4) and its
// alignment.
template <typename Storage, typename Object>
constexpr bool same_layout() {
  return sizeof(Storage) >= sizeof(Object) && alignof(Storage) >= alignof(Object) &&
         std::is_trivially_destructible_v<Object> && std::is_trivially_copyable_v<Object>;
}
#define ADRC_C_CHECK_STORAGE(c_type, cpp_type)                                                   \
  static_assert(same_layout<c_type, cpp_type>(),                                                \
                "adrc.h: " #c_type " must hold " #cpp_type " (size and alignment)"              \
                " (update its ADRC_*_SIZE macro and the table in docs/c-api.md)");
ADRC_C_TYPES(ADRC_C_CHECK_STORAGE)
ADRC_C_CHECK_STORAGE(adrc_adrc1f_set, adrc::Designed<adrc::Adrc1f::Coefficients>)
ADRC_C_CHECK_STORAGE(adrc_adrc2f_set, adrc::Designed<adrc::Adrc2f::Coefficients>)
ADRC_C_CHECK_STORAGE(adrc_pidf1f_set, adrc::Designed<adrc::Pidf1f::Coefficients>)
ADRC_C_CHECK_STORAGE(adrc_pidf2f_set, adrc::Designed<adrc::Pidf2f::Coefficients>)
ADRC_C_CHECK_STORAGE(adrc_q15adrc1_set, adrc::Designed<adrc::Q15Adrc<1>::Coefficients>)
ADRC_C_CHECK_STORAGE(adrc_q15adrc2_set, adrc::Designed<adrc::Q15Adrc<2>::Coefficients>)
ADRC_C_CHECK_STORAGE(adrc_q15pidf1_set, adrc::Designed<adrc::Q15Pidf<1>::Coefficients>)
ADRC_C_CHECK_STORAGE(adrc_q15pidf2_set, adrc::Designed<adrc::Q15Pidf<2>::Coefficients>)
ADRC_C_CHECK_STORAGE(adrc_q15_limits, adrc::Designed<adrc::Q15Limits>)
#undef ADRC_C_CHECK_STORAGE

// The C storage is a union of a byte array and an alignment member; its
// address is the object's. reinterpret_cast + launder are how a C++ object
// in C-owned storage is reached (NOLINT: the C API's one purpose).
template <typename Object, typename Storage>
Object* object(Storage* s) {
  return std::launder(reinterpret_cast<Object*>(&s->opaque_));  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
}
template <typename Object, typename Storage>
const Object* object(const Storage* s) {
  return std::launder(reinterpret_cast<const Object*>(&s->opaque_));  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
}
/// A fresh (unconfigured) controller in the storage: placement new into the
/// caller's storage, no allocation and nothing to own (NOLINT: the check
/// takes every new for an allocation).
template <typename Object, typename Storage>
Object* construct(Storage* s) {
  return ::new (static_cast<void*>(&s->opaque_)) Object{};  // NOLINT(cppcoreguidelines-owning-memory)
}

using adrc::c::kSetMarker;
using adrc::c::store_set;

/// The set's bytes as the C++ value: ADRC_STATUS_OK, or (and `set`
/// untouched) ADRC_STATUS_NULL_POINTER, ADRC_STATUS_NOT_A_SET without the
/// marker, ADRC_STATUS_SET_VERSION_MISMATCH with another layout's tag.
template <typename Coefficients, typename SetStorage>
adrc_status load_set(const SetStorage* in, adrc::Designed<Coefficients>& set) {
  if (in == nullptr) return ADRC_STATUS_NULL_POINTER;
  std::array<unsigned char, sizeof(adrc::Designed<Coefficients>)> bytes{};
  std::memcpy(bytes.data(), &in->opaque_, bytes.size());
  if (bytes[1] != kSetMarker[0] || bytes[2] != kSetMarker[1]) return ADRC_STATUS_NOT_A_SET;
  if (bytes[3] != kSetMarker[2]) return ADRC_STATUS_SET_VERSION_MISMATCH;
  std::memcpy(&set, bytes.data(), bytes.size());
  return ADRC_STATUS_OK;
}

adrc_status to_c(adrc::Status s) { return static_cast<adrc_status>(s); }

adrc::AdrcDesign to_cpp(const adrc_design& d) {
  return {d.order, adrc::Seconds{d.settling_time_s}, adrc::ObserverFactor{d.observer_factor}, adrc::InputGain{d.b0}};
}
adrc::PidfGains to_cpp(const adrc_pidf_gains& g) {
  adrc::PidfGains out;
  out.kp = g.kp;
  out.ki = g.ki;
  out.kd = g.kd;
  out.tf_s = g.tf_s;
  out.d = g.d;
  out.b = g.b;
  return out;
}
adrc::Q15Scaling to_cpp(const adrc_q15_scaling& s) {
  return {adrc::YFullScale{s.y_full_scale}, adrc::UFullScale{s.u_full_scale}};
}
/// A C enum holds any int, and a C caller may pass one outside
/// adrc_anti_windup (7, 42): in C++ that value is outside the enum's range,
/// so it is read from its bytes as the int it is, never loaded as the enum.
/// The enum's own width: an int on most ABIs, one byte with the Arm EABI's
/// short enums (arm-none-eabi).
int raw_int(const adrc_anti_windup& a) {
  std::underlying_type_t<adrc_anti_windup> v{};
  static_assert(sizeof v == sizeof a, "the enum's bytes are its underlying type's");
  std::memcpy(&v, &a, sizeof v);
  return static_cast<int>(v);
}
/// False for a value outside adrc_anti_windup.
bool valid(const adrc_anti_windup& a) {
  const int v = raw_int(a);
  return v >= ADRC_ANTI_WINDUP_TRACKING && v <= ADRC_ANTI_WINDUP_NONE;
}
/// For a value valid() accepts.
adrc::AntiWindup to_cpp(const adrc_anti_windup& a) { return static_cast<adrc::AntiWindup>(raw_int(a)); }
adrc::OutputLimits<float> to_cpp(const adrc_limits_f& l) {
  adrc::OutputLimits<float> limits{l.u_min, l.u_max};
  limits.rate_per_s = l.rate_per_s;  // in float: PerSecond's double would cost soft-double code here
  return limits;
}
adrc::OutputLimits<double> to_cpp(const adrc_limits_d& l) {
  return {l.u_min, l.u_max, adrc::PerSecond{l.rate_per_s}};
}
/// For options whose anti-windup mode valid() accepts.
adrc::PidfOptions<float> to_cpp(const adrc_pidf_options_f& o) {
  adrc::PidfOptions<float> options;
  options.limits = to_cpp(o.limits);
  options.anti_windup = to_cpp(o.anti_windup);
  options.tracking_time_s = adrc::Seconds{o.tracking_time_s};
  return options;
}

/// True when every pointer is non-NULL.
template <typename... P>
bool all_given(const P*... p) {
  return ((p != nullptr) && ...);
}

// ---- The functions every controller shares ------------------------------------------
/// configure(set) on a fresh controller, which replaces the one in `c`
/// only when it accepts the set: a refused init leaves `c` as it was.
template <typename Object, typename Storage, typename Set>
adrc_status init_with(Storage* c, const Set& set) {
  if (c == nullptr) return ADRC_STATUS_NULL_POINTER;
  Object fresh{};
  const adrc::Status status = fresh.configure(set);
  if (status != adrc::Status::kOk) return to_c(status);
  *construct<Object>(c) = fresh;  // trivially copyable: the bytes of the accepted controller
  return ADRC_STATUS_OK;
}
template <typename Object, typename Storage, typename SetStorage>
adrc_status init_from_set(Storage* c, const SetStorage* s) {
  if (c == nullptr) return ADRC_STATUS_NULL_POINTER;
  adrc::Designed<typename Object::Coefficients> set;
  const adrc_status loaded = load_set(s, set);
  if (loaded != ADRC_STATUS_OK) return loaded;
  return init_with<Object>(c, set);
}
template <typename Object, typename Storage, typename SetStorage>
adrc_status apply(Storage* c, const SetStorage* s) {
  if (c == nullptr) return ADRC_STATUS_NULL_POINTER;
  adrc::Designed<typename Object::Coefficients> set;
  const adrc_status loaded = load_set(s, set);
  if (loaded != ADRC_STATUS_OK) return loaded;
  return to_c(object<Object>(c)->apply(set));
}

}  // namespace

// ---- The C functions ------------------------------------------------------------------
extern "C" {

const char* adrc_status_string(adrc_status status) {
  if (status == ADRC_STATUS_NOT_A_SET) return "not a coefficient set (fill it with a design function first)";
  if (status == ADRC_STATUS_NULL_POINTER) {
    return "a NULL pointer where a value is required (no limits: adrc_limits_f_none() or adrc_limits_d_none())";
  }
  if (status == ADRC_STATUS_SET_VERSION_MISMATCH) {
    return "a set of another library's set layout (ADRC_SET_LAYOUT_VERSION): design it again";
  }
  return adrc::to_string(static_cast<adrc::Status>(status));
}

adrc_limits_f adrc_limits_f_none(void) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  return {-inf, inf, inf};
}
adrc_limits_d adrc_limits_d_none(void) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {-inf, inf, inf};
}
adrc_status adrc_q15_limits_design(adrc_q15_limits* out, const adrc_limits_d* limits,
                                   const adrc_q15_scaling* scaling, double sample_period_s) {
  if (!all_given(out, limits, scaling)) return ADRC_STATUS_NULL_POINTER;
  return store_set(out, adrc::design_q15_limits(to_cpp(*limits), to_cpp(*scaling), adrc::Seconds{sample_period_s}));
}
adrc_pidf_options_f adrc_pidf_options_default(void) {
  return {adrc_limits_f_none(), ADRC_ANTI_WINDUP_TRACKING, 0.0};
}

// What every controller of a family has, for C type X and C++ type T.
#define ADRC_C_COMMON(X, T, Value, to_value, from_value)                                                     \
  adrc_status X##_init_from_set(X* ctrl, const X##_set* set) { return init_from_set<T>(ctrl, set); }             \
  adrc_status X##_apply(X* ctrl, const X##_set* set) { return apply<T>(ctrl, set); }                             \
  Value X##_step(X* ctrl, Value r, Value y) { return from_value(object<T>(ctrl)->step(to_value(r), to_value(y))); } \
  Value X##_step_ff(X* ctrl, Value r, Value y, Value u_ff) {                                                  \
    return from_value(object<T>(ctrl)->step(to_value(r), to_value(y), to_value(u_ff)));                       \
  }                                                                                                         \
  void X##_set_manual(X* ctrl, Value u_manual) { object<T>(ctrl)->set_manual(to_value(u_manual)); }                            \
  void X##_set_automatic(X* ctrl) { object<T>(ctrl)->set_automatic(); }                                          \
  bool X##_is_manual(const X* ctrl) { return object<T>(ctrl)->mode() == adrc::Mode::kManual; }                   \
  void X##_set_applied_command(X* ctrl, Value u_applied) { object<T>(ctrl)->set_applied_command(to_value(u_applied)); }         \
  Value X##_applied_command(const X* ctrl) { return from_value(object<T>(ctrl)->applied_command()); }        \
  bool X##_limited(const X* ctrl) { return object<T>(ctrl)->limited(); }

#define ADRC_C_SAME(v) (v)
#define ADRC_C_Q15_IN(v) adrc::Q15::from_raw(v)
#define ADRC_C_Q15_OUT(v) (v).raw()

#define ADRC_C_FLOAT(X, T)                                                                              \
  ADRC_C_COMMON(X, T, float, ADRC_C_SAME, ADRC_C_SAME)                                                  \
  adrc_status X##_set_limits(X* ctrl, const adrc_limits_f* limits) {                                       \
    if (!all_given(ctrl, limits)) return ADRC_STATUS_NULL_POINTER;                                         \
    return to_c(object<T>(ctrl)->set_limits(to_cpp(*limits)));                                             \
  }                                                                                                      \
  bool X##_fault(const X* ctrl) { return object<T>(ctrl)->fault(); }                                          \
  void X##_clear_fault(X* ctrl) { object<T>(ctrl)->clear_fault(); }

#define ADRC_C_Q15(X, T)                                             \
  ADRC_C_COMMON(X, T, int16_t, ADRC_C_Q15_IN, ADRC_C_Q15_OUT)        \
  bool X##_saturated(const X* ctrl) { return object<T>(ctrl)->saturated(); } \
  void X##_clear_saturation(X* ctrl) { object<T>(ctrl)->clear_saturation(); } \
  adrc_status X##_set_limits(X* ctrl, const adrc_q15_limits* limits) {     \
    if (ctrl == nullptr) return ADRC_STATUS_NULL_POINTER;                  \
    adrc::Designed<adrc::Q15Limits> set;                                   \
    const adrc_status loaded = load_set(limits, set);                      \
    if (loaded != ADRC_STATUS_OK) return loaded;                           \
    return to_c(object<T>(ctrl)->set_limits(set));                        \
  }                                                                        \
  adrc_status X##_set_limits_q15(X* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step) { \
    if (ctrl == nullptr) return ADRC_STATUS_NULL_POINTER;                  \
    adrc::Q15Limits limits;                                                \
    limits.u_min = u_min;                                                  \
    limits.u_max = u_max;                                                  \
    limits.max_step = max_step;                                            \
    return to_c(object<T>(ctrl)->set_limits(limits));                     \
  }

// ---- Float ADRC ----
#define ADRC_C_FLOAT_ADRC(X, T)                                                                                   \
  ADRC_C_FLOAT(X, T)                                                                                              \
  adrc_status X##_design(X##_set* set, const adrc_design* design, double sample_period_s,                         \
                         const adrc_limits_f* limits) {                                                           \
    if (!all_given(set, design, limits)) return ADRC_STATUS_NULL_POINTER;                                         \
    return store_set(set, T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*limits)));           \
  }                                                                                                               \
  adrc_status X##_init(X* ctrl, const adrc_design* design, double sample_period_s, const adrc_limits_f* limits) { \
    if (!all_given(ctrl, design, limits)) return ADRC_STATUS_NULL_POINTER;                                        \
    return init_with<T>(ctrl, T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*limits)));       \
  }
ADRC_C_FLOAT_ADRC_TYPES(ADRC_C_FLOAT_ADRC)

// ---- Float PIDF ----
// The options' pointer and anti-windup mode checked before anything is designed.
#define ADRC_C_OPTIONS_OK(options)                                 \
  if (options == nullptr) return ADRC_STATUS_NULL_POINTER;         \
  if (!valid(options->anti_windup)) return ADRC_STATUS_INVALID_ANTI_WINDUP;
#define ADRC_C_FLOAT_PIDF(X, T)                                                                             \
  ADRC_C_FLOAT(X, T)                                                                                        \
  adrc_status X##_design(X##_set* set, const adrc_design* design, double sample_period_s,                   \
                         const adrc_pidf_options_f* options) {                                              \
    if (!all_given(set, design)) return ADRC_STATUS_NULL_POINTER;                                           \
    ADRC_C_OPTIONS_OK(options)                                                                              \
    return store_set(set, T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*options)));    \
  }                                                                                                         \
  adrc_status X##_design_gains(X##_set* set, const adrc_pidf_gains* gains, double sample_period_s,          \
                               const adrc_pidf_options_f* options) {                                        \
    if (!all_given(set, gains)) return ADRC_STATUS_NULL_POINTER;                                            \
    ADRC_C_OPTIONS_OK(options)                                                                              \
    return store_set(set, T::design(to_cpp(*gains), adrc::Seconds{sample_period_s}, to_cpp(*options)));     \
  }                                                                                                         \
  adrc_status X##_init(X* ctrl, const adrc_design* design, double sample_period_s,                          \
                       const adrc_pidf_options_f* options) {                                                \
    if (!all_given(ctrl, design)) return ADRC_STATUS_NULL_POINTER;                                          \
    ADRC_C_OPTIONS_OK(options)                                                                              \
    return init_with<T>(ctrl, T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*options))); \
  }                                                                                                         \
  adrc_status X##_init_gains(X* ctrl, const adrc_pidf_gains* gains, double sample_period_s,                 \
                             const adrc_pidf_options_f* options) {                                          \
    if (!all_given(ctrl, gains)) return ADRC_STATUS_NULL_POINTER;                                           \
    ADRC_C_OPTIONS_OK(options)                                                                              \
    return init_with<T>(ctrl, T::design(to_cpp(*gains), adrc::Seconds{sample_period_s}, to_cpp(*options)));  \
  }                                                                                                         \
  void X##_preset(X* ctrl, float u) { object<T>(ctrl)->preset(u); }
ADRC_C_FLOAT_PIDF_TYPES(ADRC_C_FLOAT_PIDF)

// ---- Q15 ADRC ----
#define ADRC_C_Q15_ADRC(X, T)                                                                                          \
  ADRC_C_Q15(X, T)                                                                                                     \
  adrc_status X##_design(X##_set* set, const adrc_design* design, double sample_period_s,                              \
                         const adrc_q15_scaling* scaling, const adrc_limits_d* limits) {                               \
    if (!all_given(set, design, scaling, limits)) return ADRC_STATUS_NULL_POINTER;                                     \
    return store_set(set,                                                                                              \
                     T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*scaling), to_cpp(*limits)));   \
  }                                                                                                                    \
  adrc_status X##_init(X* ctrl, const adrc_design* design, double sample_period_s, const adrc_q15_scaling* scaling,    \
                       const adrc_limits_d* limits) {                                                                  \
    if (!all_given(ctrl, design, scaling, limits)) return ADRC_STATUS_NULL_POINTER;                                    \
    return init_with<T>(ctrl,                                                                                          \
                        T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*scaling), to_cpp(*limits))); \
  }
ADRC_C_Q15_ADRC_TYPES(ADRC_C_Q15_ADRC)

// ---- Q15 PIDF ----
#define ADRC_C_Q15_PIDF(X, T)                                                                                          \
  ADRC_C_Q15(X, T)                                                                                                     \
  adrc_status X##_design(X##_set* set, const adrc_design* design, double sample_period_s,                              \
                         const adrc_q15_scaling* scaling, const adrc_limits_d* limits, adrc_anti_windup anti_windup) { \
    if (!all_given(set, design, scaling, limits)) return ADRC_STATUS_NULL_POINTER;                                     \
    if (!valid(anti_windup)) return ADRC_STATUS_INVALID_ANTI_WINDUP;                                                   \
    return store_set(set, T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*scaling),                \
                                    to_cpp(*limits), to_cpp(anti_windup)));                                            \
  }                                                                                                                    \
  adrc_status X##_design_gains(X##_set* set, const adrc_pidf_gains* gains, double sample_period_s,                     \
                               const adrc_q15_scaling* scaling, const adrc_limits_d* limits,                           \
                               adrc_anti_windup anti_windup) {                                                         \
    if (!all_given(set, gains, scaling, limits)) return ADRC_STATUS_NULL_POINTER;                                      \
    if (!valid(anti_windup)) return ADRC_STATUS_INVALID_ANTI_WINDUP;                                                   \
    return store_set(set, T::design(to_cpp(*gains), adrc::Seconds{sample_period_s}, to_cpp(*scaling),                 \
                                    to_cpp(*limits), to_cpp(anti_windup)));                                            \
  }                                                                                                                    \
  adrc_status X##_init(X* ctrl, const adrc_design* design, double sample_period_s, const adrc_q15_scaling* scaling,    \
                       const adrc_limits_d* limits, adrc_anti_windup anti_windup) {                                    \
    if (!all_given(ctrl, design, scaling, limits)) return ADRC_STATUS_NULL_POINTER;                                    \
    if (!valid(anti_windup)) return ADRC_STATUS_INVALID_ANTI_WINDUP;                                                   \
    return init_with<T>(ctrl, T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*scaling),             \
                                        to_cpp(*limits), to_cpp(anti_windup)));                                        \
  }                                                                                                                    \
  adrc_status X##_init_gains(X* ctrl, const adrc_pidf_gains* gains, double sample_period_s,                            \
                             const adrc_q15_scaling* scaling, const adrc_limits_d* limits,                             \
                             adrc_anti_windup anti_windup) {                                                           \
    if (!all_given(ctrl, gains, scaling, limits)) return ADRC_STATUS_NULL_POINTER;                                     \
    if (!valid(anti_windup)) return ADRC_STATUS_INVALID_ANTI_WINDUP;                                                   \
    return init_with<T>(ctrl, T::design(to_cpp(*gains), adrc::Seconds{sample_period_s}, to_cpp(*scaling),              \
                                        to_cpp(*limits), to_cpp(anti_windup)));                                        \
  }                                                                                                                    \
  adrc_status X##_design_tracking(X##_set* set, const adrc_design* design, double sample_period_s,                     \
                                  const adrc_q15_scaling* scaling, const adrc_limits_d* limits,                        \
                                  adrc_anti_windup anti_windup, double tracking_time_s) {                              \
    if (!all_given(set, design, scaling, limits)) return ADRC_STATUS_NULL_POINTER;                                     \
    if (!valid(anti_windup)) return ADRC_STATUS_INVALID_ANTI_WINDUP;                                                   \
    return store_set(set, T::design(to_cpp(*design), adrc::Seconds{sample_period_s}, to_cpp(*scaling),                \
                                    to_cpp(*limits), to_cpp(anti_windup), adrc::Seconds{tracking_time_s}));            \
  }                                                                                                                    \
  adrc_status X##_design_gains_tracking(X##_set* set, const adrc_pidf_gains* gains, double sample_period_s,            \
                                        const adrc_q15_scaling* scaling, const adrc_limits_d* limits,                  \
                                        adrc_anti_windup anti_windup, double tracking_time_s) {                        \
    if (!all_given(set, gains, scaling, limits)) return ADRC_STATUS_NULL_POINTER;                                      \
    if (!valid(anti_windup)) return ADRC_STATUS_INVALID_ANTI_WINDUP;                                                   \
    return store_set(set, T::design(to_cpp(*gains), adrc::Seconds{sample_period_s}, to_cpp(*scaling),                 \
                                    to_cpp(*limits), to_cpp(anti_windup), adrc::Seconds{tracking_time_s}));            \
  }                                                                                                                    \
  void X##_preset(X* ctrl, int16_t u) { object<T>(ctrl)->preset(adrc::Q15::from_raw(u)); }
ADRC_C_Q15_PIDF_TYPES(ADRC_C_Q15_PIDF)

// Which precision a set needs (the set's bytes as the C++ set; false without the marker).
#define ADRC_C_SET_EXTENDED(X, T)                                                       \
  bool X##_set_extended(const X##_set* set) {                                          \
    adrc::Designed<typename T::Coefficients> d;                                        \
    return load_set(set, d) == ADRC_STATUS_OK && d.coefficients.precision == adrc::Q15Precision::kExtended; \
  }
ADRC_C_Q15_SET_TYPES(ADRC_C_SET_EXTENDED)

}  // extern "C"

// NOLINTEND(cppcoreguidelines-macro-usage, bugprone-macro-parentheses)

// ---- Mailboxes (adrc/mailbox.h): adrc::Mailbox in C storage -------------------------
// Appended as a block of its own: the C API above is unchanged by it.
// NOLINTBEGIN(cppcoreguidelines-macro-usage, bugprone-macro-parentheses)
#include "adrc/mailbox.h"
#include "adrc/published.hpp"

namespace {

template <typename Ctrl>
using CMailbox = adrc::Mailbox<Ctrl>;

#define ADRC_C_CHECK_MAILBOX(c_type, cpp_type)                                                       \
  static_assert(same_layout<c_type##_mailbox, CMailbox<cpp_type>>(),                                \
                "adrc/mailbox.h: " #c_type "_mailbox must hold adrc::Mailbox<" #cpp_type ">"        \
                " (update ADRC_MAILBOX_SIZE and docs/c-api.md)");
ADRC_C_TYPES(ADRC_C_CHECK_MAILBOX)
#undef ADRC_C_CHECK_MAILBOX

template <typename Ctrl, typename MailStorage, typename SetStorage>
adrc_status publish_set(MailStorage* m, const SetStorage* s) {
  if (m == nullptr) return ADRC_STATUS_NULL_POINTER;
  adrc::Designed<typename Ctrl::Coefficients> set;
  const adrc_status loaded = load_set(s, set);
  if (loaded != ADRC_STATUS_OK) return loaded;
  return to_c(object<CMailbox<Ctrl>>(m)->publish_set(set));
}

/// The limits as set_limits() takes them, with set_limits()'s refusals
/// that need no controller state.
bool limits_of(const adrc_limits_f* in, adrc::OutputLimits<float>& out, adrc_status& status) {
  if (in == nullptr) {
    status = ADRC_STATUS_NULL_POINTER;
    return false;
  }
  out = to_cpp(*in);
  status = to_c(adrc::validate(out));
  return status == ADRC_STATUS_OK;
}
bool limits_of(const adrc_q15_limits* in, adrc::Q15Limits& out, adrc_status& status) {
  adrc::Designed<adrc::Q15Limits> d;
  status = load_set(in, d);
  if (status != ADRC_STATUS_OK) return false;
  status = to_c(d.status);
  if (status == ADRC_STATUS_OK && !(d.coefficients.u_min < d.coefficients.u_max)) status = ADRC_STATUS_INVALID_LIMITS;
  out = d.coefficients;
  return status == ADRC_STATUS_OK;
}

template <typename Ctrl, typename MailStorage, typename LimitsStorage>
adrc_status publish_limits(MailStorage* m, const LimitsStorage* l) {
  if (m == nullptr) return ADRC_STATUS_NULL_POINTER;
  typename CMailbox<Ctrl>::Limits limits{};
  adrc_status status = ADRC_STATUS_OK;
  if (!limits_of(l, limits, status)) return status;
  object<CMailbox<Ctrl>>(m)->publish_limits(limits);
  return ADRC_STATUS_OK;
}

template <typename Ctrl, typename MailStorage, typename SetStorage, typename LimitsStorage>
adrc_status publish_set_and_limits(MailStorage* m, const SetStorage* s, const LimitsStorage* l) {
  if (m == nullptr) return ADRC_STATUS_NULL_POINTER;
  adrc::Designed<typename Ctrl::Coefficients> set;
  const adrc_status loaded = load_set(s, set);
  if (loaded != ADRC_STATUS_OK) return loaded;
  typename CMailbox<Ctrl>::Limits limits{};
  adrc_status status = ADRC_STATUS_OK;
  if (!limits_of(l, limits, status)) return status;
  return to_c(object<CMailbox<Ctrl>>(m)->publish_set(set, limits));
}

}  // namespace

extern "C" {
#define ADRC_C_MAILBOX(X, T, Value, to_value, Limits)                                                        \
  void X##_mailbox_init(X##_mailbox* mailbox) { construct<CMailbox<T>>(mailbox); }                           \
  adrc_status X##_publish_set(X##_mailbox* mailbox, const X##_set* set) { return publish_set<T>(mailbox, set); } \
  adrc_status X##_publish_set_and_limits(X##_mailbox* mailbox, const X##_set* set, const Limits* limits) {    \
    return publish_set_and_limits<T>(mailbox, set, limits);                                                   \
  }                                                                                                         \
  adrc_status X##_publish_limits(X##_mailbox* mailbox, const Limits* limits) {                               \
    return publish_limits<T>(mailbox, limits);                                                                \
  }                                                                                                         \
  void X##_publish_manual(X##_mailbox* mailbox, Value u_manual) {                                            \
    object<CMailbox<T>>(mailbox)->publish_manual(to_value(u_manual));                                         \
  }                                                                                                         \
  void X##_publish_automatic(X##_mailbox* mailbox) { object<CMailbox<T>>(mailbox)->publish_automatic(); }     \
  bool X##_publication_pending(const X##_mailbox* mailbox) { return object<CMailbox<T>>(mailbox)->pending(); } \
  bool X##_take(X* ctrl, X##_mailbox* mailbox) { return object<CMailbox<T>>(mailbox)->take(*object<T>(ctrl)); } \
  adrc_status X##_take_status(const X##_mailbox* mailbox) {                                                  \
    if (mailbox == nullptr) return ADRC_STATUS_NULL_POINTER;                                                  \
    return to_c(object<CMailbox<T>>(mailbox)->take_status());                                                 \
  }

#define ADRC_C_FLOAT_MAILBOX(X, T) ADRC_C_MAILBOX(X, T, float, ADRC_C_SAME, adrc_limits_f)
#define ADRC_C_Q15_MAILBOX(X, T) ADRC_C_MAILBOX(X, T, int16_t, ADRC_C_Q15_IN, adrc_q15_limits)
ADRC_C_FLOAT_TYPES(ADRC_C_FLOAT_MAILBOX)
ADRC_C_Q15_TYPES(ADRC_C_Q15_MAILBOX)
#undef ADRC_C_FLOAT_MAILBOX
#undef ADRC_C_Q15_MAILBOX
#undef ADRC_C_MAILBOX

// ---- Plausible measurements ----
#define ADRC_C_FLOAT_RANGE(X, T)                                                  \
  adrc_status X##_set_measurement_range(X* ctrl, float y_min, float y_max) {      \
    if (ctrl == nullptr) return ADRC_STATUS_NULL_POINTER;                         \
    return to_c(object<T>(ctrl)->set_measurement_range(y_min, y_max));            \
  }
ADRC_C_FLOAT_TYPES(ADRC_C_FLOAT_RANGE)
#undef ADRC_C_FLOAT_RANGE
#define ADRC_C_Q15_RANGE(X, T)                                                                     \
  adrc_status X##_set_measurement_range(X* ctrl, int16_t y_min, int16_t y_max) {                   \
    if (ctrl == nullptr) return ADRC_STATUS_NULL_POINTER;                                          \
    return to_c(object<T>(ctrl)->set_measurement_range(adrc::Q15::from_raw(y_min), adrc::Q15::from_raw(y_max))); \
  }                                                                                                \
  bool X##_fault(const X* ctrl) { return object<T>(ctrl)->fault(); }                               \
  void X##_clear_fault(X* ctrl) { object<T>(ctrl)->clear_fault(); }
ADRC_C_Q15_TYPES(ADRC_C_Q15_RANGE)
#undef ADRC_C_Q15_RANGE
}  // extern "C"
#undef ADRC_C_FLOAT_ADRC_TYPES
#undef ADRC_C_FLOAT_PIDF_TYPES
#undef ADRC_C_Q15_ADRC_TYPES
#undef ADRC_C_Q15_PIDF_TYPES
#undef ADRC_C_FLOAT_TYPES
#undef ADRC_C_Q15_TYPES
#undef ADRC_C_TYPES
#undef ADRC_C_Q15_SET_TYPES
// NOLINTEND(cppcoreguidelines-macro-usage, bugprone-macro-parentheses)
