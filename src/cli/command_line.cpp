#include "tmbs/cli/command_line.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"

namespace tmbs::cli {
namespace {

constexpr std::string_view kEmptyValue = "an empty value is not allowed";

/// A double spelled so that CLI11 reads it back exactly: CLI11 converts a FLOAT value with
/// strtold and a cast to double, which could round a decimal spelling twice; a hexadecimal
/// one is read without rounding.
std::string exact_spelling(double value) {
  char digits[40];
  const auto written =
      std::to_chars(digits, digits + sizeof digits, std::fabs(value), std::chars_format::hex);
  return (std::signbit(value) ? "-0x" : "0x") + std::string(digits, written.ptr);
}

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(command->get_name());
  }
  return names;
}

bool is_command(const CLI::App& app, std::string_view word) {
  const std::vector<std::string> names = command_names(app);
  return std::find(names.begin(), names.end(), word) != names.end();
}

/// The message of an unknown command word: with the nearest command, or where to find them.
std::string unknown_command(const CLI::App& app, std::string_view word) {
  std::vector<std::string> names = command_names(app);
  names.emplace_back("help");
  if (const auto near = nearest_name(word, names)) {
    return fmt::format("unknown command \"{}\"; did you mean \"{}\"?", word, *near);
  }
  return fmt::format("unknown command \"{}\"; \"tmbs help\" lists the commands", word);
}

/// The command CLI11 was parsing when it stopped, or nullptr for the top level.
const CLI::App* selected_command(const CLI::App& app) {
  const std::vector<CLI::App*> selected = app.get_subcommands();
  return selected.empty() ? nullptr : selected.back();
}

/// What to say of an argument CLI11 did not expect: an unknown option with the nearest one,
/// or a stray argument.
std::string describe_extra(const CLI::App& command, const std::string& argument) {
  if (argument.size() < 2 || argument.front() != '-') {
    return fmt::format("unexpected argument \"{}\"", argument);
  }
  const std::string option = argument.substr(0, argument.find('='));
  if (command.get_option_no_throw(option) != nullptr) {
    // A known option left over: it came after "--", where nothing is an option.
    return fmt::format(
        "\"{}\" comes after \"--\", where no argument is an option (and the command takes "
        "no other arguments): remove the \"--\"",
        option);
  }
  std::vector<std::string> names;
  for (const CLI::Option* known : command.get_options([](const CLI::Option*) { return true; })) {
    for (const std::string& name : known->get_lnames()) {
      names.push_back(name);
    }
  }
  if (option.starts_with("--") && option.size() > 2) {
    if (const auto near = nearest_name(std::string_view(option).substr(2), names)) {
      return fmt::format("unknown option \"{}\"; did you mean \"--{}\"?", option, *near);
    }
  }
  return fmt::format("unknown option \"{}\"", option);
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the dynamic programme: i - 2, i - 1 and i.
  std::vector<std::size_t> before(b.size() + 1);
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    previous[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);  // a swap of neighbours
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::optional<std::string> nearest_name(std::string_view word, std::span<const std::string> names) {
  std::string lower(word);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::optional<std::string> nearest;
  std::size_t nearest_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& name : names) {
    const std::size_t distance = edit_distance(lower, name);
    const std::size_t close = std::clamp<std::size_t>(name.size() / 3, 1, 2);
    if (distance <= close && distance < nearest_distance) {
      nearest = name;
      nearest_distance = distance;
    }
  }
  if (nearest || lower.size() < 3) {
    return nearest;
  }
  std::optional<std::string> extended;  // the one name the word begins, if only one
  for (const std::string& name : names) {
    if (name.starts_with(lower)) {
      if (extended) {
        return std::nullopt;
      }
      extended = name;
    }
  }
  return extended;
}

void apply_option_conventions(CLI::App& app) {
  const CLI::Validator non_empty(
      [](std::string& value) { return value.empty() ? std::string(kEmptyValue) : std::string(); },
      "", "NON_EMPTY");
  const CLI::Validator real(
      [](std::string& value) {
        double parsed = 0.0;
        const std::string_view text = io::trim_field(value);
        if (const io::NumberParse result = io::parse_real(text, parsed);
            result != io::NumberParse::kOk) {
          return io::describe_number_failure(result, text);
        }
        value = exact_spelling(parsed);
        return std::string();
      },
      "", "REAL");
  for (CLI::Option* option : app.get_options([](CLI::Option*) { return true; })) {
    if (option->get_expected_min() == 0) {
      continue;  // a flag
    }
    // A transform goes before every check: first the empty value, then the number syntax.
    if (option->get_type_name().starts_with("FLOAT")) {
      option->transform(real);
    }
    option->transform(non_empty);
  }
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
    apply_option_conventions(*command);
  }
}

