// Numerical edges of the core: a singular or nearly singular S, a singular T during
// Newton-Raphson, unreachable lengths, the mirror solution below the base, non-finite and
// absurd inputs, and Euler angles beyond +/-90 degrees.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/euler.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

Pose pose_of(double eux, double euy, double euz, double x = 0.0, double y = 0.0, double z = 0.0) {
  Vector6d dof;
  dof << eux, euy, euz, x, y, z;
  return Pose::from_vector(dof);
}

RateMatrices matrices_at(const Pose& pose) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  return rate_matrices(geometry, actuator_state(geometry, pose), mass.inertia_P, mass.mass_menu);
}

double det_S(const Pose& pose) {
  const Geometry geometry = tmbs_geometry();
  return rate_matrix(geometry, actuator_state(geometry, pose)).determinant();
}

// --- S singular or nearly so ---------------------------------------------------------------

TEST(EdgeSingularS, DetOfSChangesSignAcrossTheQuarterTurnAboutTheVertical) {
  // Independent of the threshold: det S is continuous in EUz and changes sign across 90 deg
  // (the known singularity of this symmetric 6-6 layout), so S is singular in between.
  for (const double z : {0.0, 10.0, -15.0}) {
    for (const double side : {1.0, -1.0}) {
      const double below = det_S(pose_of(0, 0, side * (kHalfPi - 1e-3), 0, 0, z));
      const double above = det_S(pose_of(0, 0, side * (kHalfPi + 1e-3), 0, 0, z));
      EXPECT_LT(below * above, 0.0) << "Z = " << z << ", side " << side;
    }
  }
}

TEST(EdgeSingularS, SingularSIsRefusedWithItsConditionNumber) {
  for (const double side : {1.0, -1.0}) {
    const RateMatrices matrices = matrices_at(pose_of(0, 0, side * kHalfPi));
    EXPECT_EQ(matrices.status, Status::kSingularMatrix);
    EXPECT_LT(matrices.reciprocal_condition, kMinReciprocalCondition);
    EXPECT_TRUE(matrices.S.allFinite());  // S itself is shown
    EXPECT_TRUE(matrices.S_inv.array().isNaN().all());
    EXPECT_TRUE(matrices.D.array().isNaN().all());
    // rcond estimates 1/cond_1 from above, and cond_1 <= 6 cond_2 for a 6x6 matrix, so a
    // refused S has cond_2 > 1 / (6 kMinReciprocalCondition).
    EXPECT_GT(condition_number(matrices.S), 1.0 / (6.0 * kMinReciprocalCondition));
  }
}

TEST(EdgeSingularS, TheThresholdSeparatesUsableFromRefusedAsTheSingularityNears) {
  // cond(S) grows like 1 / |EUz - 90 deg|. Every pose is either refused, or has an inverse
  // that is an inverse to cond * eps.
  bool refused_any = false;
  bool accepted_any = false;
  for (double delta = 1e-1; delta > 1e-17; delta /= 10.0) {
    const RateMatrices matrices = matrices_at(pose_of(0, 0, kHalfPi - delta));
    const double cond = condition_number(matrices.S);
    ASSERT_EQ(matrices.status == Status::kOk,
              matrices.reciprocal_condition >= kMinReciprocalCondition);
    if (matrices.status == Status::kOk) {
      accepted_any = true;
      // The residual of an inverse is bounded by a modest multiple of cond * eps; 100 covers
      // the growth factor of partial pivoting on a 6x6 matrix.
      const double eps = std::numeric_limits<double>::epsilon();
      EXPECT_EIGEN_NEAR(matrices.S * matrices.S_inv, Matrix6d::Identity(), 100.0 * cond * eps)
          << "delta " << delta;
      EXPECT_TRUE(matrices.D.allFinite());
    } else {
      refused_any = true;
      EXPECT_GT(cond, 1.0 / (6.0 * kMinReciprocalCondition)) << "delta " << delta;
    }
  }
  EXPECT_TRUE(accepted_any);
  EXPECT_TRUE(refused_any);
}

// --- T singular during Newton-Raphson -----------------------------------------------------

