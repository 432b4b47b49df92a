#pragma once
/// \file
/// The platform a tmbs run works on: geometry, mass properties and gravity, from the embedded
/// default (the report's TMBS) or from a TOML configuration file (data/tmbs.toml is the
/// report's TMBS; README "Configuration file" describes the keys).

#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "tmbs/geometry.hpp"

namespace tmbs::config {

/// Everything the kinematics and the dynamics need to know about the platform.
struct Config {
  Geometry geometry;  // joints, HGT, DNEUTRAL and the optional stroke limits
  MassProperties mass;
};

/// The report's TMBS (CONFIG and PARAMETERS), the embedded default.
Config default_config();

/// A configuration error: what was wrong, naming the key where there is one.
struct ConfigError {
  std::string message;
};

/// Largest configuration file read (a configuration is a few hundred bytes) [bytes].
inline constexpr std::size_t kMaxConfigFileBytes = 1 << 20;

/// Loads and validates a configuration file.
std::variant<Config, ConfigError> load_config_file(const std::string& path);

/// Parses and validates configuration text; `source_name` (a path) prefixes the messages.
/// Never throws; any bytes give a Config or a ConfigError.
std::variant<Config, ConfigError> parse_config(std::string_view toml_text,
                                               std::string_view source_name);

/// Checks a configuration: finite numbers, positive HGT, DNEUTRAL, masses and inertias, no two
/// joints coincident, neither joint set collinear, a regular rate matrix S at the neutral pose,
/// and 0 < min_length < max_length for stroke limits. The message names the key.
std::optional<ConfigError> validate_config(const Config& config);

}  // namespace tmbs::config
