// Inputs exactly on the boundary of what is accepted: the limit on |EUy| of a simulation at
// exactly 90 deg (the Euler-rate singularity itself), a platform origin exactly in the base
// plane for tmbs hold, and the estimate of a run's report rows, which must never be below
// the rows the run writes (the table-size guard relies on it), for end times on and off the
// report grid.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "tmbs/cli/run_limits.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::cli::testing {
namespace {

TEST(InputBoundaries, AnEulerLimitOfExactlyNinetyDegreesIsRefused) {
  const Platform platform = default_platform();
  sim::SimulationOptions options;
  options.limits.max_abs_euler_y_rad = 0.5 * std::numbers::pi;
  const Result<void> refused = sim::validate(platform, options);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.message(), "the limit on |EUy| must lie strictly between 0 and 90 deg");
  options.limits.max_abs_euler_y_rad = std::nextafter(0.5 * std::numbers::pi, 0.0);
  EXPECT_TRUE(sim::validate(platform, options));
  // The command line says the same in degrees.
  const RunResult run = run_tmbs("simulate --max-euy 90 --end-time 0.1");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--max-euy must lie strictly between 0 and 90 deg (got 90)"),
            std::string::npos)
      << run.err;
}

TEST(InputBoundaries, HoldRefusesAnOriginExactlyInTheBasePlane) {
  // HGT = 125.73 in (data/tmbs.toml: 125.72999999999999): Z = -HGT puts the origin at 0.
  const RunResult on = run_tmbs("hold --pose 0,0,0,0,0,-125.72999999999999 --format csv");
  EXPECT_EQ(on.status, 1);
  EXPECT_NE(on.err.find("at or below the base plane (HGT + Z = 0 in)"), std::string::npos)
      << on.err;
  // 1 in above it the platform is held (the legs are nearly flat: large forces, but finite).
  const RunResult above = run_tmbs("hold --pose 0,0,0,0,0,-124.73 --format csv");
  EXPECT_EQ(above.status, 0) << above.err;
  const CsvTable table = parse_csv(above.out);
  ASSERT_EQ(table.rows.size(), 1U);
  for (int i = 1; i <= 6; ++i) {
    // By symmetry each actuator carries m g / 6 along its axis, whose vertical part is
    // (HGT + Z) / L: Q = m g L / (6 (HGT + Z)), m = 192, g = 386.4 (data/tmbs.toml).
    const double length = table.number(0, fmt::format("L{}", i));
    EXPECT_NEAR(table.number(0, fmt::format("Q{}", i)),
                192.0 * 386.4 * length / (6.0 * (125.73 - 124.73)), 1e-6 * 192.0 * 386.4 * length)
        << "Q" << i;
  }
}

TEST(InputBoundaries, ALengthExactlyAtEitherEndOfTheStrokeIsWithinIt) {
  Geometry geometry = tmbs_geometry();
  geometry.stroke = StrokeLimits{140.0, 185.0};
  Vector6d length = Vector6d::Constant(160.0);
  length(1) = 185.0;
  length(4) = 140.0;
  EXPECT_TRUE(within_stroke(geometry, length));
  length(1) = std::nextafter(185.0, 1e9);
  EXPECT_FALSE(within_stroke(geometry, length));
  length(1) = 185.0;
  length(4) = std::nextafter(140.0, 0.0);
  EXPECT_FALSE(within_stroke(geometry, length));
}

TEST(InputBoundaries, TheEstimatedReportRowsAreNeverFewerThanTheRowsWritten) {
  const struct {
    double end_s, interval_s;
  } runs[] = {{1.0, 0.1}, {1.0, 0.3}, {0.5, 0.5}, {0.7, 0.25}, {0.0, 0.1}, {0.05, 1.0}};
  for (const auto& r : runs) {
    const RunResult run = run_tmbs(
        fmt::format("simulate --end-time {} --interval {} --format csv", r.end_s, r.interval_s));
    ASSERT_EQ(run.status, 0) << run.err;
    const auto rows = static_cast<double>(parse_csv(run.out).rows.size());
    const double estimate = estimated_report_count(r.end_s, r.interval_s);
    EXPECT_GE(estimate, rows) << r.end_s << " s every " << r.interval_s << " s";
    EXPECT_LE(estimate, rows + 1.0) << r.end_s << " s every " << r.interval_s << " s";
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
