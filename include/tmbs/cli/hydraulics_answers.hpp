#pragma once
/// \file
/// The one-pose answers of `tmbs hydraulics`: the envelope of one degree of freedom over a band
/// (--envelope, with its picture --plot) and what it would take to run a sine (--size), each a
/// table and a line in words.

#include <optional>
#include <string>

#include "tmbs/app/hydraulic_envelope.hpp"
#include "tmbs/app/hydraulic_workspace.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/row_engine.hpp"
#include "tmbs/control/hydraulic_sizing.hpp"

namespace tmbs::cli {

/// The options of `tmbs hydraulics`.
struct HydraulicsOptions {
  CommonOptions common;
  std::string pose;
  std::optional<double> at_hz;  // --at: the envelope at this frequency [Hz]
  std::string envelope_dof;     // --envelope: the envelope of this degree of freedom
  std::string size;             // --size DOF,AMPLITUDE,FREQUENCY: the hydraulics it takes
  double mode_ratio = 3.0;      // --mode-ratio: the lowest oil-column mode over the frequency
  double dead_volume = kDefaultDeadVolumeRatio;  // --dead-volume: dead over swept volume
  std::string plot;                              // --plot FILE.png|svg: the envelope's picture
  app::EnvelopeSettings envelope;
  bool workspace = false;      // --workspace: the lowest mode over a grid of poses
  std::string span;            // --span EUx,EUy,EUz,X,Y,Z: the grid's half-widths
  app::ModeGridSettings grid;  // --grid: its nodes per degree of freedom
  bool grid_given = false;     // --grid was given
  app::ServoSettings loop;     // --control .. --actuator-bandwidth: of --at, --envelope
  bool loop_given = false;     // one of them was given
};

/// --envelope DOF at `pose_given` (as --pose gives it): a row per frequency, then the regimes
/// (after the table, and on stderr), and with --plot the picture. The exit status.
int run_frequency_envelope(const CommandContext& context, const HydraulicsOptions& options,
                           const HydraulicParameters& hydraulic, const Vector6d& pose_given);

/// --workspace about `pose_given`: the lowest oil-column mode over the grid's reachable poses,
/// one row and a sentence. The exit status.
int run_workspace_modes(const CommandContext& context, const HydraulicsOptions& options,
                        const HydraulicParameters& hydraulic, const Vector6d& pose_given);

/// --size DOF,AMPLITUDE,FREQUENCY at `pose_given`: one row and a sentence. The exit status.
int run_sizing(const CommandContext& context, const HydraulicsOptions& options,
               const HydraulicParameters& hydraulic, const Vector6d& pose_given);

}  // namespace tmbs::cli
