// tmbs assemblies through the executable: Dietmaier's 40 modes, the TMBS's mirror pairs, the
// generating pose as the `nearest` mode, passed-through columns, the three formats, and the
// lengths that have no mode or are refused.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "dietmaier.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr const char* kPoseNames[] = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

Pose row_pose(const CsvTable& table, std::size_t row, const std::string& prefix = "") {
  Vector6d pose;
  for (int k = 0; k < 6; ++k) {
    pose(k) = table.number(row, prefix + kPoseNames[k]);
  }
  return Pose::from_vector(pose);
}

std::string csv_of(const Vector6d& values) {
  return fmt::format("{},{},{},{},{},{}", values(0), values(1), values(2), values(3), values(4),
                     values(5));
}

/// The rows of a table whose rotation and origin are those of (R_BP, p_BoPo_B) [in] to the
/// tolerances.
int rows_with_pose(const CsvTable& table, const Geometry& geometry, const Eigen::Matrix3d& R_BP,
                   const Eigen::Vector3d& p_BoPo_B, double rotation_tolerance,
                   double offset_tolerance) {
  int found = 0;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    const Pose pose = row_pose(table, row);
    if ((rotation_BP(pose.euler) - R_BP).cwiseAbs().maxCoeff() <= rotation_tolerance &&
        (platform_origin_B(geometry, pose) - p_BoPo_B).cwiseAbs().maxCoeff() <= offset_tolerance) {
      ++found;
    }
  }
  return found;
}

/// Checks what holds for every mode row of a complete, successful run.
void expect_valid_modes(const CsvTable& table, const Geometry& geometry, const Vector6d& length) {
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    EXPECT_EQ(table.text(row, "status"), "ok") << "row " << row;
    EXPECT_EQ(table.number(row, "mode"), static_cast<double>(row + 1));
    const Pose pose = row_pose(table, row);
    // Canonical angles.
    EXPECT_TRUE(pose.euler.x() > -std::numbers::pi && pose.euler.x() <= std::numbers::pi);
    EXPECT_TRUE(pose.euler.z() > -std::numbers::pi && pose.euler.z() <= std::numbers::pi);
    EXPECT_LE(std::abs(pose.euler.y()), std::numbers::pi / 2);
    // Every mode has the lengths, recomputed here from the printed pose (17 digits): round-off
    // of lengths polished by Newton-Raphson, 1e-12 relative.
    const double scale = length.maxCoeff();
    EXPECT_LE((actuator_lengths(geometry, pose) - length).cwiseAbs().maxCoeff(), 1e-12 * scale)
        << "row " << row;
    EXPECT_LE(table.number(row, "residual"), 1e-12 * scale);
    EXPECT_EQ(table.text(row, "above_base"),
              platform_origin_B(geometry, pose).z() > 0.0 ? "true" : "false");
    EXPECT_GE(table.number(row, "cond_S"), 1.0);
    // Certified, with an error bound inside the box of uniqueness, or said not to be (no
    // numbers).
    if (table.text(row, "certified") == "true") {
      EXPECT_GT(table.number(row, "unique_within"), 0.0);
      EXPECT_GT(table.number(row, "error_bound"), 0.0);
      EXPECT_LT(table.number(row, "error_bound"), table.number(row, "unique_within"));
      // The mode's residual, a length error [in], is within what the error bound allows (the
      // exact mode has none): offsets each within e move a length by at most sqrt(3) e, angles
      // each within e / r_P turn a joint at most 3 e / r_P * r_P = 3 e, so residual <= 4.8
      // error_bound, plus the rounding of the lengths.
      EXPECT_LE(table.number(row, "residual"),
                5.0 * table.number(row, "error_bound") + 1e-12 * scale);
    } else {
      EXPECT_EQ(table.text(row, "unique_within"), "");
      EXPECT_EQ(table.text(row, "error_bound"), "");
    }
  }
}

