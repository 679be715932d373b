// bench/firmware/step_footprint.hpp: code and stack size of each step path,
// taken from the linked image. The build links the benchmark twice with the
// same object file: first with step_footprint_placeholder.cpp (all zero), then
// with step_footprint.cpp, which step_footprint.cmake generates from that first
// image (symbol sizes from nm, calls from objdump, stack from the .su files)
// and checks again on the final image.
#pragma once

#include <cstdint>

#ifndef ADRC_BENCH_DOUBLE
#error "ADRC_BENCH_DOUBLE (0 or 1) is defined by bench/firmware/CMakeLists.txt"
#endif

namespace adrc::bench {

struct StepFootprint {
  const char* name;           ///< "adrc1_float": the function adrc_bench_step_<name>
  std::uint32_t code_bytes;   ///< sizes of the step function and every function it calls
  std::uint32_t stack_bytes;  ///< deepest stack along those calls (.su, else disassembly)
};

/// 4 float, 15 Q15 (7 run time, 7 compile time, the reference), the
/// delay-aware ADRC's 2 float and 2 Q15, 4 more with the double paths
/// (ADRC_BENCH_DOUBLE).
inline constexpr int kStepPaths = ADRC_BENCH_DOUBLE ? 27 : 23;
extern const StepFootprint kStepFootprints[kStepPaths];

}  // namespace adrc::bench
