// adrc_tools/closed_loop_run.hpp: one closed-loop step experiment, tick by
// tick, with the semantics of tests/golden/README.md (adrc_sim::simulate_discrete:
// plant discretised exactly by ZOH, all states zero at k = 0, u(k) from r(k)
// and y(k), the limited u held over the tick and seen by the controller).
//
// The controller is a runtime controller of the core (adrc::Adrc<T, N> and
// adrc::Pidf<T, N> in double or float, adrc::Q15Adrc<N> and adrc::Q15Pidf<N>
// with y and r quantised to Q15) or the paper's comparison controller
// (adrc_sim::suggested_pi / suggested_pid, discretised by ZOH, double only).
// Host-only: allocates, throws UsageError.
#pragma once

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "adrc/q15_design.hpp"
#include "adrc/tuning.hpp"
#include "adrc_sim/simulate.hpp"
#include "adrc_sim/state_space.hpp"

namespace adrc::tools {

enum class ControllerKind {
  kAdrc,       ///< adrc::Adrc / adrc::Q15Adrc
  kPidf,       ///< adrc::Pidf / adrc::Q15Pidf with the paper's equivalent gains
  kPidfExact,  ///< adrc::PidfExact / adrc::Q15PidfExact: the exact discrete equivalent of the discrete ADRC
  kSuggested,  ///< the paper's comparison PI (order 1) or PID (order 2)
};
enum class Arithmetic { kDouble, kFloat, kQ15 };

/// The largest dead-time compensation the tools run, in samples: the
/// delay-aware ADRC's in double and float (adrc::internal::kMaxDelayCapacity,
/// 4096), the Q15 one's (adrc::kMaxQ15DelaySamples, 255: one byte of the set).
[[nodiscard]] int max_delay_compensation(Arithmetic arithmetic);
/// The one check of a --delay-compensation (check, sim, the command line):
/// throws UsageError naming it for d outside 0 .. max_delay_compensation(),
/// or d > 0 with another controller than the ADRC.
void check_delay_compensation(int d, ControllerKind controller, Arithmetic arithmetic);

/// The plants of the paper's text: K / (T s + 1) (order 1) and
/// K / (T^2 s^2 + 2 D T s + 1) (order 2), T in seconds; or the integrating
/// plant K / s (`integrating`: order, T and D unused).
struct PlantSpec {
  int order = 1;
  double gain = 1.0;
  double time_constant_s = 1.0;
  double damping = 1.0;  ///< order 2 only
  bool integrating = false;
};
[[nodiscard]] adrc_sim::StateSpace make_plant(const PlantSpec& plant);

/// The paper's comparison controller for the design's order as a discrete
/// two-input controller [r, y] -> u: the continuous state space of
/// adrc_sim::suggested_pi / suggested_pid discretised by ZOH (its inputs held
/// over each tick), u(k) = C x(k) + D [r(k), y(k)].
[[nodiscard]] adrc_sim::StateSpace suggested_discrete(int order, double sample_period_s);

struct RunSpec {
  AdrcDesign design;
  double sample_period_s = 1e-3;
  adrc_sim::StateSpace plant;  ///< continuous, strictly proper, SISO
  double r = 1.0;              ///< step size, applied from k = 0
  double duration_s = 1.0;     ///< ticks k = 0 .. round(duration_s / h)
  std::optional<double> u_min, u_max;  ///< magnitude limits, units of u
  std::optional<double> u_ff;          ///< constant feed-forward from k = 0, units of u (step(r, y, u_ff))
  ControllerKind controller = ControllerKind::kAdrc;
  Arithmetic arithmetic = Arithmetic::kDouble;
  /// Q15 full scales; each one not given defaults to default_q15_scaling().
  std::optional<double> y_full_scale, u_full_scale;
  // What practitioners simulate besides the step (adrc sim --delay, --noise,
  // --load-step, --rate, --manual-until):
  double delay_s = 0.0;                ///< dead time between the applied command and the plant input, s
  double noise_sigma = 0.0;            ///< Gaussian noise on the y the controller sees (std::mt19937_64, seed)
  unsigned long long seed = 1;
  std::optional<std::pair<double, double>> load_step;     ///< (T, V): V added to the command from t >= T (it reaches the plant after the dead time)
  std::optional<double> rate_per_s;                       ///< rate limit of the controller's command, units of u / s
  std::optional<std::pair<double, double>> manual_until;  ///< (T, U): manual with command U while t < T
  int delay_compensation = 0;  ///< ADRC in double or float: the delay-aware observer's d (adrc::DelayAwareAdrc), samples
};

struct RunResult {
  adrc_sim::Trajectory trajectory;  ///< y is the plant output, u the applied command
  std::vector<double> y_measured;   ///< with noise: what the controller saw
  std::optional<Q15Scaling> scaling;  ///< the full scales used (Q15 runs)
};

/// Number of ticks of a run: round(duration / h) + 1.
[[nodiscard]] std::size_t tick_count(double duration_s, double sample_period_s);

/// The default Q15 full scales for a run: twice the largest |y| or |r| and
/// twice the largest |u| of the same controller in double (1 where that is
/// 0); U is raised to the largest finite |limit| so that the limits fit.
[[nodiscard]] Q15Scaling default_q15_scaling(const RunSpec& spec);

/// Runs the experiment. Throws UsageError naming the option at fault when the
/// core rejects the design, the limits or the Q15 scaling.
[[nodiscard]] RunResult run_closed_loop(const RunSpec& spec);

/// The Q15 full scales a Q15 run uses: --y-scale and --u-scale where given,
/// else default_q15_scaling(). Throws UsageError when the double run
/// diverges and a full scale is not given.
[[nodiscard]] Q15Scaling q15_scaling_of(const RunSpec& spec);

/// A controller that runs outside this process (`adrc pil`: on a target,
/// over a serial link), driven by the loop of run_closed_loop().
class ExternalController {
 public:
  virtual ~ExternalController() = default;
  /// The command of tick k, units of u, for the reference r and the
  /// measurement y the controller sees (noise included); `manual` is true
  /// while the run's manual mode (RunSpec::manual_until) holds.
  virtual double step(std::size_t k, double r, double y, bool manual) = 0;
};

/// The experiment of run_closed_loop() with the plant, dead time, noise
/// and load step simulated here and the controller outside. No checks of
/// the spec: run run_closed_loop() on it first.
[[nodiscard]] RunResult run_closed_loop_with(const RunSpec& spec, ExternalController& controller);

/// CSV with the header `k,t,r,y,u` (and y_measured when given), one row per tick, numbers in %.17g.
void write_csv(std::FILE* out, const adrc_sim::Trajectory& trajectory, const std::vector<double>& y_measured = {});
/// The same with more columns: `extra_header` (",a,b") after the header,
/// extra_cells[k] (",x,y") after row k.
void write_csv(std::FILE* out, const adrc_sim::Trajectory& trajectory, const std::vector<double>& y_measured,
               const std::string& extra_header, const std::vector<std::string>& extra_cells);

/// Step-response figures of merit for a constant reference r != 0.
struct StepMetrics {
  double overshoot_pct = 0.0;     ///< max(0, max((y - r) sign r)) / |r| * 100
  double settling_time_s = 0.0;   ///< first t after which |y - r| <= band |r| stays; NaN if not within the run
  double iae = 0.0;               ///< sum |r - y| h (rectangle rule), units of y times s
};
[[nodiscard]] StepMetrics step_metrics(const adrc_sim::Trajectory& trajectory, double sample_period_s,
                                       double band = 0.02);

}  // namespace adrc::tools
