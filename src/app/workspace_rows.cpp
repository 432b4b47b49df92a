// tmbs workspace's tables: the data sheet at a pose (the excursion of each degree of freedom,
// the speeds and the pure wrenches) and the constant-orientation slices with the volume, as
// rows for a writer or the Python module.

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/units.hpp"
#include "tmbs/app/workspace.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::app {
namespace {

using io::Cell;
using io::Column;

// What a row has no value for (a limit not given, the payload's excursions): no number.
constexpr io::NoValue kNone = io::kNoValue;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr std::string_view kCannotHold =
    "the actuators cannot hold the platform's weight within the force limits";

}  // namespace

std::string limit_text(const LimitHit& hit) {
  if (hit.actuator >= 0) {
    return fmt::format("L{} {}", hit.actuator + 1, bound_name(hit.bound));
  }
  if (hit.bound == WorkspaceBound::kNone) {
    return "";
  }
  return bound_name(hit.bound);
}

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

std::string payload_status(const Sheet& sheet) {
  if (!sheet.wrench || sheet.wrench->status != Status::kOk) {
    return "singular wrench map";
  }
  const double payload = sheet.wrench->payload_lb;
  if (!(payload > 0.0)) {
    return fmt::format(
        "no payload: the force limits hold at most {:.0f} lb here, not the platform's own {:.0f} "
        "lb ({}; a positive force pushes, the actuator extending against the load)",
        payload + sheet.weight_lb, sheet.weight_lb, limit_text(sheet.wrench->payload_limit));
  }
  return "ok";
}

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
          {"force_min_no_weight", "", 3},
          {"force_max_no_weight", "", 3},
          {"status", ""}};
}

void sheet_rows(const Sheet& sheet, const RowSink& sink) {
  std::vector<std::string> texts;  // the limit texts, alive until each row is written
  for (int k = 0; k < 6; ++k) {
    const auto index = static_cast<std::size_t>(k);
    const bool angle = k < 3;
    texts.clear();
    texts.reserve(5);
    std::vector<Cell> cells;
    const bool degrees = angle && sheet.degrees;
    const double scale = degrees ? app::kDegPerRad : 1.0;  // --degrees: the angles' rows in deg
    cells.emplace_back(std::string_view(kDofNames[index]));
    cells.emplace_back(std::string_view(degrees ? "deg" : angle ? "rad" : "in"));
    if (sheet.excursion) {
      const Excursion& e = sheet.excursion->dof[index];
      texts.push_back(limit_text(e.min_limit));
      texts.push_back(limit_text(e.max_limit));
      cells.emplace_back(e.min * scale);
      cells.emplace_back(e.max * scale);
      cells.emplace_back(std::string_view(texts[0]));
      cells.emplace_back(std::string_view(texts[1]));
    } else {
      cells.insert(cells.end(), 4, kNone);
    }
    if (sheet.speed) {
      texts.push_back(limit_text(sheet.speed->limit[index]));
      cells.emplace_back(sheet.speed->speed(k) * scale);
      cells.emplace_back(std::string_view(degrees ? "deg/s" : angle ? "rad/s" : "in/s"));
      cells.emplace_back(std::string_view(texts.back()));
    } else {
      cells.insert(cells.end(), 3, kNone);
    }
    // The force or torque the actuators can apply with the platform's weight held, then
    // about zero force (without the weight).
    bool held = true;
    if (sheet.wrench && sheet.wrench->status == Status::kOk) {
      const PureWrenches& w = *sheet.wrench;
      held = std::isfinite(w.held_min(k)) && std::isfinite(w.held_max(k));
      texts.push_back(limit_text(w.held_min_limit[index]));
      texts.push_back(limit_text(w.held_max_limit[index]));
      cells.emplace_back(held ? Cell(w.held_min(k)) : Cell(kNone));
      cells.emplace_back(held ? Cell(w.held_max(k)) : Cell(kNone));
      cells.emplace_back(std::string_view(angle ? "in lb" : "lb"));
      cells.emplace_back(std::string_view(texts[texts.size() - 2]));
      cells.emplace_back(std::string_view(texts.back()));
      cells.emplace_back(w.min(k));
      cells.emplace_back(w.max(k));
    } else if (sheet.wrench) {  // a singular wrench map: no numbers, the unit of the row
      cells.insert(cells.end(), 2, kNone);
      cells.emplace_back(std::string_view(angle ? "in lb" : "lb"));
      cells.insert(cells.end(), 4, kNone);
    } else {
      cells.insert(cells.end(), 7, kNone);
    }
    const bool singular = sheet.wrench && sheet.wrench->status != Status::kOk;
    const std::string_view status = singular ? std::string_view("singular wrench map")
                                    : held   ? std::string_view("ok")
                                             : kCannotHold;
    cells.emplace_back(status);
    sink(cells);
  }
  if (sheet.wrench) {
    const std::string limit = limit_text(sheet.wrench->payload_limit);
    const std::string status = payload_status(sheet);
    sink({std::string_view("payload"), std::string_view("lb"), kNone, kNone, kNone, kNone, kNone,
          kNone, kNone, kNone, status == "ok" ? Cell(sheet.wrench->payload_lb) : Cell(kNone),
          std::string_view("lb"), kNone, std::string_view(limit), kNone, kNone,
          std::string_view(status)});
  }
}

std::vector<Column> slice_columns() {
  return {{"plane", ""},           {"level", "in", 3},      {"size", "", 3},
          {"size_error", "", 3},   {"size_unit", ""},       {"min_cond_S", "", 4},
          {"min_cond_X", "in", 3}, {"min_cond_Y", "in", 3}, {"min_cond_Z", "in", 3},
          {"samples", ""},         {"status", ""}};
}

void slice_rows(std::span<const TracedSlice> slices, const WorkspaceVolume& volume,
                const RowSink& sink) {
  for (const TracedSlice& traced : slices) {
    const bool ok = traced.slice.status == Status::kOk;
    sink({std::string_view(plane_name(traced.slice.plane)), traced.level,
          ok ? traced.slice.area : kNaN, ok ? traced.slice.area_error : kNaN,
          std::string_view("in^2"), traced.grid.min_condition, traced.grid.min_condition_at.x(),
          traced.grid.min_condition_at.y(), traced.grid.min_condition_at.z(),
          static_cast<long long>(traced.grid.inside_nodes),
          std::string_view(ok ? "ok" : "centre outside the workspace")});
  }
  const bool ok = volume.status == Status::kOk;
  sink({std::string_view("volume"), io::kNoValue, volume.volume, volume.volume_error,
        std::string_view("in^3"), volume.min_condition, volume.min_condition_at.x(),
        volume.min_condition_at.y(), volume.min_condition_at.z(),
        static_cast<long long>(volume.rays),
        ok ? std::string_view("ok") : describe(volume.status)});
}

}  // namespace tmbs::app
