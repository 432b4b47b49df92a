#include "tmbs/control/servo.hpp"

#include <cmath>
#include <string_view>

namespace tmbs {
namespace {

bool positive_finite(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

ServoParameterProblem servo_parameter_problem(const ServoParameters& parameters) {
  using Problem = ServoParameterProblem;
  if (!positive_finite(parameters.natural_frequency_hz)) {
    return Problem::kLoopFrequency;
  }
  if (!positive_finite(parameters.damping)) {
    return Problem::kDamping;
  }
  if (parameters.actuator == ActuatorType::kLag &&
      !positive_finite(parameters.actuator_bandwidth_hz)) {
    return Problem::kActuatorBandwidth;
  }
  if (std::isnan(parameters.force_min_lb) || std::isnan(parameters.force_max_lb) ||
      !(parameters.force_min_lb < parameters.force_max_lb)) {
    return Problem::kForceLimits;
  }
  if (parameters.actuator == ActuatorType::kHydraulic) {
    const HydraulicParameters& h = parameters.hydraulic;
    if (!positive_finite(h.piston_area_in2) || !positive_finite(h.supply_pressure_psi) ||
        !positive_finite(h.bulk_modulus_psi) || !positive_finite(h.total_volume_in3) ||
        !positive_finite(h.valve_gain) || !positive_finite(h.valve_bandwidth_hz) ||
        !positive_finite(h.force_gain_per_lb)) {
      return Problem::kHydraulicParameters;
    }
    if (!std::isfinite(h.leakage_in3_per_s_psi) || h.leakage_in3_per_s_psi < 0.0) {
      return Problem::kHydraulicLeakage;
    }
    if (!(h.force_limit_lb > 0.0)) {
      return Problem::kHydraulicForceLimit;
    }
    if (h.relief_pressure_psi && !(std::isfinite(*h.relief_pressure_psi) &&
                                   *h.relief_pressure_psi >= h.supply_pressure_psi)) {
      return Problem::kReliefPressure;
    }
    if (!(std::isfinite(h.pressure_feedback_per_psi) && h.pressure_feedback_per_psi >= 0.0 &&
          std::isfinite(h.velocity_feedforward) && h.velocity_feedforward >= 0.0)) {
      return Problem::kSpoolGains;
    }
  }
  return Problem::kNone;
}

std::string_view describe(ServoParameterProblem problem) {
  switch (problem) {
    case ServoParameterProblem::kNone:
      return "the parameters describe a closed loop";
    case ServoParameterProblem::kLoopFrequency:
      return "the loop frequency must be a positive finite number [Hz]";
    case ServoParameterProblem::kDamping:
      return "the damping ratio must be a positive finite number";
    case ServoParameterProblem::kActuatorBandwidth:
      return "the actuator bandwidth must be a positive finite number [Hz]";
    case ServoParameterProblem::kForceLimits:
      return "the force limits must be numbers with MIN below MAX";
    case ServoParameterProblem::kHydraulicParameters:
      return "the hydraulic parameters must be positive finite numbers";
    case ServoParameterProblem::kHydraulicLeakage:
      return "the hydraulic leakage must be a finite number >= 0";
    case ServoParameterProblem::kHydraulicForceLimit:
      return "the hydraulic force limit must be positive";
    case ServoParameterProblem::kReliefPressure:
      return "the relief pressure must be a finite number at or above the supply pressure";
    case ServoParameterProblem::kSpoolGains:
      return "the pressure feedback and the velocity feedforward must be finite numbers >= 0";
  }
  return "unknown problem";
}

}  // namespace tmbs
