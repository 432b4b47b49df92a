// tmbs replay's target, its plan (the loop, the identification and the iteration) and the
// limits of a motion.

#include "tmbs/app/replay.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/sim/simulate.hpp"

namespace tmbs::app {
namespace {

/// The platform's joint radius: angles count as arcs at it [in].
double joint_radius(const Platform& platform) {
  return platform.geometry.p_PoPi_P.colwise().norm().maxCoeff();
}

/// What is wrong with the target's samples, or nothing.
Result<void> check_target_samples(const sim::ServoCommand& samples, const Spelling& spelling) {
  const std::string_view name = spelling.name(Setting::kTarget);
  const std::size_t n = samples.time_s.size();
  if (n < 2 || samples.pose.size() != n) {
    return Error{fmt::format("{}: a target needs at least two rows (got {})", name, n)};
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(samples.time_s[k]) || !samples.pose[k].allFinite()) {
      return Error{fmt::format("{}: row {}: T and the pose must be finite numbers", name, k + 1)};
    }
    if (k > 0 && !(samples.time_s[k] > samples.time_s[k - 1])) {
      return Error{fmt::format("{}: row {}: T must increase (T = {} after {})", name, k + 1,
                               samples.time_s[k], samples.time_s[k - 1])};
    }
  }
  const double dt = (samples.time_s.back() - samples.time_s.front()) / static_cast<double>(n - 1);
  if (std::abs(samples.time_s.front()) > 1e-3 * dt) {
    return Error{fmt::format(
        "{}: T must start at 0, where the loop starts at rest at neutral (got T = {} s in row 1)",
        name, samples.time_s.front())};
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double expected = static_cast<double>(k) * dt;
    if (std::abs(samples.time_s[k] - expected) > 1e-3 * dt) {
      return Error{fmt::format(
          "{}: row {}: T = {} s is not on the target's equal spacing ({} s, so T = {} s): the "
          "drive is corrected on equally spaced samples",
          name, k + 1, samples.time_s[k], dt, expected)};
    }
  }
  if (n > kMaxReplayRows) {
    return Error{fmt::format(
        "{}: {} rows; at most {} (the drive's spectra and the runs' poses are held in memory: "
        "a longer sample interval or a shorter target)",
        name, n, kMaxReplayRows)};
  }
  return success();
}

}  // namespace

Result<ReplayTarget> replay_target(const ReplaySettings& settings) {
  const Spelling& spelling = settings.loop.spelling;
  sim::ServoCommand samples;
  if (settings.target_samples) {
    samples = *settings.target_samples;
  } else if (settings.target_file.empty()) {
    return Error{fmt::format("no target: give {}", spelling.usage(Setting::kTarget))};
  } else if (auto read = read_pose_file(settings.target_file, settings.loop.degrees, spelling,
                                        Setting::kTarget, samples);
             !read) {
    return read.error();
  }
  if (auto checked = check_target_samples(samples, spelling); !checked) {
    return checked.error();
  }
  ReplayTarget target;
  target.time_s = std::move(samples.time_s);
  target.pose = std::move(samples.pose);
  target.interval_s = target.time_s.back() / static_cast<double>(target.time_s.size() - 1);
  if (std::all_of(target.pose.begin(), target.pose.end(),
                  [](const Vector6d& pose) { return pose.isZero(0.0); })) {
    return Error{fmt::format("{}: the target never leaves neutral: nothing to replay",
                             spelling.name(Setting::kTarget))};
  }
  return target;
}

Result<ReplayPlan> replay_plan(const Platform& platform, const std::string& config_path,
                               const ReplaySettings& settings, const ReplayTarget& target) {
  ReplayPlan plan;
  ServoSettings loop_settings = settings.loop;
  loop_settings.command_file.clear();
  loop_settings.command_samples.reset();
  loop_settings.step.reset();
  loop_settings.sine.reset();
  loop_settings.sweep.reset();
  if (auto valid = servo_options(platform, config_path, loop_settings, plan.loop); !valid) {
    return valid.error();
  }
  const auto check = [](double value, bool ok, std::string_view what) -> Result<void> {
    if (!std::isfinite(value) || !ok) {
      return Error{fmt::format("{} (got {})", what, value)};
    }
    return success();
  };
  for (const Result<void>& checked :
       {check(settings.tolerance, settings.tolerance > 0.0,
              "the tolerance must be a positive share of the target's RMS"),
        check(settings.gain, settings.gain > 0.0 && settings.gain <= 1.0,
              "the gain must be in (0, 1]"),
        check(settings.gain_cap, settings.gain_cap >= 1.0, "the gain cap must be at least 1"),
        check(settings.band_hz, settings.band_hz >= 0.0,
              "the band must be a positive frequency [Hz], or 0 for the target's"),
        check(settings.period_s, settings.period_s > 0.0,
              "the identification period must be positive [s]")}) {
    if (!checked) {
      return checked.error();
    }
  }
  if (settings.iterations < 0 || settings.iterations > 100) {
    return Error{fmt::format("the iterations must be 0 to 100 (got {})", settings.iterations)};
  }
  const double radius_in = joint_radius(platform);
  sim::IdentificationOptions& id = plan.identification;
  id.sample_interval_s = target.interval_s;
  id.period_s = settings.period_s;
  id.band_hz = settings.band_hz > 0.0
                   ? settings.band_hz
                   : sim::target_band_hz(target.pose, target.interval_s, radius_in,
                                         settings.period_s, settings.tolerance);
  Vector6d mean = Vector6d::Zero();
  for (const Vector6d& pose : target.pose) {
    mean += pose;
  }
  id.mean_pose = mean / static_cast<double>(target.pose.size());
  // Every degree of freedom excited alike (in arcs at the joint radius): 10 % of the target's
  // largest RMS, small against the motion, and no column of H measured from an excitation so
  // much smaller than the others' that their cross-talk swamps it.
  Vector6d arc;
  arc << radius_in, radius_in, radius_in, 1.0, 1.0, 1.0;
  const double largest_arc =
      sim::replay_error_scale(target.pose, radius_in).cwiseProduct(arc).maxCoeff();
  id.rms = (0.1 * largest_arc) * arc.cwiseInverse();
  if (auto valid = sim::validate_identification(id); !valid) {
    return valid.error();
  }
  plan.replay.tolerance = settings.tolerance;
  plan.replay.gain = settings.gain;
  plan.replay.gain_cap = settings.gain_cap;
  plan.replay.iterations = settings.iterations;
  plan.replay.band_hz = id.band_hz;
  // The target itself as the command, over its whole time: the poses it visits, the steps.
  sim::ServoOptions played = plan.loop;
  played.command.kind = sim::ServoCommand::Kind::kTrajectory;
  played.command.time_s = target.time_s;
  played.command.pose = target.pose;
  played.end_time_s = target.time_s.back();
  played.communication_interval_s = target.interval_s;
  if (auto valid = sim::validate_servo(platform, played); !valid) {
    return Error{
        fmt::format("{}: {}", settings.loop.spelling.name(Setting::kTarget), valid.message())};
  }
  return plan;
}

