#pragma once
/// \file
/// Platform pose and the Euler rotation (report sections 5.2, 5.3; TRANS_MAT).

#include <Eigen/Core>

#include "tmbs/notation.hpp"

namespace tmbs {

/// Six degrees of freedom of the platform relative to its neutral pose.
struct Pose {
  Eigen::Vector3d euler;   // EUx, EUy, EUz: rotations about x, y, z [rad]
  Eigen::Vector3d offset;  // X (fore/aft), Y (side/side), Z (vertical) from neutral [in]

  /// The pose from (EUx, EUy, EUz, X, Y, Z), the order in which the menu asks.
  static Pose from_vector(const Vector6d& dof) { return {dof.head<3>(), dof.tail<3>()}; }
  /// (EUx, EUy, EUz, X, Y, Z).
  Vector6d to_vector() const {
    Vector6d dof;
    dof << euler, offset;
    return dof;
  }
  /// The neutral pose (all six zero).
  static Pose neutral() { return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; }
};

/// Rotation about x by an angle (report Eq 1).
Eigen::Matrix3d rotation_x(double angle_rad);
/// Rotation about y by an angle (report Eq 2).
Eigen::Matrix3d rotation_y(double angle_rad);
/// Rotation about z by an angle (report Eq 3).
Eigen::Matrix3d rotation_z(double angle_rad);

/// R_BP = Rz(EUz) Ry(EUy) Rx(EUx), platform to base (report Eq 4); R_BP^T is base to platform
/// (Eq 5).
Eigen::Matrix3d rotation_BP(const Eigen::Vector3d& euler);

/// Derivatives of R_BP with respect to EUx, EUy and EUz (report Eq 62-69).
struct RotationDerivatives {
  Eigen::Matrix3d dR_dEUx;
  Eigen::Matrix3d dR_dEUy;
  Eigen::Matrix3d dR_dEUz;
};
RotationDerivatives rotation_BP_derivatives(const Eigen::Vector3d& euler);

/// The canonical spelling of Euler angles (report Eq 4): the same R_BP = Rz Ry Rx with EUx and
/// EUz in (-pi, pi] and EUy in [-pi/2, pi/2]. Each angle is reduced modulo 2 pi; when |EUy| >
/// pi/2, (EUx, EUy, EUz) becomes (EUx + pi, pi - EUy, EUz + pi) (reduced again), the other
/// spelling of the same rotation. At EUy = +-pi/2 (gimbal lock) R fixes only EUx - EUz (EUy =
/// pi/2) or EUx + EUz (EUy = -pi/2); there the reduced EUx and EUz are kept as they are, so
/// that poses approaching the lock do not jump. Non-finite angles are returned unchanged.
Eigen::Vector3d canonical_euler(const Eigen::Vector3d& euler);

/// The pose with canonical Euler angles (canonical_euler) and the same offsets.
Pose canonical_pose(const Pose& pose);

/// Canonical Euler angles of a rotation matrix R_BP = Rz Ry Rx (report Eq 4): EUy =
/// atan2(-R20, hypot(R00, R10)), EUx = atan2(R21, R22), EUz = atan2(R10, R00); at gimbal lock
/// (hypot(R00, R10) below 1e-12) EUz = 0 and EUx carries the whole angle about the vertical.
Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R_BP);

}  // namespace tmbs
