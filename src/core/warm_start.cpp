#include "tmbs/warm_start.hpp"

namespace tmbs {

/// Eq 50 by the row policy of solve_pose_row.
ForwardKinematicsResult solve_pose_warm_start(LengthsSolver solver, const Geometry& geometry,
                                              const PoseRowSetup& setup, const Vector6d& length,
                                              const std::optional<Vector6d>& previous_w,
                                              const Vector6d& cold_start_w,
                                              const ForwardKinematicsOptions& options) {
  PoseRow row = solve_pose_row(geometry, setup, length, cold_start_w,
                               previous_w ? &*previous_w : nullptr, options, solver);
  if (row.result.status == Status::kOk && !row.converged) {
    row.result.status = Status::kNotConverged;
  }
  return row.result;
}

ForwardKinematicsResult solve_pose_warm_start(LengthsSolver solver, const Geometry& geometry,
                                              const Vector6d& length,
                                              const std::optional<Vector6d>& previous_w,
                                              const Vector6d& cold_start_w,
                                              const ForwardKinematicsOptions& options) {
  return solve_pose_warm_start(solver, geometry, make_pose_row_setup(geometry), length, previous_w,
                               cold_start_w, options);
}

}  // namespace tmbs
