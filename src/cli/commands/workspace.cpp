// tmbs workspace: the motion base's data sheet at a pose: the excursion of each degree of
// freedom within the actuator stroke, the speed the actuator rate limit allows (from S, report
// Eq 35-38), the largest pure forces and torques within the actuator force limits (the wrench
// map, Eq 11-15) and the payload that can be held; with --slices, constant-orientation slices,
// the workspace volume and the smallest cond S, drawn with --plot.

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/cli/units.hpp"
#include "tmbs/cli/workspace_report.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/workspace.hpp"

namespace tmbs::cli {
namespace {

using io::Cell;

Result<std::array<double, 2>> parse_pair(const std::string& text, std::string_view option) {
  std::array<double, 2> values{};
  if (auto parsed = io::parse_values(text, option, std::span<double>(values)); !parsed) {
    return parsed.error();
  }
  return values;
}

Result<WorkspaceLimits> resolve_limits(const Platform& platform, const WorkspaceOptions& options) {
  WorkspaceLimits limits;
  limits.stroke = platform.geometry.stroke;  // [geometry.stroke], or [limits]' two lengths
  // The configuration's [limits] first; each option below replaces its limit.
  const ActuatorLimits& configured = platform.limits;
  limits.max_speed = configured.max_speed;
  if (configured.min_force || configured.max_force) {
    if (!(configured.min_force && configured.max_force)) {
      return Error{
          "the configuration's [limits] gives only one of min_force and max_force: the force "
          "limits need both (or --force MIN,MAX)"};
    }
    if (!(*configured.min_force <= 0.0 && *configured.max_force > 0.0)) {
      return Error{fmt::format(
          "the configuration's [limits] min_force = {} and max_force = {} lb: the workspace "
          "needs min_force <= 0 < max_force (a positive force pushes: the actuator extends "
          "against the load), or --force MIN,MAX",
          *configured.min_force, *configured.max_force)};
    }
    limits.force = ForceLimits{*configured.min_force, *configured.max_force};
  }
  if (!options.stroke.empty()) {
    const auto pair = parse_pair(options.stroke, "--stroke");
    if (!pair) {
      return pair.error();
    }
    if (!((*pair)[0] > 0.0 && (*pair)[0] < (*pair)[1])) {
      return Error{
          fmt::format("--stroke must be MIN,MAX with 0 < MIN < MAX [in] (got {})", options.stroke)};
    }
    limits.stroke = StrokeLimits{(*pair)[0], (*pair)[1]};
  }
  if (options.max_speed) {
    if (!(std::isfinite(*options.max_speed) && *options.max_speed > 0.0)) {
      return Error{
          fmt::format("--max-speed must be a positive number [in/s] (got {})", *options.max_speed)};
    }
    limits.max_speed = *options.max_speed;
  }
  if (!options.force.empty()) {
    const auto pair = parse_pair(options.force, "--force");
    if (!pair) {
      return pair.error();
    }
    if (!((*pair)[0] <= 0.0 && (*pair)[1] > 0.0)) {
      return Error{fmt::format(
          "--force must be MIN,MAX with MIN <= 0 < MAX [lb] (a positive force pushes: the "
          "actuator extends against the load; got {})",
          options.force)};
    }
    limits.force = ForceLimits{(*pair)[0], (*pair)[1]};
  }
  if (!limits.stroke && !limits.max_speed && !limits.force) {
    return Error{
        "no limits given: use --stroke MIN,MAX [in], --max-speed V [in/s] or --force MIN,MAX "
        "[lb], or give them in the configuration's [limits] (or the stroke in [geometry.stroke])"};
  }
  return limits;
}

}  // namespace

Result<WorkspaceReport> compute_workspace(const Platform& platform,
                                          const WorkspaceOptions& options) {
  const auto limits = resolve_limits(platform, options);
  if (!limits) {
    return limits.error();
  }
  WorkspaceReport report;
  Sheet& sheet = report.sheet;
  sheet.limits = *limits;
  sheet.degrees = options.degrees;
  if (!options.pose.empty()) {
    auto parsed = io::parse_vector6(options.pose, "--pose");
    if (!parsed) {
      return Error{parsed.message()};
    }
    io::pose_option_in_tmbs_units(std::span<double, 6>(parsed->data(), 6), options.degrees,
                                  "--pose");
    sheet.pose = Pose::from_vector(*parsed);
  } else {
    sheet.pose = Pose::neutral();
  }
  const Geometry& geometry = platform.geometry;
  const MassProperties& mass = platform.mass;
  if (!(geometry.hgt + sheet.pose.offset.z() > 0.0)) {
    return Error{"the pose puts the platform origin at or below the base plane"};
  }
  if (options.slices && !sheet.limits.stroke) {
    return Error{"--slices needs stroke limits (--stroke MIN,MAX)"};
  }
  if (!options.levels.empty() && !options.slices) {
    return Error{"--levels gives the heights of the slices: give --slices too"};
  }
  if (!options.slice_settings_given.empty() && !options.slices) {
    return Error{fmt::format("{} shapes the slices and the volume: give --slices too",
                             fmt::join(options.slice_settings_given, ", "))};
  }
  if (!options.plot.empty()) {
    report.plot_format = picture_format_of(options.plot);
    if (report.plot_format != PictureFormat::kPng && report.plot_format != PictureFormat::kSvg) {
      return Error{fmt::format("--plot needs a .png or .svg file (got \"{}\")", options.plot)};
    }
  }
  if (options.rays < 8 || options.rays > 100000 || options.rays % 2 != 0) {
    return Error{fmt::format("--rays must be even, 8..100000 (got {})", options.rays)};
  }
  if (options.grid < 2 || options.grid > 1000) {
    return Error{fmt::format("--grid must be 2..1000 (got {})", options.grid)};
  }
  if (options.cells < 4 || options.cells > 256 || options.cells % 2 != 0) {
    return Error{fmt::format("--cells must be even, 4..256 (got {})", options.cells)};
  }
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
    report.failure =
        fmt::format("the speeds are not finite numbers at this pose for --max-speed {:g} in/s",
                    *sheet.limits.max_speed);
    return report;
  }
  if (sheet.wrench && sheet.wrench->status != Status::kSingularMatrix &&
      (!sheet.wrench->max.allFinite() || !sheet.wrench->min.allFinite() ||
       !std::isfinite(sheet.wrench->payload_lb))) {
    report.failure = fmt::format(
        "the forces and the payload are not finite numbers for --force {:g},{:g} lb at this pose",
        sheet.limits.force->min_force, sheet.limits.force->max_force);
    return report;
  }
  // The slices: X-Y at several heights, X-Z and Y-Z through the pose, and the volume.
  std::vector<TracedSlice>& slices = report.slices;
  if (options.slices) {
    std::vector<double> levels;
    if (!options.levels.empty()) {
      constexpr std::size_t kMaxLevels = 50;
      std::array<double, kMaxLevels> given{};
      const Result<std::size_t> count =
          io::parse_number_list(options.levels, "--levels", std::span<double>(given));
      if (!count) {
        return Error{count.message()};
      }
      if (*count > kMaxLevels) {
        return Error{fmt::format("--levels: at most {} heights", kMaxLevels)};
      }
      levels.assign(given.begin(), given.begin() + static_cast<std::ptrdiff_t>(*count));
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
      traced.slice =
          trace_slice(geometry, *sheet.limits.stroke, euler, offset, plane, options.rays);
      traced.grid = slice_grid(geometry, *sheet.limits.stroke, euler, traced.slice, options.grid);
      slices.push_back(std::move(traced));
    }
    report.volume = workspace_volume(geometry, *sheet.limits.stroke, euler, offset, options.cells);
  }

