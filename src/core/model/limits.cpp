#include "tmbs/model/limits.hpp"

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
  }
  return "unknown";
}

std::string_view limit_quantity(LimitKind kind) {
  switch (kind) {
    case LimitKind::kMinLength:
    case LimitKind::kMaxLength:
      return "L";
    case LimitKind::kMaxSpeed:
      return "LD";
    case LimitKind::kMaxAcceleration:
      return "LDD";
    case LimitKind::kMinForce:
    case LimitKind::kMaxForce:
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
  }
  return violations;
}

}  // namespace tmbs
