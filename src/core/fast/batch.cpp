#include "tmbs/fast/batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "fast/sin_cos_kernel.hpp"
#include "fast/vector_clones.hpp"

namespace tmbs {
namespace {

/// Poses per block: the loops over a block run in SIMD registers.
constexpr int kBlock = 16;

/// The joint coordinates as plain arrays, component-major, for the block loops.
struct JointTable {
  double platform[3][kActuatorCount];  // p_PoPi_P [in]
  double base[3][kActuatorCount];      // p_BoBi_B [in]
  double hgt;                          // [in]
};

JointTable make_joint_table(const Geometry& geometry) {
  JointTable table{};
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < kActuatorCount; ++i) {
      table.platform[axis][i] = geometry.p_PoPi_P(axis, i);
      table.base[axis][i] = geometry.p_BoBi_B(axis, i);
    }
  }
  table.hgt = geometry.hgt;
  return table;
}

/// sin and cos of `count` angles, with the out-of-range ones fixed afterwards (inlined into
/// the clones so that it vectorises for each).
[[gnu::always_inline]] inline void sin_cos_array(const double* angle_rad, double* sin_angle,
                                                 double* cos_angle, int count) {
  for (int j = 0; j < count; ++j) {
    detail::sin_cos_reduced(angle_rad[j], sin_angle[j], cos_angle[j]);
  }
  int out_of_range = 0;
  for (int j = 0; j < count; ++j) {
    out_of_range |= static_cast<int>(!(std::abs(angle_rad[j]) <= detail::kSinCosReducedLimit));
  }
  if (out_of_range != 0) {
    for (int j = 0; j < count; ++j) {
      if (!(std::abs(angle_rad[j]) <= detail::kSinCosReducedLimit)) {
        sin_angle[j] = std::sin(angle_rad[j]);
        cos_angle[j] = std::cos(angle_rad[j]);
      }
    }
  }
}

/// sin and cos of `count` angles, a chunk at a time.
TMBS_VECTOR_CLONES
void sin_cos_chunks(const double* angle_rad, double* sin_angle, double* cos_angle,
                    std::size_t count) {
  constexpr std::size_t kChunk = 3 * kBlock;
  std::size_t start = 0;
  for (; start + kChunk <= count; start += kChunk) {
    sin_cos_array(angle_rad + start, sin_angle + start, cos_angle + start,
                  static_cast<int>(kChunk));
  }
  sin_cos_array(angle_rad + start, sin_angle + start, cos_angle + start,
                static_cast<int>(count - start));
}

/// A block of poses and their lengths, structure of arrays (the unused lanes of a short last
/// block hold the neutral pose).
struct LengthBlock {
  double angle[3 * kBlock];               // EUx of the block, then EUy, then EUz [rad]
  double offset[3][kBlock];               // X, Y, Z [in]
  double length[kActuatorCount][kBlock];  // L1..L6 [in]
};

/// The lengths of a block whose poses are filled in.
TMBS_VECTOR_CLONES
void lengths_block(const JointTable& joints, LengthBlock& block) {
  const double* angle = block.angle;
  const auto& offset = block.offset;
  auto& length = block.length;
  double sin_angle[3 * kBlock];
  double cos_angle[3 * kBlock];
  sin_cos_array(angle, sin_angle, cos_angle, 3 * kBlock);

  // R_BP = Rz Ry Rx (Eq 4), the closed form of rotation_BP, and the origin (X, Y, HGT + Z).
  double R[3][3][kBlock];
  double origin[3][kBlock];
  for (int j = 0; j < kBlock; ++j) {
    const double sx = sin_angle[j];
    const double cx = cos_angle[j];
    const double sy = sin_angle[kBlock + j];
    const double cy = cos_angle[kBlock + j];
    const double sz = sin_angle[2 * kBlock + j];
    const double cz = cos_angle[2 * kBlock + j];
    R[0][0][j] = cz * cy;
    R[0][1][j] = -sz * cx + sy * cz * sx;
    R[0][2][j] = sz * sx + sy * cz * cx;
    R[1][0][j] = cy * sz;
    R[1][1][j] = cz * cx + sz * sy * sx;
    R[1][2][j] = -cz * sx + sz * sy * cx;
    R[2][0][j] = -sy;
    R[2][1][j] = cy * sx;
    R[2][2][j] = cy * cx;
    origin[0][j] = offset[0][j];
    origin[1][j] = offset[1][j];
    origin[2][j] = joints.hgt + offset[2][j];
  }

  // Eq 6-9: L_i = R Pp_i + P_b - Bb_i and |L_i|.
  for (int i = 0; i < kActuatorCount; ++i) {
    const double px = joints.platform[0][i];
    const double py = joints.platform[1][i];
    const double pz = joints.platform[2][i];
    for (int j = 0; j < kBlock; ++j) {
      const double lx =
          R[0][0][j] * px + R[0][1][j] * py + R[0][2][j] * pz + origin[0][j] - joints.base[0][i];
      const double ly =
          R[1][0][j] * px + R[1][1][j] * py + R[1][2][j] * pz + origin[1][j] - joints.base[1][i];
      const double lz =
          R[2][0][j] * px + R[2][1][j] * py + R[2][2][j] * pz + origin[2][j] - joints.base[2][i];
      length[i][j] = std::sqrt(lx * lx + ly * ly + lz * lz);
    }
  }
}

