// tmbs simulate: the report's dynamics program (section 5.9), the platform driven by six
// constant actuator forces, reported at the communication instants.

#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/dynamics_output.hpp"
#include "tmbs/app/simulate_options.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/cli/run_limits.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/motion/dynamics.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::cli {
namespace {

/// Text on a terminal without --columns: the time, the pose and the lengths.
constexpr std::array<std::string_view, 13> kSimulateTerminalColumns = {
    "T", "EUx", "EUy", "EUz", "X", "Y", "Z", "L1", "L2", "L3", "L4", "L5", "L6"};

/// The options of `tmbs simulate` as CLI11 parses them, before validation.
struct SimulateArguments {
  app::SimulateSettings settings;  // the numbers, the flags and the integrator's name
  std::string forces;              // -q,--forces Q1,...,Q6
  std::string pose;                // --pose EUx,EUy,EUz,X,Y,Z
  std::string rates;               // --rates WX,WY,WZ,VX,VY,VZ
  std::string stroke;              // --stroke MIN,MAX
  std::string format = "auto";
  std::string columns;  // --columns (choose_columns)
  std::string plot;
  bool force = false;  // --force, --large-output: write a table estimated over kMaxTableBytes
};

/// The settings of `arguments` with the texts of the forces, the pose, the rates and the
/// stroke read (what cannot be read kept for the checks to report in their order).
app::SimulateSettings simulate_settings(const SimulateArguments& arguments) {
  app::SimulateSettings settings = arguments.settings;
  for (const auto& [text, option, to] :
       {std::tuple{&arguments.forces, "--forces", &settings.forces},
        std::tuple{&arguments.pose, "--pose", &settings.pose},
        std::tuple{&arguments.rates, "--rates", &settings.rates}}) {
    if (!text->empty()) {
      *to = io::parse_vector6(*text, option);
    }
  }
  if (!arguments.stroke.empty()) {
    settings.stroke = io::parse_pair(arguments.stroke, "--stroke");
  }
  return settings;
}

/// Runs the simulation, writing a row per report as it goes (and adding it to `plot_data` when
/// there is a plot); the result, or an Error when a write failed, which stops the run.
Result<sim::SimulationResult> write_simulation(
    const Platform& config, sim::SimulationOptions& options, io::OutputFormat format,
    const std::vector<io::Column>& columns, std::vector<std::size_t> shown,
    const std::optional<PlotFormat>& plot_format, PlotData& plot_data) {
  sim::SimulationResult result;
  bool write_failed = false;
  int write_error = 0;
  {
    io::TableWriter writer(stdout, format, columns, std::move(shown));
    RunProgress progress("simulate", options.end_time_s);
    long long rows_written = 0;
    std::vector<io::Cell> cells;
    // Rows reach the output at least once a second of run time, and each row at once on a
    // terminal; a failed write stops the run.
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
      if ((step_count & 1023) == 0 && flush_due()) {
        writer.flush();
      }
      progress.update(t_s, step_count, rows_written);
      return !writer.failed();
    };
    result = sim::simulate(config, options, [&](const sim::Sample& sample) {
      app::simulate_cells(sample, options.with_decoupling, cells);
      if (terminal) {
        progress.clear_line();  // the row goes to the same terminal
      }
      writer.write_row(cells);
      ++rows_written;
      if (terminal || flush_due()) {
        writer.flush();
      }
      if (plot_format) {
        plot_data.add(sample);
      }
    });
    writer.finish();
    write_failed = writer.failed();
    write_error = writer.error_number();
  }
  if (write_failed) {
    return Error{fmt::format("cannot write the output: {}", std::strerror(write_error))};
  }
  return result;
}

/// Says why a run stopped before its end time, and what it wrote.
void report_stop(const sim::SimulationResult& result, const sim::SimulationOptions& options) {
  if (result.report_count == 0) {
    tmbs::io::message("tmbs simulate: {}", sim::describe_stop(result, options));
  } else {
    tmbs::io::message("tmbs simulate: {}; {} {} written, the last at t = {} s",
                      sim::describe_stop(result, options), result.report_count,
                      result.report_count == 1 ? "report" : "reports", result.last_report_time_s);
  }
}

