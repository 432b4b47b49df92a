#pragma once
// The menu's singular-S screen (option 4 where S has no inverse), checked line by line: the
// whole of each line, so that a field's width (the E10.3 of the condition numbers, whose
// leading blank is part of the field) is checked too, and not only a prefix.

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace tmbs::testing {

/// The lines of the text from the first one starting with `start`, `count` of them.
inline std::vector<std::string> lines_from(const std::string& text, const std::string& start,
                                           std::size_t count) {
  std::istringstream stream(text);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(stream, line)) {
    if (lines.empty() && line.rfind(start, 0) != 0) {
      continue;
    }
    lines.push_back(line);
    if (lines.size() == count) {
      break;
    }
  }
  return lines;
}

/// Checks the four lines of the singular-S screen and returns the condition number printed
/// (0 when the screen is not there). A positive E10.3 field is " 0.ddd" "E+dd": ten characters,
/// the first a blank.
inline double expect_singular_s_screen(const std::string& out) {
  const std::vector<std::string> lines = lines_from(out, " THE S MATRIX IS SINGULAR", 4);
  EXPECT_EQ(lines.size(), 4U) << out;
  if (lines.size() != 4) {
    return 0.0;
  }
  const std::regex first(
      R"( THE S MATRIX IS SINGULAR AT THIS POSE \(condition number ( 0\.\d{3}E\+\d{2}), reciprocal)");
  const std::regex second(
      R"( condition estimate ( 0\.\d{3}E[+-]\d{2}) below the limit  0\.100E-11\):)");
  std::smatch condition;
  std::smatch reciprocal;
  EXPECT_TRUE(std::regex_match(lines[0], condition, first)) << "[" << lines[0] << "]";
  EXPECT_TRUE(std::regex_match(lines[1], reciprocal, second)) << "[" << lines[1] << "]";
  EXPECT_EQ(lines[2], " the platform cannot be held or moved in every direction here, so there is");
  EXPECT_EQ(lines[3], " no S inverse, no D matrix and no rates. Back to the main menu.");
  if (condition.size() < 2 || reciprocal.size() < 2) {
    return 0.0;
  }
  // The reciprocal condition estimate is below the limit, and the condition number is then
  // above its inverse (the estimate is within a factor of the dimension of the truth: 6).
  const double rcond = std::strtod(reciprocal[1].str().c_str(), nullptr);
  const double cond = std::strtod(condition[1].str().c_str(), nullptr);
  EXPECT_LT(rcond, 1e-12);
  EXPECT_GT(cond, 1e12 / 6.0);
  return cond;
}

}  // namespace tmbs::testing
