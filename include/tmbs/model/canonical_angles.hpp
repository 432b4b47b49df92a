#pragma once
/// \file
/// The canonical spelling of the Euler angles of a rotation (report Eq 4), as every computed
/// pose is printed.

#include <numbers>

#include <Eigen/Core>

#include "tmbs/model/pose.hpp"

namespace tmbs {

/// The canonical spelling of Euler angles (report Eq 4): the same R_BP = Rz Ry Rx with EUx and
/// EUz in (-pi, pi] and EUy in [-pi/2, pi/2]. Each angle is reduced modulo 2 pi; when |EUy| >
/// pi/2, (EUx, EUy, EUz) becomes (EUx + pi, pi - EUy, EUz + pi) (reduced again), the other
/// spelling of the same rotation. At EUy = +-pi/2 (gimbal lock) R fixes only EUx - EUz (EUy =
/// pi/2) or EUx + EUz (EUy = -pi/2); there the reduced EUx and EUz are kept as they are, so
/// that poses approaching the lock do not jump. Non-finite angles are returned unchanged.
/// Angles already canonical (most that a solver returns) are returned inline, without a call.
Eigen::Vector3d canonical_euler_reduced(const Eigen::Vector3d& euler);
inline Eigen::Vector3d canonical_euler(const Eigen::Vector3d& euler) {
  constexpr double kPi = std::numbers::pi;
  const bool canonical = euler.x() > -kPi && euler.x() <= kPi && euler.y() >= -kPi / 2 &&
                         euler.y() <= kPi / 2 && euler.z() > -kPi && euler.z() <= kPi;
  return canonical ? euler : canonical_euler_reduced(euler);  // NaN: not canonical
}

/// The pose with canonical Euler angles (canonical_euler) and the same offsets.
Pose canonical_pose(const Pose& pose);

/// Canonical Euler angles of a rotation matrix R_BP = Rz Ry Rx (report Eq 4), the one
/// rotation-to-angles function of tmbs: EUy = atan2(-R20, hypot(R00, R10)) in [-pi/2, pi/2],
/// EUz = atan2(R10, R00) and EUx from Rz(EUz)^T R_BP, both in (-pi, pi]. At gimbal lock
/// (hypot(R00, R10) below 1e-12, EUy = +-pi/2 to 1e-12) EUz = 0 and EUx carries the whole
/// rotation about the vertical. The angles reproduce R_BP to round-off everywhere.
Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R_BP);

}  // namespace tmbs
