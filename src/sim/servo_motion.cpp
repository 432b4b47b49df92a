// The commanded motion of tmbs servo: a step, a sine or a sampled trajectory by cubic Hermite
// interpolation, and the commanded poses a run visits.

#include "servo_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tmbs::sim {

namespace detail {

/// Sets one degree of freedom of a motion: value, rate and acceleration.
void set_dof(CommandedMotion& motion, int dof, double value, double rate, double accel) {
  if (dof < 3) {
    motion.pose.euler(dof) = value;
    motion.euler_rate(dof) = rate;
    motion.euler_accel(dof) = accel;
  } else {
    motion.pose.offset(dof - 3) = value;
    motion.offset_rate(dof - 3) = rate;
    motion.offset_accel(dof - 3) = accel;
  }
}

/// Points checked inside each stretch of a command between two known poses: a sine's range
/// (the commanded degree of freedom moves along a line), a trajectory's cubic between two
/// samples (fewer: a file may have millions of rows, and a cubic dips at most once).
constexpr int kProbesPerSineRange = 16;
constexpr int kProbesPerSampleInterval = 4;

/// The commanded poses a run visits over [0, end_time_s] (samples of them where it visits a
/// continuum): a step its one pose, a sine the range of A sin(2 pi f t) it reaches by the end
/// time, a trajectory its samples and its interpolation between them.
std::vector<VisitedPose> visited_poses(const ServoCommand& c, double end_time_s) {
  std::vector<VisitedPose> visited;
  if (c.kind == ServoCommand::Kind::kHold || c.kind == ServoCommand::Kind::kStep) {
    visited.push_back({sim::commanded_motion(c, 0.0).pose, 0.0});
  } else if (c.kind == ServoCommand::Kind::kSine) {
    // The phase reached by the end time, and the extremes of sin over [0, phase].
    const double w = 2.0 * std::numbers::pi * c.frequency_hz;
    const double phase = w * end_time_s;
    const double high = phase >= 0.5 * std::numbers::pi ? 1.0 : std::sin(phase);
    const double low = phase >= 1.5 * std::numbers::pi ? -1.0 : std::min(0.0, std::sin(phase));
    for (int k = 0; k <= kProbesPerSineRange; ++k) {
      const double s = low + (high - low) * k / kProbesPerSineRange;
      CommandedMotion m = CommandedMotion::at_rest(Pose::neutral());
      set_dof(m, std::clamp(c.dof, 0, 5), c.amplitude * s, 0.0, 0.0);
      const double first = s >= 0.0 ? std::asin(s) : std::numbers::pi - std::asin(s);
      visited.push_back({m.pose, first / w});
    }
  } else {
    for (std::size_t i = 0; i < c.time_s.size(); ++i) {
      visited.push_back({Pose::from_vector(c.pose[i]), c.time_s[i]});
      if (i + 1 < c.time_s.size() && c.time_s[i] < end_time_s) {
        const double h = c.time_s[i + 1] - c.time_s[i];
        for (int k = 1; k <= kProbesPerSampleInterval; ++k) {
          const double t = c.time_s[i] + h * k / (kProbesPerSampleInterval + 1);
          visited.push_back({sim::commanded_motion(c, t).pose, t});
        }
      }
    }
  }
  return visited;
}

}  // namespace detail

CommandedMotion commanded_motion(const ServoCommand& command, double t) {
  return detail::commanded_motion(command, t, -1);
}

namespace detail {

CommandedMotion commanded_motion(const ServoCommand& command, double t, long long segment) {
  CommandedMotion motion = CommandedMotion::at_rest(Pose::neutral());
  switch (command.kind) {
    case ServoCommand::Kind::kHold:
      break;
    case ServoCommand::Kind::kStep:
      set_dof(motion, command.dof, command.amplitude, 0.0, 0.0);
      break;
    case ServoCommand::Kind::kSine: {
      const double w = 2.0 * std::numbers::pi * command.frequency_hz;
      const double a = command.amplitude;
      set_dof(motion, command.dof, a * std::sin(w * t), a * w * std::cos(w * t),
              -a * w * w * std::sin(w * t));
      break;
    }
    case ServoCommand::Kind::kTrajectory: {
      const std::vector<double>& ts = command.time_s;
      const std::vector<Vector6d>& ps = command.pose;
      const std::size_t n = ts.size();
      if (n == 0) {
        break;
      }
      if (n == 1 || (segment < 0 && (t <= ts.front() || t >= ts.back()))) {
        motion.pose = Pose::from_vector(t <= ts.front() ? ps.front() : ps.back());
        break;
      }
      std::size_t k = 0;  // ts[k] <= t < ts[k + 1], or the segment given
      if (segment >= 0 && static_cast<std::size_t>(segment) + 1 < n) {
        k = static_cast<std::size_t>(segment);
      } else {
        const auto upper = std::upper_bound(ts.begin(), ts.end(), t);
        k = static_cast<std::size_t>(upper - ts.begin()) - 1;
      }
      const double h = ts[k + 1] - ts[k];
      // Catmull-Rom slopes (one-sided at the ends, zero outside: the trajectory starts and
      // ends at rest only if its data do).
      const auto slope = [&](std::size_t i) -> Vector6d {
        if (i == 0) {
          return (ps[1] - ps[0]) / (ts[1] - ts[0]);
        }
        if (i == n - 1) {
          return (ps[n - 1] - ps[n - 2]) / (ts[n - 1] - ts[n - 2]);
        }
        return (ps[i + 1] - ps[i - 1]) / (ts[i + 1] - ts[i - 1]);
      };
      const Vector6d m0 = slope(k) * h;
      const Vector6d m1 = slope(k + 1) * h;
      const double s = (t - ts[k]) / h;
      const double s2 = s * s;
      const double s3 = s2 * s;
      const Vector6d value = (2 * s3 - 3 * s2 + 1) * ps[k] + (s3 - 2 * s2 + s) * m0 +
                             (-2 * s3 + 3 * s2) * ps[k + 1] + (s3 - s2) * m1;
      const Vector6d rate = ((6 * s2 - 6 * s) * ps[k] + (3 * s2 - 4 * s + 1) * m0 +
                             (-6 * s2 + 6 * s) * ps[k + 1] + (3 * s2 - 2 * s) * m1) /
                            h;
      const Vector6d accel =
          ((12 * s - 6) * ps[k] + (6 * s - 4) * m0 + (-12 * s + 6) * ps[k + 1] + (6 * s - 2) * m1) /
          (h * h);
      for (int i = 0; i < 6; ++i) {
        set_dof(motion, i, value(i), rate(i), accel(i));
      }
      break;
    }
  }
  return motion;
}

}  // namespace detail

}  // namespace tmbs::sim
