// tmbs workspace: the motion base's data sheet at a pose: the excursion of each degree of
// freedom within the actuator stroke, the speed the actuator rate limit allows (from S, report
// Eq 35-38), the largest pure forces and torques within the actuator force limits (the wrench
// map, Eq 11-15) and the payload that can be held; with --slices, constant-orientation slices,
// the workspace volume and the smallest cond S, drawn with --plot.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/workspace.hpp"

namespace tmbs::cli {
namespace {

using io::Cell;
using io::Column;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kMetrePerInch = 0.0254;
constexpr double kNewtonPerPound = 4.4482216152605;              // lbf
constexpr double kNewtonMetrePerInchPound = 0.1129848290276167;  // lbf in
constexpr double kCubicMetrePerCubicInch = 0.0254 * 0.0254 * 0.0254;
constexpr double kSquareMetrePerSquareInch = 0.0254 * 0.0254;
constexpr std::array<const char*, 6> kDofNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
constexpr std::array<const char*, 6> kDofWords = {"roll", "pitch", "yaw", "surge", "sway", "heave"};

struct WorkspaceOptions {
  std::string pose;
  std::string stroke;
  std::string force;
  std::optional<double> max_speed;
  bool slices = false;
  std::string levels;
  int rays = 256;
  int grid = 41;
  int cells = 32;
  std::string plot;
  std::string format = "auto";
};

/// The limits in force: each from its option, else from the configuration.
struct Limits {
  std::optional<StrokeLimits> stroke;
  std::optional<double> max_speed;  // [in/s]
  std::optional<ForceLimits> force;
};

Result<std::array<double, 2>> parse_pair(const std::string& text, std::string_view option) {
  std::array<double, 2> values{};
  if (auto parsed = io::parse_values(text, option, std::span<double>(values)); !parsed) {
    return parsed.error();
  }
  return values;
}

Result<Limits> resolve_limits(const CommandContext& context, const WorkspaceOptions& options) {
  Limits limits;
  const Platform& platform = context.platform;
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
          "needs min_force <= 0 < max_force (compression negative), or --force MIN,MAX",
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
          "--force must be MIN,MAX with MIN <= 0 < MAX [lb] (compression negative; got {})",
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

std::string limit_text(const LimitHit& hit) {
  if (hit.actuator >= 0) {
    return fmt::format("L{} {}", hit.actuator + 1, bound_name(hit.bound));
  }
  if (hit.bound == WorkspaceBound::kNone) {
    return "";
  }
  return bound_name(hit.bound);
}

/// Everything computed at the pose.
struct Sheet {
  Pose pose;
  Limits limits;
  std::optional<Excursions> excursion;
  std::optional<Speeds> speed;
  std::optional<PureWrenches> wrench;
  double weight_lb = 0.0;  // the platform's weight, mass_dynamics * gravity [lb]
};

std::vector<Column> sheet_columns() {
  return {{"dof", ""},
          {"unit", ""},
          {"min", "", 6},
          {"max", "", 6},
          {"min_limit", ""},
          {"max_limit", ""},
          {"speed", "", 6},
          {"speed_unit", ""},
          {"speed_limit", ""},
          {"force_min", "", 3},
          {"force_max", "", 3},
          {"force_unit", ""},
          {"force_min_limit", ""},
          {"force_max_limit", ""},
          {"status", ""}};
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The rows of the table (CSV and JSON): one per degree of freedom, then the payload.
int write_sheet_table(const Sheet& sheet, io::OutputFormat format) {
  io::TableWriter writer(stdout, format, sheet_columns());
  std::vector<std::string> texts;  // the limit texts, alive until each row is written
  for (int k = 0; k < 6; ++k) {
    const auto index = static_cast<std::size_t>(k);
    const bool angle = k < 3;
    texts.clear();
    texts.reserve(5);
    std::vector<Cell> cells;
    cells.emplace_back(std::string_view(kDofNames[index]));
    cells.emplace_back(std::string_view(angle ? "rad" : "in"));
    if (sheet.excursion) {
      const Excursion& e = sheet.excursion->dof[index];
      texts.push_back(limit_text(e.min_limit));
      texts.push_back(limit_text(e.max_limit));
      cells.emplace_back(e.min);
      cells.emplace_back(e.max);
      cells.emplace_back(std::string_view(texts[0]));
      cells.emplace_back(std::string_view(texts[1]));
    } else {
      cells.insert(cells.end(), {kNaN, kNaN, std::string_view(""), std::string_view("")});
    }
    if (sheet.speed) {
      texts.push_back(limit_text(sheet.speed->limit[index]));
      cells.emplace_back(sheet.speed->speed(k));
      cells.emplace_back(std::string_view(angle ? "rad/s" : "in/s"));
      cells.emplace_back(std::string_view(texts.back()));
    } else {
      cells.insert(cells.end(), {kNaN, std::string_view(""), std::string_view("")});
    }
    if (sheet.wrench) {
      texts.push_back(limit_text(sheet.wrench->min_limit[index]));
      texts.push_back(limit_text(sheet.wrench->max_limit[index]));
      cells.emplace_back(sheet.wrench->min(k));
      cells.emplace_back(sheet.wrench->max(k));
      cells.emplace_back(std::string_view(angle ? "in lb" : "lb"));
      cells.emplace_back(std::string_view(texts[texts.size() - 2]));
      cells.emplace_back(std::string_view(texts.back()));
    } else {
      cells.insert(cells.end(),
                   {kNaN, kNaN, std::string_view(""), std::string_view(""), std::string_view("")});
    }
    const bool singular = sheet.wrench && sheet.wrench->status != Status::kOk;
    cells.emplace_back(std::string_view(singular ? "singular wrench map" : "ok"));
    writer.write_row(cells);
  }
  if (sheet.wrench) {
    const std::string limit = limit_text(sheet.wrench->payload_limit);
    const bool ok = sheet.wrench->status == Status::kOk;
    writer.write_row({std::string_view("payload"), std::string_view("lb"), kNaN, kNaN,
                      std::string_view(""), std::string_view(""), kNaN, std::string_view(""),
                      std::string_view(""), kNaN, sheet.wrench->payload_lb, std::string_view("lb"),
                      std::string_view(""), std::string_view(limit),
                      std::string_view(ok ? "ok" : "singular wrench map")});
  }
  writer.finish();
  return std::ferror(stdout) ? kExitUsage : kExitOk;
}

/// Rows of cells as text, each column padded to its widest cell.
void append_aligned(std::string& text, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) {
      widths[c] = std::max(widths[c], row[c].size());
    }
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) {
        line.append(widths[c] - row[c].size() + 2, ' ');
      }
    }
    text += line;
    text += '\n';
  }
}

