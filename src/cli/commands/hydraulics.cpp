// tmbs hydraulics: the six oil-column modes of the platform with its valves blocked (the legs
// as springs of oil, the [actuator] table's cylinders), over one pose or the rows of a CSV file.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include "tmbs/app/hydraulic_envelope.hpp"
#include "tmbs/app/hydraulic_loop.hpp"
#include "tmbs/app/hydraulic_tables.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/app/spelling.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/hydraulics_answers.hpp"
#include "tmbs/cli/row_engine.hpp"
#include "tmbs/cli/servo_arguments.hpp"
#include "tmbs/config/actuator.hpp"
#include "tmbs/control/hydraulics.hpp"
#include "tmbs/control/servo_response.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::cli {
namespace {

/// The shares of a mode's energy, one per coordinate (rotations about the platform's axes,
/// translations along the base's), named as the pose's coordinates.
constexpr std::array<std::string_view, 6> kShareNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

/// The result cells of a row, in order: the pose, the frequencies, the shares mode by mode,
/// the pistons, the chambers, the legs' stiffness, then the optional within_stroke flag and
/// the status.
constexpr std::size_t kFrequencyCell = 6;
constexpr std::size_t kShareCell = kFrequencyCell + 6;
constexpr std::size_t kPistonCell = kShareCell + 36;
constexpr std::size_t kVolumeACell = kPistonCell + 6;
constexpr std::size_t kVolumeBCell = kVolumeACell + 6;
constexpr std::size_t kStiffnessCell = kVolumeBCell + 6;

/// Puts the cells an application-layer function gives (a row's cells of its columns).
template <typename Fill, typename... Arguments>
void put_all(CellCursor& cells, Fill fill, const Arguments&... arguments) {
  thread_local std::vector<io::Cell> row;
  fill(arguments..., row);
  for (const io::Cell& cell : row) {
    cells.put(cell);
  }
}

/// A point's closed-loop cells alone (app::loop_gain_cells appends).
void loop_gain_row(const ServoGainPhase& point, std::vector<io::Cell>& cells) {
  cells.clear();
  app::loop_gain_cells(point, cells);
}

/// A number of the row, or "-" where it has none (a failed row's NaN).
std::string cell_text(const RowView& row, std::size_t k, const char* format_spec) {
  const double value = std::get<double>(row.results[k]);
  return std::isfinite(value) ? fmt::format(fmt::runtime(format_spec), value) : std::string("-");
}

/// The text layout of one row: the pose, a line per mode, a line per leg and the status.
void hydraulics_text_block(fmt::memory_buffer& out, const RowView& row) {
  const auto number = [&row](std::size_t k) { return std::get<double>(row.results[k]); };
  for (std::size_t p = 0; p < row.passthrough.size(); ++p) {
    fmt::format_to(std::back_inserter(out), "{} = {}  ", row.passthrough_columns[p].name,
                   std::get<std::string_view>(row.passthrough[p]));
  }
  fmt::format_to(std::back_inserter(out),
                 "EUx = {:.6f}  EUy = {:.6f}  EUz = {:.6f} [{}]  X = {:.4f}  Y = {:.4f}  "
                 "Z = {:.4f} [in]\n",
                 number(0), number(1), number(2), row.result_columns[0].unit, number(3), number(4),
                 number(5));
  fmt::format_to(std::back_inserter(out),
                 "OIL-COLUMN MODES, VALVES BLOCKED (shares of the mode's energy)\n"
                 "mode  frequency [Hz]     EUx     EUy     EUz       X       Y       Z\n");
  for (std::size_t j = 0; j < 6; ++j) {
    fmt::format_to(std::back_inserter(out), "{:>4}  {:>14}", j + 1,
                   cell_text(row, kFrequencyCell + j, "{:.4f}"));
    for (std::size_t i = 0; i < 6; ++i) {
      fmt::format_to(std::back_inserter(out), "  {:>6}",
                     cell_text(row, kShareCell + 6 * j + i, "{:.3f}"));
    }
    out.push_back('\n');
  }
  fmt::format_to(std::back_inserter(out),
                 "leg  L - L_mid [in]  V1 [in^3]  V2 [in^3]  oil stiffness [lb/in]\n");
  for (std::size_t i = 0; i < 6; ++i) {
    fmt::format_to(
        std::back_inserter(out), "{:>3}  {:>14}  {:>9}  {:>9}  {:>21}\n", i + 1,
        cell_text(row, kPistonCell + i, "{:.4f}"), cell_text(row, kVolumeACell + i, "{:.2f}"),
        cell_text(row, kVolumeBCell + i, "{:.2f}"), cell_text(row, kStiffnessCell + i, "{:.1f}"));
  }
  fmt::format_to(std::back_inserter(out), "status: {}\n\n",
                 std::get<std::string_view>(row.results.back()));
}

/// The text layout of an --at row: the pose, the frequency and a line per degree of freedom
/// with its limits and the closed loop's (`loop`, in words) gain and phase.
void envelope_text_block(fmt::memory_buffer& out, const RowView& row, const std::string& loop) {
  const auto number = [&row](std::size_t k) { return std::get<double>(row.results[k]); };
  fmt::format_to(std::back_inserter(out),
                 "EUx = {:.6f}  EUy = {:.6f}  EUz = {:.6f} [{}]  X = {:.4f}  Y = {:.4f}  "
                 "Z = {:.4f} [in]\n",
                 number(0), number(1), number(2), row.result_columns[0].unit, number(3), number(4),
                 number(5));
  fmt::format_to(std::back_inserter(out),
                 "LARGEST SINE AT {:.4g} Hz, ONE DEGREE OF FREEDOM AT A TIME\n"
                 "CLOSED LOOP: {}\n"
                 "dof  unit   amplitude      stroke  valve flow       force  limited by  "
                 "loop gain [dB]  phase [deg]\n",
                 number(6), loop);
  for (std::size_t d = 0; d < 6; ++d) {
    const std::size_t k = 7 + 5 * d;
    const std::size_t gain = 7 + 30 + d;
    fmt::format_to(std::back_inserter(out),
                   "{:<3}  {:<4}  {:>10}  {:>10}  {:>10}  {:>10}  {:<10}  {:>14}  {:>11}\n",
                   kShareNames[d], row.result_columns[k].unit, cell_text(row, k, "{:.4g}"),
                   cell_text(row, k + 1, "{:.4g}"), cell_text(row, k + 2, "{:.4g}"),
                   cell_text(row, k + 3, "{:.4g}"), std::get<std::string_view>(row.results[k + 4]),
                   cell_text(row, gain, "{:.3f}"), cell_text(row, gain + 6, "{:.2f}"));
  }
  fmt::format_to(std::back_inserter(out), "status: {}\n\n",
                 std::get<std::string_view>(row.results.back()));
}

int run_envelope(const CommandContext& context, const HydraulicsOptions& options,
                 const HydraulicParameters& h, std::span<const InputGroup> groups) {
  const double frequency_hz = *options.at_hz;
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz)) {
    return usage_error(
        "hydraulics", fmt::format("--at must be a positive frequency [Hz] (got {})", frequency_hz));
  }
  const Result<ServoParameters> loop =
      app::measured_loop(context.platform, context.config_path, options.loop);
  if (!loop) {
    return usage_error("hydraulics", loop.message());
  }
  const Platform& platform = context.platform;
  std::vector<Column> columns = pose_columns();
  for (std::vector<Column> part : {app::sine_limit_columns(), app::loop_gain_columns()}) {
    for (Column& column : part) {
      columns.push_back(std::move(column));
    }
  }
  const std::array<double, 1> frequencies = {frequency_hz};
  return run_rows(
      "hydraulics", options.common, groups, std::move(columns),
      [&platform, &h, &loop, &frequencies](std::span<const Vector6d> in, CellCursor& cells,
                                           std::string& message) {
        const Pose pose = Pose::from_vector(in[0]);
        const SineEnvelope envelope =
            sine_envelope(platform.geometry, platform.mass, h, pose, frequencies[0]);
        const ServoCommandLinearization lin = app::pose_loop(platform, *loop, pose);
        cells.put_vector(in[0]);
        put_all(cells, app::sine_limit_cells, envelope, frequencies[0]);
        put_all(cells, loop_gain_row, servo_gain_phase(lin, frequencies)[0]);
        if (envelope.status != Status::kOk) {
          message = app::sine_limits_failure(envelope);
          return false;
        }
        message = app::loop_failure(lin);
        return message.empty();
      },
      [described = app::describe_loop(*loop)](fmt::memory_buffer& out, const RowView& row) {
        envelope_text_block(out, row, described);
      });
}

