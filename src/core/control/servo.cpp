#include "tmbs/control/servo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "tmbs/control/hydraulics.hpp"
#include "tmbs/kinematics/euler.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"

namespace tmbs {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The decoupling D u = S^-T diag(I, m) S^-1 u without forming D (Eq 40-43).
Vector6d decoupling_times(const Eigen::PartialPivLU<Matrix6d>& lu, const MassProperties& mass,
                          const Vector6d& u) {
  Vector6d y = lu.solve(u);
  y.head<3>() = y.head<3>().cwiseProduct(mass.inertia_P);
  y.tail<3>() *= mass.mass_dynamics;
  return lu.transpose().solve(y);
}

/// The dynamic-size matrix with a fixed upper bound: no heap allocation.
using BoundedMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kServoStateSize, kServoStateSize>;
using BoundedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kServoStateSize, 1>;

/// The scale of a finite-difference step in each closed-loop state.
double difference_step(int index, const ServoParameters& parameters) {
  if (index < kServoActuatorOffset) {
    return 1e-6;  // [rad, in, rad/s, in/s]: 1e-6 of their natural unit
  }
  if (index < kServoSpoolOffset) {
    return parameters.actuator == ActuatorType::kHydraulic ? 1e-4 : 1e-3;  // [psi] or [lb]
  }
  if (index < kServoIntegralOffset) {
    return 1e-9;  // unit spool stroke
  }
  return 1e-8;  // [in s]
}

/// The Jacobian of the closed-loop field in the states in use, by central differences.
BoundedMatrix field_jacobian(const Geometry& geometry, const MassProperties& mass,
                             const ServoController& controller, const LengthCommand& command,
                             const ServoVector& x, int size) {
  BoundedMatrix J(size, size);
  for (int col = 0; col < size; ++col) {
    const int j = servo_state_index(col, controller.parameters);
    const double h = difference_step(j, controller.parameters);
    ServoVector plus = x;
    ServoVector minus = x;
    plus(j) += h;
    minus(j) -= h;
    const ServoVector f_plus = servo_evaluate(geometry, mass, controller, command, plus).derivative;
    const ServoVector f_minus =
        servo_evaluate(geometry, mass, controller, command, minus).derivative;
    for (int row = 0; row < size; ++row) {
      const int i = servo_state_index(row, controller.parameters);
      J(row, col) = (f_plus(i) - f_minus(i)) / (2.0 * h);
    }
  }
  return J;
}

/// The spool command of a hydraulic leg (unit stroke): in proportion to the force error
/// [lb], less the load pressure [psi] fed back, plus the opening whose rated flow passes the
/// piston's flow at the leg's rate [in/s]; within the spool's stroke.
double spool_command_of(const HydraulicParameters& h, double force_error_lb, double pressure_psi,
                        double length_rate) {
  double command = h.force_gain_per_lb * force_error_lb;
  if (h.pressure_feedback_per_psi != 0.0) {
    command -= h.pressure_feedback_per_psi * pressure_psi;
  }
  if (h.velocity_feedforward != 0.0) {
    command += h.velocity_feedforward * h.piston_area_in2 * length_rate /
               (h.valve_gain * std::sqrt(h.supply_pressure_psi));
  }
  return std::clamp(command, -1.0, 1.0);
}

/// The forces that hold the weight at the pose whose S the LU factorises: S^T Q = [0; m g e_z]
/// (Eq 12, 15; m is mass_dynamics).
Vector6d weight_hold_forces(const Eigen::PartialPivLU<Matrix6d>& lu, const MassProperties& mass) {
  Vector6d weight = Vector6d::Zero();
  weight(5) = mass.mass_dynamics * mass.gravity;
  return lu.transpose().solve(weight);
}

}  // namespace

ServoGains servo_gains(const ServoParameters& parameters) {
  const double wn = kTwoPi * parameters.natural_frequency_hz;
  return {wn * wn, 2.0 * parameters.damping * wn, parameters.integral ? 0.1 * wn * wn * wn : 0.0};
}

