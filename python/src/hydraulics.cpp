// The oil columns in tmbs._core: `tmbs hydraulics`'s modes with the valves blocked, its largest
// sines at a frequency (--at) and its envelope of one degree of freedom (--envelope), as dicts
// keyed by the command's CSV columns, from the application layer's tables.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tables.hpp"
#include "tmbs/app/hydraulic_envelope.hpp"
#include "tmbs/app/hydraulic_loop.hpp"
#include "tmbs/app/hydraulic_sizing_answer.hpp"
#include "tmbs/app/hydraulic_tables.hpp"
#include "tmbs/app/hydraulic_workspace.hpp"
#include "tmbs/app/length_limits.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/app/spelling.hpp"
#include "tmbs/config/actuator.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::python {

namespace {

/// The platform and the [actuator] table of a configuration file (tmbs.ConfigError when it
/// cannot be read or has no [actuator] table).
struct Hydraulics {
  Platform platform;
  HydraulicParameters hydraulic;
};

Hydraulics hydraulics_of(const std::string& config, const char* function) {
  Result<Platform> platform = config::load_config_file(config);
  if (!platform) {
    throw ConfigFileError(fmt::format("tmbs.{}: {}", function, platform.message()));
  }
  Result<HydraulicParameters> hydraulic =
      config::load_actuator_table(config, fmt::format("tmbs.{}", function),
                                  app::Spelling::python().usage(app::Setting::kConfig));
  if (!hydraulic) {
    throw ConfigFileError(fmt::format("tmbs.{}: {}", function, hydraulic.message()));
  }
  return {std::move(platform).value(), *hydraulic};
}

/// The closed loop's keyword arguments, as tmbs.servo's (the loop's frequency named
/// loop_frequency beside a sine's frequency).
struct LoopArguments {
  std::string control;
  py::object feedforward;
  bool integral;
  double frequency_hz;
  double damping;
  std::string actuator;
  double actuator_bandwidth_hz;
  py::object pressure_feedback;     // None: the [actuator] table's [1/psi]
  py::object velocity_feedforward;  // None: the table's
};

/// The loop of `arguments` whose gain is measured (app::measured_loop), or a ValueError.
ServoParameters loop_of(const Hydraulics& h, const std::string& config,
                        const LoopArguments& arguments, const char* function) {
  app::ServoSettings settings;
  settings.spelling = app::Spelling::python();
  settings.control = arguments.control;
  if (!arguments.feedforward.is_none()) {
    settings.feedforward = arguments.feedforward.cast<std::string>();
  }
  settings.integral = arguments.integral;
  settings.frequency_hz = arguments.frequency_hz;
  settings.damping = arguments.damping;
  settings.actuator = arguments.actuator;
  settings.actuator_bandwidth_hz = arguments.actuator_bandwidth_hz;
  if (!arguments.pressure_feedback.is_none()) {
    settings.pressure_feedback = arguments.pressure_feedback.cast<double>();
  }
  if (!arguments.velocity_feedforward.is_none()) {
    settings.velocity_feedforward = arguments.velocity_feedforward.cast<double>();
  }
  Result<ServoParameters> loop = app::measured_loop(h.platform, config, settings);
  if (!loop) {
    throw py::value_error(fmt::format("tmbs.{}: {}", function, loop.message()));
  }
  return *loop;
}

/// The pose's columns, then `results` (with degrees: in deg where angular).
std::vector<io::Column> with_pose(std::vector<io::Column> results, bool degrees) {
  std::vector<io::Column> columns;
  for (const std::string_view name : kPoseColumns) {
    columns.push_back({std::string(name), name.size() == 3 ? "rad" : "in", 6});
  }
  for (io::Column& column : results) {
    columns.push_back(std::move(column));
  }
  if (degrees) {
    io::show_in_degrees(columns);
  }
  return columns;
}

/// Poses as the commands read --pose: None is neutral; with degrees the angles in degrees.
Rows6 poses_of(const py::object& poses, bool degrees, const char* function) {
  if (poses.is_none()) {
    py::array_t<double> neutral(6);
    std::fill(neutral.mutable_data(), neutral.mutable_data() + 6, 0.0);
    return Rows6(neutral, function, "poses");
  }
  return Rows6(angles_from_degrees(poses, degrees, kPoseColumns, function, "poses"), function,
               "poses");
}

/// Appends a row: the pose, the cells, then within_stroke (where a length limit applies) and
/// the status.
void add_row(TableCollector& table, const Vector6d& pose, const std::vector<io::Cell>& cells,
             const std::optional<bool>& within, const std::string& status) {
  std::vector<io::Cell> row;
  for (int j = 0; j < 6; ++j) {
    row.emplace_back(pose(j));
  }
  row.insert(row.end(), cells.begin(), cells.end());
  if (within) {
    row.emplace_back(*within);
  }
  row.emplace_back(std::string_view(status));
  table.add(row);
}

py::dict hydraulics(const py::object& poses, const std::string& config, bool degrees) {
  const Hydraulics h = hydraulics_of(config, "hydraulics");
  const Rows6 rows = poses_of(poses, degrees, "hydraulics");
  const Result<ActuatorLimits> stroke = app::length_limits(h.platform.limits);
  const bool checks_stroke = stroke && app::has_length_limit(*stroke);
  std::vector<io::Column> columns = with_pose(app::oil_mode_columns(), degrees);
  if (checks_stroke) {
    columns.push_back({"within_stroke", "", 0});
  }
  columns.push_back({"status", "", 0});
  TableCollector table(std::move(columns));
  std::vector<io::Cell> cells;
  for (py::ssize_t k = 0; k < rows.rows(); ++k) {
    const Vector6d pose = rows.row(k);
    const OilColumnModes modes = oil_column_modes(h.platform.geometry, h.platform.mass, h.hydraulic,
                                                  Pose::from_vector(pose));
    app::oil_mode_cells(modes, cells);
    // As the command's status: the modes' failure first, then the stroke.
    const std::string outside = checks_stroke ? app::stroke_problem(*stroke, modes.length_in) : "";
    const std::string status = modes.status != Status::kOk ? app::oil_modes_failure(modes)
                               : outside.empty()           ? std::string("ok")
                                                           : outside;
    add_row(table, pose, cells,
            checks_stroke ? std::optional<bool>(outside.empty()) : std::optional<bool>(), status);
  }
  return table.to_dict();
}

/// tmbs hydraulics --workspace: the lowest oil-column mode over the grid about one pose.
py::dict workspace_modes(const py::object& pose_object, const std::string& config, bool degrees,
                         int grid, const py::object& span) {
  const Hydraulics h = hydraulics_of(config, "hydraulics");
  const Rows6 rows = poses_of(pose_object, degrees, "hydraulics");
  if (!rows.single()) {
    throw py::value_error("tmbs.hydraulics: workspace=True takes one pose, shape (6,)");
  }
  app::ModeGridSettings settings;
  settings.points = grid;
  if (!span.is_none()) {
    const Rows6 spans = poses_of(span, degrees, "hydraulics");
    if (!spans.single()) {
      throw py::value_error("tmbs.hydraulics: span must be six half-widths, shape (6,)");
    }
    settings.span = spans.row(0);
  }
  if (auto checked = app::check_mode_grid(settings, "grid", "span"); !checked) {
    throw py::value_error("tmbs.hydraulics: " + checked.message());
  }
  app::LowestOilMode lowest;
  {
    py::gil_scoped_release release;
    lowest =
        app::lowest_oil_mode(h.platform, h.hydraulic, Pose::from_vector(rows.row(0)), settings);
  }
  TableCollector table(with_pose(app::lowest_mode_columns(), degrees));
  const std::string status = app::lowest_mode_status(lowest);
  std::vector<io::Cell> cells;
  app::lowest_mode_cells(lowest, status, cells);
  table.add(cells);
  py::dict out = table.to_dict();
  out["summary"] = app::describe_lowest_mode(lowest, settings.points, degrees);
  return out;
}

py::dict sine_limits(double frequency_hz, const py::object& poses, const std::string& config,
                     bool degrees, const std::string& control, const py::object& feedforward,
                     bool integral, double loop_frequency, double damping,
                     const std::string& actuator, double actuator_bandwidth,
                     const py::object& pressure_feedback, const py::object& velocity_feedforward) {
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz)) {
    throw py::value_error(fmt::format(
        "tmbs.sine_limits: frequency must be a positive frequency [Hz] (got {})", frequency_hz));
  }
  const Hydraulics h = hydraulics_of(config, "sine_limits");
  const ServoParameters loop =
      loop_of(h, config,
              {control, feedforward, integral, loop_frequency, damping, actuator,
               actuator_bandwidth, pressure_feedback, velocity_feedforward},
              "sine_limits");
  const Rows6 rows = poses_of(poses, degrees, "sine_limits");
  std::vector<io::Column> columns = with_pose(app::sine_limit_columns(), degrees);
  for (io::Column& column : app::loop_gain_columns()) {
    columns.push_back(std::move(column));
  }
  columns.push_back({"status", "", 0});
  TableCollector table(std::move(columns));
  std::vector<io::Cell> cells;
  const std::array<double, 1> frequencies = {frequency_hz};
  for (py::ssize_t k = 0; k < rows.rows(); ++k) {
    const Vector6d pose = rows.row(k);
    const SineEnvelope envelope = sine_envelope(h.platform.geometry, h.platform.mass, h.hydraulic,
                                                Pose::from_vector(pose), frequency_hz);
    const ServoCommandLinearization lin = app::pose_loop(h.platform, loop, Pose::from_vector(pose));
    app::sine_limit_cells(envelope, frequency_hz, cells);
    app::loop_gain_cells(servo_gain_phase(lin, frequencies)[0], cells);
    // As the command's status: the limits' failure first, then the loop's.
    const std::string loop_failure = app::loop_failure(lin);
    add_row(table, pose, cells, std::nullopt,
            envelope.status != Status::kOk ? app::sine_limits_failure(envelope)
            : loop_failure.empty()         ? std::string("ok")
                                           : loop_failure);
  }
  py::dict out = table.to_dict();
  out["loop"] = app::describe_loop(loop);
  return out;
}

