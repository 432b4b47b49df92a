#pragma once
// The polynomial system of the assembly modes and its path tracker (internal to the core): the
// seven quadrics in Study's parameters on an affine chart of P^7, their evaluation, a complex
// linear solve, and the predictor-corrector tracker of the homotopies (include/tmbs/
// assemblies.hpp describes the method). Built with -fcx-fortran-rules (src/core/CMakeLists.txt).

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>

#include <Eigen/Core>

#include "tmbs/assembly/assemblies.hpp"

namespace tmbs {
namespace detail {

using Complex = std::complex<double>;
using Vector6c = Eigen::Matrix<Complex, 6, 1>;
using Vector7c = Eigen::Matrix<Complex, 7, 1>;
using Vector8c = Eigen::Matrix<Complex, 8, 1>;
using Matrix7c = Eigen::Matrix<Complex, 7, 7>;
using Matrix87c = Eigen::Matrix<Complex, 8, 7>;
using Matrix8c = Eigen::Matrix<Complex, 8, 8>;
using Vector8d = Eigen::Matrix<double, 8, 1>;
using Matrix8d = Eigen::Matrix<double, 8, 8>;

/// SplitMix64: a portable, seeded source of the random complex data of the homotopies.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  /// Uniform in [-1, 1).
  double uniform() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
  }
  Complex complex() { return {uniform(), uniform()}; }
  /// On the unit circle.
  Complex unit() {
    const double angle = std::numbers::pi * uniform();
    return {std::cos(angle), std::sin(angle)};
  }

 private:
  std::uint64_t state_;
};

/// The eight quadrics z^T Q_i z of P^7 (i = 0..5 the legs' A_i, 6 Study's quadric, 7 D) in
/// the chart z = z_p + N y: y^T P_i y + 2 q_i . y + r_i with P_i = N^T Q_i N, q_i = N^T Q_i z_p,
/// r_i = z_p^T Q_i z_p. In split form for the evaluation: column j of P_i in
/// P_re[64 j + 8 i ..] (real parts) and P_im (8 i + 7 is 0); q_re[i][c] = Re q_i(c)
/// (q_re[i][7] = 0).
struct ChartQuadrics {
  std::array<double, 64 * 7> P_re{};
  std::array<double, 64 * 7> P_im{};
  std::array<std::array<double, 8>, 8> q_re{};
  std::array<std::array<double, 8>, 8> q_im{};
  Vector8c r = Vector8c::Zero();
};

/// dF/dy in split form, the layout solve_in_place eliminates in: row i's real parts in
/// re[i][0..6], its imaginary parts in im[i][0..6]; lane 7 is 0.
struct Jacobian7 {
  alignas(64) double re[7][8];
  alignas(64) double im[7][8];
  /// The same matrix as complex numbers.
  Matrix7c matrix() const {
    Matrix7c A;
    for (int i = 0; i < 7; ++i) {
      for (int j = 0; j < 7; ++j) {
        A(i, j) = Complex(re[i][j], im[i][j]);
      }
    }
    return A;
  }
};

}  // namespace detail

/// The polynomial system of a geometry and its generic roots (the start system).
struct AssemblySolver::StartSystem {
  using Complex = detail::Complex;
  using Vector6c = detail::Vector6c;
  using Vector7c = detail::Vector7c;
  using Vector8c = detail::Vector8c;
  using Matrix87c = detail::Matrix87c;
  using Matrix8d = detail::Matrix8d;

  Geometry geometry;
  double scale = 1.0;            // the system's unit of length [in]
  double platform_radius = 0.0;  // mean |p_PoPi_P|, for the sort key [in]
  Vector8c z_p;                  // the affine chart z = z_p + N y of P^7
  Matrix87c N;
  // The quadrics in the chart, the legs' z^T A_i z = |e x_i - X_i e + 2 g|^2 (scaled).
  detail::ChartQuadrics quadrics;
  Vector6c lambda0;  // the start parameters: random complex L_i^2 (scaled)
  Vector6c detour;   // a second random complex parameter point, for retries
  int count = 0;     // finite nonsingular roots at lambda0
  std::array<Vector7c, kMaxAssemblyModes> roots;
  // Planar geometries (every base and platform joint in its frame's z = 0): the reflection
  // of a pose across the base plane, (R, p) -> (M R M, M p) with M = diag(1, 1, -1), keeps
  // every length, and in Study's parameters it is the linear map mirror_point (T z). So the
  // roots come in mirror pairs for every parameter value and the path of a root's mirror is
  // the mirror of its path: solve tracks one root of each pair. mirror[k] is root k's
  // partner (k itself when the root is its own mirror); symmetric is false, and every root
  // is tracked, when the geometry is not planar or the start roots do not pair up.
  std::array<int, kMaxAssemblyModes> mirror = {};
  bool symmetric = false;
  bool ready = false;
};

