// bench/host/bench_host.cpp: host throughput with Google Benchmark.
//
// step/<ctrl>/<arith>: ns per step() over the closed-loop scenario of
// bench/scenario.hpp (the firmware's): the loop's r(k), y(k) are recorded
// once, then every iteration replays them through a fresh copy of the
// configured controller. Counter `step`: time per call.
// paper_sweep/<arith>: one full simulation of the paper's K and T sweeps (the
// stable cases of tests/runtime/runtime_helpers.hpp, ADRC and PIDF each),
// with the runtime controllers on adrc_sim's exact ZOH plant (Eigen), as the
// runtime tests run them. Counter `closed_loop`: time per closed loop.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "adrc_sim/simulate.hpp"
#include "runtime_helpers.hpp"
#include "scenario.hpp"

namespace {

using adrc::bench::FloatSamples;
using adrc::bench::Q15Samples;

template <typename Ctrl, typename S>
S call_step(Ctrl& c, S r, S y) {
  if constexpr (std::is_same_v<S, float>) {
    return c.step(r, y);
  } else {
    return c.step(adrc::Q15::from_raw(r), adrc::Q15::from_raw(y)).raw();
  }
}

template <typename Ctrl, typename Samples, int Order>
void bm_step(benchmark::State& state) {
  using S = typename Samples::Sample;
  const adrc::bench::OrderScenario& s = adrc::bench::scenario<Order>();
  constexpr adrc::bench::FloatScaling fs = adrc::bench::float_scaling(adrc::bench::scenario<Order>().scaling);
  Ctrl initial;
  if (adrc::bench::configure(initial) != adrc::Status::kOk) {
    state.SkipWithError("configure failed");
    return;
  }
  const S r = Samples::from_value(static_cast<float>(adrc::bench::kReference), fs);
  std::vector<S> y(static_cast<std::size_t>(s.ticks));
  {
    Ctrl c = initial;
    adrc::bench::Plant<float> plant(Order, adrc::bench::kSamplePeriod_s);
    for (auto& yk : y) {
      yk = Samples::from_value(plant.y(), fs);
      plant.advance(Samples::to_value(call_step(c, r, yk), fs));
    }
  }
  for (auto _ : state) {
    Ctrl c = initial;
    for (const S yk : y) benchmark::DoNotOptimize(call_step(c, r, yk));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.ticks));
  state.counters["step"] = benchmark::Counter(static_cast<double>(s.ticks),
                                              benchmark::Counter::kIsIterationInvariantRate |
                                                  benchmark::Counter::kInvert);
}

// ---- The paper's sweeps ---------------------------------------------------------

enum class Arith { kDouble, kFloat, kQ15 };

struct SweepCase {
  adrc::test::Experiment e;
  adrc_sim::StateSpace plant;
  std::size_t ticks;
  adrc::Q15Scaling adrc_scaling;  // twice the largest |y|, |u| of the double loop
  adrc::Q15Scaling pidf_scaling;
};

template <typename Ctrl>
adrc::Q15Scaling scaling_of(Ctrl& c, const SweepCase& s) {
  const adrc_sim::Trajectory t = adrc_sim::simulate_discrete(c, s.plant, adrc::bench::kSamplePeriod_s, s.ticks, s.e.r);
  return {adrc::YFullScale{2.0 * std::fmax(adrc::test::max_abs(t.y), std::fabs(s.e.r))},
          adrc::UFullScale{2.0 * adrc::test::max_abs(t.u)}};
}

std::vector<SweepCase> sweep_cases() {
  std::vector<SweepCase> out;
  const double h = adrc::bench::kSamplePeriod_s;
  for (const auto& e : adrc::test::paper_sweeps()) {
    SweepCase s{e, adrc::test::plant_of(e), static_cast<std::size_t>(std::lround(e.duration_s / h)) + 1, {}, {}};
    if (e.design.order == 1) {
      adrc::Adrc1d a;
      adrc::Pidf1d p;
      if (a.configure(e.design, adrc::Seconds{h}) != adrc::Status::kOk ||
          p.configure(e.design, adrc::Seconds{h}) != adrc::Status::kOk)
        continue;
      s.adrc_scaling = scaling_of(a, s);
      s.pidf_scaling = scaling_of(p, s);
    } else {
      adrc::Adrc2d a;
      adrc::Pidf2d p;
      if (a.configure(e.design, adrc::Seconds{h}) != adrc::Status::kOk ||
          p.configure(e.design, adrc::Seconds{h}) != adrc::Status::kOk)
        continue;
      s.adrc_scaling = scaling_of(a, s);
      s.pidf_scaling = scaling_of(p, s);
    }
    out.push_back(s);
  }
  return out;
}

