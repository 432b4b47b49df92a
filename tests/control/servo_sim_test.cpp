#include "tmbs/sim/servo.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "eigen_testing.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<ServoSample> run(const ServoOptions& options, SimulationResult* result = nullptr) {
  std::vector<ServoSample> samples;
  const SimulationResult r =
      run_servo(default_platform(), options, [&](const ServoSample& s) { samples.push_back(s); });
  if (result != nullptr) {
    *result = r;
  }
  return samples;
}

ServoOptions step(int dof, double amplitude, ControlScheme scheme) {
  ServoOptions options;
  options.servo.scheme = scheme;
  options.command.kind = ServoCommand::Kind::kStep;
  options.command.dof = dof;
  options.command.amplitude = amplitude;
  options.full_report = false;
  return options;
}

ServoParameters hydraulic_example() {
  ServoParameters p;
  p.actuator = ActuatorType::kHydraulic;
  // The textbook values of data/hydraulic-example.toml.
  p.hydraulic = {50.0,   3000.0,   1.0e5,        3000.0,       1.0e-3, 25.0, 100.0,
                 2.0e-5, 150000.0, std::nullopt, std::nullopt, 0.0,    0.0};
  return p;
}

double spread(const Vector6d& v) { return v.maxCoeff() - v.minCoeff(); }

TEST(ServoHeaveStep, SixLengthsStayIdenticalAndZSettles) {
  for (const ControlScheme scheme : {ControlScheme::kDecoupled, ControlScheme::kDecentralized}) {
    for (const bool integral : {false, true}) {
      ServoOptions options = step(5, 1.0, scheme);
      options.servo.integral = integral;
      // The integral's slow pole (near -Ki / Kp = -0.1 wn = -3.1 / s) unwinds what the
      // transient accumulated: e^(-3.1 * 4) ~ 4e-6 of it is left at 4 s.
      options.end_time_s = integral ? 4.0 : 2.0;
      SimulationResult result;
      const std::vector<ServoSample> samples = run(options, &result);
      ASSERT_EQ(result.status, Status::kOk);
      double worst = 0.0;
      for (const ServoSample& s : samples) {
        worst = std::max(worst, spread(s.loop.length));
      }
      const double z_end = samples.back().state.pose.offset.z();
      std::printf("%s%s: max length spread %.3g in, Z(%.0f s) - 1 = %.3g in\n",
                  scheme == ControlScheme::kDecoupled ? "decoupled" : "decentralized",
                  integral ? " + integral" : "", worst, options.end_time_s, z_end - 1.0);
      // Symmetric platform, symmetric command: the lengths differ by round-off only (the
      // joints are computed with sin and cos: ~1e-13 in), never growing (the loop is stable).
      EXPECT_LT(worst, 1e-9);
      if (scheme == ControlScheme::kDecoupled || integral) {
        EXPECT_NEAR(z_end, 1.0, 1e-4);
      } else {
        // Without the integral the weight feedforward at neutral leaves the change of the
        // hold force with Z (about 48 lb/in) to the proportional gain: a steady droop.
        EXPECT_GT(std::abs(z_end - 1.0), 1e-4);
        EXPECT_LT(std::abs(z_end - 1.0), 1e-2);
      }
    }
  }
}

