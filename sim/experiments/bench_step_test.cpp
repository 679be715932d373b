// A synthetic bench step test for the worked example of docs/tuning.md:
// the plant 2 / (0.8 s + 1) e^(-0.12 s) (unknown to the reader), sampled
// every 10 ms, u stepping from 0.5 to 1.0 at t = 1 s, Gaussian measurement
// noise of 0.3 % of the response (std::mt19937_64, seed 20). Prints CSV t,u,y.
//   build/host/sim/experiments/bench_step_test > step_test.csv
#include <cstdio>
#include <random>

#include "adrc_sim/margins.hpp"
#include "adrc_sim/plants.hpp"

int main() {
  const double h = 0.01, k_plant = 2.0, u0 = 0.5, u1 = 1.0, y_rest = 3.0;
  const auto plant = adrc_sim::as_state_space(
      adrc_sim::discretize_with_delay(adrc_sim::first_order_plant(k_plant, 0.8), h, 0.12));
  std::mt19937_64 rng(20);
  std::normal_distribution<double> noise(0.0, 0.003 * k_plant * (u1 - u0));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(plant.states());
  std::printf("t,u,y\n");
  for (int k = 0; k <= 600; ++k) {
    const double t = k * h;
    const double u = t >= 1.0 - 1e-9 ? u1 : u0;
    std::printf("%.2f,%.3f,%.5f\n", t, u, y_rest + k_plant * u0 + (plant.c * x)(0) + noise(rng));
    x = plant.a * x + plant.b.col(0) * (u - u0);
  }
}
