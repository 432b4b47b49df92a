#pragma once
/// \file
/// The inverse problem of the report's dynamics (section 5.9): the actuator accelerations and
/// the six actuator forces that make the platform follow a given motion. Newton-Euler of the
/// platform as TMBS DYNAMICS models it (Eq 12, 15, 77-79; the cg at the platform origin, the
/// weight along -Z of B), solved for Q through the wrench map of Eq 11-15. `hold_forces`
/// (dynamics.hpp) is its special case at rest.

#include <Eigen/Core>

#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/model/status.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs {

/// A pose with the platform rates and accelerations at one instant.
struct PlatformMotion {
  Pose pose;                // EUx, EUy, EUz [rad]; X, Y, Z from neutral [in]
  Eigen::Vector3d w_BP_P;   // angular velocity, platform frame [rad/s]
  Eigen::Vector3d v_BPo_B;  // velocity of the platform origin, base frame [in/s]
  Eigen::Vector3d wd_BP_P;  // angular acceleration, platform frame (d/dt of w_BP_P) [rad/s^2]
  Eigen::Vector3d a_BPo_B;  // acceleration of the platform origin, base frame [in/s^2]

  /// The motion at rest at a pose.
  static PlatformMotion at_rest(const Pose& pose) {
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    return {pose, zero, zero, zero, zero};
  }
};

/// Actuator rates and accelerations.
struct ActuatorAccelerations {
  Matrix36d v_BPi_B;      // swivel point velocities BS'_i (Eq 19) [in/s]
  Vector6d length_rate;   // LD_i = BS'_i . UL_i (Eq 20, = S [w; V], Eq 23) [in/s]
  Vector6d length_accel;  // LDD_i = d/dt LD_i [in/s^2]
};

/// LD and LDD at a state (Eq 19-20 and their time derivative): with l_i = L_i UL_i,
/// l_i'' = A + R (w' x Pp_i) + R (w x (w x Pp_i)) and
/// LDD_i = UL_i . l_i'' + (|BS'_i|^2 - LD_i^2) / L_i, the last two terms the velocity products.
ActuatorAccelerations actuator_accelerations(const Geometry& geometry, const ActuatorState& state,
                                             const PlatformMotion& motion);

/// The wrench [force_B; torque_P] the actuators must supply for a motion (Eq 12, 15, 77-79 solved
/// for the actuator wrench): force_B = m (A + g e_z), torque_P = I w' + w x (I w) (Eq 78; Eq 79
/// without the products when the model has no gyroscopic terms). m is mass_dynamics.
Vector6d required_wrench(const MassProperties& mass, const DynamicsModel& model,
                         const PlatformMotion& motion);

/// Everything the inverse dynamics gives at one instant.
struct InverseDynamicsResult {
  /// kOk; kNonFinite (an input is not finite), kBelowBase (HGT + Z <= 0), kSingularMatrix (the
  /// wrench map W is singular: no forces).
  Status status = Status::kOk;
  ActuatorState actuators;      // lengths, unit vectors, leg commands ... (Eq 6-10)
  ActuatorAccelerations rates;  // LD, LDD
  Vector6d force_lb;            // Q_1..Q_6 with W Q = required_wrench (NaN unless kOk) [lb]
  Vector6d power_in_lb_s;       // P_i = Q_i LD_i [in lb/s]
  /// 1 / cond_1(W): from the computed inverse where that is at least twice the threshold
  /// kMinReciprocalCondition, else the LU estimate (the number the singular test compares).
  double reciprocal_condition;
};

/// The actuator forces that produce a motion: W Q = [m (A + g e_z); I w' + w x (I w)], W the
/// wrench map (report Eq 11-15 with Eq 77-79), and the lengths, rates, accelerations and powers
/// beside them. At rest it is hold_forces.
InverseDynamicsResult inverse_dynamics(const Geometry& geometry, const MassProperties& mass,
                                       const DynamicsModel& model, const PlatformMotion& motion);

/// Potential energy of the weight, m g Z, relative to the neutral height [in lb].
double potential_energy(const MassProperties& mass, const Pose& pose);

}  // namespace tmbs
