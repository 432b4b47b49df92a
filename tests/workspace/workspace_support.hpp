#pragma once
// Support of the workspace tests: an independent reference for the lengths and for whether
// a pose is inside the stroke.

#include "tmbs/workspace/workspace.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "reference_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs::workspace_testing {

inline constexpr double kEps = std::numeric_limits<double>::epsilon();
inline constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Independent reference: the lengths from Eigen's angle-axis rotations (not the library's
// Euler matrices), and a plain fixed-step scan followed by bisection.

inline Eigen::Matrix3d reference_rotation(const Vector6d& q) {
  return (Eigen::AngleAxisd(q(2), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline Vector6d reference_lengths(const Geometry& geometry, const Vector6d& q) {
  const Eigen::Vector3d p_BoPo_B(q(3), q(4), geometry.hgt + q(5));
  return testing::lengths_at(geometry, reference_rotation(q), p_BoPo_B);
}

inline bool reference_inside(const Geometry& geometry, const StrokeLimits& stroke,
                             const Vector6d& q) {
  const Vector6d length = reference_lengths(geometry, q);
  return geometry.hgt + q(5) > 0.0 && (length.array() >= stroke.min_length).all() &&
         (length.array() <= stroke.max_length).all();
}

}  // namespace tmbs::workspace_testing
