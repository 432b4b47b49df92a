#pragma once
// The commanded motion of tmbs servo (internal to the simulation): a degree of freedom set, a
// trajectory's cubic on a given segment, and the commanded poses a run visits.

#include <vector>

#include "tmbs/sim/servo.hpp"

namespace tmbs::sim::detail {

/// Sets one degree of freedom of a motion: value, rate and acceleration.
void set_dof(CommandedMotion& motion, int dof, double value, double rate, double accel);

/// The commanded motion at t; a trajectory's on the cubic of `segment` (between samples
/// segment and segment + 1, whatever t is: the integrator steps within one segment, so that
/// every stage of a step sees the same smooth cubic) or, with segment < 0, of the segment that
/// holds t.
CommandedMotion commanded_motion(const ServoCommand& command, double t, long long segment);

/// A commanded pose that a run visits, and the first instant it does [s].
struct VisitedPose {
  Pose pose;
  double time_s;
};

/// The commanded poses a run visits over [0, end_time_s] (samples of them where it visits a
/// continuum): a step its one pose, a sine the range of A sin(2 pi f t) it reaches by the end
/// time, a trajectory its samples and its interpolation between them.
std::vector<VisitedPose> visited_poses(const ServoCommand& c, double end_time_s);

}  // namespace tmbs::sim::detail