TEST(EdgeSingularT, GimbalLockMakesTSingularAndTheSolveStopsAtTheGuess) {
  const Geometry geometry = tmbs_geometry();
  Vector6d w;
  w << 0.3, kHalfPi, -0.2, 1.0, 2.0, geometry.hgt;
  // At EUy = 90 deg, R = Rz Ry Rx depends on EUz - EUx only: the EUx and EUz columns of T are
  // parallel (checked directly, by Cauchy-Schwarz, to round-off relative to their size).
  const Matrix6d T = residual_jacobian(geometry, w);
  const double product = T.col(0).norm() * T.col(2).norm();
  EXPECT_NEAR(std::abs(T.col(0).dot(T.col(2))), product, 1e-12 * product);
  const Vector6d length = Vector6d::Constant(160.0);
  const ForwardKinematicsResult result =
      solve_forward_kinematics(geometry, length, w, ForwardKinematicsOptions{});
  EXPECT_EQ(result.status, Status::kSingularMatrix);
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.w, w);  // the last valid iterate
}

TEST(EdgeSingularT, TIsSingularWhereSIs) {
  // T = 2 diag(|L_i|) S M with M the Euler-rate map: singular at S's singularity too.
  const Geometry geometry = tmbs_geometry();
  const Pose pose = pose_of(0, 0, kHalfPi);
  const Vector6d length = actuator_lengths(geometry, pose);
  const ForwardKinematicsResult result = solve_forward_kinematics(
      geometry, length, unknowns_from_pose(geometry, pose), ForwardKinematicsOptions{});
  EXPECT_EQ(result.status, Status::kSingularMatrix);
  EXPECT_EQ(result.iterations, 0);
}

// --- unreachable lengths -------------------------------------------------------------------

/// max over legs i, j of |Pp_i - Pp_j| - |Bb_i - Bb_j|: a lower bound on |L_i| + |L_j| for
/// some pair, by the triangle inequality Pi - Pj = (Pi - Bi) + (Bi - Bj) + (Bj - Pj).
double largest_gap(const Geometry& geometry, bool mixed_pairs_only) {
  double gap = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kActuatorCount; ++i) {
    for (int j = 0; j < kActuatorCount; ++j) {
      if (i == j || (mixed_pairs_only && (i % 2 == j % 2))) {
        continue;
      }
      gap = std::max(gap, (geometry.p_PoPi_P.col(i) - geometry.p_PoPi_P.col(j)).norm() -
                              (geometry.p_BoBi_B.col(i) - geometry.p_BoBi_B.col(j)).norm());
    }
  }
  return gap;
}

TEST(EdgeUnreachable, TenInchLegsHaveNoPoseAndNoSolveClaimsOne) {
  const Geometry geometry = tmbs_geometry();
  // Two platform joints farther apart than their base joints plus 20 in: no pose has all six
  // legs 10 in long.
  ASSERT_GT(largest_gap(geometry, false), 20.0);
  const Vector6d length = Vector6d::Constant(10.0);
  for (const int cap : {1, 10, 100, 1000}) {
    ForwardKinematicsOptions options;
    options.max_iterations = cap;
    const ForwardKinematicsResult result = solve_forward_kinematics(geometry, length, options);
    EXPECT_NE(result.status, Status::kOk) << "cap " << cap;
    EXPECT_TRUE(result.w.allFinite());
  }
}

TEST(EdgeUnreachable, AlternatingHundredAndThreeHundredHaveNoPose) {
  const Geometry geometry = tmbs_geometry();
  Vector6d length;
  length << 100, 300, 100, 300, 100, 300;
  // |Pi - Pj| >= |L_j| - |L_i| - |Bi - Bj| = 200 - |Bi - Bj| for i of 100 in and j of 300 in;
  // a pair (i, j) of opposite parity with |Pp_i - Pp_j| + |Bb_i - Bb_j| < 200 makes it
  // impossible.
  double smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kActuatorCount; i += 2) {
    for (int j = 1; j < kActuatorCount; j += 2) {
      smallest =
          std::min(smallest, (geometry.p_PoPi_P.col(i) - geometry.p_PoPi_P.col(j)).norm() +
                                 (geometry.p_BoBi_B.col(i) - geometry.p_BoBi_B.col(j)).norm());
    }
  }
  ASSERT_LT(smallest, 200.0);
  for (const int cap : {1, 10, 100, 1000}) {
    ForwardKinematicsOptions options;
    options.max_iterations = cap;
    const ForwardKinematicsResult result = solve_forward_kinematics(geometry, length, options);
    EXPECT_NE(result.status, Status::kOk) << "cap " << cap;
    EXPECT_TRUE(result.w.allFinite());
  }
  ForwardKinematicsOptions count;
  count.mode = IterationMode::kFixedCount;
  count.iteration_count = 1000;
  const ForwardKinematicsResult result = solve_forward_kinematics(geometry, length, count);
  EXPECT_TRUE(result.w.allFinite());
  // Fixed-count mode makes no claim of convergence; the residual shows there is no pose.
  EXPECT_GT(result.residual.cwiseAbs().maxCoeff(), 1.0);
}

