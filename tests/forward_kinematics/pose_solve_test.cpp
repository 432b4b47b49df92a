// The row policy of lengths to pose: checks on the lengths, honest convergence, and a warm
// start that never changes the answer of a row that does not continue the previous one.

#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/model/canonical_angles.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs {
namespace {

ForwardKinematicsOptions tolerance_options() { return ForwardKinematicsOptions{}; }

/// The fast solver and the menu's faithful one.
const std::array<LengthsSolver, 2> kSolvers = {&solve_forward_kinematics_fast,
                                               &solve_forward_kinematics};

/// Random poses of the kind a user gives row by row: angles up to 0.5, 0.5, 0.8 rad, offsets
/// up to 30 in.
std::vector<Pose> scattered_poses(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Pose> poses;
  for (std::size_t k = 0; k < count; ++k) {
    Pose pose;
    pose.euler =
        Eigen::Vector3d(0.5 * unit(generator), 0.5 * unit(generator), 0.8 * unit(generator));
    pose.offset = Eigen::Vector3d(30 * unit(generator), 30 * unit(generator), 30 * unit(generator));
    poses.push_back(pose);
  }
  return poses;
}

TEST(PoseRows, WarmAndColdGiveTheSamePoseOnEveryScatteredRow) {
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  for (const LengthsSolver solver : kSolvers) {
    std::optional<Vector6d> previous;
    int restarted = 0;
    for (const Pose& pose : scattered_poses(solver == kSolvers[0] ? 5000 : 1000, seed)) {
      const Vector6d length = actuator_lengths(geometry, pose);
      const Vector6d cold_w = original_initial_guess(length);
      const PoseRow warm = solve_pose_row(geometry, length, cold_w, previous ? &*previous : nullptr,
                                          tolerance_options(), solver);
      const PoseRow cold =
          solve_pose_row(geometry, length, cold_w, nullptr, tolerance_options(), solver);
      ASSERT_TRUE(cold.solved) << pose.to_vector().transpose();
      ASSERT_TRUE(warm.solved) << pose.to_vector().transpose();
      EXPECT_EQ(cold.start, SolveStart::kCold);
      // Converged to 1e-12 steps from the exact lengths of `pose` (rounded): 1e-9 leaves
      // room for the conditioning of T (|T^-1| |dF| with dF ~ eps |L|^2).
      EXPECT_EIGEN_NEAR(warm.result.pose.to_vector(), cold.result.pose.to_vector(), 1e-9)
          << "start " << describe(warm.start);
      EXPECT_EIGEN_NEAR(cold.result.pose.to_vector(), pose.to_vector(), 1e-9);
      restarted += warm.start == SolveStart::kRestarted ? 1 : 0;
      previous = warm.result.w;
    }
    // Rows this far apart are not a trajectory: (nearly) every warm start is refused.
    EXPECT_GT(restarted, 900);
  }
}

TEST(PoseRows, TheTwoRowExampleIsSolvedColdOnItsSecondRow) {
  const Geometry geometry = tmbs_geometry();
  const Pose first = Pose::from_vector(
      (Vector6d() << 0.480359, -0.102576, -0.683139, 7.767, 16.711, -13.813).finished());
  const Pose second = Pose::from_vector(
      (Vector6d() << -0.412856, -0.167414, 0.742522, 15.482, -22.92, -15.217).finished());
  const Vector6d length1 = actuator_lengths(geometry, first);
  const Vector6d length2 = actuator_lengths(geometry, second);
  const PoseRow row1 = solve_pose_row(geometry, length1, original_initial_guess(length1), nullptr,
                                      tolerance_options(), &solve_forward_kinematics_fast);
  ASSERT_TRUE(row1.solved);
  const PoseRow row2 =
      solve_pose_row(geometry, length2, original_initial_guess(length2), &row1.result.w,
                     tolerance_options(), &solve_forward_kinematics_fast);
  ASSERT_TRUE(row2.solved);
  EXPECT_EQ(row2.start, SolveStart::kRestarted);
  EXPECT_EIGEN_NEAR(row2.result.pose.to_vector(), second.to_vector(), 1e-9);  // as above
}

TEST(PoseRows, ATrajectoryIsFollowedWarm) {
  // 2 s of a 1 kHz trajectory (0.5 Hz, amplitudes 0.3 rad and 20 in): every row warm after
  // the first, each the pose that generated it.
  const Geometry geometry = tmbs_geometry();
  std::optional<Vector6d> previous;
  int warm_rows = 0;
  constexpr int kRows = 2000;
  for (int k = 0; k < kRows; ++k) {
    const double t = k * 1e-3;
    const double phase = 2 * std::numbers::pi * 0.5 * t;
    const Pose pose = Pose::from_vector(
        (Vector6d() << 0.3 * std::sin(phase), 0.2 * std::sin(1.3 * phase), 0.3 * std::cos(phase),
         20 * std::sin(0.7 * phase), 20 * std::cos(phase), 10 * std::sin(phase))
            .finished());
    const Vector6d length = actuator_lengths(geometry, pose);
    const PoseRow row = solve_pose_row(geometry, length, original_initial_guess(length),
                                       previous ? &*previous : nullptr, tolerance_options(),
                                       &solve_forward_kinematics_fast);
    ASSERT_TRUE(row.solved) << "row " << k;
    EXPECT_EIGEN_NEAR(row.result.pose.to_vector(), pose.to_vector(), 1e-9) << "row " << k;
    warm_rows += row.start == SolveStart::kWarm ? 1 : 0;
    previous = row.result.w;
  }
  EXPECT_EQ(warm_rows, kRows - 1);
}

TEST(PoseRows, TheUniquenessRadiusHoldsNoOtherRootAndTheExistenceRadiusReachesTheRoot) {
  // Independent of the theorem's algebra: roots found by Newton from many random starts, and
  // the mirror image across the base plane (the same lengths for the planar TMBS), are never
  // inside the uniqueness ball; the generating pose is inside the existence ball of a point
  // near it.
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const Pose& pose : scattered_poses(40, seed)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const Vector6d root = unknowns_from_pose(geometry, pose);
    ForwardKinematicsResult near = solve_forward_kinematics(geometry, length, root, {});
    ASSERT_EQ(near.status, Status::kOk);
    const KantorovichRadii radii = kantorovich_radii(geometry, length, near);
    ASSERT_GT(radii.uniqueness, 0.0);
    const Eigen::Matrix3d M = Eigen::Vector3d(1, 1, -1).asDiagonal();
    const Eigen::Matrix3d R_mirror = M * rotation_BP(pose.euler) * M;
    Vector6d mirror;
    mirror << euler_from_rotation(R_mirror), root(3), root(4), -root(5);
    EXPECT_EIGEN_NEAR(length_residuals(geometry, mirror, length), Vector6d::Zero(), 1e-8);
    EXPECT_GT(scaled_distance(geometry, mirror, near.w), radii.uniqueness);
    for (int start = 0; start < 25; ++start) {
      Vector6d guess = root;
      guess.head<3>() += testing::random_vector<3>(generator, 1.5);
      guess.tail<3>() += testing::random_vector<3>(generator, 150.0);
      const ForwardKinematicsResult other = solve_forward_kinematics(geometry, length, guess, {});
      if (other.status != Status::kOk && other.status != Status::kBelowBase) {
        continue;
      }
      Vector6d other_w = other.w;
      other_w.head<3>() = canonical_euler(other_w.head<3>());
      const double distance = scaled_distance(geometry, other_w, near.w);
      // Either the same root (to the solver's 1e-12 steps, scaled by r_P ~ 100 in) or outside.
      EXPECT_TRUE(distance < 1e-8 || distance >= radii.uniqueness)
          << "distance " << distance << " uniqueness " << radii.uniqueness;
    }
    // A point 1e-3 in (scaled) off the root: the theorem puts a root within `existence`.
    Vector6d off = root;
    off.tail<3>() += testing::random_vector<3>(generator, 1e-3);
    const ForwardKinematicsResult unsolved = solve_forward_kinematics(
        geometry, length, off,
        ForwardKinematicsOptions{.mode = IterationMode::kFixedCount, .iteration_count = 0});
    const KantorovichRadii from_off = kantorovich_radii(geometry, length, unsolved);
    ASSERT_GT(from_off.uniqueness, 0.0);
    EXPECT_LE(scaled_distance(geometry, off, root), from_off.existence);
  }
}

