#include "tmbs/model/limits.hpp"

#include <algorithm>
#include <cmath>

namespace tmbs {

ActuatorLimits limits_from_stroke(const std::optional<StrokeLimits>& stroke) {
  ActuatorLimits limits;
  if (stroke) {
    limits.min_length = stroke->min_length;
    limits.max_length = stroke->max_length;
  }
  return limits;
}

ActuatorLimits merge_limits(const ActuatorLimits& base, const ActuatorLimits& override_limits) {
  ActuatorLimits merged = base;
  const auto take = [](std::optional<double>& into, const std::optional<double>& from) {
    if (from) {
      into = from;
    }
  };
  take(merged.min_length, override_limits.min_length);
  take(merged.max_length, override_limits.max_length);
  take(merged.max_speed, override_limits.max_speed);
  take(merged.max_acceleration, override_limits.max_acceleration);
  take(merged.min_force, override_limits.min_force);
  take(merged.max_force, override_limits.max_force);
  if (override_limits.hydraulic) {
    merged.hydraulic = override_limits.hydraulic;
  }
  return merged;
}

LimitsError validate_limits(const ActuatorLimits& limits) {
  for (const std::optional<double>* limit :
       {&limits.min_length, &limits.max_length, &limits.max_speed, &limits.max_acceleration,
        &limits.min_force, &limits.max_force}) {
    if (*limit && !std::isfinite(**limit)) {
      return LimitsError::kNonFinite;
    }
  }
  for (const std::optional<double>* limit :
       {&limits.min_length, &limits.max_length, &limits.max_speed, &limits.max_acceleration}) {
    if (*limit && !(**limit > 0.0)) {
      return LimitsError::kNotPositive;
    }
  }
  if (limits.min_length && limits.max_length && !(*limits.min_length < *limits.max_length)) {
    return LimitsError::kLengthsNotOrdered;
  }
  if (limits.min_force && limits.max_force && !(*limits.min_force < *limits.max_force)) {
    return LimitsError::kForcesNotOrdered;
  }
  if (const auto& h = limits.hydraulic;
      h && !(h->piston_area_in2 > 0.0 && std::isfinite(h->piston_area_in2) &&
             h->supply_pressure_psi > 0.0 && std::isfinite(h->supply_pressure_psi) &&
             h->valve_gain > 0.0 && std::isfinite(h->valve_gain))) {
    return LimitsError::kHydraulic;
  }
  return LimitsError::kNone;
}

std::string_view describe(LimitsError error) {
  switch (error) {
    case LimitsError::kNone:
      return "ok";
    case LimitsError::kNonFinite:
      return "a limit is not a finite number";
    case LimitsError::kNotPositive:
      return "lengths, max_speed and max_acceleration must be positive";
    case LimitsError::kLengthsNotOrdered:
      return "min_length must be below max_length";
    case LimitsError::kForcesNotOrdered:
      return "min_force must be below max_force";
    case LimitsError::kHydraulic:
      return "the piston area, supply pressure and valve gain must be positive finite numbers";
  }
  return "unknown limits error";
}

std::string_view limit_name(LimitKind kind) {
  switch (kind) {
    case LimitKind::kMinLength:
      return "min_length";
    case LimitKind::kMaxLength:
      return "max_length";
    case LimitKind::kMaxSpeed:
      return "max_speed";
    case LimitKind::kMaxAcceleration:
      return "max_acceleration";
    case LimitKind::kMinForce:
      return "min_force";
    case LimitKind::kMaxForce:
      return "max_force";
    case LimitKind::kValveFlow:
      return "valve_flow";
    case LimitKind::kSupplyPressure:
      return "supply_pressure";
  }
  return "unknown";
}

bool limit_given(const ActuatorLimits& limits, LimitKind kind) {
  switch (kind) {
    case LimitKind::kMinLength:
      return limits.min_length.has_value();
    case LimitKind::kMaxLength:
      return limits.max_length.has_value();
    case LimitKind::kMaxSpeed:
      return limits.max_speed.has_value();
    case LimitKind::kMaxAcceleration:
      return limits.max_acceleration.has_value();
    case LimitKind::kMinForce:
      return limits.min_force.has_value();
    case LimitKind::kMaxForce:
      return limits.max_force.has_value();
    case LimitKind::kValveFlow:
    case LimitKind::kSupplyPressure:
      return limits.hydraulic.has_value();
  }
  return false;
}

std::string_view limit_quantity(LimitKind kind) {
  switch (kind) {
    case LimitKind::kMinLength:
    case LimitKind::kMaxLength:
      return "L";
    case LimitKind::kMaxSpeed:
    case LimitKind::kValveFlow:
      return "LD";
    case LimitKind::kMaxAcceleration:
      return "LDD";
    case LimitKind::kMinForce:
    case LimitKind::kMaxForce:
    case LimitKind::kSupplyPressure:
      return "Q";
  }
  return "?";
}

std::string_view limit_comparison(LimitKind kind) {
  return kind == LimitKind::kMinLength || kind == LimitKind::kMinForce ? "<" : ">";
}

LimitViolations check_limits(const ActuatorLimits& limits, const Vector6d& length_in,
                             const Vector6d& length_rate_in_s, const Vector6d& length_accel_in_s2,
                             const Vector6d& force_lb) {
  LimitViolations violations;
  const auto flag = [&violations](int actuator, LimitKind kind) {
    violations.mask[static_cast<std::size_t>(actuator)] |=
        static_cast<std::uint8_t>(1U << static_cast<unsigned>(kind));
  };
  for (int i = 0; i < kActuatorCount; ++i) {
    // Written as "not within" so that a NaN value violates the limit.
    if (limits.min_length && !(length_in(i) >= *limits.min_length)) {
      flag(i, LimitKind::kMinLength);
    }
    if (limits.max_length && !(length_in(i) <= *limits.max_length)) {
      flag(i, LimitKind::kMaxLength);
    }
    if (limits.max_speed && !(std::abs(length_rate_in_s(i)) <= *limits.max_speed)) {
      flag(i, LimitKind::kMaxSpeed);
    }
    if (limits.max_acceleration && !(std::abs(length_accel_in_s2(i)) <= *limits.max_acceleration)) {
      flag(i, LimitKind::kMaxAcceleration);
    }
    if (limits.min_force && !(force_lb(i) >= *limits.min_force)) {
      flag(i, LimitKind::kMinForce);
    }
    if (limits.max_force && !(force_lb(i) <= *limits.max_force)) {
      flag(i, LimitKind::kMaxForce);
    }
    if (const auto& h = limits.hydraulic) {
      // The valve's flow at the leg's load pressure, in the direction the leg moves: against
      // a pushing load when it extends (and with it when it retracts).
      const double load_pressure_psi = force_lb(i) / h->piston_area_in2;
      const double rate = length_rate_in_s(i);
      const double sign = rate > 0.0 ? 1.0 : (rate < 0.0 ? -1.0 : 0.0);
      const double speed_in_s =
          h->valve_gain *
          std::sqrt(std::max(0.0, h->supply_pressure_psi - sign * load_pressure_psi)) /
          h->piston_area_in2;
      if (!(std::abs(rate) <= speed_in_s)) {
        flag(i, LimitKind::kValveFlow);
      }
      if (!(std::abs(load_pressure_psi) <= h->supply_pressure_psi)) {
        flag(i, LimitKind::kSupplyPressure);
      }
    }
  }
  return violations;
}

}  // namespace tmbs
