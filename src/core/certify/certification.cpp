#include "tmbs/certify/certification.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "certify/certification_internal.hpp"
#include "certify/interval.hpp"
#include "certify/interval_lanes.hpp"
#include "fast/lu_inverse.hpp"
#include "fast/sin_cos_kernel.hpp"
#include "fast/vector_clones.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"

namespace tmbs {
namespace detail {

void newton_enclosure(const Matrix6d& Y, const Matrix6d& abs_Y, double underflow,
                      const Vector6d& f_mid, const Vector6d& f_rad,
                      Interval (&newton)[kActuatorCount]) {
  // Y F(c) within n +- rho: the computed n = Y f_mid is within gamma_6 |Y| |f_mid| of the
  // exact product (Higham Eq 3.13), so rho = |Y| (f_rad + gamma_6 |f_mid|), a non-negative
  // sum at most 8 operations deep, bounded as in row_bounds.
  constexpr double kGamma6 = 7.0 * 0x1p-53;  // > 6u / (1 - 6u)
  const Vector6d n = Y * f_mid;
  const Vector6d rho = abs_Y * (f_rad + kGamma6 * f_mid.cwiseAbs());
  for (int i = 0; i < kActuatorCount; ++i) {
    const double spread = round_up(rho(i) * (1.0 + 64.0 * 0x1p-53) + underflow);
    newton[i] = {round_down(n(i) - spread), round_up(n(i) + spread)};
  }
}

}  // namespace detail

namespace {

using detail::Interval;
using detail::round_down;
using detail::round_up;

constexpr int kN = kActuatorCount;
constexpr double kUnitRoundoff = 0x1p-53;  // u, rounding to nearest

/// Enclosures of sin m and cos m. For |m| <= kSinCosReducedLimit from the batch kernel
/// (sin_cos_kernel.hpp): its reduction is exact to |k| 8.5e-32 <= 5.5e-27 and its fdlibm
/// polynomials are within 1 ulp; each bound is moved by 2^-50 |value| (4 ulp) + 2^-80
/// (> 5.5e-27), of which rounding the move to nearest keeps at least 3.5 ulp + 2^-80.
/// Otherwise the C library's sin and cos, moved outward by two ulp (interval.hpp).
void center_sin_cos(double m, Interval& sin_m, Interval& cos_m) {
  if (!(std::abs(m) <= detail::kSinCosReducedLimit)) {
    detail::sin_cos(m, 0.0, sin_m, cos_m);
    return;
  }
  double s = 0.0;
  double c = 0.0;
  detail::sin_cos_reduced(m, s, c);
  const auto widen = [](double x) {
    const double move = std::abs(x) * 0x1p-50 + 0x1p-80;
    return Interval{std::max(x - move, -1.0), std::min(x + move, 1.0)};
  };
  sin_m = widen(s);
  cos_m = widen(c);
}

/// R_BP = Rz Ry Rx (Eq 4), each entry enclosed from enclosures of the angles' sines and cosines.
struct IntervalRotation {
  Interval r[3][3];
};

IntervalRotation rotation(const Interval (&s)[3], const Interval (&c)[3]) {
  const Interval &sx = s[0], &sy = s[1], &sz = s[2];
  const Interval &cx = c[0], &cy = c[1], &cz = c[2];
  return {{{cz * cy, sy * cz * sx - sz * cx, sz * sx + sy * cz * cx},
           {cy * sz, cz * cx + sz * sy * sx, sz * sy * cx - cz * sx},
           {-sy, cy * sx, cy * cx}}};
}

using detail::joint_row;

/// start + |l_i(c)|^2 enclosed (Eq 46) for the six legs in lanes, the three squares added to
/// `start` one by one (F(c) = -L_i^2 + |l_i(c)|^2 for Krawczyk's test at c, |l_i(c)|^2 alone
/// for the shared certificate); each lane the bits of the scalar intervals, leg by leg.
[[gnu::always_inline]] inline detail::IntervalLanes add_leg_squares(const Geometry& geometry,
                                                                    const Vector6d& center_w,
                                                                    const IntervalRotation& rot,
                                                                    detail::IntervalLanes start) {
  using detail::IntervalLanes;
  for (int a = 0; a < 3; ++a) {
    const IntervalLanes q = joint_row(geometry.p_PoPi_P, 0) * IntervalLanes::all(rot.r[a][0]) +
                            joint_row(geometry.p_PoPi_P, 1) * IntervalLanes::all(rot.r[a][1]) +
                            joint_row(geometry.p_PoPi_P, 2) * IntervalLanes::all(rot.r[a][2]);
    const IntervalLanes l = q + IntervalLanes::all(Interval::point(center_w(3 + a))) -
                            IntervalLanes::points(joint_row(geometry.p_BoBi_B, a));  // Eq 46
    start = start + detail::square(l);
  }
  return start;
}

/// The terms of the box's center, computed once for every box tried.
struct CenterTerms {
  Interval sin_w[3];  // sin and cos of the center's angles
  Interval cos_w[3];
  Interval newton[kN];  // Y F(c)
};

/// F (Eq 52) at the center enclosed, then Y F(c) (the Newton step of Krawczyk's operator).
/// The center's sines and cosines, without the Newton step.
CenterTerms center_angles(const Vector6d& center_w) {
  CenterTerms center;
  for (int k = 0; k < 3; ++k) {
    center_sin_cos(center_w(k), center.sin_w[k], center.cos_w[k]);
  }
  return center;
}

TMBS_VECTOR_CLONES
CenterTerms center_terms(const Geometry& geometry, const Vector6d& length, const Vector6d& center_w,
                         const Matrix6d& Y) {
  CenterTerms center = center_angles(center_w);
  const IntervalRotation rot = rotation(center.sin_w, center.cos_w);
  const detail::IntervalLaneValues lanes = {length(0), length(1), length(2), length(3),
                                            length(4), length(5), length(0), length(1)};
  const detail::IntervalLanes F = add_leg_squares(
      geometry, center_w, rot, -detail::square(detail::IntervalLanes::points(lanes)));
  const detail::IntervalLaneValues mid = 0.5 * (F.lo + F.hi);
  const detail::IntervalLaneValues rad =
      detail::lanes_max(detail::lanes_round_up(F.hi - mid), detail::lanes_round_up(mid - F.lo));
  Vector6d f_mid;  // F(c) within f_mid +- f_rad
  Vector6d f_rad;
  for (int i = 0; i < kN; ++i) {
    f_mid(i) = mid[i];
    f_rad(i) = rad[i];
  }
  const Matrix6d abs_Y = Y.cwiseAbs();
  detail::newton_enclosure(Y, abs_Y, 0x1p-1000 * (1.0 + abs_Y.maxCoeff()), f_mid, f_rad,
                           center.newton);
  return center;
}

/// T = dF/dw (Eq 53-76) enclosed over the box center_w +- half_width_w in midpoint-radius form,
/// T(X) within mid +- rad, with the closed forms of the fast solver: dR/dEUx Pp = R (0, -pz, py),
/// dR/dEUy Pp = (cz qz, sz qz, -(sz qy + cz qx)), dR/dEUz Pp = (-qy, qx, 0), q = R Pp. The six
/// legs in the lanes of one vector (interval_lanes.hpp: each lane the bits of the scalar
/// intervals, leg by leg). False when an enclosure is not finite.
TMBS_VECTOR_CLONES
bool jacobian_over_box(const Geometry& geometry, const Vector6d& center_w,
                       const Vector6d& half_width_w, const CenterTerms& center, Matrix6d& mid,
                       Matrix6d& rad) {
  using detail::IntervalLanes;
  Interval s[3];
  Interval c[3];
  for (int k = 0; k < 3; ++k) {
    detail::sin_cos_about(center.sin_w[k], center.cos_w[k], half_width_w(k), s[k], c[k]);
  }
  const IntervalRotation rot = rotation(s, c);
  IntervalLanes r[3][3];
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      r[a][b] = IntervalLanes::all(rot.r[a][b]);
    }
  }
  IntervalLanes t[3];
  for (int k = 0; k < 3; ++k) {
    t[k] = IntervalLanes::all({round_down(center_w(3 + k) - half_width_w(3 + k)),
                               round_up(center_w(3 + k) + half_width_w(3 + k))});
  }
  const auto px = joint_row(geometry.p_PoPi_P, 0);
  const auto py = joint_row(geometry.p_PoPi_P, 1);
  const auto pz = joint_row(geometry.p_PoPi_P, 2);
  const IntervalLanes qx = px * r[0][0] + py * r[0][1] + pz * r[0][2];
  const IntervalLanes qy = px * r[1][0] + py * r[1][1] + pz * r[1][2];
  const IntervalLanes qz = px * r[2][0] + py * r[2][1] + pz * r[2][2];
  const IntervalLanes lx = qx + t[0] - IntervalLanes::points(joint_row(geometry.p_BoBi_B, 0));
  const IntervalLanes ly = qy + t[1] - IntervalLanes::points(joint_row(geometry.p_BoBi_B, 1));
  const IntervalLanes lz = qz + t[2] - IntervalLanes::points(joint_row(geometry.p_BoBi_B, 2));
  const IntervalLanes ax = py * r[0][2] - pz * r[0][1];
  const IntervalLanes ay = py * r[1][2] - pz * r[1][1];
  const IntervalLanes az = py * r[2][2] - pz * r[2][1];
  const IntervalLanes cz = IntervalLanes::all(c[2]);
  const IntervalLanes sz = IntervalLanes::all(s[2]);
  const IntervalLanes T[kN] = {// column j of T: dF_i / dw_j in lane i
                               2.0 * (lx * ax + ly * ay + lz * az),
                               2.0 * (lx * (cz * qz) + ly * (sz * qz) - lz * (sz * qy + cz * qx)),
                               2.0 * (ly * qx - lx * qy),
                               2.0 * lx,
                               2.0 * ly,
                               2.0 * lz};
  for (int j = 0; j < kN; ++j) {
    // hi - m and m - lo are rounded to nearest; round_up moves each by at least one ulp.
    const detail::IntervalLaneValues m = 0.5 * (T[j].lo + T[j].hi);
    const detail::IntervalLaneValues radius =
        detail::lanes_max(detail::lanes_round_up(T[j].hi - m), detail::lanes_round_up(m - T[j].lo));
    for (int i = 0; i < kN; ++i) {
      mid(i, j) = m[i];
      rad(i, j) = radius[i];
    }
  }
  return mid.allFinite() && rad.allFinite();
}

