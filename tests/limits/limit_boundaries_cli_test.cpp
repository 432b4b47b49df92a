// The limits' boundaries as a user meets them: a limit set exactly to a value `tmbs
// trajectory` or `tmbs lengths` printed (shortest round-trip digits: the same double) is met,
// not crossed, and the next double inside it is crossed, on that row and actuator alone.
// Independent of tests/limits/limits_test (which calls check_limits on made-up vectors).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "tmbs/io/csv_reader.hpp"

namespace tmbs::cli::testing {
namespace {

/// Samples of a motion that moves every actuator: rates and accelerations from the columns.
std::string motion_csv() {
  std::string csv = "T,EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.05 * k;
    fmt::format_to(std::back_inserter(csv), "{},{},{},{},{},{},{}\n", t, 0.05 * std::sin(1.3 * t),
                   0.04 * std::sin(2.1 * t + 1.0), 0.06 * std::sin(0.9 * t - 0.4),
                   8.0 * std::sin(1.7 * t + 2.0), 6.0 * std::sin(2.6 * t - 1.2),
                   10.0 * std::sin(3.1 * t + 0.7));
  }
  return csv;
}

/// Where a column set (L, LD, LDD or Q) takes its extreme over the rows: the row, actuator and
/// the value (signed; `of_magnitude` compares |value|).
struct Extreme {
  std::size_t row = 0;
  int actuator = 0;
  double value = 0.0;
};

Extreme extreme(const CsvTable& table, const std::string& prefix, bool largest, bool of_magnitude) {
  Extreme best;
  bool first = true;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    for (int i = 0; i < 6; ++i) {
      const double value = table.number(row, prefix + std::to_string(i + 1));
      const double key = of_magnitude ? std::abs(value) : value;
      const double best_key = of_magnitude ? std::abs(best.value) : best.value;
      if (first || (largest ? key > best_key : key < best_key)) {
        best = {row, i, value};
        first = false;
      }
    }
  }
  return best;
}

struct Boundary {
  const char* prefix;  // the columns
  bool largest;        // a maximum (else a minimum)
  bool of_magnitude;   // the limit bounds |value|
  const char* flag;    // the status text of a crossing, after the column name
};

/// The options that set one limit to `value` (the others far away).
std::string limit_options(const Boundary& b, double value) {
  const std::string v = fmt::format("{}", value);  // shortest round-trip digits
  const std::string prefix = b.prefix;
  if (prefix == "L") {
    return b.largest ? "--stroke=1," + v : "--stroke=" + v + ",1000";
  }
  if (prefix == "LD") {
    return "--max-speed=" + v;
  }
  if (prefix == "LDD") {
    return "--max-acceleration=" + v;
  }
  return b.largest ? "--force=-1e6," + v : "--force=" + v + ",1e6";
}

TEST(LimitBoundaries, ATrajectorysExtremeValueMeetsALimitSetToItAndCrossesTheNextDoubleIn) {
  const std::string path = write_file("boundary_motion.csv", motion_csv());
  const RunResult free = run_tmbs("trajectory --format csv --input " + path);
  ASSERT_EQ(free.status, 0) << free.err;
  const CsvTable table = parse_csv(free.out);
  ASSERT_EQ(table.rows.size(), 41U);
  const Boundary boundaries[] = {
      {"L", true, false, ">max_length"}, {"L", false, false, "<min_length"},
      {"LD", true, true, ">max_speed"},  {"LDD", true, true, ">max_acceleration"},
      {"Q", true, false, ">max_force"},  {"Q", false, false, "<min_force"},
  };
  for (const Boundary& b : boundaries) {
    const Extreme e = extreme(table, b.prefix, b.largest, b.of_magnitude);
    const double at = b.of_magnitude ? std::abs(e.value) : e.value;
    ASSERT_TRUE(std::isfinite(at) && at != 0.0) << b.prefix;
    // On the limit: every row ok, status 0.
    const RunResult on =
        run_tmbs("trajectory --format csv --input " + path + " " + limit_options(b, at));
    EXPECT_EQ(on.status, 0) << b.flag << " at " << at << ": " << on.err;
    const CsvTable on_table = parse_csv(on.out);
    ASSERT_EQ(on_table.rows.size(), table.rows.size());
    for (std::size_t row = 0; row < on_table.rows.size(); ++row) {
      EXPECT_EQ(on_table.text(row, "status"), "ok") << b.flag << " row " << row;
    }
    // One double inside: the extreme's row crosses it, on its actuator (and no other row
    // crosses it unless it printed the same value).
    const double inside = std::nextafter(at, b.largest ? -std::numeric_limits<double>::infinity()
                                                       : std::numeric_limits<double>::infinity());
    const RunResult in =
        run_tmbs("trajectory --format csv --input " + path + " " + limit_options(b, inside));
    EXPECT_EQ(in.status, 1) << b.flag;
    const CsvTable in_table = parse_csv(in.out);
    ASSERT_EQ(in_table.rows.size(), table.rows.size());
    const std::string expected = std::string(b.prefix) + std::to_string(e.actuator + 1) + b.flag;
    EXPECT_EQ(in_table.text(e.row, "status"), expected) << "row " << e.row;
  }
}

TEST(LimitBoundaries, ALengthOnTheStrokesEndIsWithinTheStroke) {
  // tmbs lengths at a pose, then the configured stroke set exactly to the largest and the
  // smallest length printed: within; one double inside: not within.
  const RunResult free = run_tmbs("lengths --format csv --pose 0.05,-0.03,0.1,3,-2,5");
  ASSERT_EQ(free.status, 0) << free.err;
  const CsvTable table = parse_csv(free.out);
  ASSERT_EQ(table.rows.size(), 1U);
  const double longest = extreme(table, "L", true, false).value;
  const double shortest = extreme(table, "L", false, false).value;
  ASSERT_LT(shortest, longest);
  const std::string base =
      read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml") + "\n[geometry.stroke]\n";
  const auto within = [&](double min_length, double max_length) {
    const std::string config = write_file(
        "stroke.toml",
        base + fmt::format("min_length = {}\nmax_length = {}\n", min_length, max_length));
    const RunResult run =
        run_tmbs("lengths --config " + config + " --format csv --pose 0.05,-0.03,0.1,3,-2,5");
    const CsvTable t = parse_csv(run.out);
    EXPECT_EQ(t.rows.size(), 1U) << run.err;
    return t.rows.empty() ? std::string() : t.text(0, "within_stroke");
  };
  EXPECT_EQ(within(shortest, longest), "true");
  EXPECT_EQ(within(shortest, std::nextafter(longest, 0.0)), "false");
  EXPECT_EQ(within(std::nextafter(shortest, 1e9), longest), "false");
}

}  // namespace
}  // namespace tmbs::cli::testing
