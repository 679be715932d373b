// One contract for every controller (docs/controllers.md,
// "One contract"): the same checks, over random designs, for the 18
// controllers (Adrc, Pidf, PidfExact; orders 1 and 2; float, double, Q15).
// switching_test.cpp checks the other rows (the initial command inside the
// limits, bumpless manual to automatic, re-tuning in a transient).
// - retune() keeps the limits in force; apply() installs the set's own;
// - set_limits() acts from the next tick and keeps the state;
// - a refused set or limits change nothing: the trajectory afterwards is the
//   same, bit for bit, as the one of a copy that was never asked.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "controller_wrappers.hpp"
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::Status;
using adrc::test::Case;
using adrc::test::draw;
using adrc::test::order_of;

template <typename W>
class Contract : public ::testing::Test {};
TYPED_TEST_SUITE(Contract, adrc::test::AllControllers, adrc::test::TypeIndexNames);

/// Runs `ticks` ticks of the closed loop from the wrapper's state, returns the commands.
template <typename W>
std::vector<double> run(W& w, const Case& k, adrc::test::Plant& plant, int ticks) {
  std::vector<double> u;
  for (int t = 0; t < ticks; ++t) {
    u.push_back(w.step(k.r, plant.y(), k.u_ff));
    plant.advance(u.back());
  }
  return u;
}

/// The limits of the contract tests: tight enough that a step of the
/// reference drives every design into them within a few ticks.
constexpr double kLo = -0.25, kHi = 0.25;

/// The widest limits a controller takes: none for float and double, full
/// scale for Q15 (the same as no limits there).
template <typename W>
constexpr double widest() {
  if constexpr (W::lsb() > 0.0) {
    return W::kU;
  } else {
    return 1e30;
  }
}

/// The largest |u| of a run.
double largest(const std::vector<double>& u) {
  double m = 0.0;
  for (const double v : u) m = std::max(m, std::fabs(v));
  return m;
}

// Re-tuned, a controller keeps the limits in force; applied, a set brings
// its own. The reference is far from y, so the command goes to a limit.
TYPED_TEST(Contract, RetuneKeepsTheLimitsApplyInstallsTheSets) {
  constexpr int kOrder = order_of<TypeParam>();
  std::mt19937_64 rng(6000 + kOrder);
  int checked = 0;
  for (int i = 0; i < 20; ++i) {
    Case k = draw(rng, kOrder);
    k.r = 3.0 * (k.r > 0.0 ? 1.0 : -1.0);  // far outside what +-0.25 can reach
    TypeParam w;
    if (w.configure_limited(k, kLo, kHi) != Status::kOk) continue;
    TypeParam applied = w;
    if (w.retune(k) != Status::kOk) continue;  // a Q15 design refused
    adrc::test::Plant plant(kOrder, k.plant_gain, k.plant_time_s, 1.0, k.h);
    const std::vector<double> u = run(w, k, plant, 50);
    EXPECT_LE(largest(u), kHi + TypeParam::lsb()) << "case " << i << ": the re-tune dropped the limits";
    EXPECT_GE(largest(u), kHi - TypeParam::lsb()) << "case " << i << ": the limit was not reached";

    ASSERT_EQ(applied.apply_limited(k, 2.0 * kLo, 2.0 * kHi), Status::kOk) << "case " << i;
    adrc::test::Plant plant_applied(kOrder, k.plant_gain, k.plant_time_s, 1.0, k.h);
    const std::vector<double> v = run(applied, k, plant_applied, 50);
    EXPECT_LE(largest(v), 2.0 * kHi + TypeParam::lsb()) << "case " << i << ": the set's limits";
    EXPECT_GE(largest(v), 2.0 * kHi - TypeParam::lsb()) << "case " << i << ": still the old limits";
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// set_limits() acts from the next tick; the state is kept: with limits that
// do not act, the trajectory is the one without the call, bit for bit.
TYPED_TEST(Contract, SetLimitsActsAtTheNextTickAndKeepsTheState) {
  constexpr int kOrder = order_of<TypeParam>();
  std::mt19937_64 rng(7000 + kOrder);
  int checked = 0;
  for (int i = 0; i < 20; ++i) {
    Case k = draw(rng, kOrder);
    TypeParam w;
    if (w.configure(k) != Status::kOk) continue;
    adrc::test::Plant plant(kOrder, k.plant_gain, k.plant_time_s, 1.0, k.h);
    (void)run(w, k, plant, k.ticks_before);

    TypeParam same = w;  // wide limits that never act: nothing changes
    adrc::test::Plant plant_same = plant;
    ASSERT_EQ(same.set_limits(k, -widest<TypeParam>(), widest<TypeParam>()), Status::kOk) << "case " << i;
    adrc::test::Plant plant_ref = plant;
    TypeParam ref = w;
    EXPECT_EQ(run(same, k, plant_same, 50), run(ref, k, plant_ref, 50)) << "case " << i;

    ASSERT_EQ(w.set_limits(k, kLo, kHi), Status::kOk) << "case " << i;
    k.r *= 10.0;  // drive it into the limits
    for (const double u : run(w, k, plant, 50)) {
      EXPECT_GE(u, kLo - TypeParam::lsb()) << "case " << i;
      EXPECT_LE(u, kHi + TypeParam::lsb()) << "case " << i;
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// A refused set (apply, retune, configure) or refused limits change
// nothing: the status says why, and the controller runs on exactly as a
// copy that was never asked.
TYPED_TEST(Contract, RefusedInputChangesNothing) {
  constexpr int kOrder = order_of<TypeParam>();
  std::mt19937_64 rng(8000 + kOrder);
  int checked = 0;
  for (int i = 0; i < 20; ++i) {
    const Case k = draw(rng, kOrder);
    TypeParam w;
    if (w.configure_limited(k, -2.0, 2.0) != Status::kOk) continue;
    adrc::test::Plant plant(kOrder, k.plant_gain, k.plant_time_s, 1.0, k.h);
    (void)run(w, k, plant, k.ticks_before);
    const TypeParam untouched = w;

    EXPECT_EQ(w.apply_refused(k), Status::kInvalidB0) << "case " << i;
    Case bad = k;
    bad.retuned.b0 = 0.0;
    EXPECT_EQ(w.retune(bad), Status::kInvalidB0) << "case " << i;
    bad.design.b0 = 0.0;
    EXPECT_EQ(w.configure(bad), Status::kInvalidB0) << "case " << i;
    EXPECT_EQ(w.set_limits(k, 1.0, -1.0), Status::kInvalidLimits) << "case " << i;

    TypeParam copy = untouched;
    adrc::test::Plant plant_copy = plant;
    EXPECT_EQ(run(w, k, plant, 100), run(copy, k, plant_copy, 100)) << "case " << i;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
