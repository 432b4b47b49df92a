#include "config/config.hpp"

namespace tmbs::config {

Config default_config() { return Config{tmbs_geometry(), tmbs_mass_properties()}; }

std::variant<Config, ConfigError> load_config_file(const std::string& path) {
  return ConfigError{"cannot read configuration file \"" + path +
                     "\": configuration files are not supported yet"};
}

}  // namespace tmbs::config
