#include "tmbs/kinematics/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs {
namespace {

ForwardKinematicsOptions tolerance_options(double epsilon, int max_iterations = 50) {
  ForwardKinematicsOptions options;
  options.mode = IterationMode::kTolerance;
  options.epsilon = Vector6d::Constant(epsilon);
  options.max_iterations = max_iterations;
  return options;
}

TEST(ResidualJacobian, MatchesCentralDifferencesOfTheResiduals) {
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  for (const Pose& pose : testing::random_poses(300, seed)) {
    const Vector6d w = unknowns_from_pose(geometry, pose);
    const Vector6d length = Vector6d::Constant(160.0);
    const Matrix6d T = residual_jacobian(geometry, w);
    for (int k = 0; k < 6; ++k) {
      constexpr double kStep = 1e-5;
      const Vector6d numeric = (length_residuals(geometry, w + kStep * Vector6d::Unit(k), length) -
                                length_residuals(geometry, w - kStep * Vector6d::Unit(k), length)) /
                               (2 * kStep);
      // F is a quadratic in the offsets (exact central differences) and a trigonometric
      // polynomial in the angles: truncation h^2/6 * 2|L||Pp| ~ 1e-6, round-off
      // 4e4 in^2 * eps / h ~ 1e-6. 2e-5 [in^2/rad] bounds both; T entries are up to ~6e4.
      EXPECT_EIGEN_NEAR(T.col(k), numeric, 2e-5) << "unknown " << k;
    }
  }
}

TEST(ForwardKinematics, RoundTripRecoversRandomPosesAndLengths) {
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  const auto poses = testing::random_poses(5000, seed);
  const ForwardKinematicsOptions options = tolerance_options(1e-13);
  int max_iterations = 0;
  double max_offset_error_in = 0.0;
  double max_angle_error_rad = 0.0;
  double max_length_error_in = 0.0;
  for (const Pose& pose : poses) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const ForwardKinematicsResult result = solve_forward_kinematics(geometry, length, options);
    ASSERT_EQ(result.status, Status::kOk) << "pose " << pose.to_vector().transpose();
    max_iterations = std::max(max_iterations, result.iterations);
    max_angle_error_rad =
        std::max(max_angle_error_rad, (result.pose.euler - pose.euler).cwiseAbs().maxCoeff());
    max_offset_error_in =
        std::max(max_offset_error_in, (result.pose.offset - pose.offset).cwiseAbs().maxCoeff());
    max_length_error_in =
        std::max(max_length_error_in,
                 (actuator_lengths(geometry, result.pose) - length).cwiseAbs().maxCoeff());
  }
  std::cout << "5000 poses: max iterations " << max_iterations << ", max errors "
            << max_angle_error_rad << " rad, " << max_offset_error_in << " in, lengths "
            << max_length_error_in << " in\n";
  // The required bounds: the solve is quadratically convergent, so once the step is below
  // 1e-13 the error is round-off of the 160 in lengths (~1e-13 in, ~1e-15 rad).
  EXPECT_LT(max_offset_error_in, 1e-9);
  EXPECT_LT(max_angle_error_rad, 1e-11);
  EXPECT_LT(max_length_error_in, 1e-9);
  // From the original guess, Newton-Raphson needs at most 8 updates anywhere in the set.
  EXPECT_LE(max_iterations, 8);
}

TEST(ForwardKinematics, ConvergesForEveryTable52PoseInFewIterations) {
  const Geometry geometry = tmbs_geometry();
  const double poses[][6] = {{0, 0, 0, 0, 0, 0},
                             {0.349, 0, 0, 0, 0, 0},
                             {0, 0.349, 0, 0, 0, 0},
                             {0, 0, 0.349, 0, 0, 0},
                             {0, 0, 0, 30, 0, 0},
                             {0, 0, 0, 0, 30, 0},
                             {0, 0, 0, 0, 0, 30},
                             {0.26, 0.26, 0.26, 10, 10, 10},
                             {-0.26, 0.26, 0.26, 10, 10, 10},
                             {-0.26, -0.26, -0.26, 10, 10, 10},
                             {0, 0, 0, 10, 10, 10}};
  for (const auto& values : poses) {
    const Pose pose = Pose::from_vector(Eigen::Map<const Vector6d>(values));
    const Vector6d length = actuator_lengths(geometry, pose);
    const ForwardKinematicsResult result =
        solve_forward_kinematics(geometry, length, tolerance_options(1e-10));
    ASSERT_EQ(result.status, Status::kOk);
    // Measured: 5 or 6 updates (the last one confirms the step is below 1e-10).
    EXPECT_LE(result.iterations, 7) << pose.to_vector().transpose();
    EXPECT_EIGEN_NEAR(result.pose.to_vector(), pose.to_vector(), 1e-9);
    // Residuals F = |L|^2 - L^2 of 160 in lengths: round-off ~ 2.6e4 * eps * a few.
    EXPECT_EIGEN_NEAR(result.residual, Vector6d::Zero(), 1e-9);
  }
}

