#include "tmbs/motion/inverse_dynamics.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "analytic_motion.hpp"
#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/kinematics/euler.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs {
namespace {

using testing::AnalyticMotion;

/// A random state inside the TMBS workspace with rates of a fast motion.
PlatformState random_state(std::mt19937_64& generator) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  PlatformState state;
  state.pose.euler = 0.3 * Eigen::Vector3d(unit(generator), unit(generator), unit(generator));
  state.pose.offset = 20.0 * Eigen::Vector3d(unit(generator), unit(generator), unit(generator));
  state.w_BP_P = 1.5 * Eigen::Vector3d(unit(generator), unit(generator), unit(generator));
  state.v_BPo_B = 40.0 * Eigen::Vector3d(unit(generator), unit(generator), unit(generator));
  return state;
}

TEST(InverseDynamics, GivesBackTheForcesOfTheForwardDynamics) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  std::mt19937_64 generator(testing::test_seed());
  std::uniform_real_distribution<double> force(-40000.0, 60000.0);
  for (const bool gyroscopic : {true, false}) {
    const DynamicsModel model{gyroscopic};
    for (int trial = 0; trial < 200; ++trial) {
      const PlatformState state = random_state(generator);
      Vector6d q;
      for (int i = 0; i < kActuatorCount; ++i) {
        q(i) = force(generator);
      }
      // Eq 77-79 forward: the accelerations these forces give.
      const StateDerivative forward = state_derivative(geometry, mass, model, q, state);
      PlatformMotion motion{state.pose, state.w_BP_P, state.v_BPo_B, forward.wd_BP_P,
                            forward.a_BPo_B};
      const InverseDynamicsResult inverse = inverse_dynamics(geometry, mass, model, motion);
      ASSERT_EQ(inverse.status, Status::kOk);
      // Two solves with W (cond_1 up to ~1e3) of forces of 6e4 lb: 1e3 * 1e-16 * 6e4 ~ 1e-8 lb.
      EXPECT_EIGEN_NEAR(inverse.force_lb, q, 1e-7) << "gyroscopic " << gyroscopic;
    }
  }
}

TEST(InverseDynamics, IsHoldAtRestAtAnyPose) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  for (const Pose& pose : testing::random_poses(200, testing::test_seed())) {
    const HoldForces hold = hold_forces(geometry, mass, pose);
    const InverseDynamicsResult inverse =
        inverse_dynamics(geometry, mass, DynamicsModel{}, PlatformMotion::at_rest(pose));
    ASSERT_EQ(hold.status, Status::kOk);
    ASSERT_EQ(inverse.status, Status::kOk);
    // The same right-hand side through the same LU: they agree to a few ulps of 2e4 lb.
    EXPECT_EIGEN_NEAR(inverse.force_lb, hold.force_lb, 1e-9);
    EXPECT_EIGEN_NEAR(inverse.rates.length_rate, Vector6d::Zero(), 0.0);
    EXPECT_EIGEN_NEAR(inverse.rates.length_accel, Vector6d::Zero(), 0.0);
  }
}

TEST(InverseDynamics, ForcesSatisfyNewtonEulerThroughTheActuatorWrench) {
  // Independent of W: platform_wrench sums Q_i UL_i and Pp_i x (R^T Q_i UL_i) (Eq 11-15).
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const AnalyticMotion path;
  for (double t = 0.0; t < 5.0; t += 0.37) {
    const PlatformMotion motion = path.at(t);
    const InverseDynamicsResult inverse = inverse_dynamics(geometry, mass, DynamicsModel{}, motion);
    ASSERT_EQ(inverse.status, Status::kOk);
    const PlatformWrench wrench = platform_wrench(geometry, inverse.actuators, inverse.force_lb);
    const Eigen::Vector3d force_B =
        net_force_with_weight_B(wrench, mass.mass_dynamics, mass.gravity);
    // Newton (Eq 77): m A = FORCE; residual ~ cond * eps * |Q| * 6 ~ 1e3 * 2e-16 * 1e5 lb.
    EXPECT_EIGEN_NEAR(force_B, mass.mass_dynamics * motion.a_BPo_B, 1e-7);
    // Euler (Eq 78): TORQ_x = Ix w'x - (Iy - Iz) wy wz, ...; moment arms of 1e2 in.
    const Eigen::Vector3d& I = mass.inertia_P;
    const Eigen::Vector3d& w = motion.w_BP_P;
    const Eigen::Vector3d& wd = motion.wd_BP_P;
    const Eigen::Vector3d euler_torque(I.x() * wd.x() - (I.y() - I.z()) * w.y() * w.z(),
                                       I.y() * wd.y() - (I.z() - I.x()) * w.z() * w.x(),
                                       I.z() * wd.z() - (I.x() - I.y()) * w.x() * w.y());
    EXPECT_EIGEN_NEAR(wrench.net_torque_P, euler_torque, 1e-5);
  }
}

