// The path tracking of the assembly modes' homotopies: a segment of parameters, the polishing
// of a root, its point of P^7.

#include <Eigen/LU>

#include "assembly_homotopy.hpp"

namespace tmbs::detail {

/// Tracks y along the straight segment of parameters from `from` to `to`.
PathOutcome track_parameters(const StartSystem& system, const Vector6c& from, const Vector6c& to,
                             Vector7c& y, const TrackSettings& settings) {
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
bool polish(const StartSystem& system, const Vector6c& lambda, Vector7c& y) {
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
Vector8c normalized_point(const StartSystem& system, const Vector7c& y) {
  const Vector8c z = system.z_p + system.N * y;
  Eigen::Index largest = 0;
  z.cwiseAbs().maxCoeff(&largest);
  return z / z(largest);
}

/// The mirror of a normalized point of P^7 across the base plane, normalized.
Vector8c mirror_point(const Vector8c& u) {
  Vector8c v = u;
  for (const int k : {1, 2, 4, 7}) {
    v(k) = -v(k);
  }
  Eigen::Index largest = 0;
  v.cwiseAbs().maxCoeff(&largest);
  return v / v(largest);
}

}  // namespace tmbs::detail
