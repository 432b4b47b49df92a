#pragma once
// Dietmaier's (1998) geometry, whose six lengths below have 40 real assembly modes, and one of
// those modes as he published it (data/dietmaier.toml is the same geometry). His base points
// X_i are tmbs's p_BoBi_B, his platform points x_i its p_PoPi_P, so that his leg
// R x_i + t - X_i is tmbs's l_BiPi_B with p_BoPo_B = t = (X, Y, HGT + Z); HGT = 1 as in the file.

#include <Eigen/Core>

#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::testing {

inline Geometry dietmaier_geometry() {
  Geometry geometry;
  geometry.p_BoBi_B << 0, 1.107915, 0.549094, 0.735077, 0.514188, 0.590473,  //
      0, 0, 0.756063, -0.223935, -0.526063, 0.094733,                        //
      0, 0, 0, 0.525991, -0.368418, -0.205018;
  geometry.p_PoPi_P << 0, 0.542805, 0.956919, 0.665885, 0.478359, -0.137087,  //
      0, 0, -0.528915, -0.353482, 1.158742, -0.235121,                        //
      0, 0, 0, 1.402538, 0.107672, 0.353913;
  geometry.hgt = 1.0;
  geometry.dneutral = 1.0;
  return geometry;
}

/// The published lengths (6 decimals).
inline Vector6d dietmaier_lengths() {
  return (Vector6d() << 1, 0.645275, 1.086284, 1.503439, 1.281933, 0.771071).finished();
}

/// The published mode's rotation R_BP (15 digits).
inline Eigen::Matrix3d dietmaier_published_R_BP() {
  Eigen::Matrix3d R_BP;
  R_BP << -0.040450357031281, -0.932229494397471, 0.359599691867884,  //
      0.983337493748685, 0.026695523074364, 0.179818582009314,        //
      -0.177231887661606, 0.360881585597300, 0.915616371179918;
  return R_BP;
}

/// The published mode's platform origin t = p_BoPo_B (15 digits).
inline Eigen::Vector3d dietmaier_published_p_BoPo_B() {
  return {0.955868038233880, -0.046995628998516, -0.290013283037649};
}

}  // namespace tmbs::testing
