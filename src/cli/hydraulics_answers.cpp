// The one-pose answers of tmbs hydraulics: the envelope of one degree of freedom over a band
// (with its picture) and what hydraulics it would take to run a sine.

#include "tmbs/cli/hydraulics_answers.hpp"

#include <array>
#include <cstring>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "tmbs/app/hydraulic_loop.hpp"
#include "tmbs/app/hydraulic_sizing_answer.hpp"
#include "tmbs/app/hydraulic_tables.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/cli/envelope_plot.hpp"
#include "tmbs/control/hydraulic_sizing.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::cli {
namespace {

/// --pose in tmbs's units (its angles given in deg with --degrees).
Vector6d pose_in_tmbs_units(const Vector6d& pose_given, bool degrees) {
  Vector6d pose = pose_given;
  io::pose_option_in_tmbs_units(std::span<double, 6>(pose.data(), 6), degrees, "--pose");
  return pose;
}

/// After a one-table answer: its lines in words on stderr (and after the table in text), the
/// output finished; `status`, or 2 when the output could not be written.
int finish_with_lines(std::span<const std::string> lines, io::OutputFormat format, int status) {
  for (const std::string& line : lines) {
    tmbs::io::message("tmbs hydraulics: {}", line);
    if (format == io::OutputFormat::kText) {
      fmt::print("{}\n", line);
    }
  }
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error("hydraulics", written.message());
  }
  return status;
}

/// --envelope's degree of freedom and band, checked.
Result<app::EnvelopeSettings> envelope_settings(const HydraulicsOptions& options) {
  app::EnvelopeSettings settings = options.envelope;
  settings.dof = sim::dof_index(options.envelope_dof);
  if (settings.dof < 0) {
    return Error{fmt::format(
        "--envelope must name a degree of freedom, EUx, EUy, EUz, X, Y or Z (got \"{}\")",
        options.envelope_dof)};
  }
  if (auto checked = app::check_envelope(settings); !checked) {
    return checked.error();
  }
  return settings;
}

/// The columns of a one-row answer as shown (angles in deg with --degrees), or what is wrong
/// with --columns.
Result<std::vector<std::size_t>> answer_columns(std::vector<io::Column>& columns,
                                                const HydraulicsOptions& options,
                                                io::OutputFormat format) {
  if (options.common.degrees) {
    io::show_in_degrees(columns);
  }
  return choose_columns("hydraulics", options.common.columns, columns, format);
}

/// Writes a one-row answer: kExitOk, or the usage error of a write that failed.
int write_answer_row(const std::vector<io::Column>& columns, std::vector<std::size_t> shown,
                     io::OutputFormat format, const std::vector<io::Cell>& cells) {
  io::TableWriter writer(stdout, format, columns, std::move(shown));
  writer.write_row(cells);
  writer.finish();
  if (writer.failed()) {
    return usage_error("hydraulics", fmt::format("cannot write the output: {}",
                                                 std::strerror(writer.error_number())));
  }
  return kExitOk;
}

}  // namespace

