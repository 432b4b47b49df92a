#pragma once
/// \file
/// The TMBS geometry (subroutine CONFIG) and mass properties (program PARAMETERS).

#include <optional>

#include <Eigen/Core>

#include "tmbs/model/notation.hpp"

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
/// A pair is given by the half angle between its joints (DELB, DELP), as CONFIG gives it, or by
/// half the distance between them, whose half angle is asin(half spacing / radius).
struct ConfigParameters {
  double base_radius;               // RB [in]
  double platform_radius;           // RP [in]
  double base_half_spacing;         // half the distance between a pair of base joints [in]
                                    // (used when base_half_angle_deg is not given)
  double platform_half_spacing;     // half the distance between a pair of platform joints [in]
                                    // (used when platform_half_angle_deg is not given)
  double base_start_angle_deg;      // ANGLE of the first base pair [deg]
  double platform_start_angle_deg;  // ANGLE of the first platform pair [deg]
  double hgt;                       // [in]
  double dneutral;                  // [in]
  std::optional<double> base_half_angle_deg;      // DELB: half the angle of a base pair [deg]
  std::optional<double> platform_half_angle_deg;  // DELP: half the angle of a platform pair [deg]
};

/// CONFIG's parameters of the report's TMBS as the listing has them: RB 125, RP 100, and the
/// literal half angles DELB = 4.1288687 deg and DELP = 5.1636072 deg (its comments say
/// SIN-1(9/125) and SIN-1(9/100), which are 4.12886872 and 5.16360709 deg: the literals put
/// the joints 4.6e-8 in (base) and 1.9e-7 in (platform) from a 9 in half spacing). The half
/// spacings, 9 in, are kept for reference; the half angles decide.
ConfigParameters tmbs_config_parameters();

/// Joint geometry built from CONFIG's parameters (report section 5.1, Table 1). With a half
/// angle, a pair's joints are R (DCOSD(ANGLE -+ DELTA), DSIND(ANGLE -+ DELTA), 0) as CONFIG
/// computes them (cos_degrees, sin_degrees); with a half spacing only, the half angle is
/// asin(half spacing / radius) in radians and the joints R (cos, sin) of ANGLE in radians -+ it.
Geometry make_geometry(const ConfigParameters& parameters);

/// The report's TMBS geometry: CONFIG with the literal DELB and DELP, HGT = 153.73 - 28 and
/// DNEUTRAL = 160.0033.
Geometry tmbs_geometry();

/// cos(x deg) as CONFIG's DCOSD computes it: the angle reduced to [0, 45] deg in degrees (fmod
/// by 360 and exact folds, so that mirrored angles give mirrored values to the bit; integer
/// multiples of 30 deg give the exact values), then converted to radians with pi/180 in two
/// parts and one rounding. The same bits as gfortran's DCOSD (-fdec-math).
double cos_degrees(double x_deg);

/// sin(x deg) as CONFIG's DSIND computes it (see cos_degrees).
double sin_degrees(double x_deg);

/// The report's mass properties: I = (59000, 59000, 118000), RMASS 468.75 (menu) and
/// 192 (dynamics), gravity 32.2 * 12.
MassProperties tmbs_mass_properties();

}  // namespace tmbs
