// tmbs hydraulics --size: the sizing and its simulated check.

#include "tmbs/app/hydraulic_sizing_answer.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "tmbs/app/hydraulic_tables.hpp"

namespace tmbs::app {

ServoParameters sizing_check_loop() {
  ServoParameters loop;  // decoupled, the motion fed forward, 5 Hz, zeta 0.7
  loop.actuator = ActuatorType::kHydraulic;
  return loop;
}

HydraulicParameters sizing_check_actuator(const HydraulicParameters& sized) {
  HydraulicParameters checked = sized;
  if (checked.velocity_feedforward == 0.0) {
    checked.velocity_feedforward = 1.0;
  }
  return checked;
}

SizingAnswer size_and_check(const Platform& platform, const HydraulicParameters& given,
                            const Pose& pose, const SizingRequest& request) {
  SizingAnswer answer;
  answer.sizing =
      size_hydraulics(platform.geometry, platform.mass, given, pose, request.dof, request.amplitude,
                      request.frequency_hz, request.mode_ratio, request.dead_volume_ratio);
  if (answer.sizing.status != Status::kOk) {
    answer.unchecked = "no sizing to simulate";
    return answer;
  }
  if (pose.to_vector() != Vector6d::Zero()) {
    answer.unchecked = "not simulated: the check runs the sine from rest at neutral";
    return answer;
  }
  answer.check = sim::check_sizing(platform, sizing_check_loop(),
                                   sizing_check_actuator(answer.sizing.hydraulic), request.dof,
                                   request.amplitude, request.frequency_hz);
  return answer;
}

std::vector<io::Column> sizing_check_columns(int dof) {
  return {{"sim_amplitude", dof < 3 ? "rad" : "in", dof < 3 ? 6 : 4},
          {"sim_peak_pressure", "psi", 1},
          {"sim_peak_flow", "in^3/s", 2},
          {"sim_check", "", 0}};
}

namespace {

/// What a check did not reach, e.g. "the amplitude, the flow", or "" when confirmed.
std::string shortfalls(const sim::SizingCheck& check) {
  if (check.status != Status::kOk) {
    return check.error;
  }
  std::string out;
  const auto add = [&out](std::string_view what) {
    out += out.empty() ? "" : ", ";
    out += what;
  };
  if (!check.reaches) {
    add("the amplitude");
  }
  if (!check.within_pressure) {
    add("the relief pressure");
  }
  if (!check.within_flow) {
    add("the rated flow");
  }
  return out;
}

}  // namespace

void sizing_check_cells(const SizingAnswer& answer, std::vector<io::Cell>& cells) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  if (!answer.check || answer.check->status != Status::kOk) {
    cells.insert(cells.end(), {none, none, none, std::string_view("-")});
    return;
  }
  const sim::SizingCheck& c = *answer.check;
  cells.insert(cells.end(), {c.amplitude, c.peak_pressure_psi, c.peak_flow_in3_s,
                             std::string_view(c.confirmed() ? "confirmed" : "not confirmed")});
}

std::string sizing_status(const SizingAnswer& answer) {
  if (answer.sizing.status != Status::kOk) {
    return sizing_failure(answer.sizing);
  }
  if (!answer.check) {
    return fmt::format("sized, {}", answer.unchecked);
  }
  if (answer.confirmed()) {
    return "ok";
  }
  const std::string missed = shortfalls(*answer.check);
  return answer.check->status == Status::kOk
             ? fmt::format("not confirmed by the simulation: {}", missed)
             : fmt::format("not confirmed by the simulation ({})", missed);
}

std::string describe_sizing_check(const SizingAnswer& answer, int dof, bool degrees) {
  if (!answer.check) {
    return answer.unchecked;
  }
  const sim::SizingCheck& c = *answer.check;
  if (c.status != Status::kOk) {
    return fmt::format("simulated: no answer ({}): the sizing is not confirmed", c.error);
  }
  const bool angular = dof < 3;
  const double scale = angular && degrees ? 180.0 / std::numbers::pi : 1.0;
  const char* unit = angular ? (degrees ? "deg" : "rad") : "in";
  return fmt::format(
      "simulated (decoupled, the motion fed forward, 5 Hz, zeta 0.7, velocity_feedforward {:.3g}, "
      "{} cycles after {:.3g} s): "
      "{:.4g} {} of {:.4g} {} ({:.1f} %, within {:.0f} % asked), load pressure up to {:.4g} psi "
      "against the relief's {:.4g} psi, valve flow up to {:.4g} in^3/s against {:.4g} rated: {}",
      c.velocity_feedforward, c.cycles, c.settle_time_s, c.amplitude * scale, unit,
      c.target * scale, unit, 100.0 * c.amplitude / c.target,
      100.0 * sim::kSizingAmplitudeTolerance, c.peak_pressure_psi, c.relief_pressure_psi,
      c.peak_flow_in3_s, c.rated_flow_in3_s,
      c.confirmed() ? std::string("the sizing is confirmed")
                    : fmt::format("the sizing is NOT confirmed ({} not met)", shortfalls(c)));
}

}  // namespace tmbs::app
