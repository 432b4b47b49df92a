// Pose to lengths, S, S^-1 and D, and lengths to pose over the fixed-seed random poses.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "allocation_counter.hpp"
#include "fixtures.hpp"
#include "tmbs/app/pose_rows.hpp"
#include "tmbs/certify/certification.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/fast/batch.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::bench {
namespace {

/// Reports the allocations of the timed loop per iteration (must be 0 on the hot paths).
class AllocationReport {
 public:
  explicit AllocationReport(benchmark::State& state) : state_(state), start_(allocation_count()) {}
  AllocationReport(const AllocationReport&) = delete;
  AllocationReport& operator=(const AllocationReport&) = delete;
  ~AllocationReport() {
    state_.counters["allocs_per_iter"] = benchmark::Counter(
        static_cast<double>(allocation_count() - start_), benchmark::Counter::kAvgIterations);
  }

 private:
  benchmark::State& state_;
  std::uint64_t start_;
};

/// Time per item as a counter, printed in seconds with an SI prefix (e.g. 8.4ns).
void report_time_per_item(benchmark::State& state, std::size_t items_per_iteration,
                          const char* name) {
  state.counters[name] = benchmark::Counter(
      static_cast<double>(items_per_iteration),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_PoseToLengths_Single(benchmark::State& state) {
  const PoseSet& set = pose_set();
  std::size_t n = 0;
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      benchmark::DoNotOptimize(actuator_lengths(set.geometry, set.poses[n]));
      n = n + 1 == set.poses.size() ? 0 : n + 1;
    }
  }
  report_time_per_item(state, 1, "per_pose");
}
BENCHMARK(BM_PoseToLengths_Single);

void BM_PoseToLengths_ScalarLoop10000(benchmark::State& state) {
  const PoseSet& set = pose_set();
  std::vector<Vector6d> lengths(set.poses.size());
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      for (std::size_t n = 0; n < set.poses.size(); ++n) {
        lengths[n] = actuator_lengths(set.geometry, set.poses[n]);
      }
      benchmark::DoNotOptimize(lengths.data());
      benchmark::ClobberMemory();
    }
  }
  report_time_per_item(state, set.poses.size(), "per_pose");
}
BENCHMARK(BM_PoseToLengths_ScalarLoop10000);

void BM_PoseToLengths_Batch10000(benchmark::State& state) {
  const PoseSet& set = pose_set();
  std::vector<Vector6d> lengths(set.poses.size());
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      benchmark::DoNotOptimize(actuator_lengths_batch(set.geometry, set.poses, lengths));
      benchmark::ClobberMemory();
    }
  }
  report_time_per_item(state, set.poses.size(), "per_pose");
}
BENCHMARK(BM_PoseToLengths_Batch10000);

void BM_ActuatorState(benchmark::State& state) {
  const PoseSet& set = pose_set();
  std::size_t n = 0;
  const AllocationReport allocations(state);
  for (auto _ : state) {
    benchmark::DoNotOptimize(actuator_state(set.geometry, set.poses[n]));
    n = n + 1 == set.poses.size() ? 0 : n + 1;
  }
}
BENCHMARK(BM_ActuatorState);

void BM_RateMatrices(benchmark::State& state) {
  const PoseSet& set = pose_set();
  const MassProperties mass = tmbs_mass_properties();
  std::vector<ActuatorState> states;
  for (const Pose& pose : set.poses) {
    states.push_back(actuator_state(set.geometry, pose));
  }
  std::size_t n = 0;
  const AllocationReport allocations(state);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        rate_matrices(set.geometry, states[n], mass.inertia_P, mass.mass_menu));
    n = n + 1 == states.size() ? 0 : n + 1;
  }
}
BENCHMARK(BM_RateMatrices);

void BM_RateMatricesAtPose(benchmark::State& state) {
  const PoseSet& set = pose_set();
  const MassProperties mass = tmbs_mass_properties();
  std::size_t n = 0;
  const AllocationReport allocations(state);
  for (auto _ : state) {
    const ActuatorState actuators = actuator_state(set.geometry, set.poses[n]);
    benchmark::DoNotOptimize(
        rate_matrices(set.geometry, actuators, mass.inertia_P, mass.mass_menu));
    n = n + 1 == set.poses.size() ? 0 : n + 1;
  }
}
BENCHMARK(BM_RateMatricesAtPose);

