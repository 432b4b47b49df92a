#pragma once
// The menu's singular-S screen (option 4 where S has no inverse), checked line by line: the
// whole of each line, so that a field's width (the E10.3 of the condition numbers, whose
// leading blank is part of the field) is checked too, and not only a prefix.

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "text_scan.hpp"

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
  // " THE S MATRIX IS SINGULAR AT THIS POSE (condition number  0.dddE+dd, reciprocal" and
  // " condition estimate  0.dddE-dd below the limit  0.100E-11):".
  const std::string first_head = " THE S MATRIX IS SINGULAR AT THIS POSE (condition number ";
  const std::string first_tail = ", reciprocal";
  const std::string second_head = " condition estimate ";
  const std::string second_tail = " below the limit  0.100E-11):";
  const auto field = [](const std::string& line, const std::string& head, const std::string& tail,
                        std::string_view shape) -> std::optional<std::string> {
    if (line.size() != head.size() + shape.size() + tail.size() || !line.starts_with(head) ||
        !line.ends_with(tail)) {
      return std::nullopt;
    }
    std::string value = line.substr(head.size(), shape.size());
    return has_shape(value, shape) ? std::optional<std::string>(value) : std::nullopt;
  };
  const std::optional<std::string> condition =
      field(lines[0], first_head, first_tail, " 0.###E+##");
  const std::optional<std::string> reciprocal =
      field(lines[1], second_head, second_tail, " 0.###E~##");
  EXPECT_TRUE(condition.has_value()) << "[" << lines[0] << "]";
  EXPECT_TRUE(reciprocal.has_value()) << "[" << lines[1] << "]";
  EXPECT_EQ(lines[2], " the platform cannot be held or moved in every direction here, so there is");
  EXPECT_EQ(lines[3], " no S inverse, no D matrix and no rates. Back to the main menu.");
  if (!condition || !reciprocal) {
    return 0.0;
  }
  // The reciprocal condition estimate is below the limit, and the condition number is then
  // above its inverse (the estimate is within a factor of the dimension of the truth: 6).
  const double rcond = std::strtod(reciprocal->c_str(), nullptr);
  const double cond = std::strtod(condition->c_str(), nullptr);
  EXPECT_LT(rcond, 1e-12);
  EXPECT_GT(cond, 1e12 / 6.0);
  return cond;
}

}  // namespace tmbs::testing
