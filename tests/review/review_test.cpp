// Regression tests of a review of tmbs as a new user and as an attacker would try it: failing
// output streams, absurd configurations, chained pipelines, malformed files. Each runs the
// built executable through the shell and checks its exit status, its messages and its rows.
// A test named DISABLED_ documents a finding whose fix has not landed yet (it fails today; run
// it with --gtest_also_run_disabled_tests).

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

struct RunResult {
  int status = -1;  // the exit status, 128 + N for signal N, -1 when it did not end normally
  std::string out;
  std::string err;
};

const std::string& scratch() {
  static const std::string dir = [] {
    char name[] = "/tmp/tmbs-review-test-XXXXXX";
    return std::string(::mkdtemp(name) != nullptr ? name : "/tmp");
  }();
  return dir;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string kTmbs = std::string("'") + TMBS_EXECUTABLE + "'";

/// Runs a shell command line in which `tmbs` names the built executable; standard output and
/// standard error go to files unless the line redirects them itself (inside the subshell).
RunResult run_shell(const std::string& line, const std::string& input = "") {
  std::string expanded;
  for (std::size_t at = 0; at < line.size();) {
    if (line.compare(at, 5, "tmbs ") == 0 &&
        (at == 0 || line[at - 1] == ' ' || line[at - 1] == '(' || line[at - 1] == '|')) {
      expanded += kTmbs + " ";
      at += 5;
    } else {
      expanded += line[at++];
    }
  }
  const std::string in = write_file("stdin.txt", input);
  const std::string out = scratch() + "/stdout.txt";
  const std::string err = scratch() + "/stderr.txt";
  const std::string command =
      "( " + expanded + " ) < '" + in + "' > '" + out + "' 2> '" + err + "'";
  const int raw = std::system(command.c_str());
  RunResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  return result;
}

/// Runs `tmbs <arguments>`.
RunResult tmbs(const std::string& arguments, const std::string& input = "") {
  return run_shell("tmbs " + arguments, input);
}

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(separator, start);
    parts.emplace_back(text.substr(start, end - start));
    if (end == std::string_view::npos) {
      return parts;
    }
    start = end + 1;
  }
}

/// CSV output without quoted fields (tmbs's numeric tables): the header and the rows.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Table parse_table(const std::string& text) {
  Table table;
  for (const std::string& line : split(text, '\n')) {
    if (line.empty()) {
      continue;
    }
    if (table.header.empty()) {
      table.header = split(line, ',');
    } else {
      table.rows.push_back(split(line, ','));
    }
  }
  return table;
}