void BM_SinCosBatch30000(benchmark::State& state) {
  const PoseSet& set = pose_set();
  std::vector<double> angles;
  for (const Pose& pose : set.poses) {
    angles.insert(angles.end(), {pose.euler.x(), pose.euler.y(), pose.euler.z()});
  }
  std::vector<double> sines(angles.size());
  std::vector<double> cosines(angles.size());
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      benchmark::DoNotOptimize(sin_cos_batch(angles, sines, cosines));
      benchmark::ClobberMemory();
    }
  }
  report_time_per_item(state, angles.size(), "per_angle");
}
BENCHMARK(BM_SinCosBatch30000);

/// Which solver and which start a lengths-to-pose benchmark uses.
enum class Solver { kFaithful, kFast };
enum class Start { kCold, kWarm };

/// A start 1 mm (0.03937 in) and 1 mrad away from the pose on every axis.
Vector6d warm_start(const Geometry& geometry, const Pose& pose) {
  Vector6d w = unknowns_from_pose(geometry, pose);
  w.head<3>().array() += 1e-3;
  w.tail<3>().array() += 1.0 / 25.4;
  return w;
}

void BM_LengthsToPose(benchmark::State& state, Solver solver, Start start) {
  const PoseSet& set = pose_set();
  std::vector<Vector6d> initial_w;
  for (std::size_t n = 0; n < set.poses.size(); ++n) {
    initial_w.push_back(start == Start::kCold ? original_initial_guess(set.lengths[n])
                                              : warm_start(set.geometry, set.poses[n]));
  }
  const ForwardKinematicsOptions options;  // the menu's default: epsilon 1e-12, cap 100
  const auto solve = [&](std::size_t n) {
    return solver == Solver::kFaithful
               ? solve_forward_kinematics(set.geometry, set.lengths[n], initial_w[n], options)
               : solve_forward_kinematics_fast(set.geometry, set.lengths[n], initial_w[n], options);
  };
  // Once over the whole random set, untimed: the mean iterations and the failures.
  std::int64_t iterations = 0;
  std::int64_t failures = 0;
  for (std::size_t n = 0; n < set.poses.size(); ++n) {
    const ForwardKinematicsResult result = solve(n);
    iterations += result.iterations;
    failures += result.status == Status::kOk ? 0 : 1;
  }
  std::size_t n = 0;
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      benchmark::DoNotOptimize(solve(n).w.data());
      n = n + 1 == set.poses.size() ? 0 : n + 1;
    }
  }
  state.counters["mean_iterations"] =
      static_cast<double>(iterations) / static_cast<double>(set.poses.size());
  state.counters["failures"] = static_cast<double>(failures);
}
BENCHMARK_CAPTURE(BM_LengthsToPose, FaithfulCold, Solver::kFaithful, Start::kCold);
BENCHMARK_CAPTURE(BM_LengthsToPose, FaithfulWarm, Solver::kFaithful, Start::kWarm);
BENCHMARK_CAPTURE(BM_LengthsToPose, FastCold, Solver::kFast, Start::kCold);
BENCHMARK_CAPTURE(BM_LengthsToPose, FastWarm, Solver::kFast, Start::kWarm);

/// A row of `tmbs pose` as the row policy solves it (the fast solver): the length checks, the
/// solve, the convergence test and canonical angles; warm rows also the Kantorovich test of
/// continuity with the previous pose (here 1 mm / 1 mrad off, accepted on every row).
void BM_PoseRow(benchmark::State& state, Start start) {
  const PoseSet& set = pose_set();
  const PoseRowSetup setup = make_pose_row_setup(set.geometry);
  std::vector<Vector6d> cold_w;
  std::vector<Vector6d> previous_w;
  for (std::size_t n = 0; n < set.poses.size(); ++n) {
    cold_w.push_back(original_initial_guess(set.lengths[n]));
    previous_w.push_back(warm_start(set.geometry, set.poses[n]));
  }
  const ForwardKinematicsOptions options;
  const auto solve = [&](std::size_t n) {
    return solve_pose_row(set.geometry, setup, set.lengths[n], cold_w[n],
                          start == Start::kWarm ? &previous_w[n] : nullptr, options,
                          &solve_forward_kinematics_fast);
  };
  std::int64_t iterations = 0;
  std::int64_t failures = 0;
  std::int64_t warm_rows = 0;
  for (std::size_t n = 0; n < set.poses.size(); ++n) {
    const PoseRow row = solve(n);
    iterations += row.iterations;
    failures += row.solved ? 0 : 1;
    warm_rows += row.start == SolveStart::kWarm ? 1 : 0;
  }
  std::size_t n = 0;
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      benchmark::DoNotOptimize(solve(n).result.w.data());
      n = n + 1 == set.poses.size() ? 0 : n + 1;
    }
  }
  state.counters["mean_iterations"] =
      static_cast<double>(iterations) / static_cast<double>(set.poses.size());
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["warm_rows"] = static_cast<double>(warm_rows);
}
BENCHMARK_CAPTURE(BM_PoseRow, Cold, Start::kCold);
BENCHMARK_CAPTURE(BM_PoseRow, Warm, Start::kWarm);

