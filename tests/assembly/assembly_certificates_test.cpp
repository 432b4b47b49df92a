// The assembly modes' certificates, a pose among the modes in any spelling, and bad lengths.

#include "tmbs/assembly/assemblies.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <variant>
#include <vector>

#include "dietmaier.hpp"
#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/certify/certification.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/canonical_angles.hpp"

namespace tmbs {
namespace {

using testing::dietmaier_geometry;
using testing::dietmaier_lengths;

/// Whether the unknowns w lie in a certificate's box (angles modulo 2 pi, both canonical).
bool in_box(const Certificate& certificate, const Vector6d& w) {
  const Eigen::Vector3d center = canonical_euler(certificate.center_w.head<3>());
  const Eigen::Vector3d angles = canonical_euler(w.head<3>());
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::remainder(angles(k) - center(k), 2.0 * std::numbers::pi)) >
            certificate.half_width_w(k) ||
        std::abs(w(3 + k) - certificate.center_w(3 + k)) > certificate.half_width_w(3 + k)) {
      return false;
    }
  }
  return true;
}

TEST(Assemblies, ModesAreCertifiedInBoxesThatHoldNoOtherMode) {
  const std::uint64_t seed = testing::test_seed();
  const Geometry tmbs = tmbs_geometry();
  const Geometry dietmaier = dietmaier_geometry();
  std::vector<std::pair<const Geometry*, Vector6d>> cases = {{&dietmaier, dietmaier_lengths()}};
  for (const Pose& pose : testing::random_poses(10, seed, 0.5, 30.0)) {
    cases.emplace_back(&tmbs, actuator_lengths(tmbs, pose));
  }
  int certified = 0;
  int modes_seen = 0;
  for (const auto& [geometry, length] : cases) {
    const AssemblyModes modes = solve_assemblies(*geometry, length);
    ASSERT_EQ(modes.status, AssemblyStatus::kComplete);
    for (int k = 0; k < modes.count; ++k) {
      const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(k)];
      ++modes_seen;
      // The mode's own certificate, recomputed: the same box.
      const Certificate certificate = certify_pose(*geometry, length, mode.pose);
      EXPECT_EQ(mode.certified, certificate.certified);
      EXPECT_EQ(mode.certified_radius, certificate.radius);
      if (!mode.certified) {
        EXPECT_EQ(mode.certified_radius, 0.0);
        continue;
      }
      ++certified;
      EXPECT_GT(mode.certified_radius, 0.0);
      // Exactly one solution in the box: no other mode may lie in it.
      for (int j = 0; j < modes.count; ++j) {
        const Vector6d other =
            unknowns_from_pose(*geometry, modes.modes[static_cast<std::size_t>(j)].pose);
        EXPECT_EQ(in_box(certificate, other), j == k) << "modes " << k + 1 << ", " << j + 1;
      }
    }
  }
  // Dietmaier's 40 and the TMBS's at moderate poses are all nonsingular.
  EXPECT_EQ(certified, modes_seen);
}

TEST(PoseAmongModes, APoseIsOneModeInAnySpellingAndAPointOffItIsNone) {
  const Geometry geometry = tmbs_geometry();
  const AssemblySolver solver(geometry);
  const std::uint64_t seed = testing::test_seed();
  for (const Pose& pose : testing::random_poses(6, seed, 0.5, 30.0)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const int count = solver.solve(length).count;
    const Vector6d w = unknowns_from_pose(geometry, pose);
    // The pose itself, turned by 2 pi, and in its other spelling (EUx + pi, pi - EUy, EUz + pi):
    // the same rotation, certified, and one of the modes.
    Vector6d turned = w;
    turned(0) += 2.0 * std::numbers::pi;
    turned(2) -= 4.0 * std::numbers::pi;
    Vector6d other_spelling = w;
    other_spelling.head<3>() << w(0) + std::numbers::pi, std::numbers::pi - w(1),
        w(2) + std::numbers::pi;
    for (const Vector6d& spelling : {w, turned, other_spelling}) {
      const PoseAmongModes found = pose_among_modes(solver, length, spelling);
      EXPECT_TRUE(found.certificate.certified);
      EXPECT_EQ(found.status, AssemblyStatus::kComplete);
      EXPECT_EQ(found.modes, count);
      EXPECT_EQ(found.other_modes, count - 1) << "w = " << spelling.transpose();
    }
    // 5 in off the pose in X: no solution within the largest box tried (1 in), so no
    // certificate, and every mode is another.
    Vector6d off = w;
    off(3) += 5.0;
    const PoseAmongModes found = pose_among_modes(solver, length, off);
    EXPECT_FALSE(found.certificate.certified);
    EXPECT_EQ(found.other_modes, count);
  }
}

TEST(Assemblies, BadAndUnreachableLengths) {
  const Geometry geometry = tmbs_geometry();
  Vector6d length = Vector6d::Constant(160.0);
  length(2) = -160.0;
  EXPECT_EQ(solve_assemblies(geometry, length).status, AssemblyStatus::kInvalidLengths);
  length(2) = 0.0;
  EXPECT_EQ(solve_assemblies(geometry, length).status, AssemblyStatus::kInvalidLengths);
  length(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve_assemblies(geometry, length).status, AssemblyStatus::kInvalidLengths);
  length(2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solve_assemblies(geometry, length).status, AssemblyStatus::kInvalidLengths);
  // 100 and 300 alternating: no pose has them (the menu's option 5 never converges).
  length << 100, 300, 100, 300, 100, 300;
  const AssemblyModes modes = solve_assemblies(geometry, length);
  EXPECT_EQ(modes.status, AssemblyStatus::kComplete);
  EXPECT_EQ(modes.count, 0);
  EXPECT_EQ(modes.complex_roots, modes.paths);
}

}  // namespace
}  // namespace tmbs
