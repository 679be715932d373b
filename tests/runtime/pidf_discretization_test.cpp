// The discretised runtime PIDF against the continuous PIDF of the paper:
// frequency response (1 % in magnitude, 2 degrees in phase for
// w <= 0.02 pi / h at h = 1 ms) and the paper's experiments in closed loop
// (within 3e-3 |r| of the continuous closed loop at h = 1 ms).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc_sim/closed_loop.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/simulate.hpp"
#include "runtime_helpers.hpp"

namespace {

constexpr double kH = 0.001;
constexpr double kPi = 3.14159265358979323846;

/// Steady-state response of one channel of the runtime PIDF to a sinusoid,
/// by a least-squares fit of a sin + b cos + c over whole periods.
template <int N>
std::complex<double> measured_response(const adrc::AdrcDesign& d, double w, bool reference_channel) {
  adrc::Pidf<double, N> c;
  EXPECT_EQ(c.configure(d, adrc::Seconds{kH}), adrc::Status::kOk);
  const double period = 2.0 * kPi / w;
  const int settle = static_cast<int>(std::ceil(std::fmax(2.0 * period, 1.0) / kH));
  const int window = static_cast<int>(std::lround(4.0 * period / kH));
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (int k = 0; k < settle + window; ++k) {
    const double s = std::sin(w * k * kH);
    const double u = reference_channel ? c.step(s, 0.0) : c.step(0.0, s);
    if (k < settle) continue;
    const Eigen::Vector3d phi(std::sin(w * k * kH), std::cos(w * k * kH), 1.0);
    ata += phi * phi.transpose();
    atb += phi * u;
  }
  const Eigen::Vector3d x = ata.ldlt().solve(atb);
  return {x(0), x(1)};  // a sin + b cos = Re{(a + j b) e^{j w t}} / ... : response a + j b
}

template <int N>
void check_frequency_response(const adrc::AdrcDesign& d) {
  const auto reference = adrc_sim::pidf_equivalent(d);
  for (double w : adrc_sim::logspace(0.5, 0.02 * kPi / kH, 12)) {
    const auto expected = adrc_sim::controller_response(reference, w);
    for (bool ref_channel : {false, true}) {
      const std::complex<double> got = measured_response<N>(d, w, ref_channel);
      const std::complex<double> want = ref_channel ? expected.cr : expected.cy;
      const double mag_err = std::abs(std::abs(got) / std::abs(want) - 1.0);
      const double phase_err_deg = std::abs(std::arg(got / want)) * 180.0 / kPi;
      EXPECT_LE(mag_err, 0.01) << "order " << N << " w " << w << (ref_channel ? " Cr" : " Cy");
      EXPECT_LE(phase_err_deg, 2.0) << "order " << N << " w " << w << (ref_channel ? " Cr" : " Cy");
    }
  }
}

TEST(PidfDiscretization, FrequencyResponseMatchesContinuousOrder1) {
  check_frequency_response<1>(
      adrc::AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}});
}
TEST(PidfDiscretization, FrequencyResponseMatchesContinuousOrder2) {
  check_frequency_response<2>(
      adrc::AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}});
}

template <int N>
double worst_closed_loop_gap(const adrc::test::Experiment& e) {
  adrc::Pidf<float, N> c;
  EXPECT_EQ(c.configure(e.design, adrc::Seconds{kH}), adrc::Status::kOk);
  adrc::test::FloatAdaptor<adrc::Pidf<float, N>> a{&c};
  const auto ticks = static_cast<std::size_t>(std::lround(e.duration_s / kH)) + 1;
  const auto discrete = adrc_sim::simulate_discrete(a, adrc::test::plant_of(e), kH, ticks, e.r);
  const auto loop = adrc_sim::close_loop(adrc_sim::pidf_equivalent(e.design), adrc::test::plant_of(e));
  const auto continuous = adrc_sim::simulate_continuous_step(loop, discrete.t, e.r);
  return adrc::test::max_abs_diff(discrete.y, continuous.y) / std::fabs(e.r);
}

TEST(PidfDiscretization, PaperExperimentsMatchContinuousClosedLoop) {
  for (const auto& e : adrc::test::paper_sweeps()) {
    const double gap = e.design.order == 1 ? worst_closed_loop_gap<1>(e) : worst_closed_loop_gap<2>(e);
    std::printf("order %d K=%g T=%g: max|y_float - y_continuous| = %.3g |r|\n", e.design.order, e.gain,
                e.time_constant_s, gap);
    EXPECT_LE(gap, 3e-3);
  }
}

}  // namespace

namespace {

/// How far the shipped discrete Pidf is from the discrete ADRC in the
/// response to the measurement (the path the paper calls exact): r = 0 and
/// y the ADRC's own closed-loop output on the nominal plant, fed to both;
/// max |u_pidf - u_adrc| / max |u_adrc|. The continuous controllers and
/// PidfExact are exact; Pidf's own discretisation (ZOH filter, trapezoidal
/// integrator) is not. docs/controllers.md quotes these figures.
template <int N>
double measurement_path_gap(double h, bool exact) {
  const adrc::AdrcDesign d =
      N == 1 ? adrc::AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
             : adrc::AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const adrc::test::Experiment e{d, N, 1.0, 1.0, 1.0, N == 1 ? 2.0 : 15.0, 1.0};
  adrc::Adrc<double, N> loop;
  EXPECT_EQ(loop.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
  const auto ticks = static_cast<std::size_t>(std::lround(e.duration_s / h)) + 1;
  const auto run = adrc_sim::simulate_discrete(loop, adrc::test::plant_of(e), h, ticks, e.r);
  adrc::Adrc<double, N> a;
  adrc::Pidf<double, N> p;
  adrc::PidfExact<double, N> x;
  EXPECT_EQ(a.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
  EXPECT_EQ(p.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
  EXPECT_EQ(x.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
  std::vector<double> ua, up;
  for (double y : run.y) {
    ua.push_back(a.step(0.0, y));
    up.push_back(exact ? x.step(0.0, y) : p.step(0.0, y));
  }
  return adrc::test::max_abs_diff(ua, up) / adrc::test::max_abs(ua);
}

TEST(PidfDiscretization, ShippedPidfDiffersFromTheDiscreteAdrcByTheQuotedAmount) {
  struct Row {
    int order;
    double h;
    double lo, hi;  // the band docs/controllers.md quotes
  };
  // Measured: 1.5e-3 and 1.0e-3 at h = 1 ms, 1.3e-3 and 8.5e-3 at h = 10 ms (order 1, 2).
  for (const Row row : {Row{1, 1e-3, 1.2e-3, 1.8e-3}, Row{2, 1e-3, 8e-4, 1.2e-3}, Row{1, 1e-2, 1.1e-3, 1.6e-3},
                        Row{2, 1e-2, 7e-3, 1e-2}}) {
    const double gap = row.order == 1 ? measurement_path_gap<1>(row.h, false) : measurement_path_gap<2>(row.h, false);
    const double exact = row.order == 1 ? measurement_path_gap<1>(row.h, true) : measurement_path_gap<2>(row.h, true);
    std::printf("order %d h %g: Pidf vs Adrc, measurement path: %.3g of max |u|; PidfExact: %.2g\n", row.order,
                row.h, gap, exact);
    EXPECT_GE(gap, row.lo);
    EXPECT_LE(gap, row.hi);
    EXPECT_LE(exact, 1e-12);
  }
}

}  // namespace