TEST(ServoHeaveStep, DecoupledOvershootAndSettlingAreTheSecondOrderDesign) {
  ServoOptions options = step(5, 1.0, ControlScheme::kDecoupled);
  options.end_time_s = 1.0;
  options.communication_interval_s = 1e-4;
  const std::vector<ServoSample> samples = run(options);
  const double l0 = samples.front().loop.length(0);
  const double l_cmd = samples.front().command.length(0);
  const double dl = l_cmd - l0;
  double peak = 0.0;
  double v_max = 0.0;
  double settle = 0.0;
  for (const ServoSample& s : samples) {
    const double fraction = (s.loop.length(0) - l0) / dl;
    peak = std::max(peak, fraction);
    v_max = std::max(v_max, std::abs(s.state.v_BPo_B.z()));
    if (std::abs(fraction - 1.0) > 0.02) {
      settle = s.time_s;
    }
  }
  const double zeta = options.servo.damping;
  const double wn = 2 * kPi * options.servo.natural_frequency_hz;
  const double kp = wn * wn;
  const double overshoot = std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta));  // 4.6 %
  // The design's own settling time (2 % band), from its closed-form response on a fine grid.
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  double settle_design = 0.0;
  for (double t = 0.0; t < 1.0; t += 1e-6) {
    const double e = std::exp(-zeta * wn * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    if (std::abs(e) > 0.02) {
      settle_design = t;
    }
  }
  // The tolerance: (1) the open loop's heave stiffness mu = k / m (README: k = 6 Q (L^2 -
  // HGT^2) / L^3), which the weight fed forward at the actual pose takes away (at the commanded
  // pose it was subtracted from Kp, raising zeta by zeta mu / (2 Kp)): the overshoot's move by
  // |dOS/dzeta| times that is kept as a bound. (2) The terms quadratic in
  // the velocity (S' [w; v], of order v^2 / L) that the feedforward of a step leaves: relative
  // to the loop's acceleration Kp dL they change the response by at most v_max^2 / (L Kp dL).
  const Platform config = default_platform();
  const HoldForces hold = hold_forces(config.geometry, config.mass, Pose::neutral());
  const double l = hold.actuators.length(0);
  const double h = config.geometry.hgt;
  const double mu =
      6 * hold.force_lb(0) * (l * l - h * h) / (l * l * l) / config.mass.mass_dynamics;
  const double d_overshoot =
      overshoot * kPi / std::pow(1 - zeta * zeta, 1.5) * zeta * mu / (2 * kp);
  const double quadratic = v_max * v_max / (l * kp * dl);
  const double tolerance = d_overshoot + quadratic;
  std::printf(
      "overshoot %.6f %% (design %.6f %%, tolerance %.2g), settling %.4f s (design %.4f "
      "s)\n",
      100 * (peak - 1), 100 * overshoot, tolerance, settle, settle_design);
  EXPECT_NEAR(peak - 1.0, overshoot, tolerance);
  // Settling: the band crossing moves with the same relative perturbations; 2 % of the time
  // and one report interval.
  EXPECT_NEAR(settle, settle_design, 0.02 * settle_design + options.communication_interval_s);
}

TEST(ServoRollStep, DecoupledKeepsTheOtherDegreesOfFreedomStill) {
  double coupling[2][2] = {};  // [scheme][angles, offsets]
  for (const ControlScheme scheme : {ControlScheme::kDecoupled, ControlScheme::kDecentralized}) {
    // EUx = 0.001 rad: small, so that the coupling of the control law (linear in the
    // amplitude) stands out from that of the geometry (lengths along a straight length path
    // are not a straight pose path: quadratic, ~ (0.001 * 100 in)^2 / 160 in = 6e-5 in).
    ServoOptions options = step(0, 0.001, scheme);
    options.end_time_s = 1.0;
    options.communication_interval_s = 1e-3;
    SimulationResult result;
    const std::vector<ServoSample> samples = run(options, &result);
    ASSERT_EQ(result.status, Status::kOk);
    const int k = scheme == ControlScheme::kDecoupled ? 0 : 1;
    for (const ServoSample& s : samples) {
      coupling[k][0] = std::max(
          {coupling[k][0], std::abs(s.state.pose.euler.y()), std::abs(s.state.pose.euler.z())});
      coupling[k][1] = std::max(coupling[k][1], s.state.pose.offset.cwiseAbs().maxCoeff());
    }
    std::printf("%s: roll step 0.001 rad: max |EUy|, |EUz| = %.3g rad, max offset = %.3g in\n",
                k == 0 ? "decoupled" : "decentralized", coupling[k][0], coupling[k][1]);
  }
  EXPECT_LT(coupling[0][0], 1e-4);
  EXPECT_LT(coupling[0][1], 1e-2);
  // The constant diagonal gains leave D's off-diagonal coupling uncompensated.
  EXPECT_GT(coupling[1][0] + coupling[1][1] / 100.0,
            10.0 * (coupling[0][0] + coupling[0][1] / 100.0));
}