/// The data sheet for people: in, deg, in/s, deg/s, lb, with SI beside.
void print_sheet(std::string& text, const Sheet& sheet) {
  auto out = std::back_inserter(text);
  const Vector6d q = sheet.pose.to_vector();
  fmt::format_to(out,
                 "Motion base data sheet at the pose EUx {:.3f}, EUy {:.3f}, EUz {:.3f} deg, "
                 "X {:.3f}, Y {:.3f}, Z {:.3f} in\n",
                 q(0) * kDegPerRad, q(1) * kDegPerRad, q(2) * kDegPerRad, q(3), q(4), q(5));
  text += "Limits:";
  if (sheet.limits.stroke) {
    fmt::format_to(out, " stroke {:.2f} .. {:.2f} in ({:.4f} .. {:.4f} m);",
                   sheet.limits.stroke->min_length, sheet.limits.stroke->max_length,
                   sheet.limits.stroke->min_length * kMetrePerInch,
                   sheet.limits.stroke->max_length * kMetrePerInch);
  }
  if (sheet.limits.max_speed) {
    fmt::format_to(out, " actuator speed {:.2f} in/s ({:.4f} m/s);", *sheet.limits.max_speed,
                   *sheet.limits.max_speed * kMetrePerInch);
  }
  if (sheet.limits.force) {
    fmt::format_to(out, " actuator force {:.0f} .. {:.0f} lb ({:.2f} .. {:.2f} kN);",
                   sheet.limits.force->min_force, sheet.limits.force->max_force,
                   sheet.limits.force->min_force * kNewtonPerPound / 1000.0,
                   sheet.limits.force->max_force * kNewtonPerPound / 1000.0);
  }
  text.back() = '\n';
  text += '\n';
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"degree", "excursion -", "(SI)", "stopped by", "excursion +", "(SI)",
                  "stopped by", "speed", "(SI)", "force/torque +/-", "(SI)"});
  for (int k = 0; k < 6; ++k) {
    const auto index = static_cast<std::size_t>(k);
    const bool angle = k < 3;
    std::vector<std::string> row;
    row.push_back(fmt::format("{} {}", kDofWords[index], kDofNames[index]));
    if (sheet.excursion) {
      const Excursion& e = sheet.excursion->dof[index];
      for (const auto& [value, hit] :
           {std::pair{e.min, e.min_limit}, std::pair{e.max, e.max_limit}}) {
        row.push_back(angle ? fmt::format("{:+.3f} deg", value * kDegPerRad)
                            : fmt::format("{:+.3f} in", value));
        row.push_back(angle ? fmt::format("{:+.5f} rad", value)
                            : fmt::format("{:+.4f} m", value * kMetrePerInch));
        row.push_back(limit_text(hit));
      }
    } else {
      row.insert(row.end(), {"-", "", "", "-", "", ""});
    }
    if (sheet.speed) {
      const double v = sheet.speed->speed(k);
      row.push_back(angle ? fmt::format("{:.2f} deg/s", v * kDegPerRad)
                          : fmt::format("{:.2f} in/s", v));
      row.push_back(angle ? fmt::format("{:.4f} rad/s", v)
                          : fmt::format("{:.4f} m/s", v * kMetrePerInch));
    } else {
      row.insert(row.end(), {"-", ""});
    }
    if (sheet.wrench && sheet.wrench->status == Status::kOk) {
      const double lo = sheet.wrench->min(k);
      const double hi = sheet.wrench->max(k);
      row.push_back(angle ? fmt::format("{:.0f} .. {:.0f} in lb", lo, hi)
                          : fmt::format("{:.0f} .. {:.0f} lb", lo, hi));
      row.push_back(angle ? fmt::format("{:.1f} .. {:.1f} kN m",
                                        lo * kNewtonMetrePerInchPound / 1000.0,
                                        hi * kNewtonMetrePerInchPound / 1000.0)
                          : fmt::format("{:.1f} .. {:.1f} kN", lo * kNewtonPerPound / 1000.0,
                                        hi * kNewtonPerPound / 1000.0));
    } else {
      row.push_back(sheet.wrench ? "singular wrench map" : "-");
    }
    rows.push_back(std::move(row));
  }
  append_aligned(text, rows);
  if (sheet.wrench && sheet.wrench->status == Status::kOk) {
    const double payload = sheet.wrench->payload_lb;
    fmt::format_to(out,
                   "\nPayload held at rest: {:.0f} lb ({:.2f} kN) beyond the platform's own "
                   "{:.0f} lb ({}).\n",
                   payload, payload * kNewtonPerPound / 1000.0, sheet.weight_lb,
                   limit_text(sheet.wrench->payload_limit));
  }
  text +=
      "\nEach degree of freedom alone from the pose: excursions to 1e-9 rad or in with the "
      "actuator and\nbound that stops them; speeds with every |LD_i| within the actuator speed "
      "(angular rates\nabout the platform's axes); the largest pure torque or force within the "
      "actuator forces.\n";
}

