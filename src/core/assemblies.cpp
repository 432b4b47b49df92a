#include "tmbs/assemblies.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "tmbs/forward_kinematics.hpp"
#include "tmbs/jacobian.hpp"
#include "tmbs/kinematics.hpp"

namespace tmbs {

using Complex = std::complex<double>;
using Vector6c = Eigen::Matrix<Complex, 6, 1>;
using Vector7c = Eigen::Matrix<Complex, 7, 1>;
using Vector8c = Eigen::Matrix<Complex, 8, 1>;
using Matrix7c = Eigen::Matrix<Complex, 7, 7>;
using Matrix87c = Eigen::Matrix<Complex, 8, 7>;
using Vector8d = Eigen::Matrix<double, 8, 1>;
using Matrix8d = Eigen::Matrix<double, 8, 8>;

/// The polynomial system of a geometry and its generic roots (the start system).
struct AssemblySolver::StartSystem {
  Geometry geometry;
  double scale = 1.0;            // the system's unit of length [in]
  double platform_radius = 0.0;  // mean |p_PoPi_P|, for the sort key [in]
  std::array<Matrix8d, 6> A;     // z^T A_i z = |e x_i - X_i e + 2 g|^2 (scaled)
  Vector8c z_p;                  // the affine chart z = z_p + N y of P^7
  Matrix87c N;
  // In the chart: rows 7i..7i+6 of P are P_i = N^T Q_i N (i = 0..5 the legs' A_i, 6 Study's
  // quadric, 7 D), column i of q is N^T Q_i z_p, r(i) = z_p^T Q_i z_p.
  Eigen::Matrix<Complex, 56, 7> P;
  Eigen::Matrix<Complex, 7, 8> q;
  Eigen::Matrix<Complex, 8, 1> r;
  Vector6c lambda0;  // the start parameters: random complex L_i^2 (scaled)
  Vector6c detour;   // a second random complex parameter point, for retries
  int count = 0;     // finite nonsingular roots at lambda0
  std::array<Vector7c, kMaxAssemblyModes> roots;
  bool ready = false;
};

namespace {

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

/// Left multiplication by the pure quaternion (0, p): Lq(p) q = p q.
Eigen::Matrix4d left_multiplication(const Eigen::Vector3d& p) {
  Eigen::Matrix4d L;
  L << 0, -p(0), -p(1), -p(2),  //
      p(0), 0, -p(2), p(1),     //
      p(1), p(2), 0, -p(0),     //
      p(2), -p(1), p(0), 0;
  return L;
}

/// Right multiplication by the pure quaternion (0, q): Rq(q) p = p q.
Eigen::Matrix4d right_multiplication(const Eigen::Vector3d& q) {
  Eigen::Matrix4d R;
  R << 0, -q(0), -q(1), -q(2),  //
      q(0), 0, q(2), -q(1),     //
      q(1), -q(2), 0, q(0),     //
      q(2), q(1), -q(0), 0;
  return R;
}

/// The quaternion product a b, (w, x, y, z).
Eigen::Vector4d quaternion_product(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  Eigen::Vector4d c;
  c(0) = a(0) * b(0) - a.tail<3>().dot(b.tail<3>());
  c.tail<3>() = a(0) * b.tail<3>() + b(0) * a.tail<3>() + a.tail<3>().cross(b.tail<3>());
  return c;
}

/// Bilinear (unconjugated) product a^T b.
template <int N>
Complex bilinear(const Eigen::Matrix<Complex, N, 1>& a, const Eigen::Matrix<Complex, N, 1>& b) {
  return (a.array() * b.array()).sum();
}

/// The seven quadrics F(y; lambda) (six legs, Study's quadric), their Jacobian dF/dy, and
/// e . e (the derivative of leg equation i with respect to lambda_i is -e . e). In the chart
/// z = z_p + N y each quadric z^T Q z is y^T P y + 2 q . y + r with P = N^T Q N, q = N^T Q z_p,
/// r = z_p^T Q z_p, precomputed: one 56 x 7 product per evaluation.
void evaluate(const AssemblySolver::StartSystem& system, const Vector6c& lambda, const Vector7c& y,
              Vector7c& F, Matrix7c& J, Complex& ee) {
  const Eigen::Matrix<Complex, 56, 1> Py = system.P * y;
  const Vector7c Ky = Py.tail<7>() + system.q.col(7);
  ee = bilinear<7>(y, Ky + system.q.col(7)) + system.r(7);
  for (int i = 0; i < 7; ++i) {
    const Vector7c half_gradient = Py.segment<7>(7 * i) + system.q.col(i);
    F(i) = bilinear<7>(y, half_gradient + system.q.col(i)) + system.r(i);
    if (i < 6) {
      F(i) -= lambda(i) * ee;
      J.row(i) = 2.0 * (half_gradient - lambda(i) * Ky).transpose();
    } else {
      J.row(i) = 2.0 * half_gradient.transpose();
    }
  }
}

/// Solves A x = b in place (b becomes x) by Gaussian elimination with partial pivoting on
/// |re|^2 + |im|^2 (Eigen's PartialPivLU pivots on |.|, a hypot call per entry: half the
/// time of the homotopy). False when a pivot is zero or the result is not finite.
bool solve_in_place(Matrix7c A, Vector7c& b) {
  for (int k = 0; k < 7; ++k) {
    int pivot = k;
    double largest = std::norm(A(k, k));
    for (int i = k + 1; i < 7; ++i) {
      const double size = std::norm(A(i, k));
      if (size > largest) {
        largest = size;
        pivot = i;
      }
    }
    if (!(largest > 0.0)) {
      return false;
    }
    if (pivot != k) {
      A.row(k).swap(A.row(pivot));
      std::swap(b(k), b(pivot));
    }
    const Complex inverse = 1.0 / A(k, k);
    for (int i = k + 1; i < 7; ++i) {
      const Complex factor = A(i, k) * inverse;
      for (int j = k + 1; j < 7; ++j) {
        A(i, j) -= factor * A(k, j);
      }
      b(i) -= factor * b(k);
    }
  }
  for (int k = 6; k >= 0; --k) {
    Complex sum = b(k);
    for (int j = k + 1; j < 7; ++j) {
      sum -= A(k, j) * b(j);
    }
    b(k) = sum / A(k, k);
  }
  return b.allFinite();
}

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
};

enum class PathOutcome { kReached, kFailed };

/// Tracks y from t = 0 to t = 1 along H(y, t) = 0: RK4 on the Davidenko equation
/// dy/dt = -H_y^-1 H_t, a Newton corrector, the step doubled after successes in a row and
/// halved on a failure. `homotopy(y, t, H, H_y, H_t)` evaluates the homotopy.
template <typename Homotopy>
PathOutcome track(const Homotopy& homotopy, Vector7c& y, const TrackSettings& settings,
                  int& steps_taken) {
  Vector7c H;
  Vector7c H_t;
  Matrix7c H_y;
  const auto tangent = [&](const Vector7c& at, double t, Vector7c& dy) {
    homotopy(at, t, H, H_y, H_t);
    dy = -H_t;
    return solve_in_place(H_y, dy);
  };
  double t = 0.0;
  double step = settings.initial_step;
  int successes = 0;
  for (steps_taken = 0; steps_taken < settings.max_steps; ++steps_taken) {
    if (t >= 1.0) {
      return PathOutcome::kReached;
    }
    const double h = std::min(step, 1.0 - t);
    const double t_next = (h == 1.0 - t) ? 1.0 : t + h;
    Vector7c k1, k2, k3, k4;
    bool ok = tangent(y, t, k1) && tangent(y + 0.5 * h * k1, t + 0.5 * h, k2) &&
              tangent(y + 0.5 * h * k2, t + 0.5 * h, k3) && tangent(y + h * k3, t_next, k4);
    Vector7c candidate = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (ok) {
      ok = false;
      double previous = std::numeric_limits<double>::infinity();
      for (int iteration = 0; iteration < 4; ++iteration) {
        homotopy(candidate, t_next, H, H_y, H_t);
        Vector7c delta = -H;
        const double size =
            solve_in_place(H_y, delta) ? delta.norm() : std::numeric_limits<double>::quiet_NaN();
        const double unit = 1.0 + candidate.norm();
        if (!std::isfinite(size) ||
            (iteration == 0 && size > settings.max_first_correction * unit)) {
          break;
        }
        candidate += delta;
        if (size <= settings.tolerance * unit) {
          ok = true;
          break;
        }
        if (size > 0.5 * previous) {
          break;  // not contracting: the predictor is outside Newton's basin
        }
        previous = size;
      }
    }
    if (ok) {
      y = candidate;
      t = t_next;
      if (++successes >= settings.successes_to_grow) {
        step = std::min(2.0 * step, settings.max_step);
        successes = 0;
      }
    } else {
      step *= 0.5;
      successes = 0;
      if (step < settings.min_step) {
        return PathOutcome::kFailed;
      }
    }
  }
  return t >= 1.0 ? PathOutcome::kReached : PathOutcome::kFailed;
}

/// Tracks y along the straight segment of parameters from `from` to `to`.
PathOutcome track_parameters(const AssemblySolver::StartSystem& system, const Vector6c& from,
                             const Vector6c& to, Vector7c& y, const TrackSettings& settings) {
  const Vector6c direction = to - from;
  const auto homotopy = [&](const Vector7c& at, double s, Vector7c& H, Matrix7c& H_y,
                            Vector7c& H_s) {
    Complex ee;
    evaluate(system, from + s * direction, at, H, H_y, ee);
    H_s.head<6>() = -ee * direction;
    H_s(6) = 0.0;
  };
  int steps = 0;
  return track(homotopy, y, settings, steps);
}

/// A few Newton iterations on F(y; lambda) = 0 (to round-off); false when an update fails.
bool polish(const AssemblySolver::StartSystem& system, const Vector6c& lambda, Vector7c& y) {
  Vector7c F;
  Matrix7c J;
  Complex ee;
  for (int iteration = 0; iteration < 6; ++iteration) {
    evaluate(system, lambda, y, F, J, ee);
    Vector7c delta = -F;
    if (!solve_in_place(J, delta)) {
      return false;
    }
    y += delta;
    if (delta.norm() <= 1e-15 * (1.0 + y.norm())) {
      break;
    }
  }
  return true;
}

/// z = z_p + N y divided by its largest coordinate: the same point of P^7 for every chart.
Vector8c normalized_point(const AssemblySolver::StartSystem& system, const Vector7c& y) {
  const Vector8c z = system.z_p + system.N * y;
  Eigen::Index largest = 0;
  z.cwiseAbs().maxCoeff(&largest);
  return z / z(largest);
}

/// Whether a root is already in a list (relative distance below 1e-7: roots are accurate to
/// ~1e-13 when nonsingular, and distinct generic roots lie O(1) apart).
bool contains(const std::array<Vector7c, kMaxAssemblyModes>& roots, int count, const Vector7c& y) {
  for (int k = 0; k < count; ++k) {
    if ((roots[static_cast<std::size_t>(k)] - y).norm() <= 1e-7 * (1.0 + y.norm())) {
      return true;
    }
  }
  return false;
}

/// Whether a root at the start parameters is finite and nonsingular (not on e = 0).
bool regular_root(const AssemblySolver::StartSystem& system, Vector7c& y) {
  if (!polish(system, system.lambda0, y)) {
    return false;
  }
  const Vector8c z = system.z_p + system.N * y;
  Vector7c F;
  Matrix7c J;
  Complex ee;
  evaluate(system, system.lambda0, y, F, J, ee);
  const double rcond = Eigen::PartialPivLU<Matrix7c>(J).rcond();
  // rcond 1e-9: far above the ~1e-16 of the singular endpoints on e = 0, far below the
  // ~1e-3 of generic roots; |e| / |z| 1e-5 separates e = 0 from poses the same way.
  return y.allFinite() && rcond > 1e-9 && z.head<4>().norm() > 1e-5 * z.norm() &&
         F.norm() <= 1e-10 * (1.0 + y.squaredNorm());
}

/// The start system: chart, start parameters, and the roots by a total-degree homotopy and
/// monodromy loops.
void build_start_system(AssemblySolver::StartSystem& system, std::uint64_t seed) {
  const Geometry& geometry = system.geometry;
  system.scale = std::max({geometry.p_BoBi_B.cwiseAbs().maxCoeff(),
                           geometry.p_PoPi_P.cwiseAbs().maxCoeff(), geometry.hgt});
  system.platform_radius = geometry.p_PoPi_P.colwise().norm().mean();
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d x = geometry.p_PoPi_P.col(i) / system.scale;
    const Eigen::Vector3d X = geometry.p_BoBi_B.col(i) / system.scale;
    Eigen::Matrix<double, 4, 8> M;
    M.leftCols<4>() = right_multiplication(x) - left_multiplication(X);
    M.rightCols<4>() = 2.0 * Eigen::Matrix4d::Identity();
    system.A[static_cast<std::size_t>(i)] = M.transpose() * M;
  }
  Random random(seed);
  for (int k = 0; k < 8; ++k) {
    system.z_p(k) = random.complex();
    for (int j = 0; j < 7; ++j) {
      system.N(k, j) = random.complex();
    }
  }
  for (int i = 0; i < 8; ++i) {
    Matrix8d Q = Matrix8d::Zero();
    if (i < 6) {
      Q = system.A[static_cast<std::size_t>(i)];
    } else if (i == 6) {  // Study: e . g = z^T [0 I/2; I/2 0] z
      Q.topRightCorner<4, 4>() = 0.5 * Eigen::Matrix4d::Identity();
      Q.bottomLeftCorner<4, 4>() = 0.5 * Eigen::Matrix4d::Identity();
    } else {  // D: e . e
      Q.topLeftCorner<4, 4>() = Eigen::Matrix4d::Identity();
    }
    const Eigen::Matrix<Complex, 8, 8> Qc = Q.cast<Complex>();
    system.P.block<7, 7>(7 * i, 0) = system.N.transpose() * Qc * system.N;
    system.q.col(i) = system.N.transpose() * Qc * system.z_p;
    system.r(i) = (system.z_p.transpose() * Qc * system.z_p)(0, 0);
  }
  for (int i = 0; i < 6; ++i) {
    system.lambda0(i) = random.complex();
    system.detour(i) = random.complex();
  }

