#pragma once
// The cylinder, valve and force loop of data/hydraulic-example.toml, for the tests of the
// hydraulic actuator: written out here so that a test's numbers do not depend on the file.

#include "tmbs/control/servo.hpp"

namespace tmbs::testing {

/// data/hydraulic-example.toml's [actuator] table (its leakage of 0.001 in^3/(s psi) only with
/// `with_leakage`: the closed forms of the valve law and the sine envelope have none).
inline HydraulicParameters example_hydraulics(bool with_leakage = false) {
  HydraulicParameters h;
  h.piston_area_in2 = 50.0;
  h.supply_pressure_psi = 3000.0;
  h.bulk_modulus_psi = 100000.0;
  h.total_volume_in3 = 3000.0;
  h.leakage_in3_per_s_psi = with_leakage ? 0.001 : 0.0;
  h.valve_gain = 25.0;
  h.valve_bandwidth_hz = 100.0;
  h.force_gain_per_lb = 2.0e-5;
  h.force_limit_lb = 150000.0;
  return h;
}

}  // namespace tmbs::testing