/// The platform's joint radius max |p_PoPi_P| [in], the scale of the angles in the box.
double joint_radius(const Geometry& geometry) {
  const double radius = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  return radius > 0.0 && std::isfinite(radius) ? radius : 1.0;
}

/// Y, the floating-point inverse of T(c) from T and its LU factors; false when T(c) is not
/// invertible in floating point.
bool inverse_from_factors(const Matrix6d& T, const Eigen::PartialPivLU<Matrix6d>& lu, Matrix6d& Y) {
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

/// The same, T(c) factored here.
bool approximate_inverse(const Geometry& geometry, const Vector6d& center_w, Matrix6d& Y) {
  const Matrix6d T = residual_jacobian(geometry, center_w);
  const Eigen::PartialPivLU<Matrix6d> lu(T);
  return inverse_from_factors(T, lu, Y);
}

/// Upper bounds of the rows of (I - Y T(X)) (X - c) with the product Y T(X) in midpoint-radius form
/// (Rump 1999): with T(X) within mid +- rad, every x in X has |I - Y T(x)| <= |I - Y mid| + |Y|
/// rad. G = I - Y mid is computed in floating point (to nearest, in any order of the sums, with or
/// without fused multiply-adds): Higham, Accuracy and Stability of Numerical Algorithms (2002),
/// Eq 3.13, gives |G - (I - Y mid)| <= gamma_7 (I + |Y| |mid|), gamma_7 = 7u / (1 - 7u) < 8u. So
/// row i of (I - Y T(X)) (X - c), X - c = +-h, is at most s_i = (|G| h + gamma_7 h + |Y| v)_i with
/// v = (gamma_7 |mid| + rad) h. Every term of s is a product or sum of non-negative numbers, at
/// most 17 operations deep, each rounding to no less than (1 - u) times its exact value
/// (Higham Eq 2.4) or, on underflow, no less than 2^-1075 below it; so s is at most the
/// computed value times (1 + 64u) (since (1 - u)^17 (1 + 64 u) > 1) plus
/// 2^-1000 (1 + max |Y|), far above the underflow losses (< 100 (1 + max |Y|) 2^-1075).
bool row_bounds(const Geometry& geometry, const Vector6d& center_w, const Vector6d& half_width_w,
                const Matrix6d& Y, const CenterTerms& center, Vector6d& bound) {
  Matrix6d mid;
  Matrix6d rad;
  if (!jacobian_over_box(geometry, center_w, half_width_w, center, mid, rad)) {
    return false;
  }
  constexpr double kGamma7 = 8.0 * kUnitRoundoff;
  const Matrix6d abs_Y = Y.cwiseAbs();
  Matrix6d G = Matrix6d::Identity();
  G.noalias() -= Y * mid;
  const Vector6d v = (kGamma7 * mid.cwiseAbs() + rad) * half_width_w;
  const Vector6d sum = G.cwiseAbs() * half_width_w + kGamma7 * half_width_w + abs_Y * v;
  const double underflow = 0x1p-1000 * (1.0 + abs_Y.maxCoeff());
  for (int i = 0; i < kN; ++i) {
    bound(i) = round_up(sum(i) * (1.0 + 64.0 * kUnitRoundoff) + underflow);
  }
  return bound.allFinite();
}

/// Krawczyk's test: K(X) = c - Y F(c) + (I - Y T(X)) (X - c) strictly inside X; K(X) within
/// [k_lo, k_hi] (outward rounding) when it is.
bool krawczyk_with_inverse(const Geometry& geometry, const Vector6d& center_w,
                           const Vector6d& half_width_w, const Matrix6d& Y,
                           const CenterTerms& center, Vector6d& k_lo, Vector6d& k_hi) {
  Vector6d bound;
  if (!row_bounds(geometry, center_w, half_width_w, Y, center, bound)) {
    return false;
  }
  for (int i = 0; i < kN; ++i) {
    const double spread = bound(i);
    const Interval c = Interval::point(center_w(i));
    const Interval k_i = c - center.newton[i] + Interval{-spread, spread};
    // K_i inside the open interval (c - h, c + h): the bounds are rounded toward the center.
    const double box_lo = round_up(center_w(i) - half_width_w(i));
    const double box_hi = round_down(center_w(i) + half_width_w(i));
    if (!(std::isfinite(k_i.lo) && std::isfinite(k_i.hi) && k_i.lo > box_lo && k_i.hi < box_hi)) {
      return false;
    }
    k_lo(i) = k_i.lo;
    k_hi(i) = k_i.hi;
  }
  return true;
}

}  // namespace

