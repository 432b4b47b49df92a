// The batched fast paths against the scalar core: sin_cos_batch against std::sin and std::cos,
// actuator_lengths_batch against actuator_lengths, over fixed-seed random inputs.

#include "tmbs/fast/batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs {
namespace {

constexpr std::uint64_t kSeed = 20261212;

/// Poses uniform within +/-0.35 rad and +/-30 in of neutral (the benchmark's set).
using testing::random_poses;

std::vector<double> random_angles(std::size_t count, double max_abs_rad, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> angle_rad(-max_abs_rad, max_abs_rad);
  std::vector<double> angles(count);
  for (double& angle : angles) {
    angle = angle_rad(generator);
  }
  return angles;
}

// Both functions are within about 1 ulp of the exact value, |value| <= 1 (ulp <= 1.1e-16),
// and the reduction adds at most ulp(pi/4) / 2 = 5.6e-17: 3e-16 bounds the difference.
constexpr double kSinCosTolerance = 3e-16;

void expect_sin_cos_match(const std::vector<double>& angles) {
  std::vector<double> sin_angle(angles.size());
  std::vector<double> cos_angle(angles.size());
  ASSERT_EQ(sin_cos_batch(angles, sin_angle, cos_angle), Status::kOk);
  double max_difference = 0.0;
  for (std::size_t n = 0; n < angles.size(); ++n) {
    EXPECT_NEAR(sin_angle[n], std::sin(angles[n]), kSinCosTolerance) << "angle " << angles[n];
    EXPECT_NEAR(cos_angle[n], std::cos(angles[n]), kSinCosTolerance) << "angle " << angles[n];
    max_difference = std::max({max_difference, std::abs(sin_angle[n] - std::sin(angles[n])),
                               std::abs(cos_angle[n] - std::cos(angles[n]))});
  }
  ::testing::Test::RecordProperty("max_difference", std::to_string(max_difference));
}

TEST(SinCosBatch, MatchesTheLibraryWithinTheMotionRange) {
  expect_sin_cos_match(random_angles(100000, 0.35, kSeed));
}

TEST(SinCosBatch, MatchesTheLibraryOverEveryQuadrantAndLargeAngles) {
  expect_sin_cos_match(random_angles(100000, 10.0, kSeed + 1));
  expect_sin_cos_match(random_angles(20000, 1e5, kSeed + 2));
}

TEST(SinCosBatch, QuadrantBoundariesAndSpecialValues) {
  constexpr double kPi = 3.141592653589793;
  std::vector<double> angles = {0.0, -0.0, 1e-300, -1e-300, 5e-324, 1e-8, -1e-8};
  for (int k = -8; k <= 8; ++k) {
    for (const double delta : {-1e-12, 0.0, 1e-12}) {
      angles.push_back(k * kPi / 4.0 + delta);
    }
  }
  expect_sin_cos_match(angles);

  // Beyond the reduction's range and non-finite angles go to the library.
  const std::vector<double> wide = {2e5,
                                    -3.5e7,
                                    1e300,
                                    std::numeric_limits<double>::infinity(),
                                    -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::quiet_NaN()};
  std::vector<double> sin_angle(wide.size());
  std::vector<double> cos_angle(wide.size());
  ASSERT_EQ(sin_cos_batch(wide, sin_angle, cos_angle), Status::kOk);
  for (std::size_t n = 0; n < wide.size(); ++n) {
    if (std::isfinite(wide[n])) {
      EXPECT_EQ(sin_angle[n], std::sin(wide[n]));
      EXPECT_EQ(cos_angle[n], std::cos(wide[n]));
    } else {
      EXPECT_TRUE(std::isnan(sin_angle[n]));
      EXPECT_TRUE(std::isnan(cos_angle[n]));
    }
  }
  // Signed zero is kept, as sin(-0) = -0.
  std::vector<double> zero = {-0.0};
  std::vector<double> sin_zero(1);
  std::vector<double> cos_zero(1);
  ASSERT_EQ(sin_cos_batch(zero, sin_zero, cos_zero), Status::kOk);
  EXPECT_TRUE(std::signbit(sin_zero[0]));
  EXPECT_EQ(cos_zero[0], 1.0);
}

TEST(SinCosBatch, RefusesSpansOfDifferentSizes) {
  const std::vector<double> angles(5, 0.1);
  std::vector<double> sin_angle(4, -7.0);
  std::vector<double> cos_angle(5, -7.0);
  EXPECT_EQ(sin_cos_batch(angles, sin_angle, cos_angle), Status::kInvalidArgument);
  EXPECT_EQ(sin_angle, std::vector<double>(4, -7.0));  // nothing written
  EXPECT_EQ(cos_angle, std::vector<double>(5, -7.0));
}

// The required bound. Rounding alone: sin/cos within 3e-16 move a joint at 100 in by 3e-14 in,
// and some ten roundings of numbers up to ~250 in add ~10 * 2.8e-14 = 3e-13 in at worst.
constexpr double kLengthToleranceIn = 1e-12;

TEST(ActuatorLengthsBatch, MatchesTheScalarPathOverTheRandomSet) {
  const Geometry geometry = tmbs_geometry();
  const std::vector<Pose> poses = random_poses(10000, kSeed);
  std::vector<Vector6d> lengths(poses.size());
  ASSERT_EQ(actuator_lengths_batch(geometry, poses, lengths), Status::kOk);
  double max_difference = 0.0;
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const Vector6d expected = actuator_lengths(geometry, poses[n]);
    ASSERT_EIGEN_NEAR(lengths[n], expected, kLengthToleranceIn) << "pose " << n;
    max_difference = std::max(max_difference, (lengths[n] - expected).cwiseAbs().maxCoeff());
  }
  ::testing::Test::RecordProperty("max_difference_in", std::to_string(max_difference));
}

