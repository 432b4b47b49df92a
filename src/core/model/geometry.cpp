#include "tmbs/model/geometry.hpp"

#include <cmath>
#include <numbers>

namespace tmbs {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// pi/180 in two parts: its first 21 significant bits (exact in a double with room to spare)
// and the rest, rounded. A reduced angle x in [0, 45] deg is x * high + x * low with one
// rounding (the fma), as DCOSD and DSIND convert it.
constexpr double kRadiansPerDegreeHigh = 0x1.1df46p-6;
constexpr double kRadiansPerDegreeLow = 0x1.44a53a722b83bp-27;

double reduced_radians(double x_deg) {
  return std::fma(x_deg, kRadiansPerDegreeHigh, x_deg * kRadiansPerDegreeLow);
}

// Below these |x| [deg], cos is 1 and sin is x in radians to double precision.
constexpr double kCosDegreesSmall = 0x1p-21;
constexpr double kSinDegreesSmall = 0x1p-19;

/// The multiple of 30 deg that x (in [0, 360]) is, or -1.
int multiple_of_30(double x_deg) {
  if (x_deg != std::floor(x_deg)) {
    return -1;
  }
  const int n = static_cast<int>(x_deg);
  return n % 30 == 0 ? n : -1;
}

/// A joint of CONFIG: radius (cos, sin, 0) of an angle in degrees.
Eigen::Vector3d joint_of_degrees(double radius, double angle_deg) {
  return {radius * cos_degrees(angle_deg), radius * sin_degrees(angle_deg), 0.0};
}

/// A joint of a circle whose pair half angle comes from the half spacing: radius (cos, sin, 0)
/// of an angle in radians.
Eigen::Vector3d joint_of_radians(double radius, double angle_rad) {
  return {radius * std::cos(angle_rad), radius * std::sin(angle_rad), 0.0};
}

}  // namespace

double cos_degrees(double x_deg) {
  if (!std::isfinite(x_deg)) {
    return x_deg - x_deg;  // NaN
  }
  double x = std::abs(x_deg);  // cos(-x) = cos(x)
  if (x <= kCosDegreesSmall) {
    return 1.0;
  }
  x = std::fmod(x, 360.0);
  if (const int n = multiple_of_30(x); n >= 0) {
    switch (n) {
      case 0:
      case 360:
        return 1.0;
      case 180:
        return -1.0;
      case 90:
      case 270:
        return 0.0;
      case 60:
      case 300:
        return 0.5;
      case 120:
      case 240:
        return -0.5;
      case 30:
      case 330:
        return std::sqrt(3.0) / 2.0;
      default:  // 150, 210
        return -(std::sqrt(3.0) / 2.0);
    }
  }
  // Fold [0, 360] onto [0, 45]: cos or -sin of the reduced angle, with its sign.
  bool negate = false;
  bool use_sin = false;
  if (x <= 180.0) {
    if (x <= 90.0) {
      if (x > 45.0) {
        x = 90.0 - x;
        use_sin = true;
      }
    } else {
      if (x <= 135.0) {
        x = x - 90.0;
        use_sin = true;
      } else {
        x = 180.0 - x;
      }
      negate = true;
    }
  } else if (x <= 270.0) {
    if (x <= 225.0) {
      x = x - 180.0;
    } else {
      x = 270.0 - x;
      use_sin = true;
    }
    negate = true;
  } else {
    if (x <= 315.0) {
      x = x - 270.0;
      use_sin = true;
    } else {
      x = 360.0 - x;
    }
  }
  const double r = reduced_radians(x);
  const double value = use_sin ? std::sin(r) : std::cos(r);
  return negate ? -value : value;
}

