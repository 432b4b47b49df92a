// The servo valve's signed square-root law and the relief valves against their closed forms.

#include <cmath>

#include <gtest/gtest.h>

#include "hydraulic_example.hpp"
#include "tmbs/control/hydraulics.hpp"
#include "tmbs/control/servo.hpp"

namespace tmbs {
namespace {

// One sqrt and two products: within a few ulps of the closed form (1e-15 relative, margin).
constexpr double kRelative = 1e-14;

TEST(ValveLaw, TheFlowIsTheSignedSquareRootOfTheDrop) {
  const HydraulicParameters h = testing::example_hydraulics();
  // Below the supply: Kv x sqrt(Ps - sign(x) PL), either way.
  EXPECT_NEAR(valve_flow(h, 0.5, 1000.0), 12.5 * std::sqrt(2000.0), kRelative * 600);
  EXPECT_NEAR(valve_flow(h, -0.5, -1000.0), -12.5 * std::sqrt(2000.0), kRelative * 600);
  EXPECT_NEAR(valve_flow(h, -0.5, 1000.0), -12.5 * std::sqrt(4000.0), kRelative * 800);
  // Beyond the supply the flow reverses: the piston pushes oil back into the supply line.
  EXPECT_NEAR(valve_flow(h, 0.5, 4000.0), -12.5 * std::sqrt(1000.0), kRelative * 400);
  EXPECT_NEAR(valve_flow(h, -0.5, -4000.0), 12.5 * std::sqrt(1000.0), kRelative * 400);
  // Continuous through the supply pressure and at a closed spool.
  EXPECT_EQ(valve_flow(h, 0.5, 3000.0), 0.0);
  EXPECT_EQ(valve_flow(h, 0.0, 5000.0), 0.0);
}

TEST(ValveLaw, TheReliefHoldsTheLoadPressure) {
  HydraulicParameters h = testing::example_hydraulics();
  EXPECT_EQ(relief_pressure(h), 3000.0);
  EXPECT_EQ(relieved_load_pressure(h, 3500.0), 3000.0);
  EXPECT_EQ(relieved_load_pressure(h, -3500.0), -3000.0);
  EXPECT_EQ(relieved_load_pressure(h, 2999.0), 2999.0);
  h.relief_pressure_psi = 3300.0;
  EXPECT_EQ(relief_pressure(h), 3300.0);
  EXPECT_EQ(relieved_load_pressure(h, 3500.0), 3300.0);
  // Below the relief the oil's rate is the state's; at it, a rate that would raise |PL| is
  // passed by the relief valve, one that lowers it is kept; beyond it the state returns at
  // the spool's bandwidth (2 pi 100 1/s).
  EXPECT_EQ(relieved_pressure_rate(h, 3000.0, 5e4), 5e4);
  EXPECT_EQ(relieved_pressure_rate(h, 3300.0, 5e4), 0.0);
  EXPECT_EQ(relieved_pressure_rate(h, 3300.0, -5e4), -5e4);
  EXPECT_EQ(relieved_pressure_rate(h, -3300.0, -5e4), 0.0);
  EXPECT_EQ(relieved_pressure_rate(h, -3300.0, 5e4), 5e4);
  const double w = 2.0 * std::acos(-1.0) * 100.0;
  EXPECT_NEAR(relieved_pressure_rate(h, 3310.0, 5e4), -10.0 * w, kRelative * 1e4);
  EXPECT_NEAR(relieved_pressure_rate(h, -3310.0, -5e4), 10.0 * w, kRelative * 1e4);
}

TEST(ValveLaw, AReliefBelowTheSupplyIsNoClosedLoop) {
  ServoParameters p;
  p.actuator = ActuatorType::kHydraulic;
  p.hydraulic = testing::example_hydraulics();
  EXPECT_EQ(servo_parameter_problem(p), ServoParameterProblem::kNone);
  p.hydraulic.relief_pressure_psi = 2500.0;
  EXPECT_EQ(servo_parameter_problem(p), ServoParameterProblem::kReliefPressure);
  EXPECT_EQ(describe(servo_parameter_problem(p)),
            "the relief pressure must be a finite number at or above the supply pressure");
}

}  // namespace
}  // namespace tmbs