/// Poles of an autoregressive fit y[k+n] = sum a_j y[k+j] of a sampled free response.
std::vector<std::complex<double>> identify_poles(const std::vector<double>& y, int order,
                                                 double dt) {
  const int rows = static_cast<int>(y.size()) - order;
  Eigen::MatrixXd A(rows, order);
  Eigen::VectorXd b(rows);
  for (int k = 0; k < rows; ++k) {
    for (int j = 0; j < order; ++j) {
      A(k, j) = y[static_cast<std::size_t>(k + j)];
    }
    b(k) = y[static_cast<std::size_t>(k + order)];
  }
  const Eigen::VectorXd a = A.colPivHouseholderQr().solve(b);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(order, order);
  for (int j = 0; j < order; ++j) {
    companion(0, j) = a(order - 1 - j);
  }
  for (int j = 1; j < order; ++j) {
    companion(j, j - 1) = 1.0;
  }
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(companion).eigenvalues();
  std::vector<std::complex<double>> s;
  for (int j = 0; j < order; ++j) {
    s.push_back(std::log(z(j)) / dt);
  }
  return s;
}

TEST(ServoPoles, LinearisedPolesAreThoseOfASimulatedSmallStep) {
  struct Case {
    const char* name;
    ControlScheme scheme;
    ActuatorType actuator;
    int order;  // poles a heave step excites (the symmetric mode)
  };
  for (const Case& c :
       {Case{"decoupled ideal", ControlScheme::kDecoupled, ActuatorType::kIdeal, 2},
        Case{"decentralized ideal", ControlScheme::kDecentralized, ActuatorType::kIdeal, 2},
        Case{"decoupled lag", ControlScheme::kDecoupled, ActuatorType::kLag, 3}}) {
    ServoOptions options = step(5, 1e-3, c.scheme);
    options.servo.actuator = c.actuator;
    options.end_time_s = 0.3;
    options.communication_interval_s = 2e-3;
    options.relative_tolerance = 1e-13;
    options.absolute_tolerance = 1e-15;
    const std::vector<ServoSample> samples = run(options);
    // The free response toward the new equilibrium, differenced so that a steady error (the
    // decentralized droop) drops out: differences of exponentials have the same poles.
    std::vector<double> y;
    for (std::size_t k = 1; k < samples.size(); ++k) {
      y.push_back(samples[k].loop.error(0) - samples[k - 1].loop.error(0));
    }
    const Platform config = default_platform();
    const ServoController controller =
        make_servo_controller(config.geometry, config.mass, options.servo);
    const ServoLinearization lin =
        linearize_servo(config.geometry, config.mass, controller, Pose::neutral());
    ASSERT_EQ(lin.status, Status::kOk);
    for (const std::complex<double>& s : identify_poles(y, c.order, 2e-3)) {
      double best = std::numeric_limits<double>::infinity();
      std::complex<double> nearest;
      for (int i = 0; i < lin.size; ++i) {
        if (std::abs(lin.poles(i) - s) < best) {
          best = std::abs(lin.poles(i) - s);
          nearest = lin.poles(i);
        }
      }
      std::printf("%s: identified (%.6f, %.6f), linearised (%.6f, %.6f)\n", c.name, s.real(),
                  s.imag(), nearest.real(), nearest.imag());
      // A 1e-3 in step: the nonlinearity (curvature of L(Z), 2.4e-3 / in) changes the poles
      // by ~1e-6 relative; integration error 1e-15 over signals of 1e-6 in at the end: 1e-9.
      // 1e-4 relative leaves room for the finite-difference Jacobian (1e-6 relative).
      EXPECT_LT(best, 1e-4 * std::abs(s)) << c.name;
    }
  }
}