  return report;
}

namespace {

int run_workspace(const CommandContext& context, const WorkspaceOptions& options) {
  const Result<io::OutputFormat> format = choose_format(options.format);
  if (!format) {
    return usage_error("workspace", format.message());
  }
  // Text is the data sheet for people; with --columns, the table's columns named.
  Result<std::vector<std::size_t>> shown = choose_columns(
      "workspace", options.columns, options.slices ? slice_columns() : sheet_columns(), *format);
  if (!shown) {
    return usage_error("workspace", shown.message());
  }
  const Result<WorkspaceReport> computed = compute_workspace(context.platform, options);
  if (!computed) {
    return usage_error("workspace", computed.message());
  }
  if (!computed->failure.empty()) {
    tmbs::io::message("tmbs workspace: {}", computed->failure);
    return kExitSomeRowsFailed;
  }
  const Sheet& sheet = computed->sheet;
  const std::vector<TracedSlice>& slices = computed->slices;
  const WorkspaceVolume& volume = computed->volume;
  const std::optional<PictureFormat>& plot_format = computed->plot_format;
  // A singular wrench map, or force limits that cannot hold the platform: failed rows.
  const bool wrench_failed = sheet.wrench && payload_status(sheet) != "ok";
  if (*format == io::OutputFormat::kText && options.columns.empty()) {
    std::string text;
    print_sheet(text, sheet);
    if (options.slices) {
      print_slices(text, slices, volume);
    }
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) {
      io::note_write_failure(stdout, errno);
    }
  } else if (options.slices) {
    write_slice_table(slices, volume, *format, std::move(*shown));
  } else {
    write_sheet_table(sheet, *format, std::move(*shown));
  }
  // A failed write of the table or the text, with its reason.
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error("workspace", written.message());
  }
  if (plot_format) {
    const Vector6d q = sheet.pose.to_vector();
    // The slices need the stroke (checked with the options); the sheet shows what is given.
    const std::string script =
        options.slices
            ? slices_script(
                  slices, *plot_format,
                  fmt::format("Constant-orientation workspace, EUx {:.2f} EUy {:.2f} "
                              "EUz {:.2f} deg, stroke {:.1f} .. {:.1f} in",
                              q(0) * kDegPerRad, q(1) * kDegPerRad, q(2) * kDegPerRad,
                              sheet.limits.stroke->min_length, sheet.limits.stroke->max_length))
            : sheet_chart_script(sheet, *plot_format,
                                 fmt::format("The data sheet at EUx {:.2f} EUy {:.2f} EUz {:.2f} "
                                             "deg, X {:.2f} Y {:.2f} Z {:.2f} in",
                                             q(0) * kDegPerRad, q(1) * kDegPerRad,
                                             q(2) * kDegPerRad, q(3), q(4), q(5)));
    if (auto drawn = run_gnuplot(script, options.plot); !drawn) {
      tmbs::io::message("tmbs workspace: {}", drawn.message());
      return kExitSomeRowsFailed;
    }
  }
  // A slice whose centre is outside the workspace (or a failed volume) is a failed row.
  std::size_t failed_slices = 0;
  for (const TracedSlice& traced : slices) {
    failed_slices += traced.slice.status == Status::kOk ? 0 : 1;
  }
  if (failed_slices > 0) {
    tmbs::io::message(
        "tmbs workspace: {} of {} slices failed: their centre is outside the "
        "workspace (see --levels and --pose)",
        failed_slices, slices.size());
  }
  const bool volume_failed = options.slices && volume.status != Status::kOk;
  if (volume_failed) {
    tmbs::io::message("tmbs workspace: the volume failed: {}", describe(volume.status));
  }
  return wrench_failed || failed_slices > 0 || volume_failed ? kExitSomeRowsFailed : kExitOk;
}