/// Why the options do not make one question (an option of one answer given with another's),
/// or success.
Result<void> conflicting_options(const HydraulicsOptions& options) {
  const bool input = !options.common.input.empty();
  const bool envelope = !options.envelope_dof.empty();
  if (!options.plot.empty() && !envelope) {
    return Error{"--plot draws the envelope: give --envelope DOF"};
  }
  if (options.loop_given && !options.at_hz && !envelope) {
    return Error{
        "--control, --feedforward, --integral, --frequency, --damping, --actuator, "
        "--actuator-bandwidth, --pressure-feedback and --velocity-feedforward are the closed "
        "loop of --at and --envelope: give one of those"};
  }
  if (options.workspace && (options.at_hz || envelope || !options.size.empty() || input)) {
    return Error{
        "--workspace is of the grid about one pose (--pose), not with --at, --envelope, --size "
        "or --input"};
  }
  if (!options.workspace && (!options.span.empty() || options.grid_given)) {
    return Error{"--grid and --span are the grid of --workspace: give it"};
  }
  if (!options.size.empty() && (options.at_hz || envelope || input)) {
    return Error{"--size is of one pose (--pose), not with --at, --envelope or --input"};
  }
  if (envelope && (options.at_hz || input)) {
    return Error{"--envelope is of one pose (--pose), not with --at or --input"};
  }
  return success();
}

