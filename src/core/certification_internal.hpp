#pragma once
// The enclosure behind Krawczyk's test (certification.cpp), internal to the core and its tests.

#include "tmbs/geometry.hpp"
#include "tmbs/notation.hpp"

namespace tmbs::detail {

/// On the box X = center_w +- half_width_w: Y, the floating-point inverse of T(center_w) that
/// the certificate uses, and bound(i) >= sum_j |(I - Y T(x))_ij| half_width_w(j) for every x
/// in X (the spread of row i of Krawczyk's operator), with outward rounding. False when
/// T(center_w) fails the solvers' conditioning test or an enclosure is not finite.
bool krawczyk_row_bounds(const Geometry& geometry, const Vector6d& center_w,
                         const Vector6d& half_width_w, Matrix6d& Y, Vector6d& bound);

}  // namespace tmbs::detail
