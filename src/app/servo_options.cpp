// tmbs servo's options: the controller, the actuator model and the limits, from the options
// given and the configuration, with the command (servo_command.cpp) or a sweep; the columns
// and cells of the tables.

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/dynamics_output.hpp"
#include "tmbs/app/option_numbers.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/config/actuator.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::app {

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

/// The control scheme, the feedforward and the gains of `a` into `p`, or what is wrong.
Result<void> controller_parameters(const ServoSettings& a, ServoParameters& p) {
  const Spelling& spelling = a.spelling;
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
  return success();
}

/// The actuator model of `a` (a hydraulic one's [actuator] table from `config_path`) and its
/// force bounds (the configuration's [limits], then --force) into `p`, or what is wrong.
Result<void> actuator_parameters(const Platform& platform, const std::string& config_path,
                                 const ServoSettings& a, ServoParameters& p) {
  const Spelling& spelling = a.spelling;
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
    p.hydraulic.pressure_feedback_per_psi =
        a.pressure_feedback.value_or(p.hydraulic.pressure_feedback_per_psi);
    p.hydraulic.velocity_feedforward =
        a.velocity_feedforward.value_or(p.hydraulic.velocity_feedforward);
  } else {
    return Error{fmt::format("{} must be ideal, lag or hydraulic (got \"{}\")",
                             spelling.name(Setting::kActuator), a.actuator)};
  }
  if (p.actuator != ActuatorType::kHydraulic && (a.pressure_feedback || a.velocity_feedforward)) {
    return Error{fmt::format("{} and {} are of the hydraulic actuator: give {}",
                             spelling.name(Setting::kPressureFeedback),
                             spelling.name(Setting::kVelocityFeedforward),
                             spelling.given(Setting::kActuator, "hydraulic"))};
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
  return success();
}

}  // namespace

Result<void> loop_parameters(const Platform& platform, const std::string& config_path,
                             const ServoSettings& settings, ServoParameters& parameters) {
  if (auto controller = controller_parameters(settings, parameters); !controller) {
    return controller;
  }
  if (auto actuator = actuator_parameters(platform, config_path, settings, parameters); !actuator) {
    return actuator;
  }
  if (const ServoParameterProblem problem = servo_parameter_problem(parameters);
      problem != ServoParameterProblem::kNone) {
    return Error{std::string(describe(problem))};
  }
  return success();
}

Result<ServoParameters> measured_loop(const Platform& platform, const std::string& config_path,
                                      const ServoSettings& settings) {
  ServoSettings measured = settings;
  if (measured.feedforward.empty()) {
    measured.feedforward = "weight";  // as a sweep's: the feedback loop alone
  }
  ServoParameters parameters;
  if (auto loop = loop_parameters(platform, config_path, measured, parameters); !loop) {
    return loop.error();
  }
  return parameters;
}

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
  if (auto loop = loop_parameters(platform, config_path, a, options.servo); !loop) {
    return loop;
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
