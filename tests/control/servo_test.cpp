#include "tmbs/control/servo.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "eigen_testing.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs {
namespace {

constexpr double kPi = 3.14159265358979323846;

Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-0.2, 0.2);
  std::uniform_real_distribution<double> offset(-10.0, 10.0);
  return Pose{Eigen::Vector3d(angle(rng), angle(rng), angle(rng)),
              Eigen::Vector3d(offset(rng), offset(rng), offset(rng))};
}

Eigen::Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

TEST(CommandedMotion, AngularAccelerationIsTheDerivativeOfTheAngularVelocity) {
  std::mt19937 rng(7);  // fixed seed
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d eu0 = random_vector(rng, 0.5);
    const Eigen::Vector3d r = random_vector(rng, 2.0);
    const Eigen::Vector3d q = random_vector(rng, 10.0);
    const auto motion_at = [&](double t) {
      CommandedMotion m = CommandedMotion::at_rest(Pose::neutral());
      m.pose.euler = eu0 + r * t + 0.5 * q * t * t;
      m.euler_rate = r + q * t;
      m.euler_accel = q;
      return m;
    };
    Eigen::Vector3d w;
    Eigen::Vector3d wd;
    commanded_angular_motion(motion_at(0.0), w, wd);
    const double h = 1e-5;
    Eigen::Vector3d w_plus;
    Eigen::Vector3d w_minus;
    Eigen::Vector3d unused;
    commanded_angular_motion(motion_at(h), w_plus, unused);
    commanded_angular_motion(motion_at(-h), w_minus, unused);
    // Central difference: truncation h^2 |w'''| ~ 1e-10 * 1e3, round-off eps |w| / h ~ 1e-10.
    EXPECT_EIGEN_NEAR(wd, (w_plus - w_minus) / (2 * h), 1e-6) << "trial " << trial;
  }
}

ServoParameters hydraulic_example() {
  ServoParameters p;
  p.actuator = ActuatorType::kHydraulic;
  // The textbook values of data/hydraulic-example.toml.
  p.hydraulic = {50.0,   3000.0,   1.0e5,        3000.0,       1.0e-3, 25.0, 100.0,
                 2.0e-5, 150000.0, std::nullopt, std::nullopt, 0.0,    0.0};
  return p;
}

TEST(ServoField, PlatformPartIsTheEquationsOfMotionWithTheAppliedForces) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  std::mt19937 rng(99);  // fixed seed
  for (const ControlScheme scheme : {ControlScheme::kDecoupled, ControlScheme::kDecentralized}) {
    ServoParameters p;
    p.scheme = scheme;
    const ServoController controller = make_servo_controller(geometry, mass, p);
    ASSERT_EQ(controller.status, Status::kOk);
    for (int trial = 0; trial < 20; ++trial) {
      const PlatformState state{random_pose(rng), random_vector(rng, 0.5), random_vector(rng, 5.0)};
      CommandedMotion motion = CommandedMotion::at_rest(random_pose(rng));
      motion.offset_rate = random_vector(rng, 5.0);
      motion.euler_rate = random_vector(rng, 0.5);
      motion.offset_accel = random_vector(rng, 50.0);
      motion.euler_accel = random_vector(rng, 2.0);
      const LengthCommand command = length_command(geometry, mass, p, motion);
      ServoVector x = ServoVector::Zero();
      x.head<kStateSize>() = to_vector(state);
      const ServoEvaluation e = servo_evaluate(geometry, mass, controller, command, x);
      ASSERT_EQ(e.status, Status::kOk);
      const Vector12d reference =
          state_derivative_vector(geometry, mass, p.model, e.force_lb, to_vector(state));
      // The wrench by virtual work (S^T Q) against NETFORCE's sums: forces ~1e5 lb over masses
      // ~2e2 and inertias ~6e4: accelerations ~1e3, equal to ~1e4 eps.
      EXPECT_EIGEN_NEAR(e.derivative.head<kStateSize>(), reference, 1e-8) << "trial " << trial;
      // A platform exactly on its commanded motion has no errors: the decoupled law applies
      // the inverse-dynamics forces, and the platform accelerates as commanded.
      if (scheme == ControlScheme::kDecoupled) {
        ServoVector on = ServoVector::Zero();
        Eigen::Vector3d w;
        Eigen::Vector3d wd;
        commanded_angular_motion(motion, w, wd);
        on.head<kStateSize>() = to_vector(PlatformState{motion.pose, w, motion.offset_rate});
        const ServoEvaluation o = servo_evaluate(geometry, mass, controller, command, on);
        // Lengths ~160 in and rates ~5 in/s recomputed from the same pose: ~1e3 eps.
        EXPECT_LT(o.error.cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT(o.error_rate.cwiseAbs().maxCoeff(), 1e-12);
        // Accelerations: Q ~2e4 lb through cond(S) ~1e2 over m ~2e2: ~1e4 eps of 1e2.
        EXPECT_EIGEN_NEAR(o.derivative.segment<3>(6), wd, 1e-9);
        EXPECT_EIGEN_NEAR(o.derivative.segment<3>(9), motion.offset_accel, 1e-9);
      }
    }
  }
}

/// The eigenvalues of the open loop held by constant hold forces at neutral, by central
/// differences of the core's equations of motion (independent of the servo code).
Eigen::Matrix<std::complex<double>, 12, 1> open_loop_eigenvalues() {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HoldForces hold = hold_forces(geometry, mass, Pose::neutral());
  Eigen::Matrix<double, 12, 12> J;
  for (int j = 0; j < 12; ++j) {
    Vector12d plus = Vector12d::Zero();
    Vector12d minus = Vector12d::Zero();
    plus(j) = 1e-6;
    minus(j) = -1e-6;
    J.col(j) = (state_derivative_vector(geometry, mass, {}, hold.force_lb, plus) -
                state_derivative_vector(geometry, mass, {}, hold.force_lb, minus)) /
               2e-6;
  }
  return Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>>(J).eigenvalues();
}

