#pragma once
// Fixed-seed random poses for property tests. The seed is printed; TMBS_TEST_SEED overrides it.

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "tmbs/model/pose.hpp"

namespace tmbs::testing {

inline constexpr std::uint64_t kDefaultSeed = 19900601;

/// The seed of this run: TMBS_TEST_SEED if set, else kDefaultSeed; printed once per call.
inline std::uint64_t test_seed() {
  std::uint64_t seed = kDefaultSeed;
  if (const char* text = std::getenv("TMBS_TEST_SEED")) {
    seed = std::stoull(text);
  }
  std::cout << "random seed " << seed << " (set TMBS_TEST_SEED to change)\n";
  return seed;
}

/// Poses with each angle uniform in +/-max_angle_rad and each offset in +/-max_offset_in.
inline std::vector<Pose> random_poses(std::size_t count, std::uint64_t seed,
                                      double max_angle_rad = 0.35, double max_offset_in = 30.0) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> angle(-max_angle_rad, max_angle_rad);
  std::uniform_real_distribution<double> offset(-max_offset_in, max_offset_in);
  std::vector<Pose> poses;
  poses.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    Pose pose;
    pose.euler = Eigen::Vector3d(angle(generator), angle(generator), angle(generator));
    pose.offset = Eigen::Vector3d(offset(generator), offset(generator), offset(generator));
    poses.push_back(pose);
  }
  return poses;
}

/// A random vector with entries uniform in +/-magnitude.
template <int N>
Eigen::Matrix<double, N, 1> random_vector(std::mt19937_64& generator, double magnitude) {
  std::uniform_real_distribution<double> value(-magnitude, magnitude);
  Eigen::Matrix<double, N, 1> vector;
  for (int i = 0; i < N; ++i) {
    vector(i) = value(generator);
  }
  return vector;
}

}  // namespace tmbs::testing
