// `tmbs simulate` and `tmbs hold`: the report's dynamics program (section 5.9) and the
// forces that hold the platform at rest.

#include <unistd.h>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/batch_input.hpp"
#include "cli/commands.hpp"
#include "cli/dynamics_output.hpp"
#include "cli/dynamics_plot.hpp"
#include "cli/table_writer.hpp"
#include "sim/simulate.hpp"
#include "tmbs/dynamics.hpp"

namespace tmbs::cli {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

/// Parses `count` comma-separated finite numbers (the batch commands' rules); an empty
/// string, or the message naming the option.
std::string parse_numbers(const std::string& text, const char* option, std::size_t count,
                          double* values) {
  std::string error;
  if (!parse_values(text, option, std::span<double>(values, count), error)) {
    return error;
  }
  return {};
}

struct SimulateArguments {
  std::string forces;
  std::string pose;
  std::string rates;
  std::string stroke;
  std::string integrator = "dopri5";
  std::string format = "auto";
  std::string plot;
  double end_time_s = 5.0;
  double interval_s = 0.05;
  double rtol = 1e-10;
  double atol = 1e-10;
  double step_s = 1e-3;
  double max_euy_deg = 89.9;
  bool no_gyroscopic = false;
  bool with_d = false;
};

struct HoldArguments {
  std::string pose;
  std::string format = "auto";
};

int usage_error(std::string_view command, const std::string& message) {
  fmt::print(stderr, "tmbs {}: {}\n", command, message);
  return kExitUsage;
}

/// --format: "auto" is text on a terminal and CSV otherwise, as for the batch commands.
bool output_format(const std::string& name, OutputFormat& format) {
  if (name == "auto") {
    format = ::isatty(STDOUT_FILENO) == 1 ? OutputFormat::kText : OutputFormat::kCsv;
    return true;
  }
  return parse_output_format(name, format);
}

/// The forces, initial state, integrator ... of the arguments; an empty string or the error.
std::string simulation_options(const SimulateArguments& arguments, config::Config& config,
                               sim::SimulationOptions& options) {
  if (!arguments.forces.empty()) {
    if (auto error = parse_numbers(arguments.forces, "--forces", 6, options.force_lb.data());
        !error.empty()) {
      return error;
    }
  }
  if (!arguments.pose.empty()) {
    Vector6d pose;
    if (auto error = parse_numbers(arguments.pose, "--pose", 6, pose.data()); !error.empty()) {
      return error;
    }
    options.initial.pose = Pose::from_vector(pose);
  }
  if (!arguments.rates.empty()) {
    Vector6d rates;
    if (auto error = parse_numbers(arguments.rates, "--rates", 6, rates.data()); !error.empty()) {
      return error;
    }
    options.initial.w_BP_P = rates.head<3>();
    options.initial.v_BPo_B = rates.tail<3>();
  }
  if (!arguments.stroke.empty()) {
    double limits[2];
    if (auto error = parse_numbers(arguments.stroke, "--stroke", 2, limits); !error.empty()) {
      return error;
    }
    if (!(limits[0] > 0.0 && limits[0] < limits[1])) {
      return fmt::format("--stroke MIN,MAX needs 0 < MIN < MAX (got {},{})", limits[0], limits[1]);
    }
    config.geometry.stroke = StrokeLimits{limits[0], limits[1]};
  }
  if (arguments.integrator == "dopri5") {
    options.integrator = sim::Integrator::kDormandPrince;
  } else if (arguments.integrator == "rk4") {
    options.integrator = sim::Integrator::kRungeKutta4;
  } else {
    return fmt::format("--integrator must be dopri5 or rk4 (got \"{}\")", arguments.integrator);
  }
  options.end_time_s = arguments.end_time_s;
  options.communication_interval_s = arguments.interval_s;
  options.relative_tolerance = arguments.rtol;
  options.absolute_tolerance = arguments.atol;
  options.rk4_max_step_s = arguments.step_s;
  if (!std::isfinite(arguments.max_euy_deg) || !(arguments.max_euy_deg > 0.0) ||
      !(arguments.max_euy_deg < 90.0)) {
    return fmt::format("--max-euy must lie strictly between 0 and 90 deg (got {})",
                       arguments.max_euy_deg);
  }
  options.limits.max_abs_euler_y_rad = arguments.max_euy_deg * kRadPerDeg;
  options.model.gyroscopic = !arguments.no_gyroscopic;
  options.with_decoupling = arguments.with_d;
  if (auto error = sim::validate(config, options); !error.empty()) {
    return error;
  }
  return {};
}

int run_simulate(const CommandContext& context, const SimulateArguments& arguments) {
  OutputFormat format = OutputFormat::kText;
  if (!output_format(arguments.format, format)) {
    return usage_error("simulate", fmt::format("--format must be auto, text, csv or json (got "
                                               "\"{}\")",
                                               arguments.format));
  }
  std::optional<PlotFormat> plot_format;
  if (!arguments.plot.empty()) {
    plot_format = plot_format_of(arguments.plot);
    if (!plot_format) {
      return usage_error("simulate",
                         fmt::format("--plot needs a file name ending in .png or .svg (got \"{}\")",
                                     arguments.plot));
    }
  }
  config::Config config = context.config;
  sim::SimulationOptions options;
  if (auto error = simulation_options(arguments, config, options); !error.empty()) {
    return usage_error("simulate", error);
  }

  PlotData plot_data;
  if (plot_format) {
    if (auto error = plot_data.open(); !error.empty()) {
      return usage_error("simulate", "--plot: " + error);
    }
  }
  int status = kExitOk;
  sim::SimulationResult result;
  {
    TableWriter writer(stdout, format, simulate_columns(options.with_decoupling));
    std::vector<Cell> cells;
    result = sim::simulate(config, options, [&](const sim::Sample& sample) {
      simulate_cells(sample, options.with_decoupling, cells);
      writer.write_row(cells);
      if (plot_format) {
        plot_data.add(sample);
      }
    });
    writer.finish();
  }
  if (result.status != Status::kOk) {
    status = kExitSomeRowsFailed;
    if (result.report_count == 0) {
      fmt::print(stderr, "tmbs simulate: {}\n", sim::describe_stop(result, options));
    } else {
      fmt::print(stderr, "tmbs simulate: {}; {} {} written, the last at t = {} s\n",
                 sim::describe_stop(result, options), result.report_count,
                 result.report_count == 1 ? "report" : "reports", result.last_report_time_s);
    }
  }
  if (plot_format) {
    std::string error = plot_data.close();
    if (error.empty()) {
      const std::string title =
          result.status == Status::kOk
              ? fmt::format("tmbs simulate: Q = {} lb", fmt::join(options.force_lb, ", "))
              : fmt::format("tmbs simulate: Q = {} lb\n{}", fmt::join(options.force_lb, ", "),
                            sim::describe_stop(result, options));
      error = render_plot(plot_data, arguments.plot, *plot_format, title);
    }
    if (!error.empty()) {
      fmt::print(stderr, "tmbs simulate: no plot written to {}: {}; the table was written\n",
                 arguments.plot, error);
      status = kExitSomeRowsFailed;
    }
  }
  return status;
}

int run_hold(const CommandContext& context, const HoldArguments& arguments) {
  OutputFormat format = OutputFormat::kText;
  if (!output_format(arguments.format, format)) {
    return usage_error("hold", fmt::format("--format must be auto, text, csv or json (got \"{}\")",
                                           arguments.format));
  }
  Vector6d pose_vector = Vector6d::Zero();
  if (!arguments.pose.empty()) {
    if (auto error = parse_numbers(arguments.pose, "--pose", 6, pose_vector.data());
        !error.empty()) {
      return usage_error("hold", error);
    }
  }
  const config::Config& config = context.config;
  const Pose pose = Pose::from_vector(pose_vector);
  if (config.geometry.hgt + pose.offset.z() <= 0.0) {
    return usage_error(
        "hold",
        fmt::format(
            "the pose puts the platform origin at or below the base plane (HGT + Z = {} in)",
            config.geometry.hgt + pose.offset.z()));
  }
  const HoldForces hold = hold_forces(config.geometry, config.mass, pose);
  if (hold.status != Status::kOk) {
    fmt::print(stderr,
               "tmbs hold: the actuators cannot hold the platform at this pose: {} (the "
               "wrench matrix W of Eq 12-15 has reciprocal condition {:.3g})\n",
               describe(hold.status), hold.reciprocal_condition);
    return kExitSomeRowsFailed;
  }
  TableWriter writer(stdout, format, hold_columns());
  writer.write_row(hold_cells(hold));
  writer.finish();
  return kExitOk;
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
    "failed, 2 for a usage error.";

}  // namespace

void add_dynamics_commands(CLI::App& app, CommandContext& context) {
  auto simulate_arguments = std::make_shared<SimulateArguments>();
  auto* simulate = app.add_subcommand(
      "simulate",
      "Simulate the platform driven by six constant actuator forces (report section 5.9); "
      "defaults reproduce the report's run");
  simulate->footer(kSimulateColumnsHelp);
  SimulateArguments& s = *simulate_arguments;
  simulate->add_option("--forces", s.forces,
                       "Actuator forces Q1,...,Q6 [lb] (default 16735.55 x 5, 14735.55)");
  simulate->add_option("--end-time", s.end_time_s, "End time [s]")->capture_default_str();
  simulate->add_option("--interval", s.interval_s, "Communication interval [s]")
      ->capture_default_str();
  simulate->add_option("--pose", s.pose,
                       "Initial pose EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  simulate->add_option("--rates", s.rates,
                       "Initial rates WX,WY,WZ [rad/s, platform frame],VX,VY,VZ [in/s, base "
                       "frame] (default at rest)");
  simulate->add_flag("--no-gyroscopic", s.no_gyroscopic,
                     "Leave out the gyroscopic products (Iy - Iz) wy wz ... (Eq 79)");
  simulate
      ->add_option("--integrator", s.integrator,
                   "dopri5 (adaptive Dormand-Prince 5(4), error-controlled) or rk4 "
                   "(fixed-step Runge-Kutta 4)")
      ->capture_default_str();
  simulate->add_option("--rtol", s.rtol, "dopri5: relative tolerance per step")
      ->capture_default_str();
  simulate->add_option("--atol", s.atol, "dopri5: absolute tolerance per step")
      ->capture_default_str();
  simulate
      ->add_option("--step", s.step_s,
                   "rk4: largest step [s]; the step used divides the interval evenly")
      ->capture_default_str();
  simulate
      ->add_option("--max-euy", s.max_euy_deg,
                   "Stop when |EUy| reaches this angle [deg] (Euler rates are singular "
                   "at 90)")
      ->capture_default_str();
  simulate->add_option("--stroke", s.stroke,
                       "Stop when an actuator length leaves MIN,MAX [in] (default: the "
                       "configuration's limits, if any)");
  simulate->add_flag("--d-matrix", s.with_d, "Add the decoupling matrix D (Eq 40-43)");
  simulate->add_option("-f,--format", s.format,
                       "Output format: text, csv or json (default: text on a terminal, csv "
                       "otherwise)");
  simulate->add_option("--config", context.config_path,
                       "TOML file with the platform's geometry and mass properties (default: "
                       "the report's TMBS)");
  simulate->add_option("--plot", s.plot,
                       "Also draw lengths, rates, position and angles with gnuplot into "
                       "FILE.png or FILE.svg");
  simulate->callback([&context, simulate_arguments] {
    context.run = [simulate_arguments](const CommandContext& ctx) {
      return run_simulate(ctx, *simulate_arguments);
    };
  });

  auto hold_arguments = std::make_shared<HoldArguments>();
  auto* hold = app.add_subcommand(
      "hold",
      "The six actuator forces that hold the platform at rest at a pose against its weight "
      "(Eq 12-15 solved for Q), with the pose's actuator lengths");
  hold->footer(
      "Columns: Q1..Q6 [lb], L1..L6 [in], DL1..DL6 = L - DNEUTRAL [in]. Exit status 0, 1 when "
      "the wrench matrix is singular at the pose, 2 for a usage error.");
  hold->add_option("--pose", hold_arguments->pose,
                   "Pose EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  hold->add_option("-f,--format", hold_arguments->format,
                   "Output format: text, csv or json (default: text on a terminal, csv "
                   "otherwise)");
  hold->add_option("--config", context.config_path,
                   "TOML file with the platform's geometry and mass properties (default: the "
                   "report's TMBS)");
  hold->callback([&context, hold_arguments] {
    context.run = [hold_arguments](const CommandContext& ctx) {
      return run_hold(ctx, *hold_arguments);
    };
  });
}

}  // namespace tmbs::cli