namespace detail {

using StartSystem = AssemblySolver::StartSystem;

/// Bilinear (unconjugated) product a^T b.
template <int N>
Complex bilinear(const Eigen::Matrix<Complex, N, 1>& a, const Eigen::Matrix<Complex, N, 1>& b) {
  return (a.array() * b.array()).sum();
}

/// The seven quadrics F(y; lambda) (six legs, Study's quadric), their Jacobian dF/dy, and
/// e . e (the derivative of leg equation i with respect to lambda_i is -e . e). In the chart
/// z = z_p + N y each quadric z^T Q z is y^T P y + 2 q . y + r with P = N^T Q N, q = N^T Q z_p,
/// r = z_p^T Q z_p, precomputed (ChartQuadrics): one 56 x 7 product per evaluation, in real
/// arithmetic on the split parts of P and vectorised across the 56 rows.
void evaluate(const StartSystem& system, const Vector6c& lambda, const Vector7c& y, Vector7c& F,
              Jacobian7& J, Complex& ee);

/// The quadrics of P^7 in a chart (ChartQuadrics): Q[i] for i = 0..7.
ChartQuadrics chart_quadrics(const Vector8c& z_p, const Matrix87c& N,
                             const std::array<Matrix8c, 8>& Q);

/// The complex line of geometries G(s) = (1 - s) G_0 + s G_1 at fixed parameters: each leg's
/// M_i is linear in its joints, so A_i(s) = M_i(s)^T M_i(s) is quadratic in s, and so are the
/// quadrics in the chart: constant + s linear + s^2 quadratic (Study's quadric and D in
/// `constant` only).
struct GeometryPath {
  ChartQuadrics constant;
  ChartQuadrics linear;
  ChartQuadrics quadratic;
};

/// The homotopy of a geometry path at parameters lambda: H(y, t) = F(y; G(s(t)), lambda) at the
/// point s = s(t) of the complex line of geometries through G_0 (s = 0) and G_1 (s = 1), dH/dy
/// and dH/dt = dF/ds ds/dt (three quadric evaluations, one per coefficient set).
void evaluate_path(const GeometryPath& path, const Vector6c& lambda, const Vector7c& y, Complex s,
                   Complex ds_dt, Vector7c& H, Jacobian7& H_y, Vector7c& H_t);

/// Solves A x = b (b becomes x) by Gaussian elimination with partial pivoting on
/// |re|^2 + |im|^2 (Eigen's PartialPivLU pivots on |.|, a hypot call per entry). The rows of
/// [A b] are held as 8 real and 8 imaginary parts, so that each elimination of a row is a few
/// 8-lane operations (on entries left of the pivot too, which are never read again); a second
/// right-hand side, when given, is solved in the same elimination (A x2 = second in place).
/// One division per pivot (its reciprocal). False when a pivot is zero or a result is not
/// finite.
bool solve_in_place(const Jacobian7& A, Vector7c& b, Vector7c* second = nullptr);

/// Settings of the path tracker.
struct TrackSettings {
  double initial_step = 0.1;
  double max_step = 0.5;
  int successes_to_grow = 1;  // accepted steps in a row before the step is doubled
  double min_step = 1e-12;
  int max_steps = 4000;
  // Largest first Newton correction accepted, relative to 1 + |y|: the predictor must land
  // this close to the path, which keeps the corrector near its own path. Loose by default:
  // a jump to another path leaves two paths on one endpoint, which check_endpoints detects
  // (a set of jumps that only permutes the endpoints gives the same roots).
  double max_first_correction = 3e-2;
  // Corrector convergence, relative to 1 + |y|: tight enough to stay on the path (distinct
  // paths are O(1e-3) apart or the step would shrink), loose enough to be met at round-off
  // when dF/dy has a condition number up to 1e6 (1e6 * eps = 2e-10); every endpoint is
  // polished to round-off afterwards.
  double tolerance = 1e-9;
  // When > 0, the corrector's tolerance on the steps that end before t = 1 (the last step
  // still meets `tolerance`): only the endpoint needs the full accuracy.
  double path_tolerance = 0.0;
  // When > 0, the step follows the predictor's error instead of doubling after successes:
  // the first Newton correction c (relative to 1 + |y|) is RK4's local error, O(h^5), so the
  // next step is h (step_target / c)^(1/5), within [h / 2, 2 h] and max_step.
  double step_target = 0.0;
  int max_corrections = 4;  // Newton iterations of the corrector, each contracting by 2 or more
  // When > 0, a rejected step of length h is retried at retry_fraction h, or, when its first
  // correction c exceeded max_first_correction, at that fraction of the length that RK4's
  // O(h^5) error puts at the limit, h (max_first_correction / c)^(1/5), but at least h / 4;
  // when 0, the step is halved.
  double retry_fraction = 0.0;
  // Accept once the quadratic convergence of the last two updates puts the next one below the
  // tolerance (which saves the evaluation that would only confirm it).
  bool estimate_convergence = false;
};

enum class PathOutcome { kReached, kFailed };

/// The tracker's settings along a straight segment of parameters, and of a path tracked again
/// (smaller steps, a closer predictor); assemblies.cpp says why each value.
TrackSettings normal_settings();
TrackSettings careful_settings();

/// Tracks y from t = 0 to t = 1 along H(y, t) = 0: RK4 on the Davidenko equation
/// dy/dt = -H_y^-1 H_t, a Newton corrector, the step doubled after successes in a row and
/// shrunk on a failure (TrackSettings::retry_fraction). `homotopy(y, t, H, H_y, H_t)` evaluates the
/// homotopy. The first RK4 stage of a step is the tangent at the corrector's last iterate, solved
/// in the same elimination as its Newton update (that iterate is within the corrector's tolerance
/// of the new point), and is kept when a step is rejected (y and t are unchanged).
template <typename Homotopy>
PathOutcome track(const Homotopy& homotopy, Vector7c& y, const TrackSettings& settings,
                  int& steps_taken) {
  Vector7c H;
  Vector7c H_t;
  Jacobian7 H_y;
  const auto tangent = [&](const Vector7c& at, double t, Vector7c& dy) {
    homotopy(at, t, H, H_y, H_t);
    dy = -H_t;
    return solve_in_place(H_y, dy);
  };
  double t = 0.0;
  double step = settings.initial_step;
  int successes = 0;
  Vector7c k1;
  bool have_k1 = false;
  for (steps_taken = 0; steps_taken < settings.max_steps; ++steps_taken) {
    if (t >= 1.0) {
      return PathOutcome::kReached;
    }
    const double h = std::min(step, 1.0 - t);
    const double t_next = (h == 1.0 - t) ? 1.0 : t + h;
    if (!have_k1) {
      have_k1 = tangent(y, t, k1);
    }
    Vector7c k2, k3, k4;
    bool ok = have_k1 && tangent(y + 0.5 * h * k1, t + 0.5 * h, k2) &&
              tangent(y + 0.5 * h * k2, t + 0.5 * h, k3) && tangent(y + h * k3, t_next, k4);
    Vector7c candidate = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    double first_correction = 0.0;
    double rejected_correction = 0.0;  // the first correction of a step rejected for its size
    Vector7c next_k1;
    bool have_next_k1 = false;
    if (ok) {
      ok = false;
      double previous = std::numeric_limits<double>::infinity();
      const double tolerance = (t_next < 1.0 && settings.path_tolerance > 0.0)
                                   ? settings.path_tolerance
                                   : settings.tolerance;
      for (int iteration = 0; iteration < settings.max_corrections; ++iteration) {
        homotopy(candidate, t_next, H, H_y, H_t);
        Vector7c delta = -H;
        next_k1 = -H_t;
        have_next_k1 = solve_in_place(H_y, delta, &next_k1);
        const double size = have_next_k1 ? delta.norm() : std::numeric_limits<double>::quiet_NaN();
        const double unit = 1.0 + candidate.norm();
        if (!std::isfinite(size) ||
            (iteration == 0 && size > settings.max_first_correction * unit)) {
          rejected_correction = iteration == 0 ? size / unit : 0.0;
          break;
        }
        if (iteration == 0) {
          first_correction = size / unit;
        }
        candidate += delta;
        if (size <= tolerance * unit) {
          ok = true;
          break;
        }
        if (size > 0.5 * previous) {
          break;  // not contracting: the predictor is outside Newton's basin
        }
        // Newton's error after this update, size^2 times the contraction constant that the
        // last two updates show (size / previous^2): below the tolerance, the step is done.
        if (settings.estimate_convergence && iteration > 0 &&
            size * size * size <= tolerance * unit * previous * previous) {
          ok = true;
          break;
        }
        previous = size;
      }
    }
    if (ok) {
      y = candidate;
      t = t_next;
      k1 = next_k1;
      have_k1 = have_next_k1;
      if (settings.step_target > 0.0) {
        const double factor =
            first_correction > 0.0 ? std::pow(settings.step_target / first_correction, 0.2) : 2.0;
        step = std::min(std::clamp(factor, 0.5, 2.0) * h, settings.max_step);
      } else if (++successes >= settings.successes_to_grow) {
        step = std::min(2.0 * step, settings.max_step);
        successes = 0;
      }
    } else {
      // From the rejected step's length h, not the step: a step clipped at t = 1 would else be
      // retried unchanged.
      if (settings.retry_fraction > 0.0) {
        double fraction = settings.retry_fraction;
        if (std::isfinite(rejected_correction) && rejected_correction > 0.0) {
          fraction = std::clamp(
              fraction * std::pow(settings.max_first_correction / rejected_correction, 0.2), 0.25,
              fraction);
        }
        step = fraction * h;
      } else {
        step *= 0.5;
      }
      successes = 0;
      if (step < settings.min_step) {
        return PathOutcome::kFailed;
      }
    }
  }
  return t >= 1.0 ? PathOutcome::kReached : PathOutcome::kFailed;
}

/// Tracks y along the straight segment of parameters from `from` to `to`.
PathOutcome track_parameters(const StartSystem& system, const Vector6c& from, const Vector6c& to,
                             Vector7c& y, const TrackSettings& settings);

/// A few Newton iterations on F(y; lambda) = 0 (to round-off); false when an update fails.
bool polish(const StartSystem& system, const Vector6c& lambda, Vector7c& y);

/// z = z_p + N y divided by its largest coordinate: the same point of P^7 for every chart.
Vector8c normalized_point(const StartSystem& system, const Vector7c& y);

/// The mirror of a normalized point of P^7 across the base plane, normalized: T z with
/// T = diag(1, -1, -1, 1, -1, 1, 1, -1). The reflection conjugates the rotation by M, which
/// on quaternions is q -> k q k^-1 = (q0, -q1, -q2, q3) =: phi(q); M p = -phi(p) for a pure
/// quaternion p, so g = p e / 2 goes to (M p) phi(e) / 2 = -phi(g).
Vector8c mirror_point(const Vector8c& u);

/// Real pose (R_BP, p_BoPo_B [in]) of a real point z = (e, g) of P^7 (scaled units).
void pose_of_point(const Vector8d& z, double scale, Eigen::Matrix3d& R_BP,
                   Eigen::Vector3d& p_BoPo_B);

/// Newton-Raphson on |l_i|^2 = L_i^2 in (rotation vector, translation), polishing a real root
/// (report Eq 46, 52 with R_BP updated by exp(w^) instead of Euler angles); the residual
/// max | |l_i| - L_i | [in] at the end.
double polish_real(const Geometry& geometry, const Vector6d& length, Eigen::Matrix3d& R_BP,
                   Eigen::Vector3d& p_BoPo_B);

/// Whether y is a regular root at the start parameters: finite, solving the system to
/// round-off (|F| <= 1e-10 (1 + |y|^2)), off e = 0 and with a well-conditioned Jacobian, as
/// every root build_start_system keeps.
bool regular_point(const StartSystem& system, const Vector7c& y);

/// Whether a root is already among the first `count` of a list (relative distance below 1e-7:
/// roots are accurate to ~1e-13 when nonsingular, and distinct generic roots lie O(1) apart).
bool contains(const std::array<Vector7c, kMaxAssemblyModes>& roots, int count, const Vector7c& y);

/// Where build_start_system takes the generic roots from.
enum class StartRoots {
  /// The stored roots of the report's TMBS (stored_start_roots); for another geometry at the
  /// default seed, the stored roots of the generic complex geometry carried along the
  /// geometry path (geometry_path_roots); else, or when those fail, computed.
  kStoredWhereKnown,
  /// Along the geometry path (the TMBS too), else computed.
  kGeometryPath,
  kComputed,  ///< always by the total-degree homotopy and the monodromy loops
};

/// The start system of a geometry (system.geometry set): its chart, start parameters and
/// generic roots; system.ready tells whether it was found.
void build_start_system(StartSystem& system, std::uint64_t seed,
                        StartRoots roots = StartRoots::kStoredWhereKnown);

using Vector3c = Eigen::Matrix<Complex, 3, 1>;
using Matrix36c = Eigen::Matrix<Complex, 3, 6>;
using Matrix48c = Eigen::Matrix<Complex, 4, 8>;

/// The generic complex geometry from which the geometry paths start: every coordinate of the
/// base joints (columns of X_B) and of the platform joints (x_P) uniform in the unit square of
/// C, in scaled units, drawn from Random(~seed) (another stream than the seed's chart).
struct GenericJoints {
  Matrix36c X_B;
  Matrix36c x_P;
};
GenericJoints generic_joints(std::uint64_t seed);

/// Leg i's M_i = [Rq(x_i) - Lq(X_i), 2 I], so that z^T M_i^T M_i z = |e x_i - X_i e + 2 g|^2
/// (the bilinear form, unconjugated, for complex joints).
Matrix48c leg_matrix(const Vector3c& x_P, const Vector3c& X_B);

/// The system of the generic complex geometry at a seed: the seed's chart and start
/// parameters (as build_start_system draws them), the legs' A_i = M_i^T M_i (complex
/// symmetric) of generic_joints, and its generic roots: the stored ones (stored_generic_roots,
/// kStoredWhereKnown: none without them) or computed by the total-degree homotopy and the
/// monodromy loops (kComputed). system.ready tells whether they were found; system.geometry
/// is unused (zero), the scale 1.
void build_generic_system(StartSystem& system, std::uint64_t seed, StartRoots roots);

/// For the default seed, with the generic geometry's chart and start parameters set up: its
/// 40 roots from a table (assembly_generic_roots.cpp), each checked by regular_point. False,
/// and the system's roots untouched, for another seed or when a stored root does not check
/// out.
bool stored_generic_roots(StartSystem& system, std::uint64_t seed);

/// The path of geometries from the generic joints (t = 0, the system `generic` of
/// build_generic_system) to system.geometry (t = 1, scaled), in the chart of both: with
/// D_i = M_i(1) - M_i(0), A_i(t) = A_i(0) + t (M_i(0)^T D_i + D_i^T M_i(0)) + t^2 D_i^T D_i.
GeometryPath geometry_path(const StartSystem& generic, const GenericJoints& joints,
                           const StartSystem& system);

/// What geometry_path_roots did.
struct GeometryPathReport {
  int paths = 0;        // stored roots, each tracked along every arc
  int arcs = 0;         // 1: the segment; 2: an arc too (fewer roots than paths on the first)
  int roots = 0;        // distinct finite regular endpoints: the roots found
  int retried = 0;      // paths tracked again carefully (their endpoints shared)
  int singular = 0;     // trackings that did not end at a regular root, retries included
  int evaluations = 0;  // of the homotopy
};

/// The generic roots of a real geometry (system's chart and start parameters set up for the
/// default seed): the generic geometry's stored roots tracked along the line of geometries
/// from it (s = 0) to system.geometry (s = 1, scaled) at the start parameters; the finite
/// regular endpoints (regular_point) are the roots (Morgan and Sommese's coefficient-parameter
/// homotopy: every isolated root ends a path, and the complex start geometry keeps the real
/// segment off the discriminant with probability one). Paths that share a regular endpoint (a
/// nonsingular root ends one path only: one jumped) are tracked again carefully. The segment
/// gives a general geometry its 40 roots, the most there are; with fewer (a degenerate
/// geometry, whose other paths end singular: on e = 0 or at a multiple root; or a lost path),
/// every path is tracked along the arc s = t + i t (1 - t) too and the roots are the union of
/// both. False, and the roots untouched, when the stored roots are not available or paths
/// still share an endpoint (build_start_system then computes the roots).
bool geometry_path_roots(StartSystem& system, std::uint64_t seed,
                         GeometryPathReport* report = nullptr);

/// For the report's TMBS (tmbs_geometry(), bit for bit) and the default seed, with the chart
/// and start parameters set up: the generic roots as build_start_system computes them, from a
/// table (assembly_stored_roots.cpp), each checked by regular_point. False, and the system's
/// roots untouched, for any other geometry or seed, or when a stored root does not check out
/// (then they are computed).
bool stored_start_roots(StartSystem& system, std::uint64_t seed);

/// The roots of a stored table (each row y_0 .. y_6 as real and imaginary parts) as the
/// system's, each checked by regular_point; false, and the roots untouched, if one is not.
bool load_stored_roots(StartSystem& system, std::span<const std::array<double, 14>> table);

}  // namespace detail
}  // namespace tmbs
