// Updates that never tear (adrc/published.hpp): main publishes a set,
// limits or a mode request while an "interrupt" steps the controller. The
// publisher's hook runs one tick after every store of the publish sequence
// (the slot word by word and the control bytes), for every store in turn;
// every tick's command must equal, bit for bit, that of a lockstep model to
// which the update is applied whole at the tick that takes it, and the
// take must happen at the first tick that starts with the publication
// committed. Over random designs (orders 1 and 2, b0 of both signs, h from
// 1 us to 10 ms, limits off, loose and tight) for every family in float,
// double and Q15 (both precisions).
//
// The control (TornWithoutMailbox): the same update written straight into
// the controller's object, preempted part-way, gives ticks whose command is
// neither the old nor the new configuration's: what the mailbox prevents.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "adrc/published.hpp"
#include "controller_wrappers.hpp"
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Q15;
using adrc::Status;
using adrc::test::Fixed;
using adrc::test::Floating;

constexpr double kInf = std::numeric_limits<double>::infinity();
std::function<void()> g_at_store;  // the test's "interrupt"

struct TestHook {
  static constexpr bool kActive = true;
  static void at_store() {
    if (g_at_store) g_at_store();
  }
};

// ---- What the test needs of each wrapped controller -----------------------
template <class W>
struct Io;

template <class Ctrl, class T>
struct Io<Floating<Ctrl, T>> {
  using Signal = T;
  using Set = adrc::Designed<typename Ctrl::Coefficients>;
  using Limits = adrc::OutputLimits<T>;
  static Signal in(double v) { return static_cast<T>(v); }
  static Signal command(double v) { return static_cast<T>(v); }
  static double out(Signal v) { return static_cast<double>(v); }
  static Set set(const AdrcDesign& d, double h, double lo, double hi) { return Floating<Ctrl, T>::designed(d, h, lo, hi); }
  static bool limits(double lo, double hi, double /*h*/, Limits& out) {
    out = Limits{static_cast<T>(lo), static_cast<T>(hi)};
    return true;
  }
};

template <class Ctrl>
struct Io<Fixed<Ctrl>> {
  using W = Fixed<Ctrl>;
  using Signal = Q15;
  using Set = adrc::Designed<typename Ctrl::Coefficients>;
  using Limits = adrc::Q15Limits;
  static Signal in(double v) { return Q15::from_double(v / W::kY); }
  static Signal command(double v) { return Q15::from_double(v / W::kU); }
  static double out(Signal v) { return v.to_double() * W::kU; }
  static Set set(const AdrcDesign& d, double h, double lo, double hi) {
    const double l = std::isfinite(lo) ? lo : -W::kU;
    const double u = std::isfinite(hi) ? hi : W::kU;
    return Ctrl::design(d, adrc::Seconds{h}, W::scaling(), adrc::OutputLimits<double>{l, u});
  }
  static bool limits(double lo, double hi, double h, Limits& out) {
    const auto d = adrc::design_q15_limits(adrc::OutputLimits<double>{std::fmax(lo, -W::kU), std::fmin(hi, W::kU)},
                                           W::scaling(), adrc::Seconds{h});
    out = d.coefficients;
    return d.status == Status::kOk;
  }
};

// ---- One random case ----------------------------------------------------
struct Case {
  AdrcDesign design_a, design_b;
  double h = 1e-3;
  double plant_gain = 1.0;  // K, with T = 1 s (order 2: T^2 = 1)
  double r = 1.0;
  double lo = -kInf, hi = kInf;        // set A's limits
  double lo_b = -kInf, hi_b = kInf;    // set B's
  double lo_c = -1.0, hi_c = 1.0;              // the published limits
  double u_manual = 0.0;
  int warm_ticks = 20;
};

