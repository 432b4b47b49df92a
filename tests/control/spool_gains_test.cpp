// The hydraulic actuator's spool gains beyond the force loop: the load pressure fed back
// (pressure_feedback, K_dp) and the piston's velocity fed forward (velocity_feedforward, k_v).
// The closed loop's heave poles against the symmetric heave mode linearised here by hand (the
// TMBS's six legs alike under a pure heave: Z, Z', PL, x per leg), with and without the gains;
// zero gains in the [actuator] table leave tmbs's output as it was, byte for byte; bad gains are
// refused.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "cli_support.hpp"
#include "hydraulic_example.hpp"
#include "text_scan.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::cli::testing {
namespace {

const std::string kExample = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";

/// Leg 1 under a pure heave Z [in]: its length, dL/dZ and d2L/dZ2 (the platform's joints HGT + Z
/// above the base's, unrotated).
struct HeaveLeg {
  double length, slope, curvature;
};

HeaveLeg heave_leg(const Geometry& geometry, double z) {
  const Eigen::Vector3d l =
      Eigen::Vector3d(0, 0, geometry.hgt + z) + geometry.p_PoPi_P.col(0) - geometry.p_BoBi_B.col(0);
  const double length = l.norm();
  return {length, l.z() / length, (length * length - l.z() * l.z()) / (length * length * length)};
}

/// The symmetric heave mode of the decoupled loop holding neutral on six alike legs: its four
/// poles [1/s] from the equilibrium (Z0, PL0, x0) found here and the linear equations
///   m Z'' = 6 A s(Z) PL - m g, with s = dL/dZ,
///   PL' = 4 beta / Vt (Kv x sqrt(Ps - PL) - A s Z' - Ctp PL),
///   x' = wv (Kf (Q_cmd - A PL) - K_dp PL + k_v A s Z' / (Kv sqrt(Ps)) - x),
///   Q_cmd = Q_hold(Z) + c(Z) (Kp (L0 - L(Z)) - Kd s Z'), c = m / (6 s^2) (D on equal lengths),
///   Q_hold(Z) = m g / (6 s(Z)), the weight held at the actual pose.
Eigen::Vector4cd heave_poles(const HydraulicParameters& h, const ServoParameters& p) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const double m = mass.mass_dynamics;
  const double wn = 2 * 3.14159265358979323846 * p.natural_frequency_hz;
  const double kp = wn * wn;
  const double kd = 2 * p.damping * wn;
  const double l0 = heave_leg(geometry, 0).length;
  const auto q_hold_of = [&](const HeaveLeg& leg) { return m * mass.gravity / (6 * leg.slope); };
  const auto c_of = [m](const HeaveLeg& leg) { return m / (6 * leg.slope * leg.slope); };
  // The equilibrium's droop Z0 by the secant method on the spool's balance.
  const auto state_at = [&](double z, double& pl, double& x) {
    const HeaveLeg leg = heave_leg(geometry, z);
    pl = m * mass.gravity / (6 * h.piston_area_in2 * leg.slope);
    x = h.leakage_in3_per_s_psi * pl / (h.valve_gain * std::sqrt(h.supply_pressure_psi - pl));
    const double q_cmd = q_hold_of(leg) + c_of(leg) * kp * (l0 - leg.length);
    return h.force_gain_per_lb * (q_cmd - h.piston_area_in2 * pl) -
           h.pressure_feedback_per_psi * pl - x;
  };
  double pl = 0;
  double x = 0;
  double z0 = 0.0;
  double z1 = -1e-3;
  double r0 = state_at(z0, pl, x);
  for (int k = 0; k < 60 && std::abs(z1 - z0) > 1e-15; ++k) {
    const double r1 = state_at(z1, pl, x);
    if (r1 == r0) {
      break;  // converged to round-off
    }
    const double z2 = z1 - r1 * (z1 - z0) / (r1 - r0);
    z0 = z1;
    r0 = r1;
    z1 = z2;
  }
  state_at(z1, pl, x);
  const HeaveLeg leg = heave_leg(geometry, z1);
  const double c = c_of(leg);
  const double dc = -2 * m * leg.curvature / (6 * leg.slope * leg.slope * leg.slope);
  const double dq_hold = -m * mass.gravity * leg.curvature / (6 * leg.slope * leg.slope);
  const double a = h.piston_area_in2;
  const double oil = 4 * h.bulk_modulus_psi / h.total_volume_in3;
  const double drop = std::sqrt(h.supply_pressure_psi - pl);
  const double wv = 2 * 3.14159265358979323846 * h.valve_bandwidth_hz;
  const double kf = h.force_gain_per_lb;
  Eigen::Matrix4d A;                                                // (dZ, dZ', dPL, dx)
  A << 0, 1, 0, 0,                                                  //
      6 * a / m * leg.curvature * pl, 0, 6 * a / m * leg.slope, 0,  //
      0, -oil * a * leg.slope, -oil * (h.valve_gain * x / (2 * drop) + h.leakage_in3_per_s_psi),
      oil * h.valve_gain * drop,
      wv * kf * (dq_hold + dc * kp * (l0 - leg.length) - c * kp * leg.slope),
      wv * (-kf * c * kd * leg.slope + h.velocity_feedforward * a * leg.slope /
                                           (h.valve_gain * std::sqrt(h.supply_pressure_psi))),
      wv * (-kf * a - h.pressure_feedback_per_psi), -wv;
  std::printf("equilibrium: Z0 %.6g in, PL0 %.6g psi, spool %.6g\n", z1, pl, x);
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(A);
  return solver.eigenvalues();
}

