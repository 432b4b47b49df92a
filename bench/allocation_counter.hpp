#pragma once
/// \file
/// Counts the heap allocations of the benchmark executable (global operator new replaced), so
/// that a benchmark can report the allocations of its timed loop as a counter.

#include <cstdint>

namespace tmbs::bench {

/// Allocations made through operator new since the program started.
std::uint64_t allocation_count();

}  // namespace tmbs::bench
