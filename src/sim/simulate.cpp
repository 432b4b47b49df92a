#include "tmbs/sim/simulate.hpp"

#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <boost/numeric/odeint.hpp>

#include "report_instants.hpp"
#include "run_records.hpp"

namespace tmbs::sim {
namespace {

namespace odeint = boost::numeric::odeint;

/// The integrator's state: (EUx, EUy, EUz, X, Y, Z, wx, wy, wz, VX, VY, VZ). A std::array
/// with odeint's default range algebra needs no allocation.
using State = std::array<double, kStateSize>;

Vector12d to_eigen(const State& x) { return Eigen::Map<const Vector12d>(x.data()); }

State to_array(const Vector12d& x) {
  State a;
  Eigen::Map<Vector12d>(a.data()) = x;
  return a;
}

PlatformState platform_state(const State& x) { return state_from_vector(to_eigen(x)); }

/// The equations of motion in odeint's form dxdt = f(x, t).
class EquationsOfMotion {
 public:
  EquationsOfMotion(const Platform& config, const SimulationOptions& options)
      : config_(config), options_(options) {}
  void operator()(const State& x, State& dxdt, double /*t*/) const {
    Eigen::Map<Vector12d>(dxdt.data()) =
        state_derivative_vector(config_.geometry, config_.mass, options_.model, options_.force_lb,
                                Eigen::Map<const Vector12d>(x.data()));
  }

 private:
  const Platform& config_;
  const SimulationOptions& options_;
};

/// The first instant outside the model in (t_valid, t_invalid] (record_exit).
template <typename StateAt>
void locate_exit(const Platform& config, const SimulationOptions& options, double t_valid,
                 double t_invalid, Status invalid_status, const StateAt& state_at,
                 SimulationResult& result) {
  record_exit(
      t_valid, t_invalid, invalid_status, state_at,
      [&](const PlatformState& state) {
        return check_state(config.geometry, options.limits, state);
      },
      result);
}

class Reporter {
 public:
  Reporter(const Platform& config, const SimulationOptions& options, const ReportObserver& observer,
           SimulationResult& result)
      : config_(config), options_(options), observer_(observer), result_(result) {}

  void report(double t, const PlatformState& state) {
    sample_.time_s = t;
    sample_.state = state;
    sample_.report = dynamics_report(config_.geometry, config_.mass, options_.model,
                                     options_.force_lb, state, options_.with_decoupling);
    record_report(result_, t, state);
    if (observer_) {
      observer_(sample_);
    }
  }

