#include "tmbs/workspace/workspace.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "workspace/workspace_internal.hpp"

namespace tmbs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Bracketing steps along one path are capped so that no input can loop for long; a straight
/// path meets a length bound at most twice per actuator, so honest paths take far fewer.
constexpr long kMaxBracketSteps = 10'000'000;

/// The smallest signed distance to a limit (>= 0 for the lengths and > 0 for the base plane
/// inside) and the limit it belongs to.
struct Margin {
  double value;
  LimitHit hit;
};

/// The margins of a pose to the stroke bounds and the base plane (lengths by Eq 6-9).
Margin margin_at(const Geometry& geometry, const StrokeLimits& stroke, const Vector6d& q) {
  const Vector6d length = actuator_lengths(geometry, Pose::from_vector(q));
  // The base plane first: at a tie with a length bound (both zero) the pose is outside.
  Margin margin{geometry.hgt + q(5), {WorkspaceBound::kBasePlane, -1}};
  for (int i = 0; i < kActuatorCount; ++i) {
    const double to_min = length(i) - stroke.min_length;
    const double to_max = stroke.max_length - length(i);
    if (!std::isfinite(to_min) || !std::isfinite(to_max)) {
      return {kNaN, {WorkspaceBound::kNone, -1}};
    }
    if (to_min < margin.value) {
      margin = {to_min, {WorkspaceBound::kMinLength, i}};
    }
    if (to_max < margin.value) {
      margin = {to_max, {WorkspaceBound::kMaxLength, i}};
    }
  }
  return margin;
}

/// Inside: every length within the stroke (bounds included), the origin above the base.
bool is_inside(const Margin& margin) {
  if (margin.hit.bound == WorkspaceBound::kBasePlane) {
    return margin.value > 0.0;
  }
  return margin.value >= 0.0;
}

/// A bound on |d L_i / dt| and |d(HGT + Z)/dt| along pose(t) = start + t direction: a unit
/// Euler-angle rate turns the platform at unit angular velocity, moving Pp_i by at most |Pp_i|.
double lipschitz_bound(const Geometry& geometry, const Vector6d& direction) {
  const double lever = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  return direction.head<3>().cwiseAbs().sum() * lever + direction.tail<3>().norm();
}

}  // namespace

namespace detail {

double translation_range(const Geometry& geometry, const StrokeLimits& stroke,
                         const Eigen::Vector3d& offset) {
  return geometry.hgt + std::abs(stroke.max_length) +
         geometry.p_BoBi_B.colwise().norm().maxCoeff() +
         geometry.p_PoPi_P.colwise().norm().maxCoeff() + offset.norm() + 1.0;
}

double condition_at(const Geometry& geometry, const Pose& pose) {
  return condition_number(rate_matrix(geometry, actuator_state(geometry, pose)));
}

}  // namespace detail

using detail::translation_range;

const char* bound_name(WorkspaceBound bound) {
  switch (bound) {
    case WorkspaceBound::kNone:
      return "none";
    case WorkspaceBound::kMinLength:
      return "min_length";
    case WorkspaceBound::kMaxLength:
      return "max_length";
    case WorkspaceBound::kBasePlane:
      return "base_plane";
    case WorkspaceBound::kSearchRange:
      return "search_range";
    case WorkspaceBound::kMaxSpeed:
      return "max_speed";
    case WorkspaceBound::kMinForce:
      return "min_force";
    case WorkspaceBound::kMaxForce:
      return "max_force";
  }
  return "unknown";
}

bool inside_workspace(const Geometry& geometry, const StrokeLimits& stroke, const Pose& pose) {
  return is_inside(margin_at(geometry, stroke, pose.to_vector()));
}

