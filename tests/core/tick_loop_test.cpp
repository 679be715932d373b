// Tick loop on the host with a simulated counter: timing statistics, counter
// wrap-around, overrun detection (re-entry, missed ticks, overlong ticks),
// the parameter hand-off, the on_params hook (coefficient sets applied at
// the start of a tick), and no heap use per tick.
#include "adrc/tick_loop.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

#include "adrc/adrc.hpp"

namespace {

// Counts global allocations, to prove that on_tick never allocates.
std::size_t g_allocations = 0;

}  // namespace

// Not inlined: GCC would otherwise see free() of a pointer from operator new
// at every delete expression (-Wmismatched-new-delete).
[[gnu::noinline]] void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

constexpr std::uint32_t kPeriod = 1000;

struct Params {
  double setpoint = 0.0;
  double gain = 1.0;
};

// The free-running counter: the test sets it; the app advances it in step()
// to simulate execution time.
struct FakeClock {
  std::uint32_t counts = 0;
  std::uint32_t mask = 0xFFFFFFFFu;
  std::uint32_t now() const { return counts & mask; }
};

struct FakeApp;
using Loop = adrc::TickLoop<Params, FakeApp, FakeClock>;

struct FakeApp {
  FakeClock* clock = nullptr;
  Loop* loop = nullptr;             // for the re-entry test
  std::uint32_t step_cost_counts = 10;
  bool reenter_once = false;
  double y = 0.0;
  std::vector<double> commands;     // reserved in advance: no allocation per tick
  std::vector<Params> seen;
  int steps = 0;

  double measure() const { return y; }
  double step(const Params& p, double measurement) {
    ++steps;
    seen.push_back(p);
    clock->counts += step_cost_counts;
    if (reenter_once) {
      reenter_once = false;
      loop->on_tick(clock->now());  // a nested interrupt calling the tick again
    }
    return p.gain * (p.setpoint - measurement);
  }
  void actuate(double u) { commands.push_back(u); }
};

class TickLoopTest : public ::testing::Test {
 protected:
  TickLoopTest() {
    app.clock = &clock;
    app.loop = &loop;
    app.commands.reserve(1000);
    app.seen.reserve(1000);
  }
  // A tick whose interrupt entry reads the counter at `start`.
  void tick_at(std::uint32_t start) {
    clock.counts = start;
    loop.on_tick(clock.now());
  }

  FakeClock clock;
  FakeApp app;
  Loop loop{app, clock, adrc::TickLoopConfig{kPeriod}, Params{1.0, 2.0}};
};