/// A slice with its grid, for the table, the text and the plot.
struct TracedSlice {
  Slice slice;
  SliceGrid grid;
  double level = 0.0;
};

const char* plane_name(SlicePlane plane) {
  switch (plane) {
    case SlicePlane::kXY:
      return "XY";
    case SlicePlane::kXZ:
      return "XZ";
    case SlicePlane::kYZ:
      return "YZ";
  }
  return "?";
}

std::array<const char*, 3> plane_axis_names(SlicePlane plane) {
  switch (plane) {
    case SlicePlane::kXY:
      return {"X", "Y", "Z"};
    case SlicePlane::kXZ:
      return {"X", "Z", "Y"};
    case SlicePlane::kYZ:
      return {"Y", "Z", "X"};
  }
  return {"X", "Y", "Z"};
}

std::vector<Column> slice_columns() {
  return {{"plane", ""},           {"level", "in", 3},      {"size", "", 3},
          {"size_error", "", 3},   {"size_unit", ""},       {"min_cond_S", "", 4},
          {"min_cond_X", "in", 3}, {"min_cond_Y", "in", 3}, {"min_cond_Z", "in", 3},
          {"samples", ""},         {"status", ""}};
}

int write_slice_table(std::span<const TracedSlice> slices, const WorkspaceVolume& volume,
                      io::OutputFormat format) {
  io::TableWriter writer(stdout, format, slice_columns());
  for (const TracedSlice& traced : slices) {
    const bool ok = traced.slice.status == Status::kOk;
    writer.write_row({std::string_view(plane_name(traced.slice.plane)), traced.level,
                      ok ? traced.slice.area : kNaN, ok ? traced.slice.area_error : kNaN,
                      std::string_view("in^2"), traced.grid.min_condition,
                      traced.grid.min_condition_at.x(), traced.grid.min_condition_at.y(),
                      traced.grid.min_condition_at.z(),
                      static_cast<long long>(traced.grid.inside_nodes),
                      std::string_view(ok ? "ok" : "centre outside the workspace")});
  }
  const bool ok = volume.status == Status::kOk;
  writer.write_row({std::string_view("volume"), kNaN, volume.volume, volume.volume_error,
                    std::string_view("in^3"), volume.min_condition, volume.min_condition_at.x(),
                    volume.min_condition_at.y(), volume.min_condition_at.z(),
                    static_cast<long long>(volume.rays),
                    ok ? std::string_view("ok") : describe(volume.status)});
  writer.finish();
  return std::ferror(stdout) ? kExitUsage : kExitOk;
}

