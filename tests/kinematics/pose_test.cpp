#include "tmbs/model/pose.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "eigen_testing.hpp"
#include "random_poses.hpp"

namespace tmbs {
namespace {

// Rotation entries are sums of products of sines and cosines, each of magnitude <= 1: a few
// eps of round-off.
constexpr double kRotationTolerance = 8 * 2.2e-16;

TEST(Rotation, ClosedFormEqualsTheProductRzRyRx) {
  const auto poses = testing::random_poses(200, testing::test_seed(), 1.5, 0.0);
  for (const Pose& pose : poses) {
    const Eigen::Matrix3d product =
        rotation_z(pose.euler.z()) * rotation_y(pose.euler.y()) * rotation_x(pose.euler.x());
    EXPECT_EIGEN_NEAR(rotation_BP(pose.euler), product, kRotationTolerance);
  }
}

TEST(Rotation, IsProperOrthogonal) {
  const auto poses = testing::random_poses(200, testing::test_seed(), 3.0, 0.0);
  for (const Pose& pose : poses) {
    const Eigen::Matrix3d R = rotation_BP(pose.euler);
    EXPECT_EIGEN_NEAR(R.transpose() * R, Eigen::Matrix3d::Identity(), kRotationTolerance);
    EXPECT_NEAR(R.determinant(), 1.0, kRotationTolerance);
  }
}

TEST(Rotation, ElementaryRotationsTurnTheRightWay) {
  // A positive rotation about z takes x to y, about x takes y to z, about y takes z to x.
  const double quarter = std::acos(-1.0) / 2.0;
  EXPECT_EIGEN_NEAR(rotation_z(quarter) * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                    kRotationTolerance);
  EXPECT_EIGEN_NEAR(rotation_x(quarter) * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                    kRotationTolerance);
  EXPECT_EIGEN_NEAR(rotation_y(quarter) * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                    kRotationTolerance);
}

TEST(Rotation, DerivativesMatchCentralDifferences) {
  const auto poses = testing::random_poses(100, testing::test_seed(), 1.2, 0.0);
  // Central differences with h = 1e-5 have truncation error h^2/6 |R'''| <= 2e-11 and
  // round-off eps/h ~ 2e-11: 1e-9 bounds both with margin.
  constexpr double kStep = 1e-5;
  constexpr double kTolerance = 1e-9;
  for (const Pose& pose : poses) {
    const RotationDerivatives analytic = rotation_BP_derivatives(pose.euler);
    const Eigen::Matrix3d* columns[3] = {&analytic.dR_dEUx, &analytic.dR_dEUy, &analytic.dR_dEUz};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d plus = pose.euler;
      Eigen::Vector3d minus = pose.euler;
      plus(k) += kStep;
      minus(k) -= kStep;
      const Eigen::Matrix3d numeric = (rotation_BP(plus) - rotation_BP(minus)) / (2 * kStep);
      EXPECT_EIGEN_NEAR(*columns[k], numeric, kTolerance) << "angle " << k;
    }
  }
}

TEST(Pose, VectorRoundTripKeepsTheReportsOrder) {
  Vector6d dof;
  dof << 0.1, 0.2, 0.3, 4.0, 5.0, 6.0;
  const Pose pose = Pose::from_vector(dof);
  EXPECT_EQ(pose.euler, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(pose.offset, Eigen::Vector3d(4.0, 5.0, 6.0));
  EXPECT_EQ(pose.to_vector(), dof);
}

}  // namespace
}  // namespace tmbs
