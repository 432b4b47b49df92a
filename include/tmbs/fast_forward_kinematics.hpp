#pragma once
/// \file
/// The fast path of lengths to pose: the same Newton-Raphson iteration as
/// solve_forward_kinematics (report Eq 45-76), with the residuals and T built together from
/// one set of sines and cosines and a specialised 6x6 solve.

#include "tmbs/forward_kinematics.hpp"
#include "tmbs/geometry.hpp"
#include "tmbs/notation.hpp"

namespace tmbs {

/// Pose from actuator lengths by Newton-Raphson, w <- w - T^-1 F (report Eq 50), as
/// solve_forward_kinematics: the same options, statuses and iteration count, iterates equal to
/// round-off. An update is refused as singular exactly when the faithful solver's LU estimate
/// refuses it: a cheap bound proves T regular, and only where it cannot is the estimate made.
ForwardKinematicsResult solve_forward_kinematics_fast(const Geometry& geometry,
                                                      const Vector6d& length,
                                                      const Vector6d& initial_w,
                                                      const ForwardKinematicsOptions& options);

/// The same from the original program's initial guess.
ForwardKinematicsResult solve_forward_kinematics_fast(const Geometry& geometry,
                                                      const Vector6d& length,
                                                      const ForwardKinematicsOptions& options);

}  // namespace tmbs
