#pragma once
/// \file
/// The units of the columns and options tmbs reads and writes. tmbs computes in the report's
/// units (inches, pounds, seconds, radians); a CSV header may name a column's unit
/// (`T [ms]`, `X [mm]`, `EUx [deg]`), which is converted where it is known and unambiguous and
/// refused, naming the column and the unit, otherwise. `--degrees` reads and writes the angles,
/// angular rates and angular accelerations in degrees where no unit says otherwise.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::io {

/// What an input column holds, from its name.
enum class Quantity {
  kNone,                 ///< a column tmbs does not convert (passed through)
  kTime,                 ///< T [s]
  kLength,               ///< X, Y, Z, L1..L6 [in]
  kAngle,                ///< EUx, EUy, EUz [rad]
  kAngularRate,          ///< WX, WY, WZ [rad/s]
  kAngularAcceleration,  ///< WDX, WDY, WDZ [rad/s^2]
  kSpeed,                ///< VX, VY, VZ [in/s]
  kAcceleration,         ///< AX, AY, AZ [in/s^2]
  kForce,                ///< Q1..Q6 [lb]
};

/// The quantity of one of the input columns tmbs reads (T, EUx.., X.., L1.., Q1.., WX..,
/// VX.., WDX.., AX..; case-insensitive), kNone for others.
Quantity quantity_of_column(std::string_view name);

/// The unit tmbs computes a quantity in: "s", "in", "rad", "rad/s", ...; "" for kNone.
std::string_view own_unit(Quantity quantity);

/// Whether the quantity is an angle or an angular rate or acceleration.
bool is_angular(Quantity quantity);

/// What takes a value in a unit to tmbs's own: a division by the unit's size in tmbs's where
/// that is exact or nearly (25.4 for mm, 1000 for ms: the result correctly rounded), else a
/// multiplication (pi/180 for deg, 12 for ft).
struct UnitScale {
  double factor = 1.0;
  bool divide = false;
  double operator()(double value) const { return divide ? value / factor : value * factor; }
};

/// What takes a value of `quantity` in `unit` (as a header names it; "" for none) to tmbs's
/// own unit: / 1000 for a time in ms, / 25.4 for a length in mm, * pi/180 for an angle in
/// deg. With `degrees`, a column without a unit is in degrees if it is angular. An Error
/// naming `title` (the column as the header writes it) and the unit, and listing the units
/// read, for a unit that is not one of the quantity's.
Result<UnitScale> input_scale(Quantity quantity, std::string_view unit, bool degrees,
                              std::string_view title);

/// For --degrees output: every column in [rad], [rad/s] or [rad/s^2] shown in [deg], [deg/s]
/// or [deg/s^2] (TableWriter multiplies its numbers by Column::scale).
void show_in_degrees(std::span<Column> columns);

/// The factor from radians to degrees (180/pi), or 1 without --degrees.
double angle_output_scale(bool degrees);

/// Writes "tmbs: <where>: an angle of <value> rad is above 2 pi in magnitude: angles are in
/// radians; use --degrees for degrees" to standard error, once per run (the first such angle),
/// when |angle_rad| > 2 pi. For the angles tmbs reads as radians without a unit that says so;
/// `degrees_usage` is how the front end asks for degrees ("degrees=True" in Python).
void note_angle_in_radians(double angle_rad, std::string_view where,
                           std::string_view degrees_usage = "--degrees");
/// An option's values, named as the columns `names` (EUx, EUy, EUz, X, Y, Z; WX, .., VZ):
/// with `degrees` the angular ones taken from degrees to radians, without it each angle
/// beyond 2 pi noted (note_angle_in_radians, naming `option` and `degrees_usage`).
void option_in_tmbs_units(std::span<double> values, std::span<const std::string_view> names,
                          bool degrees, std::string_view option,
                          std::string_view degrees_usage = "--degrees");
/// The same for a pose option EUx, EUy, EUz [rad or deg], X, Y, Z [in].
void pose_option_in_tmbs_units(std::span<double, 6> pose, bool degrees, std::string_view option,
                               std::string_view degrees_usage = "--degrees");

/// Whether note_angle_in_radians would write for this angle (to spare making `where`).
bool radians_note_due(double angle_rad);

}  // namespace tmbs::io
