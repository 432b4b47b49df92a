// The tables of the oil columns: the modes with the valves blocked and the largest sines.

#include "tmbs/app/hydraulic_tables.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "tmbs/app/hydraulic_envelope.hpp"
#include "tmbs/app/length_limits.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::app {

namespace {

/// The coordinates the tables name: a mode's energy shares (rotations about the platform's
/// axes, translations along the base's) and the degrees of freedom, as the pose's.
constexpr const std::array<const char*, 6>& kShareNames = sim::kDofNames;

}  // namespace

std::vector<io::Column> oil_mode_columns() {
  std::vector<io::Column> columns;
  for (int j = 1; j <= 6; ++j) {
    columns.push_back({fmt::format("f{}", j), "Hz", 4});
  }
  for (int j = 1; j <= 6; ++j) {
    for (const std::string_view name : kShareNames) {
      columns.push_back({fmt::format("M{}_{}", j, name), "", 4});
    }
  }
  for (const char* prefix : {"XP", "V1_", "V2_", "KOIL"}) {
    const bool piston = prefix[0] == 'X';
    const bool stiffness = prefix[0] == 'K';
    for (int i = 1; i <= kActuatorCount; ++i) {
      columns.push_back({fmt::format("{}{}", prefix, i),
                         piston ? "in" : (stiffness ? "lb/in" : "in^3"), piston ? 4 : 1});
    }
  }
  return columns;
}

void oil_mode_cells(const OilColumnModes& modes, std::vector<io::Cell>& cells) {
  cells.clear();
  const auto put = [&cells](const auto& vector) {
    for (Eigen::Index k = 0; k < vector.size(); ++k) {
      cells.emplace_back(vector(k));
    }
  };
  put(modes.frequency_hz);
  for (int j = 0; j < 6; ++j) {
    put(modes.energy_share.col(j));
  }
  put(modes.legs.piston_in);
  put(modes.legs.volume_a_in3);
  put(modes.legs.volume_b_in3);
  put(modes.legs.k_leg_lb_per_in);
}

std::string oil_modes_failure(const OilColumnModes& modes) {
  if (modes.status == Status::kOutsideStroke) {
    for (int i = 0; i < kActuatorCount; ++i) {
      const bool empty_a = !(modes.legs.volume_a_in3(i) > 0.0);
      if (empty_a || !(modes.legs.volume_b_in3(i) > 0.0)) {
        return fmt::format(
            "end of stroke: leg {}'s chamber {} has volume {:.6g} in^3 (L{} - L_mid = {:.6g} in; "
            "no oil column)",
            i + 1, empty_a ? "V1" : "V2",
            empty_a ? modes.legs.volume_a_in3(i) : modes.legs.volume_b_in3(i), i + 1,
            modes.legs.piston_in(i));
      }
    }
  }
  if (modes.status == Status::kSingularMatrix) {
    return "S is singular: the oil columns do not hold the platform (no modes)";
  }
  if (modes.status == Status::kNonFinite && !modes.length_in.allFinite()) {
    return std::string(kLengthsNotFinite);
  }
  return fmt::format("no modes: {}", describe(modes.status));
}

std::vector<io::Column> sine_limit_columns() {
  std::vector<io::Column> columns = {{"frequency", "Hz", 4}};
  for (std::size_t d = 0; d < 6; ++d) {
    const char* unit = d < 3 ? "rad" : "in";
    const int decimals = d < 3 ? 6 : 4;
    for (const char* prefix : {"AMP_", "STROKE_", "FLOW_", "FORCE_"}) {
      columns.push_back({fmt::format("{}{}", prefix, kShareNames[d]), unit, decimals});
    }
    columns.push_back({fmt::format("LIMIT_{}", kShareNames[d]), "", 0});
  }
  return columns;
}

void sine_limit_cells(const SineEnvelope& envelope, double frequency_hz,
                      std::vector<io::Cell>& cells) {
  cells.assign({frequency_hz});
  const bool ok = envelope.status == Status::kOk;
  for (std::size_t d = 0; d < 6; ++d) {
    const auto j = static_cast<Eigen::Index>(d);
    cells.emplace_back(envelope.amplitude(j));
    cells.emplace_back(envelope.stroke_amplitude(j));
    cells.emplace_back(envelope.flow_amplitude(j));
    cells.emplace_back(envelope.force_amplitude(j));
    cells.emplace_back(ok ? limit_word(envelope.limit[d]) : std::string_view("-"));
  }
}

