#pragma once
/// \file
/// The conventions of tmbs's command line, applied to every command at once (main.cpp):
/// `tmbs help [command]`; an unknown command or option named with the nearest known one; an
/// option given both before and after the command refused; no option value empty; every
/// numeric value in the menu's number syntax (tmbs/io/numbers.hpp); CLI11's parse errors said
/// as `tmbs <command>: <message>`.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "tmbs/common/result.hpp"

namespace tmbs::cli {

/// The optimal string alignment distance of two words: the fewest insertions, deletions,
/// substitutions and swaps of adjacent characters that turn one into the other.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The name of `names` a mistyped `word` most likely meant: the nearest by edit_distance when
/// that is at most a third of the name's length (at least 1, at most 2), or the one name that
/// `word` (three characters or more) begins; none when no name is that close. Ties go to the
/// first.
std::optional<std::string> nearest_name(std::string_view word, std::span<const std::string> names);

/// Adds to every option of `app` and its subcommands that takes a value: an empty value is an
/// error naming the option; a FLOAT value is read as parse_real reads it (`1.5D3`, `1.0+1`)
/// with its messages (`"1e-400" is not a number within double precision range`).
void apply_option_conventions(CLI::App& app);

/// Looks at the command word of `args` (args[0] the program) before CLI11 parses them:
/// `help` becomes `--help` (`tmbs help`, the same text as `tmbs --help`) or `<command> --help`
/// (`tmbs help lengths`); an unknown command is reported with the nearest known one, and
/// `--name=` refused as an empty value (CLI11 would call it missing). Returns
/// the exit status when tmbs is to stop, nothing when parsing goes on with `args`.
std::optional<int> prepare_arguments(const CLI::App& app, std::vector<std::string>& args);

/// After parsing: an Error when an option of the top level (`--config`) was also given after
/// the command, since one of the two would be dropped.
Result<void> check_options_given_once(const CLI::App& app);

/// Reports a CLI11 parse error (help and version text to standard output, anything else as
/// `tmbs <command>: <message>` on standard error, an unknown option with the nearest one) and
/// returns the exit status.
int report_parse_error(const CLI::App& app, const CLI::ParseError& error);

}  // namespace tmbs::cli