/// The index of the column whose title (without its unit) is `name`, or -1.
int column(const Table& table, const std::string& name) {
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    const std::string& title = table.header[i];
    if (title == name || title.rfind(name + " [", 0) == 0) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool is_non_finite_text(std::string field) {
  for (char& c : field) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return field.find("inf") != std::string::npos || field.find("nan") != std::string::npos ||
         field == "null";
}

/// Every row whose status column says ok holds only finite numbers (and there is a status
/// column whenever there are rows).
void expect_ok_rows_finite(const std::string& csv, const std::string& what) {
  const Table table = parse_table(csv);
  const int status = column(table, "status");
  ASSERT_GE(status, 0) << what << ": no status column in\n" << csv;
  for (const auto& row : table.rows) {
    ASSERT_GT(row.size(), static_cast<std::size_t>(status)) << what;
    if (row[static_cast<std::size_t>(status)] != "ok") {
      continue;
    }
    for (const std::string& field : row) {
      EXPECT_FALSE(is_non_finite_text(field)) << what << ": ok row with " << field;
    }
  }
}

std::string default_config() { return read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml"); }

/// The default configuration with one line replaced (the line must exist).
std::string config_with(const std::string& old_line, const std::string& new_line) {
  std::string text = default_config();
  const std::size_t at = text.find(old_line);
  EXPECT_NE(at, std::string::npos) << old_line;
  if (at != std::string::npos) {
    text.replace(at, old_line.size(), new_line);
  }
  return text;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const char* const kNeutral = "0,0,0,0,0,0";

// ---------------------------------------------------------------------------------------------
// Crashes

// A failed write to standard error is ignored: the status is what it would have been.
TEST(ReviewCrash, DISABLED_MessageToFullStderrKeepsTheStatus) {
  EXPECT_EQ(run_shell("tmbs lengths --pose abc 2>/dev/full").status, 2);
  const int simulate_status = run_shell("tmbs simulate >/dev/null").status;
  EXPECT_EQ(run_shell("tmbs simulate 2>/dev/full >/dev/null").status, simulate_status);
  EXPECT_EQ(run_shell("tmbs pose --lengths 10,10,10,10,10,10 2>/dev/full").status, 1);
}

// With standard output and standard error closed: no abort, status 2 (the output is lost).
TEST(ReviewCrash, DISABLED_ClosedStdoutAndStderr) {
  EXPECT_EQ(run_shell(std::string("tmbs lengths --pose ") + kNeutral + " >&- 2>&-").status, 2);
  EXPECT_EQ(run_shell("tmbs hold >&- 2>&-").status, 2);
}

// A dotted key or table header too deep for the parser is refused before parsing, status 2.
TEST(ReviewCrash, DISABLED_DeepConfigurationKeyIsRefused) {
  std::string key = "a";
  for (int i = 0; i < 40000; ++i) {
    key += ".a";
  }
  for (const std::string& text :
       {key + " = 1\n", "[" + key + "]\n",
        "x = " + std::string(40000, '[') + std::string(40000, ']') + "\n"}) {
    const std::string path = write_file("deep.toml", text);
    const RunResult run = tmbs("lengths --pose 0,0,0,0,0,0 --config '" + path + "'");
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_TRUE(contains(run.err, "deep")) << run.err;
  }
}

// ---------------------------------------------------------------------------------------------
// Wrong numbers marked ok

// Every command refuses the row where the lengths overflow, as lengths does.
TEST(ReviewNumbers, DISABLED_OverflowingPoseIsAFailedRowForEveryCommand) {
  for (const std::string pose : {"0,0,0,1e155,0,0", "0,0,0,0,0,1e200", "0,0,0,0,-1e300,0"}) {
    for (const std::string& command :
         {"lengths --pose " + pose, "wrench --forces 1,1,1,1,1,1 --pose " + pose,
          "wrench --weight --forces 1,1,1,1,1,1 --pose " + pose,
          "rates --rates 1,0,0,0,0,0 --pose " + pose, "jacobian --pose " + pose}) {
      const RunResult run = tmbs(command + " -f csv");
      EXPECT_EQ(run.status, 1) << command << "\n" << run.out << run.err;
      const Table table = parse_table(run.out);
      ASSERT_EQ(table.rows.size(), 1U) << command;
      const int status = column(table, "status");
      ASSERT_GE(status, 0) << command;
      EXPECT_NE(table.rows[0][static_cast<std::size_t>(status)], "ok") << command;
      expect_ok_rows_finite(run.out, command);
    }
  }
}

// Masses and inertias outside a physical range are configuration errors naming the key.
TEST(ReviewNumbers, DISABLED_TinyMassOrInertiaIsRefused) {
  struct Case {
    std::string old_line, new_line, key;
  };
  const std::vector<Case> cases = {
      {"inertia = [59000.0, 59000.0, 118000.0]", "inertia = [59000.0, 59000.0, 1e-320]", "inertia"},
      {"inertia = [59000.0, 59000.0, 118000.0]", "inertia = [1e300, 59000.0, 118000.0]", "inertia"},
      {"mass_dynamics = 192.0", "mass_dynamics = 1e-320", "mass_dynamics"},
      {"mass_menu = 468.75", "mass_menu = 1e-310", "mass_menu"},
  };
  for (const Case& c : cases) {
    const std::string path = write_file("mass.toml", config_with(c.old_line, c.new_line));
    for (const std::string& command :
         {std::string("hold"), std::string("wrench --forces 1,1,1,1,1,1 --pose 0,0,0,0,0,0"),
          std::string("jacobian --pose 0,0,0,0,0,0")}) {
      const RunResult run = tmbs(command + " --config '" + path + "'");
      EXPECT_EQ(run.status, 2) << c.new_line << ": " << command << "\n" << run.out;
      EXPECT_TRUE(contains(run.err, c.key)) << run.err;
    }
  }
}

// An interval longer than the run still reports the end instant (or is refused).
TEST(ReviewNumbers, DISABLED_IntervalLongerThanTheRun) {
  for (const char* interval : {"5e9", "1e300", "1.5", "1.0000000001"}) {
    const RunResult run = tmbs(std::string("simulate -f csv --end-time 1 --interval ") + interval);
    if (run.status == 2) {
      EXPECT_TRUE(contains(run.err, "--interval")) << run.err;
      continue;
    }
    EXPECT_EQ(run.status, 0) << interval << ": " << run.err;
    const Table table = parse_table(run.out);
    ASSERT_EQ(table.rows.size(), 2U) << interval << ": " << run.out;
    EXPECT_EQ(table.rows[0][0], "0");
    EXPECT_EQ(table.rows[1][0], "1") << interval;
  }
}

// A unit in a CSV header is either converted exactly or refused, naming the column.
TEST(ReviewNumbers, DISABLED_UnitsInCsvHeaders) {
  const std::string path =
      write_file("units.csv", "EUx [deg],EUy,EUz,X [mm],Y,Z\n90,0,0,254,0,0\n");
  const RunResult run = tmbs("lengths -f csv --input '" + path + "'");
  if (run.status == 2) {
    EXPECT_TRUE(contains(run.err, "EUx [deg]") || contains(run.err, "X [mm]")) << run.err;
    return;
  }
  ASSERT_EQ(run.status, 0) << run.err;
  const RunResult expected = tmbs("lengths -f csv --pose 1.5707963267948966,0,0,10,0,0");
  const Table got = parse_table(run.out);
  const Table want = parse_table(expected.out);
  ASSERT_EQ(got.rows.size(), 1U);
  const int l1 = column(got, "L1");
  ASSERT_GE(l1, 0);
  // 254 mm is 10 in and 90 deg is pi/2 rad, both to round-off of one multiplication.
  EXPECT_NEAR(std::stod(got.rows[0][static_cast<std::size_t>(l1)]),
              std::stod(want.rows[0][static_cast<std::size_t>(column(want, "L1"))]), 1e-9);
  // An unknown unit is refused whatever happens to the known ones.
  const std::string odd = write_file("odd.csv", "EUx,EUy,EUz,X [furlong],Y,Z\n0,0,0,1,0,0\n");
  const RunResult refused = tmbs("lengths -f csv --input '" + odd + "'");
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, "X [furlong]")) << refused.err;
}

// A geometry whose S at neutral is nearly singular is a configuration error.
TEST(ReviewNumbers, DISABLED_NearDegenerateGeometryIsRefused) {
  const std::string path = write_file(
      "degenerate.toml",
      config_with("platform_start_angle_deg = -60.0", "platform_start_angle_deg = 29.99999999"));
  for (const std::string& command : {std::string("lengths --pose 0,0,0,0,0,0"), std::string("hold"),
                                     std::string("pose --lengths 160,160,160,160,160,160")}) {
    const RunResult run = tmbs(command + " --config '" + path + "'");
    EXPECT_EQ(run.status, 2) << command << "\n" << run.out;
    EXPECT_TRUE(contains(run.err, "condition")) << run.err;
  }
}

// ---------------------------------------------------------------------------------------------
// Lost output

// Every command checks its writes and says so, status 2, claiming no rows it did not write.
TEST(ReviewOutput, DISABLED_FullStdoutIsAnErrorForEveryCommand) {
  for (const std::string& command :
       {std::string("lengths --pose 0,0,0,0,0,0"), std::string("hold"), std::string("simulate"),
        std::string("simulate --end-time 0.1"), std::string("jacobian --pose 0,0,0,0,0,0"),
        std::string("pose --lengths 160,160,160,160,160,160")}) {
    const RunResult run = run_shell("tmbs " + command + " -f csv >/dev/full");
    const std::string name = command.substr(0, command.find(' '));
    EXPECT_EQ(run.status, 2) << command << "\n" << run.err;
    EXPECT_TRUE(contains(run.err, "tmbs " + name + ": cannot write the output")) << run.err;
    EXPECT_FALSE(contains(run.err, "written")) << run.err;
  }
}

// A broken pipe stops simulate with status 2 (SIGPIPE ignored or not, never status 0).
TEST(ReviewOutput, DISABLED_BrokenPipeIsNotSuccess) {
  const std::string status_file = scratch() + "/pipe-status.txt";
  run_shell("(trap '' PIPE; tmbs simulate -f csv --end-time 2 --interval 0.0001; echo $? > '" +
            status_file + "') | head -c 10");
  EXPECT_EQ(read_file(status_file), "2\n");
  run_shell("(trap '' PIPE; tmbs hold -f csv; echo $? > '" + status_file + "') | true");
  const std::string hold_status = read_file(status_file);
  EXPECT_TRUE(hold_status == "2\n" || hold_status == "0\n") << hold_status;
}

// A row tmbs itself failed (status not ok, inf fields) passes through the next command as a
// failed row, and the rows after it still run.
TEST(ReviewOutput, DISABLED_FailedRowsPassThroughAPipeline) {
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
TEST(ReviewOutput, DISABLED_SimulateFlushesWhileRunning) {
  const RunResult hold = tmbs("hold -f csv");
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
      "timeout -s KILL 3 tmbs simulate -f csv --integrator rk4 --step 1e-5 "
      "--interval 1 --end-time 1e5 --force --forces " +
      q + " | cat");
  EXPECT_TRUE(contains(run.out, "T [s]")) << run.err;
  EXPECT_GE(parse_table(run.out).rows.size(), 1U) << run.err;
}

// Processes appending to one file keep every line whole.
TEST(ReviewOutput, DISABLED_ConcurrentAppendsKeepLinesWhole) {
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

// ---------------------------------------------------------------------------------------------
// Hangs and unbounded work

// Runs too long or too large are refused up front (or stopped quickly), the same rule before
// and during the run; --force lifts the output-size limit.
TEST(ReviewHang, DISABLED_UnboundedRunsAreRefusedUpFront) {
  for (const std::string& options : {std::string("--rates 1e10,0,0,0,0,0"),
                                     std::string("--integrator rk4 --step 5e-8 --interval 0.5"),
                                     std::string("--interval 5e-7")}) {
    const RunResult run =
        run_shell("timeout -s KILL 8 tmbs simulate -f csv " + options + " | wc -c");
    EXPECT_NE(std::stol(run.out), 0L) << options;  // wc ran
    EXPECT_LT(std::stol(run.out), 100L * 1024 * 1024) << options;
    const RunResult direct =
        run_shell("timeout -s KILL 8 tmbs simulate -f csv " + options + " > /dev/null");
    EXPECT_EQ(direct.status, 2) << options << ": " << direct.err;
    EXPECT_FALSE(direct.err.empty()) << options;
  }
}

// ---------------------------------------------------------------------------------------------
// Messages

TEST(ReviewMessages, DISABLED_CsvByteOrderMarkIsSkipped) {
  const std::string path = write_file("bom.csv",
                                      "\xEF\xBB\xBF"
                                      "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n");
  const RunResult run = tmbs("lengths -f csv --input '" + path + "'");
  EXPECT_EQ(run.status, 0) << run.err;
}

TEST(ReviewMessages, DISABLED_MissingColumnsAreNamed) {
  const std::string path = write_file("q1.csv", "Q1\n5\n");
  const RunResult run =
      tmbs("wrench -f csv --pose 0,0,0,0,0,0 --forces 1,1,1,1,1,1 --input '" + path + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_FALSE(contains(run.err, "Q1,Q2,Q3,Q4,Q5,Q6")) << run.err;
  EXPECT_TRUE(contains(run.err, "Q1")) << run.err;
}

TEST(ReviewMessages, DISABLED_UnclosedQuoteIsNamed) {
  // The quote is never closed: the field runs on over many lines, past the record limit.
  std::string text = "EUx,EUy,EUz,X,Y,Z\n\"0,0,0,0,0,0\n";
  for (int i = 0; i < 40000; ++i) {
    text += "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  }
  const std::string path = write_file("quote.csv", text);
  const RunResult run = tmbs("lengths -f csv --input '" + path + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "quote")) << run.err;
  EXPECT_FALSE(contains(run.err, "longer")) << run.err;
}

TEST(ReviewMessages, DISABLED_UnderflowHasTheMenusWording) {
  const RunResult run = tmbs("lengths --pose 1e-400,0,0,0,0,0");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "within double precision range")) << run.err;
}

TEST(ReviewMessages, DISABLED_ControlBytesAreEscaped) {
  const RunResult run = tmbs("lengths --pose \"$(printf 'a\\033[2Jb')\"");
  EXPECT_EQ(run.status, 2);
  EXPECT_FALSE(contains(run.err, "\033")) << run.err;
  const std::string path =
      write_file("nul.csv", std::string("EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,\0x\n", 33));
  const RunResult nul = tmbs("lengths -f csv --input '" + path + "'");
  EXPECT_EQ(nul.status, 2);
  EXPECT_EQ(nul.err.find('\0'), std::string::npos) << nul.err;
}

TEST(ReviewMessages, DISABLED_OneRowIsSingular) {
  const std::string path = write_file("one.csv", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n0,0,0,x,0,0\n");
  const RunResult run = tmbs("lengths -f csv --input '" + path + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_FALSE(contains(run.err, "1 rows")) << run.err;
}

TEST(ReviewMessages, HoldAtAnOverflowingPoseHasNoNan) {
  const RunResult run = tmbs("hold --pose 0,0,0,1e100,0,0");
  EXPECT_NE(run.status, 0);
  EXPECT_FALSE(contains(run.err, "nan")) << run.err;
  EXPECT_FALSE(contains(run.out, "nan")) << run.out;
}

// ---------------------------------------------------------------------------------------------
// Inconsistencies

// No header repeats a name after chaining, and the stroke flag is within_stroke.
TEST(ReviewConsistency, DISABLED_ChainedCommandsDoNotRepeatColumnNames) {
  const std::string path = write_file("chain.csv", "EUx,EUy,EUz,X,Y,Z\n0,0,0,1,0,0\n");
  const std::string config = write_file(
      "stroke.toml", config_with("# [geometry.stroke]\n# min_length = 130.0            # [in]\n"
                                 "# max_length = 190.0            # [in]",
                                 "[geometry.stroke]\nmin_length = 130.0\nmax_length = 190.0"));
  const RunResult run = run_shell(
      "tmbs lengths -f csv --config '" + config + "' --input '" + path +
      "' | tmbs pose -f csv --input - | tmbs lengths -f csv --config '" + config + "' --input -");
  ASSERT_EQ(run.status, 0) << run.err;
  const Table table = parse_table(run.out);
  std::vector<std::string> names;
  for (const std::string& title : table.header) {
    const std::string name = title.substr(0, title.find(" ["));
    for (const std::string& seen : names) {
      EXPECT_NE(seen, name) << run.out;
    }
    names.push_back(name);
  }
  EXPECT_GE(column(table, "within_stroke"), 0) << run.out;
  EXPECT_LT(column(table, "in_stroke"), 0) << run.out;
}

TEST(ReviewConsistency, DISABLED_ColumnsOptionOnEveryCommand) {
  for (const std::string& command : {std::string("lengths --pose 0,0,0,0,0,0"), std::string("hold"),
                                     std::string("simulate --end-time 0.1")}) {
    const RunResult run = tmbs(command + " -f csv --columns L1,L2");
    ASSERT_EQ(run.status, 0) << command << ": " << run.err;
    const Table table = parse_table(run.out);
    ASSERT_FALSE(table.header.empty());
    EXPECT_EQ(table.header.size(), 2U) << command << ": " << run.out;
  }
  const RunResult bad = tmbs("lengths --pose 0,0,0,0,0,0 --columns L9");
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(contains(bad.err, "L9")) << bad.err;
}

// JSON output is valid UTF-8 whatever bytes a pass-through column held.
TEST(ReviewConsistency, DISABLED_JsonEscapesNonUtf8PassThrough) {
  const std::string path =
      write_file("latin1.csv", "EUx,EUy,EUz,X,Y,Z,label\n0,0,0,0,0,0,caf\xE9\n");
  const RunResult run = tmbs("lengths -f json --input '" + path + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(nlohmann::json::accept(run.out)) << run.out;
}

// The plot: an empty one is refused, --plot '' is refused, the table survives a bad TMPDIR.
TEST(ReviewConsistency, DISABLED_PlotEdges) {
  const std::string png = scratch() + "/plot.png";
  const RunResult empty = tmbs("simulate -f csv --end-time 0 --plot '" + png + "'");
  EXPECT_EQ(empty.status, 2) << empty.err;
  const RunResult no_name = tmbs("simulate -f csv --end-time 0.1 --plot ''");
  EXPECT_EQ(no_name.status, 2) << no_name.err;
  const RunResult bad_tmp =
      run_shell("TMPDIR=/nonexistent/dir tmbs simulate -f csv --end-time 0.1 --plot '" + png + "'");
  EXPECT_GE(parse_table(bad_tmp.out).rows.size(), 2U) << bad_tmp.err;
}

// Option values accept the menu's number syntax: r*c repeats and D exponents.
TEST(ReviewConsistency, DISABLED_OptionValuesTakeTheMenusNumberSyntax) {
  const RunResult repeated = tmbs("wrench -f csv --pose 0,0,0,0,0,0 --forces '6*1000'");
  const RunResult plain =
      tmbs("wrench -f csv --pose 0,0,0,0,0,0 --forces 1000,1000,1000,1000,1000,1000");
  EXPECT_EQ(repeated.status, 0) << repeated.err;
  EXPECT_EQ(repeated.out, plain.out);
  const RunResult d_exponent = tmbs("lengths -f csv --pose 0,0,0,1.5D0,0,0");
  const RunResult e_exponent = tmbs("lengths -f csv --pose 0,0,0,1.5E0,0,0");
  EXPECT_EQ(d_exponent.status, 0) << d_exponent.err;
  EXPECT_EQ(d_exponent.out, e_exponent.out);
}

// hold at a pose below the base is a failed row (status 1), as lengths makes it.
TEST(ReviewConsistency, DISABLED_HoldBelowTheBaseIsAFailedRow) {
  const RunResult run = tmbs("hold -f csv --pose 0,0,0,0,0,-200");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_EQ(tmbs("lengths -f csv --pose 0,0,0,0,0,-200").status != 2, true);
}

// ---------------------------------------------------------------------------------------------
// Command-line conventions

TEST(ReviewConventions, DISABLED_UnknownCommandSuggestsTheNearestOne) {
  const RunResult run = tmbs("lenghts");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "tmbs: unknown command \"lenghts\"; did you mean \"lengths\"?"))
      << run.err;
}

TEST(ReviewConventions, DISABLED_HelpCommand) {
  const RunResult run = tmbs("help lengths");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, tmbs("lengths --help").out);
  EXPECT_EQ(tmbs("help").status, 0);
}

TEST(ReviewConventions, DISABLED_ConfigTwiceIsRefused) {
  const std::string path = write_file("plain.toml", default_config());
  const RunResult run =
      tmbs("--config '" + path + "' lengths --pose 0,0,0,0,0,0 --config '" + path + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "--config")) << run.err;
}

