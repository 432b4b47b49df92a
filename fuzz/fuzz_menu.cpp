// libFuzzer target: the whole menu with arbitrary bytes as stdin. The first byte chooses the
// options (pauses, interactive re-asking); the rest is the input. The menu must end, with
// status 0 or 2, and an exit status of 2 must come with a message on stderr.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "tmbs/menu/menu.hpp"
#include "tmbs/platform.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  static const tmbs::Platform config = tmbs::default_platform();
  tmbs::menu::MenuOptions options;
  options.config = config;
  options.pauses = (data[0] & 1U) != 0;
  options.interactive = (data[0] & 2U) != 0;
  options.tolerance_iteration_cap = 1 + data[0] / 4 % 100;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  std::ostringstream out;
  std::ostringstream err;
  const int status = tmbs::menu::run_menu(in, out, err, options);
  if (status != 0 && status != 2) {
    std::abort();
  }
  if (status == 2 && err.str().empty()) {
    std::abort();
  }
  if (err.str().find("internal error") != std::string::npos) {
    std::abort();  // an exception escaped a screen: a bug, not bad input
  }
  return 0;
}
