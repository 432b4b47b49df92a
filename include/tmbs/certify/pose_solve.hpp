#pragma once
/// \file
/// Lengths to a pose over rows: the checks on the lengths, and the warm-start policy. A row's
/// answer is the pose the cold solve (from the initial guess) gives, unless the rows are a
/// trajectory: then it is the pose continuous with the previous row's, and a warm start
/// (from the previous row's pose) is accepted only where that is proven (report Eq 45-76).

#include <optional>

#include "tmbs/certify/jacobian_factors.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs {

/// What is wrong with six lengths before any solve.
enum class LengthProblem {
  kNone,         ///< the lengths may have a pose
  kNonFinite,    ///< a length is NaN or infinite
  kNotPositive,  ///< a length is zero or negative
  kUnreachable,  ///< two legs break the quadrilateral (triangle) inequality of their joints
};

/// The outcome of check_lengths; `actuator` and `other` are 0-based (-1 when unused).
struct LengthCheck {
  LengthProblem problem = LengthProblem::kNone;
  int actuator = -1;   // the length at fault
  int other = -1;      // kUnreachable: the other leg of the pair
  double limit = 0.0;  // kUnreachable: |B_i B_j| + |P_i P_j|, the most |L_i - L_j| can be [in]
};

/// What the row solves need of a geometry, computed once: the pairs' joint distances and the
/// platform's joint radius.
struct PoseRowSetup {
  Matrix6d pair_limit;  // |B_i B_j| + |P_i P_j| [in]
  double joint_radius;  // r_P = max |p_PoPi_P| [in], the scale of the angles
  // The smallest pair_limit(i, j), i != j [in], or any nonnegative value below it: lengths
  // whose range max L - min L is at most this pass the pair tests without them (0 is safe).
  double smallest_pair_limit = 0.0;
};

/// The setup of a geometry.
PoseRowSetup make_pose_row_setup(const Geometry& geometry);

/// Checks lengths before a solve: finite, positive, and for every pair of legs i, j the
/// triangle inequality around B_i P_i P_j B_j, |L_i - L_j| <= |B_i B_j| + |P_i P_j| (a
/// necessary condition for any pose; 64 eps of the sides allowed for the lengths' round-off).
LengthCheck check_lengths(const PoseRowSetup& setup, const Vector6d& length);
/// The same, building the setup.
LengthCheck check_lengths(const Geometry& geometry, const Vector6d& length);

/// Which start gave a row's answer.
enum class SolveStart {
  kCold,       ///< from the initial guess, no warm start tried: the first row, asked for, or
               ///< lengths too far from the previous row's for a warm start to be proven
  kWarm,       ///< from the previous row's pose: proven continuous with it (Branch::kKept),
               ///< or not proven where the solve from the initial guess finds no pose
  kRestarted,  ///< a warm start was tried and not proven: solved again from the initial guess
};

/// "cold", "warm" or "restarted".
constexpr const char* describe(SolveStart start) {
  switch (start) {
    case SolveStart::kCold:
      return "cold";
    case SolveStart::kWarm:
      return "warm";
    case SolveStart::kRestarted:
      return "restarted";
  }
  return "unknown";
}

/// How a row's pose stands to the previous solved row's (the assembly mode, or branch).
enum class Branch {
  kNone,      ///< no previous row to compare with (the first row, or cold asked for) or no pose
  kKept,      ///< warm: proven the solution nearest the previous pose (the same mode)
  kUnproven,  ///< after a previous row, not proven to be its mode, nor proven another
  kChanged,   ///< after a previous row, with det S of the other sign than at its pose: another
              ///< assembly mode (or the motion crossed a singular pose)
};

/// "", "kept", "unproven" or "changed".
constexpr const char* describe(Branch branch) {
  switch (branch) {
    case Branch::kNone:
      return "";
    case Branch::kKept:
      return "kept";
    case Branch::kUnproven:
      return "unproven";
    case Branch::kChanged:
      return "changed";
  }
  return "unknown";
}

/// Radii of the Kantorovich theorem at an approximate solution w1 of the length equations
/// (report Eq 52), in the scaled unknowns u = (r_P EUx, r_P EUy, r_P EUz, X, Y, VERT) [in]
/// with r_P = max |p_PoPi_P| and the max norm: a root lies within `existence` of w1, and it
/// is the only root within `uniqueness` of w1. Both are 0 when the theorem does not apply.
struct KantorovichRadii {
  double existence = 0.0;   // [in]
  double uniqueness = 0.0;  // [in]
};

/// The radii from |T_u(w1)^-1| bounded by the row sums of |T^-1| (rows: EUx..VERT) of a T
/// taken at jacobian_w, near w1; the Lipschitz constant of T_u on the ball is bounded from the
/// geometry (Eq 53-76: |d(R Pp)/dEU| <= |Pp|, |L_i| bounded on the ball). The computed
/// inverse's round-off is covered by doubling its norm.
/// `residual` is F at w1 (report Eq 52) [in^2].
KantorovichRadii kantorovich_radii(double radius_P, const Vector6d& length,
                                   const Vector6d& residual, const Vector6d& w1,
                                   const Vector6d& jacobian_w, const Vector6d& inverse_row_sums);
