// Canonical Euler angles: the same rotation, EUx and EUz in (-pi, pi], EUy in [-pi/2, pi/2].

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/model/canonical_angles.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs {
namespace {

constexpr double kPi = std::numbers::pi;

::testing::AssertionResult in_canonical_ranges(const Eigen::Vector3d& euler) {
  if (euler.x() > -kPi && euler.x() <= kPi && euler.z() > -kPi && euler.z() <= kPi &&
      euler.y() >= -kPi / 2 && euler.y() <= kPi / 2) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "angles " << euler.transpose() << " out of range";
}

TEST(CanonicalEuler, KeepsTheRotationAndMeetsTheRangesForAnyAngles) {
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const double magnitude : {1.0, 4.0, 10.0, 1e4}) {
    for (int k = 0; k < 2000; ++k) {
      const Eigen::Vector3d euler = testing::random_vector<3>(generator, magnitude);
      const Eigen::Vector3d canonical = canonical_euler(euler);
      EXPECT_TRUE(in_canonical_ranges(canonical)) << "from " << euler.transpose();
      // The reduction is exact up to the 2 pi of double precision, 2.4e-16 short of 2 pi,
      // times the number of turns: |angle| 4e-17 rad, plus a few eps of the matrix products.
      EXPECT_EIGEN_NEAR(rotation_BP(canonical), rotation_BP(euler), 1e-15 + 1e-16 * magnitude)
          << "from " << euler.transpose();
    }
  }
}

TEST(CanonicalEuler, LeavesCanonicalAnglesAlone) {
  const std::uint64_t seed = testing::test_seed();
  for (const Pose& pose : testing::random_poses(2000, seed, 1.5)) {
    // |EUy| <= 1.5 < pi/2: nothing to change, bit for bit.
    EXPECT_EQ(canonical_euler(pose.euler), pose.euler);
  }
}

TEST(CanonicalEuler, EdgeCases) {
  // -pi (as a double) becomes +pi: the range is open at -pi.
  EXPECT_EQ(canonical_euler({-kPi, 0.0, -kPi}), Eigen::Vector3d(kPi, 0.0, kPi));
  EXPECT_EQ(canonical_euler({kPi, 0.0, kPi}), Eigen::Vector3d(kPi, 0.0, kPi));
  // 2 pi turns vanish exactly (std::remainder is exact).
  EXPECT_EQ(canonical_euler({2 * kPi, -4 * kPi, 6 * kPi}), Eigen::Vector3d(0.0, 0.0, 0.0));
  // EUy = pi: the other spelling, (EUx + pi, 0, EUz + pi).
  const Eigen::Vector3d flipped = canonical_euler({0.25, kPi, -0.5});
  EXPECT_TRUE(in_canonical_ranges(flipped));
  EXPECT_NEAR(flipped.y(), 0.0, 1e-15);         // pi - pi, exact in double
  EXPECT_NEAR(flipped.x(), 0.25 - kPi, 4e-16);  // rounding of x + pi - 2 pi: 2 ulp of pi
  EXPECT_NEAR(flipped.z(), -0.5 + kPi, 4e-16);
  // Gimbal lock, EUy = +-pi/2: kept, only reduced (documented choice).
  for (const double y : {kPi / 2, -kPi / 2}) {
    const Eigen::Vector3d locked(0.3, y, -0.2);
    EXPECT_EQ(canonical_euler(locked), locked);
    const Eigen::Vector3d turned(0.3 + 2 * kPi, y - 2 * kPi, -0.2 - 2 * kPi);
    EXPECT_EIGEN_NEAR(canonical_euler(turned), locked, 2e-15);  // 2 pi reductions, ~ulp(2 pi)
  }
  // Non-finite angles are not touched.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(canonical_euler({nan, 0.0, 0.0}).x()));
  const Pose pose{{7.0, 0.0, 0.0}, {1.0, 2.0, 3.0}};
  EXPECT_EQ(canonical_pose(pose).offset, pose.offset);
  EXPECT_NEAR(canonical_pose(pose).euler.x(), 7.0 - 2 * kPi, 1e-15);  // one exact reduction
}

TEST(EulerFromRotation, RecoversTheRotationWithCanonicalAngles) {
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const double magnitude : {1.0, 6.0, 10.0}) {
    for (int k = 0; k < 2000; ++k) {
      const Eigen::Vector3d euler = testing::random_vector<3>(generator, magnitude);
      const Eigen::Matrix3d R = rotation_BP(euler);
      const Eigen::Vector3d recovered = euler_from_rotation(R);
      EXPECT_TRUE(in_canonical_ranges(recovered));
      // atan2 of entries with errors of a few eps, and EUx taken from R with EUz removed: the
      // rotation back to a few eps per entry (4 eps: R's products and the sin/cos of EUz).
      EXPECT_EIGEN_NEAR(rotation_BP(recovered), R, 1e-15) << "from " << euler.transpose();
      // Away from the lock the spelling is unique: the canonical angles of the input, to the
      // conditioning of atan2 (eps / cos EUy).
      const Eigen::Vector3d canonical = canonical_euler(euler);
      if (std::cos(canonical.y()) > 1e-3) {
        EXPECT_EIGEN_NEAR(recovered, canonical, 1e-12) << "from " << euler.transpose();
      }
    }
  }
}

TEST(EulerFromRotation, NearAndAtGimbalLock) {
  for (const double y : {kPi / 2, -kPi / 2}) {
    // At the lock (cos EUy of pi/2 in double is 6e-17): EUz = 0 by the documented choice, EUx
    // carries the rotation about the vertical, and R is kept to a few eps.
    const Eigen::Matrix3d R = rotation_BP({0.4, y, -0.7});
    const Eigen::Vector3d recovered = euler_from_rotation(R);
    EXPECT_EQ(recovered.z(), 0.0);
    EXPECT_NEAR(std::abs(recovered.y()), kPi / 2, 1e-12);  // the lock's threshold on cos EUy
    EXPECT_EIGEN_NEAR(rotation_BP(recovered), R, 1e-15);
    // Just off the lock (cos EUy from 1e-11 to 1e-5) EUx and EUz are separately ill-determined
    // but R is still reproduced to round-off.
    for (const double off : {1e-11, 1e-9, 1e-7, 1e-5}) {
      const Eigen::Matrix3d near = rotation_BP({0.4, y > 0 ? y - off : y + off, -0.7});
      EXPECT_EIGEN_NEAR(rotation_BP(euler_from_rotation(near)), near, 1e-15) << "off " << off;
    }
  }
  // -pi (as a double) spells as +pi: the ranges are open at -pi.
  const Eigen::Vector3d half_turn = euler_from_rotation(rotation_BP({-kPi, 0.0, -kPi}));
  EXPECT_TRUE(in_canonical_ranges(half_turn));
  EXPECT_EIGEN_NEAR(rotation_BP(half_turn), rotation_BP({kPi, 0.0, kPi}), 1e-15);
}

}  // namespace
}  // namespace tmbs