py::dict envelope(const std::string& dof, double from_hz, double to_hz, int points,
                  const py::object& pose_object, const std::string& config, bool degrees,
                  const std::string& control, const py::object& feedforward, bool integral,
                  double loop_frequency, double damping, const std::string& actuator,
                  double actuator_bandwidth, const py::object& pressure_feedback,
                  const py::object& velocity_feedforward) {
  app::EnvelopeSettings settings{sim::dof_index(dof), from_hz, to_hz, points,
                                 app::Spelling::python()};
  if (settings.dof < 0) {
    throw py::value_error(
        fmt::format("tmbs.envelope: dof must be one of EUx, EUy, EUz, X, Y, Z (got \"{}\")", dof));
  }
  if (auto checked = app::check_envelope(settings); !checked) {
    throw py::value_error("tmbs.envelope: " + checked.message());
  }
  const Hydraulics h = hydraulics_of(config, "envelope");
  const Rows6 rows = poses_of(pose_object, degrees, "envelope");
  if (!rows.single()) {
    throw py::value_error("tmbs.envelope: pose must be one pose, shape (6,)");
  }
  const ServoParameters loop =
      loop_of(h, config,
              {control, feedforward, integral, loop_frequency, damping, actuator,
               actuator_bandwidth, pressure_feedback, velocity_feedforward},
              "envelope");
  const Pose pose = Pose::from_vector(rows.row(0));
  TableCollector table(app::envelope_columns(settings.dof, degrees));
  std::vector<io::Cell> cells;
  std::string status;
  const std::vector<double> frequencies = app::envelope_frequencies(settings);
  const ServoCommandLinearization lin = app::pose_loop(h.platform, loop, pose);
  const std::vector<ServoGainPhase> loop_points = servo_gain_phase(lin, frequencies);
  const std::string loop_failure = app::loop_failure(lin);
  // What the pose asks of the legs, once: only the limits' amplitudes depend on frequency.
  const SineDemand demand = sine_demand(h.platform.geometry, h.platform.mass, pose);
  for (std::size_t k = 0; k < frequencies.size(); ++k) {
    const SineEnvelope at = sine_envelope(h.platform.geometry, h.hydraulic, demand, frequencies[k]);
    app::envelope_cells(at, loop_points[k], loop_failure, settings.dof, frequencies[k], status,
                        cells);
    table.add(cells);
  }
  const app::EnvelopeLaws laws = app::envelope_laws(h.platform, h.hydraulic, pose, settings.dof);
  py::dict out = table.to_dict();
  out["regimes"] = app::describe_regimes(laws, settings.dof, degrees);
  out["loop_band"] = app::describe_loop_band(lin, loop, settings.dof, loop_points);
  out["stroke_to_flow_hz"] = laws.stroke_to_flow_hz;
  out["flow_to_force_hz"] = laws.flow_to_force_hz;
  return out;
}

