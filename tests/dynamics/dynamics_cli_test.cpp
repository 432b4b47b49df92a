// `tmbs simulate` and `tmbs hold` run as a user runs them: output formats, messages, exit
// statuses and plots.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_tmbs.hpp"
#include "tmbs/app/dynamics_output.hpp"
#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::cli {
namespace {

using tmbs::testing::read_file;
using tmbs::testing::run_shell;
using tmbs::testing::run_tmbs;
using tmbs::testing::RunResult;

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "tmbs-dynamics-cli-" + std::to_string(::getpid()) + "-" + name;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(text);
  while (std::getline(stream, field, separator)) {
    fields.push_back(field);
  }
  return fields;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : split(text, '\n')) {
    rows.push_back(split(line, ','));
  }
  return rows;
}

/// Equal as doubles, with NaN equal to NaN (an unavailable D entry).
bool same_number(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(SimulateCommand, CsvAndJsonCarryEveryNumberExactly) {
  const RunResult csv = run_tmbs("simulate --format csv --end-time 0.5 --d-matrix");
  ASSERT_EQ(csv.status, 0) << csv.err;
  const auto rows = csv_rows(csv.out);
  const std::vector<io::Column> columns = app::simulate_columns(true);
  ASSERT_EQ(rows.size(), 11u + 1u);  // header and t = 0, 0.05, ..., 0.5
  ASSERT_EQ(rows[0].size(), columns.size());
  EXPECT_EQ(rows[0][0], "T [s]");
  EXPECT_EQ(rows[0][1], "L1 [in]");
  EXPECT_EQ(rows[0][columns.size() - 1], "D66 [lb s^2/in]");

  // The same run in-process: every number of the file reads back to the same double.
  sim::SimulationOptions options;
  options.end_time_s = 0.5;
  options.with_decoupling = true;
  std::vector<std::vector<io::Cell>> expected;
  sim::simulate(default_platform(), options, [&](const sim::Sample& sample) {
    std::vector<io::Cell> cells;
    app::simulate_cells(sample, true, cells);
    expected.push_back(cells);
  });
  ASSERT_EQ(expected.size(), 11u);
  for (std::size_t r = 0; r < expected.size(); ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& field = rows[r + 1][c];
      if (const auto* value = std::get_if<double>(&expected[r][c])) {
        char* end = nullptr;
        const double parsed = std::strtod(field.c_str(), &end);
        EXPECT_EQ(*end, '\0') << field;
        EXPECT_TRUE(same_number(parsed, *value))
            << columns[c].name << " row " << r << ": " << field << " vs " << *value;
      } else {
        EXPECT_EQ(field, std::get<std::string_view>(expected[r][c]));
      }
    }
  }

  const RunResult json = run_tmbs("simulate --format json --end-time 0.5 --d-matrix");
  ASSERT_EQ(json.status, 0) << json.err;
  const nlohmann::json parsed = nlohmann::json::parse(json.out);
  ASSERT_EQ(parsed.size(), expected.size());
  for (std::size_t r = 0; r < expected.size(); ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const nlohmann::json& value = parsed[r][columns[c].name];
      if (const auto* number = std::get_if<double>(&expected[r][c])) {
        EXPECT_EQ(value.get<double>(), *number) << columns[c].name << " row " << r;
      }
    }
  }
}

TEST(SimulateCommand, TheReportsRunStopsWithTheTimeAndTheReasonAndKeepsItsReports) {
  const RunResult run = run_tmbs("simulate --format text");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("stopped at t = 2.378"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("base plane"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("48 reports written, the last at t = 2.35 s"), std::string::npos)
      << run.err;
  const auto lines = split(run.out, '\n');
  ASSERT_EQ(lines.size(), 49u);  // header and 48 reports
  EXPECT_NE(lines[0].find("T [s]"), std::string::npos);
  EXPECT_NE(lines[48].find("2.3500"), std::string::npos) << lines[48];
}

TEST(SimulateCommand, OutputToAPipeIsCsvUnlessAFormatIsGiven) {
  const RunResult run = run_tmbs("simulate --end-time 0.1");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.rfind("T [s],L1 [in],L2 [in]", 0), 0u) << run.out;
  const RunResult hold = run_tmbs("hold");
  EXPECT_EQ(hold.out.rfind("Q1 [lb],Q2 [lb]", 0), 0u) << hold.out;
}

