// What hydraulics it takes to run a sine (size_hydraulics, `tmbs hydraulics --size`): the sized
// cylinders, valves and supply, put back into the envelope with the supply derated to the
// sizing's margins (the force at two thirds of it, the flow through the third left), reach the
// amplitude exactly (the stroke at it or above: at it where the sine needs more than the given
// cylinders' stroke and there is no dead volume), the chambers hold the swept volume and the
// dead volume, and their oil-column
// modes, computed here again from S^T diag(k) S against diag(I, m) with each leg's stiffness
// written out, put the lowest at the asked multiple of the frequency or above; over generated
// degrees of freedom, amplitudes, frequencies and poses. Then the command's row and its
// refusals.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "cli_support.hpp"
#include "hydraulic_example.hpp"
#include "random_poses.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/control/hydraulic_sizing.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::cli::testing {
namespace {

/// The lowest oil-column mode [Hz] of a platform on legs of stiffness beta A^2 (1/V1 + 1/V2),
/// V1,2 = Vt/2 +- A (L - L_mid): the generalised eigenproblem K phi = w^2 M phi written out.
double lowest_mode_hz(const Geometry& geometry, const MassProperties& mass,
                      const HydraulicParameters& h, const Pose& pose) {
  const ActuatorState state = actuator_state(geometry, pose);
  const Vector6d piston = state.length - mid_stroke_lengths(geometry, h);
  Vector6d k;
  for (int i = 0; i < 6; ++i) {
    const double v1 = h.total_volume_in3 / 2 + h.piston_area_in2 * piston(i);
    const double v2 = h.total_volume_in3 / 2 - h.piston_area_in2 * piston(i);
    k(i) = h.bulk_modulus_psi * h.piston_area_in2 * h.piston_area_in2 * (1 / v1 + 1 / v2);
  }
  const Matrix6d S = rate_matrix(geometry, state);
  const Matrix6d K = S.transpose() * k.asDiagonal() * S;
  Vector6d m;
  m << mass.inertia_P, Eigen::Vector3d::Constant(mass.mass_dynamics);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix6d> solver(K, Matrix6d(m.asDiagonal()));
  return std::sqrt(solver.eigenvalues().minCoeff()) / (2 * std::numbers::pi);
}

TEST(HydraulicSizing, TheSizedHydraulicsReachTheAmplitudeWithTheModeAboveTheFrequency) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HydraulicParameters long_stroke = tmbs::testing::example_hydraulics();  // 30 in
  HydraulicParameters short_stroke = long_stroke;
  short_stroke.total_volume_in3 = 2.0 * short_stroke.piston_area_in2 * 0.05;  // 0.05 in
  std::mt19937_64 generator(test_seed());
  std::uniform_int_distribution<int> dof_of(0, 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Pose> poses = random_poses(20, test_seed() + 1, 0.1, 5.0);
  poses.front() = Pose::neutral();
  int oil_bound = 0;
  int force_bound = 0;
  int stroke_bound = 0;
  for (std::size_t case_index = 0; case_index < poses.size(); ++case_index) {
    const Pose& pose = poses[case_index];
    const HydraulicParameters& given = case_index % 2 == 0 ? long_stroke : short_stroke;
    const int dof = dof_of(generator);
    // Amplitudes of 0.001 to 0.02 rad or 0.05 to 2 in, frequencies of 1 to 20 Hz.
    const double amplitude = (dof < 3 ? 0.02 : 2.0) * std::pow(0.025, unit(generator));
    const double frequency_hz = std::pow(20.0, unit(generator));
    const double ratio = 2.0 + 2.0 * unit(generator);
    const double dead_ratio = case_index % 3 == 0 ? 0.0 : 0.5 * unit(generator);
    const HydraulicSizing sizing = size_hydraulics(geometry, mass, given, pose, dof, amplitude,
                                                   frequency_hz, ratio, dead_ratio);
    ASSERT_EQ(sizing.status, Status::kOk) << dof << " " << amplitude << " " << frequency_hz;
    const SineEnvelope reached =
        sine_envelope(geometry, mass, sizing.hydraulic, pose, frequency_hz);
    ASSERT_EQ(reached.status, Status::kOk);
    // The sized supply keeps a margin: the leg's force at two thirds of it, the leg's speed
    // through the valve at the third left. The envelope of the supply derated to those shares
    // reaches the amplitude exactly (the same products and quotients in another order, 1e-12
    // relative), the full supply's at it or above.
    HydraulicParameters at_force = sizing.hydraulic;
    at_force.supply_pressure_psi *= kSizingLoadPressureShare;
    HydraulicParameters at_flow = sizing.hydraulic;
    at_flow.supply_pressure_psi *= 1.0 - kSizingLoadPressureShare;
    const SineEnvelope force_reached = sine_envelope(geometry, mass, at_force, pose, frequency_hz);
    const SineEnvelope flow_reached = sine_envelope(geometry, mass, at_flow, pose, frequency_hz);
    ASSERT_EQ(force_reached.status, Status::kOk);
    ASSERT_EQ(flow_reached.status, Status::kOk);
    const double tolerance = 1e-12 * amplitude;
    EXPECT_GE(reached.amplitude(dof), amplitude - tolerance);
    EXPECT_GE(reached.stroke_amplitude(dof), amplitude - tolerance);
    const double given_half_stroke = given.total_volume_in3 / (2 * given.piston_area_in2);
    EXPECT_GE(sizing.leg_stroke_in, given_half_stroke);
    if (sizing.leg_stroke_in > given_half_stroke) {
      ++stroke_bound;
      if (dead_ratio == 0.0) {  // the envelope counts Vt / (2 A) as the cylinder's room
        EXPECT_NEAR(reached.stroke_amplitude(dof), amplitude, tolerance);
      }
    }
    EXPECT_NEAR(flow_reached.flow_amplitude(dof), amplitude, tolerance);
    EXPECT_NEAR(force_reached.force_amplitude(dof), amplitude, tolerance);
    // The chambers: the swept volume and the dead volume's share of it again.
    const double swept = 2.0 * sizing.hydraulic.piston_area_in2 * sizing.leg_stroke_in;
    EXPECT_NEAR(sizing.hydraulic.total_volume_in3, swept * (1.0 + dead_ratio), 1e-12 * swept);
    EXPECT_NEAR(sizing.dead_volume_in3, swept * dead_ratio, 1e-9 * swept);
    // The modes (the eigensolver's round-off: 1e-10 relative) at the ratio or above, at it
    // where the oil columns set the area; the supply at the given one or below, at it where
    // the force set the area.
    const double mode_hz = lowest_mode_hz(geometry, mass, sizing.hydraulic, pose);
    EXPECT_NEAR(sizing.lowest_mode_hz, mode_hz, 1e-10 * mode_hz);
    EXPECT_GE(mode_hz, ratio * frequency_hz * (1 - 1e-10));
    EXPECT_LE(sizing.hydraulic.supply_pressure_psi, given.supply_pressure_psi * (1 + 1e-15));
    if (sizing.area_bound == AreaBound::kOilColumn) {
      ++oil_bound;
      EXPECT_NEAR(mode_hz, ratio * frequency_hz, 1e-10 * mode_hz);
    } else {
      ++force_bound;
      EXPECT_NEAR(sizing.hydraulic.supply_pressure_psi, given.supply_pressure_psi, 1e-9);
      EXPECT_NEAR(sizing.hydraulic.piston_area_in2 * sizing.hydraulic.supply_pressure_psi,
                  sizing.leg_force_lb / kSizingLoadPressureShare, 1e-9 * sizing.leg_force_lb);
    }
    // What the file gives that the sizing keeps.
    EXPECT_EQ(sizing.hydraulic.bulk_modulus_psi, given.bulk_modulus_psi);
    EXPECT_EQ(sizing.hydraulic.valve_bandwidth_hz, given.valve_bandwidth_hz);
  }
  // The generated cases meet both bounds of the area, and the stroke's.
  EXPECT_GT(oil_bound, 0);
  EXPECT_GT(force_bound, 0);
  EXPECT_GT(stroke_bound, 0);
}

TEST(HydraulicSizing, StrokeLimitsTooNarrowAndBadNumbersAreRefused) {
  Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HydraulicParameters given = tmbs::testing::example_hydraulics();
  const double neutral = actuator_state(geometry, Pose::neutral()).length(0);
  geometry.stroke = StrokeLimits{neutral - 1.0, neutral + 1.0};
  EXPECT_EQ(size_hydraulics(geometry, mass, given, Pose::neutral(), 5, 2.0, 1.0).status,
            Status::kOutsideStroke);
  EXPECT_EQ(size_hydraulics(geometry, mass, given, Pose::neutral(), 5, 0.5, 1.0).status,
            Status::kOk);
  for (const auto& [dof, amplitude, f_hz] :
       {std::tuple{6, 1.0, 1.0}, std::tuple{5, 0.0, 1.0}, std::tuple{5, 1.0, -1.0}}) {
    EXPECT_EQ(size_hydraulics(geometry, mass, given, Pose::neutral(), dof, amplitude, f_hz).status,
              Status::kInvalidArgument);
  }
}

TEST(HydraulicSizing, TheCommandPrintsTheSizingAndRefusesBadSettings) {
  const std::string config = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";
  const RunResult run = run_tmbs("hydraulics --config '" + config + "' --size Z,1,10 --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 1u);
  // The file's platform and [actuator] table.
  const Result<Platform> platform = config::load_config_file(config);
  ASSERT_TRUE(platform) << platform.message();
  const HydraulicSizing sizing =
      size_hydraulics(platform->geometry, platform->mass, tmbs::testing::example_hydraulics(),
                      Pose::neutral(), 5, 1.0, 10.0);
  ASSERT_EQ(sizing.status, Status::kOk);
  // CSV: shortest round-trip numbers, so the same doubles.
  EXPECT_EQ(table.number(0, "piston_area"), sizing.hydraulic.piston_area_in2);
  EXPECT_EQ(table.number(0, "supply_pressure"), sizing.hydraulic.supply_pressure_psi);
  EXPECT_EQ(table.number(0, "valve_gain"), sizing.hydraulic.valve_gain);
  EXPECT_EQ(table.number(0, "total_volume"), sizing.hydraulic.total_volume_in3);
  EXPECT_EQ(table.number(0, "lowest_mode"), sizing.lowest_mode_hz);
  EXPECT_EQ(table.text(0, "area_set_by"),
            sizing.area_bound == AreaBound::kForce ? "force" : "oil column");
  EXPECT_EQ(table.text(0, "status"), "ok");
  EXPECT_NE(run.err.find("Z 1 in at 10 Hz takes pistons of"), std::string::npos) << run.err;
  for (const auto& [options, message] :
       {std::pair{"--size Q,1,10", "Q"}, std::pair{"--size Z,1", "--size"},
        std::pair{"--size Z,-1,10", "--size needs a positive AMPLITUDE"},
        std::pair{"--size Z,1,10 --mode-ratio 0", "--mode-ratio must be a positive number"},
        std::pair{"--size Z,1,10 --at 10", "--size is of one pose"}}) {
    const RunResult bad = run_tmbs("hydraulics --config '" + config + "' " + options);
    EXPECT_EQ(bad.status, 2) << options;
    EXPECT_NE(bad.err.find(message), std::string::npos) << bad.err;
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
