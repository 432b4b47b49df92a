// tmbs workspace with --degrees: the pose given in degrees gives the data sheet of the same
// pose in radians, its angular rows (EUx, EUy, EUz: min, max, speed) in deg and deg/s, to
// 1e-12, and the other rows and the slices unchanged; the sheet's words say deg.

// GCC 12 warns falsely (-Wrestrict) in std::string's operator+ of a literal and a temporary
// when it inlines it here; the warning is off for this file (before <string> is included).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "answers_support.hpp"

namespace tmbs::cli::testing {
namespace {

std::string pose_option(const std::array<double, 6>& pose, double angle_scale) {
  std::string text = "--pose ";
  for (std::size_t k = 0; k < 6; ++k) {
    text += (k == 0 ? "" : ",") + shortest(k < 3 ? pose[k] * angle_scale : pose[k]);
  }
  return text;
}

TEST(DegreesSheet, WorkspaceInDegreesAgreesWithRadiansAndSaysDeg) {
  const std::string limits = "workspace --stroke 130,190 --max-speed 10 -f csv ";
  for (auto pose : generated_poses(3, 20261224)) {
    // A quarter of the generated poses (to 0.075 rad, 2.5 in): inside the 130..190 in stroke.
    for (double& value : pose) {
      value *= 0.25;
    }
    const std::string radians_pose = pose_option(pose, 1.0);
    const std::string degrees_pose = pose_option(pose, kDegPerRad);
    const RunResult radians = run_tmbs(limits + radians_pose);
    const RunResult degrees = run_tmbs(limits + "--degrees " + degrees_pose);
    ASSERT_EQ(radians.status, 0) << radians.err;
    ASSERT_EQ(degrees.status, 0) << degrees.err;
    const CsvTable rad = parse_csv(radians.out);
    const CsvTable deg = parse_csv(degrees.out);
    ASSERT_EQ(rad.titles, deg.titles);
    ASSERT_EQ(rad.rows.size(), 6U) << radians.out;
    ASSERT_EQ(deg.rows.size(), 6U) << degrees.out;
    for (std::size_t r = 0; r < rad.rows.size(); ++r) {
      const bool angle = r < 3;
      ASSERT_EQ(rad.text(r, "dof"), deg.text(r, "dof"));
      EXPECT_EQ(rad.text(r, "unit"), angle ? "rad" : "in");
      EXPECT_EQ(deg.text(r, "unit"), angle ? "deg" : "in") << degrees.out;
      EXPECT_EQ(deg.text(r, "speed_unit"), angle ? "deg/s" : "in/s") << degrees.out;
      for (const std::string name : {"min", "max", "speed"}) {
        const double expected = rad.number(r, name) * (angle ? kDegPerRad : 1.0);
        // Degrees to radians and back round twice (2 ulp); the excursions and speeds are
        // found by the same steps from the same pose to round-off: far inside 1e-12.
        EXPECT_TRUE(close(deg.number(r, name), expected))
            << rad.text(r, "dof") << " " << name << ": " << deg.text(r, name) << " vs " << expected;
      }
      for (const std::string name : {"min_limit", "max_limit", "speed_limit", "status"}) {
        EXPECT_EQ(rad.text(r, name), deg.text(r, name)) << rad.text(r, "dof") << " " << name;
      }
    }
    // The slices of the same pose: no angle in them, the same table.
    const std::string slices = "--slices --levels -5,0,5 --rays 32 --grid 5 --cells 8 ";
    const RunResult slices_rad = run_tmbs(limits + slices + radians_pose);
    const RunResult slices_deg = run_tmbs(limits + slices + "--degrees " + degrees_pose);
    ASSERT_EQ(slices_rad.status, 0) << slices_rad.err;
    ASSERT_EQ(slices_deg.status, 0) << slices_deg.err;
    // The volume and sizes come from traced boundaries: the same steps to round-off, so
    // within 1e-9 relative (the bisections stop at fixed tolerances, not at the last bit).
    expect_same_table(parse_csv(slices_rad.out), parse_csv(slices_deg.out), "slices", 1e-9, 1e-9);
  }
  // The text sheet says deg and deg/s on the angular rows.
  const RunResult text =
      run_tmbs("workspace --stroke 130,190 --max-speed 10 -f text --degrees --pose 5,0,0,0,0,0");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("EUx 5.000, EUy 0.000, EUz 0.000 deg"), std::string::npos) << text.out;
  const std::size_t roll = text.out.find("roll EUx");
  ASSERT_NE(roll, std::string::npos) << text.out;
  const std::string roll_line = text.out.substr(roll, text.out.find('\n', roll) - roll);
  // The excursion and the speed in deg and deg/s first, the SI columns (rad) after them.
  EXPECT_LT(roll_line.find(" deg "), roll_line.find(" rad ")) << roll_line;
  EXPECT_LT(roll_line.find(" deg/s "), roll_line.find(" rad/s")) << roll_line;
}

}  // namespace
}  // namespace tmbs::cli::testing
