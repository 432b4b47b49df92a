// tmbs servo: the platform dynamics of simulate under six closed actuator loops (the report's
// comprehensive model, section 5.10.1), and its closed-loop frequency response.

#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/dynamics_output.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/cli/run_limits.hpp"
#include "tmbs/cli/servo_arguments.hpp"
#include "tmbs/cli/servo_plot.hpp"
#include "tmbs/config/actuator.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::cli {
namespace {

/// Text on a terminal without --columns: the time, the pose and the length errors.
constexpr std::array<std::string_view, 13> kServoTerminalColumns = {
    "T", "EUx", "EUy", "EUz", "X", "Y", "Z", "ERR1", "ERR2", "ERR3", "ERR4", "ERR5", "ERR6"};

int run_sweep(const CommandContext& context, const ServoArguments& arguments,
              const app::ServoSettings& settings, sim::ServoOptions& options,
              io::OutputFormat format, std::optional<PlotFormat> plot_format) {
  const Result<sim::SweepOptions> sweep = app::sweep_options(settings);
  if (!sweep) {
    return usage_error("servo", sweep.message());
  }
  const std::vector<io::Column> columns = app::sweep_columns(sweep->dof);
  Result<std::vector<std::size_t>> shown =
      choose_columns("servo", arguments.columns, columns, format);
  if (!shown) {
    return usage_error("servo", shown.message());
  }
  // Refused before any row: options out of range, a loop that does not settle, a sweep beyond
  // the report budget of one run.
  if (const Result<void> error = sim::sweep_error(context.platform, options, *sweep); !error) {
    return usage_error("servo", fmt::format("no sweep: {}", error.message()));
  }
  const sim::SweepResult result = sim::sweep(context.platform, options, *sweep);
  if (result.status == Status::kInvalidArgument || result.points.empty()) {
    tmbs::io::message("tmbs servo: no sweep: {}",
                      result.error.empty() ? describe(result.status) : result.error);
    return kExitSomeRowsFailed;
  }
  int status = kExitOk;
  {
    io::TableWriter writer(stdout, format, columns, std::move(*shown));
    std::vector<io::Cell> cells;
    for (const sim::SweepPoint& point : result.points) {
      app::sweep_cells(point, sweep->dof, cells);
      if (point.status != Status::kOk) {
        status = kExitSomeRowsFailed;
      }
      writer.write_row(cells);
    }
    writer.finish();
    if (writer.failed()) {
      return usage_error("servo", fmt::format("cannot write the output: {}",
                                              std::strerror(writer.error_number())));
    }
  }
  const std::string bandwidth = app::describe_bandwidth(result, *sweep, settings.spelling);
  tmbs::io::message("tmbs servo: {} ({})", bandwidth,
                    sim::kDofNames[static_cast<std::size_t>(sweep->dof)]);
  if (format == io::OutputFormat::kText) {
    fmt::print("{}\n", bandwidth);
  }
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error("servo", written.message());
  }
  if (plot_format) {
    const Result<void> drawn =
        render_bode(result, sweep->dof, arguments.plot, *plot_format,
                    fmt::format("{}\n{}", servo_command_title(arguments), bandwidth));
    if (!drawn) {
      tmbs::io::message("tmbs servo: no plot written to {}: {}; the table was written",
                        arguments.plot, drawn.message());
      status = kExitSomeRowsFailed;
    }
  }
  return status;
}

/// Runs the closed loops, writing a row per report as it goes (and adding it to `plot_data`
/// when there is a plot); the result, or an Error when a write failed, which stops the run.
Result<sim::SimulationResult> write_servo_run(const Platform& platform, sim::ServoOptions& options,
                                              io::OutputFormat format,
                                              const std::vector<io::Column>& columns,
                                              std::vector<std::size_t> shown,
                                              const std::optional<PlotFormat>& plot_format,
                                              ServoPlot& plot_data) {
  sim::SimulationResult result;
  {
    io::TableWriter writer(stdout, format, columns, std::move(shown));
    RunProgress progress("servo", options.end_time_s);
    long long rows_written = 0;
    std::vector<io::Cell> cells;
    // As simulate: rows reach the output at least once a second of run time (a pipe's reader
    // sees them as the run goes), and each row at once on a terminal, under the progress
    // line; a failed write stops the run.
    const bool terminal = ::isatty(::fileno(stdout)) == 1;
    using Clock = std::chrono::steady_clock;
    Clock::time_point last_flush = Clock::now();
    const auto flush_due = [&] {
      const Clock::time_point now = Clock::now();
      if (now - last_flush >= std::chrono::seconds(1)) {
        last_flush = now;
        return true;
      }
      return false;
    };
    options.progress = [&](double t_s, long long step_count) {
      if ((step_count & 63) == 0 && flush_due()) {
        writer.flush();
      }
      progress.update(t_s, step_count, rows_written);
      return !writer.failed();
    };
    result = sim::run_servo(platform, options, [&](const sim::ServoSample& s) {
      app::servo_cells(s, cells);
      if (terminal) {
        progress.clear_line();  // the row goes to the same terminal
      }
      writer.write_row(cells);
      ++rows_written;
      if (terminal || flush_due()) {
        writer.flush();
      }
      if (plot_format) {
        plot_data.add(s, options.command);
      }
    });
    writer.finish();
    if (writer.failed()) {
      return Error{
          fmt::format("cannot write the output: {}", std::strerror(writer.error_number()))};
    }
  }
  return result;
}

