#pragma once
/// \file
/// Output failures: every write of a table ends with a check that it reached its file
/// (a full disk, a closed pipe), so that nothing is lost silently.

#include <cstdio>

#include "tmbs/common/result.hpp"

namespace tmbs::io {

/// Flushes `out` and checks its error flag; an Error "cannot write the output: <reason>".
Result<void> finish_output(std::FILE* out);

}  // namespace tmbs::io
