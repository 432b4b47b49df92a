// A check answers only what it checked: `tmbs trajectory` without limits marks its rows
// unchecked (never ok), reports no share within the limits and says on stderr how to give
// them; with some limits it names those checked and those not; a row exactly on a limit is
// within it; `tmbs lengths` checks --stroke and the configuration's [limits], and a row outside
// is not ok and gives exit status 1. The limits are set from the printed values of a generated
// motion, so that "on the limit" is exact.

// GCC 12 warns falsely (-Wrestrict) in std::string's operator+ of a literal and a temporary
// when it inlines it here; the warning is off for this file (before <string> is included).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "answers_support.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr std::uint64_t kSeed = 20260101;

/// The extremes of a quantity (L, LD, LDD, Q) over every actuator and row of a table.
struct Range {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double abs_max = 0.0;
};

Range range_of(const CsvTable& table, const std::string& prefix) {
  Range range;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (int i = 1; i <= 6; ++i) {
      const double value = table.number(r, prefix + std::to_string(i));
      range.min = std::min(range.min, value);
      range.max = std::max(range.max, value);
      range.abs_max = std::max(range.abs_max, std::abs(value));
    }
  }
  return range;
}

/// The summary row of a quantity and actuator ("all", 0 for the run).
std::size_t summary_row(const CsvTable& summary, const std::string& quantity, int actuator) {
  for (std::size_t r = 0; r < summary.rows.size(); ++r) {
    if (summary.text(r, "quantity") == quantity &&
        summary.text(r, "actuator") == std::to_string(actuator)) {
      return r;
    }
  }
  ADD_FAILURE() << "no summary row " << quantity << actuator;
  return 0;
}

class TrajectoryLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    motion_ = generated_motion(40, kSeed);
    path_ = write_file("limits_motion.csv", motion_csv(motion_));
    const RunResult free = run_tmbs("trajectory -f csv -i " + path_);
    ASSERT_EQ(free.status, 0) << free.err;
    rows_ = parse_csv(free.out);
    free_err_ = free.err;
    ASSERT_EQ(rows_.rows.size(), motion_.time_s.size());
  }
  Motion motion_;
  std::string path_;
  CsvTable rows_;
  std::string free_err_;
};

TEST_F(TrajectoryLimits, WithoutLimitsEveryRowIsUncheckedAndStderrSaysHowToGiveThem) {
  for (std::size_t r = 0; r < rows_.rows.size(); ++r) {
    EXPECT_EQ(rows_.text(r, "status"), "unchecked") << "row " << r;
  }
  for (const char* word : {"no limits were given", "--stroke", "--max-speed", "--max-acceleration",
                           "--force", "[limits]"}) {
    EXPECT_NE(free_err_.find(word), std::string::npos) << word << " in: " << free_err_;
  }
  // The numbers are computed all the same: L as `tmbs lengths` gives it for the same poses.
  std::vector<std::array<double, 6>> poses = motion_.pose;
  const RunResult lengths = run_tmbs("lengths -f csv -i -", poses_csv(poses));
  ASSERT_EQ(lengths.status, 0) << lengths.err;
  const CsvTable expected = parse_csv(lengths.out);
  for (std::size_t r = 0; r < rows_.rows.size(); ++r) {
    for (int i = 1; i <= 6; ++i) {
      const std::string name = "L" + std::to_string(i);
      EXPECT_EQ(rows_.number(r, name), expected.number(r, name)) << "row " << r;
    }
  }
  // The summary: no share within limits that were never given, "none" checked; its peaks are
  // the rows' extremes.
  const RunResult summary = run_tmbs("trajectory -f csv --summary -i " + path_);
  ASSERT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.err.find("no limits were given"), std::string::npos) << summary.err;
  const CsvTable table = parse_csv(summary.out);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    EXPECT_EQ(table.text(r, "share_within"), "") << table.text(r, "quantity");
    EXPECT_EQ(table.text(r, "checked"), "none");
  }
  const std::size_t l1 = summary_row(table, "L", 1);
  double l1_max = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < rows_.rows.size(); ++r) {
    l1_max = std::max(l1_max, rows_.number(r, "L1"));
  }
  EXPECT_EQ(table.number(l1, "max"), l1_max);
}