TEST(ServoSaturation, LimitedForcesAreRespectedAndTheStepIsSlowerNotUnstable) {
  double rise[2] = {};
  for (int limited = 0; limited < 2; ++limited) {
    ServoOptions options = step(5, 1.0, ControlScheme::kDecoupled);
    options.end_time_s = 3.0;
    options.communication_interval_s = 1e-3;
    if (limited == 1) {
      options.servo.force_min_lb = 0.0;
      options.servo.force_max_lb = 20000.0;  // the step asks ~50000 lb at first
    }
    SimulationResult result;
    const std::vector<ServoSample> samples = run(options, &result);
    ASSERT_EQ(result.status, Status::kOk);
    double q_max = -1e300;
    double q_min = 1e300;
    for (const ServoSample& s : samples) {
      q_max = std::max(q_max, s.loop.force_lb.maxCoeff());
      q_min = std::min(q_min, s.loop.force_lb.minCoeff());
      if (rise[limited] == 0.0 && s.state.pose.offset.z() >= 0.9) {
        rise[limited] = s.time_s;
      }
    }
    std::printf("%s: forces %.1f .. %.1f lb, 90 %% rise at %.3f s, Z(3 s) = %.6f in\n",
                limited ? "limited 0..20000 lb" : "unlimited", q_min, q_max, rise[limited],
                samples.back().state.pose.offset.z());
    if (limited == 1) {
      EXPECT_GE(q_min, 0.0);
      EXPECT_LE(q_max, 20000.0);
    } else {
      EXPECT_GT(q_max, 20000.0);  // the limit does bind
    }
    EXPECT_NEAR(samples.back().state.pose.offset.z(), 1.0, 1e-4);
  }
  EXPECT_GT(rise[1], 1.5 * rise[0]);
}

TEST(ServoSweep, IdealLoopIsTheSecondOrderDesign) {
  ServoOptions base;
  base.servo.feedforward = Feedforward::kWeight;  // the feedback loop alone
  const double wn = 2 * kPi * base.servo.natural_frequency_hz;
  const double zeta = base.servo.damping;
  const auto design_db = [&](double f) {
    const std::complex<double> s(0.0, 2 * kPi * f);
    return 20 * std::log10(std::abs(wn * wn / (s * s + 2 * zeta * wn * s + wn * wn)));
  };
  SweepOptions low;
  low.from_hz = low.to_hz = 0.1;
  low.points = 1;
  const SweepResult at_low = sweep(default_platform(), base, low);
  ASSERT_EQ(at_low.status, Status::kOk);
  std::printf("0.1 Hz: gain %.5f dB, phase %.4f deg\n", at_low.points[0].gain_db,
              at_low.points[0].phase_deg);
  EXPECT_NEAR(at_low.points[0].gain_db, 0.0, 0.1);

  SweepOptions high;
  high.from_hz = 50.0;
  high.to_hz = 100.0;
  high.points = 2;
  const SweepResult rolloff = sweep(default_platform(), base, high);
  ASSERT_EQ(rolloff.status, Status::kOk);
  const double slope =
      (rolloff.points[1].gain_db - rolloff.points[0].gain_db) / std::log10(100.0 / 50.0);
  std::printf("50 Hz %.3f dB (design %.3f), 100 Hz %.3f dB (design %.3f): %.3f dB/decade\n",
              rolloff.points[0].gain_db, design_db(50), rolloff.points[1].gain_db, design_db(100),
              slope);
  // The design itself rolls off at 39.8 dB/decade between 50 and 100 Hz.
  EXPECT_NEAR(slope, -40.0, 1.0);
  // The loop is the design up to the open loop's stiffness mu / Kp ~ 1e-3: 0.1 dB.
  EXPECT_NEAR(rolloff.points[0].gain_db, design_db(50), 0.1);
  EXPECT_NEAR(rolloff.points[1].gain_db, design_db(100), 0.1);

  SweepOptions around;
  around.from_hz = 4.0;
  around.to_hz = 6.5;
  around.points = 11;
  const SweepResult bw = sweep(default_platform(), base, around);
  ASSERT_EQ(bw.status, Status::kOk);
  const double a = 1 - 2 * zeta * zeta;
  const double design_bw = base.servo.natural_frequency_hz * std::sqrt(a + std::sqrt(a * a + 1));
  std::printf("-3 dB bandwidth %.4f Hz (design %.4f Hz)\n", bw.bandwidth_hz, design_bw);
  // Log interpolation between points 5 % apart where the gain curves: 1 %.
  EXPECT_NEAR(bw.bandwidth_hz, design_bw, 0.01 * design_bw);
  // Heave alone: the other degrees of freedom stay at round-off.
  for (int j = 0; j < 5; ++j) {
    EXPECT_LT(bw.points[5].response_db[static_cast<std::size_t>(j)], -150.0)
        << kDofNames[static_cast<std::size_t>(j)];
  }
}

