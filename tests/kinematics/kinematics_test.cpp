#include "tmbs/kinematics/kinematics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "reference_kinematics.hpp"

namespace tmbs {
namespace {

struct Table52Row {
  std::array<double, 6> pose;     // EUx, EUy, EUz [rad], X, Y, Z [in]
  std::array<double, 6> lengths;  // L1..L6 [in], one decimal as printed
  int off_by_one_actuator = 0;    // an entry printed one unit too low in its last digit (1-6)
};

// Report Table 5-2, RESULTS OF FORWARD POSITION KINEMATICS. The OCR scatters the table over
// many lines and drops digits; each entry below was read from the OCR text (the last two
// columns of rows 6-11 stand in the OCR as two separate columns "158. 184. 171, i27. 183.
// 172," and "175. 184, 185. 160. 148, 168."; the last digit of some entries is lost there
// and comes from the symmetry of the row, e.g. row 3 is L1 = L6, L2 = L5, L3 = L4).
// Two entries are not the rounded value but one unit lower in the last digit, as if
// truncated: L2 = 187.3 of row 10 (exact 187.3671) and L5 = 172.9 of row 11 (exact 172.9510,
// the OCR has "172,"). Every other legible entry is the rounded value, including ones that
// truncation would print differently (146.678 -> 146.7, 157.268 -> 157.3, 179.358 -> 179.4).
const std::array<Table52Row, 11> kTable52 = {{
    {{0, 0, 0, 0, 0, 0}, {160.0, 160.0, 160.0, 160.0, 160.0, 160.0}},
    {{0.349, 0, 0, 0, 0, 0}, {136.6, 137.9, 157.9, 162.7, 186.1, 180.9}},
    {{0, 0.349, 0, 0, 0, 0}, {146.7, 147.4, 187.1, 187.1, 147.4, 146.7}},
    {{0, 0, 0.349, 0, 0, 0}, {141.2, 182.1, 141.2, 182.1, 141.2, 182.1}},
    {{0, 0, 0, 30, 0, 0}, {149.9, 179.7, 157.3, 157.3, 179.7, 149.9}},
    {{0, 0, 0, 0, 30, 0}, {148.8, 166.7, 179.4, 144.3, 158.7, 175.7}},
    {{0, 0, 0, 0, 0, 30}, {184.5, 184.5, 184.5, 184.5, 184.5, 184.5}},
    {{0.26, 0.26, 0.26, 10, 10, 10}, {119.1, 164.9, 178.5, 197.5, 171.3, 185.4}},
    {{-0.26, 0.26, 0.26, 10, 10, 10}, {151.4, 204.1, 182.6, 194.0, 127.5, 160.4}},
    {{-0.26, -0.26, -0.26, 10, 10, 10}, {203.9, 187.3, 172.5, 124.1, 183.6, 148.4}, 2},
    {{0, 0, 0, 10, 10, 10}, {160.1, 175.4, 172.4, 161.0, 172.9, 168.9}, 5},
}};

Pose pose_of(const std::array<double, 6>& values) {
  return Pose::from_vector(Vector6d(Eigen::Map<const Vector6d>(values.data())));
}

using testing::lengths_at;

TEST(ActuatorLengths, ReproduceTable52ToItsPrintedDigit) {
  const Geometry geometry = tmbs_geometry();
  for (const Table52Row& row : kTable52) {
    const Vector6d length = actuator_lengths(geometry, pose_of(row.pose));
    for (int i = 0; i < kActuatorCount; ++i) {
      // One printed decimal: the table is right if it is the rounded value, |error| <= 0.05
      // (plus 1e-9 for values that fall exactly on a rounding boundary in binary). The two
      // entries printed one unit low must lie within (printed, printed + 0.1).
      const double printed = row.lengths[static_cast<std::size_t>(i)];
      if (i + 1 == row.off_by_one_actuator) {
        EXPECT_GT(length(i), printed + 0.05);
        EXPECT_LT(length(i), printed + 0.1);
        continue;
      }
      EXPECT_NEAR(length(i), printed, 0.05 + 1e-9)
          << "Table 5-2 pose (" << pose_of(row.pose).to_vector().transpose() << "), L" << i + 1;
    }
  }
}

TEST(ActuatorLengths, NeutralLengthIs160Point00329) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d length = actuator_lengths(geometry, Pose::neutral());
  // The closed form: |(RP cos(-60+DELP) - RB cos(-DELB), ..., HGT)| with the radii of CONFIG.
  // 5e-6 is half a unit in the eighth significant digit that the spec quotes.
  for (int i = 0; i < kActuatorCount; ++i) {
    EXPECT_NEAR(length(i), 160.00329, 5e-6);
  }
  // The six are equal by the three-fold and mirror symmetry: to round-off of 160 in.
  EXPECT_LT(length.maxCoeff() - length.minCoeff(), 1e-12);
}

TEST(ActuatorState, IsConsistentWithTheFastPathAndItsOwnDefinitions) {
  const Geometry geometry = tmbs_geometry();
  for (const Pose& pose : testing::random_poses(500, testing::test_seed())) {
    const ActuatorState state = actuator_state(geometry, pose);
    // Same arithmetic on the same inputs: equal to a few ulps of the 200 in lengths.
    EXPECT_EIGEN_NEAR(state.length, actuator_lengths(geometry, pose), 1e-12);
    EXPECT_EIGEN_NEAR(
        state.length,
        lengths_at(geometry, rotation_BP(pose.euler), platform_origin_B(geometry, pose)), 1e-12);
    EXPECT_EIGEN_NEAR(state.u_BiPi_B.colwise().norm(), Eigen::RowVectorXd::Ones(6), 1e-15);
    EXPECT_EIGEN_NEAR(state.leg_command, (state.length.array() - geometry.dneutral).matrix(), 0.0);
    EXPECT_EIGEN_NEAR(state.p_BoPi_B - state.l_BiPi_B, geometry.p_BoBi_B, 1e-12);
  }
}

TEST(ActuatorLengths, TranslationStraightUpGivesTheClosedForm) {
  // At EU = 0, X = Y = 0, every actuator has the horizontal offset of the neutral pose and the
  // vertical HGT + Z: L^2 = L0^2 - HGT^2 + (HGT + Z)^2.
  const Geometry geometry = tmbs_geometry();
  const double neutral = actuator_lengths(geometry, Pose::neutral())(0);
  for (double z_in = -60.0; z_in <= 60.0; z_in += 7.5) {
    Pose pose = Pose::neutral();
    pose.offset.z() = z_in;
    const double expected = std::sqrt(neutral * neutral - geometry.hgt * geometry.hgt +
                                      (geometry.hgt + z_in) * (geometry.hgt + z_in));
    EXPECT_EIGEN_NEAR(actuator_lengths(geometry, pose), Vector6d::Constant(expected), 1e-11);
  }
}

TEST(ActuatorRates, EqualTheTimeDerivativeOfTheLengths) {
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  for (const Pose& pose : testing::random_poses(300, seed)) {
    const Eigen::Vector3d w_BP_P = testing::random_vector<3>(generator, 1.0);
    const Eigen::Vector3d v_BPo_B = testing::random_vector<3>(generator, 20.0);
    const ActuatorState state = actuator_state(geometry, pose);
    const ActuatorRates rates = actuator_rates(geometry, state, w_BP_P, v_BPo_B);
    // Move the platform along R(t) = R exp([w_P] t), p(t) = p + v t and difference the lengths.
    constexpr double kStep = 1e-5;  // [s]
    Vector6d platform_rates;
    platform_rates << w_BP_P, v_BPo_B;
    const Vector6d numeric =
        (testing::lengths_after_motion(geometry, state, platform_rates, kStep) -
         testing::lengths_after_motion(geometry, state, platform_rates, -kStep)) /
        (2 * kStep);
    // Truncation h^2/6 |L'''| with |L'''| of order |w|^3 |P| + ... ~ 1e3 gives ~2e-8;
    // round-off 200 in * eps / h ~ 4e-9. 1e-7 [in/s] bounds both.
    EXPECT_EIGEN_NEAR(rates.length_rate, numeric, 1e-7);
    // Eq 19: each swivel velocity is the velocity of a point of the rigid platform.
    for (int i = 0; i < kActuatorCount; ++i) {
      const Eigen::Vector3d expected =
          v_BPo_B + (state.R_BP * w_BP_P).cross(state.p_BoPi_B.col(i) - state.p_BoPo_B);
      EXPECT_EIGEN_NEAR(rates.v_BPi_B.col(i), expected, 1e-12);
    }
  }
}

TEST(StrokeLimits, AreCheckedOnlyWhenGiven) {
  Geometry geometry = tmbs_geometry();
  const Vector6d length = actuator_lengths(geometry, Pose::neutral());
  EXPECT_TRUE(within_stroke(geometry, length));
  geometry.stroke = StrokeLimits{150.0, 170.0};
  EXPECT_TRUE(within_stroke(geometry, length));
  geometry.stroke = StrokeLimits{161.0, 200.0};
  EXPECT_FALSE(within_stroke(geometry, length));
  geometry.stroke = StrokeLimits{100.0, 159.0};
  EXPECT_FALSE(within_stroke(geometry, length));
}

}  // namespace
}  // namespace tmbs
