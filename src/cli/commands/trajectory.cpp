// tmbs trajectory: the actuator commands, rates, accelerations, forces and powers along a
// motion, each row checked against the actuator limits (the inverse problem of the report's
// dynamics, section 5.9). The work is in trajectory_run.cpp.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>

#include <fmt/format.h>

#include "tmbs/app/trajectory_engine.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/trajectory_report.hpp"
#include "tmbs/cli/trajectory_run.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/model/limits.hpp"

namespace tmbs::cli {
namespace {

constexpr std::string_view kCommand = "trajectory";

/// The settings of `arguments` with the texts of --stroke and --force read, or what is wrong.
Result<app::TrajectorySettings> trajectory_settings(const TrajectoryArguments& arguments) {
  app::TrajectorySettings settings = arguments.settings;
  for (const auto& [text, option, to] :
       {std::tuple{&arguments.stroke, "--stroke", &settings.stroke},
        std::tuple{&arguments.force, "--force", &settings.force}}) {
    if (!text->empty()) {
      std::array<double, 2> pair{};
      if (auto parsed = io::parse_values(*text, option, pair); !parsed) {
        return parsed.error();
      }
      *to = pair;
    }
  }
  return settings;
}

}  // namespace

void add_trajectory_command(CLI::App& app, CommandContext& context) {
  auto arguments = std::make_shared<TrajectoryArguments>();
  auto* command = app.add_subcommand(
      "trajectory",
      "Actuator lengths, rates, accelerations, forces and powers along a motion (T and the "
      "pose per row), each row checked against the actuator limits");
  command->footer(
      "Input columns: T [s], EUx, EUy, EUz [rad], X, Y, Z [in] (names in any case; a header "
      "unit such as T [ms], X [mm], EUx [deg] is converted; one tmbs does not know is "
      "refused); optionally the exact rates and "
      "accelerations as tmbs simulate writes them: WX, WY, WZ [rad/s, platform frame], VX, VY, "
      "VZ [in/s], WDX, WDY, WDZ [rad/s^2], AX, AY, AZ [in/s^2]. What is absent is derived from "
      "the poses (a polynomial through 5 samples: rates O(h^4), accelerations O(h^3); "
      "--smooth N: a cubic fitted to 2N+1 samples).\n"
      "Output columns: T, the pose, L1..L6, CMD1..CMD6 = L - DNEUTRAL [in], LD1..LD6 [in/s], "
      "LDD1..LDD6 [in/s^2], Q1..Q6 [lb] (Newton-Euler, Eq 77-79, through the wrench map), "
      "P1..P6 = Q LD [in lb/s], status (ok: within the limits given; the limits violated, e.g. "
      "L6<min_length; Q2>max_force; unchecked: no limits were given).\n"
      "Limits: the configuration's [limits] and [geometry.stroke], with the options over them; "
      "without any, no row is checked (status unchecked, no share within the limits) and "
      "stderr says so.\n"
      "Exit status 0 when every row is within the limits given (or none was given), 1 when some "
      "row is not, 2 for usage or "
      "input errors.\n"
      "Example: tmbs simulate --format csv | tmbs trajectory --input - --force 0,20000 --summary");
  command->add_option("-i,--input", arguments->input,
                      "CSV file of the motion, - for standard input (read without --input when "
                      "it is piped)");
  add_degrees_option(command, arguments->degrees);
  add_format_option(command, arguments->format);
  add_columns_option(command, arguments->columns);
  add_config_option(command, context);
  command->add_option("--stroke", arguments->stroke, "Length limits MIN,MAX [in]");
  command->add_option("--max-speed", arguments->settings.max_speed, "Largest |LD| [in/s]");
  command->add_option("--max-acceleration", arguments->settings.max_acceleration,
                      "Largest |LDD| [in/s^2]");
  command->add_option("--force", arguments->force, "Force limits MIN,MAX [lb]");
  command->add_option("--smooth", arguments->settings.smooth,
                      "Derive rates and accelerations from a cubic fitted by least squares to "
                      "the 2N+1 samples around each row (for measured, noisy poses)");
  command->add_flag("--from-poses", arguments->settings.from_poses,
                    "Derive the rates and accelerations from the poses even where the input "
                    "has their columns");
  command->add_flag("--no-gyroscopic", arguments->settings.no_gyroscopic,
                    "Drop the gyroscopic products w x (I w) (Eq 79 instead of Eq 78)");
  command->add_flag("--summary", arguments->summary,
                    "Instead of rows, the peaks of L, LD, LDD, Q and P per actuator with their "
                    "times, the violations of each limit and the share within the limits");
  command->add_option("--plot", arguments->plot,
                      "Draw lengths, rates, forces and power against time (gnuplot; with "
                      "--summary, the peaks against the limits as a chart) into FILE.png or "
                      "FILE.svg");
  command->callback([&context, arguments] {
    context.run = [arguments](const CommandContext& ctx) {
      const Result<io::OutputFormat> format = choose_format(arguments->format);
      if (!format) {
        return usage_error(kCommand, format.message());
      }
      const Result<app::TrajectorySettings> settings = trajectory_settings(*arguments);
      if (!settings) {
        return usage_error(kCommand, settings.message());
      }
      const Result<ActuatorLimits> limits = app::trajectory_limits(*settings, ctx.platform);
      if (!limits) {
        return usage_error(kCommand, limits.message());
      }
      TableChoice table{*format, {}};
      if (arguments->summary) {
        Result<std::vector<std::size_t>> shown =
            choose_columns(kCommand, arguments->columns, app::summary_columns(), *format);
        if (!shown) {
          return usage_error(kCommand, shown.message());
        }
        table.summary_columns = std::move(*shown);
      }
      return run_trajectory(*arguments, ctx.platform, *limits, table);
    };
  });
}

}  // namespace tmbs::cli