/// The modes with the valves blocked at each pose.
int run_modes(const CommandContext& context, const HydraulicsOptions& options,
              const HydraulicParameters& h, std::span<const InputGroup> groups) {
  const Geometry& geometry = context.platform.geometry;
  const MassProperties& mass = context.platform.mass;
  std::vector<Column> columns = pose_columns();
  for (Column& column : app::oil_mode_columns()) {
    columns.push_back(std::move(column));
  }
  const Result<ActuatorLimits> stroke = length_limits(context.platform.limits);
  add_stroke_column(columns, *stroke);
  return run_rows(
      "hydraulics", options.common, groups, std::move(columns),
      [&geometry, &mass, &h, &stroke](std::span<const Vector6d> in, CellCursor& cells,
                                      std::string& message) {
        const OilColumnModes modes = oil_column_modes(geometry, mass, h, Pose::from_vector(in[0]));
        cells.put_vector(in[0]);
        put_all(cells, app::oil_mode_cells, modes);
        const bool within = put_stroke(cells, *stroke, modes.length_in, message);
        if (modes.status != Status::kOk) {
          message = app::oil_modes_failure(modes);
          return false;
        }
        return within;
      },
      hydraulics_text_block);
}

int run_hydraulics(const CommandContext& context, const HydraulicsOptions& options) {
  const Result<HydraulicParameters> hydraulic =
      config::load_actuator_table(context.config_path, "the command",
                                  app::Spelling::command_line().usage(app::Setting::kConfig));
  if (!hydraulic) {
    return usage_error("hydraulics", hydraulic.message());
  }
  auto pose = parse_optional_six(options.pose, "--pose");
  if (!pose) {
    return usage_error("hydraulics", pose.message());
  }
  // Without --pose and --input the neutral pose (as hold), not standard input.
  std::optional<Vector6d> pose_given = *pose;
  if (!pose_given && options.common.input.empty()) {
    pose_given = Vector6d::Zero();
  }
  const std::array<InputGroup, 1> groups = {InputGroup{kPoseColumns, "--pose", pose_given}};
  if (auto conflict = conflicting_options(options); !conflict) {
    return usage_error("hydraulics", conflict.message());
  }
  if (options.workspace) {
    return run_workspace_modes(context, options, *hydraulic, *pose_given);
  }
  if (!options.size.empty()) {
    return run_sizing(context, options, *hydraulic, *pose_given);
  }
  if (!options.envelope_dof.empty()) {
    return run_frequency_envelope(context, options, *hydraulic, *pose_given);
  }
  if (options.at_hz) {
    return run_envelope(context, options, *hydraulic, groups);
  }
  return run_modes(context, options, *hydraulic, groups);
}

