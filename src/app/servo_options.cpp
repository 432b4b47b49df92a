// tmbs servo's options: the command (step, sine, a command file or a sweep), the controller,
// the actuator model and the limits, from the options given and the configuration.

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/dynamics_output.hpp"
#include "tmbs/app/option_numbers.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/config/actuator.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/units.hpp"

namespace tmbs::app {
namespace {

/// The trajectory of --command FILE: T and the six pose columns (names in any case; the
/// header's units converted, tmbs/io/units.hpp; angles without a unit in degrees with
/// --degrees); the messages name the file as `spelling` gives the command.
Result<void> read_command_file(const std::string& path, bool degrees, const Spelling& spelling,
                               sim::ServoCommand& command) {
  std::FILE* file = path == "-" ? stdin : std::fopen(path.c_str(), "r");
  if (file == nullptr) {
    return Error{fmt::format("{}: cannot open \"{}\"", spelling.name(Setting::kCommand), path)};
  }
  const std::string where = spelling.given(Setting::kCommand, path);
  io::CsvReader reader(file);
  Result<void> outcome = success();
  io::CsvHeader header;
  std::array<std::size_t, 7> columns{};
  std::array<io::UnitScale, 7> scales{};
  std::array<bool, 7> implicit_radians{};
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
      constexpr std::array<std::string_view, 7> names = {"T", "EUx", "EUy", "EUz", "X", "Y", "Z"};
      for (std::size_t i = 0; i < 7; ++i) {
        const auto found = header.find(names[i]);
        if (!found) {
          const auto near = header.nearest(names[i], names);
          outcome = Error{fmt::format(
              "{}: no column {}{} (the file needs T, EUx, EUy, EUz, X, Y, Z)", where, names[i],
              near ? fmt::format(" (the header has \"{}\": did you mean {}?)", header.title(*near),
                                 names[i])
                   : std::string())};
          break;
        }
        const std::string_view unit = io::column_unit(header.title(*found));
        const io::Quantity quantity = io::quantity_of_column(names[i]);
        const Result<io::UnitScale> scale =
            io::input_scale(quantity, unit, degrees, header.title(*found));
        if (!scale) {
          outcome = Error{fmt::format("{}: {}", where, scale.message())};
          break;
        }
        columns[i] = *found;
        scales[i] = *scale;
        implicit_radians[i] = quantity == io::Quantity::kAngle && unit.empty() && !degrees;
      }
      if (!outcome) {
        break;
      }
      have_header = true;
      continue;
    }
    const auto fields = reader.fields();
    if (fields.size() != header.size()) {
      outcome = Error{fmt::format("{}: line {}: {} fields, the header has {}", where, reader.line(),
                                  fields.size(), header.size())};
      break;
    }
    double values[7];
    for (std::size_t i = 0; i < 7; ++i) {
      double value = 0.0;
      const io::NumberParse parsed = io::parse_number(fields[columns[i]], value);
      if (parsed != io::NumberParse::kOk) {
        outcome = Error{fmt::format("{}: line {}, column {}: {}", where, reader.line(),
                                    header.title(columns[i]),
                                    io::describe_number_failure(parsed, fields[columns[i]]))};
        break;
      }
      values[i] = scales[i](value);
      if (implicit_radians[i] && io::radians_note_due(values[i])) {
        io::note_angle_in_radians(values[i], fmt::format("{}: line {}", where, reader.line()),
                                  spelling.usage(Setting::kDegrees));
      }
    }
    if (!outcome) {
      break;
    }
    command.time_s.push_back(values[0]);
    Vector6d pose;
    pose << values[1], values[2], values[3], values[4], values[5], values[6];
    command.pose.push_back(pose);
  }
  if (file != stdin) {
    std::fclose(file);
  }
  if (outcome && command.time_s.empty()) {
    outcome = Error{fmt::format("{}: no rows", where)};
  }
  return outcome;
}

/// For an amplitude in degree of freedom `dof` (0..2 the angles): pi/180 with --degrees.
double angle_input_scale(bool degrees, int dof) {
  return degrees && dof < 3 ? std::numbers::pi / 180.0 : 1.0;
}

}  // namespace

Result<int> dof_index(std::string_view name, std::string_view option) {
  const int dof = sim::dof_index(std::string(name));
  if (dof < 0) {
    return Error{
        fmt::format("{} needs a degree of freedom EUx, EUy, EUz, X, Y or Z first (got "
                    "\"{}\")",
                    option, name)};
  }
  return dof;
}

Result<int> dof_values(const DofValues& given, std::string_view option, std::size_t count) {
  const Result<int> dof = dof_index(given.dof, option);
  if (!dof) {
    return dof;
  }
  if (count == 0 && !given.values.empty()) {
    return Error{fmt::format("{} takes only a degree of freedom (got {} number(s) after it)",
                             option, given.values.size())};
  }
  if (count > 0 && given.values.empty()) {
    return Error{fmt::format("{} needs {} number(s) after the degree of freedom", option, count)};
  }
  if (given.values.size() != count) {
    return Error{
        fmt::format("{}: expected {} numbers, found {}", option, count, given.values.size())};
  }
  if (auto numbers = check_option_numbers(given.values, option); !numbers) {
    return numbers.error();
  }
  return dof;
}

