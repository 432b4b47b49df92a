// The real endpoints of the assembly homotopy as poses: the point of P^7 to (R_BP, p_BoPo_B),
// and its polish by Newton-Raphson on the leg equations (assembly_homotopy.hpp).

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "assembly/assembly_homotopy.hpp"

namespace tmbs::detail {
namespace {

/// The quaternion product a b, (w, x, y, z).
Eigen::Vector4d quaternion_product(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  Eigen::Vector4d c;
  c(0) = a(0) * b(0) - a.tail<3>().dot(b.tail<3>());
  c.tail<3>() = a(0) * b.tail<3>() + b(0) * a.tail<3>() + a.tail<3>().cross(b.tail<3>());
  return c;
}

}  // namespace

void pose_of_point(const Vector8d& z, double scale, Eigen::Matrix3d& R_BP,
                   Eigen::Vector3d& p_BoPo_B) {
  const Eigen::Vector4d e = z.head<4>();
  const Eigen::Vector4d g = z.tail<4>();
  const double E = e.squaredNorm();
  const Eigen::Vector4d e_conjugate(e(0), -e(1), -e(2), -e(3));
  p_BoPo_B = (2.0 / E) * quaternion_product(g, e_conjugate).tail<3>() * scale;
  R_BP = Eigen::Quaterniond(e(0), e(1), e(2), e(3)).normalized().toRotationMatrix();
}

double polish_real(const Geometry& geometry, const Vector6d& length, Eigen::Matrix3d& R_BP,
                   Eigen::Vector3d& p_BoPo_B) {
  const double scale = std::max(length.maxCoeff(), 1.0);
  double previous = std::numeric_limits<double>::infinity();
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
    const double offset = delta.tail<3>().norm();
    if (angle <= 1e-15 && offset <= 1e-15 * scale) {
      break;
    }
    // Or when the updates stop contracting at round-off (1e-12 relative, a thousand times
    // the 1e-15 above, far below any update of a converging iteration that is not yet at
    // round-off, whose quadratic convergence shrinks it at least by 2 per step): the
    // iterate then wanders at round-off and further updates would not improve it.
    const double size = angle + offset / scale;
    if (size <= 1e-12 && size > 0.5 * previous) {
      break;
    }
    previous = size;
  }
  const Eigen::Quaterniond q(R_BP);  // re-orthonormalise after the updates
  R_BP = q.normalized().toRotationMatrix();
  const Matrix36d l_BiPi_B = ((R_BP * geometry.p_PoPi_P).colwise() + p_BoPo_B) - geometry.p_BoBi_B;
  const double residual = (l_BiPi_B.colwise().norm().transpose() - length).cwiseAbs().maxCoeff();
  return std::isfinite(residual) ? residual : std::numeric_limits<double>::infinity();
}

}  // namespace tmbs::detail
