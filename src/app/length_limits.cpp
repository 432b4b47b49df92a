// The length limits of the computing commands and of tmbs.lengths, and the status of a row
// outside them.

#include "tmbs/app/length_limits.hpp"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::app {

std::string given_text(const GivenPair& pair, const Spelling& spelling) {
  return pair.given.empty()
             ? spelling.pair(fmt::format("{}", pair.values[0]), fmt::format("{}", pair.values[1]))
             : pair.given;
}

ActuatorLimits length_limits(const ActuatorLimits& limits) {
  ActuatorLimits lengths;
  lengths.min_length = limits.min_length;
  lengths.max_length = limits.max_length;
  return lengths;
}

Result<ActuatorLimits> length_limits(const ActuatorLimits& limits,
                                     const std::optional<GivenPair>& stroke,
                                     const Spelling& spelling) {
  ActuatorLimits lengths = length_limits(limits);
  if (stroke) {
    const auto& [min, max] = stroke->values;
    if (!(std::isfinite(max) && min > 0.0 && min < max)) {
      return Error{fmt::format("{} must be {} with 0 < MIN < MAX [in] (got {})",
                               spelling.name(Setting::kStroke), spelling.value(Setting::kStroke),
                               given_text(*stroke, spelling))};
    }
    lengths.min_length = min;
    lengths.max_length = max;
  }
  return lengths;
}

std::string stroke_problem(const ActuatorLimits& limits, const Vector6d& length) {
  if (!has_length_limit(limits)) {
    return {};
  }
  const LimitViolations violations =
      check_limits(limits, length, Vector6d::Zero(), Vector6d::Zero(), Vector6d::Zero());
  if (!violations.any()) {
    return {};
  }
  std::string message = "outside the stroke:";
  for (int i = 0; i < kActuatorCount; ++i) {
    for (const LimitKind kind : {LimitKind::kMinLength, LimitKind::kMaxLength}) {
      if (violations.violates(i, kind)) {
        const double limit =
            kind == LimitKind::kMinLength ? *limits.min_length : *limits.max_length;
        fmt::format_to(std::back_inserter(message), "{} L{} = {:.6g} {} {} {:.6g} in",
                       message.back() == ':' ? "" : ";", i + 1, length(i), limit_comparison(kind),
                       limit_name(kind), limit);
      }
    }
  }
  return message;
}

}  // namespace tmbs::app
