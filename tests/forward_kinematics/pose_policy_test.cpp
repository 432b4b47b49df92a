// tmbs pose through the executable: the row policy (warm only where proven, otherwise cold),
// certificates, canonical angles, refused lengths and honest convergence.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

TEST(PosePolicy, TheTwoRowExampleGivesTheInputPoseOnBothRows) {
  const std::string poses =
      "EUx,EUy,EUz,X,Y,Z\n"
      "0.480359,-0.102576,-0.683139,7.767,16.711,-13.813\n"
      "-0.412856,-0.167414,0.742522,15.482,-22.92,-15.217\n";
  const RunResult result = run_shell("{tmbs} lengths --input " + write_file("two.csv", poses) +
                                     " | {tmbs} pose -f csv --input -");
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 2U);
  EXPECT_EQ(table.text(0, "start"), "cold");
  // The second row's lengths differ from the first's by more than any warm start could be
  // proven across: solved from the initial guess without one, its branch against the first.
  EXPECT_EQ(table.text(1, "start"), "cold");
  EXPECT_EQ(table.text(1, "branch"), "unproven");
  for (std::size_t row = 0; row < 2; ++row) {
    for (const char* name : {"EUx", "EUy", "EUz", "X", "Y", "Z"}) {
      // Converged to 1e-12 steps from the lengths of the input pose (printed to 17 digits).
      EXPECT_NEAR(table.number(row, name), table.number(row, std::string("in_") + name), 1e-9)
          << "row " << row << " " << name;
    }
    EXPECT_EQ(table.text(row, "certified"), "true");
    EXPECT_GT(table.number(row, "unique_within"), 0.0);
    EXPECT_LT(table.number(row, "error_bound"), table.number(row, "unique_within"));
    EXPECT_EQ(table.text(row, "converged"), "true");
  }
}

TEST(PosePolicy, WarmAndColdGiveTheSamePoseOnRandomRowsAndAnglesAreCanonical) {
  std::mt19937_64 generator(20261213);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::string poses = "EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k < 2000; ++k) {
    poses += fmt::format("{},{},{},{},{},{}\n", 0.5 * unit(generator), 0.5 * unit(generator),
                         0.8 * unit(generator), 30 * unit(generator), 30 * unit(generator),
                         30 * unit(generator));
  }
  const std::string file = write_file("random.csv", poses);
  const RunResult warm =
      run_shell("{tmbs} lengths --input " + file + " | {tmbs} pose -f csv --input -");
  const RunResult cold =
      run_shell("{tmbs} lengths --input " + file + " | {tmbs} pose -f csv --cold --input -");
  ASSERT_EQ(warm.status, 0) << warm.err;
  ASSERT_EQ(cold.status, 0) << cold.err;
  const CsvTable w = parse_csv(warm.out);
  const CsvTable c = parse_csv(cold.out);
  ASSERT_EQ(w.rows.size(), 2000U);
  ASSERT_EQ(c.rows.size(), 2000U);
  for (std::size_t row = 0; row < w.rows.size(); ++row) {
    for (const char* name : {"EUx", "EUy", "EUz", "X", "Y", "Z"}) {
      EXPECT_NEAR(w.number(row, name), c.number(row, name), 1e-9) << "row " << row;  // as above
      EXPECT_NEAR(c.number(row, name), c.number(row, std::string("in_") + name), 1e-9);
    }
    const double x = w.number(row, "EUx");
    const double y = w.number(row, "EUy");
    const double z = w.number(row, "EUz");
    EXPECT_TRUE(x > -std::numbers::pi && x <= std::numbers::pi);
    EXPECT_TRUE(z > -std::numbers::pi && z <= std::numbers::pi);
    EXPECT_TRUE(std::abs(y) <= std::numbers::pi / 2);
    EXPECT_EQ(c.text(row, "start"), "cold");
    EXPECT_EQ(w.text(row, "certified"), "true");
  }
}

TEST(PosePolicy, ATrajectoryRunsWarm) {
  std::string poses = "EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k < 500; ++k) {
    const double t = k * 1e-3;
    poses += fmt::format("{},{},{},{},{},{}\n", 0.3 * std::sin(t), 0.1 * t, -0.2 * std::sin(2 * t),
                         10 * t, -5 * t, 3 * std::sin(t));
  }
  const RunResult result = run_shell("{tmbs} lengths --input " + write_file("path.csv", poses) +
                                     " | {tmbs} pose -f csv --input -");
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 500U);
  EXPECT_EQ(table.text(0, "start"), "cold");
  for (std::size_t row = 1; row < table.rows.size(); ++row) {
    EXPECT_EQ(table.text(row, "start"), "warm") << "row " << row;
  }
  // Each row's pose is the pose its lengths came from: the lengths are printed to round-trip
  // digits and the solve converges to 1e-12 in w, so the poses agree to 1e-9 (rad, in).
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    const double t = static_cast<double>(row) * 1e-3;
    const double expected[6] = {0.3 * std::sin(t), 0.1 * t, -0.2 * std::sin(2 * t), 10 * t, -5 * t,
                                3 * std::sin(t)};
    const char* names[6] = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(table.number(row, names[k]), expected[k], 1e-9)
          << "row " << row << " " << names[k];
    }
  }
}

TEST(PosePolicy, BadLengthsAreRefusedWithAMessage) {
  const struct {
    const char* lengths;
    const char* message;
  } cases[] = {
      {"-160.0033,160.0033,160.0033,160.0033,160.0033,160.0033", "L1 = -160.0033 is not positive"},
      {"160.0033,0,160.0033,160.0033,160.0033,160.0033", "L2 = 0 is not positive"},
      {"160,160,160,160,160,400", "the distance its joints allow"},
  };
  for (const auto& c : cases) {
    const RunResult result = run_tmbs(std::string("pose -f csv --lengths ") + c.lengths);
    EXPECT_EQ(result.status, 1) << c.lengths;
    EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
    const CsvTable table = parse_csv(result.out);
    ASSERT_EQ(table.rows.size(), 1U);
    EXPECT_TRUE(std::isnan(table.number(0, "EUx")));
    EXPECT_EQ(table.text(0, "converged"), "false");
  }
}

TEST(PosePolicy, IterationModesAreHonest) {
  // Unreachable lengths: never ok, whatever the count.
  const RunResult stuck = run_tmbs("pose -f csv --iterations 50 --lengths 100,300,100,300,100,300");
  EXPECT_EQ(stuck.status, 1);
  EXPECT_EQ(parse_csv(stuck.out).text(0, "converged"), "false");
  // No update: not converged.
  const std::string table52 = "136.6,137.9,157.9,162.7,186.1,180.9";
  const RunResult none = run_tmbs("pose -f csv --iterations 0 --lengths " + table52);
  EXPECT_EQ(none.status, 1);
  EXPECT_EQ(parse_csv(none.out).text(0, "converged"), "false");
  // Enough updates: converged and ok, as in the tolerance mode.
  const RunResult enough = run_tmbs("pose -f csv --iterations 20 --lengths " + table52);
  EXPECT_EQ(enough.status, 0) << enough.err;
  EXPECT_EQ(parse_csv(enough.out).text(0, "converged"), "true");
  const RunResult tolerance = run_tmbs("pose -f csv --lengths " + table52);
  EXPECT_EQ(tolerance.status, 0);
  EXPECT_EQ(parse_csv(tolerance.out).text(0, "converged"), "true");
  EXPECT_EQ(parse_csv(tolerance.out).text(0, "certified"), "true");
}

}  // namespace
}  // namespace tmbs::cli::testing
