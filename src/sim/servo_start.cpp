// What a closed-loop run needs before its first step: actuators that can hold the platform at
// neutral (the initial equilibrium), and a loop whose fastest mode the explicit integrator can
// follow within the step cap.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "tmbs/sim/servo.hpp"

namespace tmbs::sim {
namespace {

/// The stability limit of the Dormand-Prince 5(4) pair: |lambda h| below about 3.3 on the
/// negative real axis (and a little more along the imaginary axis), whatever the tolerance.
constexpr double kStabilityLimit = 3.3;

}  // namespace

std::optional<ServoLinearization> linearize_servo_at_neutral(const Platform& config,
                                                             const ServoParameters& parameters) {
  const ServoController controller =
      make_servo_controller(config.geometry, config.mass, parameters);
  if (controller.status != Status::kOk) {
    return std::nullopt;
  }
  ServoLinearization lin =
      linearize_servo(config.geometry, config.mass, controller, Pose::neutral());
  if (lin.status != Status::kOk) {
    return std::nullopt;
  }
  return lin;
}

double fastest_servo_rate(const Platform& config, const ServoParameters& parameters) {
  const std::optional<ServoLinearization> lin = linearize_servo_at_neutral(config, parameters);
  if (!lin) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double fastest = 0.0;
  for (int i = 0; i < lin->size; ++i) {
    fastest = std::max(fastest, std::abs(lin->poles(i)));
  }
  return fastest;
}

Result<void> servo_start_error(const Platform& config, const ServoOptions& options) {
  const ServoParameters& p = options.servo;
  const ServoController controller = make_servo_controller(config.geometry, config.mass, p);
  if (controller.status != Status::kOk) {
    return Error{fmt::format("no closed loop at neutral: {}", describe(controller.status))};
  }
  // The run starts from the loop's equilibrium at neutral, where the actuators carry the
  // platform's weight: forces they cannot give leave no equilibrium to start from.
  const bool hydraulic = p.actuator == ActuatorType::kHydraulic;
  const double pressure_limit_lb =
      hydraulic ? p.hydraulic.piston_area_in2 * p.hydraulic.supply_pressure_psi
                : std::numeric_limits<double>::infinity();
  for (int i = 0; i < 6; ++i) {
    const double hold_lb = controller.hold_neutral_lb(i);
    if (hold_lb < p.force_min_lb || hold_lb > p.force_max_lb) {
      return Error{fmt::format(
          "actuator {} holds the platform at neutral with {:.6g} lb, outside the force limits "
          "[{:.6g}, {:.6g}] lb: the loop has no equilibrium to start from",
          i + 1, hold_lb, p.force_min_lb, p.force_max_lb)};
    }
    if (hydraulic && !(std::abs(hold_lb) < pressure_limit_lb)) {
      return Error{fmt::format(
          "actuator {} holds the platform at neutral with {:.6g} lb, but supply_pressure x "
          "piston_area gives at most {:.6g} lb: the loop has no equilibrium to start from",
          i + 1, hold_lb, pressure_limit_lb)};
    }
    if (hydraulic && !(std::abs(hold_lb) < p.hydraulic.force_limit_lb)) {
      return Error{fmt::format(
          "actuator {} holds the platform at neutral with {:.6g} lb, beyond the force limit of "
          "{:.6g} lb: the loop has no equilibrium to start from",
          i + 1, hold_lb, p.hydraulic.force_limit_lb)};
    }
  }
  // A first-order actuator or spool has its own pole at 2 pi x its bandwidth, whatever the
  // rest of the loop: a bound that holds even where the loop cannot be linearised.
  struct OwnRate {
    double rate_per_s;
    std::string what;
  };
  const OwnRate own[] = {
      {p.actuator == ActuatorType::kLag ? 2.0 * std::numbers::pi * p.actuator_bandwidth_hz : 0.0,
       fmt::format("2 pi x the actuator bandwidth ({})", options.names.actuator_bandwidth)},
      {hydraulic ? 2.0 * std::numbers::pi * p.hydraulic.valve_bandwidth_hz : 0.0,
       "2 pi x the valve bandwidth (valve_bandwidth_hz)"}};
  for (const OwnRate& bound : own) {
    const double steps = options.end_time_s * bound.rate_per_s / kStabilityLimit;
    if (!(steps <= static_cast<double>(options.max_steps))) {
      return Error{fmt::format(
          "the run needs at least {:.3g} integration steps (end time x {}, {:.3g} /s, / {}); "
          "at most {} are allowed: a shorter {} or a lower bandwidth",
          steps, bound.what, bound.rate_per_s, kStabilityLimit, options.max_steps,
          options.names.end_time)};
    }
  }
  const double fastest = fastest_servo_rate(config, p);
  if (!std::isfinite(fastest)) {
    return Error{
        "the closed loop has no equilibrium at neutral to start from (its linearisation "
        "failed)"};
  }
  // An explicit step cannot be longer than kStabilityLimit / the fastest rate: a lower bound
  // on the steps, checked against the cap before the run rather than reached after hours.
  const double steps = options.end_time_s * fastest / kStabilityLimit;
  if (!(steps <= static_cast<double>(options.max_steps))) {
    return Error{fmt::format(
        "the run needs at least {:.3g} integration steps (end time x the loop's fastest rate "
        "at neutral, {:.3g} /s, / {}); at most {} are allowed: a shorter {}, or a lower "
        "loop frequency, actuator or valve bandwidth",
        steps, fastest, kStabilityLimit, options.max_steps, options.names.end_time)};
  }
  return {};
}

}  // namespace tmbs::sim
