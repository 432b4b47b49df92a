#include "tmbs/cli/command_support.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "tmbs/cli/command_line.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::cli {
namespace {

std::optional<std::size_t> find_column(std::span<const io::Column> columns, std::string_view name) {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].name == name) {
      return c;
    }
  }
  return std::nullopt;
}

bool same_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

/// The message of a name that is not a column's: the nearest name (one that differs only in
/// case first) and the list of them.
std::string unknown_column(std::span<const io::Column> columns, std::string_view name) {
  std::vector<std::string> names;
  names.reserve(columns.size());
  std::optional<std::string> near;
  for (const io::Column& column : columns) {
    names.push_back(column.name);
    if (!near && same_ignoring_case(column.name, name)) {
      near = column.name;
    }
  }
  if (!near) {
    near = nearest_name(name, names);
  }
  return fmt::format("--columns: no column \"{}\"{}; the columns are {} (or all)", name,
                     near ? fmt::format(" (did you mean \"{}\"?)", *near) : std::string(),
                     fmt::join(names, ", "));
}

}  // namespace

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

CLI::Option* add_columns_option(CLI::App* command, std::string& names) {
  return command->add_option("--columns", names,
                             "The columns to write, in this order: NAME,... as the CSV header "
                             "names them (pass-through ones too), or all (every column; text on "
                             "a terminal shows fewer by default where rows are wide)");
}

CLI::Option* add_degrees_option(CLI::App* command, bool& degrees) {
  return command->add_flag("--degrees", degrees,
                           "Angles in degrees (EUx, EUy, EUz [deg], angular rates [deg/s], "
                           "[deg/s^2]) in the options, in input columns without a unit and in "
                           "the output; radians without it");
}

Result<std::vector<std::size_t>> choose_columns(
    std::string_view command, std::string_view names, std::span<const io::Column> columns,
    io::OutputFormat format, std::span<const std::string_view> terminal_default) {
  std::vector<std::size_t> shown;
  if (names.empty()) {
    if (format != io::OutputFormat::kText || terminal_default.empty() ||
        ::isatty(STDOUT_FILENO) != 1) {
      return shown;
    }
    for (const std::string_view name : terminal_default) {
      if (const std::optional<std::size_t> column = find_column(columns, name)) {
        shown.push_back(*column);
      }
    }
    if (shown.empty() || shown.size() == columns.size()) {
      return std::vector<std::size_t>();
    }
    tmbs::io::message(
        "tmbs {}: a terminal shows {} of the {} columns; --columns all shows every one, "
        "--columns NAME,... those named",
        command, shown.size(), columns.size());
    return shown;
  }
  io::keep_text_columns();  // the columns named (or all) are written, whatever the width
  if (io::trim_field(names) == "all") {
    return shown;
  }
  // One index of the names and one mark per column: --columns naming n of n columns costs
  // O(n), not O(n^2).
  std::unordered_map<std::string_view, std::size_t> index;
  index.reserve(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    index.try_emplace(columns[c].name, c);
  }
  std::vector<bool> named(columns.size(), false);
  std::string_view rest = names;
  for (;;) {
    const std::size_t comma = rest.find(',');
    const std::string_view name = io::trim_field(rest.substr(0, comma));
    if (name.empty()) {
      return Error{fmt::format("--columns: an empty name in \"{}\" (give NAME,NAME,...)", names)};
    }
    if (name == "all") {
      return Error{"--columns: all stands alone (it means every column)"};
    }
    const auto found = index.find(name);
    if (found == index.end()) {
      return Error{unknown_column(columns, name)};
    }
    const std::size_t column = found->second;
    if (named[column]) {
      return Error{fmt::format("--columns: {} is named twice", columns[column].name)};
    }
    named[column] = true;
    shown.push_back(column);
    if (comma == std::string_view::npos) {
      return shown;
    }
    rest.remove_prefix(comma + 1);
  }
}

UniqueColumnNames::UniqueColumnNames(std::span<const io::Column> taken) {
  used_.reserve(taken.size());
  for (const io::Column& column : taken) {
    used_.insert(column.name);
  }
}

std::string UniqueColumnNames::operator()(std::string_view name) {
  std::string unique(name);
  if (used_.insert(unique).second) {
    return unique;
  }
  // The copies of one name are tried from where the last search for it stopped, so that a
  // header of n equal names costs O(n) look-ups, not O(n^2). A name skipped here is taken
  // for good, so no later search needs it again.
  int& copy = next_copy_.try_emplace(unique, 1).first->second;
  for (;; ++copy) {
    unique =
        (copy == 1 ? std::string("in_") : "in" + std::to_string(copy) + "_") + std::string(name);
    if (used_.insert(unique).second) {
      ++copy;
      return unique;
    }
  }
}

void add_config_option(CLI::App* command, CommandContext& context) {
  command->add_option("--config", context.config_path,
                      "TOML file with the platform's geometry and mass properties (default: the "
                      "report's TMBS)");
}

}  // namespace tmbs::cli
