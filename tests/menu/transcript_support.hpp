#pragma once
// Support of the tests that read the golden transcripts' numbers: the transcripts' lines,
// the numbers in a line, option 5's result rows, the formats' half units.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eigen_testing.hpp"
#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/kinematics/euler.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs::transcript_testing {

// Half a unit in the last printed place of each format.
inline constexpr double kHalfUlpF12_4 = 0.5e-4;  // F12.4, F9.4
inline constexpr double kHalfUlpF9_3 = 0.5e-3;   // F9.3
inline constexpr double kHalfUlpF9_2 = 0.5e-2;   // F9.2
inline constexpr double kHalfUlpF_6 = 0.5e-6;    // the pose of option 5 (six decimals)
// Slack for the decimal-to-binary conversion of a printed value (far below any half ulp).
inline constexpr double kParseSlack = 1e-9;

inline std::vector<std::string> read_transcript(const std::string& case_name) {
  const std::string path =
      std::string(TMBS_SOURCE_DIR) + "/tests/golden/cases/" + case_name + ".out";
  std::ifstream file(path);
  EXPECT_TRUE(file.good()) << "cannot open " << path;
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) {
    lines.push_back(line);
  }
  return lines;
}

/// Every blank-separated token of a line that is a whole number.
inline std::vector<double> numbers_in(const std::string& line) {
  std::vector<double> numbers;
  std::istringstream tokens(line);
  for (std::string token; tokens >> token;) {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() + token.size() && !token.empty()) {
      numbers.push_back(value);
    }
  }
  return numbers;
}

/// The `rows` lines after each line containing `marker` that hold at least `min_numbers`
/// numbers (skipping headers and blank lines), as rows of numbers.
inline std::vector<std::vector<std::vector<double>>> blocks_after(
    const std::vector<std::string>& lines, const std::string& marker, int rows,
    std::size_t min_numbers) {
  std::vector<std::vector<std::vector<double>>> blocks;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find(marker) == std::string::npos) {
      continue;
    }
    std::vector<std::vector<double>> block;
    for (std::size_t j = i + 1; j < lines.size() && static_cast<int>(block.size()) < rows; ++j) {
      std::vector<double> numbers = numbers_in(lines[j]);
      if (numbers.size() >= min_numbers) {
        block.push_back(std::move(numbers));
      }
    }
    EXPECT_EQ(static_cast<int>(block.size()), rows) << "short block after " << marker;
    blocks.push_back(std::move(block));
  }
  return blocks;
}

/// Lines starting with `prefix` (after the leading blank), as numbers.
inline std::vector<std::vector<double>> lines_starting(const std::vector<std::string>& lines,
                                                       const std::string& prefix) {
  std::vector<std::vector<double>> rows;
  for (const std::string& line : lines) {
    if (line.rfind(prefix, 0) == 0) {
      rows.push_back(numbers_in(line.substr(prefix.size())));
    }
  }
  return rows;
}

/// The lines after the first line containing `marker`.
inline std::vector<std::string> lines_after(const std::vector<std::string>& lines,
                                            const std::string& marker) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find(marker) != std::string::npos) {
      return {lines.begin() + static_cast<std::ptrdiff_t>(i) + 1, lines.end()};
    }
  }
  ADD_FAILURE() << "no line with " << marker;
  return {};
}

/// Option 5's result rows ` w=` (the pose, VERT - HGT): the first after each ` ITERATION =`
/// (the trace's intermediate iterates print ` w=` too, with VERT).
inline std::vector<std::vector<double>> result_w_rows(const std::vector<std::string>& lines) {
  std::vector<std::vector<double>> rows;
  bool after_iteration = false;
  for (const std::string& line : lines) {
    if (line.rfind(" ITERATION =", 0) == 0) {
      after_iteration = true;
    } else if (after_iteration && line.rfind(" w= ", 0) == 0) {
      rows.push_back(numbers_in(line.substr(4)));
      after_iteration = false;
    }
  }
  return rows;
}

inline Pose pose_of(double eux, double euy, double euz, double x, double y, double z) {
  Vector6d dof;
  dof << eux, euy, euz, x, y, z;
  return Pose::from_vector(dof);
}

/// Option 1: the printed lengths and leg commands against the core, the printed actuator
/// vectors and the base joints.

}  // namespace tmbs::transcript_testing
