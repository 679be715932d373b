// No heap (docs/reliability.md): the allocator is trapped while every
// controller is designed, configured, re-tuned and stepped through every
// path (automatic, manual, limits changed, bad input, external commands),
// and the tick loop runs one of them. Every global operator new and delete is
// replaced, and so is the C allocator: malloc, calloc, realloc, memalign,
// aligned_alloc and posix_memalign forward to glibc's __libc_* entry points
// (glibc 2.34 removed the malloc hooks); under AddressSanitizer, which owns
// malloc, the sanitizer's allocation hook counts instead. A positive control
// shows that the trap sees both kinds of allocation.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/discretization.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc/tick_loop.hpp"
#include "adrc/tuning.hpp"
#include "plant.hpp"

namespace {

std::atomic<bool> g_armed{false};
std::atomic<std::size_t> g_operator_new{0};
std::atomic<std::size_t> g_c_alloc{0};

void count_operator_new() {
  if (g_armed.load(std::memory_order_relaxed)) g_operator_new.fetch_add(1, std::memory_order_relaxed);
}
void count_c_alloc() {
  if (g_armed.load(std::memory_order_relaxed)) g_c_alloc.fetch_add(1, std::memory_order_relaxed);
}

void* allocate(std::size_t size) {
  count_operator_new();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* allocate_aligned(std::size_t size, std::align_val_t align) {
  count_operator_new();
  void* p = nullptr;
  const auto a = static_cast<std::size_t>(align);
  if (posix_memalign(&p, a < sizeof(void*) ? sizeof(void*) : a, size == 0 ? 1 : size) != 0) throw std::bad_alloc();
  return p;
}

}  // namespace

// Every replaceable global allocation function ([new.delete]). Not inlined:
// GCC would otherwise see free() of a pointer from operator new at each
// delete expression (-Wmismatched-new-delete).
[[gnu::noinline]] void* operator new(std::size_t size) { return allocate(size); }
[[gnu::noinline]] void* operator new[](std::size_t size) { return allocate(size); }
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  count_operator_new();
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  count_operator_new();
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t a) { return allocate_aligned(size, a); }
[[gnu::noinline]] void* operator new[](std::size_t size, std::align_val_t a) { return allocate_aligned(size, a); }
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#if defined(__SANITIZE_ADDRESS__)
#define ADRC_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ADRC_TEST_ASAN 1
#endif
#endif

#if defined(ADRC_TEST_ASAN)
// AddressSanitizer owns malloc; it calls these hooks on every allocation.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void on_malloc(const volatile void*, std::size_t) { count_c_alloc(); }
void on_free(const volatile void*) {}
[[maybe_unused]] const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(&on_malloc, &on_free);
}  // namespace
#else
// The C allocator, interposed: every allocation of the process comes here.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t align, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  count_c_alloc();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count_c_alloc();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count_c_alloc();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t align, std::size_t size) noexcept {
  count_c_alloc();
  return __libc_memalign(align, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) noexcept {
  count_c_alloc();
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) noexcept {
  count_c_alloc();
  void* p = __libc_memalign(align, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) noexcept { __libc_free(p); }
}
#endif