TEST(TickLoopConfig, DerivesThePeriodFromTheRates) {
  constexpr auto config = adrc::tick_loop_config(168'000'000, 1000);
  static_assert(config.period_counts == 168'000 && config.valid());
  static_assert(adrc::validate(config) == adrc::Status::kOk);
  static_assert(adrc::tick_loop_config(16'000'000, 1000, 0x00FFFFFF).valid());
  static_assert(!adrc::tick_loop_config(16'000'000, 0).valid());
  static_assert(!adrc::TickLoopConfig{1000, 0x1FFF0}.valid());  // not 2^n - 1
  static_assert(!adrc::TickLoopConfig{1000, 0x3FF}.valid());    // period > half the range
  static_assert(!adrc::TickLoopConfig{1, 0xFFFF}.valid());
  EXPECT_TRUE(adrc::TickLoopConfig{}.counter_mask == 0xFFFFFFFFu);
}

// One status per cause (docs/reliability.md, rows T01..T10), at compile time
// and at run time.
TEST(TickLoopConfig, ValidateGivesOneStatusPerCause) {
  using adrc::Status;
  using adrc::TickLoopConfig;
  static_assert(adrc::validate(TickLoopConfig{0}) == Status::kInvalidTickPeriod);
  static_assert(adrc::validate(TickLoopConfig{1}) == Status::kInvalidTickPeriod);
  static_assert(adrc::validate(TickLoopConfig{2}) == Status::kOk);  // the shortest period
  static_assert(adrc::validate(adrc::tick_loop_config(16'000'000, 0)) == Status::kInvalidTickPeriod);
  static_assert(adrc::validate(adrc::tick_loop_config(1000, 2000)) == Status::kInvalidTickPeriod);
  static_assert(adrc::validate(TickLoopConfig{1000, 0}) == Status::kInvalidCounterMask);
  static_assert(adrc::validate(TickLoopConfig{1000, 1}) == Status::kInvalidCounterMask);
  static_assert(adrc::validate(TickLoopConfig{1000, 0x1FFF0}) == Status::kInvalidCounterMask);
  static_assert(adrc::validate(TickLoopConfig{1000, 0x80000000u}) == Status::kInvalidCounterMask);
  static_assert(adrc::validate(TickLoopConfig{1, 2}) == Status::kInvalidCounterMask);  // the mask first
  static_assert(adrc::validate(TickLoopConfig{1, 3}) == Status::kInvalidTickPeriod);   // the smallest mask
  static_assert(adrc::validate(TickLoopConfig{0x200, 0x3FF}) == Status::kTickPeriodTooLong);
  static_assert(adrc::validate(TickLoopConfig{0x1FF, 0x3FF}) == Status::kOk);  // exactly half
  static_assert(adrc::validate(TickLoopConfig{0x80000000u}) == Status::kTickPeriodTooLong);
  // The same at run time (volatile: no constant folding).
  volatile std::uint32_t period = 0;
  EXPECT_EQ(adrc::validate(TickLoopConfig{period}), Status::kInvalidTickPeriod);
  period = 1;
  EXPECT_EQ(adrc::validate(TickLoopConfig{period}), Status::kInvalidTickPeriod);
  period = 1000;
  EXPECT_EQ(adrc::validate(TickLoopConfig{period, 0x1FFF0}), Status::kInvalidCounterMask);
  EXPECT_EQ(adrc::validate(TickLoopConfig{period, 0x3FF}), Status::kTickPeriodTooLong);
  EXPECT_EQ(adrc::validate(TickLoopConfig{period}), Status::kOk);
}

TEST(TickLoopConfig, EveryNewStatusHasItsOwnMessage) {
  using adrc::Status;
  const Status codes[] = {Status::kInvalidTickPeriod, Status::kInvalidCounterMask, Status::kTickPeriodTooLong,
                          Status::kInvalidCounterFrequency, Status::kTickPeriodMismatch};
  for (Status a : codes) {
    const std::string text = adrc::to_string(a);
    EXPECT_NE(text, "unknown status");
    EXPECT_NE(text, adrc::to_string(Status::kOk));
    for (Status b : codes) {
      if (a != b) {
        EXPECT_NE(text, adrc::to_string(b));
      }
    }
  }
}

TEST(TickLoopSamplePeriod, OneMillisecondDesignOnATwoMillisecondTimerIsAMismatch) {
  using adrc::Status;
  constexpr std::uint32_t kCounterHz = 168'000'000;
  constexpr auto k2ms = adrc::tick_loop_config(kCounterHz, 500);
  static_assert(adrc::check_sample_period(k2ms, kCounterHz, adrc::Seconds{1e-3}) == Status::kTickPeriodMismatch);
  static_assert(adrc::check_sample_period(k2ms, kCounterHz, adrc::Seconds{2e-3}) == Status::kOk);
  EXPECT_EQ(adrc::check_sample_period(k2ms, kCounterHz, adrc::Seconds{1e-3}), Status::kTickPeriodMismatch);
  // The counter's frequency wrong by a factor 2 is the same mistake.
  EXPECT_EQ(adrc::check_sample_period(adrc::tick_loop_config(kCounterHz, 1000), kCounterHz / 2, adrc::Seconds{1e-3}),
            Status::kTickPeriodMismatch);
}

TEST(TickLoopSamplePeriod, AgreementIsAccepted) {
  using adrc::Status;
  static_assert(adrc::check_sample_period(adrc::tick_loop_config(168'000'000, 1000), 168'000'000,
                                          adrc::Seconds{1e-3}) == Status::kOk);
  static_assert(adrc::check_sample_period(adrc::tick_loop_config(125'000'000, 1000, 0x00FFFFFF), 125'000'000,
                                          adrc::Seconds{0.001}) == Status::kOk);
  static_assert(adrc::check_sample_period(adrc::tick_loop_config(16'000'000, 100), 16'000'000, adrc::Seconds{0.01}) ==
                Status::kOk);
  // h as a design computes it, 1.0 / 1000 rounded: within the default tolerance.
  volatile double hz = 1000.0;
  EXPECT_EQ(adrc::check_sample_period(adrc::tick_loop_config(168'000'000, 1000), 168'000'000, adrc::Seconds{1.0 / hz}),
            Status::kOk);
}

TEST(TickLoopSamplePeriod, ARoundedDownPeriodIsAMismatchUnlessTheToleranceCoversIt) {
  using adrc::Status;
  // 16 MHz / 3 kHz = 5333.33 counts, rounded to 5333: 6.25e-5 short.
  constexpr auto config = adrc::tick_loop_config(16'000'000, 3000);
  static_assert(config.period_counts == 5333);
  EXPECT_EQ(adrc::check_sample_period(config, 16'000'000, adrc::Seconds{1.0 / 3000.0}), Status::kTickPeriodMismatch);
  EXPECT_EQ(adrc::check_sample_period(config, 16'000'000, adrc::Seconds{1.0 / 3000.0}, 1e-4), Status::kOk);
  EXPECT_EQ(adrc::check_sample_period(config, 16'000'000, adrc::Seconds{1.0 / 3000.0}, 6e-5),
            Status::kTickPeriodMismatch);
}

TEST(TickLoopSamplePeriod, RefusesWhatItCannotCompare) {
  using adrc::Status;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto good = adrc::tick_loop_config(168'000'000, 1000);
  EXPECT_EQ(adrc::check_sample_period(adrc::TickLoopConfig{0}, 168'000'000, adrc::Seconds{1e-3}),
            Status::kInvalidTickPeriod);
  EXPECT_EQ(adrc::check_sample_period(adrc::TickLoopConfig{1}, 168'000'000, adrc::Seconds{1e-3}),
            Status::kInvalidTickPeriod);
  EXPECT_EQ(adrc::check_sample_period(adrc::TickLoopConfig{1000, 6}, 168'000'000, adrc::Seconds{1e-3}),
            Status::kInvalidCounterMask);
  EXPECT_EQ(adrc::check_sample_period(good, 0, adrc::Seconds{1e-3}), Status::kInvalidCounterFrequency);
  for (double h : {0.0, -1e-3, nan, inf, -inf}) {
    EXPECT_EQ(adrc::check_sample_period(good, 168'000'000, adrc::Seconds{h}), Status::kInvalidSamplePeriod) << h;
  }
  EXPECT_EQ(adrc::check_sample_period(good, 168'000'000, adrc::Seconds{1e-3}, nan), Status::kTickPeriodMismatch);
  EXPECT_EQ(adrc::check_sample_period(good, 168'000'000, adrc::Seconds{1e-3}, -1.0), Status::kTickPeriodMismatch);
  EXPECT_EQ(adrc::check_sample_period(good, 168'000'000, adrc::Seconds{1e-3}, 0.0), Status::kOk);  // exact
}

// A loop made with a refused configuration never runs: before, a period of
// 0 divided by zero on the second tick (SIGFPE on the host).
TEST(TickLoopInvalidConfig, PeriodZeroDoesNotCrashAndCountsNothing) {
  FakeClock clock;
  FakeApp app;
  app.clock = &clock;
  Loop loop{app, clock, adrc::TickLoopConfig{0}, Params{}};
  app.loop = &loop;
  EXPECT_EQ(loop.status(), adrc::Status::kInvalidTickPeriod);
  for (std::uint32_t start : {0u, 1000u, 5000u, 5001u, 0xFFFFFFF0u, 7u}) {
    clock.counts = start;
    loop.on_tick(clock.now());
  }
  EXPECT_EQ(app.steps, 0);
  EXPECT_TRUE(app.commands.empty());
  const adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.ticks, 0u);
  EXPECT_EQ(stats.overruns(), 0u);
  EXPECT_EQ(stats.sum_counts, 0u);
}

