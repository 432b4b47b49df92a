#pragma once
/// \file
/// Position and rate kinematics: swivel points, actuator vectors and lengths (report Eq 6-10),
/// swivel point velocities and actuator rates (Eq 16-20).

#include <Eigen/Core>

#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs {

/// Everything subroutine ACTUATOR computes at a pose.
struct ActuatorState {
  Eigen::Matrix3d R_BP;      // platform to base rotation (Eq 4)
  Eigen::Vector3d p_BoPo_B;  // platform origin (X, Y, HGT + Z) [in]
  Matrix36d p_BoPi_B;        // swivel points BS_i (Eq 6) [in]
  Matrix36d l_BiPi_B;        // actuator vectors L_i (Eq 7, 8) [in]
  Vector6d length;           // |L_i| (Eq 9) [in]
  Matrix36d u_BiPi_B;        // unit vectors UL_i (Eq 10)
  Vector6d leg_command;      // |L_i| - DNEUTRAL [in]
};

/// The platform origin in the base frame, (X, Y, HGT + Z) [in].
Eigen::Vector3d platform_origin_B(const Geometry& geometry, const Pose& pose);

/// Swivel points, actuator vectors, lengths, unit vectors and leg commands (report Eq 6-10).
ActuatorState actuator_state(const Geometry& geometry, const Pose& pose);

/// Actuator lengths alone (report Eq 6-9), the fast path of pose to lengths: sin and cos by the
/// batch's kernel (within about 1 ulp), the same bits as actuator_lengths_batch.
Vector6d actuator_lengths(const Geometry& geometry, const Pose& pose);

/// Swivel point velocities and actuator rates at a pose.
struct ActuatorRates {
  Matrix36d v_BPi_B;     // swivel point velocities BS'_i in B (Eq 19) [in/s]
  Vector6d length_rate;  // actuator rates LV_i = BS'_i . UL_i (Eq 20) [in/s]
};

/// Actuator rates from the platform's angular velocity (P frame) and linear velocity (B frame)
/// (report Eq 16-20).
ActuatorRates actuator_rates(const Geometry& geometry, const ActuatorState& state,
                             const Eigen::Vector3d& w_BP_P, const Eigen::Vector3d& v_BPo_B);

/// Whether every length lies within the geometry's stroke limits (true when there are none).
bool within_stroke(const Geometry& geometry, const Vector6d& length);

}  // namespace tmbs
