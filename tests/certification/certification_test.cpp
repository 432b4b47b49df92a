// Krawczyk's interval test on the six length equations: it certifies converged poses, the box
// it proves holds the pose that generated the lengths, and it refuses boxes around points
// that are not solutions.

#include "tmbs/certify/certification.hpp"
#include "tmbs/model/canonical_angles.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "certify/certification_internal.hpp"

#include "dietmaier.hpp"
#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs {
namespace {

/// Whether w lies in the certificate's box.
bool box_contains(const Certificate& certificate, const Vector6d& w) {
  return ((w - certificate.center_w).cwiseAbs().array() <= certificate.half_width_w.array()).all();
}

TEST(Certification, CertifiesConvergedPosesAndTheBoxHoldsTheGeneratingPose) {
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  for (const Pose& pose : testing::random_poses(1000, seed, 0.5, 30.0)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const ForwardKinematicsResult solved =
        solve_forward_kinematics_fast(geometry, length, ForwardKinematicsOptions{});
    ASSERT_EQ(solved.status, Status::kOk);
    const Certificate certificate = certify_solution(geometry, length, solved.w);
    ASSERT_TRUE(certificate.certified) << "pose " << pose.to_vector().transpose();
    // A converged solve is within ~1e-12 of its root; the smallest boxes tried are
    // 1e-12 |w| ~ 1e-10 in, and one growth step of 100 must suffice.
    EXPECT_LE(certificate.radius, 1e-7);
    EXPECT_GT(certificate.radius, 0.0);
    // The lengths were computed from `pose` with rounding, so the true root of these lengths
    // is within ~1e-13 of it; the box's half-width is above 1e-10 in.
    EXPECT_TRUE(box_contains(certificate, unknowns_from_pose(geometry, pose)))
        << "pose " << pose.to_vector().transpose() << " radius " << certificate.radius;
  }
}

TEST(Certification, ABoxAroundAPerturbedPoseStillHoldsTheGeneratingPose) {
  // The certificate does not need a converged center: from a center 1e-4 in (and 1e-6 rad)
  // off, the box that passes must contain the solution the lengths came from.
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed + 1);
  for (const Pose& pose : testing::random_poses(300, seed, 0.5, 30.0)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    Vector6d perturbation;
    perturbation << testing::random_vector<3>(generator, 1e-6),
        testing::random_vector<3>(generator, 1e-4);
    const Vector6d center = unknowns_from_pose(geometry, pose) + perturbation;
    const Certificate certificate = certify_solution(geometry, length, center);
    ASSERT_TRUE(certificate.certified);
    EXPECT_TRUE(box_contains(certificate, unknowns_from_pose(geometry, pose)))
        << "perturbation " << perturbation.transpose() << " radius " << certificate.radius;
  }
}

TEST(Certification, RefusesBoxesThatHoldNoSolution) {
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  const Vector6d half_width =
      (Vector6d() << Eigen::Vector3d::Constant(1e-7), Eigen::Vector3d::Constant(1e-5)).finished();
  for (const Pose& pose : testing::random_poses(300, seed, 0.5, 30.0)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const Vector6d root = unknowns_from_pose(geometry, pose);
    // Around the root: passes (the control).
    EXPECT_TRUE(krawczyk_contracts(geometry, length, root, half_width));
    // The same box moved 1e-3 in along each offset, or 1e-5 rad along each angle, either
    // way: far outside the box, so it holds no solution and the test must refuse it (K(X)
    // then pokes out of the box's lower end, or of its upper end).
    for (int k = 0; k < 6; ++k) {
      for (const double sign : {1.0, -1.0}) {
        const double shift = sign * (k < 3 ? 1e-5 : 1e-3);
        EXPECT_FALSE(
            krawczyk_contracts(geometry, length, root + shift * Vector6d::Unit(k), half_width))
            << "unknown " << k << ", shift " << shift;
      }
    }
  }
}

