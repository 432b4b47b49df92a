// tmbs pose run as a user runs it: the report's Table 5-2 lengths, the text format, an
// unreachable row, the options, a long trajectory piped from tmbs lengths.

#include "batch_support.hpp"

namespace tmbs::cli::testing {
namespace {

// --- tmbs pose -------------------------------------------------------------------------------

TEST(PoseFromLengths, Table52LengthsGiveTheirPoses) {
  const Geometry geometry = tmbs_geometry();
  for (const Table52Row& row : table_5_2()) {
    for (const char* format : {"csv", "json"}) {
      const RunResult result =
          run_tmbs(fmt::format("pose -f {} --lengths {}", format, csv_of(row.length)));
      ASSERT_EQ(result.status, 0) << result.err;
      Vector6d pose;
      if (std::string(format) == "csv") {
        const CsvTable table = parse_csv(result.out);
        pose = row_pose(table, 0);
        EXPECT_EQ(table.text(0, "converged"), "true");
      } else {
        const nlohmann::json json = nlohmann::json::parse(result.out).at(0);
        for (int k = 0; k < 6; ++k) {
          pose(k) = json.at(kPoseNames[static_cast<std::size_t>(k)]).get<double>();
        }
        EXPECT_EQ(json.at("converged"), true);
        EXPECT_LE(json.at("iterations").get<int>(), 10);
      }
      // Round trip: the pose's lengths are the given ones (Newton-Raphson to 1e-12 steps; the
      // residual of |L|^2 ~ 3e4 in^2 is round-off, lengths to ~1e-12 in).
      EXPECT_EIGEN_NEAR(actuator_lengths(geometry, Pose::from_vector(pose)), row.length, 1e-9);
      // The table's lengths are rounded to 0.05 in; over levers of ~100 in that moves the pose
      // by ~1e-3 rad and ~0.1 in.
      EXPECT_EIGEN_NEAR(pose.head<3>(), row.pose.head<3>(), 2e-3);
      EXPECT_EIGEN_NEAR(pose.tail<3>(), row.pose.tail<3>(), 0.2);
    }
  }
}

TEST(PoseFromLengths, TextFormatAndFixedIterationCount) {
  const RunResult text = run_tmbs("pose -f text --lengths 160,160,160,160,160,160");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("iterations"), std::string::npos);
  EXPECT_NE(text.out.find("yes"), std::string::npos);
  const RunResult fixed =
      run_tmbs("pose -f csv --iterations 2 --lengths 136.6,137.9,157.9,162.7,186.1,180.9");
  // Two updates do not reach 1e-12, so the row is not converged and therefore not ok.
  EXPECT_EQ(fixed.status, 1) << fixed.err;
  const CsvTable table = parse_csv(fixed.out);
  EXPECT_EQ(table.number(0, "iterations"), 2.0);
  EXPECT_EQ(table.text(0, "converged"), "false");
  EXPECT_EQ(table.text(0, "status"), "no pose: did not converge after 2 iterations");
  EXPECT_TRUE(std::isnan(table.number(0, "EUx")));  // a failed row has no pose
}

TEST(PoseFromLengths, AnUnreachableRowFailsAndTheOtherRowsAreStillRight) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d roll = table_5_2()[1].pose;
  const Vector6d heave = table_5_2()[2].pose;
  const Vector6d roll_length = actuator_lengths(geometry, Pose::from_vector(roll));
  const Vector6d heave_length = actuator_lengths(geometry, Pose::from_vector(heave));
  const std::string input = "L1,L2,L3,L4,L5,L6\n" + csv_of(roll_length) +
                            "\n1000,160,160,160,160,160\n" + csv_of(heave_length) + "\n";
  const RunResult result = run_tmbs("pose -f csv --input " + write_file("unreachable.csv", input));
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("the first on line 3"), std::string::npos) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.text(1, "converged"), "false");
  EXPECT_NE(table.text(1, "status").find("no pose"), std::string::npos);
  EXPECT_TRUE(std::isnan(table.number(1, "EUx")));  // a failed row has no pose
  // L1 - L2 = 840 in breaks the triangle inequality of the joints, so the row is refused
  // before any iteration.
  EXPECT_NE(table.text(1, "status").find("L1 - L2 = 840 in exceeds"), std::string::npos);
  EXPECT_EQ(table.number(1, "iterations"), 0.0);
  // Exact lengths: the poses come back to Newton-Raphson's round-off (1e-12 steps; 1e-10 rad
  // and in allows for the conditioning of T, rcond ~ 1e-3).
  EXPECT_EIGEN_NEAR(row_pose(table, 0), roll, 1e-10);
  EXPECT_EIGEN_NEAR(row_pose(table, 2), heave, 1e-10);
  EXPECT_EQ(table.text(2, "status"), "ok");
}