double sin_degrees(double x_deg) {
  if (!std::isfinite(x_deg)) {
    return x_deg - x_deg;  // NaN
  }
  double sign = std::copysign(1.0, x_deg);  // sin(-x) = -sin(x)
  double x = std::abs(x_deg);
  if (x < kSinDegreesSmall) {
    return reduced_radians(x_deg);
  }
  x = std::fmod(x, 360.0);
  if (const int n = multiple_of_30(x); n >= 0) {
    double value = 0.0;
    switch (n) {
      case 0:
      case 360:
        value = 0.0;
        break;
      case 180:
        value = 0.0;
        sign = -sign;  // the sign of sin's slope there, as DSIND gives it
        break;
      case 90:
        value = 1.0;
        break;
      case 270:
        value = -1.0;
        break;
      case 60:
      case 120:
        value = std::sqrt(3.0) / 2.0;
        break;
      case 240:
      case 300:
        value = -(std::sqrt(3.0) / 2.0);
        break;
      case 30:
      case 150:
        value = 0.5;
        break;
      default:  // 210, 330
        value = -0.5;
        break;
    }
    return value * sign;
  }
  // Fold [0, 360] onto [0, 45]: sin or cos of the reduced angle, with its sign.
  bool use_cos = false;
  if (x <= 180.0) {
    if (x <= 90.0) {
      if (x > 45.0) {
        x = 90.0 - x;
        use_cos = true;
      }
    } else if (x <= 135.0) {
      x = x - 90.0;
      use_cos = true;
    } else {
      x = 180.0 - x;
    }
  } else if (x <= 270.0) {
    if (x <= 225.0) {
      x = x - 180.0;
    } else {
      x = 270.0 - x;
      use_cos = true;
    }
    sign = -sign;
  } else {
    if (x <= 315.0) {
      x = x - 270.0;
      use_cos = true;
    } else {
      x = 360.0 - x;
    }
    sign = -sign;
  }
  const double r = reduced_radians(x);
  return (use_cos ? std::cos(r) : std::sin(r)) * sign;
}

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
      .base_half_angle_deg = 4.1288687,      // DELB, "SIN-1(9/125)"
      .platform_half_angle_deg = 5.1636072,  // DELP, "SIN-1(9/100)"
  };
}

Geometry make_geometry(const ConfigParameters& parameters) {
  Geometry geometry{};
  const double rb = parameters.base_radius;
  const double rp = parameters.platform_radius;
  // Without a half angle: asin(9 / 125) = 4.12886872 deg and asin(9 / 100) = 5.16360709 deg
  // for the TMBS's 9 in half spacings.
  const double delta_base_rad = std::asin(parameters.base_half_spacing / rb);
  const double delta_platform_rad = std::asin(parameters.platform_half_spacing / rp);
  // CONFIG's ANGLE, from the start angle down by 120 deg a pair (exact for whole degrees).
  double base_angle_deg = parameters.base_start_angle_deg;
  double platform_angle_deg = parameters.platform_start_angle_deg;
  for (int k = 0; k < 3; ++k) {
    if (const auto delb = parameters.base_half_angle_deg) {
      geometry.p_BoBi_B.col(2 * k) = joint_of_degrees(rb, base_angle_deg - *delb);
      geometry.p_BoBi_B.col(2 * k + 1) = joint_of_degrees(rb, base_angle_deg - 120.0 + *delb);
    } else {
      const double base_angle_rad = radians(parameters.base_start_angle_deg - 120.0 * k);
      geometry.p_BoBi_B.col(2 * k) = joint_of_radians(rb, base_angle_rad - delta_base_rad);
      geometry.p_BoBi_B.col(2 * k + 1) =
          joint_of_radians(rb, base_angle_rad - radians(120.0) + delta_base_rad);
    }
    if (const auto delp = parameters.platform_half_angle_deg) {
      geometry.p_PoPi_P.col(2 * k) = joint_of_degrees(rp, platform_angle_deg + *delp);
      geometry.p_PoPi_P.col(2 * k + 1) = joint_of_degrees(rp, platform_angle_deg - *delp);
    } else {
      const double platform_angle_rad = radians(parameters.platform_start_angle_deg - 120.0 * k);
      geometry.p_PoPi_P.col(2 * k) = joint_of_radians(rp, platform_angle_rad + delta_platform_rad);
      geometry.p_PoPi_P.col(2 * k + 1) =
          joint_of_radians(rp, platform_angle_rad - delta_platform_rad);
    }
    base_angle_deg -= 120.0;
    platform_angle_deg -= 120.0;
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
