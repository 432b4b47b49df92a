// libFuzzer target: the whole menu with arbitrary bytes as stdin. The first byte chooses the
// options (pauses, interactive re-asking); the rest is the input. The menu must end, with
// status 0 or 2, and an exit status of 2 must come with a message on stderr.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

#include "tmbs/menu/menu.hpp"
#include "tmbs/model/platform.hpp"

namespace {

const tmbs::Platform& platform() {
  static const tmbs::Platform config = tmbs::default_platform();
  return config;
}

// Option 5's assembly solver, built once before the first input: its start system (about
// 0.1 s, seconds under the sanitizers) is the menu's cost once per session, not per input.
std::shared_ptr<const tmbs::AssemblySolver>& assembly_solver() {
  static std::shared_ptr<const tmbs::AssemblySolver> solver;
  return solver;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  assembly_solver() = std::make_shared<const tmbs::AssemblySolver>(platform().geometry);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  tmbs::menu::MenuOptions options;
  options.config = platform();
  options.assembly_solver = assembly_solver();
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