/// The poses of a block from `pose(j, k)`, value k of the block's pose j < count.
template <typename PoseValue>
void fill_block(LengthBlock& block, int count, const PoseValue& pose) {
  for (int j = 0; j < kBlock; ++j) {
    const bool used = j < count;
    for (int axis = 0; axis < 3; ++axis) {
      block.angle[axis * kBlock + j] = used ? pose(j, axis) : 0.0;
      block.offset[axis][j] = used ? pose(j, 3 + axis) : 0.0;
    }
  }
}

}  // namespace

Status sin_cos_batch(std::span<const double> angle_rad, std::span<double> sin_angle,
                     std::span<double> cos_angle) {
  if (sin_angle.size() != angle_rad.size() || cos_angle.size() != angle_rad.size()) {
    return Status::kInvalidArgument;
  }
  sin_cos_chunks(angle_rad.data(), sin_angle.data(), cos_angle.data(), angle_rad.size());
  return Status::kOk;
}

Status actuator_lengths_batch(const Geometry& geometry, std::span<const Pose> poses,
                              std::span<Vector6d> lengths) {
  if (lengths.size() != poses.size()) {
    return Status::kInvalidArgument;
  }
  const JointTable joints = make_joint_table(geometry);
  constexpr auto kBlockSize = static_cast<std::size_t>(kBlock);
  LengthBlock block;
  for (std::size_t start = 0; start < poses.size(); start += kBlockSize) {
    const int count = static_cast<int>(std::min(kBlockSize, poses.size() - start));
    const Pose* first = poses.data() + start;
    fill_block(block, count, [first](int j, int k) {
      return k < 3 ? first[j].euler(k) : first[j].offset(k - 3);
    });
    lengths_block(joints, block);
    for (int j = 0; j < count; ++j) {
      for (int i = 0; i < kActuatorCount; ++i) {
        lengths[start + static_cast<std::size_t>(j)](i) = block.length[i][j];
      }
    }
  }
  return Status::kOk;
}

Status actuator_lengths_batch(const Geometry& geometry, const PoseRowsView& poses,
                              std::span<double> lengths) {
  if (lengths.size() != 6 * poses.count) {
    return Status::kInvalidArgument;
  }
  const JointTable joints = make_joint_table(geometry);
  constexpr auto kBlockSize = static_cast<std::size_t>(kBlock);
  LengthBlock block;
  for (std::size_t start = 0; start < poses.count; start += kBlockSize) {
    const int count = static_cast<int>(std::min(kBlockSize, poses.count - start));
    const double* first = poses.data + static_cast<std::ptrdiff_t>(start) * poses.row_stride;
    fill_block(block, count, [first, &poses](int j, int k) {
      return first[j * poses.row_stride + k * poses.column_stride];
    });
    lengths_block(joints, block);
    double* out = lengths.data() + 6 * start;
    for (int j = 0; j < count; ++j) {
      for (int i = 0; i < kActuatorCount; ++i) {
        out[6 * j + i] = block.length[i][j];
      }
    }
  }
  return Status::kOk;
}

}  // namespace tmbs
