#pragma once
/// \file
/// Output failures: every write of a table ends with a check that it reached its file
/// (a full disk, a closed pipe), so that nothing is lost silently.

#include <cstdio>

#include "tmbs/common/result.hpp"

namespace tmbs::io {

/// Flushes `out` and checks its error flag and the failures noted for it (writes that went
/// past stdio, such as the table writers'); an Error "cannot write the output: <reason>".
Result<void> finish_output(std::FILE* out);

/// Notes that a write to `out` failed with errno `error_number` (the first failure is kept),
/// so that finish_output reports it whoever wrote.
void note_write_failure(std::FILE* out, int error_number);

/// Forgets the failure noted for `out`, before it is closed: a stream opened later at the same
/// address starts clean (a process that writes several outputs in turn, such as a fuzzer).
void forget_write_failure(std::FILE* out);

}  // namespace tmbs::io
