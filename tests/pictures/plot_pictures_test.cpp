// The plots' pictures: trajectory's shading per panel and its limits inside the frame, the
// summary's chart and its least margin, servo's commanded against actual pose with "no
// motion" for the still ones, the sweep's cross-coupling, and the workspace slices on one
// scale. Each from the script and data gnuplot is handed (kept by a stand-in that then runs
// the real gnuplot) and from the picture drawn.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "picture_support.hpp"
#include "run_tmbs.hpp"

namespace tmbs::pictures::testing {
namespace {

/// A stand-in that keeps the script at <name>.gp and its data file (`data = '...'`) at
/// <name>.dat, then runs the real gnuplot.
std::string keeping(const std::string& name) {
  const std::string kept = scratch_dir() + "/" + name;
  return stand_in_gnuplot("gnuplot-" + name, kept + ".gp",
                          "data=$(sed -n \"s/^data = '\\(.*\\)'$/\\1/p\" \"$1\")\n"
                          "[ -n \"$data\" ] && cp \"$data\" '" +
                              kept + ".dat'\nexec '" + tmbs::cli::find_on_path("gnuplot") +
                              "' \"$1\"\n");
}

std::vector<std::vector<double>> numbers_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<double> row;
    std::string field;
    while (fields >> field) {
      row.push_back(field == "NaN" ? std::nan("") : std::stod(field));
    }
    if (!row.empty()) {
      rows.push_back(row);
    }
  }
  return rows;
}

std::string sine_motion() {
  std::string motion = "T,EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k;
    motion += fmt::format("{},0,0,0,0,0,{}\n", t, 5.0 * std::sin(2.0 * std::numbers::pi * t));
  }
  return write_file("sine.csv", motion);
}

TEST(PlotPictures, TrajectoryShadesEachPanelForItsOwnLimitAndLabelsTheLimitsInsideTheFrame) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  // Heave of 5 in at 1 Hz: the lengths (156..164 in) and forces stay within wide limits, the
  // rates (up to 24.7 in/s) break 10 in/s.
  const std::string bin = keeping("trajectory");
  const std::string svg = scratch_dir() + "/trajectory.svg";
  const RunResult run = run_with(bin, "trajectory -f csv --input '" + sine_motion() +
                                          "' --stroke 130,190 --max-speed 10 --force "
                                          "-100000,100000 --plot '" +
                                          svg + "'");
  ASSERT_EQ(run.status, 1) << run.err;  // rows beyond the rate limit
  const std::string script = read_file(scratch_dir() + "/trajectory.gp");
  const auto rows = numbers_of(read_file(scratch_dir() + "/trajectory.dat"));
  ASSERT_EQ(rows.size(), 101u);
  // Each panel's shading tests its own six columns against its own limits only.
  struct Panel {
    int first;  // gnuplot's column of actuator 1
    double low, high;
    const char* name;
  };
  for (const Panel& panel :
       {Panel{2, 130, 190, "L"}, Panel{8, -10, 10, "LD"}, Panel{14, -100000, 100000, "Q"}}) {
    std::string test;
    for (const double bound : {panel.low, panel.high}) {
      for (int i = 0; i < 6; ++i) {
        test += fmt::format("{}column({}) {} {}", test.empty() ? "" : " || ", panel.first + i,
                            bound == panel.low ? "<" : ">", fmt::format("{:g}", bound));
      }
    }
    std::string shortest_test = replace_all(test, "100000", "1e+05");
    EXPECT_TRUE(contains(script, "data using 1:((" + shortest_test + ") ? 1 : 0)"))
        << panel.name << "\n"
        << shortest_test << "\n"
        << script;
    EXPECT_TRUE(contains(script, fmt::format("title 'beyond the {} limit'", panel.name)));
    // Which rows that shades, from the data handed to gnuplot: the rates' rows alone.
    int shaded = 0;
    for (const auto& row : rows) {
      bool beyond = false;
      for (int i = 0; i < 6; ++i) {
        const double value = row[static_cast<std::size_t>(panel.first - 1 + i)];
        beyond = beyond || value < panel.low || value > panel.high;
      }
      shaded += beyond ? 1 : 0;
    }
    EXPECT_EQ(shaded > 0, std::string(panel.name) == "LD") << panel.name << ": " << shaded;
  }
  // The limits inside each panel's y range, labelled; the legends outside the plots.
  std::vector<std::array<double, 2>> ranges;
  for (const std::string& range : all_between(script, "set yrange [", "]")) {
    // A panel's "low : high", each a number (an autoscaled "*:*" is not a panel's).
    const std::size_t colon = range.find(" : ");
    if (colon == std::string::npos) {
      continue;
    }
    const std::optional<double> low = whole_number(range.substr(0, colon));
    const std::optional<double> high = whole_number(range.substr(colon + 3));
    ASSERT_TRUE(low && high) << range;
    ranges.push_back({*low, *high});
  }
  ASSERT_EQ(ranges.size(), 3u) << script;
  EXPECT_TRUE(ranges[0][0] < 130 && ranges[0][1] > 190);
  EXPECT_TRUE(ranges[1][0] < -10 && ranges[1][1] > 10);
  EXPECT_TRUE(ranges[2][0] < -100000 && ranges[2][1] > 100000);
  for (const char* label : {"min 130 in", "max 190 in", "min -10 in/s", "max 10 in/s"}) {
    EXPECT_TRUE(contains(script, std::string("'") + label + "' at graph 0.01")) << label;
    EXPECT_TRUE(contains(read_file(svg), label)) << label;
  }
  EXPECT_TRUE(contains(script, "set key outside right"));
}

