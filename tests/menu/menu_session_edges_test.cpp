// Whole menu sessions through run_menu at the edges: singular matrices reported in words, the
// tolerance cap, CONTRAVES (1) inverting CONTRAVES (2), arbitrary bytes, and the menu's own
// command line.

#include "menu_session_support.hpp"

namespace tmbs::menu {
namespace {

using namespace session_testing;

/// A platform whose six platform joints are all at its origin: S has no angular part and T
/// no angular columns, so both are singular everywhere.
Platform collapsed_platform() {
  Platform config = default_platform();
  config.geometry.p_PoPi_P.setZero();
  return config;
}

TEST(MenuSession, ASingularSIsReportedInWordsAndTheMenuGoesOn) {
  const Session s = run("4\n0,0,0\n0,0,0\n6\n", false, false, collapsed_platform());
  EXPECT_EQ(s.status, 0);
  EXPECT_NE(s.out.find("THE S MATRIX IS SINGULAR AT THIS POSE"), std::string::npos);
  EXPECT_EQ(count(s.out, "S INVERSE MATRIX"), 0);
  EXPECT_EQ(count(s.out, "CONTRAVES MENU"), 0);
  EXPECT_EQ(count(s.out, "ENTER 1,2,3,4,5 or 6"), 2);
}

TEST(MenuSession, ASingularTIsReportedInWordsAndTheMenuGoesOn) {
  for (const std::string mode : {"1\n5\n", "2\n6*1e-9\n"}) {
    const Session s = run("5\n6*160\n" + mode + "6\n", false, false, collapsed_platform());
    EXPECT_EQ(s.status, 0);
    // The listing's update from it is made (LUDCMP's TINY for the zero pivots), then no other.
    EXPECT_NE(s.out.find("ITERATION =     1"), std::string::npos);
    EXPECT_NE(s.out.find("THE T MATRIX IS SINGULAR at iteration 1"), std::string::npos);
    EXPECT_EQ(count(s.out, "ENTER 1,2,3,4,5 or 6"), 2);
  }
}

TEST(MenuSession, TheToleranceCapIsReported) {
  std::istringstream in("5\n6*170\n2\n6*1e-300\n6\n");
  std::ostringstream out;
  std::ostringstream err;
  MenuOptions options{.config = default_platform(), .pauses = false, .interactive = false};
  options.tolerance_iteration_cap = 3;
  EXPECT_EQ(run_menu(in, out, err, options), 0);
  EXPECT_NE(out.str().find("NOT MET IN 3 ITERATIONS"), std::string::npos);
  // A pure heave, never met to 1e-300 in three updates: each moves all six elements by more
  // than 1e-300 but the first, whose X step is exactly zero (CONFIG's joints mirror exactly
  // about the X axis; the compiled listing prints the same 17 lines), six lines each; the first
  // two iterates are the trace, the third the result.
  EXPECT_EQ(count(out.str(), " Iteration "), 3 * 6 - 1);
  EXPECT_EQ(count(out.str(), "\n w="), 2 + 1);
  EXPECT_LT(out.str().find("ITERATION ="), out.str().find("NOT MET IN 3 ITERATIONS"))
      << "the message follows the original's output";
}

/// The first `count_wanted` numbers of lines starting with `line_prefix` after the last
/// `marker` (the number after "=" when there is one).
std::vector<double> printed_numbers_after(const std::string& text, const std::string& marker,
                                          const std::string& line_prefix, int count_wanted) {
  std::vector<double> numbers;
  std::istringstream lines(text.substr(text.rfind(marker)));
  for (std::string line;
       std::getline(lines, line) && static_cast<int>(numbers.size()) < count_wanted;) {
    if (line.rfind(line_prefix, 0) == 0) {
      const std::size_t equals = line.find('=');  // " L (1) = v" or " X v RAD/SEC"
      numbers.push_back(
          std::stod(line.substr(equals == std::string::npos ? line_prefix.size() : equals + 1)));
    }
  }
  return numbers;
}

TEST(MenuSession, ContravesOneInvertsContravesTwo) {
  const std::string pose = "4\n0.1,-0.05,0.2\n5,-3,10\n";
  const Session forward = run(pose + "2\n0.01,-0.02,0.03\n1.5,-2,2.5\n3\n6\n", false);
  ASSERT_EQ(forward.status, 0);
  const std::vector<double> length_rate =
      printed_numbers_after(forward.out, "ACTUATOR RATES:", " L (", 6);
  ASSERT_EQ(length_rate.size(), 6U);
  std::string answer;
  for (double rate : length_rate) {
    answer += std::to_string(rate) + ",";
  }
  const Session back = run(pose + "1\n" + answer + "\n3\n6\n", false);
  ASSERT_EQ(back.status, 0);
  std::vector<double> rates = printed_numbers_after(back.out, "\n  RATES:", " X ", 2);
  const std::vector<double> y = printed_numbers_after(back.out, "\n  RATES:", " Y ", 2);
  const std::vector<double> z = printed_numbers_after(back.out, "\n  RATES:", " Z ", 2);
  ASSERT_EQ(rates.size(), 2U);
  ASSERT_EQ(y.size(), 2U);
  ASSERT_EQ(z.size(), 2U);
  const double printed[6] = {rates[0], y[0], z[0], rates[1], y[1], z[1]};
  const double given[6] = {0.01, -0.02, 0.03, 1.5, -2, 2.5};
  // The actuator rates went through F9.2 (half a unit 0.005 each), so a degree rate may be
  // off by 0.005 times the absolute row sum of S^-1, plus half a unit of F9.3.
  const Platform config = default_platform();
  Vector6d dof;
  dof << 0.1, -0.05, 0.2, 5, -3, 10;
  const RateMatrices m =
      rate_matrices(config.geometry, actuator_state(config.geometry, Pose::from_vector(dof)),
                    config.mass.inertia_P, config.mass.mass_menu);
  ASSERT_EQ(m.status, Status::kOk);
  for (int k = 0; k < 6; ++k) {
    const double tolerance = 0.005 * m.S_inv.row(k).cwiseAbs().sum() + 0.0005 + 1e-9;
    EXPECT_NEAR(printed[k], given[k], tolerance) << "rate " << k;
  }
}

TEST(MenuSession, ArbitraryBytesAlwaysEndWithStatus0Or2) {
  // Random byte strings biased toward the menu's own vocabulary; a fixed seed, printed.
  constexpr unsigned kSeed = 4242;
  std::mt19937 random(kSeed);
  const std::string vocabulary = "0123456789012345,,, //**\n\n\n.eEdD+-x\t\r";
  std::uniform_int_distribution<int> length(0, 300);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> pick(0, vocabulary.size() - 1);
  std::bernoulli_distribution from_vocabulary(0.9);
  for (int trial = 0; trial < 300; ++trial) {
    std::string input;
    const int n = length(random);
    for (int k = 0; k < n; ++k) {
      input += from_vocabulary(random) ? vocabulary[pick(random)] : static_cast<char>(byte(random));
    }
    for (const bool interactive : {false, true}) {
      const Session s = run(input, interactive, trial % 2 == 0);
      EXPECT_TRUE(s.status == 0 || s.status == 2)
          << "seed " << kSeed << " trial " << trial << " status " << s.status;
      EXPECT_EQ(s.err.find("internal error"), std::string::npos) << s.err;
    }
  }
}

TEST(MenuCommandLine, HelpVersionAndTheDefaultMenu) {
  const std::string tmbs = TMBS_EXECUTABLE;
  const std::string dir = ::testing::TempDir();
  auto shell = [&](const std::string& arguments, const std::string& input) {
    const std::string in_path = dir + "/tmbs_cli_in.txt";
    const std::string out_path = dir + "/tmbs_cli_out.txt";
    std::ofstream(in_path) << input;
    const int status = std::system(
        ("'" + tmbs + "' " + arguments + " < '" + in_path + "' > '" + out_path + "' 2>&1").c_str());
    std::ifstream file(out_path);
    std::stringstream text;
    text << file.rdbuf();
    return std::make_pair(WEXITSTATUS(status), text.str());
  };
  const auto [version_status, version] = shell("--version", "");
  EXPECT_EQ(version_status, 0);
  EXPECT_EQ(version.rfind("tmbs ", 0), 0U) << version;
  const auto [help_status, help] = shell("--help", "");
  EXPECT_EQ(help_status, 0);
  EXPECT_NE(help.find("menu"), std::string::npos) << help;
  const auto [menu_help_status, menu_help] = shell("menu --help", "");
  EXPECT_EQ(menu_help_status, 0);
  EXPECT_NE(menu_help.find("--no-pause"), std::string::npos) << menu_help;
  // `tmbs` alone is the menu, with its pauses.
  const auto [plain_status, plain] = shell("", "\n\n\n\n6\n");
  EXPECT_EQ(plain_status, 0);
  EXPECT_EQ(count(plain, "HIT RETURN TO CONTINUE") + count(plain, "Hit Return To Continue"), 4);
  EXPECT_EQ(count(plain, "PLAY MENU"), 1);
  const auto [bad_status, bad] = shell("menu", "\n\n\n\nseven\n");
  EXPECT_EQ(bad_status, 2);
  EXPECT_NE(bad.find("tmbs: line 5: expected an integer for the menu choice, got \"seven\""),
            std::string::npos);
}

}  // namespace
}  // namespace tmbs::menu