namespace {

using adrc::AdrcDesign;
using adrc::OutputLimits;
using adrc::Q15;
using adrc::Status;

/// Allocations counted between construction and counts().
class Trap {
 public:
  Trap() {
    g_operator_new = 0;
    g_c_alloc = 0;
    g_armed = true;
  }
  ~Trap() { g_armed = false; }
  Trap(const Trap&) = delete;
  Trap& operator=(const Trap&) = delete;
  void stop() { g_armed = false; }
};

constexpr double kH = 1e-3;
AdrcDesign design(int order) {
  return order == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                    : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
}

double g_sink = 0.0;  // results, so that nothing is optimised away
int g_bad_status = 0;

void expect_ok(Status s) {
  if (s != Status::kOk) ++g_bad_status;
}

/// Every path of a float/double controller: configure, steps with the plant,
/// manual and back, re-tune, new limits, bad samples, external commands.
template <typename C, typename T, typename Configure, typename Retune>
void exercise_float(int order, Configure&& configure, Retune&& retune) {
  C c;
  configure(c, OutputLimits<T>{T(-1.9), T(1.9), adrc::PerSecond{50}});
  adrc::test::Plant p(order, 1.0, 1.0, 1.0, kH);
  for (int k = 0; k < 6000; ++k) {
    const T r = (k / 1000) % 2 == 0 ? T(1) : T(-0.5);
    T y = static_cast<T>(p.y());
    if (k % 997 == 0) y = std::numeric_limits<T>::quiet_NaN();
    if (k % 1499 == 0) y = std::numeric_limits<T>::infinity();
    if (k % 1777 == 0) y = std::numeric_limits<T>::max();
    const T u = k % 3 == 0 ? c.step(r, y, T(0.01)) : c.step(r, y);
    p.advance(static_cast<double>(u));
    if (k == 1500) c.set_manual(T(0.3));
    if (k == 2000) c.set_automatic();
    if (k == 2500) retune(c);
    if (k == 3000) expect_ok(c.set_limits({T(-1), T(1)}));
    if (k == 3500) c.set_applied_command(T(0.5));
    if (k % 500 == 0) c.clear_fault();
    g_sink += static_cast<double>(u);
  }
  g_sink += static_cast<double>(c.applied_command()) + (c.fault() ? 1.0 : 0.0);
}

template <int N>
void exercise_float_controllers() {
  const auto adrc_configure = [](auto& c, auto limits) {
    expect_ok(c.configure(design(N), adrc::Seconds{kH}, limits));
  };
  const auto adrc_retune = [](auto& c) {
    AdrcDesign d = design(N);
    d.b0 = 1.5;
    expect_ok(c.retune(d, adrc::Seconds{kH}));
  };
  exercise_float<adrc::Adrc<float, N>, float>(N, adrc_configure, adrc_retune);
  exercise_float<adrc::Adrc<double, N>, double>(N, adrc_configure, adrc_retune);
  const auto pidf_configure = [](auto& c, auto limits) {
    using Limits = decltype(limits);
    adrc::PidfOptions<std::remove_reference_t<decltype(limits.u_min)>> o;
    o.limits = limits;
    expect_ok(c.configure(design(N), adrc::Seconds{kH}, o));
    static_cast<void>(sizeof(Limits));
  };
  const auto pidf_retune = [](auto& c) {
    adrc::PidfGains g = adrc::pidf_equivalent(design(N));
    g.kp *= 1.2;
    expect_ok(c.retune(g, adrc::Seconds{kH}));
  };
  exercise_float<adrc::Pidf<float, N>, float>(N, pidf_configure, pidf_retune);
  exercise_float<adrc::Pidf<double, N>, double>(N, pidf_configure, pidf_retune);
  // The raw-gain path and the exact reference path (order 1).
  adrc::Pidf<float, N> raw;
  adrc::PidfOptions<float> o;
  if constexpr (N == 1) {
    o.reference_path = adrc::ReferencePath::kExact;
    o.reference_gains = adrc::exact_reference_path(design(N));
  }
  expect_ok(raw.configure(adrc::pidf_equivalent(design(N)), adrc::Seconds{kH}, o));
  g_sink += static_cast<double>(raw.step(1.0F, 0.0F));
  // The exact discrete PID.
  adrc::PidfExact<float, N> exact;
  expect_ok(exact.configure(design(N), adrc::Seconds{kH}, {-1.9F, 1.9F}));
  for (int k = 0; k < 1000; ++k) g_sink += static_cast<double>(exact.step(1.0F, 0.5F));
}

/// Q15: design, configure, steps with the plant (sensor at the rails for a
/// while), manual and back, re-tune with other limits, external commands.
template <typename C, typename Design>
void exercise_q15(int order, Design&& make) {
  const adrc::Q15Scaling scaling{adrc::YFullScale{2.0}, adrc::UFullScale{2.0}};
  C c;
  expect_ok(c.configure(make(scaling, OutputLimits<double>{-1.9, 1.9, adrc::PerSecond{50.0}})));
  adrc::test::Plant p(order, 1.0, 1.0, 1.0, kH);
  for (int k = 0; k < 6000; ++k) {
    Q15 y = Q15::from_double(p.y() / 2.0);
    if (k > 500 && k < 700) y = Q15::from_raw(INT16_MIN);
    if (k > 900 && k < 1000) y = Q15::from_raw(INT16_MAX);
    const Q15 u = c.step(Q15::from_double(0.5), y);
    p.advance(u.to_double() * 2.0);
    if (k == 1500) c.set_manual(Q15::from_double(0.2));
    if (k == 2000) c.set_automatic();
    if (k == 2500) expect_ok(c.retune(make(scaling, OutputLimits<double>{-1.0, 1.0})));
    if (k == 3500) c.set_applied_command(Q15::from_double(0.1));
    g_sink += u.to_double();
  }
}

template <int N>
void exercise_q15_controllers() {
  exercise_q15<adrc::Q15Adrc<N>>(N, [](const adrc::Q15Scaling& s, const OutputLimits<double>& l) {
    return adrc::design_q15_adrc<N>(design(N), adrc::Seconds{kH}, s, l);
  });
  exercise_q15<adrc::Q15Pidf<N>>(N, [](const adrc::Q15Scaling& s, const OutputLimits<double>& l) {
    return adrc::design_q15_pidf<N>(design(N), adrc::Seconds{kH}, s, l);
  });
  exercise_q15<adrc::Q15Pidf<N>>(N, [](const adrc::Q15Scaling& s, const OutputLimits<double>& l) {
    return adrc::design_q15_pidf<N>(adrc::pidf_equivalent(design(N)), adrc::Seconds{kH}, s, l, adrc::AntiWindup::kNone);
  });
  adrc::Q15PidfExact<N> exact;
  expect_ok(exact.configure(adrc::design_q15_pidf_exact<N>(
      design(N), adrc::Seconds{kH}, {adrc::YFullScale{2.0}, adrc::UFullScale{2.0}}, {-1.9, 1.9})));
  for (int k = 0; k < 1000; ++k) g_sink += exact.step(Q15::from_double(0.5), Q15::from_double(0.25)).to_double();
}

/// The design functions, with valid and refused input.
void exercise_design_functions() {
  for (int n : {1, 2}) {
    const AdrcDesign d = design(n);
    expect_ok(adrc::validate(d, adrc::Seconds{kH}));
    const adrc::AdrcGains g = adrc::adrc_gains(d);
    const adrc::DiscreteObserver obs = adrc::discrete_observer(d, kH);
    const adrc::PidfGains pg = adrc::pidf_equivalent(d);
    g_sink += g.k_p + obs.observer_gains[0] + pg.kp + adrc::exact_reference_path(d).kpr;
    g_sink += adrc::discretize_first_order(pg.tf_s, kH).b + adrc::discretize_second_order(pg.tf_s, 1.0, kH).bd[0];
    AdrcDesign bad = d;
    bad.b0 = 0.0;
    g_sink += static_cast<double>(adrc::validate(bad, adrc::Seconds{kH}));
  }
}

// The tick loop running a Q15 ADRC, with publications between ticks.
struct Params {
  double setpoint = 0.5;
};
struct Clock {
  std::uint32_t counts = 0;
  std::uint32_t now() const { return counts; }
};
struct App {
  adrc::Q15Adrc<1> ctrl;
  adrc::test::Plant plant{1, 1.0, 1.0, 1.0, kH};
  Clock* clock = nullptr;
  double measure() const { return plant.y(); }
  Q15 step(const Params& p, double y) {
    clock->counts += 100;
    return ctrl.step(Q15::from_double(p.setpoint / 2.0), Q15::from_double(y / 2.0));
  }
  void actuate(Q15 u) { plant.advance(u.to_double() * 2.0); }
};

void exercise_tick_loop() {
  Clock clock;
  App app;
  app.clock = &clock;
  expect_ok(app.ctrl.configure(adrc::design_q15_adrc<1>(design(1), adrc::Seconds{kH},
                                                        {adrc::YFullScale{2.0}, adrc::UFullScale{2.0}}, {-1.9, 1.9})));
  adrc::TickLoop<Params, App, Clock> loop(app, clock, adrc::tick_loop_config(1'000'000, 1000), Params{});
  for (std::uint32_t k = 0; k < 3000; ++k) {
    if (k % 100 == 0) loop.publish(Params{static_cast<double>(k % 7) * 0.1});
    clock.counts = k * 1000U;
    loop.on_tick(clock.now());
  }
  g_sink += loop.stats().mean_counts();
}

TEST(NoHeap, TheTrapSeesBothKindsOfAllocation) {
  // Through pointers the compiler cannot see through, so that no allocation is elided.
  void* (*volatile c_alloc)(std::size_t) = &std::malloc;
  std::size_t operator_new = 0, c_alloc_count = 0;
  {
    Trap trap;
    void* p = c_alloc(64);
    std::free(p);
    auto* v = new std::vector<int>(100, 1);
    g_sink += static_cast<double>(v->size());
    delete v;
    trap.stop();
    operator_new = g_operator_new;
    c_alloc_count = g_c_alloc;
  }
  EXPECT_GE(operator_new, 2U);   // the vector and its elements
  EXPECT_GE(c_alloc_count, 3U);  // malloc, and the two operator new underneath
}

TEST(NoHeap, EveryControllerIsDesignedConfiguredAndSteppedWithoutAllocating) {
  std::size_t operator_new = 0, c_alloc = 0;
  {
    Trap trap;
    exercise_design_functions();
    exercise_float_controllers<1>();
    exercise_float_controllers<2>();
    exercise_q15_controllers<1>();
    exercise_q15_controllers<2>();
    exercise_tick_loop();
    trap.stop();
    operator_new = g_operator_new;
    c_alloc = g_c_alloc;
  }
  EXPECT_EQ(operator_new, 0U);
  EXPECT_EQ(c_alloc, 0U);
  EXPECT_EQ(g_bad_status, 0) << "a configuration the test relies on was refused";
  EXPECT_TRUE(std::isfinite(g_sink));
}

}  // namespace