TEST(Assemblies, DietmaiersLengthsHaveFortyModesWithThePublishedOne) {
  const Geometry geometry = tmbs::testing::dietmaier_geometry();
  const Vector6d length = tmbs::testing::dietmaier_lengths();
  const std::string config = std::string(" --config ") + TMBS_SOURCE_DIR + "/data/dietmaier.toml";
  const RunResult result = run_tmbs("assemblies -f csv" + config + " --lengths " + csv_of(length));
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 40U);
  expect_valid_modes(table, geometry, length);
  // The published mode, given to 15 digits for lengths rounded to 6: it is the exact root of
  // the rounded lengths to ~1e-6 / cond, 1e-9 here as in the core test.
  EXPECT_EQ(rows_with_pose(table, geometry, tmbs::testing::dietmaier_published_R_BP(),
                           tmbs::testing::dietmaier_published_p_BoPo_B(), 1e-9, 1e-9),
            1);
  int certified = 0;
  int nearest = 0;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    certified += table.text(row, "certified") == "true" ? 1 : 0;
    nearest += table.text(row, "nearest") == "true" ? 1 : 0;
    EXPECT_EQ(table.number(row, "L2"), 0.645275);  // the input, passed on to every row
  }
  // All 40 modes are nonsingular (Dietmaier's example is chosen far from singularities).
  EXPECT_EQ(certified, 40);
  // `nearest` is the pose `tmbs pose --cold` gives, when it gives one.
  const RunResult pose = run_tmbs("pose -f csv --cold" + config + " --lengths " + csv_of(length));
  const CsvTable solved = parse_csv(pose.out);
  ASSERT_EQ(solved.rows.size(), 1U);
  if (solved.text(0, "status") == "ok") {
    ASSERT_EQ(nearest, 1);
    const Pose expected = row_pose(solved, 0);
    // Newton-Raphson converged to 1e-12 in w: 1e-9 in the printed pose.
    EXPECT_EQ(rows_with_pose(table, geometry, rotation_BP(expected.euler),
                             platform_origin_B(geometry, expected), 1e-9, 1e-9),
              1);
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
      if (table.text(row, "nearest") == "true") {
        EXPECT_LE((row_pose(table, row).to_vector() - expected.to_vector()).cwiseAbs().maxCoeff(),
                  1e-9);
      }
    }
  } else {
    EXPECT_EQ(nearest, 0) << "tmbs pose --cold: " << solved.text(0, "status");
  }
}

TEST(Assemblies, TmbsModesComeInMirrorPairsAndTheGeneratingPoseIsTheNearest) {
  const Geometry geometry = tmbs_geometry();
  std::mt19937_64 generator(20261214);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::string poses = "label,EUx,EUy,EUz,X,Y,Z\n";
  std::vector<Vector6d> generating;
  for (int k = 0; k < 6; ++k) {
    Vector6d pose;
    pose << 0.3 * unit(generator), 0.3 * unit(generator), 0.5 * unit(generator),
        20 * unit(generator), 20 * unit(generator), 20 * unit(generator);
    generating.push_back(pose);
    poses += fmt::format("case{},{}\n", k, csv_of(pose));
  }
  const RunResult result = run_shell("{tmbs} lengths --input " + write_file("poses.csv", poses) +
                                     " | {tmbs} assemblies -f csv --input -");
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  const Eigen::Matrix3d M = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  std::size_t row = 0;
  for (int k = 0; k < 6; ++k) {
    // The rows of case k: its label and input pose passed through (the input's EUx..Z become
    // in_EUx..in_Z beside the modes' own), each with its mode number from 1.
    CsvTable rows;
    rows.titles = table.titles;
    const Vector6d length =
        actuator_lengths(geometry, Pose::from_vector(generating[static_cast<std::size_t>(k)]));
    while (row < table.rows.size() && table.text(row, "label") == fmt::format("case{}", k)) {
      rows.rows.push_back(table.rows[row]);
      EXPECT_EQ(row_pose(table, row, "in_").to_vector(),
                generating[static_cast<std::size_t>(k)]);  // shortest decimals
      // `tmbs lengths` prints the lengths to 17 digits: the same doubles.
      for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(table.number(row, fmt::format("L{}", i + 1)), length(i));
      }
      ++row;
    }
    ASSERT_GE(rows.rows.size(), 2U) << "case " << k;
    EXPECT_EQ(rows.rows.size() % 2, 0U) << "case " << k;
    expect_valid_modes(rows, geometry, length);
    int above = 0;
    int nearest = 0;
    for (std::size_t r = 0; r < rows.rows.size(); ++r) {
      const Pose mode = row_pose(rows, r);
      above += rows.text(r, "above_base") == "true" ? 1 : 0;
      nearest += rows.text(r, "nearest") == "true" ? 1 : 0;
      // Base and platform joints lie in z = 0: the reflection z -> -z maps the mode (R, p) to
      // (M R M, M p) with the same lengths, another mode (to the modes' round-off).
      EXPECT_EQ(rows_with_pose(rows, geometry, M * rotation_BP(mode.euler) * M,
                               M * platform_origin_B(geometry, mode), 1e-9, 1e-7),
                1)
          << "case " << k << ", mode " << r + 1 << " has no mirror";
    }
    EXPECT_EQ(2 * above, static_cast<int>(rows.rows.size()));
    // The generating pose is a mode, and the one tmbs pose --cold returns (Newton-Raphson from
    // the initial guess converges to it for these moderate poses:
    // tests/forward_kinematics/pose_policy_test).
    const Pose pose = Pose::from_vector(generating[static_cast<std::size_t>(k)]);
    EXPECT_EQ(rows_with_pose(rows, geometry, rotation_BP(pose.euler),
                             platform_origin_B(geometry, pose), 1e-9, 1e-7),
              1)
        << "case " << k;
    ASSERT_EQ(nearest, 1) << "case " << k;
    for (std::size_t r = 0; r < rows.rows.size(); ++r) {
      if (rows.text(r, "nearest") == "true") {
        // The modes are round-off accurate; the pose's angles are canonical already.
        EXPECT_LE((row_pose(rows, r).to_vector() - generating[static_cast<std::size_t>(k)])
                      .cwiseAbs()
                      .maxCoeff(),
                  1e-9);
      }
    }
  }
  EXPECT_EQ(row, table.rows.size());
}