Result<ActuatorLimits> replay_limits(const ReplaySettings& settings, const Platform& platform) {
  return trajectory_limits(settings.limits, platform);
}

Result<LimitFinding> first_limit_violation(const Platform& platform, const ActuatorLimits& limits,
                                           const ReplaySettings& settings,
                                           const std::vector<double>& time_s,
                                           const std::vector<Vector6d>& poses) {
  LimitFinding finding;
  finding.note = limits_note(limits, settings.limits.spelling);
  for (int k = 0; k < kLimitKindCount; ++k) {
    finding.any_limit = finding.any_limit || limit_given(limits, static_cast<LimitKind>(k));
  }
  TrajectorySettings motion = settings.limits;
  motion.from_poses = true;
  TrajectoryEngine engine(platform, limits, motion, {false, false, false, false});
  engine.set_summary_collecting(false);
  if (auto checked = engine.check(); !checked) {
    return checked.error();
  }
  const TrajectoryRowHandler handler = [&finding](const TrajectoryRow& row) {
    if (!(row.violates || row.failed)) {
      return;
    }
    ++finding.outside_rows;
    if (finding.row < 0) {
      finding.row = row.index;
      finding.time_s = row.time_s;
      finding.what = std::string(row.status);
    }
  };
  ExactMotion unused;  // rates and accelerations come from the poses (from_poses)
  unused.fill(Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < poses.size() && k < time_s.size(); ++k) {
    if (auto pushed = engine.push(time_s[k], Pose::from_vector(poses[k]), unused, handler);
        !pushed) {
      return Error{fmt::format("row {}: {}", k + 1, pushed.message())};
    }
  }
  if (auto finished = engine.finish(handler); !finished) {
    return finished.error();
  }
  return finding;
}

std::string describe_limits(const LimitFinding& finding) {
  if (!finding.any_limit) {
    return "not checked: " + finding.note;
  }
  const std::string checked = finding.note.empty() ? "every limit checked" : finding.note;
  if (finding.row < 0) {
    return fmt::format("within the limits ({})", checked);
  }
  return fmt::format("first outside the limits at t = {} s (row {}): {}; {} rows outside ({})",
                     finding.time_s, finding.row + 1, finding.what, finding.outside_rows, checked);
}

std::string describe_outcome(const sim::ReplayResult& result, double tolerance) {
  const auto worst_dof = [](const sim::ReplayIteration& iteration) {
    int dof = 0;
    iteration.share.maxCoeff(&dof);
    return sim::kDofNames[static_cast<std::size_t>(dof)];
  };
  std::string kept = "no drive reached the end of the target";
  if (result.best >= 0) {
    const sim::ReplayIteration& best = result.iterations[static_cast<std::size_t>(result.best)];
    kept = fmt::format("iteration {} kept: worst RMS error {:.3g} % of the target ({})", best.index,
                       100.0 * best.worst_share, worst_dof(best));
  }
  std::string plain;
  if (!result.iterations.empty() && result.iterations.front().status == Status::kOk) {
    const sim::ReplayIteration& first = result.iterations.front();
    plain = fmt::format("; the target itself as the command: {:.3g} % ({})",
                        100.0 * first.worst_share, worst_dof(first));
  }
  switch (result.outcome) {
    case sim::ReplayOutcome::kReproduced:
      return fmt::format("reproduced within {:.3g} %: {}{}", 100.0 * tolerance, kept, plain);
    case sim::ReplayOutcome::kStalled:
      return fmt::format("not reproduced: the error stopped improving above {:.3g} %: {}{}",
                         100.0 * tolerance, kept, plain);
    case sim::ReplayOutcome::kIterations:
      return fmt::format("not reproduced: the iterations ran out above {:.3g} %: {}{}",
                         100.0 * tolerance, kept, plain);
    case sim::ReplayOutcome::kLeftModel: {
      const sim::ReplayIteration& last = result.iterations.back();
      return fmt::format("not reproduced: the run of iteration {} stopped at t = {} s: {}; {}{}",
                         last.index, last.stop_time_s, describe(last.status), kept, plain);
    }
  }
  return kept;
}

}  // namespace tmbs::app
