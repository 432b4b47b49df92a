#pragma once
// The enclosure behind Krawczyk's test (certification.cpp), internal to the core and its tests.

#include <algorithm>
#include <cmath>

#include "certify/interval.hpp"
#include "tmbs/certify/certification.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::detail {

/// On the box X = center_w +- half_width_w: Y, the floating-point inverse of T(center_w) that
/// the certificate uses, and bound(i) >= sum_j |(I - Y T(x))_ij| half_width_w(j) for every x
/// in X (the spread of row i of Krawczyk's operator), with outward rounding. False when
/// T(center_w) fails the solvers' conditioning test or an enclosure is not finite.
bool krawczyk_row_bounds(const Geometry& geometry, const Vector6d& center_w,
                         const Vector6d& half_width_w, Matrix6d& Y, Vector6d& bound);

/// Every length finite and positive: the lengths a certificate can be asked for.
inline bool finite_positive(const Vector6d& length) {
  return length.allFinite() && (length.array() > 0.0).all();
}

/// The half-widths of a box of scaled radius `radius` [in]: radius / scale [rad] in the angles
/// (scale = certificate_scale, r_P), radius in the offsets.
inline Vector6d box_half_widths(double radius, double scale) {
  Vector6d half_width;
  half_width << Eigen::Vector3d::Constant(radius / scale), Eigen::Vector3d::Constant(radius);
  return half_width;
}

/// The bound on the error of the pose of w (certification.hpp, Certificate::error_bound) from
/// [k_lo, k_hi], an enclosure of the one solution w* in the box: the distance from w to the
/// enclosure's farthest point in each unknown, rounded up, the angles' times `scale` (r_P),
/// and Z's with the rounding between Z and VERT = Z + HGT (at most half an ulp of |VERT| +
/// |HGT|, once either way); the largest of the six [in]. Not finite when the enclosure is not.
inline double enclosure_error(const Vector6d& w, const Vector6d& k_lo, const Vector6d& k_hi,
                              double scale, double hgt) {
  double error = 0.0;
  for (int j = 0; j < kActuatorCount; ++j) {
    double farthest = std::max(round_up(k_hi(j) - w(j)), round_up(w(j) - k_lo(j)));
    if (j < 3) {
      farthest = round_up(farthest * scale);
    } else if (j == 5) {
      farthest = round_up(farthest + (std::abs(w(5)) + std::abs(hgt)) * 0x1p-52);
    }
    error = std::max(error, farthest);  // (a NaN farthest is kept by the check below)
    if (!std::isfinite(farthest)) {
      return farthest;
    }
  }
  return error;
}

/// A certificate that passed: w is the center, the box's scaled radius `radius` and
/// half-widths, and the error bound of enclosure_error.
inline Certificate proven_certificate(const Vector6d& w, double radius,
                                      const Vector6d& half_width_w, double error_bound) {
  Certificate certificate;
  certificate.center_w = w;
  certificate.certified = true;
  certificate.radius = radius;
  certificate.half_width_w = half_width_w;
  certificate.error_bound = error_bound;
  return certificate;
}

/// The platform's joint radius r_P = max |p_PoPi_P| [in] by which the boxes scale the angles
/// (1 when that is not positive and finite).
double certificate_scale(const Geometry& geometry);

/// Y, the floating-point inverse of T(center_w) of krawczyk_row_bounds; false as there.
bool krawczyk_inverse(const Geometry& geometry, const Vector6d& center_w, Matrix6d& Y);

/// The spreads of krawczyk_row_bounds for a given Y (any Y keeps the bound valid).
bool krawczyk_spread(const Geometry& geometry, const Vector6d& center_w,
                     const Vector6d& half_width_w, const Matrix6d& Y, Vector6d& bound);

/// squares[i] encloses |l_i(center_w)|^2 (report Eq 46), so that F_i(center_w) = squares[i] -
/// L_i^2 for any lengths L; false when an enclosure is not finite.
bool center_squares(const Geometry& geometry, const Vector6d& center_w,
                    Interval (&squares)[kActuatorCount]);

/// Y F(c) enclosed from F(c) within f_mid +- f_rad: newton[i] holds (Y F(c))_i, with the
/// floating-point product's error bounded (Higham Eq 3.13). abs_Y = |Y|; underflow = 2^-1000
/// (1 + max |Y|).
void newton_enclosure(const Matrix6d& Y, const Matrix6d& abs_Y, double underflow,
                      const Vector6d& f_mid, const Vector6d& f_rad,
                      Interval (&newton)[kActuatorCount]);

}  // namespace tmbs::detail
