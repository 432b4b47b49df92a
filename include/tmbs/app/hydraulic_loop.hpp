#pragma once
/// \file
/// The closed loop beside the hydraulic limits: how much of a commanded sine the six actuator
/// loops deliver at a pose (the gain and phase of the loop linearised there, as `tmbs servo
/// --sweep` measures them at neutral), as `tmbs hydraulics --at` and `--envelope` report them,
/// and where the loop's gain falls below -3 dB.

#include <string>
#include <vector>

#include "tmbs/control/servo_response.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::app {

/// The closed loop of `parameters` holding `pose` at rest, linearised in its state and command.
ServoCommandLinearization pose_loop(const Platform& platform, const ServoParameters& parameters,
                                    const Pose& pose);

/// Why a linearised loop has no frequency response (no equilibrium, or a pole with a real part
/// at or above zero), or empty when it has one.
std::string loop_failure(const ServoCommandLinearization& lin);

/// The loop in words, e.g. "decoupled, ideal actuators, 5 Hz, zeta 0.7, the weight fed forward".
std::string describe_loop(const ServoParameters& parameters);

/// --at's closed-loop columns: GAIN_EUx..GAIN_Z [dB], then PHASE_EUx..PHASE_Z [deg].
std::vector<io::Column> loop_gain_columns();

/// Appends a point's cells of those columns to `cells` (NaN where the loop has none).
void loop_gain_cells(const ServoGainPhase& point, std::vector<io::Cell>& cells);

/// The gain below which the loop, not the hydraulics, limits what a sine reaches [dB].
inline constexpr double kLoopLimitDb = -3.0;

/// The word of --envelope's loop column: "follows" (gain at or above -3 dB), "limits", or "-".
std::string_view loop_word(double gain_db);

/// Where the gain of degree of freedom `dof` falls below -3 dB over an envelope's points (the
/// first crossing, refined between the two points that bracket it by bisection of the
/// linearised response in log f), in words: "Z: the closed loop (decoupled, ...) follows to
/// -3 dB up to 5.046 Hz, limits above", or that it follows over the band, or limits from its
/// first frequency.
/// The frequency [Hz] of that first -3 dB crossing, or NaN where there is none within the band
/// (the loop follows over it, limits from its first frequency, or is not linearised).
double loop_band_hz(const ServoCommandLinearization& lin, int dof,
                    const std::vector<ServoGainPhase>& points);

std::string describe_loop_band(const ServoCommandLinearization& lin,
                               const ServoParameters& parameters, int dof,
                               const std::vector<ServoGainPhase>& points);

}  // namespace tmbs::app
