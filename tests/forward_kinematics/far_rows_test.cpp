// The row policy's bound on lengths too far from the previous row's for a warm start to be
// proven: a row it sends straight to the cold solve is one whose warm start the Kantorovich
// test would have rejected, and the row is the same as with the warm attempt but for `start`
// and `iterations`.

#include "tmbs/certify/pose_solve.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs {
namespace {

/// The fast solver and the menu's faithful one.
const std::array<LengthsSolver, 2> kSolvers = {&solve_forward_kinematics_fast,
                                               &solve_forward_kinematics};

/// One row after a previous solved row, with and without the previous row's lengths (with
/// them the bound may skip the warm start): counts of each outcome.
struct FarRowCounts {
  int skipped = 0;  // solved cold without a warm attempt
  int warm = 0;     // proven warm (the bound must never have skipped these)
  int rows = 0;
};

void expect_same_row_but_start(const Geometry& geometry, const PoseRowSetup& setup,
                               const Vector6d& previous_w, const Vector6d& previous_length,
                               const Vector6d& length, LengthsSolver solver, FarRowCounts& counts) {
  const ForwardKinematicsOptions options;
  const Vector6d cold_w = original_initial_guess(length);
  const PoseRow tried =
      solve_pose_row(geometry, setup, length, cold_w, &previous_w, options, solver);
  const PoseRow row = solve_pose_row(geometry, setup, length, cold_w, &previous_w, options, solver,
                                     &previous_length);
  ++counts.rows;
  counts.warm += tried.start == SolveStart::kWarm && tried.branch == Branch::kKept ? 1 : 0;
  if (row.start == SolveStart::kCold) {
    ++counts.skipped;
    // Skipped only where the warm start would have been tried and rejected.
    EXPECT_EQ(tried.start, SolveStart::kRestarted);
    EXPECT_LT(row.iterations, tried.iterations);
  } else {
    EXPECT_EQ(row.start, tried.start);
    EXPECT_EQ(row.iterations, tried.iterations);
  }
  // Every other part of the row is the same bits.
  EXPECT_EQ(row.branch, tried.branch);
  EXPECT_EQ(row.solved, tried.solved);
  EXPECT_EQ(row.converged, tried.converged);
  EXPECT_EIGEN_NEAR(row.result.w, tried.result.w, 0.0);
  EXPECT_EIGEN_NEAR(row.result.residual, tried.result.residual, 0.0);
}

TEST(FarRows, TheBoundSkipsOnlyWarmStartsTheTestRejects) {
  const Geometry geometry = tmbs_geometry();
  const PoseRowSetup setup = make_pose_row_setup(geometry);
  const std::uint64_t seed = testing::test_seed();
  const std::vector<Pose> starts = testing::random_poses(60, seed, 0.2, 20.0);
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const LengthsSolver solver : kSolvers) {
    FarRowCounts counts;
    for (const Pose& start : starts) {
      const Vector6d previous_w = unknowns_from_pose(geometry, start);
      const Vector6d previous_length = actuator_lengths(geometry, start);
      Vector6d direction;  // in the scaled unknowns (angles times r_P = 100 in)
      for (int k = 0; k < 6; ++k) {
        direction(k) = unit(generator) / (k < 3 ? 100.0 : 1.0);
      }
      // Steps of 0.25 in growing by 1.4: from rows proven warm through the bound (about 20
      // in of length) to rows 40 in away.
      for (double step = 0.25; step < 40.0; step *= 1.4) {
        Pose pose = Pose::from_vector(start.to_vector() + step * direction);
        const Vector6d length = actuator_lengths(geometry, pose);
        expect_same_row_but_start(geometry, setup, previous_w, previous_length, length, solver,
                                  counts);
      }
    }
    // Both sides of the bound on many rows.
    EXPECT_GT(counts.skipped, counts.rows / 10);
    EXPECT_GT(counts.warm, counts.rows / 10);
  }
}

TEST(FarRows, ScatteredRowsAreMostlySkipped) {
  // Random poses within +-0.35 rad and +-30 in: the bound (21 to 24 in of length for the
  // TMBS) holds for most pairs of rows.
  const Geometry geometry = tmbs_geometry();
  const PoseRowSetup setup = make_pose_row_setup(geometry);
  const std::vector<Pose> poses = testing::random_poses(200, testing::test_seed());
  FarRowCounts counts;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    expect_same_row_but_start(geometry, setup, unknowns_from_pose(geometry, poses[k - 1]),
                              actuator_lengths(geometry, poses[k - 1]),
                              actuator_lengths(geometry, poses[k]), kSolvers[0], counts);
  }
  EXPECT_GT(counts.skipped, counts.rows * 3 / 4);
}

}  // namespace
}  // namespace tmbs