std::optional<int> prepare_arguments(const CLI::App& app, std::vector<std::string>& args) {
  // `--name=` (an empty value CLI11 would call missing) is refused as `--name ''` is.
  for (std::size_t k = 1; k < args.size() && args[k] != "--"; ++k) {
    const std::string& arg = args[k];
    if (arg.size() > 3 && arg.starts_with("--") && arg.find('=') == arg.size() - 1) {
      tmbs::io::message("tmbs: {}: {}", arg.substr(0, arg.size() - 1), kEmptyValue);
      return kExitUsage;
    }
  }
  // The command word: the first argument that is neither a top-level option nor its value.
  std::size_t at = 1;
  while (at < args.size() && args[at].size() > 1 && args[at].front() == '-' && args[at] != "--") {
    const CLI::Option* option = app.get_option_no_throw(args[at]);
    const bool value_follows = option != nullptr && option->get_expected_min() > 0 &&
                               args[at].find('=') == std::string::npos;
    at += value_follows ? 2 : 1;
  }
  if (at >= args.size() || args[at].starts_with('-') || is_command(app, args[at])) {
    return std::nullopt;  // no command word, or a known one: CLI11 goes on
  }
  if (args[at] != "help") {
    tmbs::io::message("tmbs: {}", unknown_command(app, args[at]));
    return kExitUsage;
  }
  const std::vector<std::string> rest(args.begin() + static_cast<std::ptrdiff_t>(at) + 1,
                                      args.end());
  if (rest.size() > 1 || (rest.size() == 1 && rest[0].starts_with('-'))) {
    tmbs::io::message("tmbs help: give one command, or none for the list of commands");
    return kExitUsage;
  }
  args.resize(at);
  if (!rest.empty() && rest[0] != "help") {
    if (!is_command(app, rest[0])) {
      tmbs::io::message("tmbs help: {}", unknown_command(app, rest[0]));
      return kExitUsage;
    }
    args.push_back(rest[0]);
  }
  args.emplace_back("--help");
  return std::nullopt;
}

Result<void> check_options_given_once(const CLI::App& app) {
  for (const CLI::Option* top : app.get_options([](const CLI::Option*) { return true; })) {
    if (top->count() == 0 || top->get_expected_min() == 0) {
      continue;
    }
    for (const CLI::App* command : app.get_subcommands()) {
      const CLI::Option* again = command->get_option_no_throw(top->get_name());
      if (again != nullptr && again->count() > 0) {
        return Error{fmt::format("{} given both before and after \"{}\": give it once",
                                 top->get_name(), command->get_name())};
      }
    }
  }
  return success();
}

int report_parse_error(const CLI::App& app, const CLI::ParseError& error) {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
    app.exit(error);  // the help or the version, to standard output
    if (auto written = io::finish_output(stdout); !written) {
      tmbs::io::message("tmbs: {}", written.message());
      return kExitUsage;
    }
    return kExitOk;
  }
  const CLI::App* command = selected_command(app);
  const std::string name = command == nullptr ? "" : " " + command->get_name();
  std::string what = error.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    if (const std::vector<std::string> extras = app.remaining(true); !extras.empty()) {
      what = describe_extra(command == nullptr ? app : *command, extras.front());
    }
  }
  // CLI11's "--pose: At Most 1 required but received 2": an option given more than once.
  constexpr std::string_view kAtMostOnce = ": At Most 1 required but received ";
  if (const std::size_t at = what.find(kAtMostOnce); at != std::string::npos) {
    what = fmt::format("{} may be given once (it was given {} times)", what.substr(0, at),
                       what.substr(at + kAtMostOnce.size()));
  }
  tmbs::io::message("tmbs{}: {}", name, what);
  tmbs::io::message("Run \"tmbs help{}\" for the options.", name);
  return kExitUsage;
}

}  // namespace tmbs::cli
