#pragma once
/// \file
/// The simulated check of a hydraulic sizing: the sized cylinders and valves under the closed
/// loop (tmbs servo's, run_servo), the sine they were sized for commanded from rest at
/// neutral, the transient skipped, and what the platform reached against what was asked: the
/// amplitude fitted over whole cycles, the largest load pressure against the relief and the
/// largest valve flow against the rated one.

#include <string>

#include "tmbs/control/servo.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs::sim {

/// How close the simulated amplitude must come to the target: within 5 % of it.
inline constexpr double kSizingAmplitudeTolerance = 0.05;

/// What the simulation of a sizing gives.
struct SizingCheck {
  Status status = Status::kOk;        // the run's (kOk), or why there is no check
  std::string error;                  // what stopped it, in words (empty when kOk)
  double amplitude = 0.0;             // the dof's amplitude fitted over the measured cycles
  double target = 0.0;                // the amplitude asked [rad or in]
  double peak_pressure_psi = 0.0;     // max |PL| over every leg and report
  double relief_pressure_psi = 0.0;   // the sized supply (the relief's default)
  double peak_flow_in3_s = 0.0;       // max |Q| of the valves, Q by the signed square-root law
  double rated_flow_in3_s = 0.0;      // Kv sqrt(Ps)
  double velocity_feedforward = 0.0;  // the simulated spool's k_v
  double settle_time_s = 0.0;         // the transient skipped
  int cycles = 0;                     // the whole cycles fitted
  bool reaches = false;               // |amplitude / target - 1| <= kSizingAmplitudeTolerance
  bool within_pressure = false;       // peak_pressure below the relief (it never held a leg there)
  bool within_flow = false;           // peak_flow at or below the rated flow
  bool confirmed() const {
    return status == Status::kOk && reaches && within_pressure && within_flow;
  }
};

/// Simulates `loop` (its actuator made the hydraulic one, with `sized`) under
/// q_dof(t) = amplitude sin(2 pi f t) from rest at neutral: the transient skipped (9.2 / the
/// slowest decay rate of the loop linearised at neutral, whole cycles, at least two), four cycles
/// fitted (a sin + b cos + c by least squares over 64 reports a cycle).
SizingCheck check_sizing(const Platform& config, ServoParameters loop,
                         const HydraulicParameters& sized, int dof, double amplitude,
                         double frequency_hz);

}  // namespace tmbs::sim