// Every refused configuration: on_tick calls no hook and counts nothing,
// whatever the counter does; publish() and stats() still work.
TEST(TickLoopInvalidConfig, EveryRefusedConfigurationMakesOnTickANoOp) {
  using adrc::Status;
  const struct {
    adrc::TickLoopConfig config;
    Status status;
  } cases[] = {
      {{0}, Status::kInvalidTickPeriod},
      {{1}, Status::kInvalidTickPeriod},
      {{0, 0xFFFF}, Status::kInvalidTickPeriod},
      {{1000, 0}, Status::kInvalidCounterMask},
      {{0, 0}, Status::kInvalidCounterMask},
      {{1000, 0x1FFF0}, Status::kInvalidCounterMask},
      {{1000, 0x3FF}, Status::kTickPeriodTooLong},
      {{0xFFFFFFFFu}, Status::kTickPeriodTooLong},
      {adrc::tick_loop_config(16'000'000, 0), Status::kInvalidTickPeriod},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(adrc::to_string(c.status));
    FakeClock clock;
    FakeApp app;
    app.clock = &clock;
    Loop loop{app, clock, c.config, Params{}};
    app.loop = &loop;
    EXPECT_EQ(loop.status(), c.status);
    EXPECT_EQ(adrc::validate(c.config), c.status);
    std::uint32_t t = 0;
    for (int i = 0; i < 50; ++i) {
      t += static_cast<std::uint32_t>(i) * 977u;
      clock.counts = t;
      loop.on_tick(clock.now());
      if (i == 10) loop.publish(Params{3.0, 1.0});
    }
    EXPECT_EQ(app.steps, 0);
    EXPECT_EQ(loop.stats().ticks, 0u);
    EXPECT_EQ(loop.stats().overruns(), 0u);
    EXPECT_EQ(loop.applied_sequence(), 0u);
  }
}

