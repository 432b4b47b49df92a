// The [limits] table of the configuration file: each limit optional, validated with the key
// named, the stroke given once ([limits] or [geometry.stroke]) and shared by both.

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tmbs/config/config.hpp"

namespace tmbs::config {
namespace {

std::string tmbs_toml() {
  std::ifstream in(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ConfigLimits, NoTableMeansNoLimits) {
  const Result<Platform> platform = parse_config(tmbs_toml(), "tmbs.toml");
  ASSERT_TRUE(platform) << platform.message();
  EXPECT_TRUE(platform->limits.empty());
}

TEST(ConfigLimits, EveryKeyIsReadAndOptional) {
  const Result<Platform> platform =
      parse_config(tmbs_toml() +
                       "\n[limits]\nmin_length = 130\nmax_length = 190.5\nmax_speed = 20.0\n"
                       "max_acceleration = 100.0\nmin_force = -5000\nmax_force = 30000.0\n",
                   "limits.toml");
  ASSERT_TRUE(platform) << platform.message();
  const ActuatorLimits& limits = platform->limits;
  EXPECT_EQ(limits.min_length, 130.0);
  EXPECT_EQ(limits.max_length, 190.5);
  EXPECT_EQ(limits.max_speed, 20.0);
  EXPECT_EQ(limits.max_acceleration, 100.0);
  EXPECT_EQ(limits.min_force, -5000.0);
  EXPECT_EQ(limits.max_force, 30000.0);
  // Both lengths are the stroke the other commands check (simulate's stop, in_stroke).
  ASSERT_TRUE(platform->geometry.stroke);
  EXPECT_EQ(platform->geometry.stroke->min_length, 130.0);
  EXPECT_EQ(platform->geometry.stroke->max_length, 190.5);

  const Result<Platform> force_only =
      parse_config(tmbs_toml() + "\n[limits]\nmax_force = 30000.0\n", "force.toml");
  ASSERT_TRUE(force_only) << force_only.message();
  EXPECT_EQ(force_only->limits.max_force, 30000.0);
  EXPECT_FALSE(force_only->limits.min_force);
  EXPECT_FALSE(force_only->limits.min_length);
  EXPECT_FALSE(force_only->geometry.stroke);
}

TEST(ConfigLimits, GeometryStrokeKeepsWorking) {
  std::string text = tmbs_toml();
  text.insert(text.find("[mass]"), "[geometry.stroke]\nmin_length = 130.0\nmax_length = 190.0\n\n");
  const Result<Platform> platform = parse_config(text + "\n[limits]\nmax_speed = 12\n", "s.toml");
  ASSERT_TRUE(platform) << platform.message();
  EXPECT_EQ(platform->limits.min_length, 130.0);
  EXPECT_EQ(platform->limits.max_length, 190.0);
  EXPECT_EQ(platform->limits.max_speed, 12.0);
  const Result<Platform> both = parse_config(text + "\n[limits]\nmax_length = 185\n", "b.toml");
  ASSERT_FALSE(both);
  EXPECT_NE(both.message().find("not both"), std::string::npos) << both.message();
}

TEST(ConfigLimits, BadLimitsNameTheTableAndTheProblem) {
  const struct {
    const char* table;
    const char* message;
  } cases[] = {
      {"max_speed = -1.0\n", "must be positive"},
      {"min_force = 10.0\nmax_force = 5.0\n", "min_force must be below max_force"},
      {"min_length = 190.0\nmax_length = 130.0\n", "min_length must be below max_length"},
      {"max_force = \"big\"\n", "expected a number"},
      {"max_torque = 5.0\n", "unknown key"},
      {"max_force = nan\n", "finite"},
  };
  for (const auto& c : cases) {
    const Result<Platform> platform =
        parse_config(tmbs_toml() + "\n[limits]\n" + c.table, "bad.toml");
    ASSERT_FALSE(platform) << c.table;
    EXPECT_NE(platform.message().find(c.message), std::string::npos) << platform.message();
    EXPECT_NE(platform.message().find("limits"), std::string::npos) << platform.message();
  }
}

}  // namespace
}  // namespace tmbs::config