/// The certificate of a solved row (`tmbs pose`'s certified column, tmbs.forward's default):
/// Krawczyk's test around the solution, here the unknowns of the generating pose.
void BM_CertifySolution(benchmark::State& state) {
  const PoseSet& set = pose_set();
  std::vector<Vector6d> w;
  std::int64_t certified = 0;
  for (std::size_t n = 0; n < set.poses.size(); ++n) {
    w.push_back(unknowns_from_pose(set.geometry, set.poses[n]));
    certified += certify_solution(set.geometry, set.lengths[n], w[n]).certified ? 1 : 0;
  }
  std::size_t n = 0;
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      benchmark::DoNotOptimize(certify_solution(set.geometry, set.lengths[n], w[n]).radius);
      n = n + 1 == set.poses.size() ? 0 : n + 1;
    }
  }
  state.counters["certified"] = static_cast<double>(certified);
}
BENCHMARK(BM_CertifySolution);

/// The same where T's factors at the solution are at hand (JacobianFactors: the branch test of
/// a row far from the one before made them, as `tmbs pose` reuses them): what the certificate
/// adds to such a row.
void BM_CertifySolutionFactored(benchmark::State& state) {
  const PoseSet& set = pose_set();
  std::vector<JacobianFactors> factors(set.poses.size());
  std::int64_t certified = 0;
  for (std::size_t n = 0; n < set.poses.size(); ++n) {
    factors[n].factor(set.geometry, unknowns_from_pose(set.geometry, set.poses[n]));
    certified +=
        certify_solution(set.geometry, set.lengths[n], factors[n].w, &factors[n]).certified ? 1 : 0;
  }
  std::size_t n = 0;
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      benchmark::DoNotOptimize(
          certify_solution(set.geometry, set.lengths[n], factors[n].w, &factors[n]).radius);
      n = n + 1 == set.poses.size() ? 0 : n + 1;
    }
  }
  state.counters["certified"] = static_cast<double>(certified);
}
BENCHMARK(BM_CertifySolutionFactored);

/// The 1 kHz trajectory of python/benchmarks/bench_tmbs.py (10,000 rows).
/// The certificate shared by neighbouring rows (SharedCertificate) along the 1 kHz trajectory
/// of python/benchmarks/bench_tmbs.py (10,000 rows: angles to 0.2 rad, offsets to 10 in, VERT 8 sin
/// 3t), each row's unknowns those of its generating pose. Arguments: the first box's radius [1e-5
/// r_P, 1e-3 in for the TMBS], the number of sizes tried (each twice the last).
std::vector<Pose> python_bench_trajectory() {
  std::vector<Pose> poses;
  for (int k = 0; k < 10000; ++k) {
    const double t = k * 1e-3;  // [s]
    Vector6d pose;
    pose << 0.2 * std::sin(t), 0.1 * std::sin(2 * t), 0.05 * std::sin(t), 10 * std::sin(t),
        5 * std::cos(t), 8 * std::sin(3 * t);
    poses.push_back(Pose::from_vector(pose));
  }
  return poses;
}

