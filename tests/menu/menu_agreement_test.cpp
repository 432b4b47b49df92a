// The menu and the batch commands give the same numbers for the same input: each number the
// menu prints in its FORTRAN format is the subcommand's exact value in that format.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

/// For every occurrence of `marker` in `text`, the `count` whitespace-separated tokens that
/// follow it.
std::vector<std::vector<std::string>> tokens_after(const std::string& text,
                                                   const std::string& marker, std::size_t count) {
  std::vector<std::vector<std::string>> found;
  for (std::size_t at = text.find(marker); at != std::string::npos;
       at = text.find(marker, at + marker.size())) {
    std::istringstream in(text.substr(at + marker.size()));
    std::vector<std::string> tokens(count);
    for (std::string& token : tokens) {
      in >> token;
    }
    found.push_back(std::move(tokens));
  }
  return found;
}

/// The first 36 numbers after the line of `title`: a printed 6x6 matrix.
std::vector<std::string> matrix_after(const std::string& text, const std::string& title) {
  std::vector<std::string> numbers;
  const std::size_t at = text.find(title);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << title;
    return numbers;
  }
  std::istringstream in(text.substr(text.find('\n', at)));
  std::string token;
  double value = 0.0;
  while (numbers.size() < 36 && in >> token) {
    if (parse_number(token, value) == NumberParse::kOk) {
      numbers.push_back(token);
    }
  }
  return numbers;
}

std::string fixed(double value, int decimals) { return fmt::format("{:.{}f}", value, decimals); }

TEST(MenuAgreement, Option1AndLengths) {
  const RunResult menu = run_tmbs("menu --no-pause", "1\n0.349,0,0\n0,0,0\n6\n");
  ASSERT_EQ(menu.status, 0) << menu.err;
  const CsvTable lengths = parse_csv(run_tmbs("lengths -f csv --pose 0.349,0,0,0,0,0").out);
  // " ACTUATOR LEG COMMAND L1 =     -23.4014    LENGTH=     136.6019"
  const auto rows = tokens_after(menu.out, "LEG COMMAND L", 5);
  ASSERT_EQ(rows.size(), 6u) << menu.out;
  for (const auto& row : rows) {
    EXPECT_EQ(row[2], fixed(lengths.number(0, "CMD" + row[0]), 4)) << "L" << row[0];  // F12.4
    EXPECT_EQ(row[4], fixed(lengths.number(0, "L" + row[0]), 4)) << "L" << row[0];
  }
}

TEST(MenuAgreement, Option1AndLengthsOnAnotherPlatform) {
  // The TMBS scaled by two, through --config before and after the subcommand.
  const std::string config = write_file(
      "scaled-menu.toml",
      "[geometry]\nhgt = 251.45999999999998\ndneutral = 320.0066\n"
      "[geometry.circles]\nbase_radius = 250.0\nplatform_radius = 200.0\n"
      "base_half_spacing = 18.0\nplatform_half_spacing = 18.0\nbase_start_angle_deg = 0.0\n"
      "platform_start_angle_deg = -60.0\n"
      "[mass]\ninertia = [59000.0, 59000.0, 118000.0]\nmass_menu = 468.75\n"
      "mass_dynamics = 192.0\ngravity = 386.4\n");
  const CsvTable lengths =
      parse_csv(run_tmbs("lengths -f csv --config " + config + " --pose 0.349,0,0,0,0,0").out);
  const std::vector<std::string> invocations = {fmt::format("menu --no-pause --config {}", config),
                                                fmt::format("--config {} menu --no-pause", config)};
  for (const std::string& arguments : invocations) {
    const RunResult menu = run_tmbs(arguments, "1\n0.349,0,0\n0,0,0\n6\n");
    ASSERT_EQ(menu.status, 0) << menu.err;
    const auto rows = tokens_after(menu.out, "LENGTH=", 1);
    ASSERT_EQ(rows.size(), 6u) << menu.out;
    const char* names[] = {"L1", "L2", "L3", "L4", "L5", "L6"};
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_EQ(rows[i][0], fixed(lengths.number(0, names[i]), 4)) << arguments;
    }
  }
  EXPECT_NEAR(lengths.number(0, "L1"), 2 * 136.6, 0.1);  // twice Table 5-2's 136.6, 1 decimal
}

