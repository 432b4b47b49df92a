#include "tmbs/config/actuator.hpp"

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
    struct Key {
      const char* name;
      double* value;
    };
    const Key keys[] = {{"piston_area", &h.piston_area_in2},
                        {"supply_pressure", &h.supply_pressure_psi},
                        {"bulk_modulus", &h.bulk_modulus_psi},
                        {"total_volume", &h.total_volume_in3},
                        {"leakage", &h.leakage_in3_per_s_psi},
                        {"valve_gain", &h.valve_gain},
                        {"valve_bandwidth_hz", &h.valve_bandwidth_hz},
                        {"force_gain", &h.force_gain_per_lb},
                        {"force_limit", &h.force_limit_lb}};
    for (const auto& [key, node] : *table) {
      bool known = false;
      for (const Key& k : keys) {
        known = known || key.str() == k.name;
      }
      if (!known) {
        return Error{path + ":" + std::to_string(node.source().begin.line) + ": actuator." +
                     std::string(key.str()) + ": unknown key"};
      }
    }
    for (const Key& k : keys) {
      const toml::node* node = table->get(k.name);
      if (node == nullptr) {
        return Error{path + ": actuator." + k.name + ": missing key"};
      }
      const std::optional<double> value = node->value<double>();
      if (!value || !std::isfinite(*value)) {
        return Error{path + ":" + std::to_string(node->source().begin.line) + ": actuator." +
                     k.name + ": expected a finite number"};
      }
      *k.value = *value;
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