TEST(PlotPictures, TheSummaryChartMarksTheLeastMarginToALimit) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const std::string bin = keeping("summary");
  const std::string png = scratch_dir() + "/summary.png";
  const RunResult run = run_with(bin, "trajectory -f csv --summary --input '" + sine_motion() +
                                          "' --stroke 150,170 --max-speed 30 --plot '" + png + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  // The least margin from the summary's own table: the rates' 30 - 24.69 = 5.31 in/s, 8.9%
  // of their span of 60, against the lengths' 170 - 163.96 = 6.04 in, 30% of 20.
  std::istringstream table(run.out);
  std::string line;
  double least_share = 1e9;
  std::string least_name;
  std::getline(table, line);
  while (std::getline(table, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      f.push_back(field);
    }
    if (f.size() < 9 || f[0] == "all" || f[7].empty() || f[8].empty()) {
      continue;
    }
    const double lo = std::stod(f[7]), hi = std::stod(f[8]);
    const double margin = std::min(std::stod(f[3]) - lo, hi - std::stod(f[5]));
    if (margin / (hi - lo) < least_share) {
      least_share = margin / (hi - lo);
      least_name = f[0] + f[1];
    }
  }
  const std::string script = read_file(scratch_dir() + "/summary.gp");
  EXPECT_EQ(least_name.substr(0, 2), "LD");
  EXPECT_TRUE(contains(script, fmt::format("least margin to a limit {}:", least_name))) << script;
  EXPECT_TRUE(contains(script, fmt::format("({:.1f}% of the limits' span)", 100 * least_share)));
  EXPECT_EQ(count_of(script, "set label 'least margin' at"), 1u);
  EXPECT_EQ(count_of(script, "with boxxyerror"), 5u);  // L, LD, LDD, Q, P
  EXPECT_TRUE(tmbs::cli::picture_is_complete(tmbs::cli::PictureFormat::kPng, read_file(png)));
}