TEST(LengthChecks, RefuseZeroNegativeNonFiniteAndUnreachableLengths) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d neutral = Vector6d::Constant(geometry.dneutral);
  EXPECT_EQ(check_lengths(geometry, neutral).problem, LengthProblem::kNone);
  for (int i = 0; i < 6; ++i) {
    for (const double bad : {0.0, -0.0, -geometry.dneutral}) {
      Vector6d length = neutral;
      length(i) = bad;
      const LengthCheck check = check_lengths(geometry, length);
      EXPECT_EQ(check.problem, LengthProblem::kNotPositive);
      EXPECT_EQ(check.actuator, i);
    }
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
      Vector6d length = neutral;
      length(i) = bad;
      EXPECT_EQ(check_lengths(geometry, length).problem, LengthProblem::kNonFinite);
    }
    // Longer than any other leg plus the joints between them allow.
    for (int j = 0; j < 6; ++j) {
      if (j == i) {
        continue;
      }
      const double sides = (geometry.p_BoBi_B.col(i) - geometry.p_BoBi_B.col(j)).norm() +
                           (geometry.p_PoPi_P.col(i) - geometry.p_PoPi_P.col(j)).norm();
      Vector6d length = neutral;
      length(i) = neutral(j) + sides * (1 + 1e-9);
      const LengthCheck check = check_lengths(geometry, length);
      EXPECT_EQ(check.problem, LengthProblem::kUnreachable) << i << " " << j;
      length(i) = neutral(j) + sides * (1 - 1e-9);
      // Within every pair's inequality only if the other pairs allow it too; this one does.
      if (check_lengths(geometry, length).problem == LengthProblem::kUnreachable) {
        EXPECT_NE(check_lengths(geometry, length).other, j);
      }
    }
  }
  // Lengths of real poses are never refused.
  const std::uint64_t seed = testing::test_seed();
  for (const Pose& pose : scattered_poses(2000, seed)) {
    EXPECT_EQ(check_lengths(geometry, actuator_lengths(geometry, pose)).problem,
              LengthProblem::kNone);
  }
  // A refused row is not solved.
  Vector6d negative = neutral;
  negative(0) = -negative(0);
  const PoseRow row = solve_pose_row(geometry, negative, original_initial_guess(negative), nullptr,
                                     tolerance_options(), &solve_forward_kinematics_fast);
  EXPECT_FALSE(row.solved);
  EXPECT_FALSE(row.converged);
  EXPECT_EQ(row.iterations, 0);
}