TEST(ReviewConventions, DISABLED_EmptyOptionValuesAreRefused) {
  for (const std::string& command :
       {std::string("pose --lengths 160,160,160,160,160,160 --tolerance ''"),
        std::string("lengths --pose ''"), std::string("simulate --forces ''"),
        std::string("hold --pose ''")}) {
    const RunResult run = tmbs(command);
    EXPECT_EQ(run.status, 2) << command;
  }
}

TEST(ReviewConventions, DISABLED_EveryHelpEndsWithAnExample) {
  for (const char* command :
       {"lengths", "wrench", "rates", "jacobian", "pose", "simulate", "hold", "menu"}) {
    const RunResult run = tmbs(command + std::string(" --help"));
    EXPECT_EQ(run.status, 0);
    EXPECT_TRUE(contains(run.out, "Example")) << command;
  }
}

TEST(ReviewConventions, DISABLED_ShortOptionsOnSimulateAndHold) {
  EXPECT_EQ(tmbs("hold -f csv -p 0,0,0,0,0,1").status, 0);
  EXPECT_EQ(tmbs("simulate -f csv --end-time 0.1 -p 0,0,0,0,0,1 -q 1,1,1,1,1,1").status, 0);
  const RunResult help = tmbs("lengths --help");
  EXPECT_TRUE(contains(help.out, "text,csv,json") || contains(help.out, "{auto,text,csv,json}"))
      << help.out;
  EXPECT_TRUE(contains(tmbs("simulate --help").out, "{auto,text,csv,json}"));
}

