#include "tmbs/control/hydraulics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/validity.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"

namespace tmbs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Eigenvalues closer than this share of the largest are taken as one repeated value: the
/// TMBS's pairs at neutral differ by round-off (1e-14), and a gap of 1e-6 still fixes the
/// eigenvectors to about eps / 1e-6 = 2e-10.
constexpr double kRepeatedShare = 1e-6;

/// The basis of a repeated eigenvalue's columns [first, first + count) of `y` (the modes
/// scaled by M^1/2) that makes sum_i i y_i^2 stationary, in ascending order of it. The block's
/// weighted index (between 1 and 6) is diagonalised within a 6x6 matrix whose other diagonal
/// entries, 100 and up, keep their eigenvectors out of the block.
void settle_repeated(Matrix6d& y, int first, int count) {
  Vector6d index;
  index << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  const Matrix6d weighted_all = y.transpose() * index.asDiagonal() * y;
  Matrix6d weighted = Matrix6d::Zero();
  for (int k = 0; k < 6; ++k) {
    weighted(k, k) = 100.0 + k;
  }
  weighted.block(first, first, count, count) = weighted_all.block(first, first, count, count);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(weighted);
  Matrix6d rotation = Matrix6d::Identity();
  rotation.block(first, first, count, count) = solver.eigenvectors().block(first, 0, count, count);
  y = y * rotation;
}

}  // namespace

double relief_pressure(const HydraulicParameters& hydraulic) {
  return hydraulic.relief_pressure_psi.value_or(hydraulic.supply_pressure_psi);
}

double valve_flow(const HydraulicParameters& hydraulic, double spool, double load_pressure_psi) {
  const double sign = spool > 0.0 ? 1.0 : (spool < 0.0 ? -1.0 : 0.0);
  const double drop = hydraulic.supply_pressure_psi - sign * load_pressure_psi;
  return hydraulic.valve_gain * spool * std::copysign(std::sqrt(std::abs(drop)), drop);
}

double relieved_load_pressure(const HydraulicParameters& hydraulic, double pressure_state_psi) {
  const double relief = relief_pressure(hydraulic);
  return std::clamp(pressure_state_psi, -relief, relief);
}

double relieved_pressure_rate(const HydraulicParameters& hydraulic, double pressure_state_psi,
                              double oil_rate_psi_per_s) {
  const double relief = relief_pressure(hydraulic);
  const double beyond = std::abs(pressure_state_psi) - relief;
  if (beyond < 0.0) {
    return oil_rate_psi_per_s;
  }
  const double outward = std::copysign(1.0, pressure_state_psi);
  const double w_valve = 2.0 * std::numbers::pi * hydraulic.valve_bandwidth_hz;
  // Only the rate that lowers |PL| remains, with the return of a state beyond the relief.
  return std::min(outward * oil_rate_psi_per_s, 0.0) * outward - outward * w_valve * beyond;
}

Vector6d mid_stroke_lengths(const Geometry& geometry, const HydraulicParameters& hydraulic) {
  if (hydraulic.mid_stroke_length_in) {
    return Vector6d::Constant(*hydraulic.mid_stroke_length_in);
  }
  if (geometry.stroke) {
    return Vector6d::Constant(0.5 * (geometry.stroke->min_length + geometry.stroke->max_length));
  }
  return actuator_state(geometry, Pose::neutral()).length;
}

LegOil leg_oil(const HydraulicParameters& hydraulic, const Vector6d& mid_stroke_length_in,
               const Vector6d& length_in) {
  LegOil oil;
  const double area = hydraulic.piston_area_in2;
  const double beta = hydraulic.bulk_modulus_psi;
  oil.piston_in = length_in - mid_stroke_length_in;
  oil.volume_a_in3 = (0.5 * hydraulic.total_volume_in3 + area * oil.piston_in.array()).matrix();
  oil.volume_b_in3 = (0.5 * hydraulic.total_volume_in3 - area * oil.piston_in.array()).matrix();
  for (int i = 0; i < kActuatorCount; ++i) {
    const double v1 = oil.volume_a_in3(i);
    const double v2 = oil.volume_b_in3(i);
    if (!std::isfinite(v1) || !std::isfinite(v2)) {
      oil.status = Status::kNonFinite;
      oil.k_leg_lb_per_in(i) = kNaN;
    } else if (!(v1 > 0.0 && v2 > 0.0)) {
      if (oil.status == Status::kOk) {
        oil.status = Status::kOutsideStroke;
      }
      oil.k_leg_lb_per_in(i) = kNaN;
    } else {
      oil.k_leg_lb_per_in(i) = beta * area * area * (1.0 / v1 + 1.0 / v2);
    }
  }
  return oil;
}

