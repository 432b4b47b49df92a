#pragma once
/// \file
/// Poses along a trajectory of actuator lengths: each Newton-Raphson solve (report section 5.8,
/// Eq 45-76) starts from the previous row's solution, as the report planned for its simulation,
/// and falls back to the cold start where that fails.

#include <optional>

#include "tmbs/forward_kinematics.hpp"
#include "tmbs/geometry.hpp"
#include "tmbs/notation.hpp"

namespace tmbs {

/// A lengths-to-pose solver from given unknowns: solve_forward_kinematics (the menu's, update
/// for update) or solve_forward_kinematics_fast (the same pose to 1e-12).
using LengthsSolver = ForwardKinematicsResult (*)(const Geometry& geometry, const Vector6d& length,
                                                  const Vector6d& initial_w,
                                                  const ForwardKinematicsOptions& options);

/// The pose of `length` by `solver` (Eq 50): from `previous_w` when there is one, and, when
/// that solve gives no pose (any status but kOk: a jump in the trajectory), again from
/// `cold_start_w`, with `iterations` counting the updates of both solves. Without
/// `previous_w`, one solve from `cold_start_w`. A result of status kOk is a pose (VERT > 0).
ForwardKinematicsResult solve_pose_warm_start(LengthsSolver solver, const Geometry& geometry,
                                              const Vector6d& length,
                                              const std::optional<Vector6d>& previous_w,
                                              const Vector6d& cold_start_w,
                                              const ForwardKinematicsOptions& options);

}  // namespace tmbs
