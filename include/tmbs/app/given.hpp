#pragma once
/// \file
/// An option as a front end read it, for the options whose value the command line reads from
/// a text (--stroke 130,190): not given, its value, or why the text could not be read. The
/// checks report a read error where they reach the option, so that of several problems the one
/// reported first is the same however the options were read.

#include <optional>

#include "tmbs/common/result.hpp"

namespace tmbs::app {

template <typename T>
using Given = std::optional<Result<T>>;

}  // namespace tmbs::app