void print_slices(std::string& text, std::span<const TracedSlice> slices,
                  const WorkspaceVolume& volume) {
  auto out = std::back_inserter(text);
  text += "\nConstant-orientation slices (boundary by bisection along rays from the centre):\n";
  fmt::format_to(out, "{:<14} {:<40} {:<18} {}\n", "slice", "area", "min cond S", "at X, Y, Z");
  for (const TracedSlice& traced : slices) {
    const auto axes = plane_axis_names(traced.slice.plane);
    const std::string name =
        fmt::format("{} {} = {:.2f}", plane_name(traced.slice.plane), axes[2], traced.level);
    if (traced.slice.status != Status::kOk) {
      fmt::format_to(out, "{:<14} centre outside the workspace\n", name);
      continue;
    }
    fmt::format_to(
        out, "{:<14} {:<40} {:<18.4f} {:.2f}, {:.2f}, {:.2f} in\n", name,
        fmt::format("{:.1f} +/- {:.1f} in^2 ({:.4f} m^2)", traced.slice.area,
                    traced.slice.area_error, traced.slice.area * kSquareMetrePerSquareInch),
        traced.grid.min_condition, traced.grid.min_condition_at.x(),
        traced.grid.min_condition_at.y(), traced.grid.min_condition_at.z());
  }
  if (volume.status == Status::kOk) {
    fmt::format_to(out,
                   "\nVolume at this orientation: {:.0f} +/- {:.0f} in^3 ({:.4f} +/- {:.4f} m^3), "
                   "from {} rays;\ncond S over its sampled points {:.4f} (at {:.2f}, {:.2f}, "
                   "{:.2f} in) .. {:.4f}.\n",
                   volume.volume, volume.volume_error, volume.volume * kCubicMetrePerCubicInch,
                   volume.volume_error * kCubicMetrePerCubicInch, volume.rays, volume.min_condition,
                   volume.min_condition_at.x(), volume.min_condition_at.y(),
                   volume.min_condition_at.z(), volume.max_condition);
  } else {
    fmt::format_to(out, "\nVolume: {}\n", describe(volume.status));
  }
}

