// Every real assembly mode per set of lengths: the report's TMBS over the fixed-seed random
// poses, and Dietmaier's 40-mode geometry.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>

#include "allocation_counter.hpp"
#include "dietmaier.hpp"
#include "fixtures.hpp"
#include "tmbs/assembly/assemblies.hpp"

namespace tmbs::bench {
namespace {

using testing::dietmaier_geometry;  // data/dietmaier.toml, all 40 modes real

/// Reports modes, path failures, mirrored endpoints and allocations per set of lengths.
void report(benchmark::State& state, std::uint64_t allocations, double modes, double failures,
            double mirrored) {
  state.counters["allocs_per_iter"] =
      benchmark::Counter(static_cast<double>(allocations), benchmark::Counter::kAvgIterations);
  state.counters["modes"] = benchmark::Counter(modes, benchmark::Counter::kAvgIterations);
  state.counters["path_failures"] =
      benchmark::Counter(failures, benchmark::Counter::kAvgIterations);
  state.counters["mirrored"] = benchmark::Counter(mirrored, benchmark::Counter::kAvgIterations);
}

void BM_Assemblies_Tmbs(benchmark::State& state) {
  const PoseSet& set = pose_set();
  const AssemblySolver solver(set.geometry);
  std::size_t k = 0;
  double modes = 0.0;
  double failures = 0.0;
  double mirrored = 0.0;
  const std::uint64_t start = allocation_count();
  for (auto _ : state) {
    const AssemblyModes result = solver.solve(set.lengths[k]);
    benchmark::DoNotOptimize(result.count);
    modes += result.count;
    failures += result.path_failures;
    mirrored += result.mirrored;
    k = (k + 1) % set.lengths.size();
  }
  report(state, allocation_count() - start, modes, failures, mirrored);
}
BENCHMARK(BM_Assemblies_Tmbs)->Unit(benchmark::kMillisecond);

void BM_Assemblies_Dietmaier(benchmark::State& state) {
  const AssemblySolver solver(dietmaier_geometry());
  const Vector6d length = testing::dietmaier_lengths();
  double modes = 0.0;
  double failures = 0.0;
  double mirrored = 0.0;
  const std::uint64_t start = allocation_count();
  for (auto _ : state) {
    const AssemblyModes result = solver.solve(length);
    benchmark::DoNotOptimize(result.count);
    modes += result.count;
    failures += result.path_failures;
    mirrored += result.mirrored;
  }
  report(state, allocation_count() - start, modes, failures, mirrored);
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
