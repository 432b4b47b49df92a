#pragma once
/// \file
/// Drive-file iteration (tmbs replay): the command that makes the closed loop of tmbs servo
/// reproduce a target motion. The loop's 6 x 6 frequency response from commanded to achieved
/// pose is identified by simulating a small periodic multisine; the first drive is the target
/// through the response's regularised inverse; each iteration replays the drive through the
/// same closed-loop simulation and corrects it by the inverse response of the error.

#include <complex>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "tmbs/common/result.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::sim {

using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;

/// The closed loop's frequency response H(f) from commanded to achieved pose (row i: the
/// achieved degree of freedom, column j: the commanded one; EUx..EUz [rad], X..Z [in]), at
/// the lines of an identification.
struct FrequencyResponse {
  std::vector<double> frequency_hz;  // increasing, from the first line above 0
  std::vector<Matrix6cd> response;   // H at each frequency
  /// At each frequency, per element: |mean Y|^2 / (|mean Y|^2 + var Y) of the response over the
  /// measured periods (1: every period the same, as a linear time-invariant loop gives).
  std::vector<Matrix6d> coherence;
  double band_hz = 0.0;  // the highest frequency identified [Hz]

  /// The lowest coherence of the diagonal over the lines (1 when there are none).
  double lowest_coherence() const;

  /// H at frequency f: linear between the lines; below the first, a real part even in f and
  /// an imaginary part odd (a + c f^2 + i (b f + d f^3), through the first two lines); the
  /// last line's above the band.
  Matrix6cd at(double frequency_hz) const;
};

/// How the response is identified.
struct IdentificationOptions {
  double sample_interval_s = 0.001;       // the command's samples and the reports [s]
  double band_hz = 10.0;                  // the highest line [Hz]
  double period_s = 12.0;                 // one period of the multisine: lines 1 / period apart [s]
  int periods = 3;                        // the first settles, the others are measured (at least 3)
  Vector6d mean_pose = Vector6d::Zero();  // the pose the excitation is about
  Vector6d rms = Vector6d::Zero();        // the excitation's RMS per degree of freedom
};

/// Success if an identification is well defined (3 to 100 periods of 10 samples or more, two
/// lines or more, a band of ten samples a cycle or more, a positive RMS per degree of
/// freedom), else what is wrong.
Result<void> validate_identification(const IdentificationOptions& options);

/// The response of the loop of `loop` (its command and end time are replaced), identified by
/// six runs from rest at neutral: run j excites degree of freedom j alone by a multisine of
/// every line k / period up to band_hz, with Schroeder's phases and equal amplitudes (a crest
/// factor near sqrt 2, so the loop stays near its linear regime), about the mean pose, faded
/// in over the first period; H(:, j) at each line is the spectrum of the achieved pose over
/// that of the command, averaged over the measured periods (whole periods: no leakage). The
/// status of a run that failed in `status` (not kOk: no response).
FrequencyResponse identify_response(const Platform& platform, const ServoOptions& loop,
                                    const IdentificationOptions& options, Status& status);

/// The outcome of a replay.
enum class ReplayOutcome {
  kReproduced,  ///< every degree of freedom within the tolerance
  kStalled,     ///< the error stopped improving before the tolerance
  kIterations,  ///< the iterations ran out before the tolerance
  kLeftModel,   ///< a run left the model (its status and time in the iteration)
};

/// What a replay does.
struct ReplayOptions {
  double gain = 0.6;        // the share of each correction applied (0 < gain <= 1)
  double gain_cap = 10.0;   // the largest gain of the inverse response (scaled, see below)
  double tolerance = 0.02;  // RMS error per degree of freedom as a share of the target's
  int iterations = 8;       // corrections at most after the first drive
  double band_hz = 0.0;     // the highest frequency corrected [Hz] (the identified band)
};

/// One iteration: index 0 is the target itself as the command (what the loop does without a
/// replay; when it meets the tolerance, the replay ends there), 1 the first drive (the
/// inverse response of the target), then the corrections, each of the latest drive by the
/// inverse response of its error.
struct ReplayIteration {
  int index = 0;
  Vector6d rms_error = Vector6d::Zero();   // RMS of target - response [rad or in]
  Vector6d peak_error = Vector6d::Zero();  // largest |target - response| [rad or in]
  Vector6d share = Vector6d::Zero();       // rms_error / the target's scale (error_scale)
  double worst_share = 0.0;                // the largest share
  Status status = Status::kOk;             // the run's (kOk: it reached the target's end)
  double stop_time_s = 0.0;                // where a failed run stopped [s]
};

/// A replay's result.
struct ReplayResult {
  std::vector<ReplayIteration> iterations;
  int best = -1;  // the iteration whose drive is kept (the lowest worst share; 0: the target
                  // itself), -1: none reached the end
  std::vector<Vector6d> drive;              // the kept drive at the target's instants
  std::vector<Vector6d> response;           // its response at the same instants
  Vector6d error_scale = Vector6d::Zero();  // the denominators of the shares [rad or in]
  ReplayOutcome outcome = ReplayOutcome::kIterations;
};

/// The scale each degree of freedom's error is measured against: the target's RMS about
/// neutral, or, where that is below it, 10 % of the largest RMS of all six (angles counted as
/// arcs at `radius_in`, the platform's joint radius), so a degree of freedom the target keeps
/// still is held to the motion of the others. All zero when the target never leaves neutral.
Vector6d replay_error_scale(const std::vector<Vector6d>& target, double radius_in);

/// The band a target needs [Hz]: twice the frequency below which all but (tolerance /
/// 10)^2 of its motion's power lies (angles as arcs at the joint radius; the power above it
/// leaves an RMS error of a tenth of the tolerance; the loop's second-order terms answer at
/// sums of its frequencies), at least two lines of the identification period, at most a
/// tenth of the sample rate 1 / dt_s.
double target_band_hz(const std::vector<Vector6d>& target, double dt_s, double radius_in,
                      double period_s, double tolerance);

/// Called after each iteration; a false return stops the replay (outcome kIterations).
using ReplayProgress = std::function<bool(const ReplayIteration&)>;

/// The drive that makes `loop` reproduce `target` (the poses at `time_s`, equally spaced from
/// 0; the loop's command and end time are replaced), by `response`; the inverse response is
/// regularised in units where an angle counts as its arc at the joint radius: each singular
/// value s of the scaled H is inverted as s / (s^2 + 1 / (4 gain_cap^2)), at most gain_cap.
/// Above band_hz the drive keeps the target's spectrum and nothing is corrected.
ReplayResult replay(const Platform& platform, const ServoOptions& loop,
                    const std::vector<double>& time_s, const std::vector<Vector6d>& target,
                    const FrequencyResponse& response, const ReplayOptions& options,
                    const ReplayProgress& progress = {});

/// The poses a run of `loop` with the command `poses` at `time_s` reaches at the same
/// instants (reports every time_s[1] - time_s[0]), and the run's result; fewer poses when it
/// left the model.
SimulationResult replay_run(const Platform& platform, const ServoOptions& loop,
                            const std::vector<double>& time_s, const std::vector<Vector6d>& poses,
                            std::vector<Vector6d>& achieved);

}  // namespace tmbs::sim
