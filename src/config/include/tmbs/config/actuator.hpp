#pragma once
/// \file
/// The [actuator] table of a configuration file: the servo valve and cylinder of
/// `tmbs servo --actuator hydraulic` (data/hydraulic-example.toml has textbook values).

#include <string>

#include "tmbs/common/result.hpp"
#include "tmbs/servo.hpp"

namespace tmbs::config {

/// The hydraulic parameters of the [actuator] table of the file at `path` (every key required,
/// finite numbers; unknown keys refused), or an Error naming the file, line and key.
Result<HydraulicParameters> load_actuator_table(const std::string& path);

}  // namespace tmbs::config
