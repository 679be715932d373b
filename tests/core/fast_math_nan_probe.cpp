// Built with fast-math flags by tests/core/check_fast_math.cmake (not by the
// normal build): feeds one NaN measurement, then 1000 good ones, to every
// float and double controller (Adrc, Pidf, PidfExact, order 1 and 2, with and
// without output limits), and checks that the NaN raised fault(), that the
// command was held, and that every command stayed finite and inside the
// limits. Exit status 0 when every check passed; one line per failure.
//
// Under -ffast-math -fno-finite-math-only this must pass (the headers accept
// that combination). Without the headers' finite-math guard, built with plain
// -ffast-math, it fails: fault() stays false and the commands are NaN from
// the bad tick on.
#include <cstdio>
#include <cstring>
#include <limits>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"

namespace {

int g_failures = 0;

void expect(bool ok, const char* controller, const char* what) {
  if (!ok) {
    ++g_failures;
    std::printf("FAIL %s: %s\n", controller, what);
  }
}

// Finite by its bits, so that no flag can fold the test away.
template <typename T>
bool finite_bits(T x) {
  if constexpr (sizeof(T) == 4) {
    unsigned int u = 0;
    std::memcpy(&u, &x, sizeof u);
    return ((u >> 23) & 0xFFU) != 0xFFU;
  } else {
    unsigned long long u = 0;
    std::memcpy(&u, &x, sizeof u);
    return ((u >> 52) & 0x7FFU) != 0x7FFU;
  }
}

template <typename Ctrl, typename T>
void probe(const char* name, Ctrl& ctrl, adrc::Status configured, T u_min, T u_max) {
  expect(configured == adrc::Status::kOk, name, "configure");
  // First-order plant y' = -y + u, explicit Euler at h = 1 ms.
  T y = T(0);
  T u = T(0);
  for (int k = 0; k < 200; ++k) {
    u = ctrl.step(T(1), y);
    y += T(0.001) * (u - y);
  }
  expect(!ctrl.fault(), name, "fault before the NaN");
  const T held = u;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T u_bad = ctrl.step(T(1), nan);
  expect(ctrl.fault(), name, "fault() not raised by a NaN measurement");
  expect(finite_bits(u_bad), name, "command NaN on the bad tick");
  expect(finite_bits(u_bad) && u_bad == held, name, "command not held on the bad tick");
  bool all_finite = true;
  bool all_inside = true;
  for (int k = 0; k < 1000; ++k) {
    u = ctrl.step(T(1), y);
    y += T(0.001) * (u - y);
    all_finite = all_finite && finite_bits(u) && finite_bits(ctrl.applied_command());
    all_inside = all_inside && u >= u_min && u <= u_max;
  }
  expect(all_finite, name, "a NaN or infinite command in the 1000 ticks after the NaN");
  expect(all_inside, name, "a command outside the limits in the 1000 ticks after the NaN");
}

template <typename T, int N>
void probe_all(const char* adrc_name, const char* pidf_name, const char* exact_name) {
  const adrc::AdrcDesign design =
      N == 1 ? adrc::AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
             : adrc::AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const adrc::OutputLimits<T> limits{T(-6), T(6)};
  {
    adrc::Adrc<T, N> c;
    probe(adrc_name, c, c.configure(design, adrc::Seconds{1e-3}, limits), limits.u_min, limits.u_max);
    adrc::Adrc<T, N> unlimited;
    probe(adrc_name, unlimited, unlimited.configure(design, adrc::Seconds{1e-3}), -std::numeric_limits<T>::max(),
          std::numeric_limits<T>::max());
  }
  {
    adrc::Pidf<T, N> c;
    adrc::PidfOptions<T> options;
    options.limits = limits;
    probe(pidf_name, c, c.configure(design, adrc::Seconds{1e-3}, options), limits.u_min, limits.u_max);
    adrc::Pidf<T, N> unlimited;
    probe(pidf_name, unlimited, unlimited.configure(design, adrc::Seconds{1e-3}), -std::numeric_limits<T>::max(),
          std::numeric_limits<T>::max());
  }
  {
    adrc::PidfExact<T, N> c;
    probe(exact_name, c, c.configure(design, adrc::Seconds{1e-3}, limits), limits.u_min, limits.u_max);
  }
}

}  // namespace

int main() {
  probe_all<float, 1>("Adrc<float, 1>", "Pidf<float, 1>", "PidfExact<float, 1>");
  probe_all<float, 2>("Adrc<float, 2>", "Pidf<float, 2>", "PidfExact<float, 2>");
  probe_all<double, 1>("Adrc<double, 1>", "Pidf<double, 1>", "PidfExact<double, 1>");
  probe_all<double, 2>("Adrc<double, 2>", "Pidf<double, 2>", "PidfExact<double, 2>");
  std::printf("%s: %d failure(s)\n", g_failures == 0 ? "PASS" : "FAIL", g_failures);
  return g_failures == 0 ? 0 : 1;
}
