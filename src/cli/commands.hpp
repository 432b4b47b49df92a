#pragma once
/// \file
/// How the subcommands plug into the tmbs executable. Each group of subcommands has an add_*
/// function that registers its CLI11 subcommands; a subcommand's callback stores in
/// `context.run` the work to do, which main() runs after parsing, once the configuration is
/// loaded. Exit statuses: 0 success, 1 some rows failed, 2 usage, input or configuration error.

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "config/config.hpp"

namespace tmbs::cli {

/// Exit statuses of tmbs.
inline constexpr int kExitOk = 0;
inline constexpr int kExitSomeRowsFailed = 1;
inline constexpr int kExitUsage = 2;

/// Shared state of one tmbs invocation.
struct CommandContext {
  std::string config_path;                        // --config FILE; empty for the embedded TMBS
  config::Config config;                          // loaded before `run` is called
  std::function<int(const CommandContext&)> run;  // set by the chosen subcommand
};

/// `tmbs menu` (also what `tmbs` alone runs).
void add_menu_command(CLI::App& app, CommandContext& context);
/// The interactive menu with default options, for `tmbs` without a subcommand.
int run_default_menu(const CommandContext& context);
/// `tmbs lengths`, `wrench`, `rates`, `jacobian`, `pose`.
void add_batch_commands(CLI::App& app, CommandContext& context);
/// `tmbs simulate`, `hold`.
void add_dynamics_commands(CLI::App& app, CommandContext& context);

}  // namespace tmbs::cli
