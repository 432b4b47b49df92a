// tmbs hydraulics --at and --envelope through the executable: the closed loop's gain and phase
// beside the hydraulic limits. Printed numbers against the design's transfer function where
// gravity is too weak to stiffen the loop, against tmbs servo's simulated sweep with the
// report's gravity, the envelope's -3 dB line against the sweep's bandwidth, and the refusals.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "text_scan.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr double kPi = std::numbers::pi;
const std::string kExample = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";
constexpr const char* kDofs[] = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The example with gravity 1 in/s^2 instead of 386.4: the hold forces, and the stiffness
/// they give the platform against its loops (about 3 % of Kp at 4 Hz with 386.4), 386 times
/// smaller.
std::string weak_gravity_example() {
  std::string text = read_file(kExample);
  const std::string line = "gravity = 386.40000000000003";
  const std::size_t at = text.find(line);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, line.size(), "gravity = 1.0");
  return write_file("weak-gravity.toml", text);
}

/// The design's length loop behind a lag of corner fa [Hz]: a Kp / (s^3 + a s^2 + a Kd s + a Kp).
std::complex<double> lag_design(double fn, double zeta, double fa, double f) {
  const double wn = 2 * kPi * fn;
  const double a = 2 * kPi * fa;
  const std::complex<double> s(0.0, 2 * kPi * f);
  return a * wn * wn / (s * s * s + a * s * s + a * 2 * zeta * wn * s + a * wn * wn);
}

TEST(HydraulicsLoop, AtGivesTheDesignsGainAndPhaseInEveryDegreeOfFreedom) {
  const std::string config = weak_gravity_example();
  for (const double f : {1.5, 4.0, 9.0}) {
    const RunResult run = run_tmbs(
        fmt::format("hydraulics --config '{}' --at {} --pose 0.05,-0.03,0.1,4,-2,6 --actuator lag "
                    "--actuator-bandwidth 15 --frequency 4 --damping 0.5 -f csv",
                    config, f));
    ASSERT_EQ(run.status, 0) << run.err;
    const CsvTable table = parse_csv(run.out);
    ASSERT_EQ(table.rows.size(), 1u);
    EXPECT_EQ(table.text(0, "status"), "ok");
    const std::complex<double> H = lag_design(4.0, 0.5, 15.0, f);
    // The third order's phase continues below -180 deg past its crossover.
    double phase = std::arg(H) * 180 / kPi;
    if (phase > 0) {
      phase -= 360;
    }
    for (const char* dof : kDofs) {
      // The weight's stiffness at 1 in/s^2, ~1e-4 of Kp, moves the gain by ~1e-3 dB at most
      // (by its share of Kp times the resonance's peaking); 5e-3 dB and 0.05 deg.
      EXPECT_NEAR(table.number(0, fmt::format("GAIN_{}", dof)), 20 * std::log10(std::abs(H)), 5e-3)
          << dof << " at " << f << " Hz";
      EXPECT_NEAR(table.number(0, fmt::format("PHASE_{}", dof)), phase, 0.05)
          << dof << " at " << f << " Hz";
    }
  }
}

/// The gain [dB] and phase [deg] `tmbs servo --sweep` simulates at one frequency.
std::pair<double, double> simulated(const std::string& options, const char* dof, double f) {
  const RunResult run = run_tmbs(
      fmt::format("servo {} --sweep {} --from {} --to {} --points 1 --amplitude 1e-3 -f csv",
                  options, dof, f, f));
  EXPECT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  return {table.number(0, "gain"), table.number(0, "phase")};
}

TEST(HydraulicsLoop, AtNeutralIsTheSimulatedSweepWithTheReportsGravity) {
  const std::string loop = "--control decoupled --frequency 5 --damping 0.7";
  const RunResult run =
      run_tmbs("hydraulics --config '" + kExample + "' --at 7 " + loop + " -f csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  for (const char* dof : {"EUx", "EUz", "Z"}) {
    const auto [gain, phase] = simulated(loop, dof, 7.0);
    // A 1e-3 sine simulated and fitted (tests/control/servo_response_test.cpp: the two agree
    // to 1e-4 dB and 1e-3 deg); 1e-3 dB and 0.01 deg.
    EXPECT_NEAR(table.number(0, fmt::format("GAIN_{}", dof)), gain, 1e-3) << dof;
    EXPECT_NEAR(table.number(0, fmt::format("PHASE_{}", dof)), phase, 1e-2) << dof;
  }
}

