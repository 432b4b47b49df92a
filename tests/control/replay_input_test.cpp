// `tmbs replay`'s input: bad targets refused with the reason (exit 2), the options' ranges,
// and the response model reused only for the loop it was identified for.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

/// A 4 s heave motion at 100 Hz, faded in and out: a target replay accepts.
std::string small_target() {
  std::string csv = "T [s],EUx [rad],EUy [rad],EUz [rad],X [in],Y [in],Z [in]\n";
  for (int s = 0; s <= 400; ++s) {
    const double t = s * 0.01;
    const double fade = std::sin(std::numbers::pi * t / 4.0);
    csv += fmt::format("{},0,0,0,0,0,{}\n", t,
                       0.2 * fade * fade * std::sin(2 * std::numbers::pi * 2 * t));
  }
  return csv;
}

/// Runs replay on a target given as text; the run.
RunResult replay_text(const std::string& name, const std::string& text,
                      const std::string& options = "") {
  return run_tmbs(
      fmt::format("replay --target {} --format csv {}", write_file(name, text), options));
}

void expect_refused(const RunResult& run, const std::string& reason) {
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find(reason), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");  // nothing claimed
}

TEST(ReplayInput, BadTargetsAreRefusedWithTheReason) {
  expect_refused(replay_text("one.csv", "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0.1\n"),
                 "a target needs at least two rows (got 1)");
  expect_refused(replay_text("back.csv",
                             "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0.1\n"
                             "0.005,0,0,0,0,0,0.1\n"),
                 "row 3: T must increase (T = 0.005 after 0.01)");
  expect_refused(replay_text("missing.csv", "T,EUx,EUy,EUz,X,Y\n0,0,0,0,0,0\n0.01,0,0,0,0,0\n"),
                 "no column Z");
  expect_refused(
      replay_text("nan.csv", "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.01,0,nan,0,0,0,0.1\n"),
      "line 3, column EUy");
  expect_refused(
      replay_text("late.csv", "T,EUx,EUy,EUz,X,Y,Z\n1,0,0,0,0,0,0\n1.01,0,0,0,0,0,0.1\n"),
      "T must start at 0");
  expect_refused(replay_text("uneven.csv",
                             "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0.1\n"
                             "0.03,0,0,0,0,0,0.1\n0.04,0,0,0,0,0,0.1\n"),
                 "row 2: T = 0.01 s is not on the target's equal spacing");
  expect_refused(replay_text("still.csv", "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n"),
                 "the target never leaves neutral");
  expect_refused(run_tmbs("replay --target /nonexistent/target.csv"), "cannot open");
}

TEST(ReplayInput, TheOptionsOutOfRangeAreRefusedByName) {
  const std::string target = small_target();
  expect_refused(replay_text("t1.csv", target, "--gain 0"), "the gain must be in (0, 1] (got 0)");
  expect_refused(replay_text("t2.csv", target, "--gain-cap 0.5"),
                 "the gain cap must be at least 1");
  expect_refused(replay_text("t3.csv", target, "--tolerance -1"),
                 "the tolerance must be a positive");
  expect_refused(replay_text("t4.csv", target, "--iterations 1000"),
                 "the iterations must be 0 to 100");
  // 100 Hz samples carry at most 10 Hz of band (ten samples a cycle).
  expect_refused(replay_text("t5.csv", target, "--band 20"), "at most a tenth of the sample rate");
  expect_refused(replay_text("t6.csv", target, "--actuator hydrolic"), "hydrolic");
}

TEST(ReplayInput, AResponseModelIsReusedOnlyForItsLoop) {
  const std::string target = write_file("model-target.csv", small_target());
  const std::string model = scratch_dir() + "/model.csv";
  const RunResult first =
      run_tmbs(fmt::format("replay --target {} --response-model {} --format csv", target, model));
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("identified (3 periods of 12 s in each degree of freedom), written to " +
                           model),
            std::string::npos)
      << first.err;
  const RunResult second =
      run_tmbs(fmt::format("replay --target {} --response-model {} --format csv", target, model));
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.err.find("read from " + model), std::string::npos) << second.err;
  // The model read back is the one identified, to the last bit: the same iterations.
  EXPECT_EQ(second.out, first.out);
  // Another loop (a faster design frequency) is not that model's.
  const RunResult other = run_tmbs(fmt::format(
      "replay --target {} --response-model {} --frequency 6 --format csv", target, model));
  expect_refused(other, "was identified for another loop");
  // A file that is not a model.
  const std::string not_model = write_file("not-model.csv", "F,x\n1,2\n");
  expect_refused(run_tmbs(fmt::format("replay --target {} --response-model {}", target, not_model)),
                 "is not a response model of tmbs replay");
}

TEST(ReplayInput, ThePlotIsAPictureAndAFailedOneIsSaidAfterTheTable) {
  const std::string target = write_file("plot-target.csv", small_target());
  const std::string picture = scratch_dir() + "/replay.png";
  const RunResult drawn =
      run_tmbs(fmt::format("replay --target {} --plot {} --format csv", target, picture));
  ASSERT_EQ(drawn.status, 0) << drawn.err;
  const std::string bytes = read_file(picture);
  ASSERT_GE(bytes.size(), 8U);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const RunResult lost = run_tmbs(
      fmt::format("replay --target {} --plot /nonexistent/dir/replay.png --format csv", target));
  EXPECT_EQ(lost.status, 1) << lost.err;
  EXPECT_NE(lost.err.find("no plot written to /nonexistent/dir/replay.png"), std::string::npos)
      << lost.err;
  EXPECT_EQ(lost.out, drawn.out);  // the table is written all the same
  expect_refused(run_tmbs(fmt::format("replay --target {} --plot replay.pdf", target)), "plot");
}

TEST(ReplayInput, JsonCarriesTheNumbersOfTheCsv) {
  const std::string target = write_file("json-target.csv", small_target());
  const RunResult csv = run_tmbs(fmt::format("replay --target {} --format csv", target));
  const RunResult json = run_tmbs(fmt::format("replay --target {} --format json", target));
  ASSERT_EQ(csv.status, 0) << csv.err;
  ASSERT_EQ(json.status, 0) << json.err;
  const CsvTable table = parse_csv(csv.out);
  const nlohmann::json rows = nlohmann::json::parse(json.out);
  ASSERT_EQ(rows.size(), table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (const char* name : {"RMS_Z", "PEAK_Z", "SHARE_Z", "worst"}) {
      EXPECT_EQ(rows[r][name].get<double>(), table.number(r, name)) << name;  // bit for bit
    }
    EXPECT_EQ(rows[r]["kept"].get<bool>(), table.text(r, "kept") == "true");
    EXPECT_EQ(rows[r]["status"].get<std::string>(), table.text(r, "status"));
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
