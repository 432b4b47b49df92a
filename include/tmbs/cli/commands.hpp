#pragma once
/// \file
/// How the subcommands plug into the tmbs executable. Each command lives in a file of its own,
/// src/cli/commands/<name>.cpp, defining `void add_<name>_command(CLI::App&, CommandContext&)`,
/// which registers its CLI11 subcommand; the subcommand's callback stores in `context.run` the
/// work to do, which main() runs after parsing, once the platform is loaded. The commands are
/// listed, in the order of `tmbs --help`, in src/cli/registry.cpp (one line per command).

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "tmbs/model/platform.hpp"

namespace tmbs::cli {

/// Shared state of one tmbs invocation.
struct CommandContext {
  std::string config_path;                        // --config FILE; empty for the embedded TMBS
  Platform platform;                              // loaded before `run` is called
  std::function<int(const CommandContext&)> run;  // set by the chosen subcommand
  /// Smaller bounds on the work of a simulate or servo run than the commands' own, for a
  /// harness that must bound each run's time (the fuzz targets): the same rules, refusing
  /// up front what the estimate puts beyond them and stopping a run that reaches them.
  std::optional<long long> max_simulate_steps;  // none: sim::SimulationOptions' cap (1e7)
  std::optional<double> max_table_bytes;        // none: kMaxTableBytes (100 MB)
};

/// Registers every subcommand of tmbs on `app` (src/cli/registry.cpp).
void add_commands(CLI::App& app, CommandContext& context);

/// The same for a run whose command word is `word` (command_word): that command alone, which
/// spares a one-off command the set-up of a dozen others' options; every command when `word`
/// names none (`tmbs`, `tmbs --help`, `tmbs help ...`, a mistyped command).
void add_commands(CLI::App& app, CommandContext& context, std::string_view word);

/// The interactive menu with default options, for `tmbs` without a subcommand.
int run_default_menu(const CommandContext& context);

}  // namespace tmbs::cli
