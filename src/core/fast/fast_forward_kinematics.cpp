#include "tmbs/fast/fast_forward_kinematics.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <Eigen/LU>

// The lane vectors (here and in the sin/cos kernel, hence before its header) are passed only
// to functions that are always inlined, so no call ever uses the ABI that GCC warns about.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include "fast/sin_cos_kernel.hpp"
#include "fast/vector_clones.hpp"

namespace tmbs {
namespace {

constexpr int kN = kActuatorCount;

// Eight doubles of which lanes 0-5 are the six actuators (rows of T) and lanes 6, 7 are kept
// exactly zero; one AVX-512 register, two AVX or four SSE2 registers.
using Lanes = double __attribute__((vector_size(64)));
using LaneBits = std::int64_t __attribute__((vector_size(64)));

constexpr LaneBits kActuatorLanes = {-1, -1, -1, -1, -1, -1, 0, 0};
constexpr std::int64_t kAbsMask = 0x7fffffffffffffff;

[[gnu::always_inline]] inline Lanes actuator_lanes_only(const Lanes& value) {
  return std::bit_cast<Lanes>(std::bit_cast<LaneBits>(value) & kActuatorLanes);
}
[[gnu::always_inline]] inline Lanes lane_abs(const Lanes& value) {
  return std::bit_cast<Lanes>(std::bit_cast<LaneBits>(value) & kAbsMask);
}
/// Lanes 0, 2, 4, 6 of a then of b plus lanes 1, 3, 5, 7 of a then of b: the sums of adjacent
/// pairs of lanes of two vectors.
[[gnu::always_inline]] inline Lanes pair_sums(const Lanes& a, const Lanes& b) {
  return __builtin_shufflevector(a, b, 0, 2, 4, 6, 8, 10, 12, 14) +
         __builtin_shufflevector(a, b, 1, 3, 5, 7, 9, 11, 13, 15);
}

/// The largest sum of lanes 0-5 of six nonnegative columns (a loop of std::max from 0), each
/// sum ((v0 + v1) + (v2 + v3)) + (v4 + v5), made for all six at once by a transposition (three
/// levels of pair sums) rather than one horizontal sum a column: the pairs (0 1) (2 3) (4 5)
/// (6 7), then ((0 1) (2 3)) and ((4 5) (6 7)), where (6 7) is an exact zero (lanes 6 and 7
/// are cleared), then their sum.
[[gnu::always_inline]] inline double largest_column_sum(const Lanes (&column)[kActuatorCount]) {
  Lanes c[kActuatorCount];
  for (int j = 0; j < kActuatorCount; ++j) {
    c[j] = std::bit_cast<Lanes>(std::bit_cast<LaneBits>(column[j]) & kActuatorLanes);
  }
  const Lanes quads = pair_sums(pair_sums(c[0], c[1]), pair_sums(c[2], c[3]));
  const Lanes last = pair_sums(c[4], c[5]);
  const Lanes sums = pair_sums(quads, pair_sums(last, last));  // lane j: column j (j < 6)
  double largest = 0.0;
  for (int j = 0; j < kActuatorCount; ++j) {
    largest = std::max(largest, sums[j]);
  }
  return largest;
}

/// The joints, one actuator per lane.
struct JointLanes {
  Lanes platform[3];  // p_PoPi_P [in]
  Lanes base[3];      // p_BoBi_B [in]
};

/// The x, y and z rows of a column-major 3x6 matrix (m = x0 y0 z0 x1 ... z5) as lanes, lanes 6
/// and 7 zero: three vector loads and a shuffle or two a row, inlined into the vector clone.
[[gnu::always_inline]] inline void rows_as_lanes(const double* m, Lanes (&row)[3]) {
  Lanes a;  // m0..m7
  Lanes b;  // m8..m15
  Lanes c;  // m10..m17
  std::memcpy(&a, m, sizeof a);
  std::memcpy(&b, m + 8, sizeof b);
  std::memcpy(&c, m + 10, sizeof c);
  row[0] = actuator_lanes_only(__builtin_shufflevector(a, b, 0, 3, 6, 9, 12, 15, 0, 0));
  row[1] = actuator_lanes_only(__builtin_shufflevector(a, c, 1, 4, 7, 8, 11, 14, 0, 0));
  const Lanes z_high = __builtin_shufflevector(b, c, 0, 3, 6, 15, 0, 0, 0, 0);  // m8 m11 m14 m17
  row[2] = actuator_lanes_only(__builtin_shufflevector(a, z_high, 2, 5, 8, 9, 10, 11, 0, 0));
}

[[gnu::always_inline]] inline JointLanes make_joint_lanes(const Geometry& geometry) {
  static_assert(Matrix36d::RowsAtCompileTime == 3 && !Matrix36d::IsRowMajor);
  JointLanes joints;
  rows_as_lanes(geometry.p_PoPi_P.data(), joints.platform);
  rows_as_lanes(geometry.p_BoBi_B.data(), joints.base);
  return joints;
}

/// The Newton system at w: residuals F (Eq 52) and the columns of T = dF/dw (Eq 53-76), from
/// one evaluation of the sines and cosines, the rotation and the actuator vectors.
struct NewtonSystem {
  Lanes T[kN];  // column j of T: lane i = dF_i/dw_j
  Lanes F;      // |L_i|^2 - L_i^2 [in^2]
};

using detail::Lanes4;

/// The sines and cosines of the three angles of w (detail::sin_cos_angles).
[[gnu::always_inline]] inline void sin_cos(const Vector6d& w, Lanes4& sin_angle,
                                           Lanes4& cos_angle) {
  detail::sin_cos_angles(w(0), w(1), w(2), sin_angle, cos_angle);
}

/// Fills F, and T when `with_jacobian`, at w = (EUx, EUy, EUz, X, Y, VERT).
[[gnu::always_inline]] inline void evaluate(const JointLanes& joints, const Vector6d& w,
                                            const Lanes& length_squared, bool with_jacobian,
                                            NewtonSystem& system) {
  Lanes4 s;
  Lanes4 c;
  sin_cos(w, s, c);
  const double sz = s[2];
  const double cz = c[2];
  // R_BP = Rz Ry Rx (Eq 4), as rotation_BP.
  const detail::RotationEntries rotation = detail::rotation_from_sin_cos(s, c);
  const auto& R = rotation.r;
  const Lanes& px = joints.platform[0];
  const Lanes& py = joints.platform[1];
  const Lanes& pz = joints.platform[2];
  // q_i = R Pp_i, L_i = q_i + P_b - Bb_i (Eq 46).
  const Lanes qx = R[0][0] * px + R[0][1] * py + R[0][2] * pz;
  const Lanes qy = R[1][0] * px + R[1][1] * py + R[1][2] * pz;
  const Lanes qz = R[2][0] * px + R[2][1] * py + R[2][2] * pz;
  const Lanes lx = qx + w(3) - joints.base[0];
  const Lanes ly = qy + w(4) - joints.base[1];
  const Lanes lz = qz + w(5) - joints.base[2];
  system.F = actuator_lanes_only((lx * lx + ly * ly + lz * lz) - length_squared);
  if (!with_jacobian) {
    return;
  }
  // dR/dEUx Pp = R Mx Pp = R (0, -pz, py); dR/dEUy Pp = (Rz My Rz^T) q = (cz qz, sz qz,
  // -(sz qy + cz qx)); dR/dEUz Pp = Mz q = (-qy, qx, 0) (Eq 62-69).
  const Lanes ax = R[0][2] * py - R[0][1] * pz;
  const Lanes ay = R[1][2] * py - R[1][1] * pz;
  const Lanes az = R[2][2] * py - R[2][1] * pz;
  system.T[0] = actuator_lanes_only(2.0 * (lx * ax + ly * ay + lz * az));
  system.T[1] =
      actuator_lanes_only(2.0 * (lx * (cz * qz) + ly * (sz * qz) - lz * (sz * qy + cz * qx)));
  system.T[2] = actuator_lanes_only(2.0 * (ly * qx - lx * qy));
  system.T[3] = actuator_lanes_only(2.0 * lx);
  system.T[4] = actuator_lanes_only(2.0 * ly);
  system.T[5] = actuator_lanes_only(2.0 * lz);
}

/// Gauss-Jordan elimination of T with partial pivoting (the pivots of Eigen's PartialPivLU),
/// carrying the identity along: E T = the pivots placed by the pivot lanes, so that
/// T^-1 = (row k of E at lane pivot_lane[k]) / pivot[k].
struct Elimination {
  int pivot_lane[kN];   // the actuator lane whose row is eliminated at stage k
  double pivot[kN];     // its pivot
  Lanes pivot_lanes;    // pivot[k] at lane pivot_lane[k]; 1 at lanes 6, 7 (one division each)
  Lanes E[kN];          // column j of E
  Lanes T[kN];          // the columns of the T eliminated
  double T_norm;        // |T|_1
  double inverse_norm;  // |T^-1|_1, exact up to round-off
  bool valid = false;   // whether the above describe a regular T
};

/// The elimination, with partial pivoting: at stage k the pivot is the largest |T(i, k)| of
/// the lanes not yet used (the first of equals). False when a column has no nonzero pivot.
[[gnu::always_inline]] inline bool eliminate(const NewtonSystem& system, Elimination& e) {
  e.valid = false;
  Lanes T[kN];
  Lanes magnitude[kN];
  for (int j = 0; j < kN; ++j) {
    T[j] = system.T[j];
    e.T[j] = system.T[j];
    magnitude[j] = lane_abs(T[j]);
    e.E[j] = Lanes{};
    e.E[j][j] = 1.0;
  }
  e.T_norm = largest_column_sum(magnitude);
  unsigned used = 0;  // bit i: lane i has been a pivot
  for (int k = 0; k < kN; ++k) {
    int pivot_lane = -1;
    double pivot_abs = 0.0;
    for (int i = 0; i < kN; ++i) {
      if (((used >> i) & 1U) == 0U && std::abs(T[k][i]) > pivot_abs) {
        pivot_lane = i;
        pivot_abs = std::abs(T[k][i]);
      }
    }
    if (pivot_lane < 0) {  // a zero (or NaN) column left: singular
      return false;
    }
    used |= 1U << pivot_lane;
    const double pivot = T[k][pivot_lane];
    Lanes multiplier = T[k] / pivot;
    multiplier[pivot_lane] = 0.0;
    for (int j = k + 1; j < kN; ++j) {
      T[j] -= multiplier * T[j][pivot_lane];
    }
    for (int j = 0; j < kN; ++j) {
      e.E[j] -= multiplier * e.E[j][pivot_lane];
    }
    e.pivot_lane[k] = pivot_lane;
    e.pivot[k] = pivot;
  }
  e.pivot_lanes = Lanes{0, 0, 0, 0, 0, 0, 1.0, 1.0};
  for (int k = 0; k < kN; ++k) {
    e.pivot_lanes[e.pivot_lane[k]] = e.pivot[k];
  }
  // Lane-wise, so each lane is the same correctly rounded quotient as a scalar division.
  const Lanes inverse_pivot_abs = 1.0 / lane_abs(e.pivot_lanes);
  for (int j = 0; j < kN; ++j) {
    magnitude[j] = lane_abs(e.E[j]) * inverse_pivot_abs;
  }
  e.inverse_norm = largest_column_sum(magnitude);
  e.valid = std::isfinite(e.inverse_norm) && std::isfinite(e.T_norm);
  return true;
}

/// |T_now - T_e|_1 between the T of `system` and the T eliminated.
[[gnu::always_inline]] inline double change_norm(const NewtonSystem& system, const Elimination& e) {
  Lanes magnitude[kN];
  for (int j = 0; j < kN; ++j) {
    magnitude[j] = lane_abs(system.T[j] - e.T[j]);
  }
  return largest_column_sum(magnitude);
}

/// x = T^-1 b from the elimination.
[[gnu::always_inline]] inline Vector6d apply_inverse(const Elimination& e, const Lanes& b) {
  Lanes eb = e.E[0] * b[0];
  for (int j = 1; j < kN; ++j) {
    eb += e.E[j] * b[j];
  }
  // One division of the lanes: lane pivot_lane[k] is eb[pivot_lane[k]] / pivot[k], rounded
  // as the scalar quotient.
  const Lanes quotient = eb / e.pivot_lanes;
  Vector6d x;
  for (int k = 0; k < kN; ++k) {
    x(k) = quotient[e.pivot_lane[k]];
  }
  return x;
}

/// The faithful solver's decision and step, for a T the exact bound cannot clear.
bool eigen_step(const NewtonSystem& system, Vector6d& step) {
  Matrix6d T;
  Vector6d F;
  for (int i = 0; i < kN; ++i) {
    F(i) = system.F[i];
    for (int j = 0; j < kN; ++j) {
      T(i, j) = system.T[j][i];
    }
  }
  const Eigen::PartialPivLU<Matrix6d> lu(T);
  if (!(lu.rcond() >= kMinResidualJacobianRcond)) {
    return false;
  }
  step = -lu.solve(F);
  return true;
}

Vector6d residual_vector(const NewtonSystem& system) {
  Vector6d F;
  for (int i = 0; i < kN; ++i) {
    F(i) = system.F[i];
  }
  return F;
}

// A simplified (chord) update w <- w - T_e^-1 F(w) reuses the last elimination while the
// Jacobian T(w) stays close to T_e: with rho = |T_e^-1|_1 |T(w) - T_e|_1 < 1, T(w) is regular
// and |T(w)^-1|_1 <= |T_e^-1|_1 / (1 - rho) (the perturbation lemma), so its reciprocal
// condition is at least (1 - rho) / (|T(w)|_1 |T_e^-1|_1) >= (1 - rho) / ((|T_e|_1 +
// |T(w) - T_e|_1) |T_e^-1|_1) (the triangle inequality, which spares a second norm of T(w))
// -- when that clears the faithful solver's threshold the faithful solver accepts T(w) too --
// and each update contracts the error by about rho. Above kChordMaxContraction a Newton
// update (a new elimination) is made.
//
// The product of norms is not much above |T_e^-1 (T(w) - T_e)|_1 itself here: over the
// benchmarks' random poses by a factor of 2 to 4 (not cond(T)), and the first Newton step of
// a start 1 mm / 1 mrad off leaves |T_e^-1 (T(w) - T_e)|_1 at 0.14-0.2, so even the exact
// product would not allow a chord update there at a useful contraction; the norms are kept.
constexpr double kChordMaxContraction = 0.02;

}  // namespace

TMBS_VECTOR_CLONES
ForwardKinematicsResult solve_forward_kinematics_fast(const Geometry& geometry,
                                                      const Vector6d& length,
                                                      const Vector6d& initial_w,
                                                      const ForwardKinematicsOptions& options) {
  ForwardKinematicsResult result;
  result.w = initial_w;
  result.last_step.setZero();
  const bool tolerance_mode = options.mode == IterationMode::kTolerance;
  const Status argument_status = solve_argument_status(length, initial_w, options);
  if (argument_status == Status::kNonFinite) {
    result.status = Status::kNonFinite;
    result.pose = pose_from_unknowns(geometry, result.w);
    result.residual.setConstant(std::numeric_limits<double>::quiet_NaN());
    return result;
  }
  const JointLanes joints = make_joint_lanes(geometry);
  Lanes length_squared{};
  for (int i = 0; i < kN; ++i) {
    length_squared[i] = length(i) * length(i);
  }
  NewtonSystem system;
  if (argument_status == Status::kInvalidArgument) {
    result.status = Status::kInvalidArgument;
    result.pose = pose_from_unknowns(geometry, result.w);
    evaluate(joints, result.w, length_squared, false, system);
    result.residual = residual_vector(system);
    return result;
  }
  if (options.record_iterates) {
    result.iterates.reserve(static_cast<std::size_t>(
        (tolerance_mode ? options.max_iterations : options.iteration_count) + 1));
    result.iterates.push_back(result.w);
  }

  const int limit = tolerance_mode ? options.max_iterations : options.iteration_count;
  result.status = tolerance_mode ? Status::kNotConverged : Status::kOk;
  Elimination elimination;
  Vector6d elimination_w = result.w;  // where the T of `elimination` was taken
  evaluate(joints, result.w, length_squared, limit > 0, system);
  double previous_progress = std::numeric_limits<double>::infinity();  // no update yet
  while (result.iterations < limit) {
    Vector6d step;
    // In the tolerance mode, a chord update where it provably contracts and T(w) is provably
    // regular; a fixed count performs Newton updates, as the menu's iterates are shown.
    bool chord = false;
    if (tolerance_mode && elimination.valid) {
      const double change = change_norm(system, elimination);
      const double contraction = elimination.inverse_norm * change;
      chord = contraction <= kChordMaxContraction &&
              (1.0 - contraction) / ((elimination.T_norm + change) * elimination.inverse_norm) >=
                  2.0 * kMinResidualJacobianRcond;
    }
    if (chord) {
      step = -apply_inverse(elimination, system.F);
    } else if (eliminate(system, elimination) && elimination.valid &&
               1.0 / (elimination.T_norm * elimination.inverse_norm) >=
                   2.0 * kMinResidualJacobianRcond) {
      elimination_w = result.w;
      // The exact reciprocal condition is below the faithful solver's LU estimate; a factor
      // of 2 covers the round-off of both, so above it the faithful solver accepts T too.
      step = -apply_inverse(elimination, system.F);
    } else {
      // Near singular (or not finite): decide, and step, as the faithful solver does.
      elimination.valid = false;
      if (!eigen_step(system, step)) {
        result.status = Status::kSingularMatrix;
        break;
      }
    }
    const Vector6d next_w = result.w + step;  // Eq 50: w <- w - T^-1 F
    if (!next_w.allFinite()) {
      result.status = Status::kNonFinite;
      break;
    }
    result.w = next_w;
    result.last_step = step;
    ++result.iterations;
    if (options.record_iterates) {
      result.iterates.push_back(result.w);
    }
    bool converged = tolerance_mode && (step.array().abs() < options.epsilon.array()).all();
    bool evaluated = false;
    if (!converged && tolerance_mode && options.stop_at_round_off) {
      // As solve_forward_kinematics: an update that fails to shrink (in units of epsilon) at a
      // residual within its rounding error is round-off. F alone is evaluated to decide (rare:
      // a converging Newton or chord update shrinks far faster).
      const double progress = (step.array().abs() / options.epsilon.array()).maxCoeff();
      if (progress >= kStallRatio * previous_progress) {
        evaluate(joints, result.w, length_squared, false, system);
        evaluated = true;
        converged = residual_within_round_off(geometry, result.w, length, residual_vector(system));
      }
      previous_progress = progress;
    }
    const bool last = converged || result.iterations == limit;
    if (!evaluated || !last) {
      evaluate(joints, result.w, length_squared, !last, system);
    }
    if (converged) {
      result.status = Status::kOk;
    }
    if (last) {
      break;
    }
  }
  // As solve_forward_kinematics: the mirror image across the base plane is not a TMBS pose.
  if (result.status == Status::kOk && !(result.w(5) > 0.0)) {
    result.status = Status::kBelowBase;
  }
  result.pose = pose_from_unknowns(geometry, result.w);
  result.residual = residual_vector(system);
  if (elimination.valid) {
    // The update still asked for, with the T of the last elimination (a chord step).
    result.next_step = -apply_inverse(elimination, system.F);
    result.jacobian_w = elimination_w;
    // Lane-wise: lane pivot_lane[k] sums |E| over the columns in the same order as a loop
    // over j would, and divides by |pivot[k]|.
    Lanes sums = Lanes{} + lane_abs(elimination.E[0]);
    for (int j = 1; j < kN; ++j) {
      sums += lane_abs(elimination.E[j]);
    }
    const Lanes row_sums = sums / lane_abs(elimination.pivot_lanes);
    for (int k = 0; k < kN; ++k) {
      result.inverse_row_sums(k) = row_sums[elimination.pivot_lane[k]];
    }
  } else {
    set_next_step(geometry, result);
  }
  return result;
}

ForwardKinematicsResult solve_forward_kinematics_fast(const Geometry& geometry,
                                                      const Vector6d& length,
                                                      const ForwardKinematicsOptions& options) {
  return solve_forward_kinematics_fast(geometry, length, original_initial_guess(length), options);
}

}  // namespace tmbs