/// The plot's title: the forces, and why the run stopped when it did before its end time.
std::string simulate_plot_title(const sim::SimulationResult& result,
                                const sim::SimulationOptions& options) {
  return result.status == Status::kOk
             ? fmt::format("tmbs simulate: Q = {} lb", fmt::join(options.force_lb, ", "))
             : fmt::format("tmbs simulate: Q = {} lb\n{}", fmt::join(options.force_lb, ", "),
                           sim::describe_stop(result, options));
}

int run_simulate(const CommandContext& context, const SimulateArguments& arguments) {
  const Result<io::OutputFormat> format = choose_format(arguments.format);
  if (!format) {
    return usage_error("simulate", format.message());
  }
  const Result<std::optional<PlotFormat>> plot_request =
      time_history_plot(arguments.plot, arguments.settings.end_time_s);
  if (!plot_request) {
    return usage_error("simulate", plot_request.message());
  }
  const std::optional<PlotFormat> plot_format = *plot_request;
  Platform config = context.platform;
  sim::SimulationOptions options;
  if (context.max_simulate_steps) {
    options.max_steps = *context.max_simulate_steps;
  }
  if (auto valid = app::simulation_options(simulate_settings(arguments), config, options); !valid) {
    return usage_error("simulate", valid.message());
  }

  std::vector<io::Column> columns = app::simulate_columns(options.with_decoupling);
  if (arguments.settings.degrees) {
    io::show_in_degrees(columns);
  }
  Result<std::vector<std::size_t>> shown =
      choose_columns("simulate", arguments.columns, columns, *format, kSimulateTerminalColumns);
  if (!shown) {
    return usage_error("simulate", shown.message());
  }
  if (auto size = check_table_size(
          estimated_report_count(options.end_time_s, options.communication_interval_s),
          shown->empty() ? columns.size() : shown->size(), *format, arguments.force, "--force",
          context.max_table_bytes.value_or(kMaxTableBytes));
      !size) {
    return usage_error("simulate", size.message());
  }
  PlotData plot_data;
  if (plot_format) {
    // A failure is said after the table (draw_time_history), which is written.
    static_cast<void>(plot_data.open());
  }
  int status = kExitOk;
  const Result<sim::SimulationResult> run = write_simulation(
      config, options, *format, columns, std::move(*shown), plot_format, plot_data);
  if (!run) {
    return usage_error("simulate", run.message());
  }
  const sim::SimulationResult& result = *run;
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error("simulate", written.message());
  }
  if (result.status != Status::kOk) {
    status = kExitSomeRowsFailed;
    report_stop(result, options);
  }
  if (plot_format) {
    if (!draw_time_history(plot_data, "simulate", arguments.plot, *plot_format,
                           simulate_plot_title(result, options))) {
      status = kExitSomeRowsFailed;
    }
  }
  return status;
}

constexpr const char* kSimulateColumnsHelp =
    "Columns: T [s]; L1..L6 actuator lengths [in]; DL1..DL6 = L - DNEUTRAL [in]; LD1..LD6 "
    "actuator rates S [w; v] [in/s]; EUx EUy EUz Euler angles [rad]; EUxD EUyD EUzD their "
    "rates [rad/s]; X Y Z platform origin from neutral [in]; VX VY VZ its velocity [in/s]; AX "
    "AY AZ its acceleration [in/s^2] (base frame); WX WY WZ angular velocity [rad/s] and WDX "
    "WDY WDZ angular acceleration [rad/s^2] in the platform frame; WXB WYB WZB and WDXB WDYB "
    "WDZB the same in the base frame; E0..E3 Euler parameter magnitudes (EULERPARAM); "
    "QUAT0..QUAT3 the signed unit quaternion (QUAT0 >= 0) of the same rotation; with --d-matrix "
    "D_STATUS (ok, or singular when S is singular and D11..D66 are NaN / null) and D11..D66 "
    "[lb s^2/in]. Exit status 0 when the end time is reached, 1 when the motion left the model "
    "first (the reports so far are kept; the reason and the time are on stderr) or the plot "
    "failed, 2 for a usage error. Text on a terminal shows T, EUx..Z and L1..L6 (--columns all: "
    "every column).\n\nExamples:\n  tmbs simulate --end-time 1 --interval 0.1 -q "
    "5*16735.55,14735.55 -f csv\n  tmbs simulate --end-time 1 --columns T,Z,L1,L2,L3,L4,L5,L6 -f "
    "csv";

}  // namespace

