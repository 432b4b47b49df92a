#pragma once
// The spectra of tmbs replay (internal to the simulation): a length with small prime factors
// for the FFT, and a record extended to it so that its periodic extension has no jump.

#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <vector>

namespace tmbs::sim::detail {

/// The smallest n >= minimum whose prime factors are 2, 3 and 5 (the FFT's fast radices).
inline std::size_t fast_fft_length(std::size_t minimum) {
  for (std::size_t n = std::max<std::size_t>(minimum, 1);; ++n) {
    std::size_t m = n;
    for (const std::size_t p : {2U, 3U, 5U}) {
      while (m % p == 0) {
        m /= p;
      }
    }
    if (m == 1) {
      return n;
    }
  }
}

/// `values` (n samples) extended to `length` samples: the added ones go from the last value
/// back to the first along a raised cosine, so that the record, repeated, is continuous with a
/// continuous slope at both joints.
inline std::vector<double> periodic_extension(const std::vector<double>& values,
                                              std::size_t length) {
  std::vector<double> extended(values);
  extended.resize(length, 0.0);
  const std::size_t n = values.size();
  if (n == 0 || length <= n) {
    return extended;
  }
  const std::size_t gap = length - n;
  const double first = values.front();
  const double last = values.back();
  for (std::size_t k = 0; k < gap; ++k) {
    const double s = static_cast<double>(k + 1) / static_cast<double>(gap + 1);
    const double blend = 0.5 - 0.5 * std::cos(std::numbers::pi * s);
    extended[n + k] = last + (first - last) * blend;
  }
  return extended;
}

}  // namespace tmbs::sim::detail
