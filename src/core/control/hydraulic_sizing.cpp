#include "tmbs/control/hydraulic_sizing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tmbs {

HydraulicSizing size_hydraulics(const Geometry& geometry, const MassProperties& mass,
                                const HydraulicParameters& given, const Pose& pose, int dof,
                                double amplitude, double frequency_hz, double mode_ratio,
                                double dead_volume_ratio) {
  HydraulicSizing sizing;
  sizing.hydraulic = given;
  const bool valid = dof >= 0 && dof < 6 && amplitude > 0.0 && std::isfinite(amplitude) &&
                     frequency_hz > 0.0 && std::isfinite(frequency_hz) && mode_ratio > 0.0 &&
                     std::isfinite(mode_ratio) && dead_volume_ratio >= 0.0 &&
                     std::isfinite(dead_volume_ratio) && given.supply_pressure_psi > 0.0 &&
                     given.bulk_modulus_psi > 0.0;
  if (!valid) {
    sizing.status = Status::kInvalidArgument;
    return sizing;
  }
  const SineDemand demand = sine_demand(geometry, mass, pose);
  if (demand.status != Status::kOk) {
    sizing.status = demand.status;
    return sizing;
  }
  const Vector6d excursion_in = amplitude * demand.leg_rate.col(dof);
  if (geometry.stroke &&
      (((demand.length_in - excursion_in).array() < geometry.stroke->min_length).any() ||
       ((demand.length_in + excursion_in).array() > geometry.stroke->max_length).any())) {
    sizing.status = Status::kOutsideStroke;  // no cylinder makes the stroke limits wider
    return sizing;
  }
  const double omega = 2.0 * std::numbers::pi * frequency_hz;
  const Vector6d piston_in = demand.length_in - mid_stroke_lengths(geometry, given);
  // The given cylinders' stroke (they must still make the motion base's other motions),
  // longer where the sine needs more room.
  const double given_half_stroke_in =
      given.piston_area_in2 > 0.0 ? given.total_volume_in3 / (2.0 * given.piston_area_in2) : 0.0;
  sizing.leg_stroke_in =
      std::max(given_half_stroke_in, (piston_in.cwiseAbs() + excursion_in).maxCoeff());
  sizing.leg_speed_in_s = omega * excursion_in.maxCoeff();
  sizing.leg_force_lb =
      (demand.hold_force_lb.cwiseAbs() + amplitude * omega * omega * demand.leg_force.col(dof))
          .maxCoeff();
  // The modes of a 1 in^2 piston with the chambers that hold the stroke and the dead volume:
  // with Vt = 2 A s (1 + r) every leg's stiffness is A times its stiffness at 1 in^2, so the
  // frequencies go as sqrt(A).
  const double volume_per_area = 2.0 * sizing.leg_stroke_in * (1.0 + dead_volume_ratio);
  HydraulicParameters unit = given;
  unit.piston_area_in2 = 1.0;
  unit.total_volume_in3 = volume_per_area;
  const OilColumnModes unit_modes = oil_column_modes(geometry, mass, unit, pose);
  if (unit_modes.status != Status::kOk) {
    sizing.status = unit_modes.status;
    return sizing;
  }
  const double area_for_modes = std::pow(mode_ratio * frequency_hz / unit_modes.frequency_hz(0), 2);
  const double area_for_force =
      sizing.leg_force_lb / (kSizingLoadPressureShare * given.supply_pressure_psi);
  HydraulicParameters& sized = sizing.hydraulic;
  sizing.area_bound = area_for_modes >= area_for_force ? AreaBound::kOilColumn : AreaBound::kForce;
  sized.piston_area_in2 = std::max(area_for_modes, area_for_force);
  sized.total_volume_in3 = sized.piston_area_in2 * volume_per_area;
  sizing.dead_volume_in3 =
      sized.total_volume_in3 - 2.0 * sized.piston_area_in2 * sizing.leg_stroke_in;
  sized.supply_pressure_psi =
      sizing.leg_force_lb / (kSizingLoadPressureShare * sized.piston_area_in2);
  // The valve passes the leg's speed with the drop the peak load pressure leaves it.
  sized.valve_gain = sized.piston_area_in2 * sizing.leg_speed_in_s /
                     std::sqrt((1.0 - kSizingLoadPressureShare) * sized.supply_pressure_psi);
  sized.force_limit_lb = std::max(given.force_limit_lb, sizing.leg_force_lb);
  const OilColumnModes modes = oil_column_modes(geometry, mass, sized, pose);
  sizing.status = modes.status;
  sizing.lowest_mode_hz = modes.frequency_hz(0);
  return sizing;
}

}  // namespace tmbs