TEST(HydraulicsLoop, TextShowsTheLoopAndTheNumbersOfTheTable) {
  const std::string base = "hydraulics --config '" + kExample + "' --at 10 --frequency 8";
  const RunResult text = run_tmbs(base + " -f text");
  const RunResult csv = run_tmbs(base + " -f csv");
  ASSERT_EQ(text.status, 0) << text.err;
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_TRUE(contains(text.out,
                       "CLOSED LOOP: decoupled, ideal actuators, 8 Hz, zeta 0.7, the "
                       "weight fed forward\n"))
      << text.out;
  const CsvTable table = parse_csv(csv.out);
  std::istringstream lines(text.out);
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    for (const char* dof : kDofs) {
      if (!line.starts_with(fmt::format("{:<3}  ", dof))) {
        continue;
      }
      // The last two fields: the gain (3 decimals) and the phase (2).
      std::vector<std::string> fields;
      std::istringstream words(line);
      for (std::string word; words >> word;) {
        fields.push_back(word);
      }
      ASSERT_GE(fields.size(), 2u) << line;
      EXPECT_EQ(fields[fields.size() - 2],
                fmt::format("{:.3f}", table.number(0, fmt::format("GAIN_{}", dof))))
          << line;
      EXPECT_EQ(fields.back(), fmt::format("{:.2f}", table.number(0, fmt::format("PHASE_{}", dof))))
          << line;
      ++rows;
    }
  }
  EXPECT_EQ(rows, 6) << text.out;
  const RunResult json = run_tmbs(base + " -f json");
  EXPECT_TRUE(contains(json.out, "\"GAIN_Z\": ")) << json.out;
  EXPECT_TRUE(contains(json.out, "\"PHASE_EUx\": ")) << json.out;
}

TEST(HydraulicsLoop, EnvelopeMarksTheLoopBelowMinus3DbAtTheSweepsBandwidth) {
  const RunResult run = run_tmbs("hydraulics --config '" + kExample +
                                 "' --envelope Z --from 1 --to 20 --points 5 -f csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 5u);
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const double gain = table.number(k, "gain");
    EXPECT_EQ(table.text(k, "loop"), gain >= -3.0 ? "follows" : "limits") << k;
  }
  // "Z: the closed loop (...) follows to -3 dB up to <f> Hz, limits above"
  const std::optional<std::string> said =
      text_between(run.err, "follows to -3 dB up to ", " Hz, limits above");
  ASSERT_TRUE(said) << run.err;
  const std::optional<double> crossing = whole_number(*said);
  ASSERT_TRUE(crossing) << run.err;
  const RunResult sweep = run_tmbs("servo --sweep Z --from 1 --to 20 --points 5 -f csv");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const std::optional<std::string> bandwidth =
      text_between(sweep.err, "-3 dB bandwidth ", " Hz (refined");
  ASSERT_TRUE(bandwidth) << sweep.err;
  // The sweep refines its crossing to a 0.2 % bracket; the line prints 4 digits (0.01 %).
  EXPECT_NEAR(*crossing, *whole_number(*bandwidth), 0.003 * *crossing) << run.err << sweep.err;
  // Each row's gain, the sweep's at the same frequency (1e-3 dB, as at one frequency above).
  const CsvTable swept = parse_csv(sweep.out);
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    EXPECT_NEAR(table.number(k, "gain"), swept.number(k, "gain"), 1e-3) << k;
  }
}

TEST(HydraulicsLoop, MotionFeedforwardFollowsAndAnUnstableLoopFailsTheRow) {
  const RunResult motion =
      run_tmbs("hydraulics --config '" + kExample + "' --at 20 --feedforward motion -f csv");
  ASSERT_EQ(motion.status, 0) << motion.err;
  const CsvTable table = parse_csv(motion.out);
  for (const char* dof : kDofs) {
    // The inverse dynamics fed forward with ideal actuators: H = 1 (servo_response_test).
    EXPECT_NEAR(table.number(0, fmt::format("GAIN_{}", dof)), 0.0, 1e-6) << dof;
  }
  const RunResult unstable =
      run_tmbs("hydraulics --config '" + kExample +
               "' --at 5 --control decentralized --actuator hydraulic -f csv");
  EXPECT_EQ(unstable.status, 1) << unstable.err;
  EXPECT_TRUE(contains(unstable.out, "the closed loop is unstable at the pose (a pole at 30.69"))
      << unstable.out;
}

TEST(HydraulicsLoop, BadLoopOptionsAreRefusedByName) {
  const std::string base = "hydraulics --config '" + kExample + "' ";
  const RunResult control = run_tmbs(base + "--at 5 --control central");
  EXPECT_EQ(control.status, 2);
  EXPECT_TRUE(contains(control.err,
                       "--control must be decoupled or decentralized (got "
                       "\"central\")"))
      << control.err;
  const RunResult damping = run_tmbs(base + "--envelope Z --damping -1");
  EXPECT_EQ(damping.status, 2);
  EXPECT_TRUE(contains(damping.err, "the damping ratio must be a positive finite number"))
      << damping.err;
  const RunResult unused = run_tmbs(base + "--frequency 8");
  EXPECT_EQ(unused.status, 2);
  EXPECT_TRUE(contains(unused.err, "are the closed loop of --at and --envelope")) << unused.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
