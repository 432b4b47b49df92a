#include "tmbs/sim/servo.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <boost/numeric/odeint.hpp>

#include "report_instants.hpp"
#include "run_records.hpp"
#include "servo_motion.hpp"

namespace tmbs::sim {
namespace {

namespace odeint = boost::numeric::odeint;

using State = std::array<double, kServoStateSize>;

ServoVector to_eigen(const State& x) { return Eigen::Map<const ServoVector>(x.data()); }

State to_array(const ServoVector& x) {
  State a;
  Eigen::Map<ServoVector>(a.data()) = x;
  return a;
}

PlatformState platform_of(const State& x) {
  return state_from_vector(Eigen::Map<const Vector12d>(x.data()));
}

/// The closed loop in odeint's form; the command of a step or a hold is computed once.
class ClosedLoop {
 public:
  ClosedLoop(const Platform& config, const ServoOptions& options, const ServoController& controller)
      : config_(config),
        options_(options),
        controller_(controller),
        constant_(options.command.kind == ServoCommand::Kind::kHold ||
                  options.command.kind == ServoCommand::Kind::kStep),
        constant_command_(length_command(config.geometry, config.mass, options.servo,
                                         commanded_motion(options.command, 0.0))) {}
  LengthCommand command_at(double t) const {
    if (constant_ && t >= 0.0) {
      return constant_command_;
    }
    return length_command(config_.geometry, config_.mass, options_.servo,
                          commanded_motion(options_.command, t));
  }
  /// The integrator's right-hand side: a trajectory's command on the segment pinned (every
  /// stage of a step on the same cubic), else at t.
  void operator()(const State& x, State& dxdt, double t) const {
    const LengthCommand command =
        segment_ >= 0 ? length_command(config_.geometry, config_.mass, options_.servo,
                                       detail::commanded_motion(options_.command, t, segment_))
                      : command_at(t);
    Eigen::Map<ServoVector>(dxdt.data()) =
        servo_evaluate(config_.geometry, config_.mass, controller_, command, to_eigen(x))
            .derivative;
  }
  /// Pins the trajectory's segment the next steps are on (-1: none, the lookup at each t).
  void pin_segment(long long segment) const { segment_ = segment; }

 private:
  const Platform& config_;
  const ServoOptions& options_;
  const ServoController& controller_;
  bool constant_;
  LengthCommand constant_command_;
  mutable long long segment_ = -1;
};

Result<void> check_positive(double value, const char* name) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    return Error{fmt::format("{} must be a positive finite number (got {})", name, value)};
  }
  return {};
}

}  // namespace

int dof_index(const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (name == kDofNames[static_cast<std::size_t>(i)]) {
      return i;
    }
  }
  return -1;
}

Result<void> validate_servo(const Platform& config, const ServoOptions& options) {
  if (const ServoParameterProblem problem = servo_parameter_problem(options.servo);
      problem != ServoParameterProblem::kNone) {
    return Error{std::string(describe(problem))};
  }
  if (!std::isfinite(options.end_time_s) || options.end_time_s < 0.0) {
    return Error{
        fmt::format("the end time must be a finite number >= 0 s (got {})", options.end_time_s)};
  }
  if (auto error =
          check_positive(options.communication_interval_s, "the communication interval [s]");
      !error) {
    return error;
  }
  if (options.end_time_s / options.communication_interval_s > kMaxReports) {
    return Error{
        fmt::format("end time / communication interval = {} reports; at most {} are allowed",
                    options.end_time_s / options.communication_interval_s, kMaxReports)};
  }
  if (auto error = check_positive(options.relative_tolerance, "the relative tolerance"); !error) {
    return error;
  }
  if (auto error = check_positive(options.absolute_tolerance, "the absolute tolerance"); !error) {
    return error;
  }
  const ServoCommand& c = options.command;
  if (c.kind == ServoCommand::Kind::kStep || c.kind == ServoCommand::Kind::kSine) {
    if (c.dof < 0 || c.dof > 5) {
      return Error{"the degree of freedom must be one of EUx, EUy, EUz, X, Y, Z"};
    }
    if (!std::isfinite(c.amplitude)) {
      return Error{"the amplitude must be a finite number"};
    }
  }
  if (c.kind == ServoCommand::Kind::kSine &&
      !(std::isfinite(c.frequency_hz) && c.frequency_hz > 0.0)) {
    return Error{fmt::format("the sine frequency must be a positive finite number [Hz] (got {})",
                             c.frequency_hz)};
  }
  if (c.kind == ServoCommand::Kind::kTrajectory) {
    if (c.time_s.empty() || c.time_s.size() != c.pose.size()) {
      return Error{"the command trajectory has no rows"};
    }
    for (std::size_t i = 0; i < c.time_s.size(); ++i) {
      if (!std::isfinite(c.time_s[i]) || !c.pose[i].allFinite()) {
        return Error{
            fmt::format("command row {}: the time and the pose must be finite numbers", i + 1)};
      }
      if (i > 0 && !(c.time_s[i] > c.time_s[i - 1])) {
        return Error{
            fmt::format("command row {}: the times must increase strictly (T = {} after {})", i + 1,
                        c.time_s[i], c.time_s[i - 1])};
      }
    }
  }
  // The commanded poses the loops will see must have lengths and a regular S: those the
  // command visits over [0, end time], and only those.
  for (const auto& [pose, time_s] : detail::visited_poses(c, options.end_time_s)) {
    const LengthCommand command =
        length_command(config.geometry, config.mass, options.servo, CommandedMotion::at_rest(pose));
    const Status state = check_state(config.geometry, options.limits, PlatformState::at_rest(pose));
    if (command.status != Status::kOk || state != Status::kOk) {
      return Error{fmt::format(
          "the commanded pose ({}, {}, {}, {}, {}, {}) at t = {} s is outside the model: {}",
          pose.euler.x(), pose.euler.y(), pose.euler.z(), pose.offset.x(), pose.offset.y(),
          pose.offset.z(), time_s,
          describe(command.status != Status::kOk ? command.status : state))};
    }
  }
  return servo_start_error(config, options);
}