TEST_F(TickLoopTest, AValidConfigurationReportsOk) {
  EXPECT_EQ(loop.status(), adrc::Status::kOk);
  tick_at(0);
  tick_at(kPeriod);
  EXPECT_EQ(loop.stats().ticks, 2u);
}

TEST_F(TickLoopTest, RunsMeasureStepActuateWithTheInitialParameters) {
  app.y = 0.25;
  tick_at(0);
  ASSERT_EQ(app.steps, 1);
  ASSERT_EQ(app.commands.size(), 1u);
  EXPECT_DOUBLE_EQ(app.commands[0], 2.0 * (1.0 - 0.25));
  EXPECT_EQ(loop.applied_sequence(), 0u);
}

TEST_F(TickLoopTest, KeepsMinMaxMeanAndLastExecutionTime) {
  const std::uint32_t costs[] = {10, 30, 20, 25};
  std::uint32_t start = 500;
  for (std::uint32_t cost : costs) {
    app.step_cost_counts = cost;
    tick_at(start);
    start += kPeriod;
  }
  const adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.ticks, 4u);
  EXPECT_EQ(stats.min_counts, 10u);
  EXPECT_EQ(stats.max_counts, 30u);
  EXPECT_EQ(stats.last_counts, 25u);
  EXPECT_EQ(stats.sum_counts, 85u);
  EXPECT_DOUBLE_EQ(stats.mean_counts(), 21.25);
  EXPECT_EQ(stats.overruns(), 0u);
}

TEST_F(TickLoopTest, StatisticsStartEmpty) {
  const adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.ticks, 0u);
  EXPECT_EQ(stats.min_counts, 0u);
  EXPECT_EQ(stats.max_counts, 0u);
  EXPECT_EQ(stats.mean_counts(), 0.0);
}

TEST_F(TickLoopTest, MeasuresAcrossThe32BitWrap) {
  app.step_cost_counts = 0x30;
  tick_at(0xFFFFFFF0u - kPeriod);
  tick_at(0xFFFFFFF0u);  // ends at 0x20 after the wrap
  tick_at(0xFFFFFFF0u + kPeriod);
  const adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.min_counts, 0x30u);
  EXPECT_EQ(stats.max_counts, 0x30u);
  EXPECT_EQ(stats.missed_ticks, 0u);  // the gaps across the wrap are one period
  EXPECT_EQ(stats.overruns(), 0u);
}