OilColumnModes oil_column_modes(const Geometry& geometry, const MassProperties& mass,
                                const HydraulicParameters& hydraulic, const Pose& pose) {
  OilColumnModes modes;
  modes.frequency_hz.setConstant(kNaN);
  modes.shape.setConstant(kNaN);
  modes.energy_share.setConstant(kNaN);
  const ActuatorState state = actuator_state(geometry, pose);
  modes.length_in = state.length;
  modes.legs = leg_oil(hydraulic, mid_stroke_lengths(geometry, hydraulic), state.length);
  if (actuator_state_status(state) != Status::kOk) {
    modes.status = Status::kNonFinite;
    return modes;
  }
  if (modes.legs.status != Status::kOk) {
    modes.status = modes.legs.status;
    return modes;
  }
  const RateMatrices matrices = rate_matrices(geometry, state, mass.inertia_P, mass.mass_dynamics);
  if (matrices.status != Status::kOk) {
    modes.status = matrices.status;
    return modes;
  }
  // M^-1/2 K M^-1/2 y = omega^2 y with phi = M^-1/2 y: symmetric, so the modes come out
  // M-orthonormal and y_i^2 = M_ii phi_i^2 is each coordinate's share of the mode's energy.
  Vector6d mass_diagonal;
  mass_diagonal << mass.inertia_P, Eigen::Vector3d::Constant(mass.mass_dynamics);
  const Vector6d inverse_root = mass_diagonal.cwiseSqrt().cwiseInverse();
  const Matrix6d scaled_S = matrices.S * inverse_root.asDiagonal();
  const Matrix6d A = scaled_S.transpose() * modes.legs.k_leg_lb_per_in.asDiagonal() * scaled_S;
  const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(A);
  if (solver.info() != Eigen::Success || !solver.eigenvalues().allFinite()) {
    modes.status = Status::kNotConverged;
    return modes;
  }
  const Vector6d eigenvalues = solver.eigenvalues();
  Matrix6d y = solver.eigenvectors();
  const double gap = kRepeatedShare * eigenvalues.cwiseAbs().maxCoeff();
  for (int first = 0; first < 6;) {
    int count = 1;
    while (first + count < 6 &&
           eigenvalues(first + count) - eigenvalues(first + count - 1) <= gap) {
      ++count;
    }
    if (count > 1) {
      settle_repeated(y, first, count);
    }
    first += count;
  }
  for (int j = 0; j < 6; ++j) {
    Eigen::Index largest = 0;
    y.col(j).cwiseAbs().maxCoeff(&largest);
    if (y(largest, j) < 0.0) {
      y.col(j) = -y.col(j);
    }
    // K is positive definite where S is regular and every k > 0: the eigenvalues are > 0.
    modes.frequency_hz(j) = std::sqrt(eigenvalues(j)) / (2.0 * std::numbers::pi);
    modes.shape.col(j) = inverse_root.cwiseProduct(y.col(j));
    modes.energy_share.col(j) = y.col(j).cwiseProduct(y.col(j).cwiseAbs());
  }
  modes.status = modes.frequency_hz.allFinite() ? Status::kOk : Status::kNonFinite;
  return modes;
}

