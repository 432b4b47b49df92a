// The servo's frequency response: sinusoidal commands of one degree of freedom through the
// closed loop, each fitted for its amplitude ratio and phase, and the -3 dB bandwidth.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "tmbs/sim/servo.hpp"

namespace tmbs::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Result<void> validate_sweep(const SweepOptions& sweep) {
  if (sweep.dof < 0 || sweep.dof > 5) {
    return Error{"the swept degree of freedom must be one of EUx, EUy, EUz, X, Y, Z"};
  }
  if (!std::isfinite(sweep.from_hz) || !std::isfinite(sweep.to_hz) || !(sweep.from_hz > 0.0) ||
      !(sweep.to_hz >= sweep.from_hz)) {
    return Error{fmt::format("the sweep needs 0 < {} <= {}, finite [Hz] (got {} and {})",
                             sweep.names.from, sweep.names.to, sweep.from_hz, sweep.to_hz)};
  }
  if (sweep.points < 1 || sweep.points > 1000) {
    return Error{fmt::format("the number of sweep points must be 1..1000 (got {})", sweep.points)};
  }
  if (!std::isfinite(sweep.amplitude) || !(sweep.amplitude > 0.0)) {
    return Error{fmt::format("the sweep amplitude must be a positive finite number (got {})",
                             sweep.amplitude)};
  }
  if (sweep.fit_cycles < 1 || sweep.samples_per_cycle < 8) {
    return Error{"the sweep needs at least one fitted cycle and 8 samples per cycle"};
  }
  return {};
}

namespace {

/// The settling time of the linearised loop at neutral (9.2 / its slowest decay rate) [s], or
/// an Error: the loop cannot be linearised, or is not stable.
Result<void> settle_time(const Platform& config, const ServoOptions& base, double& settle_s) {
  const ServoController controller =
      make_servo_controller(config.geometry, config.mass, base.servo);
  if (controller.status != Status::kOk) {
    return Error{fmt::format("no closed loop at neutral ({})", describe(controller.status))};
  }
  const ServoLinearization lin =
      linearize_servo(config.geometry, config.mass, controller, Pose::neutral());
  if (lin.status != Status::kOk) {
    return Error{
        fmt::format("the closed loop has no equilibrium at neutral ({})", describe(lin.status))};
  }
  double slowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < lin.size; ++i) {
    slowest = std::min(slowest, -lin.poles(i).real());
  }
  if (!(slowest > 0.0)) {
    return Error{
        "the closed loop is not stable at neutral (a pole of its linearisation has a real "
        "part >= 0): nothing settles"};
  }
  settle_s = 9.2 / slowest;
  return {};
}

/// The frequency of point k [Hz].
double point_frequency(const SweepOptions& sweep, int k) {
  const double fraction =
      sweep.points == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(sweep.points - 1);
  return sweep.from_hz * std::pow(sweep.to_hz / sweep.from_hz, fraction);
}

/// The whole cycles skipped at frequency f_hz before the fit.
double settle_cycles(double settle_s, double f_hz) {
  return std::max(2.0, std::ceil(settle_s * f_hz));
}

}  // namespace

Result<void> sweep_error(const Platform& config, const ServoOptions& base,
                         const SweepOptions& sweep) {
  if (auto error = validate_sweep(sweep); !error) {
    return error;
  }
  double settle_s = 0.0;
  if (auto error = settle_time(config, base, settle_s); !error) {
    return error;
  }
  // Every point reports samples_per_cycle times a cycle over its settling and fitted cycles:
  // the whole sweep is held to the reports of one run (kMaxReports), as simulate's runs are.
  double reports = 0.0;
  for (int k = 0; k < sweep.points; ++k) {
    const double f = point_frequency(sweep, k);
    reports += (settle_cycles(settle_s, f) + sweep.fit_cycles) * sweep.samples_per_cycle;
  }
  if (!(reports <= kMaxReports)) {
    return Error{fmt::format(
        "the sweep needs about {:.3g} reports ({} a cycle over the {:.3g} s the loop takes to "
        "settle and {} fitted cycles, up to {:.6g} Hz); at most {:.3g} are allowed: lower {} "
        "or {}",
        reports, sweep.samples_per_cycle, settle_s, sweep.fit_cycles, sweep.to_hz, kMaxReports,
        sweep.names.to, sweep.names.points)};
  }
  return {};
}

