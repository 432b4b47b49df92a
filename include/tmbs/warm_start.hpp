#pragma once
/// \file
/// Poses along rows of actuator lengths (report section 5.8, Eq 45-76): the row policy of
/// pose_solve.hpp (a warm start from the previous row's solution only where it is proven
/// continuous with it, otherwise the cold start) for callers that want the solve alone.

#include <optional>

#include "tmbs/forward_kinematics.hpp"
#include "tmbs/geometry.hpp"
#include "tmbs/notation.hpp"
#include "tmbs/pose_solve.hpp"

namespace tmbs {

/// The pose of `length` by `solver` (Eq 50) as solve_pose_row decides it: from `previous_w`
/// when there is one and its result is proven the root nearest the previous pose (the
/// Kantorovich test), otherwise from `cold_start_w`, with `iterations` counting the updates
/// of both solves. A result of status kOk is a converged pose (VERT > 0, canonical angles);
/// lengths that check_lengths refuses give kInvalidArgument (kNonFinite for NaN/Inf) and no
/// solve; a solve that did not converge has kNotConverged.
ForwardKinematicsResult solve_pose_warm_start(LengthsSolver solver, const Geometry& geometry,
                                              const Vector6d& length,
                                              const std::optional<Vector6d>& previous_w,
                                              const Vector6d& cold_start_w,
                                              const ForwardKinematicsOptions& options);
/// The same with the geometry's row setup made once (make_pose_row_setup), for many rows.
ForwardKinematicsResult solve_pose_warm_start(LengthsSolver solver, const Geometry& geometry,
                                              const PoseRowSetup& setup, const Vector6d& length,
                                              const std::optional<Vector6d>& previous_w,
                                              const Vector6d& cold_start_w,
                                              const ForwardKinematicsOptions& options);

}  // namespace tmbs
