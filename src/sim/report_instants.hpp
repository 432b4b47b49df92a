#pragma once
// The communication instants of a run (ACSL's CINT), shared by simulate and servo: private to
// tmbs::sim.

#include <algorithm>
#include <cmath>

namespace tmbs::sim {

/// The report instants 0, CINT, 2 CINT, ..., and the end time when it is not one of them.
class ReportInstants {
 public:
  ReportInstants(double interval_s, double end_time_s) : interval_(interval_s), end_(end_time_s) {
    // An end time within 1e-9 CINT of a multiple of CINT is that multiple (0.05 * 100 is not
    // exactly 5 in binary, and a report 1e-15 s before the end would be noise).
    const double ratio = end_ / interval_;
    const double nearest = std::round(ratio);
    // (An interval longer than the run has no multiple in it but 0: the end is reported. An
    // end time of 0 is the instant 0 itself, reported once.)
    const bool on_grid =
        end_ == 0.0 || (nearest >= 1.0 && std::abs(ratio - nearest) <= 1e-9 * std::max(1.0, ratio));
    count_ = on_grid ? static_cast<long long>(nearest) + 1
                     : static_cast<long long>(std::floor(ratio)) + 2;
    // For CINT = 1/N (0.05, 0.01, ...) instant k is k / N, the double nearest the decimal
    // k CINT, so that 3 x 0.05 reads as 0.15 rather than 0.15000000000000002.
    const double reports_per_second = std::round(1.0 / interval_);
    if (reports_per_second >= 1.0 &&
        std::abs(1.0 / interval_ - reports_per_second) <= 1e-12 * reports_per_second) {
      reports_per_second_ = reports_per_second;
    }
  }
  long long count() const { return count_; }
  /// Instant k of 0 .. count() - 1; the last is the end time itself.
  double at(long long k) const {
    if (k == count_ - 1) {
      return end_;
    }
    return reports_per_second_ > 0.0 ? static_cast<double>(k) / reports_per_second_
                                     : static_cast<double>(k) * interval_;
  }

 private:
  double interval_;
  double reports_per_second_ = 0.0;
  double end_;
  long long count_ = 1;
};

}  // namespace tmbs::sim
