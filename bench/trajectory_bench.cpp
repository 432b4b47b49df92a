// The trajectory core: the inverse dynamics of one row, and rows of a 1 kHz motion through the
// streaming differentiator and the inverse dynamics (what `tmbs trajectory` does per row
// besides reading and writing numbers).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "allocation_counter.hpp"
#include "tmbs/model/limits.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"
#include "tmbs/motion/sampled_motion.hpp"

namespace tmbs::bench {
namespace {

/// A pose of the 1 kHz motion of the command-line benchmark: each axis a sinusoid of 0.3 rad or
/// 25 in at 0.1 to 0.6 Hz.
Pose motion_pose(double t_s) {
  Vector6d dof;
  for (int k = 0; k < 6; ++k) {
    const double amplitude = k < 3 ? 0.3 : 25.0;
    dof(k) = amplitude * std::sin(2.0 * 3.141592653589793 * (0.1 + 0.1 * k) * t_s + k);
  }
  return Pose::from_vector(dof);
}

void BM_InverseDynamics(benchmark::State& state) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  PlatformMotion motion = PlatformMotion::at_rest(motion_pose(0.7));
  motion.w_BP_P = Eigen::Vector3d(0.1, -0.2, 0.3);
  motion.v_BPo_B = Eigen::Vector3d(5.0, -3.0, 2.0);
  motion.wd_BP_P = Eigen::Vector3d(0.4, 0.1, -0.2);
  motion.a_BPo_B = Eigen::Vector3d(20.0, 10.0, -30.0);
  const std::uint64_t start = allocation_count();
  for (auto _ : state) {
    benchmark::DoNotOptimize(inverse_dynamics(geometry, mass, DynamicsModel{}, motion));
  }
  state.counters["allocs_per_iter"] = benchmark::Counter(
      static_cast<double>(allocation_count() - start), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_InverseDynamics);

/// One row of a 1 kHz trajectory from poses alone: push, derive, inverse dynamics, limits.
void trajectory_rows(benchmark::State& state, const DifferentiationScheme& scheme) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  ActuatorLimits limits;
  limits.min_length = 130.0;
  limits.max_length = 190.0;
  limits.max_force = 40000.0;
  MotionDifferentiator differentiator(scheme);
  DerivedSample row;
  long long sample = 0;
  double sum = 0.0;
  const std::uint64_t start = allocation_count();
  for (auto _ : state) {
    const double t_s = 1e-3 * static_cast<double>(sample++);
    differentiator.push(t_s, motion_pose(t_s));
    while (differentiator.has_next()) {
      differentiator.next(row);
      const InverseDynamicsResult result =
          inverse_dynamics(geometry, mass, DynamicsModel{}, row.motion);
      const LimitViolations violations =
          check_limits(limits, result.actuators.length, result.rates.length_rate,
                       result.rates.length_accel, result.force_lb);
      sum += result.force_lb(0) + (violations.any() ? 1.0 : 0.0);
    }
  }
  benchmark::DoNotOptimize(sum);
  state.counters["allocs_per_iter"] = benchmark::Counter(
      static_cast<double>(allocation_count() - start), benchmark::Counter::kAvgIterations);
}

void BM_TrajectoryRow_Interpolating(benchmark::State& state) {
  trajectory_rows(state, DifferentiationScheme::interpolating());
}
BENCHMARK(BM_TrajectoryRow_Interpolating);

void BM_TrajectoryRow_Smoothing10(benchmark::State& state) {
  trajectory_rows(state, DifferentiationScheme::smoothing(10));
}
BENCHMARK(BM_TrajectoryRow_Smoothing10);

}  // namespace
}  // namespace tmbs::bench