TEST(ServoLinearization, OpenLoopGrowthRatesAreTheReadmeValues) {
  const auto lambda = open_loop_eigenvalues();
  std::vector<double> rates;
  for (int i = 0; i < 12; ++i) {
    if (lambda(i).real() > 0.0) {
      rates.push_back(lambda(i).real());
    }
  }
  std::sort(rates.begin(), rates.end());
  ASSERT_EQ(rates.size(), 6u);
  const double expected[] = {1.08, 1.54, 1.54, 2.97, 2.97, 4.62};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(rates[i], expected[i], 0.005) << "the README gives two decimals";
  }
}

TEST(ServoLinearization, DecoupledPolesAreTheDesignWithTheWeightHeldAtTheActualPose) {
  // Linearised at rest, the D-weighted law gives each length mode delta L'' = -Kp dL - Kd dL'
  // + mu dL, with mu = lambda^2 an eigenvalue of the open loop's stiffness (the open loop's
  // growth rates above), only where the weight is fed forward at the commanded pose: fed
  // forward at the actual pose, as the law does, its forces follow the pose and take that
  // stiffness away, and every pole is a root of the design s^2 + Kd s + Kp (before, the roots
  // of s^2 + Kd s + Kp - lambda^2: -21.99 +/- 21.96 .. 22.41 i at 5 Hz).
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const auto lambda = open_loop_eigenvalues();
  for (const double frequency : {2.0, 5.0, 10.0}) {
    ServoParameters p;
    p.natural_frequency_hz = frequency;
    const ServoController controller = make_servo_controller(geometry, mass, p);
    const ServoLinearization lin = linearize_servo(geometry, mass, controller, Pose::neutral());
    ASSERT_EQ(lin.status, Status::kOk);
    ASSERT_EQ(lin.size, 12);
    const ServoGains k = controller.gains;
    double shifted = std::numeric_limits<double>::infinity();
    for (int i = 0; i < lin.size; ++i) {
      const std::complex<double> s = lin.poles(i);
      // Central differences of step 1e-6 on fields of ~1e3 per unit: ~1e-6 relative of Kp.
      EXPECT_LT(std::abs(s * s + k.kd * s + k.kp), 1e-5 * k.kp)
          << "pole " << s << " at " << frequency << " Hz";
      EXPECT_LT(s.real(), 0.0);
      for (int j = 0; j < 12; ++j) {
        shifted = std::min(shifted, std::abs(s * s + k.kd * s + k.kp - lambda(j) * lambda(j)));
      }
    }
    // And the poles are not those of the commanded pose's weight: the smallest lambda^2 is
    // 1.08^2, far above the differences' round-off.
    EXPECT_GT(shifted, 1.0) << frequency << " Hz";
  }
}

TEST(ServoLinearization, RestIsAnEquilibriumOfEveryLoop) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  for (const ControlScheme scheme : {ControlScheme::kDecoupled, ControlScheme::kDecentralized}) {
    for (const ActuatorType actuator :
         {ActuatorType::kIdeal, ActuatorType::kLag, ActuatorType::kHydraulic}) {
      for (const bool integral : {false, true}) {
        ServoParameters p = hydraulic_example();
        p.scheme = scheme;
        p.actuator = actuator;
        p.integral = integral;
        const ServoController controller = make_servo_controller(geometry, mass, p);
        const ServoLinearization lin = linearize_servo(geometry, mass, controller, Pose::neutral());
        ASSERT_EQ(lin.status, Status::kOk);
        EXPECT_EQ(lin.size, servo_state_count(p));
        // Round-off of accelerations ~1e3 and pressure rates ~1e5: 1e-8.
        EXPECT_LT(lin.equilibrium_residual, 1e-8);
        if (actuator != ActuatorType::kHydraulic) {
          // Balanced actuators hold neutral exactly: the equilibrium is the rest state.
          EXPECT_EIGEN_NEAR(lin.equilibrium,
                            servo_rest_state(geometry, mass, controller, Pose::neutral()), 1e-9);
        }
      }
    }
  }
}

TEST(ServoParameters, BadValuesAreNamed) {
  ServoParameters p;
  EXPECT_EQ(servo_parameter_problem(p), ServoParameterProblem::kNone);
  p.natural_frequency_hz = 0.0;
  EXPECT_EQ(servo_parameter_problem(p), ServoParameterProblem::kLoopFrequency);
  EXPECT_NE(describe(servo_parameter_problem(p)).find("frequency"), std::string::npos);
  p = ServoParameters{};
  p.force_min_lb = 10.0;
  p.force_max_lb = 5.0;
  EXPECT_EQ(servo_parameter_problem(p), ServoParameterProblem::kForceLimits);
  EXPECT_NE(describe(servo_parameter_problem(p)).find("force limits"), std::string::npos);
  p = ServoParameters{};
  p.actuator = ActuatorType::kHydraulic;  // no table given: all zero
  EXPECT_EQ(servo_parameter_problem(p), ServoParameterProblem::kHydraulicParameters);
  EXPECT_NE(describe(servo_parameter_problem(p)).find("hydraulic"), std::string::npos);
  p = hydraulic_example();
  EXPECT_EQ(servo_parameter_problem(p), ServoParameterProblem::kNone);
}

}  // namespace
}  // namespace tmbs
