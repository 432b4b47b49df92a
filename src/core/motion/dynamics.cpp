#include "tmbs/motion/dynamics.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "tmbs/kinematics/euler.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/model/validity.hpp"

namespace tmbs {

Vector12d to_vector(const PlatformState& state) {
  Vector12d x;
  x << state.pose.euler, state.pose.offset, state.w_BP_P, state.v_BPo_B;
  return x;
}

PlatformState state_from_vector(const Vector12d& x) {
  return {Pose{x.segment<3>(0), x.segment<3>(3)}, x.segment<3>(6), x.segment<3>(9)};
}

namespace {

/// Euler's equations about the principal axes (Eq 78 with the products, Eq 79 without).
Eigen::Vector3d angular_acceleration(const Eigen::Vector3d& inertia_P,
                                     const Eigen::Vector3d& torque_P, const Eigen::Vector3d& w_BP_P,
                                     bool gyroscopic) {
  Eigen::Vector3d moment = torque_P;
  if (gyroscopic) {
    const double ix = inertia_P.x();
    const double iy = inertia_P.y();
    const double iz = inertia_P.z();
    moment.x() += (iy - iz) * w_BP_P.y() * w_BP_P.z();
    moment.y() += (iz - ix) * w_BP_P.z() * w_BP_P.x();
    moment.z() += (ix - iy) * w_BP_P.x() * w_BP_P.y();
  }
  return moment.cwiseQuotient(inertia_P);
}

}  // namespace

StateDerivative state_derivative(const Geometry& geometry, const MassProperties& mass,
                                 const DynamicsModel& model, const Vector6d& force_lb,
                                 const PlatformState& state) {
  const ActuatorState actuators = actuator_state(geometry, state.pose);
  const PlatformWrench wrench = platform_wrench(geometry, actuators, force_lb);
  StateDerivative derivative;
  derivative.net_force_B = net_force_with_weight_B(wrench, mass.mass_dynamics, mass.gravity);
  derivative.net_torque_P = wrench.net_torque_P;
  derivative.euler_rate = euler_rates(state.pose.euler, state.w_BP_P);  // Eq 84
  derivative.v_BPo_B = state.v_BPo_B;
  derivative.wd_BP_P =
      angular_acceleration(mass.inertia_P, wrench.net_torque_P, state.w_BP_P, model.gyroscopic);
  derivative.a_BPo_B = derivative.net_force_B / mass.mass_dynamics;  // Eq 77
  return derivative;
}

Vector12d state_derivative_vector(const Geometry& geometry, const MassProperties& mass,
                                  const DynamicsModel& model, const Vector6d& force_lb,
                                  const Vector12d& x) {
  const StateDerivative d = state_derivative(geometry, mass, model, force_lb, state_from_vector(x));
  Vector12d dx;
  dx << d.euler_rate, d.v_BPo_B, d.wd_BP_P, d.a_BPo_B;
  return dx;
}

HoldForces hold_forces(const Geometry& geometry, const MassProperties& mass, const Pose& pose) {
  HoldForces hold;
  hold.actuators = actuator_state(geometry, pose);
  hold.force_lb.setConstant(std::numeric_limits<double>::quiet_NaN());
  hold.reciprocal_condition = 0.0;
  // A pose whose lengths or unit vectors overflow (Eq 6-10) has no wrench matrix.
  if (actuator_state_status(hold.actuators) != Status::kOk) {
    hold.status = Status::kNonFinite;
    return hold;
  }
  const Matrix6d W = wrench_matrix(geometry, hold.actuators);
  const Eigen::PartialPivLU<Matrix6d> lu(W);
  // A zero pivot makes the estimate NaN: report it as 0, exactly singular (as rate_matrices).
  const double reciprocal_condition = lu.rcond();
  hold.reciprocal_condition = std::isfinite(reciprocal_condition) ? reciprocal_condition : 0.0;
  // W has the scale of S (unit-vector rows and moment arms of order the joint radius), so
  // the threshold of rate_matrices applies.
  if (!(hold.reciprocal_condition >= kMinReciprocalCondition)) {
    hold.status = Status::kSingularMatrix;
    return hold;
  }
  Vector6d weight_balance;  // [force_B; torque_P] the actuators must supply (Eq 12, 15)
  weight_balance << 0.0, 0.0, mass.mass_dynamics * mass.gravity, 0.0, 0.0, 0.0;
  hold.force_lb = lu.solve(weight_balance);
  // A weight beyond double's range (mass g overflowing) gives no forces either.
  hold.status = hold.force_lb.allFinite() ? Status::kOk : Status::kNonFinite;
  return hold;
}

Status check_state(const Geometry& geometry, const ValidityLimits& limits,
                   const PlatformState& state) {
  if (!to_vector(state).allFinite()) {
    return Status::kNonFinite;
  }
  if (!(std::abs(state.pose.euler.y()) < limits.max_abs_euler_y_rad) ||
      !euler_rates_defined(state.pose.euler)) {
    return Status::kEulerSingularity;
  }
  if (geometry.hgt + state.pose.offset.z() <= 0.0) {
    return Status::kBelowBase;
  }
  // A finite pose can still be too far out for its lengths (X = 1e308): no report of it.
  const Vector6d length = actuator_lengths(geometry, state.pose);
  if (!length.allFinite()) {
    return Status::kNonFinite;
  }
  if (geometry.stroke && !within_stroke(geometry, length)) {
    return Status::kOutsideStroke;
  }
  return Status::kOk;
}

DynamicsReport dynamics_report(const Geometry& geometry, const MassProperties& mass,
                               const DynamicsModel& model, const Vector6d& force_lb,
                               const PlatformState& state, bool with_decoupling) {
  DynamicsReport report;
  report.actuators = actuator_state(geometry, state.pose);
  const Matrix6d S = rate_matrix(geometry, report.actuators);
  Vector6d platform_rates;
  platform_rates << state.w_BP_P, state.v_BPo_B;
  report.length_rate = actuator_rates_from_platform_rates(S, platform_rates);  // Eq 23
  const StateDerivative derivative = state_derivative(geometry, mass, model, force_lb, state);
  report.euler = state.pose.euler;
  report.euler_rate = derivative.euler_rate;
  report.offset = state.pose.offset;
  report.v_BPo_B = state.v_BPo_B;
  report.a_BPo_B = derivative.a_BPo_B;
  report.w_BP_P = state.w_BP_P;
  report.wd_BP_P = derivative.wd_BP_P;
  // d/dt (R w) = R (w x w) + R w' = R w': the base-frame acceleration is R times w'.
  report.w_BP_B = report.actuators.R_BP * state.w_BP_P;
  report.wd_BP_B = report.actuators.R_BP * derivative.wd_BP_P;
  report.euler_magnitude = euler_parameter_magnitudes(report.actuators.R_BP);
  report.quaternion = euler_parameters(report.actuators.R_BP);
  report.has_decoupling = with_decoupling;
  if (with_decoupling) {
    const RateMatrices matrices =
        rate_matrices(geometry, report.actuators, mass.inertia_P, mass.mass_dynamics);
    report.decoupling_status = matrices.status;
    report.D = matrices.D;  // NaN when S is singular
  } else {
    report.D.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return report;
}

double kinetic_energy(const MassProperties& mass, const PlatformState& state) {
  return 0.5 * state.w_BP_P.dot(mass.inertia_P.cwiseProduct(state.w_BP_P)) +
         0.5 * mass.mass_dynamics * state.v_BPo_B.squaredNorm();
}

Eigen::Vector3d angular_momentum_P(const MassProperties& mass, const PlatformState& state) {
  return mass.inertia_P.cwiseProduct(state.w_BP_P);
}

}  // namespace tmbs