py::dict size(const std::string& dof_name, double amplitude, double frequency_hz,
              const py::object& pose_object, double mode_ratio, const std::string& config,
              bool degrees, double dead_volume) {
  const int dof = sim::dof_index(dof_name);
  if (dof < 0) {
    throw py::value_error(
        fmt::format("tmbs.size: dof must be one of EUx, EUy, EUz, X, Y, Z (got \"{}\")", dof_name));
  }
  if (!(dead_volume >= 0.0) || !std::isfinite(dead_volume)) {
    throw py::value_error(
        fmt::format("tmbs.size: dead_volume must be a number >= 0 (got {})", dead_volume));
  }
  if (!(amplitude > 0.0) || !(frequency_hz > 0.0) || !(mode_ratio > 0.0)) {
    throw py::value_error(fmt::format(
        "tmbs.size: amplitude, frequency and mode_ratio must be positive (got {}, {}, {})",
        amplitude, frequency_hz, mode_ratio));
  }
  const Hydraulics h = hydraulics_of(config, "size");
  const Rows6 rows = poses_of(pose_object, degrees, "size");
  if (!rows.single()) {
    throw py::value_error("tmbs.size: pose must be one pose, shape (6,)");
  }
  // The amplitude in tmbs's units (a rotation's given in deg with degrees).
  const double amplitude_rad_or_in =
      dof < 3 && degrees ? amplitude / io::angle_output_scale(true) : amplitude;
  const Vector6d pose = rows.row(0);
  const app::SizingAnswer answer =
      app::size_and_check(h.platform, h.hydraulic, Pose::from_vector(pose),
                          {dof, amplitude_rad_or_in, frequency_hz, mode_ratio, dead_volume});
  std::vector<io::Column> columns = app::sizing_columns(dof);
  for (io::Column& column : app::sizing_check_columns(dof)) {
    columns.push_back(std::move(column));
  }
  columns = with_pose(std::move(columns), degrees);
  columns.push_back({"status", "", 0});
  TableCollector table(std::move(columns));
  std::vector<io::Cell> cells;
  app::sizing_cells(answer.sizing, dof, amplitude_rad_or_in, frequency_hz, cells);
  app::sizing_check_cells(answer, cells);
  add_row(table, pose, cells, std::nullopt, app::sizing_status(answer));
  py::dict out = table.to_dict();
  out["summary"] =
      app::describe_sizing(answer.sizing, dof, amplitude_rad_or_in, frequency_hz, degrees);
  out["check"] = answer.sizing.status == Status::kOk
                     ? app::describe_sizing_check(answer, dof, degrees)
                     : std::string();
  out["confirmed"] = answer.confirmed();
  return out;
}

}  // namespace

