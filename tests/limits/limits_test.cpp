#include "tmbs/model/limits.hpp"

#include <limits>

#include <gtest/gtest.h>

namespace tmbs {
namespace {

ActuatorLimits all_limits() {
  ActuatorLimits limits;
  limits.min_length = 130.0;
  limits.max_length = 190.0;
  limits.max_speed = 20.0;
  limits.max_acceleration = 100.0;
  limits.min_force = -5000.0;
  limits.max_force = 30000.0;
  return limits;
}

TEST(Limits, EachLimitIsFlaggedOnlyOnTheActuatorAndQuantityThatCrossesIt) {
  const ActuatorLimits limits = all_limits();
  const Vector6d length = Vector6d::Constant(160.0);
  const Vector6d rate = Vector6d::Constant(1.0);
  const Vector6d accel = Vector6d::Constant(-3.0);
  const Vector6d force = Vector6d::Constant(15000.0);
  EXPECT_FALSE(check_limits(limits, length, rate, accel, force).any());
  for (int i = 0; i < kActuatorCount; ++i) {
    struct Case {
      LimitKind kind;
      Vector6d length, rate, accel, force;
    };
    Case cases[] = {{LimitKind::kMinLength, length, rate, accel, force},
                    {LimitKind::kMaxLength, length, rate, accel, force},
                    {LimitKind::kMaxSpeed, length, rate, accel, force},
                    {LimitKind::kMaxAcceleration, length, rate, accel, force},
                    {LimitKind::kMinForce, length, rate, accel, force},
                    {LimitKind::kMaxForce, length, rate, accel, force}};
    cases[0].length(i) = 129.999;
    cases[1].length(i) = 190.001;
    cases[2].rate(i) = -20.001;  // the speed limit bounds |LD|
    cases[3].accel(i) = 100.001;
    cases[4].force(i) = -5000.001;
    cases[5].force(i) = 30000.001;
    for (const Case& c : cases) {
      const LimitViolations v = check_limits(limits, c.length, c.rate, c.accel, c.force);
      for (int a = 0; a < kActuatorCount; ++a) {
        for (int k = 0; k < kLimitKindCount; ++k) {
          const auto kind = static_cast<LimitKind>(k);
          EXPECT_EQ(v.violates(a, kind), a == i && kind == c.kind)
              << "actuator " << a + 1 << " " << limit_name(kind) << " case " << limit_name(c.kind);
        }
      }
      EXPECT_TRUE(v.violates(c.kind));
    }
  }
}

TEST(Limits, AValueOnItsLimitIsWithinAndNaNIsNot) {
  const ActuatorLimits limits = all_limits();
  Vector6d length = Vector6d::Constant(160.0);
  length(0) = 130.0;
  length(1) = 190.0;
  const Vector6d rate = Vector6d::Constant(-20.0);
  const Vector6d accel = Vector6d::Constant(100.0);
  Vector6d force = Vector6d::Constant(-5000.0);
  force(2) = 30000.0;
  EXPECT_FALSE(check_limits(limits, length, rate, accel, force).any());
  length(3) = std::numeric_limits<double>::quiet_NaN();
  const LimitViolations v = check_limits(limits, length, rate, accel, force);
  EXPECT_TRUE(v.violates(3, LimitKind::kMinLength));
  EXPECT_TRUE(v.violates(3, LimitKind::kMaxLength));
  EXPECT_FALSE(v.violates(3, LimitKind::kMaxSpeed));
}

TEST(Limits, UnsetLimitsAreNotChecked) {
  const ActuatorLimits none;
  EXPECT_TRUE(none.empty());
  const Vector6d huge = Vector6d::Constant(1e300);
  EXPECT_FALSE(check_limits(none, huge, huge, huge, -huge).any());
}

TEST(Limits, OptionsOverrideTheConfigurationLimitByLimit) {
  ActuatorLimits config = limits_from_stroke(StrokeLimits{130.0, 190.0});
  EXPECT_EQ(config.min_length, 130.0);
  EXPECT_EQ(config.max_length, 190.0);
  EXPECT_FALSE(config.max_force);
  config.max_force = 30000.0;
  ActuatorLimits options;
  options.max_length = 185.0;
  options.min_force = 0.0;
  const ActuatorLimits merged = merge_limits(config, options);
  EXPECT_EQ(merged.min_length, 130.0);
  EXPECT_EQ(merged.max_length, 185.0);
  EXPECT_EQ(merged.min_force, 0.0);
  EXPECT_EQ(merged.max_force, 30000.0);
  EXPECT_FALSE(merged.max_speed);
  EXPECT_TRUE(limits_from_stroke(std::nullopt).empty());
}

TEST(Limits, ValidationNamesTheProblem) {
  EXPECT_EQ(validate_limits(all_limits()), LimitsError::kNone);
  EXPECT_EQ(validate_limits(ActuatorLimits{}), LimitsError::kNone);
  ActuatorLimits bad = all_limits();
  bad.max_speed = std::numeric_limits<double>::infinity();
  EXPECT_EQ(validate_limits(bad), LimitsError::kNonFinite);
  bad = all_limits();
  bad.max_acceleration = 0.0;
  EXPECT_EQ(validate_limits(bad), LimitsError::kNotPositive);
  bad = all_limits();
  bad.min_length = 190.0;
  EXPECT_EQ(validate_limits(bad), LimitsError::kLengthsNotOrdered);
  bad = all_limits();
  bad.min_force = 30000.0;
  EXPECT_EQ(validate_limits(bad), LimitsError::kForcesNotOrdered);
  bad = ActuatorLimits{};
  bad.min_force = -1e5;  // a negative force (pulling) is a valid limit
  EXPECT_EQ(validate_limits(bad), LimitsError::kNone);
  EXPECT_EQ(describe(LimitsError::kForcesNotOrdered), "min_force must be below max_force");
}

TEST(Limits, NamesSpellTheConfigurationKeysAndColumns) {
  EXPECT_EQ(limit_name(LimitKind::kMaxAcceleration), "max_acceleration");
  EXPECT_EQ(limit_quantity(LimitKind::kMaxAcceleration), "LDD");
  EXPECT_EQ(limit_comparison(LimitKind::kMinForce), "<");
  EXPECT_EQ(limit_comparison(LimitKind::kMaxSpeed), ">");
}

}  // namespace
}  // namespace tmbs
