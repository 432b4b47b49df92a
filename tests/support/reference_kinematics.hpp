#pragma once
// Reference kinematics for tests, written out independently of the library's code paths.

#include <Eigen/Geometry>

#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs::testing {

/// Lengths |p + R Pp_i - Bb_i| from a rotation and a platform origin.
inline Vector6d lengths_at(const Geometry& geometry, const Eigen::Matrix3d& R_BP,
                           const Eigen::Vector3d& p_BoPo_B) {
  Vector6d length;
  for (int i = 0; i < kActuatorCount; ++i) {
    length(i) = (p_BoPo_B + R_BP * geometry.p_PoPi_P.col(i) - geometry.p_BoBi_B.col(i)).norm();
  }
  return length;
}

/// Lengths after moving the platform for a time t at constant body angular velocity and base
/// linear velocity [w_BP_P; v_BPo_B] from a state: R(t) = R exp([w] t), p(t) = p + v t.
inline Vector6d lengths_after_motion(const Geometry& geometry, const ActuatorState& state,
                                     const Vector6d& platform_rates, double t) {
  const Eigen::Vector3d w_BP_P = platform_rates.head<3>();
  const Eigen::Matrix3d R_BP =
      state.R_BP * Eigen::AngleAxisd(w_BP_P.norm() * t, w_BP_P.normalized()).matrix();
  return lengths_at(geometry, R_BP, state.p_BoPo_B + platform_rates.tail<3>() * t);
}

}  // namespace tmbs::testing
