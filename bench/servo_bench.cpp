// The closed loop: one evaluation of its vector field, and a 3 s heave step of 1 in with the
// decoupled law and ideal actuators reported at 1 kHz (3001 reports) end to end.

#if __has_include("tmbs/control/servo.hpp") && __has_include("tmbs/sim/servo.hpp")

#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::bench {
namespace {

void BM_ServoFieldDecoupled(benchmark::State& state) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const ServoParameters parameters;
  const ServoController controller = make_servo_controller(geometry, mass, parameters);
  Pose commanded = Pose::neutral();
  commanded.offset.z() = 1.0;
  const LengthCommand command =
      length_command(geometry, mass, parameters, CommandedMotion::at_rest(commanded));
  ServoVector x = servo_rest_state(geometry, mass, controller, Pose::neutral());
  x(6) = 0.1;  // some motion
  x(11) = 2.0;
  const std::uint64_t start = allocation_count();
  for (auto _ : state) {
    benchmark::DoNotOptimize(servo_evaluate(geometry, mass, controller, command, x));
  }
  state.counters["allocs_per_iter"] = benchmark::Counter(
      static_cast<double>(allocation_count() - start), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ServoFieldDecoupled);

void servo_run(benchmark::State& state, bool full_report) {
  const Platform config = default_platform();
  sim::ServoOptions options;
  options.command.kind = sim::ServoCommand::Kind::kStep;
  options.command.dof = 5;
  options.command.amplitude = 1.0;
  options.end_time_s = 3.0;
  options.communication_interval_s = 1e-3;
  options.full_report = full_report;
  long long reports = 0;
  long long steps = 0;
  for (auto _ : state) {
    const sim::SimulationResult result = sim::run_servo(
        config, options,
        [](const sim::ServoSample& sample) { benchmark::DoNotOptimize(sample.loop.force_lb); });
    if (result.status != Status::kOk) {
      state.SkipWithError("the closed-loop run did not reach 3 s");
      break;
    }
    reports = result.report_count;
    steps = result.step_count;
  }
  state.counters["reports"] = static_cast<double>(reports);
  state.counters["steps"] = static_cast<double>(steps);
}

void BM_ServoHeaveStep_3s_1kHz(benchmark::State& state) { servo_run(state, true); }
BENCHMARK(BM_ServoHeaveStep_3s_1kHz)->Unit(benchmark::kMillisecond);

void BM_ServoHeaveStep_3s_1kHz_LoopOnly(benchmark::State& state) { servo_run(state, false); }
BENCHMARK(BM_ServoHeaveStep_3s_1kHz_LoopOnly)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tmbs::bench

#endif