TEST(ForwardKinematics, FixedCountModePerformsExactlyThatManyUpdatesAndRecordsThem) {
  const Geometry geometry = tmbs_geometry();
  Vector6d dof;
  dof << 0.349, 0, 0, 0, 0, 0;
  const Vector6d length = actuator_lengths(geometry, Pose::from_vector(dof));
  for (const int count : {0, 1, 3, 12}) {
    ForwardKinematicsOptions options;
    options.mode = IterationMode::kFixedCount;
    options.iteration_count = count;
    options.record_iterates = true;
    const ForwardKinematicsResult result = solve_forward_kinematics(geometry, length, options);
    EXPECT_EQ(result.status, Status::kOk);
    EXPECT_EQ(result.iterations, count);
    ASSERT_EQ(result.iterates.size(), static_cast<std::size_t>(count + 1));
    EXPECT_EQ(result.iterates.front(), original_initial_guess(length));
    EXPECT_EQ(result.iterates.back(), result.w);
    // The original's initial guess: zero angles and offsets, VERT the mean length.
    EXPECT_EQ(result.iterates.front().head<5>(), (Eigen::Matrix<double, 5, 1>::Zero()));
    EXPECT_DOUBLE_EQ(result.iterates.front()(5), length.mean());
  }
}

TEST(ForwardKinematics, NewtonStepsConvergeQuadratically) {
  const Geometry geometry = tmbs_geometry();
  Vector6d dof;
  dof << -0.26, 0.26, 0.26, 10, 10, 10;
  const Vector6d length = actuator_lengths(geometry, Pose::from_vector(dof));
  ForwardKinematicsOptions options;
  options.mode = IterationMode::kFixedCount;
  options.iteration_count = 6;
  options.record_iterates = true;
  const ForwardKinematicsResult result = solve_forward_kinematics(geometry, length, options);
  const Vector6d exact = unknowns_from_pose(geometry, Pose::from_vector(dof));
  // Each error is at most C times the square of the one before (C from the second derivative
  // over T, of order 1/|L| here) once the iterate is close.
  for (std::size_t k = 2; k + 1 < result.iterates.size(); ++k) {
    const double previous = (result.iterates[k] - exact).norm();
    const double next = (result.iterates[k + 1] - exact).norm();
    if (previous < 1e-6) {
      break;  // round-off from here on
    }
    EXPECT_LT(next, 1.0 * previous * previous + 1e-12) << "iteration " << k;
  }
}

TEST(ForwardKinematics, UnreachableLengthsStopAtTheCapWithAStatus) {
  const Geometry geometry = tmbs_geometry();
  Vector6d mixed;
  mixed << 100, 300, 100, 300, 100, 300;
  for (const Vector6d& length : {Vector6d(Vector6d::Constant(10.0)), mixed}) {
    const ForwardKinematicsResult result =
        solve_forward_kinematics(geometry, length, tolerance_options(1e-10, 40));
    // No pose has these lengths; Newton-Raphson wanders without meeting the tolerance.
    EXPECT_EQ(result.status, Status::kNotConverged) << length.transpose();
    EXPECT_EQ(result.iterations, 40);
    EXPECT_TRUE(result.w.allFinite());
  }
}

TEST(ForwardKinematics, NonFiniteAndInvalidArgumentsAreRefused) {
  const Geometry geometry = tmbs_geometry();
  Vector6d length = Vector6d::Constant(160.0);
  length(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve_forward_kinematics(geometry, length, tolerance_options(1e-10)).status,
            Status::kNonFinite);
  length(2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solve_forward_kinematics(geometry, length, tolerance_options(1e-10)).status,
            Status::kNonFinite);
  const Vector6d good = Vector6d::Constant(160.0);
  EXPECT_EQ(solve_forward_kinematics(geometry, good, tolerance_options(0.0)).status,
            Status::kInvalidArgument);
  EXPECT_EQ(solve_forward_kinematics(geometry, good, tolerance_options(1e-10, 0)).status,
            Status::kInvalidArgument);
  ForwardKinematicsOptions negative;
  negative.mode = IterationMode::kFixedCount;
  negative.iteration_count = -1;
  EXPECT_EQ(solve_forward_kinematics(geometry, good, negative).status, Status::kInvalidArgument);
}

TEST(ForwardKinematics, ASingularTIsReportedWithTheLastValidIterate) {
  // Parallel actuators (platform joints above base joints): no actuator resists a horizontal
  // translation, so the X and Y columns of T are zero at zero angles.
  Geometry geometry = tmbs_geometry();
  geometry.p_PoPi_P = geometry.p_BoBi_B;
  const Vector6d length = Vector6d::Constant(geometry.hgt);
  const ForwardKinematicsResult result =
      solve_forward_kinematics(geometry, length, tolerance_options(1e-10));
  EXPECT_EQ(result.status, Status::kSingularMatrix);
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.w, original_initial_guess(length));
}

TEST(ForwardKinematics, WarmStartFromANearbyPoseConvergesInAFewSteps) {
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const Pose& pose : testing::random_poses(500, seed)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    Vector6d nearby = unknowns_from_pose(geometry, pose);
    nearby.head<3>() += testing::random_vector<3>(generator, 1e-3);        // 1 mrad
    nearby.tail<3>() += testing::random_vector<3>(generator, 1.0 / 25.4);  // 1 mm
    const ForwardKinematicsResult result =
        solve_forward_kinematics(geometry, length, nearby, tolerance_options(1e-12));
    ASSERT_EQ(result.status, Status::kOk);
    EXPECT_LE(result.iterations, 4);
    EXPECT_EIGEN_NEAR(result.pose.to_vector(), pose.to_vector(), 1e-10);
  }
}

}  // namespace
}  // namespace tmbs
