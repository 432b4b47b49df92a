// The start system of a geometry's assembly modes (once per geometry, in AssemblySolver's
// constructor): the chart and the quadrics of Study's parameters, random complex start
// parameters, and their generic roots: stored (the report's TMBS), carried along the path of
// geometries from the generic complex geometry's stored roots (assembly_geometry_path.cpp), or
// by a total-degree homotopy and monodromy loops; and the generic complex geometry's system.

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "assembly/assembly_homotopy.hpp"

namespace tmbs::detail {
namespace {

/// Left multiplication by the pure quaternion (0, p): Lq(p) q = p q.
template <typename Scalar>
Eigen::Matrix<Scalar, 4, 4> left_multiplication(const Eigen::Matrix<Scalar, 3, 1>& p) {
  Eigen::Matrix<Scalar, 4, 4> L;
  L << 0, -p(0), -p(1), -p(2),  //
      p(0), 0, -p(2), p(1),     //
      p(1), p(2), 0, -p(0),     //
      p(2), -p(1), p(0), 0;
  return L;
}

/// Right multiplication by the pure quaternion (0, q): Rq(q) p = p q.
template <typename Scalar>
Eigen::Matrix<Scalar, 4, 4> right_multiplication(const Eigen::Matrix<Scalar, 3, 1>& q) {
  Eigen::Matrix<Scalar, 4, 4> R;
  R << 0, -q(0), -q(1), -q(2),  //
      q(0), 0, q(2), -q(1),     //
      q(1), -q(2), 0, q(0),     //
      q(2), q(1), -q(0), 0;
  return R;
}

/// Whether a root at the start parameters is finite and nonsingular (not on e = 0), polished.
bool regular_root(const StartSystem& system, Vector7c& y) {
  return polish(system, system.lambda0, y) && regular_point(system, y);
}

/// Pairs each root with its mirror when the geometry is planar (StartSystem::mirror).
void pair_mirror_roots(StartSystem& system) {
  system.symmetric = false;
  // Planar: every joint's z within 1e-12 of the system's unit. A joint that far off its plane
  // moves a root by ~1e-12 times its condition (below 1e4 for the roots kept), far below the
  // 1e-7 at which endpoints are told real or complex; the real modes are then polished and
  // verified in the true geometry all the same.
  const double planar = 1e-12 * system.scale;
  if (system.geometry.p_BoBi_B.row(2).cwiseAbs().maxCoeff() > planar ||
      system.geometry.p_PoPi_P.row(2).cwiseAbs().maxCoeff() > planar) {
    return;
  }
  std::array<Vector8c, kMaxAssemblyModes> point;
  for (int k = 0; k < system.count; ++k) {
    point[static_cast<std::size_t>(k)] =
        normalized_point(system, system.roots[static_cast<std::size_t>(k)]);
  }
  // Partners within 1e-7 (the roots are accurate to ~1e-13, distinct ones lie O(1) apart);
  // the pairing must be an involution, else every root is tracked.
  for (int k = 0; k < system.count; ++k) {
    const Vector8c image = mirror_point(point[static_cast<std::size_t>(k)]);
    int partner = -1;
    for (int j = 0; j < system.count; ++j) {
      if ((image - point[static_cast<std::size_t>(j)]).norm() <= 1e-7) {
        partner = partner < 0 ? j : -2;  // -2: ambiguous
      }
    }
    if (partner < 0) {
      return;
    }
    system.mirror[static_cast<std::size_t>(k)] = partner;
  }
  for (int k = 0; k < system.count; ++k) {
    if (system.mirror[static_cast<std::size_t>(system.mirror[static_cast<std::size_t>(k)])] != k) {
      return;
    }
  }
  system.symmetric = true;
}

/// The chart and the start parameters: the legs' quadrics A[i] with the Study quadric and the
/// normalisation in P^7, their restriction to a random affine chart (N, z_p), and the random
/// start and detour parameters lambda0 and detour.
void set_up_chart(StartSystem& system, Random& random, const std::array<Matrix8c, 6>& A) {
  for (int k = 0; k < 8; ++k) {
    system.z_p(k) = random.complex();
    for (int j = 0; j < 7; ++j) {
      system.N(k, j) = random.complex();
    }
  }
  std::array<Matrix8c, 8> Q;
  for (int i = 0; i < 6; ++i) {
    Q[static_cast<std::size_t>(i)] = A[static_cast<std::size_t>(i)];
  }
  Matrix8d study = Matrix8d::Zero();  // e . g = z^T [0 I/2; I/2 0] z
  study.topRightCorner<4, 4>() = 0.5 * Eigen::Matrix4d::Identity();
  study.bottomLeftCorner<4, 4>() = 0.5 * Eigen::Matrix4d::Identity();
  Matrix8d D = Matrix8d::Zero();  // e . e
  D.topLeftCorner<4, 4>() = Eigen::Matrix4d::Identity();
  Q[6] = study.cast<Complex>();
  Q[7] = D.cast<Complex>();
  system.quadrics = chart_quadrics(system.z_p, system.N, Q);
  for (int i = 0; i < 6; ++i) {
    system.lambda0(i) = random.complex();
    system.detour(i) = random.complex();
  }
}

/// The scale, the legs' quadrics of the (real) geometry, the chart and the start parameters.
void set_up_start_parameters(StartSystem& system, Random& random) {
  const Geometry& geometry = system.geometry;
  system.scale = std::max({geometry.p_BoBi_B.cwiseAbs().maxCoeff(),
                           geometry.p_PoPi_P.cwiseAbs().maxCoeff(), geometry.hgt});
  system.platform_radius = geometry.p_PoPi_P.colwise().norm().mean();
  std::array<Matrix8c, 6> A;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d x = geometry.p_PoPi_P.col(i) / system.scale;
    const Eigen::Vector3d X = geometry.p_BoBi_B.col(i) / system.scale;
    Eigen::Matrix<double, 4, 8> M;
    M.leftCols<4>() = right_multiplication(x) - left_multiplication(X);
    M.rightCols<4>() = 2.0 * Eigen::Matrix4d::Identity();
    const Matrix8d A_i = M.transpose() * M;
    A[static_cast<std::size_t>(i)] = A_i.cast<Complex>();
  }
  set_up_chart(system, random, A);
}

/// The roots of the start parameters by a total-degree homotopy from the 2^7 roots of
/// y_k^2 = 1; false when there are more than a system of this form can have.
bool total_degree_roots(StartSystem& system, Random& random) {
  // Total degree: H = gamma (1 - t) G + t F with G_k = y_k^2 - 1, 2^7 start roots +-1.
  const Complex gamma = random.unit();
  const auto total_degree = [&](const Vector7c& at, double t, Vector7c& H, Jacobian7& H_y,
                                Vector7c& H_t) {
    Complex ee;
    Vector7c F;
    evaluate(system, system.lambda0, at, F, H_y, ee);
    const Vector7c G = (at.array().square() - 1.0).matrix();
    H = gamma * (1.0 - t) * G + t * F;
    for (int i = 0; i < 7; ++i) {
      for (int c = 0; c < 7; ++c) {
        H_y.re[i][c] *= t;
        H_y.im[i][c] *= t;
      }
      const Complex diagonal =
          Complex(H_y.re[i][i], H_y.im[i][i]) + gamma * (1.0 - t) * 2.0 * at(i);
      H_y.re[i][i] = diagonal.real();
      H_y.im[i][i] = diagonal.imag();
    }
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
      return false;  // more than 40 finite roots: not a system of this form
    }
    system.roots[static_cast<std::size_t>(system.count++)] = y;
  }

