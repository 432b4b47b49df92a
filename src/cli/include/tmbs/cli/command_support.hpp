#pragma once
/// \file
/// What every command shares: the exit statuses, usage errors, the --format choice (`auto` is
/// text on a terminal and CSV otherwise) and the --config option.

#include <string_view>

#include <CLI/CLI.hpp>

#include "tmbs/cli/commands.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::cli {

/// Exit statuses of tmbs.
inline constexpr int kExitOk = 0;
inline constexpr int kExitSomeRowsFailed = 1;  // some rows (or the run, or the plot) failed
inline constexpr int kExitUsage = 2;           // usage, input or configuration error

/// Writes "tmbs <command>: <message>" to standard error; returns kExitUsage.
int usage_error(std::string_view command, std::string_view message);

/// The output format of --format: "auto" (text when standard output is a terminal, else CSV),
/// "text", "csv" or "json"; an Error naming the option otherwise.
Result<io::OutputFormat> choose_format(std::string_view name);

/// Adds `-f,--format` (auto, text, csv, json) storing into `format`.
CLI::Option* add_format_option(CLI::App* command, std::string& format);

/// Adds `--config FILE` to a subcommand (as `tmbs --config FILE <command>` does).
void add_config_option(CLI::App* command, CommandContext& context);

}  // namespace tmbs::cli
