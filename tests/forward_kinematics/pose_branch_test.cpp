// tmbs pose along trajectories up to and through singular poses: every row the arithmetic can
// solve is ok and reproduces its lengths (the printed pose, read back, gives them), and a row
// whose pose is not proven to continue the previous row's assembly mode says so in `branch`.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "singular_sweeps.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::cli::testing {
namespace {

/// `tmbs pose -f csv` of the lengths of `poses` (full precision), with `extra` options.
CsvTable pose_rows(const std::vector<Pose>& poses, const std::string& name,
                   const std::string& extra, int& status) {
  const Geometry geometry = default_platform().geometry;
  std::string text = "L1,L2,L3,L4,L5,L6\n";
  for (const Pose& pose : poses) {
    const Vector6d length = actuator_lengths(geometry, pose);
    text += fmt::format("{},{},{},{},{},{}\n", length(0), length(1), length(2), length(3),
                        length(4), length(5));
  }
  const std::string input = write_file(name, text);
  const RunResult run = run_tmbs("pose -f csv --input '" + input + "' " + extra);
  status = run.status;
  return parse_csv(run.out);
}

/// The checks of every row of `table` against its trajectory `poses`: rows before
/// `must_solve` are ok; an ok row's printed pose gives its lengths back to 1e-12 relative
/// (|F_i| <= 1e-12 L_i^2 is 5e-13 L_i; the rest is the rounding of the recomputation); its
/// branch is "changed" wherever det S (from the printed poses) changed sign from the previous
/// ok row, never "kept" where the pose left the trajectory, and empty on the first row only.
/// The number of "changed" rows.
int check_table(const CsvTable& table, const std::vector<Pose>& poses, std::size_t must_solve) {
  const Geometry geometry = default_platform().geometry;
  const double radius_P = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  EXPECT_EQ(table.rows.size(), poses.size());
  const std::array<std::string, 6> kNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
  int changed = 0;
  bool have_previous = false;
  Pose previous;
  bool previous_on_track = false;
  for (std::size_t k = 0; k < table.rows.size() && k < poses.size(); ++k) {
    const std::string& status = table.text(k, "status");
    if (status != "ok") {
      // Beyond a singular pose a row may have no pose; it says why.
      EXPECT_GE(k, must_solve) << "row " << k << ": " << status;
      EXPECT_FALSE(status.empty());
      continue;
    }
    Vector6d printed;
    Vector6d length;
    for (int j = 0; j < 6; ++j) {
      printed(j) = table.number(k, kNames[static_cast<std::size_t>(j)]);
      length(j) = table.number(k, fmt::format("L{}", j + 1));
    }
    const Pose pose = Pose::from_vector(printed);
    const double error =
        ((actuator_lengths(geometry, pose) - length).array().abs() / length.array()).maxCoeff();
    EXPECT_LE(error, 1e-12) << "row " << k;
    EXPECT_EQ(table.text(k, "converged"), "true") << "row " << k;
    // Within 1e-4 in of the trajectory (the error at cond S 2e6 is below that; another mode
    // is inches away).
    const bool on_track = pose_distance(radius_P, pose, poses[k]) < 1e-4;
    const std::string& branch = table.text(k, "branch");
    if (!have_previous) {
      EXPECT_EQ(branch, "") << "row " << k;
    } else {
      EXPECT_TRUE(branch == "kept" || branch == "unproven" || branch == "changed") << branch;
      if (det_S_sign(geometry, pose) != det_S_sign(geometry, previous)) {
        EXPECT_EQ(branch, "changed") << "row " << k;
      }
      if (previous_on_track && !on_track) {
        EXPECT_NE(branch, "kept") << "row " << k;
      }
    }
    changed += branch == "changed" ? 1 : 0;
    have_previous = true;
    previous = pose;
    previous_on_track = on_track;
  }
  return changed;
}

// EUz from 88.8 to 90 deg in 2,001 rows (cond S 3e3 to 4e8 at 90 deg): without the round-off
// floor in the rows' convergence test, 377 rows fail "did not converge" and the exit status
// is 1; now every row is ok, and the branch column is filled after the first row.
TEST(PoseBranch, YawUpTo90DegreesIsOkOnEveryRow) {
  std::vector<Pose> poses;
  for (int k = 0; k <= 2000; ++k) {
    Vector6d pose = Vector6d::Zero();
    pose(2) = (88.8 + 1.2 * k / 2000.0) * std::numbers::pi / 180.0;
    poses.push_back(Pose::from_vector(pose));
  }
  int status = -1;
  const CsvTable table = pose_rows(poses, "yaw-to-90.csv", "", status);
  EXPECT_EQ(status, 0);
  check_table(table, poses, poses.size());
  // Most rows continue the previous one, proven.
  int kept = 0;
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    kept += table.text(k, "branch") == "kept" ? 1 : 0;
  }
  EXPECT_GT(kept, 1800);
}

// In every assembly mode above the base of a pose's lengths, a line to a singular pose of S
// and back out (cond S from about 1e2 to 2e6), each mode's first pose the initial guess: the
// rows up to the singular pose are all ok; past it, det S has the other sign, and a row whose
// pose has it says "changed" (without the branch detection of solve_pose_row it says
// "unproven" and this fails).
TEST(PoseBranch, EveryModeUpToASingularityIsOkAndItsBranchChangeReported) {
  const Geometry geometry = default_platform().geometry;
  Vector6d start;
  start << 0.1, -0.05, 0.2, 3.0, -2.0, 5.0;
  const std::vector<SingularSweep> sweeps =
      singular_sweeps(geometry, Pose::from_vector(start), 20261224);
  ASSERT_GE(sweeps.size(), 2U);
  int changed = 0;
  for (const SingularSweep& sweep : sweeps) {
    const Vector6d guess = sweep.poses.front().to_vector();
    int status = -1;
    const CsvTable table = pose_rows(sweep.poses, fmt::format("sweep-{}.csv", sweep.mode),
                                     fmt::format("--initial-guess={},{},{},{},{},{}", guess(0),
                                                 guess(1), guess(2), guess(3), guess(4), guess(5)),
                                     status);
    changed += check_table(table, sweep.poses, sweep.crossing);
  }
  EXPECT_GT(changed, 0);
}

}  // namespace
}  // namespace tmbs::cli::testing
