// Drive-file iteration (tmbs replay): the first drive through the regularised inverse of the
// identified response, then corrections of the error through it until the response meets the
// target.

#include "tmbs/sim/replay.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/SVD>
#include <unsupported/Eigen/FFT>

#include "replay_spectrum.hpp"

namespace tmbs::sim {
namespace {

using Complex = std::complex<double>;
using Vector6cd = Eigen::Matrix<Complex, 6, 1>;

/// The scaling that makes an angle its arc at the joint radius: diag(r, r, r, 1, 1, 1).
Vector6d arc_scale(double radius_in) {
  Vector6d scale;
  scale << radius_in, radius_in, radius_in, 1.0, 1.0, 1.0;
  return scale;
}

/// The regularised inverse of H in arc units: s / (s^2 + 1 / (4 cap^2)) for each singular
/// value s (largest cap, at s = 1 / (2 cap)), back in the units of the pose.
Matrix6cd regularised_inverse(const Matrix6cd& H, const Vector6d& arc, double cap) {
  const Matrix6cd scaled = arc.asDiagonal() * H * arc.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Matrix6cd> svd(scaled, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double mu = 1.0 / (4.0 * cap * cap);
  Vector6d inverted;
  for (int i = 0; i < 6; ++i) {
    const double s = svd.singularValues()(i);
    inverted(i) = s / (s * s + mu);
  }
  const Matrix6cd inverse_scaled =
      svd.matrixV() * inverted.cast<Complex>().asDiagonal() * svd.matrixU().adjoint();
  return arc.cwiseInverse().asDiagonal() * inverse_scaled * arc.asDiagonal();
}

/// Six sampled signals through a 6 x 6 filter G(f): G = the inverse response up to the band;
/// above it the identity (`pass_outside`) or nothing. The record is extended to a fast FFT
/// length with a smooth return to its start, so its periodic extension has no jump.
class DriveFilter {
 public:
  DriveFilter(const FrequencyResponse& response, std::size_t samples, double dt_s, double band_hz,
              const Vector6d& arc, double cap)
      : samples_(samples) {
    const std::size_t taper =
        std::max<std::size_t>(static_cast<std::size_t>(std::ceil(1.0 / dt_s)), samples / 10);
    length_ = detail::fast_fft_length(samples + taper);
    const std::size_t half = length_ / 2;
    inverse_.resize(half + 1);
    in_band_.resize(half + 1);
    for (std::size_t m = 0; m <= half; ++m) {
      const double f_hz = static_cast<double>(m) / (static_cast<double>(length_) * dt_s);
      in_band_[m] = f_hz <= band_hz;
      if (in_band_[m]) {
        inverse_[m] = regularised_inverse(response.at(f_hz), arc, cap);
      }
    }
  }

  /// The filtered signals, `samples` of them.
  std::vector<Vector6d> apply(const std::vector<Vector6d>& x, bool pass_outside) {
    std::vector<std::vector<Complex>> spectra(6);
    std::vector<Complex> values(length_);
    for (int j = 0; j < 6; ++j) {
      std::vector<double> column(samples_);
      for (std::size_t s = 0; s < samples_; ++s) {
        column[s] = x[s](j);
      }
      const std::vector<double> extended = detail::periodic_extension(column, length_);
      for (std::size_t s = 0; s < length_; ++s) {
        values[s] = Complex(extended[s], 0.0);
      }
      fft_.fwd(spectra[static_cast<std::size_t>(j)], values);
    }
    // In place, a bin at a time (all six read before any is written): one set of spectra.
    const std::size_t half = length_ / 2;
    for (std::size_t m = 0; m <= half; ++m) {
      Vector6cd X;
      for (int j = 0; j < 6; ++j) {
        X(j) = spectra[static_cast<std::size_t>(j)][m];
      }
      const Vector6cd Y = in_band_[m]    ? Vector6cd(inverse_[m] * X)
                          : pass_outside ? X
                                         : Vector6cd::Zero();
      for (int j = 0; j < 6; ++j) {
        auto& out = spectra[static_cast<std::size_t>(j)];
        out[m] = Y(j);
        if (m != 0 && m != length_ - m) {
          out[length_ - m] = std::conj(Y(j));
        }
      }
    }
    std::vector<Vector6d> y(samples_, Vector6d::Zero());
    std::vector<Complex> back;
    for (int j = 0; j < 6; ++j) {
      fft_.inv(back, spectra[static_cast<std::size_t>(j)]);
      for (std::size_t s = 0; s < samples_; ++s) {
        y[s](j) = back[s].real();
      }
    }
    return y;
  }

 private:
  std::size_t samples_;
  std::size_t length_ = 0;
  std::vector<Matrix6cd> inverse_;
  std::vector<bool> in_band_;
  Eigen::FFT<double> fft_;
};

/// The iteration's errors of `achieved` against `target` (a complete run), measured against
/// `scale`.
void measure_error(const std::vector<Vector6d>& target, const std::vector<Vector6d>& achieved,
                   const Vector6d& scale, ReplayIteration& iteration) {
  Vector6d sum_squares = Vector6d::Zero();
  Vector6d peak = Vector6d::Zero();
  for (std::size_t s = 0; s < target.size(); ++s) {
    const Vector6d error = target[s] - achieved[s];
    sum_squares += error.cwiseAbs2();
    peak = peak.cwiseMax(error.cwiseAbs());
  }
  iteration.rms_error = (sum_squares / static_cast<double>(target.size())).cwiseSqrt();
  iteration.peak_error = peak;
  for (int j = 0; j < 6; ++j) {
    iteration.share(j) = scale(j) > 0.0 ? iteration.rms_error(j) / scale(j) : 0.0;
  }
  iteration.worst_share = iteration.share.maxCoeff();
}

}  // namespace

Vector6d replay_error_scale(const std::vector<Vector6d>& target, double radius_in) {
  Vector6d sum_squares = Vector6d::Zero();
  for (const Vector6d& pose : target) {
    sum_squares += pose.cwiseAbs2();
  }
  const Vector6d arc = arc_scale(radius_in);
  const Vector6d rms_arc = (sum_squares / std::max<double>(1.0, static_cast<double>(target.size())))
                               .cwiseSqrt()
                               .cwiseProduct(arc);
  const double floor_arc = 0.1 * rms_arc.maxCoeff();
  return rms_arc.cwiseMax(floor_arc).cwiseQuotient(arc);
}

double target_band_hz(const std::vector<Vector6d>& target, double dt_s, double radius_in,
                      double period_s, double tolerance) {
  // The power left above the band leaves an RMS error of sqrt(its share) uncorrected: a
  // tenth of the tolerance. Twice that frequency: the loop's second-order terms (a rotation
  // times a translation) answer at sums of the target's frequencies.
  const double unexplained = std::pow(0.1 * tolerance, 2);
  const std::size_t n = target.size();
  const double lowest = 2.0 / period_s;
  const double highest = 0.1 / dt_s;
  if (n < 2) {
    return std::min(lowest, highest);
  }
  // A Hann window keeps a record that does not return to its start from spreading power, and
  // lets it be padded with zeros to a length the FFT takes fast (a prime length is quadratic).
  const std::size_t length = detail::fast_fft_length(n);
  std::vector<double> power(length / 2 + 1, 0.0);
  Eigen::FFT<double> fft;
  std::vector<Complex> values(length);
  std::vector<Complex> spectrum;
  for (int j = 0; j < 6; ++j) {
    const double arc = j < 3 ? radius_in : 1.0;
    double mean = 0.0;
    for (const Vector6d& pose : target) {
      mean += pose(j);
    }
    mean /= static_cast<double>(n);
    std::fill(values.begin(), values.end(), Complex(0.0, 0.0));
    for (std::size_t s = 0; s < n; ++s) {
      const double window = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(s) /
                                                 static_cast<double>(n));
      values[s] = {arc * (target[s](j) - mean) * window, 0.0};
    }
    fft.fwd(spectrum, values);
    for (std::size_t m = 1; m < power.size(); ++m) {
      power[m] += std::norm(spectrum[m]);
    }
  }
  double total = 0.0;
  for (const double p : power) {
    total += p;
  }
  if (!(total > 0.0)) {
    return std::min(lowest, highest);
  }
  double below = 0.0;
  std::size_t m = 1;
  for (; m < power.size(); ++m) {
    below += power[m];
    if (below >= (1.0 - unexplained) * total) {
      break;
    }
  }
  const double f_hz = static_cast<double>(m) / (static_cast<double>(length) * dt_s);
  return std::clamp(2.0 * f_hz, std::min(lowest, highest), highest);
}

ReplayResult replay(const Platform& platform, const ServoOptions& loop,
                    const std::vector<double>& time_s, const std::vector<Vector6d>& target,
                    const FrequencyResponse& response, const ReplayOptions& options,
                    const ReplayProgress& progress) {
  ReplayResult result;
  if (time_s.size() < 2 || time_s.size() != target.size() || response.frequency_hz.empty()) {
    result.outcome = ReplayOutcome::kLeftModel;
    return result;
  }
  const double radius_in = platform.geometry.p_PoPi_P.colwise().norm().maxCoeff();
  const Vector6d arc = arc_scale(radius_in);
  result.error_scale = replay_error_scale(target, radius_in);
  const double dt_s = (time_s.back() - time_s.front()) / static_cast<double>(time_s.size() - 1);
  const double band_hz =
      options.band_hz > 0.0 ? std::min(options.band_hz, response.band_hz) : response.band_hz;
  DriveFilter filter(response, target.size(), dt_s, band_hz, arc, options.gain_cap);

  std::vector<Vector6d> drive = target;
  std::vector<Vector6d> achieved;
  // The drive and the response the next correction starts from: the latest, or the best
  // when the latest was no better (then with half the gain: the inverse response is off
  // there by more than the correction can bear).
  std::vector<Vector6d> base_drive;
  std::vector<Vector6d> base_achieved;
  double gain = options.gain;
  double best_share = std::numeric_limits<double>::infinity();
  int stalls = 0;
  result.outcome = ReplayOutcome::kIterations;
  for (int index = 0; index <= options.iterations + 1; ++index) {
    if (index == 1) {
      drive = filter.apply(target, true);
    } else if (index > 1) {
      std::vector<Vector6d> error(target.size());
      for (std::size_t s = 0; s < target.size(); ++s) {
        error[s] = target[s] - base_achieved[s];
      }
      const std::vector<Vector6d> correction = filter.apply(error, false);
      drive = base_drive;
      for (std::size_t s = 0; s < target.size(); ++s) {
        drive[s] += gain * correction[s];
      }
    }
    ReplayIteration iteration;
    iteration.index = index;
    const SimulationResult run = replay_run(platform, loop, time_s, drive, achieved);
    iteration.status = run.status;
    iteration.stop_time_s = run.stop_time_s;
    const bool complete = run.status == Status::kOk && achieved.size() == target.size();
    if (complete) {
      measure_error(target, achieved, result.error_scale, iteration);
    } else if (iteration.status == Status::kOk) {
      iteration.status = Status::kNotConverged;
    }
    result.iterations.push_back(iteration);
    const bool stop = progress && !progress(iteration);
    if (!complete) {
      if (index > 0) {
        if (result.best < 0) {  // nothing better to keep: the drive that failed
          result.drive = drive;
          result.response = achieved;
        }
        result.outcome = ReplayOutcome::kLeftModel;
        return result;
      }
      continue;  // the target itself as the command failed: the drives may not
    }
    if (iteration.worst_share < best_share) {
      stalls = index < 2 || iteration.worst_share < 0.99 * best_share ? 0 : stalls + 1;
      best_share = iteration.worst_share;
      result.best = index;
      result.drive = drive;
      result.response = achieved;
      base_drive = drive;
      base_achieved = achieved;
    } else if (index == 1) {  // the first drive is corrected even when the target was better
      base_drive = drive;
      base_achieved = achieved;
    } else if (index > 1) {
      ++stalls;
      gain *= 0.5;
      if (result.best > 0) {
        base_drive = result.drive;
        base_achieved = result.response;
      }
    }
    if (iteration.worst_share <= options.tolerance) {
      result.outcome = ReplayOutcome::kReproduced;
      return result;
    }
    if (stalls >= 2) {
      result.outcome = ReplayOutcome::kStalled;
      return result;
    }
    if (stop) {
      return result;
    }
  }
  return result;
}

}  // namespace tmbs::sim
