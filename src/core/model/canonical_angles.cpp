#include "tmbs/model/canonical_angles.hpp"

#include <cmath>
#include <numbers>

namespace tmbs {
namespace {

/// The angle reduced to (-pi, pi] (std::remainder is exact; 2 pi is the double nearest it).
double reduce_angle(double angle_rad) {
  constexpr double kPi = std::numbers::pi;
  if (angle_rad > -kPi && angle_rad <= kPi) {
    // What std::remainder returns here (x / 2 pi within [-1/2, 1/2], the quotient 0 with ties
    // to even), without the library call: most angles a solver returns are already reduced.
    return angle_rad;
  }
  double reduced = std::remainder(angle_rad, 2.0 * kPi);
  if (reduced <= -kPi) {
    reduced += 2.0 * kPi;
  }
  return reduced;
}

}  // namespace

Eigen::Vector3d canonical_euler_reduced(const Eigen::Vector3d& euler) {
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
  // R = Rz(EUz) Ry(EUy) Rx(EUx) (report Eq 4): R20 = -sin EUy, (R00, R10) = cos EUy (cos EUz,
  // sin EUz). EUx then comes from Rz(EUz)^T R = Ry(EUy) Rx(EUx), whose middle row is
  // (0, cos EUx, -sin EUx) for every EUy: EUx and EUz together reproduce R to round-off even
  // where EUy is near +-pi/2 and EUz alone is ill-determined.
  const double cos_y = std::hypot(R_BP(0, 0), R_BP(1, 0));
  const double y = std::atan2(-R_BP(2, 0), cos_y);
  // Gimbal lock: below 1e-12, R00 and R10 are round-off of a rotation about the vertical that
  // EUx alone can carry (EUz = 0, the documented choice).
  constexpr double kGimbalLockCos = 1e-12;
  const double z = cos_y < kGimbalLockCos ? 0.0 : std::atan2(R_BP(1, 0), R_BP(0, 0));
  const double sin_z = std::sin(z);
  const double cos_z = std::cos(z);
  const double x =
      std::atan2(sin_z * R_BP(0, 2) - cos_z * R_BP(1, 2), cos_z * R_BP(1, 1) - sin_z * R_BP(0, 1));
  return canonical_euler({x, y, z});
}

}  // namespace tmbs
