#include "tmbs/kinematics/euler.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

TEST(EulerRates, MakeTheRotationMoveWithTheBodyAngularVelocity) {
  // R' = R [w_P]x for a body angular velocity; the Euler rates must reproduce it.
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const Pose& pose : testing::random_poses(500, seed, 1.2, 0.0)) {
    const Eigen::Vector3d w_BP_P = testing::random_vector<3>(generator, 2.0);
    ASSERT_TRUE(euler_rates_defined(pose.euler));
    const Eigen::Vector3d rate = euler_rates(pose.euler, w_BP_P);
    constexpr double kStep = 1e-6;
    const Eigen::Matrix3d numeric =
        (rotation_BP(pose.euler + kStep * rate) - rotation_BP(pose.euler - kStep * rate)) /
        (2 * kStep);
    // Truncation h^2/6 |rate|^3 with |rate| <= 2/cos(1.2) ~ 6: ~4e-11; round-off eps/h
    // ~ 2e-10. 2e-9 bounds both.
    EXPECT_EIGEN_NEAR(numeric, rotation_BP(pose.euler) * skew(w_BP_P), 2e-9);
    // The inverse map gives the angular velocity back.
    EXPECT_EIGEN_NEAR(angular_velocity_from_euler_rates(pose.euler, rate), w_BP_P, 1e-13);
  }
}

TEST(EulerRates, AreUndefinedAtNinetyDegreesOfPitch) {
  EXPECT_FALSE(euler_rates_defined(Eigen::Vector3d(0.1, std::acos(0.0), 0.2)));
  EXPECT_FALSE(euler_rates_defined(Eigen::Vector3d(0.1, -std::acos(0.0), 0.2)));
  EXPECT_TRUE(euler_rates_defined(Eigen::Vector3d(0.1, std::acos(0.0) - 1e-6, 0.2)));
}

TEST(EulerParameters, AreTheQuaternionOfTheRotation) {
  for (const Pose& pose : testing::random_poses(500, testing::test_seed(), 3.0, 0.0)) {
    const Eigen::Matrix3d R = rotation_BP(pose.euler);
    const Eigen::Vector4d e = euler_parameters(R);
    EXPECT_NEAR(e.norm(), 1.0, 1e-15 * 4);
    EXPECT_GE(e(0), 0.0);
    const Eigen::Quaterniond q(e(0), e(1), e(2), e(3));
    EXPECT_EIGEN_NEAR(q.toRotationMatrix(), R, 1e-14);
    // EULERPARAM's magnitudes are |e_k|, except where |e_k| is tiny and the square root of a
    // difference loses digits: sqrt(eps) ~ 1.5e-8 of absolute error there.
    EXPECT_EIGEN_NEAR(euler_parameter_magnitudes(R), e.cwiseAbs(), 3e-8);
  }
}

TEST(EulerParameters, OfTheIdentityAreOneZeroZeroZero) {
  EXPECT_EQ(euler_parameter_magnitudes(Eigen::Matrix3d::Identity()),
            Eigen::Vector4d(1.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(euler_parameters(Eigen::Matrix3d::Identity()), Eigen::Vector4d(1.0, 0.0, 0.0, 0.0));
}

}  // namespace
}  // namespace tmbs