std::string sine_limits_failure(const SineEnvelope& envelope) {
  return envelope.status == Status::kOutsideStroke
             ? std::string("end of stroke: a leg has no excursion left at the pose")
             : fmt::format("no envelope: {}", describe(envelope.status));
}

std::vector<io::Column> sizing_columns(int dof) {
  return {{"dof", "", 0},
          {"amplitude", dof < 3 ? "rad" : "in", dof < 3 ? 6 : 4},
          {"frequency", "Hz", 4},
          {"piston_area", "in^2", 3},
          {"supply_pressure", "psi", 1},
          {"valve_gain", "in^3/(s sqrt(psi))", 4},
          {"rated_flow", "in^3/s", 2},
          {"total_volume", "in^3", 1},
          {"force_limit", "lb", 1},
          {"leg_stroke", "in", 4},
          {"leg_speed", "in/s", 4},
          {"leg_force", "lb", 1},
          {"lowest_mode", "Hz", 4},
          {"area_set_by", "", 0}};
}

void sizing_cells(const HydraulicSizing& sizing, int dof, double amplitude, double frequency_hz,
                  std::vector<io::Cell>& cells) {
  const HydraulicParameters& h = sizing.hydraulic;
  const bool ok = sizing.status == Status::kOk;
  const double none = std::numeric_limits<double>::quiet_NaN();
  const auto number = [ok, none](double value) { return ok ? value : none; };
  cells.assign({std::string_view(kShareNames[static_cast<std::size_t>(dof)]), amplitude,
                frequency_hz, number(h.piston_area_in2), number(h.supply_pressure_psi),
                number(h.valve_gain), number(h.valve_gain * std::sqrt(h.supply_pressure_psi)),
                number(h.total_volume_in3), number(h.force_limit_lb), number(sizing.leg_stroke_in),
                number(sizing.leg_speed_in_s), number(sizing.leg_force_lb),
                number(sizing.lowest_mode_hz)});
  cells.emplace_back(!ok                                          ? std::string_view("-")
                     : sizing.area_bound == AreaBound::kOilColumn ? std::string_view("oil column")
                                                                  : std::string_view("force"));
}

std::string sizing_failure(const HydraulicSizing& sizing) {
  switch (sizing.status) {
    case Status::kOutsideStroke:
      return "the stroke limits do not allow the amplitude at the pose (no cylinder widens them)";
    case Status::kInvalidArgument:
      return "the amplitude and the frequency must be positive";
    default:
      return fmt::format("no sizing: {}", describe(sizing.status));
  }
}

std::string describe_sizing(const HydraulicSizing& sizing, int dof, double amplitude,
                            double frequency_hz, bool degrees) {
  const bool angular = dof < 3;
  const double shown = angular && degrees ? amplitude * 180.0 / std::numbers::pi : amplitude;
  const char* unit = angular ? (degrees ? "deg" : "rad") : "in";
  const std::string what =
      fmt::format("{} {:.4g} {} at {:.4g} Hz", kShareNames[static_cast<std::size_t>(dof)], shown,
                  unit, frequency_hz);
  if (sizing.status != Status::kOk) {
    return fmt::format("{}: {}", what, sizing_failure(sizing));
  }
  const HydraulicParameters& h = sizing.hydraulic;
  return fmt::format(
      "{} takes pistons of {:.4g} in^2 at {:.4g} psi, valves of {:.4g} in^3/s rated flow "
      "(Kv {:.4g}) and chambers of {:.4g} in^3 (a {:.4g} in stroke each way), each leg {:.4g} lb "
      "and {:.4g} in/s; the lowest oil-column mode {:.4g} Hz ({} set the area)",
      what, h.piston_area_in2, h.supply_pressure_psi,
      h.valve_gain * std::sqrt(h.supply_pressure_psi), h.valve_gain, h.total_volume_in3,
      sizing.leg_stroke_in, sizing.leg_force_lb, sizing.leg_speed_in_s, sizing.lowest_mode_hz,
      sizing.area_bound == AreaBound::kOilColumn ? "the oil columns" : "the force");
}

}  // namespace tmbs::app