TEST(ActuatorLengthsBatch, EveryBatchSizeAndAGeneralGeometry) {
  // A platform with joints out of its plane exercises the third column of R_BP.
  Geometry geometry = tmbs_geometry();
  for (int i = 0; i < kActuatorCount; ++i) {
    geometry.p_PoPi_P(2, i) = -4.0 + 1.5 * i;
    geometry.p_BoBi_B(2, i) = 2.0 - 0.5 * i;
  }
  const std::vector<Pose> all = random_poses(70, kSeed + 3);
  for (const std::size_t count : {0U, 1U, 15U, 16U, 17U, 33U, 70U}) {
    const std::vector<Pose> poses(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(count));
    std::vector<Vector6d> lengths(count, Vector6d::Constant(-1.0));
    ASSERT_EQ(actuator_lengths_batch(geometry, poses, lengths), Status::kOk);
    for (std::size_t n = 0; n < count; ++n) {
      EXPECT_EIGEN_NEAR(lengths[n], actuator_lengths(geometry, poses[n]), kLengthToleranceIn);
    }
  }
}

TEST(ActuatorLengthsBatch, WideAndNonFiniteAnglesFollowTheScalarPath) {
  const Geometry geometry = tmbs_geometry();
  std::vector<Pose> poses = random_poses(20, kSeed + 4);
  poses[3].euler.x() = 123456.7;                                  // beyond the reduction
  poses[7].euler.z() = std::numeric_limits<double>::quiet_NaN();  // non-finite
  poses[9].offset.y() = std::numeric_limits<double>::infinity();
  std::vector<Vector6d> lengths(poses.size());
  ASSERT_EQ(actuator_lengths_batch(geometry, poses, lengths), Status::kOk);
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const Vector6d expected = actuator_lengths(geometry, poses[n]);
    for (int i = 0; i < kActuatorCount; ++i) {
      if (std::isfinite(expected(i))) {
        EXPECT_NEAR(lengths[n](i), expected(i), kLengthToleranceIn) << "pose " << n;
      } else {
        EXPECT_EQ(std::isnan(lengths[n](i)), std::isnan(expected(i))) << "pose " << n;
        EXPECT_EQ(std::isinf(lengths[n](i)), std::isinf(expected(i))) << "pose " << n;
      }
    }
  }
}

TEST(ActuatorLengthsBatch, TheScalarPathGivesTheSameBits) {
  // actuator_lengths performs the batch's operations in the batch's order, so the CLI's lengths
  // (the batch) and every single-pose caller agree exactly: random poses, a geometry with
  // joints out of its planes, an angle beyond the reduction and non-finite values.
  Geometry general = tmbs_geometry();
  for (int i = 0; i < kActuatorCount; ++i) {
    general.p_PoPi_P(2, i) = -4.0 + 1.5 * i;
    general.p_BoBi_B(2, i) = 2.0 - 0.5 * i;
  }
  std::vector<Pose> poses = random_poses(2000, kSeed + 5);
  poses[3].euler.x() = 123456.7;
  poses[7].euler.z() = std::numeric_limits<double>::quiet_NaN();
  poses[9].offset.y() = std::numeric_limits<double>::infinity();
  poses[11].euler.y() = -3.0;  // another quadrant
  for (const Geometry& geometry : {tmbs_geometry(), general}) {
    std::vector<Vector6d> lengths(poses.size());
    ASSERT_EQ(actuator_lengths_batch(geometry, poses, lengths), Status::kOk);
    for (std::size_t n = 0; n < poses.size(); ++n) {
      const Vector6d single = actuator_lengths(geometry, poses[n]);
      for (int i = 0; i < kActuatorCount; ++i) {
        if (std::isnan(single(i))) {
          EXPECT_TRUE(std::isnan(lengths[n](i))) << "pose " << n << " actuator " << i;
        } else {
          EXPECT_EQ(single(i), lengths[n](i)) << "pose " << n << " actuator " << i;
        }
      }
    }
  }
}

