// Long and large runs through the executable: refused up front or stopped, large tables need
// their flag, progress on a terminal, and simulate's short default columns on a terminal.

#include <algorithm>
#include <chrono>

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// Hangs and unbounded work

// Runs too long or too large are refused up front (or stopped quickly), the same rule before
// and during the run; --force lifts the output-size limit.
TEST(LongRuns, UnboundedRunsAreRefusedUpFront) {
  for (const std::string& options : {std::string("--rates 1e10,0,0,0,0,0"),
                                     std::string("--integrator rk4 --step 5e-8 --interval 0.5"),
                                     std::string("--interval 5e-7")}) {
    const RunResult run =
        run_shell("timeout -s KILL 8 tmbs simulate -f csv " + options + " | wc -c");
    ASSERT_FALSE(run.out.empty()) << options;  // wc ran
    EXPECT_LT(std::stol(run.out), 100L * 1024 * 1024) << options;
    const RunResult direct =
        run_shell("timeout -s KILL 8 tmbs simulate -f csv " + options + " > /dev/null");
    EXPECT_EQ(direct.status, 2) << options << ": " << direct.err;
    EXPECT_FALSE(direct.err.empty()) << options;
  }
}

// The table a run would write is estimated before it starts (reports x columns x bytes per
// cell): beyond 100 MB it is refused, naming the flag that allows it, with nothing written;
// with the flag it runs. The estimate counts every report, so a long --end-time with a coarse
// --interval stays allowed.
TEST(LongRuns, LargeTablesNeedTheirFlag) {
  const RunResult simulate = run_tmbs("simulate -f csv --interval 5e-7");
  EXPECT_EQ(simulate.status, 2) << simulate.err;
  EXPECT_TRUE(contains(simulate.err, "needs --force")) << simulate.err;
  EXPECT_TRUE(contains(simulate.err, "10000002 rows of")) << simulate.err;  // 5 s / 5e-7 + 2
  EXPECT_TRUE(simulate.out.empty());
  const RunResult servo = run_tmbs("servo -f csv --interval 1e-6");
  EXPECT_EQ(servo.status, 2) << servo.err;
  EXPECT_TRUE(contains(servo.err, "needs --large-output")) << servo.err;  // its --force: forces
  EXPECT_TRUE(servo.out.empty());
  // Allowed: the first lines of a forced run (head closes the pipe; the run stops at once).
  const RunResult forced =
      run_shell("tmbs simulate -f csv --interval 5e-7 --force 2>/dev/null | head -n 3");
  const std::vector<std::string> lines = split(forced.out, '\n');
  ASSERT_GE(lines.size(), 3U) << forced.out;
  EXPECT_EQ(lines[0].substr(0, 6), "T [s],") << lines[0];
  // 0.4 s at the report interval 1e-4: 4,002 rows, well within the limit.
  EXPECT_EQ(run_tmbs("simulate -f csv --end-time 0.4 --interval 1e-4").status, 0);
  EXPECT_EQ(run_tmbs("simulate -f csv --end-time 1e6 --interval 1e3").status, 1);  // below base
}

// simulate on a pseudo-terminal (script(1) keeps what it showed) with rk4 steps of 2e-7 s to
// `end_time_s`: its result, what the terminal showed, and how long it took.
struct TerminalRun {
  RunResult run;
  std::string shown;
  double seconds = 0.0;
};

// A time as the progress line shows it (six significant digits; given so, it reads back so).
std::string fmt_end(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", seconds);
  return text;
}

std::string progress_arguments(double end_time_s) {
  return " simulate -f csv --integrator rk4 --step 2e-7 --interval 5 --end-time " +
         fmt_end(end_time_s);
}

TerminalRun run_on_terminal(double end_time_s) {
  const std::string on_pty =
      write_file("progress.sh", std::string("'") + TMBS_EXECUTABLE + "'" +
                                    progress_arguments(end_time_s) + " > /dev/null\n");
  const std::string typescript = scratch() + "/progress.txt";
  const auto start = std::chrono::steady_clock::now();
  TerminalRun result;
  result.run = run_shell("script -qec \"sh '" + on_pty + "'\" '" + typescript + "' > /dev/null");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.shown = read_file(typescript);
  return result;
}