TEST(MenuAgreement, Option2AndWrench) {
  const std::string forces = "16735.55,16735.55,16735.55,16735.55,16735.55,14735.55";
  const RunResult menu = run_tmbs("menu --no-pause", "2\n0.349,0,0\n0,0,0\n" + forces + "\n6\n");
  ASSERT_EQ(menu.status, 0) << menu.err;
  const CsvTable wrench =
      parse_csv(run_tmbs("wrench -f csv --pose 0.349,0,0,0,0,0 --forces " + forces).out);
  // " (PLATFORM CORDS)\n X=   118651.838436 Y= ... Z= ..."
  const auto torque = tokens_after(menu.out, "(PLATFORM CORDS)", 6);
  const auto force = tokens_after(menu.out, "(BASE CORDS)", 6);
  ASSERT_EQ(torque.size(), 1u) << menu.out;
  ASSERT_EQ(force.size(), 1u) << menu.out;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string axis(1, "XYZ"[k]);
    EXPECT_EQ(torque[0][2 * k + 1], fixed(wrench.number(0, "T" + axis), 6)) << axis;  // F15.6
    EXPECT_EQ(force[0][2 * k + 1], fixed(wrench.number(0, "F" + axis), 6)) << axis;
  }
  const auto angular = tokens_after(menu.out, "ANGACp(1,", 2);  // "1)      2.01104809"
  ASSERT_EQ(angular.size(), 3u);
  for (const auto& row : angular) {
    const std::string axis(1, "XYZ"[static_cast<std::size_t>(row[0][0] - '1')]);
    EXPECT_EQ(row[1], fixed(wrench.number(0, "ANGAC" + axis), 8)) << axis;  // F12.8
  }
}

TEST(MenuAgreement, Option3AndRates) {
  const RunResult menu =
      run_tmbs("menu --no-pause", "3\n0.349,0,0\n0,0,0\n0.01,0.02,0.03\n1,2,3\n6\n");
  ASSERT_EQ(menu.status, 0) << menu.err;
  const CsvTable rates =
      parse_csv(run_tmbs("rates -f csv --pose 0.349,0,0,0,0,0 --rates 0.01,0.02,0.03,1,2,3").out);
  const std::size_t table = menu.out.find("LINEAR POINT VELOCITIES ON PLATFORM");
  ASSERT_NE(table, std::string::npos) << menu.out;
  // " ACTUATOR(1)      3.4525         4.2970         1.7402             -2.5834"
  const auto rows = tokens_after(menu.out.substr(table, menu.out.find("HIT RETURN", table) - table),
                                 "ACTUATOR(", 5);
  ASSERT_EQ(rows.size(), 6u) << menu.out;
  for (const auto& row : rows) {
    const std::string i = row[0].substr(0, 1);
    EXPECT_EQ(row[1], fixed(rates.number(0, "SV" + i + "X"), 4)) << i;  // F12.4
    EXPECT_EQ(row[2], fixed(rates.number(0, "SV" + i + "Y"), 4)) << i;
    EXPECT_EQ(row[3], fixed(rates.number(0, "SV" + i + "Z"), 4)) << i;
    EXPECT_EQ(row[4], fixed(rates.number(0, "LD" + i), 4)) << i;
  }
}

TEST(MenuAgreement, Option4AndJacobian) {
  const RunResult menu = run_tmbs("menu --no-pause", "4\n0.349,0,0\n0,0,0\n3\n6\n");
  ASSERT_EQ(menu.status, 0) << menu.err;
  // The menu's D uses mass_menu, jacobian's the platform's mass_dynamics: made the menu's here.
  std::string config = read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
  config.replace(config.find("mass_dynamics = 192.0"), 21, "mass_dynamics = 468.75");
  const CsvTable jacobian = parse_csv(run_tmbs("jacobian -f csv --pose 0.349,0,0,0,0,0 --config " +
                                               write_file("menu-mass.toml", config))
                                          .out);
  const std::vector<std::string> S = matrix_after(menu.out, "** S MATRIX **");
  const std::vector<std::string> D = matrix_after(menu.out, "D-MATRIX");
  ASSERT_EQ(S.size(), 36u);
  ASSERT_EQ(D.size(), 36u);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const std::string index = std::to_string(i + 1) + std::to_string(j + 1);
      const auto k = static_cast<std::size_t>(6 * i + j);
      EXPECT_EQ(S[k], fixed(jacobian.number(0, "S" + index), 4)) << "S" << index;  // F9.4
      EXPECT_EQ(D[k], fixed(jacobian.number(0, "D" + index), 4)) << "D" << index;
    }
  }
}

TEST(MenuAgreement, Option5AndPose) {
  const std::string lengths =
      "136.6019114815,137.9424687235,157.9222368633,162.7489838512,186.1055703972,180.8851625398";
  const RunResult menu = run_tmbs("menu --no-pause", "5\n" + lengths + "\n2\n6*1e-9\n6\n");
  ASSERT_EQ(menu.status, 0) << menu.err;
  const CsvTable pose =
      parse_csv(run_tmbs("pose -f csv --tolerance 1e-9 --lengths " + lengths).out);
  const auto iteration = tokens_after(menu.out, "ITERATION =", 1);
  ASSERT_EQ(iteration.size(), 1u) << menu.out;
  EXPECT_EQ(std::stod(iteration[0][0]), pose.number(0, "iterations"));
  const auto w = tokens_after(menu.out, "vert-hgt", 7);  // "w=" and the six values
  ASSERT_EQ(w.size(), 1u) << menu.out;
  const char* names[] = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(w[0][k + 1], fixed(pose.number(0, names[k]), 6)) << names[k];  // F12.6
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