// --- the mirror solution below the base ------------------------------------------------------

TEST(EdgeBelowBase, TheMirrorImageAcrossTheBasePlaneIsFoundAndRefused) {
  const Geometry geometry = tmbs_geometry();
  // Both joint sets lie in their frame's z = 0 plane, so with M = diag(1, 1, -1) the pose
  // (M R M, M p) has the same lengths as (R, p): the mirror image across the base plane.
  ASSERT_TRUE(geometry.p_BoBi_B.row(2).isZero(0.0));
  ASSERT_TRUE(geometry.p_PoPi_P.row(2).isZero(0.0));
  const Eigen::Matrix3d M = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  const std::uint64_t seed = testing::test_seed();
  for (const Pose& pose : testing::random_poses(200, seed)) {
    const ActuatorState state = actuator_state(geometry, pose);
    const Eigen::Matrix3d R_mirror = M * state.R_BP * M;
    const Eigen::Vector3d p_mirror = M * state.p_BoPo_B;
    // The mirror's unknowns: its Euler angles from R_mirror (Rz Ry Rx convention), VERT < 0.
    const Eigen::Vector3d euler_mirror(std::atan2(R_mirror(2, 1), R_mirror(2, 2)),
                                       -std::asin(R_mirror(2, 0)),
                                       std::atan2(R_mirror(1, 0), R_mirror(0, 0)));
    ASSERT_LT((rotation_BP(euler_mirror) - R_mirror).cwiseAbs().maxCoeff(), 1e-14);
    Vector6d w_mirror;
    w_mirror << euler_mirror, p_mirror;
    const Vector6d length = state.length;
    Vector6d guess = w_mirror;
    guess(5) -= 5.0;  // start 5 in off
    const ForwardKinematicsResult result =
        solve_forward_kinematics(geometry, length, guess, ForwardKinematicsOptions{});
    ASSERT_EQ(result.status, Status::kBelowBase) << pose.to_vector().transpose();
    // Converged to the mirror: lengths ~200 in, eps ~ 2e-16: 1e-9 in and rad bound the
    // round-off of a 1e-12 tolerance Newton solution with cond(T) ~ 1e3.
    EXPECT_EIGEN_NEAR(result.w, w_mirror, 1e-9);
    // Lengths of the mirror agree with the given ones: |F| = |L^2 - L^2| ~ 2 L dL.
    EXPECT_LT(result.residual.cwiseAbs().maxCoeff(), 1e-8);
    // The fast solver, which `tmbs pose` uses, refuses it the same way.
    const ForwardKinematicsResult fast =
        solve_forward_kinematics_fast(geometry, length, guess, ForwardKinematicsOptions{});
    ASSERT_EQ(fast.status, Status::kBelowBase);
    EXPECT_EIGEN_NEAR(fast.w, w_mirror, 1e-9);
  }
}

TEST(EdgeBelowBase, FixedCountModeFlagsTheMirrorToo) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d length = Vector6d::Constant(geometry.dneutral);
  Vector6d guess = Vector6d::Zero();
  guess(5) = -geometry.hgt;
  ForwardKinematicsOptions options;
  options.mode = IterationMode::kFixedCount;
  options.iteration_count = 8;
  const ForwardKinematicsResult result = solve_forward_kinematics(geometry, length, guess, options);
  EXPECT_EQ(result.status, Status::kBelowBase);
  EXPECT_LT(result.w(5), 0.0);
  const ForwardKinematicsResult fast =
      solve_forward_kinematics_fast(geometry, length, guess, options);
  EXPECT_EQ(fast.status, Status::kBelowBase);
  EXPECT_LT(fast.w(5), 0.0);
}

// --- non-finite and absurd inputs -------------------------------------------------------------

TEST(EdgeAbsurdInput, NegativeZeroAndDenormalsGiveTheNeutralLengthsExactly) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d neutral = actuator_lengths(geometry, pose_of(0, 0, 0));
  const double tiny = std::numeric_limits<double>::denorm_min();
  // -0 is zero; a denormal angle or offset changes a 160 in length by ~1e-321 in, far below
  // its last bit (3e-14 in): the results must be bitwise the neutral ones.
  EXPECT_EQ(actuator_lengths(geometry, pose_of(-0.0, -0.0, -0.0, -0.0, -0.0, -0.0)), neutral);
  EXPECT_EQ(actuator_lengths(geometry, pose_of(tiny, -tiny, tiny, tiny, -tiny, tiny)), neutral);
  EXPECT_EQ(matrices_at(pose_of(tiny, tiny, tiny)).status, Status::kOk);
}

