#pragma once
/// \file
/// Batched fast paths of the core: sines and cosines of many angles, and actuator lengths at
/// many poses (report Eq 6-9) with the poses' sines and cosines computed a block at a time in
/// SIMD registers. They agree with the scalar functions to round-off (see the tests).

#include <cstddef>
#include <span>

#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// sin and cos of every angle, each within about 1 ulp of the exact value (a Cody-Waite
/// reduction and the fdlibm kernels; |angle| > 1e5 rad and non-finite angles use std::sin and
/// std::cos). kInvalidArgument, and nothing written, when the three spans differ in size.
Status sin_cos_batch(std::span<const double> angle_rad, std::span<double> sin_angle,
                     std::span<double> cos_angle);

/// Actuator lengths |L_i| at every pose (report Eq 4, 6-9), lengths[n] for poses[n]; the
/// batched fast path of actuator_lengths. Allocates nothing. kInvalidArgument, and nothing
/// written, when the spans differ in size.
Status actuator_lengths_batch(const Geometry& geometry, std::span<const Pose> poses,
                              std::span<Vector6d> lengths);

/// Poses stored as rows of six doubles (EUx, EUy, EUz [rad], X, Y, Z [in]) in someone else's
/// memory, e.g. a NumPy array of any layout: value k of pose n is
/// data[n * row_stride + k * column_stride] (strides in doubles, either sign).
struct PoseRowsView {
  const double* data = nullptr;
  std::size_t count = 0;
  std::ptrdiff_t row_stride = 6;
  std::ptrdiff_t column_stride = 1;
};

/// The same as rows of doubles: L1..L6 [in] of pose n in lengths[6 n] .. lengths[6 n + 5],
/// the same numbers as the Pose overload to the bit. Allocates nothing. kInvalidArgument, and
/// nothing written, when lengths.size() != 6 * poses.count.
Status actuator_lengths_batch(const Geometry& geometry, const PoseRowsView& poses,
                              std::span<double> lengths);

}  // namespace tmbs
