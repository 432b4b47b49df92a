// `tmbs servo` run as a user runs it: command forms, columns, messages, exit statuses.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <numbers>

#include <gtest/gtest.h>

#include "run_tmbs.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace {

using CommandRun = tmbs::testing::RunResult;
using tmbs::testing::read_file;
using tmbs::testing::run_tmbs;

/// A path in this test process's scratch folder.
std::string temp_path(const std::string& name) { return tmbs::testing::scratch_dir() + "/" + name; }

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(text);
  while (std::getline(stream, field, separator)) {
    fields.push_back(field);
  }
  return fields;
}

/// The column index of a header name (with or without its unit), or -1.
int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name || header[i].rfind(name + " [", 0) == 0) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

TEST(ServoCli, HeaveStepWritesTheSimulateColumnsAndTheLoops) {
  const CommandRun run = run_tmbs("servo --step Z,1 --end-time 1 --interval 0.01 --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> lines = split(run.out, '\n');
  ASSERT_EQ(lines.size(), 102u);  // header and t = 0, 0.01, ..., 1
  const std::vector<std::string> header = split(lines[0], ',');
  for (const char* name : {"T", "L1", "LD6", "Z", "CMD_L1", "CMD_L6", "ERR1", "ERR6", "Q1", "Q6"}) {
    EXPECT_GE(column(header, name), 0) << name;
  }
  const std::vector<std::string> last = split(lines.back(), ',');
  // The decoupled loop settles the 1 in step within 1 s (its 2 % settling time is 0.19 s; the
  // error decays as e^(-22 t)): Z within 1e-6 in.
  EXPECT_NEAR(std::stod(last[static_cast<std::size_t>(column(header, "Z"))]), 1.0, 1e-6);
  const double l1 = std::stod(last[static_cast<std::size_t>(column(header, "L1"))]);
  const double cmd = std::stod(last[static_cast<std::size_t>(column(header, "CMD_L1"))]);
  EXPECT_NEAR(l1, cmd, 1e-6);
}

TEST(ServoCli, SineAndTrajectoryCommandsPrintTheirCommandsAndErrors) {
  const CommandRun sine =
      run_tmbs("servo --sine EUx,0.01,1 --end-time 0.5 --interval 0.05 --format csv");
  ASSERT_EQ(sine.status, 0) << sine.err;
  {
    // Every row: CMD_L are the lengths of the commanded roll 0.01 sin(2 pi t), recomputed
    // here (printed to round-trip digits: round-off of ~160 in), and ERR = CMD_L - L.
    const std::vector<std::string> lines = split(sine.out, '\n');
    ASSERT_EQ(lines.size(), 12u);
    const std::vector<std::string> header = split(lines[0], ',');
    const tmbs::Geometry geometry = tmbs::tmbs_geometry();
    for (std::size_t row = 1; row < lines.size(); ++row) {
      const std::vector<std::string> cells = split(lines[row], ',');
      const auto value = [&](const std::string& name) {
        return std::stod(cells.at(static_cast<std::size_t>(column(header, name))));
      };
      tmbs::Pose pose = tmbs::Pose::neutral();
      pose.euler.x() = 0.01 * std::sin(2.0 * std::numbers::pi * value("T"));
      const tmbs::Vector6d length = tmbs::actuator_lengths(geometry, pose);
      for (int i = 0; i < 6; ++i) {
        const std::string n = std::to_string(i + 1);
        EXPECT_NEAR(value("CMD_L" + n), length(i), 1e-12) << "row " << row;
        EXPECT_NEAR(value("ERR" + n), value("CMD_L" + n) - value("L" + n), 1e-12) << "row " << row;
      }
    }
  }
  const std::string path = temp_path("trajectory.csv");
  {
    std::ofstream file(path);
    file << "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.5,0,0,0,0,0,0.5\n1,0,0,0,0,0,0.5\n";
  }
  const CommandRun trajectory =
      run_tmbs("servo --command '" + path + "' --end-time 2 --interval 0.5 --format csv");
  std::remove(path.c_str());
  ASSERT_EQ(trajectory.status, 0) << trajectory.err;
  const std::vector<std::string> lines = split(trajectory.out, '\n');
  const std::vector<std::string> header = split(lines[0], ',');
  const std::vector<std::string> last = split(lines.back(), ',');
  // Held at the last pose from 1 s: 1 s later the loop has settled to e^-22 of its error.
  EXPECT_NEAR(std::stod(last[static_cast<std::size_t>(column(header, "Z"))]), 0.5, 1e-6);
}

TEST(ServoCli, BadInputIsNamed) {
  CommandRun run = run_tmbs("servo --step Q,1");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("degree of freedom"), std::string::npos) << run.err;
  run = run_tmbs("servo --step Z,abc");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--step"), std::string::npos) << run.err;
  run = run_tmbs("servo --actuator hydraulic --step Z,1");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("[actuator]"), std::string::npos) << run.err;
  run = run_tmbs("servo --control plain");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--control"), std::string::npos) << run.err;
  run = run_tmbs("servo --force 100,10 --step Z,1");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--force"), std::string::npos) << run.err;
  run = run_tmbs("servo --step Z,-200");  // below the base plane
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("outside the model"), std::string::npos) << run.err;
}