/// --envelope DOF: the envelope over the band at one pose, a row per frequency, and its regimes
/// (after the table, and on stderr).
int run_frequency_envelope(const CommandContext& context, const HydraulicsOptions& options,
                           const HydraulicParameters& h, const Vector6d& pose_given) {
  const Result<app::EnvelopeSettings> band = envelope_settings(options);
  if (!band) {
    return usage_error("hydraulics", band.message());
  }
  const app::EnvelopeSettings& settings = *band;
  const Result<io::OutputFormat> format = choose_format(options.common.format);
  if (!format) {
    return usage_error("hydraulics", format.message());
  }
  const Result<std::optional<PlotFormat>> plot = plot_request_of(options.plot);
  if (!plot) {
    return usage_error("hydraulics", plot.message());
  }
  const bool degrees = options.common.degrees;
  const std::vector<io::Column> columns = app::envelope_columns(settings.dof, degrees);
  std::vector<EnvelopePoint> drawn;
  Result<std::vector<std::size_t>> shown =
      choose_columns("hydraulics", options.common.columns, columns, *format);
  if (!shown) {
    return usage_error("hydraulics", shown.message());
  }
  const Result<ServoParameters> loop =
      app::measured_loop(context.platform, context.config_path, options.loop);
  if (!loop) {
    return usage_error("hydraulics", loop.message());
  }
  const Pose pose = Pose::from_vector(pose_in_tmbs_units(pose_given, degrees));
  const std::vector<double> frequencies = app::envelope_frequencies(settings);
  const ServoCommandLinearization lin = app::pose_loop(context.platform, *loop, pose);
  const std::vector<ServoGainPhase> loop_points = servo_gain_phase(lin, frequencies);
  const std::string loop_failure = app::loop_failure(lin);
  int status = kExitOk;
  {
    io::TableWriter writer(stdout, *format, columns, std::move(*shown));
    std::vector<io::Cell> cells;
    std::string row_status;
    // What the pose asks of the legs, once: only the limits' amplitudes depend on frequency.
    const SineDemand demand = sine_demand(context.platform.geometry, context.platform.mass, pose);
    for (std::size_t k = 0; k < frequencies.size(); ++k) {
      const double frequency_hz = frequencies[k];
      const SineEnvelope envelope =
          sine_envelope(context.platform.geometry, h, demand, frequency_hz);
      app::envelope_cells(envelope, loop_points[k], loop_failure, settings.dof, frequency_hz,
                          row_status, cells);
      const auto j = static_cast<Eigen::Index>(settings.dof);
      const double scale = settings.dof < 3 ? io::angle_output_scale(degrees) : 1.0;
      drawn.push_back({frequency_hz, envelope.amplitude(j) * scale,
                       envelope.stroke_amplitude(j) * scale, envelope.flow_amplitude(j) * scale,
                       envelope.force_amplitude(j) * scale, loop_points[k].gain_db(j)});
      if (envelope.status != Status::kOk || !loop_failure.empty()) {
        status = kExitSomeRowsFailed;
      }
      writer.write_row(cells);
    }
    writer.finish();
    if (writer.failed()) {
      return usage_error("hydraulics", fmt::format("cannot write the output: {}",
                                                   std::strerror(writer.error_number())));
    }
  }
  const std::string regimes = app::describe_regimes(
      app::envelope_laws(context.platform, h, pose, settings.dof), settings.dof, degrees);
  const std::array<std::string, 2> lines = {
      regimes, app::describe_loop_band(lin, *loop, settings.dof, loop_points)};
  status = finish_with_lines(lines, *format, status);
  if (*plot && status != kExitUsage) {
    const std::string unit = settings.dof < 3 ? (degrees ? "deg" : "rad") : "in";
    // The loop beside the hydraulics' limits when one is given (--control, ...).
    const EnvelopeLoop drawn_loop{options.loop_given,
                                  app::loop_band_hz(lin, settings.dof, loop_points),
                                  app::describe_loop(*loop)};
    const Result<void> drew = render_envelope(
        drawn, options.envelope_dof, unit, options.plot, **plot,
        fmt::format("tmbs hydraulics --envelope {}\n{}", options.envelope_dof, regimes),
        drawn_loop);
    if (!drew) {
      tmbs::io::message("tmbs hydraulics: no plot written to {}: {}; the table was written",
                        options.plot, drew.message());
      return kExitSomeRowsFailed;
    }
  }
  return status;
}

/// --workspace: the lowest oil-column mode over the grid about the pose, one row and a sentence
/// (after the table, and on stderr).
int run_workspace_modes(const CommandContext& context, const HydraulicsOptions& options,
                        const HydraulicParameters& h, const Vector6d& pose_given) {
  const bool degrees = options.common.degrees;
  app::ModeGridSettings grid = options.grid;
  if (!options.span.empty()) {
    const Result<std::optional<Vector6d>> span = parse_optional_six(options.span, "--span");
    if (!span) {
      return usage_error("hydraulics", span.message());
    }
    grid.span = pose_in_tmbs_units(**span, degrees);
  }
  if (auto checked = app::check_mode_grid(grid, "--grid", "--span"); !checked) {
    return usage_error("hydraulics", checked.message());
  }
  const Result<io::OutputFormat> format = choose_format(options.common.format);
  if (!format) {
    return usage_error("hydraulics", format.message());
  }
  std::vector<io::Column> columns = pose_columns();
  for (io::Column& column : app::lowest_mode_columns()) {
    columns.push_back(std::move(column));
  }
  Result<std::vector<std::size_t>> shown = answer_columns(columns, options, *format);
  if (!shown) {
    return usage_error("hydraulics", shown.message());
  }
  const Pose center = Pose::from_vector(pose_in_tmbs_units(pose_given, degrees));
  const app::LowestOilMode lowest = app::lowest_oil_mode(context.platform, h, center, grid);
  const bool ok = lowest.status == Status::kOk;
  const std::string status = app::lowest_mode_status(lowest);
  std::vector<io::Cell> cells;
  app::lowest_mode_cells(lowest, status, cells);
  if (const int written = write_answer_row(columns, std::move(*shown), *format, cells);
      written != kExitOk) {
    return written;
  }
  const std::array<std::string, 1> lines = {
      app::describe_lowest_mode(lowest, grid.points, degrees)};
  return finish_with_lines(lines, *format, ok ? kExitOk : kExitSomeRowsFailed);
}