Case draw(std::mt19937_64& rng, int order) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Case c;
  const adrc::test::RandomDesign d = adrc::test::draw_design(rng, order);
  const double tsettle = d.design.settling_time_s, g = d.design.observer_factor, b0 = d.design.b0;
  c.design_a = d.design;
  c.design_b = {order, adrc::Seconds{tsettle * (0.3 + 0.4 * u01(rng))}, adrc::ObserverFactor{g * (0.6 + 0.8 * u01(rng))},
                adrc::InputGain{b0 * (0.7 + 0.6 * u01(rng))}};
  c.h = adrc::test::draw_sample_period_s(rng);
  c.plant_gain = adrc::test::draw_plant_gain(rng, d);
  c.r = (u01(rng) < 0.5 ? -1.0 : 1.0) * (0.3 + 0.7 * u01(rng));
  const double u_ss = std::fabs(c.r / c.plant_gain);
  const double span = adrc::test::draw_limit_span(rng, u_ss);
  c.lo = -span;
  c.hi = span;
  c.lo_b = -0.8 * span;
  c.hi_b = 0.9 * span;
  const double c_span = 0.5 * u_ss + 0.5 * u01(rng) * u_ss + 0.05;
  c.lo_c = -c_span;
  c.hi_c = c_span;
  c.u_manual = (u01(rng) - 0.5) * u_ss;
  c.warm_ticks = 5 + static_cast<int>(u01(rng) * 40.0);
  return c;
}

/// The updates under test: each a list of publications (one call each),
/// and what each does when applied directly.
enum class Update { kSet, kSetAndLimits, kLimits, kManual, kManualThenAutomatic, kSetThenLimits, kLimitsThenSet };
constexpr Update kUpdates[] = {Update::kSet,    Update::kSetAndLimits,         Update::kLimits,
                               Update::kManual, Update::kManualThenAutomatic, Update::kSetThenLimits,
                               Update::kLimitsThenSet};

template <class W>
class Publication : public ::testing::Test {};
TYPED_TEST_SUITE(Publication, adrc::test::AllControllers, adrc::test::TypeIndexNames);

/// Runs one case with the hook's tick at store `at` of the publish sequence
/// (0: no tick inside it). Returns the number of stores of the sequence, or
/// -1 when the design is refused. Fails the test on a command that is not
/// the model's.
template <class W>
int run_case(const Case& k, Update update, int at, int* mixed_ticks_seen = nullptr) {
  using IoW = Io<W>;
  using Ctrl = decltype(W{}.c);
  using Signal = typename IoW::Signal;
  const auto set_a = IoW::set(k.design_a, k.h, k.lo, k.hi);
  const auto set_b = IoW::set(k.design_b, k.h, k.lo_b, k.hi_b);
  typename IoW::Limits lim_c{};
  if (set_a.status != Status::kOk || set_b.status != Status::kOk || !IoW::limits(k.lo_c, k.hi_c, k.h, lim_c)) return -1;

  Ctrl probe;  // a set this controller refuses (a standard Q15 one, a set needing the extended precision)
  if (probe.configure(set_b) != Status::kOk) return -1;
  adrc::Published<Ctrl, TestHook> pub;
  if (pub.controller().configure(set_a) != Status::kOk) return -1;
  Ctrl model;  // the configuration the ticks must run: the update applied whole where it is taken
  if (model.configure(set_a) != Status::kOk) return -1;
  Ctrl before = model;  // never updated: that the update changes the command at all

  // The publications as direct calls, in order: applied to the model at a take.
  std::vector<std::function<void(Ctrl&)>> ops;
  std::vector<std::function<void()>> publishes;
  const Signal u_manual = IoW::command(k.u_manual);
  auto op_set = [&](Ctrl& c) { EXPECT_EQ(c.apply(set_b), Status::kOk); };
  auto op_limits = [&](Ctrl& c) { EXPECT_EQ(c.set_limits(lim_c), Status::kOk); };
  auto op_manual = [&](Ctrl& c) { c.set_manual(u_manual); };
  auto op_auto = [&](Ctrl& c) { c.set_automatic(); };
  switch (update) {
    case Update::kSet:
      ops = {op_set};
      publishes = {[&] { EXPECT_EQ(pub.publish_set(set_b), Status::kOk); }};
      break;
    case Update::kSetAndLimits:
      ops = {[&](Ctrl& c) { op_set(c); op_limits(c); }};
      publishes = {[&] { EXPECT_EQ(pub.publish_set(set_b, lim_c), Status::kOk); }};
      break;
    case Update::kLimits:
      ops = {op_limits};
      publishes = {[&] { pub.publish_limits(lim_c); }};
      break;
    case Update::kManual:
      ops = {op_manual};
      publishes = {[&] { pub.publish_manual(u_manual); }};
      break;
    case Update::kManualThenAutomatic:
      ops = {op_manual, op_auto};
      publishes = {[&] { pub.publish_manual(u_manual); }, [&] { pub.publish_automatic(); }};
      break;
    case Update::kSetThenLimits:
      ops = {op_set, op_limits};
      publishes = {[&] { EXPECT_EQ(pub.publish_set(set_b), Status::kOk); }, [&] { pub.publish_limits(lim_c); }};
      break;
    case Update::kLimitsThenSet:
      ops = {op_limits, op_set};
      publishes = {[&] { pub.publish_limits(lim_c); }, [&] { EXPECT_EQ(pub.publish_set(set_b), Status::kOk); }};
      break;
  }

  adrc::test::Plant plant(k.design_a.order, k.plant_gain, 1.0, 1.0, k.h);
  std::size_t committed = 0;  // publications committed (their flag stored)
  std::size_t applied = 0;    // ... applied to the model
  std::size_t current = 0;    // the publication being made
  bool ok = true;
  auto tick = [&] {
    const Signal r = IoW::in(k.r);
    const Signal y = IoW::in(plant.y());
    const bool expect_take = pub.pending();
    const std::uint32_t taken = pub.taken();
    const Signal u = pub.step(r, y);
    const bool took = pub.taken() != taken;
    if (took != expect_take) {
      ADD_FAILURE() << "take " << took << " where pending was " << expect_take;
      ok = false;
    }
    if (took) {
      for (; applied < committed; ++applied) ops[applied](model);
    }
    const Signal u_model = model.step(r, y);
    const Signal u_before = before.step(r, y);
    if (IoW::out(u) != IoW::out(u_model)) {
      if (mixed_ticks_seen != nullptr) ++*mixed_ticks_seen;
      if (ok) {
        ADD_FAILURE() << "tick with part of an update: u = " << IoW::out(u) << ", whole update "
                      << IoW::out(u_model) << ", none " << IoW::out(u_before) << " (store " << at << ")";
      }
      ok = false;
    }
    plant.advance(IoW::out(u));
  };
  for (int i = 0; i < k.warm_ticks; ++i) tick();
  int stores = 0;
  g_at_store = [&] {
    ++stores;
    if (pub.pending()) committed = current + 1;
    if (stores == at) tick();
  };
  for (current = 0; current < publishes.size(); ++current) {
    publishes[current]();
    committed = current + 1;
  }
  g_at_store = nullptr;
  for (int i = 0; i < 8; ++i) tick();
  EXPECT_FALSE(pub.pending());
  EXPECT_EQ(applied, ops.size());
  EXPECT_EQ(pub.take_status(), Status::kOk);
  return ok ? stores : -2;
}

