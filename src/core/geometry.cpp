#include "tmbs/geometry.hpp"

#include <cmath>
#include <numbers>

namespace tmbs {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

ConfigParameters tmbs_config_parameters() {
  return ConfigParameters{
      .base_radius = 125.0,
      .platform_radius = 100.0,
      .base_half_spacing = 9.0,
      .platform_half_spacing = 9.0,
      .base_start_angle_deg = 0.0,
      .platform_start_angle_deg = -60.0,
      .hgt = 153.73 - 28.0,
      .dneutral = 160.0033,
  };
}

Geometry make_geometry(const ConfigParameters& parameters) {
  Geometry geometry{};
  // DELB = asin(9 / 125) = 4.1288687 deg and DELP = asin(9 / 100) = 5.1636072 deg in CONFIG.
  const double delta_base_rad = std::asin(parameters.base_half_spacing / parameters.base_radius);
  const double delta_platform_rad =
      std::asin(parameters.platform_half_spacing / parameters.platform_radius);
  for (int k = 0; k < 3; ++k) {
    const double base_angle_rad = radians(parameters.base_start_angle_deg - 120.0 * k);
    const double base_first_rad = base_angle_rad - delta_base_rad;
    const double base_second_rad = base_angle_rad - radians(120.0) + delta_base_rad;
    geometry.p_BoBi_B.col(2 * k) << parameters.base_radius * std::cos(base_first_rad),
        parameters.base_radius * std::sin(base_first_rad), 0.0;
    geometry.p_BoBi_B.col(2 * k + 1) << parameters.base_radius * std::cos(base_second_rad),
        parameters.base_radius * std::sin(base_second_rad), 0.0;

    const double platform_angle_rad = radians(parameters.platform_start_angle_deg - 120.0 * k);
    const double platform_first_rad = platform_angle_rad + delta_platform_rad;
    const double platform_second_rad = platform_angle_rad - delta_platform_rad;
    geometry.p_PoPi_P.col(2 * k) << parameters.platform_radius * std::cos(platform_first_rad),
        parameters.platform_radius * std::sin(platform_first_rad), 0.0;
    geometry.p_PoPi_P.col(2 * k + 1) << parameters.platform_radius * std::cos(platform_second_rad),
        parameters.platform_radius * std::sin(platform_second_rad), 0.0;
  }
  geometry.hgt = parameters.hgt;
  geometry.dneutral = parameters.dneutral;
  return geometry;
}

Geometry tmbs_geometry() { return make_geometry(tmbs_config_parameters()); }

MassProperties tmbs_mass_properties() {
  return MassProperties{
      .inertia_P = Eigen::Vector3d(59000.0, 59000.0, 118000.0),
      .mass_menu = 468.75,
      .mass_dynamics = 192.0,
      .gravity = 32.2 * 12.0,
  };
}

}  // namespace tmbs