  // Total degree: H = gamma (1 - t) G + t F with G_k = y_k^2 - 1, 2^7 start roots +-1.
  const Complex gamma = random.unit();
  const auto total_degree = [&](const Vector7c& at, double t, Vector7c& H, Matrix7c& H_y,
                                Vector7c& H_t) {
    Complex ee;
    Vector7c F;
    evaluate(system, system.lambda0, at, F, H_y, ee);
    const Vector7c G = (at.array().square() - 1.0).matrix();
    H = gamma * (1.0 - t) * G + t * F;
    H_y *= t;
    H_y.diagonal() += gamma * (1.0 - t) * 2.0 * at;
    H_t = F - gamma * G;
  };
  TrackSettings settings;  // careful: a root lost here is lost for every set of lengths
  settings.initial_step = 0.02;
  settings.max_step = 0.1;
  settings.successes_to_grow = 3;
  settings.max_first_correction = 1e-4;
  settings.min_step = 1e-9;  // the 88 paths to e = 0 end singular: give up on them early
  system.count = 0;
  for (int start = 0; start < 128; ++start) {
    Vector7c y;
    for (int k = 0; k < 7; ++k) {
      y(k) = ((start >> k) & 1) ? 1.0 : -1.0;
    }
    int steps = 0;
    if (track(total_degree, y, settings, steps) != PathOutcome::kReached ||
        !regular_root(system, y) || contains(system.roots, system.count, y)) {
      continue;
    }
    if (system.count == kMaxAssemblyModes) {
      return;  // more than 40 finite roots: not a system of this form
    }
    system.roots[static_cast<std::size_t>(system.count++)] = y;
  }

