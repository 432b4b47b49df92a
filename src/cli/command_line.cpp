#include "tmbs/cli/command_line.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"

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

std::string_view option_placeholder(std::string_view long_name) {
  // What goes after each option that takes text: the same words as its description.
  static constexpr std::pair<std::string_view, std::string_view> kPlaceholders[] = {
      {"input", "FILE"},
      {"config", "FILE"},
      {"command", "FILE"},
      {"plot", "FILE"},
      {"output", "FILE"},
      {"animate", "FILE"},
      {"columns", "NAME,..."},
      {"format", "NAME"},
      {"solver", "NAME"},
      {"pose", "EUx,EUy,EUz,X,Y,Z"},
      {"initial-guess", "EUx,EUy,EUz,X,Y,Z"},
      {"lengths", "L1,L2,L3,L4,L5,L6"},
      {"forces", "Q1,Q2,Q3,Q4,Q5,Q6"},
      {"rates", "WX,WY,WZ,VX,VY,VZ"},
      {"stroke", "MIN,MAX"},
      {"force", "MIN,MAX"},
      {"tolerance", "EPS[,EPS2,...,EPS6]"},
      {"step", "DOF,AMPLITUDE"},
      {"sine", "DOF,AMPLITUDE,HZ"},
      {"sweep", "DOF"},
      {"levels", "Z1,Z2,..."},
      {"size", "W,H"},
      {"view", "ROT_X,ROT_Z"},
      {"actuator", "ideal|lag|hydraulic"},
      {"control", "decoupled|decentralized"},
      {"feedforward", "motion|weight"},
      {"integrator", "dopri5|rk4"},
  };
  for (const auto& [name, placeholder] : kPlaceholders) {
    if (name == long_name) {
      return placeholder;
    }
  }
  return {};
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
    // A text option's placeholder says what goes there ("--pose EUx,EUy,EUz,X,Y,Z").
    if (option->get_type_name().starts_with("TEXT") && !option->get_lnames().empty()) {
      if (const std::string_view placeholder = option_placeholder(option->get_lnames().front());
          !placeholder.empty()) {
        option->type_name(std::string(placeholder));
      }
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

std::size_t command_word_index(const CLI::App& app, const std::vector<std::string>& args) {
  // The first argument that is neither a top-level option nor its value.
  std::size_t at = 1;
  while (at < args.size() && args[at].size() > 1 && args[at].front() == '-' && args[at] != "--") {
    const CLI::Option* option = app.get_option_no_throw(args[at]);
    const bool value_follows = option != nullptr && option->get_expected_min() > 0 &&
                               args[at].find('=') == std::string::npos;
    at += value_follows ? 2 : 1;
  }
  return at;
}

std::string_view command_word(const CLI::App& app, const std::vector<std::string>& args) {
  const std::size_t at = command_word_index(app, args);
  if (at >= args.size() || args[at].starts_with('-')) {
    return {};
  }
  return args[at];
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
  const std::size_t at = command_word_index(app, args);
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

namespace {

/// The shape of a line of help: its indentation, the column its continuation lines start at
/// (an option's or a definition's description column, after the run of spaces that follows
/// its name; else its indentation; four more for an example command) and whether it is an
/// example command (a line of its own, continued with a backslash).
struct LineShape {
  std::size_t lead = 0;
  std::size_t hang = 0;
  bool command = false;
  bool definition = false;
};

LineShape line_shape(std::string_view line) {
  LineShape shape;
  shape.lead = std::min(line.find_first_not_of(' '), line.size());
  const std::string_view body = line.substr(shape.lead);
  shape.command = body.starts_with("tmbs ") || body.starts_with("printf ");
  shape.hang = shape.lead;
  if (shape.command) {
    shape.hang = shape.lead + 4;
  } else if (shape.lead > 0) {
    const std::size_t gap = line.find("  ", shape.lead);
    if (gap != std::string_view::npos && line.find_first_not_of(' ', gap) != line.npos) {
      shape.hang = line.find_first_not_of(' ', gap);
      shape.definition = true;
    }
  }
  return shape;
}

/// Appends one line of help wrapped to `width` (see wrap_help).
void wrap_line(std::string_view line, std::size_t width, std::string& out) {
  const LineShape shape = line_shape(line);
  const std::size_t lead = shape.lead;
  const bool command = shape.command;
  std::size_t hang = shape.hang;
  if (hang + 20 > width) {
    hang = std::min(lead + 4, width / 2);
  }
  // A command goes on to the next line as the shell reads it: a backslash at the end.
  const std::string_view continued = command ? " \\" : "";
  std::size_t indent = 0;  // the spaces written before `line`
  while (indent + line.size() > width) {
    // The last space with the text before it within the room left.
    const std::size_t room = width - indent - continued.size();
    const std::size_t start = std::min(line.find_first_not_of(' '), line.size());
    std::size_t cut = std::string_view::npos;
    for (std::size_t k = start + 1; k < line.size() && k <= room; ++k) {
      if (line[k] == ' ' && line[k - 1] != ' ') {
        cut = k;
      }
    }
    if (cut == std::string_view::npos) {
      break;  // a word longer than the line: left whole
    }
    out.append(indent, ' ');
    out.append(line.substr(0, cut));
    out.append(continued);
    out.push_back('\n');
    line = line.substr(std::min(line.find_first_not_of(' ', cut), line.size()));
    indent = hang;
  }
  out.append(indent, ' ');
  out.append(line);
  out.push_back('\n');
}

}  // namespace

std::string wrap_help(std::string_view text, std::size_t width) {
  // The lines, each joined to the one before where it goes on with its text (a paragraph's
  // next line at its indentation, a description's at its column), then wrapped.
  std::vector<std::string> logical;
  LineShape last;
  bool joinable = false;
  const bool ends_with_break = text.ends_with('\n');
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    const LineShape shape = line_shape(line);
    const bool blank = shape.lead == line.size();
    // (An option's line, "Usage: ..." and a new definition start lines of their own.)
    const std::string_view body = line.substr(shape.lead);
    if (joinable && !blank && !shape.command && shape.lead == last.hang && !body.starts_with('-') &&
        !body.starts_with("Usage:") && !(shape.definition && shape.lead == last.lead)) {
      logical.back() += ' ';
      logical.back() += line.substr(shape.lead);
    } else {
      logical.emplace_back(line);
      last = shape;
    }
    joinable = !blank && !last.command && !line.ends_with(':');
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
  }
  std::string out;
  for (const std::string& line : logical) {
    wrap_line(line, width, out);
  }
  if (!ends_with_break && !out.empty()) {
    out.pop_back();  // the text did not end with a line break
  }
  return out;
}

std::size_t help_width() {
  const std::size_t width = io::text_width_limit(stdout);
  return width == 0 ? 80 : std::max<std::size_t>(width, 40);
}

int report_parse_error(const CLI::App& app, const CLI::ParseError& error) {
  const bool help = dynamic_cast<const CLI::CallForHelp*>(&error) != nullptr;
  const bool all_help = dynamic_cast<const CLI::CallForAllHelp*>(&error) != nullptr;
  if (help || all_help) {
    // The help of the command asked for, wrapped to the terminal (80 columns in a pipe).
    const std::string text =
        app.help("", all_help ? CLI::AppFormatMode::All : CLI::AppFormatMode::Normal);
    const std::string wrapped = wrap_help(text, help_width());
    std::fwrite(wrapped.data(), 1, wrapped.size(), stdout);
    if (auto written = io::finish_output(stdout); !written) {
      tmbs::io::message("tmbs: {}", written.message());
      return kExitUsage;
    }
    return kExitOk;
  }
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
    app.exit(error);  // the version, to standard output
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
