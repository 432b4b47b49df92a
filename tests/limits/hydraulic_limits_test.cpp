// The hydraulics' limits on a leg (an [actuator] table): its rate against the valve's flow at
// its load pressure, Kv sqrt(Ps - sign(LD) Q / A) / A, and its load pressure Q / A against the
// supply; in check_limits on both sides of each bound and for each direction of motion, and
// through `tmbs trajectory` with the example hydraulics, where the rows it marks are exactly
// those the test finds from the command's own LD and Q columns, with the summary's rows.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "tmbs/model/limits.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr HydraulicLimits kExample{50.0, 3000.0, 25.0};  // data/hydraulic-example.toml

/// The speed [in/s] the valve gives a leg moving in direction `sign` against force Q [lb].
double valve_speed(double sign, double force_lb) {
  const double load_psi = force_lb / kExample.piston_area_in2;
  return kExample.valve_gain *
         std::sqrt(std::max(0.0, kExample.supply_pressure_psi - sign * load_psi)) /
         kExample.piston_area_in2;
}

LimitViolations check(double rate_in_s, double force_lb) {
  ActuatorLimits limits;
  limits.hydraulic = kExample;
  return check_limits(limits, Vector6d::Constant(160.0), Vector6d::Constant(rate_in_s),
                      Vector6d::Zero(), Vector6d::Constant(force_lb));
}

TEST(HydraulicLimits, TheValveFlowDependsOnTheLoadAndTheDirection) {
  // A pushing load of 60,000 lb (1200 psi): extending, the valve has Ps - PL = 1800 psi left,
  // retracting Ps + PL = 4200 psi (1 - 1e-9 and 1 + 1e-9 of the speed: either side of it).
  for (const double force_lb : {60000.0, -60000.0, 0.0}) {
    for (const double sign : {1.0, -1.0}) {
      const double speed = valve_speed(sign, force_lb);
      EXPECT_FALSE(check(sign * speed * (1 - 1e-9), force_lb).violates(LimitKind::kValveFlow))
          << force_lb << " " << sign;
      EXPECT_TRUE(check(sign * speed * (1 + 1e-9), force_lb).violates(LimitKind::kValveFlow))
          << force_lb << " " << sign;
    }
  }
  EXPECT_GT(valve_speed(-1.0, 60000.0), valve_speed(1.0, 60000.0));
  // Beyond the supply pressure an extending leg gets no flow; at rest it needs none.
  EXPECT_TRUE(check(1e-6, 160000.0).violates(LimitKind::kValveFlow));
  EXPECT_FALSE(check(0.0, 160000.0).violates(LimitKind::kValveFlow));
  EXPECT_TRUE(check(std::nan(""), 0.0).violates(LimitKind::kValveFlow));
}

TEST(HydraulicLimits, TheLoadPressureIsHeldToTheSupply) {
  const double stall_lb = kExample.piston_area_in2 * kExample.supply_pressure_psi;  // 150,000
  for (const double sign : {1.0, -1.0}) {
    EXPECT_FALSE(check(0.0, sign * stall_lb).violates(LimitKind::kSupplyPressure));
    EXPECT_TRUE(check(0.0, sign * stall_lb * (1 + 1e-12)).violates(LimitKind::kSupplyPressure));
  }
  EXPECT_TRUE(check(0.0, std::nan("")).violates(LimitKind::kSupplyPressure));
  ActuatorLimits limits;
  EXPECT_FALSE(limit_given(limits, LimitKind::kValveFlow));
  EXPECT_TRUE(limits.empty());
  limits.hydraulic = kExample;
  EXPECT_TRUE(limit_given(limits, LimitKind::kValveFlow));
  EXPECT_TRUE(limit_given(limits, LimitKind::kSupplyPressure));
  EXPECT_FALSE(limits.empty());
  EXPECT_EQ(limit_name(LimitKind::kValveFlow), "valve_flow");
  EXPECT_EQ(limit_quantity(LimitKind::kSupplyPressure), "Q");
  limits.hydraulic->valve_gain = 0.0;
  EXPECT_EQ(validate_limits(limits), LimitsError::kHydraulic);
}

TEST(HydraulicLimits, TrajectoryWithAnActuatorTableMarksTheRowsTheValvesCannotFollow) {
  // 0.5 in of heave at 10 Hz, 400 Hz samples: the no-load flow allows 0.55 in at 10 Hz, but
  // near the peaks of speed the legs already push against the platform's inertia.
  std::string csv = "T,EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k <= 200; ++k) {
    const double t = k * 0.0025;
    csv += fmt::format("{},0,0,0,0,0,{}\n", t, 0.5 * std::sin(2 * std::numbers::pi * 10 * t));
  }
  const std::string input = write_file("heave_10hz.csv", csv);
  const std::string config = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";
  const RunResult run =
      run_tmbs("trajectory --input '" + input + "' --config '" + config + "' --format csv");
  ASSERT_EQ(run.status, 1) << run.err;
  const CsvTable table = parse_csv(run.out);
  int marked = 0;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    std::string expected;
    for (int i = 1; i <= 6; ++i) {
      const double rate = table.number(row, fmt::format("LD{}", i));
      const double force = table.number(row, fmt::format("Q{}", i));
      if (std::abs(rate) > valve_speed(rate > 0 ? 1.0 : -1.0, force)) {
        expected += fmt::format("{}LD{}>valve_flow", expected.empty() ? "" : "; ", i);
      }
    }
    EXPECT_EQ(table.text(row, "status"), expected.empty() ? "ok" : expected) << row;
    marked += expected.empty() ? 0 : 1;
  }
  EXPECT_GT(marked, 0);
  const RunResult summary = run_tmbs("trajectory --input '" + input + "' --config '" + config +
                                     "' --summary --format csv");
  const CsvTable rows = parse_csv(summary.out);
  for (std::size_t k = 0; k < rows.rows.size(); ++k) {
    const std::string quantity = rows.text(k, "quantity");
    if (quantity == "LD") {
      EXPECT_EQ(rows.text(k, "checked"), "valve_flow");
      EXPECT_EQ(rows.number(k, "violating_rows"), marked);
    } else if (quantity == "Q") {
      // The supply pressure's bound on the force, A Ps either way.
      EXPECT_EQ(rows.text(k, "checked"), "supply_pressure");
      EXPECT_EQ(rows.number(k, "limit_max"), 150000.0);
      EXPECT_EQ(rows.number(k, "limit_min"), -150000.0);
    } else if (quantity == "all") {
      EXPECT_EQ(rows.text(k, "checked"), "valve_flow,supply_pressure");
    }
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
