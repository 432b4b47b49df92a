// tmbs: the command line. The only place that knows about argv, files and exit codes.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tmbs/cli/command_line.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/version.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/table_writer.hpp"

int main(int argc, char** argv) {
  using tmbs::cli::CommandContext;
  // Named, so that the help reads "Usage: tmbs ..." however tmbs was started.
  CLI::App app{
      "tmbs: kinematics and dynamics of the TACOM Turret Motion Base Simulator.\n"
      "Without a subcommand, runs the TMBS_KINEMATICS menu.",
      "tmbs"};
  app.set_version_flag("-V,--version", std::string("tmbs ") + tmbs::cli::kVersion);
  CommandContext context;
  app.add_option("--config", context.config_path,
                 "TOML file with the platform's geometry and mass properties "
                 "(default: the report's TMBS)");
  app.require_subcommand(0, 1);
  app.footer(
      "\"tmbs help <command>\" (or \"tmbs <command> --help\") shows a command's options and an "
      "example.\n\nExamples:\n"
      "  tmbs lengths --pose 0.349,0,0,0,0,0\n"
      "\n"  // (help2man joins the lines of a paragraph: each example is one)
      "  printf '1\\n0.349,0,0\\n0,0,0\\n6\\n' | tmbs menu --no-pause");
  std::vector<std::string> args(argv, argv + argc);
  if (args.empty()) {
    args.emplace_back("tmbs");
  }
  tmbs::cli::add_commands(app, context, tmbs::cli::command_word(app, args));
  tmbs::cli::apply_option_conventions(app);
  if (const auto stop = tmbs::cli::prepare_arguments(app, args)) {
    return *stop;
  }
  std::vector<const char*> pointers;
  pointers.reserve(args.size());
  for (const std::string& arg : args) {
    pointers.push_back(arg.c_str());
  }
  try {
    app.parse(static_cast<int>(pointers.size()), pointers.data());
  } catch (const CLI::ParseError& error) {
    return tmbs::cli::report_parse_error(app, error);
  }
  if (auto once = tmbs::cli::check_options_given_once(app); !once) {
    tmbs::io::message("tmbs: {}", once.message());
    return tmbs::cli::kExitUsage;
  }

  if (context.config_path.empty()) {
    context.platform = tmbs::default_platform();
  } else {
    auto loaded = tmbs::config::load_config_file(context.config_path);
    if (!loaded) {
      tmbs::io::message("tmbs: {}", loaded.message());
      return tmbs::cli::kExitUsage;
    }
    context.platform = std::move(*loaded);
  }
  if (!context.run) {
    return tmbs::cli::run_default_menu(context);
  }
  const int status = context.run(context);
  // One rule for every command: a row marked ok has finite numbers (TableWriter marks the
  // others failed); the exit status says so too.
  if (const long long rows = tmbs::io::non_finite_rows();
      rows > 0 && status == tmbs::cli::kExitOk) {
    tmbs::io::message("tmbs: {} {} a number that is not finite: marked failed in the status column",
                      rows, rows == 1 ? "row had" : "rows had");
    return tmbs::cli::kExitSomeRowsFailed;
  }
  return status;
}