SineDemand sine_demand(const Geometry& geometry, const MassProperties& mass, const Pose& pose) {
  SineDemand demand;
  const DynamicsModel model;
  const InverseDynamicsResult hold =
      inverse_dynamics(geometry, mass, model, PlatformMotion::at_rest(pose));
  demand.status = hold.status;
  if (hold.status != Status::kOk) {
    return demand;
  }
  demand.length_in = hold.actuators.length;
  demand.hold_force_lb = hold.force_lb;
  const Matrix6d S = rate_matrix(geometry, hold.actuators);
  for (int j = 0; j < 6; ++j) {
    // Unit rate and unit acceleration of coordinate j at rest.
    CommandedMotion rate = CommandedMotion::at_rest(pose);
    CommandedMotion accel = CommandedMotion::at_rest(pose);
    if (j < 3) {
      rate.euler_rate(j) = 1.0;
      accel.euler_accel(j) = 1.0;
    } else {
      rate.offset_rate(j - 3) = 1.0;
      accel.offset_accel(j - 3) = 1.0;
    }
    Eigen::Vector3d w_BP_P;
    Eigen::Vector3d wd_unused;
    commanded_angular_motion(rate, w_BP_P, wd_unused);
    Vector6d platform_rates;
    platform_rates << w_BP_P, rate.offset_rate;
    demand.leg_rate.col(j) = (S * platform_rates).cwiseAbs();
    Eigen::Vector3d w_zero;
    Eigen::Vector3d wd_BP_P;
    commanded_angular_motion(accel, w_zero, wd_BP_P);
    PlatformMotion motion = PlatformMotion::at_rest(pose);
    motion.wd_BP_P = wd_BP_P;
    motion.a_BPo_B = accel.offset_accel;
    demand.leg_force.col(j) =
        (inverse_dynamics(geometry, mass, model, motion).force_lb - hold.force_lb).cwiseAbs();
  }
  return demand;
}

SineEnvelope sine_envelope(const Geometry& geometry, const MassProperties& mass,
                           const HydraulicParameters& hydraulic, const Pose& pose,
                           double frequency_hz) {
  return sine_envelope(geometry, hydraulic, sine_demand(geometry, mass, pose), frequency_hz);
}

SineEnvelope sine_envelope(const Geometry& geometry, const HydraulicParameters& hydraulic,
                           const SineDemand& demand, double frequency_hz) {
  SineEnvelope envelope;
  for (Vector6d* amplitude : {&envelope.stroke_amplitude, &envelope.flow_amplitude,
                              &envelope.force_amplitude, &envelope.amplitude}) {
    amplitude->setConstant(kNaN);
  }
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz)) {
    envelope.status = Status::kInvalidArgument;
    return envelope;
  }
  if (demand.status != Status::kOk) {
    envelope.status = demand.status;
    return envelope;
  }
  // The room each leg has for an excursion either way [in]: before a chamber empties, and
  // within the stroke limits where they are given.
  const Vector6d piston = demand.length_in - mid_stroke_lengths(geometry, hydraulic);
  Vector6d room =
      (0.5 * hydraulic.total_volume_in3 / hydraulic.piston_area_in2 - piston.array().abs())
          .matrix();
  if (geometry.stroke) {
    room = room.array()
               .min(demand.length_in.array() - geometry.stroke->min_length)
               .min(geometry.stroke->max_length - demand.length_in.array())
               .matrix();
  }
  if (!(room.minCoeff() > 0.0)) {
    envelope.status = Status::kOutsideStroke;
    return envelope;
  }
  const double omega = 2.0 * std::numbers::pi * frequency_hz;
  const double rated_speed = hydraulic.valve_gain * std::sqrt(hydraulic.supply_pressure_psi) /
                             hydraulic.piston_area_in2;  // [in/s]
  const double force_max =
      std::min(hydraulic.piston_area_in2 * hydraulic.supply_pressure_psi, hydraulic.force_limit_lb);
  const Vector6d force_room = (force_max - demand.hold_force_lb.array().abs()).matrix();
  for (int j = 0; j < 6; ++j) {
    const auto leg_rate = demand.leg_rate.col(j).array();
    const auto leg_force = demand.leg_force.col(j).array();
    envelope.stroke_amplitude(j) = (room.array() / leg_rate).minCoeff();
    envelope.flow_amplitude(j) = (rated_speed / (omega * leg_rate)).minCoeff();
    envelope.force_amplitude(j) =
        (force_room.array().max(0.0) / (omega * omega * leg_force)).minCoeff();
    const Eigen::Vector3d candidates(envelope.stroke_amplitude(j), envelope.flow_amplitude(j),
                                     envelope.force_amplitude(j));
    Eigen::Index smallest = 0;
    envelope.amplitude(j) = candidates.minCoeff(&smallest);
    envelope.limit[static_cast<std::size_t>(j)] = static_cast<SineLimit>(smallest);
  }
  envelope.status = envelope.amplitude.allFinite() ? Status::kOk : Status::kNonFinite;
  return envelope;
}

}  // namespace tmbs
