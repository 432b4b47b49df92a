#include "tmbs/motion/dynamics.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "eigen_testing.hpp"
#include "tmbs/kinematics/euler.hpp"
#include "tmbs/kinematics/statics.hpp"

namespace tmbs {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Random poses well inside the TMBS workspace, from a fixed seed the test prints.
Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  std::uniform_real_distribution<double> offset(-15.0, 15.0);
  return Pose{Eigen::Vector3d(angle(rng), angle(rng), angle(rng)),
              Eigen::Vector3d(offset(rng), offset(rng), offset(rng))};
}

TEST(Hold, NeutralPoseNeedsSixEqualForcesThatCarryTheWeight) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HoldForces hold = hold_forces(geometry, mass, Pose::neutral());
  ASSERT_EQ(hold.status, Status::kOk);
  // By symmetry each actuator carries a sixth of the weight along its axis: 6 Q HGT / L = m g,
  // with L the neutral length (joints in the planes z = 0 of B and P).
  const double length = hold.actuators.length(0);
  const double expected = mass.mass_dynamics * mass.gravity * length / (6.0 * geometry.hgt);
  for (int i = 0; i < kActuatorCount; ++i) {
    // The LU solve of W (1/rcond ~ 1e2) loses a few hundred ulps of 15735 lb at most.
    EXPECT_NEAR(hold.force_lb(i), expected, 1e-9) << "actuator " << i + 1;
    // The figure of the specification, 15735.37, is rounded to 0.01 lb.
    EXPECT_NEAR(hold.force_lb(i), 15735.37, 0.005) << "actuator " << i + 1;
  }
  EXPECT_NEAR(length, 160.00329, 5e-6);  // the neutral length, rounded to 1e-5 in
}

TEST(Hold, HoldingForcesLeaveTheStateDerivativeZeroAtRandomPoses) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const unsigned seed = 20261212;
  std::mt19937 rng(seed);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose pose = random_pose(rng);
    const HoldForces hold = hold_forces(geometry, mass, pose);
    ASSERT_EQ(hold.status, Status::kOk);
    // platform_wrench (Eq 11-15) is computed apart from the wrench matrix W that was solved.
    const StateDerivative derivative = state_derivative(
        geometry, mass, DynamicsModel{}, hold.force_lb, PlatformState::at_rest(pose));
    // Residual force ~ cond(W) eps |Q| ~ 1e3 * 2e-16 * 1e5 lb -> / 192 lb s^2/in: < 1e-10.
    EXPECT_EIGEN_NEAR(derivative.a_BPo_B, Eigen::Vector3d::Zero(), 1e-9);
    // Residual torque ~ 1e3 * 2e-16 * 100 in * 1e5 lb -> / 59000 in lb s^2: < 1e-10.
    EXPECT_EIGEN_NEAR(derivative.wd_BP_P, Eigen::Vector3d::Zero(), 1e-9);
    EXPECT_EIGEN_NEAR(derivative.euler_rate, Eigen::Vector3d::Zero(), 0.0);
    EXPECT_EIGEN_NEAR(derivative.v_BPo_B, Eigen::Vector3d::Zero(), 0.0);
  }
}

TEST(Hold, VerticalStiffnessOfConstantForcesIsThatOfTheLegGeometry) {
  // Lifting the platform by dZ tilts each leg toward the vertical: the lift 6 Q h / L grows by
  // 6 Q (L^2 - h^2) / L^3 dZ (h = HGT + Z, L^2 = r^2 + h^2 with r fixed). Constant forces
  // therefore push the platform away from rest: Z'' = k Z / m with this k > 0.
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HoldForces hold = hold_forces(geometry, mass, Pose::neutral());
  const double q = hold.force_lb(0);
  const double length = hold.actuators.length(0);
  const double h = geometry.hgt;
  const double stiffness = 6.0 * q * (length * length - h * h) / std::pow(length, 3);
  const double dz = 1e-4;
  Pose up = Pose::neutral();
  Pose down = Pose::neutral();
  up.offset.z() = dz;
  down.offset.z() = -dz;
  const auto az = [&](const Pose& pose) {
    return state_derivative(geometry, mass, DynamicsModel{}, hold.force_lb,
                            PlatformState::at_rest(pose))
        .a_BPo_B.z();
  };
  const double slope = (az(up) - az(down)) / (2.0 * dz);
  // Central difference: error dz^2 / 6 times the third derivative (~1e-9 relative), plus
  // round-off 1e-13 in/s^2 / 1e-4 in; 1e-6 relative covers both.
  EXPECT_NEAR(slope, stiffness / mass.mass_dynamics, 1e-6 * stiffness / mass.mass_dynamics);
}

