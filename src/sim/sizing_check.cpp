#include "tmbs/sim/sizing_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "tmbs/control/hydraulics.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::sim {
namespace {

constexpr int kFittedCycles = 4;
constexpr int kReportsPerCycle = 64;

/// 9.2 / the slowest decay rate of the loop linearised at neutral [s] (e^-9.2 = 1e-4), or NaN
/// when the loop has no stable linearisation there.
double settle_time_s(const Platform& config, const ServoParameters& loop) {
  const std::optional<ServoLinearization> lin = linearize_servo_at_neutral(config, loop);
  if (!lin) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double slowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < lin->size; ++i) {
    slowest = std::min(slowest, -lin->poles(i).real());
  }
  return slowest > 0.0 ? 9.2 / slowest : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

SizingCheck check_sizing(const Platform& config, ServoParameters loop,
                         const HydraulicParameters& sized, int dof, double amplitude,
                         double frequency_hz) {
  SizingCheck check;
  check.target = amplitude;
  loop.actuator = ActuatorType::kHydraulic;
  loop.hydraulic = sized;
  const HydraulicParameters& h = loop.hydraulic;
  check.relief_pressure_psi = relief_pressure(h);
  check.velocity_feedforward = h.velocity_feedforward;
  check.rated_flow_in3_s = h.valve_gain * std::sqrt(h.supply_pressure_psi);
  const double settle = settle_time_s(config, loop);
  if (!std::isfinite(settle)) {
    check.status = Status::kNotConverged;
    check.error = "the closed loop with the sized hydraulics is not stable at neutral";
    return check;
  }
  const double period = 1.0 / frequency_hz;
  const int skipped = static_cast<int>(std::max(2.0, std::ceil(settle / period)));
  check.settle_time_s = skipped * period;
  check.cycles = kFittedCycles;
  ServoOptions options;
  options.servo = loop;
  options.command.kind = ServoCommand::Kind::kSine;
  options.command.dof = dof;
  options.command.amplitude = amplitude;
  options.command.frequency_hz = frequency_hz;
  options.communication_interval_s = period / kReportsPerCycle;
  options.end_time_s = (skipped + kFittedCycles) * period;
  options.full_report = false;
  if (auto error = validate_servo(config, options); !error) {
    check.status = Status::kInvalidArgument;
    check.error = error.message();
    return check;
  }
  const long long first = static_cast<long long>(skipped) * kReportsPerCycle;
  const long long count = static_cast<long long>(kFittedCycles) * kReportsPerCycle;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  long long index = 0;
  long long used = 0;
  const double w = 2.0 * std::numbers::pi * frequency_hz;
  const double relief = check.relief_pressure_psi;
  const SimulationResult run = run_servo(config, options, [&](const ServoSample& s) {
    for (int i = 0; i < kActuatorCount; ++i) {
      const double state = s.x(kServoActuatorOffset + i);
      const double pressure = relieved_load_pressure(h, state);
      check.peak_pressure_psi = std::max(check.peak_pressure_psi, std::abs(pressure));
      // A leg held at the relief is a pressure the sizing did not allow for.
      if (std::abs(state) >= relief) {
        check.peak_pressure_psi = std::max(check.peak_pressure_psi, relief);
      }
      check.peak_flow_in3_s = std::max(
          check.peak_flow_in3_s, std::abs(valve_flow(h, s.x(kServoSpoolOffset + i), pressure)));
    }
    if (index >= first && index < first + count) {
      const Eigen::Vector3d basis(std::sin(w * s.time_s), std::cos(w * s.time_s), 1.0);
      normal += basis * basis.transpose();
      right += basis * s.state.pose.to_vector()(dof);
      ++used;
    }
    ++index;
  });
  if (run.status != Status::kOk || used != count) {
    check.status = run.status != Status::kOk ? run.status : Status::kNotConverged;
    check.error = run.status != Status::kOk ? fmt::format("stopped at t = {:.6g} s: {}",
                                                          run.stop_time_s, describe(run.status))
                                            : std::string("the run ended before its cycles");
    return check;
  }
  const Eigen::Vector3d fit = normal.ldlt().solve(right);
  check.amplitude = std::hypot(fit(0), fit(1));
  check.reaches = std::abs(check.amplitude / amplitude - 1.0) <= kSizingAmplitudeTolerance;
  check.within_pressure = check.peak_pressure_psi < relief;
  check.within_flow = check.peak_flow_in3_s <= check.rated_flow_in3_s;
  return check;
}

}  // namespace tmbs::sim
