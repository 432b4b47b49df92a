// tmbs: the command line. The only place that knows about argv, files and exit codes.

#include <cstdio>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/version.hpp"
#include "tmbs/config/config.hpp"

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
  tmbs::cli::add_commands(app, context);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? 0 : tmbs::cli::kExitUsage;
  }

  if (context.config_path.empty()) {
    context.platform = tmbs::default_platform();
  } else {
    auto loaded = tmbs::config::load_config_file(context.config_path);
    if (!loaded) {
      fmt::print(stderr, "tmbs: {}\n", loaded.message());
      return tmbs::cli::kExitUsage;
    }
    context.platform = std::move(*loaded);
  }
  if (!context.run) {
    return tmbs::cli::run_default_menu(context);
  }
  return context.run(context);
}
