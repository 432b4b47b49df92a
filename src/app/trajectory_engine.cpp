// The rows of tmbs trajectory from the samples of a motion (see trajectory_engine.hpp).

#include "tmbs/app/trajectory_engine.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"

namespace tmbs::app {

Result<ActuatorLimits> trajectory_limits(const TrajectorySettings& arguments,
                                         const Platform& platform) {
  ActuatorLimits options;
  if (arguments.stroke) {
    options.min_length = (*arguments.stroke)[0];
    options.max_length = (*arguments.stroke)[1];
  }
  if (arguments.force) {
    options.min_force = (*arguments.force)[0];
    options.max_force = (*arguments.force)[1];
  }
  options.max_speed = arguments.max_speed;
  options.max_acceleration = arguments.max_acceleration;
  if (const LimitsError error = validate_limits(options); error != LimitsError::kNone) {
    return Error{fmt::format("the limits of the options: {}", describe(error))};
  }
  const ActuatorLimits limits = merge_limits(platform.limits, options);
  if (const LimitsError error = validate_limits(limits); error != LimitsError::kNone) {
    return Error{fmt::format("the limits: {}", describe(error))};
  }
  return limits;
}

std::string limits_note(const ActuatorLimits& limits, const Spelling& spelling) {
  if (limits.empty()) {
    return fmt::format(
        "no limits were given, so no row was checked (status unchecked): give {} [in], {} "
        "[in/s], {} [in/s^2], {} [lb] or a [limits] table in the configuration ({})",
        spelling.usage(Setting::kStroke), spelling.usage(Setting::kMaxSpeed),
        spelling.usage(Setting::kMaxAcceleration), spelling.usage(Setting::kForce),
        spelling.usage(Setting::kConfig));
  }
  std::vector<std::string_view> checked;
  std::vector<std::string_view> unchecked;
  for (int k = 0; k < kLimitKindCount; ++k) {
    const auto kind = static_cast<LimitKind>(k);
    const bool hydraulic = kind == LimitKind::kValveFlow || kind == LimitKind::kSupplyPressure;
    if (limit_given(limits, kind)) {
      checked.push_back(limit_name(kind));
    } else if (!hydraulic) {  // the hydraulics' limits exist with an [actuator] table only
      unchecked.push_back(limit_name(kind));
    }
  }
  if (unchecked.empty()) {
    return {};
  }
  return fmt::format("checked {}; not checked (not given): {}", fmt::join(checked, ", "),
                     fmt::join(unchecked, ", "));
}

void result_cells(const TrajectoryRow& row, io::Cell* cells) {
  std::size_t c = 0;
  cells[c++] = row.time_s;
  for (int k = 0; k < 3; ++k) {
    cells[c++] = row.pose->euler(k);
  }
  for (int k = 0; k < 3; ++k) {
    cells[c++] = row.pose->offset(k);
  }
  const auto put = [&](const Vector6d& values) {
    for (int i = 0; i < kActuatorCount; ++i) {
      cells[c++] = values(i);
    }
  };
  const InverseDynamicsResult& result = *row.result;
  put(result.actuators.length);
  put(result.actuators.leg_command);
  put(result.rates.length_rate);
  put(result.rates.length_accel);
  put(result.force_lb);
  put(result.power_in_lb_s);
  cells[c++] = row.status;
}

TrajectoryEngine::TrajectoryEngine(const Platform& platform, const ActuatorLimits& limits,
                                   const TrajectorySettings& arguments,
                                   std::array<bool, 4> exact_given)
    : platform_(platform),
      limits_(limits),
      model_{!arguments.no_gyroscopic},
      summary_(limits),
      smooth_(arguments.smooth),
      spelling_(arguments.spelling) {
  bool all_exact = !arguments.from_poses;
  for (std::size_t g = 0; g < exact_given.size(); ++g) {
    exact_used_[g] = exact_given[g] && !arguments.from_poses;
    all_exact = all_exact && exact_used_[g];
  }
  if (all_exact) {
    samples_.resize(1);
    return;
  }
  const DifferentiationScheme scheme = arguments.smooth > 0
                                           ? DifferentiationScheme::smoothing(arguments.smooth)
                                           : DifferentiationScheme::interpolating();
  differentiator_.emplace(scheme);
  samples_.resize(static_cast<std::size_t>(2 * std::max(scheme.half_window, 0) + 1));
}

Result<void> TrajectoryEngine::check() const {
  // 0 is the interpolating scheme; a negative half window is no window (and ignored by the
  // scheme choice above even with all the rates exact).
  if (smooth_ < 0) {
    return Error{fmt::format("{}: the half window must be 2 to {} samples (or 0: none)",
                             spelling_.given(Setting::kSmooth, fmt::format("{}", smooth_)),
                             kMaxHalfWindow)};
  }
  if (differentiator_ && differentiator_->scheme_error() != SampleError::kNone) {
    return Error{fmt::format("{}: the half window must be 2 to {} samples",
                             spelling_.given(Setting::kSmooth, fmt::format("{}", smooth_)),
                             kMaxHalfWindow)};
  }
  return success();
}

Result<void> TrajectoryEngine::push(double time_s, const Pose& pose, const ExactMotion& exact,
                                    const TrajectoryRowHandler& handler) {
  if (sample_count_ > 0 && !(time_s > last_time_s_)) {
    return Error{
        fmt::format("the time T = {} s is not after the previous row's ({} s); times must "
                    "increase strictly",
                    time_s, last_time_s_)};
  }
  if (platform_.geometry.hgt + pose.offset.z() <= 0.0) {
    return Error{
        fmt::format("the pose puts the platform origin at or below the base plane (HGT + Z = "
                    "{} in)",
                    platform_.geometry.hgt + pose.offset.z())};
  }
  const long long index = sample_count_;
  if (differentiator_) {
    if (const SampleError error = differentiator_->push(time_s, pose);
        error != SampleError::kNone) {
      return Error{std::string(describe(error))};
    }
  }
  Sample& sample = samples_[static_cast<std::size_t>(index) % samples_.size()];
  sample.time_s = time_s;
  sample.pose = pose;
  sample.exact = exact;
  ++sample_count_;
  last_time_s_ = time_s;
  if (!differentiator_) {
    hand_out(index, PlatformMotion::at_rest(pose), {}, handler);
  } else {
    drain(handler);
  }
  return success();
}

Result<void> TrajectoryEngine::finish(const TrajectoryRowHandler& handler) {
  if (!differentiator_) {
    return success();
  }
  const SampleError error = differentiator_->finish();
  drain(handler);
  if (error == SampleError::kTooFewSamples) {
    return Error{
        fmt::format("{} rows: rates and accelerations need 3 or more (or the columns WX..WZ, "
                    "VX..VZ, WDX..WDZ, AX..AZ)",
                    differentiator_->sample_count())};
  }
  return success();
}

void TrajectoryEngine::drain(const TrajectoryRowHandler& handler) {
  DerivedSample derived;
  while (differentiator_->has_next()) {
    const SampleError error = differentiator_->next(derived);
    hand_out(derived.index, derived.motion,
             error == SampleError::kNone ? std::string_view() : describe(error), handler);
  }
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The group of the first non-finite result (L, CMD, LD, LDD, Q, P with its actuator), or "".
std::string_view first_non_finite(const InverseDynamicsResult& result) {
  static constexpr std::array<std::array<std::string_view, 6>, 6> kNames = {{
      {"L1", "L2", "L3", "L4", "L5", "L6"},
      {"CMD1", "CMD2", "CMD3", "CMD4", "CMD5", "CMD6"},
      {"LD1", "LD2", "LD3", "LD4", "LD5", "LD6"},
      {"LDD1", "LDD2", "LDD3", "LDD4", "LDD5", "LDD6"},
      {"Q1", "Q2", "Q3", "Q4", "Q5", "Q6"},
      {"P1", "P2", "P3", "P4", "P5", "P6"},
  }};
  const Vector6d* groups[] = {&result.actuators.length,  &result.actuators.leg_command,
                              &result.rates.length_rate, &result.rates.length_accel,
                              &result.force_lb,          &result.power_in_lb_s};
  for (std::size_t g = 0; g < kNames.size(); ++g) {
    for (int i = 0; i < 6; ++i) {
      if (!std::isfinite((*groups[g])(i))) {
        return kNames[g][static_cast<std::size_t>(i)];
      }
    }
  }
  return {};
}

}  // namespace

void TrajectoryEngine::hand_out(long long index, const PlatformMotion& derived,
                                std::string_view problem, const TrajectoryRowHandler& handler) {
  const Sample& sample = samples_[static_cast<std::size_t>(index) % samples_.size()];
  PlatformMotion motion = derived;
  motion.pose = sample.pose;
  Eigen::Vector3d* parts[] = {&motion.w_BP_P, &motion.v_BPo_B, &motion.wd_BP_P, &motion.a_BPo_B};
  for (std::size_t g = 0; g < exact_used_.size(); ++g) {
    if (exact_used_[g]) {
      *parts[g] = sample.exact[g];
    }
  }
  InverseDynamicsResult result =
      inverse_dynamics(platform_.geometry, platform_.mass, model_, motion);
  // A row is ok only when every number it writes is finite: exact rates near the largest
  // doubles (WX = 1e160) overflow in the accelerations, forces or powers. Such a row fails,
  // its numbers NaN (neither a peak of the summary nor a limit violated).
  const std::string_view overflow =
      problem.empty() && result.status == Status::kOk ? first_non_finite(result) : "";
  if (!overflow.empty()) {
    result.status = Status::kNonFinite;
    for (Vector6d* values :
         {&result.actuators.length, &result.actuators.leg_command, &result.rates.length_rate,
          &result.rates.length_accel, &result.force_lb, &result.power_in_lb_s}) {
      *values = values->unaryExpr([](double v) { return std::isfinite(v) ? v : kNaN; });
    }
  }
  const LimitViolations violations =
      check_limits(limits_, result.actuators.length, result.rates.length_rate,
                   result.rates.length_accel, result.force_lb);
  const bool failed = !problem.empty() || result.status != Status::kOk || !overflow.empty();
  if (!problem.empty()) {
    status_ = problem;
  } else if (!overflow.empty()) {
    status_ = fmt::format("{} overflows (not a finite number): the motion is too fast", overflow);
  } else if (result.status == Status::kSingularMatrix) {
    status_ =
        fmt::format("no forces: the wrench matrix W is singular (reciprocal condition {:.3g})",
                    result.reciprocal_condition);
  } else if (result.status != Status::kOk) {
    status_ = fmt::format("no forces: {}", describe(result.status));
  } else if (limits_.empty()) {
    status_ = kUncheckedStatus;  // nothing to check the row against: not "ok"
  } else {
    describe_violations(violations, status_);
  }
  ++rows_;
  if (failed) {
    ++failed_rows_;
  } else if (violations.any()) {
    ++outside_rows_;
  }
  summary_.add(sample.time_s, result, violations);
  TrajectoryRow row;
  row.index = index;
  row.time_s = sample.time_s;
  row.pose = &sample.pose;
  row.result = &result;
  row.status = status_;
  row.failed = failed;
  row.violates = violations.any();
  handler(row);
}

}  // namespace tmbs::app
