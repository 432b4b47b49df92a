// tmbs servo --actuator hydraulic through the executable: over generated sines and steps the
// printed forces A PL never pass the relief pressure (the supply's by default, the table's
// relief_pressure when given), and the harsh sine that drives the valves reaches it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "random_poses.hpp"

namespace tmbs::cli::testing {
namespace {

const std::string kExample = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";
constexpr double kArea = 50.0;  // the example's piston area [in^2]

struct Forces {
  int status = -1;
  double max_abs_lb = 0.0;  // the largest |Q_i| of any row [lb]
  int rows = 0;
  int rows_at_lb = 0;  // rows where some |Q_i| is at `at_lb` exactly
};

/// The largest |Q1..Q6| a servo run prints, and the rows where it is `at_lb`.
Forces run_forces(const std::string& motion, const std::string& config, double at_lb,
                  double end_time_s) {
  const RunResult run = run_tmbs(fmt::format(
      "servo {} --frequency 20 --actuator hydraulic --config '{}' --interval 0.0005 --end-time {} "
      "--format csv",
      motion, config, end_time_s));
  Forces forces;
  forces.status = run.status;
  const CsvTable table = parse_csv(run.out);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    double row_max = 0.0;
    for (int i = 1; i <= 6; ++i) {
      row_max = std::max(row_max, std::abs(table.number(r, fmt::format("Q{}", i))));
    }
    forces.max_abs_lb = std::max(forces.max_abs_lb, row_max);
    forces.rows_at_lb += row_max == at_lb ? 1 : 0;
    ++forces.rows;
  }
  return forces;
}

TEST(HydraulicRelief, TheHarshSineStopsAtTheSupplyPressure) {
  // Z 1 in at 10 Hz under a 20 Hz loop: without a relief the load pressure reached 3770 psi
  // (Q1 = 188,477 lb). A PL is A x 3000 psi = 150000 lb exactly on the relief.
  const Forces forces = run_forces("--sine Z,1,10", kExample, kArea * 3000.0, 1.5);
  EXPECT_EQ(forces.status, 0);
  EXPECT_EQ(forces.rows, 3001);
  EXPECT_LE(forces.max_abs_lb, kArea * 3000.0);
  EXPECT_GT(forces.rows_at_lb, 10) << "the sine reaches the relief pressure";
}

TEST(HydraulicRelief, ARelievingPressureAboveTheSupplyIsTheBound) {
  const std::string config =
      write_file("relief.toml", read_file(kExample) + "relief_pressure = 3300.0\n");
  const Forces forces = run_forces("--sine Z,1,10", config, kArea * 3300.0, 1.0);
  EXPECT_EQ(forces.status, 0);
  EXPECT_LE(forces.max_abs_lb, kArea * 3300.0);
  // Above the supply (the valve's reverse flow lets the oil be squeezed past it) and at the
  // relief on some rows.
  EXPECT_GT(forces.max_abs_lb, kArea * 3000.0);
  EXPECT_GT(forces.rows_at_lb, 10);
}

TEST(HydraulicRelief, GeneratedSinesAndStepsNeverPassTheRelief) {
  std::mt19937_64 generator(test_seed());
  constexpr std::array<const char*, 6> kDof = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
  std::uniform_int_distribution<int> dof(0, 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 8; ++k) {
    const int d = dof(generator);
    // Angles up to 0.08 rad, offsets up to 8 in; sines of 2 to 12 Hz.
    const double amplitude = (d < 3 ? 0.08 : 8.0) * (0.2 + 0.8 * unit(generator));
    const std::string motion =
        k % 2 == 0 ? fmt::format("--sine {},{},{}", kDof[static_cast<std::size_t>(d)], amplitude,
                                 2.0 + 10.0 * unit(generator))
                   : fmt::format("--step {},{}", kDof[static_cast<std::size_t>(d)],
                                 unit(generator) < 0.5 ? amplitude : -amplitude);
    const Forces forces = run_forces(motion, kExample, kArea * 3000.0, 0.6);
    EXPECT_EQ(forces.status, 0) << motion;
    EXPECT_GT(forces.rows, 0) << motion;
    EXPECT_LE(forces.max_abs_lb, kArea * 3000.0) << motion;
  }
}

TEST(HydraulicRelief, AReliefBelowTheSupplyIsRefused) {
  const std::string config =
      write_file("low_relief.toml", read_file(kExample) + "relief_pressure = 2000.0\n");
  for (const char* command : {"servo --actuator hydraulic --step Z,1", "hydraulics"}) {
    const RunResult run = run_tmbs(std::string(command) + " --config '" + config + "'");
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_NE(run.err.find("actuator.relief_pressure: expected a pressure at or above "
                           "supply_pressure"),
              std::string::npos)
        << command << ": " << run.err;
  }
  const std::string text =
      write_file("text_relief.toml", read_file(kExample) + "relief_pressure = \"high\"\n");
  const RunResult run = run_tmbs("lengths --pose 0,0,0,0,0,0 --config '" + text + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("actuator.relief_pressure"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
