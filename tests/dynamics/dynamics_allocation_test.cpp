// The hot paths of the dynamics do not allocate: the state derivative, the report quantities
// and a whole simulation (with an observer that does not allocate itself).

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "tmbs/model/platform.hpp"
#include "tmbs/motion/dynamics.hpp"
#include "tmbs/sim/simulate.hpp"

namespace {
std::atomic<long long> allocation_count{0};
}  // namespace

// Counting replacements of the global allocation functions, for this test executable only.
// They pair malloc with free; GCC, seeing operator new inlined next to free, takes that for a
// mismatch, so the warning is off for these definitions alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  ++allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace tmbs {
namespace {

TEST(DynamicsAllocation, StateDerivativeAndReportDoNotAllocate) {
  const Platform config = default_platform();
  const Vector6d force_lb = sim::report_forces_lb();
  const PlatformState state{Pose{Eigen::Vector3d(0.01, 0.02, 0.03), Eigen::Vector3d(1, 2, 3)},
                            Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1, 2, 3)};
  const long long before = allocation_count.load();
  const Vector12d dx = state_derivative_vector(config.geometry, config.mass, DynamicsModel{},
                                               force_lb, to_vector(state));
  const DynamicsReport report =
      dynamics_report(config.geometry, config.mass, DynamicsModel{}, force_lb, state, true);
  const HoldForces hold = hold_forces(config.geometry, config.mass, state.pose);
  EXPECT_EQ(allocation_count.load() - before, 0);
  EXPECT_TRUE(dx.allFinite());
  EXPECT_TRUE(report.D.allFinite());
  EXPECT_EQ(hold.status, Status::kOk);
}

TEST(DynamicsAllocation, ASimulationDoesNotAllocate) {
  const Platform config = default_platform();
  for (const sim::Integrator integrator :
       {sim::Integrator::kDormandPrince, sim::Integrator::kRungeKutta4}) {
    sim::SimulationOptions options;
    options.integrator = integrator;
    options.with_decoupling = true;
    long long reports = 0;
    const sim::ReportObserver observer = [&reports](const sim::Sample&) { ++reports; };
    const long long before = allocation_count.load();
    const sim::SimulationResult result = sim::simulate(config, options, observer);
    EXPECT_EQ(allocation_count.load() - before, 0);
    EXPECT_EQ(result.status, Status::kBelowBase);  // the report's run, through its stop
    EXPECT_EQ(reports, 48);
  }
}

}  // namespace
}  // namespace tmbs
