#pragma once
/// \file
/// The performance envelope of sinusoidal motion in one degree of freedom, as motion-base data
/// sheets draw it: over a band of frequencies, the largest amplitude of q(t) = a sin(2 pi f t)
/// about a pose at rest and what limits it (sine_envelope: the stroke, the valves' flow, the
/// force), with the regimes' crossover frequencies in closed form. The front ends' table of it.

#include <string>
#include <vector>

#include "tmbs/app/spelling.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/control/hydraulics.hpp"
#include "tmbs/control/servo_response.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::app {

/// The envelope's settings: the degree of freedom (0..5: EUx, EUy, EUz, X, Y, Z) and the band.
struct EnvelopeSettings {
  int dof = 5;
  double from_hz = 0.1;
  double to_hz = 100.0;
  int points = 31;                               // log-spaced, both ends included
  Spelling spelling = Spelling::command_line();  // how the messages name the settings
};

/// The settings checked: 0 < from_hz <= to_hz, finite; 1 <= points <= 10000 (one point only
/// when from_hz == to_hz). The messages name the settings as their spelling does.
Result<void> check_envelope(const EnvelopeSettings& settings);

/// The frequencies of the band, log-spaced, from_hz and to_hz exact [Hz].
std::vector<double> envelope_frequencies(const EnvelopeSettings& settings);

/// The three limits of one degree of freedom as laws of the frequency: the stroke amplitude
/// (constant), the flow's (velocity_limit / omega) and the force's (acceleration_limit /
/// omega^2), at a pose at rest (sine_envelope is linear in each: its limits at 1 Hz give them
/// all), and the crossover frequencies of the regimes.
struct EnvelopeLaws {
  Status status = Status::kOk;
  double stroke_amplitude = 0.0;    // [rad or in]
  double velocity_limit = 0.0;      // the flow's: amplitude * omega [rad/s or in/s]
  double acceleration_limit = 0.0;  // the force's: amplitude * omega^2 [rad/s^2 or in/s^2]
  /// Where the stroke gives way to the flow, and the flow to the force [Hz]; when the flow
  /// never limits (stroke_to_flow >= flow_to_force), both are the stroke-to-force crossover.
  double stroke_to_flow_hz = 0.0;
  double flow_to_force_hz = 0.0;
};

EnvelopeLaws envelope_laws(const Platform& platform, const HydraulicParameters& hydraulic,
                           const Pose& pose, int dof);

/// The envelope's table: frequency [Hz], amplitude, velocity (amplitude * omega), acceleration
/// (amplitude * omega^2), the stroke's, the flow's and the force's amplitudes, the limit's
/// word, the closed loop's gain [dB] and phase [deg] and its word (loop_word), and the status;
/// angular units for EUx..EUz (in degrees with `degrees`).
std::vector<io::Column> envelope_columns(int dof, bool degrees);

/// One row of that table at a frequency, with the closed loop's point there (`loop_failure`
/// empty, or why it has none: the row's status); its status cell refers to `status` (which
/// holds it).
void envelope_cells(const SineEnvelope& envelope, const ServoGainPhase& loop,
                    const std::string& loop_failure, int dof, double frequency_hz,
                    std::string& status, std::vector<io::Cell>& cells);

/// The regimes in words, e.g. "stroke below 0.6211 Hz (0.5 in), valve flow to 7.834 Hz
/// (27.1 in/s), force above (1340 in/s^2)", with the limits in the table's units.
std::string describe_regimes(const EnvelopeLaws& laws, int dof, bool degrees);

/// The word of a limit: "stroke", "valve flow", "force".
std::string_view limit_word(SineLimit limit);

}  // namespace tmbs::app
