// Design, then apply: every float and double controller
// has a constexpr design() that returns its coefficient set with a Status,
// configure(set) that installs it at start-up, and apply(set) that installs
// it at run time without a jump of the command. configure(design, h, ...)
// and retune(design, h) are design() followed by configure(set) / apply(set).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Status;

// Sets computed at compile time (the firmware pattern of docs/controllers.md).
constexpr AdrcDesign kOrder1{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
constexpr AdrcDesign kOrder2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
constexpr auto kAdrc1Set = adrc::Adrc1f::design(kOrder1, adrc::Seconds{1e-3}, {-6.0F, 6.0F});
constexpr auto kAdrc2Set = adrc::Adrc2d::design(kOrder2, adrc::Seconds{1e-3}, {-3.0, 3.0, adrc::PerSecond{20.0}});
constexpr auto kPidf1Set = adrc::Pidf1f::design(kOrder1, adrc::Seconds{1e-3});
constexpr auto kPidf2Set = adrc::Pidf2d::design(kOrder2, adrc::Seconds{1e-4});
constexpr auto kExact1Set = adrc::PidfExact<float, 1>::design(kOrder1, adrc::Seconds{1e-3});
constexpr auto kExact2Set = adrc::PidfExact<double, 2>::design(kOrder2, adrc::Seconds{1e-3});
static_assert(kAdrc1Set.status == Status::kOk && kAdrc2Set.status == Status::kOk && kPidf1Set.status == Status::kOk &&
              kPidf2Set.status == Status::kOk && kExact1Set.status == Status::kOk && kExact2Set.status == Status::kOk);
static_assert(std::is_trivially_copyable_v<decltype(kAdrc1Set)> && std::is_trivially_copyable_v<decltype(kPidf2Set)> &&
              std::is_trivially_copyable_v<decltype(kExact2Set)>);
// A refused design says why, at compile time too.
static_assert(adrc::Adrc1f::design(kOrder2, adrc::Seconds{1e-3}).status == Status::kOrderMismatch);
static_assert(adrc::Pidf1f::design(kOrder1, adrc::Seconds{-1.0}).status == Status::kInvalidSamplePeriod);
static_assert(adrc::PidfExact<float, 2>::design(kOrder2, adrc::Seconds{1e-3}, {1.0F, -1.0F}).status ==
              Status::kInvalidLimits);

template <typename Ctrl>
struct Family;

template <typename T, int N>
struct Family<adrc::Adrc<T, N>> {
  static constexpr AdrcDesign design(double tsettle_s) {
    return {N, adrc::Seconds{tsettle_s}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  }
  static auto designed(double tsettle_s, double h, const adrc::OutputLimits<T>& lim) {
    return adrc::Adrc<T, N>::design(design(tsettle_s), adrc::Seconds{h}, lim);
  }
  static Status configure(adrc::Adrc<T, N>& c, double tsettle_s, double h, const adrc::OutputLimits<T>& lim) {
    return c.configure(design(tsettle_s), adrc::Seconds{h}, lim);
  }
};

template <typename T, int N>
struct Family<adrc::Pidf<T, N>> {
  static constexpr AdrcDesign design(double tsettle_s) {
    return {N, adrc::Seconds{tsettle_s}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  }
  static adrc::PidfOptions<T> options(const adrc::OutputLimits<T>& lim) {
    adrc::PidfOptions<T> o;
    o.limits = lim;
    return o;
  }
  static auto designed(double tsettle_s, double h, const adrc::OutputLimits<T>& lim) {
    return adrc::Pidf<T, N>::design(design(tsettle_s), adrc::Seconds{h}, options(lim));
  }
  static Status configure(adrc::Pidf<T, N>& c, double tsettle_s, double h, const adrc::OutputLimits<T>& lim) {
    return c.configure(design(tsettle_s), adrc::Seconds{h}, options(lim));
  }
};

template <typename T, int N>
struct Family<adrc::PidfExact<T, N>> {
  static constexpr AdrcDesign design(double tsettle_s) {
    return {N, adrc::Seconds{tsettle_s}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  }
  static auto designed(double tsettle_s, double h, const adrc::OutputLimits<T>& lim) {
    return adrc::PidfExact<T, N>::design(design(tsettle_s), adrc::Seconds{h}, lim);
  }
  static Status configure(adrc::PidfExact<T, N>& c, double tsettle_s, double h, const adrc::OutputLimits<T>& lim) {
    return c.configure(design(tsettle_s), adrc::Seconds{h}, lim);
  }
};

template <typename Ctrl>
struct Value {
  using Type = std::decay_t<decltype(std::declval<Ctrl>().applied_command())>;
  static constexpr int kOrder = Ctrl::kOrder;
};

template <typename Ctrl>
class DesignApply : public ::testing::Test {
 protected:
  using Sample = typename Value<Ctrl>::Type;
  static constexpr int kOrder = Value<Ctrl>::kOrder;
  using Fam = Family<Ctrl>;
  static constexpr double kH = 1e-3;
  static adrc::OutputLimits<Sample> limits() { return {Sample(-4), Sample(4)}; }

  /// A closed loop on the paper's nominal plant (K = T = D = 1); returns the commands.
  /// `between(k, ctrl)` runs before tick k.
  template <typename Between>
  std::vector<Sample> run(Ctrl& c, int ticks, Between between) {
    adrc::test::Plant plant(kOrder, 1.0, 1.0, 1.0, kH);
    std::vector<Sample> u;
    for (int k = 0; k < ticks; ++k) {
      between(k, c);
      u.push_back(c.step(Sample(1), static_cast<Sample>(plant.y())));
      plant.advance(static_cast<double>(u.back()));
    }
    return u;
  }
  int ticks() const { return kOrder == 1 ? 1500 : 6000; }

  /// `ticks` ticks at reference r on `plant`, from the last command u; returns
  /// the largest change of the command from one tick to the next (u is left
  /// at the last command).
  static double run_on(Ctrl& c, adrc::test::Plant& plant, Sample r, int ticks, Sample& u) {
    double largest = 0.0;
    for (int k = 0; k < ticks; ++k) {
      const Sample next = c.step(r, static_cast<Sample>(plant.y()));
      largest = std::max(largest, std::abs(static_cast<double>(next) - static_cast<double>(u)));
      u = next;
      plant.advance(static_cast<double>(u));
    }
    return largest;
  }
};

using Controllers = ::testing::Types<adrc::Adrc<float, 1>, adrc::Adrc<float, 2>, adrc::Adrc<double, 1>,
                                     adrc::Adrc<double, 2>, adrc::Pidf<float, 1>, adrc::Pidf<float, 2>,
                                     adrc::Pidf<double, 1>, adrc::Pidf<double, 2>, adrc::PidfExact<float, 1>,
                                     adrc::PidfExact<float, 2>, adrc::PidfExact<double, 1>,
                                     adrc::PidfExact<double, 2>>;
TYPED_TEST_SUITE(DesignApply, Controllers, adrc::test::TypeIndexNames);

TYPED_TEST(DesignApply, ConfigureFromASetEqualsConfigureFromTheDesign) {
  using F = typename TestFixture::Fam;
  TypeParam a, b;
  ASSERT_EQ(F::configure(a, 1.0 * this->kOrder, this->kH, this->limits()), Status::kOk);
  ASSERT_EQ(b.configure(F::designed(1.0 * this->kOrder, this->kH, this->limits())), Status::kOk);
  const auto none = [](int, TypeParam&) {};
  EXPECT_EQ(this->run(a, this->ticks(), none), this->run(b, this->ticks(), none));  // bit for bit
}

TYPED_TEST(DesignApply, RetuneIsApplyOfTheDesignWithTheLimitsInForce) {
  using F = typename TestFixture::Fam;
  TypeParam a, b;
  ASSERT_EQ(F::configure(a, 1.0 * this->kOrder, this->kH, this->limits()), Status::kOk);
  b = a;
  const int at = this->ticks() / 5;  // in the transient
  const auto by_retune = [&](int k, TypeParam& c) {
    if (k == at) {
      ASSERT_EQ(c.retune(F::design(0.5 * this->kOrder), adrc::Seconds{this->kH}), Status::kOk);
    }
  };
  const auto by_apply = [&](int k, TypeParam& c) {
    if (k == at) {
      ASSERT_EQ(c.apply(F::designed(0.5 * this->kOrder, this->kH, c.limits())), Status::kOk);
    }
  };
  EXPECT_EQ(this->run(a, this->ticks(), by_retune), this->run(b, this->ticks(), by_apply));
  EXPECT_EQ(a.limits().u_max, this->limits().u_max);
}

TYPED_TEST(DesignApply, ApplyingTheSetInForceChangesNothingButRounding) {
  using T = typename TestFixture::Sample;
  using F = typename TestFixture::Fam;
  TypeParam a, b;
  ASSERT_EQ(F::configure(a, 1.0 * this->kOrder, this->kH, this->limits()), Status::kOk);
  b = a;
  const int at = this->ticks() / 5;
  const auto none = [](int, TypeParam&) {};
  const auto same = [&](int k, TypeParam& c) {
    if (k == at) {
      ASSERT_EQ(c.apply(adrc::Designed<typename TypeParam::Coefficients>{Status::kOk, c.coefficients()}), Status::kOk);
    }
  };
  const std::vector<T> ua = this->run(a, this->ticks(), none);
  const std::vector<T> ub = this->run(b, this->ticks(), same);
  const double eps = std::is_same_v<T, float> ? 1e-5 : 1e-12;
  for (std::size_t k = 0; k < ua.size(); ++k) {
    ASSERT_NEAR(static_cast<double>(ua[k]), static_cast<double>(ub[k]), eps) << "tick " << k;
  }
}

TYPED_TEST(DesignApply, ApplyIsBumplessInSteadyStateAndInstallsTheNewLimits) {
  using T = typename TestFixture::Sample;
  using F = typename TestFixture::Fam;
  TypeParam c;
  ASSERT_EQ(F::configure(c, 1.0 * this->kOrder, this->kH, this->limits()), Status::kOk);
  adrc::test::Plant plant(this->kOrder, 1.0, 1.0, 1.0, this->kH);
  T u = T(0);
  (void)this->run_on(c, plant, T(1), 40 * this->ticks(), u);  // settled
  const T y = static_cast<T>(plant.y());
  const auto set = F::designed(0.4 * this->kOrder, this->kH, {T(-2), T(2), adrc::PerSecond{50}});
  ASSERT_EQ(c.apply(set), Status::kOk);
  EXPECT_EQ(c.limits().u_max, T(2));
  EXPECT_EQ(c.limits().rate_per_s, T(50));
  const T after = c.step(T(1), y);
  const double eps = std::is_same_v<T, float> ? 1e-5 : 1e-10;
  EXPECT_NEAR(static_cast<double>(after), static_cast<double>(u), eps);
}

// The set's rate limit binds from the first tick after apply() (the float
// controllers' sets carry whether they need the general path, so apply()
// does not test the limits).
TYPED_TEST(DesignApply, ARateLimitOfTheAppliedSetBindsOnTheNextTick) {
  using T = typename TestFixture::Sample;
  using F = typename TestFixture::Fam;
  TypeParam c;
  ASSERT_EQ(F::configure(c, 1.0 * this->kOrder, this->kH, this->limits()), Status::kOk);
  adrc::test::Plant plant(this->kOrder, 1.0, 1.0, 1.0, this->kH);
  T u = T(0);
  (void)this->run_on(c, plant, T(1), 10 * this->ticks(), u);
  const double step_per_tick = 5.0 * this->kH;
  ASSERT_EQ(c.apply(F::designed(1.0 * this->kOrder, this->kH, {T(-4), T(4), adrc::PerSecond{5}})), Status::kOk);
  double worst = this->run_on(c, plant, T(3), 50, u);  // a reference step that asks for a fast change of u
  EXPECT_LE(worst, step_per_tick * (1.0 + 1e-5));
  EXPECT_GT(worst, 0.5 * step_per_tick);  // the step did move the command
  // And a set without a rate limit frees it again.
  ASSERT_EQ(c.apply(F::designed(1.0 * this->kOrder, this->kH, this->limits())), Status::kOk);
  worst = this->run_on(c, plant, T(-3), 50, u);
  EXPECT_GT(worst, 10.0 * step_per_tick);
}

TYPED_TEST(DesignApply, ARefusedSetChangesNothing) {
  using T = typename TestFixture::Sample;
  using F = typename TestFixture::Fam;
  TypeParam a, b;
  ASSERT_EQ(F::configure(a, 1.0 * this->kOrder, this->kH, this->limits()), Status::kOk);
  (void)this->run(a, 100, [](int, TypeParam&) {});  // in a transient
  b = a;
  const auto bad = F::designed(-1.0, this->kH, this->limits());
  ASSERT_EQ(bad.status, Status::kInvalidSettlingTime);
  EXPECT_EQ(a.apply(bad), Status::kInvalidSettlingTime);
  EXPECT_EQ(a.configure(bad), Status::kInvalidSettlingTime);
  const auto none = [](int, TypeParam&) {};
  EXPECT_EQ(this->run(a, 200, none), this->run(b, 200, none));
  EXPECT_EQ(a.limits().u_max, T(4));
}

}  // namespace
