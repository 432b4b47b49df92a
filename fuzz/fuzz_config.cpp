// libFuzzer target: the configuration parser over arbitrary bytes. Any text gives a Config or
// a ConfigError with a message; an accepted Config passes validation again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "config/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto result = tmbs::config::parse_config(text, "fuzz.toml");
  if (const auto* error = std::get_if<tmbs::config::ConfigError>(&result)) {
    if (error->message.empty()) {
      std::abort();
    }
    return 0;
  }
  if (tmbs::config::validate_config(std::get<tmbs::config::Config>(result)).has_value()) {
    std::abort();
  }
  return 0;
}
