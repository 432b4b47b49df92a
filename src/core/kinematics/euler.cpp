#include "tmbs/kinematics/euler.hpp"

#include <cmath>

namespace tmbs {

Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler, const Eigen::Vector3d& w_BP_P) {
  const double sx = std::sin(euler.x());
  const double cx = std::cos(euler.x());
  const double ty = std::tan(euler.y());
  const double cy = std::cos(euler.y());
  const double wx = w_BP_P.x();
  const double wy = w_BP_P.y();
  const double wz = w_BP_P.z();
  return Eigen::Vector3d(wx + wy * ty * sx + wz * ty * cx,  // Eq 84
                         wy * cx - wz * sx,                 //
                         (wy * sx + wz * cx) / cy);
}

bool euler_rates_defined(const Eigen::Vector3d& euler) {
  return std::abs(std::cos(euler.y())) > kEulerSingularityCos;
}

Eigen::Vector3d angular_velocity_from_euler_rates(const Eigen::Vector3d& euler,
                                                  const Eigen::Vector3d& euler_rate) {
  // w_P = EUx' e_x + Rx^T (EUy' e_y) + Rx^T Ry^T (EUz' e_z) for R = Rz Ry Rx.
  const double sx = std::sin(euler.x());
  const double cx = std::cos(euler.x());
  const double sy = std::sin(euler.y());
  const double cy = std::cos(euler.y());
  return Eigen::Vector3d(euler_rate.x() - sy * euler_rate.z(),
                         cx * euler_rate.y() + sx * cy * euler_rate.z(),
                         -sx * euler_rate.y() + cx * cy * euler_rate.z());
}

Eigen::Vector4d euler_parameter_magnitudes(const Eigen::Matrix3d& R_BP) {
  const double trace = R_BP.trace();
  return Eigen::Vector4d(std::sqrt(std::abs(trace + 1.0) / 4.0),
                         std::sqrt(std::abs(1.0 + 2.0 * R_BP(0, 0) - trace) / 4.0),
                         std::sqrt(std::abs(1.0 + 2.0 * R_BP(1, 1) - trace) / 4.0),
                         std::sqrt(std::abs(1.0 + 2.0 * R_BP(2, 2) - trace) / 4.0));
}

Eigen::Vector4d euler_parameters(const Eigen::Matrix3d& R_BP) {
  Eigen::Quaterniond q(R_BP);
  q.normalize();
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

}  // namespace tmbs
