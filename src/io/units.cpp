#include "tmbs/io/units.hpp"

#include <array>
#include <atomic>
#include <cctype>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/messages.hpp"

namespace tmbs::io {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

constexpr UnitScale times(double factor) { return {factor, false}; }
constexpr UnitScale per(double size) { return {size, true}; }

struct Unit {
  std::string_view name;
  UnitScale to_own;  // takes a value in this unit to the quantity's own
};

// The inch is 25.4 mm exactly, the pound-force 4.4482216152605 N.
constexpr std::array<Unit, 3> kTimeUnits = {
    {{"s", times(1.0)}, {"ms", per(1000.0)}, {"min", times(60.0)}}};
constexpr std::array<Unit, 5> kLengthUnits = {{{"in", times(1.0)},
                                               {"mm", per(25.4)},
                                               {"cm", per(2.54)},
                                               {"m", per(0.0254)},
                                               {"ft", times(12.0)}}};
constexpr std::array<Unit, 2> kAngleUnits = {{{"rad", times(1.0)}, {"deg", times(kRadPerDeg)}}};
constexpr std::array<Unit, 2> kAngularRateUnits = {
    {{"rad/s", times(1.0)}, {"deg/s", times(kRadPerDeg)}}};
constexpr std::array<Unit, 2> kAngularAccelerationUnits = {
    {{"rad/s^2", times(1.0)}, {"deg/s^2", times(kRadPerDeg)}}};
constexpr std::array<Unit, 4> kSpeedUnits = {
    {{"in/s", times(1.0)}, {"mm/s", per(25.4)}, {"m/s", per(0.0254)}, {"ft/s", times(12.0)}}};
constexpr std::array<Unit, 4> kAccelerationUnits = {{{"in/s^2", times(1.0)},
                                                     {"mm/s^2", per(25.4)},
                                                     {"m/s^2", per(0.0254)},
                                                     {"ft/s^2", times(12.0)}}};
constexpr std::array<Unit, 3> kForceUnits = {
    {{"lb", times(1.0)}, {"N", per(4.4482216152605)}, {"kN", per(0.0044482216152605)}}};

std::span<const Unit> units_of(Quantity quantity) {
  switch (quantity) {
    case Quantity::kNone:
      return {};
    case Quantity::kTime:
      return kTimeUnits;
    case Quantity::kLength:
      return kLengthUnits;
    case Quantity::kAngle:
      return kAngleUnits;
    case Quantity::kAngularRate:
      return kAngularRateUnits;
    case Quantity::kAngularAcceleration:
      return kAngularAccelerationUnits;
    case Quantity::kSpeed:
      return kSpeedUnits;
    case Quantity::kAcceleration:
      return kAccelerationUnits;
    case Quantity::kForce:
      return kForceUnits;
  }
  return {};
}

char upper(char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); }

/// Whether `name` is `prefix` then one of `suffixes` (one character each), ignoring case.
bool is_one_of(std::string_view name, std::string_view prefix, std::string_view suffixes) {
  if (name.size() != prefix.size() + 1) {
    return false;
  }
  for (std::size_t k = 0; k < prefix.size(); ++k) {
    if (upper(name[k]) != prefix[k]) {
      return false;
    }
  }
  return suffixes.find(upper(name.back())) != std::string_view::npos;
}

std::atomic<bool> g_radians_noted{false};

}  // namespace

Quantity quantity_of_column(std::string_view name) {
  if (name.size() == 1) {
    const char c = upper(name.front());
    if (c == 'T') {
      return Quantity::kTime;
    }
    return c == 'X' || c == 'Y' || c == 'Z' ? Quantity::kLength : Quantity::kNone;
  }
  if (is_one_of(name, "EU", "XYZ")) {
    return Quantity::kAngle;
  }
  if (is_one_of(name, "L", "123456")) {
    return Quantity::kLength;
  }
  if (is_one_of(name, "Q", "123456")) {
    return Quantity::kForce;
  }
  if (is_one_of(name, "W", "XYZ")) {
    return Quantity::kAngularRate;
  }
  if (is_one_of(name, "WD", "XYZ")) {
    return Quantity::kAngularAcceleration;
  }
  if (is_one_of(name, "V", "XYZ")) {
    return Quantity::kSpeed;
  }
  if (is_one_of(name, "A", "XYZ")) {
    return Quantity::kAcceleration;
  }
  return Quantity::kNone;
}

std::string_view own_unit(Quantity quantity) {
  const std::span<const Unit> units = units_of(quantity);
  return units.empty() ? std::string_view() : units.front().name;
}

bool is_angular(Quantity quantity) {
  return quantity == Quantity::kAngle || quantity == Quantity::kAngularRate ||
         quantity == Quantity::kAngularAcceleration;
}

Result<UnitScale> input_scale(Quantity quantity, std::string_view unit, bool degrees,
                              std::string_view title) {
  const std::span<const Unit> units = units_of(quantity);
  if (unit.empty()) {
    return degrees && is_angular(quantity) ? times(kRadPerDeg) : times(1.0);
  }
  std::string names;
  for (const Unit& known : units) {
    if (known.name == unit) {
      return known.to_own;
    }
    names += fmt::format("{}[{}]", names.empty() ? "" : ", ", known.name);
  }
  if (units.empty()) {
    return Error{fmt::format("column \"{}\": tmbs reads no unit for this column", title)};
  }
  return Error{
      fmt::format("column \"{}\": the unit [{}] is not one tmbs reads for {} (it reads {})", title,
                  unit, column_name(title), names)};
}

void show_in_degrees(std::span<Column> columns) {
  constexpr std::array<std::array<std::string_view, 2>, 3> kRenamed = {
      {{"rad", "deg"}, {"rad/s", "deg/s"}, {"rad/s^2", "deg/s^2"}}};
  for (Column& column : columns) {
    for (const auto& [radians, degrees] : kRenamed) {
      if (column.unit == radians) {
        column.unit = degrees;
        column.scale = 180.0 / std::numbers::pi;
        break;
      }
    }
  }
}

double angle_output_scale(bool degrees) { return degrees ? 180.0 / std::numbers::pi : 1.0; }

void option_in_tmbs_units(std::span<double> values, std::span<const std::string_view> names,
                          bool degrees, std::string_view option, std::string_view degrees_usage) {
  for (std::size_t k = 0; k < values.size() && k < names.size(); ++k) {
    const Quantity quantity = quantity_of_column(names[k]);
    if (degrees && is_angular(quantity)) {
      values[k] *= kRadPerDeg;
    } else if (quantity == Quantity::kAngle) {
      note_angle_in_radians(values[k], option, degrees_usage);
    }
  }
}

void pose_option_in_tmbs_units(std::span<double, 6> pose, bool degrees, std::string_view option,
                               std::string_view degrees_usage) {
  constexpr std::array<std::string_view, 6> kPoseNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
  option_in_tmbs_units(pose, kPoseNames, degrees, option, degrees_usage);
}

bool radians_note_due(double angle_rad) {
  return std::abs(angle_rad) > 2.0 * std::numbers::pi && !g_radians_noted.load();
}

void note_angle_in_radians(double angle_rad, std::string_view where,
                           std::string_view degrees_usage) {
  if (!(std::abs(angle_rad) > 2.0 * std::numbers::pi) || g_radians_noted.exchange(true)) {
    return;
  }
  message(
      "tmbs: {}: an angle of {} rad is above 2 pi in magnitude: angles are in radians; use {} "
      "for degrees",
      where, angle_rad, degrees_usage);
}

}  // namespace tmbs::io