namespace detail {

bool krawczyk_row_bounds(const Geometry& geometry, const Vector6d& center_w,
                         const Vector6d& half_width_w, Matrix6d& Y, Vector6d& bound) {
  return center_w.allFinite() && half_width_w.allFinite() && (half_width_w.array() >= 0.0).all() &&
         approximate_inverse(geometry, center_w, Y) &&
         row_bounds(geometry, center_w, half_width_w, Y, center_angles(center_w), bound);
}

double certificate_scale(const Geometry& geometry) { return joint_radius(geometry); }

bool krawczyk_inverse(const Geometry& geometry, const Vector6d& center_w, Matrix6d& Y) {
  return center_w.allFinite() && approximate_inverse(geometry, center_w, Y);
}

bool krawczyk_spread(const Geometry& geometry, const Vector6d& center_w,
                     const Vector6d& half_width_w, const Matrix6d& Y, Vector6d& bound) {
  return center_w.allFinite() && half_width_w.allFinite() && (half_width_w.array() >= 0.0).all() &&
         row_bounds(geometry, center_w, half_width_w, Y, center_angles(center_w), bound);
}

TMBS_VECTOR_CLONES
bool center_squares(const Geometry& geometry, const Vector6d& center_w,
                    Interval (&squares)[kActuatorCount]) {
  if (!center_w.allFinite()) {
    return false;
  }
  const CenterTerms center = center_angles(center_w);
  const IntervalRotation rot = rotation(center.sin_w, center.cos_w);
  const detail::IntervalLanes sum =
      add_leg_squares(geometry, center_w, rot, detail::IntervalLanes::all(Interval::point(0.0)));
  bool finite = true;
  for (int i = 0; i < kN; ++i) {
    squares[i] = {sum.lo[i], sum.hi[i]};
    finite = finite && std::isfinite(sum.lo[i]) && std::isfinite(sum.hi[i]);
  }
  return finite;
}

}  // namespace detail