/// The contour plots of cond S over each slice with its traced boundary.
std::string slices_script(std::span<const TracedSlice> slices, PictureFormat format,
                          const std::string& output, const std::string& title) {
  const int columns = slices.size() > 4 ? 3 : 2;
  const int rows = static_cast<int>((slices.size() + static_cast<std::size_t>(columns) - 1) /
                                    static_cast<std::size_t>(columns));
  std::string script = gnuplot_terminal(format, 420 * columns, 380 * rows + 40);
  auto out = std::back_inserter(script);
  fmt::format_to(out, "set output {}\n", gnuplot_single_quoted(output));
  std::size_t n = 0;
  for (const TracedSlice& traced : slices) {
    ++n;
    fmt::format_to(out, "$boundary{} << EOD\n", n);
    for (const Eigen::Vector2d& point : traced.slice.boundary) {
      fmt::format_to(out, "{:.6f} {:.6f}\n", point.x(), point.y());
    }
    if (!traced.slice.boundary.empty()) {
      fmt::format_to(out, "{:.6f} {:.6f}\n", traced.slice.boundary.front().x(),
                     traced.slice.boundary.front().y());
    }
    fmt::format_to(out, "EOD\n$grid{} << EOD\n", n);
    const std::size_t count = traced.grid.u.size();
    for (std::size_t row = 0; row < traced.grid.v.size(); ++row) {
      for (std::size_t column = 0; column < count; ++column) {
        const double c = traced.grid.condition[row * count + column];
        if (std::isnan(c)) {
          fmt::format_to(out, "{:.6f} {:.6f} NaN\n", traced.grid.u[column], traced.grid.v[row]);
        } else {
          fmt::format_to(out, "{:.6f} {:.6f} {:.6f}\n", traced.grid.u[column], traced.grid.v[row],
                         c);
        }
      }
      script += "\n";
    }
    script += "EOD\n";
  }
  // Contour lines of cond S, computed by gnuplot into tables before the plots.
  script += "set contour base\nunset surface\nset cntrparam levels auto 8\nset view map\n";
  for (std::size_t k = 1; k <= slices.size(); ++k) {
    fmt::format_to(out, "set table $contour{}\nsplot $grid{} using 1:2:3 with lines\nunset table\n",
                   k, k);
  }
  script +=
      "unset contour\nset surface\nset size ratio -1\nset key bottom right font ',8'\n"
      "set palette defined (0 '#1a9850', 0.5 '#fee08b', 1 '#d73027')\nset cblabel 'cond S'\n"
      "set grid front\n";
  fmt::format_to(out, "set multiplot layout {},{} title {} noenhanced\n", rows, columns,
                 gnuplot_single_quoted(title));
  n = 0;
  for (const TracedSlice& traced : slices) {
    ++n;
    const auto axes = plane_axis_names(traced.slice.plane);
    fmt::format_to(out,
                   "set title '{} slice, {} = {:.2f} in' noenhanced\nset xlabel '{} [in]'\n"
                   "set ylabel '{} [in]'\n",
                   plane_name(traced.slice.plane), axes[2], traced.level, axes[0], axes[1]);
    fmt::format_to(out,
                   "plot $grid{0} using 1:2:3 with image notitle, $contour{0} using 1:2 with "
                   "lines lc rgb '#333333' lw 1 title 'cond S contours', $boundary{0} using 1:2 "
                   "with lines lc rgb 'black' lw 2 title 'boundary'\n",
                   n);
  }
  script += "unset multiplot\nset output\n";
  return script;
}

