#include "tmbs/workspace.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tmbs/jacobian.hpp"
#include "tmbs/kinematics.hpp"
#include "tmbs/statics.hpp"

namespace tmbs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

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

/// The farthest translation worth searching: beyond it no length can be within max_length.
double translation_range(const Geometry& geometry, const StrokeLimits& stroke,
                         const Eigen::Vector3d& offset) {
  return geometry.hgt + std::abs(stroke.max_length) +
         geometry.p_BoBi_B.colwise().norm().maxCoeff() +
         geometry.p_PoPi_P.colwise().norm().maxCoeff() + offset.norm() + 1.0;
}

double condition_at(const Geometry& geometry, const Pose& pose) {
  return condition_number(rate_matrix(geometry, actuator_state(geometry, pose)));
}

}  // namespace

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

Excursions excursions(const Geometry& geometry, const StrokeLimits& stroke, const Pose& pose) {
  Excursions result;
  const Vector6d start = pose.to_vector();
  if (!start.allFinite()) {
    result.status = Status::kNonFinite;
    return result;
  }
  if (!inside_workspace(geometry, stroke, pose)) {
    result.status = Status::kOutsideStroke;
    return result;
  }
  const double translation_max = translation_range(geometry, stroke, pose.offset);
  for (int k = 0; k < 6; ++k) {
    // An angle is searched over a half turn each way; an offset as far as a length can reach.
    const double t_max = k < 3 ? std::numbers::pi : translation_max;
    Excursion& excursion = result.dof[static_cast<std::size_t>(k)];
    for (const double sign : {1.0, -1.0}) {
      const PathLimit path =
          first_limit_along(geometry, stroke, start, sign * Vector6d::Unit(k), t_max);
      if (path.status != Status::kOk) {
        result.status = path.status;
        return result;
      }
      if (sign > 0.0) {
        excursion.max = start(k) + path.t;
        excursion.max_limit = path.hit;
      } else {
        excursion.min = start(k) - path.t;
        excursion.min_limit = path.hit;
      }
    }
  }
  return result;
}

Speeds speeds(const Geometry& geometry, const Pose& pose, double max_speed) {
  Speeds result;
  result.speed.setConstant(kNaN);
  if (!pose.to_vector().allFinite() || !std::isfinite(max_speed)) {
    result.status = Status::kNonFinite;
    return result;
  }
  if (!(max_speed > 0.0)) {
    result.status = Status::kInvalidArgument;
    return result;
  }
  const Matrix6d S = rate_matrix(geometry, actuator_state(geometry, pose));
  if (!S.allFinite()) {
    result.status = Status::kNonFinite;
    return result;
  }
  for (int k = 0; k < 6; ++k) {
    // A rate s of degree of freedom k alone gives L' = s S.col(k) (Eq 23).
    Eigen::Index actuator = 0;
    const double largest = S.col(k).cwiseAbs().maxCoeff(&actuator);
    const auto index = static_cast<std::size_t>(k);
    if (largest > 0.0) {
      result.speed(k) = max_speed / largest;
      result.limit[index] = {WorkspaceBound::kMaxSpeed, static_cast<int>(actuator)};
    } else {
      result.speed(k) = kInfinity;
      result.limit[index] = {WorkspaceBound::kNone, -1};
    }
  }
  return result;
}

