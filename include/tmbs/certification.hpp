#pragma once
/// \file
/// A proof that six actuator lengths have exactly one pose in a small box: Krawczyk's interval
/// Newton test on the length equations F_i(w) = |L_i(w)|^2 - L_i^2 = 0 (report Eq 46, 52) in the
/// unknowns w = (EUx, EUy, EUz, X, Y, VERT), evaluated in interval arithmetic with outward
/// rounding (the product Y T(X) in midpoint-radius form with a bound of its rounding errors),
/// so that the proof holds for the real numbers and not only in floating point.

#include "tmbs/geometry.hpp"
#include "tmbs/notation.hpp"
#include "tmbs/pose.hpp"

namespace tmbs {

/// The outcome of the interval test.
struct Certificate {
  bool certified = false;  // the box holds exactly one solution of the six length equations
  double radius = 0.0;     // half-width of the box in the offsets [in]; 0 when not certified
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

/// The same for a pose.
Certificate certify_pose(const Geometry& geometry, const Vector6d& length, const Pose& pose);

}  // namespace tmbs
