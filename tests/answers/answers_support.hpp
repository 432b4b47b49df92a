#pragma once
// What the tests of this folder share: generated motions and poses as CSV, numbers written in
// shortest round-trip form (so that a limit set from a printed value is that value exactly),
// and comparisons of two CSV tables column by column.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace tmbs::cli::testing {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// A number as tmbs reads it back exactly (fmt writes the shortest round-trip form).
inline std::string shortest(double value) { return fmt::format("{}", value); }

/// A smooth motion of `rows` samples 0.01 s apart: every degree of freedom a sine of its own
/// frequency and phase (seeded), angles within +/-0.2 rad and offsets within +/-8 in.
struct Motion {
  std::vector<double> time_s;
  std::vector<std::array<double, 6>> pose;  // EUx, EUy, EUz [rad], X, Y, Z [in]
};

inline Motion generated_motion(std::size_t rows, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(0.2, 1.0);
  std::array<double, 6> amplitude{};
  std::array<double, 6> frequency{};
  std::array<double, 6> phase{};
  for (std::size_t k = 0; k < 6; ++k) {
    amplitude[k] = (k < 3 ? 0.2 : 8.0) * unit(generator);
    frequency[k] = 2.0 * unit(generator);
    phase[k] = 6.0 * unit(generator);
  }
  Motion motion;
  for (std::size_t n = 0; n < rows; ++n) {
    const double t = 0.01 * static_cast<double>(n);
    motion.time_s.push_back(t);
    std::array<double, 6> pose{};
    for (std::size_t k = 0; k < 6; ++k) {
      pose[k] = amplitude[k] * std::sin(2.0 * std::numbers::pi * frequency[k] * t + phase[k]);
    }
    motion.pose.push_back(pose);
  }
  return motion;
}

/// The motion as CSV: `header` for T, EUx, .., Z, and each value divided by its `per_unit`
/// (the size of the header's unit in tmbs's: 1e-3 for ms, 1/25.4 for mm, pi/180 for deg).
inline std::string motion_csv(const Motion& motion,
                              const std::array<std::string, 7>& header = {"T", "EUx", "EUy", "EUz",
                                                                          "X", "Y", "Z"},
                              const std::array<double, 7>& per_unit = {1, 1, 1, 1, 1, 1, 1}) {
  std::string text = fmt::format("{}\n", fmt::join(header, ","));
  for (std::size_t n = 0; n < motion.time_s.size(); ++n) {
    text += shortest(motion.time_s[n] / per_unit[0]);
    for (std::size_t k = 0; k < 6; ++k) {
      text += "," + shortest(motion.pose[n][k] / per_unit[k + 1]);
    }
    text += "\n";
  }
  return text;
}

/// Poses (EUx, EUy, EUz [rad], X, Y, Z [in]) as a CSV with the header `titles`, the angles
/// divided by `angle_unit` (pi/180 for degrees).
inline std::string poses_csv(const std::vector<std::array<double, 6>>& poses,
                             const std::string& titles = "EUx,EUy,EUz,X,Y,Z",
                             double angle_unit = 1.0) {
  std::string text = titles + "\n";
  for (const auto& pose : poses) {
    for (std::size_t k = 0; k < 6; ++k) {
      text += (k == 0 ? "" : ",") + shortest(k < 3 ? pose[k] / angle_unit : pose[k]);
    }
    text += "\n";
  }
  return text;
}

/// Seeded poses within +/-0.3 rad and +/-10 in.
inline std::vector<std::array<double, 6>> generated_poses(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  std::uniform_real_distribution<double> offset(-10.0, 10.0);
  std::vector<std::array<double, 6>> poses(count);
  for (auto& pose : poses) {
    for (std::size_t k = 0; k < 6; ++k) {
      pose[k] = k < 3 ? angle(generator) : offset(generator);
    }
  }
  return poses;
}

/// A configuration file: the report's TMBS (data/tmbs.toml) with `from` replaced by `to` and
/// `extra` appended (a [limits] table, ...); its path.
inline std::string tmbs_config(const std::string& name, const std::string& extra,
                               const std::string& from = "", const std::string& to = "") {
  std::string text = read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) {
      text.replace(at, from.size(), to);
    }
  }
  return write_file(name, text + "\n" + extra);
}

/// Whether two numbers agree to `relative` of the larger magnitude (or `absolute` near zero).
inline bool close(double a, double b, double relative = 1e-12, double absolute = 1e-12) {
  if (std::isnan(a) || std::isnan(b)) {
    return std::isnan(a) && std::isnan(b);
  }
  return std::abs(a - b) <= std::max(absolute, relative * std::max(std::abs(a), std::abs(b)));
}

/// Every numeric column of `expected` agrees with `actual` to `relative` (`absolute` near
/// zero; 1e-12 unless given), where `actual`'s angular columns ([deg], [deg/s], [deg/s^2]) are
/// first taken back to radians; words must be equal. The units of the same column must be the same
/// but for rad -> deg. `what` names the comparison in failures.
inline void expect_same_table(const CsvTable& expected, const CsvTable& actual,
                              const std::string& what, double relative = 1e-12,
                              double absolute = 1e-12) {
  ASSERT_EQ(expected.titles.size(), actual.titles.size()) << what;
  ASSERT_EQ(expected.rows.size(), actual.rows.size()) << what;
  ASSERT_FALSE(expected.rows.empty()) << what;
  for (std::size_t c = 0; c < expected.titles.size(); ++c) {
    const std::string name(column_name(expected.titles[c]));
    const std::string unit(column_unit(expected.titles[c]));
    const std::string actual_unit(column_unit(actual.titles[c]));
    ASSERT_EQ(name, std::string(column_name(actual.titles[c]))) << what;
    const bool to_degrees = unit.rfind("rad", 0) == 0 && actual_unit.rfind("deg", 0) == 0;
    if (!to_degrees) {
      EXPECT_EQ(unit, actual_unit) << what << ": " << name;
    } else {
      EXPECT_EQ(unit.substr(3), actual_unit.substr(3)) << what << ": " << name;
    }
    for (std::size_t r = 0; r < expected.rows.size(); ++r) {
      const std::string& want = expected.rows[r][c];
      const std::string& got = actual.rows[r][c];
      double a = 0.0;
      double b = 0.0;
      if (parse_number(want, a) == NumberParse::kOk && parse_number(got, b) == NumberParse::kOk) {
        // Degrees to radians and back round twice (2 ulp); the commands' results are smooth
        // functions of the angles, so they agree to round-off, far inside 1e-12.
        EXPECT_TRUE(close(a, to_degrees ? b / kDegPerRad : b, relative, absolute))
            << what << ": row " << r << ", " << name << ": " << want << " vs " << got;
      } else {
        EXPECT_EQ(want, got) << what << ": row " << r << ", " << name;
      }
    }
  }
}

}  // namespace tmbs::cli::testing
