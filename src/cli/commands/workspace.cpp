// tmbs workspace: the motion base's data sheet at a pose: the excursion of each degree of
// freedom within the actuator stroke, the speed the actuator rate limit allows (from S, report
// Eq 35-38), the largest pure forces and torques within the actuator force limits (the wrench
// map, Eq 11-15) and the payload that can be held; with --slices, constant-orientation slices,
// the workspace volume and the smallest cond S, drawn with --plot.

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/units.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/cli/workspace_report.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/workspace/workspace.hpp"

namespace tmbs::cli {
namespace {

/// The settings of `options` with its texts read (what cannot be read kept for the checks to
/// report in their order).
app::WorkspaceSettings workspace_settings(const WorkspaceOptions& options) {
  app::WorkspaceSettings settings = options.settings;
  for (const auto& [text, option, to] : {std::tuple{&options.stroke, "--stroke", &settings.stroke},
                                         std::tuple{&options.force, "--force", &settings.force}}) {
    if (!text->empty()) {
      app::GivenPair pair{{}, *text};
      if (auto parsed = io::parse_values(*text, option, pair.values); !parsed) {
        *to = parsed.error();
      } else {
        *to = std::move(pair);
      }
    }
  }
  if (!options.pose.empty()) {
    settings.pose = io::parse_vector6(options.pose, "--pose");
  }
  if (!options.levels.empty()) {
    // One more place than the levels allowed, so that too many are counted and refused.
    std::vector<double> levels(app::kMaxLevels + 1);
    const Result<std::size_t> count =
        io::parse_number_list(options.levels, "--levels", std::span<double>(levels));
    if (!count) {
      settings.levels = count.error();
    } else {
      levels.resize(std::min(*count, levels.size()));
      settings.levels = std::move(levels);
    }
  }
  return settings;
}

/// Writes the report: the data sheet (and the slices) as text for people (`as_text`), else the
/// slices' or the sheet's table.
void write_report(const WorkspaceReport& report, bool slices_asked, bool as_text,
                  io::OutputFormat format, std::vector<std::size_t> shown) {
  if (as_text) {
    std::string text;
    print_sheet(text, report.sheet);
    if (slices_asked) {
      print_slices(text, report.slices, report.volume);
    }
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) {
      io::note_write_failure(stdout, errno);
    }
  } else if (slices_asked) {
    write_slice_table(report.slices, report.volume, format, std::move(shown));
  } else {
    write_sheet_table(report.sheet, format, std::move(shown));
  }
}

/// The script of --plot: the slices, or the data sheet as a chart, titled with the pose.
std::string plot_script(const WorkspaceReport& report, bool slices_asked, PictureFormat format) {
  const Sheet& sheet = report.sheet;
  const Vector6d q = sheet.pose.to_vector();
  // The slices need the stroke (checked with the options); the sheet shows what is given.
  return slices_asked
             ? slices_script(report.slices, format,
                             fmt::format("Constant-orientation workspace, EUx {:.2f} EUy {:.2f} "
                                         "EUz {:.2f} deg, stroke {:.1f} .. {:.1f} in",
                                         q(0) * app::kDegPerRad, q(1) * app::kDegPerRad,
                                         q(2) * app::kDegPerRad, sheet.limits.stroke->min_length,
                                         sheet.limits.stroke->max_length))
             : sheet_chart_script(sheet, format,
                                  fmt::format("The data sheet at EUx {:.2f} EUy {:.2f} EUz {:.2f} "
                                              "deg, X {:.2f} Y {:.2f} Z {:.2f} in",
                                              q(0) * app::kDegPerRad, q(1) * app::kDegPerRad,
                                              q(2) * app::kDegPerRad, q(3), q(4), q(5)));
}

/// Says which slices failed and whether the volume did; whether any of them failed.
bool report_failed_slices(const std::vector<TracedSlice>& slices, const WorkspaceVolume& volume,
                          bool slices_asked) {
  // A slice whose centre is outside the workspace (or a failed volume) is a failed row.
  std::size_t failed_slices = 0;
  for (const TracedSlice& traced : slices) {
    failed_slices += traced.slice.status == Status::kOk ? 0 : 1;
  }
  if (failed_slices > 0) {
    tmbs::io::message(
        "tmbs workspace: {} of {} slices failed: their centre is outside the "
        "workspace (see --levels and --pose)",
        failed_slices, slices.size());
  }
  const bool volume_failed = slices_asked && volume.status != Status::kOk;
  if (volume_failed) {
    tmbs::io::message("tmbs workspace: the volume failed: {}", describe(volume.status));
  }
  return failed_slices > 0 || volume_failed;
}

int run_workspace(const CommandContext& context, const WorkspaceOptions& options) {
  const Result<io::OutputFormat> format = choose_format(options.format);
  if (!format) {
    return usage_error("workspace", format.message());
  }
  // Text is the data sheet for people; with --columns, the table's columns named.
  const bool slices_asked = options.settings.slices;
  Result<std::vector<std::size_t>> shown = choose_columns(
      "workspace", options.columns, slices_asked ? slice_columns() : sheet_columns(), *format);
  if (!shown) {
    return usage_error("workspace", shown.message());
  }
  const app::WorkspaceSettings settings = workspace_settings(options);
  Result<Sheet> checked = app::workspace_sheet(context.platform, settings);
  if (!checked) {
    return usage_error("workspace", checked.message());
  }
  std::optional<PictureFormat> plot_format;
  if (!options.plot.empty()) {
    plot_format = picture_format_of(options.plot);
    if (plot_format != PictureFormat::kPng && plot_format != PictureFormat::kSvg) {
      return usage_error(
          "workspace", fmt::format("--plot needs a .png or .svg file (got \"{}\")", options.plot));
    }
  }
  const Result<WorkspaceReport> computed =
      app::compute_workspace(context.platform, settings, std::move(*checked));
  if (!computed) {
    return usage_error("workspace", computed.message());
  }
  if (!computed->failure.empty()) {
    tmbs::io::message("tmbs workspace: {}", computed->failure);
    return kExitSomeRowsFailed;
  }
  const Sheet& sheet = computed->sheet;
  // A singular wrench map, or force limits that cannot hold the platform: failed rows.
  const bool wrench_failed = sheet.wrench && payload_status(sheet) != "ok";
  write_report(*computed, slices_asked,
               *format == io::OutputFormat::kText && options.columns.empty(), *format,
               std::move(*shown));
  // A failed write of the table or the text, with its reason.
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error("workspace", written.message());
  }
  if (plot_format) {
    const std::string script = plot_script(*computed, slices_asked, *plot_format);
    if (auto drawn = run_gnuplot(script, options.plot); !drawn) {
      tmbs::io::message("tmbs workspace: {}", drawn.message());
      return kExitSomeRowsFailed;
    }
  }
  const bool slices_failed = report_failed_slices(computed->slices, computed->volume, slices_asked);
  return wrench_failed || slices_failed ? kExitSomeRowsFailed : kExitOk;
}

