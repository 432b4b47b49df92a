#pragma once
/// \file
/// The tables of the oil columns, as both front ends write them: the modes with the valves
/// blocked at a pose (oil_column_modes) and the largest sine of each degree of freedom at a
/// frequency (sine_envelope), their columns (after the pose's), a row's cells and a failed
/// row's message.

#include <string>
#include <vector>

#include "tmbs/control/hydraulic_sizing.hpp"
#include "tmbs/control/hydraulics.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::app {

/// The modes' columns: f1..f6 [Hz], the shares M1_EUx..M6_Z, the pistons XP1..XP6 [in], the
/// chambers V1_1..V1_6, V2_1..V2_6 [in^3] and the oil stiffness KOIL1..KOIL6 [lb/in].
std::vector<io::Column> oil_mode_columns();

/// A row's cells of those columns (NaN where the row has none).
void oil_mode_cells(const OilColumnModes& modes, std::vector<io::Cell>& cells);

/// Why a row has no modes: the empty chamber of an end of stroke, a singular S, lengths that
/// are not finite, or the status.
std::string oil_modes_failure(const OilColumnModes& modes);

/// The columns of the largest sines at one frequency: frequency [Hz], then per degree of
/// freedom AMP_, STROKE_, FLOW_, FORCE_ (rad or in) and LIMIT_ (its word).
std::vector<io::Column> sine_limit_columns();

/// A row's cells of those columns ("-" for the words of a failed row).
void sine_limit_cells(const SineEnvelope& envelope, double frequency_hz,
                      std::vector<io::Cell>& cells);

/// Why a row has no sines.
std::string sine_limits_failure(const SineEnvelope& envelope);

/// The columns of a sizing (after the pose's): dof, amplitude (rad or in), frequency [Hz], the
/// sized piston_area [in^2], supply_pressure [psi], valve_gain [in^3/(s sqrt(psi))], rated_flow
/// (Kv sqrt(Ps)) [in^3/s], total_volume [in^3] and force_limit [lb], what the legs need
/// (leg_stroke [in], leg_speed [in/s], leg_force [lb]), the lowest oil-column mode [Hz] and
/// what set the area (area_set_by: "oil column" or "force").
std::vector<io::Column> sizing_columns(int dof);

/// A sizing's cells of those columns (the amplitude in tmbs's units: the writer scales it).
void sizing_cells(const HydraulicSizing& sizing, int dof, double amplitude, double frequency_hz,
                  std::vector<io::Cell>& cells);

/// Why a sizing has no answer.
std::string sizing_failure(const HydraulicSizing& sizing);

/// The sizing in a sentence, e.g. "Z 1 in at 10 Hz takes a piston of 96.3 in^2 at 2210 psi,
/// ...".
std::string describe_sizing(const HydraulicSizing& sizing, int dof, double amplitude,
                            double frequency_hz, bool degrees);

}  // namespace tmbs::app