  // Monodromy: loops lambda0 -> a -> b -> lambda0 permute the roots; a new endpoint is a
  // root the total-degree run missed. Stop after two loops in a row that add nothing.
  int quiet_loops = 0;
  for (int loop = 0; loop < 8 && quiet_loops < 2 && system.count > 0; ++loop) {
    Vector6c a;
    Vector6c b;
    for (int i = 0; i < 6; ++i) {
      a(i) = random.complex();
      b(i) = random.complex();
    }
    bool added = false;
    const int known = system.count;
    for (int k = 0; k < known; ++k) {
      Vector7c y = system.roots[static_cast<std::size_t>(k)];
      TrackSettings loop_settings;
      loop_settings.initial_step = 0.02;
      loop_settings.max_step = 0.1;
      loop_settings.successes_to_grow = 3;
      loop_settings.max_first_correction = 1e-4;
      if (track_parameters(system, system.lambda0, a, y, loop_settings) != PathOutcome::kReached ||
          track_parameters(system, a, b, y, loop_settings) != PathOutcome::kReached ||
          track_parameters(system, b, system.lambda0, y, loop_settings) != PathOutcome::kReached ||
          !regular_root(system, y) || contains(system.roots, system.count, y)) {
        continue;
      }
      if (system.count == kMaxAssemblyModes) {
        return;
      }
      system.roots[static_cast<std::size_t>(system.count++)] = y;
      added = true;
    }
    quiet_loops = added ? 0 : quiet_loops + 1;
  }
  system.ready = system.count > 0;
}

