#pragma once
/// \file
/// The fast path of lengths to pose: the Newton-Raphson iteration of solve_forward_kinematics
/// (report Eq 45-76) with the residuals and T built together from one set of sines and
/// cosines, a vectorised 6x6 Gauss-Jordan elimination with an exact condition number, and,
/// near the root in the tolerance mode, chord updates that reuse T^-1 where they provably
/// contract.

#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs {

/// Pose from actuator lengths by Newton-Raphson, w <- w - T^-1 F (report Eq 50), as
/// solve_forward_kinematics: the same options, statuses and stopping rule, and the same pose to
/// 1e-12. In the kFixedCount mode every update is a Newton update (iterates equal the faithful
/// ones to round-off); in the kTolerance mode chord updates near the root may change the count
/// by one or two. An update is refused as singular when the faithful solver would refuse it:
/// where the exact condition number does not clear the threshold, Eigen's LU decides.
ForwardKinematicsResult solve_forward_kinematics_fast(const Geometry& geometry,
                                                      const Vector6d& length,
                                                      const Vector6d& initial_w,
                                                      const ForwardKinematicsOptions& options);

/// The same from the original program's initial guess.
ForwardKinematicsResult solve_forward_kinematics_fast(const Geometry& geometry,
                                                      const Vector6d& length,
                                                      const ForwardKinematicsOptions& options);

}  // namespace tmbs
