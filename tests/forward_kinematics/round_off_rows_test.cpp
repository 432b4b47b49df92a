// Pose rows near singular poses: a row the arithmetic can solve is solved (the round-off
// floor is recognised as convergence), it reproduces its lengths, and a row whose pose is not
// proven to continue the previous row's assembly mode says so in its branch.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "singular_sweeps.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs {
namespace {

using testing::det_S_sign;
using testing::pose_distance;

constexpr double kDeg = std::numbers::pi / 180.0;

/// The largest |L_i(pose) - L_i| / L_i of a row's pose, recomputed from the pose.
double length_error(const Geometry& geometry, const Pose& pose, const Vector6d& length) {
  return ((actuator_lengths(geometry, pose) - length).array().abs() / length.array()).maxCoeff();
}

/// Rows along `poses` by the row policy (warm), with the checks every row must pass: solved,
/// the lengths reproduced, and a branch that is kept only where the pose continues the
/// previous row's, changed wherever det S changed sign; the rows' branches in `branches`.
/// Rows from `must_solve` on (beyond a singular pose) may have no pose (a warm start past a
/// singularity may go below the base), reported by their status; those that have one pass the
/// same checks.
void check_rows(const Geometry& geometry, const std::vector<Pose>& poses, LengthsSolver solver,
                const char* name, std::vector<Branch>& branches,
                std::size_t must_solve = static_cast<std::size_t>(-1)) {
  const PoseRowSetup setup = make_pose_row_setup(geometry);
  const ForwardKinematicsOptions options;
  const Vector6d cold_w = unknowns_from_pose(geometry, poses.front());
  Vector6d previous_w;
  Pose previous_pose;
  bool previous_on_track = false;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Vector6d length = actuator_lengths(geometry, poses[k]);
    // The cold start of every row is the trajectory's first pose (tmbs pose --initial-guess),
    // so that the first row is in the sweep's mode.
    const PoseRow row = solve_pose_row(geometry, setup, length, cold_w,
                                       k == 0 ? nullptr : &previous_w, options, solver);
    // Every row of these trajectories has a pose (a real one) and cond S at most 2e6: the
    // round-off floor there is about 2e6 eps |w| ~ 1e-7, far inside what the arithmetic
    // solves. Removing the floor from the convergence test (meets_tolerance) fails hundreds
    // of rows here with "did not converge".
    if (k >= must_solve && !row.solved) {
      branches.push_back(row.branch);  // its status says why (kBelowBase, kNotConverged)
      continue;
    }
    ASSERT_TRUE(row.solved) << name << " row " << k << " status " << describe(row.result.status)
                            << " iterations " << row.iterations << " cond S "
                            << testing::cond_S(geometry, poses[k]);
    // Reproduced: |F_i| <= 1e-12 L_i^2 means |L_i(pose) - L_i| <= 5e-13 L_i; 1e-12 allows
    // the rounding of the lengths recomputed from the printed pose.
    EXPECT_LE(length_error(geometry, row.result.pose, length), 1e-12) << name << " row " << k;
    // On the trajectory: within 1e-4 in of its pose (the error near cond 2e6 is about
    // 2e6 * 1e-12 relative of the lengths ~ 1e-4 in at most; another mode is inches away).
    const double radius_P = setup.joint_radius;
    const bool on_track = pose_distance(radius_P, row.result.pose, poses[k]) < 1e-4;
    if (k > 0) {
      // The determinant sign of S at the printed poses, computed from S itself (not from
      // the solver's T): a change is always reported. Without the branch detection in
      // solve_pose_row, the rows past the singular pose are "unproven" and this fails.
      if (det_S_sign(geometry, row.result.pose) != det_S_sign(geometry, previous_pose)) {
        EXPECT_EQ(row.branch, Branch::kChanged) << name << " row " << k;
      }
      // A pose off the trajectory after one on it is never called the same branch.
      if (previous_on_track && !on_track) {
        EXPECT_NE(row.branch, Branch::kKept) << name << " row " << k;
      }
      if (row.branch == Branch::kKept) {
        EXPECT_EQ(row.start, SolveStart::kWarm) << name << " row " << k;
      }
    } else {
      EXPECT_EQ(row.branch, Branch::kNone);
    }
    branches.push_back(row.branch);
    previous_w = row.result.w;
    previous_pose = row.result.pose;
    previous_on_track = on_track;
  }
}

// EUz from 88.8 to 90 deg in 2,001 rows (cond S 3e3 to 4e8): before the round-off floor was
// recognised, 377 of these rows failed with "did not converge" (the updates stall at about
// cond(S) eps |w|, above the default tolerance 1e-12); now each is solved and reproduces its
// lengths, by both solvers.
TEST(RoundOffRows, YawUpTo90DegreesIsSolvedOnEveryRow) {
  const Geometry geometry = default_platform().geometry;
  std::vector<Pose> poses;
  for (int k = 0; k <= 2000; ++k) {
    Vector6d pose = Vector6d::Zero();
    pose(2) = (88.8 + 1.2 * k / 2000.0) * kDeg;
    poses.push_back(Pose::from_vector(pose));
  }
  for (const auto& [solver, name] :
       {std::pair{LengthsSolver{&solve_forward_kinematics_fast}, "fast"},
        std::pair{LengthsSolver{&solve_forward_kinematics}, "faithful"}}) {
    std::vector<Branch> branches;
    check_rows(geometry, poses, solver, name, branches);
  }
}

// Every assembly mode of a pose's lengths, along a line to a singular pose of S and through
// it: cond S from about 1e2 to 2e6 and down again. Each row is solved, and the rows where det
// S changes sign (at least one on every sweep that the solver follows through) say changed.
TEST(RoundOffRows, EveryModeUpToASingularityIsSolvedAndItsBranchReported) {
  const Geometry geometry = default_platform().geometry;
  Vector6d start_pose;
  start_pose << 0.1, -0.05, 0.2, 3.0, -2.0, 5.0;
  const Pose start = Pose::from_vector(start_pose);
  const std::vector<testing::SingularSweep> sweeps =
      testing::singular_sweeps(geometry, start, 20261224);
  // Every real mode above the base (4 of the 8 real modes here) has its sweep.
  const AssemblyModes modes = solve_assemblies(geometry, actuator_lengths(geometry, start));
  std::size_t above_base = 0;
  for (int m = 0; m < modes.count; ++m) {
    above_base += modes.modes[static_cast<std::size_t>(m)].above_base ? 1U : 0U;
  }
  ASSERT_GE(above_base, 2U);
  ASSERT_EQ(sweeps.size(), above_base);
  int changed = 0;
  for (const testing::SingularSweep& sweep : sweeps) {
    std::vector<Branch> branches;
    check_rows(geometry, sweep.poses, &solve_forward_kinematics_fast, "fast", branches,
               sweep.crossing);
    for (const Branch branch : branches) {
      changed += branch == Branch::kChanged ? 1 : 0;
    }
  }
  EXPECT_GT(changed, 0);  // the check of det S's sign has something to check
}

}  // namespace
}  // namespace tmbs