void commanded_angular_motion(const CommandedMotion& motion, Eigen::Vector3d& w_BP_P,
                              Eigen::Vector3d& wd_BP_P) {
  const Eigen::Vector3d& eu = motion.pose.euler;
  const Eigen::Vector3d& r = motion.euler_rate;
  const Eigen::Vector3d& q = motion.euler_accel;
  const double sx = std::sin(eu.x());
  const double cx = std::cos(eu.x());
  const double sy = std::sin(eu.y());
  const double cy = std::cos(eu.y());
  w_BP_P = angular_velocity_from_euler_rates(eu, r);
  // d/dt of w = (a - sy c, cx b + sx cy c, -sx b + cx cy c) with (a, b, c) = the Euler rates.
  wd_BP_P.x() = q.x() - sy * q.z() - cy * r.y() * r.z();
  wd_BP_P.y() = cx * q.y() - sx * r.x() * r.y() + sx * cy * q.z() +
                (cx * r.x() * cy - sx * sy * r.y()) * r.z();
  wd_BP_P.z() = -sx * q.y() - cx * r.x() * r.y() + cx * cy * q.z() +
                (-sx * r.x() * cy - cx * sy * r.y()) * r.z();
}

LengthCommand length_command(const Geometry& geometry, const MassProperties& mass,
                             const ServoParameters& parameters, const CommandedMotion& motion) {
  LengthCommand command;
  Eigen::Vector3d w_BP_P;
  Eigen::Vector3d wd_BP_P;
  commanded_angular_motion(motion, w_BP_P, wd_BP_P);
  const ActuatorState actuators = actuator_state(geometry, motion.pose);
  const Matrix6d S = rate_matrix(geometry, actuators);
  Vector6d platform_rates;
  platform_rates << w_BP_P, motion.offset_rate;
  command.length = actuators.length;
  command.length_rate = S * platform_rates;  // Eq 23
  const PlatformMotion platform =
      parameters.feedforward == Feedforward::kMotion
          ? PlatformMotion{motion.pose, w_BP_P, motion.offset_rate, wd_BP_P, motion.offset_accel}
          : PlatformMotion::at_rest(motion.pose);
  const InverseDynamicsResult ff = inverse_dynamics(geometry, mass, parameters.model, platform);
  command.force_ff_lb = ff.force_lb;
  command.status = ff.status;
  if (parameters.feedforward == Feedforward::kWeight) {
    command.weight_ff_lb = ff.force_lb;
  } else {
    command.weight_ff_lb = weight_hold_forces(Eigen::PartialPivLU<Matrix6d>(S), mass);
  }
  if (command.status == Status::kOk &&
      (!command.length.allFinite() || !command.length_rate.allFinite())) {
    command.status = Status::kNonFinite;
  }
  return command;
}

ServoController make_servo_controller(const Geometry& geometry, const MassProperties& mass,
                                      const ServoParameters& parameters) {
  ServoController controller;
  controller.parameters = parameters;
  controller.gains = servo_gains(parameters);
  const ActuatorState neutral = actuator_state(geometry, Pose::neutral());
  const RateMatrices matrices =
      rate_matrices(geometry, neutral, mass.inertia_P, mass.mass_dynamics);
  controller.status = matrices.status;
  controller.effective_mass = matrices.D.diagonal();
  const InverseDynamicsResult hold =
      inverse_dynamics(geometry, mass, parameters.model, PlatformMotion::at_rest(Pose::neutral()));
  controller.hold_neutral_lb = hold.force_lb;
  if (controller.status == Status::kOk) {
    controller.status = hold.status;
  }
  return controller;
}

