#include "tmbs/kinematics/forward_kinematics.hpp"

#include <limits>

#include <Eigen/LU>

namespace tmbs {
namespace {

/// The actuator vectors L_i(w) in the base frame.
Matrix36d actuator_vectors(const Geometry& geometry, const Eigen::Matrix3d& R_BP,
                           const Eigen::Vector3d& p_BoPo_B) {
  return ((R_BP * geometry.p_PoPi_P).colwise() + p_BoPo_B) - geometry.p_BoBi_B;
}

}  // namespace

Vector6d unknowns_from_pose(const Geometry& geometry, const Pose& pose) {
  Vector6d w = pose.to_vector();
  w(5) += geometry.hgt;
  return w;
}

Vector6d length_residuals(const Geometry& geometry, const Vector6d& w, const Vector6d& length) {
  const Matrix36d l_BiPi_B =
      actuator_vectors(geometry, rotation_BP(w.head<3>()), w.tail<3>());     // Eq 46
  return l_BiPi_B.colwise().squaredNorm().transpose() - length.cwiseAbs2();  // Eq 52
}

Matrix6d residual_jacobian(const Geometry& geometry, const Vector6d& w) {
  const Eigen::Vector3d euler = w.head<3>();
  const RotationDerivatives dR = rotation_BP_derivatives(euler);
  const Matrix36d l_BiPi_B = actuator_vectors(geometry, rotation_BP(euler), w.tail<3>());
  Matrix6d T;
  T.block<6, 1>(0, 0) =
      2.0 * (l_BiPi_B.cwiseProduct(dR.dR_dEUx * geometry.p_PoPi_P)).colwise().sum().transpose();
  T.block<6, 1>(0, 1) =
      2.0 * (l_BiPi_B.cwiseProduct(dR.dR_dEUy * geometry.p_PoPi_P)).colwise().sum().transpose();
  T.block<6, 1>(0, 2) =
      2.0 * (l_BiPi_B.cwiseProduct(dR.dR_dEUz * geometry.p_PoPi_P)).colwise().sum().transpose();
  T.block<6, 3>(0, 3) = 2.0 * l_BiPi_B.transpose();
  return T;
}

Vector6d residual_round_off(const Geometry& geometry, const Vector6d& w, const Vector6d& length) {
  const double offset = w.tail<3>().norm();
  const Vector6d joints = geometry.p_BoBi_B.colwise().norm().transpose() +
                          geometry.p_PoPi_P.colwise().norm().transpose();
  const Vector6d magnitude = length.cwiseAbs();
  return (32.0 * std::numeric_limits<double>::epsilon()) *
         magnitude.cwiseProduct(magnitude + joints + Vector6d::Constant(offset));
}

bool residual_within_round_off(const Geometry& geometry, const Vector6d& w, const Vector6d& length,
                               const Vector6d& residual) {
  // false for a NaN residual or bound.
  return (residual.array().abs() <= residual_round_off(geometry, w, length).array()).all();
}

Vector6d original_initial_guess(const Vector6d& length) {
  Vector6d w = Vector6d::Zero();
  w(5) = length.mean();
  return w;
}

ForwardKinematicsResult solve_forward_kinematics(const Geometry& geometry, const Vector6d& length,
                                                 const Vector6d& initial_w,
                                                 const ForwardKinematicsOptions& options) {
  ForwardKinematicsResult result;
  result.w = initial_w;
  result.last_step.setZero();
  const bool tolerance_mode = options.mode == IterationMode::kTolerance;
  const Status argument_status = solve_argument_status(length, initial_w, options);
  if (argument_status == Status::kNonFinite) {
    result.status = Status::kNonFinite;
    result.pose = pose_from_unknowns(geometry, result.w);
    result.residual.setConstant(std::numeric_limits<double>::quiet_NaN());
    return result;
  }
  if (argument_status == Status::kInvalidArgument) {
    result.status = Status::kInvalidArgument;
    result.pose = pose_from_unknowns(geometry, result.w);
    result.residual = length_residuals(geometry, result.w, length);
    return result;
  }
  if (options.record_iterates) {
    result.iterates.reserve(static_cast<std::size_t>(
        (tolerance_mode ? options.max_iterations : options.iteration_count) + 1));
    result.iterates.push_back(result.w);
  }

  const int limit = tolerance_mode ? options.max_iterations : options.iteration_count;
  result.status = tolerance_mode ? Status::kNotConverged : Status::kOk;
  Vector6d residual = length_residuals(geometry, result.w, length);
  double previous_progress = std::numeric_limits<double>::infinity();  // no update yet
  while (result.iterations < limit) {
    const Eigen::PartialPivLU<Matrix6d> lu(residual_jacobian(geometry, result.w));
    if (!(lu.rcond() >= kMinResidualJacobianRcond)) {
      result.status = Status::kSingularMatrix;
      break;
    }
    const Vector6d step = -lu.solve(residual);  // Eq 50: w <- w - T^-1 F
    const Vector6d next_w = result.w + step;
    if (!next_w.allFinite()) {
      result.status = Status::kNonFinite;
      break;
    }
    result.w = next_w;
    result.last_step = step;
    ++result.iterations;
    residual = length_residuals(geometry, result.w, length);
    if (options.record_iterates) {
      result.iterates.push_back(result.w);
    }
    if (tolerance_mode && (step.array().abs() < options.epsilon.array()).all()) {
      result.status = Status::kOk;
      break;
    }
    if (tolerance_mode && options.stop_at_round_off) {
      // The update in units of epsilon; one that fails to shrink at a residual within its
      // rounding error is round-off (the round-off floor, about cond(T) eps |w|).
      const double progress = (step.array().abs() / options.epsilon.array()).maxCoeff();
      if (progress >= kStallRatio * previous_progress &&
          residual_within_round_off(geometry, result.w, length, residual)) {
        result.status = Status::kOk;
        break;
      }
      previous_progress = progress;
    }
  }
  // The lengths are those of the mirror image of a pose across the base plane too: a solution
  // with the platform origin at or below the base plane is not a pose of the TMBS.
  if (result.status == Status::kOk && !(result.w(5) > 0.0)) {
    result.status = Status::kBelowBase;
  }
  result.pose = pose_from_unknowns(geometry, result.w);
  result.residual = residual;
  set_next_step(geometry, result);
  return result;
}

void set_next_step(const Geometry& geometry, ForwardKinematicsResult& result) {
  result.jacobian_w = result.w;
  result.next_step.setConstant(std::numeric_limits<double>::quiet_NaN());
  result.inverse_row_sums.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (!result.w.allFinite() || !result.residual.allFinite()) {
    return;
  }
  const Eigen::PartialPivLU<Matrix6d> lu(residual_jacobian(geometry, result.w));
  if (!(lu.rcond() >= kMinResidualJacobianRcond)) {
    return;
  }
  result.next_step = -lu.solve(result.residual);
  result.inverse_row_sums = lu.inverse().cwiseAbs().rowwise().sum();
}

ForwardKinematicsResult solve_forward_kinematics(const Geometry& geometry, const Vector6d& length,
                                                 const ForwardKinematicsOptions& options) {
  return solve_forward_kinematics(geometry, length, original_initial_guess(length), options);
}

}  // namespace tmbs