constexpr const char* kWorkspaceExample = R"(
Examples:
  tmbs workspace --stroke 130,190 --max-speed 10 --force -50000,50000
  tmbs workspace --stroke 130,190 --slices --plot workspace.png
  tmbs workspace --stroke 130,190 --pose 0,0,0,0,0,10 --format json
Rows (CSV, JSON): dof EUx..Z with min, max [rad or in] and the limit that stops each (e.g.
"L3 max_length"), speed [rad/s or in/s] and the actuator at max_speed, force_min, force_max [lb
or in lb] with the platform's weight held and the actuator at its force limit, and
force_min_no_weight, force_max_no_weight about zero force (without the weight); then "payload"
[lb] in force_max, a failed row when it is not positive (the limits cannot hold the platform).
A positive actuator force pushes (the actuator extends against the load). With --slices
the rows are the slices (plane, level, area, its error, min cond S) and the volume. Limits
from the options, else the configuration. Exit status 0; 1 when the wrench map is singular, the
force limits cannot hold the platform or the plot fails; 2 for a usage error (no limits, a pose outside the stroke).)";

}  // namespace

void add_workspace_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<WorkspaceOptions>();
  auto* command = app.add_subcommand(
      "workspace",
      "The data sheet: excursions, speeds, forces and payload at a pose; slices and volume");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  command->add_option("--stroke", options->stroke, "MIN,MAX actuator length [in]");
  add_degrees_option(command, options->degrees);
  command->add_option("--max-speed", options->max_speed, "Largest actuator rate |LD| [in/s]");
  command->add_option("--force", options->force,
                      "MIN,MAX actuator force [lb] (positive pushes: the actuator extends against "
                      "the load, as hold's +15,735 lb at neutral)");
  command->add_flag("--slices", options->slices,
                    "Also constant-orientation slices (X-Y at --levels, X-Z, Y-Z) and the volume");
  command->add_option("--levels", options->levels,
                      "Z1,Z2,... heights of the X-Y slices [in] (default 5 across the heave "
                      "excursion)");
  CLI::Option* rays = command->add_option("--rays", options->rays, "Rays per slice (default 256)");
  CLI::Option* grid =
      command->add_option("--grid", options->grid, "Grid nodes per side of a slice (default 41)");
  CLI::Option* cells =
      command->add_option("--cells", options->cells,
                          "Cells per face of the cube whose centres the volume's rays pass "
                          "through (default 32: 6 x 32^2 rays)");
  command->add_option("--plot", options->plot,
                      "Contour plots of the slices (with --slices), else the data sheet as a "
                      "chart, FILE.png or FILE.svg");
  add_format_option(command, options->format);
  add_columns_option(command, options->columns);
  add_config_option(command, context);
  command->footer(kWorkspaceExample);
  command->callback([&context, options, rays, grid, cells] {
    for (const CLI::Option* given : {rays, grid, cells}) {
      if (given->count() > 0) {
        options->slice_settings_given.push_back(given->get_name());
      }
    }
    context.run = [options](const CommandContext& ctx) { return run_workspace(ctx, *options); };
  });
}

}  // namespace tmbs::cli
