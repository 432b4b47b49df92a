#include "tmbs/canonical_angles.hpp"

#include <cmath>
#include <numbers>

namespace tmbs {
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
