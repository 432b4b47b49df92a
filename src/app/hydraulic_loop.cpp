// The closed loop beside the hydraulic limits: its gain and phase at a pose, in columns and
// in words.

#include "tmbs/app/hydraulic_loop.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "tmbs/sim/servo.hpp"

namespace tmbs::app {

ServoCommandLinearization pose_loop(const Platform& platform, const ServoParameters& parameters,
                                    const Pose& pose) {
  const ServoController controller =
      make_servo_controller(platform.geometry, platform.mass, parameters);
  if (controller.status != Status::kOk) {
    ServoCommandLinearization none;
    none.loop.status = controller.status;
    none.loop.A.setZero();
    none.loop.equilibrium.setZero();
    none.loop.poles.setZero();
    return none;
  }
  return linearize_servo_command(platform.geometry, platform.mass, controller, pose);
}

std::string loop_failure(const ServoCommandLinearization& lin) {
  if (lin.loop.status != Status::kOk) {
    return fmt::format("the closed loop has no equilibrium at the pose ({})",
                       describe(lin.loop.status));
  }
  if (!lin.stable) {
    const std::complex<double> worst = lin.loop.poles(lin.loop.size - 1);
    return fmt::format(
        "the closed loop is unstable at the pose (a pole at {:.4g} {:+.4g}i 1/s): no gain",
        worst.real(), worst.imag());
  }
  return {};
}

std::string describe_loop(const ServoParameters& p) {
  const char* scheme = p.scheme == ControlScheme::kDecoupled ? "decoupled" : "decentralized";
  std::string actuator = "ideal actuators";
  if (p.actuator == ActuatorType::kLag) {
    actuator = fmt::format("lag actuators of {:.4g} Hz", p.actuator_bandwidth_hz);
  } else if (p.actuator == ActuatorType::kHydraulic) {
    actuator = "hydraulic actuators";
  }
  return fmt::format("{}, {}, {:.4g} Hz, zeta {:.4g}{}, the {} fed forward", scheme, actuator,
                     p.natural_frequency_hz, p.damping, p.integral ? ", integral" : "",
                     p.feedforward == Feedforward::kMotion ? "motion" : "weight");
}

std::vector<io::Column> loop_gain_columns() {
  std::vector<io::Column> columns;
  for (const char* prefix : {"GAIN_", "PHASE_"}) {
    const bool gain = prefix[0] == 'G';
    for (const char* dof : sim::kDofNames) {
      columns.push_back({fmt::format("{}{}", prefix, dof), gain ? "dB" : "deg", gain ? 4 : 3});
    }
  }
  return columns;
}

void loop_gain_cells(const ServoGainPhase& point, std::vector<io::Cell>& cells) {
  for (int j = 0; j < 6; ++j) {
    cells.emplace_back(point.gain_db(j));
  }
  for (int j = 0; j < 6; ++j) {
    cells.emplace_back(point.phase_deg(j));
  }
}

std::string_view loop_word(double gain_db) {
  if (std::isnan(gain_db)) {
    return "-";
  }
  return gain_db >= kLoopLimitDb ? "follows" : "limits";
}

namespace {

/// The gain of `dof` at f [Hz], from the linearised response [dB].
double gain_at(const ServoCommandLinearization& lin, int dof, double f_hz) {
  return 20.0 * std::log10(std::abs(servo_frequency_response(lin, f_hz)(dof)));
}

}  // namespace

std::string describe_loop_band(const ServoCommandLinearization& lin,
                               const ServoParameters& parameters, int dof,
                               const std::vector<ServoGainPhase>& points) {
  const std::string what =
      fmt::format("{}: the closed loop ({})", sim::kDofNames[static_cast<std::size_t>(dof)],
                  describe_loop(parameters));
  if (const std::string failure = loop_failure(lin); !failure.empty() || points.empty()) {
    return fmt::format("{}: {}", what, failure.empty() ? "no frequencies" : failure);
  }
  const auto j = static_cast<Eigen::Index>(dof);
  std::size_t k = 0;
  while (k < points.size() && points[k].gain_db(j) >= kLoopLimitDb) {
    ++k;
  }
  if (k == points.size()) {
    return fmt::format("{} follows within -3 dB over the band ({:.2f} dB at {:.4g} Hz)", what,
                       points.back().gain_db(j), points.back().frequency_hz);
  }
  if (k == 0) {
    return fmt::format("{} limits from the first frequency ({:.2f} dB at {:.4g} Hz)", what,
                       points.front().gain_db(j), points.front().frequency_hz);
  }
  return fmt::format("{} follows to -3 dB up to {:.4g} Hz, limits above", what,
                     loop_band_hz(lin, dof, points));
}

double loop_band_hz(const ServoCommandLinearization& lin, int dof,
                    const std::vector<ServoGainPhase>& points) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  if (!loop_failure(lin).empty() || points.empty()) {
    return none;
  }
  const auto j = static_cast<Eigen::Index>(dof);
  std::size_t k = 0;
  while (k < points.size() && points[k].gain_db(j) >= kLoopLimitDb) {
    ++k;
  }
  if (k == 0 || k == points.size()) {
    return none;
  }
  // Bisection in log f between the points that bracket the first crossing: 60 halvings of a
  // ratio of at most 1e5 leave it to round-off.
  double lo = points[k - 1].frequency_hz;
  double hi = points[k].frequency_hz;
  for (int halving = 0; halving < 60; ++halving) {
    const double mid = std::sqrt(lo * hi);
    (gain_at(lin, dof, mid) >= kLoopLimitDb ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace tmbs::app
