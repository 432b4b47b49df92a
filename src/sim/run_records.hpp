#pragma once
// What simulate and servo record of a run in its SimulationResult, shared by both (private to
// tmbs::sim): a report's counts and last valid state, and the bisection for the instant a
// motion leaves the model.

#include <algorithm>
#include <limits>

#include "tmbs/sim/simulate.hpp"

namespace tmbs::sim {

/// A report at `time_s` of a state inside the model: counted, and the last valid one.
inline void record_report(SimulationResult& result, double time_s, const PlatformState& state) {
  ++result.report_count;
  result.last_report_time_s = time_s;
  result.last_valid_time_s = time_s;
  result.last_valid_state = state;
}

/// Bisection for the first instant outside the model in (t_valid, t_invalid], given the
/// platform's state at any instant of the bracket (`state_at`, from the integrator's dense
/// output or a shortened step) and the model's check of a state (`check`, kOk inside). Stops
/// when the bracket is a few ulps wide; the result's status is the check of the last instant
/// found outside, its stop time that instant.
template <typename StateAt, typename Check>
void record_exit(double t_valid, double t_invalid, Status invalid_status, const StateAt& state_at,
                 const Check& check, SimulationResult& result) {
  Status status = invalid_status;
  result.last_valid_state = state_at(t_valid);
  for (int i = 0; i < 200; ++i) {
    const double width = t_invalid - t_valid;
    if (!(width > 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, t_invalid))) {
      break;
    }
    const double t_mid = t_valid + 0.5 * width;
    const PlatformState mid = state_at(t_mid);
    const Status mid_status = check(mid);
    if (mid_status == Status::kOk) {
      t_valid = t_mid;
      result.last_valid_state = mid;
    } else {
      t_invalid = t_mid;
      status = mid_status;
    }
  }
  result.status = status;
  result.stop_time_s = t_invalid;
  result.last_valid_time_s = t_valid;
}

}  // namespace tmbs::sim
