// tmbs servo: the platform dynamics of simulate under six closed actuator loops (the report's
// comprehensive model, section 5.10.1), and its closed-loop frequency response.

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/dynamics_output.hpp"
#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/config/actuator.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/servo.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::cli {
namespace {

struct ServoArguments {
  std::string step;
  std::string sine;
  std::string command_file;
  std::string sweep;
  std::string control = "decoupled";
  std::string feedforward;
  std::string actuator = "ideal";
  std::string force;
  std::string format = "auto";
  std::string plot;
  double frequency_hz = 5.0;
  double damping = 0.7;
  double actuator_bandwidth_hz = 20.0;
  double end_time_s = 2.0;
  double interval_s = 0.005;
  double rtol = 1e-10;
  double atol = 1e-10;
  double from_hz = 0.5;
  double to_hz = 50.0;
  int points = 25;
  double amplitude = 0.01;
  bool integral = false;
};

/// Draws the Bode diagram of a sweep (gain and phase against log frequency) with gnuplot; an
/// empty string, or what failed.
std::string render_bode(const sim::SweepResult& result, const std::string& output_path,
                        PlotFormat format, const std::string& title) {
  // The points inline, as a datablock: no data file to write and remove.
  std::string script = fmt::format(
      "set terminal {} size 1000,800 enhanced font 'sans,11'\n"
      "set output {}\n"
      "$bode << EOD\n",
      format == PlotFormat::kPng ? "pngcairo" : "svg", gnuplot_single_quoted(output_path));
  for (const sim::SweepPoint& point : result.points) {
    if (point.status == Status::kOk) {
      script += fmt::format("{} {} {}\n", point.frequency_hz, point.gain_db, point.phase_deg);
    }
  }
  script += fmt::format(
      "EOD\n"
      "set multiplot layout 2,1 title {}\n"
      "set logscale x\nset grid\nset xlabel 'frequency [Hz]'\n"
      "set ylabel 'gain [dB]'\nplot $bode using 1:2 with linespoints notitle, -3 with lines dt 2 "
      "title '-3 dB'\n"
      "set ylabel 'phase [deg]'\nplot $bode using 1:3 with linespoints notitle\n"
      "unset multiplot\n",
      gnuplot_single_quoted(title));
  const Result<void> drawn = run_gnuplot(script, output_path);
  return drawn ? std::string() : drawn.message();
}

/// "DOF,NUMBER[,NUMBER]": the dof's index and the numbers, or what is wrong.
Result<int> parse_dof_values(const std::string& text, const char* option,
                             std::span<double> values) {
  const auto comma = text.find(',');
  const std::string name = text.substr(0, comma);
  const int dof = sim::dof_index(name);
  if (dof < 0) {
    return Error{
        fmt::format("{} needs a degree of freedom EUx, EUy, EUz, X, Y or Z first (got "
                    "\"{}\")",
                    option, name)};
  }
  if (values.empty()) {
    if (comma != std::string::npos) {
      return Error{fmt::format("{} takes only a degree of freedom (got \"{}\")", option, text)};
    }
    return dof;
  }
  if (comma == std::string::npos) {
    return Error{
        fmt::format("{} needs {} number(s) after the degree of freedom", option, values.size())};
  }
  if (auto parsed = io::parse_values(text.substr(comma + 1), option, values); !parsed) {
    return parsed.error();
  }
  return dof;
}

/// The trajectory of --command FILE: T and the six pose columns.
Result<void> read_command_file(const std::string& path, sim::ServoCommand& command) {
  std::FILE* file = path == "-" ? stdin : std::fopen(path.c_str(), "r");
  if (file == nullptr) {
    return Error{fmt::format("--command: cannot open \"{}\"", path)};
  }
  io::CsvReader reader(file);
  Result<void> outcome = success();
  io::CsvHeader header;
  std::array<std::size_t, 7> columns{};
  bool have_header = false;
  while (true) {
    const io::CsvReadStatus status = reader.next();
    if (status == io::CsvReadStatus::kEnd) {
      break;
    }
    if (status == io::CsvReadStatus::kError) {
      outcome =
          Error{fmt::format("--command {}: line {}: {}", path, reader.line(), reader.error())};
      break;
    }
    if (!have_header) {
      header = io::CsvHeader(reader.fields());
      const char* names[] = {"T", "EUx", "EUy", "EUz", "X", "Y", "Z"};
      for (std::size_t i = 0; i < 7; ++i) {
        const auto found = header.find(names[i]);
        if (!found) {
          outcome =
              Error{fmt::format("--command {}: no column {} (the file needs T, EUx, EUy, "
                                "EUz, X, Y, Z)",
                                path, names[i])};
          break;
        }
        columns[i] = *found;
      }
      if (!outcome) {
        break;
      }
      have_header = true;
      continue;
    }
    const auto fields = reader.fields();
    if (fields.size() != header.size()) {
      outcome = Error{fmt::format("--command {}: line {}: {} fields, the header has {}", path,
                                  reader.line(), fields.size(), header.size())};
      break;
    }
    double values[7];
    for (std::size_t i = 0; i < 7; ++i) {
      double value = 0.0;
      const io::NumberParse parsed = io::parse_number(fields[columns[i]], value);
      if (parsed != io::NumberParse::kOk) {
        outcome = Error{fmt::format("--command {}: line {}, column {}: {}", path, reader.line(),
                                    header.title(columns[i]),
                                    io::describe_number_failure(parsed, fields[columns[i]]))};
        break;
      }
      values[i] = value;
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
    outcome = Error{fmt::format("--command {}: no rows", path)};
  }
  return outcome;
}

/// The options of a run from the arguments, or what is wrong with them.
Result<void> servo_options(const CommandContext& context, const ServoArguments& a,
                           sim::ServoOptions& options) {
  const int forms = static_cast<int>(!a.step.empty()) + static_cast<int>(!a.sine.empty()) +
                    static_cast<int>(!a.command_file.empty()) + static_cast<int>(!a.sweep.empty());
  if (forms > 1) {
    return Error{"give one of --step, --sine, --command and --sweep"};
  }
  ServoParameters& p = options.servo;
  if (a.control == "decoupled") {
    p.scheme = ControlScheme::kDecoupled;
  } else if (a.control == "decentralized") {
    p.scheme = ControlScheme::kDecentralized;
  } else {
    return Error{
        fmt::format("--control must be decoupled or decentralized (got \"{}\")", a.control)};
  }
  const std::string feedforward =
      a.feedforward.empty() ? (a.sweep.empty() ? "motion" : "weight") : a.feedforward;
  if (feedforward == "motion") {
    p.feedforward = Feedforward::kMotion;
  } else if (feedforward == "weight") {
    p.feedforward = Feedforward::kWeight;
  } else {
    return Error{fmt::format("--feedforward must be motion or weight (got \"{}\")", feedforward)};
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
    Result<HydraulicParameters> h = config::load_actuator_table(context.config_path);
    if (!h) {
      return h.error();
    }
    p.hydraulic = *h;
  } else {
    return Error{
        fmt::format("--actuator must be ideal, lag or hydraulic (got \"{}\")", a.actuator)};
  }
  // The configuration's [limits] force bounds saturate every actuator model; --force wins.
  if (const ActuatorLimits& configured = context.platform.limits;
      configured.min_force || configured.max_force) {
    p.force_min_lb = configured.min_force.value_or(p.force_min_lb);
    p.force_max_lb = configured.max_force.value_or(p.force_max_lb);
  }
  if (!a.force.empty()) {
    double limits[2];
    if (auto parsed = io::parse_values(a.force, "--force", std::span<double>(limits, 2)); !parsed) {
      return parsed.error();
    }
    if (!(limits[0] < limits[1])) {
      return Error{
          fmt::format("--force MIN,MAX needs MIN < MAX (got {},{})", limits[0], limits[1])};
    }
    p.force_min_lb = limits[0];
    p.force_max_lb = limits[1];
  }
  if (const std::string error = servo_parameters_error(p); !error.empty()) {
    return Error{error};
  }
  sim::ServoCommand& c = options.command;
  if (!a.step.empty()) {
    double amplitude = 0.0;
    Result<int> dof = parse_dof_values(a.step, "--step", std::span<double>(&amplitude, 1));
    if (!dof) {
      return dof.error();
    }
    c.kind = sim::ServoCommand::Kind::kStep;
    c.dof = *dof;
    c.amplitude = amplitude;
  } else if (!a.sine.empty()) {
    double values[2];
    Result<int> dof = parse_dof_values(a.sine, "--sine", std::span<double>(values, 2));
    if (!dof) {
      return dof.error();
    }
    c.kind = sim::ServoCommand::Kind::kSine;
    c.dof = *dof;
    c.amplitude = values[0];
    c.frequency_hz = values[1];
  } else if (!a.command_file.empty()) {
    c.kind = sim::ServoCommand::Kind::kTrajectory;
    if (auto read = read_command_file(a.command_file, c); !read) {
      return read;
    }
  }
  options.end_time_s = a.end_time_s;
  options.communication_interval_s = a.interval_s;
  options.relative_tolerance = a.rtol;
  options.absolute_tolerance = a.atol;
  if (auto error = sim::validate_servo(context.platform, options); !error.empty()) {
    return Error{error};
  }
  return success();
}

std::vector<io::Column> servo_columns() {
  std::vector<io::Column> columns = simulate_columns(false);
  for (int i = 1; i <= 6; ++i) {
    columns.push_back({fmt::format("CMD_L{}", i), "in", 6});
  }
  for (int i = 1; i <= 6; ++i) {
    // ERR, not E: simulate's E0..E3 are the Euler parameters.
    columns.push_back({fmt::format("ERR{}", i), "in", 8, true});
  }
  for (int i = 1; i <= 6; ++i) {
    columns.push_back({fmt::format("Q{}", i), "lb", 3});
  }
  return columns;
}

int run_sweep(const CommandContext& context, const ServoArguments& arguments,
              sim::ServoOptions& options, io::OutputFormat format,
              std::optional<PlotFormat> plot_format) {
  sim::SweepOptions sweep;
  Result<int> dof = parse_dof_values(arguments.sweep, "--sweep", std::span<double>());
  if (!dof) {
    return usage_error("servo", dof.message());
  }
  sweep.dof = *dof;
  sweep.from_hz = arguments.from_hz;
  sweep.to_hz = arguments.to_hz;
  sweep.points = arguments.points;
  sweep.amplitude = arguments.amplitude;
  if (auto error = sim::validate_sweep(sweep); !error.empty()) {
    return usage_error("servo", error);
  }
  const sim::SweepResult result = sim::sweep(context.platform, options, sweep);
  if (result.status == Status::kInvalidArgument || result.points.empty()) {
    tmbs::io::message("tmbs servo: no sweep: the closed loop is not stable at neutral ({})",
                      describe(result.status));
    return kExitSomeRowsFailed;
  }
  std::vector<io::Column> columns = {
      {"frequency", "Hz", 4}, {"gain", "dB", 4}, {"phase", "deg", 3}};
  for (int j = 0; j < 6; ++j) {
    if (j != sweep.dof) {
      columns.push_back(
          {fmt::format("to_{}", sim::kDofNames[static_cast<std::size_t>(j)]), "dB", 2});
    }
  }
  columns.push_back({"status", "", 0});
  int status = kExitOk;
  {
    io::TableWriter writer(stdout, format, columns);
    std::vector<io::Cell> cells;
    for (const sim::SweepPoint& point : result.points) {
      cells.clear();
      const bool ok = point.status == Status::kOk;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      cells.emplace_back(point.frequency_hz);
      cells.emplace_back(ok ? point.gain_db : nan);
      cells.emplace_back(ok ? point.phase_deg : nan);
      for (int j = 0; j < 6; ++j) {
        if (j != sweep.dof) {
          cells.emplace_back(ok ? point.response_db[static_cast<std::size_t>(j)] : nan);
        }
      }
      cells.emplace_back(ok ? std::string_view("ok") : describe(point.status));
      if (!ok) {
        status = kExitSomeRowsFailed;
      }
      writer.write_row(cells);
    }
    writer.finish();
  }
  const std::string bandwidth =
      std::isnan(result.bandwidth_hz)
          ? fmt::format("no -3 dB crossing between {} and {} Hz", sweep.from_hz, sweep.to_hz)
          : fmt::format("-3 dB bandwidth {:.4g} Hz", result.bandwidth_hz);
  tmbs::io::message("tmbs servo: {} ({})", bandwidth,
                    sim::kDofNames[static_cast<std::size_t>(sweep.dof)]);
  if (format == io::OutputFormat::kText) {
    fmt::print("{}\n", bandwidth);
  }
  if (plot_format) {
    const std::string error =
        render_bode(result, arguments.plot, *plot_format,
                    fmt::format("tmbs servo --sweep {}: {}", arguments.sweep, bandwidth));
    if (!error.empty()) {
      tmbs::io::message("tmbs servo: no plot written to {}: {}; the table was written",
                        arguments.plot, error);
      status = kExitSomeRowsFailed;
    }
  }
  return status;
}

int run_servo(const CommandContext& context, const ServoArguments& arguments) {
  const Result<io::OutputFormat> format = choose_format(arguments.format);
  if (!format) {
    return usage_error("servo", format.message());
  }
  std::optional<PlotFormat> plot_format;
  if (!arguments.plot.empty()) {
    plot_format = plot_format_of(arguments.plot);
    if (!plot_format) {
      return usage_error("servo",
                         fmt::format("--plot needs a file name ending in .png or .svg (got \"{}\")",
                                     arguments.plot));
    }
  }
  sim::ServoOptions options;
  if (auto valid = servo_options(context, arguments, options); !valid) {
    return usage_error("servo", valid.message());
  }
  if (!arguments.sweep.empty()) {
    return run_sweep(context, arguments, options, *format, plot_format);
  }
  PlotData plot_data;
  if (plot_format) {
    if (auto error = plot_data.open(); !error.empty()) {
      return usage_error("servo", "--plot: " + error);
    }
  }
  int status = kExitOk;
  sim::SimulationResult result;
  {
    io::TableWriter writer(stdout, *format, servo_columns());
    std::vector<io::Cell> cells;
    std::vector<io::Cell> simulate_part;
    const std::size_t simulate_count = simulate_columns(false).size();
    sim::Sample sample;
    result = sim::run_servo(context.platform, options, [&](const sim::ServoSample& s) {
      sample.time_s = s.time_s;
      sample.state = s.state;
      sample.report = s.report;
      simulate_cells(sample, false, simulate_part);
      cells.assign(simulate_part.begin(),
                   simulate_part.begin() + static_cast<std::ptrdiff_t>(simulate_count));
      for (int i = 0; i < 6; ++i) {
        cells.emplace_back(s.command.length(i));
      }
      for (int i = 0; i < 6; ++i) {
        cells.emplace_back(s.loop.error(i));
      }
      for (int i = 0; i < 6; ++i) {
        cells.emplace_back(s.loop.force_lb(i));
      }
      writer.write_row(cells);
      if (plot_format) {
        plot_data.add(sample);
      }
    });
    writer.finish();
  }
  sim::SimulationOptions stop_options;
  stop_options.end_time_s = options.end_time_s;
  stop_options.limits = options.limits;
  if (result.status != Status::kOk) {
    status = kExitSomeRowsFailed;
    tmbs::io::message("tmbs servo: {}; {} reports written",
                      sim::describe_stop(result, stop_options), result.report_count);
  }
  if (plot_format) {
    std::string error = plot_data.close();
    if (error.empty()) {
      error = render_plot(plot_data, arguments.plot, *plot_format,
                          fmt::format("tmbs servo --control {} --actuator {}", arguments.control,
                                      arguments.actuator));
    }
    if (!error.empty()) {
      tmbs::io::message("tmbs servo: no plot written to {}: {}; the table was written",
                        arguments.plot, error);
      status = kExitSomeRowsFailed;
    }
  }
  return status;
}

}  // namespace

void add_servo_command(CLI::App& app, CommandContext& context) {
  auto arguments = std::make_shared<ServoArguments>();
  ServoArguments& a = *arguments;
  auto* servo = app.add_subcommand(
      "servo",
      "Simulate the platform under six closed actuator loops (the report's comprehensive "
      "model, section 5.10.1), or sweep its frequency response");
  servo->footer(
      "Columns: those of simulate, then CMD_L1..6 commanded lengths [in], ERR1..ERR6 length errors "
      "[in], Q1..Q6 applied forces [lb]. --sweep: frequency [Hz], gain [dB], phase [deg] and the "
      "response of each other dof per unit amplitude to_<dof> [dB] (-240: round-off). Exit status "
      "0, 1 when the run left the model or the plot failed, 2 for a usage error.\n"
      "Example: tmbs servo --step Z,1 --control decentralized --format csv");
  servo->add_option("--step", a.step,
                    "A step at t = 0: DOF,AMPLITUDE (DOF one of EUx, EUy, EUz "
                    "[rad], X, Y, Z [in])");
  servo->add_option("--sine", a.sine, "A sine DOF,AMPLITUDE,FREQUENCY [Hz]");
  servo->add_option("--command", a.command_file,
                    "A trajectory: CSV with T and EUx, EUy, EUz, X, Y, Z (cubic interpolation)");
  servo->add_option("--control", a.control, "decoupled (D of the current pose) or decentralized")
      ->capture_default_str();
  servo->add_option("--feedforward", a.feedforward,
                    "motion (inverse dynamics of the command) or weight (default motion; weight "
                    "for --sweep, so that it measures the feedback loop)");
  servo->add_flag("--integral", a.integral, "Add an integral term Ki = 0.1 wn^3");
  servo->add_option("--frequency", a.frequency_hz, "Loop frequency wn / 2 pi [Hz]")
      ->capture_default_str();
  servo->add_option("--damping", a.damping, "Damping ratio zeta")->capture_default_str();
  servo
      ->add_option("--actuator", a.actuator,
                   "ideal, lag or hydraulic (needs the [actuator] table of --config)")
      ->capture_default_str();
  servo->add_option("--actuator-bandwidth", a.actuator_bandwidth_hz, "lag: corner frequency [Hz]")
      ->capture_default_str();
  servo->add_option("--force", a.force, "Force saturation MIN,MAX [lb]");
  servo->add_option("--end-time", a.end_time_s, "End time [s]")->capture_default_str();
  servo->add_option("--interval", a.interval_s, "Communication interval [s]")
      ->capture_default_str();
  servo->add_option("--rtol", a.rtol, "Relative tolerance per step")->capture_default_str();
  servo->add_option("--atol", a.atol, "Absolute tolerance per step")->capture_default_str();
  servo->add_option("--sweep", a.sweep, "Sweep the frequency response in this dof");
  servo->add_option("--from", a.from_hz, "Sweep: first frequency [Hz]")->capture_default_str();
  servo->add_option("--to", a.to_hz, "Sweep: last frequency [Hz]")->capture_default_str();
  servo->add_option("--points", a.points, "Sweep: frequencies, log-spaced")->capture_default_str();
  servo->add_option("--amplitude", a.amplitude, "Sweep: sine amplitude [rad or in]")
      ->capture_default_str();
  add_format_option(servo, a.format);
  add_config_option(servo, context);
  servo->add_option("--plot", a.plot,
                    "Also draw lengths, rates, position and angles into FILE.png or FILE.svg");
  servo->callback([&context, arguments] {
    context.run = [arguments](const CommandContext& ctx) { return run_servo(ctx, *arguments); };
  });
}

}  // namespace tmbs::cli