bool krawczyk_contracts(const Geometry& geometry, const Vector6d& length, const Vector6d& center_w,
                        const Vector6d& half_width_w) {
  if (!detail::finite_positive(length) || !center_w.allFinite() || !half_width_w.allFinite() ||
      !(half_width_w.array() > 0.0).all()) {
    return false;
  }
  Matrix6d Y;
  Vector6d k_lo;
  Vector6d k_hi;
  return approximate_inverse(geometry, center_w, Y) &&
         krawczyk_with_inverse(geometry, center_w, half_width_w, Y,
                               center_terms(geometry, length, center_w, Y), k_lo, k_hi);
}

Certificate certify_solution(const Geometry& geometry, const Vector6d& length, const Vector6d& w) {
  return certify_solution(geometry, length, w, nullptr);
}

Certificate certify_solution(const Geometry& geometry, const Vector6d& length, const Vector6d& w,
                             const JacobianFactors* factors) {
  Certificate certificate;
  certificate.center_w = w;
  Matrix6d Y;
  if (!detail::finite_positive(length) || !w.allFinite()) {
    return certificate;
  }
  if (factors != nullptr && factors->at(w) ? !inverse_from_factors(factors->T, factors->lu, Y)
                                           : !approximate_inverse(geometry, w, Y)) {
    return certificate;
  }
  const double scale = joint_radius(geometry);  // [in/rad]
  const auto scaled_norm = [scale](const Vector6d& v) {
    return std::max(v.head<3>().cwiseAbs().maxCoeff() * scale, v.tail<3>().cwiseAbs().maxCoeff());
  };
  const CenterTerms center = center_terms(geometry, length, w, Y);
  Vector6d step;  // Y F(w), the Newton step, from the midpoints of its enclosure
  for (int i = 0; i < kN; ++i) {
    step(i) = 0.5 * (center.newton[i].lo + center.newton[i].hi);
  }
  // The smallest box: a few Newton steps, and above the round-off of F (eps |L|^2 ~ 1e-11
  // in^2 over |T| ~ 1e2 in, relative to the size of w).
  double radius = std::max(4.0 * scaled_norm(step), 1e-12 * (1.0 + scaled_norm(w)));
  constexpr double kMaxRadius = 1.0;  // [in]; far beyond any converged solution's error
  for (; radius <= kMaxRadius; radius *= 100.0) {
    const Vector6d half_width = detail::box_half_widths(radius, scale);
    Vector6d k_lo;
    Vector6d k_hi;
    if (krawczyk_with_inverse(geometry, w, half_width, Y, center, k_lo, k_hi)) {
      return detail::proven_certificate(
          w, radius, half_width, detail::enclosure_error(w, k_lo, k_hi, scale, geometry.hgt));
    }
  }
  return certificate;
}

Certificate certify_pose(const Geometry& geometry, const Vector6d& length, const Pose& pose) {
  return certify_solution(geometry, length, unknowns_from_pose(geometry, pose));
}

}  // namespace tmbs
