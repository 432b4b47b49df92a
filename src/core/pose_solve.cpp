#include "tmbs/pose_solve.hpp"
#include "tmbs/canonical_angles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tmbs {
namespace {

/// The platform's joint radius r_P = max |p_PoPi_P| [in], the scale of the angles.
double joint_radius(const Geometry& geometry) {
  const double radius = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  return radius > 0.0 && std::isfinite(radius) ? radius : 1.0;
}

/// The last update and the one the residual still asks for are both below epsilon.
bool meets_tolerance(const ForwardKinematicsResult& result,
                     const ForwardKinematicsOptions& options) {
  const bool solve_ok = result.status == Status::kOk || result.status == Status::kBelowBase;
  return solve_ok && result.iterations > 0 &&
         (result.last_step.array().abs() < options.epsilon.array()).all() &&
         (result.next_step.array().abs() < options.epsilon.array()).all();  // false for NaN
}

}  // namespace

PoseRowSetup make_pose_row_setup(const Geometry& geometry) {
  PoseRowSetup setup;
  for (int i = 0; i < kActuatorCount; ++i) {
    for (int j = 0; j < kActuatorCount; ++j) {
      setup.pair_limit(i, j) = (geometry.p_BoBi_B.col(i) - geometry.p_BoBi_B.col(j)).norm() +
                               (geometry.p_PoPi_P.col(i) - geometry.p_PoPi_P.col(j)).norm();
    }
  }
  setup.joint_radius = joint_radius(geometry);
  return setup;
}

LengthCheck check_lengths(const PoseRowSetup& setup, const Vector6d& length) {
  LengthCheck check;
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!std::isfinite(length(i))) {
      check.problem = LengthProblem::kNonFinite;
      check.actuator = i;
      return check;
    }
  }
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!(length(i) > 0.0)) {
      check.problem = LengthProblem::kNotPositive;
      check.actuator = i;
      return check;
    }
  }
  // B_i P_i P_j B_j is a closed quadrilateral: each side is at most the sum of the other three,
  // so L_i <= L_j + |P_i P_j| + |B_i B_j|. The allowance covers lengths computed from a pose
  // with rounding (a few eps of each side).
  constexpr double kAllowance = 64 * std::numeric_limits<double>::epsilon();
  for (int i = 0; i < kActuatorCount; ++i) {
    for (int j = 0; j < kActuatorCount; ++j) {
      const double sides = setup.pair_limit(i, j);
      if (i != j && length(i) - length(j) > sides + kAllowance * (length(i) + length(j) + sides)) {
        check.problem = LengthProblem::kUnreachable;
        check.actuator = i;
        check.other = j;
        check.limit = sides;
        return check;
      }
    }
  }
  return check;
}

LengthCheck check_lengths(const Geometry& geometry, const Vector6d& length) {
  return check_lengths(make_pose_row_setup(geometry), length);
}

double scaled_distance(double radius_P, const Vector6d& a, const Vector6d& b) {
  const Vector6d d = (a - b).cwiseAbs();
  return std::max(radius_P * d.head<3>().maxCoeff(), d.tail<3>().maxCoeff());
}

double scaled_distance(const Geometry& geometry, const Vector6d& a, const Vector6d& b) {
  return scaled_distance(joint_radius(geometry), a, b);
}

