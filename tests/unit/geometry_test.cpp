#include "tmbs/geometry.hpp"

#include <gtest/gtest.h>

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
  // Pairs (1,2) of the platform and (6,1) of the base straddle their start angles by 9 in.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR((geometry.p_PoPi_P.col(2 * k) - geometry.p_PoPi_P.col(2 * k + 1)).norm(), 18.0,
                1e-12);
    EXPECT_NEAR((geometry.p_BoBi_B.col(2 * k) - geometry.p_BoBi_B.col((2 * k + 5) % 6)).norm(),
                18.0, 1e-12);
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