  return true;
}

/// The roots the total-degree run missed, by monodromy loops; false when there are more than a
/// system of this form can have.
bool monodromy_roots(StartSystem& system, Random& random) {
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
        return false;
      }
      system.roots[static_cast<std::size_t>(system.count++)] = y;
      added = true;
    }
    quiet_loops = added ? 0 : quiet_loops + 1;
  }
  return true;
}

}  // namespace

bool contains(const std::array<Vector7c, kMaxAssemblyModes>& roots, int count, const Vector7c& y) {
  for (int k = 0; k < count; ++k) {
    if ((roots[static_cast<std::size_t>(k)] - y).norm() <= 1e-7 * (1.0 + y.norm())) {
      return true;
    }
  }
  return false;
}

bool regular_point(const StartSystem& system, const Vector7c& y) {
  const Vector8c z = system.z_p + system.N * y;
  Vector7c F;
  Jacobian7 J;
  Complex ee;
  evaluate(system, system.lambda0, y, F, J, ee);
  const double rcond = Eigen::PartialPivLU<Matrix7c>(J.matrix()).rcond();
  // rcond 1e-9: far above the ~1e-16 of the singular endpoints on e = 0, far below the
  // ~1e-3 of generic roots; |e| / |z| 1e-5 separates e = 0 from poses the same way.
  return y.allFinite() && rcond > 1e-9 && z.head<4>().norm() > 1e-5 * z.norm() &&
         F.norm() <= 1e-10 * (1.0 + y.squaredNorm());
}