TEST(TickLoopNarrowCounter, MeasuresAcrossThe16BitWrap) {
  FakeClock clock;
  clock.mask = 0xFFFF;
  FakeApp app;
  app.clock = &clock;
  app.commands.reserve(8);
  app.seen.reserve(8);
  app.step_cost_counts = 100;
  Loop loop{app, clock, adrc::TickLoopConfig{kPeriod, 0xFFFF}, Params{}};
  app.loop = &loop;
  for (std::uint32_t start : {0xFFD0u, 0xFFD0u + kPeriod, 0xFFD0u + 3 * kPeriod}) {
    clock.counts = start;
    loop.on_tick(clock.now());
  }
  const adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.min_counts, 100u);  // 0xFFD0 + 100 wraps past 0xFFFF
  EXPECT_EQ(stats.max_counts, 100u);
  EXPECT_EQ(stats.missed_ticks, 1u);  // the last gap is 2 periods, across the wrap
}

TEST_F(TickLoopTest, CountsMissedTicksFromGapsLongerThanOneAndAHalfPeriods) {
  tick_at(0);
  tick_at(1 * kPeriod);
  tick_at(1 * kPeriod + 1400);  // 1.4 periods: late, not missed
  EXPECT_EQ(loop.stats().missed_ticks, 0u);
  tick_at(1 * kPeriod + 1400 + 1600);  // 1.6 periods: one missed
  EXPECT_EQ(loop.stats().missed_ticks, 1u);
  tick_at(4000 + 1501);  // 1.501 periods after 4000: one missed
  EXPECT_EQ(loop.stats().missed_ticks, 2u);
  tick_at(5501 + 3 * kPeriod);  // 3 periods: two missed
  const adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.missed_ticks, 4u);
  EXPECT_EQ(stats.overruns(), 4u);
  EXPECT_EQ(stats.ticks, 6u);
}

TEST_F(TickLoopTest, AGapOfExactlyOneAndAHalfPeriodsIsNotAMiss) {
  tick_at(0);
  tick_at(1500);
  EXPECT_EQ(loop.stats().missed_ticks, 0u);
}

TEST_F(TickLoopTest, CountsTicksThatRunLongerThanAPeriod) {
  app.step_cost_counts = kPeriod;  // exactly one period: still on time
  tick_at(0);
  app.step_cost_counts = kPeriod + 1;
  tick_at(kPeriod);
  const adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.overlong, 1u);
  EXPECT_EQ(stats.max_counts, kPeriod + 1);
  EXPECT_EQ(stats.overruns(), 1u);
}

TEST_F(TickLoopTest, ReentryIsCountedAndDoesNotRunTheStep) {
  app.reenter_once = true;
  tick_at(0);
  EXPECT_EQ(app.steps, 1);
  EXPECT_EQ(app.commands.size(), 1u);
  adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.reentries, 1u);
  EXPECT_EQ(stats.ticks, 1u);
  EXPECT_EQ(stats.overruns(), 1u);
  tick_at(kPeriod);  // the loop is not left busy
  EXPECT_EQ(app.steps, 2);
  stats = loop.stats();
  EXPECT_EQ(stats.reentries, 1u);
  EXPECT_EQ(stats.ticks, 2u);
}

TEST_F(TickLoopTest, StatsResetTakesEffectAtTheNextTick) {
  app.reenter_once = true;
  app.step_cost_counts = 50;
  tick_at(0);
  tick_at(3 * kPeriod);  // two missed
  loop.request_stats_reset();
  EXPECT_EQ(loop.stats().ticks, 2u);  // not yet: the tick does it
  app.step_cost_counts = 7;
  tick_at(4 * kPeriod);
  const adrc::TickStats stats = loop.stats();
  EXPECT_EQ(stats.ticks, 1u);
  EXPECT_EQ(stats.min_counts, 7u);
  EXPECT_EQ(stats.max_counts, 7u);
  EXPECT_EQ(stats.reentries, 0u);
  EXPECT_EQ(stats.missed_ticks, 0u);
}

TEST_F(TickLoopTest, PublishedParametersReachTheNextTick) {
  tick_at(0);
  const std::uint32_t sequence = loop.publish(Params{3.0, 0.5});
  EXPECT_EQ(sequence, 1u);
  EXPECT_EQ(loop.applied_sequence(), 0u);  // no tick yet
  tick_at(kPeriod);
  EXPECT_EQ(loop.applied_sequence(), 1u);
  ASSERT_EQ(app.seen.size(), 2u);
  EXPECT_EQ(app.seen[0].setpoint, 1.0);
  EXPECT_EQ(app.seen[1].setpoint, 3.0);
  EXPECT_EQ(app.seen[1].gain, 0.5);
}

