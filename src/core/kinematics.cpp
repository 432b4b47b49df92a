#include "tmbs/kinematics.hpp"

#include <Eigen/Geometry>

namespace tmbs {

Eigen::Vector3d platform_origin_B(const Geometry& geometry, const Pose& pose) {
  return Eigen::Vector3d(pose.offset.x(), pose.offset.y(), geometry.hgt + pose.offset.z());
}

ActuatorState actuator_state(const Geometry& geometry, const Pose& pose) {
  ActuatorState state;
  state.R_BP = rotation_BP(pose.euler);
  state.p_BoPo_B = platform_origin_B(geometry, pose);
  state.p_BoPi_B = (state.R_BP * geometry.p_PoPi_P).colwise() + state.p_BoPo_B;          // Eq 6
  state.l_BiPi_B = state.p_BoPi_B - geometry.p_BoBi_B;                                   // Eq 7, 8
  state.length = state.l_BiPi_B.colwise().norm().transpose();                            // Eq 9
  state.u_BiPi_B = state.l_BiPi_B.array().rowwise() / state.length.transpose().array();  // Eq 10
  state.leg_command = state.length.array() - geometry.dneutral;
  return state;
}

Vector6d actuator_lengths(const Geometry& geometry, const Pose& pose) {
  const Eigen::Matrix3d R_BP = rotation_BP(pose.euler);
  const Eigen::Vector3d p_BoPo_B = platform_origin_B(geometry, pose);
  const Matrix36d l_BiPi_B = ((R_BP * geometry.p_PoPi_P).colwise() + p_BoPo_B) - geometry.p_BoBi_B;
  return l_BiPi_B.colwise().norm().transpose();
}

ActuatorRates actuator_rates(const Geometry& geometry, const ActuatorState& state,
                             const Eigen::Vector3d& w_BP_P, const Eigen::Vector3d& v_BPo_B) {
  ActuatorRates rates;
  for (int i = 0; i < kActuatorCount; ++i) {
    // Eq 19: BS'_i = V_b + R (w_p x Pp_i).
    rates.v_BPi_B.col(i) = v_BPo_B + state.R_BP * w_BP_P.cross(geometry.p_PoPi_P.col(i));
    // Eq 20: the rate of change of |L_i| is the swivel velocity along the actuator.
    rates.length_rate(i) = rates.v_BPi_B.col(i).dot(state.u_BiPi_B.col(i));
  }
  return rates;
}

bool within_stroke(const Geometry& geometry, const Vector6d& length) {
  if (!geometry.stroke) {
    return true;
  }
  return (length.array() >= geometry.stroke->min_length).all() &&
         (length.array() <= geometry.stroke->max_length).all();
}

}  // namespace tmbs