// A run longer than two seconds shows its progress on a terminal's stderr, one line rewritten
// in place and erased at the end; a short run shows none, and never when stderr is not a
// terminal. The run's length is found from a short run's speed, so that the long one takes
// about 4 s whatever the build (0.6 s of simulated time in Release, 0.04 s under ASan), and
// grown until it does take over 3 s of wall time (past the 2 s threshold and the first line).
TEST(LongRuns, LongRunsShowProgressOnATerminal) {
  double end_time_s = 0.004;  // 20,000 steps: well under a second in every build
  TerminalRun run = run_on_terminal(end_time_s);
  ASSERT_EQ(run.run.status, 0) << run.run.err;
  if (run.seconds < 1.5) {
    EXPECT_FALSE(contains(run.shown, "tmbs simulate: t = ")) << run.seconds << " s: " << run.shown;
  }
  for (int attempt = 0; attempt < 6 && run.seconds < 3.0; ++attempt) {
    // Aim at 4 s; at least double, at most 2 s of simulated time (the cap of 1e7 steps).
    end_time_s = std::min(2.0, end_time_s * std::clamp(4.0 / run.seconds, 2.0, 200.0));
    run = run_on_terminal(end_time_s);
    ASSERT_EQ(run.run.status, 0) << run.run.err;
  }
  ASSERT_GE(run.seconds, 3.0) << "no run of up to " << end_time_s << " s took 3 s";
  const std::string of_end = fmt_end(end_time_s);
  EXPECT_TRUE(contains(run.shown, "tmbs simulate: t = ")) << run.seconds << " s: " << run.shown;
  EXPECT_TRUE(contains(run.shown, " s of " + of_end + " s, ")) << of_end << ": " << run.shown;
  EXPECT_TRUE(contains(run.shown, " steps, ")) << run.shown;
  EXPECT_TRUE(contains(run.shown, "\r\x1b[K")) << run.shown;  // erased at the end
  const RunResult piped = run_shell("tmbs" + progress_arguments(end_time_s) + " > /dev/null");
  EXPECT_EQ(piped.status, 0) << piped.err;
  EXPECT_TRUE(piped.err.empty()) << piped.err;
}

// Text to a terminal shows a short set of simulate's columns and says once how to see all;
// --columns all, and every pipe or file, shows every column.
TEST(SimulateAtTerminal, ShowsAShortDefault) {
  const auto on_terminal = [](const std::string& name, const std::string& arguments) {
    const std::string on_pty =
        write_file(name + ".sh", std::string("'") + TMBS_EXECUTABLE + "' simulate --end-time 0.1" +
                                     arguments + "\n");
    const std::string typescript = scratch() + "/" + name + ".txt";
    const RunResult run =
        run_shell("script -qec \"sh '" + on_pty + "'\" '" + typescript + "' > /dev/null");
    EXPECT_EQ(run.status, 0) << run.err;
    return read_file(typescript);
  };
  const auto longest_row = [](const std::string& shown) {
    std::size_t longest = 0;
    for (const std::string& line : split(shown, '\n')) {
      if (contains(line, "0.0500")) {  // the row at t = 0.05
        longest = std::max(longest, line.size());
      }
    }
    return longest;
  };
  const std::string short_default = on_terminal("columns_short", "");
  EXPECT_TRUE(contains(short_default,
                       "tmbs simulate: a terminal shows 13 of the 54 columns; "
                       "--columns all shows every one"))
      << short_default;
  EXPECT_TRUE(contains(short_default, "T [s]")) << short_default;
  EXPECT_TRUE(contains(short_default, "EUx [rad]")) << short_default;
  EXPECT_TRUE(contains(short_default, "L6 [in]")) << short_default;
  EXPECT_FALSE(contains(short_default, "QUAT0")) << short_default;
  EXPECT_GT(longest_row(short_default), 0U) << short_default;
  EXPECT_LE(longest_row(short_default), 200U) << "13 columns of 12 characters and a space, "
                                                 "with a line end";
  const std::string all = on_terminal("columns_all", " --columns all");
  EXPECT_FALSE(contains(all, "a terminal shows")) << all;
  EXPECT_TRUE(contains(all, "QUAT3")) << all;
  EXPECT_GT(longest_row(all), 600U) << "54 columns";
  // Through a pipe, text has every column and nothing on stderr.
  const RunResult piped = run_tmbs("simulate --end-time 0.1 -f text");
  EXPECT_EQ(piped.status, 0) << piped.err;
  EXPECT_TRUE(piped.err.empty()) << piped.err;
  EXPECT_TRUE(contains(piped.out, "QUAT3")) << piped.out;
}

}  // namespace