constexpr const char* kWorkspaceExample = R"(
Examples:
  tmbs workspace --stroke 130,190 --max-speed 10 --force -50000,50000
  tmbs workspace --stroke 130,190 --slices --plot workspace.png
  tmbs workspace --stroke 130,190 --pose 0,0,0,0,0,10 --format json
Rows (CSV, JSON): dof EUx..Z with min, max [rad or in] and the limit that stops each (e.g.
"L3 max_length"), speed [rad/s or in/s] and the actuator at max_speed, force_min, force_max [lb
or in lb] with the platform's weight held and the actuator at its force limit, and
force_min_no_weight, force_max_no_weight about zero force (without the weight); then "payload"
[lb] in force_max, a failed row when it is not positive (the limits cannot hold the platform).
A positive actuator force pushes (the actuator extends against the load). With --slices
the rows are the slices (plane, level, area, its error, min cond S) and the volume. Limits
from the options, else the configuration. Exit status 0; 1 when the wrench map is singular, the
force limits cannot hold the platform or the plot fails; 2 for a usage error (no limits, a pose outside the stroke).)";

}  // namespace

void add_workspace_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<WorkspaceOptions>();
  auto* command = app.add_subcommand(
      "workspace",
      "The data sheet: excursions, speeds, forces and payload at a pose; slices and volume");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  command->add_option("--stroke", options->stroke, "MIN,MAX actuator length [in]");
  add_degrees_option(command, options->settings.degrees);
  command->add_option("--max-speed", options->settings.max_speed,
                      "Largest actuator rate |LD| [in/s]");
  command->add_option("--force", options->force,
                      "MIN,MAX actuator force [lb] (positive pushes: the actuator extends against "
                      "the load, as hold's +15,735 lb at neutral)");
  command->add_flag("--slices", options->settings.slices,
                    "Also constant-orientation slices (X-Y at --levels, X-Z, Y-Z) and the volume");
  command->add_option("--levels", options->levels,
                      "Z1,Z2,... heights of the X-Y slices [in] (default 5 across the heave "
                      "excursion)");
  CLI::Option* rays =
      command->add_option("--rays", options->settings.rays, "Rays per slice (default 256)");
  CLI::Option* grid = command->add_option("--grid", options->settings.grid,
                                          "Grid nodes per side of a slice (default 41)");
  CLI::Option* cells =
      command->add_option("--cells", options->settings.cells,
                          "Cells per face of the cube whose centres the volume's rays pass "
                          "through (default 32: 6 x 32^2 rays)");
  command->add_option("--plot", options->plot,
                      "Contour plots of the slices (with --slices), else the data sheet as a "
                      "chart, FILE.png or FILE.svg");
  add_format_option(command, options->format);
  add_columns_option(command, options->columns);
  add_config_option(command, context);
  command->footer(kWorkspaceExample);
  command->callback([&context, options, rays, grid, cells] {
    for (const auto& [given, setting] :
         {std::pair{rays, app::Setting::kRays}, std::pair{grid, app::Setting::kGrid},
          std::pair{cells, app::Setting::kCells}}) {
      if (given->count() > 0) {
        options->settings.slice_settings_given.push_back(setting);
      }
    }
    context.run = [options](const CommandContext& ctx) { return run_workspace(ctx, *options); };
  });
}

}  // namespace tmbs::cli