template <typename Ctrl>
double simulate(Ctrl& c, const SweepCase& s) {
  return adrc_sim::simulate_discrete(c, s.plant, adrc::bench::kSamplePeriod_s, s.ticks, s.e.r).y.back();
}

/// Both controllers of the case's order in the arithmetic; returns a result to keep.
template <int N>
double run_case(const SweepCase& s, Arith arith) {
  const double h = adrc::bench::kSamplePeriod_s;
  double sum = 0.0;
  if (arith == Arith::kDouble) {
    adrc::Adrc<double, N> a;
    adrc::Pidf<double, N> p;
    if (a.configure(s.e.design, adrc::Seconds{h}) == adrc::Status::kOk) sum += simulate(a, s);
    if (p.configure(s.e.design, adrc::Seconds{h}) == adrc::Status::kOk) sum += simulate(p, s);
  } else if (arith == Arith::kFloat) {
    adrc::Adrc<float, N> a;
    adrc::Pidf<float, N> p;
    adrc::test::FloatAdaptor<adrc::Adrc<float, N>> aa{&a};
    adrc::test::FloatAdaptor<adrc::Pidf<float, N>> pa{&p};
    if (a.configure(s.e.design, adrc::Seconds{h}) == adrc::Status::kOk) sum += simulate(aa, s);
    if (p.configure(s.e.design, adrc::Seconds{h}) == adrc::Status::kOk) sum += simulate(pa, s);
  } else {
    adrc::Q15Adrc<N> a;
    adrc::Q15Pidf<N> p;
    adrc::test::Q15Adaptor<adrc::Q15Adrc<N>> aa{&a, s.adrc_scaling};
    adrc::test::Q15Adaptor<adrc::Q15Pidf<N>> pa{&p, s.pidf_scaling};
    if (a.configure(adrc::design_q15_adrc<N>(s.e.design, adrc::Seconds{h}, s.adrc_scaling)) == adrc::Status::kOk)
      sum += simulate(aa, s);
    if (p.configure(adrc::design_q15_pidf<N>(s.e.design, adrc::Seconds{h}, s.pidf_scaling)) == adrc::Status::kOk)
      sum += simulate(pa, s);
  }
  return sum;
}

void bm_paper_sweep(benchmark::State& state, Arith arith) {
  const std::vector<SweepCase> cases = sweep_cases();
  std::int64_t ticks = 0;
  for (const auto& s : cases) ticks += 2 * static_cast<std::int64_t>(s.ticks);
  for (auto _ : state) {
    for (const auto& s : cases) {
      benchmark::DoNotOptimize(s.e.design.order == 1 ? run_case<1>(s, arith) : run_case<2>(s, arith));
    }
  }
  state.counters["closed_loops"] = static_cast<double>(2 * cases.size());
  state.counters["closed_loop"] = benchmark::Counter(static_cast<double>(2 * cases.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
  state.SetItemsProcessed(state.iterations() * ticks);
}

}  // namespace

BENCHMARK(bm_step<adrc::Adrc1f, FloatSamples, 1>)->Name("step/adrc1/float");
BENCHMARK(bm_step<adrc::Adrc2f, FloatSamples, 2>)->Name("step/adrc2/float");
BENCHMARK(bm_step<adrc::Pidf1f, FloatSamples, 1>)->Name("step/pidf1/float");
BENCHMARK(bm_step<adrc::Pidf2f, FloatSamples, 2>)->Name("step/pidf2/float");
BENCHMARK(bm_step<adrc::Q15Adrc<1>, Q15Samples, 1>)->Name("step/adrc1/q15");
BENCHMARK(bm_step<adrc::Q15Adrc<2>, Q15Samples, 2>)->Name("step/adrc2/q15");
BENCHMARK(bm_step<adrc::Q15Pidf<1>, Q15Samples, 1>)->Name("step/pidf1/q15");
BENCHMARK(bm_step<adrc::Q15Pidf<2>, Q15Samples, 2>)->Name("step/pidf2/q15");
BENCHMARK_CAPTURE(bm_paper_sweep, double, Arith::kDouble)->Name("paper_sweep/double")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bm_paper_sweep, float, Arith::kFloat)->Name("paper_sweep/float")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bm_paper_sweep, q15, Arith::kQ15)->Name("paper_sweep/q15")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
