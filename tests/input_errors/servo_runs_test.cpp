// tmbs servo's runs: rows that reach a pipe as the run goes, signals that leave whole rows,
// runs and sweeps refused up front beyond the bounds (reports, integration steps) with the
// cause named, runs that cannot start refused for their cause, and the commanded poses
// checked where the command goes, only there.

#include <gtest/gtest.h>

#include <string>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

/// The default platform's configuration with an [actuator] table, one key replaced.
std::string hydraulic_config(const std::string& key, const std::string& value) {
  std::string text = read_file(std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml");
  const std::size_t at = text.find("\n" + key + " =");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - 1, key + " = " + value);
  return write_file("hydraulic.toml", text);
}

// A run of minutes (a sine of 1e5 Hz) with a row at t = 0, the next at t = 1 s. Breaks when
// servo holds its rows until the end (or until its buffer fills): head would see nothing
// before the 60 s timeout stops servo, whose held rows are then lost. With rows flushed as
// they come, head has the header and the first row at once, and servo is stopped long before
// its end (killed: status 143, or SIGPIPE: 141).
TEST(ServoRuns, APipeReaderSeesTheFirstRowsBeforeTheRunEnds) {
  const std::string fifo = scratch_dir() + "/rows.fifo";
  const RunResult run = run_shell(
      "rm -f '" + fifo + "'; mkfifo '" + fifo +
      "'; timeout 60 {tmbs} servo --sine Z,0.001,1e5 --end-time 2 --interval 1 --format csv "
      "--columns T,Z > '" +
      fifo + "' & pid=$!; head -n 2 < '" + fifo +
      "'; kill $pid 2>/dev/null; wait $pid; echo \"servo $?\" >&2");
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 1U) << run.out << run.err;
  EXPECT_EQ(table.number(0, "T"), 0.0);
  EXPECT_EQ(table.number(0, "Z"), 0.0);
  EXPECT_TRUE(run.err.find("servo 143") != std::string::npos ||
              run.err.find("servo 141") != std::string::npos)
      << run.err;
}

// Breaks when a signal during a run leaves a row cut in the middle (a write of part of the
// buffer) or a claim written after it (the bandwidth, "reports written", a plot).
TEST(ServoRuns, ASignalDuringALongRunLeavesWholeRowsAndNoClaim) {
  for (const std::string signal : {"INT", "TERM"}) {
    const std::string out = scratch_dir() + "/signalled.csv";
    const RunResult run = run_shell("timeout -s " + signal +
                                    " 2 {tmbs} servo --sine Z,0.001,1e5 --end-time 100 "
                                    "--interval 0.01 --columns T,Z --format csv > '" +
                                    out + "'; echo $? >&2");
    const std::string text = read_file(out);
    ASSERT_FALSE(text.empty()) << "nothing flushed in 2 s";
    EXPECT_EQ(text.back(), '\n') << "a row cut in the middle";
    const CsvTable table = parse_csv(text);
    EXPECT_GT(table.rows.size(), 0U);
    EXPECT_EQ(run.err.find("reports written"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("bandwidth"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.substr(run.err.size() - 4), "124\n") << run.err;  // timeout's status
  }
}

// Breaks when a sweep whose points need more than a run's reports (1e7) is tried (it said
// "the closed loop is not stable at neutral"; --from 1e300 cast about 4e299 cycles to long
// long), or a run whose explicit steps exceed the cap starts.
TEST(ServoRuns, RunsBeyondTheBoundsAreRefusedUpFrontWithTheirCause) {
  for (const std::string sweep :
       {"--from 1e6 --to 1e6", "--from 1e300 --to 1e300", "--from 1 --to 3.7e5 --points 1000"}) {
    const RunResult run = run_tmbs("servo --sweep Z " + sweep);
    SCOPED_TRACE(sweep);
    EXPECT_EQ(run.status, 2);
    EXPECT_TRUE(run.out.empty());
    EXPECT_NE(run.err.find("reports"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("at most 1e+07"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("not stable"), std::string::npos) << run.err;
  }
  const RunResult steps = run_tmbs("servo --step Z,1 --end-time 1e9 --interval 1e3");
  EXPECT_EQ(steps.status, 2);
  EXPECT_NE(steps.err.find("integration steps"), std::string::npos) << steps.err;
  const RunResult valve = run_tmbs("servo --step Z,1 --actuator hydraulic --config '" +
                                   hydraulic_config("valve_bandwidth_hz", "1e9") + "'");
  EXPECT_EQ(valve.status, 2);
  EXPECT_NE(valve.err.find("integration steps"), std::string::npos) << valve.err;
  EXPECT_NE(valve.err.find("valve bandwidth"), std::string::npos) << valve.err;
  // A sweep within the bounds still runs.
  const RunResult sweep = run_tmbs("servo --sweep Z --from 1 --to 2 --points 2 --format csv");
  EXPECT_EQ(sweep.status, 0) << sweep.err;
  EXPECT_EQ(parse_csv(sweep.out).rows.size(), 2U);
}

// Breaks when a run that cannot hold the platform at neutral starts and stops at t = 0 with
// "singular matrix" or "could not find a step size" instead of the cause.
TEST(ServoRuns, ARunThatCannotStartNamesTheInputAtFault) {
  for (const std::string force : {"-1,1", "-1e5,-1e4", "0,1"}) {
    const RunResult run = run_tmbs("servo --step Z,1 --force " + force);
    SCOPED_TRACE(force);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("force limits"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("singular"), std::string::npos) << run.err;
  }
  for (const std::string pressure : {"1e-300", "1e-3"}) {
    const RunResult run = run_tmbs("servo --step Z,1 --actuator hydraulic --config '" +
                                   hydraulic_config("supply_pressure", pressure) + "'");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("supply_pressure x piston_area"), std::string::npos) << run.err;
  }
}

// Breaks when the check of the commanded poses tries poses the command never visits (the
// step to +130 was refused for -130), or misses those it does (the sine's far side, a
// command file's interpolation between its samples).
TEST(ServoRuns, OnlyTheCommandedPosesVisitedAreChecked) {
  const RunResult step = run_tmbs("servo --step Z,130 --end-time 0.01 --format csv");
  EXPECT_EQ(step.status, 0) << step.err;
  EXPECT_EQ(parse_csv(step.out).rows.size(), 3U);
  const RunResult down = run_tmbs("servo --step Z,-130 --end-time 0.01");
  EXPECT_EQ(down.status, 2);
  EXPECT_NE(down.err.find("-130"), std::string::npos) << down.err;
  // A sine of 1 Hz reaches -A at t = 0.75 s: not by 0.2 s, by 1 s.
  const RunResult early = run_tmbs("servo --sine Z,130,1 --end-time 0.2 --format csv");
  EXPECT_NE(early.status, 2) << early.err;
  const RunResult late = run_tmbs("servo --sine Z,130,1 --end-time 1");
  EXPECT_EQ(late.status, 2);
  EXPECT_NE(late.err.find("-130"), std::string::npos) << late.err;
  // Samples above the base whose cubic dips below it between 0.1 and 0.2 s.
  const std::string file = write_file("dip.csv",
                                      "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,-125\n"
                                      "0.2,0,0,0,0,0,-125\n0.3,0,0,0,0,0,0\n");
  const RunResult dip = run_tmbs("servo --command '" + file + "' --end-time 0.3");
  EXPECT_EQ(dip.status, 2);
  EXPECT_NE(dip.err.find("outside the model"), std::string::npos) << dip.err;
  EXPECT_NE(dip.err.find("at t = 0.1"), std::string::npos) << dip.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
