// tmbs servo --sweep through the executable: where the -3 dB bandwidth is. Between two points
// it is refined to within 1 % of the closed loop's own -3 dB frequency (from its transfer
// function, computed here) whatever --points is; below the range, above it and with one
// frequency the words say so.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "text_scan.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr double kPi = std::numbers::pi;

/// The frequency [Hz] in [lo, hi] where |H(2 pi i f)| = 1/sqrt(2), by bisection (|H| falls
/// through it once there).
double minus_3_db(const std::function<std::complex<double>(std::complex<double>)>& H, double lo,
                  double hi) {
  for (int k = 0; k < 200; ++k) {
    const double mid = std::sqrt(lo * hi);
    (std::abs(H({0.0, 2 * kPi * mid})) > std::sqrt(0.5) ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

/// The decoupled law with the weight fed forward (the sweep's default) makes each length loop
/// L'' = u, u = Kp (L_cmd - L) - Kd L' through the actuator: ideal u, or a first-order lag
/// of corner a: Kp = wn^2, Kd = 2 zeta wn (servo_gains).
double design_bandwidth(bool lag, double f_n, double zeta, double f_a) {
  const double wn = 2 * kPi * f_n;
  const double kp = wn * wn;
  const double kd = 2 * zeta * wn;
  const double a = 2 * kPi * f_a;
  return minus_3_db(
      [=](std::complex<double> s) {
        return lag ? a * kp / (s * s * s + a * s * s + a * kd * s + a * kp)
                   : kp / (s * s + kd * s + kp);
      },
      0.01, 100.0);
}

/// The bandwidth tmbs prints on stderr, or NaN.
double printed_bandwidth(const std::string& err) {
  // "-3 dB bandwidth <number> Hz (refined between"
  for (const std::string& field : all_between(err, "-3 dB bandwidth ", " Hz (refined between")) {
    if (const std::optional<double> value = whole_number(field)) {
      return *value;
    }
  }
  return std::nan("");
}

TEST(SweepBandwidth, IsRefinedToOnePercentOfTheLoopsOwnForAnyNumberOfPoints) {
  struct Case {
    const char* actuator;
    int points;
  };
  for (const Case c : {Case{"ideal", 2}, Case{"ideal", 3}, Case{"ideal", 9}, Case{"ideal", 50},
                       Case{"lag", 2}, Case{"lag", 9}}) {
    const bool lag = std::string(c.actuator) == "lag";
    const double expected = design_bandwidth(lag, 5.0, 0.7, 20.0);
    const RunResult result =
        run_tmbs(fmt::format("servo --sweep Z --actuator {} --points {} --from 0.5 --to 50 -f csv",
                             c.actuator, c.points));
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(parse_csv(result.out).rows.size(), static_cast<std::size_t>(c.points));
    const double bandwidth = printed_bandwidth(result.err);
    // 1 %: what the sweep promises (its bracket is 0.2 %; the simulated loop is the linear
    // design to about 1e-3 of the gain, tests/control/servo_sim_test.cpp).
    EXPECT_NEAR(bandwidth, expected, 0.01 * expected)
        << c.actuator << " --points " << c.points << ": " << result.err;
  }
}

TEST(SweepBandwidth, SaysWhenTheBandwidthIsBelowOrAboveTheRangeOrNotBracketed) {
  // wn = 1 Hz: -3 dB near 1 Hz, below a sweep from 3 Hz; the gain there is the design's.
  const RunResult below = run_tmbs("servo --sweep Z --frequency 1 --from 3 --to 5 --points 2");
  EXPECT_EQ(below.status, 0) << below.err;
  const double wn = 2 * kPi;
  const std::complex<double> s3(0.0, 2 * kPi * 3);
  const double gain_3 = 20 * std::log10(std::abs(wn * wn / (s3 * s3 + 1.4 * wn * s3 + wn * wn)));
  // "the -3 dB bandwidth is below the sweep: -<gain> dB at 3 Hz already (sweep from a lower
  // --from)"
  const std::optional<std::string> said =
      text_between(below.err, "the -3 dB bandwidth is below the sweep: ",
                   " dB at 3 Hz already (sweep from a lower --from)");
  ASSERT_TRUE(said) << below.err;
  const std::optional<double> printed_gain = whole_number(*said);
  ASSERT_TRUE(printed_gain && said->starts_with('-')) << below.err;
  // The printed gain, the simulated loop's: the design's to 0.5 dB (the platform's own
  // stiffness counts more against a soft 1 Hz loop than against the 5 Hz one).
  EXPECT_NEAR(*printed_gain, gain_3, 0.5) << below.err;
  // The example hydraulics in roll: about 0.24 Hz, below the default sweep from 0.5 Hz.
  const RunResult roll =
      run_tmbs("servo --config " + std::string(TMBS_SOURCE_DIR) +
               "/data/hydraulic-example.toml --actuator hydraulic --sweep EUx --points 3 -f csv");
  EXPECT_EQ(roll.status, 0) << roll.err;
  EXPECT_NE(roll.err.find("the -3 dB bandwidth is below the sweep: "), std::string::npos)
      << roll.err;
  EXPECT_NE(roll.err.find(" at 0.5 Hz already"), std::string::npos) << roll.err;
  // wn = 5 Hz: about 0 dB up to 1 Hz.
  const RunResult above = run_tmbs("servo --sweep Z --from 0.5 --to 1 --points 3");
  EXPECT_EQ(above.status, 0) << above.err;
  EXPECT_NE(above.err.find("the -3 dB bandwidth is above the sweep: "), std::string::npos)
      << above.err;
  EXPECT_NE(above.err.find(" at 1 Hz at the last frequency (sweep to a higher --to)"),
            std::string::npos)
      << above.err;
  const RunResult one = run_tmbs("servo --sweep Z --from 2 --to 2 --points 1");
  EXPECT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.err.find("too few points to bracket the -3 dB bandwidth: one frequency, "),
            std::string::npos)
      << one.err;
  for (const RunResult* r : {&below, &roll, &above, &one}) {
    EXPECT_TRUE(std::isnan(printed_bandwidth(r->err))) << r->err;
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