int run_servo(const CommandContext& context, const ServoArguments& arguments) {
  const Result<io::OutputFormat> format = choose_format(arguments.format);
  if (!format) {
    return usage_error("servo", format.message());
  }
  const app::ServoSettings settings = servo_settings(arguments);
  sim::ServoOptions options;
  if (auto valid = app::servo_options(context.platform, context.config_path, settings, options);
      !valid) {
    return usage_error("servo", valid.message());
  }
  // A sweep draws its Bode diagram (any sweep has points); a run, its time history.
  const Result<std::optional<PlotFormat>> plot_request =
      arguments.sweep.empty() ? time_history_plot(arguments.plot, options.end_time_s)
                              : plot_request_of(arguments.plot);
  if (!plot_request) {
    return usage_error("servo", plot_request.message());
  }
  const std::optional<PlotFormat> plot_format = *plot_request;
  if (!arguments.sweep.empty()) {
    return run_sweep(context, arguments, settings, options, *format, plot_format);
  }
  std::vector<io::Column> columns = app::servo_columns();
  if (settings.degrees) {
    io::show_in_degrees(columns);
  }
  Result<std::vector<std::size_t>> shown =
      choose_columns("servo", arguments.columns, columns, *format, kServoTerminalColumns);
  if (!shown) {
    return usage_error("servo", shown.message());
  }
  if (auto size = check_table_size(
          estimated_report_count(options.end_time_s, options.communication_interval_s),
          shown->empty() ? columns.size() : shown->size(), *format, arguments.large_output,
          "--large-output", context.max_table_bytes.value_or(kMaxTableBytes));
      !size) {
    return usage_error("servo", size.message());
  }
  ServoPlot plot_data;
  if (plot_format) {
    // A failure is said after the table (render), which is written.
    static_cast<void>(plot_data.open());
  }
  int status = kExitOk;
  const Result<sim::SimulationResult> run = write_servo_run(
      context.platform, options, *format, columns, std::move(*shown), plot_format, plot_data);
  if (!run) {
    return usage_error("servo", run.message());
  }
  const sim::SimulationResult& result = *run;
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error("servo", written.message());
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
    const Result<void> drawn =
        plot_data.render(arguments.plot, *plot_format, servo_command_title(arguments),
                         options.servo.force_min_lb, options.servo.force_max_lb);
    if (!drawn) {
      tmbs::io::message("tmbs servo: no plot written to {}: {}; the table was written",
                        arguments.plot, drawn.message());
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
  servo->add_option("--command", a.settings.command_file,
                    "A trajectory: CSV with T and EUx, EUy, EUz, X, Y, Z (cubic interpolation; "
                    "header units such as T [ms], X [mm], EUx [deg] converted)");
  add_loop_options(servo, a.settings,
                   "motion (inverse dynamics of the command) or weight (default motion; weight "
                   "for --sweep, so that it measures the feedback loop)");
  servo->add_option("--force", a.force, "Force saturation MIN,MAX [lb]");
  servo->add_option("--end-time", a.settings.end_time_s, "End time [s]")->capture_default_str();
  servo->add_option("--interval", a.settings.interval_s, "Communication interval [s]")
      ->capture_default_str();
  servo->add_option("--rtol", a.settings.rtol, "Relative tolerance per step")
      ->capture_default_str();
  servo->add_option("--atol", a.settings.atol, "Absolute tolerance per step")
      ->capture_default_str();
  servo->add_option("--sweep", a.sweep, "Sweep the frequency response in this dof");
  servo->add_flag("--large-output", a.large_output,
                  "Write a table estimated over 100 MB (refused without it)");
  servo->add_option("--from", a.settings.from_hz, "Sweep: first frequency [Hz]")
      ->capture_default_str();
  servo->add_option("--to", a.settings.to_hz, "Sweep: last frequency [Hz]")->capture_default_str();
  servo->add_option("--points", a.settings.points, "Sweep: frequencies, log-spaced")
      ->capture_default_str();
  servo->add_option("--amplitude", a.settings.amplitude, "Sweep: sine amplitude [rad or in]")
      ->capture_default_str();
  add_degrees_option(servo, a.settings.degrees);
  add_format_option(servo, a.format);
  add_columns_option(servo, a.columns);
  add_config_option(servo, context);
  servo->add_option(
      "--plot", a.plot,
      "Also draw the commanded and actual pose, the length errors and the forces (a sweep: "
      "its Bode diagram and cross-coupling) into FILE.png or FILE.svg");
  servo->callback([&context, arguments] {
    context.run = [arguments](const CommandContext& ctx) { return run_servo(ctx, *arguments); };
  });
}

}  // namespace tmbs::cli