/// Real pose (R_BP, p_BoPo_B [in]) of a real point z = (e, g) of P^7 (scaled units).
void pose_of_point(const Vector8d& z, double scale, Eigen::Matrix3d& R_BP,
                   Eigen::Vector3d& p_BoPo_B) {
  const Eigen::Vector4d e = z.head<4>();
  const Eigen::Vector4d g = z.tail<4>();
  const double E = e.squaredNorm();
  const Eigen::Vector4d e_conjugate(e(0), -e(1), -e(2), -e(3));
  p_BoPo_B = (2.0 / E) * quaternion_product(g, e_conjugate).tail<3>() * scale;
  R_BP = Eigen::Quaterniond(e(0), e(1), e(2), e(3)).normalized().toRotationMatrix();
}

/// Newton-Raphson on |l_i|^2 = L_i^2 in (rotation vector, translation), polishing a real root
/// (report Eq 46, 52 with R_BP updated by exp(w^) instead of Euler angles); the residual
/// max | |l_i| - L_i | [in] at the end.
double polish_real(const Geometry& geometry, const Vector6d& length, Eigen::Matrix3d& R_BP,
                   Eigen::Vector3d& p_BoPo_B) {
  const double scale = std::max(length.maxCoeff(), 1.0);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const Matrix36d p_PoPi_B = R_BP * geometry.p_PoPi_P;
    const Matrix36d l_BiPi_B = (p_PoPi_B.colwise() + p_BoPo_B) - geometry.p_BoBi_B;
    Vector6d F = l_BiPi_B.colwise().squaredNorm().transpose() - length.cwiseAbs2();
    Matrix6d J;
    for (int i = 0; i < 6; ++i) {
      J.block<1, 3>(i, 0) = 2.0 * p_PoPi_B.col(i).cross(l_BiPi_B.col(i)).transpose();
      J.block<1, 3>(i, 3) = 2.0 * l_BiPi_B.col(i).transpose();
    }
    const Vector6d delta = Eigen::PartialPivLU<Matrix6d>(J).solve(-F);
    if (!delta.allFinite()) {
      break;
    }
    const Eigen::Vector3d omega = delta.head<3>();
    const double angle = omega.norm();
    if (angle > 0.0) {
      R_BP = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix() * R_BP;
    }
    p_BoPo_B += delta.tail<3>();
    // Converged when the update is at round-off: 4 eps in angle, 4 eps * scale in offset.
    if (angle <= 1e-15 && delta.tail<3>().norm() <= 1e-15 * scale) {
      break;
    }
  }
  const Eigen::Quaterniond q(R_BP);  // re-orthonormalise after the updates
  R_BP = q.normalized().toRotationMatrix();
  const Matrix36d l_BiPi_B = ((R_BP * geometry.p_PoPi_P).colwise() + p_BoPo_B) - geometry.p_BoBi_B;
  const double residual = (l_BiPi_B.colwise().norm().transpose() - length).cwiseAbs().maxCoeff();
  return std::isfinite(residual) ? residual : std::numeric_limits<double>::infinity();
}

