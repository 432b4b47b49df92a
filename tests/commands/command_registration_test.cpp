// A run registers only the command its command word names: for
// every command and a corpus of argument lists (valid, mistyped, help, a second command word,
// top-level options before the word), the parse ends as it does with every command
// registered: the same error, the same command, every option with the same values, the same
// help text.

#include <gtest/gtest.h>

#include <string>
#include <typeinfo>
#include <vector>

#include <CLI/CLI.hpp>

#include "tmbs/cli/command_line.hpp"
#include "tmbs/cli/commands.hpp"

namespace tmbs::cli {
namespace {

/// Everything a parse decided, as text.
std::string parse_outcome(std::vector<std::string> args, bool by_word) {
  CommandContext context;
  CLI::App app{"tmbs", "tmbs"};
  app.add_option("--config", context.config_path, "configuration");
  app.require_subcommand(0, 1);
  if (by_word) {
    add_commands(app, context, command_word(app, args));
  } else {
    add_commands(app, context);
  }
  apply_option_conventions(app);
  if (const auto stop = prepare_arguments(app, args)) {
    return "stopped with " + std::to_string(*stop);
  }
  std::vector<const char*> pointers;
  for (const std::string& arg : args) {
    pointers.push_back(arg.c_str());
  }
  std::string outcome;
  try {
    app.parse(static_cast<int>(pointers.size()), pointers.data());
  } catch (const CLI::ParseError& error) {
    outcome = std::string(typeid(error).name()) + ": " + error.what() + "\n";
    const std::vector<CLI::App*> selected = app.get_subcommands();
    const CLI::App* shown = selected.empty() ? &app : selected.back();
    if (dynamic_cast<const CLI::CallForHelp*>(&error) != nullptr) {
      outcome += shown->help();
    }
  }
  for (const CLI::App* command : app.get_subcommands()) {
    outcome += "command " + command->get_name() + "\n";
    for (const CLI::Option* option : command->get_options()) {
      outcome += option->get_name() + " x" + std::to_string(option->count()) + ":";
      for (const std::string& value : option->results()) {
        outcome += " " + value;
      }
      outcome += "\n";
    }
  }
  outcome += context.run ? "runs\n" : "does not run\n";
  return outcome;
}

std::vector<std::string> command_names() {
  CommandContext context;
  CLI::App app{"tmbs", "tmbs"};
  add_commands(app, context);
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(command->get_name());
  }
  return names;
}

TEST(CommandRegistration, EveryParseEndsAsWithEveryCommandRegistered) {
  const std::vector<std::string> names = command_names();
  ASSERT_GE(names.size(), 15U);
  // After the command word: each a way a user's arguments go right or wrong.
  const std::vector<std::vector<std::string>> tails = {
      {},
      {"--help"},
      {"-h"},
      {"--format", "csv"},
      {"--format", "csv", "-f", "json"},
      {"--bogus"},
      {"--pose", "0,0,0,0,0,1"},
      {"--pose", "0,0,0,0,0,1", "--degrees"},
      {"--lengths", "67,67,67,67,67,67"},
      {"--config", "x.toml"},
      {"--input", "-", "--columns", "all"},
      {"--end-time", "1", "--interval", "1e-3"},
      {"--step", "Z,1", "--control", "decoupled"},
      {"--envelope", "Z", "--from", "1", "--to", "10"},
      {"--no-pause"},
      {"menu"},
      {"pose"},
      {"help"},
      {"extra"},
      {"--", "--format"},
      {"--format="},
  };
  for (const std::string& name : names) {
    for (const std::vector<std::string>& tail : tails) {
      for (const bool config_first : {false, true}) {
        std::vector<std::string> args = {"tmbs"};
        if (config_first) {
          args.insert(args.end(), {"--config", "a.toml"});
        }
        args.push_back(name);
        args.insert(args.end(), tail.begin(), tail.end());
        std::string spelled;
        for (const std::string& arg : args) {
          spelled += arg + " ";
        }
        EXPECT_EQ(parse_outcome(args, true), parse_outcome(args, false)) << spelled;
      }
    }
  }
}

// Before the command word, or none: the top level's help lists every command.
TEST(CommandRegistration, TheTopLevelParsesAsWithEveryCommandRegistered) {
  const std::vector<std::vector<std::string>> runs = {
      {"tmbs"},
      {"tmbs", "--help"},
      {"tmbs", "-h", "pose"},
      {"tmbs", "--help", "pose"},
      {"tmbs", "--config", "a.toml", "-h", "lengths"},
      {"tmbs", "help"},
      {"tmbs", "help", "pose"},
      {"tmbs", "help", "posse"},
      {"tmbs", "posse", "--pose", "0,0,0,0,0,1"},
      {"tmbs", "--version"},
      {"tmbs", "-V", "lengths"},
      {"tmbs", "--config"},
      {"tmbs", "--config=a.toml", "lengths", "--pose", "0,0,0,0,0,1"},
      {"tmbs", "--", "lengths"},
      {"tmbs", "-", "lengths"},
      {"tmbs", "--bogus", "lengths"},
  };
  for (const std::vector<std::string>& args : runs) {
    std::string spelled;
    for (const std::string& arg : args) {
      spelled += arg + " ";
    }
    EXPECT_EQ(parse_outcome(args, true), parse_outcome(args, false)) << spelled;
  }
}

// The registration by word sets up one command: a one-off run spares the others' options.
TEST(CommandRegistration, OnlyTheNamedCommandIsSetUp) {
  CommandContext context;
  CLI::App app{"tmbs", "tmbs"};
  add_commands(app, context, "pose");
  const std::vector<CLI::App*> commands = app.get_subcommands([](const CLI::App*) { return true; });
  ASSERT_EQ(commands.size(), 1U);
  EXPECT_EQ(commands[0]->get_name(), "pose");
  CLI::App every{"tmbs", "tmbs"};
  add_commands(every, context, "posse");
  EXPECT_EQ(every.get_subcommands([](const CLI::App*) { return true; }).size(),
            command_names().size());
}

}  // namespace
}  // namespace tmbs::cli
