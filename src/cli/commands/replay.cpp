// tmbs replay: the drive that makes the closed loop of tmbs servo reproduce a target motion
// (drive-file iteration), and the first limit the drive or its response meets.

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/replay.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/replay_plot.hpp"
#include "tmbs/cli/servo_arguments.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/sim/replay.hpp"

namespace tmbs::cli {
namespace {

constexpr std::string_view kCommand = "replay";

struct ReplayArguments {
  ServoArguments loop;  // the loop's options, as tmbs servo reads them
  app::ReplaySettings settings;
  std::string stroke;  // --stroke MIN,MAX
  std::string drive_file;
  std::string response_file;
  std::string model_file;
};

/// Text on a terminal without --columns: the iteration, the shares and the status.
constexpr std::array<std::string_view, 10> kReplayTerminalColumns = {
    "iteration", "SHARE_EUx", "SHARE_EUy", "SHARE_EUz", "SHARE_X",
    "SHARE_Y",   "SHARE_Z",   "worst",     "kept",      "status"};

/// The settings of `arguments` with the option texts read, or what is wrong.
Result<app::ReplaySettings> replay_settings(const ReplayArguments& arguments) {
  app::ReplaySettings settings = arguments.settings;
  settings.loop = servo_settings(arguments.loop);
  if (settings.loop.force) {
    if (!*settings.loop.force) {
      return settings.loop.force->error();
    }
    settings.limits.force = **settings.loop.force;  // the loop's saturation is the limit checked
  }
  if (!arguments.stroke.empty()) {
    std::array<double, 2> pair{};
    if (auto parsed = io::parse_values(arguments.stroke, "--stroke", pair); !parsed) {
      return parsed.error();
    }
    settings.limits.stroke = pair;
  }
  return settings;
}

/// The loop's response: read from the model file when it exists, else identified (and
/// written to the model file when one is named); the source in `source`.
Result<sim::FrequencyResponse> loop_response(const Platform& platform, const app::ReplayPlan& plan,
                                             const std::string& model_file, std::string& source) {
  const std::string key = app::response_model_key(platform, plan);
  struct stat info {};
  if (!model_file.empty() && ::stat(model_file.c_str(), &info) == 0) {
    source = fmt::format("read from {}", model_file);
    return app::read_response_model(model_file, key);
  }
  Status status = Status::kOk;
  sim::FrequencyResponse response =
      sim::identify_response(platform, plan.loop, plan.identification, status);
  if (status != Status::kOk) {
    return Error{
        fmt::format("the loop's response could not be identified: the multisine's run ended: {}",
                    describe(status))};
  }
  source = fmt::format("identified ({} periods of {:.6g} s in each degree of freedom)",
                       plan.identification.periods,
                       response.frequency_hz.empty() ? 0.0 : 1.0 / response.frequency_hz[0]);
  if (!model_file.empty()) {
    if (auto written = app::write_response_model(model_file, response, key); !written) {
      return written.error();
    }
    source += fmt::format(", written to {}", model_file);
  }
  return response;
}

/// Writes the drive and the response files that were asked for; false after saying why not.
bool write_motion_files(const ReplayArguments& arguments, const app::ReplayTarget& target,
                        const sim::ReplayResult& result) {
  bool ok = true;
  for (const auto& [path, poses, what] :
       {std::tuple{&arguments.drive_file, &result.drive, "drive"},
        std::tuple{&arguments.response_file, &result.response, "response"}}) {
    if (path->empty()) {
      continue;
    }
    if (poses->size() != target.time_s.size()) {
      tmbs::io::message("tmbs replay: no {} written to {}: {}", what, *path,
                        poses->empty() ? "there is none" : "its run did not reach the end");
      ok = false;
      continue;
    }
    if (auto written =
            app::write_motion_file(*path, target.time_s, *poses, arguments.loop.settings.degrees);
        !written) {
      tmbs::io::message("tmbs replay: no {} written: {}", what, written.message());
      ok = false;
    }
  }
  return ok;
}

/// The table of the iterations on standard output, the kept one marked; an Error when it
/// could not be written.
Result<void> write_iterations(io::OutputFormat format, const std::vector<io::Column>& columns,
                              std::vector<std::size_t> shown, const sim::ReplayResult& result,
                              double tolerance) {
  {
    io::TableWriter writer(stdout, format, columns, std::move(shown));
    std::vector<io::Cell> cells;
    for (const sim::ReplayIteration& iteration : result.iterations) {
      app::replay_cells(iteration, iteration.index == result.best, tolerance, cells);
      writer.write_row(cells);
    }
    writer.finish();
    if (writer.failed()) {
      return Error{
          fmt::format("cannot write the output: {}", std::strerror(writer.error_number()))};
    }
  }
  return io::finish_output(stdout);
}

/// The kept drive and its response checked against the limits, each finding said on standard
/// error; whether both were checked and are within them.
bool within_limits(const Platform& platform, const ActuatorLimits& limits,
                   const app::ReplaySettings& settings, const std::vector<double>& time_s,
                   const sim::ReplayResult& result) {
  bool ok = true;
  for (const auto& [poses, what] :
       {std::pair{&result.drive, "drive"}, std::pair{&result.response, "response"}}) {
    if (poses->empty()) {
      continue;
    }
    const Result<app::LimitFinding> finding =
        app::first_limit_violation(platform, limits, settings, time_s, *poses);
    if (!finding) {
      tmbs::io::message("tmbs replay: the {} could not be checked: {}", what, finding.message());
      ok = false;
      continue;
    }
    ok = ok && finding->row < 0;
    tmbs::io::message("tmbs replay: the {}: {}", what, app::describe_limits(*finding));
  }
  return ok;
}

int run_replay(const CommandContext& context, const ReplayArguments& arguments) {
  const Result<io::OutputFormat> format = choose_format(arguments.loop.format);
  if (!format) {
    return usage_error(kCommand, format.message());
  }
  const std::vector<io::Column> columns = app::replay_columns();
  Result<std::vector<std::size_t>> shown =
      choose_columns(kCommand, arguments.loop.columns, columns, *format, kReplayTerminalColumns);
  if (!shown) {
    return usage_error(kCommand, shown.message());
  }
  const Result<app::ReplaySettings> settings = replay_settings(arguments);
  if (!settings) {
    return usage_error(kCommand, settings.message());
  }
  const Result<app::ReplayTarget> target = app::replay_target(*settings);
  if (!target) {
    return usage_error(kCommand, target.message());
  }
  const Result<app::ReplayPlan> plan =
      app::replay_plan(context.platform, context.config_path, *settings, *target);
  if (!plan) {
    return usage_error(kCommand, plan.message());
  }
  const Result<ActuatorLimits> limits = app::replay_limits(*settings, context.platform);
  if (!limits) {
    return usage_error(kCommand, limits.message());
  }
  const Result<std::optional<PlotFormat>> plot_format = plot_request_of(arguments.loop.plot);
  if (!plot_format) {
    return usage_error(kCommand, plot_format.message());
  }
  std::string source;
  const Result<sim::FrequencyResponse> response =
      loop_response(context.platform, *plan, arguments.model_file, source);
  if (!response) {
    return usage_error(kCommand, response.message());
  }
  tmbs::io::message("tmbs replay: the loop's response up to {:.6g} Hz {}; lowest coherence {:.4f}",
                    response->band_hz, source, response->lowest_coherence());
  const bool terminal = ::isatty(::fileno(stderr)) == 1;
  const sim::ReplayResult result =
      sim::replay(context.platform, plan->loop, target->time_s, target->pose, *response,
                  plan->replay, [terminal](const sim::ReplayIteration& iteration) {
                    if (terminal) {  // the iterations take seconds each: say how they go
                      tmbs::io::message("tmbs replay: iteration {}: worst RMS error {:.3g} %",
                                        iteration.index, 100.0 * iteration.worst_share);
                    }
                    return true;
                  });
  if (const Result<void> written =
          write_iterations(*format, columns, std::move(*shown), result, plan->replay.tolerance);
      !written) {
    return usage_error(kCommand, written.message());
  }
  bool ok = result.outcome == sim::ReplayOutcome::kReproduced;
  tmbs::io::message("tmbs replay: {}", app::describe_outcome(result, plan->replay.tolerance));
  ok = within_limits(context.platform, *limits, *settings, target->time_s, result) && ok;
  ok = write_motion_files(arguments, *target, result) && ok;
  if (*plot_format) {
    const Result<void> drawn =
        render_replay(arguments.loop.plot, **plot_format, *target, result, plan->replay);
    if (!drawn) {
      tmbs::io::message("tmbs replay: no plot written to {}: {}", arguments.loop.plot,
                        drawn.message());
      ok = false;
    }
  }
  return ok ? kExitOk : kExitSomeRowsFailed;
}

}  // namespace

void add_replay_command(CLI::App& app, CommandContext& context) {
  auto arguments = std::make_shared<ReplayArguments>();
  ReplayArguments& a = *arguments;
  a.loop.settings.rtol = 1e-7;  // see docs/control.md: the error is far below the tolerance
  a.loop.settings.atol = 1e-7;
  app::ServoSettings& loop = a.loop.settings;
  auto* replay = app.add_subcommand(
      "replay",
      "The drive that makes the closed loop (tmbs servo) reproduce a target motion, by "
      "iteration through the loop's identified inverse response, checked against the limits");
  replay->footer(
      "Columns: iteration (0: the target itself as the command, 1: the first drive, then the "
      "corrections), drive, RMS_<dof> and PEAK_<dof> errors [rad or in], SHARE_<dof> = RMS / the "
      "target's RMS (or 10 % of the largest, angles as arcs at the joint radius), worst, kept, "
      "status. On stderr: the response, the outcome and the first violation of the limits by the "
      "drive and by its response. Exit status 0 when the target is reproduced within --tolerance "
      "and the drive and its response within the limits, 1 when not (the reason on stderr), 2 "
      "for a usage error.\nExample: tmbs replay --target data/hull-motion.csv --actuator lag "
      "--drive drive.csv");
  replay
      ->add_option("--target", a.settings.target_file,
                   "The motion to reproduce: CSV with T (from 0, equally spaced) and EUx, EUy, "
                   "EUz, X, Y, Z (header units converted, as servo --command)")
      ->required()
      ->type_name("FILE");
  replay->add_option("--drive", a.drive_file, "Write the drive (T and the pose) to FILE (CSV)")
      ->type_name("FILE");
  replay
      ->add_option("--response", a.response_file,
                   "Write the drive's response (T and the pose) to FILE (CSV)")
      ->type_name("FILE");
  replay
      ->add_option("--response-model", a.model_file,
                   "Read the loop's response from FILE when it exists, else identify it and "
                   "write it there")
      ->type_name("FILE");
  replay
      ->add_option("--tolerance", a.settings.tolerance,
                   "RMS error per dof as a share of the target's")
      ->capture_default_str();
  replay->add_option("--gain", a.settings.gain, "The share of each correction applied")
      ->capture_default_str();
  replay->add_option("--gain-cap", a.settings.gain_cap, "The largest gain of the inverse")
      ->capture_default_str();
  replay->add_option("--iterations", a.settings.iterations, "Corrections at most")
      ->capture_default_str();
  replay->add_option(
      "--band", a.settings.band_hz,
      "The band identified and corrected [Hz] (default: twice the frequency below which "
      "all but (tolerance / 10)^2 of the target's power lies)");
  replay->add_option("--period", a.settings.period_s, "The identification's period [s]")
      ->capture_default_str();
  add_loop_options(replay, loop, "motion (inverse dynamics of the command, the default) or weight");
  replay->add_option("--force", a.loop.force,
                     "Force saturation MIN,MAX [lb], also the force limit checked");
  replay->add_option("--stroke", a.stroke, "Length limits MIN,MAX [in]");
  replay->add_option("--max-speed", a.settings.limits.max_speed, "Largest |LD| [in/s]");
  replay->add_option("--max-acceleration", a.settings.limits.max_acceleration,
                     "Largest |LDD| [in/s^2]");
  replay->add_option("--rtol", loop.rtol, "Relative tolerance per step")->capture_default_str();
  replay->add_option("--atol", loop.atol, "Absolute tolerance per step")->capture_default_str();
  add_degrees_option(replay, loop.degrees);
  add_format_option(replay, a.loop.format);
  add_columns_option(replay, a.loop.columns);
  add_config_option(replay, context);
  replay->add_option("--plot", a.loop.plot,
                     "Also draw the target and the response, the error per iteration and the "
                     "drive into FILE.png or FILE.svg");
  replay->callback([&context, arguments] {
    context.run = [arguments](const CommandContext& ctx) { return run_replay(ctx, *arguments); };
  });
}

}  // namespace tmbs::cli
