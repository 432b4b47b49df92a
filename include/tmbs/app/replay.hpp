#pragma once
/// \file
/// tmbs replay and tmbs.replay apart from their front ends: the target as samples, the
/// settings of the identification and of the drive iteration, the limits of the drive and of
/// the response, the tables of the iterations, and the response model's file.

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "tmbs/app/servo_options.hpp"
#include "tmbs/app/trajectory_engine.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/replay.hpp"

namespace tmbs::app {

/// The options of `tmbs replay` as given.
struct ReplaySettings {
  ServoSettings loop;       // the loop's options, as tmbs servo takes them (no command)
  std::string target_file;  // the target: a CSV of T and the pose ("-": standard input)
  std::optional<sim::ServoCommand> target_samples;  // or its samples (the Python module)
  double tolerance = 0.02;    // RMS error per degree of freedom, a share of the target's
  double gain = 0.6;          // the share of each correction applied
  double gain_cap = 10.0;     // the largest gain of the inverse response
  int iterations = 8;         // corrections after the first drive, at most
  double band_hz = 0.0;       // the band identified and corrected; 0: from the target
  double period_s = 12.0;     // the identification's period [s]
  TrajectorySettings limits;  // stroke, force, max_speed, max_acceleration over the config's
};

/// The most rows a target may have: 1e6 (16 min at 1 kHz), whose spectra and runs take a few
/// hundred MB.
inline constexpr std::size_t kMaxReplayRows = 1'000'000;

/// The target: equally spaced samples from T = 0.
struct ReplayTarget {
  std::vector<double> time_s;
  std::vector<Vector6d> pose;
  double interval_s = 0.0;
};

/// The target of `settings` (its file or samples), or what is wrong: fewer than two rows, a T
/// that does not start at 0, does not increase, or is not equally spaced (to 0.1 % of the
/// interval), a value that is not finite, a target that never leaves neutral.
Result<ReplayTarget> replay_target(const ReplaySettings& settings);

/// What a replay runs: the loop's options, the identification's and the iteration's, checked.
struct ReplayPlan {
  sim::ServoOptions loop;
  sim::IdentificationOptions identification;
  sim::ReplayOptions replay;
};

/// The plan of `settings` for `target` on `platform`, or what is wrong with the settings.
Result<ReplayPlan> replay_plan(const Platform& platform, const std::string& config_path,
                               const ReplaySettings& settings, const ReplayTarget& target);

/// The first row of a motion outside the limits, as tmbs trajectory finds it on the same
/// samples (rates and accelerations from the poses).
struct LimitFinding {
  bool any_limit = false;      // some limit was given (else nothing was checked)
  std::string note;            // limits_note: what was and was not checked ("" when all)
  long long outside_rows = 0;  // rows outside a limit or without forces
  long long row = -1;          // the first of them (0-based), -1 when none
  double time_s = 0.0;         // its time [s]
  std::string what;            // its status: the limits violated ("L6>max_length") or why no
                               // forces
};

/// The limits of `settings` over the platform's, or what is wrong with them.
Result<ActuatorLimits> replay_limits(const ReplaySettings& settings, const Platform& platform);

/// The first violation of `limits` along the poses at `time_s`, or what keeps the motion from
/// being checked.
Result<LimitFinding> first_limit_violation(const Platform& platform, const ActuatorLimits& limits,
                                           const ReplaySettings& settings,
                                           const std::vector<double>& time_s,
                                           const std::vector<Vector6d>& poses);

/// "within the limits (checked ...)" or "first outside the limits at t = 1.234 s (row 1235):
/// L6>max_length; 12 rows outside".
std::string describe_limits(const LimitFinding& finding);

/// The outcome in words: "reproduced within 2 %: iteration 1 kept: worst RMS error 0.743 % of
/// the target (X); the target itself as the command: 37.3 % (Z)", or why not.
std::string describe_outcome(const sim::ReplayResult& result, double tolerance);

// The tables (src/app/replay_tables.cpp).

/// The iterations' columns: iteration, drive, RMS_<dof>, PEAK_<dof>, SHARE_<dof>, worst,
/// kept, status.
std::vector<io::Column> replay_columns();

/// One iteration's cells; `tolerance` decides its status words.
void replay_cells(const sim::ReplayIteration& iteration, bool kept, double tolerance,
                  std::vector<io::Cell>& cells);

/// The columns of a motion file: T [s], EUx..EUz [rad], X..Z [in] (a drive, a response).
std::vector<io::Column> motion_columns();

/// Writes a motion (T and the poses) as CSV to `path`, or what failed.
Result<void> write_motion_file(const std::string& path, const std::vector<double>& time_s,
                               const std::vector<Vector6d>& poses, bool degrees);

/// The text that names the loop a response model was identified for (its settings, the
/// platform's numbers and the sample interval): a model read back must carry the same.
std::string response_model_key(const Platform& platform, const ReplayPlan& plan);

/// Writes `response` and its key as CSV to `path`, or what failed.
Result<void> write_response_model(const std::string& path, const sim::FrequencyResponse& response,
                                  const std::string& key);

/// The response read from `path`, or what is wrong (no such file, another key, a bad row).
Result<sim::FrequencyResponse> read_response_model(const std::string& path, const std::string& key);

}  // namespace tmbs::app