TEST(PlotPictures, ServoShowsCommandAgainstActualAndNoMotionWhereTheresNone) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const std::string bin = keeping("servo");
  const std::string svg = scratch_dir() + "/servo.svg";
  const RunResult run = run_with(bin,
                                 "servo -f csv --step Z,1 --end-time 0.5 --force 0,40000 "
                                 "--plot '" +
                                     svg + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string script = read_file(scratch_dir() + "/servo.gp");
  const std::string picture = read_file(svg);
  EXPECT_TRUE(contains(script, "tmbs servo --step Z,1: --control decoupled")) << script;
  // EUx..Y move by round-off only: "no motion"; Z is drawn, command against actual.
  EXPECT_EQ(count_of(script, "no motion at"), 5u) << script;
  EXPECT_EQ(count_of(picture, "no motion at"), 5u);
  EXPECT_TRUE(contains(script,
                       "data using 1:(column(7)) with lines lt 7 title 'command', "
                       "data using 1:(column(13)) with lines lt 1 title 'actual'"))
      << script;
  EXPECT_TRUE(contains(script, "'saturation max 40000 lb'"));
  // The data handed to gnuplot are the run's: the commanded Z is the step, the actual Z and
  // the errors those of the table.
  const auto rows = numbers_of(read_file(scratch_dir() + "/servo.dat"));
  std::istringstream table(run.out);
  std::string header;
  std::getline(table, header);
  std::size_t z_column = 0;
  std::size_t err_column = 0;
  {
    std::istringstream titles(header);
    std::size_t k = 0;
    for (std::string title; std::getline(titles, title, ','); ++k) {
      z_column = title.starts_with("Z ") ? k : z_column;
      err_column = title.starts_with("ERR1 ") ? k : err_column;
    }
  }
  ASSERT_GT(z_column, 0u) << header;
  ASSERT_GT(err_column, 0u) << header;
  std::size_t n = 0;
  for (std::string line; std::getline(table, line) && n < rows.size(); ++n) {
    std::vector<double> cells;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      cells.push_back(field == "ok" ? 0.0 : std::strtod(field.c_str(), nullptr));
    }
    const auto& row = rows[n];
    EXPECT_DOUBLE_EQ(row[0], cells[0]);
    EXPECT_EQ(row[6], 1.0) << row[0];              // the step from t = 0, commanded Z
    EXPECT_DOUBLE_EQ(row[12], cells[z_column]);    // actual Z, the table's Z
    EXPECT_DOUBLE_EQ(row[13], cells[err_column]);  // ERR1
  }
  EXPECT_EQ(n, rows.size());
  EXPECT_NEAR(rows.back()[12], 1.0, 1e-2);  // settled on the step after 0.5 s
}

TEST(PlotPictures, TheSweepDrawsTheCrossCouplingIntoTheOtherDegreesOfFreedom) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const std::string bin = keeping("bode");
  const std::string svg = scratch_dir() + "/bode.svg";
  const RunResult run = run_with(bin,
                                 "servo -f csv --sweep EUx --points 3 --from 1 --to 4 "
                                 "--plot '" +
                                     svg + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string script = read_file(scratch_dir() + "/bode.gp");
  const auto blocks = datablocks(script);
  ASSERT_EQ(blocks.size(), 1u);
  const auto points = numbers_of([&] {
    std::string text;
    for (const auto& line : blocks[0].lines) {
      text += line + "\n";
    }
    return text;
  }());
  ASSERT_EQ(points.size(), 3u);
  // Each point's to_<dof> columns, from the table: the swept dof itself left out.
  std::istringstream table(run.out);
  std::string line;
  std::getline(table, line);
  for (const auto& point : points) {
    ASSERT_TRUE(std::getline(table, line));
    std::vector<double> cells;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      cells.push_back(std::strtod(field.c_str(), nullptr));
    }
    EXPECT_DOUBLE_EQ(point[0], cells[0]);
    EXPECT_TRUE(std::isnan(point[3]));  // EUx, the swept dof
    for (std::size_t j = 1; j < 6; ++j) {
      const double db = cells[2 + j];
      if (db > -240.0) {
        EXPECT_NEAR(point[3 + j], db, 1e-9 * std::abs(db)) << j;
      } else {
        EXPECT_TRUE(std::isnan(point[3 + j])) << j;  // the round-off floor, not drawn
      }
    }
  }
  EXPECT_TRUE(contains(script, "Cross-coupling"));
  for (const char* dof : {"to EUy", "to EUz", "to X", "to Y", "to Z"}) {
    EXPECT_TRUE(contains(read_file(svg), dof)) << dof;
  }
}

