#pragma once
/// \file
/// The TMBS geometry (subroutine CONFIG) and mass properties (program PARAMETERS).

#include <optional>

#include <Eigen/Core>

#include "tmbs/notation.hpp"

namespace tmbs {

/// Optional actuator stroke limits.
struct StrokeLimits {
  double min_length;  // shortest allowed actuator length [in]
  double max_length;  // longest allowed actuator length [in]
};

/// Immutable joint geometry of a six-actuator platform.
struct Geometry {
  Matrix36d p_BoBi_B;  // base swivel joints, column i = actuator i+1 (BASBAS) [in]
  Matrix36d p_PoPi_P;  // platform swivel joints, column i = actuator i+1 (PLAPLA) [in]
  double hgt;          // neutral distance from the base origin to the platform origin [in]
  double dneutral;     // actuator length at the neutral pose, for leg commands [in]
  std::optional<StrokeLimits> stroke;  // actuator stroke limits, when known
};

/// Mass properties and gravity (program PARAMETERS, ACSL CONSTANT, NETFORCE).
struct MassProperties {
  Eigen::Vector3d inertia_P;  // principal moments Ix, Iy, Iz about the cg = Po [in lb s^2]
  double mass_menu;           // RMASS of the menu program, used by the D matrix [lb s^2/in]
  double mass_dynamics;       // RMASS of the dynamics program [lb s^2/in]
  double gravity;             // gravitational acceleration, along -Z of B [in/s^2]
};

/// CONFIG's parameters: joints on two circles, in pairs spaced symmetrically about start angles.
struct ConfigParameters {
  double base_radius;               // RB [in]
  double platform_radius;           // RP [in]
  double base_half_spacing;         // half the distance between a pair of base joints [in]
  double platform_half_spacing;     // half the distance between a pair of platform joints [in]
  double base_start_angle_deg;      // ANGLE of the first base pair [deg]
  double platform_start_angle_deg;  // ANGLE of the first platform pair [deg]
  double hgt;                       // [in]
  double dneutral;                  // [in]
};

/// CONFIG's parameters of the report's TMBS (RB 125, RP 100, 9 in half spacing).
ConfigParameters tmbs_config_parameters();

/// Joint geometry built from CONFIG's parameters (report section 5.1, Table 1).
Geometry make_geometry(const ConfigParameters& parameters);

/// The report's TMBS geometry: CONFIG with HGT = 153.73 - 28 and DNEUTRAL = 160.0033.
Geometry tmbs_geometry();

/// The report's mass properties: I = (59000, 59000, 118000), RMASS 468.75 (menu) and
/// 192 (dynamics), gravity 32.2 * 12.
MassProperties tmbs_mass_properties();

}  // namespace tmbs
