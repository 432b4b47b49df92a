// The performance envelope of sinusoidal motion in one degree of freedom: its frequencies, its
// laws and crossovers, its table and its words.

#include "tmbs/app/hydraulic_envelope.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "tmbs/app/hydraulic_loop.hpp"
#include "tmbs/app/hydraulic_tables.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::app {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kMaxPoints = 10000;

const char* unit_of(int dof) { return dof < 3 ? "rad" : "in"; }

}  // namespace

std::string_view limit_word(SineLimit limit) {
  switch (limit) {
    case SineLimit::kStroke:
      return "stroke";
    case SineLimit::kValveFlow:
      return "valve flow";
    case SineLimit::kForce:
      return "force";
  }
  return "unknown";
}

Result<void> check_envelope(const EnvelopeSettings& settings) {
  const Spelling& spelling = settings.spelling;
  const std::string_view from = spelling.name(Setting::kFromHz);
  const std::string_view to = spelling.name(Setting::kToHz);
  const std::string_view points = spelling.name(Setting::kPoints);
  if (!(settings.from_hz > 0.0) || !std::isfinite(settings.from_hz)) {
    return Error{
        fmt::format("{} must be a positive frequency [Hz] (got {})", from, settings.from_hz)};
  }
  if (!(settings.to_hz >= settings.from_hz) || !std::isfinite(settings.to_hz)) {
    return Error{fmt::format("{} must be a frequency [Hz] at or above {} (got {})", to,
                             spelling.given(Setting::kFromHz, fmt::format("{}", settings.from_hz)),
                             settings.to_hz)};
  }
  if (settings.points < 1 || settings.points > kMaxPoints) {
    return Error{fmt::format("{} must be 1 to {} (got {})", points, kMaxPoints, settings.points)};
  }
  if (settings.points == 1 && settings.to_hz != settings.from_hz) {
    return Error{fmt::format("{} needs {} equal to {}: one frequency",
                             spelling.given(Setting::kPoints, "1"), to, from)};
  }
  return {};
}

std::vector<double> envelope_frequencies(const EnvelopeSettings& settings) {
  std::vector<double> frequencies_hz(static_cast<std::size_t>(settings.points));
  const double ratio = std::log(settings.to_hz / settings.from_hz);
  for (int k = 0; k < settings.points; ++k) {
    const double share = settings.points == 1 ? 0.0 : double(k) / (settings.points - 1);
    frequencies_hz[static_cast<std::size_t>(k)] = settings.from_hz * std::exp(ratio * share);
  }
  frequencies_hz.front() = settings.from_hz;
  frequencies_hz.back() = settings.to_hz;
  return frequencies_hz;
}

EnvelopeLaws envelope_laws(const Platform& platform, const HydraulicParameters& hydraulic,
                           const Pose& pose, int dof) {
  // At 1 Hz (omega = 2 pi): the flow's amplitude is its velocity over 2 pi, the force's its
  // acceleration over (2 pi)^2.
  const SineEnvelope at_one_hz =
      sine_envelope(platform.geometry, platform.mass, hydraulic, pose, 1.0);
  EnvelopeLaws laws;
  laws.status = at_one_hz.status;
  const auto j = static_cast<Eigen::Index>(dof);
  laws.stroke_amplitude = at_one_hz.stroke_amplitude(j);
  laws.velocity_limit = at_one_hz.flow_amplitude(j) * kTwoPi;
  laws.acceleration_limit = at_one_hz.force_amplitude(j) * kTwoPi * kTwoPi;
  laws.stroke_to_flow_hz = laws.velocity_limit / laws.stroke_amplitude / kTwoPi;
  laws.flow_to_force_hz = laws.acceleration_limit / laws.velocity_limit / kTwoPi;
  if (!(laws.stroke_to_flow_hz < laws.flow_to_force_hz)) {
    // The flow never limits: the stroke gives way to the force directly.
    const double crossover_hz = std::sqrt(laws.acceleration_limit / laws.stroke_amplitude) / kTwoPi;
    laws.stroke_to_flow_hz = crossover_hz;
    laws.flow_to_force_hz = crossover_hz;
  }
  return laws;
}

std::vector<io::Column> envelope_columns(int dof, bool degrees) {
  const std::string unit = unit_of(dof);
  const int decimals = dof < 3 ? 6 : 4;
  std::vector<io::Column> columns = {
      {"frequency", "Hz", 4},
      {"amplitude", unit, decimals},
      {"velocity", unit + "/s", decimals},
      {"acceleration", unit + "/s^2", decimals},
      {"stroke", unit, decimals},
      {"flow", unit, decimals},
      {"force", unit, decimals},
      {"limit", "", 0},
      {"gain", "dB", 4},
      {"phase", "deg", 3},
      {"loop", "", 0},
      {"status", "", 0},
  };
  if (degrees) {
    io::show_in_degrees(columns);
  }
  return columns;
}

void envelope_cells(const SineEnvelope& envelope, const ServoGainPhase& loop,
                    const std::string& loop_failure, int dof, double frequency_hz,
                    std::string& status, std::vector<io::Cell>& cells) {
  const auto j = static_cast<Eigen::Index>(dof);
  const double omega = kTwoPi * frequency_hz;
  const double amplitude = envelope.amplitude(j);
  const bool ok = envelope.status == Status::kOk;
  cells.assign({frequency_hz, amplitude, amplitude * omega, amplitude * omega * omega,
                envelope.stroke_amplitude(j), envelope.flow_amplitude(j),
                envelope.force_amplitude(j)});
  cells.emplace_back(ok ? limit_word(envelope.limit[static_cast<std::size_t>(dof)])
                        : std::string_view("-"));
  cells.emplace_back(loop.gain_db(j));
  cells.emplace_back(loop.phase_deg(j));
  cells.emplace_back(loop_word(loop.gain_db(j)));
  status = !ok ? sine_limits_failure(envelope) : loop_failure.empty() ? "ok" : loop_failure;
  cells.emplace_back(std::string_view(status));
}

std::string describe_regimes(const EnvelopeLaws& laws, int dof, bool degrees) {
  const double scale = dof < 3 ? io::angle_output_scale(degrees) : 1.0;
  const std::string unit = dof < 3 && degrees ? "deg" : unit_of(dof);
  const char* name = sim::kDofNames[static_cast<std::size_t>(dof)];
  if (laws.status != Status::kOk || !std::isfinite(laws.stroke_to_flow_hz) ||
      !std::isfinite(laws.flow_to_force_hz)) {
    return fmt::format("{}: no envelope at the pose", name);
  }
  const std::string stroke =
      fmt::format("{}: stroke below {:.4g} Hz ({:.4g} {})", name, laws.stroke_to_flow_hz,
                  laws.stroke_amplitude * scale, unit);
  const std::string force =
      fmt::format("force above ({:.4g} {}/s^2)", laws.acceleration_limit * scale, unit);
  if (laws.stroke_to_flow_hz == laws.flow_to_force_hz) {
    return fmt::format("{}, {}; the valve flow ({:.4g} {}/s) does not limit", stroke, force,
                       laws.velocity_limit * scale, unit);
  }
  return fmt::format("{}, valve flow to {:.4g} Hz ({:.4g} {}/s), {}", stroke, laws.flow_to_force_hz,
                     laws.velocity_limit * scale, unit, force);
}

}  // namespace tmbs::app