TEST_F(TrajectoryLimits, SomeLimitsNameWhatWasCheckedAndARowOnTheLimitIsWithin) {
  const Range length = range_of(rows_, "L");
  // The stroke exactly at the extremes: every row within, ok, exit 0.
  const std::string stroke = shortest(length.min) + "," + shortest(length.max);
  const RunResult on = run_tmbs("trajectory -f csv --stroke " + stroke + " -i " + path_);
  EXPECT_EQ(on.status, 0) << on.err;
  const CsvTable on_rows = parse_csv(on.out);
  for (std::size_t r = 0; r < on_rows.rows.size(); ++r) {
    EXPECT_EQ(on_rows.text(r, "status"), "ok") << "row " << r;
  }
  EXPECT_NE(on.err.find("checked min_length, max_length; not checked (not given): max_speed, "
                        "max_acceleration, min_force, max_force"),
            std::string::npos)
      << on.err;
  const RunResult summary =
      run_tmbs("trajectory -f csv --summary --stroke " + stroke + " -i " + path_);
  const CsvTable table = parse_csv(summary.out);
  EXPECT_EQ(table.number(summary_row(table, "L", 3), "share_within"), 1.0);
  EXPECT_EQ(table.text(summary_row(table, "L", 3), "checked"), "min_length,max_length");
  EXPECT_EQ(table.text(summary_row(table, "LD", 3), "share_within"), "");
  EXPECT_EQ(table.text(summary_row(table, "LD", 3), "checked"), "none");
  EXPECT_EQ(table.text(summary_row(table, "all", 0), "checked"), "min_length,max_length");
  EXPECT_EQ(table.number(summary_row(table, "all", 0), "share_within"), 1.0);

  // One ulp below the longest length: exactly the rows that reach it are outside.
  const double below = std::nextafter(length.max, 0.0);
  const RunResult outside = run_tmbs("trajectory -f csv --stroke " + shortest(length.min) + "," +
                                     shortest(below) + " -i " + path_);
  EXPECT_EQ(outside.status, 1) << outside.err;
  const CsvTable outside_rows = parse_csv(outside.out);
  std::size_t expected_outside = 0;
  for (std::size_t r = 0; r < rows_.rows.size(); ++r) {
    std::string expected_status;
    for (int i = 1; i <= 6; ++i) {
      if (rows_.number(r, "L" + std::to_string(i)) > below) {
        expected_status += (expected_status.empty() ? "" : "; ") + std::string("L") +
                           std::to_string(i) + ">max_length";
      }
    }
    expected_outside += expected_status.empty() ? 0U : 1U;
    EXPECT_EQ(outside_rows.text(r, "status"), expected_status.empty() ? "ok" : expected_status)
        << "row " << r;
  }
  EXPECT_EQ(expected_outside, 1u);  // the longest length is reached at one sample
}

TEST_F(TrajectoryLimits, EveryLimitOnItsExtremeIsWithinAndTheConfigurationAgrees) {
  const Range length = range_of(rows_, "L");
  const Range speed = range_of(rows_, "LD");
  const Range acceleration = range_of(rows_, "LDD");
  const Range force = range_of(rows_, "Q");
  const std::string options = "--stroke " + shortest(length.min) + "," + shortest(length.max) +
                              " --max-speed " + shortest(speed.abs_max) + " --max-acceleration " +
                              shortest(acceleration.abs_max) + " --force " + shortest(force.min) +
                              "," + shortest(force.max);
  const RunResult all = run_tmbs("trajectory -f csv " + options + " -i " + path_);
  EXPECT_EQ(all.status, 0) << all.err;
  EXPECT_EQ(all.err.find("not checked"), std::string::npos) << all.err;
  const CsvTable rows = parse_csv(all.out);
  for (std::size_t r = 0; r < rows.rows.size(); ++r) {
    EXPECT_EQ(rows.text(r, "status"), "ok") << "row " << r;
    EXPECT_EQ(rows.number(r, "Q4"), rows_.number(r, "Q4"));  // the same numbers as unchecked
  }
  // The same limits from a [limits] table.
  const std::string config = tmbs_config(
      "limits_all.toml",
      fmt::format("[limits]\nmin_length = {}\nmax_length = {}\nmax_speed = {}\n"
                  "max_acceleration = {}\nmin_force = {}\nmax_force = {}\n",
                  shortest(length.min), shortest(length.max), shortest(speed.abs_max),
                  shortest(acceleration.abs_max), shortest(force.min), shortest(force.max)));
  const RunResult configured =
      run_tmbs("trajectory -f csv --summary --config " + config + " -i " + path_);
  EXPECT_EQ(configured.status, 0) << configured.err;
  const CsvTable summary = parse_csv(configured.out);
  const std::size_t run = summary_row(summary, "all", 0);
  EXPECT_EQ(summary.number(run, "share_within"), 1.0);
  EXPECT_EQ(summary.text(run, "checked"),
            "min_length,max_length,max_speed,max_acceleration,min_force,max_force");
  // A force limit one ulp inside the largest force: that row is outside, exit 1.
  const RunResult tight = run_tmbs("trajectory -f csv --summary --force " + shortest(force.min) +
                                   "," + shortest(std::nextafter(force.max, 0.0)) + " -i " + path_);
  EXPECT_EQ(tight.status, 1) << tight.err;
  const CsvTable tight_summary = parse_csv(tight.out);
  EXPECT_EQ(tight_summary.text(summary_row(tight_summary, "all", 0), "violating_rows"), "1");
}

