#pragma once
/// \file
/// The TOML configuration file: turns a file (data/tmbs.toml is the report's TMBS; README
/// "Configuration file" describes the keys) into a tmbs::Platform, or an Error naming the
/// file, the line and the key. The model type and its checks are the core's
/// (tmbs/model/platform.hpp).

#include <cstddef>
#include <string>
#include <string_view>

#include "tmbs/common/result.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::config {

/// Largest configuration file read (a configuration is a few hundred bytes) [bytes].
inline constexpr std::size_t kMaxConfigFileBytes = 1 << 20;

/// Loads and checks a configuration file.
Result<Platform> load_config_file(const std::string& path);

/// Parses and checks configuration text; `source_name` (a path) prefixes the messages.
/// Never throws; any bytes give a Platform or an Error.
Result<Platform> parse_config(std::string_view toml_text, std::string_view source_name);

/// check_platform (finite numbers, positive HGT, DNEUTRAL, masses and inertias, no two joints
/// coincident, neither joint set collinear, a regular S at the neutral pose, 0 < min_length <
/// max_length), as a message naming the configuration key; success when the platform is valid.
Result<void> validate_platform(const Platform& platform);

}  // namespace tmbs::config