void BM_SharedCertificate(benchmark::State& state) {
  const Geometry geometry = tmbs_geometry();
  std::vector<Vector6d> w;
  std::vector<Vector6d> lengths;
  for (const Pose& pose : python_bench_trajectory()) {
    w.push_back(unknowns_from_pose(geometry, pose));
    lengths.push_back(actuator_lengths(geometry, pose));
  }
  SharedBoxSizes sizes;
  sizes.first_radius = static_cast<double>(state.range(0)) * 1e-5;
  sizes.tries = static_cast<int>(state.range(1));
  SharedCertificate shared(geometry, sizes);
  std::size_t n = 0;
  std::int64_t rows = 0;
  std::int64_t certified = 0;
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      const Certificate certificate = shared.certify(lengths[n], w[n]);
      certified += certificate.certified ? 1 : 0;
      benchmark::DoNotOptimize(certificate.radius);
      ++rows;
      if (++n == w.size()) {  // the last row is far from the first: start again
        n = 0;
        shared.clear();
      }
    }
  }
  state.counters["rows_per_box"] =
      static_cast<double>(rows) / static_cast<double>(std::max<long>(1, shared.boxes_built()));
  state.counters["uncertified"] = static_cast<double>(rows - certified);
}
BENCHMARK(BM_SharedCertificate)
    ->Args({500, 3})  // SharedBoxSizes's default: 0.5, 1, 2 in
    ->Args({500, 1})
    ->Args({1000, 1})
    ->Args({2000, 1})
    ->Args({4000, 1})
    ->Args({500, 4});

/// The rows of tmbs.forward and `tmbs pose` without Python or I/O: app::PoseRowSolver (fast
/// solver, warm) along the trajectory of python/benchmarks/bench_tmbs.py, certified or not
/// (argument).
void BM_PoseRowsTrajectory(benchmark::State& state) {
  const Geometry geometry = tmbs_geometry();
  std::vector<Vector6d> lengths;
  for (const Pose& pose : python_bench_trajectory()) {
    lengths.push_back(actuator_lengths(geometry, pose));
  }
  const bool certify = state.range(0) != 0;
  std::optional<app::PoseRowSolver> rows;
  std::size_t n = 0;
  std::int64_t warm_rows = 0;
  std::int64_t certified = 0;
  std::int64_t count = 0;
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      if (n == 0) {  // the trajectory again from its first (cold) row
        rows.emplace(geometry, ForwardKinematicsOptions{},
                     LengthsSolver{&solve_forward_kinematics_fast}, true, std::nullopt, certify);
      }
      const app::PoseRowAnswer answer = rows->solve(lengths[n]);
      benchmark::DoNotOptimize(answer.row.result.w.data());
      warm_rows += answer.row.start == SolveStart::kWarm ? 1 : 0;
      certified += answer.certificate.certified ? 1 : 0;
      ++count;
      n = n + 1 == lengths.size() ? 0 : n + 1;
    }
  }
  state.counters["warm_rows"] = static_cast<double>(warm_rows) / static_cast<double>(count);
  state.counters["certified"] = static_cast<double>(certified) / static_cast<double>(count);
}
BENCHMARK(BM_PoseRowsTrajectory)->Arg(0)->Arg(1);

/// The same over the 10,000 random poses' lengths, no trajectory: every row after the first
/// has a previous row, from which a warm start is either tried (and restarted) or, where the
/// lengths are too far apart for one to be proven, not tried (cold); certified or not.
void BM_PoseRowsScattered(benchmark::State& state) {
  const PoseSet& set = pose_set();
  const bool certify = state.range(0) != 0;
  app::PoseRowSolver rows(set.geometry, ForwardKinematicsOptions{},
                          LengthsSolver{&solve_forward_kinematics_fast}, true, std::nullopt,
                          certify);
  std::size_t n = 0;
  std::int64_t restarted = 0;
  std::int64_t count = 0;
  {
    const AllocationReport allocations(state);
    for (auto _ : state) {
      const app::PoseRowAnswer answer = rows.solve(set.lengths[n]);
      benchmark::DoNotOptimize(answer.row.result.w.data());
      restarted += answer.row.start == SolveStart::kRestarted ? 1 : 0;
      ++count;
      n = n + 1 == set.lengths.size() ? 0 : n + 1;
    }
  }
  state.counters["restarted_rows"] = static_cast<double>(restarted) / static_cast<double>(count);
}
BENCHMARK(BM_PoseRowsScattered)->Arg(0)->Arg(1);

}  // namespace
}  // namespace tmbs::bench
