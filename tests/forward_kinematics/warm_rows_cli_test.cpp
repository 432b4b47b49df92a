// The Kantorovich test as `tmbs pose` applies it over the rows of a file: a row is solved
// from the previous row's pose ("warm") exactly when the test proves that solve continuous
// with it, 2 d + existence radius < uniqueness radius (d the scaled distance between the
// previous pose and the warm solution), recomputed here from the printed poses with the
// library's radii; otherwise the row is solved again from the original guess ("restarted"),
// or, where the lengths jump too far for the test ever to pass (the first row of each path),
// from the original guess without the warm attempt ("cold").
// Rows whose steps grow geometrically cross the boundary of acceptance on every direction.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs::cli::testing {
namespace {

/// Whether the warm solve from `previous` is converged and proven continuous with it.
bool proven_warm(const Geometry& geometry, const Vector6d& length, const Vector6d& previous) {
  const ForwardKinematicsOptions options;
  const ForwardKinematicsResult warm =
      solve_forward_kinematics_fast(geometry, length, previous, options);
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

TEST(WarmRows, ARowIsSolvedWarmExactlyWhereTheKantorovichTestProvesIt) {
  const Geometry geometry = tmbs_geometry();
  const double r_P = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  std::mt19937_64 generator(20261223);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::string lengths = "L1,L2,L3,L4,L5,L6\n";
  std::vector<Vector6d> poses;
  for (int path = 0; path < 8; ++path) {
    Vector6d pose;
    pose << 0.2 * unit(generator), 0.2 * unit(generator), 0.3 * unit(generator),
        10 * unit(generator), 10 * unit(generator), 10 * unit(generator);
    Vector6d direction;
    direction << unit(generator) / r_P, unit(generator) / r_P, unit(generator) / r_P,
        unit(generator), unit(generator), unit(generator);
    // Steps of 0.01 in growing by 1.5 each row: from far inside the uniqueness radius to
    // beyond it.
    double step = 0.01;
    for (int k = 0; k < 14; ++k, step *= 1.5) {
      pose += step * direction;
      poses.push_back(pose);
      const Vector6d length = actuator_lengths(geometry, Pose::from_vector(pose));
      lengths += fmt::format("{},{},{},{},{},{}\n", length(0), length(1), length(2), length(3),
                             length(4), length(5));
    }
  }
  const RunResult run = run_tmbs("pose -f csv --input " + write_file("steps.csv", lengths));
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), poses.size());
  int warm = 0;
  int restarted = 0;
  const char* names[6] = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
  for (std::size_t row = 1; row < table.rows.size(); ++row) {
    Vector6d previous_pose;
    for (int k = 0; k < 6; ++k) {
      previous_pose(k) = table.number(row - 1, names[k]);
    }
    Vector6d printed_length;
    for (int i = 0; i < 6; ++i) {
      printed_length(i) = table.number(row, fmt::format("L{}", i + 1));
    }
    const bool expected = proven_warm(
        geometry, printed_length, unknowns_from_pose(geometry, Pose::from_vector(previous_pose)));
    const std::string& start = table.text(row, "start");
    if (expected) {
      EXPECT_EQ(start, "warm") << "row " << row;
    } else {
      EXPECT_TRUE(start == "restarted" || start == "cold") << "row " << row << ": " << start;
    }
    (expected ? warm : restarted) += 1;
    // Either way the row's pose is the pose its lengths came from (1e-9: converged to 1e-12;
    // the lengths are printed to round-trip digits).
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(table.number(row, names[k]), poses[row](k), 1e-9) << "row " << row;
    }
  }
  // Both decisions on many rows.
  EXPECT_GT(warm, 20);
  EXPECT_GT(restarted, 20);
}

}  // namespace
}  // namespace tmbs::cli::testing
