#pragma once
// Intervals with outward rounding in eight lanes at once (internal to the core): lanes 0-5 are
// the six actuators, so that an enclosure computed for each leg in turn is computed for all
// legs in one vector operation. Each lane does exactly the operations of interval.hpp, in the
// same order, so that every lane's bounds are the bits the scalar Interval gives (the core is
// built without contraction): round_down and round_up, the four products of a product and
// their std::min and std::max as comparisons and selections.

#include <bit>
#include <cstdint>
#include <limits>

#include "certify/interval.hpp"
#include "tmbs/model/notation.hpp"

// The lane vectors are passed only to functions that are always inlined, so no call ever uses
// the ABI that GCC and Clang warn about (Clang reads the GCC pragma too).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace tmbs::detail {

using IntervalLaneValues = double __attribute__((vector_size(64)));
using IntervalLaneBits = std::int64_t __attribute__((vector_size(64)));

/// The same value in every lane (no arithmetic, so the sign of a zero is kept).
[[gnu::always_inline]] inline IntervalLaneValues broadcast(double x) {
  return IntervalLaneValues{x, x, x, x, x, x, x, x};
}

[[gnu::always_inline]] inline IntervalLaneValues lanes_abs(IntervalLaneValues x) {
  return std::bit_cast<IntervalLaneValues>(std::bit_cast<IntervalLaneBits>(x) & 0x7fffffffffffffff);
}
/// std::min(a, b) in each lane: (b < a) ? b : a.
[[gnu::always_inline]] inline IntervalLaneValues lanes_min(IntervalLaneValues a,
                                                           IntervalLaneValues b) {
  return b < a ? b : a;
}
/// std::max(a, b) in each lane: (a < b) ? b : a.
[[gnu::always_inline]] inline IntervalLaneValues lanes_max(IntervalLaneValues a,
                                                           IntervalLaneValues b) {
  return a < b ? b : a;
}
/// round_down and round_up of interval.hpp in each lane.
[[gnu::always_inline]] inline IntervalLaneValues lanes_round_down(IntervalLaneValues x) {
  return x - (lanes_abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min());
}
[[gnu::always_inline]] inline IntervalLaneValues lanes_round_up(IntervalLaneValues x) {
  return x + (lanes_abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min());
}

/// Eight intervals [lo, hi].
struct IntervalLanes {
  IntervalLaneValues lo;
  IntervalLaneValues hi;

  /// The same interval in every lane.
  static IntervalLanes all(const Interval& x) { return {broadcast(x.lo), broadcast(x.hi)}; }
  /// A point in each lane.
  static IntervalLanes points(IntervalLaneValues x) { return {x, x}; }
};

[[gnu::always_inline]] inline IntervalLanes operator+(const IntervalLanes& a,
                                                      const IntervalLanes& b) {
  return {lanes_round_down(a.lo + b.lo), lanes_round_up(a.hi + b.hi)};
}
[[gnu::always_inline]] inline IntervalLanes operator-(const IntervalLanes& a,
                                                      const IntervalLanes& b) {
  return {lanes_round_down(a.lo - b.hi), lanes_round_up(a.hi - b.lo)};
}
[[gnu::always_inline]] inline IntervalLanes operator*(const IntervalLanes& a,
                                                      const IntervalLanes& b) {
  const IntervalLaneValues p1 = a.lo * b.lo;
  const IntervalLaneValues p2 = a.lo * b.hi;
  const IntervalLaneValues p3 = a.hi * b.lo;
  const IntervalLaneValues p4 = a.hi * b.hi;
  return {lanes_round_down(lanes_min(lanes_min(p1, p2), lanes_min(p3, p4))),
          lanes_round_up(lanes_max(lanes_max(p1, p2), lanes_max(p3, p4)))};
}
/// A point c in each lane times a: interval.hpp's operator*(double, Interval). For finite
/// products its two-product path and the general path Interval::point(c) * a give the same
/// bounds (c a.lo and c a.hi are the least and the greatest of the four); the lanes take the
/// general path, which is also interval.hpp's for a NaN product.
[[gnu::always_inline]] inline IntervalLanes operator*(IntervalLaneValues c,
                                                      const IntervalLanes& a) {
  return IntervalLanes::points(c) * a;
}
/// -a in each lane.
[[gnu::always_inline]] inline IntervalLanes operator-(const IntervalLanes& a) {
  return {-a.hi, -a.lo};
}
/// a^2 in each lane, as interval.hpp's square: never negative, 0 at the low end where a holds 0.
[[gnu::always_inline]] inline IntervalLanes square(const IntervalLanes& a) {
  const IntervalLaneValues lo2 = a.lo * a.lo;
  const IntervalLaneValues hi2 = a.hi * a.hi;
  const IntervalLaneValues zero = broadcast(0.0);
  const IntervalLaneValues away = lanes_max(zero, lanes_round_down(lanes_min(lo2, hi2)));
  return {a.lo <= 0.0 && a.hi >= 0.0 ? zero : away, lanes_round_up(lanes_max(lo2, hi2))};
}
/// A product by the same exact double in every lane (the factor 2).
[[gnu::always_inline]] inline IntervalLanes operator*(double c, const IntervalLanes& a) {
  return broadcast(c) * a;
}

/// Row a of a column-major 3x6 matrix (the joints) as lanes, lanes 6 and 7 those of legs 1 and
/// 2 again (unused: zeros there would make every outward rounding a subnormal number, which
/// the processor handles slowly); built in registers (stored lane by lane and loaded whole,
/// the vector would wait for the stores).
[[gnu::always_inline]] inline IntervalLaneValues joint_row(const Matrix36d& m, int a) {
  return IntervalLaneValues{m(a, 0), m(a, 1), m(a, 2), m(a, 3), m(a, 4), m(a, 5), m(a, 0), m(a, 1)};
}

}  // namespace tmbs::detail
