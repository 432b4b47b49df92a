#pragma once
/// \file
/// Every real assembly mode of a six-actuator platform for given lengths: all the poses with
/// those actuator lengths (the forward kinematics of report section 5.8 solved globally, not
/// by Newton-Raphson from one guess).
///
/// Method: a polynomial homotopy in Study's parameters (the "soma" coordinates of the
/// Husty 1996 formulation). A pose (R_BP, p_BoPo_B) is the point z = (e, g) of P^7 with e the
/// rotation's quaternion and g = p e / 2 (p the translation as a pure quaternion). Then
/// e . g = 0 (Study's quadric) and, for actuator i, |l_i|^2 |e|^2 = |e x_i - X_i e + 2 g|^2,
/// so each length equation |l_i|^2 = L_i^2 is a quadric z^T (A_i - L_i^2 D) z = 0 with
/// A_i = M_i^T M_i, M_i = [Rq(x_i) - Lq(X_i), 2 I] and D = diag(1, 1, 1, 1, 0, 0, 0, 0).
/// Seven quadrics in P^7: Bezout 128, of which a general 6-6 geometry has 40 finite roots
/// (Husty 1996, Wampler 1996); the other 88 lie on e = 0, g . g = 0, which no pose reaches.
/// The lengths enter only as the linear parameters L_i^2, which makes a parameter homotopy
/// the natural route:
/// - once per geometry (AssemblySolver's constructor), a total-degree homotopy with the gamma
///   trick solves the system for random complex L_i^2, keeping the finite nonsingular
///   endpoints, and monodromy loops (tracking them around random loops in the parameters)
///   add any root the first run missed, until two loops in a row find nothing new;
/// - per set of lengths (AssemblySolver::solve), the straight segment from those complex
///   parameters to the real L_i^2 carries each start root to a target root (a real segment
///   misses the complex-codimension-one discriminant with probability one), tracked by an
///   RK4 predictor and a Newton corrector with an adaptive step; the target roots are closed
///   under complex conjugation, which checks that no path jumped;
/// - every real endpoint is polished by Newton-Raphson on the six length equations in double
///   precision (rotation-vector updates) and kept only when its length residual is small.
/// Paths that fail are retried with smaller steps, then all paths through a random complex
/// detour; failures are counted and a result whose paths could not all be tracked says so.
/// The elimination route (a degree-40 univariate polynomial) was not taken: its coefficients
/// lose the roots' accuracy for badly scaled geometries, where the homotopy stays local.

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "tmbs/geometry.hpp"
#include "tmbs/notation.hpp"
#include "tmbs/pose.hpp"

namespace tmbs {

/// The most finite roots a six-actuator platform has (Husty 1996; Dietmaier 1998 all real).
inline constexpr int kMaxAssemblyModes = 40;

/// The canonical Euler angles of a rotation: R = Rz(EUz) Ry(EUy) Rx(EUx) with EUx, EUz in
/// (-pi, pi] and EUy in [-pi/2, pi/2] (inverse of report Eq 4). At EUy = +-pi/2 only EUz -+ EUx
/// is defined: EUx = 0 is chosen.
Eigen::Vector3d canonical_euler_angles(const Eigen::Matrix3d& R_BP);

/// One real assembly mode.
struct AssemblyMode {
  Pose pose;                // canonical angles [rad], offsets from neutral [in]
  double residual = 0.0;    // max_i | |l_i(pose)| - L_i | [in]
  double cond_S = 0.0;      // 2-norm condition number of S at the pose (report Eq 35-38)
  bool above_base = false;  // platform origin above the base plane, HGT + Z > 0
  bool nearest = false;     // the pose Newton-Raphson reaches from the original initial guess
  double distance = 0.0;    // sort key: |offset| + r_P * rotation angle from neutral [in]
};

/// How complete a set of modes is.
enum class AssemblyStatus {
  kComplete,        ///< every path was tracked: these are all the real modes
  kIncomplete,      ///< some paths could not be tracked: modes may be missing
  kInvalidLengths,  ///< a length is not finite or not positive
  kNoStartSystem,   ///< the geometry's start system could not be computed
};

/// A short English description of an assembly status, for messages.
constexpr std::string_view describe(AssemblyStatus status) {
  switch (status) {
    case AssemblyStatus::kComplete:
      return "ok";
    case AssemblyStatus::kIncomplete:
      return "some homotopy paths could not be tracked: modes may be missing";
    case AssemblyStatus::kInvalidLengths:
      return "the lengths must be finite and positive";
    case AssemblyStatus::kNoStartSystem:
      return "no start system for this geometry";
  }
  return "unknown status";
}

/// The real assembly modes for one set of lengths, sorted by AssemblyMode::distance.
struct AssemblyModes {
  AssemblyStatus status = AssemblyStatus::kComplete;
  int count = 0;                                           // real modes found
  std::array<AssemblyMode, kMaxAssemblyModes> modes = {};  // the first `count` are valid
  int paths = 0;          // paths tracked (the geometry's number of finite roots)
  int complex_roots = 0;  // endpoints that are not real
  int path_failures = 0;  // path trackings that failed, including those a retry repaired
  int paths_lost = 0;     // paths that no retry could track (status kIncomplete when > 0)
};

/// All real assembly modes of one geometry; the start system is computed once, here.
class AssemblySolver {
 public:
  /// Builds the start system of the geometry (about 100 paths; deterministic for a seed).
  explicit AssemblySolver(const Geometry& geometry, std::uint64_t seed = 20260613);

  /// Every real pose with these actuator lengths [in] (report Eq 46 for all roots at once).
  AssemblyModes solve(const Vector6d& length) const;

  /// The geometry the solver was built for.
  const Geometry& geometry() const;
  /// Finite roots of the geometry's generic system (40 for a general 6-6 geometry).
  int root_count() const;
  /// Whether the start system was computed (false: every solve returns kNoStartSystem).
  bool ready() const;

  struct StartSystem;

 private:
  std::shared_ptr<const StartSystem> start_;
};

/// All real assembly modes, with the start system of the last geometry cached per thread.
AssemblyModes solve_assemblies(const Geometry& geometry, const Vector6d& length);

}  // namespace tmbs
