// tmbs hydraulics --envelope DOF --plot with a closed loop given: the script gnuplot is handed
// (kept by a stand-in that then runs the real gnuplot) carries per frequency the amplitude the
// loop delivers (the envelope's times |H|, from the table's gain) and a mark where the loop's
// gain is below -3 dB, the loop's -3 dB limit as a line at the frequency the command gives in
// words, and the legend's entries; without loop options the picture is the hydraulics' alone.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "picture_support.hpp"
#include "run_tmbs.hpp"

namespace tmbs::pictures::testing {
namespace {

const std::string kExample = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";

std::vector<double> numbers(const std::string& line) {
  std::istringstream in(line);
  std::vector<double> out;
  std::string field;
  while (in >> field) {
    out.push_back(field == "NaN" ? std::nan("") : std::stod(field));
  }
  return out;
}

TEST(EnvelopeLoopPlot, TheLoopsMinus3dBLimitIsDrawnAndMarkedWhereItLimits) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const std::string kept = scratch_dir() + "/envelope.gp";
  const std::string bin = stand_in_gnuplot("gnuplot-envelope", kept);
  const std::string svg = scratch_dir() + "/envelope.svg";
  const std::string command = "hydraulics --config '" + kExample +
                              "' --envelope Z --from 1 --to 20 --points 9 --actuator hydraulic "
                              "--format csv --plot '" +
                              svg + "'";
  const RunResult run = run_with(bin, command);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string script = read_file(kept);
  const std::vector<Datablock> blocks = datablocks(script);
  ASSERT_EQ(blocks.size(), 1u);
  ASSERT_EQ(blocks[0].lines.size(), 9u);
  // The table: frequency, amplitude, ..., gain (CSV, shortest round-trip numbers).
  std::istringstream table(run.out);
  std::string header;
  std::getline(table, header);
  std::vector<std::string> names;
  {
    std::istringstream fields(header);
    std::string name;
    while (std::getline(fields, name, ',')) {
      names.push_back(name.substr(0, name.find(" [")));
    }
  }
  const auto column = [&names](const std::string& name) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == name) {
        return k;
      }
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  int limited = 0;
  for (std::size_t r = 0; r < 9; ++r) {
    std::string row;
    ASSERT_TRUE(std::getline(table, row));
    std::vector<std::string> cells;
    std::istringstream fields(row);
    std::string cell;
    while (std::getline(fields, cell, ',')) {
      cells.push_back(cell);
    }
    const double frequency = std::stod(cells[column("frequency")]);
    const double amplitude = std::stod(cells[column("amplitude")]);
    const double gain = std::stod(cells[column("gain")]);
    const std::vector<double> drawn = numbers(blocks[0].lines[r]);
    ASSERT_EQ(drawn.size(), 7u) << blocks[0].lines[r];
    EXPECT_EQ(drawn[0], frequency);
    EXPECT_EQ(drawn[1], amplitude);
    // What the loop delivers: the amplitude times |H| = 10^(gain / 20), 1e-15 relative (the
    // same double operations on the same numbers, printed shortest).
    EXPECT_NEAR(drawn[5], amplitude * std::pow(10.0, gain / 20.0), 1e-14 * amplitude);
    const bool limits = gain < -3.0;
    EXPECT_EQ(drawn[6], limits ? 1.0 : 0.0) << frequency << " Hz, " << gain << " dB";
    EXPECT_EQ(cells[column("loop")], limits ? "limits" : "follows");
    limited += limits ? 1 : 0;
  }
  EXPECT_GT(limited, 0);
  EXPECT_LT(limited, 9);
  // The -3 dB line at the crossing the command gives in words (2.324 Hz for the example's
  // heave under its force loops).
  EXPECT_TRUE(contains(run.err, "follows to -3 dB up to 2.324 Hz")) << run.err;
  EXPECT_TRUE(contains(script, "set label 1 'loop -3 dB: 2.324 Hz'")) << script;
  EXPECT_TRUE(contains(script, "set arrow 1 from 2.32")) << script;
  EXPECT_TRUE(contains(script, "title 'limited by the loop (gain < -3 dB)'"));
  EXPECT_TRUE(contains(script, "title 'loop -3 dB limit'"));
  EXPECT_TRUE(contains(script, "title 'the loop delivers'"));
  EXPECT_TRUE(contains(script, "closed loop: decoupled, hydraulic actuators, 5 Hz, zeta 0.7"));
  EXPECT_TRUE(contains(read_file(svg), "limited by the loop")) << "the picture has its key";

  // Without loop options: the hydraulics' limits alone, five columns.
  const RunResult plain = run_with(bin, "hydraulics --config '" + kExample +
                                            "' --envelope Z --from 1 --to 20 --points 9 "
                                            "--format csv --plot '" +
                                            svg + "'");
  ASSERT_EQ(plain.status, 0) << plain.err;
  const std::string plain_script = read_file(kept);
  const std::vector<Datablock> plain_blocks = datablocks(plain_script);
  ASSERT_EQ(plain_blocks.size(), 1u);
  EXPECT_EQ(numbers(plain_blocks[0].lines[0]).size(), 5u);
  EXPECT_FALSE(contains(plain_script, "loop"));
}

}  // namespace
}  // namespace tmbs::pictures::testing
