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

/// The placeholder of a text option in the help ("FILE" for input, "EUx,EUy,EUz,X,Y,Z" for
/// pose, ...), by its long name; empty for a name without one.
std::string_view option_placeholder(std::string_view long_name);

/// Adds to every option of `app` and its subcommands that takes a value: its placeholder
/// (option_placeholder) in place of CLI11's TEXT; an empty value is an
/// error naming the option; a FLOAT value is read as parse_real reads it (`1.5D3`, `1.0+1`)
/// with its messages (`"1e-400" is not a number within double precision range`).
void apply_option_conventions(CLI::App& app);

/// The command word of `args` (args[0] the program): the first argument that is neither an
/// option of `app`'s top level nor its value; empty when there is none (or only "--" and what
/// follows). command_word_index is its index (args.size() when there is none).
std::size_t command_word_index(const CLI::App& app, const std::vector<std::string>& args);
std::string_view command_word(const CLI::App& app, const std::vector<std::string>& args);

/// Looks at the command word of `args` (args[0] the program) before CLI11 parses them:
/// `help` becomes `--help` (`tmbs help`, the same text as `tmbs --help`) or `<command> --help`
/// (`tmbs help lengths`); an unknown command is reported with the nearest known one, and
/// `--name=` refused as an empty value (CLI11 would call it missing). Returns
/// the exit status when tmbs is to stop, nothing when parsing goes on with `args`.
std::optional<int> prepare_arguments(const CLI::App& app, std::vector<std::string>& args);

/// After parsing: an Error when an option of the top level (`--config`) was also given after
/// the command, since one of the two would be dropped.
Result<void> check_options_given_once(const CLI::App& app);

/// Help text wrapped to `width` columns: a long line breaks at spaces, an option's description
/// going on under its start, a paragraph under its own indentation, an example command with
/// a shell continuation (" \\") and four more spaces; a word longer than the line stays whole.
std::string wrap_help(std::string_view text, std::size_t width);

/// The width of help: text_width_limit of standard output (COLUMNS or the terminal's),
/// at least 40; 80 when neither gives one (a pipe, such as help2man's).
std::size_t help_width();

/// Reports a CLI11 parse error (help, wrapped by wrap_help, and version text to standard output,
/// anything else as `tmbs <command>: <message>` on standard error, an unknown option with the
/// nearest one) and returns the exit status.
int report_parse_error(const CLI::App& app, const CLI::ParseError& error);

}  // namespace tmbs::cli