TEST(Assemblies, CsvJsonAndTextAgree) {
  const std::string lengths = " --lengths 140,150,160,170,165,155";
  const RunResult csv = run_tmbs("assemblies -f csv" + lengths);
  const RunResult json = run_tmbs("assemblies -f json" + lengths);
  const RunResult text = run_tmbs("assemblies -f text" + lengths);
  ASSERT_EQ(csv.status, 0) << csv.err;
  ASSERT_EQ(json.status, 0) << json.err;
  ASSERT_EQ(text.status, 0) << text.err;
  const CsvTable table = parse_csv(csv.out);
  ASSERT_GE(table.rows.size(), 2U);
  const nlohmann::json rows = nlohmann::json::parse(json.out);
  ASSERT_EQ(rows.size(), table.rows.size());
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    for (const char* name : kPoseNames) {
      // Both print the shortest decimals that read back to the same double.
      EXPECT_EQ(rows[row].at(name).get<double>(), table.number(row, name));
    }
    EXPECT_EQ(rows[row].at("mode").get<int>(), static_cast<int>(row + 1));
    EXPECT_EQ(rows[row].at("certified").get<bool>(), table.text(row, "certified") == "true");
    EXPECT_EQ(rows[row].at("nearest").get<bool>(), table.text(row, "nearest") == "true");
    EXPECT_EQ(rows[row].at("status"), "ok");
  }
  // Text: a header naming the columns, then one line per mode.
  for (const char* name : {"mode", "EUx", "residual", "cond_S", "above_base", "certified",
                           "unique_within", "error_bound", "nearest", "path_failures", "status"}) {
    EXPECT_NE(text.out.find(name), std::string::npos) << name;
  }
  std::size_t lines = 0;
  for (const char c : text.out) {
    lines += c == '\n' ? 1 : 0;
  }
  EXPECT_GE(lines, table.rows.size() + 1);
}

TEST(Assemblies, LengthsWithoutAModeFailTheirRowWithAMessage) {
  // Alternating 100 and 300 in: two neighbouring legs differ by more than their joints allow.
  RunResult result = run_tmbs("assemblies -f csv --lengths 100,300,100,300,100,300");
  EXPECT_EQ(result.status, 1);
  CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 1U);
  EXPECT_NE(table.text(0, "status").find("exceeds"), std::string::npos) << table.text(0, "status");
  EXPECT_EQ(table.text(0, "mode"), "0");
  EXPECT_NE(result.err.find("tmbs assemblies"), std::string::npos) << result.err;
  // Equal lengths of 10 in meet every pair's inequality, but no pose has them (the joint
  // circles are 25 in apart): the paths all end complex.
  result = run_tmbs("assemblies -f csv --lengths 10,10,10,10,10,10");
  EXPECT_EQ(result.status, 1);
  table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 1U);
  EXPECT_EQ(table.text(0, "status"), "no real assembly mode has these lengths");
  EXPECT_TRUE(std::isnan(table.number(0, "EUx")));
  // Between rows with modes, such a row fails alone.
  const std::string file = write_file("mixed.csv",
                                      "L1,L2,L3,L4,L5,L6\n"
                                      "160,160,160,160,160,160\n"
                                      "10,10,10,10,10,10\n"
                                      "150,150,150,150,150,150\n");
  result = run_tmbs("assemblies -f csv --input " + file);
  EXPECT_EQ(result.status, 1);
  table = parse_csv(result.out);
  int failed = 0;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    failed += table.text(row, "status") == "ok" ? 0 : 1;
  }
  EXPECT_EQ(failed, 1);
  EXPECT_GE(table.rows.size(), 5U);  // two sets with at least two (mirror) modes each
}

TEST(Assemblies, RefusesZeroNegativeAndNonFiniteLengths) {
  const std::string file = write_file("bad.csv",
                                      "L1,L2,L3,L4,L5,L6\n"
                                      "160,160,0,160,160,160\n"
                                      "160,160,-160,160,160,160\n"
                                      "160,160,nan,160,160,160\n"
                                      "160,160,inf,160,160,160\n");
  const RunResult result = run_tmbs("assemblies -f csv --input " + file);
  EXPECT_EQ(result.status, 1);
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 4U);
  EXPECT_EQ(table.text(0, "status"), "no pose: L3 = 0 is not positive");
  EXPECT_EQ(table.text(1, "status"), "no pose: L3 = -160 is not positive");
  for (std::size_t row = 2; row < 4; ++row) {
    const std::string& status = table.text(row, "status");
    EXPECT_NE(status.find("L3"), std::string::npos) << status;
    EXPECT_NE(status, "ok");
  }
  // The same from the option.
  const RunResult option = run_tmbs("assemblies -f csv --lengths 160,160,-160,160,160,160");
  EXPECT_EQ(option.status, 1);
  EXPECT_EQ(parse_csv(option.out).text(0, "status"), "no pose: L3 = -160 is not positive");
}

}  // namespace
}  // namespace tmbs::cli::testing