 private:
  const Platform& config_;
  const SimulationOptions& options_;
  const ReportObserver& observer_;
  SimulationResult& result_;
  Sample sample_{};
};

void run_dormand_prince(const Platform& config, const SimulationOptions& options,
                        const ReportInstants& instants, Reporter& reporter,
                        SimulationResult& result) {
  using Stepper = odeint::runge_kutta_dopri5<State>;
  // The largest step is one communication interval, so no stop check is ever further apart.
  auto stepper = odeint::make_dense_output(options.absolute_tolerance, options.relative_tolerance,
                                           options.communication_interval_s, Stepper());
  const EquationsOfMotion system(config, options);
  const double first_step = std::min(options.communication_interval_s, 1e-3);
  stepper.initialize(to_array(to_vector(options.initial)), 0.0, first_step);
  const auto state_at = [&stepper](double t) {
    State x;
    stepper.calc_state(t, x);
    return platform_state(x);
  };
  long long next = 1;  // the report at t = 0 is made by the caller
  while (next < instants.count()) {
    if (result.step_count >= options.max_steps) {
      result.status = Status::kNotConverged;
      result.stop_time_s = stepper.current_time();
      return;
    }
    try {
      stepper.do_step(system);
    } catch (const std::exception&) {  // odeint's step_adjustment_error: no step size found
      result.status = Status::kNotConverged;
      result.stop_time_s = stepper.current_time();
      return;
    }
    ++result.step_count;
    if (options.progress && !options.progress(stepper.current_time(), result.step_count)) {
      result.cancelled = true;
      result.stop_time_s = stepper.current_time();
      return;
    }
    const double t_previous = stepper.previous_time();
    const double t_current = stepper.current_time();
    double t_valid = t_previous;
    for (; next < instants.count() && instants.at(next) <= t_current; ++next) {
      const double t = instants.at(next);
      const PlatformState state = state_at(t);
      const Status status = check_state(config.geometry, options.limits, state);
      if (status != Status::kOk) {
        locate_exit(config, options, t_valid, t, status, state_at, result);
        return;
      }
      reporter.report(t, state);
      t_valid = t;
    }
    if (next >= instants.count()) {
      break;  // the step may end past the end time; only the instants up to it count
    }
    const PlatformState current = platform_state(stepper.current_state());
    const Status status = check_state(config.geometry, options.limits, current);
    if (status != Status::kOk) {
      locate_exit(config, options, t_valid, t_current, status, state_at, result);
      return;
    }
  }
  result.status = Status::kOk;
  result.stop_time_s = options.end_time_s;
}

void run_runge_kutta4(const Platform& config, const SimulationOptions& options,
                      const ReportInstants& instants, Reporter& reporter,
                      SimulationResult& result) {
  odeint::runge_kutta4<State> stepper;
  const EquationsOfMotion system(config, options);
  // n equal steps per communication interval, each no longer than the largest step allowed.
  const double steps_per_interval =
      std::ceil(options.communication_interval_s / options.rk4_max_step_s * (1.0 - 1e-12));
  result.step_s = options.communication_interval_s / std::max(1.0, steps_per_interval);
  State x = to_array(to_vector(options.initial));
  for (long long next = 1; next < instants.count(); ++next) {
    const double t_start = instants.at(next - 1);
    const double t_end = instants.at(next);
    const double n = std::max(1.0, std::ceil((t_end - t_start) / result.step_s * (1.0 - 1e-9)));
    const double h = (t_end - t_start) / n;
    const auto step_count = static_cast<long long>(n);
    for (long long k = 0; k < step_count; ++k) {
      if (result.step_count >= options.max_steps) {
        result.status = Status::kNotConverged;
        result.stop_time_s = t_start + static_cast<double>(k) * h;
        return;
      }
      const double t = t_start + static_cast<double>(k) * h;
      const State x_start = x;
      stepper.do_step(system, x, t, h);
      ++result.step_count;
      if (options.progress && !options.progress(t + h, result.step_count)) {
        result.cancelled = true;
        result.stop_time_s = t + h;
        return;
      }
      const Status status = check_state(config.geometry, options.limits, platform_state(x));
      if (status != Status::kOk) {
        // A shortened step from the last valid state is the Runge-Kutta 4 state at t + tau.
        const auto state_at = [&](double t_at) {
          State y;
          stepper.do_step(system, x_start, t, y, t_at - t);
          return platform_state(y);
        };
        locate_exit(config, options, t, t + h, status, state_at, result);
        return;
      }
    }
    reporter.report(t_end, platform_state(x));
  }
  result.status = Status::kOk;
  result.stop_time_s = options.end_time_s;
}

Result<void> check_finite_positive(double value, const char* name) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    return Error{fmt::format("{} must be a positive finite number (got {})", name, value)};
  }
  return {};
}

}  // namespace

Vector6d report_forces_lb() {
  Vector6d force_lb;
  force_lb << 16735.55, 16735.55, 16735.55, 16735.55, 16735.55, 14735.55;
  return force_lb;
}

Result<void> validate(const Platform& config, const SimulationOptions& options) {
  if (!options.force_lb.allFinite()) {
    return Error{"the actuator forces must be finite numbers"};
  }
  if (!std::isfinite(options.end_time_s) || options.end_time_s < 0.0) {
    return Error{
        fmt::format("the end time must be a finite number >= 0 s (got {})", options.end_time_s)};
  }
  if (auto error =
          check_finite_positive(options.communication_interval_s, "the communication interval [s]");
      !error) {
    return error;
  }
  if (options.end_time_s / options.communication_interval_s > kMaxReports) {
    return Error{
        fmt::format("end time / communication interval = {} reports; at most {} are allowed",
                    options.end_time_s / options.communication_interval_s, kMaxReports)};
  }
  if (options.integrator == Integrator::kDormandPrince) {
    if (auto error = check_finite_positive(options.relative_tolerance, "the relative tolerance");
        !error) {
      return error;
    }
    if (auto error = check_finite_positive(options.absolute_tolerance, "the absolute tolerance");
        !error) {
      return error;
    }
    // Below a few ulps no step can meet the tolerance.
    if (options.relative_tolerance < 1e-15 && options.absolute_tolerance < 1e-15) {
      return Error{"the relative or the absolute tolerance must be at least 1e-15"};
    }
  } else {
    if (auto error = check_finite_positive(options.rk4_max_step_s, "the Runge-Kutta step [s]");
        !error) {
      return error;
    }
  }
  if (!to_vector(options.initial).allFinite()) {
    return Error{"the initial pose and rates must be finite numbers"};
  }
  if (!std::isfinite(options.limits.max_abs_euler_y_rad) ||
      !(options.limits.max_abs_euler_y_rad > 0.0) ||
      !(options.limits.max_abs_euler_y_rad < 0.5 * std::numbers::pi)) {
    return Error{"the limit on |EUy| must lie strictly between 0 and 90 deg"};
  }
  if (options.max_steps < 1) {
    return Error{"the step cap must be at least 1"};
  }
  if (const double steps = estimated_steps(config, options);
      !(steps <= static_cast<double>(options.max_steps))) {
    return Error{fmt::format(
        "the run needs at least {:.3g} integration steps ({}); at most {} are allowed", steps,
        options.integrator == Integrator::kRungeKutta4 &&
                steps <= options.end_time_s / options.rk4_max_step_s * 1.000001
            ? "end time / step"
            : "end time x initial rotation rate / 0.1 rad",
        options.max_steps)};
  }
  const MassProperties& mass = config.mass;
  if (!std::isfinite(mass.mass_dynamics) || !(mass.mass_dynamics > 0.0) ||
      !mass.inertia_P.allFinite() || !(mass.inertia_P.array() > 0.0).all() ||
      !std::isfinite(mass.gravity)) {
    return Error{"the mass properties must be finite, with positive mass and inertias"};
  }
  // Finite forces and state can still overflow in the accelerations (Q = 1e308 lb).
  const StateDerivative start =
      state_derivative(config.geometry, mass, options.model, options.force_lb, options.initial);
  if (!start.wd_BP_P.allFinite() || !start.a_BPo_B.allFinite() || !start.net_force_B.allFinite() ||
      !start.net_torque_P.allFinite() || !start.euler_rate.allFinite()) {
    return Error{
        "the forces and the initial state give accelerations that are not finite numbers "
        "(forces or rates too large)"};
  }
  return {};
}