/// The fourth-order central differences of f at t with step h (error h^4 f^(5) / 30).
template <typename F>
double first_difference(const F& f, double t, double h) {
  return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h);
}
template <typename F>
double second_difference(const F& f, double t, double h) {
  return (-f(t - 2 * h) + 16 * f(t - h) - 30 * f(t) + 16 * f(t + h) - f(t + 2 * h)) / (12 * h * h);
}

TEST(ActuatorAccelerations, AreTheTimeDerivativesOfTheLengths) {
  const Geometry geometry = tmbs_geometry();
  const AnalyticMotion path;
  // The closed-form w of the motion is Eq 83 as the core computes it.
  for (double t = 0.0; t < 4.0; t += 0.29) {
    const PlatformMotion motion = path.at(t);
    EXPECT_EIGEN_NEAR(
        motion.w_BP_P,
        angular_velocity_from_euler_rates(path.value(t).head<3>(), path.rate(t).head<3>()), 1e-15);
  }
  for (double t = 0.05; t < 4.0; t += 0.31) {
    const PlatformMotion motion = path.at(t);
    const ActuatorAccelerations rates =
        actuator_accelerations(geometry, actuator_state(geometry, motion.pose), motion);
    for (int i = 0; i < kActuatorCount; ++i) {
      const auto length = [&](double s) {
        return actuator_lengths(geometry, Pose::from_vector(path.value(s)))(i);
      };
      const double h = 1e-2;
      // Differences of lengths ~160 in: truncation h^4 |L^(5)| / 30 ~ 1e-8 * 1e2, round-off
      // eps * 160 / h^2 ~ 4e-10 in/s^2; both well below 1e-5.
      EXPECT_NEAR(rates.length_rate(i), first_difference(length, t, h), 1e-6)
          << "t " << t << " actuator " << i + 1;
      EXPECT_NEAR(rates.length_accel(i), second_difference(length, t, h), 1e-5)
          << "t " << t << " actuator " << i + 1;
    }
  }
}

TEST(ActuatorAccelerations, RatesAreEq23ThroughS) {
  const Geometry geometry = tmbs_geometry();
  const AnalyticMotion path;
  for (double t = 0.0; t < 3.0; t += 0.41) {
    const PlatformMotion motion = path.at(t);
    const ActuatorState state = actuator_state(geometry, motion.pose);
    const ActuatorRates reference = actuator_rates(geometry, state, motion.w_BP_P, motion.v_BPo_B);
    const ActuatorAccelerations rates = actuator_accelerations(geometry, state, motion);
    // The same Eq 19-20, written twice: a few ulps of ~50 in/s.
    EXPECT_EIGEN_NEAR(rates.length_rate, reference.length_rate, 1e-12);
    EXPECT_EIGEN_NEAR(rates.v_BPi_B, reference.v_BPi_B, 1e-12);
  }
}

