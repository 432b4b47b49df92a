#pragma once
// Support of the batch commands' tests: the report's Table 5-2, pose files, rows read back.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "cli_support.hpp"
#include "eigen_testing.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"

namespace tmbs::cli::testing {

/// Removes the scratch folder when the test program ends.
inline const struct ScratchCleanup {
  ~ScratchCleanup() {
    std::error_code ignored;
    const std::string dir = scratch_dir_path();
    if (dir != "/tmp") {
      std::filesystem::remove_all(dir, ignored);
    }
  }
} kScratchCleanup;

inline const std::array<const char*, 6> kPoseNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

/// Report Table 5-2: poses and their lengths to one decimal.
struct Table52Row {
  Vector6d pose;
  Vector6d length;
};
inline std::vector<Table52Row> table_5_2() {
  Vector6d neutral = Vector6d::Zero();
  Vector6d roll = Vector6d::Zero();
  roll(0) = 0.349;
  Vector6d heave = Vector6d::Zero();
  heave(5) = 30.0;
  Vector6d neutral_length = Vector6d::Constant(160.0);
  Vector6d roll_length;
  roll_length << 136.6, 137.9, 157.9, 162.7, 186.1, 180.9;
  return {{neutral, neutral_length}, {roll, roll_length}, {heave, Vector6d::Constant(184.5)}};
}

inline std::string csv_of(const Vector6d& values) {
  return fmt::format("{},{},{},{},{},{}", values(0), values(1), values(2), values(3), values(4),
                     values(5));
}

inline std::string pose_file(const std::vector<Vector6d>& poses) {
  std::string text = "EUx,EUy,EUz,X,Y,Z\n";
  for (const Vector6d& pose : poses) {
    text += csv_of(pose) + "\n";
  }
  return text;
}

inline Vector6d row_vector(const CsvTable& table, std::size_t row, const std::string& prefix,
                           int first = 1) {
  Vector6d values;
  for (int k = 0; k < 6; ++k) {
    values(k) = table.number(row, prefix + std::to_string(first + k));
  }
  return values;
}

inline Vector6d row_pose(const CsvTable& table, std::size_t row) {
  Vector6d pose;
  for (int k = 0; k < 6; ++k) {
    pose(k) = table.number(row, kPoseNames[static_cast<std::size_t>(k)]);
  }
  return pose;
}

inline Vector6d json_six(const nlohmann::json& row, const std::string& prefix) {
  Vector6d values;
  for (int k = 0; k < 6; ++k) {
    values(k) = row.at(prefix + std::to_string(k + 1)).get<double>();
  }
  return values;
}

}  // namespace tmbs::cli::testing
