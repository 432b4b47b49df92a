#include "tmbs/kinematics/statics.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "eigen_testing.hpp"
#include "random_poses.hpp"

namespace tmbs {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(NetTorque, EqualForcesAtTheNeutralPoseGiveZeroTorqueEvenAtAMillionPounds) {
  // Report 5.10.1 blames a spurious torque on single precision. By the three-fold symmetry the
  // torques cancel; each term is at most 1e6 lb * 100 in, so the sum of six is zero to
  // 6 * 1e8 * a few eps.
  const Geometry geometry = tmbs_geometry();
  const ActuatorState state = actuator_state(geometry, Pose::neutral());
  for (const double force_lb : {1.0, 15735.37, 1e6}) {
    const PlatformWrench wrench = platform_wrench(geometry, state, Vector6d::Constant(force_lb));
    const double term_scale = force_lb * 100.0;
    EXPECT_EIGEN_NEAR(wrench.net_torque_P, Eigen::Vector3d::Zero(), 6 * term_scale * 4 * kEps);
    // No net horizontal force either, and the vertical one is 6 Q UL_z.
    EXPECT_NEAR(wrench.net_force_B.x(), 0.0, 6 * force_lb * 4 * kEps);
    EXPECT_NEAR(wrench.net_force_B.y(), 0.0, 6 * force_lb * 4 * kEps);
    EXPECT_NEAR(wrench.net_force_B.z(), 6 * force_lb * geometry.hgt / state.length(0),
                6 * force_lb * 4 * kEps);
  }
}

TEST(NetForce, WeightIsSubtractedOnlyByEquation12) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const ActuatorState state = actuator_state(geometry, Pose::neutral());
  const PlatformWrench wrench = platform_wrench(geometry, state, Vector6d::Constant(15000.0));
  const Eigen::Vector3d with_weight =
      net_force_with_weight_B(wrench, mass.mass_dynamics, mass.gravity);
  EXPECT_EQ(with_weight.x(), wrench.net_force_B.x());
  EXPECT_EQ(with_weight.y(), wrench.net_force_B.y());
  EXPECT_EQ(with_weight.z(), wrench.net_force_B.z() - 192.0 * mass.gravity);
}

TEST(NetTorque, IsTheSumOfPlatformLeverArmsCrossForcesAtAnyPose) {
  // Independent route: the torque about Po in the base frame is sum (R Pp_i) x Fa_i; in the
  // platform frame it is R^T times that.
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const Pose& pose : testing::random_poses(300, seed)) {
    const ActuatorState state = actuator_state(geometry, pose);
    const Vector6d force_lb = testing::random_vector<6>(generator, 3e4);
    const PlatformWrench wrench = platform_wrench(geometry, state, force_lb);
    Eigen::Vector3d torque_B = Eigen::Vector3d::Zero();
    for (int i = 0; i < kActuatorCount; ++i) {
      const Eigen::Vector3d force_B = force_lb(i) * state.l_BiPi_B.col(i) / state.length(i);
      torque_B += (state.p_BoPi_B.col(i) - state.p_BoPo_B).cross(force_B);
      EXPECT_EIGEN_NEAR(wrench.force_B.col(i), force_B, 3e4 * 4 * kEps);
    }
    // Terms up to 3e4 lb * 100 in = 3e6 in lb, six of them: 1e-8 in lb is ~500 eps of that.
    EXPECT_EIGEN_NEAR(wrench.net_torque_P, state.R_BP.transpose() * torque_B, 1e-8);
  }
}

TEST(AngularAcceleration, IsTorqueOverInertia) {
  PlatformWrench wrench{};
  wrench.net_torque_P = Eigen::Vector3d(59000.0, -118000.0, 236000.0);
  const Eigen::Vector3d acceleration = angular_acceleration_P(wrench, tmbs_mass_properties());
  EXPECT_EQ(acceleration, Eigen::Vector3d(1.0, -2.0, 2.0));
}

}  // namespace
}  // namespace tmbs
