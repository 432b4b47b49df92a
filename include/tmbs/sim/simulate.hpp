#pragma once
/// \file
/// The report's dynamics run (section 5.9, ACSL program TMBS DYNAMICS) in double precision:
/// the core's equations of motion integrated with error control (Dormand-Prince 5(4) with
/// dense output) or with fixed-step fourth-order Runge-Kutta, reported at the communication
/// instants, stopped cleanly where the motion leaves what the model describes.

#include <functional>
#include <string>

#include "tmbs/common/result.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/model/status.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs::sim {

/// How the equations of motion are integrated.
enum class Integrator {
  kDormandPrince,  ///< adaptive Dormand-Prince 5(4), error-controlled, dense output
  kRungeKutta4,    ///< classical fourth-order Runge-Kutta with a fixed step
};

/// The report's actuator forces: Q1..Q5 = 16735.55 lb, Q6 = 14735.55 lb.
Vector6d report_forces_lb();

/// Everything a run needs besides the platform (geometry, mass, gravity).
struct SimulationOptions {
  Vector6d force_lb = report_forces_lb();  // constant actuator forces Q1..Q6 [lb]
  double end_time_s = 5.0;                 // TSTOP [s]
  double communication_interval_s = 0.05;  // CINT: reports at 0, CINT, 2 CINT, ... [s]
  PlatformState initial = PlatformState::at_rest(Pose::neutral());
  DynamicsModel model;  // gyroscopic terms on or off
  Integrator integrator = Integrator::kDormandPrince;
  double relative_tolerance = 1e-10;  // Dormand-Prince, per step
  double absolute_tolerance = 1e-10;  // Dormand-Prince, per step [rad, in, rad/s, in/s]
  double rk4_max_step_s = 1e-3;       // Runge-Kutta 4: the largest step allowed [s]
  ValidityLimits limits;              // |EUy| limit (the Euler-rate singularity)
  bool with_decoupling = false;       // compute the D matrix at each report
  long long max_steps = 10'000'000;   // cap on integration steps, so a run always ends
  /// Called after every accepted step with the time reached and the steps so far; a run
  /// stops (SimulationResult::cancelled) when it returns false. May be empty.
  std::function<bool(double t_s, long long step_count)> progress;
};

/// Upper bounds that keep every run finite in time and memory: at most kMaxReports reports,
/// and the same step cap (SimulationOptions::max_steps) for the estimate before a run and for
/// the count during it.
inline constexpr double kMaxReports = 1e7;

/// Rotation per step below which no explicit step of a run resolves the motion: Dormand-Prince
/// at the default tolerance 1e-10 takes steps of about 0.01 rad of rotation, so a run whose
/// initial rate needs more than max_steps steps of 0.1 rad over its end time cannot finish.
inline constexpr double kMaxRotationPerStepRad = 0.1;

/// The fewest steps a run can take: end time / step for Runge-Kutta 4, and for both
/// integrators the end time times the initial rotation rate (and the linear rate over the
/// platform's joint radius) over kMaxRotationPerStepRad.
double estimated_steps(const Platform& config, const SimulationOptions& options);

/// Success if the options are valid, else an Error naming what is wrong.
Result<void> validate(const Platform& config, const SimulationOptions& options);

/// One report: the instant, the state and the quantities of Figure 5-5.
struct Sample {
  double time_s;
  PlatformState state;
  DynamicsReport report;
};

/// Called once per report, in time order.
using ReportObserver = std::function<void(const Sample&)>;

/// How a run ended.
struct SimulationResult {
  /// kOk: reached the end time. kEulerSingularity, kBelowBase, kOutsideStroke, kNonFinite:
  /// the motion left the model at stop_time_s. kNotConverged: the integrator could not find a
  /// step or the step cap was reached. kInvalidArgument: see validate().
  Status status = Status::kOk;
  double stop_time_s = 0.0;         // end time, or the first instant found outside the model
  double last_valid_time_s = 0.0;   // the last instant known inside the model (<= stop_time_s)
  PlatformState last_valid_state;   // the state at last_valid_time_s
  long long report_count = 0;       // reports delivered (all inside the model)
  double last_report_time_s = 0.0;  // the instant of the last report (NaN when none)
  long long step_count = 0;         // accepted integration steps
  double step_s = 0.0;              // Runge-Kutta 4: the step used (CINT / n); else 0
  bool cancelled = false;           // the progress callback stopped the run at stop_time_s
};

/// Integrates from the initial state over [0, end time], calling `observer` at every
/// communication instant (and at the end time if it is not one). Stop checks run at every
/// accepted step and at every report instant; when a state leaves the model the instant of
/// leaving is bracketed by bisection on the integrator's own interpolant (Dormand-Prince) or
/// on shortened steps (Runge-Kutta 4) to within a few ulps of the time, and the run stops with
/// the reports so far. Reports are only made of states inside the model.
SimulationResult simulate(const Platform& config, const SimulationOptions& options,
                          const ReportObserver& observer);

/// A message for a run that did not reach its end time, e.g. "stopped at t = 0.91 s: ...".
std::string describe_stop(const SimulationResult& result, const SimulationOptions& options);

}  // namespace tmbs::sim
