#pragma once
/// \file
/// tmbs hydraulics --size as both front ends answer it: the sizing (size_hydraulics) and its
/// simulated check (sim::check_sizing: the sized hydraulics under tmbs servo's default loop,
/// the piston's velocity fed forward to the spool, the sine commanded from rest at neutral), their
/// columns, cells and sentence. A sizing is "ok" only when the simulation confirms it.

#include <optional>
#include <string>
#include <vector>

#include "tmbs/control/hydraulic_sizing.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/sizing_check.hpp"

namespace tmbs::app {

/// What --size asks.
struct SizingRequest {
  int dof = 5;
  double amplitude = 0.0;     // [rad or in]
  double frequency_hz = 0.0;  // [Hz]
  double mode_ratio = 3.0;    // the lowest oil-column mode over the frequency
  double dead_volume_ratio = kDefaultDeadVolumeRatio;  // dead over swept volume
};

/// A sizing and its simulated check.
struct SizingAnswer {
  HydraulicSizing sizing;
  std::optional<sim::SizingCheck> check;  // none: no sizing, or a pose other than neutral
  std::string unchecked;                  // why there is no check
  bool confirmed() const { return check && check->confirmed(); }
};

/// The loop the check simulates: tmbs servo's defaults (decoupled, the motion's inverse
/// dynamics fed forward, 5 Hz, zeta 0.7) on hydraulic actuators (sizing_check_actuator).
ServoParameters sizing_check_loop();

/// The actuator the check simulates: the sized one with the piston's velocity fed forward to
/// the spool in full (velocity_feedforward 1) where the file gives no feedforward of its own:
/// without it the force loop makes each leg a damper, and the check would measure that loop
/// rather than the hydraulics.
HydraulicParameters sizing_check_actuator(const HydraulicParameters& sized);

/// Sizes `given` for the request at `pose` and, at neutral, simulates the result.
SizingAnswer size_and_check(const Platform& platform, const HydraulicParameters& given,
                            const Pose& pose, const SizingRequest& request);

/// The check's columns (after sizing_columns'): sim_amplitude (rad or in), sim_peak_pressure
/// [psi], sim_peak_flow [in^3/s] and sim_check (confirmed, or what it did not reach).
std::vector<io::Column> sizing_check_columns(int dof);

/// The check's cells of those columns (NaN and "-" without a check).
void sizing_check_cells(const SizingAnswer& answer, std::vector<io::Cell>& cells);

/// The status column's word: "ok" when confirmed, else why not.
std::string sizing_status(const SizingAnswer& answer);

/// The check in a sentence.
std::string describe_sizing_check(const SizingAnswer& answer, int dof, bool degrees);

}  // namespace tmbs::app
