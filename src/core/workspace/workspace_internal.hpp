#pragma once
// What the workspace's path search, data-sheet ratings and slices/volume share
// (src/core/workspace/workspace.cpp, workspace_ratings.cpp, workspace_volume.cpp); not installed.

#include <Eigen/Core>

#include "tmbs/workspace/workspace.hpp"

namespace tmbs::detail {

/// The farthest translation worth searching: beyond it no length can be within max_length.
double translation_range(const Geometry& geometry, const StrokeLimits& stroke,
                         const Eigen::Vector3d& offset);

/// cond S (Eq 35-38) at a pose.
double condition_at(const Geometry& geometry, const Pose& pose);

}  // namespace tmbs::detail
