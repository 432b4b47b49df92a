// servo in the tmbs Python module: the run of `tmbs servo` (or its --sweep), its reports as
// arrays keyed by the command's CSV column names. The options are checked by the code the
// command checks them with (tmbs/app/servo_options.hpp).

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tables.hpp"
#include "tmbs/app/replay.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/sim/replay.hpp"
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

/// The loop's settings shared by tmbs.servo, tmbs.sweep and tmbs.replay, into `a`.
void loop_settings(app::ServoSettings& a, const std::string& control, const py::object& feedforward,
                   bool integral, double frequency, double damping, const std::string& actuator,
                   double actuator_bandwidth, double rtol, double atol,
                   const py::object& pressure_feedback, const py::object& velocity_feedforward) {
  a.control = control;
  if (!feedforward.is_none()) {
    a.feedforward = feedforward.cast<std::string>();
  }
  a.integral = integral;
  a.frequency_hz = frequency;
  a.damping = damping;
  a.actuator = actuator;
  a.actuator_bandwidth_hz = actuator_bandwidth;
  // The spool's gains, typed as the [actuator] table's (None: the table's own).
  if (!pressure_feedback.is_none()) {
    a.pressure_feedback = pressure_feedback.cast<double>();
  }
  if (!velocity_feedforward.is_none()) {
    a.velocity_feedforward = velocity_feedforward.cast<double>();
  }
  a.rtol = rtol;
  a.atol = atol;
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
               const py::object& config, const py::object& platform_object, bool degrees,
               const py::object& pressure_feedback, const py::object& velocity_feedforward) {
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
  loop_settings(a, control, feedforward, integral, frequency, damping, actuator, actuator_bandwidth,
                rtol, atol, pressure_feedback, velocity_feedforward);
  a.end_time_s = end_time;
  a.interval_s = interval;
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

/// (N, 6) of `poses` (angles in deg with degrees).
py::array_t<double> pose_rows(const std::vector<Vector6d>& poses, bool degrees) {
  py::array_t<double> array = new_rows(static_cast<py::ssize_t>(poses.size()), 6, false);
  auto out = array.mutable_unchecked<2>();
  for (std::size_t n = 0; n < poses.size(); ++n) {
    for (int j = 0; j < 6; ++j) {
      out(static_cast<py::ssize_t>(n), j) = poses[n](j);
    }
  }
  angles_to_degrees(array, degrees, kPoseColumns);
  return array;
}

/// The limits of a drive or a response in the result: the words, the first row outside and
/// its time (-1 and NaN when none), its status.
void limits_fields(py::dict& out, const std::string& prefix, const Platform& platform,
                   const ActuatorLimits& limits, const app::ReplaySettings& settings,
                   const std::vector<double>& time_s, const std::vector<Vector6d>& poses) {
  const Result<app::LimitFinding> finding =
      app::first_limit_violation(platform, limits, settings, time_s, poses);
  if (!finding) {
    throw py::value_error(
        fmt::format("tmbs.replay: the {} could not be checked: {}", prefix, finding.message()));
  }
  out[py::str(prefix + "_limits")] = app::describe_limits(*finding);
  out[py::str(prefix + "_first_row")] = finding->row;
  out[py::str(prefix + "_first_time")] =
      finding->row >= 0 ? finding->time_s : std::numeric_limits<double>::quiet_NaN();
  out[py::str(prefix + "_first_status")] = finding->what;
  out[py::str(prefix + "_checked")] = finding->any_limit;
}

py::dict replay(const py::object& time, const py::object& target, double tolerance, double gain,
                double gain_cap, int iterations, double band, double period,
                const py::object& stroke, const py::object& max_speed,
                const py::object& max_acceleration, const std::string& control,
                const py::object& feedforward, bool integral, double frequency, double damping,
                const std::string& actuator, double actuator_bandwidth, const py::object& force,
                double rtol, double atol, const py::object& config,
                const py::object& platform_object, bool degrees,
                const py::object& pressure_feedback, const py::object& velocity_feedforward) {
  app::ReplaySettings settings;
  app::ServoSettings& a = settings.loop;
  a.spelling = app::Spelling::python();
  settings.limits.spelling = a.spelling;
  a.degrees = degrees;
  settings.target_samples = command_samples(py::make_tuple(time, target), degrees);
  settings.tolerance = tolerance;
  settings.gain = gain;
  settings.gain_cap = gain_cap;
  settings.iterations = iterations;
  settings.band_hz = band;
  settings.period_s = period;
  if (!force.is_none()) {
    a.force = number_pair(force, "replay", app::Setting::kForce);
    settings.limits.force = **a.force;
  }
  if (!stroke.is_none()) {
    settings.limits.stroke = number_pair(stroke, "replay", app::Setting::kStroke);
  }
  if (!max_speed.is_none()) {
    settings.limits.max_speed = max_speed.cast<double>();
  }
  if (!max_acceleration.is_none()) {
    settings.limits.max_acceleration = max_acceleration.cast<double>();
  }
  loop_settings(a, control, feedforward, integral, frequency, damping, actuator, actuator_bandwidth,
                rtol, atol, pressure_feedback, velocity_feedforward);
  std::string config_path;
  const Platform platform = servo_platform(config, platform_object, config_path);
  const Result<app::ReplayTarget> target_of = app::replay_target(settings);
  if (!target_of) {
    throw py::value_error("tmbs.replay: " + target_of.message());
  }
  const Result<app::ReplayPlan> plan =
      app::replay_plan(platform, config_path, settings, *target_of);
  if (!plan) {
    throw py::value_error("tmbs.replay: " + plan.message());
  }
  const Result<ActuatorLimits> limits = app::replay_limits(settings, platform);
  if (!limits) {
    throw py::value_error("tmbs.replay: " + limits.message());
  }
  Status status = Status::kOk;
  sim::FrequencyResponse response;
  sim::ReplayResult result;
  TableCollector table(app::replay_columns());
  {
    py::gil_scoped_release release;
    response = sim::identify_response(platform, plan->loop, plan->identification, status);
    if (status == Status::kOk) {
      result = sim::replay(platform, plan->loop, target_of->time_s, target_of->pose, response,
                           plan->replay);
      std::vector<io::Cell> cells;
      for (const sim::ReplayIteration& iteration : result.iterations) {
        app::replay_cells(iteration, iteration.index == result.best, plan->replay.tolerance, cells);
        table.add(cells);
      }
    }
  }
  if (status != Status::kOk) {
    throw py::value_error(fmt::format(
        "tmbs.replay: the loop's response could not be identified: the multisine's run ended: {}",
        describe(status)));
  }
  py::dict out = table.to_dict();
  out["_T"] = py::array_t<double>(static_cast<py::ssize_t>(target_of->time_s.size()),
                                  target_of->time_s.data());
  out["_drive"] = pose_rows(result.drive, degrees);
  out["_response"] = pose_rows(result.response, degrees);
  out["_best"] = result.best;
  out["_reproduced"] = result.outcome == sim::ReplayOutcome::kReproduced;
  out["_summary"] = app::describe_outcome(result, plan->replay.tolerance);
  out["_band"] = response.band_hz;
  out["_coherence"] = response.lowest_coherence();
  for (const auto& [prefix, poses] : {std::pair{std::string("_drive"), &result.drive},
                                      std::pair{std::string("_response"), &result.response}}) {
    if (poses->size() == target_of->time_s.size()) {
      limits_fields(out, prefix, platform, *limits, settings, target_of->time_s, *poses);
    }
  }
  return out;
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
             py::arg("platform") = py::none(), py::arg("degrees") = false,
             py::arg("pressure_feedback") = py::none(),
             py::arg("velocity_feedforward") = py::none(), kServoDoc);
  module.def("replay", &replay, py::arg("T"), py::arg("target"), py::kw_only(),
             py::arg("tolerance") = 0.02, py::arg("gain") = 0.6, py::arg("gain_cap") = 10.0,
             py::arg("iterations") = 8, py::arg("band") = 0.0, py::arg("period") = 12.0,
             py::arg("stroke") = py::none(), py::arg("max_speed") = py::none(),
             py::arg("max_acceleration") = py::none(), py::arg("control") = "decoupled",
             py::arg("feedforward") = py::none(), py::arg("integral") = false,
             py::arg("frequency") = 5.0, py::arg("damping") = 0.7, py::arg("actuator") = "ideal",
             py::arg("actuator_bandwidth") = 20.0, py::arg("force") = py::none(),
             py::arg("rtol") = 1e-7, py::arg("atol") = 1e-7, py::arg("config") = py::none(),
             py::arg("platform") = py::none(), py::arg("degrees") = false,
             py::arg("pressure_feedback") = py::none(),
             py::arg("velocity_feedforward") = py::none(), kReplayDoc);
}

}  // namespace tmbs::python