TEST(ServoCli, AnIntervalLongerThanTheRunStillReportsTheEnd) {
  // The report instants are simulate's (src/sim/report_instants.hpp): 0 and the end time.
  const CommandRun run = run_tmbs("servo --step Z,1 --end-time 1 --interval 5e9 --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> lines = split(run.out, '\n');
  ASSERT_EQ(lines.size(), 3u) << run.out;  // the header and two rows
  EXPECT_EQ(split(lines[1], ',').at(0), "0");
  EXPECT_EQ(split(lines[2], ',').at(0), "1");
}

TEST(ServoCli, TheConfigurationsForceLimitsSaturateAsForceDoes) {
  // A heave step that needs more than 20000 lb an actuator (the hold force alone is 15735 lb).
  const std::string config_path = temp_path("limits.toml");
  {
    std::ofstream file(config_path);
    std::string tmbs_toml = TMBS_SOURCE_DIR;
    tmbs_toml.append("/data/tmbs.toml");
    file << read_file(tmbs_toml) << "\n[limits]\nmin_force = 0.0\nmax_force = 20000.0\n";
  }
  const std::string step = "servo --step Z,1 --end-time 0.3 --interval 0.01 --format csv";
  std::ostringstream with_config_text;
  with_config_text << "--config '" << config_path << "' " << step;
  const std::string with_config = with_config_text.str();
  const std::string with_option = step + " --force 0,20000";
  const CommandRun from_config = run_tmbs(with_config);
  const CommandRun from_option = run_tmbs(with_option);
  const CommandRun unlimited = run_tmbs(step);
  std::remove(config_path.c_str());
  ASSERT_EQ(from_config.status, 0) << from_config.err;
  ASSERT_EQ(from_option.status, 0) << from_option.err;
  // The same saturation either way, bit for bit; without it the forces differ.
  EXPECT_EQ(from_config.out, from_option.out);
  EXPECT_NE(from_config.out, unlimited.out);
  const std::vector<std::string> lines = split(from_config.out, '\n');
  const std::vector<std::string> header = split(lines.at(0), ',');
  double largest = 0.0;
  for (std::size_t row = 1; row < lines.size(); ++row) {
    const std::vector<std::string> cells = split(lines[row], ',');
    for (int i = 1; i <= 6; ++i) {
      std::string name = "Q";  // (not "Q" + ...: GCC 12's false -Wrestrict)
      name += std::to_string(i);
      const int k = column(header, name);
      ASSERT_GE(k, 0);
      largest = std::max(largest, std::stod(cells.at(static_cast<std::size_t>(k))));
    }
  }
  EXPECT_LE(largest, 20000.0);
  EXPECT_EQ(largest, 20000.0);  // the step saturates (exactly at the limit: a clamp)
}

TEST(ServoCli, HydraulicExampleNeedsItsTableAndRuns) {
  const CommandRun run = run_tmbs(std::string("servo --config '") + TMBS_SOURCE_DIR +
                                  "/data/hydraulic-example.toml' --actuator hydraulic --step Z,1 "
                                  "--end-time 0.5 --interval 0.01 --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> lines = split(run.out, '\n');
  ASSERT_EQ(lines.size(), 52u);
  const std::vector<std::string> header = split(lines[0], ',');
  const std::vector<std::string> last = split(lines.back(), ',');
  // The decoupled loop with the example hydraulics: the 2 % settling time is 0.28 s.
  EXPECT_NEAR(std::stod(last[static_cast<std::size_t>(column(header, "Z"))]), 1.0, 0.05);
}

TEST(ServoCli, SweepWritesGainPhaseAndTheBandwidth) {
  const CommandRun run =
      run_tmbs("servo --sweep Z --from 4 --to 6.5 --points 5 --amplitude 0.01 --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> lines = split(run.out, '\n');
  ASSERT_EQ(lines.size(), 6u);
  const std::vector<std::string> header = split(lines[0], ',');
  for (const char* name : {"frequency", "gain", "phase", "to_EUx", "to_Y", "status"}) {
    EXPECT_GE(column(header, name), 0) << name;
  }
  EXPECT_EQ(column(header, "to_Z"), -1);
  const std::size_t at = run.err.find("-3 dB bandwidth ");
  ASSERT_NE(at, std::string::npos) << run.err;
  // The design's 5.05 Hz (zeta = 0.7, 5 Hz); log interpolation between points 13 % apart
  // where the gain curves: 2 %.
  EXPECT_NEAR(std::stod(run.err.substr(at + 16)), 5.05, 0.1) << run.err;
}

}  // namespace