TEST(ActuatorLengthsBatch, RefusesSpansOfDifferentSizes) {
  const Geometry geometry = tmbs_geometry();
  const std::vector<Pose> poses = random_poses(3, kSeed);
  std::vector<Vector6d> lengths(2, Vector6d::Constant(-1.0));
  EXPECT_EQ(actuator_lengths_batch(geometry, poses, lengths), Status::kInvalidArgument);
  for (const Vector6d& length : lengths) {
    EXPECT_EQ(length, Vector6d::Constant(-1.0));  // nothing written
  }
}

/// The poses as rows of six doubles, row-major (layout "C") or column-major ("F").
std::vector<double> pose_table(const std::vector<Pose>& poses, bool row_major) {
  const std::size_t n = poses.size();
  std::vector<double> table(6 * n);
  for (std::size_t r = 0; r < n; ++r) {
    const Vector6d pose = poses[r].to_vector();
    for (std::size_t k = 0; k < 6; ++k) {
      table[row_major ? 6 * r + k : k * n + r] = pose(static_cast<Eigen::Index>(k));
    }
  }
  return table;
}

TEST(ActuatorLengthsBatch, RowsOfDoublesGiveThePoseOverloadsBitsInEveryLayout) {
  // The Python module reads NumPy arrays through PoseRowsView: the same numbers to the bit as
  // the Pose overload (the same lane arithmetic), for any strides and every block remainder.
  Geometry geometry = tmbs_geometry();
  geometry.p_PoPi_P(2, 4) = 3.5;  // out of plane: the third column of R_BP
  std::vector<Pose> poses = random_poses(37, kSeed + 5);
  poses[5].euler.y() = std::numeric_limits<double>::quiet_NaN();
  poses[6].euler.x() = 2.5e5;  // beyond the reduction
  std::vector<Vector6d> expected(poses.size());
  ASSERT_EQ(actuator_lengths_batch(geometry, poses, expected), Status::kOk);
  const auto n = static_cast<std::ptrdiff_t>(poses.size());
  const std::vector<double> c_order = pose_table(poses, true);
  const std::vector<double> f_order = pose_table(poses, false);
  std::vector<double> backwards = c_order;  // each row stored Z, Y, X, EUz, EUy, EUx
  for (std::size_t r = 0; r < poses.size(); ++r) {
    std::reverse(backwards.begin() + static_cast<std::ptrdiff_t>(6 * r),
                 backwards.begin() + static_cast<std::ptrdiff_t>(6 * r + 6));
  }
  const std::vector<PoseRowsView> views = {
      {c_order.data(), poses.size(), 6, 1},                 // C-contiguous
      {f_order.data(), poses.size(), 1, n},                 // F-contiguous
      {c_order.data() + 6 * (n - 1), poses.size(), -6, 1},  // rows reversed (last row first)
      {backwards.data() + 5, poses.size(), 6, -1},          // columns reversed
      {c_order.data(), poses.size() / 2, 12, 1},            // every other row
  };
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::vector<double> lengths(6 * views[v].count, -1.0);
    ASSERT_EQ(actuator_lengths_batch(geometry, views[v], lengths), Status::kOk);
    for (std::size_t r = 0; r < views[v].count; ++r) {
      const std::size_t source = v == 2 ? poses.size() - 1 - r : v == 4 ? 2 * r : r;
      for (int i = 0; i < kActuatorCount; ++i) {
        const double got = lengths[6 * r + static_cast<std::size_t>(i)];
        const double want = expected[source](i);
        EXPECT_TRUE(got == want || (std::isnan(got) && std::isnan(want)))
            << "view " << v << " row " << r << " L" << i + 1 << ": " << got << " vs " << want;
      }
    }
  }
}

TEST(ActuatorLengthsBatch, RowsOfDoublesRefuseAWrongOutputSize) {
  const Geometry geometry = tmbs_geometry();
  const std::vector<double> table = pose_table(random_poses(3, kSeed), true);
  std::vector<double> lengths(17, -1.0);
  EXPECT_EQ(actuator_lengths_batch(geometry, PoseRowsView{table.data(), 3, 6, 1}, lengths),
            Status::kInvalidArgument);
  for (const double length : lengths) {
    EXPECT_EQ(length, -1.0);  // nothing written
  }
  std::vector<double> none;
  EXPECT_EQ(actuator_lengths_batch(geometry, PoseRowsView{nullptr, 0, 6, 1}, none), Status::kOk);
}

}  // namespace
}  // namespace tmbs
