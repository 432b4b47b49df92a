// The golden transcript of option 4 at the singularity EUz = 90 deg (tests/golden/cases/
// option4_singular), checked against the core: its S matrix is the core's rate matrix at
// that pose to the printing's rounding, the core finds it singular, and the screen that
// follows is the singular-S screen, whole line by whole line, with no S inverse, D or rates.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "../../src/menu/listing_arithmetic.hpp"  // the menu's own SMATRIX (internal)
#include "singular_screen.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/menu/menu.hpp"  // links the menu library, whose SMATRIX this checks
#include "tmbs/model/geometry.hpp"

namespace tmbs {
namespace {

std::string read_transcript(const std::string& name) {
  std::ifstream file(std::string(TMBS_SOURCE_DIR) + "/tests/golden/cases/" + name + ".out");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(MenuSingularTranscript, OptionFourAtEuzNinetyDegreesShowsSAndTheSingularScreen) {
  const std::string out = read_transcript("option4_singular");
  ASSERT_FALSE(out.empty());
  // The six rows of S after its title: (1X, F9.4, 5(3X, F9.4)).
  std::istringstream stream(out.substr(out.find(" ** S MATRIX **")));
  std::string line;
  std::getline(stream, line);
  Matrix6d printed;
  int row = 0;
  while (row < 6 && std::getline(stream, line)) {
    if (line.empty()) {
      continue;
    }
    ASSERT_EQ(line.size(), 70U) << "[" << line << "]";
    for (int c = 0; c < 6; ++c) {
      printed(row, c) = std::stod(line.substr(1U + 12U * static_cast<std::size_t>(c), 9));
    }
    ++row;
  }
  ASSERT_EQ(row, 6);
  Pose pose = Pose::neutral();
  pose.euler.z() = std::numbers::pi / 2.0;
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const RateMatrices core =
      rate_matrices(geometry, actuator_state(geometry, pose), mass.inertia_P, mass.mass_menu);
  EXPECT_EQ(core.status, Status::kSingularMatrix);
  // Half a unit of F9.4's last digit, and a little for the parse.
  EXPECT_LE((printed - core.S).cwiseAbs().maxCoeff(), 0.5e-4 + 1e-12);
  const double condition = testing::expect_singular_s_screen(out);
  // S is singular in exact arithmetic: its condition number is that of its rounding errors, and
  // so of the order of its sums. The printed one is that of the S the menu computes (SMATRIX in
  // the listing's order, which the core does not follow) to E10.3's three digits.
  const Matrix6d menu_S =
      menu::listing::smatrix(geometry, pose, menu::listing::actuator(geometry, pose));
  // The two orders of the same sums of products agree to a few of their ulps (1e-12 relative
  // is a hundred times that and far below the printed 1e-4).
  EXPECT_LE((menu_S - core.S).cwiseAbs().maxCoeff(), 1e-12 * core.S.cwiseAbs().maxCoeff());
  const double expected = condition_number(menu_S);
  EXPECT_NEAR(condition, expected, 0.5e-3 * std::pow(10.0, std::ceil(std::log10(expected))));
  EXPECT_EQ(out.find("S INVERSE"), std::string::npos);
  EXPECT_EQ(out.find("D-MATRIX"), std::string::npos);
  EXPECT_EQ(out.find("CONTRAVES MENU"), std::string::npos);
  // Back at the main menu, whose answer 6 ends the session.
  const std::string prompt = " ENTER 1,2,3,4,5 or 6\n";
  EXPECT_EQ(out.substr(out.size() - prompt.size()), prompt);
  EXPECT_NE(out.find(prompt), out.rfind(prompt));
}

}  // namespace
}  // namespace tmbs
