// Output that is lost through the executable: a full stdout, a broken pipe, failed rows in a
// pipeline, simulate's flushes while it runs, concurrent appends to one file.

#include <algorithm>
#include <chrono>

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// Lost output

// Every command checks its writes and says so, status 2, claiming no rows it did not write.
TEST(LostOutput, FullStdoutIsAnErrorForEveryCommand) {
  const std::string trajectory = write_file(
      "still.csv", "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n0.02,0,0,0,0,0,0\n");
  // Every command that writes a table, one-result and batch alike.
  for (const std::string& command :
       {std::string("lengths --pose 0,0,0,0,0,0"), std::string("hold"), std::string("simulate"),
        std::string("simulate --end-time 0.1"), std::string("jacobian --pose 0,0,0,0,0,0"),
        std::string("pose --lengths 160,160,160,160,160,160"),
        std::string("wrench --pose 0,0,0,0,0,0 --forces 1,1,1,1,1,1"),
        std::string("rates --pose 0,0,0,0,0,0 --rates 0,0,0,0,0,0"),
        std::string("assemblies --lengths 160,160,160,160,160,160"),
        std::string("workspace --stroke 140,180"),
        std::string("workspace --stroke 140,180 -f text"),
        std::string("workspace --stroke 140,180 --slices --rays 16 --grid 5 --cells 4"),
        std::string("servo --step Z,0.1 --end-time 0.1"), std::string("servo --sweep Z --points 2"),
        "trajectory --input '" + trajectory + "'",
        "trajectory --summary --input '" + trajectory + "'"}) {
    const bool has_format = contains(command, " -f ");
    const RunResult run =
        run_shell("tmbs " + command + (has_format ? "" : " -f csv") + " >/dev/full");
    const std::string name = command.substr(0, command.find(' '));
    EXPECT_EQ(run.status, 2) << command << "\n" << run.err;
    EXPECT_TRUE(contains(run.err, "tmbs " + name + ": cannot write the output")) << run.err;
    EXPECT_FALSE(contains(run.err, "written")) << run.err;
  }
}

// A broken pipe stops simulate with status 2 (SIGPIPE ignored or not, never status 0).
TEST(LostOutput, BrokenPipeIsNotSuccess) {
  const std::string status_file = scratch() + "/pipe-status.txt";
  run_shell("(trap '' PIPE; tmbs simulate -f csv --end-time 2 --interval 0.0001; echo $? > '" +
            status_file + "') | head -c 10");
  EXPECT_EQ(read_file(status_file), "2\n");
  run_shell("(trap '' PIPE; tmbs hold -f csv; echo $? > '" + status_file + "') | true");
  const std::string hold_status = read_file(status_file);
  EXPECT_TRUE(hold_status == "2\n" || hold_status == "0\n") << hold_status;
}

// A batch command checks its writes as it goes: on an endless input whose output pipe is
// closed, it stops at the first failed write (status 2, SIGPIPE ignored) instead of reading
// for ever. A command that checked only at the end would be killed by the timeout (137).
TEST(LostOutput, BrokenPipeStopsABatchCommandOnAnEndlessInput) {
  const std::string status_file = scratch() + "/batch-pipe-status.txt";
  for (const std::string& command :
       {std::string("lengths"), std::string("wrench --forces 1,1,1,1,1,1"),
        std::string("rates --rates 1,0,0,0,0,0"), std::string("jacobian")}) {
    const RunResult run = run_shell(
        "{ echo EUx,EUy,EUz,X,Y,Z; yes 0.01,0,0,1,0,0; } | (trap '' PIPE; timeout -s KILL 20 "
        "tmbs " +
        command + " -f csv --input -; echo $? > '" + status_file + "') | head -c 1000");
    EXPECT_EQ(run.out.size(), 1000U) << command;
    EXPECT_EQ(read_file(status_file), "2\n") << command << ": " << run.err;
    EXPECT_TRUE(contains(run.err, "cannot write the output")) << command << ": " << run.err;
  }
}

// A row tmbs itself failed (status not ok, inf fields) passes through the next command as a
// failed row, and the rows after it still run.
TEST(LostOutput, FailedRowsPassThroughAPipeline) {
  const std::string path =
      write_file("poses.csv", "EUx,EUy,EUz,X,Y,Z\n0,0,0,1,0,0\n0,0,0,1e155,0,0\n0,0,0,2,0,0\n");
  const RunResult run =
      run_shell("tmbs lengths -f csv --input '" + path + "' | tmbs pose -f csv --input -");
  EXPECT_EQ(run.status, 1) << run.err;
  const Table table = parse_table(run.out);
  ASSERT_EQ(table.rows.size(), 3U) << run.out << run.err;
  const int status = column(table, "status");
  ASSERT_GE(status, 0);
  EXPECT_EQ(table.rows[0][static_cast<std::size_t>(status)], "ok");
  EXPECT_NE(table.rows[1][static_cast<std::size_t>(status)], "ok");
  EXPECT_EQ(table.rows[2][static_cast<std::size_t>(status)], "ok");
  expect_ok_rows_finite(run.out, "lengths | pose");
}

// simulate flushes its output at least once a second: a run killed after 3 s has written rows.
TEST(LostOutput, SimulateFlushesWhileRunning) {
  const RunResult hold = run_tmbs("hold -f csv");
  const Table forces = parse_table(hold.out);
  ASSERT_EQ(forces.rows.size(), 1U);
  std::string q;
  for (int i = 0; i < 6; ++i) {
    if (i > 0) {
      q += ',';
    }
    q += forces.rows[0][static_cast<std::size_t>(i)];
  }
  // At rest under the holding forces: the run goes on until it is killed.
  const RunResult run = run_shell(
      "timeout -s KILL 3 tmbs simulate -f csv --integrator rk4 --step 1e-6 "
      "--interval 1 --end-time 9 --forces " +
      q + " | cat");
  EXPECT_TRUE(contains(run.out, "T [s]")) << run.err;
  // The report at t = 0 has been written within the first second (and at most 9e6 steps of
  // about a microsecond each are within the step cap, so the run itself is not refused).
  EXPECT_GE(parse_table(run.out).rows.size(), 1U) << run.err;
}

// Processes appending to one file keep every line whole.
TEST(LostOutput, ConcurrentAppendsKeepLinesWhole) {
  std::string rows = "EUx,EUy,EUz,X,Y,Z\n";
  for (int i = 0; i < 6000; ++i) {
    rows += "0.01,0.02,0.03," + std::to_string(i % 10) + ",1,2\n";
  }
  const std::string in = write_file("many.csv", rows);
  const std::string out = scratch() + "/appended.csv";
  std::remove(out.c_str());
  std::string line;
  for (int i = 0; i < 8; ++i) {
    line += "tmbs lengths -f csv --input '" + in + "' >> '" + out + "' & ";
  }
  run_shell(line + "wait");
  const std::vector<std::string> lines = split(read_file(out), '\n');
  std::size_t broken = 0;
  for (const std::string& text : lines) {
    if (!text.empty() && split(text, ',').size() != 19) {
      ++broken;
    }
  }
  EXPECT_EQ(broken, 0U);
  EXPECT_EQ(lines.size(), 8U * 6001U + 1U);
}

}  // namespace
