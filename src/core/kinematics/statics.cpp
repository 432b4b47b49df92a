#include "tmbs/kinematics/statics.hpp"

#include <Eigen/Geometry>

namespace tmbs {

PlatformWrench platform_wrench(const Geometry& geometry, const ActuatorState& state,
                               const Vector6d& force_lb) {
  PlatformWrench wrench;
  // Eq 11: each actuator pushes along its unit vector.
  wrench.force_B = state.u_BiPi_B.array().rowwise() * force_lb.transpose().array();
  // Eq 13, 14: the force in platform coordinates, applied at Pp_i.
  const Matrix36d force_P = state.R_BP.transpose() * wrench.force_B;
  for (int i = 0; i < kActuatorCount; ++i) {
    wrench.torque_P.col(i) = geometry.p_PoPi_P.col(i).cross(force_P.col(i));
  }
  wrench.net_force_B = wrench.force_B.rowwise().sum();
  wrench.net_torque_P = wrench.torque_P.rowwise().sum();  // Eq 15
  return wrench;
}

Eigen::Vector3d net_force_with_weight_B(const PlatformWrench& wrench, double mass, double gravity) {
  Eigen::Vector3d force_B = wrench.net_force_B;
  force_B.z() -= mass * gravity;  // Eq 12
  return force_B;
}

Eigen::Vector3d angular_acceleration_P(const PlatformWrench& wrench,
                                       const MassProperties& mass_properties) {
  return wrench.net_torque_P.cwiseQuotient(mass_properties.inertia_P);
}

Matrix6d wrench_matrix(const Geometry& geometry, const ActuatorState& state) {
  Matrix6d W;
  for (int i = 0; i < kActuatorCount; ++i) {
    W.col(i).head<3>() = state.u_BiPi_B.col(i);
    W.col(i).tail<3>() =
        geometry.p_PoPi_P.col(i).cross(state.R_BP.transpose() * state.u_BiPi_B.col(i));
  }
  return W;
}

}  // namespace tmbs
