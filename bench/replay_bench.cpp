// tmbs replay: an iteration of the drive-file iteration on a 60 s target at 1 kHz (one
// closed-loop run of the drive, and the correction through the inverse response), with lag
// and with the example hydraulic actuators; the identification of the response once.

#if __has_include("tmbs/sim/replay.hpp")

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "hydraulic_example.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/replay.hpp"

namespace tmbs::bench {
namespace {

constexpr double kDt = 1e-3;
constexpr double kDuration = 60.0;

/// Heave and pitch with content from 0.7 to 6.3 Hz, faded in and out over 2 s.
void hull_like_target(std::vector<double>& time_s, std::vector<Vector6d>& pose) {
  const auto samples = static_cast<std::size_t>(std::lround(kDuration / kDt)) + 1;
  for (std::size_t s = 0; s < samples; ++s) {
    const double t = static_cast<double>(s) * kDt;
    const double fade_s = std::min({2.0, t, kDuration - t});
    const double fade = 0.5 - 0.5 * std::cos(std::numbers::pi * std::max(0.0, fade_s) / 2.0);
    Vector6d p = Vector6d::Zero();
    for (int k = 0; k < 8; ++k) {
      const double f_hz = 0.7 + 0.8 * k;
      p(5) += fade * 0.3 / (1 + k) * std::sin(2 * std::numbers::pi * f_hz * t + k);
      p(1) += fade * 0.006 / (1 + k) * std::sin(2 * std::numbers::pi * f_hz * t + 2 * k);
    }
    time_s.push_back(t);
    pose.push_back(p);
  }
}

sim::ServoOptions replay_loop(bool hydraulic) {
  sim::ServoOptions loop;
  loop.relative_tolerance = 1e-7;  // tmbs replay's default
  loop.absolute_tolerance = 1e-7;
  loop.servo.feedforward = Feedforward::kWeight;
  loop.servo.actuator = hydraulic ? ActuatorType::kHydraulic : ActuatorType::kLag;
  loop.servo.hydraulic = testing::example_hydraulics(true);
  return loop;
}

sim::IdentificationOptions identification() {
  sim::IdentificationOptions options;
  options.sample_interval_s = kDt;
  options.band_hz = 15.0;
  options.rms << 1e-3, 1e-3, 1e-3, 0.1, 0.1, 0.1;
  return options;
}

/// The target as the command and the first drive: two iterations, each a 60 s run at 1 kHz;
/// the second with the correction through the inverse response.
void BM_ReplayIteration_60s_1kHz(benchmark::State& state) {
  const bool hydraulic = state.range(0) == 1;
  const Platform platform = default_platform();
  const sim::ServoOptions loop = replay_loop(hydraulic);
  std::vector<double> time_s;
  std::vector<Vector6d> target;
  hull_like_target(time_s, target);
  Status status = Status::kOk;
  const sim::FrequencyResponse response =
      sim::identify_response(platform, loop, identification(), status);
  if (status != Status::kOk) {
    state.SkipWithError("the identification's runs failed");
    return;
  }
  sim::ReplayOptions options;
  options.tolerance = 0.0;  // no early end
  options.iterations = 0;   // iterations 0 and 1
  double worst = 0.0;
  for (auto _ : state) {
    const sim::ReplayResult result = sim::replay(platform, loop, time_s, target, response, options);
    if (result.iterations.size() != 2) {
      state.SkipWithError("a run did not reach the end of the target");
      break;
    }
    worst = result.iterations.back().worst_share;
  }
  state.SetItemsProcessed(2 * state.iterations());  // items: replay iterations
  state.counters["first_drive_worst_share"] = worst;
}
BENCHMARK(BM_ReplayIteration_60s_1kHz)->Arg(0)->Arg(1)->Iterations(2)->Unit(benchmark::kSecond);

/// The six identification runs (3 periods of 12 s each at 1 kHz), done once per configuration.
void BM_ReplayIdentification_1kHz(benchmark::State& state) {
  const bool hydraulic = state.range(0) == 1;
  const Platform platform = default_platform();
  const sim::ServoOptions loop = replay_loop(hydraulic);
  for (auto _ : state) {
    Status status = Status::kOk;
    benchmark::DoNotOptimize(sim::identify_response(platform, loop, identification(), status));
  }
}
BENCHMARK(BM_ReplayIdentification_1kHz)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace tmbs::bench

#endif