TEST_F(TickLoopTest, OnlyTheLatestOfSeveralPublicationsIsUsed) {
  loop.publish(Params{10.0, 1.0});
  loop.publish(Params{20.0, 1.0});
  const std::uint32_t last = loop.publish(Params{30.0, 1.0});
  tick_at(0);
  EXPECT_EQ(loop.applied_sequence(), last);
  ASSERT_EQ(app.seen.size(), 1u);
  EXPECT_EQ(app.seen[0].setpoint, 30.0);
  // Many more, alternating the two slots: always the latest.
  for (int i = 0; i < 7; ++i) {
    loop.publish(Params{static_cast<double>(100 + i), 1.0});
    tick_at(static_cast<std::uint32_t>(i + 1) * kPeriod);
    EXPECT_EQ(app.seen.back().setpoint, static_cast<double>(100 + i));
  }
  EXPECT_EQ(loop.applied_sequence(), last + 7);
}

// A publication while a tick runs (here: from inside its step, as a
// higher-priority writer would) must not change what that step sees.
struct PublishingApp {
  adrc::TickLoop<Params, PublishingApp, FakeClock>* loop = nullptr;
  double seen_before = 0.0;
  double seen_after = 0.0;
  double measure() const { return 0.0; }
  double step(const Params& p, double) {
    seen_before = p.setpoint;
    loop->publish(Params{-1.0, 1.0});
    seen_after = p.setpoint;
    return 0.0;
  }
  void actuate(double) {}
};

TEST(TickLoopHandOff, AStepSeesOnePublicationThroughout) {
  FakeClock clock;
  PublishingApp app;
  adrc::TickLoop<Params, PublishingApp, FakeClock> loop{app, clock, adrc::TickLoopConfig{kPeriod},
                                                        Params{5.0, 1.0}};
  app.loop = &loop;
  loop.on_tick(0);
  EXPECT_EQ(app.seen_before, 5.0);
  EXPECT_EQ(app.seen_after, 5.0);
  EXPECT_EQ(loop.applied_sequence(), 0u);
}

// stats() from inside the step (the tick's own context) must return at once,
// with the ticks recorded before this one.
struct StatsReadingApp {
  adrc::TickLoop<Params, StatsReadingApp, FakeClock>* loop = nullptr;
  std::uint64_t ticks_seen = 99;
  double measure() const { return 0.0; }
  double step(const Params&, double) {
    ticks_seen = loop->stats().ticks;
    return 0.0;
  }
  void actuate(double) {}
};

TEST(TickLoopHandOff, StatsReadFromTheStepAreThoseOfThePreviousTicks) {
  FakeClock clock;
  StatsReadingApp app;
  adrc::TickLoop<Params, StatsReadingApp, FakeClock> loop{app, clock, adrc::TickLoopConfig{kPeriod},
                                                          Params{}};
  app.loop = &loop;
  loop.on_tick(0);
  EXPECT_EQ(app.ticks_seen, 0u);
  loop.on_tick(kPeriod);
  EXPECT_EQ(app.ticks_seen, 1u);
  EXPECT_EQ(loop.stats().ticks, 2u);
}

// ---- The on_params hook ----------------------------------------------------

// An App without the hook is detected as such; FakeApp (above) is one, and
// the tests above are its unchanged behaviour.
static_assert(!adrc::internal::HasOnParams<FakeApp, Params>::value);

// Records the order of the hooks: 'P' on_params (with the set-point it got),
// 'M' measure, 'S' step (with the set-point it saw), 'A' actuate.
struct HookedApp {
  adrc::TickLoop<Params, HookedApp, FakeClock>* loop = nullptr;
  bool publish_in_step = false;
  std::string events;
  std::vector<double> hook_setpoints;
  std::vector<double> step_setpoints;
  void on_params(const Params& p) {
    events += 'P';
    hook_setpoints.push_back(p.setpoint);
  }
  double measure() {
    events += 'M';
    return 0.0;
  }
  double step(const Params& p, double) {
    events += 'S';
    step_setpoints.push_back(p.setpoint);
    if (publish_in_step) {
      publish_in_step = false;
      loop->publish(Params{-7.0, 1.0});  // a higher-priority writer, during the tick
    }
    return p.setpoint;
  }
  void actuate(double) { events += 'A'; }
};
static_assert(adrc::internal::HasOnParams<HookedApp, Params>::value);