int run_workspace(const CommandContext& context, const WorkspaceOptions& options) {
  const Result<io::OutputFormat> format = choose_format(options.format);
  if (!format) {
    return usage_error("workspace", format.message());
  }
  const auto limits = resolve_limits(context, options);
  if (!limits) {
    return usage_error("workspace", limits.message());
  }
  Sheet sheet;
  sheet.limits = *limits;
  if (!options.pose.empty()) {
    auto parsed = io::parse_vector6(options.pose, "--pose");
    if (!parsed) {
      return usage_error("workspace", parsed.message());
    }
    sheet.pose = Pose::from_vector(*parsed);
  } else {
    sheet.pose = Pose::neutral();
  }
  const Geometry& geometry = context.platform.geometry;
  const MassProperties& mass = context.platform.mass;
  if (!(geometry.hgt + sheet.pose.offset.z() > 0.0)) {
    return usage_error("workspace", "the pose puts the platform origin at or below the base plane");
  }
  if (options.slices && !sheet.limits.stroke) {
    return usage_error("workspace", "--slices needs stroke limits (--stroke MIN,MAX)");
  }
  if (!options.plot.empty() && !options.slices) {
    return usage_error("workspace", "--plot draws the slices: give --slices too");
  }
  std::optional<PictureFormat> plot_format;
  if (!options.plot.empty()) {
    plot_format = picture_format_of(options.plot);
    if (plot_format != PictureFormat::kPng && plot_format != PictureFormat::kSvg) {
      return usage_error(
          "workspace", fmt::format("--plot needs a .png or .svg file (got \"{}\")", options.plot));
    }
  }
  if (options.rays < 8 || options.rays > 100000 || options.rays % 2 != 0) {
    return usage_error("workspace",
                       fmt::format("--rays must be even, 8..100000 (got {})", options.rays));
  }
  if (options.grid < 2 || options.grid > 1000) {
    return usage_error("workspace", fmt::format("--grid must be 2..1000 (got {})", options.grid));
  }
  if (options.cells < 4 || options.cells > 256 || options.cells % 2 != 0) {
    return usage_error("workspace",
                       fmt::format("--cells must be even, 4..256 (got {})", options.cells));
  }
  if (sheet.limits.stroke) {
    sheet.excursion = excursions(geometry, *sheet.limits.stroke, sheet.pose);
    if (sheet.excursion->status == Status::kOutsideStroke) {
      return usage_error("workspace", fmt::format("the pose is outside the stroke {} .. {} in",
                                                  sheet.limits.stroke->min_length,
                                                  sheet.limits.stroke->max_length));
    }
    if (sheet.excursion->status != Status::kOk) {
      tmbs::io::message("tmbs workspace: the excursions failed: {}",
                        describe(sheet.excursion->status));
      return kExitSomeRowsFailed;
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
  const bool wrench_failed = sheet.wrench && sheet.wrench->status != Status::kOk;

  // The slices: X-Y at several heights, X-Z and Y-Z through the pose, and the volume.
  std::vector<TracedSlice> slices;
  WorkspaceVolume volume;
  if (options.slices) {
    std::vector<double> levels;
    if (!options.levels.empty()) {
      std::string_view rest = options.levels;
      while (!rest.empty()) {
        const auto comma = rest.find(',');
        const std::string_view field = rest.substr(0, comma);
        double value = 0.0;
        if (io::parse_number(field, value) != io::NumberParse::kOk) {
          return usage_error(
              "workspace", fmt::format("--levels: {}", io::describe_number_failure(
                                                           io::parse_number(field, value), field)));
        }
        levels.push_back(value);
        if (levels.size() > 50) {
          return usage_error("workspace", "--levels: at most 50 heights");
        }
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
      }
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
    volume = workspace_volume(geometry, *sheet.limits.stroke, euler, offset, options.cells);
  }

  int status = kExitOk;
  if (*format == io::OutputFormat::kText) {
    std::string text;
    print_sheet(text, sheet);
    if (options.slices) {
      print_slices(text, slices, volume);
    }
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() ||
        std::fflush(stdout) != 0) {
      status = kExitUsage;
    }
  } else if (options.slices) {
    status = write_slice_table(slices, volume, *format);
  } else {
    status = write_sheet_table(sheet, *format);
  }
  if (status != kExitOk) {
    tmbs::io::message("tmbs workspace: cannot write the output");
    return status;
  }
  if (plot_format) {
    const Vector6d q = sheet.pose.to_vector();
    const std::string title = fmt::format(
        "Constant-orientation workspace, EUx {:.2f} EUy {:.2f} EUz {:.2f} deg, stroke {:.1f} .. "
        "{:.1f} in",
        q(0) * kDegPerRad, q(1) * kDegPerRad, q(2) * kDegPerRad, sheet.limits.stroke->min_length,
        sheet.limits.stroke->max_length);
    if (auto drawn =
            run_gnuplot(slices_script(slices, *plot_format, options.plot, title), options.plot);
        !drawn) {
      tmbs::io::message("tmbs workspace: {}", drawn.message());
      return kExitSomeRowsFailed;
    }
  }
  return wrench_failed ? kExitSomeRowsFailed : kExitOk;
}

constexpr const char* kWorkspaceExample = R"(
Examples:
  tmbs workspace --stroke 130,190 --max-speed 10 --force -50000,50000
  tmbs workspace --stroke 130,190 --slices --plot workspace.png
  tmbs workspace --stroke 130,190 --pose 0,0,0,0,0,10 --format json
Rows (CSV, JSON): dof EUx..Z with min, max [rad or in] and the limit that stops each (e.g.
"L3 max_length"), speed [rad/s or in/s] and the actuator at max_speed, force_min, force_max [lb
or in lb] and the actuator at its force limit; then "payload" [lb] in force_max. With --slices
the rows are the slices (plane, level, area, its error, min cond S) and the volume. Limits
from the options, else the configuration. Exit status 0; 1 when the wrench map is singular or
the plot fails; 2 for a usage error (no limits, a pose outside the stroke).)";

}  // namespace