TEST(PoseRows, ConvergedMeansTheStepAndTheResidualMeetTheToleranceInEveryMode) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d length = actuator_lengths(
      geometry, Pose::from_vector((Vector6d() << 0.349, 0, 0, 0, 0, 0).finished()));
  const Vector6d guess = original_initial_guess(length);
  for (const LengthsSolver solver : kSolvers) {
    ForwardKinematicsOptions fixed;
    fixed.mode = IterationMode::kFixedCount;
    fixed.iteration_count = 0;
    EXPECT_FALSE(solve_pose_row(geometry, length, guess, nullptr, fixed, solver).converged);
    fixed.iteration_count = 2;  // two updates from the guess: not yet at 1e-12
    EXPECT_FALSE(solve_pose_row(geometry, length, guess, nullptr, fixed, solver).converged);
    fixed.iteration_count = 20;  // Newton converges in ~6: the rest are round-off steps
    const PoseRow solved = solve_pose_row(geometry, length, guess, nullptr, fixed, solver);
    EXPECT_TRUE(solved.converged);
    EXPECT_TRUE(solved.solved);
    // Unreachable lengths (100, 300 alternating) never converge, whatever the count.
    const Vector6d unreachable = (Vector6d() << 100, 300, 100, 300, 100, 300).finished();
    fixed.iteration_count = 50;
    const PoseRow stuck = solve_pose_row(geometry, unreachable, original_initial_guess(unreachable),
                                         nullptr, fixed, solver);
    EXPECT_FALSE(stuck.converged);
    EXPECT_FALSE(stuck.solved);
    const PoseRow capped =
        solve_pose_row(geometry, unreachable, original_initial_guess(unreachable), nullptr,
                       tolerance_options(), solver);
    EXPECT_FALSE(capped.converged);
    EXPECT_TRUE(
        solve_pose_row(geometry, length, guess, nullptr, tolerance_options(), solver).converged);
  }
}

/// The Kantorovich test of solve_pose_row, decided from the public radii: the warm solve from
/// `previous` converged (the last step and the next below epsilon) with status kOk, and 2 d +
/// existence < uniqueness.
bool warm_start_proven(const Geometry& geometry, const Vector6d& length, const Vector6d& previous,
                       LengthsSolver solver) {
  const ForwardKinematicsOptions options = tolerance_options();
  const ForwardKinematicsResult warm = solver(geometry, length, previous, options);
  const bool converged = warm.status == Status::kOk && warm.iterations > 0 &&
                         (warm.last_step.array().abs() < options.epsilon.array()).all() &&
                         (warm.next_step.array().abs() < options.epsilon.array()).all();
  if (!converged) {
    return false;
  }
  const KantorovichRadii radii = kantorovich_radii(geometry, length, warm);
  const double d = scaled_distance(geometry, warm.w, previous);
  return radii.uniqueness > 0.0 && 2.0 * d + radii.existence < radii.uniqueness;
}

