// The subcommands of tmbs, in the order `tmbs --help` lists them.
//
// To add a command `tmbs foo`: write src/cli/commands/foo.cpp defining
//   void add_foo_command(CLI::App& app, CommandContext& context)
// (register the CLI11 subcommand, set context.run in its callback; see lengths.cpp for a batch
// command on the row engine, hold.cpp for a single-result one), and add the line
//   TMBS_COMMAND(foo)
// to the list below. The CMake glob picks the new file up; nothing else changes.

#include "tmbs/cli/commands.hpp"

// Every command: declares add_<name>_command and registers it, in this order.
#define TMBS_COMMANDS(TMBS_COMMAND) \
  TMBS_COMMAND(menu)                \
  TMBS_COMMAND(lengths)             \
  TMBS_COMMAND(wrench)              \
  TMBS_COMMAND(rates)               \
  TMBS_COMMAND(jacobian)            \
  TMBS_COMMAND(pose)                \
  TMBS_COMMAND(assemblies)          \
  TMBS_COMMAND(simulate)            \
  TMBS_COMMAND(hold)                \
  TMBS_COMMAND(trajectory)          \
  TMBS_COMMAND(servo)               \
  TMBS_COMMAND(replay)              \
  TMBS_COMMAND(hydraulics)          \
  TMBS_COMMAND(workspace)           \
  TMBS_COMMAND(draw)

namespace tmbs::cli {

#define TMBS_DECLARE_COMMAND(name) \
  void add_##name##_command(CLI::App& app, CommandContext& context);
TMBS_COMMANDS(TMBS_DECLARE_COMMAND)
#undef TMBS_DECLARE_COMMAND

void add_commands(CLI::App& app, CommandContext& context) {
#define TMBS_ADD_COMMAND(name) add_##name##_command(app, context);
  TMBS_COMMANDS(TMBS_ADD_COMMAND)
#undef TMBS_ADD_COMMAND
}

void add_commands(CLI::App& app, CommandContext& context, std::string_view word) {
  // A run takes one command (main's require_subcommand(0, 1)): once it is parsed, CLI11 takes
  // no later word for another, so the others are not needed (tests/commands/
  // command_registration_test.cpp compares the parses).
#define TMBS_ADD_NAMED_COMMAND(name)    \
  if (word == #name) {                  \
    add_##name##_command(app, context); \
    return;                             \
  }
  TMBS_COMMANDS(TMBS_ADD_NAMED_COMMAND)
#undef TMBS_ADD_NAMED_COMMAND
  add_commands(app, context);
}

}  // namespace tmbs::cli
