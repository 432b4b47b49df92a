#include "tmbs/app/trajectory_summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"

namespace tmbs::app {
namespace {

constexpr std::array<std::string_view, kTrajectoryQuantityCount> kQuantityNames = {"L", "LD", "LDD",
                                                                                   "Q", "P"};
constexpr std::array<std::string_view, kTrajectoryQuantityCount> kQuantityUnits = {
    "in", "in/s", "in/s^2", "lb", "in lb/s"};

/// The value of a quantity of actuator i in a row.
double quantity_value(const InverseDynamicsResult& result, int quantity, int i) {
  switch (static_cast<TrajectoryQuantity>(quantity)) {
    case TrajectoryQuantity::kLength:
      return result.actuators.length(i);
    case TrajectoryQuantity::kRate:
      return result.rates.length_rate(i);
    case TrajectoryQuantity::kAccel:
      return result.rates.length_accel(i);
    case TrajectoryQuantity::kForce:
      return result.force_lb(i);
    case TrajectoryQuantity::kPower:
      return result.power_in_lb_s(i);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// The limits on each quantity as LimitViolations bits (P has none): bit k for LimitKind k.
const std::array<std::uint8_t, kTrajectoryQuantityCount>& quantity_kinds() {
  static const std::array<std::uint8_t, kTrajectoryQuantityCount> kinds = [] {
    std::array<std::uint8_t, kTrajectoryQuantityCount> bits{};
    for (int k = 0; k < kLimitKindCount; ++k) {
      const auto kind = static_cast<LimitKind>(k);
      for (int q = 0; q < kTrajectoryQuantityCount; ++q) {
        if (limit_quantity(kind) == kQuantityNames[static_cast<std::size_t>(q)]) {
          bits[static_cast<std::size_t>(q)] |= static_cast<std::uint8_t>(1U << k);
        }
      }
    }
    return bits;
  }();
  return kinds;
}

/// The names of the limits given on a quantity ("min_length,max_length", "max_speed,valve_flow"),
/// empty when none is.
std::string checked_names(const ActuatorLimits& limits, int quantity) {
  std::string names;
  for (int k = 0; k < kLimitKindCount; ++k) {
    const auto kind = static_cast<LimitKind>(k);
    if (limit_quantity(kind) == kQuantityNames[static_cast<std::size_t>(quantity)] &&
        limit_given(limits, kind)) {
      names += (names.empty() ? "" : ",");
      names += limit_name(kind);
    }
  }
  return names;
}

}  // namespace

/// The limits on a quantity as lower and upper bounds (NaN where there is none).
std::array<double, 2> quantity_bounds(const ActuatorLimits& limits, int quantity) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  const auto value = [](const std::optional<double>& limit) { return limit ? *limit : kNone; };
  switch (static_cast<TrajectoryQuantity>(quantity)) {
    case TrajectoryQuantity::kLength:
      return {value(limits.min_length), value(limits.max_length)};
    case TrajectoryQuantity::kRate:
      return {limits.max_speed ? -*limits.max_speed : kNone, value(limits.max_speed)};
    case TrajectoryQuantity::kAccel:
      return {limits.max_acceleration ? -*limits.max_acceleration : kNone,
              value(limits.max_acceleration)};
    case TrajectoryQuantity::kForce: {
      std::array<double, 2> bounds = {value(limits.min_force), value(limits.max_force)};
      if (const auto& h = limits.hydraulic) {  // the supply pressure's, A Ps either way
        const double stall_lb = h->piston_area_in2 * h->supply_pressure_psi;
        bounds[0] = std::isnan(bounds[0]) ? -stall_lb : std::max(bounds[0], -stall_lb);
        bounds[1] = std::isnan(bounds[1]) ? stall_lb : std::min(bounds[1], stall_lb);
      }
      return bounds;
    }
    case TrajectoryQuantity::kPower:
      return {kNone, kNone};
  }
  return {kNone, kNone};
}

std::vector<io::Column> result_columns() {
  std::vector<io::Column> columns = {{"T", "s", 4}};
  const auto add = [&columns](std::string_view prefix, std::string_view unit, int decimals) {
    for (int i = 1; i <= kActuatorCount; ++i) {
      columns.push_back({fmt::format("{}{}", prefix, i), std::string(unit), decimals});
    }
  };
  for (const std::string_view name : {"EUx", "EUy", "EUz"}) {
    columns.push_back({std::string(name), "rad", 6});
  }
  for (const std::string_view name : {"X", "Y", "Z"}) {
    columns.push_back({std::string(name), "in", 4});
  }
  add("L", "in", 4);
  add("CMD", "in", 4);
  add("LD", "in/s", 4);
  add("LDD", "in/s^2", 3);
  add("Q", "lb", 2);
  add("P", "in lb/s", 1);
  columns.push_back({"status", "", 0});
  return columns;
}

/// The status of a row: "ok" or its violations, e.g. "L6<min_length; Q2>max_force".
void describe_violations(const LimitViolations& violations, std::string& status) {
  status.clear();
  for (int k = 0; k < kLimitKindCount; ++k) {
    const auto kind = static_cast<LimitKind>(k);
    for (int i = 0; i < kActuatorCount; ++i) {
      if (violations.violates(i, kind)) {
        if (!status.empty()) {
          status += "; ";
        }
        fmt::format_to(std::back_inserter(status), "{}{}{}{}", limit_quantity(kind), i + 1,
                       limit_comparison(kind), limit_name(kind));
      }
    }
  }
  if (status.empty()) {
    status = "ok";
  }
}

void TrajectorySummary::add(double time_s, const InverseDynamicsResult& result,
                            const LimitViolations& violations) {
  if (!collecting_) {
    return;
  }
  const bool within = result.status == Status::kOk && !violations.any();
  const std::array<std::uint8_t, kTrajectoryQuantityCount>& kinds = quantity_kinds();
  for (int q = 0; q < kTrajectoryQuantityCount; ++q) {
    for (int i = 0; i < kActuatorCount; ++i) {
      Peak& peak = peaks_[static_cast<std::size_t>(q)][static_cast<std::size_t>(i)];
      const double value = quantity_value(result, q, i);
      if (rows_ == 0) {
        peak = Peak{value, time_s, value, time_s, std::numeric_limits<double>::quiet_NaN(), 0};
      } else {
        // NaN (a row without forces) is neither a minimum nor a maximum.
        if (value < peak.min || std::isnan(peak.min)) {
          peak.min = value;
          peak.t_min = time_s;
        }
        if (value > peak.max || std::isnan(peak.max)) {
          peak.max = value;
          peak.t_max = time_s;
        }
      }
      if ((violations.mask[static_cast<std::size_t>(i)] & kinds[static_cast<std::size_t>(q)]) !=
          0) {
        if (peak.violating_rows == 0) {
          peak.first_violation_t = time_s;
        }
        ++peak.violating_rows;
      }
    }
  }
  if (rows_ == 0) {
    first_t_ = time_s;
    first_violation_t_ = std::numeric_limits<double>::quiet_NaN();
  } else {
    // Each interval counts half for each of its two rows.
    time_within_s_ +=
        0.5 * (time_s - last_t_) * ((last_within_ ? 1.0 : 0.0) + (within ? 1.0 : 0.0));
  }
  if (!within && std::isnan(first_violation_t_)) {
    first_violation_t_ = time_s;
  }
  last_t_ = time_s;
  last_within_ = within;
  ++rows_;
  rows_within_ += within ? 1 : 0;
}

TrajectorySummary::TrajectorySummary(const ActuatorLimits& limits) : limits_(limits) {
  for (int q = 0; q < kTrajectoryQuantityCount; ++q) {
    quantity_checked_[static_cast<std::size_t>(q)] = checked_names(limits, q);
  }
  for (int k = 0; k < kLimitKindCount; ++k) {
    if (limit_given(limits, static_cast<LimitKind>(k))) {
      all_checked_ += (all_checked_.empty() ? "" : ",");
      all_checked_ += limit_name(static_cast<LimitKind>(k));
    }
  }
}

std::vector<io::Column> summary_columns() {
  return {
      {"quantity", "", 0},
      {"actuator", "", 0},
      {"unit", "", 0},
      {"min", "", 4},
      {"T_min", "s", 4},
      {"max", "", 4},
      {"T_max", "s", 4},
      {"limit_min", "", 4},
      {"limit_max", "", 4},
      {"violating_rows", "", 0},
      {"T_first_violation", "s", 4},
      {"share_within", "", 6},
      {"checked", "", 0},
  };
}

void TrajectorySummary::write(std::FILE* out, io::OutputFormat format,
                              std::vector<std::size_t> shown) const {
  io::TableWriter writer(out, format, summary_columns(), std::move(shown));
  table_rows([&writer](const io::Cell* cells) { writer.write_row(cells); });
  writer.finish();
}

void TrajectorySummary::table_rows(const std::function<void(const io::Cell*)>& sink) const {
  std::vector<io::Cell> cells(summary_columns().size());
  // A NaN here is a value the run does not have (no limit on the quantity, no violation, no
  // row with forces): written as no value, not as a number.
  constexpr io::NoValue kNone = io::kNoValue;
  const auto or_none = [](double value) -> io::Cell {
    return std::isnan(value) ? io::Cell(io::kNoValue) : io::Cell(value);
  };
  const double rows = static_cast<double>(rows_);
  for (int q = 0; q < kTrajectoryQuantityCount; ++q) {
    const std::array<double, 2> bounds = quantity_bounds(limits_, q);
    for (int i = 0; i < kActuatorCount; ++i) {
      const Peak& peak = peaks_[static_cast<std::size_t>(q)][static_cast<std::size_t>(i)];
      std::size_t c = 0;
      cells[c++] = kQuantityNames[static_cast<std::size_t>(q)];
      cells[c++] = static_cast<long long>(i + 1);
      cells[c++] = kQuantityUnits[static_cast<std::size_t>(q)];
      cells[c++] = or_none(peak.min);
      cells[c++] = or_none(peak.t_min);
      cells[c++] = or_none(peak.max);
      cells[c++] = or_none(peak.t_max);
      cells[c++] = or_none(bounds[0]);
      cells[c++] = or_none(bounds[1]);
      cells[c++] = peak.violating_rows;
      cells[c++] = peak.violating_rows > 0 ? or_none(peak.first_violation_t) : kNone;
      // A quantity without a limit has no share within it (not 1: nothing was checked).
      const std::string& checked = quantity_checked_[static_cast<std::size_t>(q)];
      const bool limited = !checked.empty();
      cells[c++] = limited ? io::Cell(1.0 - static_cast<double>(peak.violating_rows) / rows)
                           : io::Cell(kNone);
      cells[c++] = limited ? std::string_view(checked) : std::string_view("none");
      sink(cells.data());
    }
  }
  // The run as a whole ("all", actuator 0): its first and last times as T_min and T_max, the
  // rows outside any limit (or without forces), and the share of the time within all limits
  // (each interval half to each of its rows).
  const double duration = last_t_ - first_t_;
  std::size_t c = 0;
  cells[c++] = std::string_view("all");
  cells[c++] = 0LL;
  cells[c++] = kNone;
  cells[c++] = kNone;
  cells[c++] = first_t_;  // the run's span: its first and last times
  cells[c++] = kNone;
  cells[c++] = last_t_;
  cells[c++] = kNone;
  cells[c++] = kNone;
  cells[c++] = rows_ - rows_within_;
  cells[c++] = or_none(first_violation_t_);
  if (limits_.empty()) {
    cells[c++] = kNone;  // no limits: nothing is within or outside them
    cells[c++] = std::string_view("none");
  } else {
    cells[c++] =
        duration > 0.0 ? time_within_s_ / duration : static_cast<double>(rows_within_) / rows;
    cells[c++] = std::string_view(all_checked_);
  }
  sink(cells.data());
}

}  // namespace tmbs::app