KantorovichRadii kantorovich_radii(double radius_P, const Vector6d& length,
                                   const Vector6d& residual, const Vector6d& w1,
                                   const Vector6d& jacobian_w, const Vector6d& inverse_row_sums) {
  KantorovichRadii radii;
  if (!residual.allFinite() || !inverse_row_sums.allFinite() || !jacobian_w.allFinite() ||
      !w1.allFinite() || !(length.array() > 0.0).all() || !(radius_P > 0.0)) {
    return radii;
  }
  const double s = radius_P;
  // |T_u^-1| = |D T^-1| in the max norm, D = diag(r_P, r_P, r_P, 1, 1, 1); doubled for the
  // round-off of the computed inverse.
  const double beta_e = 2.0 * std::max(s * inverse_row_sums.head<3>().maxCoeff(),
                                       inverse_row_sums.tail<3>().maxCoeff());
  // Lipschitz constant of T_u on a ball of radius r about w1 (max norm, induced row-sum norm):
  // |T_u(x) - T_u(y)| <= max_i sum_ab |H_i,ab| |x - y|, H_i = 2 J^T J + 2 sum_k l_k d2 l_k,
  // J = dL_i/du with angle columns of norm <= |Pp_i| / r_P <= 1 and the identity for the
  // offsets: sum |2 J^T J| <= 2 (9 + 6 sqrt 3 + 3); the second derivatives act on the angles
  // only, |L_i . d2(R Pp_i)| / r_P^2 <= |L_i| / r_P for each of the 9 pairs; on the ball
  // |L_i| <= |L_i(w1)| + (3 + sqrt 3) r, |L_i(w1)| <= L_i + |F_i| / (2 L_i).
  double length_max = 0.0;
  for (int i = 0; i < kActuatorCount; ++i) {
    length_max = std::max(length_max, length(i) + std::abs(residual(i)) / (2.0 * length(i)));
  }
  const double sqrt3 = std::numbers::sqrt3;
  const auto lipschitz = [&](double r) {
    return 2.0 * (12.0 + 6.0 * sqrt3) + 18.0 * (length_max + (3.0 + sqrt3) * r) / s;
  };
  const double offset = scaled_distance(s, w1, jacobian_w);
  const double ball = std::max(2.0 / (beta_e * lipschitz(0.0)), offset);
  const double K = lipschitz(ball);
  // The perturbation lemma from the T of jacobian_w to the T of w1.
  const double drift = beta_e * K * offset;
  if (!(drift < 0.5)) {
    return radii;
  }
  const double beta = beta_e / (1.0 - drift);
  const double eta = beta * residual.cwiseAbs().maxCoeff();  // >= |T_u(w1)^-1 F(w1)|
  const double h = beta * K * eta;
  if (!(h <= 0.5) || !std::isfinite(h)) {
    return radii;
  }
  const double root = std::sqrt(1.0 - 2.0 * h);
  radii.existence = (1.0 - root) / (beta * K);
  radii.uniqueness = (1.0 + root) / (beta * K);
  return radii;
}

KantorovichRadii kantorovich_radii(const Geometry& geometry, const Vector6d& length,
                                   const ForwardKinematicsResult& result) {
  return kantorovich_radii(joint_radius(geometry), length, result.residual, result.w,
                           result.jacobian_w, result.inverse_row_sums);
}

PoseRow solve_pose_row(const Geometry& geometry, const PoseRowSetup& setup, const Vector6d& length,
                       const Vector6d& cold_w, const Vector6d* previous_w,
                       const ForwardKinematicsOptions& options, LengthsSolver solver) {
  PoseRow row;
  row.check = check_lengths(setup, length);
  if (row.check.problem != LengthProblem::kNone) {
    row.result.status = row.check.problem == LengthProblem::kNonFinite ? Status::kNonFinite
                                                                       : Status::kInvalidArgument;
    row.result.w = cold_w;
    row.result.pose = pose_from_unknowns(geometry, cold_w);
    row.result.residual = kNanVector;
    row.result.last_step.setZero();
    return row;
  }
  bool accepted = false;
  if (previous_w != nullptr) {
    row.result = solver(geometry, length, *previous_w, options);
    row.iterations = row.result.iterations;
    if (meets_tolerance(row.result, options) && row.result.status == Status::kOk) {
      // The warm result is the root nearest the previous pose when the previous pose is well
      // inside its uniqueness ball: every other root is farther than uniqueness - d from the
      // previous pose, this one within d + existence.
      const KantorovichRadii radii =
          kantorovich_radii(setup.joint_radius, length, row.result.residual, row.result.w,
                            row.result.jacobian_w, row.result.inverse_row_sums);
      const double d = scaled_distance(setup.joint_radius, row.result.w, *previous_w);
      accepted = radii.uniqueness > 0.0 && 2.0 * d + radii.existence < radii.uniqueness;
    }
    row.start = accepted ? SolveStart::kWarm : SolveStart::kRestarted;
  }
  if (!accepted) {
    row.result = solver(geometry, length, cold_w, options);
    row.iterations += row.result.iterations;
  }
  row.result.iterations = row.iterations;
  row.converged = meets_tolerance(row.result, options);
  row.solved = row.converged && row.result.status == Status::kOk;
  if (row.solved) {
    row.result.w.head<3>() = canonical_euler(row.result.w.head<3>());
    row.result.pose = pose_from_unknowns(geometry, row.result.w);
  }
  return row;
}

PoseRow solve_pose_row(const Geometry& geometry, const Vector6d& length, const Vector6d& cold_w,
                       const Vector6d* previous_w, const ForwardKinematicsOptions& options,
                       LengthsSolver solver) {
  return solve_pose_row(geometry, make_pose_row_setup(geometry), length, cold_w, previous_w,
                        options, solver);
}

}  // namespace tmbs
