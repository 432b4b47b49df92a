#include "tmbs/kinematics/jacobian.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "reference_kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"

namespace tmbs {
namespace {

using testing::lengths_after_motion;

TEST(RateMatrix, EveryColumnIsTheDerivativeOfTheLengthsAlongItsDirection) {
  const Geometry geometry = tmbs_geometry();
  for (const Pose& pose : testing::random_poses(300, testing::test_seed())) {
    const ActuatorState state = actuator_state(geometry, pose);
    const Matrix6d S = rate_matrix(geometry, state);
    for (int k = 0; k < 6; ++k) {
      const Vector6d direction = Vector6d::Unit(k);
      constexpr double kStep = 1e-5;
      const Vector6d numeric = (lengths_after_motion(geometry, state, direction, kStep) -
                                lengths_after_motion(geometry, state, direction, -kStep)) /
                               (2 * kStep);
      // h^2/6 |L'''| <= 1e-10 * 200 in and round-off 200 in * eps / h ~ 4e-9: 5e-8 bounds
      // both for unit rates (the angular columns are of order 100 in/rad).
      EXPECT_EIGEN_NEAR(S.col(k), numeric, 5e-8) << "direction " << k;
    }
  }
}

TEST(RateMatrix, TimesPlatformRatesEqualsTheVectorCrossProductRates) {
  // Menu option 3 (Eq 16-20) and CONTRAVES (2) (Eq 23) are different methods with the same
  // result.
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const Pose& pose : testing::random_poses(500, seed)) {
    const ActuatorState state = actuator_state(geometry, pose);
    const Vector6d platform_rates = testing::random_vector<6>(generator, 5.0);
    const ActuatorRates rates =
        actuator_rates(geometry, state, platform_rates.head<3>(), platform_rates.tail<3>());
    const Vector6d through_S =
        actuator_rates_from_platform_rates(rate_matrix(geometry, state), platform_rates);
    // Both are sums of a few products of magnitude <= 100 * 5: a few hundred eps.
    EXPECT_EIGEN_NEAR(through_S, rates.length_rate, 1e-12);
  }
}

TEST(RateMatrices, InverseIsTheInverseAndDIsSymmetricPositiveDefinite) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  for (const Pose& pose : testing::random_poses(500, testing::test_seed())) {
    const ActuatorState state = actuator_state(geometry, pose);
    const RateMatrices matrices = rate_matrices(geometry, state, mass.inertia_P, mass.mass_menu);
    ASSERT_EQ(matrices.status, Status::kOk);
    // cond(S) over the random set stays below 1e3: the product is identity to cond * eps.
    EXPECT_EIGEN_NEAR(matrices.S * matrices.S_inv, Matrix6d::Identity(), 1e-12);
    EXPECT_EIGEN_NEAR(matrices.S_inv * matrices.S, Matrix6d::Identity(), 1e-12);
    // D = S^-T A S^-1 is symmetric by construction up to the rounding of the two products:
    // entries are up to 1e5 * |S^-1|^2 ~ 1e6, so 1e-9 is a few eps relative.
    EXPECT_EIGEN_NEAR(matrices.D, matrices.D.transpose(), 1e-9 * matrices.D.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(matrices.D);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
    // D is the kinetic energy metric in actuator rates: L'^T D L' = w^T I w + m v^T v.
    const Vector6d platform_rates = (Vector6d() << 0.1, -0.2, 0.3, 4.0, -5.0, 6.0).finished();
    const Vector6d length_rate = matrices.S * platform_rates;
    const double energy_D = length_rate.dot(matrices.D * length_rate);
    const double energy_direct =
        platform_rates.head<3>().dot(mass.inertia_P.cwiseProduct(platform_rates.head<3>())) +
        mass.mass_menu * platform_rates.tail<3>().squaredNorm();
    EXPECT_NEAR(energy_D, energy_direct, 1e-10 * energy_direct);
  }
}

TEST(RateMatrices, RatesBothWaysAreInverse) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const Pose& pose : testing::random_poses(200, seed)) {
    const RateMatrices matrices =
        rate_matrices(geometry, actuator_state(geometry, pose), mass.inertia_P, mass.mass_menu);
    const Vector6d length_rate = testing::random_vector<6>(generator, 10.0);
    const Vector6d platform_rates = platform_rates_from_actuator_rates(matrices.S_inv, length_rate);
    EXPECT_EIGEN_NEAR(actuator_rates_from_platform_rates(matrices.S, platform_rates), length_rate,
                      1e-11);
  }
}