TEST(Hold, SingularOrNonFiniteInputIsAStatusNotGarbage) {
  Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  Pose bad = Pose::neutral();
  bad.euler.x() = std::nan("");
  EXPECT_EQ(hold_forces(geometry, mass, bad).status, Status::kNonFinite);
  // All platform joints at the platform origin: no actuator can exert a torque, W is singular.
  geometry.p_PoPi_P.setZero();
  const HoldForces hold = hold_forces(geometry, mass, Pose::neutral());
  EXPECT_EQ(hold.status, Status::kSingularMatrix);
  EXPECT_TRUE(hold.force_lb.array().isNaN().all());
}

TEST(StateDerivative, EulerRatesInvertTheAngularVelocityOfTheAngles) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> rate(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    PlatformState state{random_pose(rng), Eigen::Vector3d(rate(rng), rate(rng), rate(rng)),
                        Eigen::Vector3d(rate(rng), rate(rng), rate(rng))};
    const StateDerivative d =
        state_derivative(geometry, mass, DynamicsModel{}, Vector6d::Constant(15000.0), state);
    // Eq 83 (angular_velocity_from_euler_rates) undoes Eq 84: a few ulps of 1 rad/s, times
    // 1/cos(0.3).
    EXPECT_EIGEN_NEAR(angular_velocity_from_euler_rates(state.pose.euler, d.euler_rate),
                      state.w_BP_P, 1e-14);
    EXPECT_EIGEN_NEAR(d.v_BPo_B, state.v_BPo_B, 0.0);
  }
}

TEST(StateDerivative, EulerEquationsAreTheVectorFormWithoutTorque) {
  const Geometry geometry = tmbs_geometry();
  MassProperties mass = tmbs_mass_properties();
  mass.inertia_P = Eigen::Vector3d(50000.0, 59000.0, 118000.0);  // all three distinct
  mass.gravity = 0.0;
  const PlatformState state{Pose::neutral(), Eigen::Vector3d(0.3, -0.7, 1.1),
                            Eigen::Vector3d::Zero()};
  const Eigen::Matrix3d I = mass.inertia_P.asDiagonal();
  // I w' = -w x (I w), the vector form of Eq 78 without torque.
  const Eigen::Vector3d expected = I.inverse() * (-state.w_BP_P.cross(I * state.w_BP_P));
  const StateDerivative on =
      state_derivative(geometry, mass, DynamicsModel{true}, Vector6d::Zero(), state);
  // Products of order 1e5 in lb s^2 rad^2/s^2, divided by 5e4: a few ulps of 1 rad/s^2.
  EXPECT_EIGEN_NEAR(on.wd_BP_P, expected, 1e-15);
  EXPECT_EIGEN_NEAR(on.a_BPo_B, Eigen::Vector3d::Zero(), 0.0);
  const StateDerivative off =
      state_derivative(geometry, mass, DynamicsModel{false}, Vector6d::Zero(), state);
  EXPECT_EIGEN_NEAR(off.wd_BP_P, Eigen::Vector3d::Zero(), 0.0);  // Eq 79 without torque
}

