// Workspace slices (boundary curves and grids in a plane) and the workspace volume.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/workspace/workspace.hpp"
#include "workspace/workspace_internal.hpp"

namespace tmbs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

using detail::condition_at;
using detail::translation_range;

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
