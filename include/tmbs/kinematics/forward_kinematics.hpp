#pragma once
/// \file
/// Pose from six actuator lengths by Newton-Raphson (report section 5.8, Eq 45-76; TMATRIX,
/// INVERSE_MATRIX).

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// Reciprocal condition estimate of T below which an update is refused. The angular columns
/// of T are of order 2 |L| |Pp| ~ 3e4 in^2 and the linear ones 2 |L| ~ 3e2 in, so a regular T
/// has rcond well above 1e-6; 1e-14 is a few hundred eps, where the update is round-off.
inline constexpr double kMinResidualJacobianRcond = 1e-14;

/// The Newton-Raphson unknowns w = (EUx, EUy, EUz, X, Y, VERT) with VERT = HGT + Z.
Vector6d unknowns_from_pose(const Geometry& geometry, const Pose& pose);
/// The pose of the unknowns w (Z = VERT - HGT); inline, as every solve ends with it.
inline Pose pose_from_unknowns(const Geometry& geometry, const Vector6d& w) {
  Vector6d dof = w;
  dof(5) -= geometry.hgt;
  return Pose::from_vector(dof);
}

/// Residuals F_i = |L_i(w)|^2 - L_i^2 (report Eq 46, 52) [in^2].
Vector6d length_residuals(const Geometry& geometry, const Vector6d& w, const Vector6d& length);

/// T = dF/dw (report Eq 53-76), row i = 2 [L_i . (dR/dEU Pp_i) ..., L_i^T].
Matrix6d residual_jacobian(const Geometry& geometry, const Vector6d& w);

/// How the iterations are governed (the menu's "1) Number of Iterations, 2) An Epsilon").
enum class IterationMode {
  kFixedCount,  ///< perform exactly `iteration_count` updates
  kTolerance,   ///< iterate until |w_new - w_old| < epsilon_k for every k, or the round-off
                ///< floor (stop_at_round_off), or the cap
};

/// Options of the Newton-Raphson solve.
struct ForwardKinematicsOptions {
  IterationMode mode = IterationMode::kTolerance;
  int iteration_count = 10;                      // updates in kFixedCount mode (>= 0)
  Vector6d epsilon = Vector6d::Constant(1e-12);  // per unknown, in kTolerance mode (> 0)
  int max_iterations = 100;                      // cap in kTolerance mode (>= 1)
  bool record_iterates = false;                  // keep every iterate (allocates)
  // kTolerance mode: also stop (status kOk) at the round-off floor, when an update fails to
  // shrink (kStallRatio) and F at the new iterate is within its own rounding error
  // (residual_within_round_off): near a singular T the updates are round-off times cond(T)
  // there and never fall below a small epsilon. false: the epsilons or the cap alone.
  bool stop_at_round_off = true;
};

/// An update that shrinks by less than this against the previous one (each measured in units
/// of epsilon, the largest |step_k| / epsilon_k) has stopped converging quadratically: a
/// Newton iteration converging shrinks its update far faster, a chord update by 50 or more.
inline constexpr double kStallRatio = 0.25;

/// The arguments of a lengths-to-pose solve, checked as both solvers check them: kNonFinite
/// for a non-finite length, guess or (tolerance mode) epsilon; kInvalidArgument for a negative
/// count, a cap below 1 or an epsilon that is not positive; else kOk (report Eq 45-50). Inline:
/// it is part of every solve.
inline Status solve_argument_status(const Vector6d& length, const Vector6d& initial_w,
                                    const ForwardKinematicsOptions& options) {
  const bool tolerance_mode = options.mode == IterationMode::kTolerance;
  // x - x is 0 for finite x and NaN otherwise, and so is the sum: the finiteness of the vectors
  // in one vector reduction (allFinite tests each value with a branch).
  Vector6d probe = (length - length) + (initial_w - initial_w);
  if (tolerance_mode) {
    probe += options.epsilon - options.epsilon;
  }
  if (!(probe.sum() == 0.0)) {
    return Status::kNonFinite;
  }
  // epsilon is finite here, so its least value is positive exactly when all are.
  if ((!tolerance_mode && options.iteration_count < 0) ||
      (tolerance_mode && (options.max_iterations < 1 || !(options.epsilon.minCoeff() > 0.0)))) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

/// The original program's initial guess: w = (0, 0, 0, 0, 0, mean of the six lengths).
Vector6d original_initial_guess(const Vector6d& length);

/// Six NaNs, for results not computed.
inline const Vector6d kNanVector = Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());

/// Result of the Newton-Raphson solve.
struct ForwardKinematicsResult {
  Status status = Status::kOk;       // kOk, kSingularMatrix, kNonFinite, kNotConverged,
                                     // kInvalidArgument, or kBelowBase (VERT = w(5) <= 0)
  Vector6d w;                        // the last valid iterate (EUx, EUy, EUz, X, Y, VERT)
  Pose pose;                         // the pose of w
  int iterations = 0;                // updates performed
  Vector6d residual;                 // F at w [in^2]
  Vector6d last_step;                // w_new - w_old of the last update (zero when none)
  Vector6d next_step = kNanVector;   // -T^-1 F at w: the update the residual still asks for
                                     // (T of jacobian_w; NaN when T is singular or not finite)
  Vector6d jacobian_w = kNanVector;  // where the T of next_step was taken (w, or a nearby
                                     // iterate whose T the fast solver's chord updates reuse)
  Vector6d inverse_row_sums = kNanVector;  // row sums of |T^-1| of that T (NaN when singular)
  std::vector<Vector6d> iterates;          // w_0 (the guess), w_1, ... when record_iterates
};

/// A bound of the rounding error of the computed residuals F_i = |L_i(w)|^2 - L_i^2 at w
/// (report Eq 46, 52) [in^2]: 32 eps |L_i| (|L_i| + |p_BoBi_B| + |p_PoPi_P| + |(X, Y, VERT)|),
/// twice the first-order bound of the operations (L_i(w) = R Pp + t - Bb to about 5 eps of
/// |Pp| + |t| + |Bb| per component, its square to 2 sqrt 3 |L_i| of that and 3 eps |L_i|^2, and
/// L_i^2 and the difference to 2 eps L_i^2).
Vector6d residual_round_off(const Geometry& geometry, const Vector6d& w, const Vector6d& length);

/// Whether every |F_i| of `residual` is within residual_round_off at w: no update computed from
/// it carries information beyond round-off (the iterate is at the round-off floor).
bool residual_within_round_off(const Geometry& geometry, const Vector6d& w, const Vector6d& length,
                               const Vector6d& residual);

/// Pose from actuator lengths by Newton-Raphson, w <- w - T^-1 F (report Eq 50), from a given
/// initial guess of the unknowns. Never loops forever; a singular T or a non-finite iterate
/// stops the solve with the last valid iterate. A solution with VERT <= 0 (the mirror image of
/// a pose across the base plane) has status kBelowBase.
ForwardKinematicsResult solve_forward_kinematics(const Geometry& geometry, const Vector6d& length,
                                                 const Vector6d& initial_w,
                                                 const ForwardKinematicsOptions& options);

/// The same from the original program's initial guess.
ForwardKinematicsResult solve_forward_kinematics(const Geometry& geometry, const Vector6d& length,
                                                 const ForwardKinematicsOptions& options);

/// Fills next_step, jacobian_w and inverse_row_sums of `result` from T at result.w and
/// result.residual (report Eq 50, 53-76), by Eigen's LU.
void set_next_step(const Geometry& geometry, ForwardKinematicsResult& result);

}  // namespace tmbs
