// tmbs servo's command: a step, a sine, a command file (its header's columns and units, then
// its rows) or the samples the Python module gives.

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "tmbs/app/servo_options.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/units.hpp"

namespace tmbs::app {
namespace {

/// Where a command file's T and six pose columns are, and how each converts.
struct CommandColumns {
  std::array<std::size_t, 7> columns{};
  std::array<io::UnitScale, 7> scales{};
  std::array<bool, 7> implicit_radians{};
};

/// The columns T, EUx, EUy, EUz, X, Y, Z of a command file's header, or what is wrong; the
/// messages begin with `where`.
Result<CommandColumns> command_columns(const io::CsvHeader& header, bool degrees,
                                       const std::string& where) {
  CommandColumns found_columns;
  constexpr std::array<std::string_view, 7> names = {"T", "EUx", "EUy", "EUz", "X", "Y", "Z"};
  for (std::size_t i = 0; i < 7; ++i) {
    const auto found = header.find(names[i]);
    if (!found) {
      const auto near = header.nearest(names[i], names);
      return Error{fmt::format("{}: no column {}{} (the file needs T, EUx, EUy, EUz, X, Y, Z)",
                               where, names[i],
                               near ? fmt::format(" (the header has \"{}\": did you mean {}?)",
                                                  header.title(*near), names[i])
                                    : std::string())};
    }
    const std::string_view unit = io::column_unit(header.title(*found));
    const io::Quantity quantity = io::quantity_of_column(names[i]);
    const Result<io::UnitScale> scale =
        io::input_scale(quantity, unit, degrees, header.title(*found));
    if (!scale) {
      return Error{fmt::format("{}: {}", where, scale.message())};
    }
    found_columns.columns[i] = *found;
    found_columns.scales[i] = *scale;
    found_columns.implicit_radians[i] =
        quantity == io::Quantity::kAngle && unit.empty() && !degrees;
  }
  return found_columns;
}

/// The time and the pose of the reader's current row appended to `command`, or what is wrong
/// with the row; the messages begin with `where`.
Result<void> read_command_row(const io::CsvReader& reader, const io::CsvHeader& header,
                              const CommandColumns& c, const std::string& where,
                              const Spelling& spelling, sim::ServoCommand& command) {
  const auto fields = reader.fields();
  if (fields.size() != header.size()) {
    return Error{fmt::format("{}: line {}: {} fields, the header has {}", where, reader.line(),
                             fields.size(), header.size())};
  }
  double values[7];
  for (std::size_t i = 0; i < 7; ++i) {
    double value = 0.0;
    const io::NumberParse parsed = io::parse_number(fields[c.columns[i]], value);
    if (parsed != io::NumberParse::kOk) {
      return Error{fmt::format("{}: line {}, column {}: {}", where, reader.line(),
                               header.title(c.columns[i]),
                               io::describe_number_failure(parsed, fields[c.columns[i]]))};
    }
    values[i] = c.scales[i](value);
    if (c.implicit_radians[i] && io::radians_note_due(values[i])) {
      io::note_angle_in_radians(values[i], fmt::format("{}: line {}", where, reader.line()),
                                spelling.usage(Setting::kDegrees));
    }
  }
  command.time_s.push_back(values[0]);
  Vector6d pose;
  pose << values[1], values[2], values[3], values[4], values[5], values[6];
  command.pose.push_back(pose);
  return success();
}

/// The trajectory of --command FILE: T and the six pose columns (names in any case; the
/// header's units converted, tmbs/io/units.hpp; angles without a unit in degrees with
/// --degrees); the messages name the file as `spelling` gives the command.
Result<void> read_command_file(const std::string& path, bool degrees, const Spelling& spelling,
                               Setting setting, sim::ServoCommand& command) {
  std::FILE* file = path == "-" ? stdin : std::fopen(path.c_str(), "r");
  if (file == nullptr) {
    return Error{fmt::format("{}: cannot open \"{}\"", spelling.name(setting), path)};
  }
  const std::string where = spelling.given(setting, path);
  io::CsvReader reader(file);
  Result<void> outcome = success();
  io::CsvHeader header;
  CommandColumns columns;
  bool have_header = false;
  while (true) {
    const io::CsvReadStatus status = reader.next();
    if (status == io::CsvReadStatus::kEnd) {
      break;
    }
    if (status == io::CsvReadStatus::kError) {
      outcome = Error{fmt::format("{}: {}", where, reader.error())};  // it names the line
      break;
    }
    if (!have_header) {
      header = io::CsvHeader(reader.fields());
      Result<CommandColumns> found = command_columns(header, degrees, where);
      if (!found) {
        outcome = found.error();
        break;
      }
      columns = *found;
      have_header = true;
      continue;
    }
    outcome = read_command_row(reader, header, columns, where, spelling, command);
    if (!outcome) {
      break;
    }
  }
  if (file != stdin) {
    std::fclose(file);
  }
  if (outcome && command.time_s.empty()) {
    outcome = Error{fmt::format("{}: no rows", where)};
  }
  return outcome;
}

}  // namespace

Result<void> read_pose_file(const std::string& path, bool degrees, const Spelling& spelling,
                            Setting setting, sim::ServoCommand& samples) {
  samples = sim::ServoCommand{};
  samples.kind = sim::ServoCommand::Kind::kTrajectory;
  return read_command_file(path, degrees, spelling, setting, samples);
}

double angle_input_scale(bool degrees, int dof) {
  return degrees && dof < 3 ? std::numbers::pi / 180.0 : 1.0;
}

/// The command of `a` (a step, a sine, a command file or its samples) into `c`, or what is
/// wrong with it.
Result<void> servo_command(const ServoSettings& a, sim::ServoCommand& c) {
  const Spelling& spelling = a.spelling;
  if (a.step) {
    if (!*a.step) {
      return a.step->error();
    }
    const DofValues& step = **a.step;
    Result<int> dof = dof_values(step, spelling.name(Setting::kStep), 1);
    if (!dof) {
      return dof.error();
    }
    c.kind = sim::ServoCommand::Kind::kStep;
    c.dof = *dof;
    c.amplitude = step.values[0] * angle_input_scale(a.degrees, *dof);
  } else if (a.sine) {
    if (!*a.sine) {
      return a.sine->error();
    }
    const DofValues& sine = **a.sine;
    Result<int> dof = dof_values(sine, spelling.name(Setting::kSine), 2);
    if (!dof) {
      return dof.error();
    }
    c.kind = sim::ServoCommand::Kind::kSine;
    c.dof = *dof;
    c.amplitude = sine.values[0] * angle_input_scale(a.degrees, *dof);
    c.frequency_hz = sine.values[1];
  } else if (!a.command_file.empty()) {
    c.kind = sim::ServoCommand::Kind::kTrajectory;
    if (auto read = read_command_file(a.command_file, a.degrees, spelling, Setting::kCommand, c);
        !read) {
      return read;
    }
  } else if (a.command_samples) {
    c = *a.command_samples;
    c.kind = sim::ServoCommand::Kind::kTrajectory;
    if (c.time_s.empty()) {
      return Error{fmt::format("{}: no rows", spelling.name(Setting::kCommand))};
    }
  }
  return success();
}

}  // namespace tmbs::app
