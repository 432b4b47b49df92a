// Implausible input through the executable is refused or marked failed, never a crash or a
// wrong number marked ok: deep configuration keys, overflowing poses, tiny masses and
// inertias, an interval longer than the run, units in CSV headers, a near-degenerate geometry.

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// A configuration the parser cannot hold

// A dotted key or table header too deep for the parser is refused before parsing, status 2.
TEST(ImplausibleInput, DeepConfigurationKeyIsRefused) {
  std::string key = "a";
  for (int i = 0; i < 40000; ++i) {
    key += ".a";
  }
  for (const std::string& text :
       {key + " = 1\n", "[" + key + "]\n",
        "x = " + std::string(40000, '[') + std::string(40000, ']') + "\n"}) {
    const std::string path = write_file("deep.toml", text);
    const RunResult run = run_tmbs("lengths --pose 0,0,0,0,0,0 --config '" + path + "'");
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_TRUE(contains(run.err, "deep") || contains(run.err, "depth")) << run.err;
  }
}

// ---------------------------------------------------------------------------------------------
// Wrong numbers marked ok

// Every command refuses the row where the lengths overflow, as lengths does.
TEST(ImplausibleInput, OverflowingPoseIsAFailedRowForEveryCommand) {
  for (const std::string pose : {"0,0,0,1e155,0,0", "0,0,0,0,0,1e200", "0,0,0,0,-1e300,0"}) {
    for (const std::string& command :
         {"lengths --pose " + pose, "wrench --forces 1,1,1,1,1,1 --pose " + pose,
          "wrench --weight --forces 1,1,1,1,1,1 --pose " + pose,
          "rates --rates 1,0,0,0,0,0 --pose " + pose, "jacobian --pose " + pose}) {
      const RunResult run = run_tmbs(command + " -f csv");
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
TEST(ImplausibleInput, TinyMassOrInertiaIsRefused) {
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
      const RunResult run = run_tmbs(command + " --config '" + path + "'");
      EXPECT_EQ(run.status, 2) << c.new_line << ": " << command << "\n" << run.out;
      EXPECT_TRUE(contains(run.err, c.key)) << run.err;
    }
  }
}

// An interval longer than the run still reports the end instant (or is refused).
TEST(ImplausibleInput, IntervalLongerThanTheRun) {
  for (const char* interval : {"5e9", "1e300", "1.5", "1.0000000001"}) {
    const RunResult run =
        run_tmbs(std::string("simulate -f csv --end-time 1 --interval ") + interval);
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
TEST(ImplausibleInput, UnitsInCsvHeaders) {
  const std::string path =
      write_file("units.csv", "EUx [deg],EUy,EUz,X [mm],Y,Z\n90,0,0,254,0,0\n");
  const RunResult run = run_tmbs("lengths -f csv --input '" + path + "'");
  if (run.status == 2) {
    EXPECT_TRUE(contains(run.err, "EUx [deg]") || contains(run.err, "X [mm]")) << run.err;
    return;
  }
  ASSERT_EQ(run.status, 0) << run.err;
  const RunResult expected = run_tmbs("lengths -f csv --pose 1.5707963267948966,0,0,10,0,0");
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
  const RunResult refused = run_tmbs("lengths -f csv --input '" + odd + "'");
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, "X [furlong]")) << refused.err;
}

// A geometry whose S at neutral is nearly singular is a configuration error.
TEST(ImplausibleInput, NearDegenerateGeometryIsRefused) {
  const std::string path = write_file(
      "degenerate.toml",
      config_with("platform_start_angle_deg = -60.0", "platform_start_angle_deg = 29.99999999"));
  for (const std::string& command : {std::string("lengths --pose 0,0,0,0,0,0"), std::string("hold"),
                                     std::string("pose --lengths 160,160,160,160,160,160")}) {
    const RunResult run = run_tmbs(command + " --config '" + path + "'");
    EXPECT_EQ(run.status, 2) << command << "\n" << run.out;
    EXPECT_TRUE(contains(run.err, "condition")) << run.err;
  }
}

}  // namespace
