#include "cli/commands.hpp"

namespace tmbs::cli {

void add_batch_commands(CLI::App& /*app*/, CommandContext& /*context*/) {}

}  // namespace tmbs::cli
