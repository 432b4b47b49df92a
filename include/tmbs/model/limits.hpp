#pragma once
/// \file
/// Actuator limits a motion is checked against: stroke, speed, acceleration and force, each
/// optional (the report gives none; real hexapod controllers check all four before a move).

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// What the hydraulics allow a leg (the [actuator] table): its flow, by the valve's law at the
/// leg's load pressure, and its load pressure, at most the supply's.
struct HydraulicLimits {
  double piston_area_in2 = 0.0;      // A [in^2]
  double supply_pressure_psi = 0.0;  // Ps [psi]
  double valve_gain = 0.0;           // Kv, flow per unit spool per sqrt(psi) [in^3/(s sqrt(psi))]
};

/// Limits of the six actuators (the same for each); a limit that is not set is not checked.
struct ActuatorLimits {
  std::optional<double> min_length;          // shortest allowed length L [in]
  std::optional<double> max_length;          // longest allowed length L [in]
  std::optional<double> max_speed;           // largest allowed |LD| [in/s]
  std::optional<double> max_acceleration;    // largest allowed |LDD| [in/s^2]
  std::optional<double> min_force;           // smallest allowed force Q (negative: pulling) [lb]
  std::optional<double> max_force;           // largest allowed force Q [lb]
  std::optional<HydraulicLimits> hydraulic;  // valve_flow and supply_pressure

  /// Whether no limit is set.
  bool empty() const {
    return !min_length && !max_length && !max_speed && !max_acceleration && !min_force &&
           !max_force && !hydraulic;
  }
};

/// The limits a geometry's stroke gives (min_length and max_length; nothing else).
ActuatorLimits limits_from_stroke(const std::optional<StrokeLimits>& stroke);

/// `base` with every limit that `override_limits` sets replaced by it (options win over the
/// configuration).
ActuatorLimits merge_limits(const ActuatorLimits& base, const ActuatorLimits& override_limits);

/// Why a set of limits is not usable.
enum class LimitsError {
  kNone,               ///< the limits are usable
  kNonFinite,          ///< a limit is NaN or infinite
  kNotPositive,        ///< max_speed or max_acceleration is not positive, or a length is not
  kLengthsNotOrdered,  ///< min_length is not below max_length
  kForcesNotOrdered,   ///< min_force is not below max_force
  kHydraulic,          ///< the hydraulic limits' area, pressure or valve gain is not positive
};

/// kNone, or the first reason the limits cannot be used.
LimitsError validate_limits(const ActuatorLimits& limits);

/// A short English description of a LimitsError, for messages.
std::string_view describe(LimitsError error);

/// The kinds of limit, in the order a row's violations are listed.
enum class LimitKind : std::uint8_t {
  kMinLength,
  kMaxLength,
  kMaxSpeed,
  kMaxAcceleration,
  kMinForce,
  kMaxForce,
  kValveFlow,       ///< |LD| beyond Kv sqrt(Ps - sign(LD) Q / A) / A: the valve's flow at the load
  kSupplyPressure,  ///< |Q| / A beyond Ps
};
inline constexpr int kLimitKindCount = 8;

/// Whether `limits` sets a limit of this kind.
bool limit_given(const ActuatorLimits& limits, LimitKind kind);

/// The limit's name as the configuration's [limits] table spells it ("min_length", ...).
std::string_view limit_name(LimitKind kind);

/// The quantity a limit bounds, as the columns name it ("L", "LD", "LDD", "Q").
std::string_view limit_quantity(LimitKind kind);

/// The comparison that violates it: "<" for the minimums, ">" for the maximums.
std::string_view limit_comparison(LimitKind kind);

/// Which limits each actuator violates: bit k of `mask[i]` is LimitKind k of actuator i+1.
struct LimitViolations {
  std::array<std::uint8_t, kActuatorCount> mask{};

  /// Whether any limit is violated.
  bool any() const {
    for (const std::uint8_t m : mask) {
      if (m != 0) {
        return true;
      }
    }
    return false;
  }
  /// Whether actuator `actuator` (0-based) violates limit `kind`.
  bool violates(int actuator, LimitKind kind) const {
    const unsigned bits = mask[static_cast<std::size_t>(actuator)];
    return ((bits >> static_cast<unsigned>(kind)) & 1U) != 0;
  }
  /// Whether some actuator violates limit `kind`.
  bool violates(LimitKind kind) const {
    for (int i = 0; i < kActuatorCount; ++i) {
      if (violates(i, kind)) {
        return true;
      }
    }
    return false;
  }
};

/// The limits violated by lengths L, rates LD (report Eq 20-23), accelerations LDD and forces Q:
/// L < min_length, L > max_length, |LD| > max_speed, |LDD| > max_acceleration, Q < min_force,
/// Q > max_force; with hydraulic limits |LD| > Kv sqrt(max(0, Ps - sign(LD) Q / A)) / A (the
/// speed the valve's flow gives at the leg's load pressure, Q positive pushing) and |Q| / A >
/// Ps. A value on its limit is within it; a NaN value violates every limit set on its
/// quantity.
LimitViolations check_limits(const ActuatorLimits& limits, const Vector6d& length_in,
                             const Vector6d& length_rate_in_s, const Vector6d& length_accel_in_s2,
                             const Vector6d& force_lb);

}  // namespace tmbs
