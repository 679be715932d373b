// The float controllers' two load paths give the same bits: this image is
// built twice, once as it ships (on a Thumb-2 core with a single-precision
// FPU, the fast path's blocks loaded with one VLDM: internal/vfp_block.hpp)
// and once with ADRC_PORTABLE_FLOAT_PATH=1 (plain C++, no inline assembly).
// Each runs Adrc and Pidf, order 1 and 2, over pseudo-random designs and
// inputs (with limits reached, rate limits, manual mode, feed-forward and
// non-finite inputs, so that the fast path and the general path both run) and
// prints one FNV-1a hash of every command's and state's bits per controller.
// run_and_compare.cmake runs both images and requires the same lines.
#include <cstdint>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "target_check.hpp"

#ifndef ADRC_FLOAT_PATHS_EXPECT_PORTABLE
#error "define ADRC_FLOAT_PATHS_EXPECT_PORTABLE to 0 or 1 (tests/target/CMakeLists.txt)"
#endif

namespace {

using adrc::target_test::float_bits;
namespace sh = adrc::board::semihosting;

// Which path this image runs, checked at compile time: the build really
// switched the assembly off (portable) or kept it (fast).
template <int Order>
using AdrcGated = adrc::internal::GatedBlock<float, adrc::internal::AdrcBlock<float, Order>>;
constexpr bool kFast1 = adrc::internal::kVfpBlock<2, float, AdrcGated<1>>;
constexpr bool kFast2 = adrc::internal::kVfpBlock<2, float, AdrcGated<2>>;
static_assert(kFast1 == !ADRC_FLOAT_PATHS_EXPECT_PORTABLE && kFast2 == !ADRC_FLOAT_PATHS_EXPECT_PORTABLE,
              "the image runs the load path its name says");

/// The same sequence in both images.
using Random = adrc::target_test::Xorshift32;

struct Hash {
  std::uint32_t h = 2166136261u;
  void add(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      h ^= (v >> (8 * i)) & 0xFFu;
      h *= 16777619u;
    }
  }
  void add(float f) { add(float_bits(f)); }
};

constexpr int kDesigns = 24;
constexpr int kTicks = 400;

/// One controller type over kDesigns designs: returns the hash and counts
/// the designs that configured.
template <typename Ctrl, int Order, typename Configure>
std::uint32_t run(Random& rnd, int& configured, Configure&& configure) {
  Hash hash;
  for (int d = 0; d < kDesigns; ++d) {
    const adrc::AdrcDesign design{Order, adrc::Seconds{rnd.uniform(0.3, 4.0)},
                                  adrc::ObserverFactor{rnd.uniform(3.0, 12.0)},
                                  adrc::InputGain{rnd.uniform(0.3, 30.0) * (rnd.chance(5) ? -1.0 : 1.0)}};
    const double h = rnd.uniform(2e-4, 5e-3);
    const float bound = static_cast<float>(rnd.uniform(0.5, 6.0));
    const bool rate = rnd.chance(4);
    const adrc::OutputLimits<float> limits =
        rate ? adrc::OutputLimits<float>(-bound, bound, adrc::PerSecond{rnd.uniform(50.0, 2000.0)})
             : adrc::OutputLimits<float>(-bound, bound);
    Ctrl c;
    if (configure(c, design, adrc::Seconds{h}, limits) != adrc::Status::kOk) continue;
    ++configured;
    float y = static_cast<float>(rnd.uniform(-1.0, 1.0));
    float r = 0.0F;
    for (int k = 0; k < kTicks; ++k) {
      if (rnd.chance(60)) r = static_cast<float>(rnd.uniform(-2.0, 2.0));
      y += static_cast<float>(rnd.uniform(-0.02, 0.02)) + 0.01F * (r - y);
      if (rnd.chance(150)) c.set_manual(static_cast<float>(rnd.uniform(-bound, bound)));
      if (c.mode() == adrc::Mode::kManual && rnd.chance(20)) c.set_automatic();
      float u;
      if (rnd.chance(200)) {
        u = c.step(r, __builtin_nanf(""));
      } else if (rnd.chance(3)) {
        u = c.step(r, y, static_cast<float>(rnd.uniform(-0.5, 0.5)));
      } else {
        u = c.step(r, y);
      }
      hash.add(u);
      hash.add(c.applied_command());
      hash.add(static_cast<std::uint32_t>(c.fault()));
      if (c.fault()) c.clear_fault();
    }
  }
  return hash.h;
}

void report(const char* name, std::uint32_t hash) {
  sh::write("FLOAT_PATHS ");
  sh::write(name);
  sh::write(" hash=");
  sh::write_hex(hash);
  sh::write("\n");
}

}  // namespace

int main() {
  using namespace adrc::target_test;
  Random rnd;
  int configured = 0;
  const auto adrc_configure = [](auto& c, const adrc::AdrcDesign& d, adrc::Seconds h,
                                 const adrc::OutputLimits<float>& lim) { return c.configure(d, h, lim); };
  const auto pidf_configure = [](auto& c, const adrc::AdrcDesign& d, adrc::Seconds h,
                                 const adrc::OutputLimits<float>& lim) {
    adrc::PidfOptions<float> options;
    options.limits = lim;
    return c.configure(d, h, options);
  };
  report("adrc1", run<adrc::Adrc1f, 1>(rnd, configured, adrc_configure));
  report("adrc2", run<adrc::Adrc2f, 2>(rnd, configured, adrc_configure));
  report("pidf1", run<adrc::Pidf1f, 1>(rnd, configured, pidf_configure));
  report("pidf2", run<adrc::Pidf2f, 2>(rnd, configured, pidf_configure));
  sh::write("FLOAT_PATHS designs=");
  sh::write_int(configured);
  sh::write("\n");
  sh::write(ADRC_FLOAT_PATHS_EXPECT_PORTABLE ? "path: portable\n" : "path: fast (VLDM)\n");
  // Most designs configure (a refused one is skipped in both images alike).
  check(configured >= 3 * kDesigns, "at least three quarters of the random designs configure");
  return finish("float_paths_target_test");
}
