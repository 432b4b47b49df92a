// The order of the assembly modes: each mode's distance from the reference pose (the neutral
// pose) recomputed here from its pose, |offset| + r_P * rotation angle, with r_P the mean
// radius of the platform joints and the angle from Eigen's angle-axis of the mode's rotation
// (not the solver's trace formula), and the modes in increasing order of that distance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "random_poses.hpp"
#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs {
namespace {

/// The mean distance of the platform joints from the platform origin [in].
double mean_platform_radius(const Geometry& geometry) {
  double sum = 0.0;
  for (int i = 0; i < kActuatorCount; ++i) {
    sum += std::hypot(geometry.p_PoPi_P(0, i), geometry.p_PoPi_P(1, i), geometry.p_PoPi_P(2, i));
  }
  return sum / kActuatorCount;
}

/// |offset| [in] + r_P [in] * the angle [rad] of the rotation from the neutral pose.
double distance_from_neutral(const Geometry& geometry, const Pose& pose) {
  const Eigen::AngleAxisd rotation(rotation_BP(pose.euler));
  return std::hypot(pose.offset.x(), pose.offset.y(), pose.offset.z()) +
         mean_platform_radius(geometry) * std::abs(rotation.angle());
}

/// Every mode's distance is the recomputed one and the modes are in its order. 1e-7 in:
/// the modes are round-off accurate (lengths to 1e-9 of the largest), and the angle of a
/// rotation is as accurate as its matrix, ~1e-15 rad, times r_P = 100 in, far below; modes
/// nearer than that to one another would be the same mode.
void expect_ordered_by_distance(const Geometry& geometry, const AssemblyModes& modes,
                                const char* what) {
  std::vector<double> expected;
  for (int k = 0; k < modes.count; ++k) {
    const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(k)];
    const double distance = distance_from_neutral(geometry, mode.pose);
    EXPECT_NEAR(mode.distance, distance, 1e-7) << what << ", mode " << k + 1;
    expected.push_back(distance);
  }
  EXPECT_TRUE(std::is_sorted(expected.begin(), expected.end())) << what;
}

TEST(AssemblyOrder, TheModesOfTable52AreInOrderOfTheirDistanceFromNeutral) {
  const Geometry geometry = tmbs_geometry();
  Vector6d length;
  length << 136.6, 137.9, 157.9, 162.7, 186.1, 180.9;  // the report's Table 5-2
  const AssemblyModes modes = solve_assemblies(geometry, length);
  ASSERT_EQ(modes.status, AssemblyStatus::kComplete);
  ASSERT_GE(modes.count, 4);
  // With the angles added in radians to the inches, modes 3 and 4 of these lengths swap.
  expect_ordered_by_distance(geometry, modes, "Table 5-2");
}

TEST(AssemblyOrder, GeneratedLengthSetsHaveTheirModesInOrderOfDistance) {
  const Geometry geometry = tmbs_geometry();
  const std::vector<Pose> poses = testing::random_poses(12, testing::test_seed(), 0.4, 30.0);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Vector6d length = actuator_lengths(geometry, poses[k]);
    const AssemblyModes modes = solve_assemblies(geometry, length);
    ASSERT_EQ(modes.status, AssemblyStatus::kComplete) << "pose " << k;
    ASSERT_GE(modes.count, 2) << "pose " << k;
    expect_ordered_by_distance(geometry, modes, "generated lengths");
  }
}

TEST(AssemblyOrder, AnotherGeometrysRadiusWeighsItsAngles) {
  // Platform joints at 50 in instead of 100: r_P halves, and so does the weight of the angles.
  ConfigParameters parameters = tmbs_config_parameters();
  parameters.platform_radius = 50.0;
  parameters.platform_half_spacing = 4.5;
  const Geometry geometry = make_geometry(parameters);
  EXPECT_NEAR(mean_platform_radius(geometry), 50.0, 1e-12);
  Pose pose = Pose::neutral();
  pose.euler = Eigen::Vector3d(0.1, -0.2, 0.3);
  pose.offset = Eigen::Vector3d(5.0, -3.0, 10.0);
  const AssemblyModes modes = solve_assemblies(geometry, actuator_lengths(geometry, pose));
  ASSERT_EQ(modes.status, AssemblyStatus::kComplete);
  expect_ordered_by_distance(geometry, modes, "platform radius 50 in");
}

}  // namespace
}  // namespace tmbs