TEST(SpoolGains, TheHeavePolesAreTheHandLinearisedMode) {
  const Platform platform = default_platform();
  struct Case {
    double pressure_feedback;
    double velocity_feedforward;
  };
  for (const Case& g : {Case{0.0, 0.0}, Case{2e-4, 0.0}, Case{0.0, 1.0}, Case{5e-4, 0.8}}) {
    ServoParameters p;
    p.actuator = ActuatorType::kHydraulic;
    p.hydraulic = tmbs::testing::example_hydraulics(true);
    p.hydraulic.pressure_feedback_per_psi = g.pressure_feedback;
    p.hydraulic.velocity_feedforward = g.velocity_feedforward;
    const ServoController controller = make_servo_controller(platform.geometry, platform.mass, p);
    const ServoLinearization lin =
        linearize_servo(platform.geometry, platform.mass, controller, Pose::neutral());
    ASSERT_EQ(lin.status, Status::kOk);
    for (const std::complex<double>& s : heave_poles(p.hydraulic, p)) {
      double best = std::numeric_limits<double>::infinity();
      std::complex<double> nearest;
      for (int i = 0; i < lin.size; ++i) {
        if (std::abs(lin.poles(i) - s) < best) {
          best = std::abs(lin.poles(i) - s);
          nearest = lin.poles(i);
        }
      }
      std::printf("K_dp %g, k_v %g: by hand (%.5f, %.5f), linearised (%.5f, %.5f)\n",
                  g.pressure_feedback, g.velocity_feedforward, s.real(), s.imag(), nearest.real(),
                  nearest.imag());
      // The central differences' 1e-6 relative in each derivative, through eigenvalues of a
      // well-separated 4 x 4 block: 1e-5 of |s| (and 1e-6 1/s for the slow pole near -1.5).
      EXPECT_LT(best, 1e-5 * std::abs(s) + 1e-6)
          << g.pressure_feedback << " " << g.velocity_feedforward;
    }
  }
}

/// The example with `lines` added to its [actuator] table (the file's last).
std::string example_with(const std::string& name, const std::string& lines) {
  return write_file(name, read_file(kExample) + lines);
}

