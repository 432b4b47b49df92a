// libFuzzer target: the configuration parser over arbitrary bytes. Any text gives a Platform
// or an Error with a message; an accepted Platform passes validation again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "tmbs/config/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto result = tmbs::config::parse_config(text, "fuzz.toml");
  if (!result.ok()) {
    if (result.message().empty()) {
      std::abort();
    }
    return 0;
  }
  if (!tmbs::config::validate_platform(result.value()).ok()) {
    std::abort();
  }
  return 0;
}