namespace {

/// The report at a communication instant: the sample (with the dynamics report when
/// full_report), the counts and the last valid state in the result, and the observer's call.
class ServoReporter {
 public:
  ServoReporter(const Platform& config, const ServoOptions& options,
                const ServoController& controller, const ClosedLoop& loop,
                const ServoObserver& observer, SimulationResult& result)
      : config_(config),
        options_(options),
        controller_(controller),
        loop_(loop),
        observer_(observer),
        result_(result) {}

  void report(double t, const State& x) {
    sample_.time_s = t;
    sample_.state = platform_of(x);
    sample_.x = to_eigen(x);
    sample_.command = loop_.command_at(t);
    sample_.loop =
        servo_evaluate(config_.geometry, config_.mass, controller_, sample_.command, sample_.x);
    if (options_.full_report) {
      sample_.report = dynamics_report(config_.geometry, config_.mass, options_.servo.model,
                                       sample_.loop.force_lb, sample_.state, false);
    }
    record_report(result_, t, sample_.state);
    if (observer_) {
      observer_(sample_);
    }
  }

 private:
  const Platform& config_;
  const ServoOptions& options_;
  const ServoController& controller_;
  const ClosedLoop& loop_;
  const ServoObserver& observer_;
  SimulationResult& result_;
  ServoSample sample_{};
};

/// The first instant outside the model in (t_valid, t_invalid] on the dense output
/// (record_exit), given the loop's state at any instant of the bracket.
template <typename StateAt>
void locate_exit(const Platform& config, const ServoOptions& options, double t_valid,
                 double t_invalid, Status status, const StateAt& state_at,
                 SimulationResult& result) {
  record_exit(
      t_valid, t_invalid, status, [&](double t) { return platform_of(state_at(t)); },
      [&](const PlatformState& state) {
        return check_state(config.geometry, options.limits, state);
      },
      result);
}

/// A trajectory's samples as the ends of the integrator's steps: the cubic between two samples
/// is smooth, but its acceleration (fed forward) jumps at each sample, and a step across a
/// jump fails its error test until it is a few ulps long. So no step crosses a sample: the
/// segment ahead is pinned for every stage of the step (ClosedLoop::pin_segment), the step is
/// shortened to end on the next sample, and the integrator restarts there on the next segment.
class SampleSteps {
 public:
  explicit SampleSteps(const ServoCommand& command)
      : times_(command.kind == ServoCommand::Kind::kTrajectory && command.time_s.size() >= 2
                   ? &command.time_s
                   : nullptr) {}