void bind_hydraulics(py::module_& module) {
  module.def("hydraulics", &hydraulics, py::arg("poses"), py::arg("config"), py::kw_only(),
             py::arg("degrees") = false, kHydraulicsDoc);
  module.def("sine_limits", &sine_limits, py::arg("frequency"), py::arg("poses"), py::arg("config"),
             py::kw_only(), py::arg("degrees") = false, py::arg("control") = "decoupled",
             py::arg("feedforward") = py::none(), py::arg("integral") = false,
             py::arg("loop_frequency") = 5.0, py::arg("damping") = 0.7,
             py::arg("actuator") = "ideal", py::arg("actuator_bandwidth") = 20.0,
             py::arg("pressure_feedback") = py::none(),
             py::arg("velocity_feedforward") = py::none(), kSineLimitsDoc);
  module.def("envelope", &envelope, py::arg("dof"), py::arg("from_hz"), py::arg("to_hz"),
             py::arg("points"), py::arg("pose"), py::arg("config"), py::kw_only(),
             py::arg("degrees") = false, py::arg("control") = "decoupled",
             py::arg("feedforward") = py::none(), py::arg("integral") = false,
             py::arg("loop_frequency") = 5.0, py::arg("damping") = 0.7,
             py::arg("actuator") = "ideal", py::arg("actuator_bandwidth") = 20.0,
             py::arg("pressure_feedback") = py::none(),
             py::arg("velocity_feedforward") = py::none(), kEnvelopeDoc);
  module.def("workspace_modes", &workspace_modes, py::arg("pose"), py::arg("config"), py::kw_only(),
             py::arg("degrees") = false, py::arg("grid") = 5, py::arg("span") = py::none(),
             kWorkspaceModesDoc);
  module.def("size", &size, py::arg("dof"), py::arg("amplitude"), py::arg("frequency"),
             py::arg("pose"), py::arg("mode_ratio"), py::arg("config"), py::kw_only(),
             py::arg("degrees") = false, py::arg("dead_volume") = kDefaultDeadVolumeRatio,
             kSizeDoc);
}

}  // namespace tmbs::python
