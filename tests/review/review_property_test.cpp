// Regression tests of a review of tmbs as a new user and as an attacker would try it: the property
// that no row marked ok holds a non-finite number. Each runs the built executable through the shell
// (review_support.hpp). A test named DISABLED_ documents a finding whose fix has not landed yet
// (run it with
// --gtest_also_run_disabled_tests).

#include "review_support.hpp"

namespace {

using namespace review;

// ---------------------------------------------------------------------------------------------
// Property: no command writes inf, nan or null in a row marked ok, over random input.

TEST(ReviewProperty, NoOkRowHasANonFiniteNumber) {
  std::string poses = "EUx,EUy,EUz,X,Y,Z,Q1,Q2,Q3,Q4,Q5,Q6,WX,WY,WZ,VX,VY,VZ\n";
  unsigned state = 12345U;
  const auto next = [&state] {
    state = state * 1664525U + 1013904223U;
    return state;
  };
  // Magnitudes from 1e-300 to 1e300, signs and zeros: the edges where products overflow.
  const auto value = [&next]() -> std::string {
    const unsigned r = next();
    if (r % 7U == 0U) {
      return "0";
    }
    const int exponent = static_cast<int>(next() % 601U) - 300;
    std::string text = r % 2U == 0U ? "-1.5e" : "1.5e";
    text += std::to_string(exponent);
    return text;
  };
  for (int row = 0; row < 300; ++row) {
    for (int i = 0; i < 18; ++i) {
      if (i > 0) {
        poses += ',';
      }
      poses += value();
    }
    poses += "\n";
  }
  const std::string path = write_file("random.csv", poses);
  for (const char* command : {"lengths", "wrench", "wrench --weight", "rates", "jacobian"}) {
    const RunResult run = run_tmbs(command + std::string(" -f csv --input '") + path + "'");
    EXPECT_NE(run.status, 2) << command << ": " << run.err;
    expect_ok_rows_finite(run.out, command);
    // JSON writes a non-finite number as null.
    const RunResult json = run_tmbs(command + std::string(" -f json --input '") + path + "'");
    ASSERT_TRUE(nlohmann::json::accept(json.out)) << command;
    for (const auto& row : nlohmann::json::parse(json.out)) {
      if (row.value("status", std::string()) != "ok") {
        continue;
      }
      for (const auto& [key, field] : row.items()) {
        EXPECT_FALSE(field.is_null()) << command << ": ok row with " << key << " = null";
        EXPECT_TRUE(!field.is_number() || std::isfinite(field.get<double>())) << command;
      }
    }
  }
  // The configurations at the edges of the physical range, and the commands without rows.
  for (const std::string& line :
       {std::string("mass_dynamics = 1e-300"), std::string("mass_dynamics = 1e300")}) {
    const std::string config = write_file("edge.toml", config_with("mass_dynamics = 192.0", line));
    for (const std::string& command :
         {"hold -f csv --config '" + config + "'",
          "simulate -f csv --end-time 0.05 --config '" + config + "'"}) {
      const RunResult run = run_tmbs(command);
      if (run.status != 2) {
        for (const std::string& field : split(run.out, ',')) {
          EXPECT_FALSE(is_non_finite_text(field)) << line << ": " << command;
        }
      }
    }
  }
}

}  // namespace
