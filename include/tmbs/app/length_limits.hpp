#pragma once
/// \file
/// The length limits that `tmbs lengths` (and the other computing commands) and tmbs.lengths
/// check their rows against: --stroke, else min_length and max_length of the configuration's
/// [limits] or [geometry.stroke]; a row with a length outside them is not ok.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "tmbs/app/spelling.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/model/limits.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::app {

/// The status of a row whose pose overflows the lengths (offsets beyond about 1e154 in): the
/// same words for every command (the core's check, tmbs/model/validity.hpp).
inline constexpr std::string_view kLengthsNotFinite = "the lengths are not finite numbers";

/// Two numbers a front end was given (MIN and MAX of --stroke or --force), and, for a message
/// that refuses them, the text they were read from ("130,190"; empty: the numbers are written).
struct GivenPair {
  std::array<double, 2> values{};
  std::string given;
};

/// The pair as given: its text, else its numbers in shortest round-trip form as `spelling`
/// writes a pair ("130,190", "(130, 190)").
std::string given_text(const GivenPair& pair, const Spelling& spelling);

/// The length limits a computing command checks its rows against: min_length and max_length
/// of `limits` (the configuration's [limits] or [geometry.stroke]), replaced by `stroke`
/// (--stroke MIN,MAX, stroke=(MIN, MAX)) when given; an Error, naming the stroke as
/// `spelling` does, unless 0 < MIN < MAX and MAX is finite.
Result<ActuatorLimits> length_limits(const ActuatorLimits& limits,
                                     const std::optional<GivenPair>& stroke,
                                     const Spelling& spelling);

/// The length limits of `limits` alone (no stroke given: nothing to refuse).
ActuatorLimits length_limits(const ActuatorLimits& limits);

/// Whether `limits` gives a length limit (then a row says whether it is within_stroke).
inline bool has_length_limit(const ActuatorLimits& limits) {
  return limits.min_length.has_value() || limits.max_length.has_value();
}

/// Why lengths [in] are outside the length limits ("outside the stroke: L6 = 190.2 >
/// max_length 190 in", naming each length outside); empty when every length is within them (a
/// length on its limit is within it) or no length limit is given.
std::string stroke_problem(const ActuatorLimits& limits, const Vector6d& length);

}  // namespace tmbs::app