/// Endpoints of every path for one set of lengths.
struct Endpoints {
  std::array<Vector7c, kMaxAssemblyModes> y;
  std::array<Vector8c, kMaxAssemblyModes> point;  // normalized in P^7
  std::array<bool, kMaxAssemblyModes> bad = {};
};

/// Marks failed, duplicated and conjugate-less endpoints as bad; returns how many are bad.
int check_endpoints(int count, Endpoints& endpoints) {
  // Real when every normalized coordinate has |Im| <= 1e-7 (generic roots are accurate to
  // ~1e-13; a near-double root to ~sqrt(eps) = 1e-8).
  constexpr double kReal = 1e-7;
  constexpr double kSame = 1e-8;  // distinct roots of a real target lie far above this
  int bad = 0;
  for (int k = 0; k < count; ++k) {
    auto& bad_k = endpoints.bad[static_cast<std::size_t>(k)];
    const Vector8c& u = endpoints.point[static_cast<std::size_t>(k)];
    if (bad_k || !u.allFinite()) {
      bad_k = true;
      ++bad;
      continue;
    }
    bool duplicate = false;
    bool conjugate = u.imag().cwiseAbs().maxCoeff() <= kReal;
    for (int j = 0; j < count; ++j) {
      if (j == k) {
        continue;
      }
      const Vector8c& v = endpoints.point[static_cast<std::size_t>(j)];
      duplicate = duplicate || (u - v).norm() <= kSame;
      conjugate = conjugate || (u.conjugate() - v).norm() <= 1e-6;
    }
    if (duplicate || !conjugate) {
      bad_k = true;
      ++bad;
    }
  }
  return bad;
}

}  // namespace

