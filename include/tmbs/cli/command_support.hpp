#pragma once
/// \file
/// What every command shares: the exit statuses, usage errors, the --format choice (`auto` is
/// text on a terminal and CSV otherwise), the --columns choice and the --config option.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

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

/// Adds `--columns NAME,...` (the columns of the table, in the order given; `all` for every one)
/// storing into `names`.
CLI::Option* add_columns_option(CLI::App* command, std::string& names);

/// The columns a command's table shows, as positions in `columns` in the order shown (for
/// io::TableWriter; empty: every column). `names` is the value of --columns: the columns'
/// names (as the CSV and JSON headers have them, pass-through ones included), separated by
/// commas, or `all`. Without --columns every column is shown, except in text to a terminal,
/// where a command with wide rows shows its `terminal_default` (those of its names that the
/// table has) and says so once on standard error. An Error names an unknown column (with the
/// nearest name and the list of them), a column named twice or an empty name.
Result<std::vector<std::size_t>> choose_columns(
    std::string_view command, std::string_view names, std::span<const io::Column> columns,
    io::OutputFormat format, std::span<const std::string_view> terminal_default = {});

/// Adds `--degrees` (angles in degrees, angular rates in deg/s and deg/s^2, in the options,
/// the input columns without a unit and the output) storing into `degrees`.
CLI::Option* add_degrees_option(CLI::App* command, bool& degrees);

/// The names of a table's columns kept unique (so that no header repeats a name): a
/// passed-through input column keeps its `name` unless a result column or an earlier column
/// has it, and is then in_<name>, in2_<name>, in3_<name>, ... (the first of these still free).
/// Each call costs an amortised constant number of hash look-ups, whatever the header.
class UniqueColumnNames {
 public:
  /// `taken`: the result columns, whose names are never given to a passed-through column.
  explicit UniqueColumnNames(std::span<const io::Column> taken);
  /// `name`, or its first free copy; taken from then on.
  std::string operator()(std::string_view name);

 private:
  std::unordered_set<std::string> used_;
  std::unordered_map<std::string, int> next_copy_;  // the next copy number to try, by name
};

/// Adds `--config FILE` to a subcommand (as `tmbs --config FILE <command>` does).
void add_config_option(CLI::App* command, CommandContext& context);

}  // namespace tmbs::cli