// ---------------------------------------------------------------------------------------------
// Property: no command writes inf, nan or null in a row marked ok, over random input.

TEST(ReviewProperty, DISABLED_NoOkRowHasANonFiniteNumber) {
  std::string poses = "EUx,EUy,EUz,X,Y,Z,Q1,Q2,Q3,Q4,Q5,Q6,WX,WY,WZ,VX,VY,VZ\n";
  unsigned state = 12345U;
  const auto next = [&state] {
    state = state * 1664525U + 1013904223U;
    return state;
  };
  // Magnitudes from 1e-300 to 1e300, signs and zeros: the edges where products overflow.
  const auto value = [&next]() -> std::string {
    const unsigned r = next();
    if (r % 7U == 0U) {
      return "0";
    }
    const int exponent = static_cast<int>(next() % 601U) - 300;
    std::string text = r % 2U == 0U ? "-1.5e" : "1.5e";
    text += std::to_string(exponent);
    return text;
  };
  for (int row = 0; row < 300; ++row) {
    for (int i = 0; i < 18; ++i) {
      if (i > 0) {
        poses += ',';
      }
      poses += value();
    }
    poses += "\n";
  }
  const std::string path = write_file("random.csv", poses);
  for (const char* command : {"lengths", "wrench", "wrench --weight", "rates", "jacobian"}) {
    const RunResult run = tmbs(command + std::string(" -f csv --input '") + path + "'");
    EXPECT_NE(run.status, 2) << command << ": " << run.err;
    expect_ok_rows_finite(run.out, command);
    // JSON writes a non-finite number as null.
    const RunResult json = tmbs(command + std::string(" -f json --input '") + path + "'");
    ASSERT_TRUE(nlohmann::json::accept(json.out)) << command;
    for (const auto& row : nlohmann::json::parse(json.out)) {
      if (row.value("status", std::string()) != "ok") {
        continue;
      }
      for (const auto& [key, field] : row.items()) {
        EXPECT_FALSE(field.is_null()) << command << ": ok row with " << key << " = null";
        EXPECT_TRUE(!field.is_number() || std::isfinite(field.get<double>())) << command;
      }
    }
  }
  // The configurations at the edges of the physical range, and the commands without rows.
  for (const std::string& line :
       {std::string("mass_dynamics = 1e-300"), std::string("mass_dynamics = 1e300")}) {
    const std::string config = write_file("edge.toml", config_with("mass_dynamics = 192.0", line));
    for (const std::string& command :
         {"hold -f csv --config '" + config + "'",
          "simulate -f csv --end-time 0.05 --config '" + config + "'"}) {
      const RunResult run = tmbs(command);
      if (run.status != 2) {
        for (const std::string& field : split(run.out, ',')) {
          EXPECT_FALSE(is_non_finite_text(field)) << line << ": " << command;
        }
      }
    }
  }
}

}  // namespace
