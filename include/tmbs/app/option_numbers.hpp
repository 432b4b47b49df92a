#pragma once
/// \file
/// The numbers of an option given as numbers (by the Python module), held to the rule of the
/// command line, where they are text: a number that text cannot give (not finite, or its
/// shortest round-trip form beyond double's range) is refused with the command line's words.

#include <span>
#include <string_view>

#include "tmbs/common/result.hpp"

namespace tmbs::app {

/// Success when each of `values` is a number the command line reads; otherwise what its
/// parser says of the first that is not ("--stroke: value 2 \"inf\" is not a finite number";
/// `option` names the option, values counted from 1).
Result<void> check_option_numbers(std::span<const double> values, std::string_view option);

}  // namespace tmbs::app
