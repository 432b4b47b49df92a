#include "tmbs/warm_start.hpp"

namespace tmbs {

/// Eq 50 from the previous solution, then from the cold start where that gives no pose.
ForwardKinematicsResult solve_pose_warm_start(LengthsSolver solver, const Geometry& geometry,
                                              const Vector6d& length,
                                              const std::optional<Vector6d>& previous_w,
                                              const Vector6d& cold_start_w,
                                              const ForwardKinematicsOptions& options) {
  if (!previous_w) {
    return solver(geometry, length, cold_start_w, options);
  }
  ForwardKinematicsResult result = solver(geometry, length, *previous_w, options);
  if (result.status != Status::kOk) {
    const int warm_iterations = result.iterations;
    result = solver(geometry, length, cold_start_w, options);
    result.iterations += warm_iterations;
  }
  return result;
}

}  // namespace tmbs
