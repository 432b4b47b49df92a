#pragma once
/// \file
/// The platform a tmbs run works on: geometry, mass properties and gravity, from the embedded
/// default (the report's TMBS) or from a TOML configuration file.

#include <string>
#include <variant>

#include "tmbs/geometry.hpp"

namespace tmbs::config {

/// Everything the kinematics and the dynamics need to know about the platform.
struct Config {
  Geometry geometry;
  MassProperties mass;
};

/// The report's TMBS (CONFIG and PARAMETERS), the embedded default.
Config default_config();

/// A configuration error: what was wrong, naming the key where there is one.
struct ConfigError {
  std::string message;
};

/// Loads and validates a configuration file.
std::variant<Config, ConfigError> load_config_file(const std::string& path);

}  // namespace tmbs::config