constexpr const char* kHydraulicsExample = R"(
Example:
  tmbs hydraulics --config data/hydraulic-example.toml
  tmbs hydraulics --config data/hydraulic-example.toml --pose 0,0,0,0,0,20 --format json
The legs as springs of oil with the valves blocked: each leg's chambers V1,2 = Vt/2 +- A (L -
L_mid) (actuator.mid_stroke_length, default the middle of the stroke limits, else the leg's
neutral length) give it the stiffness KOIL = beta A^2 (1/V1 + 1/V2) [lb/in]; f1..f6 [Hz] are
the modes of S^T diag(KOIL) S against diag(Ix, Iy, Iz, m, m, m) (mass_dynamics), ascending.
Mj_EUx..Mj_Z: mode j's shares of its energy in the rotations about the platform's axes and
the translations along X, Y, Z (they sum to 1 in magnitude; the sign is the coordinate's
phase against the largest). XP = L - L_mid [in], V1_, V2_ [in^3].
A row where a chamber is empty (an end of stroke) or S is singular fails (status 1). Without
an [actuator] table the command is refused (status 2).
--at F: per degree of freedom the largest amplitude a of a sin(2 pi F t) about the pose (AMP_,
rad or in), the smallest of STROKE_ (the cylinder's Vt/(2A) and the stroke limits' room),
FLOW_ (the rated flow Kv sqrt(Ps) over A |dL/dq| 2 pi F) and FORCE_ (min(A Ps, force_limit)
less the hold force, over the inverse dynamics' |dQ/dq''| (2 pi F)^2), and LIMIT_, its word.
  tmbs hydraulics --config data/hydraulic-example.toml --at 10
With --at and --envelope, the closed loop of tmbs servo (--control, --feedforward, --integral,
its --frequency, --damping, --actuator, --actuator-bandwidth; the weight fed forward unless
given --feedforward motion, as a sweep measures it): per degree of freedom its gain GAIN_ [dB]
and phase PHASE_ [deg] to a small sine commanded in it, from the loop linearised at the pose.
A loop that is not stable there fails the row.
--envelope DOF: the same limits of one degree of freedom over --from..--to [Hz] (--points,
log-spaced), at the pose: a row per frequency with the amplitude, its velocity a 2 pi f and
acceleration a (2 pi f)^2, the three limits and the word of the smallest, the loop's gain,
phase and word (loop: "limits" below -3 dB, else "follows"); then the regimes and their
crossover frequencies (the stroke is constant, the flow's amplitude falls as 1/f, the force's
as 1/f^2) and where the loop's gain falls below -3 dB. --plot FILE.png|svg draws it; given a
loop option (--control, --actuator, ...) the picture has the loop's -3 dB limit, what it
delivers of the envelope and a mark where it limits.
  tmbs hydraulics --config data/hydraulic-example.toml --envelope Z --from 0.1 --to 100
--workspace: the lowest mode over a grid about the pose (--grid nodes per degree of freedom,
from the pose less --span to the pose plus --span, or each degree of freedom's excursions
within the stroke): its frequency, its shape M_EUx..M_Z and the pose where it is, and how many
poses were checked and how many were reachable (within the cylinders' room and the stroke).
  tmbs hydraulics --config data/hydraulic-example.toml --workspace --grid 7
--size DOF,AMPLITUDE,FREQUENCY: what it takes to run that sine at the pose, keeping the
file's oil, leakage, valve bandwidth, force gain and cylinder stroke (Vt/(2A), longer where
the sine needs more), its supply pressure the highest allowed: the piston area that puts the
lowest oil-column mode at --mode-ratio (3) times the frequency or that carries the force at
the supply pressure, whichever is larger, then the supply pressure leg_force / A and the
valve gain A leg_speed / sqrt(Ps); the chambers hold the swept volume 2 A leg_stroke and
--dead-volume (0.2) of it again (lines, manifold, the chambers' ends). Then the check: the
sized cylinders simulated under tmbs servo's default loop (decoupled, the motion fed forward,
5 Hz, zeta 0.7), the sine from rest at neutral, fitted over 4 cycles after the transient:
sim_amplitude, sim_peak_pressure (against the relief), sim_peak_flow (against rated_flow) and
sim_check. The status is ok, and the exit status 0, only when the simulation reaches the
amplitude within 5 % without the relief opening or a valve passing more than its rated flow.
  tmbs hydraulics --config data/hydraulic-example.toml --size Z,1,10)";

}  // namespace