TEST(PlotPictures, WorkspaceSlicesShareTheirAxesAndColourScale) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const std::string bin = keeping("slices");
  const std::string svg = scratch_dir() + "/slices.svg";
  const RunResult run = run_with(bin,
                                 "workspace --stroke 130,190 --slices --rays 64 --grid 15 "
                                 "--cells 8 --format csv --plot '" +
                                     svg + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string script = read_file(scratch_dir() + "/slices.gp");
  // One x range, the same y range, one colour range, set once before the slices; every
  // boundary point within them.
  EXPECT_EQ(count_of(script, "set xrange"), 1u);
  EXPECT_EQ(count_of(script, "set cbrange"), 1u);
  // "set xrange [a:b]" and on the next line "set yrange [a:b]": the same two numbers.
  const std::optional<std::string> xrange = text_between(script, "set xrange [", "]");
  ASSERT_TRUE(xrange) << script;
  EXPECT_TRUE(contains(script, "set xrange [" + *xrange + "]\nset yrange [" + *xrange + "]"))
      << script;
  const std::size_t colon = xrange->find(':');
  ASSERT_NE(colon, std::string::npos) << *xrange;
  const std::optional<double> low_read = whole_number(xrange->substr(0, colon));
  const std::optional<double> high_read = whole_number(xrange->substr(colon + 1));
  ASSERT_TRUE(low_read && high_read) << *xrange;
  const double low = *low_read, high = *high_read;
  for (const Datablock& block : datablocks(script)) {
    if (block.name.starts_with("boundary")) {
      for (const auto& point : numbers_of([&] {
             std::string text;
             for (const auto& l : block.lines) {
               text += l + "\n";
             }
             return text;
           }())) {
        EXPECT_TRUE(point[0] >= low && point[0] <= high && point[1] >= low && point[1] <= high);
      }
    }
  }
  EXPECT_TRUE(contains(script, "set key outside below"));
  EXPECT_TRUE(contains(script, "set multiplot") &&
              script.find("set cbrange") < script.find("set multiplot"));
}

TEST(PlotPictures, WorkspaceWithoutSlicesDrawsTheDataSheetsBars) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const std::string bin = keeping("sheet");
  const std::string png = scratch_dir() + "/sheet.png";
  const RunResult run = run_with(bin,
                                 "workspace -f csv --stroke 130,190 --max-speed 10 --force "
                                 "-50000,50000 --plot '" +
                                     png + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto blocks = datablocks(read_file(scratch_dir() + "/sheet.gp"));
  ASSERT_EQ(blocks.size(), 6u);  // excursions, speeds, forces: rotations and translations
  // The bars are the sheet's numbers (rotations in degrees): min, max; 0, speed; min, max.
  std::istringstream table(run.out);
  std::string line;
  std::getline(table, line);
  for (int k = 0; k < 6 && std::getline(table, line); ++k) {
    std::vector<double> cells;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      cells.push_back(std::strtod(field.c_str(), nullptr));
    }
    const double scale = k < 3 ? 180.0 / std::numbers::pi : 1.0;
    const auto bar = [&](int panel) {
      const Datablock& block = blocks[static_cast<std::size_t>(2 * panel + (k < 3 ? 0 : 1))];
      std::vector<double> values;
      std::istringstream row(block.lines.at(static_cast<std::size_t>(k % 3)));
      for (double v = 0; row >> v;) {
        values.push_back(v);
      }
      return values;
    };
    const auto excursion = bar(0), speed = bar(1), force = bar(2);
    EXPECT_NEAR(excursion[1], cells[2] * scale, 1e-9 * std::abs(cells[2] * scale)) << k;
    EXPECT_NEAR(excursion[2], cells[3] * scale, 1e-9 * std::abs(cells[3] * scale)) << k;
    EXPECT_EQ(speed[1], 0.0);
    EXPECT_NEAR(speed[2], cells[6] * scale, 1e-9 * cells[6] * scale) << k;
    EXPECT_NEAR(force[1], cells[9], 1e-9 * std::abs(cells[9])) << k;
    EXPECT_NEAR(force[2], cells[10], 1e-9 * std::abs(cells[10])) << k;
  }
  EXPECT_TRUE(tmbs::cli::picture_is_complete(tmbs::cli::PictureFormat::kPng, read_file(png)));
}

}  // namespace
}  // namespace tmbs::pictures::testing
