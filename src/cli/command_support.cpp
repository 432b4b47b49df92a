#include "tmbs/cli/command_support.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace tmbs::cli {

int usage_error(std::string_view command, std::string_view message) {
  fmt::print(stderr, "tmbs {}: {}\n", command, message);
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
  return command->add_option("-f,--format", format,
                             "Output format: text, csv or json (default: text on a terminal, csv "
                             "otherwise)");
}

void add_config_option(CLI::App* command, CommandContext& context) {
  command->add_option("--config", context.config_path,
                      "TOML file with the platform's geometry and mass properties (default: the "
                      "report's TMBS)");
}

}  // namespace tmbs::cli
