// One derivative of the equations of motion, and the report's dynamics run over 0.4 s end to
// end (the simulation library, reports at every 0.05 s communication instant).

#if __has_include("tmbs/motion/dynamics.hpp") && __has_include("sim/simulate.hpp")

#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/motion/dynamics.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::bench {
namespace {

void BM_DynamicsDerivative(benchmark::State& state) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const DynamicsModel model;
  const Vector6d force_lb = sim::report_forces_lb();
  PlatformState platform = PlatformState::at_rest(Pose::neutral());
  platform.pose.euler = Eigen::Vector3d(0.05, -0.03, 0.02);
  platform.pose.offset = Eigen::Vector3d(1.0, -2.0, 3.0);
  platform.w_BP_P = Eigen::Vector3d(0.1, 0.2, -0.1);
  platform.v_BPo_B = Eigen::Vector3d(1.0, 2.0, 3.0);
  const std::uint64_t start = allocation_count();
  for (auto _ : state) {
    benchmark::DoNotOptimize(state_derivative(geometry, mass, model, force_lb, platform));
  }
  state.counters["allocs_per_iter"] = benchmark::Counter(
      static_cast<double>(allocation_count() - start), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_DynamicsDerivative);

void report_run(benchmark::State& state, sim::Integrator integrator) {
  const Platform config = default_platform();
  sim::SimulationOptions options;  // the report's run (Q, CINT 0.05 s), to 0.4 s
  options.end_time_s = 0.4;
  options.integrator = integrator;
  long long reports = 0;
  long long steps = 0;
  for (auto _ : state) {
    const sim::SimulationResult result = sim::simulate(
        config, options,
        [](const sim::Sample& sample) { benchmark::DoNotOptimize(sample.state.pose.offset.z()); });
    if (result.status != Status::kOk) {
      state.SkipWithError("the report's run did not reach 0.4 s");
      break;
    }
    reports = result.report_count;
    steps = result.step_count;
  }
  state.counters["reports"] = static_cast<double>(reports);
  state.counters["steps"] = static_cast<double>(steps);
}

void BM_ReportRun_0_4s_DormandPrince(benchmark::State& state) {
  report_run(state, sim::Integrator::kDormandPrince);
}
BENCHMARK(BM_ReportRun_0_4s_DormandPrince)->Unit(benchmark::kMicrosecond);

void BM_ReportRun_0_4s_RungeKutta4(benchmark::State& state) {
  report_run(state, sim::Integrator::kRungeKutta4);
}
BENCHMARK(BM_ReportRun_0_4s_RungeKutta4)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tmbs::bench

#endif
