#pragma once
// Unit conversions for the commands' SI columns and degree displays: the report works in
// inches, pounds and radians.

#include <numbers>

namespace tmbs::app {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kMetrePerInch = 0.0254;
inline constexpr double kNewtonPerPound = 4.4482216152605;              // lbf
inline constexpr double kNewtonMetrePerInchPound = 0.1129848290276167;  // lbf in
inline constexpr double kSquareMetrePerSquareInch = kMetrePerInch * kMetrePerInch;
inline constexpr double kCubicMetrePerCubicInch = kSquareMetrePerSquareInch * kMetrePerInch;

}  // namespace tmbs::app