TEST(RateMatrices, ASingularSIsReportedAndNotInverted) {
  // Parallel actuators: platform joints straight above the base joints make every unit vector
  // vertical, so S has three zero columns (no actuator resists a horizontal translation).
  Geometry geometry = tmbs_geometry();
  geometry.p_PoPi_P = geometry.p_BoBi_B;
  const MassProperties mass = tmbs_mass_properties();
  const RateMatrices matrices = rate_matrices(geometry, actuator_state(geometry, Pose::neutral()),
                                              mass.inertia_P, mass.mass_menu);
  EXPECT_EQ(matrices.status, Status::kSingularMatrix);
  EXPECT_LT(matrices.reciprocal_condition, kMinReciprocalCondition);
  EXPECT_FALSE(matrices.S_inv.allFinite());
  EXPECT_FALSE(matrices.D.allFinite());
  EXPECT_GT(condition_number(matrices.S), 1e12);
}

TEST(RateMatrices, ConditionNumberOfTheNeutralPose) {
  const Geometry geometry = tmbs_geometry();
  const Matrix6d S = rate_matrix(geometry, actuator_state(geometry, Pose::neutral()));
  const double condition = condition_number(S);
  // The angular columns are of order the joint radius (~100 in), the linear ones of order 1.
  EXPECT_GT(condition, 10.0);
  EXPECT_LT(condition, 1e4);
  EXPECT_EQ(condition_number(Matrix6d::Identity() * 3.0), 1.0);
}

TEST(RateMatrices, ConditionNumberByRotationsIsTheSvds) {
  // Both are backward stable: each singular value is within a few eps sigma_max of the exact
  // one, so the ratios agree to a few eps times the condition number, relative; 16 eps cond
  // (the measured difference at Dietmaier's 40 modes is 0.3 eps cond at most).
  const double eps = std::numeric_limits<double>::epsilon();
  const Geometry geometry = tmbs_geometry();
  for (const Pose& pose : testing::random_poses(300, testing::test_seed())) {
    const Matrix6d S = rate_matrix(geometry, actuator_state(geometry, pose));
    const double svd = condition_number(S);
    EXPECT_NEAR(condition_number_by_rotations(S), svd, 16.0 * eps * svd * svd);
  }
  // U diag(sigma) V^T with random orthogonal U, V and condition numbers 1 to 1e12.
  std::mt19937_64 generator(testing::test_seed());
  std::normal_distribution<double> normal;
  const auto orthogonal = [&] {
    Matrix6d A;
    for (double& x : A.reshaped()) {
      x = normal(generator);
    }
    return Matrix6d(Eigen::HouseholderQR<Matrix6d>(A).householderQ());
  };
  for (int k = 0; k <= 12; ++k) {
    const double condition = std::pow(10.0, k);
    Vector6d sigma;
    for (int i = 0; i < 6; ++i) {
      sigma(i) = std::pow(condition, -i / 5.0);
    }
    const Matrix6d A = orthogonal() * sigma.asDiagonal() * orthogonal().transpose();
    const double svd = condition_number(A);
    EXPECT_NEAR(condition_number_by_rotations(A), svd, 16.0 * eps * svd * svd) << "cond 1e" << k;
    EXPECT_NEAR(svd, condition, 16.0 * eps * condition * condition) << "cond 1e" << k;
  }
  EXPECT_EQ(condition_number_by_rotations(Matrix6d::Identity() * 3.0), 1.0);
  Matrix6d singular = Matrix6d::Identity();
  singular(4, 4) = 0.0;
  EXPECT_EQ(condition_number_by_rotations(singular), std::numeric_limits<double>::infinity());
  singular(4, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(condition_number_by_rotations(singular), std::numeric_limits<double>::infinity());
}

TEST(WrenchMatrix, IsTheVirtualWorkDualOfS) {
  // Power delivered by the actuators, Q . L', equals force . v + torque . w.
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const Pose& pose : testing::random_poses(300, seed)) {
    const ActuatorState state = actuator_state(geometry, pose);
    const Vector6d force_lb = testing::random_vector<6>(generator, 2e4);
    const Vector6d platform_rates = testing::random_vector<6>(generator, 2.0);
    const PlatformWrench wrench = platform_wrench(geometry, state, force_lb);
    const double actuator_power = force_lb.dot(rate_matrix(geometry, state) * platform_rates);
    const double platform_power = wrench.net_torque_P.dot(platform_rates.head<3>()) +
                                  wrench.net_force_B.dot(platform_rates.tail<3>());
    // Terms of order 2e4 lb * 2 * 100 in = 4e6: 1e-8 relative is tens of eps.
    EXPECT_NEAR(actuator_power, platform_power, 4e6 * 1e-8);
    Vector6d wrench_vector;
    wrench_vector << wrench.net_force_B, wrench.net_torque_P;
    EXPECT_EIGEN_NEAR(wrench_matrix(geometry, state) * force_lb, wrench_vector, 1e-8);
  }
}

}  // namespace
}  // namespace tmbs
