#pragma once
/// \file
/// Platform pose and the Euler rotation (report sections 5.2, 5.3; TRANS_MAT).

#include <Eigen/Core>

#include "tmbs/model/notation.hpp"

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

}  // namespace tmbs