TEST(StateDerivative, MomentumAndEnergyBalanceNeedTheGyroscopicTerms) {
  // Euler's law in the base frame, d/dt (R I w) = R (w x I w + I w') = R T, and the power
  // balance dKE/dt = w . T + v . F. Without the products (Eq 79) the first fails by w x I w.
  const Geometry geometry = tmbs_geometry();
  MassProperties mass = tmbs_mass_properties();
  mass.inertia_P = Eigen::Vector3d(50000.0, 59000.0, 118000.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> rate(-1.0, 1.0);
  std::uniform_real_distribution<double> force(10000.0, 20000.0);
  for (int trial = 0; trial < 20; ++trial) {
    const PlatformState state{random_pose(rng), Eigen::Vector3d(rate(rng), rate(rng), rate(rng)),
                              Eigen::Vector3d(rate(rng), rate(rng), rate(rng))};
    Vector6d q;
    for (int i = 0; i < kActuatorCount; ++i) {
      q(i) = force(rng);
    }
    const Eigen::Vector3d h_P = mass.inertia_P.cwiseProduct(state.w_BP_P);
    const Eigen::Vector3d gyroscopic = state.w_BP_P.cross(h_P);
    const StateDerivative on = state_derivative(geometry, mass, DynamicsModel{true}, q, state);
    const Eigen::Vector3d momentum_rate_on = gyroscopic + mass.inertia_P.cwiseProduct(on.wd_BP_P);
    // Torques of order 1e6 in lb: 1e-9 relative is far above round-off and far below the
    // gyroscopic products (~1e4 in lb at 1 rad/s).
    EXPECT_EIGEN_NEAR(momentum_rate_on, on.net_torque_P, 1e-3);
    const StateDerivative off = state_derivative(geometry, mass, DynamicsModel{false}, q, state);
    const Eigen::Vector3d momentum_rate_off = gyroscopic + mass.inertia_P.cwiseProduct(off.wd_BP_P);
    EXPECT_GT((momentum_rate_off - off.net_torque_P).norm(), 0.5 * gyroscopic.norm());

    const double energy_rate = state.w_BP_P.dot(mass.inertia_P.cwiseProduct(on.wd_BP_P)) +
                               mass.mass_dynamics * state.v_BPo_B.dot(on.a_BPo_B);
    const double power = state.w_BP_P.dot(on.net_torque_P) + state.v_BPo_B.dot(on.net_force_B);
    EXPECT_NEAR(energy_rate, power, 1e-3);  // terms of order 1e6 lb in/s, as above
  }
}

TEST(StateDerivative, NetForceAndTorqueAreTheWrenchMatrixTimesTheForces) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const Pose pose = random_pose(rng);
    const Vector6d q = Vector6d::LinSpaced(12000.0, 18000.0);
    const StateDerivative d =
        state_derivative(geometry, mass, DynamicsModel{}, q, PlatformState::at_rest(pose));
    const Vector6d wrench = wrench_matrix(geometry, actuator_state(geometry, pose)) * q;
    Eigen::Vector3d force_expected = wrench.head<3>();
    force_expected.z() -= mass.mass_dynamics * mass.gravity;
    // Sums of six forces of 2e4 lb and torques of 2e6 in lb: 1e-9 relative is many ulps.
    EXPECT_EIGEN_NEAR(d.net_force_B, force_expected, 1e-9 * 1e5);
    EXPECT_EIGEN_NEAR(d.net_torque_P, wrench.tail<3>(), 1e-9 * 1e7);
    EXPECT_EIGEN_NEAR(d.a_BPo_B, force_expected / mass.mass_dynamics, 1e-9 * 1e3);
  }
}

