// A command trajectory through the closed loop: its cubic's acceleration jumps at every
// sample, and the integrator ends a step on each sample, so the error control holds. At the
// default tolerance (1e-10) a 1 kHz trajectory of lag-actuator loops is within 1e-10 in (and
// 1e-12 rad) of the same run at 1e-13; a step across the jumps would be off by about 2e-8 in.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tmbs/model/platform.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::sim {
namespace {

std::vector<Vector6d> run_at(const ServoOptions& base, double tolerance) {
  ServoOptions options = base;
  options.relative_tolerance = tolerance;
  options.absolute_tolerance = tolerance;
  std::vector<Vector6d> poses;
  const SimulationResult result = run_servo(
      default_platform(), options,
      [&poses](const ServoSample& sample) { poses.push_back(sample.state.pose.to_vector()); });
  EXPECT_EQ(result.status, Status::kOk);
  return poses;
}

TEST(ServoSamples, AOneKilohertzTrajectoryMeetsTheToleranceAcrossItsSamples) {
  ServoOptions options;
  options.servo.actuator = ActuatorType::kLag;
  options.command.kind = ServoCommand::Kind::kTrajectory;
  for (int s = 0; s <= 3000; ++s) {
    const double t = s * 1e-3;
    Vector6d pose = Vector6d::Zero();
    pose(5) = 0.5 * std::sin(2 * std::numbers::pi * 1.3 * t) +
              0.2 * std::sin(2 * std::numbers::pi * 3.1 * t);
    pose(0) = 0.01 * std::sin(2 * std::numbers::pi * 2.2 * t);
    options.command.time_s.push_back(t);
    options.command.pose.push_back(pose);
  }
  options.end_time_s = 3.0;
  options.communication_interval_s = 1e-3;
  const std::vector<Vector6d> fine = run_at(options, 1e-13);
  const std::vector<Vector6d> normal = run_at(options, 1e-10);
  ASSERT_EQ(fine.size(), 3001U);
  ASSERT_EQ(normal.size(), fine.size());
  double worst_in = 0.0;
  double worst_rad = 0.0;
  for (std::size_t k = 0; k < fine.size(); ++k) {
    worst_rad = std::max(worst_rad, (normal[k] - fine[k]).head<3>().cwiseAbs().maxCoeff());
    worst_in = std::max(worst_in, (normal[k] - fine[k]).tail<3>().cwiseAbs().maxCoeff());
  }
  // Measured: 1.9e-12 in and 1.1e-13 rad over these 3 s (a local 1e-10 per step
  // accumulates over the steps); 1e-10 in and 1e-12 rad leave a factor of about ten.
  EXPECT_LE(worst_in, 1e-10) << worst_in;
  EXPECT_LE(worst_rad, 1e-12) << worst_rad;
}

}  // namespace
}  // namespace tmbs::sim