TYPED_TEST(Publication, EveryTickRunsTheOldOrTheNewConfigurationWhereverThePublisherIsPreempted) {
  constexpr int kOrder = adrc::test::order_of<TypeParam>();
  std::mt19937_64 rng(7100 + 10 * kOrder);
  int cases = 0, runs = 0;
  for (int n = 0; n < 40 && cases < 12; ++n) {
    const Case k = draw(rng, kOrder);
    bool accepted = true;
    for (Update update : kUpdates) {
      const int stores = run_case<TypeParam>(k, update, 0);
      if (stores == -1) {
        accepted = false;
        break;
      }
      ASSERT_GT(stores, 2) << "case " << n;
      for (int at = 1; at <= stores; ++at) {
        ASSERT_GE(run_case<TypeParam>(k, update, at), 0) << "case " << n << " update " << static_cast<int>(update)
                                                         << " store " << at;
        ++runs;
      }
    }
    if (accepted) ++cases;
  }
  EXPECT_GE(cases, 4) << "too few designs accepted";
  EXPECT_GT(runs, 100);
}

TYPED_TEST(Publication, ARefusedSetPublishesNothing) {
  using IoW = Io<TypeParam>;
  using Ctrl = decltype(TypeParam{}.c);
  constexpr int kOrder = adrc::test::order_of<TypeParam>();
  AdrcDesign good{kOrder, adrc::Seconds{kOrder == 1 ? 1.0 : 4.0}, adrc::ObserverFactor{10}, adrc::InputGain{1}};
  AdrcDesign bad = good;
  bad.b0 = 0.0;
  adrc::Published<Ctrl> pub;
  ASSERT_EQ(pub.controller().configure(IoW::set(good, 1e-3, -2.0, 2.0)), Status::kOk);
  EXPECT_EQ(pub.publish_set(IoW::set(bad, 1e-3, -2.0, 2.0)), Status::kInvalidB0);
  EXPECT_FALSE(pub.pending());
  EXPECT_EQ(pub.taken(), 0U);
}

