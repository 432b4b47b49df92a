// servo in the tmbs Python module: the run of `tmbs servo` (or its --sweep), its reports as
// arrays keyed by the command's CSV column names. The options are checked by the code the
// command checks them with (tmbs/app/servo_options.hpp).

#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tables.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::python {

namespace {

/// The trajectory of command=: a dict with T and the pose columns (what tmbs.simulate,
/// tmbs.trajectory and tmbs.servo return) or a pair (T (N,), poses (N, 6)).
sim::ServoCommand command_samples(const py::object& command, bool degrees) {
  py::object times;
  py::object poses;
  if (py::isinstance<py::dict>(command)) {
    const auto columns = py::reinterpret_borrow<py::dict>(command);
    py::list stacked;
    for (const char* name : {"T", "EUx", "EUy", "EUz", "X", "Y", "Z"}) {
      if (!columns.contains(name)) {
        throw py::value_error(fmt::format(
            "tmbs.servo: command has no column {} (it needs T, EUx, EUy, EUz, X, Y, Z)", name));
      }
      if (std::string_view(name) == "T") {
        times = columns[name];
      } else {
        stacked.append(columns[name]);
      }
    }
    poses = py::module_::import("numpy").attr("stack")(stacked, py::arg("axis") = -1);
  } else if (py::isinstance<py::tuple>(command) && py::len(command) == 2) {
    times = command[py::int_(0)];
    poses = command[py::int_(1)];
  } else {
    throw py::value_error(
        "tmbs.servo: command must be (T, poses), a dict with T, EUx, EUy, EUz, X, Y, Z, or the "
        "path of a CSV file");
  }
  const auto t = py::array_t<double, py::array::forcecast>::ensure(times);
  if (!t || t.ndim() != 1) {
    PyErr_Clear();
    throw py::value_error("tmbs.servo: command's T must be a 1-D array of times [s]");
  }
  const Rows6 rows(angles_from_degrees(poses, degrees, kPoseColumns, "servo", "command's poses"),
                   "servo", "command's poses");
  if (rows.single() || rows.rows() != t.shape(0)) {
    throw py::value_error(fmt::format(
        "tmbs.servo: command's poses must have shape (N, 6) for the {} times of T", t.shape(0)));
  }
  sim::ServoCommand samples;
  for (py::ssize_t n = 0; n < rows.rows(); ++n) {
    samples.time_s.push_back(t.at(n));
    samples.pose.push_back(rows.row(n));
  }
  return samples;
}

/// The platform of a run, and config_path the file of its [actuator] table: as --config, the
/// file gives both; else platform (or the default platform).
Platform servo_platform(const py::object& config, const py::object& platform_object,
                        std::string& config_path) {
  Platform platform;
  if (!config.is_none()) {
    if (!platform_object.is_none()) {
      throw py::value_error(
          "tmbs.servo: give platform or config, not both (config is the file of both the "
          "platform and its [actuator] table)");
    }
    config_path = config.cast<std::string>();
    Result<Platform> loaded = config::load_config_file(config_path);
    if (!loaded) {
      throw ConfigFileError(loaded.message());
    }
    platform = std::move(loaded).value();
  } else {
    platform = platform_or_default(platform_object);
  }
  return platform;
}

/// The sweep of `a` (a.sweep given) through the closed loop of `options`: its points' table,
/// the bandwidth and where it is.
py::dict servo_sweep(const Platform& platform, const sim::ServoOptions& options,
                     const app::ServoSettings& a) {
  const Result<sim::SweepOptions> sweep_of = app::sweep_options(a);
  if (!sweep_of) {
    throw py::value_error("tmbs.servo: " + sweep_of.message());
  }
  TableCollector table(app::sweep_columns(sweep_of->dof));
  sim::SweepResult result;
  {
    py::gil_scoped_release release;
    result = sim::sweep(platform, options, *sweep_of);
    std::vector<io::Cell> cells;
    for (const sim::SweepPoint& point : result.points) {
      app::sweep_cells(point, sweep_of->dof, cells);
      table.add(cells);
    }
  }
  if (result.status == Status::kInvalidArgument || result.points.empty()) {
    // The sweep's own reason where it gives one (too many reports: its settings named as
    // Python spells them), else the loop's.
    throw py::value_error(fmt::format(
        "tmbs.servo: no sweep: {}",
        !result.error.empty() ? result.error
                              : fmt::format("the closed loop is not stable at neutral ({})",
                                            describe(result.status))));
  }
  py::dict out = table.to_dict();
  out["bandwidth"] = result.bandwidth_hz;
  out["summary"] = app::describe_bandwidth(result, *sweep_of, a.spelling);
  return out;
}

/// The run of `options`: its reports' table (angles in deg with degrees), its status and its
/// stop time.
py::dict servo_run(const Platform& platform, const sim::ServoOptions& options, bool degrees) {
  std::vector<io::Column> columns = app::servo_columns();
  if (degrees) {
    io::show_in_degrees(columns);
  }
  TableCollector table(std::move(columns));
  sim::SimulationResult result;
  {
    py::gil_scoped_release release;
    std::vector<io::Cell> cells;
    result = sim::run_servo(platform, options, [&](const sim::ServoSample& sample) {
      app::servo_cells(sample, cells);
      table.add(cells);
    });
  }
  py::dict out = table.to_dict();
  sim::SimulationOptions stop_options;
  stop_options.end_time_s = options.end_time_s;
  stop_options.limits = options.limits;
  out["status"] =
      result.status == Status::kOk ? std::string("ok") : sim::describe_stop(result, stop_options);
  out["stop_time"] = result.stop_time_s;
  return out;
}

py::dict servo(const py::object& step, const py::object& sine, const py::object& command,
               const py::object& sweep, const std::string& control, const py::object& feedforward,
               bool integral, double frequency, double damping, const std::string& actuator,
               double actuator_bandwidth, const py::object& force, double end_time, double interval,
               double rtol, double atol, double from_hz, double to_hz, int points, double amplitude,
               const py::object& config, const py::object& platform_object, bool degrees) {
  app::ServoSettings a;
  a.spelling = app::Spelling::python();
  // Angles in deg (step, sine, amplitude, command and the output), as --degrees.
  a.degrees = degrees;
  if (!force.is_none()) {
    a.force = number_pair(force, "servo", app::Setting::kForce);
  }
  if (!step.is_none()) {
    a.step = dof_values(step, "servo", app::Setting::kStep, 1);
  }
  if (!sine.is_none()) {
    a.sine = dof_values(sine, "servo", app::Setting::kSine, 2);
  }
  if (py::isinstance<py::str>(command)) {
    a.command_file = command.cast<std::string>();
  } else if (!command.is_none()) {
    a.command_samples = command_samples(command, degrees);
  }
  if (!sweep.is_none()) {
    a.sweep =
        app::read_dof_values(sweep.cast<std::string>(), a.spelling.name(app::Setting::kSweep), 0);
  }
  a.control = control;
  if (!feedforward.is_none()) {
    a.feedforward = feedforward.cast<std::string>();
  }
  a.integral = integral;
  a.frequency_hz = frequency;
  a.damping = damping;
  a.actuator = actuator;
  a.actuator_bandwidth_hz = actuator_bandwidth;
  a.end_time_s = end_time;
  a.interval_s = interval;
  a.rtol = rtol;
  a.atol = atol;
  a.from_hz = from_hz;
  a.to_hz = to_hz;
  a.points = points;
  a.amplitude = amplitude;

  // As --config: the file gives the platform and the [actuator] table.
  std::string config_path;
  const Platform platform = servo_platform(config, platform_object, config_path);
  sim::ServoOptions options;
  if (auto valid = app::servo_options(platform, config_path, a, options); !valid) {
    throw py::value_error("tmbs.servo: " + valid.message());
  }

  if (a.sweep) {
    return servo_sweep(platform, options, a);
  }
  return servo_run(platform, options, degrees);
}

}  // namespace

void bind_servo(py::module_& module) {
  module.def("servo", &servo, py::kw_only(), py::arg("step") = py::none(),
             py::arg("sine") = py::none(), py::arg("command") = py::none(),
             py::arg("sweep") = py::none(), py::arg("control") = "decoupled",
             py::arg("feedforward") = py::none(), py::arg("integral") = false,
             py::arg("frequency") = 5.0, py::arg("damping") = 0.7, py::arg("actuator") = "ideal",
             py::arg("actuator_bandwidth") = 20.0, py::arg("force") = py::none(),
             py::arg("end_time") = 2.0, py::arg("interval") = 0.005, py::arg("rtol") = 1e-10,
             py::arg("atol") = 1e-10, py::arg("from_hz") = 0.5, py::arg("to_hz") = 50.0,
             py::arg("points") = 25, py::arg("amplitude") = 0.01, py::arg("config") = py::none(),
             py::arg("platform") = py::none(), py::arg("degrees") = false, kServoDoc);
}

}  // namespace tmbs::python