PureWrenches pure_wrenches(const Geometry& geometry, const Pose& pose, const ForceLimits& limits,
                           double mass, double gravity) {
  PureWrenches result;
  result.max.setConstant(kNaN);
  result.min.setConstant(kNaN);
  result.force_per_unit.setConstant(kNaN);
  result.payload_lb = kNaN;
  if (!pose.to_vector().allFinite() || !std::isfinite(limits.min_force) ||
      !std::isfinite(limits.max_force) || !std::isfinite(mass) || !std::isfinite(gravity)) {
    result.status = Status::kNonFinite;
    return result;
  }
  if (!(limits.min_force <= limits.max_force)) {
    result.status = Status::kInvalidArgument;
    return result;
  }
  const Matrix6d W = wrench_matrix(geometry, actuator_state(geometry, pose));
  const Eigen::PartialPivLU<Matrix6d> lu(W);
  // W has the scale of S (Eq 35-38 are its transpose, rows permuted): the same threshold.
  if (!(lu.rcond() >= kMinReciprocalCondition)) {
    result.status = Status::kSingularMatrix;
    return result;
  }
  // W's rows are [force_B; torque_P]; the directions follow the degrees of freedom, torques
  // first.
  const Matrix6d W_inv = lu.inverse();
  result.force_per_unit << W_inv.rightCols<3>(), W_inv.leftCols<3>();
  for (int k = 0; k < 6; ++k) {
    // Q = f c with c = W^-1 e_k; each actuator bounds f from both sides.
    double upper = kInfinity;
    double lower = -kInfinity;
    LimitHit upper_hit;
    LimitHit lower_hit;
    bool feasible = true;
    for (int i = 0; i < kActuatorCount; ++i) {
      const double c = result.force_per_unit(i, k);
      if (c == 0.0) {
        feasible = feasible && limits.min_force <= 0.0 && 0.0 <= limits.max_force;
        continue;
      }
      const double at_max = limits.max_force / c;  // f at which Q_i = max_force
      const double at_min = limits.min_force / c;  // f at which Q_i = min_force
      const double high = c > 0.0 ? at_max : at_min;
      const double low = c > 0.0 ? at_min : at_max;
      if (high < upper) {
        upper = high;
        upper_hit = {c > 0.0 ? WorkspaceBound::kMaxForce : WorkspaceBound::kMinForce, i};
      }
      if (low > lower) {
        lower = low;
        lower_hit = {c > 0.0 ? WorkspaceBound::kMinForce : WorkspaceBound::kMaxForce, i};
      }
    }
    const auto index = static_cast<std::size_t>(k);
    if (feasible && lower <= upper) {
      result.max(k) = upper;
      result.min(k) = lower;
      result.max_limit[index] = upper_hit;
      result.min_limit[index] = lower_hit;
    }
  }
  // Holding a heavier platform at rest needs W Q = [0, 0, (m + m_p) g, 0, 0, 0] (Eq 12-15).
  result.payload_lb = result.max(5) - mass * gravity;
  result.payload_limit = result.max_limit[5];
  return result;
}

namespace {

/// The plane's two offset coordinates and the held one.
std::array<int, 3> plane_axes(SlicePlane plane) {
  switch (plane) {
    case SlicePlane::kXY:
      return {0, 1, 2};
    case SlicePlane::kXZ:
      return {0, 2, 1};
    case SlicePlane::kYZ:
      return {1, 2, 0};
  }
  return {0, 1, 2};
}

}  // namespace

Slice trace_slice(const Geometry& geometry, const StrokeLimits& stroke,
                  const Eigen::Vector3d& euler, const Eigen::Vector3d& center, SlicePlane plane,
                  int rays) {
  Slice slice;
  slice.plane = plane;
  slice.center = center;
  if (rays < 4 || rays % 2 != 0) {
    slice.status = Status::kInvalidArgument;
    return slice;
  }
  Vector6d start;
  start << euler, center;
  const auto axes = plane_axes(plane);
  const double t_max = translation_range(geometry, stroke, center);
  const auto count = static_cast<std::size_t>(rays);
  slice.angle.reserve(count);
  slice.radius.reserve(count);
  slice.limit.reserve(count);
  slice.boundary.reserve(count);
  double fine = 0.0;    // sum of r^2 over every ray
  double coarse = 0.0;  // over every other ray
  for (int j = 0; j < rays; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / rays;
    Vector6d direction = Vector6d::Zero();
    direction(3 + axes[0]) = std::cos(angle);
    direction(3 + axes[1]) = std::sin(angle);
    const PathIntervals path = inside_intervals_along(geometry, stroke, start, direction, t_max);
    if (path.status != Status::kOk || path.truncated) {
      slice.status = path.truncated ? Status::kNotConverged : path.status;
      return slice;
    }
    const double radius = path.leave[0];
    slice.angle.push_back(angle);
    slice.radius.push_back(radius);
    slice.limit.push_back(path.leave_limit[0]);
    slice.boundary.emplace_back(center(axes[0]) + radius * std::cos(angle),
                                center(axes[1]) + radius * std::sin(angle));
    double squares = 0.0;  // sum of leave^2 - enter^2 over the ray's inside stretches
    for (std::size_t k = 0; k < static_cast<std::size_t>(path.count); ++k) {
      squares += path.leave[k] * path.leave[k] - path.enter[k] * path.enter[k];
    }
    if (path.count > 1) {
      ++slice.hidden_rays;
    }
    fine += squares;
    if (j % 2 == 0) {
      coarse += squares;
    }
  }
  // The area: (1/2) the integral over the angle of r^2 summed over the inside stretches of
  // each ray (r_leave^2 - r_enter^2), by the periodic trapezoidal rule.
  slice.area = 0.5 * fine * (2.0 * std::numbers::pi / rays);
  const double coarse_area = 0.5 * coarse * (4.0 * std::numbers::pi / rays);
  slice.area_error = std::abs(slice.area - coarse_area);
  return slice;
}

