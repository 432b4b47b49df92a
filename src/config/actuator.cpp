#include "tmbs/config/actuator.hpp"

#include <array>
#include <cmath>
#include <exception>
#include <optional>

#include <toml++/toml.h>

namespace tmbs::config {

Result<HydraulicParameters> load_actuator_table(const std::string& path, std::string_view purpose,
                                                std::string_view config_usage) {
  if (path.empty()) {
    return Error{std::string(purpose) + " needs a configuration file with an [actuator] table (" +
                 std::string(config_usage) + "; data/hydraulic-example.toml has textbook values)"};
  }
  try {
    const toml::table root = toml::parse_file(path);
    const toml::table* table = root["actuator"].as_table();
    if (table == nullptr) {
      return Error{path + ": " + std::string(purpose) + " needs an [actuator] table"};
    }
    HydraulicParameters h;
    // In the order of kActuatorKeys (the required ones).
    const std::array<double*, kRequiredActuatorKeys> values = {
        &h.piston_area_in2,    &h.supply_pressure_psi,   &h.bulk_modulus_psi,
        &h.total_volume_in3,   &h.leakage_in3_per_s_psi, &h.valve_gain,
        &h.valve_bandwidth_hz, &h.force_gain_per_lb,     &h.force_limit_lb};
    for (const auto& [key, node] : *table) {
      bool known = false;
      for (const std::string_view name : kActuatorKeys) {
        known = known || key.str() == name;
      }
      if (!known) {
        return Error{path + ":" + std::to_string(node.source().begin.line) + ": actuator." +
                     std::string(key.str()) + ": unknown key"};
      }
    }
    for (std::size_t k = 0; k < kActuatorKeys.size(); ++k) {
      const std::string name(kActuatorKeys[k]);
      const toml::node* node = table->get(name);
      if (node == nullptr) {
        if (k >= kRequiredActuatorKeys) {
          continue;
        }
        return Error{path + ": actuator." + name + ": missing key"};
      }
      const std::optional<double> value = node->value<double>();
      if (!value || !std::isfinite(*value)) {
        return Error{path + ":" + std::to_string(node->source().begin.line) + ": actuator." + name +
                     ": expected a finite number"};
      }
      if (k < kRequiredActuatorKeys) {
        *values[k] = *value;
      } else if (name == "mid_stroke_length") {
        if (!(*value > 0.0)) {
          return Error{path + ":" + std::to_string(node->source().begin.line) +
                       ": actuator.mid_stroke_length: expected a positive length [in]"};
        }
        h.mid_stroke_length_in = *value;
      } else if (name == "relief_pressure") {
        if (!(*value >= h.supply_pressure_psi)) {
          return Error{path + ":" + std::to_string(node->source().begin.line) +
                       ": actuator.relief_pressure: expected a pressure at or above "
                       "supply_pressure [psi]"};
        }
        h.relief_pressure_psi = *value;
      } else if (!(*value >= 0.0)) {
        return Error{path + ":" + std::to_string(node->source().begin.line) + ": actuator." + name +
                     ": expected a number >= 0"};
      } else {
        (name == "pressure_feedback" ? h.pressure_feedback_per_psi : h.velocity_feedforward) =
            *value;
      }
    }
    return h;
  } catch (const toml::parse_error& error) {
    return Error{path + ":" + std::to_string(error.source().begin.line) +
                 ": not valid TOML: " + std::string(error.description())};
  } catch (const std::exception& error) {
    return Error{path + ": " + error.what()};
  }
}

}  // namespace tmbs::config