TYPED_TEST(Publication, NothingPublishedStepsAsTheBareController) {
  using IoW = Io<TypeParam>;
  using Ctrl = decltype(TypeParam{}.c);
  constexpr int kOrder = adrc::test::order_of<TypeParam>();
  AdrcDesign d{kOrder, adrc::Seconds{kOrder == 1 ? 1.0 : 4.0}, adrc::ObserverFactor{10}, adrc::InputGain{1}};
  const auto set = IoW::set(d, 1e-3, -2.0, 2.0);
  adrc::Published<Ctrl> pub;
  Ctrl bare;
  ASSERT_EQ(pub.controller().configure(set), Status::kOk);
  ASSERT_EQ(bare.configure(set), Status::kOk);
  adrc::test::Plant plant(kOrder, 1.0, 1.0, 1.0, 1e-3);
  for (int i = 0; i < 2000; ++i) {
    const auto u = pub.step(IoW::in(1.0), IoW::in(plant.y()));
    ASSERT_EQ(IoW::out(u), IoW::out(bare.step(IoW::in(1.0), IoW::in(plant.y()))));
    plant.advance(IoW::out(u));
  }
  EXPECT_EQ(pub.taken(), 0U);
}

// ---- The control: without the mailbox an update preempted part-way tears --
// The update as a sequential copy of the controller's bytes (what apply()
// and set_limits() store, in object order): a tick after the first n bytes
// runs on the new bytes [0, n) and the old rest. For Q15 that is a gain's
// new mantissa with its old shift, or new limits with the old flags.
template <class W>
class TornWithoutMailbox : public ::testing::Test {};
TYPED_TEST_SUITE(TornWithoutMailbox, adrc::test::AllControllers, adrc::test::TypeIndexNames);

TYPED_TEST(TornWithoutMailbox, ADirectUpdatePreemptedPartWayRunsAMixedTick) {
  using IoW = Io<TypeParam>;
  using Ctrl = decltype(TypeParam{}.c);
  static_assert(std::is_trivially_copyable_v<Ctrl>);
  constexpr int kOrder = adrc::test::order_of<TypeParam>();
  std::mt19937_64 rng(7300 + kOrder);
  int mixed = 0, tried = 0;
  for (int n = 0; n < 30 && tried < 8; ++n) {
    const Case k = draw(rng, kOrder);
    const auto set_a = IoW::set(k.design_a, k.h, k.lo, k.hi);
    const auto set_b = IoW::set(k.design_b, k.h, k.lo_b, k.hi_b);
    if (set_a.status != Status::kOk || set_b.status != Status::kOk) continue;
    Ctrl old_c;
    if (old_c.configure(set_a) != Status::kOk || Ctrl{}.configure(set_b) != Status::kOk) continue;
    adrc::test::Plant plant(kOrder, k.plant_gain, 1.0, 1.0, k.h);
    for (int i = 0; i < k.warm_ticks; ++i) plant.advance(IoW::out(old_c.step(IoW::in(k.r), IoW::in(plant.y()))));
    Ctrl new_c = old_c;
    ASSERT_EQ(new_c.apply(set_b), Status::kOk);
    ++tried;
    const auto r = IoW::in(k.r);
    const auto y = IoW::in(plant.y());
    Ctrl a = old_c, b = new_c;
    const double u_old = IoW::out(a.step(r, y));
    const double u_new = IoW::out(b.step(r, y));
    for (std::size_t bytes = 4; bytes < sizeof(Ctrl); bytes += 4) {  // word stores, as the core makes them
      Ctrl torn = old_c;
      std::memcpy(static_cast<void*>(&torn), &new_c, bytes);
      const double u = IoW::out(torn.step(r, y));
      if (u != u_old && u != u_new) ++mixed;
    }
  }
  ASSERT_GT(tried, 0);
  EXPECT_GT(mixed, 0) << "no torn tick found: the control would not show what the mailbox prevents";
}

}  // namespace
