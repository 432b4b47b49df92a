#pragma once
/// \file
/// Net force and torque on the platform from six actuator forces (report Eq 11-15; NETFORCE).

#include <Eigen/Core>

#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs {

/// Forces and torques of each actuator and their sums.
struct PlatformWrench {
  Matrix36d force_B;             // Fa_i = Q_i UL_i, base frame (Eq 11) [lb]
  Matrix36d torque_P;            // Ta_i = Pp_i x (R^T Fa_i), platform frame (Eq 14) [in lb]
  Eigen::Vector3d net_force_B;   // sum of Fa_i, without the weight (Eq 11, menu option 2) [lb]
  Eigen::Vector3d net_torque_P;  // sum of Ta_i (Eq 15) [in lb]
};

/// Actuator and net forces and torques for actuator force magnitudes Q (report Eq 11, 13-15).
PlatformWrench platform_wrench(const Geometry& geometry, const ActuatorState& state,
                               const Vector6d& force_lb);

/// The net force with the weight subtracted, FORCE_z -= mass g (report Eq 12, NETFORCE) [lb].
Eigen::Vector3d net_force_with_weight_B(const PlatformWrench& wrench, double mass, double gravity);

/// The angular accelerations TORQUE_k / I_k that menu option 2 prints (ANGACp) [rad/s^2].
Eigen::Vector3d angular_acceleration_P(const PlatformWrench& wrench,
                                       const MassProperties& mass_properties);

/// The wrench map: column i is [UL_i; Pp_i x (R^T UL_i)], so that [force_B; torque_P] = W Q.
/// (W is S^T with the rows permuted: the statics dual of the rate matrix.)
Matrix6d wrench_matrix(const Geometry& geometry, const ActuatorState& state);

}  // namespace tmbs
