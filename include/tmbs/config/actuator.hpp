#pragma once
/// \file
/// The [actuator] table of a configuration file: the servo valve and cylinder of
/// `tmbs servo --actuator hydraulic` (data/hydraulic-example.toml has textbook values).

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "tmbs/common/result.hpp"
#include "tmbs/control/servo.hpp"

namespace tmbs::config {

/// The keys of the [actuator] table: the first kRequiredActuatorKeys required, the rest
/// optional. Every command that reads a configuration file checks them (parse_config: no
/// other key, each a finite number), though only servo --actuator hydraulic and hydraulics
/// use them.
inline constexpr std::array<std::string_view, 13> kActuatorKeys = {
    "piston_area",         "supply_pressure", "bulk_modulus",
    "total_volume",        "leakage",         "valve_gain",
    "valve_bandwidth_hz",  "force_gain",      "force_limit",
    "mid_stroke_length",   "relief_pressure", "pressure_feedback",
    "velocity_feedforward"};
inline constexpr std::size_t kRequiredActuatorKeys = 9;

/// The hydraulic parameters of the [actuator] table of the file at `path` (the required keys
/// given, every key a finite number, mid_stroke_length positive, relief_pressure at or above
/// supply_pressure, pressure_feedback [1/psi] and velocity_feedforward >= 0; unknown keys
/// refused), or an
/// Error naming the file, line and key. `purpose` begins the message of a missing file or
/// table ("--actuator hydraulic", "the command"); `config_usage` says how to give the file
/// ("--config FILE", "config=FILE"), as the front end spells it (app::Spelling).
Result<HydraulicParameters> load_actuator_table(const std::string& path, std::string_view purpose,
                                                std::string_view config_usage);

}  // namespace tmbs::config