TEST(PoseRows, TheWarmDecisionIsTheKantorovichTestEvenAtItsBoundary) {
  // The row policy decides most rows by a quick sufficient bound before the radii: it must
  // accept exactly where the radii accept. Previous poses along a random direction from the
  // root, at steps around the boundary of acceptance (found by bisection) and well inside it.
  const Geometry geometry = tmbs_geometry();
  const PoseRowSetup setup = make_pose_row_setup(geometry);
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  int warm_rows = 0;
  int restarted_rows = 0;
  for (const LengthsSolver solver : kSolvers) {
    for (const Pose& pose : scattered_poses(60, seed)) {
      const Vector6d length = actuator_lengths(geometry, pose);
      const Vector6d root = unknowns_from_pose(geometry, pose);
      Vector6d direction;
      direction.head<3>() = testing::random_vector<3>(generator, 1.0) / setup.joint_radius;
      direction.tail<3>() = testing::random_vector<3>(generator, 1.0);
      const auto previous_at = [&](double t) -> Vector6d { return root + t * direction; };
      double accepted = 1e-3;  // [in]: a start this near is proven on every pose here
      double refused = 100.0;  // far beyond any uniqueness radius of the TMBS
      ASSERT_TRUE(warm_start_proven(geometry, length, previous_at(accepted), solver));
      ASSERT_FALSE(warm_start_proven(geometry, length, previous_at(refused), solver));
      for (int halving = 0; halving < 45; ++halving) {
        const double middle = 0.5 * (accepted + refused);
        (warm_start_proven(geometry, length, previous_at(middle), solver) ? accepted : refused) =
            middle;
      }
      for (const double t : {0.5 * accepted, 0.9 * accepted, 0.99 * accepted, accepted, refused,
                             1.01 * refused, 1.1 * refused}) {
        const Vector6d previous = previous_at(t);
        const PoseRow row = solve_pose_row(geometry, setup, length, original_initial_guess(length),
                                           &previous, tolerance_options(), solver);
        const bool proven = warm_start_proven(geometry, length, previous, solver);
        EXPECT_EQ(row.start, proven ? SolveStart::kWarm : SolveStart::kRestarted)
            << "step " << t << " boundary " << accepted;
        (proven ? warm_rows : restarted_rows) += 1;
      }
    }
  }
  // Both decisions are tested on many rows (the boundary's two sides at least).
  EXPECT_GT(warm_rows, 200);
  EXPECT_GT(restarted_rows, 200);
}

/// check_lengths's pair tests as written, on every pair (the reference for its quick path).
LengthCheck pair_test_reference(const Geometry& geometry, const Vector6d& length) {
  LengthCheck check;
  constexpr double kAllowance = 64 * std::numeric_limits<double>::epsilon();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double sides = (geometry.p_BoBi_B.col(i) - geometry.p_BoBi_B.col(j)).norm() +
                           (geometry.p_PoPi_P.col(i) - geometry.p_PoPi_P.col(j)).norm();
      if (i != j && length(i) - length(j) > sides + kAllowance * (length(i) + length(j) + sides)) {
        return LengthCheck{LengthProblem::kUnreachable, i, j, sides};
      }
    }
  }
  return check;
}

TEST(LengthChecks, TheQuickPathRefusesWhatEveryPairTestRefuses) {
  // Lengths whose range is near the smallest pair limit: the quick path (the range within that
  // limit) and the pair tests must give the same check, refusal, pair and limit.
  const Geometry geometry = tmbs_geometry();
  const PoseRowSetup setup = make_pose_row_setup(geometry);
  double smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      smallest = i == j ? smallest : std::min(smallest, setup.pair_limit(i, j));
    }
  }
  EXPECT_EQ(setup.smallest_pair_limit, smallest);
  PoseRowSetup without_quick_path = setup;
  without_quick_path.smallest_pair_limit = 0.0;
  std::mt19937_64 generator(testing::test_seed());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int refused = 0;
  for (int k = 0; k < 20000; ++k) {
    // Spreads from 0.9 to 1.6 times the smallest limit: both sides of it.
    const double spread = smallest * (0.9 + 0.7 * unit(generator));
    Vector6d length =
        Vector6d::Constant(geometry.dneutral) + testing::random_vector<6>(generator, 0.5 * spread);
    if (k % 7 == 0) {  // exactly at a pair's limit, where the allowance decides
      const int i = k % 6;
      const int j = (k / 6) % 6 == i ? (i + 1) % 6 : (k / 6) % 6;
      length(i) = length(j) + setup.pair_limit(i, j);
    }
    const LengthCheck quick = check_lengths(setup, length);
    const LengthCheck full = check_lengths(without_quick_path, length);
    const LengthCheck reference = pair_test_reference(geometry, length);
    for (const LengthCheck& check : {full, reference}) {
      EXPECT_EQ(quick.problem, check.problem) << length.transpose();
      EXPECT_EQ(quick.actuator, check.actuator);
      EXPECT_EQ(quick.other, check.other);
      EXPECT_EQ(quick.limit, check.limit);
    }
    refused += quick.problem == LengthProblem::kUnreachable ? 1 : 0;
  }
  EXPECT_GT(refused, 1000);
  EXPECT_LT(refused, 19000);
}

}  // namespace
}  // namespace tmbs