namespace {

/// Where a path changes between inside and outside.
struct Crossing {
  Status status = Status::kOk;  // kOk; kNonFinite; kNotConverged (the step cap)
  bool found = false;           // false: no change up to t_max
  double before = 0.0;          // the last t in the starting state (within the tolerance)
  double after = 0.0;           // the first t in the other state
  Margin margin_after{};        // the margin at `after` (its limit, when leaving)
};

/// Brackets and bisects the next change of state along start + t direction after t_from.
/// Inside, no limit is reached within margin / lipschitz; outside, the most violated limit
/// needs |margin| / lipschitz to be met again: stepping by that (never less than
/// kMinBracketStep) steps over no change.
Crossing next_crossing(const Geometry& geometry, const StrokeLimits& stroke, const Vector6d& start,
                       const Vector6d& direction, double lipschitz, double t_from, Margin margin,
                       double t_max) {
  Crossing crossing;
  const bool inside = is_inside(margin);
  double t_same = t_from;
  double t_other = kNaN;
  for (long step = 0; step < kMaxBracketSteps; ++step) {
    if (t_same >= t_max) {
      crossing.before = t_max;
      return crossing;
    }
    const double t_next =
        std::min(t_same + std::max(std::abs(margin.value) / lipschitz, kMinBracketStep), t_max);
    const Margin next = margin_at(geometry, stroke, start + t_next * direction);
    if (!std::isfinite(next.value)) {
      crossing.status = Status::kNonFinite;
      return crossing;
    }
    if (is_inside(next) != inside) {
      t_other = t_next;
      crossing.margin_after = next;
      break;
    }
    t_same = t_next;
    margin = next;
  }
  if (std::isnan(t_other)) {
    crossing.status = Status::kNotConverged;
    crossing.before = t_same;
    return crossing;
  }
  while (t_other - t_same > kWorkspaceTolerance) {
    const double t_mid = 0.5 * (t_same + t_other);
    if (t_mid <= t_same || t_mid >= t_other) {
      break;  // the bracket is down to adjacent doubles
    }
    const Margin mid = margin_at(geometry, stroke, start + t_mid * direction);
    if (is_inside(mid) == inside) {
      t_same = t_mid;
    } else {
      t_other = t_mid;
      crossing.margin_after = mid;
    }
  }
  crossing.found = true;
  crossing.before = t_same;
  crossing.after = t_other;
  return crossing;
}

/// The checks every path search starts with: finite arguments and a start inside.
Status check_path(const Geometry& geometry, const StrokeLimits& stroke, const Vector6d& start,
                  const Vector6d& direction, double t_max, Margin& margin) {
  if (!start.allFinite() || !direction.allFinite() || !std::isfinite(t_max) || !(t_max > 0.0)) {
    return Status::kNonFinite;
  }
  margin = margin_at(geometry, stroke, start);
  if (!std::isfinite(margin.value)) {
    return Status::kNonFinite;
  }
  return is_inside(margin) ? Status::kOk : Status::kOutsideStroke;
}

}  // namespace

PathLimit first_limit_along(const Geometry& geometry, const StrokeLimits& stroke,
                            const Vector6d& start, const Vector6d& direction, double t_max) {
  PathLimit result;
  Margin margin{};
  result.status = check_path(geometry, stroke, start, direction, t_max, margin);
  if (result.status != Status::kOk) {
    result.hit = margin.hit;
    return result;
  }
  const double lipschitz = lipschitz_bound(geometry, direction);
  if (!(lipschitz > 0.0)) {  // a zero direction never moves
    result.t = t_max;
    result.hit = {WorkspaceBound::kSearchRange, -1};
    return result;
  }
  const Crossing exit =
      next_crossing(geometry, stroke, start, direction, lipschitz, 0.0, margin, t_max);
  result.status = exit.status;
  result.t = exit.before;
  result.hit = exit.found ? exit.margin_after.hit : LimitHit{WorkspaceBound::kSearchRange, -1};
  return result;
}

PathIntervals inside_intervals_along(const Geometry& geometry, const StrokeLimits& stroke,
                                     const Vector6d& start, const Vector6d& direction,
                                     double t_max) {
  PathIntervals result;
  Margin margin{};
  result.status = check_path(geometry, stroke, start, direction, t_max, margin);
  if (result.status != Status::kOk) {
    return result;
  }
  const double lipschitz = lipschitz_bound(geometry, direction);
  result.count = 1;
  result.enter[0] = 0.0;
  result.leave[0] = t_max;
  if (!(lipschitz > 0.0)) {
    return result;
  }
  double t = 0.0;
  for (;;) {
    const auto k = static_cast<std::size_t>(result.count - 1);
    // Leave the interval ...
    const Crossing exit =
        next_crossing(geometry, stroke, start, direction, lipschitz, t, margin, t_max);
    if (exit.status != Status::kOk) {
      result.status = exit.status;
      return result;
    }
    result.leave[k] = exit.before;
    result.leave_limit[k] =
        exit.found ? exit.margin_after.hit : LimitHit{WorkspaceBound::kSearchRange, -1};
    if (!exit.found) {
      return result;
    }
    // ... and find the next one, if any.
    const Crossing entry = next_crossing(geometry, stroke, start, direction, lipschitz, exit.after,
                                         exit.margin_after, t_max);
    if (entry.status != Status::kOk) {
      result.status = entry.status;
      return result;
    }
    if (!entry.found) {
      return result;
    }
    if (result.count == kMaxPathIntervals) {
      result.truncated = true;
      return result;
    }
    ++result.count;
    result.enter[k + 1] = entry.after;
    result.leave[k + 1] = t_max;
    t = entry.after;
    margin = margin_at(geometry, stroke, start + t * direction);
  }
}

}  // namespace tmbs