TEST(SimulateCommand, BadArgumentsAreUsageErrorsNamingTheArgument) {
  struct Case {
    const char* arguments;
    const char* message;
  };
  for (const Case& c :
       {Case{"--forces 1,2,3", "--forces: expected 6 numbers, found 3"},
        Case{"--forces 1,2,3,4,5,x", "--forces: value 6 \"x\" is not a number"},
        Case{"--pose 0,0,0,0,0,nan", "--pose: value 6 \"nan\" is not a finite number"},
        Case{"--rates 1,2,3,4,5,6,7", "--rates: expected 6 numbers, found 7"},
        Case{"--interval 0", "communication interval"}, Case{"--end-time -1", "end time"},
        Case{"--integrator euler", "--integrator must be dopri5 or rk4"},
        Case{"--rtol 0", "relative tolerance"},
        Case{"--integrator rk4 --step 0", "Runge-Kutta step"}, Case{"--max-euy 90", "--max-euy"},
        Case{"--stroke 170,150", "--stroke"},
        Case{"--format xml", "--format: must be auto, text, csv or json (got \"xml\")"},
        Case{"--plot out.pdf", ".png or .svg"}}) {
    const RunResult run = run_tmbs(std::string("simulate ") + c.arguments);
    EXPECT_EQ(run.status, 2) << c.arguments;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.arguments << ": " << run.err;
    EXPECT_EQ(run.err.rfind("tmbs simulate: ", 0), 0u) << run.err;
    EXPECT_TRUE(run.out.empty()) << c.arguments;
  }
}

TEST(SimulateCommand, AnInitialStateOutsideTheModelIsReportedWithNoRows) {
  const RunResult run = run_tmbs("simulate --format csv --pose 0,0,0,0,0,-130");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("initial state is outside the model"), std::string::npos) << run.err;
  EXPECT_EQ(split(run.out, '\n').size(), 1u);  // the header only
}

TEST(HoldCommand, NeutralPoseGivesSixEqualForcesThatHoldThePlatform) {
  const RunResult run = run_tmbs("hold --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = csv_rows(run.out);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].size(), 18u);
  EXPECT_EQ(rows[0][0], "Q1 [lb]");
  EXPECT_EQ(rows[0][6], "L1 [in]");
  std::string forces;
  for (int i = 0; i < 6; ++i) {
    const double q = std::stod(rows[1][static_cast<std::size_t>(i)]);
    EXPECT_NEAR(q, 15735.37, 0.005);  // the specification's figure, rounded to 0.01 lb
    EXPECT_NEAR(std::stod(rows[1][static_cast<std::size_t>(6 + i)]), 160.00329, 5e-6);
    forces += (i == 0 ? "" : ",") + rows[1][static_cast<std::size_t>(i)];
  }
  // Those forces, given back to simulate, keep the platform at rest for a second (the drift
  // bound of the instability for 1 s is ~1e-13; 1e-9 in the shortest round-trip text).
  const RunResult rest = run_tmbs("simulate --format csv --end-time 1 --forces " + forces);
  ASSERT_EQ(rest.status, 0) << rest.err;
  const auto rest_rows = csv_rows(rest.out);
  for (std::size_t r = 1; r < rest_rows.size(); ++r) {
    for (std::size_t c = 1; c <= 6; ++c) {
      // The neutral length of CONFIG's literal DELB, DELP: 160.0032866675 in (9.3e-8 in below
      // that of 9 in half spacings, 160.0032867603; docs/geometry.md).
      EXPECT_NEAR(std::stod(rest_rows[r][c]), 160.0032866675, 1e-8);
    }
  }
  const RunResult bad = run_tmbs("hold --pose 0,0,0,1,2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--pose: expected 6 numbers, found 5"), std::string::npos) << bad.err;
  // A pose below the base is a failed row (status 1), as lengths makes it, not a usage error.
  const RunResult below = run_tmbs("hold --pose 0,0,0,0,0,-200");
  EXPECT_EQ(below.status, 1);
  EXPECT_NE(below.err.find("base plane"), std::string::npos) << below.err;
}

