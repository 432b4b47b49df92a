// tmbs draw with --degrees: the pose given in degrees (by --pose, by an input column without a
// unit, by an input column headed [deg]) draws the picture of the same pose in radians, to the
// script's printed digits, and the title says deg.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "picture_support.hpp"
#include "run_tmbs.hpp"

namespace tmbs::pictures::testing {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// The gnuplot script tmbs draw hands over for `options` (kept by the stand-in), after a run
/// that succeeded.
std::string script_of(const std::string& name, const std::string& options,
                      const std::string& input = "") {
  const std::string kept = scratch_dir() + "/" + name + ".gp";
  const std::string svg = scratch_dir() + "/" + name + ".svg";
  const std::string folder = stand_in_gnuplot("gnuplot-" + name, kept);
  const RunResult run = run_shell(
      "PATH='" + folder + "':\"$PATH\" {tmbs} draw " + options + " --output '" + svg + "'", input);
  EXPECT_EQ(run.status, 0) << options << ": " << run.err;
  return read_file(kept);
}

/// The numbers of the script's datablocks, in order.
std::vector<double> block_numbers(const std::string& script) {
  std::vector<double> numbers;
  for (const Datablock& block : datablocks(script)) {
    for (const std::string& line : block.lines) {
      std::istringstream in(line);
      for (double value = 0.0; in >> value;) {
        numbers.push_back(value);
      }
    }
  }
  return numbers;
}

/// The script's title line ("set title '...'").
std::string title_of(const std::string& script) {
  const std::size_t at = script.find("set title '");
  return at == std::string::npos ? std::string() : script.substr(at, script.find('\n', at) - at);
}

void expect_same_picture(const std::string& radians, const std::string& degrees,
                         const std::string& what) {
  const std::vector<double> a = block_numbers(radians);
  const std::vector<double> b = block_numbers(degrees);
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_GT(a.size(), 40U) << what;  // the base, the platform and the actuators
  for (std::size_t k = 0; k < a.size(); ++k) {
    // The script prints six decimals: the coordinates (at most ~200 in, computed to ~1e-13
    // in either unit) agree to one unit of the last printed digit (a value on a rounding
    // boundary may round either way).
    EXPECT_LE(std::abs(a[k] - b[k]), 1.01e-6) << what << ": number " << k;
  }
  // The same pose in the title (an input's frame says its row before it).
  const std::string title = title_of(radians);
  const std::string degrees_title = title_of(degrees);
  ASSERT_NE(title.find("EUx"), std::string::npos) << title;
  ASSERT_NE(degrees_title.find("EUx"), std::string::npos) << degrees_title;
  EXPECT_EQ(title.substr(title.find("EUx")), degrees_title.substr(degrees_title.find("EUx")))
      << what;
}

TEST(DrawDegrees, APoseInDegreesDrawsThePictureOfThePoseInRadians) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  std::mt19937_64 generator(20261224);  // seeded poses within +/-0.3 rad and +/-10 in
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  std::uniform_real_distribution<double> offset(-10.0, 10.0);
  for (int trial = 0; trial < 3; ++trial) {
    std::array<double, 6> pose{};
    for (std::size_t k = 0; k < 6; ++k) {
      pose[k] = k < 3 ? angle(generator) : offset(generator);
    }
    std::string radians_text;
    std::string degrees_text;
    for (std::size_t k = 0; k < 6; ++k) {
      radians_text += fmt::format("{}{}", k == 0 ? "" : ",", pose[k]);
      degrees_text +=
          fmt::format("{}{}", k == 0 ? "" : ",", k < 3 ? pose[k] * kDegPerRad : pose[k]);
    }
    const std::string what = fmt::format("trial {} pose {}", trial, radians_text);
    const std::string radians = script_of("rad", "--pose " + radians_text);
    expect_same_picture(radians, script_of("deg", "--degrees --pose " + degrees_text), what);
    // The input's routes: a column without a unit with --degrees, and a header in [deg].
    expect_same_picture(
        radians,
        script_of("deg-input", "--degrees --input -", "EUx,EUy,EUz,X,Y,Z\n" + degrees_text + "\n"),
        what + " (--input, --degrees)");
    expect_same_picture(radians,
                        script_of("deg-header", "--input -",
                                  "EUx [deg],EUy [deg],EUz [deg],X,Y,Z\n" + degrees_text + "\n"),
                        what + " (--input, [deg])");
    // The title says degrees, with the angles in them.
    const std::string title = title_of(radians);
    EXPECT_NE(title.find(fmt::format("EUx {:.2f}", pose[0] * kDegPerRad)), std::string::npos)
        << title;
    EXPECT_NE(title.find(" deg,"), std::string::npos) << title;
  }
}

}  // namespace
}  // namespace tmbs::pictures::testing