/// --size DOF,AMPLITUDE,FREQUENCY: the hydraulics that run that sine at the pose, one row and
/// a sentence (after the table, and on stderr).
int run_sizing(const CommandContext& context, const HydraulicsOptions& options,
               const HydraulicParameters& h, const Vector6d& pose_given) {
  const Result<app::DofValues> given = app::read_dof_values(options.size, "--size", 2);
  if (!given) {
    return usage_error("hydraulics", given.message());
  }
  const Result<int> dof = app::dof_values(*given, "--size", 2);
  if (!dof) {
    return usage_error("hydraulics", dof.message());
  }
  const bool degrees = options.common.degrees;
  const double amplitude = given->values[0] * (*dof < 3 && degrees ? std::numbers::pi / 180 : 1);
  const double frequency_hz = given->values[1];
  if (!(amplitude > 0.0) || !(frequency_hz > 0.0)) {
    return usage_error("hydraulics", "--size needs a positive AMPLITUDE and FREQUENCY [Hz]");
  }
  if (!(options.mode_ratio > 0.0) || !std::isfinite(options.mode_ratio)) {
    return usage_error("hydraulics", fmt::format("--mode-ratio must be a positive number (got {})",
                                                 options.mode_ratio));
  }
  const Result<io::OutputFormat> format = choose_format(options.common.format);
  if (!format) {
    return usage_error("hydraulics", format.message());
  }
  if (!(options.dead_volume >= 0.0) || !std::isfinite(options.dead_volume)) {
    return usage_error("hydraulics", fmt::format("--dead-volume must be a number >= 0 (got {})",
                                                 options.dead_volume));
  }
  std::vector<io::Column> columns = pose_columns();
  for (io::Column& column : app::sizing_columns(*dof)) {
    columns.push_back(std::move(column));
  }
  for (io::Column& column : app::sizing_check_columns(*dof)) {
    columns.push_back(std::move(column));
  }
  columns.push_back({"status", "", 0});
  Result<std::vector<std::size_t>> shown = answer_columns(columns, options, *format);
  if (!shown) {
    return usage_error("hydraulics", shown.message());
  }
  const Vector6d pose_vector = pose_in_tmbs_units(pose_given, degrees);
  const app::SizingAnswer answer =
      app::size_and_check(context.platform, h, Pose::from_vector(pose_vector),
                          {*dof, amplitude, frequency_hz, options.mode_ratio, options.dead_volume});
  const std::string status = app::sizing_status(answer);
  std::vector<io::Cell> cells;
  for (int j = 0; j < 6; ++j) {
    cells.emplace_back(pose_vector(j));
  }
  std::vector<io::Cell> sized;
  app::sizing_cells(answer.sizing, *dof, amplitude, frequency_hz, sized);
  app::sizing_check_cells(answer, sized);
  cells.insert(cells.end(), sized.begin(), sized.end());
  cells.emplace_back(std::string_view(status));
  if (const int written = write_answer_row(columns, std::move(*shown), *format, cells);
      written != kExitOk) {
    return written;
  }
  std::vector<std::string> lines = {
      app::describe_sizing(answer.sizing, *dof, amplitude, frequency_hz, degrees)};
  if (answer.sizing.status == Status::kOk) {
    lines.push_back(app::describe_sizing_check(answer, *dof, degrees));
  }
  return finish_with_lines(lines, *format, answer.confirmed() ? kExitOk : kExitSomeRowsFailed);
}

}  // namespace tmbs::cli