TEST(Certification, RefusesNonSolutionsAndBadInput) {
  const Geometry geometry = tmbs_geometry();
  // Lengths that no pose has (100 and 300 alternating): no box around any point passes.
  const Vector6d unreachable = (Vector6d() << 100, 300, 100, 300, 100, 300).finished();
  const ForwardKinematicsResult stuck =
      solve_forward_kinematics(geometry, unreachable, ForwardKinematicsOptions{});
  EXPECT_NE(stuck.status, Status::kOk);
  EXPECT_FALSE(certify_solution(geometry, unreachable, stuck.w).certified);
  EXPECT_FALSE(
      certify_solution(geometry, unreachable, original_initial_guess(unreachable)).certified);
  // Non-finite, zero and negative input.
  const Vector6d neutral_w = unknowns_from_pose(geometry, Pose::neutral());
  const Vector6d length = actuator_lengths(geometry, Pose::neutral());
  EXPECT_TRUE(certify_solution(geometry, length, neutral_w).certified);
  Vector6d bad = length;
  bad(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(certify_solution(geometry, bad, neutral_w).certified);
  bad(2) = 0.0;
  EXPECT_FALSE(certify_solution(geometry, bad, neutral_w).certified);
  bad(2) = -length(2);
  EXPECT_FALSE(certify_solution(geometry, bad, neutral_w).certified);
  Vector6d bad_w = neutral_w;
  bad_w(0) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(certify_solution(geometry, length, bad_w).certified);
  EXPECT_FALSE(krawczyk_contracts(geometry, length, neutral_w, Vector6d::Zero()));
}

TEST(Certification, CertifiesDietmaiersPoseOnANonPlanarGeometry) {
  // Dietmaier (1998): a geometry with 40 real assembly modes; one of them, given to 15 digits.
  const Geometry geometry = testing::dietmaier_geometry();
  const Vector6d length = testing::dietmaier_lengths();
  const Pose pose{
      euler_from_rotation(testing::dietmaier_published_R_BP()),
      testing::dietmaier_published_p_BoPo_B() - Eigen::Vector3d(0.0, 0.0, geometry.hgt)};
  // The published pose gives the published lengths to their 6 decimals.
  EXPECT_EIGEN_NEAR(actuator_lengths(geometry, pose), length, 1e-6);
  const Certificate certificate = certify_pose(geometry, length, pose);
  ASSERT_TRUE(certificate.certified);
  // The 15-digit data and 6-decimal lengths put the root ~1e-6 from the published pose.
  EXPECT_LE(certificate.radius, 1e-3);
}

TEST(Certification, TheRowBoundsHoldAtSampledPointsOfTheBox) {
  // The enclosure of Krawczyk's operator: for every x in the box, row i of |I - Y T(x)| h is at
  // most bound(i). Checked at the box's corners (where the variation of T is largest for
  // these nearly linear entries) and at random points, on boxes from 1e-8 in to 1 in.
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed + 2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> sign(0, 1);
  const double scale = geometry.p_PoPi_P.colwise().norm().maxCoeff();  // [in/rad]
  double largest_ratio = 0.0;
  for (const Pose& pose : testing::random_poses(200, seed, 0.5, 30.0)) {
    const Vector6d center = unknowns_from_pose(geometry, pose);
    for (const double radius : {1e-8, 1e-4, 1e-2, 1.0}) {
      Vector6d h;
      for (int k = 0; k < 6; ++k) {
        h(k) = radius * (0.55 + 0.45 * unit(generator)) / (k < 3 ? scale : 1.0);
      }
      Matrix6d Y;
      Vector6d bound;
      ASSERT_TRUE(detail::krawczyk_row_bounds(geometry, center, h, Y, bound));
      for (int sample = 0; sample < 40; ++sample) {
        Vector6d offset;
        for (int k = 0; k < 6; ++k) {
          offset(k) = h(k) * (sample < 20 ? (sign(generator) != 0 ? 1.0 : -1.0) : unit(generator));
        }
        const Matrix6d T = residual_jacobian(geometry, center + offset);
        const Vector6d row = (Matrix6d::Identity() - Y * T).cwiseAbs() * h;  // the sampled spread
        // The sample's own round-off: T(x) and Y T(x) in floating point, below 64 u |Y| |T| h
        // (u = 2^-53; a few roundings in each of T's entries, six in each product).
        const Vector6d round_off = 64.0 * 0x1p-53 * (Y.cwiseAbs() * T.cwiseAbs() * h);
        for (int i = 0; i < 6; ++i) {
          EXPECT_LE(row(i), bound(i) + round_off(i))
              << "radius " << radius << " row " << i << " pose " << pose.to_vector().transpose();
          largest_ratio = std::max(largest_ratio, row(i) / bound(i));
        }
      }
    }
  }
  // The bound is not vacuous: some sampled row comes within a factor of 4 of it (the interval
  // evaluation of T over the box overestimates its range by about the box's width again).
  EXPECT_GT(largest_ratio, 0.25);
}

TEST(Certification, RefusesSingularPosesAndHoldsTheRootNearThem) {
  const Geometry geometry = tmbs_geometry();
  // Gimbal lock: at EUy = 90 deg, EUx and EUz turn about the same axis, so T's first and third
  // columns are parallel and T is singular; no box around the pose is certified.
  Pose pose = Pose::neutral();
  pose.euler(1) = std::numbers::pi / 2.0;
  EXPECT_FALSE(certify_pose(geometry, actuator_lengths(geometry, pose), pose).certified);
  // Near it, a certified box still holds the pose the lengths came from.
  int certified = 0;
  for (const double distance : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14}) {
    pose.euler(1) = std::numbers::pi / 2.0 - distance;
    const Vector6d length = actuator_lengths(geometry, pose);
    const Certificate certificate = certify_pose(geometry, length, pose);
    if (certificate.certified) {
      ++certified;
      EXPECT_TRUE(box_contains(certificate, unknowns_from_pose(geometry, pose)))
          << "distance " << distance << " radius " << certificate.radius;
    }
  }
  EXPECT_GE(certified, 1);  // far from the singularity the pose is certified
  EXPECT_LT(certified, 7);  // at 1e-14 rad T is singular in floating point
  // The legs crossing: with the platform's joint pairs at 30 deg from the base's, the neutral
  // pose is singular (validity_test); at 30 - 1e-12 deg it is singular in floating point.
  for (const double angle : {30.0, 30.0 - 1e-12}) {
    ConfigParameters parameters = tmbs_config_parameters();
    parameters.platform_start_angle_deg = angle;
    const Geometry crossed = make_geometry(parameters);
    EXPECT_FALSE(certify_pose(crossed, actuator_lengths(crossed, Pose::neutral()), Pose::neutral())
                     .certified)
        << "angle " << angle;
  }
}

}  // namespace
}  // namespace tmbs
