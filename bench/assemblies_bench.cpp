// Every real assembly mode per set of lengths: the report's TMBS over the fixed-seed random
// poses, and Dietmaier's 40-mode geometry.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>

#include "allocation_counter.hpp"
#include "fixtures.hpp"
#include "tmbs/assemblies.hpp"

namespace tmbs::bench {
namespace {

/// Dietmaier's (1998) geometry and lengths, all 40 modes real (data/dietmaier.toml).
Geometry dietmaier_geometry() {
  Geometry geometry;
  geometry.p_BoBi_B << 0, 1.107915, 0.549094, 0.735077, 0.514188, 0.590473,  //
      0, 0, 0.756063, -0.223935, -0.526063, 0.094733,                        //
      0, 0, 0, 0.525991, -0.368418, -0.205018;
  geometry.p_PoPi_P << 0, 0.542805, 0.956919, 0.665885, 0.478359, -0.137087,  //
      0, 0, -0.528915, -0.353482, 1.158742, -0.235121,                        //
      0, 0, 0, 1.402538, 0.107672, 0.353913;
  geometry.hgt = 1.0;
  geometry.dneutral = 1.0;
  return geometry;
}

/// Reports modes, path failures and allocations per set of lengths.
void report(benchmark::State& state, std::uint64_t allocations, double modes, double failures) {
  state.counters["allocs_per_iter"] =
      benchmark::Counter(static_cast<double>(allocations), benchmark::Counter::kAvgIterations);
  state.counters["modes"] = benchmark::Counter(modes, benchmark::Counter::kAvgIterations);
  state.counters["path_failures"] =
      benchmark::Counter(failures, benchmark::Counter::kAvgIterations);
}

void BM_Assemblies_Tmbs(benchmark::State& state) {
  const PoseSet& set = pose_set();
  const AssemblySolver solver(set.geometry);
  std::size_t k = 0;
  double modes = 0.0;
  double failures = 0.0;
  const std::uint64_t start = allocation_count();
  for (auto _ : state) {
    const AssemblyModes result = solver.solve(set.lengths[k]);
    benchmark::DoNotOptimize(result.count);
    modes += result.count;
    failures += result.path_failures;
    k = (k + 1) % set.lengths.size();
  }
  report(state, allocation_count() - start, modes, failures);
}
BENCHMARK(BM_Assemblies_Tmbs)->Unit(benchmark::kMillisecond);

void BM_Assemblies_Dietmaier(benchmark::State& state) {
  const AssemblySolver solver(dietmaier_geometry());
  Vector6d length;
  length << 1, 0.645275, 1.086284, 1.503439, 1.281933, 0.771071;
  double modes = 0.0;
  double failures = 0.0;
  const std::uint64_t start = allocation_count();
  for (auto _ : state) {
    const AssemblyModes result = solver.solve(length);
    benchmark::DoNotOptimize(result.count);
    modes += result.count;
    failures += result.path_failures;
  }
  report(state, allocation_count() - start, modes, failures);
}
BENCHMARK(BM_Assemblies_Dietmaier)->Unit(benchmark::kMillisecond);

/// The start system of a geometry (once per geometry: total degree and monodromy).
void BM_AssemblySolver_Build(benchmark::State& state) {
  const Geometry geometry = dietmaier_geometry();
  for (auto _ : state) {
    const AssemblySolver solver(geometry);
    benchmark::DoNotOptimize(solver.root_count());
  }
}
BENCHMARK(BM_AssemblySolver_Build)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tmbs::bench
