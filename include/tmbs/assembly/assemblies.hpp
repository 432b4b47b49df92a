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
/// - once per geometry (AssemblySolver's constructor), the generic roots: the finite
///   nonsingular roots of the system for random complex L_i^2 (the start parameters). For the
///   default seed they come from stored tables: the report's TMBS's own roots; for any other
///   geometry, the 40 roots of a generic complex geometry G_0 (complex joints drawn with the
///   seed) at the same start parameters, carried to the geometry G_1 along the complex line
///   G(s) = (1 - s) G_0 + s G_1 of geometries (Morgan and Sommese's coefficient-parameter
///   homotopy: every isolated root of G_1 ends one of the 40 paths, and a generic complex G_0
///   keeps the real segment 0 <= s <= 1 off the discriminant with probability one, where a
///   real start geometry would not). Each leg's quadric is quadratic in s, so an evaluation of
///   the homotopy is three of the system's. Paths that share an endpoint are tracked again
///   carefully; a geometry with fewer than 40 roots (the TMBS's 28: the other paths end
///   singular, on e = 0 or at a multiple root) has every path tracked along a second arc of
///   the line, s = t + i t (1 - t), and keeps the union of both. For another seed, or when
///   that fails, a total-degree homotopy with the gamma trick solves the system, keeping the
///   finite nonsingular endpoints, and monodromy loops (tracking them around random loops in
///   the parameters) add any root the first run missed, until two loops in a row find
///   nothing new (128 paths and the loops: 8 times the work of the 40 paths);
/// - per set of lengths (AssemblySolver::solve), the straight segment from those complex
///   parameters to the real L_i^2 carries each start root to a target root (a real segment
///   misses the complex-codimension-one discriminant with probability one), tracked by an
///   RK4 predictor and a Newton corrector with an adaptive step; the target roots are closed
///   under complex conjugation, which checks that no path jumped;
/// - every real endpoint is polished by Newton-Raphson on the six length equations in double
///   precision (rotation-vector updates) and kept only when its length residual is small.
/// - a planar geometry (base and platform joints each in their frame's z = 0, the TMBS) has
///   the reflection across the base plane, (R, p) -> (M R M, M p) with M = diag(1, 1, -1),
///   as a symmetry of every length equation: a linear map of P^7 that pairs the roots for
///   every parameter value and maps each path onto its partner's. The start roots are checked
///   to pair up (else all are tracked), one path of each pair is tracked and the other's
///   endpoint is its mirror: 14 of the TMBS's 28 paths. Pairs whose endpoints fail the checks
///   below are tracked again path by path before any other retry.
/// Paths that fail are retried with smaller steps, then all paths through a random complex
/// detour; failures are counted and a result whose paths could not all be tracked says so.
/// The elimination route (a degree-40 univariate polynomial) was not taken: its coefficients
/// lose the roots' accuracy for badly scaled geometries, where the homotopy stays local.

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "tmbs/certify/certification.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs {

/// The most finite roots a six-actuator platform has (Husty 1996; Dietmaier 1998 all real).
inline constexpr int kMaxAssemblyModes = 40;

/// One real assembly mode.
struct AssemblyMode {
  Pose pose;                // canonical angles [rad], offsets from neutral [in]
  double residual = 0.0;    // max_i | |l_i(pose)| - L_i | [in]
  double cond_S = 0.0;      // 2-norm condition number of S at the pose (report Eq 35-38)
  bool above_base = false;  // platform origin above the base plane, HGT + Z > 0
  // The pose `tmbs pose --cold` returns: solve_pose_row from original_initial_guess with the
  // fast solver and the default options, when that row is solved (converged, above the base).
  bool nearest = false;
  double distance = 0.0;  // sort key: |offset| + r_P * rotation angle from neutral [in]
  // Krawczyk's interval test (certification.hpp) proves this the only solution in the box of
  // half-width certified_radius [in] in X, Y, Z and certified_radius / max|p_PoPi_P| [rad] in
  // the angles around it; certified_radius is 0 when not certified. error_bound [in] bounds
  // the pose's distance from that solution (Certificate::error_bound; 0 when not certified).
  bool certified = false;
  double certified_radius = 0.0;
  double error_bound = 0.0;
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
  int paths = 0;          // path endpoints, tracked or mirrored (the finite roots)
  int complex_roots = 0;  // endpoints that are not real
  int path_failures = 0;  // path trackings that failed, including those a retry repaired
  int paths_lost = 0;     // paths that no retry could track (status kIncomplete when > 0)
  int modes_missed = 0;   // 1 when the pose solver converged to a mode no path reached
                          // (status kIncomplete too): at most paths_lost + modes_missed
                          // modes are missing
  // Endpoints that are the mirror of a tracked path's across the base plane (planar
  // geometries, whose roots pair up: see the method above), not tracked again by a retry.
  int mirrored = 0;
};

/// All real assembly modes of one geometry; the start system is computed once, here.
/// The seed of the random start parameters of AssemblySolver's homotopy.
inline constexpr std::uint64_t kAssemblySeed = 20260613;

class AssemblySolver {
 public:
  struct StartSystem;

  /// Builds the start system of the geometry (deterministic for a seed: about 40 paths for the
  /// default seed, 128 and the monodromy loops for another).
  explicit AssemblySolver(const Geometry& geometry, std::uint64_t seed = kAssemblySeed);
  /// A solver over a start system built elsewhere (the core's tests build them with each of
  /// the start roots' sources).
  explicit AssemblySolver(std::shared_ptr<const StartSystem> start);

  /// Every real pose with these actuator lengths [in] (report Eq 46 for all roots at once).
  AssemblyModes solve(const Vector6d& length) const;

  /// The geometry the solver was built for.
  const Geometry& geometry() const;
  /// Finite roots of the geometry's generic system (40 for a general 6-6 geometry).
  int root_count() const;
  /// Whether the start system was computed (false: every solve returns kNoStartSystem).
  bool ready() const;

 private:
  std::shared_ptr<const StartSystem> start_;
};

/// All real assembly modes, with the start system of the last geometry cached per thread.
AssemblyModes solve_assemblies(const Geometry& geometry, const Vector6d& length);

/// A pose (any spelling of its angles) and the real assembly modes of its lengths, as the
/// menu's option 5 reports them after its last iterate.
struct PoseAmongModes {
  Certificate certificate;  // Krawczyk's test around the pose (certify_solution)
  AssemblyStatus status = AssemblyStatus::kComplete;  // kIncomplete: modes may be missing
  int modes = 0;                                      // real assembly modes of the lengths
  int other_modes = 0;                                // those that are not the pose
};

/// Certifies w (EUx, EUy, EUz, X, Y, VERT; report Eq 52) and counts the real modes of the
/// lengths other than it. A mode is the pose w when its canonical angles (modulo 2 pi) and
/// offsets lie in the certified box around w; without a certificate, when its rotation and
/// origin are within 1e-6 (relative to the largest length) of w's, the accuracy of a converged
/// Newton-Raphson pose (w converged to 1e-12, the modes to round-off).
PoseAmongModes pose_among_modes(const AssemblySolver& solver, const Vector6d& length,
                                const Vector6d& w);

}  // namespace tmbs
