#pragma once
/// \file
/// Fixed-seed inputs shared by the benchmarks: the report's TMBS geometry and random poses
/// within +/-0.35 rad and +/-30 in of neutral, with their actuator lengths.

#include <cstdint>
#include <vector>

#include "random_poses.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs::bench {

inline constexpr std::uint64_t kPoseSeed = 20261212;
inline constexpr double kMaxAngleRad = 0.35;
inline constexpr double kMaxOffsetIn = 30.0;
inline constexpr std::size_t kPoseCount = 10000;

/// `count` poses, uniform within +/-kMaxAngleRad and +/-kMaxOffsetIn on each axis (the
/// tests' generator, tests/support/random_poses.hpp, with the benchmarks' fixed seed).
inline std::vector<Pose> random_poses(std::size_t count, std::uint64_t seed = kPoseSeed) {
  return testing::random_poses(count, seed, kMaxAngleRad, kMaxOffsetIn);
}

/// The geometry, the random poses and their lengths.
struct PoseSet {
  Geometry geometry = tmbs_geometry();
  std::vector<Pose> poses = random_poses(kPoseCount);
  std::vector<Vector6d> lengths = [this] {
    std::vector<Vector6d> result;
    result.reserve(poses.size());
    for (const Pose& pose : poses) {
      result.push_back(actuator_lengths(geometry, pose));
    }
    return result;
  }();
};

/// The shared set (built on first use, outside any timed loop).
inline const PoseSet& pose_set() {
  static const PoseSet set;
  return set;
}

}  // namespace tmbs::bench