Eigen::Vector3d canonical_euler_angles(const Eigen::Matrix3d& R_BP) {
  // R = Rz(c) Ry(b) Rx(a): R(2,0) = -sin b, R(2,1) = cos b sin a, R(2,2) = cos b cos a,
  // R(1,0) = cos b sin c, R(0,0) = cos b cos c (report Eq 4).
  const double sin_b = std::clamp(-R_BP(2, 0), -1.0, 1.0);
  const double cos_b = std::hypot(R_BP(2, 1), R_BP(2, 2));
  const double b = std::atan2(sin_b, cos_b);
  double a = 0.0;
  double c = 0.0;
  // cos b below 1e-12: a and c are not separable (a change of 1 rad in either moves R by
  // ~cos b); Rz(c) Ry(+-pi/2) has R(0,1) = -sin c, R(1,1) = cos c.
  if (cos_b > 1e-12) {
    a = std::atan2(R_BP(2, 1), R_BP(2, 2));
    c = std::atan2(R_BP(1, 0), R_BP(0, 0));
  } else {
    c = std::atan2(-R_BP(0, 1), R_BP(1, 1));
  }
  const auto half_open = [](double angle) {
    return angle <= -std::numbers::pi ? std::numbers::pi : angle;
  };
  return {half_open(a), b, half_open(c)};
}

AssemblySolver::AssemblySolver(const Geometry& geometry, std::uint64_t seed) {
  auto system = std::make_shared<StartSystem>();
  system->geometry = geometry;
  if (geometry.p_BoBi_B.allFinite() && geometry.p_PoPi_P.allFinite() &&
      std::isfinite(geometry.hgt) && geometry.hgt > 0.0) {
    build_start_system(*system, seed);
  }
  start_ = std::move(system);
}

