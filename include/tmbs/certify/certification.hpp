#pragma once
/// \file
/// A proof that six actuator lengths have exactly one pose in a small box: Krawczyk's interval
/// Newton test on the length equations F_i(w) = |L_i(w)|^2 - L_i^2 = 0 (report Eq 46, 52) in the
/// unknowns w = (EUx, EUy, EUz, X, Y, VERT), evaluated in interval arithmetic with outward
/// rounding (the product Y T(X) in midpoint-radius form with a bound of its rounding errors),
/// so that the proof holds for the real numbers and not only in floating point.

#include "tmbs/certify/jacobian_factors.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs {

/// The outcome of the interval test. Two different numbers: `radius` says how far the
/// solution is unique (no other pose of these lengths lies in the box), `error_bound` how far
/// the pose is from that one exact solution. Both are in the scaled max norm: offsets [in],
/// angles [rad] times the platform's joint radius r_P = max |p_PoPi_P| [in].
struct Certificate {
  bool certified = false;  // the box holds exactly one solution of the six length equations
  double radius = 0.0;     // half-width of the box in the offsets [in]; 0 when not certified
  // A rigorous bound [in] on the error of the pose of center_w (Z = VERT - HGT, rounding
  // included): the exact solution in the box is within error_bound of it in X, Y, Z and within
  // error_bound / r_P [rad] in each angle; from the enclosure of that solution that
  // Krawczyk's test yields: the farthest point of K(X) from center_w, or, from a shared box,
  // the tighter mean value bound |Y F(w)| / (1 - q) (shared_certificate.cpp). 0 when not
  // certified.
  double error_bound = 0.0;
  Vector6d half_width_w = Vector6d::Zero();  // the box: center_w +- half_width_w (angles
                                             // [rad] = radius / the platform's joint radius)
  Vector6d center_w = Vector6d::Zero();      // the box's center (EUx, EUy, EUz, X, Y, VERT)
};

/// Krawczyk's test (report Eq 46, 52) on the box center_w +- half_width_w: true only when
/// K(X) = c - Y F(c) + (I - Y T(X)) (X - c) lies in the interior of X, which proves that X
/// holds exactly one w with |L_i(w)| = |length_i| for i = 1..6 (Krawczyk 1969, Moore 1977).
/// Y is the floating-point inverse of T(c); any Y keeps the proof valid. False for non-finite
/// or non-positive input.
bool krawczyk_contracts(const Geometry& geometry, const Vector6d& length, const Vector6d& center_w,
                        const Vector6d& half_width_w);

/// A certificate for an approximate solution w of the length equations (report Eq 46, 52):
/// Krawczyk's test on boxes around w, growing from a few Newton steps of w to at most 1 in
/// (angles: 1 in / the platform's joint radius), the first that passes. The box's offsets and
/// angles scale with the platform's joint radius r_P = max |p_PoPi_P| [in]: a half-width of
/// `radius` in X, Y, VERT and radius / r_P in the angles.
Certificate certify_solution(const Geometry& geometry, const Vector6d& length, const Vector6d& w);
/// The same with T = dF/dw at w and its factors where `factors` holds those of w exactly
/// (JacobianFactors::at): the same certificate, bit for bit, without factoring T again.
Certificate certify_solution(const Geometry& geometry, const Vector6d& length, const Vector6d& w,
                             const JacobianFactors* factors);

/// The same for a pose.
Certificate certify_pose(const Geometry& geometry, const Vector6d& length, const Pose& pose);

/// The sizes of the boxes that a SharedCertificate builds, in the scaled max norm (offsets
/// [in], angles times the joint radius r_P): first_radius r_P, growing by `growth`, at most
/// `tries` of them.
struct SharedBoxSizes {
  double first_radius = 0.005;  // [r_P]; 0.5 in for the TMBS (r_P = 100 in)
  double growth = 2.0;
  int tries = 3;
};

/// A certificate shared by neighbouring rows of a trajectory. The length equations F_i(w; L) =
/// |l_i(w)|^2 - L_i^2 (report Eq 46, 52) depend on the lengths only through L_i^2, so T = dF/dw
/// and the spread (I - Y T(X)) (X - c) of Krawczyk's operator on a box X = c +- h are the same
/// for every set of lengths. The box, its Y ~ T(c)^-1, the spreads and an enclosure of
/// |l_i(c)|^2 are kept; a later row's lengths L' then need only Y F(c; L') (F(c; L') =
/// |l_i(c)|^2 - L'_i^2, with outward rounding) to test K(X; L') inside X, which proves that X
/// holds exactly one solution of L', and that it lies in K(X; L'). A row's solution w is
/// certified from the box when w lies in X and K(X; L') lies inside the box B of radius r
/// around w that X contains (r the largest such, in the scaled max norm): B then holds
/// exactly one solution of L'. Otherwise a new box is built at w: the largest of
/// SharedBoxSizes's radii whose test passes at w (growing until one fails), so that it lasts
/// many rows; when none passes, the row gets certify_solution's certificate and no box is
/// kept. No I/O, no allocation.
class SharedCertificate {
 public:
  explicit SharedCertificate(const Geometry& geometry, const SharedBoxSizes& sizes = {});

  /// The certificate of w, a solution of `length` (report Eq 46, 52): from the kept box, else
  /// from a new box built at w. Not certified for non-finite or non-positive input.
  Certificate certify(const Vector6d& length, const Vector6d& w);

  /// The certificate of w from the kept box only (not certified when there is none, when w
  /// lies outside it or when the test fails); keeps the box.
  Certificate certify_from_box(const Vector6d& length, const Vector6d& w) const;

  /// Builds a new box at w (replacing the kept one) and certifies w from it; when no size
  /// passes, no box is kept and the result is certify_solution's.
  Certificate build_box(const Vector6d& length, const Vector6d& w);

  /// Forgets the kept box.
  void clear() { has_box_ = false; }

  bool has_box() const { return has_box_; }
  const Vector6d& box_center() const { return center_; }          // c (EUx..VERT)
  const Vector6d& box_half_width() const { return half_width_; }  // h
  long boxes_built() const { return boxes_built_; }               // by certify and build_box
  long rows_from_box() const { return rows_from_box_; }  // certified by certify from a kept box

 private:
  /// K(X; L') enclosed in [k_lo, k_hi]; false unless it lies inside the interior of X.
  bool contracts(const Vector6d& length, Vector6d& k_lo, Vector6d& k_hi) const;

  const Geometry* geometry_;
  SharedBoxSizes sizes_;
  double scale_;  // the joint radius r_P [in]
  bool has_box_ = false;
  Vector6d center_ = Vector6d::Zero();
  Vector6d half_width_ = Vector6d::Zero();
  Vector6d box_lo_ = Vector6d::Zero();  // c - h and c + h rounded toward c
  Vector6d box_hi_ = Vector6d::Zero();
  Matrix6d Y_ = Matrix6d::Zero();
  Matrix6d abs_Y_ = Matrix6d::Zero();
  double underflow_ = 0.0;                 // 2^-1000 (1 + max |Y|)
  Vector6d spread_ = Vector6d::Zero();     // row bounds of (I - Y T(X)) (X - c)
  Vector6d square_lo_ = Vector6d::Zero();  // |l_i(c)|^2 within [square_lo, square_hi]
  Vector6d square_hi_ = Vector6d::Zero();
  long boxes_built_ = 0;
  long rows_from_box_ = 0;
};

}  // namespace tmbs
