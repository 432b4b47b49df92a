#include "tmbs/model/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "eigen_testing.hpp"

namespace tmbs {
namespace {

TEST(Geometry, ReproducesTable1ToItsPrintedDigits) {
  const Geometry geometry = tmbs_geometry();
  Matrix36d base_table;  // report Table 1, base vectors Bb_i (the OCR's -76.13 is -70.13)
  base_table << 124.68, -54.54, -70.13, -70.13, -54.54, 124.68,  //
      -9.00, -112.47, -103.47, 103.47, 112.47, 9.00,             //
      0, 0, 0, 0, 0, 0;
  Matrix36d platform_table;  // report Table 1, platform vectors Pp_i
  platform_table << 57.59, 42.00, -99.59, -99.59, 42.00, 57.59,  //
      -81.75, -90.75, -9.0, 9.0, 90.75, 81.75,                   //
      0, 0, 0, 0, 0, 0;
  // The table prints two decimals: half a unit in the last place.
  EXPECT_EIGEN_NEAR(geometry.p_BoBi_B, base_table, 0.005);
  EXPECT_EIGEN_NEAR(geometry.p_PoPi_P, platform_table, 0.005);
  EXPECT_DOUBLE_EQ(geometry.hgt, 125.73);
  EXPECT_DOUBLE_EQ(geometry.dneutral, 160.0033);
}

TEST(Geometry, JointsLieOnTheirCirclesAndPairsAreEighteenInchesApart) {
  const Geometry geometry = tmbs_geometry();
  for (int i = 0; i < kActuatorCount; ++i) {
    // A few ulps of 125 in and 100 in.
    EXPECT_NEAR(geometry.p_BoBi_B.col(i).norm(), 125.0, 1e-12);
    EXPECT_NEAR(geometry.p_PoPi_P.col(i).norm(), 100.0, 1e-12);
  }
  // Pairs (1,2) of the platform and (6,1) of the base straddle their start angles by DELP and
  // DELB, CONFIG's literals for SIN-1(9/100) and SIN-1(9/125): 2 R sin(DELTA) apart to a few
  // ulps, which is 18 in to the literals' 8 digits (18.00000037947 and 17.99999990757 in).
  for (int k = 0; k < 3; ++k) {
    const double platform_pair =
        (geometry.p_PoPi_P.col(2 * k) - geometry.p_PoPi_P.col(2 * k + 1)).norm();
    const double base_pair =
        (geometry.p_BoBi_B.col(2 * k) - geometry.p_BoBi_B.col((2 * k + 5) % 6)).norm();
    EXPECT_NEAR(platform_pair, 200.0 * sin_degrees(5.1636072), 1e-12);
    EXPECT_NEAR(base_pair, 250.0 * sin_degrees(4.1288687), 1e-12);
    EXPECT_NEAR(platform_pair, 18.0, 4e-7);
    EXPECT_NEAR(base_pair, 18.0, 1e-7);
  }
}

TEST(Geometry, HalfSpacingsGivePairsEighteenInchesApart) {
  // The other form of CONFIG's parameters: 9 in half spacings, the exact asin(9 / R).
  ConfigParameters parameters = tmbs_config_parameters();
  parameters.base_half_angle_deg.reset();
  parameters.platform_half_angle_deg.reset();
  const Geometry geometry = make_geometry(parameters);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR((geometry.p_PoPi_P.col(2 * k) - geometry.p_PoPi_P.col(2 * k + 1)).norm(), 18.0,
                1e-12);
    EXPECT_NEAR((geometry.p_BoBi_B.col(2 * k) - geometry.p_BoBi_B.col((2 * k + 5) % 6)).norm(),
                18.0, 1e-12);
  }
}

TEST(Geometry, DegreeTrigonometryIsExactAtMultiplesOf30AndMirrorsExactly) {
  EXPECT_EQ(cos_degrees(90.0), 0.0);
  EXPECT_EQ(cos_degrees(-120.0), -0.5);
  EXPECT_EQ(sin_degrees(-240.0), std::sqrt(3.0) / 2.0);
  EXPECT_EQ(sin_degrees(180.0), 0.0);
  EXPECT_EQ(cos_degrees(360.0 + 60.0), 0.5);
  // Mirrored angles give mirrored values to the bit (the reduction is in degrees, exact).
  for (const double x : {4.1288687, 55.8363928, 115.8711313, 124.1288687, 174.8363928}) {
    EXPECT_EQ(cos_degrees(-x), cos_degrees(x)) << x;
    EXPECT_EQ(sin_degrees(-x), -sin_degrees(x)) << x;
  }
  // cos and sin of the angle in radians, to the rounding of x pi / 180 (up to 2e-15 rad at
  // 720 deg): the reduction in degrees is the more accurate.
  for (double x = -720.0; x <= 720.0; x += 7.3) {
    EXPECT_NEAR(cos_degrees(x), std::cos(x * std::numbers::pi / 180.0), 4e-15) << x;
    EXPECT_NEAR(sin_degrees(x), std::sin(x * std::numbers::pi / 180.0), 4e-15) << x;
  }
}

TEST(Geometry, MassPropertiesAreThoseOfTheReport) {
  const MassProperties mass = tmbs_mass_properties();
  EXPECT_EQ(mass.inertia_P, Eigen::Vector3d(59000.0, 59000.0, 118000.0));
  EXPECT_EQ(mass.mass_menu, 468.75);
  EXPECT_EQ(mass.mass_dynamics, 192.0);
  EXPECT_DOUBLE_EQ(mass.gravity, 386.4);
}

}  // namespace
}  // namespace tmbs