double estimated_steps(const Platform& config, const SimulationOptions& options) {
  // The linear rate turns into a rotation rate at the platform's joint radius (Eq 19).
  const double radius_in = std::sqrt(config.geometry.p_PoPi_P.colwise().squaredNorm().mean());
  const double rotation_rate = options.initial.w_BP_P.norm() +
                               (radius_in > 0.0 ? options.initial.v_BPo_B.norm() / radius_in : 0.0);
  double steps = options.end_time_s * rotation_rate / kMaxRotationPerStepRad;
  if (options.integrator == Integrator::kRungeKutta4) {
    steps = std::max(steps, options.end_time_s / options.rk4_max_step_s);
  }
  return std::isnan(steps) ? std::numeric_limits<double>::infinity() : steps;
}

SimulationResult simulate(const Platform& config, const SimulationOptions& options,
                          const ReportObserver& observer) {
  SimulationResult result;
  result.last_valid_state = options.initial;
  if (!validate(config, options)) {
    result.status = Status::kInvalidArgument;
    return result;
  }
  const Status initial_status = check_state(config.geometry, options.limits, options.initial);
  if (initial_status != Status::kOk) {
    result.status = initial_status;
    result.stop_time_s = 0.0;
    result.last_valid_time_s = std::numeric_limits<double>::quiet_NaN();
    result.last_report_time_s = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  const ReportInstants instants(options.communication_interval_s, options.end_time_s);
  Reporter reporter(config, options, observer, result);
  reporter.report(0.0, options.initial);
  if (options.integrator == Integrator::kDormandPrince) {
    run_dormand_prince(config, options, instants, reporter, result);
  } else {
    run_runge_kutta4(config, options, instants, reporter, result);
  }
  return result;
}

std::string describe_stop(const SimulationResult& result, const SimulationOptions& options) {
  if (result.status == Status::kOk) {
    return fmt::format("reached t = {} s", options.end_time_s);
  }
  if (result.status == Status::kInvalidArgument) {
    return "invalid simulation options";
  }
  std::string reason(describe(result.status));
  if (result.status == Status::kEulerSingularity) {
    reason = fmt::format(
        "|EUy| reached the limit of {:.6g} deg (the Euler-rate singularity is "
        "at 90 deg)",
        options.limits.max_abs_euler_y_rad * 180.0 / std::numbers::pi);
  } else if (result.status == Status::kNotConverged) {
    reason = result.step_count >= options.max_steps
                 ? fmt::format("the cap of {} integration steps was reached", options.max_steps)
                 : std::string(
                       "the integrator could not find a step size that meets the "
                       "tolerances");
  }
  if (result.report_count == 0) {
    return fmt::format("stopped at t = {} s: {}; the initial state is outside the model",
                       result.stop_time_s, reason);
  }
  return fmt::format("stopped at t = {:.9g} s, before the end time {} s: {}", result.stop_time_s,
                     options.end_time_s, reason);
}

}  // namespace tmbs::sim