void add_workspace_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<WorkspaceOptions>();
  auto* command = app.add_subcommand(
      "workspace",
      "The data sheet: excursions, speeds, forces and payload at a pose; slices and volume");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  command->add_option("--stroke", options->stroke, "MIN,MAX actuator length [in]");
  command->add_option("--max-speed", options->max_speed, "Largest actuator rate |LD| [in/s]");
  command->add_option("--force", options->force,
                      "MIN,MAX actuator force [lb] (compression negative)");
  command->add_flag("--slices", options->slices,
                    "Also constant-orientation slices (X-Y at --levels, X-Z, Y-Z) and the volume");
  command->add_option("--levels", options->levels,
                      "Z1,Z2,... heights of the X-Y slices [in] (default 5 across the heave "
                      "excursion)");
  command->add_option("--rays", options->rays, "Rays per slice (default 256)");
  command->add_option("--grid", options->grid, "Grid nodes per side of a slice (default 41)");
  command->add_option("--cells", options->cells,
                      "Cells per face of the cube whose centres the volume's rays pass through "
                      "(default 32: 6 x 32^2 rays)");
  command->add_option("--plot", options->plot, "Contour plots of the slices, FILE.png or FILE.svg");
  add_format_option(command, options->format);
  add_config_option(command, context);
  command->footer(kWorkspaceExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_workspace(ctx, *options); };
  });
}

}  // namespace tmbs::cli
