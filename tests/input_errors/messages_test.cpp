// Messages that name the real cause: the option given twice, an option after "--", a named
// column, a line number said once, CR-only line endings, homotopy paths counted honestly, a
// platform too small for its masses.

#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

// Breaks when CLI11's "At Most 1 required but received 2" reaches the user.
TEST(Messages, AnOptionGivenTwiceMayBeGivenOnce) {
  for (const std::string command :
       {"lengths --pose 0,0,0,0,0,0 --pose 0,0,0,0,0,0", "pose --lengths 6*160 --lengths 6*161"}) {
    const RunResult run = run_tmbs(command);
    SCOPED_TRACE(command);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("may be given once (it was given 2 times)"), std::string::npos)
        << run.err;
    EXPECT_EQ(run.err.find("At Most"), std::string::npos) << run.err;
  }
}

// Breaks when an option after "--" is called unknown with itself as the suggestion
// ('unknown option "--pose"; did you mean "--pose"?').
TEST(Messages, AnOptionAfterTheDoubleDashIsSaidToBeAfterIt) {
  const RunResult run = run_tmbs("lengths -- --pose");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("comes after \"--\""), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("did you mean"), std::string::npos) << run.err;
  const RunResult typo = run_tmbs("lengths --poze 0,0,0,0,0,0");
  EXPECT_NE(typo.err.find("did you mean \"--pose\""), std::string::npos) << typo.err;
}

// Breaks when a bad number is placed by its position ("column 1") though the column has a
// name, or a reader's message gets its line twice ("line 1: line 1 is longer ...").
TEST(Messages, ABadFieldIsPlacedByItsColumnsNameAndItsLineOnce) {
  for (const std::string column : {"T", "EUx", "Z"}) {
    std::string header = "T,EUx,EUy,EUz,X,Y,Z";
    std::string row = "0,0,0,0,0,0,0";
    const std::size_t field = column == "T" ? 0 : (column == "EUx" ? 1 : 6);
    std::string bad;
    for (std::size_t k = 0; k < 7; ++k) {
      bad.append(k == 0 ? "" : ",").append(k == field ? "x" : "0");
    }
    const RunResult run =
        run_tmbs("trajectory --input -", fmt::format("{}\n{}\n{}\n", header, row, bad));
    SCOPED_TRACE(column);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("line 3, column " + column + ":"), std::string::npos) << run.err;
  }
  const std::string long_line(2 << 20, '0');
  for (const std::string command : {"trajectory --input -", "lengths --input -"}) {
    const RunResult run = run_tmbs(command, fmt::format("{}\n", long_line));
    SCOPED_TRACE(command);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("line 1 is longer"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("line 1: line 1"), std::string::npos) << run.err;
  }
  const std::string file = write_file("long_command.csv", fmt::format("{}\n", long_line));
  const RunResult servo = run_tmbs("servo --command '" + file + "'");
  EXPECT_NE(servo.err.find("line 1 is longer"), std::string::npos) << servo.err;
  EXPECT_EQ(servo.err.find("line 1: line 1"), std::string::npos) << servo.err;
}

// Breaks when a file whose lines end in CR alone is read as one line ("the header has no
// column Z").
TEST(Messages, CarriageReturnLineEndingsAreNamed) {
  const std::string text = "EUx,EUy,EUz,X,Y,Z\r0,0,0,0,0,0\r0.1,0,0,0,0,0\r";
  for (const std::string command :
       {"lengths --input -", "trajectory --input -", "pose --input -"}) {
    const RunResult run =
        run_tmbs(command, command.starts_with("traj") ? fmt::format("T,{}", text) : text);
    SCOPED_TRACE(command);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("end in CR alone"), std::string::npos) << run.err;
  }
  // CR LF endings are still read.
  const RunResult crlf =
      run_tmbs("lengths --input - --format csv", "EUx,EUy,EUz,X,Y,Z\r\n0,0,0,0,0,0\r\n");
  EXPECT_EQ(crlf.status, 0) << crlf.err;
}

// Breaks when the pose solver's missed mode is counted as a lost path ("29 of 28 homotopy
// paths could not be tracked").
TEST(Messages, LostPathsAreNeverMoreThanThePaths) {
  for (const std::string lengths : {"6*1e6", "6*1e4", "6*3e3"}) {
    const RunResult run = run_tmbs("assemblies --lengths " + lengths + " --format csv");
    SCOPED_TRACE(lengths);
    const std::size_t of = run.out.find(" of ");
    if (const std::size_t at = run.out.find("homotopy paths"); at != std::string::npos) {
      ASSERT_NE(of, std::string::npos);
      const std::size_t start = run.out.find_last_of(",\"", of);
      const long lost = std::stol(run.out.substr(start + 1, of - start - 1));
      const long paths = std::stol(run.out.substr(of + 4, at - of - 4));
      EXPECT_LE(lost, paths) << run.out;
    }
  }
}

// Breaks when a platform too small for its masses (m r^2 against the inertias) is blamed on
// the mass keys alone.
TEST(Messages, ATinyPlatformIsNamedWithItsMasses) {
  std::string text = read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
  for (const std::string key : {"base_radius", "platform_radius"}) {
    const std::size_t at = text.find("\n" + key + " =");
    ASSERT_NE(at, std::string::npos);
    text.replace(at + 1, text.find('\n', at + 1) - at - 1, key + " = 0.001");
  }
  // The pairs keep CONFIG's half angles (DELB, DELP): the joints shrink with the radii.
  const std::string config = write_file("tiny.toml", text);
  const RunResult run = run_tmbs("--config '" + config + "' lengths --pose 0,0,0,0,0,0");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("geometry.circles (platform joints)"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("r = 0.001 in"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