// A hook with another parameter type is not the hook.
struct WrongHookApp {
  void on_params(const std::string&) {}
};
static_assert(!adrc::internal::HasOnParams<WrongHookApp, Params>::value);

class TickLoopHookTest : public ::testing::Test {
 protected:
  TickLoopHookTest() { app.loop = &loop; }
  void tick(std::uint32_t k) { loop.on_tick(k * kPeriod); }

  FakeClock clock;
  HookedApp app;
  adrc::TickLoop<Params, HookedApp, FakeClock> loop{app, clock, adrc::TickLoopConfig{kPeriod}, Params{1.0, 1.0}};
};

TEST_F(TickLoopHookTest, IsNotCalledForTheInitialParameters) {
  for (std::uint32_t k = 0; k < 5; ++k) tick(k);
  EXPECT_EQ(app.events, "MSAMSAMSAMSAMSA");
  EXPECT_TRUE(app.hook_setpoints.empty());
}

TEST_F(TickLoopHookTest, IsCalledOnceBeforeMeasureInTheTickThatTakesUpAPublication) {
  tick(0);
  loop.publish(Params{2.0, 1.0});
  EXPECT_EQ(app.events, "MSA");  // not at publish()
  tick(1);
  tick(2);
  tick(3);
  EXPECT_EQ(app.events, "MSAPMSAMSAMSA");
  ASSERT_EQ(app.hook_setpoints.size(), 1u);
  EXPECT_EQ(app.hook_setpoints[0], 2.0);
  EXPECT_EQ(app.step_setpoints[1], 2.0);  // the step of the same tick sees them
  EXPECT_EQ(loop.applied_sequence(), 1u);
}

TEST_F(TickLoopHookTest, SeveralPublicationsBetweenTwoTicksGiveOneCallWithTheLatest) {
  loop.publish(Params{10.0, 1.0});
  loop.publish(Params{20.0, 1.0});
  loop.publish(Params{30.0, 1.0});
  tick(0);
  EXPECT_EQ(app.events, "PMSA");
  ASSERT_EQ(app.hook_setpoints.size(), 1u);
  EXPECT_EQ(app.hook_setpoints[0], 30.0);
  // One publication per tick, alternating the slots: one call each.
  for (std::uint32_t k = 1; k <= 6; ++k) {
    loop.publish(Params{static_cast<double>(k), 1.0});
    tick(k);
  }
  ASSERT_EQ(app.hook_setpoints.size(), 7u);
  for (std::size_t i = 1; i < 7; ++i) {
    EXPECT_EQ(app.hook_setpoints[i], static_cast<double>(i));
    EXPECT_EQ(app.step_setpoints[i], static_cast<double>(i));
  }
}

TEST_F(TickLoopHookTest, APublicationDuringATickReachesTheHookInTheNextTick) {
  app.publish_in_step = true;
  tick(0);
  EXPECT_EQ(app.events, "MSA");
  tick(1);
  EXPECT_EQ(app.events, "MSAPMSA");
  ASSERT_EQ(app.hook_setpoints.size(), 1u);
  EXPECT_EQ(app.hook_setpoints[0], -7.0);
}

// Re-entry: the nested call runs no hook, so the hook runs once, in the
// outer tick.
struct ReenteringHookedApp {
  adrc::TickLoop<Params, ReenteringHookedApp, FakeClock>* loop = nullptr;
  int hook_calls = 0;
  int steps = 0;
  void on_params(const Params&) { ++hook_calls; }
  double measure() const { return 0.0; }
  double step(const Params&, double) {
    ++steps;
    loop->on_tick(0);  // a nested interrupt calling the tick again
    return 0.0;
  }
  void actuate(double) {}
};