ServoEvaluation servo_evaluate(const Geometry& geometry, const MassProperties& mass,
                               const ServoController& controller, const LengthCommand& command,
                               const ServoVector& x) {
  const ServoParameters& p = controller.parameters;
  const ServoGains& k = controller.gains;
  ServoEvaluation out;
  out.derivative.setZero();
  const PlatformState state = state_from_vector(x.head<kStateSize>());
  const ActuatorState actuators = actuator_state(geometry, state.pose);
  const Matrix6d S = rate_matrix(geometry, actuators);
  Vector6d platform_rates;
  platform_rates << state.w_BP_P, state.v_BPo_B;
  out.length = actuators.length;
  out.length_rate = S * platform_rates;  // Eq 23
  out.error = command.length - out.length;
  out.error_rate = command.length_rate - out.length_rate;
  const Vector6d integral = x.segment<6>(kServoIntegralOffset);

  // The control law: the length accelerations asked of each loop, then the forces.
  const Eigen::PartialPivLU<Matrix6d> lu(S);
  if (!(lu.rcond() >= kMinReciprocalCondition)) {
    out.status = Status::kSingularMatrix;
    out.force_command_lb.setConstant(kNaN);
    out.force_lb.setConstant(kNaN);
    out.derivative.setConstant(kNaN);
    return out;
  }
  Vector6d force_command;
  if (p.scheme == ControlScheme::kDecoupled) {
    const Vector6d rate_term =
        p.feedforward == Feedforward::kMotion ? out.error_rate : Vector6d(-out.length_rate);
    const Vector6d u = k.kp * out.error + k.kd * rate_term + k.ki * integral;
    force_command = command.force_ff_lb + decoupling_times(lu, mass, u);
    // The weight fed forward at the actual pose: S^T Q_w = [0; m g e_z] exactly there, so that
    // a pose error does not leave the commanded pose's hold forces pushing the platform across
    // the other degrees of freedom (a roll error into sway).
    force_command += weight_hold_forces(lu, mass) - command.weight_ff_lb;
  } else {
    const Vector6d u = k.kp * out.error - k.kd * out.length_rate + k.ki * integral;
    force_command = controller.hold_neutral_lb + controller.effective_mass.cwiseProduct(u);
  }

  // Saturation, then the actuators.
  double low = p.force_min_lb;
  double high = p.force_max_lb;
  if (p.actuator == ActuatorType::kHydraulic) {
    low = std::max(low, -p.hydraulic.force_limit_lb);
    high = std::min(high, p.hydraulic.force_limit_lb);
  }
  Vector6d saturated;
  for (int i = 0; i < kActuatorCount; ++i) {
    saturated(i) = std::clamp(force_command(i), low, high);
    // Conditional integration: a saturated loop does not wind its integral up.
    if (p.integral) {
      const bool wind_up = (force_command(i) > high && out.error(i) > 0.0) ||
                           (force_command(i) < low && out.error(i) < 0.0);
      out.derivative(kServoIntegralOffset + i) = wind_up ? 0.0 : out.error(i);
    }
  }
  out.force_command_lb = saturated;
  switch (p.actuator) {
    case ActuatorType::kIdeal:
      out.force_lb = saturated;
      break;
    case ActuatorType::kLag: {
      out.force_lb = x.segment<6>(kServoActuatorOffset);
      const double w = kTwoPi * p.actuator_bandwidth_hz;
      out.derivative.segment<6>(kServoActuatorOffset) = w * (saturated - out.force_lb);
      break;
    }
    case ActuatorType::kHydraulic: {
      const HydraulicParameters& h = p.hydraulic;
      const double area = h.piston_area_in2;
      const double w_valve = kTwoPi * h.valve_bandwidth_hz;
      const double stiffness = 4.0 * h.bulk_modulus_psi / h.total_volume_in3;
      for (int i = 0; i < kActuatorCount; ++i) {
        // The load pressure PL the relief valves leave of the pressure state [psi].
        const double pressure_state = x(kServoActuatorOffset + i);
        const double pressure = relieved_load_pressure(h, pressure_state);
        const double spool = x(kServoSpoolOffset + i);  // x, unit stroke
        out.force_lb(i) = area * pressure;
        const double spool_command =
            spool_command_of(h, saturated(i) - out.force_lb(i), pressure, out.length_rate(i));
        out.derivative(kServoSpoolOffset + i) = w_valve * (spool_command - spool);
        // Q = Kv x sqrt(|Ps - sign(x) PL|) sign(Ps - sign(x) PL);
        // PL' = 4 beta / Vt (Q - A LD - Ctp PL), held at the relief pressure.
        const double flow = valve_flow(h, spool, pressure);
        out.derivative(kServoActuatorOffset + i) = relieved_pressure_rate(
            h, pressure_state,
            stiffness * (flow - area * out.length_rate(i) - h.leakage_in3_per_s_psi * pressure));
      }
      break;
    }
  }

  // The platform (Eq 77-84) with its wrench by virtual work, [T_P; F_B] = S^T Q (Eq 11-15).
  const Vector6d wrench = S.transpose() * out.force_lb;
  Eigen::Vector3d moment = wrench.head<3>();
  if (p.model.gyroscopic) {
    moment -= state.w_BP_P.cross(mass.inertia_P.cwiseProduct(state.w_BP_P));  // Eq 78
  }
  out.derivative.segment<3>(0) = euler_rates(state.pose.euler, state.w_BP_P);  // Eq 84
  out.derivative.segment<3>(3) = state.v_BPo_B;
  out.derivative.segment<3>(6) = moment.cwiseQuotient(mass.inertia_P);
  out.derivative.segment<3>(9) = wrench.tail<3>() / mass.mass_dynamics;  // Eq 77
  out.derivative(11) -= mass.gravity;                                    // the weight, Eq 12
  if (!out.derivative.allFinite()) {
    out.status = Status::kNonFinite;
  }
  return out;
}

