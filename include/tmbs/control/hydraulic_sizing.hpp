#pragma once
/// \file
/// What hydraulics it takes to run a sine: the piston area, supply pressure, valve gain and
/// chamber volume with which one degree of freedom reaches an amplitude at a frequency about a
/// pose at rest (sine_envelope's three limits met) with the lowest oil-column mode at a given
/// multiple of the frequency or above (the servo-valve rule of thumb: the load resonance at
/// three times the bandwidth). Eigen only, fixed-size, no I/O.

#include "tmbs/control/hydraulics.hpp"

namespace tmbs {

/// The dead volume of a sizing when none is given: the oil between the valve and the piston
/// beyond the swept volume (lines, manifold, the chambers' ends), as a share of the swept
/// volume 2 A s. A fifth: servo-cylinder practice keeps the valve on the cylinder, and the
/// example's 60 in cylinders leave of that order in their ends and ports.
inline constexpr double kDefaultDeadVolumeRatio = 0.2;

/// The peak load pressure's share of the sized supply pressure: two thirds, the servo valve's
/// point of largest power, Q PL = Kv x sqrt(Ps - PL) PL. The valve then passes the leg's speed
/// with the third of the supply left as its drop.
inline constexpr double kSizingLoadPressureShare = 2.0 / 3.0;

/// What set the piston area: the oil columns' stiffness or the force at the supply pressure.
enum class AreaBound { kOilColumn, kForce };

/// The sized hydraulics and what they are sized for.
struct HydraulicSizing {
  /// kOk; kOutsideStroke (the geometry's stroke limits do not allow the amplitude),
  /// kInvalidArgument (a non-positive amplitude or frequency, dof outside 0..5), or the
  /// inverse dynamics' or the modes' status.
  Status status = Status::kOk;
  HydraulicParameters hydraulic;  // the given one with A, Ps, Kv, Vt and the force limit sized
                                  // (Vt = 2 A leg_stroke (1 + dead volume ratio))
  double dead_volume_in3 = 0.0;   // the part of Vt beyond the swept 2 A leg_stroke [in^3]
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
/// needs more room, and add the dead volume: Vt = 2 A leg_stroke (1 + r), r the dead volume
/// ratio, with which each leg's oil stiffness, beta A (1/(s' + x) + 1/(s' - x)) with
/// s' = s (1 + r), and so every mode's frequency squared, is still proportional to A. The area
/// is the larger of the one that puts the lowest mode at mode_ratio f and the one that carries
/// leg_force at kSizingLoadPressureShare of the given supply pressure; the supply pressure is
/// then leg_force / (share A), the valve gain A leg_speed / sqrt((1 - share) Ps) (the leg's
/// speed with the drop the peak load leaves) and the force limit at least leg_force.
HydraulicSizing size_hydraulics(const Geometry& geometry, const MassProperties& mass,
                                const HydraulicParameters& given, const Pose& pose, int dof,
                                double amplitude, double frequency_hz, double mode_ratio = 3.0,
                                double dead_volume_ratio = kDefaultDeadVolumeRatio);

}  // namespace tmbs
