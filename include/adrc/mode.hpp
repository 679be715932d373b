// adrc/mode.hpp: automatic and manual operation of a controller.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <cstdint>

namespace adrc {

/// Operating mode. In kManual a controller applies the manual command and
/// tracks the plant, so that the switch back to kAutomatic is bumpless.
enum class Mode : std::uint8_t { kAutomatic, kManual };

}  // namespace adrc