Result<DofValues> read_dof_values(const std::string& text, std::string_view option,
                                  std::size_t count) {
  const auto comma = text.find(',');
  DofValues given{text.substr(0, comma), {}};
  if (auto dof = dof_index(given.dof, option); !dof) {
    return dof.error();
  }
  if (count == 0) {
    if (comma != std::string::npos) {
      return Error{fmt::format("{} takes only a degree of freedom (got \"{}\")", option, text)};
    }
    return given;
  }
  if (comma == std::string::npos) {
    return given;  // no numbers: dof_values says how many it needs
  }
  given.values.resize(count);
  if (auto parsed = io::parse_values(text.substr(comma + 1), option, given.values); !parsed) {
    return parsed.error();
  }
  return given;
}

namespace {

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
    if (auto read = read_command_file(a.command_file, a.degrees, spelling, c); !read) {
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

}  // namespace

Result<void> servo_options(const Platform& platform, const std::string& config_path,
                           const ServoSettings& a, sim::ServoOptions& options) {
  const Spelling& spelling = a.spelling;
  const int forms = static_cast<int>(a.step.has_value()) + static_cast<int>(a.sine.has_value()) +
                    static_cast<int>(!a.command_file.empty()) +
                    static_cast<int>(a.sweep.has_value()) +
                    static_cast<int>(a.command_samples.has_value());
  if (forms > 1) {
    return Error{fmt::format("give one of {}, {}, {} and {}", spelling.name(Setting::kStep),
                             spelling.name(Setting::kSine), spelling.name(Setting::kCommand),
                             spelling.name(Setting::kSweep))};
  }
  ServoParameters& p = options.servo;
  if (a.control == "decoupled") {
    p.scheme = ControlScheme::kDecoupled;
  } else if (a.control == "decentralized") {
    p.scheme = ControlScheme::kDecentralized;
  } else {
    return Error{fmt::format("{} must be decoupled or decentralized (got \"{}\")",
                             spelling.name(Setting::kControl), a.control)};
  }
  const std::string feedforward =
      a.feedforward.empty() ? (a.sweep ? "weight" : "motion") : a.feedforward;
  if (feedforward == "motion") {
    p.feedforward = Feedforward::kMotion;
  } else if (feedforward == "weight") {
    p.feedforward = Feedforward::kWeight;
  } else {
    return Error{fmt::format("{} must be motion or weight (got \"{}\")",
                             spelling.name(Setting::kFeedforward), feedforward)};
  }
  p.integral = a.integral;
  p.natural_frequency_hz = a.frequency_hz;
  p.damping = a.damping;
  p.actuator_bandwidth_hz = a.actuator_bandwidth_hz;
  if (a.actuator == "ideal") {
    p.actuator = ActuatorType::kIdeal;
  } else if (a.actuator == "lag") {
    p.actuator = ActuatorType::kLag;
  } else if (a.actuator == "hydraulic") {
    p.actuator = ActuatorType::kHydraulic;
    Result<HydraulicParameters> h =
        config::load_actuator_table(config_path, spelling.given(Setting::kActuator, "hydraulic"),
                                    spelling.usage(Setting::kConfig));
    if (!h) {
      return h.error();
    }
    p.hydraulic = *h;
  } else {
    return Error{fmt::format("{} must be ideal, lag or hydraulic (got \"{}\")",
                             spelling.name(Setting::kActuator), a.actuator)};
  }
  // The configuration's [limits] force bounds saturate every actuator model; --force wins.
  if (const ActuatorLimits& configured = platform.limits;
      configured.min_force || configured.max_force) {
    p.force_min_lb = configured.min_force.value_or(p.force_min_lb);
    p.force_max_lb = configured.max_force.value_or(p.force_max_lb);
  }
  if (a.force) {
    if (!*a.force) {
      return a.force->error();
    }
    const std::array<double, 2>& limits = **a.force;
    if (!(limits[0] < limits[1])) {
      return Error{
          fmt::format("{} needs MIN < MAX (got {})", spelling.usage(Setting::kForce),
                      spelling.pair(fmt::format("{}", limits[0]), fmt::format("{}", limits[1])))};
    }
    p.force_min_lb = limits[0];
    p.force_max_lb = limits[1];
  }
  if (const ServoParameterProblem problem = servo_parameter_problem(p);
      problem != ServoParameterProblem::kNone) {
    return Error{std::string(describe(problem))};
  }
  if (auto command = servo_command(a, options.command); !command) {
    return command;
  }
  options.end_time_s = a.end_time_s;
  options.communication_interval_s = a.interval_s;
  options.relative_tolerance = a.rtol;
  options.absolute_tolerance = a.atol;
  options.names = {spelling.name(Setting::kEndTime), spelling.name(Setting::kActuatorBandwidth)};
  return sim::validate_servo(platform, options);
}

Result<sim::SweepOptions> sweep_options(const ServoSettings& arguments) {
  const Spelling& spelling = arguments.spelling;
  sim::SweepOptions sweep;
  sweep.names = {spelling.name(Setting::kFromHz), spelling.name(Setting::kToHz),
                 spelling.name(Setting::kPoints)};
  if (!arguments.sweep) {
    return Error{fmt::format("{}: no degree of freedom given", spelling.name(Setting::kSweep))};
  }
  if (!*arguments.sweep) {
    return arguments.sweep->error();
  }
  Result<int> dof = dof_values(**arguments.sweep, spelling.name(Setting::kSweep), 0);
  if (!dof) {
    return dof.error();
  }
  sweep.dof = *dof;
  sweep.from_hz = arguments.from_hz;
  sweep.to_hz = arguments.to_hz;
  sweep.points = arguments.points;
  sweep.amplitude = arguments.amplitude * angle_input_scale(arguments.degrees, *dof);
  if (auto error = sim::validate_sweep(sweep); !error) {
    return error.error();
  }
  return sweep;
}

std::vector<io::Column> servo_columns() {
  std::vector<io::Column> columns = simulate_columns(false);
  for (int i = 1; i <= 6; ++i) {
    columns.push_back({fmt::format("CMD_L{}", i), "in", 6});
  }
  for (int i = 1; i <= 6; ++i) {
    // ERR, not E: simulate's E0..E3 are the Euler parameters.
    columns.push_back({fmt::format("ERR{}", i), "in", 3, true});
  }
  for (int i = 1; i <= 6; ++i) {
    columns.push_back({fmt::format("Q{}", i), "lb", 3});
  }
  return columns;
}

void servo_cells(const sim::ServoSample& s, std::vector<io::Cell>& cells) {
  sim::Sample sample;
  sample.time_s = s.time_s;
  sample.state = s.state;
  sample.report = s.report;
  simulate_cells(sample, false, cells);
  for (int i = 0; i < 6; ++i) {
    cells.emplace_back(s.command.length(i));
  }
  for (int i = 0; i < 6; ++i) {
    cells.emplace_back(s.loop.error(i));
  }
  for (int i = 0; i < 6; ++i) {
    cells.emplace_back(s.loop.force_lb(i));
  }
}

std::vector<io::Column> sweep_columns(int dof) {
  std::vector<io::Column> columns = {
      {"frequency", "Hz", 4}, {"gain", "dB", 4}, {"phase", "deg", 3}};
  for (int j = 0; j < 6; ++j) {
    if (j != dof) {
      columns.push_back(
          {fmt::format("to_{}", sim::kDofNames[static_cast<std::size_t>(j)]), "dB", 2});
    }
  }
  columns.push_back({"status", "", 0});
  return columns;
}

void sweep_cells(const sim::SweepPoint& point, int dof, std::vector<io::Cell>& cells) {
  cells.clear();
  const bool ok = point.status == Status::kOk;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  cells.emplace_back(point.frequency_hz);
  cells.emplace_back(ok ? point.gain_db : nan);
  cells.emplace_back(ok ? point.phase_deg : nan);
  for (int j = 0; j < 6; ++j) {
    if (j != dof) {
      cells.emplace_back(ok ? point.response_db[static_cast<std::size_t>(j)] : nan);
    }
  }
  cells.emplace_back(ok ? std::string_view("ok") : describe(point.status));
}

std::string describe_bandwidth(const sim::SweepResult& result, const sim::SweepOptions& sweep,
                               const Spelling& spelling) {
  const auto gain_at = [&](std::size_t k) {
    return fmt::format("{:.2f} dB at {:.4g} Hz", result.points[k].gain_db,
                       result.points[k].frequency_hz);
  };
  switch (result.place) {
    case sim::BandwidthPlace::kBetween:
      return fmt::format(
          "-3 dB bandwidth {:.4g} Hz (refined between {:.4g} and {:.4g} Hz by {} more "
          "frequencies)",
          result.bandwidth_hz, result.bracket_lo_hz, result.bracket_hi_hz, result.refinements);
    case sim::BandwidthPlace::kBelowRange:
      return fmt::format(
          "the -3 dB bandwidth is below the sweep: {} already (sweep from a lower {})", gain_at(0),
          spelling.name(Setting::kFromHz));
    case sim::BandwidthPlace::kAboveRange:
      return fmt::format(
          "the -3 dB bandwidth is above the sweep: {} at the last frequency (sweep to a higher "
          "{})",
          gain_at(result.points.size() - 1), spelling.name(Setting::kToHz));
    case sim::BandwidthPlace::kTooFewPoints:
      return fmt::format(
          "too few points to bracket the -3 dB bandwidth: one frequency, {} (give {} or more "
          "and {} below {})",
          gain_at(0), spelling.given(Setting::kPoints, "2"), spelling.name(Setting::kFromHz),
          spelling.name(Setting::kToHz));
    case sim::BandwidthPlace::kNone:
      break;
  }
  return fmt::format("no -3 dB bandwidth: a sweep point between {} and {} Hz failed", sweep.from_hz,
                     sweep.to_hz);
}

}  // namespace tmbs::app
