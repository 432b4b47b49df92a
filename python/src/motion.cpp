// trajectory and workspace in the tmbs Python module: `tmbs trajectory` on arrays of samples
// and `tmbs workspace`'s data sheet and slices, as dicts keyed by the commands' CSV column
// names. The options are checked, and the rows computed, by the code the commands use
// (tmbs/app/trajectory_engine.hpp, tmbs/app/workspace.hpp).

#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tables.hpp"
#include "tmbs/app/trajectory_engine.hpp"
#include "tmbs/app/workspace.hpp"
#include "tmbs/io/units.hpp"

namespace tmbs::python {

namespace {

/// An optional (N, 6) argument with N rows.
std::optional<Rows6> rows_of(const py::object& object, const char* argument, py::ssize_t rows) {
  if (object.is_none()) {
    return std::nullopt;
  }
  Rows6 given(object, "trajectory", argument);
  if (given.single() || given.rows() != rows) {
    throw py::value_error(fmt::format(
        "tmbs.trajectory: {} must have shape (N, 6) with N = {}, the length of T", argument, rows));
  }
  return given;
}

/// trajectory's settings (the Python spelling): the limits, the smoothing and the model.
app::TrajectorySettings trajectory_settings(const py::object& stroke, const py::object& force,
                                            std::optional<double> max_speed,
                                            std::optional<double> max_acceleration, int smooth,
                                            bool from_poses, bool gyroscopic) {
  app::TrajectorySettings arguments;
  arguments.spelling = app::Spelling::python();
  if (!stroke.is_none()) {
    arguments.stroke = number_pair(stroke, "trajectory", app::Setting::kStroke);
  }
  if (!force.is_none()) {
    arguments.force = number_pair(force, "trajectory", app::Setting::kForce);
  }
  arguments.max_speed = max_speed;
  arguments.max_acceleration = max_acceleration;
  arguments.smooth = smooth;
  arguments.from_poses = from_poses;
  arguments.no_gyroscopic = !gyroscopic;
  return arguments;
}

/// The n samples (T, the poses, the exact rates and accelerations given) through the engine
/// into `table` and its summary into `summary`, without the GIL: empty, or the first row's
/// error.
std::string run_trajectory(app::TrajectoryEngine& engine,
                           const py::array_t<double, py::array::forcecast>& t, py::ssize_t n,
                           const Rows6& pose_rows, const std::optional<Rows6>& rate_rows,
                           const std::optional<Rows6>& acceleration_rows, TableCollector& table,
                           TableCollector& summary) {
  std::string error;
  py::gil_scoped_release release;
  const auto time = t.unchecked<1>();
  std::vector<io::Cell> cells(table.columns().size());
  const app::TrajectoryRowHandler handler = [&](const app::TrajectoryRow& row) {
    app::result_cells(row, cells.data());
    table.add(cells);
  };
  // As the command reads a number: a non-finite one is an input error.
  const auto finite = [&](py::ssize_t row, std::string_view name, double value) {
    if (std::isfinite(value)) {
      return true;
    }
    error = fmt::format("row {}: {} = {} is not a finite number", row, name, value);
    return false;
  };
  for (py::ssize_t k = 0; k < n && error.empty(); ++k) {
    const Vector6d pose = pose_rows.row(k);
    bool ok = finite(k, "T", time(k));
    for (int j = 0; j < 6 && ok; ++j) {
      ok = finite(k, kPoseColumns[static_cast<std::size_t>(j)], pose(j));
    }
    app::ExactMotion exact;
    for (const auto& [given, names, first] :
         {std::tuple{&rate_rows, &kRateColumns, 0},
          std::tuple{&acceleration_rows, &kAccelerationColumns, 2}}) {
      if (!*given || !engine.exact_used()[static_cast<std::size_t>(first)]) {
        continue;
      }
      const Vector6d values = (*given)->row(k);
      for (int j = 0; j < 6 && ok; ++j) {
        ok = finite(k, (*names)[static_cast<std::size_t>(j)], values(j));
      }
      exact[static_cast<std::size_t>(first)] = values.head<3>();
      exact[static_cast<std::size_t>(first + 1)] = values.tail<3>();
    }
    if (!ok) {
      break;
    }
    if (auto pushed = engine.push(time(k), Pose::from_vector(pose), exact, handler); !pushed) {
      error = fmt::format("row {}: {}", k, pushed.message());
    }
  }
  if (auto finished = engine.finish(handler); !finished && error.empty()) {
    error = finished.message();
  }
  engine.summary().table_rows([&summary](const io::Cell* row) { summary.add(row); });
  return error;
}

py::dict trajectory(const py::object& times, const py::object& poses_given,
                    const py::object& rates_given, const py::object& accelerations_given,
                    const py::object& platform_object, const py::object& stroke,
                    std::optional<double> max_speed, std::optional<double> max_acceleration,
                    const py::object& force, int smooth, bool from_poses, bool gyroscopic,
                    bool degrees) {
  // degrees=True: EUx..EUz, WX..WZ and WDX..WDZ in degrees, in and out.
  const py::object poses =
      angles_from_degrees(poses_given, degrees, kPoseColumns, "trajectory", "poses");
  const py::object rates =
      angles_from_degrees(rates_given, degrees, kRateColumns, "trajectory", "rates");
  const py::object accelerations = angles_from_degrees(
      accelerations_given, degrees, kAccelerationColumns, "trajectory", "accelerations");
  const auto t = py::array_t<double, py::array::forcecast>::ensure(times);
  if (!t || t.ndim() != 1) {
    PyErr_Clear();
    throw py::value_error("tmbs.trajectory: T must be a 1-D array of sample times [s]");
  }
  const py::ssize_t n = t.shape(0);
  const Rows6 pose_rows(poses, "trajectory", "poses");
  if (pose_rows.single() || pose_rows.rows() != n) {
    throw py::value_error(fmt::format(
        "tmbs.trajectory: poses must have shape (N, 6) with N = {}, the length of T", n));
  }
  const std::optional<Rows6> rate_rows = rows_of(rates, "rates", n);
  const std::optional<Rows6> acceleration_rows = rows_of(accelerations, "accelerations", n);

  const app::TrajectorySettings arguments = trajectory_settings(
      stroke, force, max_speed, max_acceleration, smooth, from_poses, gyroscopic);
  const Platform& platform = platform_or_default(platform_object);
  const Result<ActuatorLimits> limits = app::trajectory_limits(arguments, platform);
  if (!limits) {
    throw py::value_error("tmbs.trajectory: " + limits.message());
  }
  const bool exact_rates = rate_rows.has_value();
  const bool exact_accelerations = acceleration_rows.has_value();
  app::TrajectoryEngine engine(
      platform, *limits, arguments,
      {exact_rates, exact_rates, exact_accelerations, exact_accelerations});
  if (auto checked = engine.check(); !checked) {
    throw py::value_error("tmbs.trajectory: " + checked.message());
  }

  std::vector<io::Column> columns = app::result_columns();
  if (degrees) {
    io::show_in_degrees(columns);
  }
  TableCollector table(std::move(columns));
  TableCollector summary(app::summary_columns());
  const std::string error =
      run_trajectory(engine, t, n, pose_rows, rate_rows, acceleration_rows, table, summary);
  if (!error.empty()) {
    throw py::value_error(
        fmt::format("tmbs.trajectory: {} ({} rows computed before it)", error, engine.rows()));
  }
  py::dict out = table.to_dict();
  out["summary"] = summary.to_dict();
  return out;
}

/// workspace's settings (the Python spelling): the pose, the limits and the slices.
app::WorkspaceSettings workspace_settings(const py::object& pose, const py::object& stroke,
                                          std::optional<double> max_speed, const py::object& force,
                                          bool slices, const py::object& levels,
                                          std::optional<int> rays, std::optional<int> grid,
                                          std::optional<int> cells, bool degrees) {
  app::WorkspaceSettings options;
  options.spelling = app::Spelling::python();
  options.degrees = degrees;  // the pose's angles and the sheet's angular rows in deg, deg/s
  if (!pose.is_none()) {
    options.pose = six_numbers(pose, "workspace", app::Setting::kPose);
  }
  if (!stroke.is_none()) {
    options.stroke = given_pair(stroke, "workspace", app::Setting::kStroke);
  }
  options.max_speed = max_speed;
  if (!force.is_none()) {
    options.force = given_pair(force, "workspace", app::Setting::kForce);
  }
  options.slices = slices;
  if (!levels.is_none()) {
    options.levels = option_numbers(levels, "workspace", app::Setting::kLevels, 0, app::kMaxLevels);
  }
  for (const auto& [value, setting, field] :
       {std::tuple{rays, app::Setting::kRays, &options.rays},
        std::tuple{grid, app::Setting::kGrid, &options.grid},
        std::tuple{cells, app::Setting::kCells, &options.cells}}) {
    if (value) {
      *field = *value;
      options.slice_settings_given.push_back(setting);
    }
  }
  return options;
}

/// The arrays of the traced slices into `slice_out`: each boundary (K, 2), its grid's u and v,
/// and the condition number on the grid (len(v), len(u)).
void add_slice_arrays(const std::vector<app::TracedSlice>& slices, py::dict& slice_out) {
  py::list boundary;
  py::list u;
  py::list v;
  py::list condition;
  for (const app::TracedSlice& traced : slices) {
    const auto& points = traced.slice.boundary;
    py::array_t<double> xy({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
    auto view = xy.mutable_unchecked<2>();
    for (std::size_t k = 0; k < points.size(); ++k) {
      view(static_cast<py::ssize_t>(k), 0) = points[k].x();
      view(static_cast<py::ssize_t>(k), 1) = points[k].y();
    }
    boundary.append(xy);
    u.append(
        py::array_t<double>(static_cast<py::ssize_t>(traced.grid.u.size()), traced.grid.u.data()));
    v.append(
        py::array_t<double>(static_cast<py::ssize_t>(traced.grid.v.size()), traced.grid.v.data()));
    py::array_t<double> c({static_cast<py::ssize_t>(traced.grid.v.size()),
                           static_cast<py::ssize_t>(traced.grid.u.size())});
    std::copy(traced.grid.condition.begin(), traced.grid.condition.end(), c.mutable_data());
    condition.append(c);
  }
  slice_out["boundary"] = boundary;
  slice_out["u"] = u;
  slice_out["v"] = v;
  slice_out["condition"] = condition;
}

py::dict workspace(const py::object& pose, const py::object& stroke,
                   std::optional<double> max_speed, const py::object& force, bool slices,
                   const py::object& levels, std::optional<int> rays, std::optional<int> grid,
                   std::optional<int> cells, const py::object& platform_object, bool degrees) {
  const app::WorkspaceSettings options = workspace_settings(pose, stroke, max_speed, force, slices,
                                                            levels, rays, grid, cells, degrees);
  const Platform& platform = platform_or_default(platform_object);
  Result<app::WorkspaceReport> report = Error{""};
  TableCollector sheet(app::sheet_columns());
  TableCollector slice_table(app::slice_columns());
  {
    py::gil_scoped_release release;
    report = app::compute_workspace(platform, options);
    if (report && report->failure.empty()) {
      app::sheet_rows(report->sheet,
                      [&sheet](const std::vector<io::Cell>& row) { sheet.add(row); });
      if (slices) {
        app::slice_rows(report->slices, report->volume,
                        [&slice_table](const std::vector<io::Cell>& row) { slice_table.add(row); });
      }
    }
  }
  if (!report) {
    throw py::value_error("tmbs.workspace: " + report.message());
  }
  if (!report->failure.empty()) {
    // Settings whose sheet cannot be computed at this pose (overflows, a failed excursion):
    // a value the call cannot use.
    throw py::value_error("tmbs.workspace: " + report->failure);
  }
  py::dict out = sheet.to_dict();
  if (slices) {
    py::dict slice_out = slice_table.to_dict();
    add_slice_arrays(report->slices, slice_out);
    out["slices"] = slice_out;
  }
  return out;
}

}  // namespace

void bind_motion(py::module_& module) {
  module.def("trajectory", &trajectory, py::arg("T"), py::arg("poses"),
             py::arg("rates") = py::none(), py::arg("accelerations") = py::none(),
             py::arg("platform") = py::none(), py::kw_only(), py::arg("stroke") = py::none(),
             py::arg("max_speed") = py::none(), py::arg("max_acceleration") = py::none(),
             py::arg("force") = py::none(), py::arg("smooth") = 0, py::arg("from_poses") = false,
             py::arg("gyroscopic") = true, py::arg("degrees") = false, kTrajectoryDoc);
  module.def("workspace", &workspace, py::kw_only(), py::arg("pose") = py::none(),
             py::arg("stroke") = py::none(), py::arg("max_speed") = py::none(),
             py::arg("force") = py::none(), py::arg("slices") = false,
             py::arg("levels") = py::none(), py::arg("rays") = py::none(),
             py::arg("grid") = py::none(), py::arg("cells") = py::none(),
             py::arg("platform") = py::none(), py::arg("degrees") = false, kWorkspaceDoc);
}

}  // namespace tmbs::python
