#include "tmbs/model/validity.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs {
namespace {

Geometry geometry_with_platform_angle(double platform_start_angle_deg) {
  ConfigParameters parameters = tmbs_config_parameters();
  parameters.platform_start_angle_deg = platform_start_angle_deg;
  return make_geometry(parameters);
}

TEST(Validity, TheReportsPlatformPasses) {
  const Geometry geometry = tmbs_geometry();
  EXPECT_EQ(check_mass_properties(geometry, tmbs_mass_properties()).fault, PlatformFault::kNone);
  EXPECT_EQ(check_neutral_pose(geometry).fault, PlatformFault::kNone);
}

TEST(Validity, MassesAndMomentsMustBePositiveNormalNumbers) {
  const Geometry geometry = tmbs_geometry();
  constexpr std::array<PlatformField, 3> kMoments = {
      PlatformField::kInertiaX, PlatformField::kInertiaY, PlatformField::kInertiaZ};
  const double denormal = std::numeric_limits<double>::denorm_min() * 2000.0;  // 1e-320
  for (const double bad : {denormal, 0.0, -1.0, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    for (int k = 0; k < 3; ++k) {
      MassProperties mass = tmbs_mass_properties();
      mass.inertia_P(k) = bad;
      const PlatformCheck check = check_mass_properties(geometry, mass);
      EXPECT_EQ(check.fault, PlatformFault::kNotNormal) << bad;
      EXPECT_EQ(check.field, kMoments[static_cast<std::size_t>(k)]);
    }
    MassProperties mass = tmbs_mass_properties();
    mass.mass_dynamics = bad;
    EXPECT_EQ(check_mass_properties(geometry, mass).fault, PlatformFault::kNotNormal);
    EXPECT_EQ(check_mass_properties(geometry, mass).field, PlatformField::kMassDynamics);
    mass = tmbs_mass_properties();
    mass.mass_menu = bad;
    EXPECT_EQ(check_mass_properties(geometry, mass).field, PlatformField::kMassMenu);
  }
  MassProperties mass = tmbs_mass_properties();
  mass.gravity = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_mass_properties(geometry, mass).fault, PlatformFault::kNonFinite);
  EXPECT_EQ(check_mass_properties(geometry, mass).field, PlatformField::kGravity);
}

TEST(Validity, TheRatioOfMomentsAndMassesIsBounded) {
  const Geometry geometry = tmbs_geometry();
  // The TMBS: the largest entry is mass_menu r^2 = 468.75 * 100^2, the smallest Ix = 59000
  // (every platform joint is 100 in from Po, Table 1).
  MassProperties mass = tmbs_mass_properties();
  mass.inertia_P(2) = 1e300;
  const PlatformCheck check = check_mass_properties(geometry, mass);
  EXPECT_EQ(check.fault, PlatformFault::kMassRatio);
  // Both sides of the bound: a ratio just inside passes, just outside fails.
  const double smallest = 59000.0;
  mass = tmbs_mass_properties();
  mass.inertia_P(2) = smallest * kMaxPlatformCondition * (1.0 - 1e-9);
  EXPECT_EQ(check_mass_properties(geometry, mass).fault, PlatformFault::kNone);
  mass.inertia_P(2) = smallest * kMaxPlatformCondition * (1.0 + 1e-9);
  EXPECT_EQ(check_mass_properties(geometry, mass).fault, PlatformFault::kMassRatio);
  // A tiny mass: its m r^2 is the smallest entry.
  mass = tmbs_mass_properties();
  mass.mass_dynamics = 1e-300;
  EXPECT_EQ(check_mass_properties(geometry, mass).fault, PlatformFault::kMassRatio);
}

TEST(Validity, ANearlySingularGeometryIsRefusedAtTheNeutralPose) {
  // With the platform pairs at 30 deg from the base pairs the legs cross in a singular
  // arrangement; cond(S) grows as 1 / (30 deg - angle), a simple pole.
  const PlatformCheck near = check_neutral_pose(geometry_with_platform_angle(29.99999999));
  EXPECT_EQ(near.fault, PlatformFault::kIllConditionedAtNeutral);
  EXPECT_GT(near.value, kMaxPlatformCondition);
  EXPECT_EQ(check_neutral_pose(geometry_with_platform_angle(30.0 - 1e-3)).fault,
            PlatformFault::kNone);
  // The pole: cond * distance is constant to first order (the next term is O(distance)).
  const Geometry g2 = geometry_with_platform_angle(30.0 - 1e-2);
  const Geometry g4 = geometry_with_platform_angle(30.0 - 1e-4);
  const double c2 = condition_number(rate_matrix(g2, actuator_state(g2, Pose::neutral())));
  const double c4 = condition_number(rate_matrix(g4, actuator_state(g4, Pose::neutral())));
  // Relative agreement to 1%: the first-order term over a step of 1e-2 deg out of 60 deg.
  EXPECT_NEAR(c2 * 1e-2 / (c4 * 1e-4), 1.0, 1e-2);
  EXPECT_EQ(check_neutral_pose(g4).fault, PlatformFault::kIllConditionedAtNeutral);
}

TEST(Validity, ActuatorStateStatusCatchesEveryNonFiniteIntermediate) {
  const Geometry geometry = tmbs_geometry();
  EXPECT_EQ(actuator_state_status(actuator_state(geometry, Pose::neutral())), Status::kOk);
  // Offsets and products beyond double's range: the lengths overflow, the unit vectors become
  // zero (x / inf) or NaN; no result computed from them is a number.
  for (const double huge : {1e155, 1e200, 1e308, -1e300}) {
    for (int k = 0; k < 3; ++k) {
      Pose pose = Pose::neutral();
      pose.offset(k) = huge;
      EXPECT_EQ(actuator_state_status(actuator_state(geometry, pose)), Status::kNonFinite)
          << huge << " at " << k;
    }
  }
  Pose pose = Pose::neutral();
  pose.euler(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(actuator_state_status(actuator_state(geometry, pose)), Status::kNonFinite);
  // A platform joint on its base joint at neutral: a zero length, no unit vector.
  Geometry touching = geometry;
  touching.p_PoPi_P.col(3) = geometry.p_BoBi_B.col(3) - Eigen::Vector3d(0.0, 0.0, geometry.hgt);
  EXPECT_EQ(actuator_state_status(actuator_state(touching, Pose::neutral())), Status::kNonFinite);
  EXPECT_EQ(check_neutral_pose(touching).fault, PlatformFault::kZeroLengthAtNeutral);
}

TEST(Validity, HoldForcesAtAnOverflowingPoseOrWeightAreAStatus) {
  const Geometry geometry = tmbs_geometry();
  Pose pose = Pose::neutral();
  pose.offset.x() = 1e155;  // |L|^2 overflows: no unit vectors, no wrench matrix
  const HoldForces far = hold_forces(geometry, tmbs_mass_properties(), pose);
  EXPECT_EQ(far.status, Status::kNonFinite);
  EXPECT_EQ(far.reciprocal_condition, 0.0);  // a number for the message, not NaN
  // 1e100 in away every actuator points along X: W is singular, and its estimate a number.
  pose.offset.x() = 1e100;
  const HoldForces distant = hold_forces(geometry, tmbs_mass_properties(), pose);
  EXPECT_EQ(distant.status, Status::kSingularMatrix);
  EXPECT_FALSE(std::isnan(distant.reciprocal_condition));
  EXPECT_LT(distant.reciprocal_condition, kMinReciprocalCondition);
  MassProperties heavy = tmbs_mass_properties();
  heavy.mass_dynamics = 1e307;  // m g = 3.9e309 overflows
  EXPECT_EQ(hold_forces(geometry, heavy, Pose::neutral()).status, Status::kNonFinite);
}

}  // namespace
}  // namespace tmbs
