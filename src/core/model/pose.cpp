#include "tmbs/model/pose.hpp"

#include <cmath>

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

}  // namespace tmbs
