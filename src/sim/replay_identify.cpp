// The closed loop's frequency response identified by multisines (tmbs replay), and
// one run of the loop along sampled commands.

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <unsupported/Eigen/FFT>

#include "replay_spectrum.hpp"
#include "tmbs/sim/replay.hpp"

namespace tmbs::sim {
namespace {

using Complex = std::complex<double>;

/// The excitation of degree of freedom `dof` over the whole run: every line k = 1..lines with
/// Schroeder's phases (a crest factor near sqrt 2, so the loop stays near its linear regime)
/// and equal amplitudes, about the mean pose; both faded in over the first period by a raised
/// cosine.
std::vector<Vector6d> multisine(const IdentificationOptions& options, std::size_t period_samples,
                                int lines, int dof) {
  const std::size_t count = period_samples * static_cast<std::size_t>(options.periods) + 1;
  std::vector<Vector6d> poses(count, Vector6d::Zero());
  const double n = static_cast<double>(period_samples);
  const double amplitude = options.rms(dof) * std::sqrt(2.0 / lines);
  for (int k = 1; k <= lines; ++k) {
    const double phase = -std::numbers::pi * k * (k - 1) / lines;
    for (std::size_t s = 0; s < count; ++s) {
      // k s / n taken modulo 1 first keeps the argument small over long runs.
      const double cycles = std::fmod(static_cast<double>(k) * static_cast<double>(s), n) / n;
      poses[s](dof) += amplitude * std::cos(2.0 * std::numbers::pi * cycles + phase);
    }
  }
  for (std::size_t s = 0; s < count; ++s) {
    const double fade = s >= period_samples
                            ? 1.0
                            : 0.5 - 0.5 * std::cos(std::numbers::pi * static_cast<double>(s) / n);
    poses[s] = fade * (options.mean_pose + poses[s]);
  }
  return poses;
}

/// The spectrum of degree of freedom `dof` of `poses` over samples [first, first + n).
std::vector<Complex> spectrum(Eigen::FFT<double>& fft, const std::vector<Vector6d>& poses,
                              std::size_t first, std::size_t n, int dof) {
  std::vector<Complex> values(n);
  for (std::size_t s = 0; s < n; ++s) {
    values[s] = Complex(poses[first + s](dof), 0.0);
  }
  std::vector<Complex> transformed;
  fft.fwd(transformed, values);
  return transformed;
}

/// Column j of H and its coherence at every line, from the measured periods of a run that
/// excited j alone.
void measure_column(Eigen::FFT<double>& fft, const std::vector<Vector6d>& command,
                    const std::vector<Vector6d>& achieved, std::size_t period_samples, int periods,
                    int lines, int j, FrequencyResponse& response) {
  const std::vector<Complex> input = spectrum(fft, command, period_samples, period_samples, j);
  const double measured = periods - 1;
  for (int i = 0; i < 6; ++i) {
    std::vector<std::vector<Complex>> outputs;
    for (int p = 1; p < periods; ++p) {
      outputs.push_back(
          spectrum(fft, achieved, period_samples * static_cast<std::size_t>(p), period_samples, i));
    }
    for (int k = 1; k <= lines; ++k) {
      const auto line = static_cast<std::size_t>(k);
      Complex mean{0.0, 0.0};
      for (const auto& output : outputs) {
        mean += output[line];
      }
      mean /= measured;
      double variance = 0.0;
      for (const auto& output : outputs) {
        variance += std::norm(output[line] - mean);
      }
      variance /= measured - 1.0;
      response.response[line - 1](i, j) = mean / input[line];
      const double power = std::norm(mean);
      response.coherence[line - 1](i, j) =
          power + variance > 0.0 ? power / (power + variance) : 1.0;
    }
  }
}

}  // namespace

Matrix6cd FrequencyResponse::at(double f_hz) const {
  if (frequency_hz.empty()) {
    return Matrix6cd::Identity();
  }
  if (f_hz < frequency_hz.front() && frequency_hz.size() >= 2) {
    // Below the first line, the response of a real loop near 0: its real part even in f,
    // a + c f^2, its imaginary part odd, b f + d f^3, each fitted to the first two lines.
    const double f1 = frequency_hz[0];
    const double f2 = frequency_hz[1];
    const Matrix6cd& H1 = response[0];
    const Matrix6cd& H2 = response[1];
    const Eigen::Matrix<double, 6, 6> c = (H2.real() - H1.real()) / (f2 * f2 - f1 * f1);
    const Eigen::Matrix<double, 6, 6> a = H1.real() - c * (f1 * f1);
    // Im H / f = b + d f^2 through the two lines.
    const Eigen::Matrix<double, 6, 6> d = (H2.imag() / f2 - H1.imag() / f1) / (f2 * f2 - f1 * f1);
    const Eigen::Matrix<double, 6, 6> b = H1.imag() / f1 - d * (f1 * f1);
    Matrix6cd H;
    H.real() = a + c * (f_hz * f_hz);
    H.imag() = f_hz * (b + d * (f_hz * f_hz));
    return H;
  }
  if (f_hz <= frequency_hz.front()) {
    return response.front();
  }
  if (f_hz >= frequency_hz.back()) {
    return response.back();
  }
  const auto upper = std::upper_bound(frequency_hz.begin(), frequency_hz.end(), f_hz);
  const auto hi = static_cast<std::size_t>(upper - frequency_hz.begin());
  const std::size_t lo = hi - 1;
  const double w = (f_hz - frequency_hz[lo]) / (frequency_hz[hi] - frequency_hz[lo]);
  return (1.0 - w) * response[lo] + w * response[hi];
}

double FrequencyResponse::lowest_coherence() const {
  double lowest = 1.0;
  for (const Matrix6d& c : coherence) {
    lowest = std::min(lowest, c.diagonal().minCoeff());
  }
  return lowest;
}

Result<void> validate_identification(const IdentificationOptions& options) {
  const double dt = options.sample_interval_s;
  if (!(std::isfinite(dt) && dt > 0.0)) {
    return Error{fmt::format("the sample interval must be a positive number [s] (got {})", dt)};
  }
  if (!(std::isfinite(options.period_s) && options.period_s >= 10.0 * dt)) {
    return Error{fmt::format("the identification period must be at least 10 samples (got {} s)",
                             options.period_s)};
  }
  if (options.periods < 3 || options.periods > 100) {
    return Error{
        fmt::format("the identification needs 3 to 100 periods (got {})", options.periods)};
  }
  if (!(std::isfinite(options.band_hz) && options.band_hz * options.period_s >= 2.0)) {
    return Error{fmt::format(
        "the band ({} Hz) times the identification period ({} s) must give at least two lines",
        options.band_hz, options.period_s)};
  }
  if (options.periods * options.period_s / dt > 1e7) {
    return Error{fmt::format(
        "the identification's runs would take {} samples each; at most 1e7 (a longer sample "
        "interval or a shorter period)",
        options.periods * options.period_s / dt)};
  }
  if (options.band_hz > 0.1 / dt) {
    return Error{fmt::format(
        "the band ({} Hz) must be at most a tenth of the sample rate ({} Hz): ten samples a cycle",
        options.band_hz, 1.0 / dt)};
  }
  if (!(options.rms.allFinite() && (options.rms.array() > 0.0).all()) ||
      !options.mean_pose.allFinite()) {
    return Error{"the excitation needs a positive finite RMS in every degree of freedom"};
  }
  return {};
}

FrequencyResponse identify_response(const Platform& platform, const ServoOptions& loop,
                                    const IdentificationOptions& options, Status& status) {
  FrequencyResponse response;
  if (!validate_identification(options)) {
    status = Status::kInvalidArgument;
    return response;
  }
  const double dt = options.sample_interval_s;
  const std::size_t period_samples =
      detail::fast_fft_length(static_cast<std::size_t>(std::lround(options.period_s / dt)));
  const double period_s = static_cast<double>(period_samples) * dt;
  const int lines = static_cast<int>(std::floor(options.band_hz * period_s * (1.0 + 1e-12)));
  const auto line_count = static_cast<std::size_t>(lines);
  response.frequency_hz.resize(line_count);
  response.response.assign(line_count, Matrix6cd::Zero());
  response.coherence.assign(line_count, Matrix6d::Zero());
  for (std::size_t k = 0; k < line_count; ++k) {
    response.frequency_hz[k] = static_cast<double>(k + 1) / period_s;
  }
  std::vector<double> time_s(period_samples * static_cast<std::size_t>(options.periods) + 1);
  for (std::size_t s = 0; s < time_s.size(); ++s) {
    time_s[s] = static_cast<double>(s) * dt;
  }
  Eigen::FFT<double> fft;
  std::vector<Vector6d> achieved;
  for (int j = 0; j < 6; ++j) {
    const std::vector<Vector6d> command = multisine(options, period_samples, lines, j);
    const SimulationResult run = replay_run(platform, loop, time_s, command, achieved);
    status = run.status;
    if (run.status != Status::kOk || achieved.size() != command.size()) {
      if (status == Status::kOk) {
        status = Status::kNotConverged;
      }
      return FrequencyResponse{};
    }
    measure_column(fft, command, achieved, period_samples, options.periods, lines, j, response);
  }
  response.band_hz = response.frequency_hz.back();
  return response;
}

SimulationResult replay_run(const Platform& platform, const ServoOptions& loop,
                            const std::vector<double>& time_s, const std::vector<Vector6d>& poses,
                            std::vector<Vector6d>& achieved) {
  achieved.clear();
  ServoOptions options = loop;
  options.command = ServoCommand{};
  options.command.kind = ServoCommand::Kind::kTrajectory;
  options.command.time_s = time_s;
  options.command.pose = poses;
  options.full_report = false;
  if (time_s.size() < 2) {
    SimulationResult result;
    result.status = Status::kInvalidArgument;
    result.last_valid_state = PlatformState::at_rest(Pose::neutral());
    return result;
  }
  options.end_time_s = time_s.back();
  options.communication_interval_s =
      (time_s.back() - time_s.front()) / static_cast<double>(time_s.size() - 1);
  achieved.reserve(time_s.size());
  return run_servo(platform, options, [&achieved](const ServoSample& sample) {
    achieved.push_back(sample.state.pose.to_vector());
  });
}

}  // namespace tmbs::sim
