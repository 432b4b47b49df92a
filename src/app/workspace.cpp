// tmbs workspace's computation: the limits in force (each option over the configuration's),
// the data sheet at a pose and the constant-orientation slices with the volume.

#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tmbs/app/workspace.hpp"
#include "tmbs/io/units.hpp"

namespace tmbs::app {
namespace {

/// The force limits of the configuration's [limits] (none when it gives neither), or why the
/// workspace cannot use them; the messages name the force setting as `spelling` does.
Result<std::optional<ForceLimits>> configured_force(const ActuatorLimits& configured,
                                                    const Spelling& spelling) {
  if (!configured.min_force && !configured.max_force) {
    return std::optional<ForceLimits>();
  }
  if (!(configured.min_force && configured.max_force)) {
    return Error{fmt::format(
        "the configuration's [limits] gives only one of min_force and max_force: the force "
        "limits need both (or {})",
        spelling.usage(Setting::kForce))};
  }
  if (!(*configured.min_force <= 0.0 && *configured.max_force > 0.0)) {
    return Error{fmt::format(
        "the configuration's [limits] min_force = {} and max_force = {} lb: the workspace "
        "needs min_force <= 0 < max_force (a positive force pushes: the actuator extends "
        "against the load), or {}",
        *configured.min_force, *configured.max_force, spelling.usage(Setting::kForce))};
  }
  return std::optional<ForceLimits>(ForceLimits{*configured.min_force, *configured.max_force});
}

Result<WorkspaceLimits> resolve_limits(const Platform& platform, const WorkspaceSettings& options) {
  const Spelling& spelling = options.spelling;
  WorkspaceLimits limits;
  limits.stroke = platform.geometry.stroke;  // [geometry.stroke], or [limits]' two lengths
  // The configuration's [limits] first; each option below replaces its limit.
  limits.max_speed = platform.limits.max_speed;
  const Result<std::optional<ForceLimits>> force = configured_force(platform.limits, spelling);
  if (!force) {
    return force.error();
  }
  limits.force = *force;
  if (options.stroke) {
    if (!*options.stroke) {
      return options.stroke->error();
    }
    const std::array<double, 2>& pair = (*options.stroke)->values;
    if (!(pair[0] > 0.0 && pair[0] < pair[1])) {
      return Error{fmt::format("{} must be {} with 0 < MIN < MAX [in] (got {})",
                               spelling.name(Setting::kStroke), spelling.value(Setting::kStroke),
                               given_text(**options.stroke, spelling))};
    }
    limits.stroke = StrokeLimits{pair[0], pair[1]};
  }
  if (options.max_speed) {
    if (!(std::isfinite(*options.max_speed) && *options.max_speed > 0.0)) {
      return Error{fmt::format("{} must be a positive number [in/s] (got {})",
                               spelling.name(Setting::kMaxSpeed), *options.max_speed)};
    }
    limits.max_speed = *options.max_speed;
  }
  if (options.force) {
    if (!*options.force) {
      return options.force->error();
    }
    const std::array<double, 2>& pair = (*options.force)->values;
    if (!(pair[0] <= 0.0 && pair[1] > 0.0)) {
      return Error{fmt::format(
          "{} must be {} with MIN <= 0 < MAX [lb] (a positive force pushes: the actuator "
          "extends against the load; got {})",
          spelling.name(Setting::kForce), spelling.value(Setting::kForce),
          given_text(**options.force, spelling))};
    }
    limits.force = ForceLimits{pair[0], pair[1]};
  }
  if (!limits.stroke && !limits.max_speed && !limits.force) {
    return Error{
        fmt::format("no limits given: use {} [in], {} [in/s] or {} [lb], or give them in the "
                    "configuration's [limits] (or the stroke in [geometry.stroke])",
                    spelling.usage(Setting::kStroke), spelling.usage(Setting::kMaxSpeed),
                    spelling.usage(Setting::kForce))};
  }
  return limits;
}

/// What is wrong with the settings of the slices given the limits in force: slices without
/// stroke limits, or levels, rays, grid or cells without slices.
Result<void> check_slice_settings(const WorkspaceSettings& options, const WorkspaceLimits& limits) {
  const Spelling& spelling = options.spelling;
  if (options.slices && !limits.stroke) {
    return Error{fmt::format("{} needs stroke limits ({})", spelling.usage(Setting::kSlices),
                             spelling.usage(Setting::kStroke))};
  }
  if (options.levels && !options.slices) {
    return Error{fmt::format("{} gives the heights of the slices: give {} too",
                             spelling.name(Setting::kLevels), spelling.usage(Setting::kSlices))};
  }
  if (!options.slice_settings_given.empty() && !options.slices) {
    std::vector<std::string_view> names;
    for (const Setting setting : options.slice_settings_given) {
      names.push_back(spelling.name(setting));
    }
    return Error{fmt::format("{} shapes the slices and the volume: give {} too",
                             fmt::join(names, ", "), spelling.usage(Setting::kSlices))};
  }
  return success();
}

/// What is wrong with the counts of the slices: rays (even, 8..100000), grid (2..1000), cells
/// (even, 4..256).
Result<void> check_slice_counts(const WorkspaceSettings& options) {
  const Spelling& spelling = options.spelling;
  if (options.rays < 8 || options.rays > 100000 || options.rays % 2 != 0) {
    return Error{fmt::format("{} must be even, 8..100000 (got {})", spelling.name(Setting::kRays),
                             options.rays)};
  }
  if (options.grid < 2 || options.grid > 1000) {
    return Error{
        fmt::format("{} must be 2..1000 (got {})", spelling.name(Setting::kGrid), options.grid)};
  }
  if (options.cells < 4 || options.cells > 256 || options.cells % 2 != 0) {
    return Error{fmt::format("{} must be even, 4..256 (got {})", spelling.name(Setting::kCells),
                             options.cells)};
  }
  return success();
}

/// The slices of a checked sheet into `report`: X-Y at several heights (--levels, or five
/// across the heave excursion), X-Z and Y-Z through the pose, and the volume; or what is wrong
/// with the heights.
Result<void> trace_slices(const Geometry& geometry, const WorkspaceSettings& options,
                          WorkspaceReport& report) {
  const Spelling& spelling = options.spelling;
  const Sheet& sheet = report.sheet;
  std::vector<TracedSlice>& slices = report.slices;
  std::vector<double> levels;
  if (options.levels) {
    if (!*options.levels) {
      return options.levels->error();
    }
    if ((*options.levels)->size() > kMaxLevels) {
      return Error{
          fmt::format("{}: at most {} heights", spelling.name(Setting::kLevels), kMaxLevels)};
    }
    levels = **options.levels;
  } else {
    const Excursion& heave = sheet.excursion->dof[5];
    for (int k = 0; k < 5; ++k) {
      levels.push_back(heave.min + (k + 0.5) / 5.0 * (heave.max - heave.min));
    }
  }
  const Eigen::Vector3d& euler = sheet.pose.euler;
  const Eigen::Vector3d& offset = sheet.pose.offset;
  for (const double z : levels) {
    TracedSlice traced;
    traced.level = z;
    traced.slice =
        trace_slice(geometry, *sheet.limits.stroke, euler,
                    Eigen::Vector3d(offset.x(), offset.y(), z), SlicePlane::kXY, options.rays);
    traced.grid = slice_grid(geometry, *sheet.limits.stroke, euler, traced.slice, options.grid);
    slices.push_back(std::move(traced));
  }
  for (const SlicePlane plane : {SlicePlane::kXZ, SlicePlane::kYZ}) {
    TracedSlice traced;
    traced.level = plane == SlicePlane::kXZ ? offset.y() : offset.x();
    traced.slice = trace_slice(geometry, *sheet.limits.stroke, euler, offset, plane, options.rays);
    traced.grid = slice_grid(geometry, *sheet.limits.stroke, euler, traced.slice, options.grid);
    slices.push_back(std::move(traced));
  }
  report.volume = workspace_volume(geometry, *sheet.limits.stroke, euler, offset, options.cells);
  return success();
}

}  // namespace

Result<Sheet> workspace_sheet(const Platform& platform, const WorkspaceSettings& options) {
  const auto limits = resolve_limits(platform, options);
  if (!limits) {
    return limits.error();
  }
  Sheet sheet;
  sheet.limits = *limits;
  sheet.degrees = options.degrees;
  if (options.pose) {
    if (!*options.pose) {
      return options.pose->error();
    }
    Vector6d pose = **options.pose;
    io::pose_option_in_tmbs_units(std::span<double, 6>(pose.data(), 6), options.degrees,
                                  options.spelling.name(Setting::kPose),
                                  options.spelling.usage(Setting::kDegrees));
    sheet.pose = Pose::from_vector(pose);
  } else {
    sheet.pose = Pose::neutral();
  }
  if (!(platform.geometry.hgt + sheet.pose.offset.z() > 0.0)) {
    return Error{"the pose puts the platform origin at or below the base plane"};
  }
  if (auto slices = check_slice_settings(options, sheet.limits); !slices) {
    return slices.error();
  }
  return sheet;
}

Result<WorkspaceReport> compute_workspace(const Platform& platform,
                                          const WorkspaceSettings& options, Sheet checked) {
  const Spelling& spelling = options.spelling;
  if (auto counts = check_slice_counts(options); !counts) {
    return counts.error();
  }
  WorkspaceReport report;
  Sheet& sheet = report.sheet;
  sheet = std::move(checked);
  const Geometry& geometry = platform.geometry;
  const MassProperties& mass = platform.mass;
  if (sheet.limits.stroke) {
    sheet.excursion = excursions(geometry, *sheet.limits.stroke, sheet.pose);
    if (sheet.excursion->status == Status::kOutsideStroke) {
      return Error{fmt::format("the pose is outside the stroke {} .. {} in",
                               sheet.limits.stroke->min_length, sheet.limits.stroke->max_length)};
    }
    if (sheet.excursion->status != Status::kOk) {
      report.failure = fmt::format("the excursions failed: {}", describe(sheet.excursion->status));
      return report;
    }
  }
  if (sheet.limits.max_speed) {
    sheet.speed = speeds(geometry, sheet.pose, *sheet.limits.max_speed);
  }
  sheet.weight_lb = mass.mass_dynamics * mass.gravity;
  if (sheet.limits.force) {
    sheet.wrench =
        pure_wrenches(geometry, sheet.pose, *sheet.limits.force, mass.mass_dynamics, mass.gravity);
  }
  // Finite options can still overflow here (--force -1e308,1e308, --max-speed at a pose
  // 1e200 in away): a sheet is written only of finite numbers.
  if (sheet.speed && (sheet.speed->status != Status::kOk || !sheet.speed->speed.allFinite())) {
    report.failure = fmt::format(
        "the speeds are not finite numbers at this pose for {} in/s",
        spelling.given(Setting::kMaxSpeed, fmt::format("{:g}", *sheet.limits.max_speed)));
    return report;
  }
  if (sheet.wrench && sheet.wrench->status != Status::kSingularMatrix &&
      (!sheet.wrench->max.allFinite() || !sheet.wrench->min.allFinite() ||
       !std::isfinite(sheet.wrench->payload_lb))) {
    report.failure = fmt::format(
        "the forces and the payload are not finite numbers for {} lb at this pose",
        spelling.given(Setting::kForce,
                       spelling.pair(fmt::format("{:g}", sheet.limits.force->min_force),
                                     fmt::format("{:g}", sheet.limits.force->max_force))));
    return report;
  }
  // The slices: X-Y at several heights, X-Z and Y-Z through the pose, and the volume.
  if (options.slices) {
    if (auto traced = trace_slices(geometry, options, report); !traced) {
      return traced.error();
    }
  }

  return report;
}

Result<WorkspaceReport> compute_workspace(const Platform& platform,
                                          const WorkspaceSettings& settings) {
  Result<Sheet> sheet = workspace_sheet(platform, settings);
  if (!sheet) {
    return sheet.error();
  }
  return compute_workspace(platform, settings, std::move(*sheet));
}

}  // namespace tmbs::app
