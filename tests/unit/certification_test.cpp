// Krawczyk's interval test on the six length equations: it certifies converged poses, the box
// it proves holds the pose that generated the lengths, and it refuses boxes around points
// that are not solutions.

#include "tmbs/certification.hpp"
#include "tmbs/canonical_angles.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "dietmaier.hpp"
#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/fast_forward_kinematics.hpp"
#include "tmbs/forward_kinematics.hpp"
#include "tmbs/kinematics.hpp"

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
    // The same box moved 1e-3 in along each offset, or 1e-5 rad along each angle: far
    // outside the box, so it holds no solution and the test must refuse it.
    for (int k = 0; k < 6; ++k) {
      const double shift = k < 3 ? 1e-5 : 1e-3;
      EXPECT_FALSE(
          krawczyk_contracts(geometry, length, root + shift * Vector6d::Unit(k), half_width))
          << "unknown " << k;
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

}  // namespace
}  // namespace tmbs