TEST(EdgeAbsurdInput, OverflowingOffsetsGiveNonFiniteLengthsNotWrongOnes) {
  const Geometry geometry = tmbs_geometry();
  // |L|^2 overflows beyond ~1.3e154 in: the lengths are inf (callers refuse them), never a
  // finite wrong number.
  for (const double offset : {1e155, 1e200, 1e308, -std::numeric_limits<double>::max()}) {
    const Vector6d length = actuator_lengths(geometry, pose_of(0, 0, 0, offset, 0, 0));
    EXPECT_FALSE(length.allFinite()) << offset;
  }
  // Large but representable: the lengths are the offset to its last bits.
  const Vector6d length = actuator_lengths(geometry, pose_of(0, 0, 0, 1e150, 0, 0));
  for (int i = 0; i < kActuatorCount; ++i) {
    EXPECT_NEAR(length(i) / 1e150, 1.0, 4 * std::numeric_limits<double>::epsilon());
  }
  // A huge angle is reduced exactly by the library's sin and cos: finite lengths between the
  // shortest and longest a leg can be at a zero offset (|HGT +/- (RB + RP)|).
  const Vector6d spun = actuator_lengths(geometry, pose_of(1e308, -1e300, 1e305));
  EXPECT_TRUE(spun.allFinite());
  EXPECT_LE(spun.maxCoeff(), geometry.hgt + 225.0 + 1e-9);
}

TEST(EdgeAbsurdInput, HugeLengthsStopTheSolveAsNonFinite) {
  const Geometry geometry = tmbs_geometry();
  const ForwardKinematicsResult result =
      solve_forward_kinematics(geometry, Vector6d::Constant(1e308), ForwardKinematicsOptions{});
  EXPECT_EQ(result.status, Status::kNonFinite);
}

// --- Euler angles beyond +/-90 degrees --------------------------------------------------------

TEST(EdgeEuler, RatesAreUndefinedOnlyAtOddMultiplesOfNinetyDegrees) {
  for (const double euy : {kHalfPi, -kHalfPi, 3.0 * kHalfPi, kHalfPi + 1e-10, -kHalfPi - 1e-10}) {
    EXPECT_FALSE(euler_rates_defined(Eigen::Vector3d(0.2, euy, -0.1))) << euy;
  }
  for (const double deg : {100.0, -100.0, 135.0, -170.0, 179.0, 260.0}) {
    EXPECT_TRUE(euler_rates_defined(Eigen::Vector3d(0.2, deg * std::numbers::pi / 180.0, -0.1)))
        << deg;
  }
}

TEST(EdgeEuler, BeyondNinetyDegreesTheRatesStillDescribeTheMotion) {
  // Finite differences of R(EU) along the Euler rates must give R [w_BP_P]x (w in the
  // platform frame), and the inverse map must round-trip.
  const Eigen::Vector3d w_BP_P(0.3, -0.2, 0.5);
  for (const double deg : {100.0, -100.0, 135.0, -150.0, 175.0}) {
    const Eigen::Vector3d euler(0.4, deg * std::numbers::pi / 180.0, -0.7);
    const Eigen::Vector3d rate = euler_rates(euler, w_BP_P);
    // 1/cos EUy <= 11.5 here; products of a few terms of size <= 6: 1e-14 is ~50 eps.
    EXPECT_EIGEN_NEAR(angular_velocity_from_euler_rates(euler, rate), w_BP_P, 1e-14);
    constexpr double kStep = 1e-6;
    const Eigen::Matrix3d dR =
        (rotation_BP(euler + kStep * rate) - rotation_BP(euler - kStep * rate)) / (2 * kStep);
    Eigen::Matrix3d w_cross;
    w_cross << 0, -w_BP_P.z(), w_BP_P.y(), w_BP_P.z(), 0, -w_BP_P.x(), -w_BP_P.y(), w_BP_P.x(), 0;
    // Truncation h^2 |rate|^3 / 6 ~ 1e-11 and round-off eps / h ~ 2e-10: 1e-8.
    EXPECT_EIGEN_NEAR(dR, rotation_BP(euler) * w_cross, 1e-8) << deg << " deg";
  }
}

}  // namespace
}  // namespace tmbs