/// The same from a solve's result (its w, residual, jacobian_w and inverse_row_sums).
KantorovichRadii kantorovich_radii(const Geometry& geometry, const Vector6d& length,
                                   const ForwardKinematicsResult& result);

/// The scaled max-norm distance |u(a) - u(b)| between two sets of unknowns [in].
double scaled_distance(double radius_P, const Vector6d& a, const Vector6d& b);
/// The same with the joint radius of a geometry.
double scaled_distance(const Geometry& geometry, const Vector6d& a, const Vector6d& b);

/// A lengths-to-pose solver from given unknowns: solve_forward_kinematics (the menu's, update
/// for update) or solve_forward_kinematics_fast (the same pose to 1e-12).
using LengthsSolver = ForwardKinematicsResult (*)(const Geometry& geometry, const Vector6d& length,
                                                  const Vector6d& initial_w,
                                                  const ForwardKinematicsOptions& options);

/// What a caller over rows keeps from row to row for solve_pose_row: T's factors at a row's
/// solved unknowns (where its branch test made them), and det S's sign at the previous row's
/// unknowns where it is known.
struct RowFactors {
  JacobianFactors here;
  std::optional<int> previous_sign;
};

/// A row's answer.
struct PoseRow {
  ForwardKinematicsResult result;  // the solve (w and pose with canonical angles when solved)
  SolveStart start = SolveStart::kCold;
  Branch branch = Branch::kNone;  // against the previous solved row (rows with one)
  LengthCheck check;              // the lengths' check; no solve when it found a problem
  bool converged = false;         // the final step and residual met the tolerance (every mode)
  bool solved = false;            // converged, above the base plane, lengths valid: a pose
  int iterations = 0;  // updates of every solve of the row (warm and cold), also in result
  // det S's sign (determinant_sign: -1, 0, +1) at the solved unknowns, before their angles were
  // made canonical, where the branch test took it (a solved row after a previous one, not
  // kept); 0 on other rows.
  int determinant_sign = 0;
};

/// One row of lengths to a pose (report Eq 45-76). With a previous row's w (previous_w not
/// null), a warm solve from it is accepted only when it converges and the previous pose lies
/// well inside the Kantorovich uniqueness ball of its result (2 d + existence < uniqueness:
/// the result is then the root nearest the previous pose); otherwise the row is solved cold
/// from cold_w (kRestarted), unless that solve does not converge where the warm one did: then
/// the warm result is kept, its branch kUnproven. With previous_length (the lengths previous_w
/// solved), a row whose lengths are too far from them for the test to pass (|L_i - L'_i| above
/// a bound from the geometry, decided before any solve: 21 to 24 in for the TMBS) is solved
/// from cold_w only (kCold, its branch compared as a restarted row's); should that find no
/// pose, the warm solve follows. The row is what it would be without previous_length but for
/// `start` (kCold where it was kRestarted) and `iterations` (no warm solve's updates). `converged`
/// requires, in both iteration modes, every |F_i| <= kResidualTolerance * L_i^2 (the lengths
/// reproduced) and either the last step and the next
/// (-T^-1 F) below epsilon or F within its own rounding error (residual_within_round_off: the
/// round-off floor, about cond(T) eps |w|, which a near-singular T puts above a small
/// epsilon). `branch`: kKept for a proven warm row; for any other row after a previous one
/// kChanged where det S has the other sign than at the previous pose, else kUnproven; kNone
/// for a row without a previous one or without a pose.
/// `reuse` (a caller over rows, PoseRowSolver): the branch test factors T at the row's solved
/// unknowns into reuse->here (for the row's certificate) and takes det S's sign at previous_w
/// from reuse->previous_sign where that is known, instead of factoring T there.
PoseRow solve_pose_row(const Geometry& geometry, const PoseRowSetup& setup, const Vector6d& length,
                       const Vector6d& cold_w, const Vector6d* previous_w,
                       const ForwardKinematicsOptions& options, LengthsSolver solver,
                       const Vector6d* previous_length = nullptr, RowFactors* reuse = nullptr);
/// The same, building the setup (for one row; over many rows, make the setup once).
PoseRow solve_pose_row(const Geometry& geometry, const Vector6d& length, const Vector6d& cold_w,
                       const Vector6d* previous_w, const ForwardKinematicsOptions& options,
                       LengthsSolver solver);

/// Whether a row of `length` after a solved row of `previous_length` is solved from its cold
/// start without a warm attempt (solve_pose_row with previous_length): lengths check_lengths
/// accepts, too far from the previous ones for a warm start to be proven. From the lengths
/// alone, in a few operations.
bool starts_cold_after(const PoseRowSetup& setup, const Vector6d& length,
                       const Vector6d& previous_length);

/// The sign of det S at unknowns w (+1 or -1; 0 where T is singular), as solve_pose_row
/// compares a row's with the previous row's: det T times the sign of cos EUy, so that both
/// spellings of a rotation give the same sign.
int determinant_sign(const Geometry& geometry, const Vector6d& w);

/// Relative residual |F_i| / L_i^2 a converged row may keep: 1e-12 (at 200 in, 4e-8 in^2,
/// 1e-10 in of length; a converged solve reaches ~1e-15 relative, 100 eps of |L|^2).
inline constexpr double kResidualTolerance = 1e-12;

}  // namespace tmbs