TEST(TickLoopHook, IsNotCalledByAReenteringTick) {
  FakeClock clock;
  ReenteringHookedApp app;
  adrc::TickLoop<Params, ReenteringHookedApp, FakeClock> loop{app, clock, adrc::TickLoopConfig{kPeriod}, Params{}};
  app.loop = &loop;
  loop.publish(Params{3.0, 1.0});
  loop.on_tick(0);
  EXPECT_EQ(app.hook_calls, 1);
  EXPECT_EQ(app.steps, 1);
  EXPECT_EQ(loop.stats().reentries, 1u);
}

TEST(TickLoopHook, IsNotCalledByALoopWithARefusedConfiguration) {
  FakeClock clock;
  HookedApp app;
  adrc::TickLoop<Params, HookedApp, FakeClock> loop{app, clock, adrc::TickLoopConfig{0}, Params{}};
  loop.publish(Params{3.0, 1.0});
  loop.on_tick(0);
  loop.on_tick(kPeriod);
  EXPECT_TRUE(app.events.empty());
}

// Gain scheduling: Params carry a coefficient set, the hook applies it, the
// step of the same tick runs with it.
using Adrc1f = adrc::Adrc<float, 1>;
constexpr auto kSlowSet = Adrc1f::design(
    adrc::AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, adrc::Seconds{1e-3});
constexpr auto kFastSet = Adrc1f::design(
    adrc::AdrcDesign{1, adrc::Seconds{0.5}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, adrc::Seconds{1e-3});
static_assert(kSlowSet.status == adrc::Status::kOk && kFastSet.status == adrc::Status::kOk);

struct ScheduledParams {
  adrc::Designed<Adrc1f::Coefficients> set;
  float r;
};
static_assert(std::is_trivially_copyable_v<ScheduledParams>);

struct SchedulingApp {
  Adrc1f ctrl;
  float y = 0.0F;
  float u = 0.0F;
  int applied = 0;
  float kr_in_step = 0.0F;
  void on_params(const ScheduledParams& p) {
    if (ctrl.apply(p.set) == adrc::Status::kOk) ++applied;
  }
  float measure() const { return y; }
  float step(const ScheduledParams& p, float measurement) {
    kr_in_step = ctrl.coefficients().law.kr;
    return ctrl.step(p.r, measurement);
  }
  void actuate(float command) {
    u = command;
    y += 1e-3F * (command - y);  // a slow first-order plant
  }
};

TEST(TickLoopHook, AppliesACoefficientSetAtTheStartOfTheTick) {
  FakeClock clock;
  SchedulingApp app;
  ASSERT_EQ(app.ctrl.configure(kSlowSet), adrc::Status::kOk);
  adrc::TickLoop<ScheduledParams, SchedulingApp, FakeClock> loop{app, clock, adrc::TickLoopConfig{kPeriod},
                                                                 ScheduledParams{kSlowSet, 1.0F}};
  std::uint32_t k = 0;
  for (; k < 300; ++k) loop.on_tick(k * kPeriod);
  EXPECT_EQ(app.kr_in_step, kSlowSet.coefficients.law.kr);
  const float u_before = app.u;
  loop.publish(ScheduledParams{kFastSet, 1.0F});
  loop.on_tick(k++ * kPeriod);
  EXPECT_EQ(app.applied, 1);
  EXPECT_EQ(app.kr_in_step, kFastSet.coefficients.law.kr);  // the step of the taking-up tick
  // Bumpless: the command moves by about one tick's change, not by the
  // change of the gain times the error (kr doubles; r - y is about 0.25 here).
  EXPECT_NEAR(app.u, u_before, 0.02F);
  for (int i = 0; i < 10; ++i) loop.on_tick(k++ * kPeriod);
  EXPECT_EQ(app.applied, 1);
}

TEST_F(TickLoopTest, OnTickDoesNotAllocate) {
  tick_at(0);  // warm up
  const std::size_t before = g_allocations;
  for (std::uint32_t i = 1; i <= 500; ++i) {
    if (i % 50 == 0) loop.publish(Params{static_cast<double>(i), 1.0});
    tick_at(i * kPeriod);
    static_cast<void>(loop.stats());
  }
  EXPECT_EQ(g_allocations, before);
  EXPECT_EQ(loop.stats().ticks, 501u);
}

}  // namespace