  /// Before a step: pins the segment of the stepper's time and restarts the stepper where the
  /// segment changed or its next step would cross the segment's end.
  template <typename Stepper>
  void before_step(Stepper& stepper, const ClosedLoop& loop) {
    if (times_ == nullptr) {
      return;
    }
    const std::vector<double>& ts = *times_;
    double t = stepper.current_time();
    long long segment = -1;
    if (t >= ts.front() && t < ts.back()) {
      const auto upper = std::upper_bound(ts.begin(), ts.end(), t);
      auto k = static_cast<std::size_t>(upper - ts.begin()) - 1;
      // A time a few ulps short of a sample (a step ended on it in floating point) is on it.
      if (ts[k + 1] - t <= 1e-9 * (ts[k + 1] - ts[k])) {
        t = ts[++k];
      }
      segment = k + 1 < ts.size() ? static_cast<long long>(k) : -1;
    }
    double dt = stepper.current_time_step();
    const bool crosses = segment >= 0 && t + dt > ts[static_cast<std::size_t>(segment) + 1];
    if (crosses) {
      dt = ts[static_cast<std::size_t>(segment) + 1] - t;
    }
    if (segment != segment_ || crosses) {
      segment_ = segment;
      loop.pin_segment(segment);
      const State x = stepper.current_state();
      stepper.initialize(x, t, dt);
    }
  }

 private:
  const std::vector<double>* times_;
  long long segment_ = -2;  // none pinned yet
};

/// The closed loop integrated from x0 with Dormand-Prince 5(4) on its dense output: a report
/// at each communication instant, and the stop rules of simulate.
void integrate_servo(const Platform& config, const ServoOptions& options, const ClosedLoop& loop,
                     const ReportInstants& instants, const ServoVector& x0, ServoReporter& reporter,
                     SimulationResult& result) {
  using Stepper = odeint::runge_kutta_dopri5<State>;
  auto stepper = odeint::make_dense_output(options.absolute_tolerance, options.relative_tolerance,
                                           options.communication_interval_s, Stepper());
  stepper.initialize(to_array(x0), 0.0, std::min(options.communication_interval_s, 1e-3));
  const auto state_at = [&stepper](double t) {
    State x;
    stepper.calc_state(t, x);
    return x;
  };
  const auto check = [&](const State& x) {
    return check_state(config.geometry, options.limits, platform_of(x));
  };

  reporter.report(0.0, to_array(x0));
  SampleSteps sample_steps(options.command);
  long long next = 1;
  while (next < instants.count()) {
    sample_steps.before_step(stepper, loop);
    if (result.step_count >= options.max_steps) {
      result.status = Status::kNotConverged;
      result.stop_time_s = stepper.current_time();
      return;
    }
    try {
      stepper.do_step(loop);
    } catch (const std::exception&) {  // odeint: no step size meets the tolerances
      result.status = Status::kNotConverged;
      result.stop_time_s = stepper.current_time();
      return;
    }
    ++result.step_count;
    if (options.progress && !options.progress(stepper.current_time(), result.step_count)) {
      result.cancelled = true;
      result.status = Status::kNotConverged;
      result.stop_time_s = stepper.current_time();
      return;
    }
    const double t_current = stepper.current_time();
    double t_valid = stepper.previous_time();
    for (; next < instants.count() && instants.at(next) <= t_current; ++next) {
      const double t = instants.at(next);
      const State x = state_at(t);
      if (const Status status = check(x); status != Status::kOk) {
        locate_exit(config, options, t_valid, t, status, state_at, result);
        return;
      }
      reporter.report(t, x);
      t_valid = t;
    }
    if (next >= instants.count()) {
      break;
    }
    if (const Status status = check(stepper.current_state()); status != Status::kOk) {
      locate_exit(config, options, t_valid, t_current, status, state_at, result);
      return;
    }
  }
  result.status = Status::kOk;
  result.stop_time_s = options.end_time_s;
}

}  // namespace

SimulationResult run_servo(const Platform& config, const ServoOptions& options,
                           const ServoObserver& observer) {
  SimulationResult result;
  result.last_valid_state = PlatformState::at_rest(Pose::neutral());
  if (!validate_servo(config, options)) {
    result.status = Status::kInvalidArgument;
    return result;
  }
  const ServoController controller =
      make_servo_controller(config.geometry, config.mass, options.servo);
  if (controller.status != Status::kOk) {
    result.status = controller.status;
    return result;
  }
  ServoVector x0;
  const Status equilibrium =
      servo_equilibrium(config.geometry, config.mass, controller, Pose::neutral(), x0);
  if (equilibrium != Status::kOk) {
    result.status = equilibrium;
    return result;
  }
  const ClosedLoop loop(config, options, controller);
  const ReportInstants instants(options.communication_interval_s, options.end_time_s);
  ServoReporter reporter(config, options, controller, loop, observer, result);
  integrate_servo(config, options, loop, instants, x0, reporter, result);
  return result;
}

}  // namespace tmbs::sim