TEST(PoseFromLengths, OptionsAreChecked) {
  EXPECT_EQ(run_tmbs("pose --lengths 160,160,160,160,160").status, 2);
  EXPECT_EQ(run_tmbs("pose --lengths 160,160,160,160,160,160 --tolerance 0").status, 2);
  EXPECT_EQ(run_tmbs("pose --lengths 160,160,160,160,160,160 --tolerance 1,2").status, 2);
  EXPECT_EQ(run_tmbs("pose --lengths 160,160,160,160,160,160 --max-iterations 0").status, 2);
  EXPECT_EQ(
      run_tmbs("pose --lengths 160,160,160,160,160,160 --iterations 3 --max-iterations 5").status,
      2);
  const RunResult six = run_tmbs(
      "pose -f csv --lengths 160,160,160,160,160,160 --tolerance 1e-9,1e-9,1e-9,1e-6,1e-6,1e-6 "
      "--initial-guess 0.01,0,0,0,0,1");
  EXPECT_EQ(six.status, 0) << six.err;
}

TEST(PoseFromLengths, ATrajectoryOfTenThousandRowsPipedFromLengthsComesBack) {
  // A smooth trajectory through the workspace, fixed seed for the phases.
  std::mt19937 random(20261212);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586);
  Vector6d phases;
  for (int k = 0; k < 6; ++k) {
    phases(k) = phase(random);
  }
  const Vector6d amplitude = (Vector6d() << 0.3, 0.25, 0.4, 20.0, 20.0, 25.0).finished();
  constexpr int kRows = 10000;
  std::vector<Vector6d> poses;
  poses.reserve(kRows);
  for (int n = 0; n < kRows; ++n) {
    const double t = 0.01 * n;
    Vector6d pose;
    for (int k = 0; k < 6; ++k) {
      pose(k) = amplitude(k) * std::sin((0.3 + 0.1 * k) * t + phases(k));
    }
    poses.push_back(pose);
  }
  const std::string path = write_file("trajectory.csv", pose_file(poses));
  const RunResult result = run_tmbs("lengths -f csv --input '" + path + "' | '" +
                                    std::string(TMBS_EXECUTABLE) + "' pose -f csv --input -");
  ASSERT_EQ(result.status, 0) << result.err;
  ASSERT_TRUE(result.err.empty()) << result.err;  // neither command complained
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), static_cast<std::size_t>(kRows));
  double max_angle_error = 0.0;
  double max_offset_error = 0.0;
  double max_iterations = 0.0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const Vector6d pose = row_pose(table, r);
    // The input pose passes through lengths and pose as in_EUx ... in_Z.
    Vector6d passed;
    for (int k = 0; k < 6; ++k) {
      passed(k) = table.number(r, std::string("in_") + kPoseNames[static_cast<std::size_t>(k)]);
    }
    ASSERT_EQ(passed, poses[r]);
    max_angle_error = std::max(max_angle_error, (pose - poses[r]).head<3>().cwiseAbs().maxCoeff());
    max_offset_error =
        std::max(max_offset_error, (pose - poses[r]).tail<3>().cwiseAbs().maxCoeff());
    if (r > 0) {  // the first row starts from the original guess
      max_iterations = std::max(max_iterations, table.number(r, "iterations"));
    }
  }
  RecordProperty("max_angle_error_rad", fmt::format("{:.3g}", max_angle_error));
  RecordProperty("max_offset_error_in", fmt::format("{:.3g}", max_offset_error));
  std::cout << fmt::format(
      "{} rows: max error {:.3g} rad, {:.3g} in; warm starts need at most "
      "{} iterations\n",
      kRows, max_angle_error, max_offset_error, max_iterations);
  // The lengths pass between the commands exactly; the pose is Newton-Raphson's converged
  // iterate (updates below 1e-12), so the error is round-off amplified by the conditioning of
  // T (cond ~ 1e3): 1e-10 rad and in leave a margin of 100.
  EXPECT_LE(max_angle_error, 1e-10);
  EXPECT_LE(max_offset_error, 1e-10);
  // Warm starts from the previous row (steps of 0.01 s, under 0.01 rad and 0.3 in) converge
  // quadratically in a few updates; the original guess needs about six.
  EXPECT_LE(max_iterations, 4.0);
}

}  // namespace
}  // namespace tmbs::cli::testing