void add_hydraulics_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<HydraulicsOptions>();
  auto* command = app.add_subcommand(
      "hydraulics",
      "The oil-column modes with the valves blocked: frequencies, mode shapes and each leg's "
      "oil stiffness at a pose ([actuator] table of --config)");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  command->add_option("--at", options->at_hz,
                      "Instead of the modes: the largest sine of each degree of freedom at this "
                      "frequency [Hz] and what limits it (stroke, valve flow, force)");
  command->add_option("--envelope", options->envelope_dof,
                      "Instead of the modes: the envelope of sinusoidal motion in this degree of "
                      "freedom (EUx, EUy, EUz, X, Y or Z) over --from..--to, and its regimes");
  command->add_option("--from", options->envelope.from_hz, "The envelope's lowest frequency [Hz]")
      ->capture_default_str();
  command->add_option("--to", options->envelope.to_hz, "The envelope's highest frequency [Hz]")
      ->capture_default_str();
  command
      ->add_option("--points", options->envelope.points,
                   "The envelope's frequencies, log-spaced, both ends included")
      ->capture_default_str();
  command->add_option("--plot", options->plot,
                      "--envelope: draw it into this PNG or SVG file (log-log, its limits; with "
                      "a loop option, the loop's -3 dB limit and where it limits)");
  command->add_option("--size", options->size,
                      "Instead of the modes: the piston area, supply pressure, valve gain and "
                      "chambers that run DOF,AMPLITUDE,FREQUENCY [rad or in, Hz] at the pose, "
                      "and the sized cylinders' simulated check");
  command
      ->add_option("--mode-ratio", options->mode_ratio,
                   "--size: the lowest oil-column mode at this multiple of the frequency")
      ->capture_default_str();
  command
      ->add_option("--dead-volume", options->dead_volume,
                   "--size: the oil beyond the swept volume (lines, manifold, the chambers' "
                   "ends) as a share of the swept volume")
      ->capture_default_str();
  command->add_flag("--workspace", options->workspace,
                    "Instead of the modes at the pose: the lowest mode over a grid of reachable "
                    "poses about it, its shape and where it is");
  CLI::Option* grid = command
                          ->add_option("--grid", options->grid.points,
                                       "--workspace: nodes per degree of freedom (points^6 poses)")
                          ->capture_default_str();
  command->add_option("--span", options->span,
                      "--workspace: the grid's half-widths EUx,EUy,EUz [rad],X,Y,Z [in] (default "
                      "each degree of freedom's excursion within the stroke)");
  const std::vector<CLI::Option*> loop = add_loop_options(
      command, options->loop,
      "--at, --envelope: motion (inverse dynamics of the command) or weight (default weight: "
      "the feedback loop alone, as tmbs servo --sweep measures it)");
  add_common_options(command, options->common, context);
  command->footer(kHydraulicsExample);
  command->callback([&context, options, loop, grid] {
    options->grid_given = grid->count() > 0;
    options->loop_given = std::any_of(
        loop.begin(), loop.end(), [](const CLI::Option* option) { return option->count() > 0; });
    context.run = [options](const CommandContext& ctx) { return run_hydraulics(ctx, *options); };
  });
}

}  // namespace tmbs::cli