TEST(CheckState, NamesEachWayOfLeavingTheModel) {
  Geometry geometry = tmbs_geometry();
  const ValidityLimits limits;
  PlatformState state = PlatformState::at_rest(Pose::neutral());
  EXPECT_EQ(check_state(geometry, limits, state), Status::kOk);
  state.pose.euler.y() = 89.95 * kPi / 180.0;
  EXPECT_EQ(check_state(geometry, limits, state), Status::kEulerSingularity);
  state.pose.euler.y() = -89.95 * kPi / 180.0;
  EXPECT_EQ(check_state(geometry, limits, state), Status::kEulerSingularity);
  state.pose.euler.y() = 89.8 * kPi / 180.0;
  EXPECT_EQ(check_state(geometry, limits, state), Status::kOk);
  state = PlatformState::at_rest(Pose::neutral());
  state.pose.offset.z() = -geometry.hgt;  // origin in the base plane
  EXPECT_EQ(check_state(geometry, limits, state), Status::kBelowBase);
  state.pose.offset.z() = -geometry.hgt + 1e-9;
  EXPECT_EQ(check_state(geometry, limits, state), Status::kOk);
  state.pose.offset.z() = 10.0;  // lengths about 167.8 in
  geometry.stroke = StrokeLimits{150.0, 165.0};
  EXPECT_EQ(check_state(geometry, limits, state), Status::kOutsideStroke);
  geometry.stroke = StrokeLimits{150.0, 170.0};
  EXPECT_EQ(check_state(geometry, limits, state), Status::kOk);
  state.w_BP_P.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_state(geometry, limits, state), Status::kNonFinite);
}

TEST(DynamicsReport, CarriesTheRatesOfTheCoreAndTheBaseFrameVectors) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> rate(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    const PlatformState state{random_pose(rng), Eigen::Vector3d(rate(rng), rate(rng), rate(rng)),
                              Eigen::Vector3d(rate(rng), rate(rng), rate(rng))};
    const Vector6d q = Vector6d::Constant(16000.0);
    const DynamicsReport report = dynamics_report(geometry, mass, DynamicsModel{}, q, state, true);
    // LD = S [w; v] (Eq 23) against the swivel point velocities (Eq 16-20): round-off of 100 in
    // times 1 rad/s.
    const ActuatorRates rates =
        actuator_rates(geometry, report.actuators, state.w_BP_P, state.v_BPo_B);
    EXPECT_EIGEN_NEAR(report.length_rate, rates.length_rate, 1e-12);
    const Eigen::Matrix3d R_BP = rotation_BP(state.pose.euler);
    EXPECT_EIGEN_NEAR(report.w_BP_B, R_BP * state.w_BP_P, 1e-15);
    const StateDerivative d = state_derivative(geometry, mass, DynamicsModel{}, q, state);
    EXPECT_EIGEN_NEAR(report.wd_BP_B, R_BP * d.wd_BP_P, 1e-14);
    // The signed quaternion has EULERPARAM's magnitudes (rounded sqrt of |...|: 1e-8 covers
    // the sqrt's conditioning near 0, where a 1e-16 error in the radicand gives 1e-8).
    EXPECT_EIGEN_NEAR(report.quaternion.cwiseAbs(), report.euler_magnitude, 1e-8);
    EXPECT_NEAR(report.quaternion.norm(), 1.0, 1e-15);
    // D is symmetric positive definite (S^-T A S^-1 with A > 0).
    ASSERT_EQ(report.decoupling_status, Status::kOk);
    EXPECT_EIGEN_NEAR(report.D, report.D.transpose(), 1e-9 * report.D.cwiseAbs().maxCoeff());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(report.D).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(DynamicsReport, DecouplingMatrixIsUnavailableWhereSIsSingular) {
  Geometry geometry = tmbs_geometry();
  geometry.p_PoPi_P.setZero();  // no moment arms: the angular columns of S vanish
  const DynamicsReport report =
      dynamics_report(geometry, tmbs_mass_properties(), DynamicsModel{}, Vector6d::Zero(),
                      PlatformState::at_rest(Pose::neutral()), true);
  EXPECT_EQ(report.decoupling_status, Status::kSingularMatrix);
  EXPECT_TRUE(report.D.array().isNaN().all());
}

TEST(StateVector, RoundTrips) {
  const PlatformState state{Pose{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6)},
                            Eigen::Vector3d(7, 8, 9), Eigen::Vector3d(10, 11, 12)};
  const Vector12d x = to_vector(state);
  EXPECT_EIGEN_NEAR(x, Vector12d::LinSpaced(1.0, 12.0), 0.0);
  EXPECT_EIGEN_NEAR(to_vector(state_from_vector(x)), x, 0.0);
}

}  // namespace
}  // namespace tmbs
