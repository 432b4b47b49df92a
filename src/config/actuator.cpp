#include "tmbs/config/actuator.hpp"

#include <array>
#include <cmath>
#include <exception>
#include <optional>

#include <toml++/toml.h>

namespace tmbs::config {

Result<HydraulicParameters> load_actuator_table(const std::string& path) {
  if (path.empty()) {
    return Error{
        "--actuator hydraulic needs a configuration file with an [actuator] table (--config "
        "FILE; data/hydraulic-example.toml has textbook values)"};
  }
  try {
    const toml::table root = toml::parse_file(path);
    const toml::table* table = root["actuator"].as_table();
    if (table == nullptr) {
      return Error{path + ": --actuator hydraulic needs an [actuator] table"};
    }
    HydraulicParameters h;
    // In the order of kActuatorKeys.
    const std::array<double*, kActuatorKeys.size()> values = {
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
        return Error{path + ": actuator." + name + ": missing key"};
      }
      const std::optional<double> value = node->value<double>();
      if (!value || !std::isfinite(*value)) {
        return Error{path + ":" + std::to_string(node->source().begin.line) + ": actuator." + name +
                     ": expected a finite number"};
      }
      *values[k] = *value;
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
