#include "tmbs/cli/command_support.hpp"
#include "tmbs/io/messages.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace tmbs::cli {

int usage_error(std::string_view command, std::string_view message) {
  tmbs::io::message("tmbs {}: {}", command, message);
  return kExitUsage;
}

Result<io::OutputFormat> choose_format(std::string_view name) {
  if (name == "auto") {
    return ::isatty(STDOUT_FILENO) == 1 ? io::OutputFormat::kText : io::OutputFormat::kCsv;
  }
  io::OutputFormat format = io::OutputFormat::kCsv;
  if (!io::parse_output_format(name, format)) {
    return Error{fmt::format("--format must be auto, text, csv or json (got \"{}\")", name)};
  }
  return format;
}

CLI::Option* add_format_option(CLI::App* command, std::string& format) {
  // The check lists the choices in the help ("TEXT:{auto,text,csv,json}") and in the message of
  // a bad one ("--format: must be auto, text, csv or json (got "xml")").
  return command
      ->add_option("-f,--format", format,
                   "Output format: auto (text on a terminal, csv otherwise), text, csv or json")
      ->check(CLI::Validator(
          [](const std::string& name) {
            io::OutputFormat ignored = io::OutputFormat::kCsv;
            return name == "auto" || io::parse_output_format(name, ignored)
                       ? std::string()
                       : fmt::format("must be auto, text, csv or json (got \"{}\")", name);
          },
          "{auto,text,csv,json}", "FORMAT"));
}

void add_config_option(CLI::App* command, CommandContext& context) {
  command->add_option("--config", context.config_path,
                      "TOML file with the platform's geometry and mass properties (default: the "
                      "report's TMBS)");
}

}  // namespace tmbs::cli
