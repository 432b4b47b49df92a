#include "tmbs/certification.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "interval.hpp"
#include "lu_inverse.hpp"
#include "tmbs/forward_kinematics.hpp"

namespace tmbs {
namespace {

using detail::Interval;
using detail::round_down;
using detail::round_up;

constexpr int kN = kActuatorCount;

/// F (Eq 52) and, when `with_jacobian`, T = dF/dw (Eq 53-76) enclosed over the box
/// center_w +- half_width_w, with the closed forms of the fast solver: dR/dEUx Pp = R (0, -pz,
/// py), dR/dEUy Pp = (cz qz, sz qz, -(sz qy + cz qx)), dR/dEUz Pp = (-qy, qx, 0), q = R Pp.
struct IntervalSystem {
  Interval F[kN];
  Interval T[kN][kN];  // T[i][j] = dF_i / dw_j
};

void evaluate(const Geometry& geometry, const Vector6d& length, const Vector6d& center_w,
              const Vector6d& half_width_w, bool with_jacobian, IntervalSystem& system) {
  Interval sx{};
  Interval cx{};
  Interval sy{};
  Interval cy{};
  Interval sz{};
  Interval cz{};
  detail::sin_cos(center_w(0), half_width_w(0), sx, cx);
  detail::sin_cos(center_w(1), half_width_w(1), sy, cy);
  detail::sin_cos(center_w(2), half_width_w(2), sz, cz);
  // R_BP = Rz Ry Rx (Eq 4), each entry enclosed over the box.
  const Interval r00 = cz * cy;
  const Interval r01 = sy * cz * sx - sz * cx;
  const Interval r02 = sz * sx + sy * cz * cx;
  const Interval r10 = cy * sz;
  const Interval r11 = cz * cx + sz * sy * sx;
  const Interval r12 = sz * sy * cx - cz * sx;
  const Interval r20 = -sy;
  const Interval r21 = cy * sx;
  const Interval r22 = cy * cx;
  Interval t[3];
  for (int k = 0; k < 3; ++k) {
    t[k] = {round_down(center_w(3 + k) - half_width_w(3 + k)),
            round_up(center_w(3 + k) + half_width_w(3 + k))};
  }
  for (int i = 0; i < kN; ++i) {
    const double px = geometry.p_PoPi_P(0, i);
    const double py = geometry.p_PoPi_P(1, i);
    const double pz = geometry.p_PoPi_P(2, i);
    const Interval qx = r00 * px + r01 * py + r02 * pz;
    const Interval qy = r10 * px + r11 * py + r12 * pz;
    const Interval qz = r20 * px + r21 * py + r22 * pz;
    const Interval lx = qx + t[0] - Interval::point(geometry.p_BoBi_B(0, i));  // Eq 46
    const Interval ly = qy + t[1] - Interval::point(geometry.p_BoBi_B(1, i));
    const Interval lz = qz + t[2] - Interval::point(geometry.p_BoBi_B(2, i));
    system.F[i] = square(lx) + square(ly) + square(lz) - square(Interval::point(length(i)));
    if (!with_jacobian) {
      continue;
    }
    const Interval ax = r02 * py - r01 * pz;
    const Interval ay = r12 * py - r11 * pz;
    const Interval az = r22 * py - r21 * pz;
    system.T[i][0] = 2.0 * (lx * ax + ly * ay + lz * az);
    system.T[i][1] = 2.0 * (lx * (cz * qz) + ly * (sz * qz) - lz * (sz * qy + cz * qx));
    system.T[i][2] = 2.0 * (ly * qx - lx * qy);
    system.T[i][3] = 2.0 * lx;
    system.T[i][4] = 2.0 * ly;
    system.T[i][5] = 2.0 * lz;
  }
}

/// The platform's joint radius max |p_PoPi_P| [in], the scale of the angles in the box.
double joint_radius(const Geometry& geometry) {
  const double radius = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  return radius > 0.0 && std::isfinite(radius) ? radius : 1.0;
}

bool finite_positive(const Vector6d& length) {
  return length.allFinite() && (length.array() > 0.0).all();
}

/// Y, the floating-point inverse of T(c); false when T(c) is not invertible in floating point.
bool approximate_inverse(const Geometry& geometry, const Vector6d& center_w, Matrix6d& Y) {
  const Matrix6d T = residual_jacobian(geometry, center_w);
  const Eigen::PartialPivLU<Matrix6d> lu(T);
  Y = detail::inverse_from_lu(lu);
  // The test of the solvers, lu.rcond() >= kMinResidualJacobianRcond, decided by the exact
  // reciprocal condition from Y where that clears twice the threshold (the LU estimate is
  // never below the exact value; the factor covers the round-off of both), else by the
  // estimate. Any finite Y keeps Krawczyk's proof valid.
  const double exact =
      1.0 / (T.cwiseAbs().colwise().sum().maxCoeff() * Y.cwiseAbs().colwise().sum().maxCoeff());
  if (!(exact >= 2.0 * kMinResidualJacobianRcond) && !(lu.rcond() >= kMinResidualJacobianRcond)) {
    return false;
  }
  return Y.allFinite();
}

bool krawczyk_with_inverse(const Geometry& geometry, const Vector6d& length,
                           const Vector6d& center_w, const Vector6d& half_width_w,
                           const Matrix6d& Y) {
  IntervalSystem at_center;
  evaluate(geometry, length, center_w, Vector6d::Zero(), false, at_center);
  IntervalSystem over_box;
  evaluate(geometry, length, center_w, half_width_w, true, over_box);
  for (int i = 0; i < kN; ++i) {
    // (Y F(c))_i and the magnitude bound of row i of (I - Y T(X)) (X - c), X - c = +-h.
    Interval newton{0.0, 0.0};
    for (int k = 0; k < kN; ++k) {
      newton = newton + Y(i, k) * at_center.F[k];
    }
    double spread = 0.0;
    for (int j = 0; j < kN; ++j) {
      Interval m = Interval::point(i == j ? 1.0 : 0.0);
      for (int k = 0; k < kN; ++k) {
        m = m - Y(i, k) * over_box.T[k][j];
      }
      spread = round_up(spread + round_up(m.magnitude() * half_width_w(j)));
    }
    const Interval c = Interval::point(center_w(i));
    const Interval k_i = c - newton + Interval{-spread, spread};
    // K_i inside the open interval (c - h, c + h): the bounds are rounded toward the center.
    const double box_lo = round_up(center_w(i) - half_width_w(i));
    const double box_hi = round_down(center_w(i) + half_width_w(i));
    if (!(std::isfinite(k_i.lo) && std::isfinite(k_i.hi) && k_i.lo > box_lo && k_i.hi < box_hi)) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool krawczyk_contracts(const Geometry& geometry, const Vector6d& length, const Vector6d& center_w,
                        const Vector6d& half_width_w) {
  if (!finite_positive(length) || !center_w.allFinite() || !half_width_w.allFinite() ||
      !(half_width_w.array() > 0.0).all()) {
    return false;
  }
  Matrix6d Y;
  return approximate_inverse(geometry, center_w, Y) &&
         krawczyk_with_inverse(geometry, length, center_w, half_width_w, Y);
}

Certificate certify_solution(const Geometry& geometry, const Vector6d& length, const Vector6d& w) {
  Certificate certificate;
  certificate.center_w = w;
  Matrix6d Y;
  if (!finite_positive(length) || !w.allFinite() || !approximate_inverse(geometry, w, Y)) {
    return certificate;
  }
  const double scale = joint_radius(geometry);  // [in/rad]
  const auto scaled_norm = [scale](const Vector6d& v) {
    return std::max(v.head<3>().cwiseAbs().maxCoeff() * scale, v.tail<3>().cwiseAbs().maxCoeff());
  };
  const Vector6d step = Y * length_residuals(geometry, w, length);
  // The smallest box: a few Newton steps, and above the round-off of F (eps |L|^2 ~ 1e-11
  // in^2 over |T| ~ 1e2 in, relative to the size of w).
  double radius = std::max(4.0 * scaled_norm(step), 1e-12 * (1.0 + scaled_norm(w)));
  constexpr double kMaxRadius = 1.0;  // [in]; far beyond any converged solution's error
  for (; radius <= kMaxRadius; radius *= 100.0) {
    Vector6d half_width;
    half_width << Eigen::Vector3d::Constant(radius / scale), Eigen::Vector3d::Constant(radius);
    if (krawczyk_with_inverse(geometry, length, w, half_width, Y)) {
      certificate.certified = true;
      certificate.radius = radius;
      certificate.half_width_w = half_width;
      return certificate;
    }
  }
  return certificate;
}

Certificate certify_pose(const Geometry& geometry, const Vector6d& length, const Pose& pose) {
  return certify_solution(geometry, length, unknowns_from_pose(geometry, pose));
}

}  // namespace tmbs
