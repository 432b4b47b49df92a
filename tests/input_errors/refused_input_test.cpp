// Input that is refused, and exit statuses that match what was written: one validation of the
// whole configuration file by every command, trajectory's header and rows, options that do
// nothing without another, failed slices, a standard input that cannot be read.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

/// Every command that reads the configuration, with arguments that run it cheaply.
const std::vector<std::string> kEveryCommand = {"lengths --pose 0,0,0,0,0,0",
                                                "pose --lengths 6*160",
                                                "rates --pose 0,0,0,0,0,0 --rates 0,0,0,0,0,0",
                                                "jacobian --pose 0,0,0,0,0,0",
                                                "hold --pose 0,0,0,0,0,0",
                                                "wrench --pose 0,0,0,0,0,0 --forces 0,0,0,0,0,0",
                                                "assemblies --lengths 6*160",
                                                "workspace",
                                                "trajectory --input -",
                                                "simulate --end-time 0.01",
                                                "servo --step Z,1 --end-time 0.01",
                                                "draw --pose 0,0,0,0,0,0 --output /dev/null",
                                                "menu --no-pause"};

/// The report's TMBS (data/tmbs.toml) with `extra` appended, or one line replaced.
std::string config_with(const std::string& extra, const std::string& key = "",
                        const std::string& value = "") {
  std::string text = read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
  if (!key.empty()) {
    const std::size_t at = text.find("\n" + key + " =");
    EXPECT_NE(at, std::string::npos) << key;
    const std::size_t end = text.find('\n', at + 1);
    text.replace(at + 1, end - at - 1, key + " = " + value);
  }
  return write_file("config.toml", text + "\n" + extra);
}

void expect_every_command_refuses(const std::string& config, const std::string& what) {
  for (const std::string& command : kEveryCommand) {
    const RunResult run =
        run_tmbs("--config '" + config + "' " + command, "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n");
    SCOPED_TRACE(command);
    EXPECT_EQ(run.status, 2) << run.out;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_NE(run.err.find(what), std::string::npos) << run.err;
  }
}

// Breaks when the [actuator] table is checked only by servo --actuator hydraulic (an unknown
// key or a text value passed every other command).
TEST(RefusedInput, EveryCommandChecksTheWholeConfigurationFile) {
  expect_every_command_refuses(config_with("[actuator]\npiston_aera = 3.0\n"),
                               "actuator.piston_aera");
  expect_every_command_refuses(config_with("[actuator]\nleakage = \"none\"\n"), "actuator.leakage");
}

// Breaks when gravity is taken whatever it is (negative, zero, 1e300: 4e301 lb hold forces).
TEST(RefusedInput, EveryCommandChecksGravity) {
  for (const std::string gravity : {"-386.4", "0", "1e300", "1e-300"}) {
    SCOPED_TRACE(gravity);
    expect_every_command_refuses(config_with("", "gravity", gravity), "mass.gravity");
  }
  const RunResult moon = run_tmbs("--config '" + config_with("", "gravity", "63.7") +
                                  "' hold --pose 0,0,0,0,0,0 --format csv");
  EXPECT_EQ(moon.status, 0) << moon.err;
}

/// trajectory on `input`, its status and message.
RunResult trajectory(const std::string& input, const std::string& options = "") {
  return run_tmbs("trajectory --input - --format csv " + options, input);
}

const std::string kMotion =
    "0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0.1\n0.02,0,0,0,0,0,0.2\n0.03,0,0,0,0,0,0.3\n";