namespace {

/// The reports of a point at frequency f_hz: samples_per_cycle times its settling and fitted
/// cycles.
double point_reports(const SweepOptions& sweep, double settle_s, double f_hz) {
  return (settle_cycles(settle_s, f_hz) + sweep.fit_cycles) * sweep.samples_per_cycle;
}

/// One frequency: the sine from rest, the transient skipped, the response fitted over whole
/// cycles (phase unwrapped against previous_phase).
SweepPoint measure_point(const Platform& config, const ServoOptions& base,
                         const SweepOptions& sweep, double settle_s, double f,
                         double previous_phase) {
  const double period = 1.0 / f;
  // At most kMaxReports / samples_per_cycle cycles (sweep_error, and the refinements'
  // budget below): the casts below are exact.
  const double skipped_cycles = settle_cycles(settle_s, f);
  ServoOptions options = base;
  options.full_report = false;
  options.command.kind = ServoCommand::Kind::kSine;
  options.command.dof = sweep.dof;
  options.command.amplitude = sweep.amplitude;
  options.command.frequency_hz = f;
  options.communication_interval_s = period / sweep.samples_per_cycle;
  options.end_time_s = (skipped_cycles + sweep.fit_cycles) * period;
  const long long first = static_cast<long long>(skipped_cycles) * sweep.samples_per_cycle;
  const long long count = static_cast<long long>(sweep.fit_cycles) * sweep.samples_per_cycle;
  std::array<std::complex<double>, 6> sums{};
  long long index = 0;
  long long used = 0;
  const SimulationResult run = run_servo(config, options, [&](const ServoSample& s) {
    if (index >= first && index < first + count) {
      const Vector6d pose = s.state.pose.to_vector();
      const std::complex<double> phasor =
          std::exp(std::complex<double>(0.0, -2.0 * std::numbers::pi * f * s.time_s));
      for (std::size_t j = 0; j < 6; ++j) {
        sums[j] += pose(static_cast<int>(j)) * phasor;
      }
      ++used;
    }
    ++index;
  });
  SweepPoint point;
  point.frequency_hz = f;
  if (run.status != Status::kOk || used != count) {
    point.status = run.status != Status::kOk ? run.status : Status::kNotConverged;
    point.gain_db = point.phase_deg = kNaN;
    point.response_db.fill(kNaN);
    return point;
  }
  // The complex amplitude of A sin(w t) is -i A; H = c / (-i A).
  const std::complex<double> command_amplitude(0.0, -sweep.amplitude);
  for (std::size_t j = 0; j < 6; ++j) {
    const std::complex<double> c = 2.0 * sums[j] / static_cast<double>(count);
    // Below 1e-12 of the amplitude the response is round-off: reported as the floor.
    const double ratio = std::abs(c) / sweep.amplitude;
    point.response_db[j] = ratio > 1e-12 ? 20.0 * std::log10(ratio) : kResponseFloorDb;
    if (static_cast<int>(j) == sweep.dof) {
      const std::complex<double> H = c / command_amplitude;
      point.gain_db = 20.0 * std::log10(std::abs(H));
      double phase = std::arg(H) * 180.0 / std::numbers::pi;
      phase -= 360.0 * std::round((phase - previous_phase) / 360.0);  // unwrap
      point.phase_deg = phase;
    }
  }
  return point;
}

/// The -3 dB crossing between out.points[k - 1] (at or above -3 dB) and out.points[k] (below),
/// refined within reports_left: out's bandwidth and bracket, or its status and place when a
/// refinement fails.
void refine_bandwidth(const Platform& config, const ServoOptions& base, const SweepOptions& sweep,
                      std::size_t k, double reports_left, SweepResult& out) {
  // The Illinois variant of regula falsi on g(ln f) + 3 = 0 between the two points (g the
  // gain [dB]), each new frequency simulated as a sweep point is, until the bracket is within
  // kBracketRatio (0.2 %): the crossing then lies within it, and the log interpolation across
  // it is within 0.2 % of the crossing of the simulated response.
  constexpr double kBracketRatio = 1.002;
  constexpr int kMostRefinements = 24;
  double x_lo = std::log(out.points[k - 1].frequency_hz);
  double x_hi = std::log(out.points[k].frequency_hz);
  double g_lo = out.points[k - 1].gain_db + 3.0;  // >= 0
  double g_hi = out.points[k].gain_db + 3.0;      // < 0
  int side = 0;                                   // the end kept last time: -1 low, +1 high
  while (x_hi - x_lo > std::log(kBracketRatio) && out.refinements < kMostRefinements) {
    double x = (x_lo * g_hi - x_hi * g_lo) / (g_hi - g_lo);
    // Not too near an end, so that the bracket shrinks from both sides.
    const double margin = 0.05 * (x_hi - x_lo);
    x = std::clamp(x, x_lo + margin, x_hi - margin);
    if (!(point_reports(sweep, out.settle_time_s, std::exp(x)) <= reports_left)) {
      break;  // no more reports: the bracket so far (the message names it)
    }
    reports_left -= point_reports(sweep, out.settle_time_s, std::exp(x));
    const SweepPoint point = measure_point(config, base, sweep, out.settle_time_s, std::exp(x),
                                           out.points[k - 1].phase_deg);
    ++out.refinements;
    if (point.status != Status::kOk) {
      out.status = point.status;
      out.place = BandwidthPlace::kNone;
      return;
    }
    const double g = point.gain_db + 3.0;
    if (g >= 0.0) {
      x_lo = x;
      g_lo = g;
      if (side == -1) {
        g_hi *= 0.5;  // Illinois: the end kept twice counts half
      }
      side = -1;
    } else {
      x_hi = x;
      g_hi = g;
      if (side == +1) {
        g_lo *= 0.5;
      }
      side = +1;
    }
  }
  out.bandwidth_hz = std::exp(x_lo + (x_hi - x_lo) * std::clamp(g_lo / (g_lo - g_hi), 0.0, 1.0));
  out.bracket_lo_hz = std::exp(x_lo);
  out.bracket_hi_hz = std::exp(x_hi);
}

}  // namespace