ServoVector servo_rest_state(const Geometry& geometry, const MassProperties& mass,
                             const ServoController& controller, const Pose& pose) {
  const ServoParameters& p = controller.parameters;
  ServoVector x = ServoVector::Zero();
  x.head<kStateSize>() = to_vector(PlatformState::at_rest(pose));
  const Vector6d hold =
      inverse_dynamics(geometry, mass, p.model, PlatformMotion::at_rest(pose)).force_lb;
  if (p.actuator == ActuatorType::kLag) {
    x.segment<6>(kServoActuatorOffset) = hold;
  } else if (p.actuator == ActuatorType::kHydraulic) {
    const HydraulicParameters& h = p.hydraulic;
    for (int i = 0; i < kActuatorCount; ++i) {
      const double pressure = hold(i) / h.piston_area_in2;
      x(kServoActuatorOffset + i) = pressure;
      // The spool that passes the leakage flow at this pressure.
      const double drop =
          std::max(0.0, h.supply_pressure_psi - std::copysign(1.0, pressure) * pressure);
      x(kServoSpoolOffset + i) =
          drop > 0.0 ? h.leakage_in3_per_s_psi * pressure / (h.valve_gain * std::sqrt(drop)) : 0.0;
    }
  }
  return x;
}

Status servo_equilibrium(const Geometry& geometry, const MassProperties& mass,
                         const ServoController& controller, const Pose& pose, ServoVector& x) {
  const ServoParameters& p = controller.parameters;
  const LengthCommand command = length_command(geometry, mass, p, CommandedMotion::at_rest(pose));
  x = servo_rest_state(geometry, mass, controller, pose);
  if (command.status != Status::kOk) {
    return command.status;
  }
  const int size = servo_state_count(p);
  const auto residual_of = [&](const ServoVector& y) {
    BoundedVector r(size);
    const ServoVector f = servo_evaluate(geometry, mass, controller, command, y).derivative;
    for (int row = 0; row < size; ++row) {
      r(row) = f(servo_state_index(row, p));
    }
    return r;
  };
  // Newton's method; the residual is the scaled state derivative, zero at the equilibrium.
  for (int iteration = 0; iteration < 20; ++iteration) {
    const BoundedVector r = residual_of(x);
    if (!r.allFinite()) {
      return Status::kNonFinite;
    }
    // At rest with balanced actuators the ideal and lag loops are exactly in equilibrium; the
    // hydraulic loop needs a force error to pass the leakage. 1e-12 of the scale of each
    // derivative is round-off.
    if (r.cwiseAbs().maxCoeff() <= 1e-11) {
      return Status::kOk;
    }
    const BoundedMatrix J = field_jacobian(geometry, mass, controller, command, x, size);
    const Eigen::FullPivLU<BoundedMatrix> lu(J);
    if (!lu.isInvertible()) {
      return Status::kSingularMatrix;
    }
    const BoundedVector dx = lu.solve(r);
    for (int row = 0; row < size; ++row) {
      x(servo_state_index(row, p)) -= dx(row);
    }
  }
  const BoundedVector r = residual_of(x);
  return r.cwiseAbs().maxCoeff() <= 1e-8 ? Status::kOk : Status::kNotConverged;
}

ServoLinearization linearize_servo(const Geometry& geometry, const MassProperties& mass,
                                   const ServoController& controller, const Pose& pose) {
  ServoLinearization lin;
  lin.size = servo_state_count(controller.parameters);
  lin.A.setZero();
  lin.poles.setConstant(std::complex<double>(kNaN, kNaN));
  lin.status = servo_equilibrium(geometry, mass, controller, pose, lin.equilibrium);
  const LengthCommand command =
      length_command(geometry, mass, controller.parameters, CommandedMotion::at_rest(pose));
  lin.equilibrium_residual = servo_evaluate(geometry, mass, controller, command, lin.equilibrium)
                                 .derivative.cwiseAbs()
                                 .maxCoeff();
  if (lin.status != Status::kOk) {
    return lin;
  }
  const BoundedMatrix J =
      field_jacobian(geometry, mass, controller, command, lin.equilibrium, lin.size);
  lin.A.topLeftCorner(lin.size, lin.size) = J;
  const Eigen::EigenSolver<BoundedMatrix> solver(J, false);
  if (solver.info() != Eigen::Success) {
    lin.status = Status::kNotConverged;
    return lin;
  }
  auto eigenvalues = solver.eigenvalues();
  std::sort(eigenvalues.begin(), eigenvalues.end(),
            [](const std::complex<double>& a, const std::complex<double>& b) {
              return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
            });
  lin.poles.head(lin.size) = eigenvalues;
  return lin;
}

}  // namespace tmbs