ChartQuadrics chart_quadrics(const Vector8c& z_p, const Matrix87c& N,
                             const std::array<Matrix8c, 8>& Q) {
  ChartQuadrics quadrics;
  for (int i = 0; i < 8; ++i) {
    const Matrix8c& Qc = Q[static_cast<std::size_t>(i)];
    const Matrix7c P = N.transpose() * Qc * N;
    const Vector7c q = N.transpose() * Qc * z_p;
    quadrics.r(i) = (z_p.transpose() * Qc * z_p)(0, 0);
    for (int c = 0; c < 7; ++c) {
      for (int j = 0; j < 7; ++j) {
        const auto index = static_cast<std::size_t>(64 * j + 8 * i + c);
        quadrics.P_re[index] = P(c, j).real();
        quadrics.P_im[index] = P(c, j).imag();
      }
      quadrics.q_re[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] = q(c).real();
      quadrics.q_im[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] = q(c).imag();
    }
  }
  return quadrics;
}

Matrix48c leg_matrix(const Vector3c& x_P, const Vector3c& X_B) {
  Matrix48c M;
  M.leftCols<4>() = right_multiplication(x_P) - left_multiplication(X_B);
  M.rightCols<4>() = 2.0 * Eigen::Matrix4cd::Identity();
  return M;
}

GenericJoints generic_joints(std::uint64_t seed) {
  Random random(~seed);
  GenericJoints joints;
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k) {
      joints.X_B(k, i) = random.complex();
      joints.x_P(k, i) = random.complex();
    }
  }
  return joints;
}

void build_generic_system(StartSystem& system, std::uint64_t seed, StartRoots roots) {
  system.geometry.p_BoBi_B.setZero();
  system.geometry.p_PoPi_P.setZero();
  system.geometry.hgt = 1.0;
  system.geometry.dneutral = 1.0;
  system.scale = 1.0;
  const GenericJoints joints = generic_joints(seed);
  std::array<Matrix8c, 6> A;
  for (int i = 0; i < 6; ++i) {
    const Matrix48c M = leg_matrix(joints.x_P.col(i), joints.X_B.col(i));
    A[static_cast<std::size_t>(i)] = M.transpose() * M;
  }
  Random random(seed);
  set_up_chart(system, random, A);
  system.count = 0;
  const bool found = roots != StartRoots::kComputed
                         ? stored_generic_roots(system, seed)
                         : total_degree_roots(system, random) && monodromy_roots(system, random);
  system.ready = found && system.count > 0;
}

/// The start system: chart, start parameters, and the roots: stored, along the geometry path,
/// or by a total-degree homotopy and monodromy loops.
void build_start_system(StartSystem& system, std::uint64_t seed, StartRoots roots) {
  Random random(seed);
  set_up_start_parameters(system, random);
  const bool stored =
      (roots == StartRoots::kStoredWhereKnown && stored_start_roots(system, seed)) ||
      (roots != StartRoots::kComputed && geometry_path_roots(system, seed));
  if (!stored && (!total_degree_roots(system, random) || !monodromy_roots(system, random))) {
    return;
  }
  pair_mirror_roots(system);
  system.ready = system.count > 0;
}

}  // namespace tmbs::detail
