#pragma once
/// \file
/// Equations of motion of the platform driven by six actuator forces (report section 5.9,
/// Eq 77-84; ACSL program TMBS DYNAMICS, subroutines NETFORCE, ACCEL, EULERRATE, EULERPARAM),
/// the forces that hold it at rest (Eq 12-15 solved for Q), and the quantities the report
/// prints at each communication instant (Figure 5-5).

#include <numbers>

#include <Eigen/Core>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// Options of the equations of motion.
struct DynamicsModel {
  bool gyroscopic = true;  // keep the products (Iy - Iz) wy wz ... (Eq 78); false: Eq 79
};

/// The state of the simulation: the pose and the platform rates.
struct PlatformState {
  Pose pose;                // EUx, EUy, EUz [rad]; X, Y, Z from neutral [in]
  Eigen::Vector3d w_BP_P;   // angular velocity, platform frame [rad/s]
  Eigen::Vector3d v_BPo_B;  // linear velocity of the platform origin, base frame [in/s]

  /// The platform at rest at a pose.
  static PlatformState at_rest(const Pose& pose) {
    return {pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  }
};

/// Number of scalar state variables: (EUx, EUy, EUz, X, Y, Z, wx, wy, wz, VX, VY, VZ).
inline constexpr int kStateSize = 12;
using Vector12d = Eigen::Matrix<double, kStateSize, 1>;

/// The state as (EUx, EUy, EUz, X, Y, Z, wx, wy, wz, VX, VY, VZ).
Vector12d to_vector(const PlatformState& state);
/// The state of (EUx, EUy, EUz, X, Y, Z, wx, wy, wz, VX, VY, VZ).
PlatformState state_from_vector(const Vector12d& x);

/// The time derivative of the state and the accelerations behind it.
struct StateDerivative {
  Eigen::Vector3d euler_rate;    // EUx', EUy', EUz' (Eq 84) [rad/s]
  Eigen::Vector3d v_BPo_B;       // (X, Y, Z)' = V_b [in/s]
  Eigen::Vector3d wd_BP_P;       // angular acceleration, platform frame (Eq 78/79) [rad/s^2]
  Eigen::Vector3d a_BPo_B;       // linear acceleration, base frame (Eq 77) [in/s^2]
  Eigen::Vector3d net_force_B;   // FORCE_b with the weight (Eq 12) [lb]
  Eigen::Vector3d net_torque_P;  // TORQUE_p (Eq 15) [in lb]
};

/// The state derivative for constant actuator forces Q (report Eq 12, 15, 77-84): NETFORCE's
/// weight with MassProperties::mass_dynamics and gravity, Euler's equations about the
/// principal axes, V_b' = FORCE_b / m. Undefined at EUy = +/-90 deg (see euler_rates_defined).
StateDerivative state_derivative(const Geometry& geometry, const MassProperties& mass,
                                 const DynamicsModel& model, const Vector6d& force_lb,
                                 const PlatformState& state);

/// The state derivative as a vector, ordered as to_vector (report Eq 77-84).
Vector12d state_derivative_vector(const Geometry& geometry, const MassProperties& mass,
                                  const DynamicsModel& model, const Vector6d& force_lb,
                                  const Vector12d& x);

/// Forces that hold the platform at rest at a pose.
struct HoldForces {
  Status status = Status::kOk;  // kOk, kSingularMatrix (W singular), kNonFinite
  Vector6d force_lb;            // Q_1..Q_6 [lb] (NaN unless kOk)
  ActuatorState actuators;      // lengths, unit vectors ... at the pose
  double reciprocal_condition;  // LU estimate of 1 / cond_1(W)
};

/// The six actuator forces that balance the weight at a pose at rest: W Q = [0, 0, m g, 0, 0,
/// 0] with W = wrench_matrix (report Eq 12-15 solved for Q; the cg is the platform origin).
HoldForces hold_forces(const Geometry& geometry, const MassProperties& mass, const Pose& pose);

/// The default limit on |EUy|: 89.9 deg, where tan(EUy) ~ 573 amplifies the Euler rates.
inline constexpr double kDefaultMaxAbsEulerYRad = 89.9 * std::numbers::pi / 180.0;

/// Limits of the region the model describes, besides the base plane and the stroke.
struct ValidityLimits {
  double max_abs_euler_y_rad =
      kDefaultMaxAbsEulerYRad;  // |EUy| at or beyond which Eq 84 is taken as singular [rad]
};

/// kOk, or the first reason the state is outside the model: kNonFinite, kEulerSingularity
/// (|EUy| >= the limit), kBelowBase (HGT + Z <= 0), kOutsideStroke (Geometry::stroke).
Status check_state(const Geometry& geometry, const ValidityLimits& limits,
                   const PlatformState& state);

/// Everything Figure 5-5 prints at a communication instant.
struct DynamicsReport {
  ActuatorState actuators;                 // lengths, length - DNEUTRAL, unit vectors ...
  Vector6d length_rate;                    // LD = S [w_BP_P; v_BPo_B] (Eq 23) [in/s]
  Eigen::Vector3d euler;                   // EUx, EUy, EUz [rad]
  Eigen::Vector3d euler_rate;              // (Eq 84) [rad/s]
  Eigen::Vector3d offset;                  // X, Y, Z [in]
  Eigen::Vector3d v_BPo_B;                 // [in/s]
  Eigen::Vector3d a_BPo_B;                 // [in/s^2]
  Eigen::Vector3d w_BP_P;                  // [rad/s]
  Eigen::Vector3d wd_BP_P;                 // [rad/s^2]
  Eigen::Vector3d w_BP_B;                  // R_BP w_BP_P [rad/s]
  Eigen::Vector3d wd_BP_B;                 // R_BP wd_BP_P (= d/dt w_BP_B) [rad/s^2]
  Eigen::Vector4d euler_magnitude;         // EULERPARAM's |e0|..|e3|
  Eigen::Vector4d quaternion;              // the signed unit quaternion (e0 >= 0) of R_BP
  bool has_decoupling = false;             // whether D below was computed
  Status decoupling_status = Status::kOk;  // kSingularMatrix: S singular, D is NaN
  Matrix6d D;                              // S^-T diag(I, m, m, m) S^-1 (Eq 40-43) [lb s^2/in]
};

/// The report quantities of a state (Figure 5-5); D with MassProperties::mass_dynamics when
/// `with_decoupling`. The state must satisfy euler_rates_defined.
DynamicsReport dynamics_report(const Geometry& geometry, const MassProperties& mass,
                               const DynamicsModel& model, const Vector6d& force_lb,
                               const PlatformState& state, bool with_decoupling);

/// Kinetic energy 1/2 w^T I w + 1/2 m v^2 [in lb].
double kinetic_energy(const MassProperties& mass, const PlatformState& state);

/// Angular momentum about the cg in the platform frame, I w_BP_P [in lb s].
Eigen::Vector3d angular_momentum_P(const MassProperties& mass, const PlatformState& state);

}  // namespace tmbs
