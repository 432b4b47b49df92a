#pragma once
/// \file
/// The [actuator] table of a configuration file: the servo valve and cylinder of
/// `tmbs servo --actuator hydraulic` (data/hydraulic-example.toml has textbook values).

#include <array>
#include <string>
#include <string_view>

#include "tmbs/common/result.hpp"
#include "tmbs/servo.hpp"

namespace tmbs::config {

/// The keys of the [actuator] table. Every command that reads a configuration file checks
/// them (parse_config: no other key, each a finite number), though only servo --actuator
/// hydraulic uses them.
inline constexpr std::array<std::string_view, 9> kActuatorKeys = {
    "piston_area", "supply_pressure",    "bulk_modulus", "total_volume", "leakage",
    "valve_gain",  "valve_bandwidth_hz", "force_gain",   "force_limit"};

/// The hydraulic parameters of the [actuator] table of the file at `path` (every key required,
/// finite numbers; unknown keys refused), or an Error naming the file, line and key.
Result<HydraulicParameters> load_actuator_table(const std::string& path);

}  // namespace tmbs::config
