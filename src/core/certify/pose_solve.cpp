#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/model/canonical_angles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <numbers>

#include <Eigen/LU>

#include "certify/row_lengths.hpp"

namespace tmbs {
namespace {

using detail::length_range;
using detail::LengthRange;
using detail::lengths_plain;
using detail::too_far_for_warm_start;

/// The platform's joint radius r_P = max |p_PoPi_P| [in], the scale of the angles.
double joint_radius(const Geometry& geometry) {
  const double radius = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  return radius > 0.0 && std::isfinite(radius) ? radius : 1.0;
}

/// The row's test of a solve (see solve_pose_row): it reproduces its lengths (every |F_i| <=
/// kResidualTolerance L_i^2), and either the last update and the one the residual still asks
/// for are both below epsilon, or the residual is within its own rounding error (the
/// round-off floor, where the updates are round-off times cond(T) and need not fall below a
/// small epsilon: the iterate is as close to the root as the arithmetic can tell).
[[gnu::always_inline]] inline bool meets_tolerance(const Geometry& geometry, const Vector6d& length,
                                                   const ForwardKinematicsResult& result,
                                                   const ForwardKinematicsOptions& options) {
  const bool solve_ok = result.status == Status::kOk || result.status == Status::kBelowBase;
  // The twelve comparisons without a branch each (false for NaN).
  bool below = true;
  for (int i = 0; i < kActuatorCount; ++i) {
    below &= std::abs(result.last_step(i)) < options.epsilon(i);
    below &= std::abs(result.next_step(i)) < options.epsilon(i);
  }
  const bool reproduced =
      (result.residual.array().abs() <= kResidualTolerance * length.array().square()).all();
  return solve_ok && result.iterations > 0 && reproduced &&
         (below || residual_within_round_off(geometry, result.w, length, result.residual));
}

}  // namespace

/// det T (T = dF/dw, report Eq 53-76) times the sign of cos EUy (det T = det(dF/d omega) det E,
/// det E = cos EUy for the Euler-angle rates).
int determinant_sign(const Geometry& geometry, const Vector6d& w) {
  JacobianFactors factors;
  factors.factor(geometry, w);
  return determinant_sign(factors);
}

namespace {

/// scaled_distance, inlined into the row policy.
[[gnu::always_inline]] inline double distance_scaled(double radius_P, const Vector6d& a,
                                                     const Vector6d& b) {
  const Vector6d d = (a - b).cwiseAbs();
  return std::max(radius_P * d.head<3>().maxCoeff(), d.tail<3>().maxCoeff());
}

/// kantorovich_radii, inlined into the row policy.
[[gnu::always_inline]] inline KantorovichRadii radii_at(double radius_P, const Vector6d& length,
                                                        const Vector6d& residual,
                                                        const Vector6d& w1,
                                                        const Vector6d& jacobian_w,
                                                        const Vector6d& inverse_row_sums) {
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
  // |L_i| <= |L_i(w1)| + (3 + sqrt 3) r, |L_i(w1)| <= L_i + |F_i| / (2 L_i) (the six
  // quotients as one vector division, each lane the correctly rounded scalar quotient).
  const Vector6d length_bound = length.array() + residual.array().abs() / (2.0 * length.array());
  // Each bound is positive and not NaN (F finite, L > 0), so their largest is that of the
  // loop of std::max from 0, in one reduction.
  const double length_max = length_bound.maxCoeff();
  const double sqrt3 = std::numbers::sqrt3;
  const auto lipschitz = [&](double r) {
    return 2.0 * (12.0 + 6.0 * sqrt3) + 18.0 * (length_max + (3.0 + sqrt3) * r) / s;
  };
  const double offset = distance_scaled(s, w1, jacobian_w);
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

/// Whether the Kantorovich test of solve_pose_row accepts (2 d + existence < uniqueness, the
/// radii of radii_at), decided exactly by radii_at.
bool continuity_proven(double radius_P, const Vector6d& length, const ForwardKinematicsResult& r,
                       double d) {
  const KantorovichRadii radii =
      radii_at(radius_P, length, r.residual, r.w, r.jacobian_w, r.inverse_row_sums);
  return radii.uniqueness > 0.0 && 2.0 * d + radii.existence < radii.uniqueness;
}

/// A quick sufficient condition for continuity_proven: true only where it is true, on most
/// rows it accepts. radii_at is a chain of five divisions and a square root whose latency the
/// row waits for; here the same real quantities are bounded by products, with no division on
/// the result's path (1 / r_P and 2 / L0- depend on the inputs only). In exact arithmetic, with
/// lm = max_i (L_i + |F_i| / (2 L_i)) <= max L + max |F| / (2 min L) = lm+, L0 = lipschitz(0)
/// >= A + 18 max L / r_P = L0-, q = 2 / (beta_e L0) and K = lipschitz(max(q, offset)) (radii_at):
/// G = beta_e K <= beta_e A + 18 (beta_e lm+ + c max(2 / L0-, beta_e offset)) / r_P = G+,
/// drift = G offset <= G+ offset = drift+, beta = beta_e / (1 - drift) <= beta_e (1 + 2
/// drift+) (drift+ <= 1/2), P = beta K <= (1 + 2 drift+) G+ = P+ and h = P beta max |F| <=
/// P+ beta_e (1 + 2 drift+) max |F| = h+. The test 2 d + (1 - root) / P < (1 + root) / P is
/// d P < root = sqrt(1 - 2 h), implied by (d P+)^2 <= 0.98 (1 - 2 h+). Asking drift+ <= 0.4
/// and h+ <= 0.4 (against 0.5) and d P+ <= 0.99 root (root >= 0.44) leaves margins of 1% or
/// more, far above the relative round-off of either computation (~40 operations of 1.1e-16):
/// radii_at's computed decision is the same.
bool continuity_evident(double radius_P, const LengthRange& range, const ForwardKinematicsResult& r,
                        double d) {
  const double s = radius_P;
  // x - x is 0 for finite x and NaN otherwise (so is their sum): one vector test of the four
  // vectors radii_at requires finite (Eigen's maxCoeff below may skip NaN).
  const Vector6d probe = (r.residual - r.residual) + (r.inverse_row_sums - r.inverse_row_sums) +
                         (r.w - r.w) + (r.jacobian_w - r.jacobian_w);
  const double length_low = range.low;
  if (!(probe.sum() == 0.0) || !range.finite || !(length_low > 0.0) || !(s > 0.0)) {
    return false;
  }
  const double sqrt3 = std::numbers::sqrt3;
  const double lipschitz_base = 2.0 * (12.0 + 6.0 * sqrt3);
  const double inverse_s = 1.0 / s;
  const double length_high = range.high;
  const double q_scaled = 2.0 / (lipschitz_base + 18.0 * length_high * inverse_s);  // beta_e q
  const double beta_e = 2.0 * std::max(s * r.inverse_row_sums.head<3>().maxCoeff(),
                                       r.inverse_row_sums.tail<3>().maxCoeff());
  const double residual_max = r.residual.cwiseAbs().maxCoeff();
  const double offset = distance_scaled(s, r.w, r.jacobian_w);
  const double length_max = length_high + residual_max * (0.5 / length_low);
  const double G = beta_e * lipschitz_base +
                   18.0 *
                       (beta_e * length_max + (3.0 + sqrt3) * std::max(q_scaled, beta_e * offset)) *
                       inverse_s;
  const double drift = G * offset;
  const double growth = 1.0 + 2.0 * drift;  // beta <= beta_e growth
  const double P = growth * G;
  const double h = P * (beta_e * growth) * residual_max;
  const double dP = d * P;
  return beta_e > 0.0 && drift <= 0.4 && h <= 0.4 && dP * dP <= 0.98 * (1.0 - 2.0 * h);
}

/// The result of a row whose lengths check_lengths refused: no solve, the cold unknowns.
ForwardKinematicsResult refused_result(const Geometry& geometry, const LengthCheck& check,
                                       const Vector6d& cold_w) {
  ForwardKinematicsResult result;
  result.status =
      check.problem == LengthProblem::kNonFinite ? Status::kNonFinite : Status::kInvalidArgument;
  result.w = cold_w;
  result.pose = pose_from_unknowns(geometry, cold_w);
  result.residual = kNanVector;
  result.last_step.setZero();
  return result;
}

/// A warm row after its solve from the previous unknowns (row.result, `converged` its test):
/// kept where the Kantorovich test proves it continuous with the previous pose, otherwise
/// solved again from cold_w (kRestarted), unless that finds no pose where the warm one did.
void settle_warm_row(const Geometry& geometry, const PoseRowSetup& setup, const LengthRange& range,
                     const Vector6d& length, const Vector6d& cold_w, const Vector6d& previous_w,
                     const ForwardKinematicsOptions& options, LengthsSolver solver, PoseRow& row,
                     bool& converged) {
  bool accepted = false;
  if (converged && row.result.status == Status::kOk) {
    // The warm result is the root nearest the previous pose when the previous pose is well
    // inside its uniqueness ball: every other root is farther than uniqueness - d from the
    // previous pose, this one within d + existence.
    const double d = distance_scaled(setup.joint_radius, row.result.w, previous_w);
    accepted = continuity_evident(setup.joint_radius, range, row.result, d) ||
               continuity_proven(setup.joint_radius, length, row.result, d);
  }
  if (!accepted) {
    ForwardKinematicsResult cold = solver(geometry, length, cold_w, options);
    row.iterations += cold.iterations;
    const bool cold_converged = meets_tolerance(geometry, length, cold, options);
    // The cold pose, unless the cold solve found none (or one below the base) and the warm
    // one did: a pose not proven to continue the previous one (its branch unproven) rather
    // than none.
    if ((cold_converged && cold.status == Status::kOk) ||
        !(converged && row.result.status == Status::kOk)) {
      row.start = SolveStart::kRestarted;
      row.result = std::move(cold);
      converged = cold_converged;
    }
  }
  row.branch = accepted ? Branch::kKept : Branch::kUnproven;
}

/// A row too far from the previous one for a warm start to be proven (too_far_for_warm_start),
/// after its solve from cold_w (row.result, kCold): its branch unproven. Where that found no
/// pose, the warm solve is tried as settle_warm_row would have tried it first (it cannot be
/// proven here), and the row is what settle_warm_row makes of the two: the warm pose where it
/// has one (kWarm, unproven), else the cold result (kRestarted), with the updates of both.
void settle_far_row(const Geometry& geometry, const Vector6d& length, const Vector6d& previous_w,
                    const ForwardKinematicsOptions& options, LengthsSolver solver, PoseRow& row,
                    bool& converged) {
  row.branch = Branch::kUnproven;
  if (converged && row.result.status == Status::kOk) {
    return;
  }
  ForwardKinematicsResult warm = solver(geometry, length, previous_w, options);
  row.iterations += warm.iterations;
  if (meets_tolerance(geometry, length, warm, options) && warm.status == Status::kOk) {
    row.start = SolveStart::kWarm;
    row.result = std::move(warm);
    converged = true;
  } else {
    row.start = SolveStart::kRestarted;
  }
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
  double smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kActuatorCount; ++i) {
    for (int j = 0; j < kActuatorCount; ++j) {
      if (i != j) {
        smallest = std::min(smallest, setup.pair_limit(i, j));
      }
    }
  }
  // A NaN distance (std::min keeps the first of unordered values) or none left: the pair
  // tests decide every row.
  setup.smallest_pair_limit = smallest >= 0.0 && std::isfinite(smallest) ? smallest : 0.0;
  return setup;
}

LengthCheck check_lengths(const PoseRowSetup& setup, const Vector6d& length) {
  LengthCheck check;
  if (lengths_plain(setup, length_range(length))) {  // most rows
    return check;
  }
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
  return distance_scaled(radius_P, a, b);
}

double scaled_distance(const Geometry& geometry, const Vector6d& a, const Vector6d& b) {
  return scaled_distance(joint_radius(geometry), a, b);
}

KantorovichRadii kantorovich_radii(double radius_P, const Vector6d& length,
                                   const Vector6d& residual, const Vector6d& w1,
                                   const Vector6d& jacobian_w, const Vector6d& inverse_row_sums) {
  return radii_at(radius_P, length, residual, w1, jacobian_w, inverse_row_sums);
}

KantorovichRadii kantorovich_radii(const Geometry& geometry, const Vector6d& length,
                                   const ForwardKinematicsResult& result) {
  return kantorovich_radii(joint_radius(geometry), length, result.residual, result.w,
                           result.jacobian_w, result.inverse_row_sums);
}

PoseRow solve_pose_row(const Geometry& geometry, const PoseRowSetup& setup, const Vector6d& length,
                       const Vector6d& cold_w, const Vector6d* previous_w,
                       const ForwardKinematicsOptions& options, LengthsSolver solver,
                       const Vector6d* previous_length, RowFactors* reuse) {
  const LengthRange range = length_range(length);
  PoseRow row;
  if (!lengths_plain(setup, range)) {  // the check's default is kNone: most rows pass as they are
    row.check = check_lengths(setup, length);
  }
  const bool refused = row.check.problem != LengthProblem::kNone;
  const bool after = !refused && previous_w != nullptr;  // a row with a previous one
  const bool far = after && previous_length != nullptr &&
                   too_far_for_warm_start(setup.joint_radius, range, length, *previous_length);
  const bool warm = after && !far;
  row.start = warm ? SolveStart::kWarm : SolveStart::kCold;
  // The first result is made in place (GCC clears the whole row before an aggregate
  // initialisation of it, and an assignment copies the result): the default result is
  // replaced by the solver's (a prvalue, so no copy), and restored if the solver throws.
  std::destroy_at(&row.result);
  try {
    ::new (static_cast<void*>(&row.result)) ForwardKinematicsResult(
        refused ? refused_result(geometry, row.check, cold_w)
                : solver(geometry, length, warm ? *previous_w : cold_w, options));
  } catch (...) {
    ::new (static_cast<void*>(&row.result)) ForwardKinematicsResult();
    throw;
  }
  if (refused) {
    return row;
  }
  row.iterations = row.result.iterations;
  bool converged = meets_tolerance(geometry, length, row.result, options);
  if (warm) {
    settle_warm_row(geometry, setup, range, length, cold_w, *previous_w, options, solver, row,
                    converged);
  } else if (far) {
    settle_far_row(geometry, length, *previous_w, options, solver, row, converged);
  }
  row.result.iterations = row.iterations;
  row.converged = converged;
  row.solved = converged && row.result.status == Status::kOk;
  if (!row.solved) {
    row.branch = Branch::kNone;
  } else if (row.branch == Branch::kUnproven) {
    // Not proven continuous with the previous pose: across a singularity of S from it (det S
    // of the other sign) it is certainly not the previous row's assembly mode, or the motion
    // crossed a singular pose, where the lengths cannot tell the modes apart.
    int sign = 0;
    if (reuse != nullptr) {
      reuse->here.factor(geometry, row.result.w);
      sign = determinant_sign(reuse->here);
    } else {
      sign = determinant_sign(geometry, row.result.w);
    }
    row.determinant_sign = sign;
    const int previous_sign = reuse != nullptr && reuse->previous_sign
                                  ? *reuse->previous_sign
                                  : determinant_sign(geometry, *previous_w);
    if (sign != 0 && sign != previous_sign) {
      row.branch = Branch::kChanged;
    }
  }
  if (row.solved) {
    row.result.w.head<3>() = canonical_euler(row.result.w.head<3>());
    row.result.pose = pose_from_unknowns(geometry, row.result.w);
  }
  return row;
}

bool starts_cold_after(const PoseRowSetup& setup, const Vector6d& length,
                       const Vector6d& previous_length) {
  const LengthRange range = length_range(length);
  if (!lengths_plain(setup, range) &&
      check_lengths(setup, length).problem != LengthProblem::kNone) {
    return false;
  }
  return too_far_for_warm_start(setup.joint_radius, range, length, previous_length);
}

PoseRow solve_pose_row(const Geometry& geometry, const Vector6d& length, const Vector6d& cold_w,
                       const Vector6d* previous_w, const ForwardKinematicsOptions& options,
                       LengthsSolver solver) {
  return solve_pose_row(geometry, make_pose_row_setup(geometry), length, cold_w, previous_w,
                        options, solver);
}

}  // namespace tmbs