TEST(ServoHydraulic, DecentralizedLoopsDivergeFromIdenticalLengths) {
  // The report's section 5.10.1: equal commands, equal responses at first, then the actuators
  // part and the run goes unstable. With the example hydraulics the decentralized loops have
  // poles in the right half plane that a symmetric step excites only through round-off.
  const Platform config = default_platform();
  ServoOptions options = step(5, 1.0, ControlScheme::kDecentralized);
  options.servo = hydraulic_example();
  options.servo.scheme = ControlScheme::kDecentralized;
  const ServoController controller =
      make_servo_controller(config.geometry, config.mass, options.servo);
  const ServoLinearization lin =
      linearize_servo(config.geometry, config.mass, controller, Pose::neutral());
  ASSERT_EQ(lin.status, Status::kOk);
  const double growth = lin.poles(lin.size - 1).real();
  EXPECT_GT(growth, 0.0);
  options.end_time_s = 3.0;
  options.communication_interval_s = 1e-3;
  SimulationResult result;
  const std::vector<ServoSample> samples = run(options, &result);
  double early = 0.0;
  double late = 0.0;
  for (const ServoSample& s : samples) {
    (s.time_s <= 0.1 ? early : late) =
        std::max(s.time_s <= 0.1 ? early : late, spread(s.loop.length));
  }
  std::printf(
      "decentralized hydraulic: growth rate %.3f 1/s; length spread %.3g in up to "
      "0.1 s, %.3g in later; stopped: %s\n",
      growth, early, late, result.status == Status::kOk ? "no" : "yes");
  EXPECT_LT(early, 1e-9);
  EXPECT_GT(late, 1e-3);

  // The decoupled law with the same hydraulics is stable and settles.
  options.servo.scheme = ControlScheme::kDecoupled;
  const std::vector<ServoSample> decoupled = run(options, &result);
  ASSERT_EQ(result.status, Status::kOk);
  double worst = 0.0;
  for (const ServoSample& s : decoupled) {
    worst = std::max(worst, spread(s.loop.length));
  }
  std::printf("decoupled hydraulic: spread %.3g in, Z(3 s) = %.6f in\n", worst,
              decoupled.back().state.pose.offset.z());
  EXPECT_LT(worst, 1e-9);
  // The leakage needs a steady force error (the spool that passes it, over Kf: ~12 lb) which
  // the position gain D Kp (~5e4 lb/in) holds with ~3e-4 in; the slow poles near -1.5 / s
  // leave at most e^-4.5 ~ 1 % of the step at 3 s.
  EXPECT_NEAR(decoupled.back().state.pose.offset.z(), 1.0, 1e-2);
}

}  // namespace
}  // namespace tmbs::sim