void add_simulate_command(CLI::App& app, CommandContext& context) {
  auto simulate_arguments = std::make_shared<SimulateArguments>();
  auto* simulate = app.add_subcommand(
      "simulate",
      "Simulate the platform driven by six constant actuator forces (report section 5.9); "
      "defaults reproduce the report's run");
  simulate->footer(kSimulateColumnsHelp);
  SimulateArguments& s = *simulate_arguments;
  simulate->add_option("-q,--forces", s.forces,
                       "Actuator forces Q1,...,Q6 [lb] (default 16735.55 x 5, 14735.55)");
  simulate->add_option("--end-time", s.settings.end_time_s, "End time [s]")->capture_default_str();
  simulate->add_option("--interval", s.settings.interval_s, "Communication interval [s]")
      ->capture_default_str();
  simulate->add_option("-p,--pose", s.pose,
                       "Initial pose EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  simulate->add_option("--rates", s.rates,
                       "Initial rates WX,WY,WZ [rad/s, platform frame],VX,VY,VZ [in/s, base "
                       "frame] (default at rest)");
  add_degrees_option(simulate, s.settings.degrees);
  simulate->add_flag("--no-gyroscopic", s.settings.no_gyroscopic,
                     "Leave out the gyroscopic products (Iy - Iz) wy wz ... (Eq 79)");
  simulate
      ->add_option("--integrator", s.settings.integrator,
                   "dopri5 (adaptive Dormand-Prince 5(4), error-controlled) or rk4 "
                   "(fixed-step Runge-Kutta 4)")
      ->capture_default_str();
  simulate->add_option("--rtol", s.settings.rtol, "dopri5: relative tolerance per step")
      ->capture_default_str();
  simulate->add_option("--atol", s.settings.atol, "dopri5: absolute tolerance per step")
      ->capture_default_str();
  simulate
      ->add_option("--step", s.settings.step_s,
                   "rk4: largest step [s]; the step used divides the interval evenly")
      ->capture_default_str();
  simulate
      ->add_option("--max-euy", s.settings.max_euy_deg,
                   "Stop when |EUy| reaches this angle [deg] (Euler rates are singular "
                   "at 90)")
      ->capture_default_str();
  simulate->add_option("--stroke", s.stroke,
                       "Stop when an actuator length leaves MIN,MAX [in] (default: the "
                       "configuration's limits, if any)");
  simulate->add_flag("--d-matrix", s.settings.with_d, "Add the decoupling matrix D (Eq 40-43)");
  simulate->add_flag("--force,--large-output", s.force,
                     "Write a table estimated over 100 MB (refused without it)");
  add_format_option(simulate, s.format);
  add_columns_option(simulate, s.columns);
  add_config_option(simulate, context);
  simulate->add_option("--plot", s.plot,
                       "Also draw lengths, rates, position and angles with gnuplot into "
                       "FILE.png or FILE.svg");
  simulate->callback([&context, simulate_arguments] {
    context.run = [simulate_arguments](const CommandContext& ctx) {
      return run_simulate(ctx, *simulate_arguments);
    };
  });
}

}  // namespace tmbs::cli
