#include "tmbs/kinematics/kinematics.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>

#include "fast/sin_cos_kernel.hpp"
#include "fast/vector_clones.hpp"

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

TMBS_VECTOR_CLONES
Vector6d actuator_lengths(const Geometry& geometry, const Pose& pose) {
  // The arithmetic of actuator_lengths_batch for one pose, operation for operation, so that
  // the two give the same bits: sin and cos by the kernel of the batch (within about 1 ulp,
  // three libm calls cost twice the rest), R_BP in the closed form of rotation_BP, and each
  // component of L_i summed left to right.
  detail::Lanes4 s;
  detail::Lanes4 c;
  detail::sin_cos_angles(pose.euler.x(), pose.euler.y(), pose.euler.z(), s, c);
  const detail::RotationEntries rotation = detail::rotation_from_sin_cos(s, c);
  const auto& R = rotation.r;
  const double origin[3] = {pose.offset.x(), pose.offset.y(), geometry.hgt + pose.offset.z()};
  // Eq 6-9, L_i = R Pp_i + P_b - Bb_i and |L_i|, one actuator per SIMD lane.
  const double* platform = geometry.p_PoPi_P.data();  // column-major: joint i at 3 i
  const double* base = geometry.p_BoBi_B.data();
  Vector6d length;
  for (int i = 0; i < kActuatorCount; ++i) {
    const double px = platform[3 * i];
    const double py = platform[3 * i + 1];
    const double pz = platform[3 * i + 2];
    const double lx = R[0][0] * px + R[0][1] * py + R[0][2] * pz + origin[0] - base[3 * i];
    const double ly = R[1][0] * px + R[1][1] * py + R[1][2] * pz + origin[1] - base[3 * i + 1];
    const double lz = R[2][0] * px + R[2][1] * py + R[2][2] * pz + origin[2] - base[3 * i + 2];
    length(i) = std::sqrt(lx * lx + ly * ly + lz * lz);
  }
  return length;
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
