// The rules of the certificates, each checked from what it proves: a box that does not hold
// the root is never certified, whichever side of the box the root lies on (Krawczyk's K(X)
// must lie inside X at both ends of every interval), a box that holds it is, and a shared
// certificate's box never claims a row whose root it does not hold.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "random_poses.hpp"
#include "tmbs/certify/certification.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs {
namespace {

TEST(CertificateRules, ABoxWithTheRootJustBeyondEitherEndOfAnyIntervalIsRefused) {
  const Geometry geometry = tmbs_geometry();
  // Half-widths 1e-5 in and 1e-7 rad (r_P = 100 in: the same scaled size).
  const Vector6d h =
      (Vector6d() << Eigen::Vector3d::Constant(1e-7), Eigen::Vector3d::Constant(1e-5)).finished();
  for (const Pose& pose : testing::random_poses(40, testing::test_seed(), 0.4, 25.0)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const Vector6d root = unknowns_from_pose(geometry, pose);
    EXPECT_TRUE(krawczyk_contracts(geometry, length, root, h));
    for (int j = 0; j < 6; ++j) {
      for (const double side : {-1.0, 1.0}) {
        // The root 0.5 h beyond the box's upper end (side -1: the box is below it) or its
        // lower end (side +1). The box holds no solution (the next root is inches away), so
        // no sound test can certify it.
        const Vector6d center = root + side * 1.5 * h(j) * Vector6d::Unit(j);
        EXPECT_FALSE(krawczyk_contracts(geometry, length, center, h))
            << "unknown " << j << ", side " << side;
        // The root inside, 0.5 h from the center: certified (the test is not merely strict).
        const Vector6d inside = root + side * 0.5 * h(j) * Vector6d::Unit(j);
        EXPECT_TRUE(krawczyk_contracts(geometry, length, inside, h))
            << "unknown " << j << ", side " << side;
      }
    }
  }
}

TEST(CertificateRules, ACertifiedPosesBoxHoldsTheRootAndTheRadiusScalesTheAngles) {
  const Geometry geometry = tmbs_geometry();
  const double r_P = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  for (const Pose& pose : testing::random_poses(40, testing::test_seed() + 1, 0.4, 25.0)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const Vector6d root = unknowns_from_pose(geometry, pose);
    const Certificate certificate = certify_pose(geometry, length, pose);
    ASSERT_TRUE(certificate.certified);
    EXPECT_GT(certificate.radius, 0.0);
    for (int j = 0; j < 6; ++j) {
      // The box is the radius in the offsets and radius / r_P in the angles, around the root.
      const double expected = j < 3 ? certificate.radius / r_P : certificate.radius;
      EXPECT_NEAR(certificate.half_width_w(j), expected, 1e-12 * expected) << "unknown " << j;
      EXPECT_LE(std::abs(root(j) - certificate.center_w(j)), certificate.half_width_w(j));
    }
  }
}

TEST(CertificateRules, ASharedBoxNeverCertifiesARowWhoseRootLiesOutsideIt) {
  const Geometry geometry = tmbs_geometry();
  for (const Pose& pose : testing::random_poses(30, testing::test_seed() + 2, 0.4, 20.0)) {
    SharedCertificate shared(geometry);
    const Vector6d w = unknowns_from_pose(geometry, pose);
    ASSERT_TRUE(shared.certify(actuator_lengths(geometry, pose), w).certified);
    const Vector6d c = shared.box_center();
    const Vector6d h = shared.box_half_width();
    for (int j = 0; j < 6; ++j) {
      for (const double side : {-1.0, 1.0}) {
        // A row whose pose lies 1.2 h beyond the kept box's end: its lengths' root is
        // outside the box, and neither its own pose nor the box's center may be certified
        // from the box.
        Vector6d moved = w;
        moved(j) = c(j) + side * 1.2 * h(j);
        const Pose moved_pose = pose_from_unknowns(geometry, moved);
        const Vector6d moved_length = actuator_lengths(geometry, moved_pose);
        EXPECT_FALSE(shared.certify_from_box(moved_length, moved).certified)
            << "unknown " << j << ", side " << side;
        EXPECT_FALSE(shared.certify_from_box(moved_length, c).certified)
            << "unknown " << j << ", side " << side;
      }
    }
  }
}

TEST(CertificateRules, ARowFromASharedBoxHasTheLargestRadiusTheBoxHoldsAroundIt) {
  // The box B around the row's answer w is the largest that the kept box X contains, in the
  // scaled max norm (angles times r_P): r = min over the unknowns of the gap h_j - |w_j - c_j|,
  // the angles' gaps times r_P; its half-widths are r in the offsets and r / r_P in the angles.
  const Geometry geometry = tmbs_geometry();
  const double r_P = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  for (const Pose& pose : testing::random_poses(30, testing::test_seed() + 3, 0.4, 20.0)) {
    SharedCertificate shared(geometry);
    const Vector6d w0 = unknowns_from_pose(geometry, pose);
    ASSERT_TRUE(shared.certify(actuator_lengths(geometry, pose), w0).certified);
    const Vector6d c = shared.box_center();
    const Vector6d h = shared.box_half_width();
    // A nearby row: its pose 0.02 h from the box's center along every unknown.
    const Vector6d w = c + 0.02 * h.cwiseProduct(Vector6d(1, -1, 1, -1, 1, -1));
    const Vector6d length = actuator_lengths(geometry, pose_from_unknowns(geometry, w));
    const Certificate row = shared.certify_from_box(length, w);
    ASSERT_TRUE(row.certified);
    double expected = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 6; ++j) {
      const double gap = h(j) - std::abs(w(j) - c(j));
      expected = std::min(expected, j < 3 ? gap * r_P : gap);
    }
    // Less 1e-9 of it for the round-off of the gaps (the header's rule): 1e-8 relative.
    EXPECT_NEAR(row.radius, expected, 1e-8 * expected);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(row.half_width_w(j), j < 3 ? row.radius / r_P : row.radius, 1e-12 * row.radius);
      // B lies inside X.
      EXPECT_LE(std::abs(w(j) - c(j)) + row.half_width_w(j), h(j));
    }
  }
}

}  // namespace
}  // namespace tmbs
