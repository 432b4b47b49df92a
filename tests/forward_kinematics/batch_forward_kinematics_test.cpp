// The fast lengths-to-pose path against the faithful Newton-Raphson and against the poses the
// lengths came from, over the fixed-seed random set.

#include "tmbs/fast/fast_forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/fast/batch.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs {
namespace {

constexpr std::uint64_t kSeed = 20261212;

/// Poses uniform within +/-0.35 rad and +/-30 in of neutral (the benchmark's set).
using testing::random_poses;

// The required bound between the two solvers: both stop when every update is below 1e-12, and
// Newton's quadratic convergence leaves each within round-off of the same root.
constexpr double kSolverAgreement = 1e-12;
// Pose recovered from its own lengths: the lengths carry ~3e-14 in of rounding, amplified by
// the conditioning of T (|T^-1| |T| ~ 1e3 here): 1e-10 leaves a wide margin.
constexpr double kRoundTripTolerance = 1e-10;

TEST(FastForwardKinematics, MatchesTheFaithfulSolverOverTheRandomSetCold) {
  const Geometry geometry = tmbs_geometry();
  const std::vector<Pose> poses = random_poses(10000, kSeed);
  std::vector<Vector6d> lengths(poses.size());
  ASSERT_EQ(actuator_lengths_batch(geometry, poses, lengths), Status::kOk);
  const ForwardKinematicsOptions options;
  int failures = 0;
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const ForwardKinematicsResult faithful =
        solve_forward_kinematics(geometry, lengths[n], options);
    const ForwardKinematicsResult fast =
        solve_forward_kinematics_fast(geometry, lengths[n], options);
    ASSERT_EQ(faithful.status, Status::kOk) << "pose " << n;
    ASSERT_EQ(fast.status, Status::kOk) << "pose " << n;
    failures += fast.status == Status::kOk ? 0 : 1;
    ASSERT_EIGEN_NEAR(fast.pose.to_vector(), faithful.pose.to_vector(), kSolverAgreement)
        << "pose " << n;
    ASSERT_EIGEN_NEAR(fast.pose.to_vector(), poses[n].to_vector(), kRoundTripTolerance)
        << "pose " << n;
    // Residuals of a converged solve are round-off of |L|^2 ~ 3e4 in^2: 1e-9 in^2 is ~1e5 eps.
    EXPECT_EIGEN_NEAR(fast.residual, Vector6d::Zero(), 1e-9) << "pose " << n;
  }
  EXPECT_EQ(failures, 0);
}

TEST(FastForwardKinematics, MatchesTheFaithfulSolverWarm) {
  const Geometry geometry = tmbs_geometry();
  const std::vector<Pose> poses = random_poses(2000, kSeed + 1);
  const ForwardKinematicsOptions options;
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const Vector6d length = actuator_lengths(geometry, poses[n]);
    Vector6d initial_w = unknowns_from_pose(geometry, poses[n]);
    initial_w.head<3>().array() += 1e-3;      // 1 mrad
    initial_w.tail<3>().array() += 1 / 25.4;  // 1 mm
    const ForwardKinematicsResult faithful =
        solve_forward_kinematics(geometry, length, initial_w, options);
    const ForwardKinematicsResult fast =
        solve_forward_kinematics_fast(geometry, length, initial_w, options);
    ASSERT_EQ(fast.status, faithful.status) << "pose " << n;
    ASSERT_EIGEN_NEAR(fast.w, faithful.w, kSolverAgreement) << "pose " << n;
  }
}

TEST(FastForwardKinematics, FixedCountIteratesFollowTheFaithfulOnes) {
  const Geometry geometry = tmbs_geometry();
  const std::vector<Pose> poses = random_poses(200, kSeed + 2);
  ForwardKinematicsOptions options;
  options.mode = IterationMode::kFixedCount;
  options.record_iterates = true;
  for (const int count : {0, 1, 3, 8}) {
    options.iteration_count = count;
    for (const Pose& pose : poses) {
      const Vector6d length = actuator_lengths(geometry, pose);
      const ForwardKinematicsResult faithful = solve_forward_kinematics(geometry, length, options);
      const ForwardKinematicsResult fast = solve_forward_kinematics_fast(geometry, length, options);
      ASSERT_EQ(fast.status, faithful.status);
      ASSERT_EQ(fast.iterations, faithful.iterations);
      ASSERT_EQ(fast.iterates.size(), faithful.iterates.size());
      for (std::size_t k = 0; k < fast.iterates.size(); ++k) {
        // Early iterates are far from the root, where Newton amplifies round-off by |T^-1| |F'|
        // per step (~1e3); 1e-9 of unknowns of order 1 rad and 150 in still separates a
        // different update (which moves them by > 1e-3) from round-off.
        EXPECT_EIGEN_NEAR(fast.iterates[k], faithful.iterates[k], 1e-9) << "iterate " << k;
      }
      EXPECT_EIGEN_NEAR(fast.residual, faithful.residual, 1e-6 * (1.0 + faithful.residual.norm()));
    }
  }
}

TEST(FastForwardKinematics, RefusesWhatTheFaithfulSolverRefuses) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d length = actuator_lengths(geometry, Pose::neutral());
  ForwardKinematicsOptions options;

  Vector6d bad_length = length;
  bad_length(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve_forward_kinematics_fast(geometry, bad_length, options).status,
            Status::kNonFinite);

  options.max_iterations = 0;
  EXPECT_EQ(solve_forward_kinematics_fast(geometry, length, options).status,
            Status::kInvalidArgument);
  options.max_iterations = 100;
  options.epsilon(4) = 0.0;
  EXPECT_EQ(solve_forward_kinematics_fast(geometry, length, options).status,
            Status::kInvalidArgument);
  options.epsilon(4) = 1e-12;
  options.mode = IterationMode::kFixedCount;
  options.iteration_count = -1;
  EXPECT_EQ(solve_forward_kinematics_fast(geometry, length, options).status,
            Status::kInvalidArgument);

  // All platform joints at its origin: the angles do not move any length, T is singular.
  Geometry degenerate = geometry;
  degenerate.p_PoPi_P.setZero();
  const ForwardKinematicsOptions defaults;
  const ForwardKinematicsResult faithful = solve_forward_kinematics(degenerate, length, defaults);
  const ForwardKinematicsResult fast = solve_forward_kinematics_fast(degenerate, length, defaults);
  EXPECT_EQ(faithful.status, Status::kSingularMatrix);
  EXPECT_EQ(fast.status, Status::kSingularMatrix);
  EXPECT_EQ(fast.iterations, faithful.iterations);
  EXPECT_EIGEN_NEAR(fast.w, faithful.w, 0.0);  // no update made: the initial guess itself
}

TEST(FastForwardKinematics, NeverLoopsForeverOnUnreachableLengths) {
  const Geometry geometry = tmbs_geometry();
  ForwardKinematicsOptions options;
  options.max_iterations = 50;
  // Lengths no pose can have (one leg far longer than the others can follow).
  Vector6d length = Vector6d::Constant(160.0);
  length(0) = 900.0;
  const ForwardKinematicsResult faithful = solve_forward_kinematics(geometry, length, options);
  const ForwardKinematicsResult fast = solve_forward_kinematics_fast(geometry, length, options);
  EXPECT_NE(fast.status, Status::kOk);
  EXPECT_LE(fast.iterations, 50);
  EXPECT_EQ(faithful.status == Status::kOk, fast.status == Status::kOk);
}

}  // namespace
}  // namespace tmbs
