#pragma once
// Interval arithmetic with outward rounding for the certification (internal to the core).
//
// Every operation is done in the default rounding (to nearest) and its bounds are then moved
// outward by at least one unit in the last place: for a result c of an exact value v rounded to
// nearest, |v - c| <= ulp(c) / 2, and c - (|c| 2^-52 + denorm_min) rounds to at most c - ulp(c)
// (|c| 2^-52 >= ulp(c), and rounding to nearest is monotonic), so the interval encloses v. The
// core is built without floating-point contraction or reassociation, so the operations are
// done as written. sin and cos of a point come from the C library, which for glibc on x86-64
// is accurate to 1 ulp; their bounds are moved outward twice.

#include <algorithm>
#include <cmath>
#include <limits>

namespace tmbs::detail {

/// A value at most x, by at least ulp(x) below it for finite x.
inline double round_down(double x) {
  return x - (std::abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min());
}
/// A value at least x, by at least ulp(x) above it for finite x.
inline double round_up(double x) {
  return x + (std::abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min());
}

/// A closed interval [lo, hi] of the reals.
struct Interval {
  double lo;
  double hi;

  static Interval point(double x) { return {x, x}; }
  /// The largest absolute value in the interval.
  double magnitude() const { return std::max(std::abs(lo), std::abs(hi)); }
};

inline Interval operator+(const Interval& a, const Interval& b) {
  return {round_down(a.lo + b.lo), round_up(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
  return {round_down(a.lo - b.hi), round_up(a.hi - b.lo)};
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator*(const Interval& a, const Interval& b) {
  const double p1 = a.lo * b.lo;
  const double p2 = a.lo * b.hi;
  const double p3 = a.hi * b.lo;
  const double p4 = a.hi * b.hi;
  return {round_down(std::min(std::min(p1, p2), std::min(p3, p4))),
          round_up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
/// Multiplication by an exact double (exact for the factor 2): the same bounds as
/// Interval::point(c) * a with two products instead of four (rounding is monotonic, so c a.lo
/// and c a.hi are the least and the greatest of the four); a NaN product takes the general
/// path, so that it is handled as there.
inline Interval operator*(double c, const Interval& a) {
  const double p_lo = c * a.lo;
  const double p_hi = c * a.hi;
  if (std::isnan(p_lo) || std::isnan(p_hi)) {
    return Interval::point(c) * a;
  }
  return c >= 0.0 ? Interval{round_down(p_lo), round_up(p_hi)}
                  : Interval{round_down(p_hi), round_up(p_lo)};
}
inline Interval operator*(const Interval& a, double c) { return c * a; }
/// a^2, which is never negative.
inline Interval square(const Interval& a) {
  const double lo2 = a.lo * a.lo;
  const double hi2 = a.hi * a.hi;
  if (a.lo <= 0.0 && a.hi >= 0.0) {
    return {0.0, round_up(std::max(lo2, hi2))};
  }
  return {std::max(0.0, round_down(std::min(lo2, hi2))), round_up(std::max(lo2, hi2))};
}

/// sin and cos over the interval m +- r (r >= 0) from enclosures sin_m and cos_m of sin m and
/// cos m, by Taylor's theorem about the point m: sin(m + d) = sin m + d cos m - (d^2 / 2)
/// sin(xi), and the same for cos.
inline void sin_cos_about(const Interval& sin_m, const Interval& cos_m, double r, Interval& sin_x,
                          Interval& cos_x) {
  const Interval d = {-r, r};
  const double remainder = round_up(round_up(r * r) * 0.5);
  const Interval second = {-remainder, remainder};
  sin_x = sin_m + cos_m * d + second;
  cos_x = cos_m - sin_m * d + second;
  sin_x = {std::max(sin_x.lo, -1.0), std::min(sin_x.hi, 1.0)};
  cos_x = {std::max(cos_x.lo, -1.0), std::min(cos_x.hi, 1.0)};
}

/// sin and cos over the interval m +- r (r >= 0), from the C library's sin m and cos m.
inline void sin_cos(double m, double r, Interval& sin_x, Interval& cos_x) {
  const double sm = std::sin(m);
  const double cm = std::cos(m);
  const Interval sin_m = {round_down(round_down(sm)), round_up(round_up(sm))};
  const Interval cos_m = {round_down(round_down(cm)), round_up(round_up(cm))};
  sin_cos_about(sin_m, cos_m, r, sin_x, cos_x);
}

}  // namespace tmbs::detail