TEST(SpoolGains, ZeroGainsLeaveTheOutputAsItWas) {
  const std::string zero =
      example_with("zero-gains.toml", "pressure_feedback = 0.0\nvelocity_feedforward = 0.0\n");
  const std::string gains =
      example_with("gains.toml", "pressure_feedback = 2e-4\nvelocity_feedforward = 1.0\n");
  const std::string run = " servo --actuator hydraulic --step Z,0.5 --end-time 0.2 -f csv";
  const RunResult plain = run_tmbs("--config '" + kExample + "'" + run);
  const RunResult zeros = run_tmbs("--config '" + zero + "'" + run);
  const RunResult given = run_tmbs("--config '" + gains + "'" + run);
  const RunResult options = run_tmbs("--config '" + kExample + "'" + run +
                                     " --pressure-feedback 2e-4 --velocity-feedforward 1");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(zeros.out, plain.out);
  EXPECT_EQ(zeros.err, plain.err);
  EXPECT_NE(given.out, plain.out);
  EXPECT_EQ(options.out, given.out);  // the options give what the table gives
}

TEST(SpoolGains, VelocityFeedforwardRaisesTheHydraulicBandwidth) {
  // The plain force loop makes each leg a damper of A / (Kv sqrt(Ps) Kf) ~ 1800 lb s/in; the
  // velocity fed forward takes it away, and heave's -3 dB point moves toward the design's.
  const std::string base = "hydraulics --config '" + kExample +
                           "' --envelope Z --from 0.5 --to 10 --points 9 --actuator hydraulic";
  const RunResult plain = run_tmbs(base + " -f csv");
  const RunResult fed = run_tmbs(base + " --velocity-feedforward 1 -f csv");
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(fed.status, 0) << fed.err;
  const CsvTable a = parse_csv(plain.out);
  const CsvTable b = parse_csv(fed.out);
  const RunResult ideal = run_tmbs("hydraulics --config '" + kExample +
                                   "' --envelope Z --from 0.5 --to 10 --points 9 -f csv");
  const auto crossing = [](const RunResult& run) {
    const std::optional<std::string> said =
        text_between(run.err, "follows to -3 dB up to ", " Hz, limits above");
    EXPECT_TRUE(said) << run.err;
    return said ? whole_number(*said).value_or(std::nan("")) : std::nan("");
  };
  const double f_plain = crossing(plain);
  const double f_fed = crossing(fed);
  const double f_ideal = crossing(ideal);
  std::printf("-3 dB: plain %.4g Hz, fed forward %.4g Hz, ideal actuators %.4g Hz\n", f_plain,
              f_fed, f_ideal);
  // The damper halves the design's bandwidth; without it the loop reaches the design's or
  // more (the oil column's resonance at 12.8 Hz lifts the gain near 5 Hz).
  EXPECT_LT(f_plain, 0.5 * f_ideal);
  EXPECT_GT(f_fed, 0.9 * f_ideal);
}

TEST(SpoolGains, NegativeOrMisplacedGainsAreRefused) {
  const std::string bad = example_with("bad-gain.toml", "velocity_feedforward = -1.0\n");
  const RunResult table = run_tmbs("--config '" + bad + "' hydraulics");
  EXPECT_EQ(table.status, 2);
  EXPECT_NE(table.err.find("actuator.velocity_feedforward: expected a number >= 0"),
            std::string::npos)
      << table.err;
  const RunResult option = run_tmbs("--config '" + kExample +
                                    "' servo --actuator hydraulic --step Z,1 "
                                    "--pressure-feedback -1");
  EXPECT_EQ(option.status, 2);
  EXPECT_NE(option.err.find("the pressure feedback and the velocity feedforward must be finite "
                            "numbers >= 0"),
            std::string::npos)
      << option.err;
  const RunResult ideal = run_tmbs("servo --step Z,1 --velocity-feedforward 1");
  EXPECT_EQ(ideal.status, 2);
  EXPECT_NE(ideal.err.find("--pressure-feedback and --velocity-feedforward are of the hydraulic "
                           "actuator: give --actuator hydraulic"),
            std::string::npos)
      << ideal.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
