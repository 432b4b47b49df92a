// The workspace's data sheet at a pose: excursions along each axis, actuator-speed-limited
// velocities and the pure wrenches the force limits allow.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/workspace/workspace.hpp"
#include "workspace/workspace_internal.hpp"

namespace tmbs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

using detail::translation_range;

Excursions excursions(const Geometry& geometry, const StrokeLimits& stroke, const Pose& pose) {
  Excursions result;
  const Vector6d start = pose.to_vector();
  if (!start.allFinite()) {
    result.status = Status::kNonFinite;
    return result;
  }
  if (!inside_workspace(geometry, stroke, pose)) {
    result.status = Status::kOutsideStroke;
    return result;
  }
  const double translation_max = translation_range(geometry, stroke, pose.offset);
  for (int k = 0; k < 6; ++k) {
    // An angle is searched over a half turn each way; an offset as far as a length can reach.
    const double t_max = k < 3 ? std::numbers::pi : translation_max;
    Excursion& excursion = result.dof[static_cast<std::size_t>(k)];
    for (const double sign : {1.0, -1.0}) {
      const PathLimit path =
          first_limit_along(geometry, stroke, start, sign * Vector6d::Unit(k), t_max);
      if (path.status != Status::kOk) {
        result.status = path.status;
        return result;
      }
      if (sign > 0.0) {
        excursion.max = start(k) + path.t;
        excursion.max_limit = path.hit;
      } else {
        excursion.min = start(k) - path.t;
        excursion.min_limit = path.hit;
      }
    }
  }
  return result;
}

Speeds speeds(const Geometry& geometry, const Pose& pose, double max_speed) {
  Speeds result;
  result.speed.setConstant(kNaN);
  if (!pose.to_vector().allFinite() || !std::isfinite(max_speed)) {
    result.status = Status::kNonFinite;
    return result;
  }
  if (!(max_speed > 0.0)) {
    result.status = Status::kInvalidArgument;
    return result;
  }
  const Matrix6d S = rate_matrix(geometry, actuator_state(geometry, pose));
  if (!S.allFinite()) {
    result.status = Status::kNonFinite;
    return result;
  }
  for (int k = 0; k < 6; ++k) {
    // A rate s of degree of freedom k alone gives L' = s S.col(k) (Eq 23).
    Eigen::Index actuator = 0;
    const double largest = S.col(k).cwiseAbs().maxCoeff(&actuator);
    const auto index = static_cast<std::size_t>(k);
    if (largest > 0.0) {
      result.speed(k) = max_speed / largest;
      result.limit[index] = {WorkspaceBound::kMaxSpeed, static_cast<int>(actuator)};
    } else {
      result.speed(k) = kInfinity;
      result.limit[index] = {WorkspaceBound::kNone, -1};
    }
  }
  return result;
}

PureWrenches pure_wrenches(const Geometry& geometry, const Pose& pose, const ForceLimits& limits,
                           double mass, double gravity) {
  PureWrenches result;  // every number NaN until computed (a refused or singular case has none)
  result.max.setConstant(kNaN);
  result.min.setConstant(kNaN);
  result.held_max.setConstant(kNaN);
  result.held_min.setConstant(kNaN);
  result.force_per_unit.setConstant(kNaN);
  result.payload_lb = kNaN;
  if (!pose.to_vector().allFinite() || !std::isfinite(limits.min_force) ||
      !std::isfinite(limits.max_force) || !std::isfinite(mass) || !std::isfinite(gravity)) {
    result.status = Status::kNonFinite;
    return result;
  }
  if (!(limits.min_force <= limits.max_force)) {
    result.status = Status::kInvalidArgument;
    return result;
  }
  const Matrix6d W = wrench_matrix(geometry, actuator_state(geometry, pose));
  const Eigen::PartialPivLU<Matrix6d> lu(W);
  // W has the scale of S (Eq 35-38 are its transpose, rows permuted): the same threshold.
  if (!(lu.rcond() >= kMinReciprocalCondition)) {
    result.status = Status::kSingularMatrix;
    return result;
  }
  // W's rows are [force_B; torque_P]; the directions follow the degrees of freedom, torques
  // first.
  const Matrix6d W_inv = lu.inverse();
  result.force_per_unit << W_inv.rightCols<3>(), W_inv.leftCols<3>();
  result.held_max.setConstant(kNaN);
  result.held_min.setConstant(kNaN);
  // Holding the weight at rest: W Q_hold = [0, 0, m g, 0, 0, 0] (Eq 12-15), FZ's column.
  const Vector6d hold_lb = result.force_per_unit.col(5) * (mass * gravity);
  for (const bool held : {false, true}) {
    const Vector6d offset = held ? hold_lb : Vector6d::Zero();
    Vector6d& maximum = held ? result.held_max : result.max;
    Vector6d& minimum = held ? result.held_min : result.min;
    auto& maximum_limit = held ? result.held_max_limit : result.max_limit;
    auto& minimum_limit = held ? result.held_min_limit : result.min_limit;
    for (int k = 0; k < 6; ++k) {
      // Q = offset + f c with c = W^-1 e_k; each actuator bounds f from both sides.
      double upper = kInfinity;
      double lower = -kInfinity;
      LimitHit upper_hit;
      LimitHit lower_hit;
      bool feasible = true;
      for (int i = 0; i < kActuatorCount; ++i) {
        const double c = result.force_per_unit(i, k);
        if (c == 0.0) {
          feasible = feasible && limits.min_force <= offset(i) && offset(i) <= limits.max_force;
          continue;
        }
        const double at_max = (limits.max_force - offset(i)) / c;  // f at which Q_i = max_force
        const double at_min = (limits.min_force - offset(i)) / c;  // f at which Q_i = min_force
        const double high = c > 0.0 ? at_max : at_min;
        const double low = c > 0.0 ? at_min : at_max;
        if (high < upper) {
          upper = high;
          upper_hit = {c > 0.0 ? WorkspaceBound::kMaxForce : WorkspaceBound::kMinForce, i};
        }
        if (low > lower) {
          lower = low;
          lower_hit = {c > 0.0 ? WorkspaceBound::kMinForce : WorkspaceBound::kMaxForce, i};
        }
      }
      const auto index = static_cast<std::size_t>(k);
      // With the weight held, f = 0 must be possible: else the actuators cannot hold it.
      if (feasible && lower <= upper && (!held || (lower <= 0.0 && 0.0 <= upper))) {
        maximum(k) = upper;
        minimum(k) = lower;
        maximum_limit[index] = upper_hit;
        minimum_limit[index] = lower_hit;
      }
    }
  }
  // Holding a heavier platform at rest needs W Q = [0, 0, (m + m_p) g, 0, 0, 0] (Eq 12-15).
  result.payload_lb = result.max(5) - mass * gravity;
  result.payload_limit = result.max_limit[5];
  return result;
}

}  // namespace tmbs