SweepResult sweep(const Platform& config, const ServoOptions& base, const SweepOptions& sweep) {
  SweepResult out;
  out.bandwidth_hz = kNaN;
  out.bracket_lo_hz = kNaN;
  out.bracket_hi_hz = kNaN;
  if (const Result<void> error = sweep_error(config, base, sweep); !error) {
    out.status = Status::kInvalidArgument;
    out.error = error.message();
    return out;
  }
  if (const Result<void> error = settle_time(config, base, out.settle_time_s); !error) {
    out.status = Status::kInvalidArgument;
    out.error = error.message();
    return out;
  }
  // The reports left for the refinements within kMaxReports.
  double reports_left = kMaxReports;
  double previous_phase = 0.0;
  for (int k = 0; k < sweep.points; ++k) {
    const double f = point_frequency(sweep, k);
    reports_left -= point_reports(sweep, out.settle_time_s, f);
    const SweepPoint point =
        measure_point(config, base, sweep, out.settle_time_s, f, previous_phase);
    if (point.status == Status::kOk) {
      previous_phase = point.phase_deg;
    }
    out.points.push_back(point);
  }
  for (std::size_t k = 0; k < out.points.size(); ++k) {
    if (out.points[k].status != Status::kOk) {
      out.status = out.points[k].status;
      return out;  // a point that failed: no bandwidth is claimed
    }
  }
  // Where the first -3 dB crossing is: below the first frequency, above the last, or between
  // two neighbours, where it is refined.
  if (sweep.points < 2 || !(sweep.to_hz > sweep.from_hz)) {
    out.place = BandwidthPlace::kTooFewPoints;
    return out;
  }
  std::size_t k = 0;
  while (k < out.points.size() && !(out.points[k].gain_db < -3.0)) {
    ++k;
  }
  if (k == 0) {
    out.place = BandwidthPlace::kBelowRange;
    return out;
  }
  if (k == out.points.size()) {
    out.place = BandwidthPlace::kAboveRange;
    return out;
  }
  out.place = BandwidthPlace::kBetween;
  refine_bandwidth(config, base, sweep, k, reports_left, out);
  return out;
}

}  // namespace tmbs::sim