// Breaks when trajectory reads the first of two columns of one name (passing the second
// through), aligns rows of the wrong width, or takes a negative --smooth.
TEST(RefusedInput, TrajectoryRefusesRepeatedColumnsRaggedRowsAndANegativeWindow) {
  for (const std::string name : {"X", "T", "Z"}) {
    const RunResult run = trajectory("T,EUx,EUy,EUz,X,Y,Z," + name + "\n" + "0,0,0,0,0,0,0,1\n");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("column " + name + " appears more than once"), std::string::npos)
        << run.err;
  }
  const RunResult exact = trajectory("T,EUx,EUy,EUz,X,Y,Z,WX,WY,WZ,WX\n0,0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_NE(exact.err.find("column WX appears more than once"), std::string::npos) << exact.err;
  for (const std::string row : {"0.04,0,0,0,0,0", "0.04,0,0,0,0,0,0.4,9"}) {
    const RunResult run = trajectory("T,EUx,EUy,EUz,X,Y,Z\n" + kMotion + row + "\n");
    SCOPED_TRACE(row);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("line 6: "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("but the header has 7 columns"), std::string::npos) << run.err;
  }
  for (const std::string smooth : {"-1", "-1000"}) {
    const RunResult run = trajectory("T,EUx,EUy,EUz,X,Y,Z\n" + kMotion, "--smooth " + smooth);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("--smooth " + smooth), std::string::npos) << run.err;
  }
}

// Breaks when a summary is written of an input that stopped with an error (it printed zeros
// and nan, then exit 2), or of no rows at all.
TEST(RefusedInput, NoSummaryOfAnInputThatFailed) {
  const RunResult failed =
      trajectory("T,EUx,EUy,EUz,X,Y,Z\n" + kMotion + "0.04,0,0,0,0,0,x\n", "--summary");
  EXPECT_EQ(failed.status, 2);
  EXPECT_TRUE(failed.out.empty()) << failed.out;
  EXPECT_NE(failed.err.find("no summary written"), std::string::npos) << failed.err;
  const RunResult empty = trajectory("T,EUx,EUy,EUz,X,Y,Z\n", "--summary");
  EXPECT_EQ(empty.status, 2);  // no rows: too few for the rates
  EXPECT_TRUE(empty.out.empty()) << empty.out;
  EXPECT_NE(empty.err.find("no summary written"), std::string::npos) << empty.err;
  const RunResult whole = trajectory("T,EUx,EUy,EUz,X,Y,Z\n" + kMotion, "--summary");
  EXPECT_EQ(whole.status, 0) << whole.err;
  EXPECT_FALSE(whole.out.empty());
}

// Breaks when the options that shape the slices are ignored without --slices.
TEST(RefusedInput, SliceOptionsNeedSlices) {
  for (const std::string option : {"--levels 0", "--rays 64", "--grid 11", "--cells 8"}) {
    const RunResult run = run_tmbs("workspace --stroke 130,190 " + option);
    SCOPED_TRACE(option);
    EXPECT_EQ(run.status, 2);
    EXPECT_TRUE(run.out.empty());
    EXPECT_NE(run.err.find("give --slices too"), std::string::npos) << run.err;
  }
}

// Breaks when a slice whose centre is outside the workspace (a row of nan) leaves exit 0.
TEST(RefusedInput, AFailedSliceIsAFailedRow) {
  const RunResult run = run_tmbs(
      "workspace --stroke 130,190 --slices --levels -200,0 --rays 16 --grid 4 --cells 4 "
      "--format csv");
  EXPECT_EQ(run.status, 1) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_GE(table.rows.size(), 2U);
  EXPECT_EQ(table.text(0, "status"), "centre outside the workspace");
  EXPECT_EQ(table.text(1, "status"), "ok");
  EXPECT_NE(run.err.find("1 of 4 slices failed"), std::string::npos) << run.err;
}

// Breaks when the menu takes a standard input it cannot read (a directory: EISDIR) for the
// end of its answers, exit 0 and nothing said, where lengths says "read error".
TEST(RefusedInput, AStandardInputThatCannotBeReadIsAReadError) {
  for (const std::string command : {"menu --no-pause", "lengths --input -"}) {
    const RunResult run = run_shell("{tmbs} " + command + " < /tmp");
    SCOPED_TRACE(command);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("read error: Is a directory"), std::string::npos) << run.err;
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