/// `tmbs lengths` of generated poses with the limits of `arguments`.
RunResult lengths_with(const std::string& csv, const std::string& arguments) {
  return run_tmbs("lengths -f csv -i - " + arguments, csv);
}

TEST(LengthsLimits, StrokeAndConfiguredLimitsFailTheRowsOutsideWithExitStatusOne) {
  const auto poses = generated_poses(12, kSeed);
  const std::string csv = poses_csv(poses);
  const RunResult free = lengths_with(csv, "");
  ASSERT_EQ(free.status, 0) << free.err;
  const CsvTable rows = parse_csv(free.out);
  // No limit given: no within_stroke column, and ok (lengths computes; it checks no limit).
  EXPECT_EQ(std::count(rows.titles.begin(), rows.titles.end(), "within_stroke"), 0);
  const Range length = range_of(rows, "L");
  const std::string on = shortest(length.min) + "," + shortest(length.max);
  const RunResult within = lengths_with(csv, "--stroke " + on);
  EXPECT_EQ(within.status, 0) << within.err;
  const CsvTable within_rows = parse_csv(within.out);
  for (std::size_t r = 0; r < within_rows.rows.size(); ++r) {
    EXPECT_EQ(within_rows.text(r, "within_stroke"), "true");
    EXPECT_EQ(within_rows.text(r, "status"), "ok");
    EXPECT_EQ(within_rows.number(r, "L2"), rows.number(r, "L2"));
  }
  // The shortest length one ulp below the minimum allowed, from the option and from the
  // configuration's [limits] (min_length alone) or [geometry.stroke].
  const double above = std::nextafter(length.min, 1e9);
  const std::string limits =
      tmbs_config("lengths_limits.toml", "[limits]\nmin_length = " + shortest(above) + "\n");
  for (const std::string& arguments :
       {"--stroke " + shortest(above) + "," + shortest(length.max), "--config " + limits}) {
    const RunResult outside = lengths_with(csv, arguments);
    EXPECT_EQ(outside.status, 1) << arguments << ": " << outside.err;
    EXPECT_NE(outside.err.find("1 of 12 rows failed"), std::string::npos) << outside.err;
    const CsvTable outside_rows = parse_csv(outside.out);
    std::size_t failed = 0;
    for (std::size_t r = 0; r < outside_rows.rows.size(); ++r) {
      bool low = false;
      for (int i = 1; i <= 6; ++i) {
        const double value = rows.number(r, "L" + std::to_string(i));
        if (value < above) {
          low = true;
          EXPECT_NE(outside_rows.text(r, "status")
                        .find("L" + std::to_string(i) + " = " + fmt::format("{:.6g}", value) +
                              " < min_length"),
                    std::string::npos)
              << outside_rows.text(r, "status");
        }
      }
      failed += low ? 1U : 0U;
      EXPECT_EQ(outside_rows.text(r, "within_stroke"), low ? "false" : "true");
      EXPECT_EQ(outside_rows.text(r, "status") == "ok", !low);
    }
    EXPECT_EQ(failed, 1u);
  }
  // A pose from the option, far outside: its status names the lengths, exit status 1.
  const RunResult option = run_tmbs("lengths -f csv --stroke 130,190 --pose 0.5,0,0,0,0,0");
  EXPECT_EQ(option.status, 1) << option.err;
  EXPECT_NE(parse_csv(option.out).text(0, "status").find("outside the stroke"), std::string::npos);
  const RunResult bad = run_tmbs("lengths --stroke 190,130 --pose 0,0,0,0,0,0");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--stroke must be MIN,MAX"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
