// The lowest oil-column mode over a grid of reachable poses.

#include "tmbs/app/hydraulic_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Core>

#include "tmbs/io/units.hpp"
#include "tmbs/sim/servo.hpp"
#include "tmbs/workspace/workspace.hpp"

namespace tmbs::app {

Result<void> check_mode_grid(const ModeGridSettings& settings, std::string_view points_name,
                             std::string_view span_name) {
  if (settings.points < 1 || settings.points > kMaxModeGridPoints) {
    return Error{fmt::format("{} must be 1 to {} nodes per degree of freedom (got {})", points_name,
                             kMaxModeGridPoints, settings.points)};
  }
  if (settings.span && !(settings.span->allFinite() && settings.span->minCoeff() >= 0.0)) {
    return Error{fmt::format("{} must be six finite half-widths >= 0", span_name)};
  }
  return success();
}

StrokeLimits hydraulic_stroke(const Platform& platform, const HydraulicParameters& hydraulic) {
  const Vector6d mid = mid_stroke_lengths(platform.geometry, hydraulic);
  const double room = hydraulic.total_volume_in3 / (2.0 * hydraulic.piston_area_in2);
  StrokeLimits stroke{mid.maxCoeff() - room, mid.minCoeff() + room};
  if (platform.limits.min_length) {
    stroke.min_length = std::max(stroke.min_length, *platform.limits.min_length);
  }
  if (platform.limits.max_length) {
    stroke.max_length = std::min(stroke.max_length, *platform.limits.max_length);
  }
  return stroke;
}

namespace {

/// The grid's bounds: the span about the centre, or each excursion within the stroke; false
/// when the centre has no excursions (it is outside).
bool grid_bounds(const Platform& platform, const StrokeLimits& stroke, const Pose& center,
                 const ModeGridSettings& settings, LowestOilMode& out) {
  const Vector6d q = center.to_vector();
  if (settings.span) {
    out.grid_min = q - *settings.span;
    out.grid_max = q + *settings.span;
    return true;
  }
  const Excursions reach = excursions(platform.geometry, stroke, center);
  if (reach.status != Status::kOk) {
    return false;
  }
  for (int j = 0; j < 6; ++j) {
    out.grid_min(j) = reach.dof[static_cast<std::size_t>(j)].min;
    out.grid_max(j) = reach.dof[static_cast<std::size_t>(j)].max;
  }
  return true;
}

/// Node k of n from lo to hi through the centre c: an odd n puts (n - 1) / 2 nodes evenly on
/// each side of c, so that the centre is one; an even n spaces them evenly from lo to hi.
double grid_node(double c, double lo, double hi, int k, int n) {
  if (n == 1) {
    return c;
  }
  if (n % 2 == 1) {
    const int half = (n - 1) / 2;
    return k < half ? c - (c - lo) * (half - k) / half : c + (hi - c) * (k - half) / half;
  }
  return lo + (hi - lo) * k / (n - 1);
}

}  // namespace

LowestOilMode lowest_oil_mode(const Platform& platform, const HydraulicParameters& hydraulic,
                              const Pose& center, const ModeGridSettings& settings) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  LowestOilMode out;
  out.frequency_hz = kNaN;
  out.pose.setConstant(kNaN);
  out.shape.setConstant(kNaN);
  const StrokeLimits stroke = hydraulic_stroke(platform, hydraulic);
  if (!grid_bounds(platform, stroke, center, settings, out)) {
    out.status = Status::kOutsideStroke;
    return out;
  }
  const int n = settings.points;
  long long total = 1;
  for (int j = 0; j < 6; ++j) {
    total *= n;
  }
  const Vector6d c = center.to_vector();
  for (long long index = 0; index < total; ++index) {
    Vector6d q;
    long long rest = index;
    for (int j = 5; j >= 0; --j) {  // the last degree of freedom varies fastest
      q(j) = grid_node(c(j), out.grid_min(j), out.grid_max(j), static_cast<int>(rest % n), n);
      rest /= n;
    }
    ++out.checked;
    const Pose pose = Pose::from_vector(q);
    if (!inside_workspace(platform.geometry, stroke, pose)) {
      continue;
    }
    const OilColumnModes modes =
        oil_column_modes(platform.geometry, platform.mass, hydraulic, pose);
    if (modes.status != Status::kOk) {
      continue;  // a chamber empty (the cylinders' ends) or S singular: not held by oil
    }
    ++out.reachable;
    if (out.reachable == 1 || modes.frequency_hz(0) < out.frequency_hz) {
      out.frequency_hz = modes.frequency_hz(0);
      out.pose = q;
      out.shape = modes.energy_share.col(0);
    }
  }
  if (out.reachable == 0) {
    out.status = Status::kOutsideStroke;
  }
  return out;
}

std::string lowest_mode_failure(const LowestOilMode& lowest) {
  if (lowest.checked == 0) {
    return "the pose is outside the stroke: it has no excursions to span (give the span)";
  }
  return fmt::format("none of the grid's {} poses is within the stroke", lowest.checked);
}

std::string describe_lowest_mode(const LowestOilMode& lowest, int points, bool degrees) {
  if (lowest.status != Status::kOk) {
    return fmt::format("no lowest oil-column mode: {}", lowest_mode_failure(lowest));
  }
  Eigen::Index largest = 0;
  lowest.shape.cwiseAbs().maxCoeff(&largest);
  const double angle = io::angle_output_scale(degrees);
  return fmt::format(
      "the lowest oil-column mode over {} reachable of {} poses ({} per degree of freedom) is "
      "{:.4f} Hz, mostly {} ({:.3f}), at EUx = {:.6f}  EUy = {:.6f}  EUz = {:.6f} [{}]  "
      "X = {:.4f}  Y = {:.4f}  Z = {:.4f} [in]",
      lowest.reachable, lowest.checked, points, lowest.frequency_hz,
      sim::kDofNames[static_cast<std::size_t>(largest)], lowest.shape(largest),
      lowest.pose(0) * angle, lowest.pose(1) * angle, lowest.pose(2) * angle,
      degrees ? "deg" : "rad", lowest.pose(3), lowest.pose(4), lowest.pose(5));
}

std::vector<io::Column> lowest_mode_columns() {
  std::vector<io::Column> columns = {{"frequency", "Hz", 4}};
  for (const char* name : sim::kDofNames) {
    columns.push_back({fmt::format("M_{}", name), "", 4});
  }
  columns.insert(columns.end(), {{"checked", "", 0}, {"reachable", "", 0}, {"status", "", 0}});
  return columns;
}

std::string lowest_mode_status(const LowestOilMode& lowest) {
  return lowest.status == Status::kOk ? std::string("ok") : lowest_mode_failure(lowest);
}

void lowest_mode_cells(const LowestOilMode& lowest, std::string_view status,
                       std::vector<io::Cell>& cells) {
  for (int j = 0; j < 6; ++j) {
    cells.emplace_back(lowest.pose(j));
  }
  cells.emplace_back(lowest.frequency_hz);
  for (int j = 0; j < 6; ++j) {
    cells.emplace_back(lowest.shape(j));
  }
  cells.insert(cells.end(), {lowest.checked, lowest.reachable, status});
}

}  // namespace tmbs::app
