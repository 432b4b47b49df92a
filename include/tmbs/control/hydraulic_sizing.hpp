#pragma once
/// \file
/// What hydraulics it takes to run a sine: the piston area, supply pressure, valve gain and
/// chamber volume with which one degree of freedom reaches an amplitude at a frequency about a
/// pose at rest (sine_envelope's three limits met) with the lowest oil-column mode at a given
/// multiple of the frequency or above (the servo-valve rule of thumb: the load resonance at
/// three times the bandwidth). Eigen only, fixed-size, no I/O.

#include "tmbs/control/hydraulics.hpp"

namespace tmbs {

/// What set the piston area: the oil columns' stiffness or the force at the supply pressure.
enum class AreaBound { kOilColumn, kForce };

/// The sized hydraulics and what they are sized for.
struct HydraulicSizing {
  /// kOk; kOutsideStroke (the geometry's stroke limits do not allow the amplitude),
  /// kInvalidArgument (a non-positive amplitude or frequency, dof outside 0..5), or the
  /// inverse dynamics' or the modes' status.
  Status status = Status::kOk;
  HydraulicParameters hydraulic;  // the given one with A, Ps, Kv, Vt and the force limit sized
  double leg_stroke_in = 0.0;     // each chamber's room [in]: the given cylinder's Vt / (2 A),
                                  // or max_i |L_i - L_mid| + a |dL_i/dq| where that is more
  double leg_speed_in_s = 0.0;    // a omega max_i |dL_i/dq|
  double leg_force_lb = 0.0;      // max_i |Q_hold_i| + a omega^2 |dQ_i/dq''|
  double lowest_mode_hz = 0.0;    // of the sized oil columns at the pose
  AreaBound area_bound = AreaBound::kOilColumn;
};

/// Sizes `given` (its bulk modulus, leakage, valve bandwidth, force gain, mid-stroke length and
/// stroke kept; its supply pressure the highest allowed) for q_dof(t) = amplitude sin(2 pi f t)
/// about `pose`: the chambers keep the cylinders' stroke, Vt / (2 A), lengthened where the sine
/// needs more room (Vt = 2 A leg_stroke), with which each leg's
/// oil stiffness, beta A (1/(s + x) + 1/(s - x)), and so every mode's frequency squared, is
/// proportional to A; the area is the larger of the one that puts the lowest mode at
/// mode_ratio f and leg_force over the given supply pressure; the supply pressure is then
/// leg_force / A, the valve gain A leg_speed / sqrt(Ps) (its rated flow at no load) and the
/// force limit at least leg_force.
HydraulicSizing size_hydraulics(const Geometry& geometry, const MassProperties& mass,
                                const HydraulicParameters& given, const Pose& pose, int dof,
                                double amplitude, double frequency_hz, double mode_ratio = 3.0);

}  // namespace tmbs