TEST(HoldCommand, MassAndGravityComeFromTheConfigurationFile) {
  // The shipped configuration with half the dynamics mass: the holding forces halve.
  std::string toml = read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
  const std::string key = "mass_dynamics = 192.0";
  const std::size_t at = toml.find(key);
  ASSERT_NE(at, std::string::npos);
  toml.replace(at, key.size(), "mass_dynamics = 96.0");
  const std::string path = temp_path("half-mass.toml");
  std::ofstream(path) << toml;
  const RunResult full = run_tmbs("hold --format csv");
  const RunResult half = run_tmbs("hold --format csv --config '" + path + "'");
  ASSERT_EQ(half.status, 0) << half.err;
  const auto full_rows = csv_rows(full.out);
  const auto half_rows = csv_rows(half.out);
  for (std::size_t i = 0; i < 6; ++i) {
    // Q is linear in m g; the solve's round-off is ~1e-12 of 15735 lb.
    EXPECT_NEAR(std::stod(half_rows[1][i]), 0.5 * std::stod(full_rows[1][i]), 1e-8);
  }
  // simulate reads the same file: with half the mass the report's forces lift it faster.
  const RunResult light = run_tmbs("simulate --format csv --end-time 0.1 --config '" + path + "'");
  ASSERT_EQ(light.status, 0) << light.err;
  const RunResult heavy = run_tmbs("simulate --format csv --end-time 0.1");
  const auto light_rows = csv_rows(light.out);
  const auto heavy_rows = csv_rows(heavy.out);
  const std::size_t z_column = 1 + 18 + 6 + 2;  // T, L, DL, LD, EU, EUD, X, Y, Z
  EXPECT_EQ(light_rows[0][z_column], "Z [in]");
  EXPECT_GT(std::stod(light_rows.back()[z_column]), 2.0 * std::stod(heavy_rows.back()[z_column]));
  std::remove(path.c_str());
}

TEST(SimulateCommand, PlotsArePicturesWithContent) {
  if (find_on_path("gnuplot").empty()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const std::string png = temp_path("plot.png");
  const RunResult run_png = run_tmbs("simulate --end-time 1 --format csv --plot '" + png + "'");
  EXPECT_EQ(run_png.status, 0) << run_png.err;
  const std::string png_bytes = read_file(png);
  ASSERT_GT(png_bytes.size(), 20000u);  // four panels of curves, axes and labels
  EXPECT_EQ(png_bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(split(run_png.out, '\n').size(), 22u);  // the table is written as well
  std::remove(png.c_str());

  const std::string svg = temp_path("plot.svg");
  const RunResult run_svg = run_tmbs("simulate --end-time 1 --format csv --plot '" + svg + "'");
  EXPECT_EQ(run_svg.status, 0) << run_svg.err;
  const std::string svg_text = read_file(svg);
  EXPECT_NE(svg_text.find("<svg"), std::string::npos);
  EXPECT_NE(svg_text.find("Actuator lengths"), std::string::npos);
  EXPECT_NE(svg_text.find("<path"), std::string::npos);
  std::remove(svg.c_str());
}

TEST(SimulateCommand, WithoutGnuplotTheDataAreStillWrittenAndTheMessageSaysWhy) {
  const std::string png = temp_path("no-gnuplot.png");
  const RunResult run = run_shell(
      "/usr/bin/env PATH=/nonexistent-tmbs-directory {tmbs} simulate --end-time 1 "
      "--format csv --plot '" +
      png + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("gnuplot was not found on PATH"), std::string::npos) << run.err;
  EXPECT_EQ(split(run.out, '\n').size(), 22u);  // header and 21 reports, all there
  EXPECT_NE(::access(png.c_str(), F_OK), 0);    // no picture pretends to exist
}

}  // namespace
}  // namespace tmbs::cli
