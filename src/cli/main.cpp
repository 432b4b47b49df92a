// tmbs: the command line. The only place that knows about argv, files and exit codes.

#include <cstdio>
#include <variant>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/version.hpp"

int main(int argc, char** argv) {
  using tmbs::cli::CommandContext;
  CLI::App app{
      "tmbs: kinematics and dynamics of the TACOM Turret Motion Base Simulator.\n"
      "Without a subcommand, runs the TMBS_KINEMATICS menu."};
  app.set_version_flag("-V,--version", std::string("tmbs ") + tmbs::cli::kVersion);
  CommandContext context;
  app.add_option("--config", context.config_path,
                 "TOML file with the platform's geometry and mass properties "
                 "(default: the report's TMBS)");
  app.require_subcommand(0, 1);
  tmbs::cli::add_menu_command(app, context);
  for (CLI::App* menu :  // `tmbs menu --config F` as well as `tmbs --config F menu`
       app.get_subcommands([](const CLI::App* command) { return command->get_name() == "menu"; })) {
    menu->add_option("--config", context.config_path,
                     "TOML file with the platform's geometry and mass properties");
  }
  tmbs::cli::add_batch_commands(app, context);
  tmbs::cli::add_dynamics_commands(app, context);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? 0 : tmbs::cli::kExitUsage;
  }

  if (context.config_path.empty()) {
    context.config = tmbs::config::default_config();
  } else {
    auto loaded = tmbs::config::load_config_file(context.config_path);
    if (auto* error = std::get_if<tmbs::config::ConfigError>(&loaded)) {
      fmt::print(stderr, "tmbs: {}\n", error->message);
      return tmbs::cli::kExitUsage;
    }
    context.config = std::get<tmbs::config::Config>(std::move(loaded));
  }
  if (!context.run) {
    return tmbs::cli::run_default_menu(context);
  }
  return context.run(context);
}