const Geometry& AssemblySolver::geometry() const { return start_->geometry; }
int AssemblySolver::root_count() const { return start_->count; }
bool AssemblySolver::ready() const { return start_->ready; }

AssemblyModes AssemblySolver::solve(const Vector6d& length) const {
  const StartSystem& system = *start_;
  const Geometry& geometry = system.geometry;
  AssemblyModes result;
  if (!system.ready) {
    result.status = AssemblyStatus::kNoStartSystem;
    return result;
  }
  if (!length.allFinite() || !(length.minCoeff() > 0.0)) {
    result.status = AssemblyStatus::kInvalidLengths;
    return result;
  }
  const int count = system.count;
  result.paths = count;
  Vector6c lambda1;
  for (int i = 0; i < 6; ++i) {
    const double scaled = length(i) / system.scale;
    lambda1(i) = scaled * scaled;
  }

  Endpoints endpoints;
  const auto finish = [&](int k, Vector7c y, PathOutcome outcome) {
    const auto index = static_cast<std::size_t>(k);
    endpoints.bad[index] = outcome != PathOutcome::kReached;
    if (!endpoints.bad[index]) {
      polish(system, lambda1, y);
    }
    endpoints.y[index] = y;
    endpoints.point[index] = normalized_point(system, y);
    if (endpoints.bad[index]) {
      ++result.path_failures;
    }
  };
  // First attempt: every path along the straight segment.
  const TrackSettings normal;
  for (int k = 0; k < count; ++k) {
    Vector7c y = system.roots[static_cast<std::size_t>(k)];
    finish(k, y, track_parameters(system, system.lambda0, lambda1, y, normal));
  }
  int bad = check_endpoints(count, endpoints);
  // Second: the bad paths again with steps ten times smaller and a closer predictor.
  TrackSettings careful;
  careful.initial_step = 0.002;
  careful.max_step = 0.01;
  careful.max_first_correction = 1e-6;
  careful.successes_to_grow = 3;
  careful.max_steps = 40000;
  if (bad > 0) {
    for (int k = 0; k < count; ++k) {
      if (endpoints.bad[static_cast<std::size_t>(k)]) {
        Vector7c y = system.roots[static_cast<std::size_t>(k)];
        finish(k, y, track_parameters(system, system.lambda0, lambda1, y, careful));
      }
    }
    bad = check_endpoints(count, endpoints);
  }
  // Third: every path through the detour parameters, carefully.
  if (bad > 0) {
    for (int k = 0; k < count; ++k) {
      Vector7c y = system.roots[static_cast<std::size_t>(k)];
      PathOutcome outcome = track_parameters(system, system.lambda0, system.detour, y, careful);
      if (outcome == PathOutcome::kReached) {
        outcome = track_parameters(system, system.detour, lambda1, y, careful);
      }
      finish(k, y, outcome);
    }
    bad = check_endpoints(count, endpoints);
  }
  result.paths_lost = bad;

  // Real endpoints, polished and verified.
  const double length_scale = length.maxCoeff();
  for (int k = 0; k < count; ++k) {
    const auto index = static_cast<std::size_t>(k);
    const Vector8c& u = endpoints.point[index];
    if (endpoints.bad[index]) {
      continue;
    }
    if (u.imag().cwiseAbs().maxCoeff() > 1e-7) {  // the kReal of check_endpoints
      ++result.complex_roots;
      continue;
    }
    Eigen::Matrix3d R_BP;
    Eigen::Vector3d p_BoPo_B;
    pose_of_point(u.real(), system.scale, R_BP, p_BoPo_B);
    const Eigen::Matrix3d R_start = R_BP;
    const Eigen::Vector3d p_start = p_BoPo_B;
    const double residual = polish_real(geometry, length, R_BP, p_BoPo_B);
    // Verified: lengths within 1e-9 of the largest (a few thousand eps: the polished residual
    // is at round-off, ~1e-14 relative, and a complex root off the real axis by more than
    // the kReal 1e-7 cannot meet it), and the polish stayed near its endpoint (it did not
    // slide to another mode): 1e-5 relative, far below the spacing of distinct modes.
    if (!(residual <= 1e-9 * length_scale) || (R_BP - R_start).cwiseAbs().maxCoeff() > 1e-5 ||
        (p_BoPo_B - p_start).norm() > 1e-5 * length_scale) {
      ++result.complex_roots;
      continue;
    }
    bool known = false;
    for (int j = 0; j < result.count; ++j) {
      const AssemblyMode& other = result.modes[static_cast<std::size_t>(j)];
      const Eigen::Matrix3d R_other = rotation_BP(other.pose.euler);
      const Eigen::Vector3d p_other = platform_origin_B(geometry, other.pose);
      known = known || ((R_other - R_BP).cwiseAbs().maxCoeff() <= 1e-7 &&
                        (p_other - p_BoPo_B).norm() <= 1e-7 * length_scale);
    }
    if (known) {
      continue;  // both roots of a conjugate pair within kReal of the axis
    }
    AssemblyMode& mode = result.modes[static_cast<std::size_t>(result.count++)];
    mode.pose.euler = canonical_euler_angles(R_BP);
    mode.pose.offset = p_BoPo_B - Eigen::Vector3d(0.0, 0.0, geometry.hgt);
    const Matrix36d l_BiPi_B = ((rotation_BP(mode.pose.euler) * geometry.p_PoPi_P).colwise() +
                                platform_origin_B(geometry, mode.pose)) -
                               geometry.p_BoBi_B;
    mode.residual = (l_BiPi_B.colwise().norm().transpose() - length).cwiseAbs().maxCoeff();
    mode.cond_S = condition_number(rate_matrix(geometry, actuator_state(geometry, mode.pose)));
    mode.above_base = p_BoPo_B.z() > 0.0;
    const double angle = std::acos(std::clamp(0.5 * (R_BP.trace() - 1.0), -1.0, 1.0));
    mode.distance = mode.pose.offset.norm() + system.platform_radius * angle;
  }
  std::sort(result.modes.begin(), result.modes.begin() + result.count,
            [](const AssemblyMode& a, const AssemblyMode& b) { return a.distance < b.distance; });

  // The mode Newton-Raphson reaches from the original initial guess (the `tmbs pose` default).
  // A converged solve that matches no mode is a missed root.
  const ForwardKinematicsResult newton =
      solve_forward_kinematics(geometry, length, ForwardKinematicsOptions{});
  if (newton.status == Status::kOk || newton.status == Status::kBelowBase) {
    const Eigen::Matrix3d R_newton = rotation_BP(newton.pose.euler);
    const Eigen::Vector3d p_newton = platform_origin_B(geometry, newton.pose);
    bool matched = false;
    for (int j = 0; j < result.count; ++j) {
      AssemblyMode& mode = result.modes[static_cast<std::size_t>(j)];
      // 1e-6: the Newton-Raphson pose is converged to 1e-12 in w, the modes to round-off.
      if ((rotation_BP(mode.pose.euler) - R_newton).cwiseAbs().maxCoeff() <= 1e-6 &&
          (platform_origin_B(geometry, mode.pose) - p_newton).norm() <= 1e-6 * length_scale) {
        mode.nearest = newton.status == Status::kOk;
        matched = true;
      }
    }
    if (!matched) {
      ++result.paths_lost;
    }
  }
  if (result.paths_lost > 0) {
    result.status = AssemblyStatus::kIncomplete;
  }
  return result;
}

AssemblyModes solve_assemblies(const Geometry& geometry, const Vector6d& length) {
  thread_local std::unique_ptr<AssemblySolver> cached;
  const auto same = [&](const Geometry& other) {
    return other.p_BoBi_B == geometry.p_BoBi_B && other.p_PoPi_P == geometry.p_PoPi_P &&
           other.hgt == geometry.hgt;
  };
  if (!cached || !same(cached->geometry())) {
    cached = std::make_unique<AssemblySolver>(geometry);
  }
  return cached->solve(length);
}

}  // namespace tmbs