TEST(InverseDynamics, PowerOfTheActuatorsIsTheRateOfEnergy) {
  // sum Q_i LD_i = d/dt (1/2 w.I w + 1/2 m V^2 + m g Z), with the gyroscopic terms (Eq 78).
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const AnalyticMotion path;
  const auto energy = [&](double s) {
    const PlatformMotion m = path.at(s);
    return kinetic_energy(mass, PlatformState{m.pose, m.w_BP_P, m.v_BPo_B}) +
           potential_energy(mass, m.pose);
  };
  for (double t = 0.1; t < 5.0; t += 0.23) {
    const InverseDynamicsResult inverse =
        inverse_dynamics(geometry, mass, DynamicsModel{}, path.at(t));
    ASSERT_EQ(inverse.status, Status::kOk);
    const double power = inverse.power_in_lb_s.sum();
    const double h = 1e-3;
    // Energy ~ 1e6 in lb with frequencies up to 3.1 rad/s: truncation h^4 |E^(5)| / 30 ~
    // 1e-12 / 30 * 1e6 * 3.1^5 ~ 1e-5 in lb/s, round-off eps * 1e6 / h ~ 2e-7; 1e-7 relative
    // of the largest power term (~1e5..1e6) is above both and far below the power of any
    // missing term (I w' . w alone is ~1e4 in lb/s; w x (I w) does no work).
    const double scale = inverse.power_in_lb_s.cwiseAbs().maxCoeff();
    EXPECT_NEAR(power, first_difference(energy, t, h), 1e-7 * scale) << "t " << t;
  }
}

TEST(InverseDynamics, GyroscopicTermsChangeTheForcesByTheirWrench) {
  // Eq 79 drops w x (I w): its forces differ from Eq 78's by W^-1 [0; w x I w], so the
  // gyroscopic option reaches the solve.
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const AnalyticMotion path;
  const PlatformMotion motion = path.at(1.0);
  const InverseDynamicsResult with = inverse_dynamics(geometry, mass, DynamicsModel{true}, motion);
  const InverseDynamicsResult without =
      inverse_dynamics(geometry, mass, DynamicsModel{false}, motion);
  const Vector6d gyro_wrench = (Vector6d() << Eigen::Vector3d::Zero(),
                                motion.w_BP_P.cross(mass.inertia_P.cwiseProduct(motion.w_BP_P)))
                                   .finished();
  const Matrix6d W = wrench_matrix(geometry, with.actuators);
  // W (Q_78 - Q_79) = [0; w x I w], to round-off of 6e4 lb forces through W.
  EXPECT_EIGEN_NEAR(W * (with.force_lb - without.force_lb), gyro_wrench, 1e-7);
  EXPECT_GT(gyro_wrench.norm(), 1e3);  // the motion is fast enough for the terms to matter
}

TEST(InverseDynamics, RefusesNonFiniteAndBelowBase) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  PlatformMotion motion = PlatformMotion::at_rest(Pose::neutral());
  motion.wd_BP_P.y() = std::numeric_limits<double>::quiet_NaN();
  InverseDynamicsResult result = inverse_dynamics(geometry, mass, DynamicsModel{}, motion);
  EXPECT_EQ(result.status, Status::kNonFinite);
  EXPECT_TRUE(result.force_lb.array().isNaN().all());
  motion = PlatformMotion::at_rest(Pose::neutral());
  motion.pose.offset.z() = -geometry.hgt;
  result = inverse_dynamics(geometry, mass, DynamicsModel{}, motion);
  EXPECT_EQ(result.status, Status::kBelowBase);
  EXPECT_TRUE(result.force_lb.array().isNaN().all());
}

TEST(InverseDynamics, RefusesASingularWrenchMap) {
  // EUz = 90 deg makes S (and so W) singular for the TMBS (see the README's Bad input).
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const Pose pose{Eigen::Vector3d(0.0, 0.0, 1.5707963267948966), Eigen::Vector3d::Zero()};
  const InverseDynamicsResult result =
      inverse_dynamics(geometry, mass, DynamicsModel{}, PlatformMotion::at_rest(pose));
  EXPECT_EQ(result.status, Status::kSingularMatrix);
  EXPECT_TRUE(result.force_lb.array().isNaN().all());
}

}  // namespace
}  // namespace tmbs