SliceGrid slice_grid(const Geometry& geometry, const StrokeLimits& stroke,
                     const Eigen::Vector3d& euler, const Slice& slice, int nodes) {
  SliceGrid grid;
  grid.min_condition = kNaN;
  grid.min_condition_at.setConstant(kNaN);
  if (slice.status != Status::kOk || slice.boundary.empty() || nodes < 2) {
    return grid;
  }
  Eigen::Vector2d low = slice.boundary.front();
  Eigen::Vector2d high = low;
  for (const Eigen::Vector2d& point : slice.boundary) {
    low = low.cwiseMin(point);
    high = high.cwiseMax(point);
  }
  const Eigen::Vector2d pad = 0.02 * (high - low);
  low -= pad;
  high += pad;
  const auto axes = plane_axes(slice.plane);
  const auto count = static_cast<std::size_t>(nodes);
  grid.u.resize(count);
  grid.v.resize(count);
  for (int k = 0; k < nodes; ++k) {
    const double s = static_cast<double>(k) / (nodes - 1);
    grid.u[static_cast<std::size_t>(k)] = low(0) + s * (high(0) - low(0));
    grid.v[static_cast<std::size_t>(k)] = low(1) + s * (high(1) - low(1));
  }
  grid.condition.assign(count * count, kNaN);
  for (std::size_t row = 0; row < count; ++row) {
    for (std::size_t column = 0; column < count; ++column) {
      Pose pose{euler, slice.center};
      pose.offset(axes[0]) = grid.u[column];
      pose.offset(axes[1]) = grid.v[row];
      if (!inside_workspace(geometry, stroke, pose)) {
        continue;
      }
      const double condition = condition_at(geometry, pose);
      grid.condition[row * count + column] = condition;
      ++grid.inside_nodes;
      if (!(condition >= grid.min_condition)) {  // also replaces the initial NaN
        grid.min_condition = condition;
        grid.min_condition_at = pose.offset;
      }
    }
  }
  return grid;
}

