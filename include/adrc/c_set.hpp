// adrc/c_set.hpp: the C++ side of the C API's coefficient sets
// (adrc/adrc.h). A C set (adrc_adrc1f_set, ..., adrc_q15pidf2_set) holds the
// bytes of the C++ adrc::Designed<Coefficients> of its controller, plus a
// marker in the padding after the status byte: two bytes that say "a set",
// then the set layout's version tag ADRC_SET_LAYOUT_VERSION (adrc/version.h).
// A zero-initialised set carries no marker and every C function refuses it
// (ADRC_STATUS_NOT_A_SET); a set of another layout carries another tag
// (ADRC_STATUS_SET_VERSION_MISMATCH).
//
// store_set() is the one routine that writes a C set: the C API's
// X_design() functions (src/adrc_c.cpp) call it with a set designed at run
// time, and the build-time sets that `adrc tune --emit c` generates call it
// with a constexpr set (a C++ source compiled by the firmware's own compiler:
// the compiler computes the set for the core it compiles for, and the image
// runs no design code; docs/c-api.md, "Coefficient sets: at start-up, at
// build time, at run time"). No heap, no exceptions, no double arithmetic.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "adrc/adrc.h"
#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/status.hpp"

namespace adrc::c {

/// The C++ coefficients a C set holds: SetOf<adrc_adrc1f_set>::Coefficients
/// is adrc::Adrc1f::Coefficients, and so on. The Q15 sets serve both
/// precisions (adrc_q15adrc1 and adrc_q15adrc1x take adrc_q15adrc1_set).
template <typename SetStorage>
struct SetOf;
template <>
struct SetOf<adrc_adrc1f_set> {
  using Coefficients = Adrc1f::Coefficients;
};
template <>
struct SetOf<adrc_adrc2f_set> {
  using Coefficients = Adrc2f::Coefficients;
};
template <>
struct SetOf<adrc_pidf1f_set> {
  using Coefficients = Pidf1f::Coefficients;
};
template <>
struct SetOf<adrc_pidf2f_set> {
  using Coefficients = Pidf2f::Coefficients;
};
template <>
struct SetOf<adrc_q15adrc1_set> {
  using Coefficients = Q15Adrc<1>::Coefficients;
};
template <>
struct SetOf<adrc_q15adrc2_set> {
  using Coefficients = Q15Adrc<2>::Coefficients;
};
template <>
struct SetOf<adrc_q15pidf1_set> {
  using Coefficients = Q15Pidf<1>::Coefficients;
};
template <>
struct SetOf<adrc_q15pidf2_set> {
  using Coefficients = Q15Pidf<2>::Coefficients;
};
/// Q15 limits made from limits in units of u (adrc_q15_limits_design()).
template <>
struct SetOf<adrc_q15_limits> {
  using Coefficients = Q15Limits;
};

/// The set marker, at bytes 1..3 of a set (the padding between Designed's
/// one-byte status at offset 0 and its coefficients).
inline constexpr std::array<unsigned char, 3> kSetMarker = {0xAD, 0x5C, ADRC_SET_LAYOUT_VERSION};
static_assert(ADRC_SET_LAYOUT_VERSION > 0 && ADRC_SET_LAYOUT_VERSION < 256 && ADRC_SET_LAYOUT_VERSION != 0xC5,
              "the tag is one byte, and 0xC5 was the third byte of the untagged marker");

/// Writes `set` into the C set `out`, with the marker: ADRC_STATUS_OK. A
/// NULL `out` (ADRC_STATUS_NULL_POINTER) or a set whose status is not kOk
/// (that status) writes nothing. Only the C set type that holds
/// `Coefficients` compiles. O(1): two copies of the set's bytes.
template <typename SetStorage, typename Coefficients>
[[nodiscard]] adrc_status store_set(SetStorage* out, const Designed<Coefficients>& set) {
  using D = Designed<Coefficients>;
  static_assert(std::is_same_v<typename SetOf<SetStorage>::Coefficients, Coefficients>,
                "this C set type holds another controller's coefficients");
  static_assert(std::is_standard_layout_v<D> && std::is_trivially_copyable_v<D> &&
                    offsetof(D, coefficients) >= 1 + kSetMarker.size(),
                "no room for the set marker");
  static_assert(sizeof(Status) == 1 && sizeof(SetStorage) >= sizeof(D) && alignof(SetStorage) >= alignof(D),
                "the C set cannot hold the C++ set");
  if (out == nullptr) return ADRC_STATUS_NULL_POINTER;
  if (set.status != Status::kOk) return static_cast<adrc_status>(set.status);
  std::array<unsigned char, sizeof(D)> bytes{};
  std::memcpy(bytes.data(), &set, sizeof set);
  for (std::size_t i = 0; i < kSetMarker.size(); ++i) bytes[1 + i] = kSetMarker[i];
  std::memcpy(&out->opaque_, bytes.data(), bytes.size());
  return ADRC_STATUS_OK;
}

}  // namespace adrc::c
