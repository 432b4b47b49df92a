#include "tmbs/pose.hpp"

#include <cmath>
#include <numbers>

namespace tmbs {

Eigen::Matrix3d rotation_x(double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d R;
  R << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return R;
}

Eigen::Matrix3d rotation_y(double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d R;
  R << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return R;
}

Eigen::Matrix3d rotation_z(double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

Eigen::Matrix3d rotation_BP(const Eigen::Vector3d& euler) {
  // The closed form of Eq 4, the product Rz(EUz) Ry(EUy) Rx(EUx) multiplied out.
  const double cx = std::cos(euler.x());
  const double sx = std::sin(euler.x());
  const double cy = std::cos(euler.y());
  const double sy = std::sin(euler.y());
  const double cz = std::cos(euler.z());
  const double sz = std::sin(euler.z());
  Eigen::Matrix3d R;
  R << cz * cy, -sz * cx + sy * cz * sx, sz * sx + sy * cz * cx,  //
      cy * sz, cz * cx + sz * sy * sx, -cz * sx + sz * sy * cx,   //
      -sy, cy * sx, cy * cx;
  return R;
}

RotationDerivatives rotation_BP_derivatives(const Eigen::Vector3d& euler) {
  // With the generators Mx, My, Mz (Eq 62-64): dR/dEUx = R Mx, dR/dEUz = Mz R and
  // dR/dEUy = Rz My Ry Rx = (Rz My Rz^T) R, where Rz My Rz^T = -Mx sin(EUz) + My cos(EUz).
  const Eigen::Matrix3d Rx = rotation_x(euler.x());
  const Eigen::Matrix3d Ry = rotation_y(euler.y());
  const Eigen::Matrix3d Rz = rotation_z(euler.z());
  const Eigen::Matrix3d R = Rz * Ry * Rx;
  Eigen::Matrix3d Mx;
  Mx << 0, 0, 0, 0, 0, -1, 0, 1, 0;
  Eigen::Matrix3d My;
  My << 0, 0, 1, 0, 0, 0, -1, 0, 0;
  Eigen::Matrix3d Mz;
  Mz << 0, -1, 0, 1, 0, 0, 0, 0, 0;
  const Eigen::Matrix3d My_tilde = -Mx * std::sin(euler.z()) + My * std::cos(euler.z());
  return RotationDerivatives{
      .dR_dEUx = R * Mx,
      .dR_dEUy = My_tilde * R,
      .dR_dEUz = Mz * R,
  };
}

namespace {

/// The angle reduced to (-pi, pi] (std::remainder is exact; 2 pi is the double nearest it).
double reduce_angle(double angle_rad) {
  constexpr double kPi = std::numbers::pi;
  double reduced = std::remainder(angle_rad, 2.0 * kPi);
  if (reduced <= -kPi) {
    reduced += 2.0 * kPi;
  }
  return reduced;
}

}  // namespace

Eigen::Vector3d canonical_euler(const Eigen::Vector3d& euler) {
  if (!euler.allFinite()) {
    return euler;
  }
  constexpr double kPi = std::numbers::pi;
  double x = reduce_angle(euler.x());
  double y = reduce_angle(euler.y());
  double z = reduce_angle(euler.z());
  if (y > kPi / 2 || y < -kPi / 2) {
    // Rz(z + pi) Ry(pi - y) Rx(x + pi) = Rz(z) Ry(y) Rx(x).
    y = y > 0.0 ? kPi - y : -kPi - y;
    x = reduce_angle(x + kPi);
    z = reduce_angle(z + kPi);
  }
  return {x, y, z};
}

Pose canonical_pose(const Pose& pose) { return {canonical_euler(pose.euler), pose.offset}; }

Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R_BP) {
  const double cos_y = std::hypot(R_BP(0, 0), R_BP(1, 0));
  const double y = std::atan2(-R_BP(2, 0), cos_y);
  constexpr double kGimbalLockCos = 1e-12;
  if (cos_y < kGimbalLockCos) {
    // EUy = +-pi/2: R01 = sin(EUx -+ EUz) * (+-1), R11 = cos(EUx -+ EUz); EUz = 0.
    const double sin_y = y > 0.0 ? 1.0 : -1.0;
    return canonical_euler({std::atan2(sin_y * R_BP(0, 1), R_BP(1, 1)), y, 0.0});
  }
  return canonical_euler(
      {std::atan2(R_BP(2, 1), R_BP(2, 2)), y, std::atan2(R_BP(1, 0), R_BP(0, 0))});
}

}  // namespace tmbs