namespace {

/// The solid angle seen from the centre of the part u' < u, v' < v of a cube face at unit
/// distance (signed by quadrant): its differences give a cell's exact solid angle.
double face_solid_angle(double u, double v) {
  return std::atan(u * v / std::sqrt(1.0 + u * u + v * v));
}

/// (1/3) sum (r_leave^3 - r_enter^3) dOmega over the directions through a cube's six faces, each
/// cut into cells x cells squares: one ray through each square's centre, weighted by its exact
/// solid angle (no poles, so the rule is as smooth as the boundary), with cond S sampled along
/// each ray when `volume` is given.
Status volume_sum(const Geometry& geometry, const StrokeLimits& stroke, const Vector6d& start,
                  const Eigen::Matrix3d& frame, int cells, double& sum, WorkspaceVolume* volume) {
  const double t_max = translation_range(geometry, stroke, start.tail<3>());
  const double h = 2.0 / cells;
  sum = 0.0;
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const double sign = face % 2 == 0 ? 1.0 : -1.0;
    for (int cell = 0; cell < cells * cells; ++cell) {
      const double u0 = -1.0 + (cell / cells) * h;
      const double v0 = -1.0 + (cell % cells) * h;
      const double weight = face_solid_angle(u0 + h, v0 + h) - face_solid_angle(u0, v0 + h) -
                            face_solid_angle(u0 + h, v0) + face_solid_angle(u0, v0);
      Eigen::Vector3d point;
      point(axis) = sign;
      point((axis + 1) % 3) = u0 + 0.5 * h;
      point((axis + 2) % 3) = v0 + 0.5 * h;
      Vector6d direction = Vector6d::Zero();
      direction.tail<3>() = frame * point.normalized();
      const PathIntervals path = inside_intervals_along(geometry, stroke, start, direction, t_max);
      if (path.status != Status::kOk || path.truncated) {
        return path.truncated ? Status::kNotConverged : path.status;
      }
      double cubes = 0.0;  // sum of leave^3 - enter^3 over the ray's inside stretches
      for (std::size_t k = 0; k < static_cast<std::size_t>(path.count); ++k) {
        cubes += path.leave[k] * path.leave[k] * path.leave[k] -
                 path.enter[k] * path.enter[k] * path.enter[k];
      }
      sum += cubes / 3.0 * weight;
      if (volume == nullptr) {
        continue;
      }
      ++volume->rays;
      if (path.count > 1) {
        ++volume->hidden_rays;
      }
      for (const double fraction : {0.25, 0.5, 0.75, 1.0}) {
        const Pose pose = Pose::from_vector(start + fraction * path.leave[0] * direction);
        const double condition = condition_at(geometry, pose);
        if (!(condition >= volume->min_condition)) {
          volume->min_condition = condition;
          volume->min_condition_at = pose.offset;
        }
        volume->max_condition = std::max(volume->max_condition, condition);
      }
    }
  }
  return Status::kOk;
}

}  // namespace

WorkspaceVolume workspace_volume(const Geometry& geometry, const StrokeLimits& stroke,
                                 const Eigen::Vector3d& euler, const Eigen::Vector3d& center,
                                 int cells) {
  WorkspaceVolume result;
  result.min_condition = kNaN;
  result.min_condition_at.setConstant(kNaN);
  if (cells < 2 || cells % 2 != 0) {
    result.status = Status::kInvalidArgument;
    return result;
  }
  Vector6d start;
  start << euler, center;
  // Two frames of directions (the cube along the axes, and turned by 0.6 rad about (1, 2, 3))
  // at two resolutions. The boundary's kinks (where the limiting actuator changes) make the
  // rule's error irregular, so the error stated is the change from half the cells plus the
  // spread between the frames.
  const std::array<Eigen::Matrix3d, 2> frames{
      Eigen::Matrix3d::Identity(),
      Eigen::AngleAxisd(0.6, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix()};
  // cond S at the centre itself, then along the rays.
  result.min_condition = condition_at(geometry, Pose::from_vector(start));
  result.min_condition_at = center;
  result.max_condition = result.min_condition;
  std::array<double, 2> fine{};
  std::array<double, 2> coarse{};
  for (std::size_t f = 0; f < frames.size() && result.status == Status::kOk; ++f) {
    result.status =
        volume_sum(geometry, stroke, start, frames[f], cells, fine[f], f == 0 ? &result : nullptr);
    if (result.status == Status::kOk) {
      result.status = volume_sum(geometry, stroke, start, frames[f], cells / 2, coarse[f], nullptr);
    }
  }
  if (result.status != Status::kOk) {
    result.volume = kNaN;
    result.volume_error = kNaN;
    return result;
  }
  result.volume = 0.5 * (fine[0] + fine[1]);
  result.volume_error =
      std::abs(result.volume - 0.5 * (coarse[0] + coarse[1])) + std::abs(fine[0] - fine[1]);
  return result;
}

}  // namespace tmbs
