// The oil columns in tmbs._core: `tmbs hydraulics`'s modes with the valves blocked, its largest
// sines at a frequency (--at) and its envelope of one degree of freedom (--envelope), as dicts
// keyed by the command's CSV columns, from the application layer's tables.

#include <algorithm>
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
#include "tmbs/app/hydraulic_tables.hpp"
#include "tmbs/app/length_limits.hpp"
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

py::dict sine_limits(double frequency_hz, const py::object& poses, const std::string& config,
                     bool degrees) {
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz)) {
    throw py::value_error(fmt::format(
        "tmbs.sine_limits: frequency must be a positive frequency [Hz] (got {})", frequency_hz));
  }
  const Hydraulics h = hydraulics_of(config, "sine_limits");
  const Rows6 rows = poses_of(poses, degrees, "sine_limits");
  std::vector<io::Column> columns = with_pose(app::sine_limit_columns(), degrees);
  columns.push_back({"status", "", 0});
  TableCollector table(std::move(columns));
  std::vector<io::Cell> cells;
  for (py::ssize_t k = 0; k < rows.rows(); ++k) {
    const Vector6d pose = rows.row(k);
    const SineEnvelope envelope = sine_envelope(h.platform.geometry, h.platform.mass, h.hydraulic,
                                                Pose::from_vector(pose), frequency_hz);
    app::sine_limit_cells(envelope, frequency_hz, cells);
    add_row(
        table, pose, cells, std::nullopt,
        envelope.status == Status::kOk ? std::string("ok") : app::sine_limits_failure(envelope));
  }
  return table.to_dict();
}

py::dict envelope(const std::string& dof, double from_hz, double to_hz, int points,
                  const py::object& pose_object, const std::string& config, bool degrees) {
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
  const Pose pose = Pose::from_vector(rows.row(0));
  TableCollector table(app::envelope_columns(settings.dof, degrees));
  std::vector<io::Cell> cells;
  std::string status;
  // What the pose asks of the legs, once: only the limits' amplitudes depend on frequency.
  const SineDemand demand = sine_demand(h.platform.geometry, h.platform.mass, pose);
  for (const double frequency_hz : app::envelope_frequencies(settings)) {
    const SineEnvelope at = sine_envelope(h.platform.geometry, h.hydraulic, demand, frequency_hz);
    app::envelope_cells(at, settings.dof, frequency_hz, status, cells);
    table.add(cells);
  }
  const app::EnvelopeLaws laws = app::envelope_laws(h.platform, h.hydraulic, pose, settings.dof);
  py::dict out = table.to_dict();
  out["regimes"] = app::describe_regimes(laws, settings.dof, degrees);
  out["stroke_to_flow_hz"] = laws.stroke_to_flow_hz;
  out["flow_to_force_hz"] = laws.flow_to_force_hz;
  return out;
}

py::dict size(const std::string& dof_name, double amplitude, double frequency_hz,
              const py::object& pose_object, double mode_ratio, const std::string& config,
              bool degrees) {
  const int dof = sim::dof_index(dof_name);
  if (dof < 0) {
    throw py::value_error(
        fmt::format("tmbs.size: dof must be one of EUx, EUy, EUz, X, Y, Z (got \"{}\")", dof_name));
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
  const HydraulicSizing sizing =
      size_hydraulics(h.platform.geometry, h.platform.mass, h.hydraulic, Pose::from_vector(pose),
                      dof, amplitude_rad_or_in, frequency_hz, mode_ratio);
  std::vector<io::Column> columns = with_pose(app::sizing_columns(dof), degrees);
  columns.push_back({"status", "", 0});
  TableCollector table(std::move(columns));
  std::vector<io::Cell> cells;
  app::sizing_cells(sizing, dof, amplitude_rad_or_in, frequency_hz, cells);
  add_row(table, pose, cells, std::nullopt,
          sizing.status == Status::kOk ? std::string("ok") : app::sizing_failure(sizing));
  py::dict out = table.to_dict();
  out["summary"] = app::describe_sizing(sizing, dof, amplitude_rad_or_in, frequency_hz, degrees);
  return out;
}

}  // namespace

void bind_hydraulics(py::module_& module) {
  module.def("hydraulics", &hydraulics, py::arg("poses"), py::arg("config"), py::kw_only(),
             py::arg("degrees") = false, kHydraulicsDoc);
  module.def("sine_limits", &sine_limits, py::arg("frequency"), py::arg("poses"), py::arg("config"),
             py::kw_only(), py::arg("degrees") = false, kSineLimitsDoc);
  module.def("envelope", &envelope, py::arg("dof"), py::arg("from_hz"), py::arg("to_hz"),
             py::arg("points"), py::arg("pose"), py::arg("config"), py::kw_only(),
             py::arg("degrees") = false, kEnvelopeDoc);
  module.def("size", &size, py::arg("dof"), py::arg("amplitude"), py::arg("frequency"),
             py::arg("pose"), py::arg("mode_ratio"), py::arg("config"), py::kw_only(),
             py::arg("degrees") = false, kSizeDoc);
}

}  // namespace tmbs::python
